"""Off-model occluders detected per photo (issue 16): what a photo shows in front of the mesh.

A tree, a car or a person standing in front of a wall is not in the mesh. Seen from
several photos it lands on different surface points (it is at another depth), while the
wall itself looks the same in all of them. So, for every photo (the *target*):

1. its neighbours are the ``neighbours`` photos that see most of the same surface (sample
   points on the mesh, visible in both by the depth buffers);
2. every neighbour is warped into the target through the mesh on the GPU
   (``shaders/occluders_warp.frag``: the resampling shader's projection with lens
   distortion and its depth test), on a reduced grid of the target (long side at most
   ``grid`` pixels; the photos are area-averaged onto it, so JPEG noise and sub-pixel pose
   error fade);
3. colours are compared as log RGB after a per-pair gain and offset (each neighbour's
   colours mapped onto the target's by matched quantiles, then the median log ratio over
   the pixels both see: exposure, white balance and veiling glare cancel), the target's
   pixel against the warped neighbour at the best of the 3 x 3 positions around (small
   pose error); the brightness part of a difference weighs 0.7, its colour part fully
   (specular slate and glass change brightness with the view, a tree or a car its
   colour);
4. a target pixel is occluded when it disagrees with the best-supported group of
   neighbours that agree with each other there (at least two: the surface the others see
   consistently) and that group is at least as large as the target's own (the target
   and the neighbours agreeing with it), so a wall point that most neighbours see behind
   the occluder stays the target's; where fewer than two neighbours agree nothing is known
   and the pixel is kept. A 5 x 5 median takes texture speckles out;
5. the detected regions grow over the pixels of their own colour that some neighbour
   contests (sees another colour at), up to the target's colour edges: a flat-painted
   car agrees with the neighbours that see it over the same wall points, so step 4 finds
   only its edges and details; and small regions that detected pixels enclose are filled
   (an occluder's inside that the neighbours saw the occluder at too);
6. the detections are placed in 3-D (``gltex.zbuffer.occluder_points``: on each detected
   pixel's ray, the depth in front of the surface where at least 3 neighbours show its
   colour) and every photo marks the pixels where those points stand in front of its
   surface and it shows their colour, then grows them as in 5: a car that a photo sees
   at its edge, or whose body only agrees, is found from the details other photos
   detected. A first-pass region that the points mark on under 10 % of its pixels is
   dropped (a ghost: a wall point the neighbours see behind an occluder). Off by default
   (``DetectionSettings.points3d``): on the small hard sample car recall 0.53 -> 0.74,
   tree recall 0.92 -> 0.985, precision 0.96 -> 0.94, but on the real Sceaux photos it
   marks 10-11 % of a held-out photo's silhouette (0-2 % without) and lowers the
   leave-one-out PSNR (tools/bench_texture.py).

The result is a soft occlusion per photo, float32 in [0, 1] on the reduced grid
(``OcclusionMask``; ``full()`` bilinearly up to photo size). Consumers use
``keep_mask`` (hard: occlusion >= 0.5 ignored, as a user mask, grown by ``grow`` reduced
pixels) and ``weight`` (soft: 1 - occlusion, multiplied into the blending weight).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import moderngl
import numpy as np

from gltex.camera import Camera, Intrinsics, gl_matrix_bytes
from gltex.gl.context import GLContext
from gltex.zbuffer.occluder_points import median_log, occluder_points, splat_points

HARD_THRESHOLD = 0.5   # occlusion at or above which a pixel is ignored (hard mask)
MEDIAN = 5             # median filter (reduced pixels) over the score: texture speckles out


@dataclass(frozen=True)
class DetectionSettings:
    """neighbours: photos warped into each target; grid: long side of the reduced grid
    (pixels); tol: log-RGB difference (max over channels) above which two views of a
    point disagree (the soft score ramps over [tol / 2, tol * 3 / 2]); max_angle_deg:
    viewing angle beyond which a neighbour is not used; grow: reduced pixels the hard
    mask is grown by (the occluder's blurred rim); lum_weight: weight of the brightness
    part of a log-RGB difference (the chroma part counts fully; ``occlusion_score``);
    affine_gain: neighbours matched to the target by a gain and an offset per channel
    before the log gain (haze, glare); grow_regions: detected regions grown over the
    contested pixels of their colour (``_grow_regions``: a flat-painted car); points3d:
    the detections placed in 3-D and marked in every photo (``splatted`` in
    ``detect_occluders``, ``gltex.zbuffer.occluder_points``): points_min_agree neighbours
    must show a detected pixel's colour at its depth, points_colour: a photo marks a point
    only where it shows the point's colour, points_confirm: a first-pass region the points
    mark on less than this share of its pixels is dropped (a ghost); points_radius > 0:
    instead, first-pass pixels farther than this (reduced pixels) from a mark are dropped;
    points_grow: reduced pixels each mark is grown by (0: precision up, recall down)."""

    neighbours: int = 5
    grid: int = 320
    tol: float = 0.3
    max_angle_deg: float = 75.0
    grow: int = 1
    depth_rel_bias: float = 0.02
    depth_abs_bias: float = 0.05
    second_pass: bool = False
    lum_weight: float = 0.7
    affine_gain: bool = True
    grow_regions: bool = True
    points3d: bool = False
    points_min_agree: int = 3
    points_colour: bool = True
    points_radius: int = 0
    points_grow: int = 1
    points_confirm: float = 0.1


@dataclass(frozen=True, eq=False)
class OcclusionMask:
    """One photo's detected occlusion: ``small`` (h', w') float32 in [0, 1] on the
    reduced grid of factor ``factor`` (reduced pixel (r, c) covers full pixels
    [r f, r f + f) x [c f, c f + f)); ``size`` = the photo's (width, height)."""

    small: np.ndarray
    factor: int
    size: tuple[int, int]

    def full(self) -> np.ndarray:
        """(H, W) float32 occlusion at photo resolution (bilinear between reduced pixel
        centres, edges replicated)."""
        return self._upsample(self.small.astype(np.float32))

    def _upsample(self, small: np.ndarray) -> np.ndarray:
        """``small`` (h', w') to (H, W): cv2.resize's bilinear upscaling by the integer
        factor samples full pixel x at reduced (x + 0.5) / f - 0.5, edges replicated, as
        the reduced camera defines; the rows and columns beyond h' f, w' f replicate."""
        W, H = self.size
        h, w = small.shape
        f = self.factor
        up = cv2.resize(small, (w * f, h * f), interpolation=cv2.INTER_LINEAR)
        if up.shape != (H, W):
            up = cv2.copyMakeBorder(up, 0, H - h * f, 0, W - w * f, cv2.BORDER_REPLICATE)
        return up

    def keep_mask(self, grow: int = 1) -> np.ndarray:
        """(H, W) bool, True = use the pixel: the hard cut (occlusion >= 0.5 ignored),
        grown by ``grow`` reduced pixels."""
        small = self.small.astype(np.float32)
        if grow > 0:
            small = cv2.dilate(small, np.ones((2 * grow + 1, 2 * grow + 1), np.uint8))
        return self._upsample(small) < HARD_THRESHOLD

    def alpha(self) -> np.ndarray:
        """(H, W) uint8 blending weight 255 * (1 - occlusion), as a photo layer's alpha."""
        small = np.clip(np.rint(255 * (1 - self.small)), 0, 255).astype(np.uint8)
        return self._upsample(small)

    def weight(self) -> np.ndarray:
        """(H, W) float32 blending weight in [0, 1]: 1 - occlusion."""
        return 1.0 - np.clip(self.full(), 0.0, 1.0)

    @property
    def fraction(self) -> float:
        """Fraction of the reduced grid at or above the hard threshold."""
        return float((self.small >= HARD_THRESHOLD).mean()) if self.small.size else 0.0

    def save_png(self, path: str | Path) -> Path:
        """The reduced occlusion as an 8-bit grey PNG (255 = occluded), atomically."""
        from gltex.export.atomic import atomic_write_bytes, encode_png

        path = Path(path)
        grey = np.clip(np.rint(self.small * 255), 0, 255).astype(np.uint8)
        rgba = np.dstack([grey, grey, grey, np.full_like(grey, 255)])
        atomic_write_bytes(path, encode_png(rgba))
        return path


def reduction_factor(width: int, height: int, grid: int) -> int:
    """Integer factor that brings the photo's long side to at most ``grid`` pixels."""
    return max(1, -(-max(width, height) // max(int(grid), 1)))


def reduced_camera(cam: Camera, f: int) -> Camera:
    """The camera of the reduced grid: pixel (r, c) is the centre of the full-resolution
    block [r f, r f + f) x [c f, c f + f), i.e. full pixel ((c + 0.5) f - 0.5, ...); the
    same lens (normalised coordinates and distortion unchanged)."""
    k = cam.intrinsics
    small = Intrinsics(k.width // f, k.height // f, k.fx / f, k.fy / f,
                       (k.cx + 0.5) / f - 0.5, (k.cy + 0.5) / f - 0.5, k.dist)
    return Camera(small, cam.pose, cam.name)


def _reduce(photo: np.ndarray, labels: np.ndarray, depth: np.ndarray,
            face_normals: np.ndarray, keep, f: int):
    """(reduced RGB float32 [0, 1] (block means), reduced depth (0 = nothing, masked, or
    next to either), reduced normals) from the full photo and its mask and the reduced
    camera's label / depth buffers."""
    h, w = depth.shape
    crop = np.ascontiguousarray(photo[:h * f, :w * f])
    small = cv2.resize(crop, (w, h), interpolation=cv2.INTER_AREA).astype(np.float32) / 255
    hit = (depth > 0).astype(np.uint8)
    if keep is not None:  # a reduced pixel is used when its whole block is
        kept = cv2.resize(np.ascontiguousarray(keep[:h * f, :w * f], np.uint8) * 255, (w, h),
                          interpolation=cv2.INTER_AREA) == 255
        hit &= kept.astype(np.uint8)
    hit = cv2.erode(hit, np.ones((3, 3), np.uint8), borderType=cv2.BORDER_REPLICATE)
    ds = np.where(hit > 0, depth, 0.0).astype(np.float32)   # edges: mixed blocks left out
    face = labels.astype(np.int64) - 1
    nrm = np.where((face >= 0)[..., None], face_normals[np.maximum(face, 0)], 0.0)
    return small, ds, nrm.astype(np.float32)


def choose_neighbours(cameras: Sequence[Camera], depths: Sequence[np.ndarray],
                      factors: Sequence[int], points: np.ndarray, normals: np.ndarray,
                      k: int, max_angle_deg: float = 75.0, min_share: float = 0.05
                      ) -> list[np.ndarray]:
    """The ``k`` photos seeing most of each photo's surface: sample ``points`` (n, 3)
    with unit ``normals`` (n, 3) visible in a photo where its reduced depth agrees (2 %)
    and the viewing angle is under ``max_angle_deg``; ranked by shared points, those
    sharing fewer than ``min_share`` of the photo's visible points left out."""
    cos_max = np.cos(np.radians(max_angle_deg))
    vis = np.zeros((len(cameras), len(points)), bool)
    for i, (cam, d, f) in enumerate(zip(cameras, depths, factors)):
        px, z = cam.project(points)
        front = (z > 0) & np.isfinite(px).all(1)
        q = np.where(front[:, None], np.clip((px + 0.5) / f - 0.5, -1e6, 1e6), -1e6)
        ix, iy = np.rint(q[:, 0]).astype(np.int64), np.rint(q[:, 1]).astype(np.int64)
        h, w = d.shape
        ok = front & (ix >= 0) & (iy >= 0) & (ix < w) & (iy < h)
        dd = np.zeros(len(points), np.float32)
        dd[ok] = d[iy[ok], ix[ok]]
        to_cam = cam.center - points
        cos = np.einsum("ij,ij->i", to_cam, normals) / np.maximum(
            np.linalg.norm(to_cam, axis=1), 1e-12)
        vis[i] = ok & (dd > 0) & (np.abs(z - dd) <= 0.02 * z + 0.05) & (cos >= cos_max)
    shared = vis.astype(np.int32) @ vis.T.astype(np.int32)
    out = []
    for i in range(len(cameras)):
        s = shared[i].astype(np.float64)
        s[i] = -1
        order = np.argsort(-s, kind="stable")[:k]
        out.append(order[s[order] >= max(1.0, min_share * shared[i, i])])
    return out


class _Warper:
    """GL resources of the warp pass: reduced photos and depths of every photo as layers
    of two array textures, the target's positions and normals, an RGBA32F target."""

    def __init__(self, gl: GLContext, smalls, depths, settings: DetectionSettings):
        self.gl = gl
        ctx = gl.ctx
        n = len(smalls)
        self.w = max(s.shape[1] for s in smalls)
        self.h = max(s.shape[0] for s in smalls)
        self.photos = ctx.texture_array((self.w, self.h, n), 4, dtype="f1")
        self.photos.filter = (moderngl.LINEAR, moderngl.LINEAR)
        self.photos.repeat_x = self.photos.repeat_y = False
        self.depths = ctx.texture_array((self.w, self.h, n), 1, dtype="f4")
        self.depths.filter = (moderngl.NEAREST, moderngl.NEAREST)
        for k, (s, d) in enumerate(zip(smalls, depths)):
            h, w = d.shape
            rgba = np.empty((h, w, 4), np.uint8)
            rgba[..., :3] = np.clip(np.rint(s * 255), 0, 255)
            rgba[..., 3] = 255
            self.photos.write(rgba.tobytes(), viewport=(0, 0, k, w, h, 1))
            self.depths.write(np.ascontiguousarray(d, np.float32).tobytes(),
                              viewport=(0, 0, k, w, h, 1))
        self.prog = gl.program("fullscreen.vert", "occluders_warp.frag")
        self.vao = ctx.vertex_array(self.prog, [])
        p = self.prog
        p["photos"].value, p["depths"].value = 0, 1
        p["positions"].value, p["normals"].value = 2, 3
        p["inv_array_size"].value = (1.0 / self.w, 1.0 / self.h)
        p["cos_max_angle"].value = float(np.cos(np.radians(settings.max_angle_deg)))
        p["depth_rel_bias"].value = settings.depth_rel_bias
        p["depth_abs_bias"].value = settings.depth_abs_bias
        self._target = None

    def set_depth(self, layer: int, depth: np.ndarray) -> None:
        """Replace the reduced depth of ``layer`` (e.g. with detected occluders at 0)."""
        h, w = depth.shape
        self.depths.write(np.ascontiguousarray(depth, np.float32).tobytes(),
                          viewport=(0, 0, layer, w, h, 1))

    def set_target(self, pos: np.ndarray, nrm: np.ndarray) -> None:
        """Upload the target's (h, w, 4) positions (w = valid) and (h, w, 4) normals."""
        ctx = self.gl.ctx
        self._release_target()
        h, w = pos.shape[:2]
        self._pos = ctx.texture((w, h), 4, np.ascontiguousarray(pos, np.float32).tobytes(),
                                dtype="f4")
        self._nrm = ctx.texture((w, h), 4, np.ascontiguousarray(nrm, np.float32).tobytes(),
                                dtype="f4")
        for t in (self._pos, self._nrm):
            t.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self._out = ctx.texture((w, h), 4, dtype="f4")
        self._fbo = ctx.framebuffer(color_attachments=[self._out])
        self._target = (w, h)

    def warp(self, cam: Camera, layer: int, small_size, factor: int, origin) -> np.ndarray:
        """The neighbour ``cam`` (its reduced images at ``layer``) warped into the target:
        (h, w, 4) float32, rgb + valid."""
        from gltex.texturing.resample import _r2_max

        ctx, p = self.gl.ctx, self.prog
        k = cam.intrinsics
        p["view"].write(gl_matrix_bytes(cam.pose.relative_to(origin).matrix))
        p["intr"].value = (k.fx, k.fy, k.cx, k.cy)
        p["dist_a"].value = tuple(float(x) for x in k.dist[:4])
        p["dist_b"].value = tuple(float(x) for x in k.dist[4:8])
        p["size"].value = (k.width, k.height, _r2_max(k), float(factor))
        p["small_size"].value = (float(small_size[0]), float(small_size[1]))
        p["center"].value = tuple(float(x) for x in cam.center - origin)
        p["layer"].value = int(layer)
        w, h = self._target
        self._fbo.use()
        self._fbo.viewport = (0, 0, w, h)
        ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)
        self.photos.use(0)
        self.depths.use(1)
        self._pos.use(2)
        self._nrm.use(3)
        self.vao.render(moderngl.TRIANGLES, vertices=3)
        return np.frombuffer(self._fbo.read(components=4, dtype="f4"),
                             np.float32).reshape(h, w, 4)

    def _release_target(self):
        if self._target is not None:
            self.gl.release_framebuffer(self._fbo)
            for t in (self._out, self._pos, self._nrm):
                t.release()
            self._target = None

    def release(self):
        self._release_target()
        self.vao.release()
        self.photos.release()
        self.depths.release()


def _smoothstep(e0: float, e1: float, x: np.ndarray) -> np.ndarray:
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _cmax(d: np.ndarray) -> np.ndarray:
    """Max over the first (channel) axis of a (3, ...) array."""
    return np.maximum(np.maximum(d[0], d[1]), d[2])


def _weigh_luminance(logs: np.ndarray, lum_weight: float) -> np.ndarray:
    """Log RGB (3, ...) with its luminance part (the mean over the channels) scaled by
    ``lum_weight``: l' = l - (1 - lum_weight) mean(l); 1 leaves it unchanged."""
    if lum_weight == 1.0:
        return logs
    mean = (logs[0] + logs[1] + logs[2]) * np.float32((1.0 - lum_weight) / 3.0)
    return logs - mean[None]


AFFINE_QUANTILES = np.linspace(0.05, 0.95, 10)


def _affine_match(rgb: np.ndarray, target: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """The neighbour's (h, w, 3) linear-in-the-file colours mapped onto the target's by
    one gain and offset per channel (``g rgb + o``, clipped at 0): least squares over the
    matched quantiles (5 .. 95 %) of the pixels both see, so an additive haze or glare in
    one photo (washed-out shadows) cancels as an exposure gain does; the target and the
    neighbour each sorted, an occluder in a few percent of them moves the fit little."""
    idx = np.flatnonzero(ok)
    if idx.size < 64:
        return rgb
    idx = idx[::max(1, idx.size // 5000)]   # 5000 samples pin 10 quantiles down
    a = rgb.reshape(-1, 3)[idx]
    b = target.reshape(-1, 3)[idx]
    qa = np.quantile(a, AFFINE_QUANTILES, axis=0)   # (10, 3)
    qb = np.quantile(b, AFFINE_QUANTILES, axis=0)
    out = np.empty_like(rgb)
    for c in range(3):
        g, o = np.polyfit(qa[:, c], qb[:, c], 1) if np.ptp(qa[:, c]) > 1e-3 else (1.0, 0.0)
        if not 0.2 <= g <= 5.0:
            g, o = 1.0, 0.0   # degenerate: the log gain below does the work
        out[..., c] = np.maximum(g * rgb[..., c] + o, 0.0)
    return out


def _pair_logs(target: np.ndarray, warped: Sequence[np.ndarray], lum_weight: float,
               affine: bool):
    """The target's reduced photo (h, w, 3) and its warped neighbours ((h, w, 4): rgb +
    valid) as compared: (target log RGB (3, h, w), per neighbour its log RGB (3, h, w)
    matched to the target (``affine``: gain and offset per channel, then the per-pair log
    gain; 1e3 where not valid), per neighbour its valid (h, w) bool (the whole 3 x 3
    window seen)), brightness parts scaled by ``lum_weight``, all 3 x 3 box means."""
    big = np.float32(1e3)
    box = (3, 3)
    tb = cv2.blur(target.astype(np.float32), box)
    lt = np.ascontiguousarray(np.log(np.moveaxis(tb, -1, 0) + np.float32(0.02)))
    logs, valid = [], []
    for wp in warped:
        ok = wp[..., 3] > 0.5
        okf = ok.astype(np.float32)
        num = cv2.blur(np.ascontiguousarray(wp[..., :3]) * okf[..., None], box)
        den = cv2.blur(okf, box)
        ok &= den > 0.99   # the whole window seen: no mixing across occlusion edges
        rgb = num / np.maximum(den, 1e-6)[..., None]
        if affine:
            rgb = _affine_match(rgb, tb, ok)
        lj = np.log(np.moveaxis(rgb, -1, 0) + np.float32(0.02))
        idx = np.flatnonzero(ok)
        if idx.size >= 16:  # per-pair gain: median log ratio where both see the surface
            idx = idx[::max(1, idx.size // 20000)]
            diff = lt.reshape(3, -1)[:, idx] - lj.reshape(3, -1)[:, idx]
            lj = lj + np.median(diff, axis=1)[:, None, None].astype(np.float32)
        lj = _weigh_luminance(lj, lum_weight)
        logs.append(np.ascontiguousarray(np.where(ok[None], lj, big), np.float32))
        valid.append(ok)
    return _weigh_luminance(lt, lum_weight), logs, valid


def _target_distances(lt: np.ndarray, logs: Sequence[np.ndarray],
                      valid: Sequence[np.ndarray]) -> np.ndarray:
    """(K, h, w) target vs neighbour, tolerant to a pixel of misregistration: how far the
    target's log colour lies outside the range the neighbour takes over the 3 x 3 pixels
    around (per channel, the largest channel counts); 1e3 where the neighbour is not
    valid."""
    big = np.float32(1e3)
    kernel = np.ones((3, 3), np.uint8)
    h, w = lt.shape[1:]
    d_t = np.empty((len(logs), h, w), np.float32)
    for j in range(len(logs)):
        out = np.zeros((h, w), np.float32)
        for c in range(3):
            lo = cv2.erode(logs[j][c], kernel, borderType=cv2.BORDER_REPLICATE)
            hi = cv2.dilate(logs[j][c], kernel, borderType=cv2.BORDER_REPLICATE)
            np.maximum(out, np.maximum(lo - lt[c], lt[c] - hi), out=out)
        d_t[j] = np.where(valid[j], out, big)
    return d_t


def occlusion_score(target: np.ndarray, warped: Sequence[np.ndarray], tol: float,
                    lum_weight: float = 1.0, affine: bool = False,
                    return_contested: bool = False):
    """Soft occlusion (h, w) in [0, 1] of the target's reduced photo (h, w, 3) in [0, 1]
    from its neighbours warped into it ((h, w, 4): rgb + valid), see the module doc.
    ``lum_weight`` scales the brightness part of every log-RGB difference (the chroma part
    stays): under 1, a point that only looks brighter or darker from another side
    (specular slate, glass, glare) disagrees less than one whose colour changes.
    ``affine``: each neighbour's colours first mapped onto the target's by a gain and an
    offset per channel (``_affine_match``: haze, glare), then the per-pair log gain.
    ``return_contested``: also return the pixels some neighbour disagrees with the target
    at (bool) and the target's log RGB (3, h, w) as compared (for ``_grow_regions``)."""
    h, w = target.shape[:2]
    if len(warped) < 2:
        return np.zeros((h, w), np.float32)
    big = np.float32(1e3)
    lt, logs, valid = _pair_logs(target, warped, lum_weight, affine)
    K = len(logs)
    d_t = _target_distances(lt, logs, valid)
    agree = np.zeros((K, K, h, w), bool)              # neighbours agreeing with each other
    for a in range(K):
        for b in range(a + 1, K):
            ab = valid[a] & valid[b] & (_cmax(np.abs(logs[a] - logs[b])) < tol)
            agree[a, b] = agree[b, a] = ab
    support = agree.sum(1)                             # (K, h, w)
    star = support.argmax(0)                           # the best-supported neighbour
    has = support.max(0) >= 1
    group = np.zeros((K, h, w), bool)                  # star and who agrees with it
    for j in range(K):
        is_star = star == j
        group[j] |= is_star
        group |= agree[j] & is_star[None]
    s = _smoothstep(0.5 * tol, 1.5 * tol, d_t)
    n = group.sum(0)
    score = np.where(group, s, 0.0).sum(0) / np.maximum(n, 1)
    # the target with the neighbours that agree with it is a group too: the pixel is
    # occluded only when the neighbours' group is the larger (a wall point that most
    # neighbours see behind the occluder stays the target's)
    mine = (d_t < tol).sum(0) + 1
    score = np.where(has & (n >= mine), score, 0.0).astype(np.float32)
    score = cv2.medianBlur(score, MEDIAN)  # speckles of texture detail out, occluders stay
    if not return_contested:
        return score
    contested = ((d_t >= tol) & (d_t < big)).any(0)
    return score, contested, lt


def _grow_regions(score: np.ndarray, contested: np.ndarray, lt: np.ndarray, tol: float,
                  max_factor: float = 6.0) -> np.ndarray:
    """The score with the detected regions (hard) grown over the pixels of the same
    object: connected to a detected region through *contested* pixels (some neighbour
    sees another colour there) without crossing a colour edge of the target (its log-RGB
    3 x 3 range over ``tol`` in some channel). A flat-painted occluder (a car's body)
    agrees with the neighbours that see it over the same wall points, so only its edges
    and details are detected; the rest of it is contested by the photos that see the wall
    behind, and its colour is continuous. A grown component larger than ``max_factor``
    times the detection it starts from is not taken (a leak onto a contested surface)."""
    hard = score >= HARD_THRESHOLD
    if not hard.any():
        return score
    kernel = np.ones((3, 3), np.uint8)
    edge = np.zeros(score.shape, bool)
    for c in range(lt.shape[0]):
        rng = cv2.dilate(lt[c], kernel) - cv2.erode(lt[c], kernel)
        edge |= rng > tol
    free = (contested & ~edge) | hard
    n, lab = cv2.connectedComponents(free.astype(np.uint8), connectivity=4)
    seeds = np.bincount(lab[hard], minlength=n)
    size = np.bincount(lab.ravel(), minlength=n)
    take = (seeds > 0) & (size <= max_factor * np.maximum(seeds, 1))
    take[0] = False
    out = score.copy()
    for c in np.flatnonzero(take):   # the grown part must have the seeds' colour
        comp = lab == c
        new = comp & ~hard
        if not new.any():
            continue
        seed_col = np.median(lt[:, comp & hard], axis=1)
        new_col = np.median(lt[:, new], axis=1)
        if np.abs(seed_col - new_col).max() < tol:
            out[new] = 1.0
    return out


def _fill_holes(score: np.ndarray, max_fraction: float = 0.02) -> np.ndarray:
    """The score with the small regions below the hard threshold that detected pixels
    enclose (not touching the border; under ``max_fraction`` of the grid) set to 1: an
    occluder's inside where the neighbours saw it too and could not tell."""
    hard = score >= HARD_THRESHOLD
    if not hard.any():
        return score
    _, lab, stats, _ = cv2.connectedComponentsWithStats((~hard).astype(np.uint8), 4)
    h, w = score.shape
    x, y, bw, bh, area = (stats[:, k] for k in range(5))
    inner = (x > 0) & (y > 0) & (x + bw < w) & (y + bh < h) & (area < max_fraction * h * w)
    inner[0] = False  # label 0: the detected pixels themselves
    if not inner.any():
        return score
    out = score.copy()
    out[inner[lab]] = 1.0
    return out


def _confirmed(score: np.ndarray, marks: np.ndarray, share: float, radius: int = 0
               ) -> np.ndarray:
    """The score with the detected regions (hard, 8-connected) that the 3-D occluder
    points mark on less than ``share`` of their pixels set to 0: a region no photo's
    detections stand in front of the surface at is a wall point the neighbours see behind
    an occluder (a ghost), not one."""
    hard = score >= HARD_THRESHOLD
    if radius > 0:
        near = cv2.dilate(marks.astype(np.uint8), np.ones((2 * radius + 1,) * 2, np.uint8))
        return np.where(hard & (near == 0), 0.0, score).astype(np.float32)
    if share <= 0 or not hard.any():
        return score
    n, lab = cv2.connectedComponents(hard.astype(np.uint8), connectivity=8)
    size = np.bincount(lab[hard], minlength=n)
    hit = np.bincount(lab[hard & marks], minlength=n)
    drop = hit < share * np.maximum(size, 1)
    drop[0] = False
    return np.where(drop[lab] & hard, 0.0, score).astype(np.float32)


def _log_gains(target: np.ndarray, warped: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Per warped neighbour the (3,) log gain onto the target's colours: the median log
    ratio of the 3 x 3 box means over the pixels it sees (zeros where under 16)."""
    tb = np.log(cv2.blur(target.astype(np.float32), (3, 3)) + np.float32(0.02))
    out = []
    for wp in warped:
        ok = wp[..., 3] > 0.5
        idx = np.flatnonzero(ok)[::max(1, int(ok.sum()) // 20000)]
        if idx.size < 16:
            out.append(np.zeros(3, np.float32))
            continue
        lj = np.log(cv2.blur(np.ascontiguousarray(wp[..., :3]), (3, 3)) + np.float32(0.02))
        out.append(np.median(tb.reshape(-1, 3)[idx] - lj.reshape(-1, 3)[idx], axis=0))
    return out


PhotoOf = Callable[[int], np.ndarray]
BuffersOf = Callable[[Camera], tuple]  # camera -> (labels uint32, depth float32) buffers
KeepOf = Callable[[int], "np.ndarray | None"]


def detect_occluders(gl: GLContext, cameras: Sequence[Camera], face_normals: np.ndarray,
                     points: np.ndarray, point_normals: np.ndarray, photo_of: PhotoOf,
                     buffers_of: BuffersOf,
                     keep_of: KeepOf | None = None, *, origin: np.ndarray | None = None,
                     settings: DetectionSettings = DetectionSettings(),
                     progress=None) -> list[OcclusionMask]:
    """The detected occlusion of every photo (see the module docstring).

    ``photo_of(i)``: (H, W, 3) uint8 RGB; ``buffers_of(camera)``: the mesh label and
    metric depth buffers of a camera (``LabelDepthRenderer.render``; called with each
    photo's ``reduced_camera``); ``keep_of(i)``: its user mask
    (True = use) or None; ``face_normals`` (m, 3) unit outward normals; ``points`` (n, 3)
    world sample points on the surface and their ``point_normals`` (for choosing the
    neighbours); ``origin``: the
    scene origin the GPU works relative to.
    """
    origin = np.zeros(3) if origin is None else np.asarray(origin, np.float64)
    n = len(cameras)
    smalls, depths, nrms, factors, small_cams = [], [], [], [], []
    for i, cam in enumerate(cameras):
        f = reduction_factor(*cam.intrinsics.size, settings.grid)
        small_cam = reduced_camera(cam, f)
        labels, depth = buffers_of(small_cam)
        s, d, nrm = _reduce(photo_of(i), labels, depth, np.asarray(face_normals),
                            None if keep_of is None else keep_of(i), f)
        smalls.append(s)
        depths.append(d)
        nrms.append(nrm)
        factors.append(f)
        small_cams.append(small_cam)
        if progress is not None:
            progress("occluders", i + 1, 2 * n)
    neigh = choose_neighbours(cameras, depths, factors, np.asarray(points, np.float64),
                              np.asarray(point_normals, np.float64), settings.neighbours,
                              settings.max_angle_deg)
    warper = _Warper(gl, smalls, depths, settings)
    rays: dict[tuple, np.ndarray] = {}  # undistorted rays of the reduced grid, per lens
    aux: dict[int, tuple] = {}  # points3d, per photo: (contested, its log RGB,
    # its neighbours' log gains)

    def rays_of(i: int) -> np.ndarray:
        """(h, w, 2) undistorted normalised coordinates of photo i's reduced pixels."""
        k = small_cams[i].intrinsics
        key = (k.width, k.height, k.fx, k.fy, k.cx, k.cy, tuple(k.dist))
        if key not in rays:
            h, w = depths[i].shape
            ys, xs = np.mgrid[0:h, 0:w]
            px = np.stack([xs.ravel(), ys.ravel()], 1).astype(np.float64)
            rays[key] = k.undistort(k.normalized_from_pixels(px)).reshape(h, w, 2)
        return rays[key]

    def warps_of(i: int) -> tuple[np.ndarray, list[np.ndarray]]:
        """(where photo i sees the mesh on its reduced grid, its neighbours warped in)."""
        cam, d = cameras[i], depths[i]
        h, w = d.shape
        ok = d > 0
        pos = np.zeros((h, w, 4), np.float32)
        if ok.any():
            xc = np.concatenate([rays_of(i)[ok], np.ones((int(ok.sum()), 1))], 1)
            xc *= d[ok].astype(np.float64)[:, None]
            pos[ok, :3] = (xc - cam.pose.t) @ cam.pose.R - origin  # camera -> world
            pos[ok, 3] = 1.0
        nrm = np.zeros((h, w, 4), np.float32)
        nrm[..., :3] = nrms[i]
        warper.set_target(pos, nrm)
        return ok, [warper.warp(cameras[j], int(j), depths[j].shape[::-1], factors[j],
                                origin) for j in neigh[i]]

    def score_of(i: int) -> np.ndarray:
        ok, warped = warps_of(i)
        res = occlusion_score(smalls[i], warped, settings.tol, settings.lum_weight,
                              settings.affine_gain, return_contested=True)
        score, contested, lt = res if isinstance(res, tuple) else (res, None, None)
        score[~ok] = 0.0
        if settings.points3d and contested is not None:  # what splatted() needs
            aux[i] = (contested & ok, lt, _log_gains(smalls[i], warped))
        if settings.grow_regions and contested is not None:
            score = _grow_regions(score, contested & ok, lt, settings.tol)
        return _fill_holes(score)

    def splatted(scores: list[np.ndarray]) -> list[np.ndarray]:
        """Every photo's scores with the 3-D occluder points of all photos' detections
        marked (``gltex.zbuffer.occluder_points``), then grown and filled again."""
        blurred = [cv2.blur(sm, (3, 3)) for sm in smalls]
        pts, cols = [np.zeros((0, 3))], [np.zeros((0, 3), np.float32)]
        for i in aux:
            p, c = occluder_points(
                small_cams[i], rays_of(i), depths[i], blurred[i],
                scores[i] >= HARD_THRESHOLD,
                [(small_cams[j], depths[j], blurred[j]) for j in neigh[i]], settings.tol,
                settings.lum_weight, aux[i][2], min_agree=settings.points_min_agree)
            pts.append(p)
            cols.append(c - median_log(blurred[i], depths[i], settings.lum_weight))
        allpts, allcols = np.concatenate(pts), np.concatenate(cols)
        out = []
        for i in range(n):
            marks = splat_points(small_cams[i], depths[i], allpts, settings.points_grow,
                                 colours=allcols if settings.points_colour else None,
                                 blurred=blurred[i], tol=settings.tol,
                                 lum_weight=settings.lum_weight)
            sc = _confirmed(scores[i], marks, settings.points_confirm,
                            settings.points_radius)
            sc = np.maximum(sc, marks.astype(np.float32))
            if settings.grow_regions and i in aux:
                sc = _grow_regions(sc, aux[i][0], aux[i][1], settings.tol)
            out.append(_fill_holes(sc))
        return out

    try:
        scores = []
        for i in range(n):
            scores.append(score_of(i))
            if progress is not None:
                progress("occluders", n + i + 1, 2 * n)
        # second pass: where most neighbours show the occluder at a wall point the target
        # sees clear (a "ghost" beside the occluder), the first pass took the target for
        # occluded; with the neighbours' own detections left out of the warps (depth 0),
        # the ghosts lose their majority while the real occluders keep theirs
        hard = [sc >= HARD_THRESHOLD for sc in scores]
        redo = [i for i in range(n) if settings.second_pass and hard[i].any()
                and any(hard[j].any() for j in neigh[i])]
        if redo:
            kernel = np.ones((2 * settings.grow + 1,) * 2, np.uint8)
            for j in range(n):
                if hard[j].any():
                    grown = cv2.dilate(hard[j].astype(np.uint8), kernel) > 0
                    warper.set_depth(j, np.where(grown, 0.0, depths[j]))
            for i in redo:
                scores[i] = np.minimum(scores[i], score_of(i))
        if settings.points3d:
            scores = splatted(scores)
    finally:
        warper.release()
    return [OcclusionMask(sc, f, cam.intrinsics.size)
            for sc, f, cam in zip(scores, factors, cameras)]


def save_occlusion_masks(folder: str | Path, cameras: Sequence[Camera],
                         masks: Sequence[OcclusionMask | None]) -> list[Path]:
    """``<photo stem>.occlusion.png`` per photo (reduced grid, 255 = occluded) in
    ``folder``, beside the label/depth previews of ``gltex.zbuffer.preview``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    return [m.save_png(folder / f"{Path(c.name).stem}.occlusion.png")
            for c, m in zip(cameras, masks) if m is not None]


def mesh_occluder_masks(gl: GLContext, vertices: np.ndarray, faces: np.ndarray,
                        cameras: Sequence[Camera], photo_of: PhotoOf,
                        keep_of: KeepOf | None = None, *, origin: np.ndarray | None = None,
                        settings: DetectionSettings = DetectionSettings(),
                        max_points: int = 20000, progress=None):
    """Detection for a mesh (absolute world ``vertices`` (n, 3), ``faces`` (m, 3)) seen by
    ``cameras``, with its own label/depth renderer; the neighbours are chosen on at most
    ``max_points`` triangle centroids. Returns (the OcclusionMask of every photo, the
    effective ``mask_of(i)``: the user mask ``keep_of(i)`` AND NOT the detected occluders
    (hard cut, grown by ``settings.grow``), None where a photo has neither) -- the callback
    that visibility, the orthophoto and ``gltex.io.masks`` take."""
    from gltex.zbuffer.buffers import LabelDepthRenderer
    from gltex.zbuffer.culling import face_geometry

    centroids, normals, _ = face_geometry(vertices, faces)
    step = max(1, len(faces) // max_points)
    with LabelDepthRenderer(gl, vertices, faces, origin) as rend:
        def buffers(camera):
            b = rend.render(camera)
            return b.labels, b.depth
        masks = detect_occluders(gl, cameras, normals, centroids[::step], normals[::step],
                                 photo_of, buffers, keep_of, origin=origin, settings=settings,
                                 progress=progress)
    keeps = {i: m.keep_mask(settings.grow) for i, m in enumerate(masks)
             if (m.small >= HARD_THRESHOLD).any()}

    def mask_of(i: int):
        user = keep_of(i) if keep_of is not None else None
        occ = keeps.get(i)
        if occ is None:
            return user
        return occ if user is None else (user & occ)
    return masks, mask_of
