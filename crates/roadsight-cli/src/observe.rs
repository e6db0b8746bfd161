//! The command line's observer of the library's jobs: indicatif bars on stderr, notes on
//! stderr, and Ctrl-C or SIGTERM as a cancel that the GA and the ES answer with a checkpoint.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use indicatif::{ProgressBar, ProgressStyle};
use roadsight::jobs::{Observer, Progress};

/// Set by Ctrl-C or SIGTERM once [`Bars::catch_interrupts`] ran.
static STOP: AtomicBool = AtomicBool::new(false);

/// Bars on stderr (none when quiet), one for each stage of a job.
pub struct Bars {
    quiet: bool,
    bar: Mutex<Option<(String, ProgressBar)>>,
}

impl Bars {
    /// Bars, or none when `quiet`.
    pub fn new(quiet: bool) -> Bars {
        Bars {
            quiet,
            bar: Mutex::new(None),
        }
    }

    /// From now on Ctrl-C and SIGTERM cancel the job instead of ending the process: for the
    /// runs that checkpoint (GA, ES), which stop after the generation in progress.
    pub fn catch_interrupts(&self) {
        let _ = ctrlc::set_handler(|| STOP.store(true, Ordering::SeqCst));
    }

    fn new_bar(stage: &str, steps: Option<u64>) -> ProgressBar {
        let Some(n) = steps else {
            return ProgressBar::new_spinner();
        };
        let pb = ProgressBar::new(n);
        pb.set_style(
            ProgressStyle::with_template(&format!(
                "{stage} [{{bar:30}}] {{pos}}/{{len}}  {{msg}}  ({{elapsed}} elapsed, {{eta}} left)"
            ))
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        pb
    }
}

impl Observer for Bars {
    fn progress(&self, p: &Progress<'_>) {
        if self.quiet {
            return;
        }
        let mut slot = self
            .bar
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if slot.as_ref().is_none_or(|(stage, _)| stage != p.stage) {
            if let Some((_, old)) = slot.take() {
                old.finish_and_clear();
            }
            if p.done {
                return;
            }
            *slot = Some((p.stage.to_string(), Bars::new_bar(p.stage, p.steps)));
        }
        let Some((_, pb)) = slot.as_ref() else {
            return;
        };
        if p.done {
            if p.keep {
                pb.finish();
            } else {
                pb.finish_and_clear();
            }
            *slot = None;
            return;
        }
        if p.steps.is_some() {
            pb.set_position(p.step);
        } else {
            pb.tick();
        }
        if !p.message.is_empty() {
            pb.set_message(p.message.to_string());
        }
    }

    fn note(&self, message: &str) {
        eprintln!("{message}");
    }

    fn cancelled(&self) -> bool {
        STOP.load(Ordering::SeqCst)
    }
}
