//! The gait metrics on a synthetic human-like walk made from the reference curves.

use orchestrator::metrics::{metrics, read_emg_norms, FreezeMetrics, GaitMetrics, Reference};
use orchestrator::scores::{Objective, Score};
use orchestrator::signals::Signals;
use std::path::Path;

/// The weight of the synthetic walks' body (N), as a body FMU would report it.
const BODY_WEIGHT: f64 = 738.8;

fn data(file: &str) -> std::path::PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../data/gait")).join(file)
}

/// Variations of the synthetic walk, for the exploit tests.
#[derive(Default, Clone, Copy)]
struct Variant {
    /// the pelvis drops to the floor from this time on
    fall_at: Option<f64>,
    /// the left leg stays still, straight, never striking
    left_fixed: bool,
    /// on the toes: the heels never load
    tiptoe: bool,
    /// loaded feet slide at this speed (m/s)
    slide: f64,
    /// the joints barely move (stiff creeping)
    stiff: bool,
    /// the toes touch the floor for 2 % of the cycle in mid-swing
    scuff: bool,
    /// (on, off, seconds): the forward speed falls linearly to 0 over `seconds` from `on`, and
    /// is back at `off` (a freeze; the rest of the walk unchanged)
    freeze: Option<(f64, f64, f64)>,
}

/// A walk at `speed` m/s and `f` strides/s: joint angles from the reference, alternating heel
/// strikes, feet still while loaded.
fn synthetic_walk(speed: f64, f: f64, duration: f64) -> Signals {
    variant_walk(speed, f, duration, Variant::default())
}

fn variant_walk(speed: f64, f: f64, duration: f64, v: Variant) -> Signals {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let dt = 1e-3;
    let t: Vec<f64> = (0..=(duration / dt) as usize).map(|k| k as f64 * dt).collect();
    let phase = |x: f64, shift: f64| (x * f + shift).rem_euclid(1.0);
    let sample = |curve: &[f64], p: f64| {
        let x = p * curve.len() as f64;
        let i = x.floor() as usize % curve.len();
        let w = x - x.floor();
        curve[i] * (1.0 - w) + curve[(i + 1) % curve.len()] * w
    };
    let mut cols: Vec<(String, Vec<f64>)> = Vec::new();
    let mut col = |n: &str, values: Vec<f64>| cols.push((format!("body.{n}"), values));
    let fallen = |x: f64| v.fall_at.is_some_and(|fa| x >= fa);
    col("pelvis.tx", t.iter().map(|x| speed * x).collect());
    let height = |x: f64| {
        if fallen(x) {
            0.3
        } else {
            0.94 + 0.02 * (std::f64::consts::TAU * 2.0 * f * x).cos()
        }
    };
    col("pelvis.ty", t.iter().map(|x| height(*x)).collect());
    let vx = |x: f64| match v.freeze {
        Some((on, off, stop)) if (on..off).contains(&x) => speed * (1.0 - (x - on) / stop).max(0.0),
        _ => speed,
    };
    col("pelvis.vx", t.iter().map(|x| vx(*x)).collect());
    // leaning forward 3° on average, ±2° twice per stride
    let tilt = |x: f64| -(3.0 + 2.0 * (std::f64::consts::TAU * 2.0 * f * x).sin()).to_radians();
    col("pelvis.tilt", t.iter().map(|x| tilt(*x)).collect());
    col("harness.force", vec![0.0; t.len()]);
    for (side, shift) in [("r", 0.0), ("l", 0.5)] {
        let fixed = v.left_fixed && side == "l";
        let amp = if v.stiff { 0.1 } else { 1.0 };
        for (k, j) in ["hip", "knee", "ankle"].iter().enumerate() {
            let angle = |x: f64| {
                if fixed {
                    0.0
                } else {
                    (amp * sample(&r.mean[k], phase(x, shift))).to_radians()
                }
            };
            col(
                &format!("joint.{j}_{side}.angle"),
                t.iter().map(|x| angle(*x)).collect(),
            );
            col(&format!("joint.{j}_{side}.limit_torque"), vec![0.0; t.len()]);
        }
        // stance 0–60 % of the cycle: heel loaded 0–30 %, toes 20–60 %
        let p: Vec<f64> = t.iter().map(|x| phase(*x, -shift)).collect();
        let heel_on = |p: f64| !v.tiptoe && !fixed && p < 0.3;
        let toe_on = |p: f64| fixed || (0.2..0.6).contains(&p) || (v.scuff && (0.75..0.77).contains(&p));
        let load = |on: bool| if on { 0.8 * BODY_WEIGHT } else { 0.0 };
        col(
            &format!("foot_{side}.grf.y"),
            p.iter().map(|p| load(heel_on(*p) || toe_on(*p))).collect(),
        );
        // a fixed leg is dragged along at the body's speed; loaded feet slide at `slide`; the
        // sphere centres (markers) also move as the foot rolls over heel and toes, which is no slip
        let still = if fixed { speed } else { v.slide };
        let points: [(&str, &dyn Fn(f64) -> bool); 2] = [("heel", &heel_on), ("toe", &toe_on)];
        for (point, on) in points {
            let signal = |f: &dyn Fn(bool) -> f64| p.iter().map(|p| f(on(*p))).collect::<Vec<f64>>();
            col(&format!("foot_{side}.{point}.force"), signal(&load));
            col(
                &format!("foot_{side}.{point}.contact_vx"),
                signal(&|on| if on { still } else { 0.0 }),
            );
            col(
                &format!("marker.{point}_{side}.vx"),
                signal(&|on| if on { still + 0.1 } else { 2.0 * speed }),
            );
        }
    }
    Signals::from_columns(t, cols).with_body_weight(Some(BODY_WEIGHT))
}

#[test]
fn a_human_like_walk_measures_like_one() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let norms = read_emg_norms(&data("emg_onoff_timing_normative.csv")).unwrap();
    let s = synthetic_walk(1.2, 0.9, 8.0);
    let m = metrics(&s, &r, &norms, 2.0, &[]).unwrap();
    assert!((m.mean_forward_speed - 1.2).abs() < 1e-9);
    assert!(
        m.heel_strikes_right >= 5 && m.heel_strikes_left >= 5 && m.alternating,
        "{m:?}"
    );
    assert!((m.stride_frequency.unwrap() - 0.9).abs() < 0.01);
    assert!((m.stride_length.unwrap() - 1.2 / 0.9).abs() < 0.02);
    assert!((m.stance_percent.unwrap() - 60.0).abs() < 1.0, "{:?}", m.stance_percent);
    assert!(
        (m.double_support_percent.unwrap() - 20.0).abs() < 1.0,
        "{:?}",
        m.double_support_percent
    );
    assert!(m.stance_foot_slip < 1e-12);
    assert!(!m.fell && m.time_survived > 7.9);
    assert!(m.similarity > 0.95, "S_kin {}", m.similarity);
    assert!((m.pelvis_vertical_excursion - 0.04).abs() < 1e-3);
    let lean = m.mean_trunk_lean_deg.unwrap();
    assert!((lean - 3.0).abs() < 0.01, "trunk lean {lean}°");
}

