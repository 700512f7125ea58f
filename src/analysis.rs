//! Stability and controllability of the plant `x' = A x + B δ` of eq. (11).
//!
//! The paper (Section 4) reads stability off the eigenvalues of `A` (Table 2,
//! forward flight: two pairs in the right half plane) and states that the
//! system "is not stable but it is controllable". This module makes both
//! statements checkable for every flight condition and variant.
//!
//! Controllability is decided by the Popov–Belevitch–Hautus (PBH) test, not by
//! the rank of the Kalman matrix `[B AB … A¹²B]`: the columns of the latter span
//! many orders of magnitude (‖A¹²B‖ ≫ ‖B‖), so its numerical rank is
//! meaningless — it reports 8 for both physical models, which are controllable
//! (docs/MODEL.md, "Controllability"). PBH needs only one well-scaled SVD per
//! eigenvalue.

use crate::model::layout::{N_INPUTS, N_STATES};
use crate::model::{InputMatrix, SystemMatrix};
use nalgebra::{Complex, SMatrix, Schur, SVD};

/// Complex eigenvalue type used throughout the analysis.
pub type Eigenvalue = Complex<f64>;

/// The PBH matrix `[A − λI, B]` (13×17, complex).
type PbhMatrix = SMatrix<Complex<f64>, N_STATES, { N_STATES + N_INPUTS }>;

/// Iteration cap for nalgebra's QR-type iterations (Schur, SVD). nalgebra's
/// default (0) means "no limit", which could loop forever on pathological
/// input; a 13×13 or 13×17 problem converges in a few dozen sweeps.
pub const MAX_DECOMPOSITION_ITERATIONS: usize = 10_000;

/// Relative tolerance below which a normalised PBH singular value
/// `σ_min / σ_max` of `[A − λI, B]` counts as zero (rank deficiency).
///
/// Why 1e-7:
/// - Lower bound: the computed `λ` is only a backward-stable eigenvalue, so a
///   truly rank-deficient `[A − λI, B]` shows `σ_min ≈ |δλ|`. For a simple
///   eigenvalue `|δλ| ≈ n ε ‖A‖ κ(λ)` (≈1e-13 relative here); for a defective
///   double eigenvalue `|δλ| ≈ √ε ‖A‖ ≈ 1.5e-8 ‖A‖`. 1e-7 sits above both, so an
///   uncontrollable mode is still detected as such.
/// - Upper bound: the four models of eq. (11) are controllable with smallest
///   normalised singular values 8.6e-5 … 3.1e-3 (docs/MODEL.md), i.e. 860× above
///   the threshold, so genuine but weak controllability is not misreported.
pub const PBH_RANK_TOLERANCE: f64 = 1e-7;

/// Two computed eigenvalues closer than this (relative to `max(1, |λ|)`) are
/// treated as one eigenvalue when PBH rank deficiencies are summed, so that a
/// repeated uncontrollable eigenvalue is not counted once per copy.
const EIGENVALUE_CLUSTER_TOLERANCE: f64 = 1e-6;

/// The eigenvalues of `A`, sorted by real part, then imaginary part.
///
/// For the forward-flight paper model these are Table 2. `A` is first balanced
/// (Parlett–Reinsch, powers of two: an exact similarity) so the Schur iteration
/// works on a matrix with comparable row and column norms.
///
/// Never panics: if `A` has non-finite entries or the Schur iteration fails to
/// converge, every returned value is `NaN` (and [`is_stable`] is then `false`).
pub fn eigenvalues(a: &SystemMatrix) -> Vec<Eigenvalue> {
    try_eigenvalues(a).unwrap_or_else(|| vec![Complex::new(f64::NAN, f64::NAN); N_STATES])
}

/// [`eigenvalues`], but `None` instead of `NaN`s when they cannot be computed.
pub fn try_eigenvalues(a: &SystemMatrix) -> Option<Vec<Eigenvalue>> {
    if a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let mut balanced = *a;
    // Ours, not nalgebra's `balance_parlett_reinsch`: that one never returns
    // for some finite matrices with extreme entries (seen with uncertainty
    // scales of 1e300 on Table 3's derivatives); this one caps its sweeps.
    balance(&mut balanced);
    let schur = Schur::try_new(balanced, f64::EPSILON, MAX_DECOMPOSITION_ITERATIONS)?;
    let mut values: Vec<Eigenvalue> = schur.complex_eigenvalues().iter().copied().collect();
    if values.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return None;
    }
    sort_eigenvalues(&mut values);
    Some(values)
}

/// Sorts by real part, then imaginary part (total order, so deterministic).
pub fn sort_eigenvalues(values: &mut [Eigenvalue]) {
    values.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
}

