//! `roadsight optimize` and `roadsight sweep`: Kim et al.'s GA through sequential placement,
//! and AutoSCOOP's evolution strategy; both checkpoint into their output folder and resume.

use std::path::Path;
use std::time::Instant;

use crate::grid::OccupancySpace;
use crate::objective::{Beams, Evaluation, Evaluator};
use crate::optimize::ga::{GaParams, Generation};
use crate::optimize::pose_cmaes;
use crate::optimize::registry;
use crate::optimize::search::COMPONENTS;
use crate::optimize::sequential::{self, Checkpoint, Placed, Placement};
use crate::optimize::solver::{Overrides, PoseSolver};
use crate::plan::MethodKind;
use crate::scenario::{MethodName, Scenario};
use crate::{Error, Result};
use rayon::prelude::*;

use super::evaluate::{load, percent};
use super::outputs::{
    EsHistoryRow, EsRun, EsSensorOut, HistoryRow, Outcome, PoseRun, PoseSensor, PoseSensorRun,
    ResultHeader, SearchSection, SoFar, SoFarSensor, SpaceHeader, SweepRow, round_to, to_json_file,
    write_csv,
};
use super::text::{Table, metric_title, pose_cells, thousands};
use super::{Ctx, Output, Stage, done};

/// What `optimize` runs with beyond the scenario: the command line's overrides and Python's
/// keywords, readable from a table of the same names (`resume` and `stop_after` among them;
/// unknown keys refused) and checked by [`OptimizeOpts::validate`] before every run.
#[derive(Debug, Clone, Default, PartialEq, serde::Deserialize)]
#[serde(from = "OptimizeTable")]
pub struct OptimizeOpts {
    /// The method, instead of the scenario's (`[optimize] method`, else its objective's search).
    pub method: Option<MethodName>,
    /// The seed, instead of `[optimize] seed`.
    pub seed: Option<u64>,
    /// The GA's population, instead of `[optimize] population`.
    pub population: Option<usize>,
    /// The GA's generations, instead of `[optimize] generations`.
    pub generations: Option<usize>,
    /// CMA-ES's budget per searched sensor, instead of `[optimize] evaluations`.
    pub evaluations: Option<usize>,
    /// The MILP solver of `exact` and `auto` (`microlp`, `highs`).
    pub solver: Option<String>,
    /// The MILP's time limit in seconds.
    pub time_limit_s: Option<f64>,
    /// Resume or stop the GA and the ES.
    pub resume: Resume,
}

/// `roadsight optimize`: the scenario's method (or `opts.method`) on its objective, the result
/// files written into `out`.
///
/// # Errors
/// Bad input (the scenario, a method that does not fit the objective, resuming a method that
/// does not checkpoint), or a file that cannot be written.
pub fn run(sc: &Scenario, out: &Path, opts: &OptimizeOpts, ctx: &Ctx<'_>) -> Result<Output> {
    opts.validate()?;
    let kind = opts.method.unwrap_or(sc.plan.method).kind();
    if (opts.resume.resume || opts.resume.stop_after.is_some()) && !kind.checkpoints() {
        return Err(Error::Input(format!(
            "--resume and --stop-after apply to the searches that run for long, {} and es; greedy, exact and auto run to their end (exact: within --time-limit)",
            registry::names().join(", ")
        )));
    }
    if !kind.fits(sc.plan.kind) {
        return Err(wrong_method(sc));
    }
    // Resumed, the flags not given again are the checkpoint's; those given must match it.
    let resumed;
    let opts = if opts.resume.resume {
        resumed = from_checkpoint(opts, kind, out)?;
        &resumed
    } else {
        opts
    };
    match kind {
        MethodKind::Pose(entry) => {
            let solver = (entry.make)(sc.plan.optimize.as_ref(), &opts.overrides())?;
            optimize(sc, out, solver.as_ref(), &opts.resume, ctx)
        }
        MethodKind::Es => optimize_es(sc, out, opts.seed, &opts.resume, ctx),
        MethodKind::Candidates(m) => super::placement::optimize(
            sc,
            out,
            m,
            opts.seed,
            opts.solver.as_deref(),
            opts.time_limit_s,
            ctx,
        ),
    }
}

/// [`OptimizeOpts`] as a table holds it: [`Resume`]'s two keys beside the others (serde's
/// `flatten` cannot refuse unknown keys).
#[derive(Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
struct OptimizeTable {
    method: Option<MethodName>,
    seed: Option<u64>,
    population: Option<usize>,
    generations: Option<usize>,
    evaluations: Option<usize>,
    solver: Option<String>,
    time_limit_s: Option<f64>,
    resume: bool,
    stop_after: Option<usize>,
}

impl From<OptimizeTable> for OptimizeOpts {
    fn from(t: OptimizeTable) -> OptimizeOpts {
        OptimizeOpts {
            method: t.method,
            seed: t.seed,
            population: t.population,
            generations: t.generations,
            evaluations: t.evaluations,
            solver: t.solver,
            time_limit_s: t.time_limit_s,
            resume: Resume {
                resume: t.resume,
                stop_after: t.stop_after,
            },
        }
    }
}

impl OptimizeOpts {
    /// Checks the options: a population of at least 2, evaluations of at least 1, a known MILP
    /// solver, a positive time limit.
    ///
    /// # Errors
    /// [`Error::Input`] or [`Error::InvalidField`] naming the flag.
    pub fn validate(&self) -> Result<()> {
        let o = self.overrides();
        o.checked_population()?;
        o.checked_evaluations()?;
        if let Some(name) = &self.solver {
            crate::placement::exact::MilpSolver::from_name(name)?;
        }
        if let Some(t) = self.time_limit_s
            && !(t.is_finite() && t > 0.0)
        {
            return Err(Error::Input(
                "--time-limit takes a positive number of seconds".into(),
            ));
        }
        Ok(())
    }

    /// The flags a pose solver takes.
    pub fn overrides(&self) -> Overrides {
        Overrides {
            seed: self.seed,
            population: self.population,
            generations: self.generations,
            evaluations: self.evaluations,
        }
    }
}

/// The error of a method that does not fit the scenario's objective.
fn wrong_method(sc: &Scenario) -> Error {
    Error::Input(format!(
        "{}: methods {} place lidars for LO (objective kind \"lo\"), method es sensors for ground_coverage; use greedy, exact or auto for either",
        sc.path.display(),
        registry::names().join(", ")
    ))
}

