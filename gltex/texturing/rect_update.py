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
  from the others): only those triangles are resampled, in windows around clusters of
  them (``dirty_windows``), and hole filling is redone where it can change
  (``refill_changed``: what filling the whole rectangle gives, small holes whose
  surroundings did not change keep their texels; the work in proportion to the change:
  the kept HoleMap updated in crops around the texels whose seen state flipped, and only
  the texels recomputed whose inputs may differ, ``_refill_local``).
- "redo": anything else (size, triangles, texel coordinates): resampled whole.

Texels are 8-bit: scaling rounds, so a rectangle is resampled whole after
``MAX_APPROX_STEPS`` partial updates that scaled its remaining texels.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import cv2
import numpy as np

from gltex.texturing.holes import (
    ALPHA_MASK,
    BAND,
    INPAINT_RADIUS,
    INPAINT_REACH,
    LARGE,
    RGB_MASK,
    SEEN,
    SMALL,
    FillStats,
    HoleMap,
    fill_rect,
    hole_map,
    inpaint_jobs,
    rgb32,
    texels32,
    update_hole_map,
)

MAX_APPROX_STEPS = 2
PARTIAL_MAX_FRACTION = 0.5   # more dirty texel area than this: resample the whole rectangle
WINDOW_MARGIN = 16           # texels around the resampled triangles where filling is redone
WINDOW_TILE = 384            # tile side for splitting sparse clusters of dirty triangles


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
    holes: HoleMap | None = None  # how its hole filling treated each texel

    @property
    def nbytes(self) -> int:
        return int(sum(a.nbytes for a in (self.texel, self.gains, self.raw_color,
                                           self.raw_info, self.pixels, self.unseen))
                   + 16 * len(self.candidates)
                   + (self.holes.nbytes if self.holes is not None else 0))

    def gain_of(self, photos) -> np.ndarray:
        pos = {p: k for k, p in enumerate(self.photos)}
        return self.gains[[pos[p] for p in photos]]


def make_state(static, texel, candidates, primary, versions, gains, p, stats, raw_color,
               raw_info, pixels, approx_steps=0, holes: HoleMap | None = None) -> RectState:
    photos = tuple(sorted({i for c in candidates for i in c}))
    if holes is not None:
        unseen = holes.large_idx
    else:
        unseen = np.flatnonzero((raw_info[..., 2] > 127) & (pixels[..., 3] == 0))
    return RectState(static, texel, list(candidates), primary, list(versions), photos,
                     gains[list(photos)].copy() if photos else np.zeros((0, 3)),
                     p.page, p.x, p.y, stats, raw_color, raw_info, pixels,
                     unseen.astype(np.int64), approx_steps, holes)


# known texels farther than this from every hole texel do not enter its inpainting
# (Telea reads known texels within the radius and their image gradients, one further)
_INPAINT_DEPENDS = 2 * INPAINT_RADIUS + 1


def fill_mapped(color: np.ndarray, hm: HoleMap, unseen_rgb) -> None:
    """Fill ``color`` (h, w, 4) uint8, C-contiguous, in place as ``holes.fill_rect``
    does, from its HoleMap ``hm`` (``hole_map`` with the holes' components): each texel
    not seen takes the RGB of its nearest seen texel, the small holes are inpainted on
    crops around their clusters, then small holes and the padding band become opaque
    and large holes ``unseen_rgb`` with alpha 0. Only the texels not seen are touched
    (index lists, no copy of the rectangle)."""
    flat = texels32(color).reshape(-1)
    q = hm.near_idx
    flat[q] = (flat[hm.near_src] & RGB_MASK) | (flat[q] & ALPHA_MASK)
    if hm.small_idx.size:
        if hm.crops is None:
            hm.crops = _small_hole_clusters(hm.kind.shape, hm.cstats, hm.small)
        inpaint_jobs([(color[sl], color[sl], hm.kind[sl] == SMALL) for sl in hm.crops])
        flat[hm.small_idx] |= ALPHA_MASK
    flat[hm.band_idx] |= ALPHA_MASK
    flat[hm.large_idx] = rgb32(unseen_rgb)  # alpha 0


