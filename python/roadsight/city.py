"""City-wide plans: every signal-controlled junction of an area a site of its own, one budget
shared by marginal gain (``roadsight city plan``), on this machine or on a Ray cluster.

    import roadsight.city
    result = roadsight.city.plan("district.osm.pbf", "plan/", bbox=(24.93, 60.16, 24.96, 60.18),
                                 budget=40, engine="ray")

With ``engine="ray"`` each site is one Ray task (the map and its candidates built in the task,
from the extract every worker reads at the same path), and the results are merged into ``out``
exactly as ``engine="local"`` and the command line merge them: the same ``city.csv``. Call
``ray.init(address=...)`` first to use an existing cluster; otherwise a local one is started.
"""

from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Union

from . import _roadsight
from ._errors import BadInput, Error

#: The defaults of :func:`plan`'s settings, read from the library (the command line's too).
DEFAULTS: Dict[str, Any] = dict(_roadsight.CITY_DEFAULTS)

_Path = Union[str, "PathLike[str]"]
_BBox = Union[str, Sequence[float]]

__all__ = ["junctions", "merge", "plan", "site"]


def junctions(osm: _Path, *, bbox: Optional[_BBox] = None, polygon: Optional[_Path] = None, radius: float = 30.0) -> List[Dict[str, Any]]:
    """The junctions of the area: its ``highway=traffic_signals`` nodes clustered within
    ``radius`` metres (id, lat, lon, signals)."""
    return _roadsight.city_junctions(osm, dict(bbox=bbox, polygon=polygon, radius=radius))


def site(out: _Path, junction: str) -> Dict[str, Any]:
    """Builds and places one site of the plan in ``out`` (what a Ray task runs); ``site.json``'s
    keys."""
    return _roadsight.city_site(out, junction)


def merge(
    out: _Path, budget: Optional[int] = None, *, report: bool = True, clouds: bool = False
) -> Dict[str, Any]:
    """``roadsight city merge``: the budget shared among the finished sites of ``out``, and
    each site's report of the sensors it is given (``sites/ID/report/``; none with
    ``report=False``, with coverage clouds and 3D view with ``clouds=True``); ``city.json``'s
    keys."""
    return _roadsight.city_merge(out, budget, report=report, clouds=clouds)


def _ray():
    try:
        import ray
    except ImportError as e:
        raise Error(
            "engine='ray' needs Ray: pip install 'ray[default]' (or engine='local' to use this machine's cores)"
        ) from e
    return ray


def plan(
    osm: _Path,
    out: _Path,
    *,
    bbox: Optional[_BBox] = None,
    polygon: Optional[_Path] = None,
    sensors_per_site: Optional[int] = None,
    budget: Optional[int] = None,
    budget_price: Optional[float] = None,
    price: Optional[float] = None,
    method: Optional[str] = None,
    radius: Optional[float] = None,
    site_radius: Optional[float] = None,
    spacing: Optional[float] = None,
    voxel: Optional[float] = None,
    model: Optional[str] = None,
    resume: bool = False,
    report: bool = True,
    clouds: bool = False,
    engine: str = "local",
    progress: Optional[Callable[[int, Optional[float], Optional[int]], Any]] = None,
) -> Dict[str, Any]:
    """``roadsight city plan``: ``city.json``'s keys. ``engine="local"`` runs the sites in
    parallel over this machine's cores (the command line's job); ``engine="ray"`` runs one Ray
    task per site and merges them the same way. ``progress(sites_done, None, None)`` is called
    as sites finish. A setting left out (``None``) takes the command line's default, as
    ``DEFAULTS`` lists them (``sensors_per_site`` 2, ``method`` "greedy", ``radius`` 30 m, ...).
    Each site gets a light report of the sensors the city gives it; ``report=False`` writes
    none and ``clouds=True`` adds its coverage clouds and 3D view (``--no-report``,
    ``--clouds``)."""
    settings: Dict[str, Any] = dict(
        bbox=bbox,
        polygon=polygon,
        sensors_per_site=sensors_per_site,
        budget=budget,
        budget_price=budget_price,
        price=price,
        method=method,
        radius=radius,
        site_radius=site_radius,
        spacing=spacing,
        voxel=voxel,
        model=model,
        resume=resume,
    )
    if engine == "local":
        return _roadsight.city_plan(
            osm, out, settings, progress=progress, report=report, clouds=clouds
        )
    if engine != "ray":
        raise BadInput(f'engine: "{engine}" is not known; use "local" or "ray"')
    ray = _ray()
    todo = _roadsight.city_prepare(osm, out, settings)
    if not ray.is_initialized():
        ray.init()
    task = ray.remote(_site_task)
    pending = [task.remote(str(out), j) for j in todo]
    done = 0
    while pending:
        ready, pending = ray.wait(pending, num_returns=1)
        ray.get(ready)
        done += len(ready)
        if progress is not None:
            progress(done, None, None)
    return merge(out, report=report, clouds=clouds)


def _site_task(out: str, junction: str) -> str:
    """One Ray task: one site, its files written into the plan's folder."""
    from roadsight import _roadsight as native

    native.city_site(out, junction)
    return junction
