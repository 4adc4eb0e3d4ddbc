<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 004 feedback-linearisation cascade, neural-network inverse" instantiationToken="{41d83ba2-842f-2269-2ab0-fb63e10575d3}" description="Cascade of seed 004 Sec. 3 with the inverse b^-1 replaced by the MLP Omega(y, y_dot, p1, p2, T) of eq. (17): 5-10-10-1 (y_dot &gt;= 0) and 5-10-1 (y_dot &lt; 0), logistic, Table 9 normalisation; weights from a JSON file in the resources (the appendix&apos;s by default)" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="cyl004_fl_nn" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
      <DisplayUnit name="kN/s" factor="0.001"/>
    </Unit>
    <Unit name="V/(N/s)">
      <BaseUnit m="1" A="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000.0"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="L" factor="1000.0"/>
      <DisplayUnit name="cm3" factor="1000000.0"/>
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
    <Float64 name="f_hd" valueReference="11" description="Desired hydraulic force F_Hd of eq. (11) (N)." causality="local" variability="discrete" initial="calculated" unit="N"/>
    <Float64 name="f_hd_dot" valueReference="12" description="Its time derivative dF_Hd/dt (N/s)." causality="local" variability="discrete" initial="calculated" unit="N/s"/>
    <Float64 name="f_h_error" valueReference="13" description="Force error F_H - F_Hd (N)." causality="local" variability="discrete" initial="calculated" unit="N"/>
    <Float64 name="z" valueReference="14" description="Auxiliary error z = dy~/dt + lambda y~ of eq. (10) (m/s)." causality="local" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="w" valueReference="15" description="The bracket of eq. (15), dF_Hd/dt - K_p F~_H + f (N/s)." causality="local" variability="discrete" initial="calculated" unit="N/s"/>
    <Float64 name="inverse" valueReference="16" description="The inverse used: b^-1 (eq. (15)) or Omega (eq. (17)) (V/(N/s))." causality="local" variability="discrete" initial="calculated" unit="V/(N/s)"/>
    <Float64 name="u_unsat" valueReference="17" description="Command before saturation (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="k_d" valueReference="18" description="Outer-loop gain K_d of eq. (11) (N.s/m)." causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0.0" max="100000000.0" start="5000.0"/>
    <Float64 name="lambda" valueReference="19" description="Sliding-surface slope lambda of eq. (10) (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100000.0" start="150.0"/>
    <Float64 name="k_p" valueReference="20" description="Inner-loop force gain K_p of eq. (15) (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000000.0" start="200.0"/>
    <Float64 name="ts" valueReference="21" description="Sample time ts (s); 0 = sample at every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.0005"/>
    <Float64 name="u_min" valueReference="22" description="Lower command limit u_min (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="-10.0"/>
    <Float64 name="u_max" valueReference="23" description="Upper command limit u_max (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="10.0"/>
    <Float64 name="m_nom" valueReference="24" description="Nominal moving mass M (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="100000.0" start="14.54"/>
    <Float64 name="b_nom" valueReference="25" description="Nominal viscous friction B (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="10000000.0" start="3600.0"/>
    <Float64 name="a1" valueReference="26" description="Nominal piston area A1 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-7" max="1.0" start="0.000491"/>
    <Float64 name="a2" valueReference="27" description="Nominal annulus area A2 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-7" max="1.0" start="0.000237"/>
    <Float64 name="v10" valueReference="28" description="Nominal volume of side 1 at mid-stroke V10 (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-8" max="1.0" start="0.00012446"/>
    <Float64 name="v20" valueReference="29" description="Nominal volume of side 2 at mid-stroke V20 (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-8" max="1.0" start="9.906e-5"/>
    <Float64 name="beta_nom" valueReference="30" description="Nominal bulk modulus beta (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="10000000.0" max="10000000000.0" start="1000000000.0"/>
    <String name="weights_file" valueReference="31" description="Weights file of Omega, relative to the FMU&apos;s resources folder (or absolute)." causality="parameter" variability="fixed" initial="exact">
      <Start value="paper.json"/>
    </String>
    <Float64 name="omega_min" valueReference="32" description="Floor of Omega (V/(N/s))." causality="parameter" variability="fixed" initial="exact" unit="V/(N/s)" min="0.0" max="0.001" start="1e-8"/>
    <Float64 name="time" valueReference="33" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 3 4 5 6 7 8 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
    <InitialUnknown valueReference="10" dependencies="0 4 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
  </ModelStructure>
</fmiModelDescription>
