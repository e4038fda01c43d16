<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="dsmc" guid="{7b4e6113-6ab1-5c4a-9781-2ba9a66f4973}" description="Discrete sliding-mode cascade controller with reaching law (MODEL.md §7.1, thesis 4.2)" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="dsmc" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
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
    <ScalarVariable name="lambda_x" valueReference="63" description="DSMC surface slope lambda (Table 4.1), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="lambda_y" valueReference="64" description="DSMC surface slope lambda (Table 4.1), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="lambda_z" valueReference="65" description="DSMC surface slope lambda (Table 4.1), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="lambda_phi" valueReference="66" description="DSMC surface slope lambda (Table 4.1), roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="lambda_theta" valueReference="67" description="DSMC surface slope lambda (Table 4.1), pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="lambda_psi" valueReference="68" description="DSMC surface slope lambda (Table 4.1), yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="mu_x" valueReference="69" description="DSMC reaching gain mu, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="mu_y" valueReference="70" description="DSMC reaching gain mu, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="mu_z" valueReference="71" description="DSMC reaching gain mu, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="mu_phi" valueReference="72" description="DSMC reaching gain mu, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="mu_theta" valueReference="73" description="DSMC reaching gain mu, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="mu_psi" valueReference="74" description="DSMC reaching gain mu, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="sigma_x" valueReference="75" description="DSMC proportional reaching rate sigma, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="sigma_y" valueReference="76" description="DSMC proportional reaching rate sigma, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="sigma_z" valueReference="77" description="DSMC proportional reaching rate sigma, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="sigma_phi" valueReference="78" description="DSMC proportional reaching rate sigma, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="sigma_theta" valueReference="79" description="DSMC proportional reaching rate sigma, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="sigma_psi" valueReference="80" description="DSMC proportional reaching rate sigma, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="eta_pos" valueReference="81" description="Boundary layer eta of psign, position channels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="eta_att" valueReference="82" description="Boundary layer eta, attitude channels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="s_x" valueReference="83" description="Sliding variable s = e&apos; + lambda e, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="s_y" valueReference="84" description="Sliding variable s = e&apos; + lambda e, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="s_z" valueReference="85" description="Sliding variable s = e&apos; + lambda e, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="s_phi" valueReference="86" description="Sliding variable s = e&apos; + lambda e, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="s_theta" valueReference="87" description="Sliding variable s = e&apos; + lambda e, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="s_psi" valueReference="88" description="Sliding variable s = e&apos; + lambda e, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="band_x" valueReference="89" description="Quasi-sliding band h mu/(1 - h sigma), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="band_y" valueReference="90" description="Quasi-sliding band h mu/(1 - h sigma), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="band_z" valueReference="91" description="Quasi-sliding band h mu/(1 - h sigma), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="band_phi" valueReference="92" description="Quasi-sliding band h mu/(1 - h sigma), roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="band_theta" valueReference="93" description="Quasi-sliding band h mu/(1 - h sigma), pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="band_psi" valueReference="94" description="Quasi-sliding band h mu/(1 - h sigma), yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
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
      <Unknown index="84" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="85" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="86" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="87" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="88" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="89" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="90" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="91" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="92" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="93" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="94" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="95" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
