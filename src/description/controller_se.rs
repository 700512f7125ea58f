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
use crate::description::vocabulary::{Binding, ModelInfo, Table, Variable};
use crate::description::{pages, product_info};
use crate::model::layout::{INPUTS, REFERENCES, STATES};
use fmukit::variables::lowercase_first;
use fmukit::{Causality, Dependencies, Structure, ValueType, Variability};

/// The clock's constant interval (s): the sample period the partition is designed for.
pub const SAMPLE_PERIOD: f64 = 0.01;

pub static INFO: ModelInfo = product_info(
    "HelicopterControllerSE",
    "Digital LQR flight controller for the Yamaha R-50 linear model (Dharmayanda et al.) as a \
     Scheduled Execution partition: its 100 Hz sample is a time-based input clock; one sample of \
     computation delay, actuator limits, sensor noise",
    build,
    structure,
    ("the digital LQR flight controller as a Scheduled Execution partition", pages::CONTROLLER_SE),
)
.with_default_experiment(0.0, 20.0, SAMPLE_PERIOD)
.with_documentation(fmukit::Documentation {
    title: "the digital LQR flight controller as a Scheduled Execution partition",
    introduction: pages::CONTROLLER_SE,
    // No FMI 2.0 edition to compare with: the section on arrays only.
    fmi3_introduction: pages::FMI3_ONLY,
});

fn build(t: &mut Table) {
    t.time(Binding::Time).with_unit("s");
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
    let mut clocked = Vec::new();
    for (k, state) in STATES.iter().enumerate() {
        t.input(state.name, Binding::MeasuredState(k))
            .with_variability(Variability::Discrete)
            .with_unit(state.unit)
            .with_description(format!(
                "{} as measured (the plant's output {}), set for the tick t_k before its activation; noise_std[{}] \
                 is added when the partition samples it",
                state.description,
                state.name,
                k + 1
            ));
        clocked.push(Binding::MeasuredState(k));
    }
    for (k, reference) in REFERENCES.iter().enumerate() {
        t.input(reference.name, Binding::Reference(k))
            .with_variability(Variability::Discrete)
            .with_unit(reference.unit)
            .with_description(format!("{} (set for the tick t_k before its activation)", reference.description));
        clocked.push(Binding::Reference(k));
    }
    for (k, input) in INPUTS.iter().enumerate() {
        t.typed_output(format!("delta_{}", input.name), ValueType::Real, Variability::Discrete, Binding::Control(k))
            .with_unit(input.unit)
            .with_description(format!(
                "Applied {} after the activation at t_k: the command computed at t_(k-1), after the actuator \
                 limits (0 after the activation at the start time)",
                lowercase_first(input.description)
            ));
        clocked.push(Binding::Control(k));
    }
    t.discrete_output("saturated_channels", Binding::SaturatedChannels)
        .with_description("How many control channels of the outputs are at their actuator limit (0 without limits)");
    clocked.push(Binding::SaturatedChannels);
    parts::digital_gain(t, "");
    crate::description::clock::sample_clock(t, SAMPLE_PERIOD, &clocked);
}

fn structure(table: &[Variable], v: &Variable) -> Structure {
    match v.causality {
        // One sample of delay: no input of the same activation feeds through;
        // a clocked output depends on its clock (§2.4.8: the dependencies
        // include "also the dependencies of clocked variables on their
        // clocks"). Clocked outputs are no initial unknowns (§2.4.8 InitialUnknown:
        // outputs "that are not clocked variables", and clocked ones only if
        // the FMU initializes them in Initialization Mode; these are computed
        // by the activations).
        Causality::Output => {
            Structure { output: Some(Dependencies::Only(v.clocks.clone())), derivative: None, initial: None }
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
