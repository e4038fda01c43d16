<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="estimator" guid="{b16b7c7e-245a-57ed-b102-f7af7702931b}" description="State estimator: an error-state EKF fusing the IMU with the pose sensor (position, velocity, attitude, rates, IMU biases), outputs named like the plant&apos;s state" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="estimator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m2/s3"><BaseUnit m="2" s="-3"/></Unit>
    <Unit name="m2/s5"><BaseUnit m="2" s="-5"/></Unit>
    <Unit name="rad2/s"><BaseUnit s="-1" rad="2"/></Unit>
    <Unit name="rad2/s3"><BaseUnit s="-3" rad="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m2/s2"><BaseUnit m="2" s="-2"/></Unit>
    <Unit name="rad2"><BaseUnit rad="2"/></Unit>
    <Unit name="m2/s4"><BaseUnit m="2" s="-4"/></Unit>
    <Unit name="rad2/s2"><BaseUnit s="-2" rad="2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: always logged, even with debug logging off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logAll" description="Everything, including informational messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="noise_scale" valueReference="0" description="Multiplies the pose noise the filter assumes (set it with the sensors&apos; noise_scale); the IMU figures are the filter&apos;s tuning and stay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="T" valueReference="1" description="Sample period: every communication step is T (a shorter last step to the stop time samples; a sliver or a step back onto the sample grid does not)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="acc_noise_psd" valueReference="2" description="Process noise of the velocity: accelerometer noise density squared as the filter assumes it (PX4 EKF2_ACC_NOISE 0.35 m/s2/sqrt(Hz), covering what the model leaves out)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" start="0.1225"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="acc_bias_walk_psd" valueReference="3" description="Process noise of the accelerometer bias, density squared (PX4 EKF2_ACC_B_NOISE 3e-3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s5" min="0.0" start="9e-6"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gyro_noise_psd" valueReference="4" description="Process noise of the attitude: gyroscope noise density squared as the filter assumes it (PX4 EKF2_GYR_NOISE 0.015)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad2/s" min="0.0" start="0.000225"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gyro_bias_walk_psd" valueReference="5" description="Process noise of the gyroscope bias, density squared (PX4 EKF2_GYR_B_NOISE 1e-3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad2/s3" min="0.0" start="1e-6"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="pose_position_noise" valueReference="6" description="Assumed pose position noise per axis, standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0005"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="pose_attitude_noise" valueReference="7" description="Assumed pose attitude noise per axis, standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.001745"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="initial_velocity_sd" valueReference="8" description="Initial velocity uncertainty, standard deviation per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="initial_acc_bias_sd" valueReference="9" description="Initial accelerometer bias uncertainty, standard deviation per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="initial_gyro_bias_sd" valueReference="10" description="Initial gyroscope bias uncertainty, standard deviation per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="max_rejections" valueReference="11" description="Pose measurements in a row the innovation test may reject before the filter fails" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="100"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="pose_latency" valueReference="12" description="Samples T the pose measurements are late (the sensors&apos; pose_latency): the filter fuses each at its time and propagates the estimate to now (at most 1000)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="acc_x" valueReference="13" description="Accelerometer: mean specific force x over the sample interval (body), the sensors&apos; acc_x" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="acc_y" valueReference="14" description="Accelerometer: mean specific force y (body)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="acc_z" valueReference="15" description="Accelerometer: mean specific force z (body; the start values are a vehicle at rest, level, at T = 0.01 s)" causality="input" variability="continuous">
      <Real unit="m/s2" start="9.806"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="gyro_x" valueReference="16" description="Gyroscope: body rate about x at the sample time" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="gyro_y" valueReference="17" description="Gyroscope: body rate about y" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="gyro_z" valueReference="18" description="Gyroscope: body rate about z" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="delta_angle_x" valueReference="19" description="Gyroscope: delta angle x over the sample interval (body axes of its start)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="delta_angle_y" valueReference="20" description="Gyroscope: delta angle y" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="delta_angle_z" valueReference="21" description="Gyroscope: delta angle z" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="delta_position_x" valueReference="22" description="Accelerometer: position increment x over the sample interval (body axes of its start)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="delta_position_y" valueReference="23" description="Accelerometer: position increment y" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="delta_position_z" valueReference="24" description="Accelerometer: position increment z" causality="input" variability="continuous">
      <Real unit="m" start="0.0004902999999999999"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="pos_x" valueReference="25" description="Pose sensor: position x" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="pos_y" valueReference="26" description="Pose sensor: position y" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="pos_z" valueReference="27" description="Pose sensor: position z" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="att_qw" valueReference="28" description="Pose sensor: attitude quaternion, scalar part" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="att_qx" valueReference="29" description="Pose sensor: attitude quaternion, x part" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="att_qy" valueReference="30" description="Pose sensor: attitude quaternion, y part" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="att_qz" valueReference="31" description="Pose sensor: attitude quaternion, z part" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="pose_count" valueReference="32" description="Pose sensor: measurements so far (a new one when it changes)" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="x" valueReference="33" description="Estimated position x (inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="y" valueReference="34" description="Estimated position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="z" valueReference="35" description="Estimated position z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="vx" valueReference="36" description="Estimated velocity x (inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="vy" valueReference="37" description="Estimated velocity y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="vz" valueReference="38" description="Estimated velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="qw" valueReference="39" description="Estimated attitude quaternion, scalar part (body to inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="qx" valueReference="40" description="Estimated attitude quaternion, x part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="qy" valueReference="41" description="Estimated attitude quaternion, y part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="qz" valueReference="42" description="Estimated attitude quaternion, z part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="phi" valueReference="43" description="Estimated roll (Z-Y-X Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="theta" valueReference="44" description="Estimated pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="psi" valueReference="45" description="Estimated yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="phi_dot" valueReference="46" description="Estimated roll rate (Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="theta_dot" valueReference="47" description="Estimated pitch rate (Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="psi_dot" valueReference="48" description="Estimated yaw rate (Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="p" valueReference="49" description="Estimated body rate about x (gyroscope less the estimated bias)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="q" valueReference="50" description="Estimated body rate about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="r" valueReference="51" description="Estimated body rate about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="acc_bias_x" valueReference="52" description="Estimated accelerometer bias x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="acc_bias_y" valueReference="53" description="Estimated accelerometer bias y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="acc_bias_z" valueReference="54" description="Estimated accelerometer bias z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="gyro_bias_x" valueReference="55" description="Estimated gyroscope bias x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="gyro_bias_y" valueReference="56" description="Estimated gyroscope bias y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="gyro_bias_z" valueReference="57" description="Estimated gyroscope bias z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="var_x" valueReference="58" description="Covariance of the position error x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="var_y" valueReference="59" description="Covariance of the position error y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="var_z" valueReference="60" description="Covariance of the position error z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="var_vx" valueReference="61" description="Covariance of the velocity error x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="var_vy" valueReference="62" description="Covariance of the velocity error y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="var_vz" valueReference="63" description="Covariance of the velocity error z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="var_att_x" valueReference="64" description="Covariance of the attitude error about body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad2"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="var_att_y" valueReference="65" description="Covariance of the attitude error about body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="var_att_z" valueReference="66" description="Covariance of the attitude error about body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="var_acc_bias_x" valueReference="67" description="Covariance of the accelerometer bias error x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s4"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="var_acc_bias_y" valueReference="68" description="Covariance of the accelerometer bias error y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s4"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="var_acc_bias_z" valueReference="69" description="Covariance of the accelerometer bias error z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s4"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="var_gyro_bias_x" valueReference="70" description="Covariance of the gyroscope bias error x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad2/s2"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="var_gyro_bias_y" valueReference="71" description="Covariance of the gyroscope bias error y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad2/s2"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="var_gyro_bias_z" valueReference="72" description="Covariance of the gyroscope bias error z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad2/s2"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="nis" valueReference="73" description="Normalised innovation squared of the last pose measurement (gate 22.46)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="status" valueReference="74" description="0: tracking; 1: the last pose measurement was rejected" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="35" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="36" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="37" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="38" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="39" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="40" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="41" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="42" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="43" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="44" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="45" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="46" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="47" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="48" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="49" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="50" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="51" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="52" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="53" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="54" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="55" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="56" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="57" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="58" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="59" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="60" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="61" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="62" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="63" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="64" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="65" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="66" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="67" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="68" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="69" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="70" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="71" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="72" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="73" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="74" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="75" dependencies="14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
