<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Engine" guid="{0e5c105a-1a0e-6c4e-bc21-c9e8a96a97ca}" description="Heavy-truck diesel engine: full-load and motoring torque over speed, idle governor, first-order torque build-up; throttle and speed in, torque out" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Engine" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="engine.idleSpeed" valueReference="0" description="Idle speed omega_idle the idle governor holds (at least 1 rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="62.83185307179586" min="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="engine.governorGain" valueReference="1" description="Idle governor gain K_gov: throttle added per relative speed deficit (omega_idle - omega)/omega_idle; 0 = no governor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="20.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="engine.timeConstant" valueReference="2" description="Time constant tau of the first-order torque build-up (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.3" min="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="engine.torqueTable" valueReference="3" description="CSV of the torque curves (header speed_rpm, full_load_Nm, motoring_Nm; strictly increasing speed), absolute or relative to the FMU&apos;s resources folder; empty: the built-in 12 L Euro VI truck diesel" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="engine.throttle" valueReference="4" description="Throttle (accelerator pedal) u, 0 to 1; outside it is clamped and reported once" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="engine.speed" valueReference="5" description="Crankshaft speed omega (from the vehicle&apos;s drive line)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="62.83185307179586"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="engine.torque" valueReference="6" description="Torque on the crankshaft min(T, T_full(omega)): T the first-order build-up of the demand" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="engine.torqueDemand" valueReference="7" description="Torque demand u_eff*T_full - (1 - u_eff)*T_fric at the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="engine.fullLoadTorque" valueReference="8" description="Full-load torque T_full at the current speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="engine.motoringTorque" valueReference="9" description="Motoring (friction and pumping) torque T_fric at the current speed, a drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="engine.power" valueReference="10" description="Power T*omega on the crankshaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="engine.throttleInUse" valueReference="11" description="Throttle in use u_eff = max(clamp(u, 0, 1), u_gov)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="engine.throttleClamped" valueReference="12" description="The throttle input is outside 0 to 1 and is clamped" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="engine.governorActive" valueReference="13" description="The idle governor adds throttle (speed below idle)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="engine.maxSpeed" valueReference="14" description="Speed of the last row of the torque table (high idle for the built-in curve)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="engine.peakTorque" valueReference="15" description="Largest full-load torque of the table" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="5 6" dependenciesKind="dependent dependent"/>
      <Unknown index="9" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="11" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="5 6" dependenciesKind="dependent dependent"/>
      <Unknown index="13" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="14" dependencies="5 6" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
