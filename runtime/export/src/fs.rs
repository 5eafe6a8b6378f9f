//! Writing files so that a reader never sees half of one, and a failed write loses nothing.
//!
//! [`write_atomic`] writes into a temporary file beside the target, flushes it to disk and
//! renames it over the target: a full disk or a killed process leaves the old file whole.
//! [`replace_dir`] does the same for a directory of files (`normc tick --out DIR`): the
//! new set is written into a staging directory beside `DIR` and swapped in by two renames,
//! so a reader sees the old set, the new set, or (for the instant between the renames) no
//! directory, never files of two ticks side by side.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// A counter that makes temporary names unique within the process.
static NEXT: AtomicU64 = AtomicU64::new(0);

/// Returns a name beside `path` for a temporary: `.NAME.KIND-PID-N`.
fn beside(path: &Path, kind: &str) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    path.with_file_name(format!(".{name}.{kind}-{}-{n}", std::process::id()))
}

/// Writes bytes to `path` through a temporary file in the same directory and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = beside(path, "tmp");
    let written = (|| {
        let mut file = std::fs::File::create(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

/// Writes a set of files into `dir` as a whole: `fill` writes them into a staging
/// directory it is given, which then replaces `dir`. Returns the paths `fill` returned,
/// moved into `dir`. A `dir` that exists and is not a directory is refused before
/// anything is written; `io` turns a failure of this function into the caller's error.
pub fn replace_dir<E>(
    dir: &Path,
    io: impl Fn(&Path, std::io::Error) -> E,
    fill: impl FnOnce(&Path) -> Result<Vec<PathBuf>, E>,
) -> Result<Vec<PathBuf>, E> {
    if dir.exists() && !dir.is_dir() {
        let e = std::io::Error::new(std::io::ErrorKind::AlreadyExists, "it exists and is not a directory");
        return Err(io(dir, e));
    }
    if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| io(parent, e))?;
    }
    let staging = beside(dir, "new");
    std::fs::create_dir(&staging).map_err(|e| io(&staging, e))?;
    let written = match fill(&staging) {
        Ok(w) => w,
        Err(e) => {
            let _ = std::fs::remove_dir_all(&staging);
            return Err(e);
        }
    };
    if let Err(e) = swap_in(&staging, dir) {
        let _ = std::fs::remove_dir_all(&staging);
        return Err(io(dir, e));
    }
    Ok(written
        .into_iter()
        .map(|p| p.strip_prefix(&staging).map_or_else(|_| p.clone(), |rel| dir.join(rel)))
        .collect())
}

/// Moves `staging` to `dir`, moving an existing `dir` aside first. Concurrent writers of
/// the same `dir` each retry, so the last one to finish wins with a complete set.
fn swap_in(staging: &Path, dir: &Path) -> std::io::Result<()> {
    let mut last = None;
    for _ in 0..64 {
        let old = beside(dir, "old");
        match std::fs::rename(dir, &old) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(e),
        }
        match std::fs::rename(staging, dir) {
            Ok(()) => {
                let _ = std::fs::remove_dir_all(&old);
                return Ok(());
            }
            // Another writer put its set in place between the renames: move it aside too.
            Err(e) => last = Some(e),
        }
        let _ = std::fs::remove_dir_all(&old);
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("could not move the new files into place")))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("normnav-fs-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn an_atomic_write_replaces_the_file_and_leaves_no_temporary() {
        let dir = scratch("atomic");
        let path = dir.join("rules.norm");
        std::fs::write(&path, "old").unwrap();
        write_atomic(&path, b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        // A write that cannot happen leaves the old file whole.
        let missing = dir.join("no-such-dir/rules.norm");
        assert!(write_atomic(&missing, b"x").is_err());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
    }

    #[test]
    fn a_directory_is_replaced_as_a_whole() {
        let dir = scratch("replace");
        let out = dir.join("maps");
        let write = |tag: &'static str| {
            replace_dir(
                &out,
                |_, e| e,
                |d| {
                    std::fs::write(d.join("a.txt"), tag)?;
                    std::fs::write(d.join("b.txt"), tag)?;
                    Ok(vec![d.join("a.txt"), d.join("b.txt")])
                },
            )
        };
        let first = write("one").unwrap();
        assert_eq!(first, vec![out.join("a.txt"), out.join("b.txt")]);
        std::fs::write(out.join("stale.txt"), "from before").unwrap();
        write("two").unwrap();
        assert_eq!(std::fs::read_to_string(out.join("b.txt")).unwrap(), "two");
        assert!(!out.join("stale.txt").exists(), "the set is replaced, not merged");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("maps")], "no staging left behind");
        // A failing fill leaves the old set.
        let failed = replace_dir(&out, |_, e| e, |_| Err(std::io::Error::other("disk full")));
        assert!(failed.is_err());
        assert_eq!(std::fs::read_to_string(out.join("a.txt")).unwrap(), "two");
        // A file where the directory should be is refused.
        let file = dir.join("afile");
        std::fs::write(&file, "x").unwrap();
        let e = replace_dir(&file, |_, e| e, |_| Ok(vec![])).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::AlreadyExists);
    }

    #[test]
    fn concurrent_writers_leave_one_complete_set() {
        let dir = scratch("concurrent");
        let out = dir.join("maps");
        let handles: Vec<_> = (0..8)
            .map(|i| {
                let out = out.clone();
                std::thread::spawn(move || {
                    replace_dir(
                        &out,
                        |_, e| e,
                        |d| {
                            for f in ["a", "b", "c"] {
                                std::fs::write(d.join(f), format!("{i}"))?;
                            }
                            Ok(vec![])
                        },
                    )
                })
            })
            .collect();
        for h in handles {
            h.join().unwrap().unwrap();
        }
        let read = |f: &str| std::fs::read_to_string(out.join(f)).unwrap();
        assert_eq!(read("a"), read("b"));
        assert_eq!(read("b"), read("c"));
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    }
}
