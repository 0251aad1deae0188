"""Per-camera label and depth buffers rendered headless on the GPU.

Contract (for every photo, at its full resolution, for the *distorted* photo):
    labels  (H, W) uint32: index of the triangle the pixel's ray hits first, plus one;
            0 where the ray hits nothing.
    depth   (H, W) float32: metric depth of that hit along the camera z axis (metres,
            OpenCV frame); 0 where ``labels == 0``.

Distortion: OpenGL rasterises pinhole projections only. A photo with lens distortion is
rendered into an undistorted *canvas* (``gltex.canvas``): the pinhole image with the
photo's focal lengths, grown by a margin so it covers every distorted pixel. Labels are
resampled into the photo through the distortion map with nearest neighbour; where the
2 x 2 canvas pixels around the pixel's ray disagree (near triangle edges), the ray is
intersected with each of those triangles and the nearest hit wins, so each photo pixel
gets the triangle its own ray hits (``refine_edges``). Depth is then recomputed exactly:
the pixel's ray (iterative undistortion) intersected with the plane of its labelled
triangle, so depth is exact for the triangle the pixel was given.

Large scene coordinates: vertices go to the GPU as float32 *relative to the scene
origin* (float64), with the pose transformed to match (``Pose.relative_to``).
"""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from gltex.camera import Camera, gl_matrix_bytes, gl_projection
from gltex.canvas import NEAREST, Canvas, make_canvas
from gltex.errors import InputError
from gltex.gl.context import GLContext


@dataclass(frozen=True, eq=False)
class CameraBuffers:
    """Label and depth buffers of one photo (see the module docstring for the contract)."""

    labels: np.ndarray
    depth: np.ndarray | None
    near: float
    far: float


