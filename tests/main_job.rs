//! The main job's importer and scenarios against the packaged FMU
//! (`target/fmu/Helicopter.fmu`, or `HELI_FMU=/path/to/Helicopter.fmu`).
//!
//! The FMU is built by `cargo run --release -- package`; if it is missing these
//! tests FAIL, they never pass silently.

// The main job lives in the binary crate; compile its modules here too. Not
// every item is used by these tests.
#[allow(dead_code)]
#[path = "../src/main_job/mod.rs"]
mod main_job;

use std::path::{Path, PathBuf};

use main_job::importer::Fmu;
use main_job::report::EndCheck;
use main_job::scenarios;

fn fmu_path() -> PathBuf {
    let path = std::env::var_os("HELI_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu/Helicopter.fmu"));
    assert!(
        path.is_file(),
        "the FMU {} does not exist: build it with `cargo run --release -- package`",
        path.display()
    );
    path
}

/// A fresh scratch directory per test (tests run in parallel).
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("heli_main_job_{}_{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn load(name: &str) -> (Fmu, PathBuf) {
    let dir = scratch(name);
    let fmu = Fmu::load(&fmu_path(), &dir.join("unpacked")).expect("load the FMU");
    (fmu, dir)
}

#[test]
fn model_description_has_the_pinned_outputs_and_enumerations() {
    let (fmu, _dir) = load("description");
    let md = &fmu.description;
    assert_eq!(md.model_identifier, "Helicopter");
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(
        md.output_names(),
        [
            "u",
            "v",
            "p",
            "q",
            "phi",
            "theta",
            "a",
            "b",
            "w",
            "r",
            "r_fb",
            "c",
            "d",
            "delta_lat",
            "delta_lon",
            "delta_ped",
            "delta_col",
            "saturated_channels"
        ]
    );
    assert_eq!(md.enum_value("flight_condition", "axial"), Ok(1));
    assert_eq!(md.enum_value("flight_condition", "forward"), Ok(2));
    assert_eq!(md.enum_value("tracking", "feedforward"), Ok(1));
    assert_eq!(md.enum_value("tracking", "state_error"), Ok(2));
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
}

/// Issue 4, "Done when": scenario 3 without noise ends with |u − 10|, |v|, |w|
/// < 1e-4 ft/s and |r| < 1e-5 rad/s at 60 s.
#[test]
fn feedforward_noise_off_reaches_the_command_exactly() {
    let (fmu, _dir) = load("feedforward");
    let trace = scenarios::run(&fmu, &scenarios::forward_feedforward_clean()).unwrap();
    assert_eq!(trace.time.len(), 6001);
    assert!((trace.time[6000] - 60.0).abs() < 1e-9);
    let check = EndCheck::measure(&trace).unwrap();
    assert!(check.passed(), "{}", check.describe());
}

#[test]
fn crosscheck_files_follow_the_rules() {
    let (fmu, dir) = load("crosscheck");
    let trace = scenarios::run(&fmu, &scenarios::forward_feedforward_clean()).unwrap();
    let c = main_job::crosscheck::write(&trace, "Helicopter", &dir).unwrap();
    let reference = std::fs::read_to_string(c.dir.join("Helicopter_ref.csv")).unwrap();
    assert!(reference.len() <= 1_000_000, "{} bytes", reference.len());
    assert!(reference.starts_with("\"time\",\"u\",\"v\","));
    assert!(reference.lines().last().unwrap().starts_with("60,"));
    let inputs = std::fs::read_to_string(c.dir.join("Helicopter_in.csv")).unwrap();
    assert!(inputs.starts_with("\"time\",\"u_ref\",\"theta_ref\",\"phi_ref\"\n0,10,"));
    let opt = std::fs::read_to_string(c.dir.join("Helicopter_ref.opt")).unwrap();
    assert_eq!(opt, "StartTime, 0.0\nStopTime, 60.0\nStepSize, 0.01\nRelTol, 1e-4\n");
}

