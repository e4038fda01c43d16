<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="quadrotor" guid="{63b174c5-cb8b-5fa6-b6c9-ccf376f3d69b}" description="Quadrotor rigid-body plant (MODEL.md §3): full quaternion model or the thesis&apos; Euler model, RK4 or Crouch-Grossman sub-steps, wind and disturbance inputs" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="quadrotor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="N.s2/rad2"><BaseUnit kg="1" m="1" rad="-2"/></Unit>
    <Unit name="N.m.s2/rad2"><BaseUnit kg="1" m="2" rad="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: always logged, even with debug logging off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logAll" description="Everything, including informational messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="m" valueReference="0" description="Nominal mass m (MODEL.md §2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.486"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="g" valueReference="1" description="Gravitational acceleration g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.806"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="l" valueReference="2" description="Arm length l, centre of mass to rotor axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="b" valueReference="3" description="Rotor thrust coefficient b: thrust = b w^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="0.0" start="2.9842e-5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="d" valueReference="4" description="Rotor drag-torque coefficient d: torque = d w^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" start="3.232e-7"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="Jx" valueReference="5" description="Nominal principal inertia about body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.0038278"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="Jy" valueReference="6" description="Nominal principal inertia about body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.0038288"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="Jz" valueReference="7" description="Nominal principal inertia about body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.0076566"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="K_x" valueReference="8" description="Translational drag K_ft along inertial x (on velocity relative to the air)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="0.0005567"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="K_y" valueReference="9" description="Translational drag K_ft along inertial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="0.0005567"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="K_z" valueReference="10" description="Translational drag K_ft along inertial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="0.0006354"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="Krot_x" valueReference="11" description="Rotational aerodynamic damping K_rot about body x (full model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Krot_y" valueReference="12" description="Rotational aerodynamic damping K_rot about body y (full model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="Krot_z" valueReference="13" description="Rotational aerodynamic damping K_rot about body z (full model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="J_r" valueReference="14" description="Rotor inertia J_r of the gyroscopic torque (eq. 2.6); 0 disables it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="r_p" valueReference="15" description="Propeller radius r_p for the ground effect (eq. 2.5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.11"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ground_effect" valueReference="16" description="Thrust ground effect k_ge(z) = 1/(1-(r_p/(4z))^2), ratio clamped to 0.5" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ground_contact" valueReference="17" description="Inelastic, no-slip ground at z = 0: the vehicle cannot pass below it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="model" valueReference="18" description="Equations of motion: 0 = full rigid-body quaternion model (MODEL.md §3.1), 1 = thesis Euler model (MODEL.md §3.2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="input_mode" valueReference="19" description="0 = rotor speeds omega[1..4] through the mixer, 1 = direct wrench T, tau_x, tau_y, tau_z" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="integrator" valueReference="20" description="0 = RK4 with quaternion normalisation, 1 = third-order Crouch-Grossman (eq. 4.37, full model only)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="h_sub" valueReference="21" description="Internal integration sub-step; n = max(1, round(h/h_sub)) per communication step, at most 100000 (a longer communication step is refused with fmi2Error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="x0" valueReference="22" description="Initial position x (inertial)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="y0" valueReference="23" description="Initial position y (inertial)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="z0" valueReference="24" description="Initial position z (inertial, up)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="vx0" valueReference="25" description="Initial velocity x (inertial)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="vy0" valueReference="26" description="Initial velocity y (inertial)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="vz0" valueReference="27" description="Initial velocity z (inertial)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="phi0" valueReference="28" description="Initial roll angle (Z-Y-X Euler)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="theta0" valueReference="29" description="Initial pitch angle (Z-Y-X Euler)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="psi0" valueReference="30" description="Initial yaw angle (Z-Y-X Euler)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="p0" valueReference="31" description="Initial body rate about x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="q0" valueReference="32" description="Initial body rate about y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="r0" valueReference="33" description="Initial body rate about z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="omega[1]" valueReference="34" description="Speed of rotor 1 at (+l, 0, 0), clockwise seen from above (input_mode 0)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="omega[2]" valueReference="35" description="Speed of rotor 2 at (0, -l, 0), counter-clockwise (input_mode 0)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="omega[3]" valueReference="36" description="Speed of rotor 3 at (-l, 0, 0), clockwise (input_mode 0)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="omega[4]" valueReference="37" description="Speed of rotor 4 at (0, +l, 0), counter-clockwise (input_mode 0)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="T" valueReference="38" description="Total thrust command along body z (input_mode 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="tau_x" valueReference="39" description="Body torque about x (input_mode 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="tau_y" valueReference="40" description="Body torque about y (input_mode 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="tau_z" valueReference="41" description="Body torque about z (input_mode 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="wind_vx" valueReference="42" description="Air velocity x (inertial): drag acts on the velocity relative to it" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wind_vy" valueReference="43" description="Air velocity y (inertial)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="wind_vz" valueReference="44" description="Air velocity z (inertial)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wind_p" valueReference="45" description="Air angular rate about body x (acts through K_rot)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wind_q" valueReference="46" description="Air angular rate about body y (acts through K_rot)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="wind_r" valueReference="47" description="Air angular rate about body z (acts through K_rot)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="F_dist_x" valueReference="48" description="Disturbance force x (inertial)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="F_dist_y" valueReference="49" description="Disturbance force y (inertial)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="F_dist_z" valueReference="50" description="Disturbance force z (inertial)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="tau_dist_x" valueReference="51" description="Disturbance torque about body x (added after the rotor limits)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="tau_dist_y" valueReference="52" description="Disturbance torque about body y (added after the rotor limits)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="tau_dist_z" valueReference="53" description="Disturbance torque about body z (added after the rotor limits)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="T_bias" valueReference="54" description="Thrust bias along body z (added after the rotor limits)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="mass_scale" valueReference="55" description="Mass = m * mass_scale (payload, time-varying uncertainty); must be &gt; 0" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="inertia_scale" valueReference="56" description="Inertia = J * inertia_scale; must be &gt; 0" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="x" valueReference="57" description="Position x (inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="y" valueReference="58" description="Position y (inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="z" valueReference="59" description="Position z (inertial, up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="vx" valueReference="60" description="Velocity x (inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="vy" valueReference="61" description="Velocity y (inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="vz" valueReference="62" description="Velocity z (inertial)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="ax" valueReference="63" description="Acceleration x (inertial) under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="ay" valueReference="64" description="Acceleration y (inertial) under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="az" valueReference="65" description="Acceleration z (inertial) under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="qw" valueReference="66" description="Attitude quaternion, scalar part (body to inertial, Hamilton)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="qx" valueReference="67" description="Attitude quaternion, x part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="qy" valueReference="68" description="Attitude quaternion, y part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="qz" valueReference="69" description="Attitude quaternion, z part" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="phi" valueReference="70" description="Roll angle (Z-Y-X Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="theta" valueReference="71" description="Pitch angle (Z-Y-X Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="psi" valueReference="72" description="Yaw angle (Z-Y-X Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="phi_dot" valueReference="73" description="Roll rate (Euler; cos(theta) floored at 1e-9 at the singularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="theta_dot" valueReference="74" description="Pitch rate (Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="psi_dot" valueReference="75" description="Yaw rate (Euler; cos(theta) floored at 1e-9 at the singularity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="p" valueReference="76" description="Body rate about x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="q" valueReference="77" description="Body rate about y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="r" valueReference="78" description="Body rate about z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="T_applied" valueReference="79" description="Thrust acting on the body (mixer or wrench input, plus bias, times ground effect)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="tau_x_applied" valueReference="80" description="Torque about body x acting on the body (rotors plus disturbance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="tau_y_applied" valueReference="81" description="Torque about body y acting on the body (rotors plus disturbance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="tau_z_applied" valueReference="82" description="Torque about body z acting on the body (rotors plus disturbance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies="35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="65" dependencies="35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="66" dependencies="35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies="35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="81" dependencies="35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="82" dependencies="35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="83" dependencies="35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
