//! The groups of variables the FMUs' tables are made of: each FMU's table
//! (`helicopter.rs`, `plant.rs`, `controller.rs`) lists the groups it has, so
//! that a variable shared by several FMUs is written once.

use crate::control::weights::{DELTA_MAX, PAPER_Q_DIAG, PAPER_R_DIAG, X_MAX};
use crate::description::vocabulary::{
    gain_unit, weight_unit, Binding, Table, CONTROLLER_TYPE, FLIGHT_CONDITION, MODEL_VARIANT, TRACKING_LAW, WEIGHT_SET,
};
use crate::model::layout::{GUSTS, INPUTS, N_STATES, REFERENCES, STATES};
use fmukit::variables::lowercase_first;
use fmukit::{EnumerationType, Start, ValueType};

/// How a choice among named items is declared: as an FMI Enumeration (the
/// monolith, for importers that show the items), or as an Integer with
/// `min`/`max` and the items in the description (the split FMUs: libcosim
/// ignores Enumeration variables, and what its users must set has to reach it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Choice {
    Enumeration,
    Integer,
}

/// One choice parameter, `start` the value of an item of `ty`.
pub fn choice(
    t: &mut Table,
    declared: Choice,
    name: &str,
    ty: &'static EnumerationType,
    start: i32,
    binding: Binding,
    description: &str,
) {
    match declared {
        Choice::Enumeration => {
            t.parameter(name, ValueType::Enumeration(ty), Start::Integer(start), binding)
                .with_description(format!("{description}: {}", ty.legend()));
        }
        Choice::Integer => {
            let (min, max) =
                ty.items.iter().fold((i32::MAX, i32::MIN), |(lo, hi), i| (lo.min(i.value), hi.max(i.value)));
            t.parameter(name, ValueType::Integer, Start::Integer(start), binding)
                .with_min(f64::from(min))
                .with_max(f64::from(max))
                .with_description(format!("{description}: {} (the items of {})", ty.legend(), ty.name));
        }
    }
}

/// `flight_condition`, `model_variant`: which plant.
pub fn plant_choice(t: &mut Table, declared: Choice) {
    choice(
        t,
        declared,
        "flight_condition",
        &FLIGHT_CONDITION,
        2,
        Binding::FlightCondition,
        "Flight condition (Table 3 column)",
    );
    choice(
        t,
        declared,
        "model_variant",
        &MODEL_VARIANT,
        1,
        Binding::ModelVariant,
        "Plant matrices (reading of eq. 11)",
    );
}

/// `tracking`: the law around the gain.
pub fn tracking_choice(t: &mut Table, declared: Choice) {
    choice(t, declared, "tracking", &TRACKING_LAW, 1, Binding::Tracking, "Tracking law");
}

/// `controller_type`: continuous (the paper's) or digital.
pub fn controller_type(t: &mut Table) {
    choice(
        t,
        Choice::Enumeration,
        "controller_type",
        &CONTROLLER_TYPE,
        1,
        Binding::ControllerType,
        "Controller realisation (continuous: acting continuously; digital: sampled at sample_period, \
         with control_delay and actuator limits)",
    );
}

