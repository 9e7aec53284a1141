//! Search recipes: a whole search as a file (TOML) that `gait optimize <recipe>` runs: the
//! scenario and the other episodes of each candidate, the sets it starts from, the objective and
//! how the episodes combine, the searched parameters and their bounds, and the CMA-ES settings.
//! Paths are relative to the recipe file that names them. `gait optimize` given flags instead builds the same
//! recipe from them and leaves it in its output folder (`recipe.toml`), so every search can be
//! rerun from a file.
//!
//! ```toml
//! description = "what the search is for"
//! produces = "../params/cpg/walk-freeze.ssv"      # the set its best.ssv reproduces (checked)
//! scenario = "../scenarios/search/walk-10s.toml"
//! also_scenarios = ["../scenarios/freezing.toml"]
//! perturbed = [0.003, 0.003]                     # every episode again with values moved ±0.3 %
//! pushes = [[60.0, 4.5], [-60.0, 5.0]]           # the scenario again, pushed at the pelvis (N, s)
//! start = { cpg = "../params/cpg/walk-freeze-25.ssv" }
//! objective = "checks"
//! combine = "primary"
//! parameters = ["cpg.reflex.ta_length", "cpg.gain.ankle.flex"]
//! generations = 30
//! population = 16
//! sigma = 0.01
//! seed = 43
//! [bounds]
//! "cpg.gain.ankle.flex" = [0.0, 2.0]
//! ```
//!
//! A recipe may extend another, as a scenario does: `base = "geyer-herr-ta.toml"` takes every
//! field of that recipe but its `description` and `produces` (they describe the base's own
//! result), and the file's own fields override them. `[bounds]` and `start` are merged name by
//! name; any other field, `parameters` included, is replaced whole. So a stage that changes the
//! episodes or the CMA-ES settings of a search names the searched values and bounds once.

use super::problem::{Also, Combine, ProblemSpec};
use crate::scenario::{joined, overlay, Scenario, MAX_BASES};
use crate::scores::Objective;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Another start of each candidate: the scenario with `component`'s parameter set replaced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OtherStart {
    pub component: String,
    pub set: PathBuf,
}

/// A search, as a recipe file holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Recipe {
    #[serde(default)]
    pub description: String,
    /// the parameter set the recipe's `best.ssv` reproduces byte for byte (checked at the end of
    /// a search that ran the recipe's own generations)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub produces: Option<PathBuf>,
    /// the scenario of each candidate's first episode
    pub scenario: PathBuf,
    /// other scenarios each candidate also runs (`--also-scenario`)
    #[serde(default)]
    pub also_scenarios: Vec<PathBuf>,
    /// the scenario from other starts (`--also-start`)
    #[serde(default)]
    pub also_starts: Vec<OtherStart>,
    /// every episode again with each searched value v at v·(1 ± size), the k-th size with the
    /// k-th fixed draw of signs (`--also-perturbed`)
    #[serde(default)]
    pub perturbed: Vec<f64>,
    /// the scenario again with a push at the pelvis, [force N, time s] each, held 0.2 s
    /// (`--also-pushed FORCE@TIME`)
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pushes: Vec<[f64; 2]>,
    /// parameter sets replacing the scenarios' own in every episode (`--start`)
    #[serde(default)]
    pub start: BTreeMap<String, PathBuf>,
    #[serde(default)]
    pub objective: Objective,
    #[serde(default)]
    pub combine: Combine,
    /// the searched `component.variable` names, in order (default: the 46 CPG parameters)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parameters: Option<Vec<String>>,
    pub generations: u64,
    /// λ (default 4 + ⌊3 ln n⌋)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub population: Option<usize>,
    /// the initial step size, a share of each parameter's range
    pub sigma: f64,
    pub seed: u64,
    /// bounds replacing the model description's, `name = [lo, hi]`
    #[serde(default)]
    pub bounds: BTreeMap<String, [f64; 2]>,
}

/// Whether a file is a recipe (it names a `scenario`) rather than a scenario (it has a
/// `duration`); a file with neither is what its `base` is.
pub fn is_recipe(path: &Path) -> bool {
    let mut path = path.to_path_buf();
    for _ in 0..=MAX_BASES {
        let Some(table) = std::fs::read_to_string(&path)
            .ok()
            .and_then(|t| t.parse::<toml::Table>().ok())
        else {
            return false;
        };
        match (
            table.contains_key("scenario"),
            table.contains_key("duration"),
            table.get("base"),
        ) {
            (true, false, _) => return true,
            (false, false, Some(toml::Value::String(base))) => {
                path = joined(path.parent().unwrap_or(Path::new(".")), base);
            }
            _ => return false,
        }
    }
    false
}

