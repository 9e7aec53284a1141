//! `gait optimize`: CMA-ES over chosen parameters within their bounds, scored by the gated
//! [`crate::metrics::Score`], evaluations in parallel (one set of FMU instances per worker),
//! early stop on a fall, a checkpoint after every generation, resumable, reproducible from a seed.
//!
//! Episodes run the scenario one second past its duration (a fall there counts too; the gait is
//! scored over the scenario's own window, so an episode scores what `gait run` reports); the search
//! works in the unit cube, x ∈ [0, 1]ⁿ ↦ lo + x·(hi − lo), candidates outside it are clipped for
//! the run and pay a penalty proportional to their squared distance from it.
//!
//! Extra starts (`--also-start body=mid-stride-30-80.ssv`): each candidate also runs the scenario
//! with that component's parameter set replaced (another start pose), and scores the mean over all
//! its starts. A search from one start fits a trajectory from that state: `reflex-balance.ssv`,
//! found from the 1 m/s start alone, fell from the same pose at 0.9 m/s (at 7.85 s) and at 1.2 m/s
//! (at 1.6 s). The mean (not the minimum) keeps the progress on each start visible to the search.
//!
//! Extra scenarios (`--also-scenario scenarios/search/restart.toml`): each candidate also runs
//! another scenario (its own start, schedule, settings and duration, the searched values on top)
//! and that episode's score joins the mean. A behaviour the main scenario cannot pay for (a
//! restart after a freeze) is searched together with the one it must not cost (walking).

use crate::cmaes::Cmaes;
use crate::events::FallWatch;
use crate::master::{InitialInputs, Master, MasterConfig, Setting};
use crate::metrics::{metrics, GaitMetrics, Reference};
use crate::run::settings;
use crate::scenario::Scenario;
use crate::scores::{Objective, Score};
use crate::signals::Signals;
use crate::ssd::SystemStructure;
use crate::ssv::ParameterSet;
use crate::system::System;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// One searched parameter: `component.variable` and its bounds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dimension {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
    pub start: f64,
}

/// The 46 optimizable parameters of the CPG (6 per CPG type, 14 weights, 4 phases, 4 Ia
/// thresholds), as the model description declares them.
pub fn cpg_parameters(system: &System) -> Result<Vec<String>, String> {
    let c = system.component("cpg").ok_or("the system has no component \"cpg\"")?;
    let names: Vec<String> = system.components[c]
        .fmu
        .description()
        .variables()
        .iter()
        .filter(|v| v.causality == fmi2_model_description::Causality::Parameter)
        .filter(|v| {
            ["hip1.", "hip2.", "knee.", "ankle."]
                .iter()
                .any(|p| v.name.starts_with(p))
        })
        .map(|v| format!("cpg.{}", v.name))
        .collect();
    Ok(names)
}

/// Expand every `@file` among `names` into the names it lists, one per line (blank lines and
/// `#` comments skipped).
pub fn expand_parameter_files(names: &[String]) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    for n in names {
        match n.strip_prefix('@') {
            Some(file) => {
                let text = std::fs::read_to_string(file).map_err(|e| format!("--params @{file}: {e}"))?;
                out.extend(
                    text.lines()
                        .map(|l| l.split('#').next().unwrap_or("").trim())
                        .filter(|l| !l.is_empty())
                        .map(String::from),
                );
            }
            None => out.push(n.clone()),
        }
    }
    Ok(out)
}

/// Resolve names and bounds: bounds from the model description unless given (`name=lo:hi`).
pub fn dimensions(
    system: &System,
    names: &[String],
    bounds: &[(String, f64, f64)],
    start: &[Setting],
) -> Result<Vec<Dimension>, String> {
    let mut out = Vec::new();
    for name in names {
        let (c, vr) = system.resolve(name)?;
        let v = &system.components[c].fmu.description().variables()[vr as usize];
        if v.causality != fmi2_model_description::Causality::Parameter {
            return Err(format!("{name}: not a parameter (causality {:?})", v.causality));
        }
        let (lo, hi) = match bounds.iter().find(|b| &b.0 == name) {
            Some((_, lo, hi)) => (*lo, *hi),
            None => (
                v.min()
                    .ok_or_else(|| format!("{name}: no min in the model description; give bounds as {name}=lo:hi"))?,
                v.max()
                    .ok_or_else(|| format!("{name}: no max in the model description; give bounds as {name}=lo:hi"))?,
            ),
        };
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(format!("{name}: bounds [{lo}, {hi}] need finite min < max"));
        }
        let var = name.split_once('.').map(|x| x.1).unwrap_or(name);
        let s = start
            .iter()
            .rev()
            .find(|s| s.0 == c && s.1 == var)
            .map(|s| s.2)
            .or(v.start())
            .unwrap_or(0.5 * (lo + hi));
        out.push(Dimension {
            name: name.clone(),
            lo,
            hi,
            start: s.clamp(lo, hi),
        });
    }
    for (b, _, _) in bounds {
        if !names.contains(b) {
            return Err(format!("bounds given for {b}, which is not searched"));
        }
    }
    Ok(out)
}

