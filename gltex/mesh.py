"""Triangle meshes: the read-only `Mesh` container, validation and file loading.

Frames and units (see CONVENTIONS.md): vertices are world coordinates, right-handed, Z up, metres,
absolute (survey coordinates stay float64; `Mesh.relative_to` gives float32 for the GPU).
The vertex order and the triangle order of the file are kept exactly: no merging, no reordering,
unreferenced vertices stay. Polygons are triangulated in place (their triangles take the polygon's
position in the face list) and `MeshReport.file_face` relates every triangle to its file face.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Literal, Sequence

import numpy as np

from gltex.errors import InputError

#: A triangle is "near-zero area" when area <= AREA_TOL * (longest edge)^2 (scale-free: its height
#: is below 2 * AREA_TOL times its longest edge).
AREA_TOL = 1e-8
DEGENERATE_POLICIES = ("drop", "keep", "error")
MESH_SUFFIXES = (".ply", ".obj", ".off", ".glb", ".gltf")
Degenerate = Literal["drop", "keep", "error"]


def _frozen(a: np.ndarray) -> np.ndarray:
    a.setflags(write=False)
    return a


def _at_line(lines, index) -> str:
    """" (line N)" for item ``index`` of a text file whose items' line numbers are ``lines``."""
    return "" if lines is None or index >= len(lines) else f" (line {int(lines[index])})"


def _check_vertices(vertices, path, lines=None) -> np.ndarray:
    """(n, 3) float64 finite vertices; ``lines``: each vertex's line in a text file."""
    try:
        v = np.array(vertices, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"vertices are not numeric: {exc}", path) from exc
    if v.ndim != 2 or v.shape[1] != 3:
        raise InputError(f"vertices must have shape (n, 3), got {v.shape}", path)
    bad = np.flatnonzero(~np.isfinite(v).all(axis=1))
    if bad.size:
        raise InputError(
            f"{bad.size} vertices are not finite (NaN or inf), first: vertex {bad[0]}"
            f"{_at_line(lines, bad[0])} = {v[bad[0]].tolist()}", path)
    return v


def _check_faces(faces, n_vertices: int, path) -> np.ndarray:
    f = np.asarray(faces)
    if f.size == 0:
        raise InputError("mesh has no faces", path)
    if f.dtype.kind not in "iu":
        raise InputError(f"face indices must be integers, got dtype {f.dtype}", path)
    if f.ndim != 2 or f.shape[1] != 3:
        raise InputError(f"faces must have shape (m, 3) (triangles), got {f.shape}", path)
    bad = np.flatnonzero(((f < 0) | (f >= n_vertices)).any(axis=1))
    if bad.size:
        raise InputError(
            f"{bad.size} faces reference vertices out of range 0..{n_vertices - 1}, first: "
            f"face {bad[0]} = {f[bad[0]].tolist()}", path)
    return f.astype(np.int64)


