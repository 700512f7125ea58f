//! The FMI 3.0 logger callback (`fmi3LogMessageCallback`) as a [`LogSink`].
//! It has no instance-name argument (the importer knows its instance by its
//! environment); the name leads the message instead.

use super::types::{Fmi3InstanceEnvironment, LogMessageCallback};
use crate::logging::LogSink;
use crate::Status;
use std::ffi::{CStr, CString};

/// The importer's `logMessage` and its `instanceEnvironment`.
pub struct Fmi3Sink {
    pub callback: LogMessageCallback,
    pub environment: Fmi3InstanceEnvironment,
}

// SAFETY: the environment pointer is only handed back to the importer's own
// callback; FMI forbids calling one instance from two threads at once.
unsafe impl Send for Fmi3Sink {}

impl LogSink for Fmi3Sink {
    fn send(&self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        let text = format!("{}: {}", instance_name.to_string_lossy(), message.to_string_lossy());
        let text = CString::new(text).unwrap_or_default();
        // SAFETY: the importer gave us this callback for exactly this use; both
        // strings are NUL-terminated and live for the call.
        unsafe { (self.callback)(self.environment, status, category.as_ptr(), text.as_ptr()) };
    }
}
