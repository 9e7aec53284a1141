//! Reflex layer: muscle reflexes onto the motoneurons in the spirit of Geyer & Herr 2010
//! ("A muscle-reflex model that encodes principles of legged mechanics produces human walking
//! dynamics and muscle activities", IEEE TNSRE 18(3)), switched by `reflex.enabled`.
//!
//! Geyer & Herr's seven muscles map onto the CPG groups: HFL = hip1 flex, GLU = hip1 ext,
//! HAM = hip2 ext, GAS = knee flex, VAS = knee ext, TA = ankle flex, SOL = ankle ext (rectus
//! femoris, hip2 flex, gets no reflex). F = normalized force F/Fmax and L = normalized fiber
//! length of the group's representative muscle, both delayed by the group's joint delay
//! (`reflex.delay.hip`, `.knee`, `.ankle`; GAS and SOL, TA use the ankle one). [x]+ = max(x, 0).
//!
//! | phase | group | drive R |
//! |---|---|---|
//! | stance | SOL | G_sol·F_SOL |
//! | stance | GAS | G_gas·F_GAS |
//! | stance | VAS | G_vas·F_VAS − k_knee·[φ_off − φ]+ (only while extending) − k_contra·load_other (trailing leg in double support) |
//! | stance | TA | G_ta·[L_TA − l_ta]+ − G_sol_ta·F_SOL |
//! | stance | GLU, HAM | [k_p·(λ − λ_ref) + k_d·λ̇]+ · load; GLU − Δs when trailing in double support |
//! | stance | HFL | [−k_p·(λ − λ_ref) − k_d·λ̇]+ · load; + Δs when trailing in double support |
//! | swing | HFL | G_hfl·[L_HFL − l_hfl]+ − G_ham_hfl·[L_HAM − l_ham]+ + k_lean·(λ − λ_ref) |
//! | swing | GLU | G_glu·F_GLU |
//! | swing | HAM | G_ham·F_HAM |
//! | swing | TA | G_ta·[L_TA − (l_ta + Δl_ta)]+ |
//! | swing | VAS | (1 − (1 − s_vas)·fade)·S0: s_vas of the prestimulation below until the BFSH row's fade releases the knee |
//! | swing | HFL, GLU | ±u: [u]+ onto HFL, [−u]+ onto GLU, u = k_sp·(α* − α) − k_sd·α̇ |
//! | swing | BFSH only | [k_kp·(φ* − φ) − k_kd·φ̇]+ · clamp((α* − α)/δ, 0, 1) |
//! | swing, stumbling | BFSH only, TA | + k_st |
//!
//! The last row is the swing-leg placement of Song & Geyer 2015 ("A neural circuitry that
//! emphasizes spinal feedback generates diverse behaviours of human locomotion", J Physiol
//! 593(16)), in SIMBICON's form (Yin et al. 2007): a PD on the thigh's angle to the vertical
//! α = hip flexion − forward trunk lean towards α* = α₀ + c_v·v + c_d·d (v the pelvis' forward
//! speed, d how far the centre of mass is ahead of the other, stance, ankle), so a faster body,
//! or one further ahead of its support, steps further ahead: SIMBICON's balance feedback, and
//! Song & Geyer's α_tgt = α₀ + C_d·d + C_v·v. Off at the default k_sp = k_sd = 0 (Geyer & Herr
//! 2010 has none); c_d = 0 by default.
//!
//! The BFSH row holds the swing knee flexed while the thigh swings forward and fades out over
//! the last δ of thigh angle before the placement target, so the knee extends for the heel
//! strike: the knee-flexion module of Song & Geyer 2015
//! (their BFSH acts in swing), in SIMBICON's PD form with the release of Yin et al.'s swing
//! state change. It drives the short head of biceps femoris alone (output
//! `<s>.knee.bfsh.excitation`), because the knee-flexor group's gastrocnemii also plantarflex
//! the ankle and would lower the toe it should lift. Off at the default k_kp = k_kd = 0, where
//! BFSH gets exactly its group's excitation (the seed's wiring).
//!
//! BFSH also gets only the share b (`reflex.bfsh_gas`) of its group's reflex drive R: the
//! stance force feedback of the gastrocnemii and the prestimulation. Song & Geyer 2015 model
//! BFSH as a muscle of its own, with no share in GAS's force feedback; at b = 1 (the default)
//! it gets the group's, and the stance GAS feedback flexes the knee through BFSH too.
//!
//! The stumbling row is the elevating strategy of the stumbling corrective reaction (Forssberg
//! 1979, "Stumbling corrective reaction: a phase-dependent compensatory reaction during
//! locomotion", J Neurophysiol 42(4); in humans Eng, Winter & Patla 1994, "Strategies for
//! recovery from a trip in early and late swing during human walking", Exp Brain Res 102): while
//! a swing leg's foot is loaded before `stance.swing_min` ([`crate::stance`]), its knee flexes
//! (BFSH) and its ankle dorsiflexes (TA) to lift the foot clear. Off at the default k_st = 0.
//!
//! Every group also gets a constant prestimulation S0 (`prestim.<cpg>.<half>`; Geyer & Herr:
//! 0.09 for VAS, 0.05 for HAM, GLU and HFL, 0.01 for the others), which seeds the positive
//! force feedback at touchdown.
//!
//! λ = forward trunk lean (−`trunk.pitch`), λ̇ its rate, φ = knee flexion, load = the leg's
//! filtered vertical ground force over body weight (clamped to [0, 1]). "Trailing" is the leg
//! whose stance began first while both legs are loaded. Simplifications against Geyer & Herr:
//! the swing lean term is continuous (not sampled at take-off) and stance/swing comes from
//! the load switch of [`crate::stance`].
//!
//! The drive is added linearly to the motoneuron output (excitation = clamp(gain·(w_m·MN +
//! g·R), 0, 1)): Geyer & Herr's stimulations are linear, and the CPG drive keeps its sigmoid.
//! g = clamp(1 − θMLR/`reflex.gate_theta`, 0, 1) is the descending gate: the brain-stem signal
//! that silences the CPG (θMLR = 5) silences the reflexes too.

