"""Filling a whole page at once (holes.fill_page) gives the texels and counts of filling
its rectangles one by one (holes.fill_rect, the per-rectangle reference whose nearest
colours are cv2's distance-transform labels and whose small holes are cv2's Telea
inpainting), and the page's texels outside every rectangle are left alone."""

from __future__ import annotations

import numpy as np
import pytest

from gltex.texturing.holes import fill_page, fill_rect

PAD = 2


def _page(rng, h=420, w=640, *, in_padding=False, outside=False, binary_alpha=True):
    """A page of disjoint rectangles in shelves (touching side by side and row on row,
    some gaps), each with triangles (an ellipse, or the whole inner area) at least PAD
    texels from its border, unseen specks, discs and sometimes a large unseen area;
    some rectangles see nothing, some everything inside. Returns color, info, rects."""
    color = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)  # stale texels everywhere
    info = np.zeros((h, w, 4), np.uint8)
    info[..., :2] = rng.integers(0, 256, (h, w, 2))
    rects = []
    y = 0
    while y < h - 8:
        rh = int(rng.integers(6, 90))
        x = int(rng.integers(0, 3))
        while x < w - 6:
            rw = int(min(rng.integers(6, 160), w - x))
            if y + rh <= h:
                rects.append((x, y, rw, rh))
            x += rw + int(rng.integers(0, 2) * rng.integers(0, 4))
        y += rh + int(rng.integers(0, 2))
    for x, y, rw, rh in rects:
        yy, xx = np.mgrid[0:rh, 0:rw]
        inside = np.zeros((rh, rw), bool)
        inside[PAD:rh - PAD, PAD:rw - PAD] = True
        if rng.random() < 0.6:  # not the whole rectangle: outside the triangles
            cy, cx = (rh - 1) / 2, (rw - 1) / 2
            inside &= ((yy - cy) / max(cy - 1, 1)) ** 2 + ((xx - cx) / max(cx - 1, 1)) ** 2 < 1
        u = rng.random()
        if u < 0.08:
            seen = np.zeros_like(inside)
        elif u < 0.16:
            seen = inside.copy()
        else:
            seen = inside & (rng.random((rh, rw)) > rng.uniform(0.0, 0.15))
            for _ in range(int(rng.integers(0, 5))):
                cy, cx, r = rng.integers(0, rh), rng.integers(0, rw), rng.integers(1, 12)
                seen &= (yy - cy) ** 2 + (xx - cx) ** 2 > r * r
            if rng.random() < 0.2:
                seen[: rh // 2] = False
        sl = np.s_[y:y + rh, x:x + rw]
        info[sl][..., 2] = np.where(inside, rng.integers(128, 256, (rh, rw)),
                                    rng.integers(0, 128, (rh, rw)))
        a = (np.full((rh, rw), 255) if binary_alpha
             else rng.integers(1, 256, (rh, rw)))
        color[sl][..., 3] = np.where(seen, a, 0)
    if in_padding:  # a triangle texel on a rectangle's border: breaks the padding rule
        x, y, rw, rh = rects[len(rects) // 2]
        info[y, x + rw // 2, 2] = 255
        color[y, x + rw // 2, 3] = 255
    if outside:  # a triangle texel in no rectangle (the page's last rows hold none)
        info[h - 1, w // 2, 2] = 255
    return color, info, np.array(rects, np.int64)


def _reference(color, info, rects, max_holes, unseen):
    out = color.copy()
    stats = [fill_rect(out[y:y + rh, x:x + rw], info[y:y + rh, x:x + rw], int(m), unseen,
                       pad=PAD) for (x, y, rw, rh), m in zip(rects, max_holes)]
    return out, stats


@pytest.mark.parametrize("seed", range(4))
def test_page_fill_equals_filling_each_rectangle(seed):
    rng = np.random.default_rng(seed)
    color, info, rects = _page(rng, binary_alpha=seed % 2 == 0)
    max_holes = rng.choice([4, 30, 200, 5000], len(rects))
    unseen = (255, 0, 255)
    expected, exp_stats = _reference(color, info, rects, max_holes, unseen)
    got = color.copy()
    stats = fill_page(got, info, rects, max_holes, unseen, pad=PAD)
    np.testing.assert_array_equal(got, expected)  # outside the rectangles too
    assert stats == exp_stats
    # the page exercised every case: small and large holes, nothing and all seen
    assert sum(s.filled for s in stats) > 0 and sum(s.unseen for s in stats) > 0
    assert any(s.seen == 0 for s in stats) and any(s.seen == s.inside > 0 for s in stats)


@pytest.mark.parametrize("where", ["padding", "outside"])
def test_page_fill_with_triangles_in_the_padding_or_outside_fills_rect_by_rect(where):
    rng = np.random.default_rng(7)
    color, info, rects = _page(rng, in_padding=where == "padding",
                               outside=where == "outside")
    assert where == "padding" or not any(y + rh == info.shape[0] for _, y, _, rh in rects)
    expected, exp_stats = _reference(color, info, rects, [50] * len(rects), (0, 255, 0))
    got = color.copy()
    assert fill_page(got, info, rects, 50, (0, 255, 0), pad=PAD) == exp_stats
    np.testing.assert_array_equal(got, expected)


def _plain_hole_map(inside, seen, max_hole, pad):
    """The classification spelt out with boolean masks and cv2's 32-bit labels: kind,
    small, large and band masks, the components' stats and which are small."""
    import cv2

    from gltex.texturing.holes import BAND, LARGE, SEEN, SMALL

    holes = inside & ~seen
    n, lab, st, _ = cv2.connectedComponentsWithStats(holes.astype(np.uint8), 8,
                                                     ltype=cv2.CV_32S)
    small_lab = np.zeros(n, bool)
    small_lab[1:] = st[1:, cv2.CC_STAT_AREA] <= max_hole
    fill = small_lab[lab] & holes
    band = cv2.dilate(inside.astype(np.uint8), np.ones((3, 3), np.uint8),
                      iterations=pad).astype(bool) & ~inside
    kind = np.zeros(inside.shape, np.uint8)
    kind[band], kind[seen], kind[holes], kind[fill] = BAND, SEEN, LARGE, SMALL
    return kind, fill, holes & ~fill, band, st, small_lab


@pytest.mark.parametrize("seed", range(3))
def test_hole_map_equals_a_plain_classification(seed):
    import cv2

    from gltex.texturing.holes import hole_map

    rng = np.random.default_rng(10 + seed)
    color, info, _ = _page(rng, h=300, w=300)
    inside, seen = info[..., 2] > 127, (info[..., 2] > 127) & (color[..., 3] > 0)
    for max_hole in (3, 40, 10 ** 6):
        kind, fill, large, band, st, small = _plain_hole_map(inside, seen, max_hole, PAD)
        hm = hole_map(inside, seen, max_hole, PAD)
        np.testing.assert_array_equal(hm.kind, kind)
        for got, mask in ((hm.small_idx, fill), (hm.large_idx, large), (hm.band_idx, band),
                          (hm.near_idx, ~seen)):
            np.testing.assert_array_equal(got, np.flatnonzero(mask))
        np.testing.assert_array_equal(hm.cstats, st)
        np.testing.assert_array_equal(hm.small, small)
        assert (hm.n_inside, hm.n_seen) == (inside.sum(), seen.sum())
        # nearest seen texels: cv2's labels, each a seen texel at the distance given
        dist, lab = cv2.distanceTransformWithLabels((~seen).astype(np.uint8), cv2.DIST_L2,
                                                    3, labelType=cv2.DIST_LABEL_PIXEL)
        np.testing.assert_array_equal(hm.near_src,
                                      np.flatnonzero(seen)[lab[~seen] - 1])
        np.testing.assert_array_equal(hm.near_dist, dist[~seen])


def test_hole_labels_past_16_bits_fall_back_to_32():
    from gltex.texturing.holes import hole_components

    holes = np.zeros((600, 600), bool)
    holes[::2, ::2] = True  # 90,000 isolated texels: more labels than 16 bits hold
    n, lab, st = hole_components(holes)
    assert n == 90_001 and lab.max() == 90_000
    assert (st[1:, 4] == 1).all()


def _windows_changed(rng, color, info, n):
    """A copy of the raw colour with ``n`` windows (x0, y0, x1, y1) of new colours, some
    texels there newly seen or unseen."""
    h, w = color.shape[:2]
    new = color.copy()
    windows = []
    for _ in range(n):
        x0, y0 = int(rng.integers(0, w - 8)), int(rng.integers(0, h - 8))
        x1, y1 = min(w, x0 + int(rng.integers(4, 40))), min(h, y0 + int(rng.integers(4, 40)))
        part = new[y0:y1, x0:x1]
        inside = info[y0:y1, x0:x1, 2] > 127
        seen = inside & (rng.random(inside.shape) > rng.choice([0.0, 0.05, 0.5, 0.97]))
        if rng.random() < 0.5:
            seen = inside & (part[..., 3] > 0)  # colours only
        part[..., :3] = np.where(seen[..., None], rng.integers(0, 256, (*seen.shape, 3)), 0)
        part[..., 3] = np.where(seen, 255, 0)
        windows.append((x0, y0, x1, y1))
    return new, windows


@pytest.mark.parametrize("seed", range(6))
def test_local_refill_equals_filling_the_whole_rectangle(seed):
    """refill_changed with the kept HoleMap and the changed windows (colours and seen
    texels changed there) gives what filling the whole new rectangle gives; with the
    gains scaled, what the whole-rectangle refill gives (the same clusters of small
    holes inpainted again, the others' old texels scaled)."""
    from types import SimpleNamespace

    from gltex.texturing import rect_update as ru

    rng = np.random.default_rng(20 + seed)
    color, info, _ = _page(rng, h=420, w=520)
    inside = info[..., 2] > 127
    color[..., 3] = np.where(inside & (color[..., 3] > 0), 255, 0)
    max_hole, unseen = int(rng.choice([20, 150])), (255, 0, 255)
    if not (color[..., 3] > 0).any():
        pytest.skip("nothing seen")
    pixels = color.copy()
    stats, holes = ru.fill_rect_fast(pixels, info, max_hole, unseen, pad=PAD)
    place = SimpleNamespace(page=0, x=0, y=0)
    old = ru.make_state((), np.zeros((0, 3, 2)), [], None, [], np.ones((1, 3)), place,
                        stats, color, info, pixels, 0, holes)
    new, windows = _windows_changed(rng, color, info, int(rng.integers(1, 5)))
    got = ru.refill_changed(old, np.ones(3), new, info, max_hole, unseen, PAD, windows)
    assert got is not None
    expected = new.copy()
    assert fill_rect(expected, info, max_hole, unseen, pad=PAD) == got[1]
    np.testing.assert_array_equal(got[0], expected)
    # gains scaled: the new raw output is the old one scaled outside the windows
    scale = np.array([1.07, 0.93, 1.0])
    new_scaled = ru.scaled(color, scale)
    for x0, y0, x1, y1 in windows:
        new_scaled[y0:y1, x0:x1] = new[y0:y1, x0:x1]
    old = ru.make_state((), np.zeros((0, 3, 2)), [], None, [], np.ones((1, 3)), place,
                        stats, color, info, pixels, 0, holes)
    local = ru.refill_changed(old, scale, new_scaled, info, max_hole, unseen, PAD, windows)
    everywhere = ru.refill_changed(old, scale, new_scaled, info, max_hole, unseen, PAD, None)
    assert local is not None and everywhere is not None
    np.testing.assert_array_equal(local[0], everywhere[0])
    assert local[1] == everywhere[1]


def test_local_refill_follows_texels_whose_nearest_seen_texel_moved_out_of_the_window():
    """A window at the triangles' edge turns unseen: the texels beyond the edge, outside
    the window, take their colour from seen texels outside the window now."""
    from types import SimpleNamespace

    from gltex.texturing import rect_update as ru

    rng = np.random.default_rng(5)
    h, w = 300, 300
    info = np.zeros((h, w, 4), np.uint8)
    info[2:h - 2, 2:280, 2] = 255
    color = np.zeros((h, w, 4), np.uint8)
    color[..., :3] = rng.integers(0, 256, (h, w, 3))
    color[2:h - 2, 2:280, 3] = 255
    max_hole, unseen = 100, (255, 0, 255)
    pixels = color.copy()
    stats, holes = ru.fill_rect_fast(pixels, info, max_hole, unseen, pad=PAD)
    old = ru.make_state((), np.zeros((0, 3, 2)), [], None, [], np.ones((1, 3)),
                        SimpleNamespace(page=0, x=0, y=0), stats, color, info, pixels, 0,
                        holes)
    new = color.copy()
    new[100:120, 270:280] = 0  # unseen: a large hole (200 texels) at the edge
    got = ru.refill_changed(old, np.ones(3), new, info, max_hole, unseen, PAD,
                            [(270, 100, 280, 120)])
    assert got is not None and got[2].researched is not None  # updated locally
    expected = new.copy()
    assert fill_rect(expected, info, max_hole, unseen, pad=PAD) == got[1]
    np.testing.assert_array_equal(got[0], expected)
    assert (got[0][100:120, 280:] != pixels[100:120, 280:]).any()  # they did change


def test_page_fill_of_a_rectangle_with_many_small_holes_inpaints_their_clusters():
    """Over 20,000 small-hole texels in one rectangle: inpainted on crops around the
    clusters of holes, side by side; the same texels as inpainting it whole."""
    from gltex.texturing import holes as hl

    rng = np.random.default_rng(8)
    h = w = 930
    info = np.zeros((h, w, 4), np.uint8)
    info[PAD:h - PAD, PAD:w - PAD, 2] = 255
    info[300:420, 100:200, 2] = 0  # outside the triangles
    color = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    seen = info[..., 2] > 127
    for y in range(20, h - 30, 36):  # 6 x 6 holes 30 texels apart: one cluster each
        for x in range(20, w - 30, 36):
            seen[y:y + 6, x:x + 6] = False
    seen[600:660, 500:600] = False  # one large hole
    color[..., 3] = np.where(seen, 255, 0)
    inside = info[..., 2] > 127
    fill, _, stats, small = hl._small_holes(inside, seen, int((inside & ~seen).sum()), 100)
    assert len(hl._inpaint_crops(fill, stats, small, 14)) > 100
    expected, exp_stats = _reference(color, info, [(0, 0, w, h)], [100], (255, 0, 255))
    assert exp_stats[0].filled >= hl._CLUSTER_INPAINT_TEXELS and exp_stats[0].unseen > 0
    got = color.copy()
    assert fill_page(got, info, [(0, 0, w, h)], 100, (255, 0, 255), pad=PAD) == exp_stats
    np.testing.assert_array_equal(got, expected)
