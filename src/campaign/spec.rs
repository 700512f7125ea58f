//! The campaign spec (`SPEC.toml`): which system, which scenario, which
//! distributions, how many runs, which master seed. Parsed and checked in full
//! before any run starts, so that a bad spec fails with a message that names
//! the bad key, not after a thousand runs.

use heli_fmu::model::scales;
use heli_fmu::model::table3::{IN_NO_EQUATION, NAMES};
use toml::{Table, Value};

/// One scale's distribution (factors on the Table 3 value; 1 = the paper's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distribution {
    Fixed(f64),
    Uniform {
        low: f64,
        high: f64,
    },
    /// Drawn values below 0 are clipped to 0 (a scale is >= 0).
    Normal {
        mean: f64,
        sigma: f64,
    },
}

/// Where a seed comes from: the same for every run, or drawn per run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Seed {
    Fixed(i32),
    PerRun,
}

/// A 1-cosine discrete gust (MIL-F-8785C): `amplitude/2 (1 − cos(2π (t − start)/length))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gust {
    /// 0, 1, 2: u, v, w (body axes).
    pub axis: usize,
    pub amplitude: f64,
    pub start: f64,
    pub length: f64,
}

/// Dryden turbulence from `Turbulence.fmu`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turbulence {
    pub wind_20ft: f64,
    pub airspeed: f64,
    pub altitude: f64,
}

/// What is flown in every run.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub flight_condition: String,
    pub model_variant: String,
    /// `continuous` or `digital`.
    pub controller: String,
    /// `custom` or `bryson`.
    pub weights: String,
    pub sample_period: f64,
    pub control_delay: i32,
    pub stop_time: f64,
    pub step: f64,
    /// Metrics (RMS, saturation) are taken for t >= transient.
    pub transient: f64,
    /// A state beyond this magnitude (its own unit) makes a run unstable.
    pub state_bound: f64,
    /// Settling: |u − u_ref| within `settle_band` · max(|u_ref|, 1).
    pub settle_band: f64,
    /// The typical sensor noise (`noise::TYPICAL_SENSOR_NOISE`) on or off.
    pub noise: bool,
    /// `(name, value)` of the reference inputs (`u_ref`, …).
    pub commands: Vec<(String, f64)>,
    pub gust: Option<Gust>,
    pub turbulence: Option<Turbulence>,
}

/// The whole spec.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// `monolith` (Helicopter.fmu) or `split` (HelicopterPlant.fmu and
    /// HelicopterController.fmu); plus Turbulence.fmu for turbulence.
    pub system: String,
    pub runs: u64,
    pub master_seed: u64,
    pub scenario: Scenario,
    /// One entry per varied quantity: `(position in Table 3, distribution)`.
    pub scales: Vec<(usize, Distribution)>,
    pub noise_seed: Seed,
    pub turbulence_seed: Seed,
}

/// The reference inputs a spec may command (`u_ref`, …, `theta_ref`).
pub fn command_names() -> Vec<&'static str> {
    heli_fmu::model::layout::REFERENCES.iter().map(|r| r.name).collect()
}

fn bad(key: &str, why: impl std::fmt::Display) -> String {
    format!("spec: {key}: {why}")
}

fn number(table: &Table, key: &str, path: &str, default: Option<f64>) -> Result<f64, String> {
    match table.get(key) {
        None => default.ok_or_else(|| bad(&format!("{path}{key}"), "missing")),
        Some(Value::Float(x)) => Ok(*x),
        Some(Value::Integer(i)) => Ok(*i as f64),
        Some(other) => Err(bad(&format!("{path}{key}"), format!("expected a number, got {}", other.type_str()))),
    }
}

fn text(table: &Table, key: &str, path: &str, default: &str, allowed: &[&str]) -> Result<String, String> {
    let value = match table.get(key) {
        None => default.to_string(),
        Some(Value::String(s)) => s.clone(),
        Some(other) => {
            return Err(bad(&format!("{path}{key}"), format!("expected a string, got {}", other.type_str())))
        }
    };
    if !allowed.contains(&value.as_str()) {
        return Err(bad(&format!("{path}{key}"), format!("'{value}' is not one of {}", allowed.join(", "))));
    }
    Ok(value)
}

