<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 002 adaptive backstepping position controller (AC)" instantiationToken="{87a44494-51f8-ad74-f4a4-40fd9e2455e4}" description="Adaptive backstepping controller AC of seed 002 (k01 = 2, k02 = 3, k03 = 3 1/s) on the third-order servo model, adapting its coefficients" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="servo002_ac" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000.0"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="L" factor="1000.0"/>
      <DisplayUnit name="cm3" factor="1000000.0"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)"/>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1/s3">
      <BaseUnit s="-3"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/(m2.s4)">
      <BaseUnit m="-2" s="-4"/>
    </Unit>
    <Unit name="1/(m2.s2)">
      <BaseUnit m="-2" s="-2"/>
    </Unit>
    <Unit name="1/m2">
      <BaseUnit m="-2"/>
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
    <Float64 name="x_d" valueReference="0" description="Reference position x_d (m)." causality="input" variability="continuous" unit="m" nominal="0.01" start="0.0"/>
    <Float64 name="x_d_dot" valueReference="1" description="Reference velocity dx_d/dt (m/s)." causality="input" variability="continuous" unit="m/s" nominal="0.1" start="0.0"/>
    <Float64 name="x_d_ddot" valueReference="2" description="Reference acceleration (m/s2)." causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="x_d_dddot" valueReference="3" description="Reference jerk (m/s3)." causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="y" valueReference="4" description="Measured load position y (m)." causality="input" variability="continuous" unit="m" nominal="0.01" start="0.0"/>
    <Float64 name="y_dot" valueReference="5" description="Measured load velocity dy/dt (m/s)." causality="input" variability="continuous" unit="m/s" nominal="0.1" start="0.0"/>
    <Float64 name="p_load" valueReference="6" description="Measured load pressure P_L (Pa)." causality="input" variability="continuous" unit="Pa" nominal="10000000.0" start="0.0"/>
    <Float64 name="u" valueReference="7" description="Valve command u (V), saturated to [u_min, u_max]; the command for the communication step that starts at the current communication point (see the model documentation)." causality="output" variability="discrete" initial="calculated" unit="V" min="-10.0" max="10.0"/>
    <Float64 name="e" valueReference="8" description="Tracking error e = y - x_d (m) at the last communication point." causality="output" variability="discrete" initial="calculated" unit="m" nominal="0.001"/>
    <Float64 name="z1" valueReference="9" description="First error z1 = y - x_d (m) of the last sample&apos;s law, which is evaluated on the state predicted for the middle of the hold interval (as are z2, z3, alpha1, alpha2)." causality="output" variability="discrete" initial="calculated" unit="m" nominal="0.001"/>
    <Float64 name="z2" valueReference="10" description="Second error z2 = y_dot - alpha1 (m/s)." causality="local" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="z3" valueReference="11" description="Third error z3 = p_load - alpha2 (Pa)." causality="local" variability="discrete" initial="calculated" unit="Pa"/>
    <Float64 name="alpha1" valueReference="12" description="Virtual control alpha1, the velocity step 1 asks for (m/s)." causality="local" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="alpha2" valueReference="13" description="Virtual control alpha2, the load pressure step 2 asks for (Pa)." causality="local" variability="discrete" initial="calculated" unit="Pa"/>
    <Float64 name="u_unsat" valueReference="14" description="Command before saturation (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="m" valueReference="15" description="Nominal moving mass m (kg)." causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="1000000.0" start="200.0"/>
    <Float64 name="area" valueReference="16" description="Nominal ram area A (m2)." causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-6" max="1.0" start="0.000312"/>
    <Float64 name="b_visc" valueReference="17" description="Nominal viscous friction B (N.s/m)." causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="10000000.0" start="1000.0"/>
    <Float64 name="k_spring" valueReference="18" description="Nominal load spring K (N/m)." causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="10000000000.0" start="0.0"/>
    <Float64 name="v_t" valueReference="19" description="Nominal total actuator volume V_t (m3)." causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" max="1.0" start="7e-5"/>
    <Float64 name="beta_e" valueReference="20" description="Nominal bulk modulus beta_e (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000000.0" max="2500000000.0" start="700000000.0"/>
    <Float64 name="c_t" valueReference="21" description="Nominal internal leakage C_t (m3/(s.Pa))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0.0" max="1e-8" start="1e-11"/>
    <Float64 name="k_valve" valueReference="22" description="Nominal valve flow gain k, Q = k*u*sqrt(dp) (m3/(s.V.Pa0.5))." causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="1e-12" max="1e-6" start="2e-8"/>
    <Float64 name="p_s" valueReference="23" description="Nominal supply pressure P_s (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000.0" max="100000000.0" start="21000000.0"/>
    <Float64 name="ts" valueReference="24" description="Sample time ts (s); 0 = sample at every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.001"/>
    <Float64 name="u_min" valueReference="25" description="Lower command limit u_min (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="-10.0"/>
    <Float64 name="u_max" valueReference="26" description="Upper command limit u_max (V)." causality="parameter" variability="tunable" initial="exact" unit="V" min="-10.0" max="10.0" start="10.0"/>
    <Float64 name="t_delay" valueReference="27" description="Time from a sample to the start of its command&apos;s application by the plant, t_delay (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="theta_hat1" valueReference="28" description="Estimate of theta1 = da0, the correction of the nominal a0 (1/s3)." causality="output" variability="discrete" initial="calculated" unit="1/s3"/>
    <Float64 name="theta_hat2" valueReference="29" description="Estimate of theta2 = da1, the correction of the nominal a1 (1/s2)." causality="output" variability="discrete" initial="calculated" unit="1/s2"/>
    <Float64 name="theta_hat3" valueReference="30" description="Estimate of theta3 = da2, the correction of the nominal a2 (1/s)." causality="output" variability="discrete" initial="calculated" unit="1/s"/>
    <Float64 name="k03" valueReference="31" description="Gain k03 of alpha1 = x_d_dot - k03 e1 (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="3.0"/>
    <Float64 name="k02" valueReference="32" description="Gain k02 of alpha2 = d(alpha1)/dt - k02 e2 - e1 (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="3.0"/>
    <Float64 name="k01" valueReference="33" description="Gain k01 of the last step, y&apos;&apos;&apos; = d(alpha2)/dt - k01 e3 - e2 (1/s)." causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="gamma1" valueReference="34" description="Adaptation gain Gamma_11 for da0 (1/(m2.s4))." causality="parameter" variability="tunable" initial="exact" unit="1/(m2.s4)" min="0.0" max="1000000000000000.0" start="3.0"/>
    <Float64 name="gamma2" valueReference="35" description="Adaptation gain Gamma_22 for da1 (1/(m2.s2))." causality="parameter" variability="tunable" initial="exact" unit="1/(m2.s2)" min="0.0" max="1000000000000000.0" start="2.0"/>
    <Float64 name="gamma3" valueReference="36" description="Adaptation gain Gamma_33 for da2 (1/m2)." causality="parameter" variability="tunable" initial="exact" unit="1/m2" min="0.0" max="1000000000000000.0" start="1.0"/>
    <Float64 name="theta1_max" valueReference="37" description="Projection bound |theta_hat1| &lt;= theta1_max (1/s3)." causality="parameter" variability="fixed" initial="exact" unit="1/s3" min="0.0" max="1000000000000000.0" start="4000000.0"/>
    <Float64 name="theta2_max" valueReference="38" description="Projection bound |theta_hat2| &lt;= theta2_max (1/s2)." causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="1000000000000.0" start="10000.0"/>
    <Float64 name="theta3_max" valueReference="39" description="Projection bound |theta_hat3| &lt;= theta3_max (1/s)." causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000000000.0" start="200.0"/>
    <Float64 name="time" valueReference="40" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies="0 1 2 3 4 5 6 15 16 17 18 19 20 21 22 23 24 25 26 27 31 32 33 34 35 36 37 38 39"/>
    <InitialUnknown valueReference="8" dependencies="0 4 15 16 17 18 19 20 21 22 23 24 25 26 27 31 32 33 34 35 36 37 38 39"/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 3 4 5 6 15 16 17 18 19 20 21 22 23 24 25 26 27 31 32 33 34 35 36 37 38 39"/>
    <InitialUnknown valueReference="28" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 31 32 33 34 35 36 37 38 39"/>
    <InitialUnknown valueReference="29" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 31 32 33 34 35 36 37 38 39"/>
    <InitialUnknown valueReference="30" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 31 32 33 34 35 36 37 38 39"/>
  </ModelStructure>
</fmiModelDescription>
