//! The Dryden turbulence generator (`heli_fmu::turbulence`): exact stepping,
//! rollback and serialisation, refusals, and the stationary variance against
//! the closed-form intensities of MIL-F-8785C.

use heli_fmu::sim::noise::Pcg32;
use heli_fmu::turbulence::snapshot::fnv1a64;
use heli_fmu::turbulence::{
    open, seal, Turbulence, TurbulenceError, TurbulenceParameters, TurbulenceSnapshot, MAX_SAMPLES_PER_STEP,
};

const GUID: &str = "{turbulence-test}";

fn defaults() -> TurbulenceParameters {
    TurbulenceParameters::default()
}

/// The gusts at `t_start + k Δ`, k = 1..=n, each interval `Δ` cut into `pieces`
/// equal steps (the interval ends are the same numbers for every `pieces`).
fn run(p: TurbulenceParameters, t_start: f64, delta: f64, n: usize, pieces: usize) -> Vec<[f64; 3]> {
    let mut turbulence = Turbulence::new(p, t_start).unwrap();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let t0 = t_start + k as f64 * delta;
        let t1 = t_start + (k + 1) as f64 * delta;
        for j in 1..pieces {
            turbulence.step_to(t0 + j as f64 * (delta / pieces as f64)).unwrap();
        }
        turbulence.step_to(t1).unwrap();
        out.push(turbulence.gusts());
    }
    out
}

#[test]
fn gusts_do_not_depend_on_the_communication_step() {
    // A low altitude (fast w filter: V/L_w = 1.6 rad/s) and a start time that is
    // not a multiple of anything. Communication points every 7 Ts, reached with
    // steps of Ts/4, Ts, 7 Ts and 7 Ts/3 (which ends off the sample grid).
    let p = TurbulenceParameters { altitude: 30.0, ..defaults() };
    let ts = p.sample_period;
    let (t_start, delta, n) = (3.7, 7.0 * ts, 2000);
    let reference = run(p, t_start, delta, n, 1);
    let sigma = p.scales().sigma;
    // Relative to the gust itself, floored at σ/10: where a gust crosses zero
    // the time itself (known to an ulp, 3e-14 s at t = 140 s) limits the
    // agreement to |dg/dt| · ulp(t) ≈ 1e-13 ft/s absolute.
    let (mut worst, mut worst_absolute): (f64, f64) = (0.0, 0.0);
    for pieces in [28, 7, 3] {
        let other = run(p, t_start, delta, n, pieces);
        for (a, b) in reference.iter().zip(&other) {
            for axis in 0..3 {
                let scale = a[axis].abs().max(b[axis].abs()).max(0.1 * sigma[axis]);
                worst = worst.max((a[axis] - b[axis]).abs() / scale);
                worst_absolute = worst_absolute.max((a[axis] - b[axis]).abs());
            }
        }
    }
    println!("worst relative difference {worst:e}, worst absolute {worst_absolute:e} ft/s");
    assert!(worst <= 1e-12, "worst relative difference {worst:e}");
    // The run is not trivial: the gusts moved by several σ.
    let spread = reference.iter().map(|g| g[2]).fold(0.0f64, |m, w| m.max(w.abs()));
    assert!(spread > sigma[2], "w stayed within {spread} ft/s");
}

#[test]
fn irregular_steps_agree_with_regular_ones() {
    let p = defaults();
    let mut regular = Turbulence::new(p, 0.0).unwrap();
    let mut irregular = Turbulence::new(p, 0.0).unwrap();
    let mut t: f64 = 0.0;
    let mut k = 0u64;
    while t < 20.0 {
        // Steps between 0.0003 and 0.03 s, deterministic pseudo-random.
        k += 1;
        t = (t + 0.0003 + 0.0297 * (((k * 2654435761) % 1000) as f64 / 1000.0)).min(20.0);
        irregular.step_to(t).unwrap();
    }
    regular.step_to(20.0).unwrap();
    let (a, b) = (regular.gusts(), irregular.gusts());
    for axis in 0..3 {
        assert!((a[axis] - b[axis]).abs() <= 1e-12 * a[axis].abs().max(1e-3), "axis {axis}: {a:?} vs {b:?}");
    }
}

