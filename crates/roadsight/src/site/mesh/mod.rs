//! Triangle meshes (OBJ through `tobj`, PLY faces, glTF/GLB through `gltf`) into the occupancy
//! space: surfaces sampled into points
//! (so a mesh and its sampled cloud give the same weighted voxels), and the interior of a
//! closed mesh filled by ray parity along each voxel column.

pub mod gltf;

use std::collections::HashMap;
use std::path::Path;

use crate::grid::{OccupancySpace, SpaceSpec};
use crate::{Error, Result};

/// A triangle mesh in site coordinates.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Vertex positions.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[usize; 3]>,
}

/// Reads a mesh by its extension: `.obj`, `.ply` (faces), `.gltf` or `.glb`. OBJ and PLY are
/// taken in the site's metres with z up, as written; glTF is y-up and turned z-up (see
/// [`gltf`]).
///
/// # Errors
/// [`Error::Parse`] for another extension, and as each reader.
pub fn read_mesh(path: &Path) -> Result<Mesh> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or_default()
        .to_ascii_lowercase();
    match ext.as_str() {
        "obj" => read_obj(path),
        "ply" => read_ply(path),
        "gltf" | "glb" => gltf::read_gltf(path),
        _ => Err(Error::parse(
            path,
            None,
            "unknown mesh extension; roadsight reads meshes as .obj, .ply, .gltf and .glb",
        )),
    }
}

/// Reads the faces of a PLY mesh; polygons are split into fans.
///
/// # Errors
/// As the PLY reader, and for a file whose faces hold no triangle.
pub fn read_ply(path: &Path) -> Result<Mesh> {
    let (vertices, faces) = crate::map::ply::read_mesh(path)?;
    let mut mesh = Mesh {
        vertices,
        triangles: Vec::with_capacity(faces.len()),
    };
    for f in &faces {
        for k in 2..f.len() {
            mesh.triangles.push([f[0], f[k - 1], f[k]]);
        }
    }
    if mesh.triangles.is_empty() {
        return Err(Error::parse(
            path,
            None,
            "holds no face of three or more vertices",
        ));
    }
    Ok(mesh)
}

/// Reads every object of an OBJ file into one mesh (polygons are triangulated).
///
/// # Errors
/// [`Error::Io`] / [`Error::Parse`] for a file that cannot be read or is not OBJ, or holds no
/// triangle, or indexes a vertex it lacks.
pub fn read_obj(path: &Path) -> Result<Mesh> {
    if !path.exists() {
        return Err(Error::io(
            path,
            std::io::Error::from(std::io::ErrorKind::NotFound),
        ));
    }
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let (models, _) = tobj::load_obj(path, &opts)
        .map_err(|e| Error::parse(path, None, format!("not a valid OBJ mesh: {e}")))?;
    let mut mesh = Mesh::default();
    for m in &models {
        let base = mesh.vertices.len();
        let p = &m.mesh.positions;
        mesh.vertices.extend(
            p.chunks_exact(3)
                .map(|c| [f64::from(c[0]), f64::from(c[1]), f64::from(c[2])]),
        );
        for t in m.mesh.indices.chunks_exact(3) {
            let tri = [
                base + t[0] as usize,
                base + t[1] as usize,
                base + t[2] as usize,
            ];
            if tri.iter().any(|&i| i >= mesh.vertices.len()) {
                return Err(Error::parse(path, None, "a face indexes a missing vertex"));
            }
            mesh.triangles.push(tri);
        }
    }
    if mesh.triangles.is_empty() {
        return Err(Error::parse(path, None, "holds no face"));
    }
    if mesh.vertices.iter().flatten().any(|v| !v.is_finite()) {
        return Err(Error::parse(path, None, "a vertex is not finite"));
    }
    Ok(mesh)
}