/// Everything an evaluation needs besides the parameter values.
pub struct Problem {
    pub scenario: Scenario,
    pub system_file: PathBuf,
    pub fmu_dir: PathBuf,
    pub reference: Reference,
    pub base: Vec<(String, f64)>,
    /// the base of each extra start (the scenario with one component's parameter set replaced,
    /// or another scenario)
    pub extra_starts: Vec<ExtraStart>,
    /// parameter sets replacing the scenarios' own in every episode (`--start component=file`),
    /// as the checkpoint records them
    pub start_sets: Vec<String>,
    pub dims: Vec<Dimension>,
    /// stop an episode at a fall (the search); off to time full episodes (benchmarks)
    pub early_stop: bool,
    /// what each episode's score pays for (the gait score unless set)
    pub objective: Objective,
    /// how the episodes' scores make one (their mean unless set)
    pub combine: Combine,
    /// wall time spent building the masters (instantiation, initialization), for benchmarks
    pub startup_seconds: std::sync::Mutex<f64>,
}

/// Another episode of each candidate: the scenario with one component's parameter set replaced,
/// or another scenario; the base settings that gives.
pub struct ExtraStart {
    pub what: Also,
    pub scenario: Scenario,
    pub base: Vec<(String, f64)>,
}

/// What an extra episode runs besides the scenario's own.
#[derive(Debug, Clone, PartialEq)]
pub enum Also {
    /// the scenario with `component`'s parameter set replaced by `file` (another start)
    Start { component: String, file: PathBuf },
    /// another scenario file
    Scenario(PathBuf),
    /// the scenario itself (or the other scenario `of`) with every searched value v scaled to
    /// v·(1 ± `size`), the signs the `index`-th fixed draw ([`perturbation_signs`]): a gait that
    /// falls when its values move a little scores little here (a margin nothing else pays for)
    Perturbed { index: u64, size: f64, of: Option<PathBuf> },
}

/// The signs (±1, one per searched value) of the `index`-th perturbation: a fixed draw, so that
/// every candidate, generation and rerun meets the same perturbations.
pub fn perturbation_signs(index: u64, n: usize) -> Vec<f64> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x9e37_79b9_7f4a_7c15 ^ index);
    (0..n).map(|_| if rng.gen_bool(0.5) { 1.0 } else { -1.0 }).collect()
}

impl std::fmt::Display for Also {
    /// As the checkpoint records it: `component=file` or `scenario:file`.
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Also::Start { component, file } => write!(f, "{component}={}", file.display()),
            Also::Scenario(file) => write!(f, "scenario:{}", file.display()),
            Also::Perturbed { index, size, of: None } => write!(f, "perturbed:{index}:{size}"),
            Also::Perturbed {
                index,
                size,
                of: Some(file),
            } => write!(f, "perturbed:{index}:{size}:{}", file.display()),
        }
    }
}

/// What one evaluation found: the metrics are those from the scenario's own start; the score is
/// the mean over all starts.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Evaluation {
    #[serde(with = "crate::json_float")]
    pub score: f64,
    /// the score from each start, the scenario's own first (absent in older checkpoints)
    #[serde(default, with = "crate::json_float::vec")]
    pub start_scores: Vec<f64>,
    #[serde(with = "crate::json_float")]
    pub similarity: f64,
    #[serde(with = "crate::json_float")]
    pub survive: f64,
    #[serde(with = "crate::json_float")]
    pub speed: f64,
    #[serde(with = "crate::json_float")]
    pub steps: f64,
    #[serde(with = "crate::json_float")]
    pub slip: f64,
    /// the joint-limit factor of the score (absent in checkpoints of older searches)
    #[serde(default, with = "crate::json_float")]
    pub limits: f64,
    #[serde(with = "crate::json_float")]
    pub mean_forward_speed: f64,
    #[serde(with = "crate::json_float")]
    pub simulated: f64,
}

