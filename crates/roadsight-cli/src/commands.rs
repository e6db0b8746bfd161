//! The subcommands: validate arguments into library types, run, print.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use roadsight::grid::OccupancySpace;
use roadsight::map;
use roadsight::objective::{Beams, Evaluator, Metric};
use roadsight::raycast::Traversal;
use roadsight::scenario::{self, Scenario};
use roadsight::sensor::{self, Pose, SensorModel};
use serde_json::json;

use crate::args::{Cli, Command, GenerateSite, MethodArg, MetricArg, SiteSource, TraversalArg};
use crate::output::{Table, pose_cells, thousands};
use roadsight::placement::Method;

/// Bad input found by the binary itself (exit code 2).
#[derive(Debug)]
pub struct BadInput(pub String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// The bytes of `path`, a file `--resume` continues from (a checkpoint or a journal).
///
/// # Errors
/// [`BadInput`] naming the file when it cannot be read.
pub fn read_to_resume(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| {
        BadInput(format!(
            "--resume: cannot read {}: {e}; run without --resume to start afresh",
            path.display()
        ))
        .into()
    })
}

/// The sample site and its scenario, compiled into the binary so `demo` runs anywhere.
/// The real sample site: a signal-controlled intersection of central Helsinki built from
/// OpenStreetMap (ODbL), with its poles.
const HELSINKI: [(&str, &[u8]); 7] = [
    (
        "kim.toml",
        include_bytes!("../../../examples/helsinki/kim.toml"),
    ),
    (
        "autoscoop.toml",
        include_bytes!("../../../examples/helsinki/autoscoop.toml"),
    ),
    (
        "roads-centre.geojson",
        include_bytes!("../../../examples/helsinki/roads-centre.geojson"),
    ),
    (
        "site.laz",
        include_bytes!("../../../examples/helsinki/site.laz"),
    ),
    (
        "scenario.toml",
        include_bytes!("../../../examples/helsinki/scenario.toml"),
    ),
    (
        "poles.csv",
        include_bytes!("../../../examples/helsinki/poles.csv"),
    ),
    (
        "roads.geojson",
        include_bytes!("../../../examples/helsinki/roads.geojson"),
    ),
];

/// The GA budget of the demo: small, so it runs in seconds (the paper's is 100 x 300).
const DEMO_POPULATION: usize = 24;
const DEMO_GENERATIONS: usize = 12;