#[test]
fn toes_scuffing_in_swing_are_counted_as_brief_contacts_and_are_no_heel_strikes() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let clean = metrics(&synthetic_walk(1.2, 0.9, 8.0), &r, &[], 2.0, &[]).unwrap();
    let scuff = Variant {
        scuff: true,
        ..Variant::default()
    };
    let scuffing = metrics(&variant_walk(1.2, 0.9, 8.0, scuff), &r, &[], 2.0, &[]).unwrap();
    assert_eq!(clean.brief_foot_contacts, 0);
    // one scuff per stride and foot: 0.9 strides/s over the 6 s window, about 5 per foot
    assert!(
        (10..=11).contains(&scuffing.brief_foot_contacts),
        "{}",
        scuffing.brief_foot_contacts
    );
    assert_eq!(
        (scuffing.heel_strikes_right, scuffing.heel_strikes_left),
        (clean.heel_strikes_right, clean.heel_strikes_left)
    );
}

#[test]
fn standing_still_has_no_strides_and_no_similarity() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let s = synthetic_walk(0.0, 0.0, 6.0);
    let m = metrics(&s, &r, &[], 2.0, &[]).unwrap();
    assert_eq!((m.heel_strikes_right, m.similarity), (0, 0.0));
    assert_eq!(m.mean_forward_speed, 0.0);
}

fn score_of(speed: f64, duration: f64, v: Variant) -> f64 {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    metrics(&variant_walk(speed, 0.9, duration, v), &r, &[], 2.0, &[])
        .unwrap()
        .score
        .total
}

#[test]
fn the_score_ranks_every_known_exploit_far_below_walking() {
    let walk = score_of(1.2, 7.0, Variant::default());
    assert!(walk >= 0.9, "human-like walk {walk}");
    let cases = [
        (
            "forward dive falling at 3 s",
            score_of(
                2.0,
                7.0,
                Variant {
                    fall_at: Some(3.0),
                    ..Variant::default()
                },
            ),
        ),
        (
            "dive falling 0.2 s after the scoring window",
            score_of(
                2.0,
                7.0,
                Variant {
                    fall_at: Some(6.2),
                    ..Variant::default()
                },
            ),
        ),
        (
            "standing still",
            score_of(
                0.0,
                7.0,
                Variant {
                    stiff: true,
                    ..Variant::default()
                },
            ),
        ),
        (
            "tiptoe creeping, sliding feet",
            score_of(
                0.3,
                7.0,
                Variant {
                    tiptoe: true,
                    stiff: true,
                    slide: 0.2,
                    ..Variant::default()
                },
            ),
        ),
        ("stepping backwards", score_of(-0.3, 7.0, Variant::default())),
        (
            "one leg paddling, the other fixed",
            score_of(
                0.8,
                7.0,
                Variant {
                    left_fixed: true,
                    ..Variant::default()
                },
            ),
        ),
    ];
    for (name, s) in &cases {
        eprintln!("{name}: {s:.3}");
        assert!(*s <= 0.2, "{name}: {s}");
    }
    // an early fall stays below anything that does not fall
    let of = |n: &str| cases.iter().find(|c| c.0 == n).unwrap().1;
    assert!(of("forward dive falling at 3 s") < of("tiptoe creeping, sliding feet"));
    // heel strikes that carry the body backwards are worth no more than standing still
    assert!(of("stepping backwards") <= of("standing still"));
}

#[test]
fn moving_on_without_heel_strikes_is_worth_far_more_than_standing_on_the_same_stops() {
    // the survival stage must not pull a search from a shuffle back to standing still
    let of = |speed: f64| {
        let m = orchestrator::metrics::GaitMetrics {
            mean_forward_speed: speed,
            mean_limit_torque: 40.0,
            ..Default::default()
        };
        orchestrator::scores::Score::of(&m, 7.0).total
    };
    let (standing, shuffle) = (of(0.0), of(0.4));
    assert!(
        standing < 0.4 * shuffle,
        "standing {standing} vs shuffling at 0.4 m/s {shuffle}"
    );
    assert!(standing > 0.0, "standing up still beats falling");
}

#[test]
fn a_freeze_scores_in_full_only_if_the_body_stops_within_two_seconds() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let of = |stop: f64| {
        let v = Variant {
            freeze: Some((3.0, 7.0, stop)),
            ..Variant::default()
        };
        metrics(&variant_walk(1.2, 0.9, 12.0, v), &r, &[], 2.0, &[(3.0, 7.0)]).unwrap()
    };
    let (quick, slow, never) = (of(1.5), of(3.0), of(100.0));
    // the 0.5 s mean speed is under 0.1 m/s once the speed is under about 0.1 + 0.25 s of its fall
    let t_quick = quick.freeze_stop_times[0];
    assert!((1.2..1.5).contains(&t_quick), "stops {t_quick} s after the command");
    assert_eq!(quick.score.stop, 1.0);
    let t_slow = slow.freeze_stop_times[0];
    assert!((2.5..3.0).contains(&t_slow), "stops {t_slow} s after the command");
    assert_eq!(slow.score.stop, (2.0 / t_slow).powi(4));
    // the rest of the score is the same walk's
    assert_eq!(slow.score.total, slow.score.stop * quick.score.total);
    // never stopping counts as stopping at the end of the window
    assert_eq!(never.freeze_stop_times, vec![4.0]);
    assert_eq!(never.score.stop, 0.5f64.powi(4));
    // without a freeze window there is no gate
    let no_freeze = metrics(&synthetic_walk(1.2, 0.9, 12.0), &r, &[], 2.0, &[]).unwrap();
    assert!(no_freeze.freeze_stop_times.is_empty());
    assert_eq!(no_freeze.score.stop, 1.0);
}

/// A stepping walk within every limit: 3 strides in a 4 s window, alternating, no fall.
fn walk_within_limits() -> GaitMetrics {
    GaitMetrics {
        window_start: 2.0,
        window_end: 6.0,
        mean_forward_speed: 1.2,
        stride_count: 3.0,
        alternating: true,
        time_survived: 6.0,
        stance_foot_slip: 0.03,
        pelvis_vertical_excursion: 0.05,
        similarity: 0.7,
        ..GaitMetrics::default()
    }
}

