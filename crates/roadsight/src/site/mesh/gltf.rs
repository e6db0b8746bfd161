//! glTF 2.0 meshes (`.gltf` with embedded or external buffers, and binary `.glb`), through the
//! `gltf` crate without its image and import features.
//!
//! Every triangle primitive of every node of the default scene (or the first scene, or every
//! mesh when the file has no scene) is read with its node's world transform. glTF is y-up
//! (metres): a point `(x, y, z)` becomes the site point `(x, -z, y)`, so z is up and the
//! frame stays right-handed.

use std::path::Path;

use base64::Engine as _;

use super::Mesh;
use crate::{Error, Result};

type Mat4 = [[f64; 4]; 4];

fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    // Column-major, as glTF: m[column][row].
    let mut out = [[0.0; 4]; 4];
    for (c, col) in out.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    out
}

fn apply(m: &Mat4, p: [f32; 3]) -> [f64; 3] {
    let p = p.map(f64::from);
    let t: [f64; 3] =
        std::array::from_fn(|r| m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r]);
    [t[0], -t[2], t[1]]
}

/// The bytes of every buffer of the document.
fn buffers(path: &Path, gltf: &gltf::Gltf) -> Result<Vec<Vec<u8>>> {
    let mut out = Vec::new();
    for b in gltf.buffers() {
        let data = match b.source() {
            gltf::buffer::Source::Bin => gltf.blob.clone().ok_or_else(|| {
                Error::parse(
                    path,
                    None,
                    "a buffer refers to the binary chunk, but the file has none",
                )
            })?,
            gltf::buffer::Source::Uri(uri) => {
                if let Some(rest) = uri.strip_prefix("data:") {
                    let Some((_, b64)) = rest.split_once(";base64,") else {
                        return Err(Error::parse(
                            path,
                            None,
                            "a buffer's data URI is not base64; roadsight reads `data:...;base64,` buffers",
                        ));
                    };
                    base64::engine::general_purpose::STANDARD
                        .decode(b64)
                        .map_err(|e| {
                            Error::parse(
                                path,
                                None,
                                format!("a buffer's base64 data is corrupt: {e}"),
                            )
                        })?
                } else {
                    let file = path
                        .parent()
                        .unwrap_or(Path::new("."))
                        .join(uri.replace("%20", " "));
                    std::fs::read(&file).map_err(|e| {
                        Error::parse(
                            path,
                            None,
                            format!(
                                "buffer {} is the file {}, which cannot be read ({e}); keep the buffers beside the glTF file, or export a GLB",
                                b.index(),
                                file.display()
                            ),
                        )
                    })?
                }
            }
        };
        if data.len() < b.length() {
            return Err(Error::parse(
                path,
                None,
                format!(
                    "buffer {} holds {} bytes but declares {}; the file is truncated",
                    b.index(),
                    data.len(),
                    b.length()
                ),
            ));
        }
        out.push(data);
    }
    Ok(out)
}

