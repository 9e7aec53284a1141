//! The layer's tests on a small hand-declared model (an integrator y' = g·u with a step counter),
//! through [`Instance`] and through the C functions as an importer calls them.

use crate::ffi::*;
use crate::*;
use std::os::raw::{c_char, c_void};

mod vr {
    pub const U: u32 = 0;
    pub const K: u32 = 1;
    pub const G: u32 = 2;
    pub const Y: u32 = 3;
    pub const FLAG: u32 = 4;
}

static INFO: ModelInfo = ModelInfo {
    model_identifier: "integrator",
    guid: "{test-guid}",
    log_categories: &crate::logger::CATEGORIES,
    variables: &[
        Variable {
            name: "u",
            vr: 0,
            base_type: BaseType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            start: 0.0,
            min: -10.0,
            max: 10.0,
        },
        Variable {
            name: "k",
            vr: 1,
            base_type: BaseType::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            start: 1.0,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        },
        Variable {
            name: "g",
            vr: 2,
            base_type: BaseType::Real,
            causality: Causality::Parameter,
            variability: Variability::Tunable,
            start: 1.0,
            min: 0.0,
            max: 5.0,
        },
        Variable {
            name: "y",
            vr: 3,
            base_type: BaseType::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            start: 0.0,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        },
        Variable {
            name: "flag",
            vr: 4,
            base_type: BaseType::Boolean,
            causality: Causality::Parameter,
            variability: Variability::Tunable,
            start: 0.0,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        },
    ],
};

#[derive(serde::Serialize, serde::Deserialize)]
struct Integrator {
    y: f64,
    steps: u64,
}

impl Model for Integrator {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn new(_: &Context) -> Result<Self, String> {
        Ok(Integrator { y: 0.0, steps: 0 })
    }
    fn initialize(&mut self, _t: f64, v: &mut Values, _: &Logger) -> Result<(), String> {
        self.y = v.get(vr::K);
        v.set(vr::Y, self.y);
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64, v: &mut Values, _: &Logger) -> StepOutcome {
        let u = v.get(vr::U);
        if u == 7.0 {
            panic!("seven is not allowed");
        }
        if u == -7.0 {
            return StepOutcome::Discard("minus seven".into());
        }
        self.y += v.get(vr::G) * u * h + 1e-3 * self.steps as f64;
        self.steps += 1;
        v.set(vr::Y, self.y);
        StepOutcome::Ok
    }
    fn save(&self) -> Vec<u8> {
        state::encode(self)
    }
    fn restore(&mut self, bytes: &[u8], _values: &Values) -> Result<(), String> {
        *self = state::decode(bytes)?;
        Ok(())
    }
}

crate::export_fmu!(Integrator);
use __fmi2_exports as c;

fn new_instance() -> Instance<Integrator> {
    Instance::new(
        Context {
            instance_name: "i".into(),
            resources: None,
        },
        Logger::silent(),
    )
    .unwrap()
}

