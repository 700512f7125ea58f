//! The paper's experiments (issue 4), each driven through the FMU's C API as an
//! importer would: instantiate, set parameters, setup experiment, initialise,
//! then per step set the inputs, `fmi2DoStep(t, h)` and read every output.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;

use super::importer::{Fmu, Instance};
use heli_fmu::sim::noise::TYPICAL_SENSOR_NOISE;

/// Communication step of every scenario (the FMU's DefaultExperiment step).
pub const STEP: f64 = 0.01;

/// A parameter value, set after instantiation and before initialisation.
#[derive(Debug, Clone, Copy)]
pub enum Param {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    /// An enumeration item, by name (looked up in the modelDescription).
    Enum(&'static str),
}

/// An input signal over time.
#[derive(Debug, Clone)]
pub enum Input {
    Constant(f64),
    /// `value` for `0 ≤ t < until`, 0 afterwards.
    Pulse {
        value: f64,
        until: f64,
    },
    /// The full "1-cosine" discrete gust of MIL-F-8785C (§3.7.4), in time:
    /// `(peak/2)(1 − cos(2π (t − start)/duration))` for `start ≤ t ≤ start + duration`,
    /// 0 outside. The standard's ramp `(V_m/2)(1 − cos(π x/d_m))` over
    /// `0 ≤ x ≤ d_m` followed by its mirror image: gust length `2 d_m`, here
    /// `duration = 2 d_m / V`.
    OneMinusCosine {
        peak: f64,
        start: f64,
        duration: f64,
    },
    /// One value per communication point `t_n = n·h` (held over `[t_n, t_n + h)`),
    /// the last one held after the end.
    Sampled(Arc<[f64]>),
}

impl Input {
    pub fn at(&self, t: f64) -> f64 {
        match self {
            Input::Constant(v) => *v,
            // Half a step of slack: t = n·h carries rounding, and the pulse must
            // end exactly at the communication point nearest `until`.
            Input::Pulse { value, until } => {
                if t < until - 0.5 * STEP {
                    *value
                } else {
                    0.0
                }
            }
            Input::OneMinusCosine { peak, start, duration } => {
                let tau = t - start;
                if (0.0..=*duration).contains(&tau) {
                    0.5 * peak * (1.0 - (2.0 * std::f64::consts::PI * tau / duration).cos())
                } else {
                    0.0
                }
            }
            Input::Sampled(values) => {
                if !t.is_finite() {
                    return values.last().copied().unwrap_or(0.0);
                }
                let n = ((t / STEP).round().max(0.0) as usize).min(values.len().saturating_sub(1));
                values.get(n).copied().unwrap_or(0.0)
            }
        }
    }
}

/// Measurement-noise standard deviations per state (stated in the report):
/// a small UAV's sensors, [`TYPICAL_SENSOR_NOISE`].
pub const NOISE_STD: [f64; 13] = TYPICAL_SENSOR_NOISE;

/// Seed of the FMU's noise generator in the noisy runs.
pub const NOISE_SEED: i32 = 1;

/// One run of the FMU.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// File stem of its CSV and PNG: explanatory, unique.
    pub id: String,
    /// Figure title and report heading.
    pub title: String,
    pub stop_time: f64,
    pub parameters: Vec<(&'static str, Param)>,
    pub inputs: Vec<(&'static str, Input)>,
}

impl Scenario {
    pub fn new(id: &str, title: &str, stop_time: f64) -> Self {
        Scenario { id: id.into(), title: title.into(), stop_time, parameters: Vec::new(), inputs: Vec::new() }
    }

    pub fn param(mut self, name: &'static str, value: Param) -> Self {
        self.parameters.push((name, value));
        self
    }

    pub fn input(mut self, name: &'static str, value: Input) -> Self {
        self.inputs.push((name, value));
        self
    }

    /// Measurement noise on, with [`NOISE_STD`].
    pub fn with_noise(mut self) -> Self {
        // The default seed, set explicitly so the report can name it.
        self.parameters.push(("noise_seed", Param::Integer(NOISE_SEED)));
        for (name, sigma) in NOISE_NAMES.iter().zip(NOISE_STD) {
            self.parameters.push((name, Param::Real(sigma)));
        }
        self
    }

    pub fn has_noise(&self) -> bool {
        self.parameters.iter().any(|(n, p)| n.starts_with("noise_std[") && matches!(p, Param::Real(s) if *s != 0.0))
    }

    /// The same run without measurement noise (parameters `noise_std[*]` dropped,
    /// so they stay at their default 0).
    pub fn without_noise(&self, id: &str, stop_time: f64) -> Scenario {
        let base = self.title.trim_end_matches(", noise on");
        Scenario {
            id: id.into(),
            title: if stop_time == self.stop_time {
                format!("{base} (noise off)")
            } else {
                format!("{base} (noise off, {stop_time} s)")
            },
            stop_time,
            parameters: self.parameters.iter().filter(|(n, _)| !n.starts_with("noise_")).copied().collect(),
            inputs: self.inputs.clone(),
        }
    }

    /// The tracking law item in force (the FMU's default is feedforward).
    pub fn law(&self) -> &'static str {
        self.parameters
            .iter()
            .find_map(|(n, p)| match (n, p) {
                (&"tracking", Param::Enum(item)) => Some(*item),
                _ => None,
            })
            .unwrap_or("feedforward")
    }

    /// Whether the LQR acts (the FMU's default is true).
    pub fn controller_enabled(&self) -> bool {
        !self.parameters.iter().any(|(n, p)| *n == "controller_enabled" && matches!(p, Param::Boolean(false)))
    }

    /// Value of a constant input (the command), 0 if the scenario leaves it unset.
    pub fn command(&self, name: &str) -> f64 {
        self.inputs
            .iter()
            .find(|(n, _)| *n == name)
            .filter(|(_, i)| matches!(i, Input::Constant(_) | Input::Pulse { .. }))
            .map(|(_, i)| i.at(f64::INFINITY))
            .unwrap_or(0.0)
    }

    /// Human-readable list of what the scenario sets.
    pub fn settings(&self) -> String {
        let mut s = String::new();
        for (name, p) in &self.parameters {
            if name.starts_with("noise_") {
                continue;
            }
            let v = match p {
                Param::Real(v) => format!("{v}"),
                Param::Integer(v) => format!("{v}"),
                Param::Boolean(v) => format!("{v}"),
                Param::Enum(v) => (*v).to_string(),
            };
            let _ = write!(s, "`{name} = {v}`, ");
        }
        if self.has_noise() {
            let _ = write!(s, "`noise_std[1..13]` as in §5, `noise_seed = {NOISE_SEED}`, ");
        }
        for (name, i) in &self.inputs {
            let _ = match i {
                Input::Constant(v) => write!(s, "`{name} = {}`, ", describe_value(name, *v)),
                Input::Pulse { value, until } => {
                    write!(s, "`{name} = {}` for 0 ≤ t < {until} s, then 0, ", describe_value(name, *value))
                }
                Input::OneMinusCosine { peak, start, duration } => write!(
                    s,
                    "`{name}` a 1-cosine gust of peak {peak} at t = {} s ({start} ≤ t ≤ {} s), ",
                    start + 0.5 * duration,
                    start + duration
                ),
                Input::Sampled(_) => write!(s, "`{name}` sampled at every communication point, "),
            };
        }
        let _ = write!(s, "{} s, h = {STEP} s", self.stop_time);
        s
    }
}

fn describe_value(name: &str, v: f64) -> String {
    if name.starts_with("pilot_") || name == "phi_ref" || name == "theta_ref" {
        format!("{:.4} rad ({}°)", v, (v.to_degrees() * 1e6).round() / 1e6)
    } else {
        format!("{v}")
    }
}

const NOISE_NAMES: [&str; 13] = [
    "noise_std[1]",
    "noise_std[2]",
    "noise_std[3]",
    "noise_std[4]",
    "noise_std[5]",
    "noise_std[6]",
    "noise_std[7]",
    "noise_std[8]",
    "noise_std[9]",
    "noise_std[10]",
    "noise_std[11]",
    "noise_std[12]",
    "noise_std[13]",
];

/// Scenario 1 (Fig. 3): open loop, forward flight, 3° collective for 5 s.
pub fn open_loop() -> Scenario {
    Scenario::new("s1_open_loop_forward", "Scenario 1: open loop, forward flight, 3° collective pulse (0-5 s)", 10.0)
        .param("flight_condition", Param::Enum("forward"))
        .param("controller_enabled", Param::Boolean(false))
        .input("pilot_col", Input::Pulse { value: 3f64.to_radians(), until: 5.0 })
}

/// The paper's forward-flight command (Section 4): u = 10 ft/s, θ = 3°, φ = 1.5°.
fn forward_command(s: Scenario) -> Scenario {
    s.input("u_ref", Input::Constant(10.0))
        .input("theta_ref", Input::Constant(3f64.to_radians()))
        .input("phi_ref", Input::Constant(1.5f64.to_radians()))
}

/// Scenario 2 (Figs 8-15): the paper's command under the paper's law, noise on.
pub fn forward_state_error() -> Scenario {
    forward_command(Scenario::new(
        "s2_forward_state_error",
        "Scenario 2: forward flight, state-error law, noise on",
        20.0,
    ))
    .param("flight_condition", Param::Enum("forward"))
    .param("tracking", Param::Enum("state_error"))
    .with_noise()
}

/// Scenario 3: the same command under the feedforward law, 60 s, noise on.
pub fn forward_feedforward() -> Scenario {
    forward_command(Scenario::new(
        "s3_forward_feedforward",
        "Scenario 3: forward flight, feedforward law, noise on",
        60.0,
    ))
    .param("flight_condition", Param::Enum("forward"))
    .param("tracking", Param::Enum("feedforward"))
    .with_noise()
}

/// Scenario 3 without noise and with every parameter at its default
/// (forward, paper, feedforward, noise off): the inputs alone define it, so fmpy
/// can replay it from `Helicopter_in.csv` for the cross-check.
pub fn forward_feedforward_clean() -> Scenario {
    forward_command(Scenario::new(
        "s3_forward_feedforward_noise_off",
        "Scenario 3: forward flight, feedforward law (noise off, default parameters)",
        60.0,
    ))
}

/// Scenario 4 (Figs 16-19): axial flight, climb at 10 ft/s (w is positive down).
pub fn axial_climb(law: &'static str) -> Scenario {
    let (id, name) = match law {
        "state_error" => ("s4_axial_climb_state_error", "state-error"),
        _ => ("s4_axial_climb_feedforward", "feedforward"),
    };
    Scenario::new(id, &format!("Scenario 4: axial flight, climb 10 ft/s, {name} law, noise on"), 20.0)
        .param("flight_condition", Param::Enum("axial"))
        .param("tracking", Param::Enum(law))
        .input("w_ref", Input::Constant(-10.0))
        .with_noise()
}

/// Time series of one run: time plus every output, named as in the modelDescription.
#[derive(Debug, Clone)]
pub struct Trace {
    pub scenario: Scenario,
    pub names: Vec<String>,
    pub time: Vec<f64>,
    /// `columns[k][n]`: output `names[k]` at `time[n]`.
    pub columns: Vec<Vec<f64>>,
    /// The inputs as set at each time (`scenario.inputs` order).
    pub input_columns: Vec<Vec<f64>>,
    /// What the FMU reported of its digital controller (`None` for the continuous one).
    pub digital: Option<DigitalReadout>,
}

/// Calculated and fixed parameters of the digital controller, read from the FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct DigitalReadout {
    /// `delta_max[1..4]` (rad).
    pub delta_max: [f64; 4],
    /// `actuator_limits`: whether the applied controls saturate at ±delta_max.
    pub limits_on: bool,
    /// `Kd[i,j]`, `c_k = −Kd [x_k; c_(k−1)]` (4×17).
    pub kd: [[f64; 17]; 4],
    pub sample_period: f64,
    pub control_delay: i32,
}

