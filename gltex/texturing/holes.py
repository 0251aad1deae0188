"""Hole filling and edge padding of texture pages (seed 000, 3.5: small holes
interpolated, large unseen areas kept marked).

``fill_rect`` fills one rectangle (the reference); ``fill_page`` fills every rectangle of
a page at once with the same texels (one-shot runs); ``hole_map`` / ``update_hole_map``
keep how a rectangle was filled so that a re-texture refills only what changed
(``gltex.texturing.rect_update``)."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from gltex.texturing.threads import thread_pool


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


def nearest_sources(valid: np.ndarray, with_distance: bool = False):
    """(texels, sources[, distances]): flat (row-major) indices of every texel not
    ``valid`` and of the valid texel nearest to each (distance transform labels, cv2's
    3x3 L2 mask, whose distances (texels, float32) it also returns when asked). Empty
    when every texel or none is valid."""
    if valid.all() or not valid.any():
        empty = np.zeros(0, np.int64)
        return (empty, empty, np.zeros(0, np.float32)) if with_distance else (empty, empty)
    invalid = ~valid
    dist, lab = cv2.distanceTransformWithLabels(invalid.astype(np.uint8), cv2.DIST_L2, 3,
                                                labelType=cv2.DIST_LABEL_PIXEL)
    src = np.flatnonzero(valid)  # row-major, matching the label numbering
    q = np.flatnonzero(invalid)
    out = (q, src[lab.reshape(-1)[q].astype(np.int64) - 1])
    return out + (dist.reshape(-1)[q],) if with_distance else out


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
    of every texel not SEEN and of the SEEN texel whose colour it takes (the nearest);
    near_dist: its distance (texels, cv2's 3x3 L2 chamfer).
    small_idx, large_idx, band_idx: flat indices of those kinds. cstats / small: the
    holes' connected components (cv2 stats) and which are small. crops: slices of the
    clusters of small holes, set by whoever inpaints on crops (None: not yet).
    n_inside, n_seen: texels inside the triangles and seen. researched: in a map that
    ``update_hole_map`` made, the flat indices of the texels whose nearest seen texel it
    searched again (any other texel's is the old map's, or the texel's seen state
    flipped).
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
    near_dist: np.ndarray | None = None
    crops: list | None = None
    researched: np.ndarray | None = None  # update_hole_map: texels searched again

    @property
    def nbytes(self) -> int:
        return int(sum(a.nbytes for a in (self.kind, self.near_idx, self.near_src,
                                           self.small_idx, self.large_idx, self.band_idx,
                                           self.cstats, self.small))
                   + (self.near_dist.nbytes if self.near_dist is not None else 0))

    def inside(self) -> np.ndarray:
        """(h, w) bool: inside the triangles."""
        return self.kind >= SEEN

    def nearest_filled(self, color: np.ndarray) -> np.ndarray:
        """Contiguous copy of ``color`` (h, w, 4) in which every texel not SEEN takes the
        whole texel (RGB and alpha) of its nearest seen texel: what inpainting starts
        from."""
        out = np.ascontiguousarray(color).copy()
        flat = texels32(out).reshape(-1)
        flat[self.near_idx] = flat[self.near_src]
        return out


def _narrow(idx: np.ndarray, size: int) -> np.ndarray:
    """Flat indices into an array of ``size`` elements as int32 where they fit."""
    return idx.astype(np.int32) if size < 2 ** 31 else idx


def _index(mask: np.ndarray) -> np.ndarray:
    """Flat indices of ``mask``, int32 where they fit."""
    return _narrow(np.flatnonzero(mask), mask.size)


INLINE_TEXELS = 16384  # rectangles up to this size search nearest colours on this thread


def hole_components(holes: np.ndarray):
    """cv2.connectedComponentsWithStats(holes, 8) (labels, stats): with 16-bit labels
    while they fit (several times faster; cv2 raises when they would overflow: then
    32-bit ones, the same labels)."""
    img = holes.view(np.uint8) if holes.dtype == bool else holes
    try:
        n, lab, st, _ = cv2.connectedComponentsWithStats(img, 8, ltype=cv2.CV_16U)
    except cv2.error:
        n, lab, st, _ = cv2.connectedComponentsWithStats(img, 8, ltype=cv2.CV_32S)
    return n, lab, st


def hole_map(inside: np.ndarray, seen: np.ndarray, max_hole_texels: int, pad: int,
             band: np.ndarray | None = None, *, components: bool = True) -> HoleMap:
    """Classify the texels of one rectangle (see HoleMap); ``seen`` must not be empty.
    Holes are 8-connected unseen regions inside the triangles. ``band`` (the padding
    band, when the caller has it) saves dilating ``inside`` again. ``components=False``:
    when all the holes together are small, they are all small holes and are not labelled
    (``cstats`` / ``small`` empty; the kinds are the same), what a one-shot fill needs.
    The work is per texel only in cv2 calls and index lists (no whole-rectangle masks
    assigned by boolean indexing)."""
    # the nearest-seen search (one cv2 call, the GIL released) beside the hole labelling;
    # on a small rectangle handing it to a thread costs more than it saves
    inline = inside.size <= INLINE_TEXELS
    nearest = None if inline else thread_pool().submit(nearest_sources, seen, True)
    inside8, seen8 = inside.view(np.uint8), seen.view(np.uint8)
    holes8 = cv2.subtract(inside8, seen8)  # seen lies inside
    hole_idx = np.flatnonzero(holes8)
    cstats, small = np.zeros((0, 5), np.int32), np.zeros(0, bool)
    fill_h = np.zeros(hole_idx.size, bool)  # which holes are small
    if hole_idx.size and not components and hole_idx.size <= max_hole_texels:
        fill_h[:] = True  # every component is at most as large as all of them together
    elif hole_idx.size:
        n, lab, cstats = hole_components(holes8)
        small = np.zeros(n, bool)
        small[1:] = cstats[1:, cv2.CC_STAT_AREA] <= max_hole_texels
        fill_h = small[lab.reshape(-1)[hole_idx]]
    if band is None:
        band8 = cv2.subtract(cv2.dilate(inside8, np.ones((3, 3), np.uint8),
                                        iterations=pad), inside8)
    else:
        band8 = band.view(np.uint8) if band.dtype == bool else band
    # FAR 0, BAND 1, SEEN 2, LARGE 4 by addition; SMALL 3 on the small holes below
    kind = cv2.add(cv2.add(band8, cv2.add(seen8, seen8)), cv2.multiply(holes8, 4))
    small_idx, large_idx = hole_idx[fill_h], hole_idx[~fill_h]
    kind.reshape(-1)[small_idx] = SMALL
    q, src, dist = nearest_sources(seen, True) if inline else nearest.result()
    size = inside.size
    return HoleMap(kind, _narrow(q, size), _narrow(src, size), _narrow(small_idx, size),
                   _narrow(large_idx, size), _index(band8.view(bool)), cstats, small,
                   int(max_hole_texels), int(pad), int(cv2.countNonZero(inside8)),
                   int(cv2.countNonZero(seen8)), dist)


_CHAMFER_STEP = 0.955  # cv2's 3x3 L2 mask: the cheapest step, so a path of length d
# stays within d / 0.955 texels (Chebyshev) of where it ends
_LOCAL_MAX_FRACTION = 0.25  # update locally only while the crops stay this small


def _grown(box, margin: int, shape) -> tuple[int, int, int, int]:
    y0, y1, x0, x1 = box
    h, w = shape
    return max(0, y0 - margin), min(h, y1 + margin), max(0, x0 - margin), min(w, x1 + margin)


def _inside_crop(y0, y1, x0, x1, crop, shape) -> np.ndarray:
    """Whether the boxes [y0, y1) x [x0, x1) (arrays) lie in ``crop`` away from its
    sides, a side that is the rectangle's own border counting as far."""
    cy0, cy1, cx0, cx1 = crop
    h, w = shape
    return (((y0 > cy0) | (cy0 == 0)) & ((y1 < cy1) | (cy1 == h))
            & ((x0 > cx0) | (cx0 == 0)) & ((x1 < cx1) | (cx1 == w)))


