<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tyre" guid="{d39ef95c-af21-7599-e464-eddf8da9d7cb}" description="MF-Tyre (Magic Formula 5.2 / PAC2002) with transient slip as a force element: wheel motion in, contact forces and moments out" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Tyre" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="FrictionLaw" description="Grip law mu(V) of the road over the wheel-centre speed V (sets the Magic Formula&apos;s peak)">
      <Enumeration>
        <Item name="constant" value="1" description="The tyre file as it is: lambda_mu = mu_s"/>
        <Item name="lammHerring" value="2" description="Lamm-Herring, wet road, medium tread: 0.214 (V/100)^2 - 0.64 (V/100) + 0.615"/>
        <Item name="stribeck" value="3" description="Stribeck: mu0 exp(-(V/V_s)^a) + gamma V"/>
        <Item name="stribeckSimplified" value="4" description="Simplified Stribeck: mu0 exp(-V/V_s)"/>
        <Item name="texture" value="5" description="Simplified Stribeck with V_s = 117 MPD^a kappa^0.9 from the road texture (MPD in mm)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="VerticalMode" description="How the vertical load is given">
      <Enumeration>
        <Item name="deflection" value="1" description="F_z = C_z rho + K_z rho&apos; from tyre.deflection and tyre.deflectionRate (0 off the road)"/>
        <Item name="load" value="2" description="F_z = tyre.load (negative counts as 0)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TyreSide" description="Side of the vehicle the tyre is mounted on">
      <Enumeration>
        <Item name="left" value="1" description="Left side (mirrored when the file&apos;s TYRESIDE is RIGHT)"/>
        <Item name="right" value="2" description="Right side (mirrored when the file&apos;s TYRESIDE is LEFT: F_y, M_x, M_z, V_y and camber negated)"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="tyre.friction.mu0" valueReference="0" description="Grip mu0 at zero speed (stribeck, stribeckSimplified, texture)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.01" max="3.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="tyre.friction.vs" valueReference="1" description="Stribeck speed V_s (stribeck, stribeckSimplified; at least 0.036 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="22.22222222222222" min="0.01"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="tyre.friction.a" valueReference="2" description="Exponent a (stribeck: of V/V_s; texture: of MPD in mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.01"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tyre.friction.gamma" valueReference="3" description="Linear coefficient gamma of the Stribeck law (mu rises by gamma V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" displayUnit="h/km" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="tyre.friction.mpd" valueReference="4" description="Mean profile depth MPD of the road texture (texture; 0.01 to 10 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001" min="1e-5" max="0.01"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="tyre.friction.slip" valueReference="5" description="Longitudinal slip kappa of V_s = 117 MPD^a kappa^0.9 (texture; 0.001 to 0.999)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.001" max="0.999"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="tyre.lowSpeedDampingRatio" valueReference="6" description="Damping ratio zeta of the low-speed damping below VXLOW: k = 2 zeta sqrt(C F_z/g), C = K/sigma the contact spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="solver.step" valueReference="7" description="Internal fixed integration step (RK4); at least 1e-6 s: a finer step resolves nothing more" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0001" min="1e-6" max="0.1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="tyre.friction.law" valueReference="8" description="Grip law mu(V) of the road (V = wheel-centre speed in km/h)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FrictionLaw" start="1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tyre.verticalMode" valueReference="9" description="Vertical load from the deflection (and its rate) or given as tyre.load" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="VerticalMode" start="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="tyre.side" valueReference="10" description="Side of the vehicle the tyre is mounted on (mirrors against the file&apos;s TYRESIDE)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TyreSide" start="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="solver.maxSubSteps" valueReference="11" description="Maximum internal steps per communication step: a step that needs more is discarded (fmi2Discard at the last internal step reached); at most 1e7, which bounds the work of one fmi2DoStep" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1000000" min="1" max="10000000"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="tyre.file" valueReference="12" description="MF-Tyre property file (.tir), absolute or relative to the FMU&apos;s resources folder; empty: the built-in truck tyre 315/80 R22.5" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="wheel.vx" valueReference="13" description="Wheel-centre velocity in the road plane along the wheel heading V_x" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="wheel.vy" valueReference="14" description="Wheel-centre velocity in the road plane across the wheel heading V_y (to the left)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="wheel.omega" valueReference="15" description="Wheel spin Omega (positive rolling forward)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="wheel.camber" valueReference="16" description="Camber (inclination) angle gamma" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="tyre.deflection" valueReference="17" description="Vertical tyre deflection rho (verticalMode = deflection; &lt;= 0: off the road)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="tyre.deflectionRate" valueReference="18" description="Rate of the vertical deflection d(rho)/dt (verticalMode = deflection)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="tyre.load" valueReference="19" description="Vertical load F_z (verticalMode = load; negative counts as 0)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="road.frictionScale" valueReference="20" description="Surface friction factor mu_s of the road (multiplies the grip)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tyre.Fx" valueReference="21" description="Longitudinal force at the contact point (ISO-W x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tyre.Fy" valueReference="22" description="Lateral force at the contact point (ISO-W y, to the left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="tyre.Fz" valueReference="23" description="Vertical load in use (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="tyre.Mx" valueReference="24" description="Overturning moment" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="tyre.My" valueReference="25" description="Rolling resistance moment (fades out below VXLOW)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="tyre.Mz" valueReference="26" description="Self-aligning moment (fades out below VXLOW)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="tyre.Re" valueReference="27" description="Effective rolling radius R_e at F_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="tyre.kappa" valueReference="28" description="Longitudinal slip entering the Magic Formula (relaxed, with the low-speed damping)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="tyre.alpha" valueReference="29" description="Slip angle entering the Magic Formula (relaxed, with the low-speed damping)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="tyre.gripInUse" valueReference="30" description="Engaged grip sqrt(Fx^2 + Fy^2)/Fz (0 when Fz = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tyre.contact.u" valueReference="31" description="Longitudinal contact deflection u (transient slip state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="tyre.contact.v" valueReference="32" description="Lateral contact deflection v (transient slip state, the file&apos;s side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="tyre.FzLimited" valueReference="33" description="F_z was outside [FZMIN, FZMAX] and was limited inside the formula" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="tyre.unloadedRadius" valueReference="34" description="UNLOADED_RADIUS R0 of the tyre file" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="tyre.nominalLoad" valueReference="35" description="FNOMIN of the tyre file" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="tyre.verticalStiffness" valueReference="36" description="C_z = VERTICAL_STIFFNESS * LCZ of the tyre file" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="tyre.vxLow" valueReference="37" description="VXLOW of the tyre file: below it the low-speed damping acts and M_y, M_z fade" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