/// `opts` with the seed, population and generations of the checkpoint in `out` where they are
/// not given, so that `--resume DIR` alone continues the run as it was started.
///
/// # Errors
/// [`Error::Input`] naming the flag given with another value than the checkpoint's.
fn from_checkpoint(opts: &OptimizeOpts, kind: MethodKind, out: &Path) -> Result<OptimizeOpts> {
    let (_, _, head) = checkpoint_head(out)?;
    let saved = match kind {
        MethodKind::Es => head.parameters.get("es").cloned().unwrap_or_default(),
        _ => head.parameters,
    };
    let by = match kind {
        MethodKind::Pose(e) => (e.make)(None, &Overrides::default())?.label(),
        _ => "ES",
    };
    // Each flag the checkpoint's parameters have (the GA has no `evaluations`, CMA-ES no
    // `generations`).
    let pick = |flag: &str, given: Option<u64>| -> Result<Option<u64>> {
        let kept = saved.get(flag).and_then(serde_json::Value::as_u64);
        match (given, kept) {
            (Some(g), Some(k)) if g != k => Err(Error::Input(format!(
                "--{flag} {g}, but the run in {} was started with other {by} parameters ({flag} {k}): leave --{flag} out to resume it, or run without --resume to start afresh",
                out.display(),
            ))),
            (Some(g), _) => Ok(Some(g)),
            (None, k) => Ok(k),
        }
    };
    let size = |flag: &str, given: Option<usize>| -> Result<Option<usize>> {
        Ok(pick(flag, given.map(|n| n as u64))?.map(|n| n as usize))
    };
    let mut o = opts.clone();
    o.seed = pick("seed", opts.seed)?;
    if let MethodKind::Pose(_) = kind {
        o.population = size("population", opts.population)?;
        o.generations = size("generations", opts.generations)?;
        o.evaluations = size("evaluations", opts.evaluations)?;
    }
    Ok(o)
}

/// The GA's parameters from the scenario's `[optimize]`, with the command line's overrides.
pub fn params(
    sc: &Scenario,
    seed: Option<u64>,
    population: Option<usize>,
    generations: Option<usize>,
) -> Result<GaParams> {
    sc.plan.ga.clone().with(&Overrides {
        seed,
        population,
        generations,
        evaluations: None,
    })
}

/// The checkpoint's file name in the output folder.
pub const CHECKPOINT: &str = "checkpoint.json";

/// The checkpoint file: what it resumes, and with which parameters. (Serialised directly, not
/// through `serde_json::Value`, which cannot hold the generator's 128-bit state.)
#[derive(serde::Serialize, serde::Deserialize)]
struct CheckpointFile<C> {
    version: String,
    /// `ga` or `es`.
    #[serde(default = "ga")]
    method: String,
    scenario: std::path::PathBuf,
    parameters: serde_json::Value,
    checkpoint: C,
}

fn ga() -> String {
    "ga".into()
}

/// Writes a method's checkpoint into `out` after every generation or epoch and tells the
/// method whether to go on (not once the observer cancels or after `stop_after` saves).
struct Saver<'a> {
    out: &'a Path,
    method: &'static str,
    scenario: std::path::PathBuf,
    parameters: serde_json::Value,
    stop_after: Option<usize>,
    saved: usize,
    error: Option<Error>,
    observer: &'a dyn super::Observer,
}

impl<'a> Saver<'a> {
    fn new(
        out: &'a Path,
        method: &'static str,
        sc: &Scenario,
        parameters: serde_json::Value,
        resume: &Resume,
        observer: &'a dyn super::Observer,
    ) -> Saver<'a> {
        Saver {
            out,
            method,
            scenario: sc.path.clone(),
            parameters,
            stop_after: resume.stop_after,
            saved: 0,
            error: None,
            observer,
        }
    }

    /// Saves `checkpoint`; whether the run goes on.
    fn save<C: serde::Serialize>(&mut self, checkpoint: &C) -> bool {
        let file = CheckpointFile {
            version: env!("CARGO_PKG_VERSION").into(),
            method: self.method.into(),
            scenario: self.scenario.clone(),
            parameters: self.parameters.clone(),
            checkpoint,
        };
        let written = serde_json::to_vec(&file)
            .map_err(Error::from)
            .and_then(|b| crate::fsutil::write_file(&self.out.join(CHECKPOINT), &b));
        if let Err(e) = written {
            self.error = Some(e);
            return false;
        }
        self.saved += 1;
        !self.observer.cancelled() && self.stop_after.is_none_or(|n| self.saved <= n)
    }

    /// The error of a failed save, if any.
    fn finish(self) -> Result<()> {
        match self.error {
            Some(e) => Err(e.context(format!(
                "writing the checkpoint into {}",
                self.out.display()
            ))),
            None => Ok(()),
        }
    }
}

/// What a stopped run hands back: its checkpoint and the command that continues it.
fn stopped(sc: &Scenario, out: &Path, observer: &dyn super::Observer, so_far: SoFar) -> Output {
    Output::Stopped {
        so_far,
        checkpoint: out.join(CHECKPOINT),
        resume: format!(
            "roadsight optimize {} --resume {}",
            sc.path.display(),
            out.display()
        ),
        cancelled: observer.cancelled(),
    }
}

/// How a GA or ES run treats its checkpoint.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Resume {
    /// Continue from the checkpoint in the output folder.
    pub resume: bool,
    /// Stop after this many generations or epochs (checkpoint written), to resume later.
    pub stop_after: Option<usize>,
}

