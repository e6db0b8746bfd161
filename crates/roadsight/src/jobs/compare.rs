//! `roadsight compare`: every method on one scenario over seeds, in one table (LO: the GA,
//! CMA-ES, greedy, exact and auto; ground coverage: AutoSCOOP's ES, greedy and exact cover),
//! journalled so that an interrupted compare resumes.

use std::path::Path;
use std::time::Instant;

use crate::grid::OccupancySpace;
use crate::objective::{Beams, Evaluator, Metric};
use crate::optimize::es::EsParams;
use crate::placement::Method;
use crate::placement::params::{Fitted, PlacementParams};
use crate::scenario::Scenario;
use crate::sensor::Pose;
use crate::{Error, Result};

use super::evaluate::{load, percent};
use super::journal::Journal;
use super::outputs::{CompareCoverRow, CompareLoRow, CompareRun, Outcome, round_to, write_csv};
use super::text::{Table, thousands};
use super::{Ctx, Output, Stage, done};

use super::placement::*;

/// `roadsight compare` for a ground-coverage scenario: AutoSCOOP's evolution strategy, greedy
/// cover and the exact minimum cover over seeds, in one table. `--population` and
/// `--generations` set the ES's mu and its epochs per sensor.
fn compare_ground(
    sc: &Scenario,
    space: &OccupancySpace,
    out: &Path,
    opts: &CompareOpts,
    (run_es, methods): (bool, Vec<Method>),
    mut journal: Journal,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    let (seeds, ga_seeds) = (opts.seeds, opts.ga_seeds());
    let es = opts.es(sc)?;
    let model = sc
        .sensors
        .iter()
        .find(|s| s.pose.is_none())
        .map(|s| s.model.clone())
        .ok_or_else(|| {
            Error::Input("give the model to add as [[sensors]] model = \"...\"".into())
        })?;
    let mut rows: Vec<(String, Vec<CoverRun>)> = Vec::new();
    let pb = Stage::new(
        ctx.observer,
        "compare",
        Some(if run_es { ga_seeds } else { 0 } + methods.len() as u64 * seeds),
    );
    if run_es {
        let runs = seeded(&mut journal, "es", ga_seeds, Some(&pb), |s| {
            let started = Instant::now();
            let p = EsParams {
                seed: s,
                ..es.clone()
            };
            let r =
                super::optimize::run_autoscoop(sc, space, &p, sc.plan.cell_m, &model, |_, _| {})?;
            let run = CoverRun {
                sensors: r.sensors.len(),
                coverage: r.coverage,
                masts: r.masts.len(),
                cast: r.sensors.iter().map(|x| p.walked(x.epochs)).sum(),
                seconds: started.elapsed().as_secs_f64(),
                bound: None,
            };
            Ok((run, ()))
        })?;
        let runs = runs.into_iter().map(|(_, r, _)| r).collect();
        rows.push((format!("ES mu={} lambda={}", es.mu, es.lambda), runs));
    }
    let params = |s: u64| PlacementParams {
        seed: s,
        memory_limit_bytes: ctx.limit_bytes,
        ..sc.plan.placement.clone()
    };
    // The fewest sensors (then the most coverage) of a run.
    let mut best: Option<Best<CoverRun, GroundPlan>> = None;
    for &method in &methods {
        let runs = seeded(&mut journal, method_name(method), seeds, Some(&pb), |s| {
            let g = ground_plan(sc, space, method, &params(s), &super::Silent)?;
            let run = CoverRun {
                sensors: g.chosen.len(),
                coverage: g.plan.value as f64 / g.target.max(1) as f64,
                masts: g.masts.len(),
                cast: g.candidates,
                seconds: g.seconds,
                bound: Some(CoverBound {
                    lower: g.plan.bound,
                    proven: g.plan.optimal,
                }),
            };
            Ok((run, g))
        })?;
        let mut kept = Vec::new();
        for (seed, run, placed) in runs {
            let better = best.as_ref().is_none_or(|b| {
                run.sensors < b.run.sensors
                    || (run.sensors == b.run.sensors && run.coverage > b.run.coverage)
            });
            if better {
                best = Some(Best {
                    run,
                    method,
                    seed,
                    placed,
                });
            }
            kept.push(run);
        }
        rows.push((method_name(method).to_string(), kept));
    }
    pb.finish();
    // A comparison resumed after it finished has its report already: not run again.
    let reported = journal.report_is_current(&out.join("report.html"));
    let best = best_placement(best, reported, |method, s| {
        ground_plan(sc, space, method, &params(s), &super::Silent)
    })?;
    let (t, md, csv) = cover_tables(&rows);
    let note = format!(
        "ES: mu {}, lambda {}, at most {} epochs per sensor, goal {:.0} %, seeds 1..={ga_seeds}; greedy and exact: the [optimize] lattice over the sensor areas shifted by each seed, every candidate cast once, within [optimize] time_limit_s. Proven minimal: runs whose count equals the lower bound over their own candidates (see compare.csv for the bounds).\n",
        es.mu,
        es.lambda,
        es.max_epochs,
        100.0 * es.goal
    );
    let beams: Vec<Beams> = match &best {
        Some((g, _, _)) => g
            .models
            .iter()
            .map(|m| super::report::beams_of(sc, m))
            .collect::<Result<_>>()?,
        None => Vec::new(),
    };
    let rep = best.as_ref().map(|(g, how, seed)| {
        ground_report(
            sc,
            &g.chosen,
            &g.models,
            &g.per,
            &g.mast_of,
            g.cell_m,
            &beams,
            format!("compare {}", sc.path.display()),
            vec![format!(
                "the fewest sensors of greedy and exact below: {}, seed {seed}, {} sensors on {} masts",
                method_name(*how),
                g.chosen.len(),
                g.masts.len()
            )],
        )
    });
    let written = Written {
        sc,
        space,
        out,
        ctx,
        reported,
    };
    let summary = written.finish(&mut journal, &t, &md, &note, &csv, rep)?;
    done(&summary, Outcome::Compare(CompareRun::Cover(csv)))
}