def _cross(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m, 3) float64: (b - a) x (c - a) per triangle; its norm is twice the area."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    return np.cross(b - a, c - a)


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh in the world frame.

    vertices : (n, 3) float64, world coordinates, absolute (not origin-shifted), read-only.
    faces    : (m, 3) int64 vertex indices, counter-clockwise seen from outside, read-only.
    source   : the file it was read from, or None.
    Construction validates (finite vertices, m > 0, indices in range) and raises InputError;
    degenerate triangles are allowed here (see `build_mesh` for a policy).
    """

    vertices: np.ndarray
    faces: np.ndarray
    source: Path | None = None

    def __post_init__(self):
        source = None if self.source is None else Path(self.source)
        v = _check_vertices(self.vertices, source)
        f = _check_faces(self.faces, len(v), source)
        object.__setattr__(self, "source", source)
        object.__setattr__(self, "vertices", _frozen(v))
        object.__setattr__(self, "faces", _frozen(f.copy()))

    @classmethod
    def from_arrays(cls, vertices, faces, source: str | Path | None = None) -> "Mesh":
        """Build a validated Mesh from array-likes (copied): vertices (n, 3), faces (m, 3) int."""
        return cls(vertices, faces, source)

    @property
    def n_vertices(self) -> int:
        return len(self.vertices)

    @property
    def n_faces(self) -> int:
        return len(self.faces)

    @cached_property
    def triangles(self) -> np.ndarray:
        """(m, 3, 3) float64 vertex positions of each triangle."""
        return _frozen(self.vertices[self.faces])

    @cached_property
    def _doubled_normals(self) -> np.ndarray:
        return _cross(self.vertices, self.faces)

    @cached_property
    def face_areas(self) -> np.ndarray:
        """(m,) float64 triangle areas, square metres."""
        return _frozen(0.5 * np.linalg.norm(self._doubled_normals, axis=1))

    @cached_property
    def face_normals(self) -> np.ndarray:
        """(m, 3) float64 unit normals from the winding (right-hand rule); zero for zero area."""
        norm = np.linalg.norm(self._doubled_normals, axis=1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            n = np.where(norm > 0, self._doubled_normals / norm, 0.0)
        return _frozen(n)

    def default_origin(self, resolution: float = 1.0) -> np.ndarray:
        """(3,) float64: the bounding-box centre rounded to `resolution` (metres).

        A round origin keeps `relative_to` exact for coordinates given to that resolution and
        keeps float32 offsets small for large survey coordinates.
        """
        centre = 0.5 * (self.vertices.min(axis=0) + self.vertices.max(axis=0))
        return np.round(centre / resolution) * resolution

    def relative_to(self, origin) -> np.ndarray:
        """(n, 3) float32: vertices minus the float64 `origin` (3,), for GPU upload."""
        o = np.asarray(origin, dtype=np.float64)
        if o.shape != (3,):
            raise InputError(f"origin must have shape (3,), got {o.shape}")
        return (self.vertices - o).astype(np.float32)


@dataclass(frozen=True, eq=False)
class MeshReport:
    """What loading changed or found. Triangle indices refer to the triangulated face list
    (the file's face list when it holds only triangles), before degenerate triangles are dropped.

    degenerate_faces : (k,) int64 degenerate triangles (repeated index or near-zero area).
    kept_faces       : (m,) int64, output face i is triangle kept_faces[i].
    file_face        : (m,) int64, output face i comes from face (polygon) file_face[i] of the file.
    geometries       : names of the concatenated scene geometries, in concatenation order.
    skipped_geometries : scene geometries that are not triangle meshes (points, lines), left out.
    """

    source: Path | None
    n_file_faces: int
    n_triangles: int
    degenerate_faces: np.ndarray
    n_repeated_index: int
    n_zero_area: int
    dropped: bool
    kept_faces: np.ndarray
    file_face: np.ndarray
    n_unreferenced_vertices: int
    geometries: tuple[str, ...] = ()
    skipped_geometries: tuple[str, ...] = field(default=())
    n_polygons: int = 0

    @property
    def n_degenerate(self) -> int:
        return int(self.degenerate_faces.size)

    def notes(self) -> list[str]:
        """What loading did to a usable file, one line each (for the user)."""
        name = "mesh" if self.source is None else self.source.name
        out = []
        if self.n_polygons:
            out.append(f"{name}: {self.n_polygons} faces with more than 3 vertices triangulated "
                       f"({self.n_file_faces} file faces -> {self.n_triangles} triangles; each "
                       "polygon's triangles take its place in the face order, a fan from its "
                       "first vertex when convex; MeshReport.file_face maps them back)")
        if self.n_degenerate:
            out.append(f"{name}: {self.n_degenerate} degenerate triangles (repeated vertex or "
                       f"near-zero area) {'dropped' if self.dropped else 'kept, untextured'}")
        if self.skipped_geometries:
            out.append(f"{name}: geometries without triangles left out: "
                       f"{', '.join(self.skipped_geometries)}")
        return out


def find_degenerate(vertices: np.ndarray, faces: np.ndarray, area_tol: float = AREA_TOL):
    """Masks (repeated_index, zero_area), each (m,) bool, for triangles `faces` (m, 3) over
    `vertices` (n, 3). zero_area: area <= area_tol * longest_edge^2, excluding repeated_index."""
    f = faces
    repeated = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
    tri = vertices[f]
    edges = tri[:, [1, 2, 0]] - tri
    longest2 = (edges ** 2).sum(axis=2).max(axis=1)
    area2 = np.linalg.norm(np.cross(edges[:, 0], -edges[:, 2]), axis=1)
    zero = ~repeated & (area2 <= 2.0 * area_tol * longest2)
    return repeated, zero


def build_mesh(vertices, faces, *, source: str | Path | None = None,
               degenerate: Degenerate = "drop", area_tol: float = AREA_TOL,
               file_face=None, n_file_faces: int | None = None,
               geometries: Sequence[str] = (), skipped_geometries: Sequence[str] = (),
               n_polygons: int = 0):
    """Validate triangles and apply the degenerate-triangle policy; returns (Mesh, MeshReport).

    degenerate: "drop" removes them (MeshReport.kept_faces maps back), "keep" keeps and reports
    them, "error" raises InputError. Vertices are never removed or reordered.
    file_face: (m,) triangle -> file face index (default: identity).
    """
    if degenerate not in DEGENERATE_POLICIES:
        raise InputError(f"degenerate must be one of {DEGENERATE_POLICIES}, got {degenerate!r}")
    path = None if source is None else Path(source)
    v = _check_vertices(vertices, path)
    f = _check_faces(faces, len(v), path)
    repeated, zero = find_degenerate(v, f, area_tol)
    bad = np.flatnonzero(repeated | zero)
    if bad.size and degenerate == "error":
        raise InputError(
            f"{bad.size} degenerate triangles ({int(repeated.sum())} with a repeated vertex index, "
            f"{int(zero.sum())} with near-zero area), first: face {bad[0]} = {f[bad[0]].tolist()}",
            path)
    keep = np.ones(len(f), bool)
    if degenerate == "drop":
        keep[bad] = False
    if not keep.any():
        raise InputError(f"all {len(f)} triangles are degenerate: no faces left", path)
    kept = np.flatnonzero(keep).astype(np.int64)
    ff = np.arange(len(f), dtype=np.int64) if file_face is None else np.asarray(file_face, np.int64)
    mesh = Mesh(v, f[kept], path)
    used = np.zeros(len(v), bool)
    used[mesh.faces.ravel()] = True
    report = MeshReport(
        source=path, n_file_faces=len(f) if n_file_faces is None else int(n_file_faces),
        n_triangles=len(f), degenerate_faces=_frozen(bad.astype(np.int64)),
        n_repeated_index=int(repeated.sum()), n_zero_area=int(zero.sum()),
        dropped=degenerate == "drop" and bad.size > 0, kept_faces=_frozen(kept),
        file_face=_frozen(ff[kept]), n_unreferenced_vertices=int((~used).sum()),
        geometries=tuple(geometries), skipped_geometries=tuple(skipped_geometries),
        n_polygons=int(n_polygons))
    return mesh, report


def load_mesh(path: str | Path, *, degenerate: Degenerate = "drop", area_tol: float = AREA_TOL,
              gltf_y_up: bool = True):
    """Read a PLY, OBJ, OFF, GLB or glTF file; returns (Mesh, MeshReport).

    Vertex and face order are the file's. Polygons are triangulated in place (a fan from their
    first vertex when that is valid, ear clipping otherwise). OBJ and OFF are parsed here: OBJ
    reads only `v` and `f` lines, so materials, groups and texture coordinates split or reorder
    nothing. PLY goes through trimesh's PLY parser (its raw element data). glTF/GLB: every
    triangle-mesh node is moved to the scene frame by its node transform (winding reversed under
    a mirroring transform) and the nodes are concatenated in order of node name (sorted); with
    `gltf_y_up` the glTF Y-up frame is turned to Z-up by `gltf_to_world`. Bad input raises
    InputError naming the file. `degenerate` and `area_tol`: see `build_mesh`.
    """
    p = Path(path)
    if not p.exists():
        raise InputError("mesh file does not exist", p)
    if not p.is_file():
        raise InputError("mesh path is not a file", p)
    if p.stat().st_size == 0:
        raise InputError("mesh file is empty (0 bytes)", p)
    suffix = p.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise InputError(f"unsupported mesh format {suffix!r}; expected one of {MESH_SUFFIXES}", p)
    geometries, skipped, lines = (), (), (None, None)
    if suffix == ".obj":
        vertices, polygons, lines = _read_obj(p)
    elif suffix == ".off":
        vertices, polygons, lines = _read_off(p)
    elif suffix == ".ply":
        vertices, polygons, lines = _read_ply(p)
    else:
        vertices, polygons, geometries, skipped = _read_gltf(p, gltf_y_up)
    vertices = _check_vertices(vertices, p, lines[0])
    faces, file_face = triangulate(polygons, vertices, p, lines[1])
    return build_mesh(vertices, faces, source=p, degenerate=degenerate, area_tol=area_tol,
                      file_face=file_face, n_file_faces=len(polygons),
                      geometries=geometries, skipped_geometries=skipped,
                      n_polygons=int(np.count_nonzero(np.bincount(file_face) > 1)))


def gltf_to_world(points) -> np.ndarray:
    """(n, 3) glTF coordinates (Y up) -> (n, 3) world (Z up): (x, y, z) -> (x, -z, y).

    The rotation Blender's glTF importer uses; a proper rotation, so winding is kept.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return np.stack([p[:, 0], 0.0 - p[:, 2], p[:, 1]], axis=1)


