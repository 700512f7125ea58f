//! Instances driven through the C function tables, as an importer drives a
//! loaded library: the callbacks (the log of each instance), typed get and
//! set of every type, and the serialized FMU state.
#![allow(clippy::missing_safety_doc)]

use crate::describe::{EditionInfo, Ty, Val};
use fmukit::abi::fmi2::types::{CallbackFunctions, Fmi2Component, LoggerCallback};
use fmukit::abi::fmi2::Api as Api2;
use fmukit::abi::fmi3::types::{Fmi3Instance, Fmi3InstanceEnvironment};
use fmukit::abi::fmi3::Api as Api3;
use fmukit::Status;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

/// The messages one instance logged: (status, text).
#[derive(Default)]
pub struct LogBook {
    pub messages: Mutex<Vec<(i32, String)>>,
}

impl LogBook {
    pub fn push(&self, status: i32, text: String) {
        if let Ok(mut m) = self.messages.lock() {
            if m.len() > 64 {
                m.remove(0);
            }
            m.push((status, text));
        }
    }
    pub fn last(&self) -> String {
        self.messages.lock().ok().and_then(|m| m.last().map(|(_, t)| t.clone())).unwrap_or_default()
    }
    pub fn count(&self) -> usize {
        self.messages.lock().map(|m| m.len()).unwrap_or(0)
    }
    pub fn clear(&self) {
        if let Ok(mut m) = self.messages.lock() {
            m.clear();
        }
    }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: the FMU passes NUL-terminated strings valid for the call.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// `fmi2CallbackLogger`. Rust cannot define a C-variadic function; on
/// x86-64 and AArch64 Linux a call through the variadic type with six
/// arguments reaches this one unchanged. The message is the sixth argument
/// when the format is `"%s"` (as fmukit calls it), else the format itself.
extern "C" fn fmi2_logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    _category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: the environment is the LogBook this instance was made with.
    let book = unsafe { &*(env as *const LogBook) };
    let format = text(format);
    book.push(status, if format == "%s" { text(message) } else { format });
}

extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    extern "C" {
        fn calloc(n: usize, size: usize) -> *mut c_void;
    }
    // SAFETY: calloc accepts any sizes.
    unsafe { calloc(n, size) }
}

extern "C" fn release(p: *mut c_void) {
    extern "C" {
        fn free(p: *mut c_void);
    }
    // SAFETY: only what `allocate` returned.
    unsafe { free(p) }
}

/// `fmi3LogMessageCallback`.
unsafe extern "C" fn fmi3_logger(
    env: Fmi3InstanceEnvironment,
    status: Status,
    _category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: the environment is the LogBook this instance was made with.
    let book = unsafe { &*(env as *const LogBook) };
    book.push(status as i32, text(message));
}

fn ptr<T>(v: &[T]) -> *const T {
    if v.is_empty() {
        null()
    } else {
        v.as_ptr()
    }
}