#[test]
fn rollback_and_byte_round_trip_are_bit_exact() {
    let p = TurbulenceParameters { seed: -12345, ..defaults() };
    let mut turbulence = Turbulence::new(p, 1.0).unwrap();
    turbulence.step_to(5.123).unwrap();
    let saved = turbulence.snapshot();
    let bytes = seal(&saved, GUID, b"caller data");
    let continue_run = |t: &mut Turbulence| -> Vec<u64> {
        let mut bits = Vec::new();
        for k in 1..=500 {
            t.step_to(5.123 + k as f64 * 0.013).unwrap();
            bits.extend(t.gusts().map(f64::to_bits));
        }
        bits
    };
    let first = continue_run(&mut turbulence);
    let end_state = turbulence.snapshot();

    // Rollback in place.
    turbulence.restore(&saved).unwrap();
    assert_eq!(turbulence.snapshot(), saved);
    assert_eq!(continue_run(&mut turbulence), first);
    assert_eq!(turbulence.snapshot(), end_state);

    // A fresh generator from the bytes.
    let (decoded, caller) = open(&bytes, GUID).unwrap();
    assert_eq!(caller, b"caller data");
    assert_eq!(decoded, saved);
    let mut fresh = Turbulence::from_snapshot(&decoded).unwrap();
    assert_eq!(continue_run(&mut fresh), first);

    // Restoring into a generator of other parameters takes the snapshot's.
    let mut other = Turbulence::new(TurbulenceParameters { altitude: 500.0, seed: 7, ..defaults() }, 0.0).unwrap();
    other.restore(&decoded).unwrap();
    assert_eq!(*other.parameters(), p);
    assert_eq!(continue_run(&mut other), first);
}

#[test]
fn corrupt_foreign_and_crafted_blobs_are_refused() {
    let mut turbulence = Turbulence::new(defaults(), 0.0).unwrap();
    turbulence.step_to(1.0).unwrap();
    let bytes = seal(&turbulence.snapshot(), GUID, &[]);
    let message = |b: &[u8]| open(b, GUID).unwrap_err().0;

    assert!(message(&bytes[..bytes.len() - 1]).contains("checksum"));
    assert!(message(&bytes[..10]).contains("too short"));
    assert!(open(&bytes, "{another}").unwrap_err().0.contains("another model"));
    let mut flipped = bytes.clone();
    flipped[60] ^= 1;
    assert!(message(&flipped).contains("checksum"));
    let mut magic = bytes.clone();
    magic[0] = b'X';
    assert!(message(&magic).contains("magic"));

    // Crafted blobs with a valid checksum (re-signed here) are caught by validation.
    let resign = |mut b: Vec<u8>| {
        let n = b.len() - 8;
        let sum = fnv1a64(&b[..n]);
        b[n..].copy_from_slice(&sum.to_le_bytes());
        b
    };
    let mut version = bytes.clone();
    // A version this build does not read (the one after its own).
    let unknown = heli_fmu::codec::FORMAT_VERSION + 1;
    version[8..12].copy_from_slice(&unknown.to_le_bytes());
    assert!(message(&resign(version)).contains(&format!("format version {unknown}")));
    let mut longer = bytes[..bytes.len() - 8].to_vec();
    longer.extend_from_slice(&[0; 3]);
    longer.extend_from_slice(&[0; 8]);
    assert!(message(&resign(longer)).contains("trailing"));

    let saved = turbulence.snapshot();
    let crafted = |change: &dyn Fn(&mut TurbulenceSnapshot)| {
        let mut s = saved;
        change(&mut s);
        message(&resign(seal(&s, GUID, &[])))
    };
    assert!(crafted(&|s| s.rng.increment &= !1).contains("increment is even"));
    assert!(crafted(&|s| s.filter[3] = f64::NAN).contains("non-finite"));
    assert!(crafted(&|s| s.sample[0] = f64::INFINITY).contains("non-finite"));
    assert!(crafted(&|s| s.sample_index += 1).contains("sample index"));
    assert!(crafted(&|s| s.sample_index -= 1).contains("sample index"));
    assert!(crafted(&|s| s.time = s.origin - 1.0).contains("sample index"));
    assert!(crafted(&|s| s.parameters.altitude = 5.0).contains("altitude"));
    assert!(crafted(&|s| s.parameters.sample_period = 0.0).contains("sample_period"));
}

