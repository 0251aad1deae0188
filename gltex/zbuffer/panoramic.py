"""Label and depth buffers of panoramic line cameras (gltex.panoramic) on the GPU.

Contract (as gltex.zbuffer.buffers, for a panorama of n_columns x n_rows pixels):
    labels  (n_rows, n_columns) uint32: mesh triangle index + 1 of the first surface the
            pixel's ray (``PanoramicCamera.rays``) hits; 0 where it hits nothing.
    depth   (n_rows, n_columns) float32: z_L of that hit (metres along the line camera's
            optical axis at the pixel's column); 0 where ``labels == 0``.

The rasteriser is pinhole, so a panorama is drawn by *projecting on the CPU and
tessellating*: every triangle is split (edge by edge, so neighbours never get
T-junctions) until the panoramic image of each of its edges deviates from the straight
chord between its projected end points by less than ``tol_px`` (sampled at 1/4, 1/2, 3/4);
the vertices carry their exact float64 panoramic pixel, so the rasterised coverage of a
triangle differs from its true (curved) image by less than the tolerance at its edges.
Inside, every fragment intersects its own pixel's exact ray with the triangle's plane
(``shaders/panoramic_label_depth.frag``, ``shaders/panoramic.glsl``): depth is exact and
the nearest surface wins per pixel. ``tessellation_error`` measures the chord error of a
tessellation (on 15 points per edge).

Columns are angles, so a triangle's image can cross the seam where the columns jump by
a turn (half a turn from the middle column): its corners are unwrapped to one turn and,
where it reaches past the panorama's first or last column, it is drawn once more a turn
away (``corner_pixels``), which closes a full-turn panorama's seam.
"""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from gltex.errors import InputError
from gltex.gl.context import GLContext, read_attachment
from gltex.panoramic import PanoramicCamera
from gltex.zbuffer.buffers import CameraBuffers, label_depth_target, release_target

TOL_PX = 0.05            # chord tolerance of the tessellation (pixels)
MAX_LEVELS = 14          # subdivision passes at most
MAX_FACES = 4_000_000    # stop splitting beyond this many triangles
_SAMPLES = np.array([0.25, 0.5, 0.75])


@dataclass
class Tessellation:
    """A mesh split for one panorama: vertices (n, 3) float64 world, their pixels (n, 2),
    faces (m, 3), parent (m,) mesh face of each triangle, levels: passes taken."""

    vertices: np.ndarray
    pixels: np.ndarray
    faces: np.ndarray
    parent: np.ndarray
    levels: int


def _unwrap(col, ref, period):
    """Columns ``col`` moved by whole turns (``period`` columns) to within half a turn of
    ``ref`` (broadcasting)."""
    return ref + np.remainder(col - ref + 0.5 * period, period) - 0.5 * period


FAR_ROW = 1e9  # row given to points no column sees (at or beyond the line's vertical)


def _tess_project(cam: PanoramicCamera, X: np.ndarray):
    """(pixels (n, 2), unseen (n,)) for the tessellation: points that no column sees
    in front of the line (z_L <= 0, or within the eccentricity circle: straight up or
    down the axis) get the row +-FAR_ROW on their side and their azimuth's column, so
    that edges towards them are split and the triangles at them dropped."""
    px, z = cam.project_depth(X)
    unseen = ~(z > 0) | ~np.isfinite(px).all(1)
    if unseen.any():
        it = cam.intrinsics
        p = cam.pose.transform(X[unseen])
        theta = np.arctan2(p[:, 0], p[:, 2])
        theta = it.middle + np.remainder(theta - it.middle + np.pi, 2 * np.pi) - np.pi
        px[unseen, 0] = (theta - it.start) / it.step
        px[unseen, 1] = np.where(p[:, 1] >= 0, FAR_ROW, -FAR_ROW)
    return px, unseen