fn initialized() -> Instance<Integrator> {
    let mut i = new_instance();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn get(i: &mut Instance<Integrator>, vr: u32) -> f64 {
    let mut out = [0.0];
    i.get("get", BaseType::Real, &[vr], &mut out).unwrap();
    out[0]
}

#[test]
fn do_step_before_initialization_is_refused() {
    let mut i = new_instance();
    let e = i.do_step(0.0, 0.1).unwrap_err();
    assert_eq!(e.status, Fmi2Status::Error);
    assert!(e.message.contains("initialize first"), "{}", e.message);
}

#[test]
fn fixed_parameter_only_before_exit_initialization() {
    let mut i = new_instance();
    i.set("set", BaseType::Real, &[vr::K], &[2.0]).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set("set", BaseType::Real, &[vr::K], &[3.0]).unwrap();
    i.exit_initialization_mode().unwrap();
    assert_eq!(get(&mut i, vr::Y), 3.0);
    let e = i.set("set", BaseType::Real, &[vr::K], &[4.0]).unwrap_err();
    assert!(
        e.message.contains("\"k\"") && e.message.contains("fixed parameter"),
        "{}",
        e.message
    );
    i.set("set", BaseType::Real, &[vr::G], &[4.0]).unwrap();
}

#[test]
fn bad_values_are_refused_and_change_nothing() {
    let mut i = initialized();
    for (vrs, vals, needle) in [
        (vec![vr::U], vec![f64::NAN], "not a finite number"),
        (vec![vr::U], vec![f64::INFINITY], "not a finite number"),
        (vec![vr::U], vec![11.0], "outside its range"),
        (vec![99], vec![1.0], "unknown value reference 99"),
        (vec![vr::FLAG], vec![1.0], "is Boolean, not Real"),
        (vec![vr::Y], vec![1.0], "cannot set \"y\""),
        // the first is valid, the second not: neither is applied
        (vec![vr::U, vr::U], vec![1.0, f64::NAN], "not a finite number"),
    ] {
        let e = i.set("fmi2SetReal", BaseType::Real, &vrs, &vals).unwrap_err();
        assert!(e.message.contains(needle), "{needle}: {}", e.message);
        assert_eq!(i.values().get(vr::U), 0.0);
    }
    assert_eq!(i.mode(), Mode::StepComplete);
}

#[test]
fn step_size_and_time_are_checked() {
    let mut i = initialized();
    assert!(i
        .do_step(0.0, 0.0)
        .unwrap_err()
        .message
        .contains("must be finite and > 0"));
    assert!(i
        .do_step(0.0, -0.1)
        .unwrap_err()
        .message
        .contains("must be finite and > 0"));
    assert!(i.do_step(0.0, f64::NAN).is_err());
    assert!(i.do_step(0.5, 0.1).unwrap_err().message.contains("FMU is at time 0"));
    for _ in 0..10 {
        let t = i.time();
        i.do_step(t, 0.1).unwrap();
    }
    // importer's accumulated time 0.9999999999999999 is accepted
    i.do_step(0.9999999999999999, 0.1).unwrap();
    assert_eq!(i.mode(), Mode::StepComplete);
}

#[test]
fn stop_time_is_enforced() {
    let mut i = new_instance();
    i.setup_experiment(None, 0.0, Some(0.15)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 0.1).unwrap();
    assert!(i.do_step(0.1, 0.1).unwrap_err().message.contains("past stopTime"));
}

#[test]
fn state_round_trip_is_bit_exact_and_includes_mode_and_time() {
    let mut a = initialized();
    a.set("s", BaseType::Real, &[vr::U], &[0.3]).unwrap();
    for n in 0..5 {
        a.do_step(n as f64 * 0.1, 0.1).unwrap();
    }
    let snap = a.save_state();
    let bytes = snap.bytes.clone();
    let mut b = new_instance(); // fresh, not initialized
    b.restore_state(&Instance::<Integrator>::check_serialized(&bytes).unwrap())
        .unwrap();
    assert_eq!(b.mode(), Mode::StepComplete);
    assert_eq!(b.time(), a.time());
    for _ in 0..5 {
        let t = a.time();
        a.do_step(t, 0.1).unwrap();
        b.do_step(t, 0.1).unwrap();
    }
    assert_eq!(get(&mut a, vr::Y).to_bits(), get(&mut b, vr::Y).to_bits());
}

#[test]
fn discard_and_panic_move_to_failed_modes_and_a_state_recovers() {
    let mut i = initialized();
    let snap = i.save_state();
    i.set("s", BaseType::Real, &[vr::U], &[-7.0]).unwrap();
    assert_eq!(i.do_step(0.0, 0.1).unwrap_err().status, Fmi2Status::Discard);
    assert_eq!(i.mode(), Mode::StepFailed);
    assert!(i.do_step(0.0, 0.1).unwrap_err().message.contains("discarded"));
    i.restore_state(&snap).unwrap();
    assert_eq!(i.mode(), Mode::StepComplete);
    i.do_step(0.0, 0.1).unwrap();
}

// ---- through the C functions, as an importer ----

type Messages = std::sync::Mutex<Vec<String>>;

/// Stand-in for the variadic logger: the layer always passes "%s" and one string.
unsafe extern "C" fn record(
    env: *mut c_void,
    _n: *const c_char,
    _s: Fmi2Status,
    _c: *const c_char,
    _f: *const c_char,
    msg: *const c_char,
) {
    let log = &*(env as *const Messages);
    log.lock()
        .unwrap()
        .push(std::ffi::CStr::from_ptr(msg).to_string_lossy().into_owned());
}

fn callbacks(log: &Messages) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        // SAFETY (test only): on x86_64/aarch64 SysV a non-variadic callee with these
        // arguments reads them exactly as the variadic call passes them.
        logger: unsafe { std::mem::transmute::<*const (), Fmi2CallbackLogger>(record as *const ()) },
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Messages as *mut c_void,
    }
}

