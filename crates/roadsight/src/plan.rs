//! A scenario's `[objective]` and `[optimize]` tables, parsed once into types when the scenario
//! is read: what it optimises, how, and every method's parameters with their defaults
//! ([`GaParams`], [`EsParams`], [`PlacementParams`]). A key that no method reads is an error
//! naming the file, its line and the nearest known key, as is a value of the wrong type or range.
//!
//! The tables hold the keys of every method at once, since `compare` runs several methods on
//! one scenario: `[optimize]` the GA's (`population`, `generations`, `crossover`, `mutation`,
//! `two_opt`, ...), CMA-ES's (`evaluations`, `sigma0`, `restarts`, `joint`, ...), the ES's (`mu`, `lambda`, `epsilon`, ...) and the candidate methods'
//! (`candidate_step`, `solver`, `refine`, ...); `[objective]` the kind, the target grid's cell and
//! AutoSCOOP's fitness (`goal`, `zeta`, `chi_cap`, ...).

use std::path::Path;

use crate::optimize::es::EsParams;
use crate::optimize::ga::GaParams;
use crate::optimize::pose_cmaes::PoseCmaes;
use crate::optimize::registry;
use crate::optimize::solver::Overrides;
use crate::placement::params::PlacementParams;
use crate::{Error, Result};

/// What a scenario optimises: its `[objective] kind`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveKind {
    /// Kim et al.'s lidar occupancy (the default; `[evaluation] metric` says LO or surface).
    Lo,
    /// AutoSCOOP's ground coverage of target areas from sensor areas.
    GroundCoverage,
}

/// How a scenario is optimised: its `[optimize] method`, or `--method`: one of the pose
/// solvers of the registry ([`registry::SOLVERS`]: `ga`, `cmaes`, ..., one searched sensor
/// after another, for LO) or one of `es`, `greedy`, `exact`, `auto`. Written as its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MethodName(&'static str);

/// What a method is, for the driver that runs it: [`jobs::optimize`](crate::jobs::optimize)
/// runs each kind by its driver, and whether it fits an objective or checkpoints is read here.
#[derive(Debug, Clone, Copy)]
pub enum MethodKind {
    /// A pose solver of the registry, run by the sequential driver one searched sensor after
    /// another (LO).
    Pose(&'static registry::Entry),
    /// AutoSCOOP's evolution strategy, one sensor at a time until the goal (ground coverage).
    Es,
    /// A selection over candidate poses with its optimality bound (either objective).
    Candidates(crate::placement::Method),
}

impl MethodKind {
    /// Whether it places sensors for the objective `kind`.
    pub fn fits(self, kind: ObjectiveKind) -> bool {
        match self {
            MethodKind::Pose(_) => kind == ObjectiveKind::Lo,
            MethodKind::Es => kind == ObjectiveKind::GroundCoverage,
            MethodKind::Candidates(_) => true,
        }
    }

    /// Whether it runs for long and checkpoints (`--resume`, `--stop-after`, Ctrl-C); the
    /// candidate methods run to their end (`exact` within its time limit).
    pub fn checkpoints(self) -> bool {
        !matches!(self, MethodKind::Candidates(_))
    }
}

/// The methods that are not pose solvers: their name, what they are, and their kind.
const OTHER_METHODS: &[(&str, &str, MethodKind)] = &[
    (
        "es",
        "AutoSCOOP's evolution strategy, one sensor at a time until the goal (ground coverage)",
        MethodKind::Es,
    ),
    (
        "greedy",
        "lazy greedy and swap search over candidates, with an optimality bound",
        MethodKind::Candidates(crate::placement::Method::Greedy),
    ),
    (
        "exact",
        "the MILP over candidates, warm-started from greedy",
        MethodKind::Candidates(crate::placement::Method::Exact),
    ),
    (
        "auto",
        "the default: LO, a screened lattice, diverse starts raced by local search, with the bound (placement::auto); ground coverage, greedy then exact when its gap is above 1 %",
        MethodKind::Candidates(crate::placement::Method::Auto),
    ),
];

impl MethodName {
    /// Kim et al.'s genetic algorithm (LO; the default there).
    pub const GA: MethodName = MethodName("ga");
    /// CMA-ES, one searched sensor after another, then optionally all together (LO).
    pub const CMAES: MethodName = MethodName("cmaes");
    /// AutoSCOOP's evolution strategy (ground coverage; the default there).
    pub const ES: MethodName = MethodName("es");
    /// Lazy greedy and swap search over candidates.
    pub const GREEDY: MethodName = MethodName("greedy");
    /// The MILP over candidates.
    pub const EXACT: MethodName = MethodName("exact");
    /// The default: for LO a screen, diverse starts and a race ([`crate::placement::auto`]);
    /// for ground coverage greedy, then exact when its gap is above 1 %.
    pub const AUTO: MethodName = MethodName("auto");

