<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="InputShaper" guid="{8c9d78b4-55bc-f1cc-a8bb-172032e116d0}" description="Input shaper of Masone &amp; Stegagno (JIRS 2021), Appendix A: double low-pass filter, saturated tracking (Eq. 48) and bang-bang range limit (Eq. 49)" author="the acts-cosim authors" version="0.1.0" copyright="Copyright the acts-cosim authors" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" generationDateAndTime="2026-12-17T21:34:31Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="InputShaper" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events and information messages"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="k_r" valueReference="0" description="Eq. 48 tracking gain k_r" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="V" valueReference="1" description="velocity limit V: ||v_ref|| &lt;= V" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="A" valueReference="2" description="acceleration limit A: ||a_ref|| &lt;= A" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="3" description="time constant of each first-order stage of the v_cmd filter" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="4" description="internal sample time of both shapers" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="x_0[1]" valueReference="5" description="initial shaped position x_ref(t_0)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_0[2]" valueReference="6" description="initial shaped position x_ref(t_0)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_0[3]" valueReference="7" description="initial shaped position x_ref(t_0)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_eta" valueReference="8" description="Eq. 49 tracking gain k_eta" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_min" valueReference="9" description="lower elevation limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="eta_max" valueReference="10" description="upper elevation limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="1.3089969389957472"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot_max" valueReference="11" description="elevation rate limit" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="eta_ddot_max" valueReference="12" description="elevation acceleration limit, also the braking deceleration" causality="parameter" variability="fixed">
      <Real unit="rad/s2" displayUnit="deg/s2" min="0.0" start="0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="tau_eta" valueReference="13" description="time constant of each first-order stage of the eta filter" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="eta_0" valueReference="14" description="initial desired elevation eta_des(t_0)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd[1]" valueReference="15" description="velocity command (the DIB output), world frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd[2]" valueReference="16" description="velocity command (the DIB output), world frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd[3]" valueReference="17" description="velocity command (the DIB output), world frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot_cmd" valueReference="18" description="elevation rate command of the operator" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[1]" valueReference="19" description="shaped position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[1]" valueReference="20" description="shaped velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref[1]" valueReference="21" description="shaped acceleration" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[2]" valueReference="22" description="shaped position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[2]" valueReference="23" description="shaped velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref[2]" valueReference="24" description="shaped acceleration" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref[3]" valueReference="25" description="shaped position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref[3]" valueReference="26" description="shaped velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref[3]" valueReference="27" description="shaped acceleration" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="eta_des" valueReference="28" description="desired elevation" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot_des" valueReference="29" description="desired elevation rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="eta_ddot_des" valueReference="30" description="desired elevation acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
