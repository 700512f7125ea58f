//! The variable table of `HelicopterControllerSE.fmu` (FMI 3.0 only): the
//! digital controller of `HelicopterController.fmu` as one model partition
//! for Scheduled Execution, its sample a time-based input clock.
//!
//! Why an FMU of its own: FMI 3.0.2 §2.3.1 (`fmi3InstantiateCoSimulation`,
//! `eventModeUsed`) says "For FMUs that have clocks, eventModeUsed = fmi3True
//! is required", and fmpy's `simulate_fmu`, fmusim and rust-fmi instantiate
//! Co-Simulation with eventModeUsed = false. A Scheduled Execution partition
//! needs its inputs and outputs to be clocked variables of its clock (the
//! standard's example `docs/examples/scheduled_execution.xml`, the Reference
//! FMUs' Clocks), and a description with a clock could not serve those
//! Co-Simulation importers. So `HelicopterController.fmu` keeps Co-Simulation
//! (no clock), and this FMU offers `<ScheduledExecution>` only.
//!
//! The clock is `constant` (§2.2.8, table "Overview of Clock types"): its
//! interval is the FMU's, declared as `intervalDecimal` ([`SAMPLE_PERIOD`]),
//! because the design (the digital LQR gain) is made for one sample period.
//! There is therefore no `sample_period` parameter, and no `control_delay`:
//! the partition always computes with one sample of delay.
//!
//! One tick: the scheduler sets the clocked inputs (measured states and
//! references) for the tick t_k, activates the partition at t_k, which takes
//! the sample (with the sensor noise of t_k), computes c_k, and outputs
//! c_(k-1), the command computed at the previous tick (0 before the first).
//! So no output depends on an input of the same activation; `ModelStructure`
//! lists only the clock among the outputs' dependencies.

use crate::description::parts::{self, Choice};
use crate::description::variables::{lowercase_first, Causality, DefaultExperiment, Dependencies, Structure};
use crate::description::vocabulary::{Binding, ModelInfo, Table, Variable, ARRAY_DESCRIPTIONS, UNITS};
use crate::model::layout::{INPUTS, REFERENCES, STATES};

/// The clock's constant interval (s): the sample period the partition is designed for.
pub const SAMPLE_PERIOD: f64 = 0.01;

pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "HelicopterControllerSE",
    description: "Digital LQR flight controller for the Yamaha R-50 linear model (Dharmayanda et al.) as a \
                  Scheduled Execution partition: its 100 Hz sample is a time-based input clock; one sample of \
                  computation delay, actuator limits, sensor noise",
    fmi2: false,
    co_simulation: false,
    model_exchange: false,
    sample_clock: Some(SAMPLE_PERIOD),
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 20.0, step_size: SAMPLE_PERIOD },
    units: &UNITS,
    array_descriptions: &ARRAY_DESCRIPTIONS,
    build,
    structure,
};

fn build(t: &mut Table) {
    t.time(Binding::Time);
    parts::plant_choice(t, Choice::Integer);
    parts::tracking_choice(t, Choice::Integer);
    parts::actuators(t);
    parts::lqr_weights(
        t,
        Choice::Integer,
        "bryson",
        "a design that stays inside delta_max and settles; the paper's Q, R digitised with limits on saturate and \
         diverge (docs/CONTROLLER.md)",
    );
    parts::measurement_noise(t);
    crate::description::scales::design_scales(t);
    for (k, state) in STATES.iter().enumerate() {
        t.clocked_input(state.name, Binding::MeasuredState(k)).with_unit(state.unit).with_description(format!(
            "{} as measured (the plant's output {}), set for the tick t_k before its activation; noise_std[{}] is \
             added when the partition samples it",
            state.description,
            state.name,
            k + 1
        ));
    }
    for (k, reference) in REFERENCES.iter().enumerate() {
        t.clocked_input(reference.name, Binding::Reference(k))
            .with_unit(reference.unit)
            .with_description(format!("{} (set for the tick t_k before its activation)", reference.description));
    }
    for (k, input) in INPUTS.iter().enumerate() {
        t.clocked_output(format!("delta_{}", input.name), Binding::Control(k)).with_unit(input.unit).with_description(
            format!(
                "Applied {} after the activation at t_k: the command computed at t_(k-1), after the actuator \
                 limits (0 after the activation at the start time)",
                lowercase_first(input.description)
            ),
        );
    }
    t.discrete_output("saturated_channels", Binding::SaturatedChannels)
        .clocked()
        .with_description("How many control channels of the outputs are at their actuator limit (0 without limits)");
    parts::digital_gain(t, "");
}

fn structure(table: &[Variable], v: &Variable) -> Structure {
    match v.causality {
        // One sample of delay: no input of the same activation feeds through.
        // The outputs' dependency on the clock is the clock's own, added
        // where the clock is known (`xml3.rs`, `fmi3/dependencies.rs`).
        // Clocked outputs are no initial unknowns (§2.4.8 InitialUnknown:
        // outputs "that are not clocked variables", and clocked ones only if
        // the FMU initializes them in Initialization Mode; these are computed
        // by the activations).
        Causality::Output => {
            Structure { output: Some(Dependencies::Only(Vec::new())), derivative: None, initial: None }
        }
        Causality::CalculatedParameter => Structure {
            initial: Some(Dependencies::Only(
                table.iter().filter(|k| k.causality == Causality::Parameter).map(|k| k.value_reference).collect(),
            )),
            ..Structure::default()
        },
        _ => Structure::default(),
    }
}
