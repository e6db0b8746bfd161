//! The typed contents of the result files the jobs write: what `result.json` holds for Kim et
//! al.'s GA ([`GaRun`]), AutoSCOOP ([`EsRun`]) and the candidate methods ([`LoPlacementRun`],
//! [`GroundCoverRun`]). Each serialises to exactly the JSON the
//! command line writes (keys sorted, as `serde_json` writes a map), and its JSON Schema, made from
//! these types, is committed under `schema/` (a test fails when the two differ).

use std::path::PathBuf;

use schemars::JsonSchema;
use serde::Serialize;

use crate::optimize::es::EsParams;
use crate::optimize::ga::GaParams;
use crate::placement::params::PlacementParams;
use crate::placement::robust::Robustness;
use crate::sensor::Pose;

/// How placed sensors back each other up (`result.json`'s `robustness`).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct RobustnessOut {
    /// For k from 1: the voxels (or target cells) seen by at least k sensors.
    pub k_coverage: Vec<KCoverage>,
    /// For each sensor: what only it sees, lost when it fails.
    pub failure_loss: Vec<SensorLoss>,
    /// The sensor whose failure loses the most (none without sensors).
    pub worst_failure: Option<SensorLoss>,
}

/// One entry of [`RobustnessOut::k_coverage`].
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct KCoverage {
    /// At least this many sensors.
    pub k: usize,
    /// Voxels or cells seen by so many.
    pub value: u64,
}

/// What one sensor's failure loses.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SensorLoss {
    /// The sensor's label.
    pub sensor: String,
    /// Voxels or cells only it sees.
    pub loss: u64,
}

impl RobustnessOut {
    /// The robustness of the sensors labelled `labels`.
    pub fn new(r: &Robustness, labels: &[String]) -> RobustnessOut {
        let label = |i: usize| labels.get(i).cloned().unwrap_or_default();
        RobustnessOut {
            k_coverage: r
                .k_coverage
                .iter()
                .enumerate()
                .map(|(k, &value)| KCoverage { k: k + 1, value })
                .collect(),
            failure_loss: r
                .failure_loss
                .iter()
                .enumerate()
                .map(|(i, &loss)| SensorLoss {
                    sensor: label(i),
                    loss,
                })
                .collect(),
            worst_failure: r.worst_failure.map(|(i, loss)| SensorLoss {
                sensor: label(i),
                loss,
            }),
        }
    }
}

/// `result.json` of `roadsight optimize` with Kim et al.'s GA.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GaRun {
    /// The roadsight that wrote it.
    pub version: String,
    /// The scenario file.
    pub scenario: PathBuf,
    /// The map file.
    pub map: PathBuf,
    /// `"ga"`.
    pub method: String,
    /// The GA's seed.
    pub seed: u64,
    /// The GA's parameters.
    pub parameters: GaParams,
    /// Voxels along x, y, z.
    pub grid: [usize; 3],
    /// The voxel edge, metres.
    pub voxel_m: f64,
    /// `"exact"` or `"bresenham"`.
    pub traversal: String,
    /// `"lo"` or `"surface"`.
    pub metric: String,
    /// Voxels holding a map point.
    pub weighted_voxels: usize,
    /// Every sensor, fixed and placed, in the scenario's order.
    pub sensors: Vec<GaSensor>,
    /// LO (or surface) of all together.
    pub lo: usize,
    /// `lo` as a percentage of the space's voxels.
    pub lo_percent: f64,
    /// Poses walked by all the GA runs.
    pub evaluations: usize,
    /// How the sensors back each other up.
    pub robustness: RobustnessOut,
    /// Seconds the run took.
    pub elapsed_s: f64,
}

/// One sensor of [`GaRun`].
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GaSensor {
    /// Its label.
    pub label: String,
    /// Its model.
    pub model: String,
    /// Fixed by the scenario (not placed by the GA).
    pub fixed: bool,
    /// Its pose.
    pub pose: Pose,
    /// Its LO alone.
    pub lo: usize,
    /// `lo` as a percentage of the space's voxels.
    pub lo_percent: f64,
    /// What it adds to the others.
    pub gain: usize,
    /// The GA run that placed it (absent for a fixed sensor).
    #[serde(flatten)]
    pub ga: Option<GaSensorRun>,
}

/// The GA run behind a placed [`GaSensor`].
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GaSensorRun {
    /// Poses it walked.
    pub evaluations: usize,
    /// Chromosomes scored from the memo instead.
    pub memo_hits: usize,
    /// Generations it ran.
    pub generations_run: usize,
    /// LO with the sensors placed before it.
    pub lo_with_previous: usize,
    /// Its chromosome's sections.
    pub search: Vec<SearchSection>,
    /// Where it may stand (site x, y polygons; empty for anywhere).
    pub mount_areas: Vec<Vec<[f64; 2]>>,
}