_CLUSTER_CELL = 64  # texels: changes in cells that touch form one cluster


def update_hole_map(old: HoleMap, seen: np.ndarray, changed: np.ndarray
                    ) -> HoleMap | None:
    """``hole_map(inside, seen, ...)`` for the same footprint as ``old`` after the seen
    state of the texels ``changed`` (flat indices) flipped, computed on crops around
    clusters of them (cells of ``_CLUSTER_CELL`` texels that touch): the holes'
    components and the nearest-seen search are redone in crops that hold everything
    they depend on (each component touching a change lies inside a crop; each texel
    whose nearest seen texel may change has its whole search distance, in cv2's chamfer
    metric, inside one), else a crop grows. The same map as ``hole_map``, cv2's
    tie-breaking included (tests/test_hole_map.py checks it against fresh maps on
    random rectangles); None when a crop would exceed a quarter of the rectangle
    (classify it whole then)."""
    h, w = old.kind.shape
    if changed.size == 0 or old.near_dist is None:
        return None
    shape, limit = (h, w), _LOCAL_MAX_FRACTION * h * w
    cy, cx = np.divmod(changed.astype(np.int64), w)
    cells = np.zeros((-(-h // _CLUSTER_CELL), -(-w // _CLUSTER_CELL)), np.uint8)
    cells[cy // _CLUSTER_CELL, cx // _CLUSTER_CELL] = 1
    n_clusters, cell_lab = cv2.connectedComponents(cells, connectivity=8)
    cluster = cell_lab[cy // _CLUSTER_CELL, cx // _CLUSTER_CELL]
    boxes = []
    for c in range(1, n_clusters):
        sel = cluster == c
        boxes.append((int(cy[sel].min()), int(cy[sel].max()) + 1, int(cx[sel].min()),
                      int(cx[sel].max()) + 1))
    inside = old.inside()
    kind = old.kind.copy()
    flat_kind = kind.reshape(-1)
    now_seen = seen.reshape(-1)[changed]
    flat_kind[changed[now_seen]] = SEEN
    # 1. holes: the components touching a change (its box grown by one: 8-connectivity),
    # classified in a crop that holds each of them whole
    old_small = old.cstats[old.small]
    drop = np.zeros(len(old_small), bool)
    found = []
    for box in boxes:
        got = _components_near(inside, seen, _grown(box, 1, shape), old.max_hole, limit)
        if got is None:
            return None
        crop, lab, holes, affected, small_lab, whole_small = got
        y0, y1, x0, x1 = crop
        region = kind[y0:y1, x0:x1]
        mine = affected[lab] & holes
        region[mine] = np.where(small_lab[lab[mine]], SMALL, LARGE)
        oy0, ox0 = old_small[:, cv2.CC_STAT_TOP], old_small[:, cv2.CC_STAT_LEFT]
        drop |= _inside_crop(oy0, oy0 + old_small[:, cv2.CC_STAT_HEIGHT], ox0,
                             ox0 + old_small[:, cv2.CC_STAT_WIDTH], crop, shape)
        found.append(whole_small)
    # the small components: the old ones no crop holds, and each crop's (once)
    stats = np.concatenate([old_small[~drop]] + found).astype(np.int32)
    stats = np.unique(stats, axis=0) if len(stats) else stats.reshape(0, 5)
    # 2. nearest seen texels: where a change may be nearer than the old nearest, or the
    # old nearest is gone (Chebyshev distance to the change's box, chamfer bound)
    qy, qx = np.divmod(old.near_idx, w)
    near_change = np.zeros(len(qy), bool)
    which = np.zeros(len(qy), np.int32)  # the cluster a texel is searched again with
    for c, (by0, by1, bx0, bx1) in enumerate(boxes):
        gap = np.maximum(np.maximum(by0 - qy, qy - (by1 - 1)),
                         np.maximum(bx0 - qx, qx - (bx1 - 1)))
        hit = (_CHAMFER_STEP * np.maximum(gap, 0) <= old.near_dist + 2.0) & ~near_change
        which[hit] = c
        near_change |= hit
    now_unseen = changed[~now_seen].astype(np.int64)
    redo = np.concatenate([old.near_idx[near_change].astype(np.int64), now_unseen])
    redo_cluster = np.concatenate([which[near_change], cluster[~now_seen] - 1])
    reach = np.concatenate([old.near_dist[near_change], np.zeros(now_unseen.size, np.float32)])
    redo, first = np.unique(redo, return_index=True)
    redo_cluster, reach = redo_cluster[first], reach[first]
    still = ~seen.reshape(-1)[redo]
    redo, redo_cluster, reach = redo[still], redo_cluster[still], reach[still]
    dist = np.zeros(redo.size, np.float32)
    src = np.zeros(redo.size, np.int64)
    for c in np.unique(redo_cluster):
        sel = np.flatnonzero(redo_cluster == c)
        got = _nearest_in_crop(seen, redo[sel], float(reach[sel].max()), limit)
        if got is None:
            return None
        dist[sel], src[sel] = got
    keep_entry = ~near_change
    at = np.searchsorted(old.near_idx, changed)  # changed texels that were not seen
    hit = at < len(old.near_idx)
    hit[hit] = old.near_idx[at[hit]] == changed[hit]
    keep_entry[at[hit]] = False
    kept_idx = old.near_idx[keep_entry]
    at = np.searchsorted(kept_idx, redo)
    near_idx = np.insert(kept_idx, at, redo.astype(kept_idx.dtype))
    near_src = np.insert(old.near_src[keep_entry], at, src.astype(old.near_src.dtype))
    near_dist = np.insert(old.near_dist[keep_entry], at, dist)
    n_seen = old.n_seen + int(now_seen.sum()) - int((~now_seen).sum())
    return HoleMap(kind, near_idx, near_src, _index(kind == SMALL), _index(kind == LARGE),
                   old.band_idx, stats, np.ones(len(stats), bool), old.max_hole, old.pad,
                   old.n_inside, n_seen, near_dist, researched=redo)


def _components_near(inside, seen, touch, max_hole: int, limit: float):
    """Connected components (8) of the holes in a crop around ``touch`` that holds every
    component with a texel in ``touch`` whole (the crop grows until it does): (crop,
    labels, holes, affected (n,) bool, small (n,) bool, (m, 5) global cv2 stats of the
    small components the crop holds whole); None past ``limit`` texels."""
    shape = inside.shape
    margin = 32
    while True:
        crop = _grown(touch, margin, shape)
        y0, y1, x0, x1 = crop
        if (y1 - y0) * (x1 - x0) > limit:
            return None
        holes = inside[y0:y1, x0:x1] & ~seen[y0:y1, x0:x1]
        n, lab, st = hole_components(holes)
        ty0, ty1, tx0, tx1 = touch
        hit = np.unique(lab[ty0 - y0:ty1 - y0, tx0 - x0:tx1 - x0])
        hit = hit[hit > 0]
        by0 = st[:, cv2.CC_STAT_TOP] + y0
        bx0 = st[:, cv2.CC_STAT_LEFT] + x0
        whole = _inside_crop(by0, by0 + st[:, cv2.CC_STAT_HEIGHT], bx0,
                             bx0 + st[:, cv2.CC_STAT_WIDTH], crop, shape)
        if whole[hit].all():
            break
        margin *= 4
    affected = np.zeros(n, bool)
    affected[hit] = True
    small = st[:, cv2.CC_STAT_AREA] <= max_hole
    keep = np.flatnonzero(whole & small & (np.arange(n) > 0))
    st = st[keep].copy()
    st[:, cv2.CC_STAT_LEFT] += x0
    st[:, cv2.CC_STAT_TOP] += y0
    return crop, lab, holes, affected, small, st


def _nearest_in_crop(seen, texels: np.ndarray, reach: float, limit: float):
    """(distances, sources) of the nearest seen texel of each of ``texels`` (flat),
    searched in a crop around them large enough that each one's whole search distance
    lies inside it (it grows until so); None past ``limit`` texels."""
    h, w = seen.shape
    ry, rx = np.divmod(texels, w)
    margin = int(reach / _CHAMFER_STEP) + 8
    box = (int(ry.min()), int(ry.max()) + 1, int(rx.min()), int(rx.max()) + 1)
    while True:
        crop = _grown(box, margin, (h, w))
        y0, y1, x0, x1 = crop
        if (y1 - y0) * (x1 - x0) > limit:
            return None
        part = seen[y0:y1, x0:x1]
        if part.any():
            dist, lab = cv2.distanceTransformWithLabels(
                (~part).astype(np.uint8), cv2.DIST_L2, 3, labelType=cv2.DIST_LABEL_PIXEL)
            d = dist[ry - y0, rx - x0]
            r = np.ceil(d / _CHAMFER_STEP).astype(np.int64) + 3
            if _inside_crop(ry - r, ry + r + 1, rx - r, rx + r + 1, crop, (h, w)).all():
                sy, sx = np.divmod(np.flatnonzero(part)[lab[ry - y0, rx - x0] - 1], x1 - x0)
                return d, (sy + y0) * w + (sx + x0)
        margin *= 4


def _inpaint_whole(rgba: np.ndarray, fill: np.ndarray, hole_stats: np.ndarray,
                   small: np.ndarray) -> None:
    rgb = cv2.inpaint(np.ascontiguousarray(rgba[..., :3]), fill.astype(np.uint8),
                      INPAINT_RADIUS, cv2.INPAINT_TELEA)
    rgba[fill, :3] = rgb[fill]


INPAINT_RADIUS = 3  # texels (cv2.inpaint, Telea)
INPAINT_REACH = 2 * (2 * INPAINT_RADIUS + 1)  # holes closer than this may interact: the
# margin an inpainting crop keeps around its holes


def inpaint_jobs(jobs) -> None:
    """cv2.inpaint (Telea, ``INPAINT_RADIUS``) for each job (out, src, fill): the ``fill``
    (h, w) bool texels of ``src``'s RGB (h, w, >= 3), written into ``out``'s RGB (h, w,
    >= 3) once every job is done (``out`` may be ``src``; the crops are disjoint), the
    jobs side by side on the thread pool."""
    def run(job):
        _, src, fill = job
        return cv2.inpaint(np.ascontiguousarray(src[..., :3]), fill.view(np.uint8),
                           INPAINT_RADIUS, cv2.INPAINT_TELEA)
    for (out, _, fill), rgb in zip(jobs, list(thread_pool().map(run, jobs))):
        out[fill, :3] = rgb[fill]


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
    the nearest-filled rectangle in place (default: over the whole rectangle; the
    reference that ``fill_page`` and ``rect_update.fill_rect_fast`` match).
    """
    return fill_rect_mapped(color, info, max_hole_texels, unseen_rgb, pad, inpaint=inpaint,
                            components=inpaint is not _inpaint_whole)[0]


def fill_rect_mapped(color: np.ndarray, info: np.ndarray, max_hole_texels: int,
                     unseen_rgb: tuple[int, int, int] = (255, 0, 255), pad: int = 2, *,
                     inpaint=_inpaint_whole, components: bool = True
                     ) -> tuple[FillStats, HoleMap | None]:
    """``fill_rect``, also returning its HoleMap (None when no texel was seen); with
    ``components=False`` the map may lack the holes' components (``hole_map``)."""
    inside = info[..., 2] > 127
    seen = inside & (color[..., 3] > 0)
    if not seen.any():
        n_inside = int(inside.sum())
        color[..., :3] = unseen_rgb
        color[..., 3] = 0
        return FillStats(n_inside, 0, 0, n_inside), None
    hm = hole_map(inside, seen, max_hole_texels, pad, components=components)
    rgba = hm.nearest_filled(color)
    kind = hm.kind
    fill = kind == SMALL
    if hm.small_idx.size:
        inpaint(rgba, fill, hm.cstats, hm.small)
    # RGB from the filled copy, alpha as it was; then opaque where filled or padded
    out = texels32(color)
    out[...] = (texels32(rgba) & RGB_MASK) | (out & ALPHA_MASK)
    out[fill | (kind == BAND)] |= ALPHA_MASK
    out[kind == LARGE] = rgb32(unseen_rgb)  # alpha 0
    return FillStats(hm.n_inside, hm.n_seen, int(hm.small_idx.size), int(hm.large_idx.size)), hm


# --- a whole page at once ------------------------------------------------------------



def _nearest_into(color32, seen, not_seen, sl, buffers=None) -> None:
    """Every texel of the rectangle ``sl`` (slices) of the page ``color32`` (H, W) uint32
    takes the whole texel of its nearest seen texel of the same rectangle
    (``nearest_sources``' search: cv2's 3x3 L2 chamfer labels; seen texels keep their
    own). The rectangle has a seen and an unseen texel. ``buffers``: (float32, int32)
    flat arrays of at least its size for the distance transform's outputs."""
    sources = color32[sl][seen[sl]]           # row-major: the label numbering
    shape = (sl[0].stop - sl[0].start, sl[1].stop - sl[1].start)
    if buffers is None:
        _, lab = cv2.distanceTransformWithLabels(not_seen[sl], cv2.DIST_L2, 3,
                                                 labelType=cv2.DIST_LABEL_PIXEL)
    else:
        n = shape[0] * shape[1]
        dist, lab = buffers[0][:n].reshape(shape), buffers[1][:n].reshape(shape)
        cv2.distanceTransformWithLabels(not_seen[sl], cv2.DIST_L2, 3, dst=dist, labels=lab,
                                        labelType=cv2.DIST_LABEL_PIXEL)
    np.take(np.concatenate((sources[:1], sources)), lab, out=color32[sl], mode="clip")


def _small_holes(inside: np.ndarray, seen: np.ndarray, n_holes: int, max_hole: int):
    """(small, large, stats, small_labels) of one rectangle's holes (8-connected unseen
    regions inside the triangles): bool masks of the small (at most ``max_hole``
    texels) and large ones (None: none) and the components' cv2 stats and which are
    small (None when all the holes together are small: not labelled)."""
    holes = inside & ~seen
    if n_holes <= max_hole:
        return holes, None, None, None
    n, lab, st = hole_components(holes)
    small = np.zeros(n, bool)
    small[1:] = st[1:, cv2.CC_STAT_AREA] <= max_hole
    fill = small[lab] & holes
    return fill, holes & ~fill, st, small


_CLUSTER_INPAINT_TEXELS = 20000  # small-hole texels from which a rectangle is inpainted
# on crops around clusters of its holes (rect_update's) rather than one box around all


def _inpaint_crops(fill: np.ndarray, stats, small, margin: int) -> list:
    """Crops (slices of the rectangle) to inpaint its ``fill`` texels on: the clusters of
    small holes (``rect_update._small_hole_clusters``: disjoint, each with the
    inpainting's reach as margin) when the components are known and the holes many,
    else the box of all of them grown by ``margin``: each gives what inpainting the
    whole rectangle gives (Telea reads only texels within its radius of the holes and
    their gradients)."""
    h, w = fill.shape
    if stats is not None and int(np.count_nonzero(fill)) >= _CLUSTER_INPAINT_TEXELS:
        from gltex.texturing.rect_update import _small_hole_clusters

        return _small_hole_clusters((h, w), stats, small)
    ys, xs = np.nonzero(fill)
    y0, y1 = max(0, int(ys.min()) - margin), min(h, int(ys.max()) + 1 + margin)
    x0, x1 = max(0, int(xs.min()) - margin), min(w, int(xs.max()) + 1 + margin)
    return [np.s_[y0:y1, x0:x1]]


def page_scratch(shape: tuple[int, int]) -> list[np.ndarray]:
    """Scratch memory for ``fill_page`` on pages of up to ``shape`` (H, W) texels, reused
    page after page: four (H * W,) uint8 arrays, separate so that each stays under
    malloc's mmap threshold (32 MB) where it can: memory the process freed before is
    reused, while a fresh mapping costs its page faults, more than the work on it
    (150 ms for 64 MB here)."""
    return [np.empty(shape[0] * shape[1], np.uint8) for _ in range(4)]


def fill_page(color: np.ndarray, info: np.ndarray, rects: np.ndarray, max_holes,
              unseen_rgb: tuple[int, int, int] = (255, 0, 255), pad: int = 2, *,
              scratch: list | None = None) -> list[FillStats]:
    """``fill_rect`` of every rectangle of one page in place, the same texels, with the
    per-texel work done once over the page and only the searches per rectangle.

    color (H, W, 4) uint8 RGBA page (C-contiguous), info (H, W, 4) its resampling info;
    rects (n, 4) int (x, y, width, height) disjoint rectangles of the page, no texel
    inside a triangle within ``pad`` texels of its rectangle's border (the layouts leave
    that padding), so the padding band and the holes of a rectangle do not reach
    another: they are classified over the page; the nearest seen texel is searched per
    rectangle (a distance transform each; the rectangles in two halves side by side on
    the thread pool). max_holes: one ``max_hole_texels`` for all or one per rectangle.
    Texels outside every rectangle are left as they are. A page breaking the padding
    rule, or with triangle texels outside every rectangle, is filled rectangle by
    rectangle (``fill_rect``). ``scratch``: ``page_scratch`` memory to reuse. Returns
    the rectangles' FillStats in order."""
    rects = np.asarray(rects, np.int64).reshape(-1, 4)
    max_holes = np.broadcast_to(np.asarray(max_holes, np.int64), (len(rects),))
    h, w = color.shape[:2]
    if scratch is None or scratch[0].size < h * w:
        scratch = page_scratch((h, w))
    inside8, seen8, not_seen, final_alpha = (a[:h * w].reshape(h, w) for a in scratch)
    inside, seen = inside8.view(bool), seen8.view(bool)
    np.greater(info[..., 2], 127, out=inside)
    alpha = color[..., 3]
    np.greater(alpha, 0, out=seen)
    np.logical_and(seen, inside, out=seen)
    slices = [(slice(b, b + rh), slice(a, a + rw)) for a, b, rw, rh in rects.tolist()]
    inner = [(slice(b + pad, b + rh - pad), slice(a + pad, a + rw - pad))
             for a, b, rw, rh in rects.tolist()]
    count = cv2.countNonZero
    n_inside = np.array([count(inside8[sl]) for sl in slices], np.int64)
    n_inner = np.array([count(inside8[sl]) if sl[0].start < sl[0].stop
                        and sl[1].start < sl[1].stop else 0 for sl in inner], np.int64)
    if np.any(n_inner != n_inside) or n_inside.sum() != count(inside8):
        # triangles in the padding or outside the rectangles: rectangle by rectangle
        return [fill_rect(color[b:b + rh, a:a + rw], info[b:b + rh, a:a + rw], int(m),
                          unseen_rgb, pad) for (a, b, rw, rh), m in zip(rects, max_holes)]
    n_seen = np.array([count(seen8[sl]) for sl in slices], np.int64)
    np.logical_not(seen, out=not_seen.view(bool))
    # the alpha: as it was, opaque in the padding band and the small holes (below)
    cv2.dilate(inside8, np.ones((3, 3), np.uint8), dst=final_alpha, iterations=pad)
    cv2.subtract(final_alpha, inside8, dst=final_alpha)
    np.negative(final_alpha, out=final_alpha)  # 1 -> 255
    np.bitwise_or(final_alpha, alpha, out=final_alpha)
    color32 = texels32(color)
    size = rects[:, 2] * rects[:, 3]
    n_filled = np.zeros(len(rects), np.int64)
    unseen32 = rgb32(unseen_rgb)

    def nearest_rects(ks) -> None:
        """Nearest colours in the rectangles ``ks`` (their texels only)."""
        largest = int(size[ks].max(initial=0))
        buffers = (np.empty(largest, np.float32), np.empty(largest, np.int32))
        for k in ks:
            _nearest_into(color32, seen, not_seen, slices[k], buffers)

    # two halves by texels, side by side
    work = np.flatnonzero((n_seen > 0) & (n_seen < size))
    cost = np.cumsum(size[work] + 2048)
    half = int(np.searchsorted(cost, cost[-1] / 2)) if len(work) else 0
    future = thread_pool().submit(nearest_rects, work[:half])
    nearest_rects(work[half:])
    future.result()
    # the holes: small ones inpainted from the nearest-filled texels (crops side by side
    # on the pool), then large ones marked
    jobs, large_holes = [], []
    for k in np.flatnonzero((n_seen > 0) & (n_inside > n_seen)):
        sl = slices[k]
        fill, large, stats, small = _small_holes(inside[sl], seen[sl],
                                                 int(n_inside[k] - n_seen[k]),
                                                 int(max_holes[k]))
        if fill.any():
            jobs += [(color[sl][crop], color[sl][crop], fill[crop])
                     for crop in _inpaint_crops(fill, stats, small, INPAINT_REACH)]
            final_alpha[sl][fill] = 255
            n_filled[k] = int(np.count_nonzero(fill))
        if large is not None:
            large_holes.append((sl, large))

    inpaint_jobs(jobs)
    for sl, large in large_holes:
        color32[sl][large] = unseen32  # alpha 0
    alpha[...] = final_alpha  # the same outside the rectangles
    for k in np.flatnonzero(n_seen == 0):  # nothing seen: the whole rectangle marked
        color32[slices[k]] = unseen32
    return [FillStats(int(i), int(s), int(f), int(i - s - f) if s else int(i))
            for i, s, f in zip(n_inside, n_seen, n_filled)]
