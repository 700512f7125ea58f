//! `fmi2GetDirectionalDerivative` (issue 13, item 3) through the C ABI, for
//! every law that can act in `Helicopter.fmu` — both tracking laws of the
//! continuous controller, the digital controller with and without delay (at a
//! sample instant, between samples, with a saturated channel), the controller
//! off — and for the other FMUs:
//!
//! - against **central finite differences through the FMU**: the input moved by
//!   ±d, the outputs read at the same instant (the FMU recomputes what it holds
//!   when an input is set), no stepping. The closed loop is linear in its
//!   inputs away from the actuator limits, so the difference is exact up to
//!   the rounding of the outputs: the tolerance is that rounding, divided by d;
//! - **linear in the seed**: seeds 2.5, −0.3 and 1e3 give the seed times the
//!   unit-seed result, several knowns at once give the seed-weighted sum of the
//!   single columns, several unknowns at once give the single rows;
//! - against **values measured through the FMU's dynamics** (not the formula the
//!   implementation uses): `∂δ/∂u_ref` of the feedforward law is `δ_ss + K x_ss`
//!   per unit command, and `(x_ss, δ_ss)` is where the loop settles — read from
//!   a second instance stepped to steady state with `u_ref = 1` (and `K` read as
//!   `K[i,j]`, checked against scipy in `tests/python/`); under the state_error
//!   law `∂δ/∂ref_k = K[:, state of ref k]`.

#[path = "common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::{helicopter, Causality, Description, ValueType};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use std::ffi::CString;
use std::ptr::null;

struct Fmu {
    d: &'static Description,
    c: Fmi2Component,
    time: f64,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu {
    /// Instantiated, `setup` applied (before initialization), initialized at t = 0.
    fn new(d: &'static Description, setup: impl FnOnce(&Fmu)) -> Fmu {
        let name = CString::new("dd").unwrap();
        let guid = CString::new(d.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0)
        };
        assert!(!c.is_null());
        let fmu = Fmu { d, c, time: 0.0 };
        setup(&fmu);
        assert_eq!(unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
        assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, Status::Ok);
        assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, Status::Ok);
        fmu
    }

    fn vr(&self, name: &str) -> u32 {
        self.d.variables.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
    }

    fn reals(&self, causality: Causality) -> Vec<u32> {
        let all = self.d.variables.all().iter();
        all.filter(|v| v.causality == causality && v.value_type == ValueType::Real).map(|v| v.value_reference).collect()
    }

    fn name(&self, vr: u32) -> &str {
        &self.d.variables.by_value_reference(vr).unwrap().name
    }

    fn set(&self, name: &str, value: f64) {
        self.set_vr(self.vr(name), value);
    }

    fn set_vr(&self, vr: u32, value: f64) {
        assert_eq!(unsafe { fmi2SetReal(self.c, &vr, 1, &value) }, Status::Ok, "set {}", self.name(vr));
    }

    fn set_integer(&self, name: &str, value: i32) {
        assert_eq!(unsafe { fmi2SetInteger(self.c, &self.vr(name), 1, &value) }, Status::Ok, "set {name}");
    }

    fn set_boolean(&self, name: &str, value: bool) {
        let value = value as Fmi2Boolean;
        assert_eq!(unsafe { fmi2SetBoolean(self.c, &self.vr(name), 1, &value) }, Status::Ok, "set {name}");
    }

    fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }, Status::Ok);
        out
    }

    fn get_one(&self, name: &str) -> f64 {
        self.get(&[self.vr(name)])[0]
    }

    fn step(&mut self, h: f64) {
        assert_eq!(unsafe { fmi2DoStep(self.c, self.time, h, 1) }, Status::Ok, "step {h} at {}", self.time);
        self.time += h;
    }

    fn dd(&self, unknowns: &[u32], knowns: &[u32], seeds: &[f64]) -> Vec<f64> {
        assert_eq!(knowns.len(), seeds.len());
        let mut out = vec![f64::NAN; unknowns.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seeds.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(status, Status::Ok, "{}: fmi2GetDirectionalDerivative", self.d.model_identifier());
        out
    }
}

/// The Jacobian `J[unknown][known]`, one unit-seed call per known.
fn jacobian(fmu: &Fmu, unknowns: &[u32], knowns: &[u32]) -> Vec<Vec<f64>> {
    let columns: Vec<Vec<f64>> = knowns.iter().map(|&k| fmu.dd(unknowns, &[k], &[1.0])).collect();
    (0..unknowns.len()).map(|i| columns.iter().map(|c| c[i]).collect()).collect()
}

