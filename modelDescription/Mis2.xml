<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Mis2" guid="{951693b4-6997-a626-4ecc-37e58e152f4e}" description="MIS-2 (Misun): planar vehicle with a circular wheel over a road unevenness, tangential tyre spring and torsional drive line at variable speed" author="wheelroad developers" version="1.1" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Mis2" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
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
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="m2/(rad/m)">
      <BaseUnit m="3" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Gear" description="Overall gear ratio i (gearbox x final drive)">
      <Enumeration>
        <Item name="third" value="1" description="3rd gear: i = 20.5 (Misun)"/>
        <Item name="fifth" value="2" description="5th gear: i = 5.5 (Misun)"/>
        <Item name="ratio" value="3" description="The ratio given by drive.ratio"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TyreLaw" description="Longitudinal tyre law">
      <Enumeration>
        <Item name="tangentialSpring" value="1" description="Tangential spring-damper k_T, b_T with the friction limit mu*F_R (Misun)"/>
        <Item name="magicFormula" value="2" description="Magic Formula longitudinal force with transient slip (tyre.file, tyre.mf.*; F_z = F_R, the road&apos;s mu_s and the friction law set the grip)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Integrator" description="Fixed-step integration method">
      <Enumeration>
        <Item name="rk4" value="1" description="Classical fourth-order Runge-Kutta with fixed internal step solver.step"/>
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
    <SimpleType name="FrictionLaw" description="Grip law mu(V) of the road over the wheel-centre speed V (sets the Magic Formula&apos;s peak)">
      <Enumeration>
        <Item name="constant" value="1" description="The tyre file as it is: lambda_mu = mu_s"/>
        <Item name="lammHerring" value="2" description="Lamm-Herring, wet road, medium tread: 0.214 (V/100)^2 - 0.64 (V/100) + 0.615"/>
        <Item name="stribeck" value="3" description="Stribeck: mu0 exp(-(V/V_s)^a) + gamma V"/>
        <Item name="stribeckSimplified" value="4" description="Simplified Stribeck: mu0 exp(-V/V_s)"/>
        <Item name="texture" value="5" description="Simplified Stribeck with V_s = 117 MPD^a kappa^0.9 from the road texture (MPD in mm)"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="body.mass" valueReference="0" description="Sprung mass M0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="5000.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="wheel.mass" valueReference="1" description="Wheel (unsprung) mass MK" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="448.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="wheel.inertia" valueReference="2" description="Wheel moment of inertia JK" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="44.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wheel.radius" valueReference="3" description="Wheel radius R" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5" min="0.05" max="5.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="suspension.k" valueReference="4" description="Suspension stiffness k0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="141500.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="suspension.c" valueReference="5" description="Suspension damping b0 (not in Misun 1990; docs/mis2.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="16000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="tyre.radial.k" valueReference="6" description="Tyre radial stiffness k_R" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1200000.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="tyre.radial.c" valueReference="7" description="Tyre radial damping b_R (not in Misun 1990; docs/mis2.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2300.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="tyre.tangential.k" valueReference="8" description="Tyre tangential stiffness k_T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="180000.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tyre.tangential.c" valueReference="9" description="Tyre tangential damping b_T (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1000.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="tyre.friction" valueReference="10" description="Friction coefficient mu: |F_T| &lt;= mu*F_R" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.8" min="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="tyre.rollingResistance" valueReference="11" description="Rolling resistance coefficient f_r: M_roll = f_r*F_R*R" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.007" min="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="drive.engine.inertia" valueReference="12" description="Engine-side inertia J_M" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2.87" min="0.001"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="drive.halfAxle.k" valueReference="13" description="Half-axle torsional stiffness k_HP (wheel side)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="32165.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="drive.halfAxle.c" valueReference="14" description="Half-axle torsional damping b_HP (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="100.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="drive.clutch.k" valueReference="15" description="Clutch-shaft torsional stiffness k_S (engine side)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="1000000.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="drive.clutch.c" valueReference="16" description="Clutch-shaft torsional damping b_S (not in the source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="10.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="drive.ratio" valueReference="17" description="Overall gear ratio i used when drive.gear = ratio" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="20.5" min="0.1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="drive.referenceTorque" valueReference="18" description="Engine static torque M_ref, the reference of drive stress" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1000.0" min="1.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vehicle.speed0" valueReference="19" description="Initial forward speed v0 (10 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="2.7777777777777777" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="vehicle.x0" valueReference="20" description="Initial position of the wheel centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="vehicle.standstillSpeed" valueReference="21" description="Speed v_eps below which rolling resistance and brake torque fade out: factor tanh(R*omega/v_eps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.05" min="0.001"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="solver.step" valueReference="22" description="Internal fixed integration step (RK4); at least 1e-6 s: a finer step resolves nothing more and costs 1e6 RK4 steps per simulated second" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0001" min="1e-6" max="0.1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="road.grid.dx" valueReference="23" description="Spacing of the wheel&apos;s road grid (surface sampling, inputs); at least 0.1 mm, and the grid has at most 2e7 samples" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001" min="0.0001" max="0.1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="road.grid.length" valueReference="24" description="Length of the surface grid ahead of the start; at least 1 m, and the grid has at most 2e7 samples" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100.0" min="1.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="drive.ratios[1]" valueReference="25" description="Overall ratio i of gear 1 of the table (gearbox x final drive), used while drive.gearCommand = 1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="45.14" min="0.1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="drive.ratios[2]" valueReference="26" description="Overall ratio i of gear 2 of the table (gearbox x final drive), used while drive.gearCommand = 2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="34.7" min="0.1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="drive.ratios[3]" valueReference="27" description="Overall ratio i of gear 3 of the table (gearbox x final drive), used while drive.gearCommand = 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="26.67" min="0.1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="drive.ratios[4]" valueReference="28" description="Overall ratio i of gear 4 of the table (gearbox x final drive), used while drive.gearCommand = 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="20.5" min="0.1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="drive.ratios[5]" valueReference="29" description="Overall ratio i of gear 5 of the table (gearbox x final drive), used while drive.gearCommand = 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="15.76" min="0.1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="drive.ratios[6]" valueReference="30" description="Overall ratio i of gear 6 of the table (gearbox x final drive), used while drive.gearCommand = 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="12.11" min="0.1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="drive.ratios[7]" valueReference="31" description="Overall ratio i of gear 7 of the table (gearbox x final drive), used while drive.gearCommand = 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="9.31" min="0.1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="drive.ratios[8]" valueReference="32" description="Overall ratio i of gear 8 of the table (gearbox x final drive), used while drive.gearCommand = 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="7.16" min="0.1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="drive.ratios[9]" valueReference="33" description="Overall ratio i of gear 9 of the table (gearbox x final drive), used while drive.gearCommand = 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="5.5" min="0.1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="drive.ratios[10]" valueReference="34" description="Overall ratio i of gear 10 of the table (gearbox x final drive), used while drive.gearCommand = 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="4.23" min="0.1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="drive.ratios[11]" valueReference="35" description="Overall ratio i of gear 11 of the table (gearbox x final drive), used while drive.gearCommand = 11" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="3.25" min="0.1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="drive.ratios[12]" valueReference="36" description="Overall ratio i of gear 12 of the table (gearbox x final drive), used while drive.gearCommand = 12" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="2.5" min="0.1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="drive.gear" valueReference="37" description="Gear: 3rd (i = 20.5), 5th (i = 5.5), or drive.ratio; used while drive.gearCommand = 0" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="Gear" start="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="tyre.law" valueReference="38" description="Longitudinal tyre law" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TyreLaw" start="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="solver.integrator" valueReference="39" description="Fixed-step integration method" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Integrator" start="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="solver.maxSubSteps" valueReference="40" description="Maximum internal steps per communication step: a step that needs more is discarded (fmi2Discard at the last internal step reached); at most 1e7, which bounds the work of one fmi2DoStep" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1000000" min="1" max="10000000"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="road.source" valueReference="41" description="Source of the road heights under the tyres" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadSource" start="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="road.iso.class" valueReference="42" description="ISO 8608 road class (source iso8608)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="road.iso.seed" valueReference="43" description="Seed of the ChaCha20 random phase stream" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="road.iso.s0" valueReference="44" description="PSD S(Omega0) at Omega0 = 1 rad/m (0 = the class&apos;s geometric mean)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m2/(rad/m)" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="road.iso.waviness" valueReference="45" description="Waviness w of S(Omega) = S(Omega0)*(Omega/Omega0)^-w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="road.iso.correlation" valueReference="46" description="Correlation R of the right track with the left: z_right = R*z_left + sqrt(1 - R^2)*z_indep" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="road.iso.length" valueReference="47" description="Profile length N*dx (the period of the periodic profile; &gt;= 1 m, N = length/dx &lt;= 1e8 samples)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="102.4" min="1.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="road.iso.dx" valueReference="48" description="Sample spacing dx of the generated profile (&gt;= 0.1 mm: finer than any measured road; N = length/dx &lt;= 1e8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01" min="0.0001"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="road.iso.nMin" valueReference="49" description="Lower band limit in cycle/m (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="road.iso.nMax" valueReference="50" description="Upper band limit in cycle/m (0 = none: the grid&apos;s limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="road.iso.contactLength" valueReference="51" description="Tyre contact-length filter: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="road.iso.coherenceWaveNumber" valueReference="52" description="Wave-number dependent coherence gamma = exp(-Omega/Omegac) of the tracks instead of R (0 = constant R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="road.surface.type" valueReference="53" description="Deterministic surface type (source surface)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="SurfaceType" start="2"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="road.surface.height" valueReference="54" description="Height of step, ramp, plank and roof; depth of the pot-hole; sine amplitude" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="road.surface.length" valueReference="55" description="Length of plank, pot-hole and roof; length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="road.surface.start" valueReference="56" description="Start x0 of the obstacle (the edge of a step)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="10.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="road.surface.offset" valueReference="57" description="Height offset of the surface" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="road.surface.slope" valueReference="58" description="Ramp slope |dz/dx| (&gt;= 1e-4: a flatter ramp is a flat road)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.1" min="0.0001"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="road.surface.bevel" valueReference="59" description="Plank edge (bevel) length (0 = vertical edges)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="road.surface.wavelength" valueReference="60" description="Sine wave length; start wave length of the sweep (&gt;= 1 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="2.0" min="0.001"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="road.surface.wavelengthEnd" valueReference="61" description="End wave length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="road.surface.waves" valueReference="62" description="Number of sine waves (0 = endless)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="road.surface.frictionScale" valueReference="63" description="Friction scale factor mu_s of the surface" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="road.surface.tracks" valueReference="64" description="Tracks that carry the surface (the other is flat at the offset)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="SurfaceTracks" start="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="road.file" valueReference="65" description="Road profile file (CSV x,z or x,z_left,z_right; or OpenCRG .crg), absolute or relative to the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="road.file.vLeft" valueReference="66" description="OpenCRG: lateral position v of the left track (v &gt; 0 is left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.98"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="road.file.vRight" valueReference="67" description="OpenCRG: lateral position v of the right track" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.98"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="road.file.contactLength" valueReference="68" description="Tyre contact-length filter of the file&apos;s profile: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="road.surface.unevenness" valueReference="69" description="Stochastic-uneven: share i of the road covered by pot-holes and bumps (0..1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="road.surface.defectDepth" valueReference="70" description="Stochastic-uneven: largest defect depth/height path_const" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.03" min="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="road.surface.correlation" valueReference="71" description="Stochastic-uneven: correlation of the tracks (share of 2 m segments with the same defects; 1 = equal tracks)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="road.surface.unevenLength" valueReference="72" description="Stochastic-uneven: length of the uneven section from road.surface.start (&lt;= 1e6 m)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="road.surface.seed" valueReference="73" description="Stochastic-uneven: seed of the ChaCha20 defect stream" causality="parameter" variability="tunable" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="road.surface.unevenBase" valueReference="74" description="Stochastic-uneven: base profile under the defects (flat or an ISO 8608 class)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="UnevenBase" start="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="tyre.mf.mu0" valueReference="75" description="Magic Formula law: grip mu0 at zero speed (stribeck, stribeckSimplified, texture)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.01" max="3.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="tyre.mf.vs" valueReference="76" description="Magic Formula law: Stribeck speed V_s (stribeck, stribeckSimplified)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="22.22222222222222" min="0.01"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="tyre.mf.a" valueReference="77" description="Magic Formula law: exponent a (stribeck: of V/V_s; texture: of MPD in mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="tyre.mf.gamma" valueReference="78" description="Magic Formula law: linear coefficient gamma of the Stribeck law" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" displayUnit="h/km" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="tyre.mf.mpd" valueReference="79" description="Magic Formula law: mean profile depth MPD of the road texture (texture)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001" min="1e-5" max="0.01"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="tyre.mf.slip" valueReference="80" description="Magic Formula law: slip kappa of V_s = 117 MPD^a kappa^0.9 (texture)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.001" max="0.999"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="tyre.mf.lowSpeedDampingRatio" valueReference="81" description="Magic Formula law: damping ratio zeta of the low-speed damping below VXLOW" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="tyre.mf.frictionLaw" valueReference="82" description="Magic Formula law: grip law mu(V) of the road over the vehicle speed (sets the peak)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FrictionLaw" start="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="tyre.file" valueReference="83" description="Magic Formula law: tyre property file (.tir), relative to the FMU&apos;s resources folder or absolute; empty = the built-in truck tyre" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="drive.engine.torque" valueReference="84" description="Engine torque M_engine on the engine inertia" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="brake.torque" valueReference="85" description="Brake torque on the wheel (&gt;= 0; opposes the rotation, fades out at standstill)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="road.z" valueReference="86" description="Road height at road.previewX (source inputs): the profile at the wheel&apos;s leading edge x + R" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="drive.gearCommand" valueReference="87" description="Gear command: 0 = the drive.gear parameter, n = gear n of the table drive.ratios[n] (1 to 12); a change shifts at the next step" causality="input" variability="discrete">
      <Integer start="0" min="0" max="12"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="vehicle.x" valueReference="88" description="Forward position x of the wheel centre and body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="vehicle.speed" valueReference="89" description="Forward speed dx/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="vehicle.ax" valueReference="90" description="Forward acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="body.y" valueReference="91" description="Body vertical position y0 (= wheel centre height in the static equilibrium at the start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="body.ay" valueReference="92" description="Body vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="wheel.y" valueReference="93" description="Wheel centre height yK" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wheel.angle" valueReference="94" description="Wheel rotation phiK (positive rolling forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="wheel.speed" valueReference="95" description="Wheel angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="drive.engine.angle" valueReference="96" description="Engine rotation phiM" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="drive.engine.speed" valueReference="97" description="Engine angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="road.height" valueReference="98" description="Road height y(x) under the wheel centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="road.envelope" valueReference="99" description="Envelope height y_e(x): centre height of the undeformed wheel on the road (docs/roads.md)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="road.contactArm" valueReference="100" description="Contact arm R_y = xi* - x of the envelope (positive ahead)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="road.contactAngle" valueReference="101" description="Contact angle alpha = atan2(R_y, R_x) of the envelope" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="road.previewX" valueReference="102" description="Where road.z is read (source inputs): the wheel&apos;s leading edge x + R" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="tyre.contactX" valueReference="103" description="x of the contact point C: the road point nearest to the wheel centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="tyre.contactY" valueReference="104" description="Height of the contact point C" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="tyre.Fx" valueReference="105" description="Horizontal force of the road on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="tyre.Fy" valueReference="106" description="Vertical force of the road on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="tyre.FR" valueReference="107" description="Radial tyre force F_R (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="tyre.FT" valueReference="108" description="Tangential tyre force F_T (positive: the road pushes the wheel backwards)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="tyre.contactMoment" valueReference="109" description="Contact moment M_C = R*F_T on the wheel (R_e*F_T under the Magic Formula)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="tyre.deflection" valueReference="110" description="Radial deflection rho = R - |S - C|" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="tyre.tangentialDeflection" valueReference="111" description="Tangential deflection u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="tyre.slipVelocity" valueReference="112" description="Slip velocity v_t of the rim point at C" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="tyre.slip" valueReference="113" description="Longitudinal slip -v_t / max(|dx/dt|, v_eps) (the relaxed slip kappa under the Magic Formula)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="tyre.frictionInUse" valueReference="114" description="Friction coefficient in use: tyre.friction x the surface&apos;s friction scale mu_s (the MF&apos;s peak |F_x|/F_z under the Magic Formula)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="tyre.rollingRadius" valueReference="115" description="Effective rolling radius (dx/dt)/omega (R - rho at standstill; the MF&apos;s R_e under the Magic Formula)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="drive.halfAxle.torque" valueReference="116" description="Half-axle torque M_D (on the wheel; negative brakes it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="drive.clutch.torque" valueReference="117" description="Clutch-shaft torque M_S = M_D / i" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="drive.clutch.torqueRatio" valueReference="118" description="Drive stress M_S / M_ref" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="energy.total" valueReference="119" description="Total mechanical energy (kinetic, gravity, all springs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="drive.gearInUse" valueReference="120" description="Gear of the table drive.ratios in use (0: the ratio of the drive.gear parameter; drive.ratioInUse gives the ratio)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="tyre.inContact" valueReference="121" description="The tyre touches the road (rho &gt; 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="tyre.sliding" valueReference="122" description="The tangential force is at the friction limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="tyre.gripInUse" valueReference="123" description="Engaged grip |F_T|/F_R (0 off the road)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="wheel.locked" valueReference="124" description="Wheel locked: omega*R_e &lt; 0.05*dx/dt while dx/dt &gt; 1 m/s (R_e: the MF&apos;s, or R - rho)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="drive.ratioInUse" valueReference="125" description="Overall gear ratio i in use" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="drive.stiffness" valueReference="126" description="Series drive-line stiffness at the wheel k_D = 1/(1/k_HP + 1/(k_S i^2))" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="drive.damping" valueReference="127" description="Series drive-line damping at the wheel b_D = 1/(1/b_HP + 1/(b_S i^2))" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="suspension.freeLength" valueReference="128" description="Suspension free length l0 = M0 g / k0 (static equilibrium)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="tyre.staticLoad" valueReference="129" description="Static wheel load (M0 + MK) g" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
