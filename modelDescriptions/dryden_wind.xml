<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="dryden_wind" guid="{b4a8c05d-33d6-5813-ad1d-a44d919884a7}" description="Dryden wind turbulence (MIL-F-8785C, WIND.md): seeded linear and angular gusts, exact or Simulink-discrete filters, mean wind, active window" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="dryden_wind" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: always logged, even with debug logging off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logAll" description="Everything, including informational messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="mode" valueReference="0" description="Discretisation: 0 = exact (MIL-F-8785C spectra sampled exactly, default), 1 = matlab (Simulink&apos;s discrete Dryden block)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="W20" valueReference="1" description="Mean wind speed at 20 ft (6.1 m) that sets the intensity: sigma_w = 0.1 W20 (used when intensity = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="7.7"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="intensity" valueReference="2" description="Intensity preset: 0 = use W20, 1 = light (7.7 m/s), 2 = moderate (15.4 m/s), 3 = severe (23.2 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="intensity_scale" valueReference="3" description="Multiplies every turbulence intensity sigma" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="mean_speed" valueReference="4" description="Mean (steady) wind speed, added to the gust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="mean_heading" valueReference="5" description="Direction the mean wind blows towards, from inertial x towards y; also the turbulence u axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="altitude_from_input" valueReference="6" description="Take the altitude from the input z (else the parameter altitude)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="altitude" valueReference="7" description="Altitude for the scale lengths and intensities (clamped to at least 10 ft; at most 1000 ft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="span" valueReference="8" description="Vehicle span b of the rate filters, rotor tip to tip (2 l + 2 r_p)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.72"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="T" valueReference="9" description="Sample time of the discrete filters (a grid t0 + k T; a communication step runs the samples due in it, at most 100000)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="sign_variant" valueReference="10" description="Rate-filter signs: 0 = +q -r (default), 1 = -q +r" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="airspeed_mode" valueReference="11" description="Convection speed: 0 = max(|v_vehicle - W_mean|, V_min) from the inputs, 1 = the constant airspeed" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="airspeed" valueReference="12" description="Constant convection speed V (airspeed_mode 1); 0 freezes the turbulence" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="V_min" valueReference="13" description="Lower bound of the convection speed in airspeed_mode 0 (the frozen field needs V &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="seed" valueReference="14" description="Seed of the noise generator (xoshiro256++); every noise stream derives from it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="t_on" valueReference="15" description="Start of the active window of the gust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="t_off" valueReference="16" description="End of the active window of the gust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1000000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="z" valueReference="17" description="Vehicle altitude (altitude_from_input)" causality="input" variability="continuous">
      <Real unit="m" start="20.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="vx" valueReference="18" description="Vehicle velocity x, inertial (airspeed_mode 0)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vy" valueReference="19" description="Vehicle velocity y, inertial (airspeed_mode 0)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="vz" valueReference="20" description="Vehicle velocity z, inertial (airspeed_mode 0)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="wind_vx" valueReference="21" description="Wind velocity x, inertial: mean plus gust" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="wind_vy" valueReference="22" description="Wind velocity y, inertial: mean plus gust" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wind_vz" valueReference="23" description="Wind velocity z, inertial (up): gust" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="wind_p" valueReference="24" description="Gust angular rate p (body x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="wind_q" valueReference="25" description="Gust angular rate q (body y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="wind_r" valueReference="26" description="Gust angular rate r (body z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="gust_u" valueReference="27" description="Gust along the turbulence u axis (mean-wind heading), 0 outside the window" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="gust_v" valueReference="28" description="Gust along the turbulence v axis (horizontal, left of u)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="gust_w" valueReference="29" description="Gust along the turbulence w axis (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="V_c" valueReference="30" description="Convection speed the filters currently use (at initialisation from the inputs&apos; velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="sigma_u" valueReference="31" description="Longitudinal turbulence intensity sigma_u (= sigma_v)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="sigma_w" valueReference="32" description="Vertical turbulence intensity sigma_w" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="L_u" valueReference="33" description="Longitudinal scale length L_u (= L_v)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="L_w" valueReference="34" description="Vertical scale length L_w" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 19 20 21"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