#[test]
fn the_similarity_objective_counts_slip_speed_and_excursion_only_past_the_must_hold_limits() {
    let walk = walk_within_limits();
    let of = |objective, m: &GaitMetrics| Score::under(objective, m, 6.0);
    // the gait score pays for any slip, the similarity objective not under 0.05 m/s
    assert_eq!(of(Objective::Score, &walk).slip, 1.0 / (1.0 + 0.6f64.powi(2)));
    let inside = of(Objective::Similarity, &walk);
    assert_eq!((inside.slip, inside.must_hold), (1.0, 1.0));
    assert!((inside.total - (0.1 * 1.0 + 0.2 + 0.7 * 0.7) * of(Objective::Score, &walk).limits).abs() < 1e-12);
    // past each limit by one scale: a factor 1/2
    let past = |m: GaitMetrics| of(Objective::Similarity, &m).total / inside.total;
    let slips = past(GaitMetrics {
        stance_foot_slip: 0.1,
        ..walk.clone()
    });
    let slip_term = 0.7 * 0.7 * 0.5 + 0.3;
    assert!((slips - slip_term / 0.79).abs() < 1e-12, "{slips}");
    assert!(
        (past(GaitMetrics {
            mean_forward_speed: 1.5,
            ..walk.clone()
        }) - 0.5)
            .abs()
            < 1e-12
    );
    assert!(
        (past(GaitMetrics {
            pelvis_vertical_excursion: 0.1,
            ..walk.clone()
        }) - 0.5)
            .abs()
            < 1e-12
    );
    // a run with a freeze window keeps only the slip limit: it stops, and hangs in the harness
    let frozen = GaitMetrics {
        mean_forward_speed: 1.5,
        pelvis_vertical_excursion: 0.1,
        freeze_stop_times: vec![1.5],
        ..walk.clone()
    };
    assert_eq!(of(Objective::Similarity, &frozen).must_hold, 1.0);
    // the gait score is that of the default objective
    assert_eq!(of(Objective::Score, &walk).total, Score::of(&walk, 6.0).total);
    use clap::ValueEnum;
    assert_eq!(Objective::from_str("similarity", false), Ok(Objective::Similarity));
    assert!(Objective::from_str("kinematic", false).is_err());
}

#[test]
fn the_must_hold_objective_scores_a_freeze_by_its_checks_alone() {
    let walk = GaitMetrics {
        window_start: 2.0,
        window_end: 12.0,
        mean_forward_speed: 0.6,
        stride_count: 3.0,
        alternating: true,
        time_survived: 12.0,
        similarity: 0.7,
        ..GaitMetrics::default()
    };
    let holding = FreezeMetrics {
        window: (3.0, 7.0),
        mean_excitation_in_window: 0.03,
        time_to_stop: Some(1.8),
        final_speed: 1.0,
        ..FreezeMetrics::default()
    };
    let frozen = |stop: f64, f: FreezeMetrics| GaitMetrics {
        freeze_stop_times: vec![stop],
        freezes: vec![f],
        ..walk.clone()
    };
    let of = |m: &GaitMetrics| Score::under(Objective::MustHold, m, 13.0).total;
    // every check held with its margin: 1, whatever the walk around it
    assert_eq!(of(&frozen(1.8, holding.clone())), 1.0);
    // each one a scale past its margin: a factor 1/2
    assert!((of(&frozen(2.1, holding.clone())) - 0.5).abs() < 1e-12);
    let loud = FreezeMetrics {
        mean_excitation_in_window: 0.05,
        ..holding.clone()
    };
    assert!((of(&frozen(1.8, loud)) - 0.5).abs() < 1e-12);
    let hanging = FreezeMetrics {
        final_speed: 0.6,
        ..holding.clone()
    };
    assert!((of(&frozen(1.8, hanging)) - 0.5).abs() < 1e-12);
    // a fall at 6.5 s of 13: 0.1 · (1/2)³
    let fell = GaitMetrics {
        fell: true,
        time_survived: 6.5,
        ..frozen(1.8, holding.clone())
    };
    assert!((of(&fell) - 0.0125).abs() < 1e-12);
    // a freeze window without the CPG's signals holds nothing
    assert_eq!(
        of(&GaitMetrics {
            freeze_stop_times: vec![1.8],
            ..walk.clone()
        }),
        0.0
    );
    // a walk scores as under the similarity objective
    assert_eq!(of(&walk), Score::under(Objective::Similarity, &walk, 13.0).total);
    use clap::ValueEnum;
    assert_eq!(Objective::from_str("must-hold", false), Ok(Objective::MustHold));
}

