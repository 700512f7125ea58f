//! The hand-written parts of each FMU's `documentation/index.html` (fmukit-build
//! generates the variable tables from the same tables as the XML).

/// Hand-written part of `Helicopter.fmu`'s page: what the model is, its variants, known discrepancies with
/// the paper (explained in full in the repository's `docs/MODEL.md`; the paper's
/// data in `data/`), and how to use it.
pub const HELICOPTER: &str = r#"<p>A linear model of the Yamaha R-50 small-scale helicopter with an LQR
controller, after H. R. Dharmayanda, T. Kang, Y. J. Lee, S. Sung, <cite>Analysis of Stability,
Response and LQR Controller Design of a Small-Scale Helicopter Dynamics</cite>. The 13 states
<code>x = [u v p q phi theta a b w r r_fb c d]</code> and the 4 controls
<code>[lat lon ped col]</code> follow the paper's eq. (11); the parameters are its Table 3,
placed in Mettler's identified model structure of the R-50.</p>
<p>In the heli-fmu source repository, <code>docs/MODEL.md</code> explains the model, its two
variants and the discrepancies below in full, and <code>data/</code> holds the paper's tables
(Tables 2, 3, 4 and the LQR weights) as CSV files with their source.</p>

<h2>Model variants</h2>
<ul>
<li><b>paper</b> (<code>model_variant = 1</code>, default): the matrix the paper analysed. The
rotor and stabilizer-bar rows are not divided by their time constants and the trim coupling
terms <code>Xr, Yr, Zp, Zq</code> are absent. Its eigenvalues reproduce Table 2.</li>
<li><b>physical</b> (<code>model_variant = 2</code>): dimensionally consistent. Rotor rows are
divided by the flapping time constant, bar rows by the bar time constant, and the trim coupling
is included. In hover it shows the well-known slightly unstable pair near 0.31 &plusmn; 0.09i.</li>
</ul>

<h2>Known discrepancies with the paper</h2>
<ul>
<li>Table 2 (open-loop eigenvalues, forward flight) is reproduced by the paper variant to
within 0.005 on every value.</li>
<li>Table 4 (the LQR gain) cannot be reproduced from the printed Q and R; the gain here is
the LQR solution for the printed weights (parameters <code>Q[i]</code>, <code>R[i]</code>),
reported as <code>K[i,j]</code>.</li>
<li>The paper's five-value forward-flight command (u = 10 ft/s, v = w = 0, theta = 3 deg,
phi = 1.5 deg) is not an equilibrium of the model: no controller holds all five values. The
<code>feedforward</code> tracking law tracks u, v, w and r exactly; <code>state_error</code> is
the paper's <code>delta = -K (x - x_ref)</code>.</li>
<li>The closed loop is extremely stiff (its poles reach about &minus;3.7e5 rad/s), so the
controller cannot be sampled at any practical period. It acts continuously inside the FMU:
each step advances the exactly discretised closed loop, whatever the step size.</li>
</ul>

