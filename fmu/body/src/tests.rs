//! The body FMU through the FMI layer's Rust API.

use super::*;
use fmi2_export::{BaseType, Instance};

/// A body instance before its initialization.
pub(crate) fn uninitialized(name: &str) -> Instance<BodyFmu> {
    Instance::new(
        Context {
            instance_name: name.into(),
            resources: None,
        },
        Logger::silent(),
    )
    .unwrap()
}

pub(crate) fn instance(settings: &[(u32, f64)]) -> Instance<BodyFmu> {
    let mut i = uninitialized("body");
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

/// Value references of every Real output.
fn real_outputs() -> Vec<u32> {
    MODEL
        .variables
        .iter()
        .filter(|v| v.causality == fmi2_export::Causality::Output && v.base_type == BaseType::Real)
        .map(|v| v.vr)
        .collect()
}

fn body_weight() -> f64 {
    let d = body_model::data::ModelData::load();
    body_model::body::segments(&d).iter().map(|s| s.mass).sum::<f64>() * 9.80665
}

#[test]
fn free_fall_conserves_energy() {
    let off = [
        (vr::MUSCLES_ENABLED, 0.0),
        (vr::CONTACT_ENABLED, 0.0),
        (vr::HARNESS_ENABLED, 0.0),
        (vr::LIMITS_ENABLED, 0.0),
    ];
    let spin = [
        (vr::INIT_ON_GROUND, 0.0),
        (vr::INIT_PELVIS_TY, 2.0),
        (vr::INIT_PELVIS_VX, 1.0),
        (vr::INIT_PELVIS_TILT_SPEED, 1.0),
    ];
    let joints = [
        (tables::INIT_JOINT_SPEED[0], 3.0),
        (tables::INIT_JOINT_SPEED[1], -4.0),
        (tables::INIT_JOINT_SPEED[5], 5.0),
    ];
    let settings: Vec<(u32, f64)> = off.iter().chain(&spin).chain(&joints).copied().collect();
    let mut i = instance(&settings);
    let e0 = i.model().energy().unwrap();
    let mut worst = 0.0f64;
    for _ in 0..500 {
        run(&mut i, 1e-3, 1e-3);
        worst = worst.max((i.model().energy().unwrap() / e0 - 1.0).abs());
    }
    assert!(get(&mut i, vr::PELVIS_TY) < 1.0, "it did fall");
    assert!(worst < 1e-3, "energy drifted by {:.3} %", worst * 100.0);
}

#[test]
fn zero_excitation_with_the_harness_settles_without_nan() {
    let mut i = instance(&[]);
    run(&mut i, 3.0, 1e-3);
    let outs = real_outputs();
    let mut vals = vec![0.0; outs.len()];
    i.get("get", BaseType::Real, &outs, &mut vals).unwrap();
    assert!(vals.iter().all(|x| x.is_finite()));
    assert!(get(&mut i, vr::HARNESS_FORCE) > 0.0, "collapsed into the harness");
}

/// Without muscle drive the default pose topples back into the harness and is still moving at
/// 1 s, so the balance is taken on average over 2–3 s, once it hangs in the harness.
#[test]
fn standing_ground_forces_carry_body_weight_minus_the_harness() {
    let mut i = instance(&[]);
    run(&mut i, 2.0, 1e-3);
    let (mut grf, mut harness) = (0.0, 0.0);
    let n = 1000;
    for _ in 0..n {
        run(&mut i, 1e-3, 1e-3);
        grf += (get(&mut i, tables::FOOT_GRF_Y[0]) + get(&mut i, tables::FOOT_GRF_Y[1])) / n as f64;
        harness += get(&mut i, vr::HARNESS_FORCE) / n as f64;
    }
    let expected = body_weight() - harness;
    assert!(harness > 0.0 && grf > 0.0);
    assert!(
        (grf / expected - 1.0).abs() < 0.1,
        "mean GRF {grf:.1} N, body weight − harness {expected:.1} N"
    );
}

#[test]
fn restored_state_continues_bit_exactly_in_a_fresh_instance() {
    // the default fixed step and an error-controlled method (whose step size is part of the state)
    restore_continues_bit_exactly(&[]);
    restore_continues_bit_exactly(&[(vr::INTEGRATOR_METHOD, 0.0)]);
    // a taut harness whose trolley brakes (the freezing scenario's)
    restore_continues_bit_exactly(&[
        (vr::HARNESS_DROP, -0.05),
        (vr::HARNESS_STIFFNESS, 20000.0),
        (vr::HARNESS_TROLLEY_FRICTION, 0.3),
    ]);
}

fn restore_continues_bit_exactly(settings: &[(u32, f64)]) {
    let mut a = instance(settings);
    let drive = |i: &mut Instance<BodyFmu>, n: usize| {
        for _ in 0..n {
            let t = i.time();
            let e: Vec<f64> = (0..NMUSCLES).map(|m| 0.2 + 0.2 * (7.0 * t + m as f64).sin()).collect();
            i.set("s", BaseType::Real, &tables::MUSCLE_EXCITATION, &e).unwrap();
            i.do_step(t, 1e-3).unwrap();
        }
    };
    drive(&mut a, 300);
    let snap = a.save_state();
    let mut b: Instance<BodyFmu> = Instance::new(
        Context {
            instance_name: "b".into(),
            resources: None,
        },
        Logger::silent(),
    )
    .unwrap();
    b.restore_state(&Instance::<BodyFmu>::check_serialized(snap.bytes()).unwrap())
        .unwrap();
    drive(&mut a, 300);
    drive(&mut b, 300);
    assert_eq!(a.time().to_bits(), b.time().to_bits());
    let differing: Vec<&str> = MODEL
        .variables
        .iter()
        .filter(|v| a.values().get(v.vr).to_bits() != b.values().get(v.vr).to_bits())
        .map(|v| v.name)
        .collect();
    assert!(differing.is_empty(), "differ after restore: {differing:?}");
}

#[test]
fn two_instances_are_independent_and_runs_deterministic() {
    let reference = {
        let mut i = instance(&[]);
        run(&mut i, 0.3, 1e-3);
        i.values().clone()
    };
    let mut a = instance(&[]);
    let mut b = instance(&[(vr::HARNESS_ENABLED, 0.0), (tables::INIT_JOINT_ANGLE[0], 0.4)]);
    for _ in 0..300 {
        let t = a.time();
        b.set("s", BaseType::Real, &tables::MUSCLE_EXCITATION, &[1.0; NMUSCLES])
            .unwrap();
        b.do_step(t, 1e-3).unwrap();
        a.do_step(t, 1e-3).unwrap();
    }
    assert_eq!(a.values(), &reference);
}

#[test]
fn feet_through_the_floor_are_refused_with_the_depth() {
    let mut i = uninitialized("x");
    i.set("s", BaseType::Boolean, &[vr::INIT_ON_GROUND], &[0.0]).unwrap();
    i.set("s", BaseType::Real, &[vr::INIT_PELVIS_TY], &[0.8]).unwrap();
    i.enter_initialization_mode().unwrap();
    let e = i.exit_initialization_mode().unwrap_err();
    assert!(e.message.contains("through the floor"), "{}", e.message);
}

#[test]
fn excitation_out_of_range_or_nan_is_refused() {
    let mut i = instance(&[]);
    for bad in [f64::NAN, -0.1, 1.5] {
        let e = i
            .set("fmi2SetReal", BaseType::Real, &[tables::MUSCLE_EXCITATION[3]], &[bad])
            .unwrap_err();
        assert!(e.message.contains("muscle.glmax2_r.excitation"), "{}", e.message);
    }
    run(&mut i, 0.01, 1e-3);
}

#[test]
fn a_step_the_integrator_cannot_handle_is_discarded_with_the_reason_and_rolls_back() {
    // a fixed 10 ms step on a very stiff floor, dropped onto it: Simbody's explicit step and
    // the default linearly implicit one (explicit in the floor's stiffness) blow up
    // the linearly implicit step on the exact muscle paths (on the fitted ones the body lands
    // in one piece: those paths stay finite past every joint range, so nothing blows up)
    for method in [2.0, 6.0, 7.0] {
        discards_and_rolls_back(method);
    }
}

fn discards_and_rolls_back(method: f64) {
    let mut i = instance(&[
        (vr::INTEGRATOR_METHOD, method),
        (vr::MUSCLES_FITTED_PATHS, 0.0),
        (vr::INTEGRATOR_FIXED_STEP, 0.01),
        (vr::CONTACT_STIFFNESS, 1e10),
        (vr::INIT_PELVIS_VY, -5.0),
    ]);
    let mut outcome = None;
    for _ in 0..200 {
        let t = i.time();
        if let Err(e) = i.do_step(t, 1e-2) {
            outcome = Some(e);
            break;
        }
    }
    let e = outcome.unwrap_or_else(|| panic!("method {method}: the blow-up is detected"));
    assert_eq!(e.status, fmi2_export::Fmi2Status::Discard, "{}", e.message);
    assert!(e.message.contains("discarded"), "{}", e.message);
    assert_eq!(i.mode(), fmi2_export::Mode::StepFailed);
    let outs = real_outputs();
    assert!(
        outs.iter().all(|&r| i.values().get(r).is_finite()),
        "outputs keep the last good values"
    );
}

/// Drive all excitations with a prescribed pattern (as the benchmark) for `seconds`; the first
/// failed step's message, if any.
fn drive_pattern(i: &mut Instance<BodyFmu>, seconds: f64) -> Result<(), String> {
    for _ in 0..(seconds / 1e-3).round() as usize {
        let t = i.time();
        let e: Vec<f64> = (0..NMUSCLES)
            .map(|m| 0.1 + 0.3 * (6.0 * t + 0.7 * m as f64).sin().max(0.0))
            .collect();
        i.set("s", BaseType::Real, &tables::MUSCLE_EXCITATION, &e).unwrap();
        i.do_step(t, 1e-3).map_err(|e| format!("at t = {t}: {}", e.message))?;
    }
    Ok(())
}

/// Worst joint-angle difference (rad) between two instances.
fn worst_joint_difference(a: &mut Instance<BodyFmu>, b: &mut Instance<BodyFmu>) -> f64 {
    (0..6)
        .map(|j| (get(a, tables::JOINT_ANGLE[j]) - get(b, tables::JOINT_ANGLE[j])).abs())
        .fold(0.0, f64::max)
}

/// The default linearly implicit 1 ms step against a tight RungeKuttaMerson run over 1 s of
/// driven standing: as close as Simbody's error-controlled SemiExplicitEuler2 at its 1e-3
/// accuracy, closer than Simbody's explicit fixed-step SemiExplicitEuler at the same 1 ms; and
/// accurate through a mid-stride touchdown at 1 m/s, where that explicit 1 ms step is ten times
/// further off (0.075 rad against 0.007; it blew up there while the bristle damping was constant).
#[test]
fn the_linearly_implicit_step_is_accurate_and_stable_at_1_ms() {
    let tight = [(vr::INTEGRATOR_METHOD, 1.0), (vr::INTEGRATOR_ACCURACY, 1e-5)];
    let mut reference = instance(&tight);
    drive_pattern(&mut reference, 1.0).unwrap();
    let mut default = instance(&[]);
    drive_pattern(&mut default, 1.0).unwrap();
    let mut explicit = instance(&[(vr::INTEGRATOR_METHOD, 2.0), (vr::INTEGRATOR_FIXED_STEP, 1e-3)]);
    drive_pattern(&mut explicit, 1.0).unwrap();
    let (d, e) = (
        worst_joint_difference(&mut default, &mut reference),
        worst_joint_difference(&mut explicit, &mut reference),
    );
    assert!(d < 1e-3, "linearly implicit 1 ms: {d} rad off");
    assert!(d < e, "linearly implicit {d} rad, explicit {e} rad off");
    // a mid-stride start (30 %/80 % of the Winter cycle, an earlier scenarios' start), 1 m/s
    let mid_stride = [
        (vr::INIT_PELVIS_VX, 1.0),
        (tables::INIT_JOINT_ANGLE[0], -0.002),
        (tables::INIT_JOINT_ANGLE[1], 0.194),
        (tables::INIT_JOINT_ANGLE[2], 0.214),
        (tables::INIT_JOINT_ANGLE[3], 0.339),
        (tables::INIT_JOINT_ANGLE[4], 0.93),
        (tables::INIT_JOINT_ANGLE[5], 0.06),
        (tables::INIT_JOINT_SPEED[0], -1.17),
        (tables::INIT_JOINT_SPEED[1], -1.03),
        (tables::INIT_JOINT_SPEED[2], 0.31),
        (tables::INIT_JOINT_SPEED[3], 0.96),
        (tables::INIT_JOINT_SPEED[4], -4.12),
        (tables::INIT_JOINT_SPEED[5], 1.19),
    ];
    let with = |extra: &[(u32, f64)]| mid_stride.iter().chain(extra).copied().collect::<Vec<_>>();
    let mut explicit = instance(&with(&[
        (vr::INTEGRATOR_METHOD, 2.0),
        (vr::INTEGRATOR_FIXED_STEP, 1e-3),
    ]));
    let mut default = instance(&with(&[]));
    let mut reference = instance(&with(&tight));
    drive_pattern(&mut default, 0.3).unwrap();
    drive_pattern(&mut reference, 0.3).unwrap();
    let d = worst_joint_difference(&mut default, &mut reference);
    assert!(d < 0.02, "after the touchdown: {d} rad off");
    if drive_pattern(&mut explicit, 0.3).is_ok() {
        let e = worst_joint_difference(&mut explicit, &mut reference);
        assert!(
            3.0 * d < e,
            "after the touchdown: linearly implicit {d} rad, explicit {e} rad off"
        );
    }
}

/// The linearly implicit step takes M from the force model's kinematics: it is Simbody's.
#[test]
fn the_force_models_mass_matrix_is_simbodys() {
    let mut i = instance(&[(vr::HARNESS_ENABLED, 0.0), (tables::INIT_JOINT_ANGLE[1], 0.7)]);
    for _ in 0..5 {
        drive_pattern(&mut i, 0.1).unwrap();
        let (simbody, ours) = i.model().mass_matrices().unwrap();
        let scale = simbody.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        for (k, (a, b)) in simbody.iter().zip(&ours).enumerate() {
            assert!(
                (a - b).abs() <= 1e-12 * scale,
                "M[{}][{}]: Simbody {a}, force model {b}",
                k / NQ,
                k % NQ
            );
        }
    }
}

#[test]
fn the_body_reports_the_mass_it_is_built_from() {
    let mut i = instance(&[]);
    let mass = get(&mut i, vr::BODY_MASS);
    assert_eq!(mass * 9.80665, body_weight());
    assert!((70.0..80.0).contains(&mass), "{mass} kg");
}

/// Fuzzing the restore of forged body states (checksums made good): edited values and bytes of
/// the Simbody state. Nothing panics; a refused state changes nothing; an accepted one steps or
/// fails with an error.
mod fuzz {
    use super::*;
    use fmi2_export::forge::{restore_forged, Forgery};
    use proptest::prelude::*;

    fn value() -> impl Strategy<Value = f64> {
        prop_oneof![-1e3..1e3f64, Just(f64::NAN), Just(f64::INFINITY), Just(1e9), Just(0.0)]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 100, ..ProptestConfig::default() })]
        #[test]
        fn forged_states_are_refused_or_run(
            edits in proptest::collection::vec((any::<usize>(), value()), 0..6),
            model_edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..4),
            cut in proptest::option::of(any::<usize>()),
        ) {
            let mut i = instance(&[]);
            run(&mut i, 0.01, 1e-3);
            let forgery = Forgery { values: edits, model_bytes: model_edits, cut };
            prop_assert_eq!(restore_forged(&mut i, &forgery), Ok(()));
        }
    }
}

