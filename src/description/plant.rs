//! The variable table of `HelicopterPlant.fmu`: the open-loop plant of eq. (11)
//! alone, driven by the controls and the gust, for a controller of the user's
//! (or `HelicopterController.fmu`). Also the Model Exchange parts both
//! simulation-backed FMUs with the plant inside share: the `der()` variables,
//! the states' nominal values and the structure of eq. (11).

use crate::control::weights::X_MAX;
use crate::description::parts::{self, Choice};
use crate::description::vocabulary::{derivative_unit, Binding, ModelInfo, Table, Variable};
use crate::description::{pages, product_info};
use crate::model::layout::input::{COL, LAT, LON, PED};
use crate::model::layout::state::{A, B, C, D, P, PHI, Q, R, R_FB, THETA, U, V, W};
use crate::model::layout::{GUST_STATE, INPUTS, N_STATES, STATES};
use fmukit::variables::{lowercase_first, value_references_where};
use fmukit::{Causality, Dependencies, Structure};

pub static INFO: ModelInfo = product_info(
    "HelicopterPlant",
    "Yamaha R-50 small-scale helicopter, open-loop 13-state linear model (Dharmayanda et al., \
     Mettler's identified structure), driven by the four controls and a gust",
    build,
    structure,
    ("Yamaha R-50 helicopter, open-loop plant", pages::PLANT),
);

fn build(t: &mut Table) {
    t.time(Binding::Time).with_unit("s");
    parts::plant_choice(t, Choice::Integer);
    crate::description::scales::plant_scales(t);
    for (k, input) in INPUTS.iter().enumerate() {
        t.input(format!("delta_{}", input.name), Binding::Control(k)).with_unit(input.unit).with_description(format!(
            "Applied {} (held over each step: the plant is exact for piecewise-constant controls)",
            lowercase_first(input.description)
        ));
    }
    parts::gust_inputs(t);
    parts::state_outputs(t);
    parts::eigenvalues(t);
    continuous_states(t, "A x + B delta + E gust");
}

/// Which states enter each row of `A` (state order of eq. (11)): Mettler's
/// structure of `docs/MODEL.md`, the union over both flight conditions and both
/// variants (the trim couplings `Xr, Yr, Zp, Zq` of the physical variant
/// included). `tests/model_exchange.rs` checks it against the matrices.
pub const A_STRUCTURE: [&[usize]; N_STATES] = [
    &[U, THETA, A, R],
    &[V, PHI, B, R],
    &[U, V, B, W],
    &[U, V, A, W],
    &[P],
    &[Q],
    &[Q, A, B, C],
    &[P, A, B, D],
    &[P, Q, A, B, W, R],
    &[V, P, W, R, R_FB],
    &[R, R_FB],
    &[Q, C],
    &[P, D],
];

/// Which controls enter each row of `B`, as [`A_STRUCTURE`].
pub const B_STRUCTURE: [&[usize]; N_STATES] =
    [&[], &[PED], &[], &[COL], &[], &[], &[LAT, LON], &[LAT, LON], &[COL], &[PED, COL], &[], &[LON], &[LAT]];

/// Whether gust component `k` enters row `row`: `E = −A[:, (u, v, w)]`.
pub fn gust_enters(row: usize, k: usize) -> bool {
    A_STRUCTURE[row].contains(&GUST_STATE[k])
}

/// Model Exchange: the nominal value of every state (its typical magnitude, the
/// allowable deviations of `control::weights::X_MAX`: 8 ft/s, 1 rad/s, 0.25 rad,
/// …) and one `der(x)` variable per state, appended in state order, so that the
/// continuous-state vector of `fmi2GetContinuousStates` is `x` of eq. (11).
/// `right_hand_side` names what the derivative is.
pub fn continuous_states(t: &mut Table, right_hand_side: &str) {
    for (k, state) in STATES.iter().enumerate() {
        let variable = t.by_binding_mut(Binding::State(k)).expect("the state outputs come first");
        variable.with_nominal(X_MAX[k]);
        let of = variable.value_reference;
        t.derivative(of, format!("der({})", state.name), Binding::Derivative(k))
            .with_unit(derivative_unit(state.unit))
            .with_description(format!(
                "Time derivative of {} ({}): {right_hand_side}, at the current time, states and inputs",
                state.name,
                lowercase_first(state.description)
            ));
    }
}

/// The value reference of the state output `k`.
fn state_reference(table: &[Variable], k: usize) -> Vec<u32> {
    value_references_where(table, |v| v.binding == Binding::State(k))
}

/// `ModelStructure/Derivatives` of `der(x_row)` of the open-loop plant: the states
/// of row `row` of A, the control inputs of its row of B, the gusts of its row of E.
fn plant_derivative(table: &[Variable], row: usize) -> Vec<u32> {
    value_references_where(table, |k| match k.binding {
        Binding::State(j) => A_STRUCTURE[row].contains(&j),
        Binding::Control(j) => k.causality == Causality::Input && B_STRUCTURE[row].contains(&j),
        Binding::Gust(j) => gust_enters(row, j),
        _ => false,
    })
}

fn structure(table: &[Variable], v: &Variable) -> Structure {
    let plant =
        |k: &Variable| matches!(k.binding, Binding::FlightCondition | Binding::ModelVariant | Binding::Scale(_));
    match v.binding {
        // An output that is a continuous state depends on that state only (in
        // Model Exchange it is a known; in Co-Simulation it moves only during
        // fmi2DoStep: no input feeds through). At t0 it is its start value
        // (initial = exact): a known of Initialization Mode, no initial unknown.
        Binding::State(k) => {
            Structure { output: Some(Dependencies::Only(state_reference(table, k))), derivative: None, initial: None }
        }
        // der(x) = A x + B delta + E gust; at t0 the initial states (knowns
        // there, initial = exact), the inputs of its row and the plant choice.
        Binding::Derivative(row) => {
            let dependencies = plant_derivative(table, row);
            let initial = value_references_where(table, |k| plant(k) || dependencies.contains(&k.value_reference));
            Structure {
                derivative: Some(Dependencies::Only(dependencies)),
                initial: Some(Dependencies::Only(initial)),
                ..Structure::default()
            }
        }
        Binding::EigRe(_) | Binding::EigIm(_) => Structure {
            initial: Some(Dependencies::Only(value_references_where(table, plant))),
            ..Structure::default()
        },
        _ if v.causality == Causality::Output => Structure { output: Some(Dependencies::All), ..Structure::default() },
        _ => Structure::default(),
    }
}
