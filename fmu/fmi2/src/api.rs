//! The FMI 2.0 C functions, generic over the model. [`crate::export_fmu!`] instantiates them
//! with `#[no_mangle]` names in a model's cdylib. Every function checks its pointers, catches
//! panics (a panic across `extern "C"` would abort the importing tool) and logs why it refused.

use crate::ffi::*;
use crate::instance::{error, CallResult, Instance, Snapshot};
use crate::{BaseType, Context, Logger, Model};
use std::ffi::CStr;
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

pub(crate) const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"
const SNAPSHOT_MAGIC: u64 = 0x464d_4932_534e_4150; // "FMI2SNAP"

#[repr(C)]
pub(crate) struct Handle<M: Model> {
    pub(crate) magic: u64,
    pub(crate) instance: Instance<M>,
}

#[repr(C)]
pub(crate) struct SnapshotHandle {
    pub(crate) magic: u64,
    pub(crate) snapshot: Snapshot,
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

pub(crate) unsafe fn handle<'a, M: Model>(c: Fmi2Component) -> Option<&'a mut Handle<M>> {
    let h = (c as *mut Handle<M>).as_mut()?;
    (h.magic == INSTANCE_MAGIC).then_some(h)
}

/// Run `f` on the instance behind `c`: refuse a null or foreign pointer, log a refused call,
/// and turn a panic into fmi2Error with the instance marked as broken.
pub(crate) unsafe fn with<M: Model>(
    c: Fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Fmi2Status {
    let Some(h) = handle::<M>(c) else {
        return Fmi2Status::Error;
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut h.instance))) {
        Ok(Ok(())) => Fmi2Status::Ok,
        Ok(Err(e)) => {
            h.instance.logger.log(e.status, &e.message);
            e.status
        }
        Err(payload) => {
            h.instance.poison();
            h.instance
                .logger
                .error(&format!("{call}: internal error (panic): {}", panic_message(&*payload)));
            Fmi2Status::Error
        }
    }
}

pub(crate) unsafe fn c_str<'a>(s: Fmi2String) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        CStr::from_ptr(s).to_str().ok()
    }
}

pub(crate) unsafe fn slice<'a, T>(call: &str, what: &str, p: *const T, n: usize) -> CallResult<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        error(format!("{call}: {what} is a null pointer for {n} elements"))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(call: &str, what: &str, p: *mut T, n: usize) -> CallResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        error(format!("{call}: {what} is a null pointer for {n} elements"))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// The resource folder from a `file:` URI: `file:///a/b`, `file://localhost/a/b`, `file:/a/b`,
/// percent-encoded or not.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri
        .strip_prefix("file://localhost")
        .or_else(|| uri.strip_prefix("file://"))
        .or_else(|| uri.strip_prefix("file:"))?;
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let path = String::from_utf8(out).ok()?;
    path.starts_with('/').then(|| PathBuf::from(path))
}

/// Whether the importer's GUID (FMI 3.0: instantiation token) is this FMU's; if not, logged,
/// `what` naming the call and the argument.
pub(crate) unsafe fn token_matches<M: Model>(token: Fmi2String, what: &str, logger: &Logger) -> bool {
    match c_str(token) {
        Some(t) if t == M::info().guid => true,
        t => {
            let t = t.map_or_else(|| "null".to_string(), |t| format!("{t:?}"));
            logger.error(&format!("{what} {t} does not match this FMU's {}", M::info().guid));
            false
        }
    }
}