#[test]
fn the_metabolic_rates_add_up_and_follow_the_excitation() {
    let run_with = |excitation: f64, model: f64| {
        let mut i = instance(&[(vr::METABOLICS_MODEL, model)]);
        for &r in &tables::MUSCLE_EXCITATION {
            i.set("set", BaseType::Real, &[r], &[excitation]).unwrap();
        }
        run(&mut i, 0.05, 0.001);
        let rates: Vec<f64> = tables::MUSCLE_METABOLIC_RATE.iter().map(|&r| get(&mut i, r)).collect();
        // Σ Fmax·a³ from the muscles' own outputs (Fmax = force / normalized force)
        let cubed: f64 = (0..tables::MUSCLE_ACTIVATION.len())
            .map(|m| {
                let (f, n) = (
                    get(&mut i, tables::MUSCLE_FORCE[m]),
                    get(&mut i, tables::MUSCLE_NORMALIZED_FORCE[m]),
                );
                let a = get(&mut i, tables::MUSCLE_ACTIVATION[m]);
                if n > 0.0 {
                    f / n * a.powi(3)
                } else {
                    0.0
                }
            })
            .sum();
        let reported = get(&mut i, vr::EFFORT_ACTIVATION_CUBED);
        assert!(
            (cubed - reported).abs() < 1e-6 * reported.max(1.0),
            "Σ Fmax·a³ {reported} N, from the muscle outputs {cubed} N"
        );
        if excitation > 0.0 {
            assert!(reported > 1.0, "Σ Fmax·a³ {reported} N at excitation {excitation}");
        }
        let (muscles, total, mass) = (
            get(&mut i, vr::METABOLICS_MUSCLE_POWER),
            get(&mut i, vr::METABOLICS_POWER),
            get(&mut i, vr::BODY_MASS),
        );
        (rates, muscles, total, mass)
    };
    for model in [0.0, 1.0] {
        let (quiet, quiet_sum, quiet_total, mass) = run_with(0.0, model);
        let (busy, busy_sum, _, _) = run_with(0.6, model);
        let sum: f64 = quiet.iter().sum();
        assert!(
            (sum - quiet_sum).abs() < 1e-9 * sum.max(1.0),
            "model {model}: {sum} vs {quiet_sum}"
        );
        // the basal share: 1.2 W/kg of the body's mass
        assert!(
            (quiet_total - quiet_sum - 1.2 * mass).abs() < 1e-9 * quiet_total,
            "model {model}"
        );
        // a silent muscle gives off its least heat, about 1 W/kg of its own mass (less the
        // negative work of a lengthening fiber), and never a negative total
        let muscle_mass: f64 = BodyModel::new(BodyParams::default())
            .unwrap()
            .energetics
            .iter()
            .map(|e| e.mass)
            .sum();
        assert!(quiet.iter().all(|r| *r >= 0.0), "model {model}: {quiet:?}");
        assert!(
            (0.8 * muscle_mass..1.2 * muscle_mass).contains(&quiet_sum),
            "model {model}: {quiet_sum} W from {muscle_mass} kg of muscle"
        );
        // excited muscles cost more, each of them
        assert!(busy_sum > 5.0 * quiet_sum, "model {model}: {busy_sum} vs {quiet_sum}");
        // all but a fiber lengthening fast under load (its negative work can cancel its heat)
        let busier = busy.iter().zip(&quiet).filter(|(b, q)| b > q).count();
        assert!(busier >= 40, "model {model}: {busier} of 44 busier; {busy:?} {quiet:?}");
    }
}

