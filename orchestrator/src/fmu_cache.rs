//! Extracted FMUs, kept by the SHA-256 of the archive: an FMU is unzipped once per content, not
//! once per run or per worker (body.fmu bundles 14.5 MB of Simbody; unzipping it was 8–10 % of a
//! 6 s run). The cache is `$GAIT_FMU_CACHE`, else `$XDG_CACHE_HOME/gait/fmu`, else
//! `~/.cache/gait/fmu`. An entry is extracted into a private folder and renamed into place whole,
//! so a reader never sees a half (two processes racing both extract; the first rename wins).
//! Entries unused for [`KEEP_DAYS`] are removed when another is added. An archive file seen
//! before is found by its stamp (length, mtime, inode; [`by_stamp`]) without being read again.

use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

/// An entry not used for this long goes when a new one is made.
pub const KEEP_DAYS: u64 = 30;

/// Written last into an entry: its presence says the extraction is whole. Touched on each use.
const COMPLETE: &str = ".gait-complete";

/// The cache's folder.
pub fn folder() -> PathBuf {
    if let Some(dir) = std::env::var_os("GAIT_FMU_CACHE") {
        return PathBuf::from(dir);
    }
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .filter(|p| p.is_absolute())
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .unwrap_or_else(std::env::temp_dir);
    base.join("gait").join("fmu")
}

/// The extracted folder of the archive `bytes` (named `name` in messages), made if missing.
/// `extract(dir)` unzips into `dir`.
pub fn extracted(
    bytes: &[u8],
    name: &str,
    extract: impl FnOnce(&Path) -> Result<(), String>,
) -> Result<PathBuf, String> {
    extracted_in(&folder(), bytes, name, extract)
}

