<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Reference signal generator" guid="{50fabce2-f736-21c6-09a7-3c44ea525b86}" description="Reference r(t) with its first three derivatives: sum of sines, smooth point-to-point motion, or an interpolated CSV table" generationTool="fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="reference" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="r" valueReference="0" description="Reference r (m; the unit of the consumer&apos;s position input)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="r_dot" valueReference="1" description="First derivative dr/dt (m/s)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="r_ddot" valueReference="2" description="Second derivative (m/s2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="r_dddot" valueReference="3" description="Third derivative (m/s3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="4" description="Signal mode: 0 = sum of sines, 1 = smooth point-to-point, 2 = table from a CSV file." causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="offset" valueReference="5" description="Constant added to the signal of every mode (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude1" valueReference="6" description="Amplitude of sine 1 (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="omega1" valueReference="7" description="Angular frequency of sine 1 (rad/s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="15.707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="phase1" valueReference="8" description="Phase of sine 1 (rad)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude2" valueReference="9" description="Amplitude of sine 2 (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega2" valueReference="10" description="Angular frequency of sine 2 (rad/s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase2" valueReference="11" description="Phase of sine 2 (rad)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude3" valueReference="12" description="Amplitude of sine 3 (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega3" valueReference="13" description="Angular frequency of sine 3 (rad/s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase3" valueReference="14" description="Phase of sine 3 (rad)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude4" valueReference="15" description="Amplitude of sine 4 (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega4" valueReference="16" description="Angular frequency of sine 4 (rad/s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase4" valueReference="17" description="Phase of sine 4 (rad)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_start" valueReference="18" description="Point-to-point: start position, held before t_start (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_end" valueReference="19" description="Point-to-point: end position (m)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_start" valueReference="20" description="Point-to-point: time the first motion starts (s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="21" description="Point-to-point: duration of each motion (s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="hold" valueReference="22" description="Point-to-point: time held at p_end before returning, and with repeat at p_start before the next motion (s). A one-way motion is a hold longer than the run." causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="repeat" valueReference="23" description="Point-to-point: repeat the cycle (period 2*(duration + hold)); otherwise stay at p_start after the return." causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="table_file" valueReference="24" description="Table: CSV file, relative to the FMU&apos;s resources folder (or absolute). Header row of column names, then rows of numbers separated by commas; first column time (s), strictly increasing; blank lines and lines starting with # are skipped." causality="parameter" variability="fixed" initial="exact">
      <String start="table.csv"/>
    </ScalarVariable>
    <ScalarVariable name="table_column" valueReference="25" description="Table: the data column, by header name, or by number (1 = the first column after time); empty = 1." causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="interpolation" valueReference="26" description="Table: interpolation, 0 = linear, 1 = natural cubic spline, 2 = monotone cubic." causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="table_scale" valueReference="27" description="Table: factor from the column&apos;s unit to the output unit (e.g. 0.001 for mm to m)." causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="2" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="3" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="4" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
