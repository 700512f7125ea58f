//! The Reference FMUs' `StateSpace` (FMI 3.0 only): the linear time-invariant system
//!
//! ```text
//! der(x) = A x + B u        A: n × n,  B: n × m
//!      y = C x + D u        C: r × n,  D: r × m
//! ```
//!
//! with `m` inputs, `n` states and `r` outputs set by structural parameters
//! (UInt64, 0 … 5, tunable: in Configuration and Reconfiguration Mode), every
//! matrix and vector an array whose dimensions are those parameters, and the
//! continuous states one array `x`. Model Exchange, Co-Simulation by fmukit's
//! forward Euler, FMU states (upstream's `providesIntermediateUpdate` and
//! `canReturnEarlyAfterIntermediateUpdate` are false here: fmukit offers no
//! intermediate update).
//!
//! Each sum is formed as upstream forms it — from 0, the `A x` (or `C x`)
//! terms by ascending column, then the `B u` (or `D u`) terms — so that the
//! results are the same bits.
//!
//! What upstream v0.0.39 does and this port reproduces, because the reference
//! cases exercise it (`reference/data/README.md`):
//! - **`x0` has no effect**: the states start at 0 whatever `x0` says (upstream
//!   sets `x = x0` and then `x = 0`; nothing else reads `x0`). It looks like a
//!   bug upstream; the `start` cases set `x0` and show `x = 0` at t = 0.
//! - **Co-Simulation steps internally by 1e-3 s** (upstream's `config.h`), not
//!   by the `fixedInternalStepSize="1"` its modelDescription.xml declares; this
//!   port declares the 0.001 it uses.
//!
//! What it does not reproduce, because no case exercises it: with `m`, `n`, `r`
//! unequal, upstream bounds `B u` by `r` columns instead of `m` and reads `B`
//! back as `m × n` where it writes `n × m`. Here `B` is `n × m` everywhere, as
//! the description declares; every reference case has `m = n = r`, where the
//! two agree.
use fmukit::prelude::*;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    M,
    N,
    R,
    A,
    B,
    C,
    D,
    X0,
    U,
    Y,
    X,
    DerX,
}

/// The largest `m`, `n`, `r` (upstream's `M_MAX`, `N_MAX`, `R_MAX`).
const MAX: usize = 5;
const M: Dimension = Dimension::Parameter(1);
const N: Dimension = Dimension::Parameter(2);
const R: Dimension = Dimension::Parameter(3);
/// The 3 × 3 identity, row-major: the matrices' start.
const IDENTITY: [Start; 9] = {
    let (one, zero) = (Start::Real(1.0), Start::Real(0.0));
    [one, zero, zero, zero, one, zero, zero, zero, one]
};

fn build(t: &mut Table<V>) {
    use ValueType::{Real, UInt64};
    t.time(V::Time);
    for (name, description, binding) in
        [("m", "Number of inputs", V::M), ("n", "Number of states", V::N), ("r", "Number of outputs", V::R)]
    {
        t.structural_parameter(name, UInt64, Start::UInt64(3), binding)
            .with_min(0.0)
            .with_max(MAX as f64)
            .with_description(description);
    }
    for (name, dimensions, binding) in
        [("A", [N, N], V::A), ("B", [N, M], V::B), ("C", [R, N], V::C), ("D", [R, M], V::D)]
    {
        t.tunable_parameter(name, Real, Start::Real(0.0), binding)
            .with_dimensions(&dimensions, &IDENTITY)
            .with_description(format!("Matrix coefficient {name}"));
    }
    t.tunable_parameter("x0", Real, Start::Real(0.0), V::X0)
        .with_dimensions(&[N], &[Start::Real(0.0)])
        .with_description("Initial state vector (no effect, as upstream)");
    t.typed_input("u", Real, Variability::Continuous, Start::Real(0.0), V::U)
        .with_dimensions(&[M], &[Start::Real(1.0), Start::Real(2.0), Start::Real(3.0)])
        .with_description("Input vector");
    t.typed_output("y", Real, Variability::Continuous, V::Y)
        .with_dimensions(&[R], &[])
        .with_description("Output vector");
    let local_state = (Causality::Local, Variability::Continuous, Some(Initial::Calculated));
    t.push("x", local_state, Real, V::X).with_dimensions(&[N], &[]).with_description("State vector");
    t.derivative(11, "der(x)", V::DerX).with_dimensions(&[N], &[]).with_description("Derivative of the state vector");
}

/// As upstream: `y` and `der(x)` depend on every known; the initial unknowns are `y`, `x` and `der(x)`.
fn structure(_: &[Variable<V>], v: &Variable<V>) -> Structure {
    let all = || Some(Dependencies::All);
    Structure {
        output: (v.binding == V::Y).then_some(Dependencies::All),
        derivative: (v.binding == V::DerX).then_some(Dependencies::All),
        initial: if matches!(v.binding, V::Y | V::X | V::DerX) { all() } else { None },
    }
}

