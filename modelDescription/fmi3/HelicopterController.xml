<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0" modelName="HelicopterController" instantiationToken="{492d97fd-02b6-d75f-2df8-4c5e3bb93494}" description="Digital LQR flight controller for the Yamaha R-50 linear model (Dharmayanda et al.): sampled-data design, one sample of computation delay, actuator limits, sensor noise" author="heli-fmu" version="0.1.0" license="MIT" generationTool="heli-fmu build.rs" variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="HelicopterController" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="ft/s">
      <BaseUnit m="1" s="-1" factor="0.3048"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialization, parameter changes, resets and termination"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi3Discard"/>
    <Category name="logStatusError" description="Calls that return fmi3Error, with the reason"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logAll" description="Every category above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Int32 name="flight_condition" valueReference="1" description="Flight condition (Table 3 column): 1 axial, 2 forward (the items of FlightCondition)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="2"/>
    <Int32 name="model_variant" valueReference="2" description="Plant matrices (reading of eq. 11): 1 paper, 2 physical (the items of ModelVariant)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="tracking" valueReference="3" description="Tracking law: 1 feedforward, 2 state_error (the items of TrackingLaw)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="sample_period" valueReference="4" description="Sample period Ts of the digital controller (&gt; 0, &lt;= 1 s): it samples at t0 + k Ts" causality="parameter" variability="fixed" initial="exact" unit="s" max="1.0" start="0.01"/>
    <Int32 name="control_delay" valueReference="5" description="Computation delay of the digital controller, in samples: 0 = the control computed from the measurement at t_k acts from t_k; 1 = it acts from t_(k+1) to t_(k+2), as on a flight computer" causality="parameter" variability="fixed" initial="exact" min="1" max="1" start="1"/>
    <Boolean name="actuator_limits" valueReference="6" description="Digital controller: the applied controls saturate at +-delta_max. Not applied by the continuous controller (a saturated continuous loop cannot be stepped exactly)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="delta_max" valueReference="7" description="Actuator travel of the controls [lat lon ped col] (rad, +- about trim, &gt; 0): the saturation of the digital controller and Bryson&apos;s R; default: estimated R-50 servo travel (docs/CONTROLLER.md)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.2 0.2 0.25 0.1">
      <Dimension start="4"/>
    </Float64>
    <Int32 name="weights" valueReference="11" description="LQR weights of the design (bryson: Q_ii = 1/x_max_i^2, R_jj = 1/delta_max_j^2; default bryson: a design that stays inside delta_max and settles; the paper&apos;s Q, R digitised with limits on saturate and diverge (docs/CONTROLLER.md)): 1 custom, 2 bryson (the items of WeightSet)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="2"/>
    <Float64 name="Q" valueReference="12" description="LQR state weights: Q[i] is the diagonal entry Q[i,i] on state i of x = [u v p q phi theta a b w r r_fb c d] (in 1/(unit of state i)^2, so the cost is dimensionless; used when weights = custom; default: Section 4 of the paper)" causality="parameter" variability="fixed" initial="exact" min="0.0" start="900000000.0 40000.0 90000000.0 2800000000.0 90000000.0 0.1 0.1 100000000.0 0.1 0.1 0.0 0.0 0.0">
      <Dimension start="13"/>
    </Float64>
    <Float64 name="R" valueReference="25" description="LQR input weights: R[j] is the diagonal entry R[j,j] on control j of [lat lon ped col] (in 1/rad^2, &gt; 0; used when weights = custom; default: R = I as in the paper)" causality="parameter" variability="fixed" initial="exact" unit="1/rad2" start="1.0 1.0 1.0 1.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="x_max" valueReference="29" description="Allowable deviations of the states x = [u v p q phi theta a b w r r_fb c d] for Bryson&apos;s rule, in the unit of each state (&gt; 0; weights = bryson; docs/CONTROLLER.md justifies the defaults)" causality="parameter" variability="fixed" initial="exact" start="8.0 8.0 1.0 1.0 0.25 0.25 0.1 0.1 5.0 0.5 0.5 0.2 0.2">
      <Dimension start="13"/>
    </Float64>
    <Int32 name="noise_seed" valueReference="42" description="Seed of the measurement-noise generator (same seed, same noise)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="noise_std" valueReference="43" description="Standard deviations of the measurement noise on the states x = [u v p q phi theta a b w r r_fb c d], in the unit of each state (0 = off)" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="13"/>
    </Float64>
    <Float64 name="noise_period" valueReference="56" description="Sample-and-hold period of the measurement noise (&gt;= 1e-6 s)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" start="0.01"/>
    <Float64 name="design_scale_tauf" valueReference="57" description="Uncertainty scale of the design model: multiplies Table 3&apos;s tauf (Main-rotor flapping time constant (s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_taus" valueReference="58" description="Uncertainty scale of the design model: multiplies Table 3&apos;s taus (Stabilizer-bar time constant (s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Xu" valueReference="59" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Xu (Speed damping in x (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Xa" valueReference="60" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Xa (Rotor force derivative in x (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Xr" valueReference="61" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Xr (Trim-velocity coupling of r into u&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Yv" valueReference="62" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yv (Speed damping in y (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Yb" valueReference="63" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yb (Rotor force derivative in y (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Yr" valueReference="64" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yr (Trim-velocity coupling of r into v&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Lu" valueReference="65" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lu (Roll moment from u (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Lv" valueReference="66" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lv (Roll moment from v (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Lw" valueReference="67" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lw (Roll moment from w (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Lb" valueReference="68" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Lb (Flapping spring derivative, roll (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Mu" valueReference="69" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mu (Pitch moment from u (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Mv" valueReference="70" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mv (Pitch moment from v (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Mw" valueReference="71" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mw (Pitch moment from w (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Ma" valueReference="72" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ma (Flapping spring derivative, pitch (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Ba" valueReference="73" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ba (Rotor cross coupling of a into b) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Bd" valueReference="74" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Bd (Stabilizer-bar input to lateral flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Ab" valueReference="75" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ab (Rotor cross coupling of b into a) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Ac" valueReference="76" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ac (Stabilizer-bar input to longitudinal flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Zb" valueReference="77" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zb (Rotor force derivative in z from b (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Za" valueReference="78" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Za (Rotor force derivative in z from a (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Zw" valueReference="79" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zw (Heave damping (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Zr" valueReference="80" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zr (Heave from yaw rate (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Zp" valueReference="81" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zp (Trim-velocity coupling of p into w&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Zq" valueReference="82" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zq (Trim-velocity coupling of q into w&apos; (ft/s/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Np" valueReference="83" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Np (Yaw moment from roll rate (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Nv" valueReference="84" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nv (Yaw moment from v (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Nw" valueReference="85" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nw (Yaw moment from w (rad/s/ft)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Nr" valueReference="86" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nr (Yaw damping (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Nrfb" valueReference="87" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nrfb (Yaw moment from the gyro filter state (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Kr" valueReference="88" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Kr (Gyro filter gain) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Krfb" valueReference="89" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Krfb (Gyro filter pole (1/s)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Blat" valueReference="90" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Blat (Lateral cyclic to lateral flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Blon" valueReference="91" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Blon (Longitudinal cyclic to lateral flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Alat" valueReference="92" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Alat (Lateral cyclic to longitudinal flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Alon" valueReference="93" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Alon (Longitudinal cyclic to longitudinal flapping) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Zcol" valueReference="94" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Zcol (Collective to heave (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Mcol" valueReference="95" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Mcol (Collective to pitch moment (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Ncol" valueReference="96" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Ncol (Collective to yaw moment (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Nped" valueReference="97" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Nped (Pedal to yaw moment (1/s^2)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Dlat" valueReference="98" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Dlat (Lateral cyclic to lateral stabilizer bar) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Clon" valueReference="99" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Clon (Longitudinal cyclic to longitudinal stabilizer bar) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="design_scale_Yped" valueReference="100" description="Uncertainty scale of the design model: multiplies Table 3&apos;s Yped (Pedal to side force (ft/s^2/rad)) in the plant the LQR gains and the feedforward are computed from (1 = the paper&apos;s value; &gt; 0 for the time constants tauf, taus)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" start="1.0"/>
    <Float64 name="u" valueReference="101" description="Forward (body x) velocity perturbation as measured (the plant&apos;s output u; noise_std[1] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="ft/s" start="0.0"/>
    <Float64 name="v" valueReference="102" description="Lateral (body y) velocity perturbation as measured (the plant&apos;s output v; noise_std[2] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="ft/s" start="0.0"/>
    <Float64 name="p" valueReference="103" description="Roll rate as measured (the plant&apos;s output p; noise_std[3] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="q" valueReference="104" description="Pitch rate as measured (the plant&apos;s output q; noise_std[4] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="phi" valueReference="105" description="Roll angle (Euler) as measured (the plant&apos;s output phi; noise_std[5] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="theta" valueReference="106" description="Pitch angle (Euler) as measured (the plant&apos;s output theta; noise_std[6] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="a" valueReference="107" description="Longitudinal main-rotor flapping angle as measured (the plant&apos;s output a; noise_std[7] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="b" valueReference="108" description="Lateral main-rotor flapping angle as measured (the plant&apos;s output b; noise_std[8] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="w" valueReference="109" description="Vertical (body z, positive down) velocity perturbation as measured (the plant&apos;s output w; noise_std[9] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="ft/s" start="0.0"/>
    <Float64 name="r" valueReference="110" description="Yaw rate as measured (the plant&apos;s output r; noise_std[10] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="r_fb" valueReference="111" description="Yaw-rate gyro low-pass filter state as measured (the plant&apos;s output r_fb; noise_std[11] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="c" valueReference="112" description="Longitudinal stabilizer-bar flapping angle as measured (the plant&apos;s output c; noise_std[12] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="d" valueReference="113" description="Lateral stabilizer-bar flapping angle as measured (the plant&apos;s output d; noise_std[13] is added, the controller samples it at t0 + k Ts)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="u_ref" valueReference="114" description="Commanded forward velocity u" causality="input" variability="continuous" unit="ft/s" start="0.0"/>
    <Float64 name="v_ref" valueReference="115" description="Commanded lateral velocity v" causality="input" variability="continuous" unit="ft/s" start="0.0"/>
    <Float64 name="w_ref" valueReference="116" description="Commanded vertical velocity w (positive down: climb is negative)" causality="input" variability="continuous" unit="ft/s" start="0.0"/>
    <Float64 name="r_ref" valueReference="117" description="Commanded yaw rate r" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="phi_ref" valueReference="118" description="Commanded roll angle phi (state_error law only)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="theta_ref" valueReference="119" description="Commanded pitch angle theta (state_error law only)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="delta_lat" valueReference="120" description="Applied lateral cyclic pitch (the controller&apos;s command in flight, after the actuator limits)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="delta_lon" valueReference="121" description="Applied longitudinal cyclic pitch (the controller&apos;s command in flight, after the actuator limits)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="delta_ped" valueReference="122" description="Applied pedal (tail-rotor collective pitch) (the controller&apos;s command in flight, after the actuator limits)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="delta_col" valueReference="123" description="Applied main-rotor collective pitch (the controller&apos;s command in flight, after the actuator limits)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Int32 name="saturated_channels" valueReference="124" description="How many control channels are at their actuator limit (digital controller with actuator_limits; else 0)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="Kd" valueReference="125" description="Digital LQR gain in c_k = -Kd [x_k; c_(k-1)]: Kd[i,j] to control i of [lat lon ped col] from state j of x (columns 1..13) or from the command j-13 in flight (columns 14..17, control_delay = 1), in rad per unit of that signal" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
      <Dimension start="17"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125" dependencies="1 2 3 4 5 6 7 11 12 25 29 42 43 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
  </ModelStructure>
</fmiModelDescription>