def triangulate(polygons, vertices: np.ndarray, path=None, lines=None):
    """Polygons -> (faces (t, 3) int64, file_face (t,) int64), triangles in polygon order.

    polygons: an (m, k) int array or a sequence of index sequences (any lengths >= 3). A polygon
    becomes a fan from its first vertex when all fan triangles turn the polygon's way (Newell
    normal), otherwise it is ear-clipped; InputError when it cannot be triangulated, naming the
    first bad face (and with ``lines``, each face's line in a text file, its line).
    """
    uniform = isinstance(polygons, np.ndarray) and polygons.ndim == 2 and polygons.dtype != object
    lengths = (np.full(len(polygons), polygons.shape[1]) if uniform else
               np.fromiter((len(q) for q in polygons), np.int64, count=len(polygons)))
    if len(lengths) == 0:
        raise InputError("mesh has no faces", path)
    short = np.flatnonzero(lengths < 3)
    if short.size:
        raise InputError(f"{short.size} faces have fewer than 3 vertices and cannot be "
                         f"triangulated, first: face {short[0]}{_at_line(lines, short[0])}",
                         path)
    groups = {polygons.shape[1]: (np.arange(len(polygons)), polygons)} if uniform else {}
    for k in [] if uniform else np.unique(lengths).tolist():
        idx = np.flatnonzero(lengths == k)
        groups[k] = idx, np.array([polygons[i] for i in idx], np.int64).reshape(-1, k)
    bad = [idx[((poly < 0) | (poly >= len(vertices))).any(axis=1)]
           for idx, poly in groups.values()]
    bad = np.concatenate(bad) if bad else np.zeros(0, np.int64)
    if bad.size:  # the first bad face of the file, whatever its size
        i = int(bad.min())
        raise InputError(f"{bad.size} faces reference a vertex out of range "
                         f"0..{len(vertices) - 1} (0-based), first: face {i}"
                         f"{_at_line(lines, i)} = {np.asarray(polygons[i]).tolist()}", path)
    n_tri = lengths - 2
    first = np.concatenate([[0], np.cumsum(n_tri)[:-1]])
    faces = np.empty((int(n_tri.sum()), 3), np.int64)
    for k, (idx, poly) in groups.items():
        slots = first[idx][:, None] + np.arange(k - 2)
        if k == 3:
            faces[slots[:, 0]] = poly
            continue
        fan = np.stack([np.repeat(poly[:, :1], k - 2, 1), poly[:, 1:-1], poly[:, 2:]], axis=2)
        q = vertices[poly] - vertices[poly[:, :1]]
        c = np.cross(q[:, 1:-1], q[:, 2:])                          # (g, k-2, 3)
        turn = np.einsum("gjc,gc->gj", c, c.sum(axis=1))
        faces[slots] = fan
        for g in np.flatnonzero(~(turn > 0).all(axis=1) & (np.abs(c).max(axis=(1, 2)) > 0)):
            faces[slots[g]] = poly[g][_ear_clip(vertices[poly[g]], idx[g], path)]
    return faces, np.repeat(np.arange(len(lengths), dtype=np.int64), n_tri)