/// `weights` (starting at the item `start`) and the `Q[i]`, `R[j]`, `x_max[i]` it picks from.
pub fn lqr_weights(t: &mut Table, declared: Choice, start: &str, why: &str) {
    choice(
        t,
        declared,
        "weights",
        &WEIGHT_SET,
        WEIGHT_SET.value_of(start),
        Binding::Weights,
        &format!(
            "LQR weights of the design (bryson: Q_ii = 1/x_max_i^2, R_jj = 1/delta_max_j^2; default {start}: {why})"
        ),
    );
    for (k, (state, &q)) in STATES.iter().zip(PAPER_Q_DIAG.iter()).enumerate() {
        t.parameter(format!("Q[{}]", k + 1), ValueType::Real, Start::Real(q), Binding::Q(k))
            .with_unit(weight_unit(state.unit))
            .with_min(0.0)
            .with_description(format!(
                "LQR state weight Q[{n},{n}] on {} (in 1/({})^2; weights = custom; default: Section 4 of the paper)",
                state.name,
                state.unit,
                n = k + 1
            ));
    }
    for (k, (input, &r)) in INPUTS.iter().zip(PAPER_R_DIAG.iter()).enumerate() {
        t.parameter(format!("R[{}]", k + 1), ValueType::Real, Start::Real(r), Binding::R(k))
            .with_unit(weight_unit(input.unit))
            .with_description(format!(
                "LQR input weight R[{n},{n}] on {} (in 1/({})^2, > 0; weights = custom; default: R = I as in the paper)",
                input.name,
                input.unit,
                n = k + 1
            ));
    }
    for (k, (state, &x)) in STATES.iter().zip(X_MAX.iter()).enumerate() {
        t.parameter(format!("x_max[{}]", k + 1), ValueType::Real, Start::Real(x), Binding::XMax(k))
            .with_unit(state.unit)
            .with_description(format!(
                "Allowable deviation of {} for Bryson's rule (> 0; weights = bryson; docs/CONTROLLER.md justifies \
                 the default)",
                state.name
            ));
    }
}

/// `noise_seed`, `noise_std[i]`, `noise_period`: the sensors' noise.
pub fn measurement_noise(t: &mut Table) {
    t.parameter("noise_seed", ValueType::Integer, Start::Integer(1), Binding::NoiseSeed)
        .with_description("Seed of the measurement-noise generator (same seed, same noise)");
    for (k, state) in STATES.iter().enumerate() {
        t.parameter(format!("noise_std[{}]", k + 1), ValueType::Real, Start::Real(0.0), Binding::NoiseStd(k))
            .with_unit(state.unit)
            .with_min(0.0)
            .with_description(format!("Standard deviation of the measurement noise on {} (0 = off)", state.name));
    }
    // At least 1 µs: a shorter period would split every step into millions of pieces.
    t.parameter("noise_period", ValueType::Real, Start::Real(0.01), Binding::NoisePeriod)
        .with_unit("s")
        .with_min(1e-6)
        .with_description("Sample-and-hold period of the measurement noise (>= 1e-6 s)");
}

/// `sample_period` and `control_delay` (`min_delay..=1`, starting at `start_delay`).
pub fn sampling(t: &mut Table, min_delay: i32, start_delay: i32) {
    t.parameter("sample_period", ValueType::Real, Start::Real(0.01), Binding::SamplePeriod)
        .with_unit("s")
        .with_max(1.0)
        .with_description("Sample period Ts of the digital controller (> 0, <= 1 s): it samples at t0 + k Ts");
    t.parameter("control_delay", ValueType::Integer, Start::Integer(start_delay), Binding::ControlDelay)
        .with_min(f64::from(min_delay))
        .with_max(1.0)
        .with_description(
            "Computation delay of the digital controller, in samples: 0 = the control computed from the \
             measurement at t_k acts from t_k; 1 = it acts from t_(k+1) to t_(k+2), as on a flight computer",
        );
}

/// `actuator_limits`, `delta_max[j]`.
pub fn actuators(t: &mut Table) {
    t.parameter("actuator_limits", ValueType::Boolean, Start::Boolean(true), Binding::ActuatorLimits).with_description(
        "Digital controller: the applied controls saturate at +-delta_max. Not applied by the continuous \
             controller (a saturated continuous loop cannot be stepped exactly)",
    );
    for (k, (input, &d)) in INPUTS.iter().zip(DELTA_MAX.iter()).enumerate() {
        t.parameter(format!("delta_max[{}]", k + 1), ValueType::Real, Start::Real(d), Binding::DeltaMax(k))
            .with_unit(input.unit)
            .with_description(format!(
                "Actuator travel of {} (+- about trim, > 0): the saturation of the digital controller and \
                 Bryson's R; default: estimated R-50 servo travel (docs/CONTROLLER.md)",
                lowercase_first(input.description)
            ));
    }
}