/// Runs one command.
pub fn run(cli: Cli) -> Result<()> {
    let limit = cli.max_memory_mb.saturating_mul(1 << 20);
    match cli.command {
        Command::Inspect { map, json } => inspect(&map, json),
        Command::Sensors { json } => sensors(json),
        Command::Evaluate {
            scenario,
            json,
            poses,
            model,
            traversal,
            metric,
            out,
        } => {
            let mut sc = Scenario::from_file(&scenario)?;
            if let Some(t) = traversal {
                sc.traversal = match t {
                    TraversalArg::Exact => Traversal::Exact,
                    TraversalArg::Bresenham => Traversal::Bresenham,
                };
            }
            if let Some(m) = metric {
                sc.metric = match m {
                    MetricArg::Lo => Metric::Lo,
                    MetricArg::Surface => Metric::Surface,
                };
            }
            match (poses, out) {
                (None, out) => evaluate(&sc, json, out.as_deref(), limit),
                (Some(p), None) => evaluate_poses(&sc, &p, model.as_deref(), json, limit),
                (Some(_), Some(_)) => Err(BadInput(
                    "--out writes the report of the scenario's own sensors; run it without --poses"
                        .into(),
                )
                .into()),
            }
        }
        Command::Optimize {
            scenario,
            out,
            seed,
            population,
            generations,
            quiet,
            resume,
            stop_after,
            method,
            solver,
            time_limit,
            no_report,
        } => {
            let out = match (out, &resume) {
                (Some(o), Some(Some(r))) if o != *r => {
                    return Err(BadInput(format!(
                        "--out {} and --resume {} name two folders; the resumed run writes where its checkpoint is: give one",
                        o.display(),
                        r.display()
                    ))
                    .into());
                }
                (Some(o), _) => o,
                (None, Some(Some(r))) => r.clone(),
                (None, _) => {
                    return Err(BadInput(
                        "give the output folder: --out DIR, or --resume DIR for a run to continue"
                            .into(),
                    )
                    .into());
                }
            };
            let resume = resume.is_some();
            crate::report::SKIP.store(no_report, std::sync::atomic::Ordering::Relaxed);
            let sc = Scenario::from_file(&scenario)?;
            let kind = sc
                .objective
                .as_ref()
                .and_then(|o| o.get("kind"))
                .and_then(|k| k.as_str());
            let ground = match kind {
                None | Some("lo") => false,
                Some("ground_coverage") => true,
                Some(other) => {
                    return Err(BadInput(format!(
                        "{}: objective.kind = \"{other}\" is not known; use \"lo\" (Kim et al.) or \"ground_coverage\" (AutoSCOOP)",
                        sc.path.display()
                    ))
                    .into());
                }
            };
            let method = match method {
                Some(m) => m,
                None => match sc.optimize.as_ref().and_then(|t| t.get("method")) {
                    None => {
                        if ground {
                            MethodArg::Es
                        } else {
                            MethodArg::Ga
                        }
                    }
                    Some(v) => match v.as_str() {
                        Some("ga") => MethodArg::Ga,
                        Some("es") => MethodArg::Es,
                        Some("greedy") => MethodArg::Greedy,
                        Some("exact") => MethodArg::Exact,
                        Some("auto") => MethodArg::Auto,
                        _ => {
                            return Err(BadInput(format!(
                                "{}: optimize.method = {v} is not known; use one of \"ga\", \"es\", \"greedy\", \"exact\", \"auto\"",
                                sc.path.display()
                            ))
                            .into());
                        }
                    },
                },
            };
            if (resume || stop_after.is_some()) && !matches!(method, MethodArg::Ga | MethodArg::Es)
            {
                return Err(BadInput(
                    "--resume and --stop-after apply to the searches that run for long, ga and es; greedy, exact and auto run to their end (exact: within --time-limit)"
                        .into(),
                )
                .into());
            }
            let placement = |m| {
                crate::placement::optimize(
                    &sc,
                    &out,
                    m,
                    seed,
                    solver.as_deref(),
                    time_limit,
                    quiet,
                    limit,
                )
            };
            match (method, ground) {
                (MethodArg::Ga, false) => {
                    let p = crate::optimize::params(&sc, seed, population, generations)?;
                    crate::optimize::optimize(&sc, &out, &p, quiet, resume, stop_after, limit)
                }
                (MethodArg::Es, true) => crate::optimize::optimize_es(
                    &sc, &out, seed, quiet, resume, stop_after, limit,
                ),
                (MethodArg::Ga, true) | (MethodArg::Es, false) => Err(BadInput(format!(
                    "{}: method ga places lidars for LO (objective kind \"lo\"), method es sensors for ground_coverage; use greedy, exact or auto for either",
                    sc.path.display()
                ))
                .into()),
                (MethodArg::Greedy, _) => placement(Method::Greedy),
                (MethodArg::Exact, _) => placement(Method::Exact),
                (MethodArg::Auto, _) => placement(Method::Auto),
            }
        }
        Command::Sweep {
            scenario,
            crossover,
            mutation,
            seeds,
            population,
            generations,
            out,
        } => {
            let sc = Scenario::from_file(&scenario)?;
            let p = crate::optimize::params(&sc, None, population, generations)?;
            crate::optimize::sweep(&sc, &out, &p, &crossover, &mutation, seeds, limit)
        }
        Command::Compare {
            scenario,
            seeds,
            ga_seeds,
            methods,
            budget,
            population,
            generations,
            quiet,
            resume,
            out,
        } => {
            let sc = Scenario::from_file(&scenario)?;
            let opts = crate::placement::CompareOpts {
                resume,
                population,
                generations,
                seeds,
                ga_seeds: ga_seeds.unwrap_or(seeds),
                methods,
                budget,
                quiet,
                limit,
            };
            crate::placement::compare(&sc, &out, &opts)
        }
        Command::Site {
            source:
                SiteSource::FromOsm {
                    file,
                    center,
                    radius,
                    spacing,
                    voxel,
                    model,
                    count,
                    out,
                },
        } => {
            if count == 0 {
                return Err(BadInput("--count must be at least 1".into()).into());
            }
            let origin = crate::site::parse_center(&center)?;
            crate::site::from_osm(&file, origin, radius, spacing, voxel, &model, count, &out)
        }
        Command::Site {
            source:
                SiteSource::FromMesh {
                    file,
                    spacing,
                    ground,
                    scenario,
                    out,
                },
        } => {
            let source = format!("roadsight site from-mesh {}", file.display());
            let how = crate::site::LocalSite::new(&source, &scenario);
            crate::site::from_mesh(&file, spacing, &ground, &how, &out)
        }
        Command::Site {
            source:
                SiteSource::FromCityjson {
                    file,
                    lod,
                    bbox,
                    spacing,
                    ground,
                    scenario,
                    out,
                },
        } => {
            let source = format!("roadsight site from-cityjson {}", file.display());
            let how = crate::site::LocalSite::new(&source, &scenario);
            crate::site::from_cityjson(&file, lod, bbox.as_deref(), spacing, &ground, &how, &out)
        }
        Command::Generate {
            site: GenerateSite::Intersection { seed, out },
        } => generate(seed, &out),
        Command::Demo { json, out } => demo(json, out.as_deref(), limit),
    }
}

