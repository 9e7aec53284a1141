//! The `gait` command as a user meets it: nothing lost, nothing deleted, nothing coerced (needs
//! the packaged FMUs). Each test reproduces a failure the CLI once had.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::{fmu_dir, root};

/// `gait SUBCOMMAND …` from the project root, on the packaged FMUs.
fn gait(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_gait"));
    c.current_dir(root()).args(args);
    if matches!(args.first(), Some(&"run") | Some(&"optimize")) {
        c.arg("--fmu-dir").arg(fmu_dir());
    }
    c.stdin(Stdio::null());
    c
}

fn output(mut c: Command) -> Output {
    c.output().expect("gait runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// A scenario file in `dir`: normal's sets and settings, `duration` seconds.
fn walk_scenario(dir: &Path, name: &str, duration: f64) -> PathBuf {
    let text = format!(
        "name = '{name}'\nduration = {duration:?}\n[parameters]\ncpg = '{}'\nbody = '{}'\n[set]\n'body.harness.drop' = 0.1\n",
        root().join("params/cpg/walk-freeze.ssv").display(),
        root().join("params/body/mid-stride-40-90-rest.ssv").display()
    );
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, text).unwrap();
    file
}

/// The pictures `gait run` and `gait plot` draw of a run.
const PLOTS: [&str; 8] = [
    "cpg_layers",
    "sensors",
    "activations",
    "pelvis",
    "joint_angles",
    "ground_forces",
    "joint_mechanics",
    "filmstrip",
];

fn summary(folder: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(folder.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn force_replaces_only_what_a_run_wrote() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = walk_scenario(dir.path(), "brief", 0.2);
    // a folder of the user's: refused, untouched
    let theirs = dir.path().join("theirs");
    std::fs::create_dir_all(theirs.join("sub")).unwrap();
    std::fs::write(theirs.join("important.txt"), "keep").unwrap();
    std::fs::write(theirs.join("sub/thesis.tex"), "keep").unwrap();
    let o = output(gait(&[
        "run",
        p(&scenario),
        "--out",
        p(&theirs),
        "--force",
        "--quiet",
        "--no-plots",
    ]));
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no .gait-run marker"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(theirs.join("important.txt")).unwrap(), "keep");
    assert_eq!(std::fs::read_to_string(theirs.join("sub/thesis.tex")).unwrap(), "keep");
    assert!(!theirs.join("signals.csv").exists());
    // the project's root is such a folder too
    let o = output(gait(&[
        "run",
        p(&scenario),
        "--out",
        ".",
        "--force",
        "--quiet",
        "--no-plots",
    ]));
    assert!(!o.status.success() && stderr(&o).contains("marker"), "{}", stderr(&o));
    assert!(root().join("Cargo.toml").exists());
    // a run folder: --force replaces its files and keeps what the user added
    let run = dir.path().join("run");
    assert!(output(gait(&["run", p(&scenario), "--out", p(&run), "--quiet"]))
        .status
        .success());
    assert!(run.join("pelvis.png").exists());
    std::fs::write(run.join("notes.txt"), "mine").unwrap();
    let o = output(gait(&["run", p(&scenario), "--out", p(&run), "--quiet", "--no-plots"]));
    assert!(
        !o.status.success() && stderr(&o).contains("--force"),
        "without --force: refused"
    );
    let o = output(gait(&[
        "run",
        p(&scenario),
        "--out",
        p(&run),
        "--force",
        "--quiet",
        "--no-plots",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(run.join("notes.txt")).unwrap(), "mine");
    assert!(!run.join("pelvis.png").exists(), "the old run's plots went with it");
    assert!(run.join("signals.csv").exists());
    // an empty folder (made by hand) is simply used
    let empty = dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    assert!(output(gait(&[
        "run",
        p(&scenario),
        "--out",
        p(&empty),
        "--quiet",
        "--no-plots"
    ]))
    .status
    .success());
}

#[test]
fn a_refused_set_up_leaves_no_output_folder() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = walk_scenario(dir.path(), "brief", 0.2);
    let out = dir.path().join("out");
    for (args, named) in [
        (vec!["--set", "body.harness.drop=-5"], "harness.drop"),
        (
            vec!["--set", "body.joint.hip_r.angle=0.1"],
            "not a parameter or an input",
        ),
        (
            vec!["--set", "body.gravity=true"],
            "is a Real, and true is not a number",
        ),
        (vec!["--set", "cpg.reflex.enabled=2.5"], "true/false or 1/0"),
        (
            vec!["--set", "body.harness.drop=0.1", "--set", "body.harness.drop=0.2"],
            "given twice",
        ),
        (vec!["--reference", "/nope/winter.csv"], "/nope/winter.csv"),
    ] {
        let mut all = vec!["run", p(&scenario), "--out", p(&out), "--quiet"];
        all.extend(args.iter().copied());
        let o = output(gait(&all));
        assert!(!o.status.success(), "{args:?} ran");
        assert!(stderr(&o).contains(named), "{args:?}: {}", stderr(&o));
        assert!(!out.exists(), "{args:?} left {}", out.display());
    }
}

#[test]
fn a_step_that_does_not_divide_the_duration_is_refused_before_anything_runs() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.toml");
    std::fs::write(&file, "name = 's'\nduration = 1.0\nstep = 0.003\n").unwrap();
    let out = dir.path().join("out");
    let o = output(gait(&["run", p(&file), "--out", p(&out), "--quiet"]));
    assert!(
        stderr(&o).contains("step 0.003 does not divide the duration 1"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
}

/// Start a run of a long walk, wait until it is under way, and hand back the child.
fn start_long_run(scenario: &Path, out: &Path) -> std::process::Child {
    let child = gait(&["run", p(scenario), "--out", p(out), "--quiet"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    // under way: the signals have passed their first second
    while std::fs::metadata(out.join("signals.csv")).map_or(0, |m| m.len()) < 2_000_000 {
        assert!(started.elapsed() < Duration::from_secs(60), "the run did not start");
        std::thread::sleep(Duration::from_millis(20));
    }
    child
}

fn signal(child: &std::process::Child, name: &str) {
    let ok = Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill -{name}");
}

#[test]
fn an_interrupted_run_writes_its_summary_and_plots_and_stays_usable() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = walk_scenario(dir.path(), "long", 300.0);
    let out = dir.path().join("term");
    let child = start_long_run(&scenario, &out);
    signal(&child, "TERM");
    let o = child.wait_with_output().unwrap();
    assert!(!o.status.success());
    assert!(stderr(&o).contains("interrupted at t ="), "{}", stderr(&o));
    let s = summary(&out);
    assert_eq!(s["completed"], false);
    assert_eq!(s["interrupted"], true);
    let until = s["simulated_until"].as_f64().unwrap();
    assert!(until > 0.0 && until < 300.0, "{until}");
    assert!(s["error"].as_str().unwrap().starts_with("interrupted at t ="));
    for png in PLOTS {
        let f = out.join(format!("{png}.png"));
        assert!(std::fs::metadata(&f).is_ok_and(|m| m.len() > 1000), "{}", f.display());
    }
    // a killed run (no chance to write anything) still leaves a folder the tools read
    let killed = dir.path().join("killed");
    let child = start_long_run(&scenario, &killed);
    signal(&child, "KILL");
    let _ = child.wait_with_output().unwrap();
    let s = summary(&killed);
    assert_eq!(s["completed"], false);
    assert!(s["error"].as_str().unwrap().contains("did not finish"), "{s}");
    for folder in [&out, &killed] {
        let o = output(gait(&["plot", p(folder)]));
        assert!(o.status.success(), "gait plot {}: {}", folder.display(), stderr(&o));
    }
    let cmp = dir.path().join("cmp.png");
    let o = output(gait(&["compare", p(&out), p(&killed), "--out", p(&cmp)]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::metadata(&cmp).is_ok_and(|m| m.len() > 1000));
    // and a rerun into it needs --force, which the marker allows
    let o = output(gait(&["run", p(&scenario), "--out", p(&killed), "--quiet"]));
    assert!(stderr(&o).contains("--force"));
}

#[test]
fn plot_and_compare_write_every_expected_picture() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = walk_scenario(dir.path(), "walk", 2.5);
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for f in [&a, &b] {
        let o = output(gait(&["run", p(&scenario), "--out", p(f), "--quiet", "--no-plots"]));
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let o = output(gait(&["plot", p(&a)]));
    assert!(o.status.success(), "{}", stderr(&o));
    let listed: Vec<String> = String::from_utf8_lossy(&o.stdout).lines().map(String::from).collect();
    assert_eq!(listed.len(), PLOTS.len(), "{listed:?}");
    for png in PLOTS {
        let f = a.join(format!("{png}.png"));
        let bytes = std::fs::read(&f).unwrap_or_default();
        assert!(bytes.len() > 1000 && bytes.starts_with(b"\x89PNG"), "{}", f.display());
        assert!(listed.iter().any(|l| l.ends_with(&format!("{png}.png"))));
    }
    let cmp = dir.path().join("ab.png");
    let o = output(gait(&["compare", p(&a), p(&b), "--out", p(&cmp)]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read(&cmp).unwrap().starts_with(b"\x89PNG"));
    // a folder that is not a run is named
    let o = output(gait(&["plot", p(dir.path())]));
    assert!(stderr(&o).contains("not a run folder"), "{}", stderr(&o));
}

/// A one-parameter search on a 0.5 s walk; `extra` adds options.
fn optimize(out: &Path, extra: &[&str]) -> Output {
    let scenario = walk_scenario(out.parent().unwrap(), "search", 0.5);
    let mut args = vec!["optimize", p(&scenario), "--params", "cpg.knee.w_m", "--out", p(out)];
    if !extra.contains(&"--generations") {
        args.extend(["--generations", "2"]);
    }
    args.extend(extra.iter().copied());
    output(gait(&args))
}

#[test]
fn search_settings_are_checked_and_a_resume_says_what_differs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("search");
    for (bad, named) in [
        (["--population", "1"], "--population 1"),
        (["--population", "0"], "--population 0"),
        (["--sigma", "0"], "--sigma 0"),
        (["--workers", "0"], "--workers 0"),
    ] {
        let o = optimize(&out, &bad);
        assert!(stderr(&o).contains(named), "{bad:?}: {}", stderr(&o));
    }
    let missing = dir.path().join("never");
    let o = optimize(&missing, &["--resume"]);
    assert!(stderr(&o).contains("nothing to resume"), "{}", stderr(&o));
    assert!(!missing.exists(), "--resume made a folder");
    let o = optimize(&out, &["--seed", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = optimize(&out, &["--seed", "4", "--sigma", "0.3", "--resume"]);
    let e = stderr(&o);
    assert!(
        e.contains("--seed: 3 in the checkpoint, 4 now") && e.contains("--sigma: 0.2 in the checkpoint, 0.3 now"),
        "{e}"
    );
    let o = optimize(&out, &["--seed", "3", "--resume", "--generations", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_search_killed_at_any_point_resumes_to_the_same_result() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    let o = optimize(&whole, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let expected = std::fs::read_to_string(whole.join("best.ssv")).unwrap();
    let expected_checkpoint = std::fs::read_to_string(whole.join("checkpoint.json")).unwrap();
    // kills at several moments: before the start is scored, inside generation 1, inside 2
    for delay_ms in [0u64, 150, 400, 900] {
        let out = dir.path().join(format!("killed-{delay_ms}"));
        let scenario = walk_scenario(dir.path(), "search", 0.5);
        let mut child = gait(&[
            "optimize",
            p(&scenario),
            "--params",
            "cpg.knee.w_m",
            "--generations",
            "2",
            "--workers",
            "2",
            "--out",
            p(&out),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
        let started = Instant::now();
        while !out.join("checkpoint.json").exists() && started.elapsed() < Duration::from_secs(30) {
            std::thread::sleep(Duration::from_millis(5));
        }
        std::thread::sleep(Duration::from_millis(delay_ms));
        let _ = child.kill();
        let _ = child.wait();
        let o = optimize(&out, &["--resume"]);
        assert!(o.status.success(), "killed after {delay_ms} ms: {}", stderr(&o));
        assert_eq!(
            std::fs::read_to_string(out.join("best.ssv")).unwrap(),
            expected,
            "killed after {delay_ms} ms"
        );
        assert_eq!(
            std::fs::read_to_string(out.join("checkpoint.json")).unwrap(),
            expected_checkpoint,
            "killed after {delay_ms} ms"
        );
    }
}

#[test]
fn failed_evaluations_reach_standard_error_without_a_terminal() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("search");
    // bounds past the FMU's own range: candidates there are refused by the FMU
    let o = optimize(&out, &["--bound", "cpg.knee.w_m=0:50", "--sigma", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("evaluation(s) failed, e.g.:") && e.contains("knee.w_m"),
        "{e}"
    );
}

#[test]
fn a_search_leaves_a_recipe_that_reruns_it_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    // a variant of the committed normal scenario: half a second
    let scenario = dir.path().join("short.toml");
    std::fs::write(
        &scenario,
        format!(
            "base = '{}'\nduration = 0.5\n",
            root().join("scenarios/normal.toml").display()
        ),
    )
    .unwrap();
    let flags = dir.path().join("flags");
    let o = output(gait(&[
        "optimize",
        p(&scenario),
        "--params",
        "cpg.knee.w_m,cpg.ankle.w_m",
        "--bound",
        "cpg.knee.w_m=0:0.5",
        "--also-perturbed",
        "0.01",
        "--objective",
        "similarity",
        "--combine",
        "geometric",
        "--generations",
        "2",
        "--population",
        "4",
        "--seed",
        "5",
        "--out",
        p(&flags),
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let read = |folder: &Path, file: &str| std::fs::read(folder.join(file)).unwrap();
    // the recipe it left reruns it
    let rerun = dir.path().join("rerun");
    let o = output(gait(&["optimize", p(&flags.join("recipe.toml")), "--out", p(&rerun)]));
    assert!(o.status.success(), "{}", stderr(&o));
    for file in ["best.ssv", "checkpoint.json", "history.csv", "recipe.toml"] {
        assert_eq!(read(&flags, file), read(&rerun, file), "{file}");
    }
    // a recipe written by hand, paths relative to it, says that it reproduces what it produced
    std::fs::create_dir(dir.path().join("recipes")).unwrap();
    let recipe = dir.path().join("recipes/short.toml");
    std::fs::write(
        &recipe,
        "description = 'the same search'\nproduces = '../rerun/best.ssv'\nscenario = '../short.toml'\n\
         perturbed = [0.01]\nobjective = 'similarity'\ncombine = 'geometric'\n\
         parameters = ['cpg.knee.w_m', 'cpg.ankle.w_m']\ngenerations = 2\npopulation = 4\nsigma = 0.2\nseed = 5\n\
         [bounds]\n'cpg.knee.w_m' = [0.0, 0.5]\n",
    )
    .unwrap();
    let by_hand = dir.path().join("by-hand");
    let o = output(gait(&["optimize", p(&recipe), "--out", p(&by_hand)]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(read(&by_hand, "best.ssv"), read(&flags, "best.ssv"));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(said.contains("reproduces") && said.contains("byte for byte"), "{said}");
    // another seed finds another set, and the recipe says so
    let other = dir.path().join("other");
    let o = output(gait(&["optimize", p(&recipe), "--seed", "6", "--out", p(&other)]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_ne!(read(&other, "best.ssv"), read(&flags, "best.ssv"));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("differs"),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    // a recipe is the problem: flags that would change it are refused
    let o = output(gait(&[
        "optimize",
        p(&recipe),
        "--objective",
        "score",
        "--out",
        p(&dir.path().join("no")),
    ]));
    assert!(
        stderr(&o).contains("a recipe defines the search problem") && stderr(&o).contains("--objective"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.path().join("no").exists());
}

#[test]
fn from_another_folder_the_installation_supplies_the_system_scenarios_and_human_reference() {
    // no --system, --reference or scenario path: a named scenario and the gait's reference data
    // come from the installation, not the working directory
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_gait"))
        .current_dir(dir.path())
        .args(["run", "normal", "--out", p(&out), "--quiet", "--no-plots"])
        .arg("--fmu-dir")
        .arg(fmu_dir())
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(summary["completed"].as_bool().unwrap());
    assert!(
        summary["metrics"]["similarity"].as_f64().unwrap() > 0.5,
        "{}",
        summary["metrics"]
    );
    // a reference given by the user that is not there is refused before anything is made
    let o = Command::new(env!("CARGO_BIN_EXE_gait"))
        .current_dir(dir.path())
        .args([
            "run",
            "normal",
            "--out",
            "fresh",
            "--quiet",
            "--reference",
            "winter.csv",
        ])
        .arg("--fmu-dir")
        .arg(fmu_dir())
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert!(
        !o.status.success() && stderr(&o).contains("winter.csv"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.path().join("fresh").exists());
}

#[test]
fn pack_replaces_an_existing_archive_only_when_told() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = dir.path().join("mine.ssp");
    std::fs::write(&ssp, "a file of the user's").unwrap();
    let pack = |force: bool| {
        let mut c = gait(&["pack", "normal", "--out", p(&ssp), "--fmu-dir", p(&fmu_dir())]);
        if force {
            c.arg("--force");
        }
        output(c)
    };
    let o = pack(false);
    assert!(!o.status.success() && stderr(&o).contains("--force"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&ssp).unwrap(), "a file of the user's");
    let o = pack(true);
    assert!(o.status.success(), "{}", stderr(&o));
    let archive = zip::ZipArchive::new(std::fs::File::open(&ssp).unwrap()).unwrap();
    assert!(archive.file_names().any(|n| n == "resources/cpg.ssv"));
}

#[test]
fn a_run_written_as_an_arrow_stream_is_plotted_and_replaced_like_a_csv_one() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = walk_scenario(dir.path(), "brief", 0.3);
    let run = dir.path().join("run");
    let o = output(gait(&["run", p(&scenario), "--out", p(&run), "--quiet", "--no-plots"]));
    assert!(o.status.success(), "{}", stderr(&o));
    let csv_summary = summary(&run);
    // the same run as an Arrow stream replaces the CSV one: its signals.csv goes with it
    let o = output(gait(&[
        "run",
        p(&scenario),
        "--out",
        p(&run),
        "--force",
        "--quiet",
        "--no-plots",
        "--signals",
        "arrow",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!run.join("signals.csv").exists());
    assert!(run.join("signals.arrows").exists());
    let arrow_summary = summary(&run);
    assert_eq!(arrow_summary["signals"], "signals.arrows");
    assert_eq!(arrow_summary["metrics"], csv_summary["metrics"]);
    // gait plot reads it back
    let o = output(gait(&["plot", p(&run)]));
    assert!(o.status.success(), "{}", stderr(&o));
    for name in PLOTS {
        assert!(run.join(format!("{name}.png")).exists(), "{name}");
    }
    // an unknown format is named
    let o = output(gait(&[
        "run",
        p(&scenario),
        "--out",
        p(&dir.path().join("x")),
        "--signals",
        "parquet",
    ]));
    assert!(!o.status.success() && stderr(&o).contains("parquet"), "{}", stderr(&o));
}