def fill_rect_fast(color: np.ndarray, info: np.ndarray, max_hole_texels: int,
                   unseen_rgb=(255, 0, 255), pad: int = 2, *, check: bool = False
                   ) -> tuple[FillStats, HoleMap | None]:
    """holes.fill_rect, the same texels, faster on large rectangles: the classification
    through index lists (``fill_mapped``) and inpainting on crops around the small holes
    (side by side on the thread pool) instead of the whole rectangle. ``color`` must be
    C-contiguous. Returns its stats and HoleMap (for ``refill_changed``). ``check``:
    also run fill_rect and assert equality (tests)."""
    if check:
        ref = color.copy()
        ref_stats = fill_rect(ref, info, max_hole_texels, unseen_rgb, pad=pad)
    inside = info[..., 2] > 127
    seen = inside & (color[..., 3] > 0)
    if not seen.any():
        n_inside = int(np.count_nonzero(inside))
        color[..., :3] = unseen_rgb
        color[..., 3] = 0
        stats, holes = FillStats(n_inside, 0, 0, n_inside), None
    else:
        holes = hole_map(inside, seen, max_hole_texels, pad)
        fill_mapped(color, holes, unseen_rgb)
        stats = FillStats(holes.n_inside, holes.n_seen, int(holes.small_idx.size),
                          int(holes.large_idx.size))
    if check:
        np.testing.assert_array_equal(color, ref)
        assert stats == ref_stats, (stats, ref_stats)
    return stats, holes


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


def dirty_windows(texel: np.ndarray, dirty: np.ndarray, width: int, height: int,
                  gap: int = 2 * WINDOW_MARGIN, tile: int = WINDOW_TILE
                  ) -> list[tuple[tuple[int, int, int, int], np.ndarray]]:
    """The dirty triangles in clusters: [(window, triangle indices)], each window the
    (x0, y0, x1, y1) texel bounds (exclusive ends) of its triangles grown by one texel,
    inside the rectangle; clusters are merged until no two windows come closer than
    ``gap`` texels (so the windows are disjoint and stay few). A cluster whose window is
    more than twice its triangles' boxes is split into tiles of ``tile`` texels (by
    triangle centroid; 0: never), whose windows may overlap."""
    idx = np.flatnonzero(dirty)
    if idx.size == 0:
        return []
    t = texel[idx]
    lo = np.floor(t.min(axis=1)).astype(np.int64) - 1
    hi = np.ceil(t.max(axis=1)).astype(np.int64) + 2
    lo = np.maximum(lo, 0)
    hi = np.minimum(hi, np.array([width, height]))
    boxes = [[int(lo[k, 0]), int(lo[k, 1]), int(hi[k, 0]), int(hi[k, 1]), [int(i)]]
             for k, i in enumerate(idx)]
    merged = True
    while merged and len(boxes) > 1:
        merged = False
        b = np.array([bx[:4] for bx in boxes], np.int64)
        out, used = [], np.zeros(len(boxes), bool)
        for k in range(len(boxes)):
            if used[k]:
                continue
            cur = boxes[k]
            used[k] = True
            grow = True
            while grow:
                grow = False
                near = (~used & (b[:, 0] < cur[2] + gap) & (b[:, 2] + gap > cur[0])
                        & (b[:, 1] < cur[3] + gap) & (b[:, 3] + gap > cur[1]))
                for j in np.flatnonzero(near):
                    used[j] = True
                    o = boxes[j]
                    cur = [min(cur[0], o[0]), min(cur[1], o[1]), max(cur[2], o[2]),
                           max(cur[3], o[3]), cur[4] + o[4]]
                    grow = merged = True
            out.append(cur)
        boxes = out
    out = []
    for x0, y0, x1, y1, tris in boxes:
        tris = np.array(sorted(tris), np.int64)
        pos = np.searchsorted(idx, tris)
        box_area = ((hi[pos] - lo[pos]).prod(axis=1)).sum()
        if tile and len(tris) > 1 and (x1 - x0) * (y1 - y0) > 2 * box_area:
            # a sparse cluster (a diagonal band, a ring): tiles of its triangles (by
            # centroid), each with its own window; windows may overlap then
            c = t[pos].mean(axis=1) // tile
            keys = c[:, 0] * (1 << 20) + c[:, 1]
            for key in np.unique(keys):
                sel = keys == key
                lo_k, hi_k = lo[pos[sel]].min(axis=0), hi[pos[sel]].max(axis=0)
                out.append(((int(lo_k[0]), int(lo_k[1]), int(hi_k[0]), int(hi_k[1])),
                            tris[sel]))
        else:
            out.append(((x0, y0, x1, y1), tris))
    return out


