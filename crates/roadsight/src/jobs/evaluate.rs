//! The jobs that read and score: `inspect` a map, list the `sensors`, `evaluate` a scenario's
//! sensors, score candidate poses (`evaluate_poses`), `generate` the synthetic site.

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::outputs::{
    Bounds, ClassCount, EvaluateFile, EvaluateFileSensor, EvaluateRun, EvaluatedSensor, MapSummary,
    Outcome, PoseScore, PosesRun, PresetSummary, SpaceInfo, Written, to_json_file,
};
use super::text::{Table, metric_title, pose_cells, thousands};
use super::{Ctx, Output, done};
use crate::grid::OccupancySpace;
use crate::map;
use crate::objective::{Beams, Evaluator, Metric};
use crate::raycast::Traversal;
use crate::scenario::{self, Scenario};
use crate::sensor::{self, Pose, SensorModel};
use crate::traffic::TrafficModel;
use crate::{Error, Result};

/// The bytes of `path`, a file `--resume` continues from (a checkpoint or a journal).
///
/// # Errors
/// [`Error::Input`] naming the file when it cannot be read.
pub fn read_to_resume(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| {
        Error::Input(format!(
            "--resume: {}; run without --resume to start afresh",
            Error::io(path, e)
        ))
    })
}

/// The worker threads the jobs run on (rayon's pool: one per core, or `RAYON_NUM_THREADS`).
pub fn threads() -> usize {
    rayon::current_num_threads()
}

/// `roadsight inspect`: a map's format, points, bounds, CRS, units and classes.
///
/// # Errors
/// When the map cannot be read.
pub fn inspect(path: &Path) -> Result<Output> {
    let cloud = map::read_map(path)?;
    let b = cloud.bounds();
    let classes = cloud.classification.as_ref().map(|c| {
        let mut counts = [0usize; 256];
        for &k in c {
            counts[k as usize] += 1;
        }
        counts
            .iter()
            .enumerate()
            .filter(|(_, n)| **n > 0)
            .map(|(k, n)| (k, *n))
            .collect::<Vec<_>>()
    });
    let result = Outcome::Inspect(Box::new(MapSummary {
        path: cloud.info.path.clone(),
        format: cloud.info.format.name().to_string(),
        variant: cloud.info.variant.clone(),
        points: cloud.points.len(),
        bounds: Bounds {
            min: b.min,
            max: b.max,
        },
        crs: cloud.info.crs.clone(),
        units: cloud.info.units.clone(),
        classes: classes.as_ref().map(|c| {
            c.iter()
                .map(|&(class, points)| ClassCount { class, points })
                .collect()
        }),
    }));
    let mut s = String::new();
    s += &format!("file     {}\n", path.display());
    s += &format!(
        "format   {} ({})\n",
        cloud.info.format.name(),
        cloud.info.variant
    );
    s += &format!("points   {}\n", thousands(cloud.points.len()));
    s += &format!("min      {:.3} {:.3} {:.3}\n", b.min[0], b.min[1], b.min[2]);
    s += &format!("max      {:.3} {:.3} {:.3}\n", b.max[0], b.max[1], b.max[2]);
    s += &format!(
        "size     {:.3} x {:.3} x {:.3}\n",
        b.max[0] - b.min[0],
        b.max[1] - b.min[1],
        b.max[2] - b.min[2]
    );
    let crs = cloud
        .info
        .crs
        .as_deref()
        .unwrap_or("not stated in the file");
    let crs_line = crs.lines().next().unwrap_or(crs);
    let crs_short: String = crs_line.chars().take(100).collect();
    s += &format!(
        "crs      {}{}\n",
        crs_short,
        if crs_short.len() < crs.len() {
            " ..."
        } else {
            ""
        }
    );
    s += &format!(
        "units    {}\n",
        cloud
            .info
            .units
            .as_deref()
            .unwrap_or("not stated (roadsight assumes metres)")
    );
    if let Some(c) = classes {
        let list: Vec<String> = c
            .iter()
            .map(|(k, n)| format!("{k}: {}", thousands(*n)))
            .collect();
        s += &format!("classes  {}\n", list.join(", "));
    }
    done(&s, result)
}

