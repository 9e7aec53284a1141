//! The seed's sagittal musculoskeletal body as plain Rust (no Simbody): the parts the FMU's
//! Simbody system calls back into for every force.

pub mod curves;
pub mod data;
pub mod spline;