#[test]
fn a_refused_restore_changes_nothing() {
    let mut turbulence = Turbulence::new(defaults(), 0.0).unwrap();
    turbulence.step_to(0.75).unwrap();
    let before = turbulence.clone();
    let mut bad = turbulence.snapshot();
    bad.rng = Pcg32 { state: 1, increment: 2 };
    let error = turbulence.restore(&bad).unwrap_err();
    assert!(matches!(error, TurbulenceError::InvalidState(ref m) if m.contains("increment")), "{error}");
    assert_eq!(turbulence, before);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let cases: Vec<(&str, TurbulenceParameters)> = [
        ("altitude", vec![9.9, 1000.5, 0.0, -100.0, nan, inf]),
        ("airspeed", vec![0.0, -49.2, nan, inf, -inf]),
        ("wind_20ft", vec![-0.1, nan, inf]),
        ("sample_period", vec![0.0, -0.01, 1.0001, 1e-7, nan, inf]),
    ]
    .into_iter()
    .flat_map(|(name, values)| {
        values.into_iter().map(move |v| {
            let mut p = defaults();
            match name {
                "altitude" => p.altitude = v,
                "airspeed" => p.airspeed = v,
                "wind_20ft" => p.wind_20ft = v,
                _ => p.sample_period = v,
            }
            (name, p)
        })
    })
    .collect();
    for (name, p) in cases {
        match Turbulence::new(p, 0.0) {
            Err(TurbulenceError::InvalidParameter { parameter, message }) => {
                assert_eq!(parameter, name, "{p:?}");
                assert!(message.contains(name), "{message}");
                let display = TurbulenceError::InvalidParameter { parameter, message }.to_string();
                assert!(display.starts_with(&format!("invalid parameter {name}")), "{display}");
            }
            other => panic!("{p:?} was not refused as {name}: {other:?}"),
        }
    }
    // The ends of the ranges are accepted.
    for p in [
        TurbulenceParameters { altitude: 10.0, ..defaults() },
        TurbulenceParameters { altitude: 1000.0, ..defaults() },
        TurbulenceParameters { wind_20ft: 0.0, ..defaults() },
        TurbulenceParameters { sample_period: 1.0, ..defaults() },
        TurbulenceParameters { sample_period: 1e-6, ..defaults() },
        TurbulenceParameters { airspeed: 1e-3, ..defaults() },
        TurbulenceParameters { airspeed: 1e6, ..defaults() },
    ] {
        let mut t = Turbulence::new(p, 0.0).unwrap();
        t.step_to(0.5).unwrap();
        assert!(t.gusts().iter().all(|g| g.is_finite()), "{p:?}");
    }
}

#[test]
fn bad_steps_are_refused_and_change_nothing() {
    let mut turbulence = Turbulence::new(defaults(), 10.0).unwrap();
    turbulence.step_to(12.345).unwrap();
    let before = turbulence.clone();
    let too_far = 12.345 + (MAX_SAMPLES_PER_STEP as f64 + 10.0) * defaults().sample_period;
    for end in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 12.3449, 0.0, too_far, 1e300] {
        let error = turbulence.step_to(end).unwrap_err();
        assert!(matches!(error, TurbulenceError::InvalidStep(_)), "{end}: {error:?}");
        assert_eq!(turbulence, before, "the refused step to {end} changed the state");
    }
    for h in [0.0, -1.0, f64::NAN] {
        assert!(turbulence.step(h).is_err());
        assert_eq!(turbulence, before);
    }
    // A long step just inside the limit is accepted (1e6 samples, 1e4 s).
    turbulence.step_to(12.345 + 1e6 * defaults().sample_period).unwrap();
}

#[test]
fn seeds_select_independent_streams() {
    let gusts = |seed| {
        let mut t = Turbulence::new(TurbulenceParameters { seed, ..defaults() }, 0.0).unwrap();
        t.step_to(2.0).unwrap();
        t.gusts()
    };
    assert_eq!(gusts(3), gusts(3));
    assert_ne!(gusts(3), gusts(4));
    assert_ne!(gusts(0), gusts(-1));
}

#[test]
fn gusts_scale_with_the_wind() {
    // Only σ depends on W20, and the draws do not: the gusts are linear in W20.
    let at = |wind_20ft| {
        let mut t = Turbulence::new(TurbulenceParameters { wind_20ft, ..defaults() }, 0.0).unwrap();
        t.step_to(7.5).unwrap();
        t.gusts()
    };
    let (full, half) = (at(50.6), at(25.3));
    for axis in 0..3 {
        assert!((full[axis] - 2.0 * half[axis]).abs() <= 1e-12 * full[axis].abs());
    }
}

