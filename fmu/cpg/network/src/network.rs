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
//! The RG layer gets no sensory input in the seed's configuration: its phases are set once, at
//! construction, from the `phase` parameters (left leg + half a period). With `reset.enabled`
//! a leg's phases are reset at its touchdown ([`crate::stance`]).
//!
//! Extensions (all off by default, which is the seed's network): the reflex layer
//! ([`crate::reflex`]) and a gain per half-centre on the final excitation:
//! `excitation = clamp(gain·(w_m·MN + g·R), 0, 1)`. BFSH gets its own output, the knee-flexor
//! group's excitation plus the gated swing knee drive (the same value while that law is off).
//!
//! Co-simulation timing: [`Network::step`] holds the inputs over the step and gives the
//! outputs at its end, so the outputs never depend on inputs set at the same instant (no
//! direct feedthrough; the sensory pathway has a delay of one communication step).

use crate::params::{ParamError, Params};
use crate::reflex::{self, LegDrive, LegSignals};
use crate::rhythm::{self, LimitCycle, PairState};
use crate::speed::{self, SpeedState};
use crate::stance::LegPhase;
use crate::tonic::{self, PosturalSignals};
use crate::{sensors, sigmoid, PerHalf, ANKLE, EXT, FLEX, HIP1, HIP2, KNEE};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Longest input history kept for the reflex delays (communication steps).
const HISTORY: usize = 128;

/// The inputs the reflexes read through a delay.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Sample {
    force: PerHalf,
    fiber_length: PerHalf,
    knee_angle: [f64; 2],
    knee_speed: [f64; 2],
    trunk_pitch: f64,
    trunk_pitch_speed: f64,
    hip_angle: [f64; 2],
    hip_speed: [f64; 2],
    forward_speed: f64,
    com_x: f64,
    ankle_x: [f64; 2],
}

impl Sample {
    fn of(i: &Inputs) -> Sample {
        Sample {
            force: i.force,
            fiber_length: i.fiber_length,
            knee_angle: i.knee_angle,
            knee_speed: i.knee_speed,
            trunk_pitch: i.trunk_pitch,
            trunk_pitch_speed: i.trunk_pitch_speed,
            hip_angle: i.hip_angle,
            hip_speed: i.hip_speed,
            forward_speed: i.forward_speed,
            com_x: i.com_x,
            ankle_x: i.ankle_x,
        }
    }

    /// (1 − w)·self + w·other.
    fn lerp(&self, other: &Sample, w: f64) -> Sample {
        let f = |a: f64, b: f64| a + w * (b - a);
        // indexed, not through nested `flatten`s, which the compiler left as iterator calls
        let half = |a: &PerHalf, b: &PerHalf| -> PerHalf {
            std::array::from_fn(|s| std::array::from_fn(|c| std::array::from_fn(|x| f(a[s][c][x], b[s][c][x]))))
        };
        Sample {
            force: half(&self.force, &other.force),
            fiber_length: half(&self.fiber_length, &other.fiber_length),
            knee_angle: [0, 1].map(|s| f(self.knee_angle[s], other.knee_angle[s])),
            knee_speed: [0, 1].map(|s| f(self.knee_speed[s], other.knee_speed[s])),
            trunk_pitch: f(self.trunk_pitch, other.trunk_pitch),
            trunk_pitch_speed: f(self.trunk_pitch_speed, other.trunk_pitch_speed),
            hip_angle: [0, 1].map(|s| f(self.hip_angle[s], other.hip_angle[s])),
            hip_speed: [0, 1].map(|s| f(self.hip_speed[s], other.hip_speed[s])),
            forward_speed: f(self.forward_speed, other.forward_speed),
            com_x: f(self.com_x, other.com_x),
            ankle_x: [0, 1].map(|s| f(self.ankle_x[s], other.ankle_x[s])),
        }
    }
}

