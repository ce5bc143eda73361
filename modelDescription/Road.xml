<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Road" guid="{b4a86224-4e57-ebe8-e991-07c1c5ad7c19}" description="Road layer for other vehicle models: heights, rates, slopes and friction scale under up to 8 contact points (ISO 8608, deterministic surfaces, measured files)" author="wheelroad developers" version="1.0" generationTool="wheelroad 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Road" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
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
    <SimpleType name="Track" description="Wheel track of a contact point">
      <Enumeration>
        <Item name="left" value="1" description="Left track"/>
        <Item name="right" value="2" description="Right track (a one-track road answers with its only track)"/>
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
    <ScalarVariable name="road.source" valueReference="0" description="Source of the road (iso8608, surface or file; inputs is refused: Road.fmu is the road)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadSource" start="2"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="road.iso.class" valueReference="1" description="ISO 8608 road class (source iso8608)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="road.iso.seed" valueReference="2" description="Seed of the ChaCha20 random phase stream" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="road.iso.s0" valueReference="3" description="PSD S(Omega0) at Omega0 = 1 rad/m (0 = the class&apos;s geometric mean)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/(rad/m)" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="road.iso.waviness" valueReference="4" description="Waviness w of S(Omega) = S(Omega0)*(Omega/Omega0)^-w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="road.iso.correlation" valueReference="5" description="Correlation R of the right track with the left: z_right = R*z_left + sqrt(1 - R^2)*z_indep" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="road.iso.length" valueReference="6" description="Profile length N*dx (the period of the periodic profile; &gt;= 1 m, N = length/dx &lt;= 1e8 samples)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="102.4" min="1.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="road.iso.dx" valueReference="7" description="Sample spacing dx of the generated profile (&gt;= 0.1 mm: finer than any measured road; N = length/dx &lt;= 1e8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01" min="0.0001"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="road.iso.nMin" valueReference="8" description="Lower band limit in cycle/m (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="road.iso.nMax" valueReference="9" description="Upper band limit in cycle/m (0 = none: the grid&apos;s limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="road.iso.contactLength" valueReference="10" description="Tyre contact-length filter: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="road.iso.coherenceWaveNumber" valueReference="11" description="Wave-number dependent coherence gamma = exp(-Omega/Omegac) of the tracks instead of R (0 = constant R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="road.surface.type" valueReference="12" description="Deterministic surface type (source surface)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SurfaceType" start="2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="road.surface.height" valueReference="13" description="Height of step, ramp, plank and roof; depth of the pot-hole; sine amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="road.surface.length" valueReference="14" description="Length of plank, pot-hole and roof; length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="road.surface.start" valueReference="15" description="Start x0 of the obstacle (the edge of a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="road.surface.offset" valueReference="16" description="Height offset of the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="road.surface.slope" valueReference="17" description="Ramp slope |dz/dx| (&gt;= 1e-4: a flatter ramp is a flat road)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1" min="0.0001"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="road.surface.bevel" valueReference="18" description="Plank edge (bevel) length (0 = vertical edges)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="road.surface.wavelength" valueReference="19" description="Sine wave length; start wave length of the sweep (&gt;= 1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.0" min="0.001"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="road.surface.wavelengthEnd" valueReference="20" description="End wave length of the sine sweep (&gt;= 1 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5" min="0.001"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="road.surface.waves" valueReference="21" description="Number of sine waves (0 = endless)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="road.surface.frictionScale" valueReference="22" description="Friction scale factor mu_s of the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="road.surface.tracks" valueReference="23" description="Tracks that carry the surface (the other is flat at the offset)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SurfaceTracks" start="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="road.file" valueReference="24" description="Road profile file (CSV x,z or x,z_left,z_right; or OpenCRG .crg), absolute or relative to the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="road.file.vLeft" valueReference="25" description="OpenCRG: lateral position v of the left track (v &gt; 0 is left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.98"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="road.file.vRight" valueReference="26" description="OpenCRG: lateral position v of the right track" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.98"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="road.file.contactLength" valueReference="27" description="Tyre contact-length filter of the file&apos;s profile: moving average over this length (0 = point contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="road.surface.unevenness" valueReference="28" description="Stochastic-uneven: share i of the road covered by pot-holes and bumps (0..1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="road.surface.defectDepth" valueReference="29" description="Stochastic-uneven: largest defect depth/height path_const" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03" min="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="road.surface.correlation" valueReference="30" description="Stochastic-uneven: correlation of the tracks (share of 2 m segments with the same defects; 1 = equal tracks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="road.surface.unevenLength" valueReference="31" description="Stochastic-uneven: length of the uneven section from road.surface.start (&lt;= 1e6 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="road.surface.seed" valueReference="32" description="Stochastic-uneven: seed of the ChaCha20 defect stream" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="road.surface.unevenBase" valueReference="33" description="Stochastic-uneven: base profile under the defects (flat or an ISO 8608 class)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="UnevenBase" start="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="contact[1].track" valueReference="34" description="Wheel track of contact point 1" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="contact[1].useSpeed" valueReference="35" description="Speed of contact point 1 from its input contact[1].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="contact[2].track" valueReference="36" description="Wheel track of contact point 2" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="contact[2].useSpeed" valueReference="37" description="Speed of contact point 2 from its input contact[2].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="contact[3].track" valueReference="38" description="Wheel track of contact point 3" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="contact[3].useSpeed" valueReference="39" description="Speed of contact point 3 from its input contact[3].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="contact[4].track" valueReference="40" description="Wheel track of contact point 4" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="2"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="contact[4].useSpeed" valueReference="41" description="Speed of contact point 4 from its input contact[4].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="contact[5].track" valueReference="42" description="Wheel track of contact point 5" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="contact[5].useSpeed" valueReference="43" description="Speed of contact point 5 from its input contact[5].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="contact[6].track" valueReference="44" description="Wheel track of contact point 6" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="2"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="contact[6].useSpeed" valueReference="45" description="Speed of contact point 6 from its input contact[6].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="contact[7].track" valueReference="46" description="Wheel track of contact point 7" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="contact[7].useSpeed" valueReference="47" description="Speed of contact point 7 from its input contact[7].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="contact[8].track" valueReference="48" description="Wheel track of contact point 8" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Track" start="2"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="contact[8].useSpeed" valueReference="49" description="Speed of contact point 8 from its input contact[8].v; false: the finite difference of x over the last communication step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="contact[1].x" valueReference="50" description="Longitudinal position x of contact point 1 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="contact[1].v" valueReference="51" description="Speed dx/dt of contact point 1 (used when contact[1].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="contact[2].x" valueReference="52" description="Longitudinal position x of contact point 2 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="contact[2].v" valueReference="53" description="Speed dx/dt of contact point 2 (used when contact[2].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="contact[3].x" valueReference="54" description="Longitudinal position x of contact point 3 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="contact[3].v" valueReference="55" description="Speed dx/dt of contact point 3 (used when contact[3].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="contact[4].x" valueReference="56" description="Longitudinal position x of contact point 4 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="contact[4].v" valueReference="57" description="Speed dx/dt of contact point 4 (used when contact[4].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="contact[5].x" valueReference="58" description="Longitudinal position x of contact point 5 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="contact[5].v" valueReference="59" description="Speed dx/dt of contact point 5 (used when contact[5].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="contact[6].x" valueReference="60" description="Longitudinal position x of contact point 6 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="contact[6].v" valueReference="61" description="Speed dx/dt of contact point 6 (used when contact[6].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="contact[7].x" valueReference="62" description="Longitudinal position x of contact point 7 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="contact[7].v" valueReference="63" description="Speed dx/dt of contact point 7 (used when contact[7].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="contact[8].x" valueReference="64" description="Longitudinal position x of contact point 8 along the road" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="contact[8].v" valueReference="65" description="Speed dx/dt of contact point 8 (used when contact[8].useSpeed; extrapolates x over a step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="contact[1].z" valueReference="66" description="Road height z under contact point 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="contact[1].zdot" valueReference="67" description="Rate dz/dt of the road under contact point 1: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="contact[1].slope" valueReference="68" description="Road slope dz/dx under contact point 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="contact[1].frictionScale" valueReference="69" description="Surface friction factor mu_s under contact point 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="contact[2].z" valueReference="70" description="Road height z under contact point 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="contact[2].zdot" valueReference="71" description="Rate dz/dt of the road under contact point 2: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="contact[2].slope" valueReference="72" description="Road slope dz/dx under contact point 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="contact[2].frictionScale" valueReference="73" description="Surface friction factor mu_s under contact point 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="contact[3].z" valueReference="74" description="Road height z under contact point 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="contact[3].zdot" valueReference="75" description="Rate dz/dt of the road under contact point 3: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="contact[3].slope" valueReference="76" description="Road slope dz/dx under contact point 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="contact[3].frictionScale" valueReference="77" description="Surface friction factor mu_s under contact point 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="contact[4].z" valueReference="78" description="Road height z under contact point 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="contact[4].zdot" valueReference="79" description="Rate dz/dt of the road under contact point 4: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="contact[4].slope" valueReference="80" description="Road slope dz/dx under contact point 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="contact[4].frictionScale" valueReference="81" description="Surface friction factor mu_s under contact point 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="contact[5].z" valueReference="82" description="Road height z under contact point 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="contact[5].zdot" valueReference="83" description="Rate dz/dt of the road under contact point 5: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="contact[5].slope" valueReference="84" description="Road slope dz/dx under contact point 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="contact[5].frictionScale" valueReference="85" description="Surface friction factor mu_s under contact point 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="contact[6].z" valueReference="86" description="Road height z under contact point 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="contact[6].zdot" valueReference="87" description="Rate dz/dt of the road under contact point 6: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="contact[6].slope" valueReference="88" description="Road slope dz/dx under contact point 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="contact[6].frictionScale" valueReference="89" description="Surface friction factor mu_s under contact point 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="contact[7].z" valueReference="90" description="Road height z under contact point 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="contact[7].zdot" valueReference="91" description="Rate dz/dt of the road under contact point 7: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="contact[7].slope" valueReference="92" description="Road slope dz/dx under contact point 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="contact[7].frictionScale" valueReference="93" description="Surface friction factor mu_s under contact point 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="contact[8].z" valueReference="94" description="Road height z under contact point 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="contact[8].zdot" valueReference="95" description="Rate dz/dt of the road under contact point 8: the mean over the next step, (z(x + v*h) - z(x))/h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="contact[8].slope" valueReference="96" description="Road slope dz/dx under contact point 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="contact[8].frictionScale" valueReference="97" description="Surface friction factor mu_s under contact point 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="outputs.extrapolate" valueReference="98" description="Outputs at the end of a step at the positions extrapolated with the speed, x + v*h (FMI&apos;s reading of inputs set at the step&apos;s start: a Jacobi master, libcosim&apos;s); false: at the held positions (a Gauss-Seidel master that sets the positions of the step&apos;s end before Road&apos;s step)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="67" dependencies="51" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies="51 52" dependenciesKind="dependent dependent"/>
      <Unknown index="69" dependencies="51" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="51" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="53" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="53 54" dependenciesKind="dependent dependent"/>
      <Unknown index="73" dependencies="53" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="53" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="55 56" dependenciesKind="dependent dependent"/>
      <Unknown index="77" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="57" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="57 58" dependenciesKind="dependent dependent"/>
      <Unknown index="81" dependencies="57" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="57" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="59" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="59 60" dependenciesKind="dependent dependent"/>
      <Unknown index="85" dependencies="59" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="59" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="61" dependenciesKind="dependent"/>
      <Unknown index="88" dependencies="61 62" dependenciesKind="dependent dependent"/>
      <Unknown index="89" dependencies="61" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="61" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="63 64" dependenciesKind="dependent dependent"/>
      <Unknown index="93" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="65" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="65 66" dependenciesKind="dependent dependent"/>
      <Unknown index="97" dependencies="65" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="65" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