fn ptr_mut<T>(v: &mut [T]) -> *mut T {
    if v.is_empty() {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

/// An FMI 2.0 instance.
pub struct Instance2 {
    pub api: Api2,
    pub c: Fmi2Component,
    pub log: Box<LogBook>,
    _callbacks: Box<CallbackFunctions>,
}

// SAFETY: an instance is used by one thread at a time (moved, never shared).
unsafe impl Send for Instance2 {}

impl Instance2 {
    /// `fmi2Instantiate` (`me`: Model Exchange), or None with the log's last message.
    pub fn new(api: Api2, info: &EditionInfo, me: bool, name: &str) -> Result<Instance2, String> {
        let log = Box::<LogBook>::default();
        let callbacks = Box::new(CallbackFunctions {
            // SAFETY: see `fmi2_logger`.
            logger: Some(unsafe {
                std::mem::transmute::<extern "C" fn(_, _, _, _, _, _), LoggerCallback>(
                    fmi2_logger as extern "C" fn(_, _, _, _, _, _),
                )
            }),
            allocate_memory: Some(allocate),
            free_memory: Some(release),
            step_finished: None,
            component_environment: &*log as *const LogBook as *mut c_void,
        });
        let name = CString::new(name).unwrap_or_default();
        let guid = CString::new(info.identity.as_str()).unwrap_or_default();
        let location = info.resource_location.as_deref().map(|l| CString::new(l).unwrap_or_default());
        let location_ptr = location.as_ref().map_or(null(), |l| l.as_ptr());
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (api.fmi2Instantiate)(name.as_ptr(), c_int::from(!me), guid.as_ptr(), location_ptr, &*callbacks, 0, 1)
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate returned NULL: {}", log.last()));
        }
        Ok(Instance2 { api, c, log, _callbacks: callbacks })
    }

    pub fn last_message(&self) -> String {
        self.log.last()
    }

    pub fn get(&self, ty: Ty, vrs: &[u32]) -> (Status, Vec<Val>) {
        let n = vrs.len();
        let a = &self.api;
        // SAFETY: arrays of `n` elements.
        unsafe {
            match ty {
                Ty::F64 => {
                    let mut v = vec![0.0; n];
                    ((a.fmi2GetReal)(self.c, ptr(vrs), n, ptr_mut(&mut v)), v.into_iter().map(Val::F64).collect())
                }
                Ty::I32 => {
                    let mut v = vec![0; n];
                    (
                        (a.fmi2GetInteger)(self.c, ptr(vrs), n, ptr_mut(&mut v)),
                        v.into_iter().map(|x| Val::Int(x.into())).collect(),
                    )
                }
                Ty::Bool => {
                    let mut v = vec![0; n];
                    (
                        (a.fmi2GetBoolean)(self.c, ptr(vrs), n, ptr_mut(&mut v)),
                        v.into_iter().map(|x| Val::Bool(x != 0)).collect(),
                    )
                }
                _ => {
                    let mut v = vec![null(); n];
                    let s = (a.fmi2GetString)(self.c, ptr(vrs), n, ptr_mut(&mut v));
                    let ok = matches!(s, Status::Ok | Status::Warning);
                    (s, v.into_iter().map(|p| Val::Str(if ok { text(p) } else { String::new() })).collect())
                }
            }
        }
    }

    pub fn set(&self, ty: Ty, vrs: &[u32], vals: &[Val]) -> Status {
        let n = vrs.len();
        let a = &self.api;
        // SAFETY: arrays of `n` elements (the caller passes as many values).
        unsafe {
            match ty {
                Ty::F64 => {
                    let v: Vec<f64> = vals.iter().map(|x| x.as_f64().unwrap_or(0.0)).collect();
                    (a.fmi2SetReal)(self.c, ptr(vrs), n, ptr(&v))
                }
                Ty::I32 => {
                    let v: Vec<i32> = vals.iter().map(|x| int(x) as i32).collect();
                    (a.fmi2SetInteger)(self.c, ptr(vrs), n, ptr(&v))
                }
                Ty::Bool => {
                    let v: Vec<i32> = vals.iter().map(|x| i32::from(matches!(x, Val::Bool(true)))).collect();
                    (a.fmi2SetBoolean)(self.c, ptr(vrs), n, ptr(&v))
                }
                _ => {
                    let owned: Vec<CString> =
                        vals.iter().map(|x| CString::new(string(x)).unwrap_or_default()).collect();
                    let v: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
                    (a.fmi2SetString)(self.c, ptr(vrs), n, ptr(&v))
                }
            }
        }
    }

    /// The serialized FMU state, or None if it cannot be taken now.
    pub fn blob(&self) -> Option<Vec<u8>> {
        let a = &self.api;
        // SAFETY: out-pointers to locals; the state is freed here.
        unsafe {
            let mut state = null_mut();
            if (a.fmi2GetFMUstate)(self.c, &mut state) != Status::Ok {
                return None;
            }
            let mut size = 0;
            let mut bytes = None;
            if (a.fmi2SerializedFMUstateSize)(self.c, state, &mut size) == Status::Ok {
                let mut b = vec![0 as c_char; size];
                if (a.fmi2SerializeFMUstate)(self.c, state, ptr_mut(&mut b), size) == Status::Ok {
                    bytes = Some(b.into_iter().map(|c| c as u8).collect());
                }
            }
            (a.fmi2FreeFMUstate)(self.c, &mut state);
            bytes
        }
    }
}

impl Drop for Instance2 {
    fn drop(&mut self) {
        // SAFETY: the instance this wrapper made, freed once.
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
    }
}

fn int(v: &Val) -> i128 {
    match v {
        Val::Int(n) => *n,
        Val::Bool(b) => i128::from(*b),
        Val::F64(x) => *x as i128,
        Val::F32(x) => *x as i128,
        _ => 0,
    }
}

fn string(v: &Val) -> String {
    match v {
        Val::Str(s) => s.replace('\0', ""),
        other => format!("{other:?}"),
    }
}

/// How an FMI 3.0 instance is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Make3 {
    ModelExchange,
    CoSimulation { event_mode: bool, early_return: bool },
    ScheduledExecution,
}

