//! The seed's sagittal musculoskeletal body as plain Rust (no Simbody): the parts the FMU's
//! Simbody system calls back into for every force.

pub mod body;
/// The start values of the body FMU's parameters, from its contract (`modelDescription/body.toml`).
pub mod contract {
    include!(concat!(env!("OUT_DIR"), "/contract.rs"));
}
pub mod contact;
pub mod curves;
pub mod data;
pub mod kinematics;
pub mod metabolics;
pub mod muscle;
pub mod path;
pub mod path_fit;
pub mod spline;
pub mod wrap;
