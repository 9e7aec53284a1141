//! The scores a run is judged by: the staged gait score S and the searches' objectives (the
//! must-hold checks as smooth scores), each limit a named constant here.

use crate::metrics::{FreezeMetrics, GaitMetrics, GroupTiming};
use serde::Serialize;

/// The checks of the seed's two experiments (`shared/design/objective.md`), as the acceptance
/// tests hold them; the objectives below keep a margin inside them.
pub mod must_hold {
    /// normal gait: mean forward speed over the window (m/s), at least and at most
    pub const SPEED: (f64, f64) = (0.8, 1.4);
    /// normal gait: heel strikes per leg in the window, alternating
    pub const HEEL_STRIKES: usize = 3;
    /// normal gait: stance-foot slip (m/s), below
    pub const SLIP: f64 = 0.05;
    /// normal gait: S_kin, at least
    pub const SIMILARITY: f64 = 0.75;
    /// normal gait: vertical pelvis excursion (m), at most
    pub const EXCURSION: f64 = 0.08;
    /// normal gait: mean harness share of the body weight, below
    pub const HARNESS: f64 = 0.30;
    /// freezing: mean excitation of the CPG outputs while frozen (0.1 s after the onset), at most
    pub const EXCITATION: f64 = 0.05;
    /// freezing: below 0.1 m/s this long after the command (s; the seed stopped by 5 s after 3 s)
    pub const STOP: f64 = 2.0;
    /// freezing: mean speed over the run's last 3 s after the restart (m/s), at least
    pub const RESTART_SPEED: f64 = 0.7;

    /// Issue 23's freeze that stands (`freezing`, the default harness with a free trolley).
    pub mod standing {
        /// below 0.1 m/s this long after the command (s), at most
        pub const STOP: f64 = 1.5;
        /// the harness' mean share of the body weight over 4-7 s, at most
        pub const HARNESS: f64 = 0.15;
        /// how far any heel or toe marker moves over 4-7 s (m), at most
        pub const FEET: f64 = 0.02;
        /// mean speed over 9-12 s (m/s), at least
        pub const RESTART_SPEED: f64 = 0.8;
    }

    /// Issue 22's start from quiet standing in double support, timed from the command to walk.
    pub mod start {
        /// the first heel strike this long after the command (s), at most
        pub const FIRST_HEEL_STRIKE: f64 = 1.5;
        /// the walk reaches this speed (m/s, the 1-s mean) ...
        pub const SPEED: f64 = 0.8;
        /// ... this long after the command (s), at most
        pub const SPEED_BY: f64 = 4.0;
    }
}

/// A smooth one-sided limit: 1 on the allowed side of `limit`, then 1/(1 + (distance/`scale`)²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hinge {
    pub limit: f64,
    pub scale: f64,
    /// an upper limit (else a lower one)
    pub upper: bool,
}

impl Hinge {
    pub const fn at_most(limit: f64, scale: f64) -> Hinge {
        Hinge {
            limit,
            scale,
            upper: true,
        }
    }

    pub const fn at_least(limit: f64, scale: f64) -> Hinge {
        Hinge {
            limit,
            scale,
            upper: false,
        }
    }

    pub fn of(self, x: f64) -> f64 {
        if self.upper {
            hinge(x, self.limit, self.scale)
        } else {
            hinge(-x, -self.limit, self.scale)
        }
    }
}

/// The gait score's g_speed is full from this speed on (m/s).
pub const FULL_SPEED: f64 = 0.8;
/// The gait score's g_slip is ½ at this stance-foot slip (m/s).
pub const SLIP_SCALE: f64 = 0.05;
/// The gait score's g_limits is ½ at this mean summed joint-limit torque (N·m).
pub const LIMIT_TORQUE_SCALE: f64 = 50.0;

/// [`Objective::Similarity`]: slip, speed and pelvis excursion count only past these.
pub const SIMILARITY_SLIP: Hinge = Hinge::at_most(0.05, 0.05);
pub const SIMILARITY_SPEED: Hinge = Hinge::at_most(1.4, 0.1);
pub const SIMILARITY_EXCURSION: Hinge = Hinge::at_most(0.08, 0.02);

/// [`walk_must_hold`]: the normal gait's checks, each a little inside its [`must_hold`] limit.
pub const WALK_SPEED_MAX: Hinge = Hinge::at_most(1.4, 0.1);
pub const WALK_SPEED_MIN: Hinge = Hinge::at_least(0.8, 0.1);
pub const WALK_SLIP: Hinge = Hinge::at_most(0.045, 0.01);
pub const WALK_SIMILARITY: Hinge = Hinge::at_least(0.76, 0.02);
pub const WALK_EXCURSION: Hinge = Hinge::at_most(0.075, 0.01);
pub const WALK_HARNESS: Hinge = Hinge::at_most(0.25, 0.05);