impl Problem {
    /// The parameter values at a point of the unit cube (clamped into the bounds).
    pub fn values(&self, x: &[f64]) -> Vec<f64> {
        self.dims
            .iter()
            .zip(x)
            .map(|(d, u)| d.lo + u.clamp(0.0, 1.0) * (d.hi - d.lo))
            .collect()
    }

    /// Run the episode of every start with the searched values (each stops early when the body
    /// falls); the score is their mean.
    pub fn evaluate(&self, system: System, x: &[f64]) -> Result<(Evaluation, System), String> {
        let values = self.values(x);
        let (mut ev, mut system) = self.episode(system, &values, &self.scenario, &self.base)?;
        ev.start_scores = vec![ev.score];
        for start in &self.extra_starts {
            let moved;
            let values = match start.what {
                Also::Perturbed { index, size, .. } => {
                    moved = self.perturbed(&values, index, size);
                    &moved
                }
                _ => &values,
            };
            let (e, s) = self.episode(system, values, &start.scenario, &start.base)?;
            system = s;
            ev.start_scores.push(e.score);
        }
        ev.score = self.combine.of(&ev.start_scores);
        Ok((ev, system))
    }

    /// The searched `values` each scaled by 1 ± `size` (the signs of [`perturbation_signs`]),
    /// kept within their bounds.
    pub fn perturbed(&self, values: &[f64], index: u64, size: f64) -> Vec<f64> {
        let signs = perturbation_signs(index, values.len());
        values
            .iter()
            .zip(&signs)
            .zip(&self.dims)
            .map(|((v, s), d)| (v * (1.0 + s * size)).clamp(d.lo, d.hi))
            .collect()
    }

    /// One episode of `sc` on top of `base` with the searched values.
    fn episode(
        &self,
        system: System,
        values: &[f64],
        sc: &Scenario,
        base: &[(String, f64)],
    ) -> Result<(Evaluation, System), String> {
        let mut all: Vec<Setting> = Vec::new();
        for (name, v) in base
            .iter()
            .cloned()
            .chain(self.dims.iter().map(|d| d.name.clone()).zip(values.iter().copied()))
        {
            let (c, vr) = system.resolve(&name)?;
            all.push((
                c,
                system.components[c].fmu.description().variables()[vr as usize]
                    .name
                    .clone(),
                v,
            ));
        }
        // one second more, in whole steps: the last step must end on the grid, not past the stop
        let extra_steps = (1.0 / sc.step - 1e-9).ceil() as usize;
        let duration = sc.duration + extra_steps as f64 * sc.step;
        let config = MasterConfig {
            start: sc.start,
            step: sc.step,
            stop: Some(sc.start + duration),
            scheme: sc.scheme,
            initial_inputs: InitialInputs::FromOutputs,
        };
        let built = std::time::Instant::now();
        let mut m = Master::new(system, &all, &sc.schedules, config).map_err(|e| e.to_string())?;
        *self.startup_seconds.lock().unwrap_or_else(|e| e.into_inner()) += built.elapsed().as_secs_f64();
        let names: Vec<String> = (0..m.system.components.len()).flat_map(|c| m.output_names(c)).collect();
        let body = m
            .system
            .component("body")
            .ok_or("the system has no component \"body\"")?;
        let body_names = m.output_names(body);
        let idx = |n: &str| {
            body_names
                .iter()
                .position(|x| x == n)
                .ok_or_else(|| format!("body has no output {n}"))
        };
        let (ty, harness) = (idx("body.pelvis.ty")?, idx("body.harness.force")?);
        let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        let mut time = Vec::new();
        let record = |m: &Master, cols: &mut Vec<Vec<f64>>, time: &mut Vec<f64>| {
            time.push(m.time());
            let mut k = 0;
            for c in 0..m.system.components.len() {
                for v in m.outputs(c) {
                    cols[k].push(*v);
                    k += 1;
                }
            }
        };
        record(&m, &mut cols, &mut time);
        let holds = sc.freeze_windows();
        let body_weight = m.body_weight().ok_or("the body says no body.mass")?;
        let mut watch = FallWatch::new(m.outputs(body)[ty], &holds, body_weight);
        let steps = sc.steps() + extra_steps;
        // the gait is scored over the scenario's own window, as `gait run` reports it; the extra
        // second only checks that the gait does not end in a fall, so it is not recorded
        let scored_until = sc.start + sc.duration + 1e-9;
        let mut fell_at = None;
        for _ in 0..steps {
            if m.step().is_err() {
                break; // a failed step ends the episode like a fall
            }
            if m.time() <= scored_until {
                record(&m, &mut cols, &mut time);
            }
            let o = m.outputs(body);
            if watch.push(m.time(), o[ty], o[harness]) {
                fell_at.get_or_insert(m.time());
                if self.early_stop {
                    break;
                }
            }
        }
        let simulated = m.time() - sc.start;
        let signals =
            Signals::from_columns(time, names.into_iter().zip(cols).collect()).with_body_weight(Some(body_weight));
        let mut gm: GaitMetrics =
            metrics(&signals, &self.reference, &[], sc.scoring_window_start(), &holds).ok_or("no body signals")?;
        // a fall in the extra second, or a stopped episode, is judged against the full duration
        if !gm.fell {
            if let Some(t) = fell_at {
                gm.fell = true;
                gm.time_survived = t - sc.start;
            }
        }
        if simulated < duration - 1e-9 {
            gm.fell = true;
            gm.time_survived = gm.time_survived.min(simulated);
        }
        let s = Score::under(self.objective, &gm, duration);
        let ev = Evaluation {
            score: s.total,
            start_scores: Vec::new(),
            similarity: s.similarity,
            survive: s.survive,
            speed: s.speed,
            steps: s.steps,
            slip: s.slip,
            limits: s.limits,
            mean_forward_speed: gm.mean_forward_speed,
            simulated,
        };
        Ok((ev, m.system))
    }
}