/// As [`extracted`], in the cache folder `cache`.
pub fn extracted_in(
    cache: &Path,
    bytes: &[u8],
    name: &str,
    extract: impl FnOnce(&Path) -> Result<(), String>,
) -> Result<PathBuf, String> {
    let hash = hex(&Sha256::digest(bytes));
    let entry = cache.join(format!("{name}-{}", &hash[..16]));
    if entry.join(COMPLETE).is_file() {
        touch(&entry.join(COMPLETE));
        return Ok(entry);
    }
    std::fs::create_dir_all(cache).map_err(|e| format!("cannot make the FMU cache {}: {e}", cache.display()))?;
    let partial = tempfile::Builder::new()
        .prefix(&format!(".{name}-"))
        .tempdir_in(cache)
        .map_err(|e| format!("cannot make a folder in the FMU cache {}: {e}", cache.display()))?;
    extract(partial.path())?;
    std::fs::write(partial.path().join(COMPLETE), hash.as_bytes())
        .map_err(|e| format!("cannot write into the FMU cache {}: {e}", cache.display()))?;
    let partial = partial.keep();
    if std::fs::rename(&partial, &entry).is_err() {
        // another process made it first (or an incomplete leftover is in the way)
        if entry.join(COMPLETE).is_file() {
            std::fs::remove_dir_all(&partial).ok();
        } else {
            std::fs::remove_dir_all(&entry).ok();
            std::fs::rename(&partial, &entry)
                .map_err(|e| format!("cannot place {} in the FMU cache: {e}", entry.display()))?;
        }
    }
    prune(cache, &entry);
    Ok(entry)
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Where the stamps of archives seen before are kept (one small file per archive path).
const STAMPS: &str = ".stamps";

/// What identifies an archive's content without reading it: its length, modification time (ns)
/// and inode, as build tools take a file's mtime for its content.
fn stamp_of(archive: &Path) -> Option<String> {
    use std::os::unix::fs::MetadataExt;
    let m = std::fs::metadata(archive).ok()?;
    Some(format!("{} {} {} {}", m.len(), m.mtime(), m.mtime_nsec(), m.ino()))
}

/// The stamp file of an archive path in `cache`.
fn stamp_file(cache: &Path, archive: &Path) -> Option<PathBuf> {
    let path = std::fs::canonicalize(archive).ok()?;
    let key = hex(&Sha256::digest(path.as_os_str().as_encoded_bytes())[..8]);
    Some(cache.join(STAMPS).join(key))
}

/// The extracted folder of the archive file `archive`: found by its stamp, without reading it,
/// when it is unchanged since it was last extracted here (same length, mtime and inode; hashing
/// 14.5 MB of body.fmu on every start cost about as much as the rest of the start-up), else
/// made by `extract` (which reads, hashes and extracts it, [`extracted`]) and noted.
pub fn by_stamp<E>(archive: &Path, extract: impl FnOnce() -> Result<PathBuf, E>) -> Result<PathBuf, E> {
    by_stamp_in(&folder(), archive, extract)
}

/// As [`by_stamp`], in the cache folder `cache`.
pub fn by_stamp_in<E>(
    cache: &Path,
    archive: &Path,
    extract: impl FnOnce() -> Result<PathBuf, E>,
) -> Result<PathBuf, E> {
    let file = stamp_file(cache, archive);
    // taken before the archive is read: one changed while it is read is not noted as this content
    let stamp = stamp_of(archive);
    if let (Some(file), Some(stamp)) = (&file, &stamp) {
        if let Some(entry) = noted(cache, file, stamp) {
            touch(&entry.join(COMPLETE));
            return Ok(entry);
        }
    }
    let entry = extract()?;
    // best effort: without the note the next start hashes the archive again
    if let (Some(file), Some(stamp), Some(name)) = (file, stamp, entry.file_name().and_then(|n| n.to_str())) {
        if std::fs::create_dir_all(cache.join(STAMPS)).is_ok() {
            crate::files::write_atomically_unsynced(&file, format!("{stamp} {name}\n").as_bytes()).ok();
        }
    }
    Ok(entry)
}

/// The whole entry the stamp file `file` names for `stamp`, if any.
fn noted(cache: &Path, file: &Path, stamp: &str) -> Option<PathBuf> {
    let text = std::fs::read_to_string(file).ok()?;
    let (was, name) = text.trim_end().rsplit_once(' ')?;
    let entry = cache.join(name);
    (was == stamp && !name.contains('/') && entry.join(COMPLETE).is_file()).then_some(entry)
}

fn touch(file: &Path) {
    if let Ok(f) = std::fs::File::options().append(true).open(file) {
        f.set_modified(SystemTime::now()).ok();
    }
}

/// Remove the entries (and leftover partial folders) not used for [`KEEP_DAYS`], except `keep`.
fn prune(cache: &Path, keep: &Path) {
    let old = Duration::from_secs(KEEP_DAYS * 24 * 3600);
    let Ok(entries) = std::fs::read_dir(cache) else { return };
    for e in entries.flatten() {
        let path = e.path();
        if path == keep || !path.is_dir() || e.file_name() == STAMPS {
            continue;
        }
        let stamp = path.join(COMPLETE);
        let used = std::fs::metadata(if stamp.exists() { &stamp } else { &path })
            .and_then(|m| m.modified())
            .ok();
        if used.is_some_and(|t| t.elapsed().is_ok_and(|age| age > old)) {
            std::fs::remove_dir_all(&path).ok();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_archive_is_extracted_once_per_content() {
        let dir = tempfile::tempdir().unwrap();
        let cache = dir.path();
        let mut made = 0;
        let mut extract = |into: &Path| {
            made += 1;
            std::fs::write(into.join("x"), "x").map_err(|e| e.to_string())
        };
        let a = extracted_in(cache, b"one", "m", &mut extract).unwrap();
        let again = extracted_in(cache, b"one", "m", &mut extract).unwrap();
        let b = extracted_in(cache, b"two", "m", &mut extract).unwrap();
        assert_eq!(a, again);
        assert_ne!(a, b);
        assert_eq!(made, 2);
        assert!(a.join("x").is_file() && a.starts_with(dir.path()));
        // a failed extraction leaves no entry behind
        let e = extracted_in(cache, b"three", "m", |_| Err("broken".into())).unwrap_err();
        assert_eq!(e, "broken");
        let names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
    }

    #[test]
    fn an_unchanged_archive_is_found_without_reading_it_and_a_changed_one_is_not() {
        let dir = tempfile::tempdir().unwrap();
        let cache = dir.path().join("cache");
        let archive = dir.path().join("m.fmu");
        let made = std::cell::Cell::new(0);
        let extract = |content: &[u8]| {
            made.set(made.get() + 1);
            extracted_in(&cache, content, "m", |into| {
                std::fs::write(into.join("x"), "x").map_err(|e| e.to_string())
            })
        };
        std::fs::write(&archive, b"one").unwrap();
        let entry = by_stamp_in(&cache, &archive, || extract(b"one")).unwrap();
        assert_eq!(made.get(), 1, "nothing noted yet: extracted");
        let again = by_stamp_in(&cache, &archive, || -> Result<PathBuf, String> { panic!("read again") }).unwrap();
        assert_eq!(again, entry);
        // new content of the same length: the mtime (or the inode) differs
        std::thread::sleep(Duration::from_millis(20));
        std::fs::write(&archive, b"two").unwrap();
        let other = by_stamp_in(&cache, &archive, || extract(b"two")).unwrap();
        assert_eq!(made.get(), 2);
        assert_ne!(other, entry);
        // an entry that is gone is not found either
        std::fs::remove_dir_all(&other).unwrap();
        assert_eq!(by_stamp_in(&cache, &archive, || extract(b"two")).unwrap(), other);
        assert_eq!(made.get(), 3);
        // a failed extraction is the caller's error, and notes nothing
        std::fs::write(&archive, b"three").unwrap();
        let e = by_stamp_in(&cache, &archive, || Err::<PathBuf, _>("broken")).unwrap_err();
        assert_eq!(e, "broken");
        by_stamp_in(&cache, &archive, || extract(b"three")).unwrap();
        assert_eq!(made.get(), 4);
        // the stamps survive pruning
        prune(&cache, &cache.join("none"));
        assert!(cache.join(STAMPS).is_dir());
    }
}
