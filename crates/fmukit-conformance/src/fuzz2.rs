//! The FMI 2.0 call-sequence fuzzer, as [`crate::fuzz3`] for FMI 3.0:
//! random calls judged by the model of the state machine
//! ([`crate::table2::standard`], conditions 1-6 for each variable set), with
//! illegal arguments (unknown value references, NULL arrays with n > 0,
//! wrong `nx`, freed FMU states, `communicationStepSize <= 0`, steps past
//! `stopTime`) that must be refused, and ones the text leaves to the FMU
//! (non-finite values, odd start times, huge steps, damaged serialized
//! states, another instance's FMU state) that may go either way; every
//! refused call changes nothing, every call returns in time.

use crate::describe::{FmuInfo, Ty, Val, Var};
use crate::ffi::{accepted, Instance2};
use crate::rng::Rng;
use crate::table2::{self, after, may_set, standard, F};
use crate::table3::{legal_values, other_values, Ctx, Expect};
use crate::{Kind, Options, Report, State};
use fmukit::abi::fmi2::types::Fmi2FmuState;
use fmukit::abi::fmi2::Api;
use fmukit::Status;
use std::ffi::c_char;
use std::ptr::{null, null_mut};

struct Model {
    phase: State,
    ctx: Ctx,
    stop: Option<f64>,
    tainted: bool,
    /// The model asked to end the simulation (FMI 2.0.5 §3.2.2 `terminateSimulation`,
    /// §4.2.3 `fmi2Terminated`): the importer should stop, and the text leaves
    /// further event and time calls to the FMU (they may fail).
    ended: bool,
    /// Calls left in a run of legal steps ([`crate::fuzz3::run_length`]).
    burst: usize,
    /// FMU states of this instance, with what the model knew when each was taken.
    states: Vec<(Fmi2FmuState, Saved)>,
    freed: Vec<Fmi2FmuState>,
}

/// What an FMU state restores: the phase, the experiment's start and time,
/// the stop time and whether odd values had been accepted before it.
#[derive(Debug, Clone, Copy)]
struct Saved {
    phase: State,
    ctx: Ctx,
    stop: Option<f64>,
    tainted: bool,
    ended: bool,
}

impl Model {
    fn saved(&self) -> Saved {
        // The text does not say which state fmi2SetFMUstate leaves a slave in;
        // a state taken in stepFailed restores the slave at
        // fmi2LastSuccessfulTime, with its model's end: as stepComplete, whose
        // next step the text leaves to the FMU (see `ended`).
        let phase = if self.phase == State::StepFailed { State::StepMode } else { self.phase };
        Saved { phase, ctx: self.ctx, stop: self.stop, tainted: self.tainted, ended: self.ended }
    }
    fn restore(&mut self, saved: Saved) {
        self.phase = saved.phase;
        self.ctx = saved.ctx;
        self.stop = saved.stop;
        self.tainted = saved.tainted;
        self.ended = saved.ended;
    }
}

/// The verdict on `fmi2DoStep(t, h)` beyond the state's `base`: the arguments
/// the text forbids (`communicationStepSize < 0` or NaN, a step past
/// `stopTime`), and those it leaves to the FMU (not from the FMU's time, zero,
/// huge or tiny steps, a step below the time's resolution); after the model
/// ended the simulation, any.
fn step_verdict(base: Expect, m: &Model, t: f64, h: f64) -> Expect {
    let past_stop = m.stop.is_some_and(|stop| t + h > stop * (1.0 + 1e-9) + 1e-9);
    let verdict = if h < 0.0 || h.is_nan() || past_stop {
        combine(base, Expect::Error)
    } else if t != m.ctx.time || !(1e-12..=1e3).contains(&h) || !(t + h).is_finite() || t + h == t {
        combine(base, Expect::Either)
    } else {
        base
    };
    if m.ended && verdict == Expect::Ok {
        Expect::Either
    } else {
        verdict
    }
}

