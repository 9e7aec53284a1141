//! The robustness report (`gait robustness`): one scenario run again under what a gait must
//! survive, each trial one episode stopped at its first fall:
//! - **value draws**: every number of the scenario's `cpg` parameter set moved by its own random
//!   share, uniform in ±size (draws from their own seed stream, so no search's fixed perturbations
//!   are among them: out of sample);
//! - **pushes**: ±`push` N at the pelvis for 0.2 s, forward and backward, at 8 phases of the
//!   nominal run's right stride from its first right heel strike after 4 s;
//! - **ground steps**: the ground up or down by `step` m, 0.5 m ahead of where the pelvis was at 4 s;
//! - **body**: total mass and muscle strength ×0.9 and ×1.1;
//! - **harness** (`--harness`, for a freeze): the 16 harness settings issue 23's freeze must
//!   restart in, [`HARNESS_DROPS`] × [`HARNESS_STIFFNESSES`] × [`HARNESS_BRAKES`].
//!
//! A trial walked when it did not fall within the scenario's duration; a harness trial when it
//! also walked at [`must_hold::standing::RESTART_SPEED`] or faster over its last 3 s (a body
//! hanging in the harness did not restart).

use crate::episode::{settings, Episode, EpisodeOptions, NoSink, Outcome};
use crate::install::Setup;
use crate::master::InitialInputs;
use crate::metrics::{scenario_metrics, Reference};
use crate::scenario::{Scenario, Schedule, ScheduleKind};
use crate::scores::must_hold;
use crate::signals::Signals;
use crate::ssd::SystemStructure;
use crate::ssv::ParameterSet;
use crate::system::System;
use crate::values::Written;
use crate::workers::on_workers;
use std::path::{Path, PathBuf};

/// What the report varies, and where it runs.
#[derive(Debug, Clone)]
pub struct RobustnessOptions {
    pub setup: Setup,
    /// value draws per size
    pub draws: usize,
    /// shares by which each value moves (uniform in ±size)
    pub sizes: Vec<f64>,
    /// push force (N), held 0.2 s
    pub push: f64,
    /// ground step height (m)
    pub step: f64,
    /// also the 16 harness settings of a freeze's restart
    pub harness: bool,
    pub workers: usize,
}

/// The harness settings a freeze must restart in (issue 23): the slack before it engages (m),
/// its stiffness (N/m) and the trolley's brake (friction coefficient).
pub const HARNESS_DROPS: [f64; 4] = [0.01, 0.015, 0.025, 0.05];
pub const HARNESS_STIFFNESSES: [f64; 2] = [40_000.0, 80_000.0];
pub const HARNESS_BRAKES: [f64; 2] = [0.0, 0.2];
/// The kind of the harness trials.
pub const HARNESS_KIND: &str = "harness";

/// The time a push lasts (s).
pub const PUSH_SECONDS: f64 = 0.2;
/// `sc` with one push at the pelvis: `force` N forward (negative: backward) from `at` s for
/// [`PUSH_SECONDS`] (replacing any push schedule it had). The robustness report's pushes and the
/// searches' pushed episodes (`--also-pushed`) are these.
pub fn pushed(mut sc: Scenario, force: f64, at: f64) -> Scenario {
    sc.schedules.retain(|s| s.variable != PUSH_INPUT);
    sc.schedules.push(Schedule {
        variable: PUSH_INPUT.into(),
        kind: ScheduleKind::PiecewiseConstant,
        points: vec![(0.0, 0.0), (at, force), (at + PUSH_SECONDS, 0.0)],
    });
    sc
}

/// The body's input a push drives.
pub const PUSH_INPUT: &str = "body.pelvis.push.x";

/// Pushes and steps are placed from this time of the nominal run on (s): past the start-up.
pub const SETTLED_AT: f64 = 4.0;

/// One trial: its kind, the value it varies, and its scenario.
#[derive(Debug, Clone)]
pub struct Trial {
    pub kind: String,
    pub value: String,
    pub scenario: Scenario,
}

/// How a trial went.
#[derive(Debug, Clone, serde::Serialize)]
pub struct TrialResult {
    pub kind: String,
    pub value: String,
    pub walked: bool,
    /// when it fell (s), if it did
    pub fell_at: Option<f64>,
    /// mean forward speed over the scenario's scoring window (m/s; up to the fall)
    pub speed: f64,
    /// mean forward speed over the run's last 3 s (m/s; 0 after a fall)
    pub final_speed: f64,
    /// why the trial could not run (it counts as not walked)
    pub error: Option<String>,
}