#[test]
fn the_body_scales_its_mass_and_its_muscles_strength() {
    let plain = instance(&[]);
    let mut heavy = instance(&[(vr::SCALE_MASS, 1.1)]);
    let mut plain = plain;
    let (m0, m1) = (get(&mut plain, vr::BODY_MASS), get(&mut heavy, vr::BODY_MASS));
    assert!((m1 / m0 - 1.1).abs() < 1e-12, "{m0} kg → {m1} kg");
    // the soleus group (ankle.ext) at 1 % of its strength pulls about 1 % as hard; the others
    // as before
    let settings = |scale: f64| {
        let mut s = vec![(tables::SCALE_STRENGTH_GROUP[7], scale)];
        s.extend(tables::MUSCLE_EXCITATION.iter().map(|&r| (r, 0.5)));
        s
    };
    let mut weak = instance(&settings(0.01));
    let mut full = instance(&settings(1.0));
    run(&mut weak, 0.02, 0.001);
    run(&mut full, 0.02, 0.001);
    let soleus = MODEL
        .variables
        .iter()
        .position(|v| v.name == "muscle.soleus_r.force")
        .unwrap() as u32;
    let iliacus = MODEL
        .variables
        .iter()
        .position(|v| v.name == "muscle.iliacus_r.force")
        .unwrap() as u32;
    let (weak_soleus, full_soleus) = (get(&mut weak, soleus), get(&mut full, soleus));
    assert!(full_soleus > 100.0, "{full_soleus} N");
    assert!(weak_soleus < 0.03 * full_soleus, "{weak_soleus} N of {full_soleus} N");
    let (weak_iliacus, full_iliacus) = (get(&mut weak, iliacus), get(&mut full, iliacus));
    assert!(
        (weak_iliacus - full_iliacus).abs() < 0.05 * full_iliacus,
        "{weak_iliacus} vs {full_iliacus}"
    );
    // a scale out of its range is refused by name
    let mut i = uninitialized("body");
    let e = i.set("set", BaseType::Real, &[vr::SCALE_MASS], &[-1.0]).unwrap_err();
    assert!(format!("{e:?}").contains("scale.mass"), "{e:?}");
}

