//! The co-simulated system `HelicopterSystem.ssp` run by the main job's own
//! fixed-step master (issue 11 items 6 and 8), and the monolith replay it is
//! compared with.
//!
//! [`run_system`] reads the package as an importer does ([`super::ssp_reader`]),
//! loads every component's FMU through [`super::importer`], sets the `.ssv`
//! parameters, and steps a Jacobi master with libcosim's fixed-step semantics:
//! at each communication point `t_k` every output is read, transferred along
//! the connections, and then every FMU does `fmi2DoStep(t_k, h)`. So an input
//! over `[t_k, t_{k+1})` is the connected output at `t_k`, the end of step
//! `k − 1`. In initialization mode the connections are transferred as libcosim
//! does (once per component, a fixed point without direct feedthrough).
//!
//! [`run_monolith`] runs `Helicopter.fmu` with the Plant's and Controller's
//! effective parameters (`.ssv` value, else the split FMU's start value) and
//! the recorded Turbulence outputs fed to its gust inputs at the same instants.

use std::path::Path;

use super::importer::{Fmu, Instance, Scalar, VarType};
use super::model_description::ModelDescription;
use super::ssp_reader::SspSystem;

/// Every output of one component over the run.
#[derive(Debug, Clone)]
pub struct Record {
    pub component: String,
    pub names: Vec<String>,
    /// `columns[j][n]`: output `names[j]` at `time[n]`.
    pub columns: Vec<Vec<f64>>,
}

impl Record {
    pub fn column(&self, name: &str) -> Result<&[f64], String> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|j| self.columns[j].as_slice())
            .ok_or_else(|| format!("{} has no output {name:?}", self.component))
    }
}

/// One run of the split system.
pub struct SplitRun {
    pub time: Vec<f64>,
    pub records: Vec<Record>,
    /// The Controller's digital readout (delta_max, Kd, sample period, delay).
    pub controller: Option<super::scenarios::DigitalReadout>,
    /// The effective parameters of each component: `.ssv` value or start value.
    pub effective: Vec<(String, Vec<(String, Scalar)>)>,
}

impl SplitRun {
    pub fn record(&self, component: &str) -> Result<&Record, String> {
        self.records.iter().find(|r| r.component == component).ok_or_else(|| format!("no component {component}"))
    }
}

/// Real and Integer outputs of an FMU, each kind read with its own call.
struct Outputs {
    names: Vec<String>,
    real: Vec<u32>,
    integer: Vec<u32>,
}

impl Outputs {
    fn of(md: &ModelDescription) -> Outputs {
        let outputs = md.outputs();
        let real: Vec<_> = outputs.iter().filter(|v| v.var_type == VarType::Real).collect();
        let integer: Vec<_> = outputs.iter().filter(|v| v.var_type == VarType::Integer).collect();
        Outputs {
            names: real.iter().chain(&integer).map(|v| v.name.clone()).collect(),
            real: real.iter().map(|v| v.value_reference).collect(),
            integer: integer.iter().map(|v| v.value_reference).collect(),
        }
    }

    fn read(&self, instance: &Instance) -> Result<Vec<f64>, String> {
        let mut values = instance.get_reals(&self.real)?;
        values.extend(instance.get_integers(&self.integer)?.into_iter().map(f64::from));
        Ok(values)
    }
}

/// A parameter's start value from the modelDescription, typed.
fn start_value(md: &ModelDescription, name: &str) -> Option<Scalar> {
    let v = md.variable(name).ok()?;
    let text = v.start.as_deref()?;
    match v.var_type {
        VarType::Real => text.parse().ok().map(Scalar::Real),
        VarType::Integer | VarType::Enumeration => text.parse().ok().map(Scalar::Integer),
        VarType::Boolean => Some(Scalar::Boolean(text == "true" || text == "1")),
        VarType::String => None,
    }
}

/// Every parameter (and input start value) of a component as the run uses it.
fn effective_parameters(md: &ModelDescription, ssv: &[(String, Scalar)]) -> Vec<(String, Scalar)> {
    let mut out: Vec<(String, Scalar)> = md
        .variables
        .iter()
        .filter(|v| v.causality == "parameter")
        .filter_map(|v| start_value(md, &v.name).map(|s| (v.name.clone(), s)))
        .collect();
    for (name, value) in ssv {
        match out.iter_mut().find(|(n, _)| n == name) {
            Some(slot) => slot.1 = *value,
            None => out.push((name.clone(), *value)),
        }
    }
    out
}

