"""Planar façade segmentation: edge-connected, coplanar groups of triangles and their plane frames.

World frame (CONVENTIONS.md): right-handed, metres; "up" is the `up` argument (the scene's
``Scene.up``: +Z for a georeferenced model, estimated from the cameras otherwise, see gltex.up).
Every façade carries an orthonormal frame (u_axis, v_axis, normal) with u x v = normal, the normal
pointing outward (from the winding):

- walls (|normal . up| < sin 30 deg) and tilted roofs (more than 10 deg from horizontal):
  u is horizontal, u = normalize(up x normal), and v = normal x u is the direction on the plane
  closest to `up`. Seen from outside, u points right and v up; on a pitched roof u runs along
  the eave and v up the slope.
- near-horizontal planes (within 10 deg of horizontal, flat roofs and floors): u follows the
  façade's dominant boundary-edge direction: of the four directions +-e, +-(normal x e) along it,
  the one closest to "east" (then "north") of ``gltex.up.horizontal_frame(up)``, i.e. world +X
  (then +Y) when up is +Z. A flat roof of an axis-aligned Z-up building gets u = +X and v = +Y; a
  floor (normal -Z) gets u = +X and v = -Y.

Survey coordinates: every plane, distance and centroid is computed relative to the mesh's
rounded bounding-box centre (``Mesh.default_origin``), and façade areas within 1e-8 of each
other (relative) sort as equal, so the same mesh moved to UTM coordinates (its vertices
rounded to float64 there) gives the same façades in the same order.

kind: "wall", "roof" (normal . up >= sin 30 deg) or "ground" (normal . up <= -sin 30 deg: faces
pointing down, e.g. the underside of a ground slab).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from gltex.arrays import order_by, unique_values
from gltex.errors import InputError
from gltex.mesh import Mesh
from gltex.up import Z_UP, check_up, horizontal_frame

WALL_MAX_UP = np.sin(np.radians(30.0))   # |normal . up| below this: a wall
FLAT_MAX_TILT_DEG = 10.0                 # planes this close to horizontal use the edge frame
MERGE_TOL = 1e-6                         # metres: vertex positions this close share edges
_EDGE_BINS = 90                          # 1-degree bins of edge direction modulo 90 degrees
AREA_ORDER_REL = 1e-8                    # façade areas this close (relative) sort as equal
CHART_MAX_AREA_SHARE = 1e-3             # regions under this share of the mesh's area may be charted


def _frozen(a) -> np.ndarray:
    """A read-only array: `a` itself when it already is one, else a read-only copy."""
    if isinstance(a, np.ndarray) and not a.flags.writeable:
        return a
    a = np.array(a)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Facade:
    """One planar façade.

    face_indices : (k,) int64 mesh faces, ascending.
    normal, point, u_axis, v_axis : (3,) float64 world frame; `point` is the area-weighted
        centroid of the faces, `normal` the unit area-weighted mean face normal (outward).
    d : plane offset, normal @ X + d = 0.
    uv_min, uv_max : (2,) metres, bounds of the faces' vertices in (u, v) about `point`.
    area : square metres (sum of triangle areas). max_dist : metres, largest |normal @ X + d| of
    its vertices. kind : "wall" | "roof" | "ground".
    """

    facade_id: int
    face_indices: np.ndarray
    normal: np.ndarray
    point: np.ndarray
    d: float
    u_axis: np.ndarray
    v_axis: np.ndarray
    uv_min: np.ndarray
    uv_max: np.ndarray
    area: float
    kind: str
    max_dist: float

    def __post_init__(self):
        for name in ("face_indices", "normal", "point", "u_axis", "v_axis", "uv_min", "uv_max"):
            object.__setattr__(self, name, _frozen(getattr(self, name)))

    @property
    def plane(self) -> np.ndarray:
        """(4,) float64 (a, b, c, d) with (a, b, c) = normal: a x + b y + c z + d = 0."""
        return np.append(self.normal, self.d)

    @property
    def size(self) -> np.ndarray:
        """(2,) metres: extent along u and v."""
        return self.uv_max - self.uv_min

    def to_uv(self, points) -> np.ndarray:
        """(n, 3) world points -> (n, 2) float64 metres (u, v) about `point` (orthogonal
        projection onto the plane; from_uv(to_uv(X)) is X for points on the plane)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3) - self.point
        return np.stack([p @ self.u_axis, p @ self.v_axis], axis=1)

    def from_uv(self, uv) -> np.ndarray:
        """(n, 2) metres (u, v) -> (n, 3) float64 world points on the plane."""
        q = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        return self.point + q[:, :1] * self.u_axis + q[:, 1:] * self.v_axis