def _ear_clip(points: np.ndarray, face: int, path) -> np.ndarray:
    """(k, 3) polygon -> (k-2, 3) local indices by ear clipping in the Newell plane."""
    q = points - points.mean(axis=0)
    n = np.cross(q, np.roll(q, -1, axis=0)).sum(axis=0)
    if not np.linalg.norm(n) > 0:
        raise InputError(f"face {face} is self-intersecting or flat and cannot be triangulated",
                         path)
    n /= np.linalg.norm(n)
    a = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    a /= np.linalg.norm(a)
    xy = np.stack([q @ a, q @ np.cross(n, a)], axis=1)
    eps = 1e-12 * float((xy ** 2).sum(axis=1).max())

    def cross(o, p, r):
        return (p[0] - o[0]) * (r[1] - o[1]) - (p[1] - o[1]) * (r[0] - o[0])

    ring, out = list(range(len(xy))), []
    while len(ring) > 3:
        for j in range(len(ring)):
            i0, i1, i2 = ring[j - 1], ring[j], ring[(j + 1) % len(ring)]
            p0, p1, p2 = xy[i0], xy[i1], xy[i2]
            if cross(p0, p1, p2) <= eps:
                continue
            if any(cross(p0, p1, xy[r]) >= -eps and cross(p1, p2, xy[r]) >= -eps
                   and cross(p2, p0, xy[r]) >= -eps for r in ring if r not in (i0, i1, i2)):
                continue
            out.append((i0, i1, i2))
            del ring[j]
            break
        else:
            raise InputError(f"face {face} ({len(points)} vertices) is self-intersecting and "
                             "cannot be triangulated", path)
    out.append(tuple(ring))
    return np.array(out, dtype=np.int64)


