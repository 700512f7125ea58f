//! The Dahlquist test equation `der(x) = -k x` (the Reference FMUs' `Dahlquist`):
//! Model Exchange, and Co-Simulation by fmukit's forward Euler with a 0.1 s step.
use fmukit::prelude::*;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    X,
    DerX,
    K,
}

static INFO: ModelInfo<V> = ModelInfo::new("Dahlquist", "This model implements the Dahlquist test equation", |t| {
    t.time(V::Time);
    t.state_output("x", 1.0, V::X).with_description("the only state");
    t.derivative(1, "der(x)", V::DerX);
    t.parameter("k", ValueType::Real, Start::Real(1.0), V::K);
})
.with_default_experiment(0.0, 10.0, 0.1);

#[derive(Clone, Debug, Default)]
pub struct Dahlquist {
    x: f64,
    k: f64,
}

impl Model for Dahlquist {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;
    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        Ok(Value::Real(match v.binding {
            V::X => self.x,
            V::DerX => -self.k * self.x,
            V::K => self.k,
            V::Time => unreachable!("fmukit answers the time"),
        }))
    }
    fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
        match (v.binding, value) {
            (V::X, Value::Real(x)) => self.x = x,
            (V::K, Value::Real(k)) => self.k = k,
            _ => return Err(format!("{} cannot be set", v.name)),
        }
        Ok(())
    }
}

impl ModelExchange for Dahlquist {}

fmukit::snapshot_fields!(Dahlquist { x, k });

fmukit::export_fmus!(fmu::<Dahlquist>().model_exchange().co_simulation_by_solver(0.1).fmu_states().build());
