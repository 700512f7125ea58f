//! The fixed parameters of one simulated helicopter (the FMU's `parameter`s).

use crate::control::digital::{ControlDelay, MAX_SAMPLE_PERIOD};
use crate::control::tracking::TrackingLaw;
use crate::control::weights::{DELTA_MAX, PAPER_Q_DIAG, PAPER_R_DIAG, X_MAX};
use crate::model::layout::{INPUTS, N_INPUTS, N_STATES, STATES};
use crate::model::scales::{self, Scales, NOMINAL};
use crate::model::{FlightCondition, Plant, Variant};

/// Shortest noise sample period (s): a shorter one would split every step into
/// millions of pieces.
pub const MIN_NOISE_PERIOD: f64 = 1e-6;

/// How the LQR controller is realised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ControllerType {
    /// The paper's continuous-time LQR, acting continuously (the closed loop
    /// is discretised exactly as one system).
    Continuous,
    /// A sampled-data LQR for `sample_period`, with computation delay and
    /// actuator limits (`control::digital`).
    Digital,
}

impl ControllerType {
    pub const ALL: [ControllerType; 2] = [ControllerType::Continuous, ControllerType::Digital];

    pub fn name(self) -> &'static str {
        match self {
            ControllerType::Continuous => "continuous",
            ControllerType::Digital => "digital",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// Where the LQR weights come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WeightSet {
    /// The `Q[i]`, `R[j]` parameters (start values: the paper's).
    Custom,
    /// Bryson's rule: `Q_ii = 1/x_max_i²`, `R_jj = 1/delta_max_j²`.
    Bryson,
}

impl WeightSet {
    pub const ALL: [WeightSet; 2] = [WeightSet::Custom, WeightSet::Bryson];

    pub fn name(self) -> &'static str {
        match self {
            WeightSet::Custom => "custom",
            WeightSet::Bryson => "bryson",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|w| w.name() == name)
    }
}

/// Everything that is fixed once the simulation starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub flight: FlightCondition,
    pub variant: Variant,
    pub tracking: TrackingLaw,
    /// `false`: open loop, `δ = δ_pilot` (the paper's Fig. 3).
    pub controller_enabled: bool,
    /// Diagonal of the LQR state weight Q (Section 4).
    pub q_diag: [f64; N_STATES],
    /// Diagonal of the LQR input weight R (Section 4).
    pub r_diag: [f64; N_INPUTS],
    pub noise_seed: i32,
    /// Standard deviation of the measurement noise on each state (0 = none).
    pub noise_std: [f64; N_STATES],
    /// Sample-and-hold period of the measurement noise (s).
    pub noise_period: f64,
    pub controller_type: ControllerType,
    /// Sample period of the digital controller (s).
    pub sample_period: f64,
    /// Computation delay of the digital controller.
    pub control_delay: ControlDelay,
    /// Whether the digital controller's applied controls saturate at `±delta_max`.
    pub actuator_limits: bool,
    /// Actuator travel per control channel (rad, > 0).
    pub delta_max: [f64; N_INPUTS],
    pub weights: WeightSet,
    /// Allowable deviation of each state for Bryson's rule (its unit, > 0).
    pub x_max: [f64; N_STATES],
    /// The plant is outside (another FMU, `HelicopterController.fmu`): the
    /// states are the measured inputs, not integrated here.
    pub plant_outside: bool,
    /// Uncertainty scales of the flown plant (`scale_<Table 3 name>`).
    pub plant_scales: Scales,
    /// Uncertainty scales of the plant the controller is designed on
    /// (`design_scale_<Table 3 name>`).
    pub design_scales: Scales,
    /// The states at the start time (the start values of the state outputs,
    /// `initial = exact`; zero: trim). Unused when the plant is outside.
    pub initial_state: [f64; N_STATES],
}

impl Config {
    /// The digital design that REPORT.md's scenario 5a shows diverging: the
    /// paper's continuous-time weights (Section 4) sampled, with the actuator
    /// limits on. Sampling costs the paper's design its margins (gain margins
    /// of 2–4 dB, docs/CONTROLLER.md) and its gains command far beyond the
    /// actuators' travel, so every channel saturates.
    pub fn paper_weights_digitised_with_limits(&self) -> bool {
        self.controller_enabled
            && self.is_digital()
            && self.actuator_limits
            && self.weights == WeightSet::Custom
            && self.q_diag == PAPER_Q_DIAG
            && self.r_diag == PAPER_R_DIAG
    }
}