fn sub_table<'a>(table: &'a Table, key: &str) -> Result<Option<&'a Table>, String> {
    match table.get(key) {
        None => Ok(None),
        Some(Value::Table(t)) => Ok(Some(t)),
        Some(other) => Err(bad(key, format!("expected a table, got {}", other.type_str()))),
    }
}

fn only_keys(table: &Table, path: &str, allowed: &[&str]) -> Result<(), String> {
    for key in table.keys() {
        if !allowed.contains(&key.as_str()) {
            return Err(bad(&format!("{path}{key}"), format!("unknown key (known: {})", allowed.join(", "))));
        }
    }
    Ok(())
}

fn positive(value: f64, key: &str) -> Result<f64, String> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(bad(key, format!("{value} must be finite and > 0")))
    }
}

fn seed(table: Option<&Table>, key: &str) -> Result<Seed, String> {
    match table.and_then(|t| t.get(key)) {
        None => Ok(Seed::PerRun),
        Some(Value::String(s)) if s == "per_run" => Ok(Seed::PerRun),
        Some(Value::Integer(i)) => {
            i32::try_from(*i).map(Seed::Fixed).map_err(|_| bad(&format!("seeds.{key}"), "out of the i32 range"))
        }
        Some(_) => Err(bad(&format!("seeds.{key}"), "expected an integer or \"per_run\"")),
    }
}

/// `{ uniform = [low, high] }`, `{ normal = [mean, sigma] }` or `{ fixed = x }`.
fn distribution(value: &Value, key: &str) -> Result<Distribution, String> {
    let table = value
        .as_table()
        .ok_or_else(|| bad(key, "expected { uniform = [lo, hi] }, { normal = [mean, sigma] } or { fixed = x }"))?;
    if table.len() != 1 {
        return Err(bad(key, "give exactly one of uniform, normal, fixed"));
    }
    let (kind, parameters) = table.iter().next().expect("one entry");
    let pair = |v: &Value| -> Result<(f64, f64), String> {
        let items = v.as_array().filter(|a| a.len() == 2).ok_or_else(|| bad(key, format!("{kind} takes [a, b]")))?;
        let get = |i: usize| {
            items[i]
                .as_float()
                .or_else(|| items[i].as_integer().map(|n| n as f64))
                .ok_or_else(|| bad(key, "not a number"))
        };
        Ok((get(0)?, get(1)?))
    };
    let d = match kind.as_str() {
        "uniform" => {
            let (low, high) = pair(parameters)?;
            if !(low.is_finite() && high.is_finite() && 0.0 <= low && low <= high) {
                return Err(bad(key, format!("uniform [{low}, {high}] needs 0 <= low <= high")));
            }
            Distribution::Uniform { low, high }
        }
        "normal" => {
            let (mean, sigma) = pair(parameters)?;
            if !(mean.is_finite() && sigma.is_finite() && sigma >= 0.0) {
                return Err(bad(key, format!("normal [{mean}, {sigma}]: sigma must be finite and >= 0")));
            }
            Distribution::Normal { mean, sigma }
        }
        "fixed" => {
            let x = parameters.as_float().or_else(|| parameters.as_integer().map(|n| n as f64));
            match x {
                Some(x) if x.is_finite() && x >= 0.0 => Distribution::Fixed(x),
                _ => return Err(bad(key, "fixed takes a number >= 0")),
            }
        }
        other => return Err(bad(key, format!("unknown distribution '{other}' (uniform, normal, fixed)"))),
    };
    Ok(d)
}

/// The Table 3 position of a derivative named in `[scales]`, with a message
/// that says why a name is refused.
fn derivative(name: &str) -> Result<usize, String> {
    if IN_NO_EQUATION.contains(&name) {
        return Err(bad(&format!("scales.{name}"), "enters no equation of the model, so it has no scale"));
    }
    scales::index_of(name).ok_or_else(|| {
        bad(&format!("scales.{name}"), format!("unknown derivative (Table 3 names: {})", NAMES.join(", ")))
    })
}