/// `fmi2DoStep(t, h)`, and what it does to the model: the time moves on when
/// it succeeds; `fmi2Discard` with `fmi2Terminated` (the model ended the
/// simulation, FMI 2.0.5 §4.2.3) leaves the slave in stepFailed at
/// `fmi2LastSuccessfulTime`.
fn step(i: &Instance2, m: &mut Model, t: f64, h: f64) -> Status {
    let a = &i.api;
    // SAFETY: the instance's pointer and locals.
    unsafe {
        let status = (a.fmi2DoStep)(i.c, t, h, 0);
        if accepted(status) {
            m.ctx.time = t + h;
        } else if status == Status::Discard {
            let mut terminated = 0;
            let mut last = f64::NAN;
            (a.fmi2GetBooleanStatus)(i.c, fmukit::abi::fmi2::types::FMI2_TERMINATED, &mut terminated);
            (a.fmi2GetRealStatus)(i.c, fmukit::abi::fmi2::types::FMI2_LAST_SUCCESSFUL_TIME, &mut last);
            m.phase = State::StepFailed;
            m.ended = terminated != 0;
            if last.is_finite() {
                m.ctx.time = last;
            }
        }
        status
    }
}

fn combine(a: Expect, b: Expect) -> Expect {
    match (a, b) {
        (Expect::Error, _) | (_, Expect::Error) => Expect::Error,
        (Expect::Either, _) | (_, Expect::Either) => Expect::Either,
        _ => Expect::Ok,
    }
}

pub fn fuzz(api: Api, fmu: &FmuInfo, kind: Kind, options: &Options) -> Report {
    let mut report = Report::default();
    let Some(e) = fmu.fmi2.as_ref() else { return report };
    let me = kind == Kind::Fmi2ModelExchange;
    let head = format!("[{}, {kind}]", fmu.name);
    let seed = crate::rng::derive(options.seed, &head);
    let mut rng = Rng::new(seed);
    let new_instance = || Instance2::new(api, e, me, "fuzz");
    let Ok(mut i) = new_instance() else {
        report.fail(format!("{head} the fuzzer cannot instantiate"));
        return report;
    };
    let other = new_instance().ok();
    let mut foreign: Fmi2FmuState = null_mut();
    if let Some(o) = &other {
        // SAFETY: the other instance's pointer and a local slot.
        unsafe { (o.api.fmi2GetFMUstate)(o.c, &mut foreign) };
    }
    let fresh = || Model {
        phase: State::Instantiated,
        ctx: crate::table3::ctx(fmu),
        stop: None,
        tainted: false,
        ended: false,
        burst: 0,
        states: vec![],
        freed: vec![],
    };
    let mut m = fresh();
    let mut sequence: Vec<String> = vec!["fmi2Instantiate".into()];
    let unknown = e.unknown_vr();
    for n in 0..options.fuzz_calls {
        if rng.chance(0.004) {
            drop(std::mem::replace(
                &mut i,
                match new_instance() {
                    Ok(x) => x,
                    Err(_) => break,
                },
            ));
            m = fresh();
            sequence = vec!["fmi2Instantiate".into()];
        }
        report.calls += 1;
        let phase_before = m.phase;
        let ended_before = m.ended;
        let before = if e.fmu_states() { i.blob() } else { None };
        i.log.clear();
        let (what, expect, status) = {
            let recent = sequence.iter().rev().take(12).rev().cloned().collect::<Vec<_>>().join(", ");
            let _watch = crate::watchdog::watch(options.call_time_limit, || {
                format!("{head} seed {seed}, call {n}: … {recent}, (the next call)")
            });
            one_call(&i, fmu, kind, &mut m, &mut rng, unknown, foreign, options)
        };
        sequence.push(format!("{what} → {status:?}"));
        let wrong = match expect {
            Expect::Ok => matches!(status, Status::Error | Status::Fatal),
            Expect::Error => accepted(status),
            Expect::Either => status == Status::Fatal,
        };
        let recent = || sequence.iter().rev().take(16).rev().cloned().collect::<Vec<_>>().join(", ");
        if wrong && expect == Expect::Ok && options.is_model_error(&i.last_message()) {
            // The model's own error on the fuzzer's values: an importer goes on
            // with a fresh instance (or a saved state) after Error.
            report.model_errors += 1;
            if let Ok(x) = new_instance() {
                i = x;
                m = fresh();
                sequence = vec!["fmi2Instantiate".into()];
            }
            continue;
        }
        if wrong {
            report.fail(format!(
                "{head} fuzzer (seed {seed}, call {n}): … {} (\"{}\"); the model of FMI 2.0.5 §3.2.3/§4.2.4 says {} in {:?}",
                recent(),
                i.last_message(),
                if expect == Expect::Ok { "this call is legal (must not fail)" } else { "this call is not allowed (must return Error)" },
                m.phase
            ));
            if let Ok(x) = new_instance() {
                i = x;
                m = fresh();
                sequence = vec!["fmi2Instantiate".into()];
            }
            if report.failures.len() > 20 {
                break;
            }
            continue;
        }
        // fmi2Discard of fmi2DoStep moved the slave on to stepFailed (FMI 2.0.5 §4.2.4): not a refusal.
        let discarded_step =
            status == Status::Discard && m.phase == State::StepFailed && phase_before != State::StepFailed;
        // After the model ended the simulation the text leaves further event
        // calls to the FMU (Model Exchange): one that fails may have moved on.
        let after_end = ended_before
            && [
                "fmi2NewDiscreteStates",
                "fmi2EnterEventMode",
                "fmi2EnterContinuousTimeMode",
                "fmi2CompletedIntegratorStep",
            ]
            .contains(&what.as_str());
        if !accepted(status) && !discarded_step && !after_end {
            if let Some(before) = before {
                let after = i.blob();
                if after.as_ref() != Some(&before) {
                    report.fail(format!(
                        "{head} fuzzer (seed {seed}, call {n}): … {}: refused, but the serialized FMU state changed ({})",
                        recent(),
                        crate::describe::blob_difference(&before, after.as_deref())
                    ));
                    break;
                }
            }
        }
    }
    if let Some(o) = &other {
        // SAFETY: the other instance's own state.
        unsafe { (o.api.fmi2FreeFMUstate)(o.c, &mut foreign) };
    }
    report
}

