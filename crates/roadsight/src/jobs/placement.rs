//! `roadsight optimize --method greedy|exact|auto`: placements over candidate sets, with a bound.

use std::path::Path;
use std::time::Instant;

use crate::grid::{BitGrid, OccupancySpace};
use crate::objective::coverage::GroundGrid;
use crate::objective::{Beams, Evaluator};
use crate::optimize::es::{EsParams, cluster};
use crate::placement::candidates::{self, area_lattice, lattice, offsets};
use crate::placement::lo::{Candidates, Group, Walk};
use crate::placement::params::PlacementParams;
use crate::placement::robust::{Robustness, robustness};
use crate::placement::sets::{CoverageSets, roaring_of};
use crate::placement::{self, Method, Plan};
use crate::scenario::{Scenario, check_inside, read_poses_csv_lines};
use crate::sensor::Pose;
use crate::{Error, Result};
use roaring::RoaringBitmap;

use super::evaluate::{load, percent};
use super::outputs::{
    GroundCoverRun, GroundNearestMiss, GroundSensor, LoNearestMiss, LoPlacedSensor, LoPlacementRun,
    Outcome, ResultHeader, RobustnessOut, SpaceHeader, to_json_file,
};
use super::text::{Table, pose_cells, thousands, value_title};
use super::{Ctx, Output, Stage, done};

/// The poses in a candidates file, each with where it is (`line N`, `point N`): CSV rows, or
/// GeoJSON points (at the point's z, else the model's mount height above the local ground).
fn read_list(
    sc: &Scenario,
    space: &OccupancySpace,
    path: &Path,
    mount_height_m: Option<f64>,
) -> Result<Vec<(String, Pose)>> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    if ext != "geojson" && ext != "json" {
        return Ok(read_poses_csv_lines(path)?
            .into_iter()
            .map(|(line, p)| (format!("line {line}"), p))
            .collect());
    }
    let poles = candidates::read_geojson_points(path, sc.origin.as_ref())?;
    poles
        .iter()
        .enumerate()
        .map(|(n, p)| {
            let z = match (p.z, mount_height_m) {
                (Some(z), _) => z,
                (None, Some(h)) => space.ground_z(p.xy[0], p.xy[1]) + h,
                (None, None) => {
                    return Err(Error::Input(format!(
                        "{}: a point has no height; give it a third coordinate or a `z` property, or use a model with mount_height_m",
                        path.display()
                    )));
                }
            };
            let pose = Pose {
                x: p.xy[0],
                y: p.xy[1],
                z,
                roll_deg: p.angles_deg[0],
                pitch_deg: p.angles_deg[1],
                yaw_deg: p.angles_deg[2],
            };
            Ok((format!("point {}", n + 1), pose))
        })
        .collect()
}

/// The candidates of an LO scenario: every entry with `candidates` or `search`.
pub(super) fn lo_candidates(
    sc: &Scenario,
    space: &OccupancySpace,
    p: &PlacementParams,
) -> Result<Candidates> {
    let _dir = sc.path.parent().unwrap_or(Path::new("."));
    let mut groups = Vec::new();
    let mut of = Vec::new();
    for (i, s) in sc.sensors.iter().enumerate() {
        if s.candidates.is_none() && s.search.is_none() {
            continue;
        }
        let g = groups.len();
        let search = s.search.clone();
        let poses = match &s.candidates {
            Some(path) => {
                let poses = read_list(sc, space, path, s.model.mount_height_m)?;
                for (at, pose) in &poses {
                    check_inside(space, pose, &format!("{}, {at}", path.display()))?;
                }
                poses.into_iter().map(|(_, p)| p).collect::<Vec<Pose>>()
            }
            None => {
                let field = "optimize.candidate_step";
                let all = lattice(
                    search
                        .as_ref()
                        .ok_or_else(|| Error::field(field, "give the sensor a search space"))?,
                    p.candidate_step,
                    offsets(p.seed),
                    p.max_candidates,
                    field,
                )?;
                all.into_iter()
                    .filter(|q| space.contains(q.position()))
                    .collect()
            }
        };
        if poses.is_empty() {
            return Err(Error::Input(format!(
                "sensors[{i}]: no candidate pose lies inside the occupancy space"
            )));
        }
        of.extend(poses.into_iter().map(|q| (g, q)));
        groups.push(Group {
            label: s.label.clone(),
            model: s.model.name.clone(),
            beams: Beams::new(&s.model),
            screen: (p.screen_azimuths > 1).then(|| {
                Beams::new(&placement::screen::coarse_model(
                    &s.model,
                    p.screen_azimuths,
                ))
            }),
            search,
            count: s.count.unwrap_or(1),
            price: s.price.unwrap_or(1.0),
        });
    }
    if groups.is_empty() {
        return Err(Error::Input(format!(
            "{}: no sensor to place; give a [[sensors]] entry a `search` space or a `candidates` file",
            sc.path.display()
        )));
    }
    Ok(Candidates { groups, of })
}

/// One sensor of an LO placement.
#[derive(Debug, Clone)]
pub struct LoSensor {
    /// Its label.
    pub label: String,
    /// Its model's name.
    pub model: String,
    /// Where it stands.
    pub pose: Pose,
    /// How it was placed: "fixed", or the method that chose it.
    pub placed: &'static str,
}

