//! Writing files safely: atomic replacement of regular files, write-through to devices and
//! FIFOs, symlinks followed, directories refused, and a registry of temporary files and folders
//! that a signal handler can remove ([`remove_temporaries_and_block`]).
//!
//! Rules of [`write_atomic`] for `--out PATH`:
//!
//! * PATH absent or a regular file: the bytes go to a hidden temporary file next to it
//!   (`.NAME.tmp-PID`), which is flushed, synced and renamed over PATH, so PATH is always
//!   either the old file or the whole new one. A regular file keeps its permission bits.
//! * PATH a symbolic link: the link is followed (also chains of links, at most 40) and the
//!   rules apply to its target; the temporary file is created next to the target, so the link
//!   itself is kept and now points to the new contents.
//! * PATH a character or block device, a FIFO or a socket: written through (opened for
//!   writing, never replaced), as a shell redirection would; `--out /dev/null` works.
//! * PATH a directory (or a name ending in `/`): refused with an error.
//!
//! Temporaries are registered while they exist. The command line installs a SIGINT/SIGTERM
//! handler that calls [`remove_temporaries_and_block`] and exits, so an interrupted run leaves
//! no debris. SIGKILL cannot be caught: it can leave one `.NAME.tmp-PID` file (or a
//! `.DIR.tmp-PID` folder of a report) next to the target, never a partial target.
//!
//! A folder of results (the report) is built as a [`StagedFolder`]: its files are written into
//! a hidden temporary folder, synced to disk by background threads while the caller goes on
//! computing, and the folder is renamed into place whole once every file is synced
//! ([`StagedFolder::commit`]).

use super::{OutputError, Result};
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::{mpsc, Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;

/// Paths of the temporaries that exist now (files and folders).
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn registry() -> MutexGuard<'static, Vec<PathBuf>> {
    TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner())
}

fn remove_path(p: &Path) {
    match fs::symlink_metadata(p) {
        Ok(m) if m.is_dir() => {
            let _ = fs::remove_dir_all(p);
        }
        Ok(_) => {
            let _ = fs::remove_file(p);
        }
        Err(_) => {}
    }
}

/// Remove every registered temporary and keep the registry locked, so that no new temporary
/// can be created and none renamed into place afterwards. For a signal handler that exits the
/// process right after; never returns the lock.
pub fn remove_temporaries_and_block() {
    let guard = registry();
    for p in guard.iter() {
        remove_path(p);
    }
    std::mem::forget(guard);
}

/// A temporary file or folder: registered while it exists, removed when dropped unless
/// [`Temporary::rename_into_place`] (or [`replace_dir`]) put it in place.
#[derive(Debug)]
pub struct Temporary {
    path: PathBuf,
    armed: bool,
}

impl Temporary {
    /// Create (and register) a new temporary file, and the folders above it; fails if the
    /// path exists. The folders are created while the registry is locked, so a signal handler
    /// that is removing a temporary folder never sees it recreated under it.
    pub fn create_file(path: PathBuf) -> io::Result<(Temporary, File)> {
        let mut reg = registry();
        fs::create_dir_all(parent_dir(&path))?;
        let f = OpenOptions::new().write(true).create_new(true).open(&path)?;
        reg.push(path.clone());
        Ok((Temporary { path, armed: true }, f))
    }

    /// Create (and register) a new, empty temporary folder; fails if the path exists.
    pub fn create_dir(path: PathBuf) -> io::Result<Temporary> {
        let mut reg = registry();
        fs::create_dir(&path)?;
        reg.push(path.clone());
        Ok(Temporary { path, armed: true })
    }

    /// Where it is.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Rename it to `to` (atomic within one file system) and stop tracking it.
    pub fn rename_into_place(mut self, to: &Path) -> io::Result<()> {
        let mut reg = registry();
        fs::rename(&self.path, to)?;
        reg.retain(|p| p != &self.path);
        self.armed = false;
        Ok(())
    }
}

