"""Drive the texture-space resampling shader (``shaders/resample.*``) over texture pages.

Input is a *layout*: for every textured triangle, its page, the texel coordinates of its
corners in that page and the (global) photo indices that are its candidates. Triangles
are drawn in batches whose candidate photos are all resident in ``PhotoLayers`` at
once; the photos' layer numbers go to the shader as a per-triangle list of bytes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import moderngl
import numpy as np

from gltex.arrays import order_by
from gltex.camera import Camera, gl_matrix_bytes
from gltex.gl.context import GLContext, read_attachment
from gltex.progress import ProgressFn, silent
from gltex.texturing.layers import PhotoLayers, lru_after
from gltex.zbuffer.buffers import release_target

MAX_SAMPLES = 8  # photos combined per texel at most


@dataclass(frozen=True)
class ResampleOptions:
    """Shader settings (see shaders/resample.frag).

    max_angle_deg: viewing angle beyond which a photo is not used (degrees);
    depth_rel_bias, depth_abs_bias: shadow-map test tolerance (relative, metres);
    border_px: weight ramp at the image border (pixels); robust: reject samples further
    than inlier_tol (RGB in 0..1) from the weighted medoid; best_only: no blending,
    each texel takes its highest-weight (inlier) sample.
    """

    max_angle_deg: float = 80.0
    depth_rel_bias: float = 0.01
    depth_abs_bias: float = 0.02
    border_px: float = 40.0
    robust: bool = True
    inlier_tol: float = 0.16
    best_only: bool = False
    depth_test: bool = True


@dataclass
class PageLayout:
    """Triangles to draw into texture pages.

    page_sizes  [(width, height)] texels per page.
    face        (k,) int64 mesh face index of each drawn triangle.
    page        (k,) int32 page of each drawn triangle.
    texel       (k, 3, 2) float64 texel coordinates of its corners in its page (x right,
                y down; texel i covers [i, i + 1)).
    candidates  list of k tuples of global photo indices (at most MAX_SAMPLES each).
    primary     (k,) int64 the triangle's own photo (atlas mode: its texels come from it
                wherever it sees them), -1 = none (façade mode).
    """

    page_sizes: list[tuple[int, int]]
    face: np.ndarray
    page: np.ndarray
    texel: np.ndarray
    candidates: list[tuple[int, ...]]
    primary: np.ndarray | None = None
    group: np.ndarray | None = None  # (k,) triangles of one group (façade) share photos

    def take(self, rows: np.ndarray) -> "PageLayout":
        """The triangles ``rows`` (indices) only, on the same pages."""
        rows = np.asarray(rows, np.int64)
        return PageLayout(self.page_sizes, self.face[rows], self.page[rows], self.texel[rows],
                          [self.candidates[r] for r in rows.tolist()],
                          None if self.primary is None else self.primary[rows],
                          None if self.group is None else self.group[rows])


@dataclass
class PageResult:
    """color (H, W, 4) uint8 RGBA (alpha 255 where some photo saw the texel);
    info (H, W, 4) uint8: samples found, inliers kept, 255 inside a triangle, 255 when
    the texel came from the triangle's own photo or from blending (128: from another)."""

    color: np.ndarray
    info: np.ndarray


def _is_panoramic(camera) -> bool:
    from gltex.panoramic import PanoramicCamera

    return isinstance(camera, PanoramicCamera)


