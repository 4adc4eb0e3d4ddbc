<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Joint reference of a planned excavator motion" guid="{4c809b20-5204-e986-067f-55b5f83828f0}" description="Boom, stick and bucket reference angles from a CSV table (default: the planned ISSA trench of seed 000) with their first three derivatives, in rad" generationTool="fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="joint_reference" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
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
  <DefaultExperiment startTime="0.0" stopTime="6.253" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="x_d_boom" valueReference="0" description="Boom reference angle (rad)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_dot_boom" valueReference="1" description="Boom reference rate (rad/s)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_ddot_boom" valueReference="2" description="Boom reference acceleration (rad/s2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_dddot_boom" valueReference="3" description="Boom reference jerk (rad/s3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_stick" valueReference="4" description="Stick reference angle (rad)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_dot_stick" valueReference="5" description="Stick reference rate (rad/s)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_ddot_stick" valueReference="6" description="Stick reference acceleration (rad/s2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_dddot_stick" valueReference="7" description="Stick reference jerk (rad/s3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_bucket" valueReference="8" description="Bucket reference angle (rad)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_dot_bucket" valueReference="9" description="Bucket reference rate (rad/s)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_ddot_bucket" valueReference="10" description="Bucket reference acceleration (rad/s2)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="x_d_dddot_bucket" valueReference="11" description="Bucket reference jerk (rad/s3)." causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="table_file" valueReference="12" description="CSV file of the motion, relative to the FMU&apos;s resources folder (trench_issa.csv, trench_ssa.csv are shipped) or absolute; angles in rad." causality="parameter" variability="fixed" initial="exact">
      <String start="trench_issa.csv"/>
    </ScalarVariable>
    <ScalarVariable name="column_boom" valueReference="13" description="Column of the boom angle, by header name or number (1 = first after time)." causality="parameter" variability="fixed" initial="exact">
      <String start="boom"/>
    </ScalarVariable>
    <ScalarVariable name="column_stick" valueReference="14" description="Column of the stick angle." causality="parameter" variability="fixed" initial="exact">
      <String start="stick"/>
    </ScalarVariable>
    <ScalarVariable name="column_bucket" valueReference="15" description="Column of the bucket angle." causality="parameter" variability="fixed" initial="exact">
      <String start="bucket"/>
    </ScalarVariable>
    <ScalarVariable name="interpolation" valueReference="16" description="Interpolation: 0 = linear, 1 = natural cubic spline, 2 = monotone cubic." causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="time_scale" valueReference="17" description="Time scale of the motion: the table&apos;s instant t_table is t / time_scale, so 2 plays the planned motion at half speed (1)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="13 14 15 16 17 18"/>
      <Unknown index="2" dependencies="13 14 15 16 17 18"/>
      <Unknown index="3" dependencies="13 14 15 16 17 18"/>
      <Unknown index="4" dependencies="13 14 15 16 17 18"/>
      <Unknown index="5" dependencies="13 14 15 16 17 18"/>
      <Unknown index="6" dependencies="13 14 15 16 17 18"/>
      <Unknown index="7" dependencies="13 14 15 16 17 18"/>
      <Unknown index="8" dependencies="13 14 15 16 17 18"/>
      <Unknown index="9" dependencies="13 14 15 16 17 18"/>
      <Unknown index="10" dependencies="13 14 15 16 17 18"/>
      <Unknown index="11" dependencies="13 14 15 16 17 18"/>
      <Unknown index="12" dependencies="13 14 15 16 17 18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
