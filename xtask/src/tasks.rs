//! The main job, all tests and the benchmarks.

use crate::package::{self, cargo, root, run};
use anyhow::{bail, Result};
use std::path::PathBuf;
use std::process::Command;

/// The project's Python (a venv made by tools/setup.sh), else `python3`.
fn python() -> PathBuf {
    let venv = root().join(".venv/bin/python");
    if venv.exists() {
        venv
    } else {
        "python3".into()
    }
}

/// Whether the project's Python imports `modules` (a comma-separated list).
fn python_has(modules: &str) -> bool {
    Command::new(python())
        .args(["-c", &format!("import {modules}")])
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

fn check_python_packages() -> Result<()> {
    if !python_has("fmpy, pytest, matplotlib") {
        bail!("the Python tools (fmpy, pytest, matplotlib) are missing: run tools/setup.sh first");
    }
    Ok(())
}

pub fn main_job() -> Result<()> {
    package::package(&[])?;
    run(cargo().args(["build", "--release", "-p", "orchestrator", "--bin", "gait"]))?;
    let gait = package::target_dir().join("release/gait");
    for scenario in SEED_SCENARIOS {
        // the main job may redo its own output folders
        run(Command::new(&gait)
            .args(["run", scenario, "--force"])
            .current_dir(root()))?;
    }
    for scenario in EXTENSION_SCENARIOS {
        run(Command::new(&gait)
            .args(["run", scenario, "--force"])
            .current_dir(root()))?;
    }
    run(Command::new(&gait)
        .args(["compare", "out/normal", "out/freezing"])
        .current_dir(root()))?;
    Ok(())
}

/// The extensions' scenarios the main job shows beside the seed's: the freeze that stands on
/// its own feet, speed from the drive, the fresh reflex walk, the start from quiet standing.
const EXTENSION_SCENARIOS: [&str; 4] = ["freezing", "speed-steps", "geyer-herr", "stand-and-go"];

/// The seed's experiments, with the full controller and with the seed's own: the main job runs
/// them, and their signals are the checksums a refactoring must keep.
const SEED_SCENARIOS: [&str; 5] = [
    "normal",
    "freezing-seed",
    "seed-normal",
    "seed-standing",
    "seed-freezing",
];

/// Where the signals' checksums are recorded (`sha256  scenario` per line).
const CHECKSUMS: &str = "docs/signal-checksums.txt";

/// Run the seed's scenarios and compare the SHA-256 of each `signals.csv` with the recorded ones
/// (or record them): a change meant to keep behaviour shows here bit for bit.
pub fn checksums(record: bool) -> Result<()> {
    use sha2::{Digest, Sha256};
    package::package(&[])?;
    run(cargo().args(["build", "--release", "-p", "orchestrator", "--bin", "gait"]))?;
    let gait = package::target_dir().join("release/gait");
    let dir = tempfile::tempdir()?;
    let mut lines = Vec::new();
    for scenario in SEED_SCENARIOS {
        let out = dir.path().join(scenario);
        run(Command::new(&gait)
            .args(["run", scenario, "--no-plots", "--quiet", "--out"])
            .arg(&out)
            .current_dir(root()))?;
        let digest = Sha256::digest(std::fs::read(out.join("signals.csv"))?);
        let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
        lines.push(format!("{hex}  {scenario}"));
    }
    let path = root().join(CHECKSUMS);
    if record {
        std::fs::write(&path, lines.join("\n") + "\n")?;
        println!("recorded {}", path.display());
        return Ok(());
    }
    let recorded = std::fs::read_to_string(&path).unwrap_or_default();
    let mut differ = Vec::new();
    for line in &lines {
        let same = recorded.lines().any(|l| l == line);
        println!("{line}  {}", if same { "same" } else { "DIFFERS from the record" });
        if !same {
            differ.push(line.rsplit(' ').next().unwrap_or("").to_string());
        }
    }
    if !differ.is_empty() {
        bail!(
            "the signals of {} differ from {CHECKSUMS} (record them with --record if the change is meant)",
            differ.join(", ")
        );
    }
    Ok(())
}

pub fn test_all() -> Result<()> {
    check_python_packages()?;
    // the importer's tests load the packaged FMUs: package first
    package::package(&[])?;
    let fmu_dir = package::target_dir().join("fmu");
    // the tests' extracted FMUs (some deliberately broken) stay in the build folder
    let cache = package::target_dir().join("fmu-cache");
    run(cargo()
        .args(["test", "--workspace"])
        .env("GAIT_FMU_DIR", &fmu_dir)
        .env("GAIT_FMU_CACHE", &cache))?;
    run(cargo().args(["build", "--release", "-p", "orchestrator", "--bin", "gait"]))?;
    run(Command::new(python())
        .args(["-m", "pytest", "-q", "tests/python"])
        .env("GAIT_FMU_DIR", &fmu_dir)
        .env("GAIT_FMU_CACHE", &cache)
        .env("GAIT_BIN", package::target_dir().join("release/gait"))
        .current_dir(root()))?;
    Ok(())
}

pub fn bench() -> Result<()> {
    check_python_packages()?;
    let fmus = package::package(&[])?;
    run(cargo().args(["bench", "-p", "cpg-network", "--bench", "network_step"]))?;
    run(cargo().args(["bench", "-p", "body-model", "--bench", "forces"]))?;
    run(cargo().args(["run", "--release", "-p", "body-fmu", "--example", "bench_body"]))?;
    run(cargo().args(["run", "--release", "-p", "orchestrator", "--example", "bench_coupled"]))?;
    run(cargo().args(["run", "--release", "-p", "orchestrator", "--example", "bench_optimize"]))?;
    bench_gait_run()?;
    run(cargo()
        .args([
            "run",
            "--release",
            "-p",
            "orchestrator",
            "--example",
            "bench_cpg_fmu",
            "--",
        ])
        .arg(&fmus[0]))?;
    run(Command::new(python())
        .arg(root().join("tests/python/bench_fmpy.py"))
        .arg(&fmus[0]))?;
    Ok(())
}

/// `gait run normal` as a user runs it (the whole process, plots off), fastest of three, against
/// the target of 25× real time; with its signals as CSV (the default) and as an Arrow stream,
/// alternated in one run so that the ratio holds on this host's drifting speed.
fn bench_gait_run() -> Result<()> {
    run(cargo().args(["build", "--release", "-p", "orchestrator", "--bin", "gait"]))?;
    let gait = package::target_dir().join("release/gait");
    let dir = tempfile::tempdir()?;
    let formats = ["csv", "arrow"];
    let mut best = [f64::INFINITY; 2];
    for _ in 0..3 {
        for (k, format) in formats.iter().enumerate() {
            let start = std::time::Instant::now();
            run(Command::new(&gait)
                .args([
                    "run",
                    "normal",
                    "--no-plots",
                    "--quiet",
                    "--force",
                    "--signals",
                    format,
                    "--out",
                ])
                .arg(dir.path().join(format))
                .current_dir(root()))?;
            best[k] = best[k].min(start.elapsed().as_secs_f64());
        }
    }
    for (format, best) in formats.iter().zip(best) {
        let factor = 6.0 / best;
        println!(
            "gait run normal --signals {format} (whole process, plots off): {best:.2} s for 6 s = {factor:.1}× real time, \
             fastest of 3; target at least 25×: {}",
            if factor >= 25.0 { "met" } else { "missed" }
        );
    }
    println!("  the Arrow stream's run takes {:.2}× the CSV's", best[1] / best[0]);
    Ok(())
}

/// The body against a peer simulator in one run: this project's body.fmu bench (the default
/// integrator, 1 ms steps) alternated with OpenSim 4.6 on the same reduced Rajagopal model
/// (`tools/opensim_peer_bench.py`), in its 1 ms tick loop and in one integrate call; the ratios
/// of wall time per simulated second.
pub fn peer_bench(peer: &str, model: &std::path::Path) -> Result<()> {
    if peer != "opensim" {
        bail!("--peer {peer}: the peer simulator this bench knows is opensim");
    }
    let model = if model.is_absolute() {
        model.to_path_buf()
    } else {
        root().join(model)
    };
    if !model.is_file() {
        bail!(
            "--model {}: no such file (the Rajagopal 2016 model, shared/data/rajagopal2016)",
            model.display()
        );
    }
    if !python_has("opensim") {
        run(Command::new(python()).args(["-m", "pip", "install", "opensim==4.6"]))?;
    }
    run(cargo().args(["build", "--release", "-p", "body-fmu", "--example", "bench_body"]))?;
    let bench_body = package::target_dir().join("release/examples/bench_body");
    let output = |c: &mut Command| -> Result<String> {
        let o = c.output()?;
        if !o.status.success() {
            bail!("{:?} failed: {}", c, String::from_utf8_lossy(&o.stderr));
        }
        Ok(String::from_utf8_lossy(&o.stdout).into_owned())
    };
    let number_after = |text: &str, key: &str| -> Result<f64> {
        let at = text.find(key).ok_or_else(|| anyhow::anyhow!("no {key:?} in {text}"))?;
        let rest = &text[at + key.len()..];
        let end = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .unwrap_or(rest.len());
        Ok(rest[..end].parse()?)
    };
    let peer_run = |mode: &str, seconds: &str| -> Result<f64> {
        let text = output(
            Command::new(python())
                .arg(root().join("tools/opensim_peer_bench.py"))
                .arg(&model)
                .args([seconds, mode]),
        )?;
        number_after(&text, "wall seconds per simulated second: ")
    };
    for round in 1..=2 {
        let ours = output(Command::new(&bench_body).arg("(default)"))?;
        let factor = number_after(&ours, "real-time factor ")?;
        let ours_per_second = 1.0 / factor;
        let tick = peer_run("tick", "0.5")?;
        let integrate = peer_run("integrate", "1.0")?;
        println!(
            "round {round}: body.fmu {ours_per_second:.4} s per simulated second ({factor:.1}× real time); \
             OpenSim 4.6 tick loop {tick:.2} s ({:.0}× slower), one integrate call {integrate:.2} s ({:.0}× slower)",
            tick / ours_per_second,
            integrate / ours_per_second
        );
    }
    Ok(())
}

pub fn default_params() -> Result<()> {
    for f in package::FMUS {
        let md =
            fmi2_model_description::source::read(&root().join("modelDescription").join(format!("{}.toml", f.name)))?;
        let set = orchestrator::ssv::ParameterSet::defaults_of(&md, "default");
        let path = root().join("params").join(f.name).join("default.ssv");
        std::fs::create_dir_all(path.parent().unwrap())?;
        std::fs::write(&path, set.to_xml())?;
        println!("{}: {} parameters", path.display(), set.values.len());
    }
    Ok(())
}