/// An FMI 3.0 instance.
pub struct Instance3 {
    pub api: Api3,
    pub c: Fmi3Instance,
    pub log: Box<LogBook>,
}

// SAFETY: an instance is used by one thread at a time (moved, never shared).
unsafe impl Send for Instance3 {}

impl Instance3 {
    pub fn new(api: Api3, info: &EditionInfo, make: Make3, name: &str, logging: bool) -> Result<Instance3, String> {
        let log = Box::<LogBook>::default();
        let env = &*log as *const LogBook as *mut c_void;
        let name = CString::new(name).unwrap_or_default();
        let token = CString::new(info.identity.as_str()).unwrap_or_default();
        let path = info.resource_location.as_deref().map(|l| CString::new(l).unwrap_or_default());
        let path_ptr = path.as_ref().map_or(null(), |p| p.as_ptr());
        let on = u8::from(logging);
        // SAFETY: valid strings; the environment outlives the instance.
        let c = unsafe {
            match make {
                Make3::ModelExchange => (api.fmi3InstantiateModelExchange)(
                    name.as_ptr(),
                    token.as_ptr(),
                    path_ptr,
                    0,
                    on,
                    env,
                    Some(fmi3_logger),
                ),
                Make3::CoSimulation { event_mode, early_return } => (api.fmi3InstantiateCoSimulation)(
                    name.as_ptr(),
                    token.as_ptr(),
                    path_ptr,
                    0,
                    on,
                    u8::from(event_mode),
                    u8::from(early_return),
                    null(),
                    0,
                    env,
                    Some(fmi3_logger),
                    None,
                ),
                Make3::ScheduledExecution => (api.fmi3InstantiateScheduledExecution)(
                    name.as_ptr(),
                    token.as_ptr(),
                    path_ptr,
                    0,
                    on,
                    env,
                    Some(fmi3_logger),
                    None,
                    None,
                    None,
                ),
            }
        };
        if c.is_null() {
            return Err(format!("fmi3Instantiate* returned NULL: {}", log.last()));
        }
        Ok(Instance3 { api, c, log })
    }

    pub fn last_message(&self) -> String {
        self.log.last()
    }