impl Trace {
    pub fn column(&self, name: &str) -> Result<&[f64], String> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|k| self.columns[k].as_slice())
            .ok_or_else(|| format!("no output named {name:?}"))
    }

    /// Final value of an output.
    pub fn last(&self, name: &str) -> Result<f64, String> {
        Ok(*self.column(name)?.last().ok_or("empty trace")?)
    }

    /// CSV: quoted names as in the modelDescription, time first, no units.
    /// `every` keeps every n-th row (1 = all).
    pub fn to_csv(&self, every: usize) -> String {
        csv(&self.time, &self.names, &self.columns, every)
    }

    /// The input file fmpy reads: time plus the inputs that the scenario sets.
    pub fn inputs_csv(&self) -> String {
        let names: Vec<String> = self.scenario.inputs.iter().map(|(n, _)| n.to_string()).collect();
        csv(&self.time, &names, &self.input_columns, 1)
    }
}

fn csv(time: &[f64], names: &[String], columns: &[Vec<f64>], every: usize) -> String {
    let mut out = String::from("\"time\"");
    for n in names {
        let _ = write!(out, ",\"{n}\"");
    }
    out.push('\n');
    for (i, t) in time.iter().enumerate() {
        // Keep the last row whatever the thinning: the end of the run matters.
        if i % every != 0 && i + 1 != time.len() {
            continue;
        }
        // Round-trip exact, shortest form: t = n·h is written as 0.01, 0.02, …
        let _ = write!(out, "{}", round_time(*t));
        for c in columns {
            let _ = write!(out, ",{}", c[i]);
        }
        out.push('\n');
    }
    out
}

