//! The variable table of `Helicopter.fmu`: the plant of eq. (11) closed by the
//! LQR controller (the paper's continuous one, or the digital one), with
//! commands, pilot inputs, gusts and measurement noise.

use crate::description::parts::{self, Choice};
use crate::description::plant::{self as plant_table, gust_enters, A_STRUCTURE, B_STRUCTURE};
use crate::description::scales;
use crate::description::variables::{
    lowercase_first, value_references_where, Causality, DefaultExperiment, Dependencies, Initial, Start, Structure,
    ValueType,
};
use crate::description::vocabulary::{gain_unit, Binding, ModelInfo, Table, Variable, ARRAY_DESCRIPTIONS, UNITS};
use crate::model::layout::{INPUTS, STATES};

pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "Helicopter",
    description: "Yamaha R-50 small-scale helicopter: 13-state linear model (Dharmayanda et al., \
                  Mettler's identified structure) with an LQR controller",
    fmi2: true,
    co_simulation: true,
    model_exchange: true,
    sample_clock: None,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 20.0, step_size: 0.01 },
    units: &UNITS,
    array_descriptions: &ARRAY_DESCRIPTIONS,
    build,
    structure,
};

/// The table, in value-reference order: time, parameters, inputs, outputs,
/// calculated parameters, state derivatives (Model Exchange).
fn build(t: &mut Table) {
    t.time(Binding::Time);
    parts::plant_choice(t, Choice::Enumeration);
    parts::tracking_choice(t, Choice::Enumeration);
    t.parameter("controller_enabled", ValueType::Boolean, Start::Boolean(true), Binding::ControllerEnabled)
        .with_description("LQR controller on; false: open loop, delta = pilot inputs");
    parts::controller_type(t);
    parts::sampling(t, 0, 0);
    parts::actuators(t);
    parts::lqr_weights(t, Choice::Enumeration, "custom", "the paper's Q and R of Section 4");
    parts::measurement_noise(t);
    scales::plant_scales(t);
    scales::design_scales(t);
    parts::references(t);
    for (k, input) in INPUTS.iter().enumerate() {
        let description = lowercase_first(input.description);
        t.input(format!("pilot_{}", input.name), Binding::Pilot(k))
            .with_unit(input.unit)
            .with_description(format!("Pilot {description}, added to the controller's command"));
    }
    parts::gust_inputs(t);
    parts::state_outputs(t);
    parts::control_outputs(t, "pilot plus controller");
    for (row, input) in INPUTS.iter().enumerate() {
        for (col, state) in STATES.iter().enumerate() {
            t.calculated(format!("K[{},{}]", row + 1, col + 1), Binding::Gain(row, col))
                .with_unit(gain_unit(state.unit))
                .with_description(format!(
                    "Continuous LQR gain from state {} to control {} in delta = -K x ({} per {}; the paper's design \
                     with the chosen weights, also when it does not act)",
                    state.name, input.name, input.unit, state.unit
                ));
        }
    }
    parts::digital_gain(t, " (0 unless controller_type = digital and the controller is enabled)");
    parts::eigenvalues(t);
    plant_table::continuous_states(t, "A x + B delta + E gust with the applied controls delta of the acting law");
}

/// `ModelStructure`. The knowns of `Outputs` and `Derivatives` are the inputs
/// and, in Model Exchange, the continuous states (FMI 2.0, section 2.2.8);
/// which law acts is a parameter, so each list is the union over the laws
/// (continuous, digital, open loop), the flight conditions and the variants.
fn structure(table: &[Variable], v: &Variable) -> Structure {
    let state = |k: &Variable| matches!(k.binding, Binding::State(_));
    let output = match v.binding {
        // A state output is the state itself: no input feeds through (in
        // Co-Simulation it moves only during fmi2DoStep).
        Binding::State(k) => {
            Some(Dependencies::Only(value_references_where(table, |s| s.binding == Binding::State(k))))
        }
        // delta_i = sat(pilot_i + controller(x, references)): every reference
        // (which ones a law uses is a parameter, not structure), its own pilot
        // channel, and every state (continuous law: -K x; digital: the command
        // computed from x at a sample, in event mode).
        Binding::Control(i) => Some(Dependencies::Only(value_references_where(table, |k| {
            matches!(k.binding, Binding::Reference(_)) || k.binding == Binding::Pilot(i) || state(k)
        }))),
        // Saturation depends on every channel's command.
        Binding::SaturatedChannels => Some(Dependencies::Only(value_references_where(table, |k| {
            matches!(k.binding, Binding::Reference(_) | Binding::Pilot(_)) || state(k)
        }))),
        _ if v.causality == Causality::Output => Some(Dependencies::All),
        _ => None,
    };
    let derivative = match v.binding {
        Binding::Derivative(row) => Some(Dependencies::Only(derivative_dependencies(table, row))),
        _ => None,
    };
    let is_initial_unknown = v.causality == Causality::CalculatedParameter
        || (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
        || v.derivative_of.is_some();
    let plant =
        |k: &Variable| matches!(k.binding, Binding::FlightCondition | Binding::ModelVariant | Binding::Scale(_));
    let initial = is_initial_unknown.then(|| match v.binding {
        // The LQR design of the chosen plant with the chosen weights, whether
        // or not the controller acts.
        Binding::Gain(..) => Dependencies::Only(value_references_where(table, |k| {
            parts::is_design_parameter(k.binding) || matches!(k.binding, Binding::DesignScale(_))
        })),
        Binding::DigitalGain(..) => Dependencies::Only(value_references_where(table, |k| {
            parts::is_design_parameter(k.binding)
                || matches!(
                    k.binding,
                    Binding::DesignScale(_)
                        | Binding::ControllerEnabled
                        | Binding::ControllerType
                        | Binding::SamplePeriod
                        | Binding::ControlDelay
                )
        })),
        // Eigenvalues of the open-loop A only.
        Binding::EigRe(_) | Binding::EigIm(_) => Dependencies::Only(value_references_where(table, plant)),
        // The outputs and derivatives at t = 0 involve noise, the controller and the inputs.
        _ => Dependencies::All,
    });
    Structure { output, derivative, initial }
}

/// `der(x_row) = A x + B delta + E gust` with `delta` the applied control: the
/// states of row `row` of A; where B's row is nonzero, every state (through
/// `-K x`), every reference and the pilot channels of that row; the gusts of E.
fn derivative_dependencies(table: &[Variable], row: usize) -> Vec<u32> {
    let controlled = !B_STRUCTURE[row].is_empty();
    value_references_where(table, |k| match k.binding {
        Binding::State(j) => controlled || A_STRUCTURE[row].contains(&j),
        Binding::Reference(_) => controlled,
        Binding::Pilot(j) => B_STRUCTURE[row].contains(&j),
        Binding::Gust(j) => gust_enters(row, j),
        _ => false,
    })
}
