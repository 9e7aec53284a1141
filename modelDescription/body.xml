<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="body" guid="{9e3f1b7a-2c45-4d8e-b6a1-7f0c2e5d4a93}"
  description="Sagittal human lower body of the seed on Simbody: 7 segments, 44 Hill muscles (Rajagopal 2016), 6 foot contact spheres, joint limits, harness"
  generationTool="hand-maintained; this file is the single source of truth for names and value references"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="body" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="s/m"><BaseUnit s="1" m="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, resets, state save and restore"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logStatusDiscard" description="steps refused"/>
    <Category name="logStatusError" description="errors: bad calls, bad values"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="muscle.iliacus_r.excitation" valueReference="0" description="neural excitation of iliacus_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="muscle.psoas_r.excitation" valueReference="1" description="neural excitation of psoas_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="muscle.glmax1_r.excitation" valueReference="2" description="neural excitation of glmax1_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="muscle.glmax2_r.excitation" valueReference="3" description="neural excitation of glmax2_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="muscle.glmax3_r.excitation" valueReference="4" description="neural excitation of glmax3_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="muscle.glmed1_r.excitation" valueReference="5" description="neural excitation of glmed1_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="muscle.glmed2_r.excitation" valueReference="6" description="neural excitation of glmed2_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="muscle.glmed3_r.excitation" valueReference="7" description="neural excitation of glmed3_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="muscle.recfem_r.excitation" valueReference="8" description="neural excitation of recfem_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="muscle.bflh_r.excitation" valueReference="9" description="neural excitation of bflh_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="muscle.semimem_r.excitation" valueReference="10" description="neural excitation of semimem_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="muscle.semiten_r.excitation" valueReference="11" description="neural excitation of semiten_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="muscle.gasmed_r.excitation" valueReference="12" description="neural excitation of gasmed_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="muscle.gaslat_r.excitation" valueReference="13" description="neural excitation of gaslat_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="muscle.vasint_r.excitation" valueReference="14" description="neural excitation of vasint_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="muscle.vaslat_r.excitation" valueReference="15" description="neural excitation of vaslat_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="muscle.vasmed_r.excitation" valueReference="16" description="neural excitation of vasmed_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="muscle.edl_r.excitation" valueReference="17" description="neural excitation of edl_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="muscle.ehl_r.excitation" valueReference="18" description="neural excitation of ehl_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="muscle.tibant_r.excitation" valueReference="19" description="neural excitation of tibant_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="muscle.soleus_r.excitation" valueReference="20" description="neural excitation of soleus_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="muscle.bfsh_r.excitation" valueReference="21" description="neural excitation of bfsh_r (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="muscle.iliacus_l.excitation" valueReference="22" description="neural excitation of iliacus_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="muscle.psoas_l.excitation" valueReference="23" description="neural excitation of psoas_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="muscle.glmax1_l.excitation" valueReference="24" description="neural excitation of glmax1_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="muscle.glmax2_l.excitation" valueReference="25" description="neural excitation of glmax2_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="muscle.glmax3_l.excitation" valueReference="26" description="neural excitation of glmax3_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="muscle.glmed1_l.excitation" valueReference="27" description="neural excitation of glmed1_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="muscle.glmed2_l.excitation" valueReference="28" description="neural excitation of glmed2_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="muscle.glmed3_l.excitation" valueReference="29" description="neural excitation of glmed3_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="muscle.recfem_l.excitation" valueReference="30" description="neural excitation of recfem_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="muscle.bflh_l.excitation" valueReference="31" description="neural excitation of bflh_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="muscle.semimem_l.excitation" valueReference="32" description="neural excitation of semimem_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="muscle.semiten_l.excitation" valueReference="33" description="neural excitation of semiten_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="muscle.gasmed_l.excitation" valueReference="34" description="neural excitation of gasmed_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="muscle.gaslat_l.excitation" valueReference="35" description="neural excitation of gaslat_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="muscle.vasint_l.excitation" valueReference="36" description="neural excitation of vasint_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="muscle.vaslat_l.excitation" valueReference="37" description="neural excitation of vaslat_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="muscle.vasmed_l.excitation" valueReference="38" description="neural excitation of vasmed_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="muscle.edl_l.excitation" valueReference="39" description="neural excitation of edl_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="muscle.ehl_l.excitation" valueReference="40" description="neural excitation of ehl_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="muscle.tibant_l.excitation" valueReference="41" description="neural excitation of tibant_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="muscle.soleus_l.excitation" valueReference="42" description="neural excitation of soleus_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="muscle.bfsh_l.excitation" valueReference="43" description="neural excitation of bfsh_l (values outside [0, 1] are refused)" causality="input" variability="continuous"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="joint.hip_r.angle" valueReference="44" description="hip flexion (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="joint.hip_r.speed" valueReference="45" description="rate of the hip flexion (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad/s"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="joint.knee_r.angle" valueReference="46" description="knee angle (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="joint.knee_r.speed" valueReference="47" description="rate of the knee angle (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad/s"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="joint.ankle_r.angle" valueReference="48" description="ankle angle (+ = dorsiflexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="joint.ankle_r.speed" valueReference="49" description="rate of the ankle angle (+ = dorsiflexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad/s"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="joint.hip_l.angle" valueReference="50" description="hip flexion (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="joint.hip_l.speed" valueReference="51" description="rate of the hip flexion (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad/s"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="joint.knee_l.angle" valueReference="52" description="knee angle (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="joint.knee_l.speed" valueReference="53" description="rate of the knee angle (+ = flexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad/s"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="joint.ankle_l.angle" valueReference="54" description="ankle angle (+ = dorsiflexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="joint.ankle_l.speed" valueReference="55" description="rate of the ankle angle (+ = dorsiflexion)" causality="output" variability="continuous" initial="calculated"><Real unit="rad/s"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="pelvis.tilt" valueReference="56" description="pelvis tilt (+ = trunk leaning backwards)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="pelvis.tx" valueReference="57" description="pelvis forward position" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="pelvis.ty" valueReference="58" description="pelvis height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="pelvis.vx" valueReference="59" description="pelvis forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="pelvis.vy" valueReference="60" description="pelvis vertical speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="com.x" valueReference="61" description="centre of mass, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="com.y" valueReference="62" description="centre of mass, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="com.vx" valueReference="63" description="centre-of-mass forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="foot_r.heel.force" valueReference="64" description="vertical ground force on the heel sphere" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="foot_r.toe.force" valueReference="65" description="vertical ground force on the two toe spheres (sum)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="foot_r.grf.x" valueReference="66" description="fore-aft ground force on the foot" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="foot_r.grf.y" valueReference="67" description="vertical ground force on the foot" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="foot_l.heel.force" valueReference="68" description="vertical ground force on the heel sphere" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="foot_l.toe.force" valueReference="69" description="vertical ground force on the two toe spheres (sum)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="foot_l.grf.x" valueReference="70" description="fore-aft ground force on the foot" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="foot_l.grf.y" valueReference="71" description="vertical ground force on the foot" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="muscle.iliacus_r.activation" valueReference="72" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="muscle.iliacus_r.fiber_velocity" valueReference="73" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="muscle.iliacus_r.force" valueReference="74" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="muscle.iliacus_r.length" valueReference="75" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="muscle.psoas_r.activation" valueReference="76" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="muscle.psoas_r.fiber_velocity" valueReference="77" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="muscle.psoas_r.force" valueReference="78" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="muscle.psoas_r.length" valueReference="79" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="muscle.glmax1_r.activation" valueReference="80" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="muscle.glmax1_r.fiber_velocity" valueReference="81" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="muscle.glmax1_r.force" valueReference="82" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="muscle.glmax1_r.length" valueReference="83" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="muscle.glmax2_r.activation" valueReference="84" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="muscle.glmax2_r.fiber_velocity" valueReference="85" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="muscle.glmax2_r.force" valueReference="86" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="muscle.glmax2_r.length" valueReference="87" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="muscle.glmax3_r.activation" valueReference="88" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="muscle.glmax3_r.fiber_velocity" valueReference="89" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="muscle.glmax3_r.force" valueReference="90" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="muscle.glmax3_r.length" valueReference="91" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="muscle.glmed1_r.activation" valueReference="92" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="muscle.glmed1_r.fiber_velocity" valueReference="93" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="muscle.glmed1_r.force" valueReference="94" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="muscle.glmed1_r.length" valueReference="95" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="muscle.glmed2_r.activation" valueReference="96" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="muscle.glmed2_r.fiber_velocity" valueReference="97" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="muscle.glmed2_r.force" valueReference="98" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="muscle.glmed2_r.length" valueReference="99" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="muscle.glmed3_r.activation" valueReference="100" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="muscle.glmed3_r.fiber_velocity" valueReference="101" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="muscle.glmed3_r.force" valueReference="102" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="muscle.glmed3_r.length" valueReference="103" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="muscle.recfem_r.activation" valueReference="104" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="muscle.recfem_r.fiber_velocity" valueReference="105" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="muscle.recfem_r.force" valueReference="106" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="muscle.recfem_r.length" valueReference="107" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="muscle.bflh_r.activation" valueReference="108" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="muscle.bflh_r.fiber_velocity" valueReference="109" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="muscle.bflh_r.force" valueReference="110" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="muscle.bflh_r.length" valueReference="111" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="muscle.semimem_r.activation" valueReference="112" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="muscle.semimem_r.fiber_velocity" valueReference="113" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="muscle.semimem_r.force" valueReference="114" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="muscle.semimem_r.length" valueReference="115" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="muscle.semiten_r.activation" valueReference="116" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="muscle.semiten_r.fiber_velocity" valueReference="117" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="muscle.semiten_r.force" valueReference="118" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="muscle.semiten_r.length" valueReference="119" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="muscle.gasmed_r.activation" valueReference="120" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="muscle.gasmed_r.fiber_velocity" valueReference="121" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="muscle.gasmed_r.force" valueReference="122" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="muscle.gasmed_r.length" valueReference="123" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="muscle.gaslat_r.activation" valueReference="124" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="muscle.gaslat_r.fiber_velocity" valueReference="125" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="muscle.gaslat_r.force" valueReference="126" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="muscle.gaslat_r.length" valueReference="127" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="muscle.vasint_r.activation" valueReference="128" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="muscle.vasint_r.fiber_velocity" valueReference="129" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="muscle.vasint_r.force" valueReference="130" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 132 --><ScalarVariable name="muscle.vasint_r.length" valueReference="131" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="muscle.vaslat_r.activation" valueReference="132" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="muscle.vaslat_r.fiber_velocity" valueReference="133" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 135 --><ScalarVariable name="muscle.vaslat_r.force" valueReference="134" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 136 --><ScalarVariable name="muscle.vaslat_r.length" valueReference="135" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 137 --><ScalarVariable name="muscle.vasmed_r.activation" valueReference="136" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 138 --><ScalarVariable name="muscle.vasmed_r.fiber_velocity" valueReference="137" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 139 --><ScalarVariable name="muscle.vasmed_r.force" valueReference="138" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 140 --><ScalarVariable name="muscle.vasmed_r.length" valueReference="139" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 141 --><ScalarVariable name="muscle.edl_r.activation" valueReference="140" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 142 --><ScalarVariable name="muscle.edl_r.fiber_velocity" valueReference="141" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 143 --><ScalarVariable name="muscle.edl_r.force" valueReference="142" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 144 --><ScalarVariable name="muscle.edl_r.length" valueReference="143" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 145 --><ScalarVariable name="muscle.ehl_r.activation" valueReference="144" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 146 --><ScalarVariable name="muscle.ehl_r.fiber_velocity" valueReference="145" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 147 --><ScalarVariable name="muscle.ehl_r.force" valueReference="146" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 148 --><ScalarVariable name="muscle.ehl_r.length" valueReference="147" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 149 --><ScalarVariable name="muscle.tibant_r.activation" valueReference="148" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 150 --><ScalarVariable name="muscle.tibant_r.fiber_velocity" valueReference="149" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 151 --><ScalarVariable name="muscle.tibant_r.force" valueReference="150" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 152 --><ScalarVariable name="muscle.tibant_r.length" valueReference="151" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 153 --><ScalarVariable name="muscle.soleus_r.activation" valueReference="152" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 154 --><ScalarVariable name="muscle.soleus_r.fiber_velocity" valueReference="153" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 155 --><ScalarVariable name="muscle.soleus_r.force" valueReference="154" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 156 --><ScalarVariable name="muscle.soleus_r.length" valueReference="155" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 157 --><ScalarVariable name="muscle.bfsh_r.activation" valueReference="156" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 158 --><ScalarVariable name="muscle.bfsh_r.fiber_velocity" valueReference="157" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 159 --><ScalarVariable name="muscle.bfsh_r.force" valueReference="158" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 160 --><ScalarVariable name="muscle.bfsh_r.length" valueReference="159" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 161 --><ScalarVariable name="muscle.iliacus_l.activation" valueReference="160" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 162 --><ScalarVariable name="muscle.iliacus_l.fiber_velocity" valueReference="161" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 163 --><ScalarVariable name="muscle.iliacus_l.force" valueReference="162" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 164 --><ScalarVariable name="muscle.iliacus_l.length" valueReference="163" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 165 --><ScalarVariable name="muscle.psoas_l.activation" valueReference="164" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 166 --><ScalarVariable name="muscle.psoas_l.fiber_velocity" valueReference="165" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 167 --><ScalarVariable name="muscle.psoas_l.force" valueReference="166" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 168 --><ScalarVariable name="muscle.psoas_l.length" valueReference="167" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 169 --><ScalarVariable name="muscle.glmax1_l.activation" valueReference="168" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 170 --><ScalarVariable name="muscle.glmax1_l.fiber_velocity" valueReference="169" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 171 --><ScalarVariable name="muscle.glmax1_l.force" valueReference="170" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 172 --><ScalarVariable name="muscle.glmax1_l.length" valueReference="171" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 173 --><ScalarVariable name="muscle.glmax2_l.activation" valueReference="172" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 174 --><ScalarVariable name="muscle.glmax2_l.fiber_velocity" valueReference="173" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 175 --><ScalarVariable name="muscle.glmax2_l.force" valueReference="174" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 176 --><ScalarVariable name="muscle.glmax2_l.length" valueReference="175" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 177 --><ScalarVariable name="muscle.glmax3_l.activation" valueReference="176" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 178 --><ScalarVariable name="muscle.glmax3_l.fiber_velocity" valueReference="177" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 179 --><ScalarVariable name="muscle.glmax3_l.force" valueReference="178" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 180 --><ScalarVariable name="muscle.glmax3_l.length" valueReference="179" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 181 --><ScalarVariable name="muscle.glmed1_l.activation" valueReference="180" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 182 --><ScalarVariable name="muscle.glmed1_l.fiber_velocity" valueReference="181" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 183 --><ScalarVariable name="muscle.glmed1_l.force" valueReference="182" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 184 --><ScalarVariable name="muscle.glmed1_l.length" valueReference="183" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 185 --><ScalarVariable name="muscle.glmed2_l.activation" valueReference="184" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 186 --><ScalarVariable name="muscle.glmed2_l.fiber_velocity" valueReference="185" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 187 --><ScalarVariable name="muscle.glmed2_l.force" valueReference="186" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 188 --><ScalarVariable name="muscle.glmed2_l.length" valueReference="187" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 189 --><ScalarVariable name="muscle.glmed3_l.activation" valueReference="188" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 190 --><ScalarVariable name="muscle.glmed3_l.fiber_velocity" valueReference="189" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 191 --><ScalarVariable name="muscle.glmed3_l.force" valueReference="190" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 192 --><ScalarVariable name="muscle.glmed3_l.length" valueReference="191" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 193 --><ScalarVariable name="muscle.recfem_l.activation" valueReference="192" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 194 --><ScalarVariable name="muscle.recfem_l.fiber_velocity" valueReference="193" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 195 --><ScalarVariable name="muscle.recfem_l.force" valueReference="194" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 196 --><ScalarVariable name="muscle.recfem_l.length" valueReference="195" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 197 --><ScalarVariable name="muscle.bflh_l.activation" valueReference="196" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 198 --><ScalarVariable name="muscle.bflh_l.fiber_velocity" valueReference="197" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 199 --><ScalarVariable name="muscle.bflh_l.force" valueReference="198" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 200 --><ScalarVariable name="muscle.bflh_l.length" valueReference="199" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 201 --><ScalarVariable name="muscle.semimem_l.activation" valueReference="200" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 202 --><ScalarVariable name="muscle.semimem_l.fiber_velocity" valueReference="201" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 203 --><ScalarVariable name="muscle.semimem_l.force" valueReference="202" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 204 --><ScalarVariable name="muscle.semimem_l.length" valueReference="203" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 205 --><ScalarVariable name="muscle.semiten_l.activation" valueReference="204" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 206 --><ScalarVariable name="muscle.semiten_l.fiber_velocity" valueReference="205" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 207 --><ScalarVariable name="muscle.semiten_l.force" valueReference="206" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 208 --><ScalarVariable name="muscle.semiten_l.length" valueReference="207" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 209 --><ScalarVariable name="muscle.gasmed_l.activation" valueReference="208" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 210 --><ScalarVariable name="muscle.gasmed_l.fiber_velocity" valueReference="209" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 211 --><ScalarVariable name="muscle.gasmed_l.force" valueReference="210" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 212 --><ScalarVariable name="muscle.gasmed_l.length" valueReference="211" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 213 --><ScalarVariable name="muscle.gaslat_l.activation" valueReference="212" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 214 --><ScalarVariable name="muscle.gaslat_l.fiber_velocity" valueReference="213" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 215 --><ScalarVariable name="muscle.gaslat_l.force" valueReference="214" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 216 --><ScalarVariable name="muscle.gaslat_l.length" valueReference="215" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 217 --><ScalarVariable name="muscle.vasint_l.activation" valueReference="216" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 218 --><ScalarVariable name="muscle.vasint_l.fiber_velocity" valueReference="217" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 219 --><ScalarVariable name="muscle.vasint_l.force" valueReference="218" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 220 --><ScalarVariable name="muscle.vasint_l.length" valueReference="219" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 221 --><ScalarVariable name="muscle.vaslat_l.activation" valueReference="220" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 222 --><ScalarVariable name="muscle.vaslat_l.fiber_velocity" valueReference="221" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 223 --><ScalarVariable name="muscle.vaslat_l.force" valueReference="222" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 224 --><ScalarVariable name="muscle.vaslat_l.length" valueReference="223" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 225 --><ScalarVariable name="muscle.vasmed_l.activation" valueReference="224" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 226 --><ScalarVariable name="muscle.vasmed_l.fiber_velocity" valueReference="225" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 227 --><ScalarVariable name="muscle.vasmed_l.force" valueReference="226" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 228 --><ScalarVariable name="muscle.vasmed_l.length" valueReference="227" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 229 --><ScalarVariable name="muscle.edl_l.activation" valueReference="228" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 230 --><ScalarVariable name="muscle.edl_l.fiber_velocity" valueReference="229" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 231 --><ScalarVariable name="muscle.edl_l.force" valueReference="230" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 232 --><ScalarVariable name="muscle.edl_l.length" valueReference="231" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 233 --><ScalarVariable name="muscle.ehl_l.activation" valueReference="232" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 234 --><ScalarVariable name="muscle.ehl_l.fiber_velocity" valueReference="233" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 235 --><ScalarVariable name="muscle.ehl_l.force" valueReference="234" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 236 --><ScalarVariable name="muscle.ehl_l.length" valueReference="235" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 237 --><ScalarVariable name="muscle.tibant_l.activation" valueReference="236" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 238 --><ScalarVariable name="muscle.tibant_l.fiber_velocity" valueReference="237" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 239 --><ScalarVariable name="muscle.tibant_l.force" valueReference="238" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 240 --><ScalarVariable name="muscle.tibant_l.length" valueReference="239" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 241 --><ScalarVariable name="muscle.soleus_l.activation" valueReference="240" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 242 --><ScalarVariable name="muscle.soleus_l.fiber_velocity" valueReference="241" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 243 --><ScalarVariable name="muscle.soleus_l.force" valueReference="242" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 244 --><ScalarVariable name="muscle.soleus_l.length" valueReference="243" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 245 --><ScalarVariable name="muscle.bfsh_l.activation" valueReference="244" description="activation" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 246 --><ScalarVariable name="muscle.bfsh_l.fiber_velocity" valueReference="245" description="fiber velocity, optimal fiber lengths per second (+ = lengthening)" causality="output" variability="continuous" initial="calculated"><Real unit="1/s"/></ScalarVariable>
    <!-- 247 --><ScalarVariable name="muscle.bfsh_l.force" valueReference="246" description="tendon force" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 248 --><ScalarVariable name="muscle.bfsh_l.length" valueReference="247" description="muscle-tendon unit length" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 249 --><ScalarVariable name="harness.force" valueReference="248" description="vertical force the harness carries" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 250 --><ScalarVariable name="joint.hip_r.limit_torque" valueReference="249" description="torque of the joint-limit element (0 inside the range)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 251 --><ScalarVariable name="joint.knee_r.limit_torque" valueReference="250" description="torque of the joint-limit element (0 inside the range)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 252 --><ScalarVariable name="joint.ankle_r.limit_torque" valueReference="251" description="torque of the joint-limit element (0 inside the range)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 253 --><ScalarVariable name="joint.hip_l.limit_torque" valueReference="252" description="torque of the joint-limit element (0 inside the range)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 254 --><ScalarVariable name="joint.knee_l.limit_torque" valueReference="253" description="torque of the joint-limit element (0 inside the range)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 255 --><ScalarVariable name="joint.ankle_l.limit_torque" valueReference="254" description="torque of the joint-limit element (0 inside the range)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 256 --><ScalarVariable name="marker.head.x" valueReference="255" description="head marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 257 --><ScalarVariable name="marker.head.y" valueReference="256" description="head marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 258 --><ScalarVariable name="marker.head.vx" valueReference="257" description="head marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 259 --><ScalarVariable name="marker.hip_r.x" valueReference="258" description="hip_r marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 260 --><ScalarVariable name="marker.hip_r.y" valueReference="259" description="hip_r marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 261 --><ScalarVariable name="marker.hip_r.vx" valueReference="260" description="hip_r marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 262 --><ScalarVariable name="marker.knee_r.x" valueReference="261" description="knee_r marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 263 --><ScalarVariable name="marker.knee_r.y" valueReference="262" description="knee_r marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 264 --><ScalarVariable name="marker.knee_r.vx" valueReference="263" description="knee_r marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 265 --><ScalarVariable name="marker.ankle_r.x" valueReference="264" description="ankle_r marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 266 --><ScalarVariable name="marker.ankle_r.y" valueReference="265" description="ankle_r marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 267 --><ScalarVariable name="marker.ankle_r.vx" valueReference="266" description="ankle_r marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 268 --><ScalarVariable name="marker.heel_r.x" valueReference="267" description="heel_r marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 269 --><ScalarVariable name="marker.heel_r.y" valueReference="268" description="heel_r marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 270 --><ScalarVariable name="marker.heel_r.vx" valueReference="269" description="heel_r marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 271 --><ScalarVariable name="marker.toe_r.x" valueReference="270" description="toe_r marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 272 --><ScalarVariable name="marker.toe_r.y" valueReference="271" description="toe_r marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 273 --><ScalarVariable name="marker.toe_r.vx" valueReference="272" description="toe_r marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 274 --><ScalarVariable name="marker.hip_l.x" valueReference="273" description="hip_l marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 275 --><ScalarVariable name="marker.hip_l.y" valueReference="274" description="hip_l marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 276 --><ScalarVariable name="marker.hip_l.vx" valueReference="275" description="hip_l marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 277 --><ScalarVariable name="marker.knee_l.x" valueReference="276" description="knee_l marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 278 --><ScalarVariable name="marker.knee_l.y" valueReference="277" description="knee_l marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 279 --><ScalarVariable name="marker.knee_l.vx" valueReference="278" description="knee_l marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 280 --><ScalarVariable name="marker.ankle_l.x" valueReference="279" description="ankle_l marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 281 --><ScalarVariable name="marker.ankle_l.y" valueReference="280" description="ankle_l marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 282 --><ScalarVariable name="marker.ankle_l.vx" valueReference="281" description="ankle_l marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 283 --><ScalarVariable name="marker.heel_l.x" valueReference="282" description="heel_l marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 284 --><ScalarVariable name="marker.heel_l.y" valueReference="283" description="heel_l marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 285 --><ScalarVariable name="marker.heel_l.vx" valueReference="284" description="heel_l marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 286 --><ScalarVariable name="marker.toe_l.x" valueReference="285" description="toe_l marker, forward" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 287 --><ScalarVariable name="marker.toe_l.y" valueReference="286" description="toe_l marker, height" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 288 --><ScalarVariable name="marker.toe_l.vx" valueReference="287" description="toe_l marker, forward speed" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 289 --><ScalarVariable name="integrator.steps" valueReference="288" description="integrator steps taken so far" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <!-- 290 --><ScalarVariable name="integrator.method" valueReference="289" description="6 = linearly implicit Euler with a fixed step on Simbody's operators (default: this FMU's own loop, one force evaluation per step), 0 = SemiExplicitEuler2 (error controlled), 1 = RungeKuttaMerson, 2 = SemiExplicitEuler with a fixed step, 3 = RungeKutta3, 4 = Verlet, 5 = RungeKutta2 (0, 1, 3, 4, 5 error controlled)" causality="parameter" variability="fixed"><Integer start="6" min="0" max="6"/></ScalarVariable>
    <!-- 291 --><ScalarVariable name="integrator.accuracy" valueReference="290" description="integrator accuracy (methods 0 and 1)" causality="parameter" variability="fixed"><Real start="0.001" min="1e-09" max="0.1"/></ScalarVariable>
    <!-- 292 --><ScalarVariable name="integrator.max_step" valueReference="291" description="largest internal step (methods 0 and 1)" causality="parameter" variability="fixed"><Real start="0.01" min="1e-06" max="0.1" unit="s"/></ScalarVariable>
    <!-- 293 --><ScalarVariable name="integrator.fixed_step" valueReference="292" description="internal step of methods 2 and 6" causality="parameter" variability="fixed"><Real start="0.001" min="1e-06" max="0.01" unit="s"/></ScalarVariable>
    <!-- 294 --><ScalarVariable name="gravity" valueReference="293" description="gravitational acceleration" causality="parameter" variability="fixed"><Real start="9.80665" min="0.0" max="100.0" unit="m/s2"/></ScalarVariable>
    <!-- 295 --><ScalarVariable name="muscles.enabled" valueReference="294" description="muscle forces on (activation dynamics always run)" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <!-- 296 --><ScalarVariable name="muscles.rigid_tendons" valueReference="295" description="make every tendon rigid (default: Rajagopal's flags)" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
    <!-- 297 --><ScalarVariable name="contact.enabled" valueReference="296" description="foot-ground contact on" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <!-- 298 --><ScalarVariable name="contact.stiffness" valueReference="297" description="Hunt-Crossley plane strain modulus E" causality="parameter" variability="fixed"><Real start="10000000.0" min="1000.0" max="10000000000.0" unit="Pa"/></ScalarVariable>
    <!-- 299 --><ScalarVariable name="contact.dissipation" valueReference="298" description="Hunt-Crossley dissipation c" causality="parameter" variability="fixed"><Real start="1.0" min="0.0" max="100.0" unit="s/m"/></ScalarVariable>
    <!-- 300 --><ScalarVariable name="contact.mu_static" valueReference="299" description="static friction coefficient" causality="parameter" variability="fixed"><Real start="0.9" min="0.0" max="5.0"/></ScalarVariable>
    <!-- 301 --><ScalarVariable name="contact.mu_dynamic" valueReference="300" description="dynamic friction coefficient" causality="parameter" variability="fixed"><Real start="0.8" min="0.0" max="5.0"/></ScalarVariable>
    <!-- 302 --><ScalarVariable name="contact.mu_viscous" valueReference="301" description="viscous friction coefficient" causality="parameter" variability="fixed"><Real start="0.6" min="0.0" max="5.0" unit="s/m"/></ScalarVariable>
    <!-- 303 --><ScalarVariable name="contact.transition_velocity" valueReference="302" description="friction regularization velocity" causality="parameter" variability="fixed"><Real start="0.1" min="0.0001" max="10.0" unit="m/s"/></ScalarVariable>
    <!-- 304 --><ScalarVariable name="harness.enabled" valueReference="303" description="supportive harness on" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <!-- 305 --><ScalarVariable name="harness.stiffness" valueReference="304" description="harness spring stiffness" causality="parameter" variability="fixed"><Real start="2000.0" min="0.0" max="1000000.0" unit="N/m"/></ScalarVariable>
    <!-- 306 --><ScalarVariable name="harness.damping" valueReference="305" description="harness damping" causality="parameter" variability="fixed"><Real start="1000.0" min="0.0" max="100000.0" unit="N.s/m"/></ScalarVariable>
    <!-- 307 --><ScalarVariable name="harness.drop" valueReference="306" description="how far the harness attachment (upper trunk) may sink below its initial height before the harness pulls" causality="parameter" variability="fixed"><Real start="0.05" min="-1.0" max="2.0" unit="m"/></ScalarVariable>
    <!-- 308 --><ScalarVariable name="limits.enabled" valueReference="307" description="joint-limit torques on" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <!-- 309 --><ScalarVariable name="limits.stiffness" valueReference="308" description="joint-limit stiffness past the limit" causality="parameter" variability="fixed"><Real start="5000.0" min="0.0" max="10000000.0" unit="N.m/rad"/></ScalarVariable>
    <!-- 310 --><ScalarVariable name="limits.damping" valueReference="309" description="joint-limit damping (faded in over the first degree)" causality="parameter" variability="fixed"><Real start="20.0" min="0.0" max="100000.0" unit="N.m.s/rad"/></ScalarVariable>
    <!-- 311 --><ScalarVariable name="init.on_ground" valueReference="310" description="place the pelvis height so the lowest foot sphere rests on the floor (ignores init.pelvis_ty)" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <!-- 312 --><ScalarVariable name="init.pelvis_tilt" valueReference="311" description="initial pelvis tilt" causality="parameter" variability="fixed"><Real start="0.0" min="-1.5" max="1.5" unit="rad"/></ScalarVariable>
    <!-- 313 --><ScalarVariable name="init.pelvis_tx" valueReference="312" description="initial pelvis forward position" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="m"/></ScalarVariable>
    <!-- 314 --><ScalarVariable name="init.pelvis_ty" valueReference="313" description="initial pelvis height (with init.on_ground = false)" causality="parameter" variability="fixed"><Real start="0.94" min="-1.0" max="3.0" unit="m"/></ScalarVariable>
    <!-- 315 --><ScalarVariable name="init.hip_r.angle" valueReference="314" description="initial hip flexion (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-3.0" max="3.0" unit="rad"/></ScalarVariable>
    <!-- 316 --><ScalarVariable name="init.knee_r.angle" valueReference="315" description="initial knee angle (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-3.0" max="3.0" unit="rad"/></ScalarVariable>
    <!-- 317 --><ScalarVariable name="init.ankle_r.angle" valueReference="316" description="initial ankle angle (+ = dorsiflexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-3.0" max="3.0" unit="rad"/></ScalarVariable>
    <!-- 318 --><ScalarVariable name="init.hip_l.angle" valueReference="317" description="initial hip flexion (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-3.0" max="3.0" unit="rad"/></ScalarVariable>
    <!-- 319 --><ScalarVariable name="init.knee_l.angle" valueReference="318" description="initial knee angle (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-3.0" max="3.0" unit="rad"/></ScalarVariable>
    <!-- 320 --><ScalarVariable name="init.ankle_l.angle" valueReference="319" description="initial ankle angle (+ = dorsiflexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-3.0" max="3.0" unit="rad"/></ScalarVariable>
    <!-- 321 --><ScalarVariable name="init.pelvis_tilt_speed" valueReference="320" description="initial pelvis tilt rate" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="rad/s"/></ScalarVariable>
    <!-- 322 --><ScalarVariable name="init.pelvis_vx" valueReference="321" description="initial pelvis forward speed" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="m/s"/></ScalarVariable>
    <!-- 323 --><ScalarVariable name="init.pelvis_vy" valueReference="322" description="initial pelvis vertical speed" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="m/s"/></ScalarVariable>
    <!-- 324 --><ScalarVariable name="init.hip_r.speed" valueReference="323" description="initial rate of the hip flexion (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="rad/s"/></ScalarVariable>
    <!-- 325 --><ScalarVariable name="init.knee_r.speed" valueReference="324" description="initial rate of the knee angle (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="rad/s"/></ScalarVariable>
    <!-- 326 --><ScalarVariable name="init.ankle_r.speed" valueReference="325" description="initial rate of the ankle angle (+ = dorsiflexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="rad/s"/></ScalarVariable>
    <!-- 327 --><ScalarVariable name="init.hip_l.speed" valueReference="326" description="initial rate of the hip flexion (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="rad/s"/></ScalarVariable>
    <!-- 328 --><ScalarVariable name="init.knee_l.speed" valueReference="327" description="initial rate of the knee angle (+ = flexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="rad/s"/></ScalarVariable>
    <!-- 329 --><ScalarVariable name="init.ankle_l.speed" valueReference="328" description="initial rate of the ankle angle (+ = dorsiflexion)" causality="parameter" variability="fixed"><Real start="0.0" min="-100.0" max="100.0" unit="rad/s"/></ScalarVariable>
    <!-- 330 --><ScalarVariable name="init.activation" valueReference="329" description="initial activation of every muscle" causality="parameter" variability="fixed"><Real start="0.01" min="0.01" max="1.0"/></ScalarVariable>
    <!-- 331 --><ScalarVariable name="contact.friction_model" valueReference="330" description="0 = regularized Coulomb-Stribeck (creeps at about the transition velocity), 1 = elastic bristle (Dahl) with true stiction (default)" causality="parameter" variability="fixed"><Integer start="1" min="0" max="1"/></ScalarVariable>
    <!-- 332 --><ScalarVariable name="contact.bristle_length" valueReference="331" description="bristle friction: tangential deflection at which a sphere starts sliding" causality="parameter" variability="fixed"><Real start="0.005" min="0.0001" max="0.1" unit="m"/></ScalarVariable>
    <!-- 333 --><ScalarVariable name="contact.bristle_damping" valueReference="332" description="bristle friction: damping of the deflection rate, per newton of normal force" causality="parameter" variability="fixed"><Real start="1.0" min="0.0" max="100.0" unit="s/m"/></ScalarVariable>
    <!-- 334 --><ScalarVariable name="pelvis.tilt_speed" valueReference="333" description="pelvis (trunk) pitch rate, + = tilting backwards" causality="output" variability="continuous" initial="calculated"><Real unit="rad/s"/></ScalarVariable>
    <!-- 335 --><ScalarVariable name="muscle.iliacus_r.fiber_length" valueReference="334" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 336 --><ScalarVariable name="muscle.psoas_r.fiber_length" valueReference="335" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 337 --><ScalarVariable name="muscle.glmax1_r.fiber_length" valueReference="336" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 338 --><ScalarVariable name="muscle.glmax2_r.fiber_length" valueReference="337" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 339 --><ScalarVariable name="muscle.glmax3_r.fiber_length" valueReference="338" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 340 --><ScalarVariable name="muscle.glmed1_r.fiber_length" valueReference="339" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 341 --><ScalarVariable name="muscle.glmed2_r.fiber_length" valueReference="340" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 342 --><ScalarVariable name="muscle.glmed3_r.fiber_length" valueReference="341" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 343 --><ScalarVariable name="muscle.recfem_r.fiber_length" valueReference="342" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 344 --><ScalarVariable name="muscle.bflh_r.fiber_length" valueReference="343" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 345 --><ScalarVariable name="muscle.semimem_r.fiber_length" valueReference="344" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 346 --><ScalarVariable name="muscle.semiten_r.fiber_length" valueReference="345" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 347 --><ScalarVariable name="muscle.gasmed_r.fiber_length" valueReference="346" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 348 --><ScalarVariable name="muscle.gaslat_r.fiber_length" valueReference="347" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 349 --><ScalarVariable name="muscle.vasint_r.fiber_length" valueReference="348" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 350 --><ScalarVariable name="muscle.vaslat_r.fiber_length" valueReference="349" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 351 --><ScalarVariable name="muscle.vasmed_r.fiber_length" valueReference="350" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 352 --><ScalarVariable name="muscle.edl_r.fiber_length" valueReference="351" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 353 --><ScalarVariable name="muscle.ehl_r.fiber_length" valueReference="352" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 354 --><ScalarVariable name="muscle.tibant_r.fiber_length" valueReference="353" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 355 --><ScalarVariable name="muscle.soleus_r.fiber_length" valueReference="354" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 356 --><ScalarVariable name="muscle.bfsh_r.fiber_length" valueReference="355" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 357 --><ScalarVariable name="muscle.iliacus_l.fiber_length" valueReference="356" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 358 --><ScalarVariable name="muscle.psoas_l.fiber_length" valueReference="357" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 359 --><ScalarVariable name="muscle.glmax1_l.fiber_length" valueReference="358" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 360 --><ScalarVariable name="muscle.glmax2_l.fiber_length" valueReference="359" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 361 --><ScalarVariable name="muscle.glmax3_l.fiber_length" valueReference="360" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 362 --><ScalarVariable name="muscle.glmed1_l.fiber_length" valueReference="361" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 363 --><ScalarVariable name="muscle.glmed2_l.fiber_length" valueReference="362" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 364 --><ScalarVariable name="muscle.glmed3_l.fiber_length" valueReference="363" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 365 --><ScalarVariable name="muscle.recfem_l.fiber_length" valueReference="364" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 366 --><ScalarVariable name="muscle.bflh_l.fiber_length" valueReference="365" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 367 --><ScalarVariable name="muscle.semimem_l.fiber_length" valueReference="366" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 368 --><ScalarVariable name="muscle.semiten_l.fiber_length" valueReference="367" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 369 --><ScalarVariable name="muscle.gasmed_l.fiber_length" valueReference="368" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 370 --><ScalarVariable name="muscle.gaslat_l.fiber_length" valueReference="369" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 371 --><ScalarVariable name="muscle.vasint_l.fiber_length" valueReference="370" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 372 --><ScalarVariable name="muscle.vaslat_l.fiber_length" valueReference="371" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 373 --><ScalarVariable name="muscle.vasmed_l.fiber_length" valueReference="372" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 374 --><ScalarVariable name="muscle.edl_l.fiber_length" valueReference="373" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 375 --><ScalarVariable name="muscle.ehl_l.fiber_length" valueReference="374" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 376 --><ScalarVariable name="muscle.tibant_l.fiber_length" valueReference="375" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 377 --><ScalarVariable name="muscle.soleus_l.fiber_length" valueReference="376" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 378 --><ScalarVariable name="muscle.bfsh_l.fiber_length" valueReference="377" description="fiber length in optimal fiber lengths" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 379 --><ScalarVariable name="muscle.iliacus_r.normalized_force" valueReference="378" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 380 --><ScalarVariable name="muscle.psoas_r.normalized_force" valueReference="379" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 381 --><ScalarVariable name="muscle.glmax1_r.normalized_force" valueReference="380" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 382 --><ScalarVariable name="muscle.glmax2_r.normalized_force" valueReference="381" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 383 --><ScalarVariable name="muscle.glmax3_r.normalized_force" valueReference="382" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 384 --><ScalarVariable name="muscle.glmed1_r.normalized_force" valueReference="383" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 385 --><ScalarVariable name="muscle.glmed2_r.normalized_force" valueReference="384" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 386 --><ScalarVariable name="muscle.glmed3_r.normalized_force" valueReference="385" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 387 --><ScalarVariable name="muscle.recfem_r.normalized_force" valueReference="386" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 388 --><ScalarVariable name="muscle.bflh_r.normalized_force" valueReference="387" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 389 --><ScalarVariable name="muscle.semimem_r.normalized_force" valueReference="388" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 390 --><ScalarVariable name="muscle.semiten_r.normalized_force" valueReference="389" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 391 --><ScalarVariable name="muscle.gasmed_r.normalized_force" valueReference="390" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 392 --><ScalarVariable name="muscle.gaslat_r.normalized_force" valueReference="391" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 393 --><ScalarVariable name="muscle.vasint_r.normalized_force" valueReference="392" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 394 --><ScalarVariable name="muscle.vaslat_r.normalized_force" valueReference="393" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 395 --><ScalarVariable name="muscle.vasmed_r.normalized_force" valueReference="394" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 396 --><ScalarVariable name="muscle.edl_r.normalized_force" valueReference="395" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 397 --><ScalarVariable name="muscle.ehl_r.normalized_force" valueReference="396" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 398 --><ScalarVariable name="muscle.tibant_r.normalized_force" valueReference="397" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 399 --><ScalarVariable name="muscle.soleus_r.normalized_force" valueReference="398" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 400 --><ScalarVariable name="muscle.bfsh_r.normalized_force" valueReference="399" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 401 --><ScalarVariable name="muscle.iliacus_l.normalized_force" valueReference="400" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 402 --><ScalarVariable name="muscle.psoas_l.normalized_force" valueReference="401" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 403 --><ScalarVariable name="muscle.glmax1_l.normalized_force" valueReference="402" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 404 --><ScalarVariable name="muscle.glmax2_l.normalized_force" valueReference="403" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 405 --><ScalarVariable name="muscle.glmax3_l.normalized_force" valueReference="404" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 406 --><ScalarVariable name="muscle.glmed1_l.normalized_force" valueReference="405" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 407 --><ScalarVariable name="muscle.glmed2_l.normalized_force" valueReference="406" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 408 --><ScalarVariable name="muscle.glmed3_l.normalized_force" valueReference="407" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 409 --><ScalarVariable name="muscle.recfem_l.normalized_force" valueReference="408" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 410 --><ScalarVariable name="muscle.bflh_l.normalized_force" valueReference="409" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 411 --><ScalarVariable name="muscle.semimem_l.normalized_force" valueReference="410" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 412 --><ScalarVariable name="muscle.semiten_l.normalized_force" valueReference="411" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 413 --><ScalarVariable name="muscle.gasmed_l.normalized_force" valueReference="412" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 414 --><ScalarVariable name="muscle.gaslat_l.normalized_force" valueReference="413" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 415 --><ScalarVariable name="muscle.vasint_l.normalized_force" valueReference="414" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 416 --><ScalarVariable name="muscle.vaslat_l.normalized_force" valueReference="415" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 417 --><ScalarVariable name="muscle.vasmed_l.normalized_force" valueReference="416" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 418 --><ScalarVariable name="muscle.edl_l.normalized_force" valueReference="417" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 419 --><ScalarVariable name="muscle.ehl_l.normalized_force" valueReference="418" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 420 --><ScalarVariable name="muscle.tibant_l.normalized_force" valueReference="419" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 421 --><ScalarVariable name="muscle.soleus_l.normalized_force" valueReference="420" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 422 --><ScalarVariable name="muscle.bfsh_l.normalized_force" valueReference="421" description="tendon force over the maximum isometric force" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 423 --><ScalarVariable name="muscles.passive_scale" valueReference="422" description="scale of every muscle passive fiber force (1 = Rajagopal with the De Groote curve)" causality="parameter" variability="fixed"><Real start="1.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 424 --><ScalarVariable name="muscles.walker_knee" valueReference="423" description="the paths of the muscles crossing the knee follow the Walker knee's tibial translation and rotation (false: the shank's pin alone)" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <!-- 425 --><ScalarVariable name="foot_r.heel.contact_vx" valueReference="424" description="forward velocity of the contact point (lowest point) of the heel sphere while it touches the floor, 0 otherwise: its slip, without the rolling of the sphere centre" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 426 --><ScalarVariable name="foot_r.toe.contact_vx" valueReference="425" description="forward velocity of the contact point (lowest point) of the two toe spheres (normal-force weighted) while it touches the floor, 0 otherwise: its slip, without the rolling of the sphere centre" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 427 --><ScalarVariable name="foot_l.heel.contact_vx" valueReference="426" description="forward velocity of the contact point (lowest point) of the heel sphere while it touches the floor, 0 otherwise: its slip, without the rolling of the sphere centre" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 428 --><ScalarVariable name="foot_l.toe.contact_vx" valueReference="427" description="forward velocity of the contact point (lowest point) of the two toe spheres (normal-force weighted) while it touches the floor, 0 otherwise: its slip, without the rolling of the sphere centre" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- 429 --><ScalarVariable name="harness.trolley_friction" valueReference="428" description="rolling-resistance coefficient of the trolley the harness rope hangs from: while the harness pulls with force T it brakes the attachment horizontally with up to this × T (regularized over 0.05 m/s); 0 = a frictionless trolley" causality="parameter" variability="fixed"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <!-- 430 --><ScalarVariable name="body.mass" valueReference="429" description="total mass of the body's segments; the weight that ground and harness forces are judged against is this × 9.80665 m/s²" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="kg"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="430"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
