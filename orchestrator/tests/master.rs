//! The master algorithm on the project's FMUs (`cargo xtask test` packages them first).

use orchestrator::install::Setup;
use orchestrator::master::{InitialInputs, Master, MasterConfig};
use orchestrator::run::{run, RunOptions};
use orchestrator::scenario::{Scenario, Scheme};
use orchestrator::ssd::SystemStructure;
use orchestrator::system::System;
use std::path::{Path, PathBuf};

fn fmu_dir() -> PathBuf {
    let dir = std::env::var_os("GAIT_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"));
    for f in ["cpg", "body", "integrator"] {
        assert!(
            dir.join(format!("{f}.fmu")).exists(),
            "{f}.fmu missing in {}: run `cargo xtask package`",
            dir.display()
        );
    }
    dir
}

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// x' = v (component x), v' = −k·x (component v): two integrator FMUs.
fn oscillator_ssd() -> String {
    oscillator_ssd_in_order(["x", "v"])
}

/// The same system with its components in the given order (the order Gauss–Seidel steps them).
fn oscillator_ssd_in_order(order: [&str; 2]) -> String {
    let comp = |name: &str| {
        format!(
            r#"<ssd:Component name="{name}" source="resources/integrator.fmu"><ssd:Connectors>
            <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
            <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>"#
        )
    };
    format!(
        r#"<?xml version="1.0"?><ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
        xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="oscillator">
        <ssd:System name="oscillator"><ssd:Elements>{}{}</ssd:Elements><ssd:Connections>
        <ssd:Connection startElement="x" startConnector="y" endElement="v" endConnector="u"/>
        <ssd:Connection startElement="v" startConnector="y" endElement="x" endConnector="u"/>
        </ssd:Connections></ssd:System></ssd:SystemStructureDescription>"#,
        comp(order[0]),
        comp(order[1])
    )
}

/// The split oscillator in the given component order, x(0) = `x0`, v(0) = `v0`, v' = −k·x.
fn oscillator_master(order: [&str; 2], (x0, v0): (f64, f64), k: f64, scheme: Scheme, h: f64) -> Master {
    let ssd = SystemStructure::parse(&oscillator_ssd_in_order(order)).unwrap();
    let system = System::load(&ssd, &fmu_dir()).unwrap();
    let (x, v) = (system.component("x").unwrap(), system.component("v").unwrap());
    let settings = vec![
        (x, "y0".to_string(), x0),
        (v, "y0".to_string(), v0),
        (v, "gain".to_string(), -k),
    ];
    let config = MasterConfig {
        start: 0.0,
        step: h,
        stop: None,
        scheme,
        initial_inputs: InitialInputs::FromOutputs,
    };
    Master::new(system, &settings, &[], config).unwrap()
}

fn oscillator_error(scheme: Scheme, h: f64) -> f64 {
    let k = 4.0; // ω = 2 rad/s
    let mut m = oscillator_master(["x", "v"], (1.0, 0.0), k, scheme, h);
    let steps = (1.0 / h).round() as usize;
    let mut worst = 0.0f64;
    for _ in 0..steps {
        m.step().unwrap();
        let exact = (2.0 * m.time()).cos();
        worst = worst.max((m.outputs(0)[0] - exact).abs());
    }
    worst
}

#[test]
fn gauss_seidel_and_jacobi_converge_at_first_order() {
    for scheme in [Scheme::GaussSeidel, Scheme::Jacobi] {
        let (e1, e2, e3) = (
            oscillator_error(scheme, 0.01),
            oscillator_error(scheme, 0.005),
            oscillator_error(scheme, 0.0025),
        );
        let (r1, r2) = (e1 / e2, e2 / e3);
        assert!(
            (1.8..2.2).contains(&r1) && (1.8..2.2).contains(&r2),
            "{scheme:?}: errors {e1:.3e} {e2:.3e} {e3:.3e}"
        );
    }
}

fn gait_master(scheme: Scheme) -> Master {
    scheduled_gait_master(scheme, &[])
}

