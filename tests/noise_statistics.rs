//! The measurement noise as the continuous controller sees it, through the C
//! ABI (the Rust twin of `tests/python/test_references.py`'s noise test, so
//! that cargo-mutants counts it: issue 19).
//!
//! Observable: with no command and no pilot input both tracking laws reduce
//! to `δ = −K (x + n)` (docs/MODEL.md), so `δ + K x = −K n` at every
//! communication point, from the states, controls and `K[i,j]` read through
//! the FMU. With noise on u and θ only, the four equations in two unknowns
//! are solved by least squares; the residual, which noise on any other state
//! would leave, must be at rounding level.
//!
//! Run: `noise_std[1]` (u) = 0.1 ft/s, `noise_std[6]` (θ) = 0.002 rad,
//! `noise_period` = 0.025 s (not the default), start time 3.71 s (not a
//! multiple of the period), h = 0.01 s, 12,001 noise samples. Checked: the
//! hold (one value over `[t0 + kT, t0 + (k+1)T)`, a new one at each boundary),
//! and over the samples, each bound at 99.99 %: the mean within 3.9 σ/√N of 0,
//! the variance within 3.9 standard errors of σ² (the χ² interval for this N),
//! the lag-1 autocorrelation and the u–θ correlation within 3.9/√N of 0.

mod common;

use common::Logger;
use heli_fmu::description::helicopter;
use heli_fmu::fmi2::exports::*;
use heli_fmu::model::layout::{INPUTS, STATES};
use nalgebra::{Matrix2, Vector2};

const SIGMA_U: f64 = 0.1;
const SIGMA_THETA: f64 = 0.002;
const PERIOD: f64 = 0.025;
const H: f64 = 0.01;
const T0: f64 = 3.71;
const SAMPLES: usize = 12_000;
/// Communication points per noise sample: 2.5, so samples are 2 or 3 points long.
const STEPS: usize = SAMPLES * 5 / 2;

fn vr(name: &str) -> u32 {
    helicopter().variables.by_name(name).unwrap_or_else(|| panic!("no {name}")).value_reference
}

fn get(c: Fmi2Component, refs: &[u32]) -> Vec<f64> {
    let mut out = vec![f64::NAN; refs.len()];
    assert_eq!(unsafe { fmi2GetReal(c, refs.as_ptr(), refs.len(), out.as_mut_ptr()) }, Status::Ok);
    out
}

/// `(n_u, n_θ, residual)` decoded at each communication point `t0 + j h`, `j = 0..=STEPS`.
fn decoded_noise() -> Vec<(f64, f64, f64)> {
    let logger = Logger::new();
    let c = logger.instantiate("noise", FMI2_CO_SIMULATION, helicopter().guid, false);
    assert!(!c.is_null());
    let set = |name: &str, x: f64| assert_eq!(unsafe { fmi2SetReal(c, &vr(name), 1, &x) }, Status::Ok, "{name}");
    set("noise_std[1]", SIGMA_U);
    set("noise_std[6]", SIGMA_THETA);
    set("noise_period", PERIOD);
    assert_eq!(unsafe { fmi2SetInteger(c, &vr("noise_seed"), 1, &4242) }, Status::Ok);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, T0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
    }
    let gain_refs: Vec<u32> = (1..=INPUTS.len())
        .flat_map(|i| (1..=STATES.len()).map(move |j| format!("K[{i},{j}]")))
        .map(|name| vr(&name))
        .collect();
    let k = get(c, &gain_refs);
    let state_refs: Vec<u32> = STATES.iter().map(|s| vr(s.name)).collect();
    let control_refs: Vec<u32> = INPUTS.iter().map(|i| vr(&format!("delta_{}", i.name))).collect();
    let (u, theta) = (0, 5);
    // Least squares on the two noisy columns: −[K_u K_θ] n = δ + K x.
    let column = |j: usize| -> Vec<f64> { (0..INPUTS.len()).map(|i| -k[i * STATES.len() + j]).collect() };
    let (a_u, a_theta) = (column(u), column(theta));
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let normal = Matrix2::new(dot(&a_u, &a_u), dot(&a_u, &a_theta), dot(&a_theta, &a_u), dot(&a_theta, &a_theta));
    let inverse = normal.try_inverse().expect("K's u and θ columns are independent");

    let mut points = Vec::with_capacity(STEPS + 1);
    for j in 0..=STEPS {
        if j > 0 {
            let t = T0 + (j - 1) as f64 * H;
            assert_eq!(unsafe { fmi2DoStep(c, t, H, FMI2_TRUE) }, Status::Ok, "step {j}");
        }
        let x = get(c, &state_refs);
        let delta = get(c, &control_refs);
        let y: Vec<f64> = (0..INPUTS.len())
            .map(|i| delta[i] + (0..STATES.len()).map(|s| k[i * STATES.len() + s] * x[s]).sum::<f64>())
            .collect();
        let n = inverse * Vector2::new(dot(&a_u, &y), dot(&a_theta, &y));
        let residual = (0..INPUTS.len()).map(|i| (y[i] - a_u[i] * n[0] - a_theta[i] * n[1]).abs()).fold(0.0, f64::max)
            / y.iter().map(|v| v.abs()).fold(f64::MIN_POSITIVE, f64::max);
        points.push((n[0], n[1], residual));
    }
    unsafe { fmi2FreeInstance(c) };
    points
}

