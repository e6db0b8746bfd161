#!/usr/bin/env python3
"""Writes examples/intersection/traffic.csv: 10 s of hand-laid traffic at 10 Hz on the
synthetic intersection (road A along x, |y| < 8 m; road B along y, |x| < 7 m; sidewalks 4 m
wide beyond them). Cars, a truck and a bus keep their lanes at constant speed, cyclists ride
by the kerb, pedestrians walk the sidewalks. Deterministic: no randomness.

    python3 tools/sample_traffic.py > examples/intersection/traffic.csv
"""

RATE = 10.0
FRAMES = 100
HALF = 80.0  # the sample's extent along x
DIMS = {
    "car": (4.5, 1.8, 1.5),
    "truck": (10.0, 2.5, 3.5),
    "bus": (12.0, 2.55, 3.2),
    "bicycle": (1.8, 0.65, 1.7),
    "pedestrian": (0.5, 0.5, 1.75),
}

# (class, start x, start y, heading deg ccw from east, speed m/s)
USERS = [
    ("car", -60.0, -2.0, 0.0, 11.0),
    ("truck", -45.0, -6.0, 0.0, 8.0),
    ("car", -30.0, -6.0, 0.0, 8.5),
    ("car", -10.0, -2.0, 0.0, 10.0),
    ("car", 70.0, 2.0, 180.0, 12.0),
    ("bus", 55.0, 6.0, 180.0, 7.0),
    ("car", 30.0, 2.0, 180.0, 10.5),
    ("car", 5.0, 6.0, 180.0, 9.0),
    ("car", 3.5, -34.0, 90.0, 8.0),
    ("car", -3.5, 34.0, 270.0, 8.0),
    ("car", 3.5, -60.0, 90.0, 9.0),
    ("bicycle", -50.0, -7.3, 0.0, 5.0),
    ("bicycle", 40.0, 7.3, 180.0, 4.5),
    ("pedestrian", -40.0, -10.0, 0.0, 1.3),
    ("pedestrian", -20.0, -10.5, 180.0, 1.4),
    ("pedestrian", 15.0, 10.0, 0.0, 1.2),
    ("pedestrian", 35.0, 11.0, 180.0, 1.5),
    ("pedestrian", -9.0, -25.0, 90.0, 1.3),
    ("pedestrian", 9.5, 20.0, 270.0, 1.3),
]


def main():
    import math

    print("frame,id,class,x,y,z,length_m,width_m,height_m,yaw_deg")
    for f in range(FRAMES):
        t = f / RATE
        for i, (cls, x0, y0, yaw, v) in enumerate(USERS, start=1):
            a = math.radians(yaw)
            x = x0 + v * t * math.cos(a)
            y = y0 + v * t * math.sin(a)
            if abs(x) > HALF or abs(y) > 36.0:
                continue
            l, w, h = DIMS[cls]
            print(f"{f},{i},{cls},{x:.3f},{y:.3f},0.000,{l},{w},{h},{yaw:.1f}")


if __name__ == "__main__":
    main()