pub fn stdout_text(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}

fn stdout_json(v: &serde_json::Value) -> Result<()> {
    stdout_text(&format!("{}\n", serde_json::to_string_pretty(v)?))
}

fn threads() -> usize {
    rayon::current_num_threads()
}

fn inspect(path: &Path, json: bool) -> Result<()> {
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
    if json {
        return stdout_json(&json!({
            "path": cloud.info.path,
            "format": cloud.info.format.name(),
            "variant": cloud.info.variant,
            "points": cloud.points.len(),
            "bounds": { "min": b.min, "max": b.max },
            "crs": cloud.info.crs,
            "units": cloud.info.units,
            "classes": classes.as_ref().map(|c| c.iter().map(|(k, n)| json!({"class": k, "points": n})).collect::<Vec<_>>()),
        }));
    }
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
    stdout_text(&s)
}

fn sensors(json: bool) -> Result<()> {
    let all = sensor::presets()?;
    if json {
        let v: Vec<_> = all
            .iter()
            .map(|m| {
                json!({
                    "name": m.name,
                    "kind": m.kind_name(),
                    "vendor": m.vendor,
                    "channels": m.channels(),
                    "vertical_span_deg": m.vertical_span_deg(),
                    "range_m": m.range_m,
                    "min_range_m": m.min_range_m,
                    "beams_per_revolution": m.beams_per_revolution(),
                    "source": m.source,
                })
            })
            .collect();
        return stdout_json(&serde_json::Value::Array(v));
    }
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
    stdout_text(&format!(
        "{}\nA custom sensor is a TOML file of the same shape: `model_file = \"my-lidar.toml\"` in a scenario.\n",
        t.render()
    ))
}

/// The scenario's fixed sensors, prepared for walking.
struct Fixed {
    labels: Vec<String>,
    models: Vec<String>,
    beams: Vec<Beams>,
    poses: Vec<Pose>,
}

