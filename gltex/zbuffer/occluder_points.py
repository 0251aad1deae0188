"""Off-model occluders in 3-D (issue 16): the points a photo's detections stand at, seen
from every photo.

A detected occluder pixel of a photo marks a ray: the occluder stands on it between the
camera and the wall the mesh puts there. Along that ray, depth hypotheses ``z`` in front
of the surface are projected into the photo's neighbours (their reduced photos, sampled
bilinearly; a neighbour counts where the hypothesis lies in front of its own mesh depth,
i.e. it could see it) and scored by how many neighbours show the target's colour there.
Where one depth gathers at least two agreeing neighbours, more than the surface itself,
and the hypotheses as good as it lie within a narrow band (a textured part of the
occluder: its edges, the car's window band, the tree's leaves), that depth is the
occluder's, and the pixel gives a 3-D point.

Every photo then marks the pixels its view of those points covers where they stand in
front of its mesh surface: the pixel shows an occluder (this one or a nearer one),
whatever the colours say. A flat-painted car that only its details let the first pass
find, or that a photo sees from its edge, is then marked from the points its details
gave in the other photos; growing over the colour (``occluders._grow_regions``) fills
its body.

Frames: world coordinates relative to ``origin`` nowhere; the cameras are the reduced
grids' (``occluders.reduced_camera``), pixels in OpenCV's convention (centre of the top
left pixel at (0, 0)); depths are metric camera z.
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from gltex.camera import Camera

MAX_POINTS = 3000      # detected pixels swept per photo (an even subsample beyond)


def _log(rgb: np.ndarray) -> np.ndarray:
    return np.log(rgb + np.float32(0.02))


def _weighted(logs: np.ndarray, lum_weight: float) -> np.ndarray:
    """(N, 3) log RGB with the brightness part (channel mean) scaled by ``lum_weight``."""
    return logs - (1.0 - lum_weight) * logs.mean(1, keepdims=True)


def _sample(img: np.ndarray, px: np.ndarray) -> np.ndarray:
    """(N, 3) bilinear samples of (h, w, 3) float32 ``img`` at (N, 2) pixel positions."""
    m = np.ascontiguousarray(px, np.float32).reshape(-1, 1, 2)
    out = cv2.remap(img, m[..., 0], m[..., 1], cv2.INTER_LINEAR,
                    borderMode=cv2.BORDER_REPLICATE)
    return out.reshape(-1, 3)


def median_log(blurred: np.ndarray, depth: np.ndarray, lum_weight: float) -> np.ndarray:
    """(3,) median of a photo's weighted log RGB over the pixels that see the mesh: the
    photo's exposure, taken out before comparing colours across any two photos."""
    sel = blurred[depth > 0]
    if len(sel) == 0:
        return np.zeros(3, np.float32)
    return np.median(_weighted(_log(sel[::max(1, len(sel) // 20000)]), lum_weight), axis=0)


def _in_view(cam: Camera, depth: np.ndarray, pts: np.ndarray, surface: bool,
             rel: float = 0.02, abs_: float = 0.05):
    """Pixels (N, 2) of world ``pts`` in the reduced ``cam`` and whether it sees them:
    in frame, on the mesh (depth > 0) and, ``surface`` False, in front of its mesh
    surface there (z < d (1 - rel) - abs); ``surface`` True, not behind it (the point on
    the surface itself)."""
    px, z = cam.project(pts)
    h, w = depth.shape
    ok = (z > 0) & np.isfinite(px).all(1)
    px = np.where(ok[:, None], px, -10.0)
    ix, iy = np.rint(px[:, 0]).astype(np.int64), np.rint(px[:, 1]).astype(np.int64)
    ok &= (ix >= 0) & (iy >= 0) & (ix < w) & (iy < h)
    d = np.zeros(len(pts), np.float32)
    d[ok] = depth[iy[ok], ix[ok]]
    ok &= d > 0
    if surface:
        ok &= z <= d * (1 + rel) + abs_
    else:
        ok &= z < d * (1 - rel) - abs_
    return px, ok


def occluder_points(cam: Camera, rays: np.ndarray, depth: np.ndarray, blurred: np.ndarray,
                    hard: np.ndarray, neighbours: Sequence[tuple], tol: float,
                    lum_weight: float, gains: Sequence[np.ndarray], *,
                    max_front: float = 6.0, steps: int = 40, band: float = 0.35,
                    min_agree: int = 2, rng_seed: int = 0
                    ) -> tuple[np.ndarray, np.ndarray]:
    """World points (n, 3) on the occluders a photo's hard detection ``hard`` (h, w) shows
    (see the module doc). ``cam``: its reduced camera; ``rays`` (h, w, 2): undistorted
    normalised coordinates of its pixels; ``depth`` (h, w): its reduced mesh depth (0 =
    nothing); ``blurred`` (h, w, 3): its reduced photo, 3 x 3 box mean, in [0, 1];
    ``neighbours``: (reduced camera, reduced depth, blurred photo) of each neighbour;
    ``gains``: per neighbour the (3,) log gain onto the target's colours. Hypotheses: z
    from 0.2 m to ``max_front`` m in front of the surface, ``steps`` of them; a depth is
    taken when the hypotheses within one agreeing-count of its best lie within ``band``
    times the searched range."""
    rows, cols = np.nonzero(hard & (depth > 0))
    if rows.size == 0 or len(neighbours) < 2:
        return np.zeros((0, 3)), np.zeros((0, 3), np.float32)
    if rows.size > MAX_POINTS:
        pick = np.random.default_rng(rng_seed).choice(rows.size, MAX_POINTS, replace=False)
        rows, cols = rows[pick], cols[pick]
    d = depth[rows, cols].astype(np.float64)
    xy1 = np.concatenate([rays[rows, cols], np.ones((rows.size, 1))], 1)
    lt = _weighted(_log(blurred[rows, cols]), lum_weight)
    fronts = np.linspace(0.2, max_front, steps)
    R, t = cam.pose.R, cam.pose.t

    def agreeing(z: np.ndarray, surface: bool) -> np.ndarray:
        pts = (xy1 * z[:, None] - t) @ R
        count = np.zeros(rows.size, np.int32)
        for (ncam, ndepth, nblur), g in zip(neighbours, gains):
            px, ok = _in_view(ncam, ndepth, pts, surface)
            if not ok.any():
                continue
            lj = _weighted(_log(_sample(nblur, px[ok])) + g, lum_weight)
            hit = np.zeros(rows.size, bool)
            hit[ok] = np.abs(lj - lt[ok]).max(1) < tol
            count += hit
        return count

    at_surface = agreeing(d, True)
    counts = np.stack([agreeing(np.maximum(d - f, 0.3), False) for f in fronts])  # (S, N)
    best = counts.max(0)
    near_best = counts >= np.maximum(best - 1, 1)[None]
    idx = np.arange(steps)[:, None]
    lo = np.where(near_best, idx, steps).min(0)
    hi = np.where(near_best, idx, -1).max(0)
    arg = counts.argmax(0)
    take = ((best >= min_agree) & (best > at_surface) & (hi - lo <= band * steps)
            & (d - fronts[arg] > 0.3))
    z = d[take] - fronts[arg[take]]
    return (xy1[take] * z[:, None] - t) @ R, lt[take]


def splat_points(cam: Camera, depth: np.ndarray, pts: np.ndarray, grow: int = 1,
                 colours: np.ndarray | None = None, blurred: np.ndarray | None = None,
                 tol: float = 0.3, lum_weight: float = 0.7) -> np.ndarray:
    """(h, w) bool: the pixels of reduced ``cam`` where occluder ``pts`` (n, 3, world)
    stand in front of its mesh surface (``depth``, 0 = nothing), grown by ``grow``. With
    ``colours`` (n, 3: each point's log RGB as its photo saw it, brightness part weighed
    by ``lum_weight``, less that photo's median) and ``blurred`` (the reduced photo's 3 x
    3 box means), only the points whose colour this photo shows there too (within
    ``tol``, after the same median) count."""
    out = np.zeros(depth.shape, np.uint8)
    if len(pts) == 0:
        return out.astype(bool)
    px, ok = _in_view(cam, depth, pts, False)
    if colours is not None and ok.any():
        mine = _weighted(_log(_sample(blurred, px[ok])), lum_weight) - \
            median_log(blurred, depth, lum_weight)
        keep = np.abs(mine - colours[ok]).max(1) < tol
        ok[np.flatnonzero(ok)[~keep]] = False
    ix, iy = np.rint(px[ok, 0]).astype(np.int64), np.rint(px[ok, 1]).astype(np.int64)
    out[iy, ix] = 1
    if grow > 0:
        out = cv2.dilate(out, np.ones((2 * grow + 1,) * 2, np.uint8))
    return (out > 0) & (depth > 0)