/// Compare's table of ground-cover runs: the rows on screen, as Markdown, and as CSV rows.
fn cover_tables(rows: &[(String, Vec<CoverRun>)]) -> (Table, String, Vec<CompareCoverRow>) {
    let heads = [
        "method",
        "runs",
        "fewest sensors",
        "mean sensors",
        "most sensors",
        "lowest coverage %",
        "mean masts",
        "poses cast",
        "time s",
        "proven minimal",
    ];
    let mut t = Table::new(&heads);
    let mut md = format!(
        "| {} |\n|{}\n",
        heads.join(" | "),
        " --- |".repeat(heads.len())
    );
    let mut csv: Vec<CompareCoverRow> = Vec::new();
    for (name, runs) in rows {
        let n = runs.len() as f64;
        let fewest = runs.iter().map(|r| r.sensors).min().unwrap_or(0);
        let most = runs.iter().map(|r| r.sensors).max().unwrap_or(0);
        let mean = runs.iter().map(|r| r.sensors as f64).sum::<f64>() / n;
        let low = runs
            .iter()
            .map(|r| r.coverage)
            .fold(f64::INFINITY, f64::min);
        let masts = runs.iter().map(|r| r.masts as f64).sum::<f64>() / n;
        let cast = runs.iter().map(|r| r.cast as f64).sum::<f64>() / n;
        let secs = runs.iter().map(|r| r.seconds).sum::<f64>() / n;
        let proven = runs
            .iter()
            .filter(|r| r.bound.is_some_and(|b| b.proven))
            .count();
        let cells = vec![
            name.clone(),
            runs.len().to_string(),
            fewest.to_string(),
            format!("{mean:.1}"),
            most.to_string(),
            format!("{:.2}", 100.0 * low),
            format!("{masts:.1}"),
            thousands(cast.round() as usize),
            format!("{secs:.1}"),
            if runs.iter().any(|r| r.bound.is_some()) {
                format!("{proven} of {}", runs.len())
            } else {
                "-".into()
            },
        ];
        md += &format!("| {} |\n", cells.join(" | "));
        t.row(cells);
        csv.extend(runs.iter().enumerate().map(|(k, r)| CompareCoverRow {
            method: name.clone(),
            seed: k as u64 + 1,
            sensors: r.sensors,
            coverage: round_to(r.coverage, 6),
            masts: r.masts,
            poses_cast: r.cast,
            seconds: round_to(r.seconds, 3),
            lower_bound: r.bound.map(|b| b.lower),
            proven_minimal: r.bound.map(|b| b.proven),
        }));
    }
    (t, md, csv)
}

/// The best run of a comparison so far: its record, method and seed, and what it placed unless
/// an earlier, interrupted comparison recorded it.
struct Best<R, P> {
    run: R,
    method: Method,
    seed: u64,
    placed: Option<P>,
}

/// The best run's placement for the report, with its method and seed: run again when the
/// journal held the run (seeded: the same placement), none when the report of a finished
/// comparison is current.
fn best_placement<R, P>(
    best: Option<Best<R, P>>,
    reported: bool,
    rerun: impl FnOnce(Method, u64) -> Result<P>,
) -> Result<Option<(P, Method, u64)>> {
    Ok(match best {
        None => None,
        Some(Best { placed: None, .. }) if reported => None,
        Some(Best {
            method,
            seed,
            placed: Some(p),
            ..
        }) => Some((p, method, seed)),
        Some(Best { method, seed, .. }) => Some((rerun(method, seed)?, method, seed)),
    })
}

/// The runs of `name` over seeds 1..=`seeds`, in order: each from the journal when it holds
/// `"{name} seed {s}"` (then with nothing placed), else run by `run` and recorded.
fn seeded<R, P>(
    journal: &mut Journal,
    name: &str,
    seeds: u64,
    pb: Option<&Stage<'_>>,
    mut run: impl FnMut(u64) -> Result<(R, P)>,
) -> Result<Vec<(u64, R, Option<P>)>>
where
    R: serde::Serialize + serde::de::DeserializeOwned,
{
    let mut runs = Vec::new();
    for s in 1..=seeds {
        let key = format!("{name} seed {s}");
        let (r, placed) = match journal.get::<R>(&key) {
            Some(r) => (r, None),
            None => {
                let (r, placed) = run(s)?;
                journal.put(&key, &r)?;
                (r, Some(placed))
            }
        };
        if let Some(pb) = pb {
            pb.inc("");
        }
        runs.push((s, r, placed));
    }
    Ok(runs)
}

/// Where a comparison writes, and whether its report is already current.
struct Written<'a> {
    sc: &'a Scenario,
    space: &'a OccupancySpace,
    out: &'a Path,
    ctx: &'a Ctx<'a>,
    reported: bool,
}

impl Written<'_> {
    /// Writes compare.csv, compare.md (the table `md` and the `note`) and the best run's report
    /// `rep` with the tables in it (a finished comparison keeps its own), and returns the
    /// summary to print.
    fn finish<C: serde::Serialize>(
        &self,
        journal: &mut Journal,
        t: &Table,
        md: &str,
        note: &str,
        csv: &[C],
        rep: Option<super::report::Report<'_>>,
    ) -> Result<String> {
        let out = self.out;
        write_csv(&out.join("compare.csv"), csv)?;
        crate::fsutil::write_file(&out.join("compare.md"), format!("{md}\n{note}").as_bytes())?;
        let mut said = String::new();
        if let Some(mut rep) = rep {
            rep.extra_html = super::report::markdown_tables(&format!("{md}\n{note}"));
            said = super::report::write_and_say(self.ctx, out, self.sc, self.space, &rep)?;
            journal.reported(&out.join("report.html"))?;
        } else if self.reported {
            said = finished_report(out);
        }
        Ok(format!(
            "{}\n{note}wrote {} and {}\n{said}",
            t.render(),
            out.join("compare.md").display(),
            out.join("compare.csv").display()
        ))
    }
}