fn fixed_sensors(sc: &Scenario, space: &OccupancySpace) -> Result<Fixed> {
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

pub fn pose_json(p: &Pose) -> serde_json::Value {
    json!({"x": p.x, "y": p.y, "z": p.z, "roll_deg": p.roll_deg, "pitch_deg": p.pitch_deg, "yaw_deg": p.yaw_deg})
}

pub fn percent(n: usize, space: &OccupancySpace) -> f64 {
    100.0 * n as f64 / space.voxel_count() as f64
}

pub fn load(sc: &Scenario, limit: u64) -> Result<(OccupancySpace, f64)> {
    let t = Instant::now();
    let (_cloud, space) = sc
        .load_space(threads(), limit)
        .with_context(|| format!("scenario {}", sc.path.display()))?;
    Ok((space, t.elapsed().as_secs_f64() * 1e3))
}

fn space_json(sc: &Scenario, space: &OccupancySpace) -> serde_json::Value {
    let (inside, outside) = space.point_counts();
    json!({
        "scenario": sc.path,
        "map": sc.map_path,
        "traversal": sc.traversal.name(),
        "metric": sc.metric.name(),
        "grid": space.dims(),
        "voxel_m": space.voxel_m(),
        "space_min": space.spec().min,
        "space_max": space.grid_max(),
        "voxels": space.voxel_count(),
        "weighted_voxels": space.weighted_count(),
        "points_inside": inside,
        "points_outside": outside,
        "threads": threads(),
    })
}

fn evaluate(sc: &Scenario, json: bool, out: Option<&Path>, limit: u64) -> Result<()> {
    let (space, load_ms) = load(sc, limit)?;
    let f = fixed_sensors(sc, &space)?;
    if f.beams.is_empty() {
        return Err(BadInput(format!(
            "{}: no sensor has a fixed `pose`; add a [[sensors]] entry with `model` and `pose`",
            sc.path.display()
        ))
        .into());
    }
    let eval = Evaluator::new(&space, sc.traversal, sc.metric);
    let placed: Vec<(&Beams, Pose)> = f.beams.iter().zip(&f.poses).map(|(b, p)| (b, *p)).collect();
    let t = Instant::now();
    let r = eval.evaluate(&placed);
    let elapsed_ms = t.elapsed().as_secs_f64() * 1e3;
    let mut said = String::new();
    if let Some(out) = out {
        std::fs::create_dir_all(out)
            .with_context(|| format!("creating the output folder {}", out.display()))?;
        let mut v = space_json(sc, &space);
        v["lo"] = json!(r.total);
        v["sensors"] = json!((0..f.beams.len()).map(|i| json!({"label": f.labels[i], "model": f.models[i], "pose": pose_json(&f.poses[i]), "alone": r.alone[i], "gain": r.gain[i]})).collect::<Vec<_>>());
        roadsight::fsutil::write_file(
            &out.join("result.json"),
            format!("{}\n", serde_json::to_string_pretty(&v)?).as_bytes(),
        )?;
        let name = if sc.metric == Metric::Lo {
            "LO"
        } else {
            "surface"
        };
        let rep = crate::report::Report {
            title: format!("evaluate {}", sc.path.display()),
            summary: vec![format!(
                "{name} {} of {} voxels ({:.2} %), {} sensors",
                thousands(r.total),
                thousands(space.voxel_count()),
                percent(r.total, &space),
                f.beams.len()
            )],
            sensors: crate::report::scored(
                sc,
                (0..f.beams.len())
                    .map(|i| (f.labels[i].as_str(), f.models[i].as_str(), f.poses[i])),
                &r.alone,
                &r.gain,
                &f.beams,
            ),
            series: Vec::new(),
            value_name: name,
            x_name: "generation",
            extra_html: String::new(),
        };
        said = crate::report::write_and_say(out, sc, &space, &rep)?;
    }
    if json {
        let mut v = space_json(sc, &space);
        v["lo"] = json!(r.total);
        v["lo_percent"] = json!(percent(r.total, &space));
        v["sensors"] = json!(
            (0..f.beams.len())
                .map(|i| json!({
                    "label": f.labels[i],
                    "model": f.models[i],
                    "pose": pose_json(&f.poses[i]),
                    "lo": r.alone[i],
                    "lo_percent": percent(r.alone[i], &space),
                    "gain": r.gain[i],
                }))
                .collect::<Vec<_>>()
        );
        v["load_ms"] = json!(load_ms);
        v["elapsed_ms"] = json!(elapsed_ms);
        return stdout_json(&v);
    }
    let [w, d, h] = space.dims();
    let (inside, outside) = space.point_counts();
    let name = if sc.metric == Metric::Lo {
        "LO"
    } else {
        "surface"
    };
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
    s += &format!(
        "\nmap read and voxelised in {load_ms:.0} ms, sensors walked in {elapsed_ms:.1} ms\n{said}"
    );
    stdout_text(&s)
}

fn candidate_model(sc: &Scenario, model: Option<&str>) -> Result<SensorModel> {
    match model {
        Some(m) if m.ends_with(".toml") => Ok(SensorModel::from_file(m)?),
        Some(m) => Ok(sensor::preset(m)?),
        None => sc.sensors.first().map(|s| s.model.clone()).ok_or_else(|| {
            BadInput("--poses needs --model or a scenario with a sensor".into()).into()
        }),
    }
}

fn evaluate_poses(
    sc: &Scenario,
    poses_path: &PathBuf,
    model: Option<&str>,
    json: bool,
    limit: u64,
) -> Result<()> {
    let poses = scenario::read_poses_csv(poses_path)?;
    let model = candidate_model(sc, model)?;
    let (space, load_ms) = load(sc, limit)?;
    for (i, p) in poses.iter().enumerate() {
        scenario::check_inside(
            &space,
            p,
            &format!("{} line of pose {}", poses_path.display(), i + 1),
        )?;
    }
    let f = fixed_sensors(sc, &space)?;
    let eval = Evaluator::new(&space, sc.traversal, sc.metric);
    let placed: Vec<(&Beams, Pose)> = f.beams.iter().zip(&f.poses).map(|(b, p)| (b, *p)).collect();
    let fixed = eval.union_of(&placed);
    let base = fixed.count_ones();
    let beams = Beams::new(&model);
    let t = Instant::now();
    let scores = eval.score_all(&fixed, &beams, &poses);
    let elapsed_ms = t.elapsed().as_secs_f64() * 1e3;
    let ms_per_pose = elapsed_ms / poses.len() as f64;
    if json {
        let mut v = space_json(sc, &space);
        v["model"] = json!(model.name);
        v["fixed_lo"] = json!(base);
        v["fixed_sensors"] = json!(f.labels);
        v["results"] = json!(
            poses
                .iter()
                .zip(&scores)
                .map(|(p, s)| json!({
                    "pose": pose_json(p),
                    "lo": s.total,
                    "lo_percent": percent(s.total, &space),
                    "alone": s.alone,
                    "gain": s.gain,
                }))
                .collect::<Vec<_>>()
        );
        v["poses"] = json!(poses.len());
        v["load_ms"] = json!(load_ms);
        v["elapsed_ms"] = json!(elapsed_ms);
        v["ms_per_pose"] = json!(ms_per_pose);
        return stdout_json(&v);
    }
    let name = if sc.metric == Metric::Lo {
        "LO"
    } else {
        "surface"
    };
    let mut t = Table::new(&[
        "#", "x", "y", "z", "roll", "pitch", "yaw", name, "alone", "gain",
    ]);
    for (i, (p, s)) in poses.iter().zip(&scores).enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            format!("{:.2}", p.x),
            format!("{:.2}", p.y),
            format!("{:.2}", p.z),
            format!("{:.1}", p.roll_deg),
            format!("{:.1}", p.pitch_deg),
            format!("{:.1}", p.yaw_deg),
            thousands(s.total),
            thousands(s.alone),
            thousands(s.gain),
        ]);
    }
    stdout_text(&format!(
        "{} candidate {} poses beside {} fixed sensor(s) ({name} {}):\n\n{}\n{:.2} ms per pose on {} thread(s)\n",
        poses.len(),
        model.name,
        f.beams.len(),
        thousands(base),
        t.render(),
        ms_per_pose,
        threads()
    ))
}

