//! How outputs reach their directory: all of them or none. Each file is written to a temporary
//! file beside its destination; only when every one is complete are they renamed into place, and
//! a rename that fails puts back what the earlier ones replaced. A run that fails at any point
//! leaves the directory as it found it (the same files with the same bytes, no temporary files,
//! and no directory if there was none).

use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// A file that could not be written, and why.
#[derive(Debug, thiserror::Error)]
#[error("{}: {message}", path.display())]
pub struct OutputError {
    pub path: PathBuf,
    pub message: String,
}

pub(crate) fn fail(path: &Path, what: &str, e: io::Error) -> OutputError {
    OutputError {
        path: path.to_owned(),
        message: format!("{what}: {e}"),
    }
}

/// A complete output under its temporary name, with the name it will have.
pub struct Staged {
    tmp: NamedTempFile,
    target: PathBuf,
}

/// The output directory of one run.
pub struct Staging {
    dir: PathBuf,
    /// The directory did not exist before: a failed run removes it again.
    created: bool,
}

impl Staging {
    pub fn open(dir: &Path) -> Result<Self, OutputError> {
        let created = !dir.exists();
        std::fs::create_dir_all(dir)
            .map_err(|e| fail(dir, "cannot create the output directory", e))?;
        Ok(Self {
            dir: dir.to_owned(),
            created,
        })
    }