/// An LO placement and everything reported about it.
pub struct LoPlacement {
    /// Fixed sensors first, then the chosen ones.
    pub sensors: Vec<LoSensor>,
    /// The plan over the candidates.
    pub plan: Plan,
    /// LO of the fixed sensors alone.
    pub fixed_lo: u64,
    /// LO of everything after refinement.
    pub lo: usize,
    /// Per sensor: alone and gain.
    pub alone: Vec<usize>,
    /// What each sensor adds to all others.
    pub gain: Vec<usize>,
    /// Robustness of the final set.
    pub robust: Robustness,
    /// Candidates, merged elements, matrix size.
    pub sizes: [usize; 3],
    /// Poses walked: candidates (`auto`: counted at the screen's cost), then refinement.
    pub walked: [usize; 2],
    /// `auto`: what a screened pose cost against a full one.
    pub screen_cost: Option<f64>,
    /// The settings as run (`auto`: its lattice fitted to its budget).
    pub params: PlacementParams,
    /// `auto`: which start (basin) won.
    pub basins: Option<placement::auto::Basins>,
    /// The refinement's race: which start won (0: the discrete answer), and how many starts
    /// climbed at each step size.
    pub race: Option<placement::lo::Race>,
    /// The road users and what the placement sees of them, when the scenario has `[traffic]`.
    pub traffic: Option<super::traffic::TrafficResult>,
    /// Wall time.
    pub seconds: f64,
}

/// The report of an LO placement: its sensors with their gains.
pub fn lo_report<'a>(
    sc: &Scenario,
    r: &LoPlacement,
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
            r.sensors
                .iter()
                .map(|s| (s.label.as_str(), s.model.as_str(), s.pose)),
            &r.alone,
            &r.gain,
            beams,
        ),
        series: Vec::new(),
        value_name,
        axes: ["generation", value_name],
        extra_html: String::new(),
    }
}

/// The beams of each sensor of an LO placement.
pub fn lo_beams(sc: &Scenario, r: &LoPlacement) -> Result<Vec<Beams>> {
    r.sensors
        .iter()
        .map(|s| super::report::beams_of(sc, &s.model))
        .collect()
}

