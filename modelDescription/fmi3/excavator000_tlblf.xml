<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 000 TLBLF inlet-flow and adaptive return-pressure controller" instantiationToken="{372f3272-abcd-5153-4692-1e590de6b30f}" description="Per-joint time-varying logarithmic barrier Lyapunov (TLBLF) inlet-flow controller of eqs. (61)-(63) with the TSBLF&apos;s RBF networks and the adaptive return-pressure controller, for the excavator000 plant; outputs the six valve openings" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="excavator000_tlblf" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
      <DisplayUnit name="deg/s3" factor="57.29577951308232"/>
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
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
      <DisplayUnit name="MPa/s" factor="1e-6"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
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
  <DefaultExperiment startTime="0.0" stopTime="6.25" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="x_d_boom" valueReference="0" description="Reference boom angle x_d (rad)." causality="input" variability="continuous" unit="rad" nominal="1.0" start="0.0"/>
    <Float64 name="x_d_dot_boom" valueReference="1" description="Reference boom rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_ddot_boom" valueReference="2" description="Reference boom acceleration (rad/s2)." causality="input" variability="continuous" unit="rad/s2" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_dddot_boom" valueReference="3" description="Reference boom jerk (rad/s3)." causality="input" variability="continuous" unit="rad/s3" nominal="1.0" start="0.0"/>
    <Float64 name="x_d_stick" valueReference="4" description="Reference stick angle x_d (rad)." causality="input" variability="continuous" unit="rad" nominal="1.0" start="0.0"/>
    <Float64 name="x_d_dot_stick" valueReference="5" description="Reference stick rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_ddot_stick" valueReference="6" description="Reference stick acceleration (rad/s2)." causality="input" variability="continuous" unit="rad/s2" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_dddot_stick" valueReference="7" description="Reference stick jerk (rad/s3)." causality="input" variability="continuous" unit="rad/s3" nominal="1.0" start="0.0"/>
    <Float64 name="x_d_bucket" valueReference="8" description="Reference bucket angle x_d (rad)." causality="input" variability="continuous" unit="rad" nominal="1.0" start="0.0"/>
    <Float64 name="x_d_dot_bucket" valueReference="9" description="Reference bucket rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_ddot_bucket" valueReference="10" description="Reference bucket acceleration (rad/s2)." causality="input" variability="continuous" unit="rad/s2" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_dddot_bucket" valueReference="11" description="Reference bucket jerk (rad/s3)." causality="input" variability="continuous" unit="rad/s3" nominal="1.0" start="0.0"/>
    <Float64 name="q_boom" valueReference="12" description="Measured boom angle q (rad)." causality="input" variability="continuous" unit="rad" nominal="1.0" start="0.0"/>
    <Float64 name="q_dot_boom" valueReference="13" description="Measured boom rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="p1_boom" valueReference="14" description="Measured boom cap-side pressure P1 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="2000000.0"/>
    <Float64 name="p2_boom" valueReference="15" description="Measured boom rod-side pressure P2 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="2000000.0"/>
    <Float64 name="q_stick" valueReference="16" description="Measured stick angle q (rad)." causality="input" variability="continuous" unit="rad" nominal="1.0" start="0.0"/>
    <Float64 name="q_dot_stick" valueReference="17" description="Measured stick rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="p1_stick" valueReference="18" description="Measured stick cap-side pressure P1 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="2000000.0"/>
    <Float64 name="p2_stick" valueReference="19" description="Measured stick rod-side pressure P2 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="2000000.0"/>
    <Float64 name="q_bucket" valueReference="20" description="Measured bucket angle q (rad)." causality="input" variability="continuous" unit="rad" nominal="1.0" start="0.0"/>
    <Float64 name="q_dot_bucket" valueReference="21" description="Measured bucket rate (rad/s)." causality="input" variability="continuous" unit="rad/s" nominal="0.1" start="0.0"/>
    <Float64 name="p1_bucket" valueReference="22" description="Measured bucket cap-side pressure P1 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="2000000.0"/>
    <Float64 name="p2_bucket" valueReference="23" description="Measured bucket rod-side pressure P2 (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="2000000.0"/>
    <Float64 name="u1_boom" valueReference="24" description="boom cap-side valve opening (1)." causality="output" variability="discrete" initial="calculated" unit="1" min="-1.0" max="1.0"/>
    <Float64 name="u2_boom" valueReference="25" description="boom rod-side valve opening (1)." causality="output" variability="discrete" initial="calculated" unit="1" min="-1.0" max="1.0"/>
    <Float64 name="e1_boom" valueReference="26" description="boom joint error e1 = q - x_d at the last sample (rad)." causality="output" variability="discrete" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="e2_boom" valueReference="27" description="boom rate error e2 = q_dot - alpha1 at the last sample (rad/s)." causality="output" variability="discrete" initial="calculated" unit="rad/s" nominal="0.01"/>
    <Float64 name="e3_boom" valueReference="28" description="boom force error e3 = (x3 - alpha2)/A1 at the last sample, a cap-side pressure (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="bound1_boom" valueReference="29" description="boom boundary F1(t) at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="bound2_boom" valueReference="30" description="boom boundary F2(t) at the end of the step (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="bound3_boom" valueReference="31" description="boom boundary F3(t) at the end of the step, a cap-side pressure (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="q_d_boom" valueReference="32" description="boom reference angle extrapolated to the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_lo_boom" valueReference="33" description="boom lower barrier q_d - F1 at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_hi_boom" valueReference="34" description="boom upper barrier q_d + F1 at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="nn1_boom" valueReference="35" description="boom network estimate f1_hat (unknown joint acceleration, rad/s2)." causality="output" variability="discrete" initial="calculated" unit="rad/s2" nominal="1.0"/>
    <Float64 name="nn2_boom" valueReference="36" description="boom network estimate f2_hat (unknown force rate over A1, Pa/s)." causality="output" variability="discrete" initial="calculated" unit="Pa/s" nominal="1000000.0"/>
    <Int32 name="active_boom" valueReference="37" description="boom flow-controlled chamber: 1 cap side (compression), 2 rod side (tension)." causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="theta_beta_boom" valueReference="38" description="boom estimate theta_beta of the return-pressure loop (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000000.0"/>
    <Float64 name="u1_stick" valueReference="39" description="stick cap-side valve opening (1)." causality="output" variability="discrete" initial="calculated" unit="1" min="-1.0" max="1.0"/>
    <Float64 name="u2_stick" valueReference="40" description="stick rod-side valve opening (1)." causality="output" variability="discrete" initial="calculated" unit="1" min="-1.0" max="1.0"/>
    <Float64 name="e1_stick" valueReference="41" description="stick joint error e1 = q - x_d at the last sample (rad)." causality="output" variability="discrete" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="e2_stick" valueReference="42" description="stick rate error e2 = q_dot - alpha1 at the last sample (rad/s)." causality="output" variability="discrete" initial="calculated" unit="rad/s" nominal="0.01"/>
    <Float64 name="e3_stick" valueReference="43" description="stick force error e3 = (x3 - alpha2)/A1 at the last sample, a cap-side pressure (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="bound1_stick" valueReference="44" description="stick boundary F1(t) at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="bound2_stick" valueReference="45" description="stick boundary F2(t) at the end of the step (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="bound3_stick" valueReference="46" description="stick boundary F3(t) at the end of the step, a cap-side pressure (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="q_d_stick" valueReference="47" description="stick reference angle extrapolated to the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_lo_stick" valueReference="48" description="stick lower barrier q_d - F1 at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_hi_stick" valueReference="49" description="stick upper barrier q_d + F1 at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="nn1_stick" valueReference="50" description="stick network estimate f1_hat (unknown joint acceleration, rad/s2)." causality="output" variability="discrete" initial="calculated" unit="rad/s2" nominal="1.0"/>
    <Float64 name="nn2_stick" valueReference="51" description="stick network estimate f2_hat (unknown force rate over A1, Pa/s)." causality="output" variability="discrete" initial="calculated" unit="Pa/s" nominal="1000000.0"/>
    <Int32 name="active_stick" valueReference="52" description="stick flow-controlled chamber: 1 cap side (compression), 2 rod side (tension)." causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="theta_beta_stick" valueReference="53" description="stick estimate theta_beta of the return-pressure loop (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000000.0"/>
    <Float64 name="u1_bucket" valueReference="54" description="bucket cap-side valve opening (1)." causality="output" variability="discrete" initial="calculated" unit="1" min="-1.0" max="1.0"/>
    <Float64 name="u2_bucket" valueReference="55" description="bucket rod-side valve opening (1)." causality="output" variability="discrete" initial="calculated" unit="1" min="-1.0" max="1.0"/>
    <Float64 name="e1_bucket" valueReference="56" description="bucket joint error e1 = q - x_d at the last sample (rad)." causality="output" variability="discrete" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="e2_bucket" valueReference="57" description="bucket rate error e2 = q_dot - alpha1 at the last sample (rad/s)." causality="output" variability="discrete" initial="calculated" unit="rad/s" nominal="0.01"/>
    <Float64 name="e3_bucket" valueReference="58" description="bucket force error e3 = (x3 - alpha2)/A1 at the last sample, a cap-side pressure (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="bound1_bucket" valueReference="59" description="bucket boundary F1(t) at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="bound2_bucket" valueReference="60" description="bucket boundary F2(t) at the end of the step (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="bound3_bucket" valueReference="61" description="bucket boundary F3(t) at the end of the step, a cap-side pressure (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="q_d_bucket" valueReference="62" description="bucket reference angle extrapolated to the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_lo_bucket" valueReference="63" description="bucket lower barrier q_d - F1 at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="q_hi_bucket" valueReference="64" description="bucket upper barrier q_d + F1 at the end of the step (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="nn1_bucket" valueReference="65" description="bucket network estimate f1_hat (unknown joint acceleration, rad/s2)." causality="output" variability="discrete" initial="calculated" unit="rad/s2" nominal="1.0"/>
    <Float64 name="nn2_bucket" valueReference="66" description="bucket network estimate f2_hat (unknown force rate over A1, Pa/s)." causality="output" variability="discrete" initial="calculated" unit="Pa/s" nominal="1000000.0"/>
    <Int32 name="active_bucket" valueReference="67" description="bucket flow-controlled chamber: 1 cap side (compression), 2 rod side (tension)." causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="theta_beta_bucket" valueReference="68" description="bucket estimate theta_beta of the return-pressure loop (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000000.0"/>
    <Float64 name="p_held_boom" valueReference="69" description="boom: measured pressure of the chamber the return-pressure loop holds (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="p_held_stick" valueReference="70" description="stick: measured pressure of the held chamber (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="p_held_bucket" valueReference="71" description="bucket: measured pressure of the held chamber (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Float64 name="p_back_ref" valueReference="72" description="The held chambers&apos; set point P_bd, the parameter p_back as a signal (Pa)." causality="output" variability="discrete" initial="calculated" unit="Pa" nominal="1000000.0"/>
    <Int32 name="barrier_flags" valueReference="73" description="Errors at or beyond their bound at the last sample: bit 3i + k for e_(k+1) of joint i (0 = all inside)." causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="saturated" valueReference="74" description="Valve openings clamped at the last sample: bit 2i (cap side), 2i + 1 (rod side)." causality="local" variability="discrete" initial="calculated"/>
    <Float64 name="k_1" valueReference="75" description="k_i1 of eqs. (27), (31), (40) (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="9.0"/>
    <Float64 name="k_2" valueReference="76" description="k_i2 of eqs. (27), (31), (40) (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="11.0"/>
    <Float64 name="k_lin" valueReference="77" description="TLBLF / SMC: linear gain k of the stabilisers k e (1/s); unused by the TSBLF." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="14.6"/>
    <Float64 name="gamma1" valueReference="78" description="gamma1, 0 &lt; gamma1 &lt; 1 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.01" max="0.99" start="0.8"/>
    <Float64 name="gamma2" valueReference="79" description="gamma2 &gt; 1 (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1.01" max="10.0" start="2.0"/>
    <Float64 name="f1_0" valueReference="80" description="F1(0) (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="1e-6" max="10.0" start="0.11"/>
    <Float64 name="f1_inf" valueReference="81" description="F1 at infinity (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" min="1e-6" max="10.0" start="0.01"/>
    <Float64 name="f1_n" valueReference="82" description="Decay rate of F1 (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000.0" start="0.8"/>
    <Float64 name="f2_0" valueReference="83" description="F2(0) (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-6" max="100.0" start="0.9"/>
    <Float64 name="f2_inf" valueReference="84" description="F2 at infinity (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-6" max="100.0" start="0.1"/>
    <Float64 name="f2_n" valueReference="85" description="Decay rate of F2 (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000.0" start="1.0"/>
    <Float64 name="f3_0" valueReference="86" description="F3(0), in units of x3_scale (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="1000000.0" start="2.3"/>
    <Float64 name="f3_inf" valueReference="87" description="F3 at infinity, in units of x3_scale (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="1000000.0" start="1.1"/>
    <Float64 name="f3_n" valueReference="88" description="Decay rate of F3 (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000.0" start="0.8"/>
    <Float64 name="x3_scale" valueReference="89" description="Unit of e3 as a cap-side pressure: e3 = (x3 - alpha2)/(A1 x3_scale) (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1.0" max="1000000000.0" start="10000000.0"/>
    <Float64 name="w0" valueReference="90" description="Initial weights W0 (1)." causality="parameter" variability="fixed" initial="exact" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="eps0" valueReference="91" description="Initial bias estimate eps0 (1)." causality="parameter" variability="fixed" initial="exact" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="eta_w" valueReference="92" description="Weight adaptation gain eta_w (1); the paper prints 1." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000000.0" start="0.1"/>
    <Float64 name="eta_eps" valueReference="93" description="Bias adaptation gain eta_eps (1); the paper prints 200." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000000.0" start="0.2"/>
    <Float64 name="sigma_w" valueReference="94" description="Weight leakage sigma_w (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000000.0" start="0.15"/>
    <Float64 name="sigma_eps" valueReference="95" description="Bias leakage sigma_eps (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="1000000.0" start="0.12"/>
    <Float64 name="w_max" valueReference="96" description="Projection bound of every weight |W_k| (1)." causality="parameter" variability="fixed" initial="exact" min="0.0" max="1000000000.0" start="1.0"/>
    <Float64 name="eps1_max" valueReference="97" description="Projection bound of the bias estimate of f1_hat (rad/s2)." causality="parameter" variability="fixed" initial="exact" unit="rad/s2" min="0.0" max="1000000000.0" start="2.0"/>
    <Float64 name="eps2_max" valueReference="98" description="Projection bound of the bias estimate of f2_hat, in x3_scale per s (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000000000.0" start="20.0"/>
    <Float64 name="rbf_width" valueReference="99" description="Width sigma of the Gaussians of eq. (16), in the input&apos;s unit (1)." causality="parameter" variability="fixed" initial="exact" min="1e-6" max="100.0" start="0.1"/>
    <Float64 name="p_back" valueReference="100" description="Back pressure of the held chamber P_bd (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="100000000.0" start="2000000.0"/>
    <Float64 name="kp1" valueReference="101" description="k1 of eq. (52) (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="30.0"/>
    <Float64 name="kp2" valueReference="102" description="k2 of eq. (52) (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="12.0"/>
    <Float64 name="omega_p1" valueReference="103" description="omega_p,11 (1)." causality="parameter" variability="fixed" initial="exact" min="0.0" max="1000000.0" start="1.2"/>
    <Float64 name="omega_p2" valueReference="104" description="omega_p,22 (1)." causality="parameter" variability="fixed" initial="exact" min="0.0" max="1000000.0" start="3.0"/>
    <Float64 name="gamma_p1" valueReference="105" description="Gamma_p,11 (MPa/s per MPa.L/min)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="1e-8"/>
    <Float64 name="gamma_p2" valueReference="106" description="Gamma_p,22 (per s)." causality="parameter" variability="tunable" initial="exact" min="0.0" max="1000000.0" start="0.0022"/>
    <Float64 name="theta_beta_min" valueReference="107" description="Lower projection bound of theta_beta (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000000.0" max="10000000000.0" start="500000000.0"/>
    <Float64 name="theta_beta_max" valueReference="108" description="Upper projection bound of theta_beta (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000000.0" max="10000000000.0" start="1500000000.0"/>
    <Float64 name="theta_q_max" valueReference="109" description="Projection bound |theta_Q| (Pa.m3/s)." causality="parameter" variability="fixed" initial="exact" min="0.0" max="1000000000.0" start="100000.0"/>
    <Float64 name="switch_band" valueReference="110" description="Hysteresis of the chamber-role switch on the feedforward force (M xdd_d + N1)/J (N)." causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" max="10000000.0" start="2000.0"/>
    <Float64 name="ts" valueReference="111" description="Sample time ts (s); 0 = every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.001"/>
    <Float64 name="tau_valve" valueReference="112" description="Valve time constant the controller assumes (s); 0 = no compensation." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.02"/>
    <Float64 name="tau_close" valueReference="113" description="Time constant the compensated valve is made to follow with (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="1.0" start="0.01"/>
    <Boolean name="valve_bandwidth" valueReference="114" description="Valve-bandwidth rule: scale each joint&apos;s step-3 cross term so that the steps 2-3 coupling it closes is no faster than the valve&apos;s corner 1/tau_valve." causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="time" valueReference="115" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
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
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="25" dependencies="12 13 15 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="26" dependencies="0 12 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="27" dependencies="0 1 12 13 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 20 21 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="29" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="30" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="31" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="32" dependencies="0 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="33" dependencies="0 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="34" dependencies="0 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="35" dependencies="12 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="36" dependencies="13 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="37" dependencies="12 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="38" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="40" dependencies="12 16 17 19 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="41" dependencies="4 16 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="42" dependencies="4 5 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 16 17 18 19 20 21 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="44" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="45" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="46" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="47" dependencies="4 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="48" dependencies="4 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="49" dependencies="4 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="50" dependencies="16 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="51" dependencies="17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="52" dependencies="12 16 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="53" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="54" dependencies="12 16 20 21 22 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="55" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="56" dependencies="8 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="57" dependencies="8 9 20 21 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 16 17 20 21 22 23 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="59" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="60" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="61" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="62" dependencies="8 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="63" dependencies="8 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="64" dependencies="8 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="65" dependencies="20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="66" dependencies="21 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="67" dependencies="12 16 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="68" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="69" dependencies="15 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="70" dependencies="19 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="71" dependencies="22 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    <InitialUnknown valueReference="72" dependencies="75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
  </ModelStructure>
</fmiModelDescription>