impl Spec {
    pub fn parse(text: &str) -> Result<Spec, String> {
        let root: Table = text.parse().map_err(|e: toml::de::Error| format!("spec: not valid TOML: {e}"))?;
        only_keys(&root, "", &["system", "runs", "master_seed", "scenario", "scales", "seeds"])?;
        let system = text_or(&root, "system", "monolith", &["monolith", "split"])?;
        let runs = match root.get("runs") {
            Some(Value::Integer(n)) if *n > 0 => *n as u64,
            Some(Value::Integer(n)) => return Err(bad("runs", format!("{n}: a campaign needs at least one run"))),
            Some(_) => return Err(bad("runs", "expected a positive integer")),
            None => return Err(bad("runs", "missing")),
        };
        let master_seed = match root.get("master_seed") {
            Some(Value::Integer(n)) if *n >= 0 => *n as u64,
            Some(_) => return Err(bad("master_seed", "expected an integer >= 0")),
            None => return Err(bad("master_seed", "missing")),
        };
        let empty = Table::new();
        let s = sub_table(&root, "scenario")?.unwrap_or(&empty);
        let scenario = scenario(s)?;
        let seeds = sub_table(&root, "seeds")?;
        if let Some(t) = seeds {
            only_keys(t, "seeds.", &["noise", "turbulence"])?;
        }
        let mut scales = Vec::new();
        if let Some(t) = sub_table(&root, "scales")? {
            // "*": every derivative not named on its own line.
            let every = t.get("*").map(|v| distribution(v, "scales.*")).transpose()?;
            let mut named = Vec::new();
            for (name, value) in t.iter().filter(|(name, _)| name.as_str() != "*") {
                named.push((derivative(name)?, distribution(value, &format!("scales.{name}"))?));
            }
            for (k, _) in scales::scaled_quantities() {
                if let Some(&(_, d)) = named.iter().find(|(n, _)| *n == k) {
                    scales.push((k, d));
                } else if let Some(d) = every {
                    scales.push((k, d));
                }
            }
        }
        if system == "split" && (scenario.controller != "digital" || scenario.control_delay != 1) {
            return Err(bad(
                "system",
                "the split system's HelicopterController.fmu is digital with one sample of delay: \
                 set scenario.controller = \"digital\" and scenario.control_delay = 1",
            ));
        }
        Ok(Spec {
            system,
            runs,
            master_seed,
            scenario,
            scales,
            noise_seed: seed(seeds, "noise")?,
            turbulence_seed: seed(seeds, "turbulence")?,
        })
    }
}

fn text_or(table: &Table, key: &str, default: &str, allowed: &[&str]) -> Result<String, String> {
    text(table, key, "", default, allowed)
}

