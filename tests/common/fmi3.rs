//! What the FMI 3.0 test binaries share (`#[path = "common/fmi3.rs"] mod fmi3;`):
//! an instance made through the C ABI with a logger that records what the FMU
//! says, the kinds of instance each FMU offers (Co-Simulation without and with
//! event mode, Model Exchange, Scheduled Execution), its whole serialised state (a refused call must
//! leave it byte for byte), and FMI 3.0 variables (scalars and whole arrays) by
//! causality and type.
#![allow(dead_code)]

pub use api::*;
use heli_fmu::description::{Causality, Description, Start, ValueType};

/// Every `fmi3*` function and type of the library's FMI 3.0 C ABI, wherever in
/// `heli_fmu::fmi3` it is defined (one place to follow its modules).
#[allow(unused_imports)]
pub mod api {
    pub use heli_fmu::fmi3::dependencies::*;
    pub use heli_fmu::fmi3::exports::*;
    pub use heli_fmu::fmi3::scheduled::*;
    pub use heli_fmu::fmi3::stepping::*;
    pub use heli_fmu::fmi3::types::*;
    pub use heli_fmu::fmi3::unsupported::*;
    pub use heli_fmu::fmi3::values::*;
}
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::null_mut;
use std::sync::Mutex;

/// Messages the FMU logged: `(status, message)`.
pub type Log = Mutex<Vec<(Status, String)>>;

pub unsafe extern "C" fn record(env: *mut c_void, status: Status, _category: *const c_char, message: *const c_char) {
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push((status, unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()));
}

/// How an importer instantiates an FMU in FMI 3.0.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `fmi3InstantiateCoSimulation(eventModeUsed = false, earlyReturnAllowed = false)`.
    CoSimulation,
    /// `fmi3InstantiateCoSimulation(eventModeUsed = true, earlyReturnAllowed = true)`.
    CoSimulationWithEvents,
    /// `fmi3InstantiateModelExchange`.
    ModelExchange,
    /// `fmi3InstantiateScheduledExecution` (HelicopterControllerSE).
    ScheduledExecution,
}

impl Kind {
    pub fn is_co_simulation(self) -> bool {
        matches!(self, Kind::CoSimulation | Kind::CoSimulationWithEvents)
    }
}

/// The kinds of instance `d` offers: Co-Simulation (without and with event
/// mode), Model Exchange and Scheduled Execution where each is declared.
pub fn kinds(d: &Description) -> Vec<Kind> {
    let mut kinds = Vec::new();
    if d.info().co_simulation {
        kinds.extend([Kind::CoSimulation, Kind::CoSimulationWithEvents]);
    }
    if d.info().model_exchange {
        kinds.push(Kind::ModelExchange);
    }
    if d.fmi3.clock.is_some() {
        kinds.push(Kind::ScheduledExecution);
    }
    kinds
}

/// Every FMU of FMI 3.0 (the four of both editions and HelicopterControllerSE).
pub fn every_fmu() -> impl Iterator<Item = &'static Description> {
    heli_fmu::models::fmi3().map(|m| m.description())
}

/// One FMI 3.0 instance with its log.
pub struct Fmi3 {
    pub d: &'static Description,
    pub kind: Kind,
    pub instance: Fmi3Instance,
    pub log: Box<Log>,
    /// The model time as the test drove it.
    pub time: f64,
}

// SAFETY: an instance is used by one thread at a time (the FMU's instances are independent).
unsafe impl Send for Fmi3 {}

impl Fmi3 {
    /// A new instance (loggingOn = true); panics if the FMU refuses it.
    pub fn new(d: &'static Description, kind: Kind) -> Fmi3 {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name = CString::new("fmi3 test").unwrap();
        let token = CString::new(d.fmi3.instantiation_token).unwrap();
        let env = &*log as *const Log as *mut c_void;
        let instance = unsafe {
            match kind {
                Kind::ModelExchange => fmi3InstantiateModelExchange(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    0,
                    1,
                    env,
                    Some(record),
                ),
                Kind::ScheduledExecution => fmi3InstantiateScheduledExecution(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    0,
                    1,
                    env,
                    Some(record),
                    None,
                    None,
                    None,
                ),
                _ => {
                    let events = (kind == Kind::CoSimulationWithEvents) as u8;
                    fmi3InstantiateCoSimulation(
                        name.as_ptr(),
                        token.as_ptr(),
                        std::ptr::null(),
                        0,
                        1,
                        events,
                        events,
                        std::ptr::null(),
                        0,
                        env,
                        Some(record),
                        None,
                    )
                }
            }
        };
        assert!(!instance.is_null(), "{} {kind:?}: instantiation refused", d.model_identifier());
        Fmi3 { d, kind, instance, log, time: 0.0 }
    }

    pub fn id(&self) -> String {
        format!("{} {:?}", self.d.model_identifier(), self.kind)
    }

    pub fn last_message(&self) -> String {
        self.log.lock().unwrap().last().map(|(_, m)| m.clone()).unwrap_or_default()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }

    /// The whole instance as the FMU serialises it.
    pub fn blob(&self) -> Vec<u8> {
        let mut state: Fmi3FmuState = null_mut();
        unsafe {
            assert_eq!(fmi3GetFMUState(self.instance, &mut state), Status::Ok, "{}: fmi3GetFMUState", self.id());
            let mut size = 0;
            assert_eq!(fmi3SerializedFMUStateSize(self.instance, state, &mut size), Status::Ok);
            let mut bytes = vec![0u8; size];
            assert_eq!(fmi3SerializeFMUState(self.instance, state, bytes.as_mut_ptr(), size), Status::Ok);
            assert_eq!(fmi3FreeFMUState(self.instance, &mut state), Status::Ok);
            bytes
        }
    }

