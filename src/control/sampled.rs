//! The sampled-data equivalent of the continuous LQR cost (what MATLAB's `lqrd`
//! computes): the zero-order-hold plant and the discrete weights of
//!
//! ```text
//! ∫₀^Ts xᵀQx + δᵀRδ dt,   x' = A x + B δ,   δ held constant on [0, Ts)
//!   = [x₀; δ]ᵀ [[Qd, Nd], [Ndᵀ, Rd]] [x₀; δ],        x(Ts) = Φ x₀ + Γ δ.
//! ```
//!
//! A digital controller that minimises the discrete cost `Σ_k` of these terms
//! minimises *exactly* the continuous cost of the sampled-data loop (the state
//! between samples included), so its gain is the right digital counterpart of
//! the continuous LQR design — not the gain of a DARE with `Q Ts`, `R Ts`, which
//! ignores the intersample behaviour and the cross term `Nd`.
//!
//! # Van Loan's block exponential
//!
//! With `M = [[A, B], [0, 0]]` (17×17, the plant with a held input) and
//! `W = blockdiag(Q, R)`, C. Van Loan ("Computing integrals involving the matrix
//! exponential", IEEE TAC 23, 1978, Theorem 1) gives
//!
//! ```text
//! exp([[−Mᵀ, W], [0, M]] Ts) = [[F11, F12], [0, F22]],
//! F22 = e^{M Ts} = [[Φ, Γ], [0, I]],     F22ᵀ F12 = ∫₀^Ts e^{Mᵀs} W e^{Ms} ds = [[Qd, Nd], [Ndᵀ, Rd]].
//! ```
//!
//! # Scaling
//!
//! The paper's `Q` spans `1e-1 … 2.8e9` with zeros, so the 34×34 block matrix
//! mixes entries of order `2.8e9·Ts` (the `W` block) with the plant's (`≤ 2e2`).
//! Scaling and squaring is accurate relative to the *norm* of the matrix, so
//! unscaled, the small entries of the result lose digits. Two exact
//! (power-of-two) transformations are applied first:
//!
//! 1. `W` is divided by a power of two `β ≈ ‖W‖/‖M‖`; the integral is linear in
//!    `W`, so the result is multiplied back by `β` exactly.
//! 2. The 34×34 matrix is balanced by a diagonal similarity of powers of two
//!    (Parlett–Reinsch, as LAPACK's `dgebal` without permutations):
//!    `e^{T⁻¹CT} = T⁻¹ e^C T` exactly, and the balanced matrix has a smaller norm,
//!    so fewer squarings and less rounding.
//!
//! Accuracy, measured during development against a 45-digit evaluation of the
//! same exponential (mpmath) for the four models at 100 Hz and 50 Hz with the
//! paper's weights: `|ΔWd_ij| ≤ 2e-15 √(Wd_ii Wd_jj)` (the natural metric of a
//! positive semidefinite matrix; plain scipy `expm` without the scaling reaches
//! only 4e-11 on the same problems), and `|ΔΦ| ≤ 1.3e-15`.
//! `tests/python/test_digital_design.py` checks every design against an
//! independent scipy Van Loan and two against Gauss–Legendre quadrature.

use crate::analysis::balance;
use crate::control::{InputWeight, StateWeight};
use crate::model::layout::{N_INPUTS, N_STATES};
use crate::model::{InputMatrix, SystemMatrix};
use nalgebra::SMatrix;
use std::fmt;

/// States of the held-input plant `M = [[A, B], [0, 0]]`.
const N_HELD: usize = N_STATES + N_INPUTS;
/// Size of Van Loan's block matrix.
const N_VAN_LOAN: usize = 2 * N_HELD;

type VanLoanMatrix = SMatrix<f64, N_VAN_LOAN, N_VAN_LOAN>;
type HeldMatrix = SMatrix<f64, N_HELD, N_HELD>;

/// The cross weight `Nd` (13×4) of the sampled cost: `2 xᵀ Nd δ`.
pub type CrossWeight = SMatrix<f64, N_STATES, N_INPUTS>;

/// The zero-order-hold plant and the sampled cost over one sample period.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledCost {
    /// Sample period `Ts` (s).
    pub ts: f64,
    /// `Φ = e^{A Ts}`.
    pub phi: SystemMatrix,
    /// `Γ = ∫₀^Ts e^{As} ds B`.
    pub gamma: InputMatrix,
    /// `Qd = ∫₀^Ts Φ(s)ᵀ Q Φ(s) ds` (13×13, symmetric).
    pub qd: StateWeight,
    /// `Rd = ∫₀^Ts (R + Γ(s)ᵀ Q Γ(s)) ds` (4×4, symmetric).
    pub rd: InputWeight,
    /// `Nd = ∫₀^Ts Φ(s)ᵀ Q Γ(s) ds` (13×4).
    pub nd: CrossWeight,
}

impl SampledCost {
    /// The joint weight `[[Qd, Nd], [Ndᵀ, Rd]]` (17×17).
    pub fn joint_weight(&self) -> SMatrix<f64, N_HELD, N_HELD> {
        let mut w = HeldMatrix::zeros();
        w.fixed_view_mut::<N_STATES, N_STATES>(0, 0).copy_from(&self.qd);
        w.fixed_view_mut::<N_STATES, N_INPUTS>(0, N_STATES).copy_from(&self.nd);
        w.fixed_view_mut::<N_INPUTS, N_STATES>(N_STATES, 0).copy_from(&self.nd.transpose());
        w.fixed_view_mut::<N_INPUTS, N_INPUTS>(N_STATES, N_STATES).copy_from(&self.rd);
        w
    }
}