use crate::params::{check, ParamError};
use crate::{ANKLE, EXT, FLEX, HIP1, HIP2, KNEE};
use serde::{Deserialize, Serialize};

/// Gains, offsets and delays of the reflex layer (defaults: Geyer & Herr 2010, Table I).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReflexParams {
    pub enabled: bool,
    /// θMLR at which the reflexes are fully gated off.
    pub gate_theta: f64,
    /// Neural delays (s) of the hip, knee and ankle reflexes.
    pub delay: [f64; 3],
    pub sol_force: f64,
    pub gas_force: f64,
    pub vas_force: f64,
    pub ta_length: f64,
    pub ta_offset: f64,
    pub sol_ta: f64,
    /// Knee-hyperextension inhibition of VAS (1/rad) and the knee flexion below which it acts.
    pub vas_knee: f64,
    pub vas_knee_offset: f64,
    /// VAS inhibition by the other leg's load in double support (trailing leg).
    pub vas_contra: f64,
    /// Trunk-lean PD onto the stance hip: gains and reference forward lean (rad).
    pub trunk_kp: f64,
    pub trunk_kd: f64,
    pub trunk_ref: f64,
    /// Swing initiation Δs of the trailing leg in double support.
    pub swing_init: f64,
    pub hfl_length: f64,
    pub hfl_offset: f64,
    pub ham_hfl: f64,
    pub ham_offset: f64,
    pub hfl_lean: f64,
    pub glu_force: f64,
    pub ham_force: f64,
    /// Swing-leg placement: PD gains (1/rad, s/rad), target thigh angle α₀ (rad) and its
    /// gain on the forward speed c_v (rad per m/s).
    pub swing_kp: f64,
    pub swing_kd: f64,
    pub swing_angle: f64,
    pub swing_speed_gain: f64,
    /// Swing-leg placement: gain c_d on the centre of mass' lead over the stance ankle (rad/m).
    pub swing_offset_gain: f64,
    /// Swing knee flexion onto BFSH: PD gains (1/rad, s/rad), target knee flexion φ* (rad) and
    /// the thigh angle δ (rad) before the placement target over which it fades out.
    pub swing_knee_kp: f64,
    pub swing_knee_kd: f64,
    pub swing_knee_angle: f64,
    pub swing_knee_release: f64,
    /// Elevating response k_st of a stumbling swing leg onto BFSH and TA.
    pub stumble_flexion: f64,
    /// Share b of the knee-flexor group's reflex drive (GAS force feedback, prestimulation) that
    /// BFSH also gets: 1 is the group's wiring, 0 a BFSH with its own reflexes only.
    pub bfsh_gas: f64,
    /// Added to TA's length offset l_ta in swing: Δl_ta.
    pub ta_swing_shift: f64,
    /// Share s_vas of VAS's prestimulation left in swing.
    pub vas_swing: f64,
    /// Prestimulation S0 per `[cpg][half]`.
    pub prestim: [[f64; 2]; 4],
}