#[test]
fn the_standing_freeze_objective_asks_for_a_body_that_stops_stands_on_its_feet_and_walks_again() {
    let standing = FreezeMetrics {
        window: (3.0, 7.0),
        mean_excitation_in_window: 0.2,
        time_to_stop: Some(1.2),
        final_speed: 1.0,
        standing_harness_share: Some(0.05),
        standing_feet_motion: Some(0.01),
        ..FreezeMetrics::default()
    };
    let frozen = |stop: f64, f: FreezeMetrics| GaitMetrics {
        window_start: 2.0,
        window_end: 12.0,
        time_survived: 12.0,
        freeze_stop_times: vec![stop],
        freezes: vec![f],
        ..GaitMetrics::default()
    };
    let of = |m: &GaitMetrics| Score::under(Objective::StandingFreeze, m, 12.0).total;
    // every check held with its margin
    assert_eq!(of(&frozen(1.2, standing.clone())), 1.0);
    // with effort, a posture stiffened by every muscle at once, or leaning on the joint stops,
    // is worth half; without, the same
    let with_effort = |m: &GaitMetrics| Score::under(Objective::StandingFreezeEffort, m, 12.0).total;
    assert_eq!(with_effort(&frozen(1.2, standing.clone())), 1.0);
    let stiff = FreezeMetrics {
        mean_excitation_in_window: 0.45,
        ..standing.clone()
    };
    let half = 0.1 + 0.9 * 0.5;
    assert!(
        (with_effort(&frozen(1.2, stiff.clone())) - half).abs() < 1e-12,
        "co-contracting"
    );
    assert_eq!(of(&frozen(1.2, stiff)), 1.0);
    let propped = GaitMetrics {
        mean_limit_torque: 30.0,
        ..frozen(1.2, standing.clone())
    };
    assert!((with_effort(&propped) - half).abs() < 1e-12, "on the joint stops");
    assert_eq!(of(&propped), 1.0);
    // each check one scale past its margin halves the part above the 0.1 a survivor gets
    assert!((of(&frozen(1.9, standing.clone())) - half).abs() < 1e-12, "slow stop");
    let hanging = FreezeMetrics {
        standing_harness_share: Some(0.17),
        ..standing.clone()
    };
    assert!(
        (of(&frozen(1.2, hanging)) - half).abs() < 1e-12,
        "hanging in the harness"
    );
    let shuffling = FreezeMetrics {
        standing_feet_motion: Some(0.065),
        ..standing.clone()
    };
    assert!((of(&frozen(1.2, shuffling)) - half).abs() < 1e-12, "feet moving");
    let stuck = FreezeMetrics {
        final_speed: 0.65,
        ..standing.clone()
    };
    // the restart is three quarters of the part above 0.1: half a restart leaves 5/8 of it
    assert!(
        (of(&frozen(1.2, stuck)) - (0.1 + 0.9 * 0.625)).abs() < 1e-12,
        "no restart"
    );
    // a fall in the window scores by the time it came alone: at 6 s of 12, 0.1 · (1/2)³
    let fell = GaitMetrics {
        fell: true,
        time_survived: 6.0,
        ..frozen(1.2, standing.clone())
    };
    assert!((of(&fell) - 0.0125).abs() < 1e-12);
    // a fall at the restart keeps the stand's quarter, and beats stepping on through the freeze
    let fell_at_restart = GaitMetrics {
        fell: true,
        time_survived: 8.0,
        ..frozen(1.2, standing.clone())
    };
    assert!((of(&fell_at_restart) - (0.1 + 0.9 * 0.25)).abs() < 1e-12);
    let stepping_on = FreezeMetrics {
        time_to_stop: None,
        standing_feet_motion: Some(3.8),
        ..standing.clone()
    };
    assert!(of(&frozen(4.0, stepping_on)) < of(&fell_at_restart));
    // a window without the harness or feet signals holds nothing
    let blind = FreezeMetrics {
        standing_feet_motion: None,
        ..standing.clone()
    };
    assert_eq!(of(&frozen(1.2, blind)), 0.1);
    use clap::ValueEnum;
    assert_eq!(
        Objective::from_str("standing-freeze", false),
        Ok(Objective::StandingFreeze)
    );
    assert_eq!(
        Objective::from_str("standing-freeze-effort", false),
        Ok(Objective::StandingFreezeEffort)
    );
    // flat-footed: a stand on the toes (heels 5 cm up, one scale past the 2 cm) is worth half,
    // only under the flat objective; without the heel signals it holds nothing
    let flat = |m: &GaitMetrics| Score::under(Objective::StandingFreezeFlat, m, 12.0).total;
    let heels_down = FreezeMetrics {
        standing_heel_lift: Some(0.01),
        ..standing.clone()
    };
    assert_eq!(flat(&frozen(1.2, heels_down.clone())), 1.0);
    let on_toes = FreezeMetrics {
        standing_heel_lift: Some(0.05),
        ..standing.clone()
    };
    assert!(
        (flat(&frozen(1.2, on_toes.clone())) - half).abs() < 1e-12,
        "on its toes"
    );
    assert_eq!(with_effort(&frozen(1.2, on_toes)), 1.0);
    assert_eq!(flat(&frozen(1.2, standing.clone())), 0.1, "no heel signals");
    assert_eq!(
        Objective::from_str("standing-freeze-flat", false),
        Ok(Objective::StandingFreezeFlat)
    );
    // stand and go: a restart that falls ranks by how far it walked (T − off = 5 s, so 0.85 m/s
    // walks 4.25 m), always below one that walks on; under the others a fall is a fall
    let go = |m: &GaitMetrics| Score::under(Objective::StandAndGo, m, 12.0).total;
    let stepping = FreezeMetrics {
        first_heel_strike_after: Some(1.4),
        ..standing.clone()
    };
    assert_eq!(go(&frozen(1.2, stepping.clone())), 1.0);
    // and by how soon it stepped: one scale late (1.7 s) halves the restart; no step at all
    // counts the 5 s left
    let stepped_at = |t: Option<f64>| {
        go(&frozen(
            1.2,
            FreezeMetrics {
                first_heel_strike_after: t,
                ..standing.clone()
            },
        ))
    };
    assert!((stepped_at(Some(1.7)) - (0.1 + 0.9 * (0.25 + 0.75 * 0.5))).abs() < 1e-12);
    assert_eq!(stepped_at(None), stepped_at(Some(5.0)));
    assert_eq!(
        of(&frozen(1.2, standing.clone())),
        of(&frozen(1.2, stepping.clone())),
        "only a start is timed"
    );
    let walked = |d: f64| GaitMetrics {
        fell: true,
        time_survived: 10.0,
        ..frozen(
            1.2,
            FreezeMetrics {
                travel_after: d,
                ..stepping.clone()
            },
        )
    };
    let expect = |d: f64| 0.1 + 0.9 * (0.25 + 0.75 * 0.5 * (d / 4.25_f64).clamp(0.0, 1.0));
    for d in [-0.3, 0.0, 1.0, 2.125, 9.0] {
        assert!((go(&walked(d)) - expect(d)).abs() < 1e-12, "{d} m: {}", go(&walked(d)));
    }
    assert!(go(&walked(1.0)) > go(&walked(0.2)));
    assert!(go(&walked(9.0)) < go(&frozen(1.2, stepping.clone())));
    assert_eq!(with_effort(&walked(2.0)), with_effort(&walked(0.0)));
    assert_eq!(Objective::from_str("stand-and-go", false), Ok(Objective::StandAndGo));
}

/// What a freeze's metrics need of a run beside what a test sets: the 16 CPG excitations at 0.1
/// and the pelvis standing still (`body.pelvis.vx` 0).
fn freeze_columns(t: &[f64]) -> Vec<(String, Vec<f64>)> {
    let mut cols: Vec<(String, Vec<f64>)> = ["r", "l"]
        .iter()
        .flat_map(|side| ["hip1", "hip2", "knee", "ankle"].map(move |c| (side, c)))
        .flat_map(|(side, c)| ["flex", "ext"].map(move |h| format!("cpg.{side}.{c}.{h}.excitation")))
        .map(|n| (n, vec![0.1; t.len()]))
        .collect();
    cols.push(("body.pelvis.vx".into(), vec![0.0; t.len()]));
    cols
}