def _chord_error(cam: PanoramicCamera, A, B, pa, pb, t=_SAMPLES):
    """Largest distance (px) of the images of A + t (B - A) from the chord pa-pb, per edge,
    and whether the samples lie all off one side of the image. Columns are unwrapped
    along the edge (from pa), so an edge across the panorama's back is measured on one
    side of it; ``pb`` must come unwrapped to pa."""
    P = A[:, None, :] + t[None, :, None] * (B - A)[:, None, :]
    q = _tess_project(cam, P.reshape(-1, 3))[0].reshape(len(A), len(t), 2)
    q[..., 0] = _unwrap(q[..., 0], pa[:, None, 0], 2 * np.pi / cam.intrinsics.step)
    d = pb - pa
    length = np.linalg.norm(d, axis=1)
    safe = np.where(length > 1e-12, length, 1.0)
    rel = q - pa[:, None, :]
    cross = np.abs(rel[..., 0] * d[:, None, 1] - rel[..., 1] * d[:, None, 0]) / safe[:, None]
    along = np.linalg.norm(rel, axis=2)
    err = np.where(length[:, None] > 1e-12, cross, along).max(1)
    W, H = cam.size
    pts = np.concatenate([pa[:, None], q, pb[:, None]], 1)
    off = ((pts[..., 0] < -1).all(1) | (pts[..., 0] > W).all(1)
           | (pts[..., 1] < -1).all(1) | (pts[..., 1] > H).all(1))
    return np.where(np.isfinite(err), err, np.inf), off


def _split(faces, split_mid):
    """Red-green refinement: faces (m, 3) and split_mid (m, 3) (vertex index of the
    midpoint of edge k = (v_k, v_k+1), -1 = not split) -> (new faces, parent row)."""
    n_split = (split_mid >= 0).sum(1)
    out, parent = [faces[n_split == 0]], [np.flatnonzero(n_split == 0)]
    # rotate each triangle so that its split pattern is canonical
    for count in (1, 2, 3):
        rows = np.flatnonzero(n_split == count)
        if len(rows) == 0:
            continue
        f, s = faces[rows], split_mid[rows]
        if count == 1:
            first = np.argmax(s >= 0, axis=1)                   # the split edge -> edge 0
        elif count == 2:
            first = (np.argmax(s < 0, axis=1) + 1) % 3          # the unsplit edge -> edge 2
        else:
            first = np.zeros(len(rows), np.int64)
        idx = (first[:, None] + np.arange(3)) % 3
        a, b, c = (np.take_along_axis(f, idx, 1)[:, k] for k in range(3))
        m0, m1, m2 = (np.take_along_axis(s, idx, 1)[:, k] for k in range(3))
        if count == 1:
            tris = [(a, m0, c), (m0, b, c)]
        elif count == 2:
            tris = [(m0, b, m1), (a, m0, m1), (a, m1, c)]
        else:
            tris = [(a, m0, m2), (m0, b, m1), (m2, m1, c), (m0, m1, m2)]
        for tri in tris:
            out.append(np.stack(tri, 1))
            parent.append(rows)
    return np.concatenate(out), np.concatenate(parent)


def tessellate(cam: PanoramicCamera, vertices: np.ndarray, faces: np.ndarray, *,
               tol_px: float = TOL_PX, max_levels: int = MAX_LEVELS) -> Tessellation:
    """Split ``faces`` until every edge's image is within ``tol_px`` of its chord (see the
    module docstring); edges wholly off the image and edges across the panorama's back
    are not split, and triangles across the back are dropped."""
    V = np.asarray(vertices, np.float64)
    F = np.asarray(faces, np.int64)
    parent = np.arange(len(F))
    px, unseen = _tess_project(cam, V)
    period = 2 * np.pi / cam.intrinsics.step
    level = 0
    for level in range(max_levels + 1):
        e = np.sort(np.stack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]], 1), axis=2)
        key = e[..., 0] * len(V) + e[..., 1]
        uniq, inv = np.unique(key.ravel(), return_inverse=True)
        ea, eb = uniq // len(V), uniq % len(V)
        pa, pb = px[ea], px[eb].copy()
        pb[:, 0] = _unwrap(pb[:, 0], pa[:, 0], period)
        err, off = _chord_error(cam, V[ea], V[eb], pa, pb)
        split = (err > tol_px) & ~off
        if not split.any() or level == max_levels or len(F) > MAX_FACES:
            break
        mids = 0.5 * (V[ea[split]] + V[eb[split]])
        mid_index = np.full(len(uniq), -1, np.int64)
        mid_index[split] = len(V) + np.arange(split.sum())
        V = np.concatenate([V, mids])
        mid_px, mid_unseen = _tess_project(cam, mids)
        px = np.concatenate([px, mid_px])
        unseen = np.concatenate([unseen, mid_unseen])
        F, rows = _split(F, mid_index[inv.reshape(-1, 3)])
        parent = parent[rows]
    # drop the triangles at points no column sees (their image is off the panorama)
    keep = ~unseen[F].any(1)
    return Tessellation(V, px, F[keep], parent[keep], level)


