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
//! the posture rises, the rest at once (r = 0: as in the seed). T is added to the excitation
//! after the walk's group gains (`gain.*`), as a pathway of its own: a group the walk keeps
//! silent still holds the posture.
//!
//! Momentum stops no body by posture alone: at 1.1–1.3 m/s ½v² is more than vaulting over a
//! stiff leg costs. Two rules let the step under way at the command stop it, as a human stops
//! by placing the last step ahead of the centre of mass' capture point (Hof, Gazendam &
//! Sinke 2005, "The condition for dynamic stability", J Biomech 38, and the stopping steps of
//! Jian, Winter et al. 1993, "Trajectory of the body COG and COP during initiation and
//! termination of gait", Gait Posture 1):
//! - the stopping steps: the swing-leg placement's speed gain c_v of the reflex layer rises by
//!   b·c_s (`tonic.stop_gain`), so that a faster body steps further ahead; the stance reflexes'
//!   trunk-lean reference moves back by b·λ_s (`tonic.stop_lean`), so that the stance hips
//!   brake, and the push-off (SOL and GAS force feedback) falls to 1 − b·k_p of itself
//!   (`tonic.stop_push`), as in the last steps of a stop (Jian et al. 1993);
//! - the stance lock: once the block is up (b ≥ 1/2) and the body slower than v_l
//!   (`tonic.lock_speed`), both legs count as standing: no stance leg lifts off, a swing leg
//!   loses its swing reflexes and comes down beside the other, and none counts as trailing (no
//!   swing initiation), so that both feet stay planted; it lets go as the block falls below 1/2
//!   at the restart. With the lock on, the posture (T and the reflexes' handover down to k_r)
//!   comes only once the lock holds: until then the reflexes in full make the stopping steps.
//!
//! Gait initiation from the stand is the anticipatory postural adjustment of Crenna & Frigo 1991
//! ("A motor programme for the initiation of forward-oriented movements in humans", J Physiol
//! 437) and Jian et al. 1993: the soleus falls silent and tibialis anterior pulls the body
//! forward over the feet before the first swing. As the block falls at the restart, the ankle
//! strategy's reference moves ahead by (1 − b)·d_go (`tonic.go_lead`), and with v_go > 0
//! (`tonic.go_speed`) the lock, and with it the posture at a weight of at least 1/2, holds until
//! the body moves forward faster than v_go; then the walk's reflexes take the first step. With
//! u = `tonic.go_unload`, meanwhile the support (VAS, SOL, GLU, HAM; reflexes and posture alike)
//! of the leg the release makes trailing falls to 1 − u·(1 − b). From quiet standing both legs
//! carry the body alike, and without it both pushed off at once (a hop) when the walk's reflexes
//! came back; with it one leg carries the body and the other steps (which one, and why, in
//! `docs/standing-freeze.md`). `go_*` act only as the block falls: a frozen stand (b = 1) is the
//! same whatever they are.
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
    /// The stopping step: c_s (rad per m/s), added to the swing-leg placement's speed gain as
    /// b·c_s, so that the step under way at the command lands further ahead of a moving body.
    pub stop_gain: f64,
    /// The stopping steps' braking: the trunk-lean reference of the stance reflexes moved back
    /// by b·λ_s (rad), and the push-off (SOL and GAS force feedback) scaled by 1 − b·k_p.
    pub stop_lean: f64,
    pub stop_push: f64,
    /// The stance lock: v_l (m/s, 0 = off). Once the block is up (b ≥ 1/2) and the body slower
    /// than v_l, both legs count as standing and none as trailing, until the block falls below 1/2.
    pub lock_speed: f64,
    /// At the lock's release the front leg (the ankle further ahead) takes the first swing:
    /// it counts as the trailing stance leg. Else the leg whose stance began first does.
    pub lead_front: bool,
    /// Gait initiation: the ankle strategy's reference moves ahead by (1 − b)·d_go (m) as the
    /// block falls, and a lock holds past the block's fall until the body is faster than v_go
    /// (m/s; 0 = the lock lets go with the block).
    pub go_lead: f64,
    pub go_speed: f64,
    /// Gait initiation: while the lock holds and the block falls, the support (VAS, SOL, GLU,
    /// HAM: reflexes and posture) of the leg the release makes trailing is scaled by
    /// 1 − u·(1 − b), u this value (0 = off): the two legs of a quiet stance no longer push alike.
    pub go_unload: f64,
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

/// The reflex values while the block is `b`: the stopping steps (module docs).
pub fn modulate(p: &TonicParams, reflex: &ReflexParams, b: f64) -> ReflexParams {
    let push = 1.0 - b * p.stop_push;
    ReflexParams {
        swing_speed_gain: reflex.swing_speed_gain + b * p.stop_gain,
        trunk_ref: reflex.trunk_ref - b * p.stop_lean,
        sol_force: reflex.sol_force * push,
        gas_force: reflex.gas_force * push,
        ..*reflex
    }
}