class LabelDepthRenderer:
    """Renders label/depth buffers of one mesh for any number of cameras.

    The mesh is uploaded once (origin-relative float32 vertices, uint32 faces); GL
    framebuffers are kept for the last canvas size so a sequence of photos of the same
    size reuses them. Call ``release()`` (or use as a context manager) when done.
    """

    def __init__(self, gl: GLContext, vertices: np.ndarray, faces: np.ndarray,
                 origin: np.ndarray | None = None, *, canvas_scale: float = 1.0):
        vertices = np.asarray(vertices, dtype=np.float64)
        faces = np.asarray(faces)
        if faces.ndim != 2 or faces.shape[1] != 3 or faces.shape[0] == 0:
            raise InputError(f"faces must be a non-empty (m, 3) array, got {faces.shape}")
        if faces.shape[0] >= 2**32 - 1:
            raise InputError("too many faces for 32-bit labels")
        self.gl = gl
        self.origin = np.zeros(3) if origin is None else np.asarray(origin, dtype=np.float64)
        self.canvas_scale = float(canvas_scale)
        self.vertices = vertices
        self.faces = faces.astype(np.int64)
        self.n_faces = int(faces.shape[0])
        rel = (vertices - self.origin).astype(np.float32)
        ctx = gl.ctx
        self._prog = gl.program("label_depth.vert", "label_depth.frag")
        self._vbo = ctx.buffer(rel.tobytes())
        self._ibo = ctx.buffer(faces.astype(np.uint32).tobytes())
        self._vao = ctx.vertex_array(self._prog, [(self._vbo, "3f", "in_pos")],
                                     index_buffer=self._ibo, index_element_size=4)
        self._fbo = None
        self._fbo_size = None
        self._attachments = ()
        self._canvases: dict[tuple, Canvas] = {}
        self._floors: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        lo, hi = vertices.min(0), vertices.max(0)
        self._bbox_corners = np.array([[x, y, z] for x in (lo[0], hi[0])
                                       for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])

    # --- GL resources ---------------------------------------------------------------------

    def _framebuffer(self, size: tuple[int, int]):
        if self._fbo_size != size:
            self._release_fbo()
            ctx = self.gl.ctx
            labels = ctx.texture(size, 1, dtype="u4")
            depth = ctx.texture(size, 1, dtype="f4")
            zbuf = ctx.depth_renderbuffer(size)
            self._fbo = ctx.framebuffer(color_attachments=[labels, depth], depth_attachment=zbuf)
            self._attachments = (labels, depth, zbuf)
            self._fbo_size = size
        return self._fbo

    def _release_fbo(self):
        if self._fbo is not None:
            self._fbo.release()
            for a in self._attachments:
                a.release()
        self._fbo, self._fbo_size, self._attachments = None, None, ()

    def release(self):
        self._release_fbo()
        for obj in (self._vao, self._ibo, self._vbo):
            obj.release()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()

    def canvas_for(self, camera: Camera) -> Canvas:
        """The pinhole canvas of this camera's intrinsics (cached per intrinsics)."""
        intr = camera.intrinsics
        key = (intr.width, intr.height, intr.fx, intr.fy, intr.cx, intr.cy,
               tuple(intr.dist), self.canvas_scale)
        if key not in self._canvases:
            if len(self._canvases) > 8:
                self._canvases.clear()
            self._canvases[key] = make_canvas(intr, scale=self.canvas_scale)
        return self._canvases[key]

    def near_far(self, camera: Camera) -> tuple[float, float]:
        """Near/far planes (m) bracketing the mesh's bounding box in this camera."""
        z = camera.pose.transform(self._bbox_corners)[:, 2]
        far = float(z.max()) * 1.01 + 1e-3
        if far <= 0:
            return 0.01, 1.0  # everything behind the camera
        near = max(float(z.min()) * 0.99, far * 1e-5)
        return near, far

    # --- rendering ------------------------------------------------------------------------

    def render_canvas(self, camera: Camera) -> tuple[np.ndarray, np.ndarray, Canvas, float,
                                                     float]:
        """Labels and depth in the camera's undistorted canvas (H', W')."""
        canvas = self.canvas_for(camera)
        near, far = self.near_far(camera)
        size = canvas.intrinsics.size
        ctx = self.gl.ctx
        fbo = self._framebuffer(size)
        fbo.use()
        fbo.viewport = (0, 0, *size)
        fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.disable(moderngl.CULL_FACE)
        view = camera.pose.relative_to(self.origin).matrix
        self._prog["view"].write(gl_matrix_bytes(view))
        self._prog["projection"].write(gl_matrix_bytes(gl_projection(canvas.intrinsics, near,
                                                                     far)))
        self._vao.render(moderngl.TRIANGLES)
        w, h = size
        labels = np.frombuffer(fbo.read(attachment=0, components=1, dtype="u4"),
                               np.uint32).reshape(h, w)
        depth = np.frombuffer(fbo.read(attachment=1, components=1, dtype="f4"),
                              np.float32).reshape(h, w)
        return labels, depth, canvas, near, far

    def render(self, camera: Camera, *, with_depth: bool = True) -> CameraBuffers:
        """Label (and depth) buffers of the distorted photo; see the module docstring."""
        labels_c, depth_c, canvas, near, far = self.render_canvas(camera)
        if canvas.is_identity:
            return CameraBuffers(labels_c.copy(), depth_c.copy() if with_depth else None,
                                 near, far)
        labels = canvas.to_photo(labels_c, NEAREST)
        self.refine_edges(camera, labels, labels_c, canvas)
        depth = None
        if with_depth:
            depth = self.exact_depth(camera, labels, canvas)
            # Where the nearest canvas pixel gave a triangle that the ray only grazes,
            # the plane intersection runs off; keep the canvas depth there.
            nearest = canvas.to_photo(depth_c, NEAREST)
            off = np.abs(depth - nearest) > 0.05 * nearest
            depth[off] = nearest[off]
        return CameraBuffers(labels, depth, near, far)

    def refine_edges(self, camera: Camera, labels: np.ndarray, labels_c: np.ndarray,
                     canvas: Canvas) -> None:
        """Fix, in place, photo pixels near triangle edges of the canvas.

        Where the 2 x 2 canvas pixels around a photo pixel's ray carry different labels,
        the nearest one may be the wrong triangle. For those pixels the ray (camera frame,
        undistorted direction (x, y, 1)) is intersected with each of the (up to four)
        candidate triangles, Moller-Trumbore, and the nearest hit wins; if none is hit
        (the ray passes a gap between them) the nearest-neighbour label stays.
        """
        x0, y0 = self._floor_maps(canvas)
        # canvas 2x2 blocks (top-left corner at each pixel) whose labels are not uniform
        block = np.zeros(labels_c.shape, bool)
        tl = labels_c[:-1, :-1]
        block[:-1, :-1] = ((tl != labels_c[:-1, 1:]) | (tl != labels_c[1:, :-1])
                           | (tl != labels_c[1:, 1:]))
        rows, cols = np.nonzero(block[y0, x0])
        if rows.size == 0:
            return
        bx, by = x0[rows, cols], y0[rows, cols]
        cand = np.stack([labels_c[by, bx], labels_c[by, bx + 1], labels_c[by + 1, bx],
                         labels_c[by + 1, bx + 1]], axis=-1).astype(np.int64)  # face + 1
        ci = canvas.intrinsics
        d = np.stack([(canvas.map_x[rows, cols] - ci.cx) / ci.fx,
                      (canvas.map_y[rows, cols] - ci.cy) / ci.fy,
                      np.ones(rows.size)], axis=1)
        best_t = np.full(rows.size, np.inf)
        best = labels[rows, cols].astype(np.int64)
        found = np.zeros(rows.size, bool)
        v_cam = camera.pose.transform(self.vertices)
        for j in range(4):
            lab = cand[:, j]
            ok = lab > 0
            if not ok.any():
                continue
            idx = np.nonzero(ok)[0]
            t = _ray_triangle(d[idx], v_cam[self.faces[lab[idx] - 1]])
            better = t < best_t[idx]
            best_t[idx[better]] = t[better]
            best[idx[better]] = lab[idx[better]]
            found[idx[better]] = True
        labels[rows[found], cols[found]] = best[found].astype(np.uint32)

    def _floor_maps(self, canvas: Canvas) -> tuple[np.ndarray, np.ndarray]:
        """Integer canvas pixel (x0, y0) of the 2x2 block around each photo pixel's ray."""
        key = id(canvas)
        if key not in self._floors:
            ch, cw = canvas.intrinsics.height, canvas.intrinsics.width
            if len(self._floors) >= len(self._canvases) + 1:
                self._floors.clear()
            self._floors[key] = (
                np.clip(np.floor(canvas.map_x), 0, cw - 2).astype(np.int32),
                np.clip(np.floor(canvas.map_y), 0, ch - 2).astype(np.int32))
        return self._floors[key]

    def exact_depth(self, camera: Camera, labels: np.ndarray, canvas: Canvas) -> np.ndarray:
        """Camera-z depth (H, W) float32 of each pixel's ray on its labelled triangle.

        The ray through photo pixel p has undistorted direction (x, y, 1) in the camera
        frame (recovered from the distortion map); the triangle plane n.X = c in the
        camera frame gives depth z = c / (n . (x, y, 1)).
        """
        tri = camera.pose.transform(self.vertices)[self.faces]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        c = np.einsum("ij,ij->i", n, tri[:, 0])
        ci = canvas.intrinsics
        depth = np.zeros(labels.shape, np.float32)
        rows = max(1, 2_000_000 // labels.shape[1])
        for r0 in range(0, labels.shape[0], rows):
            lab = labels[r0:r0 + rows]
            hit = lab > 0
            f = lab[hit].astype(np.int64) - 1
            x = (canvas.map_x[r0:r0 + rows][hit] - ci.cx) / ci.fx
            y = (canvas.map_y[r0:r0 + rows][hit] - ci.cy) / ci.fy
            denom = n[f, 0] * x + n[f, 1] * y + n[f, 2]
            with np.errstate(divide="ignore", invalid="ignore"):
                z = np.where(np.abs(denom) > 1e-30, c[f] / denom, 0.0)
            block = depth[r0:r0 + rows]
            block[hit] = z
        return depth


def _ray_triangle(d: np.ndarray, tri: np.ndarray, eps: float = 1e-12) -> np.ndarray:
    """Ray parameter t (k,) of rays from the origin along d (k, 3) hitting triangles
    tri (k, 3, 3) (Moller-Trumbore, both sides); inf where they miss."""
    e1 = tri[:, 1] - tri[:, 0]
    e2 = tri[:, 2] - tri[:, 0]
    p = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > eps
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = -tri[:, 0]
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = np.einsum("ij,ij->i", d, q) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    return np.where(hit, t, np.inf)
