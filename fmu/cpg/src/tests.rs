//! The FMU's mapping checked against its model description.

use super::*;
use fmi2_export::{BaseType, Causality, Instance, Mode};

fn new_instance() -> Instance<CpgModel> {
    Instance::new(
        Context {
            instance_name: "cpg".into(),
            resources: None,
        },
        Logger::silent(),
    )
    .unwrap()
}

#[test]
fn start_values_are_the_networks_defaults() {
    let v = Values::from_start(&MODEL);
    assert_eq!(params_from(&v), Params::default());
    assert_eq!(inputs_from(&v), Inputs::default());
}

#[test]
fn each_parameter_reaches_its_own_field() {
    let mut v = Values::from_start(&MODEL);
    // a value no other parameter has (a switch on at every other one)
    for (i, (&r, p)) in tables::PARAMETER_VRS.iter().zip(&cpg_network::PARAMETERS).enumerate() {
        v.set(r, if p.flag { (i % 2) as f64 } else { 1000.0 + i as f64 });
    }
    let p = params_from(&v);
    for (i, &r) in tables::PARAMETER_VRS.iter().enumerate() {
        assert_eq!(p.get(i), v.get(r), "{}", cpg_network::PARAMETERS[i].name);
    }
    // and by name: the table's places are the fields the network reads
    for (field, r) in [
        (p.rg.step, vr::RG_STEP),
        (p.cpg[2].w_m, vr::KNEE_W_M),
        (p.cpg[3].phase, vr::ANKLE_PHASE),
        (p.weights.knee_sh2_ext, vr::KNEE_W_SH2_EXT),
        (p.sensors.body_weight, vr::SN_BODY_WEIGHT),
        (p.reflex.delay[1], vr::REFLEX_DELAY_KNEE),
        (p.reflex.prestim[3][1], vr::PRESTIM_ANKLE_EXT),
        (p.gain[1][0], vr::GAIN_HIP2_FLEX),
        (p.stance.swing_min, vr::STANCE_SWING_MIN),
    ] {
        assert_eq!(field, v.get(r));
    }
    assert_eq!(p.stance.keep_one, v.flag(vr::STANCE_KEEP_ONE));
}

#[test]
fn xml_declares_the_layers_log_categories() {
    for c in fmi2_export::logger::CATEGORIES {
        assert!(MODEL.log_categories.contains(&c), "{c} missing from cpg.toml");
    }
}

#[test]
fn the_seed_has_46_tunable_or_phase_parameters() {
    // 6 per CPG type × 4, 14 weights, 4 phases, 4 Ia thresholds
    let optimizable = MODEL
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .filter(|v| {
            let n = v.name;
            CPGS.iter().any(|c| n.starts_with(&format!("{c}.")))
        })
        .count();
    assert_eq!(optimizable, 46);
}

fn varied_inputs(v: &mut Values, scale: f64) {
    for var in MODEL.variables.iter().filter(|x| x.causality == Causality::Input) {
        let x = match var.name {
            "mlr.alpha" => 1.0 + 0.1 * scale,
            "mlr.theta" => 0.05 * scale,
            "mlr.rhythm" => 0.5 * scale,
            "trunk.pitch" => 0.03 * scale,
            n if n.ends_with(".heel.force") || n.ends_with(".toe.force") => 150.0 * scale,
            n if n.ends_with(".force") => 0.3 * scale,
            n if n.ends_with(".fiber_length") => 1.0 + 0.1 * scale,
            n if n.ends_with(".knee.angle") => 0.05 * scale,
            n if n.ends_with(".knee.speed") => -0.2 * scale,
            n if n.ends_with(".hip.speed") => 0.5 * scale,
            // the centre of mass 0.1·scale m ahead of the ankles
            n if n.ends_with(".ankle.x") => 0.1 * scale,
            _ => 0.2 * scale,
        };
        v.set(var.vr, x);
    }
}

/// Vertical heel and toe force per side at initialization and in each of two steps: programs
/// that between them visit every branch of the network (double stance, swing, a touchdown
/// with a trailing leg).
const LOAD_PROGRAMS: [[[f64; 2]; 3]; 3] = [
    [[150.0; 2], [150.0; 2], [150.0; 2]],
    [[0.0; 2], [150.0, 0.0], [150.0; 2]],
    [[0.0; 2], [0.0; 2], [0.0; 2]],
];

