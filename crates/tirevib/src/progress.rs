//! Progress reporting for long computations, as an observer the caller passes in (the library
//! draws nothing and keeps no global state).
//!
//! A sweep calls [`Progress::start`] once with the number of steps, then
//! [`Progress::advance`] from its worker threads as steps finish. The command line implements
//! it with a terminal progress bar; a notebook or GUI can implement it with anything else.

/// Observer of a long computation's progress. Called from worker threads, hence `Sync`.
pub trait Progress: Sync {
    /// The computation is about to run `total` steps.
    fn start(&self, total: usize) {
        let _ = total;
    }
    /// `steps` more steps have finished.
    fn advance(&self, steps: usize);
}
