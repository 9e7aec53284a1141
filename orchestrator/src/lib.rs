//! The master side of the gait co-simulation: FMI 2.0 import ([`fmu`]), the SSP system
//! ([`ssd`], [`system`]), parameter sets ([`ssv`]), scenarios ([`scenario`]), the master
//! algorithm ([`master`]) and runs with their results ([`run`]).

pub mod cmaes;
pub mod episode;
pub mod events;
pub mod files;
pub mod fmu;
pub mod fmu_cache;
pub mod install;
pub mod json_float;
pub mod master;
pub mod metrics;
pub mod motion;
pub mod optimize;
pub mod plots;
pub mod robustness;
pub mod run;
pub mod scenario;
pub mod scores;
pub mod signal_writer;
pub mod signals;
pub mod ssd;
pub mod ssp;
pub mod ssv;
pub mod system;
pub mod values;
pub mod workers;

/// A benchmark's line for one of the project's speed targets: the measured value against it.
pub fn bench_target(what: &str, measured: f64, at_least: f64, unit: &str) -> String {
    let verdict = if measured >= at_least { "met" } else { "missed" };
    format!("target for {what}: at least {at_least}{unit}; measured {measured:.1}{unit}: {verdict}")
}
