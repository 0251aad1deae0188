"""Per-camera label and depth buffers rendered headless on the GPU.

Contract (for every photo, at its full resolution, for the *distorted* photo):
    labels  (H, W) uint32: index of the triangle the pixel's ray hits first, plus one;
            0 where the ray hits nothing.
    depth   (H, W) float32: metric depth of that hit along the camera z axis (metres,
            OpenCV frame); 0 where ``labels == 0``.

Distortion: OpenGL rasterises pinhole projections only. A photo with lens distortion is
rendered into an undistorted *canvas* (``gltex.canvas``): the pinhole image with the
photo's focal lengths, grown by a margin so it covers every distorted pixel. A second GPU
pass over the photo's pixels (``shaders/resolve_labels.frag``) then gives each pixel the
triangle its own ray hits: the ray map holds the canvas position of every pixel's ray;
where the 2 x 2 canvas texels around it agree their label is taken, near triangle edges
the ray is intersected with each candidate triangle (and, if none is hit, with their
edge neighbours) and the nearest hit wins. Depth is the exact camera-z of the ray on the
triangle's plane. A compute pass before it (``shaders/camera_faces.comp``) puts every
triangle's corner, edges and plane in the camera frame, so the ray tests read them
directly. The same pass counts the pixels of every triangle (atomic counters), so
visibility never has to read the label image back. Without distortion the canvas is
the photo and the pass only counts. On llvmpipe, an undistorted photo without mask or
occluders whose labels are read back anyway skips the pass: its canvas is read, and its
pixels are counted on the CPU (``_canvas_buffers``).

Photo masks (``gltex.io.masks``): ``render(camera, mask=keep)`` uploads the (H, W) bool
mask to the resolve pass, which gives every masked pixel label 0 and depth 0 before it is
counted, so labels, depth and counts all leave masked pixels out.

Occluders (``occluders=(vertices, faces)``, e.g. the neighbouring buildings of a
district): extra triangles drawn into the same buffers, so they hide the mesh where they
are nearer, but they are not part of the result: a pixel whose nearest hit is an occluder
gets label 0 and depth 0 and is not counted (the resolve pass's OCCLUDERS variant), exactly
as a masked pixel; labels, counts and ``n_faces`` stay the mesh's.

Large scene coordinates: vertices go to the GPU as float32 *relative to the scene
origin* (float64), with the pose transformed to match (``Pose.relative_to``).
"""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from gltex.camera import Camera, gl_matrix_bytes, gl_projection
from gltex.canvas import Canvas, canvas_for
from gltex.errors import InputError
from gltex.gl.context import GLContext, read_attachment


DENSE_MESH_FACES = 250_000


@dataclass(frozen=True, eq=False)
class CameraBuffers:
    """Label and depth buffers of one photo (see the module docstring for the contract);
    counts (n_faces,) int64: pixels of each triangle in the photo (before any culling).
    labels / depth are None when not asked for."""

    labels: np.ndarray | None
    depth: np.ndarray | None
    near: float
    far: float
    counts: np.ndarray | None = None


def label_depth_target(ctx, size: tuple[int, int]):
    """(framebuffer, (labels, depth, zbuf)) of ``size`` (W, H) pixels: a u32 label and an
    f32 depth colour attachment (nearest filtering: read with texelFetch) and a depth
    renderbuffer, what the label/depth passes draw into."""
    labels = ctx.texture(size, 1, dtype="u4")
    depth = ctx.texture(size, 1, dtype="f4")
    for tex in (labels, depth):
        tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    zbuf = ctx.depth_renderbuffer(size)
    fbo = ctx.framebuffer(color_attachments=[labels, depth], depth_attachment=zbuf)
    return fbo, (labels, depth, zbuf)


def release_target(gl, fbo, attachments) -> None:
    """Release a framebuffer (through ``gl``, which may hold it bound) and its attachments;
    nothing when ``fbo`` is None."""
    if fbo is not None:
        gl.release_framebuffer(fbo)
        for a in attachments:
            a.release()
        gl.drop_released()