    /// The name in scenario files and on the command line (`ga`, `cmaes`, ...).
    pub fn name(self) -> &'static str {
        self.0
    }

    /// Every method: the pose solvers in registry order, then `es`, `greedy`, `exact`, `auto`.
    pub fn all() -> &'static [MethodName] {
        static ALL: std::sync::OnceLock<Vec<MethodName>> = std::sync::OnceLock::new();
        ALL.get_or_init(|| {
            registry::SOLVERS
                .iter()
                .map(|e| MethodName(e.name))
                .chain(OTHER_METHODS.iter().map(|(n, _, _)| MethodName(n)))
                .collect()
        })
    }

    /// The method called `name`.
    pub fn parse(name: &str) -> Option<MethodName> {
        MethodName::all().iter().copied().find(|m| m.0 == name)
    }

    /// What it is, in a line.
    pub fn about(self) -> &'static str {
        match registry::find(self.0) {
            Some(e) => e.about,
            None => OTHER_METHODS
                .iter()
                .find(|(n, _, _)| *n == self.0)
                .map_or("", |(_, a, _)| a),
        }
    }

    /// What it is, for the driver that runs it.
    pub fn kind(self) -> MethodKind {
        match registry::find(self.0) {
            Some(e) => MethodKind::Pose(e),
            None => OTHER_METHODS
                .iter()
                .find(|(n, _, _)| *n == self.0)
                .map(|(_, _, k)| *k)
                // A `MethodName` is only made from the two lists.
                .unwrap_or(MethodKind::Candidates(crate::placement::Method::Auto)),
        }
    }

    /// Whether it is a pose solver (places searched sensors one after another, for LO).
    pub fn is_pose_search(self) -> bool {
        matches!(self.kind(), MethodKind::Pose(_))
    }

    /// The names of every method, quoted and joined, for messages.
    pub fn quoted() -> String {
        let names: Vec<String> = MethodName::all()
            .iter()
            .map(|m| format!("\"{}\"", m.0))
            .collect();
        names.join(", ")
    }
}

impl std::fmt::Display for MethodName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0)
    }
}

impl serde::Serialize for MethodName {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.0)
    }
}

impl<'de> serde::Deserialize<'de> for MethodName {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        MethodName::parse(&name).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown method `{name}`; use one of {}",
                MethodName::quoted()
            ))
        })
    }
}

impl schemars::JsonSchema for MethodName {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "MethodName".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let names: Vec<&str> = MethodName::all().iter().map(|m| m.0).collect();
        schemars::json_schema!({
            "description": "A method's name: a pose solver of the registry, or es, greedy, exact, auto.",
            "type": "string",
            "enum": names,
        })
    }
}

#[cfg(feature = "cli")]
impl clap::ValueEnum for MethodName {
    fn value_variants<'a>() -> &'a [Self] {
        MethodName::all()
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.0).help(self.about()))
    }
}

/// The scenario's `[objective]` and `[optimize]`, typed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Plan {
    /// `[objective] kind` (`lo`).
    pub kind: ObjectiveKind,
    /// `[optimize] method`, else the objective's own search: `ga` for LO, `es` for ground
    /// coverage.
    pub method: MethodName,
    /// `[objective] cell_m`: the target grid's cell edge in metres (1).
    pub cell_m: f64,
    /// Kim et al.'s GA.
    pub ga: GaParams,
    /// CMA-ES for the same placements.
    pub cmaes: PoseCmaes,
    /// AutoSCOOP (its fitness keys are `[objective]`'s, its search keys `[optimize]`'s).
    pub es: EsParams,
    /// Greedy, exact and auto over candidates.
    pub placement: PlacementParams,
    /// `[optimize]` as written (its keys checked), from which the registry's solvers are
    /// built ([`registry::Entry::make`]).
    #[serde(skip)]
    pub optimize: Option<toml::Table>,
}

/// Every key of `[optimize]`: [`OPTIMIZE_KEYS`] and those of the registry's solvers.
pub fn optimize_keys() -> &'static [&'static str] {
    static KEYS: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    KEYS.get_or_init(|| {
        let mut keys = OPTIMIZE_KEYS.to_vec();
        for k in registry::SOLVERS.iter().flat_map(|e| e.keys) {
            if !keys.contains(k) {
                keys.push(k);
            }
        }
        keys
    })
}