/// Runs sequential placement with a progress stage per searched sensor, saving a checkpoint in
/// `out` after every generation. Returns the best answer so far when the run stopped
/// (cancelled, `stop_after`).
fn place(
    sc: &Scenario,
    eval: Evaluator<'_>,
    searcher: &dyn PoseSolver,
    ctx: &Ctx<'_>,
    out: &Path,
    checkpoint: Option<Checkpoint>,
    resume: &Resume,
) -> Result<std::result::Result<Finished, SoFar>> {
    let labels: Vec<String> = sc
        .sensors
        .iter()
        .filter(|s| s.pose.is_none())
        .map(|s| s.label.clone())
        .collect();
    let mut stages: Vec<Option<Stage<'_>>> = labels.iter().map(|_| None).collect();
    let method = searcher.name();
    let steps = searcher.budget();
    let mut saver = Saver::new(out, method, sc, searcher.params(), resume, ctx.observer);
    // The GA's steps are its generations, CMA-ES's the poses it scored.
    let at = |g: &Generation| searcher.step_of(g);
    let step = |stage: &mut Stage<'_>, g: &Generation, started: &Instant| {
        let secs = started.elapsed().as_secs_f64().max(1e-9);
        stage.step(
            at(g) as u64,
            Some(g.best_lo as f64),
            Some(g.evaluations),
            &format!(
                "best LO {}  {:.0} poses/s",
                thousands(g.best_lo),
                g.evaluations as f64 / secs
            ),
        );
    };
    let joint_state = checkpoint.as_ref().and_then(|c| c.joint.clone());
    let joint_history = std::cell::RefCell::new(
        checkpoint
            .as_ref()
            .map(|c| c.joint_history.clone())
            .unwrap_or_default(),
    );
    let sensors = sc.sequential_sensors(eval.space)?;
    // The whole run: every searched sensor's steps, then the joint stage's, whose steps are
    // its candidates (each walks every searched lidar).
    let run_started = Instant::now();
    let joint_steps = searcher.joint().map_or(0, |p| {
        let n = labels.len().max(1);
        p.joint_evaluations.unwrap_or(p.evaluations * n) / n
    });
    let run_steps = (steps * labels.len() + joint_steps) as u64;
    let outcome = sequential::place_resumable(
        &sensors,
        eval,
        searcher,
        checkpoint,
        |k, g: &Generation, started: &Instant| {
            let stage = stages[k].get_or_insert_with(|| {
                Stage::new(ctx.observer, &labels[k], Some(steps as u64))
                    .kept()
                    .of_sensor(k)
                    .in_run(run_started, (k * steps) as u64, run_steps)
            });
            step(stage, g, started);
            if at(g) >= steps {
                stage.done(at(g) as u64);
            }
        },
        |c: &Checkpoint| saver.save(c),
    );
    // Refused (a search that met no feasible pose): a fresh run leaves no checkpoint behind.
    if outcome.is_err() && !resume.resume {
        let _ = std::fs::remove_file(out.join(CHECKPOINT));
    }
    let placed = match outcome? {
        Placement::Done(placed) => placed,
        Placement::Stopped { so_far, lo, .. } => {
            saver.finish()?;
            return Ok(Err(so_far_of(method, &so_far, lo)));
        }
    };
    // The joint stage, after the sequential one.
    let Some(p) = searcher.joint() else {
        saver.finish()?;
        return Ok(Ok((placed, None)));
    };
    let done: Vec<crate::optimize::ga::GaResult> =
        placed.iter().filter_map(|s| s.ga.clone()).collect();
    let mut stage = Stage::new(ctx.observer, "joint", Some(joint_steps as u64))
        .kept()
        .in_run(run_started, (steps * labels.len()) as u64, run_steps);
    let outcome = sequential::joint(
        &sensors,
        eval,
        &placed,
        p,
        joint_state,
        |g, started| {
            joint_history.borrow_mut().push(*g);
            step(&mut stage, g, started);
        },
        |st| {
            saver.save(&Checkpoint {
                done: done.clone(),
                current: None,
                joint: Some(st.clone()),
                joint_history: joint_history.borrow().clone(),
            })
        },
    )?;
    saver.finish()?;
    match outcome {
        Ok(j) => {
            stage.done(joint_steps as u64);
            let mut placed = placed;
            for (s, pose) in placed
                .iter_mut()
                .filter(|s| s.search.is_some())
                .zip(&j.poses)
            {
                s.pose = *pose;
            }
            Ok(Ok((placed, Some((j, joint_history.into_inner())))))
        }
        Err((st, poses)) => {
            let mut so_far = placed;
            for (s, pose) in so_far.iter_mut().filter(|s| s.search.is_some()).zip(&poses) {
                s.pose = *pose;
            }
            let lo = (-st.best_f).max(0.0) as usize;
            Ok(Err(so_far_of(method, &so_far, lo)))
        }
    }
}

/// A finished placement: every sensor, and the joint stage with its generations when it ran.
type Finished = (Vec<Placed>, Option<(pose_cmaes::Joint, Vec<Generation>)>);

/// The best answer so far of a stopped placement.
fn so_far_of(method: &str, so_far: &[Placed], lo: usize) -> SoFar {
    SoFar {
        method: method.into(),
        sensors: so_far
            .iter()
            .map(|s| SoFarSensor {
                label: s.label.clone(),
                model: s.model.clone(),
                pose: s.pose,
                fixed: s.search.is_none(),
                in_progress: s.ga.is_none() && s.search.is_some(),
            })
            .collect(),
        value: lo as f64,
    }
}

fn sensor_out(
    p: &Placed,
    r: &Evaluation,
    i: usize,
    space: &OccupancySpace,
    continuous: bool,
) -> PoseSensor {
    PoseSensor {
        label: p.label.clone(),
        model: p.model.clone(),
        fixed: p.ga.is_none(),
        pose: p.pose,
        lo: r.alone[i],
        lo_percent: percent(r.alone[i], space),
        gain: r.gain[i],
        ga: p.ga.as_ref().zip(p.search.as_ref()).map(|(ga, search)| {
            // A continuous search (CMA-ES, random search) has no chromosome and no generation
            // 0 of an initial population.
            PoseSensorRun {
                evaluations: ga.evaluations,
                memo_hits: ga.memo_hits,
                generations_run: ga.history.len() - usize::from(!continuous).min(ga.history.len()),
                lo_with_previous: ga.lo,
                search: search
                    .sections
                    .iter()
                    .map(|s| SearchSection {
                        component: COMPONENTS[s.component].to_string(),
                        range: [s.lo, s.hi],
                        bits: if continuous { 0 } else { s.bits },
                        resolution: if continuous { 0.0 } else { s.resolution() },
                    })
                    .collect(),
                mount_areas: search.mount_areas.clone(),
                runs: ga.runs.clone(),
            }
        }),
    }
}

/// The checkpoint file in `out`: its path, its bytes and its head (what it resumes, with which
/// parameters).
fn checkpoint_head(
    out: &Path,
) -> Result<(
    std::path::PathBuf,
    Vec<u8>,
    CheckpointFile<serde::de::IgnoredAny>,
)> {
    let path = out.join(CHECKPOINT);
    let bytes = super::evaluate::read_to_resume(&path)?;
    let head = serde_json::from_slice(&bytes).map_err(|e| {
        Error::Input(format!(
            "{}: not a roadsight checkpoint: {e}",
            path.display()
        ))
    })?;
    Ok((path, bytes, head))
}

/// Reads the checkpoint of `method` in `out`, checking that it was made with these parameters.
fn read_checkpoint<C: serde::de::DeserializeOwned>(
    method: &str,
    parameters: serde_json::Value,
    out: &Path,
) -> Result<C> {
    let (path, bytes, head) = checkpoint_head(out)?;
    if head.method != method {
        return Err(Error::Input(format!(
            "{}: the checkpoint of a `{}` run, not of `{method}`; resume with the same method",
            path.display(),
            head.method
        )));
    }
    if head.parameters != parameters {
        return Err(Error::Input(format!(
            "{}: made with other {} parameters ({}); resume with the same scenario and flags",
            path.display(),
            method.to_uppercase(),
            head.parameters
        )));
    }
    let file: CheckpointFile<C> = serde_json::from_slice(&bytes).map_err(|e| {
        Error::Input(format!(
            "{}: not a roadsight checkpoint: {e}",
            path.display()
        ))
    })?;
    Ok(file.checkpoint)
}

