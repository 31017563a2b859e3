//! Progress reporting on stderr (indicatif), silent when stderr is not a terminal or with
//! `--quiet`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::Duration;

/// A source of progress bars and spinners that respects `--quiet` and non-terminal stderr.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    enabled: bool,
}

impl Progress {
    /// Progress shown only if `quiet` is false and stderr is a terminal.
    pub fn new(quiet: bool) -> Self {
        Self {
            enabled: !quiet && std::io::stderr().is_terminal(),
        }
    }

    /// Never shows anything (library use, tests).
    pub fn hidden() -> Self {
        Self { enabled: false }
    }

    /// A spinner for a phase of unknown length, labelled `message`.
    pub fn spinner(&self, message: impl Into<String>) -> ProgressBar {
        if !self.enabled {
            return ProgressBar::hidden();
        }
        let pb = ProgressBar::new_spinner();
        pb.set_draw_target(ProgressDrawTarget::stderr());
        pb.set_style(
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        pb.set_message(message.into());
        pb.enable_steady_tick(Duration::from_millis(120));
        pb
    }

    /// A bar of `len` steps, labelled `message`.
    pub fn bar(&self, len: u64, message: impl Into<String>) -> ProgressBar {
        if !self.enabled {
            return ProgressBar::hidden();
        }
        let pb = ProgressBar::new(len);
        pb.set_draw_target(ProgressDrawTarget::stderr());
        pb.set_style(
            ProgressStyle::with_template("[{elapsed_precise}] {bar:30} {pos}/{len} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        pb.set_message(message.into());
        pb
    }

    /// A spinner that shows the stage messages of a library solve ([`fe_blade::Progress`]).
    pub fn stages(&self, message: impl Into<String>) -> Stages {
        Stages(self.spinner(message))
    }
}

/// A spinner fed by a library's stage messages; cleared by [`Stages::finish`] (or on drop).
#[derive(Debug)]
pub struct Stages(ProgressBar);

impl Stages {
    /// Prints `message` as a line of its own above the spinner (kept on the terminal when the
    /// spinner clears; nothing when progress is hidden).
    pub fn note(&self, message: &str) {
        self.0.println(message);
    }

    /// Clears the spinner.
    pub fn finish(&self) {
        self.0.finish_and_clear();
    }
}

impl Drop for Stages {
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}

impl fe_blade::Progress for Stages {
    fn stage(&self, message: &str) {
        self.0.set_message(message.to_string());
    }
}