/// Inputs of the network (held constant over a step).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// αMLR (default 1).
    pub mlr_alpha: f64,
    /// θMLR (default 0; 5 freezes).
    pub mlr_theta: f64,
    /// R(t), the descending teaching rhythm (default 0).
    pub mlr_rhythm: f64,
    /// The requested walking speed (m/s) of the speed layer ([`crate::speed`]; default 1.2).
    pub mlr_speed: f64,
    /// Trunk pitch (rad, + = leaning back).
    pub trunk_pitch: f64,
    /// Vertical heel force per side (N).
    pub heel_force: [f64; 2],
    /// Vertical toe force per side (N).
    pub toe_force: [f64; 2],
    /// Fiber velocity of each group's representative muscle (l_opt/s, + = lengthening).
    pub fiber_velocity: PerHalf,
    /// Force over maximum isometric force of each group's representative muscle.
    pub force: PerHalf,
    /// Fiber length (l_opt) of each group's representative muscle.
    pub fiber_length: PerHalf,
    /// Knee flexion (rad) and its rate per side.
    pub knee_angle: [f64; 2],
    pub knee_speed: [f64; 2],
    /// Trunk pitch rate (rad/s, + = tilting back).
    pub trunk_pitch_speed: f64,
    /// Hip flexion (rad) and its rate per side.
    pub hip_angle: [f64; 2],
    pub hip_speed: [f64; 2],
    /// Forward speed of the pelvis (m/s).
    pub forward_speed: f64,
    /// Forward position of the body's centre of mass and of each ankle (m).
    pub com_x: f64,
    pub ankle_x: [f64; 2],
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            mlr_alpha: 1.0,
            mlr_theta: 0.0,
            mlr_rhythm: 0.0,
            mlr_speed: 1.2,
            trunk_pitch: 0.0,
            heel_force: [0.0; 2],
            toe_force: [0.0; 2],
            fiber_velocity: [[[0.0; 2]; 4]; 2],
            force: [[[0.0; 2]; 4]; 2],
            fiber_length: [[[1.0; 2]; 4]; 2],
            knee_angle: [0.0; 2],
            knee_speed: [0.0; 2],
            trunk_pitch_speed: 0.0,
            hip_angle: [0.0; 2],
            hip_speed: [0.0; 2],
            forward_speed: 0.0,
            com_x: 0.0,
            ankle_x: [0.0; 2],
        }
    }
}

