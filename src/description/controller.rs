//! The variable table of `HelicopterController.fmu`: the digital LQR
//! controller alone, with its sensors' noise and actuator limits, for a plant
//! of the user's (or `HelicopterPlant.fmu`).
//!
//! Its inputs carry the plant's output names (`u` … `d`), so that wiring plant
//! → controller connects equal names. It computes with one sample of delay
//! (`control_delay` = 1): its outputs never depend on its inputs at the same
//! instant, which `ModelStructure` declares, so a parallel (Jacobi) master
//! needs no iteration and a Gauss–Seidel one gets the same result.

use crate::description::parts::{self, Choice};
use crate::description::vocabulary::{Binding, ModelInfo, Table, Variable};
use crate::description::{pages, product_info};
use crate::model::layout::STATES;
use fmukit::{Causality, Dependencies, Structure};

pub static INFO: ModelInfo = product_info(
    "HelicopterController",
    "Digital LQR flight controller for the Yamaha R-50 linear model (Dharmayanda et al.): \
     sampled-data design, one sample of computation delay, actuator limits, sensor noise",
    build,
    structure,
    ("digital LQR flight controller for the Yamaha R-50", pages::CONTROLLER),
);

fn build(t: &mut Table) {
    t.time(Binding::Time).with_unit("s");
    parts::plant_choice(t, Choice::Integer);
    parts::tracking_choice(t, Choice::Integer);
    parts::sampling(t, 1, 1);
    parts::actuators(t);
    // Not the paper's weights: digitised with one sample of delay and limits
    // on, they saturate every channel and the helicopter diverges (REPORT.md
    // scenario 5a, docs/CONTROLLER.md).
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
        t.input(state.name, Binding::MeasuredState(k)).with_unit(state.unit).with_description(format!(
            "{} as measured (the plant's output {}; noise_std[{}] is added, the controller samples it at t0 + k Ts)",
            state.description,
            state.name,
            k + 1
        ));
    }
    parts::references(t);
    parts::control_outputs(t, "the controller's command in flight");
    parts::digital_gain(t, "");
}

fn structure(table: &[Variable], v: &Variable) -> Structure {
    match v.causality {
        // One sample of delay: no direct feedthrough from any input.
        Causality::Output => Structure {
            output: Some(Dependencies::Only(Vec::new())),
            derivative: None,
            initial: Some(Dependencies::All),
        },
        Causality::CalculatedParameter => Structure {
            initial: Some(Dependencies::Only(
                table.iter().filter(|k| k.causality == Causality::Parameter).map(|k| k.value_reference).collect(),
            )),
            ..Structure::default()
        },
        _ => Structure::default(),
    }
}