    /// `fmi3Get{ty}` of `vrs` with `n` values (the sum of their elements, or deliberately another).
    pub fn get(&self, ty: Ty, vrs: &[u32], n: usize) -> (Status, Vec<Val>) {
        let a = &self.api;
        let c = self.c;
        let nv = vrs.len();
        macro_rules! get {
            ($f:ident, $t:ty, $zero:expr, $wrap:expr) => {{
                let mut v: Vec<$t> = vec![$zero; n];
                // SAFETY: arrays of `nv` and `n` elements.
                let s = unsafe { (a.$f)(c, ptr(vrs), nv, ptr_mut(&mut v), n) };
                (s, v.into_iter().map($wrap).collect())
            }};
        }
        match ty {
            Ty::F64 => get!(fmi3GetFloat64, f64, 0.0, Val::F64),
            Ty::F32 => get!(fmi3GetFloat32, f32, 0.0, Val::F32),
            Ty::I8 => get!(fmi3GetInt8, i8, 0, |x| Val::Int(x.into())),
            Ty::U8 => get!(fmi3GetUInt8, u8, 0, |x| Val::Int(x.into())),
            Ty::I16 => get!(fmi3GetInt16, i16, 0, |x| Val::Int(x.into())),
            Ty::U16 => get!(fmi3GetUInt16, u16, 0, |x| Val::Int(x.into())),
            Ty::I32 => get!(fmi3GetInt32, i32, 0, |x| Val::Int(x.into())),
            Ty::U32 => get!(fmi3GetUInt32, u32, 0, |x| Val::Int(x.into())),
            Ty::I64 => get!(fmi3GetInt64, i64, 0, |x| Val::Int(x.into())),
            Ty::U64 => get!(fmi3GetUInt64, u64, 0, |x| Val::Int(x.into())),
            Ty::Bool => get!(fmi3GetBoolean, u8, 0, |x| Val::Bool(x != 0)),
            Ty::Clock => {
                let mut v = vec![0u8; n];
                // SAFETY: arrays of `nv` elements (fmi3GetClock has no nValues).
                let s = unsafe { (a.fmi3GetClock)(c, ptr(vrs), nv, ptr_mut(&mut v)) };
                (s, v.into_iter().map(|x| Val::Bool(x != 0)).collect())
            }
            Ty::Str => {
                let mut v: Vec<*const c_char> = vec![null(); n];
                // SAFETY: arrays of `nv` and `n` elements.
                let s = unsafe { (a.fmi3GetString)(c, ptr(vrs), nv, ptr_mut(&mut v), n) };
                let ok = matches!(s, Status::Ok | Status::Warning);
                (s, v.into_iter().map(|p| Val::Str(if ok { text(p) } else { String::new() })).collect())
            }
            Ty::Bin => {
                let mut sizes = vec![0usize; n];
                let mut v: Vec<*const u8> = vec![null(); n];
                // SAFETY: arrays of `nv` and `n` elements.
                let s = unsafe { (a.fmi3GetBinary)(c, ptr(vrs), nv, ptr_mut(&mut sizes), ptr_mut(&mut v), n) };
                let ok = matches!(s, Status::Ok | Status::Warning);
                let vals = v
                    .into_iter()
                    .zip(sizes)
                    .map(|(p, size)| {
                        Val::Bin(if ok && !p.is_null() {
                            // SAFETY: the FMU returned `size` bytes at `p`.
                            unsafe { std::slice::from_raw_parts(p, size) }.to_vec()
                        } else {
                            vec![]
                        })
                    })
                    .collect();
                (s, vals)
            }
        }
    }

