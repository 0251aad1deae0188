"""Keeping one texture rectangle (façade or chart) up to date across layouts.

A ``RectState`` remembers what a rectangle's texels were made from: its triangles and
their texel coordinates (rectangle frame: texel (0, 0) at its top-left), per triangle
the candidate photos, the anchor photo and those photos' pose versions, the gains of
its photos, the raw resampling output (colour + info, before hole filling) and the
filled texels. ``decide`` compares it with a new layout:

- "reuse": nothing its texels depend on changed, except the gains of its photos by one
  common factor per channel (within the tolerance): the filled texels are scaled.
- "partial": the same triangles at the same texel coordinates, but some triangles'
  inputs changed (candidates, anchor, a candidate photo moved, its gain moved apart
  from the others): only those triangles are resampled, in a window around them, and
  hole filling is redone in that window when the result provably equals filling the
  whole rectangle (``refill_window``), else over the whole rectangle.
- "redo": anything else (size, triangles, texel coordinates): resampled whole.

Texels are 8-bit: scaling rounds, so a rectangle is resampled whole after
``MAX_APPROX_STEPS`` partial updates that scaled its remaining texels.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import cv2
import numpy as np

from gltex.texture.holes import FillStats, fill_rect

MAX_APPROX_STEPS = 2
PARTIAL_MAX_FRACTION = 0.5   # more dirty texel area than this: resample the whole rectangle
WINDOW_MARGIN = 16           # texels around the resampled triangles where filling is redone


@dataclass
class RectState:
    """A rectangle as made (see the module docstring); arrays in the rectangle frame."""

    static: tuple                 # (width, height, faces bytes, resample options)
    texel: np.ndarray             # (k, 3, 2) texel coordinates of its triangles
    candidates: list              # k tuples of photo indices
    primary: np.ndarray | None    # (k,) anchor photo or -1
    versions: list                # k tuples: pose versions of the candidates
    photos: tuple                 # every photo its triangles may sample
    gains: np.ndarray             # (len(photos), 3) their gains when made
    page: int
    x: int
    y: int
    stats: FillStats
    raw_color: np.ndarray         # (h, w, 4) uint8 resampling output
    raw_info: np.ndarray          # (h, w, 4) uint8
    pixels: np.ndarray            # (h, w, 4) uint8 after hole filling
    unseen: np.ndarray            # flat indices of texels marked unseen
    approx_steps: int = 0

    @property
    def nbytes(self) -> int:
        return int(sum(a.nbytes for a in (self.texel, self.gains, self.raw_color,
                                           self.raw_info, self.pixels, self.unseen))
                   + 16 * len(self.candidates))

    def gain_of(self, photos) -> np.ndarray:
        pos = {p: k for k, p in enumerate(self.photos)}
        return self.gains[[pos[p] for p in photos]]


def make_state(static, texel, candidates, primary, versions, gains, p, stats, raw_color,
               raw_info, pixels, approx_steps=0) -> RectState:
    photos = tuple(sorted({i for c in candidates for i in c}))
    unseen = np.flatnonzero((raw_info[..., 2] > 127) & (pixels[..., 3] == 0))
    return RectState(static, texel, list(candidates), primary, list(versions), photos,
                     gains[list(photos)].copy() if photos else np.zeros((0, 3)),
                     p.page, p.x, p.y, stats, raw_color, raw_info, pixels,
                     unseen.astype(np.int64), approx_steps)


def scale_lut(scale: np.ndarray) -> np.ndarray:
    """(1, 256, 4) uint8 LUT multiplying RGB by ``scale`` (3,), alpha unchanged."""
    lut = np.empty((1, 256, 4), np.uint8)
    levels = np.arange(256, dtype=np.float64)
    for c in range(3):
        lut[0, :, c] = np.clip(np.rint(levels * scale[c]), 0, 255)
    lut[0, :, 3] = levels
    return lut


def scaled(image: np.ndarray, scale: np.ndarray, keep: np.ndarray | None = None
           ) -> np.ndarray:
    """``image`` (h, w, 4) with RGB times ``scale``; flat indices ``keep`` unchanged."""
    if np.all(scale == 1.0):
        return image
    out = cv2.LUT(image, scale_lut(scale))
    if keep is not None and keep.size:
        out.reshape(-1, 4)[keep] = image.reshape(-1, 4)[keep]
    return out


@dataclass(frozen=True)
class Decision:
    """kind: "reuse" | "partial" | "redo"; scale (3,) for the kept texels; dirty (k,)
    bool triangles to resample (partial); reason: why not plain reuse."""

    kind: str
    scale: np.ndarray | None = None
    dirty: np.ndarray | None = None
    reason: str = ""


def decide(old: RectState | None, static, texel, candidates, primary, versions,
           gains: np.ndarray, tolerance: float) -> Decision:
    """How to bring ``old`` to the new layout's inputs for the same rectangle."""
    if old is None:
        return Decision("redo", reason="new rectangle")
    if old.static != static:
        names = ("size", "size", "triangles", "options")
        return Decision("redo", reason="changed " + ", ".join(sorted(
            {n for n, a, b in zip(names, old.static, static) if a != b})))
    if texel.shape != old.texel.shape or np.abs(texel - old.texel).max(initial=0) > 1e-6:
        return Decision("redo", reason="changed texel coordinates")
    k = len(candidates)
    why = set()
    dirty = np.array([candidates[i] != old.candidates[i] for i in range(k)], bool)
    if dirty.any():
        why.add("candidates")
    moved_photo = np.array([versions[i] != old.versions[i] and not dirty[i]
                            for i in range(k)], bool)
    if moved_photo.any():
        why.add("a candidate photo moved")
    dirty |= moved_photo
    if primary is not None or old.primary is not None:
        if primary is None or old.primary is None:
            dirty[:] = True
        else:
            moved = np.asarray(primary) != np.asarray(old.primary)
            if moved.any():
                why.add("anchors")
            dirty |= moved
    # gains: one common factor per channel for the photos of the clean triangles
    clean_photos = sorted({i for c, d in zip(candidates, dirty) if not d for i in c})
    scale = np.ones(3)
    if clean_photos:
        ratio = gains[clean_photos] / old.gain_of(clean_photos)
        if np.abs(ratio - 1.0).max() > 1e-12:
            scale = np.exp(np.median(np.log(ratio), axis=0))
            off = np.abs(ratio / scale - 1.0).max(axis=1) > 0.5 * tolerance
            if off.any():
                bad = {p for p, o in zip(clean_photos, off) if o}
                why.add("uneven gain changes")
                dirty |= np.array([bool(bad & set(c)) for c in candidates], bool)
    if not dirty.any():
        return Decision("reuse", scale=scale)
    reason = "changed " + ", ".join(sorted(why))
    if old.approx_steps >= MAX_APPROX_STEPS and not np.all(scale == 1.0):
        return Decision("redo", reason=reason + " (rounding budget spent)")
    e1, e2 = texel[:, 1] - texel[:, 0], texel[:, 2] - texel[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    if area[dirty].sum() > PARTIAL_MAX_FRACTION * max(area.sum(), 1e-9):
        return Decision("redo", reason=reason)
    return Decision("partial", scale=scale, dirty=dirty, reason=reason)


def dirty_window(texel: np.ndarray, dirty: np.ndarray, width: int, height: int
                 ) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1) texel bounds (exclusive ends) of the dirty triangles, grown by
    one texel, inside the rectangle."""
    t = texel[dirty].reshape(-1, 2)
    x0, y0 = np.floor(t.min(axis=0)).astype(int) - 1
    x1, y1 = np.ceil(t.max(axis=0)).astype(int) + 2
    return max(0, x0), max(0, y0), min(width, x1), min(height, y1)


def composite(old: RectState, scale: np.ndarray, window, color: np.ndarray,
              info: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The new raw output: the old one (RGB scaled) with the texels that the resampled
    triangles cover (``color``/``info`` of ``window``) replaced."""
    raw_color = scaled(old.raw_color, scale).copy()
    raw_info = old.raw_info.copy()
    x0, y0, x1, y1 = window
    cover = info[..., 2] > 127
    raw_color[y0:y1, x0:x1][cover] = color[cover]
    raw_info[y0:y1, x0:x1][cover] = info[cover]
    return raw_color, raw_info


