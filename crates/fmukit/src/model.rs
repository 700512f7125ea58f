//! What a model implements to become an FMU: the Rust counterpart of a
//! Reference FMU's `model.c`. The C ABIs of both editions, the state
//! machines, the FMU-state store and the logging are written once over it; a
//! model knows no edition and never sees a pointer, a phase or a status: it
//! gets checked, typed values and answers with `Result<_, String>` (the
//! message the importer's logger receives).
//!
//! Capabilities are traits a model opts into, each checked by the compiler
//! where the FMU is registered ([`crate::Fmu`]): an FMU that does not offer
//! one cannot be asked for it, and its `modelDescription.xml` says so.
//!
//! | trait | offers | FMI |
//! |---|---|---|
//! | [`Model`] | the variables, start values, get and set, initialization, time | both editions |
//! | [`CoSimulation`] | stepping to a communication point | `<CoSimulation>`, `fmi*DoStep` |
//! | [`ModelExchange`] | continuous states, derivatives, nominals, event indicators, time and state events | `<ModelExchange>` |
//! | [`ScheduledExecution`] | model partitions activated at clock ticks | `<ScheduledExecution>` (FMI 3.0) |
//! | [`Derivatives`] | exact partial derivatives | `fmi*GetDirectionalDerivative`, `fmi3GetAdjointDerivative` |
//! | [`Snapshot`] | FMU states, serialised portably | `fmi*Get/Set/SerializeFMUstate` |

use crate::variables::{ModelInfo, Variable};

/// A value of one variable (or one element of an array), of any FMI type.
/// `String` and `Binary` borrow: from the importer's argument for a set (copy
/// what you keep), from the model for a get (valid until the next call).
/// Enumerations travel as `Integer`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value<'a> {
    /// FMI 2.0 Real, FMI 3.0 Float64.
    Real(f64),
    Float32(f32),
    Int8(i8),
    UInt8(u8),
    Int16(i16),
    UInt16(u16),
    /// FMI 2.0 Integer, FMI 3.0 Int32, and every Enumeration.
    Integer(i32),
    UInt32(u32),
    Int64(i64),
    UInt64(u64),
    Boolean(bool),
    String(&'a str),
    Binary(&'a [u8]),
}

impl Value<'_> {
    /// The FMI 3.0 name of the value's type.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Float64",
            Value::Float32(_) => "Float32",
            Value::Int8(_) => "Int8",
            Value::UInt8(_) => "UInt8",
            Value::Int16(_) => "Int16",
            Value::UInt16(_) => "UInt16",
            Value::Integer(_) => "Int32",
            Value::UInt32(_) => "UInt32",
            Value::Int64(_) => "Int64",
            Value::UInt64(_) => "UInt64",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
            Value::Binary(_) => "Binary",
        }
    }

    /// The value as a number, for the range checks (`None` for Boolean, String, Binary).
    pub fn as_number(&self) -> Option<f64> {
        Some(match *self {
            Value::Real(v) => v,
            Value::Float32(v) => f64::from(v),
            Value::Int8(v) => f64::from(v),
            Value::UInt8(v) => f64::from(v),
            Value::Int16(v) => f64::from(v),
            Value::UInt16(v) => f64::from(v),
            Value::Integer(v) => f64::from(v),
            Value::UInt32(v) => f64::from(v),
            Value::Int64(v) => v as f64,
            Value::UInt64(v) => v as f64,
            _ => return None,
        })
    }

    /// The value as a `usize` (array extents from structural parameters).
    pub fn as_extent(&self) -> Option<usize> {
        match *self {
            Value::Int8(v) => usize::try_from(v).ok(),
            Value::UInt8(v) => Some(usize::from(v)),
            Value::Int16(v) => usize::try_from(v).ok(),
            Value::UInt16(v) => Some(usize::from(v)),
            Value::Integer(v) => usize::try_from(v).ok(),
            Value::UInt32(v) => usize::try_from(v).ok(),
            Value::Int64(v) => usize::try_from(v).ok(),
            Value::UInt64(v) => usize::try_from(v).ok(),
            _ => None,
        }
    }
}

