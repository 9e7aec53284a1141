<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="integrator" guid="{3c8a5e0f-71d2-4b6e-9a4f-0d2e6b1c8f57}"
  description="Test FMU for the master algorithms: y' = gain·u, integrated exactly with u held over the step; two instances make a linear oscillator"
  generationTool="hand-maintained; this file is the single source of truth for names and value references"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="integrator" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logEvents" description="initialization, resets, state save and restore"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logStatusDiscard" description="steps refused"/>
    <Category name="logStatusError" description="errors: bad calls, bad values"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" description="input" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" description="state and output" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="2" description="y' = gain·u" causality="parameter" variability="tunable"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="y0" valueReference="3" description="initial y" causality="parameter" variability="fixed"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="fail_at" valueReference="4" description="the step that starts at or after this time fails with fmi2Error (test of error handling; negative = never)" causality="parameter" variability="fixed"><Real start="-1.0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