/// What `roadsight compare` runs: the CLI's flags and Python's keywords, with their defaults
/// (`CompareOpts::default()`), readable from a table of those names (unknown keys refused).
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CompareOpts {
    /// Overrides the GA's population (the ES's mu).
    pub population: Option<usize>,
    /// Overrides the GA's generations (the ES's epochs per sensor).
    pub generations: Option<usize>,
    /// Seeds of greedy and exact ([`CompareOpts::SEEDS`]).
    pub seeds: u64,
    /// Seeds per GA setting, or of the ES, when they differ from `seeds`.
    pub ga_seeds: Option<u64>,
    /// The methods to run (`--methods`); none named: all.
    pub methods: Vec<String>,
    /// Poses greedy and exact may walk per run, instead of the GA's mean (`--budget`).
    pub budget: Option<usize>,
    /// Take the runs an interrupted comparison recorded in the output folder.
    pub resume: bool,
}

impl Default for CompareOpts {
    fn default() -> CompareOpts {
        CompareOpts {
            population: None,
            generations: None,
            seeds: CompareOpts::SEEDS,
            ga_seeds: None,
            methods: Vec::new(),
            budget: None,
            resume: false,
        }
    }
}

impl CompareOpts {
    /// Seeds per method and setting when none are given.
    pub const SEEDS: u64 = 3;

    /// The seeds per GA setting, or of the ES: `ga_seeds`, else `seeds`.
    pub fn ga_seeds(&self) -> u64 {
        self.ga_seeds.unwrap_or(self.seeds)
    }

    /// Checks the options.
    ///
    /// # Errors
    /// [`Error::Input`] for no seeds.
    pub fn validate(&self) -> Result<()> {
        if self.seeds == 0 || self.ga_seeds() == 0 {
            return Err(Error::Input(
                "--seeds and --ga-seeds must be at least 1".into(),
            ));
        }
        Ok(())
    }
}

/// The flags of a comparison that change its runs' results, as its journal records them.
#[derive(serde::Serialize)]
struct JournalFlags {
    population: Option<usize>,
    generations: Option<usize>,
    seeds: u64,
    ga_seeds: u64,
    methods: Vec<String>,
    budget: Option<usize>,
}

impl CompareOpts {
    /// The journal of this comparison's finished runs (see [`Journal`]): what the flags that
    /// change a run's result are, checked when it resumes.
    fn journal(&self, sc: &Scenario, out: &Path, ctx: &Ctx<'_>) -> Result<Journal> {
        let flags = JournalFlags {
            population: self.population,
            generations: self.generations,
            seeds: self.seeds,
            ga_seeds: self.ga_seeds(),
            methods: self.methods.clone(),
            budget: self.budget,
        };
        let flags = serde_json::to_value(&flags).unwrap_or_default();
        let journal = Journal::open(out, &sc.path, flags, self.resume)?;
        if self.resume {
            ctx.observer.note(&format!(
                "roadsight: resuming the comparison in {}: {} runs already done",
                out.display(),
                journal.len()
            ));
        }
        Ok(journal)
    }

    /// Whether the search method (`ga` or `es`, named `search`) runs, and which of greedy,
    /// exact and auto do, in that order.
    fn pick(&self, search: &str) -> Result<(bool, Vec<Method>)> {
        if self.methods.is_empty() {
            return Ok((true, vec![Method::Greedy, Method::Exact, Method::Auto]));
        }
        let lo = search == "ga";
        let names = if lo {
            format!(
                "{}, joint, greedy, exact or auto",
                crate::optimize::registry::names().join(", ")
            )
        } else {
            "es, greedy, exact or auto".to_string()
        };
        let mut run_search = false;
        let mut picked = Vec::new();
        for m in &self.methods {
            match m.trim() {
                s if s == search => run_search = true,
                "greedy" => picked.push(Method::Greedy),
                "exact" => picked.push(Method::Exact),
                "auto" => picked.push(Method::Auto),
                "cmaes" | "joint" if lo => {}
                n if lo && crate::optimize::registry::find(n).is_some() => {}
                other => {
                    return Err(Error::Input(format!(
                        "--methods: `{other}` is not a method of this comparison; use {names}, separated by commas"
                    )));
                }
            }
        }
        let other_solvers = crate::optimize::registry::SOLVERS
            .iter()
            .any(|e| !matches!(e.name, "ga" | "cmaes") && self.runs(e.name));
        if !run_search
            && picked.is_empty()
            && self.pose_searches() == (false, false)
            && !(lo && other_solvers)
        {
            return Err(Error::Input(format!(
                "--methods: name at least one of {names}"
            )));
        }
        let methods = [Method::Greedy, Method::Exact, Method::Auto]
            .into_iter()
            .filter(|m| picked.contains(m))
            .collect();
        Ok((run_search, methods))
    }
}

impl CompareOpts {
    /// The ES of a ground comparison: the scenario's, `--population` its mu (lambda at most
    /// mu) and `--generations` its epochs per sensor.
    fn es(&self, sc: &Scenario) -> Result<EsParams> {
        let mut es = sc.plan.es.clone();
        if let Some(mu) = self.population {
            if mu == 0 {
                return Err(Error::Input("--population must be at least 1".into()));
            }
            es.mu = mu;
            es.lambda = es.lambda.min(mu);
        }
        if let Some(e) = self.generations {
            if e == 0 {
                return Err(Error::Input("--generations must be at least 1".into()));
            }
            es.max_epochs = e;
        }
        Ok(es)
    }

