"""Control measurements for the adjustment: ground control points, control lines, GPS.

Three JSON files, all in the model's world frame (metres) and with pixel coordinates in
the OpenCV convention (centre of the top-left pixel = (0, 0)), distorted, as measured in
the photo:

``gcp.json``::

    {"points": [{"id": "GCP01", "xyz": [X, Y, Z], "sigma": 0.02,
                 "observations": [{"image": "IMG_0001.jpg", "xy": [x, y]}, ...]}, ...]}

``lines.json`` (image points measured anywhere along a model edge; ``sigma_px`` optional)::

    {"lines": [{"id": "L01", "endpoints": [[X, Y, Z], [X, Y, Z]], "sigma_px": 0.5,
                "observations": [{"image": "IMG_0001.jpg", "points": [[x, y], ...]}]}]}

``gps.json`` (camera-centre priors; ``sigma`` per axis, metres)::

    {"sigma": [sx, sy, sz], "positions": {"IMG_0001.jpg": [X, Y, Z], ...}}

Readers validate everything and raise InputError naming the file and the entry; writers
write atomically. Extra keys (e.g. a ``name``) are kept on read as ``extra`` and ignored.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gltex.errors import InputError
from gltex.io.atomic import atomic_write_text


@dataclass
class ControlPoint:
    """A ground control point: world position ``xyz`` (m), its standard deviation
    ``sigma`` (m, per axis) and its image measurements ``(image_name, xy (2,))``."""

    id: str
    xyz: np.ndarray
    sigma: float
    observations: list[tuple[str, np.ndarray]] = field(default_factory=list)
    extra: dict = field(default_factory=dict)


@dataclass
class ControlLine:
    """A 3D model edge through ``endpoints`` (2, 3) and the image points measured along
    it, per photo ``(image_name, points (n, 2))``; ``sigma_px`` their standard deviation
    in pixels (None: the adjuster's default)."""

    id: str
    endpoints: np.ndarray
    sigma_px: float | None
    observations: list[tuple[str, np.ndarray]] = field(default_factory=list)
    extra: dict = field(default_factory=dict)


@dataclass
class GpsPriors:
    """Camera-centre priors: ``positions`` per image name (world frame, m) with the
    standard deviation ``sigma`` (3,) per axis (m)."""

    sigma: np.ndarray
    positions: dict[str, np.ndarray]


# --- reading ------------------------------------------------------------------------------

def _load(path) -> tuple[Path, dict]:
    p = Path(path)
    if not p.is_file():
        raise InputError("file not found", p)
    try:
        doc = json.loads(p.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise InputError(f"not valid JSON: {err}", p) from None
    if not isinstance(doc, dict):
        raise InputError("expected a JSON object at the top level", p)
    return p, doc


def _vector(value, n: int, what: str, path: Path) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{what}: expected {n} numbers, got {value!r}", path) from None
    if a.shape != (n,):
        raise InputError(f"{what}: expected {n} numbers, got {value!r}", path)
    if not np.all(np.isfinite(a)):
        raise InputError(f"{what}: not a finite number in {value!r}", path)
    return a


def _positive(value, what: str, path: Path) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(value) or value <= 0:
        raise InputError(f"{what}: expected a positive number, got {value!r}", path)
    return float(value)


def _list(doc: dict, key: str, path: Path) -> list:
    items = doc.get(key)
    if not isinstance(items, list):
        raise InputError(f"expected a list under {key!r}", path)
    return items


def _entry_id(entry, k: int, kind: str, path: Path, seen: set) -> str:
    if not isinstance(entry, dict):
        raise InputError(f"{kind} #{k}: expected an object", path)
    ident = entry.get("id")
    if not isinstance(ident, str) or not ident:
        raise InputError(f"{kind} #{k}: missing string 'id'", path)
    if ident in seen:
        raise InputError(f"{kind} {ident!r} appears twice", path)
    seen.add(ident)
    return ident


def _image_name(obs, where: str, path: Path) -> str:
    if not isinstance(obs, dict) or not isinstance(obs.get("image"), str) or not obs["image"]:
        raise InputError(f"{where}: each observation needs a string 'image'", path)
    return obs["image"]


def read_gcps(path) -> list[ControlPoint]:
    """Read ``gcp.json`` (see the module docstring)."""
    p, doc = _load(path)
    points, seen = [], set()
    for k, e in enumerate(_list(doc, "points", p)):
        ident = _entry_id(e, k, "point", p, seen)
        xyz = _vector(e.get("xyz"), 3, f"point {ident!r} xyz", p)
        sigma = _positive(e.get("sigma"), f"point {ident!r} sigma", p)
        obs = []
        for o in e.get("observations", []):
            name = _image_name(o, f"point {ident!r}", p)
            obs.append((name, _vector(o.get("xy"), 2, f"point {ident!r} in {name}", p)))
        extra = {k2: v for k2, v in e.items() if k2 not in ("id", "xyz", "sigma", "observations")}
        points.append(ControlPoint(ident, xyz, sigma, obs, extra))
    return points


def read_lines(path) -> list[ControlLine]:
    """Read ``lines.json`` (see the module docstring)."""
    p, doc = _load(path)
    lines, seen = [], set()
    for k, e in enumerate(_list(doc, "lines", p)):
        ident = _entry_id(e, k, "line", p, seen)
        ends = e.get("endpoints")
        if not isinstance(ends, list) or len(ends) != 2:
            raise InputError(f"line {ident!r}: 'endpoints' must be two [X, Y, Z]", p)
        endpoints = np.stack([_vector(v, 3, f"line {ident!r} endpoint", p) for v in ends])
        if np.linalg.norm(endpoints[1] - endpoints[0]) < 1e-9:
            raise InputError(f"line {ident!r}: the two endpoints coincide", p)
        sigma = e.get("sigma_px")
        sigma = None if sigma is None else _positive(sigma, f"line {ident!r} sigma_px", p)
        obs = []
        for o in e.get("observations", []):
            name = _image_name(o, f"line {ident!r}", p)
            pts = o.get("points")
            if not isinstance(pts, list) or not pts:
                raise InputError(f"line {ident!r} in {name}: 'points' must be a non-empty "
                                 "list of [x, y]", p)
            obs.append((name, np.stack([_vector(v, 2, f"line {ident!r} in {name}", p)
                                        for v in pts])))
        extra = {k2: v for k2, v in e.items()
                 if k2 not in ("id", "endpoints", "sigma_px", "observations")}
        lines.append(ControlLine(ident, endpoints, sigma, obs, extra))
    return lines


def read_gps(path) -> GpsPriors:
    """Read ``gps.json`` (see the module docstring)."""
    p, doc = _load(path)
    sigma = doc.get("sigma")
    if isinstance(sigma, (int, float)) and not isinstance(sigma, bool):
        sigma = [sigma] * 3
    sig = _vector(sigma, 3, "sigma", p)
    if np.any(sig <= 0):
        raise InputError(f"sigma must be positive, got {sigma!r}", p)
    positions = doc.get("positions")
    if not isinstance(positions, dict):
        raise InputError("expected an object {image_name: [X, Y, Z]} under 'positions'", p)
    return GpsPriors(sig, {str(name): _vector(xyz, 3, f"position of {name}", p)
                           for name, xyz in positions.items()})


# --- writing ------------------------------------------------------------------------------

def _dump(path, doc: dict) -> Path:
    return atomic_write_text(path, json.dumps(doc, indent=1) + "\n")


def write_gcps(path, points: list[ControlPoint]) -> Path:
    return _dump(path, {"points": [
        {"id": c.id, **c.extra, "xyz": [float(v) for v in c.xyz], "sigma": float(c.sigma),
         "observations": [{"image": n, "xy": [float(v) for v in xy]}
                          for n, xy in c.observations]} for c in points]})


def write_lines(path, lines: list[ControlLine]) -> Path:
    out = []
    for ln in lines:
        e = {"id": ln.id, **ln.extra,
             "endpoints": [[float(v) for v in e] for e in ln.endpoints]}
        if ln.sigma_px is not None:
            e["sigma_px"] = float(ln.sigma_px)
        e["observations"] = [{"image": n, "points": np.asarray(pts, float).tolist()}
                             for n, pts in ln.observations]
        out.append(e)
    return _dump(path, {"lines": out})


def write_gps(path, gps: GpsPriors) -> Path:
    return _dump(path, {"sigma": [float(v) for v in gps.sigma],
                        "positions": {n: [float(v) for v in xyz]
                                      for n, xyz in gps.positions.items()}})
