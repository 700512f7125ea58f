//! `Turbulence.fmu`: the Dryden generator of [`crate::turbulence`] behind the
//! FMI layer. No inputs; the gusts are outputs, exact at any step size.

use super::staged::StagedModel;
use crate::description::{Binding, ModelInfo, Variable};
use crate::turbulence::snapshot::{read, read_parameters, write, write_parameters};
use crate::turbulence::{Turbulence, TurbulenceParameters, TurbulenceSnapshot};
use fmukit::codec::{Reader, Writer};
use fmukit::{ModelResult, Value};

/// A running `Turbulence.fmu`.
#[derive(Debug, Clone)]
pub struct TurbulenceModel {
    generator: Turbulence,
}

/// A saved `Turbulence.fmu`: its parameters and, once running, the generator's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SavedTurbulence {
    pub parameters: TurbulenceParameters,
    pub start_time: f64,
    pub running: Option<TurbulenceSnapshot>,
}

fn unknown(variable: &Variable) -> String {
    format!("internal error: {} has no binding in Turbulence.fmu", variable.name)
}

impl StagedModel for TurbulenceModel {
    type Parameters = TurbulenceParameters;
    type Inputs = ();
    type Saved = SavedTurbulence;

    const INFO: &'static ModelInfo = &crate::description::turbulence::INFO;

    fn defaults() -> (TurbulenceParameters, ()) {
        (TurbulenceParameters::default(), ())
    }

    fn store_parameter(p: &mut TurbulenceParameters, variable: &Variable, value: Value) -> ModelResult {
        match (variable.binding, value) {
            (Binding::Altitude, Value::Real(v)) => p.altitude = v,
            (Binding::Airspeed, Value::Real(v)) => {
                if v <= 0.0 {
                    return Err(format!("airspeed = {v} ft/s must be > 0 (Taylor's frozen turbulence needs motion)"));
                }
                p.airspeed = v
            }
            (Binding::Wind20ft, Value::Real(v)) => p.wind_20ft = v,
            (Binding::SamplePeriod, Value::Real(v)) => p.sample_period = v,
            (Binding::TurbulenceSeed, Value::Integer(v)) => p.seed = v,
            _ => return Err(unknown(variable)),
        }
        // The ranges of altitude, wind_20ft and sample_period are the table's
        // min/max (checked by the FMI layer); the rest, together, at start.
        Ok(())
    }

    fn store_input(_: &mut (), variable: &Variable, _: Value) -> ModelResult {
        Err(unknown(variable))
    }

    fn load(p: &TurbulenceParameters, _: &(), variable: &Variable) -> ModelResult<Value<'static>> {
        Ok(match variable.binding {
            Binding::Altitude => Value::Real(p.altitude),
            Binding::Airspeed => Value::Real(p.airspeed),
            Binding::Wind20ft => Value::Real(p.wind_20ft),
            Binding::SamplePeriod => Value::Real(p.sample_period),
            Binding::TurbulenceSeed => Value::Integer(p.seed),
            _ => return Err(unknown(variable)),
        })
    }

    fn start(p: &TurbulenceParameters, _: &(), start_time: f64) -> ModelResult<Self> {
        Ok(TurbulenceModel { generator: Turbulence::new(*p, start_time).map_err(|e| e.to_string())? })
    }

    fn summary(p: &TurbulenceParameters) -> String {
        let s = p.scales();
        format!(
            "Dryden at {} ft, {} ft/s, W20 = {} ft/s: sigma = {:.3} {:.3} {:.3} ft/s, L = {:.1} {:.1} {:.1} ft",
            p.altitude,
            p.airspeed,
            p.wind_20ft,
            s.sigma[0],
            s.sigma[1],
            s.sigma[2],
            s.length[0],
            s.length[1],
            s.length[2]
        )
    }

    fn set_inputs(&mut self, _: &()) -> ModelResult {
        Ok(())
    }

    fn read(&mut self, variable: &Variable) -> ModelResult<Value<'static>> {
        let scales = self.generator.scales();
        Ok(Value::Real(match variable.binding {
            Binding::Gust(k) => self.generator.gusts()[k],
            Binding::TurbulenceSigma(k) => scales.sigma[k],
            Binding::TurbulenceLength(k) => scales.length[k],
            _ => return Err(unknown(variable)),
        }))
    }

    fn time(&self) -> f64 {
        self.generator.time()
    }

    fn step_to(&mut self, end: f64) -> ModelResult {
        self.generator.step_to(end).map_err(|e| e.to_string())
    }

    /// No inputs: nothing to differentiate by.
    fn partial(&self, _: &Variable, _: &Variable) -> f64 {
        0.0
    }

    fn save(&self) -> SavedTurbulence {
        let snapshot = self.generator.snapshot();
        SavedTurbulence { parameters: snapshot.parameters, start_time: snapshot.origin, running: Some(snapshot) }
    }

    fn save_unstarted(p: &TurbulenceParameters, _: &(), start_time: f64) -> SavedTurbulence {
        SavedTurbulence { parameters: *p, start_time, running: None }
    }

    fn saved_settings(saved: &SavedTurbulence) -> (TurbulenceParameters, ()) {
        (saved.parameters, ())
    }

    fn saved_start_time(saved: &SavedTurbulence) -> f64 {
        saved.start_time
    }

    fn restore(_: Option<&Self>, saved: &SavedTurbulence) -> ModelResult<Self> {
        let snapshot = saved.running.ok_or("the saved state has no running generator")?;
        Ok(TurbulenceModel { generator: Turbulence::from_snapshot(&snapshot).map_err(|e| e.to_string())? })
    }

    fn encode(saved: &SavedTurbulence, w: &mut Writer) {
        write_parameters(w, &saved.parameters);
        w.f64(saved.start_time);
        w.bool(saved.running.is_some());
        if let Some(snapshot) = &saved.running {
            write(w, snapshot);
        }
    }

    fn decode(r: &mut Reader<'_>) -> ModelResult<SavedTurbulence> {
        let failed = |e: crate::codec::DecodeError| e.to_string();
        let parameters = read_parameters(r).map_err(failed)?;
        let start_time = r.f64().map_err(failed)?;
        let running = if r.bool("running").map_err(failed)? { Some(read(r).map_err(failed)?) } else { None };
        // Before initialization the FMU holds values it accepted one by one
        // and checks their combination at start; a running state, all of it.
        let checked = if running.is_some() { parameters.validate() } else { parameters.validate_each() };
        checked.map_err(|e| format!("serialized state holds an invalid parameter: {e}"))?;
        r.finish().map_err(failed)?;
        if !start_time.is_finite() || running.is_some_and(|s| s.parameters != parameters || s.origin != start_time) {
            return Err("serialized state is inconsistent: its parameters or start time disagree".into());
        }
        Ok(SavedTurbulence { parameters, start_time, running })
    }
}
