//! The van der Pol oscillator (the Reference FMUs' `VanDerPol`):
//!
//! ```text
//! der(x0) = x1,
//! der(x1) = mu · ((1 − x0²) · x1) − x0,
//! ```
//!
//! from `x0 = 2`, `x1 = 0` with `mu = 1`. Model Exchange, Co-Simulation by
//! fmukit's forward Euler with internal steps of 10 ms, FMU states, and the
//! exact partial derivatives of the Jacobian (`fmi2GetDirectionalDerivative`,
//! `fmi3GetDirectionalDerivative`, `fmi3GetAdjointDerivative`):
//!
//! ```text
//! ∂der(x0)/∂x0 = 0,                  ∂der(x0)/∂x1 = 1,
//! ∂der(x1)/∂x0 = −2 · x0 · x1 · mu − 1,  ∂der(x1)/∂x1 = mu · (1 − x0²),
//! ```
//!
//! and `∂x0/∂x0 = ∂x1/∂x1 = 1` for the outputs, which are the states
//! themselves. Two differences from the Reference FMU v0.0.39, both in
//! derivatives no reference case exercises: it answers 0 for the outputs by
//! their own states (every pair it does not list is 0 there), and it also
//! answers `∂der(x1)/∂mu` in Initialization Mode, which fmukit does not offer
//! (its knowns are inputs and continuous states, FMI 2.0.5 §2.1.9 Getting
//! Partial Derivatives). Its FMI 3.0 Co-Simulation also has an event mode
//! (`hasEventMode`, fmukit's solver offers it to every model; upstream refuses
//! `eventModeUsed`), and `mu` can be set only before initialization ends, as
//! its variability `fixed` says (upstream takes it at any time in Co-Simulation).
use fmukit::prelude::*;
use fmukit::variables::default_structure;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    X0,
    DerX0,
    X1,
    DerX1,
    Mu,
}

static INFO: ModelInfo<V> = ModelInfo::new("VanDerPol", "This model implements the van der Pol oscillator", |t| {
    t.time(V::Time);
    t.state_output("x0", 2.0, V::X0).with_description("the first state");
    t.derivative(1, "der(x0)", V::DerX0);
    t.state_output("x1", 0.0, V::X1).with_description("the second state");
    t.derivative(3, "der(x1)", V::DerX1);
    t.parameter("mu", ValueType::Real, Start::Real(1.0), V::Mu);
})
.with_default_experiment(0.0, 20.0, 0.01)
.with_structure(structure);

/// `ModelStructure`: what each unknown depends on (value references 1 x0, 3 x1, 5 mu).
fn structure(table: &[Variable<V>], v: &Variable<V>) -> Structure {
    let only = |vrs: &[u32]| Some(Dependencies::Only(vrs.to_vec()));
    let mut s = default_structure(table, v);
    match v.binding {
        V::X0 => s.output = only(&[1]),
        V::X1 => s.output = only(&[3]),
        V::DerX0 => (s.derivative, s.initial) = (only(&[3]), only(&[3])),
        V::DerX1 => (s.derivative, s.initial) = (only(&[1, 3]), only(&[1, 3, 5])),
        V::Time | V::Mu => {}
    }
    s
}

#[derive(Clone, Debug, Default)]
pub struct VanDerPol {
    x0: f64,
    x1: f64,
    mu: f64,
}

impl VanDerPol {
    fn der_x1(&self) -> f64 {
        self.mu * ((1.0 - self.x0 * self.x0) * self.x1) - self.x0
    }
}

impl Model for VanDerPol {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;
    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        Ok(Value::Real(match v.binding {
            V::X0 => self.x0,
            V::DerX0 | V::X1 => self.x1,
            V::DerX1 => self.der_x1(),
            V::Mu => self.mu,
            V::Time => unreachable!("fmukit answers the time"),
        }))
    }
    fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
        match (v.binding, value) {
            (V::X0, Value::Real(x)) => self.x0 = x,
            (V::X1, Value::Real(x)) => self.x1 = x,
            (V::Mu, Value::Real(mu)) => self.mu = mu,
            _ => return Err(format!("{} cannot be set", v.name)),
        }
        Ok(())
    }
}

impl ModelExchange for VanDerPol {}

impl Derivatives for VanDerPol {
    fn partial(&mut self, unknown: (&Variable<V>, usize), known: (&Variable<V>, usize), _: bool) -> ModelResult<f64> {
        let (x0, x1, mu) = (self.x0, self.x1, self.mu);
        Ok(match (unknown.0.binding, known.0.binding) {
            (V::DerX0, V::X1) | (V::X0, V::X0) | (V::X1, V::X1) => 1.0,
            (V::DerX1, V::X0) => -2.0 * x0 * x1 * mu - 1.0,
            (V::DerX1, V::X1) => mu * (1.0 - x0 * x0),
            _ => 0.0,
        })
    }
}

fmukit::snapshot_fields!(VanDerPol { x0, x1, mu });

fmukit::export_fmus!(fmu::<VanDerPol>()
    .model_exchange()
    .co_simulation_by_solver(1e-2)
    .derivatives()
    .fmu_states()
    .build());
