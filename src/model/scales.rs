//! Uncertainty scales: one multiplicative factor per Table 3 quantity of the
//! paper (Dharmayanda et al., Table 3, Mettler's identified R-50 derivatives),
//! applied before eq. (11) builds `A` and `B`.
//!
//! Two sets exist in a simulation: the scales of the *flown* plant (the
//! helicopter that is stepped) and those of the *design* plant (the model the
//! LQR is designed on and the feedforward is computed from). Both default to
//! 1.0, and `x * 1.0 == x` exactly in IEEE arithmetic, so nominal scales give
//! the unscaled matrices bit for bit.

use super::table3::{self, COUNT, IN_NO_EQUATION, NAMES};
use super::{matrices, FlightCondition, Plant, Variant};

/// One factor per row of Table 3, in the order of [`table3::NAMES`].
pub type Scales = [f64; COUNT];

/// Every factor 1: the paper's Table 3 unchanged.
pub const NOMINAL: Scales = [1.0; COUNT];

/// The position of the Table 3 quantity `name` (as printed, e.g. `Xu`), if it
/// has a scale (it enters eq. (11)).
pub fn index_of(name: &str) -> Option<usize> {
    if IN_NO_EQUATION.contains(&name) {
        return None;
    }
    NAMES.iter().position(|n| *n == name)
}

/// The names of the quantities that have a scale, in Table 3 order, with
/// their positions in [`Scales`].
pub fn scaled_quantities() -> impl Iterator<Item = (usize, &'static str)> {
    NAMES.iter().copied().enumerate().filter(|(_, name)| !IN_NO_EQUATION.contains(name))
}

/// Checks a set of scales; `prefix` is how the user names them
/// (`scale_`, `design_scale_`). Every factor must be finite and ≥ 0; the
/// time constants τf, τs must stay > 0, because the physical variant divides
/// the rotor and bar rows by them.
pub fn check(scales: &Scales, prefix: &str) -> Result<(), String> {
    for (k, name) in scaled_quantities() {
        let s = scales[k];
        let positive = matches!(name, "tauf" | "taus");
        if !s.is_finite() || s < 0.0 || (positive && s == 0.0) {
            let bound = if positive { "> 0 (a time constant)" } else { ">= 0" };
            return Err(format!("{prefix}{name} = {s}: a scale must be finite and {bound}"));
        }
    }
    Ok(())
}

/// Whether every factor is exactly 1.
pub fn is_nominal(scales: &Scales) -> bool {
    scales.iter().all(|&s| s == 1.0)
}

impl Plant {
    /// The plant of eq. (11) built from Table 3 with every quantity multiplied
    /// by its scale. [`NOMINAL`] gives [`Plant::new`] exactly.
    pub fn scaled(flight: FlightCondition, variant: Variant, scales: &Scales) -> Self {
        let parameters: table3::Parameters = flight.parameters().scaled(scales);
        let (a, b) = matrices(&parameters, variant);
        Plant { flight, variant, a, b }
    }
}
