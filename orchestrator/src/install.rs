//! Where the project's own files are (the system, the FMUs, the human reference data, the
//! named scenarios and recipes) when `gait` runs from any folder: beside the running program
//! (a binary in `<checkout>/target/<profile>/`, its FMUs in `<target>/fmu`), else in the
//! checkout it was built from. A path a user gives is taken as given.

use std::path::{Path, PathBuf};

/// The system structure the project runs.
pub const SYSTEM: &str = "system/SystemStructure.ssd";
/// The human reference kinematics (its ground forces and EMG timing beside it).
pub const REFERENCE: &str = "data/gait/kinematics_winter_normal_cadence.csv";

/// The checkout this program was built from.
fn built_from() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the orchestrator lives in the workspace")
        .to_path_buf()
}

/// The running program's folder and its ancestors.
fn beside_program() -> Vec<PathBuf> {
    let exe = std::env::current_exe().and_then(|p| p.canonicalize());
    exe.ok()
        .map(|p| p.ancestors().skip(1).map(Path::to_path_buf).collect())
        .unwrap_or_default()
}

/// Where an installation's file is: `relative` under the first ancestor of the program that
/// holds it, else under the checkout the program was built from; an error names both places.
pub fn file(relative: &str) -> Result<PathBuf, String> {
    let mut roots = beside_program();
    roots.push(built_from());
    roots
        .iter()
        .map(|r| r.join(relative))
        .find(|p| p.exists())
        .ok_or_else(|| {
            format!(
                "{relative} is neither beside this program ({}) nor in the checkout it was built from ({}): \
                 give its path",
                std::env::current_exe()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default(),
                built_from().display()
            )
        })
}

/// The installation's root: the folder holding its system structure ([`SYSTEM`]).
pub fn root() -> Result<PathBuf, String> {
    let system = file(SYSTEM)?;
    let root = system
        .ancestors()
        .nth(2)
        .expect("system/SystemStructure.ssd has a root");
    Ok(root.canonicalize().unwrap_or_else(|_| root.to_path_buf()))
}

/// The folder of the project's packaged FMUs: `fmu` in the program's target folder
/// (`<target>/<profile>/gait` → `<target>/fmu`, where `cargo xtask package` writes them), else
/// the building checkout's `target/fmu`.
pub fn fmu_dir() -> Result<PathBuf, String> {
    let beside = beside_program().into_iter().nth(1).map(|target| target.join("fmu"));
    beside
        .filter(|d| d.is_dir())
        .or_else(|| Some(built_from().join("target/fmu")).filter(|d| d.is_dir()))
        .ok_or_else(|| {
            "no packaged FMUs beside this program nor in the checkout it was built from: run \
             `cargo xtask package`, or give --fmu-dir"
                .to_string()
        })
}

/// Where a run, a search or a robustness report finds its system, FMUs and human reference (the
/// machine's side of it; the command-line flags of all three). Each is the installation's
/// unless given.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct Setup {
    /// the system structure (default: the installation's system/SystemStructure.ssd)
    #[arg(long)]
    pub system: Option<PathBuf>,
    /// where the FMUs are (default: the installation's, `cargo xtask package` writes them)
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// the human reference kinematics for S_kin, its ground forces and EMG timing beside it
    /// (default: the installation's data/gait/kinematics_winter_normal_cadence.csv)
    #[arg(long)]
    pub reference: Option<PathBuf>,
}

impl Setup {
    /// The given files, nothing from the installation.
    pub fn given(system: &Path, fmu_dir: &Path, reference: &Path) -> Setup {
        Setup {
            system: Some(system.to_path_buf()),
            fmu_dir: Some(fmu_dir.to_path_buf()),
            reference: Some(reference.to_path_buf()),
        }
    }

    pub fn system_file(&self) -> Result<PathBuf, String> {
        self.system.clone().map_or_else(|| file(SYSTEM), Ok)
    }

    pub fn fmus(&self) -> Result<PathBuf, String> {
        self.fmu_dir.clone().map_or_else(fmu_dir, Ok)
    }

    pub fn reference_file(&self) -> Result<PathBuf, String> {
        self.reference.clone().map_or_else(|| file(REFERENCE), Ok)
    }
}

/// A named file of a folder (`scenarios/NAME.toml`, `recipes/NAME.toml`): in the working
/// directory's folder when it holds it (a user's own), else the installation's; a path (ending in
/// `.toml`, or with a folder) as given. A name may hold dots (`speed-1.0`); a bare file name that
/// no folder holds but the working directory does is that file.
pub fn named(name: &str, folder: &str) -> PathBuf {
    let p = Path::new(name);
    if name.ends_with(".toml") || p.components().count() > 1 {
        return p.to_path_buf();
    }
    let relative = format!("{folder}/{name}.toml");
    let local = PathBuf::from(&relative);
    if local.exists() {
        return local;
    }
    match file(&relative) {
        Ok(installed) => installed,
        Err(_) if p.is_file() => p.to_path_buf(),
        Err(_) => local,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_and_a_named_scenario_are_found_from_anywhere() {
        // the test binary lives in <target>/debug/deps: not an ancestor of the data, so the
        // building checkout answers
        let reference = file(REFERENCE).unwrap();
        assert!(
            reference.ends_with(REFERENCE) && reference.is_file(),
            "{}",
            reference.display()
        );
        assert!(named("normal", "scenarios").is_file());
        assert_eq!(named("x/normal", "scenarios"), PathBuf::from("x/normal"));
        assert_eq!(named("a.toml", "scenarios"), PathBuf::from("a.toml"));
        // a dotted name is a name
        assert!(named("speed-1.0", "scenarios").ends_with("scenarios/speed-1.0.toml"));
        let e = file("data/no-such-file.csv").unwrap_err();
        assert!(
            e.contains("data/no-such-file.csv") && e.contains("give its path"),
            "{e}"
        );
    }
}
