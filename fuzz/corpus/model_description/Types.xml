<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Types" guid="970850b6-fa4d-11f1-b283-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-17T19:10:57+00:00" variableNamingConvention="structured" description="non-Real variables" author="acts">
	<CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="Types" canNotUseMemoryManagementFunctions="true"/>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
		<Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
		<Category name="logStatusError" description="Log messages with fmi2Error status."/>
		<Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<ModelVariables>
		<ScalarVariable name="i_in" valueReference="0" causality="input" variability="discrete">
			<Integer start="0"/>
		</ScalarVariable>
		<ScalarVariable name="b_in" valueReference="1" causality="input" variability="discrete">
			<Boolean start="false"/>
		</ScalarVariable>
		<ScalarVariable name="s_in" valueReference="2" causality="input" variability="discrete">
			<String start=""/>
		</ScalarVariable>
		<ScalarVariable name="count" valueReference="3" causality="output" variability="discrete">
			<Integer/>
		</ScalarVariable>
		<ScalarVariable name="i_out" valueReference="4" causality="output" variability="discrete">
			<Integer/>
		</ScalarVariable>
		<ScalarVariable name="b_out" valueReference="5" causality="output" variability="discrete">
			<Boolean/>
		</ScalarVariable>
		<ScalarVariable name="s_out" valueReference="6" causality="output" variability="discrete">
			<String/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="4"/>
			<Unknown index="5"/>
			<Unknown index="6"/>
			<Unknown index="7"/>
		</Outputs>
	</ModelStructure>
</fmiModelDescription>
