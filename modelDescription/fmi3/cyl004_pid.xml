<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 004 PID position controller" instantiationToken="{f95a8352-71c5-5306-284f-fab8f9e6ba2a}" description="PID of seed 004, eq. (31): K_p 420 V/m, K_i 2018 V/(m.s), K_d 0.9 V.s/m, sampled at 0.5 ms, saturated with conditional-integration anti-windup" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="cyl004_pid" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" offset="-273.15"/>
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
  <DefaultExperiment startTime="0.0" stopTime="8.0" tolerance="1e-6" stepSize="0.0005"/>
  <ModelVariables>
    <Float64 name="x_d" valueReference="0" description="Reference position x_d (m)." causality="input" variability="continuous" unit="m" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_dot" valueReference="1" description="Reference velocity dx_d/dt (m/s)." causality="input" variability="continuous" unit="m/s" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_ddot" valueReference="2" description="Reference acceleration (m/s2)." causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="x_d_dddot" valueReference="3" description="Reference jerk (m/s3)." causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="y" valueReference="4" description="Measured piston position y (m)." causality="input" variability="continuous" unit="m" nominal="0.1" start="0.0"/>
    <Float64 name="y_dot" valueReference="5" description="Measured piston velocity dy/dt (m/s)." causality="input" variability="continuous" unit="m/s" nominal="0.1" start="0.0"/>
    <Float64 name="p1" valueReference="6" description="Measured pressure of chamber 1, p1 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="1000000.0" start="505460.0"/>
    <Float64 name="p2" valueReference="7" description="Measured pressure of chamber 2, p2 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="1000000.0" start="1047180.0"/>
    <Float64 name="temperature" valueReference="8" description="Measured oil temperature T (K, display degC)." causality="input" variability="continuous" unit="K" nominal="300.0" start="303.15"/>
    <Float64 name="u" valueReference="9" description="Valve command u (V), saturated to [u_min, u_max]; the command for the communication step that starts at the current communication point." causality="output" variability="discrete" initial="calculated" unit="V" min="-10.0" max="10.0"/>
    <Float64 name="e" valueReference="10" description="Tracking error e = y - x_d (m) at the last communication point." causality="output" variability="discrete" initial="calculated" unit="m" nominal="0.001"/>
    <Float64 name="u_pid" valueReference="11" description="Feedback part K_p e + K_i int(e) + K_d de/dt, after the shifted saturation (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="u_ff" valueReference="12" description="Feed-forward part x_d_dot F_f of eq. (32) (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="u_i" valueReference="13" description="Integral part K_i int(e) (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="u_unsat" valueReference="14" description="Command before saturation (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="kp" valueReference="15" description="Proportional gain K_p (V/m)." causality="parameter" variability="tunable" initial="exact" unit="V/m" min="0.0" max="100000000.0" start="420.0"/>
    <Float64 name="ki" valueReference="16" description="Integral gain K_i (V/(m.s))." causality="parameter" variability="tunable" initial="exact" unit="V/(m.s)" min="0.0" max="1000000000.0" start="2018.0"/>
    <Float64 name="kd" valueReference="17" description="Derivative gain K_d (V.s/m)." causality="parameter" variability="tunable" initial="exact" unit="V.s/m" min="0.0" max="1000000.0" start="0.9"/>
    <Float64 name="k_fp" valueReference="18" description="Feed-forward gain K_fp for x_d_dot &gt;= 0 (V/(m/s))." causality="parameter" variability="tunable" initial="exact" unit="V.s/m" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="k_fn" valueReference="19" description="Feed-forward gain K_fn for x_d_dot &lt; 0 (V/(m/s))." causality="parameter" variability="tunable" initial="exact" unit="V.s/m" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="ts" valueReference="20" description="Sample time ts (s); 0 = sample at every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.0005"/>
    <Float64 name="u_min" valueReference="21" description="Lower command limit u_min (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="-10.0"/>
    <Float64 name="u_max" valueReference="22" description="Upper command limit u_max (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="10.0"/>
    <Boolean name="anti_windup" valueReference="23" description="Anti-windup by conditional integration (see servo002_pid)." causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Float64 name="time" valueReference="24" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies="0 1 4 5 15 16 17 18 19 20 21 22 23"/>
    <InitialUnknown valueReference="10" dependencies="0 4 15 16 17 18 19 20 21 22 23"/>
  </ModelStructure>
</fmiModelDescription>