/// Whether the stance lock holds after a step: it latches on once the block is up and the body
/// slower than `lock_speed`, and lets go when the block falls below 1/2 and the body is faster
/// than `go_speed`.
pub fn lock(p: &TonicParams, locked: bool, b: f64, forward_speed: f64) -> bool {
    if p.lock_speed <= 0.0 {
        return false;
    }
    if b >= 0.5 {
        locked || forward_speed < p.lock_speed
    } else {
        locked && p.go_speed > 0.0 && forward_speed <= p.go_speed
    }
}

/// The layer's values during the gait initiation at block `b`: the ankle strategy's reference
/// moved ahead by (1 − b)·`go_lead`.
pub fn initiation(p: &TonicParams, b: f64) -> TonicParams {
    TonicParams {
        ankle_ref: p.ankle_ref + (1.0 - b) * p.go_lead,
        ..*p
    }
}

/// The groups that carry a leg's weight: the vasti, soleus, glutei and hamstrings
/// (`[cpg][half]`); the gastrocnemii, which also flex the knee, are left to lift it.
pub const SUPPORT: [(usize, usize); 4] = [(KNEE, EXT), (ANKLE, EXT), (HIP1, EXT), (HIP2, EXT)];

/// The factor on the [`SUPPORT`] of the leg the release makes trailing while the lock holds at block `b`:
/// 1 − `go_unload`·(1 − b), so 1 while standing frozen (b = 1) and down to 1 − `go_unload` as the
/// block falls at the start.
pub fn unload(p: &TonicParams, b: f64) -> f64 {
    1.0 - p.go_unload * (1.0 - b)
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
            stop_gain: 0.0,
            stop_lean: 0.0,
            stop_push: 0.0,
            lock_speed: 0.0,
            lead_front: false,
            go_lead: 0.0,
            go_speed: 0.0,
            go_unload: 0.0,
        }
    }

    #[test]
    fn the_stopping_steps_place_further_ahead_lean_back_and_push_less_with_the_block() {
        let p = TonicParams {
            stop_gain: 0.2,
            stop_lean: 0.1,
            stop_push: 0.8,
            ..gains()
        };
        let r = ReflexParams::default();
        assert_eq!(modulate(&p, &r, 0.0), r);
        let m = modulate(&p, &r, 0.5);
        assert!((m.swing_speed_gain - (r.swing_speed_gain + 0.1)).abs() < 1e-15);
        assert!((m.trunk_ref - (r.trunk_ref - 0.05)).abs() < 1e-15);
        assert!((m.sol_force - 0.6 * r.sol_force).abs() < 1e-15);
        assert!((m.gas_force - 0.6 * r.gas_force).abs() < 1e-15);
        let back = ReflexParams {
            swing_speed_gain: r.swing_speed_gain,
            trunk_ref: r.trunk_ref,
            sol_force: r.sol_force,
            gas_force: r.gas_force,
            ..m
        };
        assert_eq!(back, r, "nothing else moves");
    }

    #[test]
    fn the_stance_lock_latches_when_blocked_and_slow_and_lets_go_with_the_block() {
        let p = TonicParams {
            lock_speed: 0.3,
            ..gains()
        };
        assert!(!lock(&p, false, 0.4, 0.0), "block not yet up");
        assert!(!lock(&p, false, 1.0, 0.5), "still too fast");
        assert!(lock(&p, false, 1.0, 0.2));
        assert!(lock(&p, true, 1.0, 0.5), "latched: a rock forward does not release it");
        assert!(!lock(&p, true, 0.49, 0.0), "the block falls: released");
        assert!(!lock(&gains(), false, 1.0, -1.0), "off at lock_speed 0");
        // with a go speed, the lock outlasts the block until the body moves off
        let p = TonicParams { go_speed: 0.2, ..p };
        assert!(lock(&p, true, 0.1, 0.1), "initiating");
        assert!(!lock(&p, true, 0.1, 0.25), "off it goes");
        assert!(
            !lock(&p, false, 0.1, 0.0),
            "an unlocked body is not locked by the block's fall"
        );
    }

    #[test]
    fn the_gait_initiation_leads_the_centre_of_mass_forward_as_the_block_falls() {
        let p = TonicParams {
            go_lead: 0.1,
            ..gains()
        };
        assert_eq!(initiation(&p, 1.0), p, "frozen: no lead");
        let go = initiation(&p, 0.25);
        assert!((go.ankle_ref - (p.ankle_ref + 0.075)).abs() < 1e-15);
        // the centre of mass at the old reference now lags the new one: TA pulls it forward
        let t = leg_drive(
            &go,
            &PosturalSignals {
                com_offset: p.ankle_ref,
                ..upright()
            },
        );
        assert!((t[ANKLE][FLEX] - 2.0 * 0.075).abs() < 1e-12);
        assert_eq!(t[ANKLE][EXT], 0.0);
    }

    #[test]
    fn the_first_swing_leg_is_unloaded_only_as_the_block_falls() {
        let p = TonicParams {
            go_unload: 0.8,
            ..gains()
        };
        assert_eq!(unload(&p, 1.0), 1.0, "frozen: both legs carry the body");
        assert!((unload(&p, 0.5) - 0.6).abs() < 1e-15);
        assert!((unload(&p, 0.0) - 0.2).abs() < 1e-15);
        assert_eq!(unload(&gains(), 0.0), 1.0, "off");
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
