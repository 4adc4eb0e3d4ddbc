<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 003 PID boom controller (baseline)" instantiationToken="{767b8132-03c8-9fd5-fe78-67fbd9c5d152}" description="Sampled PID on the boom angle with a normalised valve command, saturation and conditional-integration anti-windup: the baseline of the seed-003 ARC, on the same interface" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="boom003_pid" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="1/(rad.s)">
      <BaseUnit s="-1" rad="-1"/>
    </Unit>
    <Unit name="s/rad">
      <BaseUnit s="1" rad="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: mode switches, saturations, resets"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi3Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi3Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="theta_d" valueReference="0" description="Reference boom angle theta_d (rad; declared unit-less, see the module docs)." causality="input" variability="continuous" nominal="1.0" start="0.0"/>
    <Float64 name="theta_d_dot" valueReference="1" description="Reference boom rate (rad/s; declared unit-less)." causality="input" variability="continuous" nominal="0.1" start="0.0"/>
    <Float64 name="theta_d_ddot" valueReference="2" description="Reference boom acceleration (rad/s2; declared unit-less)." causality="input" variability="continuous" nominal="0.1" start="0.0"/>
    <Float64 name="theta" valueReference="3" description="Measured boom angle theta (rad)." causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="theta_dot" valueReference="4" description="Measured boom rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="p1" valueReference="5" description="Cap-side pressure P1 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="p2" valueReference="6" description="Rod-side pressure P2 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="u" valueReference="7" description="Normalised valve command u (1), the command for the communication step that starts at the current communication point." causality="output" variability="discrete" initial="calculated" unit="1" min="-1.0" max="1.0"/>
    <Float64 name="e" valueReference="8" description="Tracking error e = theta - theta_d (rad) at the last sample." causality="output" variability="discrete" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="theta_ref" valueReference="9" description="The reference angle of the last sample (rad), for the scenarios&apos; axes." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="theta_meas" valueReference="10" description="The measured angle of the last sample (rad), for the scenarios&apos; axes." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="u_i" valueReference="11" description="Integral part u_i (1)." causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="kp" valueReference="12" description="Proportional gain kp (1/rad)." causality="parameter" variability="tunable" initial="exact" unit="1/rad" min="0.0" max="1000000.0" start="20.0"/>
    <Float64 name="ki" valueReference="13" description="Integral gain ki (1/(rad.s))." causality="parameter" variability="tunable" initial="exact" unit="1/(rad.s)" min="0.0" max="1000000.0" start="40.0"/>
    <Float64 name="kd" valueReference="14" description="Derivative gain kd (s/rad)." causality="parameter" variability="tunable" initial="exact" unit="s/rad" min="0.0" max="10000.0" start="0.3"/>
    <Float64 name="ts" valueReference="15" description="Sample time ts (s); 0 = sample at every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.001"/>
    <Boolean name="anti_windup" valueReference="16" description="Anti-windup by conditional integration." causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Float64 name="time" valueReference="17" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies="0 1 3 4 12 13 14 15 16"/>
    <InitialUnknown valueReference="8" dependencies="0 3 12 13 14 15 16"/>
  </ModelStructure>
</fmiModelDescription>
