<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Joint reference of a planned excavator motion" instantiationToken="{4c809b20-5204-e986-067f-55b5f83828f0}" description="Boom, stick and bucket reference angles from a CSV table (default: the planned ISSA trench of seed 000) with their first three derivatives, in rad" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="joint_reference" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="6.253" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="x_d_boom" valueReference="0" description="Boom reference angle (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="x_d_dot_boom" valueReference="1" description="Boom reference rate (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="x_d_ddot_boom" valueReference="2" description="Boom reference acceleration (rad/s2)." causality="output" variability="continuous" initial="calculated" unit="rad/s2" nominal="0.1"/>
    <Float64 name="x_d_dddot_boom" valueReference="3" description="Boom reference jerk (rad/s3)." causality="output" variability="continuous" initial="calculated" unit="rad/s3" nominal="1.0"/>
    <Float64 name="x_d_stick" valueReference="4" description="Stick reference angle (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="x_d_dot_stick" valueReference="5" description="Stick reference rate (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="x_d_ddot_stick" valueReference="6" description="Stick reference acceleration (rad/s2)." causality="output" variability="continuous" initial="calculated" unit="rad/s2" nominal="0.1"/>
    <Float64 name="x_d_dddot_stick" valueReference="7" description="Stick reference jerk (rad/s3)." causality="output" variability="continuous" initial="calculated" unit="rad/s3" nominal="1.0"/>
    <Float64 name="x_d_bucket" valueReference="8" description="Bucket reference angle (rad)." causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="x_d_dot_bucket" valueReference="9" description="Bucket reference rate (rad/s)." causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.1"/>
    <Float64 name="x_d_ddot_bucket" valueReference="10" description="Bucket reference acceleration (rad/s2)." causality="output" variability="continuous" initial="calculated" unit="rad/s2" nominal="0.1"/>
    <Float64 name="x_d_dddot_bucket" valueReference="11" description="Bucket reference jerk (rad/s3)." causality="output" variability="continuous" initial="calculated" unit="rad/s3" nominal="1.0"/>
    <String name="table_file" valueReference="12" description="CSV file of the motion, relative to the FMU&apos;s resources folder (trench_issa.csv, trench_ssa.csv are shipped) or absolute; angles in rad." causality="parameter" variability="fixed" initial="exact">
      <Start value="trench_issa.csv"/>
    </String>
    <String name="column_boom" valueReference="13" description="Column of the boom angle, by header name or number (1 = first after time)." causality="parameter" variability="fixed" initial="exact">
      <Start value="boom"/>
    </String>
    <String name="column_stick" valueReference="14" description="Column of the stick angle." causality="parameter" variability="fixed" initial="exact">
      <Start value="stick"/>
    </String>
    <String name="column_bucket" valueReference="15" description="Column of the bucket angle." causality="parameter" variability="fixed" initial="exact">
      <Start value="bucket"/>
    </String>
    <Int32 name="interpolation" valueReference="16" description="Interpolation: 0 = linear, 1 = natural cubic spline, 2 = monotone cubic." causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="1"/>
    <Float64 name="time_scale" valueReference="17" description="Time scale of the motion: the table&apos;s instant t_table is t / time_scale, so 2 plays the planned motion at half speed (1)." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="time" valueReference="18" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="1" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="2" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="3" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="4" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="5" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="6" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="7" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="8" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="9" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="10" dependencies="12 13 14 15 16 17"/>
    <InitialUnknown valueReference="11" dependencies="12 13 14 15 16 17"/>
  </ModelStructure>
</fmiModelDescription>
