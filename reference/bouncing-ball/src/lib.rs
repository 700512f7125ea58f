//! The bouncing ball (the Reference FMUs' `BouncingBall`): a ball dropped from
//! `h = 1` m falls under gravity,
//!
//! ```text
//! der(h) = v,    der(v) = g,
//! ```
//!
//! and bounces where it reaches the ground: the event indicator `z = h`
//! crosses zero (a state event) and the event update reflects the velocity,
//! `v := -e·v`, putting the ball just above the ground (`h := f64::MIN_POSITIVE`,
//! so that `z > 0` again and the crossing is not found twice). Once a bounce
//! leaves less than `v_min`, the ball stops: `v := 0` and `g := 0`.
//!
//! Near the ground the indicator has a hysteresis: a ball at
//! `-1e-10 < h <= 0` that already moves up reports `z = -1e-10`, so that an
//! integrator's small overshoot below zero on the way up is no new crossing.
//!
//! Model Exchange, Co-Simulation by fmukit's forward Euler with internal
//! steps of 1 ms and the event handled inside the step (as the Reference FMU
//! steps, [`fmukit::solver`]), FMU states. As in the Reference FMU, the event
//! update sets the parameter `g` to 0 when the ball comes to rest: reading
//! `g` afterwards shows 0, and only a reset brings back its start value.
//!
//! Where this port differs from v0.0.39 (no reference case exercises it):
//! values are set only when FMI allows it (FMI 2.0.5 §2.2.7, FMI 3.0.2
//! §2.4.7.4: `h`, `v`, `g` before the end of initialization, the tunable `e`
//! also in Event Mode and between steps; upstream also takes `h` and `v` in
//! Continuous-Time and Event Mode, and `g` at any time in Co-Simulation); no
//! intermediate update (fmukit has none: `providesIntermediateUpdate` is
//! false); the units are the variables' own (no `Position`, `Velocity`,
//! `Acceleration` types), and the FMI 2.0 unit `m` lists the display unit
//! `ft` too (one unit table serves both editions).
use fmukit::prelude::*;
use fmukit::{BaseUnit, DisplayUnit};

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    H,
    DerH,
    V,
    DerV,
    G,
    E,
    VMin,
}

/// Below this speed after a bounce the ball stops (m/s).
const V_MIN: f64 = 0.1;
/// The event indicator of a ball just below the ground on its way up.
const EVENT_EPSILON: f64 = 1e-10;

static UNITS: [Unit; 3] = [
    Unit {
        name: "m",
        base: BaseUnit { m: 1, ..BaseUnit::ONE },
        display_units: &[DisplayUnit { name: "ft", factor: 3.280839895, offset: 0.0 }],
    },
    Unit::simple("m/s", 1, -1, 0, 1.0),
    Unit::simple("m/s2", 1, -2, 0, 1.0),
];

static INFO: ModelInfo<V> = ModelInfo::new(
    "BouncingBall",
    "This model calculates the trajectory, over time, of a ball dropped from a height of 1 m",
    |t| {
        t.time(V::Time);
        t.state_output("h", 1.0, V::H)
            .with_unit("m")
            .with_display_unit(None)
            .with_reinit()
            .as_event_indicator()
            .with_alias("h_ft", "Position in feet", Some("ft"))
            .with_description("Position of the ball");
        t.derivative(1, "der(h)", V::DerH).with_unit("m/s").with_description("Derivative of h");
        t.state_output("v", 0.0, V::V).with_unit("m/s").with_reinit().with_description("Velocity of the ball");
        t.derivative(3, "der(v)", V::DerV).with_unit("m/s2").with_description("Derivative of v");
        t.parameter("g", ValueType::Real, Start::Real(-9.81), V::G)
            .with_unit("m/s2")
            .with_description("Gravity acting on the ball");
        t.tunable_parameter("e", ValueType::Real, Start::Real(0.7), V::E)
            .with_min(0.5)
            .with_max(1.0)
            .with_description("Coefficient of restitution");
        t.constant("v_min", ValueType::Real, Start::Real(V_MIN), V::VMin)
            .with_unit("m/s")
            .with_description("Velocity below which the ball stops bouncing");
    },
)
.with_units(&UNITS)
.with_default_experiment(0.0, 3.0, 0.01);

#[derive(Clone, Debug, Default)]
pub struct BouncingBall {
    h: f64,
    v: f64,
    g: f64,
    e: f64,
}

impl Model for BouncingBall {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;
    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        Ok(Value::Real(match v.binding {
            V::H => self.h,
            V::DerH | V::V => self.v,
            V::DerV | V::G => self.g,
            V::E => self.e,
            V::VMin => V_MIN,
            V::Time => unreachable!("fmukit answers the time"),
        }))
    }
    fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
        match (v.binding, value) {
            (V::H, Value::Real(h)) => self.h = h,
            (V::V, Value::Real(v)) => self.v = v,
            (V::G, Value::Real(g)) => self.g = g,
            (V::E, Value::Real(e)) => self.e = e,
            // The constant's start value, applied at instantiation: V_MIN itself.
            (V::VMin, Value::Real(v_min)) if v_min == V_MIN => {}
            _ => return Err(format!("{} cannot be set", v.name)),
        }
        Ok(())
    }
}

impl ModelExchange for BouncingBall {
    fn event_indicators(&mut self, z: &mut [f64]) -> ModelResult {
        let rising_below_ground = self.h > -EVENT_EPSILON && self.h <= 0.0 && self.v > 0.0;
        z[0] = if rising_below_ground { -EVENT_EPSILON } else { self.h };
        Ok(())
    }

    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        let bounce = self.h <= 0.0 && self.v < 0.0;
        if bounce {
            self.h = f64::MIN_POSITIVE;
            self.v = -self.v * self.e;
            if self.v < V_MIN {
                self.v = 0.0;
                self.g = 0.0;
            }
        }
        Ok(EventUpdate { states_changed: bounce, ..EventUpdate::default() })
    }
}

fmukit::snapshot_fields!(BouncingBall { h, v, g, e });

fmukit::export_fmus!(fmu::<BouncingBall>().model_exchange().co_simulation_by_solver(1e-3).fmu_states().build());