/// Checks `fmu` at its current point: finite differences, linearity in the
/// seed, superposition; returns the Jacobian (outputs × inputs).
fn check_point(fmu: &Fmu, what: &str, d: f64) -> Vec<Vec<f64>> {
    let unknowns = fmu.reals(Causality::Output);
    let knowns = fmu.reals(Causality::Input);
    let j = jacobian(fmu, &unknowns, &knowns);
    let largest = j.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));

    // Central differences through the FMU, the time unchanged.
    for (col, &known) in knowns.iter().enumerate() {
        let base = fmu.get(&[known])[0];
        fmu.set_vr(known, base + d);
        let plus = fmu.get(&unknowns);
        fmu.set_vr(known, base - d);
        let minus = fmu.get(&unknowns);
        fmu.set_vr(known, base);
        assert_eq!(fmu.get(&[known])[0], base);
        for (row, &unknown) in unknowns.iter().enumerate() {
            let difference = (plus[row] - minus[row]) / (2.0 * d);
            // The outputs are rounded to their own size (δ = held − K x sums terms
            // up to ~1e3 times larger): 1e-13 of the largest output over 2d, plus
            // 1e-12 of the largest entry of J.
            let rounding = 1e-13 * plus.iter().chain(&minus).fold(1.0f64, |m, v| m.max(v.abs())) / d;
            let tolerance = rounding + 1e-12 * largest;
            let exact = j[row][col];
            assert!(
                (difference - exact).abs() <= tolerance,
                "{what}: d {} / d {}: fmi2GetDirectionalDerivative {exact:e}, central difference {difference:e} (tolerance {tolerance:e})",
                fmu.name(unknown),
                fmu.name(known)
            );
        }
    }

    // Linear in the seed, one known at a time.
    for (col, &known) in knowns.iter().enumerate() {
        for seed in [2.5, -0.3, 1e3] {
            let scaled = fmu.dd(&unknowns, &[known], &[seed]);
            for (row, &value) in scaled.iter().enumerate() {
                let expected = seed * j[row][col];
                assert!(
                    (value - expected).abs() <= 4.0 * f64::EPSILON * expected.abs(),
                    "{what}: seed {seed} on {}: {value:e}, expected {expected:e}",
                    fmu.name(known)
                );
            }
        }
    }

    // Several knowns at once: the seed-weighted sum of the single columns.
    if !knowns.is_empty() {
        let seeds: Vec<f64> =
            (0..knowns.len()).map(|k| (k as f64 + 1.0) * if k % 2 == 0 { 0.7 } else { -1.3 }).collect();
        let together = fmu.dd(&unknowns, &knowns, &seeds);
        for (row, &value) in together.iter().enumerate() {
            let terms: Vec<f64> = seeds.iter().zip(&j[row]).map(|(s, v)| s * v).collect();
            let expected: f64 = terms.iter().sum();
            let size: f64 = terms.iter().map(|t| t.abs()).sum();
            assert!(
                (value - expected).abs() <= 1e-14 * size,
                "{what}: {} with every known seeded: {value:e}, sum of the single ones {expected:e}",
                fmu.name(unknowns[row])
            );
        }
        // Several unknowns at once: each row as if asked alone.
        for (row, &unknown) in unknowns.iter().enumerate() {
            let alone = fmu.dd(&[unknown], &knowns, &seeds)[0];
            assert_eq!(alone.to_bits(), together[row].to_bits(), "{what}: {} alone", fmu.name(unknown));
        }
    }
    j
}

fn entry(fmu: &Fmu, j: &[Vec<f64>], unknown: &str, known: &str) -> f64 {
    let unknowns = fmu.reals(Causality::Output);
    let knowns = fmu.reals(Causality::Input);
    let row = unknowns.iter().position(|&v| v == fmu.vr(unknown)).unwrap();
    let col = knowns.iter().position(|&v| v == fmu.vr(known)).unwrap();
    j[row][col]
}

const STATE_NAMES: [&str; 13] = ["u", "v", "p", "q", "phi", "theta", "a", "b", "w", "r", "r_fb", "c", "d"];
const CONTROLS: [&str; 4] = ["lat", "lon", "ped", "col"];
const REFERENCES: [(&str, &str); 6] =
    [("u_ref", "u"), ("v_ref", "v"), ("w_ref", "w"), ("r_ref", "r"), ("phi_ref", "phi"), ("theta_ref", "theta")];

/// States never depend on an input at the same instant (Co-Simulation: they
/// move only during fmi2DoStep), and each pilot input reaches its own channel
/// one to one (none of these cases is at a limit).
fn check_structure(fmu: &Fmu, j: &[Vec<f64>], what: &str, pilot_gain: f64) {
    for known in fmu.reals(Causality::Input) {
        let known = fmu.name(known).to_string();
        for state in STATE_NAMES {
            assert_eq!(entry(fmu, j, state, &known), 0.0, "{what}: d {state} / d {known}");
        }
    }
    for (i, channel) in CONTROLS.iter().enumerate() {
        for (k, other) in CONTROLS.iter().enumerate() {
            let expected = if i == k { pilot_gain } else { 0.0 };
            let got = entry(fmu, j, &format!("delta_{channel}"), &format!("pilot_{other}"));
            assert_eq!(got, expected, "{what}: d delta_{channel} / d pilot_{other}");
        }
    }
}

