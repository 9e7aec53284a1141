//! The spinal controller of Shachykov, Shuliak & Hénaff (IJCNN 2019) as plain Rust.
//!
//! Eight CPGs, {hip1, hip2, knee, ankle} × {right, left}, each with a flexor and an extensor
//! half-centre and four layers:
//! - **RG** ([`rhythm`]): a Rowat–Selverston cell per half-centre, mutual inhibition, optional
//!   Hebbian frequency learning from the descending rhythm `mlr.rhythm`;
//! - **PF**: sigmoid neurons with the brain-stem signals αMLR (gain) and θMLR (threshold);
//! - **MN**: sigmoid motoneurons with the own Ia afferent, times the muscle gain `w_m`;
//! - **SN** ([`sensors`]): Ia stretch-velocity neurons, heel/toe load (GB/GF) and trunk pitch
//!   (FB/FF).
//!
//! Extensions, each behind a switch and off by default (the seed's network): a Geyer–Herr
//! reflex layer ([`reflex`]), a stance/swing switch with phase reset at touchdown ([`stance`]),
//! a gain per half-centre on the excitation, a tonic postural layer that holds the standing
//! posture while θMLR blocks the rhythm ([`tonic`]), and descending speed control that walks at
//! the requested speed `mlr.speed` ([`speed`]).
//!
//! Equations, connections and defaults: `shared/design/cpg.md`, restated in the docs of each
//! module. Use [`Network::new`] and [`Network::step`]; no FMI involved.

mod lag;
pub mod network;
pub mod params;
pub mod reflex;
pub mod rhythm;
pub mod sensors;
mod sigmoid;
pub mod speed;
pub mod stance;
pub mod tonic;

pub use network::{Inputs, Network, Outputs};
pub use params::{CpgParams, ParamError, Parameter, Params, RgParams, SensorParams, Weights, PARAMETERS};
pub use reflex::ReflexParams;
pub use sigmoid::sigmoid;
pub use speed::SpeedParams;
pub use stance::StanceParams;
pub use tonic::TonicParams;

/// Right (0) and left (1).
pub const SIDES: [&str; 2] = ["r", "l"];
/// The four CPG types, in the order of every per-CPG array.
pub const CPGS: [&str; 4] = ["hip1", "hip2", "knee", "ankle"];
/// Flexor (0) and extensor (1) half-centres.
pub const HALVES: [&str; 2] = ["flex", "ext"];

pub const RIGHT: usize = 0;
pub const LEFT: usize = 1;
pub const HIP1: usize = 0;
pub const HIP2: usize = 1;
pub const KNEE: usize = 2;
pub const ANKLE: usize = 3;
pub const FLEX: usize = 0;
pub const EXT: usize = 1;

/// A value per side, CPG and half-centre: `[side][cpg][half]`.
pub type PerHalf = [[[f64; 2]; 4]; 2];