/// One episode of `sc` on `system`, to its end or its first fall.
fn run_to_fall(system: System, sc: &Scenario) -> Result<crate::episode::Outcome, String> {
    let all = settings(&system, sc)?;
    let options = EpisodeOptions {
        scheme: None,
        initial_inputs: InitialInputs::FromOutputs,
        overtime: false,
        stop_at_fall: true,
    };
    Episode::new(system, sc, &all, options)?.run(&mut NoSink, None)
}

/// How `trial`'s episode went, from its outcome.
fn judge(trial: &Trial, outcome: &Outcome, reference: &Reference) -> Result<TrialResult, String> {
    let sc = &trial.scenario;
    let m = scenario_metrics(&outcome.signals, reference, &[], sc).ok_or("the run has no body signals")?;
    let fell_at = outcome.fell_at.or(m.fell.then_some(sc.start + m.time_survived));
    let final_speed = if fell_at.is_some() {
        0.0
    } else {
        crate::metrics::final_speed(&outcome.signals).unwrap_or(0.0)
    };
    let restarted = trial.kind != HARNESS_KIND || final_speed >= must_hold::standing::RESTART_SPEED;
    Ok(TrialResult {
        kind: trial.kind.clone(),
        value: trial.value.clone(),
        walked: fell_at.is_none() && outcome.simulated >= outcome.duration - 1e-9 && restarted,
        fell_at,
        speed: m.mean_forward_speed,
        final_speed,
        error: None,
    })
}

/// A nominal run's timing: its right stride (s), its first right heel strike after
/// [`SETTLED_AT`] (s), and the pelvis position at [`SETTLED_AT`] (m).
pub type Timing = (f64, f64, f64);

/// The nominal run's [`Timing`] from its signals (None when it has no two strides after
/// [`SETTLED_AT`]).
fn timing(s: &Signals) -> Option<Timing> {
    let (heel, toe, tx, weight) = (
        s.get("body.foot_r.heel.force")?,
        s.get("body.foot_r.toe.force")?,
        s.get("body.pelvis.tx")?,
        s.body_weight?,
    );
    let strikes: Vec<f64> = crate::events::heel_strikes(&s.time, heel, toe, weight)
        .into_iter()
        .filter(|t| *t >= SETTLED_AT)
        .collect();
    crate::events::mean_stride(&strikes).map(|stride| {
        let at = s.time.partition_point(|t| *t < SETTLED_AT).min(tx.len() - 1);
        (stride, strikes[0], tx[at])
    })
}

/// The trials of a report on scenario `sc` besides the nominal run, given its timing;
/// `real` gives the bounds of each Real parameter of the CPG (flags and integers are not drawn;
/// a drawn value is clamped into its bounds, which the FMU would refuse to leave).
pub fn trials(
    sc: &Scenario,
    opts: &RobustnessOptions,
    timing: Option<Timing>,
    real: &dyn Fn(&str) -> Option<(f64, f64)>,
) -> Result<Vec<Trial>, String> {
    let mut out = Vec::new();
    let cpg_file = sc
        .parameters
        .get("cpg")
        .ok_or_else(|| format!("scenario {:?} gives no cpg parameter set to draw values from", sc.name))?;
    let set = ParameterSet::read(cpg_file)?;
    for &size in &opts.sizes {
        if !(size.is_finite() && size > 0.0 && size < 1.0) {
            return Err(format!("--sizes {size}: expected a share in (0, 1), e.g. 0.05"));
        }
        for draw in 0..opts.draws {
            use rand::{Rng, SeedableRng};
            // a stream of its own: the searches' perturbations use another seed
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x0b57_ac1e_0000 + draw as u64);
            let mut trial = sc.clone();
            for ((name, v), (written, _)) in set.values.iter().zip(&set.written) {
                let u: f64 = rng.gen_range(-1.0..1.0);
                if let (Written::Number(_), true, Some((lo, hi))) = (written, *v != 0.0, real(name)) {
                    let moved = (v * (1.0 + size * u)).clamp(lo, hi);
                    trial.set.insert(format!("cpg.{name}"), Written::Number(moved));
                }
            }
            out.push(Trial {
                kind: format!("values ±{}%", size * 100.0),
                value: format!("draw {draw}"),
                scenario: trial,
            });
        }
    }
    let (stride, first, x_settled) = timing.unwrap_or((1.0, SETTLED_AT, 0.0));
    for sign in [1.0, -1.0] {
        for phase in 0..8 {
            let t = first + stride * phase as f64 / 8.0;
            let trial = pushed(sc.clone(), sign * opts.push, t);
            out.push(Trial {
                kind: format!("push {}", if sign > 0.0 { "forward" } else { "backward" }),
                value: format!("{}% of the stride", phase * 100 / 8),
                scenario: trial,
            });
        }
    }
    for sign in [1.0, -1.0] {
        let mut trial = sc.clone();
        trial
            .set
            .insert("body.ground.step_x".into(), Written::Number(x_settled + 0.5));
        trial
            .set
            .insert("body.ground.step_height".into(), Written::Number(sign * opts.step));
        out.push(Trial {
            kind: "ground step".into(),
            value: format!("{:+.0} cm", sign * opts.step * 100.0),
            scenario: trial,
        });
    }
    for (name, what) in [("body.scale.mass", "mass"), ("body.scale.strength", "strength")] {
        for scale in [0.9, 1.1] {
            let mut trial = sc.clone();
            trial.set.insert(name.into(), Written::Number(scale));
            out.push(Trial {
                kind: what.into(),
                value: format!("×{scale}"),
                scenario: trial,
            });
        }
    }
    if opts.harness {
        for drop in HARNESS_DROPS {
            for stiffness in HARNESS_STIFFNESSES {
                for brake in HARNESS_BRAKES {
                    let mut trial = sc.clone();
                    for (name, v) in [
                        ("body.harness.drop", drop),
                        ("body.harness.stiffness", stiffness),
                        ("body.harness.trolley_friction", brake),
                    ] {
                        trial.set.insert(name.into(), Written::Number(v));
                    }
                    out.push(Trial {
                        kind: HARNESS_KIND.into(),
                        value: format!("drop {} cm, {stiffness} N/m, brake {brake}", drop * 100.0),
                        scenario: trial,
                    });
                }
            }
        }
    }
    Ok(out)
}