fn generate(seed: u64, out: &Path) -> Result<()> {
    let site = roadsight::synth::intersection(seed);
    map::write_map(out, &site.points, Some(&site.classification))?;
    eprintln!(
        "wrote {} points of the synthetic intersection (seed {seed}) to {}",
        thousands(site.points.len()),
        out.display()
    );
    Ok(())
}

/// Writes the embedded sample site to a private temporary folder, removed on drop.
struct SampleDir(PathBuf);

impl SampleDir {
    fn new() -> Result<SampleDir> {
        let dir = std::env::temp_dir().join(format!("roadsight-demo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        Ok(SampleDir(dir))
    }
}

impl Drop for SampleDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn demo(json: bool, out: Option<&Path>, limit: u64) -> Result<()> {
    let dir = SampleDir::new()?;
    let started = Instant::now();
    // Kim et al.'s question on the real sample site, Helsinki.
    let hel_dir = write_helsinki(&dir.0)?;
    let opt = Scenario::from_file(hel_dir.join("kim.toml"))?;
    let (space, load_ms) = load(&opt, limit)?;
    let f = fixed_sensors(&opt, &space)?;
    if f.beams.is_empty() {
        anyhow::bail!("the Helsinki Kim scenario must hold the fixed reference sensor");
    }
    let eval = Evaluator::new(&space, opt.traversal, opt.metric);
    let vls = Beams::new(&sensor::preset("vls128")?);
    let reference = f.poses[0];
    let cases: Vec<(String, Vec<(&Beams, Pose)>)> = vec![
        (
            "1 x VLS-128 at the reference pose".into(),
            vec![(&vls, reference)],
        ),
        (
            "1 x Pandar40P (reference)".into(),
            vec![(&f.beams[0], reference)],
        ),
    ];
    let mut results: Vec<_> = cases.iter().map(|(_, s)| eval.evaluate(s)).collect();
    // The GA places the added lidars (Kim et al.'s Table 3).
    let mut params =
        crate::optimize::params(&opt, None, Some(DEMO_POPULATION), Some(DEMO_GENERATIONS))?;
    params.seed = 1;
    // At the demo's small budget the paper's exhaustive 2-opt would walk most of the poses
    // (about 10,700 against 600); the demo samples it, as it says.
    params.two_opt = roadsight::optimize::ga::TwoOpt::Sampled;
    let placed = roadsight::optimize::sequential::place(&opt, eval, &params, |_, _, _| {})?;
    let ga_beams: Vec<Beams> = placed
        .iter()
        .map(|p| Beams::new(&opt.sensors[p.index].model))
        .collect();
    let mut ga_cases: Vec<(String, Vec<(&Beams, Pose)>)> = Vec::new();
    for n in 2..=placed.len() {
        ga_cases.push((
            format!("{n} x Pandar40P (reference + {} by the GA)", n - 1),
            ga_beams
                .iter()
                .zip(&placed)
                .take(n)
                .map(|(b, p)| (b, p.pose))
                .collect(),
        ));
    }
    let ga_evaluations: usize = placed
        .iter()
        .filter_map(|p| p.ga.as_ref())
        .map(|g| g.evaluations)
        .sum();
    results.extend(ga_cases.iter().map(|(_, s)| eval.evaluate(s)));
    let cases: Vec<(String, Vec<(&Beams, Pose)>)> = cases.into_iter().chain(ga_cases).collect();
    let autoscoop = demo_autoscoop(&hel_dir, &space)?;
    let (hel_sc, hel) = demo_helsinki(&hel_dir, &space)?;
    let said = match out {
        Some(out) => demo_reports(
            out, &hel_dir, &opt, &space, eval, &placed, &ga_beams, &autoscoop, &hel,
        )?,
        None => String::new(),
    };
    let elapsed_s = started.elapsed().as_secs_f64();
    if json {
        let mut v = space_json(&opt, &space);
        v["site"] = json!("helsinki");
        v["cases"] = json!(cases
            .iter()
            .zip(&results)
            .map(|((name, s), r)| json!({
                "case": name,
                "lo": r.total,
                "lo_percent": percent(r.total, &space),
                "beams": s.iter().map(|(b, _)| b.dirs.len()).sum::<usize>(),
                "sensors": s.iter().zip(&r.gain).map(|((b, p), g)| json!({"model": b.name, "pose": pose_json(p), "gain": g})).collect::<Vec<_>>(),
            }))
            .collect::<Vec<_>>());
        v["load_ms"] = json!(load_ms);
        v["elapsed_s"] = json!(elapsed_s);
        v["ga"] = json!({"population": DEMO_POPULATION, "generations": DEMO_GENERATIONS, "seed": params.seed, "evaluations": ga_evaluations});
        v["autoscoop"] = json!({
            "coverage": autoscoop.coverage,
            "sensors": autoscoop.sensors.len(),
            "masts": autoscoop.masts.len(),
            "cluster_ratio": autoscoop.cluster_ratio,
            "overlap_factor": autoscoop.overlap_factor,
            "epochs_per_sensor": autoscoop.epochs_per_sensor,
        });
        v["helsinki"] = json!({
            "lo": hel.lo,
            "discrete_lo": hel.fixed_lo + hel.plan.value,
            "optimal": hel.plan.optimal,
            "gap": hel.plan.gap,
            "candidates": hel.sizes[0],
            "sensors": hel.sensors.iter().map(|(l, m, p, _)| json!({"label": l, "model": m, "pose": pose_json(p)})).collect::<Vec<_>>(),
        });
        return stdout_json(&v);
    }
    let [w, d, h] = space.dims();
    let mut s = format!(
        "roadsight demo: the comparison of Kim et al. 2023 (one VLS-128 or several Pandar40P?)\n\
         on the real sample site shipped with roadsight: the signal-controlled intersection of\n\
         Kaivokatu, central Helsinki, built from OpenStreetMap (\u{a9} OpenStreetMap contributors, ODbL)\n\n\
         space  {w} x {d} x {h} voxels of {} m ({} m x {} m x {} m), {} weighted\n\
         walk   {}, metric {} (voxels traversed up to and including the first hit)\n\n",
        space.voxel_m(),
        w as f64 * space.voxel_m(),
        d as f64 * space.voxel_m(),
        h as f64 * space.voxel_m(),
        thousands(space.weighted_count()),
        opt.traversal.name(),
        opt.metric.name(),
    );
    let mut t = Table::new(&["case", "beams", "LO", "%LO"]);
    for ((name, set), r) in cases.iter().zip(&results) {
        t.row(vec![
            name.clone(),
            thousands(set.iter().map(|(b, _)| b.dirs.len()).sum()),
            thousands(r.total),
            format!("{:.2}", percent(r.total, &space)),
        ]);
    }
    s += &t.render();
    s += "\nposes (x, y, z m; roll, pitch, yaw deg):\n";
    let fixed_poses = f.labels.iter().zip(&f.poses).take(1);
    let ga_poses = placed.iter().skip(1).map(|p| (&p.label, &p.pose));
    for (label, p) in fixed_poses.chain(ga_poses) {
        s += &format!(
            "  {:<22} {:>7.2} {:>7.2} {:>5.2}   {:>5.1} {:>5.1} {:>6.1}\n",
            label, p.x, p.y, p.z, p.roll_deg, p.pitch_deg, p.yaw_deg
        );
    }
    s += &format!(
        "\nthe GA ran with population {DEMO_POPULATION} and {DEMO_GENERATIONS} generations per added lidar \
         and 20 sampled 2-opt pairs a generation ({ga_evaluations} poses walked; the paper's budget is \
         100 x 300 with 2-opt to a local optimum: `roadsight optimize examples/helsinki/kim.toml --out DIR`)\n"
    );
    s += &format!(
        "\nAutoSCOOP (Hermann et al.): autoscoop-camera on the poles within 35 m of the centre, added\n\
         by the evolution strategy (mu {}, lambda {}, at most {} epochs per sensor) until {:.0} % of\n\
         the carriageways within 30 m is covered:\n\n",
        DEMO_ES[0],
        DEMO_ES[1],
        DEMO_ES[2],
        100.0 * DEMO_GOAL
    );
    let t = crate::optimize::table_iii(&autoscoop.sensors);
    s += &t.render();
    s += &format!(
        "\n{:.2} % of {} target cells covered by {} cameras on {} masts (cluster ratio {:.2}), overlap factor {:.2}\n\
         (the full run: `roadsight optimize examples/helsinki/autoscoop.toml --out DIR`)\n",
        100.0 * autoscoop.coverage,
        autoscoop.target_cells,
        autoscoop.sensors.len(),
        autoscoop.masts.len(),
        autoscoop.cluster_ratio,
        autoscoop.overlap_factor
    );
    s += &format!(
        "\nPlacements with proof on the Helsinki site: its {} poles (signals, lamps) the candidates;\n\
         the best 2 x Pandar40P by branch and bound, turned on their poles:\n\n",
        hel.sizes[0]
    );
    let mut t = Table::new(&["sensor", "x", "y", "z", "roll", "pitch", "yaw", "LO alone"]);
    for (i, (label, _, p, _)) in hel.sensors.iter().enumerate() {
        let mut row = vec![label.clone()];
        row.extend(pose_cells(p));
        row.push(thousands(hel.alone[i]));
        t.row(row);
    }
    s += &t.render();
    s += &format!(
        "\nLO {} over the poles ({}), refined to {} ({:.2} % of the {} voxels)\n\
         (the full run: `roadsight optimize examples/helsinki/scenario.toml --out DIR`;\n\
         your own site: `roadsight site from-osm FILE.osm.pbf --center LAT,LON --out DIR`)\n",
        thousands((hel.fixed_lo + hel.plan.value) as usize),
        if hel.plan.optimal {
            "proven optimal".to_string()
        } else {
            format!("gap {:.2} %", 100.0 * hel.plan.gap)
        },
        thousands(hel.lo),
        100.0 * hel.lo as f64 / hel_sc.max(1) as f64,
        thousands(hel_sc),
    );
    s += &said;
    if out.is_none() {
        s += "\nsee it: `roadsight demo --out DIR` also writes each part's report.html (3D view, maps),\n\
              coverage clouds for CloudCompare, sensors.geojson for QGIS and ROS 2 static transforms\n";
    }
    s += &format!(
        "\ndone in {:.1} s (map read and voxelised in {load_ms:.0} ms)\n",
        started.elapsed().as_secs_f64()
    );
    stdout_text(&s)
}

/// The demo's reports: `out/kim`, `out/autoscoop`, `out/poles`.
#[allow(clippy::too_many_arguments)]
fn demo_reports(
    out: &Path,
    hel_dir: &Path,
    opt: &Scenario,
    space: &OccupancySpace,
    eval: Evaluator<'_>,
    placed: &[roadsight::optimize::sequential::Placed],
    ga_beams: &[Beams],
    autoscoop: &roadsight::optimize::es::EsResult,
    hel: &crate::placement::LoPlacement,
) -> Result<String> {
    use crate::report::{Report, sensor_out, write_and_say};
    let mut said = String::from("\n");
    let pairs: Vec<(&Beams, Pose)> = ga_beams
        .iter()
        .zip(placed)
        .map(|(b, p)| (b, p.pose))
        .collect();
    let r = eval.evaluate(&pairs);
    let kim = crate::optimize::ga_report(
        opt,
        placed,
        &r,
        ga_beams,
        "demo: Kim et al.'s question on Helsinki (reference + 2 by the GA)".into(),
        vec![format!(
            "LO {} of {} voxels ({:.2} %), GA population {DEMO_POPULATION}, {DEMO_GENERATIONS} generations",
            thousands(r.total),
            thousands(space.voxel_count()),
            percent(r.total, space)
        )],
        "LO",
    );
    let folder = |name: &str| -> Result<PathBuf> {
        let d = out.join(name);
        std::fs::create_dir_all(&d).with_context(|| format!("creating {}", d.display()))?;
        Ok(d)
    };
    said += &write_and_say(&folder("kim")?, opt, space, &kim)?;
    let as_sc = Scenario::from_file(hel_dir.join("autoscoop.toml"))?;
    let cam = Beams::new(&as_sc.sensors[0].model);
    let auto = Report {
        title: "demo: AutoSCOOP on Helsinki (cameras on the poles)".into(),
        summary: vec![format!(
            "{:.2} % of {} target cells covered by {} cameras on {} masts",
            100.0 * autoscoop.coverage,
            autoscoop.target_cells,
            autoscoop.sensors.len(),
            autoscoop.masts.len()
        )],
        sensors: autoscoop
            .sensors
            .iter()
            .enumerate()
            .map(|(i, s)| {
                (
                    sensor_out(
                        &as_sc,
                        &format!("camera {}", i + 1),
                        &as_sc.sensors[0].model.name,
                        s.pose,
                        s.covered_m2,
                        s.fitness,
                        Some(s.mast),
                    ),
                    &cam,
                )
            })
            .collect(),
        series: Vec::new(),
        value_name: "covered m2",
        x_name: "sensors added",
        extra_html: String::new(),
    };
    said += &write_and_say(&folder("autoscoop")?, &as_sc, space, &auto)?;
    let pole_sc = Scenario::from_file(hel_dir.join("scenario.toml"))?;
    let pole_beams = crate::placement::lo_beams(&pole_sc, hel)?;
    let poles = crate::placement::lo_report(
        &pole_sc,
        hel,
        &pole_beams,
        "demo: two Pandar40P on the Helsinki poles, proven optimal among them".into(),
        vec![format!("LO {} after refinement", thousands(hel.lo))],
        "LO",
    );
    said += &write_and_say(&folder("poles")?, &pole_sc, space, &poles)?;
    Ok(said)
}

/// The demo's third part: exact placement of two Pandar40P on the Helsinki poles. Returns the
/// grid's voxel count and the placement.
fn demo_helsinki(
    hel: &Path,
    space: &OccupancySpace,
) -> Result<(usize, crate::placement::LoPlacement)> {
    let sc = Scenario::from_file(hel.join("scenario.toml"))?;
    let mut p = roadsight::placement::params::PlacementParams::from_table(sc.optimize.as_ref())?;
    p.refine_evaluations = p.refine_evaluations.min(100);
    let r = crate::placement::place_lo(&sc, space, Method::Exact, &p, true)?;
    Ok((space.voxel_count(), r))
}

/// Writes the Helsinki sample into `dir/helsinki`.
fn write_helsinki(dir: &Path) -> Result<PathBuf> {
    let hel = dir.join("helsinki");
    std::fs::create_dir_all(&hel).with_context(|| format!("creating {}", hel.display()))?;
    for (name, bytes) in HELSINKI {
        roadsight::fsutil::write_file(&hel.join(name), bytes)
            .with_context(|| format!("writing the Helsinki sample into {}", hel.display()))?;
    }
    Ok(hel)
}

/// The ES budget of the demo: mu, lambda, the epoch limit (the example scenario's is 40, 20, 100;
/// the runs converge in about 10 epochs a sensor).
const DEMO_ES: [usize; 3] = [8, 4, 12];

/// The coverage goal of the demo's AutoSCOOP run (the paper's rho).
const DEMO_GOAL: f64 = 0.97;

/// AutoSCOOP on the Helsinki sample at the demo's budget.
fn demo_autoscoop(dir: &Path, space: &OccupancySpace) -> Result<roadsight::optimize::es::EsResult> {
    use roadsight::optimize::es::EsParams;
    let sc = Scenario::from_file(dir.join("autoscoop.toml"))?;
    let mut p = EsParams::from_tables(sc.objective.as_ref(), sc.optimize.as_ref())?;
    p.goal = DEMO_GOAL;
    (p.mu, p.lambda, p.max_epochs) = (DEMO_ES[0], DEMO_ES[1], DEMO_ES[2]);
    let model = sc
        .sensors
        .first()
        .map(|s| s.model.clone())
        .ok_or_else(|| anyhow::anyhow!("the AutoSCOOP sample has no sensor model"))?;
    crate::optimize::run_autoscoop(&sc, space, &p, 1.0, &model, |_, _| {})
}
