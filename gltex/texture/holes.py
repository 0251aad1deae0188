"""Hole filling and edge padding of texture pages (seed 000, 3.5: small holes
interpolated, large unseen areas kept marked)."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class FillStats:
    """Texel counts of one rectangle: inside triangles, seen by a photo, filled by
    interpolation, and left unseen (alpha 0, marked)."""

    inside: int
    seen: int
    filled: int
    unseen: int

    @property
    def coverage(self) -> float:
        return self.seen / self.inside if self.inside else 0.0


def nearest_fill(rgb: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Copy of ``rgb`` (h, w, 3) where every texel not ``valid`` takes the colour of the
    nearest valid texel (Euclidean distance transform labels, row-major order)."""
    if valid.all() or not valid.any():
        return rgb.copy()
    _, lab = cv2.distanceTransformWithLabels((~valid).astype(np.uint8), cv2.DIST_L2, 3,
                                             labelType=cv2.DIST_LABEL_PIXEL)
    src = np.argwhere(valid)  # row-major, matching the label numbering
    idx = lab.astype(np.int64) - 1
    return rgb[src[idx, 0], src[idx, 1]]


def _nearest_rgb(color: np.ndarray, seen: np.ndarray) -> np.ndarray:
    return nearest_fill(np.ascontiguousarray(color[..., :3]), seen)


def _inpaint_whole(rgb: np.ndarray, fill: np.ndarray, hole_stats: np.ndarray,
                   small: np.ndarray) -> np.ndarray:
    return cv2.inpaint(rgb, fill.astype(np.uint8), INPAINT_RADIUS, cv2.INPAINT_TELEA)


INPAINT_RADIUS = 3  # texels (cv2.inpaint, Telea)


def fill_rect(color: np.ndarray, info: np.ndarray, max_hole_texels: int,
              unseen_rgb: tuple[int, int, int] = (255, 0, 255), pad: int = 2, *,
              nearest=_nearest_rgb, inpaint=_inpaint_whole) -> FillStats:
    """Fill small holes of one texture rectangle in place, mark large ones, pad edges.

    color (h, w, 4) uint8 RGBA view into a page; info (h, w, 4) from the resampling pass
    (channel 2 = 255 inside a triangle). Holes are 8-connected unseen regions inside
    triangles; those up to ``max_hole_texels`` are inpainted (Telea) from the seen texels
    around them and become opaque; larger ones keep alpha 0 and ``unseen_rgb``. Texels
    outside the triangles take the nearest seen colour, opaque within ``pad`` texels of
    the triangles, so bilinear lookups at triangle edges do not pull in background.
    ``nearest(color, seen) -> rgb`` and ``inpaint(rgb, fill, hole_stats, small) -> rgb``
    do the two image steps (defaults: over the whole rectangle; gltex.texture.rect_update
    passes equal ones that work on crops).
    """
    inside = info[..., 2] > 127
    seen = inside & (color[..., 3] > 0)
    holes = inside & ~seen
    n_inside, n_seen = int(inside.sum()), int(seen.sum())
    if n_seen == 0:
        color[..., :3] = unseen_rgb
        color[..., 3] = 0
        return FillStats(n_inside, 0, 0, n_inside)
    rgb = nearest(color, seen)
    fill = np.zeros_like(holes)
    if holes.any():
        n, lab, stats, _ = cv2.connectedComponentsWithStats(holes.astype(np.uint8), 8)
        small = np.zeros(n, bool)
        small[1:] = stats[1:, cv2.CC_STAT_AREA] <= max_hole_texels
        fill = small[lab] & holes
        if fill.any():
            rgb = inpaint(rgb, fill, stats, small)
    rgb = np.ascontiguousarray(rgb)
    large = holes & ~fill
    rgb[large] = unseen_rgb
    band = cv2.dilate(inside.astype(np.uint8), np.ones((3, 3), np.uint8),
                      iterations=pad).astype(bool) & ~inside
    color[..., :3] = rgb
    color[fill | band, 3] = 255
    color[large, 3] = 0
    return FillStats(n_inside, n_seen, int(fill.sum()), int(large.sum()))