/// MIL-F-8785C low-altitude model, written out here independently of the
/// code under test: `[(σ_u, L_u), (σ_v, L_v), (σ_w, L_w)]`.
fn mil_f_8785c(h: f64, w20: f64) -> [(f64, f64); 3] {
    let sigma_w = 0.1 * w20;
    let sigma_u = sigma_w / (0.177 + 0.000823 * h).powf(0.4);
    let l_u = h / (0.177 + 0.000823 * h).powf(1.2);
    [(sigma_u, l_u), (sigma_u, l_u), (sigma_w, h)]
}

#[test]
fn stationary_variance_matches_the_standard() {
    // The pinned altitude, airspeed and wind (100 ft, 49.2 ft/s, 50.6 ft/s):
    // σ_w = 5.06 ft/s, σ_u = σ_v = 8.69 ft/s, L_u = L_v = 505 ft, L_w = 100 ft.
    // T = 0.2 s samples (a_u T = 0.019, a_w T = 0.098) over 2e5 s, the gusts
    // read at every sample instant (1e6 values per axis).
    let p = TurbulenceParameters { sample_period: 0.2, seed: 2024, ..defaults() };
    let (ts, n) = (p.sample_period, 1_000_000usize);
    let duration = n as f64 * ts;
    let mut turbulence = Turbulence::new(p, 0.0).unwrap();
    let mut sum_sq = [0.0f64; 3];
    let mut sum = [0.0f64; 3];
    for k in 1..=n {
        turbulence.step_to(k as f64 * ts).unwrap();
        for (axis, g) in turbulence.gusts().into_iter().enumerate() {
            sum_sq[axis] += g * g;
            sum[axis] += g;
        }
    }
    for (axis, (sigma, length)) in mil_f_8785c(p.altitude, p.wind_20ft).into_iter().enumerate() {
        let a = p.airspeed / length;
        // The process has zero mean: the estimator is the mean square.
        let variance = sum_sq[axis] / n as f64;
        let expected = sigma * sigma;
        // Standard deviation of the mean-square estimator over a record of
        // length D ≫ L/V: Var ≈ (2/D) ∫ R(τ)² dτ, with the Dryden autocorrelations
        // R_u = σ² e^{−a|τ|} (∫R² = σ⁴/a) and R_v,w = σ² e^{−a|τ|} (1 − a|τ|/2)
        // (∫R² = 5σ⁴/(8a)), so relative sd = √(2/(aD)) resp. √(5/(4aD)).
        let relative_sd = if axis == 0 { (2.0 / (a * duration)).sqrt() } else { (5.0 / (4.0 * a * duration)).sqrt() };
        // The held noise lowers the variance at the sample instants by
        // 1 − tanh(θ/2)/(θ/2) ≈ θ²/12 (first order) and ≈ 0.19 θ² (second order,
        // from the discrete Lyapunov equation of the held system, evaluated
        // offline with scipy), θ = a T: allow θ²/4.
        let theta = a * ts;
        let tolerance = 5.0 * relative_sd + theta * theta / 4.0;
        let error = variance / expected - 1.0;
        println!(
            "axis {axis}: variance {variance:.4} (ft/s)², expected σ² = {expected:.4}, error {:+.3} %, tolerance {:.2} % \
             (5 sd = {:.2} %), mean {:+.4} ft/s",
            100.0 * error,
            100.0 * tolerance,
            500.0 * relative_sd,
            sum[axis] / n as f64
        );
        assert!(error.abs() <= tolerance, "axis {axis}: variance {variance} vs σ² = {expected}");
        // The mean: sd of the sample mean is σ √(2/(aD)) (u) resp. σ √(… ) ≤ σ √(2/(aD)) (v, w,
        // whose spectrum at 0 is half that of u per unit σ²/a): allow 5 sd.
        let mean_sd = sigma * (2.0 / (a * duration)).sqrt();
        assert!((sum[axis] / n as f64).abs() <= 5.0 * mean_sd, "axis {axis}: mean {}", sum[axis] / n as f64);
    }
}
