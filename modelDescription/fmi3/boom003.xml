<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 003 excavator boom on an LUDV valve" instantiationToken="{81dc24c3-6fa3-bea5-52ce-9301f7c37e49}" description="SWE85 excavator boom of seed 003, eqs. (4)-(14): Lagrange boom dynamics with an unknown payload, boom cylinder with internal leakage, LUDV pressure-compensated valve with dead band, two-segment flow gain and pilot lag, load-sensing pump with margin and relief" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="boom003" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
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
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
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
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m3/(s.Pa0.5)"/>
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
    <Float64 name="u" valueReference="0" description="Normalised valve command u (1), the pilot current over its rated value: +1 opens the boom-up edges fully (supply to the cap side), -1 the boom-down edges." causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="theta" valueReference="1" description="Boom angle theta2 from the horizontal (rad), counter-clockwise (up) positive." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="theta_dot" valueReference="2" description="Boom angular rate dtheta2/dt (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="p1" valueReference="3" description="Cap-side (head) pressure P1 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p2" valueReference="4" description="Rod-side pressure P2 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="q1" valueReference="5" description="Valve flow into the cap side Q1 of eq. (12) (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="q2" valueReference="6" description="Valve flow out of the rod side Q2 of eq. (13) (m3/s), positive when extending." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="y_cyl" valueReference="7" description="Cylinder stroke y from full retraction (m)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="f_cyl" valueReference="8" description="Hydraulic force P1 A1 - P2 A2 (N)." causality="output" variability="continuous" initial="calculated" unit="N" nominal="100000.0"/>
    <Float64 name="p_pump" valueReference="9" description="Load-sensing pump pressure (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="x_v" valueReference="10" description="Spool position x_v after the pilot stage (1)." causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="inertia" valueReference="11" description="Boom-joint inertia with the payload, D_c + m_L l_e^2 (kg.m2)." causality="output" variability="continuous" initial="calculated" unit="kg.m2" nominal="10000.0"/>
    <Float64 name="gravity_torque" valueReference="12" description="Gravity torque with the payload, G_c + m_L g l_g (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="10000.0"/>
    <Float64 name="m_payload" valueReference="13" description="Payload m_L at the bucket tip (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" max="5000.0" start="0.0"/>
    <Float64 name="l_boom" valueReference="14" description="Boom length l2, boom foot to stick joint (m). SWE85 estimate: about 3.7 m." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="20.0" start="3.7"/>
    <Float64 name="l_stick" valueReference="15" description="Stick length l3 (m). SWE85 estimate: about 1.7 m." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="20.0" start="1.7"/>
    <Float64 name="l_bucket" valueReference="16" description="Bucket length l4, bucket joint to tip (m). SWE85 estimate: about 0.85 m." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="10.0" start="0.85"/>
    <Float64 name="m_boom" valueReference="17" description="Boom mass m2 (kg). SWE85 estimate: about 420 kg." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="100000.0" start="420.0"/>
    <Float64 name="m_stick" valueReference="18" description="Stick mass m3 (kg). SWE85 estimate: about 200 kg." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="100000.0" start="200.0"/>
    <Float64 name="m_bucket" valueReference="19" description="Bucket mass m4 (kg). SWE85 estimate: about 180 kg." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="100000.0" start="180.0"/>
    <Float64 name="i_boom" valueReference="20" description="Boom inertia I2 about its centre of mass (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="479.0"/>
    <Float64 name="i_stick" valueReference="21" description="Stick inertia I3 about its centre of mass (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="48.0"/>
    <Float64 name="i_bucket" valueReference="22" description="Bucket inertia I4 about its centre of mass (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="10.8"/>
    <Float64 name="com_fraction" valueReference="23" description="Centres of mass along each link as a fraction of its length (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="q_stick" valueReference="24" description="Fixed stick joint angle theta3, relative to the boom (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-1.7453292519943295"/>
    <Float64 name="q_bucket" valueReference="25" description="Fixed bucket joint angle theta4, relative to the stick (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-1.0471975511965976"/>
    <Float64 name="b_joint" valueReference="26" description="Viscous boom-joint friction B (N.m.s/rad)." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="10000000.0" start="500.0"/>
    <Float64 name="t_coulomb" valueReference="27" description="Coulomb boom-joint friction torque T_c (N.m), regularised by tanh(theta_dot/w_c)." causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="1000000.0" start="500.0"/>
    <Float64 name="w_coulomb" valueReference="28" description="Coulomb friction regularisation rate w_c (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0001" max="1.0" start="0.01"/>
    <Float64 name="a1" valueReference="29" description="Cap-side area A1 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.009503"/>
    <Float64 name="a2" valueReference="30" description="Rod-side annulus area A2 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.006185"/>
    <Float64 name="stroke" valueReference="31" description="Cylinder stroke (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.85"/>
    <Float64 name="retracted" valueReference="32" description="Pin-to-pin length fully retracted (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.23"/>
    <Float64 name="base_pin_x" valueReference="33" description="Cap pin x in the base frame (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.05"/>
    <Float64 name="base_pin_z" valueReference="34" description="Cap pin z in the base frame (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="-0.6"/>
    <Float64 name="rod_pin_along" valueReference="35" description="Rod-eye pin along the boom (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="20.0" start="1.7"/>
    <Float64 name="rod_pin_across" valueReference="36" description="Rod-eye pin across the boom, counter-clockwise normal (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="-0.2"/>
    <Float64 name="v_dead1" valueReference="37" description="Cap-side dead volume V01 at full retraction (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.001"/>
    <Float64 name="v_dead2" valueReference="38" description="Rod-side dead volume at full extension (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.001"/>
    <Float64 name="c_ic" valueReference="39" description="Internal leakage coefficient C_ic (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-9" start="1e-12"/>
    <Float64 name="beta_e" valueReference="40" description="Effective bulk modulus beta_e (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000000.0" max="2500000000.0" start="700000000.0"/>
    <Float64 name="k_stop" valueReference="41" description="End-stop stiffness (N/m); 0 = no end stops." causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000.0" start="100000000.0"/>
    <Float64 name="d_stop" valueReference="42" description="End-stop damping (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000.0" start="500000.0"/>
    <Float64 name="k_valve" valueReference="43" description="Orifice gain at full live opening, Q = k sqrt(dp) (m3/(s.Pa0.5))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa0.5)" min="0.0" max="0.0001" start="1.414e-6"/>
    <Float64 name="dead_band" valueReference="44" description="Dead band x_d of eq. (14), fraction of the spool stroke (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="0.9" start="0.25"/>
    <Float64 name="knee_opening" valueReference="45" description="Knee of the two-segment flow gain: live opening (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.01" max="0.99" start="0.3"/>
    <Float64 name="knee_area" valueReference="46" description="Knee of the two-segment flow gain: area fraction there (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.01" max="0.99" start="0.15"/>
    <Float64 name="tau_pilot" valueReference="47" description="Pilot-stage time constant tau_p (s); 0 = static spool." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.075"/>
    <Float64 name="margin" valueReference="48" description="Load-sensing margin dP (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="10000000.0" start="2000000.0"/>
    <Float64 name="p_relief" valueReference="49" description="Pump relief (pressure cut-off) (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000000.0" max="100000000.0" start="25000000.0"/>
    <Float64 name="q_pump_max" valueReference="50" description="Largest pump flow (m3/s)." causality="parameter" variability="fixed" initial="exact" unit="m3/s" min="1e-6" max="1.0" start="0.0021"/>
    <Float64 name="p_tank" valueReference="51" description="Return pressure P_r (Pa, gauge)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="10000000.0" start="0.0"/>
    <Float64 name="p_port_relief" valueReference="52" description="Port relief pressure (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000000.0" max="100000000.0" start="28000000.0"/>
    <Float64 name="g_port_relief" valueReference="53" description="Port relief conductance (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="1e-12" max="1e-7" start="1e-9"/>
    <Float64 name="dp_reg" valueReference="54" description="Orifice regularisation pressure (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="1000000.0" start="100000.0"/>
    <Float64 name="theta_start" valueReference="55" description="Initial boom angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1.5" max="1.5" start="0.0"/>
    <Float64 name="p2_start" valueReference="56" description="Initial rod-side pressure P2 (Pa); P1 starts where it holds the boom." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="100000000.0" start="1000000.0"/>
    <Float64 name="max_substep" valueReference="57" description="Largest internal RK4 sub-step of the fixed mode (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.01" start="0.0001"/>
    <Boolean name="adaptive" valueReference="58" description="Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rel_tol" valueReference="59" description="Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-12" max="0.01" start="1e-7"/>
    <Float64 name="time" valueReference="60" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="2" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="3" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="4" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="5" dependencies="0 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="6" dependencies="0 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="7" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="8" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="9" dependencies="0 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="10" dependencies="0 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="11" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="12" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
  </ModelStructure>
</fmiModelDescription>