    /// Whether CMA-ES (sequential) and CMA-ES with the joint stage run: both when `--methods`
    /// names none.
    fn pose_searches(&self) -> (bool, bool) {
        if self.methods.is_empty() {
            return (true, true);
        }
        (self.runs("cmaes"), self.runs("joint"))
    }

    /// Whether the method `name` runs: every method when `--methods` names none.
    fn runs(&self, name: &str) -> bool {
        self.methods.is_empty() || self.methods.iter().any(|m| m.trim() == name)
    }
}

/// The comparison's GA: the scenario's (`base`), its 2-opt's walks counted in the run's
/// nominal budget and capped there (population x generations), and a budget smaller than one
/// round of the exhaustive 2-opt (its neighbourhood, 568 poses for the default sections) given
/// the sampled one (`two_opt_samples` neighbours a generation), so that a small run
/// (`--population 10 --generations 3`) stays small. Also the table note's words for its 2-opt.
fn compare_ga(
    sc: &Scenario,
    eval: Evaluator<'_>,
    base: &crate::optimize::ga::GaParams,
) -> Result<(crate::optimize::ga::GaParams, String)> {
    use crate::optimize::ga::{GaParams, TwoOpt, operators::two_opt_all};
    let nominal = base.population * base.generations;
    let round = sc
        .sequential_sensors(eval.space)?
        .searched
        .iter()
        .map(|s| two_opt_all(0, &s.at).len())
        .max()
        .unwrap_or(0);
    let (two_opt, words) = match base.two_opt {
        TwoOpt::Exhaustive if nominal < round => (
            TwoOpt::Sampled,
            format!(
                "2-opt sampled ({} neighbours a generation): population x generations is below one round of the exhaustive 2-opt",
                base.two_opt_samples
            ),
        ),
        TwoOpt::Exhaustive => (
            TwoOpt::Exhaustive,
            "2-opt the paper's exhaustive descent, its walks counted in the run's population x generations and stopped there".to_string(),
        ),
        t => (t, format!("2-opt {t:?} (the scenario's)").to_lowercase()),
    };
    let ga = GaParams {
        two_opt,
        max_walks: Some(nominal),
        ..base.clone()
    };
    Ok((ga, words))
}

/// What a comparison of LO will cost, said before it starts: its runs and walked poses (each GA
/// run at most its nominal budget, population x generations per searched sensor, with its
/// 2-opt capped there; the other methods the budget they get, the GA's nominal without
/// `--budget`), and their time at the pace of `2 x threads` poses of the first searched
/// sensor walked here now (a pose of the screen or a repeated one costs less: an upper mark).
fn estimate(
    sc: &Scenario,
    eval: Evaluator<'_>,
    opts: &CompareOpts,
    ga: &crate::optimize::ga::GaParams,
    (run_ga, placements): (bool, usize),
    searched: usize,
) -> Result<String> {
    use rand::{RngExt, SeedableRng};
    use rayon::prelude::*;
    let nominal = ga.population * ga.generations * searched;
    let ga_runs = if run_ga {
        16 * opts.ga_seeds() as usize
    } else {
        0
    };
    let solvers = crate::optimize::registry::SOLVERS
        .iter()
        .filter(|e| e.name != "ga" && opts.runs(e.name))
        .count()
        + usize::from(opts.pose_searches().1);
    let others = (placements + solvers) * opts.seeds as usize;
    let poses = ga_runs * nominal + others * opts.budget.unwrap_or(nominal);
    let sensors = sc.sequential_sensors(eval.space)?;
    let Some(first) = sensors.searched.first() else {
        return Ok(String::new());
    };
    let beams = Beams::new(first.model);
    let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
    let sample: Vec<Pose> = (0..10_000)
        .map(|_| first.at.decode(rng.random::<u64>() & first.at.mask()))
        .filter(|p| first.at.feasible(p) && eval.space.contains(p.position()))
        .take(2 * rayon::current_num_threads())
        .collect();
    if sample.is_empty() {
        return Ok(String::new());
    }
    let started = Instant::now();
    sample.par_iter().for_each(|p| {
        let _ = eval.cover(&beams, p);
    });
    let per_pose = started.elapsed().as_secs_f64() / sample.len() as f64;
    let minutes = poses as f64 * per_pose / 60.0;
    Ok(format!(
        "compare: {} GA runs and {others} of the other methods, about {} walked poses; at {:.1} ms a pose here ({} timed on {} threads), {}",
        ga_runs,
        thousands(poses),
        1000.0 * per_pose,
        sample.len(),
        rayon::current_num_threads(),
        if minutes < 1.0 {
            "under a minute".to_string()
        } else if minutes < 120.0 {
            format!("about {minutes:.0} minutes")
        } else {
            format!(
                "about {:.1} hours (smaller: --population, --generations, --ga-seeds, --methods)",
                minutes / 60.0
            )
        }
    ))
}

/// How the lattice of greedy and exact was sized, for the compare note: per seed, its size as
/// the scenario gives it (`None`: above max_candidates) and as run.
fn lattice_note(sizes: &[Fitted]) -> String {
    let range = |v: &[usize]| {
        let (lo, hi) = (
            v.iter().copied().min().unwrap_or(0),
            v.iter().copied().max().unwrap_or(0),
        );
        if lo == hi {
            thousands(lo)
        } else {
            format!("{} to {}", thousands(lo), thousands(hi))
        }
    };
    let run: Vec<usize> = sizes.iter().map(|s| s.run).collect();
    if sizes.iter().all(|s| s.given == Some(s.run)) {
        return format!(", {} candidates", range(&run));
    }
    let given: Vec<usize> = sizes.iter().filter_map(|s| s.given).collect();
    let from = if given.len() == sizes.len() {
        range(&given)
    } else {
        "above max_candidates".into()
    };
    format!(
        ", coarsened from {from} to {} candidates to fit the budget",
        range(&run)
    )
}

