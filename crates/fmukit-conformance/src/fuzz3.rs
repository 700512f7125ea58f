//! The FMI 3.0 call-sequence fuzzer: seeded random calls on one instance,
//! with legal and illegal arguments, judged by a model of the state machine
//! beside the FMU ([`crate::table3::standard`] for the state, the argument
//! rules below for the rest). A call the model forbids must return Error, a
//! legal one must not; every refused call leaves the serialized FMU state
//! byte for byte; every call runs under the time limit.
//!
//! Argument rules (FMI 3.0.2 §2.2.3: "When detecting illegal arguments … the
//! FMU must return fmi3Error"): a value reference no variable has, an array
//! element's own value reference (not an FMI 3.0 variable), a variable of
//! another type, `nValues` other than the sum of the variables' elements, a
//! NULL array with n > 0, `nContinuousStates` other than the FMU's, a freed
//! FMU state, `communicationStepSize <= 0` or NaN (§4.2.1: "must be > 0.0"),
//! a step past `stopTime` (§2.3.2: "the FMU has to return fmi3Error"), and
//! `fmi3SetTime` before the last event or NaN (§3.2.1) are illegal. Non-finite
//! and out-of-range values, start times from -1e300 to DBL_MAX, huge steps,
//! a foreign FMU state and damaged serialized bytes may be accepted or
//! refused (the text leaves them to the FMU), but must return in time and,
//! if refused, change nothing.

use crate::describe::{EditionInfo, FmuInfo, Ty, Val, Var};
use crate::ffi::{accepted, Instance3};
use crate::rng::Rng;
use crate::table3::{self, after, legal_values, make, may_set, standard, Ctx, Expect, F};
use crate::{Kind, Options, Report, State};
use fmukit::abi::fmi3::types::Fmi3FmuState;
use fmukit::abi::fmi3::Api;
use fmukit::{IntervalVariability, Status};
use std::collections::BTreeMap;
use std::ptr::{null, null_mut};

/// What the model beside the FMU knows.
struct Model {
    phase: State,
    ctx: Ctx,
    stop: Option<f64>,
    /// The time of the last fmi3EnterEventMode (ME: fmi3SetTime must not go before it).
    last_event: f64,
    /// A value accepted that the text leaves to the FMU (non-finite, out of range):
    /// from then on the model's computations may fail, so legal calls may fail too.
    tainted: bool,
    /// Where Reconfiguration Mode was entered from (fmi3ExitConfigurationMode returns there).
    reconfigured_from: State,
    /// The FMU asked to end the simulation (`terminateSimulation` of fmi3DoStep,
    /// fmi3UpdateDiscreteStates or fmi3CompletedIntegratorStep: "the FMU requests
    /// to stop the simulation", FMI 3.0.2 §2.3.5, §3.2.1, §4.2.1): the importer
    /// should stop, and the text leaves further steps and events to the FMU.
    ended: bool,
    /// Calls left in a run of legal steps ([`run_length`]).
    burst: usize,
    /// The structural parameters set since instantiation (by value reference):
    /// the arrays' sizes follow them ([`crate::describe::EditionInfo::resized`]).
    structural: BTreeMap<u32, u64>,
    /// Scheduled Execution: the last activation time of each clock (§5.2.1:
    /// "strictly monotonically increasing activationTime" per clock).
    activations: BTreeMap<u32, f64>,
    /// FMU states of this instance, with what the model knew when each was taken.
    states: Vec<(Fmi3FmuState, Saved)>,
    freed: Vec<Fmi3FmuState>,
}

/// What an FMU state restores: the phase, the experiment's start and time,
/// the stop time, whether odd values had been accepted, and where a
/// reconfiguration came from.
#[derive(Debug, Clone)]
struct Saved {
    phase: State,
    ctx: Ctx,
    stop: Option<f64>,
    tainted: bool,
    reconfigured_from: State,
    ended: bool,
    structural: BTreeMap<u32, u64>,
    activations: BTreeMap<u32, f64>,
}

