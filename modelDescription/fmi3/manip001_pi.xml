<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed 001 PI manipulator controller (C1)" instantiationToken="{c323f273-e6f1-c439-ecdf-b83b557889ec}" description="Controller C1 of seed 001: a sampled PI per joint, kP = diag(55, 85) V/rad, kI = diag(35, 75) V/(rad.s), +/-10 V, conditional-integration anti-windup, 10 ms sampling" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="manip001_pi" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="V/rad">
      <BaseUnit kg="1" m="2" s="-3" A="-1" rad="-1"/>
    </Unit>
    <Unit name="V/(rad.s)">
      <BaseUnit kg="1" m="2" s="-4" A="-1" rad="-1"/>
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
    <Float64 name="u_i1" valueReference="22" description="Integral part of the boom command (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="u_i2" valueReference="23" description="Integral part of the arm command (V)." causality="local" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="kp1" valueReference="24" description="Boom proportional gain k_P,1 (V/rad), Sec. 5." causality="parameter" variability="tunable" initial="exact" unit="V/rad" min="0.0" max="1000000.0" start="55.0"/>
    <Float64 name="kp2" valueReference="25" description="Arm proportional gain k_P,2 (V/rad), Sec. 5." causality="parameter" variability="tunable" initial="exact" unit="V/rad" min="0.0" max="1000000.0" start="85.0"/>
    <Float64 name="ki1" valueReference="26" description="Boom integral gain k_I,1 (V/(rad.s)), Sec. 5." causality="parameter" variability="tunable" initial="exact" unit="V/(rad.s)" min="0.0" max="1000000.0" start="35.0"/>
    <Float64 name="ki2" valueReference="27" description="Arm integral gain k_I,2 (V/(rad.s)), Sec. 5." causality="parameter" variability="tunable" initial="exact" unit="V/(rad.s)" min="0.0" max="1000000.0" start="75.0"/>
    <Int32 name="sign1" valueReference="28" description="Sign of the boom cylinder&apos;s lever (+1: a positive command raises q1)." causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="1"/>
    <Int32 name="sign2" valueReference="29" description="Sign of the arm cylinder&apos;s lever (-1: a positive command lowers q2)." causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="-1"/>
    <Float64 name="ts" valueReference="30" description="Sample time ts (s), Sec. 5: 10 ms; 0 = every communication point." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.01"/>
    <Boolean name="anti_windup" valueReference="31" description="Anti-windup by conditional integration." causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Float64 name="time" valueReference="32" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies="0 6 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="15" dependencies="3 7 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="16" dependencies="0 6 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="17" dependencies="3 7 24 25 26 27 28 29 30 31"/>
  </ModelStructure>
</fmiModelDescription>