/// Relative margin separating "stable" from "marginal" eigenvalues: a real part
/// within `±MARGINAL_TOLERANCE · max(1, ρ)` of zero (ρ = spectral radius) is
/// indistinguishable from 0 in f64. The forward-flight models have two exact
/// zero eigenvalues (Table 2, #2 and #9) that the Schur iteration returns as
/// ±1e-16; without the margin they would randomly count as stable.
pub const MARGINAL_TOLERANCE: f64 = 1e-10;

fn margin(eigenvalues: &[Eigenvalue]) -> f64 {
    let radius = eigenvalues.iter().map(|z| z.norm()).fold(1.0, f64::max);
    MARGINAL_TOLERANCE * radius
}

/// `true` when every eigenvalue has a negative real part (asymptotic stability
/// of `x' = A x`), by more than the rounding margin [`MARGINAL_TOLERANCE`].
/// `NaN` counts as not stable.
pub fn is_stable(eigenvalues: &[Eigenvalue]) -> bool {
    let margin = margin(eigenvalues);
    !eigenvalues.is_empty() && eigenvalues.iter().all(|z| z.re < -margin)
}

/// Number of eigenvalues with a positive real part beyond the rounding margin,
/// or an undefined one (Table 2: 4 for forward flight, paper variant).
pub fn unstable_count(eigenvalues: &[Eigenvalue]) -> usize {
    let margin = margin(eigenvalues);
    eigenvalues.iter().filter(|z| z.re.is_nan() || z.re > margin).count()
}

/// Number of eigenvalues on the imaginary axis up to the rounding margin.
pub fn marginal_count(eigenvalues: &[Eigenvalue]) -> usize {
    let margin = margin(eigenvalues);
    eigenvalues.iter().filter(|z| z.re.abs() <= margin).count()
}

/// Result of the PBH controllability test.
#[derive(Debug, Clone, PartialEq)]
pub struct PbhReport {
    /// `n − Σ` (rank deficiency of `[A − λI, B]`) over the distinct eigenvalues.
    /// Equals 13 exactly when `(A, B)` is controllable. For an uncontrollable
    /// pair it is an upper bound on the dimension of the controllable subspace,
    /// exact when the uncontrollable modes are semisimple.
    pub rank: usize,
    /// Smallest `σ_min([A − λI, B]) / σ_max([A − λI, B])` over all eigenvalues:
    /// the distance to losing controllability, relative to the matrix scale.
    pub min_normalised_singular_value: f64,
    /// The eigenvalue at which that minimum occurs (the least controllable mode).
    pub weakest_eigenvalue: Eigenvalue,
}

/// PBH singular values at one point `λ`: `(σ_min/σ_max, rank deficiency)`,
/// or `None` if the SVD did not converge.
fn pbh_at(a: &SystemMatrix, b: &InputMatrix, lambda: Eigenvalue) -> Option<(f64, usize)> {
    let mut m = PbhMatrix::zeros();
    for i in 0..N_STATES {
        for j in 0..N_STATES {
            m[(i, j)] = Complex::new(a[(i, j)], 0.0);
        }
        m[(i, i)] -= lambda;
        for j in 0..N_INPUTS {
            m[(i, N_STATES + j)] = Complex::new(b[(i, j)], 0.0);
        }
    }
    let svd = SVD::try_new(m, false, false, f64::EPSILON, MAX_DECOMPOSITION_ITERATIONS)?;
    let sigma = &svd.singular_values;
    let sigma_max = sigma.max();
    if sigma_max.is_nan() || sigma_max <= 0.0 {
        // [A − λI, B] = 0: no direction is controllable at λ.
        return Some((0.0, N_STATES));
    }
    // 13 singular values for a 13×17 matrix: the rank is the count above tol.
    let deficient = sigma.iter().filter(|&&s| s <= PBH_RANK_TOLERANCE * sigma_max).count();
    Some((sigma.min() / sigma_max, deficient))
}

/// The PBH test: `(A, B)` is controllable iff `rank [A − λI, B] = n` at every
/// eigenvalue `λ` of `A` (Hautus). Each rank is the numerical rank of the
/// complex 13×17 matrix via SVD with [`PBH_RANK_TOLERANCE`].
///
/// Never panics: non-finite input, or a decomposition that fails to converge,
/// gives rank 0 and a `NaN` singular value.
pub fn pbh_test(a: &SystemMatrix, b: &InputMatrix) -> PbhReport {
    let failed = PbhReport {
        rank: 0,
        min_normalised_singular_value: f64::NAN,
        weakest_eigenvalue: Complex::new(f64::NAN, f64::NAN),
    };
    if b.iter().any(|x| !x.is_finite()) {
        return failed;
    }
    let Some(lambdas) = try_eigenvalues(a) else {
        return failed;
    };
    pbh_at_eigenvalues(a, b, &lambdas).unwrap_or(failed)
}