/// `roadsight optimize` with Kim et al.'s GA: places the scenario's searched sensors in turn
/// beside the fixed ones; writes `result.json`, `history.csv` and the report into `out`.
///
/// # Errors
/// Bad input (the scenario, a checkpoint of another run), or a file that cannot be written.
pub fn optimize(
    sc: &Scenario,
    out: &Path,
    searcher: &dyn PoseSolver,
    resume: &Resume,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    let started = Instant::now();
    let limit = ctx.limit_bytes;
    let (method, by) = (searcher.name(), searcher.label());
    let checkpoint = if resume.resume {
        Some(read_checkpoint(method, searcher.params(), out)?)
    } else {
        None
    };
    let (space, _load_ms) = load(sc, limit)?;
    let model = super::traffic::load(sc, &space)?;
    let eval = Evaluator::new(&space, sc.traversal, sc.metric).with_traffic(model.as_ref());
    super::create_dir(out)?;
    let (placed, joint) = match place(sc, eval, searcher, ctx, out, checkpoint, resume)? {
        Ok(placed) => placed,
        Err(so_far) => return Ok(stopped(sc, out, ctx.observer, so_far)),
    };
    let (joint, joint_history) = joint.unzip();
    let joint_history = joint_history.unwrap_or_default();
    // The `lo` fields keep the static LO (or surface) whatever the metric.
    let lo_eval = Evaluator::new(&space, sc.traversal, sc.metric.static_part());
    let sensors = sc.sequential_sensors(&space)?;
    let r = sequential::evaluate(lo_eval, &sensors, &placed);
    let beams: Vec<Beams> = placed
        .iter()
        .map(|s| Beams::new(&sc.sensors[s.index].model))
        .collect();
    let traffic = model.as_ref().map(|m| {
        let set: Vec<(&Beams, crate::sensor::Pose)> = beams
            .iter()
            .zip(&placed)
            .map(|(b, s)| (b, s.pose))
            .collect();
        super::traffic::summarize(sc.traversal, Some(sc), &space, m, &set)
    });
    let elapsed_s = started.elapsed().as_secs_f64();
    let evaluations: usize = placed
        .iter()
        .filter_map(|s| s.ga.as_ref())
        .map(|g| g.evaluations)
        .sum::<usize>()
        + joint.as_ref().map_or(0, |j| j.evaluations);
    let result = PoseRun {
        header: ResultHeader::new(sc, method),
        space: SpaceHeader::of(sc, &space),
        seed: searcher.seed(),
        parameters: searcher.params(),
        weighted_voxels: space.weighted_count(),
        sensors: placed
            .iter()
            .enumerate()
            .map(|(i, s)| sensor_out(s, &r, i, &space, searcher.continuous()))
            .collect(),
        lo: r.total,
        lo_percent: percent(r.total, &space),
        evaluations,
        sequential_lo: joint.as_ref().map(|j| j.sequential_lo),
        joint: joint.clone(),
        robustness: super::placement::robustness_lo(
            sc,
            lo_eval,
            placed.iter().map(|s| (s.index, s.label.clone(), s.pose)),
        ),
        traffic: traffic.clone(),
        elapsed_s,
    };
    crate::fsutil::write_file(&out.join("result.json"), to_json_file(&result)?.as_bytes())?;
    write_csv(
        &out.join("history.csv"),
        &history_rows(&placed, &joint_history),
    )?;
    // The run is complete: its checkpoint has served.
    let _ = std::fs::remove_file(out.join(CHECKPOINT));
    let name = metric_title(sc.metric);
    let t = placed_table(&placed, &r, by, name);
    let mut rep = ga_report(
        sc,
        &placed,
        &r,
        &beams,
        format!("optimize {} ({})", sc.path.display(), searcher.title()),
        vec![
            format!(
                "{name} {} of {} voxels ({:.2} %), {}",
                thousands(r.total),
                thousands(space.voxel_count()),
                percent(r.total, &space),
                super::text::counted(placed.len(), "sensor", "sensors")
            ),
            format!(
                "{}{}; {} poses {} in {:.1} s",
                searcher.describe(
                    &sensors
                        .searched
                        .iter()
                        .map(|s| s.at.sections.len())
                        .collect::<Vec<_>>()
                ),
                joint.as_ref().map_or(String::new(), |j| format!(
                    ", then joint: LO {} from the sequential {}",
                    thousands(j.lo),
                    thousands(j.sequential_lo)
                )),
                thousands(evaluations),
                searcher.counted(),
                elapsed_s
            ),
            format!(
                "map {}, voxel {} m, walk {}",
                sc.map_path.display(),
                space.voxel_m(),
                sc.traversal.name()
            ),
        ],
        name,
    );
    if !joint_history.is_empty() {
        rep.series.push((
            JOINT.to_string(),
            joint_history
                .iter()
                .map(|g| (g.best_lo as f64, g.mean_lo))
                .collect(),
        ));
    }
    let said = super::report::write_and_say(ctx, out, sc, &space, &rep)?;
    let summary = format!(
        "{}\nall together: {name} {} ({:.2} % of {} voxels){}; {} poses walked in {:.1} s (seed {})\n{}wrote {} and {}\n{said}",
        t.render(),
        thousands(r.total),
        percent(r.total, &space),
        thousands(space.voxel_count()),
        joint.as_ref().map_or(String::new(), |j| format!(
            "; the joint stage moved all searched sensors together from the sequential answer's {} ({:+.2} %)",
            thousands(j.sequential_lo),
            100.0 * (j.lo as f64 / j.sequential_lo.max(1) as f64 - 1.0)
        )),
        thousands(evaluations),
        elapsed_s,
        searcher.seed(),
        traffic.as_ref().map_or(String::new(), |t| format!(
            "optimised for {}; {}",
            sc.metric.name(),
            t.lines()
        )),
        out.join("result.json").display(),
        out.join("history.csv").display(),
    );
    done(&summary, Outcome::Pose(Box::new(result)))
}

/// The searched sensors' convergence, a row per generation (or CMA-ES generation), then the
/// joint stage's (`sensor` empty, label `joint`: all searched sensors together).
fn history_rows(placed: &[Placed], joint: &[Generation]) -> Vec<HistoryRow> {
    let row = |sensor: Option<usize>, label: &str, g: &Generation| HistoryRow {
        sensor,
        label: label.to_string(),
        generation: g.generation,
        best_lo: g.best_lo,
        mean_lo: round_to(g.mean_lo, 1),
        evaluations: g.evaluations,
    };
    placed
        .iter()
        .filter_map(|s| s.ga.as_ref().map(|ga| (s, ga)))
        .flat_map(|(s, ga)| {
            ga.history
                .iter()
                .map(move |g| row(Some(s.index), &s.label, g))
        })
        .chain(joint.iter().map(|g| row(None, JOINT, g)))
        .collect()
}

/// The joint stage's name in history.csv and the convergence plot.
const JOINT: &str = "joint";

