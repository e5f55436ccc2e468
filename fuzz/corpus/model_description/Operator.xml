<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Operator" guid="{355af548-8223-6bfb-af14-cf7a791b6b29}" description="A modelled person in the loop of Masone &amp; Stegagno (JIRS 2021), Section 5: the hand as an impedance on the haptic device's stylus, an intention from the world's task, and reactions to the force feedback (squeeze when pushed back, open once clear)" author="the acts-cosim authors" version="0.1.0" copyright="Copyright the acts-cosim authors" license="MIT OR Apache-2.0" generationTool="fmi-export 0.1.0" generationDateAndTime="2026-12-17T21:34:31Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Operator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.002"/>
  <ModelVariables>
    <ScalarVariable name="world" valueReference="0" description="the world whose task (waypoints, goal) the person flies: the same world as the controller's and the plant's (a file in the FMU's resources, an absolute path or inline JSON)" causality="parameter" variability="fixed">
      <String start="default.json"/>
      <Annotations>
        <Tool name="acts-cosim"><SharedParameter/></Tool>
      </Annotations>
    </ScalarVariable>
    <ScalarVariable name="hand.m" valueReference="1" description="hand and forearm mass at the endpoint (van Beek et al. 2015: 0.55 kg)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="hand.k_arm" valueReference="2" description="arm endpoint stiffness about the intended stylus position (van Beek et al. 2015: 135 N/m)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="hand.b_arm" valueReference="3" description="arm endpoint damping (van Beek et al. 2015: 6.5 N.s/m)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="6.5"/>
    </ScalarVariable>
    <ScalarVariable name="hand.k_grip" valueReference="4" description="grip stiffness between hand and stylus (pen-hold range)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="400.0"/>
    </ScalarVariable>
    <ScalarVariable name="hand.b_grip" valueReference="5" description="grip damping between hand and stylus" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="hand.dt_max" valueReference="6" description="longest internal integration step of the hand" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.00025"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[1]" valueReference="7" description="the device's workspace half-extent the person keeps the stylus in, F_HD" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[2]" valueReference="8" description="the device's workspace half-extent the person keeps the stylus in, F_HD" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="q_max[3]" valueReference="9" description="the device's workspace half-extent the person keeps the stylus in, F_HD" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.035"/>
    </ScalarVariable>
    <ScalarVariable name="v_max" valueReference="10" description="cruise speed the person asks of the payload" causality="parameter" variability="tunable">
      <Real unit="m/s" min="0.0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="k_p" valueReference="11" description="approach gain: asked speed min(v_max, k_p distance)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="omega_max" valueReference="12" description="largest asked rotation rate per roll-pitch-yaw angle" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="k_rot" valueReference="13" description="approach gain for attitude" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_trn" valueReference="14" description="the device's Eq. 46 translation scaling as the person has learned it" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_rot" valueReference="15" description="the device's Eq. 46 rotation scaling as the person has learned it" causality="parameter" variability="tunable">
      <Real unit="rad/(m.s)" min="0.0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="f_block" valueReference="16" description="feedback force against the wish that counts as a push-back" causality="parameter" variability="tunable">
      <Real unit="N" min="0.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="f_block_rot" valueReference="17" description="the same in rotation mode (Eq. 47's rate mismatch in rad/s gives less force)" causality="parameter" variability="tunable">
      <Real unit="N" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="t_block" valueReference="18" description="how long a push-back lasts before the person squeezes the formation" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_extra" valueReference="19" description="how long the person keeps squeezing after the push-back ends" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_squeeze_max" valueReference="20" description="the longest the person holds the squeeze button in one go" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_open" valueReference="21" description="clearance at which the formation is seen clear of the obstacles" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="t_open" valueReference="22" description="how long it stays clear before the person opens the formation" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.q[1]" valueReference="23" description="stylus position q, F_HD (HapticDevice q)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.q[2]" valueReference="24" description="stylus position q, F_HD (HapticDevice q)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.q[3]" valueReference="25" description="stylus position q, F_HD (HapticDevice q)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.q_dot[1]" valueReference="26" description="stylus velocity, F_HD (HapticDevice haptic.q_dot)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.q_dot[2]" valueReference="27" description="stylus velocity, F_HD (HapticDevice haptic.q_dot)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.q_dot[3]" valueReference="28" description="stylus velocity, F_HD (HapticDevice haptic.q_dot)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.feedback[1]" valueReference="29" description="force the device renders on the stylus, F_HD (HapticDevice tau_rendered)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.feedback[2]" valueReference="30" description="force the device renders on the stylus, F_HD (HapticDevice tau_rendered)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="stylus.feedback[3]" valueReference="31" description="force the device renders on the stylus, F_HD (HapticDevice tau_rendered)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.p[1]" valueReference="32" description="payload position the person sees, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.p[2]" valueReference="33" description="payload position the person sees, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.p[3]" valueReference="34" description="payload position the person sees, F_W" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[1]" valueReference="35" description="payload attitude the person sees, quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[2]" valueReference="36" description="payload attitude the person sees, quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[3]" valueReference="37" description="payload attitude the person sees, quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.q[4]" valueReference="38" description="payload attitude the person sees, quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="clearance" valueReference="39" description="closest distance of the system to any obstacle, as the person sees it" causality="input" variability="continuous">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="formation.eta" valueReference="40" description="the cables' elevation the person has set (SharedController cable[1].eta_des), as the person sees the formation" causality="input" variability="continuous">
      <Real unit="rad" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="hand.f[1]" valueReference="41" description="the hand's force on the stylus (grip spring-damper), F_HD" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hand.f[2]" valueReference="42" description="the hand's force on the stylus (grip spring-damper), F_HD" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hand.f[3]" valueReference="43" description="the hand's force on the stylus (grip spring-damper), F_HD" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="button.up" valueReference="44" description="stylus button pressed: squeeze the formation (elevation up)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="button.down" valueReference="45" description="stylus button pressed: open the formation (elevation down)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="46" description="device mode the person selects: 0 translation, 1 rotation" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="wish.v[1]" valueReference="47" description="payload velocity the person wants, F_W (0 in mode 1)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wish.v[2]" valueReference="48" description="payload velocity the person wants, F_W (0 in mode 1)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wish.v[3]" valueReference="49" description="payload velocity the person wants, F_W (0 in mode 1)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wish.rpy_rate[1]" valueReference="50" description="payload roll-pitch-yaw rates the person wants (0 in mode 0)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wish.rpy_rate[2]" valueReference="51" description="payload roll-pitch-yaw rates the person wants (0 in mode 0)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wish.rpy_rate[3]" valueReference="52" description="payload roll-pitch-yaw rates the person wants (0 in mode 0)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wish.q_d[1]" valueReference="53" description="stylus position the person means to hold, F_HD" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wish.q_d[2]" valueReference="54" description="stylus position the person means to hold, F_HD" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wish.q_d[3]" valueReference="55" description="stylus position the person means to hold, F_HD" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="opposition" valueReference="56" description="feedback force against the wished stylus direction" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="phase" valueReference="57" description="0 steering, 1 squeezing (up pressed), 2 opening (down pressed)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="leg" valueReference="58" description="task leg being flown, 1-based (the goal is the last)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="goal_reached" valueReference="59" description="the payload has been inside the goal box (with its attitude)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="42" dependencies="24 25 26 27 28 29"/>
      <Unknown index="43" dependencies="24 25 26 27 28 29"/>
      <Unknown index="44" dependencies="24 25 26 27 28 29"/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
