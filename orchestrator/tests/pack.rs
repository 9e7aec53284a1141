//! `gait pack SCENARIO`: the archive carries the whole experiment. Run by this master from the
//! archive alone (no parameter files, no schedules of its own), the packed `freezing` gives
//! exactly the run of the scenario itself, through its θMLR switch at 3 s.

use orchestrator::install::Setup;
use orchestrator::master::InitialInputs;
use orchestrator::run::{run, RunOptions};
use orchestrator::scenario::Scenario;
use orchestrator::signals::Signals;
use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;

mod common;
use common::{fmu_dir, root};

fn reference() -> std::path::PathBuf {
    root().join("data/gait/kinematics_winter_normal_cadence.csv")
}

fn run_into(sc: &Scenario, system: &Path, fmus: &Path, out: &Path) -> Signals {
    let opts = RunOptions {
        setup: Setup::given(system, fmus, &reference()),
        out: out.to_path_buf(),
        force: false,
        scheme: None,
        initial_inputs: InitialInputs::FromOutputs,
        stop: None,
        signals: Default::default(),
    };
    let summary = run(sc, &opts, |_, _| ()).unwrap();
    assert!(summary.completed, "{:?}", summary.error);
    Signals::read_run(out).unwrap()
}

fn unpack(ssp: &Path, into: &Path) {
    let mut z = zip::ZipArchive::new(std::fs::File::open(ssp).unwrap()).unwrap();
    z.extract(into).unwrap();
}

#[test]
fn the_packed_freezing_scenario_alone_runs_exactly_as_the_scenario() {
    let dir = tempfile::tempdir().unwrap();
    // the seed's silent freeze, whose excitations show the command at once
    let mut sc = Scenario::read(&root().join("scenarios/freezing-seed.toml")).unwrap();
    sc.duration = 3.5; // through the freeze command at 3 s
    let setup = Setup::given(&root().join("system/SystemStructure.ssd"), &fmu_dir(), &reference());
    let ssp = dir.path().join("freezing.ssp");
    orchestrator::ssp::pack_scenario(&sc, &setup, &[], &ssp).unwrap();
    let unpacked = dir.path().join("unpacked");
    unpack(&ssp, &unpacked);

    // the scenario's values are the packed FMUs' start values, and its SSV binding
    let mut ssv = String::new();
    zip::ZipArchive::new(std::fs::File::open(&ssp).unwrap())
        .unwrap()
        .by_name("resources/cpg.ssv")
        .unwrap()
        .read_to_string(&mut ssv)
        .unwrap();
    assert!(ssv.contains("<ssv:Parameter name=\"reflex.enabled\">"), "{ssv}");

    let direct = run_into(
        &sc,
        &root().join("system/SystemStructure.ssd"),
        &fmu_dir(),
        &dir.path().join("direct"),
    );
    let bare = Scenario {
        parameters: BTreeMap::new(),
        set: BTreeMap::new(),
        schedules: Vec::new(),
        ..sc.clone()
    };
    let packed = run_into(
        &bare,
        &unpacked.join("SystemStructure.ssd"),
        &unpacked.join("resources"),
        &dir.path().join("packed"),
    );
    let theta = packed.get("schedule.y1").expect("the schedule component's output");
    assert_eq!(theta[2999], 0.0);
    assert_eq!(theta[3000], 5.0);
    let mut compared = 0;
    for (name, values) in direct.columns() {
        assert_eq!(packed.get(name), Some(values), "{name}");
        compared += 1;
    }
    assert!(compared > 400, "{compared}");
    // the freeze happened: the excitations went silent after 3 s
    let excitation = direct.get("cpg.r.ankle.ext.excitation").unwrap();
    assert!(excitation[3400] < 0.05, "{}", excitation[3400]);
}

#[test]
fn what_a_packed_scenario_cannot_carry_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let setup = Setup::given(&root().join("system/SystemStructure.ssd"), &fmu_dir(), &reference());
    let mut sc = Scenario::read(&root().join("scenarios/freezing.toml")).unwrap();
    sc.schedules[0].points = (0..17).map(|k| (k as f64, 0.0)).collect();
    let e = orchestrator::ssp::pack_scenario(&sc, &setup, &[], &dir.path().join("x.ssp")).unwrap_err();
    assert!(e.contains("cpg.mlr.theta") && e.contains("at most 16"), "{e}");
    let mut sc = Scenario::read(&root().join("scenarios/freezing.toml")).unwrap();
    sc.schedules[0].variable = "cpg.r.heel.force".into();
    let e = orchestrator::ssp::pack_scenario(&sc, &setup, &[], &dir.path().join("z.ssp")).unwrap_err();
    assert!(e.contains("cpg.r.heel.force") && e.contains("already connected"), "{e}");
    let sc = Scenario::read(&root().join("scenarios/normal.toml")).unwrap();
    let e = orchestrator::ssp::pack_scenario(
        &sc,
        &setup,
        &["body.muscle.soleus_r.excitation".into()],
        &dir.path().join("y.ssp"),
    )
    .unwrap_err();
    assert!(
        e.contains("--record body.muscle.soleus_r.excitation: not an output"),
        "{e}"
    );
    assert!(!dir.path().join("x.ssp").exists() && !dir.path().join("y.ssp").exists());
}