/// The result of a model's operation: the error is the message to log.
pub type ModelResult<T = ()> = Result<T, String>;

/// What an event update reports (`fmi2NewDiscreteStates`, `fmi3UpdateDiscreteStates`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventUpdate {
    /// The event iteration must go on (a discrete state changed another).
    pub discrete_states_need_update: bool,
    /// The model asks to end the simulation.
    pub terminate_simulation: bool,
    /// The continuous states jumped.
    pub states_changed: bool,
    /// Their nominals changed.
    pub nominals_changed: bool,
    /// The next time event, if any.
    pub next_event_time: Option<f64>,
}

/// How an instance was made, for [`Model::instantiate`].
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    /// The `resources` folder of the unpacked FMU, where the importer gave
    /// its location (FMI 2.0 `fmuResourceLocation` as a `file:` URI, FMI 3.0
    /// `resourcePath`), as a path.
    pub resources: Option<&'a std::path::Path>,
    /// The instance name the importer gave.
    pub instance_name: &'a str,
    pub interface: crate::Interface,
    pub edition: crate::Edition,
}

/// One FMU's model: its variables and their values.
///
/// Life cycle, as fmukit drives it: `Default` makes it, [`Model::instantiated`]
/// tells it where it runs, then every start value of the table is applied
/// with [`Model::set`]; the importer
/// sets values ([`Model::set`], or [`Model::set_batch`] for several, which
/// must change nothing when it fails), initializes
/// ([`Model::enter_initialization_mode`], [`Model::exit_initialization_mode`]),
/// reads values ([`Model::get`]) and steps through the capability traits.
/// fmukit checks every call's state, every value's type, finiteness, range and
/// enumeration item, and which variables may be set when, before the model
/// sees it. fmukit keeps the time (the start time, the end of each step, the
/// importer's `fmi*SetTime`); a model that needs it gets it through
/// [`ModelExchange::set_time`] and [`CoSimulation::step_to`].
pub trait Model: Sized + Default + Clone + Send + 'static {
    /// What a variable is to this model (an enum of its own): the table binds
    /// each variable to one, and [`Model::get`] / [`Model::set`] match on it.
    type Binding: Copy + PartialEq + Eq + std::fmt::Debug + Send + Sync + 'static;

    /// The model's description (a `static`): its identity and its table.
    const INFO: &'static ModelInfo<Self::Binding>;

    /// A new instance was made (`Default`) for `context`: where its
    /// resources are, how it was instantiated. Before the start values.
    fn instantiated(&mut self, _context: &Context<'_>) -> ModelResult {
        Ok(())
    }

    /// The value of `variable` (of element `element` of an array; 0 for a
    /// scalar). Independent variables (`time`) are answered by fmukit from
    /// [`Model::time`] and never asked.
    fn get(&mut self, variable: &Variable<Self::Binding>, element: usize) -> ModelResult<Value<'_>>;

    /// Sets `variable` (element `element`) to `value`, already checked against
    /// the table; on error nothing changes.
    fn set(&mut self, variable: &Variable<Self::Binding>, element: usize, value: Value<'_>) -> ModelResult;

    /// Sets several values at once; on error nothing changes. The default
    /// applies them to a copy and keeps it only when all succeeded (a single
    /// value is set in place); a model with a cheaper way overrides it.
    fn set_batch(&mut self, batch: &[(&Variable<Self::Binding>, usize, Value<'_>)]) -> ModelResult {
        match batch {
            [] => Ok(()),
            [(variable, element, value)] => self.set(variable, *element, *value),
            _ => {
                let mut copy = self.clone();
                for (variable, element, value) in batch {
                    copy.set(variable, *element, *value)?;
                }
                *self = copy;
                Ok(())
            }
        }
    }

    /// `fmi2SetupExperiment` + `fmi2EnterInitializationMode`, FMI 3.0
    /// `fmi3EnterInitializationMode`: the experiment starts at `start_time`.
    fn enter_initialization_mode(&mut self, _start_time: f64, _stop_time: Option<f64>) -> ModelResult {
        Ok(())
    }

    /// The end of initialization: compute what depends on the parameters;
    /// on error nothing changes and the instance stays in Initialization Mode.
    fn exit_initialization_mode(&mut self) -> ModelResult {
        Ok(())
    }

    /// One line for the log after initialization.
    fn summary(&self) -> String {
        String::new()
    }

    /// Settings that are legal but known to misbehave, one message each,
    /// logged as warnings at initialization.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }

    /// FMI 3.0 Configuration Mode ends: the structural parameters are set.
    fn exit_configuration_mode(&mut self) -> ModelResult {
        Ok(())
    }

    /// `fmi2Reset` / `fmi3Reset` made this model anew (`Default`, then the
    /// start values); `previous` is the one it replaces. A model may keep from
    /// it what is costly to compute again from the same parameters (a design,
    /// a factorisation), as long as nothing the API shows differs from a
    /// model that never had a predecessor. Default: `previous` is dropped.
    fn reset_from(&mut self, previous: Self) {
        let _ = previous;
    }
}

/// Co-Simulation: the model steps itself.
pub trait CoSimulation: Model {
    /// FMI 3.0 `hasEventMode`: the instance can be sent to Event Mode between steps.
    const HAS_EVENT_MODE: bool = true;
    /// FMI 3.0 `mightReturnEarlyFromDoStep`: [`CoSimulation::next_event_time`]
    /// names instants a step may stop at.
    const MIGHT_RETURN_EARLY: bool = false;

    /// Advances from `now` to `end` (> now, finite); on error nothing changes.
    fn step_to(&mut self, now: f64, end: f64) -> ModelResult;

    /// The next instant where something discrete happens (a sample), for
    /// early return and event mode.
    fn next_event_time(&self) -> Option<f64> {
        None
    }

    /// FMI 3.0 Co-Simulation in Event Mode: handles what is due now.
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        Ok(EventUpdate { next_event_time: self.next_event_time(), ..EventUpdate::default() })
    }
}

/// Model Exchange: the importer integrates the continuous states (and
/// fmukit's solver does, for Co-Simulation by
/// [`crate::FmuBuilder::co_simulation_by_solver`]).
///
/// The continuous states are the variables the table's `der()` variables
/// name, in the order of those (an array: all its elements, row-major). By
/// default fmukit reads and writes them, and reads the derivatives, through
/// [`Model::get`] and [`Model::set`]; a model with a faster way overrides
/// the three methods.
pub trait ModelExchange: Model {
    /// The continuous states.
    fn continuous_states(&mut self, out: &mut [f64]) -> ModelResult {
        crate::description::table_values(self, out, |table| table.continuous_states())
    }

    /// Sets the continuous states (finite, one per entry); on error nothing changes.
    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult {
        crate::description::set_table_values(self, x, |table| table.continuous_states())
    }

    /// The time derivatives of the continuous states (at the last [`ModelExchange::set_time`]).
    fn derivatives(&mut self, out: &mut [f64]) -> ModelResult {
        crate::description::table_values(self, out, |table| table.derivatives().collect())
    }

    /// The event indicators, in the order of the table's event indicators
    /// (a sign change between two evaluations is a state event). Default: the
    /// values of those variables, through [`Model::get`].
    fn event_indicators(&mut self, out: &mut [f64]) -> ModelResult {
        crate::description::table_values(self, out, |table| table.event_indicators().collect())
    }

    /// Typical magnitudes of the continuous states (default: the states'
    /// `nominal` attributes, or 1).
    fn nominals(&mut self, out: &mut [f64]) -> ModelResult {
        crate::description::table_nominals(self, out)
    }

    /// The time moved (the integrator's, between events; fmukit's solver's
    /// steps); on error nothing changes. Default: the model does not depend on time.
    fn set_time(&mut self, _time: f64) -> ModelResult {
        Ok(())
    }

    /// In Event Mode: handles the events due now (time, state or step
    /// events) and names the next time event. Default: nothing happens at events.
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        Ok(EventUpdate { next_event_time: self.next_event_time(), ..EventUpdate::default() })
    }

    /// Into Continuous-Time Mode: the discrete states freeze until the next event.
    fn enter_continuous_time_mode(&mut self) -> ModelResult {
        Ok(())
    }

    /// The next time event after now, if any (known after an event update).
    fn next_event_time(&self) -> Option<f64> {
        None
    }

    /// Whether an FMU state may be taken now (a model may refuse inside an
    /// unhandled event).
    fn check_savable(&self) -> ModelResult {
        Ok(())
    }
}