#[test]
fn a_restart_s_travel_is_the_pelvis_travel_from_the_window_s_end() {
    use orchestrator::metrics::freeze_metrics;
    let t: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
    let (on, off) = (0.0, 4.0);
    // stands at 0.5 m, walks off at 0.9 m/s from 4 s; the run ends (or falls) at 9.99 s
    let tx: Vec<f64> = t.iter().map(|&t| 0.5 + 0.9 * (t - off).max(0.0)).collect();
    let mut cols = freeze_columns(&t);
    cols.push(("body.pelvis.tx".into(), tx));
    let f = freeze_metrics(&Signals::from_columns(t.clone(), cols.clone()), (on, off)).unwrap();
    assert!((f.travel_after - 0.9 * 5.99).abs() < 1e-9, "{}", f.travel_after);
    assert_eq!(f.first_heel_strike_after, None, "no feet, no step");
    // the left foot stands, lifts at 4.5 s and strikes with its heel at 5.2 s; the right stands on
    let weight = 700.0;
    let foot = |lift: Option<(f64, f64)>| -> Vec<f64> {
        t.iter()
            .map(|&x| match lift {
                Some((up, down)) if x >= up && x < down => 0.0,
                _ => 0.5 * weight,
            })
            .collect()
    };
    let mut feet = cols.clone();
    for (side, lift) in [("r", None), ("l", Some((4.5, 5.2)))] {
        feet.push((format!("body.foot_{side}.heel.force"), foot(lift)));
        feet.push((format!("body.foot_{side}.toe.force"), foot(lift)));
    }
    let mut stepping = Signals::from_columns(t.clone(), feet);
    stepping.body_weight = Some(weight);
    let step = freeze_metrics(&stepping, (on, off))
        .unwrap()
        .first_heel_strike_after
        .unwrap();
    assert!((step - 1.2).abs() < 1e-9, "{step} s");
    // a run that ends before the window does has walked nothing after it
    let short = freeze_metrics(&Signals::from_columns(t, cols), (on, 12.0)).unwrap();
    assert_eq!(short.travel_after, 0.0);
}

#[test]
fn the_checks_objective_scores_a_walk_by_its_must_holds_alone() {
    // a walk inside every limit with a margin
    let walk = GaitMetrics {
        mean_harness_share_of_body_weight: 0.1,
        similarity: 0.78,
        ..walk_within_limits()
    };
    let of = |m: &GaitMetrics| Score::under(Objective::Checks, m, 7.0).total;
    assert_eq!(of(&walk), 1.0);
    // a better S_kin buys nothing more
    assert_eq!(
        of(&GaitMetrics {
            similarity: 0.9,
            ..walk.clone()
        }),
        1.0
    );
    // each check one scale past its margin: a factor 1/2
    let half = |m: GaitMetrics| assert!((of(&m) - 0.5).abs() < 1e-12, "{m:?}: {}", of(&m));
    half(GaitMetrics {
        similarity: 0.74,
        ..walk.clone()
    });
    half(GaitMetrics {
        mean_forward_speed: 1.5,
        ..walk.clone()
    });
    half(GaitMetrics {
        mean_forward_speed: 0.7,
        ..walk.clone()
    });
    half(GaitMetrics {
        stance_foot_slip: 0.055,
        ..walk.clone()
    });
    half(GaitMetrics {
        pelvis_vertical_excursion: 0.085,
        ..walk.clone()
    });
    half(GaitMetrics {
        mean_harness_share_of_body_weight: 0.3,
        ..walk.clone()
    });
    // too few strides, or not alternating: g_steps
    let steps = Score::of(
        &GaitMetrics {
            alternating: false,
            ..walk.clone()
        },
        7.0,
    )
    .steps;
    assert_eq!(
        of(&GaitMetrics {
            alternating: false,
            ..walk.clone()
        }),
        steps
    );
    assert!(steps < 0.5);
    // a fall: the gait score's survival
    let fell = GaitMetrics {
        fell: true,
        time_survived: 3.5,
        ..walk.clone()
    };
    assert!((of(&fell) - 0.1 * 0.125).abs() < 1e-12);
    // a freeze scores its checks as under must-hold
    let frozen = GaitMetrics {
        freeze_stop_times: vec![1.8],
        freezes: vec![FreezeMetrics {
            window: (3.0, 7.0),
            mean_excitation_in_window: 0.03,
            time_to_stop: Some(1.8),
            final_speed: 0.6,
            ..FreezeMetrics::default()
        }],
        ..walk.clone()
    };
    assert_eq!(of(&frozen), Score::under(Objective::MustHold, &frozen, 7.0).total);
    use clap::ValueEnum;
    assert_eq!(Objective::from_str("checks", false), Ok(Objective::Checks));
}

#[test]
fn a_harness_transient_at_the_start_is_no_fall_but_a_sustained_load_is() {
    use orchestrator::events::FallWatch;
    let bw = BODY_WEIGHT;
    let fell_at = |load: &dyn Fn(f64) -> f64| {
        let mut w = FallWatch::new(0.95, &[], BODY_WEIGHT);
        (0..2000).map(|k| k as f64 * 1e-3).find(|&t| w.push(t, 0.95, load(t)))
    };
    // the whole body weight for 0.2 s after the start, then nothing
    assert_eq!(fell_at(&|t| if t < 0.2 { bw } else { 0.0 }), None);
    // 60 % of it from 1 s on: a fall once the 0.5 s mean passes half the weight
    let t = fell_at(&|t| if t >= 1.0 { 0.6 * bw } else { 0.0 }).unwrap();
    assert!((1.4..1.5).contains(&t), "fell at {t}");
    // the pelvis below 70 % of its start height is a fall at once
    let mut w = FallWatch::new(0.95, &[], BODY_WEIGHT);
    assert!(w.push(0.0, 0.6, 0.0));
    // a hold window (a commanded freeze) lets the harness carry the body, until 1 s after it
    let held_until = |load: f64| {
        let mut w = FallWatch::new(0.95, &[(1.0, 3.0)], BODY_WEIGHT);
        (0..6000)
            .map(|k| k as f64 * 1e-3)
            .find(|&t| w.push(t, 0.95, if t >= 1.0 { load } else { 0.0 }))
    };
    let t = held_until(bw).unwrap();
    assert!((4.0..4.01).contains(&t), "fell at {t}");
    let mut w = FallWatch::new(0.95, &[(1.0, 3.0)], BODY_WEIGHT);
    assert!(!w.push(0.0, 0.95, 0.0));
    assert!(w.push(2.0, 0.6, bw), "the pelvis rule still holds in a hold window");
}

