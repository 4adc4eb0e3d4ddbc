<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Seed 002 hydraulic servo (valve-controlled 1-DOF mass)" guid="{7f21940a-758f-1a38-7487-c418c27baf68}" description="1-DOF valve-controlled hydraulic servo of seed 002, eqs. (1)-(6): mass, symmetric cylinder with leakage, four-way servo valve" generationTool="fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="servo002" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" description="Servo-valve command voltage u (V), ±10 V rated." causality="input" variability="continuous">
      <Real unit="V" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_ext" valueReference="1" description="External force on the load, the paper&apos;s unmodelled disturbance f (N), positive along +y." causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="2" description="Load position y (m), x1 of eq. (6)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="y_dot" valueReference="3" description="Load velocity dy/dt (m/s), x2 of eq. (6)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="p_load" valueReference="4" description="Load pressure P_L = P1 - P2 (Pa), x3 of eq. (6)." causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" nominal="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_load" valueReference="5" description="Load flow Q_L of eq. (5) through the valve (m3/s)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="force" valueReference="6" description="Hydraulic force A*P_L on the load (N)." causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_valve" valueReference="7" description="Valve spool position in volts of command, u_v (V): equals u when tau_valve = 0." causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="8" description="Moving mass m (kg)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="area" valueReference="9" description="Effective ram area A (m2)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-6" max="1.0" start="0.000312"/>
    </ScalarVariable>
    <ScalarVariable name="v_t" valueReference="10" description="Total actuator volume V_t, both chambers and lines (m3). Taken constant (eq. (2))." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-6" max="1.0" start="7e-5"/>
    </ScalarVariable>
    <ScalarVariable name="beta_e" valueReference="11" description="Effective bulk modulus βe (Pa)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="100000000.0" max="2500000000.0" start="700000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_visc" valueReference="12" description="Viscous friction coefficient B (N.s/m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_spring" valueReference="13" description="Load spring stiffness K (N/m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="c_t" valueReference="14" description="Internal (cross-port) leakage coefficient C_t of eq. (2) (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0.0" max="1e-8" start="1e-11"/>
    </ScalarVariable>
    <ScalarVariable name="k_valve" valueReference="15" description="Valve flow gain k of eq. (5), Q = k*u*sqrt(dp) (m3/(s.V.Pa0.5))." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.V.Pa0.5)" min="0.0" max="1e-6" start="2e-8"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="16" description="Supply pressure P_s (Pa); return at 0 Pa." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="100000.0" max="100000000.0" start="21000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_valve" valueReference="17" description="Valve spool time constant tau_v (s); 0 = static valve as in the paper." causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dp_reg" valueReference="18" description="Orifice regularisation pressure: laminar below about this drop (Pa)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="10000.0" max="1000000.0" start="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="g_limit" valueReference="19" description="Conductance bleeding pressure beyond +/-P_s (cavitation and relief) (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="1e-12" max="1e-8" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="y_stop" valueReference="20" description="Half stroke: end stops at y = +/-y_stop (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="k_stop" valueReference="21" description="End-stop contact stiffness (N/m); 0 = no end stops." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000.0" start="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_stop" valueReference="22" description="End-stop contact damping (N.s/m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_start" valueReference="23" description="Initial position (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_dot_start" valueReference="24" description="Initial velocity (m/s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_load_start" valueReference="25" description="Initial load pressure (Pa)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="26" description="Largest internal RK4 sub-step of the fixed mode (s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.001" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="adaptive" valueReference="27" description="Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="28" description="Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.01" start="1e-7"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="4" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="5" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="6" dependencies="1 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="7" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
