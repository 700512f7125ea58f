//! Scheduled Execution of `HelicopterControllerSE` through the in-process FMI
//! 3.0 C ABI (issue 24): the scheduler's loop of docs/FMI3.md beside
//! `HelicopterPlant` in Co-Simulation flies the designed delay-1 loop, the
//! states equal to `Helicopter` (controller_type digital, weights bryson,
//! control_delay 1) bit for bit at every sample; the tick at the start time
//! counts; the refusals of FMI 3.0.2 §5.2.1 change nothing; the clock
//! functions answer as §2.2.8 and §5.2 say.
//!
//! One tick at `t_k = k·T`: read the plant's states `x(t_k)`, set them (and
//! the references) as the controller's clocked inputs, activate the partition
//! at `t_k`, read its outputs, set them as the plant's controls, step the
//! plant to `t_{k+1}`. The monolith is stepped from `t_k` to `t_{k+1}` with
//! the references set at `t_k`. Nothing here computes the expected numbers:
//! the monolith's are another FMU's (one simulation of plant and controller
//! together), compared bit for bit.

#[path = "common/fmi3.rs"]
mod fmi3;

use fmi3::api::*;
use fmi3::{Fmi3, Kind};
use heli_fmu::description::{self, Description};
use heli_fmu::model::layout::{INPUTS, N_STATES, STATES};
use heli_fmu::sim::noise::TYPICAL_SENSOR_NOISE;

const T: f64 = 0.01;

fn vr(d: &Description, name: &str) -> u32 {
    d.variables.by_name(name).unwrap_or_else(|| panic!("{}: no {name}", d.model_identifier())).value_reference
}

fn state_vrs(d: &Description) -> Vec<u32> {
    STATES.iter().map(|s| vr(d, s.name)).collect()
}

fn control_vrs(d: &Description) -> Vec<u32> {
    INPUTS.iter().map(|i| vr(d, &format!("delta_{}", i.name))).collect()
}

fn set_i32(fmu: &Fmi3, name: &str, value: i32) {
    let vr = vr(fmu.d, name);
    let status = unsafe { fmi3SetInt32(fmu.instance, &vr, 1, &value, 1) };
    assert_eq!(status, Status::Ok, "{} {name}: {}", fmu.id(), fmu.last_message());
}

fn set_i64(fmu: &Fmi3, name: &str, value: i64) {
    let vr = vr(fmu.d, name);
    let status = unsafe { fmi3SetInt64(fmu.instance, &vr, 1, &value, 1) };
    assert_eq!(status, Status::Ok, "{} {name}: {}", fmu.id(), fmu.last_message());
}