#[test]
fn a_faster_stride_scores_more_before_it_fits_another_heel_strike_into_the_window() {
    // 4 s window: at 0.5 and 0.6 strides/s each leg strikes twice in it, at 0.75 three times
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let at = |f: f64| metrics(&synthetic_walk(0.8, f, 6.0), &r, &[], 2.0, &[]).unwrap();
    let (slow, faster, fast) = (at(0.5), at(0.6), at(0.76));
    assert_eq!(
        (
            slow.heel_strikes_right.min(slow.heel_strikes_left),
            faster.heel_strikes_right.min(faster.heel_strikes_left)
        ),
        (2, 2)
    );
    assert!((slow.stride_count - 2.0).abs() < 0.01, "{}", slow.stride_count);
    assert!((faster.stride_count - 2.4).abs() < 0.01, "{}", faster.stride_count);
    assert!(faster.score.steps > 1.4 * slow.score.steps);
    assert_eq!(fast.score.steps, 1.0);
}

#[test]
fn two_strikes_close_together_count_at_most_half_a_strike_more() {
    use orchestrator::events::stride_count;
    assert_eq!(stride_count(&[], 4.0), 0.0);
    assert_eq!(stride_count(&[2.5], 4.0), 1.0);
    assert_eq!(stride_count(&[2.5, 4.5], 4.0), 2.0);
    assert_eq!(stride_count(&[2.5, 2.8], 4.0), 2.5);
}

#[test]
fn a_longer_window_asks_the_same_stride_rate() {
    // 0.6 strides/s falls short of the 0.75 the score asks, over 4 s as over 8 s
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let steps = |duration: f64| {
        metrics(&synthetic_walk(0.8, 0.6, duration), &r, &[], 2.0, &[])
            .unwrap()
            .score
            .steps
    };
    let (short, long) = (steps(6.0), steps(10.0));
    assert!((short - 0.64).abs() < 0.02, "{short}");
    assert!((long - short).abs() < 0.02, "4 s {short} vs 8 s {long}");
}

#[test]
fn loads_are_judged_against_the_weight_of_the_body_that_walked() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let walk = synthetic_walk(1.2, 0.9, 8.0);
    let own = metrics(&walk, &r, &[], 2.0, &[]).unwrap();
    assert!(own.heel_strikes_right >= 5, "{}", own.heel_strikes_right);
    // the same forces under a body twenty times heavier never pass 5 % of its weight
    let heavy = metrics(&walk.with_body_weight(Some(20.0 * BODY_WEIGHT)), &r, &[], 2.0, &[]).unwrap();
    assert_eq!(heavy.heel_strikes_right, 0);
    // signals that do not say their body's weight give no gait metrics
    let unknown = synthetic_walk(1.2, 0.9, 8.0).with_body_weight(None);
    assert!(metrics(&unknown, &r, &[], 2.0, &[]).is_none());
}

#[test]
fn the_cost_of_transport_is_power_per_kg_and_metre() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let walk = synthetic_walk(1.2, 0.9, 8.0);
    let n = walk.time.len();
    let weight = walk.body_weight.unwrap();
    let with_power = walk
        .with_column("body.metabolics.power", vec![300.0; n])
        .with_column("body.metabolics.muscle_power", vec![210.0; n]);
    let m = metrics(&with_power, &r, &[], 2.0, &[]).unwrap();
    let mass = weight / orchestrator::signals::STANDARD_GRAVITY;
    let per = mass * m.mean_forward_speed;
    assert_eq!(m.metabolic_power, Some(300.0));
    assert!((m.cost_of_transport.unwrap() - 300.0 / per).abs() < 1e-12);
    assert!((m.net_cost_of_transport.unwrap() - 210.0 / per).abs() < 1e-12);
    // a body that reports no energetics has none
    let none = metrics(&synthetic_walk(1.2, 0.9, 8.0), &r, &[], 2.0, &[]).unwrap();
    assert_eq!((none.metabolic_power, none.cost_of_transport), (None, None));
}

#[test]
fn joint_work_per_stride_splits_positive_and_negative_power() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let walk = synthetic_walk(1.2, 0.9, 8.0);
    let t = walk.time.clone();
    // 10 W generated at the right hip; the right knee absorbing 20 W in every other second
    let knee: Vec<f64> = t
        .iter()
        .map(|x| if (*x as i64) % 2 == 0 { -20.0 } else { 0.0 })
        .collect();
    let with = walk
        .with_column("body.joint.hip_r.power", vec![10.0; t.len()])
        .with_column("body.joint.knee_r.power", knee);
    let m = metrics(&with, &r, &[], 2.0, &[]).unwrap();
    let stride = m.stride_time.unwrap();
    let of = |j: &str| m.joint_work.iter().find(|w| w.joint == j).unwrap().clone();
    let hip = of("hip_r");
    assert!(
        (hip.positive - 10.0 * stride).abs() < 0.01 * 10.0 * stride,
        "{hip:?} stride {stride}"
    );
    assert_eq!(hip.negative, 0.0);
    let knee = of("knee_r");
    assert_eq!(knee.positive, 0.0);
    // half the window at −20 W: −10 W on average
    assert!((knee.negative + 10.0 * stride).abs() < 0.05 * 10.0 * stride, "{knee:?}");
    // joints without a power signal are left out
    assert!(m.joint_work.iter().all(|w| w.joint == "hip_r" || w.joint == "knee_r"));
}

#[test]
fn the_vertical_ground_force_shows_its_humps_and_dip() {
    let r = Reference::read(&data("kinematics_winter_normal_cadence.csv")).unwrap();
    let walk = synthetic_walk(1.2, 0.9, 8.0);
    let bw = walk.body_weight.unwrap();
    let strikes = orchestrator::events::heel_strikes(
        &walk.time,
        walk.get("body.foot_r.heel.force").unwrap(),
        walk.get("body.foot_r.toe.force").unwrap(),
        bw,
    );
    // a human-like stance: loading hump 1.15, dip 0.75, push-off hump 1.1, swing unloaded
    let shape = [
        (0.0, 0.0),
        (0.15, 1.15),
        (0.32, 0.75),
        (0.5, 1.1),
        (0.62, 0.0),
        (1.0, 0.0),
    ];
    let at = |phase: f64| {
        let k = shape.iter().position(|p| p.0 > phase).unwrap_or(shape.len() - 1).max(1);
        let ((x0, y0), (x1, y1)) = (shape[k - 1], shape[k]);
        y0 + (y1 - y0) * (phase - x0) / (x1 - x0)
    };
    let fy: Vec<f64> = walk
        .time
        .iter()
        .map(|t| match strikes.windows(2).find(|w| *t >= w[0] && *t < w[1]) {
            Some(w) => bw * at((t - w[0]) / (w[1] - w[0])),
            None => 0.0,
        })
        .collect();
    let m = metrics(&walk.with_column("body.foot_r.grf.y", fy), &r, &[], 2.0, &[]).unwrap();
    let g = m.vertical_grf.expect("a vertical force profile");
    for (what, got, want) in [
        ("peak", g.peak, 1.15),
        ("first hump", g.first_hump, 1.15),
        ("dip", g.mid_stance_dip, 0.75),
        ("second hump", g.second_hump, 1.1),
    ] {
        assert!((got - want).abs() < 0.03, "{what}: {got} (want {want})");
    }
}

