//! The variable table of `Turbulence.fmu`: Dryden gusts (MIL-F-8785C,
//! low altitude) in body axes, for `HelicopterPlant.fmu` or any vehicle model.

use crate::description::variables::{Causality, DefaultExperiment, Dependencies, Start, Structure, ValueType};
use crate::description::vocabulary::{Binding, ModelInfo, Table, Variable, ARRAY_DESCRIPTIONS, UNITS};
use crate::model::layout::GUSTS;

pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "Turbulence",
    description: "Dryden turbulence (MIL-F-8785C / MIL-HDBK-1797, low altitude): gust velocities in body axes \
                  from altitude, airspeed and the wind at 20 ft, exact for any step size",
    fmi2: true,
    co_simulation: true,
    model_exchange: false,
    sample_clock: None,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 20.0, step_size: 0.01 },
    units: &UNITS,
    array_descriptions: &ARRAY_DESCRIPTIONS,
    build,
    structure,
};

const AXES: [&str; 3] = ["u (longitudinal)", "v (lateral)", "w (vertical)"];

fn build(t: &mut Table) {
    use ValueType::{Integer, Real};
    t.time(Binding::Time);
    t.parameter("altitude", Real, Start::Real(100.0), Binding::Altitude)
        .with_unit("ft")
        .with_min(10.0)
        .with_max(1000.0)
        .with_description("Altitude above ground h (10..1000 ft: the low-altitude model; scale lengths from h)");
    t.parameter("airspeed", Real, Start::Real(49.2), Binding::Airspeed).with_unit("ft/s").with_description(
        "True airspeed V (> 0) at which the vehicle flies through the frozen turbulence; default: the R-50's \
         forward-flight trim speed U0 = 49.2 ft/s (Table 3: Zq)",
    );
    t.parameter("wind_20ft", Real, Start::Real(50.6), Binding::Wind20ft)
        .with_unit("ft/s")
        .with_min(0.0)
        .with_description(
            "Wind speed at 20 ft W20 (>= 0): 25.3 ft/s (15 kt) light, 50.6 ft/s (30 kt) moderate, 75.9 ft/s (45 kt) \
         severe turbulence; sigma_w = 0.1 W20",
        );
    t.parameter("sample_period", Real, Start::Real(0.01), Binding::SamplePeriod)
        .with_unit("s")
        .with_min(1e-6)
        .with_max(1.0)
        .with_description("Period over which each white-noise sample driving the shaping filters is held (1e-6..1 s)");
    t.parameter("seed", Integer, Start::Integer(1), Binding::TurbulenceSeed)
        .with_description("Seed of the white-noise generator (same seed, same gusts)");
    for (k, gust) in GUSTS.iter().enumerate() {
        t.output(gust.name, Binding::Gust(k))
            .with_unit(gust.unit)
            .with_description(format!("Dryden gust velocity along body {} (ft/s)", AXES[k]));
    }
    for (k, axis) in AXES.iter().enumerate() {
        t.calculated(format!("sigma[{}]", k + 1), Binding::TurbulenceSigma(k))
            .with_unit("ft/s")
            .with_description(format!("Turbulence intensity (standard deviation) of the {axis} gust"));
    }
    for (k, axis) in AXES.iter().enumerate() {
        t.calculated(format!("scale_length[{}]", k + 1), Binding::TurbulenceLength(k))
            .with_unit("ft")
            .with_description(format!("Dryden scale length L of the {axis} gust"));
    }
}

fn structure(table: &[Variable], v: &Variable) -> Structure {
    let parameters =
        || table.iter().filter(|k| k.causality == Causality::Parameter).map(|k| k.value_reference).collect();
    match v.causality {
        // No inputs: the gusts depend on the parameters and the time only.
        Causality::Output => Structure {
            output: Some(Dependencies::Only(Vec::new())),
            derivative: None,
            initial: Some(Dependencies::Only(parameters())),
        },
        Causality::CalculatedParameter => {
            Structure { initial: Some(Dependencies::Only(parameters())), ..Structure::default() }
        }
        _ => Structure::default(),
    }
}