/// [`Objective::Physiological`]: the required speed (issue 22: 1.1–1.4 m/s), ...
pub const PHYSIOLOGICAL_SPEED_MIN: Hinge = Hinge::at_least(1.1, 0.1);
pub const PHYSIOLOGICAL_SPEED_MAX: Hinge = Hinge::at_most(1.4, 0.1);
/// ... the effort: the gross metabolic cost of transport (J/kg/m) halves the score at this value
/// (issue 22's limit 4.5; humans 3.2–3.6), and Σ Fmax·a³ (N) at this one where a body reports no
/// metabolic rate ...
pub const EFFORT_COST_OF_TRANSPORT: f64 = 4.5;
pub const EFFORT_ACTIVATION_CUBED: f64 = 500.0;
/// ... the ground force: its peak (body weights; humans 1.1–1.3, a heel-strike transient below
/// 1.5) ...
pub const PHYSIOLOGICAL_GRF_PEAK: Hinge = Hinge::at_most(1.5, 0.5);
/// ... each muscle group's balanced agreement with Perry (issue 22: ≥ 0.7) and its share of the
/// cycle above 1/2 activation (issue 22: ≤ 40 %) ...
pub const PHYSIOLOGICAL_TIMING: Hinge = Hinge::at_least(0.7, 0.1);
pub const PHYSIOLOGICAL_SATURATION: Hinge = Hinge::at_most(0.4, 0.1);
/// ... and the gait's phases: stance and double support in % of the cycle (humans 60–62 and 20–25).
pub const PHYSIOLOGICAL_STANCE: Hinge = Hinge::at_least(57.0, 3.0);
pub const PHYSIOLOGICAL_DOUBLE_SUPPORT: Hinge = Hinge::at_least(14.0, 5.0);

/// [`Objective::Seed`]: the seed's walk (issue 24: 0.8–1.3 m/s over 2–6 s, hip and knee r ≥ 0.8
/// against Winter, the harness under 40 % of the body weight on average), each limit with a
/// margin, and the joint-limit torque that halves the score (the seed's controller leans on its
/// stops at 460 N·m: the gait score's 50 N·m leaves a search of it no slope).
pub const SEED_SPEED_MIN: Hinge = Hinge::at_least(0.85, 0.1);
pub const SEED_SPEED_MAX: Hinge = Hinge::at_most(1.25, 0.1);
pub const SEED_JOINT_R: Hinge = Hinge::at_least(0.85, 0.3);
pub const SEED_HARNESS: Hinge = Hinge::at_most(0.35, 0.05);
pub const SEED_LIMIT_TORQUE_SCALE: f64 = 150.0;

/// The seed mode's objective (issue 24), for a controller that falls within a second: every
/// candidate the gait score ranks at 0.0000 it ranks by how far it got. With a = t_survived/T,
///
/// S = h(harness share; 0.35, 0.05) · g_limits · (0.1·a + 0.4·g_travel + 0.5·g_walk)
///
/// - g_travel = [`stepped_travel`]: travel counts as far as it is stepped, so diving a metre
///   forward earns 0.03 and standing still 0.1, a 3-s walk ≈ 0.15;
/// - g_walk = (1 without a fall, else 0) · h(−v̄; −0.85, 0.1) · h(v̄; 1.25, 0.1) · g_steps · g_r,
///   the gait score's g_steps over the window, g_r the mean of h(−r; −0.85, 0.3) over the hips and
///   knees of both legs (the paper compares hip and knee angles alone);
/// - g_limits = 1/(1 + (τ̄/150 N·m)²).
pub fn seed(m: &GaitMetrics, run_duration: f64, steps: f64) -> f64 {
    let a = (m.time_survived / run_duration).clamp(0.0, 1.0);
    let travel = stepped_travel(m, run_duration);
    let v = m.mean_forward_speed;
    let joint_r = if m.joints.len() == 6 {
        [0, 1, 3, 4]
            .iter()
            .map(|&j| SEED_JOINT_R.of(m.joints[j].pearson_r))
            .sum::<f64>()
            / 4.0
    } else {
        0.0
    };
    let walk = if m.fell {
        0.0
    } else {
        SEED_SPEED_MIN.of(v) * SEED_SPEED_MAX.of(v) * steps * joint_r
    };
    let limits = 1.0 / (1.0 + (m.mean_limit_torque / SEED_LIMIT_TORQUE_SCALE).powi(2));
    SEED_HARNESS.of(m.mean_harness_share_of_body_weight) * limits * (0.1 * a + 0.4 * travel + 0.5 * walk)
}