/// The search's checkpoint: enough to resume it exactly.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Checkpoint {
    pub scenario: String,
    pub dims: Vec<Dimension>,
    pub es: Cmaes,
    pub best: Option<(Vec<f64>, Evaluation)>,
    /// (generation, best score of the generation)
    pub history: Vec<(u64, f64)>,
    /// the extra starts, `component=file` (absent in older checkpoints: none)
    #[serde(default)]
    pub extra_starts: Vec<String>,
    /// the sets replacing the scenarios' own, `component=file` (absent in older checkpoints: none)
    #[serde(default)]
    pub start_sets: Vec<String>,
    /// absent in older checkpoints: the gait score
    #[serde(default)]
    pub objective: Objective,
    /// absent in older checkpoints: the mean
    #[serde(default)]
    pub combine: Combine,
    /// the settings the search was started with, checked on `--resume` (absent in older
    /// checkpoints: not checked)
    #[serde(default)]
    pub settings: Option<SearchSettings>,
}

/// What a search was started with besides its problem: a resumed search must use the same.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchSettings {
    pub seed: u64,
    /// the initial step size
    pub sigma: f64,
    /// λ
    pub population: usize,
}

/// How a candidate's episode scores make its score (`gait optimize --combine`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Combine {
    /// the arithmetic mean: one episode's gain can pay for another's loss
    #[default]
    Mean,
    /// the geometric mean (each score floored at 1e-9): a relative gain counts the same in every
    /// episode, so a freeze scoring 0.003 is not drowned by a walk scoring 0.8 (under the mean
    /// a search saw no difference between its candidates' freezes, all hanging in the harness)
    Geometric,
    /// the first episode's score times (1 + the mean of the others)/2: the others rank only
    /// candidates whose first episode holds (a search from a walk that must keep it while it
    /// learns the freeze; under the geometric mean the freeze's gain from 1e-4 to 1 paid for
    /// any walk)
    Primary,
}

impl Combine {
    pub fn of(self, scores: &[f64]) -> f64 {
        let n = scores.len() as f64;
        match self {
            Combine::Mean => scores.iter().sum::<f64>() / n,
            Combine::Geometric => (scores.iter().map(|s| s.max(1e-9).ln()).sum::<f64>() / n).exp(),
            Combine::Primary => match scores.split_first() {
                Some((first, [])) => *first,
                Some((first, rest)) => first * 0.5 * (1.0 + rest.iter().sum::<f64>() / rest.len() as f64),
                None => 0.0,
            },
        }
    }
}