/// The gain `K[i,j]` (continuous) or the state columns of `Kd[i,j]` (digital) read through the FMU.
fn gain(fmu: &Fmu, name: &str) -> [[f64; 13]; 4] {
    let mut k = [[0.0; 13]; 4];
    for (i, row) in k.iter_mut().enumerate() {
        for (j, value) in row.iter_mut().enumerate() {
            *value = fmu.get_one(&format!("{name}[{},{}]", i + 1, j + 1));
        }
    }
    k
}

/// `δ_ss + K x_ss` per unit `u_ref`: where the loop of `setup` settles with
/// `u_ref = 1`, measured through the FMU (`K` the state gain `name`).
fn settled_response(setup: impl Fn(&Fmu), name: &str, settle: f64) -> [f64; 4] {
    let mut fmu = Fmu::new(helicopter(), &setup);
    fmu.set("u_ref", 1.0);
    fmu.step(settle);
    let x: Vec<f64> = STATE_NAMES.iter().map(|s| fmu.get_one(s)).collect();
    assert!((x[0] - 1.0).abs() < 1e-9, "u settles on u_ref: {}", x[0]);
    let k = gain(&fmu, name);
    let mut out = [0.0; 4];
    for (i, channel) in CONTROLS.iter().enumerate() {
        out[i] = fmu.get_one(&format!("delta_{channel}")) + (0..13).map(|j| k[i][j] * x[j]).sum::<f64>();
    }
    out
}

/// A point off trim: commands and pilot inputs set, 0.37 s stepped.
fn moving(fmu: &mut Fmu) {
    fmu.set("u_ref", 5.0);
    fmu.set("w_ref", -2.0);
    fmu.set("theta_ref", 0.02);
    fmu.set("pilot_col", 0.003);
    for _ in 0..37 {
        fmu.step(0.01);
    }
}

#[test]
fn continuous_feedforward_law() {
    let setup = |f: &Fmu| f.set_integer("tracking", 1);
    let mut fmu = Fmu::new(helicopter(), setup);
    moving(&mut fmu);
    let j = check_point(&fmu, "continuous feedforward", 0.5);
    check_structure(&fmu, &j, "continuous feedforward", 1.0);
    // d delta / d u_ref = δ_ss + K x_ss per unit command, measured where the loop settles
    // (the closed loop is stable: one step of 1e6 s lands on the equilibrium).
    let settled = settled_response(setup, "K", 1e6);
    for (i, channel) in CONTROLS.iter().enumerate() {
        let got = entry(&fmu, &j, &format!("delta_{channel}"), "u_ref");
        assert!(
            (got - settled[i]).abs() <= 1e-8 * settled[i].abs().max(1.0),
            "d delta_{channel} / d u_ref = {got:e}, settled loop {:e}",
            settled[i]
        );
    }
    // phi_ref and theta_ref are not tracked by this law.
    for channel in CONTROLS {
        for reference in ["phi_ref", "theta_ref"] {
            assert_eq!(entry(&fmu, &j, &format!("delta_{channel}"), reference), 0.0, "{reference}");
        }
    }
}

#[test]
fn continuous_state_error_law() {
    let mut fmu = Fmu::new(helicopter(), |f| f.set_integer("tracking", 2));
    moving(&mut fmu);
    let j = check_point(&fmu, "continuous state_error", 0.5);
    check_structure(&fmu, &j, "continuous state_error", 1.0);
    // δ = −K (x − x_ref): d delta / d ref_k = K[:, state of ref k].
    let k = gain(&fmu, "K");
    for (reference, state) in REFERENCES {
        let column = STATE_NAMES.iter().position(|s| *s == state).unwrap();
        for (i, channel) in CONTROLS.iter().enumerate() {
            let got = entry(&fmu, &j, &format!("delta_{channel}"), reference);
            let expected = k[i][column];
            assert!(
                (got - expected).abs() <= 1e-13 * expected.abs().max(1.0),
                "d delta_{channel} / d {reference} = {got:e}, K = {expected:e}"
            );
        }
    }
}

fn digital(delay: i32) -> impl Fn(&Fmu) {
    move |f: &Fmu| {
        f.set_integer("controller_type", 2);
        f.set_integer("weights", 2);
        f.set_integer("control_delay", delay);
    }
}