/// Initialize with `values`, then step twice with other inputs under a load program;
/// `perturb` acts throughout.
fn outputs_after_two_steps(values: Values, loads: &[[f64; 2]; 3], perturb: impl Fn(&mut Values)) -> Vec<f64> {
    let mut m = CpgModel::new(&Context {
        instance_name: String::new(),
        resources: None,
    })
    .unwrap();
    let mut v = values;
    let set_loads = |v: &mut Values, l: &[f64; 2]| {
        for (side, load) in l.iter().enumerate() {
            v.set(tables::HEEL_FORCE[side], *load);
            v.set(tables::TOE_FORCE[side], *load);
        }
    };
    set_loads(&mut v, &loads[0]);
    perturb(&mut v);
    m.initialize(0.0, &mut v, &Logger::silent()).unwrap();
    for (k, l) in loads[1..].iter().enumerate() {
        varied_inputs(&mut v, 2.0 + k as f64);
        set_loads(&mut v, l);
        perturb(&mut v);
        assert_eq!(
            m.do_step(0.01 * k as f64, 0.01, &mut v, &Logger::silent()),
            StepOutcome::Ok
        );
    }
    MODEL
        .variables
        .iter()
        .filter(|x| x.causality == Causality::Output)
        .map(|x| v.get(x.vr))
        .collect()
}

#[test]
fn every_input_and_parameter_reaches_an_output_and_every_output_is_written() {
    let mut base = Values::from_start(&MODEL);
    base.set(vr::RG_EPSILON, 0.3);
    // every extension on, so that its parameters and inputs must matter too
    base.set(vr::REFLEX_ENABLED, 1.0);
    base.set(vr::RESET_ENABLED, 1.0);
    base.set(vr::RESET_PHASE, 0.3);
    base.set(vr::REFLEX_SWING_KP, 1.0);
    base.set(vr::REFLEX_SWING_KD, 0.2);
    base.set(vr::REFLEX_SWING_OFFSET_GAIN, 0.1);
    base.set(vr::REFLEX_SWING_KNEE_KP, 1.0);
    base.set(vr::REFLEX_SWING_KNEE_KD, 0.2);
    // a target and fade wide enough that the thigh angles of the varied inputs (0.2–0.7 rad)
    // lie inside the fade
    base.set(vr::REFLEX_SWING_ANGLE, 0.8);
    base.set(vr::REFLEX_SWING_KNEE_RELEASE, 0.6);
    // half gains keep the excitations off their clamps
    for g in MODEL.variables.iter().filter(|x| x.name.starts_with("gain.")) {
        base.set(g.vr, 0.5);
    }
    // delays between the test's 10 ms samples
    base.set(vr::REFLEX_DELAY_HIP, 0.015);
    base.set(vr::REFLEX_DELAY_KNEE, 0.012);
    base.set(vr::REFLEX_DELAY_ANKLE, 0.018);
    varied_inputs(&mut base, 1.0);
    // the tonic layer on, and the rhythm half blocked, so that it acts beside the rest
    base.set(vr::TONIC_ENABLED, 1.0);
    base.set(vr::MLR_THETA, 0.5);
    // (with every gain and level at 0 the layer is on but adds nothing)
    base.set(vr::TONIC_ANKLE_EXT, 0.1);
    base.set(vr::TONIC_ANKLE_KP, 1.0);
    base.set(vr::TONIC_KNEE_KP, 1.0);
    base.set(vr::TONIC_HIP_KP, 1.0);
    // the speed layer on, each of its gains acting (the lean within its bound)
    base.set(vr::SPEED_ENABLED, 1.0);
    base.set(vr::SPEED_LEAN_FF, 0.1);
    base.set(vr::SPEED_LEAN_KP, 0.01);
    base.set(vr::SPEED_LEAN_KI, 0.1);
    base.set(vr::SPEED_SWING_FF, 0.1);
    base.set(vr::SPEED_SWING_KP, 0.1);
    base.set(vr::SPEED_PUSH_FF, 0.3);
    base.set(vr::SPEED_SWING_GAIN_FF, 0.3);
    base.set(vr::SPEED_HFL_FF, 0.3);
    base.set(vr::SPEED_VAS_FF, 0.3);
    base.set(vr::SPEED_REQUEST_TAU, 0.05);
    for out in MODEL.variables.iter().filter(|x| x.causality == Causality::Output) {
        base.set(out.vr, f64::NAN);
    }
    let reference: Vec<Vec<f64>> = LOAD_PROGRAMS
        .iter()
        .map(|l| outputs_after_two_steps(base.clone(), l, |_| ()))
        .collect();
    assert!(
        reference.iter().flatten().all(|x| x.is_finite()),
        "an output is not written"
    );
    // thresholds, the stumble reflex (it needs a lift-off and a load within the swing) and the
    // keep-one rule (both feet unloaded at once after a stance): their wiring is checked in
    // `stance_thresholds_reach_the_network`, their effect in the network's tests
    let thresholds = [
        "stance.load_on",
        "stance.load_off",
        "stance.dwell",
        "stance.swing_min",
        "reflex.stumble_flexion",
        "stance.keep_one",
        // the speed layer's bound acts only on a lean past it: held in its unit tests
        "speed.lean_max",
        // the tonic layer's rules at the stance lock's release: their wiring is checked in
        // `stance_thresholds_reach_the_network`, their effect in the network's tests
        "tonic.lead_front",
        "tonic.go_speed",
        "tonic.go_unload",
    ];
    for var in MODEL
        .variables
        .iter()
        .filter(|x| matches!(x.causality, Causality::Input | Causality::Parameter))
        .filter(|x| !thresholds.contains(&x.name))
    {
        let changed = LOAD_PROGRAMS.iter().zip(&reference).any(|(l, r)| {
            let got = outputs_after_two_steps(base.clone(), l, |v| {
                let x = v.get(var.vr);
                let d = 0.01 * x.abs().max(0.1);
                let y = match var.base_type {
                    BaseType::Boolean => 1.0 - x,
                    // the knee-hyperextension reflex reads only the sign of the knee speed
                    _ if var.name.ends_with(".knee.speed") => -x,
                    _ if x + d <= var.max => x + d,
                    _ => x - d,
                };
                v.set(var.vr, y);
            });
            &got != r
        });
        assert!(changed, "{} changes no output", var.name);
    }
}