/// Run the report on `sc`: the nominal run (a trial, and the timing of the pushes and steps),
/// then every other trial on `workers` threads, `progress` told of each result as it comes; the
/// results in trial order, the nominal first.
pub fn report(
    sc: &Scenario,
    opts: &RobustnessOptions,
    progress: impl Fn(usize, usize, &TrialResult) + Sync,
) -> Result<Vec<TrialResult>, String> {
    let reference = Reference::read(&opts.setup.reference_file()?)?;
    let (system_file, fmu_dir) = (opts.setup.system_file()?, opts.setup.fmus()?);
    let load = || System::load(&SystemStructure::read(&system_file)?, &fmu_dir);
    let nominal = Trial {
        kind: "nominal".into(),
        value: String::new(),
        scenario: sc.clone(),
    };
    let outcome = run_to_fall(load()?, sc)?;
    let first = judge(&nominal, &outcome, &reference)?;
    let system = outcome.system;
    let cpg = system.component("cpg").ok_or("the system has no component \"cpg\"")?;
    let real: std::collections::BTreeMap<String, (f64, f64)> = system.components[cpg]
        .fmu
        .description()
        .variables()
        .iter()
        .filter(|v| v.base_type() == Some(fmi2_model_description::BaseType::Real))
        .map(|v| {
            let bounds = (v.min().unwrap_or(f64::NEG_INFINITY), v.max().unwrap_or(f64::INFINITY));
            (v.name.clone(), bounds)
        })
        .collect();
    let trials = trials(sc, opts, timing(&outcome.signals), &|name| real.get(name).copied())?;
    let total = trials.len() + 1;
    progress(1, total, &first);
    // the nominal run's system serves the first worker
    let mut systems = vec![system];
    for _ in 1..opts.workers.max(1).min(trials.len().max(1)) {
        systems.push(load()?);
    }
    let done = std::sync::atomic::AtomicUsize::new(1);
    let tell = |r: &TrialResult| progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, total, r);
    let runs = on_workers(&mut systems, &trials, &load, &|system, trial: &Trial| {
        let judged = run_to_fall(system, &trial.scenario)
            .and_then(|outcome| judge(trial, &outcome, &reference).map(|r| (r, outcome.system)));
        match judged {
            Ok((r, system)) => {
                tell(&r);
                Ok((r, system))
            }
            Err(e) => {
                // the report goes on: the trial counts as not walked, with its reason
                tell(&failed(trial, &e));
                Err(e)
            }
        }
    });
    let mut results = vec![first];
    for (trial, run) in trials.iter().zip(runs) {
        results.push(run.unwrap_or_else(|e| failed(trial, &e)));
    }
    Ok(results)
}

/// A trial that could not run: not walked, with the reason.
fn failed(trial: &Trial, error: &str) -> TrialResult {
    TrialResult {
        kind: trial.kind.clone(),
        value: trial.value.clone(),
        walked: false,
        fell_at: None,
        speed: 0.0,
        final_speed: 0.0,
        error: Some(error.to_string()),
    }
}