fn set(fmu: &Fmi3, vrs: &[u32], values: &[f64]) {
    assert_eq!(fmu.set_f64(vrs, values), Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
}

fn get(fmu: &Fmi3, vrs: &[u32]) -> Vec<f64> {
    let (status, values) = fmu.get_f64(vrs, vrs.len());
    assert_eq!(status, Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
    values
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// One flight: a command `u_ref` from `command_from`, the plant (and the
/// monolith) starting at `x0`, the sensor noise on or off.
struct Case {
    name: &'static str,
    u_ref: f64,
    command_from: f64,
    x0: [f64; N_STATES],
    noise: bool,
    seconds: f64,
}

/// A perturbed start: 2 ft/s forward, -1 ft/s vertical, 0.05 rad of pitch, 0.02 rad/s of roll rate.
fn perturbed() -> [f64; N_STATES] {
    let mut x0 = [0.0; N_STATES];
    x0[0] = 2.0;
    x0[8] = -1.0;
    x0[5] = 0.05;
    x0[2] = 0.02;
    x0
}

/// Sets the initial states (the state outputs' start values) and, with
/// noise, the typical sensor noise (`noise_std`, an array) in
/// Initialization Mode or before.
fn configure(fmu: &Fmi3, x0: Option<&[f64; N_STATES]>, noise: bool) {
    if let Some(x0) = x0 {
        set(fmu, &state_vrs(fmu.d), x0);
    }
    if noise {
        set(fmu, &[vr(fmu.d, "noise_std[1]")], &TYPICAL_SENSOR_NOISE);
    }
}

/// The split loop and the monolith over `case`; returns how many samples
/// had a nonzero command (so the comparison is not between zeros).
fn fly(case: &Case) -> usize {
    let se = description::controller_se();
    let plant_d = description::plant();
    let mono_d = description::helicopter();
    let mut controller = Fmi3::new(se, Kind::ScheduledExecution);
    let mut plant = Fmi3::new(plant_d, Kind::CoSimulation);
    let mut monolith = Fmi3::new(mono_d, Kind::CoSimulation);
    // The monolith: digital, Bryson, delay 1, at the clock's period.
    set_i64(&monolith, "controller_type", 2);
    set_i64(&monolith, "weights", 2);
    set_i32(&monolith, "control_delay", 1);
    set(&monolith, &[vr(mono_d, "sample_period")], &[T]);
    assert_eq!(se.fmi3.clock.as_ref().unwrap().interval, T, "the clock's constant interval");
    configure(&monolith, Some(&case.x0), case.noise);
    configure(&plant, Some(&case.x0), false);
    configure(&controller, None, case.noise);
    for fmu in [&controller, &plant, &monolith] {
        assert_eq!(
            unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) },
            Status::Ok,
            "{}",
            fmu.id()
        );
        assert_eq!(
            unsafe { fmi3ExitInitializationMode(fmu.instance) },
            Status::Ok,
            "{}: {}",
            fmu.id(),
            fmu.last_message()
        );
    }
    let (plant_states, mono_states) = (state_vrs(plant_d), state_vrs(mono_d));
    let measured = state_vrs(se);
    let (se_controls, plant_controls, mono_controls) = (control_vrs(se), control_vrs(plant_d), control_vrs(mono_d));
    let (se_u_ref, mono_u_ref) = (vr(se, "u_ref"), vr(mono_d, "u_ref"));
    let ticks = (case.seconds / T).round() as usize;
    let mut commanded = 0;
    for k in 0..=ticks {
        let t = k as f64 * T;
        let x = get(&plant, &plant_states);
        assert_eq!(bits(&x), bits(&get(&monolith, &mono_states)), "{}: the states at t = {t} (tick {k})", case.name);
        if k == 0 {
            assert_eq!(x, case.x0.to_vec(), "{}: the plant starts at its initial states", case.name);
        }
        if k == ticks {
            break;
        }
        let u_ref = if t >= case.command_from - 1e-12 { case.u_ref } else { 0.0 };
        // The scheduler: inputs for t_k, the activation at t_k, the outputs.
        set(&controller, &measured, &x);
        set(&controller, &[se_u_ref], &[u_ref]);
        assert_eq!(controller.activate(t), Status::Ok, "{}: tick {k}: {}", case.name, controller.last_message());
        let delta = get(&controller, &se_controls);
        set(&plant, &plant_controls, &delta);
        // The monolith applies the same commands over [t_k, t_k+1).
        set(&monolith, &[mono_u_ref], &[u_ref]);
        assert_eq!(bits(&delta), bits(&get(&monolith, &mono_controls)), "{}: the commands at t = {t}", case.name);
        commanded += delta.iter().any(|&d| d != 0.0) as usize;
        for fmu in [&mut plant, &mut monolith] {
            assert_eq!(fmu.step(T).0, Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
        }
    }
    commanded
}

#[test]
fn the_scheduler_loop_flies_the_monolith_bit_for_bit() {
    let cases = [
        Case {
            name: "u_ref = 10 ft/s from t0",
            u_ref: 10.0,
            command_from: 0.0,
            x0: [0.0; N_STATES],
            noise: false,
            seconds: 5.0,
        },
        Case {
            name: "u_ref = 10 ft/s from 1 s",
            u_ref: 10.0,
            command_from: 1.0,
            x0: [0.0; N_STATES],
            noise: false,
            seconds: 4.0,
        },
        Case {
            name: "from a perturbed start",
            u_ref: 10.0,
            command_from: 0.0,
            x0: perturbed(),
            noise: false,
            seconds: 4.0,
        },
        Case {
            name: "noise on, the same seed",
            u_ref: 10.0,
            command_from: 0.0,
            x0: perturbed(),
            noise: true,
            seconds: 4.0,
        },
    ];
    for case in &cases {
        let commanded = fly(case);
        let quiet_ticks = if case.x0 == [0.0; N_STATES] && !case.noise { case.command_from / T + 1.0 } else { 1.0 };
        // Before the first command arrives (one sample of delay) the commands are the trim.
        assert!(commanded as f64 >= case.seconds / T - quiet_ticks - 1.0, "{}: {commanded} commanded ticks", case.name);
    }
}

/// The tick at the start time counts, with the inputs set for it: a
/// measurement at t0 reaches the commands after the activation at t1 (one
/// sample of delay), none reaches them after the activation at t0.
#[test]
fn the_activation_at_the_start_time_is_a_tick() {
    let d = description::controller_se();
    let mut fmu = Fmi3::new(d, Kind::ScheduledExecution);
    fmu.init();
    let (measured, controls) = (state_vrs(d), control_vrs(d));
    let mut x = [0.0; N_STATES];
    x[0] = 5.0;
    set(&fmu, &measured, &x);
    assert_eq!(fmu.activate(0.0), Status::Ok, "{}", fmu.last_message());
    assert_eq!(get(&fmu, &controls), vec![0.0; 4], "c_(-1) = 0 after the t0 activation");
    set(&fmu, &measured, &[0.0; N_STATES]);
    assert_eq!(fmu.activate(T), Status::Ok, "{}", fmu.last_message());
    let c0 = get(&fmu, &controls);
    assert!(c0.iter().any(|&c| c != 0.0), "c_0 from u = 5 ft/s at t0: {c0:?}");
    // The CS controller, given u = 5 at t0 and stepped to t1, applies the same c_0 from t1.
    let cs_d = description::controller();
    let mut cs = Fmi3::new(cs_d, Kind::CoSimulation);
    set(&cs, &[vr(cs_d, "sample_period")], &[T]);
    cs.init();
    set(&cs, &state_vrs(cs_d), &x);
    assert_eq!(cs.step(T).0, Status::Ok);
    assert_eq!(bits(&c0), bits(&get(&cs, &control_vrs(cs_d))));
}

/// Refused, each with a message, changing nothing (the serialised FMU state
/// byte for byte): a repeated or earlier activation, one off the grid, one
/// that skips a tick, a wrong clock reference, fmi3DoStep, fmi3GetClock,
/// fmi3SetClock, and in Clock Activation Mode fmi3GetIntervalDecimal.
#[test]
fn refusals_change_nothing() {
    let d = description::controller_se();
    let clock = d.fmi3.clock.as_ref().unwrap().value_reference;
    let mut fmu = Fmi3::new(d, Kind::ScheduledExecution);
    fmu.init();
    let refused = |fmu: &Fmi3, what: &str, call: &dyn Fn(&Fmi3) -> Status, needle: &str| {
        let before = fmu.blob();
        fmu.clear_log();
        assert_eq!(call(fmu), Status::Error, "{what}");
        let message = fmu.last_message();
        assert!(message.contains(needle), "{what}: {message}");
        assert!(fmu.blob() == before, "{what}: the refusal changed the FMU state");
    };
    let activate = |t: f64| move |f: &Fmi3| unsafe { fmi3ActivateModelPartition(f.instance, clock, t) };
    refused(&fmu, "before the start time", &activate(-T), "before startTime");
    refused(&fmu, "a skipped tick", &activate(T), "skips the tick at 0");
    refused(&fmu, "off the grid", &activate(0.5 * T), "is not a tick");
    assert_eq!(fmu.activate(0.0), Status::Ok);
    refused(&fmu, "the start time again", &activate(0.0), "already activated");
    refused(&fmu, "off the grid", &activate(1.5 * T), "is not a tick");
    refused(&fmu, "two ticks ahead", &activate(2.0 * T), "skips the tick at 0.01");
    refused(&fmu, "not finite", &activate(f64::NAN), "not finite");
    let wrong = move |f: &Fmi3| unsafe { fmi3ActivateModelPartition(f.instance, clock + 1, T) };
    refused(&fmu, "a wrong clock", &wrong, "is not a clock");
    let wrong = move |f: &Fmi3| unsafe { fmi3ActivateModelPartition(f.instance, 1, T) };
    refused(&fmu, "a parameter as clock", &wrong, "is not a clock");
    let step = |f: &Fmi3| {
        let (mut a, mut b, mut c, mut last) = (0u8, 0u8, 0u8, 0.0);
        unsafe { fmi3DoStep(f.instance, 0.0, T, 0, &mut a, &mut b, &mut c, &mut last) }
    };
    refused(&fmu, "fmi3DoStep", &step, "Co-Simulation function");
    refused(&fmu, "fmi3GetClock", &|f| unsafe { fmi3GetClock(f.instance, &clock, 1, &mut 0) }, "Clock Update Mode");
    refused(&fmu, "fmi3SetClock", &|f| unsafe { fmi3SetClock(f.instance, &clock, 1, &1) }, "Event Mode");
    let interval = |f: &Fmi3| unsafe { fmi3GetIntervalDecimal(f.instance, &clock, 1, &mut 0.0, &mut 0) };
    refused(&fmu, "fmi3GetIntervalDecimal in Clock Activation Mode", &interval, "Initialization Mode only");
    refused(
        &fmu,
        "fmi3EvaluateDiscreteStates",
        &|f| unsafe { fmi3EvaluateDiscreteStates(f.instance) },
        "Scheduled Execution",
    );
    // The refusals left the next tick as it was.
    assert_eq!(fmu.activate(T), Status::Ok, "{}", fmu.last_message());
}

/// FMI 3.0.2 §2.2.8 (Overview of Clock types): a constant clock's interval
/// and shift are queried in Initialization Mode; the first report is
/// fmi3IntervalChanged, later ones fmi3IntervalUnchanged (the interval is constant).
#[test]
fn the_constant_clock_reports_its_interval_in_initialization_mode() {
    let d = description::controller_se();
    let clock = d.fmi3.clock.as_ref().unwrap().value_reference;
    let fmu = Fmi3::new(d, Kind::ScheduledExecution);
    let query = |fmu: &Fmi3| {
        let (mut interval, mut qualifier) = (f64::NAN, -1);
        let status = unsafe { fmi3GetIntervalDecimal(fmu.instance, &clock, 1, &mut interval, &mut qualifier) };
        (status, interval, qualifier)
    };
    assert_eq!(query(&fmu).0, Status::Error, "not in Instantiated");
    assert_eq!(unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
    // fmi3IntervalChanged = 2, fmi3IntervalUnchanged = 1 (fmi3FunctionTypes.h).
    assert_eq!(query(&fmu), (Status::Ok, 0.01, 2));
    assert_eq!(query(&fmu), (Status::Ok, 0.01, 1));
    let mut shift = f64::NAN;
    assert_eq!(unsafe { fmi3GetShiftDecimal(fmu.instance, &clock, 1, &mut shift) }, Status::Ok);
    assert_eq!(shift, 0.0);
    let other = clock - 1;
    assert_eq!(unsafe { fmi3GetIntervalDecimal(fmu.instance, &other, 1, &mut 0.0, &mut 0) }, Status::Error);
    assert!(fmu.last_message().contains("is not a clock"), "{}", fmu.last_message());
    assert_eq!(unsafe { fmi3Reset(fmu.instance) }, Status::Ok);
    assert_eq!(unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
    assert_eq!(query(&fmu), (Status::Ok, 0.01, 2), "reported anew after fmi3Reset");
}

/// The clocked outputs depend on no input of the same activation, only on
/// their clock: `ModelStructure` and fmi3GetVariableDependencies agree.
#[test]
fn the_outputs_depend_on_the_clock_only() {
    let d = description::controller_se();
    let clock = d.fmi3.clock.as_ref().unwrap().value_reference;
    let mut fmu = Fmi3::new(d, Kind::ScheduledExecution);
    fmu.init();
    for output in control_vrs(d).into_iter().chain([vr(d, "saturated_channels")]) {
        let entry = format!("<Output valueReference=\"{output}\" dependencies=\"{clock}\"/>");
        assert!(d.fmi3.xml.contains(&entry), "{entry}");
        let mut n = usize::MAX;
        assert_eq!(unsafe { fmi3GetNumberOfVariableDependencies(fmu.instance, output, &mut n) }, Status::Ok);
        assert_eq!(n, 1);
        let (mut of, mut independent, mut element, mut kind) = (9usize, 0u32, 9usize, 0i32);
        let status = unsafe {
            fmi3GetVariableDependencies(fmu.instance, output, &mut of, &mut independent, &mut element, &mut kind, 1)
        };
        assert_eq!(status, Status::Ok, "{}", fmu.last_message());
        assert_eq!((of, independent, element), (0, clock, 0));
    }
    // And the directional derivative of a command by a measured state of the same tick is 0.
    assert_eq!(fmu.activate(0.0), Status::Ok);
    let (unknown, known) = (control_vrs(d)[0], state_vrs(d)[0]);
    let mut out = f64::NAN;
    let status = unsafe { fmi3GetDirectionalDerivative(fmu.instance, &unknown, 1, &known, 1, &1.0, 1, &mut out, 1) };
    assert_eq!((status, out), (Status::Ok, 0.0), "{}", fmu.last_message());
}