#[allow(clippy::too_many_arguments)]
fn one_call(
    i: &Instance2,
    fmu: &FmuInfo,
    kind: Kind,
    m: &mut Model,
    rng: &mut Rng,
    unknown: u32,
    foreign: Fmi2FmuState,
    options: &Options,
) -> (String, Expect, Status) {
    let e = fmu.fmi2.as_ref().expect("FMI 2.0");
    let s = m.phase;
    let cell = |f: F| match options.deviation(&fmu.name, kind, &f.name(), s) {
        Some(d) => {
            if d.accepts {
                Expect::Ok
            } else {
                Expect::Error
            }
        }
        None => standard(f, kind, s, e).0,
    };
    let soften = |x: Expect, tainted: bool| if tainted && x == Expect::Ok { Expect::Either } else { x };
    let a = &i.api;
    // Now and then a run of legal steps to the end of the experiment (as in
    // the FMI 3.0 fuzzer): a model that ends the simulation itself is reached.
    if kind == Kind::Fmi2CoSimulation && s == State::StepMode {
        if m.burst == 0 && rng.chance(0.01) {
            m.burst = crate::fuzz3::run_length(fmu);
        }
        if m.burst > 0 {
            m.burst -= 1;
            let (t, h) = (m.ctx.time, m.ctx.step);
            let verdict = soften(step_verdict(cell(F::DoStep), m, t, h), m.tainted);
            return (format!("fmi2DoStep({t:?}, {h:?}) (a run of steps)"), verdict, step(i, m, t, h));
        }
    } else {
        m.burst = 0;
    }
    let choice = rng.below(100);
    if choice < 35 {
        let set = rng.chance(0.5);
        let Some(first) = rng.pick(&e.vars) else { return ("nothing".into(), Expect::Either, Status::Ok) };
        let ty = first.ty;
        let f = *table2::FUNCTIONS.iter().find(|f| f.value_type() == Some((ty, set))).expect("a function per type");
        let mut chosen: Vec<&Var> = vec![first];
        while rng.chance(0.3) {
            if let Some(v) = rng.pick(&e.vars).filter(|v| v.ty == ty) {
                chosen.push(v);
            }
        }
        let mut vrs: Vec<u32> = chosen.iter().map(|v| v.vr).collect();
        let mut verdict = cell(f);
        let mut note = String::new();
        if rng.chance(0.1) {
            vrs.push(unknown);
            verdict = Expect::Error;
            note = format!(" with the unknown value reference {unknown}");
        }
        let null_values = rng.chance(0.05);
        if null_values {
            verdict = Expect::Error;
            note.push_str(" and values = NULL");
        }
        let names: Vec<&str> = chosen.iter().map(|v| v.name.as_str()).collect();
        if set {
            for v in &chosen {
                verdict = combine(verdict, may_set(kind, s, v));
            }
            let mut values: Vec<Val> =
                chosen.iter().flat_map(|v| if rng.chance(0.5) { legal_values(v) } else { other_values(v) }).collect();
            let odd = rng.chance(0.15) && ty == Ty::F64;
            if odd {
                values[0] = Val::F64(*rng.pick(&[f64::NAN, f64::INFINITY, -1e300, f64::MAX]).unwrap());
                verdict = combine(verdict, Expect::Either);
            }
            values.resize(vrs.len(), values.last().cloned().unwrap_or(Val::Int(0)));
            let status = if null_values {
                // SAFETY: NULL values with n > 0: the FMU must refuse without reading.
                unsafe {
                    match ty {
                        Ty::F64 => (a.fmi2SetReal)(i.c, vrs.as_ptr(), vrs.len(), null()),
                        Ty::I32 => (a.fmi2SetInteger)(i.c, vrs.as_ptr(), vrs.len(), null()),
                        Ty::Bool => (a.fmi2SetBoolean)(i.c, vrs.as_ptr(), vrs.len(), null()),
                        _ => (a.fmi2SetString)(i.c, vrs.as_ptr(), vrs.len(), null()),
                    }
                }
            } else {
                i.set(ty, &vrs, &values)
            };
            if accepted(status) && odd {
                m.tainted = true;
            }
            return (format!("{}({names:?} = {values:?}{note})", f.name()), verdict, status);
        }
        let status = if null_values {
            // SAFETY: NULL values with n > 0: the FMU must refuse without writing.
            unsafe {
                match ty {
                    Ty::F64 => (a.fmi2GetReal)(i.c, vrs.as_ptr(), vrs.len(), null_mut()),
                    Ty::I32 => (a.fmi2GetInteger)(i.c, vrs.as_ptr(), vrs.len(), null_mut()),
                    Ty::Bool => (a.fmi2GetBoolean)(i.c, vrs.as_ptr(), vrs.len(), null_mut()),
                    _ => (a.fmi2GetString)(i.c, vrs.as_ptr(), vrs.len(), null_mut()),
                }
            }
        } else {
            i.get(ty, &vrs).0
        };
        // Initialization Mode: only outputs and initial unknowns (condition 2); others are not judged.
        if s == State::InitializationMode
            && verdict == Expect::Ok
            && chosen.iter().any(|v| v.causality != fmukit::Causality::Output)
        {
            verdict = Expect::Either;
        }
        return (format!("{}({names:?}{note})", f.name()), soften(verdict, m.tainted), status);
    }
    if choice < 50 && e.fmu_states() {
        let allowed = cell(F::GetFMUstate);
        // SAFETY (every call): the instance's pointer; tracked or deliberately bad handles.
        unsafe {
            match rng.below(5) {
                0 => {
                    let mut h = null_mut();
                    let status = (a.fmi2GetFMUstate)(i.c, &mut h);
                    if accepted(status) && !h.is_null() {
                        // The allocator may hand out a freed handle's address again.
                        m.freed.retain(|f| *f != h);
                        let saved = m.saved();
                        m.states.push((h, saved));
                    }
                    return ("fmi2GetFMUstate".into(), allowed, status);
                }
                1 if !m.states.is_empty() => {
                    let (h, saved) = m.states[rng.below(m.states.len())];
                    let status = (a.fmi2SetFMUstate)(i.c, h);
                    if accepted(status) {
                        m.restore(saved);
                    }
                    return (format!("fmi2SetFMUstate(a state taken in {:?})", saved.phase), allowed, status);
                }
                2 if !m.states.is_empty() => {
                    let (mut h, ..) = m.states.remove(rng.below(m.states.len()));
                    let freed = h;
                    let status = (a.fmi2FreeFMUstate)(i.c, &mut h);
                    if accepted(status) {
                        m.freed.push(freed);
                    }
                    return ("fmi2FreeFMUstate".into(), allowed, status);
                }
                3 => {
                    let (h, what, verdict) = match rng.below(3) {
                        0 if !m.freed.is_empty() => {
                            (m.freed[rng.below(m.freed.len())], "a freed FMU state", Expect::Error)
                        }
                        1 if !foreign.is_null() => (foreign, "another instance's FMU state", Expect::Either),
                        _ => (null_mut(), "NULL", Expect::Error),
                    };
                    return (
                        format!("fmi2SetFMUstate({what})"),
                        combine(allowed, verdict),
                        (a.fmi2SetFMUstate)(i.c, h),
                    );
                }
                _ if !m.states.is_empty() => {
                    let (h, saved) = m.states[rng.below(m.states.len())];
                    let mut size = 0;
                    let s1 = (a.fmi2SerializedFMUstateSize)(i.c, h, &mut size);
                    let mut bytes = vec![0 as c_char; size];
                    let s2 =
                        if accepted(s1) { (a.fmi2SerializeFMUstate)(i.c, h, bytes.as_mut_ptr(), size) } else { s1 };
                    if !accepted(s2) {
                        return ("fmi2SerializeFMUstate".into(), allowed, s2);
                    }
                    let damaged = rng.chance(0.5) && !bytes.is_empty();
                    if damaged {
                        let at = rng.below(bytes.len());
                        bytes[at] ^= 1 << rng.below(7);
                    }
                    let mut h2 = null_mut();
                    let status = (a.fmi2DeSerializeFMUstate)(i.c, bytes.as_ptr(), bytes.len(), &mut h2);
                    if accepted(status) && !h2.is_null() {
                        m.freed.retain(|f| *f != h2);
                        if damaged {
                            (a.fmi2FreeFMUstate)(i.c, &mut h2);
                        } else {
                            m.states.push((h2, saved));
                        }
                    }
                    let verdict = if damaged { combine(allowed, Expect::Either) } else { allowed };
                    return (
                        format!("fmi2DeSerializeFMUstate({})", if damaged { "one bit flipped" } else { "intact" }),
                        verdict,
                        status,
                    );
                }
                _ => {}
            }
        }
    }
    if choice < 70 {
        // SAFETY (every call): the instance's pointer; arrays of the lengths passed.
        unsafe {
            if kind == Kind::Fmi2CoSimulation {
                let t = if rng.chance(0.9) { m.ctx.time } else { m.ctx.time + m.ctx.step };
                let h = *rng
                    .pick(&[m.ctx.step, m.ctx.step, m.ctx.step * 2.5, 0.0, -1.0, f64::NAN, 1e300, f64::MAX, 1e-300])
                    .unwrap();
                let verdict = step_verdict(cell(F::DoStep), m, t, h);
                let status = step(i, m, t, h);
                return (format!("fmi2DoStep({t:?}, {h:?})"), soften(verdict, m.tainted), status);
            }
            if rng.chance(0.5) {
                let t = *rng.pick(&[m.ctx.time + 1e-3, m.ctx.time + 0.1, f64::NAN, m.ctx.time]).unwrap();
                let mut verdict = cell(F::SetTime);
                if t.is_nan() {
                    verdict = combine(verdict, Expect::Error);
                }
                let status = (a.fmi2SetTime)(i.c, t);
                if accepted(status) {
                    m.ctx.time = t;
                }
                return (format!("fmi2SetTime({t:?})"), verdict, status);
            }
            let nx = e.nx;
            let n = if rng.chance(0.8) { nx } else { nx + 1 };
            let mut x = vec![0.0; n.max(nx)];
            (a.fmi2GetContinuousStates)(i.c, if nx == 0 { null_mut() } else { x.as_mut_ptr() }, nx);
            let mut verdict = cell(F::SetContinuousStates);
            if n != nx {
                verdict = combine(verdict, Expect::Error);
            }
            let status = (a.fmi2SetContinuousStates)(i.c, if n == 0 { null() } else { x.as_ptr() }, n);
            return (format!("fmi2SetContinuousStates({x:?}, {n})"), verdict, status);
        }
    }
    if choice < 78 {
        let start = *rng.pick(&[0.0, m.ctx.start, -1.0, -1e300, 1e300, f64::MAX, f64::NAN]).unwrap();
        let stop_defined = rng.chance(0.3);
        let stop = if stop_defined { *rng.pick(&[start + 1.0, start + 10.0, start - 1.0]).unwrap() } else { 0.0 };
        let mut verdict = cell(F::SetupExperiment);
        if !start.is_finite() || (stop_defined && !(stop >= start)) {
            verdict = combine(verdict, Expect::Either);
        }
        // SAFETY: the instance's pointer.
        let status = unsafe { (a.fmi2SetupExperiment)(i.c, 0, 0.0, start, i32::from(stop_defined), stop) };
        if accepted(status) {
            m.ctx.start = start;
            m.ctx.time = start;
            m.stop = stop_defined.then_some(stop);
            if m.stop.is_none() && start.abs() > 1e100 {
                m.tainted = true;
            }
        }
        return (
            format!(
                "fmi2SetupExperiment(startTime = {start:?}, stopTimeDefined = {stop_defined}, stopTime = {stop:?})"
            ),
            verdict,
            status,
        );
    }
    let movers = [
        F::EnterInitializationMode,
        F::ExitInitializationMode,
        F::EnterEventMode,
        F::NewDiscreteStates,
        F::EnterContinuousTimeMode,
        F::CompletedIntegratorStep,
        F::Terminate,
    ];
    let f = if rng.chance(0.6) { *rng.pick(&movers).unwrap() } else { *rng.pick(table2::FUNCTIONS).unwrap() };
    if f == F::Reset && rng.chance(0.7) {
        return ("nothing".into(), Expect::Either, Status::Ok);
    }
    let mut verdict = cell(f);
    if matches!(f, F::ExitInitializationMode | F::NewDiscreteStates | F::DoStep | F::GetDerivatives) {
        verdict = soften(verdict, m.tainted);
    }
    if matches!(f, F::NewDiscreteStates | F::EnterEventMode | F::EnterContinuousTimeMode | F::CompletedIntegratorStep) {
        verdict = soften(verdict, m.ended);
    }
    if f == F::DoStep {
        let (t, h) = (m.ctx.time, m.ctx.step);
        let verdict = soften(step_verdict(verdict, m, t, h), m.tainted);
        return (f.name(), verdict, step(i, m, t, h));
    }
    if f == F::NewDiscreteStates {
        let (status, info) = table2::new_discrete_states(i);
        if accepted(status) && info.terminate_simulation != 0 {
            m.ended = true;
        }
        return (f.name(), verdict, status);
    }
    if f == F::CompletedIntegratorStep {
        let (mut enter, mut terminate) = (0, 0);
        // SAFETY: the instance's pointer and locals.
        let status = unsafe { (a.fmi2CompletedIntegratorStep)(i.c, 1, &mut enter, &mut terminate) };
        if accepted(status) && terminate != 0 {
            m.ended = true;
        }
        return (f.name(), verdict, status);
    }
    // The table's call of fmi2EnterInitializationMode sets the experiment up first in Instantiated
    // at the model's start time.
    let status = table2::call(i, e, kind, f, s, &m.ctx);
    if accepted(status) {
        m.phase = after(f, kind, s);
        match f {
            // table2::call restored the state it had just taken (see `Model::saved`).
            F::SetFMUstate if s == State::StepFailed => m.phase = State::StepMode,
            F::Reset => {
                *m = Model {
                    phase: State::Instantiated,
                    ctx: crate::table3::ctx(fmu),
                    stop: None,
                    tainted: false,
                    ended: false,
                    burst: 0,
                    states: std::mem::take(&mut m.states),
                    freed: std::mem::take(&mut m.freed),
                };
            }
            F::DoStep => m.ctx.time += m.ctx.step,
            // table2::call set the experiment up at the model's start time (in
            // Instantiated; after fmi2SetFMUstate to a state taken there, the
            // state's), without a stop time.
            F::EnterInitializationMode => {
                m.ctx.time = m.ctx.start;
                m.stop = None;
                m.ended = false;
                if m.ctx.start.abs() > 1e100 {
                    m.tainted = true;
                }
            }
            _ => {}
        }
    }
    (f.name(), verdict, status)
}
