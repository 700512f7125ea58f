//! The uncertainty-scale parameters: one Real `scale_<name>` per quantity of
//! the paper's Table 3 that enters eq. (11) (Dharmayanda et al., Table 3:
//! `scale_Xu`, `scale_Ma`, …), multiplying it in the flown plant, and one
//! `design_scale_<name>` multiplying it in the plant the LQR is designed on.
//! Start 1.0 (the paper's value), min 0. `hcg` and `tauped` enter no equation,
//! so they get none.

use crate::description::vocabulary::{Binding, Table};
use crate::model::table3::{DESCRIPTIONS, IN_NO_EQUATION, NAMES};
use fmukit::{Start, ValueType};

/// The quantities that get a scale: `(row of Table 3, name, what it is)`.
fn scaled() -> impl Iterator<Item = (usize, &'static str, &'static str)> {
    NAMES
        .iter()
        .zip(DESCRIPTIONS.iter())
        .enumerate()
        .filter(|(_, (name, _))| !IN_NO_EQUATION.contains(name))
        .map(|(k, (name, description))| (k, *name, *description))
}

/// `scale_<name>`: the flown plant (Helicopter.fmu, HelicopterPlant.fmu).
pub fn plant_scales(t: &mut Table) {
    for (k, name, what) in scaled() {
        t.parameter(format!("scale_{name}"), ValueType::Real, Start::Real(1.0), Binding::Scale(k))
            .with_unit("1")
            .with_min(0.0)
            .with_description(format!(
                "Uncertainty scale of the flown plant: multiplies Table 3's {name} ({what}) before eq. (11) builds \
                 A and B (1 = the paper's value; > 0 for the time constants tauf, taus; the controller's design does not \
                 see it)"
            ));
    }
}

/// `design_scale_<name>`: the plant the controller is designed on
/// (Helicopter.fmu, HelicopterController.fmu).
pub fn design_scales(t: &mut Table) {
    for (k, name, what) in scaled() {
        t.parameter(format!("design_scale_{name}"), ValueType::Real, Start::Real(1.0), Binding::DesignScale(k))
            .with_unit("1")
            .with_min(0.0)
            .with_description(format!(
                "Uncertainty scale of the design model: multiplies Table 3's {name} ({what}) in the plant the LQR \
                 gains and the feedforward are computed from (1 = the paper's value; > 0 for the time constants tauf, taus)"
            ));
    }
}