/// The table of a sequential placement: each sensor, how it was placed (`by` the solver's
/// label, or fixed), its pose, its value (`name`) alone, its gain and its poses walked.
fn placed_table(placed: &[Placed], r: &Evaluation, by: &str, name: &str) -> Table {
    let mut t = super::text::placed_sensors_table(&[name, "gain", "evaluations"]);
    for (i, s) in placed.iter().enumerate() {
        let placed_by = if s.ga.is_some() { by } else { "fixed" };
        let mut row = vec![s.label.clone(), s.model.clone(), placed_by.into()];
        row.extend(pose_cells(&s.pose));
        row.extend([
            thousands(r.alone[i]),
            thousands(r.gain[i]),
            s.ga.as_ref()
                .map(|g| thousands(g.evaluations))
                .unwrap_or_default(),
        ]);
        t.row(row);
    }
    t
}

/// The GA-placed poses of a run as `(x, y, z, roll, pitch, yaw)` groups joined by `sep`.
fn placed_poses(placed: &[Placed], sep: &str) -> String {
    let poses: Vec<String> = placed
        .iter()
        .filter(|p| p.ga.is_some())
        .map(|p| {
            let q = p.pose;
            format!(
                "({:.3}, {:.3}, {:.3}, {:.2}, {:.2}, {:.2})",
                q.x, q.y, q.z, q.roll_deg, q.pitch_deg, q.yaw_deg
            )
        })
        .collect();
    poses.join(sep)
}

/// The report of a GA placement: its sensors (with their gains) and each GA's convergence.
pub fn ga_report<'a>(
    sc: &Scenario,
    placed: &[Placed],
    r: &Evaluation,
    beams: &'a [Beams],
    title: String,
    summary: Vec<String>,
    value_name: &'static str,
) -> super::report::Report<'a> {
    super::report::Report {
        title,
        summary,
        sensors: super::report::scored(
            sc,
            placed
                .iter()
                .map(|s| (s.label.as_str(), s.model.as_str(), s.pose)),
            &r.alone,
            &r.gain,
            beams,
        ),
        series: placed
            .iter()
            .filter_map(|s| {
                s.ga.as_ref().map(|g| {
                    (
                        s.label.clone(),
                        g.history
                            .iter()
                            .map(|h| (h.best_lo as f64, h.mean_lo))
                            .collect(),
                    )
                })
            })
            .collect(),
        value_name,
        axes: ["generation", value_name],
        extra_html: String::new(),
    }
}

/// One run of a sweep: its setting and seed, what it placed and their LO together, and the
/// lone lidar placed by the same GA (`--single`) with its LO.
struct SweepRun {
    crossover: f64,
    mutation: f64,
    seed: u64,
    placed: Vec<Placed>,
    evaluation: Evaluation,
    single: Option<(Placed, usize)>,
}

/// The grid of a sweep: every crossover x mutation x seed (`1..=seeds`), and `single`, a model
/// placed alone by each run's GA too (Kim et al.'s single VLS-128, like with like).
pub struct SweepGrid<'a> {
    /// Crossover probabilities.
    pub crossover: &'a [f64],
    /// Mutation probabilities.
    pub mutation: &'a [f64],
    /// Seeds per setting.
    pub seeds: u64,
    /// The model placed alone by the same GA over the first searched sensor's space.
    pub single: Option<&'a crate::sensor::SensorModel>,
}

impl SweepRun {
    /// The LO of its sensors together.
    fn lo(&self) -> usize {
        self.evaluation.total
    }
}

/// `roadsight sweep`: the GA over every crossover x mutation x seed (Kim et al.'s Tables 3 and
/// 4); writes `sweep.csv`, `sweep.md` and the best run's report into `out`. With
/// `grid.single`, each run also places that model alone by the same GA and budget.
///
/// # Errors
/// Bad input (a probability outside 0..1, no seed, the scenario), or a file that cannot be
/// written.
pub fn sweep(
    sc: &Scenario,
    out: &Path,
    base: &GaParams,
    grid: &SweepGrid<'_>,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    let SweepGrid {
        crossover,
        mutation,
        seeds,
        single,
    } = *grid;
    let limit = ctx.limit_bytes;
    for &v in crossover.iter().chain(mutation) {
        if !(0.0..=1.0).contains(&v) {
            return Err(Error::Input(format!(
                "--crossover and --mutation take probabilities from 0 to 1, got {v}"
            )));
        }
    }
    if seeds == 0 {
        return Err(Error::Input("--seeds must be at least 1".into()));
    }
    let started = Instant::now();
    let (space, _) = load(sc, limit)?;
    let users = super::traffic::load(sc, &space)?;
    let eval = Evaluator::new(&space, sc.traversal, sc.metric).with_traffic(users.as_ref());
    let runs: Vec<(f64, f64, u64)> = crossover
        .iter()
        .flat_map(|&c| {
            mutation
                .iter()
                .flat_map(move |&m| (1..=seeds).map(move |s| (c, m, s)))
        })
        .collect();
    let stage = Stage::new(ctx.observer, "sweep", Some(runs.len() as u64));
    let results: Vec<SweepRun> = runs
        .par_iter()
        .map(|&(c, m, s)| {
            let p = GaParams {
                crossover: c,
                mutation: m,
                seed: s,
                ..base.clone()
            };
            let sensors = sc.sequential_sensors(eval.space)?;
            let placed = sequential::place(&sensors, eval, &p, |_, _, _| {})?;
            let r = sequential::evaluate(eval, &sensors, &placed);
            let single = match single {
                Some(model) => {
                    let label = format!("1 x {}", model.name);
                    let one = sequential::place_alone(&sensors, model, &label, eval, &p)?;
                    // Placed beside none: its GA's LO is its LO alone.
                    let lo = one.ga.as_ref().map_or(0, |g| g.lo);
                    Some((one, lo))
                }
                None => None,
            };
            stage.inc("runs");
            Ok(SweepRun {
                crossover: c,
                mutation: m,
                seed: s,
                placed,
                evaluation: r,
                single,
            })
        })
        .collect::<Result<_>>()?;
    stage.finish();
    super::create_dir(out)?;
    let rows: Vec<SweepRow> = results
        .iter()
        .map(|r| SweepRow {
            crossover: r.crossover,
            mutation: r.mutation,
            seed: r.seed,
            lo: r.lo(),
            lo_percent: round_to(percent(r.lo(), &space), 4),
            evaluations: r
                .placed
                .iter()
                .filter_map(|p| p.ga.as_ref())
                .map(|g| g.evaluations)
                .sum(),
            placed_poses: placed_poses(&r.placed, ";"),
            single_lo: r.single.as_ref().map(|s| s.1),
            single_lo_percent: r.single.as_ref().map(|s| round_to(percent(s.1, &space), 4)),
            single_pose: r
                .single
                .as_ref()
                .map(|s| placed_poses(std::slice::from_ref(&s.0), ";")),
        })
        .collect();
    write_csv(&out.join("sweep.csv"), &rows)?;
    let (md, table) = sweep_tables(sc, &space, base, grid, &results);
    crate::fsutil::write_file(&out.join("sweep.md"), md.as_bytes())?;
    let best = results
        .iter()
        .max_by(|a, b| a.lo().cmp(&b.lo()).then(b.seed.cmp(&a.seed)))
        .ok_or_else(|| Error::Input("the sweep ran nothing".into()))?;
    let beams: Vec<Beams> = best
        .placed
        .iter()
        .map(|s| Beams::new(&sc.sensors[s.index].model))
        .collect();
    let mut rep = ga_report(
        sc,
        &best.placed,
        &best.evaluation,
        &beams,
        format!("sweep {}", sc.path.display()),
        vec![
            format!(
                "{} GA runs: {} settings x {seeds} seeds",
                results.len(),
                results.len() / seeds.max(1) as usize
            ),
            format!(
                "the best run below: crossover {}, mutation {}, seed {}: LO {} ({:.2} %)",
                best.crossover,
                best.mutation,
                best.seed,
                thousands(best.lo()),
                percent(best.lo(), &space)
            ),
        ],
        "LO",
    );
    rep.extra_html = super::report::markdown_tables(&md);
    let said = super::report::write_and_say(ctx, out, sc, &space, &rep)?;
    let summary = format!(
        "{}\n{} runs in {:.1} s; wrote {} and {}\n{said}",
        table.render(),
        results.len(),
        started.elapsed().as_secs_f64(),
        out.join("sweep.csv").display(),
        out.join("sweep.md").display()
    );
    done(&summary, Outcome::Sweep(rows))
}