/// `n·h` printed as the decimal the user expects (0.07, not 0.07000000000000001).
fn round_time(t: f64) -> f64 {
    (t * 1e9).round() / 1e9
}

/// Runs one scenario through the FMU and returns what it measured.
pub fn run(fmu: &Fmu, scenario: &Scenario) -> Result<Trace, String> {
    let instance = fmu.instantiate(&scenario.id, false)?;
    // Real outputs first, then the Integer ones (saturated_channels), each read with its own call.
    let output_variables = fmu.description.outputs();
    let (real_outputs, integer_outputs): (Vec<&super::model_description::Variable>, Vec<_>) =
        output_variables.iter().partition(|v| v.var_type == super::importer::VarType::Real);
    let outputs: Vec<String> = real_outputs.iter().chain(&integer_outputs).map(|v| v.name.clone()).collect();
    let real_vrs: Vec<u32> = real_outputs.iter().map(|v| v.value_reference).collect();
    let integer_vrs: Vec<u32> = integer_outputs.iter().map(|v| v.value_reference).collect();
    let input_vrs: Vec<u32> = scenario
        .inputs
        .iter()
        .map(|(n, _)| instance.vr(n, super::importer::VarType::Real))
        .collect::<Result<_, String>>()?;

    // Parameters before initialisation (they are fixed afterwards).
    for (name, value) in &scenario.parameters {
        set_param(&instance, name, *value)?;
    }
    instance.setup_experiment(0.0, Some(scenario.stop_time))?;
    instance.enter_initialization_mode()?;
    for (name, value) in &scenario.parameters {
        verify_param(&instance, name, *value)?;
    }
    // Inputs in initialisation mode too, so the outputs at t = 0 (the applied
    // controls) already see the command, as in fmpy.
    let set_inputs = |t: f64| -> Result<(), String> {
        let values: Vec<f64> = scenario.inputs.iter().map(|(_, i)| i.at(t)).collect();
        instance.set_reals(&input_vrs, &values)
    };
    set_inputs(0.0)?;
    instance.exit_initialization_mode()?;
    let digital = digital_readout(&instance)?;

    let steps = (scenario.stop_time / STEP).round() as usize;
    let mut trace = Trace {
        scenario: scenario.clone(),
        names: outputs.clone(),
        time: Vec::with_capacity(steps + 1),
        columns: vec![Vec::with_capacity(steps + 1); outputs.len()],
        input_columns: vec![Vec::with_capacity(steps + 1); scenario.inputs.len()],
        digital,
    };
    let record = |trace: &mut Trace, t: f64| -> Result<(), String> {
        let mut values = instance.get_reals(&real_vrs)?;
        values.extend(instance.get_integers(&integer_vrs)?.into_iter().map(f64::from));
        trace.time.push(t);
        for (c, v) in trace.columns.iter_mut().zip(values) {
            c.push(v);
        }
        // The input row of time t is the value applied from t on.
        for (c, (_, i)) in trace.input_columns.iter_mut().zip(&scenario.inputs) {
            c.push(i.at(t));
        }
        Ok(())
    };
    record(&mut trace, 0.0)?;
    for n in 0..steps {
        // t = n·h, not a running sum, so the communication points carry no drift.
        let t = n as f64 * STEP;
        set_inputs(t)?;
        instance.do_step(t, STEP)?;
        record(&mut trace, (n + 1) as f64 * STEP)?;
    }
    instance.terminate()?;
    Ok(trace)
}