#[test]
fn a_push_at_the_pelvis_moves_the_centre_of_mass_by_its_impulse() {
    // no gravity, ground or harness: the push is the only external force; against the same body
    // unpushed, the difference in the centre of mass' speed is the impulse over the mass
    let floating = [
        (vr::GRAVITY, 0.0),
        (vr::CONTACT_ENABLED, 0.0),
        (vr::HARNESS_ENABLED, 0.0),
        (vr::INIT_ON_GROUND, 0.0),
    ];
    let (mut pushed, mut still) = (instance(&floating), instance(&floating));
    let mass = get(&mut pushed, vr::BODY_MASS);
    pushed
        .set(
            "set",
            BaseType::Real,
            &[vr::PELVIS_PUSH_X, vr::PELVIS_PUSH_Y],
            &[60.0, -30.0],
        )
        .unwrap();
    run(&mut pushed, 0.2, 0.001);
    pushed
        .set(
            "set",
            BaseType::Real,
            &[vr::PELVIS_PUSH_X, vr::PELVIS_PUSH_Y],
            &[0.0, 0.0],
        )
        .unwrap();
    run(&mut pushed, 0.1, 0.001);
    run(&mut still, 0.3, 0.001);
    let (dvx, dvy) = (
        get(&mut pushed, vr::COM_VX) - get(&mut still, vr::COM_VX),
        get(&mut pushed, vr::COM_Y) - get(&mut still, vr::COM_Y),
    );
    // 60 N × 0.2 s over the body's mass
    let expected = 12.0 / mass;
    assert!(
        (dvx - expected).abs() < 0.01 * expected,
        "Δv {dvx} m/s, impulse over mass {expected}"
    );
    // pushed down: lower after the push (−30 N over 0.2 s, then 0.1 s coasting)
    assert!(dvy < -0.5 * 30.0 / mass * 0.2 * 0.2, "Δy {dvy} m");
}