impl Inputs {
    fn check(&self) -> Result<(), ParamError> {
        let scalars = [
            self.mlr_alpha,
            self.mlr_theta,
            self.mlr_rhythm,
            self.trunk_pitch,
            self.trunk_pitch_speed,
            self.forward_speed,
            self.com_x,
        ];
        let legs = self.heel_force.iter().chain(&self.toe_force).chain(&self.knee_angle);
        let legs = legs.chain(&self.ankle_x);
        let legs = legs.chain(&self.hip_angle).chain(&self.hip_speed);
        let muscles = [self.fiber_velocity, self.force, self.fiber_length];
        let muscles = muscles.iter().flatten().flatten().flatten();
        let all = scalars.iter().chain(legs).chain(&self.knee_speed).chain(muscles);
        if !all.copied().all(f64::is_finite) {
            return Err(ParamError(format!("network inputs must be finite: {self:?}")));
        }
        speed::check_request(self.mlr_speed)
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
    /// Reflex drive R after the gate.
    pub reflex: PerHalf,
    /// Excitation of BFSH per side: the knee-flexor group's plus the gated swing knee drive
    /// ([`crate::reflex`]); equal to the group's when that law is off.
    pub bfsh_excitation: [f64; 2],
    /// 1 in stance, 0 in swing, per side.
    pub stance: [f64; 2],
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
    /// The RG state each CPG is reset to at a touchdown (`None`: damped RG, no reset).
    reset_to: Option<[PairState; 4]>,
    /// The same half a period later: a touchdown's just after the other leg's (`reset.contra`).
    reset_contra_to: Option<[PairState; 4]>,
    /// Stance/swing per side.
    legs: [LegPhase; 2],
    /// Time since construction (s).
    time: f64,
    /// Last step size (s): the unit of the delay buffer.
    last_step: f64,
    /// Reflex inputs of the latest steps, newest first.
    history: VecDeque<Sample>,
    /// The tonic layer's block b and its stance lock ([`crate::tonic`]).
    block: f64,
    locked: bool,
    /// The speed layer's measured speed and integral ([`crate::speed`]).
    speed: SpeedState,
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
        let reset_at = |shift: f64| {
            cycle.as_ref().map(|cycle| {
                [0, 1, 2, 3].map(|c| {
                    rhythm::state_at_phase(
                        &params.rg,
                        cycle,
                        params.cpg[c].phase + params.stance.reset_phase + shift,
                    )
                })
            })
        };
        let (reset_to, reset_contra_to) = (reset_at(0.0), reset_at(0.5));
        let legs = [0, 1].map(|side| LegPhase::initial(&params.stance, load[side][0] + load[side][1]));
        let mut net = Network {
            params,
            rg,
            load,
            cycle,
            reset_to,
            reset_contra_to,
            legs,
            time: 0.0,
            last_step: 0.0,
            history: VecDeque::from([Sample::of(inputs)]),
            block: tonic::target(&params.reflex, inputs.mlr_theta),
            locked: false,
            speed: SpeedState::new(inputs.mlr_speed, inputs.forward_speed),
            outputs: Outputs::default(),
        };
        net.compute_outputs(inputs);
        Ok(net)
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Replace the parameters from the next step on. Phases, `reset.phase` and `rg.frequency`
    /// act only at construction; the other RG constants change the running cells.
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
        self.history.push_front(Sample::of(inputs));
        self.history.truncate(HISTORY);
        self.last_step = dt;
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
        self.time += dt;
        self.block = tonic::follow(&p.tonic, self.block, tonic::target(&p.reflex, inputs.mlr_theta), dt);
        let was_locked = self.locked;
        self.locked = p.tonic.enabled && tonic::lock(&p.tonic, self.locked, self.block, inputs.forward_speed);
        if was_locked && !self.locked && p.tonic.lead_front {
            // the restart's first swing is the front leg's: it counts as the trailing stance,
            // one that began long ago (as a leg's first phase does, `LegPhase::initial`)
            let front = front_leg(inputs.ankle_x);
            self.legs[front].since = f64::NEG_INFINITY;
            self.legs[1 - front].since = self.time;
        }
        if p.speed.enabled {
            self.speed = self
                .speed
                .step(&p.speed, inputs.mlr_speed, inputs.forward_speed, self.block, dt);
        }
        for side in 0..2 {
            let load = self.load[side][0] + self.load[side][1];
            let other = self.legs[1 - side];
            let touchdown = self.legs[side].update(&p.stance, load, self.time, other.stance, self.locked);
            // a touchdown just after the other leg's (both feet loaded at once) is the second of
            // the pair: half a period on, with `reset.contra`
            let second = p.stance.reset_contra && other.stance && self.time - other.since < p.stance.dwell;
            let to = if second { &self.reset_contra_to } else { &self.reset_to };
            if let (true, true, Some(reset)) = (touchdown, p.stance.reset, to) {
                for (pair, to) in self.rg[side].iter_mut().zip(reset) {
                    pair.v = to.v;
                    pair.q = to.q;
                }
            }
        }
        self.compute_outputs(inputs);
        Ok(())
    }

    /// Stance (true) or swing per side.
    pub fn stance(&self) -> [bool; 2] {
        self.legs.map(|l| l.stance)
    }

    /// The reflex inputs `delay` seconds before the end of the current step, linearly
    /// interpolated between the step samples (the held inputs are already one step old at its
    /// end, so shorter delays give them; the oldest kept when the history is shorter).
    fn delayed(&self, delay: f64) -> Sample {
        let newest = self.history[0];
        if self.last_step <= 0.0 {
            return newest;
        }
        let back = (delay / self.last_step - 1.0).max(0.0);
        let k = back.floor() as usize;
        let last = self.history.len() - 1;
        if k >= last {
            return self.history[last];
        }
        self.history[k].lerp(&self.history[k + 1], back - k as f64)
    }

