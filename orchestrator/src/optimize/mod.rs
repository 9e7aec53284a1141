//! `gait optimize`: CMA-ES over chosen parameters within their bounds, scored by the gated
//! [`crate::scores::Score`], evaluations in parallel (one set of FMU instances per worker),
//! early stop on a fall, a checkpoint after every generation, resumable, reproducible from a seed.
//!
//! Episodes run the scenario one second past its duration (a fall there counts too; the gait is
//! scored over the scenario's own window, so an episode scores what `gait run` reports); the search
//! works in the unit cube, x ∈ [0, 1]ⁿ ↦ lo + x·(hi − lo), candidates outside it are clipped for
//! the run and pay a penalty proportional to their squared distance from it.
//!
//! Extra starts (`--also-start body=mid-stride-40-90.ssv`): each candidate also runs the scenario
//! with that component's parameter set replaced (another start pose), and scores the mean over all
//! its starts. A search from one start fits a trajectory from that state: a set of session 7,
//! found from the 1 m/s start alone, fell from the same pose at 0.9 m/s (at 7.85 s) and at 1.2 m/s
//! (at 1.6 s). The mean (not the minimum) keeps the progress on each start visible to the search.
//!
//! Extra scenarios (`--also-scenario scenarios/freezing.toml`): each candidate also runs
//! another scenario (its own start, schedule, settings and duration, the searched values on top)
//! and that episode's score joins the mean. A behaviour the main scenario cannot pay for (a
//! restart after a freeze) is searched together with the one it must not cost (walking).

pub mod checkpoint;
pub mod problem;
pub mod ray;
pub mod recipe;
pub mod search;

pub use checkpoint::{Checkpoint, SearchSettings};
pub use problem::{
    best_parameter_set, cpg_parameters, dimensions, expand_parameter_files, perturbation_signs, problem,
    searched_components, Also, Combine, Dimension, Evaluation, ExtraStart, Problem,
};
pub use search::{best_set_file, evaluate_all, load_system, objective, search, unit_start, Executor, SearchOptions};
