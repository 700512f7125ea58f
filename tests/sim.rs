//! The simulation core: exact stepping, tracking equilibria, noise and rollback
//! (issue 2's "Done when").

use heli_fmu::control::tracking::TrackingLaw;
use heli_fmu::model::layout::{state, N_INPUTS, N_STATES};
use heli_fmu::model::{FlightCondition, Variant};
use heli_fmu::sim::snapshot::{open, seal};
use heli_fmu::sim::{Config, Inputs, Simulation};
use nalgebra::{SMatrix, SVector};

const COMBINATIONS: [(FlightCondition, Variant); 4] = [
    (FlightCondition::Axial, Variant::Paper),
    (FlightCondition::Axial, Variant::Physical),
    (FlightCondition::Forward, Variant::Paper),
    (FlightCondition::Forward, Variant::Physical),
];

fn config(flight: FlightCondition, variant: Variant, tracking: TrackingLaw) -> Config {
    Config { flight, variant, tracking, ..Config::default() }
}

/// The input sequence of the stepping tests: piecewise constant, switching at
/// whole multiples of 0.1 s so that every step size below hits the switches.
fn inputs_at(t: f64) -> Inputs {
    let mut inputs = Inputs::default();
    inputs.references[0] = 10.0; // u_ref
    if t >= 3.0 - 1e-9 {
        inputs.references[2] = -5.0; // w_ref
    }
    if t >= 6.0 - 1e-9 {
        inputs.pilot[0] = 0.01; // lateral cyclic
        inputs.references[4] = 0.02; // phi_ref
    }
    inputs
}

/// States at t = 1, 2, …, 10 s, stepped with `h`, and the peak |x|∞ of the run.
fn run_with_peak(config: &Config, h: f64) -> (Vec<SVector<f64, N_STATES>>, f64) {
    let mut sim = Simulation::new(config.clone(), 0.0).unwrap();
    let steps_per_second = (1.0 / h).round() as usize;
    let mut out = Vec::new();
    let mut peak: f64 = 0.0;
    for n in 0..10 * steps_per_second {
        let t = n as f64 * h;
        sim.set_inputs(inputs_at(t)).unwrap();
        sim.step_to((n + 1) as f64 * h).unwrap();
        peak = peak.max(sim.state().amax());
        if (n + 1) % steps_per_second == 0 {
            out.push(*sim.state());
        }
    }
    (out, peak)
}

fn run(config: &Config, h: f64) -> Vec<SVector<f64, N_STATES>> {
    run_with_peak(config, h).0
}

fn relative_difference(a: &SVector<f64, N_STATES>, b: &SVector<f64, N_STATES>) -> f64 {
    (a - b).amax() / a.amax().max(b.amax()).max(1e-300)
}

#[test]
fn state_is_independent_of_the_step_size() {
    for law in TrackingLaw::ALL {
        for (flight, variant) in COMBINATIONS {
            let config = config(flight, variant, law);
            // "Relative" is to the size of the run: its peak |x|∞ (the stiff,
            // non-normal closed loop loses ~1e-12 of the peak per step).
            let (coarse, peak) = run_with_peak(&config, 0.1);
            for h in [0.01, 0.001] {
                let fine = run(&config, h);
                for (second, (a, b)) in coarse.iter().zip(&fine).enumerate() {
                    let d = (a - b).amax() / peak;
                    assert!(
                        d < 1e-9,
                        "{flight:?}/{variant:?}/{law:?}: h = {h} differs from h = 0.1 by {d:e} at t = {} s",
                        second + 1
                    );
                }
            }
        }
    }
}

/// The regulation target of `law`, written here from docs/MODEL.md (not the
/// library's `tracking` module): state_error puts the commanded u, v, w, r, phi,
/// theta into x_ref with δ_t = 0; feedforward solves `[A B; C 0] [x; δ] = [0; y]`,
/// C selecting u, v, w, r.
fn independent_target(
    plant: &heli_fmu::model::Plant,
    law: TrackingLaw,
    references: &[f64; 6],
) -> (SVector<f64, N_STATES>, SVector<f64, N_INPUTS>) {
    let tracked = [state::U, state::V, state::W, state::R, state::PHI, state::THETA];
    match law {
        TrackingLaw::StateError => {
            let mut x = SVector::<f64, N_STATES>::zeros();
            for (&s, &value) in tracked.iter().zip(references) {
                x[s] = value;
            }
            (x, SVector::zeros())
        }
        TrackingLaw::Feedforward => {
            let mut m = SMatrix::<f64, 17, 17>::zeros();
            m.fixed_view_mut::<13, 13>(0, 0).copy_from(&plant.a);
            m.fixed_view_mut::<13, 4>(0, 13).copy_from(&plant.b);
            let mut rhs = SVector::<f64, 17>::zeros();
            for (row, &s) in tracked[..4].iter().enumerate() {
                m[(13 + row, s)] = 1.0;
                rhs[13 + row] = references[row];
            }
            let solution = m.lu().solve(&rhs).expect("[A B; C 0] is invertible");
            (solution.fixed_rows::<13>(0).into_owned(), solution.fixed_rows::<4>(13).into_owned())
        }
    }
}

