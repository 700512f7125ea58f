//! Whole Co-Simulation runs: the start values, the DefaultExperiment's
//! steps (at most [`crate::Options::max_steps`]), every variable read after
//! every step. Two checks use them:
//!
//! - [`threads`]: instances on several threads at once give the results of
//!   one run after another, bit for bit (FMI 2.0.5 §2.1.5 and FMI 3.0.2
//!   §2.3.1: instances are independent; only one instance must not be called
//!   from two threads at once);
//! - [`editions`]: where an FMU exists in both editions, the FMI 2.0 and the
//!   FMI 3.0 run give the same value of every variable both declare, bit for
//!   bit, matched by name (a run of FMI 2.0 scalars `Q[i]` is the FMI 3.0
//!   array `Q`, element by element).

use crate::describe::{FmuInfo, Ty, Val};
use crate::ffi::{accepted, Instance2, Instance3, Make3};
use crate::{Options, Report};
use fmukit::Status;
use std::collections::BTreeMap;

/// Every variable's values (by element name) after each step.
pub type Trace = Vec<BTreeMap<String, Val>>;

fn plan(fmu: &FmuInfo, options: &Options) -> (f64, f64, usize) {
    let (start, stop, step) = fmu.experiment.unwrap_or((0.0, 1.0, 0.01));
    let step = if step > 0.0 { step } else { (stop - start) / 100.0 };
    let n = (((stop - start) / step).round().max(1.0) as usize).min(options.max_steps);
    (start, step, n)
}

/// The FMI 2.0 Co-Simulation run.
pub fn run2(api: fmukit::abi::fmi2::Api, fmu: &FmuInfo, options: &Options) -> Result<Trace, String> {
    let e = fmu.fmi2.as_ref().ok_or("no FMI 2.0")?;
    let i = Instance2::new(api, e, false, "run")?;
    let (start, h, n) = plan(fmu, options);
    let a = &i.api;
    let fail = |what: &str| format!("{what}: {}", i.last_message());
    // SAFETY: the instance's pointer.
    unsafe {
        if !accepted((a.fmi2SetupExperiment)(i.c, 0, 0.0, start, 0, 0.0))
            || !accepted((a.fmi2EnterInitializationMode)(i.c))
            || !accepted((a.fmi2ExitInitializationMode)(i.c))
        {
            return Err(fail("initialization"));
        }
    }
    let mut trace = Vec::with_capacity(n);
    for k in 0..n {
        let t = start + k as f64 * h;
        // SAFETY: the instance's pointer.
        let status = unsafe { (a.fmi2DoStep)(i.c, t, h, 1) };
        // A model that ends the simulation itself: fmi2Discard, then
        // fmi2GetBooleanStatus(fmi2Terminated) is true (FMI 2.0.5 §4.2.3); the
        // values at the end are read (the column stepFailed, condition 8, §4.2.4).
        let ended = status == Status::Discard && terminated(&i);
        if !accepted(status) && !ended {
            return Err(fail(&format!("fmi2DoStep({t}, {h})")));
        }
        let mut values = BTreeMap::new();
        for v in &e.vars {
            let (status, got) = i.get(v.ty, &[v.vr]);
            if accepted(status) {
                values.insert(v.name.clone(), got[0].clone());
            }
        }
        trace.push(values);
        if ended {
            break;
        }
    }
    Ok(trace)
}

/// `fmi2GetBooleanStatus(fmi2Terminated)` after an `fmi2Discard`.
fn terminated(i: &Instance2) -> bool {
    let mut value = 0;
    // SAFETY: the instance's pointer and a local.
    let status = unsafe { (i.api.fmi2GetBooleanStatus)(i.c, fmukit::abi::fmi2::types::FMI2_TERMINATED, &mut value) };
    accepted(status) && value != 0
}

/// The FMI 3.0 Co-Simulation run (eventModeUsed = false).
pub fn run3(api: fmukit::abi::fmi3::Api, fmu: &FmuInfo, options: &Options) -> Result<Trace, String> {
    let e = fmu.fmi3.as_ref().ok_or("no FMI 3.0")?;
    let i = Instance3::new(api, e, Make3::CoSimulation { event_mode: false, early_return: false }, "run", false)?;
    let (start, h, n) = plan(fmu, options);
    let a = &i.api;
    // SAFETY: the instance's pointer.
    unsafe {
        if !accepted((a.fmi3EnterInitializationMode)(i.c, 0, 0.0, start, 0, 0.0))
            || !accepted((a.fmi3ExitInitializationMode)(i.c))
        {
            return Err("initialization failed".into());
        }
    }
    let mut trace = Vec::with_capacity(n);
    for k in 0..n {
        let t = start + k as f64 * h;
        let (status, _, ended, _, _) = i.do_step(t, h);
        if !accepted(status) {
            return Err(format!("fmi3DoStep({t}, {h}) failed: {}", i.last_message()));
        }
        let mut values = BTreeMap::new();
        for v in e.vars.iter().filter(|v| v.ty != Ty::Clock) {
            let (status, got) = i.get(v.ty, &[v.vr], v.n);
            if accepted(status) {
                for (name, value) in v.element_names().into_iter().zip(got) {
                    values.insert(name, value);
                }
            }
        }
        trace.push(values);
        // "terminateSimulation = fmi3True: the FMU requests to stop the simulation" (FMI 3.0.2 §4.2.1).
        if ended {
            break;
        }
    }
    Ok(trace)
}

