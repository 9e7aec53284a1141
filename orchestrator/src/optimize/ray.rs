//! The Ray executor of `gait optimize --ray ADDRESS`: a generation's candidates evaluated as Ray
//! tasks on a cluster, CMA-ES, the score and the checkpoint staying here.
//!
//! Ray has no Rust API, so the seam is a process: `tools/ray_executor.py` (started here, talking
//! JSON lines over its standard input and output) connects to the cluster and runs one task per
//! candidate; each task runs `gait evaluate` (this binary, shipped with the job) on one
//! candidate. The job's files reach the workers as Ray's runtime environment (`working_dir`): a
//! bundle of this binary, the FMUs, the system, the human reference and the installation's
//! scenarios, parameter sets and recipes, with the search's recipe rewritten to point inside it.
//! Every value crosses as JSON that reads back bit for bit, and Ray returns the results in the
//! candidates' order, so a search on Ray gives the local run's checkpoint; a task whose worker
//! dies is retried by Ray.

use super::problem::Evaluation;
use super::recipe::Recipe;
use crate::install::Setup;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};

/// One candidate's result as `gait evaluate` writes it (one JSON line per candidate).
#[derive(Debug, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Wire {
    Ok(Evaluation),
    Err(String),
}

impl Wire {
    pub fn of(r: Result<Evaluation, String>) -> Wire {
        match r {
            Ok(e) => Wire::Ok(e),
            Err(e) => Wire::Err(e),
        }
    }

    fn into_result(self) -> Result<Evaluation, String> {
        match self {
            Wire::Ok(e) => Ok(e),
            Wire::Err(e) => Err(e),
        }
    }
}

/// A running executor: the driver process and the bundle it ships.
pub struct Ray {
    child: Child,
    to_driver: ChildStdin,
    from_driver: BufReader<ChildStdout>,
    _bundle: tempfile::TempDir,
}

/// Copy a folder's files, recursively.
fn copy_tree(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::create_dir_all(to).map_err(|e| format!("cannot create {}: {e}", to.display()))?;
    for entry in std::fs::read_dir(from).map_err(|e| format!("cannot read {}: {e}", from.display()))? {
        let entry = entry.map_err(|e| e.to_string())?;
        let target = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_tree(&entry.path(), &target)?;
        } else {
            std::fs::copy(entry.path(), &target).map_err(|e| format!("cannot copy {}: {e}", entry.path().display()))?;
        }
    }
    Ok(())
}

/// The bundle the workers run in: `gait`, `fmu/`, `system/`, `data/gait/`, `scenarios/`,
/// `params/`, `recipes/` and `recipe.toml` (the search's, its paths inside the bundle).
fn bundle(recipe: &Recipe, setup: &Setup) -> Result<tempfile::TempDir, String> {
    let root = crate::install::root()?;
    let dir = tempfile::Builder::new()
        .prefix("gait-ray-bundle-")
        .tempdir()
        .map_err(|e| format!("cannot create the Ray bundle: {e}"))?;
    let b = dir.path();
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this program: {e}"))?;
    std::fs::copy(&exe, b.join("gait")).map_err(|e| format!("cannot copy {}: {e}", exe.display()))?;
    copy_tree(&setup.fmus()?, &b.join("fmu"))?;
    std::fs::create_dir_all(b.join("system")).map_err(|e| e.to_string())?;
    std::fs::copy(setup.system_file()?, b.join(crate::install::SYSTEM)).map_err(|e| e.to_string())?;
    let reference = setup.reference_file()?;
    std::fs::create_dir_all(b.join("data/gait")).map_err(|e| e.to_string())?;
    for file in [
        reference.clone(),
        reference.with_file_name(crate::metrics::GRF_FILE),
        reference.with_file_name(crate::metrics::EMG_FILE),
    ] {
        let name = file.file_name().expect("a file").to_owned();
        std::fs::copy(&file, b.join("data/gait").join(name))
            .map_err(|e| format!("cannot copy {}: {e}", file.display()))?;
    }
    for folder in ["scenarios", "params", "recipes"] {
        copy_tree(&root.join(folder), &b.join(folder))?;
    }
    // the recipe's files, as paths inside the bundle: they must be the installation's
    let outside = std::cell::RefCell::new(Vec::new());
    let inside = recipe.clone().with_paths(|p| {
        let absolute = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
        let absolute = absolute.canonicalize().unwrap_or(absolute);
        match absolute.strip_prefix(&root) {
            Ok(relative) => relative.to_path_buf(),
            Err(_) => {
                outside.borrow_mut().push(p.display().to_string());
                p.to_path_buf()
            }
        }
    });
    let outside = outside.into_inner();
    if !outside.is_empty() {
        return Err(format!(
            "--ray ships the installation's scenarios and parameter sets ({}), and the search reads {}: \
             copy it into the installation's scenarios/ or params/",
            root.display(),
            outside.join(", ")
        ));
    }
    let text = toml::to_string(&inside).map_err(|e| format!("the recipe does not serialize: {e}"))?;
    std::fs::write(b.join("recipe.toml"), text).map_err(|e| e.to_string())?;
    Ok(dir)
}

