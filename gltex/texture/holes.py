"""Hole filling and edge padding of texture pages (seed 000, 3.5: small holes
interpolated, large unseen areas kept marked)."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from gltex.texture.threads import thread_pool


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


RGB_MASK = np.uint32(0x00FFFFFF)     # RGB of a texel read as little-endian uint32
ALPHA_MASK = np.uint32(0xFF000000)


def rgb32(rgb) -> np.uint32:
    """An (R, G, B) colour as a 32-bit texel with alpha 0 (``texels32``' layout)."""
    return np.uint32(int(rgb[0]) | int(rgb[1]) << 8 | int(rgb[2]) << 16)


def texels32(image: np.ndarray) -> np.ndarray:
    """(h, w) uint32 view of an (h, w, 4) uint8 image (its last axis contiguous): one
    element per texel (R | G << 8 | B << 16 | A << 24), so masked copies move 4 bytes."""
    return image.view(np.uint32)[..., 0]


def nearest_rgba(color: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Contiguous copy of ``color`` (h, w, 4) where every texel not ``valid`` takes the
    whole texel (RGB and alpha) of the nearest valid texel (Euclidean distance transform
    labels, row-major order)."""
    out = np.ascontiguousarray(color).copy()
    if not (valid.all() or not valid.any()):
        invalid = ~valid
        _, lab = cv2.distanceTransformWithLabels(invalid.astype(np.uint8), cv2.DIST_L2, 3,
                                                 labelType=cv2.DIST_LABEL_PIXEL)
        src = np.flatnonzero(valid)  # row-major, matching the label numbering
        q = np.flatnonzero(invalid)
        flat = out.view(np.uint32).reshape(-1)
        flat[q] = flat[src[lab.reshape(-1)[q].astype(np.int64) - 1]]
    return out


def _inpaint_whole(rgba: np.ndarray, fill: np.ndarray, hole_stats: np.ndarray,
                   small: np.ndarray) -> None:
    rgb = cv2.inpaint(np.ascontiguousarray(rgba[..., :3]), fill.astype(np.uint8),
                      INPAINT_RADIUS, cv2.INPAINT_TELEA)
    rgba[fill, :3] = rgb[fill]


INPAINT_RADIUS = 3  # texels (cv2.inpaint, Telea)


def fill_rect(color: np.ndarray, info: np.ndarray, max_hole_texels: int,
              unseen_rgb: tuple[int, int, int] = (255, 0, 255), pad: int = 2, *,
              inpaint=_inpaint_whole) -> FillStats:
    """Fill small holes of one texture rectangle in place, mark large ones, pad edges.

    color (h, w, 4) uint8 RGBA view into a page; info (h, w, 4) from the resampling pass
    (channel 2 = 255 inside a triangle). Holes are 8-connected unseen regions inside
    triangles; those up to ``max_hole_texels`` are inpainted (Telea) from the seen texels
    around them and become opaque; larger ones keep alpha 0 and ``unseen_rgb``. Texels
    outside the triangles take the nearest seen colour, opaque within ``pad`` texels of
    the triangles, so bilinear lookups at triangle edges do not pull in background.
    ``inpaint(rgba, fill, hole_stats, small)`` inpaints the RGB of the ``fill`` texels of
    the nearest-filled rectangle in place (default: over the whole rectangle;
    gltex.texture.rect_update passes one that works on crops, with the same texels).
    """
    inside = info[..., 2] > 127
    seen = inside & (color[..., 3] > 0)
    holes = inside & ~seen
    n_inside, n_seen = int(inside.sum()), int(seen.sum())
    if n_seen == 0:
        color[..., :3] = unseen_rgb
        color[..., 3] = 0
        return FillStats(n_inside, 0, 0, n_inside)
    nearest = thread_pool().submit(nearest_rgba, color, seen)  # beside the hole labelling
    fill = np.zeros_like(holes)
    stats = small = None
    if holes.any():
        n, lab, stats, _ = cv2.connectedComponentsWithStats(holes.astype(np.uint8), 8)
        small = np.zeros(n, bool)
        small[1:] = stats[1:, cv2.CC_STAT_AREA] <= max_hole_texels
        hole_idx = np.flatnonzero(holes)
        fill.reshape(-1)[hole_idx] = small[lab.reshape(-1)[hole_idx]]
    rgba = nearest.result()
    if fill.any():
        inpaint(rgba, fill, stats, small)
    large = holes & ~fill
    band = cv2.dilate(inside.astype(np.uint8), np.ones((3, 3), np.uint8),
                      iterations=pad).astype(bool) & ~inside
    # RGB from the filled copy, alpha as it was; then opaque where filled or padded
    out = texels32(color)
    out[...] = (texels32(rgba) & RGB_MASK) | (out & ALPHA_MASK)
    out[fill | band] |= ALPHA_MASK
    out[large] = rgb32(unseen_rgb)  # alpha 0
    return FillStats(n_inside, n_seen, int(fill.sum()), int(large.sum()))
