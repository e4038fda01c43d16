<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="signal" guid="{33872fa6-5dd0-5af9-8f35-9f4ea82fb3f4}" description="A signal of time (a sum of windowed levels and sines) for an input a master would otherwise drive itself" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="signal" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: always logged, even with debug logging off"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logAll" description="Everything, including informational messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="offset[1]" valueReference="0" description="Term 1: level inside the window (offset of the sine)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="amplitude[1]" valueReference="1" description="Term 1: amplitude of the sine (0: a level)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="omega[1]" valueReference="2" description="Term 1: angular frequency of the sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="phase[1]" valueReference="3" description="Term 1: phase of the sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="start[1]" valueReference="4" description="Term 1: start of the window (-1e300: always)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-1e300"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="end[1]" valueReference="5" description="Term 1: end of the window, exclusive (1e300: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1e300"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="outside[1]" valueReference="6" description="Term 1: value outside the window" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="offset[2]" valueReference="7" description="Term 2: level inside the window (offset of the sine)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="amplitude[2]" valueReference="8" description="Term 2: amplitude of the sine (0: a level)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="omega[2]" valueReference="9" description="Term 2: angular frequency of the sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="phase[2]" valueReference="10" description="Term 2: phase of the sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="start[2]" valueReference="11" description="Term 2: start of the window (-1e300: always)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-1e300"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="end[2]" valueReference="12" description="Term 2: end of the window, exclusive (1e300: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1e300"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="outside[2]" valueReference="13" description="Term 2: value outside the window" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="offset[3]" valueReference="14" description="Term 3: level inside the window (offset of the sine)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="amplitude[3]" valueReference="15" description="Term 3: amplitude of the sine (0: a level)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="omega[3]" valueReference="16" description="Term 3: angular frequency of the sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="phase[3]" valueReference="17" description="Term 3: phase of the sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="start[3]" valueReference="18" description="Term 3: start of the window (-1e300: always)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-1e300"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="end[3]" valueReference="19" description="Term 3: end of the window, exclusive (1e300: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1e300"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="outside[3]" valueReference="20" description="Term 3: value outside the window" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="offset[4]" valueReference="21" description="Term 4: level inside the window (offset of the sine)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="amplitude[4]" valueReference="22" description="Term 4: amplitude of the sine (0: a level)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="omega[4]" valueReference="23" description="Term 4: angular frequency of the sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="phase[4]" valueReference="24" description="Term 4: phase of the sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="start[4]" valueReference="25" description="Term 4: start of the window (-1e300: always)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-1e300"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="end[4]" valueReference="26" description="Term 4: end of the window, exclusive (1e300: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1e300"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="outside[4]" valueReference="27" description="Term 4: value outside the window" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="y" valueReference="28" description="The signal: the sum of the terms at the instance&apos;s time; no unit of its own (it has the unit of the input it drives, as offset, amplitude and outside do)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="29" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
