<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tatra815" guid="{b063e67c-a58d-df51-74e9-fc8f719ddc9f}" description="Tatra 815 spatial 9-DOF lorry on six tyres: dynamic tyre loads on the pavement from road heights under each tyre" author="wheelroad developers" version="1.3" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <SimpleType name="Integrator" description="Fixed-step integration method">
      <Enumeration>
        <Item name="rk4" value="1" description="Classical fourth-order Runge-Kutta with fixed internal step solver.step"/>
        <Item name="newmark" value="2" description="Newmark average acceleration (gamma = 1/2, beta = 1/4) with fixed internal step solver.step: implicit, unconditionally stable, second order; tyre lift-off by an active-set iteration"/>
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
    <ScalarVariable name="body.mass" valueReference="0" description="Sprung mass m1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="22950.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="body.pitchInertia" valueReference="1" description="Sprung mass pitch inertia I_y1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="62298.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="body.rollInertia" valueReference="2" description="Sprung mass roll inertia I_x1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="22950.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wheel.frontRight.mass" valueReference="3" description="Front right wheel mass m2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="455.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wheel.frontLeft.mass" valueReference="4" description="Front left wheel mass m3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="455.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="bogie.right.mass" valueReference="5" description="Right bogie axle mass m4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="1070.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="bogie.left.mass" valueReference="6" description="Left bogie axle mass m5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="1070.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="bogie.right.pitchInertia" valueReference="7" description="Right bogie pitch inertia I_y4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="466.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="bogie.left.pitchInertia" valueReference="8" description="Left bogie pitch inertia I_y5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="466.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="geometry.a" valueReference="9" description="Geometry a: centre of gravity to front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.135" min="0.01"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="geometry.b" valueReference="10" description="Geometry b: centre of gravity to bogie centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.075" min="0.01"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="geometry.c" valueReference="11" description="Geometry c: bogie centre to each bogie axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.66" min="0.01"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="geometry.d" valueReference="12" description="Geometry d: half track, front" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.993" min="0.01"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="geometry.e" valueReference="13" description="Geometry e: half track, rear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.973" min="0.01"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="suspension.frontRight.k" valueReference="14" description="Stiffness k1 of the front right suspension (spring 1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="143716.5" min="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="suspension.frontLeft.k" valueReference="15" description="Stiffness k2 of the front left suspension (spring 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="143716.5" min="1.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="suspension.rearRight.k" valueReference="16" description="Stiffness k3 of the rear right suspension (spring 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="761256.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="suspension.rearLeft.k" valueReference="17" description="Stiffness k4 of the rear left suspension (spring 4)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="761256.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="suspension.frontRight.c" valueReference="18" description="Damping c1 of the front right suspension (spring 1) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="13000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="suspension.frontLeft.c" valueReference="19" description="Damping c2 of the front left suspension (spring 2) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="13000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="suspension.rearRight.c" valueReference="20" description="Damping c3 of the rear right suspension (spring 3) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="51000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="suspension.rearLeft.c" valueReference="21" description="Damping c4 of the rear left suspension (spring 4) (not in the source; damping ratio ~0.3 per corner)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="51000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tyre.frontRight.k" valueReference="22" description="Radial stiffness k5 of the front right tyre (spring 5)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="1275300.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="tyre.frontLeft.k" valueReference="23" description="Radial stiffness k6 of the front left tyre (spring 6)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="1275300.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="tyre.rearRight1.k" valueReference="24" description="Radial stiffness k7 of the rear right tyre, leading bogie axle (spring 7)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="2511360.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="tyre.rearRight2.k" valueReference="25" description="Radial stiffness k8 of the rear right tyre, trailing bogie axle (spring 8)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="2511360.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="tyre.rearLeft1.k" valueReference="26" description="Radial stiffness k9 of the rear left tyre, leading bogie axle (spring 9)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="2511360.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="tyre.rearLeft2.k" valueReference="27" description="Radial stiffness k10 of the rear left tyre, trailing bogie axle (spring 10)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="2511360.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="tyre.frontRight.c" valueReference="28" description="Radial damping c5 of the front right tyre (spring 5) (not in the source)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="tyre.frontLeft.c" valueReference="29" description="Radial damping c6 of the front left tyre (spring 6) (not in the source)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="tyre.rearRight1.c" valueReference="30" description="Radial damping c7 of the rear right tyre, leading bogie axle (spring 7) (not in the source)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tyre.rearRight2.c" valueReference="31" description="Radial damping c8 of the rear right tyre, trailing bogie axle (spring 8) (not in the source)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="tyre.rearLeft1.c" valueReference="32" description="Radial damping c9 of the rear left tyre, leading bogie axle (spring 9) (not in the source)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="tyre.rearLeft2.c" valueReference="33" description="Radial damping c10 of the rear left tyre, trailing bogie axle (spring 10) (not in the source)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vehicle.x0" valueReference="34" description="Initial longitudinal position X(0) of the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4.87"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="solver.step" valueReference="35" description="Internal fixed integration step h_int; at least 1e-6 s: a finer step resolves nothing more and costs 1e6 RK4 steps per simulated second" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0005" min="1e-6" max="0.1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="solver.maxSubSteps" valueReference="36" description="Maximum internal steps per communication step: a step that needs more is discarded (fmi2Discard at the last internal step reached); at most 1e7, which bounds the work of one fmi2DoStep" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1000000" min="1" max="10000000"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="tyre.contactLaw" valueReference="37" description="Vertical tyre contact law (unilateral: lift-off; bilateral: linear)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ContactLaw" start="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="road.source" valueReference="38" description="Source of the road heights under the tyres" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadSource" start="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="road.iso.class" valueReference="39" description="ISO 8608 road class (source iso8608)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="road.iso.seed" valueReference="40" description="Seed of the ChaCha20 random phase stream" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="road.iso.s0" valueReference="41" description="PSD S(Omega0) at Omega0 = 1 rad/m (0 = the class&apos;s geometric mean)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m2/(rad/m)" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="road.iso.waviness" valueReference="42" description="Waviness w of S(Omega) = S(Omega0)*(Omega/Omega0)^-w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="road.iso.correlation" valueReference="43" description="Correlation R of the right track with the left: z_right = R*z_left + sqrt(1 - R^2)*z_indep" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="road.iso.length" valueReference="44" description="Profile length N*dx (the period of the periodic profile; &gt;= 1 m, N = length/dx &lt;= 1e8 samples)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="102.4" min="1.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="road.iso.dx" valueReference="45" description="Sample spacing dx of the generated profile (&gt;= 0.1 mm: finer than any measured road; N = length/dx &lt;= 1e8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01" min="0.0001"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="road.iso.nMin" valueReference="46" description="Lower band limit in cycle/m (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="road.iso.nMax" valueReference="47" description="Upper band limit in cycle/m (0 = none: the grid&apos;s limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="road.iso.contactLength" valueReference="48" description="Tyre contact-length filter: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="road.iso.coherenceWaveNumber" valueReference="49" description="Wave-number dependent coherence gamma = exp(-Omega/Omegac) of the tracks instead of R (0 = constant R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="road.surface.type" valueReference="50" description="Deterministic surface type (source surface)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="SurfaceType" start="2"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="road.surface.height" valueReference="51" description="Height of step, ramp, plank and roof; depth of the pot-hole; sine amplitude" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="road.surface.length" valueReference="52" description="Length of plank, pot-hole and roof; length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="road.surface.start" valueReference="53" description="Start x0 of the obstacle (the edge of a step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="10.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="road.surface.offset" valueReference="54" description="Height offset of the surface" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="road.surface.slope" valueReference="55" description="Ramp slope |dz/dx| (&gt;= 1e-4: a flatter ramp is a flat road)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.1" min="0.0001"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="road.surface.bevel" valueReference="56" description="Plank edge (bevel) length (0 = vertical edges)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="road.surface.wavelength" valueReference="57" description="Sine wave length; start wave length of the sweep (&gt;= 1 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="2.0" min="0.001"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="road.surface.wavelengthEnd" valueReference="58" description="End wave length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="road.surface.waves" valueReference="59" description="Number of sine waves (0 = endless)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="road.surface.frictionScale" valueReference="60" description="Friction scale factor mu_s of the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="road.surface.tracks" valueReference="61" description="Tracks that carry the surface (the other is flat at the offset)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="SurfaceTracks" start="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="road.file" valueReference="62" description="Road profile file (CSV x,z or x,z_left,z_right; or OpenCRG .crg), absolute or relative to the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="road.file.vLeft" valueReference="63" description="OpenCRG: lateral position v of the left track (v &gt; 0 is left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.98"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="road.file.vRight" valueReference="64" description="OpenCRG: lateral position v of the right track" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.98"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="road.file.contactLength" valueReference="65" description="Tyre contact-length filter of the file&apos;s profile: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="road.surface.unevenness" valueReference="66" description="Stochastic-uneven: share i of the road covered by pot-holes and bumps (0..1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="road.surface.defectDepth" valueReference="67" description="Stochastic-uneven: largest defect depth/height path_const" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.03" min="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="road.surface.correlation" valueReference="68" description="Stochastic-uneven: correlation of the tracks (share of 2 m segments with the same defects; 1 = equal tracks)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="road.surface.unevenLength" valueReference="69" description="Stochastic-uneven: length of the uneven section from road.surface.start (&lt;= 1e6 m)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="road.surface.seed" valueReference="70" description="Stochastic-uneven: seed of the ChaCha20 defect stream" causality="parameter" variability="tunable" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="road.surface.unevenBase" valueReference="71" description="Stochastic-uneven: base profile under the defects (flat or an ISO 8608 class)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="UnevenBase" start="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="solver.integrator" valueReference="72" description="Fixed-step integration method" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Integrator" start="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="road.frontRight.z" valueReference="73" description="Road height U5 under the front right tyre (spring 5) (used with road.source = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="road.frontLeft.z" valueReference="74" description="Road height U6 under the front left tyre (spring 6) (used with road.source = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="road.rearRight1.z" valueReference="75" description="Road height U7 under the rear right tyre, leading bogie axle (spring 7) (used with road.source = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="road.rearRight2.z" valueReference="76" description="Road height U8 under the rear right tyre, trailing bogie axle (spring 8) (used with road.source = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="road.rearLeft1.z" valueReference="77" description="Road height U9 under the rear left tyre, leading bogie axle (spring 9) (used with road.source = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="road.rearLeft2.z" valueReference="78" description="Road height U10 under the rear left tyre, trailing bogie axle (spring 10) (used with road.source = inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="road.frontRight.zdot" valueReference="79" description="Road vertical velocity dU5/dt under the front right tyre (spring 5) (used with road.source = inputs): over the step the road is the ramp road.frontRight.z + zdot*(t - t_step) and zdot enters the tyre damper" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="road.frontLeft.zdot" valueReference="80" description="Road vertical velocity dU6/dt under the front left tyre (spring 6) (used with road.source = inputs): over the step the road is the ramp road.frontLeft.z + zdot*(t - t_step) and zdot enters the tyre damper" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="road.rearRight1.zdot" valueReference="81" description="Road vertical velocity dU7/dt under the rear right tyre, leading bogie axle (spring 7) (used with road.source = inputs): over the step the road is the ramp road.rearRight1.z + zdot*(t - t_step) and zdot enters the tyre damper" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="road.rearRight2.zdot" valueReference="82" description="Road vertical velocity dU8/dt under the rear right tyre, trailing bogie axle (spring 8) (used with road.source = inputs): over the step the road is the ramp road.rearRight2.z + zdot*(t - t_step) and zdot enters the tyre damper" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="road.rearLeft1.zdot" valueReference="83" description="Road vertical velocity dU9/dt under the rear left tyre, leading bogie axle (spring 9) (used with road.source = inputs): over the step the road is the ramp road.rearLeft1.z + zdot*(t - t_step) and zdot enters the tyre damper" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="road.rearLeft2.zdot" valueReference="84" description="Road vertical velocity dU10/dt under the rear left tyre, trailing bogie axle (spring 10) (used with road.source = inputs): over the step the road is the ramp road.rearLeft2.z + zdot*(t - t_step) and zdot enters the tyre damper" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="vehicle.speed" valueReference="85" description="Forward speed v (dX/dt of the front axle)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="tyre.frontRight.Fz" valueReference="86" description="Compressive load F5 of the front right tyre (spring 5) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="tyre.frontLeft.Fz" valueReference="87" description="Compressive load F6 of the front left tyre (spring 6) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="tyre.rearRight1.Fz" valueReference="88" description="Compressive load F7 of the rear right tyre, leading bogie axle (spring 7) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="tyre.rearRight2.Fz" valueReference="89" description="Compressive load F8 of the rear right tyre, trailing bogie axle (spring 8) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="tyre.rearLeft1.Fz" valueReference="90" description="Compressive load F9 of the rear left tyre, leading bogie axle (spring 9) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="tyre.rearLeft2.Fz" valueReference="91" description="Compressive load F10 of the rear left tyre, trailing bogie axle (spring 10) on the pavement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="tyre.frontRight.x" valueReference="92" description="Longitudinal position x5 of the front right tyre (spring 5) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="tyre.frontLeft.x" valueReference="93" description="Longitudinal position x6 of the front left tyre (spring 6) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="tyre.rearRight1.x" valueReference="94" description="Longitudinal position x7 of the rear right tyre, leading bogie axle (spring 7) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="tyre.rearRight2.x" valueReference="95" description="Longitudinal position x8 of the rear right tyre, trailing bogie axle (spring 8) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="tyre.rearLeft1.x" valueReference="96" description="Longitudinal position x9 of the rear left tyre, leading bogie axle (spring 9) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="tyre.rearLeft2.x" valueReference="97" description="Longitudinal position x10 of the rear left tyre, trailing bogie axle (spring 10) contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="tyre.frontRight.liftOff" valueReference="98" description="The front right tyre (spring 5) has left the road (F5 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="tyre.frontLeft.liftOff" valueReference="99" description="The front left tyre (spring 6) has left the road (F6 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="tyre.rearRight1.liftOff" valueReference="100" description="The rear right tyre, leading bogie axle (spring 7) has left the road (F7 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="tyre.rearRight2.liftOff" valueReference="101" description="The rear right tyre, trailing bogie axle (spring 8) has left the road (F8 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="tyre.rearLeft1.liftOff" valueReference="102" description="The rear left tyre, leading bogie axle (spring 9) has left the road (F9 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="tyre.rearLeft2.liftOff" valueReference="103" description="The rear left tyre, trailing bogie axle (spring 10) has left the road (F10 = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="body.z" valueReference="104" description="Body bounce r1 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="body.pitch" valueReference="105" description="Body pitch r2 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="body.roll" valueReference="106" description="Body roll r3 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="wheel.frontRight.z" valueReference="107" description="Front right wheel vertical displacement r4 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="wheel.frontLeft.z" valueReference="108" description="Front left wheel vertical displacement r5 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="bogie.right.z" valueReference="109" description="Right bogie axle vertical displacement r6 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="bogie.right.pitch" valueReference="110" description="Right bogie pitch r7 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="bogie.left.z" valueReference="111" description="Left bogie axle vertical displacement r8 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="bogie.left.pitch" valueReference="112" description="Left bogie pitch r9 (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="body.az" valueReference="113" description="Body vertical acceleration (second derivative of r1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="vehicle.x" valueReference="114" description="Longitudinal position X of the front axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="tyre.frontRight.Fz0" valueReference="115" description="Static load F5,static of the front right tyre (spring 5) (static equilibrium under gravity)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="tyre.frontLeft.Fz0" valueReference="116" description="Static load F6,static of the front left tyre (spring 6) (static equilibrium under gravity)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="tyre.rearRight1.Fz0" valueReference="117" description="Static load F7,static of the rear right tyre, leading bogie axle (spring 7) (static equilibrium under gravity)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="tyre.rearRight2.Fz0" valueReference="118" description="Static load F8,static of the rear right tyre, trailing bogie axle (spring 8) (static equilibrium under gravity)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="tyre.rearLeft1.Fz0" valueReference="119" description="Static load F9,static of the rear left tyre, leading bogie axle (spring 9) (static equilibrium under gravity)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="tyre.rearLeft2.Fz0" valueReference="120" description="Static load F10,static of the rear left tyre, trailing bogie axle (spring 10) (static equilibrium under gravity)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="vehicle.weight" valueReference="121" description="Total weight g*(m1 + m2 + m3 + m4 + m5)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="body.z.static" valueReference="122" description="Static equilibrium r_s1 under gravity from the unloaded springs on a level road: the reference body.z is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="body.pitch.static" valueReference="123" description="Static equilibrium r_s2 under gravity from the unloaded springs on a level road: the reference body.pitch is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="body.roll.static" valueReference="124" description="Static equilibrium r_s3 under gravity from the unloaded springs on a level road: the reference body.roll is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="wheel.frontRight.z.static" valueReference="125" description="Static equilibrium r_s4 under gravity from the unloaded springs on a level road: the reference wheel.frontRight.z is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="wheel.frontLeft.z.static" valueReference="126" description="Static equilibrium r_s5 under gravity from the unloaded springs on a level road: the reference wheel.frontLeft.z is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="bogie.right.z.static" valueReference="127" description="Static equilibrium r_s6 under gravity from the unloaded springs on a level road: the reference bogie.right.z is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="bogie.right.pitch.static" valueReference="128" description="Static equilibrium r_s7 under gravity from the unloaded springs on a level road: the reference bogie.right.pitch is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="bogie.left.z.static" valueReference="129" description="Static equilibrium r_s8 under gravity from the unloaded springs on a level road: the reference bogie.left.z is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="bogie.left.pitch.static" valueReference="130" description="Static equilibrium r_s9 under gravity from the unloaded springs on a level road: the reference bogie.left.pitch is measured from (it moves when a mass or stiffness is tuned)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="87" dependencies="74 80" dependenciesKind="dependent dependent"/>
      <Unknown index="88" dependencies="75 81" dependenciesKind="dependent dependent"/>
      <Unknown index="89" dependencies="76 82" dependenciesKind="dependent dependent"/>
      <Unknown index="90" dependencies="77 83" dependenciesKind="dependent dependent"/>
      <Unknown index="91" dependencies="78 84" dependenciesKind="dependent dependent"/>
      <Unknown index="92" dependencies="79 85" dependenciesKind="dependent dependent"/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies="74 80" dependenciesKind="dependent dependent"/>
      <Unknown index="100" dependencies="75 81" dependenciesKind="dependent dependent"/>
      <Unknown index="101" dependencies="76 82" dependenciesKind="dependent dependent"/>
      <Unknown index="102" dependencies="77 83" dependenciesKind="dependent dependent"/>
      <Unknown index="103" dependencies="78 84" dependenciesKind="dependent dependent"/>
      <Unknown index="104" dependencies="79 85" dependenciesKind="dependent dependent"/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies="74 80 75 81 76 82 77 83 78 84 79 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
