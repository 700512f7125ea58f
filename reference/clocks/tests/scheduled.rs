//! The Clocks port through the in-process FMI 3.0 API: what fmukit refuses
//! of a scheduler (FMI 3.0.2 §5.2.1: once per clock and time, strictly
//! increasing; §2.2.8.2: a constant clock's ticks on its grid, none skipped;
//! no activation of an output clock), that a refused call changes nothing
//! (reading an interval or an output clock consumes it), and the clock rules
//! fmukit's registration checks (§2.4.4, the attributes of `ClockType`).
//! Expected values are the reference case's (reference/data/Clocks/fmi3_se_default.csv).
use std::ffi::{c_void, CString};
use std::ptr;

use clocks::fmi3::API;
use fmukit::{Edition, Status};

const IN_CLOCK1: u32 = 1001;
const IN_CLOCK2: u32 = 1002;
const IN_CLOCK3: u32 = 1003;
const OUT_CLOCK: u32 = 1005;
const TOTAL_TICKS: u32 = 2004;
/// `fmi3IntervalNotYetKnown`, `fmi3IntervalUnchanged`, `fmi3IntervalChanged`.
const NOT_YET_KNOWN: i32 = 0;
const UNCHANGED: i32 = 1;
const CHANGED: i32 = 2;

fn initialized() -> *mut c_void {
    let token = CString::new(clocks::FMUKIT_FMUS[0].identity(Edition::Fmi3)).unwrap();
    let name = CString::new("clocks").unwrap();
    // SAFETY: NUL-terminated strings that outlive the call; no callbacks.
    let fmu = unsafe {
        (API.fmi3InstantiateScheduledExecution)(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            ptr::null_mut(),
            None,
            None,
            None,
            None,
        )
    };
    assert!(!fmu.is_null());
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((API.fmi3EnterInitializationMode)(fmu, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!((API.fmi3ExitInitializationMode)(fmu), Status::Ok);
    }
    fmu
}

fn activate(fmu: *mut c_void, clock: u32, time: f64) -> Status {
    // SAFETY: a live instance.
    unsafe { (API.fmi3ActivateModelPartition)(fmu, clock, time) }
}

fn intervals(fmu: *mut c_void, clocks: &[u32]) -> (Status, Vec<(f64, i32)>) {
    let (mut values, mut qualifiers) = (vec![-1.0; clocks.len()], vec![-1; clocks.len()]);
    // SAFETY: the slices are valid for `clocks.len()` entries.
    let status = unsafe {
        (API.fmi3GetIntervalDecimal)(fmu, clocks.as_ptr(), clocks.len(), values.as_mut_ptr(), qualifiers.as_mut_ptr())
    };
    (status, values.into_iter().zip(qualifiers).collect())
}

fn ticked(fmu: *mut c_void, clocks: &[u32]) -> (Status, Vec<u8>) {
    let mut values = vec![9u8; clocks.len()];
    // SAFETY: as above.
    let status = unsafe { (API.fmi3GetClock)(fmu, clocks.as_ptr(), clocks.len(), values.as_mut_ptr()) };
    (status, values)
}

fn total_ticks(fmu: *mut c_void) -> i32 {
    let mut value = -1;
    // SAFETY: as above.
    assert_eq!(unsafe { (API.fmi3GetInt32)(fmu, &TOTAL_TICKS, 1, &mut value, 1) }, Status::Ok);
    value
}

fn free(fmu: *mut c_void) {
    // SAFETY: a live instance, freed once.
    unsafe { (API.fmi3FreeInstance)(fmu) }
}

#[test]
fn activations_off_the_rules_are_refused_and_count_nothing() {
    let fmu = initialized();
    assert_eq!(activate(fmu, IN_CLOCK1, 0.5), Status::Error, "0.5 is no tick of a 1 s grid from 0");
    assert_eq!(activate(fmu, IN_CLOCK1, 1.0), Status::Error, "the tick at 0 comes first");
    assert_eq!(activate(fmu, OUT_CLOCK, 0.0), Status::Error, "an output clock has no partition");
    assert_eq!(activate(fmu, IN_CLOCK2, f64::NAN), Status::Error);
    assert_eq!(activate(fmu, IN_CLOCK2, -1.0), Status::Error, "before the start time");
    assert_eq!(total_ticks(fmu), 0);

    assert_eq!(activate(fmu, IN_CLOCK1, 0.0), Status::Ok);
    assert_eq!(activate(fmu, IN_CLOCK2, 0.25), Status::Ok, "a triggered clock has no grid");
    assert_eq!(activate(fmu, IN_CLOCK2, 0.25), Status::Error, "once per clock and time");
    assert_eq!(activate(fmu, IN_CLOCK2, 0.125), Status::Error, "strictly increasing");
    assert_eq!(activate(fmu, IN_CLOCK1, 1.0 + 1e-12), Status::Ok, "within rounding of the next tick");
    assert_eq!(total_ticks(fmu), 3);
    free(fmu);
}

#[test]
fn reading_intervals_and_ticks_consumes_them_only_when_the_call_succeeds() {
    let fmu = initialized();
    assert_eq!(intervals(fmu, &[IN_CLOCK3]), (Status::Ok, vec![(0.0, NOT_YET_KNOWN)]));
    // A constant clock's interval is queried in Initialization Mode only
    // (FMI 3.0.2 §2.2.8, table "Overview of Clock types").
    assert_eq!(intervals(fmu, &[IN_CLOCK1]).0, Status::Error, "a constant interval, in Clock Activation Mode");
    for t in 0..=4 {
        assert_eq!(activate(fmu, IN_CLOCK1, f64::from(t)), Status::Ok);
        if t == 2 {
            // Three ticks so far: outClock has not ticked.
            assert_eq!(ticked(fmu, &[OUT_CLOCK]), (Status::Ok, vec![0]));
        }
    }
    // At t = 4 (five ticks) outClock ticked and inClock3's countdown was announced.
    assert_eq!(ticked(fmu, &[OUT_CLOCK, IN_CLOCK1]).0, Status::Error, "an input clock is not read");
    assert_eq!(intervals(fmu, &[IN_CLOCK3, IN_CLOCK2]).0, Status::Error, "a triggered clock has no interval");
    assert_eq!(ticked(fmu, &[OUT_CLOCK]), (Status::Ok, vec![1]), "the refused call left the tick");
    assert_eq!(ticked(fmu, &[OUT_CLOCK]), (Status::Ok, vec![0]), "read once");
    assert_eq!(intervals(fmu, &[IN_CLOCK3]), (Status::Ok, vec![(0.0, CHANGED)]), "the refused call left it changed");
    assert_eq!(intervals(fmu, &[IN_CLOCK3]), (Status::Ok, vec![(0.0, UNCHANGED)]));
    assert_eq!(activate(fmu, IN_CLOCK3, 4.0), Status::Ok, "the countdown's tick: 4 + 0");
    assert_eq!(total_ticks(fmu), 6);
    free(fmu);
}

/// A constant clock's interval in Initialization Mode: qualified Changed the
/// first time (nothing was reported before, FMI 3.0.2 §2.2.8.4), Unchanged
/// after; again Changed after fmi3Reset; a refused call commits nothing.
#[test]
fn a_constant_interval_is_reported_changed_once_per_initialization() {
    let fmu = initialized();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((API.fmi3Reset)(fmu), Status::Ok);
        assert_eq!((API.fmi3EnterInitializationMode)(fmu, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
    }
    assert_eq!(intervals(fmu, &[IN_CLOCK1, IN_CLOCK2]).0, Status::Error, "a triggered clock has no interval");
    assert_eq!(intervals(fmu, &[IN_CLOCK1]), (Status::Ok, vec![(1.0, CHANGED)]), "the refused call reported nothing");
    assert_eq!(intervals(fmu, &[IN_CLOCK1]), (Status::Ok, vec![(1.0, UNCHANGED)]));
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((API.fmi3Reset)(fmu), Status::Ok);
        assert_eq!((API.fmi3EnterInitializationMode)(fmu, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
    }
    assert_eq!(intervals(fmu, &[IN_CLOCK1]), (Status::Ok, vec![(1.0, CHANGED)]), "after a reset");
    free(fmu);
}

/// Registrations whose clocks break a rule of FMI 3.0.2 §2.4.4 / §2.2.8.2,
/// each refused with a message naming the variable and the rule.
mod rules {
    use fmukit::prelude::*;

    #[derive(Clone, Copy, PartialEq, Eq, Debug)]
    pub enum V {
        Time,
        Tick,
        Out,
    }

    macro_rules! probe {
        ($name:ident, $info:ident, $tick:expr, $out:expr) => {
            static $info: ModelInfo<V> = ModelInfo::new(stringify!($name), "A probe", |t| {
                t.time(V::Time);
                t.clock("tick", Causality::Input, $tick, V::Tick);
                t.clock("out", Causality::Output, $out, V::Out);
            });
            #[derive(Clone, Default)]
            pub struct $name;
            impl Model for $name {
                type Binding = V;
                const INFO: &'static ModelInfo<V> = &$info;
                fn get(&mut self, _: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
                    Err("nothing to get".into())
                }
                fn set(&mut self, _: &Variable<V>, _: usize, _: Value<'_>) -> ModelResult {
                    Err("nothing to set".into())
                }
            }
            impl ScheduledExecution for $name {
                fn partitions() -> &'static [V] {
                    &[V::Tick]
                }
                fn activate_model_partition(&mut self, _: &Variable<V>, _: f64) -> ModelResult {
                    Ok(())
                }
            }
        };
    }

    const fn attributes(kind: IntervalVariability, interval: Option<f64>, priority: Option<u32>) -> ClockAttributes {
        ClockAttributes { interval_variability: kind, interval, shift: None, priority, can_be_deactivated: false }
    }
    const TRIGGERED_OUT: ClockAttributes = attributes(IntervalVariability::Triggered, None, None);

    probe!(NoPriority, NO_PRIORITY_INFO, attributes(IntervalVariability::Triggered, None, None), TRIGGERED_OUT);
    probe!(
        PrioritisedOutput,
        PRIORITISED_OUTPUT_INFO,
        attributes(IntervalVariability::Triggered, None, Some(0)),
        attributes(IntervalVariability::Triggered, None, Some(1))
    );
    probe!(
        PeriodicOutput,
        PERIODIC_OUTPUT_INFO,
        attributes(IntervalVariability::Triggered, None, Some(0)),
        attributes(IntervalVariability::Constant, Some(1.0), None)
    );
    probe!(
        CountdownWithInterval,
        COUNTDOWN_INFO,
        attributes(IntervalVariability::Countdown, Some(1.0), Some(0)),
        TRIGGERED_OUT
    );
    probe!(Consistent, CONSISTENT_INFO, attributes(IntervalVariability::Countdown, None, Some(0)), TRIGGERED_OUT);

    fn refusal(fmu: &'static [Fmu]) -> String {
        match Registry::new(fmu).check() {
            Ok(()) => String::from("accepted"),
            Err(message) => message,
        }
    }

    #[test]
    fn each_broken_clock_rule_is_refused_by_name() {
        static NO_PRIORITY: [Fmu; 1] = [fmu::<NoPriority>().scheduled_execution().only_fmi3().build()];
        static PRIORITISED_OUTPUT: [Fmu; 1] = [fmu::<PrioritisedOutput>().scheduled_execution().only_fmi3().build()];
        static PERIODIC_OUTPUT: [Fmu; 1] = [fmu::<PeriodicOutput>().scheduled_execution().only_fmi3().build()];
        static COUNTDOWN: [Fmu; 1] = [fmu::<CountdownWithInterval>().scheduled_execution().only_fmi3().build()];
        static CONSISTENT: [Fmu; 1] = [fmu::<Consistent>().scheduled_execution().only_fmi3().build()];
        let cases = [
            (refusal(&NO_PRIORITY), "variable \"tick\": in Scheduled Execution every input clock needs a priority"),
            (refusal(&PRIORITISED_OUTPUT), "variable \"out\": an output clock must not have a priority"),
            (refusal(&PERIODIC_OUTPUT), "variable \"out\": an output clock's intervalVariability must be triggered"),
            (refusal(&COUNTDOWN), "variable \"tick\": intervalDecimal is for periodic clocks"),
        ];
        for (message, expected) in cases {
            assert!(message.contains(expected), "{message:?} does not say {expected:?}");
        }
        assert_eq!(refusal(&CONSISTENT), "accepted");
    }
}
