<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written Co-Simulation description that uses every element and attribute of FMI 2.0. -->
<fmiModelDescription
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  fmiVersion="2.0"
  modelName="acts.full"
  guid="{01234567-89ab-cdef-0123-456789abcdef}"
  description="All elements &amp; attributes: &lt;every&gt; one, &quot;quoted&quot; and &apos;single&apos;"
  author="ACTS project"
  version="1.2.3"
  copyright="Copyright (c) 2026 ACTS"
  license="MIT OR Apache-2.0"
  generationTool="hand"
  generationDateAndTime="2026-12-13T12:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="acts_full"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles>
      <File name="all.c"/>
      <File name="sub/extra.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
      <DisplayUnit name="kN" factor="0.001" offset="0"/>
      <DisplayUnit name="mN" factor="1e3"/>
    </Unit>
    <Unit name="degC">
      <BaseUnit K="1" offset="273.15"/>
    </Unit>
    <Unit name="dimensionless"/>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Force" description="cable tension t_i">
      <Real quantity="Force" unit="N" displayUnit="kN" relativeQuantity="false" min="0" max="INF" nominal="10" unbounded="false"/>
    </SimpleType>
    <SimpleType name="Count">
      <Integer quantity="Count" min="0" max="2147483647"/>
    </SimpleType>
    <SimpleType name="Flag">
      <Boolean/>
    </SimpleType>
    <SimpleType name="Text">
      <String/>
    </SimpleType>
    <SimpleType name="Mode" description="operating mode">
      <Enumeration quantity="Mode">
        <Item name="idle" value="1" description="rotors off"/>
        <Item name="hover" value="2"/>
        <Item name="transport" value="-3" description="moving the load"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logAll" description="everything"/>
    <Category name="logError"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10" tolerance="1E-6" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="acts"><acts:settings xmlns:acts="urn:acts" mode="fast">
      <acts:gain k="2.5"/>  <!-- a comment kept verbatim -->
      text &amp; more
    </acts:settings></Tool>
    <Tool name="empty"/>
  </VendorAnnotations>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="u.f[1]" valueReference="1" description="force input" causality="input" variability="continuous" canHandleMultipleSetPerTimeInstant="false">
      <Real declaredType="Force" quantity="Force" unit="N" displayUnit="mN" relativeQuantity="true" min="-1.5e3" max="1.5E+3" nominal="100" unbounded="true" start="0"/>
      <Annotations>
        <Tool name="acts"><acts:port xmlns:acts="urn:acts" side="left"/></Tool>
        <Tool name="other"/>
      </Annotations>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="x" valueReference="3" causality="local" variability="continuous" initial="exact">
      <Real start="-1" reinit="false"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="der(x)" valueReference="4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="4" reinit="1"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <Integer declaredType="Count" quantity="Count" min="1" max="8" start="4"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="enabled" valueReference="0" causality="parameter" variability="tunable">
      <Boolean declaredType="Flag" start="true"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed">
      <String declaredType="Text" start="  two spaces &amp; &lt;tag&gt;"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="mode" valueReference="1" causality="parameter" variability="tunable">
      <Enumeration declaredType="Mode" quantity="Mode" min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="mode_out" valueReference="2" causality="calculatedParameter" variability="fixed" initial="approx">
      <Enumeration declaredType="Mode" start="1"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="c" valueReference="5" causality="output" variability="constant" initial="exact">
      <Real start="3.141592653589793"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="flag_out" valueReference="1" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="2 4" dependenciesKind="dependent fixed"/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="6  9" dependenciesKind="constant dependent"/>
      <Unknown index="12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