/// The gait system at 1 ms from t = 0, its inputs following `schedules`.
fn scheduled_gait_master(scheme: Scheme, schedules: &[orchestrator::scenario::Schedule]) -> Master {
    let ssd = SystemStructure::read(&root().join("system/SystemStructure.ssd")).unwrap();
    let system = System::load(&ssd, &fmu_dir()).unwrap();
    let config = MasterConfig {
        start: 0.0,
        step: 1e-3,
        stop: None,
        scheme,
        initial_inputs: InitialInputs::FromOutputs,
    };
    Master::new(system, &[], schedules, config).unwrap()
}

#[test]
fn saving_both_fmus_and_going_back_reproduces_the_continuation_bit_exactly() {
    let mut m = gait_master(Scheme::GaussSeidel);
    for _ in 0..300 {
        m.step().unwrap();
    }
    let saved = m.save().unwrap();
    let run = |m: &mut Master| {
        let mut rows = Vec::new();
        for _ in 0..300 {
            m.step().unwrap();
            rows.extend_from_slice(m.outputs(0));
            rows.extend_from_slice(m.outputs(1));
        }
        rows
    };
    let first = run(&mut m);
    m.restore(&saved).unwrap();
    assert_eq!(m.time(), 0.3);
    let again = run(&mut m);
    assert!(first.iter().zip(&again).all(|(a, b)| a.to_bits() == b.to_bits()));
}

fn load_err(ssd: &str) -> String {
    match System::load(&SystemStructure::parse(ssd).unwrap(), &fmu_dir()) {
        Ok(_) => panic!("loaded"),
        Err(e) => e,
    }
}

#[test]
fn bad_systems_are_refused_with_the_culprit_named() {
    let good = oscillator_ssd();
    let e = load_err(&good.replace("resources/integrator.fmu\"", "resources/missing.fmu\""));
    assert!(e.contains("missing.fmu") && e.contains("\"x\""), "{e}");
    let e = load_err(&good.replace(
        r#"endElement="v" endConnector="u""#,
        r#"endElement="v" endConnector="w""#,
    ));
    assert!(e.contains("x.y → v.w") && e.contains("no variable \"w\""), "{e}");
    let e = load_err(&good.replace(
        r#"startElement="x" startConnector="y" endElement="v" endConnector="u""#,
        r#"startElement="x" startConnector="u" endElement="v" endConnector="u""#,
    ));
    assert!(e.contains("x.u has causality Input"), "{e}");
}

fn options(out: &Path, system: &Path) -> RunOptions {
    RunOptions {
        setup: Setup::given(
            system,
            &fmu_dir(),
            &root().join("data/gait/kinematics_winter_normal_cadence.csv"),
        ),
        out: out.to_path_buf(),
        force: false,
        scheme: None,
        initial_inputs: InitialInputs::FromOutputs,
        stop: None,
        signals: Default::default(),
    }
}

#[test]
fn a_failure_midway_keeps_the_results_and_says_where() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = dir.path().join("osc.ssd");
    std::fs::write(&ssd, oscillator_ssd()).unwrap();
    let sc = Scenario::parse(
        "name = 'osc'\nduration = 1.0\nstep = 0.01\n[set]\n'x.y0' = 1.0\n'v.gain' = -4.0\n'v.fail_at' = 0.5",
        dir.path(),
    )
    .unwrap();
    let out = dir.path().join("run");
    let s = run(&sc, &options(&out, &ssd), |_, _| ()).unwrap();
    assert!(!s.completed);
    let err = s.error.unwrap();
    assert!(
        err.contains("t = 0.50")
            && err.contains("v (integrator.fmu): fmi2DoStep returned Error")
            && err.contains("asked to fail"),
        "{err}"
    );
    let rows = std::fs::read_to_string(out.join("signals.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 1 + 51, "header, t = 0 and 50 steps");
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("\"completed\": false"));
    // the folder exists now: never silently overwritten
    let e = run(&sc, &options(&out, &ssd), |_, _| ()).unwrap_err();
    assert!(e.contains("exists") && e.contains("--force"), "{e}");
}