/// The fields of a recipe file with its `base` chain applied, every path made relative to the
/// working folder (each path is relative to the file that names it).
fn resolved_table(path: &Path, depth: usize) -> Result<toml::Table, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read recipe {}: {e}", path.display()))?;
    let mut own: toml::Table =
        toml::from_str(&text).map_err(|e| format!("recipe {}: not a search recipe: {e}", path.display()))?;
    resolve_paths(&mut own, path.parent().unwrap_or(Path::new(".")));
    let Some(base) = own.remove("base") else {
        return Ok(own);
    };
    let toml::Value::String(base) = base else {
        return Err(format!(
            "recipe {}: base = {base}: expected the path of a recipe file",
            path.display()
        ));
    };
    if depth >= MAX_BASES {
        return Err(format!(
            "recipe {}: base {base:?}: more than {MAX_BASES} recipes extend each other (a cycle?)",
            path.display()
        ));
    }
    let mut merged = resolved_table(&joined(path.parent().unwrap_or(Path::new(".")), &base), depth + 1)?;
    // the base's own result and its words about it are not the variant's
    merged.remove("description");
    merged.remove("produces");
    overlay(&mut merged, own, &["bounds", "start"]);
    Ok(merged)
}

/// A recipe table's paths (`produces`, `scenario`, `also_scenarios`, `also_starts[].set`, the
/// sets of `start`), relative to `dir`, as paths relative to the working folder. The fields are
/// those [`Recipe::with_paths`] maps: a new path field goes into both (this one works on one
/// file's table, before its base is applied, that one on the whole recipe).
fn resolve_paths(table: &mut toml::Table, dir: &Path) {
    let fix = |v: &mut toml::Value| {
        if let toml::Value::String(p) = v {
            *v = toml::Value::String(resolve(dir, Path::new(p.as_str())).display().to_string());
        }
    };
    for key in ["produces", "scenario"] {
        table.get_mut(key).map(fix);
    }
    if let Some(toml::Value::Array(files)) = table.get_mut("also_scenarios") {
        files.iter_mut().for_each(fix);
    }
    if let Some(toml::Value::Array(starts)) = table.get_mut("also_starts") {
        for start in starts {
            if let toml::Value::Table(start) = start {
                start.get_mut("set").map(fix);
            }
        }
    }
    if let Some(toml::Value::Table(sets)) = table.get_mut("start") {
        sets.iter_mut().for_each(|(_, v)| fix(v));
    }
}

impl Recipe {
    /// Read a recipe, its `base` chain applied; its paths become relative to the working folder.
    pub fn read(path: &Path) -> Result<Recipe, String> {
        let table = resolved_table(path, 0)?;
        let recipe: Recipe = toml::Value::Table(table)
            .try_into()
            .map_err(|e| format!("recipe {}: not a search recipe: {e}", path.display()))?;
        recipe.check().map_err(|e| format!("recipe {}: {e}", path.display()))?;
        Ok(recipe)
    }

    /// The same recipe with every path mapped (the fields of [`resolve_paths`]).
    pub fn with_paths(self, f: impl Fn(&Path) -> PathBuf) -> Recipe {
        Recipe {
            produces: self.produces.as_deref().map(&f),
            scenario: f(&self.scenario),
            also_scenarios: self.also_scenarios.iter().map(|p| f(p)).collect(),
            also_starts: self
                .also_starts
                .into_iter()
                .map(|s| OtherStart { set: f(&s.set), ..s })
                .collect(),
            start: self.start.into_iter().map(|(c, p)| (c, f(&p))).collect(),
            ..self
        }
    }

