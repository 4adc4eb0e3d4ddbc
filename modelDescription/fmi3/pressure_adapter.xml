<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Pressure adapter (servo load pressure &lt;-&gt; cylinder chamber pressures)" instantiationToken="{7e29437d-8b9e-f4ef-8ff6-95c2fe8fee6e}" description="p_load = p1 - area_ratio p2; pa, pb = p_t + (p_s - p_t +/- p_load_in)/2: lets a seed-002 servo controller run on the seed-004 cylinder and back" generationTool="fmu-core 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="pressure_adapter" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="p1" valueReference="0" description="Cap-side chamber pressure p1 of a differential cylinder (Pa)." causality="input" variability="continuous" unit="Pa" start="0.0"/>
    <Float64 name="p2" valueReference="1" description="Rod-side chamber pressure p2 of a differential cylinder (Pa)." causality="input" variability="continuous" unit="Pa" start="0.0"/>
    <Float64 name="p_load_in" valueReference="2" description="Load pressure P_L of a symmetric ram (Pa)." causality="input" variability="continuous" unit="Pa" start="0.0"/>
    <Float64 name="p_load" valueReference="3" description="Load pressure seen by a symmetric-ram controller, p1 − area_ratio · p2 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="pa" valueReference="4" description="Chamber A pressure of the symmetric ram, p_t + (p_s − p_t + p_load_in)/2 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="pb" valueReference="5" description="Chamber B pressure of the symmetric ram, p_t + (p_s − p_t − p_load_in)/2 (Pa)." causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="area_ratio" valueReference="6" description="Area ratio A2/A1 of the differential cylinder (1); 1 = symmetric." causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="10.0" start="1.0"/>
    <Float64 name="p_s" valueReference="7" description="Supply pressure of the symmetric ram&apos;s valve (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="1000000000.0" start="21000000.0"/>
    <Float64 name="p_t" valueReference="8" description="Tank pressure of the symmetric ram&apos;s valve (Pa)." causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" max="1000000000.0" start="0.0"/>
    <Float64 name="time" valueReference="9" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="0 1" dependenciesKind="constant fixed"/>
    <Output valueReference="4" dependencies="2" dependenciesKind="constant"/>
    <Output valueReference="5" dependencies="2" dependenciesKind="constant"/>
    <InitialUnknown valueReference="3" dependencies="0 1 6 7 8"/>
    <InitialUnknown valueReference="4" dependencies="2 6 7 8"/>
    <InitialUnknown valueReference="5" dependencies="2 6 7 8"/>
  </ModelStructure>
</fmiModelDescription>
