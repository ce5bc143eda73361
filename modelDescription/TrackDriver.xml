<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TrackDriver" guid="{ab35532a-8961-8a40-2b33-18f21bbf577a}" description="Virtual driver of a road plan: preview path following on the lane centre and a speed plan with a PI controller; car pose and speed in, steering-wheel angle, engine torque and brake pressure out" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TrackDriver" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
      <DisplayUnit name="h/km" factor="0.2777777777777778"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="150.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="driver.ayMax" valueReference="0" description="Lateral acceleration a_y,max of the speed plan v = sqrt(a_y,max/|kappa|) (the driver does not know the grip)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="7.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="driver.axBrake" valueReference="1" description="Deceleration limit of the speed plan (its backward pass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="4.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="driver.axAccel" valueReference="2" description="Acceleration limit of the speed plan (its forward pass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="2.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="driver.speedLimit" valueReference="3" description="The driver&apos;s speed limit (the plan uses the lower of this and the track&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="27.77777777777778" min="0.1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="driver.startSpeed" valueReference="4" description="Speed at the start of the plan (0: from rest)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="driver.previewTime" valueReference="5" description="Preview time T_p: the preview point is L = max(L_min, T_p v) ahead on the lane centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.4" min="0.01"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="driver.previewMin" valueReference="6" description="Shortest preview distance L_min (steering and speed preview)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5.0" min="0.1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="driver.speedPreviewTime" valueReference="7" description="Speed preview T_v: the speed reference is the plan at max(L_min, T_v v) ahead" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5" min="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="driver.steeringRatio" valueReference="8" description="Steering ratio: steering-wheel angle / front-wheel angle (the car&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="16.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="driver.wheelbase" valueReference="9" description="Wheelbase of the kinematic steering law delta = atan(l kappa)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.7" min="0.1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="driver.maxSteeringWheelAngle" valueReference="10" description="Largest steering-wheel angle (either way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="9.42477796076938" min="0.01"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="driver.kp" valueReference="11" description="Proportional gain of the speed controller (pedal fraction per m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.5" min="0.0001"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="driver.ki" valueReference="12" description="Integral gain of the speed controller (pedal fraction per m/s per s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="driver.maxEngineTorque" valueReference="13" description="Engine torque at full throttle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="250.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="driver.maxBrakePressure" valueReference="14" description="Brake pressure at full brake" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000000.0" min="1000.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="road.track" valueReference="15" description="Road plan: c1 (the built-in 2500 m C1 road) or a plan CSV file (docs/track.md), absolute or relative to the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="c1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="car.x" valueReference="16" description="Car position x in the world plane (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="car.y" valueReference="17" description="Car position y in the world plane (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="car.yaw" valueReference="18" description="Car yaw angle (heading of its x axis from the world x axis, counter-clockwise)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="car.speed" valueReference="19" description="Car forward speed" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="driver.steeringWheelAngle" valueReference="20" description="Steering-wheel angle (positive to the left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="driver.engineTorque" valueReference="21" description="Engine torque demand (throttle x driver.maxEngineTorque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="driver.brakePressure" valueReference="22" description="Brake pressure demand (brake x driver.maxBrakePressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="driver.s" valueReference="23" description="Station of the car along the plan" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="driver.n" valueReference="24" description="Lateral offset of the car from the plan&apos;s reference line (positive to the left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="driver.vPlan" valueReference="25" description="Planned speed at the car&apos;s station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="driver.vRef" valueReference="26" description="Speed reference of the controller (the plan at the speed preview)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="driver.previewDistance" valueReference="27" description="Preview distance L = max(L_min, T_p v)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="driver.speedIntegral" valueReference="28" description="Integral I of the speed controller (pedal fraction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="road.length" valueReference="29" description="Length of the plan" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="road.laneWidth" valueReference="30" description="Width of the driving lane" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="17 18 19 20" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="29"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