impl Checkpoint {
    /// Write atomically (a temporary file, synced, renamed over the old one), so that a kill at
    /// any moment leaves either the previous checkpoint or this one; refused if it would not read
    /// back to the same values.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        let json = serde_json::to_string(self).map_err(|e| e.to_string())?;
        let back: Checkpoint = serde_json::from_str(&json)
            .map_err(|e| format!("the checkpoint would not read back ({e}); not written"))?;
        if serde_json::to_string(&back).map_err(|e| e.to_string())? != json {
            return Err("the checkpoint would not read back to the same values; not written".into());
        }
        write_atomically(path, json.as_bytes()).map_err(|e| format!("cannot write the checkpoint: {e}"))
    }

    pub fn read(path: &Path) -> Result<Checkpoint, String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("cannot read the checkpoint {}: {e}", path.display()))?;
        serde_json::from_str(&text).map_err(|e| format!("checkpoint {}: {e}", path.display()))
    }

    /// What a resumed search would change: one line for each difference (empty: it resumes).
    pub fn differences(&self, fresh: &Checkpoint) -> Vec<String> {
        let mut out = Vec::new();
        let mut differ = |what: &str, then: String, now: String| {
            if then != now {
                out.push(format!("{what}: {then} in the checkpoint, {now} now"));
            }
        };
        differ(
            "scenario",
            format!("{:?}", self.scenario),
            format!("{:?}", fresh.scenario),
        );
        let names = |c: &Checkpoint| c.dims.iter().map(|d| d.name.clone()).collect::<Vec<_>>();
        if names(self) != names(fresh) {
            differ(
                "searched parameters",
                format!("{:?}", names(self)),
                format!("{:?}", names(fresh)),
            );
        } else {
            for (a, b) in self.dims.iter().zip(&fresh.dims) {
                differ(
                    &format!("{} (bounds and start)", a.name),
                    format!("[{}, {}] from {}", a.lo, a.hi, a.start),
                    format!("[{}, {}] from {}", b.lo, b.hi, b.start),
                );
            }
        }
        differ(
            "extra episodes",
            format!("{:?}", self.extra_starts),
            format!("{:?}", fresh.extra_starts),
        );
        differ(
            "--start sets",
            format!("{:?}", self.start_sets),
            format!("{:?}", fresh.start_sets),
        );
        differ(
            "objective",
            format!("{:?}", self.objective),
            format!("{:?}", fresh.objective),
        );
        differ(
            "combination",
            format!("{:?}", self.combine),
            format!("{:?}", fresh.combine),
        );
        if let (Some(a), Some(b)) = (&self.settings, &fresh.settings) {
            differ("--seed", a.seed.to_string(), b.seed.to_string());
            differ("--sigma", a.sigma.to_string(), b.sigma.to_string());
            differ("--population", a.population.to_string(), b.population.to_string());
        }
        out
    }
}

/// Replace `path` with `bytes` so that a reader (or a kill) sees the old file or the new one,
/// never a part: a temporary file beside it, synced to disk, renamed over it.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.partial"));
    let mut f = std::fs::File::create(&tmp)?;
    f.write_all(bytes)?;
    f.sync_all()?;
    drop(f);
    std::fs::rename(&tmp, path)
}

/// Evaluate a generation on `workers` threads, each with its own system (FMU instances); the
/// results come back in the candidates' order, so the search does not depend on timing.
pub fn evaluate_all(problem: &Problem, systems: &mut Vec<System>, xs: &[Vec<f64>]) -> Vec<Result<Evaluation, String>> {
    let workers = systems.len().max(1);
    let mut results: Vec<Option<Result<Evaluation, String>>> = (0..xs.len()).map(|_| None).collect();
    let mut pool: Vec<Option<System>> = systems.drain(..).map(Some).collect();
    std::thread::scope(|scope| {
        let chunks: Vec<Vec<usize>> = (0..workers).map(|w| (w..xs.len()).step_by(workers).collect()).collect();
        let handles: Vec<_> = chunks
            .into_iter()
            .zip(pool.iter_mut())
            .map(|(idx, slot)| {
                let mut system = slot.take().expect("one system per worker");
                scope.spawn(move || {
                    let mut out = Vec::new();
                    for i in idx {
                        match problem.evaluate(system, &xs[i]) {
                            Ok((ev, back)) => {
                                system = back;
                                out.push((i, Ok(ev)));
                            }
                            Err(e) => {
                                out.push((i, Err(e)));
                                // the system was consumed by the failure: load a fresh one
                                match load_system(problem) {
                                    Ok(s) => system = s,
                                    Err(e) => return (out, Err(e)),
                                }
                            }
                        }
                    }
                    (out, Ok(system))
                })
            })
            .collect();
        for (h, slot) in handles.into_iter().zip(pool.iter_mut()) {
            let (out, system) = h
                .join()
                .unwrap_or_else(|_| (Vec::new(), Err("a worker panicked".into())));
            for (i, r) in out {
                results[i] = Some(r);
            }
            if let Ok(s) = system {
                *slot = Some(s);
            }
        }
    });
    systems.extend(pool.into_iter().flatten());
    results
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Err("not evaluated (a worker failed)".into())))
        .collect()
}