    /// Reflex drive of both legs (before the gate), with the reflex values `p`.
    fn reflex_drive(&self, p: &reflex::ReflexParams) -> [LegDrive; 2] {
        let mut out = [LegDrive::default(); 2];
        let loads = [0, 1].map(|s| self.load[s][0] + self.load[s][1]);
        let stance = self.stance();
        let at = [0, 1, 2].map(|k| self.delayed(p.delay[k]));
        for side in 0..2 {
            let other = 1 - side;
            let mut force = [[0.0; 2]; 4];
            let mut fiber_length = [[0.0; 2]; 4];
            for c in 0..4 {
                for x in 0..2 {
                    let i = &at[reflex::delay_level(c, x)];
                    force[c][x] = i.force[side][c][x];
                    fiber_length[c][x] = i.fiber_length[side][c][x];
                }
            }
            let signals = LegSignals {
                force,
                fiber_length,
                knee_angle: at[1].knee_angle[side],
                knee_speed: at[1].knee_speed[side],
                lean: -at[0].trunk_pitch,
                lean_rate: -at[0].trunk_pitch_speed,
                hip_angle: at[0].hip_angle[side],
                hip_speed: at[0].hip_speed[side],
                forward_speed: at[0].forward_speed,
                com_offset: at[0].com_x - at[0].ankle_x[other],
                load: loads[side],
                other_load: loads[other],
                stance: stance[side],
                trailing: stance[side]
                    && stance[other]
                    && self.legs[side].since < self.legs[other].since
                    && !self.locked,
                stumble: self.legs[side].stumble,
            };
            out[side] = reflex::leg_drive(p, &signals);
        }
        out
    }

    /// The posture's weight: the block b; with the stance lock on, only once it holds (until
    /// then the reflexes in full make the stopping steps), and at least 1/2 while it holds
    /// (the gait initiation after the block has fallen, [`tonic::lock`]).
    fn posture(&self) -> f64 {
        let t = &self.params.tonic;
        if t.lock_speed <= 0.0 {
            self.block
        } else if self.locked {
            self.block.max(0.5)
        } else {
            0.0
        }
    }

    /// The leg the lock's release makes trailing (the one to swing first by the walk's rules):
    /// the front one with `tonic.lead_front`, else the one whose stance began first.
    fn trailing_at_release(&self, ankle_x: [f64; 2]) -> usize {
        if self.params.tonic.lead_front {
            front_leg(ankle_x)
        } else if self.legs[0].since <= self.legs[1].since {
            0
        } else {
            1
        }
    }

    /// Tonic drive of both legs, after the posture's weight.
    fn tonic_drive(&self) -> [[[f64; 2]; 4]; 2] {
        let p = &self.params;
        let [hip, knee, ankle] = [0, 1, 2].map(|k| self.delayed(p.reflex.delay[k]));
        let b = self.posture();
        // the gait initiation: as the block falls, the centre of mass is led forward
        let tp = tonic::initiation(&p.tonic, self.block);
        [0, 1].map(|side| {
            let signals = PosturalSignals {
                com_offset: ankle.com_x - 0.5 * (ankle.ankle_x[0] + ankle.ankle_x[1]),
                forward_speed: ankle.forward_speed,
                knee_angle: knee.knee_angle[side],
                knee_speed: knee.knee_speed[side],
                lean: -hip.trunk_pitch,
                lean_rate: -hip.trunk_pitch_speed,
            };
            tonic::leg_drive(&tp, &signals).map(|h| h.map(|t| b * t))
        })
    }