/// g_travel of [`seed`]: the pelvis's forward travel until the fall (or the end) over
/// 0.8 m/s · T, clamped to [0, 1], times 0.2 + 0.8·g_run (g_run = min(1, n/(0.75 Hz · T)), × 0.3
/// unless the legs alternate; n the fewer heel strikes of the two legs from the start). Standing
/// still earns 0 and diving forward little: it is how far the body walked.
pub fn stepped_travel(m: &GaitMetrics, run_duration: f64) -> f64 {
    let alternating = if m.run_alternating { 1.0 } else { 0.3 };
    let run_steps = (m.run_heel_strikes as f64 / (STRIDE_RATE * run_duration)).min(1.0) * alternating;
    (m.progress / (FULL_SPEED * run_duration)).clamp(0.0, 1.0) * (0.2 + 0.8 * run_steps)
}

/// [`freeze_must_hold`]: the freezing checks, each with a margin (a set found at the limit
/// itself stopped 20 ms inside it, which another start or machine can undo).
pub const FREEZE_STOP: Hinge = Hinge::at_most(1.9, 0.2);
pub const FREEZE_SILENCE: Hinge = Hinge::at_most(0.04, 0.01);
pub const FREEZE_RESTART: Hinge = Hinge::at_least(0.8, 0.2);

/// [`standing_freeze_must_hold`]: the checks of a freeze that stands, each with a margin inside
/// issue 23's limit (stopped within 1.5 s, harness ≤ 15 % of the body weight and feet still to
/// 2 cm while frozen, ≥ 0.8 m/s over the last 3 s).
/// The scales are wide (a stop 0.5 s late, feet moving 5 cm too far halve the score): a body
/// that steps through the freeze must still find a slope towards standing.
pub const STANDING_STOP: Hinge = Hinge::at_most(1.4, 0.5);
pub const STANDING_HARNESS: Hinge = Hinge::at_most(0.12, 0.05);
pub const STANDING_FEET: Hinge = Hinge::at_most(0.015, 0.05);
pub const STANDING_RESTART: Hinge = Hinge::at_least(0.85, 0.2);
/// A body must stand on its muscles at a moderate effort, not stiffened against its joint stops
/// by every muscle at once: the mean excitation of the 16 CPG outputs over the window (the
/// stopping steps included), and the run's mean joint-limit torque (N·m). Without them the first
/// search for a freeze that stands found one with the hip flexors and the soleus saturated, the
/// knees locked on their stops (109 N·m), that no other harness let stand.
pub const STANDING_EFFORT: Hinge = Hinge::at_most(0.3, 0.15);
pub const STANDING_LIMITS: Hinge = Hinge::at_most(10.0, 20.0);
/// A body stands flat-footed: the higher heel's mean lift over the standing part of the window
/// (m, [`crate::metrics::FreezeMetrics::standing_heel_lift`]). `walk-stand.ssv`'s freeze stands
/// on its toes, its heels 8–15 cm up, held there by a saturated soleus: a stance with its base
/// of support shrunk to the toes, that the feet must rock on.
pub const STANDING_HEELS: Hinge = Hinge::at_most(0.02, 0.03);
/// A start from quiet standing takes its first step soon (issue 22: the first heel strike within
/// 1.5 s of the command): from the window's end to the first heel strike (s).
pub const START_FIRST_STEP: Hinge = Hinge::at_most(1.4, 0.3);