/// A run that fell at `t` s after `progress` m of forward travel and `strikes` heel strikes
/// (alternating if any), leaning on the joint stops with `limit_torque` N·m.
fn fell_at(t: f64, progress: f64, strikes: usize, limit_torque: f64) -> orchestrator::metrics::GaitMetrics {
    orchestrator::metrics::GaitMetrics {
        fell: true,
        time_survived: t,
        progress,
        run_heel_strikes: strikes,
        run_alternating: strikes > 0,
        mean_limit_torque: limit_torque,
        ..Default::default()
    }
}

#[test]
fn the_seed_objective_ranks_by_how_far_a_falling_controller_got() {
    use orchestrator::metrics::GaitMetrics;
    let fell_at = |t: f64, progress: f64, strikes: usize| fell_at(t, progress, strikes, 100.0);
    let of = |m: &GaitMetrics| Score::under(Objective::Seed, m, 7.0).total;
    let (early, later) = (of(&fell_at(0.7, 0.0, 0)), of(&fell_at(2.0, 0.0, 0)));
    // the gait score gives both nothing to climb; the seed objective a slope
    assert!(Score::under(Objective::Score, &fell_at(2.0, 0.0, 0), 7.0).total < 1e-3);
    assert!(early < later, "falling at 0.7 s {early}, at 2 s {later}");
    let standing = of(&GaitMetrics {
        time_survived: 7.0,
        mean_limit_torque: 100.0,
        ..Default::default()
    });
    let dive = of(&fell_at(1.0, 1.0, 0));
    let stepped = of(&fell_at(3.0, 3.0, 2));
    // travel counts as far as it is stepped: a metre's dive is worth less than standing, three
    // stepped metres more
    assert!(
        dive < standing && standing < stepped,
        "dive {dive}, standing {standing}, 3-s walk {stepped}"
    );
    // leaning on the joint stops halves the score at 150 N·m
    let propped = of(&GaitMetrics {
        mean_limit_torque: 450.0,
        ..fell_at(3.0, 3.0, 2)
    });
    assert!(propped < 0.2 * stepped);
    // hanging in the harness past 40 % of the body weight costs most of it
    let hanging = of(&GaitMetrics {
        mean_harness_share_of_body_weight: 0.45,
        ..fell_at(3.0, 3.0, 2)
    });
    assert!(hanging < 0.25 * stepped);
}

#[test]
fn the_physiological_objective_ranks_a_candidate_that_does_not_walk_by_how_far_it_walked() {
    use orchestrator::metrics::GaitMetrics;
    let fell_at = |t: f64, progress: f64, strikes: usize| fell_at(t, progress, strikes, 20.0);
    let of = |m: &GaitMetrics| Score::under(Objective::Physiological, m, 11.0).total;
    let stood = GaitMetrics {
        time_survived: 11.0,
        mean_limit_torque: 20.0,
        ..Default::default()
    };
    let standing = of(&stood);
    let (short, far) = (of(&fell_at(3.0, 2.5, 2)), of(&fell_at(5.0, 5.0, 5)));
    // standing still walked nowhere: it ranks below any stepped travel (under the gait score it
    // ranks above a walk that fell, and a search from a falling start ends standing)
    assert!(
        standing < short && short < far,
        "standing {standing}, 2.5 m {short}, 5 m {far}"
    );
    assert!(
        Score::under(Objective::Score, &fell_at(3.0, 2.5, 2), 11.0).total
            < Score::under(Objective::Score, &stood, 11.0).total
    );
    // travel counts as far as it is stepped: the same metres dived without a step count less
    assert!(of(&fell_at(3.0, 2.5, 0)) < short);
}

#[test]
fn the_physiological_objective_wants_every_muscle_group_timed_and_none_saturated() {
    use orchestrator::metrics::{GaitMetrics, GroupTiming, EMG_GROUPS};
    use orchestrator::scores::physiological;
    let with = |balanced: [f64; 7], above_half: [f64; 7]| GaitMetrics {
        emg_groups: EMG_GROUPS
            .iter()
            .enumerate()
            .map(|(k, (group, _))| GroupTiming {
                group: group.to_string(),
                balanced: balanced[k],
                above_half: above_half[k],
            })
            .collect(),
        ..Default::default()
    };
    let factors = |m: &GaitMetrics| {
        let (_, _, timing, saturation, _) = physiological(m);
        (timing, saturation)
    };
    let calm = [0.2; 7];
    // one group left at 0.5 (silent or always on) is not bought by the others' 0.9: the mean of
    // the agreements (0.84) would rank it above every group at 0.8
    let (one_off, _) = factors(&with([0.5, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9], calm));
    let (all_met, _) = factors(&with([0.8; 7], calm));
    assert!(
        one_off < all_met && all_met == 1.0,
        "one at 0.5: {one_off}, all at 0.8: {all_met}"
    );
    // a tibialis anterior above 1/2 through the whole cycle costs, one at 40 % does not
    let mut ta_on = calm;
    ta_on[2] = 1.0;
    let (_, saturated) = factors(&with([0.8; 7], ta_on));
    let (_, at_limit) = factors(&with([0.8; 7], [0.4; 7]));
    assert!(
        saturated < 0.7 && at_limit == 1.0,
        "TA always on: {saturated}, all at 40 %: {at_limit}"
    );
    // no activation outputs: the factors rank nothing (timing as if silent, saturation 1)
    let (none_timing, none_saturation) = factors(&GaitMetrics::default());
    assert!(none_timing < 1.0 && none_saturation == 1.0);
}

/// Pelvis signals of a walk whose speed follows `v(t)` (1 ms samples to `duration`).
fn walk_at(v: impl Fn(f64) -> f64, duration: f64) -> Signals {
    let dt = 1e-3;
    let t: Vec<f64> = (0..=(duration / dt).round() as usize).map(|k| k as f64 * dt).collect();
    let vx: Vec<f64> = t.iter().map(|&x| v(x)).collect();
    let mut tx = vec![0.0];
    for w in vx.windows(2) {
        tx.push(tx.last().unwrap() + 0.5 * (w[0] + w[1]) * dt);
    }
    Signals::from_columns(t, vec![("body.pelvis.tx".into(), tx), ("body.pelvis.vx".into(), vx)])
}