/// A sweep's `sweep.md` (the paper's Table 3: per setting the mean and max LO over the seeds
/// and the best placement; Table 4: max LO by crossover and mutation) and its summary table.
fn sweep_tables(
    sc: &Scenario,
    space: &OccupancySpace,
    base: &GaParams,
    grid: &SweepGrid<'_>,
    results: &[SweepRun],
) -> (String, Table) {
    let (crossover, mutation, seeds) = (grid.crossover, grid.mutation, grid.seeds);
    // The lone lidar's columns (`--single`): its mean and max LO over the seeds.
    let single = grid.single.map(|m| format!("1 x {}", m.name));
    let (single_head, single_rule) = match &single {
        Some(name) => (
            format!(" {name} mean LO | {name} max LO |"),
            " ---: | ---: |".to_string(),
        ),
        None => (String::new(), String::new()),
    };
    // The paper's Table 3 layout: one row per setting, mean and max LO over the seeds and the
    // best placement; then Table 4: max LO by crossover (rows) and mutation (columns).
    let mut md = format!(
        "# GA sweep: {}\n\n{} seeds per setting, population {}, {} generations, metric {}, {} voxels\n\n\
         | crossover | mutation | mean LO | max LO | max %LO |{single_head} best placement (x, y, z, roll, pitch, yaw) |\n\
         | ---: | ---: | ---: | ---: | ---: |{single_rule} --- |\n",
        sc.path.display(),
        seeds,
        base.population,
        base.generations,
        sc.metric.name(),
        space.voxel_count()
    );
    let mut head = vec!["crossover", "mutation", "mean LO", "max LO", "max %LO"];
    let single_cols = single
        .as_ref()
        .map(|name| [format!("{name} mean"), format!("{name} max")]);
    if let Some(cols) = &single_cols {
        head.extend(cols.iter().map(String::as_str));
    }
    let mut table = Table::new(&head);
    let mut max_lo = vec![vec![0usize; mutation.len()]; crossover.len()];
    for (ci, &c) in crossover.iter().enumerate() {
        for (mi, &m) in mutation.iter().enumerate() {
            let set: Vec<&SweepRun> = results
                .iter()
                .filter(|r| r.crossover == c && r.mutation == m)
                .collect();
            let mean = set.iter().map(|r| r.lo() as f64).sum::<f64>() / set.len() as f64;
            let Some(best) = set.iter().max_by_key(|r| r.lo()) else {
                continue;
            };
            max_lo[ci][mi] = best.lo();
            let lone: Vec<usize> = set
                .iter()
                .filter_map(|r| r.single.as_ref().map(|s| s.1))
                .collect();
            let lone_stats = (!lone.is_empty()).then(|| {
                (
                    lone.iter().sum::<usize>() as f64 / lone.len() as f64,
                    lone.iter().copied().max().unwrap_or(0),
                )
            });
            let lone_md = lone_stats
                .map(|(mean, max)| format!(" {mean:.0} | {max} |"))
                .unwrap_or_default();
            let lone_cells =
                lone_stats.map(|(mean, max)| (thousands(mean as usize), thousands(max)));
            md += &format!(
                "| {c} | {m} | {mean:.0} | {} | {:.3} |{lone_md} {} |\n",
                best.lo(),
                percent(best.lo(), space),
                placed_poses(&best.placed, " ")
            );
            let mut row = vec![
                c.to_string(),
                m.to_string(),
                thousands(mean as usize),
                thousands(best.lo()),
                format!("{:.3}", percent(best.lo(), space)),
            ];
            if let Some((mean, max)) = lone_cells {
                row.extend([mean, max]);
            }
            table.row(row);
        }
    }
    md += "\nMax LO by crossover (rows) and mutation (columns):\n\n| crossover |";
    for m in mutation {
        md += &format!(" {m} |");
    }
    md += "\n| ---: |";
    for _ in mutation {
        md += " ---: |";
    }
    md += "\n";
    for (ci, c) in crossover.iter().enumerate() {
        md += &format!("| {c} |");
        for v in &max_lo[ci] {
            md += &format!(" {v} |");
        }
        md += "\n";
    }
    (md, table)
}

/// AutoSCOOP over a scenario's target and sensor areas with `model`.
pub fn run_autoscoop(
    sc: &Scenario,
    space: &crate::grid::OccupancySpace,
    p: &crate::optimize::es::EsParams,
    cell_m: f64,
    model: &crate::sensor::SensorModel,
    progress: impl FnMut(usize, f64),
) -> Result<crate::optimize::es::EsResult> {
    run_autoscoop_resumable(sc, space, p, cell_m, model, None, progress, |_| true)?
        .ok_or_else(|| Error::Input("the AutoSCOOP run stopped before its end".into()))
}