/// The commands `u_ref … theta_ref`.
pub fn references(t: &mut Table) {
    for (k, reference) in REFERENCES.iter().enumerate() {
        t.input(reference.name, Binding::Reference(k))
            .with_unit(reference.unit)
            .with_description(reference.description);
    }
}

/// `u_gust`, `v_gust`, `w_gust` as inputs: the air's velocity in body axes.
pub fn gust_inputs(t: &mut Table) {
    for (k, gust) in GUSTS.iter().enumerate() {
        t.input(gust.name, Binding::Gust(k))
            .with_unit(gust.unit)
            .with_description(format!("{} (held over each step; a controller does not see it)", gust.description));
    }
}

/// The 13 states as outputs whose start values are the initial states
/// (`initial = exact`, start 0 = trim): set before initialization ends, the
/// state starts there (FMI 2.0.5 §2.2.7, FMI 3.0.2 §2.4.7.4).
pub fn state_outputs(t: &mut Table) {
    for (k, state) in STATES.iter().enumerate() {
        t.state_output(state.name, 0.0, Binding::State(k)).with_unit(state.unit).with_description(format!(
            "{} (its start value is the initial state, settable until initialization ends; 0: trim)",
            state.description
        ));
    }
}

/// `delta_lat … delta_col` as outputs, and `saturated_channels`.
pub fn control_outputs(t: &mut Table, what: &str) {
    for (k, input) in INPUTS.iter().enumerate() {
        let description = lowercase_first(input.description);
        t.output(format!("delta_{}", input.name), Binding::Control(k))
            .with_unit(input.unit)
            .with_description(format!("Applied {description} ({what}, after the actuator limits)"));
    }
    t.discrete_output("saturated_channels", Binding::SaturatedChannels).with_description(
        "How many control channels are at their actuator limit (digital controller with actuator_limits; else 0)",
    );
}

/// `Kd[i,j]`: the digital gain, `c_k = −Kd [x_k; c_(k−1)]`.
pub fn digital_gain(t: &mut Table, when: &str) {
    for (row, input) in INPUTS.iter().enumerate() {
        let columns = STATES.iter().map(|s| (s.name, s.unit)).chain(INPUTS.iter().map(|i| (i.name, i.unit)));
        for (col, (name, unit)) in columns.enumerate() {
            let source = if col < N_STATES {
                format!("state {name}")
            } else {
                format!("the {name} command in flight (control_delay = 1)")
            };
            t.calculated(format!("Kd[{},{}]", row + 1, col + 1), Binding::DigitalGain(row, col))
                .with_unit(gain_unit(unit))
                .with_description(format!(
                    "Digital LQR gain from {source} to control {} in c_k = -Kd [x_k; c_(k-1)]{when}",
                    input.name
                ));
        }
    }
}

/// `eig_re[k]`, `eig_im[k]`: the open-loop eigenvalues.
pub fn eigenvalues(t: &mut Table) {
    let eigenvalue = |part: &str, k: usize| {
        format!("{part} part of eigenvalue {} of the open-loop A of the chosen flight condition and variant", k + 1)
    };
    for k in 0..N_STATES {
        t.calculated(format!("eig_re[{}]", k + 1), Binding::EigRe(k))
            .with_unit("1/s")
            .with_description(eigenvalue("Real", k));
    }
    for k in 0..N_STATES {
        t.calculated(format!("eig_im[{}]", k + 1), Binding::EigIm(k))
            .with_unit("1/s")
            .with_description(eigenvalue("Imaginary", k));
    }
}

/// The parameters every LQR design depends on (for `InitialUnknowns`).
pub fn is_design_parameter(binding: Binding) -> bool {
    matches!(
        binding,
        Binding::FlightCondition
            | Binding::ModelVariant
            | Binding::Q(_)
            | Binding::R(_)
            | Binding::Weights
            | Binding::XMax(_)
            | Binding::DeltaMax(_)
    )
}