/// A freeze that stands on its own feet (issue 23) as a score in [0, 1], staged: a run that
/// falls before its last freeze window ends scores 0.1·(t_survived/T)³ alone (the checks of a
/// body on the floor say nothing); one that stands through it 0.1 + 0.9·W·(1/4 + 3/4·R), W the
/// product of, per window, h(t_stop; 1.4 s, 0.5 s) · h(harness share; 0.12, 0.05) ·
/// h(feet motion; 1.5 cm, 5 cm) over the standing part of the window
/// ([`crate::metrics::STANDING_AFTER`] on), with `effort` also · h(mean excitation over the
/// window; 0.3, 0.15) per window and h(τ̄; 10 N·m, 20 N·m) of the run's mean joint-limit torque
/// τ̄; R the restart h(−v̄; −0.85 m/s, 0.2 m/s), v̄ the mean speed over the run's last 3 s, and 0
/// after a fall; with `flat` also · h(heel lift; 2 cm, 3 cm) per window ([`STANDING_HEELS`]). A
/// freeze that stands is worth a
/// quarter even when the restart fails: with the whole score behind the restart, a body that
/// stepped on through the freeze and kept walking outscored one that stopped, stood and fell
/// at the restart, and a search stayed with the first (`docs/standing-freeze.md`). With
/// `start` (a start from a stand), a fall after the last window is not 0 but
/// ½·clamp(d/(0.85 m/s·(T − off)), 0, 1), d the pelvis' travel from the window's end to the
/// fall: a restart that walked further before it fell ranks higher, always below one that walks
/// on (a search from a stand that falls at its first steps otherwise sees no slope); and the
/// restart is also timed by its first step, h(t₁; 1.4 s, 0.3 s), t₁ from the window's end to the
/// first heel strike ([`START_FIRST_STEP`]; T − off without one). A window without the harness
/// or feet signals scores 0.
pub fn standing_freeze_must_hold(m: &GaitMetrics, alive: f64, terms: StandingTerms, run_duration: f64) -> f64 {
    let StandingTerms { effort, flat, start } = terms;
    let last_window_end = m.freezes.last().map_or(f64::INFINITY, |f| f.window.1);
    if m.fell && m.time_survived < last_window_end {
        return 0.1 * alive;
    }
    // the effort hinges, or 1 without them
    let effort_of = |h: Hinge, x: f64| if effort { h.of(x) } else { 1.0 };
    let window = |f: &FreezeMetrics, t_stop: f64| match (f.standing_harness_share, f.standing_feet_motion) {
        (Some(h), Some(feet)) => {
            STANDING_STOP.of(t_stop)
                * STANDING_HARNESS.of(h)
                * STANDING_FEET.of(feet)
                * effort_of(STANDING_EFFORT, f.mean_excitation_in_window)
                * if flat {
                    f.standing_heel_lift.map_or(0.0, |lift| STANDING_HEELS.of(lift))
                } else {
                    1.0
                }
        }
        _ => 0.0,
    };
    freeze_checks(m, window, STANDING_RESTART).map_or(0.0, |(windows, restart)| {
        let restart = match m.freezes.last().filter(|_| start) {
            Some(f) => {
                let after = run_duration - f.window.1;
                let walked = if m.fell {
                    0.5 * (f.travel_after / (STANDING_RESTART.limit * after)).clamp(0.0, 1.0)
                } else {
                    restart
                };
                walked * START_FIRST_STEP.of(f.first_heel_strike_after.unwrap_or(after))
            }
            None if m.fell => 0.0,
            None => restart,
        };
        let limits = effort_of(STANDING_LIMITS, m.mean_limit_torque);
        0.1 + 0.9 * windows * limits * (0.25 + 0.75 * restart)
    })
}

/// The product over a run's freeze windows of `window(its metrics, t_stop)`, and `restart` of the
/// mean speed over the run's last 3 s (apart, so that each objective multiplies in its own
/// order, bit for bit as before); `None` when a window lacks the CPG's signals (its
/// [`FreezeMetrics`] could not be measured). The freeze objectives differ only in these.
fn freeze_checks(m: &GaitMetrics, window: impl Fn(&FreezeMetrics, f64) -> f64, restart: Hinge) -> Option<(f64, f64)> {
    if m.freezes.len() != m.freeze_stop_times.len() {
        return None;
    }
    let windows: f64 = m
        .freezes
        .iter()
        .zip(&m.freeze_stop_times)
        .map(|(f, &t_stop)| window(f, t_stop))
        .product();
    Some((windows, m.freezes.last().map_or(0.0, |f| restart.of(f.final_speed))))
}

/// The seed's frozen body stops within this time of the freeze command (θMLR = 5 at 3 s, below
/// 0.1 m/s by 5 s): the score's g_stop is full up to it.
pub const STOP_WITHIN: f64 = must_hold::STOP;

/// The stride rate (strides per second and leg) at which g_steps is full: 3 per leg in 4 s.
pub const STRIDE_RATE: f64 = 0.75;