/// The logger callback is declared non-variadic (see importer.rs); an error
/// the FMU logs with "%s" must reach the returned message intact.
#[test]
fn fmu_errors_carry_the_logged_message() {
    let (fmu, _dir) = load("logger");
    let instance = fmu.instantiate("misuse", true).unwrap();
    // doStep before initialisation is illegal in FMI 2.0 Co-Simulation.
    let err = instance.do_step(0.0, 0.01).unwrap_err();
    assert!(err.starts_with("fmi2DoStep on instance misuse returned fmi2Error: "), "{err}");
    assert!(err.len() > "fmi2DoStep on instance misuse returned fmi2Error: ".len() + 5, "{err}");
}

/// u(t_end) of the forward-flight paper plant (the FMU's default model) from trim
/// under a collective pulse `amplitude` on [0, t_off): `e^{A (t_end − t_off)} Γ(t_off) δ`,
/// `Γ(t) = ∫₀ᵗ e^{As} ds B`, from one exponential of `[[A, B δ], [0, 0]]`.
fn open_loop_pulse_u(amplitude: f64, t_off: f64, t_end: f64) -> f64 {
    use heli_fmu::model::{layout::input::COL, FlightCondition, Plant, Variant};
    use nalgebra::{SMatrix, SVector};
    let plant = Plant::new(FlightCondition::Forward, Variant::Paper);
    let mut m = SMatrix::<f64, 14, 14>::zeros();
    m.fixed_view_mut::<13, 13>(0, 0).copy_from(&(plant.a * t_off));
    m.fixed_view_mut::<13, 1>(0, 13).copy_from(&(plant.b.column(COL) * (amplitude * t_off)));
    let x_off: SVector<f64, 13> = m.exp().fixed_view::<13, 1>(0, 13).into_owned();
    ((plant.a * (t_end - t_off)).exp() * x_off)[0]
}

#[test]
fn open_loop_pulse_diverges_and_the_controller_holds_the_axial_climb() {
    let (fmu, _dir) = load("scenarios");
    let open = scenarios::run(&fmu, &scenarios::open_loop()).unwrap();
    let delta_col = open.column("delta_col").unwrap();
    // 3° for 0 ≤ t < 5 s, then 0: the step from 4.99 s is the last with the
    // pulse. (Row 500, sampled at 5 s before the next input is set — as fmpy
    // samples — may still show it.)
    assert!((delta_col[499] - 3f64.to_radians()).abs() < 1e-12);
    assert_eq!(delta_col[501], 0.0);
    // The open loop diverges (Fig. 3): u at 10 s is the exact response of x' = A x + B δ
    // to the pulse, computed here with matrix exponentials, not merely "large".
    let (u_end, exact) = (open.last("u").unwrap(), open_loop_pulse_u(3f64.to_radians(), 5.0, 10.0));
    assert!(exact.abs() > 10.0, "the exact response diverges: u(10 s) = {exact}");
    assert!((u_end - exact).abs() <= 1e-9 * exact.abs(), "u(10 s) = {u_end}, exact {exact}");

    let climb = scenarios::axial_climb("feedforward");
    let clean = scenarios::run(&fmu, &climb.without_noise("climb", climb.stop_time)).unwrap();
    assert!((clean.last("w").unwrap() + 10.0).abs() < 1e-3, "w = {}", clean.last("w").unwrap());
}

// ---------------------------------------------------------------------------
// The digital scenarios (issue 10 item 7)
// ---------------------------------------------------------------------------

use main_job::digital::{self, DigitalStats};
use main_job::scenarios::{Input, Trace};

/// The FMU's documented actuator travel (modelDescription start values of
/// `delta_max[1..4]`, rad): lat, lon, ped, col.
const DELTA_MAX: [f64; 4] = [0.20, 0.20, 0.25, 0.10];
const CONTROLS: [&str; 4] = ["delta_lat", "delta_lon", "delta_ped", "delta_col"];

fn case(letter: char) -> main_job::digital::DigitalCase {
    digital::cases().into_iter().find(|c| c.letter == letter).unwrap()
}

