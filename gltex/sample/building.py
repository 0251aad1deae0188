"""Geometry of the sample scene: a two-block building and its ground, as façades.

Everything is built in the *building frame* b (metres, Z up): the main block spans
x 0..20, y 0..12, eaves at z 10, with a gable roof whose ridge runs along x at y 6, z 13;
a lower wing (flat roof at z 6) spans x 3..11, y -8..0 in front of the main block's south
wall, hiding part of it from oblique views. The ground (z 0) reaches ``ground_margin``
metres beyond the building's bounding box, with the building footprint cut out.

The b frame maps to the world by a rotation of ``yaw_deg`` about Z and a shift:
``world = origin + Rz(yaw) @ (b - B_CENTRE) + offset`` (see ``BuildingFrame``).

Every façade is meshed on shared grid lines (global x, y, z lines, the roof levels
derived from the y lines) so façades meet edge to edge without T-junctions, and vertices
are merged by exact b-frame coordinates. Triangles are counter-clockwise seen from
outside (normal = u_axis x v_axis points out).

Façade frame (one ground-truth texture each): ``u_axis`` is horizontal (image x, to the
right seen from outside), ``v_axis`` points up the façade (image y runs along -v_axis);
the texture's top-left corner is ``top_left`` and one texel is ``texel_size`` metres:
texture pixel coordinates of a point P are
``x = (P - top_left) . u_axis / texel``, ``y = -(P - top_left) . v_axis / texel``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Building-frame dimensions (metres).
MAIN = (0.0, 20.0, 0.0, 12.0)   # x0, x1, y0, y1
EAVE_Z = 10.0
RIDGE_Z = 13.0
RIDGE_Y = 6.0
WING = (3.0, 11.0, -8.0, 0.0)
WING_Z = 6.0
B_CENTRE = np.array([10.0, 2.0, 0.0])  # centre of the footprint's bounding box

FACADE_ORDER = ("main_south", "main_east", "main_north", "main_west", "roof_south",
                "roof_north", "wing_south", "wing_east", "wing_west", "wing_roof", "ground")


@dataclass(frozen=True)
class BuildingFrame:
    """b frame -> world: ``world = origin + offset + Rz(yaw) @ (b - B_CENTRE)``."""

    origin: tuple = (651000.0, 6861000.0, 40.0)
    offset: tuple = (12.5, 37.25, 0.0)   # building centre relative to origin, metres
    yaw_deg: float = 17.0

    @property
    def R(self) -> np.ndarray:
        a = np.deg2rad(self.yaw_deg)
        return np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0],
                         [0.0, 0.0, 1.0]])

    def to_rel(self, b: np.ndarray) -> np.ndarray:
        """b-frame points (n, 3) -> world relative to ``origin`` (n, 3)."""
        return (np.asarray(b, np.float64) - B_CENTRE) @ self.R.T + np.asarray(self.offset)

    def to_world(self, b: np.ndarray) -> np.ndarray:
        return self.to_rel(b) + np.asarray(self.origin)

    def dir_to_world(self, d: np.ndarray) -> np.ndarray:
        return np.asarray(d, np.float64) @ self.R.T

    def from_rel(self, rel: np.ndarray) -> np.ndarray:
        return (np.asarray(rel, np.float64) - np.asarray(self.offset)) @ self.R + B_CENTRE


@dataclass
class Facade:
    """One planar façade: frame, kind and its triangles (building frame)."""

    name: str
    kind: str                     # 'brick', 'plaster', 'roof_tiles', 'gravel', 'ground'
    base: np.ndarray              # (3,) b-frame point with (u, v) = (0, 0)
    u_axis: np.ndarray            # (3,) unit, b frame
    v_axis: np.ndarray            # (3,) unit, b frame
    triangles: np.ndarray         # (k, 3, 3) b-frame corners, CCW seen from outside
    holes: list = field(default_factory=list)   # (u0, u1, v0, v1) rectangles cut out
    extent: tuple = (0.0, 0.0, 0.0, 0.0)         # (umin, umax, vmin, vmax), metres

    @property
    def normal(self) -> np.ndarray:
        return np.cross(self.u_axis, self.v_axis)

    def uv_of(self, b: np.ndarray) -> np.ndarray:
        """b-frame points (n, 3) -> façade (u, v) metres (n, 2)."""
        d = np.asarray(b, np.float64) - self.base
        return np.stack([d @ self.u_axis, d @ self.v_axis], -1)


def _fill(a: float, b: float, step: float) -> np.ndarray:
    n = max(1, int(round((b - a) / step)))
    return a + (b - a) * np.arange(n + 1) / n


def _lines(breaks, step) -> np.ndarray:
    parts = [_fill(a, b, step) for a, b in zip(breaks[:-1], breaks[1:])]
    return np.unique(np.concatenate(parts))


def grid_lines(ground_margin: float, wall_step: float = 1.6, ground_step: float = 2.5):
    """Global x, y, z grid lines (b frame) shared by every façade."""
    x0, x1 = -ground_margin, MAIN[1] + ground_margin
    y0, y1 = WING[2] - ground_margin, MAIN[3] + ground_margin
    xs = np.unique(np.concatenate([_lines([x0, MAIN[0]], ground_step),
                                   _lines([MAIN[0], WING[0], WING[1], MAIN[1]], wall_step),
                                   _lines([MAIN[1], x1], ground_step)]))
    # y lines inside the main block are multiples of 1.5 m (exact in binary): the two roof
    # slopes and the gables then meet on identical vertex coordinates.
    ys = np.unique(np.concatenate([_lines([y0, WING[2]], ground_step),
                                   _lines([WING[2], WING[3]], wall_step),
                                   np.arange(0.0, MAIN[3] + 0.75, 1.5),
                                   _lines([MAIN[3], y1], ground_step)]))
    zs = np.unique(np.concatenate([_lines([0.0, WING_Z], 1.5), _lines([WING_Z, EAVE_Z], 1.4)]))
    return xs, ys, zs


def _within(lines, a, b):
    lo, hi = min(a, b), max(a, b)
    return lines[(lines >= lo - 1e-9) & (lines <= hi + 1e-9)]


def _grid_triangles(P, keep):
    """Grid of points P (nv, nu, 3) -> triangles of the cells with keep[j, i] true.

    Rows go up (v), columns go right (u); two CCW triangles per cell.
    """
    tris = []
    for j in range(P.shape[0] - 1):
        for i in range(P.shape[1] - 1):
            if keep[j, i]:
                a, b, c, d = P[j, i], P[j, i + 1], P[j + 1, i + 1], P[j + 1, i]
                tris += [(a, b, c), (a, c, d)]
    return tris


def _zipper(lower, upper):
    """Triangulate the strip between two rows sorted by u (lower below upper), CCW."""
    tris, i, j = [], 0, 0
    while i < len(lower) - 1 or j < len(upper) - 1:
        adv_lower = j >= len(upper) - 1 or (
            i < len(lower) - 1 and lower[i + 1][1] <= upper[j + 1][1])
        if adv_lower:
            tris.append((lower[i][0], lower[i + 1][0], upper[j][0]))
            i += 1
        else:
            tris.append((lower[i][0], upper[j + 1][0], upper[j][0]))
            j += 1
    return tris


def _wall(name, kind, base, u_axis, cs, vs, to_b, u_of, holes=(), gable=None):
    """A vertical wall on grid lines ``cs`` (b-frame values, in +u order) x ``vs`` (height).

    ``to_b(c, v)`` gives the b-frame point, ``u_of(c)`` the façade u of line c (only used
    for holes, extents and ordering, never for coordinates, so shared lines stay bit-equal).
    ``gable`` = (levels, row_fn): rows above the top line, row_fn(level) -> line values.
    """
    us = np.array([u_of(c) for c in cs])
    P = np.array([[to_b(c, v) for c in cs] for v in vs])
    keep = np.ones((len(vs) - 1, len(cs) - 1), bool)
    for (u0, u1, v0, v1) in holes:
        uc = 0.5 * (us[:-1] + us[1:])
        vc = 0.5 * (vs[:-1] + vs[1:])
        keep &= ~((vc[:, None] > v0) & (vc[:, None] < v1) & (uc[None] > u0) & (uc[None] < u1))
    tris = _grid_triangles(P, keep)
    if gable is not None:
        levels, row_fn = gable
        rows = [[(to_b(c, v), u_of(c)) for c in row_fn(v)] for v in levels]
        for lo, hi in zip(rows[:-1], rows[1:]):
            tris += _zipper(lo, hi)
    vmax = levels[-1] if gable is not None else vs[-1]
    return Facade(name, kind, np.asarray(base, float), np.asarray(u_axis, float),
                  np.array([0.0, 0.0, 1.0]), np.array(tris, float).reshape(-1, 3, 3),
                  list(holes), (float(us[0]), float(us[-1]), float(vs[0]), float(vmax)))


def build_facades(ground_margin: float = 30.0) -> list[Facade]:
    """All façades in ``FACADE_ORDER``, b frame."""
    xs, ys, zs = grid_lines(ground_margin)
    mx0, mx1, my0, my1 = MAIN
    wx0, wx1, wy0, wy1 = WING
    zm = _within(zs, 0, EAVE_Z)
    zw = _within(zs, 0, WING_Z)
    ym = _within(ys, my0, my1)
    y_south = _within(ys, my0, RIDGE_Y)  # roof levels: z = EAVE + (RIDGE-EAVE) * y / 6
    slope = (RIDGE_Z - EAVE_Z) / (RIDGE_Y - my0)
    levels = EAVE_Z + slope * (y_south - my0)

    def gable_rows(flip):
        def row(v):
            d = (v - EAVE_Z) / slope  # horizontal inset of the gable at height v
            cs = _within(ym, my0 + d, my1 - d)
            return cs[::-1] if flip else cs
        return row

    f = []
    xm = _within(xs, mx0, mx1)
    f.append(_wall("main_south", "brick", (mx0, my0, 0), (1, 0, 0), xm, zm,
                   lambda c, v: (c, my0, v), lambda c: c - mx0,
                   holes=[(wx0 - mx0, wx1 - mx0, 0.0, WING_Z)]))
    f.append(_wall("main_east", "brick", (mx1, my0, 0), (0, 1, 0), ym, zm,
                   lambda c, v: (mx1, c, v), lambda c: c - my0,
                   gable=(levels, gable_rows(False))))
    f.append(_wall("main_north", "brick", (mx1, my1, 0), (-1, 0, 0), xm[::-1], zm,
                   lambda c, v: (c, my1, v), lambda c: mx1 - c))
    f.append(_wall("main_west", "brick", (mx0, my1, 0), (0, -1, 0), ym[::-1], zm,
                   lambda c, v: (mx0, c, v), lambda c: my1 - c,
                   gable=(levels, gable_rows(True))))
    # Roof slopes: rows along x, columns up the slope on the shared y lines.
    for name, ys_row, sign in (("roof_south", y_south, 1), ("roof_north", None, -1)):
        if sign > 0:
            pts = np.array([[(x, y, EAVE_Z + slope * (y - my0)) for x in xm] for y in ys_row])
            base, u_axis = np.array([mx0, my0, EAVE_Z]), np.array([1.0, 0, 0])
            v_axis = np.array([0.0, 1.0, slope]) / np.hypot(1.0, slope)
        else:
            yn = _within(ys, RIDGE_Y, my1)[::-1]
            pts = np.array([[(x, y, EAVE_Z + slope * (my1 - y)) for x in xm[::-1]] for y in yn])
            base, u_axis = np.array([mx1, my1, EAVE_Z]), np.array([-1.0, 0, 0])
            v_axis = np.array([0.0, -1.0, slope]) / np.hypot(1.0, slope)
        tris = _grid_triangles(pts, np.ones((pts.shape[0] - 1, pts.shape[1] - 1), bool))
        fac = Facade(name, "roof_tiles", base, u_axis, v_axis, np.array(tris, float), [])
        uv = fac.uv_of(pts.reshape(-1, 3))
        fac.extent = (float(uv[:, 0].min()), float(uv[:, 0].max()), float(uv[:, 1].min()),
                      float(uv[:, 1].max()))
        f.append(fac)
    xw = _within(xs, wx0, wx1)
    yw = _within(ys, wy0, wy1)
    f.append(_wall("wing_south", "plaster", (wx0, wy0, 0), (1, 0, 0), xw, zw,
                   lambda c, v: (c, wy0, v), lambda c: c - wx0))
    f.append(_wall("wing_east", "plaster", (wx1, wy0, 0), (0, 1, 0), yw, zw,
                   lambda c, v: (wx1, c, v), lambda c: c - wy0))
    f.append(_wall("wing_west", "plaster", (wx0, wy1, 0), (0, -1, 0), yw[::-1], zw,
                   lambda c, v: (wx0, c, v), lambda c: wy1 - c))
    pts = np.array([[(x, y, WING_Z) for x in xw] for y in yw])
    tris = _grid_triangles(pts, np.ones((len(yw) - 1, len(xw) - 1), bool))
    f.append(Facade("wing_roof", "gravel", np.array([wx0, wy0, WING_Z]), np.array([1.0, 0, 0]),
                    np.array([0.0, 1, 0]), np.array(tris, float), [],
                    (0.0, wx1 - wx0, 0.0, wy1 - wy0)))
    # Ground: the whole grid minus the footprint (main block and wing).
    pts = np.array([[(x, y, 0.0) for x in xs] for y in ys])
    xc, yc = 0.5 * (xs[:-1] + xs[1:]), 0.5 * (ys[:-1] + ys[1:])
    inside = lambda r: ((xc[None] > r[0]) & (xc[None] < r[1]) & (yc[:, None] > r[2])
                        & (yc[:, None] < r[3]))
    keep = ~(inside(MAIN) | inside(WING))
    tris = _grid_triangles(pts, keep)
    f.append(Facade("ground", "ground", np.array([xs[0], ys[0], 0.0]), np.array([1.0, 0, 0]),
                    np.array([0.0, 1, 0]), np.array(tris, float),
                    [(MAIN[0] - xs[0], MAIN[1] - xs[0], MAIN[2] - ys[0], MAIN[3] - ys[0]),
                     (WING[0] - xs[0], WING[1] - xs[0], WING[2] - ys[0], WING[3] - ys[0])],
                    (0.0, xs[-1] - xs[0], 0.0, ys[-1] - ys[0])))
    assert [x.name for x in f] == list(FACADE_ORDER)
    return f


def facade_mesh(facades: list[Facade]):
    """Merge the façades into one indexed mesh (b frame).

    Returns vertices (n, 3) float64, faces (m, 3) int64 and face_facade (m,) int32. Face
    order: façades in list order, triangles in each façade's construction order (grid
    rows bottom to top, cells left to right, then the gable strips). Vertices are merged by
    exact coordinates and numbered in order of first use.
    """
    corners = np.concatenate([fc.triangles.reshape(-1, 3) for fc in facades])
    face_facade = np.concatenate([np.full(len(fc.triangles), k, np.int32)
                                  for k, fc in enumerate(facades)])
    keys = np.ascontiguousarray(corners + 0.0).view(np.dtype((np.void, 24))).ravel()
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    # renumber vertices in order of first use (deterministic and readable)
    order = np.argsort(first, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    faces = rank[inverse.ravel()].reshape(-1, 3).astype(np.int64)
    vertices = corners[first[order]]
    return vertices, faces, face_facade


# Feature lines and control points of the building (b frame) used by the observations.

def building_corners() -> dict[str, np.ndarray]:
    """Named b-frame corner points (GCP candidates)."""
    mx0, mx1, my0, my1 = MAIN
    wx0, wx1, wy0, _ = WING
    return {
        "main_sw_ground": (mx0, my0, 0.0), "main_ne_ground": (mx1, my1, 0.0),
        "main_se_eave": (mx1, my0, EAVE_Z), "main_nw_eave": (mx0, my1, EAVE_Z),
        "ridge_west": (mx0, RIDGE_Y, RIDGE_Z), "ridge_east": (mx1, RIDGE_Y, RIDGE_Z),
        "wing_sw_ground": (wx0, wy0, 0.0), "wing_se_roof": (wx1, wy0, WING_Z),
    }


def building_edges() -> dict[str, tuple]:
    """Named b-frame straight edges (control-line candidates): corners, eaves, ridge."""
    mx0, mx1, my0, my1 = MAIN
    wx0, wx1, wy0, wy1 = WING
    e = {}
    for name, (x, y) in {"sw": (mx0, my0), "se": (mx1, my0), "ne": (mx1, my1),
                         "nw": (mx0, my1)}.items():
        e[f"main_{name}_corner"] = ((x, y, 0.0), (x, y, EAVE_Z))
    e["eave_south_w"] = ((mx0, my0, EAVE_Z), (mx1, my0, EAVE_Z))
    e["eave_north"] = ((mx0, my1, EAVE_Z), (mx1, my1, EAVE_Z))
    e["ridge"] = ((mx0, RIDGE_Y, RIDGE_Z), (mx1, RIDGE_Y, RIDGE_Z))
    e["gable_east_s"] = ((mx1, my0, EAVE_Z), (mx1, RIDGE_Y, RIDGE_Z))
    e["gable_east_n"] = ((mx1, my1, EAVE_Z), (mx1, RIDGE_Y, RIDGE_Z))
    e["gable_west_s"] = ((mx0, my0, EAVE_Z), (mx0, RIDGE_Y, RIDGE_Z))
    e["gable_west_n"] = ((mx0, my1, EAVE_Z), (mx0, RIDGE_Y, RIDGE_Z))
    e["wing_sw_corner"] = ((wx0, wy0, 0.0), (wx0, wy0, WING_Z))
    e["wing_se_corner"] = ((wx1, wy0, 0.0), (wx1, wy0, WING_Z))
    e["wing_roof_south"] = ((wx0, wy0, WING_Z), (wx1, wy0, WING_Z))
    e["wing_roof_east"] = ((wx1, wy0, WING_Z), (wx1, wy1, WING_Z))
    e["wing_roof_west"] = ((wx0, wy0, WING_Z), (wx0, wy1, WING_Z))
    e["base_north"] = ((mx0, my1, 0.0), (mx1, my1, 0.0))
    return e


def footprint_distance(xy: np.ndarray) -> np.ndarray:
    """Horizontal distance (m) from b-frame points (n, 2) to the building footprint."""
    xy = np.atleast_2d(np.asarray(xy, np.float64))
    d = np.full(len(xy), np.inf)
    for x0, x1, y0, y1 in (MAIN, WING):
        dx = np.maximum.reduce([x0 - xy[:, 0], np.zeros(len(xy)), xy[:, 0] - x1])
        dy = np.maximum.reduce([y0 - xy[:, 1], np.zeros(len(xy)), xy[:, 1] - y1])
        d = np.minimum(d, np.hypot(dx, dy))
    return d
