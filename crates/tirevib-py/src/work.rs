//! Running library calls without the GIL and interruptibly.
//!
//! * [`chunked`]: results that are independent per item (speeds, frequencies) are computed a
//!   chunk at a time with the GIL released; between chunks the signal handlers run
//!   (`PyErr_CheckSignals`), so Ctrl-C raises `KeyboardInterrupt` within one chunk.
//! * [`background`]: a call that cannot be split (a Campbell diagram tracks branches across all
//!   speeds, the report) runs on its own thread while the calling thread waits without the GIL
//!   and checks signals every 50 ms. On Ctrl-C `KeyboardInterrupt` is raised at once; the
//!   abandoned computation finishes on its thread and its result is dropped.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::mpsc;
use std::time::Duration;

/// Apply `f` to `items` in chunks of `chunk`, concatenating the outputs, with the GIL
/// released during each chunk and a signal check after it.
pub fn chunked<T: Sync, R: Send, E: Send>(
    py: Python<'_>,
    items: &[T],
    chunk: usize,
    f: impl Fn(&[T]) -> Result<Vec<R>, E> + Sync,
    err: impl Fn(E) -> PyErr,
) -> PyResult<Vec<R>> {
    let mut out = Vec::with_capacity(items.len());
    for part in items.chunks(chunk.max(1)) {
        let r = py.detach(|| f(part)).map_err(&err)?;
        out.extend(r);
        py.check_signals()?;
    }
    Ok(out)
}

/// Run `f` on its own thread; wait for it without the GIL, checking signals every 50 ms.
pub fn background<R: Send + 'static>(py: Python<'_>, f: impl FnOnce() -> R + Send + 'static) -> PyResult<R> {
    let (tx, rx) = mpsc::channel();
    // `detach` needs a `Send` closure; a shared `Receiver` is not `Sync`, a `Mutex` of it is.
    let rx = std::sync::Mutex::new(rx);
    std::thread::Builder::new()
        .name("tirevib".into())
        .spawn(move || {
            let _ = tx.send(f());
        })
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start a worker thread: {e}")))?;
    loop {
        match py.detach(|| {
            rx.lock()
                .map_err(|_| mpsc::RecvTimeoutError::Disconnected)?
                .recv_timeout(Duration::from_millis(50))
        }) {
            Ok(r) => return Ok(r),
            Err(mpsc::RecvTimeoutError::Timeout) => py.check_signals()?,
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                return Err(PyRuntimeError::new_err(
                    "tirevib: the computation stopped without a result (internal error; please report it)",
                ))
            }
        }
    }
}