impl ReflexParams {
    /// The rule the contract's bounds cannot say: a delay fits the delay line.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (joint, d) in ["hip", "knee", "ankle"].iter().zip(self.delay) {
            check(
                &format!("reflex.delay.{joint}"),
                d,
                (0.0..=MAX_DELAY).contains(&d),
                "in [0, 0.1] s",
            )?;
        }
        Ok(())
    }
}

/// The (CPG, half-centre) groups whose representative muscle's force the reflexes read:
/// GLU, HAM, GAS, VAS, SOL. The FMU has a `force` input for exactly these.
pub const FORCE_FEEDBACK: [(usize, usize); 5] = [(HIP1, EXT), (HIP2, EXT), (KNEE, FLEX), (KNEE, EXT), (ANKLE, EXT)];
/// The groups whose fiber length the reflexes read: HFL, HAM, TA.
pub const LENGTH_FEEDBACK: [(usize, usize); 3] = [(HIP1, FLEX), (HIP2, EXT), (ANKLE, FLEX)];

/// Longest neural delay (s).
pub const MAX_DELAY: f64 = 0.1;

/// What the reflexes of one leg read (already delayed where the table says so).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegSignals {
    /// F/Fmax of each group's representative muscle, each at its group's delay.
    pub force: [[f64; 2]; 4],
    /// Fiber length (l_opt) of each group's representative muscle, at its group's delay.
    pub fiber_length: [[f64; 2]; 4],
    /// Knee flexion (rad) and its rate, at the knee delay.
    pub knee_angle: f64,
    pub knee_speed: f64,
    /// Forward trunk lean (rad) and its rate, at the hip delay.
    pub lean: f64,
    pub lean_rate: f64,
    /// Hip flexion (rad) and its rate, and the pelvis' forward speed (m/s), at the hip delay.
    pub hip_angle: f64,
    pub hip_speed: f64,
    pub forward_speed: f64,
    /// How far the centre of mass is ahead of the other leg's ankle (m), at the hip delay.
    pub com_offset: f64,
    /// This leg's and the other leg's load (F/BW, filtered).
    pub load: f64,
    pub other_load: f64,
    pub stance: bool,
    /// In double support and the leg whose stance began first.
    pub trailing: bool,
    /// In swing and loaded before it may touch down ([`crate::stance::LegPhase::stumble`]).
    pub stumble: bool,
}

/// Reflex drive of one leg (before the gate): R of its 8 groups, and the extra drive of BFSH.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LegDrive {
    pub group: [[f64; 2]; 4],
    /// Added to the knee-flexor group's excitation for BFSH alone.
    pub bfsh: f64,
}

/// Reflex drive R of one leg's 8 groups and BFSH (before the gate).
pub fn leg_drive(p: &ReflexParams, s: &LegSignals) -> LegDrive {
    let pos = |x: f64| x.max(0.0);
    let f = &s.force;
    let l = &s.fiber_length;
    let mut r = p.prestim;
    let mut bfsh = 0.0;
    let lean_error = s.lean - p.trunk_ref;
    if s.stance {
        let load = s.load.clamp(0.0, 1.0);
        let pd = p.trunk_kp * lean_error + p.trunk_kd * s.lean_rate;
        r[ANKLE][EXT] += p.sol_force * f[ANKLE][EXT];
        r[KNEE][FLEX] += p.gas_force * f[KNEE][FLEX];
        let extending = s.knee_speed < 0.0;
        let hyperextension = if extending {
            p.vas_knee * pos(p.vas_knee_offset - s.knee_angle)
        } else {
            0.0
        };
        r[KNEE][EXT] += p.vas_force * f[KNEE][EXT] - hyperextension;
        r[ANKLE][FLEX] += p.ta_length * pos(l[ANKLE][FLEX] - p.ta_offset) - p.sol_ta * f[ANKLE][EXT];
        r[HIP1][EXT] += pos(pd) * load;
        r[HIP2][EXT] += pos(pd) * load;
        r[HIP1][FLEX] += pos(-pd) * load;
        if s.trailing {
            r[KNEE][EXT] -= p.vas_contra * s.other_load.clamp(0.0, 1.0);
            r[HIP1][FLEX] += p.swing_init;
            r[HIP1][EXT] -= p.swing_init;
        }
    } else {
        r[HIP1][FLEX] += p.hfl_length * pos(l[HIP1][FLEX] - p.hfl_offset)
            - p.ham_hfl * pos(l[HIP2][EXT] - p.ham_offset)
            + p.hfl_lean * lean_error;
        r[HIP1][EXT] += p.glu_force * f[HIP1][EXT];
        r[HIP2][EXT] += p.ham_force * f[HIP2][EXT];
        r[ANKLE][FLEX] += p.ta_length * pos(l[ANKLE][FLEX] - (p.ta_offset + p.ta_swing_shift));
        // thigh angle to the vertical: hip flexion (thigh to pelvis) minus the forward lean
        let alpha = s.hip_angle - s.lean;
        let alpha_rate = s.hip_speed - s.lean_rate;
        let target = p.swing_angle + p.swing_speed_gain * s.forward_speed + p.swing_offset_gain * s.com_offset;
        let u = p.swing_kp * (target - alpha) - p.swing_kd * alpha_rate;
        r[HIP1][FLEX] += pos(u);
        r[HIP1][EXT] += pos(-u);
        let fade = ((target - alpha) / p.swing_knee_release).clamp(0.0, 1.0);
        // the vasti come back as the knee is released for the heel strike (1·S0 at s_vas = 1)
        r[KNEE][EXT] *= 1.0 - (1.0 - p.vas_swing) * fade;
        bfsh = fade * pos(p.swing_knee_kp * (p.swing_knee_angle - s.knee_angle) - p.swing_knee_kd * s.knee_speed);
        if s.stumble {
            bfsh += p.stumble_flexion;
            r[ANKLE][FLEX] += p.stumble_flexion;
        }
    }
    LegDrive { group: r, bfsh }
}