    /// `fmi3Set{ty}` of `vrs` with `vals` (as many as given).
    pub fn set(&self, ty: Ty, vrs: &[u32], vals: &[Val]) -> Status {
        let a = &self.api;
        let c = self.c;
        let nv = vrs.len();
        macro_rules! set {
            ($f:ident, $t:ty, $conv:expr) => {{
                let v: Vec<$t> = vals.iter().map($conv).collect();
                // SAFETY: arrays of `nv` and `v.len()` elements.
                unsafe { (a.$f)(c, ptr(vrs), nv, ptr(&v), v.len()) }
            }};
        }
        match ty {
            Ty::F64 => set!(fmi3SetFloat64, f64, |x| x.as_f64().unwrap_or(0.0)),
            Ty::F32 => set!(fmi3SetFloat32, f32, |x| match x {
                Val::F32(y) => *y,
                other => other.as_f64().unwrap_or(0.0) as f32,
            }),
            Ty::I8 => set!(fmi3SetInt8, i8, |x| int(x) as i8),
            Ty::U8 => set!(fmi3SetUInt8, u8, |x| int(x) as u8),
            Ty::I16 => set!(fmi3SetInt16, i16, |x| int(x) as i16),
            Ty::U16 => set!(fmi3SetUInt16, u16, |x| int(x) as u16),
            Ty::I32 => set!(fmi3SetInt32, i32, |x| int(x) as i32),
            Ty::U32 => set!(fmi3SetUInt32, u32, |x| int(x) as u32),
            Ty::I64 => set!(fmi3SetInt64, i64, |x| int(x) as i64),
            Ty::U64 => set!(fmi3SetUInt64, u64, |x| int(x) as u64),
            Ty::Bool => set!(fmi3SetBoolean, u8, |x| u8::from(matches!(x, Val::Bool(true)))),
            Ty::Clock => {
                let v: Vec<u8> = vals.iter().map(|x| u8::from(matches!(x, Val::Bool(true)))).collect();
                // SAFETY: arrays of `nv` elements.
                unsafe { (a.fmi3SetClock)(c, ptr(vrs), nv, ptr(&v)) }
            }
            Ty::Str => {
                let owned: Vec<CString> = vals.iter().map(|x| CString::new(string(x)).unwrap_or_default()).collect();
                let v: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
                // SAFETY: arrays of `nv` and `v.len()` elements.
                unsafe { (a.fmi3SetString)(c, ptr(vrs), nv, ptr(&v), v.len()) }
            }
            Ty::Bin => {
                let owned: Vec<Vec<u8>> =
                    vals.iter().map(|x| if let Val::Bin(b) = x { b.clone() } else { vec![] }).collect();
                let sizes: Vec<usize> = owned.iter().map(Vec::len).collect();
                let v: Vec<*const u8> = owned.iter().map(|b| b.as_ptr()).collect();
                // SAFETY: arrays of `nv` and `v.len()` elements.
                unsafe { (a.fmi3SetBinary)(c, ptr(vrs), nv, ptr(&sizes), ptr(&v), v.len()) }
            }
        }
    }

    pub fn blob(&self) -> Option<Vec<u8>> {
        let a = &self.api;
        // SAFETY: out-pointers to locals; the state is freed here.
        unsafe {
            let mut state = null_mut();
            if (a.fmi3GetFMUState)(self.c, &mut state) != Status::Ok {
                return None;
            }
            let mut size = 0;
            let mut bytes = None;
            if (a.fmi3SerializedFMUStateSize)(self.c, state, &mut size) == Status::Ok {
                let mut b = vec![0u8; size];
                if (a.fmi3SerializeFMUState)(self.c, state, ptr_mut(&mut b), size) == Status::Ok {
                    bytes = Some(b);
                }
            }
            (a.fmi3FreeFMUState)(self.c, &mut state);
            bytes
        }
    }

    /// `fmi3DoStep`: (status, eventHandlingNeeded, terminate, earlyReturn, lastSuccessfulTime).
    pub fn do_step(&self, t: f64, h: f64) -> (Status, bool, bool, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, f64::NAN);
        // SAFETY: out-pointers to locals.
        let s = unsafe { (self.api.fmi3DoStep)(self.c, t, h, 0, &mut event, &mut terminate, &mut early, &mut last) };
        (s, event != 0, terminate != 0, early != 0, last)
    }

    /// `fmi3UpdateDiscreteStates`: (status, discreteStatesNeedUpdate, terminate, next event time).
    pub fn update_discrete_states(&self) -> (Status, bool, bool, Option<f64>) {
        let (mut need, mut terminate, mut nominals, mut values, mut defined, mut next) = (0u8, 0u8, 0u8, 0u8, 0u8, 0.0);
        // SAFETY: out-pointers to locals.
        let s = unsafe {
            (self.api.fmi3UpdateDiscreteStates)(
                self.c,
                &mut need,
                &mut terminate,
                &mut nominals,
                &mut values,
                &mut defined,
                &mut next,
            )
        };
        (s, need != 0, terminate != 0, (defined != 0).then_some(next))
    }
}

impl Drop for Instance3 {
    fn drop(&mut self) {
        // SAFETY: the instance this wrapper made, freed once.
        unsafe { (self.api.fmi3FreeInstance)(self.c) };
    }
}

/// Whether a status is a success (OK or Warning).
pub fn accepted(s: Status) -> bool {
    matches!(s, Status::Ok | Status::Warning)
}
