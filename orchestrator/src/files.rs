//! Files written so that a reader, or a kill, never sees half of one.

use std::path::Path;

/// Replace `path` with `bytes` so that a reader (or a kill) sees the old file or the new one,
/// never a part: a temporary file beside it, synced to disk, renamed over it.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    replace(path, bytes, true)
}

/// As [`write_atomically`] without the sync: a reader or a killed process still sees the old
/// file or the new one (the kernel keeps the written pages), only a power loss may not. For
/// files that a later write supersedes within seconds, such as a running run's summary, where
/// the sync cost up to 16 ms each.
pub fn write_atomically_unsynced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    replace(path, bytes, false)
}

fn replace(path: &Path, bytes: &[u8], sync: bool) -> std::io::Result<()> {
    use std::io::Write;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.partial"));
    let mut f = std::fs::File::create(&tmp)?;
    f.write_all(bytes)?;
    if sync {
        f.sync_all()?;
    }
    drop(f);
    std::fs::rename(&tmp, path)
}
