//! What a search evaluates: the searched dimensions, the episodes of each candidate (the
//! scenario, other starts and scenarios, perturbed copies), their score and its combination.

use crate::episode::{settings, Episode, EpisodeOptions, NoSink};
use crate::master::{InitialInputs, Setting};
use crate::metrics::{scenario_metrics, GaitMetrics, Reference};
use crate::scenario::Scenario;
use crate::scores::{Objective, Score};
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
        let (c, v) = system.resolve(name)?;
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

pub use crate::install::Setup;

/// What a search varies and how it scores a candidate (a recipe's problem, its files read).
#[derive(Debug, Clone)]
pub struct ProblemSpec {
    pub scenario: Scenario,
    /// `component.variable` names (default: the 46 CPG parameters)
    pub params: Option<Vec<String>>,
    /// bounds replacing the model description's: (name, lo, hi)
    pub bounds: Vec<(String, f64, f64)>,
    /// the episodes of each candidate besides the scenario's own
    pub also: Vec<Also>,
    /// parameter sets replacing the scenarios' own in every episode: (component, file)
    pub start_sets: Vec<(String, PathBuf)>,
    pub objective: Objective,
    pub combine: Combine,
}

impl ProblemSpec {
    /// A search of `scenario` by the gait score over the 46 CPG parameters, one episode each.
    pub fn of(scenario: Scenario) -> ProblemSpec {
        ProblemSpec {
            scenario,
            params: None,
            bounds: Vec::new(),
            also: Vec::new(),
            start_sets: Vec::new(),
            objective: Objective::Score,
            combine: Combine::Mean,
        }
    }
}

/// Everything an evaluation needs besides the parameter values.
pub struct Problem {
    pub scenario: Scenario,
    pub system_file: PathBuf,
    pub fmu_dir: PathBuf,
    pub reference: Reference,
    /// Perry's muscle timing, for the objectives that judge it
    pub emg_norms: Vec<(String, String)>,
    /// the system's component names, by index (settings name their component by its index)
    pub components: Vec<String>,
    /// the scenario's settings (its parameter sets, then its values) under the searched ones
    pub base: Vec<Setting>,
    /// the settings of `base` that are inputs' start values (a scenario's `[set]` of an input,
    /// such as the requested speed): not part of a parameter set
    pub base_inputs: Vec<(usize, String)>,
    /// what each dimension sets: (component, variable)
    pub targets: Vec<(usize, String)>,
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
    pub base: Vec<Setting>,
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
    /// the scenario with a push at the pelvis, `force` N (negative: backward) from `at` s for
    /// [`crate::robustness::PUSH_SECONDS`]: a gait that falls when pushed scores little here
    Pushed { force: f64, at: f64 },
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
            Also::Pushed { force, at } => write!(f, "pushed:{force}@{at}"),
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

    /// One episode of `sc` on top of `base` with the searched values: one second past the
    /// scenario (a fall there counts), stopped at a fall unless timing full episodes.
    fn episode(
        &self,
        system: System,
        values: &[f64],
        sc: &Scenario,
        base: &[Setting],
    ) -> Result<(Evaluation, System), String> {
        let mut all = base.to_vec();
        all.extend(
            self.targets
                .iter()
                .zip(values)
                .map(|((c, name), v)| (*c, name.clone(), *v)),
        );
        let options = EpisodeOptions {
            scheme: None,
            initial_inputs: InitialInputs::FromOutputs,
            overtime: true,
            stop_at_fall: self.early_stop,
        };
        let built = std::time::Instant::now();
        let episode = Episode::new(system, sc, &all, options)?;
        *self.startup_seconds.lock().unwrap_or_else(|e| e.into_inner()) += built.elapsed().as_secs_f64();
        let outcome = episode.run(&mut NoSink, None)?;
        let mut gm: GaitMetrics = scenario_metrics(
            &outcome.signals,
            &self.reference,
            // the muscle timing is judged by the physiological objective alone
            if self.objective == Objective::Physiological {
                &self.emg_norms
            } else {
                &[]
            },
            sc,
        )
        .ok_or("no body signals")?;
        // a fall in the extra second, or a stopped episode, is judged against the full duration
        if !gm.fell {
            if let Some(t) = outcome.fell_at {
                gm.fell = true;
                gm.time_survived = t - sc.start;
            }
        }
        if outcome.simulated < outcome.duration - 1e-9 {
            gm.fell = true;
            gm.time_survived = gm.time_survived.min(outcome.simulated);
        }
        let s = Score::under(self.objective, &gm, outcome.duration);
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
            simulated: outcome.simulated,
        };
        Ok((ev, outcome.system))
    }
}