#[test]
fn unknown_inputs_and_parameters_in_a_scenario_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = dir.path().join("osc.ssd");
    std::fs::write(&ssd, oscillator_ssd()).unwrap();
    let sched = "name = 'osc'\nduration = 0.1\n[[schedule]]\nvariable = 'x.speed'\nkind = 'piecewise-constant'\npoints = [[0.0, 1.0]]";
    let e = run(
        &Scenario::parse(sched, dir.path()).unwrap(),
        &options(&dir.path().join("a"), &ssd),
        |_, _| (),
    )
    .unwrap_err();
    assert!(e.contains("x.speed") && e.contains("no variable \"speed\""), "{e}");
    let connected = sched.replace("x.speed", "x.u");
    let e = run(
        &Scenario::parse(&connected, dir.path()).unwrap(),
        &options(&dir.path().join("b"), &ssd),
        |_, _| (),
    )
    .unwrap_err();
    assert!(e.contains("already connected"), "{e}");
    let e = run(
        &Scenario::parse("name = 'osc'\nduration = 0.1\n[set]\n'w.gain' = 1.0", dir.path()).unwrap(),
        &options(&dir.path().join("c"), &ssd),
        |_, _| (),
    )
    .unwrap_err();
    assert!(e.contains("no component \"w\""), "{e}");
}

#[test]
fn a_gait_run_writes_signals_summary_and_an_opensim_motion_file() {
    let dir = tempfile::tempdir().unwrap();
    let sc = Scenario::parse("name = 'short'\nduration = 0.05", dir.path()).unwrap();
    let out = dir.path().join("run");
    let s = run(
        &sc,
        &options(&out, &root().join("system/SystemStructure.ssd")),
        |_, _| (),
    )
    .unwrap();
    assert!(s.completed && s.steps == 50);
    let mot = std::fs::read_to_string(out.join("coordinates.mot")).unwrap();
    let mut lines = mot.lines();
    assert_eq!(lines.next(), Some("short"));
    assert!(mot.contains("nRows=51\n") && mot.contains("inDegrees=yes\nendheader\n"));
    let header = mot.lines().find(|l| l.starts_with("time\t")).unwrap();
    assert_eq!(header, "time\tpelvis_tilt\tpelvis_tx\tpelvis_ty\thip_flexion_r\tknee_angle_r\tankle_angle_r\thip_flexion_l\tknee_angle_l\tankle_angle_l");
    let last: Vec<f64> = mot
        .lines()
        .last()
        .unwrap()
        .split('\t')
        .map(|x| x.parse().unwrap())
        .collect();
    let signals = orchestrator::signals::Signals::read_run(&out).unwrap();
    // the summary's metrics come from the values kept in memory: the file must give the same
    let opts = options(&out, &root().join("system/SystemStructure.ssd"));
    let (reference, emg) =
        orchestrator::metrics::read_reference_and_norms(&opts.setup.reference_file().unwrap()).unwrap();
    let from_file = orchestrator::metrics::metrics(&signals, &reference, &emg, 0.05 / 3.0, &[]);
    assert_eq!(
        serde_json::to_string(&from_file).unwrap(),
        serde_json::to_string(&s.metrics).unwrap(),
        "signals.csv parses back to the recorded values"
    );
    let tilt = *signals.get("body.pelvis.tilt").unwrap().last().unwrap();
    assert!((last[1] - tilt.to_degrees()).abs() < 1e-9, "tilt in degrees");
    assert_eq!(
        last[3],
        *signals.get("body.pelvis.ty").unwrap().last().unwrap(),
        "translations in metres"
    );
}

#[test]
fn heel_strikes_are_upward_crossings_of_five_percent_body_weight_after_a_swing() {
    let t: Vec<f64> = (0..400).map(|k| k as f64 * 0.01).collect();
    let heel: Vec<f64> = t
        .iter()
        .map(|x| (400.0 * (std::f64::consts::TAU * x).sin()).max(0.0))
        .collect();
    let unloaded_toes = vec![0.0; t.len()];
    let strikes = orchestrator::events::heel_strikes(&t, &heel, &unloaded_toes, 738.8);
    // the first contact, at the start, follows no observed swing
    assert_eq!(strikes.len(), 3);
    assert!((strikes[0] - 1.0).abs() < 0.03, "{strikes:?}");
    assert!(strikes.windows(2).all(|w| (w[1] - w[0] - 1.0).abs() < 0.011));
    // the same heel bouncing under loaded toes: the foot never leaves the ground, no strike
    let loaded_toes = vec![300.0; t.len()];
    let bounces = orchestrator::events::heel_strikes(&t, &heel, &loaded_toes, 738.8);
    assert!(bounces.is_empty(), "{bounces:?}");
    // a heel touching down twice within MIN_SWING is one strike
    let double: Vec<f64> = t
        .iter()
        .map(|x| {
            if (0.5..0.6).contains(x) || (0.65..0.9).contains(x) {
                400.0
            } else {
                0.0
            }
        })
        .collect();
    let once = orchestrator::events::heel_strikes(&t, &double, &unloaded_toes, 738.8);
    assert_eq!(once.len(), 1);
    assert!((once[0] - 0.5).abs() < 1e-9);
}