/// The descending gate g ∈ [0, 1] from θMLR.
pub fn gate(p: &ReflexParams, mlr_theta: f64) -> f64 {
    (1.0 - mlr_theta / p.gate_theta).clamp(0.0, 1.0)
}

/// Which delay (0 hip, 1 knee, 2 ankle) a half-centre's signals use: the joint its group
/// acts on, GAS (knee flex) as an ankle muscle like Geyer & Herr's.
pub fn delay_level(cpg: usize, half: usize) -> usize {
    match (cpg, half) {
        (HIP1 | HIP2, _) => 0,
        (KNEE, EXT) => 1,
        _ => 2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Geyer & Herr's gains without the prestimulation, so that each law shows alone.
    fn gh() -> ReflexParams {
        ReflexParams {
            prestim: [[0.0; 2]; 4],
            ..ReflexParams::default()
        }
    }

    fn quiet(stance: bool) -> LegSignals {
        LegSignals {
            force: [[0.0; 2]; 4],
            fiber_length: [[1.0; 2]; 4],
            knee_angle: 0.5,
            knee_speed: 0.0,
            lean: 0.105,
            lean_rate: 0.0,
            hip_angle: 0.0,
            hip_speed: 0.0,
            forward_speed: 1.0,
            com_offset: 0.0,
            load: 1.0,
            other_load: 0.0,
            stance,
            trailing: false,
            stumble: false,
        }
    }

    #[test]
    fn a_stumbling_swing_leg_flexes_its_knee_and_dorsiflexes() {
        let p = ReflexParams {
            stumble_flexion: 0.4,
            ..gh()
        };
        let mut s = quiet(false);
        let clear = leg_drive(&p, &s);
        s.stumble = true;
        let caught = leg_drive(&p, &s);
        assert!((caught.bfsh - clear.bfsh - 0.4).abs() < 1e-12);
        assert!((caught.group[ANKLE][FLEX] - clear.group[ANKLE][FLEX] - 0.4).abs() < 1e-12);
        let mut others = caught.group;
        others[ANKLE][FLEX] = clear.group[ANKLE][FLEX];
        assert_eq!(others, clear.group, "only TA and BFSH answer");
        // off by default
        assert_eq!(leg_drive(&gh(), &s), leg_drive(&gh(), &quiet(false)));
    }

    #[test]
    fn stance_force_feedback_and_swing_length_feedback() {
        let p = gh();
        let mut s = quiet(true);
        s.force[ANKLE][EXT] = 0.5;
        let r = leg_drive(&p, &s).group;
        assert_eq!(r[ANKLE][EXT], 1.2 * 0.5);
        // SOL inhibits TA in stance; TA stretched 0.29 past its offset
        assert!((r[ANKLE][FLEX] - (1.1 * 0.29 - 0.3 * 0.5)).abs() < 1e-12);
        // upright at the reference lean: no hip PD
        assert_eq!(r[HIP1][EXT], 0.0);
        // leaning forward more than the reference: GLU and HAM pull the trunk back
        s.lean = 0.2;
        let r = leg_drive(&p, &s).group;
        assert!((r[HIP1][EXT] - 1.91 * 0.095).abs() < 1e-12);
        assert_eq!(r[HIP1][EXT], r[HIP2][EXT]);
        assert_eq!(r[HIP1][FLEX], 0.0);
        // swing: no SOL, HFL from its stretch minus the HAM stretch
        let mut s = quiet(false);
        s.force[ANKLE][EXT] = 0.5;
        s.fiber_length[HIP2][EXT] = 0.9;
        let r = leg_drive(&p, &s).group;
        assert_eq!(r[ANKLE][EXT], 0.0);
        assert!((r[HIP1][FLEX] - (0.35 * 0.4 - 4.0 * 0.05)).abs() < 1e-12);
    }

    #[test]
    fn the_swing_shift_moves_only_the_swing_legs_tibialis_offset() {
        let p = ReflexParams {
            ta_swing_shift: 0.1,
            ..gh()
        };
        // TA 0.29 past its offset 0.71: 0.19 past it in swing with the shift
        let swing = leg_drive(&p, &quiet(false)).group;
        assert!((swing[ANKLE][FLEX] - 1.1 * 0.19).abs() < 1e-12);
        let mut others = swing;
        others[ANKLE][FLEX] = leg_drive(&gh(), &quiet(false)).group[ANKLE][FLEX];
        assert_eq!(others, leg_drive(&gh(), &quiet(false)).group);
        assert_eq!(leg_drive(&p, &quiet(true)), leg_drive(&gh(), &quiet(true)));
        // shifted past the stretch: silent
        let far = ReflexParams {
            ta_swing_shift: 0.3,
            ..gh()
        };
        assert_eq!(leg_drive(&far, &quiet(false)).group[ANKLE][FLEX], 0.0);
    }

    #[test]
    fn the_vasti_keep_only_their_swing_share_of_the_prestimulation_in_swing() {
        let p = ReflexParams {
            vas_swing: 0.25,
            ..ReflexParams::default()
        };
        let mut stance = quiet(true);
        stance.knee_speed = 1.0;
        // stance: S0 + G_vas·F (not extending: no hyperextension term), whatever the share
        stance.force[KNEE][EXT] = 0.2;
        let r = leg_drive(&p, &stance).group[KNEE][EXT];
        assert!((r - (0.09 + 1.15 * 0.2)).abs() < 1e-12, "{r}");
        assert_eq!(leg_drive(&p, &stance), leg_drive(&ReflexParams::default(), &stance));
        // early swing (the thigh far behind its placement target): a quarter of S0; the other
        // groups as before
        let swing = leg_drive(&p, &quiet(false)).group;
        assert!((swing[KNEE][EXT] - 0.25 * 0.09).abs() < 1e-12);
        let mut others = swing;
        others[KNEE][EXT] = 0.09;
        assert_eq!(others, leg_drive(&ReflexParams::default(), &quiet(false)).group);
        // halfway into the release (0.05 of its 0.1 rad before the target 0.45): 5/8 of S0;
        // at the target the whole of it, for the heel strike
        let mut late = quiet(false);
        late.hip_angle = 0.4 + late.lean;
        assert!((leg_drive(&p, &late).group[KNEE][EXT] - 0.625 * 0.09).abs() < 1e-12);
        late.hip_angle = 0.45 + late.lean;
        assert!((leg_drive(&p, &late).group[KNEE][EXT] - 0.09).abs() < 1e-12);
    }

    #[test]
    fn swing_placement_drives_the_thigh_towards_a_speed_dependent_angle() {
        let p = ReflexParams {
            swing_kp: 2.0,
            swing_kd: 0.5,
            ..gh()
        };
        let off = leg_drive(&gh(), &quiet(false)).group;
        let mut s = quiet(false);
        // trunk leaning forward 0.105 rad: a thigh 0.1 rad forward of the vertical is flexed
        // 0.205 rad at the hip, behind its target (0.35 + 0.1·1 m/s): the hip flexors pull it
        s.hip_angle = 0.1 + s.lean;
        let r = leg_drive(&p, &s).group;
        assert!((r[HIP1][FLEX] - off[HIP1][FLEX] - 2.0 * 0.35).abs() < 1e-12);
        assert_eq!(r[HIP1][EXT], off[HIP1][EXT]);
        // past it and still swinging forward: the glutei brake
        s.hip_angle = 0.6 + s.lean;
        s.hip_speed = 1.0;
        let r = leg_drive(&p, &s).group;
        assert!((r[HIP1][EXT] - off[HIP1][EXT] - (2.0 * 0.15 + 0.5)).abs() < 1e-12);
    }

    #[test]
    fn a_body_further_ahead_of_its_stance_ankle_steps_further() {
        let p = ReflexParams {
            swing_kp: 2.0,
            swing_offset_gain: 0.5,
            ..gh()
        };
        let mut s = quiet(false);
        s.hip_angle = 0.1 + s.lean;
        let level = leg_drive(&p, &s).group[HIP1][FLEX];
        // 0.2 m ahead: the target moves 0.1 rad forward, the hip flexors pull 2·0.1 harder
        s.com_offset = 0.2;
        let ahead = leg_drive(&p, &s).group[HIP1][FLEX];
        assert!((ahead - level - 2.0 * 0.5 * 0.2).abs() < 1e-12);
        // off by default
        let off = ReflexParams { swing_kp: 2.0, ..gh() };
        assert_eq!(leg_drive(&off, &s).group, {
            s.com_offset = 0.0;
            leg_drive(&off, &s).group
        });
    }

    #[test]
    fn swing_knee_flexion_drives_bfsh_until_the_thigh_nears_its_target() {
        let p = ReflexParams {
            swing_knee_kp: 2.0,
            swing_knee_kd: 0.5,
            ..gh()
        };
        // off by default, and never in stance
        assert_eq!(leg_drive(&gh(), &quiet(false)).bfsh, 0.0);
        assert_eq!(leg_drive(&p, &quiet(true)).bfsh, 0.0);
        // early swing: thigh 0.1 rad forward (target 0.45, release 0.1 before), knee at 0.5 rad
        // flexing at 1 rad/s: 2·(1 − 0.5) − 0.5·1
        let mut s = quiet(false);
        s.hip_angle = 0.1 + s.lean;
        s.knee_speed = 1.0;
        let d = leg_drive(&p, &s);
        assert!((d.bfsh - 0.5).abs() < 1e-12);
        // the group drives are those without the knee law
        assert_eq!(d.group, leg_drive(&gh(), &s).group);
        // flexing fast past the target: no negative drive
        s.knee_speed = 3.0;
        assert_eq!(leg_drive(&p, &s).bfsh, 0.0);
        // thigh within the release angle of its target: fading out, then off
        s.knee_speed = 0.0;
        s.hip_angle = 0.42 + s.lean;
        assert!((leg_drive(&p, &s).bfsh - 0.3 * 2.0 * 0.5).abs() < 1e-12);
        s.hip_angle = 0.46 + s.lean;
        assert_eq!(leg_drive(&p, &s).bfsh, 0.0);
    }

    #[test]
    fn knee_hyperextension_inhibits_vasti_only_while_extending() {
        let p = gh();
        let mut s = quiet(true);
        s.force[KNEE][EXT] = 0.4;
        s.knee_angle = 0.07;
        s.knee_speed = 0.5; // flexing
        assert!((leg_drive(&p, &s).group[KNEE][EXT] - 1.15 * 0.4).abs() < 1e-12);
        s.knee_speed = -0.5;
        assert!((leg_drive(&p, &s).group[KNEE][EXT] - (1.15 * 0.4 - 2.0 * 0.1)).abs() < 1e-12);
    }

    #[test]
    fn a_parameter_is_refused_by_name_outside_the_contracts_bounds_and_signed_ones_may_be_negative() {
        let mut p = crate::Params::default();
        p.reflex.swing_offset_gain = f64::NAN;
        let e = p.validate().unwrap_err().0;
        assert!(
            e.contains("reflex.swing_offset_gain = NaN") && e.contains("[-5, 5]"),
            "{e}"
        );
        p.reflex.swing_offset_gain = -1.0;
        assert!(p.validate().is_ok());
        p.reflex.gas_force = -0.1;
        assert!(p.validate().unwrap_err().0.contains("reflex.gas_force"));
    }

    #[test]
    fn the_gate_closes_with_the_freezing_signal() {
        let p = gh();
        assert_eq!(gate(&p, 0.0), 1.0);
        assert_eq!(gate(&p, 0.5), 0.5);
        assert_eq!(gate(&p, 5.0), 0.0);
    }
}
