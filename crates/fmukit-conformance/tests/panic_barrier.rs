//! The panic barrier (fmukit's `abi::c_abi`): a test-only model that panics
//! in every method once armed. Each call that reaches it returns Error with
//! a logged message, the instance then refuses every call (Error) but
//! `fmi*FreeInstance`, which frees it, and nothing aborts the process.

use fmukit::prelude::*;
use fmukit::Status;
use fmukit_conformance::describe::FmuInfo;
use fmukit_conformance::ffi::{accepted, Instance2, Instance3, Make3};
use std::cell::Cell;
use std::ptr::{null, null_mut};

thread_local! {
    /// Armed: every method of the model panics (the calls run on the test's thread).
    static ARMED: Cell<bool> = const { Cell::new(false) };
}

fn boom() {
    if ARMED.with(Cell::get) {
        panic!("the test model panics, as armed");
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    X,
    DerX,
    K,
}

static INFO: ModelInfo<V> = ModelInfo::new("Panicking", "Panics in every method when armed", |t| {
    t.time(V::Time);
    t.state_output("x", 1.0, V::X);
    t.derivative(1, "der(x)", V::DerX);
    t.parameter("k", ValueType::Real, Start::Real(1.0), V::K);
})
.with_default_experiment(0.0, 1.0, 0.1);

#[derive(Clone, Debug, Default)]
pub struct Panicking {
    x: f64,
    k: f64,
}

impl Model for Panicking {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;
    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        boom();
        Ok(Value::Real(match v.binding {
            V::X => self.x,
            V::DerX => -self.k * self.x,
            _ => self.k,
        }))
    }
    fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
        boom();
        match (v.binding, value) {
            (V::X, Value::Real(x)) => self.x = x,
            (V::K, Value::Real(k)) => self.k = k,
            _ => return Err(format!("{} cannot be set", v.name)),
        }
        Ok(())
    }
    fn enter_initialization_mode(&mut self, _: f64, _: Option<f64>) -> ModelResult {
        boom();
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> ModelResult {
        boom();
        Ok(())
    }
}

impl ModelExchange for Panicking {
    fn set_time(&mut self, _: f64) -> ModelResult {
        boom();
        Ok(())
    }
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        boom();
        Ok(EventUpdate::default())
    }
}

impl CoSimulation for Panicking {
    fn step_to(&mut self, now: f64, end: f64) -> ModelResult {
        boom();
        self.x *= (-self.k * (end - now)).exp();
        Ok(())
    }
}

fmukit::snapshot_fields!(Panicking { x, k });

fmukit::export_fmus!(fmu::<Panicking>().co_simulation().model_exchange().fmu_states().build());

fn info() -> FmuInfo {
    fmukit_conformance::fmus(&FMUKIT).remove(0)
}

/// After the panic: every call refused with a message, then freed (by the wrapper's drop).
fn poisoned3(i: &Instance3, what: &str) {
    let a = &i.api;
    // SAFETY: the instance's pointer and legal arguments.
    let later = unsafe {
        [
            ("fmi3GetFloat64", (a.fmi3GetFloat64)(i.c, null(), 0, null_mut(), 0)),
            ("fmi3EnterInitializationMode", (a.fmi3EnterInitializationMode)(i.c, 0, 0.0, 0.0, 0, 0.0)),
            ("fmi3Reset", (a.fmi3Reset)(i.c)),
            ("fmi3Terminate", (a.fmi3Terminate)(i.c)),
            ("fmi3SetDebugLogging", (a.fmi3SetDebugLogging)(i.c, 1, 0, null())),
        ]
    };
    for (name, status) in later {
        assert_eq!(status, Status::Error, "{what}: after the panic {name} must return Error");
        assert!(
            i.last_message().contains("FreeInstance"),
            "{what}: {name} refused without saying why: {}",
            i.last_message()
        );
    }
}

fn poisoned2(i: &Instance2, what: &str) {
    let a = &i.api;
    // SAFETY: the instance's pointer and legal arguments.
    let later = unsafe {
        [
            ("fmi2GetReal", (a.fmi2GetReal)(i.c, null(), 0, null_mut())),
            ("fmi2SetupExperiment", (a.fmi2SetupExperiment)(i.c, 0, 0.0, 0.0, 0, 0.0)),
            ("fmi2Reset", (a.fmi2Reset)(i.c)),
            ("fmi2DoStep", (a.fmi2DoStep)(i.c, 0.0, 0.1, 1)),
        ]
    };
    for (name, status) in later {
        assert_eq!(status, Status::Error, "{what}: after the panic {name} must return Error");
        assert!(
            i.last_message().contains("FreeInstance"),
            "{what}: {name} refused without saying why: {}",
            i.last_message()
        );
    }
}

/// Arms the model, makes the call, disarms; the call must return Error with the panic logged.
fn armed(status: impl FnOnce() -> Status, log: &fmukit_conformance::ffi::LogBook, what: &str) {
    ARMED.with(|a| a.set(true));
    let status = status();
    ARMED.with(|a| a.set(false));
    assert_eq!(status, Status::Error, "{what}: a panic must return Error");
    assert!(log.last().contains("internal error"), "{what}: the panic was not logged: {}", log.last());
}