    /// Writes `file_name`'s content to a temporary file beside it, synced. Takes `&self` so the
    /// writers can run side by side.
    pub fn stage(
        &self,
        file_name: &str,
        write: &dyn Fn(&mut dyn Write) -> io::Result<()>,
    ) -> Result<Staged, OutputError> {
        let target = self.dir.join(file_name);
        let tmp = tempfile::Builder::new()
            .prefix(&format!(".{file_name}."))
            .suffix(".tmp")
            .tempfile_in(&self.dir)
            .map_err(|e| fail(&self.dir, "cannot write in the output directory", e))?;
        let mut w = BufWriter::new(tmp);
        write(&mut w).map_err(|e| fail(&target, "cannot write", e))?;
        let tmp = w
            .into_inner()
            .map_err(|e| fail(&target, "cannot write", e.into_error()))?;
        tmp.as_file()
            .sync_all()
            .map_err(|e| fail(&target, "cannot write", e))?;
        // Temporary files are private (0600); outputs are ordinary files.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let perms = std::fs::Permissions::from_mode(0o644);
            tmp.as_file()
                .set_permissions(perms)
                .map_err(|e| fail(&target, "cannot write", e))?;
        }
        Ok(Staged { tmp, target })
    }

    /// Takes every staged file's result: all `Ok`, they are renamed into place; else the first
    /// error is returned and nothing is changed.
    pub fn commit(
        self,
        staged: Vec<Result<Staged, OutputError>>,
    ) -> Result<Vec<PathBuf>, OutputError> {
        self.commit_with(staged, &|tmp, target| {
            tmp.persist(target).map(drop).map_err(|e| e.error)
        })
    }

    /// [`Self::commit`] with the rename given, so tests can make any one of them fail.
    pub(crate) fn commit_with(
        self,
        staged: Vec<Result<Staged, OutputError>>,
        rename: &dyn Fn(NamedTempFile, &Path) -> io::Result<()>,
    ) -> Result<Vec<PathBuf>, OutputError> {
        let result = staged
            .into_iter()
            .collect::<Result<Vec<_>, _>>()
            .and_then(|staged| self.swap_in(staged, rename));
        if result.is_err() && self.created {
            // Only if empty: whatever else is in it now is not ours to delete.
            let _ = std::fs::remove_dir(&self.dir);
        }
        result
    }

    fn swap_in(
        &self,
        staged: Vec<Staged>,
        rename: &dyn Fn(NamedTempFile, &Path) -> io::Result<()>,
    ) -> Result<Vec<PathBuf>, OutputError> {
        // A second name for every file about to be replaced, so it can be put back; the backups
        // delete themselves when dropped.
        let mut backups = Vec::with_capacity(staged.len());
        for s in &staged {
            backups.push(self.backup(&s.target)?);
        }
        let mut done: Vec<PathBuf> = Vec::with_capacity(staged.len());
        for Staged { tmp, target } in staged {
            if let Err(e) = rename(tmp, &target) {
                for (target, backup) in done.iter().zip(&mut backups) {
                    match backup.take() {
                        Some(old) => drop(old.persist(target)),
                        None => drop(std::fs::remove_file(target)),
                    }
                }
                return Err(fail(&target, "cannot rename into place", e));
            }
            done.push(target);
        }
        Ok(done)
    }

    /// A hard link to `target` under a temporary name (a copy where links are not possible), or
    /// `None` when there is no such file yet.
    fn backup(&self, target: &Path) -> Result<Option<NamedTempFile<()>>, OutputError> {
        if !target.exists() {
            return Ok(None);
        }
        let name = target.file_name().unwrap_or_default().to_string_lossy();
        tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".old")
            .make_in(&self.dir, |p| {
                std::fs::hard_link(target, p).or_else(|e| match e.kind() {
                    io::ErrorKind::AlreadyExists => Err(e),
                    _ => std::fs::copy(target, p).map(drop),
                })
            })
            .map(Some)
            .map_err(|e| {
                fail(
                    target,
                    "cannot keep the previous file while replacing it",
                    e,
                )
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;
    use std::collections::BTreeMap;

    /// Every entry of `dir` (hidden ones too) with its bytes.
    fn contents(dir: &Path) -> BTreeMap<String, Vec<u8>> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                (
                    e.file_name().to_string_lossy().into_owned(),
                    std::fs::read(e.path()).unwrap(),
                )
            })
            .collect()
    }

    fn with_old_files() -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("a.txt"), "old a").unwrap();
        std::fs::write(dir.path().join("b.txt"), "old b").unwrap();
        dir
    }

    fn text(t: &'static str) -> impl Fn(&mut dyn Write) -> io::Result<()> {
        move |w| w.write_all(t.as_bytes())
    }

    fn stage_three(staging: &Staging) -> Vec<Result<Staged, OutputError>> {
        ["a.txt", "b.txt", "c.txt"]
            .iter()
            .map(|name| staging.stage(name, &text("new")))
            .collect()
    }

    #[test]
    fn a_complete_run_replaces_every_file_and_leaves_nothing_else() {
        let dir = with_old_files();
        let staging = Staging::open(dir.path()).unwrap();
        let staged = stage_three(&staging);
        let written = staging.commit(staged).unwrap();
        assert_eq!(written.len(), 3);
        let names: Vec<_> = contents(dir.path()).into_iter().collect();
        let new = b"new".to_vec();
        assert_eq!(
            names,
            vec![
                ("a.txt".into(), new.clone()),
                ("b.txt".into(), new.clone()),
                ("c.txt".into(), new)
            ]
        );
    }

    #[test]
    fn a_writer_failing_midway_leaves_the_directory_as_it_was() {
        let dir = with_old_files();
        let before = contents(dir.path());
        let staging = Staging::open(dir.path()).unwrap();
        let a = staging.stage("a.txt", &text("new a"));
        let b = staging.stage("b.txt", &|w| {
            w.write_all(b"half of b")?;
            Err(io::Error::other("disk full"))
        });
        let err = staging.commit(vec![a, b]).unwrap_err();
        assert!(err.to_string().contains("b.txt") && err.to_string().contains("disk full"));
        assert_eq!(contents(dir.path()), before);
    }

    #[test]
    fn a_rename_failing_at_any_point_puts_back_what_the_earlier_ones_replaced() {
        for fail_at in 0..3 {
            let dir = with_old_files();
            let before = contents(dir.path());
            let staging = Staging::open(dir.path()).unwrap();
            let staged = stage_three(&staging);
            let calls = Cell::new(0);
            let rename = |tmp: NamedTempFile, target: &Path| {
                calls.set(calls.get() + 1);
                if calls.get() == fail_at + 1 {
                    return Err(io::Error::other("injected"));
                }
                tmp.persist(target).map(drop).map_err(|e| e.error)
            };
            let err = staging.commit_with(staged, &rename).unwrap_err();
            assert!(err.to_string().contains("injected"), "{err}");
            assert_eq!(contents(dir.path()), before, "failing rename {fail_at}");
        }
    }

    #[test]
    fn a_failed_run_removes_the_directory_it_made() {
        let parent = tempfile::tempdir().unwrap();
        let dir = parent.path().join("out");
        let staging = Staging::open(&dir).unwrap();
        let bad = staging.stage("a.txt", &|_| Err(io::Error::other("broken")));
        assert!(staging.commit(vec![bad]).is_err());
        assert!(!dir.exists());
    }

    #[test]
    fn a_directory_in_the_way_is_an_error_before_anything_is_replaced() {
        let dir = with_old_files();
        std::fs::create_dir(dir.path().join("c.txt")).unwrap();
        let before: Vec<_> = ["a.txt", "b.txt"]
            .map(|n| std::fs::read(dir.path().join(n)).unwrap())
            .into();
        let staging = Staging::open(dir.path()).unwrap();
        let staged = stage_three(&staging);
        let err = staging.commit(staged).unwrap_err();
        assert!(err.to_string().contains("c.txt"), "{err}");
        let after: Vec<_> = ["a.txt", "b.txt"]
            .map(|n| std::fs::read(dir.path().join(n)).unwrap())
            .into();
        assert_eq!(after, before);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 3);
    }
}