/// What a comparison resumed after it finished says of its report, which it keeps.
fn finished_report(out: &Path) -> String {
    format!(
        "{} is the finished comparison's\n",
        out.join("report.html").display()
    )
}

/// The traffic-optimal and the LO-optimal placement side by side, as Markdown: each scored by
/// the static LO and by the road users it sees, and its sensors' poses.
fn side_by_side(
    sc: &Scenario,
    space: &OccupancySpace,
    model: &crate::traffic::TrafficModel,
    placements: [(&LoPlacement, Metric); 2],
    how: &str,
    seed: u64,
) -> Result<String> {
    let lo_eval = Evaluator::new(space, sc.traversal, Metric::Lo);
    let mut md = format!(
        "\n## Traffic-optimal and LO-optimal\n\n{how}, seed {seed}, run for each metric; both placements scored both ways.\n\n\
         | optimized for | LO | road users seen | seen % | traffic entropy bits | sensors (x, y, z, roll, pitch, yaw) |\n\
         | --- | ---: | ---: | ---: | ---: | --- |\n"
    );
    let mut seen = [0usize; 2];
    for (k, (r, metric)) in placements.iter().enumerate() {
        let beams = lo_beams(sc, r)?;
        let pairs: Vec<(&Beams, Pose)> = beams
            .iter()
            .zip(&r.sensors)
            .map(|(b, s)| (b, s.pose))
            .collect();
        let lo = lo_eval.evaluate(&pairs).total;
        let t = super::traffic::summarize(sc.traversal, Some(sc), space, model, &pairs);
        seen[k] = t.road_users.seen;
        let poses: Vec<String> = r
            .sensors
            .iter()
            .map(|s| {
                let (l, q) = (&s.label, &s.pose);
                format!(
                    "{l}: {:.1}, {:.1}, {:.1}, {:.1}, {:.1}, {:.1}",
                    q.x, q.y, q.z, q.roll_deg, q.pitch_deg, q.yaw_deg
                )
            })
            .collect();
        md += &format!(
            "| {} | {lo} | {} of {} | {:.1} | {:.1} | {} |\n",
            metric.name(),
            t.road_users.seen,
            t.road_users.pairs,
            100.0 * t.road_users.seen_fraction,
            t.traffic_entropy_bits,
            poses.join("; "),
        );
    }
    let more = seen[0] as f64 - seen[1] as f64;
    md += &format!(
        "\nThe traffic-optimal placement sees {} (frame, road user) pairs {} than the LO-optimal one ({:+.1} %).\n",
        more.abs(),
        if more >= 0.0 { "more" } else { "fewer" },
        100.0 * more / (seen[1].max(1) as f64),
    );
    Ok(md)
}

/// One row of the `compare` table: a method (and setting) over several seeds.
struct Row {
    method: String,
    values: Vec<f64>,
    walked: Vec<usize>,
    seconds: Vec<f64>,
    /// The gaps the method proved to its bound over its own candidates.
    gaps: Vec<f64>,
}

impl Row {
    /// A row of `method` with no runs yet.
    fn new(method: &str) -> Row {
        Row {
            method: method.into(),
            values: Vec::new(),
            walked: Vec::new(),
            seconds: Vec::new(),
            gaps: Vec::new(),
        }
    }

    /// Adds a seed's run.
    fn push(&mut self, run: &LoRun) {
        self.values.push(run.lo);
        self.walked.push(run.walked);
        self.seconds.push(run.seconds);
        if let Some(g) = run.gap {
            self.gaps.push(g);
        }
    }
}

/// One finished LO run of a comparison, as its journal keeps it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
struct LoRun {
    /// The GA setting it ran (of the 16), for a GA run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    setting: Option<usize>,
    /// The LO of all sensors together.
    lo: f64,
    /// Poses walked.
    walked: usize,
    /// Its wall time, seconds.
    seconds: f64,
    /// The gap it proved to its bound over its own candidates (greedy, exact).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    gap: Option<f64>,
}

/// One finished ground-cover run of a comparison, as its journal keeps it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
struct CoverRun {
    /// Sensors placed.
    sensors: usize,
    /// The target's share covered.
    coverage: f64,
    /// Masts they stand on.
    masts: usize,
    /// Poses cast.
    cast: usize,
    /// Its wall time, seconds.
    seconds: f64,
    /// The lower bound over its own candidates (greedy, exact).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    bound: Option<CoverBound>,
}

/// A cover's lower bound, and whether its count meets it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
struct CoverBound {
    /// The lower bound on the sensors.
    lower: f64,
    /// Whether the count equals it (proven minimal).
    proven: bool,
}