/// Independent reference: one matrix exponential per constant-input segment,
/// with the closed loop assembled here from the plant and K (K itself is
/// checked against scipy in tests/python), the targets of `independent_target`.
fn expm_reference(sim: &Simulation, law: TrackingLaw, times: &[f64]) -> Vec<SVector<f64, N_STATES>> {
    let plant = sim.plant();
    let k = sim.gain();
    let f = plant.a - plant.b * k;
    let segments = [0.0, 3.0, 6.0, 10.0];
    let mut x = SVector::<f64, N_STATES>::zeros();
    let mut out = Vec::new();
    let flow = |x: &SVector<f64, N_STATES>, e: &SVector<f64, N_INPUTS>, dt: f64| {
        let mut m = SMatrix::<f64, 17, 17>::zeros();
        m.fixed_view_mut::<13, 13>(0, 0).copy_from(&(f * dt));
        m.fixed_view_mut::<13, 4>(0, 13).copy_from(&(plant.b * dt));
        let em = m.exp();
        em.fixed_view::<13, 13>(0, 0) * x + em.fixed_view::<13, 4>(0, 13) * e
    };
    let held = |t: f64| {
        let inputs = inputs_at(t);
        let (x_t, d_t) = independent_target(&plant, law, &inputs.references);
        SVector::<f64, N_INPUTS>::from(inputs.pilot) + d_t + k * x_t
    };
    let mut start = 0.0;
    for &t in times {
        // Cross every switching time before t, then flow to t.
        let switches: Vec<f64> = segments.iter().copied().filter(|&s| s > start && s < t).collect();
        for switch in switches {
            x = flow(&x, &held(start), switch - start);
            start = switch;
        }
        x = flow(&x, &held(start), t - start);
        start = t;
        out.push(x);
    }
    out
}

#[test]
fn stepping_matches_an_expm_reference() {
    for law in TrackingLaw::ALL {
        for (flight, variant) in COMBINATIONS {
            let config = config(flight, variant, law);
            let (stepped, peak) = run_with_peak(&config, 0.01);
            let sim = Simulation::new(config.clone(), 0.0).unwrap();
            let times: Vec<f64> = (1..=10).map(f64::from).collect();
            let reference = expm_reference(&sim, law, &times);
            for (t, (a, b)) in times.iter().zip(stepped.iter().zip(&reference)) {
                let d = (a - b).amax() / peak;
                assert!(
                    d < 1e-9,
                    "{flight:?}/{variant:?}/{law:?}: stepped state differs from expm reference by {d:e} at t = {t}"
                );
            }
        }
    }
}

#[test]
fn feedforward_equilibrium_is_the_command() {
    for (flight, variant) in COMBINATIONS {
        for references in [[10.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, -10.0, 0.0, 0.0, 0.0]] {
            let sim = Simulation::new(config(flight, variant, TrackingLaw::Feedforward), 0.0).unwrap();
            let target = sim.steady_state_map().equilibrium(&references);
            let plant = sim.plant();
            let derivative = plant.a * target.x + plant.b * target.delta;
            assert!(derivative.amax() < 1e-9, "{flight:?}/{variant:?}: A x_ss + B d_ss = {:e}", derivative.amax());
            for (k, s) in [state::U, state::V, state::W, state::R].into_iter().enumerate() {
                assert!((target.x[s] - references[k]).abs() < 1e-9, "{flight:?}/{variant:?}: tracked state {s}");
            }
        }
    }
}

#[test]
fn feedforward_run_settles_on_the_command() {
    for (flight, variant) in COMBINATIONS {
        for references in [[10.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, -10.0, 0.0, 0.0, 0.0]] {
            let mut sim = Simulation::new(config(flight, variant, TrackingLaw::Feedforward), 0.0).unwrap();
            sim.set_inputs(Inputs { references, ..Inputs::default() }).unwrap();
            for n in 1..=6000 {
                sim.step_to(n as f64 * 0.01).unwrap();
            }
            let x = sim.state();
            for (k, s) in [state::U, state::V, state::W].into_iter().enumerate() {
                assert!(
                    (x[s] - references[k]).abs() < 1e-4,
                    "{flight:?}/{variant:?} {references:?}: state {s} = {} at 60 s",
                    x[s]
                );
            }
            assert!((x[state::R] - references[3]).abs() < 1e-5, "{flight:?}/{variant:?}: r = {}", x[state::R]);
        }
    }
}

fn noisy_config() -> Config {
    let mut config = config(FlightCondition::Forward, Variant::Paper, TrackingLaw::StateError);
    config.noise_std = [0.1, 0.1, 0.005, 0.005, 0.002, 0.002, 0.001, 0.001, 0.1, 0.005, 0.005, 0.001, 0.001];
    config.noise_period = 0.01;
    config.noise_seed = 7;
    config
}

fn trace(sim: &mut Simulation, steps: usize, h: f64) -> Vec<[f64; N_STATES]> {
    (0..steps)
        .map(|_| {
            sim.step(h).unwrap();
            (*sim.state()).into()
        })
        .collect()
}

