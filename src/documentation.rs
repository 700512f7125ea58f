//! `documentation/index.html` of the `.fmu`: a short hand-written introduction
//! followed by the variable table, generated from the same table as the XML so
//! the two cannot disagree. Each edition of FMI gets its page: the FMI 3.0 one
//! lists the FMI 3.0 variables (arrays as one row) and explains the arrays.

use std::fmt::Write as _;

use super::Edition;
use crate::description::arrays::array_description;
use crate::description::{Causality, Description, Fmi3Variable, Start, ValueType, Variable, Variables};

const STYLE: &str = "body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.4}\
table{border-collapse:collapse;font-size:90%}th,td{border:1px solid #ccc;padding:2px 6px;text-align:left;\
vertical-align:top}th{background:#eee}code{background:#f4f4f4}";

/// Hand-written part of `Helicopter.fmu`'s page: what the model is, its variants, known discrepancies with
/// the paper (explained in full in the repository's `docs/MODEL.md`; the paper's
/// data in `data/`), and how to use it.
const HELICOPTER: &str = r#"<p>A linear model of the Yamaha R-50 small-scale helicopter with an LQR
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
const PLANT: &str = r#"<p>The open-loop Yamaha R-50 linear model of H. R. Dharmayanda, T. Kang,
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
const CONTROLLER: &str = r#"<p>The digital LQR flight controller for the Yamaha R-50 linear model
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
const CONTROLLER_SE: &str = r#"<p>The digital LQR flight controller of <code>HelicopterController.fmu</code>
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
const TURBULENCE: &str = r#"<p>Dryden turbulence after MIL-F-8785C / MIL-HDBK-1797, low-altitude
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

/// The title and hand-written introduction of each FMU's page.
fn introduction(model_identifier: &str) -> (&'static str, &'static str) {
    match model_identifier {
        "Helicopter" => ("Yamaha R-50 helicopter with LQR", HELICOPTER),
        "HelicopterPlant" => ("Yamaha R-50 helicopter, open-loop plant", PLANT),
        "HelicopterController" => ("digital LQR flight controller for the Yamaha R-50", CONTROLLER),
        "HelicopterControllerSE" => {
            ("the digital LQR flight controller as a Scheduled Execution partition", CONTROLLER_SE)
        }
        "Turbulence" => ("Dryden turbulence", TURBULENCE),
        _ => ("", ""),
    }
}

/// What the FMI 3.0 page says before the introduction: the introduction names
/// the FMI 2.0 functions, and FMI 3.0 has its own for the same behaviour.
const FMI3_EDITION_NOTE: &str = r#"<p>This is the FMI 3.0 edition of the FMU: the same model, the same
shared library and the same results as the FMI 2.0 edition. The notes below name the FMI 2.0
functions; in FMI 3.0 the same behaviour is reached through their FMI 3.0 counterparts
(<code>fmi3GetFMUState</code>, <code>fmi3SerializeFMUState</code>,
<code>fmi3GetDirectionalDerivative</code>, <code>fmi3UpdateDiscreteStates</code>, &hellip;), and
status <code>fmi2Error</code> is <code>fmi3Error</code>.</p>
"#;

/// The FMI 3.0 page's section on the array variables.
const FMI3_ARRAYS: &str = r#"<h2>Array variables</h2>
<p>Where the FMI 2.0 edition has one scalar per element (<code>Q[1]</code> &hellip;
<code>Q[13]</code>, <code>K[1,1]</code> &hellip; <code>K[4,13]</code>), the FMI 3.0 edition has
one array variable (<code>Q</code> with <code>&lt;Dimension start="13"/&gt;</code>, <code>K</code>
with dimensions 4 and 13). Its value reference is that of the first element in FMI 2.0; get and
set it whole, elements in row-major order (<code>K[1,1]</code>, <code>K[1,2]</code>, &hellip;,
<code>K[1,13]</code>, <code>K[2,1]</code>, &hellip;), as its <code>start</code> lists them. An
array has one unit: the weights and gains, whose unit varies with the state they weigh, declare
none (their description gives the unit of each element). A dependency on an array in
<code>ModelStructure</code> is a dependency on all its elements.</p>
"#;