#[test]
fn a_type_mismatch_is_named() {
    let ssd = r#"<?xml version="1.0"?><ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
        xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="t">
        <ssd:System name="t"><ssd:Elements>
        <ssd:Component name="body" source="resources/body.fmu"><ssd:Connectors>
          <ssd:Connector name="integrator.steps" kind="output"><ssc:Integer/></ssd:Connector></ssd:Connectors></ssd:Component>
        <ssd:Component name="x" source="resources/integrator.fmu"><ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>
        </ssd:Elements><ssd:Connections>
        <ssd:Connection startElement="body" startConnector="integrator.steps" endElement="x" endConnector="u"/>
        </ssd:Connections></ssd:System></ssd:SystemStructureDescription>"#;
    let e = load_err(ssd);
    assert!(
        e.contains("types differ: body.integrator.steps is Integer, x.u is Real"),
        "{e}"
    );
}

/// The first step of the split oscillator from x = v = 1, exactly: (x₁, v₁).
fn first_step(order: [&str; 2], scheme: Scheme) -> (f64, f64) {
    let (k, h) = (4.0, 0.125);
    let mut m = oscillator_master(order, (1.0, 1.0), k, scheme, h);
    let (x, v) = (m.system.component("x").unwrap(), m.system.component("v").unwrap());
    m.step().unwrap();
    (m.outputs(x)[0], m.outputs(v)[0])
}

#[test]
fn gauss_seidel_hands_each_component_the_outputs_its_predecessors_just_made() {
    let (k, h) = (4.0, 0.125);
    // the integrator: y ← y + gain·u·h with u held over the step
    let x_from = |v: f64| 1.0 + 1.0 * v * h;
    let v_from = |x: f64| 1.0 + -k * x * h;
    // Gauss–Seidel in the order x, v: v sees the x just computed
    assert_eq!(
        first_step(["x", "v"], Scheme::GaussSeidel),
        (x_from(1.0), v_from(x_from(1.0)))
    );
    // Jacobi: both see the outputs at the start of the step, whatever the order
    let jacobi = (x_from(1.0), v_from(1.0));
    assert_eq!(first_step(["x", "v"], Scheme::Jacobi), jacobi);
    assert_eq!(first_step(["v", "x"], Scheme::Jacobi), jacobi);
    // reversing the order under Gauss–Seidel: now x sees the new v
    assert_eq!(
        first_step(["v", "x"], Scheme::GaussSeidel),
        (x_from(v_from(1.0)), v_from(1.0))
    );
    assert_ne!(
        first_step(["v", "x"], Scheme::GaussSeidel),
        first_step(["x", "v"], Scheme::GaussSeidel)
    );
}