/// The keys of `[objective]`.
pub const OBJECTIVE_KEYS: &[&str] = &[
    "kind",
    "cell_m",
    "goal",
    "chi_per_m2",
    "fitness",
    "coverage_test",
    "chi_score",
    "tau",
    "centroid",
    "seamless",
    "theta_ds_m",
    "theta_sc_m",
    "zeta",
    "chi_cap",
    "theta_m",
    "mast_radius_m",
    "max_sensors",
];

/// The keys of `[optimize]`.
pub const OPTIMIZE_KEYS: &[&str] = &[
    "method",
    "seed",
    // The GA.
    "population",
    "generations",
    "crossover",
    "mutation",
    "two_opt",
    "two_opt_samples",
    "stall_generations",
    // CMA-ES (and `population`, `seed`).
    "evaluations",
    "sigma0",
    "restarts",
    "joint",
    "joint_evaluations",
    "joint_sigma0",
    // The ES.
    "mu",
    "lambda",
    "selection",
    "convergence",
    "epsilon",
    "sigma_decay",
    "max_epochs",
    "sigma_xy_m",
    "sigma_pitch_deg",
    "sigma_yaw_deg",
    "inner_search",
    "inner_evaluations",
    // Greedy, exact, auto.
    "candidate_step",
    "max_candidates",
    "solver",
    "time_limit_s",
    "budget",
    "goal_lo",
    "refine",
    "refine_evaluations",
    "refine_halvings",
    "refine_first_step",
    "refine_starts",
    "max_poses",
    "screen_azimuths",
];

impl Plan {
    /// Parses the two tables of the scenario `text` read from `path`.
    ///
    /// # Errors
    /// [`Error::Parse`] with the line for a key no method reads (with the nearest known key),
    /// [`Error::InvalidField`] naming the key for a value of the wrong type or range.
    pub fn from_tables(
        objective: Option<&toml::Table>,
        optimize: Option<&toml::Table>,
        text: &str,
        path: &Path,
    ) -> Result<Plan> {
        Plan::parse(objective, optimize, text, path).map_err(|e| match e {
            // A bad value: its line, and what was given.
            Error::InvalidField { field, message } => {
                let (table, key) = field.split_once('.').unwrap_or(("", &field));
                let t = match table {
                    "objective" => objective,
                    "optimize" => optimize,
                    _ => None,
                };
                let given = t
                    .and_then(|t| t.get(key))
                    .map(|v| format!(" (given: {v}, {})", a_type(v)))
                    .unwrap_or_default();
                match line_of(text, table, key) {
                    Some(line) => {
                        Error::parse(path, Some(line), format!("{field}: {message}{given}"))
                    }
                    None => Error::InvalidField {
                        field,
                        message: format!("{message}{given}"),
                    },
                }
            }
            other => other,
        })
    }

    fn parse(
        objective: Option<&toml::Table>,
        optimize: Option<&toml::Table>,
        text: &str,
        path: &Path,
    ) -> Result<Plan> {
        for (name, table, known) in [
            ("objective", objective, OBJECTIVE_KEYS),
            ("optimize", optimize, optimize_keys()),
        ] {
            for key in table.into_iter().flat_map(|t| t.keys()) {
                if !known.contains(&key.as_str()) {
                    let near = nearest(key, known)
                        .map(|k| format!("did you mean `{k}`? "))
                        .unwrap_or_default();
                    return Err(Error::parse(
                        path,
                        line_of(text, name, key),
                        format!(
                            "[{name}] has no key `{key}`; {near}the keys are {}",
                            known.join(", ")
                        ),
                    ));
                }
            }
        }
        let kind = match objective.and_then(|o| o.get("kind")) {
            None => ObjectiveKind::Lo,
            Some(v) => match v.as_str() {
                Some("lo") => ObjectiveKind::Lo,
                Some("ground_coverage") => ObjectiveKind::GroundCoverage,
                _ => {
                    return Err(Error::field(
                        "objective.kind",
                        format!(
                            "{v} is not known; use \"lo\" (Kim et al.) or \"ground_coverage\" (AutoSCOOP)"
                        ),
                    ));
                }
            },
        };
        let method = match optimize.and_then(|t| t.get("method")) {
            None => MethodName::AUTO,
            Some(v) => v.as_str().and_then(MethodName::parse).ok_or_else(|| {
                Error::field(
                    "optimize.method",
                    format!("{v} is not known; use one of {}", MethodName::quoted()),
                )
            })?,
        };
        // Every solver's keys are checked now, not when it runs.
        for e in registry::SOLVERS {
            (e.make)(optimize, &Overrides::default())?;
        }
        let cell_m = match objective.and_then(|o| o.get("cell_m")) {
            None => 1.0,
            Some(v) => v
                .as_float()
                .or_else(|| v.as_integer().map(|i| i as f64))
                .filter(|c| c.is_finite() && *c > 0.0)
                .ok_or_else(|| {
                    Error::field("objective.cell_m", "must be a positive number of metres")
                })?,
        };
        Ok(Plan {
            kind,
            method,
            cell_m,
            ga: GaParams::from_table(optimize)?,
            cmaes: PoseCmaes::from_table(optimize)?,
            es: EsParams::from_tables(objective, optimize)?,
            placement: PlacementParams::from_table(optimize)?,
            optimize: optimize.cloned(),
        })
    }
}