def composite(old: RectState, scale: np.ndarray, window, color, info
              ) -> tuple[np.ndarray, np.ndarray]:
    """The new raw output: the old one (RGB scaled) with the texels that the resampled
    triangles cover (``color``/``info`` of ``window``) replaced. ``window``, ``color``
    and ``info`` may also be lists (one per window)."""
    if isinstance(color, np.ndarray):
        windows, colors, infos = [window], [color], [info]
    else:
        windows, colors, infos = list(window), list(color), list(info)
    raw_color = scaled(old.raw_color, scale)
    if raw_color is old.raw_color:
        raw_color = raw_color.copy()
    raw_info = old.raw_info.copy()
    color32, info32 = texels32(raw_color), texels32(raw_info)
    for (x0, y0, x1, y1), c, i in zip(windows, colors, infos):
        cover = i[..., 2] > 127
        np.copyto(color32[y0:y1, x0:x1], texels32(c), where=cover)
        np.copyto(info32[y0:y1, x0:x1], texels32(i), where=cover)
    return raw_color, raw_info


def _small_hole_clusters(fill_shape, cstats: np.ndarray, small: np.ndarray):
    """Crops (slices) of the clusters of small holes: holes closer than the inpainting's
    reach share one, each with that reach as margin (disjoint)."""
    h, w = fill_shape
    r = INPAINT_REACH
    ids = np.flatnonzero(small)
    if ids.size == 0:
        return []
    x0 = cstats[ids, cv2.CC_STAT_LEFT]
    y0 = cstats[ids, cv2.CC_STAT_TOP]
    x1 = x0 + cstats[ids, cv2.CC_STAT_WIDTH]
    y1 = y0 + cstats[ids, cv2.CC_STAT_HEIGHT]
    texel = np.stack([np.stack([x0, y0], 1), np.stack([x1 - 2, y1 - 2], 1),
                      np.stack([x0, y1 - 2], 1)], 1).astype(np.float64)
    out = []
    for (cx0, cy0, cx1, cy1), _ in dirty_windows(texel, np.ones(len(ids), bool), w, h,
                                                 gap=2 * r, tile=0):
        out.append(np.s_[max(0, cy0 - r):min(h, cy1 + r), max(0, cx0 - r):min(w, cx1 + r)])
    return out