/// `roadsight sensors`: the preset catalogue.
///
/// # Errors
/// When a preset does not parse (a bug).
pub fn sensors() -> Result<Output> {
    let all = sensor::presets()?;
    let result = Outcome::Sensors(
        all.iter()
            .map(|m| PresetSummary {
                name: m.name.clone(),
                kind: m.kind_name().to_string(),
                vendor: m.vendor.clone(),
                channels: m.channels(),
                vertical_span_deg: m.vertical_span_deg(),
                range_m: m.range_m,
                min_range_m: m.min_range_m,
                beams_per_revolution: m.beams_per_revolution(),
                source: m.source.clone(),
            })
            .collect(),
    );
    let mut t = Table::new(&[
        "preset",
        "kind",
        "vendor",
        "channels",
        "vertical deg",
        "range m",
        "beams/rev",
    ]);
    for m in &all {
        let [lo, hi] = m.vertical_span_deg();
        t.row(vec![
            m.name.clone(),
            m.kind_name().into(),
            m.vendor.clone().unwrap_or_else(|| "-".into()),
            m.channels().to_string(),
            format!("{lo:.2} .. {hi:.2}"),
            format!("{}", m.range_m),
            thousands(m.beams_per_revolution()),
        ]);
    }
    done(
        &format!(
            "{}\nA custom sensor is a TOML file of the same shape: `model_file = \"my-lidar.toml\"` in a scenario.\n",
            t.render()
        ),
        result,
    )
}

/// The scenario's fixed sensors (those with a `pose`), prepared for walking and checked to
/// stand inside `space`.
pub(crate) fn fixed_sensors(sc: &Scenario, space: &OccupancySpace) -> Result<Vec<Placed>> {
    Ok(sc
        .fixed_sensors(space)?
        .into_iter()
        .map(|(_, s, p)| Placed::new(s.label.clone(), &s.model, p))
        .collect())
}

/// `n` voxels as a percentage of the space.
pub fn percent(n: usize, space: &OccupancySpace) -> f64 {
    100.0 * n as f64 / space.voxel_count() as f64
}

/// The scenario's occupancy space within `limit` bytes, and the milliseconds it took.
///
/// # Errors
/// When the map does not load or the space does not fit, naming the scenario.
pub fn load(sc: &Scenario, limit: u64) -> Result<(OccupancySpace, f64)> {
    let t = Instant::now();
    let (_cloud, space) = sc
        .load_space(threads(), limit)
        .map_err(|e| e.context(format!("scenario {}", sc.path.display())))?;
    Ok((space, t.elapsed().as_secs_f64() * 1e3))
}

pub(crate) fn space_info(sc: &Scenario, space: &OccupancySpace) -> SpaceInfo {
    describe(space, &sc.path, &sc.map_path, sc.traversal, sc.metric)
}

fn describe(
    space: &OccupancySpace,
    scenario: &Path,
    map: &Path,
    traversal: Traversal,
    metric: Metric,
) -> SpaceInfo {
    let (points_inside, points_outside) = space.point_counts();
    SpaceInfo {
        scenario: scenario.to_path_buf(),
        space: super::outputs::SpaceHeader {
            map: map.to_path_buf(),
            grid: space.dims(),
            voxel_m: space.voxel_m(),
            traversal: traversal.name().to_string(),
            metric: metric.name().to_string(),
        },
        space_min: space.spec().min,
        space_max: space.grid_max(),
        voxels: space.voxel_count(),
        weighted_voxels: space.weighted_count(),
        points_inside,
        points_outside,
        threads: threads(),
    }
}

/// A sensor placed for scoring: its label, its model's name, its beams and its pose.
#[derive(Debug, Clone)]
pub struct Placed {
    /// Its label (`reference`, `GA #1`, ...).
    pub label: String,
    /// Its model's name.
    pub model: String,
    /// Its beams.
    pub beams: Beams,
    /// Its pose.
    pub pose: Pose,
}

impl Placed {
    /// `model` at `pose`, labelled `label`.
    pub fn new(label: impl Into<String>, model: &SensorModel, pose: Pose) -> Placed {
        Placed {
            label: label.into(),
            model: model.name.clone(),
            beams: Beams::new(model),
            pose,
        }
    }
}

fn pairs(sensors: &[Placed]) -> Vec<(&Beams, Pose)> {
    sensors.iter().map(|s| (&s.beams, s.pose)).collect()
}

/// An occupancy space and what scores in it: the traversal, the metric, the road users and the
/// scenario it came from. `evaluate`, `evaluate --poses` and the Python package's `Space` score
/// through it, so they give the same numbers and the same JSON.
pub struct Scoring {
    /// The occupancy space.
    pub space: OccupancySpace,
    /// How beams are walked.
    pub traversal: Traversal,
    /// What they count.
    pub metric: Metric,
    /// The road users (`[traffic]`), for the traffic metrics and the `traffic` block.
    pub traffic: Option<TrafficModel>,
    /// The scenario the space was built from, if any.
    pub scenario: Option<Scenario>,
    /// The map file (empty for a space built from points in memory).
    pub map: PathBuf,
    /// Milliseconds to read and voxelise the map.
    pub load_ms: f64,
}

