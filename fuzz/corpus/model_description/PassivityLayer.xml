<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PassivityLayer" guid="{8963a3c3-59d0-58f7-5021-55598504c4bb}" description="Passive set-position modulation (Lee and Huang 2010, ref. [27] of Masone &amp; Stegagno, JIRS 2021, Section 4.4) between the Eq. 47 haptic command and the haptic device: the energy the device receives never exceeds the initial budget plus what its damping dissipated" author="the acts-cosim authors" version="0.1.0" copyright="Copyright the acts-cosim authors" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" generationDateAndTime="2026-12-17T21:34:31Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PassivityLayer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.002"/>
  <ModelVariables>
    <ScalarVariable name="E_0" valueReference="0" description="initial energy reservoir E_0 (the most the layer alone can give the device: 10 mJ, the 45 g stylus at 0.67 m/s)" causality="parameter" variability="fixed">
      <Real unit="J" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="E_max" valueReference="1" description="reservoir cap E_max &gt;= E_0 (harvest beyond it is discarded)" causality="parameter" variability="fixed">
      <Real unit="J" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="K" valueReference="2" description="PSPM virtual spring stiffness (Phantom Omni: about 1 N/mm); rendered as min(K, 2 alpha b / T)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="3" description="the device's viscous damping the layer harvests from (HapticDevice D); not more than the device's" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="4" description="fraction of the damping's dissipation harvested, in [0, 1]" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="5" description="sample time: the longest communication step the exact energy bound holds for" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="tau_peak" valueReference="6" description="peak force per axis; the command is limited to it first (Phantom Omni: 3.3 N)" causality="parameter" variability="fixed">
      <Real unit="N" min="0.0" start="3.3"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q[1]" valueReference="7" description="haptic device tip position q, F_HD" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q[2]" valueReference="8" description="haptic device tip position q, F_HD" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.q[3]" valueReference="9" description="haptic device tip position q, F_HD" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau_cmd[1]" valueReference="10" description="Eq. 47 command tau_HD, force, F_HD (rendered in mode 0)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau_cmd[2]" valueReference="11" description="Eq. 47 command tau_HD, force, F_HD (rendered in mode 0)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau_cmd[3]" valueReference="12" description="Eq. 47 command tau_HD, force, F_HD (rendered in mode 0)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau_cmd[4]" valueReference="13" description="Eq. 47 command tau_HD, torque (rendered in mode 1 on device axis k-3)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau_cmd[5]" valueReference="14" description="Eq. 47 command tau_HD, torque (rendered in mode 1 on device axis k-3)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau_cmd[6]" valueReference="15" description="Eq. 47 command tau_HD, torque (rendered in mode 1 on device axis k-3)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="16" description="which part of Eq. 47 is rendered, as the device's mode (the person switches it): 0 = tau_HD[1..3] (translation), 1 = tau_HD[4..6] (rotation, 1 N per N.m); another value is refused at the step" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[1]" valueReference="17" description="force for the device to render in mode 0, held over the step: the command, scaled down when the reservoir is short, F_HD (0 in mode 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[2]" valueReference="18" description="force for the device to render in mode 0, held over the step: the command, scaled down when the reservoir is short, F_HD (0 in mode 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[3]" valueReference="19" description="force for the device to render in mode 0, held over the step: the command, scaled down when the reservoir is short, F_HD (0 in mode 1)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[4]" valueReference="20" description="the same in mode 1, on device axis k-3, 1 N per N.m (0 in mode 0)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[5]" valueReference="21" description="the same in mode 1, on device axis k-3, 1 N per N.m (0 in mode 0)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="haptic.tau[6]" valueReference="22" description="the same in mode 1, on device axis k-3, 1 N per N.m (0 in mode 0)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="passivity.energy" valueReference="23" description="energy reservoir E after this sample's set-position jump" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="passivity.energy_spring" valueReference="24" description="energy stored in the virtual spring |tau|^2 / (2 K_eff)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="passivity.energy_out" valueReference="25" description="energy delivered to the device so far, sum tau . dq (never above E_0 + energy_in)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="passivity.energy_in" valueReference="26" description="energy harvested from the device's damping so far, sum alpha b |dq|^2 / h" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="passivity.energy_discarded" valueReference="27" description="harvest thrown away at the cap E_max so far" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="passivity.modulated" valueReference="28" description="whether the reservoir scaled this sample's command down (or it was not finite)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="passivity.clamped" valueReference="29" description="whether the peak force limited an axis of this sample's command" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="19" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="20" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="21" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="22" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="23" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="24" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="25" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="26" dependencies="8 9 10"/>
      <Unknown index="27" dependencies="8 9 10"/>
      <Unknown index="28" dependencies="8 9 10"/>
      <Unknown index="29" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="30" dependencies="8 9 10 11 12 13 14 15 16 17"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