    fn compute_outputs(&mut self, inputs: &Inputs) {
        let p = &self.params;
        let s = &p.sensors;
        let w = &p.weights;
        let (mut drive_r, drive_bfsh) = if p.reflex.enabled {
            // with the tonic layer, the reflexes hand over to it as its block rises (over
            // `tonic.tau`, so that the step under way can catch the body) down to the share
            // `tonic.reflex` they keep while blocked; else they are gated at once
            let g = if p.tonic.enabled {
                1.0 - self.posture() * (1.0 - p.tonic.reflex)
            } else {
                reflex::gate(&p.reflex, inputs.mlr_theta)
            };
            // the speed layer moves the reflexes' speed levers towards the requested speed
            let mut reflex = if p.speed.enabled {
                speed::modulate(&p.speed, &p.reflex, &self.speed)
            } else {
                p.reflex
            };
            // the tonic layer's stopping step
            if p.tonic.enabled {
                reflex = tonic::modulate(&p.tonic, &reflex, self.block);
            }
            let legs = self.reflex_drive(&reflex);
            (
                legs.map(|l| l.group.map(|h| h.map(|r| g * r))),
                legs.map(|l| g * l.bfsh),
            )
        } else {
            ([[[0.0; 2]; 4]; 2], [0.0; 2])
        };
        let mut tonic = if p.tonic.enabled {
            Some(self.tonic_drive())
        } else {
            None
        };
        // the gait initiation lowers the support of the leg the release makes trailing
        if p.tonic.enabled && self.locked && p.tonic.go_unload != 0.0 {
            let (lead, f) = (
                self.trailing_at_release(inputs.ankle_x),
                tonic::unload(&p.tonic, self.block),
            );
            for (c, x) in tonic::SUPPORT {
                drive_r[lead][c][x] *= f;
                if let Some(t) = tonic.as_mut() {
                    t[lead][c][x] *= f;
                }
            }
        }
        // with the tonic layer, the share `tonic.rhythm_lag` of θMLR reaches the PF neurons only as
        // the posture's block rises (the rest at once, as in the seed)
        let theta = if p.tonic.enabled {
            inputs.mlr_theta * (1.0 - p.tonic.rhythm_lag * (1.0 - self.block))
        } else {
            inputs.mlr_theta
        };
        let stance = self.stance();
        let o = &mut self.outputs;
        o.reflex = drive_r;
        o.stance = stance.map(|b| if b { 1.0 } else { 0.0 });
        o.fb = sensors::lean_back(s, inputs.trunk_pitch);
        o.ff = sensors::lean_forward(s, inputs.trunk_pitch);
        let (fb, ff) = (o.fb, o.ff);
        let mut sigma_sum = 0.0;
        for (side, reflex) in drive_r.iter().enumerate() {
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
                    let pf = sigmoid(cp.pf_alpha * inputs.mlr_alpha * (v + drive[c][x] - cp.pf_theta - theta));
                    let mn = sigmoid(cp.mn_alpha * (pf + cp.w_ia * ia[c][x] - cp.mn_theta));
                    o.rg[side][c][x] = v;
                    o.pf[side][c][x] = pf;
                    o.mn[side][c][x] = mn;
                    o.ia[side][c][x] = ia[c][x];
                    let own = cp.w_m * mn + reflex[c][x];
                    // the tonic drive is a pathway of its own, not scaled by the walk's group
                    // gains (a group silent in the walk, as the soleus, still holds the posture);
                    // BFSH gets none of it: it would flex the knee the vasti hold
                    let e = p.gain[c][x] * own + tonic.map_or(0.0, |t| t[side][c][x]);
                    o.excitation[side][c][x] = e.clamp(0.0, 1.0);
                    if (c, x) == (KNEE, FLEX) {
                        // BFSH is no gastrocnemius: it takes only the share bfsh_gas of the
                        // group's reflex drive (1·r is r, so the default is the group's wiring)
                        let own = p.gain[c][x] * (cp.w_m * mn + p.reflex.bfsh_gas * reflex[c][x]);
                        o.bfsh_excitation[side] = (own + drive_bfsh[side]).clamp(0.0, 1.0);
                    }
                    sigma_sum += pair.sigma_s[x];
                }
            }
        }
        o.learned_frequency = p.rg.small_signal_frequency(sigma_sum / 16.0);
    }
}

/// The leg whose ankle is further ahead (the right one on a tie).
fn front_leg(ankle_x: [f64; 2]) -> usize {
    if ankle_x[0] >= ankle_x[1] {
        0
    } else {
        1
    }
}
