<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PythonSlave" guid="f34d3b9c-f70b-11f1-b429-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-13T15:43:32+00:00" variableNamingConvention="structured" description="Fixture with Real, Integer, Boolean and String variables &amp; entities &lt;x&gt;" author="ACTS test">
	<CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="PythonSlave" canNotUseMemoryManagementFunctions="true"/>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
		<Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
		<Category name="logStatusError" description="Log messages with fmi2Error status."/>
		<Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<ModelVariables>
		<ScalarVariable name="gain" valueReference="0" description="gain k" causality="parameter" variability="tunable">
			<Real start="2.5"/>
		</ScalarVariable>
		<ScalarVariable name="u" valueReference="1" causality="input">
			<Real start="0"/>
		</ScalarVariable>
		<ScalarVariable name="y" valueReference="2" causality="output">
			<Real/>
		</ScalarVariable>
		<ScalarVariable name="count" valueReference="3" causality="parameter" variability="fixed">
			<Integer start="3"/>
		</ScalarVariable>
		<ScalarVariable name="enabled" valueReference="4" causality="parameter" variability="tunable">
			<Boolean start="true"/>
		</ScalarVariable>
		<ScalarVariable name="label" valueReference="5" causality="parameter" variability="fixed">
			<String start="hello"/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="3"/>
		</Outputs>
	</ModelStructure>
</fmiModelDescription>