/// `roadsight compare`: the paper GA over its 16 settings, greedy and exact, over seeds, in one
/// table with the best bound. The GA's budget per searched sensor is population x generations;
/// greedy and exact get the same number of walked poses in all (their lattice, then refinement
/// with what is left).
///
/// # Errors
/// Bad input (the flags, the scenario, a journal of another comparison), or a file that cannot
/// be written.
pub fn compare(sc: &Scenario, out: &Path, opts: &CompareOpts, ctx: &Ctx<'_>) -> Result<Output> {
    let limit = ctx.limit_bytes;
    opts.validate()?;
    let (seeds, ga_seeds) = (opts.seeds, opts.ga_seeds());
    // The flags, and the journal to resume, are checked before the map is read.
    let picked = opts.pick(if is_ground(sc) { "es" } else { "ga" })?;
    let journal = opts.journal(sc, out, ctx)?;
    let (space, _) = load(sc, limit)?;
    if is_ground(sc) {
        super::create_dir(out)?;
        return compare_ground(sc, &space, out, opts, picked, journal, ctx);
    }
    let (run_ga, methods) = picked;
    let users = super::traffic::load(sc, &space)?;
    let eval = Evaluator::new(&space, sc.traversal, sc.metric).with_traffic(users.as_ref());
    let base = super::optimize::params(sc, None, opts.population, opts.generations)?;
    let (ga, two_opt_words) = compare_ga(sc, eval, &base)?;
    let ga = &ga;
    super::create_dir(out)?;
    let searched = searched_sensors(sc)?;
    ctx.observer.note(&estimate(
        sc,
        eval,
        opts,
        ga,
        (run_ga, methods.len()),
        searched,
    )?);
    let (ga_runs, mut rows, mut journal) = ga_rows(sc, eval, ga, run_ga, ga_seeds, journal, ctx)?;
    // Equal budgets: the placement methods may walk as many poses as a GA run did on average
    // (without GA runs, the GA's nominal budget).
    let (budget, whose) = match opts.budget {
        Some(b) => (b, "a budget of"),
        None if ga_runs.is_empty() => (
            ga.population * ga.generations * searched,
            "the GA's nominal budget of",
        ),
        None => (
            ga_runs.iter().map(|r| r.walked).sum::<usize>() / ga_runs.len(),
            "the GA's mean of",
        ),
    };
    let (first, cmaes) = solver_rows(sc, eval, opts, budget, searched, &mut journal)?;
    rows.extend(cmaes);
    rows.splice(0..0, first);
    // Each seed's lattice fitted to the budget once: the runs, the best's report and the note
    // use it.
    let by_seed: Vec<Fitted> = (1..=seeds)
        .map(|s| {
            let p = PlacementParams {
                memory_limit_bytes: limit,
                seed: s,
                ..sc.plan.placement.clone()
            };
            p.fit_budget(budget, |p| lo_candidates(sc, &space, p).map(|c| c.of.len()))
        })
        .collect::<Result<_>>()?;
    // `auto` fits its own lattice to the same budget (its screen's poses cost less).
    let auto_params: Vec<PlacementParams> = (1..=seeds)
        .map(|s| PlacementParams {
            memory_limit_bytes: limit,
            seed: s,
            max_poses: Some(budget),
            ..sc.plan.placement.clone()
        })
        .collect();
    let params = |method: Method, s: u64| match method {
        Method::Auto => &auto_params[(s - 1) as usize],
        _ => &by_seed[(s - 1) as usize].params,
    };
    let mut best: Option<Best<LoRun, LoPlacement>> = None;
    for &method in &methods {
        let runs = seeded(&mut journal, method_name(method), seeds, None, |s| {
            let r = place_lo(sc, &space, method, params(method, s), &super::Silent)?;
            let run = LoRun {
                setting: None,
                lo: r.lo as f64,
                walked: r.walked[0] + r.walked[1],
                seconds: r.seconds,
                gap: Some(r.plan.gap),
            };
            Ok((run, r))
        })?;
        let mut row = Row::new(method_name(method));
        for (seed, run, placed) in runs {
            row.push(&run);
            if best.as_ref().is_none_or(|b| run.lo > b.run.lo) {
                best = Some(Best {
                    run,
                    method,
                    seed,
                    placed,
                });
            }
        }
        rows.push(row);
    }
    // A comparison resumed after it finished has its report already: not run again.
    let reported = journal.report_is_current(&out.join("report.html"));
    let best = best_placement(best, reported, |method, s| {
        place_lo(sc, &space, method, params(method, s), &super::Silent)
    })?;
    let (t, md, csv) = lo_tables(&rows);
    let note = format!(
        "GA{}: population {}, {} generations per searched sensor ({} sensors){}, {}; greedy and exact: the [optimize] lattice shifted by each seed (1..={seeds}){}, then refined from up to 64 of its best selections, raced by successive halving within {} {} walked poses; auto: the same budget, its lattice screened at half the azimuths (a screened pose counted at 0.6 of a full one) and fitted to half of it, {} diverse starts raced in half of the rest, then CMA-ES's joint stage from the two best finishers in the other half. Spread: (best - worst) / best over the seeds. Proven gap: the largest over the seeds between the discrete answer and its bound over its own candidates (before refinement).\n",
        if run_ga { "" } else { " (not run)" },
        ga.population,
        ga.generations,
        searched,
        if run_ga {
            format!(", seeds 1..={ga_seeds}")
        } else {
            String::new()
        },
        two_opt_words,
        lattice_note(&by_seed),
        whose,
        thousands(budget),
        crate::placement::auto::STARTS,
    );
    // With `[traffic]`, the best placement beside the best method's placement for the other
    // kind of metric (static LO against road users), both scored both ways.
    let side = match (&best, users.as_ref()) {
        (Some((r, how, seed)), Some(model)) => {
            other_metric(sc, &space, model, r, *how, *seed, params(*how, *seed))?
        }
        _ => String::new(),
    };
    let note = format!("{note}{side}");
    let beams = match &best {
        Some((r, _, _)) => lo_beams(sc, r)?,
        None => Vec::new(),
    };
    let rep = best.as_ref().map(|(r, how, seed)| {
        lo_report(
            sc,
            r,
            &beams,
            format!("compare {}", sc.path.display()),
            vec![format!(
                "the best placement of greedy and exact below: {}, seed {seed}, LO {} ({:.2} %)",
                method_name(*how),
                thousands(r.lo),
                percent(r.lo, &space)
            )],
            "LO",
        )
    });
    let written = Written {
        sc,
        space: &space,
        out,
        ctx,
        reported,
    };
    let summary = written.finish(&mut journal, &t, &md, &note, &csv, rep)?;
    done(&summary, Outcome::Compare(CompareRun::Lo(csv)))
}