impl Default for Plan {
    /// A scenario without `[objective]` and `[optimize]`: LO by `auto`, every default.
    fn default() -> Self {
        Plan {
            kind: ObjectiveKind::Lo,
            method: MethodName::AUTO,
            cell_m: 1.0,
            ga: GaParams::default(),
            cmaes: PoseCmaes::default(),
            es: EsParams::default(),
            placement: PlacementParams::default(),
            optimize: None,
        }
    }
}

/// "a string", "an integer", ...: what a TOML value is, for messages.
fn a_type(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a number",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a date",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

/// The 1-based line of `key = ...` inside `[table]` of `text`, when it is written there.
fn line_of(text: &str, table: &str, key: &str) -> Option<usize> {
    let header = format!("[{table}]");
    let mut inside = false;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.starts_with('[') {
            inside = t.split('#').next().is_some_and(|h| h.trim() == header);
            continue;
        }
        if inside
            && t.strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        {
            return Some(i + 1);
        }
    }
    None
}

/// The known key nearest to `key` by edit distance, if it is a plausible typo (at most a third
/// of the key's letters differ).
pub(crate) fn nearest<'a>(key: &str, known: &[&'a str]) -> Option<&'a str> {
    let distance = |a: &str, b: &str| {
        let b: Vec<char> = b.chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut diag = row[0];
            row[0] = i + 1;
            for (j, cb) in b.iter().enumerate() {
                let up = row[j + 1];
                row[j + 1] = (diag + usize::from(ca != *cb)).min(row[j] + 1).min(up + 1);
                diag = up;
            }
        }
        row[b.len()]
    };
    known
        .iter()
        .map(|k| (distance(key, k), *k))
        .filter(|(d, _)| *d <= key.chars().count().div_ceil(3))
        .min()
        .map(|(_, k)| k)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(text: &str) -> Result<Plan> {
        let raw: toml::Table = toml::from_str(text).map_err(|e| Error::Input(e.to_string()))?;
        let table = |k: &str| raw.get(k).and_then(|v| v.as_table());
        Plan::from_tables(
            table("objective"),
            table("optimize"),
            text,
            Path::new("s.toml"),
        )
    }

    #[test]
    fn a_misspelt_key_names_its_line_and_the_key_meant() {
        let e = plan("[map]\npath = \"m.laz\"\n\n[optimize]\nmethod = \"ga\"\npopulaton = 10\n")
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.contains("s.toml, line 6"), "{e}");
        assert!(e.contains("did you mean `population`?"), "{e}");
        let e = plan("[objective]\nkind = \"ground_coverage\"\nzeat = -0.5\n")
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.contains("line 3") && e.contains("`zeta`"), "{e}");
        // Nothing near: no guess.
        let e = plan("[optimize]\nwhatever = 1\n")
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(
            e.contains("no key `whatever`") && !e.contains("did you mean"),
            "{e}"
        );
    }

    #[test]
    fn the_tables_become_each_methods_parameters() -> Result<()> {
        let p = plan(
            "[objective]\nkind = \"ground_coverage\"\ncell_m = 2\ngoal = 0.9\n\n\
             [optimize]\nmu = 10\nlambda = 5\ncandidate_step = { x = 3.0 }\nseed = 4\n",
        )?;
        assert_eq!(p.kind, ObjectiveKind::GroundCoverage);
        // No method named: auto, for either objective.
        assert_eq!(p.method, MethodName::AUTO);
        assert_eq!(p.cell_m, 2.0);
        assert_eq!(
            (p.es.mu, p.es.lambda, p.es.goal, p.es.seed),
            (10, 5, 0.9, 4)
        );
        assert_eq!((p.placement.candidate_step[0], p.placement.seed), (3.0, 4));
        assert_eq!(p.ga.seed, 4);
        assert_eq!(plan("")?, Plan::default());
        let e = plan("[optimize]\nmethod = \"sa\"\n")
            .err()
            .map(|e| e.to_string());
        assert!(e.is_some_and(|e| e.contains("optimize.method")));
        let e = plan("[objective]\ncell_m = -1\n")
            .err()
            .map(|e| e.to_string());
        assert!(e.is_some_and(|e| e.contains("objective.cell_m")));
        Ok(())
    }
}
