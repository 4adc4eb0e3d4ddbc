<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oil temperature source" guid="{3b798fed-53e6-47de-e552-27f96167d0b4}" description="Oil temperature of a rig, constant or with a sinusoidal swing: T = value + amplitude sin(2 pi t / period), in K" generationTool="fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="oil_temperature" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="temperature" valueReference="0" description="Oil temperature T (K, display degC)." causality="output" variability="continuous" initial="calculated">
      <Real unit="K" nominal="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="value" valueReference="1" description="Mean temperature (K)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="173.15" max="573.15" start="303.15"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude" valueReference="2" description="Amplitude of the sinusoidal swing (K); 0 = constant." causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="3" description="Period of the swing (s)." causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="1000000000.0" start="60.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="2 3 4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