fn scenario(s: &Table) -> Result<Scenario, String> {
    const P: &str = "scenario.";
    only_keys(
        s,
        P,
        &[
            "flight_condition",
            "model_variant",
            "controller",
            "weights",
            "sample_period",
            "control_delay",
            "stop_time",
            "step",
            "transient",
            "state_bound",
            "settle_band",
            "noise",
            "commands",
            "gust",
            "turbulence",
        ],
    )?;
    let step = positive(number(s, "step", P, Some(0.01))?, "scenario.step")?;
    let stop_time = positive(number(s, "stop_time", P, Some(20.0))?, "scenario.stop_time")?;
    if stop_time / step > 1e8 {
        return Err(bad("scenario.stop_time", "more than 1e8 steps per run"));
    }
    let transient = number(s, "transient", P, Some(5.0))?;
    if !(0.0..stop_time).contains(&transient) {
        return Err(bad("scenario.transient", format!("{transient} must be in [0, stop_time)")));
    }
    let control_delay = match number(s, "control_delay", P, Some(1.0))? {
        d if d == 0.0 || d == 1.0 => d as i32,
        d => return Err(bad("scenario.control_delay", format!("{d} must be 0 or 1"))),
    };
    let noise = match s.get("noise") {
        None => true,
        Some(Value::Boolean(b)) => *b,
        Some(_) => return Err(bad("scenario.noise", "expected true or false")),
    };
    let mut commands = Vec::new();
    if let Some(c) = sub_table(s, "commands")? {
        only_keys(c, "scenario.commands.", &command_names())?;
        for name in command_names() {
            if c.contains_key(name) {
                commands.push((name.to_string(), number(c, name, "scenario.commands.", None)?));
            }
        }
    }
    let gust = match sub_table(s, "gust")? {
        None => None,
        Some(g) => {
            only_keys(g, "scenario.gust.", &["axis", "amplitude", "start", "length"])?;
            let axis = text(g, "axis", "scenario.gust.", "w", &["u", "v", "w"])?;
            Some(Gust {
                axis: ["u", "v", "w"].iter().position(|a| *a == axis).expect("checked"),
                amplitude: number(g, "amplitude", "scenario.gust.", Some(10.0))?,
                start: number(g, "start", "scenario.gust.", Some(5.0))?,
                length: positive(number(g, "length", "scenario.gust.", Some(2.0))?, "scenario.gust.length")?,
            })
        }
    };
    let turbulence = match sub_table(s, "turbulence")? {
        None => None,
        Some(t) => {
            only_keys(t, "scenario.turbulence.", &["wind_20ft", "airspeed", "altitude"])?;
            Some(Turbulence {
                wind_20ft: number(t, "wind_20ft", "scenario.turbulence.", Some(30.0))?,
                airspeed: number(t, "airspeed", "scenario.turbulence.", Some(49.2))?,
                altitude: number(t, "altitude", "scenario.turbulence.", Some(100.0))?,
            })
        }
    };
    Ok(Scenario {
        flight_condition: text(s, "flight_condition", P, "forward", &["axial", "forward"])?,
        model_variant: text(s, "model_variant", P, "paper", &["paper", "physical"])?,
        controller: text(s, "controller", P, "digital", &["continuous", "digital"])?,
        weights: text(s, "weights", P, "bryson", &["custom", "bryson"])?,
        sample_period: positive(number(s, "sample_period", P, Some(0.01))?, "scenario.sample_period")?,
        control_delay,
        stop_time,
        step,
        transient,
        state_bound: positive(number(s, "state_bound", P, Some(1000.0))?, "scenario.state_bound")?,
        settle_band: positive(number(s, "settle_band", P, Some(0.05))?, "scenario.settle_band")?,
        noise,
        commands,
        gust,
        turbulence,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
        runs = 10
        master_seed = 3
        [scenario.commands]
        u_ref = 10
        [scales]
        "*" = { uniform = [0.8, 1.2] }
        Xu = { normal = [1.0, 0.1] }
    "#;

    #[test]
    fn a_good_spec_varies_every_derivative_and_overrides_the_named_one() {
        let spec = Spec::parse(GOOD).unwrap();
        assert_eq!(spec.scales.len(), 44);
        let xu = scales::index_of("Xu").unwrap();
        assert_eq!(
            spec.scales.iter().find(|(k, _)| *k == xu).unwrap().1,
            Distribution::Normal { mean: 1.0, sigma: 0.1 }
        );
        assert_eq!(spec.scenario.commands, vec![("u_ref".to_string(), 10.0)]);
    }

    #[test]
    fn bad_specs_name_what_is_wrong() {
        let cases = [
            ("runs = 0\nmaster_seed = 1", "runs: 0"),
            ("runs = 5\nmaster_seed = 1\n[scales]\nXq = { uniform = [0.9, 1.1] }", "scales.Xq: unknown derivative"),
            ("runs = 5\nmaster_seed = 1\n[scales]\nXu = { normal = [1.0, -0.1] }", "sigma must be finite and >= 0"),
            ("runs = 5\nmaster_seed = 1\n[scales]\nhcg = { fixed = 1 }", "enters no equation"),
            ("runs = 5\nmaster_seed = 1\n[scenario]\nstep = -1", "scenario.step"),
            ("runs = 5\nmaster_seed = 1\nsytem = \"x\"", "sytem: unknown key"),
        ];
        for (text, expected) in cases {
            let error = Spec::parse(text).unwrap_err();
            assert!(error.contains(expected), "{text:?}: {error}");
        }
    }
}
