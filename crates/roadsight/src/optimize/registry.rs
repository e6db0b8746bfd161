//! The registry of pose solvers: a method's name, what it is, and how to build its
//! [`PoseSolver`] from a scenario's `[optimize]` and the command line. `method = "NAME"`,
//! `--method NAME`, compare's rows and Python's `METHODS` all read this list.

use super::ga::GaParams;
use super::pose_cmaes::PoseCmaes;
use super::random::RandomSearch;
use super::solver::{Overrides, PoseSolver};
use crate::Result;

/// Builds a solver from `[optimize]` and the command line.
pub type Make = fn(Option<&toml::Table>, &Overrides) -> Result<Box<dyn PoseSolver>>;

/// One method of the registry.
#[derive(Debug)]
pub struct Entry {
    /// Its name (`method = "NAME"`).
    pub name: &'static str,
    /// What it is, for `--help` and messages.
    pub about: &'static str,
    /// The keys of `[optimize]` it reads beyond [`crate::plan::OPTIMIZE_KEYS`] (the shared
    /// `seed`, `population`, `evaluations` and the GA's and CMA-ES's own are listed there).
    pub keys: &'static [&'static str],
    /// Builds it from `[optimize]` and the command line.
    pub make: Make,
    /// The schema of its parameters as results record them ([`PoseSolver::params`]).
    pub params: fn(&mut schemars::SchemaGenerator) -> schemars::Schema,
}

/// Every pose solver, by name.
pub const SOLVERS: &[Entry] = &[
    Entry {
        name: "ga",
        about: "Kim et al.'s genetic algorithm, one searched sensor after another (LO)",
        keys: &[],
        make: |t, o| Ok(Box::new(GaParams::from_table(t)?.with(o)?)),
        params: |g| g.subschema_for::<GaParams>(),
    },
    Entry {
        name: "cmaes",
        about: "CMA-ES, one searched sensor after another, then optionally all together (LO)",
        keys: &[],
        make: |t, o| Ok(Box::new(PoseCmaes::from_table(t)?.with(o)?)),
        params: |g| g.subschema_for::<PoseCmaes>(),
    },
    Entry {
        name: "random",
        about: "uniform random search at the same budget as CMA-ES, the floor (LO)",
        keys: &[],
        make: |t, o| Ok(Box::new(RandomSearch::from_table(t)?.with(o)?)),
        params: |g| g.subschema_for::<RandomSearch>(),
    },
];

/// The registry's entry for `name`.
pub fn find(name: &str) -> Option<&'static Entry> {
    SOLVERS.iter().find(|e| e.name == name)
}

/// The schema of a pose solver's `parameters` in a result: one of the registry's parameter
/// types (the result's `method` names which).
pub fn params_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
    let each: Vec<serde_json::Value> = SOLVERS
        .iter()
        .map(|e| serde_json::Value::from((e.params)(g)))
        .collect();
    schemars::json_schema!({
        "description": "The solver's parameters: those of the method the result names.",
        "anyOf": each,
    })
}

/// The names of every pose solver, in registry order.
pub fn names() -> Vec<&'static str> {
    SOLVERS.iter().map(|e| e.name).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_is_found_once_and_builds_from_no_table() {
        for e in SOLVERS {
            assert_eq!(SOLVERS.iter().filter(|f| f.name == e.name).count(), 1);
            let s = (e.make)(None, &Overrides::default()).unwrap();
            assert_eq!(s.name(), e.name);
            assert!(find(e.name).is_some());
        }
        assert!(find("simplex").is_none());
    }

    #[test]
    fn overrides_reach_the_solver_and_bad_ones_are_refused() {
        let o = Overrides {
            seed: Some(9),
            population: Some(12),
            generations: Some(4),
            evaluations: Some(50),
        };
        let ga = (find("ga").unwrap().make)(None, &o).unwrap();
        assert_eq!((ga.seed(), ga.budget()), (9, 4));
        let cm = (find("cmaes").unwrap().make)(None, &o).unwrap();
        assert_eq!((cm.seed(), cm.budget()), (9, 50));
        let bad = Overrides {
            population: Some(1),
            ..o
        };
        let e = (find("ga").unwrap().make)(None, &bad).err().unwrap();
        assert!(
            e.to_string().contains("--population must be at least 2"),
            "{e}"
        );
    }
}
