//! The command line's observer of the library's jobs: indicatif bars on stderr (plain lines
//! every few seconds when stderr is not a terminal: a log, a pipe, a batch job), notes on
//! stderr, and Ctrl-C or SIGTERM as a cancel that the GA and the ES answer with a checkpoint.

use std::io::IsTerminal;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use roadsight::jobs::{Observer, Progress};

/// Set by Ctrl-C or SIGTERM once [`Bars::catch_interrupts`] ran.
static STOP: AtomicBool = AtomicBool::new(false);

/// Seconds between two plain progress lines off a terminal.
const PLAIN_EVERY: Duration = Duration::from_secs(5);

/// Bars on stderr (none when quiet), one for each stage of a job; off a terminal, plain lines.
pub struct Bars {
    quiet: bool,
    bar: Mutex<Option<(String, ProgressBar)>>,
    /// Off a terminal: the stage of the last plain line and when it was printed.
    plain: Option<Mutex<(String, Instant)>>,
}

impl Bars {
    /// Bars, or none when `quiet`; plain lines instead when stderr is not a terminal.
    pub fn new(quiet: bool) -> Bars {
        let plain =
            (!std::io::stderr().is_terminal()).then(|| Mutex::new((String::new(), Instant::now())));
        Bars {
            quiet,
            bar: Mutex::new(None),
            plain,
        }
    }

    /// Off a terminal: a line at each stage's start, every [`PLAIN_EVERY`] and at the end of a
    /// stage that a bar would keep: the stage, its step, the best so far, the poses walked and
    /// the time left, of the stage and of the whole run.
    fn plain_line(p: &Progress<'_>, last: &Mutex<(String, Instant)>) {
        let mut last = last
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let new_stage = last.0 != p.stage;
        let due = last.1.elapsed() >= PLAIN_EVERY;
        let print = if p.done { p.keep } else { new_stage || due };
        if !print {
            return;
        }
        *last = (p.stage.to_string(), Instant::now());
        let mut line = format!("roadsight: {}", p.stage);
        if let Some(k) = p.sensor {
            line += &format!(" (searched sensor {})", k + 1);
        }
        line += &match p.steps {
            Some(n) => format!(": {}/{n}", p.step),
            None => format!(": {}", p.step),
        };
        if p.done {
            line += " done";
        }
        if let Some(b) = p.best {
            line += &format!(
                ", best {}",
                roadsight::jobs::text::thousands(b.round() as usize)
            );
        }
        if let Some(e) = p.evaluations {
            line += &format!(", {} poses", roadsight::jobs::text::thousands(e));
        }
        line += &format!(", {} in", secs(p.elapsed_s));
        if let (Some(eta), false) = (p.eta_s, p.done) {
            line += &format!(", {} left", secs(eta));
        }
        if let Some(r) = p.run {
            line += &format!(" (whole run {}/{}", r.step, r.steps);
            if let Some(eta) = r.eta_s {
                line += &format!(", {} left", secs(eta));
            }
            line += ")";
        }
        eprintln!("{line}");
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

/// Seconds as a person reads them: `42 s`, `3 min 20 s`, `1 h 05 min`.
fn secs(s: f64) -> String {
    let s = s.max(0.0).round() as u64;
    match s {
        0..60 => format!("{s} s"),
        60..3600 => format!("{} min {:02} s", s / 60, s % 60),
        _ => format!("{} h {:02} min", s / 3600, s % 3600 / 60),
    }
}

impl Observer for Bars {
    fn progress(&self, p: &Progress<'_>) {
        if self.quiet {
            return;
        }
        if let Some(last) = &self.plain {
            Bars::plain_line(p, last);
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
