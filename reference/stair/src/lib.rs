//! A stair signal from time events (the Reference FMUs' `Stair`): the
//! discrete output `counter` starts at 1 and goes up by one at every whole
//! second, `t = 1, 2, …`, each a time event the model announces in advance
//! (`nextEventTime`). No continuous states, no state events.
//!
//! Model Exchange, Co-Simulation by fmukit's solver (steps of 0.2 s; a time
//! event is due at the first step that reaches it, [`fmukit::solver`]), FMU
//! states. As in the Reference FMU v0.0.39:
//! - the model **ends the run itself** when `counter` reaches 10 (at t = 9):
//!   the event update reports `terminateSimulation`, so fmpy stops there,
//!   before the stop time of 10 s (`fmi2DoStep` returns `fmi2Discard` and
//!   `fmi2GetBooleanStatus(fmi2Terminated)` is true; `fmi3DoStep` reports
//!   `terminateSimulation`);
//! - the first event is at t = 1 whatever the start time, and an event is
//!   counted when the time is within 1e-5 of it;
//! - `counter` may be set before initialization to at most 9, although its
//!   `max` is 10 (a counter set to 10 could not count once more);
//! - an event update that would count past 10 is an error.
//!
//! Not reproduced: the FMI 3.0 Reference FMU also counts an event due when
//! `counter` is *read* in Event Mode (its `fmi3GetInt32` updates it); here a
//! read changes nothing and only the event update counts. No reference case
//! reads in Event Mode.
use fmukit::prelude::*;
use fmukit::solver::is_close;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    Counter,
}

/// The count at which the model ends the simulation.
const LAST: i32 = 10;

static INFO: ModelInfo<V> = ModelInfo::new("Stair", "This model generates a stair signal using time events", |t| {
    t.time(V::Time);
    let discrete_state = (Causality::Output, Variability::Discrete, Some(Initial::Exact));
    t.push("counter", discrete_state, ValueType::Integer, V::Counter)
        .with_start(Start::Integer(1))
        .with_max(f64::from(LAST))
        .with_description("counts the seconds");
})
.with_default_experiment(0.0, 10.0, 0.2);

#[derive(Clone, Debug, Default)]
pub struct Stair {
    counter: i32,
    /// The next whole second at which `counter` goes up.
    next_event_time: f64,
    time: f64,
}

impl Model for Stair {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;
    fn instantiated(&mut self, _: &Context<'_>) -> ModelResult {
        self.next_event_time = 1.0;
        Ok(())
    }
    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        match v.binding {
            V::Counter => Ok(Value::Integer(self.counter)),
            V::Time => unreachable!("fmukit answers the time"),
        }
    }
    fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
        match (v.binding, value) {
            (V::Counter, Value::Integer(n)) if n < LAST => self.counter = n,
            (V::Counter, Value::Integer(n)) => {
                return Err(format!("counter = {n}: it can start at most at {}, to count up to {LAST}", LAST - 1))
            }
            _ => return Err(format!("{} cannot be set", v.name)),
        }
        Ok(())
    }
    fn enter_initialization_mode(&mut self, start_time: f64, _: Option<f64>) -> ModelResult {
        self.time = start_time;
        Ok(())
    }
}

impl ModelExchange for Stair {
    fn set_time(&mut self, time: f64) -> ModelResult {
        self.time = time;
        Ok(())
    }

    fn next_event_time(&self) -> Option<f64> {
        Some(self.next_event_time)
    }

    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        if is_close(self.time, self.next_event_time) {
            if self.counter >= LAST {
                return Err(format!("counter = {} cannot count past {LAST}", self.counter));
            }
            self.counter += 1;
            self.next_event_time += 1.0;
        }
        Ok(EventUpdate {
            terminate_simulation: self.counter >= LAST,
            next_event_time: Some(self.next_event_time),
            ..EventUpdate::default()
        })
    }
}

fmukit::snapshot_fields!(Stair { counter, next_event_time, time });

fmukit::export_fmus!(fmu::<Stair>().model_exchange().co_simulation_by_solver(0.2).fmu_states().build());
