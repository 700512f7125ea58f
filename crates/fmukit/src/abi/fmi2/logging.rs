//! The FMI 2.0 logger callback (`fmi2CallbackLogger`, variadic) as a [`LogSink`].

use super::types::{Fmi2ComponentEnvironment, LoggerCallback};
use crate::logging::LogSink;
use crate::Status;
use std::ffi::{c_int, CStr};

/// The importer's `fmi2CallbackLogger` and its `componentEnvironment`.
pub struct Fmi2Sink {
    pub callback: LoggerCallback,
    pub environment: Fmi2ComponentEnvironment,
}

// SAFETY: the environment pointer is only handed back to the importer's own
// callback; FMI forbids calling one instance from two threads at once.
unsafe impl Send for Fmi2Sink {}

impl LogSink for Fmi2Sink {
    fn send(&self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: the importer gave us this callback for exactly this use. The
        // message travels as an argument of "%s", never as the format string.
        unsafe {
            (self.callback)(
                self.environment,
                instance_name.as_ptr(),
                status as c_int,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}
