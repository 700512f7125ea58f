//! What an FMU offers, as types: one slot per capability, filled by the
//! registration ([`crate::Fmu`]) with the model's implementation (the trait
//! bound is checked by the compiler there) or left [`Off`]. An instance calls
//! through its slots with static dispatch; an `Off` slot answers with the
//! message that the FMU does not offer it (which the state machine's
//! interface checks make unreachable for the interfaces themselves).

use std::marker::PhantomData;

use crate::codec::{Reader, Writer};
use crate::description::CoSimulationAttributes;
use crate::model::{
    CoSimulation, Derivatives, EventUpdate, Interval, Model, ModelExchange, ModelResult, ScheduledExecution, Snapshot,
};
use crate::variables::Variable;

/// A capability the FMU does not offer.
pub struct Off;
/// The model's own implementation of the capability.
pub struct On;
/// Co-Simulation by fmukit's fixed-step solver over the model's Model Exchange.
pub struct Solver;

fn not_offered<T>(what: &str) -> ModelResult<T> {
    Err(format!("this FMU does not offer {what}"))
}

/// How an FMU steps in Co-Simulation.
pub trait CoSimulationSlot<M: Model>: 'static {
    /// `None`: no Co-Simulation.
    const ATTRIBUTES: Option<CoSimulationAttributes>;
    /// fmukit's own stepping state (saved with FMU states).
    type State: Default + Clone + Send + 'static;
    /// At the end of initialization (the solver's start).
    fn initialize(model: &mut M, state: &mut Self::State, start_time: f64, sizes: crate::solver::Sizes) -> ModelResult;
    /// Advances from `current` by `h` (checked: finite, > 0, before the stop
    /// time), stopping early where allowed; the time reached and whether an
    /// event needs handling there.
    fn step(model: &mut M, state: &mut Self::State, current: f64, h: f64, options: StepOptions)
        -> ModelResult<Stepped>;
    /// Where the next step must begin, the instance's time being `time`.
    fn current_time(state: &Self::State, time: f64) -> f64;
    /// Where a step the importer asked from `current` (checked to be the
    /// current time up to rounding) begins. Default: the current time.
    #[inline(always)]
    fn step_start(state: &Self::State, time: f64, current: f64) -> f64 {
        let _ = current;
        Self::current_time(state, time)
    }
    /// FMI 3.0 Event Mode in Co-Simulation: handles what is due now.
    fn update_discrete_states(model: &mut M, state: &mut Self::State) -> ModelResult<EventUpdate>;
    /// FMI 3.0 Reconfiguration Mode ended: structural parameters may have
    /// changed the number of continuous states and event indicators to `sizes`.
    fn reconfigured(_model: &mut M, _state: &mut Self::State, _sizes: crate::solver::Sizes) -> ModelResult {
        Ok(())
    }
    fn encode_state(state: &Self::State, w: &mut Writer);
    fn decode_state(r: &mut Reader<'_>) -> ModelResult<Self::State>;
}

/// How the importer asked to step (FMI 3.0 `fmi3InstantiateCoSimulation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepOptions {
    pub early_return_allowed: bool,
    pub event_mode_used: bool,
    pub edition: crate::Edition,
}

/// What a step reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepped {
    /// The step stopped before its end.
    pub early_return: bool,
    /// An event waits for Event Mode (FMI 3.0 with event mode).
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    /// The time reached.
    pub time: f64,
}

impl<M: Model> CoSimulationSlot<M> for Off {
    const ATTRIBUTES: Option<CoSimulationAttributes> = None;
    type State = ();
    fn initialize(_: &mut M, _: &mut (), _: f64, _: crate::solver::Sizes) -> ModelResult {
        Ok(())
    }
    fn step(_: &mut M, _: &mut (), _: f64, _: f64, _: StepOptions) -> ModelResult<Stepped> {
        not_offered("Co-Simulation")
    }
    fn current_time(_: &(), time: f64) -> f64 {
        time
    }
    fn update_discrete_states(_: &mut M, _: &mut ()) -> ModelResult<EventUpdate> {
        not_offered("Co-Simulation")
    }
    fn encode_state(_: &(), _: &mut Writer) {}
    fn decode_state(_: &mut Reader<'_>) -> ModelResult<()> {
        Ok(())
    }
}

