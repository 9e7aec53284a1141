//! The FMI 3.0 Co-Simulation C functions, generic over the model, on the same [`Instance`] state
//! machine as FMI 2.0 ([`crate::api`]): one binary exports both APIs, and an FMU's FMI 3.0
//! archive (`cpg3.fmu`) holds the same library beside an FMI 3.0 model description.
//!
//! Mapping: Float64 ↔ Real, Int32 and Int64 ↔ Integer (an enumeration is an Int64 in FMI 3.0),
//! Boolean ↔ Boolean; the other types, clocks, event mode, intermediate updates, Model Exchange
//! and Scheduled Execution are refused with a logged reason. `fmi3Status` has FMI 2.0's values.
//! Instantiation requires `eventModeUsed = false` and no required intermediate variables; the
//! instance then runs in step mode after initialization, as FMI 2.0's does.

use crate::api::{c_str, get_typed, new_handle, refuse_type, resource_path, set_typed, token_matches, with};
use crate::ffi::{Fmi2Status, Fmi3LogMessageCallback};
use crate::instance::error;
use crate::{BaseType, Logger, Model};
use std::os::raw::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type Fmi3Instance = *mut c_void;
/// `fmi3Boolean` is C's `bool`; read as a byte so that no value is undefined behaviour.
pub type Fmi3Boolean = u8;

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// FMI 3.0 `fmi3InstantiateCoSimulation` contract.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: *const c_char,
    token: *const c_char,
    resource_path_: *const c_char,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    _required: *const u32,
    n_required: usize,
    environment: *mut c_void,
    log_message: Fmi3LogMessageCallback,
    _intermediate_update: *mut c_void,
) -> Fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str(instance_name).unwrap_or("").to_string();
        let logger = Logger::new3(log_message, environment, &name, logging_on != 0);
        if !token_matches::<M>(token, "fmi3InstantiateCoSimulation: instantiationToken", &logger) {
            return std::ptr::null_mut();
        }
        if event_mode_used != 0 || n_required != 0 {
            logger.error(
                "fmi3InstantiateCoSimulation: this FMU has no event mode and no intermediate variables \
                 (eventModeUsed and requiredIntermediateVariables must be off)",
            );
            return std::ptr::null_mut();
        }
        // FMI 3.0 gives the resource folder as a path (with a trailing separator); accept a URI too
        let resources = c_str(resource_path_).and_then(|p| {
            if p.starts_with("file:") {
                resource_path(p)
            } else if p.starts_with('/') {
                Some(std::path::PathBuf::from(p))
            } else {
                None
            }
        });
        new_handle::<M>(name, resources, logger, "fmi3InstantiateCoSimulation", || {
            Logger::new3(log_message, environment, c_str(instance_name).unwrap_or(""), true)
        })
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// FMI 3.0 `fmi3EnterInitializationMode` contract: the experiment's set-up and the mode change.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: Fmi3Instance,
    tolerance_defined: Fmi3Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: Fmi3Boolean,
    stop: f64,
) -> Fmi2Status {
    with::<M>(c, "fmi3EnterInitializationMode", |i| {
        i.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start,
            (stop_defined != 0).then_some(stop),
        )?;
        i.enter_initialization_mode()
    })
}

/// `nValues` must equal `nvr` for scalar variables.
fn same_count(call: &str, nvr: usize, n_values: usize) -> crate::instance::CallResult {
    if nvr == n_values {
        Ok(())
    } else {
        error(format!(
            "{call}: {nvr} value references but nValues = {n_values} (every variable here is a scalar)"
        ))
    }
}

/// # Safety
/// FMI 3.0 `fmi3Get<Type>` contract, for a type this layer maps onto `ty`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get<M: Model, T>(
    c: Fmi3Instance,
    call: &str,
    ty: BaseType,
    vr: *const u32,
    nvr: usize,
    out: *mut T,
    n_values: usize,
    convert: impl Fn(f64) -> T,
) -> Fmi2Status {
    if let Err(e) = same_count(call, nvr, n_values) {
        return with::<M>(c, call, |_| Err(e));
    }
    get_typed::<M, T>(c, call, ty, vr, nvr, out, convert)
}

/// # Safety
/// FMI 3.0 `fmi3Set<Type>` contract, for a type this layer maps onto `ty`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn set<M: Model, T: Copy>(
    c: Fmi3Instance,
    call: &str,
    ty: BaseType,
    vr: *const u32,
    nvr: usize,
    values: *const T,
    n_values: usize,
    convert: impl Fn(T) -> f64,
) -> Fmi2Status {
    if let Err(e) = same_count(call, nvr, n_values) {
        return with::<M>(c, call, |_| Err(e));
    }
    set_typed::<M, T>(c, call, ty, vr, nvr, values, convert)
}

/// A type no variable of this FMU has: every reference is refused by name.
///
/// # Safety
/// FMI 3.0 contract of the typed getters and setters.
pub unsafe fn no_such_type<M: Model>(c: Fmi3Instance, call: &str, ty: &str, vr: *const u32, nvr: usize) -> Fmi2Status {
    refuse_type::<M>(c, call, vr, nvr, |v| {
        format!("is not a {ty} (its FMI 3.0 type is that of a {})", v.base_type.name())
    })
}

/// # Safety
/// FMI 3.0 `fmi3DoStep` contract.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: Fmi3Instance,
    t: f64,
    h: f64,
    _no_set_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi2Status {
    with::<M>(c, "fmi3DoStep", |i| {
        let result = i.do_step(t, h);
        for flag in [event_handling_needed, terminate_simulation, early_return] {
            if let Some(f) = flag.as_mut() {
                *f = 0;
            }
        }
        if let Some(time) = last_successful_time.as_mut() {
            *time = i.time();
        }
        result
    })
}

/// # Safety
/// FMI 3.0 contract.
pub unsafe fn unsupported<M: Model>(c: Fmi3Instance, call: &str, why: &str) -> Fmi2Status {
    with::<M>(c, call, |_| error(format!("{call}: {why}")))
}