def corner_pixels(cam: PanoramicCamera, tess: Tessellation):
    """(pixels (k, 3, 2), triangle (k,)) of the triangles to rasterise: each triangle's
    corners unwrapped to its first corner's turn, and the triangles whose image crosses
    the panorama's seam (the columns a turn apart) drawn once more a turn to the left
    or right, so that they cover both edges of a full-turn panorama."""
    period = 2 * np.pi / cam.intrinsics.step
    px = tess.pixels[tess.faces].copy()                       # (m, 3, 2)
    px[:, :, 0] = _unwrap(px[:, :, 0], px[:, :1, 0], period)
    rows = np.arange(len(px))
    W = cam.size[0]
    lo, hi = px[:, :, 0].min(1), px[:, :, 0].max(1)
    right = np.flatnonzero(hi > W - 0.5)                      # reaches past the last column
    left = np.flatnonzero(lo < -0.5)
    shifted = [px]
    extra = [rows]
    for sel, shift in ((right, -period), (left, period)):
        if len(sel) and period <= W + 2 * np.ptp(px[sel, :, 0], axis=1).max():
            moved = px[sel].copy()
            moved[:, :, 0] += shift
            shifted.append(moved)
            extra.append(sel)
    return np.concatenate(shifted), np.concatenate(extra)


def tessellation_error(cam: PanoramicCamera, tess: Tessellation, samples: int = 15
                       ) -> float:
    """Largest distance (px) between an edge's true image and its chord, over the edges
    of ``tess`` that reach into the image (``samples`` points per edge)."""
    F = tess.faces
    e = np.unique(np.sort(np.stack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]], 1)
                          .reshape(-1, 2), axis=1), axis=0)
    t = np.linspace(0.0, 1.0, samples + 2)[1:-1]
    pa, pb = tess.pixels[e[:, 0]], tess.pixels[e[:, 1]].copy()
    pb[:, 0] = _unwrap(pb[:, 0], pa[:, 0], 2 * np.pi / cam.intrinsics.step)
    err, off = _chord_error(cam, tess.vertices[e[:, 0]], tess.vertices[e[:, 1]], pa, pb, t)
    return float(err[~off].max(initial=0.0))  # (unseen points are off by FAR_ROW)


