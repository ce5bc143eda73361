<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Driver" guid="{cf4372c3-73c5-0c72-5de1-bb139bc93d3f}" description="Longitudinal driver: PI speed control with anti-windup to throttle and brake torque, gear-shift schedule on engine speed" author="wheelroad developers" version="1.1" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Driver" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="driver.targetSpeed" valueReference="0" description="Target speed v_t when driver.schedule is empty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="10.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="driver.kp" valueReference="1" description="Proportional gain K_p: pedal (throttle or brake fraction) per m/s of speed error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.3" min="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="driver.ki" valueReference="2" description="Integral gain K_i: pedal per metre of integrated speed error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="driver.throttle0" valueReference="3" description="Pedal c_0 at zero speed error at the start (the integrator&apos;s start value I = c_0/K_i; negative brakes)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="driver.brakeTorqueMax" valueReference="4" description="Brake torque M_b,max at full brake pedal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="10000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="driver.shift.upSpeed" valueReference="5" description="Engine speed omega_up above which the driver shifts up" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="157.07963267948966" min="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="driver.shift.downSpeed" valueReference="6" description="Engine speed omega_down below which the driver shifts down (below omega_up)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="104.71975511965977" min="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="driver.shift.minInterval" valueReference="7" description="Least time between two shifts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="driver.step.time" valueReference="8" description="Time t_s of the target-speed step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="driver.step.height" valueReference="9" description="Target-speed step dv added from driver.step.time on (0: no step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="driver.shift.duration" valueReference="10" description="Torque interruption T_s of a shift: the throttle is 0 and the integrator held for T_s after each shift (0: no interruption; at most driver.shift.minInterval)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="driver.gears" valueReference="11" description="Number of gears N (gears 1 to N)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="12" min="1" max="32"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="driver.gear0" valueReference="12" description="Gear at the start (1 to driver.gears)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="32"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="driver.schedule" valueReference="13" description="CSV target-speed schedule (header time_s or distance_m, then speed_kmh or speed_mps), absolute or relative to the FMU&apos;s resources folder; empty: driver.targetSpeed" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="vehicle.speed" valueReference="14" description="Vehicle speed v" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="10.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="vehicle.x" valueReference="15" description="Distance travelled (for a schedule over distance)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="engine.speed" valueReference="16" description="Engine speed omega (for the shift schedule)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="125.66370614359172"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="engine.throttle" valueReference="17" description="Throttle u = max(c, 0); 0 in a shift&apos;s torque interruption (driver.shifting)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="brake.torque" valueReference="18" description="Brake torque M_b = max(-c, 0)*M_b,max" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="driver.target" valueReference="19" description="Target speed v_t in use" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="driver.speedError" valueReference="20" description="Speed error e = v_t - v" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="driver.integral" valueReference="21" description="Integrated speed error I (the controller&apos;s state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="drive.gearCommand" valueReference="22" description="Gear commanded, 1 to driver.gears (for the vehicle&apos;s gear input)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="driver.shiftCount" valueReference="23" description="Number of shifts so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="driver.shifting" valueReference="24" description="In a shift&apos;s torque interruption (driver.shift.duration after a shift): throttle 0, integrator held" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="15 16" dependenciesKind="dependent dependent"/>
      <Unknown index="19" dependencies="15 16" dependenciesKind="dependent dependent"/>
      <Unknown index="20" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="15 16" dependenciesKind="dependent dependent"/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
