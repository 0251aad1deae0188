"""The surface model of an orthophoto: a regular-grid DSM on the ortho plane.

``DSM.height`` (rows, cols) float32 holds, for every cell of an ``OrthoGrid``, the height
``h`` (metres, along the plane normal towards the viewer) of the surface point seen at the
cell centre; NaN where there is no data. Each cell is thereby one 3D point (seed 002,
section 6: "a regular gridded DSM in which each cell is uniquely associated to the model
point"): ``grid.to_world((u_c, v_c, h))`` (``DSM.points``).

Two sources:
    dsm_from_mesh    orthographic depth render on the GPU (shaders/ortho_dsm.*): the
                     surface nearest to the viewer wins; ``face`` holds the mesh triangle.
    dsm_from_points  binning of a point cloud: the point nearest to the viewer (highest h)
                     per cell, then gaps up to ``fill_cells`` cells wide filled from their
                     neighbours (mean of the valid cells around them).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import moderngl
import numpy as np

from gltex.arrays import unique_values
from gltex.errors import InputError
from gltex.ortho.plane import OrthoGrid

GL_TILE = 4096  # cells per side of one GPU render pass


@dataclass(eq=False)
class DSM:
    """grid: the OrthoGrid; height (rows, cols) float32 metres above the plane (NaN = no
    data); face (rows, cols) int64 mesh triangle seen in the cell (-1 none), or None for
    a DSM from points; filled (rows, cols) bool cells that gap filling supplied."""

    grid: OrthoGrid
    height: np.ndarray
    face: np.ndarray | None = None
    filled: np.ndarray | None = None

    @property
    def valid(self) -> np.ndarray:
        """(rows, cols) bool: cells with a surface point."""
        return np.isfinite(self.height)

    def cell_points_rel(self, rows: np.ndarray, cols: np.ndarray, origin) -> np.ndarray:
        """(n, 3) float64 world points minus ``origin`` of the cells (rows, cols) (n,)
        each (NaN where the DSM has no data), as ``OrthoGrid.texel_points``."""
        rows, cols = np.asarray(rows), np.asarray(cols)
        return self.grid.texel_points(cols + 0.5, rows + 0.5, self.height[rows, cols], origin)

    def points(self, mask: np.ndarray | None = None) -> np.ndarray:
        """(n, 3) float64 absolute world points of the valid cells (row-major), or of
        ``mask`` (rows, cols) cells."""
        mask = self.valid if mask is None else (mask & self.valid)
        r, c = np.nonzero(mask)
        u, v = self.grid.cell_centres_uv(r, c)
        return self.grid.to_world(np.stack([u, v, self.height[r, c]], 1))

    def normals(self, face_normals: np.ndarray | None = None) -> np.ndarray:
        """(rows, cols, 3) float32 unit surface normals facing the viewer: the mesh face
        normal where ``face`` and ``face_normals`` (m, 3) are given, else from the DSM's
        gradient (the plane normal where a neighbour is missing)."""
        g = self.grid
        if self.face is not None and face_normals is not None:
            fn = np.asarray(face_normals, np.float32)
            n = np.where((self.face >= 0)[..., None], fn[np.maximum(self.face, 0)],
                         g.normal.astype(np.float32))
            flip = (n @ g.normal.astype(np.float32)) < 0
            n[flip] *= -1
            return n
        h = self.height.astype(np.float32)
        dh_dc = np.gradient(h, axis=1) if g.width > 1 else np.zeros_like(h)
        dh_dr = np.gradient(h, axis=0) if g.height > 1 else np.zeros_like(h)
        dh_du, dh_dv = dh_dc / g.gsd, -dh_dr / g.gsd
        ok = np.isfinite(dh_du) & np.isfinite(dh_dv)
        dh_du, dh_dv = np.where(ok, dh_du, 0.0), np.where(ok, dh_dv, 0.0)
        N = (g.normal[None, None, :] - dh_du[..., None] * g.u_axis
             - dh_dv[..., None] * g.v_axis).astype(np.float32)
        return N / np.linalg.norm(N, axis=-1, keepdims=True)


def dsm_from_mesh(gl, grid: OrthoGrid, vertices: np.ndarray, faces: np.ndarray,
                  origin=None, *, face_ids: np.ndarray | None = None) -> DSM:
    """Orthographic depth render of the triangles ``faces`` (m, 3) of ``vertices`` (n, 3)
    absolute world onto ``grid``. ``face_ids`` (m,) are the indices reported in
    ``DSM.face`` (default 0..m-1, e.g. a façade's mesh face indices)."""
    vertices = np.asarray(vertices, np.float64)
    faces = np.asarray(faces, np.int64)
    if faces.ndim != 2 or faces.shape[1] != 3 or len(faces) == 0:
        raise InputError(f"no triangles to build the DSM from (faces {faces.shape})")
    ids = np.arange(len(faces)) if face_ids is None else np.asarray(face_ids, np.int64)
    origin = vertices.mean(0).round() if origin is None else np.asarray(origin, np.float64)
    used = unique_values(faces)
    h_all = (vertices[used] - grid.point) @ grid.normal
    h_lo, h_hi = float(h_all.min()), float(h_all.max())
    pad = max(1e-3, 1e-3 * (h_hi - h_lo))
    ctx = gl.ctx
    prog = gl.program("ortho_dsm.vert", "ortho_dsm.frag")
    prog["corner"].value = tuple((grid.corner - origin).astype(np.float32))
    for name in ("u_axis", "v_axis", "normal"):
        prog[name].value = tuple(getattr(grid, name).astype(np.float32))
    prog["gsd"].value = float(grid.gsd)
    prog["h_range"].value = (h_lo - pad, h_hi + pad)
    vbo = ctx.buffer((vertices - origin).astype(np.float32).tobytes())
    ibo = ctx.buffer(faces.astype(np.uint32).tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "3f", "in_pos")], index_buffer=ibo,
                           index_element_size=4)
    H, W = grid.shape
    height = np.full((H, W), np.nan, np.float32)
    face = np.full((H, W), -1, np.int64)
    tw, th = min(W, GL_TILE), min(H, GL_TILE)
    h_tex = ctx.texture((tw, th), 1, dtype="f4")
    f_tex = ctx.texture((tw, th), 1, dtype="u4")
    zbuf = ctx.depth_renderbuffer((tw, th))
    fbo = ctx.framebuffer(color_attachments=[h_tex, f_tex], depth_attachment=zbuf)
    try:
        for r0 in range(0, H, th):
            for c0 in range(0, W, tw):
                fbo.use()
                fbo.viewport = (0, 0, tw, th)
                fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
                ctx.enable(moderngl.DEPTH_TEST)
                ctx.disable(moderngl.CULL_FACE | moderngl.BLEND)
                prog["tile_origin"].value = (float(c0), float(r0))
                prog["tile_size"].value = (float(tw), float(th))
                vao.render(moderngl.TRIANGLES)
                hh = np.frombuffer(fbo.read(attachment=0, components=1, dtype="f4"),
                                   np.float32).reshape(th, tw)
                ff = np.frombuffer(fbo.read(attachment=1, components=1, dtype="u4"),
                                   np.uint32).reshape(th, tw)
                rh, cw = min(th, H - r0), min(tw, W - c0)
                hit = ff[:rh, :cw] > 0
                blk_h = np.where(hit, hh[:rh, :cw], np.nan)
                blk_f = np.where(hit, ids[np.maximum(ff[:rh, :cw].astype(np.int64) - 1, 0)],
                                 -1)
                height[r0:r0 + rh, c0:c0 + cw] = blk_h
                face[r0:r0 + rh, c0:c0 + cw] = blk_f
    finally:
        gl.release_framebuffer(fbo)
        for obj in (zbuf, h_tex, f_tex, vao, ibo, vbo):
            obj.release()
    return DSM(grid, height, face)


