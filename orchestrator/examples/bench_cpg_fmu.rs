//! Benchmark: cost of one 1 ms DoStep of cpg.fmu through the Rust importer, alone and with the
//! master's per-step traffic (27 inputs set, 16 excitations read). Prints numbers only.
//! Usage: cargo run --release -p orchestrator --example bench_cpg_fmu -- target/fmu/cpg.fmu

use orchestrator::fmu::Fmu;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: bench_cpg_fmu <cpg.fmu>")?;
    let fmu = Fmu::load(std::path::Path::new(&path))?;
    let md = fmu.description();
    let by_causality = |c: fmi2_model_description::Causality, suffix: &str| -> Vec<u32> {
        md.variables()
            .iter()
            .filter(|v| v.causality == c && v.name.ends_with(suffix))
            .map(|v| v.value_reference)
            .collect()
    };
    let inputs = by_causality(fmi2_model_description::Causality::Input, "");
    let excitations = by_causality(fmi2_model_description::Causality::Output, ".excitation");
    let steps = 100_000;
    for (label, traffic) in [
        ("DoStep only", false),
        ("DoStep + set 27 inputs + get 16 excitations", true),
    ] {
        let mut best = f64::INFINITY;
        for _ in 0..3 {
            let mut i = fmu.instantiate("bench")?;
            i.setup_experiment(0.0, None)?;
            i.enter_initialization_mode()?;
            i.exit_initialization_mode()?;
            let mut vals = vec![0.0; inputs.len()];
            let mut out = vec![0.0; excitations.len()];
            let start = Instant::now();
            for k in 0..steps {
                let t = k as f64 * 1e-3;
                if traffic {
                    for (j, v) in vals.iter_mut().enumerate() {
                        *v = 0.1 * ((t + j as f64) * 3.0).sin().abs();
                    }
                    vals[0] = 1.0; // mlr.alpha
                    i.set_real(&inputs, &vals)?;
                }
                i.do_step(t, 1e-3)?;
                if traffic {
                    i.get_real(&excitations, &mut out)?;
                }
            }
            best = best.min(start.elapsed().as_secs_f64() / steps as f64);
        }
        println!(
            "cpg.fmu via Rust importer, {label}: {:.2} µs per 1 ms step (best of 3 × {steps} steps)",
            best * 1e6
        );
    }
    Ok(())
}
