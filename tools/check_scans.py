#!/usr/bin/env python3
"""Reads what `roadsight simulate` wrote with Open3D and numpy, as a detection pipeline would,
and checks it against manifest.json: every frame and sensor present, the point counts, finite
points, labels per point, and (KITTI) one label line per road user with points.

    python3 tools/check_scans.py DIR      # exit 0 when every file reads and agrees

Needs numpy and open3d (pip install open3d).
"""
import json
import os
import sys

import numpy as np
import open3d as o3d


def fail(msg):
    print(f"check_scans: {msg}", file=sys.stderr)
    sys.exit(1)


def main(root):
    m = json.load(open(os.path.join(root, "manifest.json")))
    layout = m["layout"]
    total = 0
    for s in m["sensors"]:
        d = os.path.join(root, s["folder"])
        points = 0
        for f in m["frames"]:
            n = f"{f:06d}"
            if layout == "kitti":
                xyzi = np.fromfile(os.path.join(d, "velodyne", n + ".bin"), dtype=np.float32)
                if xyzi.size % 4:
                    fail(f"{d}/velodyne/{n}.bin: not a multiple of 4 floats")
                xyzi = xyzi.reshape(-1, 4)
                ids = np.fromfile(os.path.join(d, "labels", n + ".label"), dtype=np.uint32)
                if len(ids) != len(xyzi):
                    fail(f"{d}/labels/{n}.label: {len(ids)} labels for {len(xyzi)} points")
                pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(xyzi[:, :3].astype(np.float64)))
                lines = open(os.path.join(d, "label_2", n + ".txt")).read().splitlines()
                users = {int(i) for i in np.unique(ids) if i != 0}
                for line in lines:
                    fields = line.split(" ")
                    if len(fields) != 16:
                        fail(f"{d}/label_2/{n}.txt: {len(fields)} fields in {line!r}")
                if len(lines) != len(users):
                    fail(f"{d}/label_2/{n}.txt: {len(lines)} lines for {len(users)} road users with points")
                if sum(int(l.split(" ")[15]) for l in lines) != int((ids != 0).sum()):
                    fail(f"{d}/label_2/{n}.txt: the points per box do not add up to the labelled points")
                xyz = np.asarray(pc.points)
            else:
                path = os.path.join(d, n + ".pcd")
                t = o3d.t.io.read_point_cloud(path)
                if "label" not in t.point:
                    fail(f"{path}: Open3D finds no label field")
                legacy = o3d.io.read_point_cloud(path)
                xyz = np.asarray(legacy.points)
                if len(t.point.label) != len(xyz):
                    fail(f"{path}: {len(t.point.label)} labels for {len(xyz)} points")
                if layout == "opencood":
                    # OpenCOOD's pcd_to_np: the intensity is the colours' first channel.
                    if np.asarray(legacy.colors).shape != xyz.shape:
                        fail(f"{path}: no colours for OpenCOOD's intensity")
                    yaml = open(os.path.join(d, n + ".yaml")).read()
                    if "lidar_pose: [" not in yaml or "vehicles:" not in yaml:
                        fail(f"{d}/{n}.yaml: no lidar_pose or vehicles")
            if not np.isfinite(xyz).all():
                fail(f"{d} frame {n}: a point is not finite")
            points += len(xyz)
        if points != s["points"]:
            fail(f"{d}: {points} points read, the manifest says {s['points']}")
        total += points
    if total != m["points"]:
        fail(f"{total} points read, the manifest says {m['points']}")
    print(f"check_scans: {layout}: {len(m['frames'])} frames of {len(m['sensors'])} sensors, {total} points read with Open3D {o3d.__version__}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        fail("usage: check_scans.py DIR (a folder written by roadsight simulate)")
    main(sys.argv[1])