static INFO: ModelInfo<V> =
    ModelInfo::new("StateSpace", "This model implements a linear time-invariant (LTI) system", build)
        .with_structure(structure)
        // Upstream declares no stepSize; the reference cases sample every 0.1 s.
        .with_default_experiment(0.0, 10.0, 0.1);

type Matrix = [[f64; MAX]; MAX];

const fn identity() -> Matrix {
    let mut matrix = [[0.0; MAX]; MAX];
    let mut i = 0;
    while i < MAX {
        matrix[i][i] = 1.0;
        i += 1;
    }
    matrix
}

/// The model in upstream's storage: every matrix `MAX × MAX`, so that a
/// change of `m`, `n`, `r` keeps each element at its row and column.
#[derive(Clone, Debug)]
pub struct StateSpace {
    m: u64,
    n: u64,
    r: u64,
    a: Matrix,
    b: Matrix,
    c: Matrix,
    d: Matrix,
    x0: [f64; MAX],
    u: [f64; MAX],
    x: [f64; MAX],
}

/// Upstream's start values, for every element (the table's apply to the first `m`, `n`, `r`).
impl Default for StateSpace {
    fn default() -> Self {
        StateSpace {
            m: 3,
            n: 3,
            r: 3,
            a: identity(),
            b: identity(),
            c: identity(),
            d: identity(),
            x0: [0.0; MAX],
            u: [1.0, 2.0, 3.0, 4.0, 5.0],
            x: [0.0; MAX],
        }
    }
}

impl StateSpace {
    /// `Σ_j<cols rows[i][j]·v[j]` onto `sum`, by ascending `j`.
    fn accumulate(mut sum: f64, rows: &Matrix, i: usize, v: &[f64; MAX], cols: u64) -> f64 {
        for j in 0..(cols as usize).min(MAX) {
            sum += rows[i][j] * v[j];
        }
        sum
    }

    fn derivative(&self, i: usize) -> f64 {
        let ax = Self::accumulate(0.0, &self.a, i, &self.x, self.n);
        Self::accumulate(ax, &self.b, i, &self.u, self.m)
    }

    fn output(&self, i: usize) -> f64 {
        let cx = Self::accumulate(0.0, &self.c, i, &self.x, self.n);
        Self::accumulate(cx, &self.d, i, &self.u, self.m)
    }

    /// Element `k` (row-major) of the matrix or vector behind `binding`: a
    /// matrix by its rows of the declared number of columns, a vector as one row.
    fn element(&mut self, binding: V, k: usize) -> ModelResult<&mut f64> {
        let (m, n) = (self.m as usize, self.n as usize);
        let (rows, cols): (&mut [[f64; MAX]], usize) = match binding {
            V::A => (&mut self.a, n),
            V::B => (&mut self.b, m),
            V::C => (&mut self.c, n),
            V::D => (&mut self.d, m),
            V::X0 => (std::slice::from_mut(&mut self.x0), MAX),
            V::U => (std::slice::from_mut(&mut self.u), MAX),
            V::X => (std::slice::from_mut(&mut self.x), MAX),
            _ => return Err(format!("{binding:?} is not stored")),
        };
        let slot = k.checked_div(cols).and_then(|i| rows.get_mut(i)).and_then(|row| row.get_mut(k % cols));
        slot.ok_or_else(|| format!("{binding:?} has no element {k}"))
    }
}

impl Model for StateSpace {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;

    fn get(&mut self, v: &Variable<V>, k: usize) -> ModelResult<Value<'_>> {
        Ok(match v.binding {
            V::M => Value::UInt64(self.m),
            V::N => Value::UInt64(self.n),
            V::R => Value::UInt64(self.r),
            V::Y if k < (self.r as usize).min(MAX) => Value::Real(self.output(k)),
            V::DerX if k < (self.n as usize).min(MAX) => Value::Real(self.derivative(k)),
            V::Y | V::DerX | V::Time => return Err(format!("{} has no element {k} here", v.name)),
            other => Value::Real(*self.element(other, k)?),
        })
    }

    fn set(&mut self, v: &Variable<V>, k: usize, value: Value<'_>) -> ModelResult {
        match (v.binding, value) {
            (V::M, Value::UInt64(m)) => self.m = m,
            (V::N, Value::UInt64(n)) => self.n = n,
            (V::R, Value::UInt64(r)) => self.r = r,
            (V::A | V::B | V::C | V::D | V::X0 | V::U | V::X, Value::Real(x)) => *self.element(v.binding, k)? = x,
            _ => return Err(format!("{} cannot be set to {value:?}", v.name)),
        }
        Ok(())
    }
}

impl ModelExchange for StateSpace {}

fmukit::snapshot_fields!(StateSpace { m, n, r, a, b, c, d, x0, u, x });

fmukit::export_fmus!(fmu::<StateSpace>()
    .model_exchange()
    .co_simulation_by_solver(1e-3)
    .fmu_states()
    .only_fmi3()
    .build());
