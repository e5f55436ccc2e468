<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Discard" guid="969c6a5e-fa4d-11f1-9024-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-17T19:10:57+00:00" variableNamingConvention="structured" description="discards the step across t_discard" author="acts">
	<CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="Discard" canNotUseMemoryManagementFunctions="true"/>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
		<Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
		<Category name="logStatusError" description="Log messages with fmi2Error status."/>
		<Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<ModelVariables>
		<ScalarVariable name="t_discard" valueReference="0" causality="parameter" variability="fixed">
			<Real start="0.5"/>
		</ScalarVariable>
		<ScalarVariable name="y" valueReference="1" causality="output">
			<Real/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="2"/>
		</Outputs>
	</ModelStructure>
</fmiModelDescription>