impl Model {
    fn saved(&self) -> Saved {
        Saved {
            phase: self.phase,
            ctx: self.ctx,
            stop: self.stop,
            tainted: self.tainted,
            reconfigured_from: self.reconfigured_from,
            ended: self.ended,
            structural: self.structural.clone(),
            activations: self.activations.clone(),
        }
    }
    fn restore(&mut self, saved: &Saved) {
        self.phase = saved.phase;
        self.ctx = saved.ctx;
        self.stop = saved.stop;
        self.tainted = saved.tainted;
        self.reconfigured_from = saved.reconfigured_from;
        self.ended = saved.ended;
        self.structural = saved.structural.clone();
        self.activations = saved.activations.clone();
        // The last event before that state is not known here.
        self.last_event = f64::NEG_INFINITY;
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
    let Some(e) = fmu.fmi3.as_ref() else { return report };
    let head = format!("[{}, {kind}]", fmu.name);
    let seed = crate::rng::derive(options.seed, &head);
    let mut rng = Rng::new(seed);
    let new_instance = || Instance3::new(api, e, make(kind), "fuzz", true);
    let Ok(mut i) = new_instance() else {
        report.fail(format!("{head} the fuzzer cannot instantiate"));
        return report;
    };
    // A second instance, whose FMU states are foreign to the first.
    let other = new_instance().ok();
    let mut foreign: Fmi3FmuState = null_mut();
    if let Some(o) = &other {
        // SAFETY: the other instance's pointer and a local slot.
        unsafe { (o.api.fmi3GetFMUState)(o.c, &mut foreign) };
    }
    let fresh = |ctx: Ctx| Model {
        phase: State::Instantiated,
        ctx,
        stop: None,
        last_event: ctx.start,
        tainted: false,
        reconfigured_from: State::Instantiated,
        ended: false,
        burst: 0,
        structural: BTreeMap::new(),
        activations: BTreeMap::new(),
        states: vec![],
        freed: vec![],
    };
    let mut m = fresh(table3::ctx(fmu));
    let mut sequence: Vec<String> = vec!["fmi3Instantiate".into()];
    let unknown = e.unknown_vr();
    // The FMU with its arrays as the structural parameters set so far size them.
    let mut sized = fmu.clone();
    let mut sized_for = BTreeMap::new();
    for n in 0..options.fuzz_calls {
        if rng.chance(0.004) {
            // Now and then a new instance, so that the start of the life cycle is fuzzed often.
            drop(std::mem::replace(
                &mut i,
                match new_instance() {
                    Ok(x) => x,
                    Err(_) => break,
                },
            ));
            m = fresh(table3::ctx(fmu));
            sequence = vec!["fmi3Instantiate".into()];
        }
        if m.structural != sized_for {
            sized.fmi3 = Some(e.resized(&m.structural));
            sized_for = m.structural.clone();
        }
        report.calls += 1;
        let ended_before = m.ended;
        let before = if e.fmu_states() && !matches!(m.phase, State::ConfigurationMode | State::ReconfigurationMode) {
            i.blob()
        } else {
            None
        };
        i.log.clear();
        let (what, expect, status) = {
            let recent = sequence.iter().rev().take(12).rev().cloned().collect::<Vec<_>>().join(", ");
            let _watch = crate::watchdog::watch(options.call_time_limit, || {
                format!("{head} seed {seed}, call {n}: … {recent}, (the next call)")
            });
            one_call(&i, &sized, kind, &mut m, &mut rng, unknown, foreign, options)
        };
        sequence.push(format!("{what} → {status:?}"));
        let wrong = match expect {
            Expect::Ok => matches!(status, Status::Error | Status::Fatal),
            Expect::Error => accepted(status),
            Expect::Either => status == Status::Fatal,
        };
        if wrong && expect == Expect::Ok && options.is_model_error(&i.last_message()) {
            // The model's own error on the fuzzer's values: an importer goes on
            // with a fresh instance (or a saved state) after Error.
            report.model_errors += 1;
            if let Ok(x) = new_instance() {
                i = x;
                m = fresh(table3::ctx(fmu));
                sequence = vec!["fmi3Instantiate".into()];
            }
            continue;
        }
        if wrong {
            let recent = sequence.iter().rev().take(16).rev().cloned().collect::<Vec<_>>().join(", ");
            report.fail(format!(
                "{head} fuzzer (seed {seed}, call {n}): … {recent} (\"{}\"); the model of FMI 3.0.2 says {} in {:?}",
                i.last_message(),
                if expect == Expect::Ok {
                    "this call is legal (must not fail)"
                } else {
                    "this call is not allowed (must return Error)"
                },
                m.phase
            ));
            // Resynchronize on a fresh instance: the FMU's state is no longer the model's.
            if let Ok(x) = new_instance() {
                i = x;
                m = fresh(table3::ctx(fmu));
                sequence = vec!["fmi3Instantiate".into()];
            }
            if report.failures.len() > 20 {
                break;
            }
            continue;
        }
        // After the FMU asked to end the simulation the text leaves further steps
        // and event calls to it: one that fails may have moved on (a model that
        // cannot go past its end fails inside the step).
        if !(accepted(status) || (ended_before && after_end(&what))) {
            if let Some(before) = before {
                let after = i.blob();
                if after.as_ref() != Some(&before) {
                    let recent = sequence.iter().rev().take(16).rev().cloned().collect::<Vec<_>>().join(", ");
                    let difference = crate::describe::blob_difference(&before, after.as_deref());
                    report.fail(format!("{head} fuzzer (seed {seed}, call {n}): … {recent}: refused, but the serialized FMU state changed ({difference}; a refused call must change nothing)"));
                    break;
                }
            }
        }
    }
    if let Some(o) = &other {
        // SAFETY: the other instance's own state.
        unsafe { (o.api.fmi3FreeFMUState)(o.c, &mut foreign) };
    }
    report
}

/// A call the model leaves to the FMU once it asked to end the simulation
/// (`what` is the fuzzer's description, which starts with the function's name).
fn after_end(what: &str) -> bool {
    [
        "fmi3DoStep",
        "fmi3UpdateDiscreteStates",
        "fmi3EnterEventMode",
        "fmi3EnterStepMode",
        "fmi3EnterContinuousTimeMode",
        "fmi3CompletedIntegratorStep",
        "fmi3SetTime",
    ]
    .iter()
    .any(|f| what.strip_prefix(f).is_some_and(|rest| rest.is_empty() || rest.starts_with('(')))
}

/// The verdict on `fmi3DoStep(t, h)` beyond the state's `base`: the arguments
/// §4.2.1 forbids (`communicationStepSize <= 0` or NaN, a step past
/// `stopTime`), and those it leaves to the FMU (not from the FMU's time, huge
/// or tiny steps, a step below the time's resolution); after the FMU asked to
/// end the simulation, any.
fn step_verdict(base: Expect, m: &Model, t: f64, h: f64) -> Expect {
    let past_stop = m.stop.is_some_and(|stop| t + h > stop * (1.0 + 1e-9) + 1e-9);
    let verdict = if h.is_nan() || h <= 0.0 || past_stop {
        combine(base, Expect::Error)
    } else if t != m.ctx.time || h > 1e3 || !(t + h).is_finite() || t + h == t || h < 1e-12 {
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

/// `fmi3ActivateModelPartition` of a random input clock at a time near the
/// last activation. FMI 3.0.2 §5.2.1 forbids an activation time that is not
/// finite, before `startTime` or not after the clock's previous activation
/// ("strictly monotonically increasing"); a triggered clock may tick at any
/// other time. A periodic clock ticks on its grid and a countdown clock when
/// the FMU announced it, which the model does not follow: left to the FMU.
fn activate(i: &Instance3, e: &EditionInfo, m: &mut Model, rng: &mut Rng, base: Expect) -> (String, Expect, Status) {
    let clocks: Vec<&Var> = e.vars.iter().filter(|v| v.input_clock).collect();
    let Some(&clock) = rng.pick(&clocks) else {
        // SAFETY: the instance's pointer.
        let status = unsafe { (i.api.fmi3ActivateModelPartition)(i.c, 0, m.ctx.time) };
        return ("fmi3ActivateModelPartition(no input clock)".into(), combine(base, Expect::Error), status);
    };
    let last = m.activations.get(&clock.vr).copied();
    let from = last.unwrap_or(m.ctx.start);
    let interval = clock.clock.and_then(|c| c.interval).unwrap_or(m.ctx.step);
    let t = *rng.pick(&[from, from + interval, from + interval * 0.5, from - interval, f64::NAN]).unwrap();
    let verdict = if !t.is_finite() || t < m.ctx.start || last.is_some_and(|l| t <= l) {
        combine(base, Expect::Error)
    } else if clock.clock.is_some_and(|c| c.interval_variability == IntervalVariability::Triggered) {
        base
    } else {
        combine(base, Expect::Either)
    };
    // SAFETY: the instance's pointer.
    let status = unsafe { (i.api.fmi3ActivateModelPartition)(i.c, clock.vr, t) };
    if accepted(status) {
        m.activations.insert(clock.vr, t);
    }
    (format!("fmi3ActivateModelPartition({}, {t:?})", clock.name), soften_tainted(verdict, m.tainted), status)
}

fn soften_tainted(x: Expect, tainted: bool) -> Expect {
    if tainted && x == Expect::Ok {
        Expect::Either
    } else {
        x
    }
}

/// The steps of the DefaultExperiment (a hundred without one), and a few
/// more, at most 500: the length of a run of steps in the fuzzers.
pub fn run_length(fmu: &FmuInfo) -> usize {
    let ctx = table3::ctx(fmu);
    let stop = fmu.experiment.map_or(ctx.start + 100.0 * ctx.step, |(_, stop, _)| stop);
    let steps = ((stop - ctx.start) / ctx.step).ceil();
    if steps.is_finite() && steps > 0.0 {
        (steps as usize).saturating_add(5).min(500)
    } else {
        100
    }
}

/// `fmi3DoStep(t, h)`, and what it does to the model: the time moves to the
/// importer's grid, or where an early return stopped (§4.2.1:
/// `lastSuccessfulTime`); a request to end the simulation is kept.
fn step(i: &Instance3, m: &mut Model, t: f64, h: f64) -> Status {
    let (status, event, terminate, early, last) = i.do_step(t, h);
    if accepted(status) {
        m.ctx.time = if early && last.is_finite() { last } else { t + h };
        m.ended |= terminate;
        // An event to handle (event mode) ends a run of steps.
        if event {
            m.burst = 0;
        }
    }
    status
}

/// Picks and makes one call; returns its description, the model's verdict and the status.
#[allow(clippy::too_many_arguments)]
fn one_call(
    i: &Instance3,
    fmu: &FmuInfo,
    kind: Kind,
    m: &mut Model,
    rng: &mut Rng,
    unknown: u32,
    foreign: Fmi3FmuState,
    options: &Options,
) -> (String, Expect, Status) {
    let e = fmu.fmi3.as_ref().expect("FMI 3.0");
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
    // Now and then a run of legal steps to the end of the experiment, so that
    // the fuzzer also reaches what lies deep in a simulation (a model that ends
    // it itself, late events).
    if kind.is_co_simulation() && s == State::StepMode {
        if m.burst == 0 && rng.chance(0.01) {
            m.burst = run_length(fmu);
        }
        if m.burst > 0 {
            m.burst -= 1;
            let (t, h) = (m.ctx.time, m.ctx.step);
            let verdict = soften(step_verdict(cell(F::DoStep), m, t, h), m.tainted);
            return (format!("fmi3DoStep({t:?}, {h:?}) (a run of steps)"), verdict, step(i, m, t, h));
        }
    } else {
        m.burst = 0;
    }
    let choice = rng.below(100);
    // Values: get and set with random variables and arguments.
    if choice < 35 {
        let set = rng.chance(0.5);
        let vars: Vec<&Var> = e.vars.iter().filter(|v| v.ty != Ty::Clock).collect();
        let Some(&first) = rng.pick(&vars) else { return ("nothing".into(), Expect::Either, Status::Ok) };
        let ty = first.ty;
        let f = F::FUNCTIONS_BY_TYPE(ty, set);
        let mut chosen: Vec<&Var> = vec![first];
        while rng.chance(0.3) {
            if let Some(v) = rng.pick(&vars).filter(|v| v.ty == ty) {
                chosen.push(v);
            }
        }
        let mut vrs: Vec<u32> = chosen.iter().map(|v| v.vr).collect();
        let mut verdict = cell(f);
        let mut n: usize = chosen.iter().map(|v| v.n).sum();
        let mut note = String::new();
        match rng.below(12) {
            0 => {
                vrs.push(unknown);
                n += 1;
                verdict = Expect::Error;
                note = format!(" with the unknown value reference {unknown}");
            }
            1 => {
                if let Some(v) = vars.iter().find(|v| !v.element_vrs.is_empty()) {
                    let evr = v.element_vrs[rng.below(v.element_vrs.len())];
                    if e.by_vr(evr).is_none() {
                        vrs.push(evr);
                        n += 1;
                        verdict = Expect::Error;
                        note = format!(" with {evr}, an element of {} (no FMI 3.0 value reference)", v.name);
                    }
                }
            }
            2 => {
                n = if n == 0 || rng.chance(0.5) { n + 1 } else { n - 1 };
                verdict = Expect::Error;
                note = " with nValues wrong".into();
            }
            3 => {
                if let Some(other) = vars.iter().find(|v| v.ty != ty) {
                    vrs.push(other.vr);
                    n += other.n;
                    verdict = Expect::Error;
                    note = format!(" with {} of another type", other.name);
                }
            }
            _ => {}
        }
        if set {
            for v in &chosen {
                verdict = combine(verdict, may_set(kind, s, v));
            }
            let mut values: Vec<Val> = chosen
                .iter()
                .flat_map(|v| if rng.chance(0.5) { legal_values(v) } else { table3::other_values(v) })
                .collect();
            let mut odd = false;
            if rng.chance(0.15) {
                if let Some(x) = values.first_mut() {
                    let replaced = match &*x {
                        Val::F64(_) => Val::F64(
                            *rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, f64::MAX]).unwrap(),
                        ),
                        Val::F32(_) => Val::F32(f32::NAN),
                        Val::Int(_) => {
                            let (lo, hi) = ty.int_range().unwrap_or((0, 0));
                            Val::Int(if rng.chance(0.5) { lo } else { hi })
                        }
                        other => other.clone(),
                    };
                    *x = replaced;
                    odd = true;
                }
            }
            values.resize(n, values.last().cloned().unwrap_or(Val::Int(0)));
            if odd && verdict == Expect::Ok {
                verdict = Expect::Either;
            }
            let status = if rng.chance(0.05) && n > 0 {
                verdict = combine(verdict, Expect::Error);
                note.push_str(" and values = NULL");
                null_set(i, ty, &vrs, n)
            } else {
                i.set(ty, &vrs, &values)
            };
            if accepted(status) && odd {
                m.tainted = true;
            }
            if accepted(status) {
                // The structural parameters among them now size the arrays.
                let mut at = 0;
                for v in &chosen {
                    if v.causality == fmukit::Causality::StructuralParameter {
                        if let Some(Val::Int(x)) = values.get(at) {
                            m.structural.insert(v.vr, u64::try_from(*x).unwrap_or(u64::MAX));
                        }
                    }
                    at += v.n;
                }
            }
            let names: Vec<&str> = chosen.iter().map(|v| v.name.as_str()).collect();
            return (format!("{}({names:?} = {values:?}{note})", f.name()), soften(verdict, false), status);
        }
        let status = if rng.chance(0.05) && n > 0 {
            verdict = combine(verdict, Expect::Error);
            note.push_str(" and values = NULL");
            null_get(i, ty, &vrs, n)
        } else {
            i.get(ty, &vrs, n).0
        };
        let names: Vec<&str> = chosen.iter().map(|v| v.name.as_str()).collect();
        return (format!("{}({names:?}, nValues = {n}{note})", f.name()), soften(verdict, m.tainted), status);
    }
    // FMU states.
    if choice < 50 && e.fmu_states() {
        let f_allowed = cell(F::GetFMUState);
        // SAFETY (every call): the instance's pointer; handles the model tracks (or deliberately bad ones).
        unsafe {
            match rng.below(6) {
                0 => {
                    let mut h = null_mut();
                    let status = (a.fmi3GetFMUState)(i.c, &mut h);
                    if accepted(status) && !h.is_null() {
                        // The allocator may hand out a freed handle's address again.
                        m.freed.retain(|f| *f != h);
                        let saved = m.saved();
                        m.states.push((h, saved));
                    }
                    return ("fmi3GetFMUState".into(), soften(f_allowed, false), status);
                }
                1 if !m.states.is_empty() => {
                    let k = rng.below(m.states.len());
                    let (h, saved) = m.states[k].clone();
                    let status = (a.fmi3SetFMUState)(i.c, h);
                    if accepted(status) {
                        m.restore(&saved);
                    }
                    return (format!("fmi3SetFMUState(a state taken in {:?})", saved.phase), f_allowed, status);
                }
                2 if !m.states.is_empty() => {
                    let k = rng.below(m.states.len());
                    let (mut h, saved) = m.states.remove(k);
                    let freed = h;
                    let status = (a.fmi3FreeFMUState)(i.c, &mut h);
                    if accepted(status) {
                        m.freed.push(freed);
                    } else {
                        m.states.push((freed, saved));
                    }
                    return ("fmi3FreeFMUState".into(), f_allowed, status);
                }
                3 => {
                    // A freed state, a foreign one, or NULL.
                    let (h, what, verdict) = match rng.below(3) {
                        0 if !m.freed.is_empty() => {
                            (m.freed[rng.below(m.freed.len())], "a freed FMU state", Expect::Error)
                        }
                        1 if !foreign.is_null() => (foreign, "another instance's FMU state", Expect::Either),
                        _ => (null_mut(), "NULL", Expect::Error),
                    };
                    let verdict = combine(f_allowed, verdict);
                    return match rng.below(3) {
                        0 => (format!("fmi3SetFMUState({what})"), verdict, (a.fmi3SetFMUState)(i.c, h)),
                        1 => (
                            format!("fmi3SerializedFMUStateSize({what})"),
                            verdict,
                            (a.fmi3SerializedFMUStateSize)(i.c, h, &mut 0),
                        ),
                        _ => {
                            let mut slot = h;
                            let verdict = if h.is_null() { f_allowed } else { verdict };
                            (format!("fmi3FreeFMUState({what})"), verdict, (a.fmi3FreeFMUState)(i.c, &mut slot))
                        }
                    };
                }
                _ if !m.states.is_empty() => {
                    // Serialize a state and read it back, intact or damaged.
                    let k = rng.below(m.states.len());
                    let (h, saved) = m.states[k].clone();
                    let mut size = 0;
                    let s1 = (a.fmi3SerializedFMUStateSize)(i.c, h, &mut size);
                    let mut bytes = vec![0u8; size];
                    let s2 =
                        if accepted(s1) { (a.fmi3SerializeFMUState)(i.c, h, bytes.as_mut_ptr(), size) } else { s1 };
                    if !accepted(s2) {
                        return ("fmi3SerializedFMUStateSize, fmi3SerializeFMUState".into(), f_allowed, s2);
                    }
                    let damage = rng.below(4);
                    let mut verdict = f_allowed;
                    let mut what = "intact";
                    if damage == 1 && !bytes.is_empty() {
                        let at = rng.below(bytes.len());
                        bytes[at] ^= 1 << rng.below(8);
                        verdict = combine(verdict, Expect::Either);
                        what = "one bit flipped";
                    } else if damage == 2 {
                        bytes.truncate(rng.below(bytes.len().max(1)));
                        verdict = combine(verdict, Expect::Either);
                        what = "truncated";
                    }
                    let mut h2 = null_mut();
                    let status = (a.fmi3DeserializeFMUState)(
                        i.c,
                        if bytes.is_empty() { null() } else { bytes.as_ptr() },
                        bytes.len(),
                        &mut h2,
                    );
                    if accepted(status) && !h2.is_null() {
                        // A damaged blob that is accepted may carry anything: treat its state as unknown.
                        m.freed.retain(|f| *f != h2);
                        if what == "intact" {
                            m.states.push((h2, saved));
                        } else {
                            let mut h2 = h2;
                            (a.fmi3FreeFMUState)(i.c, &mut h2);
                        }
                    }
                    return (format!("fmi3SerializeFMUState, fmi3DeserializeFMUState({what})"), verdict, status);
                }
                _ => {}
            }
        }
    }
    // Time: steps, set time, states.
    if choice < 70 {
        // SAFETY (every call): the instance's pointer; arrays of the lengths passed.
        unsafe {
            match rng.below(4) {
                0 | 1 if kind.is_co_simulation() => {
                    let t0 = m.ctx.time;
                    let mut t = t0;
                    let mut h = *rng
                        .pick(&[
                            m.ctx.step,
                            m.ctx.step,
                            m.ctx.step * 0.5,
                            m.ctx.step * 3.0,
                            0.0,
                            -m.ctx.step,
                            f64::NAN,
                            1e300,
                            f64::MAX,
                            1e-300,
                        ])
                        .unwrap();
                    if rng.chance(0.1) {
                        t += m.ctx.step;
                    }
                    if rng.chance(0.05) {
                        h = f64::INFINITY;
                    }
                    let verdict = step_verdict(cell(F::DoStep), m, t, h);
                    let status = step(i, m, t, h);
                    return (format!("fmi3DoStep({t:?}, {h:?})"), soften(verdict, m.tainted), status);
                }
                0 | 1 if kind == Kind::Fmi3ScheduledExecution => {
                    return activate(i, e, m, rng, cell(F::ActivateModelPartition));
                }
                0 | 1 if kind == Kind::Fmi3ModelExchange => {
                    let t = *rng
                        .pick(&[m.ctx.time + 1e-3, m.ctx.time + 0.1, m.ctx.time - 1.0, f64::NAN, m.ctx.time, 1e300])
                        .unwrap();
                    let mut verdict = cell(F::SetTime);
                    if t.is_nan() || t < m.last_event || t < m.ctx.start {
                        verdict = combine(verdict, Expect::Error);
                    } else if (m.last_event == f64::NEG_INFINITY && t < m.ctx.time) || t > 1e200 {
                        verdict = combine(verdict, Expect::Either);
                    }
                    let status = (a.fmi3SetTime)(i.c, t);
                    if accepted(status) {
                        m.ctx.time = t;
                    }
                    return (format!("fmi3SetTime({t:?})"), verdict, status);
                }
                2 if kind == Kind::Fmi3ModelExchange => {
                    let nx = e.nx;
                    let n = if rng.chance(0.8) { nx } else { nx + 1 };
                    let mut x = vec![0.0; n];
                    (a.fmi3GetContinuousStates)(i.c, if nx == 0 { null_mut() } else { x.as_mut_ptr() }, nx);
                    let mut verdict = cell(F::SetContinuousStates);
                    if n != nx {
                        verdict = combine(verdict, Expect::Error);
                    }
                    let odd = rng.chance(0.1) && !x.is_empty();
                    if odd {
                        x[0] = f64::NAN;
                        verdict = combine(verdict, Expect::Either);
                    }
                    let null_values = rng.chance(0.05) && n > 0;
                    if null_values {
                        verdict = combine(verdict, Expect::Error);
                    }
                    let status =
                        (a.fmi3SetContinuousStates)(i.c, if null_values || n == 0 { null() } else { x.as_ptr() }, n);
                    if accepted(status) && odd {
                        m.tainted = true;
                    }
                    return (
                        format!("fmi3SetContinuousStates({x:?}, {n}{})", if null_values { ", NULL" } else { "" }),
                        soften(verdict, false),
                        status,
                    );
                }
                3 if kind == Kind::Fmi3ModelExchange => {
                    let f = *rng
                        .pick(&[
                            F::GetContinuousStates,
                            F::GetContinuousStateDerivatives,
                            F::GetNominalsOfContinuousStates,
                            F::GetEventIndicators,
                        ])
                        .unwrap();
                    let right = if f == F::GetEventIndicators { e.nz } else { e.nx };
                    let n = if rng.chance(0.8) { right } else { right + 1 + rng.below(3) };
                    let mut x = vec![0.0; n];
                    let p = if n == 0 { null_mut() } else { x.as_mut_ptr() };
                    let mut verdict = cell(f);
                    if n != right {
                        verdict = combine(verdict, Expect::Error);
                    }
                    let status = match f {
                        F::GetContinuousStates => (a.fmi3GetContinuousStates)(i.c, p, n),
                        F::GetContinuousStateDerivatives => (a.fmi3GetContinuousStateDerivatives)(i.c, p, n),
                        F::GetNominalsOfContinuousStates => (a.fmi3GetNominalsOfContinuousStates)(i.c, p, n),
                        _ => (a.fmi3GetEventIndicators)(i.c, p, n),
                    };
                    return (format!("{}(n = {n})", f.name()), soften(verdict, m.tainted), status);
                }
                _ => {}
            }
        }
    }
    // The life cycle: enter initialization at odd start times, or any function with legal arguments.
    if choice < 78 {
        let start = *rng.pick(&[0.0, m.ctx.start, -1.0, -1e300, 1e300, f64::MAX, f64::NAN, f64::INFINITY]).unwrap();
        let stop_defined = rng.chance(0.3);
        let stop =
            if stop_defined { *rng.pick(&[start + 1.0, start + 10.0, start - 1.0, f64::NAN]).unwrap() } else { 0.0 };
        let mut verdict = cell(F::EnterInitializationMode);
        if !start.is_finite() || (stop_defined && !(stop >= start)) {
            verdict = combine(verdict, Expect::Either);
        }
        // SAFETY: the instance's pointer.
        let status = unsafe { (a.fmi3EnterInitializationMode)(i.c, 0, 0.0, start, u8::from(stop_defined), stop) };
        if accepted(status) {
            m.phase = State::InitializationMode;
            m.ctx.start = start;
            m.ctx.time = start;
            m.last_event = start;
            m.stop = stop_defined.then_some(stop);
            m.ended = false;
            if m.stop.is_none() && start.abs() > 1e100 {
                // Far from zero a step of the experiment's size is below the time's resolution.
                m.tainted = true;
            }
        }
        let call = format!(
            "fmi3EnterInitializationMode(startTime = {start:?}{})",
            if stop_defined { format!(", stopTime = {stop:?}") } else { String::new() }
        );
        return (call, verdict, status);
    }
    // Weighted towards the calls that move the state machine.
    let movers = [
        F::ExitInitializationMode,
        F::EnterEventMode,
        F::EnterStepMode,
        F::EnterContinuousTimeMode,
        F::UpdateDiscreteStates,
        F::Terminate,
        F::CompletedIntegratorStep,
        F::EnterInitializationMode,
    ];
    let f = if rng.chance(0.6) { *rng.pick(&movers).unwrap() } else { *rng.pick(table3::FUNCTIONS).unwrap() };
    if f == F::Reset && rng.chance(0.7) {
        return ("nothing".into(), Expect::Either, Status::Ok);
    }
    let mut verdict = cell(f);
    if matches!(f, F::ExitInitializationMode | F::UpdateDiscreteStates | F::DoStep | F::GetContinuousStateDerivatives) {
        verdict = soften(verdict, m.tainted);
    }
    if f == F::SetTime && m.ctx.time < m.last_event {
        verdict = combine(verdict, Expect::Error);
    }
    if matches!(
        f,
        F::DoStep
            | F::UpdateDiscreteStates
            | F::EnterEventMode
            | F::EnterStepMode
            | F::EnterContinuousTimeMode
            | F::CompletedIntegratorStep
            | F::SetTime
    ) {
        verdict = soften(verdict, m.ended);
    }
    // The calls whose results the model follows (an early return's time, a request to end).
    match f {
        F::DoStep => {
            let (t, h) = (m.ctx.time, m.ctx.step);
            let verdict = soften(step_verdict(verdict, m, t, h), m.tainted);
            return (f.name(), verdict, step(i, m, t, h));
        }
        F::ActivateModelPartition => return activate(i, e, m, rng, verdict),
        F::UpdateDiscreteStates => {
            let (status, _, terminate, _) = i.update_discrete_states();
            m.ended |= accepted(status) && terminate;
            return (f.name(), verdict, status);
        }
        F::CompletedIntegratorStep => {
            let (mut enter, mut terminate) = (0u8, 0u8);
            // SAFETY: the instance's pointer and locals.
            let status = unsafe { (a.fmi3CompletedIntegratorStep)(i.c, 1, &mut enter, &mut terminate) };
            m.ended |= accepted(status) && terminate != 0;
            return (f.name(), verdict, status);
        }
        _ => {}
    }
    let status = table3::call(i, e, kind, f, s, &m.ctx);
    if let (true, Some((ty, true))) = (accepted(status), f.value_type()) {
        // table3::call set the first variable of the type settable here to its legal
        // value: a structural parameter so set sizes the arrays again.
        if let Some(v) = e.vars.iter().find(|v| v.ty == ty && may_set(kind, s, v) == Expect::Ok) {
            if let (fmukit::Causality::StructuralParameter, Some(Val::Int(x))) = (v.causality, legal_values(v).first())
            {
                m.structural.insert(v.vr, u64::try_from(*x).unwrap_or(u64::MAX));
            }
        }
    }
    if accepted(status) {
        m.phase = after(f, kind, s);
        match f {
            F::Reset => {
                m.tainted = false;
                m.ended = false;
                m.ctx = table3::ctx(fmu);
                m.stop = None;
                m.structural.clear();
                m.activations.clear();
            }
            F::DoStep => m.ctx.time += m.ctx.step,
            F::EnterEventMode => m.last_event = m.ctx.time,
            // table3::call entered at the model's start time (after
            // fmi3SetFMUState to a state taken in Instantiated, the state's), without a stop time.
            F::EnterInitializationMode => {
                m.ctx.time = m.ctx.start;
                m.last_event = m.ctx.start;
                m.stop = None;
                m.ended = false;
                if m.ctx.start.abs() > 1e100 {
                    m.tainted = true;
                }
            }
            F::EnterConfigurationMode if s != State::Instantiated => m.reconfigured_from = s,
            // fmi3ExitConfigurationMode "returns back" (FMI 3.0.2 §2.3.7) where the reconfiguration began.
            F::ExitConfigurationMode if s == State::ReconfigurationMode => m.phase = m.reconfigured_from,
            _ => {}
        }
    }
    (f.name(), verdict, status)
}

impl F {
    /// The get or set function of a type.
    #[allow(non_snake_case)]
    pub fn FUNCTIONS_BY_TYPE(ty: Ty, set: bool) -> F {
        table3::FUNCTIONS.iter().copied().find(|f| f.value_type() == Some((ty, set))).expect("a function per type")
    }
}

/// `fmi3Set{ty}` with `values = NULL` and `nValues = n`.
fn null_set(i: &Instance3, ty: Ty, vrs: &[u32], n: usize) -> Status {
    let a = &i.api;
    let (c, p, nv) = (i.c, vrs.as_ptr(), vrs.len());
    // SAFETY: a NULL values array with n > 0: the FMU must refuse it without reading.
    unsafe {
        match ty {
            Ty::F64 => (a.fmi3SetFloat64)(c, p, nv, null(), n),
            Ty::F32 => (a.fmi3SetFloat32)(c, p, nv, null(), n),
            Ty::I8 => (a.fmi3SetInt8)(c, p, nv, null(), n),
            Ty::U8 => (a.fmi3SetUInt8)(c, p, nv, null(), n),
            Ty::I16 => (a.fmi3SetInt16)(c, p, nv, null(), n),
            Ty::U16 => (a.fmi3SetUInt16)(c, p, nv, null(), n),
            Ty::I32 => (a.fmi3SetInt32)(c, p, nv, null(), n),
            Ty::U32 => (a.fmi3SetUInt32)(c, p, nv, null(), n),
            Ty::I64 => (a.fmi3SetInt64)(c, p, nv, null(), n),
            Ty::U64 => (a.fmi3SetUInt64)(c, p, nv, null(), n),
            Ty::Bool => (a.fmi3SetBoolean)(c, p, nv, null(), n),
            Ty::Str => (a.fmi3SetString)(c, p, nv, null(), n),
            Ty::Bin => (a.fmi3SetBinary)(c, p, nv, null(), null(), n),
            Ty::Clock => (a.fmi3SetClock)(c, p, nv, null()),
        }
    }
}

/// `fmi3Get{ty}` with `values = NULL` and `nValues = n`.
fn null_get(i: &Instance3, ty: Ty, vrs: &[u32], n: usize) -> Status {
    let a = &i.api;
    let (c, p, nv) = (i.c, vrs.as_ptr(), vrs.len());
    // SAFETY: a NULL values array with n > 0: the FMU must refuse it without writing.
    unsafe {
        match ty {
            Ty::F64 => (a.fmi3GetFloat64)(c, p, nv, null_mut(), n),
            Ty::F32 => (a.fmi3GetFloat32)(c, p, nv, null_mut(), n),
            Ty::I8 => (a.fmi3GetInt8)(c, p, nv, null_mut(), n),
            Ty::U8 => (a.fmi3GetUInt8)(c, p, nv, null_mut(), n),
            Ty::I16 => (a.fmi3GetInt16)(c, p, nv, null_mut(), n),
            Ty::U16 => (a.fmi3GetUInt16)(c, p, nv, null_mut(), n),
            Ty::I32 => (a.fmi3GetInt32)(c, p, nv, null_mut(), n),
            Ty::U32 => (a.fmi3GetUInt32)(c, p, nv, null_mut(), n),
            Ty::I64 => (a.fmi3GetInt64)(c, p, nv, null_mut(), n),
            Ty::U64 => (a.fmi3GetUInt64)(c, p, nv, null_mut(), n),
            Ty::Bool => (a.fmi3GetBoolean)(c, p, nv, null_mut(), n),
            Ty::Str => (a.fmi3GetString)(c, p, nv, null_mut(), n),
            Ty::Bin => (a.fmi3GetBinary)(c, p, nv, null_mut(), null_mut(), n),
            Ty::Clock => (a.fmi3GetClock)(c, p, nv, null_mut()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn after_the_end_only_step_and_event_calls_are_left_open() {
        assert!(after_end("fmi3DoStep(8.8, 0.2) (a run of steps)"));
        assert!(after_end("fmi3UpdateDiscreteStates"));
        assert!(!after_end("fmi3DoStepX"));
        assert!(!after_end("fmi3GetFloat64([\"x\"], nValues = 1)"));
        assert!(!after_end("fmi3Terminate"));
    }
}