impl Scoring {
    /// The scenario's space, metric and road users, within `limit` bytes.
    ///
    /// # Errors
    /// When the map or the road users do not load, or the space does not fit.
    pub fn load(sc: &Scenario, limit: u64) -> Result<Scoring> {
        let (space, load_ms) = load(sc, limit)?;
        let traffic = super::traffic::load(sc, &space)?;
        Ok(Scoring {
            space,
            traversal: sc.traversal,
            metric: sc.metric,
            traffic,
            scenario: Some(sc.clone()),
            map: sc.map_path.clone(),
            load_ms,
        })
    }

    /// A space of its own (no scenario, no road users), scored by `traversal` and `metric`.
    ///
    /// # Errors
    /// [`Error::InvalidField`] naming `metric` for a traffic metric, which needs `[traffic]`.
    pub fn of_space(
        space: OccupancySpace,
        traversal: Traversal,
        metric: Metric,
        map: PathBuf,
    ) -> Result<Scoring> {
        let s = Scoring {
            space,
            traversal,
            metric: Metric::Lo,
            traffic: None,
            scenario: None,
            map,
            load_ms: 0.0,
        };
        s.check_metric(metric)?;
        Ok(Scoring { metric, ..s })
    }

    /// Refuses a traffic metric without road users.
    ///
    /// # Errors
    /// [`Error::InvalidField`] naming `metric`.
    pub fn check_metric(&self, metric: Metric) -> Result<()> {
        if metric.needs_traffic() && self.traffic.is_none() {
            return Err(Error::field(
                "metric",
                format!(
                    "\"{}\" scores road users, and this space has none: load it from a scenario with a [traffic] table",
                    metric.name()
                ),
            ));
        }
        Ok(())
    }

    /// What the first keys of every scored JSON say about the space.
    pub fn info(&self) -> SpaceInfo {
        let scenario = self.scenario.as_ref().map(|s| s.path.as_path());
        describe(
            &self.space,
            scenario.unwrap_or(Path::new("")),
            &self.map,
            self.traversal,
            self.metric,
        )
    }

    /// An evaluator of `metric` (with the road users).
    pub fn evaluator(&self, metric: Metric) -> Evaluator<'_> {
        Evaluator::new(&self.space, self.traversal, metric).with_traffic(self.traffic.as_ref())
    }

    /// The scenario's fixed sensors (those with a `pose`), checked to stand inside the space.
    ///
    /// # Errors
    /// A sensor outside the space, naming its entry.
    pub fn fixed(&self) -> Result<Vec<Placed>> {
        match &self.scenario {
            Some(sc) => fixed_sensors(sc, &self.space),
            None => Ok(Vec::new()),
        }
    }

    /// `sensors` scored alone and together (the static part of the metric, and the road users
    /// seen when there are any): what `roadsight evaluate --json` prints.
    pub fn evaluate(&self, sensors: &[Placed]) -> EvaluateRun {
        let placed = pairs(sensors);
        let t = Instant::now();
        let r = self.evaluator(self.metric.static_part()).evaluate(&placed);
        let traffic = self.traffic.as_ref().map(|m| {
            super::traffic::summarize(
                self.traversal,
                self.scenario.as_ref(),
                &self.space,
                m,
                &placed,
            )
        });
        let elapsed_ms = t.elapsed().as_secs_f64() * 1e3;
        let space = &self.space;
        EvaluateRun {
            space: self.info(),
            lo: r.total,
            lo_percent: percent(r.total, space),
            sensors: sensors
                .iter()
                .enumerate()
                .map(|(i, s)| EvaluatedSensor {
                    label: s.label.clone(),
                    model: s.model.clone(),
                    pose: s.pose,
                    lo: r.alone[i],
                    lo_percent: percent(r.alone[i], space),
                    gain: r.gain[i],
                })
                .collect(),
            traffic,
            load_ms: self.load_ms,
            elapsed_ms,
        }
    }

    /// Each of `poses` of `beams` scored on its own beside `fixed` under `metric`, in parallel
    /// (the result does not depend on the thread count): the value of `fixed` and each pose's
    /// score. What `roadsight evaluate --poses` and the Python package's `score_poses` run.
    ///
    /// # Errors
    /// [`Error::InvalidField`] for a traffic metric without road users, or a pose outside the
    /// space (`where_(i)` names pose `i`).
    pub fn score_poses(
        &self,
        metric: Metric,
        fixed: &[Placed],
        beams: &Beams,
        poses: &[Pose],
        where_: impl Fn(usize) -> String,
    ) -> Result<(usize, Vec<crate::objective::PoseScore>)> {
        self.check_metric(metric)?;
        for (i, p) in poses.iter().enumerate() {
            scenario::check_inside(&self.space, p, &where_(i))?;
        }
        let eval = self.evaluator(metric);
        let base = eval.union_of(&pairs(fixed));
        let scores = eval.score_all(&base, beams, poses);
        Ok((base.value, scores))
    }

    /// The voxels `sensors` cover together (LO's voxels, or the hits for `surface`).
    pub fn covered(&self, sensors: &[Placed]) -> crate::grid::BitGrid {
        self.evaluator(self.metric.static_part())
            .union_of(&pairs(sensors))
            .voxels
    }
}