#[test]
fn joint_moments_are_the_muscles_and_powers_their_product_with_the_joint_speed() {
    let name = |n: &str| MODEL.variables.iter().position(|v| v.name == n).unwrap() as u32;
    // the right soleus alone, strongly: it plantarflexes the right ankle
    let mut i = instance(&[(name("muscle.soleus_r.excitation"), 1.0)]);
    run(&mut i, 0.03, 0.001);
    let ankle = get(&mut i, tables::JOINT_MOMENT[2]);
    assert!(ankle < -20.0, "right ankle moment {ankle} N·m");
    for j in 0..6 {
        let (m, p, w) = (
            get(&mut i, tables::JOINT_MOMENT[j]),
            get(&mut i, tables::JOINT_POWER[j]),
            get(&mut i, tables::JOINT_SPEED[j]),
        );
        assert_eq!(p, m * w, "joint {j}");
    }
    // the same from the model's own report of the state, evaluated afresh
    let model = BodyModel::new(BodyParams::default()).unwrap();
    let s = i.model().sim.as_ref().unwrap().state();
    let q: [f64; NQ] = s.q.clone().try_into().unwrap();
    let u: [f64; NQ] = s.u.clone().try_into().unwrap();
    let fresh = model.report(&q, &u, &s.z);
    for j in 0..6 {
        let reported = get(&mut i, tables::JOINT_MOMENT[j]);
        assert!(
            (fresh.muscle_moment[j] - reported).abs() < 1e-9 * reported.abs().max(1.0),
            "joint {j}"
        );
    }
}

