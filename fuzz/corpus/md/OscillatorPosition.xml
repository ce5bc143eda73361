<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OscillatorPosition" guid="{41958dff-b6ec-8434-a7e4-a7938fe7f9d6}" description="Half of a split harmonic oscillator: integrates the position x&apos; = v from the velocity input (test model)" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OscillatorPosition" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: always logged"/>
    <Category name="logStatusFatal" description="Fatal errors: always logged"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded steps and why"/>
    <Category name="logCalls" description="Every call of an fmi2 function"/>
    <Category name="logEvents" description="Model events (contact changes, solver information)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="x0" valueReference="0" description="Initial position x(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="maxStep" valueReference="1" description="Largest communication step accepted; a longer one is discarded (0: unlimited)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="v" valueReference="2" description="Velocity input, held over a communication step" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x" valueReference="3" description="Position (the state): x += v·h per communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