    /// `fmi3EnterInitializationMode(startTime = 0, no stop time)` and `fmi3ExitInitializationMode`.
    pub fn init(&mut self) {
        unsafe {
            assert_eq!(fmi3EnterInitializationMode(self.instance, 0, 0.0, 0.0, 0, 0.0), Status::Ok, "{}", self.id());
            assert_eq!(fmi3ExitInitializationMode(self.instance), Status::Ok, "{}: {}", self.id(), self.last_message());
        }
        self.time = 0.0;
    }

    /// `fmi3UpdateDiscreteStates`; `(status, nextEventTime if defined)`.
    pub fn update_discrete_states(&self) -> (Status, Option<f64>) {
        let mut flags = [9u8; 5];
        let mut next = f64::NAN;
        let [a, b, c, e, f] = &mut flags;
        let status = unsafe { fmi3UpdateDiscreteStates(self.instance, a, b, c, e, f, &mut next) };
        (status, (status == Status::Ok && flags[4] == 1).then_some(next))
    }

    /// `fmi3ActivateModelPartition(sample, t)`; updates `time` on success.
    pub fn activate(&mut self, t: f64) -> Status {
        let clock = self.d.fmi3.clock.as_ref().expect("an FMU with a clock").value_reference;
        let status = unsafe { fmi3ActivateModelPartition(self.instance, clock, t) };
        if status == Status::Ok {
            self.time = t;
        }
        status
    }

    /// The clock's interval (s).
    pub fn interval(&self) -> f64 {
        self.d.fmi3.clock.as_ref().expect("an FMU with a clock").interval
    }

    /// `fmi3DoStep(time, h)` with the flags; updates `time` on success.
    pub fn step(&mut self, h: f64) -> (Status, bool, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let status =
            unsafe { fmi3DoStep(self.instance, self.time, h, 0, &mut event, &mut terminate, &mut early, &mut last) };
        if status == Status::Ok {
            assert_eq!(terminate, 0, "{}: the FMU never asks to terminate", self.id());
            self.time = last;
        }
        (status, early == 1, event == 1, last)
    }

    pub fn set_f64(&self, vrs: &[u32], values: &[f64]) -> Status {
        unsafe { fmi3SetFloat64(self.instance, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    pub fn get_f64(&self, vrs: &[u32], n: usize) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        let status = unsafe { fmi3GetFloat64(self.instance, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        (status, out)
    }
}

impl Drop for Fmi3 {
    fn drop(&mut self) {
        if !self.instance.is_null() {
            unsafe { fmi3FreeInstance(self.instance) };
        }
    }
}

/// The FMI 3.0 family of a variable's type (Enumerations travel as Int64).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    Float64,
    Int32,
    Int64,
    Boolean,
}

pub fn family(t: ValueType) -> Family {
    match t {
        ValueType::Real => Family::Float64,
        ValueType::Integer => Family::Int32,
        ValueType::Enumeration(_) => Family::Int64,
        ValueType::Boolean => Family::Boolean,
        other => panic!("these FMUs have no {other:?} variables"),
    }
}

/// One FMI 3.0 variable (a scalar or a whole array) with its elements' start values.
#[derive(Debug, Clone)]
pub struct Var {
    pub vr: u32,
    pub name: String,
    pub elements: Vec<u32>,
    pub starts: Vec<Option<Start>>,
}

impl Var {
    pub fn n(&self) -> usize {
        self.elements.len()
    }
}

/// Every FMI 3.0 variable of `d` with this causality and family, in value-reference order.
pub fn vars(d: &Description, causality: Causality, wanted: Family) -> Vec<Var> {
    d.fmi3
        .variables
        .iter()
        .filter_map(|v| {
            let first = d.variables.by_value_reference(v.value_reference)?;
            // The clock is no value of these families (fmi3GetClock, not fmi3Get{Type}).
            let value = first.value_type != ValueType::Clock;
            (value && first.causality == causality && family(first.value_type) == wanted).then(|| Var {
                vr: v.value_reference,
                name: v.name.clone(),
                elements: v.elements.clone(),
                starts: v.elements.iter().map(|&e| d.variables.by_value_reference(e).and_then(|x| x.start)).collect(),
            })
        })
        .collect()
}

/// The first of [`vars`], preferring a scalar (`prefer_array`: an array) when both exist.
pub fn pick(d: &Description, causality: Causality, wanted: Family, prefer_array: bool) -> Option<Var> {
    let all = vars(d, causality, wanted);
    all.iter().find(|v| (v.n() > 1) == prefer_array).or(all.first()).cloned()
}

/// The element values of `v` as Float64 (start values, 0 where there is none).
pub fn real_starts(v: &Var) -> Vec<f64> {
    v.starts.iter().map(|s| if let Some(Start::Real(x)) = s { *x } else { 0.0 }).collect()
}

pub fn integer_starts(v: &Var) -> Vec<i32> {
    v.starts.iter().map(|s| if let Some(Start::Integer(x)) = s { *x } else { 0 }).collect()
}

pub fn boolean_starts(v: &Var) -> Vec<u8> {
    v.starts.iter().map(|s| matches!(s, Some(Start::Boolean(true))) as u8).collect()
}

/// The FMI 3.0 value references and element count of every Real output.
pub fn real_outputs(d: &Description) -> (Vec<u32>, usize) {
    let outputs = vars(d, Causality::Output, Family::Float64);
    (outputs.iter().map(|v| v.vr).collect(), outputs.iter().map(Var::n).sum())
}
