//! Per-leg stance/swing switch from the foot load, with a minimum dwell time, and the phase
//! reset it can trigger (`reset.enabled`).
//!
//! A leg enters stance when its filtered vertical load (heel + toe, F/BW) rises above
//! `stance.load_on` and swing when it falls below `stance.load_off`, but only once it has been
//! in its current phase for `stance.dwell` seconds: a bouncing contact would otherwise switch
//! (and reset the rhythm) again and again (a prototype's lesson, `shared/design/objective.md`).
//! A swing leg also touches down only `stance.swing_min` seconds after its lift-off: a load
//! earlier in the swing is a stumble (the toes catching the ground as the leg swings through), not
//! the next step. It neither starts a stance nor resets the rhythm, and the reflex layer answers it
//! with the elevating strategy (`reflex.stumble_flexion`). Stumbling during early swing is met by
//! knee flexion and ankle dorsiflexion rather than by a step (the stumbling corrective reaction:
//! Forssberg 1979, J Neurophysiol 42; in humans Eng, Winter & Patla 1994, Exp Brain Res 102).
//!
//! Phase reset at touchdown: the leg's four RG pairs jump to their limit-cycle state at
//! `phase_c + reset.phase` (the CPG's own phase offset plus a common touchdown phase), keeping
//! their learned σs. Ground-contact resetting of a CPG's phase is the classic sensory
//! entrainment of locomotor rhythm (Duysens & Pearson 1980 for load receptors; in robot
//! controllers Aoi & Tsuchiya 2005, "Locomotion control of a biped robot using nonlinear
//! oscillators", Autonomous Robots 19).
//!
//! With `reset.contra` a leg that touches down within `stance.dwell` of the other leg's touchdown
//! (both feet loaded at once, as when the silent body hanging in the harness settles onto them)
//! is reset half a period past its touchdown state: the interlimb antiphase that coupling between
//! the legs' oscillators keeps in Aoi & Tsuchiya's controller (and in Taga 1995, "A model of the
//! neuro-musculo-skeletal system for human locomotion", Biol Cybern 73). Without it both are reset
//! into one phase and stay in it: at the restart both legs swing at once. A walk never loads both
//! feet within the dwell (the trailing leg has stood for the whole single support), so it runs
//! exactly as without the switch.
//!
//! With `stance.keep_one` a stance leg lifts off only while the other leg stands, as in Geyer &
//! Herr 2010, whose swing phase begins as the other leg takes the load (double support). When the
//! muscles come back after a freeze the body rises in the harness and both feet unload at once;
//! without the rule both legs then swing, and the swing reflexes flex both hips together.

use crate::params::{check, ParamError};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StanceParams {
    /// Load (F/BW) above which a swing leg touches down.
    pub load_on: f64,
    /// Load below which a stance leg lifts off.
    pub load_off: f64,
    /// Minimum time (s) in a phase before the next switch.
    pub dwell: f64,
    /// Minimum swing time (s) before a load ends the swing (0: `dwell` alone).
    pub swing_min: f64,
    /// Reset the leg's RG phases at touchdown.
    pub reset: bool,
    /// Touchdown phase (fraction of a period) added to each CPG's phase.
    pub reset_phase: f64,
    /// A leg touching down within `dwell` of the other leg's touchdown is reset half a period
    /// past its touchdown state.
    pub reset_contra: bool,
    /// A stance leg lifts off only while the other leg is in stance: one of them always stands.
    pub keep_one: bool,
}

impl StanceParams {
    /// The rule the contract's bounds cannot say: a leg lets go of stance below the load that
    /// made it one.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(
            "stance.load_off",
            self.load_off,
            self.load_off <= self.load_on,
            "at most stance.load_on",
        )
    }
}

/// The gait phase of one leg.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LegPhase {
    pub stance: bool,
    /// Time of the last switch (s, network time).
    pub since: f64,
    /// In swing and loaded before it may touch down: a stumble.
    pub stumble: bool,
}

impl LegPhase {
    /// The phase a leg starts in: stance when loaded above `load_on`.
    pub fn initial(p: &StanceParams, load: f64) -> LegPhase {
        LegPhase {
            stance: load > p.load_on,
            since: f64::NEG_INFINITY,
            stumble: false,
        }
    }

