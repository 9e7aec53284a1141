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
    model_description: "",
    model_description3: "",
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
    /// A cross-rule no single range says: with the flag on, the gain stays below 4.5.
    fn check(v: &Values) -> Result<(), String> {
        if v.flag(vr::FLAG) && v.get(vr::G) > 4.5 {
            return Err(format!("g = {} must stay at most 4.5 while flag is on", v.get(vr::G)));
        }
        Ok(())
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

/// A read of consecutive references is checked per run of one type: each reference that leaves
/// the run (another type, past the end, not the next one) is refused as a lone one would be, and
/// nothing is written.
#[test]
fn consecutive_reads_are_checked_to_their_last_reference() {
    let mut i = initialized();
    i.set("set", BaseType::Real, &[vr::U, vr::G], &[2.0, 3.0]).unwrap();
    let mut out = [0.0; 4];
    i.get("fmi2GetReal", BaseType::Real, &[vr::U, vr::K, vr::G, vr::Y], &mut out)
        .unwrap();
    assert_eq!(out, [2.0, 1.0, 3.0, 1.0]);
    for (vrs, needle) in [
        (
            vec![vr::G, vr::Y, vr::FLAG],
            "\"flag\" (value reference 4) is Boolean, not Real",
        ),
        (vec![vr::Y, vr::FLAG + 1], "unknown value reference 5"),
        (vec![vr::U, vr::K, 99], "unknown value reference 99"),
        (vec![vr::K, vr::FLAG, vr::G], "is Boolean, not Real"),
    ] {
        let mut out = [-1.0; 3];
        let e = i
            .get("fmi2GetReal", BaseType::Real, &vrs, &mut out[..vrs.len()])
            .unwrap_err();
        assert!(e.message.contains(needle), "{vrs:?}: {}", e.message);
        assert!(out.iter().all(|&x| x == -1.0), "{vrs:?} wrote {out:?}");
    }
    let mut flag = [false];
    i.get_into("fmi2GetBoolean", BaseType::Boolean, &[vr::FLAG], &mut flag, |x| {
        x != 0.0
    })
    .unwrap();
    let e = i
        .get_into(
            "fmi2GetBoolean",
            BaseType::Boolean,
            &[vr::FLAG, vr::FLAG + 1],
            &mut [false; 2],
            |x| x != 0.0,
        )
        .unwrap_err();
    assert!(e.message.contains("unknown value reference 5"), "{}", e.message);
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

#[test]
fn a_tunable_set_that_breaks_a_cross_rule_is_refused_and_changes_nothing() {
    let mut i = initialized();
    i.set("set", BaseType::Real, &[vr::G], &[5.0]).unwrap();
    let before = i.values().clone();
    let e = i.set("set", BaseType::Boolean, &[vr::FLAG], &[1.0]).unwrap_err();
    assert!(
        e.message.contains("at most 4.5") && e.message.contains("nothing changed"),
        "{e:?}"
    );
    assert_eq!(i.values(), &before);
    // the instance goes on as if the call had not been made
    i.do_step(0.0, 0.1).unwrap();
    i.set("set", BaseType::Real, &[vr::G], &[4.0]).unwrap();
    i.set("set", BaseType::Boolean, &[vr::FLAG], &[1.0]).unwrap();
    assert!(i.set("set", BaseType::Real, &[vr::G], &[4.6]).is_err());
}

/// A saved state with its values edited and its checksum made good again: what a corrupted
/// or forged buffer looks like once the checksum no longer catches it.
fn forged(i: &Instance<Integrator>, edit: impl Fn(&mut crate::state::SavedInstance)) -> Vec<u8> {
    let bytes = i.save_state().bytes().to_vec();
    let mut saved = crate::state::decode_instance(&bytes, INFO.guid).unwrap();
    edit(&mut saved);
    crate::state::encode_instance(&saved)
}

#[test]
fn a_restored_state_with_a_checksum_but_insane_values_is_refused() {
    let mut i = initialized();
    i.do_step(0.0, 0.1).unwrap();
    let good = forged(&i, |_| {});
    assert!(Instance::<Integrator>::check_serialized(&good).is_ok());
    for (what, edit, named) in [
        (
            "gain out of range",
            Box::new(|s: &mut crate::state::SavedInstance| s.values[vr::G as usize] = 1e9) as Box<dyn Fn(&mut _)>,
            "\"g\"",
        ),
        (
            "NaN input",
            Box::new(|s: &mut crate::state::SavedInstance| s.values[vr::U as usize] = f64::NAN),
            "\"u\"",
        ),
        (
            "Boolean 0.5",
            Box::new(|s: &mut crate::state::SavedInstance| s.values[vr::FLAG as usize] = 0.5),
            "\"flag\"",
        ),
        (
            "infinite time",
            Box::new(|s: &mut crate::state::SavedInstance| s.time = f64::INFINITY),
            "time",
        ),
        (
            "cross-rule",
            Box::new(|s: &mut crate::state::SavedInstance| {
                s.values[vr::G as usize] = 5.0;
                s.values[vr::FLAG as usize] = 1.0;
            }),
            "at most 4.5",
        ),
    ] {
        let bytes = forged(&i, edit);
        let e = Instance::<Integrator>::check_serialized(&bytes).err().unwrap();
        assert!(e.message.contains(named), "{what}: {e:?}");
        let snapshot = Snapshot { bytes };
        let before = i.values().clone();
        assert!(i.restore_state(&snapshot).is_err(), "{what}");
        assert_eq!(i.values(), &before, "{what}: nothing changed");
    }
}

/// Fuzzing the C boundary: random call sequences with random arguments, as a careless or
/// hostile importer would make them. Whatever comes, no call panics or crashes, every status is
/// one of FMI's, and a reset instance can always be initialized and stepped again.
mod fuzz {
    use super::*;
    use proptest::prelude::*;

    #[derive(Debug, Clone)]
    enum Call {
        Setup(f64, Option<f64>),
        EnterInit,
        ExitInit,
        SetReal(u32, f64),
        SetInteger(u32, i32),
        SetBoolean(u32, bool),
        GetReal(u32),
        DoStep(f64, f64),
        SaveState,
        RestoreState(usize),
        /// serialize a saved state, flip one byte (or none), and read it back
        RoundTrip(usize, Option<(usize, u8)>),
        Terminate,
        Reset,
    }

    fn value() -> impl Strategy<Value = f64> {
        prop_oneof![
            -20.0..20.0f64,
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(-0.0),
            Just(7.0),
            Just(-7.0),
            Just(1e300)
        ]
    }

    fn call() -> impl Strategy<Value = Call> {
        prop_oneof![
            (value(), proptest::option::of(value())).prop_map(|(a, b)| Call::Setup(a, b)),
            Just(Call::EnterInit),
            Just(Call::ExitInit),
            (0u32..8, value()).prop_map(|(r, v)| Call::SetReal(r, v)),
            (0u32..8, any::<i32>()).prop_map(|(r, v)| Call::SetInteger(r, v)),
            (0u32..8, any::<bool>()).prop_map(|(r, v)| Call::SetBoolean(r, v)),
            (0u32..8).prop_map(Call::GetReal),
            (value(), value()).prop_map(|(t, h)| Call::DoStep(t, h)),
            (0.0..1.0f64).prop_map(|h| Call::DoStep(f64::NAN, h)),
            Just(Call::SaveState),
            (0usize..4).prop_map(Call::RestoreState),
            (0usize..4, proptest::option::of((any::<usize>(), 1u8..=255))).prop_map(|(i, f)| Call::RoundTrip(i, f)),
            Just(Call::Terminate),
            Just(Call::Reset),
        ]
    }

    fn fmi_status(s: Fmi2Status) -> bool {
        matches!(
            s,
            Fmi2Status::Ok | Fmi2Status::Warning | Fmi2Status::Discard | Fmi2Status::Error
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]
        #[test]
        fn any_call_sequence_is_answered_with_a_status_and_a_reset_recovers(calls in proptest::collection::vec(call(), 1..40)) {
            let log = Messages::default();
            let cb = callbacks(&log);
            unsafe {
                let comp = c::fmi2Instantiate(c"f".as_ptr(), 1, c"{test-guid}".as_ptr(), std::ptr::null(), &cb, 0, 0);
                prop_assert!(!comp.is_null());
                let mut states: Vec<Fmi2FmuState> = Vec::new();
                for call in &calls {
                    let status = match *call {
                        Call::Setup(t, stop) => c::fmi2SetupExperiment(comp, 0, 0.0, t, stop.is_some() as i32, stop.unwrap_or(0.0)),
                        Call::EnterInit => c::fmi2EnterInitializationMode(comp),
                        Call::ExitInit => c::fmi2ExitInitializationMode(comp),
                        Call::SetReal(r, v) => c::fmi2SetReal(comp, &r, 1, &v),
                        Call::SetInteger(r, v) => c::fmi2SetInteger(comp, &r, 1, &v),
                        Call::SetBoolean(r, v) => c::fmi2SetBoolean(comp, &r, 1, &(v as i32)),
                        Call::GetReal(r) => {
                            let mut out = 0.0;
                            c::fmi2GetReal(comp, &r, 1, &mut out)
                        }
                        Call::DoStep(t, h) => c::fmi2DoStep(comp, t, h, 1),
                        Call::SaveState => {
                            let mut s: Fmi2FmuState = std::ptr::null_mut();
                            let status = c::fmi2GetFMUstate(comp, &mut s);
                            if !s.is_null() {
                                states.push(s);
                            }
                            status
                        }
                        Call::RestoreState(i) => match states.get(i) {
                            Some(&s) => c::fmi2SetFMUstate(comp, s),
                            None => c::fmi2SetFMUstate(comp, std::ptr::null_mut()),
                        },
                        Call::RoundTrip(i, flip) => match states.get(i) {
                            Some(&s) => {
                                let mut size = 0usize;
                                prop_assert_eq!(c::fmi2SerializedFMUstateSize(comp, s, &mut size), Fmi2Status::Ok);
                                let mut buf = vec![0 as c_char; size];
                                prop_assert_eq!(c::fmi2SerializeFMUstate(comp, s, buf.as_mut_ptr(), size), Fmi2Status::Ok);
                                if let Some((at, bits)) = flip {
                                    buf[at % size] ^= bits as c_char;
                                }
                                let mut back: Fmi2FmuState = std::ptr::null_mut();
                                let status = c::fmi2DeSerializeFMUstate(comp, buf.as_ptr(), size, &mut back);
                                // a flipped byte never passes: the checksum or the checks catch it
                                prop_assert_eq!(status == Fmi2Status::Ok, flip.is_none());
                                if !back.is_null() {
                                    prop_assert_eq!(c::fmi2SetFMUstate(comp, back), Fmi2Status::Ok);
                                    states.push(back);
                                }
                                status
                            }
                            None => Fmi2Status::Error,
                        },
                        Call::Terminate => c::fmi2Terminate(comp),
                        Call::Reset => c::fmi2Reset(comp),
                    };
                    prop_assert!(fmi_status(status), "{call:?} → {status:?}");
                }
                // whatever happened, a reset instance works again
                prop_assert_eq!(c::fmi2Reset(comp), Fmi2Status::Ok);
                prop_assert_eq!(c::fmi2EnterInitializationMode(comp), Fmi2Status::Ok);
                prop_assert_eq!(c::fmi2ExitInitializationMode(comp), Fmi2Status::Ok);
                prop_assert_eq!(c::fmi2DoStep(comp, 0.0, 0.01, 1), Fmi2Status::Ok);
                for mut s in states {
                    prop_assert_eq!(c::fmi2FreeFMUstate(comp, &mut s), Fmi2Status::Ok);
                }
                c::fmi2FreeInstance(comp);
            }
        }
    }
}

/// The test model's description, its start values written as given.
fn description(guid: &str, k: &str, g: &str, flag: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="integrator" guid="{guid}">
  <CoSimulation modelIdentifier="integrator"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0" min="-10" max="10"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed"><Real start="{k}"/></ScalarVariable>
    <ScalarVariable name="g" valueReference="2" causality="parameter" variability="tunable"><Real start="{g}" min="0" max="5"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="3" causality="output" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="flag" valueReference="4" causality="parameter" variability="tunable"><Boolean start="{flag}"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="4" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#
    )
}

#[test]
fn an_archive_whose_description_was_edited_starts_from_its_start_values() {
    let dir = std::env::temp_dir().join(format!("fmi2-start-values-{}", std::process::id()));
    let resources = dir.join("resources");
    std::fs::create_dir_all(&resources).unwrap();
    let with = |xml: String| {
        std::fs::write(dir.join("modelDescription.xml"), xml).unwrap();
        crate::start_values::start_values(&INFO, Some(&resources))
    };
    let v = with(description("{test-guid}", "2.5", "4", "true")).unwrap();
    assert_eq!((v.get(vr::K), v.get(vr::G), v.get(vr::FLAG)), (2.5, 4.0, 1.0));
    // no archive description (an importer without a resource location): the built values
    let built = crate::start_values::start_values(&INFO, None).unwrap();
    assert_eq!((built.get(vr::K), built.get(vr::G)), (1.0, 1.0));
    for (xml, named) in [
        (description("{other}", "1", "1", "false"), "GUID \"{other}\""),
        (
            description("{test-guid}", "1", "7", "false"),
            "start value of \"g\": 7 is outside its range [0, 5]",
        ),
        (
            description("{test-guid}", "1", "1", "false").replace("name=\"flag\"", "name=\"flags\""),
            "no variable \"flag\"",
        ),
    ] {
        let e = with(xml).unwrap_err();
        assert!(e.contains(named), "{e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
