<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HapticFeedback" guid="{3f46edcf-24a3-4282-3319-6b5aefdd88b1}" description="Haptic feedback of Masone &amp; Stegagno (JIRS 2021), Eq. 47: the device wrench tau_HD from its velocity and the mismatch between commanded and measured payload twist: tau_HD = -k_1 q_dot - k_2 ([p_dot_hmn; omega_hmn] - [p_dot; omega]), F_W" author="the acts-cosim authors" version="0.1.0" copyright="Copyright the acts-cosim authors" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" generationDateAndTime="2026-12-17T21:34:31Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HapticFeedback" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events and information messages"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.002"/>
  <ModelVariables>
    <ScalarVariable name="haptic.k1" valueReference="0" description="Eq. 47 damping k_1 &gt;= 0" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.k2" valueReference="1" description="Eq. 47 mismatch gain k_2 &gt; 0" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[1]" valueReference="2" description="haptic device tip velocity q_dot[1] (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[2]" valueReference="3" description="haptic device tip velocity q_dot[2] (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[3]" valueReference="4" description="haptic device tip velocity q_dot[3] (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[4]" valueReference="5" description="haptic device tip velocity q_dot[4] (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[5]" valueReference="6" description="haptic device tip velocity q_dot[5] (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[6]" valueReference="7" description="haptic device tip velocity q_dot[6] (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_dot_hmn[1]" valueReference="8" description="operator's commanded payload velocity p_dot_hmn, x, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_dot_hmn[2]" valueReference="9" description="operator's commanded payload velocity p_dot_hmn, y, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_dot_hmn[3]" valueReference="10" description="operator's commanded payload velocity p_dot_hmn, z, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hmn[1]" valueReference="11" description="operator's commanded payload angular velocity omega_hmn, x, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hmn[2]" valueReference="12" description="operator's commanded payload angular velocity omega_hmn, y, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hmn[3]" valueReference="13" description="operator's commanded payload angular velocity omega_hmn, z, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.v[1]" valueReference="14" description="measured payload velocity p_dot, x, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.v[2]" valueReference="15" description="measured payload velocity p_dot, y, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.v[3]" valueReference="16" description="measured payload velocity p_dot, z, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.omega[1]" valueReference="17" description="measured payload angular velocity omega, x, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.omega[2]" valueReference="18" description="measured payload angular velocity omega, y, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.omega[3]" valueReference="19" description="measured payload angular velocity omega, z, F_W (Eq. 47)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[1]" valueReference="20" description="haptic wrench tau_HD (Eq. 47), force x" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[2]" valueReference="21" description="haptic wrench tau_HD (Eq. 47), force y" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[3]" valueReference="22" description="haptic wrench tau_HD (Eq. 47), force z" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[4]" valueReference="23" description="haptic wrench tau_HD (Eq. 47), torque x" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[5]" valueReference="24" description="haptic wrench tau_HD (Eq. 47), torque y" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[6]" valueReference="25" description="haptic wrench tau_HD (Eq. 47), torque z" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="3 9 15"/>
      <Unknown index="22" dependencies="4 10 16"/>
      <Unknown index="23" dependencies="5 11 17"/>
      <Unknown index="24" dependencies="6 12 18"/>
      <Unknown index="25" dependencies="7 13 19"/>
      <Unknown index="26" dependencies="8 14 20"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
