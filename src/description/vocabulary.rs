//! This product's vocabulary for its variable tables: what a variable is
//! ([`Binding`], which the models dispatch on), the units the helicopter's
//! quantities are in, and the enumerations of its choice parameters. fmukit's
//! generic tables take these as parameters; the aliases below fix them for
//! every table of this product.

use fmukit::variables::item;
use fmukit::{BaseUnit, DisplayUnit, EnumerationType, Unit};

/// A variable of this product's FMUs.
pub type Variable = fmukit::Variable<Binding>;
/// The table of one of this product's FMUs.
pub type Variables = fmukit::Variables<Binding>;
/// The builder of such a table.
pub type Table = fmukit::Table<Binding>;
/// One of this product's FMUs, as the description builds it.
pub type ModelInfo = fmukit::ModelInfo<Binding>;

/// What a variable is. Indices are 0-based; `Reference` indexes
/// `layout::REFERENCES`; `Pilot`, `Control`, `R`, `DeltaMax` index
/// `layout::INPUTS`; `State`, `MeasuredState`, `Derivative`, `Q`, `XMax`,
/// `NoiseStd`, `EigRe`, `EigIm` index `layout::STATES` (eigenvalues: position
/// in the runtime's list); `Gust` indexes u, v, w.
///
/// One enum for every FMU: a binding says what the quantity is, the causality
/// of the variable says which way it flows in that FMU (`Control` is an output
/// of the controller and an input of the plant).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Binding {
    Time,
    FlightCondition,
    ModelVariant,
    Tracking,
    ControllerEnabled,
    ControllerType,
    SamplePeriod,
    ControlDelay,
    ActuatorLimits,
    DeltaMax(usize),
    Weights,
    XMax(usize),
    Q(usize),
    R(usize),
    NoiseSeed,
    NoiseStd(usize),
    NoisePeriod,
    Reference(usize),
    Pilot(usize),
    Gust(usize),
    State(usize),
    MeasuredState(usize),
    /// `der(x_k)` (Model Exchange).
    Derivative(usize),
    Control(usize),
    SaturatedChannels,
    /// `K[row, col]`: control `row`, state `col`, of the continuous design.
    Gain(usize, usize),
    /// `Kd[row, col]` of the digital design (columns 14..17: the control in flight).
    DigitalGain(usize, usize),
    EigRe(usize),
    EigIm(usize),
    Altitude,
    Airspeed,
    Wind20ft,
    TurbulenceSeed,
    /// `sigma[k]`: the turbulence intensity of axis u, v, w.
    TurbulenceSigma(usize),
    /// `scale_length[k]`: the turbulence scale length of axis u, v, w.
    TurbulenceLength(usize),
    /// `scale_<name>`: the uncertainty scale of the flown plant on row `k` of
    /// Table 3 (`model::table3::NAMES[k]`).
    Scale(usize),
    /// `design_scale_<name>`: the same for the plant the controller is designed on.
    DesignScale(usize),
    /// FMI 3.0 Scheduled Execution: the controller's sample as an input clock.
    SampleClock,
}

pub static FLIGHT_CONDITION: EnumerationType = EnumerationType {
    name: "FlightCondition",
    description: "Column of the paper's Table 3 that builds the plant",
    items: &[item("axial", 1, "Hover and vertical (axial) flight"), item("forward", 2, "Forward flight")],
};

pub static MODEL_VARIANT: EnumerationType = EnumerationType {
    name: "ModelVariant",
    description: "Reading of the paper's eq. (11) that builds A and B",
    items: &[
        item("paper", 1, "The matrix the paper analysed (reproduces Table 2)"),
        item(
            "physical",
            2,
            "Dimensionally consistent: rotor and bar rows divided by their time constants, trim coupling included",
        ),
    ],
};

pub static TRACKING_LAW: EnumerationType = EnumerationType {
    name: "TrackingLaw",
    description: "How the controller follows the reference inputs",
    items: &[
        item("feedforward", 1, "Exact steady-state tracking of u, v, w and r"),
        item("state_error", 2, "The paper's delta = -K (x - x_ref)"),
    ],
};

pub static CONTROLLER_TYPE: EnumerationType = EnumerationType {
    name: "ControllerType",
    description: "How the LQR controller is realised",
    items: &[
        item("continuous", 1, "The paper's continuous-time LQR, acting continuously (not sampled)"),
        item("digital", 2, "Sampled-data LQR designed for sample_period, with delay and actuator limits"),
    ],
};

pub static WEIGHT_SET: EnumerationType = EnumerationType {
    name: "WeightSet",
    description: "Where the LQR weights come from",
    items: &[
        item("custom", 1, "The Q[i], R[j] parameters (start values: the paper's weights)"),
        item("bryson", 2, "Bryson's rule: Q_ii = 1/x_max_i^2, R_jj = 1/delta_max_j^2"),
    ],
};

const DEGREES_PER_RADIAN: f64 = 57.29577951308232;

/// A unit with the display unit `display` (value in it = `factor` · value).
const fn displayed(name: &'static str, m: i32, s: i32, rad: i32, display: &'static [DisplayUnit]) -> Unit {
    Unit { name, base: BaseUnit { m, s, rad, ..BaseUnit::ONE }, display_units: display }
}

const fn degrees(name: &'static str) -> DisplayUnit {
    DisplayUnit { name, factor: DEGREES_PER_RADIAN, offset: 0.0 }
}