/// Scheduled Execution (FMI 3.0 chapter 5): model partitions the importer
/// activates at the ticks of input clocks.
pub trait ScheduledExecution: Model {
    /// The bindings of the input clocks whose partitions the model computes
    /// (registration checks them against the table).
    fn partitions() -> &'static [Self::Binding];

    /// Computes the partition of `clock` at its tick `time` (fmukit has checked it).
    fn activate_model_partition(&mut self, clock: &Variable<Self::Binding>, time: f64) -> ModelResult;

    /// `fmi3GetIntervalDecimal` of a clock whose interval is not constant
    /// (a countdown clock: what its last announcement said). The model keeps
    /// the qualifier, as FMI 3.0.2 §2.2.8.4 defines it: [`Interval::Changed`]
    /// the first time a new interval is read, [`Interval::Unchanged`] after.
    fn interval(&mut self, _clock: &Variable<Self::Binding>) -> ModelResult<Interval> {
        Ok(Interval::NotYetKnown)
    }

    /// `fmi3GetClock` of an output clock: whether it ticked in the last
    /// activation (the model resets it when read).
    fn output_clock(&mut self, _clock: &Variable<Self::Binding>) -> ModelResult<bool> {
        Ok(false)
    }
}

/// What `fmi3GetIntervalDecimal` reports of a clock whose interval the model
/// decides: the interval and its qualifier (FMI 3.0.2 §2.2.8.4, `fmi3IntervalQualifier`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Interval {
    /// `fmi3IntervalNotYetKnown`: a countdown clock whose interval has never been known.
    #[default]
    NotYetKnown,
    /// `fmi3IntervalUnchanged`: the interval last reported as changed, still valid.
    Unchanged(f64),
    /// `fmi3IntervalChanged`: a new interval (a countdown clock's: counted from
    /// the activation that announced it). Reported once; then it is unchanged.
    Changed(f64),
}