#[test]
fn stance_thresholds_reach_the_network() {
    let mut v = Values::from_start(&MODEL);
    v.set(vr::STANCE_LOAD_ON, 0.31);
    v.set(vr::STANCE_LOAD_OFF, 0.21);
    v.set(vr::STANCE_DWELL, 0.11);
    v.set(vr::STANCE_SWING_MIN, 0.27);
    v.set(vr::REFLEX_STUMBLE_FLEXION, 0.23);
    v.set(vr::TONIC_GO_SPEED, 0.19);
    v.set(vr::TONIC_GO_UNLOAD, 0.37);
    assert!(!params_from(&v).stance.keep_one);
    assert!(!params_from(&v).tonic.lead_front);
    v.set(vr::STANCE_KEEP_ONE, 1.0);
    v.set(vr::TONIC_LEAD_FRONT, 1.0);
    let p = params_from(&v);
    assert!(p.tonic.lead_front);
    assert_eq!(p.tonic.go_speed, 0.19);
    assert_eq!(p.tonic.go_unload, 0.37);
    let s = p.stance;
    assert_eq!((s.load_on, s.load_off, s.dwell, s.swing_min), (0.31, 0.21, 0.11, 0.27));
    assert_eq!(p.reflex.stumble_flexion, 0.23);
    assert!(s.keep_one);
}

#[test]
fn outputs_do_not_depend_on_inputs_set_at_the_same_instant() {
    // dependencies="" in the XML: setting an input must not change an output before DoStep
    let mut i = new_instance();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let outs: Vec<u32> = MODEL
        .variables
        .iter()
        .filter(|x| x.causality == Causality::Output)
        .map(|x| x.vr)
        .collect();
    let mut before = vec![0.0; outs.len()];
    i.get("g", BaseType::Real, &outs, &mut before).unwrap();
    i.set(
        "s",
        BaseType::Real,
        &[vr::R_HIP1_FLEX_FIBER_VELOCITY, vr::MLR_THETA],
        &[1.0, 5.0],
    )
    .unwrap();
    let mut after = vec![0.0; outs.len()];
    i.get("g", BaseType::Real, &outs, &mut after).unwrap();
    assert_eq!(before, after);
    assert_eq!(i.mode(), Mode::StepComplete);
}

