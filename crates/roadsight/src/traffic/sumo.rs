//! Traffic from the site's own map with SUMO (Eclipse SUMO, a real microscopic simulator):
//! `netconvert` builds a network from the site's OpenStreetMap cut (signals guessed),
//! `randomTrips.py` makes trips for cars, bicycles and pedestrians, and `sumo` runs them,
//! writing floating car data.
//!
//! SUMO is found through `SUMO_HOME` (its `bin/` and `tools/`), else on `PATH` (`netconvert`,
//! `sumo`), with `randomTrips.py` in `$SUMO_HOME/tools`, Debian's `/usr/share/sumo/tools`, or the
//! `sumo` package (the PyPI wheel `eclipse-sumo`) of the `python3` beside the `sumo` found (the
//! wheel's virtualenv), else on `PATH`; that Python runs `randomTrips.py`. When it is missing the
//! error names the install command.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{Error, Result};

/// The install line every "SUMO is missing" message gives.
pub const INSTALL: &str = "pip install eclipse-sumo==1.28.0 (then its bin folder on PATH, e.g. a virtualenv's), or apt install sumo sumo-tools";

/// Where SUMO's programs are.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sumo {
    /// `netconvert`.
    pub netconvert: PathBuf,
    /// `sumo`.
    pub sumo: PathBuf,
    /// `tools/randomTrips.py`.
    pub random_trips: PathBuf,
    /// The Python that runs the tools.
    pub python: PathBuf,
}

fn on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

impl Sumo {
    /// Finds SUMO.
    ///
    /// # Errors
    /// [`Error::Input`] naming what is missing and the install command.
    pub fn find() -> Result<Sumo> {
        let home = std::env::var_os("SUMO_HOME").map(PathBuf::from);
        let program = |name: &str| -> Option<PathBuf> {
            home.as_ref()
                .map(|h| h.join("bin").join(name))
                .filter(|p| p.is_file())
                .or_else(|| on_path(name))
        };
        let missing = |what: &str| {
            Error::Input(format!(
                "SUMO is not installed here ({what} not found through SUMO_HOME or PATH); `roadsight traffic` runs it to make the traffic. Install it: {INSTALL}"
            ))
        };
        let netconvert = program("netconvert").ok_or_else(|| missing("`netconvert`"))?;
        let sumo = program("sumo").ok_or_else(|| missing("`sumo`"))?;
        // The Python beside the `sumo` found (the PyPI wheel's virtualenv), else on PATH.
        let beside = |name: &str| sumo.parent().map(|d| d.join(name)).filter(|p| p.is_file());
        let python = beside("python3")
            .or_else(|| beside("python"))
            .or_else(|| on_path("python3"))
            .or_else(|| on_path("python"))
            .ok_or_else(|| missing("`python3`, which runs SUMO's randomTrips.py,"))?;
        let mut tools: Vec<PathBuf> = Vec::new();
        if let Some(h) = &home {
            tools.push(h.join("tools"));
        }
        tools.push(PathBuf::from("/usr/share/sumo/tools"));
        let mut random_trips = tools
            .iter()
            .map(|t| t.join("randomTrips.py"))
            .find(|p| p.is_file());
        if random_trips.is_none() {
            // The PyPI wheel: `import sumo; sumo.SUMO_HOME`.
            let out = Command::new(&python)
                .args(["-c", "import sumo, sys; sys.stdout.write(sumo.SUMO_HOME)"])
                .output();
            if let Ok(o) = out
                && o.status.success()
            {
                let p = PathBuf::from(String::from_utf8_lossy(&o.stdout).trim())
                    .join("tools")
                    .join("randomTrips.py");
                if p.is_file() {
                    random_trips = Some(p);
                }
            }
        }
        let random_trips = random_trips.ok_or_else(|| missing("SUMO's tools/randomTrips.py"))?;
        Ok(Sumo {
            netconvert,
            sumo,
            random_trips,
            python,
        })
    }

    /// The version line `sumo --version` prints first.
    pub fn version(&self) -> String {
        Command::new(&self.sumo)
            .arg("--version")
            .output()
            .ok()
            .and_then(|o| {
                String::from_utf8_lossy(&o.stdout)
                    .lines()
                    .next()
                    .map(str::to_string)
            })
            .unwrap_or_else(|| "sumo (version unknown)".into())
    }
}

/// Runs one SUMO program, its output kept in `log` (appended); a failure names the command
/// and the log.
pub(crate) fn run(program: &Path, args: &[String], log: &Path, what: &str) -> Result<()> {
    use std::io::Write as _;
    let out = Command::new(program).args(args).output().map_err(|e| {
        Error::Input(format!(
            "{what}: could not start {}: {e}",
            program.display()
        ))
    })?;
    let mut f = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .map_err(|e| Error::write(log, e))?;
    let _ = writeln!(f, "$ {} {}", program.display(), args.join(" "));
    let _ = f.write_all(&out.stdout);
    let _ = f.write_all(&out.stderr);
    if !out.status.success() {
        let tail: String = String::from_utf8_lossy(&out.stderr)
            .lines()
            .rev()
            .take(5)
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect::<Vec<_>>()
            .join("\n");
        return Err(Error::Input(format!(
            "{what} failed ({}); its output is in {}:\n{tail}",
            out.status,
            log.display()
        )));
    }
    Ok(())
}