def _text(path: Path, kind: str) -> list[tuple[int, str]]:
    """(line number, logical line) pairs; a line ending in a backslash continues on the next
    one and keeps the number of its first line."""
    data = path.read_bytes()
    if b"\x00" in data:
        raise InputError(f"binary data: not a text {kind} file", path)
    out, pending, start = [], "", 0
    for n, line in enumerate(data.decode("utf-8", errors="replace").splitlines(), 1):
        if not pending:
            start = n
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        out.append((start, pending + line))
        pending = ""
    if pending:
        out.append((start, pending))
    return out


def _read_obj(path: Path):
    """OBJ `v x y z [w | r g b]` and `f i[/t][/n] ...` lines (1-based or negative indices).
    Returns (vertices, polygons, (line of each vertex, line of each face))."""
    vertices, polygons, v_lines, f_lines = [], [], [], []
    for lineno, line in _text(path, "OBJ"):
        parts = line.split()
        if not parts or parts[0] not in ("v", "f"):
            continue
        try:
            if parts[0] == "v":
                vertices.append((float(parts[1]), float(parts[2]), float(parts[3])))
                v_lines.append(lineno)
                continue
            idx = [int(t.split("/", 1)[0]) for t in parts[1:]]
        except (ValueError, IndexError) as exc:
            raise InputError(f"line {lineno}: cannot parse {line.strip()!r}", path) from exc
        if 0 in idx:
            raise InputError(f"line {lineno}: OBJ vertex index 0 (indices start at 1)", path)
        polygons.append([i - 1 if i > 0 else len(vertices) + i for i in idx])
        f_lines.append(lineno)
    return (np.array(vertices, dtype=np.float64).reshape(-1, 3), polygons,
            (np.array(v_lines, np.int64), np.array(f_lines, np.int64)))


