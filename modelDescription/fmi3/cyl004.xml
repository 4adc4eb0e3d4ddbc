<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 004 differential cylinder with servo valve and line losses" instantiationToken="{60b9219c-ae1a-81ba-ca3f-2149fec7cadb}" description="Differential cylinder (25/18 x 200 mm) on a 4-way servo valve with line losses in series with each edge, seed 004 eqs. (1)-(5), Table 1; end stops; oil temperature input acting on bulk modulus, valve gain and friction" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="cyl004" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" offset="-273.15"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)"/>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
      <DisplayUnit name="mm2/s" factor="1000000.0"/>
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
    <Unit name="Pa.s/m3">
      <BaseUnit kg="1" m="-4" s="-1"/>
      <DisplayUnit name="bar/(L/min)" factor="1.6666666666666669e-10"/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1/V">
      <BaseUnit kg="-1" m="-2" s="3" A="1"/>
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
    <Float64 name="u" valueReference="0" description="Servo-valve command voltage u (V), +/-10 V rated (valve input E1)." causality="input" variability="continuous" unit="V" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="t_oil" valueReference="1" description="Oil temperature T (K, display degC), held over each communication step." causality="input" variability="continuous" unit="K" min="283.15" max="343.15" start="303.15"/>
    <Float64 name="f_d" valueReference="2" description="Disturbance force F_D of eq. (1) (N), positive against +y (the paper&apos;s sign)." causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="y" valueReference="3" description="Piston position y from mid-stroke (m), +y = extending." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="y_dot" valueReference="4" description="Piston velocity dy/dt (m/s)." causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1"/>
    <Float64 name="p1" valueReference="5" description="Pressure p1 of chamber 1, the cap side (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="p2" valueReference="6" description="Pressure p2 of chamber 2, the rod side (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="f_h" valueReference="7" description="Hydraulic force F_H = p1 A1 - p2 A2 (N)." causality="output" variability="continuous" initial="calculated" unit="N" nominal="1000.0"/>
    <Float64 name="q1" valueReference="8" description="Valve flow Q1 into chamber 1 (m3/s), eq. (5)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="q2" valueReference="9" description="Valve flow Q2 out of chamber 2 (m3/s), eq. (5)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="temperature" valueReference="10" description="Measured oil temperature (K): the tank sensor S4, equal to the input t_oil." causality="output" variability="continuous" initial="calculated" unit="K" nominal="300.0"/>
    <Float64 name="x_valve" valueReference="11" description="Spool position in volts of command x_v (V); equals u with the static valve." causality="local" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="beta_eff" valueReference="12" description="Bulk modulus at the current oil temperature (Pa)." causality="local" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="b_eff" valueReference="13" description="Viscous friction coefficient at the current oil temperature (N.s/m)." causality="local" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Float64 name="k_v1_eff" valueReference="14" description="Valve gain K_v1 at the current oil temperature (m3/(s.V.Pa0.5))." causality="local" variability="continuous" initial="calculated" unit="m3/(s.V.Pa0.5)"/>
    <Float64 name="nu_oil" valueReference="15" description="Kinematic viscosity of the oil at the current temperature (m2/s)." causality="local" variability="continuous" initial="calculated" unit="m2/s"/>
    <Float64 name="m" valueReference="16" description="Total moving mass M (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="100000.0" start="14.54"/>
    <Float64 name="a1" valueReference="17" description="Piston area A1, chamber 1 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-7" max="1.0" start="0.000491"/>
    <Float64 name="a2" valueReference="18" description="Annulus area A2, chamber 2 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-7" max="1.0" start="0.000237"/>
    <Float64 name="v10" valueReference="19" description="Volume of chamber 1 and its line at mid-stroke V10 (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-8" max="1.0" start="0.00012446"/>
    <Float64 name="v20" valueReference="20" description="Volume of chamber 2 and its line at mid-stroke V20 (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-8" max="1.0" start="9.906e-5"/>
    <Float64 name="k_v1" valueReference="21" description="Valve flow gain of the edges of port 1, K_v1 (m3/(s.V.Pa0.5)) at t_ref." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="0.0" max="0.0001" start="2.1368766927457467e-8"/>
    <Float64 name="k_v2" valueReference="22" description="Valve flow gain of the edges of port 2, K_v2 (m3/(s.V.Pa0.5)) at t_ref." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="0.0" max="0.0001" start="2.1368766927457467e-8"/>
    <Float64 name="r1" valueReference="23" description="Line resistance R1 of l1, supply to chamber 1 (Pa.s/m3) at t_ref." causality="parameter" variability="fixed" initial="exact" unit="Pa.s/m3" min="0.0" max="100000000000000.0" start="56800000000.0"/>
    <Float64 name="r2" valueReference="24" description="Line resistance R2 of l2, supply to chamber 2 (Pa.s/m3) at t_ref." causality="parameter" variability="fixed" initial="exact" unit="Pa.s/m3" min="0.0" max="100000000000000.0" start="43500000000.0"/>
    <Float64 name="r3" valueReference="25" description="Line resistance R3 of l3, chamber 1 to tank (Pa.s/m3) at t_ref." causality="parameter" variability="fixed" initial="exact" unit="Pa.s/m3" min="0.0" max="100000000000000.0" start="35900000000.0"/>
    <Float64 name="r4" valueReference="26" description="Line resistance R4 of l4, chamber 2 to tank (Pa.s/m3) at t_ref." causality="parameter" variability="fixed" initial="exact" unit="Pa.s/m3" min="0.0" max="100000000000000.0" start="35900000000.0"/>
    <Float64 name="beta" valueReference="27" description="Effective bulk modulus beta at t_ref (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="10000000.0" max="10000000000.0" start="1000000000.0"/>
    <Float64 name="p_s" valueReference="28" description="Supply pressure p_s (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="10000.0" max="100000000.0" start="5000000.0"/>
    <Float64 name="p_t" valueReference="29" description="Tank (return) pressure p_t (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="10000000.0" start="0.0"/>
    <Float64 name="b_visc" valueReference="30" description="Viscous friction coefficient B at t_ref (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="10000000.0" start="3600.0"/>
    <Float64 name="t_ref" valueReference="31" description="Reference temperature t_ref at which the Table 1 values hold (K)." causality="parameter" variability="fixed" initial="exact" unit="K" min="233.14999999999998" max="423.15" start="303.15"/>
    <Float64 name="nu_40" valueReference="32" description="Kinematic viscosity of the oil at 40 °C (m2/s)." causality="parameter" variability="fixed" initial="exact" unit="m2/s" min="2e-6" max="0.001" start="4.6e-5"/>
    <Float64 name="nu_100" valueReference="33" description="Kinematic viscosity of the oil at 100 °C (m2/s)." causality="parameter" variability="fixed" initial="exact" unit="m2/s" min="2e-6" max="0.001" start="6.8e-6"/>
    <Float64 name="alpha_oil" valueReference="34" description="Cubical thermal expansion coefficient of the oil (1/K)." causality="parameter" variability="fixed" initial="exact" unit="1/K" min="0.0" max="0.01" start="0.0007"/>
    <Float64 name="c_beta" valueReference="35" description="Relative decrease of the bulk modulus per kelvin c_beta (1/K)." causality="parameter" variability="fixed" initial="exact" unit="1/K" min="0.0" max="0.1" start="0.005"/>
    <Float64 name="c_kv" valueReference="36" description="Extra linear temperature coefficient of the valve gains c_kv (1/K)." causality="parameter" variability="fixed" initial="exact" unit="1/K" min="-0.01" max="0.01" start="0.0"/>
    <Float64 name="n_friction" valueReference="37" description="Exponent of the dynamic-viscosity ratio in B(T) (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="2.0" start="0.5"/>
    <Float64 name="n_line" valueReference="38" description="Exponent of the dynamic-viscosity ratio in the line resistances R_i(T) (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="2.0" start="0.0"/>
    <Float64 name="f_valve" valueReference="39" description="Natural frequency of a second-order valve spool f_v (Hz); 0 = ideal valve (eq. (5))." causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="zeta_valve" valueReference="40" description="Damping ratio of the second-order valve spool (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.05" max="10.0" start="0.7"/>
    <Float64 name="dp_reg" valueReference="41" description="Orifice regularisation pressure: laminar below about this drop (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1.0" max="1000000.0" start="10000.0"/>
    <Float64 name="p_cav" valueReference="42" description="Cavitation pressure: below it oil is drawn in through g_cav (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="1000000.0" start="0.0"/>
    <Float64 name="g_cav" valueReference="43" description="Anti-cavitation conductance (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-6" start="1e-9"/>
    <Float64 name="y_stop" valueReference="44" description="Half stroke: end stops at y = +/-y_stop (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0001" max="10.0" start="0.1"/>
    <Float64 name="k_stop" valueReference="45" description="End-stop contact stiffness (N/m); 0 = no end stops." causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000.0" start="100000000.0"/>
    <Float64 name="d_stop" valueReference="46" description="End-stop contact damping (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000.0" start="26700.0"/>
    <Float64 name="y_start" valueReference="47" description="Initial position (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="y_dot_start" valueReference="48" description="Initial velocity (m/s)." causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="p1_start" valueReference="49" description="Initial pressure of chamber 1 (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="505460.0"/>
    <Float64 name="p2_start" valueReference="50" description="Initial pressure of chamber 2 (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="1047180.0"/>
    <Float64 name="max_substep" valueReference="51" description="Largest internal RK4 sub-step of the fixed mode (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-8" max="0.001" start="2e-5"/>
    <Boolean name="adaptive" valueReference="52" description="Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rel_tol" valueReference="53" description="Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-12" max="0.01" start="1e-7"/>
    <Float64 name="u_dz" valueReference="54" description="Valve dead zone: half-width in command volts, no flow for |x_v| below it (V)." causality="parameter" variability="fixed" initial="exact" unit="V" min="0.0" max="2.0" start="0.0"/>
    <Float64 name="kv_pos" valueReference="55" description="Secant gain of the opening for extending commands, at the dead zone&apos;s end (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.2" max="5.0" start="1.0"/>
    <Float64 name="kv_neg" valueReference="56" description="Secant gain of the opening for retracting commands, at the dead zone&apos;s end (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.2" max="5.0" start="1.0"/>
    <Float64 name="kv_rise_pos" valueReference="57" description="Rise of the extending secant gain per volt beyond the dead zone, up to u_rise (1/V)." causality="parameter" variability="fixed" initial="exact" unit="1/V" min="0.0" max="5.0" start="0.0"/>
    <Float64 name="kv_rise_neg" valueReference="58" description="Rise of the retracting secant gain per volt beyond the dead zone, up to u_rise (1/V)." causality="parameter" variability="fixed" initial="exact" unit="1/V" min="0.0" max="5.0" start="0.0"/>
    <Float64 name="u_rise" valueReference="59" description="Command beyond the dead zone up to which the secant gain rises (V)." causality="parameter" variability="fixed" initial="exact" unit="V" min="0.1" max="10.0" start="2.0"/>
    <Float64 name="c_leak" valueReference="60" description="Internal valve leakage conductance per port and land (m3/(s.Pa)); 0 = none." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-10" start="0.0"/>
    <Float64 name="f_coulomb" valueReference="61" description="Coulomb seal friction F_C (N); 0 = none (the paper&apos;s F_A = B y&apos; only)." causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="k_breakaway" valueReference="62" description="Breakaway-to-Coulomb friction ratio of the Stribeck curve (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1.0" max="5.0" start="1.2"/>
    <Float64 name="v_stribeck" valueReference="63" description="Stribeck velocity v_s of the breakaway peak (m/s)." causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-5" max="1.0" start="0.01"/>
    <Float64 name="v_friction_reg" valueReference="64" description="Velocity of the friction&apos;s tanh regularisation at zero speed (m/s)." causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-6" max="0.1" start="0.001"/>
    <Float64 name="time" valueReference="65" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="3" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="4" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="5" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="6" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="7" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="8" dependencies="0 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="9" dependencies="0 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="10" dependencies="1 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
  </ModelStructure>
</fmiModelDescription>
