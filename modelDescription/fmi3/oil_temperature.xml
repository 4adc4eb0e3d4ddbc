<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Oil temperature source" instantiationToken="{3b798fed-53e6-47de-e552-27f96167d0b4}" description="Oil temperature of a rig, constant or with a sinusoidal swing: T = value + amplitude sin(2 pi t / period), in K" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="oil_temperature" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" offset="-273.15"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="temperature" valueReference="0" description="Oil temperature T (K, display degC)." causality="output" variability="continuous" initial="calculated" unit="K" nominal="300.0"/>
    <Float64 name="value" valueReference="1" description="Mean temperature (K)." causality="parameter" variability="fixed" initial="exact" unit="K" min="173.15" max="573.15" start="303.15"/>
    <Float64 name="amplitude" valueReference="2" description="Amplitude of the sinusoidal swing (K); 0 = constant." causality="parameter" variability="fixed" initial="exact" unit="K" min="0.0" max="100.0" start="0.0"/>
    <Float64 name="period" valueReference="3" description="Period of the swing (s)." causality="parameter" variability="fixed" initial="exact" unit="s" min="0.001" max="1000000000.0" start="60.0"/>
    <Float64 name="time" valueReference="4" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="1 2 3"/>
  </ModelStructure>
</fmiModelDescription>
