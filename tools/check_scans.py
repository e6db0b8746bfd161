#!/usr/bin/env python3
"""Reads what `roadsight simulate` wrote with Open3D and numpy, as a detection pipeline would,
and checks it against manifest.json: every frame and sensor present, the point counts, finite
points, labels per point, and (KITTI) one label line per road user with points.

    python3 tools/check_scans.py DIR      # exit 0 when every file reads and agrees

Needs numpy and open3d (pip install open3d).
"""
import json
import math
import os
import sys

import numpy as np
import open3d as o3d


def x_to_world(pose):
    """OpenCOOD's transformation_utils.x_to_world: [x, y, z, roll, yaw, pitch], degrees."""
    x, y, z, roll, yaw, pitch = pose
    cy, sy = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    cr, sr = math.cos(math.radians(roll)), math.sin(math.radians(roll))
    cp, sp = math.cos(math.radians(pitch)), math.sin(math.radians(pitch))
    m = np.identity(4)
    m[0, 3], m[1, 3], m[2, 3] = x, y, z
    m[0, 0] = cp * cy
    m[0, 1] = cy * sp * sr - sy * cr
    m[0, 2] = -cy * sp * cr - sy * sr
    m[1, 0] = sy * cp
    m[1, 1] = sy * sp * sr + cy * cr
    m[1, 2] = -sy * sp * cr + cy * sr
    m[2, 0] = sp
    m[2, 1] = -cp * sr
    m[2, 2] = cp * cr
    return m


def opencood_yaml(path):
    """lidar_pose and vehicles of a roadsight OpenCOOD yaml (the subset it writes)."""
    pose, vehicles, current = None, {}, None
    for line in open(path):
        if line.startswith("lidar_pose:"):
            pose = json.loads(line.split(":", 1)[1])
        elif line.startswith("  ") and not line.startswith("    ") and line.strip().endswith(":"):
            current = int(line.strip()[:-1])
            vehicles[current] = {}
        elif line.startswith("    ") and current is not None:
            key, value = line.strip().split(":", 1)
            value = value.strip()
            vehicles[current][key] = json.loads(value) if value.startswith("[") or value[0].isdigit() else value
    return pose, vehicles


def inside(local, half, what):
    """Points (n, 3) in a box's frame within its half sizes, to a millimetre."""
    out = np.abs(local) > np.asarray(half) + 1e-3
    if out.any():
        fail(f"{what}: {int(out.any(axis=1).sum())} of {len(local)} points of the road user lie outside its box")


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
                # Each road user's points inside a label_2 box: bottom centre, h w l, heading
                # about z, all in the sensor frame. KITTI boxes turn about z alone, so for a
                # tilted sensor a box stands off the road user's by up to the tilt: allowed.
                pose = s["pose"]
                tilt = math.acos(min(1.0, math.cos(math.radians(pose["roll_deg"])) * math.cos(math.radians(pose["pitch_deg"]))))
                for i in users:
                    p = xyz[ids == i]
                    best = None
                    for line in lines:
                        f_ = line.split(" ")
                        h, w, l = map(float, f_[8:11])
                        loc = np.array(list(map(float, f_[11:14])))
                        ry = float(f_[14])
                        c, s_ = math.cos(ry), math.sin(ry)
                        q = p - (loc + [0, 0, h / 2])
                        local = np.stack([q[:, 0] * c + q[:, 1] * s_, -q[:, 0] * s_ + q[:, 1] * c, q[:, 2]], 1)
                        tol = 1e-3 + math.sin(tilt) * max(h, w, l)
                        if (np.abs(local) <= np.array([l / 2, w / 2, h / 2]) + tol).all():
                            best = line
                            break
                    if best is None:
                        fail(f"{d}/label_2/{n}.txt: the points of road user {i} lie in no label box")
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
                    pose, vehicles = opencood_yaml(os.path.join(d, n + ".yaml"))
                    if pose is None:
                        fail(f"{d}/{n}.yaml: no lidar_pose")
                    # As OpenCOOD projects: lidar -> world by x_to_world(lidar_pose), world ->
                    # object by the inverse of x_to_world(location + center, angle).
                    labels = t.point.label.numpy().reshape(-1)
                    hom = np.c_[xyz, np.ones(len(xyz))]
                    world = hom @ x_to_world(pose).T
                    for i in np.unique(labels):
                        if i == 0:
                            continue
                        v = vehicles.get(int(i))
                        if v is None:
                            fail(f"{d}/{n}.yaml: no vehicle {int(i)}, whose points the .pcd has")
                        loc = np.add(v["location"], v["center"])
                        obj = x_to_world([*loc, *v["angle"]])
                        local = (world[labels == i] @ np.linalg.inv(obj).T)[:, :3]
                        inside(local, v["extent"], f"{d}/{n}.yaml vehicle {int(i)}")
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