def _set_camera_uniforms(prog, cameras: Sequence[Camera], layer_of: dict[int, int],
                         capacity: int, origin: np.ndarray, gains: np.ndarray) -> None:
    """Per-layer camera uniforms; a panoramic camera (gltex.panoramic) fills its layer's
    ``pano`` struct (shaders/panoramic.glsl) and ``size.w = 1``, its ``intr.x`` the line's
    focal length (the resolution weight's f / z)."""
    view = np.zeros((capacity, 4, 4))
    intr = np.zeros((capacity, 4))
    dist_a = np.zeros((capacity, 4))
    dist_b = np.zeros((capacity, 4))
    size = np.zeros((capacity, 4))
    center = np.zeros((capacity, 3))
    gain = np.ones((capacity, 3))
    for photo, layer in layer_of.items():
        cam = cameras[photo]
        k = cam.intrinsics
        if _is_panoramic(cam):
            from gltex.zbuffer.panoramic import set_panoramic_uniforms

            set_panoramic_uniforms(prog, f"pano[{layer}]", cam, origin)
            intr[layer] = (k.f, k.f, 0.0, 0.0)
            size[layer] = (k.n_columns, k.n_rows, 0.0, 1.0)
            center[layer] = cam.center - origin
            gain[layer] = gains[photo]
            continue
        view[layer] = cam.pose.relative_to(origin).matrix
        intr[layer] = (k.fx, k.fy, k.cx, k.cy)
        dist_a[layer] = k.dist[:4]
        dist_b[layer] = k.dist[4:8]
        size[layer] = (k.width, k.height, _r2_max(k), 0.0)
        center[layer] = cam.center - origin
        gain[layer] = gains[photo]
    prog["view"].write(b"".join(gl_matrix_bytes(m) for m in view))
    for name, arr in (("intr", intr), ("dist_a", dist_a), ("dist_b", dist_b), ("size", size),
                      ("center", center), ("gain", gain)):
        prog[name].write(arr.astype("f4").tobytes())


def _r2_max(k) -> float:
    """Largest squared undistorted radius of the photo (corners) with 20 % slack, the range
    where the distortion polynomial is trusted (beyond it it can fold back into the image)."""
    corners = np.array([[0, 0], [k.width - 1, 0], [0, k.height - 1], [k.width - 1, k.height - 1]],
                       dtype=np.float64)
    xy = k.undistort(k.normalized_from_pixels(corners))
    return float((xy ** 2).sum(1).max() * 1.44)


def _program(gl: GLContext, layers: PhotoLayers, ref_res: float, options: ResampleOptions):
    """The resampling program for ``layers`` with the settings of ``options`` (the
    PANORAMIC variant when some camera of the layers is a panoramic line camera)."""
    defines = {"MAX_LAYERS": layers.capacity, "MAX_SAMPLES": MAX_SAMPLES}
    if any(_is_panoramic(c) for c in layers.cameras):
        defines["PANORAMIC"] = 1
    prog = gl.program("resample.vert", "resample.frag", defines=defines)
    prog["photos"].value = 0
    prog["depths"].value = 1
    prog["inv_array_size"].value = (1.0 / layers.width, 1.0 / layers.height)
    prog["ref_res"].value = float(ref_res)
    prog["cos_max_angle"].value = float(np.cos(np.radians(options.max_angle_deg)))
    # without the depth test (benchmark baseline only) any depth passes
    prog["depth_rel_bias"].value = options.depth_rel_bias if options.depth_test else 1e30
    prog["depth_abs_bias"].value = options.depth_abs_bias if options.depth_test else 1e30
    prog["border_px"].value = options.border_px
    prog["inlier_tol"].value = options.inlier_tol
    prog["robust"].value = int(options.robust)
    prog["best_only"].value = int(options.best_only)
    return prog


