//! State and input layout of the paper's eq. (11): order, names, units, meanings.
//!
//! The FMUs' variable tables (`src/description/`) are built from these lists,
//! and fmukit renders each modelDescription.xml from the tables at run time,
//! so that the description and the simulation read the same list.

/// Number of states, eq. (11).
pub const N_STATES: usize = 13;
/// Number of control inputs, eq. (11).
pub const N_INPUTS: usize = 4;
/// Number of gust components (u, v, w in body axes).
pub const N_GUSTS: usize = 3;
/// Exogenous inputs of a held interval: the 4 controls (or controller inputs) and the 3 gusts.
pub const N_EXOGENOUS: usize = N_INPUTS + N_GUSTS;

/// One entry of the state or input vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Signal {
    pub name: &'static str,
    /// Unit name as declared in the modelDescription `UnitDefinitions`.
    pub unit: &'static str,
    pub description: &'static str,
}

const fn signal(name: &'static str, unit: &'static str, description: &'static str) -> Signal {
    Signal { name, unit, description }
}

/// `x = [u v p q phi theta a b w r r_fb c d]'`, eq. (11).
pub const STATES: [Signal; N_STATES] = [
    signal("u", "ft/s", "Forward (body x) velocity perturbation"),
    signal("v", "ft/s", "Lateral (body y) velocity perturbation"),
    signal("p", "rad/s", "Roll rate"),
    signal("q", "rad/s", "Pitch rate"),
    signal("phi", "rad", "Roll angle (Euler)"),
    signal("theta", "rad", "Pitch angle (Euler)"),
    signal("a", "rad", "Longitudinal main-rotor flapping angle"),
    signal("b", "rad", "Lateral main-rotor flapping angle"),
    signal("w", "ft/s", "Vertical (body z, positive down) velocity perturbation"),
    signal("r", "rad/s", "Yaw rate"),
    signal("r_fb", "rad/s", "Yaw-rate gyro low-pass filter state"),
    signal("c", "rad", "Longitudinal stabilizer-bar flapping angle"),
    signal("d", "rad", "Lateral stabilizer-bar flapping angle"),
];

/// `[lat lon ped col]`: lateral cyclic, longitudinal cyclic, pedal (tail-rotor
/// collective), main-rotor collective, eq. (11).
pub const INPUTS: [Signal; N_INPUTS] = [
    signal("lat", "rad", "Lateral cyclic pitch"),
    signal("lon", "rad", "Longitudinal cyclic pitch"),
    signal("ped", "rad", "Pedal (tail-rotor collective pitch)"),
    signal("col", "rad", "Main-rotor collective pitch"),
];

/// The gust components, body axes: the air's velocity, which every
/// aerodynamic term sees subtracted from u, v, w.
pub const GUSTS: [Signal; N_GUSTS] = [
    signal("u_gust", "ft/s", "Gust velocity along body x (the air's velocity, subtracted from u by the aerodynamics)"),
    signal("v_gust", "ft/s", "Gust velocity along body y (the air's velocity, subtracted from v by the aerodynamics)"),
    signal("w_gust", "ft/s", "Gust velocity along body z, positive down (subtracted from w by the aerodynamics)"),
];

/// The state each gust component is the air's counterpart of.
pub const GUST_STATE: [usize; N_GUSTS] = [state::U, state::V, state::W];

/// State indices, eq. (11).
pub mod state {
    pub const U: usize = 0;
    pub const V: usize = 1;
    pub const P: usize = 2;
    pub const Q: usize = 3;
    pub const PHI: usize = 4;
    pub const THETA: usize = 5;
    pub const A: usize = 6;
    pub const B: usize = 7;
    pub const W: usize = 8;
    pub const R: usize = 9;
    pub const R_FB: usize = 10;
    pub const C: usize = 11;
    pub const D: usize = 12;
}

/// Input indices, eq. (11).
pub mod input {
    pub const LAT: usize = 0;
    pub const LON: usize = 1;
    pub const PED: usize = 2;
    pub const COL: usize = 3;
}

/// The commanded quantities of the tracking laws (the paper's Fig. 7 input
/// command block): FMU inputs `u_ref v_ref w_ref r_ref phi_ref theta_ref`.
pub const REFERENCES: [Signal; 6] = [
    signal("u_ref", "ft/s", "Commanded forward velocity u"),
    signal("v_ref", "ft/s", "Commanded lateral velocity v"),
    signal("w_ref", "ft/s", "Commanded vertical velocity w (positive down: climb is negative)"),
    signal("r_ref", "rad/s", "Commanded yaw rate r"),
    signal("phi_ref", "rad", "Commanded roll angle phi (state_error law only)"),
    signal("theta_ref", "rad", "Commanded pitch angle theta (state_error law only)"),
];

/// The state each entry of [`REFERENCES`] commands.
pub const REFERENCE_STATE: [usize; 6] = [state::U, state::V, state::W, state::R, state::PHI, state::THETA];

/// How many leading entries of [`REFERENCES`] the feedforward law tracks exactly
/// (u, v, w, r: docs/MODEL.md explains why not all five of the paper's values).
pub const N_TRACKED: usize = 4;
