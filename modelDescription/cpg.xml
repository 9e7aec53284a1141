<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="cpg" guid="{4b2d6c1e-9a57-4f0b-8c33-5e1f7a2d9c60}"
  description="Spinal controller of the seed (Shachykov, Shuliak, Henaff, IJCNN 2019): 8 CPGs (hip1, hip2, knee, ankle per leg), RG-PF-MN-SN layers"
  generationTool="hand-maintained; this file is the single source of truth for names and value references"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="cpg" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="1/rad"><BaseUnit rad="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/m"><BaseUnit m="-1" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, resets, state save and restore"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logStatusDiscard" description="steps refused"/>
    <Category name="logStatusError" description="errors: bad calls, bad values"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="mlr.alpha" valueReference="0" description="alphaMLR: brain-stem gain on every PF neuron (larger = squarer bursts)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="mlr.theta" valueReference="1" description="thetaMLR: brain-stem threshold shift on every PF neuron (5 = freeze)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="mlr.rhythm" valueReference="2" description="descending rhythmic teaching signal R(t) for Hebbian frequency learning" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="trunk.pitch" valueReference="3" description="trunk angle in the sagittal plane, + = leaning backwards" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="r.heel.force" valueReference="4" description="vertical ground force on the heel sphere" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="r.toe.force" valueReference="5" description="vertical ground force on the two toe spheres (sum)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="l.heel.force" valueReference="6" description="vertical ground force on the heel sphere" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="l.toe.force" valueReference="7" description="vertical ground force on the two toe spheres (sum)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="r.hip1.flex.fiber_velocity" valueReference="8" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="r.hip1.ext.fiber_velocity" valueReference="9" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="r.hip2.flex.fiber_velocity" valueReference="10" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="r.hip2.ext.fiber_velocity" valueReference="11" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="r.knee.flex.fiber_velocity" valueReference="12" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="r.knee.ext.fiber_velocity" valueReference="13" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="r.ankle.flex.fiber_velocity" valueReference="14" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="r.ankle.ext.fiber_velocity" valueReference="15" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="l.hip1.flex.fiber_velocity" valueReference="16" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="l.hip1.ext.fiber_velocity" valueReference="17" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="l.hip2.flex.fiber_velocity" valueReference="18" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="l.hip2.ext.fiber_velocity" valueReference="19" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="l.knee.flex.fiber_velocity" valueReference="20" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="l.knee.ext.fiber_velocity" valueReference="21" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="l.ankle.flex.fiber_velocity" valueReference="22" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="l.ankle.ext.fiber_velocity" valueReference="23" description="fiber velocity of the group's representative muscle, optimal fiber lengths per second (+ = lengthening)" causality="input" variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="r.hip1.flex.excitation" valueReference="24" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="r.hip1.flex.rg" valueReference="25" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="r.hip1.flex.pf" valueReference="26" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="r.hip1.flex.mn" valueReference="27" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="r.hip1.flex.ia" valueReference="28" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="r.hip1.ext.excitation" valueReference="29" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="r.hip1.ext.rg" valueReference="30" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="r.hip1.ext.pf" valueReference="31" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="r.hip1.ext.mn" valueReference="32" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="r.hip1.ext.ia" valueReference="33" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="r.hip2.flex.excitation" valueReference="34" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="r.hip2.flex.rg" valueReference="35" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="r.hip2.flex.pf" valueReference="36" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="r.hip2.flex.mn" valueReference="37" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="r.hip2.flex.ia" valueReference="38" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="r.hip2.ext.excitation" valueReference="39" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="r.hip2.ext.rg" valueReference="40" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="r.hip2.ext.pf" valueReference="41" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="r.hip2.ext.mn" valueReference="42" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="r.hip2.ext.ia" valueReference="43" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="r.knee.flex.excitation" valueReference="44" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="r.knee.flex.rg" valueReference="45" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="r.knee.flex.pf" valueReference="46" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="r.knee.flex.mn" valueReference="47" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="r.knee.flex.ia" valueReference="48" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="r.knee.ext.excitation" valueReference="49" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="r.knee.ext.rg" valueReference="50" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="r.knee.ext.pf" valueReference="51" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="r.knee.ext.mn" valueReference="52" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="r.knee.ext.ia" valueReference="53" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="r.ankle.flex.excitation" valueReference="54" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="r.ankle.flex.rg" valueReference="55" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="r.ankle.flex.pf" valueReference="56" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="r.ankle.flex.mn" valueReference="57" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="r.ankle.flex.ia" valueReference="58" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="r.ankle.ext.excitation" valueReference="59" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="r.ankle.ext.rg" valueReference="60" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="r.ankle.ext.pf" valueReference="61" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="r.ankle.ext.mn" valueReference="62" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="r.ankle.ext.ia" valueReference="63" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="l.hip1.flex.excitation" valueReference="64" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="l.hip1.flex.rg" valueReference="65" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="l.hip1.flex.pf" valueReference="66" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="l.hip1.flex.mn" valueReference="67" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="l.hip1.flex.ia" valueReference="68" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="l.hip1.ext.excitation" valueReference="69" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="l.hip1.ext.rg" valueReference="70" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="l.hip1.ext.pf" valueReference="71" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="l.hip1.ext.mn" valueReference="72" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="l.hip1.ext.ia" valueReference="73" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="l.hip2.flex.excitation" valueReference="74" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="l.hip2.flex.rg" valueReference="75" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="l.hip2.flex.pf" valueReference="76" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="l.hip2.flex.mn" valueReference="77" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="l.hip2.flex.ia" valueReference="78" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="l.hip2.ext.excitation" valueReference="79" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="l.hip2.ext.rg" valueReference="80" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="l.hip2.ext.pf" valueReference="81" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="l.hip2.ext.mn" valueReference="82" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="l.hip2.ext.ia" valueReference="83" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="l.knee.flex.excitation" valueReference="84" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="l.knee.flex.rg" valueReference="85" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="l.knee.flex.pf" valueReference="86" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="l.knee.flex.mn" valueReference="87" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="l.knee.flex.ia" valueReference="88" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="l.knee.ext.excitation" valueReference="89" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="l.knee.ext.rg" valueReference="90" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="l.knee.ext.pf" valueReference="91" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="l.knee.ext.mn" valueReference="92" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="l.knee.ext.ia" valueReference="93" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="l.ankle.flex.excitation" valueReference="94" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="l.ankle.flex.rg" valueReference="95" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="l.ankle.flex.pf" valueReference="96" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="l.ankle.flex.mn" valueReference="97" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="l.ankle.flex.ia" valueReference="98" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="l.ankle.ext.excitation" valueReference="99" description="motoneuron output sent to every muscle of the group" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="l.ankle.ext.rg" valueReference="100" description="rhythm-generator membrane potential V" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="l.ankle.ext.pf" valueReference="101" description="pattern-formation neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="l.ankle.ext.mn" valueReference="102" description="motoneuron output before the muscle gain w_m" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="l.ankle.ext.ia" valueReference="103" description="Ia (muscle-stretch) sensory neuron output" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="r.gb" valueReference="104" description="heel ground-contact sensory neuron" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="r.gf" valueReference="105" description="toe ground-contact sensory neuron" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="l.gb" valueReference="106" description="heel ground-contact sensory neuron" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="l.gf" valueReference="107" description="toe ground-contact sensory neuron" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="fb" valueReference="108" description="trunk leaning-back sensory neuron" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="ff" valueReference="109" description="trunk leaning-forward sensory neuron" causality="output" variability="continuous" initial="calculated">
      <Real min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="rg.learned_frequency" valueReference="110" description="small-signal RG frequency from the current (learned) sigma_s, mean over all cells" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="hip1.pf.alpha" valueReference="111" description="PF sigmoid slope" causality="parameter" variability="tunable">
      <Real start="5.0" min="0.5" max="10.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="hip1.pf.theta" valueReference="112" description="PF sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="hip1.mn.alpha" valueReference="113" description="MN sigmoid slope" causality="parameter" variability="tunable">
      <Real start="8.0" min="2.0" max="20.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="hip1.mn.theta" valueReference="114" description="MN sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.1" max="0.9"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="hip1.w_ia" valueReference="115" description="weight of the own Ia neuron onto the MN" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="2.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="hip1.w_m" valueReference="116" description="MN to muscle gain" causality="parameter" variability="tunable">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="hip2.pf.alpha" valueReference="117" description="PF sigmoid slope" causality="parameter" variability="tunable">
      <Real start="5.0" min="0.5" max="10.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="hip2.pf.theta" valueReference="118" description="PF sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="hip2.mn.alpha" valueReference="119" description="MN sigmoid slope" causality="parameter" variability="tunable">
      <Real start="8.0" min="2.0" max="20.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="hip2.mn.theta" valueReference="120" description="MN sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.1" max="0.9"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="hip2.w_ia" valueReference="121" description="weight of the own Ia neuron onto the MN" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="2.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="hip2.w_m" valueReference="122" description="MN to muscle gain" causality="parameter" variability="tunable">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="knee.pf.alpha" valueReference="123" description="PF sigmoid slope" causality="parameter" variability="tunable">
      <Real start="5.0" min="0.5" max="10.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="knee.pf.theta" valueReference="124" description="PF sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="knee.mn.alpha" valueReference="125" description="MN sigmoid slope" causality="parameter" variability="tunable">
      <Real start="8.0" min="2.0" max="20.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="knee.mn.theta" valueReference="126" description="MN sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.1" max="0.9"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="knee.w_ia" valueReference="127" description="weight of the own Ia neuron onto the MN" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="2.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="knee.w_m" valueReference="128" description="MN to muscle gain" causality="parameter" variability="tunable">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="ankle.pf.alpha" valueReference="129" description="PF sigmoid slope" causality="parameter" variability="tunable">
      <Real start="5.0" min="0.5" max="10.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="ankle.pf.theta" valueReference="130" description="PF sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="ankle.mn.alpha" valueReference="131" description="MN sigmoid slope" causality="parameter" variability="tunable">
      <Real start="8.0" min="2.0" max="20.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="ankle.mn.theta" valueReference="132" description="MN sigmoid threshold" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.1" max="0.9"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="ankle.w_ia" valueReference="133" description="weight of the own Ia neuron onto the MN" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="2.0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="ankle.w_m" valueReference="134" description="MN to muscle gain" causality="parameter" variability="tunable">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="hip1.w_fb" valueReference="135" description="connection weight of FB (leaning back) onto the hip1 PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="hip1.w_ff" valueReference="136" description="connection weight of FF (leaning forward) onto the hip1 PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="hip1.w_gb" valueReference="137" description="connection weight of GB (heel load) onto the hip1 PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="hip1.w_gf" valueReference="138" description="connection weight of GF (toe load) onto the hip1 PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="hip2.w_sh1" valueReference="139" description="connection weight of Ia of hip1 flex (SH1) onto the hip2 PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="hip2.w_gb" valueReference="140" description="connection weight of GB (heel load) onto the hip2 PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="hip2.w_gf" valueReference="141" description="connection weight of GF (toe load) onto the hip2 PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="knee.w_sh2_flex" valueReference="142" description="connection weight of Ia of hip2 flex (SH2), excitatory onto the knee PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="knee.w_sh2_ext" valueReference="143" description="connection weight of Ia of hip2 flex (SH2), inhibitory onto the knee PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="ankle.w_sh2" valueReference="144" description="connection weight of Ia of hip2 flex (SH2) onto the ankle PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="ankle.w_fb" valueReference="145" description="connection weight of FB (leaning back) onto the ankle PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="ankle.w_ff" valueReference="146" description="connection weight of FF (leaning forward) onto the ankle PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="ankle.w_gb" valueReference="147" description="connection weight of GB (heel load) onto the ankle PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="ankle.w_gf" valueReference="148" description="connection weight of GF (toe load) onto the ankle PF layer" causality="parameter" variability="tunable">
      <Real start="0.5" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="hip1.phase" valueReference="149" description="initial RG phase of the right-leg CPG as a fraction of a period (left leg: +0.5)" causality="parameter" variability="fixed">
      <Real start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="hip2.phase" valueReference="150" description="initial RG phase of the right-leg CPG as a fraction of a period (left leg: +0.5)" causality="parameter" variability="fixed">
      <Real start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="knee.phase" valueReference="151" description="initial RG phase of the right-leg CPG as a fraction of a period (left leg: +0.5)" causality="parameter" variability="fixed">
      <Real start="0.95" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="ankle.phase" valueReference="152" description="initial RG phase of the right-leg CPG as a fraction of a period (left leg: +0.5)" causality="parameter" variability="fixed">
      <Real start="0.05" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="hip1.ia.theta" valueReference="153" description="Ia neuron threshold on the stretch velocity" causality="parameter" variability="tunable">
      <Real start="0.1" min="0.0" max="0.3" unit="1/s"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="hip2.ia.theta" valueReference="154" description="Ia neuron threshold on the stretch velocity" causality="parameter" variability="tunable">
      <Real start="0.1" min="0.0" max="0.3" unit="1/s"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="knee.ia.theta" valueReference="155" description="Ia neuron threshold on the stretch velocity" causality="parameter" variability="tunable">
      <Real start="0.1" min="0.0" max="0.3" unit="1/s"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="ankle.ia.theta" valueReference="156" description="Ia neuron threshold on the stretch velocity" causality="parameter" variability="tunable">
      <Real start="0.1" min="0.0" max="0.3" unit="1/s"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="rg.tau_m" valueReference="157" description="RG membrane time constant" causality="parameter" variability="fixed">
      <Real start="0.35" min="0.001" max="100.0" unit="s"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="rg.tau_s" valueReference="158" description="RG slow-current time constant" causality="parameter" variability="fixed">
      <Real start="3.5" min="0.001" max="100.0" unit="s"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="rg.sigma_f" valueReference="159" description="RG fast-current gain" causality="parameter" variability="fixed">
      <Real start="1.5" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="rg.amplitude" valueReference="160" description="RG amplitude scale Af" causality="parameter" variability="fixed">
      <Real start="1.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="rg.w_inh" valueReference="161" description="mutual inhibition between flex and ext RG cells" causality="parameter" variability="fixed">
      <Real start="0.3" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="rg.frequency" valueReference="162" description="nominal RG frequency: sets sigma_s by the small-signal closed form" causality="parameter" variability="fixed">
      <Real start="0.9" min="0.05" max="5.0" unit="Hz"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="rg.step" valueReference="163" description="internal RK4 step (communication steps are sub-stepped)" causality="parameter" variability="fixed">
      <Real start="0.001" min="1e-05" max="0.01" unit="s"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="rg.epsilon" valueReference="164" description="Hebbian frequency-learning rate (0 = off)" causality="parameter" variability="tunable">
      <Real start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="sn.ia.alpha" valueReference="165" description="Ia sigmoid slope" causality="parameter" variability="tunable">
      <Real start="20.0" min="0.0" max="1000.0" unit="s"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="sn.ground.alpha" valueReference="166" description="GB/GF sigmoid slope on force / body weight" causality="parameter" variability="tunable">
      <Real start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="sn.ground.theta" valueReference="167" description="GB/GF threshold on force / body weight" causality="parameter" variability="tunable">
      <Real start="0.2" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="sn.ground.tau" valueReference="168" description="low-pass time constant on the ground forces (0 = none)" causality="parameter" variability="tunable">
      <Real start="0.01" min="0.0" max="10.0" unit="s"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="sn.trunk.alpha" valueReference="169" description="FB/FF sigmoid slope" causality="parameter" variability="tunable">
      <Real start="20.0" min="0.0" max="1000.0" unit="1/rad"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="sn.trunk.theta_back" valueReference="170" description="FB threshold" causality="parameter" variability="tunable">
      <Real start="0.05" min="-1.0" max="1.0" unit="rad"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="sn.trunk.theta_front" valueReference="171" description="FF threshold" causality="parameter" variability="tunable">
      <Real start="-0.15" min="-1.0" max="1.0" unit="rad"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="sn.body_weight" valueReference="172" description="body weight that normalizes the ground forces (75.337 kg)" causality="parameter" variability="tunable">
      <Real start="738.8" min="1.0" max="100000.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="r.hip1.ext.force" valueReference="173" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="r.hip2.ext.force" valueReference="174" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="r.knee.flex.force" valueReference="175" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="r.knee.ext.force" valueReference="176" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="r.ankle.ext.force" valueReference="177" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="r.hip1.flex.fiber_length" valueReference="178" description="fiber length of the representative muscle in optimal fiber lengths (reflexes)" causality="input" variability="continuous"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="r.hip2.ext.fiber_length" valueReference="179" description="fiber length of the representative muscle in optimal fiber lengths (reflexes)" causality="input" variability="continuous"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="r.ankle.flex.fiber_length" valueReference="180" description="fiber length of the representative muscle in optimal fiber lengths (reflexes)" causality="input" variability="continuous"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="r.knee.angle" valueReference="181" description="knee flexion (reflexes)" causality="input" variability="continuous"><Real start="0.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="r.knee.speed" valueReference="182" description="knee flexion rate (reflexes)" causality="input" variability="continuous"><Real start="0.0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="r.hip.angle" valueReference="183" description="hip flexion (swing-leg placement)" causality="input" variability="continuous"><Real start="0.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="r.hip.speed" valueReference="184" description="hip flexion rate (swing-leg placement)" causality="input" variability="continuous"><Real start="0.0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="l.hip1.ext.force" valueReference="185" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="l.hip2.ext.force" valueReference="186" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="l.knee.flex.force" valueReference="187" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="l.knee.ext.force" valueReference="188" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="l.ankle.ext.force" valueReference="189" description="force over maximum isometric force of the representative muscle (reflexes)" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="l.hip1.flex.fiber_length" valueReference="190" description="fiber length of the representative muscle in optimal fiber lengths (reflexes)" causality="input" variability="continuous"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="l.hip2.ext.fiber_length" valueReference="191" description="fiber length of the representative muscle in optimal fiber lengths (reflexes)" causality="input" variability="continuous"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="l.ankle.flex.fiber_length" valueReference="192" description="fiber length of the representative muscle in optimal fiber lengths (reflexes)" causality="input" variability="continuous"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="l.knee.angle" valueReference="193" description="knee flexion (reflexes)" causality="input" variability="continuous"><Real start="0.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="l.knee.speed" valueReference="194" description="knee flexion rate (reflexes)" causality="input" variability="continuous"><Real start="0.0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="l.hip.angle" valueReference="195" description="hip flexion (swing-leg placement)" causality="input" variability="continuous"><Real start="0.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="l.hip.speed" valueReference="196" description="hip flexion rate (swing-leg placement)" causality="input" variability="continuous"><Real start="0.0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="trunk.pitch_speed" valueReference="197" description="trunk pitch rate, + = tilting backwards (reflexes)" causality="input" variability="continuous"><Real start="0.0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="pelvis.forward_speed" valueReference="198" description="forward speed of the pelvis (swing-leg placement)" causality="input" variability="continuous"><Real start="0.0" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="r.hip1.flex.reflex" valueReference="199" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.hip1.ext.reflex" valueReference="200" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.hip2.flex.reflex" valueReference="201" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.hip2.ext.reflex" valueReference="202" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.knee.flex.reflex" valueReference="203" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.knee.ext.reflex" valueReference="204" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.ankle.flex.reflex" valueReference="205" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.ankle.ext.reflex" valueReference="206" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="r.stance" valueReference="207" description="1 in stance, 0 in swing (load switch)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.hip1.flex.reflex" valueReference="208" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.hip1.ext.reflex" valueReference="209" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.hip2.flex.reflex" valueReference="210" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.hip2.ext.reflex" valueReference="211" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.knee.flex.reflex" valueReference="212" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.knee.ext.reflex" valueReference="213" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.ankle.flex.reflex" valueReference="214" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.ankle.ext.reflex" valueReference="215" description="reflex drive after the descending gate" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.stance" valueReference="216" description="1 in stance, 0 in swing (load switch)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="reflex.enabled" valueReference="217" description="extension: Geyer-Herr reflex layer on the motoneurons (off = the seed)" causality="parameter" variability="tunable"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="reflex.gate_theta" valueReference="218" description="theta_MLR at which the reflexes are fully gated off" causality="parameter" variability="tunable"><Real start="1.0" min="0.01" max="10.0"/></ScalarVariable>
    <ScalarVariable name="reflex.delay.hip" valueReference="219" description="neural delay of the hip reflexes" causality="parameter" variability="tunable"><Real start="0.005" min="0.0" max="0.1" unit="s"/></ScalarVariable>
    <ScalarVariable name="reflex.delay.knee" valueReference="220" description="neural delay of the knee reflexes" causality="parameter" variability="tunable"><Real start="0.01" min="0.0" max="0.1" unit="s"/></ScalarVariable>
    <ScalarVariable name="reflex.delay.ankle" valueReference="221" description="neural delay of the ankle reflexes (and GAS)" causality="parameter" variability="tunable"><Real start="0.02" min="0.0" max="0.1" unit="s"/></ScalarVariable>
    <ScalarVariable name="reflex.sol_force" valueReference="222" description="stance: soleus positive force feedback" causality="parameter" variability="tunable"><Real start="1.2" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="reflex.gas_force" valueReference="223" description="stance: gastrocnemius positive force feedback" causality="parameter" variability="tunable"><Real start="1.1" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="reflex.vas_force" valueReference="224" description="stance: vasti positive force feedback" causality="parameter" variability="tunable"><Real start="1.15" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="reflex.ta_length" valueReference="225" description="tibialis anterior length feedback (stance and swing)" causality="parameter" variability="tunable"><Real start="1.1" min="0.0" max="5.0"/></ScalarVariable>
    <ScalarVariable name="reflex.ta_offset" valueReference="226" description="tibialis anterior length offset (optimal fiber lengths)" causality="parameter" variability="tunable"><Real start="0.71" min="0.3" max="1.5"/></ScalarVariable>
    <ScalarVariable name="reflex.sol_ta" valueReference="227" description="stance: soleus force inhibition of tibialis anterior" causality="parameter" variability="tunable"><Real start="0.3" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="reflex.vas_knee" valueReference="228" description="stance: knee-hyperextension inhibition of the vasti (1/rad)" causality="parameter" variability="tunable"><Real start="2.0" min="0.0" max="10.0"/></ScalarVariable>
    <ScalarVariable name="reflex.vas_knee_offset" valueReference="229" description="stance: knee flexion below which the vasti are inhibited while extending" causality="parameter" variability="tunable"><Real start="0.17" min="0.0" max="0.6" unit="rad"/></ScalarVariable>
    <ScalarVariable name="reflex.vas_contra" valueReference="230" description="stance: vasti inhibition by the other leg load in double support (trailing leg)" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="5.0"/></ScalarVariable>
    <ScalarVariable name="reflex.trunk_kp" valueReference="231" description="stance: trunk-lean proportional gain onto the hip (1/rad)" causality="parameter" variability="tunable"><Real start="1.91" min="0.0" max="10.0"/></ScalarVariable>
    <ScalarVariable name="reflex.trunk_kd" valueReference="232" description="stance: trunk-lean derivative gain onto the hip (s/rad)" causality="parameter" variability="tunable"><Real start="0.2" min="0.0" max="2.0"/></ScalarVariable>
    <ScalarVariable name="reflex.trunk_ref" valueReference="233" description="reference forward trunk lean" causality="parameter" variability="tunable"><Real start="0.105" min="-0.3" max="0.3" unit="rad"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_init" valueReference="234" description="double support: hip flexor drive added (gluteus drive removed) on the trailing leg" causality="parameter" variability="tunable"><Real start="0.25" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="reflex.hfl_length" valueReference="235" description="swing: hip flexor length feedback" causality="parameter" variability="tunable"><Real start="0.35" min="0.0" max="5.0"/></ScalarVariable>
    <ScalarVariable name="reflex.hfl_offset" valueReference="236" description="swing: hip flexor length offset (optimal fiber lengths)" causality="parameter" variability="tunable"><Real start="0.6" min="0.3" max="1.5"/></ScalarVariable>
    <ScalarVariable name="reflex.ham_hfl" valueReference="237" description="swing: hamstring length inhibition of the hip flexors" causality="parameter" variability="tunable"><Real start="4.0" min="0.0" max="10.0"/></ScalarVariable>
    <ScalarVariable name="reflex.ham_offset" valueReference="238" description="swing: hamstring length offset (optimal fiber lengths)" causality="parameter" variability="tunable"><Real start="0.85" min="0.3" max="1.5"/></ScalarVariable>
    <ScalarVariable name="reflex.hfl_lean" valueReference="239" description="swing: hip flexor drive from the forward lean error (1/rad)" causality="parameter" variability="tunable"><Real start="1.15" min="0.0" max="5.0"/></ScalarVariable>
    <ScalarVariable name="reflex.glu_force" valueReference="240" description="swing: gluteus force feedback (late-swing braking)" causality="parameter" variability="tunable"><Real start="0.4" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="reflex.ham_force" valueReference="241" description="swing: hamstring force feedback (late-swing braking)" causality="parameter" variability="tunable"><Real start="0.65" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_kp" valueReference="242" description="swing-leg placement: proportional gain on the thigh angle (1/rad; 0 = off)" causality="parameter" variability="tunable"><Real start="0.0" min="0.0" max="10.0"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_kd" valueReference="243" description="swing-leg placement: derivative gain on the thigh angle (s/rad)" causality="parameter" variability="tunable"><Real start="0.0" min="0.0" max="2.0"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_angle" valueReference="244" description="swing-leg placement: target thigh angle to the vertical at zero speed" causality="parameter" variability="tunable"><Real start="0.35" min="-0.5" max="1.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_speed_gain" valueReference="245" description="swing-leg placement: target thigh angle per forward speed (rad per m/s)" causality="parameter" variability="tunable"><Real start="0.1" min="-1.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="stance.load_on" valueReference="246" description="load (force over body weight) above which a swing leg touches down" causality="parameter" variability="tunable"><Real start="0.1" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="stance.load_off" valueReference="247" description="load below which a stance leg lifts off" causality="parameter" variability="tunable"><Real start="0.05" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="stance.dwell" valueReference="248" description="minimum time in stance or swing before the next switch" causality="parameter" variability="tunable"><Real start="0.15" min="0.0" max="1.0" unit="s"/></ScalarVariable>
    <ScalarVariable name="reset.enabled" valueReference="249" description="extension: reset the leg RG phases at its touchdown (off = the seed)" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="reset.phase" valueReference="250" description="touchdown phase (fraction of a period) added to each CPG phase at a reset" causality="parameter" variability="fixed"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="gain.hip1.flex" valueReference="251" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="gain.hip1.ext" valueReference="252" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="gain.hip2.flex" valueReference="253" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="gain.hip2.ext" valueReference="254" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="gain.knee.flex" valueReference="255" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="gain.knee.ext" valueReference="256" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="gain.ankle.flex" valueReference="257" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="gain.ankle.ext" valueReference="258" description="extension: gain on the final excitation of the group" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="3.0"/></ScalarVariable>
    <ScalarVariable name="prestim.hip1.flex" valueReference="259" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.05" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="prestim.hip1.ext" valueReference="260" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.05" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="prestim.hip2.flex" valueReference="261" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.01" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="prestim.hip2.ext" valueReference="262" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.05" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="prestim.knee.flex" valueReference="263" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.01" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="prestim.knee.ext" valueReference="264" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.09" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="prestim.ankle.flex" valueReference="265" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.01" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="prestim.ankle.ext" valueReference="266" description="reflex layer: constant prestimulation of the group (Geyer-Herr S0)" causality="parameter" variability="tunable"><Real start="0.01" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="r.knee.bfsh.excitation" valueReference="267" description="excitation of the short head of biceps femoris: the knee-flexor group's (its reflex drive times reflex.bfsh_gas) plus the swing knee drive (equal to the group's when reflex.swing_knee_kp and _kd are 0 and reflex.bfsh_gas is 1)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="l.knee.bfsh.excitation" valueReference="268" description="excitation of the short head of biceps femoris: the knee-flexor group's (its reflex drive times reflex.bfsh_gas) plus the swing knee drive (equal to the group's when reflex.swing_knee_kp and _kd are 0 and reflex.bfsh_gas is 1)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="reflex.swing_knee_kp" valueReference="269" description="swing knee flexion onto BFSH: proportional gain on the knee flexion (1/rad; 0 = off)" causality="parameter" variability="tunable"><Real start="0.0" min="0.0" max="10.0"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_knee_kd" valueReference="270" description="swing knee flexion onto BFSH: derivative gain on the knee flexion rate (s/rad)" causality="parameter" variability="tunable"><Real start="0.0" min="0.0" max="2.0"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_knee_angle" valueReference="271" description="swing knee flexion onto BFSH: target knee flexion" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="2.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_knee_release" valueReference="272" description="swing knee flexion onto BFSH: fades out over this thigh angle before the placement target" causality="parameter" variability="tunable"><Real start="0.1" min="0.01" max="1.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="com.x" valueReference="273" description="forward position of the body's centre of mass (for the swing-leg placement's lead over the stance ankle)" causality="input" variability="continuous"><Real start="0.0" unit="m"/></ScalarVariable>
    <ScalarVariable name="r.ankle.x" valueReference="274" description="forward position of the ankle" causality="input" variability="continuous"><Real start="0.0" unit="m"/></ScalarVariable>
    <ScalarVariable name="l.ankle.x" valueReference="275" description="forward position of the ankle" causality="input" variability="continuous"><Real start="0.0" unit="m"/></ScalarVariable>
    <ScalarVariable name="reflex.swing_offset_gain" valueReference="276" description="swing-leg placement: gain c_d of the target thigh angle on how far the centre of mass is ahead of the stance ankle (SIMBICON; 0 = off)" causality="parameter" variability="tunable"><Real start="0.0" min="-5.0" max="5.0" unit="rad/m"/></ScalarVariable>
    <ScalarVariable name="stance.swing_min" valueReference="277" description="minimum swing time before a load ends the swing; a load earlier is a stumble (0 = stance.dwell alone)" causality="parameter" variability="tunable"><Real start="0.0" min="0.0" max="1.0" unit="s"/></ScalarVariable>
    <ScalarVariable name="reflex.stumble_flexion" valueReference="278" description="stumbling corrective reaction: drive onto BFSH and TA of a swing leg loaded before stance.swing_min (0 = off)" causality="parameter" variability="tunable"><Real start="0.0" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="reflex.bfsh_gas" valueReference="279" description="share of the knee-flexor group's reflex drive (GAS force feedback, prestimulation) that BFSH also gets: 1 = the group's excitation plus the swing knee drive, 0 = BFSH has its own reflexes only (Song and Geyer 2015)" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="reflex.ta_swing_shift" valueReference="280" description="added to the tibialis anterior's length offset reflex.ta_offset in swing (0 = the same law in stance and swing, Geyer and Herr 2010)" causality="parameter" variability="tunable"><Real start="0.0" min="-0.5" max="0.5"/></ScalarVariable>
    <ScalarVariable name="reflex.vas_swing" valueReference="281" description="share of the vasti's prestimulation prestim.knee.ext left in swing until the swing knee is released for the heel strike (reflex.swing_knee_release); 1 = the same in stance and swing, Geyer and Herr 2010; human vasti are silent through most of the swing" causality="parameter" variability="tunable"><Real start="1.0" min="0.0" max="1.0"/></ScalarVariable>
    <ScalarVariable name="reset.contra" valueReference="282" description="extension: a leg touching down within stance.dwell of the other leg's touchdown is reset (reset.enabled) half a period past its touchdown state, so that two feet loaded at once (a body hanging in the harness) do not reset both legs into one phase" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="stance.keep_one" valueReference="283" description="extension: a stance leg lifts off only while the other leg is in stance (Geyer and Herr 2010: swing begins as the other leg takes the load), so that two feet unloaded at once (a body rising in the harness) do not both swing" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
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
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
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
      <Unknown index="268"/>
      <Unknown index="269"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
