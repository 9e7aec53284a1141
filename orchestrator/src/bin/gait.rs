//! `gait`: run the seed's experiments on the co-simulation and pack the system for other tools.

use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use orchestrator::master::InitialInputs;
use orchestrator::run::{run, RunOptions};
use orchestrator::scenario::{Scenario, Scheme};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "gait",
    about = "Neuromechanical gait co-simulation (cpg.fmu + body.fmu, FMI 2.0)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum SchemeArg {
    GaussSeidel,
    Jacobi,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (a name from scenarios/ or a .toml file) into an output folder
    Run {
        scenario: String,
        /// output folder (default out/<scenario>)
        #[arg(long)]
        out: Option<PathBuf>,
        /// replace an existing output folder
        #[arg(long)]
        force: bool,
        /// the system structure
        #[arg(long, default_value = "system/SystemStructure.ssd")]
        system: PathBuf,
        /// where the FMUs are
        #[arg(long, default_value = "target/fmu")]
        fmu_dir: PathBuf,
        /// override the scenario's coupling scheme
        #[arg(long, value_enum)]
        scheme: Option<SchemeArg>,
        /// start connected inputs at 0 (as fmpy's simulate_ssp) instead of the initial outputs
        #[arg(long)]
        zero_initial_inputs: bool,
        /// no progress bar
        #[arg(long)]
        quiet: bool,
        /// no plots
        #[arg(long)]
        no_plots: bool,
        /// human reference kinematics for the similarity score
        #[arg(long, default_value = "data/gait/kinematics_winter_normal_cadence.csv")]
        reference: PathBuf,
    },
    /// Plot two runs against each other (e.g. normal against freezing)
    Compare {
        a: PathBuf,
        b: PathBuf,
        #[arg(long, default_value = "out/normal_vs_freezing.png")]
        out: PathBuf,
    },
    /// Redraw the plots of a run folder
    Plot { folder: PathBuf },
    /// Pack the system and its FMUs into an .ssp that fmpy.ssp.simulate_ssp runs
    Pack {
        #[arg(long, default_value = "target/gait.ssp")]
        out: PathBuf,
        #[arg(long, default_value = "system/SystemStructure.ssd")]
        system: PathBuf,
        #[arg(long, default_value = "target/fmu")]
        fmu_dir: PathBuf,
    },
}

fn scenario_path(s: &str) -> PathBuf {
    let p = Path::new(s);
    if p.extension().is_some() || p.components().count() > 1 {
        p.to_path_buf()
    } else {
        Path::new("scenarios").join(format!("{s}.toml"))
    }
}

/// The freezing windows a run folder's summary records.
fn read_windows(folder: &Path) -> Result<Vec<(f64, f64)>, String> {
    let text = std::fs::read_to_string(folder.join("summary.json"))
        .map_err(|e| format!("{}: no summary.json ({e}): not a run folder", folder.display()))?;
    let summary: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("summary.json: {e}"))?;
    Ok(serde_json::from_value(summary["freeze_windows"].clone()).unwrap_or_default())
}

fn main() -> ExitCode {
    match real_main() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gait: {e}");
            ExitCode::FAILURE
        }
    }
}

fn real_main() -> Result<(), String> {
    match Cli::parse().command {
        Command::Run {
            scenario,
            out,
            force,
            system,
            fmu_dir,
            scheme,
            zero_initial_inputs,
            quiet,
            no_plots,
            reference,
        } => {
            let sc = Scenario::read(&scenario_path(&scenario))?;
            let out = out.unwrap_or_else(|| Path::new("out").join(&sc.name));
            let opts = RunOptions {
                system,
                fmu_dir,
                out: out.clone(),
                force,
                scheme: scheme.map(|s| match s {
                    SchemeArg::GaussSeidel => Scheme::GaussSeidel,
                    SchemeArg::Jacobi => Scheme::Jacobi,
                }),
                initial_inputs: if zero_initial_inputs {
                    InitialInputs::Zero
                } else {
                    InitialInputs::FromOutputs
                },
                reference,
            };
            let bar = if quiet {
                ProgressBar::hidden()
            } else {
                ProgressBar::new(sc.steps() as u64)
            };
            bar.set_style(
                ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} steps, {elapsed} elapsed, ETA {eta}")
                    .expect("valid template")
                    .progress_chars("=> "),
            );
            bar.set_message(format!("{} ({} s)", sc.name, sc.duration));
            let summary = run(&sc, &opts, |k, _| {
                if k % 50 == 0 {
                    bar.set_position(k)
                }
            })?;
            bar.finish_and_clear();
            let rtf = (summary.simulated_until - summary.start) / summary.wall_seconds;
            match &summary.error {
                None => println!(
                    "{}: {} s simulated in {:.1} s ({rtf:.2}× real time) → {}",
                    sc.name,
                    summary.duration,
                    summary.wall_seconds,
                    out.display()
                ),
                Some(e) => {
                    return Err(format!(
                        "{} failed {e}; results up to t = {} are in {}",
                        sc.name,
                        summary.simulated_until,
                        out.display()
                    ))
                }
            }
            if let Some(m) = &summary.metrics {
                println!(
                    "  score {:.3} (S_kin {:.3}), speed {:.3} m/s, heel strikes {} right / {} left, harness {:.0} % of body weight, {}",
                    m.score.total,
                    m.similarity,
                    m.mean_forward_speed,
                    m.heel_strikes_right,
                    m.heel_strikes_left,
                    100.0 * m.mean_harness_share_of_body_weight,
                    if m.fell { format!("fell at {:.2} s", m.time_survived) } else { "no fall".into() }
                );
            }
            if !no_plots {
                for p in orchestrator::plots::plot_run(&out, Path::new("."), &summary.freeze_windows)? {
                    println!("  {}", p.display());
                }
            }
            Ok(())
        }
        Command::Compare { a, b, out } => {
            let windows = read_windows(&b)?;
            println!("{}", orchestrator::plots::compare(&a, &b, &out, &windows)?.display());
            Ok(())
        }
        Command::Plot { folder } => {
            let text = std::fs::read_to_string(folder.join("summary.json"))
                .map_err(|e| format!("{}: no summary.json ({e}): not a run folder", folder.display()))?;
            let summary: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("summary.json: {e}"))?;
            let windows: Vec<(f64, f64)> =
                serde_json::from_value(summary["freeze_windows"].clone()).unwrap_or_default();
            for p in orchestrator::plots::plot_run(&folder, Path::new("."), &windows)? {
                println!("{}", p.display());
            }
            Ok(())
        }
        Command::Pack { out, system, fmu_dir } => {
            orchestrator::ssp::pack(&system, &fmu_dir, &out)?;
            println!("{}", out.display());
            Ok(())
        }
    }
}