def _read_off(path: Path):
    """ASCII OFF (also COFF / NOFF / STOFF: extra per-vertex or per-face values are ignored).
    Returns (vertices, polygons, (line of each vertex, line of each face))."""
    lines = [(n, t) for n, t in ((n, ln.split("#", 1)[0].split()) for n, ln in
                                 _text(path, "OFF")) if t]
    if not lines:
        raise InputError("empty OFF file", path)
    head = lines[0][1][0]
    if head.endswith("OFF"):
        if "4" in head or "n" in head[:-3] or "BINARY" in lines[0][1][1:]:
            raise InputError(f"unsupported OFF variant {' '.join(lines[0][1])!r}", path)
        lines[0] = (lines[0][0], lines[0][1][1:])
        if not lines[0][1]:
            lines.pop(0)
    if not lines:
        raise InputError("truncated: no vertex and face counts after the OFF header", path)
    n = lines[0][0]
    try:
        nv, nf = int(lines[0][1][0]), int(lines[0][1][1])
        body = lines[1:]
        if len(body) < nv + nf:
            raise InputError(f"truncated: header says {nv} vertices and {nf} faces, file has "
                             f"{len(body)} data lines", path)
        vertices = []
        for n, t in body[:nv]:
            vertices.append([float(x) for x in t[:3]])
        polygons = []
        for n, t in body[nv:nv + nf]:
            k = int(t[0])
            if len(t) < k + 1:
                raise InputError(f"line {n}: face {len(polygons)}: {k} indices announced, "
                                 f"{len(t) - 1} given", path)
            polygons.append([int(x) for x in t[1:k + 1]])
    except (ValueError, IndexError) as exc:
        raise InputError(f"line {n}: cannot parse OFF file: {exc}", path) from exc
    where = np.array([n for n, _ in body[:nv + nf]], np.int64)
    return np.array(vertices, np.float64).reshape(-1, 3), polygons, (where[:nv], where[nv:])


def _read_ply(path: Path):
    """ASCII or binary PLY (gltex.io.ply): vertices and polygons in file order, and the
    file line of each vertex and face (ASCII; None for binary)."""
    from gltex.io.ply import read_ply_with_lines

    return read_ply_with_lines(path)


def _read_gltf(path: Path, y_up: bool):
    """glTF / GLB through trimesh: (vertices, faces, node names, skipped node names)."""
    import trimesh

    try:
        scene = trimesh.load(path, force="scene", process=False, maintain_order=True,
                             skip_materials=True)
    except MemoryError:
        raise
    except Exception as exc:  # trimesh raises many kinds on corrupt files; re-raised with the path
        raise InputError(f"cannot read glTF file: {exc}", path) from exc
    vertices, faces, names, skipped, offset = [], [], [], [], 0
    for node in sorted(scene.graph.nodes_geometry):
        transform, geometry_name = scene.graph[node]
        geometry = scene.geometry[geometry_name]
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            skipped.append(str(node))
            continue
        rot = transform[:3, :3]
        v = np.asarray(geometry.vertices, np.float64) @ rot.T + transform[:3, 3]
        f = np.asarray(geometry.faces, np.int64)
        vertices.append(v)
        faces.append((f[:, [0, 2, 1]] if np.linalg.det(rot) < 0 else f) + offset)
        names.append(str(node))
        offset += len(v)
    if not faces:
        raise InputError("mesh has no faces (no triangle geometry in the glTF scene)", path)
    v = np.concatenate(vertices)
    return (gltf_to_world(v) if y_up else v), np.concatenate(faces), tuple(names), tuple(skipped)
