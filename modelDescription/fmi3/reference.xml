<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Reference signal generator" instantiationToken="{50fabce2-f736-21c6-09a7-3c44ea525b86}" description="Reference r(t) with its first three derivatives: sum of sines, smooth point-to-point motion, or an interpolated CSV table" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="reference" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="r" valueReference="0" description="Reference r (m; the unit of the consumer&apos;s position input)." causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.01"/>
    <Float64 name="r_dot" valueReference="1" description="First derivative dr/dt (m/s)." causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1"/>
    <Float64 name="r_ddot" valueReference="2" description="Second derivative (m/s2)." causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="r_dddot" valueReference="3" description="Third derivative (m/s3)." causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Int32 name="mode" valueReference="4" description="Signal mode: 0 = sum of sines, 1 = smooth point-to-point, 2 = table from a CSV file." causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="offset" valueReference="5" description="Constant added to the signal of every mode (m)." causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="amplitude1" valueReference="6" description="Amplitude of sine 1 (m)." causality="parameter" variability="fixed" initial="exact" unit="m" start="0.06"/>
    <Float64 name="omega1" valueReference="7" description="Angular frequency of sine 1 (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="15.707963267948966"/>
    <Float64 name="phase1" valueReference="8" description="Phase of sine 1 (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="amplitude2" valueReference="9" description="Amplitude of sine 2 (m)." causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="omega2" valueReference="10" description="Angular frequency of sine 2 (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="phase2" valueReference="11" description="Phase of sine 2 (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="amplitude3" valueReference="12" description="Amplitude of sine 3 (m)." causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="omega3" valueReference="13" description="Angular frequency of sine 3 (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="phase3" valueReference="14" description="Phase of sine 3 (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="amplitude4" valueReference="15" description="Amplitude of sine 4 (m)." causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="omega4" valueReference="16" description="Angular frequency of sine 4 (rad/s)." causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="phase4" valueReference="17" description="Phase of sine 4 (rad)." causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="p_start" valueReference="18" description="Point-to-point: start position, held before t_start (m)." causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="p_end" valueReference="19" description="Point-to-point: end position (m)." causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="t_start" valueReference="20" description="Point-to-point: time the first motion starts (s)." causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="duration" valueReference="21" description="Point-to-point: duration of each motion (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="1000000000.0" start="1.0"/>
    <Float64 name="hold" valueReference="22" description="Point-to-point: time held at p_end before returning, and with repeat at p_start before the next motion (s). A one-way motion is a hold longer than the run." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000000000000.0" start="1.0"/>
    <Boolean name="repeat" valueReference="23" description="Point-to-point: repeat the cycle (period 2*(duration + hold)); otherwise stay at p_start after the return." causality="parameter" variability="fixed" initial="exact" start="false"/>
    <String name="table_file" valueReference="24" description="Table: CSV file, relative to the FMU&apos;s resources folder (or absolute). Header row of column names, then rows of numbers separated by commas; first column time (s), strictly increasing; blank lines and lines starting with # are skipped." causality="parameter" variability="fixed" initial="exact">
      <Start value="table.csv"/>
    </String>
    <String name="table_column" valueReference="25" description="Table: the data column, by header name, or by number (1 = the first column after time); empty = 1." causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Int32 name="interpolation" valueReference="26" description="Table: interpolation, 0 = linear, 1 = natural cubic spline, 2 = monotone cubic." causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="1"/>
    <Float64 name="table_scale" valueReference="27" description="Table: factor from the column&apos;s unit to the output unit (e.g. 0.001 for mm to m)." causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="time" valueReference="28" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="1" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="2" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
    <InitialUnknown valueReference="3" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
  </ModelStructure>
</fmiModelDescription>