impl Drop for Temporary {
    fn drop(&mut self) {
        if self.armed {
            let mut reg = registry();
            remove_path(&self.path);
            reg.retain(|p| p != &self.path);
        }
    }
}

/// Put the folder `staging` in place of `target` (absent, or an existing folder that is
/// replaced): `target` is at every moment absent, the old folder or the whole new one. The
/// old folder is renamed aside and removed afterwards; both renames happen while the registry
/// is locked, so a signal handler waits for them.
pub fn replace_dir(staging: Temporary, target: &Path) -> io::Result<()> {
    let old = {
        let mut reg = registry();
        let old = if fs::symlink_metadata(target).is_ok() {
            let old = fresh_sibling(target, "old");
            fs::rename(target, &old)?;
            reg.push(old.clone());
            Some(old)
        } else {
            None
        };
        if let Err(e) = fs::rename(&staging.path, target) {
            if let Some(o) = &old {
                let _ = fs::rename(o, target);
                reg.retain(|p| p != o);
            }
            return Err(e);
        }
        reg.retain(|p| p != &staging.path);
        old
    };
    let mut staging = staging;
    staging.armed = false;
    if let Some(o) = old {
        // Dropping the temporary removes it and unregisters it.
        drop(Temporary { path: o, armed: true });
    }
    Ok(())
}

/// Threads that sync a [`StagedFolder`]'s files. A sync (`fsync`) waits for the disk; with
/// several in flight the file system commits them together, and the computing threads never
/// wait for one.
const SYNC_THREADS: usize = 4;

/// A folder built in a hidden temporary folder next to its target and renamed into place whole
/// ([`StagedFolder::commit`]), so the target is at every moment absent, the old folder or the
/// whole new one. [`StagedFolder::write`] writes a file into it and hands the file to background
/// threads that sync it to disk; `commit` waits for those syncs before the rename, so a crash
/// after the rename cannot leave a file of the new folder unwritten. Dropped without `commit`
/// (an error while building), the temporary folder is removed. Shared by reference between
/// threads.
#[derive(Debug)]
pub struct StagedFolder {
    // Declared first, so it is dropped (its threads joined) before the folder is removed.
    syncs: SyncQueue,
    dir: Temporary,
}

/// The background syncing of a [`StagedFolder`]: open files sent to [`SYNC_THREADS`] threads,
/// and the first failure.
#[derive(Debug)]
struct SyncQueue {
    sender: Option<mpsc::Sender<(PathBuf, File)>>,
    threads: Vec<JoinHandle<()>>,
    failed: Arc<Mutex<Option<(PathBuf, io::Error)>>>,
}

impl SyncQueue {
    fn start() -> io::Result<SyncQueue> {
        let (sender, receiver) = mpsc::channel::<(PathBuf, File)>();
        let receiver = Arc::new(Mutex::new(receiver));
        let failed: Arc<Mutex<Option<(PathBuf, io::Error)>>> = Arc::default();
        let mut threads = Vec::with_capacity(SYNC_THREADS);
        for k in 0..SYNC_THREADS {
            let receiver = Arc::clone(&receiver);
            let failed = Arc::clone(&failed);
            let thread = std::thread::Builder::new()
                .name(format!("tirevib-sync-{k}"))
                .spawn(move || loop {
                    // The lock is held only while taking the next file, not while syncing it.
                    let next = receiver.lock().unwrap_or_else(|e| e.into_inner()).recv();
                    let Ok((path, file)) = next else { return };
                    if let Err(e) = file.sync_all() {
                        failed
                            .lock()
                            .unwrap_or_else(|e| e.into_inner())
                            .get_or_insert((path, e));
                    }
                })?;
            threads.push(thread);
        }
        Ok(SyncQueue {
            sender: Some(sender),
            threads,
            failed,
        })
    }