#[test]
fn malformed_or_inconsistent_system_files_are_refused_with_the_culprit_named() {
    let good = oscillator_ssd();
    assert!(SystemStructure::parse(&good).is_ok());
    // not XML, or not an SSD
    for bad in [
        "",
        "<ssd:SystemStructureDescription",
        &good[..good.len() / 2],
        "<html><body/></html>",
    ] {
        assert!(SystemStructure::parse(bad).is_err(), "{bad:?} parsed");
    }
    let e = SystemStructure::parse(&good.replace(
        r#"version="1.0" name="oscillator""#,
        r#"version="2.0" name="oscillator""#,
    ))
    .unwrap_err();
    assert!(e.contains("\"2.0\"") && e.contains("SSP 1.0"), "{e}");
    // a connector declared with the wrong kind
    let misdeclared = good.replacen(
        r#"<ssd:Connector name="u" kind="input">"#,
        r#"<ssd:Connector name="u" kind="output">"#,
        1,
    );
    let e = load_err(&misdeclared);
    assert!(e.contains("declared") && e.contains("x.u"), "{e}");
    // a connection to a connector the component does not declare
    let undeclared = good.replacen(
        r#"<ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>"#,
        "",
        1,
    );
    let e = load_err(&undeclared);
    assert!(e.contains("declares no connector \"u\""), "{e}");
    // two connections into one input
    let doubled = good.replace(
        "</ssd:Connections>",
        r#"<ssd:Connection startElement="v" startConnector="y" endElement="v" endConnector="u"/></ssd:Connections>"#,
    );
    let e = load_err(&doubled);
    assert!(e.contains("already connected") && e.contains("v.y → v.u"), "{e}");
}

#[test]
fn the_body_weight_the_metrics_use_is_the_body_fmus_and_the_controllers_default_matches_it() {
    let mut m = gait_master(Scheme::GaussSeidel);
    let weight = m.body_weight().expect("the body says its mass");
    let cpg = m.system.component("cpg").unwrap();
    let sn = m.system.components[cpg]
        .fmu
        .description()
        .variable("sn.body_weight")
        .unwrap()
        .start()
        .unwrap();
    // the controller normalizes ground forces by the weight of the body it was made for
    assert!(
        (sn - weight).abs() < 0.05,
        "cpg sn.body_weight {sn} N, the body {weight} N"
    );
    // and a run's summary records the weight its metrics used
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let sc = Scenario::parse("name = 'w'\nduration = 0.05", Path::new(".")).unwrap();
    let s = run(
        &sc,
        &options(&out, &root().join("system/SystemStructure.ssd")),
        |_, _| (),
    )
    .unwrap();
    assert_eq!(s.body_weight, Some(weight));
}

#[test]
fn every_committed_scenario_parses_and_runs_its_first_tenth_of_a_second() {
    let dir = tempfile::tempdir().unwrap();
    let mut files: Vec<PathBuf> = Vec::new();
    for folder in ["scenarios", "scenarios/search"] {
        for entry in std::fs::read_dir(root().join(folder)).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                files.push(path);
            }
        }
    }
    files.sort();
    assert!(files.len() >= 4, "{files:?}");
    for (k, file) in files.iter().enumerate() {
        let mut sc = Scenario::read(file).unwrap_or_else(|e| panic!("{e}"));
        sc.duration = (0.1 / sc.step).round().max(1.0) * sc.step;
        let out = dir.path().join(k.to_string());
        let s = run(
            &sc,
            &options(&out, &root().join("system/SystemStructure.ssd")),
            |_, _| (),
        )
        .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        assert!(s.completed, "{}: {:?}", file.display(), s.error);
    }
}

#[test]
fn a_scheduled_input_starts_at_its_schedules_value() {
    // θMLR = 5 from the start: the PF neurons, and so the excitations, are silent from the
    // initial outputs on (the FMU initializes from the schedule's value, not its start value)
    let master = |theta: f64| {
        let sc = Scenario::parse(
            &format!("name = 'x'\nduration = 1.0\n[[schedule]]\nvariable = 'cpg.mlr.theta'\nkind = 'piecewise-constant'\npoints = [[0.0, {theta:?}]]"),
            Path::new("."),
        )
        .unwrap();
        scheduled_gait_master(Scheme::GaussSeidel, &sc.schedules)
    };
    let pf = |m: &Master| {
        let cpg = m.system.components.iter().position(|c| c.name == "cpg").unwrap();
        let names = m.output_names(cpg);
        let k = names.iter().position(|n| n == "cpg.r.hip1.flex.pf").unwrap();
        m.outputs(cpg)[k]
    };
    let (walking, frozen) = (master(0.0), master(5.0));
    assert!(pf(&walking) > 0.01, "{}", pf(&walking));
    assert!(pf(&frozen) < 1e-3 * pf(&walking), "{}", pf(&frozen));
}
