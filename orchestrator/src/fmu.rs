//! A small FMI 2.0 and FMI 3.0 Co-Simulation importer on `libloading` (FMI 3.0: its scalar
//! Float64, Int32 and Boolean variables, seen as FMI 2.0's Real, Integer and Boolean through
//! [`fmi2_model_description::fmi3`]).
//!
//! Why not the `fmi` crate 0.8 (measured; the top README's "departs" section has the numbers):
//! it unpacks an FMU at every import (5× this importer's cached load for body.fmu), its logger
//! callback and status conversion panic on statuses a foreign FMU can return, an FMU's messages
//! go to the process-wide `log` facade instead of the failing call's error, and deserialized
//! states stay allocated until the instance drops. This importer is the handful of calls the
//! master needs, with errors that carry the FMU's own log messages. The C types are the export
//! layer's ([`fmi2_export::ffi`]), so both sides share one definition.

use fmi2_export::ffi::*;
use fmi2_model_description::{ModelDescription, ScalarVariable};
use std::ffi::{CStr, CString};
use std::fmt;
use std::os::raw::{c_char, c_int, c_void};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// A failed FMU call or load; the message names the FMU, the call and what the FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuError {
    pub fmu: String,
    pub call: String,
    pub status: Option<Fmi2Status>,
    pub messages: Vec<String>,
}

impl fmt::Display for FmuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.fmu, self.call)?;
        if let Some(s) = self.status {
            write!(f, " returned {s:?}")?;
        }
        if !self.messages.is_empty() {
            write!(f, ": {}", self.messages.join("; "))?;
        }
        Ok(())
    }
}

impl std::error::Error for FmuError {}

/// A status as the FMU returns it: read as a plain integer, since an FMU may return a value
/// FMI 2.0 does not define (reading that as [`Fmi2Status`] would be undefined behaviour).
type RawStatus = c_int;

/// The status an FMU returned, or the raw value when FMI 2.0 defines none for it.
fn status_of(raw: RawStatus) -> Result<Fmi2Status, RawStatus> {
    Ok(match raw {
        0 => Fmi2Status::Ok,
        1 => Fmi2Status::Warning,
        2 => Fmi2Status::Discard,
        3 => Fmi2Status::Error,
        4 => Fmi2Status::Fatal,
        5 => Fmi2Status::Pending,
        other => return Err(other),
    })
}

type InstantiateFn = unsafe extern "C" fn(
    Fmi2String,
    c_int,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
type ComponentFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
type SetupFn = unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> RawStatus;
type GetRealFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut f64) -> RawStatus;
type SetRealFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const f64) -> RawStatus;
type GetIntFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut c_int) -> RawStatus;
type SetIntFn = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const c_int) -> RawStatus;
type DoStepFn = unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> RawStatus;
type GetStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> RawStatus;
type SetStateFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> RawStatus;
type StateSizeFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> RawStatus;
type SerializeFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut c_char, usize) -> RawStatus;
type DeserializeFn = unsafe extern "C" fn(Fmi2Component, *const c_char, usize, *mut Fmi2FmuState) -> RawStatus;
type FreeInstanceFn = unsafe extern "C" fn(Fmi2Component);

