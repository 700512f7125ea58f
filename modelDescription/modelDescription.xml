<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0" modelName="Helicopter" guid="{cea3d392-1883-1805-1237-23c6c7a10a2d}" description="Yamaha R-50 small-scale helicopter: 13-state linear model (Dharmayanda et al., Mettler&apos;s identified structure) with an LQR controller" author="heli-fmu" version="0.1.0" license="MIT" generationTool="heli-fmu build.rs" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Helicopter" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="Helicopter" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="ft/s">
      <BaseUnit m="1" s="-1" factor="0.3048"/>
    </Unit>
    <Unit name="ft/s2">
      <BaseUnit m="1" s="-2" factor="0.3048"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s2/ft2">
      <BaseUnit m="-2" s="2" factor="10.763910416709722"/>
    </Unit>
    <Unit name="1/rad2">
      <BaseUnit rad="-2"/>
    </Unit>
    <Unit name="s2/rad2">
      <BaseUnit s="2" rad="-2"/>
    </Unit>
    <Unit name="rad.s/ft">
      <BaseUnit m="-1" s="1" rad="1" factor="3.280839895013123"/>
    </Unit>
    <Unit name="rad/rad">
      <BaseUnit/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="FlightCondition" description="Column of the paper&apos;s Table 3 that builds the plant">
      <Enumeration>
        <Item name="axial" value="1" description="Hover and vertical (axial) flight"/>
        <Item name="forward" value="2" description="Forward flight"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ModelVariant" description="Reading of the paper&apos;s eq. (11) that builds A and B">
      <Enumeration>
        <Item name="paper" value="1" description="The matrix the paper analysed (reproduces Table 2)"/>
        <Item name="physical" value="2" description="Dimensionally consistent: rotor and bar rows divided by their time constants, trim coupling included"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TrackingLaw" description="How the controller follows the reference inputs">
      <Enumeration>
        <Item name="feedforward" value="1" description="Exact steady-state tracking of u, v, w and r"/>
        <Item name="state_error" value="2" description="The paper&apos;s delta = -K (x - x_ref)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ControllerType" description="How the LQR controller is realised">
      <Enumeration>
        <Item name="continuous" value="1" description="The paper&apos;s continuous-time LQR, acting continuously (not sampled)"/>
        <Item name="digital" value="2" description="Sampled-data LQR designed for sample_period, with delay and actuator limits"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="WeightSet" description="Where the LQR weights come from">
      <Enumeration>
        <Item name="custom" value="1" description="The Q[i], R[j] parameters (start values: the paper&apos;s weights)"/>
        <Item name="bryson" value="2" description="Bryson&apos;s rule: Q_ii = 1/x_max_i^2, R_jj = 1/delta_max_j^2"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialization, parameter changes, resets and termination"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logStatusPending" description="Calls that return fmi2Pending"/>
    <Category name="logAll" description="Every category above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="flight_condition" valueReference="1" description="Flight condition (Table 3 column): 1 axial, 2 forward" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlightCondition" start="2"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="model_variant" valueReference="2" description="Plant matrices (reading of eq. 11): 1 paper, 2 physical" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ModelVariant" start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tracking" valueReference="3" description="Tracking law: 1 feedforward, 2 state_error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="controller_enabled" valueReference="4" description="LQR controller on; false: open loop, delta = pilot inputs" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="controller_type" valueReference="5" description="Controller realisation (continuous: acting continuously; digital: sampled at sample_period, with control_delay and actuator limits): 1 continuous, 2 digital" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControllerType" start="1"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="sample_period" valueReference="6" description="Sample period Ts of the digital controller (&gt; 0, &lt;= 1 s): it samples at t0 + k Ts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="control_delay" valueReference="7" description="Computation delay of the digital controller, in samples: 0 = the control computed from the measurement at t_k acts from t_k; 1 = it acts from t_(k+1) to t_(k+2), as on a flight computer" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="actuator_limits" valueReference="8" description="Digital controller: the applied controls saturate at +-delta_max. Not applied by the continuous controller (a saturated continuous loop cannot be stepped exactly)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="delta_max[1]" valueReference="9" description="Actuator travel of lateral cyclic pitch (+- about trim, &gt; 0): the saturation of the digital controller and Bryson&apos;s R; default: estimated R-50 servo travel (docs/CONTROLLER.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="delta_max[2]" valueReference="10" description="Actuator travel of longitudinal cyclic pitch (+- about trim, &gt; 0): the saturation of the digital controller and Bryson&apos;s R; default: estimated R-50 servo travel (docs/CONTROLLER.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="delta_max[3]" valueReference="11" description="Actuator travel of pedal (tail-rotor collective pitch) (+- about trim, &gt; 0): the saturation of the digital controller and Bryson&apos;s R; default: estimated R-50 servo travel (docs/CONTROLLER.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.25"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="delta_max[4]" valueReference="12" description="Actuator travel of main-rotor collective pitch (+- about trim, &gt; 0): the saturation of the digital controller and Bryson&apos;s R; default: estimated R-50 servo travel (docs/CONTROLLER.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="weights" valueReference="13" description="LQR weights of the design (bryson: Q_ii = 1/x_max_i^2, R_jj = 1/delta_max_j^2; default custom: the paper&apos;s Q and R of Section 4): 1 custom, 2 bryson" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="WeightSet" start="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="Q[1]" valueReference="14" description="LQR state weight Q[1,1] on u (in 1/(ft/s)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/ft2" min="0.0" start="900000000.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="Q[2]" valueReference="15" description="LQR state weight Q[2,2] on v (in 1/(ft/s)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/ft2" min="0.0" start="40000.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="Q[3]" valueReference="16" description="LQR state weight Q[3,3] on p (in 1/(rad/s)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad2" min="0.0" start="90000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="Q[4]" valueReference="17" description="LQR state weight Q[4,4] on q (in 1/(rad/s)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad2" min="0.0" start="2800000000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="Q[5]" valueReference="18" description="LQR state weight Q[5,5] on phi (in 1/(rad)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0.0" start="90000000.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="Q[6]" valueReference="19" description="LQR state weight Q[6,6] on theta (in 1/(rad)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="Q[7]" valueReference="20" description="LQR state weight Q[7,7] on a (in 1/(rad)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="Q[8]" valueReference="21" description="LQR state weight Q[8,8] on b (in 1/(rad)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0.0" start="100000000.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="Q[9]" valueReference="22" description="LQR state weight Q[9,9] on w (in 1/(ft/s)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/ft2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="Q[10]" valueReference="23" description="LQR state weight Q[10,10] on r (in 1/(rad/s)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="Q[11]" valueReference="24" description="LQR state weight Q[11,11] on r_fb (in 1/(rad/s)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="Q[12]" valueReference="25" description="LQR state weight Q[12,12] on c (in 1/(rad)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="Q[13]" valueReference="26" description="LQR state weight Q[13,13] on d (in 1/(rad)^2; weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="R[1]" valueReference="27" description="LQR input weight R[1,1] on lat (in 1/(rad)^2, &gt; 0; weights = custom; default: R = I as in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" start="1.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="R[2]" valueReference="28" description="LQR input weight R[2,2] on lon (in 1/(rad)^2, &gt; 0; weights = custom; default: R = I as in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" start="1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="R[3]" valueReference="29" description="LQR input weight R[3,3] on ped (in 1/(rad)^2, &gt; 0; weights = custom; default: R = I as in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" start="1.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="R[4]" valueReference="30" description="LQR input weight R[4,4] on col (in 1/(rad)^2, &gt; 0; weights = custom; default: R = I as in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" start="1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="x_max[1]" valueReference="31" description="Allowable deviation of u for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ft/s" start="8.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="x_max[2]" valueReference="32" description="Allowable deviation of v for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ft/s" start="8.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="x_max[3]" valueReference="33" description="Allowable deviation of p for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="x_max[4]" valueReference="34" description="Allowable deviation of q for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="x_max[5]" valueReference="35" description="Allowable deviation of phi for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.25"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="x_max[6]" valueReference="36" description="Allowable deviation of theta for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.25"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="x_max[7]" valueReference="37" description="Allowable deviation of a for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="x_max[8]" valueReference="38" description="Allowable deviation of b for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="x_max[9]" valueReference="39" description="Allowable deviation of w for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ft/s" start="5.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="x_max[10]" valueReference="40" description="Allowable deviation of r for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.5"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="x_max[11]" valueReference="41" description="Allowable deviation of r_fb for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.5"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="x_max[12]" valueReference="42" description="Allowable deviation of c for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="x_max[13]" valueReference="43" description="Allowable deviation of d for Bryson&apos;s rule (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="noise_seed" valueReference="44" description="Seed of the measurement-noise generator (same seed, same noise)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="noise_std[1]" valueReference="45" description="Standard deviation of the measurement noise on u (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ft/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="noise_std[2]" valueReference="46" description="Standard deviation of the measurement noise on v (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ft/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="noise_std[3]" valueReference="47" description="Standard deviation of the measurement noise on p (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="noise_std[4]" valueReference="48" description="Standard deviation of the measurement noise on q (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="noise_std[5]" valueReference="49" description="Standard deviation of the measurement noise on phi (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="noise_std[6]" valueReference="50" description="Standard deviation of the measurement noise on theta (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="noise_std[7]" valueReference="51" description="Standard deviation of the measurement noise on a (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="noise_std[8]" valueReference="52" description="Standard deviation of the measurement noise on b (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="noise_std[9]" valueReference="53" description="Standard deviation of the measurement noise on w (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ft/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="noise_std[10]" valueReference="54" description="Standard deviation of the measurement noise on r (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="noise_std[11]" valueReference="55" description="Standard deviation of the measurement noise on r_fb (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="noise_std[12]" valueReference="56" description="Standard deviation of the measurement noise on c (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="noise_std[13]" valueReference="57" description="Standard deviation of the measurement noise on d (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="noise_period" valueReference="58" description="Sample-and-hold period of the measurement noise (&gt;= 1e-6 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.01"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="scale_tauf" valueReference="59" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s tauf (Main-rotor flapping time constant (s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="scale_taus" valueReference="60" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s taus (Stabilizer-bar time constant (s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="scale_Xu" valueReference="61" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Xu (Speed damping in x (1/s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="scale_Xa" valueReference="62" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Xa (Rotor force derivative in x (ft/s^2/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="scale_Xr" valueReference="63" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Xr (Trim-velocity coupling of r into u&apos; (ft/s/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="scale_Yv" valueReference="64" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Yv (Speed damping in y (1/s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="scale_Yb" valueReference="65" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Yb (Rotor force derivative in y (ft/s^2/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="scale_Yr" valueReference="66" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Yr (Trim-velocity coupling of r into v&apos; (ft/s/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="scale_Lu" valueReference="67" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Lu (Roll moment from u (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="scale_Lv" valueReference="68" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Lv (Roll moment from v (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="scale_Lw" valueReference="69" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Lw (Roll moment from w (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="scale_Lb" valueReference="70" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Lb (Flapping spring derivative, roll (1/s^2)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="scale_Mu" valueReference="71" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Mu (Pitch moment from u (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="scale_Mv" valueReference="72" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Mv (Pitch moment from v (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="scale_Mw" valueReference="73" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Mw (Pitch moment from w (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="scale_Ma" valueReference="74" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Ma (Flapping spring derivative, pitch (1/s^2)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="scale_Ba" valueReference="75" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Ba (Rotor cross coupling of a into b) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="scale_Bd" valueReference="76" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Bd (Stabilizer-bar input to lateral flapping) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="scale_Ab" valueReference="77" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Ab (Rotor cross coupling of b into a) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="scale_Ac" valueReference="78" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Ac (Stabilizer-bar input to longitudinal flapping) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="scale_Zb" valueReference="79" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Zb (Rotor force derivative in z from b (ft/s^2/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="scale_Za" valueReference="80" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Za (Rotor force derivative in z from a (ft/s^2/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="scale_Zw" valueReference="81" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Zw (Heave damping (1/s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="scale_Zr" valueReference="82" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Zr (Heave from yaw rate (ft/s/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="scale_Zp" valueReference="83" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Zp (Trim-velocity coupling of p into w&apos; (ft/s/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="scale_Zq" valueReference="84" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Zq (Trim-velocity coupling of q into w&apos; (ft/s/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="scale_Np" valueReference="85" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Np (Yaw moment from roll rate (1/s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="scale_Nv" valueReference="86" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Nv (Yaw moment from v (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="scale_Nw" valueReference="87" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Nw (Yaw moment from w (rad/s/ft)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="scale_Nr" valueReference="88" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Nr (Yaw damping (1/s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="scale_Nrfb" valueReference="89" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Nrfb (Yaw moment from the gyro filter state (1/s^2)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="scale_Kr" valueReference="90" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Kr (Gyro filter gain) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="scale_Krfb" valueReference="91" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Krfb (Gyro filter pole (1/s)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="scale_Blat" valueReference="92" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Blat (Lateral cyclic to lateral flapping) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="scale_Blon" valueReference="93" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Blon (Longitudinal cyclic to lateral flapping) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="scale_Alat" valueReference="94" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Alat (Lateral cyclic to longitudinal flapping) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="scale_Alon" valueReference="95" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Alon (Longitudinal cyclic to longitudinal flapping) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="scale_Zcol" valueReference="96" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Zcol (Collective to heave (ft/s^2/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="scale_Mcol" valueReference="97" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Mcol (Collective to pitch moment (1/s^2)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="scale_Ncol" valueReference="98" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Ncol (Collective to yaw moment (1/s^2)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="scale_Nped" valueReference="99" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Nped (Pedal to yaw moment (1/s^2)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="scale_Dlat" valueReference="100" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Dlat (Lateral cyclic to lateral stabilizer bar) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="scale_Clon" valueReference="101" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Clon (Longitudinal cyclic to longitudinal stabilizer bar) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="scale_Yped" valueReference="102" description="Uncertainty scale of the flown plant: multiplies Table 3&apos;s Yped (Pedal to side force (ft/s^2/rad)) before eq. (11) builds A and B (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus; the controller&apos;s design does not see it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="design_scale_tauf" valueReference="103" description="Uncertainty scale of the design model: multiplies Table 3&apos;s tauf (Main-rotor flapping time constant (s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="design_scale_taus" valueReference="104" description="Uncertainty scale of the design model: multiplies Table 3&apos;s taus (Stabilizer-bar time constant (s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="design_scale_Xu" valueReference="105" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Xu (Speed damping in x (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="design_scale_Xa" valueReference="106" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Xa (Rotor force derivative in x (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="design_scale_Xr" valueReference="107" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Xr (Trim-velocity coupling of r into u&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="design_scale_Yv" valueReference="108" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yv (Speed damping in y (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="design_scale_Yb" valueReference="109" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yb (Rotor force derivative in y (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="design_scale_Yr" valueReference="110" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yr (Trim-velocity coupling of r into v&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="design_scale_Lu" valueReference="111" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lu (Roll moment from u (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="design_scale_Lv" valueReference="112" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lv (Roll moment from v (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="design_scale_Lw" valueReference="113" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lw (Roll moment from w (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="design_scale_Lb" valueReference="114" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lb (Flapping spring derivative, roll (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="design_scale_Mu" valueReference="115" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mu (Pitch moment from u (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="design_scale_Mv" valueReference="116" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mv (Pitch moment from v (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="design_scale_Mw" valueReference="117" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mw (Pitch moment from w (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="design_scale_Ma" valueReference="118" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ma (Flapping spring derivative, pitch (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="design_scale_Ba" valueReference="119" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ba (Rotor cross coupling of a into b) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="design_scale_Bd" valueReference="120" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Bd (Stabilizer-bar input to lateral flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="design_scale_Ab" valueReference="121" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ab (Rotor cross coupling of b into a) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="design_scale_Ac" valueReference="122" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ac (Stabilizer-bar input to longitudinal flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="design_scale_Zb" valueReference="123" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zb (Rotor force derivative in z from b (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="design_scale_Za" valueReference="124" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Za (Rotor force derivative in z from a (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="design_scale_Zw" valueReference="125" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zw (Heave damping (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="design_scale_Zr" valueReference="126" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zr (Heave from yaw rate (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="design_scale_Zp" valueReference="127" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zp (Trim-velocity coupling of p into w&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="design_scale_Zq" valueReference="128" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zq (Trim-velocity coupling of q into w&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="design_scale_Np" valueReference="129" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Np (Yaw moment from roll rate (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="design_scale_Nv" valueReference="130" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nv (Yaw moment from v (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="design_scale_Nw" valueReference="131" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nw (Yaw moment from w (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="design_scale_Nr" valueReference="132" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nr (Yaw damping (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="design_scale_Nrfb" valueReference="133" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nrfb (Yaw moment from the gyro filter state (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="design_scale_Kr" valueReference="134" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Kr (Gyro filter gain) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="design_scale_Krfb" valueReference="135" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Krfb (Gyro filter pole (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="design_scale_Blat" valueReference="136" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Blat (Lateral cyclic to lateral flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="design_scale_Blon" valueReference="137" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Blon (Longitudinal cyclic to lateral flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="design_scale_Alat" valueReference="138" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Alat (Lateral cyclic to longitudinal flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="design_scale_Alon" valueReference="139" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Alon (Longitudinal cyclic to longitudinal flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="design_scale_Zcol" valueReference="140" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zcol (Collective to heave (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="design_scale_Mcol" valueReference="141" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mcol (Collective to pitch moment (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="design_scale_Ncol" valueReference="142" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ncol (Collective to yaw moment (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="design_scale_Nped" valueReference="143" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nped (Pedal to yaw moment (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="design_scale_Dlat" valueReference="144" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Dlat (Lateral cyclic to lateral stabilizer bar) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="design_scale_Clon" valueReference="145" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Clon (Longitudinal cyclic to longitudinal stabilizer bar) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="design_scale_Yped" valueReference="146" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yped (Pedal to side force (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="u_ref" valueReference="147" description="Commanded forward velocity u" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="v_ref" valueReference="148" description="Commanded lateral velocity v" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="w_ref" valueReference="149" description="Commanded vertical velocity w (positive down: climb is negative)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="r_ref" valueReference="150" description="Commanded yaw rate r" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="phi_ref" valueReference="151" description="Commanded roll angle phi (state_error law only)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="theta_ref" valueReference="152" description="Commanded pitch angle theta (state_error law only)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="pilot_lat" valueReference="153" description="Pilot lateral cyclic pitch, added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="pilot_lon" valueReference="154" description="Pilot longitudinal cyclic pitch, added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="pilot_ped" valueReference="155" description="Pilot pedal (tail-rotor collective pitch), added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="pilot_col" valueReference="156" description="Pilot main-rotor collective pitch, added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="u_gust" valueReference="157" description="Gust velocity along body x (the air&apos;s velocity, subtracted from u by the aerodynamics) (held over each step; a controller does not see it)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="v_gust" valueReference="158" description="Gust velocity along body y (the air&apos;s velocity, subtracted from v by the aerodynamics) (held over each step; a controller does not see it)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="w_gust" valueReference="159" description="Gust velocity along body z, positive down (subtracted from w by the aerodynamics) (held over each step; a controller does not see it)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="u" valueReference="160" description="Forward (body x) velocity perturbation (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="ft/s" nominal="8.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="v" valueReference="161" description="Lateral (body y) velocity perturbation (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="ft/s" nominal="8.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="p" valueReference="162" description="Roll rate (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="q" valueReference="163" description="Pitch rate (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="phi" valueReference="164" description="Roll angle (Euler) (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" nominal="0.25" start="0.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="theta" valueReference="165" description="Pitch angle (Euler) (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" nominal="0.25" start="0.0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="a" valueReference="166" description="Longitudinal main-rotor flapping angle (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" nominal="0.1" start="0.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="b" valueReference="167" description="Lateral main-rotor flapping angle (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" nominal="0.1" start="0.0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="w" valueReference="168" description="Vertical (body z, positive down) velocity perturbation (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="ft/s" nominal="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="r" valueReference="169" description="Yaw rate (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" nominal="0.5" start="0.0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="r_fb" valueReference="170" description="Yaw-rate gyro low-pass filter state (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" nominal="0.5" start="0.0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="c" valueReference="171" description="Longitudinal stabilizer-bar flapping angle (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" nominal="0.2" start="0.0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="d" valueReference="172" description="Lateral stabilizer-bar flapping angle (its start value is the initial state, settable until initialization ends; 0: trim)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" nominal="0.2" start="0.0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="delta_lat" valueReference="173" description="Applied lateral cyclic pitch (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="delta_lon" valueReference="174" description="Applied longitudinal cyclic pitch (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="delta_ped" valueReference="175" description="Applied pedal (tail-rotor collective pitch) (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="delta_col" valueReference="176" description="Applied main-rotor collective pitch (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="saturated_channels" valueReference="177" description="How many control channels are at their actuator limit (digital controller with actuator_limits; else 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="K[1,1]" valueReference="178" description="Continuous LQR gain from state u to control lat in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="K[1,2]" valueReference="179" description="Continuous LQR gain from state v to control lat in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="K[1,3]" valueReference="180" description="Continuous LQR gain from state p to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="K[1,4]" valueReference="181" description="Continuous LQR gain from state q to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="K[1,5]" valueReference="182" description="Continuous LQR gain from state phi to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="K[1,6]" valueReference="183" description="Continuous LQR gain from state theta to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="K[1,7]" valueReference="184" description="Continuous LQR gain from state a to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="K[1,8]" valueReference="185" description="Continuous LQR gain from state b to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="K[1,9]" valueReference="186" description="Continuous LQR gain from state w to control lat in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="K[1,10]" valueReference="187" description="Continuous LQR gain from state r to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="K[1,11]" valueReference="188" description="Continuous LQR gain from state r_fb to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="K[1,12]" valueReference="189" description="Continuous LQR gain from state c to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="K[1,13]" valueReference="190" description="Continuous LQR gain from state d to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="K[2,1]" valueReference="191" description="Continuous LQR gain from state u to control lon in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="K[2,2]" valueReference="192" description="Continuous LQR gain from state v to control lon in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="K[2,3]" valueReference="193" description="Continuous LQR gain from state p to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="K[2,4]" valueReference="194" description="Continuous LQR gain from state q to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="K[2,5]" valueReference="195" description="Continuous LQR gain from state phi to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="K[2,6]" valueReference="196" description="Continuous LQR gain from state theta to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="K[2,7]" valueReference="197" description="Continuous LQR gain from state a to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="K[2,8]" valueReference="198" description="Continuous LQR gain from state b to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="K[2,9]" valueReference="199" description="Continuous LQR gain from state w to control lon in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="K[2,10]" valueReference="200" description="Continuous LQR gain from state r to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="K[2,11]" valueReference="201" description="Continuous LQR gain from state r_fb to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="K[2,12]" valueReference="202" description="Continuous LQR gain from state c to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="K[2,13]" valueReference="203" description="Continuous LQR gain from state d to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="K[3,1]" valueReference="204" description="Continuous LQR gain from state u to control ped in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="K[3,2]" valueReference="205" description="Continuous LQR gain from state v to control ped in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="K[3,3]" valueReference="206" description="Continuous LQR gain from state p to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="K[3,4]" valueReference="207" description="Continuous LQR gain from state q to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="K[3,5]" valueReference="208" description="Continuous LQR gain from state phi to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="K[3,6]" valueReference="209" description="Continuous LQR gain from state theta to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="K[3,7]" valueReference="210" description="Continuous LQR gain from state a to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="K[3,8]" valueReference="211" description="Continuous LQR gain from state b to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="K[3,9]" valueReference="212" description="Continuous LQR gain from state w to control ped in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="K[3,10]" valueReference="213" description="Continuous LQR gain from state r to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="K[3,11]" valueReference="214" description="Continuous LQR gain from state r_fb to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="K[3,12]" valueReference="215" description="Continuous LQR gain from state c to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="K[3,13]" valueReference="216" description="Continuous LQR gain from state d to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="K[4,1]" valueReference="217" description="Continuous LQR gain from state u to control col in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="K[4,2]" valueReference="218" description="Continuous LQR gain from state v to control col in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="K[4,3]" valueReference="219" description="Continuous LQR gain from state p to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="K[4,4]" valueReference="220" description="Continuous LQR gain from state q to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="K[4,5]" valueReference="221" description="Continuous LQR gain from state phi to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="K[4,6]" valueReference="222" description="Continuous LQR gain from state theta to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="K[4,7]" valueReference="223" description="Continuous LQR gain from state a to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="K[4,8]" valueReference="224" description="Continuous LQR gain from state b to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="K[4,9]" valueReference="225" description="Continuous LQR gain from state w to control col in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="K[4,10]" valueReference="226" description="Continuous LQR gain from state r to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="K[4,11]" valueReference="227" description="Continuous LQR gain from state r_fb to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="K[4,12]" valueReference="228" description="Continuous LQR gain from state c to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="K[4,13]" valueReference="229" description="Continuous LQR gain from state d to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="Kd[1,1]" valueReference="230" description="Digital LQR gain from state u to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="Kd[1,2]" valueReference="231" description="Digital LQR gain from state v to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="Kd[1,3]" valueReference="232" description="Digital LQR gain from state p to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="Kd[1,4]" valueReference="233" description="Digital LQR gain from state q to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="Kd[1,5]" valueReference="234" description="Digital LQR gain from state phi to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="Kd[1,6]" valueReference="235" description="Digital LQR gain from state theta to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="Kd[1,7]" valueReference="236" description="Digital LQR gain from state a to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="Kd[1,8]" valueReference="237" description="Digital LQR gain from state b to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="Kd[1,9]" valueReference="238" description="Digital LQR gain from state w to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="Kd[1,10]" valueReference="239" description="Digital LQR gain from state r to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="Kd[1,11]" valueReference="240" description="Digital LQR gain from state r_fb to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="Kd[1,12]" valueReference="241" description="Digital LQR gain from state c to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="Kd[1,13]" valueReference="242" description="Digital LQR gain from state d to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="Kd[1,14]" valueReference="243" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="Kd[1,15]" valueReference="244" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="Kd[1,16]" valueReference="245" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="Kd[1,17]" valueReference="246" description="Digital LQR gain from the col command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="Kd[2,1]" valueReference="247" description="Digital LQR gain from state u to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="Kd[2,2]" valueReference="248" description="Digital LQR gain from state v to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="Kd[2,3]" valueReference="249" description="Digital LQR gain from state p to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="Kd[2,4]" valueReference="250" description="Digital LQR gain from state q to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="Kd[2,5]" valueReference="251" description="Digital LQR gain from state phi to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="Kd[2,6]" valueReference="252" description="Digital LQR gain from state theta to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="Kd[2,7]" valueReference="253" description="Digital LQR gain from state a to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="Kd[2,8]" valueReference="254" description="Digital LQR gain from state b to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="Kd[2,9]" valueReference="255" description="Digital LQR gain from state w to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="Kd[2,10]" valueReference="256" description="Digital LQR gain from state r to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="Kd[2,11]" valueReference="257" description="Digital LQR gain from state r_fb to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="Kd[2,12]" valueReference="258" description="Digital LQR gain from state c to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="Kd[2,13]" valueReference="259" description="Digital LQR gain from state d to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="Kd[2,14]" valueReference="260" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="Kd[2,15]" valueReference="261" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="Kd[2,16]" valueReference="262" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="Kd[2,17]" valueReference="263" description="Digital LQR gain from the col command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="Kd[3,1]" valueReference="264" description="Digital LQR gain from state u to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="Kd[3,2]" valueReference="265" description="Digital LQR gain from state v to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="Kd[3,3]" valueReference="266" description="Digital LQR gain from state p to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="Kd[3,4]" valueReference="267" description="Digital LQR gain from state q to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="Kd[3,5]" valueReference="268" description="Digital LQR gain from state phi to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="Kd[3,6]" valueReference="269" description="Digital LQR gain from state theta to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="Kd[3,7]" valueReference="270" description="Digital LQR gain from state a to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="Kd[3,8]" valueReference="271" description="Digital LQR gain from state b to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="Kd[3,9]" valueReference="272" description="Digital LQR gain from state w to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="Kd[3,10]" valueReference="273" description="Digital LQR gain from state r to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="Kd[3,11]" valueReference="274" description="Digital LQR gain from state r_fb to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="Kd[3,12]" valueReference="275" description="Digital LQR gain from state c to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="Kd[3,13]" valueReference="276" description="Digital LQR gain from state d to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="Kd[3,14]" valueReference="277" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="Kd[3,15]" valueReference="278" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="Kd[3,16]" valueReference="279" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="Kd[3,17]" valueReference="280" description="Digital LQR gain from the col command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="Kd[4,1]" valueReference="281" description="Digital LQR gain from state u to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="Kd[4,2]" valueReference="282" description="Digital LQR gain from state v to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="Kd[4,3]" valueReference="283" description="Digital LQR gain from state p to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="Kd[4,4]" valueReference="284" description="Digital LQR gain from state q to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="Kd[4,5]" valueReference="285" description="Digital LQR gain from state phi to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="Kd[4,6]" valueReference="286" description="Digital LQR gain from state theta to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="Kd[4,7]" valueReference="287" description="Digital LQR gain from state a to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="Kd[4,8]" valueReference="288" description="Digital LQR gain from state b to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="Kd[4,9]" valueReference="289" description="Digital LQR gain from state w to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="Kd[4,10]" valueReference="290" description="Digital LQR gain from state r to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="Kd[4,11]" valueReference="291" description="Digital LQR gain from state r_fb to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="Kd[4,12]" valueReference="292" description="Digital LQR gain from state c to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="Kd[4,13]" valueReference="293" description="Digital LQR gain from state d to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="Kd[4,14]" valueReference="294" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="Kd[4,15]" valueReference="295" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="Kd[4,16]" valueReference="296" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="Kd[4,17]" valueReference="297" description="Digital LQR gain from the col command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="eig_re[1]" valueReference="298" description="Real part of eigenvalue 1 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="eig_re[2]" valueReference="299" description="Real part of eigenvalue 2 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="eig_re[3]" valueReference="300" description="Real part of eigenvalue 3 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="eig_re[4]" valueReference="301" description="Real part of eigenvalue 4 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="eig_re[5]" valueReference="302" description="Real part of eigenvalue 5 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="eig_re[6]" valueReference="303" description="Real part of eigenvalue 6 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="eig_re[7]" valueReference="304" description="Real part of eigenvalue 7 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="eig_re[8]" valueReference="305" description="Real part of eigenvalue 8 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="eig_re[9]" valueReference="306" description="Real part of eigenvalue 9 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="eig_re[10]" valueReference="307" description="Real part of eigenvalue 10 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="eig_re[11]" valueReference="308" description="Real part of eigenvalue 11 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="eig_re[12]" valueReference="309" description="Real part of eigenvalue 12 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="eig_re[13]" valueReference="310" description="Real part of eigenvalue 13 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="eig_im[1]" valueReference="311" description="Imaginary part of eigenvalue 1 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="eig_im[2]" valueReference="312" description="Imaginary part of eigenvalue 2 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="eig_im[3]" valueReference="313" description="Imaginary part of eigenvalue 3 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="eig_im[4]" valueReference="314" description="Imaginary part of eigenvalue 4 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="eig_im[5]" valueReference="315" description="Imaginary part of eigenvalue 5 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="eig_im[6]" valueReference="316" description="Imaginary part of eigenvalue 6 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="eig_im[7]" valueReference="317" description="Imaginary part of eigenvalue 7 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="eig_im[8]" valueReference="318" description="Imaginary part of eigenvalue 8 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="eig_im[9]" valueReference="319" description="Imaginary part of eigenvalue 9 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="eig_im[10]" valueReference="320" description="Imaginary part of eigenvalue 10 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="eig_im[11]" valueReference="321" description="Imaginary part of eigenvalue 11 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="eig_im[12]" valueReference="322" description="Imaginary part of eigenvalue 12 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="eig_im[13]" valueReference="323" description="Imaginary part of eigenvalue 13 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="der(u)" valueReference="324" description="Time derivative of u (forward (body x) velocity perturbation): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="ft/s2" derivative="161"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="der(v)" valueReference="325" description="Time derivative of v (lateral (body y) velocity perturbation): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="ft/s2" derivative="162"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="der(p)" valueReference="326" description="Time derivative of p (roll rate): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="163"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="der(q)" valueReference="327" description="Time derivative of q (pitch rate): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="164"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="der(phi)" valueReference="328" description="Time derivative of phi (roll angle (Euler)): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="165"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="der(theta)" valueReference="329" description="Time derivative of theta (pitch angle (Euler)): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="166"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="der(a)" valueReference="330" description="Time derivative of a (longitudinal main-rotor flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="167"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="der(b)" valueReference="331" description="Time derivative of b (lateral main-rotor flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="168"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="der(w)" valueReference="332" description="Time derivative of w (vertical (body z, positive down) velocity perturbation): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="ft/s2" derivative="169"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="der(r)" valueReference="333" description="Time derivative of r (yaw rate): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="170"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="der(r_fb)" valueReference="334" description="Time derivative of r_fb (yaw-rate gyro low-pass filter state): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="171"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="der(c)" valueReference="335" description="Time derivative of c (longitudinal stabilizer-bar flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="172"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="der(d)" valueReference="336" description="Time derivative of d (lateral stabilizer-bar flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="173"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="161" dependencies="161"/>
      <Unknown index="162" dependencies="162"/>
      <Unknown index="163" dependencies="163"/>
      <Unknown index="164" dependencies="164"/>
      <Unknown index="165" dependencies="165"/>
      <Unknown index="166" dependencies="166"/>
      <Unknown index="167" dependencies="167"/>
      <Unknown index="168" dependencies="168"/>
      <Unknown index="169" dependencies="169"/>
      <Unknown index="170" dependencies="170"/>
      <Unknown index="171" dependencies="171"/>
      <Unknown index="172" dependencies="172"/>
      <Unknown index="173" dependencies="173"/>
      <Unknown index="174" dependencies="148 149 150 151 152 153 154 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="175" dependencies="148 149 150 151 152 153 155 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="176" dependencies="148 149 150 151 152 153 156 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="177" dependencies="148 149 150 151 152 153 157 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="178" dependencies="148 149 150 151 152 153 154 155 156 157 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
    </Outputs>
    <Derivatives>
      <Unknown index="325" dependencies="158 161 166 167 170"/>
      <Unknown index="326" dependencies="148 149 150 151 152 153 156 159 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="327" dependencies="158 159 160 161 162 168 169"/>
      <Unknown index="328" dependencies="148 149 150 151 152 153 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="329" dependencies="163"/>
      <Unknown index="330" dependencies="164"/>
      <Unknown index="331" dependencies="148 149 150 151 152 153 154 155 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="332" dependencies="148 149 150 151 152 153 154 155 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="333" dependencies="148 149 150 151 152 153 157 160 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="334" dependencies="148 149 150 151 152 153 156 157 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="335" dependencies="170 171"/>
      <Unknown index="336" dependencies="148 149 150 151 152 153 155 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
      <Unknown index="337" dependencies="148 149 150 151 152 153 154 161 162 163 164 165 166 167 168 169 170 171 172 173"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="180" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="181" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="182" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="183" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="184" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="185" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="186" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="187" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="188" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="189" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="190" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="191" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="192" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="193" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="194" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="195" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="196" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="197" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="198" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="199" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="200" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="201" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="202" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="203" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="204" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="205" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="206" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="207" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="208" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="209" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="210" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="211" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="212" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="213" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="214" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="215" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="216" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="217" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="218" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="219" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="220" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="221" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="222" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="223" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="224" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="225" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="226" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="227" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="228" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="229" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="230" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="231" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="232" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="233" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="234" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="235" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="236" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="237" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="238" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="239" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="240" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="241" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="242" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="243" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="244" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="245" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="246" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="247" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="248" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="249" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="250" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="251" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="252" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="253" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="254" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="255" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="256" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="257" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="258" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="259" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="260" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="261" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="262" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="263" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="264" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="265" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="266" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="267" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="268" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="269" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="270" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="271" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="272" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="273" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="274" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="275" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="276" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="277" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="278" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="279" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="280" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="281" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="282" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="283" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="284" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="285" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="286" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="287" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="288" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="289" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="290" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="291" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="292" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="293" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="294" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="295" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="296" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="297" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="298" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="299" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="300" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="301" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="302" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="303" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="304" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="305" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="306" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="307" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="308" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="309" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="310" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="311" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="312" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="313" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="314" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="315" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="316" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="317" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="318" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="319" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="320" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="321" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="322" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="323" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="324" dependencies="2 3 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
