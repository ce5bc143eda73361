<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tatra815" guid="{f39fbef7-b4bc-e227-b5fc-13a26907e949}" description="Tatra 815 spatial 9-DOF lorry on six tyres: dynamic tyre loads on the pavement from road heights under each tyre" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Tatra815" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ContactLaw" description="Vertical tyre contact law">
      <Enumeration>
        <Item name="unilateral" value="1" description="Tyre cannot pull: the compressive force is clamped at 0 and the wheel lifts off"/>
        <Item name="bilateral" value="2" description="Linear spring-damper law: the force may become negative (comparison with linear theory)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadSource" description="Source of the road heights under the tyres">
      <Enumeration>
        <Item name="inputs" value="1" description="The six inputs road.&lt;tyre&gt;.z give the road height under each tyre"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Integrator" description="Fixed-step integration method">
      <Enumeration>
        <Item name="rk4" value="1" description="Classical fourth-order Runge-Kutta with fixed internal step solver.step"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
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
    <ScalarVariable name="body.mass" valueReference="0" description="Sprung mass m1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="22950.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="body.pitchInertia" valueReference="1" description="Sprung mass pitch inertia I_y1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="62298.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="body.rollInertia" valueReference="2" description="Sprung mass roll inertia I_x1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="22950.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wheel.frontRight.mass" valueReference="3" description="Front right wheel mass m2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="455.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wheel.frontLeft.mass" valueReference="4" description="Front left wheel mass m3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="455.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="bogie.right.mass" valueReference="5" description="Right bogie axle mass m4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1070.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="bogie.left.mass" valueReference="6" description="Left bogie axle mass m5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1070.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="bogie.right.pitchInertia" valueReference="7" description="Right bogie pitch inertia I_y4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="466.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="bogie.left.pitchInertia" valueReference="8" description="Left bogie pitch inertia I_y5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="466.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="geometry.a" valueReference="9" description="Geometry a: centre of gravity to front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.135" min="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="geometry.b" valueReference="10" description="Geometry b: centre of gravity to bogie centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.075" min="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="geometry.c" valueReference="11" description="Geometry c: bogie centre to each bogie axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.66" min="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="geometry.d" valueReference="12" description="Geometry d: half track, front" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.993" min="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="geometry.e" valueReference="13" description="Geometry e: half track, rear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.973" min="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="suspension.frontRight.k" valueReference="14" description="Stiffness k1 of the front right suspension (spring 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="143716.5" min="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="suspension.frontLeft.k" valueReference="15" description="Stiffness k2 of the front left suspension (spring 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="143716.5" min="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="suspension.rearRight.k" valueReference="16" description="Stiffness k3 of the rear right suspension (spring 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="761256.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="suspension.rearLeft.k" valueReference="17" description="Stiffness k4 of the rear left suspension (spring 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="761256.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="suspension.frontRight.c" valueReference="18" description="Damping c1 of the front right suspension (spring 1) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="13000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="suspension.frontLeft.c" valueReference="19" description="Damping c2 of the front left suspension (spring 2) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="13000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="suspension.rearRight.c" valueReference="20" description="Damping c3 of the rear right suspension (spring 3) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="51000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="suspension.rearLeft.c" valueReference="21" description="Damping c4 of the rear left suspension (spring 4) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="51000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tyre.frontRight.k" valueReference="22" description="Radial stiffness k5 of the front right tyre (spring 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1275300.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="tyre.frontLeft.k" valueReference="23" description="Radial stiffness k6 of the front left tyre (spring 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1275300.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="tyre.rearRight1.k" valueReference="24" description="Radial stiffness k7 of the rear right tyre, leading bogie axle (spring 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2511360.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="tyre.rearRight2.k" valueReference="25" description="Radial stiffness k8 of the rear right tyre, trailing bogie axle (spring 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2511360.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="tyre.rearLeft1.k" valueReference="26" description="Radial stiffness k9 of the rear left tyre, leading bogie axle (spring 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2511360.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="tyre.rearLeft2.k" valueReference="27" description="Radial stiffness k10 of the rear left tyre, trailing bogie axle (spring 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2511360.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="tyre.frontRight.c" valueReference="28" description="Radial damping c5 of the front right tyre (spring 5) (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="tyre.frontLeft.c" valueReference="29" description="Radial damping c6 of the front left tyre (spring 6) (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="tyre.rearRight1.c" valueReference="30" description="Radial damping c7 of the rear right tyre, leading bogie axle (spring 7) (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tyre.rearRight2.c" valueReference="31" description="Radial damping c8 of the rear right tyre, trailing bogie axle (spring 8) (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="tyre.rearLeft1.c" valueReference="32" description="Radial damping c9 of the rear left tyre, leading bogie axle (spring 9) (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="tyre.rearLeft2.c" valueReference="33" description="Radial damping c10 of the rear left tyre, trailing bogie axle (spring 10) (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vehicle.x0" valueReference="34" description="Initial longitudinal position X(0) of the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4.87"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="solver.step" valueReference="35" description="Internal fixed integration step h_int (MODELS.md section 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0005" min="0.0" max="0.1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="solver.maxSubSteps" valueReference="36" description="Maximum internal steps per communication step (0 = unlimited); exceeding it discards the step" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1000000000"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="tyre.contactLaw" valueReference="37" description="Vertical tyre contact law (unilateral: lift-off; bilateral: linear)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ContactLaw" start="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="road.source" valueReference="38" description="Source of the road heights U under the tyres" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadSource" start="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="solver.integrator" valueReference="39" description="Fixed-step integration method" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Integrator" start="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="road.frontRight.z" valueReference="40" description="Road height U5 under the front right tyre (spring 5)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="road.frontLeft.z" valueReference="41" description="Road height U6 under the front left tyre (spring 6)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="road.rearRight1.z" valueReference="42" description="Road height U7 under the rear right tyre, leading bogie axle (spring 7)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="road.rearRight2.z" valueReference="43" description="Road height U8 under the rear right tyre, trailing bogie axle (spring 8)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="road.rearLeft1.z" valueReference="44" description="Road height U9 under the rear left tyre, leading bogie axle (spring 9)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="road.rearLeft2.z" valueReference="45" description="Road height U10 under the rear left tyre, trailing bogie axle (spring 10)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vehicle.speed" valueReference="46" description="Forward speed v (dX/dt of the front axle)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="tyre.frontRight.Fz" valueReference="47" description="Compressive load F5 of the front right tyre (spring 5) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="tyre.frontLeft.Fz" valueReference="48" description="Compressive load F6 of the front left tyre (spring 6) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="tyre.rearRight1.Fz" valueReference="49" description="Compressive load F7 of the rear right tyre, leading bogie axle (spring 7) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="tyre.rearRight2.Fz" valueReference="50" description="Compressive load F8 of the rear right tyre, trailing bogie axle (spring 8) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="tyre.rearLeft1.Fz" valueReference="51" description="Compressive load F9 of the rear left tyre, leading bogie axle (spring 9) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="tyre.rearLeft2.Fz" valueReference="52" description="Compressive load F10 of the rear left tyre, trailing bogie axle (spring 10) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="tyre.frontRight.x" valueReference="53" description="Longitudinal position x5 of the front right tyre (spring 5) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="tyre.frontLeft.x" valueReference="54" description="Longitudinal position x6 of the front left tyre (spring 6) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="tyre.rearRight1.x" valueReference="55" description="Longitudinal position x7 of the rear right tyre, leading bogie axle (spring 7) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="tyre.rearRight2.x" valueReference="56" description="Longitudinal position x8 of the rear right tyre, trailing bogie axle (spring 8) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="tyre.rearLeft1.x" valueReference="57" description="Longitudinal position x9 of the rear left tyre, leading bogie axle (spring 9) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="tyre.rearLeft2.x" valueReference="58" description="Longitudinal position x10 of the rear left tyre, trailing bogie axle (spring 10) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="tyre.frontRight.liftOff" valueReference="59" description="The front right tyre (spring 5) has left the road (F5 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="tyre.frontLeft.liftOff" valueReference="60" description="The front left tyre (spring 6) has left the road (F6 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="tyre.rearRight1.liftOff" valueReference="61" description="The rear right tyre, leading bogie axle (spring 7) has left the road (F7 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="tyre.rearRight2.liftOff" valueReference="62" description="The rear right tyre, trailing bogie axle (spring 8) has left the road (F8 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="tyre.rearLeft1.liftOff" valueReference="63" description="The rear left tyre, leading bogie axle (spring 9) has left the road (F9 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="tyre.rearLeft2.liftOff" valueReference="64" description="The rear left tyre, trailing bogie axle (spring 10) has left the road (F10 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="body.z" valueReference="65" description="Body bounce r1 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="body.pitch" valueReference="66" description="Body pitch r2 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="body.roll" valueReference="67" description="Body roll r3 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheel.frontRight.z" valueReference="68" description="Front right wheel vertical displacement r4 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheel.frontLeft.z" valueReference="69" description="Front left wheel vertical displacement r5 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="bogie.right.z" valueReference="70" description="Right bogie axle vertical displacement r6 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="bogie.right.pitch" valueReference="71" description="Right bogie pitch r7 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="bogie.left.z" valueReference="72" description="Left bogie axle vertical displacement r8 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="bogie.left.pitch" valueReference="73" description="Left bogie pitch r9 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="body.az" valueReference="74" description="Body vertical acceleration (second derivative of r1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="vehicle.x" valueReference="75" description="Longitudinal position X of the front axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="tyre.frontRight.Fz0" valueReference="76" description="Static load F5,static of the front right tyre (spring 5) (static equilibrium under gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="tyre.frontLeft.Fz0" valueReference="77" description="Static load F6,static of the front left tyre (spring 6) (static equilibrium under gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="tyre.rearRight1.Fz0" valueReference="78" description="Static load F7,static of the rear right tyre, leading bogie axle (spring 7) (static equilibrium under gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="tyre.rearRight2.Fz0" valueReference="79" description="Static load F8,static of the rear right tyre, trailing bogie axle (spring 8) (static equilibrium under gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="tyre.rearLeft1.Fz0" valueReference="80" description="Static load F9,static of the rear left tyre, leading bogie axle (spring 9) (static equilibrium under gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="tyre.rearLeft2.Fz0" valueReference="81" description="Static load F10,static of the rear left tyre, trailing bogie axle (spring 10) (static equilibrium under gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="vehicle.weight" valueReference="82" description="Total weight g*(m1 + m2 + m3 + m4 + m5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="48" dependencies="41" dependenciesKind="dependent"/>
      <Unknown index="49" dependencies="42" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="43" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="44" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="45" dependenciesKind="dependent"/>
      <Unknown index="53" dependencies="46" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies="41" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="42" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="43" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="44" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="45" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="46" dependenciesKind="dependent"/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies="41 42 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
