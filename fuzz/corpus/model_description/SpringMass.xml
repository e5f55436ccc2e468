<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SpringMass" guid="96efed0a-fa4d-11f1-bc32-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-17T19:10:57+00:00" variableNamingConvention="structured" description="one mass of a split two-mass spring" author="acts">
	<CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="SpringMass" canNotUseMemoryManagementFunctions="true"/>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
		<Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
		<Category name="logStatusError" description="Log messages with fmi2Error status."/>
		<Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<ModelVariables>
		<ScalarVariable name="m" valueReference="0" causality="parameter" variability="fixed">
			<Real start="1"/>
		</ScalarVariable>
		<ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed">
			<Real start="4"/>
		</ScalarVariable>
		<ScalarVariable name="x0" valueReference="2" causality="parameter" variability="fixed">
			<Real start="1"/>
		</ScalarVariable>
		<ScalarVariable name="x" valueReference="3" causality="output">
			<Real/>
		</ScalarVariable>
		<ScalarVariable name="v" valueReference="4" causality="output">
			<Real/>
		</ScalarVariable>
		<ScalarVariable name="x_other" valueReference="5" causality="input">
			<Real start="0"/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="4"/>
			<Unknown index="5"/>
		</Outputs>
	</ModelStructure>
</fmiModelDescription>
