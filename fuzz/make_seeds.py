"""Writes the seed inputs of every fuzz target into fuzz/seeds/<target>/ (named, committed; the
corpora in fuzz/corpus/ grew from them by fuzzing). Needs laspy, lazrs and osmium from PyPI."""
import json
import os
import shutil
import struct
import sys

import laspy
import numpy as np
import osmium

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def put(target, name, data):
    d = os.path.join(HERE, "seeds", target)
    os.makedirs(d, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(d, name), mode) as f:
        f.write(data)


def copy(target, name, src):
    with open(os.path.join(ROOT, src), "rb") as f:
        put(target, name, f.read())


pts = np.array([[0.0, 0.0, 0.0], [1.5, 2.0, 0.25], [3.0, -1.0, 4.0], [2.0, 2.0, 2.0]])

# LAS 1.2 and 1.4, with classes.
for version, fmt in [("1.2", 1), ("1.4", 6)]:
    h = laspy.LasHeader(point_format=fmt, version=version)
    h.scales = [0.01, 0.01, 0.01]
    h.offsets = [0.0, 0.0, 0.0]
    las = laspy.LasData(h)
    las.x, las.y, las.z = pts[:, 0], pts[:, 1], pts[:, 2]
    las.classification = np.array([2, 6, 5, 1], dtype=np.uint8)
    path = os.path.join("/tmp", f"seed{fmt}.las")
    las.write(path)
    with open(path, "rb") as f:
        put("las", f"v{version}.las", f.read())
# A tiny LAZ (laspy with its lazrs backend): a large seed would slow every execution.
h = laspy.LasHeader(point_format=1, version="1.2")
h.scales = [0.01, 0.01, 0.01]
h.offsets = [0.0, 0.0, 0.0]
las = laspy.LasData(h)
las.x, las.y, las.z = pts[:, 0], pts[:, 1], pts[:, 2]
las.classification = np.array([2, 6, 5, 1], dtype=np.uint8)
las.write("/tmp/tiny.laz")
with open("/tmp/tiny.laz", "rb") as f:
    put("laz", "tiny.laz", f.read())

# PCD: ascii, binary, and the fixture's binary_compressed.
head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\n"
put("pcd", "ascii.pcd", head + "DATA ascii\n" + "".join(f"{x} {y} {z}\n" for x, y, z in pts))
put("pcd", "binary.pcd", (head + "DATA binary\n").encode() + pts.astype("<f4").tobytes())
copy("pcd", "compressed.pcd", "crates/roadsight/tests/fixtures/small_compressed.pcd")