    /// Refuse values the search cannot run with, naming them.
    pub fn check(&self) -> Result<(), String> {
        for size in &self.perturbed {
            if !(size.is_finite() && *size > 0.0 && *size < 1.0) {
                return Err(format!(
                    "perturbed {size} (--also-perturbed): expected a share in (0, 1), e.g. 0.01"
                ));
            }
        }
        for (name, [lo, hi]) in &self.bounds {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(format!("bounds of {name}: [{lo}, {hi}] need finite min < max"));
            }
        }
        Ok(())
    }

    /// The episodes of each candidate besides the scenario's own, in their order: the other
    /// starts, the other scenarios, the pushed scenarios, then for each perturbation the
    /// scenario and each other scenario with the values moved.
    pub fn also(&self) -> Vec<Also> {
        let mut out: Vec<Also> = self
            .also_starts
            .iter()
            .map(|s| Also::Start {
                component: s.component.clone(),
                file: s.set.clone(),
            })
            .collect();
        out.extend(self.also_scenarios.iter().cloned().map(Also::Scenario));
        out.extend(self.pushes.iter().map(|&[force, at]| Also::Pushed { force, at }));
        for (index, &size) in (0u64..).zip(&self.perturbed) {
            out.push(Also::Perturbed { index, size, of: None });
            out.extend(self.also_scenarios.iter().map(|file| Also::Perturbed {
                index,
                size,
                of: Some(file.clone()),
            }));
        }
        out
    }

    /// The search problem the recipe describes, its scenario read.
    pub fn spec(&self) -> Result<ProblemSpec, String> {
        Ok(ProblemSpec {
            scenario: Scenario::read(&self.scenario)?,
            params: self.parameters.clone(),
            bounds: self.bounds.iter().map(|(n, [lo, hi])| (n.clone(), *lo, *hi)).collect(),
            also: self.also(),
            start_sets: self.start.iter().map(|(c, p)| (c.clone(), p.clone())).collect(),
            objective: self.objective,
            combine: self.combine,
        })
    }

    /// The recipe as a file that reruns the search from anywhere: every path absolute.
    pub fn to_portable_toml(&self) -> Result<String, String> {
        let portable = self
            .clone()
            .with_paths(|p| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()));
        toml::to_string(&portable).map_err(|e| format!("the recipe does not serialize: {e}"))
    }
}