/// The digital controller's settings and `Kd`, if the FMU has one and it acts.
pub fn digital_readout(instance: &Instance) -> Result<Option<DigitalReadout>, String> {
    let md = instance.description();
    let digital = if md.variable("controller_type").is_ok() {
        instance.get_enum("controller_type")? == instance.enum_value("controller_type", "digital")?
            && instance.get_boolean("controller_enabled")?
    } else {
        // HelicopterController.fmu: digital by construction.
        md.variable("Kd[1,1]").is_ok()
    };
    if !digital {
        return Ok(None);
    }
    let mut delta_max = [0.0; 4];
    for (j, v) in delta_max.iter_mut().enumerate() {
        *v = instance.get_real(&format!("delta_max[{}]", j + 1))?;
    }
    let mut kd = [[0.0; 17]; 4];
    for (i, row) in kd.iter_mut().enumerate() {
        for (j, k) in row.iter_mut().enumerate() {
            *k = instance.get_real(&format!("Kd[{},{}]", i + 1, j + 1))?;
        }
    }
    Ok(Some(DigitalReadout {
        delta_max,
        limits_on: instance.get_boolean("actuator_limits")?,
        kd,
        sample_period: instance.get_real("sample_period")?,
        control_delay: instance.get_integer("control_delay")?,
    }))
}