/// What the `gltf` crate takes on trust (found by fuzzing): a GLB header whose length is
/// shorter than the header, invalid UTF-8 in members it ignores, a POSITION accessor past the
/// end of `accessors`, which its validation indexes unchecked (gltf-json 1.4), and positions that
/// are not VEC3 floats or indices that are not unsigned integers, which its reader takes for
/// granted (gltf 1.4).
fn precheck(bytes: &[u8]) -> std::result::Result<(), String> {
    let word = |at: usize| -> Option<usize> {
        let b = bytes.get(at..at + 4)?;
        Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
    };
    let json = if bytes.starts_with(b"glTF") {
        let (Some(length), Some(chunk)) = (word(8), word(12)) else {
            return Err(format!("{} bytes, shorter than a GLB header", bytes.len()));
        };
        if length < 12 {
            return Err(format!(
                "the GLB header states a length of {length} bytes, less than the header itself"
            ));
        }
        match bytes.get(20..20usize.saturating_add(chunk)) {
            Some(j) => j,
            None => return Ok(()), // The crate reports the short chunk.
        }
    } else {
        bytes
    };
    // The crate skips the strings it ignores without checking them, so its parse is laxer.
    let v: serde_json::Value =
        serde_json::from_slice(json).map_err(|e| format!("its JSON is not valid: {e}"))?;
    let list = v.get("accessors").and_then(serde_json::Value::as_array);
    let accessors = list.map_or(0, Vec::len);
    // The spec's minimums, which the crate's reader subtracts from unchecked.
    for (k, acc) in list.into_iter().flatten().enumerate() {
        if acc
            .get("count")
            .and_then(serde_json::Value::as_u64)
            .is_some_and(|c| c == 0)
        {
            return Err(format!(
                "accessors[{k}].count is 0; the spec requires at least 1"
            ));
        }
    }
    let views = v.get("bufferViews").and_then(serde_json::Value::as_array);
    let stride_of = |acc: &serde_json::Value| {
        let view = acc.get("bufferView")?.as_u64()?;
        views?.get(view as usize)?.get("byteStride")?.as_u64()
    };
    let meshes = v.get("meshes").and_then(serde_json::Value::as_array);
    for (i, m) in meshes.into_iter().flatten().enumerate() {
        let primitives = m.get("primitives").and_then(serde_json::Value::as_array);
        for (j, p) in primitives.into_iter().flatten().enumerate() {
            let accessor = |a: u64| list.and_then(|l| l.get(a as usize));
            let is = |acc: Option<&serde_json::Value>, key: &str, want: &[serde_json::Value]| {
                acc.and_then(|x| x.get(key))
                    .is_some_and(|v| want.contains(v))
            };
            if let Some(a) = p
                .pointer("/attributes/POSITION")
                .and_then(serde_json::Value::as_u64)
            {
                if a as usize >= accessors {
                    return Err(format!(
                        "meshes[{i}].primitives[{j}].attributes.POSITION is accessor {a}, but the file has {accessors}"
                    ));
                }
                // The spec's only form, and the one the crate's reader assumes.
                if !is(accessor(a), "type", &["VEC3".into()])
                    || !is(accessor(a), "componentType", &[5126.into()])
                {
                    return Err(format!(
                        "meshes[{i}].primitives[{j}].attributes.POSITION is accessor {a}, which is not VEC3 of floats (componentType 5126)"
                    ));
                }
                if let Some(stride) = accessor(a).and_then(stride_of)
                    && stride < 12
                {
                    return Err(format!(
                        "meshes[{i}].primitives[{j}].attributes.POSITION has a byteStride of {stride}, less than the 12 bytes of a position"
                    ));
                }
            }
            // Indices must be unsigned integers (the crate's reader has no case for others).
            if let Some(a) = p.get("indices").and_then(serde_json::Value::as_u64) {
                if accessor(a).and_then(stride_of).is_some() {
                    return Err(format!(
                        "meshes[{i}].primitives[{j}].indices is accessor {a}, whose buffer view has a byteStride; the spec forbids one for indices"
                    ));
                }
                if !is(accessor(a), "type", &["SCALAR".into()])
                    || !is(
                        accessor(a),
                        "componentType",
                        &[5121.into(), 5123.into(), 5125.into()],
                    )
                {
                    return Err(format!(
                        "meshes[{i}].primitives[{j}].indices is accessor {a}, which is missing or not SCALAR of unsigned integers (componentType 5121, 5123 or 5125)"
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Reads the triangles of a glTF or GLB file into one mesh in the site frame (z up).
///
/// # Errors
/// [`Error::Io`] when the file or an external buffer cannot be read; [`Error::Parse`] for a
/// file that is not valid glTF 2.0, uses a compression extension (Draco, meshopt: decompress
/// it first, e.g. with `gltf-transform`), or holds no triangle.
pub fn read_gltf(path: &Path) -> Result<Mesh> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    precheck(&bytes)
        .map_err(|m| Error::parse(path, None, format!("not a valid glTF 2.0 file: {m}")))?;
    let gltf = gltf::Gltf::from_slice(&bytes).map_err(|e| {
        Error::parse(
            path,
            None,
            format!("not a valid glTF 2.0 file: {e}; roadsight reads .gltf and .glb without compression extensions"),
        )
    })?;
    if let Some(ext) = gltf
        .extensions_required()
        .find(|e| e.contains("compression"))
    {
        return Err(Error::parse(
            path,
            None,
            format!(
                "the file requires the extension {ext}, which roadsight does not decode; decompress it first (e.g. `gltf-transform copy --decompress`)"
            ),
        ));
    }
    let data = buffers(path, &gltf)?;
    let mut mesh = Mesh::default();
    let identity: Mat4 = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let mut stack: Vec<(gltf::Node, Mat4)> = Vec::new();
    let scene = gltf.default_scene().or_else(|| gltf.scenes().next());
    if let Some(s) = &scene {
        stack.extend(s.nodes().map(|n| (n, identity)));
    }
    let mut add = |m: gltf::Mesh, world: &Mat4| -> Result<()> {
        for prim in m.primitives() {
            use gltf::mesh::Mode;
            let mode = prim.mode();
            if !matches!(
                mode,
                Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
            ) {
                continue;
            }
            let reader = prim.reader(|b| data.get(b.index()).map(Vec::as_slice));
            let Some(pos) = reader.read_positions() else {
                return Err(Error::parse(
                    path,
                    None,
                    format!(
                        "mesh {} has a primitive without readable POSITION data",
                        m.index()
                    ),
                ));
            };
            let base = mesh.vertices.len();
            mesh.vertices.extend(pos.map(|p| apply(world, p)));
            let n = mesh.vertices.len() - base;
            let idx: Vec<usize> = match reader.read_indices() {
                Some(i) => i.into_u32().map(|v| v as usize).collect(),
                None => (0..n).collect(),
            };
            if let Some(&bad) = idx.iter().find(|&&i| i >= n) {
                return Err(Error::parse(
                    path,
                    None,
                    format!("mesh {} indexes vertex {bad} of {n}", m.index()),
                ));
            }
            let tri = |a: usize, b: usize, c: usize| [base + idx[a], base + idx[b], base + idx[c]];
            match mode {
                Mode::Triangles => mesh
                    .triangles
                    .extend((0..idx.len() / 3).map(|t| tri(3 * t, 3 * t + 1, 3 * t + 2))),
                Mode::TriangleStrip => mesh.triangles.extend((2..idx.len()).map(|k| {
                    if k % 2 == 0 {
                        tri(k - 2, k - 1, k)
                    } else {
                        tri(k - 1, k - 2, k)
                    }
                })),
                _ => mesh
                    .triangles
                    .extend((2..idx.len()).map(|k| tri(0, k - 1, k))),
            }
        }
        Ok(())
    };
    if scene.is_none() {
        for m in gltf.meshes() {
            add(m, &identity)?;
        }
    }
    while let Some((node, parent)) = stack.pop() {
        let local = node.transform().matrix().map(|c| c.map(f64::from));
        let world = mul(&parent, &local);
        if let Some(m) = node.mesh() {
            add(m, &world)?;
        }
        stack.extend(node.children().map(|c| (c, world)));
    }
    if mesh.triangles.is_empty() {
        return Err(Error::parse(
            path,
            None,
            "holds no triangle (no triangle primitive in its scene)",
        ));
    }
    if mesh.vertices.iter().flatten().any(|v| !v.is_finite()) {
        return Err(Error::parse(path, None, "a vertex is not finite"));
    }
    Ok(mesh)
}