class LabelDepthRenderer:
    """Renders label/depth buffers of one mesh for any number of cameras.

    The mesh is uploaded once (origin-relative float32 vertices, uint32 faces); GL
    framebuffers are kept for the last canvas size so a sequence of photos of the same
    size reuses them. ``test_neighbours``: also test the edge neighbours of the candidate
    triangles at edges (default: for meshes over DENSE_MESH_FACES triangles).
    ``occluders``: (vertices (k, 3) float64 world, faces (l, 3)) that hide the mesh but get
    no label (module docstring); ``vertices``/``faces`` attributes then hold the mesh's
    followed by the occluders', ``n_faces`` the mesh's count. Call ``release()`` (or use
    as a context manager) when done.
    """

    def __init__(self, gl: GLContext, vertices: np.ndarray, faces: np.ndarray,
                 origin: np.ndarray | None = None, *, canvas_scale: float = 1.0,
                 test_neighbours: bool | None = None,
                 occluders: tuple[np.ndarray, np.ndarray] | None = None):
        vertices = np.asarray(vertices, dtype=np.float64)
        faces = np.asarray(faces)
        if faces.ndim != 2 or faces.shape[1] != 3 or faces.shape[0] == 0:
            raise InputError(f"faces must be a non-empty (m, 3) array, got {faces.shape}")
        self.n_faces = int(faces.shape[0])
        self.has_occluders = occluders is not None and len(occluders[1]) > 0
        if self.has_occluders:
            occ_v = np.asarray(occluders[0], dtype=np.float64).reshape(-1, 3)
            occ_f = np.asarray(occluders[1], dtype=np.int64).reshape(-1, 3)
            faces = np.concatenate([faces.astype(np.int64), occ_f + len(vertices)])
            vertices = np.concatenate([vertices, occ_v])
        if faces.shape[0] >= 2**32 - 1:
            raise InputError("too many faces for 32-bit labels")
        self.gl = gl
        self.origin = np.zeros(3) if origin is None else np.asarray(origin, dtype=np.float64)
        self.canvas_scale = float(canvas_scale)
        self.vertices = vertices
        self.faces = faces.astype(np.int64)
        # Testing the edge neighbours of the candidates matters for dense meshes, whose
        # triangles are a few pixels across (the true triangle can miss all four canvas
        # texels around a ray); it doubles the resolve cost, so by default only there.
        self.test_neighbours = (len(self.faces) > DENSE_MESH_FACES if test_neighbours is None
                                else bool(test_neighbours))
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
        self._ray_maps: dict[int, tuple] = {}  # id(canvas) -> (canvas, RG32F texture)
        self._photo_fbo = None
        self._photo_size = None
        self._photo_attachments = ()
        self._resolve_vaos: dict[tuple, object] = {}
        self._mask_tex = None  # R8UI photo mask of the last masked render, photo size
        self._counts = ctx.buffer(reserve=(len(self.faces) + 1) * 4)
        self._cam_vertices = ctx.buffer(reserve=rel.nbytes)
        # llvmpipe runs the resolve pass's atomic counters on the CPU: an undistorted photo
        # whose labels are read anyway is read straight from its canvas (_canvas_buffers)
        self._read_canvas_directly = gl.is_software
        self._planes = ctx.buffer(reserve=len(self.faces) * 16)  # vec4 per face
        self._tris = ctx.buffer(reserve=len(self.faces) * 48)    # 3 vec4 per face
        self._adjacency = ctx.buffer(edge_neighbours(self.faces).astype(np.int32).tobytes())
        lo, hi = vertices.min(0), vertices.max(0)
        self._bbox_corners = np.array([[x, y, z] for x in (lo[0], hi[0])
                                       for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])

    # --- GL resources ---------------------------------------------------------------------

    def _framebuffer(self, size: tuple[int, int]):
        if self._fbo_size != size:
            self._release_fbo()
            self._fbo, self._attachments = label_depth_target(self.gl.ctx, size)
            self._fbo_size = size
        return self._fbo

    def _release_fbo(self):
        release_target(self.gl, self._fbo, self._attachments)
        self._fbo, self._fbo_size, self._attachments = None, None, ()

    def _photo_framebuffer(self, size: tuple[int, int]):
        if self._photo_size != size:
            release_target(self.gl, self._photo_fbo, self._photo_attachments)
            ctx = self.gl.ctx
            labels = ctx.texture(size, 1, dtype="u4")
            depth = ctx.texture(size, 1, dtype="f4")
            self._photo_fbo = ctx.framebuffer(color_attachments=[labels, depth])
            self._photo_attachments = (labels, depth)
            self._photo_size = size
        return self._photo_fbo

    def _resolve_program(self, *, identity: bool, depth: bool, counts: bool,
                         mask: bool = False):
        """The resolve shader variant (compiled once per context) and its vertex array."""
        defines = {}
        if identity:
            defines["IDENTITY"] = 1
        else:
            if self.test_neighbours:
                defines["ADJACENCY"] = 1
            if depth:
                defines["DEPTH"] = 1
        if counts:
            defines["COUNTS"] = 1
        if mask:
            defines["MASK"] = 1
        if self.has_occluders:
            defines["OCCLUDERS"] = 1
        prog = self.gl.program("fullscreen.vert", "resolve_labels.frag", defines=defines)
        key = tuple(sorted(defines))
        if key not in self._resolve_vaos:
            self._resolve_vaos[key] = self.gl.ctx.vertex_array(prog, [])
        return prog, self._resolve_vaos[key]

    def _ray_map(self, canvas: Canvas):
        """RG32F texture of the canvas's ray map (kept with the canvas it was made from)."""
        key = id(canvas)
        held = self._ray_maps.get(key)
        if held is None or held[0] is not canvas:
            if held is not None:
                held[1].release()
            W, H = canvas.photo.size
            data = np.dstack([canvas.map_x, canvas.map_y]).astype(np.float32)
            tex = self.gl.ctx.texture((W, H), 2, data.tobytes(), dtype="f4")
            tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._ray_maps[key] = held = (canvas, tex)
        return held[1]

    def _mask_texture(self, keep: np.ndarray, size: tuple[int, int]):
        """R8UI texture of a photo mask (1 = use, 0 = ignore), reused while the size holds."""
        W, H = size
        keep = np.asarray(keep)
        if keep.shape != (H, W):
            raise InputError(f"mask is {keep.shape[1]}x{keep.shape[0]} pixels, the photo "
                             f"{W}x{H}")
        if self._mask_tex is None or self._mask_tex.size != (W, H):
            if self._mask_tex is not None:
                self._mask_tex.release()
            self._mask_tex = self.gl.ctx.texture((W, H), 1, dtype="u1")
            self._mask_tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self._mask_tex.write(np.ascontiguousarray(keep, dtype=np.uint8).tobytes())
        return self._mask_tex

    def release(self):
        self._release_fbo()
        if self._mask_tex is not None:
            self._mask_tex.release()
            self._mask_tex = None
        release_target(self.gl, self._photo_fbo, self._photo_attachments)
        for _, tex in self._ray_maps.values():
            tex.release()
        for vao in self._resolve_vaos.values():
            vao.release()
        for obj in (self._vao, self._ibo, self._vbo, self._counts, self._adjacency,
                    self._cam_vertices, self._planes, self._tris):
            obj.release()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()

    def canvas_for(self, camera: Camera) -> Canvas:
        """The pinhole canvas of this camera's intrinsics (process-wide LRU cache)."""
        canvas = canvas_for(camera.intrinsics, self.canvas_scale)
        if len(self._ray_maps) > 8 and id(canvas) not in self._ray_maps:
            for _, tex in self._ray_maps.values():
                tex.release()
            self._ray_maps.clear()
        return canvas

    def near_far(self, camera: Camera) -> tuple[float, float]:
        """Near/far planes (m) bracketing the mesh's bounding box in this camera."""
        z = camera.pose.transform(self._bbox_corners)[:, 2]
        far = float(z.max()) * 1.01 + 1e-3
        if far <= 0:
            return 0.01, 1.0  # everything behind the camera
        near = max(float(z.min()) * 0.99, far * 1e-5)
        return near, far

    # --- rendering ------------------------------------------------------------------------

    def render_canvas(self, camera: Camera, *, read: bool = True):
        """Raster pass into the camera's undistorted canvas (H', W').

        Returns (labels, depth, canvas, near, far); labels/depth are None unless ``read``
        (they stay on the GPU for the resolve pass).
        """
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
        labels, depth = self._read_canvas(size) if read else (None, None)
        return labels, depth, canvas, near, far

    def _read_canvas(self, size: tuple[int, int], with_depth: bool = True):
        """(labels, depth) of the canvas of ``size`` (W, H) last drawn, read back (depth
        None without ``with_depth``)."""
        w, h = size
        labels = read_attachment(self._fbo, 0, (h, w), np.uint32)
        depth = read_attachment(self._fbo, 1, (h, w), np.float32) if with_depth else None
        return labels, depth

    def _canvas_buffers(self, size: tuple[int, int], near: float, far: float, *,
                        with_depth: bool, count: bool) -> CameraBuffers:
        """``render``'s buffers of an undistorted photo (its canvas is the photo) with no
        mask and no occluders, read straight from the canvas: the labels and depth the
        resolve pass would copy, and the counts by np.bincount of the labels, the same
        numbers as its atomic counters. On llvmpipe, for a 6 MP photo (Sceaux), this takes
        0.047 s against the pass's 0.124 s, because the counters run on the CPU there. A
        GPU keeps the pass."""
        labels, depth = self._read_canvas(size, with_depth)
        counts = label_counts(labels, self.n_faces) if count else None
        return CameraBuffers(labels, depth, near, far, counts)

    def _camera_faces(self, camera: Camera) -> None:
        """Every face in ``camera``'s frame, for the resolve pass's ray tests: its vertices
        (float32, from float64) go up, and ``shaders/camera_faces.comp`` writes each face's
        corner and edges (binding 0, three vec4) and plane (binding 4). The resolve pass
        then reads three vec4 per candidate instead of three indices and nine coordinates
        behind them, and one vec4 for the depth (together a third of the pass at 12 MP
        on llvmpipe)."""
        self._cam_vertices.write(camera.pose.transform(self.vertices).astype(np.float32))
        self._cam_vertices.bind_to_storage_buffer(0)
        self._ibo.bind_to_storage_buffer(1)
        self._planes.bind_to_storage_buffer(4)
        self._tris.bind_to_storage_buffer(5)
        prog = self.gl.compute("camera_faces.comp")
        prog["n_faces"].value = len(self.faces)
        prog.run(group_x=(len(self.faces) + 63) // 64)
        self.gl.ctx.memory_barrier()
        self._tris.bind_to_storage_buffer(0)

    def render(self, camera: Camera, *, with_depth: bool = True, with_labels: bool = True,
               count: bool = False, mask: np.ndarray | None = None) -> CameraBuffers:
        """Buffers of the distorted photo (see the module docstring); ``count`` also
        returns the per-triangle pixel counts. ``mask``: (H, W) bool, True = use the pixel
        (``gltex.io.masks``); masked pixels get label 0, depth 0 and are not counted."""
        _, _, canvas, near, far = self.render_canvas(camera, read=False)
        ctx = self.gl.ctx
        identity = canvas.is_identity
        if (identity and with_labels and mask is None and not self.has_occluders
                and self._read_canvas_directly):
            return self._canvas_buffers(camera.intrinsics.size, near, far,
                                        with_depth=with_depth, count=count)
        prog, vao = self._resolve_program(identity=identity, depth=with_depth, counts=count,
                                          mask=mask is not None)
        W, H = camera.intrinsics.size
        fbo = self._photo_framebuffer((W, H))
        fbo.use()
        fbo.viewport = (0, 0, W, H)
        ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)
        canvas_labels, canvas_depth = self._attachments[0], self._attachments[1]
        canvas_labels.use(0)
        canvas_depth.use(1)
        prog["canvas_labels"].value = 0
        if identity:
            prog["canvas_depth"].value = 1
        if not identity:
            self._ray_map(canvas).use(2)
            prog["ray_map"].value = 2
            ci = canvas.intrinsics
            prog["canvas_k"].value = (ci.fx, ci.fy, ci.cx, ci.cy)
        if mask is not None:
            self._mask_texture(mask, (W, H)).use(3)
            prog["photo_mask"].value = 3
        if self.has_occluders:
            prog["n_target"].value = self.n_faces
        if not identity:  # the faces in this camera's frame, for the ray tests
            self._camera_faces(camera)
        self._counts.clear()
        self._counts.bind_to_storage_buffer(2)
        self._adjacency.bind_to_storage_buffer(3)
        vao.render(moderngl.TRIANGLES, vertices=3)
        counts = labels = depth = None
        if count:
            ctx.memory_barrier()
            counts = np.frombuffer(self._counts.read(), np.uint32)[1:self.n_faces + 1]
            counts = counts.astype(np.int64)
        if with_labels:
            labels = read_attachment(fbo, 0, (H, W), np.uint32)
        if with_depth:
            depth = read_attachment(fbo, 1, (H, W), np.float32)
        return CameraBuffers(labels, depth, near, far, counts)


def label_counts(labels: np.ndarray, n_faces: int) -> np.ndarray:
    """(n_faces,) int64 pixels of each triangle in a label image (label = face + 1, 0 =
    nothing), as the resolve pass's counters give them."""
    return np.bincount(labels.ravel(), minlength=n_faces + 1)[1:n_faces + 1].astype(
        np.int64, copy=False)


def edge_neighbours(faces: np.ndarray) -> np.ndarray:
    """(m, 3) int64: for each triangle, the triangle across each of its edges (by vertex
    index), -1 at open edges; an edge shared by more than two faces keeps one of them."""
    m = len(faces)
    f = np.asarray(faces, dtype=np.int64)
    edges = np.sort(np.stack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]], axis=1), axis=2)
    key = edges[..., 0] * (int(f.max()) + 1) + edges[..., 1]  # (m, 3)
    flat = key.ravel()
    order = np.argsort(flat, kind="stable")
    sk = flat[order]
    out = np.full(3 * m, -1, np.int64)
    same_next = np.nonzero(sk[1:] == sk[:-1])[0]
    a, b = order[same_next], order[same_next + 1]
    out[a] = b // 3
    out[b] = a // 3
    return out.reshape(m, 3)
