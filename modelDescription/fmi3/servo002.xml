<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 002 hydraulic servo (valve-controlled 1-DOF mass)" instantiationToken="{7f21940a-758f-1a38-7487-c418c27baf68}" description="1-DOF valve-controlled hydraulic servo of seed 002, eqs. (1)-(6): mass, symmetric cylinder with leakage, four-way servo valve" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="servo002" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000.0"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)"/>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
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
    <Float64 name="u" valueReference="0" description="Servo-valve command voltage u (V), ±10 V rated." causality="input" variability="continuous" unit="V" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="f_ext" valueReference="1" description="External force on the load, the paper&apos;s unmodelled disturbance f (N), positive along +y." causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="y" valueReference="2" description="Load position y (m), x1 of eq. (6)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.01"/>
    <Float64 name="y_dot" valueReference="3" description="Load velocity dy/dt (m/s), x2 of eq. (6)." causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1"/>
    <Float64 name="p_load" valueReference="4" description="Load pressure P_L = P1 - P2 (Pa), x3 of eq. (6)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="q_load" valueReference="5" description="Load flow Q_L of eq. (5) through the valve (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="force" valueReference="6" description="Hydraulic force A*P_L on the load (N)." causality="output" variability="continuous" initial="calculated" unit="N" nominal="1000.0"/>
    <Float64 name="u_valve" valueReference="7" description="Valve spool position in volts of command, u_v (V): equals u when tau_valve = 0." causality="local" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="m" valueReference="8" description="Moving mass m (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="1000000.0" start="200.0"/>
    <Float64 name="area" valueReference="9" description="Effective ram area A (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-6" max="1.0" start="0.000312"/>
    <Float64 name="v_t" valueReference="10" description="Total actuator volume V_t, both chambers and lines (m3). Taken constant (eq. (2))." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="7e-5"/>
    <Float64 name="beta_e" valueReference="11" description="Effective bulk modulus βe (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000000.0" max="2500000000.0" start="700000000.0"/>
    <Float64 name="b_visc" valueReference="12" description="Viscous friction coefficient B (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="10000000.0" start="1000.0"/>
    <Float64 name="k_spring" valueReference="13" description="Load spring stiffness K (N/m)." causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="10000000000.0" start="0.0"/>
    <Float64 name="c_t" valueReference="14" description="Internal (cross-port) leakage coefficient C_t of eq. (2) (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-8" start="1e-11"/>
    <Float64 name="k_valve" valueReference="15" description="Valve flow gain k of eq. (5), Q = k*u*sqrt(dp) (m3/(s.V.Pa0.5))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="0.0" max="1e-6" start="2e-8"/>
    <Float64 name="p_s" valueReference="16" description="Supply pressure P_s (Pa); return at 0 Pa." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="100000000.0" start="21000000.0"/>
    <Float64 name="tau_valve" valueReference="17" description="Valve spool time constant tau_v (s); 0 = static valve as in the paper." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="dp_reg" valueReference="18" description="Orifice regularisation pressure: laminar below about this drop (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="10000.0" max="1000000.0" start="100000.0"/>
    <Float64 name="g_limit" valueReference="19" description="Conductance bleeding pressure beyond +/-P_s (cavitation and relief) (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="1e-12" max="1e-8" start="1e-9"/>
    <Float64 name="y_stop" valueReference="20" description="Half stroke: end stops at y = +/-y_stop (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0001" max="10.0" start="0.1"/>
    <Float64 name="k_stop" valueReference="21" description="End-stop contact stiffness (N/m); 0 = no end stops." causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000.0" start="100000000.0"/>
    <Float64 name="d_stop" valueReference="22" description="End-stop contact damping (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000.0" start="100000.0"/>
    <Float64 name="y_start" valueReference="23" description="Initial position (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="y_dot_start" valueReference="24" description="Initial velocity (m/s)." causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="p_load_start" valueReference="25" description="Initial load pressure (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="max_substep" valueReference="26" description="Largest internal RK4 sub-step of the fixed mode (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-8" max="0.001" start="1e-5"/>
    <Boolean name="adaptive" valueReference="27" description="Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rel_tol" valueReference="28" description="Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-12" max="0.01" start="1e-7"/>
    <Float64 name="time" valueReference="29" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
    <InitialUnknown valueReference="3" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
    <InitialUnknown valueReference="4" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
    <InitialUnknown valueReference="5" dependencies="0 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
    <InitialUnknown valueReference="6" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
  </ModelStructure>
</fmiModelDescription>