/// The complete HTML page of the FMU `description` in `edition`.
pub fn index_html(description: &Description, edition: Edition) -> String {
    let identifier = description.model_identifier();
    let (title, introduction) = introduction(identifier);
    let info = description.info();
    let interfaces = match (info.model_exchange, info.co_simulation) {
        (true, _) => "Model Exchange and Co-Simulation",
        (false, true) => "Co-Simulation",
        (false, false) => "Scheduled Execution",
    };
    // The FMI 2.0 page stays as it was before FMI 3.0 came: only the FMI 3.0 title names its edition.
    let (title_suffix, edition_note, identity) = match edition {
        Edition::Fmi2 => ("", "", format!("GUID <code>{}</code>", description.guid)),
        Edition::Fmi3 => (
            " (FMI 3.0)",
            // An FMU of FMI 3.0 only has no FMI 2.0 edition to compare with.
            if description.has_fmi2() { FMI3_EDITION_NOTE } else { "" },
            format!("Instantiation token <code>{}</code>", description.fmi3.instantiation_token),
        ),
    };
    let mut html = String::new();
    // Writing into a String cannot fail.
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{identifier} FMU{title_suffix}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <h1>{identifier}: {title} ({edition} {interfaces})</h1>\n\
         {edition_note}{introduction}\n",
        edition = edition.label(),
    );
    if edition == Edition::Fmi3 {
        html.push_str(FMI3_ARRAYS);
    }
    let _ = write!(html, "<h2>Variables</h2>\n<p>{identity}, version {}.</p>\n", env!("CARGO_PKG_VERSION"));
    match edition {
        Edition::Fmi2 => html.push_str(&variable_table(description.variables.all())),
        Edition::Fmi3 => html.push_str(&fmi3_variable_table(&description.variables, &description.fmi3.variables)),
    }
    html.push_str("</body>\n</html>\n");
    html
}

/// The FMI 3.0 variables: one row per scalar or array, with the array's
/// dimensions, FMI 3.0 type names and the start values of every element.
fn fmi3_variable_table(table: &Variables, variables: &[Fmi3Variable]) -> String {
    let mut rows = String::from(
        "<table>\n<tr><th>Name</th><th>Dimensions</th><th>Causality</th><th>Type</th><th>Unit</th><th>Start</th>\
         <th>Description</th></tr>\n",
    );
    for v in variables {
        let elements: Vec<&Variable> = v.elements.iter().filter_map(|&vr| table.by_value_reference(vr)).collect();
        let Some(head) = elements.first() else { continue };
        let dimensions: Vec<String> = v.dimensions.iter().map(usize::to_string).collect();
        let unit = if elements.iter().all(|e| e.unit == head.unit) { head.unit.unwrap_or("") } else { "per element" };
        let starts: Vec<String> = elements.iter().map(|e| start(e)).collect();
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            dimensions.join(" &times; "),
            causality(head.causality),
            fmi3_value_type(head.value_type),
            escape(unit),
            escape(starts.join(" ").trim()),
            escape(&array_description(table, v)),
        );
    }
    rows.push_str("</table>\n");
    rows
}

fn fmi3_value_type(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Float64",
        ValueType::Integer => "Int32",
        ValueType::Boolean => "Boolean",
        ValueType::Enumeration(ty) => ty.name,
    }
}

fn variable_table(variables: &[Variable]) -> String {
    let mut rows = String::from(
        "<table>\n<tr><th>Name</th><th>Causality</th><th>Type</th><th>Unit</th><th>Start</th><th>Description</th></tr>\n",
    );
    for v in variables {
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            causality(v.causality),
            value_type(v.value_type),
            escape(v.unit.unwrap_or("")),
            escape(&start(v)),
            escape(&v.description),
        );
    }
    rows.push_str("</table>\n");
    rows
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn value_type(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
        ValueType::Enumeration(ty) => ty.name,
    }
}

/// Enumeration starts are shown with their item name (`2 (forward)`).
fn start(v: &Variable) -> String {
    match (v.start, v.value_type) {
        (None, _) => String::new(),
        (Some(Start::Integer(n)), ValueType::Enumeration(ty)) => match ty.item(n) {
            Some(item) => format!("{n} ({})", item.name),
            None => n.to_string(),
        },
        (Some(Start::Integer(n)), _) => n.to_string(),
        (Some(Start::Real(x)), _) => x.to_string(),
        (Some(Start::Boolean(b)), _) => b.to_string(),
    }
}

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::helicopter;

    /// The unit column of the FMI 3.0 table: an array's unit where all its
    /// elements share it (`R`: 1/rad2, `delta_max`: rad, as in the FMI 3.0
    /// modelDescription.xml), "per element" where they differ (`Q`, whose
    /// entries weigh states of different units and which declares no unit).
    #[test]
    fn fmi3_rows_name_the_shared_unit_or_say_per_element() {
        let d = helicopter();
        let html = fmi3_variable_table(&d.variables, &d.fmi3.variables);
        let row = |name: &str| {
            let head = format!("<tr><td><code>{name}</code></td>");
            html.lines().find(|l| l.starts_with(&head)).unwrap_or_else(|| panic!("no row {name}")).to_string()
        };
        assert!(row("Q").contains("<td>per element</td>"), "{}", row("Q"));
        assert!(row("R").contains("<td>1/rad2</td>"), "{}", row("R"));
        assert!(row("delta_max").contains("<td>rad</td>"), "{}", row("delta_max"));
    }
}
