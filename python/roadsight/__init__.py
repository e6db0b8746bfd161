"""roadsight: where to mount roadside sensors, from Python.

The same jobs as the ``roadsight`` command line (Kim et al. 2023's lidar occupancy, AutoSCOOP's
ground coverage, the road users seen in traffic), with numpy arrays in and out and the same
JSON keys in the dicts returned::

    import numpy as np
    import roadsight

    space = roadsight.Space.from_file("examples/helsinki/kim.toml")
    lidar = roadsight.sensor("pandar40p")
    lo = space.score_poses(lidar, np.array([[10.0, 5.0, 6.0, 0.0, 0.0, 0.0]]))

Poses are ``[x, y, z, roll_deg, pitch_deg, yaw_deg]``: metres in the site frame (east, north,
up) and degrees, ``R = Rz(yaw) Ry(pitch) Rx(roll)``. Voxel arrays have shape (W, D, H) along
x, y, z.
"""

from ._errors import BadInput, Error, Interrupted
from ._roadsight import METHODS, Scenario, Sensor, Space, __version__, covered_mask, presets, sensor
from . import city

__all__ = [
    "BadInput",
    "city",
    "Error",
    "Interrupted",
    "METHODS",
    "Scenario",
    "Sensor",
    "Space",
    "covered_mask",
    "presets",
    "sensor",
    "__version__",
]