    /// Queue the sync of `file`, or sync it here when no sync thread takes it (the queue is
    /// finished only by `commit`, which consumes the folder, and on drop).
    fn push(&self, path: PathBuf, file: File) -> io::Result<()> {
        match &self.sender {
            Some(sender) => match sender.send((path, file)) {
                Ok(()) => Ok(()),
                Err(mpsc::SendError((_, file))) => file.sync_all(),
            },
            None => file.sync_all(),
        }
    }

    /// Wait for every queued sync; the first failure, if any.
    fn finish(&mut self) -> std::result::Result<(), (PathBuf, io::Error)> {
        drop(self.sender.take());
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
        match self.failed.lock().unwrap_or_else(|e| e.into_inner()).take() {
            Some(f) => Err(f),
            None => Ok(()),
        }
    }
}

impl Drop for SyncQueue {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

impl StagedFolder {
    /// Create the hidden temporary folder for `target` (`.NAME.tmp-PID` next to it, replacing a
    /// stale one of a killed process with the same PID) and start the sync threads.
    pub fn create(target: &Path) -> io::Result<StagedFolder> {
        let dir = Temporary::create_dir(fresh_sibling(target, "tmp"))?;
        Ok(StagedFolder {
            syncs: SyncQueue::start()?,
            dir,
        })
    }

    /// The temporary folder.
    pub fn path(&self) -> &Path {
        self.dir.path()
    }

    /// Write `bytes` to the new file `rel` (a path relative to the folder; its folders are
    /// created) and queue its sync. Writing the same file twice is an error.
    pub fn write(&self, rel: &str, bytes: &[u8]) -> Result<()> {
        let path = self.path().join(rel);
        let err = |source| OutputError::Io {
            action: "cannot write",
            path: path.clone(),
            source,
        };
        // Folders and file are created while the registry is locked, as by
        // [`Temporary::create_file`]: a signal handler removing the folder never sees it
        // recreated (a file written after the removal is unlinked with it).
        let mut f = {
            let _reg = registry();
            fs::create_dir_all(parent_dir(&path)).map_err(err)?;
            OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
                .map_err(err)?
        };
        f.write_all(bytes).map_err(err)?;
        self.syncs.push(path.clone(), f).map_err(err)
    }

    /// Wait until every written file is synced, then put the folder in place of `target` by
    /// [`replace_dir`]. An error names the file that could not be synced, or `target`.
    pub fn commit(mut self, target: &Path) -> Result<()> {
        if let Err((path, source)) = self.syncs.finish() {
            return Err(OutputError::Io {
                action: "cannot write",
                path,
                source,
            });
        }
        let StagedFolder { dir, .. } = self;
        replace_dir(dir, target).map_err(|source| OutputError::Io {
            action: "cannot move the finished folder to",
            path: target.to_path_buf(),
            source,
        })
    }
}

/// A hidden sibling of `target`: `.NAME.SUFFIX-PID` in the same folder.
pub fn sibling(target: &Path, suffix: &str) -> PathBuf {
    let name = target
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let dir = parent_dir(target);
    dir.join(format!(".{name}.{suffix}-{}", std::process::id()))
}

/// [`sibling`], with whatever is there removed first: a stale temporary of a killed process with
/// our PID (PIDs are reused) is ours to replace.
fn fresh_sibling(target: &Path, suffix: &str) -> PathBuf {
    let p = sibling(target, suffix);
    remove_path(&p);
    p
}

/// The folder that holds `p` (`.` for a bare name).
pub fn parent_dir(p: &Path) -> PathBuf {
    match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Follow `path` through symbolic links (at most 40) to the path that is finally written; a
/// dangling link resolves to the absent file it names.
pub fn resolve_links(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let t = fs::read_link(&p)?;
                p = if t.is_absolute() { t } else { parent_dir(&p).join(t) };
            }
            _ => return Ok(p),
        }
    }
    Err(io::Error::other("too many levels of symbolic links"))
}