/// Runs the system with the fixed-step Jacobi master; `work_dir` receives the unpacked FMUs.
pub fn run_system(system: &SspSystem, work_dir: &Path) -> Result<SplitRun, String> {
    let fmus: Vec<Fmu> =
        system.components.iter().map(|c| Fmu::load(&c.fmu, &work_dir.join(&c.name))).collect::<Result<_, _>>()?;
    let instances: Vec<Instance> = system
        .components
        .iter()
        .zip(&fmus)
        .map(|(c, fmu)| fmu.instantiate(&c.name, false))
        .collect::<Result<_, _>>()?;
    let index = |name: &str| {
        system.components.iter().position(|c| c.name == name).ok_or_else(|| format!("no component {name}"))
    };
    // (from component, output position in its Outputs, to component, input value reference)
    let outputs: Vec<Outputs> = fmus.iter().map(|f| Outputs::of(&f.description)).collect();
    let mut links = Vec::new();
    for c in &system.connections {
        let (from, to) = (index(&c.from.0)?, index(&c.to.0)?);
        let position = outputs[from]
            .names
            .iter()
            .position(|n| *n == c.from.1)
            .ok_or_else(|| format!("{}.{} is not an output", c.from.0, c.from.1))?;
        let target = fmus[to].description.variable(&c.to.1)?;
        if target.causality != "input" || target.var_type != VarType::Real {
            return Err(format!("{}.{} is not a Real input", c.to.0, c.to.1));
        }
        links.push((from, position, to, target.value_reference));
    }
    let transfer = |values: &[Vec<f64>]| -> Result<(), String> {
        for (to, instance) in instances.iter().enumerate() {
            let (vrs, vals): (Vec<u32>, Vec<f64>) =
                links.iter().filter(|l| l.2 == to).map(|&(from, position, _, vr)| (vr, values[from][position])).unzip();
            if !vrs.is_empty() {
                instance.set_reals(&vrs, &vals)?;
            }
        }
        Ok(())
    };
    let read_all = || -> Result<Vec<Vec<f64>>, String> {
        instances.iter().zip(&outputs).map(|(instance, o)| o.read(instance)).collect()
    };

    for (component, instance) in system.components.iter().zip(&instances) {
        for (name, value) in &component.parameters {
            instance.set_scalar(name, *value).map_err(|e| format!("{}: {e}", component.name))?;
        }
        instance.setup_experiment(system.start_time, Some(system.stop_time))?;
    }
    for instance in &instances {
        instance.enter_initialization_mode()?;
    }
    for _ in 0..instances.len() {
        transfer(&read_all()?)?;
    }
    for instance in &instances {
        instance.exit_initialization_mode()?;
    }
    let controller = instances
        .iter()
        .map(super::scenarios::digital_readout)
        .collect::<Result<Vec<_>, _>>()?
        .into_iter()
        .flatten()
        .next();

    let steps = ((system.stop_time - system.start_time) / system.step).round() as usize;
    let mut records: Vec<Record> = system
        .components
        .iter()
        .zip(&outputs)
        .map(|(c, o)| Record {
            component: c.name.clone(),
            names: o.names.clone(),
            columns: vec![Vec::with_capacity(steps + 1); o.names.len()],
        })
        .collect();
    let mut time = Vec::with_capacity(steps + 1);
    let mut keep = |time: &mut Vec<f64>, t: f64, values: &[Vec<f64>]| {
        time.push(t);
        for (record, vals) in records.iter_mut().zip(values) {
            for (column, v) in record.columns.iter_mut().zip(vals) {
                column.push(*v);
            }
        }
    };
    for n in 0..steps {
        let t = system.start_time + n as f64 * system.step;
        let values = read_all()?;
        keep(&mut time, t, &values);
        transfer(&values)?;
        for instance in &instances {
            instance.do_step(t, system.step)?;
        }
    }
    keep(&mut time, system.start_time + steps as f64 * system.step, &read_all()?);
    for instance in &instances {
        instance.terminate()?;
    }
    let effective = system
        .components
        .iter()
        .zip(&fmus)
        .map(|(c, f)| (c.name.clone(), effective_parameters(&f.description, &c.parameters)))
        .collect();
    Ok(SplitRun { time, records, controller, effective })
}

/// The monolith's settings for the split system: every effective parameter of
/// `components` that `Helicopter.fmu` has (as parameter or input, or as an
/// output whose start value is exact: an initial state set in the `.ssv`),
/// plus `controller_type = digital`; a name set differently by two
/// components is an error.
pub fn monolith_parameters(
    run: &SplitRun,
    components: &[&str],
    monolith: &ModelDescription,
) -> Result<Vec<(String, Scalar)>, String> {
    let mut out: Vec<(String, Scalar)> = Vec::new();
    for (component, parameters) in run.effective.iter().filter(|(c, _)| components.contains(&c.as_str())) {
        for (name, value) in parameters {
            let Ok(v) = monolith.variable(name) else { continue };
            let initial_state = v.causality == "output" && v.initial.as_deref() == Some("exact");
            if v.causality != "parameter" && v.causality != "input" && !initial_state {
                continue;
            }
            match out.iter().find(|(n, _)| n == name) {
                Some((_, kept)) if kept != value => {
                    return Err(format!("{component} sets {name} = {value:?}, another component {kept:?}"))
                }
                Some(_) => {}
                None => out.push((name.clone(), *value)),
            }
        }
    }
    out.push(("controller_type".into(), Scalar::Integer(monolith.enum_value("controller_type", "digital")?)));
    Ok(out)
}