def _scaled_texels(pixels: np.ndarray, scale: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """The texels at flat indices ``idx`` of ``pixels`` (h, w, 4), RGB times ``scale``
    (``scaled``'s rounding), as uint32."""
    texels = np.ascontiguousarray(pixels.reshape(-1, 4)[idx])
    if not np.all(scale == 1.0):
        lut = scale_lut(scale)[0]
        texels = np.ascontiguousarray(np.stack([lut[texels[:, c], c] for c in range(4)], 1))
    return texels.view(np.uint32).reshape(-1)


def refill_changed(old: RectState, scale: np.ndarray, raw_color: np.ndarray,
                   raw_info: np.ndarray, max_hole: int, unseen_rgb, pad: int,
                   windows: list | None = None) -> tuple[np.ndarray, FillStats, HoleMap] | None:
    """Hole filling of the new raw output (``composite``'s) with the old filled texels
    (RGB scaled) where it gives the same: what ``fill_rect_fast`` gives for the whole
    rectangle (pixels, stats and HoleMap), without inpainting again the clusters of
    small holes whose inputs did not change. ``windows``: the (x0, y0, x1, y1) windows
    outside which the raw output is the old one (RGB scaled), None = anywhere. None when
    the triangles' footprint changed (then fill it whole).

    Exact everywhere a full fill is: the nearest-seen colour of every texel outside the
    triangles and the hole classification (by area) are the whole rectangle's (the old
    HoleMap's when no texel's seen state changed, else classified again); a cluster of
    small holes (``_small_hole_clusters``' crops: holes closer than the inpainting's reach
    share one, with that reach as margin) is inpainted again when anything its
    inpainting reads changed: the colour of a known texel within ``_INPAINT_DEPENDS``
    texels of its holes (seen or outside the triangles: compared with the old filled
    texel scaled; in a large hole: its nearest seen colour, compared with the old one
    scaled) or which texels are small holes. The other clusters keep their old texels
    scaled, as reused rectangles do.
    """
    h, w = raw_info.shape[:2]
    old_map = old.holes
    if old_map is None or old_map.max_hole != max_hole or old_map.pad != pad:
        old_map = _map_of(old.raw_color, old.raw_info, max_hole, pad)
        if old_map is None:
            return None
    old_kind = old_map.kind
    # the footprint and the seen texels can only have changed inside the windows
    changed = []  # flat indices of texels whose seen state flipped
    for x0, y0, x1, y1 in (windows if windows is not None else [(0, 0, w, h)]):
        k = old_kind[y0:y1, x0:x1]
        inside = raw_info[y0:y1, x0:x1, 2] > 127
        if not np.array_equal(inside, k >= SEEN):
            return None
        ys, xs = np.nonzero((inside & (raw_color[y0:y1, x0:x1, 3] > 0)) != (k == SEEN))
        if ys.size:
            changed.append((ys + y0) * w + (xs + x0))
    whole = False
    if changed:
        inside = old_map.inside()
        seen = inside & (raw_color[..., 3] > 0)
        if not seen.any():
            return None
        new_map = update_hole_map(old_map, seen, np.unique(np.concatenate(changed)))
        if new_map is None:  # the change reaches far: classify the whole rectangle
            new_map = hole_map(inside, seen, max_hole, pad, band=old_kind == BAND)
            whole = True
    else:
        new_map = old_map
    if new_map.crops is None:
        new_map.crops = _small_hole_clusters((h, w), new_map.cstats, new_map.small)
    if whole or windows is None:
        pixels = _refill_everywhere(old, old_map, new_map, scale, raw_color, unseen_rgb)
    else:
        pixels = _refill_local(old, old_map, new_map, scale, raw_color, unseen_rgb, windows)
    stats = FillStats(new_map.n_inside, new_map.n_seen, int(new_map.small_idx.size),
                      int(new_map.large_idx.size))
    return pixels, stats, new_map


def _cluster_changed(old: RectState, old_map: HoleMap, kind: np.ndarray, sl, near_c,
                     scale: np.ndarray) -> bool:
    """Whether inpainting the cluster of small holes in crop ``sl`` reads anything other
    than it did: which texels are small holes, or the colour of a known texel near them
    (``near_c``: the crop's nearest-filled texels, uint32; the old ones are the old
    filled texels scaled, except in large holes, marked unseen, where they are the old
    nearest seen colours, scaled)."""
    w = kind.shape[1]
    fill_c = kind[sl] == SMALL
    if not np.array_equal(fill_c, old_map.kind[sl] == SMALL):
        return True
    reach = np.ones((2 * _INPAINT_DEPENDS + 1,) * 2, np.uint8)
    known = (cv2.dilate(fill_c.view(np.uint8), reach) > 0) & ~fill_c
    scaling = not np.all(scale == 1.0)
    lut = scale_lut(scale)
    old_c = cv2.LUT(np.ascontiguousarray(old.pixels[sl]), lut) if scaling else old.pixels[sl]
    old32 = texels32(np.ascontiguousarray(old_c)).copy()
    ys, xs = np.nonzero(known & (old_map.kind[sl] == LARGE))
    if ys.size:
        flat_idx = (ys + sl[0].start) * w + (xs + sl[1].start)
        src = old_map.near_src[np.searchsorted(old_map.near_idx, flat_idx)]
        old_raw = texels32(np.ascontiguousarray(old.raw_color)).reshape(-1)
        near_old = np.ascontiguousarray(old_raw[src]).view(np.uint8).reshape(1, -1, 4)
        if scaling:
            near_old = cv2.LUT(near_old, lut)
        old32[ys, xs] = np.ascontiguousarray(near_old).view(np.uint32).reshape(-1)
    return bool(np.any(((near_c ^ old32) & RGB_MASK).astype(bool) & known))


def _refill_everywhere(old, old_map, new_map, scale, raw_color, unseen_rgb) -> np.ndarray:
    """refill_changed's texels computed over the whole rectangle (every texel from the
    new HoleMap, every cluster of small holes checked), with one rectangle-sized array
    (the result: fresh page-sized arrays cost their page faults)."""
    h, w = raw_color.shape[:2]
    kind = new_map.kind
    flat = texels32(np.ascontiguousarray(raw_color)).reshape(-1)
    out = flat.copy()
    q = new_map.near_idx
    # nearest seen RGB, own alpha (as holes.fill_rect composes after inpainting)
    out[q] = (flat[new_map.near_src] & RGB_MASK) | (flat[q] & ALPHA_MASK)
    # small holes: the old texels scaled, opaque (inpainted again below where changed)
    out[new_map.small_idx] = _scaled_texels(old.pixels, scale, new_map.small_idx) | ALPHA_MASK
    out[new_map.band_idx] |= ALPHA_MASK
    out[new_map.large_idx] = rgb32(unseen_rgb)  # alpha 0
    pixels = out.view(np.uint8).reshape(h, w, 4)
    redo = []
    for sl in new_map.crops:
        near_c = _nearest_crop(flat, new_map, sl)
        if _cluster_changed(old, old_map, kind, sl, near_c, scale):
            redo.append((pixels[sl], _texels4(near_c), kind[sl] == SMALL))
    inpaint_jobs(redo)
    return pixels


def _texels4(texels: np.ndarray) -> np.ndarray:
    """(h, w, 4) uint8 view of (h, w) uint32 texels (``holes.texels32``' layout)."""
    return texels.view(np.uint8).reshape(*texels.shape, 4)


def _nearest_crop(raw32: np.ndarray, hm: HoleMap, sl) -> np.ndarray:
    """(crop h, crop w) uint32: the nearest-filled texels (``HoleMap.nearest_filled``) of
    the crop ``sl`` only, from the flat raw texels ``raw32``."""
    h, w = hm.kind.shape
    y0, y1, x0, x1 = sl[0].start, sl[0].stop, sl[1].start, sl[1].stop
    crop = raw32.reshape(h, w)[sl].copy()
    a, b = np.searchsorted(hm.near_idx, [y0 * w, y1 * w])
    idx = hm.near_idx[a:b].astype(np.int64)
    ys, xs = np.divmod(idx, w)
    sel = (xs >= x0) & (xs < x1)
    crop[ys[sel] - y0, xs[sel] - x0] = raw32[hm.near_src[a:b][sel]]
    return crop


def _refill_local(old, old_map, new_map, scale, raw_color, unseen_rgb, windows
                  ) -> np.ndarray:
    """refill_changed's texels with work in proportion to the change: the old filled
    texels (RGB scaled, marked ones kept) with those recomputed whose inputs may differ:
    the texels of the windows, those whose nearest seen texel lies in a window or was
    searched again, those whose kind changed; and the clusters of small holes among
    them inpainted again when what they read changed (``_cluster_changed``)."""
    h, w = raw_color.shape[:2]
    kind = new_map.kind
    raw32 = texels32(np.ascontiguousarray(raw_color)).reshape(-1)
    pixels = scaled(old.pixels, scale, old_map.large_idx)
    if pixels is old.pixels:
        pixels = old.pixels.copy()
    out = texels32(pixels).reshape(-1)
    touched = np.zeros((h, w), bool)
    sy, sx = np.divmod(new_map.near_src, w)
    for x0, y0, x1, y1 in windows:
        touched[y0:y1, x0:x1] = True
        hit = (sy >= y0) & (sy < y1) & (sx >= x0) & (sx < x1)
        touched.reshape(-1)[new_map.near_idx[hit]] = True
    if new_map is not old_map:
        touched |= kind != old_map.kind
        if new_map.researched is not None:
            touched.reshape(-1)[new_map.researched] = True
    idx = np.flatnonzero(touched)
    k = kind.reshape(-1)[idx]
    vals = raw32[idx]
    unseen = k != SEEN
    q = idx[unseen]
    src = new_map.near_src[np.searchsorted(new_map.near_idx, q)]
    vals[unseen] = (raw32[src] & RGB_MASK) | (vals[unseen] & ALPHA_MASK)
    vals[(k == BAND)] |= ALPHA_MASK
    small = k == SMALL
    vals[small] = out[idx[small]] | ALPHA_MASK  # inpainted again below where changed
    vals[k == LARGE] = rgb32(unseen_rgb)  # alpha 0
    out[idx] = vals
    redo = []
    for sl in new_map.crops:
        if not touched[sl].any():
            continue  # nothing it reads changed
        near_c = _nearest_crop(raw32, new_map, sl)
        if _cluster_changed(old, old_map, kind, sl, near_c, scale):
            redo.append((pixels[sl], _texels4(near_c), kind[sl] == SMALL))
    inpaint_jobs(redo)
    return pixels


def _map_of(raw_color: np.ndarray, raw_info: np.ndarray, max_hole: int, pad: int
            ) -> HoleMap | None:
    """The HoleMap that filling this raw output makes (None: nothing seen)."""
    inside = raw_info[..., 2] > 127
    seen = inside & (raw_color[..., 3] > 0)
    return hole_map(inside, seen, max_hole, pad) if seen.any() else None


def moved(state: RectState, p) -> RectState:
    """The same state at the rectangle's new place."""
    return dataclasses.replace(state, page=p.page, x=p.x, y=p.y)