pub(crate) fn set_param(instance: &Instance, name: &str, value: Param) -> Result<(), String> {
    match value {
        Param::Real(v) => instance.set_real(name, v),
        Param::Integer(v) => instance.set_integer(name, v),
        Param::Boolean(v) => instance.set_boolean(name, v),
        Param::Enum(item) => instance.set_enum(name, item),
    }
}

/// Reads a parameter back (allowed from initialisation mode on): a value the
/// FMU silently ignored would make every later number describe another experiment.
fn verify_param(instance: &Instance, name: &str, value: Param) -> Result<(), String> {
    let kept = match value {
        Param::Real(v) => instance.get_real(name)? == v,
        Param::Integer(v) => instance.get_integer(name)? == v,
        Param::Boolean(v) => instance.get_boolean(name)? == v,
        Param::Enum(item) => instance.get_enum(name)? == instance.enum_value(name, item)?,
    };
    if kept {
        Ok(())
    } else {
        Err(format!("the FMU did not keep {name} = {value:?}"))
    }
}

/// Reads the calculated parameters of one configuration (no stepping):
/// `K[i,j]`, `eig_re[k]`, `eig_im[k]`.
pub struct Calculated {
    pub gain: [[f64; 13]; 4],
    pub eigenvalues: Vec<(f64, f64)>,
}

pub fn calculated(fmu: &Fmu, flight: &'static str, variant: &'static str) -> Result<Calculated, String> {
    let instance = fmu.instantiate(&format!("calculated_{flight}_{variant}"), false)?;
    instance.set_enum("flight_condition", flight)?;
    instance.set_enum("model_variant", variant)?;
    instance.setup_experiment(0.0, None)?;
    instance.enter_initialization_mode()?;
    instance.exit_initialization_mode()?;
    let mut gain = [[0.0; 13]; 4];
    for (i, row) in gain.iter_mut().enumerate() {
        for (j, k) in row.iter_mut().enumerate() {
            *k = instance.get_real(&format!("K[{},{}]", i + 1, j + 1))?;
        }
    }
    let mut eigenvalues = Vec::with_capacity(13);
    for k in 1..=13 {
        eigenvalues.push((instance.get_real(&format!("eig_re[{k}]"))?, instance.get_real(&format!("eig_im[{k}]"))?));
    }
    instance.terminate()?;
    Ok(Calculated { gain, eigenvalues })
}

/// Writes `<out_dir>/<id>.csv` and returns its path.
pub fn write_csv(trace: &Trace, out_dir: &Path) -> Result<std::path::PathBuf, String> {
    let path = out_dir.join(format!("{}.csv", trace.scenario.id));
    std::fs::write(&path, trace.to_csv(1)).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}
