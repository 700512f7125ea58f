//! The Dahlquist test equation `der(x) = -k x` (Reference FMUs' `Dahlquist`):
//! Model Exchange, and Co-Simulation by fmukit's forward Euler at 0.1 s.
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

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Dahlquist {
    time: f64,
    x: f64,
    k: f64,
}

impl Model for Dahlquist {
    type Binding = V;
    fn info() -> &'static ModelInfo<V> {
        &INFO
    }
    fn instantiate(_: &Context<'_>) -> ModelResult<Self> {
        Ok(Self::default())
    }
    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        Ok(Value::Real(match v.binding {
            V::X => self.x,
            V::DerX => -self.k * self.x,
            V::K => self.k,
            V::Time => self.time,
        }))
    }
    fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
        let Value::Real(x) = value else { return Err(format!("{} is a Float64", v.name)) };
        match v.binding {
            V::X => self.x = x,
            V::K => self.k = x,
            _ => return Err(format!("{} cannot be set", v.name)),
        }
        Ok(())
    }
    fn time(&self) -> f64 {
        self.time
    }
    fn enter_initialization_mode(&mut self, start: f64, _: Option<f64>) -> ModelResult {
        self.time = start;
        Ok(())
    }
}

impl ModelExchange for Dahlquist {
    fn continuous_states(&mut self, x: &mut [f64]) -> ModelResult {
        x[0] = self.x;
        Ok(())
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult {
        self.x = x[0];
        Ok(())
    }
    fn derivatives(&mut self, dx: &mut [f64]) -> ModelResult {
        dx[0] = -self.k * self.x;
        Ok(())
    }
    fn set_time(&mut self, t: f64) -> ModelResult {
        self.time = t;
        Ok(())
    }
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        Ok(EventUpdate::default())
    }
}

impl FixedStepSolver for Dahlquist {
    const STEP: f64 = 0.1;
}

impl Snapshot for Dahlquist {
    type Saved = Self;
    fn save(&self) -> Self {
        self.clone()
    }
    fn restore(&mut self, saved: &Self) -> ModelResult {
        *self = saved.clone();
        Ok(())
    }
    fn saved_time(saved: &Self) -> f64 {
        saved.time
    }
    fn encode(s: &Self, w: &mut Writer) {
        w.f64s(&[s.time, s.x, s.k])
    }
    fn decode(r: &mut Reader<'_>) -> ModelResult<Self> {
        Ok(Self { time: r.f64()?, x: r.f64()?, k: r.f64()? })
    }
}

fmukit::export_fmus!(fmu::<Dahlquist>().model_exchange().co_simulation_by_solver().fmu_states().build());