#[test]
fn every_fmi3_call_that_reaches_a_panicking_model_returns_error_and_poisons_the_instance() {
    let fmu = info();
    let e = fmu.fmi3.as_ref().unwrap();
    type Step<'a> = (&'a str, usize, Box<dyn Fn(&Instance3) -> Status>);
    // (what, how many setup calls before arming: 0 Instantiated, 1 Initialization Mode, 2 running, the call)
    let cs = Make3::CoSimulation { event_mode: false, early_return: false };
    let calls: Vec<(Make3, Step)> = vec![
        (
            cs,
            (
                "fmi3SetFloat64 in Instantiated",
                0,
                Box::new(|i| {
                    i.set(fmukit_conformance::describe::Ty::F64, &[3], &[fmukit_conformance::describe::Val::F64(2.0)])
                }),
            ),
        ),
        (
            cs,
            (
                "fmi3EnterInitializationMode",
                0,
                Box::new(|i| unsafe { (i.api.fmi3EnterInitializationMode)(i.c, 0, 0.0, 0.0, 0, 0.0) }),
            ),
        ),
        (
            cs,
            (
                "fmi3GetFloat64 in Initialization Mode",
                1,
                Box::new(|i| i.get(fmukit_conformance::describe::Ty::F64, &[1], 1).0),
            ),
        ),
        (cs, ("fmi3ExitInitializationMode", 1, Box::new(|i| unsafe { (i.api.fmi3ExitInitializationMode)(i.c) }))),
        (cs, ("fmi3DoStep", 2, Box::new(|i| i.do_step(0.0, 0.1).0))),
        (Make3::ModelExchange, ("fmi3UpdateDiscreteStates", 2, Box::new(|i| i.update_discrete_states().0))),
        (
            Make3::ModelExchange,
            (
                "fmi3GetContinuousStateDerivatives",
                2,
                Box::new(|i| unsafe { (i.api.fmi3GetContinuousStateDerivatives)(i.c, [0.0].as_mut_ptr(), 1) }),
            ),
        ),
    ];
    for (make, (what, setup, call)) in calls {
        let i = Instance3::new(FMUKIT.fmi3, e, make, "panicking", true).unwrap();
        // SAFETY: the instance's pointer.
        unsafe {
            if setup >= 1 {
                assert!(accepted((i.api.fmi3EnterInitializationMode)(i.c, 0, 0.0, 0.0, 0, 0.0)));
            }
            if setup >= 2 {
                assert!(accepted((i.api.fmi3ExitInitializationMode)(i.c)));
            }
        }
        armed(|| call(&i), &i.log, what);
        poisoned3(&i, what);
        // The wrapper's drop calls fmi3FreeInstance: it must free without aborting.
    }
}

#[test]
fn every_fmi2_call_that_reaches_a_panicking_model_returns_error_and_poisons_the_instance() {
    let fmu = info();
    let e = fmu.fmi2.as_ref().unwrap();
    type Call = Box<dyn Fn(&Instance2) -> Status>;
    let calls: Vec<(bool, &str, usize, Call)> = vec![
        (
            false,
            "fmi2SetReal in Instantiated",
            0,
            Box::new(|i| {
                i.set(fmukit_conformance::describe::Ty::F64, &[3], &[fmukit_conformance::describe::Val::F64(2.0)])
            }),
        ),
        (false, "fmi2EnterInitializationMode", 0, Box::new(|i| unsafe { (i.api.fmi2EnterInitializationMode)(i.c) })),
        (false, "fmi2DoStep", 2, Box::new(|i| unsafe { (i.api.fmi2DoStep)(i.c, 0.0, 0.1, 1) })),
        (true, "fmi2NewDiscreteStates", 2, Box::new(|i| fmukit_conformance::table2::new_discrete_states(i).0)),
    ];
    for (me, what, setup, call) in calls {
        let i = Instance2::new(FMUKIT.fmi2, e, me, "panicking").unwrap();
        // SAFETY: the instance's pointer.
        unsafe {
            assert!(accepted((i.api.fmi2SetupExperiment)(i.c, 0, 0.0, 0.0, 0, 0.0)));
            if setup >= 1 {
                assert!(accepted((i.api.fmi2EnterInitializationMode)(i.c)));
            }
            if setup >= 2 {
                assert!(accepted((i.api.fmi2ExitInitializationMode)(i.c)), "{what}: {}", i.last_message());
            }
        }
        armed(|| call(&i), &i.log, what);
        poisoned2(&i, what);
    }
}

/// The harness's own checks pass on this model when it is not armed.
#[test]
fn the_conformance_checks_pass_on_the_disarmed_model() {
    let options = fmukit_conformance::Options { fuzz_calls: 500, ..Default::default() };
    fmukit_conformance::check(&FMUKIT, &options);
}
