<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 001 prescribed performance + RBF + actor-critic compensator (C3)" instantiationToken="{b3bc9b96-8d91-83bf-c0e9-1127c6684406}" description="Controller C3 of seed 001: C2 (eqs. (10)-(29)) plus the actor-critic disturbance compensator F_D of Sec. 3.4, eqs. (30)-(49), with offline weights from the FMU&apos;s resources and optional online adaptation" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="manip001_ac" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)"/>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="q1_d" valueReference="0" description="Boom reference angle q1_d (rad; declared unit-less, see crate::manip001)." causality="input" variability="continuous" nominal="1.0" start="0.0"/>
    <Float64 name="q1_d_dot" valueReference="1" description="Boom reference rate (rad/s; declared unit-less)." causality="input" variability="continuous" nominal="0.1" start="0.0"/>
    <Float64 name="q1_d_ddot" valueReference="2" description="Boom reference acceleration (rad/s2; declared unit-less)." causality="input" variability="continuous" nominal="0.1" start="0.0"/>
    <Float64 name="q2_d" valueReference="3" description="Arm reference angle q2_d (rad; declared unit-less)." causality="input" variability="continuous" nominal="1.0" start="0.0"/>
    <Float64 name="q2_d_dot" valueReference="4" description="Arm reference rate (rad/s; declared unit-less)." causality="input" variability="continuous" nominal="0.1" start="0.0"/>
    <Float64 name="q2_d_ddot" valueReference="5" description="Arm reference acceleration (rad/s2; declared unit-less)." causality="input" variability="continuous" nominal="0.1" start="0.0"/>
    <Float64 name="q1" valueReference="6" description="Measured boom angle q1 (rad)." causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="q2" valueReference="7" description="Measured arm angle q2 (rad)." causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="q1_dot" valueReference="8" description="Measured boom rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="q2_dot" valueReference="9" description="Measured arm rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="p11" valueReference="10" description="Boom cylinder cap-side pressure P11 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="p12" valueReference="11" description="Boom cylinder rod-side pressure P12 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="p21" valueReference="12" description="Arm cylinder cap-side pressure P21 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="p22" valueReference="13" description="Arm cylinder rod-side pressure P22 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="u1" valueReference="14" description="Boom valve command u1 (V) for the step from the current communication point." causality="output" variability="discrete" initial="calculated" unit="V" min="-10.0" max="10.0"/>
    <Float64 name="u2" valueReference="15" description="Arm valve command u2 (V)." causality="output" variability="discrete" initial="calculated" unit="V" min="-10.0" max="10.0"/>
    <Float64 name="e1" valueReference="16" description="Boom tracking error e1 = q1 - q1_d (rad) at the last sample." causality="output" variability="discrete" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="e2" valueReference="17" description="Arm tracking error e2 = q2 - q2_d (rad) at the last sample." causality="output" variability="discrete" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="q1_ref" valueReference="18" description="Boom reference of the last sample (rad), for the scenarios&apos; axes." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="q1_meas" valueReference="19" description="Boom measurement of the last sample (rad)." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="q2_ref" valueReference="20" description="Arm reference of the last sample (rad)." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="q2_meas" valueReference="21" description="Arm measurement of the last sample (rad)." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="k_a1" valueReference="22" description="Bound k_a1(t) of the angle errors |e| (rad)." causality="output" variability="discrete" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="k_a2" valueReference="23" description="Bound k_a2(t) of the rate errors |z2| (rad/s)." causality="output" variability="discrete" initial="calculated" unit="rad/s" nominal="0.01"/>
    <Float64 name="k_a3" valueReference="24" description="Bound k_a3(t) of the force errors |z3| (N)." causality="output" variability="discrete" initial="calculated" unit="N" nominal="1000.0"/>
    <Float64 name="z2_1" valueReference="25" description="Boom rate error z2 = q1_dot - alpha1 (rad/s)." causality="output" variability="discrete" initial="calculated" unit="rad/s" nominal="0.01"/>
    <Float64 name="z2_2" valueReference="26" description="Arm rate error z2 (rad/s)." causality="output" variability="discrete" initial="calculated" unit="rad/s" nominal="0.01"/>
    <Float64 name="z3_1" valueReference="27" description="Boom force error z3 = x3 - alpha2 (N)." causality="output" variability="discrete" initial="calculated" unit="N" nominal="1000.0"/>
    <Float64 name="z3_2" valueReference="28" description="Arm force error z3 (N)." causality="output" variability="discrete" initial="calculated" unit="N" nominal="1000.0"/>
    <Float64 name="f1_hat_1" valueReference="29" description="Network part of f1_hat, boom (rad/s2): the unmodelled-error estimate of Fig. 12." causality="output" variability="discrete" initial="calculated" unit="rad/s2"/>
    <Float64 name="f1_hat_2" valueReference="30" description="Network part of f1_hat, arm (rad/s2)." causality="output" variability="discrete" initial="calculated" unit="rad/s2"/>
    <Float64 name="f2_hat_1" valueReference="31" description="Network part of f2_hat, boom (N/s)." causality="output" variability="discrete" initial="calculated" unit="N/s" nominal="10000.0"/>
    <Float64 name="f2_hat_2" valueReference="32" description="Network part of f2_hat, arm (N/s)." causality="output" variability="discrete" initial="calculated" unit="N/s" nominal="10000.0"/>
    <Float64 name="q1_lower" valueReference="33" description="Lower edge q1_d - k_a1 of the boom&apos;s prescribed band (rad), for the scenarios&apos; axes." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="q1_upper" valueReference="34" description="Upper edge q1_d + k_a1 of the boom&apos;s band (rad)." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="q2_lower" valueReference="35" description="Lower edge q2_d - k_a1 of the arm&apos;s band (rad)." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="q2_upper" valueReference="36" description="Upper edge q2_d + k_a1 of the arm&apos;s band (rad)." causality="local" variability="discrete" initial="calculated" unit="rad"/>
    <Int32 name="violations" valueReference="37" description="Samples so far with an error at or beyond its bound (any joint, z1)." causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="u1_comp" valueReference="38" description="Boom compensation (V) added to the command before saturation, as eq. (30) adds C3&apos;s F_D; 0 = C2." causality="input" variability="continuous" unit="V" start="0.0"/>
    <Float64 name="u2_comp" valueReference="39" description="Arm compensation (V) added to the command before saturation; 0 = C2." causality="input" variability="continuous" unit="V" start="0.0"/>
    <Float64 name="ka1_decay" valueReference="40" description="k_a1 at t = 0 minus its final value (rad): 0.8 deg." causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" max="10.0" start="0.013962634015954637"/>
    <Float64 name="ka1_final" valueReference="41" description="Final k_a1 (rad): 0.8 deg." causality="parameter" variability="fixed" initial="exact" unit="rad" min="1e-6" max="10.0" start="0.013962634015954637"/>
    <Float64 name="ka1_rate" valueReference="42" description="Decay rate of k_a1 (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="100.0" start="0.7"/>
    <Float64 name="ka2_decay" valueReference="43" description="k_a2 at t = 0 minus its final value (rad/s): 1.3 deg/s." causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="10.0" start="0.022689280275926284"/>
    <Float64 name="ka2_final" valueReference="44" description="Final k_a2 (rad/s): 1.6 deg/s." causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-6" max="10.0" start="0.027925268031909273"/>
    <Float64 name="ka2_rate" valueReference="45" description="Decay rate of k_a2 (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="100.0" start="0.8"/>
    <Float64 name="ka3_decay" valueReference="46" description="k_a3 at t = 0 minus its final value (N): 1.8 kN." causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" max="10000000.0" start="1800.0"/>
    <Float64 name="ka3_final" valueReference="47" description="Final k_a3 (N): 2.1 kN." causality="parameter" variability="fixed" initial="exact" unit="N" min="0.001" max="10000000.0" start="2100.0"/>
    <Float64 name="ka3_rate" valueReference="48" description="Decay rate of k_a3 (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="100.0" start="0.4"/>
    <Float64 name="k11" valueReference="49" description="k11 (1/s): step 1&apos;s gain of the L^gamma1 term (Sec. 5: 16)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100000.0" start="4.0"/>
    <Float64 name="k21" valueReference="50" description="k21 (1/s): step 2&apos;s gain of the L^gamma1 term, Sec. 5 diag(16, 16)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100000.0" start="16.0"/>
    <Float64 name="k31" valueReference="51" description="k31 (1/s): step 3&apos;s gain of the L^gamma1 term, Sec. 5 diag(16, 16)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100000.0" start="16.0"/>
    <Float64 name="k_2" valueReference="52" description="k12 = k22 = k32 (1/s): the gain of the L^gamma2 terms, Sec. 5 (24, 24)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="100000.0" start="24.0"/>
    <Float64 name="gamma1" valueReference="53" description="Exponent gamma1, 0 &lt; gamma1 &lt; 1 (printed 1.2)." causality="parameter" variability="tunable" initial="exact" unit="1" min="0.01" max="5.0" start="0.9"/>
    <Float64 name="gamma2" valueReference="54" description="Exponent gamma2 &gt; 1, Sec. 5: 3." causality="parameter" variability="tunable" initial="exact" unit="1" min="1.0" max="10.0" start="3.0"/>
    <Float64 name="w0" valueReference="55" description="Initial value of every network weight W1, W2 (Sec. 5: 0.2)." causality="parameter" variability="fixed" initial="exact" min="-1000.0" max="1000.0" start="0.2"/>
    <Float64 name="eta_w" valueReference="56" description="Weight adaptation rate eta_w (Sec. 5: 1)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="1.0"/>
    <Float64 name="eta_v" valueReference="57" description="Approximation-error adaptation rate eta_theta1 of f1 (Sec. 5: 210)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="210.0"/>
    <Float64 name="eta_v2" valueReference="58" description="Approximation-error adaptation rate eta_theta2 of f2 (Sec. 5: 210)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="210.0"/>
    <Float64 name="eta_w2" valueReference="59" description="Weight adaptation rate eta_w2 of f2 (Sec. 5: 1)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="1.0"/>
    <Float64 name="sigma_v" valueReference="60" description="Leakage sigma_theta (1/s) (Sec. 5: 0.16)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000.0" start="0.16"/>
    <Float64 name="sigma_w" valueReference="61" description="Weight leakage sigma_w (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000.0" start="0.16"/>
    <Float64 name="centre_min" valueReference="62" description="Lowest RBF centre (Sec. 5: -1.5)." causality="parameter" variability="fixed" initial="exact" min="-1000.0" max="1000.0" start="-1.5"/>
    <Float64 name="centre_max" valueReference="63" description="Highest RBF centre (Sec. 5: 1.5)." causality="parameter" variability="fixed" initial="exact" min="-1000.0" max="1000.0" start="1.5"/>
    <Float64 name="rbf_width" valueReference="64" description="RBF width b: phi = exp(-|X - mu|^2 / b^2)." causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000.0" start="2.0"/>
    <Boolean name="analytic_terms" valueReference="65" description="Compute the known parts of f1, f2 (alpha dots, cross terms) instead of learning them." causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="cross_terms" valueReference="66" description="Include the backstepping cross terms in the computed parts of f1, f2." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="tau_alpha2" valueReference="67" description="Filter time constant of the alpha1 and alpha2 rates (s); 0 = raw backward difference." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.02"/>
    <Float64 name="tau_q" valueReference="68" description="Time constant of the angle observer (s), which predicts q with the measured rate and corrects it by the measured angle; 0 = the raw measured angle." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.04"/>
    <Float64 name="m_payload_nominal" valueReference="69" description="Payload of the nominal model (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" max="1000.0" start="0.0"/>
    <Float64 name="p_supply" valueReference="70" description="Nominal supply pressure (Pa), as the plant&apos;s default." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="100000000.0" start="11000000.0"/>
    <Float64 name="beta_e" valueReference="71" description="Nominal bulk modulus (Pa), Table 1." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="10000000.0" max="10000000000.0" start="1000000000.0"/>
    <Float64 name="kv" valueReference="72" description="Nominal valve gain k_v (m3/(s.V.Pa0.5)), Table 1 (both valves)." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="1e-12" max="1e-5" start="3.3e-8"/>
    <Float64 name="b1" valueReference="73" description="Nominal viscous friction of the boom joint (N.m.s/rad), the plant&apos;s default." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000.0" start="200.0"/>
    <Float64 name="b2" valueReference="74" description="Nominal viscous friction of the arm joint (N.m.s/rad), the plant&apos;s default." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000.0" start="100.0"/>
    <Float64 name="ts" valueReference="75" description="Sample time ts (s), Sec. 5: 10 ms; 0 = every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.01"/>
    <Float64 name="fd1" valueReference="76" description="Boom compensation F_D1 (V), eq. (30) (Fig. 11)." causality="output" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="fd2" valueReference="77" description="Arm compensation F_D2 (V)." causality="output" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="q_hat" valueReference="78" description="Critic&apos;s Q-value of the last sample, eq. (41)." causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="stage_cost" valueReference="79" description="Stage cost delta of the last sample, eq. (31)." causality="output" variability="discrete" initial="calculated"/>
    <String name="weights_file" valueReference="80" description="Offline weights (format manip001_ac/1), relative to the FMU&apos;s resources (or absolute)." causality="parameter" variability="fixed" initial="exact">
      <Start value="weights.json"/>
    </String>
    <Boolean name="adapt_online" valueReference="81" description="Online adaptation of the actor and critic, eqs. (42)-(49); false = frozen offline weights." causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="h_c" valueReference="82" description="Critic learning step h_c of the online adaptation (Sec. 5 prints 0.01 for its own, unprinted scaling; see the module documentation)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="10.0" start="1e-7"/>
    <Float64 name="h_a" valueReference="83" description="Actor learning step h_a of the online adaptation (Sec. 5 prints 0.01)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="10.0" start="1e-7"/>
    <Float64 name="lambda" valueReference="84" description="Discount factor lambda, 0 &lt; lambda &lt; 1 (Sec. 5: 0.9)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="0.999" start="0.9"/>
    <Float64 name="m_z1" valueReference="85" description="Stage-cost weight of z1^2 (z1 in deg), eq. (31)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000000.0" start="100.0"/>
    <Float64 name="m_z2" valueReference="86" description="Stage-cost weight of z2^2 (z2 in deg/s)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000000.0" start="0.1"/>
    <Float64 name="m_z3" valueReference="87" description="Stage-cost weight of z3^2 (z3 in kN)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000000.0" start="0.1"/>
    <Float64 name="p_u" valueReference="88" description="Stage-cost weight P of u^2 (u in V)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000000.0" start="0.001"/>
    <Float64 name="e_ref" valueReference="89" description="Scale (deg) of the angle error e1 in x_a: the feature is e1 / e_ref." causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000.0" start="0.1"/>
    <Float64 name="fd_ramp" valueReference="90" description="Time constant (s) of the fade-in 1 - exp(-t / fd_ramp) of F_D from the start; 0 = none." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="100.0" start="2.0"/>
    <Float64 name="fd_max" valueReference="91" description="Largest compensation |F_D| (V): fd_max tanh(o / fd_max) of the actor&apos;s output o." causality="parameter" variability="fixed" initial="exact" unit="V" min="1e-6" max="10.0" start="0.02"/>
    <Float64 name="time" valueReference="92" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies=""/>
    <Output valueReference="79" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies="0 1 3 4 6 7 8 9 10 11 38 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="15" dependencies="0 1 3 4 6 7 8 9 12 13 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="16" dependencies="0 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="17" dependencies="3 7 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="22" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="23" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="24" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="25" dependencies="0 1 6 8 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="26" dependencies="3 4 7 9 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="27" dependencies="0 1 3 4 6 7 8 9 10 11 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="28" dependencies="0 1 3 4 6 7 8 9 12 13 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="29" dependencies="0 1 3 4 6 7 8 9 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="30" dependencies="0 1 3 4 6 7 8 9 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="31" dependencies="0 1 3 4 6 7 8 9 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="32" dependencies="0 1 3 4 6 7 8 9 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="37" dependencies="0 3 6 7 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="76" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="77" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="78" dependencies="0 1 3 4 6 7 8 9 10 11 12 13 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="79" dependencies="0 1 3 4 6 7 8 9 10 11 12 13 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 80 81 82 83 84 85 86 87 88 89 90 91"/>
  </ModelStructure>
</fmiModelDescription>