#[test]
fn digital_controller_without_delay_at_and_between_samples() {
    let mut fmu = Fmu::new(helicopter(), digital(0));
    moving(&mut fmu);
    // At a sample instant (t = 37 Ts): the command is recomputed from the references set now.
    // d = 1e-4: the digital controls saturate at ±delta_max (0.2 rad cyclic); a perturbation of
    // 0.5 would push a channel into its limit, where the controls are no longer linear.
    let j = check_point(&fmu, "digital, delay 0, at a sample", 1e-4);
    check_structure(&fmu, &j, "digital, delay 0, at a sample", 1.0);
    // There the response to u_ref is that of the settled sampled loop: δ_t + Kx x_t.
    let settled = settled_response(digital(0), "Kd", 100.0);
    for (i, channel) in CONTROLS.iter().enumerate() {
        let got = entry(&fmu, &j, &format!("delta_{channel}"), "u_ref");
        assert!(got != 0.0, "delta_{channel} does not respond to u_ref at a sample without delay");
        assert!(
            (got - settled[i]).abs() <= 1e-8 * settled[i].abs().max(1.0),
            "d delta_{channel} / d u_ref = {got:e}, settled loop {:e}",
            settled[i]
        );
    }
    // Half a sample later the command is held: no reference reaches the controls now.
    fmu.step(0.005);
    let j = check_point(&fmu, "digital, delay 0, between samples", 1e-4);
    check_structure(&fmu, &j, "digital, delay 0, between samples", 1.0);
    for channel in CONTROLS {
        for (reference, _) in REFERENCES {
            assert_eq!(entry(&fmu, &j, &format!("delta_{channel}"), reference), 0.0, "between samples: {reference}");
        }
    }
}

#[test]
fn digital_controller_with_one_sample_of_delay() {
    let mut fmu = Fmu::new(helicopter(), digital(1));
    moving(&mut fmu);
    let j = check_point(&fmu, "digital, delay 1", 1e-4);
    check_structure(&fmu, &j, "digital, delay 1", 1.0);
    // The command in flight was computed a sample ago: references reach the controls only later.
    for channel in CONTROLS {
        for (reference, _) in REFERENCES {
            assert_eq!(entry(&fmu, &j, &format!("delta_{channel}"), reference), 0.0, "delay 1: {reference}");
        }
    }
}

#[test]
fn digital_controller_with_a_saturated_channel() {
    let mut fmu = Fmu::new(helicopter(), digital(0));
    // A pilot input beyond the travel saturates the longitudinal cyclic.
    let limit = fmu.get_one("delta_max[2]");
    fmu.set("pilot_lon", 3.0 * limit);
    fmu.step(0.01);
    assert_eq!(fmu.get_one("delta_lon"), limit, "the channel is at its limit");
    // d = 1e-3 · limit: the perturbation keeps the channel saturated (and the others inside).
    let j = check_point(&fmu, "digital, saturated lon", 1e-3 * limit);
    for known in fmu.reals(Causality::Input) {
        let known = fmu.name(known).to_string();
        assert_eq!(entry(&fmu, &j, "delta_lon", &known), 0.0, "a saturated channel: d delta_lon / d {known}");
    }
    assert_eq!(entry(&fmu, &j, "delta_lat", "pilot_lat"), 1.0);
}

#[test]
fn controller_off() {
    let mut fmu = Fmu::new(helicopter(), |f| f.set_boolean("controller_enabled", false));
    moving(&mut fmu);
    let j = check_point(&fmu, "open loop", 0.5);
    check_structure(&fmu, &j, "open loop", 1.0);
    for channel in CONTROLS {
        for (reference, _) in REFERENCES {
            assert_eq!(entry(&fmu, &j, &format!("delta_{channel}"), reference), 0.0, "open loop: {reference}");
        }
    }
}

/// The other FMUs: the plant's outputs are its states (no feedthrough), the
/// controller computes with one sample of delay (no feedthrough), the
/// turbulence has no inputs. Their Jacobians are zero, which the finite
/// differences confirm.
#[test]
fn the_other_fmus_have_no_feedthrough() {
    for entry in models::ALL {
        let d = entry.description();
        if d.model_identifier() == "Helicopter" {
            continue;
        }
        let mut fmu = Fmu::new(d, |_| {});
        for known in fmu.reals(Causality::Input) {
            fmu.set_vr(known, 0.01);
        }
        for _ in 0..20 {
            fmu.step(0.01);
        }
        let j = check_point(&fmu, d.model_identifier(), 0.5);
        assert!(j.iter().flatten().all(|&v| v == 0.0), "{}: {j:?}", d.model_identifier());
        if fmu.reals(Causality::Input).is_empty() {
            // No knowns: the derivative of every output is 0 (an empty sum).
            let unknowns = fmu.reals(Causality::Output);
            assert!(fmu.dd(&unknowns, &[], &[]).iter().all(|&v| v == 0.0));
        }
    }
}
