//! Exact placement as mixed-integer linear programs, through `good_lp`.
//!
//! **Maximum coverage**: a binary `x_c` per candidate and `0 <= y_e <= 1` per element,
//! maximise `sum w_e y_e` subject to `y_e <= sum_{c sees e} x_c`, at most `count` candidates
//! per group and, if set, `sum cost_c x_c <= budget`. **Minimum cost cover**: minimise
//! `sum cost_c x_c` subject to `sum w_e y_e >= goal` and the same links. An element seen by
//! one candidate only needs no row: its weight moves onto that candidate's `x_c`.
//!
//! Two solvers: `microlp` (pure Rust, always built) and HiGHS (cargo feature `highs`). A time
//! limit returns the best solution found; the bound is then the best of the caller's bound
//! (from the greedy), the LP relaxation and, with HiGHS, the dual bound its branch and bound
//! proved, so the reported gap always holds. Both solvers start from the caller's selection
//! (the greedy's), with every element it covers marked covered, so the start is feasible.
//!
//! `ROADSIGHT_HIGHS_LOG=FILE` writes HiGHS's own log (presolve, the bound as the search goes)
//! to `FILE`.

use std::time::Instant;

use good_lp::{
    Constraint, Expression, ProblemVariables, ResolutionError, Solution, SolutionStatus,
    SolverModel, Variable, WithInitialSolution, WithTimeLimit, variable,
};

use super::sets::Constraints;
use super::sets::CoverageSets;
use crate::{Error, Result};

/// Which MILP solver runs.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum MilpSolver {
    /// `microlp`: pure Rust, for small models.
    Microlp,
    /// HiGHS, with the cargo feature `highs`.
    Highs,
}

impl MilpSolver {
    /// HiGHS when it is built in, else microlp.
    pub fn best_available() -> MilpSolver {
        if cfg!(feature = "highs") {
            MilpSolver::Highs
        } else {
            MilpSolver::Microlp
        }
    }

    /// The solver's name in files and messages.
    pub fn name(self) -> &'static str {
        match self {
            MilpSolver::Microlp => "microlp",
            MilpSolver::Highs => "highs",
        }
    }

    /// Parses a name.
    ///
    /// # Errors
    /// [`Error::InvalidField`] for an unknown name or HiGHS in a build without it.
    pub fn from_name(name: &str) -> Result<MilpSolver> {
        match name {
            "microlp" => Ok(MilpSolver::Microlp),
            "highs" if cfg!(feature = "highs") => Ok(MilpSolver::Highs),
            "highs" => Err(Error::field(
                "optimize.solver",
                "this roadsight was built without HiGHS; rebuild with `--features highs` \
                 (needs cmake and libclang-dev) or use solver = \"microlp\"",
            )),
            other => Err(Error::field(
                "optimize.solver",
                format!("unknown solver `{other}`; use \"microlp\" or \"highs\""),
            )),
        }
    }
}

/// What the MILP found.
#[derive(Debug, Clone, PartialEq)]
pub struct Exact {
    /// The chosen candidates, ascending.
    pub chosen: Vec<usize>,
    /// The weight they cover.
    pub value: u64,
    /// Their cost.
    pub cost: f64,
    /// Maximum coverage: no selection covers more. Minimum cost: no cover costs less.
    pub bound: f64,
    /// Whether the solver proved its answer optimal.
    pub optimal: bool,
    /// The solver that ran.
    pub solver: MilpSolver,
    /// Wall time in seconds.
    pub seconds: f64,
}

struct Model {
    vars: ProblemVariables,
    x: Vec<Variable>,
    /// The covered-element variables and the candidates that see their element.
    y: Vec<(Variable, Vec<usize>)>,
    objective: Expression,
    covered: Expression,
    constraints: Vec<Constraint>,
}

/// Builds the variables, the covered-weight expression and the link rows.
fn build(sets: &CoverageSets, integral: bool) -> Model {
    let n = sets.candidates();
    let mut vars = ProblemVariables::new();
    let def = if integral {
        variable().binary()
    } else {
        variable().min(0.0).max(1.0)
    };
    let x = vars.add_vector(def, n);
    let mut seen_by: Vec<Vec<usize>> = vec![Vec::new(); sets.elements()];
    for (c, s) in sets.sets.iter().enumerate() {
        for &e in s {
            seen_by[e as usize].push(c);
        }
    }
    let mut covered = Expression::with_capacity(n);
    let mut constraints = Vec::new();
    let mut ys = Vec::new();
    for (e, cands) in seen_by.into_iter().enumerate() {
        let w = sets.weights[e] as f64;
        match cands.as_slice() {
            [] => {}
            [c] => covered.add_mul(w, x[*c]),
            _ => {
                let y = vars.add(variable().min(0.0).max(1.0));
                covered.add_mul(w, y);
                let links: Expression = cands.iter().map(|&c| x[c]).sum();
                constraints.push(good_lp::constraint::leq(y, links));
                ys.push((y, cands));
            }
        }
    }
    Model {
        vars,
        x,
        y: ys,
        objective: Expression::default(),
        covered,
        constraints,
    }
}