// FMI 3.0 (co-simulation): the functions the master calls, with `fmi3Boolean` as a byte.
type Instantiate3Fn = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    u8,
    u8,
    *const u32,
    usize,
    *mut c_void,
    Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>,
    *mut c_void,
) -> Fmi2Component;
type EnterInit3Fn = unsafe extern "C" fn(Fmi2Component, u8, f64, f64, u8, f64) -> RawStatus;
type Get3Fn<T> = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut T, usize) -> RawStatus;
type Set3Fn<T> = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const T, usize) -> RawStatus;
type DoStep3Fn = unsafe extern "C" fn(Fmi2Component, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> RawStatus;

/// An FMI 3.0 FMU's functions, resolved once at load.
struct Api3 {
    instantiate: Instantiate3Fn,
    free_instance: FreeInstanceFn,
    enter_initialization_mode: EnterInit3Fn,
    exit_initialization_mode: ComponentFn,
    terminate: ComponentFn,
    get_float64: Get3Fn<f64>,
    set_float64: Set3Fn<f64>,
    get_int32: Get3Fn<i32>,
    set_int32: Set3Fn<i32>,
    get_boolean: Get3Fn<u8>,
    set_boolean: Set3Fn<u8>,
    do_step: DoStep3Fn,
    get_fmu_state: GetStateFn,
    set_fmu_state: SetStateFn,
    free_fmu_state: GetStateFn,
    serialized_fmu_state_size: StateSizeFn,
    serialize_fmu_state: SerializeFn,
    deserialize_fmu_state: DeserializeFn,
    _library: libloading::Library,
}

/// The FMU's functions, resolved once at load: FMI 2.0's or FMI 3.0's.
enum Api {
    Fmi2(Api2),
    Fmi3(Api3),
}

/// An FMI 2.0 FMU's functions.
struct Api2 {
    instantiate: InstantiateFn,
    free_instance: FreeInstanceFn,
    setup_experiment: SetupFn,
    enter_initialization_mode: ComponentFn,
    exit_initialization_mode: ComponentFn,
    terminate: ComponentFn,
    get_real: GetRealFn,
    set_real: SetRealFn,
    get_integer: GetIntFn,
    set_integer: SetIntFn,
    get_boolean: GetIntFn,
    set_boolean: SetIntFn,
    do_step: DoStepFn,
    get_fmu_state: GetStateFn,
    set_fmu_state: SetStateFn,
    free_fmu_state: GetStateFn,
    serialized_fmu_state_size: StateSizeFn,
    serialize_fmu_state: SerializeFn,
    deserialize_fmu_state: DeserializeFn,
    // dropped last: the function pointers above point into it
    _library: libloading::Library,
}

/// An FMU archive (FMI 2.0 or 3.0 Co-Simulation), extracted and loaded.
pub struct Fmu {
    name: String,
    api: Arc<Api>,
    description: ModelDescription,
    /// the extracted archive, in the cache ([`crate::fmu_cache`])
    dir: std::path::PathBuf,
}

fn load_error(fmu: &str, what: impl Into<String>) -> FmuError {
    FmuError {
        fmu: fmu.into(),
        call: what.into(),
        status: None,
        messages: vec![],
    }
}

/// `file:` URI of a local folder, percent-encoding what is not unreserved.
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

impl Fmu {
    /// Load `path` (an .fmu): extracted once per content into the cache ([`crate::fmu_cache`]),
    /// its linux64 binary loaded.
    /// The archive's extracted folder in the cache, by its content (made if missing).
    fn extract(path: &Path, name: &str, shown: &str) -> Result<std::path::PathBuf, FmuError> {
        let bytes = std::fs::read(path).map_err(|e| load_error(shown, format!("cannot open the FMU: {e}")))?;
        let mut archive = zip::ZipArchive::new(std::io::Cursor::new(&bytes[..]))
            .map_err(|e| load_error(shown, format!("not a zip archive: {e}")))?;
        crate::fmu_cache::extracted(&bytes, name, |into| {
            // name the folder: a full disk shows here as a bare "i/o error"
            archive.extract(into).map_err(|e| {
                let cause = match &e {
                    zip::result::ZipError::Io(io) => io.to_string(),
                    other => other.to_string(),
                };
                format!("cannot extract into {}: {cause}", into.display())
            })
        })
        .map_err(|e| load_error(shown, e))
    }

    pub fn load(path: &Path) -> Result<Fmu, FmuError> {
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let shown = path.display().to_string();
        let dir = crate::fmu_cache::by_stamp(path, || Self::extract(path, &name, &shown))?;
        let md_file = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_file)
            .map_err(|e| load_error(&shown, format!("cannot read {}: {e}", md_file.display())))?;
        let version = fmi2_model_description::fmi_version(&xml);
        if let Some(v) = version
            .as_deref()
            .filter(|v| !(v.starts_with("2.") || v.starts_with("3.")))
        {
            return Err(load_error(
                &shown,
                format!("fmiVersion {v:?}: this master imports FMI 2.0 and FMI 3.0 co-simulation FMUs"),
            ));
        }
        let fmi3 = version.is_some_and(|v| v.starts_with("3."));
        let description = if fmi3 {
            fmi2_model_description::fmi3::parse(&xml)
        } else {
            fmi2_model_description::parse(&xml)
        }
        .map_err(|e| load_error(&shown, format!("{}: {e}", md_file.display())))?;
        let cs = description
            .co_simulation
            .as_ref()
            .ok_or_else(|| load_error(&shown, "not a co-simulation FMU (no <CoSimulation>)"))?;
        let platform = if fmi3 { "x86_64-linux" } else { "linux64" };
        let so = dir
            .join("binaries")
            .join(platform)
            .join(format!("{}.so", cs.model_identifier));
        // SAFETY: loading an FMU runs its initializers; that is what importing an FMU means.
        let library = unsafe { libloading::Library::new(&so) }
            .map_err(|e| load_error(&shown, format!("cannot load {}: {e}", so.display())))?;
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the FMI 2.0 and 3.0 standards fix each function's signature.
                *unsafe { library.get(concat!($name, "\0").as_bytes()) }
                    .map_err(|e| load_error(&shown, format!("missing function {}: {e}", $name)))?
            };
        }
        if fmi3 {
            let api = Api3 {
                instantiate: sym!("fmi3InstantiateCoSimulation"),
                free_instance: sym!("fmi3FreeInstance"),
                enter_initialization_mode: sym!("fmi3EnterInitializationMode"),
                exit_initialization_mode: sym!("fmi3ExitInitializationMode"),
                terminate: sym!("fmi3Terminate"),
                get_float64: sym!("fmi3GetFloat64"),
                set_float64: sym!("fmi3SetFloat64"),
                get_int32: sym!("fmi3GetInt32"),
                set_int32: sym!("fmi3SetInt32"),
                get_boolean: sym!("fmi3GetBoolean"),
                set_boolean: sym!("fmi3SetBoolean"),
                do_step: sym!("fmi3DoStep"),
                get_fmu_state: sym!("fmi3GetFMUState"),
                set_fmu_state: sym!("fmi3SetFMUState"),
                free_fmu_state: sym!("fmi3FreeFMUState"),
                serialized_fmu_state_size: sym!("fmi3SerializedFMUStateSize"),
                serialize_fmu_state: sym!("fmi3SerializeFMUState"),
                deserialize_fmu_state: sym!("fmi3DeserializeFMUState"),
                _library: library,
            };
            return Ok(Fmu {
                name,
                api: Arc::new(Api::Fmi3(api)),
                description,
                dir,
            });
        }
        let api = Api2 {
            instantiate: sym!("fmi2Instantiate"),
            free_instance: sym!("fmi2FreeInstance"),
            setup_experiment: sym!("fmi2SetupExperiment"),
            enter_initialization_mode: sym!("fmi2EnterInitializationMode"),
            exit_initialization_mode: sym!("fmi2ExitInitializationMode"),
            terminate: sym!("fmi2Terminate"),
            get_real: sym!("fmi2GetReal"),
            set_real: sym!("fmi2SetReal"),
            get_integer: sym!("fmi2GetInteger"),
            set_integer: sym!("fmi2SetInteger"),
            get_boolean: sym!("fmi2GetBoolean"),
            set_boolean: sym!("fmi2SetBoolean"),
            do_step: sym!("fmi2DoStep"),
            get_fmu_state: sym!("fmi2GetFMUstate"),
            set_fmu_state: sym!("fmi2SetFMUstate"),
            free_fmu_state: sym!("fmi2FreeFMUstate"),
            serialized_fmu_state_size: sym!("fmi2SerializedFMUstateSize"),
            serialize_fmu_state: sym!("fmi2SerializeFMUstate"),
            deserialize_fmu_state: sym!("fmi2DeSerializeFMUstate"),
            _library: library,
        };
        Ok(Fmu {
            name,
            api: Arc::new(Api::Fmi2(api)),
            description,
            dir,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn description(&self) -> &ModelDescription {
        &self.description
    }

    /// The variable of that name, or an error naming it and the FMU.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmuError> {
        self.description
            .variable(name)
            .ok_or_else(|| load_error(&self.name, format!("has no variable {name:?}")))
    }

    /// A new instance (fmi2Instantiate).
    pub fn instantiate(&self, instance_name: &str) -> Result<Instance, FmuError> {
        let sink = Box::new(LogSink {
            messages: Mutex::new(Vec::new()),
        });
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: Some(gait_fmi2_logger),
            allocate_memory: Some(calloc_cb),
            free_memory: Some(free_cb),
            step_finished: None,
            component_environment: &*sink as *const LogSink as *mut c_void,
        });
        let cname = CString::new(instance_name).map_err(|_| load_error(&self.name, "instance name contains NUL"))?;
        let guid = CString::new(self.description.guid.as_str()).expect("XML strings have no NUL");
        let comp = match &*self.api {
            Api::Fmi2(api) => {
                let resources = CString::new(file_uri(&self.dir.join("resources"))).expect("no NUL");
                // SAFETY: arguments as the standard prescribes; `callbacks` and `sink` outlive
                // the instance.
                unsafe {
                    (api.instantiate)(
                        cname.as_ptr(),
                        Fmi2Type::CoSimulation as c_int,
                        guid.as_ptr(),
                        resources.as_ptr(),
                        &*callbacks,
                        0,
                        0,
                    )
                }
            }
            Api::Fmi3(api) => {
                // FMI 3.0: the resource folder as a path with a trailing separator
                let resources = format!("{}/", self.dir.join("resources").display());
                let resources = CString::new(resources).map_err(|_| load_error(&self.name, "path contains NUL"))?;
                // SAFETY: as above; no event mode, no intermediate variables
                unsafe {
                    (api.instantiate)(
                        cname.as_ptr(),
                        guid.as_ptr(),
                        resources.as_ptr(),
                        0,
                        0,
                        0,
                        0,
                        std::ptr::null(),
                        0,
                        &*sink as *const LogSink as *mut c_void,
                        Some(gait_fmi3_log_message),
                        std::ptr::null_mut(),
                    )
                }
            }
        };
        let inst = Instance {
            api: self.api.clone(),
            comp,
            fmu: format!("{instance_name} ({}.fmu)", self.name),
            sink,
            _callbacks: callbacks,
            experiment: (0.0, None),
        };
        if comp.is_null() {
            let call = match &*self.api {
                Api::Fmi2(_) => "fmi2Instantiate",
                Api::Fmi3(_) => "fmi3InstantiateCoSimulation",
            };
            return Err(inst.error(call, None));
        }
        inst.sink.take();
        Ok(inst)
    }
}

