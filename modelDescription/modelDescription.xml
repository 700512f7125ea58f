<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0" modelName="Helicopter" guid="{6a978d9f-631f-8be9-eac7-bb6d2560d714}" description="Yamaha R-50 small-scale helicopter: 13-state linear model (Dharmayanda et al., Mettler&apos;s identified structure) with an LQR controller" author="heli-fmu" version="0.1.0" license="MIT" generationTool="heli-fmu build.rs" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="u_ref" valueReference="59" description="Commanded forward velocity u" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="v_ref" valueReference="60" description="Commanded lateral velocity v" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="w_ref" valueReference="61" description="Commanded vertical velocity w (positive down: climb is negative)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="r_ref" valueReference="62" description="Commanded yaw rate r" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="phi_ref" valueReference="63" description="Commanded roll angle phi (state_error law only)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="theta_ref" valueReference="64" description="Commanded pitch angle theta (state_error law only)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="pilot_lat" valueReference="65" description="Pilot lateral cyclic pitch, added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="pilot_lon" valueReference="66" description="Pilot longitudinal cyclic pitch, added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="pilot_ped" valueReference="67" description="Pilot pedal (tail-rotor collective pitch), added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="pilot_col" valueReference="68" description="Pilot main-rotor collective pitch, added to the controller&apos;s command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="u_gust" valueReference="69" description="Gust velocity along body x (the air&apos;s velocity, subtracted from u by the aerodynamics) (held over each step; a controller does not see it)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="v_gust" valueReference="70" description="Gust velocity along body y (the air&apos;s velocity, subtracted from v by the aerodynamics) (held over each step; a controller does not see it)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="w_gust" valueReference="71" description="Gust velocity along body z, positive down (subtracted from w by the aerodynamics) (held over each step; a controller does not see it)" causality="input" variability="continuous">
      <Real unit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="u" valueReference="72" description="Forward (body x) velocity perturbation" causality="output" variability="continuous" initial="calculated">
      <Real unit="ft/s" nominal="8.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="v" valueReference="73" description="Lateral (body y) velocity perturbation" causality="output" variability="continuous" initial="calculated">
      <Real unit="ft/s" nominal="8.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="p" valueReference="74" description="Roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="q" valueReference="75" description="Pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="phi" valueReference="76" description="Roll angle (Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.25"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="theta" valueReference="77" description="Pitch angle (Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.25"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="a" valueReference="78" description="Longitudinal main-rotor flapping angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="b" valueReference="79" description="Lateral main-rotor flapping angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="w" valueReference="80" description="Vertical (body z, positive down) velocity perturbation" causality="output" variability="continuous" initial="calculated">
      <Real unit="ft/s" nominal="5.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="r" valueReference="81" description="Yaw rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" nominal="0.5"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="r_fb" valueReference="82" description="Yaw-rate gyro low-pass filter state" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" nominal="0.5"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="c" valueReference="83" description="Longitudinal stabilizer-bar flapping angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.2"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="d" valueReference="84" description="Lateral stabilizer-bar flapping angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.2"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="delta_lat" valueReference="85" description="Applied lateral cyclic pitch (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="delta_lon" valueReference="86" description="Applied longitudinal cyclic pitch (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="delta_ped" valueReference="87" description="Applied pedal (tail-rotor collective pitch) (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="delta_col" valueReference="88" description="Applied main-rotor collective pitch (pilot plus controller, after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="saturated_channels" valueReference="89" description="How many control channels are at their actuator limit (digital controller with actuator_limits; else 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="K[1,1]" valueReference="90" description="Continuous LQR gain from state u to control lat in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="K[1,2]" valueReference="91" description="Continuous LQR gain from state v to control lat in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="K[1,3]" valueReference="92" description="Continuous LQR gain from state p to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="K[1,4]" valueReference="93" description="Continuous LQR gain from state q to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="K[1,5]" valueReference="94" description="Continuous LQR gain from state phi to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="K[1,6]" valueReference="95" description="Continuous LQR gain from state theta to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="K[1,7]" valueReference="96" description="Continuous LQR gain from state a to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="K[1,8]" valueReference="97" description="Continuous LQR gain from state b to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="K[1,9]" valueReference="98" description="Continuous LQR gain from state w to control lat in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="K[1,10]" valueReference="99" description="Continuous LQR gain from state r to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="K[1,11]" valueReference="100" description="Continuous LQR gain from state r_fb to control lat in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="K[1,12]" valueReference="101" description="Continuous LQR gain from state c to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="K[1,13]" valueReference="102" description="Continuous LQR gain from state d to control lat in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="K[2,1]" valueReference="103" description="Continuous LQR gain from state u to control lon in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="K[2,2]" valueReference="104" description="Continuous LQR gain from state v to control lon in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="K[2,3]" valueReference="105" description="Continuous LQR gain from state p to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="K[2,4]" valueReference="106" description="Continuous LQR gain from state q to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="K[2,5]" valueReference="107" description="Continuous LQR gain from state phi to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="K[2,6]" valueReference="108" description="Continuous LQR gain from state theta to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="K[2,7]" valueReference="109" description="Continuous LQR gain from state a to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="K[2,8]" valueReference="110" description="Continuous LQR gain from state b to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="K[2,9]" valueReference="111" description="Continuous LQR gain from state w to control lon in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="K[2,10]" valueReference="112" description="Continuous LQR gain from state r to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="K[2,11]" valueReference="113" description="Continuous LQR gain from state r_fb to control lon in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="K[2,12]" valueReference="114" description="Continuous LQR gain from state c to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="K[2,13]" valueReference="115" description="Continuous LQR gain from state d to control lon in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="K[3,1]" valueReference="116" description="Continuous LQR gain from state u to control ped in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="K[3,2]" valueReference="117" description="Continuous LQR gain from state v to control ped in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="K[3,3]" valueReference="118" description="Continuous LQR gain from state p to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="K[3,4]" valueReference="119" description="Continuous LQR gain from state q to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="K[3,5]" valueReference="120" description="Continuous LQR gain from state phi to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="K[3,6]" valueReference="121" description="Continuous LQR gain from state theta to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="K[3,7]" valueReference="122" description="Continuous LQR gain from state a to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="K[3,8]" valueReference="123" description="Continuous LQR gain from state b to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="K[3,9]" valueReference="124" description="Continuous LQR gain from state w to control ped in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="K[3,10]" valueReference="125" description="Continuous LQR gain from state r to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="K[3,11]" valueReference="126" description="Continuous LQR gain from state r_fb to control ped in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="K[3,12]" valueReference="127" description="Continuous LQR gain from state c to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="K[3,13]" valueReference="128" description="Continuous LQR gain from state d to control ped in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="K[4,1]" valueReference="129" description="Continuous LQR gain from state u to control col in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="K[4,2]" valueReference="130" description="Continuous LQR gain from state v to control col in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="K[4,3]" valueReference="131" description="Continuous LQR gain from state p to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="K[4,4]" valueReference="132" description="Continuous LQR gain from state q to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="K[4,5]" valueReference="133" description="Continuous LQR gain from state phi to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="K[4,6]" valueReference="134" description="Continuous LQR gain from state theta to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="K[4,7]" valueReference="135" description="Continuous LQR gain from state a to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="K[4,8]" valueReference="136" description="Continuous LQR gain from state b to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="K[4,9]" valueReference="137" description="Continuous LQR gain from state w to control col in delta = -K x (rad per ft/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="K[4,10]" valueReference="138" description="Continuous LQR gain from state r to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="K[4,11]" valueReference="139" description="Continuous LQR gain from state r_fb to control col in delta = -K x (rad per rad/s; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="K[4,12]" valueReference="140" description="Continuous LQR gain from state c to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="K[4,13]" valueReference="141" description="Continuous LQR gain from state d to control col in delta = -K x (rad per rad; the paper&apos;s design with the chosen weights, also when it does not act)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="Kd[1,1]" valueReference="142" description="Digital LQR gain from state u to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="Kd[1,2]" valueReference="143" description="Digital LQR gain from state v to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="Kd[1,3]" valueReference="144" description="Digital LQR gain from state p to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="Kd[1,4]" valueReference="145" description="Digital LQR gain from state q to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="Kd[1,5]" valueReference="146" description="Digital LQR gain from state phi to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="Kd[1,6]" valueReference="147" description="Digital LQR gain from state theta to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="Kd[1,7]" valueReference="148" description="Digital LQR gain from state a to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="Kd[1,8]" valueReference="149" description="Digital LQR gain from state b to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="Kd[1,9]" valueReference="150" description="Digital LQR gain from state w to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="Kd[1,10]" valueReference="151" description="Digital LQR gain from state r to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="Kd[1,11]" valueReference="152" description="Digital LQR gain from state r_fb to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="Kd[1,12]" valueReference="153" description="Digital LQR gain from state c to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="Kd[1,13]" valueReference="154" description="Digital LQR gain from state d to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="Kd[1,14]" valueReference="155" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="Kd[1,15]" valueReference="156" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="Kd[1,16]" valueReference="157" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="Kd[1,17]" valueReference="158" description="Digital LQR gain from the col command in flight (control_delay = 1) to control lat in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="Kd[2,1]" valueReference="159" description="Digital LQR gain from state u to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="Kd[2,2]" valueReference="160" description="Digital LQR gain from state v to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="Kd[2,3]" valueReference="161" description="Digital LQR gain from state p to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="Kd[2,4]" valueReference="162" description="Digital LQR gain from state q to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="Kd[2,5]" valueReference="163" description="Digital LQR gain from state phi to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="Kd[2,6]" valueReference="164" description="Digital LQR gain from state theta to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="Kd[2,7]" valueReference="165" description="Digital LQR gain from state a to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="Kd[2,8]" valueReference="166" description="Digital LQR gain from state b to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="Kd[2,9]" valueReference="167" description="Digital LQR gain from state w to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="Kd[2,10]" valueReference="168" description="Digital LQR gain from state r to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="Kd[2,11]" valueReference="169" description="Digital LQR gain from state r_fb to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="Kd[2,12]" valueReference="170" description="Digital LQR gain from state c to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="Kd[2,13]" valueReference="171" description="Digital LQR gain from state d to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="Kd[2,14]" valueReference="172" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="Kd[2,15]" valueReference="173" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="Kd[2,16]" valueReference="174" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="Kd[2,17]" valueReference="175" description="Digital LQR gain from the col command in flight (control_delay = 1) to control lon in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="Kd[3,1]" valueReference="176" description="Digital LQR gain from state u to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="Kd[3,2]" valueReference="177" description="Digital LQR gain from state v to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="Kd[3,3]" valueReference="178" description="Digital LQR gain from state p to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="Kd[3,4]" valueReference="179" description="Digital LQR gain from state q to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="Kd[3,5]" valueReference="180" description="Digital LQR gain from state phi to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="Kd[3,6]" valueReference="181" description="Digital LQR gain from state theta to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="Kd[3,7]" valueReference="182" description="Digital LQR gain from state a to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="Kd[3,8]" valueReference="183" description="Digital LQR gain from state b to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="Kd[3,9]" valueReference="184" description="Digital LQR gain from state w to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="Kd[3,10]" valueReference="185" description="Digital LQR gain from state r to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="Kd[3,11]" valueReference="186" description="Digital LQR gain from state r_fb to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="Kd[3,12]" valueReference="187" description="Digital LQR gain from state c to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="Kd[3,13]" valueReference="188" description="Digital LQR gain from state d to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="Kd[3,14]" valueReference="189" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="Kd[3,15]" valueReference="190" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="Kd[3,16]" valueReference="191" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="Kd[3,17]" valueReference="192" description="Digital LQR gain from the col command in flight (control_delay = 1) to control ped in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="Kd[4,1]" valueReference="193" description="Digital LQR gain from state u to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="Kd[4,2]" valueReference="194" description="Digital LQR gain from state v to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="Kd[4,3]" valueReference="195" description="Digital LQR gain from state p to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="Kd[4,4]" valueReference="196" description="Digital LQR gain from state q to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="Kd[4,5]" valueReference="197" description="Digital LQR gain from state phi to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="Kd[4,6]" valueReference="198" description="Digital LQR gain from state theta to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="Kd[4,7]" valueReference="199" description="Digital LQR gain from state a to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="Kd[4,8]" valueReference="200" description="Digital LQR gain from state b to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="Kd[4,9]" valueReference="201" description="Digital LQR gain from state w to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s/ft"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="Kd[4,10]" valueReference="202" description="Digital LQR gain from state r to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="Kd[4,11]" valueReference="203" description="Digital LQR gain from state r_fb to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="Kd[4,12]" valueReference="204" description="Digital LQR gain from state c to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="Kd[4,13]" valueReference="205" description="Digital LQR gain from state d to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="Kd[4,14]" valueReference="206" description="Digital LQR gain from the lat command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="Kd[4,15]" valueReference="207" description="Digital LQR gain from the lon command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="Kd[4,16]" valueReference="208" description="Digital LQR gain from the ped command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="Kd[4,17]" valueReference="209" description="Digital LQR gain from the col command in flight (control_delay = 1) to control col in c_k = -Kd [x_k; c_(k-1)] (0 unless controller_type = digital and the controller is enabled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/rad"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="eig_re[1]" valueReference="210" description="Real part of eigenvalue 1 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="eig_re[2]" valueReference="211" description="Real part of eigenvalue 2 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="eig_re[3]" valueReference="212" description="Real part of eigenvalue 3 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="eig_re[4]" valueReference="213" description="Real part of eigenvalue 4 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="eig_re[5]" valueReference="214" description="Real part of eigenvalue 5 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="eig_re[6]" valueReference="215" description="Real part of eigenvalue 6 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="eig_re[7]" valueReference="216" description="Real part of eigenvalue 7 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="eig_re[8]" valueReference="217" description="Real part of eigenvalue 8 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="eig_re[9]" valueReference="218" description="Real part of eigenvalue 9 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="eig_re[10]" valueReference="219" description="Real part of eigenvalue 10 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="eig_re[11]" valueReference="220" description="Real part of eigenvalue 11 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="eig_re[12]" valueReference="221" description="Real part of eigenvalue 12 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="eig_re[13]" valueReference="222" description="Real part of eigenvalue 13 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="eig_im[1]" valueReference="223" description="Imaginary part of eigenvalue 1 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="eig_im[2]" valueReference="224" description="Imaginary part of eigenvalue 2 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="eig_im[3]" valueReference="225" description="Imaginary part of eigenvalue 3 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="eig_im[4]" valueReference="226" description="Imaginary part of eigenvalue 4 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="eig_im[5]" valueReference="227" description="Imaginary part of eigenvalue 5 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="eig_im[6]" valueReference="228" description="Imaginary part of eigenvalue 6 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="eig_im[7]" valueReference="229" description="Imaginary part of eigenvalue 7 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="eig_im[8]" valueReference="230" description="Imaginary part of eigenvalue 8 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="eig_im[9]" valueReference="231" description="Imaginary part of eigenvalue 9 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="eig_im[10]" valueReference="232" description="Imaginary part of eigenvalue 10 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="eig_im[11]" valueReference="233" description="Imaginary part of eigenvalue 11 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="eig_im[12]" valueReference="234" description="Imaginary part of eigenvalue 12 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="eig_im[13]" valueReference="235" description="Imaginary part of eigenvalue 13 of the open-loop A of the chosen flight condition and variant" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="der(u)" valueReference="236" description="Time derivative of u (forward (body x) velocity perturbation): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="ft/s2" derivative="73"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="der(v)" valueReference="237" description="Time derivative of v (lateral (body y) velocity perturbation): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="ft/s2" derivative="74"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="der(p)" valueReference="238" description="Time derivative of p (roll rate): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="75"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="der(q)" valueReference="239" description="Time derivative of q (pitch rate): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="76"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="der(phi)" valueReference="240" description="Time derivative of phi (roll angle (Euler)): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="77"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="der(theta)" valueReference="241" description="Time derivative of theta (pitch angle (Euler)): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="78"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="der(a)" valueReference="242" description="Time derivative of a (longitudinal main-rotor flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="79"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="der(b)" valueReference="243" description="Time derivative of b (lateral main-rotor flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="80"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="der(w)" valueReference="244" description="Time derivative of w (vertical (body z, positive down) velocity perturbation): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="ft/s2" derivative="81"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="der(r)" valueReference="245" description="Time derivative of r (yaw rate): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="82"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="der(r_fb)" valueReference="246" description="Time derivative of r_fb (yaw-rate gyro low-pass filter state): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="83"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="der(c)" valueReference="247" description="Time derivative of c (longitudinal stabilizer-bar flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="84"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="der(d)" valueReference="248" description="Time derivative of d (lateral stabilizer-bar flapping angle): A x + B delta + E gust with the applied controls delta of the acting law, at the current time, states and inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="85"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="73" dependencies="73"/>
      <Unknown index="74" dependencies="74"/>
      <Unknown index="75" dependencies="75"/>
      <Unknown index="76" dependencies="76"/>
      <Unknown index="77" dependencies="77"/>
      <Unknown index="78" dependencies="78"/>
      <Unknown index="79" dependencies="79"/>
      <Unknown index="80" dependencies="80"/>
      <Unknown index="81" dependencies="81"/>
      <Unknown index="82" dependencies="82"/>
      <Unknown index="83" dependencies="83"/>
      <Unknown index="84" dependencies="84"/>
      <Unknown index="85" dependencies="85"/>
      <Unknown index="86" dependencies="60 61 62 63 64 65 66 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="87" dependencies="60 61 62 63 64 65 67 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="88" dependencies="60 61 62 63 64 65 68 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="89" dependencies="60 61 62 63 64 65 69 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="90" dependencies="60 61 62 63 64 65 66 67 68 69 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
    </Outputs>
    <Derivatives>
      <Unknown index="237" dependencies="70 73 78 79 82"/>
      <Unknown index="238" dependencies="60 61 62 63 64 65 68 71 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="239" dependencies="70 71 72 73 74 80 81"/>
      <Unknown index="240" dependencies="60 61 62 63 64 65 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="241" dependencies="75"/>
      <Unknown index="242" dependencies="76"/>
      <Unknown index="243" dependencies="60 61 62 63 64 65 66 67 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="244" dependencies="60 61 62 63 64 65 66 67 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="245" dependencies="60 61 62 63 64 65 69 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="246" dependencies="60 61 62 63 64 65 68 69 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="247" dependencies="82 83"/>
      <Unknown index="248" dependencies="60 61 62 63 64 65 67 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
      <Unknown index="249" dependencies="60 61 62 63 64 65 66 73 74 75 76 77 78 79 80 81 82 83 84 85"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="92" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="93" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="94" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="95" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="96" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="97" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="98" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="99" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="100" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="101" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="102" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="103" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="104" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="105" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="106" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="107" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="108" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="109" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="110" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="111" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="112" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="113" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="114" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="115" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="116" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="117" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="118" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="119" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="120" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="121" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="122" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="123" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="124" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="125" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="126" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="127" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="128" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="129" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="130" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="131" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="132" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="133" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="134" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="135" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="136" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="137" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="138" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="139" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="140" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="141" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="142" dependencies="2 3 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="143" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="144" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="145" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="146" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="147" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="148" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="149" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="150" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="151" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="152" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="153" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="154" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="155" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="156" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="157" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="158" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="159" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="160" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="161" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="162" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="163" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="164" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="165" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="166" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="167" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="168" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="169" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="170" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="171" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="172" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="173" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="174" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="175" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="176" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="177" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="178" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="179" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="180" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="181" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="182" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="183" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="184" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="185" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="186" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="187" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="188" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="189" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="190" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="191" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="192" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="193" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="194" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="195" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="196" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="197" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="198" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="199" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="200" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="201" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="202" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="203" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="204" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="205" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="206" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="207" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="208" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="209" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="210" dependencies="2 3 5 6 7 8 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="211" dependencies="2 3"/>
      <Unknown index="212" dependencies="2 3"/>
      <Unknown index="213" dependencies="2 3"/>
      <Unknown index="214" dependencies="2 3"/>
      <Unknown index="215" dependencies="2 3"/>
      <Unknown index="216" dependencies="2 3"/>
      <Unknown index="217" dependencies="2 3"/>
      <Unknown index="218" dependencies="2 3"/>
      <Unknown index="219" dependencies="2 3"/>
      <Unknown index="220" dependencies="2 3"/>
      <Unknown index="221" dependencies="2 3"/>
      <Unknown index="222" dependencies="2 3"/>
      <Unknown index="223" dependencies="2 3"/>
      <Unknown index="224" dependencies="2 3"/>
      <Unknown index="225" dependencies="2 3"/>
      <Unknown index="226" dependencies="2 3"/>
      <Unknown index="227" dependencies="2 3"/>
      <Unknown index="228" dependencies="2 3"/>
      <Unknown index="229" dependencies="2 3"/>
      <Unknown index="230" dependencies="2 3"/>
      <Unknown index="231" dependencies="2 3"/>
      <Unknown index="232" dependencies="2 3"/>
      <Unknown index="233" dependencies="2 3"/>
      <Unknown index="234" dependencies="2 3"/>
      <Unknown index="235" dependencies="2 3"/>
      <Unknown index="236" dependencies="2 3"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
