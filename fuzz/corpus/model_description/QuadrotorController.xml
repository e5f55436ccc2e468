<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuadrotorController" guid="{47ed2307-ef04-56ad-15b9-a68968855eb8}" description="Joint-space controller of one quadrotor of Masone &amp; Stegagno (JIRS 2021), Eq. 43-44: thrust and body torques tracking the anchor reference with the reference tension's feedforward: f_i = m_i (a_ddot_ref + k_1 (a_dot_ref - a_dot) + k_2 (a_ref - a) + g e3) + n_i t_r,i, thrust = [f_i]_3 / (cos phi cos theta), e3 of the body tilted along f_i for psi_r (Eq. 43); zeta_i = J_i (-k_d omega + k_p E^-1(v) (v_r - v)) (Eq. 44)" author="the acts-cosim authors" version="0.1.0" copyright="Copyright the acts-cosim authors" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" generationDateAndTime="2026-12-17T21:34:31Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="QuadrotorController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <ScalarVariable name="quad.mass" valueReference="0" description="quadrotor mass m_i" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="0.7368"/>
    </ScalarVariable>
    <ScalarVariable name="quad.inertia[1]" valueReference="1" description="quadrotor inertia J_i (diagonal, NWU body frame)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.005131"/>
    </ScalarVariable>
    <ScalarVariable name="quad.inertia[2]" valueReference="2" description="quadrotor inertia J_i (diagonal, NWU body frame)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.005185"/>
    </ScalarVariable>
    <ScalarVariable name="quad.inertia[3]" valueReference="3" description="quadrotor inertia J_i (diagonal, NWU body frame)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.009955"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="4" description="gravity" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="joint.k1" valueReference="5" description="Eq. 43 velocity gain k_1" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint.k2" valueReference="6" description="Eq. 43 position gain k_2" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="16.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint.kp" valueReference="7" description="Eq. 44 attitude gain k_p" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0.0" start="400.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint.kd" valueReference="8" description="Eq. 44 rate gain k_d" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint.max_tilt" valueReference="9" description="largest commanded roll or pitch" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref[1]" valueReference="10" description="anchor reference a_i,ref (Eq. 2), x, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_dot_ref[1]" valueReference="11" description="anchor reference velocity a_dot_i,ref (Eq. 4), x, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ddot_ref[1]" valueReference="12" description="anchor reference acceleration (Eq. 5), x, F_W" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref[2]" valueReference="13" description="anchor reference a_i,ref (Eq. 2), y, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_dot_ref[2]" valueReference="14" description="anchor reference velocity a_dot_i,ref (Eq. 4), y, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ddot_ref[2]" valueReference="15" description="anchor reference acceleration (Eq. 5), y, F_W" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref[3]" valueReference="16" description="anchor reference a_i,ref (Eq. 2), z, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_dot_ref[3]" valueReference="17" description="anchor reference velocity a_dot_i,ref (Eq. 4), z, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ddot_ref[3]" valueReference="18" description="anchor reference acceleration (Eq. 5), z, F_W" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_ref" valueReference="19" description="desired yaw psi_r of the quadrotor" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.p[1]" valueReference="20" description="quadrotor position a_i (its centre of mass), x, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.p[2]" valueReference="21" description="quadrotor position a_i (its centre of mass), y, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.p[3]" valueReference="22" description="quadrotor position a_i (its centre of mass), z, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.v[1]" valueReference="23" description="quadrotor velocity a_dot_i, x, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.v[2]" valueReference="24" description="quadrotor velocity a_dot_i, y, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.v[3]" valueReference="25" description="quadrotor velocity a_dot_i, z, F_W" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.q[1]" valueReference="26" description="quadrotor attitude quaternion w, NWU body -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.q[2]" valueReference="27" description="quadrotor attitude quaternion x, NWU body -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.q[3]" valueReference="28" description="quadrotor attitude quaternion y, NWU body -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.q[4]" valueReference="29" description="quadrotor attitude quaternion z, NWU body -&gt; F_W (normalised before use)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.omega[1]" valueReference="30" description="quadrotor body rate x, NWU body frame" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.omega[2]" valueReference="31" description="quadrotor body rate y, NWU body frame" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.omega[3]" valueReference="32" description="quadrotor body rate z, NWU body frame" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n[1]" valueReference="33" description="measured cable direction n_i (Eq. 1), x, F_W" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n[2]" valueReference="34" description="measured cable direction n_i (Eq. 1), y, F_W" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n[3]" valueReference="35" description="measured cable direction n_i (Eq. 1), z, F_W" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_r" valueReference="36" description="reference tension t_r,i of this cable (Eq. 38-42)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quad.thrust" valueReference="37" description="thrust tau_i along body +z (Eq. 43)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="quad.torque[1]" valueReference="38" description="body torque zeta_i (Eq. 44), x, NWU body frame" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="quad.torque[2]" valueReference="39" description="body torque zeta_i (Eq. 44), y, NWU body frame" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="quad.torque[3]" valueReference="40" description="body torque zeta_i (Eq. 44), z, NWU body frame" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_ref[1]" valueReference="41" description="desired attitude of Eq. 43-44, roll phi_r (Z-Y-X Euler angles)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_ref[2]" valueReference="42" description="desired attitude of Eq. 43-44, pitch theta_r (Z-Y-X Euler angles)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_ref[3]" valueReference="43" description="desired attitude of Eq. 43-44, yaw psi_r (= yaw_ref)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38" dependencies="17 18 19 23 26 27 28 29 30 36 37"/>
      <Unknown index="39" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 34 35 36 37"/>
      <Unknown index="40" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 34 35 36 37"/>
      <Unknown index="41" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 34 35 36 37"/>
      <Unknown index="42" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 34 35 36 37"/>
      <Unknown index="43" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 34 35 36 37"/>
      <Unknown index="44" dependencies="20"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