def dsm_from_points(grid: OrthoGrid, points: np.ndarray, *, fill_cells: int = 2,
                    h_range: tuple[float, float] | None = None) -> DSM:
    """Bin ``points`` (n, 3) absolute world into ``grid``: per cell the highest h (the
    point nearest to the viewer); points outside ``h_range`` (metres above the plane, e.g.
    a slab around a façade) are ignored. Gaps of up to ``fill_cells`` cells between valid
    cells are filled with the mean height of their valid neighbours (morphological closing
    decides which empty cells are gaps; the DSM's outline is not grown)."""
    pts = np.asarray(points, np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise InputError(f"points must be (n, 3), got {pts.shape}")
    uvh = grid.to_plane(pts)
    keep = np.isfinite(uvh).all(1)
    if h_range is not None:
        keep &= (uvh[:, 2] >= h_range[0]) & (uvh[:, 2] <= h_range[1])
    row, col = grid.cell_of(uvh[:, :2])
    H, W = grid.shape
    keep &= (row >= 0) & (row < H) & (col >= 0) & (col < W)
    cell = (row * W + col)[keep]
    h = uvh[keep, 2]
    height = np.full(H * W, np.nan, np.float32)
    if cell.size:
        order = np.lexsort((-h, cell))       # by cell, highest h first
        cs = cell[order]
        first = np.r_[True, cs[1:] != cs[:-1]]
        height[cs[first]] = h[order][first]
    height = height.reshape(H, W)
    filled = fill_gaps(height, fill_cells)
    return DSM(grid, height, None, filled)


def fill_gaps(height: np.ndarray, max_cells: int) -> np.ndarray:
    """Fill, in place, NaN cells of ``height`` that lie in gaps at most ``max_cells`` wide
    (inside the closing of the valid mask by a (2k+1)-square); returns the filled mask."""
    valid = np.isfinite(height)
    filled = np.zeros_like(valid)
    k = int(max_cells)
    if k <= 0 or valid.all() or not valid.any():
        return filled
    kernel = np.ones((2 * k + 1, 2 * k + 1), np.uint8)
    closed = cv2.morphologyEx(valid.astype(np.uint8), cv2.MORPH_CLOSE, kernel,
                              borderType=cv2.BORDER_CONSTANT, borderValue=0).astype(bool)
    todo = closed & ~valid
    for _ in range(k + 1):
        if not todo.any():
            break
        ok = np.isfinite(height)
        vals = np.where(ok, height, 0.0).astype(np.float32)
        s = cv2.boxFilter(vals, -1, (3, 3), normalize=False, borderType=cv2.BORDER_CONSTANT)
        n = cv2.boxFilter(ok.astype(np.float32), -1, (3, 3), normalize=False,
                          borderType=cv2.BORDER_CONSTANT)
        now = todo & (n > 0)
        height[now] = s[now] / n[now]
        filled |= now
        todo &= ~now
    return filled


def load_points(path) -> np.ndarray:
    """(n, 3) float64 world points of a point cloud: PLY (vertices), LAS/LAZ (laspy; LAZ
    needs a laspy LAZ backend) or XYZ text (x y z per line, more columns ignored)."""
    path = Path(path)
    if not path.is_file():
        raise InputError("point cloud not found", path)
    ext = path.suffix.lower()
    try:
        if ext in (".las", ".laz"):
            import laspy

            las = laspy.read(str(path))
            pts = np.stack([np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)], 1)
        elif ext == ".ply":
            import trimesh

            obj = trimesh.load(str(path), process=False)
            if not hasattr(obj, "vertices"):
                raise InputError("PLY file holds no vertices", path)
            pts = np.asarray(obj.vertices, np.float64)
        elif ext in (".xyz", ".txt", ".pts"):
            pts = np.loadtxt(path, dtype=np.float64, ndmin=2, usecols=(0, 1, 2))
        else:
            raise InputError("unknown point cloud format (use .ply, .las, .laz or .xyz)", path)
    except InputError:
        raise
    except Exception as err:  # parsers raise many exception types on corrupt files
        raise InputError(f"cannot read point cloud ({err})", path) from err
    pts = np.asarray(pts, np.float64).reshape(-1, 3)
    if len(pts) == 0:
        raise InputError("the point cloud is empty", path)
    bad = ~np.isfinite(pts).all(1)
    if bad.any():
        raise InputError(f"{int(bad.sum())} points have NaN or infinite coordinates", path)
    return pts