/// PBH test restricted to the given eigenvalues (used by the Riccati solver to
/// test stabilisability at the non-stable eigenvalues only).
pub(crate) fn pbh_at_eigenvalues(a: &SystemMatrix, b: &InputMatrix, lambdas: &[Eigenvalue]) -> Option<PbhReport> {
    let mut total_deficiency = 0usize;
    let mut min_sigma = f64::INFINITY;
    let mut weakest = Complex::new(f64::NAN, f64::NAN);
    // Deficiency of the current cluster of (numerically) equal eigenvalues.
    let mut cluster: Option<(Eigenvalue, usize)> = None;
    for &lambda in lambdas {
        let (sigma, deficiency) = pbh_at(a, b, lambda)?;
        if sigma < min_sigma {
            min_sigma = sigma;
            weakest = lambda;
        }
        match cluster {
            Some((centre, worst))
                if (lambda - centre).norm() <= EIGENVALUE_CLUSTER_TOLERANCE * centre.norm().max(1.0) =>
            {
                cluster = Some((centre, worst.max(deficiency)));
            }
            _ => {
                if let Some((_, worst)) = cluster {
                    total_deficiency += worst;
                }
                cluster = Some((lambda, deficiency));
            }
        }
    }
    if let Some((_, worst)) = cluster {
        total_deficiency += worst;
    }
    Some(PbhReport {
        rank: N_STATES.saturating_sub(total_deficiency),
        min_normalised_singular_value: min_sigma,
        weakest_eigenvalue: weakest,
    })
}

/// Rank of `(A, B)` by the PBH test ([`pbh_test`]); 13 means controllable.
pub fn controllability_rank(a: &SystemMatrix, b: &InputMatrix) -> usize {
    pbh_test(a, b).rank
}

/// Smallest normalised PBH singular value `min_λ σ_min/σ_max` of `[A − λI, B]`
/// (docs/MODEL.md: 9e-5 … 3e-3 for the four models).
pub fn min_normalised_pbh_singular_value(a: &SystemMatrix, b: &InputMatrix) -> f64 {
    pbh_test(a, b).min_normalised_singular_value
}

/// Everything Section 4 says about the open-loop plant, in one place.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityReport {
    /// Eigenvalues of `A`, sorted as in [`eigenvalues`] (Table 2 for forward/paper).
    pub eigenvalues: Vec<Eigenvalue>,
    /// All real parts strictly negative.
    pub stable: bool,
    /// Eigenvalues with positive real part (forward/paper: 4, Table 2).
    pub unstable_count: usize,
    /// Eigenvalues on the imaginary axis (forward flight: the two zeros of Table 2).
    pub marginal_count: usize,
    /// PBH controllability test.
    pub controllability: PbhReport,
}

impl StabilityReport {
    /// Analyses `x' = A x + B δ`.
    pub fn new(a: &SystemMatrix, b: &InputMatrix) -> Self {
        let eigenvalues = eigenvalues(a);
        StabilityReport {
            stable: is_stable(&eigenvalues),
            unstable_count: unstable_count(&eigenvalues),
            marginal_count: marginal_count(&eigenvalues),
            controllability: pbh_test(a, b),
            eigenvalues,
        }
    }

    /// PBH controllability rank (13: controllable).
    pub fn controllability_rank(&self) -> usize {
        self.controllability.rank
    }
}

/// Parlett–Reinsch balancing by powers of two (no permutations): returns `t`
/// with `m ← T⁻¹ m T`, `T = diag(t)`, so that row and column norms (off the
/// diagonal) of each index are within a factor of 2. Exact: powers of two.
/// Bounded: each accepted step lowers `Σ` row+column norms by ≥ 5 %, and a sweep
/// cap stops pathological inputs.
pub fn balance<const D: usize>(m: &mut SMatrix<f64, D, D>) -> [f64; D] {
    let mut t = [1.0f64; D];
    if m.iter().any(|x| !x.is_finite()) {
        return t;
    }
    for _sweep in 0..200 {
        let mut converged = true;
        for i in 0..D {
            let (mut column, mut row) = (0.0, 0.0);
            for j in (0..D).filter(|&j| j != i) {
                column += m[(j, i)].abs();
                row += m[(i, j)].abs();
            }
            if column == 0.0 || row == 0.0 || !column.is_finite() || !row.is_finite() {
                continue;
            }
            let (mut c, mut f) = (column, 1.0f64);
            for _ in 0..1100 {
                if c >= row / 2.0 {
                    break;
                }
                c *= 4.0;
                f *= 2.0;
            }
            for _ in 0..1100 {
                if c < row * 2.0 {
                    break;
                }
                c /= 4.0;
                f /= 2.0;
            }
            if column * f + row / f < 0.95 * (column + row) {
                converged = false;
                t[i] *= f;
                m.column_mut(i).scale_mut(f);
                m.row_mut(i).scale_mut(1.0 / f);
            }
        }
        if converged {
            break;
        }
    }
    t
}
