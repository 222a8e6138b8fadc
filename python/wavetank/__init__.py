"""wavetank from Python: scenes, runs, references, comparisons and result directories.

    import wavetank
    sc = wavetank.scene("experiments/scenes/paper_fig4.toml", set={"model.s": 0.9})
    r = wavetank.run(sc)                 # heights [S, ny, nx], series (structured array), meta (dict)
    ref = wavetank.reference(sc, "lattice")
    errs = wavetank.compare(r, ref)      # per-snapshot error norms (ref is the reference)
    res = wavetank.load("/tmp/fig4")     # any result directory written by wavetank

Bad input raises wavetank.SceneError; its .key names the scene key.
"""
import json
import math
import os

import numpy as np

from . import _wavetank

__all__ = ["SceneError", "Result", "scene", "scene_from_dict", "run", "reference", "compare", "load",
           "integrators", "models"]


class SceneError(ValueError):
    """A scene that cannot run: .key names the offending key, str() says why."""

    def __init__(self, key, message):
        super().__init__(message)
        self.key = key


class Result:
    """A run or reference result: heights [S, ny, nx], positions/normals/
    velocities [S, ny, nx, 3] when recorded (velocities: d positions / dt), times and steps of the snapshots, series (a structured array:
    one field per series.csv column) and meta (meta.json as a dict)."""

    def __init__(self, heights, times, steps, series, meta, positions=None, normals=None, velocities=None):
        self.heights = heights
        self.times = np.asarray(times, dtype=float)
        self.steps = np.asarray(steps, dtype=np.int64)
        self.series = series
        self.meta = meta
        self.positions = positions
        self.normals = normals
        self.velocities = velocities

    def to_xarray(self):
        """An xarray Dataset (needs python3-xarray): heights over (t, y, x), series over t_series."""
        import xarray as xr  # optional dependency
        S, ny, nx = self.heights.shape
        h = float(self.meta.get("scene", {}).get("grid", {}).get("h", 1.0))
        data = {"heights": (("t", "y", "x"), self.heights)}
        if self.positions is not None:
            data["positions"] = (("t", "y", "x", "c"), self.positions)
        if self.velocities is not None:
            data["velocities"] = (("t", "y", "x", "c"), self.velocities)
        ds = xr.Dataset(data, coords={"t": self.times, "y": np.arange(ny) * h, "x": np.arange(nx) * h})
        for name in self.series.dtype.names or ():
            if name != "t":
                ds["series_" + name] = (("t_series",), self.series[name])
        if self.series.dtype.names and "t" in self.series.dtype.names:
            ds = ds.assign_coords(t_series=self.series["t"])
        ds.attrs["meta"] = json.dumps(self.meta)
        return ds


def _structured(columns, table):
    table = np.asarray(table, dtype=float).reshape(-1, len(columns))
    out = np.empty(table.shape[0], dtype=[(c, "f8") for c in columns])
    for k, c in enumerate(columns):
        out[c] = table[:, k]
    return out


def _result(d):
    return Result(d["heights"], d["times"], d["steps"], _structured(d["columns"], d["series"]), d["meta"],
                  d.get("positions"), d.get("normals"), d.get("velocities"))


def _overrides(set):
    if set is None:
        return []
    if isinstance(set, dict):
        return ["%s=%s" % (k, _toml_value(v)) for k, v in set.items()]
    return list(set)


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            return "nan" if v != v else ("inf" if v > 0 else "-inf")
        r = repr(v)
        return r if any(ch in r for ch in ".en") else r + ".0"
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError("cannot write %r as a TOML value" % (v,))


def _toml_text(d):
    """A scene dict (tables and arrays of tables, as `wavetank validate` prints them) as TOML text."""
    top, tables, arrays = [], [], []
    for k, v in d.items():
        if k == "source":  # where a scene was read from: provenance, not a key
            continue
        if isinstance(v, list) and not v:  # an empty array of tables: no [[k]] at all
            continue
        if isinstance(v, dict):
            tables.append((k, v))
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            arrays.append((k, v))
        else:
            top.append("%s = %s" % (k, _toml_value(v)))
    lines = top[:]
    for k, t in tables:
        lines.append("[%s]" % k)
        lines += ["%s = %s" % (kk, _toml_value(vv)) for kk, vv in t.items()]
    for k, items in arrays:
        for t in items:
            lines.append("[[%s]]" % k)
            lines += ["%s = %s" % (kk, _toml_value(vv)) for kk, vv in t.items()]
    return "\n".join(lines) + "\n"


def scene(path_or_text, set=None):
    """A scene from a TOML file path (or TOML text containing a newline), with overrides:
    set={"model.s": 0.9} or ["model.s=0.9"]."""
    if "\n" in path_or_text or not os.path.exists(path_or_text):
        if "\n" not in path_or_text and path_or_text.endswith(".toml"):
            return _wavetank.load_scene(path_or_text, _overrides(set))  # a missing file: the C++ message
        return _wavetank.parse_scene(path_or_text, "scene.toml", _overrides(set))
    return _wavetank.load_scene(path_or_text, _overrides(set))


def scene_from_dict(d, set=None):
    """A scene from a dict of tables ({"grid": {"nx": 20}, "disturbance": [{"amplitude": 0.1}]})."""
    return _wavetank.parse_scene(_toml_text(d), "dict", _overrides(set))


def run(sc):
    """Runs the scene with its integrator, in memory: a Result."""
    return _result(_wavetank.run(sc))


def reference(sc, kind="lattice"):
    """An exact linear reference of the scene (lattice, scheme, membrane, water): a Result."""
    return _result(_wavetank.reference(sc, kind))


def compare(a, b):
    """Per-snapshot errors of a against the reference b (Results or result directories):
    a list of dicts with index, t, err_max, err_l2, rel_l2, radial_shift."""
    a = load(a) if isinstance(a, (str, os.PathLike)) else a
    b = load(b) if isinstance(b, (str, os.PathLike)) else b
    return _wavetank.compare(a.heights, list(a.times), json.dumps(a.meta), b.heights, list(b.times),
                             json.dumps(b.meta))


def _read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, dtype=float, ndmin=2)
    if data.size == 0:
        data = np.empty((0, len(header)))
    return _structured(header, data)


def load(directory, xarray=False):
    """Reads any result directory wavetank wrote: a Result (or its xarray Dataset with xarray=True)."""
    d = os.fspath(directory)
    meta_path = os.path.join(d, "meta.json")
    if not os.path.isfile(meta_path):
        raise ValueError("%s is not a wavetank result directory (no meta.json)" % d)
    with open(meta_path) as f:
        meta = json.load(f)
    series = _read_csv(os.path.join(d, "series.csv"))
    snaps = _read_csv(os.path.join(d, "snapshots.csv"))
    heights = np.load(os.path.join(d, "heights.npy"), mmap_mode="r")
    optional = [os.path.join(d, name) for name in ("positions.npy", "normals.npy", "velocities.npy")]
    r = Result(heights, snaps["t"], snaps["step"].astype(np.int64), series, meta,
               *[np.load(p, mmap_mode="r") if os.path.exists(p) else None for p in optional])
    return r.to_xarray() if xarray else r


def integrators():
    """Every registered integrator with its properties."""
    return json.loads(_wavetank.integrators_json())


def models():
    """Every registered model (model.kind) with its keys."""
    return json.loads(_wavetank.models_json())
