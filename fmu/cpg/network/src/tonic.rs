//! Tonic postural layer (`tonic.enabled`): the activity that holds the standing posture while
//! the descending signal θMLR blocks the rhythm, the neurons the seed names as missing from its
//! freeze ("neurons with tonic activity that hold the standing posture").
//!
//! A frozen patient does not go limp: the feet stay planted and the body stands. The layer's
//! drive T is weighted by the block b, which follows 1 − g (g the reflex layer's descending gate,
//! [`crate::reflex::gate`]: b = 1 at θMLR ≥ `reflex.gate_theta`, 0 while walking) through a
//! first-order lag of time constant `tonic.tau`, so that the posture hands back to the rhythm
//! over that time at the restart. It acts on both legs alike, whatever their stance switch says:
//!
//! | group | drive T (before b) |
//! |---|---|
//! | every group | S_T, its tonic level (`tonic.<cpg>.<half>`) |
//! | SOL, TA | ±[u_a]+, u_a = k_a·(d − d_ref) + k_av·v: SOL pulls a centre of mass that is ahead of (or moving ahead of) its reference back over the feet, TA one that is behind it forward (the ankle strategy of quiet standing) |
//! | VAS | [k_k·(φ − φ_ref) + k_kv·φ̇]+: a knee flexing past φ_ref is extended |
//! | GLU, HAM; HFL | [u_h]+; [−u_h]+, u_h = k_h·(λ − λ_ref) + k_hv·λ̇: the trunk held at λ_ref, as the stance reflexes' hip PD does |
//!
//! d = the centre of mass' forward position minus the midpoint of the two ankles (m), v = the
//! pelvis' forward speed, φ = knee flexion and λ = forward trunk lean (rad), each read at the
//! reflex layer's delay for its joint (ankle, knee, hip). BFSH gets none of it: it flexes the
//! knee the vasti hold.
//!
//! With the layer on, the reflex layer's drive is weighted by 1 − b·(1 − k_r) instead of g: the
//! reflexes (stance feedback, swing-leg placement) hand over to the posture over `tonic.tau`,
//! so that the step under way at the freeze can still catch the moving body, down to the share
//! k_r (`tonic.reflex`) they keep while blocked, and take over again at the restart. The CPG's
//! PF neurons see θMLR·(1 − r·(1 − b)): the share r (`tonic.rhythm_lag`) of the block comes as
//! the posture rises, the rest at once (r = 0: as in the seed).
//!
//! With the layer off (the default) the network is the one without it, bit for bit.

use crate::reflex::ReflexParams;
use crate::{ANKLE, EXT, FLEX, HIP1, HIP2, KNEE};
use serde::{Deserialize, Serialize};

/// The tonic postural layer's parameters (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TonicParams {
    pub enabled: bool,
    /// Time constant (s) of the block b following the gate (0: at once).
    pub tau: f64,
    /// Share k_r of the reflex layer's drive kept while the rhythm is blocked.
    pub reflex: f64,
    /// Share r of θMLR that reaches the PF neurons only as the block b rises.
    pub rhythm_lag: f64,
    /// Ankle strategy: k_a (1/m), k_av (s/m) and d_ref (m).
    pub ankle_kp: f64,
    pub ankle_kd: f64,
    pub ankle_ref: f64,
    /// Knee extension: k_k (1/rad), k_kv (s/rad) and φ_ref (rad).
    pub knee_kp: f64,
    pub knee_kd: f64,
    pub knee_ref: f64,
    /// Trunk: k_h (1/rad), k_hv (s/rad) and λ_ref (rad).
    pub hip_kp: f64,
    pub hip_kd: f64,
    pub hip_ref: f64,
    /// Tonic level S_T per `[cpg][half]`.
    pub level: [[f64; 2]; 4],
}

/// What the layer reads of one leg (each at its joint's delay) and of the body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PosturalSignals {
    /// Centre of mass ahead of the ankles' midpoint (m) and the pelvis' forward speed (m/s).
    pub com_offset: f64,
    pub forward_speed: f64,
    /// Knee flexion (rad) and its rate.
    pub knee_angle: f64,
    pub knee_speed: f64,
    /// Forward trunk lean (rad) and its rate.
    pub lean: f64,
    pub lean_rate: f64,
}

/// Drive T of one leg's 8 groups (before the block b).
pub fn leg_drive(p: &TonicParams, s: &PosturalSignals) -> [[f64; 2]; 4] {
    let pos = |x: f64| x.max(0.0);
    let mut t = p.level;
    let ankle = p.ankle_kp * (s.com_offset - p.ankle_ref) + p.ankle_kd * s.forward_speed;
    t[ANKLE][EXT] += pos(ankle);
    t[ANKLE][FLEX] += pos(-ankle);
    t[KNEE][EXT] += pos(p.knee_kp * (s.knee_angle - p.knee_ref) + p.knee_kd * s.knee_speed);
    let trunk = p.hip_kp * (s.lean - p.hip_ref) + p.hip_kd * s.lean_rate;
    t[HIP1][EXT] += pos(trunk);
    t[HIP2][EXT] += pos(trunk);
    t[HIP1][FLEX] += pos(-trunk);
    t
}