pub fn load_system(problem: &Problem) -> Result<System, String> {
    System::load(&SystemStructure::read(&problem.system_file)?, &problem.fmu_dir)
}

/// Build the problem of a scenario: its parameter sets and values as the base, the searched
/// dimensions on top, and the base of each extra episode ([`Also`]: another start or scenario).
/// Each of `start_sets` (`component`, file) replaces that component's parameter set in the
/// scenario and in every extra scenario: the search starts from it everywhere.
#[allow(clippy::too_many_arguments)]
pub fn problem(
    mut scenario: Scenario,
    system_file: &Path,
    fmu_dir: &Path,
    reference: &Path,
    names: Option<Vec<String>>,
    bounds: &[(String, f64, f64)],
    starts: &[Also],
    start_sets: &[(String, PathBuf)],
) -> Result<Problem, String> {
    let system = System::load(&SystemStructure::read(system_file)?, fmu_dir)?;
    let replace = |sc: &mut Scenario| -> Result<(), String> {
        for (component, file) in start_sets {
            if !sc.parameters.contains_key(component) {
                return Err(format!(
                    "--start {component}={}: scenario {:?} gives no parameter set for {component:?} to replace",
                    file.display(),
                    sc.name
                ));
            }
            sc.parameters.insert(component.clone(), file.clone());
        }
        Ok(())
    };
    replace(&mut scenario)?;
    // another scenario of the search, its `--start` sets replaced too
    let read_other = |file: &Path, option: &str| -> Result<Scenario, String> {
        let mut other = Scenario::read(file).map_err(|e| format!("{option}: {e}"))?;
        replace(&mut other)?;
        Ok(other)
    };
    let base_settings = settings(&system, &scenario)?;
    let named = |settings: &[Setting]| -> Vec<(String, f64)> {
        settings
            .iter()
            .map(|(c, n, v)| (format!("{}.{n}", system.components[*c].name), *v))
            .collect()
    };
    let mut extra_starts = Vec::new();
    for what in starts {
        let other = match what {
            Also::Start { component, file } => {
                if !scenario.parameters.contains_key(component) {
                    return Err(format!(
                        "--also-start {what}: the scenario gives no parameter set for {component:?} to replace"
                    ));
                }
                let mut other = scenario.clone();
                other.parameters.insert(component.clone(), file.clone());
                other
            }
            Also::Scenario(file) => read_other(file, "--also-scenario")?,
            Also::Perturbed { size, of, .. } => {
                if !(size.is_finite() && *size > 0.0 && *size < 1.0) {
                    return Err(format!(
                        "--also-perturbed {size}: expected a share in (0, 1), e.g. 0.01"
                    ));
                }
                match of {
                    None => scenario.clone(),
                    Some(file) => read_other(file, "--also-perturbed")?,
                }
            }
        };
        extra_starts.push(ExtraStart {
            what: what.clone(),
            base: named(&settings(&system, &other)?),
            scenario: other,
        });
    }
    let names = match names {
        Some(n) => n,
        None => cpg_parameters(&system)?,
    };
    let dims = dimensions(&system, &names, bounds, &base_settings)?;
    Ok(Problem {
        scenario,
        system_file: system_file.into(),
        fmu_dir: fmu_dir.into(),
        reference: Reference::read(reference)?,
        base: named(&base_settings),
        extra_starts,
        start_sets: start_sets.iter().map(|(c, f)| format!("{c}={}", f.display())).collect(),
        dims,
        early_stop: true,
        objective: Objective::Score,
        combine: Combine::Mean,
        startup_seconds: std::sync::Mutex::new(0.0),
    })
}