/// Why the sampled cost could not be computed.
#[derive(Debug, Clone, PartialEq)]
pub enum SampledError {
    /// An argument (`"A"`, `"B"`, `"Q"`, `"R"`) has a NaN or infinite entry.
    NonFinite { argument: &'static str },
    /// The sample period is not a positive finite number.
    InvalidSamplePeriod { value: f64 },
    /// The exponential overflowed (an unstable plant over a very long period).
    Overflow,
}

impl fmt::Display for SampledError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SampledError::NonFinite { argument } => write!(f, "{argument} has a non-finite entry"),
            SampledError::InvalidSamplePeriod { value } => {
                write!(f, "the sample period must be a positive finite number of seconds, got {value}")
            }
            SampledError::Overflow => {
                write!(f, "the matrix exponential of the sampled cost overflowed (unstable plant, long period)")
            }
        }
    }
}

impl std::error::Error for SampledError {}

/// `Φ`, `Γ`, `Qd`, `Rd`, `Nd` of the continuous problem `(A, B, Q, R)` sampled
/// with a zero-order hold of period `ts` (see the module documentation).
///
/// `Q` and `R` are used as given (their symmetric parts enter the integral; the
/// result is symmetrised). Definiteness is not checked here: the DARE checks the
/// joint weight it receives.
pub fn sampled_cost(
    a: &SystemMatrix,
    b: &InputMatrix,
    q: &StateWeight,
    r: &InputWeight,
    ts: f64,
) -> Result<SampledCost, SampledError> {
    for (argument, finite) in [
        ("A", a.iter().all(|x| x.is_finite())),
        ("B", b.iter().all(|x| x.is_finite())),
        ("Q", q.iter().all(|x| x.is_finite())),
        ("R", r.iter().all(|x| x.is_finite())),
    ] {
        if !finite {
            return Err(SampledError::NonFinite { argument });
        }
    }
    if !(ts > 0.0 && ts.is_finite()) {
        return Err(SampledError::InvalidSamplePeriod { value: ts });
    }

    let mut m = HeldMatrix::zeros();
    m.fixed_view_mut::<N_STATES, N_STATES>(0, 0).copy_from(a);
    m.fixed_view_mut::<N_STATES, N_INPUTS>(0, N_STATES).copy_from(b);
    let mut w = HeldMatrix::zeros();
    w.fixed_view_mut::<N_STATES, N_STATES>(0, 0).copy_from(&((q + q.transpose()) * 0.5));
    w.fixed_view_mut::<N_INPUTS, N_INPUTS>(N_STATES, N_STATES).copy_from(&((r + r.transpose()) * 0.5));

    // β: a power of two bringing ‖W‖ to the size of ‖M‖ (both > 0, else 1).
    let (w_size, m_size) = (w.amax(), m.amax());
    let beta = if w_size > 0.0 && m_size > 0.0 { power_of_two((w_size / m_size).log2()) } else { 1.0 };

    let mut c = VanLoanMatrix::zeros();
    c.fixed_view_mut::<N_HELD, N_HELD>(0, 0).copy_from(&(-m.transpose() * ts));
    c.fixed_view_mut::<N_HELD, N_HELD>(0, N_HELD).copy_from(&(w * (ts / beta)));
    c.fixed_view_mut::<N_HELD, N_HELD>(N_HELD, N_HELD).copy_from(&(m * ts));
    if c.iter().any(|x| !x.is_finite()) {
        return Err(SampledError::Overflow);
    }
    let e = balanced_exp(c).ok_or(SampledError::Overflow)?;

    let f12: HeldMatrix = e.fixed_view::<N_HELD, N_HELD>(0, N_HELD).into_owned();
    let f22: HeldMatrix = e.fixed_view::<N_HELD, N_HELD>(N_HELD, N_HELD).into_owned();
    let joint = f22.transpose() * f12 * beta;
    let joint = (joint + joint.transpose()) * 0.5;
    if joint.iter().chain(f22.iter()).any(|x| !x.is_finite()) {
        return Err(SampledError::Overflow);
    }
    Ok(SampledCost {
        ts,
        phi: f22.fixed_view::<N_STATES, N_STATES>(0, 0).into_owned(),
        gamma: f22.fixed_view::<N_STATES, N_INPUTS>(0, N_STATES).into_owned(),
        qd: joint.fixed_view::<N_STATES, N_STATES>(0, 0).into_owned(),
        rd: joint.fixed_view::<N_INPUTS, N_INPUTS>(N_STATES, N_STATES).into_owned(),
        nd: joint.fixed_view::<N_STATES, N_INPUTS>(0, N_STATES).into_owned(),
    })
}

/// `2^round(x)`, the exponent clamped to the normal range.
fn power_of_two(x: f64) -> f64 {
    let exponent = if x.is_finite() { x.round().clamp(-1000.0, 1000.0) } else { 0.0 };
    2f64.powi(exponent as i32)
}

/// `e^C` as `T e^{T⁻¹CT} T⁻¹` with the balancing of [`balance`]; `None` when the
/// result is not finite.
fn balanced_exp(mut c: VanLoanMatrix) -> Option<VanLoanMatrix> {
    let t = balance(&mut c);
    let mut e = c.exp();
    for j in 0..N_VAN_LOAN {
        for i in 0..N_VAN_LOAN {
            e[(i, j)] *= t[i] / t[j];
        }
    }
    e.iter().all(|x| x.is_finite()).then_some(e)
}