/// The first difference of two traces, bit for bit.
fn first_difference(a: &Trace, b: &Trace, only_shared: bool) -> Option<String> {
    if a.len() != b.len() {
        return Some(format!("{} steps against {}", a.len(), b.len()));
    }
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        for (name, value) in x {
            match y.get(name) {
                Some(other) if value.same(other) => {}
                Some(other) => return Some(format!("after step {}: {name} = {value:?} against {other:?}", k + 1)),
                None if only_shared => {}
                None => return Some(format!("after step {}: {name} is missing", k + 1)),
            }
        }
    }
    None
}

/// Instances on several threads at once against one after another.
pub fn threads(export: &fmukit::Export, fmu: &FmuInfo, options: &Options) -> Report {
    let mut report = Report::default();
    let runs: Vec<(&str, Box<dyn Fn() -> Result<Trace, String> + Sync>)> = {
        let mut runs: Vec<(&str, Box<dyn Fn() -> Result<Trace, String> + Sync>)> = Vec::new();
        let (api2, api3) = (export.fmi2, export.fmi3);
        if fmu.fmi2.as_ref().is_some_and(|e| e.co_simulation.is_some()) {
            let f = fmu.clone();
            let o = options.clone();
            runs.push(("FMI 2.0 Co-Simulation", Box::new(move || run2(api2, &f, &o))));
        }
        if fmu.fmi3.as_ref().is_some_and(|e| e.co_simulation.is_some()) {
            let f = fmu.clone();
            let o = options.clone();
            runs.push(("FMI 3.0 Co-Simulation", Box::new(move || run3(api3, &f, &o))));
        }
        runs
    };
    for (name, run) in &runs {
        report.cells += 1;
        let reference = match run() {
            Ok(t) => t,
            Err(e) => {
                report.fail(format!("[{}, {name}] the DefaultExperiment run fails: {e}", fmu.name));
                continue;
            }
        };
        let results: Vec<Result<Trace, String>> = std::thread::scope(|scope| {
            let handles: Vec<_> = (0..options.threads.max(2)).map(|_| scope.spawn(run)).collect();
            handles.into_iter().map(|h| h.join().unwrap_or_else(|_| Err("the thread panicked".into()))).collect()
        });
        for (k, result) in results.into_iter().enumerate() {
            match result {
                Ok(trace) => {
                    if let Some(d) = first_difference(&reference, &trace, false) {
                        report.fail(format!(
                            "[{}, {name}] thread {k} of {} running at once differs from the run alone: {d} (instances must be independent, FMI 2.0.5 §2.1.5, FMI 3.0.2 §2.3.1)",
                            fmu.name,
                            options.threads
                        ));
                    }
                }
                Err(e) => {
                    report.fail(format!("[{}, {name}] thread {k}: the run fails when runs go at once: {e}", fmu.name))
                }
            }
        }
    }
    report
}

/// The FMI 2.0 run against the FMI 3.0 run.
pub fn editions(export: &fmukit::Export, fmu: &FmuInfo, options: &Options) -> Report {
    let mut report = Report::default();
    let both = fmu.fmi2.as_ref().is_some_and(|e| e.co_simulation.is_some())
        && fmu.fmi3.as_ref().is_some_and(|e| e.co_simulation.is_some());
    if !both {
        return report;
    }
    report.cells += 1;
    match (run2(export.fmi2, fmu, options), run3(export.fmi3, fmu, options)) {
        (Ok(a), Ok(b)) => {
            let shared = a.first().map(|x| x.keys().filter(|k| b[0].contains_key(*k)).count()).unwrap_or(0);
            if shared == 0 {
                report.fail(format!("[{}] FMI 2.0 and FMI 3.0 share no variable name", fmu.name));
            } else if let Some(d) = first_difference(&a, &b, true) {
                report.fail(format!(
                    "[{}] the DefaultExperiment's Co-Simulation run in FMI 2.0 and in FMI 3.0 differ {d} (FMI 2.0 against FMI 3.0; the same model must give the same values bit for bit)",
                    fmu.name
                ));
            }
        }
        (Err(e), _) | (_, Err(e)) => report.fail(format!("[{}] a DefaultExperiment run fails: {e}", fmu.name)),
    }
    report
}
