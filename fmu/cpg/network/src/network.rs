//! The eight CPGs and their connections.
//!
//! PF and MN of half-centre X (all weights ≥ 0, the sign is written):
//! ```text
//! PF_X = σ( α_PF·αMLR·(V_X + Σ W·s − θ_PF − θMLR) )
//! MN_X = σ( α_MN·(PF_X + W_ia·Ia_X − θ_MN) ),   excitation = clamp(w_m·MN_X, 0, 1)
//! ```
//! Sensory and inter-CPG inputs Σ W·s, per side (SH1 = Ia of hip1 flex, SH2 = Ia of hip2 flex):
//! | into | inputs |
//! |---|---|
//! | hip1 flex | + w_fb·FB + w_gf·GF |
//! | hip1 ext | + w_ff·FF + w_gb·GB |
//! | hip2 flex | + w_sh1·SH1 + w_gf·GF |
//! | hip2 ext | + w_gb·GB |
//! | knee flex | + w_sh2_flex·SH2 |
//! | knee ext | − w_sh2_ext·SH2 |
//! | ankle flex | + w_sh2·SH2 + w_fb·FB + w_gb·GB |
//! | ankle ext | + w_ff·FF + w_gf·GF |
//!
//! The RG layer gets no sensory input (as in the seed): its phases are set once, at
//! construction, from the `phase` parameters (left leg + half a period).
//!
//! Co-simulation timing: [`Network::step`] holds the inputs over the step and gives the
//! outputs at its end, so the outputs never depend on inputs set at the same instant (no
//! direct feedthrough; the sensory pathway has a delay of one communication step).

use crate::params::{ParamError, Params};
use crate::rhythm::{self, LimitCycle, PairState};
use crate::{sensors, sigmoid, PerHalf, ANKLE, EXT, FLEX, HIP1, HIP2, KNEE};
use serde::{Deserialize, Serialize};

/// Inputs of the network (held constant over a step).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// αMLR (default 1).
    pub mlr_alpha: f64,
    /// θMLR (default 0; 5 freezes).
    pub mlr_theta: f64,
    /// R(t), the descending teaching rhythm (default 0).
    pub mlr_rhythm: f64,
    /// Trunk pitch (rad, + = leaning back).
    pub trunk_pitch: f64,
    /// Vertical heel force per side (N).
    pub heel_force: [f64; 2],
    /// Vertical toe force per side (N).
    pub toe_force: [f64; 2],
    /// Fiber velocity of each group's representative muscle (l_opt/s, + = lengthening).
    pub fiber_velocity: PerHalf,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            mlr_alpha: 1.0,
            mlr_theta: 0.0,
            mlr_rhythm: 0.0,
            trunk_pitch: 0.0,
            heel_force: [0.0; 2],
            toe_force: [0.0; 2],
            fiber_velocity: [[[0.0; 2]; 4]; 2],
        }
    }
}

impl Inputs {
    fn check(&self) -> Result<(), ParamError> {
        let scalars = [self.mlr_alpha, self.mlr_theta, self.mlr_rhythm, self.trunk_pitch];
        let forces = self.heel_force.iter().chain(&self.toe_force);
        let velocities = self.fiber_velocity.iter().flatten().flatten();
        if scalars.iter().chain(forces).chain(velocities).all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(ParamError(format!("network inputs must be finite: {self:?}")))
        }
    }
}

/// Every signal of the network after a step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub excitation: PerHalf,
    /// RG membrane potential V.
    pub rg: PerHalf,
    pub pf: PerHalf,
    pub mn: PerHalf,
    pub ia: PerHalf,
    pub gb: [f64; 2],
    pub gf: [f64; 2],
    pub fb: f64,
    pub ff: f64,
    /// Small-signal frequency of the current σs, mean over the 16 cells (Hz).
    pub learned_frequency: f64,
}

/// The network: parameters, state (RG pairs, filtered ground loads) and the latest outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Network {
    params: Params,
    /// `[side][cpg]`.
    rg: [[PairState; 4]; 2],
    /// Filtered normalized loads `[side][heel, toe]`.
    load: [[f64; 2]; 2],
    /// `None` when the RG parameters give a damped (non-oscillating) cell.
    cycle: Option<LimitCycle>,
    outputs: Outputs,
}