/// [`run_autoscoop`] that checkpoints before every epoch (`on_epoch`, which says whether to go
/// on) and continues from `resume`.
#[allow(clippy::too_many_arguments)]
fn run_autoscoop_resumable(
    sc: &Scenario,
    space: &crate::grid::OccupancySpace,
    p: &crate::optimize::es::EsParams,
    cell_m: f64,
    model: &crate::sensor::SensorModel,
    resume: Option<crate::optimize::es::EsCheckpoint>,
    progress: impl FnMut(usize, f64),
    on_epoch: impl FnMut(&crate::optimize::es::EsCheckpoint) -> bool,
) -> Result<Option<crate::optimize::es::EsResult>> {
    use crate::objective::Beams;
    use crate::objective::coverage::GroundGrid;
    use crate::optimize::es::Problem;
    let grid = GroundGrid::from_polygons(&sc.target_areas, cell_m)?;
    let beams = Beams::new(model);
    let ground = |x: f64, y: f64| space.ground_z(x, y);
    let problem = Problem {
        space,
        ground_z: &ground,
        grid: &grid,
        sensor_areas: &sc.sensor_areas,
        beams: &beams,
        mount_height_m: model.mount_height_m,
        pitch_range_deg: model.pitch_range_deg,
        chi_per_m2: model.detection_threshold_per_m2,
    };
    problem.run_resumable(p, resume, progress, on_epoch)
}

/// The placed sensors like AutoSCOOP's Table III: pose, fitness, covered area, epochs, mast.
pub fn table_iii(sensors: &[crate::optimize::es::EsSensor]) -> Table {
    let mut t = Table::new(&[
        "#",
        "x",
        "y",
        "pitch",
        "yaw",
        "fitness",
        "covered m2",
        "epochs",
        "mast",
    ]);
    for (i, s) in sensors.iter().enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            format!("{:.2}", s.pose.x),
            format!("{:.2}", s.pose.y),
            format!("{:.1}", s.pose.pitch_deg),
            format!("{:.1}", s.pose.yaw_deg),
            format!("{:.2}", s.fitness),
            format!("{:.0}", s.covered_m2),
            s.epochs.to_string(),
            (s.mast + 1).to_string(),
        ]);
    }
    t
}

/// `roadsight optimize` for `[objective] kind = "ground_coverage"`, `method = "es"`: AutoSCOOP;
/// writes `result.json` and the report into `out`.
///
/// # Errors
/// Bad input (the scenario, a checkpoint of another run), or a file that cannot be written.
pub fn optimize_es(
    sc: &Scenario,
    out: &Path,
    seed: Option<u64>,
    resume: &Resume,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    let started = Instant::now();
    let mut p = sc.plan.es.clone();
    if let Some(s) = seed {
        p.seed = s;
    }
    let cell_m = sc.plan.cell_m;
    let model = es_model(sc)?;
    let parameters = EsCheckpointParams {
        es: p.clone(),
        cell_m,
        model: model.name.clone(),
    };
    let parameters = serde_json::to_value(&parameters).unwrap_or_default();
    let checkpoint = if resume.resume {
        Some(read_checkpoint("es", parameters.clone(), out)?)
    } else {
        None
    };
    let (space, _) = load(sc, ctx.limit_bytes)?;
    super::create_dir(out)?;
    // What the sensor areas can reach at all: the union of the [optimize] lattice's candidates.
    let reach = super::placement::ground_reach(sc, &space, ctx.observer)?;
    if reach.fraction() < p.goal {
        ctx.observer.note(&format!(
            "roadsight: note: the goal {:.1} % is out of reach: all {} candidate poses of the [optimize] lattice over the sensor areas together cover {:.2} % of the target; the ES runs until a new sensor adds nothing (lower [objective] goal, or widen the sensor areas)",
            100.0 * p.goal,
            thousands(reach.candidates),
            100.0 * reach.fraction()
        ));
    }
    let saver = Saver::new(out, "es", sc, parameters, resume, ctx.observer);
    let r = match es_saved(sc, &space, &p, &model, checkpoint, saver, ctx)? {
        Ok(r) => r,
        Err(so_far) => return Ok(stopped(sc, out, ctx.observer, so_far)),
    };
    let elapsed_s = started.elapsed().as_secs_f64();
    let result = EsRun {
        header: ResultHeader::new(sc, "es"),
        model: model.name.clone(),
        parameters: p.clone(),
        cell_m,
        target_cells: r.target_cells,
        coverage: r.coverage,
        goal_reachable: reach.fraction() >= p.goal,
        reachable_coverage: reach.fraction().max(r.coverage),
        reachable_candidates: reach.candidates,
        stalled: r.stalled,
        sensors: r
            .sensors
            .iter()
            .map(|s| EsSensorOut {
                pose: s.pose,
                fitness: s.fitness,
                covered_m2: s.covered_m2,
                epochs: s.epochs,
                mast: s.mast,
                coverage_after: s.coverage_after,
                relative_coverage: s.relative_coverage,
                fov_outline: s.fov_outline.clone(),
                fov_m2: s.fov_m2,
                fov_centroid: s.fov_centroid,
                chi_median: s.chi_median,
                chi_at_cap: s.chi_at_cap,
            })
            .collect(),
        relative_coverage: r.relative_coverage,
        flat_fov_m2: r.flat_fov_m2,
        flat_fov_pitch_deg: r.flat_fov_pitch_deg,
        relative_coverage_per_pose: r.relative_coverage_per_pose,
        warnings: r.warnings.clone(),
        masts: r.masts.clone(),
        cluster_ratio: r.cluster_ratio,
        overlap_factor: r.overlap_factor,
        overlap_of_covered: r.overlap_of_covered,
        epochs: r.sensors.iter().map(|s| s.epochs).collect(),
        epochs_per_sensor: r.epochs_per_sensor,
        robustness: super::placement::robustness_ground(
            sc, &space, &model, &p, cell_m, &r.sensors,
        )?,
        elapsed_s,
        seed: p.seed,
    };
    crate::fsutil::write_file(&out.join("result.json"), to_json_file(&result)?.as_bytes())?;
    let history: Vec<EsHistoryRow> = r
        .sensors
        .iter()
        .enumerate()
        .map(|(i, s)| EsHistoryRow {
            sensor: i + 1,
            coverage_after: round_to(s.coverage_after, 6),
            fitness: s.fitness,
            covered_m2: round_to(s.covered_m2, 2),
            epochs: s.epochs,
            mast: s.mast,
        })
        .collect();
    write_csv(&out.join("history.csv"), &history)?;
    // The run is complete: its checkpoint has served.
    let _ = std::fs::remove_file(out.join(CHECKPOINT));
    let beams = Beams::new(&model);
    let rep = es_report(sc, &r, &model, &p, &beams, elapsed_s);
    let said = super::report::write_and_say(ctx, out, sc, &space, &rep)?;
    let summary = format!(
        "{}\n{} x {}: {:.2} % of {} target cells covered (goal {:.0} %), {} masts (cluster ratio {:.2}), \
         overlap factor {:.2} (of the covered area {:.2}), relative sensor coverage {:.2}, {:.1} epochs per sensor, {:.1} s\n{}wrote {} and history.csv\n{said}",
        table_iii(&r.sensors).render(),
        r.sensors.len(),
        model.name,
        100.0 * r.coverage,
        r.target_cells,
        100.0 * p.goal,
        r.masts.len(),
        r.cluster_ratio,
        r.overlap_factor,
        r.overlap_of_covered,
        r.relative_coverage,
        r.epochs_per_sensor,
        elapsed_s,
        es_short_of_goal(&result, &r, &p),
        out.join("result.json").display()
    );
    done(&summary, Outcome::Es(Box::new(result)))
}

