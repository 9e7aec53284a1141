//! Where the test suites find the project and its packaged FMUs.

use std::path::PathBuf;

pub fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// `GAIT_FMU_DIR` (as `cargo xtask test` sets it), else `target/fmu`.
pub fn fmu_dir() -> PathBuf {
    std::env::var_os("GAIT_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/fmu"))
}