impl Default for Config {
    /// The paper's forward-flight design: Table 3, Q and R of Section 4, no noise.
    fn default() -> Self {
        Config {
            flight: FlightCondition::Forward,
            variant: Variant::Paper,
            tracking: TrackingLaw::Feedforward,
            controller_enabled: true,
            q_diag: PAPER_Q_DIAG,
            r_diag: PAPER_R_DIAG,
            noise_seed: 1,
            noise_std: [0.0; N_STATES],
            noise_period: 0.01,
            controller_type: ControllerType::Continuous,
            sample_period: 0.01,
            control_delay: ControlDelay::None,
            actuator_limits: true,
            delta_max: DELTA_MAX,
            weights: WeightSet::Custom,
            x_max: X_MAX,
            plant_outside: false,
            plant_scales: NOMINAL,
            design_scales: NOMINAL,
            initial_state: [0.0; N_STATES],
        }
    }
}

/// A parameter value that cannot be simulated.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter(pub String);

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl Config {
    /// Checks every value that the LQR design and the noise need; the message
    /// names the parameter as the FMU user knows it.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for (k, &q) in self.q_diag.iter().enumerate() {
            if !q.is_finite() || q < 0.0 {
                return Err(InvalidParameter(format!(
                    "Q[{}] (weight on {}) = {q}: Q must be positive semidefinite, each entry finite and >= 0",
                    k + 1,
                    STATES[k].name
                )));
            }
        }
        for (k, &r) in self.r_diag.iter().enumerate() {
            if !r.is_finite() || r <= 0.0 {
                return Err(InvalidParameter(format!(
                    "R[{}] = {r}: R must be positive definite, each entry finite and > 0",
                    k + 1
                )));
            }
        }
        for (k, &s) in self.noise_std.iter().enumerate() {
            if !s.is_finite() || s < 0.0 {
                return Err(InvalidParameter(format!(
                    "noise_std[{}] (on {}) = {s}: must be finite and >= 0",
                    k + 1,
                    STATES[k].name
                )));
            }
        }
        if !self.noise_period.is_finite() || self.noise_period < MIN_NOISE_PERIOD {
            return Err(InvalidParameter(format!(
                "noise_period = {}: must be finite and >= {MIN_NOISE_PERIOD} s",
                self.noise_period
            )));
        }
        let ts = self.sample_period;
        if !(ts.is_finite() && ts > 0.0 && ts <= MAX_SAMPLE_PERIOD) {
            return Err(InvalidParameter(format!(
                "sample_period = {ts}: must be finite, > 0 and <= {MAX_SAMPLE_PERIOD} s"
            )));
        }
        for (k, &d) in self.delta_max.iter().enumerate() {
            if !(d.is_finite() && d > 0.0) {
                return Err(InvalidParameter(format!(
                    "delta_max[{}] (travel of {}) = {d}: must be finite and > 0 rad",
                    k + 1,
                    INPUTS[k].name
                )));
            }
        }
        if self.plant_outside && !self.is_digital() {
            return Err(InvalidParameter(
                "a controller without its plant must be the digital one (controller_type = digital, enabled)".into(),
            ));
        }
        for (k, &x) in self.x_max.iter().enumerate() {
            if !(x.is_finite() && x > 0.0) {
                return Err(InvalidParameter(format!(
                    "x_max[{}] (allowable deviation of {}) = {x}: must be finite and > 0",
                    k + 1,
                    STATES[k].name
                )));
            }
        }
        if let Some(k) = self.initial_state.iter().position(|x| !x.is_finite()) {
            return Err(InvalidParameter(format!(
                "the initial state {} = {}: must be finite",
                STATES[k].name, self.initial_state[k]
            )));
        }
        scales::check(&self.plant_scales, "scale_").map_err(InvalidParameter)?;
        scales::check(&self.design_scales, "design_scale_").map_err(InvalidParameter)?;
        Ok(())
    }

    /// The plant that is flown: Table 3 times the `scale_*` parameters.
    pub fn flown_plant(&self) -> Plant {
        Plant::scaled(self.flight, self.variant, &self.plant_scales)
    }

    /// The plant the controller is designed on: Table 3 times the
    /// `design_scale_*` parameters (nominal unless they are set).
    pub fn design_plant(&self) -> Plant {
        Plant::scaled(self.flight, self.variant, &self.design_scales)
    }

    /// The diagonals of the LQR weights `Q` and `R` the design uses.
    pub fn weight_diagonals(&self) -> ([f64; N_STATES], [f64; N_INPUTS]) {
        match self.weights {
            WeightSet::Custom => (self.q_diag, self.r_diag),
            WeightSet::Bryson => (self.x_max.map(|x| 1.0 / (x * x)), self.delta_max.map(|d| 1.0 / (d * d))),
        }
    }

    /// `"weights = custom (Q[i], R[j])"` or the Bryson form: what a design
    /// failure message names.
    pub fn weights_description(&self) -> String {
        match self.weights {
            WeightSet::Custom => "weights = custom (the parameters Q[1..13], R[1..4])".to_string(),
            WeightSet::Bryson => "weights = bryson (from x_max[1..13], delta_max[1..4])".to_string(),
        }
    }

    /// Whether the digital controller is the one that acts.
    pub fn is_digital(&self) -> bool {
        self.controller_enabled && self.controller_type == ControllerType::Digital
    }
}
