//! The body FMU through the FMI layer's Rust API.

use super::*;
use fmi2_export::{BaseType, Instance, Mode};

pub(crate) fn instance(settings: &[(u32, f64)]) -> Instance<BodyFmu> {
    let mut i: Instance<BodyFmu> = Instance::new(Context { instance_name: "body".into(), resources: None }, Logger::silent()).unwrap();
    for &(r, x) in settings {
        let ty = MODEL.variables[r as usize].base_type;
        i.set("set", ty, &[r], &[x]).unwrap();
    }
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

pub(crate) fn get(i: &mut Instance<BodyFmu>, r: u32) -> f64 {
    let mut o = [0.0];
    i.get("get", BaseType::Real, &[r], &mut o).unwrap();
    o[0]
}

pub(crate) fn run(i: &mut Instance<BodyFmu>, seconds: f64, h: f64) {
    let n = (seconds / h).round() as usize;
    for _ in 0..n {
        let t = i.time();
        i.do_step(t, h).unwrap_or_else(|e| panic!("at t = {t}: {}", e.message));
    }
}

#[test]
fn standing_smoke() {
    let mut i = instance(&[]);
    let t0 = std::time::Instant::now();
    for k in 0..10 {
        run(&mut i, 0.1, 1e-3);
        eprintln!(
            "t {:.1} ty {:.4} tilt {:.3} knee {:.3} heel_r {:.1} toe_r {:.1} harness {:.1} steps {}",
            i.time(),
            get(&mut i, vr::PELVIS_TY),
            get(&mut i, vr::PELVIS_TILT),
            get(&mut i, vr::JOINT_KNEE_R_ANGLE),
            get(&mut i, vr::FOOT_R_HEEL_FORCE),
            get(&mut i, vr::FOOT_R_TOE_FORCE),
            get(&mut i, vr::HARNESS_FORCE),
            i.values().get(vr::INTEGRATOR_STEPS),
        );
        let _ = k;
    }
    eprintln!("1 s in {:?}, {} force evaluations", t0.elapsed(), i.model().force_evaluations());
    assert_eq!(i.mode(), Mode::StepComplete);
}

#[test]
fn timing_probe() {
    for (label, settings) in [
        ("default", vec![]),
        ("muscles off", vec![(vr::MUSCLES_ENABLED, 0.0)]),
        ("all off", vec![(vr::MUSCLES_ENABLED, 0.0), (vr::CONTACT_ENABLED, 0.0), (vr::HARNESS_ENABLED, 0.0), (vr::LIMITS_ENABLED, 0.0)]),
        ("rk merson", vec![(vr::INTEGRATOR_METHOD, 1.0)]),
    ] {
        let mut i = instance(&settings);
        let t0 = std::time::Instant::now();
        run(&mut i, 0.5, 1e-3);
        eprintln!("{label}: {:.1} µs per DoStep, {} evals, {} steps", t0.elapsed().as_secs_f64() / 500.0 * 1e6, i.model().force_evaluations(), i.values().get(vr::INTEGRATOR_STEPS));
    }
}

#[test]
fn timing_all_off() {
    let mut i = instance(&[(vr::MUSCLES_ENABLED, 0.0), (vr::CONTACT_ENABLED, 0.0), (vr::HARNESS_ENABLED, 0.0), (vr::LIMITS_ENABLED, 0.0)]);
    run(&mut i, 3.0, 1e-3);
}