/// The results as CSV (one row per trial).
pub fn to_csv(results: &[TrialResult]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record([
        "kind",
        "value",
        "walked",
        "fell_at_s",
        "speed_m_per_s",
        "final_speed_m_per_s",
        "error",
    ]);
    for r in results {
        let _ = w.write_record([
            r.kind.clone(),
            r.value.clone(),
            r.walked.to_string(),
            r.fell_at.map_or(String::new(), |t| format!("{t:.3}")),
            format!("{:.4}", r.speed),
            format!("{:.4}", r.final_speed),
            r.error.clone().unwrap_or_default(),
        ]);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// The results summarized per kind as a Markdown table: how many walked, and the earliest fall.
pub fn to_markdown(name: &str, results: &[TrialResult]) -> String {
    let mut s = format!("# Robustness of `{name}`\n\n| trials | walked | earliest fall | falls |\n|---|---|---|---|\n");
    for (kind, walked, _) in per_kind(results) {
        let of: Vec<&TrialResult> = results.iter().filter(|r| r.kind == kind).collect();
        let earliest = of.iter().filter_map(|r| r.fell_at).fold(f64::INFINITY, f64::min);
        let falls: Vec<String> = of
            .iter()
            .filter(|r| !r.walked)
            .map(|r| match (r.fell_at, &r.error) {
                (Some(t), _) => format!("{} ({t:.2} s)", r.value),
                (None, Some(_)) => format!("{} (did not run: see the CSV)", r.value),
                (None, None) => format!("{} (no fall, {:.2} m/s over the last 3 s)", r.value, r.final_speed),
            })
            .collect();
        s.push_str(&format!(
            "| {kind} | {walked} of {} | {} | {} |\n",
            of.len(),
            if earliest.is_finite() {
                format!("{earliest:.2} s")
            } else {
                "—".into()
            },
            if falls.is_empty() {
                "—".into()
            } else {
                falls.join(", ")
            }
        ));
    }
    s
}

/// The files a report writes into its folder.
pub const FILES: [&str; 3] = ["robustness.csv", "robustness.md", "robustness.png"];

/// Per kind, in the trials' order: (kind, walked, trials).
fn per_kind(results: &[TrialResult]) -> Vec<(String, usize, usize)> {
    let mut out: Vec<(String, usize, usize)> = Vec::new();
    for r in results {
        match out.iter_mut().find(|k| k.0 == r.kind) {
            Some(k) => {
                k.1 += r.walked as usize;
                k.2 += 1;
            }
            None => out.push((r.kind.clone(), r.walked as usize, 1)),
        }
    }
    out
}

/// The share of each kind's trials that walked, as bars.
fn plot(path: &Path, name: &str, results: &[TrialResult]) -> Result<PathBuf, String> {
    let bars: Vec<(String, f64, String)> = per_kind(results)
        .into_iter()
        .map(|(kind, walked, n)| (kind, walked as f64 / n as f64, format!("{walked} of {n} walked")))
        .collect();
    crate::plots::fraction_bars(path, &format!("robustness of {name}: trials that walked"), &bars)
}

/// Refuse a folder that holds a report already, unless `force` (checked before the trials run,
/// and again when they are written).
pub fn refuse_existing(dir: &Path, force: bool) -> Result<(), String> {
    match FILES.iter().map(|f| dir.join(f)).find(|p| p.exists()) {
        Some(path) if !force => Err(format!("{} exists: give --force to replace it", path.display())),
        _ => Ok(()),
    }
}

/// Write [`FILES`] into `dir` (created; refused if it holds them already, unless `force`).
pub fn write(dir: &Path, name: &str, results: &[TrialResult], force: bool) -> Result<Vec<PathBuf>, String> {
    refuse_existing(dir, force)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
    let files = [
        (dir.join(FILES[0]), to_csv(results)),
        (dir.join(FILES[1]), to_markdown(name, results)),
    ];
    for (path, text) in &files {
        crate::files::write_atomically(path, text.as_bytes())
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
    }
    let mut written: Vec<PathBuf> = files.into_iter().map(|(p, _)| p).collect();
    written.push(plot(&dir.join(FILES[2]), name, results)?);
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_counts_per_kind_and_draws_them_and_keeps_an_existing_one() {
        let result = |kind: &str, value: &str, fell: Option<f64>| TrialResult {
            kind: kind.into(),
            value: value.into(),
            walked: fell.is_none(),
            fell_at: fell,
            speed: 1.0,
            final_speed: 1.0,
            error: None,
        };
        let results = vec![
            result("nominal", "", None),
            result("draw ±1 %", "seed 1", None),
            result("draw ±1 %", "seed 2", Some(3.5)),
            result("push", "forward at 10 %", Some(4.25)),
        ];
        assert_eq!(
            per_kind(&results),
            vec![
                ("nominal".into(), 1, 1),
                ("draw ±1 %".into(), 1, 2),
                ("push".into(), 0, 1)
            ]
        );
        let md = to_markdown("normal", &results);
        assert!(md.contains("| draw ±1 % | 1 of 2 | 3.50 s | seed 2 (3.50 s) |"), "{md}");
        let dir = tempfile::tempdir().unwrap();
        let files = write(dir.path(), "normal", &results, false).unwrap();
        assert_eq!(files.len(), FILES.len());
        assert!(std::fs::metadata(dir.path().join("robustness.png")).unwrap().len() > 5_000);
        let e = write(dir.path(), "normal", &results, false).unwrap_err();
        assert!(e.contains("--force"), "{e}");
    }

    #[test]
    fn the_trials_cover_every_kind_and_the_draws_differ() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/normal.toml");
        let sc = Scenario::read(Path::new(dir)).unwrap();
        let opts = RobustnessOptions {
            setup: Setup::default(),
            draws: 3,
            sizes: vec![0.05],
            push: 60.0,
            step: 0.02,
            harness: false,
            workers: 1,
        };
        let bounds = |name: &str| match name {
            "reflex.enabled" => None,
            "reflex.ta_offset" => Some((0.3, 0.3)),
            _ => Some((f64::NEG_INFINITY, f64::INFINITY)),
        };
        let t = trials(&sc, &opts, Some((1.1, 4.2, 3.0)), &bounds).unwrap();
        assert_eq!(
            t[0].scenario.set.get("cpg.reflex.ta_offset"),
            Some(&Written::Number(0.3))
        );
        assert!(
            !t[0].scenario.set.contains_key("cpg.reflex.enabled"),
            "a flag was drawn"
        );
        // 3 draws, 16 pushes, 2 steps, 4 body scales (the nominal run is the report's own)
        assert_eq!(t.len(), 3 + 16 + 2 + 4);
        let draw = |k: usize| t[k].scenario.set.get("cpg.reflex.sol_force").cloned();
        assert!(draw(0).is_some() && draw(0) != draw(1), "{:?} {:?}", draw(0), draw(1));
        // each moved by at most 5 %, and not all by the same share
        let base = ParameterSet::read(&sc.parameters["cpg"]).unwrap();
        for (name, v) in base.values.iter().filter(|(_, v)| *v != 0.0) {
            if let Some(Written::Number(x)) = t[0].scenario.set.get(&format!("cpg.{name}")) {
                assert!((x / v - 1.0).abs() <= 0.05 + 1e-12, "{name}: {v} → {x}");
            }
        }
        // the pushes start at 8 phases of the stride from the first strike
        let starts: Vec<f64> = t[3..11]
            .iter()
            .map(|x| x.scenario.schedules.last().unwrap().points[1].0)
            .collect();
        assert!(
            (starts[0] - 4.2).abs() < 1e-12 && (starts[4] - (4.2 + 0.55)).abs() < 1e-12,
            "{starts:?}"
        );
        assert_eq!(t[11].scenario.schedules.last().unwrap().points[1].1, -60.0);
        // the step 0.5 m ahead of the pelvis at 4 s
        assert_eq!(
            t[19].scenario.set.get("body.ground.step_x"),
            Some(&Written::Number(3.5))
        );
        // with the harness: its 16 settings, each a whole setting
        let with_harness = RobustnessOptions {
            harness: true,
            ..opts.clone()
        };
        let h = trials(&sc, &with_harness, Some((1.1, 4.2, 3.0)), &bounds).unwrap();
        assert_eq!(h.len(), t.len() + 16);
        let settings: std::collections::BTreeSet<String> = h[t.len()..]
            .iter()
            .map(|x| {
                assert_eq!(x.kind, HARNESS_KIND);
                ["drop", "stiffness", "trolley_friction"]
                    .map(|k| format!("{:?}", x.scenario.set[&format!("body.harness.{k}")]))
                    .join(" ")
            })
            .collect();
        assert_eq!(settings.len(), 16, "{settings:?}");
        assert!(
            settings.contains("Number(0.01) Number(80000.0) Number(0.2)"),
            "{settings:?}"
        );
        let bad = RobustnessOptions {
            sizes: vec![1.5],
            ..opts
        };
        assert!(trials(&sc, &bad, None, &bounds).unwrap_err().contains("--sizes 1.5"));
    }
}
