//! `cargo xtask <task>`: the project's build and test tasks (the alias is in .cargo/config.toml).

mod package;
mod tasks;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(about = "Project tasks of the gait co-simulation platform")]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Build and package FMUs into target/fmu/NAME.fmu (default: all)
    Package { names: Vec<String> },
    /// The main job: package the FMUs and run them, writing plots to out/
    Main,
    /// Every test: cargo tests, then the cross-tool tests with fmpy on the packaged FMUs
    Test,
    /// Benchmarks that print numbers (nothing is asserted)
    Bench {
        /// instead, the body against a peer simulator (`opensim`: OpenSim 4.6, installed into
        /// the venv on demand) in one run, as ratios
        #[arg(long)]
        peer: Option<String>,
        /// the peer's model file
        #[arg(long, default_value = "../shared/data/rajagopal2016/Rajagopal2016.osim")]
        model: std::path::PathBuf,
    },
    /// Rewrite params/FMU/default.ssv from the start values of modelDescription/FMU.toml
    DefaultParams,
    /// Run the seed's scenarios and compare their signals' SHA-256 with docs/signal-checksums.txt
    Checksums {
        /// record the current checksums instead of comparing
        #[arg(long)]
        record: bool,
    },
}

fn main() -> anyhow::Result<()> {
    match Cli::parse().task {
        Task::Package { names } => {
            for fmu in package::package(&names)? {
                println!("{}", fmu.display());
            }
            Ok(())
        }
        Task::Main => tasks::main_job(),
        Task::Test => tasks::test_all(),
        Task::Bench { peer: None, .. } => tasks::bench(),
        Task::Bench {
            peer: Some(peer),
            model,
        } => tasks::peer_bench(&peer, &model),
        Task::DefaultParams => tasks::default_params(),
        Task::Checksums { record } => tasks::checksums(record),
    }
}
