<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="sensors" guid="{7ac0601d-b576-5872-9fca-949719bec3f0}" description="Simulated sensing: a BMI088-class IMU (specific force and body rates with white noise, bias random walk, turn-on bias, scale error, saturation, quantisation) and a motion-capture pose sensor (noise, rate, latency), seeded" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="sensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m2/s3"><BaseUnit m="2" s="-3"/></Unit>
    <Unit name="m2/s5"><BaseUnit m="2" s="-5"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad2/s"><BaseUnit s="-1" rad="2"/></Unit>
    <Unit name="rad2/s3"><BaseUnit s="-3" rad="2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: always logged, even with debug logging off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logAll" description="Everything, including informational messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="seed" valueReference="0" description="Seed of the noise (xoshiro256++); the accelerometer, the gyroscope, the pose sensor and the position increment draw from streams derived from it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="noise_scale" valueReference="1" description="Multiplies every random error figure (noise densities, turn-on biases, scale errors, pose noise); 0: perfect sensors" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="T" valueReference="2" description="Sample period of the IMU and the loop: every communication step is T (a shorter last step to the stop time samples; a sliver or a step back onto the sample grid does not)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="acc_noise_psd" valueReference="3" description="Accelerometer white noise, density squared: N^2 with N = 1.716e-3 m/s2/sqrt(Hz) (BMI088: 175 ug/sqrt(Hz))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" start="2.945e-6"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="acc_bias_walk_psd" valueReference="4" description="Accelerometer bias random walk, density squared: K^2 with K = 1e-4 m/s3/sqrt(Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s5" min="0.0" start="1e-8"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="acc_turn_on_bias" valueReference="5" description="Accelerometer turn-on bias, standard deviation per axis (BMI088 zero-g offset: 20 mg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.196"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="acc_scale_error" valueReference="6" description="Accelerometer scale-factor error, standard deviation per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="acc_range" valueReference="7" description="Accelerometer saturation: outputs clamped to +-range (BMI088: 24 g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="235.3596"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="acc_resolution" valueReference="8" description="Accelerometer quantisation step (16 bit over +-24 g); 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.00718260498046875"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="gyro_noise_psd" valueReference="9" description="Gyroscope white noise, density squared: N^2 with N = 2.443e-4 rad/s/sqrt(Hz) (BMI088: 0.014 deg/s/sqrt(Hz))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad2/s" min="0.0" start="5.97e-8"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="gyro_bias_walk_psd" valueReference="10" description="Gyroscope bias random walk, density squared: K^2 with K = 2e-5 rad/s2/sqrt(Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad2/s3" min="0.0" start="4e-10"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="gyro_turn_on_bias" valueReference="11" description="Gyroscope turn-on bias, standard deviation per axis (BMI088 zero-rate offset: 1 deg/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.017453"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="gyro_scale_error" valueReference="12" description="Gyroscope scale-factor error, standard deviation per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="gyro_range" valueReference="13" description="Gyroscope saturation: outputs clamped to +-range (BMI088: 2000 deg/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="34.906585"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="gyro_resolution" valueReference="14" description="Gyroscope quantisation step (16 bit over +-2000 deg/s); 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0010652644348144531"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="pose_position_noise" valueReference="15" description="Pose sensor: position noise per axis, standard deviation (motion capture: 0.5 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0005"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="pose_attitude_noise" valueReference="16" description="Pose sensor: attitude noise per axis, standard deviation of a small rotation (0.1 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.001745"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="pose_rate" valueReference="17" description="Pose sensor: measurements per second, held between (rounded to a whole number of samples T)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="pose_latency" valueReference="18" description="Pose sensor: samples T between the pose and its measurement (at most 10000)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="x" valueReference="19" description="True position x (inertial): the plant&apos;s x" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="y" valueReference="20" description="True position y (inertial)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="z" valueReference="21" description="True position z (inertial, up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="vx" valueReference="22" description="True velocity x (inertial): the plant&apos;s vx" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="vy" valueReference="23" description="True velocity y (inertial)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="vz" valueReference="24" description="True velocity z (inertial, up)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="qw" valueReference="25" description="True attitude quaternion, scalar part (body to inertial)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="qx" valueReference="26" description="True attitude quaternion, x part" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="qy" valueReference="27" description="True attitude quaternion, y part" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="qz" valueReference="28" description="True attitude quaternion, z part" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="p" valueReference="29" description="True body rate about x" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="q" valueReference="30" description="True body rate about y" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="r" valueReference="31" description="True body rate about z" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="ax" valueReference="32" description="True acceleration x (inertial): the accelerometer&apos;s output before the first step" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="ay" valueReference="33" description="True acceleration y (inertial)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="az" valueReference="34" description="True acceleration z (inertial, up)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="acc_x" valueReference="35" description="Accelerometer: mean specific force x over the last sample interval (body axes of its start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="acc_y" valueReference="36" description="Accelerometer: mean specific force y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="acc_z" valueReference="37" description="Accelerometer: mean specific force z (+g at rest, level)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="gyro_x" valueReference="38" description="Gyroscope: body rate about x at the sample time" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="gyro_y" valueReference="39" description="Gyroscope: body rate about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="gyro_z" valueReference="40" description="Gyroscope: body rate about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="delta_angle_x" valueReference="41" description="Gyroscope: delta angle x over the last sample interval (rotation vector, body axes of its start); 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="delta_angle_y" valueReference="42" description="Gyroscope: delta angle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="delta_angle_z" valueReference="43" description="Gyroscope: delta angle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="delta_position_x" valueReference="44" description="Accelerometer: position increment x over the last sample interval (double integral of the specific force, body axes of its start); 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="delta_position_y" valueReference="45" description="Accelerometer: position increment y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="delta_position_z" valueReference="46" description="Accelerometer: position increment z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="pos_x" valueReference="47" description="Pose sensor: position x (inertial), held between measurements" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="pos_y" valueReference="48" description="Pose sensor: position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="pos_z" valueReference="49" description="Pose sensor: position z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="att_qw" valueReference="50" description="Pose sensor: attitude quaternion, scalar part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="att_qx" valueReference="51" description="Pose sensor: attitude quaternion, x part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="att_qy" valueReference="52" description="Pose sensor: attitude quaternion, y part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="att_qz" valueReference="53" description="Pose sensor: attitude quaternion, z part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="pose_count" valueReference="54" description="Pose measurements so far (a new one when it changes)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="acc_bias_x" valueReference="55" description="The accelerometer&apos;s true bias x (for judging an estimator)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="acc_bias_y" valueReference="56" description="The accelerometer&apos;s true bias y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="acc_bias_z" valueReference="57" description="The accelerometer&apos;s true bias z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="gyro_bias_x" valueReference="58" description="The gyroscope&apos;s true bias x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="gyro_bias_y" valueReference="59" description="The gyroscope&apos;s true bias y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="gyro_bias_z" valueReference="60" description="The gyroscope&apos;s true bias z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="36" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="37" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="38" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="39" dependencies="30 31 32"/>
      <Unknown index="40" dependencies="30 31 32"/>
      <Unknown index="41" dependencies="30 31 32"/>
      <Unknown index="42" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="43" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="44" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="45" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="46" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="47" dependencies="20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="48" dependencies="20 21 22 26 27 28 29"/>
      <Unknown index="49" dependencies="20 21 22 26 27 28 29"/>
      <Unknown index="50" dependencies="20 21 22 26 27 28 29"/>
      <Unknown index="51" dependencies="20 21 22 26 27 28 29"/>
      <Unknown index="52" dependencies="20 21 22 26 27 28 29"/>
      <Unknown index="53" dependencies="20 21 22 26 27 28 29"/>
      <Unknown index="54" dependencies="20 21 22 26 27 28 29"/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 30 31 32"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 30 31 32"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 30 31 32"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 26 27 28 29"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 26 27 28 29"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 26 27 28 29"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 26 27 28 29"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 26 27 28 29"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 26 27 28 29"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 26 27 28 29"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