def resample_pages(gl: GLContext, layout: PageLayout, vertices: np.ndarray,
                   faces: np.ndarray, normals: np.ndarray, cameras: Sequence[Camera],
                   layers: PhotoLayers, *, origin: np.ndarray, gains: np.ndarray,
                   ref_res: float, options: ResampleOptions = ResampleOptions(),
                   progress: ProgressFn = silent,
                   regions: list[list[tuple[int, int, int, int]]] | None = None
                   ) -> list[PageResult] | list[list[PageResult]]:
    """Render every page of ``layout``; returns one PageResult per page, or with
    ``regions`` (per page, (x0, y0, x1, y1) texel windows, exclusive ends) one list per
    page of PageResults of just those windows (only they are read back)."""
    ctx = gl.ctx
    capacity = layers.capacity
    prog = _program(gl, layers, ref_res, options)
    tri_rel = (vertices[faces[layout.face]] - origin).astype(np.float32)  # (k, 3, 3)
    nrm = np.repeat(normals[layout.face][:, None, :], 3, axis=1).astype(np.float32)
    results = []
    plan = _plan_batches([_cut_batches(np.flatnonzero(layout.page == k), layout.candidates,
                                       capacity, layout.group)
                          for k in range(len(layout.page_sizes))], layers)
    for page_index, (pw, ph) in enumerate(layout.page_sizes):
        fbo, attachments = _page_target(ctx, pw, ph)
        prog["page_size"].value = (float(pw), float(ph))
        for batch, needed in plan[page_index]:
            layer_of = layers.ensure(needed)
            # making photos resident may render depth buffers: take the page back
            fbo.use()
            fbo.viewport = (0, 0, pw, ph)
            ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)
            _set_camera_uniforms(prog, cameras, layer_of, capacity, origin, gains)
            packed_of = {}
            for i in batch:
                cand = layout.candidates[i]
                if cand not in packed_of:
                    packed_of[cand] = _pack_layers([layer_of[p] for p in cand])
            packed = np.array([packed_of[layout.candidates[i]] for i in batch], dtype=np.uint32)
            data = np.zeros((len(batch), 3), dtype=[("texel", "f4", 2), ("pos", "f4", 3),
                                                    ("normal", "f4", 3), ("layers", "u4", 2),
                                                    ("primary", "u4")])
            data["texel"] = layout.texel[batch]
            data["pos"] = tri_rel[batch]
            data["normal"] = nrm[batch]
            data["layers"] = packed[:, None, :]
            primary = np.full(len(batch), 255, np.uint32)
            if layout.primary is not None:
                own = layout.primary[batch]
                primary = np.array([layer_of.get(int(p), 255) if p >= 0 else 255 for p in own],
                                   np.uint32)
            data["primary"] = primary[:, None]
            vbo = ctx.buffer(data.tobytes())
            vao = ctx.vertex_array(prog, [(vbo, "2f 3f 3f 2u u", "in_texel", "in_pos",
                                           "in_normal", "in_layers", "in_primary")])
            layers.photos.use(0)
            layers.depths.use(1)
            vao.render(moderngl.TRIANGLES)
            vao.release()
            vbo.release()
        if regions is None:
            results.append(_read(fbo, (0, 0, pw, ph)))
        else:
            results.append([_read(fbo, r) for r in regions[page_index]])
        release_target(gl, fbo, attachments)
        progress("resample pages", page_index + 1, len(layout.page_sizes))
    return results


@dataclass
class TexelRects:
    """A surface given directly in a page's texel space (an orthophoto's DSM: texel = cell)
    as axis-aligned rectangles on each of which the surface point is an affine function
    of the texel coordinates (x right, y down; texel i covers [i, i + 1)).

    rect    (k, 4) int64 x0, y0, x1, y1: the texels x0 <= x < x1, y0 <= y < y1.
    pos     (k, 3) world minus origin (metres) of the point at the rectangle's centre.
    dpdx, dpdy  (k, 3) (or broadcastable) metres per texel along x and y.
    normal  (k, 3) unit normal facing the viewer, one per rectangle.
    group   (k,) int64 index into the candidate lists of ``resample_texels``.
    """

    rect: np.ndarray
    pos: np.ndarray
    dpdx: np.ndarray
    dpdy: np.ndarray
    normal: np.ndarray
    group: np.ndarray

    def take(self, rows: np.ndarray) -> "TexelRects":
        """The rectangles ``rows`` (indices or mask) only."""
        def pick(a):
            return a[rows] if np.ndim(a) == 2 else a
        return TexelRects(self.rect[rows], self.pos[rows], pick(self.dpdx), pick(self.dpdy),
                          self.normal[rows], self.group[rows])


_QUAD = np.array([0, 1, 2, 1, 3, 2])  # two triangles of corners (x0 y0, x1 y0, x0 y1, x1 y1)


def _rect_vertices(rects: TexelRects, rows: np.ndarray, packed: np.ndarray,
                   primary: np.ndarray, single: bool) -> np.ndarray:
    """Vertex records of rectangles ``rows``: one point per rectangle (``single``: one
    texel each, drawn at its centre) or the six corners of its two triangles."""
    r = rects.rect[rows].astype(np.float64)
    pos = np.asarray(rects.pos, np.float64)[rows]
    if single:
        xy = 0.5 * (r[:, :2] + r[:, 2:])[:, None]
        p = pos[:, None]
    else:
        dpdx = np.broadcast_to(np.asarray(rects.dpdx, np.float64), (len(rects.rect), 3))[rows]
        dpdy = np.broadcast_to(np.asarray(rects.dpdy, np.float64), (len(rects.rect), 3))[rows]
        xy = np.stack([r[:, [0, 1]], r[:, [2, 1]], r[:, [0, 3]], r[:, [2, 3]]], 1)[:, _QUAD]
        centre = 0.5 * (r[:, :2] + r[:, 2:])
        d = xy - centre[:, None]
        p = pos[:, None] + d[..., :1] * dpdx[:, None] + d[..., 1:] * dpdy[:, None]
    n = xy.shape[1]
    data = np.empty((len(rows), n), dtype=[("texel", "f4", 2), ("pos", "f4", 3),
                                           ("normal", "f4", 3), ("layers", "u4", 2),
                                           ("primary", "u4")])
    data["texel"] = xy
    data["pos"] = p
    data["normal"] = np.asarray(rects.normal)[rows][:, None]
    data["layers"] = packed[:, None]
    data["primary"] = primary[:, None]
    return data