/// The best values as a parameter set for one component (names without the component prefix),
/// on top of that component's base values.
pub fn best_parameter_set(problem: &Problem, x: &[f64], component: &str, name: &str) -> ParameterSet {
    let prefix = format!("{component}.");
    // the base holds a scenario's parameter sets, then its `[set]` values: a later value of a
    // name replaces an earlier one, as when they are applied
    let mut values: Vec<(String, f64)> = Vec::new();
    let named = problem
        .base
        .iter()
        .cloned()
        .chain(problem.dims.iter().map(|d| d.name.clone()).zip(problem.values(x)));
    for (n, v) in named {
        if let Some(short) = n.strip_prefix(&prefix) {
            match values.iter_mut().find(|(n, _)| n == short) {
                Some(slot) => slot.1 = v,
                None => values.push((short.to_string(), v)),
            }
        }
    }
    ParameterSet::of_numbers(name, values)
}

/// The components whose parameters the search varies: `cpg` always (its set is the search's
/// product), then any other in the order of the dimensions.
pub fn searched_components(problem: &Problem) -> Vec<String> {
    let mut out = vec!["cpg".to_string()];
    for d in &problem.dims {
        let c = d.name.split_once('.').map(|x| x.0).unwrap_or(&d.name);
        if !out.iter().any(|o| o == c) {
            out.push(c.to_string());
        }
    }
    out
}

/// The best values so far as parameter sets in `out` (see [`best_set_file`]).
fn write_best_sets(problem: &Problem, ck: &Checkpoint, out: &Path) -> Result<(), String> {
    if let Some((x, _)) = &ck.best {
        for component in searched_components(problem) {
            let set = best_parameter_set(problem, x, &component, &format!("optimized-{}", problem.scenario.name));
            let file = best_set_file(&component);
            write_atomically(&out.join(&file), set.to_xml().as_bytes()).map_err(|e| format!("writing {file}: {e}"))?;
        }
    }
    Ok(())
}

/// Where the best values of a component go: `best.ssv` for the CPG, `best-<component>.ssv` else.
pub fn best_set_file(component: &str) -> String {
    if component == "cpg" {
        "best.ssv".into()
    } else {
        format!("best-{component}.ssv")
    }
}

/// The search's objective for CMA-ES (minimized): −score, plus the out-of-bounds penalty.
pub fn objective(x: &[f64], r: &Result<Evaluation, String>) -> f64 {
    let outside: f64 = x.iter().map(|u| (u - u.clamp(0.0, 1.0)).powi(2)).sum();
    let score = r.as_ref().map(|e| e.score).unwrap_or(0.0);
    -score + outside
}

/// Start values in the unit cube.
pub fn unit_start(dims: &[Dimension]) -> Vec<f64> {
    dims.iter().map(|d| (d.start - d.lo) / (d.hi - d.lo)).collect()
}

/// Settings of a search.
#[derive(Debug, Clone)]
pub struct SearchOptions {
    pub generations: u64,
    pub population: Option<usize>,
    pub sigma: f64,
    pub seed: u64,
    pub workers: usize,
    /// folder for checkpoint.json, best.ssv, history.csv
    pub out: PathBuf,
    pub resume: bool,
}

impl SearchOptions {
    /// Refuse settings CMA-ES cannot run with, naming the value.
    pub fn check(&self) -> Result<(), String> {
        if let Some(p) = self.population {
            if p < 2 {
                return Err(format!(
                    "--population {p}: CMA-ES needs at least 2 candidates per generation"
                ));
            }
        }
        if !(self.sigma.is_finite() && self.sigma > 0.0 && self.sigma <= 1.0) {
            return Err(format!(
                "--sigma {}: the step size is a share of each parameter's range, in (0, 1]",
                self.sigma
            ));
        }
        if self.workers == 0 {
            return Err("--workers 0: at least one worker is needed".into());
        }
        Ok(())
    }
}

