//! The search loop: CMA-ES generations evaluated in parallel (one set of FMU instances per
//! worker, results in the candidates' order so that timing never changes a result), the start
//! competing with them, a checkpoint, the best sets and the history after every generation.

use super::checkpoint::{Checkpoint, SearchSettings};
use super::problem::{best_parameter_set, searched_components, Dimension, Evaluation, Problem};
use crate::cmaes::Cmaes;
use crate::files::write_atomically;
use crate::ssd::SystemStructure;
use crate::system::System;
use std::path::{Path, PathBuf};

/// Evaluate a generation on `workers` threads, each with its own system (FMU instances); the
/// results come back in the candidates' order, so the search does not depend on timing.
pub fn evaluate_all(problem: &Problem, systems: &mut Vec<System>, xs: &[Vec<f64>]) -> Vec<Result<Evaluation, String>> {
    crate::workers::on_workers(systems, xs, &|| load_system(problem), &|system, x| {
        problem.evaluate(system, x)
    })
}

/// Where a generation's episodes run: worker threads here, or a Ray cluster ([`super::ray`]).
/// Either gives the same results, in the candidates' order.
pub enum Executor {
    Local(Vec<System>),
    Ray(super::ray::Ray),
}

impl Executor {
    /// `workers` threads, each with its own system.
    pub fn local(problem: &Problem, workers: usize) -> Result<Executor, String> {
        Ok(Executor::Local(
            (0..workers.max(1))
                .map(|_| load_system(problem))
                .collect::<Result<Vec<_>, _>>()?,
        ))
    }

    fn evaluate(&mut self, problem: &Problem, xs: &[Vec<f64>]) -> Result<Vec<Result<Evaluation, String>>, String> {
        match self {
            Executor::Local(systems) => Ok(evaluate_all(problem, systems, xs)),
            Executor::Ray(ray) => ray.evaluate(xs),
        }
    }
}

pub fn load_system(problem: &Problem) -> Result<System, String> {
    System::load(&SystemStructure::read(&problem.system_file)?, &problem.fmu_dir)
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
    /// the search as a recipe file, written to `out/recipe.toml` so that it can be rerun
    pub recipe: Option<String>,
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

/// Run (or resume) a search on local worker threads; `progress` sees the checkpoint after every
/// generation and that generation's evaluations. Returns the final checkpoint.
pub fn search(
    problem: &Problem,
    opts: &SearchOptions,
    progress: impl FnMut(&Checkpoint, &[Result<Evaluation, String>]),
) -> Result<Checkpoint, String> {
    search_on(problem, opts, |p| Executor::local(p, opts.workers), progress)
}

/// [`search`] on the executor `executor` makes (once the output folder is checked).
pub fn search_on(
    problem: &Problem,
    opts: &SearchOptions,
    executor: impl FnOnce(&Problem) -> Result<Executor, String>,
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
    if let Some(recipe) = &opts.recipe {
        write_atomically(&opts.out.join("recipe.toml"), recipe.as_bytes())
            .map_err(|e| format!("writing recipe.toml: {e}"))?;
    }
    let mut executor = executor(problem)?;
    if ck.es.generation == 0 && ck.best.is_none() {
        // the start itself competes, so that a search never hands back worse than it was given
        // (it does not enter CMA-ES: the sampled generations are the same with or without it)
        let start = unit_start(&problem.dims);
        match executor.evaluate(problem, std::slice::from_ref(&start))?.pop() {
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
        let results = executor.evaluate(problem, &xs)?;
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