/// The score (documented definition), staged so that a search first learns to survive while
/// moving forward, then to step, then to walk like a human:
///
/// S = g_limits·(0.1·g_alive·g_move + 0.2·g_survive·g_speed·g_steps + 0.7·g_survive·g_speed·g_steps·g_slip·S_kin)
///
/// - g_alive = 1 without a fall anywhere in the run (which should extend ≥ 1 s past the scoring
///   window), else (t_survived/T)³; g_survive = g_alive without a fall, else 0.1·(t_survived/T)³:
///   any fall costs at least 90 % of the stepping stages, a late fall as much as an early one
///   would otherwise be worth it (a linear gate rewarded diving in a prototype);
/// - g_move = 0.1 + 0.45·g_speed·(1 + g_steps): standing still is worth little against moving
///   on, and steps count as far as they carry the body forward. With 0.4 + 0.3·g_speed +
///   0.3·g_steps (standing 0.04) every search from a mid-stride start ended standing on its
///   muscles: a shuffle at 0.4 m/s scored less once it leaned on its joint stops a little, and
///   nothing between standing and a stepping gait scored more without first falling; with steps
///   counted alone, a search stepped backwards. Some worth is kept, so a search from a falling
///   start still learns to stay up;
/// - g_speed = clamp(v̄/0.8 m/s, 0, 1) over the scoring window;
/// - g_steps = (min(1, n/(0.75 Hz·W)))² · (1 if the heel strikes alternate, else 0.3), n the fewer
///   of the two legs' [`stride_count`]s over the window of W seconds: a gait must step with both
///   legs, heels down, and often (3 heel strikes per leg in the 4 s of `normal`'s window, the
///   target; per second so that a longer window does not pay a slower gait);
/// - g_slip = 1/(1 + (slip/0.05 m/s)²): loaded feet must not creep;
/// - g_limits = 1/(1 + (τ̄/50 N·m)²), τ̄ the mean over the run (until a fall) of the summed
///   joint-limit torques:
///   a body must stand and walk on its muscles, not lean on its joint stops (the searches found
///   gaits propped on locked knees, hips and ankles at their limits, τ̄ ≈ 300 N·m; human gait
///   barely touches them);
/// - g_stop (a factor on the whole, 1 without a freeze window) = Π over the freeze windows of
///   min(1, ([`STOP_WITHIN`]/t_stop)⁴), t_stop the [`time_to_stop`] after the command (the
///   window's length if the body never stops): a frozen body must stop as the seed's did. The
///   rest of the score cannot pay for it: the silent body is the controller's only through the
///   state the gait leaves it in, and a slower stop only raises the mean speed.
///
/// Standing still scores 0.01, any gait without alternating heel strikes at most 0.1, a
/// human-like walk ≈ 1.
///
/// Under [`Objective::Similarity`] the score pays for S_kin alone within the normal gait's
/// must-hold limits: g_slip is 1 up to 0.05 m/s, and (in a run without a freeze window)
/// g_must = h(v̄; 1.4 m/s, 0.1 m/s) · h(excursion; 8 cm, 2 cm) multiplies the whole, h(x; a, s) = 1 for x ≤ a, else
/// 1/(1 + ((x − a)/s)²). Under the gait score a search trades S_kin for slip it need not lose
/// (from 0.70 to 0.65 for slip 0.023 → 0.017 m/s), and nothing keeps it under 1.4 m/s.
///
/// Under [`Objective::MustHold`] a run without a freeze window scores as under
/// [`Objective::Similarity`]; a run with one scores its freezing must-holds alone, each with a
/// margin ([`freeze_must_hold`]): 1 when all hold, so that walk × freeze (`--combine geometric`)
/// ranks candidates by the walk once the freeze holds. Under [`Objective::Checks`] a walk too
/// scores its must-holds alone ([`walk_must_hold`]).
#[derive(Debug, Clone, Default, Serialize)]
pub struct Score {
    pub total: f64,
    pub similarity: f64,
    pub survive: f64,
    pub speed: f64,
    pub steps: f64,
    pub slip: f64,
    pub limits: f64,
    /// g_stop (1 without a freeze window)
    pub stop: f64,
    /// g_must (1 under the gait score)
    #[serde(skip)]
    pub must_hold: f64,
    /// [`Objective::Physiological`]'s factors (1 under the other objectives): g_effort, g_grf
    /// (shape and peak), g_timing (Perry), g_saturation (no group above 1/2 for long) and
    /// g_phases (stance and double support)
    pub effort: f64,
    pub ground_force: f64,
    pub timing: f64,
    pub saturation: f64,
    pub phases: f64,
}

/// What a search maximizes (`gait optimize --objective`): the gait score [`Score`], or the same
/// with the slip, speed and excursion factors turned into the normal gait's must-hold limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Objective {
    /// the gait score
    #[default]
    Score,
    /// the same, with slip, speed and pelvis excursion counted only past the normal gait's
    /// must-hold limits
    Similarity,
    /// the walk as under `similarity`; a freeze by its must-holds alone (1 when they hold with
    /// a margin)
    MustHold,
    /// every run by its must-holds alone, the walk's ([`walk_must_hold`]) as the freeze's: 1
    /// when a candidate passes every check with a margin (a search for one set that does both)
    Checks,
    /// a human-like walk at low effort ([`physiological`]): the gait score's stages, its
    /// quality S_kin times effort, ground-force shape, muscle timing and gait phases, at
    /// 1.1–1.4 m/s; a candidate that does not walk the run ranks by how far it walked
    /// ([`stepped_travel`]), not by how long it stood
    Physiological,
    /// a freeze that stands (issue 23, with the tonic postural layer) by its must-holds alone
    /// ([`standing_freeze_must_hold`]); a walk as under `checks`
    StandingFreeze,
    /// the same, the posture also by its effort and joint-limit torque
    /// ([`STANDING_EFFORT`], [`STANDING_LIMITS`])
    StandingFreezeEffort,
    /// the same, standing flat-footed: the heels down ([`STANDING_HEELS`])
    StandingFreezeFlat,
    /// `standing-freeze-effort` for a start from a stand (the rhythm blocked, then released): a
    /// restart that falls ranks by how far it walked first, and every restart by how soon its
    /// first step came (`start` of [`standing_freeze_must_hold`])
    StandAndGo,
    /// the requested walking speeds reached (issue 23, with the speed layer) by their
    /// must-holds alone ([`speed_tracking_must_hold`])
    SpeedTracking,
    /// the seed's controller as the paper ran it ([`seed`]): time survived, forward travel with
    /// alternating heel strikes from the start, then the seed's walk (0.8–1.3 m/s, hip and knee
    /// like a human's), with the harness under 40 % of the body weight
    Seed,
}

