//! The master side of the gait co-simulation.
//!
//! So far: [`fmu`], a small FMI 2.0 CS importer, and [`ssv`], SSP parameter-set files. The master
//! algorithm, the SSP system, scenarios, results and plots build on them (see the issues).

pub mod fmu;
pub mod ssv;
