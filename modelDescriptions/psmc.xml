<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="psmc" guid="{d9ad356f-9ad9-5850-85ef-956221f212ca}" description="Predictive sliding-mode control (MODEL.md §7.3): the NMPC engine with the sliding variables tracking the discrete reaching law, soft terminal sliding region" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="psmc" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="s2/m2"><BaseUnit m="-2" s="2"/></Unit>
    <Unit name="s2/rad2"><BaseUnit s="2" rad="-2"/></Unit>
    <Unit name="1/N2"><BaseUnit kg="-2" m="-2" s="4"/></Unit>
    <Unit name="1/(N.m)2"><BaseUnit kg="-2" m="-4" s="4"/></Unit>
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
    <ScalarVariable name="N" valueReference="57" description="Prediction horizon (stages of h)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="200" start="20"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="mode" valueReference="58" description="0 = real-time iteration (one QP per step), 1 = converged SQP" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="sqp_max_iter" valueReference="59" description="SQP iterations at most (mode 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="sqp_tol" valueReference="60" description="SQP stops when no input changes by more than this (N or N.m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1e-6"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="qp_max_iter" valueReference="61" description="QP solver iterations at most per QP" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="50"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="qp_time_limit" valueReference="62" description="Wall-time budget per QP, both solvers; 0 = none (the default). A QP that runs out of it ends almost solved or with qp_status 7; with a budget the results depend on the machine&apos;s speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="qp_tol" valueReference="63" description="QP solver tolerance (relative): primal and dual residuals; the complementarity to a 30th of it with the Riccati solver (not below 1e-8), with Clarabel the duality gap to it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="qp_solver" valueReference="64" description="QP solver: 0 = the stage-structured interior-point method with a Riccati recursion (ours), 1 = Clarabel (the reference)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="solve_time" valueReference="65" description="Wall time of the last solve (references, linearisation and all its QPs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="qp_time" valueReference="66" description="Of solve_time, the time inside the QP solver" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="qp_iterations" valueReference="67" description="QP solver iterations of the last solve" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="sqp_iterations" valueReference="68" description="QPs of the last solve" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="status" valueReference="69" description="0 solved, 1 reduced accuracy or SQP limit, 2 QP failed: shifted previous plan, 3 QP failed: hover" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="qp_status" valueReference="70" description="How the last QP ended: 0 solved, 1 almost solved, 2 iteration limit, 3 infeasible, 4 numerical error, 5 invalid data, 6 forced (tests), 7 time budget" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="cost" valueReference="71" description="QP objective of the last solve" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="failures" valueReference="72" description="Failed solves so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="qp_check_every" valueReference="73" description="Cross-check of our QP solver (qp_solver = 0) against Clarabel on every k-th solved step&apos;s QP: the statuses, and the whole plans at tight tolerances to 1e-6 relative; 0 = off (the default). A verification mode: each check costs tens of QP solves" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="qp_checks" valueReference="74" description="QPs cross-checked against Clarabel so far (qp_check_every)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="qp_check_disagreements" valueReference="75" description="Cross-checked QPs where the solvers disagree (one gives a solution and the other not, or the whole plans at tight tolerances differ by more than 1e-6 relative) and our plan is not within 1e-6 of the QP&apos;s verified solution" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="qp_check_overruled" valueReference="76" description="Cross-checked QPs where the solvers disagree but our plan is within 1e-6 of the QP&apos;s solution, verified as the KKT point of an active set (feasible, multipliers non-negative): Clarabel was off" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="qp_check_difference" valueReference="77" description="Whole-plan difference of the last cross-checked QP solved by both, relative to the larger of 1 and the plan&apos;s largest entry (0 before any)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="qp_check_largest" valueReference="78" description="Largest qp_check_difference so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="integrator" valueReference="79" description="Prediction: 0 = RK4, 1 = forward Euler" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="state_set" valueReference="80" description="Soft state set: 0 = |phi|, |theta| &lt;= 80 deg; 1 = eq. 3.46 (x, y in [-2, 2] m, phi in [-10, 10] deg, theta in [-15, 35] deg, psi in [-pi, pi])" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="slack_l1" valueReference="81" description="Linear penalty on the state-constraint slack" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="slack_l2" valueReference="82" description="Quadratic penalty on the state-constraint slack" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="10000.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="slack" valueReference="83" description="Largest state-constraint slack of the last solve" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="pred_x" valueReference="84" description="Predicted state one step ahead, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="pred_y" valueReference="85" description="Predicted state one step ahead, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="pred_z" valueReference="86" description="Predicted state one step ahead, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="pred_phi" valueReference="87" description="Predicted state one step ahead, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="pred_theta" valueReference="88" description="Predicted state one step ahead, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="pred_psi" valueReference="89" description="Predicted state one step ahead, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="lambda_x" valueReference="90" description="Surface slope lambda of s = e&apos; + lambda e (DSMC&apos;s, Table 4.1), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="71.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="lambda_y" valueReference="91" description="Surface slope lambda of s = e&apos; + lambda e (DSMC&apos;s, Table 4.1), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="71.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="lambda_z" valueReference="92" description="Surface slope lambda of s = e&apos; + lambda e (DSMC&apos;s, Table 4.1), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="18.5"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="lambda_phi" valueReference="93" description="Surface slope lambda of s = e&apos; + lambda e (DSMC&apos;s, Table 4.1), roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="lambda_theta" valueReference="94" description="Surface slope lambda of s = e&apos; + lambda e (DSMC&apos;s, Table 4.1), pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="lambda_psi" valueReference="95" description="Surface slope lambda of s = e&apos; + lambda e (DSMC&apos;s, Table 4.1), yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="25.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="sigma_x" valueReference="96" description="Reaching-law rate sigma (MODEL.md §7.3: 20 on every channel), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="sigma_y" valueReference="97" description="Reaching-law rate sigma (MODEL.md §7.3: 20 on every channel), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="sigma_z" valueReference="98" description="Reaching-law rate sigma (MODEL.md §7.3: 20 on every channel), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="sigma_phi" valueReference="99" description="Reaching-law rate sigma (MODEL.md §7.3: 20 on every channel), roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="sigma_theta" valueReference="100" description="Reaching-law rate sigma (MODEL.md §7.3: 20 on every channel), pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="sigma_psi" valueReference="101" description="Reaching-law rate sigma (MODEL.md §7.3: 20 on every channel), yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="mu_x" valueReference="102" description="Reaching-law gain mu (Table 4.1), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="7.9"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="mu_y" valueReference="103" description="Reaching-law gain mu (Table 4.1), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="7.9"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="mu_z" valueReference="104" description="Reaching-law gain mu (Table 4.1), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.9"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="mu_phi" valueReference="105" description="Reaching-law gain mu (Table 4.1), roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="1.9"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="mu_theta" valueReference="106" description="Reaching-law gain mu (Table 4.1), pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="1.9"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="mu_psi" valueReference="107" description="Reaching-law gain mu (Table 4.1), yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="6.9"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="w_x" valueReference="108" description="Cost weight Lambda on s_pred - s_ref (Table 4.1&apos;s PSMC &apos;lambda&apos; row), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="w_y" valueReference="109" description="Cost weight Lambda on s_pred - s_ref (Table 4.1&apos;s PSMC &apos;lambda&apos; row), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="w_z" valueReference="110" description="Cost weight Lambda on s_pred - s_ref (Table 4.1&apos;s PSMC &apos;lambda&apos; row), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" min="0.0" start="18.5"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="w_phi" valueReference="111" description="Cost weight Lambda on s_pred - s_ref (Table 4.1&apos;s PSMC &apos;lambda&apos; row), roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad2" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="w_theta" valueReference="112" description="Cost weight Lambda on s_pred - s_ref (Table 4.1&apos;s PSMC &apos;lambda&apos; row), pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad2" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="w_psi" valueReference="113" description="Cost weight Lambda on s_pred - s_ref (Table 4.1&apos;s PSMC &apos;lambda&apos; row), yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad2" min="0.0" start="11.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="terminal" valueReference="114" description="Terminal weight Eta = terminal Lambda" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="eta_pos" valueReference="115" description="Boundary layer eta of psign in the reaching law, position channels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="eta_att" valueReference="116" description="Boundary layer eta, attitude channels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="r_T" valueReference="117" description="Input weight R, thrust (Table 4.1, legible part)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/N2" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="r_tau_x" valueReference="118" description="Input weight R, tau_x, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/(N.m)2" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="r_tau_y" valueReference="119" description="Input weight R, tau_x, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/(N.m)2" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="r_tau_z" valueReference="120" description="Input weight R, tau_x, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/(N.m)2" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="s_x" valueReference="121" description="Sliding variable s = e&apos; + lambda e, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="s_y" valueReference="122" description="Sliding variable s = e&apos; + lambda e, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="s_z" valueReference="123" description="Sliding variable s = e&apos; + lambda e, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="s_phi" valueReference="124" description="Sliding variable s = e&apos; + lambda e, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="s_theta" valueReference="125" description="Sliding variable s = e&apos; + lambda e, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="s_psi" valueReference="126" description="Sliding variable s = e&apos; + lambda e, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="s_ref_x" valueReference="127" description="Reaching-law reference of s one step ahead, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="s_ref_y" valueReference="128" description="Reaching-law reference of s one step ahead, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="s_ref_z" valueReference="129" description="Reaching-law reference of s one step ahead, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="s_ref_phi" valueReference="130" description="Reaching-law reference of s one step ahead, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="s_ref_theta" valueReference="131" description="Reaching-law reference of s one step ahead, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="s_ref_psi" valueReference="132" description="Reaching-law reference of s one step ahead, yaw" causality="output" variability="continuous" initial="calculated">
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
      <Unknown index="66" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="67" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="68" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="69" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="70" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="71" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="72" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="73" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="75" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="76" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="77" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="78" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="79" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="84" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="85" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="86" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="87" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="88" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="89" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="90" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="122" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="123" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="124" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="125" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="126" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="127" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="128" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="129" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="130" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="131" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="132" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="133" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58 59 60 61 62 63 64 65 74 80 81 82 83 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