# PLY: points ascii, a binary cube with faces.
put("ply", "ascii.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + "".join(f"{x} {y} {z}\n" for x, y, z in pts))
cube = [[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)]
faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
body = b"".join(struct.pack("<3f", *v) for v in cube) + b"".join(struct.pack("<B4i", 4, *f) for f in faces)
put("ply", "cube.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n" + body)

put("xyz", "points.xyz", "".join(f"{x} {y} {z}\n" for x, y, z in pts))
put("csv", "points.csv", "x,y,z,classification\n" + "".join(f"{x},{y},{z},2\n" for x, y, z in pts))
put("poses", "poses.csv", "x,y,z,roll_deg,pitch_deg,yaw_deg\n1,2,4.5,0,0,0\n-3,4,5,1.5,-2,90\n")
put("traffic", "traffic.csv", "frame,id,class,x,y,z,length_m,width_m,height_m,yaw_deg\n0,1,car,-10,2,0,4.5,1.8,1.5,0\n0,2,pedestrian,3,9,0,0.5,0.5,1.75,90\n1,1,car,-9,2,0,4.5,1.8,1.5,0\n")
put("fcd", "fcd.xml", """<?xml version="1.0" encoding="UTF-8"?>
<fcd-export>
 <timestep time="0.00">
  <vehicle id="a" x="24.94010" y="60.17010" angle="90.00" type="bus1" speed="5" pos="1" lane="e_0" slope="0"/>
  <person id="p" x="24.94000" y="60.17000" angle="180.00" speed="1.2" pos="0" edge="e" slope="0"/>
 </timestep>
 <timestep time="0.10">
  <vehicle id="a" x="24.94011" y="60.17010" angle="90.00" type="bus1" speed="5" pos="1.5" lane="e_0" slope="0"/>
 </timestep>
</fcd-export>
""")

# OSM XML: a building, a signal, a road; and the same as PBF.
osm = """<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6" generator="roadsight seeds">
 <node id="1" lat="60.1700" lon="24.9400"/>
 <node id="2" lat="60.1700" lon="24.9402"/>
 <node id="3" lat="60.1702" lon="24.9402"/>
 <node id="4" lat="60.1702" lon="24.9400"/>
 <node id="5" lat="60.1699" lon="24.9401"><tag k="highway" v="traffic_signals"/></node>
 <node id="6" lat="60.1698" lon="24.9390"/>
 <node id="7" lat="60.1698" lon="24.9410"/>
 <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/><tag k="building" v="yes"/><tag k="building:levels" v="3"/></way>
 <way id="11"><nd ref="6"/><nd ref="7"/><tag k="highway" v="residential"/><tag k="lanes" v="2"/></way>
</osm>
"""
put("osm", "block.osm", osm)
with open("/tmp/seed.osm", "w") as f:
    f.write(osm)
if os.path.exists("/tmp/seed.osm.pbf"):
    os.remove("/tmp/seed.osm.pbf")
w = osmium.SimpleWriter("/tmp/seed.osm.pbf")
for o in osmium.FileProcessor("/tmp/seed.osm"):
    if o.is_node():
        w.add_node(o)
    elif o.is_way():
        w.add_way(o)
w.close()
with open("/tmp/seed.osm.pbf", "rb") as f:
    put("pbf", "block.osm.pbf", f.read())

copy("cityjson", "block.city.json", "examples/cityjson/block.city.json")

put("obj", "cube.obj", "".join(f"v {x} {y} {z}\n" for x, y, z in cube) + "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces))

# glTF with a base64 buffer, and the same as GLB.
tri = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
idx = [0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3]
vb = b"".join(struct.pack("<3f", *v) for v in tri)
ib = b"".join(struct.pack("<H", i) for i in idx)
buf = vb + ib
doc = {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "translation": [1, 2, 3]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
        {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"},
    ],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(vb)}, {"buffer": 0, "byteOffset": len(vb), "byteLength": len(ib)}],
    "buffers": [{"byteLength": len(buf)}],
}
import base64
gltf = dict(doc)
gltf["buffers"] = [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}]
put("gltf", "tetra.gltf", json.dumps(gltf))
j = json.dumps(doc).encode()
j += b" " * ((4 - len(j) % 4) % 4)
b = buf + b"\0" * ((4 - len(buf) % 4) % 4)
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(j) + 8 + len(b)) + struct.pack("<I4s", len(j), b"JSON") + j + struct.pack("<I4s", len(b), b"BIN\0") + b
put("glb", "tetra.glb", glb)

put("geojson", "polygon.geojson", json.dumps({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[24.94, 60.17], [24.941, 60.17], [24.941, 60.171], [24.94, 60.17]]]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [24.9405, 60.1705]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [[[[0, 0], [10, 0], [10, 10], [0, 0]]]]}}]}))
copy("geojson", "poles.geojson", "examples/helsinki/poles.geojson")

for name in ["scenario.toml", "optimize.toml", "autoscoop.toml", "placement.toml"]:
    copy("scenario", name, f"examples/intersection/{name}")
copy("scenario", "kim.toml", "examples/helsinki/kim.toml")
for f in sorted(os.listdir(os.path.join(ROOT, "crates/roadsight/sensors"))) if os.path.isdir(os.path.join(ROOT, "crates/roadsight/sensors")) else []:
    copy("sensor", f, f"crates/roadsight/sensors/{f}")
put("sensor", "custom.toml", "name='t'\nkind='spinning_lidar'\nrange_m=9\nmin_range_m=0.7\nhorizontal_resolution_deg=3\nelevations_deg=[-60, -30, -10, -2, 0, 0.5, 3, 20, 45, 89]\n")
put("sensor", "camera.toml", "name='c'\nkind='camera'\nrange_m=60\nhorizontal_fov_deg=90\nvertical_fov_deg=60\nsample_rays=1200\n")
print("seeds written")
