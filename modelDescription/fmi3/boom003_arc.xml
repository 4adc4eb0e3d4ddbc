<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 003 adaptive robust boom controller" instantiationToken="{c468f91e-33e4-7f65-7bfb-35ba96c680cd}" description="Adaptive robust control with discontinuous projection of seed 003, Sec. IV, eqs. (17)-(26): backstepping on boom angle and load force, estimates of q = [q1 (payload), q2 (disturbance), beta_e], LUDV flow inverse and dead-band inverse (switchable)" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="boom003_arc" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="m3/(s.Pa0.5)"/>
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
    <Float64 name="q1_hat" valueReference="11" description="Estimate of q1 = 1/(1 + m_L l_e^2/D_c) (1)." causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="q2_hat" valueReference="12" description="Estimate of q2, the lumped disturbance acceleration (rad/s2)." causality="output" variability="discrete" initial="calculated" unit="rad/s2"/>
    <Float64 name="q3_hat" valueReference="13" description="Estimate of q3 = beta_e (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000000.0"/>
    <Float64 name="m_payload_hat" valueReference="14" description="Payload implied by q1_hat, m_L = (1/q1 - 1) D_c / l_e^2 (kg)." causality="output" variability="discrete" initial="calculated" unit="kg" nominal="100.0"/>
    <Float64 name="p_ld" valueReference="15" description="Desired load force P_Ld (N)." causality="output" variability="discrete" initial="calculated" unit="N" nominal="100000.0"/>
    <Float64 name="z3" valueReference="16" description="Load-force error z3 = P_L - P_Ld (N)." causality="output" variability="discrete" initial="calculated" unit="N" nominal="1000.0"/>
    <Float64 name="x_nav" valueReference="17" description="Net valve opening x_nav of eq. (24), normalised to the live stroke (1)." causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="k1" valueReference="18" description="Position-error gain k1 (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="4.0"/>
    <Float64 name="k2" valueReference="19" description="Velocity-error gain k2 (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="8.0"/>
    <Float64 name="k3" valueReference="20" description="Force-error gain k3 (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100000.0" start="100.0"/>
    <Float64 name="c23" valueReference="21" description="Cross-term weight c23 (1/s): w = J^2/(c23 D_c^2) weights z3^2 in the Lyapunov function." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="1e-6" max="1000000.0" start="100.0"/>
    <Float64 name="gamma1" valueReference="22" description="Adaptation rate Gamma_1 for q1." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="0.1"/>
    <Float64 name="gamma2" valueReference="23" description="Adaptation rate Gamma_2 for q2." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="0.5"/>
    <Float64 name="gamma3" valueReference="24" description="Adaptation rate Gamma_3 for q3 = beta_e." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1e20" start="100000000000000.0"/>
    <Float64 name="q1_min" valueReference="25" description="Lower bound of q1 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.001" max="1.0" start="0.3"/>
    <Float64 name="q1_max" valueReference="26" description="Upper bound of q1 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.001" max="10.0" start="1.0"/>
    <Float64 name="q2_min" valueReference="27" description="Lower bound of q2 (rad/s2)." causality="parameter" variability="fixed" initial="exact" unit="rad/s2" min="-1000.0" max="1000.0" start="-2.0"/>
    <Float64 name="q2_max" valueReference="28" description="Upper bound of q2 (rad/s2)." causality="parameter" variability="fixed" initial="exact" unit="rad/s2" min="-1000.0" max="1000.0" start="2.0"/>
    <Float64 name="q3_min" valueReference="29" description="Lower bound of q3 = beta_e (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000000.0" max="10000000000.0" start="300000000.0"/>
    <Float64 name="q3_max" valueReference="30" description="Upper bound of q3 = beta_e (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000000.0" max="10000000000.0" start="1500000000.0"/>
    <Float64 name="q1_start" valueReference="31" description="Initial estimate of q1 (1): 1 = the nominal empty bucket." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.001" max="10.0" start="1.0"/>
    <Float64 name="q2_start" valueReference="32" description="Initial estimate of q2 (rad/s2)." causality="parameter" variability="fixed" initial="exact" unit="rad/s2" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="q3_start" valueReference="33" description="Initial estimate of q3 (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000000.0" max="10000000000.0" start="700000000.0"/>
    <Boolean name="dead_band_inverse" valueReference="34" description="Dead-band inverse of eq. (25); false for the ablation (u = (1 - x_d) x_nav)." causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="ts" valueReference="35" description="Sample time ts (s); 0 = sample at every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.001"/>
    <Float64 name="l_boom" valueReference="36" description="Boom length (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="20.0" start="3.7"/>
    <Float64 name="l_stick" valueReference="37" description="Stick length (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="20.0" start="1.7"/>
    <Float64 name="l_bucket" valueReference="38" description="Bucket length (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="10.0" start="0.85"/>
    <Float64 name="m_boom" valueReference="39" description="Boom mass (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="100000.0" start="420.0"/>
    <Float64 name="m_stick" valueReference="40" description="Stick mass (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="100000.0" start="200.0"/>
    <Float64 name="m_bucket" valueReference="41" description="Bucket mass (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="100000.0" start="180.0"/>
    <Float64 name="i_boom" valueReference="42" description="Boom inertia about its centre of mass (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="479.0"/>
    <Float64 name="i_stick" valueReference="43" description="Stick inertia (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="48.0"/>
    <Float64 name="i_bucket" valueReference="44" description="Bucket inertia (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="10.8"/>
    <Float64 name="com_fraction" valueReference="45" description="Centres of mass along each link, fraction of its length (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="q_stick" valueReference="46" description="Stick joint angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-1.7453292519943295"/>
    <Float64 name="q_bucket" valueReference="47" description="Bucket joint angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-1.0471975511965976"/>
    <Float64 name="a1" valueReference="48" description="Cap-side area A1 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.009503"/>
    <Float64 name="a2" valueReference="49" description="Rod-side area A2 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.006185"/>
    <Float64 name="stroke" valueReference="50" description="Cylinder stroke (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.85"/>
    <Float64 name="retracted" valueReference="51" description="Pin-to-pin length fully retracted (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.23"/>
    <Float64 name="base_pin_x" valueReference="52" description="Cap pin x in the base frame (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.05"/>
    <Float64 name="base_pin_z" valueReference="53" description="Cap pin z in the base frame (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="-0.6"/>
    <Float64 name="rod_pin_along" valueReference="54" description="Rod-eye pin along the boom (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="20.0" start="1.7"/>
    <Float64 name="rod_pin_across" valueReference="55" description="Rod-eye pin across the boom (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="-0.2"/>
    <Float64 name="v_dead1" valueReference="56" description="Cap-side dead volume (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.001"/>
    <Float64 name="v_dead2" valueReference="57" description="Rod-side dead volume (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.001"/>
    <Float64 name="c_ic" valueReference="58" description="Internal leakage C_ic (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-9" start="1e-12"/>
    <Float64 name="k_valve" valueReference="59" description="Valve orifice gain at full live opening (m3/(s.Pa0.5)): the linear Q_M of eq. (16)." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa0.5)" min="1e-9" max="0.0001" start="1.414e-6"/>
    <Float64 name="dead_band" valueReference="60" description="Valve dead band x_d (fraction of the spool stroke)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="0.9" start="0.25"/>
    <Float64 name="margin" valueReference="61" description="Load-sensing margin dP (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="10000000.0" start="2000000.0"/>
    <Float64 name="p_tank" valueReference="62" description="Return pressure P_r (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="10000000.0" start="0.0"/>
    <Float64 name="time" valueReference="63" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies="0 1 3 4 5 6 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="8" dependencies="0 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="11" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="12" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="13" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="14" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="15" dependencies="0 1 2 3 4 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="16" dependencies="0 1 2 3 4 5 6 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="17" dependencies="0 1 3 4 5 6 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
  </ModelStructure>
</fmiModelDescription>
