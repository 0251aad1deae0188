"""Rendering for a distorted photo: an undistorted pinhole canvas plus a resampling map.

OpenGL only rasterises pinhole projections, so gltex renders every photo-aligned buffer
(labels, depth, colour) into a *canvas*: a pinhole image with the photo's focal lengths
(times ``scale``) whose size and principal point are grown by a margin so that it covers
every pixel of the distorted photo. ``map_x, map_y`` give, for each pixel of the distorted
photo, the canvas pixel its ray passes through, ready for ``cv2.remap``:
nearest-neighbour for label buffers (so each photo pixel gets exactly the triangle its
ray hits, up to the canvas resolution), bilinear for colour and depth.

Without distortion the canvas is the photo itself and the map is the identity.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass

import cv2
import numpy as np

from gltex.camera import Intrinsics

# Remapping with nearest neighbour for labels, bilinear for colours and depth.
NEAREST = cv2.INTER_NEAREST
LINEAR = cv2.INTER_LINEAR


@dataclass(frozen=True, eq=False)
class Canvas:
    """A pinhole canvas covering a distorted photo.

    intrinsics  pinhole intrinsics of the canvas (no distortion), pixels of the canvas.
    photo       the distorted photo's intrinsics.
    map_x, map_y  (H, W) float32 canvas pixel coordinates of each photo pixel centre,
                OpenCV pixel origin, or None when the canvas is the photo (no distortion).
    """

    intrinsics: Intrinsics
    photo: Intrinsics
    map_x: np.ndarray | None
    map_y: np.ndarray | None

    @property
    def is_identity(self) -> bool:
        return self.map_x is None

    def to_photo(self, image: np.ndarray, interpolation: int = LINEAR,
                 border_value: float | int = 0) -> np.ndarray:
        """Resample a canvas-sized image (H', W'[, C]) into the distorted photo (H, W[, C]).

        uint32 label images are remapped exactly (nearest) by splitting into 16-bit halves,
        since cv2.remap does not take 32-bit unsigned integers.
        """
        if self.is_identity:
            return image
        if image.dtype == np.uint32:
            if interpolation != NEAREST:
                raise ValueError("uint32 label images must be remapped with NEAREST")
            lo = (image & 0xFFFF).astype(np.uint16)
            hi = (image >> 16).astype(np.uint16)
            lo = cv2.remap(lo, self.map_x, self.map_y, NEAREST, borderMode=cv2.BORDER_CONSTANT,
                           borderValue=int(border_value) & 0xFFFF)
            hi = cv2.remap(hi, self.map_x, self.map_y, NEAREST, borderMode=cv2.BORDER_CONSTANT,
                           borderValue=int(border_value) >> 16)
            return lo.astype(np.uint32) | (hi.astype(np.uint32) << 16)
        return cv2.remap(image, self.map_x, self.map_y, interpolation,
                         borderMode=cv2.BORDER_CONSTANT, borderValue=border_value)


def make_canvas(photo: Intrinsics, *, scale: float = 1.0, margin_px: int = 2,
                max_growth: float = 3.0) -> Canvas:
    """Pinhole canvas for ``photo`` at ``scale`` times its resolution.

    The canvas bounds are the undistorted positions of the photo's border pixels plus
    ``margin_px`` (canvas pixels) so bilinear/nearest lookups never fall off the canvas.
    ``max_growth`` caps the canvas side relative to the photo for fisheye-like lenses
    whose undistorted border runs off to infinity.
    """
    if not photo.has_distortion and scale == 1.0:
        return Canvas(photo, photo, None, None)
    W, H = photo.width, photo.height
    xs = np.arange(W, dtype=np.float64)
    ys = np.arange(H, dtype=np.float64)
    border = np.concatenate([
        np.stack([xs, np.zeros(W)], 1), np.stack([xs, np.full(W, H - 1.0)], 1),
        np.stack([np.zeros(H), ys], 1), np.stack([np.full(H, W - 1.0), ys], 1),
    ])
    und = photo.undistort_pixels(border)  # photo-scale pinhole pixels
    lo = np.minimum(und.min(0), [0.0, 0.0])
    hi = np.maximum(und.max(0), [W - 1.0, H - 1.0])
    lo = np.maximum(lo, [-(max_growth - 1) / 2 * W, -(max_growth - 1) / 2 * H])
    hi = np.minimum(hi, [(max_growth + 1) / 2 * W, (max_growth + 1) / 2 * H])
    # canvas pixel = scale * (pinhole pixel - lo) + margin
    cw = int(np.ceil((hi[0] - lo[0]) * scale)) + 2 * margin_px + 1
    ch = int(np.ceil((hi[1] - lo[1]) * scale)) + 2 * margin_px + 1
    # Pixel-centre mapping: canvas coordinate c = scale * (p + 0.5) - 0.5 + offset.
    off = margin_px - scale * lo
    cx = scale * (photo.cx + 0.5) - 0.5 + off[0]
    cy = scale * (photo.cy + 0.5) - 0.5 + off[1]
    canvas_intr = Intrinsics(cw, ch, photo.fx * scale, photo.fy * scale, cx, cy)
    # map: for every photo pixel, the canvas pixel its ray goes through
    xy_x, xy_y = undistortion_grid(photo)
    map_x = (canvas_intr.fx * xy_x + canvas_intr.cx).astype(np.float32)
    map_y = (canvas_intr.fy * xy_y + canvas_intr.cy).astype(np.float32)
    return Canvas(canvas_intr, photo, map_x, map_y)


def undistortion_grid(photo: Intrinsics, step: int = 16, newton_steps: int = 0
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Undistorted normalised coordinates (x, y), each (H, W) float64, of every pixel.

    Exact undistortion on a grid every ``step`` pixels, a bicubic spline in between, then
    ``newton_steps`` Gauss-Newton steps per pixel on ``distort(xy) = xy_d``: a few
    vectorised passes instead of a full iterative solve per pixel. The spline alone is
    within ~1e-6 px of the per-pixel solution for real lenses (12 MP, k1 = -0.2), one
    Newton step brings it to ~1e-12 px; tests/test_canvas.py checks against
    cv2.undistortPoints.
    """
    W, H = photo.width, photo.height
    if not photo.has_distortion:
        gx, gy = np.meshgrid(np.arange(W, dtype=np.float64), np.arange(H, dtype=np.float64))
        return (gx - photo.cx) / photo.fx, (gy - photo.cy) / photo.fy
    step = max(1, min(step, (min(W, H) - 1) // 4))  # at least 5 nodes for the spline
    gxs = np.unique(np.append(np.arange(0, W, step), W - 1)).astype(np.float64)
    gys = np.unique(np.append(np.arange(0, H, step), H - 1)).astype(np.float64)
    gx, gy = np.meshgrid(gxs, gys)
    coarse = photo.undistort(photo.normalized_from_pixels(np.stack([gx.ravel(), gy.ravel()],
                                                                  1)))
    coarse = coarse.reshape(len(gys), len(gxs), 2)
    # bicubic spline through the grid nodes, evaluated at every pixel
    from scipy.interpolate import RectBivariateSpline

    out = [RectBivariateSpline(gys, gxs, coarse[..., c], kx=3, ky=3)(
        np.arange(H, dtype=np.float64), np.arange(W, dtype=np.float64)) for c in range(2)]
    xy_x, xy_y = out
    rows_per_block = max(1, 1_000_000 // W)
    xs = np.arange(W, dtype=np.float64)
    for r0 in range(0, H, rows_per_block):
        r1 = min(H, r0 + rows_per_block)
        gx, gy = np.meshgrid(xs, np.arange(r0, r1, dtype=np.float64))
        target = photo.normalized_from_pixels(np.stack([gx, gy], -1))
        xy = np.stack([xy_x[r0:r1], xy_y[r0:r1]], -1)
        for _ in range(newton_steps):
            photo.undistort_step(xy, target)
        xy_x[r0:r1], xy_y[r0:r1] = xy[..., 0], xy[..., 1]
    return xy_x, xy_y


_CANVAS_CACHE: "OrderedDict[tuple, Canvas]" = OrderedDict()
_CANVAS_LOCK = threading.Lock()
CANVAS_CACHE_SIZE = 6


def canvas_for(intr: Intrinsics, scale: float = 1.0) -> Canvas:
    """``make_canvas(intr, scale=scale)``, cached for the last few intrinsics (LRU).

    Building the distortion map costs seconds at 2 MP, so cameras sharing a lens share it.
    Thread-safe.
    """
    key = (intr.width, intr.height, intr.fx, intr.fy, intr.cx, intr.cy,
           tuple(intr.dist.tolist()), float(scale))
    with _CANVAS_LOCK:
        canvas = _CANVAS_CACHE.get(key)
        if canvas is None:
            canvas = make_canvas(intr, scale=scale)
            _CANVAS_CACHE[key] = canvas
            while len(_CANVAS_CACHE) > CANVAS_CACHE_SIZE:
                _CANVAS_CACHE.popitem(last=False)
        else:
            _CANVAS_CACHE.move_to_end(key)
        return canvas