/// Every unit a variable may use (SI base-unit exponents: m, s, rad; factors to SI).
pub static UNITS: [Unit; 14] = [
    Unit::simple("ft/s", 1, -1, 0, 0.3048),
    Unit::simple("ft", 1, 0, 0, 0.3048),
    Unit::simple("ft/s2", 1, -2, 0, 0.3048),
    displayed("rad", 0, 0, 1, &[degrees("deg")]),
    displayed("rad/s", 0, -1, 1, &[degrees("deg/s")]),
    displayed("rad/s2", 0, -2, 1, &[degrees("deg/s2")]),
    Unit::simple("s", 0, 1, 0, 1.0),
    Unit::simple("1/s", 0, -1, 0, 1.0),
    // LQR weights: the cost x'Qx + d'Rd is dimensionless, so Q[i] is in
    // 1/(unit of state i)^2 and R[i] in 1/rad^2.
    Unit::simple("s2/ft2", -2, 2, 0, 1.0 / (0.3048 * 0.3048)),
    Unit::simple("1/rad2", 0, 0, -2, 1.0),
    Unit::simple("s2/rad2", 0, 2, -2, 1.0),
    // LQR gains: rad of control per unit of state.
    Unit::simple("rad.s/ft", -1, 1, 1, 1.0 / 0.3048),
    Unit::simple("rad/rad", 0, 0, 0, 1.0),
    // Dimensionless factors: the uncertainty scales (issue 18).
    Unit::simple("1", 0, 0, 0, 1.0),
];

/// Who makes this product's FMUs (`fmiModelDescription`'s attributes).
pub const AUTHORSHIP: fmukit::Authorship = fmukit::Authorship {
    author: Some("heli-fmu"),
    version: Some(env!("CARGO_PKG_VERSION")),
    license: Some("MIT"),
    copyright: None,
    // The value from when `build.rs` generated the descriptions; there is no
    // `build.rs` now (fmukit renders them at run time), and the value stays on
    // purpose: every modelDescription.xml stays byte-identical, and with it
    // every GUID and instantiation token (hashes of the description, and the
    // identity a serialised FMU state carries).
    generation_tool: Some("heli-fmu build.rs"),
};

/// The serialized FMU states of this product: `HELIFMU\0`, layout version 4
/// (docs/SAVED_STATE.md; 3: the payload carries the initial states, issue 24;
/// 4: fmukit's instance data, which carries the time and, in Scheduled
/// Execution, the last activation of each clock, issue 23).
pub const STATE_MAGIC: [u8; 8] = *b"HELIFMU\0";
pub const STATE_VERSION: u32 = 4;

/// The unit of a gain from a signal in `unit` to a control in rad: rad/`unit`.
pub fn gain_unit(unit: &str) -> &'static str {
    match unit {
        "ft/s" => "rad.s/ft",
        "rad/s" => "s",
        _ => "rad/rad",
    }
}

/// Unit of an LQR weight on a signal in `unit` (1/unit²).
pub fn weight_unit(unit: &str) -> &'static str {
    match unit {
        "ft/s" => "s2/ft2",
        "rad/s" => "s2/rad2",
        _ => "1/rad2",
    }
}

/// The unit of the time derivative of a signal in `unit`.
pub fn derivative_unit(unit: &str) -> &'static str {
    match unit {
        "ft/s" => "ft/s2",
        "rad/s" => "rad/s2",
        _ => "rad/s",
    }
}

/// Hand-written descriptions of the arrays whose element descriptions do not
/// merge into readable text by `arrays::array_description`'s rule (the units and
/// indices vary in more than one word), or whose elements have different
/// units (an FMI 3.0 array declares one unit, so these declare none and say
/// the unit of each element here). The same names mean the same in every FMU.
pub static ARRAY_DESCRIPTIONS: [(&str, &str); 7] = [
    (
        "Q",
        "LQR state weights: Q[i] is the diagonal entry Q[i,i] on state i of x = [u v p q phi theta a b w r r_fb c d] \
         (in 1/(unit of state i)^2, so the cost is dimensionless; used when weights = custom; default: Section 4 of \
         the paper)",
    ),
    (
        "R",
        "LQR input weights: R[j] is the diagonal entry R[j,j] on control j of [lat lon ped col] (in 1/rad^2, > 0; \
         used when weights = custom; default: R = I as in the paper)",
    ),
    (
        "delta_max",
        "Actuator travel of the controls [lat lon ped col] (rad, +- about trim, > 0): the saturation of the digital \
         controller and Bryson's R; default: estimated R-50 servo travel (docs/CONTROLLER.md)",
    ),
    (
        "K",
        "Continuous LQR gain in delta = -K x: K[i,j] from state j of x = [u v p q phi theta a b w r r_fb c d] to \
         control i of [lat lon ped col] (rad per unit of state j; the paper's design with the chosen weights, also \
         when it does not act)",
    ),
    (
        "Kd",
        "Digital LQR gain in c_k = -Kd [x_k; c_(k-1)]: Kd[i,j] to control i of [lat lon ped col] from state j of x \
         (columns 1..13) or from the command j-13 in flight (columns 14..17, control_delay = 1), in rad per unit of \
         that signal",
    ),
    (
        "x_max",
        "Allowable deviations of the states x = [u v p q phi theta a b w r r_fb c d] for Bryson's rule, in the unit \
         of each state (> 0; weights = bryson; docs/CONTROLLER.md justifies the defaults)",
    ),
    (
        "noise_std",
        "Standard deviations of the measurement noise on the states x = [u v p q phi theta a b w r r_fb c d], in the \
         unit of each state (0 = off)",
    ),
];