def resample_texels(gl: GLContext, page_size: tuple[int, int], rects: TexelRects,
                    group_candidates: Sequence[tuple[int, ...]], cameras: Sequence[Camera],
                    layers: PhotoLayers, *, origin: np.ndarray, gains: np.ndarray,
                    ref_res: float, options: ResampleOptions = ResampleOptions(),
                    group_primary: Sequence[int] | None = None, chunk: int = 1 << 20
                    ) -> PageResult:
    """Resample a surface given in texel space (``rects``, see TexelRects) into one page
    through the same shader and settings as ``resample_pages``.

    Each rectangle is drawn as two triangles whose corners carry its affine surface point
    (exact at every texel centre: rasterisation interpolates linearly, as the point is),
    or, for a single texel, as one GL point of size 1 at its centre carrying the point
    itself; no texel centre lies on a rectangle's edge, so every texel is drawn once.
    A rectangle's candidate photos are ``group_candidates[group]`` (global photo indices,
    at most MAX_SAMPLES) and its anchor photo ``group_primary[group]`` (one of them, or -1
    / None: none), as a triangle's ``PageLayout.primary``. Returns the page
    (``page_size`` = (width, height)) as ``resample_pages`` does: texels not drawn are 0
    in both images.
    """
    ctx = gl.ctx
    pw, ph = (int(v) for v in page_size)
    prog = _program(gl, layers, ref_res, options)
    prog["page_size"].value = (float(pw), float(ph))
    fbo, attachments = _page_target(ctx, pw, ph)
    group = np.asarray(rects.group, np.int64)
    width, height = rects.rect[:, 2] - rects.rect[:, 0], rects.rect[:, 3] - rects.rect[:, 1]
    single = (width == 1) & (height == 1)
    order = order_by(group, single)
    bounds = np.searchsorted(group[order], np.arange(len(group_candidates) + 1))
    used = np.flatnonzero(bounds[1:] > bounds[:-1])
    candidates = list(group_candidates)
    for batch, needed in _plan_batches([_cut_batches(used, candidates, layers.capacity)],
                                       layers)[0]:
        layer_of = layers.ensure(needed)
        rows = np.concatenate([order[bounds[g]:bounds[g + 1]] for g in batch])
        packed = np.array([_pack_layers([layer_of[p] for p in group_candidates[g]])
                           for g in batch], np.uint32)
        primary = np.array([255 if group_primary is None or group_primary[g] < 0
                            else layer_of.get(int(group_primary[g]), 255) for g in batch],
                           np.uint32)
        repeat = bounds[batch + 1] - bounds[batch]
        packed = np.repeat(packed, repeat, axis=0)
        primary = np.repeat(primary, repeat)
        fbo.use()
        fbo.viewport = (0, 0, pw, ph)
        ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND
                    | moderngl.PROGRAM_POINT_SIZE)
        ctx.point_size = 1.0
        _set_camera_uniforms(prog, cameras, layer_of, layers.capacity, origin, gains)
        layers.photos.use(0)
        layers.depths.use(1)
        for is_single, mode in ((False, moderngl.TRIANGLES), (True, moderngl.POINTS)):
            sel = np.flatnonzero(single[rows] == is_single)
            for c0 in range(0, len(sel), chunk):
                part = sel[c0:c0 + chunk]
                data = _rect_vertices(rects, rows[part], packed[part], primary[part], is_single)
                vbo = ctx.buffer(data.tobytes())
                vao = ctx.vertex_array(prog, [(vbo, "2f 3f 3f 2u u", "in_texel", "in_pos",
                                               "in_normal", "in_layers", "in_primary")])
                vao.render(mode)
                vao.release()
                vbo.release()
    result = _read(fbo, (0, 0, pw, ph))
    release_target(gl, fbo, attachments)
    return result


