//! The network's parameters: the 46 the seed optimizes ([`CpgParams`] × 4, [`Weights`]) and the
//! fixed constants ([`RgParams`], [`SensorParams`]).
//!
//! Every parameter's start value, bounds and unit are the contract's (`modelDescription/cpg.toml`):
//! `build.rs` generates [`PARAMETERS`], `Default` and `Params::get`/`set` from it.

use crate::reflex::ReflexParams;
use crate::speed::SpeedParams;
use crate::stance::StanceParams;
use crate::tonic::TonicParams;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// An invalid parameter value; the message names it.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError(pub String);

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ParamError {}

pub(crate) fn check(name: &str, x: f64, ok: bool, rule: &str) -> Result<(), ParamError> {
    if x.is_finite() && ok {
        Ok(())
    } else {
        Err(ParamError(format!("{name} = {x}: must be {rule}")))
    }
}

/// Rhythm generator (Rowat–Selverston cells), shared by all 16 half-centres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RgParams {
    /// τm, membrane time constant (s).
    pub tau_m: f64,
    /// τs, slow-current time constant (s).
    pub tau_s: f64,
    /// σf, fast-current gain.
    pub sigma_f: f64,
    /// Af, amplitude scale.
    pub amplitude: f64,
    /// Mutual inhibition between the flexor and extensor cell of one CPG.
    pub w_inh: f64,
    /// Nominal frequency (Hz): sets σs by the small-signal closed form.
    pub frequency: f64,
    /// Internal RK4 step (s).
    pub step: f64,
    /// ε, Hebbian learning rate and gain of the rhythm input (0 = off).
    pub epsilon: f64,
}

impl RgParams {
    /// σs giving [`RgParams::frequency`]: σs = τm·τs·(2πf)² + σf − 1.
    pub fn sigma_s(&self) -> f64 {
        self.tau_m * self.tau_s * (TAU * self.frequency).powi(2) + self.sigma_f - 1.0
    }

    /// Small-signal frequency (Hz) of a cell with slow gain σs: √((1+σs−σf)/(τm·τs)) / 2π.
    pub fn small_signal_frequency(&self, sigma_s: f64) -> f64 {
        ((1.0 + sigma_s - self.sigma_f).max(0.0) / (self.tau_m * self.tau_s)).sqrt() / TAU
    }

    /// Whether a cell with this σs oscillates on its own: above the Hopf line
    /// σf > 1 + τm/τs and σs above σs* = σf·tanh(z)/z − 1, z = arccosh(√σf).
    pub fn self_oscillating(&self, sigma_s: f64) -> bool {
        if self.sigma_f <= 1.0 + self.tau_m / self.tau_s {
            return false;
        }
        let z = self.sigma_f.sqrt().acosh();
        sigma_s > self.sigma_f * z.tanh() / z - 1.0
    }
}

/// Per CPG type (hip1, hip2, knee, ankle), the same for both legs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CpgParams {
    pub pf_alpha: f64,
    pub pf_theta: f64,
    pub mn_alpha: f64,
    pub mn_theta: f64,
    /// Weight of the own Ia neuron onto the MN.
    pub w_ia: f64,
    /// MN → muscle gain.
    pub w_m: f64,
    /// Initial RG phase of the right-leg CPG, fraction of a period (left: + 0.5).
    pub phase: f64,
    /// Ia threshold on the stretch velocity (l_opt/s).
    pub ia_theta: f64,
}

/// The 14 inter-CPG and sensory connection weights (all ≥ 0; the sign is in the network).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Weights {
    pub hip1_fb: f64,
    pub hip1_ff: f64,
    pub hip1_gb: f64,
    pub hip1_gf: f64,
    pub hip2_sh1: f64,
    pub hip2_gb: f64,
    pub hip2_gf: f64,
    pub knee_sh2_flex: f64,
    pub knee_sh2_ext: f64,
    pub ankle_sh2: f64,
    pub ankle_fb: f64,
    pub ankle_ff: f64,
    pub ankle_gb: f64,
    pub ankle_gf: f64,
}

/// Sensory neurons.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SensorParams {
    /// Ia slope on the stretch velocity (s per l_opt).
    pub ia_alpha: f64,
    /// GB/GF slope and threshold on force / body weight.
    pub ground_alpha: f64,
    pub ground_theta: f64,
    /// Low-pass time constant on the ground forces (s; 0 = none).
    pub ground_tau: f64,
    /// FB/FF slope (1/rad) and thresholds (rad).
    pub trunk_alpha: f64,
    pub trunk_theta_back: f64,
    pub trunk_theta_front: f64,
    /// Body weight (N) normalizing the ground forces.
    pub body_weight: f64,
}

/// Everything the network needs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub rg: RgParams,
    /// Indexed by [`crate::HIP1`] .. [`crate::ANKLE`].
    pub cpg: [CpgParams; 4],
    pub weights: Weights,
    pub sensors: SensorParams,
    /// Extension: the reflex layer (off by default).
    pub reflex: ReflexParams,
    /// Extension: the stance/swing switch and phase reset (reset off by default).
    pub stance: StanceParams,
    /// Extension: gain `[cpg][half]` on the final excitation (1 by default).
    pub gain: [[f64; 2]; 4],
    /// Extension: the tonic postural layer (off by default).
    pub tonic: TonicParams,
    /// Extension: descending speed control (off by default).
    pub speed: SpeedParams,
}

/// A parameter of the network as the contract declares it: its FMI name, start value, bounds
/// and unit; a switch is 0 or 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameter {
    pub name: &'static str,
    pub start: f64,
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
    pub flag: bool,
}

include!(concat!(env!("OUT_DIR"), "/parameters.rs"));

impl Params {
    /// Every value finite and within the contract's bounds, and the rules the bounds cannot say.
    /// It runs at every FMU step: names are formatted only on failure.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (i, p) in PARAMETERS.iter().enumerate() {
            let x = self.get(i);
            if !(x.is_finite() && x >= p.min && x <= p.max) {
                let unit = if p.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", p.unit)
                };
                return Err(ParamError(format!(
                    "{} = {x}: must be in [{}, {}]{unit}",
                    p.name, p.min, p.max
                )));
            }
        }
        self.reflex.validate()?;
        self.stance.validate()
    }
}
