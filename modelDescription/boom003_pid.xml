<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Seed 003 PID boom controller (baseline)" guid="{767b8132-03c8-9fd5-fe78-67fbd9c5d152}" description="Sampled PID on the boom angle with a normalised valve command, saturation and conditional-integration anti-windup: the baseline of the seed-003 ARC, on the same interface" generationTool="fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="boom003_pid" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="theta_d" valueReference="0" description="Reference boom angle theta_d (rad; declared unit-less, see the module docs)." causality="input" variability="continuous">
      <Real nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d_dot" valueReference="1" description="Reference boom rate (rad/s; declared unit-less)." causality="input" variability="continuous">
      <Real nominal="0.1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d_ddot" valueReference="2" description="Reference boom acceleration (rad/s2; declared unit-less)." causality="input" variability="continuous">
      <Real nominal="0.1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="3" description="Measured boom angle theta (rad)." causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot" valueReference="4" description="Measured boom rate (rad/s)." causality="input" variability="continuous">
      <Real unit="rad/s" nominal="0.1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p1" valueReference="5" description="Cap-side pressure P1 (Pa)." causality="input" variability="continuous">
      <Real unit="Pa" nominal="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p2" valueReference="6" description="Rod-side pressure P2 (Pa)." causality="input" variability="continuous">
      <Real unit="Pa" nominal="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="7" description="Normalised valve command u (1), the command for the communication step that starts at the current communication point." causality="output" variability="discrete" initial="calculated">
      <Real unit="1" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="e" valueReference="8" description="Tracking error e = theta - theta_d (rad) at the last sample." causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="9" description="The reference angle of the last sample (rad), for the scenarios&apos; axes." causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_meas" valueReference="10" description="The measured angle of the last sample (rad), for the scenarios&apos; axes." causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_i" valueReference="11" description="Integral part u_i (1)." causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="kp" valueReference="12" description="Proportional gain kp (1/rad)." causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/rad" min="0.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki" valueReference="13" description="Integral gain ki (1/(rad.s))." causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/(rad.s)" min="0.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd" valueReference="14" description="Derivative gain kd (s/rad)." causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/rad" min="0.0" max="10000.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="ts" valueReference="15" description="Sample time ts (s); 0 = sample at every communication point." causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="anti_windup" valueReference="16" description="Anti-windup by conditional integration." causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 4 5 13 14 15 16 17"/>
      <Unknown index="9" dependencies="1 4 13 14 15 16 17"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