/// The number of searched sensors of an LO comparison, refused when none is searched or one
/// has `candidates` or a `count` (the GA places one per entry).
fn searched_sensors(sc: &Scenario) -> Result<usize> {
    let searched = sc.sensors.iter().filter(|s| s.search.is_some()).count();
    if searched == 0
        || sc
            .sensors
            .iter()
            .any(|s| s.candidates.is_some() || s.count.is_some_and(|c| c > 1))
    {
        return Err(Error::Input(format!(
            "{}: compare needs sensors with a `search` space each (the GA places one per entry), without `candidates` or `count`",
            sc.path.display()
        )));
    }
    Ok(searched)
}

/// The best placement `r` (by `method`, greedy or exact, at `seed`) beside the same method's
/// placement for the other kind of metric (static LO against road users), both scored both
/// ways, as Markdown.
fn other_metric(
    sc: &Scenario,
    space: &OccupancySpace,
    model: &crate::traffic::TrafficModel,
    r: &LoPlacement,
    method: Method,
    seed: u64,
    params: &PlacementParams,
) -> Result<String> {
    let mut other = sc.clone();
    other.metric = if sc.metric.needs_traffic() {
        Metric::Lo
    } else {
        Metric::RoadUsersSeen
    };
    let o = place_lo(&other, space, method, params, &super::Silent)?;
    let (traffic_r, lo_r) = if sc.metric.needs_traffic() {
        ((r, sc.metric), (&o, other.metric))
    } else {
        ((&o, other.metric), (r, sc.metric))
    };
    side_by_side(
        sc,
        space,
        model,
        [traffic_r, lo_r],
        method_name(method),
        seed,
    )
}

/// Compare's table of LO runs: the rows on screen, as Markdown, and as CSV rows.
fn lo_tables(rows: &[Row]) -> (Table, String, Vec<CompareLoRow>) {
    let overall = rows
        .iter()
        .flat_map(|r| r.values.iter().copied())
        .fold(0.0f64, f64::max);
    let mut t = Table::new(&[
        "method",
        "runs",
        "best",
        "mean",
        "spread %",
        "below best %",
        "walked",
        "time s",
        "gap %",
    ]);
    let mut md = String::from(
        "| method | runs | best | mean | spread % | below the best % | poses walked | time s | proven gap % |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
    );
    let mut csv: Vec<CompareLoRow> = Vec::new();
    for r in rows {
        let n = r.values.len() as f64;
        let best = r.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let worst = r.values.iter().copied().fold(f64::INFINITY, f64::min);
        let mean = r.values.iter().sum::<f64>() / n;
        let spread = 100.0 * (best - worst) / best.max(1.0);
        let walked = r.walked.iter().sum::<usize>() as f64 / n;
        let secs = r.seconds.iter().sum::<f64>() / n;
        let below = 100.0 * (overall - best) / overall.max(1.0);
        let gap = if r.gaps.is_empty() {
            "-".to_string()
        } else {
            format!("{:.2}", 100.0 * r.gaps.iter().copied().fold(0.0, f64::max))
        };
        t.row(vec![
            r.method.clone(),
            r.values.len().to_string(),
            thousands(best as usize),
            thousands(mean.round() as usize),
            format!("{spread:.2}"),
            format!("{below:.2}"),
            thousands(walked.round() as usize),
            format!("{secs:.1}"),
            gap.clone(),
        ]);
        md += &format!(
            "| {} | {} | {} | {:.0} | {spread:.2} | {below:.2} | {:.0} | {secs:.1} | {gap} |\n",
            r.method,
            r.values.len(),
            best,
            mean,
            walked
        );
        csv.extend(r.values.iter().enumerate().map(|(k, &value)| CompareLoRow {
            method: r.method.clone(),
            seed: k as u64 + 1,
            value: value.round() as u64,
            walked: r.walked[k],
            seconds: round_to(r.seconds[k], 3),
        }));
    }
    (t, md, csv)
}
/// One sequential placement of compare's scenario by `solver`, run to its end: the sensors
/// placed, the poses its runs evaluated, and with `score` their LO together.
fn pose_run(
    sensors: &crate::optimize::sequential::Sensors<'_>,
    eval: Evaluator<'_>,
    solver: &dyn crate::optimize::solver::PoseSolver,
    score: bool,
) -> Result<(Vec<crate::optimize::sequential::Placed>, usize, usize)> {
    use crate::optimize::sequential;
    let placed =
        match sequential::place_resumable(sensors, eval, solver, None, |_, _, _| {}, |_| true)? {
            sequential::Placement::Done(placed) => placed,
            sequential::Placement::Stopped { .. } => {
                return Err(Error::Input(format!(
                    "a {} run of compare stopped",
                    solver.label()
                )));
            }
        };
    let walked = placed
        .iter()
        .filter_map(|x| x.ga.as_ref())
        .map(|g| g.evaluations)
        .sum();
    let lo = if score {
        sequential::evaluate(eval, sensors, &placed).total
    } else {
        0
    };
    Ok((placed, walked, lo))
}