/// What the block b follows: 1 − the reflex layer's descending gate at this θMLR.
pub fn target(reflex: &ReflexParams, mlr_theta: f64) -> f64 {
    1.0 - crate::reflex::gate(reflex, mlr_theta)
}

/// The block b after a step of `dt` s from `b` towards `target` (= 1 − the gate).
pub fn follow(p: &TonicParams, b: f64, target: f64, dt: f64) -> f64 {
    crate::lag::first_order(b, target, p.tau, dt)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn upright() -> PosturalSignals {
        PosturalSignals {
            com_offset: 0.0,
            forward_speed: 0.0,
            knee_angle: 0.1,
            knee_speed: 0.0,
            lean: 0.05,
            lean_rate: 0.0,
        }
    }

    fn gains() -> TonicParams {
        TonicParams {
            enabled: true,
            tau: 0.0,
            reflex: 0.0,
            rhythm_lag: 0.0,
            ankle_kp: 2.0,
            ankle_kd: 0.5,
            ankle_ref: 0.02,
            knee_kp: 1.5,
            knee_kd: 0.2,
            knee_ref: 0.1,
            hip_kp: 1.0,
            hip_kd: 0.3,
            hip_ref: 0.05,
            level: [[0.0; 2]; 4],
        }
    }

    #[test]
    fn at_the_reference_posture_only_the_tonic_levels_and_the_ankle_offset_act() {
        let mut p = gains();
        p.level[KNEE][EXT] = 0.1;
        p.level[HIP2][FLEX] = 0.03;
        let t = leg_drive(&p, &upright());
        // the centre of mass 2 cm behind its reference: TA brings it forward
        assert!((t[ANKLE][FLEX] - 2.0 * 0.02).abs() < 1e-12);
        assert_eq!(t[ANKLE][EXT], 0.0);
        assert_eq!(t[KNEE][EXT], 0.1);
        assert_eq!(t[HIP2][FLEX], 0.03);
        assert_eq!(t[HIP1], [0.0; 2]);
        assert_eq!([t[KNEE][FLEX], t[HIP2][EXT]], [0.0; 2]);
    }

    #[test]
    fn a_centre_of_mass_ahead_of_its_reference_or_moving_ahead_is_pulled_back_by_the_soleus() {
        let p = gains();
        let mut s = upright();
        s.com_offset = 0.05;
        let t = leg_drive(&p, &s);
        assert!((t[ANKLE][EXT] - 2.0 * 0.03).abs() < 1e-12);
        assert_eq!(t[ANKLE][FLEX], 0.0);
        s.forward_speed = 0.2;
        assert!((leg_drive(&p, &s)[ANKLE][EXT] - (2.0 * 0.03 + 0.5 * 0.2)).abs() < 1e-12);
        // moving back fast enough, TA takes over
        s.forward_speed = -0.4;
        let t = leg_drive(&p, &s);
        assert_eq!(t[ANKLE][EXT], 0.0);
        assert!((t[ANKLE][FLEX] - (0.2 - 0.06)).abs() < 1e-12);
    }

    #[test]
    fn a_flexing_knee_is_extended_and_a_leaning_trunk_righted() {
        let p = gains();
        let mut s = upright();
        s.knee_angle = 0.3;
        s.knee_speed = 0.5;
        assert!((leg_drive(&p, &s)[KNEE][EXT] - (1.5 * 0.2 + 0.2 * 0.5)).abs() < 1e-12);
        s.knee_angle = 0.0;
        s.knee_speed = 0.0;
        assert_eq!(leg_drive(&p, &s)[KNEE][EXT], 0.0, "a straight knee is left alone");
        let mut s = upright();
        s.lean = 0.15;
        let t = leg_drive(&p, &s);
        assert!((t[HIP1][EXT] - 0.1).abs() < 1e-12);
        assert_eq!(t[HIP1][EXT], t[HIP2][EXT]);
        assert_eq!(t[HIP1][FLEX], 0.0);
        s.lean = 0.0;
        s.lean_rate = -0.5;
        let t = leg_drive(&p, &s);
        assert!((t[HIP1][FLEX] - (0.05 + 0.15)).abs() < 1e-12);
        assert_eq!([t[HIP1][EXT], t[HIP2][EXT]], [0.0; 2]);
    }

    #[test]
    fn the_block_follows_the_gate_at_once_or_with_its_time_constant() {
        let mut p = gains();
        assert_eq!(follow(&p, 0.0, 1.0, 0.001), 1.0);
        p.tau = 0.2;
        let mut b = 1.0;
        for _ in 0..200 {
            b = follow(&p, b, 0.0, 0.001);
        }
        assert!((b - (-1.0f64).exp()).abs() < 1e-9, "{b}");
        // two half steps are one step
        let (one, two) = (
            follow(&p, 0.3, 1.0, 0.002),
            follow(&p, follow(&p, 0.3, 1.0, 0.001), 1.0, 0.001),
        );
        assert!((one - two).abs() < 1e-15);
    }
}
