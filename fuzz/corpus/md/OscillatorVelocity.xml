<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OscillatorVelocity" guid="{f7fa4bd1-49b6-91a6-13f8-93944a0725f8}" description="Half of a split harmonic oscillator: integrates the velocity v&apos; = -omega^2 x from the position input (test model)" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OscillatorVelocity" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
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
    <ScalarVariable name="omega" valueReference="0" description="Angular frequency of the oscillator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="v0" valueReference="1" description="Initial velocity v(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="maxStep" valueReference="2" description="Largest communication step accepted; a longer one is discarded (0: unlimited)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x" valueReference="3" description="Position input, held over a communication step" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="v" valueReference="4" description="Velocity (the state): v -= omega^2·x·h per communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