/// `roadsight evaluate`: the scenario's fixed sensors scored alone and together; with `out`,
/// `result.json` and the report there.
///
/// # Errors
/// Bad input (no fixed sensor, a map that does not load), or a file that cannot be written.
pub fn evaluate(sc: &Scenario, out: Option<&Path>, ctx: &Ctx<'_>) -> Result<Output> {
    let scoring = Scoring::load(sc, ctx.limit_bytes)?;
    let fixed = scoring.fixed()?;
    if fixed.is_empty() {
        return Err(Error::Input(format!(
            "{}: no sensor has a fixed `pose`; add a [[sensors]] entry with `model` and `pose`",
            sc.path.display()
        )));
    }
    let run = scoring.evaluate(&fixed);
    let space = &scoring.space;
    let mut said = String::new();
    if let Some(out) = out {
        super::create_dir(out)?;
        let file = EvaluateFile {
            space: run.space.clone(),
            lo: run.lo,
            sensors: run
                .sensors
                .iter()
                .map(|s| EvaluateFileSensor {
                    label: s.label.clone(),
                    model: s.model.clone(),
                    pose: s.pose,
                    alone: s.lo,
                    gain: s.gain,
                })
                .collect(),
            traffic: run.traffic.clone(),
        };
        crate::fsutil::write_file(&out.join("result.json"), to_json_file(&file)?.as_bytes())?;
        let name = metric_title(sc.metric);
        let alone: Vec<usize> = run.sensors.iter().map(|s| s.lo).collect();
        let gain: Vec<usize> = run.sensors.iter().map(|s| s.gain).collect();
        let beams: Vec<Beams> = fixed.iter().map(|s| s.beams.clone()).collect();
        let rep = super::report::Report {
            title: format!("evaluate {}", sc.path.display()),
            summary: vec![format!(
                "{name} {} of {} voxels ({:.2} %), {}",
                thousands(run.lo),
                thousands(space.voxel_count()),
                run.lo_percent,
                super::text::counted(fixed.len(), "sensor", "sensors")
            )],
            sensors: super::report::scored(
                sc,
                fixed
                    .iter()
                    .map(|s| (s.label.as_str(), s.model.as_str(), s.pose)),
                &alone,
                &gain,
                &beams,
            ),
            series: Vec::new(),
            value_name: name,
            axes: ["generation", name],
            extra_html: String::new(),
        };
        said = super::report::write_and_say(ctx, out, sc, space, &rep)?;
    }
    let (load_ms, elapsed_ms) = (run.load_ms, run.elapsed_ms);
    let [w, d, h] = space.dims();
    let (inside, outside) = space.point_counts();
    let name = metric_title(sc.metric);
    let mut s = format!(
        "space    {w} x {d} x {h} voxels of {} m ({} voxels), {} weighted\n\
         points   {} inside, {} outside the space\n\
         walk     {}, metric {}\n\n",
        space.voxel_m(),
        thousands(space.voxel_count()),
        thousands(space.weighted_count()),
        thousands(inside),
        thousands(outside),
        sc.traversal.name(),
        sc.metric.name(),
    );
    let mut t = Table::new(&[
        "sensor", "model", "x", "y", "z", "roll", "pitch", "yaw", name, "%", "gain",
    ]);
    for e in &run.sensors {
        let mut row = vec![e.label.clone(), e.model.clone()];
        row.extend(pose_cells(&e.pose));
        row.extend([
            thousands(e.lo),
            format!("{:.3}", e.lo_percent),
            thousands(e.gain),
        ]);
        t.row(row);
    }
    let mut last = vec!["all together".to_string()];
    last.extend(std::iter::repeat_n(String::new(), 7));
    last.extend([
        thousands(run.lo),
        format!("{:.3}", run.lo_percent),
        String::new(),
    ]);
    t.row(last);
    s += &t.render();
    if let Some(tr) = &run.traffic {
        s.push('\n');
        s += &tr.lines();
    }
    s += &format!(
        "\nmap read and voxelised in {load_ms:.0} ms, sensors walked in {elapsed_ms:.1} ms\n{said}"
    );
    done(&s, Outcome::Evaluate(Box::new(run)))
}