    /// Update at time `t` with the leg's filtered load and whether the other leg is in stance;
    /// true at a touchdown. While `locked` ([`crate::tonic::lock`]) a stance leg does not lift
    /// off and a swing leg counts as standing at once (its swing reflexes end, so that it comes
    /// down beside the other), without a touchdown.
    pub fn update(&mut self, p: &StanceParams, load: f64, t: f64, other_stance: bool, locked: bool) -> bool {
        if locked {
            self.stumble = false;
            if !self.stance {
                self.stance = true;
                self.since = t;
            }
            return false;
        }
        let min = if self.stance { p.dwell } else { p.dwell.max(p.swing_min) };
        let early = t - self.since < min;
        self.stumble = early && !self.stance && load > p.load_on;
        if early {
            return false;
        }
        let switch = if self.stance {
            load < p.load_off && (other_stance || !p.keep_one)
        } else {
            load > p.load_on
        };
        if switch {
            self.stance = !self.stance;
            self.since = t;
        }
        switch && self.stance
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switches_with_hysteresis_and_dwell() {
        let p = StanceParams::default();
        let mut leg = LegPhase::initial(&p, 0.0);
        assert!(!leg.stance);
        assert!(leg.update(&p, 0.5, 1.0, true, false), "touchdown");
        // a bounce within the dwell time does not lift the leg off
        assert!(!leg.update(&p, 0.0, 1.1, true, false));
        assert!(leg.stance);
        // between the thresholds nothing changes
        assert!(!leg.update(&p, 0.07, 1.2, true, false));
        assert!(leg.stance);
        assert!(!leg.update(&p, 0.0, 1.2, true, false));
        assert!(!leg.stance, "lift-off");
        assert!(!leg.update(&p, 0.5, 1.3, true, false), "dwell after lift-off");
        assert!(leg.update(&p, 0.5, 1.36, true, false));
    }

    #[test]
    fn a_load_early_in_the_swing_is_a_stumble_not_a_touchdown() {
        let p = StanceParams {
            swing_min: 0.3,
            ..StanceParams::default()
        };
        let mut leg = LegPhase::initial(&p, 0.5);
        assert!(!leg.update(&p, 0.0, 1.0, true, false), "lift-off");
        assert!(!leg.stance && !leg.stumble);
        // past the dwell time but before swing_min: the toes catch the ground
        assert!(!leg.update(&p, 0.5, 1.2, true, false));
        assert!(!leg.stance && leg.stumble);
        assert!(!leg.update(&p, 0.0, 1.25, true, false));
        assert!(!leg.stumble, "clear of the ground again");
        // once swing_min has passed, a load is the touchdown
        assert!(leg.update(&p, 0.5, 1.31, true, false));
        assert!(leg.stance && !leg.stumble);
        // without swing_min the same load at 0.2 s is a touchdown
        let p = StanceParams::default();
        let mut leg = LegPhase::initial(&p, 0.5);
        leg.update(&p, 0.0, 1.0, true, false);
        assert!(leg.update(&p, 0.5, 1.2, true, false));
    }

    #[test]
    fn a_locked_leg_stands_whatever_its_load() {
        let p = StanceParams::default();
        let mut leg = LegPhase::initial(&p, 0.5);
        // unloaded and past the dwell: locked, it does not lift off
        assert!(!leg.update(&p, 0.0, 1.0, true, true));
        assert!(leg.stance);
        // a swing leg in the air is brought into stance, without a touchdown
        leg.update(&p, 0.0, 1.1, true, false);
        assert!(!leg.stance);
        assert!(!leg.update(&p, 0.0, 1.2, true, true), "no touchdown (no phase reset)");
        assert!(leg.stance && leg.since == 1.2);
        // released, an unloaded leg lifts off again once its dwell has passed
        assert!(!leg.update(&p, 0.0, 1.21, true, false));
        assert!(leg.stance, "dwell");
        leg.update(&p, 0.0, 1.4, true, false);
        assert!(!leg.stance);
    }

    #[test]
    fn with_keep_one_a_leg_lifts_off_only_while_the_other_stands() {
        for keep_one in [false, true] {
            let p = StanceParams {
                keep_one,
                ..StanceParams::default()
            };
            let mut leg = LegPhase::initial(&p, 0.5);
            // unloaded while the other leg swings: it stays in stance under the rule
            leg.update(&p, 0.0, 1.0, false, false);
            assert_eq!(leg.stance, keep_one);
            // and lifts off as soon as the other stands
            leg.update(&p, 0.0, 1.001, true, false);
            assert!(!leg.stance);
            // touchdowns are not held back
            assert!(leg.update(&p, 0.5, 1.2, false, false));
        }
    }
}
