//! Messages to the importer's logger callback, filtered by the FMI log categories.

use crate::ffi::{
    Fmi2CallbackFunctions, Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status, Fmi3LogMessageCallback,
};
use std::ffi::CString;

/// The log categories the layer writes to. Every model description must declare them (its
/// `<LogCategories>`); a test of each FMU crate checks that.
pub const CATEGORIES: [&str; 5] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logAll",
];

/// The logger of one instance: the importer's callback, the instance name, and which
/// categories debug logging switched on.
pub struct Logger {
    callback: Fmi2CallbackLogger,
    /// an FMI 3.0 importer's callback (then `callback` is none)
    callback3: Fmi3LogMessageCallback,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    /// Enabled categories; empty = all (FMI: `nCategories = 0`).
    enabled: Vec<String>,
}

fn c_string(s: &str) -> CString {
    // interior NULs would truncate the message in C; make them visible instead
    CString::new(s.replace('\0', "\\0")).expect("no NUL after replace")
}

impl Logger {
    pub(crate) fn new(functions: Option<&Fmi2CallbackFunctions>, instance_name: &str, logging_on: bool) -> Self {
        Logger {
            callback: functions.and_then(|f| f.logger),
            callback3: None,
            environment: functions.map_or(std::ptr::null_mut(), |f| f.component_environment),
            instance_name: c_string(instance_name),
            logging_on,
            enabled: Vec::new(),
        }
    }

    /// The logger of an FMI 3.0 instance: its `logMessage` callback and environment.
    pub(crate) fn new3(
        callback: Fmi3LogMessageCallback,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback3: callback,
            environment,
            ..Self::new(None, instance_name, logging_on)
        }
    }

    /// A logger that drops everything: for models used as plain Rust, without an importer.
    pub fn silent() -> Self {
        Self::new(None, "", false)
    }

    pub(crate) fn set_debug_logging(&mut self, on: bool, categories: Vec<String>) {
        self.logging_on = on;
        self.enabled = categories;
    }

    fn category_enabled(&self, category: &str) -> bool {
        self.logging_on && (self.enabled.is_empty() || self.enabled.iter().any(|c| c == category || c == "logAll"))
    }

    /// Send a message. Errors and discards always go out (an importer must learn why a call
    /// failed even with debug logging off); the rest only when its category is enabled.
    pub fn log(&self, status: Fmi2Status, message: &str) {
        let category = match status {
            Fmi2Status::Error | Fmi2Status::Fatal => "logStatusError",
            Fmi2Status::Discard => "logStatusDiscard",
            Fmi2Status::Warning => "logStatusWarning",
            _ => "logEvents",
        };
        let always = matches!(status, Fmi2Status::Error | Fmi2Status::Fatal | Fmi2Status::Discard);
        if !(always || self.category_enabled(category)) {
            return;
        }
        let category = c_string(category);
        let message = c_string(message);
        if let Some(callback) = self.callback3 {
            // SAFETY: the importer gave us this callback for this environment
            unsafe { callback(self.environment, status, category.as_ptr(), message.as_ptr()) };
            return;
        }
        let Some(callback) = self.callback else { return };
        // SAFETY: the importer gave us this callback for this environment; the format "%s"
        // consumes exactly one C string argument.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }

    pub fn event(&self, message: &str) {
        self.log(Fmi2Status::Ok, message);
    }

    pub fn warning(&self, message: &str) {
        self.log(Fmi2Status::Warning, message);
    }

    pub fn error(&self, message: &str) {
        self.log(Fmi2Status::Error, message);
    }
}
