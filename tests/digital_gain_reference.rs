//! The digital LQR gain `Kd` of `Helicopter.fmu`, read through the C ABI,
//! against scipy's for 32 designs (4 models × 100 and 50 Hz × the paper's and
//! Bryson's weights × delay 0 and 1): the Rust twin of
//! `tests/python/test_digital_design.py`'s gain test, so that cargo-mutants
//! counts it (issue 19). The expected gains are in
//! `data/digital_gains_scipy.csv`, made by `tests/python/make_digital_gains.py`
//! (scipy's `solve_discrete_are` on A, B built from `data/table3.csv` by the
//! Python suite, sampled by Van Loan's block exponential). Same tolerance as
//! the Python test: max |ΔK| / max |K| ≤ 1e-9.

mod common;

use common::Logger;
use heli_fmu::description::helicopter;
use heli_fmu::fmi2::exports::*;
use std::collections::BTreeMap;
use std::ffi::c_int;

const GAIN_TOLERANCE: f64 = 1e-9;
const ROWS: usize = 4;
const COLUMNS: usize = 17;

/// `(flight, variant, sample_period, weights, delay)` as the CSV spells them.
type Case = (String, String, String, String, c_int);

fn reference_gains() -> BTreeMap<Case, Vec<Vec<f64>>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/digital_gains_scipy.csv");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut lines = text.lines();
    let header = lines.next().expect("a header");
    assert!(header.starts_with("flight,variant,sample_period,weights,delay,row,k1,"), "{header}");
    let mut gains: BTreeMap<Case, Vec<Vec<f64>>> = BTreeMap::new();
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 6 + COLUMNS, "{line}");
        let case = (
            fields[0].to_string(),
            fields[1].to_string(),
            fields[2].to_string(),
            fields[3].to_string(),
            fields[4].parse().unwrap(),
        );
        let row: Vec<f64> = fields[6..].iter().map(|v| v.parse().unwrap()).collect();
        gains.entry(case).or_default().push(row);
    }
    gains
}

/// `Kd` of `Helicopter.fmu` for `case`, read after initialization.
fn fmu_gain(case: &Case) -> Vec<Vec<f64>> {
    let (flight, variant, period, weights, delay) = case;
    let d = helicopter();
    let vr = |name: &str| d.variables.by_name(name).unwrap_or_else(|| panic!("no {name}")).value_reference;
    let logger = Logger::new();
    let c = logger.instantiate("gain", FMI2_CO_SIMULATION, d.guid, false);
    assert!(!c.is_null());
    let integer = |name: &str, value: c_int| {
        assert_eq!(unsafe { fmi2SetInteger(c, &vr(name), 1, &value) }, Status::Ok, "{name}");
    };
    integer("flight_condition", if flight == "axial" { 1 } else { 2 });
    integer("model_variant", if variant == "paper" { 1 } else { 2 });
    integer("controller_type", 2);
    integer("weights", if weights == "bryson" { 2 } else { 1 });
    integer("control_delay", *delay);
    let ts: f64 = period.parse().unwrap();
    assert_eq!(unsafe { fmi2SetReal(c, &vr("sample_period"), 1, &ts) }, Status::Ok);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok, "{case:?}");
    }
    let gain = (1..=ROWS)
        .map(|i| {
            let refs: Vec<u32> = (1..=COLUMNS).map(|j| vr(&format!("Kd[{i},{j}]"))).collect();
            let mut row = vec![f64::NAN; COLUMNS];
            assert_eq!(unsafe { fmi2GetReal(c, refs.as_ptr(), COLUMNS, row.as_mut_ptr()) }, Status::Ok);
            row
        })
        .collect();
    unsafe { fmi2FreeInstance(c) };
    gain
}

#[test]
fn the_digital_gains_match_scipy() {
    let references = reference_gains();
    assert_eq!(references.len(), 32, "designs in data/digital_gains_scipy.csv");
    for (case, expected) in &references {
        assert_eq!(expected.len(), ROWS, "{case:?}");
        let ours = fmu_gain(case);
        let largest = expected.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        let error = ours.iter().flatten().zip(expected.iter().flatten()).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(largest > 0.0, "{case:?}: a zero reference gain");
        assert!(error / largest <= GAIN_TOLERANCE, "{case:?}: max|dK|/max|K| = {:.2e}", error / largest);
    }
}