class PanoramicLabelDepthRenderer:
    """Label/depth buffers of one mesh for panoramic cameras (see the module docstring).

    ``vertices`` (n, 3) float64 world, ``faces`` (m, 3); ``origin`` the scene origin the
    GPU works relative to (float32). Call ``release()`` or use as a context manager.
    """

    def __init__(self, gl: GLContext, vertices: np.ndarray, faces: np.ndarray,
                 origin: np.ndarray | None = None, *, tol_px: float = TOL_PX):
        faces = np.asarray(faces)
        if faces.ndim != 2 or faces.shape[1] != 3 or len(faces) == 0:
            raise InputError(f"faces must be a non-empty (m, 3) array, got {faces.shape}")
        self.gl = gl
        self.vertices = np.asarray(vertices, np.float64)
        self.faces = faces.astype(np.int64)
        self.origin = np.zeros(3) if origin is None else np.asarray(origin, np.float64)
        self.tol_px = float(tol_px)
        tri = self.vertices[self.faces] - self.origin
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
        self._planes = np.concatenate([n, np.einsum("ij,ij->i", n, tri[:, 0])[:, None]], 1)
        self._prog = gl.program("panoramic_label_depth.vert", "panoramic_label_depth.frag")
        self._fbo = None
        self._size = None
        self._attachments = ()
        self.last_tessellation: Tessellation | None = None

    def _framebuffer(self, size):
        if self._size != size:
            self._release_fbo()
            self._fbo, self._attachments = label_depth_target(self.gl.ctx, size)
            self._size = size
        return self._fbo

    def _release_fbo(self):
        release_target(self.gl, self._fbo, self._attachments)
        self._fbo, self._size, self._attachments = None, None, ()

    def release(self):
        self._release_fbo()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()

    def render(self, camera: PanoramicCamera) -> CameraBuffers:
        """Labels and depth of ``camera`` (see the module docstring); ``near``/``far``:
        the depth range (m) the pass used."""
        tess = tessellate(camera, self.vertices, self.faces, tol_px=self.tol_px)
        self.last_tessellation = tess
        W, H = camera.size
        z = camera.project_depth(self.vertices)[1]
        far = float(np.nanmax(np.abs(z)) if np.isfinite(z).any() else 1.0) * 1.5 + 1.0
        corners, tri = corner_pixels(camera, tess)
        px = corners.reshape(-1, 2)
        planes = np.repeat(self._planes[tess.parent[tri]], 3, 0)
        labels = np.repeat((tess.parent[tri] + 1).astype(np.uint32), 3)
        data = np.zeros(len(px), dtype=[("px", "f4", 2), ("plane", "f4", 4), ("label", "u4")])
        data["px"], data["plane"], data["label"] = px, planes, labels
        ctx = self.gl.ctx
        vbo = ctx.buffer(data.tobytes())
        vao = ctx.vertex_array(self._prog, [(vbo, "2f 4f 1u", "in_px", "in_plane",
                                             "in_label")])
        try:
            fbo = self._framebuffer((W, H))
            fbo.use()
            fbo.viewport = (0, 0, W, H)
            fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            ctx.enable(moderngl.DEPTH_TEST)
            ctx.disable(moderngl.CULL_FACE | moderngl.BLEND)
            self._set_uniforms(camera, far)
            vao.render(moderngl.TRIANGLES)
            out_labels = read_attachment(fbo, 0, (H, W), np.uint32)
            out_depth = read_attachment(fbo, 1, (H, W), np.float32)
        finally:
            vao.release()
            vbo.release()
        out_depth[out_labels == 0] = 0.0
        return CameraBuffers(out_labels, out_depth, 0.0, far)

    def _set_uniforms(self, camera: PanoramicCamera, far: float):
        set_panoramic_uniforms(self._prog, "pano", camera, self.origin)
        R = camera.pose.R
        self._prog["world_from_stage"].write(np.ascontiguousarray(R, np.float32).tobytes())
        self._prog["stage_center"].value = tuple(camera.center - self.origin)
        self._prog["image_size"].value = tuple(float(v) for v in camera.size)
        self._prog["far"].value = far


def panoramic_uniform_values(camera: PanoramicCamera, origin: np.ndarray) -> dict:
    """Values of the GLSL ``Panoramic`` struct (shaders/panoramic.glsl) of a camera, for
    points relative to ``origin``: member name -> tuple / bytes."""
    from gltex.camera import gl_matrix_bytes

    it = camera.intrinsics
    T = it.tilt
    return {"view": gl_matrix_bytes(camera.pose.relative_to(origin).matrix),
            "a": (it.start, it.step, it.f, it.y0), "b": (it.k1, it.k2, it.ecc_x, it.ecc_z),
            "t0": tuple(T[0]), "t1": tuple(T[1]), "t2": tuple(T[2]),
            "mid_wrap": (it.middle, 0.0)}


def set_panoramic_uniforms(prog, name: str, camera: PanoramicCamera,
                           origin: np.ndarray) -> None:
    """Upload ``camera`` into the ``Panoramic`` uniform ``name`` (e.g. "pano" or
    "pano[3]") of ``prog``."""
    for member, value in panoramic_uniform_values(camera, origin).items():
        uniform = prog[f"{name}.{member}"]
        if isinstance(value, bytes):
            uniform.write(value)
        else:
            uniform.value = tuple(float(v) for v in value)