/// Runs `Helicopter.fmu` with `parameters` (set before initialization), the
/// gust inputs set at each `t_n` to `gusts[k][n]`, over the split run's time grid.
pub fn run_monolith(
    fmu: &Fmu,
    parameters: &[(String, Scalar)],
    gust_names: &[&str],
    gusts: &[&[f64]],
    time: &[f64],
) -> Result<Record, String> {
    let instance = fmu.instantiate("monolith_replay", false)?;
    let outputs = Outputs::of(&fmu.description);
    let gust_vrs: Vec<u32> = gust_names.iter().map(|n| instance.vr(n, VarType::Real)).collect::<Result<_, _>>()?;
    for (name, value) in parameters {
        instance.set_scalar(name, *value).map_err(|e| format!("Helicopter.fmu: {e}"))?;
    }
    let step = time.get(1).zip(time.first()).map(|(b, a)| b - a).ok_or("fewer than two time points")?;
    let (start, stop) = (time[0], *time.last().unwrap_or(&0.0));
    instance.setup_experiment(start, Some(stop))?;
    instance.enter_initialization_mode()?;
    for (name, value) in parameters {
        if instance.get_scalar(name)? != *value {
            return Err(format!("Helicopter.fmu did not keep {name} = {value:?}"));
        }
    }
    let gusts_at = |n: usize| -> Vec<f64> { gusts.iter().map(|g| g[n]).collect() };
    instance.set_reals(&gust_vrs, &gusts_at(0))?;
    instance.exit_initialization_mode()?;
    let mut record = Record {
        component: "Helicopter".into(),
        names: outputs.names.clone(),
        columns: vec![Vec::with_capacity(time.len()); outputs.names.len()],
    };
    let keep = |record: &mut Record, values: Vec<f64>| {
        for (column, v) in record.columns.iter_mut().zip(values) {
            column.push(v);
        }
    };
    let steps = time.len() - 1;
    for n in 0..steps {
        keep(&mut record, outputs.read(&instance)?);
        instance.set_reals(&gust_vrs, &gusts_at(n))?;
        // The same communication points as the master: t_n = t_0 + n·h.
        instance.do_step(start + n as f64 * step, step)?;
    }
    keep(&mut record, outputs.read(&instance)?);
    instance.terminate()?;
    Ok(record)
}

/// How far two runs of the same states are apart.
#[derive(Debug, Clone, PartialEq)]
pub struct Agreement {
    /// Per compared output: (name, max_n |a − b| / max_n |a|, time of the max).
    pub per_output: Vec<(String, f64, f64)>,
    /// The first time and output at which a and b differ at all (not bit-identical).
    pub first_difference: Option<(f64, String, f64)>,
}

impl Agreement {
    pub fn worst(&self) -> (String, f64, f64) {
        self.per_output.iter().cloned().fold((String::new(), 0.0, 0.0), |m, x| if x.1 > m.1 { x } else { m })
    }
}

pub fn compare(a: &Record, b: &Record, names: &[&str], time: &[f64]) -> Result<Agreement, String> {
    let mut per_output = Vec::new();
    let mut first: Option<(usize, String, f64)> = None;
    for name in names {
        let (x, y) = (a.column(name)?, b.column(name)?);
        if x.len() != y.len() {
            return Err(format!("{name}: {} against {} samples", x.len(), y.len()));
        }
        let scale = x.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        let (worst, at) = x.iter().zip(y).enumerate().fold((0.0, 0), |(m, k), (n, (p, q))| {
            let d = (p - q).abs();
            if d > m {
                (d, n)
            } else {
                (m, k)
            }
        });
        per_output.push((name.to_string(), if scale > 0.0 { worst / scale } else { worst }, time[at]));
        if let Some(n) = x.iter().zip(y).position(|(p, q)| p != q) {
            if first.as_ref().is_none_or(|f| n < f.0) {
                first = Some((n, name.to_string(), (x[n] - y[n]).abs()));
            }
        }
    }
    Ok(Agreement { per_output, first_difference: first.map(|(n, name, d)| (time[n], name, d)) })
}
