<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 001 two-joint hydraulic manipulator" instantiationToken="{2b39fb63-7269-ecd2-f97b-58bcb4fb05d8}" description="Boom and arm of the excavator-derived manipulator of seed 001, eqs. (1)-(6) with Table 1: Lagrange mechanics with the bucket locked and a payload at the teeth, two differential cylinders on proportional valves (eq. (5)), irregular disturbance torques, seeded sensor noise" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="manip001" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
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
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)"/>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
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
    <Float64 name="u1" valueReference="0" description="Boom proportional-valve command u1 (V): + extends the boom cylinder (raises the boom)." causality="input" variability="continuous" unit="V" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="u2" valueReference="1" description="Arm proportional-valve command u2 (V): + extends the arm cylinder (folds the arm in, q2 falls)." causality="input" variability="continuous" unit="V" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="tau_d1" valueReference="2" description="External disturbance torque on the boom joint (N.m), added to the internal one." causality="input" variability="continuous" unit="N.m" nominal="100.0" start="0.0"/>
    <Float64 name="tau_d2" valueReference="3" description="External disturbance torque on the arm joint (N.m), added to the internal one." causality="input" variability="continuous" unit="N.m" nominal="100.0" start="0.0"/>
    <Float64 name="q1" valueReference="4" description="Boom angle q1 from the horizontal (rad), from the cylinder sensor." causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q2" valueReference="5" description="Arm angle q2 relative to the boom (rad), from the cylinder sensor." causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q1_dot" valueReference="6" description="Boom angular rate (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="q2_dot" valueReference="7" description="Arm angular rate (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="p11" valueReference="8" description="Boom cylinder cap-side pressure P11 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p12" valueReference="9" description="Boom cylinder rod-side pressure P12 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p21" valueReference="10" description="Arm cylinder cap-side pressure P21 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p22" valueReference="11" description="Arm cylinder rod-side pressure P22 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="x_ha1" valueReference="12" description="Boom cylinder stroke x_ha1 from full retraction (m), as the sensor reads it." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="x_ha2" valueReference="13" description="Arm cylinder stroke x_ha2 from full retraction (m), as the sensor reads it." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="q1_true" valueReference="14" description="True boom angle (rad), without sensor noise." causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q2_true" valueReference="15" description="True arm angle (rad), without sensor noise." causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="f1" valueReference="16" description="Boom cylinder force x3 = A11 P11 - A12 P12 (N), true pressures." causality="output" variability="continuous" initial="calculated" unit="N" nominal="10000.0"/>
    <Float64 name="f2" valueReference="17" description="Arm cylinder force x3 = A21 P21 - A22 P22 (N), true pressures." causality="output" variability="continuous" initial="calculated" unit="N" nominal="10000.0"/>
    <Float64 name="j_ha1" valueReference="18" description="Boom cylinder lever J_ha1 = dx_ha1/dq1 (m/rad)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="j_ha2" valueReference="19" description="Arm cylinder lever J_ha2 = dx_ha2/dq2 (m/rad)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="tau_dist1" valueReference="20" description="Disturbance torque on the boom joint, internal plus input (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="100.0"/>
    <Float64 name="tau_dist2" valueReference="21" description="Disturbance torque on the arm joint, internal plus input (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="100.0"/>
    <Float64 name="tip_x" valueReference="22" description="Bucket tip x, forward from the boom foot (m)." causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_z" valueReference="23" description="Bucket tip z, up from the boom foot (m)." causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="l1" valueReference="24" description="Boom length L1 (m), Table 1." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.806"/>
    <Float64 name="l2" valueReference="25" description="Arm length L2 (m), Table 1." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.151"/>
    <Float64 name="l3" valueReference="26" description="Bucket length L3, bucket joint to teeth (m), Table 1." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.535"/>
    <Float64 name="m1" valueReference="27" description="Boom mass m1 (kg), Table 1." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="100000.0" start="86.6"/>
    <Float64 name="m2" valueReference="28" description="Arm mass m2 (kg), Table 1." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="100000.0" start="64.0"/>
    <Float64 name="m3" valueReference="29" description="Bucket mass m3 (kg), Table 1." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="100000.0" start="43.0"/>
    <Float64 name="i1" valueReference="30" description="Boom inertia I1 about its centre of mass (kg.m2), Table 1." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="28.0"/>
    <Float64 name="i2" valueReference="31" description="Arm inertia I2 about its centre of mass (kg.m2), Table 1." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="10.2"/>
    <Float64 name="i3" valueReference="32" description="Bucket inertia I3 about its centre of mass (kg.m2), Table 1." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="1000000.0" start="1.95"/>
    <Float64 name="com_fraction" valueReference="33" description="Centres of mass along each link as a fraction of its length (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="q_bucket" valueReference="34" description="Bucket angle relative to the arm, held fixed (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-0.5235987755982988"/>
    <Float64 name="m_payload" valueReference="35" description="Payload mass at the bucket tip (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" max="1000.0" start="20.0"/>
    <Float64 name="b1" valueReference="36" description="Viscous friction of the boom joint B1 (N.m.s/rad)." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000.0" start="200.0"/>
    <Float64 name="b2" valueReference="37" description="Viscous friction of the arm joint B2 (N.m.s/rad)." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000.0" start="100.0"/>
    <Float64 name="a11" valueReference="38" description="Boom cylinder cap-side area A11 (m2), Table 1 (63 mm bore)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.00312"/>
    <Float64 name="a12" valueReference="39" description="Boom cylinder rod-side area A12 (m2), Table 1 (printed 2.4e-3; 63/30 mm gives 2.41e-3)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0024"/>
    <Float64 name="a21" valueReference="40" description="Arm cylinder cap-side area A21 (m2), Table 1 (55 mm bore)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.00238"/>
    <Float64 name="a22" valueReference="41" description="Arm cylinder rod-side area A22 (m2), Table 1 (55/30 mm)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0017"/>
    <Float64 name="retracted1" valueReference="42" description="Boom cylinder pin-to-pin length fully retracted (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="20.0" start="0.7"/>
    <Float64 name="stroke1" valueReference="43" description="Boom cylinder stroke (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.3"/>
    <Float64 name="retracted2" valueReference="44" description="Arm cylinder pin-to-pin length fully retracted (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="20.0" start="0.68"/>
    <Float64 name="stroke2" valueReference="45" description="Arm cylinder stroke (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.5"/>
    <Float64 name="pin1_base_x" valueReference="46" description="Boom cylinder cap pin x in the base frame (m). Estimate: OpenHydraulics x0.254." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.208"/>
    <Float64 name="pin1_base_z" valueReference="47" description="Boom cylinder cap pin z in the base frame (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="-0.184"/>
    <Float64 name="pin1_rod_x" valueReference="48" description="Boom cylinder rod pin along the boom (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.724"/>
    <Float64 name="pin1_rod_z" valueReference="49" description="Boom cylinder rod pin across the boom (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.3"/>
    <Float64 name="pin2_base_x" valueReference="50" description="Arm cylinder cap pin along the boom (m). Estimate: L1 - 0.910 (OpenHydraulics x0.315)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.896"/>
    <Float64 name="pin2_base_z" valueReference="51" description="Arm cylinder cap pin across the boom (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.419"/>
    <Float64 name="pin2_rod_x" valueReference="52" description="Arm cylinder rod pin along the arm (m), behind the arm joint." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="-0.29"/>
    <Float64 name="pin2_rod_z" valueReference="53" description="Arm cylinder rod pin across the arm (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.068"/>
    <Float64 name="v_dead" valueReference="54" description="Dead volume at each end of either cylinder, hoses included (m3). Estimate: 3e-4." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.0003"/>
    <Float64 name="beta_e" valueReference="55" description="Effective bulk modulus beta_e (Pa), Table 1." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="10000000.0" max="10000000000.0" start="1000000000.0"/>
    <Float64 name="k_stop" valueReference="56" description="End-stop stiffness (N/m); 0 = no end stops." causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000.0" start="100000000.0"/>
    <Float64 name="d_stop" valueReference="57" description="End-stop damping (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000.0" start="200000.0"/>
    <Float64 name="kv1" valueReference="58" description="Boom valve flow gain k_v1 (m3/(s.V.Pa0.5)), Table 1." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="0.0" max="1e-5" start="3.3e-8"/>
    <Float64 name="kv2" valueReference="59" description="Arm valve flow gain k_v2 (m3/(s.V.Pa0.5)), Table 1." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="0.0" max="1e-5" start="3.3e-8"/>
    <Float64 name="p_supply" valueReference="60" description="Supply pressure P_s (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="100000000.0" start="11000000.0"/>
    <Float64 name="p_tank" valueReference="61" description="Return pressure P_r (Pa, gauge), Table 1." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="10000000.0" start="0.0"/>
    <Float64 name="p_relief" valueReference="62" description="Chamber relief pressure (Pa): pressures stay at or below it." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="100000000.0" start="27000000.0"/>
    <Float64 name="dp_reg" valueReference="63" description="Orifice regularisation pressure (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100.0" max="1000000.0" start="100000.0"/>
    <Float64 name="dist_amp1" valueReference="64" description="Peak of the internal irregular disturbance torque on the boom (N.m); 0 = off." causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="dist_amp2" valueReference="65" description="Peak of the internal irregular disturbance torque on the arm (N.m); 0 = off." causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="1000000.0" start="0.0"/>
    <Int32 name="dist_seed" valueReference="66" description="Seed of the irregular disturbance&apos;s frequencies and phases." causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="1"/>
    <Float64 name="dist_ramp" valueReference="67" description="Time constant (s) of the disturbance&apos;s build-up 1 - exp(-t / dist_ramp) from t = 0 (the payload taken up); 0 = none, the sines at full size from the start." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000.0" start="0.0"/>
    <Boolean name="noise_on" valueReference="68" description="Sensor noise on (position and pressure sensors)." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="noise_seed" valueReference="69" description="Seed of the sensor noise." causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="1"/>
    <Float64 name="noise_x" valueReference="70" description="Half-width of the uniform displacement-sensor noise (m). Sec. 5: about 0.5 mm." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.1" start="0.0005"/>
    <Float64 name="noise_p" valueReference="71" description="Half-width of the uniform pressure-sensor noise (Pa). Sec. 5: about 0.07 MPa." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="10000000.0" start="70000.0"/>
    <Float64 name="noise_period" valueReference="72" description="Sample period of the sensors (s): one noise draw per period, held. Sec. 5: 10 ms." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="10.0" start="0.01"/>
    <Float64 name="f_coulomb1" valueReference="73" description="Coulomb seal friction F_C of the boom cylinder (N); 0 = none." causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="f_coulomb2" valueReference="74" description="Coulomb seal friction F_C of the arm cylinder (N); 0 = none." causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="k_breakaway" valueReference="75" description="Breakaway-to-Coulomb ratio of both cylinders&apos; Stribeck friction (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1.0" max="5.0" start="1.2"/>
    <Float64 name="v_stribeck" valueReference="76" description="Stribeck velocity v_s of the breakaway peak (m/s)." causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-5" max="1.0" start="0.01"/>
    <Float64 name="v_friction_reg" valueReference="77" description="Velocity of the friction&apos;s tanh regularisation at zero speed (m/s)." causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-6" max="0.1" start="0.001"/>
    <Float64 name="tau_valve" valueReference="78" description="Time constant of both valves&apos; spools (s): x_v&apos; = (u - x_v) / tau; 0 = static (eq. (5))." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="q1_start" valueReference="79" description="Initial boom angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1.6" max="1.6" start="0.6090151891909014"/>
    <Float64 name="q2_start" valueReference="80" description="Initial arm angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-1.427557155083722"/>
    <Float64 name="p_low_start" valueReference="81" description="Initial pressure of the unloaded chamber of each cylinder (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="100000000.0" start="1000000.0"/>
    <Float64 name="max_substep" valueReference="82" description="Largest internal RK4 sub-step of the fixed mode (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.01" start="0.0001"/>
    <Boolean name="adaptive" valueReference="83" description="Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rel_tol" valueReference="84" description="Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-12" max="0.01" start="1e-7"/>
    <Float64 name="time" valueReference="85" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="5" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="6" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="7" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="8" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="9" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="10" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="11" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="12" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="13" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="14" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="15" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="16" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="17" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="18" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="19" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="20" dependencies="2 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="21" dependencies="3 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="22" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
    <InitialUnknown valueReference="23" dependencies="24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84"/>
  </ModelStructure>
</fmiModelDescription>