impl Mesh {
    /// Points on every triangle, at most `spacing` apart along its edges (vertices included).
    pub fn sample(&self, spacing: f64) -> Vec<[f64; 3]> {
        let mut out = Vec::new();
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| self.vertices[i]);
            let d = |p: [f64; 3], q: [f64; 3]| {
                ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
            };
            let n = (d(a, b).max(d(b, c)).max(d(a, c)) / spacing)
                .ceil()
                .max(1.0) as usize;
            for i in 0..=n {
                for j in 0..=(n - i) {
                    let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                    out.push(std::array::from_fn(|k| {
                        a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k])
                    }));
                }
            }
        }
        out
    }

    /// Whether every edge is shared by exactly two triangles (a closed solid).
    pub fn is_closed(&self) -> bool {
        let mut edges: HashMap<(usize, usize), u32> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *edges.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        !edges.is_empty() && edges.values().all(|&n| n == 2)
    }

    /// Weights the voxels whose centre lies inside the closed mesh: along each column, the
    /// heights where a vertical line through the centre crosses triangles, taken in pairs.
    pub fn fill_solid(&self, space: &mut OccupancySpace) {
        let [w, d, h] = space.dims();
        let spec = *space.spec();
        let v = spec.voxel_m;
        // Only the columns under the mesh's footprint can be inside.
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &self.vertices {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let cols = |a: usize, n: usize| {
            let first = ((lo[a] - spec.min[a]) / v - 0.5).floor().max(0.0) as usize;
            let last = (((hi[a] - spec.min[a]) / v + 0.5).ceil().max(0.0) as usize).min(n);
            first.min(n)..last
        };
        for i in cols(0, w) {
            let x = spec.min[0] + (i as f64 + 0.5) * v;
            for j in cols(1, d) {
                let y = spec.min[1] + (j as f64 + 0.5) * v;
                let mut zs: Vec<f64> = self
                    .triangles
                    .iter()
                    .filter_map(|t| crossing(t.map(|k| self.vertices[k]), x, y))
                    .collect();
                zs.sort_by(f64::total_cmp);
                zs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
                for pair in zs.chunks_exact(2) {
                    for k in 0..h {
                        let z = spec.min[2] + (k as f64 + 0.5) * v;
                        if z >= pair[0] && z <= pair[1] {
                            space.set_weighted([i, j, k]);
                        }
                    }
                }
            }
        }
    }
}

/// The height where the vertical line through `(x, y)` crosses triangle `t`, if it does. A
/// line through an edge shared by two triangles of one face crosses both at the same height;
/// the caller merges equal heights.
fn crossing(t: [[f64; 3]; 3], x: f64, y: f64) -> Option<f64> {
    let [a, b, c] = t;
    let det = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
    if det.abs() < 1e-15 {
        return None;
    }
    let l1 = ((b[1] - c[1]) * (x - c[0]) + (c[0] - b[0]) * (y - c[1])) / det;
    let l2 = ((c[1] - a[1]) * (x - c[0]) + (a[0] - c[0]) * (y - c[1])) / det;
    let l3 = 1.0 - l1 - l2;
    let eps = -1e-12;
    (l1 >= eps && l2 >= eps && l3 >= eps).then_some(l1 * a[2] + l2 * b[2] + l3 * c[2])
}

/// The occupancy space of a mesh: its sampled surfaces, and its interior when it is closed
/// and `solid` is set.
///
/// # Errors
/// As [`OccupancySpace::from_points`].
pub fn voxelize(mesh: &Mesh, spec: SpaceSpec, spacing: f64, solid: bool) -> Result<OccupancySpace> {
    let mut space = OccupancySpace::from_points(spec, &mesh.sample(spacing))?;
    if solid && mesh.is_closed() {
        mesh.fill_solid(&mut space);
    }
    Ok(space)
}

/// An axis-aligned box as a closed mesh of 12 triangles (for tests and examples).
pub fn cuboid(min: [f64; 3], max: [f64; 3]) -> Mesh {
    let v: Vec<[f64; 3]> = (0..8)
        .map(|k| {
            [
                if k & 1 == 0 { min[0] } else { max[0] },
                if k & 2 == 0 { min[1] } else { max[1] },
                if k & 4 == 0 { min[2] } else { max[2] },
            ]
        })
        .collect();
    let quads = [
        [0, 1, 3, 2],
        [4, 6, 7, 5],
        [0, 4, 5, 1],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 5, 7, 3],
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    Mesh {
        vertices: v,
        triangles,
    }
}

/// A sphere as a closed UV mesh of `rings` x `segments` quads.
pub fn sphere(centre: [f64; 3], r: f64, rings: usize, segments: usize) -> Mesh {
    let mut vertices = vec![[centre[0], centre[1], centre[2] + r]];
    for i in 1..rings {
        let phi = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let th = std::f64::consts::TAU * j as f64 / segments as f64;
            vertices.push([
                centre[0] + r * phi.sin() * th.cos(),
                centre[1] + r * phi.sin() * th.sin(),
                centre[2] + r * phi.cos(),
            ]);
        }
    }
    vertices.push([centre[0], centre[1], centre[2] - r]);
    let bottom = vertices.len() - 1;
    let at = |i: usize, j: usize| 1 + (i - 1) * segments + j % segments;
    let mut triangles = Vec::new();
    for j in 0..segments {
        triangles.push([0, at(1, j), at(1, j + 1)]);
        triangles.push([bottom, at(rings - 1, j + 1), at(rings - 1, j)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            triangles.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            triangles.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    Mesh {
        vertices,
        triangles,
    }
}
