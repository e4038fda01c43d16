<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="pid" guid="{2f474c33-fe41-5d4b-be6c-229b64330961}" description="PID cascade: position PID, desired angles, angle P, rate PID, with anti-windup (MODEL.md §7.1, thesis ch. 5 structure; our gains)" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="pid" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.s2/rad2"><BaseUnit kg="1" m="1" rad="-2"/></Unit>
    <Unit name="N.m.s2/rad2"><BaseUnit kg="1" m="2" rad="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="1/s3"><BaseUnit s="-3"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="m.s"><BaseUnit m="1" s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: always logged, even with debug logging off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logAll" description="Everything, including informational messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="trajectory" valueReference="0" description="Reference: 0 line, 1 helix, 2 spiral, 3 inclined eight, 4 square, 5 eight (MODEL.md §6)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="t_offset" valueReference="1" description="The trajectory is evaluated at t - t_offset" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="scale" valueReference="2" description="Position scale of the trajectory" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="m" valueReference="3" description="Design mass m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.486"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="g" valueReference="4" description="Gravity g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="9.806"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="Jx" valueReference="5" description="Design inertia J_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.0038278"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="Jy" valueReference="6" description="Design inertia J_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.0038288"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="Jz" valueReference="7" description="Design inertia J_z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.0076566"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="K_x" valueReference="8" description="Design translational drag K_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="0.0005567"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="K_y" valueReference="9" description="Design translational drag K_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="0.0005567"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="K_z" valueReference="10" description="Design translational drag K_z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="0.0006354"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="b" valueReference="11" description="Rotor thrust coefficient b of the vehicle&apos;s mixer (the motors&apos;)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="0.0" start="2.9842e-5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="d" valueReference="12" description="Rotor drag-torque coefficient d of the mixer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" start="3.232e-7"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="l" valueReference="13" description="Arm length l of the mixer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="w_min" valueReference="14" description="Smallest rotor speed (the motors&apos; limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="w_max" valueReference="15" description="Largest rotor speed (the motors&apos; limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="280.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="input_set" valueReference="16" description="Limits of the command: 0 = none (ideal actuators, the thesis&apos; chapter 3); 1 = the rotor set w_min^2 &lt;= M^-1 u &lt;= w_max^2 (prioritised allocation: roll/pitch, then thrust, then yaw); 2 = the wrench box, the rotor set&apos;s bounding box (the thesis&apos; formulation)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="h" valueReference="17" description="Control period; the communication step must equal it, but for the last step to the stop time (the controller advances over it) and a shorter step that ends on the sample grid or lasts under a millionth of h (the command is held, the controller&apos;s state does not move)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="delay" valueReference="18" description="One sample of computation delay: output at t_k the command computed at t_(k-1)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="tilt_max" valueReference="19" description="Largest tilt the position loop may ask for (the horizontal acceleration is scaled down beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="1.5707963267948966" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="v3_min" valueReference="20" description="Smallest vertical virtual acceleration (gravity included): never ask for an inverted attitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.9806"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="x" valueReference="21" description="Position x (inertial, plant output x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="y" valueReference="22" description="Position y" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="z" valueReference="23" description="Position z (up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="vx" valueReference="24" description="Velocity x (inertial)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="vy" valueReference="25" description="Velocity y" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="vz" valueReference="26" description="Velocity z" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="qw" valueReference="27" description="Attitude quaternion q0 (scalar)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="qx" valueReference="28" description="Attitude quaternion q1" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="qy" valueReference="29" description="Attitude quaternion q2" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="qz" valueReference="30" description="Attitude quaternion q3" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="phi" valueReference="31" description="Roll phi (Z-Y-X Euler)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="theta" valueReference="32" description="Pitch theta" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="psi" valueReference="33" description="Yaw psi" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="phi_dot" valueReference="34" description="Roll rate phi&apos;" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="theta_dot" valueReference="35" description="Pitch rate theta&apos;" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="psi_dot" valueReference="36" description="Yaw rate psi&apos;" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="p" valueReference="37" description="Body rate p" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="q" valueReference="38" description="Body rate q" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="r" valueReference="39" description="Body rate r" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="T" valueReference="40" description="Thrust command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="tau_x" valueReference="41" description="Roll torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="tau_y" valueReference="42" description="Pitch torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="tau_z" valueReference="43" description="Yaw torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="x_ref" valueReference="44" description="Reference position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="y_ref" valueReference="45" description="Reference position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="z_ref" valueReference="46" description="Reference position z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vx_ref" valueReference="47" description="Reference velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="vy_ref" valueReference="48" description="Reference velocity y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vz_ref" valueReference="49" description="Reference velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="ax_ref" valueReference="50" description="Reference acceleration x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="ay_ref" valueReference="51" description="Reference acceleration y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="az_ref" valueReference="52" description="Reference acceleration z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="psi_ref" valueReference="53" description="Reference heading psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="phi_d" valueReference="54" description="Desired roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="theta_d" valueReference="55" description="Desired pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="psi_d" valueReference="56" description="Desired yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="desired_heading_tilt" valueReference="57" description="Cascades: compute phi_d, theta_d for the desired heading psi_d (as the thesis writes it, MODEL.md §7.1) instead of the measured heading psi (default: the thrust then points where the position loop asks whatever the yaw error)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="rate_filter" valueReference="58" description="Time constant of the filtered backward difference giving the rates of phi_d, theta_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="desired_rates" valueReference="59" description="Use the filtered rates of phi_d, theta_d as rate references (else zero)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="T_max" valueReference="60" description="Largest thrust the controller commands (0 = no limit), altitude first: the horizontal acceleration gets what is left; below the rotors&apos; 9.36 N it leaves room for the torques" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="tau_max_xy" valueReference="61" description="Largest roll and pitch torque the controller commands (0 = no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="tau_max_z" valueReference="62" description="Largest yaw torque the controller commands (0 = no limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="kp_x" valueReference="63" description="Position P gain, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="11.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="kp_y" valueReference="64" description="Position P gain, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="11.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="kp_z" valueReference="65" description="Position P gain, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="17.75"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="ki_x" valueReference="66" description="Position I gain, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" min="0.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="ki_y" valueReference="67" description="Position I gain, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" min="0.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="ki_z" valueReference="68" description="Position I gain, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" min="0.0" start="13.1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="kd_x" valueReference="69" description="Position D gain (on the velocity error), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="kd_y" valueReference="70" description="Position D gain (on the velocity error), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="kd_z" valueReference="71" description="Position D gain (on the velocity error), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="7.5"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="ka_phi" valueReference="72" description="Angle P gain to the rate set-point, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="ka_theta" valueReference="73" description="Angle P gain to the rate set-point, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="ka_psi" valueReference="74" description="Angle P gain to the rate set-point, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="kr_phi" valueReference="75" description="Rate P gain, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="kr_theta" valueReference="76" description="Rate P gain, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="kr_psi" valueReference="77" description="Rate P gain, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="kri_phi" valueReference="78" description="Rate I gain, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="kri_theta" valueReference="79" description="Rate I gain, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="kri_psi" valueReference="80" description="Rate I gain, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="krd_phi" valueReference="81" description="Rate D gain, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="krd_theta" valueReference="82" description="Rate D gain, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="krd_psi" valueReference="83" description="Rate D gain, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="i_limit_x" valueReference="84" description="Anti-windup: largest integral term, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="i_limit_y" valueReference="85" description="Anti-windup: largest integral term, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="i_limit_z" valueReference="86" description="Anti-windup: largest integral term, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="i_limit_phi" valueReference="87" description="Anti-windup: largest integral term, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="i_limit_theta" valueReference="88" description="Anti-windup: largest integral term, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="i_limit_psi" valueReference="89" description="Anti-windup: largest integral term, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="i_x" valueReference="90" description="Integral of the error (position; the rate error for the angles), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m.s"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="i_y" valueReference="91" description="Integral of the error (position; the rate error for the angles), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m.s"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="i_z" valueReference="92" description="Integral of the error (position; the rate error for the angles), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m.s"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="i_phi" valueReference="93" description="Integral of the error (position; the rate error for the angles), roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="i_theta" valueReference="94" description="Integral of the error (position; the rate error for the angles), pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="i_psi" valueReference="95" description="Integral of the error (position; the rate error for the angles), yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="41" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="42" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="43" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="44" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="45" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="46" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="47" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="48" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="49" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="50" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="51" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="52" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="53" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="54" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="55" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="56" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="57" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="91" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="92" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="93" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="94" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="95" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="96" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