impl Objective {
    /// For the objectives of a freeze that stands, the terms [`standing_freeze_must_hold`] adds;
    /// None for the others.
    fn standing_freeze_terms(self) -> Option<StandingTerms> {
        let terms = |effort, flat, start| StandingTerms { effort, flat, start };
        match self {
            Objective::StandingFreeze => Some(terms(false, false, false)),
            Objective::StandingFreezeEffort => Some(terms(true, false, false)),
            Objective::StandingFreezeFlat => Some(terms(true, true, false)),
            Objective::StandAndGo => Some(terms(true, false, true)),
            _ => None,
        }
    }
}

/// The terms a freeze objective adds to [`standing_freeze_must_hold`]'s checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StandingTerms {
    /// the posture's effort and joint-limit torque
    pub effort: bool,
    /// the heels down
    pub flat: bool,
    /// a start from a stand: a fall after the window ranked by how far the restart walked, and
    /// the restart timed by its first step
    pub start: bool,
}

/// The factors [`Objective::Physiological`] multiplies into the gait score's last stage, each in
/// (0, 1]:
/// - g_effort = 1/(1 + (CoT/4.5 J/kg/m)²), CoT the gross metabolic cost of transport (with no
///   metabolic rate: 1/(1 + (Σ Fmax·a³ / 500 N)²)): effort is what removes co-contraction
///   and saturation (`shared/design/physiology.md`); 0.5 at issue 22's limit, 0.64 at a human 3.4;
/// - g_grf = max(0.05, r_grf) · h(peak; 1.5 BW, 0.5 BW), r_grf the correlation of the right
///   foot's mean vertical ground force with Winter's over the cycle: two humps and a dip, no
///   heel-strike spike;
/// - g_timing = the geometric mean over the seven groups of [`crate::metrics::EMG_GROUPS`] of
///   h(−b; −0.7, 0.1), b a group's balanced agreement with Perry (a silent or always-on muscle
///   0.5 gives 0.2, so it never zeroes a candidate that has not learnt timing yet; issue 22
///   wants b ≥ 0.7 for each group, and the mean of b let one group's 0.5 be bought by the
///   others);
/// - g_saturation = the geometric mean over the same groups of h(s; 0.4, 0.1), s the share of
///   a group's mean cycle with activation above 1/2 (issue 22: at most 40 %). Effort alone did
///   not stop it: a fresh Geyer & Herr search under g_effort found a walk with the tibialis
///   anterior above 1/2 through the whole cycle (its cost of transport's factor was 0.09
///   either way);
/// - g_phases = h(−stance; −57 %, 3 %) · h(−double support; −14 %, 5 %).
///
/// The required speed: h(−v̄; −1.1, 0.1) · h(v̄; 1.4, 0.1) multiplies the whole, as the
/// excursion limit (8 cm) and slip limit of [`Objective::Similarity`] do.
pub fn physiological(m: &GaitMetrics) -> (f64, f64, f64, f64, f64) {
    let effort = match (m.cost_of_transport, m.mean_activation_cubed) {
        (Some(cot), _) => 1.0 / (1.0 + (cot / EFFORT_COST_OF_TRANSPORT).powi(2)),
        (None, Some(cubed)) => 1.0 / (1.0 + (cubed / EFFORT_ACTIVATION_CUBED).powi(2)),
        (None, None) => 1.0,
    };
    let ground_force = match (m.grf_shape, &m.vertical_grf) {
        (Some(r), Some(v)) => r.max(0.05) * PHYSIOLOGICAL_GRF_PEAK.of(v.peak),
        _ => 0.05,
    };
    let over_groups = |g: &dyn Fn(&GroupTiming) -> f64, none: f64| {
        if m.emg_groups.is_empty() {
            none
        } else {
            let logs: f64 = m.emg_groups.iter().map(|x| g(x).ln()).sum();
            (logs / m.emg_groups.len() as f64).exp()
        }
    };
    let timing = over_groups(&|x| PHYSIOLOGICAL_TIMING.of(x.balanced), PHYSIOLOGICAL_TIMING.of(0.5));
    let saturation = over_groups(&|x| PHYSIOLOGICAL_SATURATION.of(x.above_half), 1.0);
    let phases = PHYSIOLOGICAL_STANCE.of(m.stance_percent.unwrap_or(0.0))
        * PHYSIOLOGICAL_DOUBLE_SUPPORT.of(m.double_support_percent.unwrap_or(0.0));
    (effort, ground_force, timing, saturation, phases)
}