def _counts(raw_color, raw_info, pixels) -> np.ndarray:
    inside = raw_info[..., 2] > 127
    seen = inside & (raw_color[..., 3] > 0)
    filled = inside & ~seen & (pixels[..., 3] == 255)
    unseen = inside & (pixels[..., 3] == 0)
    return np.array([inside.sum(), seen.sum(), filled.sum(), unseen.sum()], np.int64)


def refill_window(old: RectState, scale: np.ndarray, raw_color: np.ndarray,
                  raw_info: np.ndarray, window, max_hole: int, unseen_rgb, pad: int
                  ) -> tuple[np.ndarray, FillStats] | None:
    """Hole filling of the new raw output redone around ``window`` only; None when that
    could differ from filling the whole rectangle (a hole reaching the margin, a texel
    outside the triangles whose nearest seen texel may lie beyond it).

    Filling reads: holes (8-connected unseen texels inside triangles) are classified by
    area and inpainted from texels within 3 of them; texels outside the triangles take
    the nearest seen colour. With core = window + M and work area = core + M (M =
    WINDOW_MARGIN), the work area's fill equals the whole rectangle's on the core and on
    every hole touching it, when no such hole reaches the work area's edge, every texel
    outside the triangles in the core has a seen texel within M in the work area, and no
    texel outside the triangles beyond the core was M or more from a seen texel before
    (its nearest seen texel could have been changed by the window).
    """
    h, w = raw_color.shape[:2]
    m = WINDOW_MARGIN
    x0, y0, x1, y1 = window
    cx0, cy0, cx1, cy1 = max(0, x0 - m), max(0, y0 - m), min(w, x1 + m), min(h, y1 + m)
    wx0, wy0, wx1, wy1 = max(0, cx0 - m), max(0, cy0 - m), min(w, cx1 + m), min(h, cy1 + m)
    # old texels outside the triangles far from any seen texel, beyond the core
    inside_all = old.raw_info[..., 2] > 127
    outside_all = ~inside_all
    if outside_all.any():
        seen_old = inside_all & (old.raw_color[..., 3] > 0)
        dist = cv2.distanceTransform((~seen_old).astype(np.uint8), cv2.DIST_L2, 3)
        far = outside_all & (dist >= m - 1)
        far[cy0:cy1, cx0:cx1] = False
        if far.any():
            return None
    sl = np.s_[wy0:wy1, wx0:wx1]
    color = raw_color[sl].copy()
    info = raw_info[sl]
    inside = info[..., 2] > 127
    seen = inside & (color[..., 3] > 0)
    holes = inside & ~seen
    core = np.zeros(inside.shape, bool)
    core[cy0 - wy0:cy1 - wy0, cx0 - wx0:cx1 - wx0] = True
    paste = core.copy()
    if holes.any():
        n, lab = cv2.connectedComponents(holes.astype(np.uint8), connectivity=8)
        touching = np.unique(lab[core & holes])
        touching = touching[touching > 0]
        if touching.size:
            edge = np.zeros(inside.shape, bool)  # work-area edges inside the rectangle
            if wx0 > 0:
                edge[:, 0] = True
            if wy0 > 0:
                edge[0, :] = True
            if wx1 < w:
                edge[:, -1] = True
            if wy1 < h:
                edge[-1, :] = True
            if np.isin(lab[edge], touching).any():
                return None
            paste |= np.isin(lab, touching)
    if seen.any():
        outside_core = core & ~inside
        if outside_core.any():
            d = cv2.distanceTransform((~seen).astype(np.uint8), cv2.DIST_L2, 3)
            if d[outside_core].max() >= m - 1:
                return None
    elif (core & ~inside).any():
        return None
    fill_rect(color, info, max_hole, unseen_rgb, pad=pad)
    pixels = scaled(old.pixels, scale, old.unseen).copy()
    region = pixels[sl]
    before = _counts(old.raw_color[sl][paste], old.raw_info[sl][paste], region[paste])
    region[paste] = color[paste]
    after = _counts(raw_color[sl][paste], raw_info[sl][paste], region[paste])
    s = old.stats
    total = np.array([s.inside, s.seen, s.filled, s.unseen]) - before + after
    return pixels, FillStats(*(int(v) for v in total))


def moved(state: RectState, p) -> RectState:
    """The same state at the rectangle's new place."""
    return dataclasses.replace(state, page=p.page, x=p.x, y=p.y)