def occlusion_mesh(dsm: DSM, max_cells: int = 1024) -> tuple[np.ndarray, np.ndarray]:
    """A 2.5D triangle mesh of ``dsm`` (vertices (n, 3) absolute world, faces (m, 3)) at
    most ``max_cells`` cells per side (block maxima of h): the stand-in occluder for the
    photos' depth buffers when there is no mesh. Neighbouring cells are always joined, so
    height jumps become vertical curtains (the walls a height field implies)."""
    g = dsm.grid
    step = max(1, int(np.ceil(max(g.shape) / max_cells)))
    H, W = g.shape
    Hs, Ws = -(-H // step), -(-W // step)
    pad = np.full((Hs * step, Ws * step), np.nan, np.float32)
    pad[:H, :W] = dsm.height
    with np.errstate(all="ignore"):
        blk = pad.reshape(Hs, step, Ws, step)
        valid = np.isfinite(blk).any(axis=(1, 3))
        hs = np.where(valid, np.nanmax(np.where(np.isfinite(blk), blk, -np.inf), axis=(1, 3)),
                      np.nan)
    rr, cc = np.mgrid[0:Hs, 0:Ws]
    u = g.u0 + (cc + 0.5) * step * g.gsd
    v = g.v0 - (rr + 0.5) * step * g.gsd
    verts = g.to_world(np.stack([u.ravel(), v.ravel(), np.nan_to_num(hs).ravel()], 1))
    idx = np.arange(Hs * Ws).reshape(Hs, Ws)
    a, b = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel()
    c, d = idx[1:, :-1].ravel(), idx[1:, 1:].ravel()
    ok = valid.ravel()
    quad = ok[a] & ok[b] & ok[c] & ok[d]
    t1 = np.stack([a, c, b], 1)[quad]
    t2 = np.stack([b, c, d], 1)[quad]
    faces = np.concatenate([t1, t2]).astype(np.int64)
    if len(faces) == 0:
        raise InputError("the point cloud gives no surface to test occlusions against")
    return verts, faces
