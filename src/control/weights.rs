//! The paper's LQR weights (Section 4): `Q = 100 diag(9e6, 4e2, 9e5, 28e6, 9e5,
//! 1e-3, 1e-3, 1e6, 1e-3, 1e-3, 0, 0, 0)` in state order, `R = I(4x4)`.
//!
//! The paper's weights are also the start values of the `Q[i]` and `R[i]`
//! parameters (`src/description/parts.rs`), in the description fmukit renders
//! at run time.

/// Diagonal of the paper's Q, in the state order of eq. (11).
pub const PAPER_Q_DIAG: [f64; 13] = [
    100.0 * 9e6,
    100.0 * 4e2,
    100.0 * 9e5,
    100.0 * 28e6,
    100.0 * 9e5,
    100.0 * 1e-3,
    100.0 * 1e-3,
    100.0 * 1e6,
    100.0 * 1e-3,
    100.0 * 1e-3,
    0.0,
    0.0,
    0.0,
];

/// Diagonal of the paper's R (the 4x4 identity).
pub const PAPER_R_DIAG: [f64; 4] = [1.0, 1.0, 1.0, 1.0];

/// Actuator travel per channel `[lat lon ped col]` (rad, ± about trim): the
/// start values of `delta_max[1..4]`. **Estimates** (docs/CONTROLLER.md gives
/// the reasoning): we found no public statement of the R-50's servo travel in
/// the units of Mettler's identified model. The cyclic limits are set so that
/// full cyclic tilts the tip-path plane by a few degrees, the range of small
/// helicopters: in Table 3's forward flight the steady flapping per rad of
/// input is `Blat + Bd·Dlat ≈ 0.32` (lateral) and `|Alon + Ac·Clon| ≈ 0.21`
/// (longitudinal), so 0.2 rad gives 3.6° and 2.4°. Collective 0.1 rad gives
/// `|Zcol| · 0.1 ≈ 6 ft/s²` (0.19 g) of heave acceleration, pedal 0.25 rad
/// `Nped · 0.25 ≈ 6.6 rad/s²` of yaw acceleration. Set your airframe's values.
pub const DELTA_MAX: [f64; 4] = [0.20, 0.20, 0.25, 0.10];

/// Allowable deviation of each state for Bryson's rule, in the state order of
/// eq. (11) and its units (ft/s, rad/s, rad): the start values of `x_max[1..13]`.
///
/// Chosen for a small helicopter (R-50 class, 5 m/s-scale gusts near the
/// ground) flying in gusty air, where the controller should ride out gusts
/// rather than fight them with full stick:
///
/// - `u`, `v` **8 ft/s** (2.4 m/s): the order of the gusts themselves
///   (moderate low-altitude turbulence has σ ≈ 1.5–3 m/s). Holding airspeed
///   tighter than the gusts only converts turbulence into cyclic activity; with
///   5 ft/s the 10 ft/s step of the target scenario (digital, 100 Hz, one-sample
///   delay, sensor noise) commands the controls beyond their travel in
///   1.2–1.5 % of a 20 s run, with 8 ft/s in 0–0.2 % (ten noise seeds;
///   `tests/python/test_digital_design.py` checks the ≤ 1 % target for these
///   values).
/// - `p`, `q` **1.0 rad/s** (57°/s): body rates a small helicopter reaches in
///   brisk manoeuvres; gust-induced rates stay well below.
/// - `phi`, `theta` **0.25 rad** (14°): where the model's small-angle kinematics
///   (sin θ ≈ θ within ≈ 1 %) stop being valid; the attitude must stay inside it.
/// - `a`, `b` **0.1 rad** (6°): rotor flapping well inside a small rotor's
///   flapping stops; full cyclic produces only |Alon|, |Blat| × δ_max ≈ 0.01 rad
///   in steady state, so this weight only guards transients (the gains change
///   by about 0.1 % between 0.1 and 1 rad).
/// - `w` **5 ft/s** (1.5 m/s): a climb-rate error a hovering UAV tolerates
///   (vertical gusts near the ground are smaller than horizontal ones).
/// - `r` **0.5 rad/s** (29°/s): heading may wander in gusts (weathercocking)
///   but not spin.
/// - `r_fb` **0.5 rad/s**: the yaw gyro's filter state, not a physical motion;
///   it follows `r` with DC gain `Kr/|Krfb|` ≈ 0.28, so this weight is looser
///   than `r`'s and adds no requirement of its own. It is kept finite so that
///   `Q > 0`, which makes every mode observable: the Riccati equations then
///   always have a stabilising solution.
/// - `c`, `d` **0.2 rad** (11°): stabiliser-bar flapping, the bar's travel
///   (full cyclic gives |Clon|, |Dlat| × δ_max ≈ 0.03 rad in steady state).
pub const X_MAX: [f64; 13] = [8.0, 8.0, 1.0, 1.0, 0.25, 0.25, 0.1, 0.1, 5.0, 0.5, 0.5, 0.2, 0.2];

/// Bryson's rule: the diagonal weight `1/max_i²` of each allowable deviation
/// (`Q_ii = 1/x_max_i²` with [`X_MAX`], `R_jj = 1/δ_max_j²` with [`DELTA_MAX`]):
/// every state or control at its allowable limit costs the same, one unit.
pub const fn bryson_diagonal<const N: usize>(max: &[f64; N]) -> [f64; N] {
    let mut diagonal = [0.0; N];
    let mut i = 0;
    while i < N {
        diagonal[i] = 1.0 / (max[i] * max[i]);
        i += 1;
    }
    diagonal
}

/// Diagonal of the Bryson state weight, `1/x_max²`.
pub const BRYSON_Q_DIAG: [f64; 13] = bryson_diagonal(&X_MAX);

/// Diagonal of the Bryson input weight, `1/δ_max²`.
pub const BRYSON_R_DIAG: [f64; 4] = bryson_diagonal(&DELTA_MAX);