/// The normal gait's must-holds as a score in [0, 1] (see [`Objective::Checks`]): the product
/// of the score's `survive` and g_`steps` (strides and alternation),
/// h(v̄; 1.4, 0.1) · h(−v̄; −0.8, 0.1), h(slip; 0.045, 0.01), h(−S_kin; −0.76, 0.02),
/// h(excursion; 7.5 cm, 1 cm) and h(harness share; 0.25, 0.05), each limit a little inside the
/// must-hold's (S_kin ≥ 0.75, slip < 0.05 m/s, excursion ≤ 8 cm, harness < 30 %).
pub fn walk_must_hold(m: &GaitMetrics, survive: f64, steps: f64) -> f64 {
    let v = m.mean_forward_speed;
    survive
        * steps
        * WALK_SPEED_MAX.of(v)
        * WALK_SPEED_MIN.of(v)
        * WALK_SLIP.of(m.stance_foot_slip)
        * WALK_SIMILARITY.of(m.similarity)
        * WALK_EXCURSION.of(m.pelvis_vertical_excursion)
        * WALK_HARNESS.of(m.mean_harness_share_of_body_weight)
}

/// The freezing must-holds as a score in [0, 1] (see [`Objective::MustHold`]): the product of
/// - the score's `survive`: 1 without a fall, else 0.1 · (t_survived / duration)³;
/// - per window, the stop: h(t_stop; 1.9 s, 0.2 s), t_stop the window's length if the body never
///   stops (the seed stops within 2 s);
/// - per window, the silence: h(mean excitation; 0.04, 0.01) (must be ≤ 0.05);
/// - the restart: h(−v̄; −0.8 m/s, 0.2 m/s), v̄ the mean speed over the run's last 3 s (must be
///   ≥ 0.7 m/s over 9–12 s);
///
/// with h the one-sided hinge of [`Score`]. The margins (1.9 s, 0.04, 0.8 m/s) are there because a
/// set found at the limit itself stopped 20 ms inside it, which another start or machine can undo.
/// 0 for a freeze window without the CPG's signals.
pub fn freeze_must_hold(m: &GaitMetrics, survive: f64) -> f64 {
    let window =
        |f: &FreezeMetrics, t_stop: f64| FREEZE_STOP.of(t_stop) * FREEZE_SILENCE.of(f.mean_excitation_in_window);
    freeze_checks(m, window, FREEZE_RESTART).map_or(0.0, |(windows, restart)| survive * windows * restart)
}

/// [`speed_tracking_must_hold`]: a request's reached speed off by at most this (m/s; issue 23:
/// ±0.1) ...
pub const SPEED_ERROR: Hinge = Hinge::at_most(0.08, 0.1);
/// ... a request after the start reached within this long (s; issue 23: 3 s) ...
pub const SPEED_REACH_TIME: Hinge = Hinge::at_most(2.5, 2.0);
/// ... and the harness slack (issue 23: 0 % of the body weight).
pub const SPEED_HARNESS: Hinge = Hinge::at_most(0.0, 0.02);

/// Issue 23's speed checks as a score: a fall scores 0.1·(t/T)³; a run to the end
/// 0.1 + 0.9·g_slip·h(harness share)·Π_requests h(|v_reached − v*|)·g_reach, g_reach =
/// h(time to reach; 2.5 s, 2 s) for a request that starts after the run does (a step of the
/// request; a request from the start is judged by its reached speed alone: the walk starts
/// from rest) and 1 for the others. A request never reached counts its whole length.
pub fn speed_tracking_must_hold(m: &GaitMetrics, alive: f64) -> f64 {
    if m.fell {
        return 0.1 * alive;
    }
    let start = m.speed_tracking.iter().map(|r| r.from).fold(f64::INFINITY, f64::min);
    let requests: f64 = m
        .speed_tracking
        .iter()
        .map(|r| {
            let error = r.reached.map_or(f64::INFINITY, |v| (v - r.requested).abs());
            let reach = if r.from > start {
                SPEED_REACH_TIME.of(r.time_to_reach.unwrap_or(r.to - r.from))
            } else {
                1.0
            };
            SPEED_ERROR.of(error) * reach
        })
        .product();
    0.1 + 0.9
        * SIMILARITY_SLIP.of(m.stance_foot_slip)
        * SPEED_HARNESS.of(m.mean_harness_share_of_body_weight)
        * requests
}

