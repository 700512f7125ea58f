//! FMU states: `fmi*GetFMUstate` / `SetFMUstate` / `FreeFMUstate` and their
//! serialised form, for any model that offers them ([`crate::Snapshot`]).
//!
//! A saved state is the instance's phase and experiment times, fmukit's
//! stepping state and the model's [`crate::Snapshot::Saved`]. The serialised
//! form is fmukit's envelope ([`crate::codec`]) with that instance data
//! inside and the model's bytes after it.

use super::scheduled::Activation;
use super::{allowed, CallError, CallResult, Instance, Interface, Phase};
use crate::codec::{open, seal, Reader, Writer};
use crate::model::Model;
use crate::slots::{Capabilities, CoSimulationSlot, SnapshotSlot};
use crate::Edition;

/// An FMU state as the C APIs pass it (`fmi2FMUstate`, `fmi3FMUState`): the
/// address of a state in the instance's [`StateStore`].
pub type StateHandle = *mut std::ffi::c_void;

/// What `fmi*GetFMUstate` hands out (boxed, behind the opaque handle).
pub struct SavedState<M: Model, C: Capabilities<M>> {
    pub phase: Phase,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    pub solver: <C::Cs as CoSimulationSlot<M>>::State,
    pub activations: Vec<Activation>,
    pub model: <C::St as SnapshotSlot<M>>::Saved,
}

// By hand: a derive would require `M` and `C` themselves to be `Clone`.
impl<M: Model, C: Capabilities<M>> Clone for SavedState<M, C> {
    fn clone(&self) -> Self {
        SavedState {
            phase: self.phase,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            solver: self.solver.clone(),
            activations: self.activations.clone(),
            model: self.model.clone(),
        }
    }
}

/// Length of fmukit's own data inside a blob, before the solver's.
const INSTANCE_BYTES: usize = 26;

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    fn require_fmu_states(&self, function: &str) -> CallResult {
        if C::St::OFFERED {
            return Ok(());
        }
        Err(CallError::error(format!(
            "{}: this FMU does not offer FMU states (canGetAndSetFMU{}tate = false)",
            self.options.edition.function(function),
            if self.options.edition == Edition::Fmi2 { "s" } else { "S" }
        )))
    }

    pub fn save_state(&self) -> CallResult<SavedState<M, C>> {
        Ok(SavedState {
            phase: self.phase,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            solver: self.solver.clone(),
            activations: self.activations.clone(),
            model: C::St::save(&self.model)?,
        })
    }

    /// Restores `saved`; on error the instance is unchanged.
    pub fn restore_state(&mut self, saved: &SavedState<M, C>) -> CallResult {
        if !self.options.can_be_in(saved.phase) {
            return Err(CallError::error(format!(
                "the FMU state was saved in state \"{}\", which this {} instance cannot be in",
                self.options.phase_name(saved.phase),
                self.options.interface.name()
            )));
        }
        C::St::restore(&mut self.model, &saved.model, saved.phase.is_running())?;
        self.phase = saved.phase;
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.time = saved.time;
        self.solver = saved.solver.clone();
        self.activations = saved.activations.clone();
        // What the last step reported belongs to that step, not to the restored state.
        self.simulation_ended = false;
        Ok(())
    }

    pub fn get_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult {
        self.require("GetFMUstate", allowed::FMU_STATE)?;
        self.require_fmu_states("GetFMUstate")?;
        self.check_savable()?;
        let saved = self.save_state()?;
        self.states.store(slot, saved)
    }

    pub fn set_fmu_state(&mut self, handle: StateHandle) -> CallResult {
        self.require("SetFMUstate", allowed::FMU_STATE)?;
        self.require_fmu_states("SetFMUstate")?;
        let saved = self.states.get(handle)?.clone();
        self.restore_state(&saved)
    }

    pub fn free_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult {
        self.states.free(slot)
    }

    /// How many FMU states are live.
    pub fn live_fmu_states(&self) -> usize {
        self.states.len()
    }

    /// The identity blobs carry: the GUID (FMI 2.0) or the instantiation token (FMI 3.0).
    fn identity(&self) -> &'static str {
        match self.options.edition {
            Edition::Fmi2 => self.description.guid(),
            Edition::Fmi3 => self.description.instantiation_token(),
        }
    }

    /// The serialised form of the state behind `handle`.
    pub fn serialize_fmu_state(&mut self, handle: StateHandle) -> CallResult<Vec<u8>> {
        self.require_fmu_states("SerializeFMUstate")?;
        let saved = self.states.get(handle)?;
        let mut caller = Writer(Vec::with_capacity(INSTANCE_BYTES));
        caller.u8(saved.phase.code());
        caller.f64(saved.start_time);
        caller.bool(saved.stop_time.is_some());
        caller.f64(saved.stop_time.unwrap_or(0.0));
        caller.f64(saved.time);
        C::Cs::encode_state(&saved.solver, &mut caller);
        if self.options.interface == Interface::ScheduledExecution {
            caller.u32(saved.activations.len() as u32);
            for a in &saved.activations {
                caller.u32(a.clock);
                caller.f64(a.time);
                caller.bool(a.tick.is_some());
                caller.i64(a.tick.unwrap_or(0));
            }
        }
        let mut payload = Writer(Vec::with_capacity(256));
        C::St::encode(&saved.model, &mut payload);
        let info = self.description.info();
        Ok(seal(info.state_magic, info.state_version, self.identity(), &caller.0, &payload.0))
    }

    /// The inverse of [`Instance::serialize_fmu_state`]; refuses anything it did not write.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut StateHandle) -> CallResult {
        self.require_fmu_states("DeSerializeFMUstate")?;
        let info = self.description.info();
        let (caller, mut payload) =
            open(bytes, info.state_magic, info.state_version, self.identity()).map_err(|e| CallError::error(e.0))?;
        let bad = || CallError::error("serialized state has malformed instance data");
        let mut r = Reader::new(&caller);
        let phase = Phase::from_code(r.u8().map_err(|_| bad())?).ok_or_else(bad)?;
        let start_time = r.f64().map_err(|_| bad())?;
        let stop_defined = r.bool("stop time").map_err(|_| bad())?;
        let stop = r.f64().map_err(|_| bad())?;
        let stop_time = stop_defined.then_some(stop);
        let time = r.f64().map_err(|_| bad())?;
        let solver = C::Cs::decode_state(&mut r)?;
        let mut activations = Vec::new();
        if self.options.interface == Interface::ScheduledExecution {
            let n = r.u32().map_err(|_| bad())? as usize;
            if n > self.description.variables.clocks().count() {
                return Err(bad());
            }
            for _ in 0..n {
                let clock = r.u32().map_err(|_| bad())?;
                let time = r.f64().map_err(|_| bad())?;
                let has_tick = r.bool("tick").map_err(|_| bad())?;
                let tick = r.i64().map_err(|_| bad())?;
                if !time.is_finite() || self.clock(clock).is_err() {
                    return Err(bad());
                }
                activations.push(Activation { clock, time, tick: has_tick.then_some(tick) });
            }
        }
        r.finish().map_err(|_| bad())?;
        if !start_time.is_finite() || stop_time.is_some_and(|s| !s.is_finite() || s < start_time) {
            return Err(bad());
        }
        let model = C::St::decode(&mut payload)?;
        payload.finish().map_err(|e| CallError::error(e.0))?;
        // FMI 3.0.2 §3.2.1: fmi3SetTime refuses a time before startTime, so no
        // FMI 3.0 state has one. fmi2SetTime does not (FMI 2.0.5 §3.2.2 forbids
        // going back only over the last fmi2CompletedIntegratorStep or
        // fmi2EnterEventMode), so an FMI 2.0 state may: it must read back.
        if !time.is_finite() || (self.options.edition == Edition::Fmi3 && time < start_time) {
            return Err(CallError::error("serialized state is inconsistent: its time precedes its start time"));
        }
        let saved = SavedState { phase, start_time, stop_time, time, solver, activations, model };
        self.states.store(slot, saved)
    }
}