#[test]
fn c_api_logs_errors_and_never_crashes() {
    let log = Messages::default();
    let cb = callbacks(&log);
    unsafe {
        let bad_guid = c::fmi2Instantiate(c"a".as_ptr(), 1, c"{nope}".as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(bad_guid.is_null());
        let me = c::fmi2Instantiate(c"a".as_ptr(), 0, c"{test-guid}".as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(me.is_null());
        let comp = c::fmi2Instantiate(
            c"a".as_ptr(),
            1,
            c"{test-guid}".as_ptr(),
            c"file:///tmp/x%20y".as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!comp.is_null());
        assert_eq!(c::fmi2DoStep(comp, 0.0, 0.1, 0), Fmi2Status::Error);
        assert_eq!(c::fmi2EnterInitializationMode(comp), Fmi2Status::Ok);
        assert_eq!(c::fmi2ExitInitializationMode(comp), Fmi2Status::Ok);
        let seven = 7.0;
        assert_eq!(c::fmi2SetReal(comp, &vr::U, 1, &seven), Fmi2Status::Ok);
        assert_eq!(c::fmi2DoStep(comp, 0.0, 0.1, 0), Fmi2Status::Error, "panic is caught");
        assert_eq!(c::fmi2DoStep(comp, 0.0, 0.1, 0), Fmi2Status::Error, "instance poisoned");
        assert_eq!(c::fmi2Reset(comp), Fmi2Status::Ok);
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(c::fmi2GetFMUstate(comp, &mut s), Fmi2Status::Ok);
        let mut size = 0usize;
        assert_eq!(c::fmi2SerializedFMUstateSize(comp, s, &mut size), Fmi2Status::Ok);
        let mut buf = vec![0 as c_char; size];
        assert_eq!(
            c::fmi2SerializeFMUstate(comp, s, buf.as_mut_ptr(), size),
            Fmi2Status::Ok
        );
        buf[size / 2] ^= 1;
        let mut s2: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            c::fmi2DeSerializeFMUstate(comp, buf.as_ptr(), size, &mut s2),
            Fmi2Status::Error
        );
        assert!(s2.is_null());
        assert_eq!(c::fmi2FreeFMUstate(comp, &mut s), Fmi2Status::Ok);
        assert!(s.is_null());
        let unknown = c"logNothing";
        assert_eq!(c::fmi2SetDebugLogging(comp, 1, 1, &unknown.as_ptr()), Fmi2Status::Error);
        assert_eq!(c::fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 0), Fmi2Status::Error);
        c::fmi2FreeInstance(comp);
    }
    let msgs = log.lock().unwrap().join("\n");
    for needle in [
        "GUID \"{nope}\"",
        "fmuType 0",
        "initialize first",
        "seven is not allowed",
        "checksum",
        "logNothing",
    ] {
        assert!(msgs.contains(needle), "missing {needle:?} in:\n{msgs}");
    }
}

#[test]
fn resource_uris() {
    use crate::api::resource_path;
    assert_eq!(resource_path("file:///a/b%20c").unwrap().to_str(), Some("/a/b c"));
    assert_eq!(resource_path("file:/a/b").unwrap().to_str(), Some("/a/b"));
    assert_eq!(resource_path("file://localhost/a").unwrap().to_str(), Some("/a"));
    assert!(resource_path("http://x/a").is_none());
    assert!(resource_path("file:///a%zz").is_none());
}
