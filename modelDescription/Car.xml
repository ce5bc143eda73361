<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Car" guid="{e0a1b7f7-7ee5-735f-b576-7a6df23d716f}" description="Two-track passenger car: rigid chassis in 6 DOF, suspensions, anti-roll bars, steering, brakes, powertrain and four MF tyres with transient slip on a 3-D road" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Car" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="m2/(rad/m)">
      <BaseUnit m="3" rad="-1"/>
    </Unit>
    <Unit name="N.m/Pa">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="rad.s2/m">
      <BaseUnit m="-1" s="2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="DrivenAxle" description="Axle driven through the open differential">
      <Enumeration>
        <Item name="front" value="1" description="Front-wheel drive"/>
        <Item name="rear" value="2" description="Rear-wheel drive"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadSource" description="Source of the road heights under the tyres">
      <Enumeration>
        <Item name="inputs" value="1" description="The model&apos;s road-height inputs give the road under each tyre"/>
        <Item name="iso8608" value="2" description="ISO 8608 random profile generated inside the FMU (road.iso.*), two tracks, periodic"/>
        <Item name="surface" value="3" description="Deterministic surface inside the FMU (road.surface.*)"/>
        <Item name="file" value="4" description="Measured profile read from road.file (CSV or OpenCRG .crg)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadClass" description="ISO 8608 road class (S(1 rad/m) = geometric mean 1e-6*4^k m2/(rad/m), A: k = 0)">
      <Enumeration>
        <Item name="A" value="1" description="S(Omega0) = 1e-6 m2/(rad/m)"/>
        <Item name="B" value="2" description="S(Omega0) = 4e-6 m2/(rad/m)"/>
        <Item name="C" value="3" description="S(Omega0) = 16e-6 m2/(rad/m)"/>
        <Item name="D" value="4" description="S(Omega0) = 64e-6 m2/(rad/m)"/>
        <Item name="E" value="5" description="S(Omega0) = 256e-6 m2/(rad/m)"/>
        <Item name="F" value="6" description="S(Omega0) = 1024e-6 m2/(rad/m)"/>
        <Item name="G" value="7" description="S(Omega0) = 4096e-6 m2/(rad/m)"/>
        <Item name="H" value="8" description="S(Omega0) = 16384e-6 m2/(rad/m)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SurfaceType" description="Deterministic road surface (docs/roads.md, Deterministic surfaces)">
      <Enumeration>
        <Item name="flat" value="1" description="z = offset"/>
        <Item name="step" value="2" description="z = height for x &gt;= start (vertical edge)"/>
        <Item name="rampUp" value="3" description="inclined plane rising with road.surface.slope from start until road.surface.height"/>
        <Item name="rampDown" value="4" description="inclined plane falling with road.surface.slope from start until -road.surface.height"/>
        <Item name="plank" value="5" description="rectangular bump of height and length, bevelled edges of road.surface.bevel"/>
        <Item name="potHole" value="6" description="rectangular hole of depth road.surface.height and length"/>
        <Item name="roof" value="7" description="triangular obstacle of height and length"/>
        <Item name="sine" value="8" description="z = height*sin(2*pi*(x - start)/wavelength) for x &gt;= start (road.surface.waves waves, 0 = endless)"/>
        <Item name="sineSweep" value="9" description="sine of amplitude height, wave length from wavelength to wavelengthEnd over length"/>
        <Item name="stochasticUneven" value="10" description="pot-holes and bumps covering a share road.surface.unevenness of the road (depth up to road.surface.defectDepth)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SurfaceTracks" description="Tracks that carry the deterministic surface (the other one is flat at the offset)">
      <Enumeration>
        <Item name="both" value="1" description="Both tracks"/>
        <Item name="left" value="2" description="Left track only"/>
        <Item name="right" value="3" description="Right track only"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="UnevenBase" description="Base profile under the defects of the stochastic-uneven surface">
      <Enumeration>
        <Item name="flat" value="1" description="Flat base (z = offset)"/>
        <Item name="A" value="2" description="ISO 8608 class A"/>
        <Item name="B" value="3" description="ISO 8608 class B"/>
        <Item name="C" value="4" description="ISO 8608 class C"/>
        <Item name="D" value="5" description="ISO 8608 class D"/>
        <Item name="E" value="6" description="ISO 8608 class E"/>
        <Item name="F" value="7" description="ISO 8608 class F"/>
        <Item name="G" value="8" description="ISO 8608 class G"/>
        <Item name="H" value="9" description="ISO 8608 class H"/>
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
    <ScalarVariable name="body.mass" valueReference="0" description="Sprung mass m_s (chassis with everything on the springs)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1400.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="body.Ixx" valueReference="1" description="Roll moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="550.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="body.Iyy" valueReference="2" description="Pitch moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2300.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="body.Izz" valueReference="3" description="Yaw moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2600.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="body.cgHeight" valueReference="4" description="Height of the sprung mass&apos;s centre of gravity above flat ground at rest" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.55" min="0.05"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="geometry.a" valueReference="5" description="Distance from the car&apos;s centre of gravity (all masses) to the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.1" min="0.05"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="geometry.b" valueReference="6" description="Distance from the car&apos;s centre of gravity (all masses) to the rear axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.6" min="0.05"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="geometry.trackWidth" valueReference="7" description="Track width (front and rear), between the wheel centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.55" min="0.1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="wheel.mass" valueReference="8" description="Unsprung mass of one corner (wheel, tyre, hub, brake, share of the links)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="40.0" min="0.1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="wheel.inertia" valueReference="9" description="Spin inertia of one wheel (with brake disc and its share of the drive line)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.2" min="0.01"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="suspension.front.stiffness" valueReference="10" description="Front spring rate at the wheel (ride rate without the tyre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="30000.0" min="100.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="suspension.rear.stiffness" valueReference="11" description="Rear spring rate at the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="25000.0" min="100.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="suspension.front.damping" valueReference="12" description="Front damper rate at the wheel (linear)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2200.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="suspension.rear.damping" valueReference="13" description="Rear damper rate at the wheel (linear)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1700.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="suspension.bumpStop.stiffness" valueReference="14" description="Rate of the bump and rebound stops at the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="suspension.bumpStop.compression" valueReference="15" description="Free wheel travel in compression from the static position to the bump stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.07" min="0.001"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="suspension.bumpStop.rebound" valueReference="16" description="Free wheel travel in rebound from the static position to the rebound stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0.001"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="antiRollBar.front" valueReference="17" description="Roll stiffness of the front anti-roll bar" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="antiRollBar.rear" valueReference="18" description="Roll stiffness of the rear anti-roll bar" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="10000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="suspension.front.rollCentreHeight" valueReference="19" description="Height of the front roll centre above the ground (lateral forces reach the chassis there)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="suspension.rear.rollCentreHeight" valueReference="20" description="Height of the rear roll centre above the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="steering.ratio" valueReference="21" description="Steering ratio: steering-wheel angle / mean front road-wheel angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="15.5" min="1.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="steering.ackermann" valueReference="22" description="Share of Ackermann steering (0: parallel, 1: full Ackermann)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="brake.gain" valueReference="23" description="Brake torque of the four wheels together per brake pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/Pa" start="0.0005" min="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="brake.frontShare" valueReference="24" description="Share of the brake torque on the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="brake.holdTime" valueReference="25" description="Time constant of the brakes&apos; static friction (a braked wheel near rest stops within a few of it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-5" max="0.1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="powertrain.finalDrive" valueReference="26" description="Final drive ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.7" min="0.1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="powertrain.efficiency" valueReference="27" description="Efficiency of gearbox and final drive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.92" min="0.01" max="1.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="powertrain.gear1" valueReference="28" description="Ratio of gear 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.5" min="0.05"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="powertrain.gear2" valueReference="29" description="Ratio of gear 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.1" min="0.05"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="powertrain.gear3" valueReference="30" description="Ratio of gear 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.4" min="0.05"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="powertrain.gear4" valueReference="31" description="Ratio of gear 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.05" min="0.05"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="powertrain.gear5" valueReference="32" description="Ratio of gear 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.85" min="0.05"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="powertrain.gear6" valueReference="33" description="Ratio of gear 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.05"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="powertrain.reverse" valueReference="34" description="Ratio of the reverse gear (gear = -1 turns the wheels backwards)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.3" min="0.05"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="aero.dragFactor" valueReference="35" description="Aerodynamic drag factor rho C_d A / 2 (drag force = factor * V^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="0.396" min="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="tyre.lowSpeedDampingRatio" valueReference="36" description="Damping ratio of the tyres&apos; low-speed damping below VXLOW" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="initial.speed" valueReference="37" description="Forward speed at the start (wheels rolling freely, tyres without slip)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="initial.x" valueReference="38" description="World x of the centre of gravity at the start (on a road plan: its station s along the plan)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="initial.y" valueReference="39" description="World y of the centre of gravity at the start (on a road plan: its offset from the lane centre, positive to the left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="initial.yaw" valueReference="40" description="Heading (yaw) at the start, from world x towards world y (on a road plan: relative to the plan&apos;s heading at the start station)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="solver.step" valueReference="41" description="Internal fixed integration step (RK4); at least 1e-6 s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0001" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="powertrain.drivenAxle" valueReference="42" description="Axle driven through the open differential" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="DrivenAxle" start="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="solver.maxSubSteps" valueReference="43" description="Maximum internal steps per communication step: a step that needs more is discarded (fmi2Discard at the last internal step reached); at most 1e7, which bounds the work of one fmi2DoStep" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1000000" min="1" max="10000000"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="road.track" valueReference="44" description="Ground under the car: flat (a horizontal pad, mu_s = road.surface.frictionScale), straight (the road source&apos;s two tracks along world x, road.*), inputs (per-wheel road height, rate and mu_s inputs), c1 (the built-in 2500 m road plan) or a road-plan CSV file relative to the FMU&apos;s resources folder (the plan&apos;s superelevation with the road source&apos;s profile along s under it, smooth when road.source = inputs; the car starts on the lane centre at station initial.x)" causality="parameter" variability="fixed" initial="exact">
      <String start="flat"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="tyre.file" valueReference="45" description="MF-Tyre property file (.tir) of the four tyres, absolute or relative to the FMU&apos;s resources folder; empty: the built-in car tyre 245/40 R18" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="road.source" valueReference="46" description="Source of the road heights under the tyres" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadSource" start="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="road.iso.class" valueReference="47" description="ISO 8608 road class (source iso8608)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="road.iso.seed" valueReference="48" description="Seed of the ChaCha20 random phase stream" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="road.iso.s0" valueReference="49" description="PSD S(Omega0) at Omega0 = 1 rad/m (0 = the class&apos;s geometric mean)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/(rad/m)" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="road.iso.waviness" valueReference="50" description="Waviness w of S(Omega) = S(Omega0)*(Omega/Omega0)^-w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="road.iso.correlation" valueReference="51" description="Correlation R of the right track with the left: z_right = R*z_left + sqrt(1 - R^2)*z_indep" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="road.iso.length" valueReference="52" description="Profile length N*dx (the period of the periodic profile; &gt;= 1 m, N = length/dx &lt;= 1e8 samples)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="102.4" min="1.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="road.iso.dx" valueReference="53" description="Sample spacing dx of the generated profile (&gt;= 0.1 mm: finer than any measured road; N = length/dx &lt;= 1e8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01" min="0.0001"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="road.iso.nMin" valueReference="54" description="Lower band limit in cycle/m (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="road.iso.nMax" valueReference="55" description="Upper band limit in cycle/m (0 = none: the grid&apos;s limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="road.iso.contactLength" valueReference="56" description="Tyre contact-length filter: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="road.iso.coherenceWaveNumber" valueReference="57" description="Wave-number dependent coherence gamma = exp(-Omega/Omegac) of the tracks instead of R (0 = constant R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="road.surface.type" valueReference="58" description="Deterministic surface type (source surface)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SurfaceType" start="2"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="road.surface.height" valueReference="59" description="Height of step, ramp, plank and roof; depth of the pot-hole; sine amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="road.surface.length" valueReference="60" description="Length of plank, pot-hole and roof; length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="road.surface.start" valueReference="61" description="Start x0 of the obstacle (the edge of a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="road.surface.offset" valueReference="62" description="Height offset of the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="road.surface.slope" valueReference="63" description="Ramp slope |dz/dx| (&gt;= 1e-4: a flatter ramp is a flat road)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1" min="0.0001"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="road.surface.bevel" valueReference="64" description="Plank edge (bevel) length (0 = vertical edges)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="road.surface.wavelength" valueReference="65" description="Sine wave length; start wave length of the sweep (&gt;= 1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.0" min="0.001"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="road.surface.wavelengthEnd" valueReference="66" description="End wave length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="road.surface.waves" valueReference="67" description="Number of sine waves (0 = endless)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="road.surface.frictionScale" valueReference="68" description="Friction scale factor mu_s of the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="road.surface.tracks" valueReference="69" description="Tracks that carry the surface (the other is flat at the offset)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SurfaceTracks" start="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="road.file" valueReference="70" description="Road profile file (CSV x,z or x,z_left,z_right; or OpenCRG .crg), absolute or relative to the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="road.file.vLeft" valueReference="71" description="OpenCRG: lateral position v of the left track (v &gt; 0 is left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.98"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="road.file.vRight" valueReference="72" description="OpenCRG: lateral position v of the right track" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.98"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="road.file.contactLength" valueReference="73" description="Tyre contact-length filter of the file&apos;s profile: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="road.surface.unevenness" valueReference="74" description="Stochastic-uneven: share i of the road covered by pot-holes and bumps (0..1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="road.surface.defectDepth" valueReference="75" description="Stochastic-uneven: largest defect depth/height path_const" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03" min="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="road.surface.correlation" valueReference="76" description="Stochastic-uneven: correlation of the tracks (share of 2 m segments with the same defects; 1 = equal tracks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="road.surface.unevenLength" valueReference="77" description="Stochastic-uneven: length of the uneven section from road.surface.start (&lt;= 1e6 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="road.surface.seed" valueReference="78" description="Stochastic-uneven: seed of the ChaCha20 defect stream" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="road.surface.unevenBase" valueReference="79" description="Stochastic-uneven: base profile under the defects (flat or an ISO 8608 class)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="UnevenBase" start="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="driver.steeringWheelAngle" valueReference="80" description="Steering-wheel angle (positive turns left)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="powertrain.engineTorque" valueReference="81" description="Engine torque at the gearbox input" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="brake.pressure" valueReference="82" description="Brake pressure (negative counts as 0)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="powertrain.gear" valueReference="83" description="Gear: -1 reverse, 0 neutral, 1 to 6" causality="input" variability="discrete">
      <Integer start="0" min="-1" max="6"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="road.frontLeft.z" valueReference="84" description="Road height under the frontLeft wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="road.frontLeft.zRate" valueReference="85" description="Rate of the road height under the frontLeft wheel (road.track = inputs; the height moves with it over a step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="road.frontLeft.frictionScale" valueReference="86" description="Friction scale mu_s of the road under the frontLeft wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="road.frontRight.z" valueReference="87" description="Road height under the frontRight wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="road.frontRight.zRate" valueReference="88" description="Rate of the road height under the frontRight wheel (road.track = inputs; the height moves with it over a step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="road.frontRight.frictionScale" valueReference="89" description="Friction scale mu_s of the road under the frontRight wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="road.rearLeft.z" valueReference="90" description="Road height under the rearLeft wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="road.rearLeft.zRate" valueReference="91" description="Rate of the road height under the rearLeft wheel (road.track = inputs; the height moves with it over a step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="road.rearLeft.frictionScale" valueReference="92" description="Friction scale mu_s of the road under the rearLeft wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="road.rearRight.z" valueReference="93" description="Road height under the rearRight wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="road.rearRight.zRate" valueReference="94" description="Rate of the road height under the rearRight wheel (road.track = inputs; the height moves with it over a step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="road.rearRight.frictionScale" valueReference="95" description="Friction scale mu_s of the road under the rearRight wheel (road.track = inputs)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="chassis.x" valueReference="96" description="World x of the sprung mass&apos;s centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="chassis.y" valueReference="97" description="World y of the sprung mass&apos;s centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="chassis.z" valueReference="98" description="World z (height) of the sprung mass&apos;s centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="chassis.roll" valueReference="99" description="Roll angle phi (positive: right side down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="chassis.pitch" valueReference="100" description="Pitch angle theta (positive: nose down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="chassis.yaw" valueReference="101" description="Yaw angle psi (heading, from world x towards world y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="chassis.vx" valueReference="102" description="Forward velocity u of the centre of gravity (chassis frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="chassis.vy" valueReference="103" description="Lateral velocity v of the centre of gravity (chassis frame, to the left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="chassis.vz" valueReference="104" description="Vertical velocity w of the centre of gravity (chassis frame, up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="chassis.rollRate" valueReference="105" description="Roll rate p (chassis frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="chassis.pitchRate" valueReference="106" description="Pitch rate q (chassis frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="chassis.yawRate" valueReference="107" description="Yaw rate r (chassis frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="chassis.ax" valueReference="108" description="Longitudinal acceleration of the centre of gravity (chassis frame, without gravity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="chassis.ay" valueReference="109" description="Lateral acceleration of the centre of gravity (chassis frame, without gravity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="chassis.az" valueReference="110" description="Vertical acceleration of the centre of gravity (chassis frame, without gravity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="chassis.speed" valueReference="111" description="Speed of the centre of gravity in the ground plane" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="road.s" valueReference="112" description="Station of the centre of gravity along the road (x on the pad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="road.n" valueReference="113" description="Lateral offset of the centre of gravity from the road&apos;s reference line, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="powertrain.engineSpeed" valueReference="114" description="Engine speed: mean driven-wheel spin times gear and final-drive ratios" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="wheel.frontLeft.Fx" valueReference="115" description="Longitudinal tyre force (along the wheel heading in the road plane), frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="wheel.frontLeft.Fy" valueReference="116" description="Lateral tyre force (across the wheel heading, to the left), frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="wheel.frontLeft.Fz" valueReference="117" description="Vertical tyre load (along the road normal, &gt;= 0), frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="wheel.frontLeft.kappa" valueReference="118" description="Longitudinal slip entering the Magic Formula (relaxed), frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="wheel.frontLeft.alpha" valueReference="119" description="Slip angle entering the Magic Formula (relaxed), frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="wheel.frontLeft.Re" valueReference="120" description="Effective rolling radius at the load, frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="wheel.frontLeft.omega" valueReference="121" description="Wheel spin (positive rolling forward), frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="wheel.frontLeft.travel" valueReference="122" description="Suspension travel from the static position (compression positive), frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="wheel.frontLeft.steer" valueReference="123" description="Road-wheel steer angle, frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="wheel.frontLeft.contact.x" valueReference="124" description="World x of the contact point, frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="wheel.frontLeft.contact.y" valueReference="125" description="World y of the contact point, frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="wheel.frontLeft.contact.s" valueReference="126" description="Station of the contact point along the road, frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="wheel.frontLeft.contact.n" valueReference="127" description="Lateral offset of the contact point from the road&apos;s reference line, frontLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="wheel.frontRight.Fx" valueReference="128" description="Longitudinal tyre force (along the wheel heading in the road plane), frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="wheel.frontRight.Fy" valueReference="129" description="Lateral tyre force (across the wheel heading, to the left), frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="wheel.frontRight.Fz" valueReference="130" description="Vertical tyre load (along the road normal, &gt;= 0), frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="wheel.frontRight.kappa" valueReference="131" description="Longitudinal slip entering the Magic Formula (relaxed), frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="wheel.frontRight.alpha" valueReference="132" description="Slip angle entering the Magic Formula (relaxed), frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="wheel.frontRight.Re" valueReference="133" description="Effective rolling radius at the load, frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="wheel.frontRight.omega" valueReference="134" description="Wheel spin (positive rolling forward), frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="wheel.frontRight.travel" valueReference="135" description="Suspension travel from the static position (compression positive), frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="wheel.frontRight.steer" valueReference="136" description="Road-wheel steer angle, frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="wheel.frontRight.contact.x" valueReference="137" description="World x of the contact point, frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="wheel.frontRight.contact.y" valueReference="138" description="World y of the contact point, frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="wheel.frontRight.contact.s" valueReference="139" description="Station of the contact point along the road, frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="wheel.frontRight.contact.n" valueReference="140" description="Lateral offset of the contact point from the road&apos;s reference line, frontRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="wheel.rearLeft.Fx" valueReference="141" description="Longitudinal tyre force (along the wheel heading in the road plane), rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="wheel.rearLeft.Fy" valueReference="142" description="Lateral tyre force (across the wheel heading, to the left), rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="wheel.rearLeft.Fz" valueReference="143" description="Vertical tyre load (along the road normal, &gt;= 0), rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="wheel.rearLeft.kappa" valueReference="144" description="Longitudinal slip entering the Magic Formula (relaxed), rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="wheel.rearLeft.alpha" valueReference="145" description="Slip angle entering the Magic Formula (relaxed), rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="wheel.rearLeft.Re" valueReference="146" description="Effective rolling radius at the load, rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="wheel.rearLeft.omega" valueReference="147" description="Wheel spin (positive rolling forward), rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="wheel.rearLeft.travel" valueReference="148" description="Suspension travel from the static position (compression positive), rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="wheel.rearLeft.steer" valueReference="149" description="Road-wheel steer angle, rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="wheel.rearLeft.contact.x" valueReference="150" description="World x of the contact point, rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="wheel.rearLeft.contact.y" valueReference="151" description="World y of the contact point, rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="wheel.rearLeft.contact.s" valueReference="152" description="Station of the contact point along the road, rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="wheel.rearLeft.contact.n" valueReference="153" description="Lateral offset of the contact point from the road&apos;s reference line, rearLeft wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="wheel.rearRight.Fx" valueReference="154" description="Longitudinal tyre force (along the wheel heading in the road plane), rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="wheel.rearRight.Fy" valueReference="155" description="Lateral tyre force (across the wheel heading, to the left), rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="wheel.rearRight.Fz" valueReference="156" description="Vertical tyre load (along the road normal, &gt;= 0), rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="wheel.rearRight.kappa" valueReference="157" description="Longitudinal slip entering the Magic Formula (relaxed), rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="wheel.rearRight.alpha" valueReference="158" description="Slip angle entering the Magic Formula (relaxed), rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="wheel.rearRight.Re" valueReference="159" description="Effective rolling radius at the load, rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="wheel.rearRight.omega" valueReference="160" description="Wheel spin (positive rolling forward), rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="wheel.rearRight.travel" valueReference="161" description="Suspension travel from the static position (compression positive), rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="wheel.rearRight.steer" valueReference="162" description="Road-wheel steer angle, rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="wheel.rearRight.contact.x" valueReference="163" description="World x of the contact point, rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="wheel.rearRight.contact.y" valueReference="164" description="World y of the contact point, rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="wheel.rearRight.contact.s" valueReference="165" description="Station of the contact point along the road, rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="wheel.rearRight.contact.n" valueReference="166" description="Lateral offset of the contact point from the road&apos;s reference line, rearRight wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="wheel.frontLeft.staticLoad" valueReference="167" description="Static tyre load of the frontLeft wheel" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="wheel.frontRight.staticLoad" valueReference="168" description="Static tyre load of the frontRight wheel" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="wheel.rearLeft.staticLoad" valueReference="169" description="Static tyre load of the rearLeft wheel" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="wheel.rearRight.staticLoad" valueReference="170" description="Static tyre load of the rearRight wheel" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="vehicle.mass" valueReference="171" description="Total mass m_s + 4 m_u" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="vehicle.understeerGradient" valueReference="172" description="Linear single-track understeer gradient from the static axle loads, the tyres&apos; cornering stiffnesses and pneumatic trails (camber 0, no roll steer): delta - L/R = K a_y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s2/m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
