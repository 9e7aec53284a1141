//! The project's one FMI 2.0 Co-Simulation export layer, shared by `cpg.fmu` and `body.fmu`.
//!
//! A model implements [`Model`] (initialize, step, save/restore its own state) over the variable
//! table generated from its `modelDescription/*.xml` (crate `fmi2-model-description`), and calls
//! [`export_fmu!`] once. The layer does the rest, identically for every FMU:
//! - all FMI 2.0 CS symbols, unsupported ones returning fmi2Error with a reason;
//! - the FMI 2.0 state machine (which call in which mode; fixed parameters only before
//!   `fmi2ExitInitializationMode`; DoStep only in step mode, on the current time, with h > 0);
//! - value checks on every set: unknown reference, wrong base type, not settable, NaN/inf,
//!   outside min/max; a refused call changes nothing;
//! - logging through the importer's callback with the categories in [`logger::CATEGORIES`];
//! - panics caught at the boundary (the instance goes to the error mode);
//! - complete FMU state (mode, times, every value, model state) for get/set and a versioned,
//!   checksummed serialization;
//! - any number of instances per process, no global state.
//!
//! Written by hand: no crate exports FMI 2.0 CS with state serialization (see the design notes).

pub mod api;
pub mod api3;
mod export;
pub mod ffi;
pub mod forge;
mod instance;
pub mod logger;
mod model;
mod start_values;
pub mod state;
mod variables;

pub use ffi::Fmi2Status;
pub use instance::{CallError, Instance, Mode, Snapshot};
pub use logger::Logger;
pub use model::{Context, Model, StepOutcome};
pub use variables::{BaseType, Causality, ModelInfo, Values, Variability, Variable};

#[cfg(test)]
mod tests;
