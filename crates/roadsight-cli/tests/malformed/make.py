"""Writes the malformed-file corpus beside it and cases.csv (file, how it is fed, what the
message must say). Rerun after editing; the files are committed. Each case must end in exit
code 2 with a message naming the file and the cause, no panic and no output file."""
import base64
import json
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
SEEDS = os.path.join(HERE, "..", "..", "..", "..", "fuzz", "corpus")
rng = random.Random(7)
cases = []


def case(name, data, how, needle):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    cases.append((name, how, needle))


def seed(target, name):
    with open(os.path.join(SEEDS, target, name), "rb") as f:
        return f.read()


garbage = bytes(rng.randrange(256) for _ in range(3000))
bad_utf8 = b"1 2 3\n\xff\xfe\xfd 4 5\n"

# LAS / LAZ.
las = bytearray(seed("las", "v1.2.las"))
case("empty.las", b"", "map", "empty.las")
case("truncated-header.las", bytes(las[:60]), "map", "truncated-header.las")
lie = bytearray(las)
struct.pack_into("<I", lie, 107, 1000)  # legacy point count: 1000 points, 4 stored
case("count-lies.las", bytes(lie), "map", "count-lies.las")
huge = bytearray(las)
struct.pack_into("<I", huge, 107, 0xFFFFFFF0)
case("absurd-count.las", bytes(huge), "map", "absurd-count.las")
nan = bytearray(las)
struct.pack_into("<d", nan, 131, float("nan"))  # x scale factor
case("nan-scale.las", bytes(nan), "map", "nan-scale.las")
inf = bytearray(las)
struct.pack_into("<d", inf, 155, float("inf"))  # x offset
case("inf-offset.las", bytes(inf), "map", "inf-offset.las")
case("garbage.las", garbage, "map", "garbage.las")
laz = seed("laz", "autzen_small.laz")
case("truncated.laz", laz[: len(laz) // 2], "map", "truncated.laz")
case("garbage.laz", b"LASF" + garbage, "map", "garbage.laz")

# PCD.
head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH {w}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {w}\nDATA {d}\n"
case("count-lies.pcd", head.format(w=1000, d="binary").encode() + struct.pack("<6f", 1, 2, 3, 4, 5, 6), "map", "count-lies.pcd")
case("wrong-type.pcd", head.format(w=2, d="ascii").replace("TYPE F F F", "TYPE Q Q Q") + "1 2 3\n4 5 6\n", "map", "wrong-type.pcd")
case("nan.pcd", head.format(w=2, d="ascii") + "nan nan nan\nnan nan nan\n", "map", "nan.pcd")
case("absurd-width.pcd", head.format(w=10**12, d="binary").encode() + b"\0" * 24, "map", "absurd-width.pcd")
case("empty.pcd", b"", "map", "empty.pcd")
case("utf8.pcd", b"VERSION 0.7\nFIELDS x y \xff\xfe\n", "map", "utf8.pcd")
case("words.pcd", head.format(w=2, d="ascii") + "1 2 3\n4 five 6\n", "map", "words.pcd")

# PLY.
ph = "ply\nformat {f} 1.0\nelement vertex {n}\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
case("count-lies.ply", ph.format(f="ascii", n=100) + "1 2 3\n4 5 6\n", "map", "count-lies.ply")
case("wrong-type.ply", ph.format(f="ascii", n=1).replace("property float x", "property quux x") + "1 2 3\n", "map", "wrong-type.ply")
case("truncated.ply", ph.format(f="binary_little_endian", n=10).encode() + b"\0" * 7, "map", "truncated.ply")
case("inf.ply", ph.format(f="ascii", n=2) + "1 2 3\ninf 5 6\n", "map", "inf.ply")
case("absurd-count.ply", ph.format(f="binary_little_endian", n=99999999999).encode() + b"\0" * 12, "map", "absurd-count.ply")
case("garbage.ply", b"ply\n" + garbage, "map", "garbage.ply")

# XYZ / CSV text.
case("words.xyz", "1 2 3\n4 five 6\n", "map", "line 2")
case("nan.xyz", "1 2 3\nnan 2 3\n", "map", "non-finite")
case("inf.csv", "x,y,z\n1,2,3\n1,inf,3\n", "map", "non-finite")
case("empty.xyz", b"", "map", "empty.xyz")
case("utf8.xyz", bad_utf8, "map", "utf8.xyz")
case("garbage.xyz", garbage, "map", "garbage.xyz")
case("two-columns.csv", "x,y\n1,2\n", "map", "two-columns.csv")

# Meshes.
cube = seed("obj", "cube.obj").decode()
case("index-out-of-range.obj", cube + "f 1 2 99\n", "mesh", "index-out-of-range.obj")
case("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "mesh", "nan.obj")
case("empty.obj", b"", "mesh", "empty.obj")
case("garbage.obj", garbage, "mesh", "garbage.obj")
case("absurd.obj", "v 1e300 0 0\nv -1e300 0 0\nv 0 1e300 0\nf 1 2 3\n", "mesh", "absurd.obj")
gltf = json.loads(seed("gltf", "tetra.gltf"))
case("truncated.gltf", json.dumps(gltf)[:200], "mesh", "truncated.gltf")
lying = json.loads(json.dumps(gltf))
lying["accessors"][0]["count"] = 100000
case("count-lies.gltf", json.dumps(lying), "mesh", "count-lies.gltf")
wrong = json.loads(json.dumps(gltf))
wrong["nodes"][0]["translation"] = "up"
case("wrong-type.gltf", json.dumps(wrong), "mesh", "wrong-type.gltf")
glb = seed("glb", "tetra.glb")
case("truncated.glb", glb[:100], "mesh", "truncated.glb")
case("garbage.glb", b"glTF" + garbage, "mesh", "garbage.glb")
ply_cube = seed("ply", "cube.ply")
bad_face = bytearray(ply_cube)
struct.pack_into("<i", bad_face, len(bad_face) - 4, 12345)
case("face-index.ply", bytes(bad_face), "mesh", "face-index.ply")

# CityJSON.
city = json.loads(seed("cityjson", "block.city.json"))
case("truncated.city.json", json.dumps(city)[:300], "cityjson", "truncated.city.json")
w = json.loads(json.dumps(city))
w["vertices"] = "many"
case("wrong-type.city.json", json.dumps(w), "cityjson", "wrong-type.city.json")
w = json.loads(json.dumps(city))
w["vertices"] = w["vertices"][:2]
case("index-out-of-range.city.json", json.dumps(w), "cityjson", "index-out-of-range.city.json")
w = json.loads(json.dumps(city))
w.setdefault("transform", {"translate": [0, 0, 0]})["scale"] = [1e308, 1e308, 1e308]
w["vertices"] = [[v[0] * 10 + 10, v[1] * 10 + 10, v[2] * 10 + 10] for v in w["vertices"]]
case("infinite.city.json", json.dumps(w), "cityjson", "infinite.city.json")
case("utf8.city.json", b'{"type": "CityJSON", "version": "\xff\xfe"}', "cityjson", "utf8.city.json")
case("empty.city.json", b"", "cityjson", "empty.city.json")

# OpenStreetMap.
osm = seed("osm", "block.osm").decode()
case("truncated.osm", osm[:400], "osm", "truncated.osm")
case("not-osm.osm", "<html><body>Not found</body></html>", "osm", "not-osm.osm")
case("nan.osm", osm.replace('lat="60.1700" lon="24.9400"', 'lat="nan" lon="24.9400"'), "osm", "nan.osm")
case("empty.osm", b"", "osm", "empty.osm")
case("utf8.osm", b"<?xml version='1.0'?><osm>\xff\xfe</osm>", "osm", "utf8.osm")
case("garbage.osm.pbf", garbage, "osm", "garbage.osm.pbf")
pbf = seed("pbf", "block.osm.pbf")
case("truncated.osm.pbf", pbf[:100], "osm", "truncated.osm.pbf")

# Scenarios (their map is the test's good ground.xyz).
good = '[map]\npath = "ground.xyz"\n[space]\nmin = [0.0, 0.0, 0.0]\nmax = [20.0, 20.0, 8.0]\nvoxel_m = 0.4\n[[sensors]]\nmodel = "vlp16"\npose = { x = 10.1, y = 10.1, z = 2.0 }\n'
case("utf8.toml", good.encode() + b"# \xff\xfe\n", "scenario", "utf8.toml")
case("wrong-type.toml", good.replace("voxel_m = 0.4", 'voxel_m = "big"'), "scenario", "voxel_m")
case("absurd-dims.toml", good.replace("voxel_m = 0.4", "voxel_m = 0.0001"), "scenario", "voxel")
case("nan-space.toml", good.replace("min = [0.0, 0.0, 0.0]", "min = [nan, 0.0, 0.0]"), "scenario", "space")
case("empty.toml", b"", "scenario", "map")
case("min-above-max.toml", good.replace("min = [0.0, 0.0, 0.0]", "min = [30.0, 0.0, 0.0]"), "scenario", "space")
case("pose-outside.toml", good.replace("x = 10.1", "x = 500.0"), "scenario", "sensors[0].pose")
case("garbage.toml", garbage, "scenario", "garbage.toml")

# Sensor models (given as the scenario's model_file).
case("wrong-type-sensor.toml", "name='t'\nkind='spinning_lidar'\nrange_m=100\nhorizontal_resolution_deg=0.2\nelevations_deg='many'\n", "sensor", "elevations_deg")
case("negative-range-sensor.toml", "name='t'\nkind='spinning_lidar'\nrange_m=-5\nhorizontal_resolution_deg=0.2\nelevations_deg=[0]\n", "sensor", "range_m")
case("absurd-beams-sensor.toml", "name='t'\nkind='spinning_lidar'\nrange_m=100\nhorizontal_resolution_deg=0.000000001\nelevations_deg=[0, 1]\n", "sensor", "beams per pose")
case("absurd-rays-camera.toml", "name='c'\nkind='camera'\nrange_m=60\nhorizontal_fov_deg=90\nvertical_fov_deg=60\nsample_rays=100000000000\n", "sensor", "sample_rays")
case("empty-sensor.toml", b"", "sensor", "empty-sensor.toml")
case("utf8-sensor.toml", b"name='\xff'\n", "sensor", "utf8-sensor.toml")

# Pose lists (evaluate --poses).
case("words-poses.csv", "x,y,z\n1,2,three\n", "poses", "line 2")
case("nan-poses.csv", "x,y,z\n1,nan,3\n", "poses", "nan-poses.csv")
case("empty-poses.csv", b"", "poses", "empty-poses.csv")
case("utf8-poses.csv", b"x,y,z\n1,2,\xff\n", "poses", "utf8-poses.csv")

# GeoJSON target areas (a ground-coverage scenario's [[target_areas]] geojson).
case("truncated.geojson", '{"type": "FeatureCollection", "features": [', "geojson", "truncated.geojson")
case("wrong-geometry.geojson", json.dumps({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": "square"}}), "geojson", "wrong-geometry.geojson")
case("infinite.geojson", '{"type": "Polygon", "coordinates": [[[0, 0], [1e999, 0], [1, 1], [0, 0]]]}', "geojson", "infinite.geojson")
case("empty.geojson", b"", "geojson", "empty.geojson")

with open(os.path.join(HERE, "cases.csv"), "w") as f:
    f.write("file,fed_as,message_contains\n")
    for c in cases:
        f.write(",".join(c) + "\n")
print(len(cases), "cases")