fn caps(cons: &Constraints, x: &[Variable]) -> Vec<Constraint> {
    let mut rows = Vec::new();
    for (g, &cap) in cons.max_per_group.iter().enumerate() {
        let members: Vec<Variable> = (0..x.len())
            .filter(|&c| cons.group[c] == g)
            .map(|c| x[c])
            .collect();
        if members.len() > cap {
            let sum: Expression = members.into_iter().sum();
            rows.push(good_lp::constraint::leq(sum, cap as f64));
        }
    }
    rows
}

fn cost_expr(cons: &Constraints, x: &[Variable]) -> Expression {
    let mut e = Expression::with_capacity(x.len());
    for (c, v) in x.iter().enumerate() {
        e.add_mul(cons.cost[c], *v);
    }
    e
}

/// What one solve gave.
struct Outcome {
    /// The `x` values.
    values: Vec<f64>,
    /// Whether the solver proved them optimal.
    optimal: bool,
    /// The bound on the optimum the solver proved (HiGHS's dual bound), if it reports one.
    bound: Option<f64>,
}

/// Runs `f`, turning a panic of the solver (microlp asserts on integrality) into an error: it
/// must not take the program down, the caller falls back to the greedy answer.
fn guarded(
    f: impl FnOnce() -> std::result::Result<Outcome, String>,
) -> std::result::Result<Outcome, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f))
        .unwrap_or_else(|_| Err("the solver stopped on an internal error".into()))
}

/// Solves `model` through `good_lp` and returns the `x` values and whether they are optimal.
fn solve<M>(model: M, x: &[Variable]) -> std::result::Result<Outcome, String>
where
    M: SolverModel<Error = ResolutionError>,
{
    guarded(|| {
        let s = model.solve().map_err(|e| e.to_string())?;
        Ok(Outcome {
            values: x.iter().map(|v| s.value(*v)).collect(),
            optimal: matches!(s.status(), SolutionStatus::Optimal),
            bound: None,
        })
    })
}

#[derive(Clone, Copy, PartialEq)]
enum Sense {
    MaxCoverage,
    MinCost { goal: u64 },
}

/// One solve of the integral model or its relaxation with the chosen solver.
fn run(
    sets: &CoverageSets,
    cons: &Constraints,
    sense: Sense,
    solver: MilpSolver,
    integral: bool,
    time_limit_s: f64,
    warm: &[usize],
) -> std::result::Result<Outcome, String> {
    let mut m = build(sets, integral);
    m.constraints.extend(caps(cons, &m.x));
    // HiGHS's column of each variable: the order the variables were made in.
    let column: std::collections::HashMap<Variable, usize> = match solver {
        MilpSolver::Highs => m
            .vars
            .iter_variables_with_def()
            .enumerate()
            .map(|(i, (v, _))| (v, i))
            .collect(),
        MilpSolver::Microlp => Default::default(),
    };
    let problem = match sense {
        Sense::MaxCoverage => {
            if let Some(b) = cons.budget {
                m.constraints
                    .push(good_lp::constraint::leq(cost_expr(cons, &m.x), b));
            }
            m.objective = m.covered.clone();
            m.vars.maximise(m.objective.clone())
        }
        Sense::MinCost { goal } => {
            m.constraints
                .push(good_lp::constraint::geq(m.covered.clone(), goal as f64));
            m.objective = cost_expr(cons, &m.x);
            m.vars.minimise(m.objective.clone())
        }
    };
    let mut start = vec![false; m.x.len()];
    for &c in warm {
        start[c] = true;
    }
    // The start with the elements it covers marked covered: a feasible point of the model.
    let on = |b: bool| if b { 1.0 } else { 0.0 };
    let initial: Vec<(Variable, f64)> =
        m.x.iter()
            .zip(&start)
            .map(|(v, &s)| (*v, on(s)))
            .chain(
                m.y.iter()
                    .map(|(v, cands)| (*v, on(cands.iter().any(|&c| start[c])))),
            )
            .collect();
    let limit = time_limit_s.max(0.01);
    match solver {
        MilpSolver::Microlp => {
            let mut model = problem
                .using(good_lp::microlp)
                .with_all(m.constraints)
                .with_time_limit(limit);
            if integral && !warm.is_empty() {
                model = model.with_initial_solution(initial);
            }
            solve(model, &m.x)
        }
        MilpSolver::Highs => {
            let x: Vec<usize> = m.x.iter().map(|v| column[v]).collect();
            let initial: Vec<(usize, f64)> = initial.iter().map(|(v, s)| (column[v], *s)).collect();
            highs_run(problem, m.constraints, &x, limit, integral, &initial)
        }
    }
}

