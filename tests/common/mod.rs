//! What several test binaries share: a logger callback that records what the FMU
//! says, and `fmi2Instantiate` through it. (`mod common;` in each test file.)
#![allow(dead_code)]

pub mod callbacks;

use heli_fmu::fmi2::exports::fmi2Instantiate;
use heli_fmu::fmi2::types::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::null;
use std::sync::Mutex;

/// One logged message: `(status, category, message)`.
pub type Entry = (c_int, String, String);

/// Messages the FMU logged, in order.
pub type Log = Mutex<Vec<Entry>>;

/// The logger callback. Rust cannot define a C-variadic function; on x86-64
/// and AArch64 Linux a call through the variadic type with these six pointer
/// and integer arguments reaches this non-variadic one unchanged, and the FMU
/// always calls it as `(…, "%s", message)`.
extern "C" fn record(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    assert_eq!(text(format), "%s", "the message must never be the format string");
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push((status, text(category), text(message)));
}

/// A log and the callbacks that fill it; both boxed, so that the pointers the
/// FMU keeps stay valid while this lives.
pub struct Logger {
    pub log: Box<Log>,
    pub callbacks: Box<CallbackFunctions>,
}

impl std::fmt::Debug for Logger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Logger").field("log", &self.log).finish()
    }
}

impl Logger {
    pub fn new() -> Logger {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let logger: LoggerCallback = unsafe { std::mem::transmute(record as extern "C" fn(_, _, _, _, _, _)) };
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(logger),
            allocate_memory: Some(callbacks::allocate),
            free_memory: Some(callbacks::release),
            step_finished: None,
            component_environment: &*log as *const Log as *mut c_void,
        });
        Logger { log, callbacks }
    }

    /// `fmi2Instantiate(name, fmu_type, guid, NULL, these callbacks, visible = false, logging_on)`.
    pub fn instantiate(&self, name: &str, fmu_type: c_int, guid: &str, logging_on: bool) -> Fmi2Component {
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        unsafe {
            fmi2Instantiate(name.as_ptr(), fmu_type, guid.as_ptr(), null(), &*self.callbacks, 0, logging_on as c_int)
        }
    }

    /// The last message logged, if any.
    pub fn last(&self) -> Option<Entry> {
        self.log.lock().unwrap().last().cloned()
    }

    /// How many messages were logged.
    pub fn len(&self) -> usize {
        self.log.lock().unwrap().len()
    }
}