fn mean_after(trace: &Trace, name: &str, t0: f64) -> f64 {
    let values: Vec<f64> =
        trace.time.iter().zip(trace.column(name).unwrap()).filter(|(t, _)| **t >= t0).map(|(_, v)| *v).collect();
    values.iter().sum::<f64>() / values.len() as f64
}

#[test]
fn one_minus_cosine_gust_has_the_standard_shape() {
    let gust = Input::OneMinusCosine { peak: 10.0, start: 5.0, duration: 2.0 };
    assert_eq!(gust.at(4.99), 0.0);
    assert_eq!(gust.at(5.0), 0.0);
    assert!((gust.at(5.5) - 5.0).abs() < 1e-12, "a quarter of the way: half the peak");
    assert!((gust.at(6.0) - 10.0).abs() < 1e-12, "the peak, at the middle");
    assert!((gust.at(6.5) - 5.0).abs() < 1e-12);
    assert!(gust.at(7.0).abs() < 1e-12);
    assert_eq!(gust.at(7.01), 0.0);
}

/// Bryson, 100 Hz, delay 1 (b): u settles at the command, the controls respect
/// the FMU's limits, and `saturated_channels` counts exactly the channels at them.
#[test]
fn bryson_digital_settles_at_u_ref_inside_the_limits() {
    let (fmu, _dir) = load("bryson_digital");
    let trace = scenarios::run(&fmu, &case('b').scenario).unwrap();
    assert_eq!(trace.time.len(), 2001);
    let readout = trace.digital.as_ref().expect("a digital controller");
    assert_eq!(readout.delta_max, DELTA_MAX);
    assert!(readout.limits_on);
    assert_eq!((readout.sample_period, readout.control_delay), (0.01, 1));
    // Delay 1 and c_{-1} = 0: the first interval flies at trim.
    for name in CONTROLS {
        assert_eq!(trace.column(name).unwrap()[0], 0.0, "{name}");
    }
    let u = mean_after(&trace, "u", 10.0);
    assert!((u - 10.0).abs() < 0.1, "mean u over the last 10 s = {u}");
    for name in ["v", "w"] {
        assert!(mean_after(&trace, name, 10.0).abs() < 0.1, "{name}");
    }
    let saturated = trace.column("saturated_channels").unwrap();
    for (n, t) in trace.time.iter().enumerate() {
        let mut at_limit = 0;
        for (j, name) in CONTROLS.iter().enumerate() {
            let d = trace.column(name).unwrap()[n];
            assert!(d.abs() <= DELTA_MAX[j], "{name} = {d} beyond its travel at t = {t}");
            at_limit += usize::from(d.abs() == DELTA_MAX[j]);
        }
        assert_eq!(saturated[n], at_limit as f64, "saturated_channels at t = {t}");
    }
    // The target the report states as met, recomputed here from the columns.
    let settled: Vec<f64> = trace
        .time
        .iter()
        .zip(trace.column("u").unwrap())
        .filter(|(t, _)| **t >= 5.0 - 1e-9)
        .map(|(_, u)| u - 10.0)
        .collect();
    let rms = (settled.iter().map(|e| e * e).sum::<f64>() / settled.len() as f64).sqrt();
    let inside = saturated[..2000].iter().filter(|s| **s == 0.0).count() as f64 / 2000.0;
    assert!(rms <= 0.5 && inside >= 0.99, "u RMS after 5 s {rms}, inside the limits {inside}");
    let stats = DigitalStats::measure(&trace).unwrap();
    assert!((stats.rms_settled[0] - rms).abs() < 1e-12 && (1.0 - stats.saturated_fraction - inside).abs() < 1e-12);
    assert!(stats.meets_target());
}