/// Relative tolerance for `currentCommunicationPoint` against the model's
/// time: importers compute communication points as `n·h`.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// Whether `a` and `b` are the same instant up to importer rounding
/// (relative 1e-9 of their mean magnitude): a sample instant within rounding
/// of a step's end belongs to that end, and a step ending within rounding
/// of the stop time ends there.
#[inline]
pub fn same_instant(a: f64, b: f64) -> bool {
    // Against the mean magnitude: symmetric, and cheaper than `max` on the hot path.
    (a - b).abs() <= 1e-9 * 0.5 * (a.abs() + b.abs())
}

impl<M: CoSimulation> CoSimulationSlot<M> for On {
    const ATTRIBUTES: Option<CoSimulationAttributes> = Some(CoSimulationAttributes {
        variable_step_size: true,
        has_event_mode: M::HAS_EVENT_MODE,
        might_return_early: M::MIGHT_RETURN_EARLY,
        fixed_internal_step: None,
    });
    type State = ();
    fn initialize(_: &mut M, _: &mut (), _: f64, _: crate::solver::Sizes) -> ModelResult {
        Ok(())
    }
    #[inline(always)]
    fn step(model: &mut M, _: &mut (), now: f64, h: f64, options: StepOptions) -> ModelResult<Stepped> {
        let end = now + h;
        // Early only when the description says it may be (mightReturnEarlyFromDoStep).
        let sample = if options.early_return_allowed && M::MIGHT_RETURN_EARLY {
            model.next_event_time().filter(|&t| t > now && t < end && !same_instant(t, end))
        } else {
            None
        };
        let reached = sample.unwrap_or(end);
        model.step_to(now, reached)?;
        Ok(Stepped {
            early_return: sample.is_some(),
            event_handling_needed: sample.is_some() && options.event_mode_used,
            terminate_simulation: false,
            time: reached,
        })
    }
    #[inline]
    fn current_time(_: &(), time: f64) -> f64 {
        time
    }
    /// The model steps itself from the importer's communication point, so
    /// that the step ends at `currentCommunicationPoint +
    /// communicationStepSize` exactly, as the importer reckons it (FMI 2.0.5
    /// §4.2.2, FMI 3.0.2 §4.2.1), not at a sum rounded otherwise.
    #[inline(always)]
    fn step_start(_: &(), _: f64, current: f64) -> f64 {
        current
    }
    fn update_discrete_states(model: &mut M, _: &mut ()) -> ModelResult<EventUpdate> {
        model.update_discrete_states()
    }
    fn encode_state(_: &(), _: &mut Writer) {}
    fn decode_state(_: &mut Reader<'_>) -> ModelResult<()> {
        Ok(())
    }
}

/// Model Exchange, offered or not.
pub trait ModelExchangeSlot<M: Model>: 'static {
    const OFFERED: bool;
    fn continuous_states(model: &mut M, out: &mut [f64]) -> ModelResult;
    fn set_continuous_states(model: &mut M, x: &[f64]) -> ModelResult;
    fn derivatives(model: &mut M, out: &mut [f64]) -> ModelResult;
    fn event_indicators(model: &mut M, out: &mut [f64]) -> ModelResult;
    fn nominals(model: &mut M, out: &mut [f64]) -> ModelResult;
    fn set_time(model: &mut M, time: f64) -> ModelResult;
    fn update_discrete_states(model: &mut M) -> ModelResult<EventUpdate>;
    fn enter_continuous_time_mode(model: &mut M) -> ModelResult;
    fn next_event_time(model: &M) -> Option<f64>;
    fn check_savable(model: &M) -> ModelResult;
}

