//! Packaging: a cdylib and its model description zipped into `target/fmu/<name>.fmu` with the
//! FMI 2.0 layout (`modelDescription.xml`, `binaries/linux64/<modelIdentifier>.so`).

use anyhow::{bail, Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// An FMU of the project: its name, the cargo package, the cdylib's file stem, and shared
/// libraries bundled beside the binary (found through its `$ORIGIN` run path).
pub struct FmuCrate {
    pub name: &'static str,
    pub package: &'static str,
    pub lib: &'static str,
    pub bundle: &'static [&'static str],
}

pub const FMUS: &[FmuCrate] = &[
    FmuCrate {
        name: "cpg",
        package: "cpg-fmu",
        lib: "cpg",
        bundle: &[],
    },
    FmuCrate {
        name: "body",
        package: "body-fmu",
        lib: "body",
        bundle: &[
            "/usr/lib/x86_64-linux-gnu/libSimTKsimbody.so.3.7",
            "/usr/lib/x86_64-linux-gnu/libSimTKmath.so.3.7",
            "/usr/lib/x86_64-linux-gnu/libSimTKcommon.so.3.7",
        ],
    },
    // a signal source for a packed scenario's schedules (fmu/schedule)
    FmuCrate {
        name: "schedule",
        package: "schedule-fmu",
        lib: "schedule",
        bundle: &[],
    },
    // a test FMU for the master algorithms (tests/fmus/integrator)
    FmuCrate {
        name: "integrator",
        package: "integrator-fmu",
        lib: "integrator",
        bundle: &[],
    },
    // a test FMU with Integer and Boolean ports (tests/fmus/counter)
    FmuCrate {
        name: "counter",
        package: "counter-fmu",
        lib: "counter",
        bundle: &[],
    },
];

/// FMUs also packaged as FMI 3.0 archives (`<name>3.fmu`): the same library, which exports both
/// APIs (`fmi2-export`'s `api3`), beside the FMI 3.0 description of the same source.
pub const FMI3: &[&str] = &["cpg"];

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

pub fn fmu_path(name: &str) -> PathBuf {
    target_dir().join("fmu").join(format!("{name}.fmu"))
}

pub fn cargo() -> Command {
    let mut c = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    c.current_dir(root());
    c
}

pub fn run(cmd: &mut Command) -> Result<()> {
    let status = cmd.status().with_context(|| format!("cannot start {cmd:?}"))?;
    if !status.success() {
        bail!("{cmd:?} failed with {status}");
    }
    Ok(())
}

/// Build and package the named FMUs (all when empty); returns the .fmu paths.
pub fn package(names: &[String]) -> Result<Vec<PathBuf>> {
    let chosen: Vec<&FmuCrate> = if names.is_empty() {
        FMUS.iter().collect()
    } else {
        names
            .iter()
            .map(|n| {
                FMUS.iter().find(|f| f.name == n).with_context(|| {
                    format!(
                        "unknown FMU {n:?} (known: {})",
                        FMUS.iter().map(|f| f.name).collect::<Vec<_>>().join(", ")
                    )
                })
            })
            .collect::<Result<_>>()?
    };
    let mut build = cargo();
    build.args(["build", "--release"]);
    for f in &chosen {
        build.args(["-p", f.package]);
    }
    run(&mut build)?;
    let mut out = Vec::new();
    for f in chosen {
        out.push(zip_fmu(f, false)?);
        if FMI3.contains(&f.name) {
            out.push(zip_fmu(f, true)?);
        }
    }
    Ok(out)
}

/// Zip an FMU: FMI 2.0 (`<name>.fmu`, `binaries/linux64`) or FMI 3.0 (`<name>3.fmu`,
/// `binaries/x86_64-linux`).
fn zip_fmu(f: &FmuCrate, fmi3: bool) -> Result<PathBuf> {
    let source = root().join("modelDescription").join(format!("{}.toml", f.name));
    let xml2 = fmi2_model_description::source::xml(&source)?;
    let md = fmi2_model_description::parse(&xml2)?;
    md.validate()?;
    let identifier = &md.co_simulation.as_ref().expect("validated").model_identifier;
    let (xml, platform, out) = if fmi3 {
        (
            fmi2_model_description::source::xml3(&source)?,
            "x86_64-linux",
            fmu_path(&format!("{}3", f.name)),
        )
    } else {
        (xml2, "linux64", fmu_path(f.name))
    };
    let so = target_dir().join("release").join(format!("lib{}.so", f.lib));
    std::fs::create_dir_all(out.parent().unwrap())?;
    // write to a temporary file first: a failed packaging never leaves a broken .fmu behind
    let tmp = out.with_extension("fmu.partial");
    let file = std::fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    // fixed timestamps: the same sources give the same archive
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    zip.start_file("modelDescription.xml", opts)?;
    zip.write_all(xml.as_bytes())?;
    zip.add_directory("binaries/", opts)?;
    zip.add_directory(format!("binaries/{platform}/"), opts)?;
    zip.start_file(
        format!("binaries/{platform}/{identifier}.so"),
        opts.unix_permissions(0o755),
    )?;
    zip.write_all(&std::fs::read(&so).with_context(|| format!("cannot read {}", so.display()))?)?;
    for lib in f.bundle {
        let path = Path::new(lib);
        let name = path.file_name().expect("a file").to_string_lossy();
        zip.start_file(format!("binaries/{platform}/{name}"), opts.unix_permissions(0o644))?;
        zip.write_all(
            &std::fs::read(path).with_context(|| format!("cannot read {lib} (is libsimbody-dev installed?)"))?,
        )?;
    }
    zip.finish()?;
    std::fs::rename(&tmp, &out)?;
    Ok(out)
}