#[test]
fn the_feet_meet_a_raised_ground_and_a_step_through_them_is_refused() {
    // the whole walkway 8 cm up (the step begins far behind): the body stands 8 cm higher,
    // carried the same
    let raised = [(vr::GROUND_STEP_X, -10.0), (vr::GROUND_STEP_HEIGHT, 0.08)];
    let (mut level, mut up) = (instance(&[]), instance(&raised));
    let (y0, y1) = (get(&mut level, vr::PELVIS_TY), get(&mut up, vr::PELVIS_TY));
    assert!((y1 - y0 - 0.08).abs() < 1e-9, "pelvis at {y0} and {y1} m");
    run(&mut level, 0.5, 1e-3);
    run(&mut up, 0.5, 1e-3);
    let load = |i: &mut Instance<BodyFmu>| get(i, tables::FOOT_GRF_Y[0]) + get(i, tables::FOOT_GRF_Y[1]);
    let (l0, l1) = (load(&mut level), load(&mut up));
    assert!((l1 - l0).abs() < 1e-6 * l0, "ground force {l0} N level, {l1} N raised");
    assert!((get(&mut up, vr::PELVIS_TY) - get(&mut level, vr::PELVIS_TY) - 0.08).abs() < 1e-6);
    // placed by hand on a step that rises through its feet: refused with the depth
    let mut i = uninitialized("x");
    i.set("s", BaseType::Boolean, &[vr::INIT_ON_GROUND], &[0.0]).unwrap();
    for (r, x) in raised {
        i.set("s", BaseType::Real, &[r], &[x]).unwrap();
    }
    let standing = y0;
    i.set("s", BaseType::Real, &[vr::INIT_PELVIS_TY], &[standing]).unwrap();
    i.enter_initialization_mode().unwrap();
    let e = i.exit_initialization_mode().unwrap_err();
    assert!(e.message.contains("through the floor"), "{}", e.message);
    assert!(e.message.contains("ground.step_height = 0.08"), "{}", e.message);
}

