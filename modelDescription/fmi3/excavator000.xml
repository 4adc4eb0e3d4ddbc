<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 000 hydraulic excavator (boom, stick, bucket; independent metering)" instantiationToken="{b33180c9-a6a2-bdd9-0eb6-e4127b787098}" description="3-DOF planar excavator arm of seed 000, eqs. (1), (2), (54)-(57): Lagrange mechanics from Table 1, three differential cylinders on hinge geometry (bucket four-bar), one proportional valve per chamber, supply, tank, relief and vapour limits, the paper&apos;s unmodelled dynamics and disturbances as switches" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="excavator000" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000.0"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
      <DisplayUnit name="kN/s" factor="0.001"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
      <DisplayUnit name="MPa/s" factor="1e-6"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="mm/s2" factor="1000.0"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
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
  <DefaultExperiment startTime="0.0" stopTime="7.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="u1_boom" valueReference="0" description="Boom cap-side valve opening s (1): +1 fully open to supply, -1 fully open to tank." causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="u2_boom" valueReference="1" description="Boom rod-side valve opening s (1): +1 fully open to supply, -1 fully open to tank." causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="u1_stick" valueReference="2" description="Stick cap-side valve opening s (1): +1 fully open to supply, -1 fully open to tank." causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="u2_stick" valueReference="3" description="Stick rod-side valve opening s (1): +1 fully open to supply, -1 fully open to tank." causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="u1_bucket" valueReference="4" description="Bucket cap-side valve opening s (1): +1 fully open to supply, -1 fully open to tank." causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="u2_bucket" valueReference="5" description="Bucket rod-side valve opening s (1): +1 fully open to supply, -1 fully open to tank." causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="q_boom" valueReference="6" description="Boom angle q1 from the horizontal (rad), counter-clockwise positive." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_stick" valueReference="7" description="Stick angle q2 relative to the boom (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_bucket" valueReference="8" description="Bucket angle q3 relative to the stick (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_dot_boom" valueReference="9" description="Boom angular velocity dq1/dt (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="q_dot_stick" valueReference="10" description="Stick angular velocity dq2/dt (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="q_dot_bucket" valueReference="11" description="Bucket angular velocity dq3/dt (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="p1_boom" valueReference="12" description="Boom cylinder cap-side (rodless) pressure P11 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p2_boom" valueReference="13" description="Boom cylinder rod-side pressure P12 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p1_stick" valueReference="14" description="Stick cylinder cap-side pressure P21 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p2_stick" valueReference="15" description="Stick cylinder rod-side pressure P22 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p1_bucket" valueReference="16" description="Bucket cylinder cap-side pressure P31 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="p2_bucket" valueReference="17" description="Bucket cylinder rod-side pressure P32 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="10000000.0"/>
    <Float64 name="x_boom" valueReference="18" description="Boom cylinder stroke x1ha from full retraction (m)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="x_stick" valueReference="19" description="Stick cylinder stroke x2ha from full retraction (m)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="x_bucket" valueReference="20" description="Bucket cylinder stroke x3ha from full retraction (m)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.1"/>
    <Float64 name="x_dot_boom" valueReference="21" description="Boom cylinder velocity dx1ha/dt (m/s)." causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1"/>
    <Float64 name="x_dot_stick" valueReference="22" description="Stick cylinder velocity dx2ha/dt (m/s)." causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1"/>
    <Float64 name="x_dot_bucket" valueReference="23" description="Bucket cylinder velocity dx3ha/dt (m/s)." causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1"/>
    <Float64 name="jac_boom" valueReference="24" description="Boom entry of J_ha = dx_ha/dq, dx1ha/dq1 (m/rad)." causality="output" variability="continuous" initial="calculated" unit="m/rad" nominal="0.5"/>
    <Float64 name="jac_stick" valueReference="25" description="Stick entry of J_ha, dx2ha/dq2 (m/rad)." causality="output" variability="continuous" initial="calculated" unit="m/rad" nominal="0.5"/>
    <Float64 name="jac_bucket" valueReference="26" description="Bucket entry of J_ha, dx3ha/dq3 (m/rad)." causality="output" variability="continuous" initial="calculated" unit="m/rad" nominal="0.5"/>
    <Float64 name="f_boom" valueReference="27" description="Boom cylinder hydraulic force x3 = P11 A11 - P12 A12 (N)." causality="output" variability="continuous" initial="calculated" unit="N" nominal="100000.0"/>
    <Float64 name="f_stick" valueReference="28" description="Stick cylinder hydraulic force P21 A21 - P22 A22 (N)." causality="output" variability="continuous" initial="calculated" unit="N" nominal="100000.0"/>
    <Float64 name="f_bucket" valueReference="29" description="Bucket cylinder hydraulic force P31 A31 - P32 A32 (N)." causality="output" variability="continuous" initial="calculated" unit="N" nominal="10000.0"/>
    <Float64 name="tau_boom" valueReference="30" description="Hydraulic torque on the boom joint, (J_ha^T (P1 A1 - P2 A2))_1 (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="100000.0"/>
    <Float64 name="tau_stick" valueReference="31" description="Hydraulic torque on the stick joint (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="10000.0"/>
    <Float64 name="tau_bucket" valueReference="32" description="Hydraulic torque on the bucket joint (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="1000.0"/>
    <Float64 name="flow1_boom" valueReference="33" description="Valve flow into the boom cap side Q11 (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="flow2_boom" valueReference="34" description="Valve flow into the boom rod side, -Q12 (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="flow1_stick" valueReference="35" description="Valve flow into the stick cap side Q21 (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="flow2_stick" valueReference="36" description="Valve flow into the stick rod side, -Q22 (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="flow1_bucket" valueReference="37" description="Valve flow into the bucket cap side Q31 (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="flow2_bucket" valueReference="38" description="Valve flow into the bucket rod side, -Q32 (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="n2_boom" valueReference="39" description="True unmodelled joint torque N2 of eq. (3)/(56) on the boom (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="10000.0"/>
    <Float64 name="n2_stick" valueReference="40" description="True unmodelled joint torque N2 on the stick (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="1000.0"/>
    <Float64 name="n2_bucket" valueReference="41" description="True unmodelled joint torque N2 on the bucket (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="100.0"/>
    <Float64 name="d1_boom" valueReference="42" description="Disturbance torque d11 of eq. (57) on the boom (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="10000.0"/>
    <Float64 name="d1_stick" valueReference="43" description="Disturbance torque d12 on the stick (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="1000.0"/>
    <Float64 name="d1_bucket" valueReference="44" description="Disturbance torque d13 on the bucket (N.m)." causality="output" variability="continuous" initial="calculated" unit="N.m" nominal="100.0"/>
    <Float64 name="dq1_boom" valueReference="45" description="Unmodelled flow D11 of eqs. (2)/(56), boom cap side (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="dq2_boom" valueReference="46" description="Unmodelled flow D12, boom rod side (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="dq1_stick" valueReference="47" description="Unmodelled flow D21, stick cap side (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="dq2_stick" valueReference="48" description="Unmodelled flow D22, stick rod side (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="dq1_bucket" valueReference="49" description="Unmodelled flow D31, bucket cap side (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="dq2_bucket" valueReference="50" description="Unmodelled flow D32, bucket rod side (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.0001"/>
    <Float64 name="d2_boom" valueReference="51" description="Force-rate disturbance d21 = A11 Delta11 - A12 Delta12 of eq. (57), boom (N/s)." causality="output" variability="continuous" initial="calculated" unit="N/s" nominal="100000.0"/>
    <Float64 name="d2_stick" valueReference="52" description="Force-rate disturbance d22, stick (N/s)." causality="output" variability="continuous" initial="calculated" unit="N/s" nominal="10000.0"/>
    <Float64 name="d2_bucket" valueReference="53" description="Force-rate disturbance d23, bucket (N/s)." causality="output" variability="continuous" initial="calculated" unit="N/s" nominal="10000.0"/>
    <Float64 name="dx3_unmod_boom" valueReference="54" description="All unmodelled terms of dx3/dt for the boom cylinder, -beta_e (A1 D1/V1 + A2 D2/V2) + d2 (N/s)." causality="output" variability="continuous" initial="calculated" unit="N/s" nominal="100000.0"/>
    <Float64 name="dx3_unmod_stick" valueReference="55" description="All unmodelled terms of dx3/dt for the stick cylinder (N/s)." causality="output" variability="continuous" initial="calculated" unit="N/s" nominal="10000.0"/>
    <Float64 name="dx3_unmod_bucket" valueReference="56" description="All unmodelled terms of dx3/dt for the bucket cylinder (N/s)." causality="output" variability="continuous" initial="calculated" unit="N/s" nominal="10000.0"/>
    <Float64 name="qdd_unmod_boom" valueReference="57" description="Unmodelled joint acceleration of the boom, (M^-1 (N2 + d1))_1 (rad/s2)." causality="output" variability="continuous" initial="calculated" unit="rad/s2" nominal="0.1"/>
    <Float64 name="qdd_unmod_stick" valueReference="58" description="Unmodelled joint acceleration of the stick (rad/s2)." causality="output" variability="continuous" initial="calculated" unit="rad/s2" nominal="0.1"/>
    <Float64 name="qdd_unmod_bucket" valueReference="59" description="Unmodelled joint acceleration of the bucket (rad/s2)." causality="output" variability="continuous" initial="calculated" unit="rad/s2" nominal="0.1"/>
    <Float64 name="dp_unmod_boom" valueReference="60" description="Unmodelled force rate of the boom cylinder per cap area, dx3_unmod / A1 (Pa/s)." causality="output" variability="continuous" initial="calculated" unit="Pa/s" nominal="1000000.0"/>
    <Float64 name="dp_unmod_stick" valueReference="61" description="Unmodelled force rate of the stick cylinder per cap area (Pa/s)." causality="output" variability="continuous" initial="calculated" unit="Pa/s" nominal="1000000.0"/>
    <Float64 name="dp_unmod_bucket" valueReference="62" description="Unmodelled force rate of the bucket cylinder per cap area (Pa/s)." causality="output" variability="continuous" initial="calculated" unit="Pa/s" nominal="1000000.0"/>
    <Float64 name="tip_x" valueReference="63" description="Bucket-tip position x, forward from the boom foot (m)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="5.0"/>
    <Float64 name="tip_z" valueReference="64" description="Bucket-tip position z, up from the boom foot (m)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="1.0"/>
    <Float64 name="q_supply" valueReference="65" description="Flow delivered by the supply (pump) into the valves (m3/s)." causality="output" variability="continuous" initial="calculated" unit="m3/s" nominal="0.001"/>
    <Float64 name="e_pump" valueReference="66" description="Energy delivered by the pump since the start, integral of p_supply * q_supply (J)." causality="output" variability="continuous" initial="calculated" unit="J" nominal="100000.0"/>
    <Float64 name="e_mech" valueReference="67" description="Mechanical energy of the arm T + V, V zero at the boom-foot height (J)." causality="local" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="s1_boom" valueReference="68" description="Boom cap-side valve opening after the valve lag (1)." causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="s2_boom" valueReference="69" description="Boom rod-side valve opening after the valve lag (1)." causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="s1_stick" valueReference="70" description="Stick cap-side valve opening after the valve lag (1)." causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="s2_stick" valueReference="71" description="Stick rod-side valve opening after the valve lag (1)." causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="s1_bucket" valueReference="72" description="Bucket cap-side valve opening after the valve lag (1)." causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="s2_bucket" valueReference="73" description="Bucket rod-side valve opening after the valve lag (1)." causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Int32 name="n_substeps" valueReference="74" description="Sub-steps taken in the last communication step." causality="local" variability="discrete" initial="calculated"/>
    <Float64 name="l_boom" valueReference="75" description="Boom length L1, boom foot to stick joint (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="50.0" start="4.24"/>
    <Float64 name="l_stick" valueReference="76" description="Stick length L2, stick joint to bucket joint (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="50.0" start="3.09"/>
    <Float64 name="l_bucket" valueReference="77" description="Bucket length L3, bucket joint to tip (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.34"/>
    <Float64 name="m_boom" valueReference="78" description="Boom mass m1 (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="1000000.0" start="762.0"/>
    <Float64 name="m_stick" valueReference="79" description="Stick mass m2 (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="1000000.0" start="1621.0"/>
    <Float64 name="m_bucket" valueReference="80" description="Bucket mass m3 (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="1000000.0" start="344.0"/>
    <Float64 name="i_boom" valueReference="81" description="Boom inertia I1 about its centre of mass (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="100000000.0" start="1336.0"/>
    <Float64 name="i_stick" valueReference="82" description="Stick inertia I2 about its centre of mass (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="100000000.0" start="2052.0"/>
    <Float64 name="i_bucket" valueReference="83" description="Bucket inertia I3 about its centre of mass (kg.m2)." causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="100000000.0" start="83.0"/>
    <Float64 name="com_along_boom" valueReference="84" description="Boom centre of mass along the link, as a fraction of L1 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-1.0" max="2.0" start="0.5"/>
    <Float64 name="com_along_stick" valueReference="85" description="Stick centre of mass along the link, as a fraction of L2 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-1.0" max="2.0" start="0.5"/>
    <Float64 name="com_along_bucket" valueReference="86" description="Bucket centre of mass along the link, as a fraction of L3 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-1.0" max="2.0" start="0.5"/>
    <Float64 name="com_across_boom" valueReference="87" description="Boom centre of mass across the link (counter-clockwise normal), fraction of L1 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="com_across_stick" valueReference="88" description="Stick centre of mass across the link, fraction of L2 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="com_across_bucket" valueReference="89" description="Bucket centre of mass across the link, fraction of L3 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="b_boom" valueReference="90" description="Boom joint viscous friction B1 (N.m.s/rad)." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="100000000.0" start="15.0"/>
    <Float64 name="b_stick" valueReference="91" description="Stick joint viscous friction B2 (N.m.s/rad)." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="100000000.0" start="15.0"/>
    <Float64 name="b_bucket" valueReference="92" description="Bucket joint viscous friction B3 (N.m.s/rad)." causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="100000000.0" start="15.0"/>
    <Float64 name="gravity" valueReference="93" description="Gravitational acceleration g, along -z (m/s2)." causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="30.0" start="9.81"/>
    <Float64 name="a1_boom" valueReference="94" description="Boom cylinder cap-side area A11 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0086"/>
    <Float64 name="a2_boom" valueReference="95" description="Boom cylinder rod-side area A12 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0048"/>
    <Float64 name="a1_stick" valueReference="96" description="Stick cylinder cap-side area A21 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0086"/>
    <Float64 name="a2_stick" valueReference="97" description="Stick cylinder rod-side area A22 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0048"/>
    <Float64 name="a1_bucket" valueReference="98" description="Bucket cylinder cap-side area A31 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0086"/>
    <Float64 name="a2_bucket" valueReference="99" description="Bucket cylinder rod-side area A32 (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-5" max="1.0" start="0.0048"/>
    <Float64 name="retracted_boom" valueReference="100" description="Boom cylinder pin-to-pin length fully retracted (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.478"/>
    <Float64 name="stroke_boom" valueReference="101" description="Boom cylinder stroke (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.745"/>
    <Float64 name="retracted_stick" valueReference="102" description="Stick cylinder pin-to-pin length fully retracted (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.912"/>
    <Float64 name="stroke_stick" valueReference="103" description="Stick cylinder stroke (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="1.387"/>
    <Float64 name="retracted_bucket" valueReference="104" description="Bucket cylinder pin-to-pin length fully retracted (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="20.0" start="1.676"/>
    <Float64 name="stroke_bucket" valueReference="105" description="Bucket cylinder stroke (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.774"/>
    <Float64 name="v_dead1_boom" valueReference="106" description="Boom cylinder cap-side dead volume (at full retraction) (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.0003"/>
    <Float64 name="v_dead2_boom" valueReference="107" description="Boom cylinder rod-side dead volume (at full extension) (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.0003"/>
    <Float64 name="v_dead1_stick" valueReference="108" description="Stick cylinder cap-side dead volume (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.0003"/>
    <Float64 name="v_dead2_stick" valueReference="109" description="Stick cylinder rod-side dead volume (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.0003"/>
    <Float64 name="v_dead1_bucket" valueReference="110" description="Bucket cylinder cap-side dead volume (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.0003"/>
    <Float64 name="v_dead2_bucket" valueReference="111" description="Bucket cylinder rod-side dead volume (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="0.0003"/>
    <Float64 name="c_leak_boom" valueReference="112" description="Boom cylinder internal (cap to rod side) leakage coefficient (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-9" start="0.0"/>
    <Float64 name="c_leak_stick" valueReference="113" description="Stick cylinder internal leakage coefficient (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-9" start="0.0"/>
    <Float64 name="c_leak_bucket" valueReference="114" description="Bucket cylinder internal leakage coefficient (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-9" start="0.0"/>
    <Float64 name="b_cyl_boom" valueReference="115" description="Boom cylinder viscous friction (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="100000000.0" start="0.0"/>
    <Float64 name="b_cyl_stick" valueReference="116" description="Stick cylinder viscous friction (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="100000000.0" start="0.0"/>
    <Float64 name="b_cyl_bucket" valueReference="117" description="Bucket cylinder viscous friction (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="100000000.0" start="0.0"/>
    <Float64 name="k_stop" valueReference="118" description="End-stop contact stiffness of every cylinder (N/m); 0 = no end stops." causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000.0" start="1000000000.0"/>
    <Float64 name="d_stop" valueReference="119" description="End-stop contact damping (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000.0" start="1000000.0"/>
    <Float64 name="boom_cyl_base_x" valueReference="120" description="Boom cylinder cap pin, base frame x (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="0.488"/>
    <Float64 name="boom_cyl_base_z" valueReference="121" description="Boom cylinder cap pin, base frame z (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="-0.432"/>
    <Float64 name="boom_cyl_rod_x" valueReference="122" description="Boom cylinder rod pin, boom frame x (along the boom) (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="1.7"/>
    <Float64 name="boom_cyl_rod_z" valueReference="123" description="Boom cylinder rod pin, boom frame z (normal to the boom) (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="0.704"/>
    <Float64 name="stick_cyl_base_x" valueReference="124" description="Stick cylinder cap pin, boom frame x (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="1.796"/>
    <Float64 name="stick_cyl_base_z" valueReference="125" description="Stick cylinder cap pin, boom frame z (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="1.125"/>
    <Float64 name="stick_cyl_rod_x" valueReference="126" description="Stick cylinder rod pin, stick frame x (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="-0.778"/>
    <Float64 name="stick_cyl_rod_z" valueReference="127" description="Stick cylinder rod pin, stick frame z (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="0.184"/>
    <Float64 name="bucket_cyl_base_x" valueReference="128" description="Bucket cylinder cap pin, stick frame x (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="0.3715"/>
    <Float64 name="bucket_cyl_base_z" valueReference="129" description="Bucket cylinder cap pin, stick frame z (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="0.5851"/>
    <Float64 name="rocker_pivot_x" valueReference="130" description="Bucket linkage rocker pivot on the stick, stick frame x (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="2.3561"/>
    <Float64 name="rocker_pivot_z" valueReference="131" description="Bucket linkage rocker pivot on the stick, stick frame z (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-50.0" max="50.0" start="0.1006"/>
    <Float64 name="rocker_length" valueReference="132" description="Bucket linkage rocker length, pivot to the cylinder&apos;s rod pin (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.7028"/>
    <Float64 name="coupler_length" valueReference="133" description="Bucket linkage coupler length, rod pin to the bucket pin (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.6951"/>
    <Float64 name="bucket_pin_x" valueReference="134" description="Bucket linkage pin on the bucket, bucket frame x (along the tip line) (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="-0.4806"/>
    <Float64 name="bucket_pin_z" valueReference="135" description="Bucket linkage pin on the bucket, bucket frame z (m)." causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.3365"/>
    <Boolean name="coupler_pin_left" valueReference="136" description="Assembly branch of the bucket linkage: rod pin left of the rocker-pivot-to-bucket-pin line (true) or right." causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="q_rated_boom" valueReference="137" description="Boom valves: flow of one edge fully open at dp_rated (m3/s)." causality="parameter" variability="fixed" initial="exact" unit="m3/s" min="1e-6" max="1.0" start="0.0025"/>
    <Float64 name="q_rated_stick" valueReference="138" description="Stick valves: flow of one edge fully open at dp_rated (m3/s)." causality="parameter" variability="fixed" initial="exact" unit="m3/s" min="1e-6" max="1.0" start="0.0025"/>
    <Float64 name="q_rated_bucket" valueReference="139" description="Bucket valves: flow of one edge fully open at dp_rated (m3/s)." causality="parameter" variability="fixed" initial="exact" unit="m3/s" min="1e-6" max="1.0" start="0.0025"/>
    <Float64 name="dp_rated" valueReference="140" description="Pressure drop at which q_rated is rated (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="10000.0" max="100000000.0" start="3500000.0"/>
    <Float64 name="tau_valve" valueReference="141" description="Valve opening time constant tau_v (s); 0 = the opening follows the command." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.02"/>
    <Boolean name="supply_check" valueReference="142" description="Check valve in every supply edge (no flow back into the supply)." causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="p_supply" valueReference="143" description="Supply pressure P_s, held by the pump&apos;s pressure compensator (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="100000000.0" start="31500000.0"/>
    <Float64 name="p_tank" valueReference="144" description="Tank pressure P_t (Pa, gauge)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="10000000.0" start="0.0"/>
    <Float64 name="p_relief" valueReference="145" description="Relief pressure of every chamber: no chamber pressure exceeds it (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="100000000.0" start="35000000.0"/>
    <Float64 name="p_vapour" valueReference="146" description="Vapour floor: no chamber pressure falls below it (Pa, gauge)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-101325.0" max="1000000.0" start="-100000.0"/>
    <Float64 name="dp_reg" valueReference="147" description="Orifice regularisation pressure: laminar below about this drop (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="1000000.0" start="100000.0"/>
    <Float64 name="beta_e" valueReference="148" description="Effective bulk modulus beta_e (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000000.0" max="2500000000.0" start="1000000000.0"/>
    <Boolean name="unmodelled_on" valueReference="149" description="Switch on the unmodelled dynamics of eq. (56) (delta_mech, delta_hyd)." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="delta_mech" valueReference="150" description="Unmodelled fraction of the mechanics, N2 = -delta (M q&apos;&apos; + C q&apos; + B q&apos; + G) (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-0.5" max="1.0" start="0.05"/>
    <Float64 name="delta_hyd" valueReference="151" description="Unmodelled fraction of the chamber flows, D_i1 = delta (A_i1 x&apos; - Q_i1) (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="-0.5" max="1.0" start="0.05"/>
    <Boolean name="disturbance_on" valueReference="152" description="Switch on the sinusoidal disturbances of eq. (57)." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="d1_amp_boom" valueReference="153" description="Amplitude of the boom disturbance torque d11 (N.m)." causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000.0" max="10000000.0" start="20000.0"/>
    <Float64 name="d1_amp_stick" valueReference="154" description="Amplitude of the stick disturbance torque d12 (N.m)." causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000.0" max="10000000.0" start="4000.0"/>
    <Float64 name="d1_amp_bucket" valueReference="155" description="Amplitude of the bucket disturbance torque d13 (N.m)." causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000.0" max="10000000.0" start="400.0"/>
    <Float64 name="d2_amp_boom" valueReference="156" description="Amplitude of the boom force-rate disturbance d21 (N/s)." causality="parameter" variability="fixed" initial="exact" unit="N/s" min="-100000000.0" max="100000000.0" start="100000.0"/>
    <Float64 name="d2_amp_stick" valueReference="157" description="Amplitude of the stick force-rate disturbance d22 (N/s)." causality="parameter" variability="fixed" initial="exact" unit="N/s" min="-100000000.0" max="100000000.0" start="20000.0"/>
    <Float64 name="d2_amp_bucket" valueReference="158" description="Amplitude of the bucket force-rate disturbance d23 (N/s)." causality="parameter" variability="fixed" initial="exact" unit="N/s" min="-100000000.0" max="100000000.0" start="10000.0"/>
    <Float64 name="dist_omega" valueReference="159" description="Angular frequency of the disturbances (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="10000.0" start="1.0"/>
    <Float64 name="d2_split" valueReference="160" description="Share sigma of d2 put on the cap side: Delta1 = sigma d2/A1, Delta2 = -(1-sigma) d2/A2." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="q_start_boom" valueReference="161" description="Initial boom angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="0.5061454830783556"/>
    <Float64 name="q_start_stick" valueReference="162" description="Initial stick angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-1.24965574442794"/>
    <Float64 name="q_start_bucket" valueReference="163" description="Initial bucket angle (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="-3.2" max="3.2" start="-0.19198621771937624"/>
    <Boolean name="start_in_equilibrium" valueReference="164" description="Start at rest with the pressures that hold the arm (true), or from p1/p2_start." causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="p_low_start" valueReference="165" description="Pressure of the lower chamber of each cylinder in the equilibrium start (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="p1_start_boom" valueReference="166" description="Initial boom cap-side pressure, if not starting in equilibrium (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="p2_start_boom" valueReference="167" description="Initial boom rod-side pressure, if not starting in equilibrium (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="p1_start_stick" valueReference="168" description="Initial stick cap-side pressure, if not starting in equilibrium (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="p2_start_stick" valueReference="169" description="Initial stick rod-side pressure, if not starting in equilibrium (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="p1_start_bucket" valueReference="170" description="Initial bucket cap-side pressure, if not starting in equilibrium (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="p2_start_bucket" valueReference="171" description="Initial bucket rod-side pressure, if not starting in equilibrium (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="-100000.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="max_substep" valueReference="172" description="Largest internal RK4 sub-step of the fixed mode (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-8" max="0.01" start="0.0001"/>
    <Boolean name="adaptive" valueReference="173" description="Error-controlled sub-steps (Bogacki-Shampine 3(2)); false: fixed RK4 sub-steps." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rel_tol" valueReference="174" description="Relative tolerance of the adaptive sub-steps, each state against rel_tol (scale + |x|)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-12" max="0.01" start="1e-7"/>
    <Float64 name="time" valueReference="175" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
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
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="63" dependencies=""/>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <InitialUnknown valueReference="6" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="7" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="8" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="9" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="10" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="11" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="12" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="13" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="14" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="15" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="16" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="17" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="18" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="19" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="20" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="21" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="22" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="23" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="24" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="25" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="26" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="27" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="28" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="29" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="30" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="31" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="32" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="33" dependencies="0 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="34" dependencies="1 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="35" dependencies="2 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="36" dependencies="3 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="37" dependencies="4 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="38" dependencies="5 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="39" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="40" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="41" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="42" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="43" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="44" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="45" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="46" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="47" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="48" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="49" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="50" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="51" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="52" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="53" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="54" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="55" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="56" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="57" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="58" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="59" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="60" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="61" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="62" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="63" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="64" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="65" dependencies="0 1 2 3 4 5 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
    <InitialUnknown valueReference="66" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174"/>
  </ModelStructure>
</fmiModelDescription>