/// Run (or resume) a search; `progress` sees the checkpoint after every generation and that
/// generation's evaluations. Returns the final checkpoint.
pub fn search(
    problem: &Problem,
    opts: &SearchOptions,
    mut progress: impl FnMut(&Checkpoint, &[Result<Evaluation, String>]),
) -> Result<Checkpoint, String> {
    opts.check()?;
    let ckpt_path = opts.out.join("checkpoint.json");
    let starts: Vec<String> = problem.extra_starts.iter().map(|s| s.what.to_string()).collect();
    let population = opts
        .population
        .unwrap_or_else(|| crate::cmaes::default_population(problem.dims.len()));
    let fresh = Checkpoint {
        scenario: problem.scenario.name.clone(),
        dims: problem.dims.clone(),
        es: Cmaes::new(unit_start(&problem.dims), opts.sigma, opts.seed, Some(population)),
        best: None,
        history: Vec::new(),
        extra_starts: starts,
        start_sets: problem.start_sets.clone(),
        objective: problem.objective,
        combine: problem.combine,
        settings: Some(SearchSettings {
            seed: opts.seed,
            sigma: opts.sigma,
            population,
        }),
    };
    let mut ck = if opts.resume {
        if !opts.out.is_dir() {
            return Err(format!(
                "--resume: {} does not exist: nothing to resume (run without --resume to start a search there)",
                opts.out.display()
            ));
        }
        if !ckpt_path.exists() {
            return Err(format!(
                "--resume: {} holds no checkpoint.json: nothing to resume (run without --resume to start a search there)",
                opts.out.display()
            ));
        }
        let ck = Checkpoint::read(&ckpt_path)?;
        let differences = ck.differences(&fresh);
        if !differences.is_empty() {
            return Err(format!(
                "--resume: {} was searched with other settings:\n  {}",
                ckpt_path.display(),
                differences.join("\n  ")
            ));
        }
        ck
    } else {
        if ckpt_path.exists() {
            return Err(format!(
                "{} exists: continue it with --resume, or choose another --out",
                ckpt_path.display()
            ));
        }
        std::fs::create_dir_all(&opts.out).map_err(|e| format!("cannot create {}: {e}", opts.out.display()))?;
        fresh
    };
    // fail now, not after the first generation, if the checkpoint cannot be written
    ck.write(&ckpt_path)?;
    let mut systems = (0..opts.workers.max(1))
        .map(|_| load_system(problem))
        .collect::<Result<Vec<_>, _>>()?;
    if ck.es.generation == 0 && ck.best.is_none() {
        // the start itself competes, so that a search never hands back worse than it was given
        // (it does not enter CMA-ES: the sampled generations are the same with or without it)
        let start = unit_start(&problem.dims);
        match evaluate_all(problem, &mut systems, std::slice::from_ref(&start)).pop() {
            Some(Ok(ev)) => {
                ck.best = Some((start, ev));
                ck.write(&ckpt_path)?;
                write_best_sets(problem, &ck, &opts.out)?;
            }
            // a start that cannot even be set up makes every candidate fail the same way
            Some(Err(e)) => return Err(format!("the start values cannot be evaluated: {e}")),
            None => {}
        }
    }
    while ck.es.generation < opts.generations {
        let xs = ck.es.ask();
        let results = evaluate_all(problem, &mut systems, &xs);
        let fitness: Vec<f64> = xs.iter().zip(&results).map(|(x, r)| objective(x, r)).collect();
        for (x, r) in xs.iter().zip(&results) {
            if let Ok(ev) = r {
                if ck.best.as_ref().is_none_or(|(_, b)| ev.score > b.score) {
                    ck.best = Some((x.clone(), ev.clone()));
                }
            }
        }
        let gen_best = results
            .iter()
            .filter_map(|r| r.as_ref().ok())
            .map(|e| e.score)
            .fold(0.0, f64::max);
        ck.es.tell(&fitness);
        ck.history.push((ck.es.generation, gen_best));
        ck.write(&ckpt_path)?;
        write_best_sets(problem, &ck, &opts.out)?;
        // every generation, so a search stopped by hand (the usual end) keeps its history
        write_history(&ck, &opts.out)?;
        progress(&ck, &results);
    }
    write_history(&ck, &opts.out)?;
    Ok(ck)
}

/// history.csv: each generation's best score.
fn write_history(ck: &Checkpoint, out: &Path) -> Result<(), String> {
    let history: Vec<String> = std::iter::once("generation,best_score".to_string())
        .chain(ck.history.iter().map(|(g, s)| format!("{g},{s}")))
        .collect();
    write_atomically(&out.join("history.csv"), (history.join("\n") + "\n").as_bytes())
        .map_err(|e| format!("writing history.csv: {e}"))
}
