//! `gait.ssp`: the system structure and its FMUs in one zip (SSP 1.0), as fmpy's
//! `simulate_ssp` and other SSP tools read it.

use crate::ssd::SystemStructure;
use crate::system::fmu_file;
use std::io::Write;
use std::path::Path;

pub fn pack(ssd_path: &Path, fmu_dir: &Path, out: &Path) -> Result<(), String> {
    let ssd = SystemStructure::read(ssd_path)?;
    let xml = std::fs::read(ssd_path).map_err(|e| format!("cannot read {}: {e}", ssd_path.display()))?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let tmp = out.with_extension("ssp.partial");
    let file = std::fs::File::create(&tmp).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let z = |e: zip::result::ZipError| format!("writing {}: {e}", tmp.display());
    zip.start_file("SystemStructure.ssd", opts).map_err(z)?;
    zip.write_all(&xml).map_err(|e| e.to_string())?;
    for c in &ssd.components {
        let path = fmu_file(&c.source, fmu_dir);
        let bytes = std::fs::read(&path).map_err(|e| {
            format!(
                "component {:?}: cannot read {} ({e}); build it with `cargo xtask package`",
                c.name,
                path.display()
            )
        })?;
        zip.start_file(
            c.source.as_str(),
            opts.compression_method(zip::CompressionMethod::Stored),
        )
        .map_err(z)?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(z)?;
    std::fs::rename(&tmp, out).map_err(|e| format!("cannot write {}: {e}", out.display()))
}