/// 1 up to `limit`, then 1/(1 + ((x − limit)/scale)²).
fn hinge(x: f64, limit: f64, scale: f64) -> f64 {
    if x <= limit {
        1.0
    } else {
        1.0 / (1.0 + ((x - limit) / scale).powi(2))
    }
}

impl Score {
    pub fn of(m: &GaitMetrics, run_duration: f64) -> Score {
        Score::under(Objective::Score, m, run_duration)
    }

    /// The score a search with this objective maximizes.
    pub fn under(objective: Objective, m: &GaitMetrics, run_duration: f64) -> Score {
        let alive = if m.fell {
            (m.time_survived / run_duration).clamp(0.0, 1.0).powi(3)
        } else {
            1.0
        };
        let survive = if m.fell { 0.1 * alive } else { 1.0 };
        let speed = (m.mean_forward_speed / FULL_SPEED).clamp(0.0, 1.0);
        let needed = (STRIDE_RATE * (m.window_end - m.window_start)).max(1.0);
        let steps = (m.stride_count / needed).min(1.0).powi(2) * if m.alternating { 1.0 } else { 0.3 };
        let slip = match objective {
            Objective::Score => 1.0 / (1.0 + (m.stance_foot_slip / SLIP_SCALE).powi(2)),
            Objective::Similarity
            | Objective::MustHold
            | Objective::Checks
            | Objective::Physiological
            | Objective::StandingFreeze
            | Objective::StandingFreezeEffort
            | Objective::StandingFreezeFlat
            | Objective::StandAndGo
            | Objective::SpeedTracking
            | Objective::Seed => SIMILARITY_SLIP.of(m.stance_foot_slip),
        };
        // the speed and excursion limits are the normal gait's: a freeze's window holds a stop
        // and the body hanging lower in the harness
        let must_hold = if objective == Objective::Physiological && m.freeze_stop_times.is_empty() {
            PHYSIOLOGICAL_SPEED_MIN.of(m.mean_forward_speed)
                * PHYSIOLOGICAL_SPEED_MAX.of(m.mean_forward_speed)
                * SIMILARITY_EXCURSION.of(m.pelvis_vertical_excursion)
        } else if objective != Objective::Score && m.freeze_stop_times.is_empty() {
            SIMILARITY_SPEED.of(m.mean_forward_speed) * SIMILARITY_EXCURSION.of(m.pelvis_vertical_excursion)
        } else {
            1.0
        };
        let (effort, ground_force, timing, saturation, phases) = if objective == Objective::Physiological {
            physiological(m)
        } else {
            (1.0, 1.0, 1.0, 1.0, 1.0)
        };
        let quality = m.similarity * effort * ground_force * timing * saturation * phases;
        let stepping = survive * speed * steps;
        let moving = 0.1 + 0.45 * speed * (1.0 + steps);
        let limits = 1.0 / (1.0 + (m.mean_limit_torque / LIMIT_TORQUE_SCALE).powi(2));
        let stop: f64 = m
            .freeze_stop_times
            .iter()
            .map(|t_stop| (STOP_WITHIN / t_stop).min(1.0).powi(4))
            .product();
        let freezing = !m.freeze_stop_times.is_empty();
        let total = if freezing && matches!(objective, Objective::MustHold | Objective::Checks) {
            freeze_must_hold(m, survive)
        } else if let (true, Some(terms)) = (freezing, objective.standing_freeze_terms()) {
            standing_freeze_must_hold(m, alive, terms, run_duration)
        } else if objective == Objective::Checks || objective.standing_freeze_terms().is_some() {
            walk_must_hold(m, survive, steps)
        } else if objective == Objective::SpeedTracking {
            speed_tracking_must_hold(m, alive)
        } else if objective == Objective::Seed {
            seed(m, run_duration, steps) * stop
        } else {
            // a fresh start falls at first: under `physiological` the first stage ranks it by
            // how far it walked, so that standing still (a dead end for a walk) ranks lowest
            let first = if objective == Objective::Physiological {
                stepped_travel(m, run_duration)
            } else {
                alive * moving
            };
            must_hold * stop * limits * (0.1 * first + 0.2 * stepping + 0.7 * stepping * slip * quality)
        };
        Score {
            total,
            similarity: m.similarity,
            survive,
            speed,
            steps,
            slip,
            limits,
            stop,
            must_hold,
            effort,
            ground_force,
            timing,
            saturation,
            phases,
        }
    }
}