@dataclass(frozen=True, eq=False)
class FacadeSegmentation:
    """facades sorted by decreasing area (areas within AREA_ORDER_REL of each other, relative,
    are a tie: lowest face index first), facade_id = position.
    facade_of_face : (m,) int32 façade id per mesh face, -1 for zero-area faces and for faces of
    regions smaller than min_faces. up : (3,) unit world up the kinds and frames were made with."""

    facades: tuple[Facade, ...]
    facade_of_face: np.ndarray
    angle_tol_deg: float
    dist_tol: float
    up: np.ndarray = field(default_factory=lambda: _frozen(Z_UP))


def merged_vertex_ids(mesh: Mesh, merge_tol: float = MERGE_TOL) -> np.ndarray:
    """(n,) int64: one id per distinct vertex position (positions rounded to `merge_tol` metres)."""
    key = np.round((mesh.vertices - mesh.default_origin()) / merge_tol).astype(np.int64)
    order = np.lexsort(key.T[::-1])
    new = np.r_[True, (np.diff(key[order], axis=0) != 0).any(axis=1)]
    vid = np.empty(len(key), np.int64)
    vid[order] = np.cumsum(new) - 1
    return vid


def face_adjacency(mesh: Mesh, merge_tol: float = MERGE_TOL, vid=None) -> np.ndarray:
    """(p, 2) int64 pairs (i < j), sorted, of faces sharing an edge; vertices whose positions
    agree to `merge_tol` metres count as one (duplicated vertices at seams still connect). An
    edge shared by more than two faces connects every pair of them. vid: merged_vertex_ids."""
    vid = merged_vertex_ids(mesh, merge_tol) if vid is None else vid
    f = vid[mesh.faces]
    edges = np.sort(f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    face = np.repeat(np.arange(mesh.n_faces, dtype=np.int64), 3)
    ok = edges[:, 0] != edges[:, 1]
    code = edges[ok, 0] * (int(vid.max()) + 1) + edges[ok, 1]
    face = face[ok]
    order = np.argsort(code, kind="stable")
    code, face = code[order], face[order]
    start = np.flatnonzero(np.r_[True, code[1:] != code[:-1]])
    count = np.diff(np.r_[start, len(code)])
    two = start[count == 2]
    pairs = [np.stack([face[two], face[two + 1]], axis=1)]
    for s, c in zip(start[count > 2], count[count > 2]):
        pairs.append(np.array(list(combinations(face[s:s + c], 2)), np.int64).reshape(-1, 2))
    p = np.sort(np.concatenate(pairs), axis=1)
    p = p[p[:, 0] != p[:, 1]]
    code = unique_values(p[:, 0] * mesh.n_faces + p[:, 1])
    return np.stack([code // mesh.n_faces, code % mesh.n_faces], axis=1)


def segment_facades(mesh: Mesh, *, angle_tol_deg: float = 5.0, dist_tol: float = 0.02,
                    min_faces: int = 1, up=Z_UP, chart_max_faces: int = 0,
                    chart_angle_deg: float = 30.0) -> FacadeSegmentation:
    """Split `mesh` into planar façades by region growing over edge adjacency.

    Seeds are taken in order of decreasing triangle area (ties: lower index). A neighbour joins
    a region when its normal is within `angle_tol_deg` of the region's current mean normal and its
    three vertices lie within `dist_tol` (absolute, metres: mesh units) of the region's current
    plane; the plane is updated after each face joins (faces are not re-checked when it moves
    later, so on curved or noisy surfaces a face can end slightly outside the tolerances of the
    final plane: Facade.max_dist reports it). Deterministic. For meshes in arbitrary
    (SfM) units scale dist_tol yourself, e.g. 1e-3 * bounding-box diagonal. `up` (3,) is the world
    up used for kinds and frames (``Scene.up``; any direction, not only +Z).

    Charts (``chart_max_faces`` > 0): a photogrammetric mesh is not a few planes, and its
    noisy or curved parts grow into thousands of regions of one to a few triangles, each
    of which would become its own padded texture. The triangles of every region with at
    most ``chart_max_faces`` faces and less than ``CHART_MAX_AREA_SHARE`` of the mesh's
    area are grown again into charts (``gather_charts``): edge-connected, with normals
    within ``chart_angle_deg`` of the chart's running mean normal and no distance test.
    A chart is a ``Facade`` like the others: its frame is its mean plane, its triangles
    project onto it orthogonally (within ``chart_angle_deg`` of its normal, so a chart
    does not fold over itself), and ``max_dist`` says how far it departs from the plane.
    """
    up = check_up(up)
    if not (angle_tol_deg > 0 and dist_tol > 0 and min_faces >= 1):
        raise InputError("angle_tol_deg and dist_tol must be > 0 and min_faces >= 1")
    origin = mesh.default_origin()
    rel = mesh.vertices - origin
    normals, areas = mesh.face_normals, mesh.face_areas
    centroids = rel[mesh.faces].mean(axis=1)
    cos_tol = float(np.cos(np.radians(angle_tol_deg)))

    # Two faces of one region are within 2 * angle_tol of each other: keep only those pairs.
    vid = merged_vertex_ids(mesh)
    all_pairs = face_adjacency(mesh, vid=vid)
    indptr, neighbours = _neighbour_lists(all_pairs, normals, angle_tol_deg, mesh.n_faces)
    seeds = np.argsort(-areas, kind="stable")
    seeds = seeds[areas[seeds] > 0]
    label = _grow(rel, mesh.faces, normals, centroids, areas, indptr, neighbours, seeds,
                  cos_tol, float(dist_tol))
    if chart_max_faces > 0:
        label = gather_charts(label, all_pairs, rel, mesh.faces, normals, centroids, areas,
                              seeds, max_faces=chart_max_faces, angle_deg=chart_angle_deg)

    # Regions -> façades, sorted by decreasing area then lowest face index.
    n_reg = int(label.max()) + 1
    member = label >= 0
    size = np.bincount(label[member], minlength=n_reg)
    reg_area = np.bincount(label[member], weights=areas[member], minlength=n_reg)
    low = np.full(n_reg, mesh.n_faces)
    np.minimum.at(low, label[member], np.flatnonzero(member))
    keep = np.flatnonzero(size >= min_faces)
    # areas equal to AREA_ORDER_REL (relative) tie: float64 rounding of survey coordinates
    # must not reorder twin façades (the two slopes of a roof)
    area_key = np.round(np.log(np.maximum(reg_area, 1e-300)) / AREA_ORDER_REL)
    keep = keep[np.lexsort((low[keep], -area_key[keep]))]
    new_id = np.full(n_reg + 1, -1, np.int64)
    new_id[keep] = np.arange(len(keep))
    fid = new_id[label]                       # label -1 -> new_id[-1] = -1
    return FacadeSegmentation(
        facades=_build(mesh, rel, origin, vid, fid, len(keep), up),
        facade_of_face=_frozen(fid.astype(np.int32)),
        angle_tol_deg=float(angle_tol_deg), dist_tol=float(dist_tol), up=_frozen(up))


def facades_from_groups(mesh: Mesh, group_of_face, *, up=Z_UP) -> FacadeSegmentation:
    """A segmentation given rather than grown: ``group_of_face`` (m,) int maps every face
    to its group (-1: none), e.g. the polygon of a CityGML surface (planar by
    construction), one façade per group. Façades are ordered as ``segment_facades``
    orders them (decreasing area, ties by lowest face index), with the same frames and
    kinds; zero-area faces and groups of zero area get -1. The group of façade ``f`` is
    ``group_of_face[seg.facades[f].face_indices[0]]``. angle_tol_deg / dist_tol of the
    result are 0 (nothing was grown)."""
    up = check_up(up)
    groups = np.asarray(group_of_face, dtype=np.int64).reshape(-1)
    if groups.shape != (mesh.n_faces,):
        raise InputError(f"group_of_face has {groups.size} entries for {mesh.n_faces} faces")
    origin = mesh.default_origin()
    areas = mesh.face_areas
    label = np.where((groups >= 0) & (areas > 0), groups, -1)
    member = label >= 0
    uniq, label_m = np.unique(label[member], return_inverse=True)
    n_reg = len(uniq)
    dense = np.full(mesh.n_faces, -1, np.int64)
    dense[member] = label_m
    reg_area = np.bincount(label_m, weights=areas[member], minlength=n_reg)
    low = np.full(n_reg, mesh.n_faces)
    np.minimum.at(low, label_m, np.flatnonzero(member))
    area_key = np.round(np.log(np.maximum(reg_area, 1e-300)) / AREA_ORDER_REL)
    keep = np.lexsort((low, -area_key))
    new_id = np.full(n_reg + 1, -1, np.int64)
    new_id[keep] = np.arange(n_reg)
    fid = new_id[dense]
    return FacadeSegmentation(
        facades=_build(mesh, mesh.vertices - origin, origin, merged_vertex_ids(mesh), fid,
                       n_reg, up),
        facade_of_face=_frozen(fid.astype(np.int32)), angle_tol_deg=0.0, dist_tol=0.0,
        up=_frozen(up))


def _neighbour_lists(pairs, normals, angle_deg, n_faces) -> tuple[np.ndarray, np.ndarray]:
    """CSR (indptr (n_faces + 1,), neighbours) of the edge-adjacent ``pairs`` whose normals
    are within 2 * ``angle_deg`` of each other (two faces of one region grown with
    ``angle_deg`` from its mean normal are), both directions, sorted."""
    pair_cos = np.einsum("ij,ij->i", normals[pairs[:, 0]], normals[pairs[:, 1]])
    pairs = pairs[pair_cos >= np.cos(min(np.pi, 2 * np.radians(angle_deg)))]
    both = np.concatenate([pairs, pairs[:, ::-1]])
    both = both[order_by(both[:, 0], both[:, 1])]
    return np.searchsorted(both[:, 0], np.arange(n_faces + 1)), both[:, 1]


def gather_charts(label, pairs, rel, faces, normals, centroids, areas, seeds, *,
                  max_faces: int, angle_deg: float) -> np.ndarray:
    """Planar region labels (m,) int64 (-1: none) with the small regions' triangles
    regrown into charts (see ``segment_facades``): regions of at most ``max_faces``
    faces and less than ``CHART_MAX_AREA_SHARE`` of the total area give up their
    triangles, which are grown over the edge adjacency ``pairs`` among themselves, from
    ``seeds`` (largest triangle first), with normals within ``angle_deg`` of the chart's
    mean normal and no distance test. -> (m,) int64 labels: the kept regions', then the
    charts' after them (not yet in façade order)."""
    if not (0.0 < angle_deg < 90.0):
        raise InputError(f"chart_angle_deg must be in (0, 90), got {angle_deg}")
    member = label >= 0
    n_reg = int(label.max()) + 1 if member.any() else 0
    size = np.bincount(label[member], minlength=n_reg)
    reg_area = np.bincount(label[member], weights=areas[member], minlength=n_reg)
    small = (size <= max_faces) & (reg_area < CHART_MAX_AREA_SHARE * areas.sum())
    free = member & small[np.maximum(label, 0)]
    if not free.any():
        return label
    inner = pairs[free[pairs[:, 0]] & free[pairs[:, 1]]]
    indptr, neighbours = _neighbour_lists(inner, normals, angle_deg, len(label))
    chart = _grow(rel, faces, normals, centroids, areas, indptr, neighbours,
                  seeds[free[seeds]], float(np.cos(np.radians(angle_deg))), np.inf)
    kept = np.flatnonzero(~small)
    renumber = np.full(n_reg, -1, np.int64)
    renumber[kept] = np.arange(kept.size)
    out = np.where(member, renumber[np.maximum(label, 0)], -1)
    out[free] = kept.size + chart[free]
    return out


def _grow(rel, faces, normals, centroids, areas, indptr, neighbours, seeds, cos_tol, dist_tol):
    """Region growing (plain Python on lists: fast for this pointer-chasing loop). -> (m,) int64.
    ``dist_tol`` inf (charts): no distance test, and no plane kept for it."""
    check_dist = bool(np.isfinite(dist_tol))
    X, Y, Z = (rel[:, k].tolist() for k in range(3))
    FA, FB, FC = (faces[:, k].tolist() for k in range(3))
    NX, NY, NZ = (normals[:, k].tolist() for k in range(3))
    CX, CY, CZ = (centroids[:, k].tolist() for k in range(3))
    A, ip, nb = areas.tolist(), indptr.tolist(), neighbours.tolist()
    label = [-1] * len(FA)
    n_regions = 0
    for s in seeds.tolist():
        if label[s] >= 0:
            continue
        r, n_regions = n_regions, n_regions + 1
        label[s] = r
        a = A[s]
        sx, sy, sz = a * NX[s], a * NY[s], a * NZ[s]              # area-weighted normal sum
        sa, px, py, pz = a, a * CX[s], a * CY[s], a * CZ[s]       # area, weighted centroid sum
        nx, ny, nz = NX[s], NY[s], NZ[s]
        d = -(nx * CX[s] + ny * CY[s] + nz * CZ[s])
        queue, qi = [s], 0
        while qi < len(queue):
            f = queue[qi]
            qi += 1
            for k in range(ip[f], ip[f + 1]):
                g = nb[k]
                if label[g] != -1 or NX[g] * nx + NY[g] * ny + NZ[g] * nz < cos_tol:
                    continue
                if check_dist:
                    i, j, h = FA[g], FB[g], FC[g]
                    if (abs(nx * X[i] + ny * Y[i] + nz * Z[i] + d) > dist_tol
                            or abs(nx * X[j] + ny * Y[j] + nz * Z[j] + d) > dist_tol
                            or abs(nx * X[h] + ny * Y[h] + nz * Z[h] + d) > dist_tol):
                        continue
                label[g] = r
                queue.append(g)
                a = A[g]
                sx, sy, sz = sx + a * NX[g], sy + a * NY[g], sz + a * NZ[g]
                sa, px, py, pz = sa + a, px + a * CX[g], py + a * CY[g], pz + a * CZ[g]
                norm = (sx * sx + sy * sy + sz * sz) ** 0.5
                nx, ny, nz = sx / norm, sy / norm, sz / norm
                d = -(nx * px + ny * py + nz * pz) / sa
    return np.array(label, dtype=np.int64)


def _build(mesh, rel, origin, vid, fid, n, up) -> tuple[Facade, ...]:
    """Vectorised façade properties for façade ids fid (m,) in 0..n-1 (-1: none)."""
    if n == 0:
        return ()
    faces = np.flatnonzero(fid >= 0)
    lab = fid[faces]
    w = mesh.face_areas[faces]
    area = np.bincount(lab, weights=w, minlength=n)
    nsum = np.stack([np.bincount(lab, weights=w * mesh.face_normals[faces, k], minlength=n)
                     for k in range(3)], axis=1)
    normal = nsum / np.linalg.norm(nsum, axis=1, keepdims=True)
    cen = rel[mesh.faces[faces]].mean(axis=1)
    point_rel = np.stack([np.bincount(lab, weights=w * cen[:, k], minlength=n)
                          for k in range(3)], axis=1) / area[:, None]
    u = _frames(mesh, vid, faces, lab, normal, up)
    v = np.cross(normal, u)
    corners = rel[mesh.faces[faces]] - point_rel[lab][:, None, :]         # (f, 3, 3)
    cu = np.einsum("fkc,fc->fk", corners, u[lab])
    cv = np.einsum("fkc,fc->fk", corners, v[lab])
    cd = np.abs(np.einsum("fkc,fc->fk", corners, normal[lab]))
    lo = np.full((n, 2), np.inf)
    hi = np.full((n, 2), -np.inf)
    dist = np.zeros(n)
    np.minimum.at(lo, lab, np.stack([cu.min(1), cv.min(1)], axis=1))
    np.maximum.at(hi, lab, np.stack([cu.max(1), cv.max(1)], axis=1))
    np.maximum.at(dist, lab, cd.max(1))
    point = point_rel + origin
    up_dot = normal @ up
    kind = np.where(np.abs(up_dot) < WALL_MAX_UP, "wall", np.where(up_dot > 0, "roof", "ground"))
    order = np.argsort(lab, kind="stable")
    faces = faces[order].astype(np.int64)
    for arr in (normal, point, u, v, lo, hi, faces):   # façades hold read-only views of these
        arr.setflags(write=False)
    groups = np.split(faces, np.cumsum(np.bincount(lab, minlength=n))[:-1])
    d = (-(normal * point).sum(axis=1)).tolist()
    area, dist, kind = area.tolist(), dist.tolist(), kind.tolist()
    return tuple(
        Facade(i, groups[i], normal[i], point[i], d[i], u[i], v[i], lo[i], hi[i], area[i],
               kind[i], dist[i])
        for i in range(n))


def _frames(mesh, vid, faces, lab, normal, up) -> np.ndarray:
    """(n, 3) u axes: horizontal for tilted planes, dominant boundary edge for flat ones."""
    horiz = np.cross(up, normal)
    hn = np.linalg.norm(horiz, axis=1)
    u = horiz / np.where(hn > 0, hn, 1.0)[:, None]
    flat = np.flatnonzero(hn < np.sin(np.radians(FLAT_MAX_TILT_DEG)))
    if flat.size == 0:
        return u
    # A basis (b1, b2) on each flat plane; edge angles modulo 90 degrees in it.
    nf = normal[flat]
    ref = np.where((np.abs(nf[:, :1]) < 0.9), [[1.0, 0, 0]], [[0, 1.0, 0]])
    b1 = ref - (ref * nf).sum(1, keepdims=True) * nf
    b1 /= np.linalg.norm(b1, axis=1, keepdims=True)
    b2 = np.cross(nf, b1)
    slot = np.full(len(normal), -1)
    slot[flat] = np.arange(flat.size)
    sel = slot[lab] >= 0
    fl, ff = slot[lab[sel]], faces[sel]
    tri = mesh.faces[ff]
    a, b = tri.reshape(-1), tri[:, [1, 2, 0]].reshape(-1)
    owner = np.repeat(fl, 3)
    ends = np.sort(np.stack([vid[a], vid[b]], axis=1), axis=1)
    order = np.lexsort((ends[:, 1], ends[:, 0], owner))
    key = np.stack([owner, ends[:, 0], ends[:, 1]], axis=1)[order]
    step = np.r_[True, (key[1:] != key[:-1]).any(axis=1), True]
    single = np.empty(len(order), bool)
    single[order] = step[:-1] & step[1:]          # an edge of one face only: a boundary edge
    edge = single & (ends[:, 0] != ends[:, 1])
    owner = owner[edge]
    vec = mesh.vertices[b[edge]] - mesh.vertices[a[edge]]
    length = np.linalg.norm(vec, axis=1)
    ang = np.mod(np.arctan2((vec * b2[owner]).sum(1), (vec * b1[owner]).sum(1)), np.pi / 2)
    bins = np.minimum((ang / (np.pi / 2) * _EDGE_BINS).astype(np.int64), _EDGE_BINS - 1)
    hist = np.bincount(owner * _EDGE_BINS + bins, weights=length,
                       minlength=flat.size * _EDGE_BINS).reshape(flat.size, _EDGE_BINS)
    smooth = hist + np.roll(hist, 1, axis=1) + np.roll(hist, -1, axis=1)
    peak = np.argmax(smooth, axis=1)
    # Refine: length-weighted circular mean (period 90 deg) of the edges within +-1.5 bins.
    off = np.mod(bins - peak[owner] + _EDGE_BINS // 2, _EDGE_BINS) - _EDGE_BINS // 2
    w = length * (np.abs(off) <= 1)
    c = np.bincount(owner, weights=w * np.cos(4 * ang), minlength=flat.size)
    s = np.bincount(owner, weights=w * np.sin(4 * ang), minlength=flat.size)
    theta = np.where(c ** 2 + s ** 2 > 0, np.arctan2(s, c) / 4, 0.0)
    e = np.cos(theta)[:, None] * b1 + np.sin(theta)[:, None] * b2
    cand = np.stack([e, np.cross(nf, e), -e, -np.cross(nf, e)], axis=1)     # (k, 4, 3)
    east, north = horizontal_frame(up)[:2]          # world +X and +Y exactly when up is +Z
    score = np.round(cand @ east, 9) + 1e-10 * (cand @ north)
    u[flat] = cand[np.arange(flat.size), np.argmax(score, axis=1)]
    return u