#[test]
fn on_a_slope_the_ground_pushes_along_its_normal() {
    // without friction the ground can only push along the slope's normal: fx/fy = −tan θ
    let frictionless = [
        (vr::GROUND_SLOPE, 0.1),
        (vr::CONTACT_FRICTION_MODEL, 0.0),
        (vr::CONTACT_MU_STATIC, 0.0),
        (vr::CONTACT_MU_DYNAMIC, 0.0),
        (vr::CONTACT_MU_VISCOUS, 0.0),
    ];
    let mut i = instance(&frictionless);
    run(&mut i, 0.1, 1e-3);
    for side in 0..2 {
        let (fx, fy) = (
            get(&mut i, tables::FOOT_GRF_X[side]),
            get(&mut i, tables::FOOT_GRF_Y[side]),
        );
        assert!(fy > 50.0, "side {side}: {fy} N");
        assert!((fx / fy + 0.1f64.tan()).abs() < 1e-9, "side {side}: {fx} N / {fy} N");
    }
}

/// The default loop takes f − c(q, u) from Simbody's inverse-dynamics operator after realizing
/// velocities only; method 7 realizes accelerations each step and takes M·u̇. The same step to
/// rounding: after a second of the prescribed drive (touchdowns, contact, all muscles) the joint
/// angles agree to 1e-9 rad.
#[test]
fn the_operator_loop_is_the_realized_loop_to_rounding() {
    for fitted in [0.0, 1.0] {
        let mut operators = instance(&[(vr::MUSCLES_FITTED_PATHS, fitted)]);
        let mut realized = instance(&[(vr::MUSCLES_FITTED_PATHS, fitted), (vr::INTEGRATOR_METHOD, 7.0)]);
        drive_pattern(&mut operators, 1.0).unwrap();
        drive_pattern(&mut realized, 1.0).unwrap();
        let d = worst_joint_difference(&mut operators, &mut realized);
        assert!(d < 1e-9, "fitted paths {fitted}: {d:e} rad apart");
    }
}

/// The fitted paths (default) against the exact ones over the same drive: the body goes the same
/// way, a path error of under 0.1 mm growing to a few thousandths of a radian in 1 s.
#[test]
fn fitted_and_exact_paths_move_the_body_alike() {
    let mut fitted = instance(&[]);
    let mut exact = instance(&[(vr::MUSCLES_FITTED_PATHS, 0.0)]);
    drive_pattern(&mut fitted, 1.0).unwrap();
    drive_pattern(&mut exact, 1.0).unwrap();
    let d = worst_joint_difference(&mut fitted, &mut exact);
    assert!(d < 0.01 && d > 0.0, "{d} rad apart");
}