<h2>Usage</h2>
<ul>
<li>Co-Simulation and Model Exchange (same binary, same variables). Set the parameters before
initialization; they are fixed afterwards.</li>
<li>Inputs: the references <code>u_ref &hellip; theta_ref</code> and the pilot inputs
<code>pilot_*</code>, added to the controller's command. Outputs: the 13 states and the applied
controls <code>delta_*</code>.</li>
<li><code>controller_enabled = false</code> gives the open-loop plant driven by the pilot inputs.</li>
<li><code>controller_type = digital</code>: a sampled-data LQR for <code>sample_period</code>, with
<code>control_delay</code> (0 or 1 sample), actuator limits (<code>actuator_limits</code>,
<code>delta_max[j]</code>, estimated R-50 travel) and the weights of <code>weights</code>
(<code>bryson</code>: Q from <code>x_max[i]</code>, R from <code>delta_max[j]</code>). Outputs
<code>saturated_channels</code> and the gain <code>Kd[i,j]</code>. The repository's
<code>docs/CONTROLLER.md</code> describes the law and its margins.</li>
<li>Gusts <code>u_gust v_gust w_gust</code> (ft/s, body axes, the air's velocity) enter every
aerodynamic term; the controller does not see them.</li>
<li>Measurement noise is off by default; set <code>noise_std[i]</code> (and <code>noise_seed</code>,
<code>noise_period</code>) to add it to the states the controller sees.</li>
<li>Linear perturbation model: states are deviations from the trim of the chosen flight condition.
The start values of the 13 state outputs (initial = exact, 0: trim) are the initial states: set
them before initialization ends to start off trim.</li>
<li>Units are the paper's: ft/s for velocities, rad for angles (shown in deg), rad/s for rates.</li>
</ul>

<h2>Capabilities</h2>
<ul>
<li>Any communication step size, also varying: steps are exact (the closed loop is discretised
with the matrix exponential), and step sizes equal up to rounding share one discretisation.
<code>currentCommunicationPoint</code> must equal the FMU's time up to a relative 1e-9.</li>
<li>Measurement-noise boundaries inside a step split the step; the noise generator (PCG32) is part
of the FMU state.</li>
<li>FMU states: <code>fmi2GetFMUstate</code>/<code>fmi2SetFMUstate</code> restore bit for bit; a
state belongs to the instance that made it and is freed with it. Serialized states are plain,
versioned, checksummed and validated data, so they restore in another instance or process of the
same FMU (same GUID); anything else is refused with fmi2Error.</li>
<li><code>fmi2GetDirectionalDerivative</code>: exact partial derivatives of the outputs with respect
to the inputs (in initialization mode and after it). Calculated parameters (<code>K</code>,
<code>eig_*</code>) are not supported as unknowns.</li>
<li><code>K[i,j]</code> and <code>eig_re/eig_im[k]</code> can be read from initialization mode on.</li>
<li>Every misuse (call order, NULL pointer, unknown value reference, fixed parameter after
initialization, non-finite or out-of-range value) returns fmi2Error with a message through the
logger and changes nothing. Categories of <code>LogCategories</code> are honoured by
<code>fmi2SetDebugLogging</code>; error messages are on unless switched off.</li>
<li>Model Exchange: the 13 states are the continuous states (<code>der(u)</code> &hellip;
<code>der(d)</code>, nominal values the typical magnitudes of each state); the importer's
integrator sets time and states. Time events (<code>nextEventTime</code> of
<code>fmi2NewDiscreteStates</code>) mark where a held input changes: the measurement-noise
samples of the continuous controller and the sample instants of the digital one; the importer must
stop there. No event indicators. <code>fmi2GetDirectionalDerivative</code> also gives the exact
Jacobian with respect to the states (A &minus; BK for the continuous law, A between samples for the
digital law). The continuous closed loop is stiff (poles to &minus;3.7e5 rad/s): use an implicit
(BDF) integrator such as CVode; an explicit one needs steps below about 5 &micro;s.</li>
<li>Not supported (refused with a message): input interpolation
(<code>fmi2SetRealInputDerivatives</code>), output derivatives, <code>fmi2CancelStep</code>
(steps are synchronous).</li>
</ul>
"#;

/// `HelicopterPlant.fmu`'s page.
pub const PLANT: &str = r#"<p>The open-loop Yamaha R-50 linear model of H. R. Dharmayanda, T. Kang,
Y. J. Lee, S. Sung, <cite>Analysis of Stability, Response and LQR Controller Design of a
Small-Scale Helicopter Dynamics</cite> (Table 3, eq. 11, Mettler's identified structure),
for a controller of yours or <code>HelicopterController.fmu</code>.</p>
<h2>Usage</h2>
<ul>
<li>Parameters <code>flight_condition</code> (1 axial, 2 forward) and <code>model_variant</code>
(1 paper: reproduces Table 2; 2 physical: dimensionally consistent), Integers so that libcosim
can set them.</li>
<li>Inputs: the controls <code>delta_lat delta_lon delta_ped delta_col</code> (rad, about trim)
and the gusts <code>u_gust v_gust w_gust</code> (ft/s, body axes). They are held over each step,
and the plant is stepped by its exact zero-order-hold discretisation: exact for
piecewise-constant inputs at any step size.</li>
<li>Outputs: the 13 states (deviations from trim; ft/s, rad/s, rad, shown in deg). No direct
feedthrough. Their start values (initial = exact, 0: trim) are the initial states: set them
before initialization ends to start off trim. The open loop is unstable (Table 2): close the loop
from the start.</li>
<li>FMU states (get, set, serialize) restore bit for bit; every misuse returns fmi2Error with a
message and changes nothing.</li>
</ul>
"#;

/// `HelicopterController.fmu`'s page.
pub const CONTROLLER: &str = r#"<p>The digital LQR flight controller for the Yamaha R-50 linear model
of Dharmayanda et al.: designed at initialization for the plant of <code>flight_condition</code>
and <code>model_variant</code> (Table 3) as the sampled-data equivalent of the continuous cost
(zero-order hold, Van Loan's weights, discrete Riccati equation), with one sample of
computation delay, actuator limits and sensor noise.</p>
<h2>Usage</h2>
<ul>
<li>Inputs: the 13 measured states, named as the plant's outputs (<code>u</code> &hellip;
<code>d</code>: connect equal names), and the commands <code>u_ref</code> &hellip;
<code>theta_ref</code>. Outputs: the applied controls <code>delta_*</code> (after the limits) and
<code>saturated_channels</code>.</li>
<li>It samples at <code>t0 + k sample_period</code>: the measurement at <code>t_k</code> (plus the
noise of <code>noise_std[i]</code>) gives the command that acts from <code>t_(k+1)</code>. So its
outputs never depend on its inputs at the same instant (ModelStructure: no dependencies), and a
parallel master gets exactly the monolith's result. Inputs set at <code>t_k</code> count for the
sample at <code>t_k</code>; use a communication step that puts every sample instant on a
communication point.</li>
<li>Weights: <code>weights</code> 1 custom (<code>Q[i]</code>, <code>R[j]</code>, start: the
paper's), 2 Bryson's rule (<code>x_max[i]</code>, <code>delta_max[j]</code>). Tracking:
<code>tracking</code> 1 feedforward (exact u, v, w, r), 2 the paper's state error. The choices
are Integers so that libcosim can set them.</li>
<li><code>delta_max[j]</code> start values are estimates of the R-50's travel; set your airframe's.
The repository's <code>docs/CONTROLLER.md</code> describes the law, the weights and the margins.</li>
</ul>
"#;

/// `HelicopterControllerSE.fmu`'s page (FMI 3.0 only).
pub const CONTROLLER_SE: &str = r#"<p>The digital LQR flight controller of <code>HelicopterController.fmu</code>
as one model partition for FMI 3.0 Scheduled Execution: its 100 Hz sample is the time-based input
clock <code>sample</code> (intervalVariability constant, intervalDecimal 0.01 s), the measured
states <code>u</code> &hellip; <code>d</code> and the commands <code>u_ref</code> &hellip;
<code>theta_ref</code> are its clocked inputs, <code>delta_*</code> and
<code>saturated_channels</code> its clocked outputs.</p>
<h2>Usage</h2>
<ul>
<li>At each tick <code>t_k = startTime + k 0.01 s</code>, <code>t_0</code> included: set the
inputs for <code>t_k</code>, call <code>fmi3ActivateModelPartition(sample, t_k)</code>, read the
outputs. The activation samples the inputs (plus the noise of <code>noise_std</code>), computes
the command <code>c_k</code> and outputs <code>c_(k-1)</code>, the command of the previous tick
(one sample of computation delay; 0 after the first activation). The outputs depend on no input
of the same tick.</li>
<li>One activation per tick, in order: a repeated, earlier, skipping or off-grid activation is
refused with a message and changes nothing. <code>fmi3GetIntervalDecimal</code> and
<code>fmi3GetShiftDecimal</code> answer in Initialization Mode (0.01 s, no shift).</li>
<li>Parameters: the design (<code>flight_condition</code>, <code>model_variant</code>,
<code>weights</code>, <code>Q</code>, <code>R</code>, <code>x_max</code>, <code>delta_max</code>,
the design scales), <code>tracking</code>, <code>actuator_limits</code>, the noise. The sample
period is the clock's.</li>
<li>The repository's <code>docs/FMI3.md</code> draws one tick and says why this is an FMU of its
own (FMI 3.0.2 §2.3.1: an FMU with clocks needs <code>eventModeUsed</code> in
Co-Simulation).</li>
</ul>
"#;

/// `Turbulence.fmu`'s page.
pub const TURBULENCE: &str = r#"<p>Dryden turbulence after MIL-F-8785C / MIL-HDBK-1797, low-altitude
model: gust velocities <code>u_gust v_gust w_gust</code> (ft/s, body axes) for a vehicle flying
at <code>airspeed</code> through frozen turbulence at <code>altitude</code>, with intensities from
the wind at 20 ft.</p>
<h2>Usage</h2>
<ul>
<li>Scale lengths L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2; intensities
sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4 (calculated parameters
<code>scale_length[k]</code>, <code>sigma[k]</code>). <code>wind_20ft</code>: 25.3 ft/s light,
50.6 moderate, 75.9 severe.</li>
<li>The Dryden shaping filters are driven by seeded Gaussian white noise held for
<code>sample_period</code> and stepped exactly between samples: the gusts do not depend on the
communication step. They start in their stationary distribution.</li>
<li>Valid for 10 ft &le; altitude &le; 1000 ft and a moving vehicle (airspeed &gt; 0; hover is
outside Taylor's frozen-turbulence hypothesis).</li>
<li>FMU states restore bit for bit (the generator is part of the state).</li>
</ul>
"#;

/// What every FMI 3.0 page adds: the note before the introduction, the
/// section on arrays after it (fmukit-build splits at the first `<h2>`).
pub const FMI3: &str = concat!(fmi3_edition_note!(), fmi3_arrays!());

/// The FMI 3.0 page of an FMU of FMI 3.0 only: the section on arrays, but no
/// note comparing it with an FMI 2.0 edition it does not have.
pub const FMI3_ONLY: &str = fmi3_arrays!();

/// The FMI 3.0 page's note: the introduction names the FMI 2.0 functions.
macro_rules! fmi3_edition_note {
    () => {
        r#"<p>This is the FMI 3.0 edition of the FMU: the same model, the same
shared library and the same results as the FMI 2.0 edition. The notes below name the FMI 2.0
functions; in FMI 3.0 the same behaviour is reached through their FMI 3.0 counterparts
(<code>fmi3GetFMUState</code>, <code>fmi3SerializeFMUState</code>,
<code>fmi3GetDirectionalDerivative</code>, <code>fmi3UpdateDiscreteStates</code>, &hellip;), and
status <code>fmi2Error</code> is <code>fmi3Error</code>.</p>
"#
    };
}
use fmi3_edition_note;

/// The FMI 3.0 page's section on arrays.
macro_rules! fmi3_arrays {
    () => {
        r#"<h2>Array variables</h2>
<p>Where the FMI 2.0 edition has one scalar per element (<code>Q[1]</code> &hellip;
<code>Q[13]</code>, <code>K[1,1]</code> &hellip; <code>K[4,13]</code>), the FMI 3.0 edition has
one array variable (<code>Q</code> with <code>&lt;Dimension start="13"/&gt;</code>, <code>K</code>
with dimensions 4 and 13). Its value reference is that of the first element in FMI 2.0; get and
set it whole, elements in row-major order (<code>K[1,1]</code>, <code>K[1,2]</code>, &hellip;,
<code>K[1,13]</code>, <code>K[2,1]</code>, &hellip;), as its <code>start</code> lists them. An
array has one unit: the weights and gains, whose unit varies with the state they weigh, declare
none (their description gives the unit of each element). A dependency on an array in
<code>ModelStructure</code> is a dependency on all its elements.</p>
"#
    };
}
use fmi3_arrays;
