//! Stair ends the run at t = 9 (counter 10), in Co-Simulation of both
//! editions: in FMI 3.0 an importer that steps on is told again (the
//! Reference FMUs' way, fmukit::solver), in FMI 2.0 the slave is then in
//! stepFailed and refuses further steps (FMI 2.0.5 §4.2.4): what fmpy's runs
//! need, checked here without fmpy.
use fmukit::component::AnyInstance;
use fmukit::logging::Logger;
use fmukit::{Edition, Interface, Options, Status};

const COUNTER: u32 = 1;
const H: f64 = 0.2;

fn co_simulation(edition: Edition, event_mode_used: bool) -> Box<dyn AnyInstance> {
    let options = Options { interface: Interface::CoSimulation, edition, event_mode_used, early_return_allowed: false };
    let fmu = &stair::FMUKIT_REGISTRY.fmus()[0];
    let mut i = match fmu.instantiate(Logger::new(None, "stair", false), options, None, "stair") {
        Ok(i) => i,
        Err((_, e)) => panic!("instantiate: {}", e.message),
    };
    i.setup_experiment(0.0, Some(10.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    if event_mode_used {
        assert!(!i.new_discrete_states().unwrap().terminate_simulation);
        i.enter_step_mode().unwrap();
    }
    i
}

fn counter(i: &mut dyn AnyInstance) -> i32 {
    let mut out = [0];
    i.get_i32("GetInteger", &[COUNTER], &mut out).unwrap();
    out[0]
}

#[test]
fn fmi2_step_to_nine_is_discarded_with_the_simulation_ended() {
    let mut i = co_simulation(Edition::Fmi2, false);
    // 0.2 s steps: 44 of them reach t = 8.8 with counter 9 (ticks at 1, 2, …, 8).
    for n in 0..44 {
        i.do_step(f64::from(n) * H, H).unwrap();
    }
    assert_eq!(counter(&mut *i), 9);
    assert!(!i.simulation_ended());
    let refused = i.do_step(44.0 * H, H).unwrap_err();
    assert_eq!(refused.status, Status::Discard);
    assert!(i.simulation_ended(), "fmi2GetBooleanStatus(fmi2Terminated) must be true");
    assert_eq!(i.time(), 45.0 * H, "fmi2LastSuccessfulTime");
    assert_eq!(counter(&mut *i), 10);
    // stepFailed (FMI 2.0.5 §4.2.4): no further step, and nothing moves; the values stay readable.
    let refused = i.do_step(i.time(), H).unwrap_err();
    assert_eq!(refused.status, Status::Error);
    assert!(refused.message.contains("stepFailed"), "{}", refused.message);
    assert_eq!(i.time(), 45.0 * H);
    assert_eq!(counter(&mut *i), 10);
}

#[test]
fn fmi3_event_mode_request_to_end_is_reported_by_the_next_step() {
    let mut i = co_simulation(Edition::Fmi3, true);
    let mut t = 0.0;
    for n in 0..45 {
        let outcome = i.do_step_until_event(t, H).unwrap();
        assert!(!outcome.terminate_simulation);
        t = f64::from(n + 1) * H;
        // The ticks at whole seconds wait for the importer's event update.
        let tick = (n + 1) % 5 == 0;
        assert_eq!(outcome.event_handling_needed, tick, "t = {t}");
        if tick {
            i.enter_event_mode().unwrap();
            let update = i.new_discrete_states().unwrap();
            assert_eq!(update.terminate_simulation, n + 1 == 45, "t = {t}");
            assert_eq!(update.next_event_time, Some(f64::from((n + 1) / 5 + 1)));
            i.enter_step_mode().unwrap();
        }
    }
    assert_eq!(counter(&mut *i), 10);
    // fmpy steps on although the update asked to end; the step says so again.
    let outcome = i.do_step_until_event(t, H).unwrap();
    assert!(outcome.terminate_simulation);
    assert_eq!(counter(&mut *i), 10);
}