impl<M: Model> ModelExchangeSlot<M> for Off {
    const OFFERED: bool = false;
    fn continuous_states(_: &mut M, _: &mut [f64]) -> ModelResult {
        not_offered("Model Exchange")
    }
    fn set_continuous_states(_: &mut M, _: &[f64]) -> ModelResult {
        not_offered("Model Exchange")
    }
    fn derivatives(_: &mut M, _: &mut [f64]) -> ModelResult {
        not_offered("Model Exchange")
    }
    fn event_indicators(_: &mut M, _: &mut [f64]) -> ModelResult {
        not_offered("Model Exchange")
    }
    fn nominals(_: &mut M, _: &mut [f64]) -> ModelResult {
        not_offered("Model Exchange")
    }
    fn set_time(_: &mut M, _: f64) -> ModelResult {
        not_offered("Model Exchange")
    }
    fn update_discrete_states(_: &mut M) -> ModelResult<EventUpdate> {
        not_offered("Model Exchange")
    }
    fn enter_continuous_time_mode(_: &mut M) -> ModelResult {
        not_offered("Model Exchange")
    }
    fn next_event_time(_: &M) -> Option<f64> {
        None
    }
    fn check_savable(_: &M) -> ModelResult {
        Ok(())
    }
}

impl<M: ModelExchange> ModelExchangeSlot<M> for On {
    const OFFERED: bool = true;
    #[inline]
    fn continuous_states(model: &mut M, out: &mut [f64]) -> ModelResult {
        model.continuous_states(out)
    }
    #[inline]
    fn set_continuous_states(model: &mut M, x: &[f64]) -> ModelResult {
        model.set_continuous_states(x)
    }
    #[inline]
    fn derivatives(model: &mut M, out: &mut [f64]) -> ModelResult {
        model.derivatives(out)
    }
    #[inline]
    fn event_indicators(model: &mut M, out: &mut [f64]) -> ModelResult {
        model.event_indicators(out)
    }
    fn nominals(model: &mut M, out: &mut [f64]) -> ModelResult {
        model.nominals(out)
    }
    #[inline]
    fn set_time(model: &mut M, time: f64) -> ModelResult {
        model.set_time(time)
    }
    fn update_discrete_states(model: &mut M) -> ModelResult<EventUpdate> {
        model.update_discrete_states()
    }
    fn enter_continuous_time_mode(model: &mut M) -> ModelResult {
        model.enter_continuous_time_mode()
    }
    fn next_event_time(model: &M) -> Option<f64> {
        model.next_event_time()
    }
    fn check_savable(model: &M) -> ModelResult {
        model.check_savable()
    }
}

/// Scheduled Execution, offered or not.
pub trait ScheduledSlot<M: Model>: 'static {
    const OFFERED: bool;
    fn partitions() -> &'static [M::Binding];
    fn activate(model: &mut M, clock: &Variable<M::Binding>, time: f64) -> ModelResult;
    fn interval(model: &mut M, clock: &Variable<M::Binding>) -> ModelResult<Interval>;
    fn output_clock(model: &mut M, clock: &Variable<M::Binding>) -> ModelResult<bool>;
}

impl<M: Model> ScheduledSlot<M> for Off {
    const OFFERED: bool = false;
    fn partitions() -> &'static [M::Binding] {
        &[]
    }
    fn activate(_: &mut M, _: &Variable<M::Binding>, _: f64) -> ModelResult {
        not_offered("Scheduled Execution")
    }
    fn interval(_: &mut M, _: &Variable<M::Binding>) -> ModelResult<Interval> {
        Ok(Interval::NotYetKnown)
    }
    fn output_clock(_: &mut M, _: &Variable<M::Binding>) -> ModelResult<bool> {
        Ok(false)
    }
}

impl<M: ScheduledExecution> ScheduledSlot<M> for On {
    const OFFERED: bool = true;
    fn partitions() -> &'static [M::Binding] {
        M::partitions()
    }
    fn activate(model: &mut M, clock: &Variable<M::Binding>, time: f64) -> ModelResult {
        model.activate_model_partition(clock, time)
    }
    fn interval(model: &mut M, clock: &Variable<M::Binding>) -> ModelResult<Interval> {
        model.interval(clock)
    }
    fn output_clock(model: &mut M, clock: &Variable<M::Binding>) -> ModelResult<bool> {
        model.output_clock(clock)
    }
}