/// The FMU states an instance handed out. A handle is the address of one of
/// them: it is looked up here before use, so a NULL, uninitialised, freed or
/// foreign handle is refused without ever being dereferenced, and the states
/// are freed with their instance. Boxed: a handle is an address, which must
/// not move when the list grows.
#[allow(clippy::vec_box)]
pub struct StateStore<S>(Vec<Box<S>>);

impl<S> Default for StateStore<S> {
    fn default() -> Self {
        StateStore(Vec::new())
    }
}

impl<S> StateStore<S> {
    fn handle(saved: &S) -> StateHandle {
        (saved as *const S).cast_mut().cast()
    }

    fn index(&self, handle: StateHandle) -> CallResult<usize> {
        self.0.iter().position(|s| Self::handle(s) == handle).ok_or_else(|| {
            CallError::error(if handle.is_null() {
                "the FMU state is NULL".to_string()
            } else {
                format!("{handle:p} is not a live FMU state of this instance (freed, uninitialised, or from another instance)")
            })
        })
    }

    /// The state behind `handle`.
    pub fn get(&self, handle: StateHandle) -> CallResult<&S> {
        Ok(&self.0[self.index(handle)?])
    }

    /// Stores `saved` in a new state (`*slot` NULL) or overwrites the state
    /// `*slot` names, as the standard allows.
    pub fn store(&mut self, slot: &mut StateHandle, saved: S) -> CallResult {
        if slot.is_null() {
            let boxed = Box::new(saved);
            *slot = Self::handle(&boxed);
            self.0.push(boxed);
        } else {
            let index = self.index(*slot).map_err(|e| {
                CallError::error(format!("*FMUstate must be NULL or a state of this instance: {}", e.message))
            })?;
            *self.0[index] = saved;
        }
        Ok(())
    }

    /// Frees the state `*slot` names and sets `*slot` to NULL (NULL: nothing to do).
    pub fn free(&mut self, slot: &mut StateHandle) -> CallResult {
        if slot.is_null() {
            return Ok(());
        }
        let index = self.index(*slot)?;
        self.0.swap_remove(index);
        *slot = std::ptr::null_mut();
        Ok(())
    }

    pub fn len(&self) -> usize {
        self.0.len()
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}
