//! Benchmark: evaluations per hour of `gait optimize` for full 6 s episodes (run 7 s, no early
//! stop) on all cores, and the share lost to FMU instantiation and initialization.
//! `cargo run --release -p orchestrator --example bench_optimize` (after `cargo xtask package`).

use orchestrator::cmaes::Cmaes;
use orchestrator::optimize::problem::{ProblemSpec, Setup};
use orchestrator::optimize::{evaluate_all, load_system, problem, unit_start};
use orchestrator::scenario::Scenario;
use std::path::Path;
use std::time::Instant;

fn main() -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let sc = Scenario::read(&root.join("scenarios/normal.toml"))?;
    let setup = Setup::given(
        &root.join("system/SystemStructure.ssd"),
        &root.join("target/fmu"),
        &root.join("data/gait/kinematics_winter_normal_cadence.csv"),
    );
    let mut p = problem(ProblemSpec::of(sc), &setup)?;
    p.early_stop = false;
    let workers = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut systems = (0..workers).map(|_| load_system(&p)).collect::<Result<Vec<_>, _>>()?;
    let mut es = Cmaes::new(unit_start(&p.dims), 0.2, 1, Some(2 * workers));
    let start = Instant::now();
    let xs = es.ask();
    let results = evaluate_all(&p, &mut systems, &xs);
    let wall = start.elapsed().as_secs_f64();
    let ok = results.iter().filter(|r| r.is_ok()).count();
    let startup = *p.startup_seconds.lock().unwrap();
    println!(
        "gait optimize: {} full 7 s episodes in {wall:.1} s on {workers} workers = {:.0} evaluations per hour; \
         FMU instantiation and initialization {:.1} % of the worker time",
        ok,
        ok as f64 / wall * 3600.0,
        100.0 * startup / (wall * workers as f64)
    );
    println!(
        "  {}",
        orchestrator::bench_target(
            "gait optimize",
            ok as f64 / wall * 3600.0,
            20_000.0,
            " seven-second episodes per hour"
        )
    );
    Ok(())
}