/// Partial derivatives, offered or not.
pub trait DerivativesSlot<M: Model>: 'static {
    const OFFERED: bool;
    fn partial(
        model: &mut M,
        unknown: (&Variable<M::Binding>, usize),
        known: (&Variable<M::Binding>, usize),
        exchange: bool,
    ) -> ModelResult<f64>;
}

impl<M: Model> DerivativesSlot<M> for Off {
    const OFFERED: bool = false;
    fn partial(
        _: &mut M,
        _: (&Variable<M::Binding>, usize),
        _: (&Variable<M::Binding>, usize),
        _: bool,
    ) -> ModelResult<f64> {
        not_offered("partial derivatives (providesDirectionalDerivative = false)")
    }
}

impl<M: Derivatives> DerivativesSlot<M> for On {
    const OFFERED: bool = true;
    #[inline]
    fn partial(
        model: &mut M,
        unknown: (&Variable<M::Binding>, usize),
        known: (&Variable<M::Binding>, usize),
        exchange: bool,
    ) -> ModelResult<f64> {
        model.partial(unknown, known, exchange)
    }
}

/// FMU states, offered or not.
pub trait SnapshotSlot<M: Model>: 'static {
    const OFFERED: bool;
    type Saved: Clone + Send + 'static;
    fn save(model: &M) -> ModelResult<Self::Saved>;
    fn restore(model: &mut M, saved: &Self::Saved, initialized: bool) -> ModelResult;
    fn encode(saved: &Self::Saved, w: &mut Writer);
    fn decode(r: &mut Reader<'_>) -> ModelResult<Self::Saved>;
}

impl<M: Model> SnapshotSlot<M> for Off {
    const OFFERED: bool = false;
    type Saved = ();
    fn save(_: &M) -> ModelResult<()> {
        not_offered("FMU states (canGetAndSetFMUstate = false)")
    }
    fn restore(_: &mut M, _: &(), _: bool) -> ModelResult {
        not_offered("FMU states (canGetAndSetFMUstate = false)")
    }
    fn encode(_: &(), _: &mut Writer) {}
    fn decode(_: &mut Reader<'_>) -> ModelResult<()> {
        not_offered("FMU states (canSerializeFMUstate = false)")
    }
}

impl<M: Snapshot> SnapshotSlot<M> for On {
    const OFFERED: bool = true;
    type Saved = M::Saved;
    fn save(model: &M) -> ModelResult<M::Saved> {
        Ok(model.save())
    }
    fn restore(model: &mut M, saved: &M::Saved, initialized: bool) -> ModelResult {
        model.restore(saved, initialized)
    }
    fn encode(saved: &M::Saved, w: &mut Writer) {
        M::encode(saved, w)
    }
    fn decode(r: &mut Reader<'_>) -> ModelResult<M::Saved> {
        M::decode(r)
    }
}

/// The capabilities of one registered FMU: one slot type per capability.
pub trait Capabilities<M: Model>: 'static + Send {
    type Cs: CoSimulationSlot<M>;
    type Me: ModelExchangeSlot<M>;
    type Se: ScheduledSlot<M>;
    type Dd: DerivativesSlot<M>;
    type St: SnapshotSlot<M>;
}

/// The slots `Cs`, `Me`, `Se`, `Dd`, `St` as one type.
#[allow(clippy::type_complexity)] // a marker: the tuple is never built
pub struct Caps<Cs, Me, Se, Dd, St>(PhantomData<fn() -> (Cs, Me, Se, Dd, St)>);

impl<M, Cs, Me, Se, Dd, St> Capabilities<M> for Caps<Cs, Me, Se, Dd, St>
where
    M: Model,
    Cs: CoSimulationSlot<M>,
    Me: ModelExchangeSlot<M>,
    Se: ScheduledSlot<M>,
    Dd: DerivativesSlot<M>,
    St: SnapshotSlot<M>,
{
    type Cs = Cs;
    type Me = Me;
    type Se = Se;
    type Dd = Dd;
    type St = St;
}