/// The paper's weights digitised (a): the controls sit at the limits all the
/// time, the limits are drawn on the controls' panel at ±delta_max.
#[test]
fn paper_weights_digitised_saturate_and_the_limits_are_drawn() {
    let (fmu, _dir) = load("paper_digital");
    let trace = scenarios::run(&fmu, &case('a').scenario).unwrap();
    let stats = DigitalStats::measure(&trace).unwrap();
    assert!(stats.saturated_fraction >= 0.99, "{}", stats.saturated_fraction);
    let kd = trace.digital.as_ref().unwrap().kd;
    assert!(kd.iter().flatten().any(|k| k.abs() > 1e3), "the paper's weights give gains of thousands");
    let figure = main_job::plots::scenario_figure(&trace).unwrap();
    let controls = figure.panels.iter().find(|p| p.title == "Applied controls").unwrap();
    let levels: Vec<f64> = controls.series.iter().filter(|s| s.dashed).map(|s| s.points[0].1).collect();
    for limit in [0.10f64, 0.25] {
        let degrees = limit.to_degrees();
        for sign in [1.0, -1.0] {
            assert!(
                levels.iter().any(|y| (y - sign * degrees).abs() < 1e-9),
                "no line at {}°: {levels:?}",
                sign * degrees
            );
        }
    }
    // A continuous run has no limit lines.
    let continuous = scenarios::run(&fmu, &scenarios::forward_feedforward_clean()).unwrap();
    let figure = main_job::plots::scenario_figure(&continuous).unwrap();
    assert!(figure.panels.iter().all(|p| p.series.iter().all(|s| !s.label.contains("limit"))));
}

/// The 1-cosine gust (d) against the same run without it (b): nothing differs
/// before the gust starts (same noise), and it moves w while it blows.
#[test]
fn the_gust_acts_from_its_start_only() {
    let (fmu, _dir) = load("gust");
    let calm = scenarios::run(&fmu, &case('b').scenario).unwrap();
    let gusty = scenarios::run(&fmu, &case('d').scenario).unwrap();
    let (w0, w1) = (calm.column("w").unwrap(), gusty.column("w").unwrap());
    for (n, t) in gusty.time.iter().enumerate() {
        if *t <= digital::GUST_START + 1e-9 {
            assert_eq!(w0[n], w1[n], "t = {t}");
        }
    }
    let during = gusty.time.iter().position(|t| *t >= digital::GUST_START + 0.5 * digital::GUST_DURATION).unwrap();
    assert!((w1[during] - w0[during]).abs() > 0.5, "the downdraft moves w: {} against {}", w1[during], w0[during]);
}

#[test]
fn bryson_designs_meet_the_margins_and_the_digitised_paper_design_does_not() {
    let meets = |spec| {
        let d = digital::analyse(spec).unwrap();
        d.margins.iter().all(|m| m.margins.gain_margin_db.abs() >= 6.0 && m.margins.phase_margin_deg >= 45.0)
    };
    assert!(meets(case('b').design));
    assert!(meets(case('c').design));
    assert!(!meets(case('a').design));
    for letter in ['a', 'b', 'c'] {
        let d = digital::analyse(case(letter).design).unwrap();
        let radius = d.digital.unwrap().spectral_radius();
        assert!(radius < 1.0 && radius > 0.9, "({letter}) spectral radius {radius}");
    }
}

// ---------------------------------------------------------------------------
// The co-simulated system (issue 11 items 6 and 8)
// ---------------------------------------------------------------------------

fn ssp_path() -> PathBuf {
    fmu_path().with_file_name("HelicopterSystem.ssp")
}

#[test]
fn the_package_is_read_as_written() {
    let dir = scratch("ssp_reader");
    let system = main_job::ssp_reader::SspSystem::load(&ssp_path(), &dir).unwrap();
    let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["Turbulence", "Plant", "Controller"]);
    assert_eq!(system.connections.len(), 3 + 13 + 4);
    assert_eq!((system.start_time, system.stop_time, system.step), (0.0, 20.0, 0.01));
    let controller = &system.components[2];
    assert!(controller.fmu.ends_with("resources/HelicopterController.fmu") && controller.fmu.is_file());
    assert!(controller.parameters.contains(&("control_delay".into(), main_job::importer::Scalar::Integer(1))));
    assert!(controller.parameters.contains(&("u_ref".into(), main_job::importer::Scalar::Real(10.0))));
}

