<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TaskSpaceController" guid="{1ebc0f0a-76ff-3651-2bd3-720017b971bd}" description="Task-space controller of Masone &amp; Stegagno (JIRS 2021), Eq. 35: the wrench f_r the cables must apply for the payload to track its reference (closed-loop inverse dynamics): f_r = B_P z_ddot + C_P x_dot - g_P, z_ddot = x_ddot_ref + K_1 (x_dot_ref - x_dot) + K_2 ([p_ref - p; log(R_ref R^T)]), F_W" author="the acts-cosim authors" version="0.1.0" copyright="Copyright the acts-cosim authors" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" generationDateAndTime="2026-12-17T21:34:31Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TaskSpaceController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
    <ScalarVariable name="payload.mass" valueReference="0" description="payload mass m_P" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia[1]" valueReference="1" description="payload inertia about its centre of mass, diagonal of ^C I_C in F_P" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia[2]" valueReference="2" description="payload inertia about its centre of mass, diagonal of ^C I_C in F_P" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.08500000000000002"/>
    </ScalarVariable>
    <ScalarVariable name="payload.inertia[3]" valueReference="3" description="payload inertia about its centre of mass, diagonal of ^C I_C in F_P" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="payload.c[1]" valueReference="4" description="centre-of-mass offset ^P c_P from the origin of F_P, in F_P" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.c[2]" valueReference="5" description="centre-of-mass offset ^P c_P from the origin of F_P, in F_P" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.c[3]" valueReference="6" description="centre-of-mass offset ^P c_P from the origin of F_P, in F_P" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="7" description="gravity" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="task.K1[1]" valueReference="8" description="Eq. 35 velocity gain K_1 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K1[2]" valueReference="9" description="Eq. 35 velocity gain K_1 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K1[3]" valueReference="10" description="Eq. 35 velocity gain K_1 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K1[4]" valueReference="11" description="Eq. 35 velocity gain K_1 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K1[5]" valueReference="12" description="Eq. 35 velocity gain K_1 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K1[6]" valueReference="13" description="Eq. 35 velocity gain K_1 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K2[1]" valueReference="14" description="Eq. 35 pose gain K_2 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K2[2]" valueReference="15" description="Eq. 35 pose gain K_2 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K2[3]" valueReference="16" description="Eq. 35 pose gain K_2 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K2[4]" valueReference="17" description="Eq. 35 pose gain K_2 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="64.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K2[5]" valueReference="18" description="Eq. 35 pose gain K_2 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="64.0"/>
    </ScalarVariable>
    <ScalarVariable name="task.K2[6]" valueReference="19" description="Eq. 35 pose gain K_2 (diagonal)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="64.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[1]" valueReference="20" description="payload reference position p_ref, x, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[2]" valueReference="21" description="payload reference position p_ref, y, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref[3]" valueReference="22" description="payload reference position p_ref, z, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[1,1]" valueReference="23" description="payload reference attitude W R_P,ref, row 1, column 1" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[1,2]" valueReference="24" description="payload reference attitude W R_P,ref, row 1, column 2" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[1,3]" valueReference="25" description="payload reference attitude W R_P,ref, row 1, column 3" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[2,1]" valueReference="26" description="payload reference attitude W R_P,ref, row 2, column 1" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[2,2]" valueReference="27" description="payload reference attitude W R_P,ref, row 2, column 2" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[2,3]" valueReference="28" description="payload reference attitude W R_P,ref, row 2, column 3" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[3,1]" valueReference="29" description="payload reference attitude W R_P,ref, row 3, column 1" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[3,2]" valueReference="30" description="payload reference attitude W R_P,ref, row 3, column 2" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_ref[3,3]" valueReference="31" description="payload reference attitude W R_P,ref, row 3, column 3" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_dot_ref[1]" valueReference="32" description="payload reference velocity p_dot_ref, x, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ddot_ref[1]" valueReference="33" description="payload reference acceleration p_ddot_ref, x, F_W" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_dot_ref[2]" valueReference="34" description="payload reference velocity p_dot_ref, y, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ddot_ref[2]" valueReference="35" description="payload reference acceleration p_ddot_ref, y, F_W" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_dot_ref[3]" valueReference="36" description="payload reference velocity p_dot_ref, z, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ddot_ref[3]" valueReference="37" description="payload reference acceleration p_ddot_ref, z, F_W" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_dot_ref[4]" valueReference="38" description="payload reference angular velocity omega_ref, x, F_W" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ddot_ref[4]" valueReference="39" description="payload reference angular acceleration omega_dot_ref, x, F_W" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_dot_ref[5]" valueReference="40" description="payload reference angular velocity omega_ref, y, F_W" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ddot_ref[5]" valueReference="41" description="payload reference angular acceleration omega_dot_ref, y, F_W" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_dot_ref[6]" valueReference="42" description="payload reference angular velocity omega_ref, z, F_W" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ddot_ref[6]" valueReference="43" description="payload reference angular acceleration omega_dot_ref, z, F_W" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.p[1]" valueReference="44" description="payload position p (origin of F_P), x, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.p[2]" valueReference="45" description="payload position p (origin of F_P), y, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.p[3]" valueReference="46" description="payload position p (origin of F_P), z, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[1]" valueReference="47" description="payload attitude quaternion w, F_P -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[2]" valueReference="48" description="payload attitude quaternion x, F_P -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[3]" valueReference="49" description="payload attitude quaternion y, F_P -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[4]" valueReference="50" description="payload attitude quaternion z, F_P -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.v[1]" valueReference="51" description="payload velocity p_dot, x, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.v[2]" valueReference="52" description="payload velocity p_dot, y, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.v[3]" valueReference="53" description="payload velocity p_dot, z, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.omega[1]" valueReference="54" description="payload angular velocity omega, x, F_W" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.omega[2]" valueReference="55" description="payload angular velocity omega, y, F_W" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.omega[3]" valueReference="56" description="payload angular velocity omega, z, F_W" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_r[1]" valueReference="57" description="desired wrench f_r on the payload (Eq. 35), force, x, F_W" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_r[2]" valueReference="58" description="desired wrench f_r on the payload (Eq. 35), force, y, F_W" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_r[3]" valueReference="59" description="desired wrench f_r on the payload (Eq. 35), force, z, F_W" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_r[4]" valueReference="60" description="desired wrench f_r on the payload (Eq. 35), moment about the origin of F_P, x, F_W" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_r[5]" valueReference="61" description="desired wrench f_r on the payload (Eq. 35), moment about the origin of F_P, y, F_W" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_r[6]" valueReference="62" description="desired wrench f_r on the payload (Eq. 35), moment about the origin of F_P, z, F_W" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="58" dependencies="21 24 25 26 27 28 29 30 31 32 33 34 41 42 43 44 45 48 49 50 51 52 55 56 57"/>
      <Unknown index="59" dependencies="22 24 25 26 27 28 29 30 31 32 35 36 39 40 43 44 46 48 49 50 51 53 55 56 57"/>
      <Unknown index="60" dependencies="23 24 25 26 27 28 29 30 31 32 37 38 39 40 41 42 47 48 49 50 51 54 55 56 57"/>
      <Unknown index="61" dependencies="22 23 24 25 26 27 28 29 30 31 32 35 36 37 38 39 40 41 42 43 44 46 47 48 49 50 51 53 54 55 56 57"/>
      <Unknown index="62" dependencies="21 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 43 44 45 47 48 49 50 51 52 54 55 56 57"/>
      <Unknown index="63" dependencies="21 22 24 25 26 27 28 29 30 31 32 33 34 35 36 39 40 41 42 43 44 45 46 48 49 50 51 52 53 55 56 57"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