impl Network {
    /// Build the network at its initial phases, with outputs for `inputs`.
    pub fn new(params: Params, inputs: &Inputs) -> Result<Self, ParamError> {
        params.validate()?;
        inputs.check()?;
        let sigma_s = params.rg.sigma_s();
        let cycle = rhythm::limit_cycle(&params.rg, sigma_s);
        let mut rg = [[PairState::new([0.0; 2], [0.0; 2], sigma_s); 4]; 2];
        for (side, cpgs) in rg.iter_mut().enumerate() {
            for (c, pair) in cpgs.iter_mut().enumerate() {
                *pair = match &cycle {
                    Some(cycle) => rhythm::state_at_phase(&params.rg, cycle, params.cpg[c].phase + 0.5 * side as f64),
                    // damped cell: a small antiphase kick, the same for every CPG
                    None => PairState::new([0.1, -0.1], [0.0; 2], sigma_s),
                };
            }
        }
        let s = &params.sensors;
        let load = [0, 1].map(|side| {
            [
                sensors::load(s, inputs.heel_force[side]),
                sensors::load(s, inputs.toe_force[side]),
            ]
        });
        let mut net = Network {
            params,
            rg,
            load,
            cycle,
            outputs: Outputs::default(),
        };
        net.compute_outputs(inputs);
        Ok(net)
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Replace the parameters from the next step on. Phases and `rg.frequency` act only at
    /// construction; the other RG constants change the running cells.
    pub fn set_params(&mut self, params: Params) -> Result<(), ParamError> {
        params.validate()?;
        self.params = params;
        Ok(())
    }

    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// The limit cycle the phases were set on (`None`: damped RG).
    pub fn limit_cycle(&self) -> Option<&LimitCycle> {
        self.cycle.as_ref()
    }

    /// RG state of one CPG.
    pub fn rg_state(&self, side: usize, cpg: usize) -> &PairState {
        &self.rg[side][cpg]
    }

    /// Advance by `dt` (> 0) with `inputs` held; sub-steps of at most `rg.step`.
    pub fn step(&mut self, inputs: &Inputs, dt: f64) -> Result<(), ParamError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ParamError(format!("step size {dt} must be finite and > 0")));
        }
        inputs.check()?;
        let p = &self.params;
        let n = (dt / p.rg.step - 1e-9).ceil().max(1.0);
        let h = dt / n;
        let s = &p.sensors;
        let target = [0, 1].map(|side| {
            [
                sensors::load(s, inputs.heel_force[side]),
                sensors::load(s, inputs.toe_force[side]),
            ]
        });
        for _ in 0..n as usize {
            for pairs in self.rg.iter_mut() {
                for pair in pairs.iter_mut() {
                    *pair = rhythm::rk4_step(&p.rg, pair, inputs.mlr_rhythm, h);
                }
            }
            for (load, target) in self.load.iter_mut().zip(&target) {
                for (l, t) in load.iter_mut().zip(target) {
                    *l = sensors::low_pass(s, *l, *t, h);
                }
            }
        }
        self.compute_outputs(inputs);
        Ok(())
    }

    fn compute_outputs(&mut self, inputs: &Inputs) {
        let p = &self.params;
        let s = &p.sensors;
        let w = &p.weights;
        let o = &mut self.outputs;
        o.fb = sensors::lean_back(s, inputs.trunk_pitch);
        o.ff = sensors::lean_forward(s, inputs.trunk_pitch);
        let (fb, ff) = (o.fb, o.ff);
        let mut sigma_sum = 0.0;
        for side in 0..2 {
            let gb = sensors::ground(s, self.load[side][0]);
            let gf = sensors::ground(s, self.load[side][1]);
            o.gb[side] = gb;
            o.gf[side] = gf;
            let mut ia = [[0.0; 2]; 4];
            for (c, ia_c) in ia.iter_mut().enumerate() {
                for (x, i) in ia_c.iter_mut().enumerate() {
                    *i = sensors::ia(s, p.cpg[c].ia_theta, inputs.fiber_velocity[side][c][x]);
                }
            }
            let (sh1, sh2) = (ia[HIP1][FLEX], ia[HIP2][FLEX]);
            let mut drive = [[0.0; 2]; 4];
            drive[HIP1][FLEX] = w.hip1_fb * fb + w.hip1_gf * gf;
            drive[HIP1][EXT] = w.hip1_ff * ff + w.hip1_gb * gb;
            drive[HIP2][FLEX] = w.hip2_sh1 * sh1 + w.hip2_gf * gf;
            drive[HIP2][EXT] = w.hip2_gb * gb;
            drive[KNEE][FLEX] = w.knee_sh2_flex * sh2;
            drive[KNEE][EXT] = -w.knee_sh2_ext * sh2;
            drive[ANKLE][FLEX] = w.ankle_sh2 * sh2 + w.ankle_fb * fb + w.ankle_gb * gb;
            drive[ANKLE][EXT] = w.ankle_ff * ff + w.ankle_gf * gf;
            for c in 0..4 {
                let cp = &p.cpg[c];
                let pair = &self.rg[side][c];
                for x in 0..2 {
                    let v = pair.v[x];
                    let pf =
                        sigmoid(cp.pf_alpha * inputs.mlr_alpha * (v + drive[c][x] - cp.pf_theta - inputs.mlr_theta));
                    let mn = sigmoid(cp.mn_alpha * (pf + cp.w_ia * ia[c][x] - cp.mn_theta));
                    o.rg[side][c][x] = v;
                    o.pf[side][c][x] = pf;
                    o.mn[side][c][x] = mn;
                    o.ia[side][c][x] = ia[c][x];
                    o.excitation[side][c][x] = (cp.w_m * mn).clamp(0.0, 1.0);
                    sigma_sum += pair.sigma_s[x];
                }
            }
        }
        o.learned_frequency = p.rg.small_signal_frequency(sigma_sum / 16.0);
    }
}
