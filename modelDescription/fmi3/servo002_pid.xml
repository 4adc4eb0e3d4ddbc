<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 002 PID position controller" instantiationToken="{65dc14b3-d6c2-8af1-4443-7216440ad61d}" description="Sampled PID position controller of seed 002 (kp = 2 V/mm, ki = 3 V/(mm.s), kd = 0.021 V.s/mm) with output saturation and conditional-integration anti-windup" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="servo002_pid" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="mm/s2" factor="1000.0"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V/m">
      <BaseUnit kg="1" m="1" s="-3" A="-1"/>
      <DisplayUnit name="V/mm" factor="0.001"/>
    </Unit>
    <Unit name="V/(m.s)">
      <BaseUnit kg="1" m="1" s="-4" A="-1"/>
      <DisplayUnit name="V/(mm.s)" factor="0.001"/>
    </Unit>
    <Unit name="V.s/m">
      <BaseUnit kg="1" m="1" s="-2" A="-1"/>
      <DisplayUnit name="V.s/mm" factor="0.001"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="x_d" valueReference="0" description="Reference position x_d (m)." causality="input" variability="continuous" unit="m" nominal="0.01" start="0.0"/>
    <Float64 name="x_d_dot" valueReference="1" description="Reference velocity dx_d/dt (m/s)." causality="input" variability="continuous" unit="m/s" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_ddot" valueReference="2" description="Reference acceleration (m/s2)." causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="x_d_dddot" valueReference="3" description="Reference jerk (m/s3)." causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="y" valueReference="4" description="Measured load position y (m)." causality="input" variability="continuous" unit="m" nominal="0.01" start="0.0"/>
    <Float64 name="y_dot" valueReference="5" description="Measured load velocity dy/dt (m/s)." causality="input" variability="continuous" unit="m/s" nominal="0.1" start="0.0"/>
    <Float64 name="p_load" valueReference="6" description="Measured load pressure P_L (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="u" valueReference="7" description="Valve command u (V), saturated to [u_min, u_max]; the command for the communication step that starts at the current communication point (see the model documentation)." causality="output" variability="discrete" initial="calculated" unit="V" min="-10.0" max="10.0"/>
    <Float64 name="e" valueReference="8" description="Tracking error e = y - x_d (m) at the last communication point." causality="output" variability="discrete" initial="calculated" unit="m" nominal="0.001"/>
    <Float64 name="u_p" valueReference="9" description="Proportional part -kp*e (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="u_i" valueReference="10" description="Integral part, the integrator state -sum(ki*e*dt) (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="u_d" valueReference="11" description="Derivative part -kd*e_rate (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="u_unsat" valueReference="12" description="Command before saturation u_p + u_i + u_d (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="e_rate" valueReference="13" description="Error rate used by the derivative part, after the tau_d filter (m/s)." causality="local" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="kp" valueReference="14" description="Proportional gain kp (V/m)." causality="parameter" variability="tunable" initial="exact" unit="V/m" min="0.0" max="100000000.0" start="2000.0"/>
    <Float64 name="ki" valueReference="15" description="Integral gain ki (V/(m.s))." causality="parameter" variability="tunable" initial="exact" unit="V/(m.s)" min="0.0" max="1000000000.0" start="3000.0"/>
    <Float64 name="kd" valueReference="16" description="Derivative gain kd (V.s/m)." causality="parameter" variability="tunable" initial="exact" unit="V.s/m" min="0.0" max="1000000.0" start="21.0"/>
    <Float64 name="ts" valueReference="17" description="Sample time ts (s); 0 = sample at every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.001"/>
    <Float64 name="u_min" valueReference="18" description="Lower command limit u_min (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="-10.0"/>
    <Float64 name="u_max" valueReference="19" description="Upper command limit u_max (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="10.0"/>
    <Boolean name="anti_windup" valueReference="20" description="Anti-windup by conditional integration: the integral is frozen while the command is saturated and the error would drive it further into the limit." causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Int32 name="derivative_source" valueReference="21" description="Derivative source: 0 = y_dot - x_d_dot, 1 = backward difference of the sampled error, 2 = y_dot only (derivative on the measurement)." causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="tau_d" valueReference="22" description="Time constant of the first-order filter on the error rate tau_d (s); 0 = no filter." causality="parameter" variability="tunable" initial="exact" unit="s" min="0.0" max="10.0" start="0.0"/>
    <Float64 name="time" valueReference="23" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies="0 1 4 5 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="8" dependencies="0 4 14 15 16 17 18 19 20 21 22"/>
  </ModelStructure>
</fmiModelDescription>