#[test]
fn state_restored_into_a_fresh_instance_continues_bit_exactly() {
    let mut a = new_instance();
    a.set("s", BaseType::Real, &[vr::RG_EPSILON], &[0.5]).unwrap();
    a.enter_initialization_mode().unwrap();
    a.exit_initialization_mode().unwrap();
    let step = |i: &mut Instance<CpgModel>, n: usize| {
        for _ in 0..n {
            let t = i.time();
            i.set(
                "s",
                BaseType::Real,
                &[vr::MLR_RHYTHM, vr::R_HEEL_FORCE],
                &[(6.0 * t).sin(), 400.0 * t.cos().abs()],
            )
            .unwrap();
            i.do_step(t, 0.001).unwrap();
        }
    };
    step(&mut a, 2000);
    let snap = a.save_state();
    let mut b = new_instance();
    b.restore_state(&snap).unwrap();
    step(&mut a, 2000);
    step(&mut b, 2000);
    assert_eq!(a.values(), b.values());
    assert_eq!(a.time().to_bits(), b.time().to_bits());
}

#[test]
fn a_tunable_threshold_set_across_its_partner_is_refused_at_the_set() {
    let mut i = new_instance();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    // load_off above load_on: each value is within its own range, the pair is not
    let e = i
        .set("fmi2SetReal", BaseType::Real, &[vr::STANCE_LOAD_OFF], &[0.5])
        .unwrap_err();
    assert!(e.message.contains("stance.load_off"), "{e:?}");
    assert_eq!(i.values().get(vr::STANCE_LOAD_OFF), 0.05, "nothing changed");
    i.do_step(0.0, 0.001).unwrap();
    // both moved in one call, in an order that keeps the rule, is fine
    i.set(
        "fmi2SetReal",
        BaseType::Real,
        &[vr::STANCE_LOAD_ON, vr::STANCE_LOAD_OFF],
        &[0.6, 0.5],
    )
    .unwrap();
    i.do_step(0.001, 0.001).unwrap();
}

/// Fuzzing the restore of forged states (their checksums made good): random values, edited
/// bytes of the network's own state. Nothing panics; a state refused changes nothing, and one
/// accepted steps or fails with an error.
mod fuzz {
    use super::*;
    use fmi2_export::forge::{restore_forged, Forgery};
    use proptest::prelude::*;

    fn stepped() -> Instance<CpgModel> {
        let mut i = new_instance();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        for k in 0..50 {
            i.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        i
    }

    fn value() -> impl Strategy<Value = f64> {
        prop_oneof![-1e3..1e3f64, Just(f64::NAN), Just(f64::INFINITY), Just(1e9), Just(0.0)]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]
        #[test]
        fn forged_states_are_refused_or_run(
            edits in proptest::collection::vec((any::<usize>(), value()), 0..6),
            model_edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..4),
            cut in proptest::option::of(any::<usize>()),
        ) {
            let mut i = stepped();
            let forgery = Forgery { values: edits, model_bytes: model_edits, cut };
            prop_assert_eq!(restore_forged(&mut i, &forgery), Ok(()));
        }
    }
}

#[test]
fn a_tunable_parameter_changed_between_steps_takes_effect_at_the_next_step() {
    let run = |change: Option<f64>| {
        let mut m = CpgModel::new(&Context {
            instance_name: String::new(),
            resources: None,
        })
        .unwrap();
        let mut v = Values::from_start(&MODEL);
        m.initialize(0.0, &mut v, &Logger::silent()).unwrap();
        let mut excitation = Vec::new();
        for k in 0..40 {
            if k == 20 {
                if let Some(w_m) = change {
                    v.set(vr::HIP1_W_M, w_m);
                }
            }
            assert_eq!(
                m.do_step(0.001 * k as f64, 0.001, &mut v, &Logger::silent()),
                StepOutcome::Ok
            );
            excitation.push(v.get(tables::EXCITATION[0][0][0]));
        }
        excitation
    };
    let (same, changed) = (run(None), run(Some(0.2)));
    // the same until the change, different from the step after it on
    assert_eq!(same[..20], changed[..20]);
    assert!(
        same[20..].iter().zip(&changed[20..]).all(|(a, b)| a != b),
        "{same:?} {changed:?}"
    );
    // setting a parameter to the value it has changes nothing
    assert_eq!(run(Some(1.0)), same);
}