/// One section of a searched chromosome.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SearchSection {
    /// `x`, `y`, `z`, `roll_deg`, `pitch_deg` or `yaw_deg`.
    pub component: String,
    /// Its bounds.
    pub range: [f64; 2],
    /// Its bits.
    pub bits: u32,
    /// The step between neighbouring values, metres or degrees.
    pub resolution: f64,
}

/// `result.json` of `roadsight optimize` with AutoSCOOP's evolution strategy.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct EsRun {
    /// The roadsight that wrote it.
    pub version: String,
    /// The scenario file.
    pub scenario: PathBuf,
    /// `"es"`.
    pub method: String,
    /// The model added.
    pub model: String,
    /// The ES's parameters.
    pub parameters: EsParams,
    /// The target grid's cell edge, metres.
    pub cell_m: f64,
    /// Cells of the target grid.
    pub target_cells: usize,
    /// The fraction of the target covered.
    pub coverage: f64,
    /// The sensors in the order they were added.
    pub sensors: Vec<EsSensorOut>,
    /// The paper's relative sensor coverage.
    pub relative_coverage: f64,
    /// The mean of each sensor's coverage over a flat ground at its own pose.
    pub relative_coverage_per_pose: f64,
    /// Mast positions (site x, y).
    pub masts: Vec<[f64; 2]>,
    /// Masts per sensor.
    pub cluster_ratio: f64,
    /// The paper's overlap factor: covered areas summed over the target area.
    pub overlap_factor: f64,
    /// Covered areas summed over the covered union.
    pub overlap_of_covered: f64,
    /// Epochs of each sensor's ES.
    pub epochs: Vec<usize>,
    /// Their mean.
    pub epochs_per_sensor: f64,
    /// How the sensors back each other up, over the target cells.
    pub robustness: RobustnessOut,
    /// Seconds the run took.
    pub elapsed_s: f64,
    /// The seed.
    pub seed: u64,
}

/// One sensor of [`EsRun`].
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct EsSensorOut {
    /// Its pose.
    pub pose: Pose,
    /// Its fitness when it was placed.
    pub fitness: f64,
    /// The target area it covers alone, m^2.
    pub covered_m2: f64,
    /// Epochs its ES ran.
    pub epochs: usize,
    /// Its mast (an index into `masts`).
    pub mast: usize,
    /// The fraction covered by the sensors up to it.
    pub coverage_after: f64,
    /// Its covered ground over a flat ground's at its pose.
    pub relative_coverage: f64,
    /// Its field of view's outline on the ground (site x, y).
    pub fov_outline: Vec<[f64; 2]>,
}

/// `result.json` of `roadsight optimize --method greedy|exact|auto` on an LO scenario.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct LoPlacementRun {
    /// The roadsight that wrote it.
    pub version: String,
    /// The scenario file.
    pub scenario: PathBuf,
    /// The map file.
    pub map: PathBuf,
    /// `"greedy"`, `"exact"` or `"auto"`.
    pub method: String,
    /// What produced the answer: `"greedy"` or `"exact"`.
    pub answered_by: String,
    /// The MILP solver, when one ran.
    pub solver: Option<String>,
    /// The candidate methods' parameters.
    pub parameters: PlacementParams,
    /// Voxels along x, y, z.
    pub grid: [usize; 3],
    /// The voxel edge, metres.
    pub voxel_m: f64,
    /// `"exact"` or `"bresenham"`.
    pub traversal: String,
    /// `"lo"` or `"surface"`.
    pub metric: String,
    /// Candidate poses.
    pub candidates: usize,
    /// Merged elements of their coverage sets.
    pub elements: usize,
    /// Nonzeros of the model.
    pub nonzeros: usize,
    /// Fixed sensors first, then the chosen ones.
    pub sensors: Vec<LoPlacedSensor>,
    /// LO of all together after refinement.
    pub lo: usize,
    /// `lo` as a percentage of the space's voxels.
    pub lo_percent: f64,
    /// LO over the candidates, before refinement.
    pub discrete_lo: u64,
    /// The relative gap to the bound (0: proven optimal over the candidates).
    pub gap: f64,
    /// Proven optimal over the candidates.
    pub optimal: bool,
    /// The chosen sensors' cost.
    pub cost: f64,
    /// How the sensors back each other up.
    pub robustness: RobustnessOut,
    /// Poses walked: candidates and refinement.
    pub poses_walked: usize,
    /// Poses the refinement walked.
    pub refine_poses: usize,
    /// The start the refinement's race kept (0: the discrete answer).
    pub refine_from_start: Option<usize>,
    /// How many starts climbed at each step size.
    pub refine_survivors: Option<Vec<usize>>,
    /// Seconds the run took.
    pub elapsed_s: f64,
    /// With `goal_lo`: no selection reaching it costs less.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost_lower_bound: Option<f64>,
    /// With `goal_lo`: the cheaper selection that came nearest (null when none was found).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nearest_miss: Option<Option<LoNearestMiss>>,
    /// Without `goal_lo`: no selection of the same count reaches more LO over the candidates.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub upper_bound: Option<f64>,
}

