# %% [markdown]
# # roadsight quickstart
#
# The shipped Helsinki site (Kaivokatu, central Helsinki, built from OpenStreetMap; (c)
# OpenStreetMap contributors, ODbL 1.0): a reference Pandar40P on the traffic signal nearest the
# centre, as in Kim et al. 2023. We score a grid of candidate poses for a second lidar into a
# heat map of LO (the voxels its beams traverse up to the first occupied one, together with the
# reference), place two lidars from it one after another, and let CMA-ES refine the placement.
#
# Run it from anywhere in the repository: `python python/examples/quickstart.py [OUT_DIR]`; the
# notebook `quickstart.ipynb` is the same code (`python python/examples/make_notebook.py` makes it).

# %%
import os
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import roadsight


def repository_root() -> Path:
    """The folder holding examples/helsinki, looking up from here."""
    here = Path(globals().get("__file__", Path.cwd() / "quickstart.py")).resolve().parent
    for folder in [here, *here.parents]:
        if (folder / "examples" / "helsinki" / "kim.toml").exists():
            return folder
    raise SystemExit("run this inside the roadsight repository (it reads examples/helsinki)")


ROOT = repository_root()
# Where the figure and the CMA-ES run go: the script's argument, else $ROADSIGHT_QUICKSTART_OUT,
# else quickstart-out/ here.
args = sys.argv[1:2] if "__file__" in globals() else []
OUT = Path(args[0] if args else os.environ.get("ROADSIGHT_QUICKSTART_OUT", "quickstart-out"))
OUT.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## The space
# `kim.toml` gives the map, the 160 x 160 x 25.6 m space of 0.4 m voxels and the reference lidar.

# %%
scenario = roadsight.Scenario.from_file(ROOT / "examples" / "helsinki" / "kim.toml")
space = scenario.space()
lidar = roadsight.sensor("pandar40p")
print(space)
print("reference alone:", space.evaluate()["lo"], "voxels")

# %% [markdown]
# ## A heat map of candidate poses
# Every 4 m over the central 120 x 120 m, 6 m up, untilted: one call scores them all, in
# parallel, beside the reference.

# %%
xs = np.arange(-60.0, 60.1, 4.0)
ys = np.arange(-60.0, 60.1, 4.0)
gx, gy = np.meshgrid(xs, ys, indexing="xy")
poses = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, 6.0), np.zeros((gx.size, 3))])
t = time.perf_counter()
lo = space.score_poses(lidar, poses)
print(f"{len(poses)} poses scored in {time.perf_counter() - t:.1f} s")
heat = lo.reshape(gx.shape)

# %% [markdown]
# ## Two lidars, one after another
# The best cell of the map, then the map again beside the reference and the first.

# %%
reference = [(lidar, scenario.sensors[0]["pose"], "reference")]
first = poses[np.argmax(lo)]
placed = reference + [(lidar, first, "grid #1")]
lo2 = space.score_poses(lidar, poses, fixed=placed)
second = poses[np.argmax(lo2)]
placed.append((lidar, second, "grid #2"))
grid_result = space.evaluate(placed)
print("grid placement:", grid_result["lo"], "voxels")
for s in grid_result["sensors"]:
    print(f"  {s['label']:10} at ({s['pose']['x']:6.1f}, {s['pose']['y']:6.1f}) gain {s['gain']}")

# %% [markdown]
# ## CMA-ES, from the scenario
# The same question for the library's optimiser (one searched sensor after another, tilt
# included), with a progress callback.

# %%
def progress(step, best, evaluations):
    if best is not None and step % 40 == 0:
        print(f"  step {step}: best LO {best:,.0f} after {evaluations} poses")


result = scenario.optimize(OUT / "cmaes", method="cmaes", evaluations=160, seed=1, progress=progress, report=False)
print("CMA-ES placement:", result["lo"], "voxels")

# %% [markdown]
# ## The figure

# %%
fig, ax = plt.subplots(figsize=(7, 6))
extent = [xs[0] - 2.0, xs[-1] + 2.0, ys[0] - 2.0, ys[-1] + 2.0]
im = ax.imshow(heat / 1e6, origin="lower", extent=extent, cmap="viridis")
fig.colorbar(im, ax=ax, label="LO with the reference (million voxels)")
# Buildings and poles: occupied voxels 3 m or more above the space's floor.
x0, y0, z0 = space.min
above = int(round(3.0 / space.voxel_m))
occupied = space.weighted_mask()[:, :, above:].any(axis=2)
x1, y1, _ = space.max
ax.contour(occupied.T.astype(float), levels=[0.5], colors="white", linewidths=0.5, extent=[x0, x1, y0, y1])
ref = scenario.sensors[0]["pose"]
ax.plot(ref[0], ref[1], "w^", ms=9, label="reference")
ax.plot(first[0], first[1], "ro", ms=8, label="grid #1")
ax.plot(second[0], second[1], "rs", ms=8, label="grid #2")
for s in result["sensors"][1:]:
    ax.plot(s["pose"]["x"], s["pose"]["y"], "y*", ms=12)
ax.plot([], [], "y*", ms=12, label="CMA-ES")
ax.set_xlim(extent[0], extent[1])
ax.set_ylim(extent[2], extent[3])
ax.set_xlabel("x (m, east)")
ax.set_ylabel("y (m, north)")
ax.set_title("A second Pandar40P beside the reference, Helsinki")
ax.legend(loc="lower left", fontsize=8)
fig.tight_layout()
fig.savefig(OUT / "heatmap.png", dpi=110)
print("wrote", OUT / "heatmap.png")