/// HiGHS through its own crate rather than `good_lp`'s solution, which drops the dual bound
/// of a search the time limit stopped.
#[cfg(feature = "highs")]
fn highs_run(
    problem: good_lp::variable::UnsolvedProblem,
    constraints: Vec<Constraint>,
    x: &[usize],
    limit: f64,
    integral: bool,
    initial: &[(usize, f64)],
) -> std::result::Result<Outcome, String> {
    use highs::{HighsModelStatus as S, HighsSolutionStatus};
    guarded(|| {
        let mut model = problem
            .using(good_lp::highs)
            .with_all(constraints)
            .try_into_inner()
            .map_err(|e| e.to_string())?;
        model.make_quiet();
        let option = |e: highs::TrySetOptionError| format!("HiGHS option: {e:?}");
        if let Some(log) = std::env::var_os("ROADSIGHT_HIGHS_LOG") {
            let log = log.to_string_lossy().into_owned();
            model
                .try_set_option("log_file", log.as_str())
                .map_err(option)?;
            model.try_set_option("output_flag", true).map_err(option)?;
            model
                .try_set_option("log_to_console", false)
                .map_err(option)?;
        }
        model.try_set_option("time_limit", limit).map_err(option)?;
        model.try_set_option("threads", 1i32).map_err(option)?;
        model.try_set_option("mip_rel_gap", 0.0).map_err(option)?;
        if integral {
            let mut cols = vec![0.0; model.num_cols()];
            for &(col, value) in initial {
                cols[col] = value;
            }
            model
                .try_set_solution(Some(&cols), None, None, None)
                .map_err(|e| format!("HiGHS start: {e:?}"))?;
        }
        let solved = model.try_solve().map_err(|e| format!("HiGHS: {e:?}"))?;
        let optimal = match solved.status() {
            // A MIP's gap is 0 when proven (infinite for the relaxation, which has none).
            S::Optimal => solved.mip_gap() <= 0.0 || !integral,
            S::ReachedTimeLimit
            | S::ReachedSolutionLimit
            | S::ReachedInterrupt
            | S::ReachedIterationLimit
            | S::ReachedMemoryLimit
            | S::ObjectiveBound
            | S::ObjectiveTarget => false,
            other => return Err(format!("HiGHS stopped: {other:?}")),
        };
        if solved.primal_solution_status() != HighsSolutionStatus::Feasible {
            return Err("HiGHS found no solution".into());
        }
        let bound = if integral {
            solved
                .double_info_value(c"mip_dual_bound")
                .ok()
                .filter(|b| b.is_finite())
        } else {
            None
        };
        let columns = solved.get_solution();
        Ok(Outcome {
            values: x.iter().map(|&col| columns.columns()[col]).collect(),
            optimal,
            bound,
        })
    })
}

#[cfg(not(feature = "highs"))]
fn highs_run(
    _: good_lp::variable::UnsolvedProblem,
    _: Vec<Constraint>,
    _: &[usize],
    _: f64,
    _: bool,
    _: &[(usize, f64)],
) -> std::result::Result<Outcome, String> {
    Err("this roadsight was built without HiGHS (cargo feature `highs`)".into())
}

fn chosen_of(values: &[f64]) -> Vec<usize> {
    (0..values.len()).filter(|&c| values[c] > 0.5).collect()
}