#[test]
fn a_requested_speed_is_judged_by_the_speed_reached_and_how_soon_it_stays_within_its_band() {
    use orchestrator::metrics::speed_tracking;
    use orchestrator::scenario::SpeedRequest;
    let requests = [
        SpeedRequest {
            from: 0.0,
            to: 10.0,
            speed: 0.8,
        },
        SpeedRequest {
            from: 10.0,
            to: 20.0,
            speed: 1.3,
        },
    ];
    // 0.8 m/s, then a ramp to 1.3 over 10–11.5 s
    let ramp = |x: f64| 0.8 + 0.5 * ((x - 10.0) / 1.5).clamp(0.0, 1.0);
    let got = speed_tracking(&walk_at(ramp, 20.0), &requests);
    assert_eq!(got.len(), 2);
    assert!((got[0].reached.unwrap() - 0.8).abs() < 1e-9);
    assert_eq!(got[0].time_to_reach, Some(0.0));
    assert!((got[1].reached.unwrap() - 1.3).abs() < 1e-9);
    // the 1-s centred average comes within 0.1 m/s of 1.3 as the ramp passes 1.2 (at 1.2 s)
    let reach = got[1].time_to_reach.unwrap();
    assert!((1.15..1.4).contains(&reach), "{reach}");
    // a walk that keeps its 0.8 m/s: the step is never reached
    let flat = speed_tracking(&walk_at(|_| 0.8, 20.0), &requests);
    assert!((flat[1].reached.unwrap() - 0.8).abs() < 1e-9);
    assert_eq!(flat[1].time_to_reach, None);
    // the reached speed is the mean over the last half (at most 10 s): a slow start is not held
    // against a long request
    let long = [SpeedRequest {
        from: 0.0,
        to: 30.0,
        speed: 1.0,
    }];
    let start = speed_tracking(&walk_at(|x| (x / 5.0).min(1.0), 30.0), &long);
    assert!((start[0].reached.unwrap() - 1.0).abs() < 1e-9);
    assert!((start[0].time_to_reach.unwrap() - 4.5).abs() < 0.1);
    // a run that ended before a request did has reached nothing
    let short = speed_tracking(&walk_at(ramp, 15.0), &requests);
    assert!(short[0].reached.is_some());
    assert_eq!((short[1].reached, short[1].time_to_reach), (None, None));
}

#[test]
fn the_speed_tracking_objective_asks_for_every_requested_speed_reached_in_time() {
    use orchestrator::metrics::SpeedTracking;
    let request = |from: f64, requested: f64, reached: f64, time_to_reach: Option<f64>| SpeedTracking {
        from,
        to: from + 10.0,
        requested,
        reached: Some(reached),
        time_to_reach,
    };
    let run = |tracking: Vec<SpeedTracking>| GaitMetrics {
        window_start: 2.0,
        window_end: 20.0,
        time_survived: 20.0,
        speed_tracking: tracking,
        ..GaitMetrics::default()
    };
    let of = |m: &GaitMetrics| Score::under(Objective::SpeedTracking, m, 20.0).total;
    // both requests reached, the step within 2.5 s
    let good = run(vec![
        request(0.0, 0.8, 0.85, Some(6.0)),
        request(10.0, 1.3, 1.27, Some(2.0)),
    ]);
    assert_eq!(of(&good), 1.0);
    // one scale past a margin halves the part above a survivor's 0.1
    let half = 0.1 + 0.9 * 0.5;
    let off = run(vec![
        request(0.0, 0.8, 0.98, Some(6.0)),
        request(10.0, 1.3, 1.27, Some(2.0)),
    ]);
    assert!((of(&off) - half).abs() < 1e-12, "off by 0.18 m/s");
    let late = run(vec![
        request(0.0, 0.8, 0.85, Some(6.0)),
        request(10.0, 1.3, 1.27, Some(4.5)),
    ]);
    assert!((of(&late) - half).abs() < 1e-12, "the step reached after 4.5 s");
    // a step never reached counts its whole length: (10 − 2.5)/2 scales past the margin
    let never = run(vec![request(0.0, 0.8, 0.85, Some(6.0)), request(10.0, 1.3, 1.27, None)]);
    assert!((of(&never) - (0.1 + 0.9 / (1.0 + 3.75f64.powi(2)))).abs() < 1e-12);
    // the harness must stay slack and the feet must not slip
    let hanging = GaitMetrics {
        mean_harness_share_of_body_weight: 0.02,
        ..good.clone()
    };
    assert!((of(&hanging) - half).abs() < 1e-12);
    let slipping = GaitMetrics {
        stance_foot_slip: 0.1,
        ..good.clone()
    };
    assert!((of(&slipping) - half).abs() < 1e-12);
    // a fall scores by the time it came: at 10 s of 20, 0.1 · (1/2)³
    let fell = GaitMetrics {
        fell: true,
        time_survived: 10.0,
        ..good.clone()
    };
    assert!((of(&fell) - 0.0125).abs() < 1e-12);
    use clap::ValueEnum;
    assert_eq!(
        Objective::from_str("speed-tracking", false),
        Ok(Objective::SpeedTracking)
    );
}

#[test]
fn a_freeze_on_tiptoe_shows_its_higher_heel_lifted_above_where_the_heels_struck() {
    use orchestrator::metrics::{freeze_metrics, STANDING_AFTER};
    let t: Vec<f64> = (0..1200).map(|i| i as f64 * 0.01).collect();
    let (on, off) = (3.0, 7.0);
    // walking heels strike at 3 cm; while frozen the right heel stands 10 cm up, the left 2 cm
    let heel = |up: f64| -> Vec<f64> {
        t.iter()
            .map(|&t| {
                if (on..off).contains(&t) {
                    0.03 + up
                } else {
                    0.03 + 0.05 * (t * 6.0).sin().abs()
                }
            })
            .collect()
    };
    let mut cols = freeze_columns(&t);
    cols.push(("body.pelvis.tx".into(), vec![0.0; t.len()]));
    cols.push(("body.marker.heel_r.y".into(), heel(0.10)));
    let without_left = Signals::from_columns(t.clone(), cols.clone());
    assert_eq!(
        freeze_metrics(&without_left, (on, off)).unwrap().standing_heel_lift,
        None
    );
    cols.push(("body.marker.heel_l.y".into(), heel(0.02)));
    let f = freeze_metrics(&Signals::from_columns(t.clone(), cols), (on, off)).unwrap();
    let lift = f.standing_heel_lift.unwrap();
    assert!(
        (lift - 0.10).abs() < 1e-12,
        "{lift} m, from {} s on",
        on + STANDING_AFTER
    );
}