/// A recipe's path, relative to the recipe's folder, as one relative to the working folder.
fn resolve(dir: &Path, p: &Path) -> PathBuf {
    match p.to_str() {
        Some(s) if p.is_relative() => joined(dir, s),
        _ => p.to_path_buf(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn recipe(text: &str) -> Result<Recipe, String> {
        let dir = tempfile::tempdir().unwrap();
        let sub = dir.path().join("recipes");
        std::fs::create_dir(&sub).unwrap();
        let file = sub.join("r.toml");
        std::fs::write(&file, text).unwrap();
        Recipe::read(&file).map(|r| r.with_paths(|p| p.strip_prefix(dir.path()).unwrap_or(p).to_path_buf()))
    }

    #[test]
    fn a_recipe_names_its_episodes_in_order_with_paths_from_its_folder() {
        let r = recipe(
            "scenario = '../scenarios/walk.toml'\nalso_scenarios = ['../scenarios/freeze.toml']\n\
             also_starts = [{ component = 'body', set = '../params/body/fast.ssv' }]\nperturbed = [0.01, 0.02]\n\
             pushes = [[60.0, 4.5], [-60.0, 5.0]]\n\
             start = { cpg = '../params/cpg/x.ssv' }\nobjective = 'checks'\ncombine = 'primary'\n\
             generations = 3\nsigma = 0.1\nseed = 7\n[bounds]\n'cpg.a' = [0.0, 2.0]",
        )
        .unwrap();
        assert_eq!(r.scenario, Path::new("scenarios/walk.toml"));
        assert_eq!(r.start["cpg"], Path::new("params/cpg/x.ssv"));
        let shown: Vec<String> = r.also().iter().map(|a| a.to_string()).collect();
        assert_eq!(
            shown,
            [
                "body=params/body/fast.ssv",
                "scenario:scenarios/freeze.toml",
                "pushed:60@4.5",
                "pushed:-60@5",
                "perturbed:0:0.01",
                "perturbed:0:0.01:scenarios/freeze.toml",
                "perturbed:1:0.02",
                "perturbed:1:0.02:scenarios/freeze.toml"
            ]
        );
        assert_eq!((r.objective, r.combine), (Objective::Checks, Combine::Primary));
    }

    #[test]
    fn bad_recipes_are_named() {
        let base = "scenario = 's.toml'\ngenerations = 1\nsigma = 0.1\nseed = 1\n";
        for (extra, named) in [
            ("perturbed = [1.5]", "perturbed 1.5"),
            ("[bounds]\n'cpg.a' = [2.0, 1.0]", "bounds of cpg.a"),
            ("speed = 3", "speed"),
            ("objective = 'fast'", "fast"),
        ] {
            let e = recipe(&format!("{base}{extra}")).unwrap_err();
            assert!(e.contains(named), "{extra}: {e}");
        }
        let e = recipe("scenario = 's.toml'").unwrap_err();
        assert!(e.contains("generations"), "{e}");
    }

    #[test]
    fn a_portable_recipe_reads_back_the_same() {
        let r = recipe(
            "scenario = '../s.toml'\nperturbed = [0.003]\nparameters = ['cpg.a', 'cpg.b']\ngenerations = 2\n\
             population = 4\nsigma = 0.1\nseed = 1\nalso_starts = [{ component = 'body', set = 'b.ssv' }]\n[bounds]\n'cpg.a' = [0.0, 2.0]",
        )
        .unwrap();
        let text = r.to_portable_toml().unwrap();
        let back: Recipe = toml::from_str(&text).unwrap();
        let absolute = r.clone().with_paths(|p| std::path::absolute(p).unwrap());
        assert_eq!(back, absolute);
        assert!(is_recipe_text(&text));
    }

    #[test]
    fn a_recipe_extends_its_base_with_each_path_from_the_file_that_names_it() {
        let dir = tempfile::tempdir().unwrap();
        let (recipes, stages) = (dir.path().join("recipes"), dir.path().join("recipes/stages"));
        std::fs::create_dir_all(&stages).unwrap();
        std::fs::write(
            recipes.join("walk.toml"),
            "description = 'the walk'\nproduces = '../params/walk.ssv'\nscenario = '../scenarios/walk.toml'\n\
             start = { cpg = '../params/start.ssv', body = '../params/body.ssv' }\nobjective = 'physiological'\n\
             parameters = ['cpg.a', 'cpg.b']\ngenerations = 300\npopulation = 24\nsigma = 0.12\nseed = 1\n\
             [bounds]\n'cpg.a' = [0.0, 2.0]\n'cpg.b' = [0.0, 3.0]",
        )
        .unwrap();
        let stage = stages.join("robust.toml");
        std::fs::write(
            &stage,
            "base = '../walk.toml'\nstart = { cpg = '../../params/walk.ssv' }\nperturbed = [0.05]\n\
             sigma = 0.05\nseed = 2\n[bounds]\n'cpg.b' = [0.5, 1.5]",
        )
        .unwrap();
        assert!(
            is_recipe(&stage),
            "a recipe that names no scenario of its own is what its base is"
        );
        let r = Recipe::read(&stage)
            .unwrap()
            .with_paths(|p| p.strip_prefix(dir.path()).unwrap_or(p).to_path_buf());
        assert_eq!(r.scenario, Path::new("scenarios/walk.toml"));
        assert_eq!(r.start["cpg"], Path::new("params/walk.ssv"), "the stage's own start");
        assert_eq!(r.start["body"], Path::new("params/body.ssv"), "the base's other start");
        assert_eq!(r.parameters, Some(vec!["cpg.a".to_string(), "cpg.b".to_string()]));
        assert_eq!(r.bounds["cpg.a"], [0.0, 2.0]);
        assert_eq!(r.bounds["cpg.b"], [0.5, 1.5]);
        assert_eq!(
            (r.objective, r.perturbed.as_slice()),
            (Objective::Physiological, &[0.05][..])
        );
        assert_eq!((r.generations, r.population, r.sigma, r.seed), (300, Some(24), 0.05, 2));
        assert_eq!(
            (r.description.as_str(), r.produces),
            ("", None),
            "the base's result is not the stage's"
        );

        std::fs::write(recipes.join("walk.toml"), "base = 'stages/robust.toml'").unwrap();
        let e = Recipe::read(&stage).unwrap_err();
        assert!(e.contains("a cycle?"), "{e}");
        // a scenario extending another is no recipe
        let scenario = recipes.join("variant.toml");
        std::fs::write(recipes.join("s.toml"), "duration = 2.0").unwrap();
        std::fs::write(&scenario, "base = 's.toml'\nname = 'variant'").unwrap();
        assert!(!is_recipe(&scenario));
    }

    fn is_recipe_text(text: &str) -> bool {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("r.toml");
        std::fs::write(&f, text).unwrap();
        is_recipe(&f)
    }
}