/// Split system under the own master against the monolith replay: the same
/// states (the issue asks ~1e-9), trim at t = 0, the controls inside their travel.
#[test]
fn split_system_and_monolith_agree() {
    let (fmu, dir) = load("system");
    let result = main_job::system_run::run(&ssp_path(), &fmu, &dir).unwrap();
    assert_eq!(result.split.time.len(), 2001);
    let (name, worst, t) = result.states.worst();
    assert!(worst <= 1e-9, "{name} differs by {worst:e} at t = {t}");
    assert!(result.passed());
    let plant = result.split.record("Plant").unwrap();
    for column in &plant.columns {
        assert_eq!(column[0], 0.0, "the plant starts at trim");
    }
    let controller = result.split.record("Controller").unwrap();
    for (j, name) in CONTROLS.iter().enumerate() {
        let d = controller.column(name).unwrap();
        assert_eq!(d[0], 0.0, "{name}: nothing commanded before the first sample");
        assert!(d.iter().all(|v| v.abs() <= DELTA_MAX[j]), "{name}");
    }
    // The gusts really reached the plant: the turbulence is not zero.
    let w_gust = result.split.record("Turbulence").unwrap().column("w_gust").unwrap();
    assert!(w_gust.iter().any(|g| g.abs() > 0.5));
    // The monolith got the Controller's design parameters.
    let p = &result.monolith_parameters;
    let has = |n: &str, v: main_job::importer::Scalar| p.iter().any(|(k, x)| k == n && *x == v);
    use main_job::importer::Scalar::{Integer, Real};
    assert!(has("controller_type", Integer(2)) && has("weights", Integer(2)) && has("control_delay", Integer(1)));
    assert!(has("sample_period", Real(0.01)) && has("u_ref", Real(10.0)));
    // The shifted hypotheses are far from the records: the residual check discriminates.
    assert!(result.split_residuals.plant_shifted > 1e-4 && result.split_residuals.controller_shifted > 1e-4);
}

/// Issue 24: the system from a perturbed start. The Plant's initial states
/// (the start values of its state outputs, `initial = "exact"`) set as `.ssv`
/// values would be, the monolith given the same (its state outputs are exact
/// too): the master's split run and the monolith replay have the same 13
/// states at every step, bit for bit, starting at the perturbed state.
#[test]
fn split_system_and_monolith_agree_from_a_perturbed_start() {
    use main_job::importer::Scalar::Real;
    let (fmu, dir) = load("system_perturbed");
    let mut system = main_job::ssp_reader::SspSystem::load(&ssp_path(), &dir.join("unpacked_ssp")).unwrap();
    let x0 = [("u", 2.0), ("w", -1.0), ("theta", 0.05), ("p", 0.02), ("r", -0.01)];
    let plant = system.components.iter_mut().find(|c| c.name == "Plant").unwrap();
    plant.parameters.extend(x0.iter().map(|&(n, v)| (n.to_string(), Real(v))));
    let split = main_job::master::run_system(&system, &dir.join("system_fmus")).unwrap();
    let parameters = main_job::master::monolith_parameters(&split, &["Plant", "Controller"], &fmu.description).unwrap();
    for (name, value) in x0 {
        assert!(parameters.contains(&(name.to_string(), Real(value))), "the monolith starts at {name} = {value} too");
    }
    let gust_names = main_job::system_run::GUSTS;
    let turbulence = split.record("Turbulence").unwrap();
    let gusts: Vec<&[f64]> = gust_names.iter().map(|g| turbulence.column(g).unwrap()).collect();
    let mono = main_job::master::run_monolith(&fmu, &parameters, &gust_names, &gusts, &split.time).unwrap();
    let plant = split.record("Plant").unwrap();
    let names: Vec<&str> = heli_fmu::model::layout::STATES.iter().map(|s| s.name).collect();
    let agreement = main_job::master::compare(plant, &mono, &names, &split.time).unwrap();
    assert_eq!(agreement.first_difference, None, "the split run differs from the monolith");
    for (name, value) in x0 {
        assert_eq!(plant.column(name).unwrap()[0], value, "{name} starts perturbed");
    }
    assert!(plant.column("u").unwrap()[200] != 2.0, "and moves");
}