/// Runs a placement method on an LO scenario.
pub fn place_lo(
    sc: &Scenario,
    space: &OccupancySpace,
    method: Method,
    p: &PlacementParams,
    observer: &dyn super::Observer,
) -> Result<LoPlacement> {
    let started = Instant::now();
    let model = super::traffic::load(sc, space)?;
    let eval = Evaluator::new(space, sc.traversal, sc.metric).with_traffic(model.as_ref());
    let fixed: Vec<(usize, &crate::scenario::ScenarioSensor, Pose)> = sc
        .fixed_sensors(space)?
        .into_iter()
        .filter(|(_, s, _)| s.candidates.is_none() && s.search.is_none())
        .collect();
    let fixed_beams: Vec<Beams> = fixed.iter().map(|(_, s, _)| Beams::new(&s.model)).collect();
    let fixed_pairs: Vec<(&Beams, Pose)> = fixed_beams
        .iter()
        .zip(&fixed)
        .map(|(b, (_, _, pose))| (b, *pose))
        .collect();
    let fixed_union = eval.union_of(&fixed_pairs);
    let fixed_lo = fixed_union.value as u64;
    let fitted;
    let screened = method == Method::Auto && p.goal_lo.is_none();
    let p = if screened {
        fitted = auto_fit(sc, space, p, &eval, &fixed_union)?;
        &fitted
    } else {
        p
    };
    let cands = lo_candidates(sc, space, p)?;
    let pb = std::sync::OnceLock::new();
    let solved = placement::lo::solve(
        &eval,
        &fixed_union,
        fixed_lo,
        &cands,
        method,
        p,
        &|w| match w {
            Walk::Start(n) => {
                let _ = pb.set(Stage::new(observer, "walking", Some(n as u64)));
            }
            Walk::Step(d) => {
                if let Some(pb) = pb.get() {
                    pb.step(d as u64, None, None, "candidates");
                }
            }
            Walk::Done(n) => {
                if let Some(pb) = pb.get() {
                    pb.done(n as u64);
                }
            }
        },
    )?;
    let placement::lo::Solved {
        plan,
        refined,
        unique,
        sizes,
    } = solved;
    let mut sensors: Vec<LoSensor> = fixed
        .iter()
        .map(|(_, s, q)| LoSensor {
            label: s.label.clone(),
            model: s.model.name.clone(),
            pose: *q,
            placed: "fixed",
        })
        .collect();
    let mut all: Vec<(&Beams, Pose)> = fixed_pairs.clone();
    let mut per_group = vec![0usize; cands.groups.len()];
    for ((g, _), q) in refined.chosen.iter().zip(&refined.poses) {
        per_group[*g] += 1;
        let grp = &cands.groups[*g];
        let label = if grp.count > 1 {
            format!("{} ({})", grp.label, per_group[*g])
        } else {
            grp.label.clone()
        };
        sensors.push(LoSensor {
            label,
            model: grp.model.clone(),
            pose: *q,
            placed: plan.method,
        });
        all.push((&grp.beams, *q));
    }
    let r = eval.evaluate(&all);
    let sets_of: Vec<RoaringBitmap> = all
        .iter()
        .map(|(b, q)| roaring_of(&eval.cover(b, q), None::<&BitGrid>))
        .collect();
    let traffic = model
        .as_ref()
        .map(|m| super::traffic::summarize(sc.traversal, Some(sc), space, m, &all));
    Ok(LoPlacement {
        traffic,
        sensors,
        fixed_lo,
        lo: r.total,
        alone: r.alone,
        gain: r.gain,
        robust: robustness(&sets_of),
        walked: [
            if screened {
                placement::auto::screen_poses(p, unique)
            } else {
                unique
            },
            refined.walked,
        ],
        screen_cost: screened.then(|| placement::auto::screen_cost(p.screen_azimuths)),
        params: p.clone(),
        basins: refined.basins.clone(),
        race: refined.race,
        sizes,
        plan,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// `p` with its lattice fitted to `auto`'s budget ([`placement::auto::fit`]): the scenario's
/// `max_poses`, else [`placement::auto::POSES_PER_SENSOR`] for each searched lidar, and to
/// what fits in `p.memory_limit_bytes`.
///
/// # Errors
/// As [`placement::auto::fit`].
pub(super) fn auto_fit(
    sc: &Scenario,
    space: &OccupancySpace,
    p: &PlacementParams,
    eval: &Evaluator<'_>,
    fixed: &crate::objective::Fixed,
) -> Result<PlacementParams> {
    let searched: usize = sc
        .sensors
        .iter()
        .filter(|s| s.pose.is_none())
        .map(|s| s.count.unwrap_or(1))
        .sum();
    let budget = placement::auto::budget(p, searched);
    // What the screen walks: each distinct model and pose once.
    let distinct = |c: &Candidates| -> Vec<(usize, Pose)> {
        let pairs: Vec<(&str, Pose)> =
            c.of.iter()
                .map(|(g, q)| (c.groups[*g].model.as_str(), *q))
                .collect();
        let (unique, _) = placement::distinct_poses(&pairs, |m| m);
        unique.into_iter().map(|i| c.of[i]).collect()
    };
    // The screen's share counts every entry's candidates, though entries of one model and
    // search space walk their shared poses once: on Helsinki's two lidars, counting the
    // distinct poses instead fitted a lattice of 12,960 candidates, which reached 2,258,652
    // with 15.7 GB resident against 3,744, 2,266,847 and 4.3 GB (BENCHMARKS.md).
    let size = |q: &PlacementParams| lo_candidates(sc, space, q).map(|c| c.of.len());
    let fitted = placement::auto::fit(p.clone(), budget, usize::MAX, size)?;
    // The most candidates whose screened sets fit in memory, from 8 of them walked now.
    let cands = lo_candidates(sc, space, &fitted)?;
    let unique = distinct(&cands);
    let sample: Vec<(&Beams, Pose)> = placement::sample_indices(unique.len(), 8)
        .into_iter()
        .map(|i| {
            let (g, q) = unique[i];
            let grp = &cands.groups[g];
            (grp.screen.as_ref().unwrap_or(&grp.beams), q)
        })
        .collect();
    let per = 3.0
        * placement::mean_set_bytes(&placement::lo_items(eval, fixed, &sample, |_| {})).max(64.0);
    let cap = (p.memory_limit_bytes as f64 / per).floor() as usize;
    if cands.of.len() <= cap {
        return Ok(fitted);
    }
    placement::auto::fit(p.clone(), budget, cap.max(1), size)
}

/// The robustness of placed lidars (`(entry index, label, pose)`), as JSON.
pub fn robustness_lo(
    sc: &Scenario,
    eval: Evaluator<'_>,
    sensors: impl Iterator<Item = (usize, String, Pose)>,
) -> RobustnessOut {
    let (labels, sets): (Vec<String>, Vec<RoaringBitmap>) = sensors
        .map(|(i, label, pose)| {
            let beams = Beams::new(&sc.sensors[i].model);
            (label, roaring_of(&eval.cover(&beams, &pose), None))
        })
        .unzip();
    RobustnessOut::new(&robustness(&sets), &labels)
}

/// The robustness of AutoSCOOP's sensors over the target cells, as JSON.
pub fn robustness_ground(
    sc: &Scenario,
    space: &OccupancySpace,
    model: &crate::sensor::SensorModel,
    es: &EsParams,
    cell_m: f64,
    sensors: &[crate::optimize::es::EsSensor],
) -> Result<RobustnessOut> {
    let grid = GroundGrid::from_polygons(&sc.target_areas, cell_m)?;
    let beams = Beams::new(model);
    let chi = model.detection_threshold_per_m2.unwrap_or(es.chi_per_m2);
    let pairs: Vec<(&Beams, Pose)> = sensors.iter().map(|s| (&beams, s.pose)).collect();
    let sets = placement::ground_items(space, &grid, chi, es.coverage_test, &pairs, |_| {});
    let labels: Vec<String> = (1..=sensors.len()).map(|i| format!("sensor {i}")).collect();
    Ok(RobustnessOut::new(&robustness(&sets), &labels))
}

/// `roadsight optimize --method greedy|exact|auto`: a placement with its bound (an LO scenario)
/// or the cheapest cover of the goal (ground coverage); writes `result.json` and the report into
/// `out`.
///
/// # Errors
/// Bad input (the scenario, the solver, the time limit), a memory limit, or a file that cannot
/// be written.
pub fn optimize(
    sc: &Scenario,
    out: &Path,
    method: Method,
    seed: Option<u64>,
    solver: Option<&str>,
    time_limit_s: Option<f64>,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    let limit = ctx.limit_bytes;
    let mut p = sc.plan.placement.clone();
    if let Some(s) = seed {
        p.seed = s;
    }
    if let Some(name) = solver {
        p.solver = crate::placement::exact::MilpSolver::from_name(name)?;
    }
    // Checked by `OptimizeOpts::validate`.
    if let Some(t) = time_limit_s {
        p.time_limit_s = t;
    }
    p.memory_limit_bytes = limit;
    let ground = is_ground(sc);
    let (space, _) = load(sc, limit)?;
    super::create_dir(out)?;
    let why = method_why(sc, method);
    if ground {
        return optimize_ground(sc, &space, out, method, &p, &why, ctx);
    }
    let r = place_lo(sc, &space, method, &p, ctx.observer)?;
    let result = lo_placement_run(sc, &space, method, &r);
    crate::fsutil::write_file(&out.join("result.json"), to_json_file(&result)?.as_bytes())?;
    let name = value_title(sc.metric);
    let mut t = super::text::placed_sensors_table(&[name, "gain (lost if it fails)"]);
    for (i, s) in r.sensors.iter().enumerate() {
        let mut row = vec![s.label.clone(), s.model.clone(), s.placed.into()];
        row.extend(pose_cells(&s.pose));
        row.extend([thousands(r.alone[i]), thousands(r.gain[i])]);
        t.row(row);
    }
    let bound_line = lo_bound_line(&r, name);
    let beams = lo_beams(sc, &r)?;
    let rep = lo_report(
        sc,
        &r,
        &beams,
        format!("optimize {} ({})", sc.path.display(), method_name(method)),
        vec![
            why.clone(),
            format!(
                "{name} {} of {} voxels ({:.2} %), {}",
                thousands(r.lo),
                thousands(space.voxel_count()),
                percent(r.lo, &space),
                super::text::counted(r.sensors.len(), "sensor", "sensors")
            ),
            bound_line.clone(),
            format!(
                "{} poses walked in {:.1} s; map {}, voxel {} m",
                thousands(r.walked[0] + r.walked[1]),
                r.seconds,
                sc.map_path.display(),
                space.voxel_m()
            ),
        ],
        name,
    );
    let said = super::report::write_and_say(ctx, out, sc, &space, &rep)?;
    let summary = format!(
        "{why}\n{}\nall together: {name} {}{}; seen by 2 or more: {}\n{bound_line}\n{} poses walked in {:.1} s ({} by {}{})\n{}wrote {}\n{said}",
        t.render(),
        thousands(r.lo),
        if sc.metric.needs_traffic() {
            String::new()
        } else {
            format!(
                " ({:.2} % of {} voxels)",
                percent(r.lo, &space),
                thousands(space.voxel_count())
            )
        },
        thousands(r.robust.k_coverage.get(1).copied().unwrap_or(0) as usize),
        thousands(r.walked[0] + r.walked[1]),
        r.seconds,
        method_name(method),
        r.plan.method,
        r.plan.solver.map(|s| format!(", {s}")).unwrap_or_default(),
        r.traffic.as_ref().map_or(String::new(), |t| t.lines()),
        out.join("result.json").display(),
    );
    done(&summary, Outcome::LoPlacement(Box::new(result)))
}

/// The `result.json` of an LO placement `r` by `method` with the settings `p`.
fn lo_placement_run(
    sc: &Scenario,
    space: &OccupancySpace,
    method: Method,
    r: &LoPlacement,
) -> LoPlacementRun {
    let p = &r.params;
    let labels: Vec<String> = r.sensors.iter().map(|s| s.label.clone()).collect();
    let goal = p.goal_lo.is_some();
    LoPlacementRun {
        header: ResultHeader::new(sc, method_name(method)),
        space: SpaceHeader::of(sc, space),
        answered_by: r.plan.method.into(),
        solver: r.plan.solver.map(Into::into),
        parameters: p.clone(),
        candidates: r.sizes[0],
        elements: r.sizes[1],
        nonzeros: r.sizes[2],
        sensors: r
            .sensors
            .iter()
            .enumerate()
            .map(|(i, s)| LoPlacedSensor {
                label: s.label.clone(),
                model: s.model.clone(),
                placed: s.placed.into(),
                pose: s.pose,
                alone: r.alone[i],
                gain: r.gain[i],
            })
            .collect(),
        lo: r.lo,
        lo_percent: percent(r.lo, space),
        discrete_lo: r.fixed_lo + r.plan.value,
        gap: r.plan.gap,
        optimal: r.plan.optimal,
        cost: r.plan.cost,
        robustness: RobustnessOut::new(&r.robust, &labels),
        poses_walked: r.walked[0] + r.walked[1],
        refine_poses: r.walked[1],
        refine_from_start: r.race.as_ref().map(|r| r.start),
        refine_survivors: r.race.as_ref().map(|r| r.survivors.clone()),
        screen_cost: r.screen_cost,
        basins: r.basins.clone(),
        elapsed_s: r.seconds,
        cost_lower_bound: goal.then_some(r.plan.bound),
        nearest_miss: goal.then(|| {
            r.plan.nearest_miss.as_ref().map(|m| LoNearestMiss {
                count: m.chosen.len(),
                cost: m.cost,
                discrete_lo: r.fixed_lo + m.value,
            })
        }),
        upper_bound: (!goal).then_some(r.fixed_lo as f64 + r.plan.bound),
        upper_bounds_by_count: if goal {
            Vec::new()
        } else {
            r.plan
                .prefix_bounds
                .iter()
                .map(|b| r.fixed_lo as f64 + b)
                .collect()
        },
        traffic: r.traffic.clone(),
    }
}

/// What an LO placement proved: the cost against its lower bound (with a goal), or the value
/// chosen against the bound over the candidates and what refinement reached; `name` is the
/// metric's.
fn lo_bound_line(r: &LoPlacement, name: &str) -> String {
    let p = &r.params;
    let proven = if r.plan.optimal {
        ", proven optimal"
    } else {
        ""
    };
    if p.goal_lo.is_some() {
        format!(
            "cost {:.2}; no cover of the candidates costs less than {:.2} (gap {:.2} %{proven}){}",
            r.plan.cost,
            r.plan.bound,
            100.0 * r.plan.gap,
            r.plan.nearest_miss.as_ref().map_or(String::new(), |m| format!(
                "; the nearest cheaper selection found ({} sensors, cost {:.2}) reaches {name} {} before refinement, short of the goal",
                m.chosen.len(),
                m.cost,
                thousands((r.fixed_lo + m.value) as usize)
            ))
        )
    } else {
        let screen = match r.screen_cost {
            Some(c) if p.screen_azimuths > 1 => format!(
                " screened at 1/{} of the azimuths (a pose at {c:.2} of a full one)",
                p.screen_azimuths
            ),
            _ => String::new(),
        };
        let basins = r.basins.as_ref().map_or(String::new(), |b| {
            format!(
                "; of {} diverse starts raced, {} won{}",
                b.starts,
                if b.won == 0 {
                    "the screen's best".to_string()
                } else {
                    format!("start {} (the screen's best is 0)", b.won)
                },
                if b.starts > 1 {
                    format!(
                        ", {} ({:.2} %) above the best other basin",
                        thousands((b.margin * b.values[b.won] as f64).round() as usize),
                        100.0 * b.margin
                    )
                } else {
                    String::new()
                }
            )
        });
        format!(
            "over the {} candidates{screen}: {name} {} chosen, at most {} possible (gap {:.2} %{proven}); refined to {}{basins}",
            thousands(r.sizes[0]),
            thousands((r.fixed_lo + r.plan.value) as usize),
            thousands((r.fixed_lo as f64 + r.plan.bound).floor() as usize),
            100.0 * r.plan.gap,
            thousands(r.lo),
        )
    }
}

/// Which method ran and why, for the summary and the report.
fn method_why(sc: &Scenario, method: Method) -> String {
    let named = sc
        .plan
        .optimize
        .as_ref()
        .is_some_and(|t| t.contains_key("method"));
    match method {
        Method::Auto if !named => "method: auto, the default (the scenario names no [optimize] method; `ga` and `es` are the papers' methods)".into(),
        m => format!("method: {}, as asked", method_name(m)),
    }
}

/// The method's name in files.
pub fn method_name(m: Method) -> &'static str {
    match m {
        Method::Greedy => "greedy",
        Method::Exact => "exact",
        Method::Auto => "auto",
    }
}

/// A minimum-cost cover of a ground target, with what it was chosen from.
pub(super) struct GroundPlan {
    pub(super) plan: placement::Plan,
    pub(super) chosen: Vec<(usize, Pose)>,
    pub(super) models: Vec<String>,
    pub(super) masts: Vec<[f64; 2]>,
    pub(super) mast_of: Vec<usize>,
    pub(super) per: Vec<RoaringBitmap>,
    pub(super) target: usize,
    pub(super) candidates: usize,
    pub(super) elements: usize,
    pub(super) goal: f64,
    pub(super) cell_m: f64,
    pub(super) seconds: f64,
}

/// The candidates of a ground cover, cast onto the target grid: each one's covered cells.
struct GroundCast {
    grid: GroundGrid,
    groups: Vec<Group>,
    of: Vec<(usize, Pose)>,
    items: Vec<RoaringBitmap>,
    /// Per group: its detection threshold (hits per square metre) and mount height.
    chi_height: Vec<(f64, f64)>,
    /// Per group: whether its candidates come from a pole list (they stay on their poles).
    poles: Vec<bool>,
}

/// Casts every candidate of the scenario's sensor areas (or pole lists) onto the target grid.
fn ground_cast(
    sc: &Scenario,
    space: &OccupancySpace,
    p: &PlacementParams,
    observer: &dyn super::Observer,
) -> Result<GroundCast> {
    let es = sc.plan.es.clone();
    let cell_m = sc.plan.cell_m;
    if sc.target_areas.is_empty() || sc.sensor_areas.is_empty() {
        return Err(Error::Input(format!(
            "{}: a ground_coverage objective needs [[target_areas]] and [[sensor_areas]] polygons",
            sc.path.display()
        )));
    }
    let grid = GroundGrid::from_polygons(&sc.target_areas, cell_m)?;
    let mut groups = Vec::new();
    let mut of = Vec::new();
    let mut chis = Vec::new();
    let mut chi_height = Vec::new();
    let mut poles = Vec::new();
    for s in sc.sensors.iter().filter(|s| s.pose.is_none()) {
        let g = groups.len();
        let h = s.model.mount_height_m.unwrap_or(es.mount_height_m);
        poles.push(s.candidates.is_some());
        let poses = match &s.candidates {
            Some(path) => read_list(sc, space, path, Some(h))?
                .into_iter()
                .map(|(_, p)| p)
                .collect(),
            None => area_lattice(
                &sc.sensor_areas,
                s.model.pitch_range_deg.unwrap_or(es.pitch_range_deg),
                p.candidate_step,
                offsets(p.seed),
                p.max_candidates,
                |x, y| space.ground_z(x, y) + h,
            )?,
        };
        of.extend(poses.into_iter().map(|q| (g, q)));
        chis.push(s.model.detection_threshold_per_m2.unwrap_or(es.chi_per_m2));
        chi_height.push((chis[g], h));
        groups.push(Group {
            label: s.label.clone(),
            model: s.model.name.clone(),
            beams: Beams::new(&s.model),
            screen: None,
            search: None,
            count: s.count.unwrap_or(es.max_sensors),
            price: s.price.unwrap_or(1.0),
        });
    }
    if groups.is_empty() {
        return Err(Error::Input(
            "give the model to add as [[sensors]] model = \"autoscoop-camera\"".into(),
        ));
    }
    placement::check_sets_memory(
        grid.target.len().div_ceil(8) as f64,
        of.len(),
        p.memory_limit_bytes,
    )?;
    let pb = Stage::new(observer, "casting", Some(of.len() as u64));
    let mut items = Vec::with_capacity(of.len());
    for (g, grp) in groups.iter().enumerate() {
        let pairs: Vec<(&Beams, Pose)> = of
            .iter()
            .filter(|(h, _)| *h == g)
            .map(|(_, q)| (&grp.beams, *q))
            .collect();
        let base = items.len();
        items.extend(placement::ground_items(
            space,
            &grid,
            chis[g],
            es.coverage_test,
            &pairs,
            |d| pb.step((base + d) as u64, None, None, "candidates"),
        ));
    }
    pb.finish();
    Ok(GroundCast {
        grid,
        groups,
        of,
        items,
        chi_height,
        poles,
    })
}

/// `auto`'s pose refinement of a ground cover: the chosen sensors' x, y (inside a sensor area;
/// a pole list's stay on their poles), pitch (within the model's range) and yaw climbed
/// together to cover more of the target ([`placement::refine::refine`], at most
/// `p.refine_evaluations` poses), z kept at the mount height over the local ground. The count
/// stays; coverage never falls. Returns the poses and each one's covered target cells.
/// `cast`'s groups are `groups`.
fn refine_ground(
    sc: &Scenario,
    space: &OccupancySpace,
    cast: &GroundCast,
    groups: &[Group],
    chosen: &[(usize, Pose)],
    p: &PlacementParams,
) -> (Vec<Pose>, Vec<RoaringBitmap>) {
    use crate::objective::coverage::ground_hits;
    let es = &sc.plan.es;
    let mounted = |g: usize, q: &Pose| Pose {
        z: space.ground_z(q.x, q.y) + cast.chi_height[g].1,
        ..*q
    };
    let cover = |i: usize, q: &Pose| -> RoaringBitmap {
        let g = chosen[i].0;
        let covered = ground_hits(space, &groups[g].beams, &mounted(g, q), &cast.grid).covered(
            &cast.grid,
            cast.chi_height[g].0,
            es.coverage_test,
        );
        (0..covered.len())
            .filter(|&c| covered[c] && cast.grid.target[c])
            .map(|c| c as u32)
            .collect()
    };
    let model_pitch: Vec<[f64; 2]> = sc
        .sensors
        .iter()
        .filter(|s| s.pose.is_none())
        .map(|s| s.model.pitch_range_deg.unwrap_or(es.pitch_range_deg))
        .collect();
    let feasible = |i: usize, q: &Pose| {
        let (g, start) = chosen[i];
        let [lo, hi] = model_pitch[g];
        let spot_ok = if cast.poles[g] {
            q.x == start.x && q.y == start.y
        } else {
            sc.sensor_areas
                .iter()
                .any(|a| crate::objective::coverage::inside(a, [q.x, q.y]))
        };
        spot_ok
            && q.pitch_deg >= lo
            && q.pitch_deg <= hi
            && space.contains(mounted(g, q).position())
    };
    let mut steps = p.candidate_step.map(|s| s * p.refine_first_step);
    steps[2] = 0.0;
    steps[3] = 0.0;
    let poses: Vec<Pose> = chosen.iter().map(|(_, q)| *q).collect();
    let r = placement::refine::refine(
        &poses,
        &vec![true; poses.len()],
        &placement::refine::RefineParams {
            steps,
            halvings: p.refine_halvings,
            max_evaluations: p.refine_evaluations,
            seed: p.seed,
        },
        &RoaringBitmap::new(),
        feasible,
        cover,
    );
    let poses: Vec<Pose> = r
        .poses
        .iter()
        .zip(chosen)
        .map(|(q, (g, _))| mounted(*g, q))
        .collect();
    let per = (0..poses.len()).map(|i| cover(i, &poses[i])).collect();
    (poses, per)
}

/// What a ground cover can reach from the sensor areas: the union of the cells of every
/// candidate of the scenario's `[optimize]` lattice (the bound of the ES's goal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// Target cells some candidate covers.
    pub cells: u64,
    /// Target cells.
    pub target: usize,
    /// Candidate poses cast.
    pub candidates: usize,
}

impl Reach {
    /// `cells` as a fraction of the target.
    pub fn fraction(&self) -> f64 {
        self.cells as f64 / self.target.max(1) as f64
    }
}

/// The target cells that some candidate of the scenario's lattice over its sensor areas covers.
///
/// # Errors
/// As the greedy cover's casting: no target or sensor areas, no sensor, a lattice too large.
pub fn ground_reach(
    sc: &Scenario,
    space: &OccupancySpace,
    observer: &dyn super::Observer,
) -> Result<Reach> {
    let c = ground_cast(sc, space, &sc.plan.placement, observer)?;
    let sets = CoverageSets::from_items(&c.items);
    Ok(Reach {
        cells: sets.total(),
        target: c.grid.target_cells(),
        candidates: sets.candidates(),
    })
}

/// Casts every candidate of the scenario's sensor areas (or pole lists) onto the target grid,
/// then finds the cheapest cover of the goal with `method`.
pub(super) fn ground_plan(
    sc: &Scenario,
    space: &OccupancySpace,
    method: Method,
    p: &PlacementParams,
    observer: &dyn super::Observer,
) -> Result<GroundPlan> {
    let started = Instant::now();
    let es = sc.plan.es.clone();
    let cell_m = sc.plan.cell_m;
    let mut cast = ground_cast(sc, space, p, observer)?;
    let sets = CoverageSets::from_items(&cast.items);
    let cands = Candidates {
        groups: std::mem::take(&mut cast.groups),
        of: std::mem::take(&mut cast.of),
    };
    let (grid, items) = (&cast.grid, &cast.items);
    let cons = cands.constraints(None);
    let target = grid.target_cells();
    let goal = (es.goal * target as f64).ceil() as u64;
    if sets.total() < goal {
        return Err(Error::Input(format!(
            "{}: all {} candidates together cover {:.1} % of the target, short of the goal {:.1} %; lower [objective] goal, widen the sensor areas or use smaller candidate steps",
            sc.path.display(),
            sets.candidates(),
            100.0 * sets.total() as f64 / target as f64,
            100.0 * es.goal
        )));
    }
    let mut plan = placement::min_cost(&sets, &cons, goal, method, p.solver, p.time_limit_s)?;
    let mut chosen: Vec<(usize, Pose)> = plan.chosen.iter().map(|&c| cands.of[c]).collect();
    let mut per: Vec<RoaringBitmap> = plan.chosen.iter().map(|&c| items[c].clone()).collect();
    // `auto`: the cover's poses refined, then the masts.
    if method == Method::Auto && p.refine && p.refine_evaluations > 0 && !chosen.is_empty() {
        let (poses, refined) = refine_ground(sc, space, &cast, &cands.groups, &chosen, p);
        for ((_, q), r) in chosen.iter_mut().zip(poses) {
            *q = r;
        }
        per = refined;
        let mut union = RoaringBitmap::new();
        for c in &per {
            union |= c;
        }
        plan.value = union.len();
        plan.method = "auto";
    }
    let points: Vec<[f64; 2]> = chosen.iter().map(|(_, q)| [q.x, q.y]).collect();
    let (masts, mast_of) = cluster(&points, es.mast_radius_m);
    Ok(GroundPlan {
        plan,
        chosen,
        models: cands.groups.iter().map(|g| g.model.clone()).collect(),
        masts,
        mast_of,
        per,
        target,
        candidates: sets.candidates(),
        elements: sets.elements(),
        goal: es.goal,
        cell_m,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// The report of a ground cover: each sensor with its covered area and what is lost if it
/// fails, and its mast.
#[allow(clippy::too_many_arguments)]
pub(super) fn ground_report<'a>(
    sc: &Scenario,
    chosen: &[(usize, Pose)],
    models: &[String],
    per: &[RoaringBitmap],
    mast_of: &[usize],
    cell_m: f64,
    beams: &'a [Beams],
    title: String,
    summary: Vec<String>,
) -> super::report::Report<'a> {
    let robust = robustness(per);
    let labels: Vec<String> = (1..=chosen.len()).map(|i| format!("sensor {i}")).collect();
    super::report::Report {
        title,
        summary,
        sensors: chosen
            .iter()
            .enumerate()
            .map(|(i, (g, q))| {
                (
                    super::report::sensor_out(
                        sc,
                        &labels[i],
                        &models[*g],
                        *q,
                        per[i].len() as f64 * cell_m * cell_m,
                        robust.failure_loss[i] as f64 * cell_m * cell_m,
                        Some(mast_of[i]),
                    ),
                    &beams[*g],
                )
            })
            .collect(),
        series: Vec::new(),
        value_name: "covered m2",
        axes: ["generation", "covered m2"],
        extra_html: String::new(),
    }
}

/// The table of a ground cover's sensors: pose, target cells covered and mast.
fn ground_table(sensors: &[GroundSensor]) -> Table {
    let mut t = Table::new(&[
        "sensor", "model", "x", "y", "z", "pitch", "yaw", "cells", "mast",
    ]);
    for s in sensors {
        let q = &s.pose;
        t.row(vec![
            s.label.clone(),
            s.model.clone(),
            format!("{:.2}", q.x),
            format!("{:.2}", q.y),
            format!("{:.2}", q.z),
            format!("{:.1}", q.pitch_deg),
            format!("{:.1}", q.yaw_deg),
            s.covered_cells.to_string(),
            (s.mast + 1).to_string(),
        ]);
    }
    t
}

/// The AutoSCOOP question on a candidate set: the fewest (cheapest) sensors that cover the
/// goal, then clustered onto masts.
fn optimize_ground(
    sc: &Scenario,
    space: &OccupancySpace,
    out: &Path,
    method: Method,
    p: &PlacementParams,
    why: &str,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    let GroundPlan {
        plan,
        chosen,
        models,
        masts,
        mast_of,
        per,
        target,
        candidates,
        elements,
        goal,
        cell_m,
        seconds,
    } = ground_plan(sc, space, method, p, ctx.observer)?;
    let robust = robustness(&per);
    let labels: Vec<String> = (1..=chosen.len()).map(|i| format!("sensor {i}")).collect();
    let coverage = plan.value as f64 / target as f64;
    // AutoSCOOP's criteria, as for its ES: covered areas summed over the target, and over the
    // covered union.
    let covered_sum: u64 = per.iter().map(|c| c.len()).sum();
    let overlap = crate::optimize::es::overlap_factor(covered_sum as f64, target as f64);
    let overlap_of_covered =
        crate::optimize::es::overlap_factor(covered_sum as f64, plan.value as f64);
    let result = GroundCoverRun {
        header: ResultHeader::new(sc, method_name(method)),
        answered_by: plan.method.into(),
        solver: plan.solver.map(Into::into),
        parameters: p.clone(),
        goal,
        target_cells: target,
        cell_m,
        candidates,
        elements,
        sensors: chosen
            .iter()
            .enumerate()
            .map(|(i, (g, q))| GroundSensor {
                label: labels[i].clone(),
                model: models[*g].clone(),
                pose: *q,
                covered_cells: per[i].len(),
                mast: mast_of[i],
            })
            .collect(),
        masts: masts.clone(),
        count: chosen.len(),
        cost: plan.cost,
        cost_lower_bound: plan.bound,
        gap: plan.gap,
        optimal: plan.optimal,
        coverage,
        overlap_factor: overlap,
        overlap_of_covered,
        nearest_miss: plan.nearest_miss.as_ref().map(|m| GroundNearestMiss {
            count: m.chosen.len(),
            cost: m.cost,
            coverage: m.value as f64 / target as f64,
        }),
        robustness: RobustnessOut::new(&robust, &labels),
        elapsed_s: seconds,
    };
    crate::fsutil::write_file(&out.join("result.json"), to_json_file(&result)?.as_bytes())?;
    // How near a cheaper selection came: what one sensor fewer gives up, when none reaches
    // the goal.
    let miss = plan.nearest_miss.as_ref().map(|m| {
        format!(
            "the nearest cheaper selection found: {} sensors (cost {:.2}) cover {:.1} %, short of the goal",
            m.chosen.len(),
            m.cost,
            100.0 * m.value as f64 / target as f64
        )
    });
    let t = ground_table(&result.sensors);
    let beams: Vec<Beams> = models
        .iter()
        .map(|m| super::report::beams_of(sc, m))
        .collect::<Result<_>>()?;
    let rep = ground_report(
        sc,
        &chosen,
        &models,
        &per,
        &mast_of,
        cell_m,
        &beams,
        format!("optimize {} ({})", sc.path.display(), method_name(method)),
        vec![
            why.to_string(),
            format!(
                "{} on {} cover {:.1} % of the {} target cells (goal {:.0} %), overlap factor {:.2}",
                super::text::counted(chosen.len(), "sensor", "sensors"),
                super::text::counted(masts.len(), "mast", "masts"),
                100.0 * coverage,
                target,
                100.0 * goal,
                overlap
            ),
            format!(
                "no cover of the {} candidates costs less than {:.2} (gap {:.2} %{})",
                thousands(candidates),
                plan.bound,
                100.0 * plan.gap,
                if plan.optimal { ", proven optimal" } else { "" }
            ),
        ]
        .into_iter()
        .chain(miss.clone())
        .collect(),
    );
    let said = super::report::write_and_say(ctx, out, sc, space, &rep)?;
    let summary = format!(
        "{why}\n{}\n{} on {} cover {:.1} % of the target (goal {:.0} %, overlap factor {:.2}); no cover of the {} candidates costs less than {:.2} (gap {:.2} %{})\n{}wrote {}\n{said}",
        t.render(),
        super::text::counted(chosen.len(), "sensor", "sensors"),
        super::text::counted(masts.len(), "mast", "masts"),
        100.0 * coverage,
        100.0 * goal,
        overlap,
        thousands(candidates),
        plan.bound,
        100.0 * plan.gap,
        if plan.optimal { ", proven optimal" } else { "" },
        miss.map(|m| format!("{m}\n")).unwrap_or_default(),
        out.join("result.json").display()
    );
    done(&summary, Outcome::GroundCover(Box::new(result)))
}

/// Whether the scenario asks for ground coverage (AutoSCOOP) rather than LO.
pub(super) fn is_ground(sc: &Scenario) -> bool {
    sc.plan.kind == crate::scenario::ObjectiveKind::GroundCoverage
}