struct LogSink {
    messages: Mutex<Vec<String>>,
}

impl LogSink {
    fn take(&self) -> Vec<String> {
        std::mem::take(&mut *self.messages.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

/// Keep the last messages only: an FMU logging every step must not fill the memory.
const MAX_MESSAGES: usize = 64;

/// Called by the C shim with the formatted message.
#[no_mangle]
unsafe extern "C" fn gait_fmi2_log_message(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let Some(sink) = (env as *const LogSink).as_ref() else {
        return;
    };
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    let level = if status >= Fmi2Status::Error as c_int {
        "error"
    } else {
        "log"
    };
    let line = format!("[{level} {}] {}", text(category), text(message));
    let mut m = sink.messages.lock().unwrap_or_else(|e| e.into_inner());
    if m.len() >= MAX_MESSAGES {
        m.remove(0);
    }
    m.push(line);
}

/// FMI 3.0's logger: the message comes formatted.
unsafe extern "C" fn gait_fmi3_log_message(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    gait_fmi2_log_message(env, std::ptr::null(), status, category, message)
}

extern "C" {
    fn gait_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: Fmi2Status,
        category: *const c_char,
        format: *const c_char,
        ...
    );
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    calloc(n, size)
}

unsafe extern "C" fn free_cb(p: *mut c_void) {
    free(p)
}

/// A saved FMU state, serialized (so it outlives the instance and can be written to disk).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SavedState(pub Vec<u8>);

/// One FMU instance. Freed (fmi2FreeInstance) on drop.
pub struct Instance {
    api: Arc<Api>,
    comp: Fmi2Component,
    fmu: String,
    sink: Box<LogSink>,
    _callbacks: Box<Fmi2CallbackFunctions>,
    /// FMI 3.0 sets the experiment up on entering initialization: (start, stop) until then
    experiment: (f64, Option<f64>),
}

// SAFETY: an instance is used from one thread at a time (&mut self); the project's FMUs keep no
// thread-local state, and FMI 2.0 allows calls from any thread when they are not concurrent.
unsafe impl Send for Instance {}

impl Instance {
    fn error(&self, call: &str, status: Option<Fmi2Status>) -> FmuError {
        FmuError {
            fmu: self.fmu.clone(),
            call: call.into(),
            status,
            messages: self.sink.take(),
        }
    }

    fn check(&self, call: &str, raw: RawStatus) -> Result<(), FmuError> {
        match status_of(raw) {
            Ok(s) if s <= Fmi2Status::Warning => Ok(()),
            Ok(s) => Err(self.error(call, Some(s))),
            Err(raw) => {
                let mut e = self.error(call, None);
                e.call = format!("{call} returned status {raw}, which FMI does not define");
                Err(e)
            }
        }
    }

    /// The FMU's messages since the last call that failed or was drained.
    pub fn take_messages(&self) -> Vec<String> {
        self.sink.take()
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        match &*self.api {
            Api::Fmi2(api) => {
                // SAFETY: valid instance, plain values
                let s = unsafe {
                    (api.setup_experiment)(self.comp, 0, 0.0, start, stop.is_some() as c_int, stop.unwrap_or(0.0))
                };
                self.check("fmi2SetupExperiment", s)
            }
            Api::Fmi3(_) => {
                self.experiment = (start, stop);
                Ok(())
            }
        }
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        let (start, stop) = self.experiment;
        match &*self.api {
            Api::Fmi2(api) => {
                let s = unsafe { (api.enter_initialization_mode)(self.comp) };
                self.check("fmi2EnterInitializationMode", s)
            }
            Api::Fmi3(api) => {
                let s = unsafe {
                    (api.enter_initialization_mode)(self.comp, 0, 0.0, start, stop.is_some() as u8, stop.unwrap_or(0.0))
                };
                self.check("fmi3EnterInitializationMode", s)
            }
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        let (f, call) = match &*self.api {
            Api::Fmi2(api) => (api.exit_initialization_mode, "fmi2ExitInitializationMode"),
            Api::Fmi3(api) => (api.exit_initialization_mode, "fmi3ExitInitializationMode"),
        };
        let s = unsafe { f(self.comp) };
        self.check(call, s)
    }

    pub fn terminate(&mut self) -> Result<(), FmuError> {
        let (f, call) = match &*self.api {
            Api::Fmi2(api) => (api.terminate, "fmi2Terminate"),
            Api::Fmi3(api) => (api.terminate, "fmi3Terminate"),
        };
        let s = unsafe { f(self.comp) };
        self.check(call, s)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        let (p, n) = (vrs.as_ptr(), vrs.len());
        match &*self.api {
            Api::Fmi2(api) => {
                let s = unsafe { (api.get_real)(self.comp, p, n, out.as_mut_ptr()) };
                self.check("fmi2GetReal", s)
            }
            Api::Fmi3(api) => {
                let s = unsafe { (api.get_float64)(self.comp, p, n, out.as_mut_ptr(), n) };
                self.check("fmi3GetFloat64", s)
            }
        }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        let (p, n) = (vrs.as_ptr(), vrs.len());
        match &*self.api {
            Api::Fmi2(api) => {
                let s = unsafe { (api.set_real)(self.comp, p, n, values.as_ptr()) };
                self.check("fmi2SetReal", s)
            }
            Api::Fmi3(api) => {
                let s = unsafe { (api.set_float64)(self.comp, p, n, values.as_ptr(), n) };
                self.check("fmi3SetFloat64", s)
            }
        }
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        let (p, n) = (vrs.as_ptr(), vrs.len());
        match &*self.api {
            Api::Fmi2(api) => {
                let s = unsafe { (api.get_integer)(self.comp, p, n, out.as_mut_ptr()) };
                self.check("fmi2GetInteger", s)
            }
            Api::Fmi3(api) => {
                let s = unsafe { (api.get_int32)(self.comp, p, n, out.as_mut_ptr(), n) };
                self.check("fmi3GetInt32", s)
            }
        }
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        let (p, n) = (vrs.as_ptr(), vrs.len());
        match &*self.api {
            Api::Fmi2(api) => {
                let s = unsafe { (api.set_integer)(self.comp, p, n, values.as_ptr()) };
                self.check("fmi2SetInteger", s)
            }
            Api::Fmi3(api) => {
                let s = unsafe { (api.set_int32)(self.comp, p, n, values.as_ptr(), n) };
                self.check("fmi3SetInt32", s)
            }
        }
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        let (p, n) = (vrs.as_ptr(), vrs.len());
        // FMI 2.0's Boolean is an int, FMI 3.0's a C bool: read either as integers
        let raw: Vec<c_int> = match &*self.api {
            Api::Fmi2(api) => {
                let mut raw = vec![0; n];
                self.check("fmi2GetBoolean", unsafe {
                    (api.get_boolean)(self.comp, p, n, raw.as_mut_ptr())
                })?;
                raw
            }
            Api::Fmi3(api) => {
                let mut raw = vec![0u8; n];
                self.check("fmi3GetBoolean", unsafe {
                    (api.get_boolean)(self.comp, p, n, raw.as_mut_ptr(), n)
                })?;
                raw.into_iter().map(c_int::from).collect()
            }
        };
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        let (p, n) = (vrs.as_ptr(), vrs.len());
        match &*self.api {
            Api::Fmi2(api) => {
                let raw: Vec<c_int> = values.iter().map(|&b| b as c_int).collect();
                self.check("fmi2SetBoolean", unsafe {
                    (api.set_boolean)(self.comp, p, n, raw.as_ptr())
                })
            }
            Api::Fmi3(api) => {
                let raw: Vec<u8> = values.iter().map(|&b| b as u8).collect();
                self.check("fmi3SetBoolean", unsafe {
                    (api.set_boolean)(self.comp, p, n, raw.as_ptr(), n)
                })
            }
        }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        match &*self.api {
            Api::Fmi2(api) => {
                let s = unsafe { (api.do_step)(self.comp, t, h, FMI2_TRUE) };
                self.check("fmi2DoStep", s)
            }
            Api::Fmi3(api) => {
                let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
                let s = unsafe { (api.do_step)(self.comp, t, h, 1, &mut event, &mut terminate, &mut early, &mut last) };
                self.check("fmi3DoStep", s)?;
                if terminate != 0 {
                    let mut e = self.error("fmi3DoStep", None);
                    e.call = format!("fmi3DoStep asked to terminate the simulation at t = {last}");
                    return Err(e);
                }
                Ok(())
            }
        }
    }

    /// The state functions, which FMI 2.0 and 3.0 shape alike: (get, set, free, size,
    /// serialize, deserialize) and the prefix of their names.
    fn state_api(
        &self,
    ) -> (
        GetStateFn,
        SetStateFn,
        GetStateFn,
        StateSizeFn,
        SerializeFn,
        DeserializeFn,
        &'static str,
    ) {
        match &*self.api {
            Api::Fmi2(a) => (
                a.get_fmu_state,
                a.set_fmu_state,
                a.free_fmu_state,
                a.serialized_fmu_state_size,
                a.serialize_fmu_state,
                a.deserialize_fmu_state,
                "fmi2",
            ),
            Api::Fmi3(a) => (
                a.get_fmu_state,
                a.set_fmu_state,
                a.free_fmu_state,
                a.serialized_fmu_state_size,
                a.serialize_fmu_state,
                a.deserialize_fmu_state,
                "fmi3",
            ),
        }
    }

    /// Get the FMU's state and serialize it, freeing the FMU-side state.
    pub fn save_state(&mut self) -> Result<SavedState, FmuError> {
        let (get, _, free, size_of, serialize, _, v) = self.state_api();
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        unsafe {
            self.check(&format!("{v}GetFMUstate"), get(self.comp, &mut state))?;
            let mut size = 0usize;
            let r = self.check(
                &format!("{v}SerializedFMUstateSize"),
                size_of(self.comp, state, &mut size),
            );
            let mut bytes = vec![0u8; size];
            let r = r.and_then(|_| {
                self.check(
                    &format!("{v}SerializeFMUstate"),
                    serialize(self.comp, state, bytes.as_mut_ptr() as *mut c_char, size),
                )
            });
            free(self.comp, &mut state);
            r.map(|_| SavedState(bytes))
        }
    }

    /// Deserialize and apply a saved state.
    pub fn restore_state(&mut self, saved: &SavedState) -> Result<(), FmuError> {
        let (_, set, free, _, _, deserialize, v) = self.state_api();
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        unsafe {
            self.check(
                &format!("{v}DeSerializeFMUstate"),
                deserialize(self.comp, saved.0.as_ptr() as *const c_char, saved.0.len(), &mut state),
            )?;
            let r = self.check(&format!("{v}SetFMUstate"), set(self.comp, state));
            free(self.comp, &mut state);
            r
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.comp.is_null() {
            let free = match &*self.api {
                Api::Fmi2(api) => api.free_instance,
                Api::Fmi3(api) => api.free_instance,
            };
            // SAFETY: created by this FMU's instantiate function, freed once
            unsafe { free(self.comp) };
        }
    }
}