/// What `--out` points at, after following links.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// Absent or a regular file: replaced atomically.
    Replace(PathBuf),
    /// A device, FIFO or socket: written through.
    WriteThrough(PathBuf),
}

/// Classify an output path by the rules of the module documentation; a directory is an error.
pub fn target(path: &Path) -> Result<Target> {
    let err = |source: io::Error| OutputError::Io {
        action: "cannot write",
        path: path.to_path_buf(),
        source,
    };
    let is_dir_err = || {
        err(io::Error::new(
            io::ErrorKind::IsADirectory,
            "is a directory (give a file name)",
        ))
    };
    let text = path.as_os_str().to_string_lossy();
    if text.is_empty() {
        return Err(err(io::Error::new(io::ErrorKind::InvalidInput, "empty path")));
    }
    if text.ends_with('/') || path.file_name().is_none() {
        return Err(is_dir_err());
    }
    let real = resolve_links(path).map_err(err)?;
    match fs::metadata(&real) {
        Ok(m) if m.is_dir() => Err(is_dir_err()),
        Ok(m) if m.is_file() => Ok(Target::Replace(real)),
        Ok(_) => Ok(Target::WriteThrough(real)),
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(Target::Replace(real)),
        Err(e) => Err(err(e)),
    }
}

/// Write `bytes` to `path` by the rules of the module documentation: atomically (temporary
/// file next to the target, synced, renamed over it) for regular files and new files, written
/// through for devices and FIFOs, symlinks followed, directories refused. Parent directories
/// of a new file are created.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let io_err = |action: &'static str| {
        move |source| OutputError::Io {
            action,
            path: path.to_path_buf(),
            source,
        }
    };
    match target(path)? {
        Target::WriteThrough(real) => {
            let mut f = OpenOptions::new()
                .write(true)
                .open(&real)
                .map_err(io_err("cannot open"))?;
            f.write_all(bytes).map_err(io_err("cannot write"))
        }
        Target::Replace(real) => {
            let keep_mode = fs::metadata(&real).ok().map(|m| m.permissions());
            let (tmp, mut f) = Temporary::create_file(fresh_sibling(&real, "tmp")).map_err(io_err("cannot write"))?;
            (|| {
                f.write_all(bytes)?;
                if let Some(perm) = keep_mode {
                    f.set_permissions(perm)?;
                }
                f.sync_all()?;
                drop(f);
                tmp.rename_into_place(&real)
            })()
            .map_err(io_err("cannot write"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn atomic_write_replaces_whole_file_and_leaves_no_temp() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("sub/out.csv");
        write_atomic(&p, b"first").unwrap();
        write_atomic(&p, b"second").unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), "second");
        assert_eq!(names(p.parent().unwrap()), vec!["out.csv"]);
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_is_followed_and_kept() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.csv");
        fs::write(&real, "old").unwrap();
        let link = dir.path().join("link.csv");
        std::os::unix::fs::symlink("real.csv", &link).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(fs::read_to_string(&real).unwrap(), "new");
        // A dangling link creates its target.
        let dangling = dir.path().join("d.csv");
        std::os::unix::fs::symlink("sub/created.csv", &dangling).unwrap();
        write_atomic(&dangling, b"x").unwrap();
        assert_eq!(fs::read_to_string(dir.path().join("sub/created.csv")).unwrap(), "x");
        assert_eq!(names(dir.path()), vec!["d.csv", "link.csv", "real.csv", "sub"]);
    }

    #[cfg(unix)]
    #[test]
    fn a_regular_file_keeps_its_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.csv");
        fs::write(&p, "old").unwrap();
        fs::set_permissions(&p, fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&p, b"new").unwrap();
        assert_eq!(fs::metadata(&p).unwrap().permissions().mode() & 0o777, 0o640);
    }

    #[test]
    fn a_directory_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_atomic(dir.path(), b"x").unwrap_err().to_string();
        assert!(e.contains("is a directory"), "{e}");
        let e = write_atomic(&dir.path().join("new/"), b"x").unwrap_err().to_string();
        assert!(e.contains("is a directory"), "{e}");
        assert!(names(dir.path()).is_empty());
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_written_through() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        // mkfifo(3) through the C library that std links anyway.
        extern "C" {
            fn mkfifo(path: *const std::ffi::c_char, mode: u32) -> i32;
        }
        assert_eq!(unsafe { mkfifo(c.as_ptr(), 0o600) }, 0);
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
        };
        write_atomic(&fifo, b"through the pipe").unwrap();
        assert_eq!(reader.join().unwrap(), "through the pipe");
        let m = fs::symlink_metadata(&fifo).unwrap();
        assert!(!m.is_file(), "the FIFO was replaced by a regular file");
        assert_eq!(names(dir.path()), vec!["pipe"]);
    }

    #[test]
    fn a_folder_is_replaced_whole() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("report");
        for round in ["first", "second"] {
            let st = Temporary::create_dir(sibling(&target, "tmp")).unwrap();
            fs::write(st.path().join("index.html"), round).unwrap();
            replace_dir(st, &target).unwrap();
            assert_eq!(fs::read_to_string(target.join("index.html")).unwrap(), round);
            assert_eq!(names(dir.path()), vec!["report"]);
        }
    }

    #[test]
    fn a_staged_folder_replaces_the_target_whole_once_committed() {
        use rayon::prelude::*;
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("report");
        fs::create_dir(&target).unwrap();
        fs::write(target.join("old.txt"), "old").unwrap();
        let staged = StagedFolder::create(&target).unwrap();
        assert_eq!(staged.path(), sibling(&target, "tmp"));
        // Written from several threads at once, into new sub-folders.
        (0..40).into_par_iter().for_each(|k| {
            staged
                .write(&format!("sub{}/f{k}.txt", k % 3), format!("file {k}").as_bytes())
                .unwrap()
        });
        // Until the commit the target is the old folder.
        assert_eq!(names(&target), vec!["old.txt"]);
        staged.commit(&target).unwrap();
        assert_eq!(names(&target), vec!["sub0", "sub1", "sub2"]);
        for k in 0..40 {
            let text = fs::read_to_string(target.join(format!("sub{}/f{k}.txt", k % 3))).unwrap();
            assert_eq!(text, format!("file {k}"));
        }
        assert_eq!(names(dir.path()), vec!["report"]);
        assert!(!registry().iter().any(|p| p.starts_with(dir.path())));
    }

    #[test]
    fn a_staged_file_written_twice_is_an_error_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let staged = StagedFolder::create(&dir.path().join("out")).unwrap();
        staged.write("a/x.csv", b"1").unwrap();
        let e = staged.write("a/x.csv", b"2").unwrap_err().to_string();
        assert!(e.contains("cannot write") && e.contains("x.csv"), "{e}");
        assert_eq!(fs::read_to_string(staged.path().join("a/x.csv")).unwrap(), "1");
    }

    #[test]
    fn a_staged_folder_dropped_without_commit_is_removed() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out");
        {
            let staged = StagedFolder::create(&target).unwrap();
            staged.write("x.csv", b"1").unwrap();
            assert!(registry().contains(&staged.path().to_path_buf()));
        }
        assert!(names(dir.path()).is_empty());
        assert!(!registry().iter().any(|p| p.starts_with(dir.path())));
    }

    #[test]
    fn a_dropped_temporary_is_removed_and_unregistered() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join(".x.tmp-1");
        {
            let (_t, _f) = Temporary::create_file(p.clone()).unwrap();
            assert!(registry().contains(&p));
        }
        assert!(!p.exists());
        assert!(!registry().contains(&p));
        let d = Temporary::create_dir(dir.path().join(".d.tmp-1")).unwrap();
        fs::write(d.path().join("inside"), "x").unwrap();
        drop(d);
        assert!(names(dir.path()).is_empty());
    }
}
