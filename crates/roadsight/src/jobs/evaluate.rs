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
use crate::objective::{Beams, Evaluator};
use crate::scenario::{self, Scenario};
use crate::sensor::{self, Pose, SensorModel};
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

pub(crate) fn threads() -> usize {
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

/// The scenario's fixed sensors, prepared for walking.
pub(crate) struct Fixed {
    pub(crate) labels: Vec<String>,
    pub(crate) models: Vec<String>,
    pub(crate) beams: Vec<Beams>,
    pub(crate) poses: Vec<Pose>,
}

pub(crate) fn fixed_sensors(sc: &Scenario, space: &OccupancySpace) -> Result<Fixed> {
    let fixed = sc.fixed_sensors(space)?;
    let mut f = Fixed {
        labels: Vec::new(),
        models: Vec::new(),
        beams: Vec::new(),
        poses: Vec::new(),
    };
    for (_, s, p) in fixed {
        f.labels.push(s.label.clone());
        f.models.push(s.model.name.clone());
        f.beams.push(Beams::new(&s.model));
        f.poses.push(p);
    }
    Ok(f)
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
    let (points_inside, points_outside) = space.point_counts();
    SpaceInfo {
        scenario: sc.path.clone(),
        map: sc.map_path.clone(),
        traversal: sc.traversal.name().to_string(),
        metric: sc.metric.name().to_string(),
        grid: space.dims(),
        voxel_m: space.voxel_m(),
        space_min: space.spec().min,
        space_max: space.grid_max(),
        voxels: space.voxel_count(),
        weighted_voxels: space.weighted_count(),
        points_inside,
        points_outside,
        threads: threads(),
    }
}

/// `roadsight evaluate`: the scenario's fixed sensors scored alone and together; with `out`,
/// `result.json` and the report there.
///
/// # Errors
/// Bad input (no fixed sensor, a map that does not load), or a file that cannot be written.
pub fn evaluate(sc: &Scenario, out: Option<&Path>, ctx: &Ctx<'_>) -> Result<Output> {
    let limit = ctx.limit_bytes;
    let (space, load_ms) = load(sc, limit)?;
    let f = fixed_sensors(sc, &space)?;
    if f.beams.is_empty() {
        return Err(Error::Input(format!(
            "{}: no sensor has a fixed `pose`; add a [[sensors]] entry with `model` and `pose`",
            sc.path.display()
        )));
    }
    let model = super::traffic::load(sc, &space)?;
    let eval = Evaluator::new(&space, sc.traversal, sc.metric.static_part());
    let placed: Vec<(&Beams, Pose)> = f.beams.iter().zip(&f.poses).map(|(b, p)| (b, *p)).collect();
    let t = Instant::now();
    let r = eval.evaluate(&placed);
    let traffic = model
        .as_ref()
        .map(|m| super::traffic::summarize(sc, &space, m, &placed));
    let elapsed_ms = t.elapsed().as_secs_f64() * 1e3;
    let mut said = String::new();
    if let Some(out) = out {
        super::create_dir(out)?;
        let file = EvaluateFile {
            space: space_info(sc, &space),
            lo: r.total,
            sensors: (0..f.beams.len())
                .map(|i| EvaluateFileSensor {
                    label: f.labels[i].clone(),
                    model: f.models[i].clone(),
                    pose: f.poses[i],
                    alone: r.alone[i],
                    gain: r.gain[i],
                })
                .collect(),
            traffic: traffic.clone(),
        };
        crate::fsutil::write_file(&out.join("result.json"), to_json_file(&file)?.as_bytes())?;
        let name = metric_title(sc.metric);
        let rep = super::report::Report {
            title: format!("evaluate {}", sc.path.display()),
            summary: vec![format!(
                "{name} {} of {} voxels ({:.2} %), {} sensors",
                thousands(r.total),
                thousands(space.voxel_count()),
                percent(r.total, &space),
                f.beams.len()
            )],
            sensors: super::report::scored(
                sc,
                (0..f.beams.len())
                    .map(|i| (f.labels[i].as_str(), f.models[i].as_str(), f.poses[i])),
                &r.alone,
                &r.gain,
                &f.beams,
            ),
            series: Vec::new(),
            value_name: name,
            axes: ["generation", name],
            extra_html: String::new(),
        };
        said = super::report::write_and_say(ctx, out, sc, &space, &rep)?;
    }
    let result = Outcome::Evaluate(Box::new(EvaluateRun {
        space: space_info(sc, &space),
        lo: r.total,
        lo_percent: percent(r.total, &space),
        sensors: (0..f.beams.len())
            .map(|i| EvaluatedSensor {
                label: f.labels[i].clone(),
                model: f.models[i].clone(),
                pose: f.poses[i],
                lo: r.alone[i],
                lo_percent: percent(r.alone[i], &space),
                gain: r.gain[i],
            })
            .collect(),
        traffic: traffic.clone(),
        load_ms,
        elapsed_ms,
    }));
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
    for i in 0..f.beams.len() {
        let p = f.poses[i];
        let mut row = vec![f.labels[i].clone(), f.models[i].clone()];
        row.extend(pose_cells(&p));
        row.extend([
            thousands(r.alone[i]),
            format!("{:.3}", percent(r.alone[i], &space)),
            thousands(r.gain[i]),
        ]);
        t.row(row);
    }
    t.row(vec![
        "all together".into(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        thousands(r.total),
        format!("{:.3}", percent(r.total, &space)),
        String::new(),
    ]);
    s += &t.render();
    if let Some(tr) = &traffic {
        s.push('\n');
        s += &tr.lines();
    }
    s += &format!(
        "\nmap read and voxelised in {load_ms:.0} ms, sensors walked in {elapsed_ms:.1} ms\n{said}"
    );
    done(&s, result)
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
    let (space, load_ms) = load(sc, limit)?;
    for (line, p) in &lines {
        scenario::check_inside(&space, p, &format!("{}, line {line}", poses_path.display()))?;
    }
    let f = fixed_sensors(sc, &space)?;
    let users = super::traffic::load(sc, &space)?;
    let eval = Evaluator::new(&space, sc.traversal, sc.metric).with_traffic(users.as_ref());
    let placed: Vec<(&Beams, Pose)> = f.beams.iter().zip(&f.poses).map(|(b, p)| (b, *p)).collect();
    let fixed = eval.union_of(&placed);
    let base = fixed.value;
    let beams = Beams::new(&model);
    let t = Instant::now();
    let scores = eval.score_all(&fixed, &beams, &poses);
    let elapsed_ms = t.elapsed().as_secs_f64() * 1e3;
    let ms_per_pose = elapsed_ms / poses.len() as f64;
    let result = Outcome::Poses(Box::new(PosesRun {
        space: space_info(sc, &space),
        model: model.name.clone(),
        fixed_lo: base,
        fixed_sensors: f.labels.clone(),
        results: poses
            .iter()
            .zip(&scores)
            .map(|(p, s)| PoseScore {
                pose: *p,
                lo: s.total,
                lo_percent: percent(s.total, &space),
                alone: s.alone,
                gain: s.gain,
            })
            .collect(),
        poses: poses.len(),
        load_ms,
        elapsed_ms,
        ms_per_pose,
    }));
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
            f.beams.len(),
            thousands(base),
            t.render(),
            ms_per_pose,
            threads()
        ),
        result,
    )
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
