//! Log messages through the importer's logger callback, filtered by the
//! `LogCategories` of the model description (honoured by `fmi2SetDebugLogging`
//! and `fmi3SetDebugLogging`). Each edition's callback has its own C signature:
//! the ABI wraps it in a [`LogSink`], the only part that calls C.

use super::{Edition, Status};
use crate::description::variables::log_categories;
use std::ffi::{CStr, CString};

/// The importer's logger callback of one edition, with its environment pointer.
pub trait LogSink: Send {
    /// Hands one message to the importer (`message` is never a format string).
    fn send(&self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr);
}

/// The category a status is reported under.
pub fn category_of(status: Status) -> &'static str {
    match status {
        Status::Ok => "logEvents",
        Status::Warning => "logStatusWarning",
        Status::Discard => "logStatusDiscard",
        Status::Error => "logStatusError",
        Status::Fatal => "logStatusFatal",
        Status::Pending => "logStatusPending",
    }
}

const LOG_ALL: &str = "logAll";

/// Where and what an instance logs.
pub struct Logger {
    sink: Option<Box<dyn LogSink>>,
    instance_name: CString,
    /// One flag per entry of `log_categories()`.
    enabled: Vec<bool>,
}

impl Logger {
    /// The categories enabled at instantiation, by edition:
    ///
    /// - FMI 2.0: errors and warnings are reported from the start (a user wants
    ///   to know why a call failed); event messages only when `logging_on`.
    ///   FMI 2.0.5 §2.1.5 lets `loggingOn = fmi2False` disable "debug logging",
    ///   and "Which LogCategories the FMU sets is unspecified"; §2.1.3 expects
    ///   the logger to have been called before fmi2Error or fmi2Warning.
    /// - FMI 3.0: nothing when `logging_on` is false. §2.3.1: "If loggingOn =
    ///   fmi3False, then any logging is disabled and the logMessage callback
    ///   function must not be called by the FMU"; §2.2.4 asks for a message
    ///   before an error "respecting the current logging settings".
    ///   `fmi3SetDebugLogging` turns categories on again.
    pub fn new(sink: Option<Box<dyn LogSink>>, name: &str, logging_on: bool, edition: Edition) -> Self {
        let instance_name = CString::new(name.replace('\0', " ")).unwrap_or_default();
        let enabled = log_categories()
            .iter()
            .map(|(category, _)| match edition {
                Edition::Fmi2 => logging_on || category.starts_with("logStatus"),
                Edition::Fmi3 => logging_on,
            })
            .collect();
        Logger { sink, instance_name, enabled }
    }

    /// `fmi2SetDebugLogging`: no categories = all of them; `logAll` = all of them.
    pub fn set_categories(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let known = log_categories();
        if let Some(unknown) = categories.iter().find(|c| !known.iter().any(|(k, _)| k == *c)) {
            let names: Vec<&str> = known.iter().map(|(k, _)| *k).collect();
            return Err(format!("unknown log category \"{unknown}\"; the categories are {}", names.join(", ")));
        }
        if categories.is_empty() || categories.contains(&LOG_ALL) {
            self.enabled.iter_mut().for_each(|e| *e = on);
        } else {
            for (flag, (name, _)) in self.enabled.iter_mut().zip(known) {
                if categories.contains(name) {
                    *flag = on;
                }
            }
        }
        Ok(())
    }

    /// Whether a message of `category` reaches the callback.
    pub fn is_enabled(&self, category: &str) -> bool {
        self.sink.is_some()
            && log_categories().iter().zip(&self.enabled).any(|((name, _), &on)| on && *name == category)
    }

    /// Sends `message` if its category is enabled; the message is built only then.
    pub fn log(&self, status: Status, message: impl FnOnce() -> String) {
        let category = category_of(status);
        if !self.is_enabled(category) {
            return;
        }
        let Some(sink) = &self.sink else { return };
        let text = CString::new(message().replace('\0', " ")).unwrap_or_default();
        let category = CString::new(category).unwrap_or_default();
        sink.send(&self.instance_name, status, &category, &text);
    }
}