/// Compare's rows of the pose solvers at the equal `budget` (the poses walked in all,
/// `searched` sensors sharing it): the registry's others (the floors, shown
/// first) and CMA-ES, with and without its joint stage (half the budget each), over
/// `opts.seeds`; finished runs come from and go to the `journal`.
fn solver_rows(
    sc: &Scenario,
    eval: Evaluator<'_>,
    opts: &CompareOpts,
    budget: usize,
    searched: usize,
    journal: &mut Journal,
) -> Result<(Vec<Row>, Vec<Row>)> {
    let seeds = opts.seeds;
    let sensors = sc.sequential_sensors(eval.space)?;
    let row = |name: &str, runs: Vec<(u64, LoRun, Option<()>)>| {
        let mut row = Row::new(name);
        for (_, run, _) in &runs {
            row.push(run);
        }
        row
    };
    let timed = |started: Instant, lo: usize, walked: usize| LoRun {
        setting: None,
        lo: lo as f64,
        walked,
        seconds: started.elapsed().as_secs_f64(),
        gap: None,
    };
    let mut rows = Vec::new();
    // CMA-ES at the same budget: per searched sensor its share; with the joint stage, half of
    // it sequentially and the other half for all together.
    let (run_cmaes, run_joint) = opts.pose_searches();
    for (joint, run) in [(false, run_cmaes), (true, run_joint)] {
        if !run {
            continue;
        }
        let name = if joint { "cmaes + joint" } else { "cmaes" };
        let runs = seeded(journal, name, seeds, None, |s| {
            let started = Instant::now();
            let share = if joint { budget / 2 } else { budget };
            let p = crate::optimize::pose_cmaes::PoseCmaes {
                evaluations: (share / searched.max(1)).max(1),
                joint,
                joint_evaluations: Some((budget - share).max(1)),
                seed: s,
                ..sc.plan.cmaes.clone()
            };
            let (placed, walked, lo) = pose_run(&sensors, eval, &p, !joint)?;
            if !joint {
                return Ok((timed(started, lo, walked), ()));
            }
            let j = crate::optimize::sequential::joint(
                &sensors,
                eval,
                &placed,
                &p,
                None,
                |_, _| {},
                |_| true,
            )?
            .map_err(|_| Error::Input("a CMA-ES run of compare stopped".into()))?;
            Ok((timed(started, j.lo, walked + j.evaluations), ()))
        })?;
        rows.push(row(name, runs));
    }
    // The registry's other pose solvers at the same budget, each searched sensor its share:
    // their rows come first.
    let mut others = Vec::new();
    for entry in crate::optimize::registry::SOLVERS
        .iter()
        .filter(|e| !matches!(e.name, "ga" | "cmaes") && opts.runs(e.name))
    {
        let runs = seeded(journal, entry.name, seeds, None, |s| {
            let started = Instant::now();
            let o = crate::optimize::solver::Overrides {
                seed: Some(s),
                evaluations: Some((budget / searched.max(1)).max(1)),
                ..Default::default()
            };
            let solver = (entry.make)(sc.plan.optimize.as_ref(), &o)?;
            let (_, walked, lo) = pose_run(&sensors, eval, solver.as_ref(), true)?;
            Ok((timed(started, lo, walked), ()))
        })?;
        others.push(row(entry.name, runs));
    }
    Ok((others, rows))
}

/// Kim et al.'s 16 GA settings (crossover 0.4 to 0.1 by mutation 0.2 to 0.02), `ga_seeds`
/// runs each at `ga`'s population and generations, in parallel, finished runs from and to the
/// `journal`: every run, and a row per setting (none unless `run_ga`).
fn ga_rows(
    sc: &Scenario,
    eval: Evaluator<'_>,
    ga: &crate::optimize::ga::GaParams,
    run_ga: bool,
    ga_seeds: u64,
    journal: Journal,
    ctx: &Ctx<'_>,
) -> Result<(Vec<LoRun>, Vec<Row>, Journal)> {
    use crate::optimize::sequential;
    use rayon::prelude::*;
    let settings: Vec<(f64, f64)> = [0.4, 0.3, 0.2, 0.1]
        .iter()
        .flat_map(|&c| [0.2, 0.1, 0.05, 0.02].map(|m| (c, m)))
        .collect();
    let runs: Vec<(usize, u64)> = (0..settings.len())
        .filter(|_| run_ga)
        .flat_map(|i| (1..=ga_seeds).map(move |s| (i, s)))
        .collect();
    let pb = Stage::new(ctx.observer, "compare", Some(runs.len() as u64));
    let journal = std::sync::Mutex::new(journal);
    let lock = || {
        journal
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    };
    let ga_runs: Vec<LoRun> = runs
        .par_iter()
        .map(|&(i, s)| {
            let name = format!("ga {i} seed {s}");
            if let Some(r) = lock().get(&name) {
                pb.inc("");
                return Ok(r);
            }
            let started = Instant::now();
            let p = crate::optimize::ga::GaParams {
                crossover: settings[i].0,
                mutation: settings[i].1,
                seed: s,
                ..ga.clone()
            };
            let sensors = sc.sequential_sensors(eval.space)?;
            let placed = sequential::place(&sensors, eval, &p, |_, _, _| {})?;
            let r = sequential::evaluate(eval, &sensors, &placed);
            let walked: usize = placed
                .iter()
                .filter_map(|x| x.ga.as_ref())
                .map(|g| g.evaluations)
                .sum();
            let run = LoRun {
                setting: Some(i),
                lo: r.total as f64,
                walked,
                seconds: started.elapsed().as_secs_f64(),
                gap: None,
            };
            lock().put(&name, &run)?;
            pb.inc("");
            Ok(run)
        })
        .collect::<Result<_>>()?;
    let journal = journal
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    pb.finish();
    let rows: Vec<Row> = settings
        .iter()
        .enumerate()
        .filter(|_| run_ga)
        .map(|(i, (c, m))| {
            let mine: Vec<&LoRun> = ga_runs.iter().filter(|r| r.setting == Some(i)).collect();
            Row {
                method: format!("GA c={c} m={m}"),
                values: mine.iter().map(|r| r.lo).collect(),
                walked: mine.iter().map(|r| r.walked).collect(),
                seconds: mine.iter().map(|r| r.seconds).collect(),
                gaps: Vec::new(),
            }
        })
        .collect();
    Ok((ga_runs, rows, journal))
}