/// A sensor of [`LoPlacementRun`].
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct LoPlacedSensor {
    /// Its label.
    pub label: String,
    /// Its model.
    pub model: String,
    /// How it was placed: `"fixed"`, or the method.
    pub placed: String,
    /// Its pose.
    pub pose: Pose,
    /// Its LO alone.
    pub alone: usize,
    /// What it adds to the others (lost if it fails).
    pub gain: usize,
}

/// The cheaper selection nearest to a goal of LO.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct LoNearestMiss {
    /// Its sensors.
    pub count: usize,
    /// Its cost.
    pub cost: f64,
    /// Its LO over the candidates.
    pub discrete_lo: u64,
}

/// `result.json` of `roadsight optimize --method greedy|exact|auto` on a ground-coverage
/// scenario: the cheapest cover of the goal.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GroundCoverRun {
    /// The roadsight that wrote it.
    pub version: String,
    /// The scenario file.
    pub scenario: PathBuf,
    /// `"greedy"`, `"exact"` or `"auto"`.
    pub method: String,
    /// What produced the answer: `"greedy"` or `"exact"`.
    pub answered_by: String,
    /// The MILP solver, when one ran.
    pub solver: Option<String>,
    /// The candidate methods' parameters.
    pub parameters: PlacementParams,
    /// The fraction of the target to cover.
    pub goal: f64,
    /// Cells of the target grid.
    pub target_cells: usize,
    /// The target grid's cell edge, metres.
    pub cell_m: f64,
    /// Candidate poses.
    pub candidates: usize,
    /// Merged elements of their coverage sets.
    pub elements: usize,
    /// The chosen sensors.
    pub sensors: Vec<GroundSensor>,
    /// Mast positions (site x, y).
    pub masts: Vec<[f64; 2]>,
    /// Sensors chosen.
    pub count: usize,
    /// Their cost.
    pub cost: f64,
    /// No cover of the goal over the candidates costs less.
    pub cost_lower_bound: f64,
    /// The relative gap to the bound (0: proven minimal over the candidates).
    pub gap: f64,
    /// Proven minimal over the candidates.
    pub optimal: bool,
    /// The fraction of the target covered.
    pub coverage: f64,
    /// AutoSCOOP's overlap factor: covered areas summed over the target area.
    pub overlap_factor: f64,
    /// Covered areas summed over the covered union.
    pub overlap_of_covered: f64,
    /// The cheaper selection that came nearest to the goal (null when none was found).
    pub nearest_miss: Option<GroundNearestMiss>,
    /// How the sensors back each other up, over the target cells.
    pub robustness: RobustnessOut,
    /// Seconds the run took.
    pub elapsed_s: f64,
}

/// A sensor of [`GroundCoverRun`].
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GroundSensor {
    /// Its label.
    pub label: String,
    /// Its model.
    pub model: String,
    /// Its pose.
    pub pose: Pose,
    /// Target cells it covers.
    pub covered_cells: u64,
    /// Its mast (an index into `masts`).
    pub mast: usize,
}

/// The cheaper selection nearest to a coverage goal.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GroundNearestMiss {
    /// Its sensors.
    pub count: usize,
    /// Its cost.
    pub cost: f64,
    /// The fraction of the target it covers.
    pub coverage: f64,
}

/// `value` as the pretty JSON the result files hold (keys sorted), with a final newline.
///
/// # Errors
/// When `value` does not serialise (not for these types).
pub fn to_json_file<T: Serialize>(value: &T) -> crate::Result<String> {
    Ok(format!(
        "{}\n",
        serde_json::to_string_pretty(&serde_json::to_value(value)?)?
    ))
}

/// The JSON Schemas of the result files, by file name under `schema/`.
pub fn schemas() -> Vec<(&'static str, schemars::Schema)> {
    vec![
        ("ga-result.schema.json", schemars::schema_for!(GaRun)),
        ("es-result.schema.json", schemars::schema_for!(EsRun)),
        (
            "placement-lo-result.schema.json",
            schemars::schema_for!(LoPlacementRun),
        ),
        (
            "placement-ground-result.schema.json",
            schemars::schema_for!(GroundCoverRun),
        ),
    ]
}
