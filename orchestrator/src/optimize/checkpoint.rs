//! The search's checkpoint: the CMA-ES state, the best so far and what the search was started
//! with, written atomically after every generation so that a search killed at any moment resumes
//! to the same result.

use super::problem::{Combine, Dimension, Evaluation};
use crate::cmaes::Cmaes;
use crate::files::write_atomically;
use crate::scores::Objective;
use serde::{Deserialize, Serialize};
use std::path::Path;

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