/// The most weight at most `cons` allows, proven within `time_limit_s` or returned with a
/// bound. `warm` (the greedy's answer) starts the search and is returned if the solver finds
/// nothing better; `bound` is the caller's own upper bound (the greedy's).
///
/// # Errors
/// [`Error::InvalidField`] when `cons` does not describe the candidates.
pub fn max_coverage(
    sets: &CoverageSets,
    cons: &Constraints,
    solver: MilpSolver,
    time_limit_s: f64,
    warm: &[usize],
    bound: f64,
) -> Result<Exact> {
    cons.validate(sets.candidates())?;
    let started = Instant::now();
    let sense = Sense::MaxCoverage;
    let (mut chosen, optimal, proved) =
        match run(sets, cons, sense, solver, true, time_limit_s, warm) {
            Ok(o) => (chosen_of(&o.values), o.optimal, o.bound),
            Err(_) => (warm.to_vec(), false, None),
        };
    if sets.value(&chosen) < sets.value(warm) || !feasible(cons, &chosen) {
        chosen = warm.to_vec();
    }
    chosen.sort_unstable();
    let value = sets.value(&chosen);
    let mut best_bound = bound;
    if let Some(b) = proved {
        // Round the solver's tolerance outwards: the bound must not fall below the optimum.
        best_bound = best_bound.min(b * (1.0 + 1e-7) + 1e-6);
    }
    if optimal {
        best_bound = value as f64;
    } else {
        let left = (time_limit_s - started.elapsed().as_secs_f64()).max(1.0);
        if let Ok(Outcome {
            values,
            optimal: true,
            ..
        }) = run(sets, cons, sense, solver, false, left, &[])
        {
            best_bound = best_bound.min(relaxed_value(sets, &values));
        }
    }
    Ok(Exact {
        cost: super::sets::cost_of(cons, &chosen),
        chosen,
        value,
        bound: best_bound.max(value as f64),
        optimal,
        solver,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// The cheapest selection `cons` allows that covers at least `goal`. `warm` is a known cover
/// (the greedy's) and `bound` a known lower bound on the cost.
///
/// # Errors
/// [`Error::InvalidField`] when `cons` does not describe the candidates or `warm` is not a
/// cover.
pub fn min_cost(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
    solver: MilpSolver,
    time_limit_s: f64,
    warm: &[usize],
    bound: f64,
) -> Result<Exact> {
    cons.validate(sets.candidates())?;
    if sets.value(warm) < goal {
        return Err(Error::field(
            "optimize.goal",
            "the starting selection does not reach the goal",
        ));
    }
    let started = Instant::now();
    let sense = Sense::MinCost { goal };
    let cost = |c: &[usize]| super::sets::cost_of(cons, c);
    let (mut chosen, optimal, proved) =
        match run(sets, cons, sense, solver, true, time_limit_s, warm) {
            Ok(o) => (chosen_of(&o.values), o.optimal, o.bound),
            Err(_) => (warm.to_vec(), false, None),
        };
    if sets.value(&chosen) < goal || cost(&chosen) > cost(warm) || !feasible(cons, &chosen) {
        chosen = warm.to_vec();
    }
    chosen.sort_unstable();
    let mut best_bound = bound;
    if let Some(b) = proved {
        best_bound = best_bound.max(b * (1.0 - 1e-7) - 1e-6);
    }
    let c = cost(&chosen);
    if optimal {
        best_bound = c;
    } else {
        let left = (time_limit_s - started.elapsed().as_secs_f64()).max(1.0);
        if let Ok(Outcome {
            values,
            optimal: true,
            ..
        }) = run(sets, cons, sense, solver, false, left, &[])
        {
            let lp: f64 = values.iter().zip(&cons.cost).map(|(v, c)| v * c).sum();
            best_bound = best_bound.max(lp);
        }
    }
    Ok(Exact {
        value: sets.value(&chosen),
        cost: c,
        chosen,
        bound: best_bound.min(c),
        optimal,
        solver,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// Whether a selection keeps the group caps and the budget.
fn feasible(cons: &Constraints, chosen: &[usize]) -> bool {
    let mut counts = vec![0usize; cons.max_per_group.len()];
    for &c in chosen {
        counts[cons.group[c]] += 1;
    }
    counts
        .iter()
        .zip(&cons.max_per_group)
        .all(|(n, cap)| n <= cap)
        && cons
            .budget
            .is_none_or(|b| super::sets::cost_of(cons, chosen) <= b + 1e-9 * b.abs().max(1.0))
}

/// The LP relaxation's covered weight at fractional `x`: each element counts
/// `min(1, sum of x over its candidates)`, as the optimal `y` would.
fn relaxed_value(sets: &CoverageSets, x: &[f64]) -> f64 {
    let mut reach = vec![0.0f64; sets.elements()];
    for (c, s) in sets.sets.iter().enumerate() {
        for &e in s {
            reach[e as usize] += x[c];
        }
    }
    reach
        .iter()
        .zip(&sets.weights)
        .map(|(r, &w)| r.min(1.0) * w as f64)
        .sum::<f64>()
        // Round the solver's tolerance up: the bound must not fall below the optimum.
        * (1.0 + 1e-7)
}