def _page_target(ctx, pw: int, ph: int):
    """(framebuffer, (color, info)): a cleared, bound RGBA8 colour and info target of
    ``pw`` x ``ph`` texels, what a resampling pass draws a page into."""
    color = ctx.texture((pw, ph), 4, dtype="f1")
    info = ctx.texture((pw, ph), 4, dtype="f1")
    fbo = ctx.framebuffer(color_attachments=[color, info])
    fbo.use()
    fbo.viewport = (0, 0, pw, ph)
    fbo.clear(0.0, 0.0, 0.0, 0.0)
    return fbo, (color, info)


def _read(fbo, window: tuple[int, int, int, int]) -> PageResult:
    """The colour and info texels of ``window`` (x0, y0, x1, y1) of a page framebuffer
    (framebuffer row r = texel row r)."""
    x0, y0, x1, y1 = window
    w, h = x1 - x0, y1 - y0
    out = []
    for attachment in (0, 1):
        out.append(read_attachment(fbo, attachment, (h, w, 4), np.uint8, (x0, y0, w, h)))
    return PageResult(*out)


def _pack_layers(layers: list[int]) -> tuple[int, int]:
    """Up to 8 layer numbers as bytes of two uints (255 = end of list), as the shader
    reads them."""
    b = list(layers[:MAX_SAMPLES]) + [255] * (8 - min(len(layers), MAX_SAMPLES))
    return (b[0] | b[1] << 8 | b[2] << 16 | b[3] << 24, b[4] | b[5] << 8 | b[6] << 16 | b[7] << 24)


Batch = tuple[np.ndarray, list[int]]  # (triangle or group indices, the photos they need)


def _cut_batches(tris: np.ndarray, candidates: list[tuple[int, ...]], capacity: int,
                 group: np.ndarray | None = None) -> list[Batch]:
    """``tris`` (indices into ``candidates``) cut into batches whose photos fit
    ``capacity`` layers: visited by group (façade: its photos fit the layers together),
    then by candidate set; a batch ends where the next set would overflow."""
    if tris.size == 0:
        return []
    if group is None:
        order = sorted(tris.tolist(), key=lambda i: candidates[i])
    else:
        order = sorted(tris.tolist(), key=lambda i: (int(group[i]), candidates[i]))
    batches: list[Batch] = []
    batch: list[int] = []
    needed: set[int] = set()
    for i in order:
        cand = set(candidates[i])
        if not cand:
            continue
        if needed | cand != needed and len(needed | cand) > capacity:
            batches.append((np.array(batch), sorted(needed)))
            batch, needed = [], set()
        batch.append(i)
        needed |= cand
    if batch:
        batches.append((np.array(batch), sorted(needed)))
    return batches


def _plan_batches(pages: list[list[Batch]], layers: PhotoLayers) -> list[list[Batch]]:
    """Each page's batches in drawing order, and ``layers`` told that order (``expect``).

    Pages are drawn in turn (one page target at a time); within a page the next batch is
    the one needing the fewest photos that are not resident at that point (ties: the
    earlier), residency predicted by ``lru_after`` from what is resident now. A photo
    shared by façades far apart in the cut order is then uploaded once, not once per
    façade. The order changes no texel: each triangle is drawn once, with its own
    candidates in their own order.
    """
    resident = list(layers.resident())
    planned = []
    for batches in pages:
        left, ordered = list(batches), []
        while left:
            held = set(resident)
            k = min(range(len(left)), key=lambda j: sum(p not in held for p in left[j][1]))
            batch = left.pop(k)
            ordered.append(batch)
            resident = lru_after(resident, batch[1], layers.capacity)
        planned.append(ordered)
    layers.expect([needed for ordered in planned for _, needed in ordered])
    return planned


def lens_range_r2(intrinsics) -> float:
    """The squared undistorted radius beyond which the shader ignores a photo (its
    ``size.z``: the image corners' with 20 % slack, where the distortion polynomial is
    trusted); normalised units."""
    return _r2_max(intrinsics)
