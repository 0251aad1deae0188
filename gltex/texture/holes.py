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


def nearest_sources(valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(texels, sources): flat (row-major) indices of every texel not ``valid`` and of
    the valid texel nearest to each (Euclidean distance transform labels, cv2 3x3
    mask). Empty when every texel or none is valid."""
    if valid.all() or not valid.any():
        empty = np.zeros(0, np.int64)
        return empty, empty
    invalid = ~valid
    _, lab = cv2.distanceTransformWithLabels(invalid.astype(np.uint8), cv2.DIST_L2, 3,
                                             labelType=cv2.DIST_LABEL_PIXEL)
    src = np.flatnonzero(valid)  # row-major, matching the label numbering
    q = np.flatnonzero(invalid)
    return q, src[lab.reshape(-1)[q].astype(np.int64) - 1]


def nearest_rgba(color: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Contiguous copy of ``color`` (h, w, 4) where every texel not ``valid`` takes the
    whole texel (RGB and alpha) of the nearest valid texel (``nearest_sources``)."""
    out = np.ascontiguousarray(color).copy()
    q, src = nearest_sources(valid)
    if q.size:
        flat = out.view(np.uint32).reshape(-1)
        flat[q] = flat[src]
    return out


# what hole filling does with a texel (HoleMap.kind)
FAR, BAND, SEEN, SMALL, LARGE = 0, 1, 2, 3, 4


@dataclass
class HoleMap:
    """How hole filling treats every texel of one rectangle, kept so that filling it
    again after local changes need not classify (or search nearest colours) again.

    kind (h, w) uint8: SEEN (inside a triangle and seen by a photo), SMALL (in a hole of
    at most ``max_hole`` texels: inpainted), LARGE (in a larger hole: marked unseen),
    BAND (outside the triangles, within ``pad`` texels of them: opaque), FAR (beyond);
    inside the triangles = kind >= SEEN. near_idx / near_src: flat indices (row-major)
    of every texel not SEEN and of the SEEN texel whose colour it takes (the nearest).
    small_idx, large_idx, band_idx: flat indices of those kinds. cstats / small: the
    holes' connected components (cv2 stats) and which are small. crops: slices of the
    clusters of small holes, set by whoever inpaints on crops (None: not yet).
    n_inside, n_seen: texels inside the triangles and seen.
    """

    kind: np.ndarray
    near_idx: np.ndarray
    near_src: np.ndarray
    small_idx: np.ndarray
    large_idx: np.ndarray
    band_idx: np.ndarray
    cstats: np.ndarray
    small: np.ndarray
    max_hole: int
    pad: int
    n_inside: int
    n_seen: int
    crops: list | None = None

    @property
    def nbytes(self) -> int:
        return int(sum(a.nbytes for a in (self.kind, self.near_idx, self.near_src,
                                           self.small_idx, self.large_idx, self.band_idx,
                                           self.cstats, self.small)))

    def inside(self) -> np.ndarray:
        return self.kind >= SEEN


def _index(mask: np.ndarray) -> np.ndarray:
    """Flat indices of ``mask``, int32 where they fit."""
    idx = np.flatnonzero(mask)
    return idx.astype(np.int32) if mask.size < 2 ** 31 else idx


def hole_map(inside: np.ndarray, seen: np.ndarray, max_hole_texels: int, pad: int,
             band: np.ndarray | None = None) -> HoleMap:
    """Classify the texels of one rectangle (see HoleMap); ``seen`` must not be empty.
    Holes are 8-connected unseen regions inside the triangles. ``band`` (the padding
    band, when the caller has it) saves dilating ``inside`` again."""
    # the nearest-seen search (one cv2 call, the GIL released) beside the hole labelling
    nearest = thread_pool().submit(nearest_sources, seen)
    holes = inside & ~seen
    fill = np.zeros_like(holes)
    cstats, small = np.zeros((0, 5), np.int32), np.zeros(0, bool)
    if holes.any():
        n, lab, cstats, _ = cv2.connectedComponentsWithStats(holes.astype(np.uint8), 8)
        small = np.zeros(n, bool)
        small[1:] = cstats[1:, cv2.CC_STAT_AREA] <= max_hole_texels
        hole_idx = np.flatnonzero(holes)
        fill.reshape(-1)[hole_idx] = small[lab.reshape(-1)[hole_idx]]
    if band is None:
        band = cv2.dilate(inside.astype(np.uint8), np.ones((3, 3), np.uint8),
                          iterations=pad).astype(bool) & ~inside
    kind = np.zeros(inside.shape, np.uint8)
    kind[band] = BAND
    kind[seen] = SEEN
    kind[holes] = LARGE
    kind[fill] = SMALL
    q, src = nearest.result()
    to32 = (lambda a: a.astype(np.int32)) if inside.size < 2 ** 31 else (lambda a: a)
    return HoleMap(kind, to32(q), to32(src), _index(fill), _index(holes & ~fill),
                   _index(band), cstats, small, int(max_hole_texels), int(pad),
                   int(inside.sum()), int(seen.sum()))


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
    return fill_rect_mapped(color, info, max_hole_texels, unseen_rgb, pad, inpaint=inpaint)[0]


def fill_rect_mapped(color: np.ndarray, info: np.ndarray, max_hole_texels: int,
                     unseen_rgb: tuple[int, int, int] = (255, 0, 255), pad: int = 2, *,
                     inpaint=_inpaint_whole) -> tuple[FillStats, HoleMap | None]:
    """``fill_rect``, also returning its HoleMap (None when no texel was seen)."""
    inside = info[..., 2] > 127
    seen = inside & (color[..., 3] > 0)
    n_inside, n_seen = int(inside.sum()), int(seen.sum())
    if n_seen == 0:
        color[..., :3] = unseen_rgb
        color[..., 3] = 0
        return FillStats(n_inside, 0, 0, n_inside), None
    hm = hole_map(inside, seen, max_hole_texels, pad)
    rgba = np.ascontiguousarray(color).copy()
    flat = texels32(rgba).reshape(-1)
    flat[hm.near_idx] = flat[hm.near_src]
    kind = hm.kind
    fill = kind == SMALL
    if hm.small_idx.size:
        inpaint(rgba, fill, hm.cstats, hm.small)
    # RGB from the filled copy, alpha as it was; then opaque where filled or padded
    out = texels32(color)
    out[...] = (texels32(rgba) & RGB_MASK) | (out & ALPHA_MASK)
    out[fill | (kind == BAND)] |= ALPHA_MASK
    out[kind == LARGE] = rgb32(unseen_rgb)  # alpha 0
    return FillStats(n_inside, n_seen, int(hm.small_idx.size), int(hm.large_idx.size)), hm