fn candidate_model(sc: &Scenario, model: Option<&str>) -> Result<SensorModel> {
    match model {
        Some(m) if m.ends_with(".toml") => Ok(SensorModel::from_file(m)?),
        Some(m) => Ok(sensor::preset(m)?),
        None => sc.sensors.first().map(|s| s.model.clone()).ok_or_else(|| {
            Error::Input("--poses needs --model or a scenario with a sensor".into())
        }),
    }
}

/// `roadsight evaluate --poses`: each candidate pose of a CSV scored beside the fixed sensors.
///
/// # Errors
/// Bad input (the CSV, a pose outside the space, the model), or a map that does not load.
pub fn evaluate_poses(
    sc: &Scenario,
    poses_path: &PathBuf,
    model: Option<&str>,
    limit: u64,
) -> Result<Output> {
    let lines = scenario::read_poses_csv_lines(poses_path)?;
    let poses: Vec<Pose> = lines.iter().map(|(_, p)| *p).collect();
    let model = candidate_model(sc, model)?;
    let scoring = Scoring::load(sc, limit)?;
    let fixed = scoring.fixed()?;
    let beams = Beams::new(&model);
    let t = Instant::now();
    let (base, scores) = scoring.score_poses(sc.metric, &fixed, &beams, &poses, |i| {
        format!("{}, line {}", poses_path.display(), lines[i].0)
    })?;
    let elapsed_ms = t.elapsed().as_secs_f64() * 1e3;
    let result = Outcome::Poses(Box::new(poses_run(
        &scoring,
        &model.name,
        base,
        &fixed,
        &poses,
        &scores,
        elapsed_ms,
    )));
    let name = metric_title(sc.metric);
    let mut t = Table::new(&[
        "#", "x", "y", "z", "roll", "pitch", "yaw", name, "alone", "gain",
    ]);
    for (i, (p, s)) in poses.iter().zip(&scores).enumerate() {
        let mut row = vec![(i + 1).to_string()];
        row.extend(pose_cells(p));
        row.extend([thousands(s.total), thousands(s.alone), thousands(s.gain)]);
        t.row(row);
    }
    done(
        &format!(
            "{} candidate {} poses beside {} fixed sensor(s) ({name} {}):\n\n{}\n{:.2} ms per pose on {} thread(s)\n",
            poses.len(),
            model.name,
            fixed.len(),
            thousands(base),
            t.render(),
            elapsed_ms / poses.len() as f64,
            threads()
        ),
        result,
    )
}

/// What `evaluate --poses --json` prints of `scores`, the scores of `poses` of `model` beside
/// `fixed` (of value `base`), scored in `elapsed_ms`.
pub fn poses_run(
    scoring: &Scoring,
    model: &str,
    base: usize,
    fixed: &[Placed],
    poses: &[Pose],
    scores: &[crate::objective::PoseScore],
    elapsed_ms: f64,
) -> PosesRun {
    let space = &scoring.space;
    PosesRun {
        space: scoring.info(),
        model: model.to_string(),
        fixed_lo: base,
        fixed_sensors: fixed.iter().map(|s| s.label.clone()).collect(),
        results: poses
            .iter()
            .zip(scores)
            .map(|(p, s)| PoseScore {
                pose: *p,
                lo: s.total,
                lo_percent: percent(s.total, space),
                alone: s.alone,
                gain: s.gain,
            })
            .collect(),
        poses: poses.len(),
        load_ms: scoring.load_ms,
        elapsed_ms,
        ms_per_pose: elapsed_ms / poses.len() as f64,
    }
}

/// `roadsight generate intersection`: the synthetic intersection as a map file.
///
/// # Errors
/// When the file cannot be written.
pub fn generate(seed: u64, out: &Path, ctx: &Ctx<'_>) -> Result<Output> {
    let site = crate::synth::intersection(seed);
    map::write_map(out, &site.points, Some(&site.classification))?;
    ctx.observer.note(&format!(
        "wrote {} points of the synthetic intersection (seed {seed}) to {}",
        thousands(site.points.len()),
        out.display()
    ));
    done(
        "",
        Outcome::Written(Written {
            files: vec![out.to_path_buf()],
        }),
    )
}