/// Exact partial derivatives: `∂ unknown / ∂ known` at the current point.
/// fmukit checks the causalities (FMI 2.0 §2.1.9, FMI 3.0 §2.2.12) and
/// assembles directional and adjoint derivatives from the entries.
pub trait Derivatives: Model {
    /// One entry of the Jacobian, `(variable, element)` of each side; in Model
    /// Exchange the unknowns include state derivatives and the knowns the
    /// continuous states (`exchange` is true).
    fn partial(
        &mut self,
        unknown: (&Variable<Self::Binding>, usize),
        known: (&Variable<Self::Binding>, usize),
        exchange: bool,
    ) -> ModelResult<f64>;
}

/// FMU states: saved, restored, and serialised in a portable layout
/// (fmukit's envelope around the model's own bytes, [`crate::codec`]).
pub trait Snapshot: Model {
    /// Everything needed to continue bit for bit.
    type Saved: Clone + Send + 'static;

    fn save(&self) -> Self::Saved;

    /// Restores `saved` (taken after initialization when `initialized`);
    /// on error nothing changes.
    fn restore(&mut self, saved: &Self::Saved, initialized: bool) -> ModelResult;

    /// Writes `saved`'s bytes (fmukit adds the envelope).
    fn encode(saved: &Self::Saved, out: &mut crate::codec::Writer);

    /// Reads them back, validated, or says what is wrong.
    fn decode(bytes: &mut crate::codec::Reader<'_>) -> ModelResult<Self::Saved>;
}