/// The model the ES adds (the first sensor without a pose, else the first), refused without
/// target and sensor areas.
/// What an ES checkpoint was made with: the ES's parameters, the target grid's cell and the
/// sensor model; a resumed run must match them.
#[derive(serde::Serialize)]
struct EsCheckpointParams {
    es: crate::optimize::es::EsParams,
    cell_m: f64,
    model: String,
}

fn es_model(sc: &Scenario) -> Result<crate::sensor::SensorModel> {
    let model = sc
        .sensors
        .iter()
        .find(|s| s.pose.is_none())
        .or(sc.sensors.first())
        .map(|s| s.model.clone())
        .ok_or_else(|| {
            Error::Input("give the model to add as [[sensors]] model = \"autoscoop-camera\"".into())
        })?;
    if sc.target_areas.is_empty() || sc.sensor_areas.is_empty() {
        return Err(Error::Input(format!(
            "{}: a ground_coverage objective needs [[target_areas]] and [[sensor_areas]] polygons",
            sc.path.display()
        )));
    }
    Ok(model)
}

/// The ES run to its end, from `checkpoint` when given, its progress reported and a checkpoint
/// saved before every epoch; `Err`: stopped (`stop_after`, Ctrl-C), with the sensors placed so
/// far.
fn es_saved(
    sc: &Scenario,
    space: &OccupancySpace,
    p: &crate::optimize::es::EsParams,
    model: &crate::sensor::SensorModel,
    checkpoint: Option<crate::optimize::es::EsCheckpoint>,
    mut saver: Saver<'_>,
    ctx: &Ctx<'_>,
) -> Result<std::result::Result<crate::optimize::es::EsResult, SoFar>> {
    let stage = Stage::new(ctx.observer, "es", None);
    let goal = p.goal;
    let mut placed_so_far: Vec<crate::optimize::es::EsSensor> = Vec::new();
    let outcome = run_autoscoop_resumable(
        sc,
        space,
        p,
        sc.plan.cell_m,
        model,
        checkpoint,
        |n, c| {
            stage.step(
                n as u64,
                Some(c),
                None,
                &format!(
                    "{}, {:.1} % of the target covered (goal {:.0} %)",
                    super::text::counted(n, "sensor", "sensors"),
                    100.0 * c,
                    100.0 * goal
                ),
            );
        },
        |c| {
            stage.step(
                c.placed().len() as u64,
                None,
                None,
                &format!(
                    "{} placed, epoch {} of the next",
                    super::text::counted(c.placed().len(), "sensor", "sensors"),
                    c.epochs() + 1
                ),
            );
            if placed_so_far.len() != c.placed().len() {
                placed_so_far = c.placed().to_vec();
            }
            saver.save(c)
        },
    )?;
    stage.done(0);
    saver.finish()?;
    Ok(outcome.ok_or_else(|| SoFar {
        method: "es".into(),
        value: placed_so_far.last().map_or(0.0, |s| s.coverage_after),
        sensors: placed_so_far
            .iter()
            .enumerate()
            .map(|(i, s)| SoFarSensor {
                label: format!("sensor {}", i + 1),
                model: model.name.clone(),
                pose: s.pose,
                fixed: false,
                in_progress: false,
            })
            .collect(),
    }))
}

/// The report of an ES run: its sensors with what each added, and the coverage curve.
fn es_report<'a>(
    sc: &Scenario,
    r: &crate::optimize::es::EsResult,
    model: &crate::sensor::SensorModel,
    p: &crate::optimize::es::EsParams,
    beams: &'a Beams,
    elapsed_s: f64,
) -> super::report::Report<'a> {
    let cell_area = sc.plan.cell_m * sc.plan.cell_m;
    super::report::Report {
        title: format!(
            "optimize {} (AutoSCOOP's evolution strategy)",
            sc.path.display()
        ),
        summary: vec![
            format!(
                "{} x {}: {:.2} % of {} target cells covered (goal {:.0} %), {} masts",
                r.sensors.len(),
                model.name,
                100.0 * r.coverage,
                r.target_cells,
                100.0 * p.goal,
                r.masts.len()
            ),
            format!(
                "ES: mu {}, lambda {}, at most {} epochs per sensor, seed {}; {:.1} s",
                p.mu, p.lambda, p.max_epochs, p.seed, elapsed_s
            ),
        ],
        sensors: r
            .sensors
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let before = if i == 0 {
                    0.0
                } else {
                    r.sensors[i - 1].coverage_after
                };
                let added = (s.coverage_after - before) * r.target_cells as f64 * cell_area;
                (
                    super::report::sensor_out(
                        sc,
                        &format!("sensor {}", i + 1),
                        &model.name,
                        s.pose,
                        s.covered_m2,
                        added,
                        Some(s.mast),
                    ),
                    beams,
                )
            })
            .collect(),
        series: vec![(
            "target covered, %".into(),
            // From none added (nothing covered) to every sensor.
            std::iter::once((0.0, 0.0))
                .chain(
                    r.sensors
                        .iter()
                        .map(|s| (100.0 * s.coverage_after, 100.0 * s.coverage_after)),
                )
                .collect(),
        )],
        value_name: "covered m2",
        axes: ["sensors added", "target covered, %"],
        extra_html: String::new(),
    }
}

/// What an ES run that fell short of its goal says of it (nothing when it reached the goal).
fn es_short_of_goal(
    result: &EsRun,
    r: &crate::optimize::es::EsResult,
    p: &crate::optimize::es::EsParams,
) -> String {
    if r.coverage >= p.goal {
        String::new()
    } else if result.goal_reachable {
        format!(
            "the goal {:.1} % was not reached, though the sensor areas reach {:.2} %: {}\n",
            100.0 * p.goal,
            100.0 * result.reachable_coverage,
            if r.stalled {
                "the best new sensor added no target cell, so the run stopped; try another seed, more epochs, or method greedy"
            } else {
                "max_sensors was placed; raise [objective] max_sensors"
            }
        )
    } else {
        format!(
            "the goal {:.1} % is unreachable: the sensor areas reach at most {:.2} % of the target (the union of {} candidate poses); the run reached {:.2} %{}\n",
            100.0 * p.goal,
            100.0 * result.reachable_coverage,
            thousands(result.reachable_candidates),
            100.0 * r.coverage,
            if r.stalled {
                " and stopped when the best new sensor added no target cell"
            } else {
                ""
            }
        )
    }
}
