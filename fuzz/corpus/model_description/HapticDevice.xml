<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HapticDevice" guid="{825583cb-e054-bc4d-265a-6527ae314e3f}" description="Actuated input device of Masone &amp; Stegagno (JIRS 2021), Section 4.4 and 5: a Phantom Omni's three actuated axes (Eq. 45), the scaling to the operator's command (Eq. 46) and the stylus buttons" author="the acts-cosim authors" version="0.1.0" copyright="Copyright the acts-cosim authors" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" generationDateAndTime="2026-12-17T21:34:31Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HapticDevice" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/(m.s)">
      <BaseUnit m="-1" s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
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
    <ScalarVariable name="B[1]" valueReference="0" description="Eq. 45 apparent mass at the tip, diagonal of B_HD (Phantom Omni: about 45 g)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="B[2]" valueReference="1" description="Eq. 45 apparent mass at the tip, diagonal of B_HD (Phantom Omni: about 45 g)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="B[3]" valueReference="2" description="Eq. 45 apparent mass at the tip, diagonal of B_HD (Phantom Omni: about 45 g)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="D[1]" valueReference="3" description="Eq. 45 viscous damping, diagonal (chosen: B/D = 22.5 ms)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="D[2]" valueReference="4" description="Eq. 45 viscous damping, diagonal (chosen: B/D = 22.5 ms)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="D[3]" valueReference="5" description="Eq. 45 viscous damping, diagonal (chosen: B/D = 22.5 ms)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[1]" valueReference="6" description="workspace half-extent, F_HD (Phantom Omni: 160 W x 120 H x 70 D mm)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[2]" valueReference="7" description="workspace half-extent, F_HD (Phantom Omni: 160 W x 120 H x 70 D mm)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[3]" valueReference="8" description="workspace half-extent, F_HD (Phantom Omni: 160 W x 120 H x 70 D mm)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.035"/>
    </ScalarVariable>
    <ScalarVariable name="tau_peak" valueReference="9" description="peak rendered force per axis (Phantom Omni: 3.3 N)" causality="parameter" variability="fixed">
      <Real unit="N" min="0.0" start="3.3"/>
    </ScalarVariable>
    <ScalarVariable name="dt_max" valueReference="10" description="longest internal integration step (the Omni's 1 kHz servo loop)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q_0[1]" valueReference="11" description="initial tip position q(t_0), F_HD, inside the workspace" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_0[2]" valueReference="12" description="initial tip position q(t_0), F_HD, inside the workspace" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_0[3]" valueReference="13" description="initial tip position q(t_0), F_HD, inside the workspace" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_trn[1]" valueReference="14" description="Eq. 46 translation scaling: hmn.v = lambda_trn q (mode 0)" causality="parameter" variability="tunable">
      <Real unit="1/s" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_trn[2]" valueReference="15" description="Eq. 46 translation scaling: hmn.v = lambda_trn q (mode 0)" causality="parameter" variability="tunable">
      <Real unit="1/s" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_trn[3]" valueReference="16" description="Eq. 46 translation scaling: hmn.v = lambda_trn q (mode 0)" causality="parameter" variability="tunable">
      <Real unit="1/s" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_rot[1]" valueReference="17" description="Eq. 46 rotation scaling: hmn.rpy_rate = lambda_rot q (mode 1)" causality="parameter" variability="tunable">
      <Real unit="rad/(m.s)" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_rot[2]" valueReference="18" description="Eq. 46 rotation scaling: hmn.rpy_rate = lambda_rot q (mode 1)" causality="parameter" variability="tunable">
      <Real unit="rad/(m.s)" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_rot[3]" valueReference="19" description="Eq. 46 rotation scaling: hmn.rpy_rate = lambda_rot q (mode 1)" causality="parameter" variability="tunable">
      <Real unit="rad/(m.s)" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="eta_rate_button" valueReference="20" description="elevation rate of a pressed stylus button (the paper's Section 5: 0.1 rad/s)" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="deg/s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="hand.f[1]" valueReference="21" description="the operator's hand force on the stylus f_HD, F_HD" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hand.f[2]" valueReference="22" description="the operator's hand force on the stylus f_HD, F_HD" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hand.f[3]" valueReference="23" description="the operator's hand force on the stylus f_HD, F_HD" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[1]" valueReference="24" description="Eq. 47 feedback command tau_HD, translational part: rendered on the three axes in mode 0" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[2]" valueReference="25" description="Eq. 47 feedback command tau_HD, translational part: rendered on the three axes in mode 0" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[3]" valueReference="26" description="Eq. 47 feedback command tau_HD, translational part: rendered on the three axes in mode 0" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[4]" valueReference="27" description="Eq. 47 feedback command tau_HD, rotational part: rendered on the three axes in mode 1 (1 N per N.m)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[5]" valueReference="28" description="Eq. 47 feedback command tau_HD, rotational part: rendered on the three axes in mode 1 (1 N per N.m)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[6]" valueReference="29" description="Eq. 47 feedback command tau_HD, rotational part: rendered on the three axes in mode 1 (1 N per N.m)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="30" description="what the three axes command: 0 = payload translation, 1 = payload rotation (Section 5); another value commands nothing and its step is refused" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="button.up" valueReference="31" description="stylus button: elevation up" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="button.down" valueReference="32" description="stylus button: elevation down" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="33" description="tip position, F_HD" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="34" description="tip position, F_HD" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="35" description="tip position, F_HD" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[1]" valueReference="36" description="tip velocity, F_HD" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[2]" valueReference="37" description="tip velocity, F_HD" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[3]" valueReference="38" description="tip velocity, F_HD" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[1]" valueReference="39" description="Eq. 47 q_dot, translational part: the tip velocity in mode 0, else 0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[2]" valueReference="40" description="Eq. 47 q_dot, translational part: the tip velocity in mode 0, else 0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[3]" valueReference="41" description="Eq. 47 q_dot, translational part: the tip velocity in mode 0, else 0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[4]" valueReference="42" description="Eq. 47 q_dot, rotational part: in mode 1 the tip velocity, 1 rad/s per m/s (the three axes stand for the rotation; the Omni's wrist is passive), else 0" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[5]" valueReference="43" description="Eq. 47 q_dot, rotational part: in mode 1 the tip velocity, 1 rad/s per m/s (the three axes stand for the rotation; the Omni's wrist is passive), else 0" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q_dot[6]" valueReference="44" description="Eq. 47 q_dot, rotational part: in mode 1 the tip velocity, 1 rad/s per m/s (the three axes stand for the rotation; the Omni's wrist is passive), else 0" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hmn.v[1]" valueReference="45" description="Eq. 46 p_dot_hmn = lambda_trn q in mode 0, else 0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hmn.v[2]" valueReference="46" description="Eq. 46 p_dot_hmn = lambda_trn q in mode 0, else 0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hmn.v[3]" valueReference="47" description="Eq. 46 p_dot_hmn = lambda_trn q in mode 0, else 0" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hmn.rpy_rate[1]" valueReference="48" description="Eq. 46 nu_dot_hmn = lambda_rot q in mode 1, else 0" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hmn.rpy_rate[2]" valueReference="49" description="Eq. 46 nu_dot_hmn = lambda_rot q in mode 1, else 0" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hmn.rpy_rate[3]" valueReference="50" description="Eq. 46 nu_dot_hmn = lambda_rot q in mode 1, else 0" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hmn.eta_rate" valueReference="51" description="^P eta_dot_hmn of the buttons: +-eta_rate_button, both or none 0" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tau_rendered[1]" valueReference="52" description="feedback force rendered: tau_HD clamped to +-tau_peak, F_HD" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_rendered[2]" valueReference="53" description="feedback force rendered: tau_HD clamped to +-tau_peak, F_HD" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_rendered[3]" valueReference="54" description="feedback force rendered: tau_HD clamped to +-tau_peak, F_HD" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_clamped" valueReference="55" description="whether the peak force clamped tau_HD on any axis" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="31"/>
      <Unknown index="41" dependencies="31"/>
      <Unknown index="42" dependencies="31"/>
      <Unknown index="43" dependencies="31"/>
      <Unknown index="44" dependencies="31"/>
      <Unknown index="45" dependencies="31"/>
      <Unknown index="46" dependencies="31"/>
      <Unknown index="47" dependencies="31"/>
      <Unknown index="48" dependencies="31"/>
      <Unknown index="49" dependencies="31"/>
      <Unknown index="50" dependencies="31"/>
      <Unknown index="51" dependencies="31"/>
      <Unknown index="52" dependencies="32 33"/>
      <Unknown index="53" dependencies="25 26 27 28 29 30 31"/>
      <Unknown index="54" dependencies="25 26 27 28 29 30 31"/>
      <Unknown index="55" dependencies="25 26 27 28 29 30 31"/>
      <Unknown index="56" dependencies="25 26 27 28 29 30 31"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