/// A new instance behind a handle (both standards' instantiate functions), or null with the
/// reason logged through `loud` (a logger with logging on: the instance's own never came to be).
pub(crate) fn new_handle<M: Model>(
    instance_name: String,
    resources: Option<PathBuf>,
    logger: Logger,
    call: &str,
    loud: impl FnOnce() -> Logger,
) -> Fmi2Component {
    let context = Context {
        instance_name,
        resources,
    };
    match Instance::<M>::new(context, logger) {
        Ok(mut instance) => {
            if call.starts_with("fmi3") {
                instance.speak_fmi3();
            }
            Box::into_raw(Box::new(Handle {
                magic: INSTANCE_MAGIC,
                instance,
            })) as Fmi2Component
        }
        Err(e) => {
            loud().error(&format!("{call}: {e}"));
            std::ptr::null_mut()
        }
    }
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// FMI 2.0 `fmi2Instantiate` contract.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let functions = functions.as_ref().copied();
        let name = c_str(instance_name).unwrap_or("").to_string();
        let logger = Logger::new(functions.as_ref(), &name, logging_on != 0);
        let info = M::info();
        if fmu_type != Fmi2Type::CoSimulation as c_int {
            logger.error(&format!(
                "fmi2Instantiate: {} is a co-simulation FMU; fmuType {fmu_type} requested",
                info.model_identifier
            ));
            return std::ptr::null_mut();
        }
        if !token_matches::<M>(guid, "fmi2Instantiate: GUID", &logger) {
            return std::ptr::null_mut();
        }
        let resources = c_str(resource_location).and_then(resource_path);
        new_handle::<M>(name, resources, logger, "fmi2Instantiate", || {
            Logger::new(functions.as_ref(), c_str(instance_name).unwrap_or(""), true)
        })
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` from [`instantiate`] or null.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if let Some(h) = handle::<M>(c) {
        h.magic = 0;
        let boxed = Box::from_raw(h as *mut Handle<M>);
        let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with::<M>(c, "fmi2SetDebugLogging", |inst| {
        let cats = slice("fmi2SetDebugLogging", "categories", categories, n)?;
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            match c_str(p) {
                Some(s) => names.push(s.to_string()),
                None => return error("fmi2SetDebugLogging: a category is null or not UTF-8"),
            }
        }
        inst.set_debug_logging(on != 0, names)
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: Fmi2Boolean,
    stop: f64,
) -> Fmi2Status {
    with::<M>(c, "fmi2SetupExperiment", |i| {
        i.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start,
            (stop_defined != 0).then_some(stop),
        )
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with::<M>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode())
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with::<M>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode())
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with::<M>(c, "fmi2Terminate", |i| i.terminate())
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with::<M>(c, "fmi2Reset", |i| i.reset())
}

/// Get values of one base type; `convert` turns the stored f64 into the C type.
pub(crate) unsafe fn get_typed<M: Model, T>(
    c: Fmi2Component,
    call: &str,
    ty: BaseType,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut T,
    convert: impl Fn(f64) -> T,
) -> Fmi2Status {
    with::<M>(c, call, |i| {
        let vrs = slice(call, "vr", vr, n)?;
        let out = slice_mut(call, "value", out, n)?;
        i.get_into(call, ty, vrs, out, convert)
    })
}

pub(crate) unsafe fn set_typed<M: Model, T: Copy>(
    c: Fmi2Component,
    call: &str,
    ty: BaseType,
    vr: *const Fmi2ValueReference,
    n: usize,
    values: *const T,
    convert: impl Fn(T) -> f64,
) -> Fmi2Status {
    with::<M>(c, call, |i| {
        let vrs = slice(call, "vr", vr, n)?;
        let values = slice(call, "value", values, n)?;
        i.set_from(call, ty, vrs, values, convert)
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_real<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    v: *mut Fmi2Real,
) -> Fmi2Status {
    get_typed::<M, f64>(c, "fmi2GetReal", BaseType::Real, vr, n, v, |x| x)
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_integer<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    v: *mut Fmi2Integer,
) -> Fmi2Status {
    get_typed::<M, Fmi2Integer>(c, "fmi2GetInteger", BaseType::Integer, vr, n, v, |x| x as Fmi2Integer)
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    v: *mut Fmi2Boolean,
) -> Fmi2Status {
    get_typed::<M, Fmi2Boolean>(c, "fmi2GetBoolean", BaseType::Boolean, vr, n, v, |x| {
        (x != 0.0) as Fmi2Boolean
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_real<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    v: *const Fmi2Real,
) -> Fmi2Status {
    set_typed::<M, f64>(c, "fmi2SetReal", BaseType::Real, vr, n, v, |x| x)
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_integer<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    v: *const Fmi2Integer,
) -> Fmi2Status {
    set_typed::<M, Fmi2Integer>(c, "fmi2SetInteger", BaseType::Integer, vr, n, v, |x| x as f64)
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    v: *const Fmi2Boolean,
) -> Fmi2Status {
    set_typed::<M, Fmi2Boolean>(c, "fmi2SetBoolean", BaseType::Boolean, vr, n, v, |x| {
        if x != 0 {
            1.0
        } else {
            0.0
        }
    })
}

/// String variables are not used by the project's models: every reference is refused by name.
unsafe fn strings_unsupported<M: Model>(
    c: Fmi2Component,
    call: &str,
    vr: *const Fmi2ValueReference,
    n: usize,
) -> Fmi2Status {
    refuse_type::<M>(c, call, vr, n, |v| {
        format!("is {}; String variables are not supported", v.base_type.name())
    })
}

/// A call for a type no variable of this FMU has: refused, naming the first reference (unknown,
/// or its variable and `why`).
///
/// # Safety
/// The typed getters' and setters' contract, FMI 2.0 or 3.0.
pub(crate) unsafe fn refuse_type<M: Model>(
    c: Fmi2Component,
    call: &str,
    vr: *const Fmi2ValueReference,
    n: usize,
    why: impl Fn(&crate::Variable) -> String,
) -> Fmi2Status {
    with::<M>(c, call, |_| {
        let vrs = slice(call, "vr", vr, n)?;
        match vrs.first().map(|&r| (r, M::info().variable(r))) {
            None => Ok(()),
            Some((r, None)) => error(format!("{call}: unknown value reference {r}")),
            Some((_, Some(v))) => error(format!("{call}: variable {:?} {}", v.name, why(v))),
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    _v: *mut Fmi2String,
) -> Fmi2Status {
    strings_unsupported::<M>(c, "fmi2GetString", vr, n)
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    _v: *const Fmi2String,
) -> Fmi2Status {
    strings_unsupported::<M>(c, "fmi2SetString", vr, n)
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn do_step<M: Model>(c: Fmi2Component, t: f64, h: f64, _no_set_prior: Fmi2Boolean) -> Fmi2Status {
    with::<M>(c, "fmi2DoStep", |i| i.do_step(t, h))
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
    with::<M>(c, "fmi2CancelStep", |_| {
        error("fmi2CancelStep: fmi2DoStep never returns fmi2Pending here")
    })
}

pub(crate) unsafe fn snapshot<'a>(call: &str, s: Fmi2FmuState) -> CallResult<&'a mut SnapshotHandle> {
    match (s as *mut SnapshotHandle).as_mut() {
        Some(h) if h.magic == SNAPSHOT_MAGIC => Ok(h),
        Some(_) => error(format!("{call}: the FMUstate pointer is not a state of this FMU")),
        None => error(format!("{call}: the FMUstate is null")),
    }
}

pub(crate) fn new_snapshot(s: Snapshot) -> Fmi2FmuState {
    Box::into_raw(Box::new(SnapshotHandle {
        magic: SNAPSHOT_MAGIC,
        snapshot: s,
    })) as Fmi2FmuState
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with::<M>(c, "fmi2GetFMUstate", |i| {
        let Some(slot) = state.as_mut() else {
            return error("fmi2GetFMUstate: FMUstate* is null");
        };
        let s = i.save_state();
        if slot.is_null() {
            *slot = new_snapshot(s);
        } else {
            snapshot("fmi2GetFMUstate", *slot)?.snapshot = s;
        }
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    with::<M>(c, "fmi2SetFMUstate", |i| {
        i.restore_state(&snapshot("fmi2SetFMUstate", state)?.snapshot)
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with::<M>(c, "fmi2FreeFMUstate", |_| {
        let Some(slot) = state.as_mut() else { return Ok(()) };
        if slot.is_null() {
            return Ok(());
        }
        let h = snapshot("fmi2FreeFMUstate", *slot)?;
        h.magic = 0;
        drop(Box::from_raw(h as *mut SnapshotHandle));
        *slot = std::ptr::null_mut();
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with::<M>(c, "fmi2SerializedFMUstateSize", |_| {
        let s = snapshot("fmi2SerializedFMUstateSize", state)?;
        let Some(size) = size.as_mut() else {
            return error("fmi2SerializedFMUstateSize: size* is null");
        };
        *size = s.snapshot.bytes.len();
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with::<M>(c, "fmi2SerializeFMUstate", |_| {
        let s = snapshot("fmi2SerializeFMUstate", state)?;
        let need = s.snapshot.bytes.len();
        if size < need {
            return error(format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes, the state needs {need}"
            ));
        }
        let out = slice_mut("fmi2SerializeFMUstate", "serializedState", bytes as *mut u8, need)?;
        out.copy_from_slice(&s.snapshot.bytes);
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with::<M>(c, "fmi2DeSerializeFMUstate", |_| {
        let Some(slot) = state.as_mut() else {
            return error("fmi2DeSerializeFMUstate: FMUstate* is null");
        };
        let data = slice("fmi2DeSerializeFMUstate", "serializedState", bytes as *const u8, size)?;
        let s = Instance::<M>::check_serialized(data)?;
        if slot.is_null() {
            *slot = new_snapshot(s);
        } else {
            snapshot("fmi2DeSerializeFMUstate", *slot)?.snapshot = s;
        }
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn unsupported<M: Model>(c: Fmi2Component, call: &str, why: &str) -> Fmi2Status {
    with::<M>(c, call, |_| error(format!("{call}: {why}")))
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut Fmi2Status) -> Fmi2Status {
    let _ = value;
    with::<M>(c, "fmi2GetStatus", |_| {
        error(format!("fmi2GetStatus: status kind {kind} is only defined after fmi2DoStep returned fmi2Pending, which never happens here"))
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_real_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut Fmi2Real) -> Fmi2Status {
    with::<M>(c, "fmi2GetRealStatus", |i| {
        let Some(v) = value.as_mut() else {
            return error("fmi2GetRealStatus: value* is null");
        };
        if kind != Fmi2StatusKind::LastSuccessfulTime as c_int {
            return error(format!(
                "fmi2GetRealStatus: status kind {kind} has no Real value (only fmi2LastSuccessfulTime)"
            ));
        }
        *v = i.time();
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_boolean_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut Fmi2Boolean) -> Fmi2Status {
    with::<M>(c, "fmi2GetBooleanStatus", |_| {
        let Some(v) = value.as_mut() else {
            return error("fmi2GetBooleanStatus: value* is null");
        };
        if kind != Fmi2StatusKind::Terminated as c_int {
            return error(format!(
                "fmi2GetBooleanStatus: status kind {kind} has no Boolean value (only fmi2Terminated)"
            ));
        }
        // the model never asks the master to stop
        *v = FMI2_FALSE;
        Ok(())
    })
}
