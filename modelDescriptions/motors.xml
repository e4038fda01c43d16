<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="motors" guid="{d6fff624-51e9-581a-9fa1-ce658a367e00}" description="Quadrotor motors (MODEL.md §4): inverse-mixer allocation, rotor-speed saturation with flags (or prioritised allocation), exact first-order lag, wrench/speed/PWM inputs, ideal-actuator option" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="motors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.s2/rad2"><BaseUnit kg="1" m="1" rad="-2"/></Unit>
    <Unit name="N.m.s2/rad2"><BaseUnit kg="1" m="2" rad="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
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
    <ScalarVariable name="b" valueReference="0" description="Rotor thrust coefficient b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="0.0" start="2.9842e-5"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="d" valueReference="1" description="Rotor drag-torque coefficient d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" start="3.232e-7"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="l" valueReference="2" description="Arm length l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="w_min" valueReference="3" description="Minimum rotor speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="w_max" valueReference="4" description="Maximum rotor speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="280.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="T_m" valueReference="5" description="Motor time constant of w/w_cmd = 1/(T_m s + 1); 0 = ideal (instantaneous) motors" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="input_mode" valueReference="6" description="0 = wrench T, tau_x, tau_y, tau_z through the allocation; 1 = rotor-speed commands omega_cmd[i]; 2 = PWM duty pwm[i]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="ideal" valueReference="7" description="Ideal actuator: pass the wrench through without limits or lag (input_mode 0 only)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="attitude_priority" valueReference="8" description="When saturating, allocate by priority (roll/pitch, then thrust, then yaw: the controllers&apos; rule) instead of clipping each rotor" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="K_pwm" valueReference="9" description="Steady-state rotor speed at full PWM duty (eq. 2.35)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="280.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="init_at_command" valueReference="10" description="Start the rotors at the steady state of the initial command (else at omega_init)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="omega_init" valueReference="11" description="Initial rotor speed when init_at_command is false" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="T" valueReference="12" description="Commanded total thrust (input_mode 0)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="tau_x" valueReference="13" description="Commanded body torque about x (input_mode 0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="tau_y" valueReference="14" description="Commanded body torque about y (input_mode 0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="tau_z" valueReference="15" description="Commanded body torque about z (input_mode 0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="omega_cmd[1]" valueReference="16" description="Rotor 1 speed command (input_mode 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="omega_cmd[2]" valueReference="17" description="Rotor 2 speed command (input_mode 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="omega_cmd[3]" valueReference="18" description="Rotor 3 speed command (input_mode 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="omega_cmd[4]" valueReference="19" description="Rotor 4 speed command (input_mode 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="pwm[1]" valueReference="20" description="Rotor 1 PWM duty u_PWM = (P - P_min)/(P_max - P_min), clamped to [0, 1] (input_mode 2)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="pwm[2]" valueReference="21" description="Rotor 2 PWM duty (input_mode 2)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="pwm[3]" valueReference="22" description="Rotor 3 PWM duty (input_mode 2)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="pwm[4]" valueReference="23" description="Rotor 4 PWM duty (input_mode 2)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="omega[1]" valueReference="24" description="Rotor 1 speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="omega[2]" valueReference="25" description="Rotor 2 speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="omega[3]" valueReference="26" description="Rotor 3 speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="omega[4]" valueReference="27" description="Rotor 4 speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="T_real" valueReference="28" description="Thrust the rotors produce (mixer of the rotor speeds; the command itself when ideal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="tau_x_real" valueReference="29" description="Roll torque the rotors produce" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="tau_y_real" valueReference="30" description="Pitch torque the rotors produce" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tau_z_real" valueReference="31" description="Yaw torque the rotors produce" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="sat[1]" valueReference="32" description="Rotor 1 command outside [w_min, w_max] (beyond a relative 1e-9 of w_max^2, the mixer&apos;s rounding)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="sat[2]" valueReference="33" description="Rotor 2 command outside [w_min, w_max]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="sat[3]" valueReference="34" description="Rotor 3 command outside [w_min, w_max]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="sat[4]" valueReference="35" description="Rotor 4 command outside [w_min, w_max]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="saturated" valueReference="36" description="Any rotor command outside its limits" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="26" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="27" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="28" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="29" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="30" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="31" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="32" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="33" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="34" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="35" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="36" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="37" dependencies="13 14 15 16 17 18 19 20 21 22 23 24"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