/// The Python that runs the driver: `$GAIT_PYTHON`, else the installation's `.venv`.
fn python() -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("GAIT_PYTHON") {
        return Ok(PathBuf::from(p));
    }
    crate::install::file(".venv/bin/python").map_err(|e| {
        format!("the Ray executor needs Python with ray (tools/setup.sh makes .venv), or GAIT_PYTHON: {e}")
    })
}

impl Ray {
    /// Bundle the job and start the driver on the cluster at `address` (`auto`: the running one).
    pub fn start(address: &str, recipe: &Recipe, setup: &Setup) -> Result<Ray, String> {
        let bundle = bundle(recipe, setup)?;
        let driver = crate::install::file("tools/ray_executor.py")?;
        let mut child = Command::new(python()?)
            .arg(&driver)
            .arg("--address")
            .arg(address)
            .arg("--bundle")
            .arg(bundle.path())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("cannot start {}: {e}", driver.display()))?;
        let to_driver = child.stdin.take().expect("piped");
        let mut from_driver = BufReader::new(child.stdout.take().expect("piped"));
        let mut line = String::new();
        from_driver.read_line(&mut line).map_err(|e| e.to_string())?;
        if line.trim() != "ready" {
            let _ = child.wait();
            return Err(format!(
                "the Ray executor did not start (cluster {address}): see its messages above"
            ));
        }
        Ok(Ray {
            child,
            to_driver,
            from_driver,
            _bundle: bundle,
        })
    }

    /// Evaluate a generation on the cluster; the results in the candidates' order.
    pub fn evaluate(&mut self, xs: &[Vec<f64>]) -> Result<Vec<Result<Evaluation, String>>, String> {
        let request = serde_json::json!({ "candidates": xs });
        writeln!(self.to_driver, "{request}").map_err(|e| format!("the Ray executor is gone: {e}"))?;
        self.to_driver
            .flush()
            .map_err(|e| format!("the Ray executor is gone: {e}"))?;
        let mut line = String::new();
        let n = self.from_driver.read_line(&mut line).map_err(|e| e.to_string())?;
        if n == 0 {
            return Err("the Ray executor stopped: see its messages above".into());
        }
        let results: Vec<Wire> =
            serde_json::from_str(&line).map_err(|e| format!("the Ray executor answered what is not results: {e}"))?;
        if results.len() != xs.len() {
            return Err(format!(
                "the Ray executor returned {} results for {} candidates",
                results.len(),
                xs.len()
            ));
        }
        Ok(results.into_iter().map(Wire::into_result).collect())
    }
}

impl Drop for Ray {
    fn drop(&mut self) {
        // the driver holds nothing worth keeping: stop it (the cluster keeps running)
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
