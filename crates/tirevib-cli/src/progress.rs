//! A terminal progress bar (indicatif) as the library's progress observer.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;

/// A progress bar on stderr, drawn only when stderr is a terminal.
pub struct Bar(ProgressBar);

impl Bar {
    /// A bar with the given indicatif template, or `None` when stderr is not a terminal.
    pub fn on_terminal(template: &str) -> Option<Bar> {
        if !std::io::stderr().is_terminal() {
            return None;
        }
        let pb = ProgressBar::new(0);
        if let Ok(style) = ProgressStyle::with_template(template) {
            pb.set_style(style);
        }
        Some(Bar(pb))
    }
}

impl tirevib::progress::Progress for Bar {
    fn start(&self, total: usize) {
        self.0.set_length(total as u64);
    }
    fn advance(&self, steps: usize) {
        self.0.inc(steps as u64);
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}
