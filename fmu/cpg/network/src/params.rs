//! The network's parameters: the 46 the seed optimizes ([`CpgParams`] × 4, [`Weights`]) and the
//! fixed constants ([`RgParams`], [`SensorParams`]).
//!
//! `Default` gives the values of `modelDescription/cpg.xml` (a test of the FMU crate checks that
//! they agree, so the XML stays the source of truth).

use crate::reflex::ReflexParams;
use crate::stance::StanceParams;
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

impl Default for RgParams {
    fn default() -> Self {
        RgParams {
            tau_m: 0.35,
            tau_s: 3.5,
            sigma_f: 1.5,
            amplitude: 1.0,
            w_inh: 0.3,
            frequency: 0.9,
            step: 0.001,
            epsilon: 0.0,
        }
    }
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

    pub fn validate(&self) -> Result<(), ParamError> {
        check("rg.tau_m", self.tau_m, self.tau_m > 0.0, "> 0")?;
        check("rg.tau_s", self.tau_s, self.tau_s > 0.0, "> 0")?;
        check("rg.sigma_f", self.sigma_f, self.sigma_f >= 0.0, ">= 0")?;
        check("rg.amplitude", self.amplitude, self.amplitude > 0.0, "> 0")?;
        check("rg.w_inh", self.w_inh, self.w_inh >= 0.0, ">= 0")?;
        check("rg.frequency", self.frequency, self.frequency > 0.0, "> 0")?;
        check(
            "rg.step",
            self.step,
            self.step > 0.0 && self.step <= 0.05,
            "in (0, 0.05] s",
        )?;
        check("rg.epsilon", self.epsilon, self.epsilon >= 0.0, ">= 0")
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

impl CpgParams {
    const DEFAULT: CpgParams = CpgParams {
        pf_alpha: 5.0,
        pf_theta: 0.0,
        mn_alpha: 8.0,
        mn_theta: 0.5,
        w_ia: 0.5,
        w_m: 1.0,
        phase: 0.0,
        ia_theta: 0.1,
    };

    fn validate(&self, cpg: &str) -> Result<(), ParamError> {
        let all = [
            ("pf.alpha", self.pf_alpha),
            ("pf.theta", self.pf_theta),
            ("mn.alpha", self.mn_alpha),
            ("mn.theta", self.mn_theta),
            ("w_ia", self.w_ia),
            ("w_m", self.w_m),
            ("ia.theta", self.ia_theta),
        ];
        // names are formatted only on failure: this runs at every FMU step
        let named = |n: &str, x: f64, ok: bool, rule: &str| {
            check(n, x, ok, rule).map_err(|e| ParamError(format!("{cpg}.{}", e.0)))
        };
        for (n, x) in all {
            named(n, x, true, "finite")?;
        }
        named("w_m", self.w_m, self.w_m >= 0.0, ">= 0")?;
        named("phase", self.phase, (0.0..=1.0).contains(&self.phase), "in [0, 1]")
    }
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

impl Weights {
    pub fn uniform(w: f64) -> Self {
        Weights {
            hip1_fb: w,
            hip1_ff: w,
            hip1_gb: w,
            hip1_gf: w,
            hip2_sh1: w,
            hip2_gb: w,
            hip2_gf: w,
            knee_sh2_flex: w,
            knee_sh2_ext: w,
            ankle_sh2: w,
            ankle_fb: w,
            ankle_ff: w,
            ankle_gb: w,
            ankle_gf: w,
        }
    }

    /// (parameter name, value) of every weight.
    pub fn named(&self) -> [(&'static str, f64); 14] {
        [
            ("hip1.w_fb", self.hip1_fb),
            ("hip1.w_ff", self.hip1_ff),
            ("hip1.w_gb", self.hip1_gb),
            ("hip1.w_gf", self.hip1_gf),
            ("hip2.w_sh1", self.hip2_sh1),
            ("hip2.w_gb", self.hip2_gb),
            ("hip2.w_gf", self.hip2_gf),
            ("knee.w_sh2_flex", self.knee_sh2_flex),
            ("knee.w_sh2_ext", self.knee_sh2_ext),
            ("ankle.w_sh2", self.ankle_sh2),
            ("ankle.w_fb", self.ankle_fb),
            ("ankle.w_ff", self.ankle_ff),
            ("ankle.w_gb", self.ankle_gb),
            ("ankle.w_gf", self.ankle_gf),
        ]
    }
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

impl Default for SensorParams {
    fn default() -> Self {
        SensorParams {
            ia_alpha: 20.0,
            ground_alpha: 10.0,
            ground_theta: 0.2,
            ground_tau: 0.01,
            trunk_alpha: 20.0,
            trunk_theta_back: 0.05,
            trunk_theta_front: -0.15,
            body_weight: 738.8,
        }
    }
}

impl SensorParams {
    fn validate(&self) -> Result<(), ParamError> {
        check("sn.ia.alpha", self.ia_alpha, true, "finite")?;
        check("sn.ground.alpha", self.ground_alpha, true, "finite")?;
        check("sn.ground.theta", self.ground_theta, true, "finite")?;
        check("sn.ground.tau", self.ground_tau, self.ground_tau >= 0.0, ">= 0")?;
        check("sn.trunk.alpha", self.trunk_alpha, true, "finite")?;
        check("sn.trunk.theta_back", self.trunk_theta_back, true, "finite")?;
        check("sn.trunk.theta_front", self.trunk_theta_front, true, "finite")?;
        check("sn.body_weight", self.body_weight, self.body_weight > 0.0, "> 0")
    }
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
}

impl Default for Params {
    fn default() -> Self {
        let mut cpg = [CpgParams::DEFAULT; 4];
        cpg[crate::KNEE].phase = 0.95;
        cpg[crate::ANKLE].phase = 0.05;
        Params {
            rg: RgParams::default(),
            cpg,
            weights: Weights::uniform(0.5),
            sensors: SensorParams::default(),
            reflex: ReflexParams::default(),
            stance: StanceParams::default(),
            gain: [[1.0; 2]; 4],
        }
    }
}

impl Params {
    pub fn validate(&self) -> Result<(), ParamError> {
        self.rg.validate()?;
        for (c, p) in crate::CPGS.iter().zip(&self.cpg) {
            p.validate(c)?;
        }
        for (name, w) in self.weights.named() {
            check(name, w, w >= 0.0, ">= 0")?;
        }
        for (c, gains) in crate::CPGS.iter().zip(&self.gain) {
            for (h, g) in crate::HALVES.iter().zip(gains) {
                check(&format!("gain.{c}.{h}"), *g, *g >= 0.0, ">= 0")?;
            }
        }
        self.reflex.validate()?;
        self.stance.validate()?;
        self.sensors.validate()
    }
}