/// Build the problem of a scenario: its parameter sets and values as the base, the searched
/// dimensions on top, and the base of each extra episode ([`Also`]: another start or scenario).
/// Each of the spec's `start_sets` (`component`, file) replaces that component's parameter set
/// in the scenario and in every extra scenario: the search starts from it everywhere.
pub fn problem(spec: ProblemSpec, setup: &Setup) -> Result<Problem, String> {
    let ProblemSpec {
        mut scenario,
        params: names,
        bounds,
        also: starts,
        start_sets,
        objective,
        combine,
    } = spec;
    let (system_file, fmu_dir, reference) = (&setup.system_file()?, &setup.fmus()?, &setup.reference_file()?);
    let system = System::load(&SystemStructure::read(system_file)?, fmu_dir)?;
    let replace = |sc: &mut Scenario| -> Result<(), String> {
        for (component, file) in &start_sets {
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
    let base_inputs = base_settings
        .iter()
        .filter(|(c, n, _)| {
            system.components[*c]
                .fmu
                .variable(n)
                .is_ok_and(|v| v.causality == fmi2_model_description::Causality::Input)
        })
        .map(|(c, n, _)| (*c, n.clone()))
        .collect();
    let mut extra_starts = Vec::new();
    for what in &starts {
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
            Also::Pushed { force, at } => {
                let (start, end) = (scenario.start, scenario.start + scenario.duration);
                if !(force.is_finite() && at.is_finite() && *at >= start && *at < end) {
                    return Err(format!(
                        "--also-pushed {force}@{at}: a finite force (N) at a time within the scenario's [{start}, {end}) s"
                    ));
                }
                crate::robustness::pushed(scenario.clone(), *force, *at)
            }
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
            base: settings(&system, &other)?,
            scenario: other,
        });
    }
    let names = match names {
        Some(n) => n,
        None => cpg_parameters(&system)?,
    };
    let dims = dimensions(&system, &names, &bounds, &base_settings)?;
    let targets = dims
        .iter()
        .map(|d| {
            let (c, v) = system.resolve(&d.name)?;
            Ok((c, v.name.clone()))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let (reference, emg_norms) = crate::metrics::read_reference_and_norms(reference)?;
    Ok(Problem {
        scenario,
        system_file: system_file.clone(),
        fmu_dir: fmu_dir.clone(),
        reference,
        emg_norms,
        components: system.components.iter().map(|c| c.name.clone()).collect(),
        base: base_settings,
        base_inputs,
        targets,
        extra_starts,
        start_sets: start_sets.iter().map(|(c, f)| format!("{c}={}", f.display())).collect(),
        dims,
        early_stop: true,
        objective,
        combine,
        startup_seconds: std::sync::Mutex::new(0.0),
    })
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

/// The best values as a parameter set for one component (names without the component prefix),
/// on top of that component's base values.
pub fn best_parameter_set(problem: &Problem, x: &[f64], component: &str, name: &str) -> ParameterSet {
    // the base holds a scenario's parameter sets, then its `[set]` values: a later value of a
    // name replaces an earlier one, as when they are applied; an input's start value is the
    // scenario's, not the set's
    let mut values: Vec<(String, f64)> = Vec::new();
    let parameters = problem
        .base
        .iter()
        .filter(|(c, n, _)| !problem.base_inputs.iter().any(|(ic, i)| ic == c && i == n));
    let named = parameters.map(|(c, n, v)| (*c, n, *v)).chain(
        problem
            .targets
            .iter()
            .zip(problem.values(x))
            .map(|((c, n), v)| (*c, n, v)),
    );
    for (c, n, v) in named {
        if problem.components[c] == component {
            match values.iter_mut().find(|(have, _)| have == n) {
                Some(slot) => slot.1 = v,
                None => values.push((n.clone(), v)),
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