/// The noise sample that holds at communication point `j` (`j h / T = 2j/5`).
fn sample_of(j: usize) -> usize {
    2 * j / 5
}

#[test]
fn the_noise_holds_for_its_period_and_has_the_set_statistics() {
    let points = decoded_noise();
    assert!(
        points.iter().all(|p| p.2 < 1e-9),
        "noise on a state that has none: residual {:e}",
        points.iter().map(|p| p.2).fold(0.0, f64::max)
    );
    // The hold: equal within a sample, different across a boundary.
    for j in 1..points.len() {
        let (du, dtheta) =
            ((points[j].0 - points[j - 1].0).abs() / SIGMA_U, (points[j].1 - points[j - 1].1).abs() / SIGMA_THETA);
        if sample_of(j) == sample_of(j - 1) {
            assert!(du < 1e-9 && dtheta < 1e-9, "point {j}: the noise changed inside sample {}", sample_of(j));
        } else {
            assert!(du > 1e-7 && dtheta > 1e-7, "point {j}: sample {} repeats the last one", sample_of(j));
        }
    }
    // One value per sample.
    let mut per_sample: Vec<(f64, f64)> = Vec::new();
    for (j, p) in points.iter().enumerate() {
        if per_sample.len() == sample_of(j) {
            per_sample.push((p.0, p.1));
        }
    }
    let n = per_sample.len() as f64;
    assert_eq!(per_sample.len(), SAMPLES + 1);
    let bound = 3.9 / n.sqrt();
    for (name, sigma, values) in [
        ("u", SIGMA_U, per_sample.iter().map(|p| p.0).collect::<Vec<_>>()),
        ("theta", SIGMA_THETA, per_sample.iter().map(|p| p.1).collect::<Vec<_>>()),
    ] {
        let mean = values.iter().sum::<f64>() / n;
        let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
        let lag1 = values.windows(2).map(|w| (w[0] - mean) * (w[1] - mean)).sum::<f64>() / ((n - 1.0) * variance);
        assert!(mean.abs() < bound * sigma, "{name}: mean {mean:e} (σ = {sigma})");
        // χ²(N−1)/(N−1) has standard deviation √(2/(N−1)).
        let spread = 3.9 * (2.0 / (n - 1.0)).sqrt();
        assert!((variance / sigma.powi(2) - 1.0).abs() < spread, "{name}: variance {variance:e} for σ = {sigma}");
        assert!(lag1.abs() < bound, "{name}: lag-1 autocorrelation {lag1}");
    }
    let (mu, mt) = (per_sample.iter().map(|p| p.0).sum::<f64>() / n, per_sample.iter().map(|p| p.1).sum::<f64>() / n);
    let cov = per_sample.iter().map(|p| (p.0 - mu) * (p.1 - mt)).sum::<f64>() / (n - 1.0);
    let su = (per_sample.iter().map(|p| (p.0 - mu).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let st = (per_sample.iter().map(|p| (p.1 - mt).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    assert!((cov / (su * st)).abs() < bound, "u–theta correlation {}", cov / (su * st));
}