#[test]
fn rollback_reproduces_the_next_100_steps_bit_for_bit() {
    let mut sim = Simulation::new(noisy_config(), 0.0).unwrap();
    sim.set_reference(0, 10.0).unwrap();
    trace(&mut sim, 50, 0.003);
    let saved = sim.snapshot();
    let first = trace(&mut sim, 100, 0.003);
    sim.restore(&saved).unwrap();
    assert_eq!(first, trace(&mut sim, 100, 0.003));
    // Through the serialised form, into a fresh simulation.
    let blob = seal(&saved, "test-identity", &[]);
    let (decoded, _) = open(&blob, "test-identity").unwrap();
    let mut fresh = Simulation::from_snapshot(&decoded).unwrap();
    assert_eq!(first, trace(&mut fresh, 100, 0.003));
}

#[test]
fn corrupt_or_foreign_blobs_are_refused() {
    let sim = Simulation::new(noisy_config(), 0.0).unwrap();
    let blob = seal(&sim.snapshot(), "id-1", &[]);
    assert!(open(&blob, "id-2").is_err(), "foreign identity accepted");
    assert!(open(&blob[..blob.len() - 1], "id-1").is_err(), "truncated blob accepted");
    for position in [0, 9, 40, blob.len() / 2, blob.len() - 1] {
        let mut corrupt = blob.clone();
        corrupt[position] ^= 0x55;
        assert!(open(&corrupt, "id-1").is_err(), "corruption at byte {position} accepted");
    }
}

#[test]
fn noise_changes_the_trajectory_and_splits_steps_exactly() {
    // A step of 0.025 s crosses noise boundaries at 0.01 and 0.02: the result
    // must equal stepping to each boundary separately.
    let mut split = Simulation::new(noisy_config(), 0.0).unwrap();
    let mut whole = split.clone();
    for n in 1..=40 {
        split.step_to(n as f64 * 0.005).unwrap();
    }
    for n in 1..=8 {
        whole.step_to(n as f64 * 0.025).unwrap();
    }
    let d = relative_difference(split.state(), whole.state());
    assert!(d < 1e-9, "split vs whole steps differ by {d:e}");
    let mut quiet = Simulation::new(Config { noise_std: [0.0; N_STATES], ..noisy_config() }, 0.0).unwrap();
    quiet.step_to(0.2).unwrap();
    assert!(relative_difference(quiet.state(), whole.state()) > 1e-6, "noise had no effect");
}

#[test]
fn bad_steps_are_refused_and_change_nothing() {
    let mut sim = Simulation::new(Config::default(), 0.0).unwrap();
    sim.step(0.01).unwrap();
    let before = sim.snapshot();
    for h in [0.0, -0.01, f64::NAN, f64::INFINITY, 1e-320] {
        assert!(sim.step(h).is_err(), "h = {h} accepted");
        assert_eq!(sim.snapshot(), before);
    }
    let mut open_loop = Simulation::new(Config { controller_enabled: false, ..Config::default() }, 0.0).unwrap();
    open_loop.set_pilot(3, 0.05).unwrap();
    assert!(open_loop.step(1e300).is_err(), "an overflowing open-loop step was accepted");
    assert_eq!(open_loop.time(), 0.0);
    assert!(open_loop.set_reference(0, f64::NAN).is_err());
}

#[test]
fn pcg32_matches_the_reference_generator() {
    // pcg32-global demo of the PCG reference implementation (pcg-c-basic):
    // pcg32_srandom_r(&rng, 42u, 54u) then pcg32_random_r.
    let mut rng = heli_fmu::sim::noise::Pcg32::new(42, 54);
    let expected = [0xa15c02b7u32, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e];
    for e in expected {
        assert_eq!(rng.next_u32(), e);
    }
}

#[test]
fn crafted_blobs_with_a_valid_checksum_are_refused() {
    let sim = Simulation::new(noisy_config(), 0.0).unwrap();
    let good = sim.snapshot();
    let mut crafted = Vec::new();
    let mut far_future = good.clone();
    far_future.dynamic.time = 50_000.0; // noise sample index stays 0
    crafted.push(("time ahead of the noise", far_future));
    let mut overflow = good.clone();
    overflow.dynamic.noise_sample_index = u64::MAX;
    crafted.push(("sample index overflow", overflow));
    let mut even = good.clone();
    even.dynamic.noise_rng.increment = 2;
    crafted.push(("even PCG increment", even));
    let mut nan_input = good.clone();
    nan_input.dynamic.inputs.pilot[1] = f64::NAN;
    crafted.push(("NaN input", nan_input));
    let mut gap = good.clone();
    gap.dynamic.cache.lengths[1] = 0.01; // slot 0 empty, slot 1 used
    crafted.push(("cache slots not packed", gap));
    let mut bad_period = good.clone();
    bad_period.config.noise_period = 1e-300;
    crafted.push(("noise period below its minimum", bad_period));
    for (what, snapshot) in crafted {
        let blob = seal(&snapshot, "id", &[]);
        assert!(open(&blob, "id").is_err(), "{what}: accepted");
    }
    assert!(open(&seal(&good, "id", &[]), "id").is_ok());
}
