//! What a model implements to become an FMU.

use crate::{Logger, ModelInfo, Values};
use std::path::PathBuf;

/// What the importer told `fmi2Instantiate`.
#[derive(Debug, Clone)]
pub struct Context {
    pub instance_name: String,
    /// The FMU's `resources/` folder, when the importer gave a `file:` URI.
    pub resources: Option<PathBuf>,
}

/// The outcome of one model step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    Ok,
    /// The step could not be completed (e.g. the integrator gave up); the reason is logged, the
    /// instance goes to the step-failed mode and can be rolled back with `fmi2SetFMUstate`.
    Discard(String),
    /// The model is broken; the instance goes to the error mode.
    Error(String),
}

/// A co-simulation model. The FMI layer ([`crate::Instance`]) owns the variable values
/// ([`Values`]): it checks every call, type, mode, range and NaN before the model sees a value,
/// so a model only does physics.
pub trait Model: Sized + 'static {
    /// The description generated from the model's XML.
    fn info() -> &'static ModelInfo;

    /// Create the model (fmi2Instantiate, fmi2Reset).
    fn new(context: &Context) -> Result<Self, String>;

    /// Compute the initial state and outputs from the current parameter and input values. Called
    /// when outputs are read in initialization mode and at `fmi2ExitInitializationMode`; must not
    /// depend on how often it was called before.
    fn initialize(&mut self, start_time: f64, values: &mut Values, log: &Logger) -> Result<(), String>;

    /// Advance from `time` to `time + step` with the inputs in `values`; write the outputs at
    /// `time + step` into `values`.
    fn do_step(&mut self, time: f64, step: f64, values: &mut Values, log: &Logger) -> StepOutcome;

    /// The model's own state (everything not in [`Values`]), e.g. with [`crate::state::encode`].
    fn save(&self) -> Vec<u8>;

    /// Rules between values that a single variable's range cannot say (e.g. a threshold that
    /// must stay below another). Called before a set of tunable parameters in step mode takes
    /// effect and when a state is restored, so that a value that would break the next step is
    /// refused at the call that gives it; the default has none.
    fn check(_values: &Values) -> Result<(), String> {
        Ok(())
    }

    /// Restore what [`Model::save`] produced, together with the variable values saved with it
    /// (a model may need its parameters to rebuild itself, e.g. in a fresh instance). On error
    /// the model must be left unchanged.
    fn restore(&mut self, bytes: &[u8], values: &Values) -> Result<(), String>;
}
