//! A small FMI 2.0 Co-Simulation importer on `libloading`.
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

/// The FMU's functions, resolved once at load.
struct Api {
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

/// An FMU archive, extracted and loaded.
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
    pub fn load(path: &Path) -> Result<Fmu, FmuError> {
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let shown = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| load_error(&shown, format!("cannot open the FMU: {e}")))?;
        let mut archive = zip::ZipArchive::new(std::io::Cursor::new(&bytes[..]))
            .map_err(|e| load_error(&shown, format!("not a zip archive: {e}")))?;
        let dir = crate::fmu_cache::extracted(&bytes, &name, |into| {
            // name the folder: a full disk shows here as a bare "i/o error"
            archive.extract(into).map_err(|e| {
                let cause = match &e {
                    zip::result::ZipError::Io(io) => io.to_string(),
                    other => other.to_string(),
                };
                format!("cannot extract into {}: {cause}", into.display())
            })
        })
        .map_err(|e| load_error(&shown, e))?;
        let description = fmi2_model_description::read(&dir.join("modelDescription.xml"))
            .map_err(|e| load_error(&shown, e.to_string()))?;
        let cs = description
            .co_simulation
            .as_ref()
            .ok_or_else(|| load_error(&shown, "not a co-simulation FMU (no <CoSimulation>)"))?;
        let so = dir.join("binaries/linux64").join(format!("{}.so", cs.model_identifier));
        // SAFETY: loading an FMU runs its initializers; that is what importing an FMU means.
        let library = unsafe { libloading::Library::new(&so) }
            .map_err(|e| load_error(&shown, format!("cannot load {}: {e}", so.display())))?;
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the FMI 2.0 standard fixes each function's signature.
                *unsafe { library.get(concat!($name, "\0").as_bytes()) }
                    .map_err(|e| load_error(&shown, format!("missing function {}: {e}", $name)))?
            };
        }
        let api = Api {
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
            api: Arc::new(api),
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
        let resources = CString::new(file_uri(&self.dir.join("resources"))).expect("no NUL");
        // SAFETY: arguments as the standard prescribes; `callbacks` and `sink` outlive the instance.
        let comp = unsafe {
            (self.api.instantiate)(
                cname.as_ptr(),
                Fmi2Type::CoSimulation as c_int,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        let inst = Instance {
            api: self.api.clone(),
            comp,
            fmu: format!("{instance_name} ({}.fmu)", self.name),
            sink,
            _callbacks: callbacks,
        };
        if comp.is_null() {
            return Err(inst.error("fmi2Instantiate", None));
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
                e.call = format!("{call} returned status {raw}, which FMI 2.0 does not define");
                Err(e)
            }
        }
    }

    /// The FMU's messages since the last call that failed or was drained.
    pub fn take_messages(&self) -> Vec<String> {
        self.sink.take()
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        // SAFETY: valid instance, plain values
        let s = unsafe {
            (self.api.setup_experiment)(self.comp, 0, 0.0, start, stop.is_some() as c_int, stop.unwrap_or(0.0))
        };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        let s = unsafe { (self.api.enter_initialization_mode)(self.comp) };
        self.check("fmi2EnterInitializationMode", s)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        let s = unsafe { (self.api.exit_initialization_mode)(self.comp) };
        self.check("fmi2ExitInitializationMode", s)
    }

    pub fn terminate(&mut self) -> Result<(), FmuError> {
        let s = unsafe { (self.api.terminate)(self.comp) };
        self.check("fmi2Terminate", s)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        let s = unsafe { (self.api.get_real)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe { (self.api.set_real)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        let s = unsafe { (self.api.get_integer)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetInteger", s)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe { (self.api.set_integer)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", s)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        let mut raw = vec![0; vrs.len()];
        let s = unsafe { (self.api.get_boolean)(self.comp, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr()) };
        self.check("fmi2GetBoolean", s)?;
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        let raw: Vec<c_int> = values.iter().map(|&b| b as c_int).collect();
        let s = unsafe { (self.api.set_boolean)(self.comp, vrs.as_ptr(), vrs.len(), raw.as_ptr()) };
        self.check("fmi2SetBoolean", s)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        let s = unsafe { (self.api.do_step)(self.comp, t, h, FMI2_TRUE) };
        self.check("fmi2DoStep", s)
    }

    /// fmi2GetFMUstate + serialization, freeing the FMU-side state.
    pub fn save_state(&mut self) -> Result<SavedState, FmuError> {
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        unsafe {
            self.check("fmi2GetFMUstate", (self.api.get_fmu_state)(self.comp, &mut state))?;
            let mut size = 0usize;
            let r = self.check(
                "fmi2SerializedFMUstateSize",
                (self.api.serialized_fmu_state_size)(self.comp, state, &mut size),
            );
            let mut bytes = vec![0u8; size];
            let r = r.and_then(|_| {
                self.check(
                    "fmi2SerializeFMUstate",
                    (self.api.serialize_fmu_state)(self.comp, state, bytes.as_mut_ptr() as *mut c_char, size),
                )
            });
            (self.api.free_fmu_state)(self.comp, &mut state);
            r.map(|_| SavedState(bytes))
        }
    }

    /// Deserialize and apply a saved state (fmi2DeSerializeFMUstate + fmi2SetFMUstate).
    pub fn restore_state(&mut self, saved: &SavedState) -> Result<(), FmuError> {
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        unsafe {
            self.check(
                "fmi2DeSerializeFMUstate",
                (self.api.deserialize_fmu_state)(
                    self.comp,
                    saved.0.as_ptr() as *const c_char,
                    saved.0.len(),
                    &mut state,
                ),
            )?;
            let r = self.check("fmi2SetFMUstate", (self.api.set_fmu_state)(self.comp, state));
            (self.api.free_fmu_state)(self.comp, &mut state);
            r
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.comp.is_null() {
            // SAFETY: created by this FMU's fmi2Instantiate, freed once
            unsafe { (self.api.free_instance)(self.comp) };
        }
    }
}
