//! Benchmark: wall time per simulated second of the coupled gait system (cpg.fmu + body.fmu,
//! Gauss–Seidel, 1 ms), and the share in each FMU and in the master itself (everything outside
//! the FMI calls: link bookkeeping, schedules). Prints numbers only.
//! `cargo run --release -p orchestrator --example bench_coupled` (after `cargo xtask package`).

use orchestrator::master::{InitialInputs, Master, MasterConfig};
use orchestrator::scenario::Scheme;
use orchestrator::ssd::SystemStructure;
use orchestrator::system::System;
use std::path::Path;
use std::time::Instant;

fn main() -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let ssd = SystemStructure::read(&root.join("system/SystemStructure.ssd"))?;
    let system = System::load(&ssd, &root.join("target/fmu"))?;
    let seconds = 3.0;
    let config = MasterConfig {
        start: 0.0,
        step: 1e-3,
        stop: None,
        scheme: Scheme::GaussSeidel,
        initial_inputs: InitialInputs::FromOutputs,
    };
    let mut m = Master::new(system, &[], &[], config).map_err(|e| e.to_string())?;
    let start = Instant::now();
    for _ in 0..(seconds / 1e-3) as usize {
        m.step().map_err(|e| e.to_string())?;
    }
    let wall = start.elapsed().as_secs_f64();
    let names: Vec<String> = m.system.components.iter().map(|c| c.name.clone()).collect();
    let fmu: Vec<f64> = m.fmu_seconds().to_vec();
    let master = wall - fmu.iter().sum::<f64>();
    println!(
        "coupled system: {:.3} s wall per simulated second ({:.2}× real time)",
        wall / seconds,
        seconds / wall
    );
    for (n, t) in names.iter().zip(&fmu) {
        println!("  {n}.fmu (set inputs, DoStep, get outputs): {:.1} %", 100.0 * t / wall);
    }
    println!("  master itself: {:.2} %", 100.0 * master / wall);
    println!(
        "  {}",
        orchestrator::bench_target("coupled loop", seconds / wall, 35.0, "× real time")
    );
    Ok(())
}
