"""Façade mode layout: one rectified texture per planar façade, packed into pages.

Each façade's texture lies on its plane frame (u right, v up, metres about
``Facade.point``) at a ground sampling distance (GSD) from seed 000: the distance from
the best photo to the façade times the pixel size over the focal length, i.e.
``GSD = depth / f_px`` metres per texel, where depth is the camera-z of the façade's
visible triangles averaged with their pixel counts and "best" is the photo giving the
smallest GSD among those that see a good part of the façade (>= 25 % of the best
coverage). That GSD is snapped to the nearest step of a ladder of ratio 2^(1/8)
(``snap_gsd``: 2^(k/8) m, steps of 9 %), and a size cap coarsens it to a step of the same
ladder, so the layout (texture sizes, pages, UVs) stays the same when the poses are refined
a little and re-texturing after a pose update can keep it (gltex.texturing.resident).
Texel (x, y) of a façade covers u in ``u_min + [x - pad, x + 1 - pad) * gsd``, v downwards
from ``v_max``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from gltex.arrays import order_by
from gltex.camera import Camera
from gltex.facades import FacadeSegmentation
from gltex.texturing.packing import pack_shelves
from gltex.texturing.resample import MAX_SAMPLES, PageLayout
from gltex.zbuffer import Visibility

PAD = 2  # texels of padding around every façade texture (bilinear lookups, dilation)
GSD_STEPS_PER_OCTAVE = 8  # photo-derived GSDs are snapped to 2^(k / 8) m


def snap_gsd(gsd: float, *, coarser: bool = False) -> float:
    """``gsd`` (m/texel) snapped to the ladder 2^(k / GSD_STEPS_PER_OCTAVE) m: the nearest
    step, or the nearest step at least as coarse (``coarser``, for size caps)."""
    k = np.log2(gsd) * GSD_STEPS_PER_OCTAVE
    k = np.ceil(k - 1e-9) if coarser else np.round(k)
    return float(2.0 ** (k / GSD_STEPS_PER_OCTAVE))


@dataclass(frozen=True)
class FacadeTexture:
    """Where façade ``facade_id`` went: page, rectangle, GSD (m/texel), photos used."""

    facade_id: int
    page: int
    x: int
    y: int
    width: int
    height: int
    gsd: float
    gsd_photo: float  # the GSD the best photo offers, before any size cap
    candidates: tuple[int, ...]
    faces: np.ndarray  # (k,) mesh faces in this texture

    @property
    def label(self) -> str:
        return f"facade_{self.facade_id}"


def facade_photo_gsd(vis: Visibility, cameras: list[Camera], vertices: np.ndarray,
                     faces: np.ndarray, facade_of_face: np.ndarray, n_facades: int
                     ) -> np.ndarray:
    """(n_facades, n_images) GSD in m/texel each photo offers on each façade, inf unseen.

    depth = camera-z of the visible triangles' centroids, averaged with pixel counts.
    """
    counts = vis.pixel_counts.tocoo()
    img, face, n = counts.row, counts.col, counts.data.astype(np.float64)
    centroids = vertices[faces].mean(axis=1)[face]  # per triangle once, then per pair
    R = np.stack([c.pose.R[2] for c in cameras])  # third rows: camera z axis
    t = np.array([c.pose.t[2] for c in cameras])
    z = np.einsum("ij,ij->i", centroids, R[img]) + t[img]
    fac = facade_of_face[face]
    ok = (fac >= 0) & (fac < n_facades)
    key = fac[ok].astype(np.int64) * len(cameras) + img[ok]
    size = n_facades * len(cameras)
    wsum = np.bincount(key, weights=n[ok], minlength=size)
    zsum = np.bincount(key, weights=(n * z)[ok], minlength=size)
    fx = np.array([c.intrinsics.fx for c in cameras])
    with np.errstate(invalid="ignore", divide="ignore"):
        depth = (zsum / wsum).reshape(n_facades, len(cameras))
        return np.where(wsum.reshape(n_facades, -1) > 0, depth / fx, np.inf)


def snap_gsds(gsd: np.ndarray, *, coarser: bool = False) -> np.ndarray:
    """``snap_gsd`` of every element of ``gsd`` (m/texel)."""
    k = np.log2(np.asarray(gsd, np.float64)) * GSD_STEPS_PER_OCTAVE
    k = np.ceil(k - 1e-9) if coarser else np.round(k)
    return 2.0 ** (k / GSD_STEPS_PER_OCTAVE)


def _top_photos(score: np.ndarray, n_top: np.ndarray | int) -> np.ndarray:
    """(rows, photos) bool: per row the ``n_top`` photos of highest positive ``score``
    (ties: lower photo index first)."""
    order = np.argsort(-score, axis=1, kind="stable")
    rank = np.empty_like(order)
    np.put_along_axis(rank, order, np.arange(score.shape[1])[None, :], axis=1)
    return (score > 0) & (rank < np.reshape(n_top, (-1, 1)))


def triangle_candidates(vis: Visibility, faces_of: np.ndarray, group_of: np.ndarray,
                        allowed: np.ndarray, fallback: np.ndarray,
                        suspect: sp.csr_matrix | None = None,
                        max_candidates: int = MAX_SAMPLES,
                        anchor: np.ndarray | None = None, *,
                        counts_by_face: sp.csr_matrix | None = None
                        ) -> tuple[list[tuple[int, ...]], np.ndarray | None]:
    """Candidate photos of triangles ``faces_of`` (k,), all at once.

    Each triangle k belongs to group ``group_of[k]`` (its façade), whose photo set is row
    ``allowed[group]`` ((groups, photos) bool). Its candidates are the ``max_candidates``
    photos of that set that see it with the most pixels (ties: CSR order), leaving out
    photos flagged in ``suspect`` (faces x photos: their colour of the triangle disagrees
    with the other photos) unless no other photo sees it; triangles no photo sees get their
    group's ``fallback`` row ((groups, photos) bool). ``anchor`` (k,) photo per triangle
    (-1 none): an allowed anchor joins the candidates (in place of the one of highest
    photo index when they are full). Returns the tuples (ascending photo order) and the
    anchors kept (-1 where not allowed), None without ``anchor``.
    ``counts_by_face``: ``vis.pixel_counts.T.tocsr()`` if the caller already has it."""
    if counts_by_face is None:
        counts_by_face = vis.pixel_counts.T.tocsr()
    faces_of = np.asarray(faces_of, np.int64)
    group_of = np.asarray(group_of, np.int64)
    n = len(faces_of)
    counts = counts_by_face[faces_of]
    # every stored (triangle, photo) entry at once, in CSR order (row k = faces_of[k])
    row = np.repeat(np.arange(n, dtype=np.int64), np.diff(counts.indptr))
    photos, score = counts.indices.astype(np.int64), counts.data
    keep = allowed[group_of[row], photos]
    if suspect is not None:
        sus = suspect[faces_of].tocsr()
        sus_row = np.repeat(np.arange(n, dtype=np.int64), np.diff(sus.indptr))
        width = max(counts.shape[1], sus.shape[1])  # (row, photo) keys row * width + photo
        flagged = keep & np.isin(row * width + photos, sus_row * width + sus.indices)
        # flagged photos are dropped only where the triangle keeps some unflagged one
        has_good = np.bincount(row[keep & ~flagged], minlength=n) > 0
        keep &= ~(flagged & has_good[row])
    sel = np.nonzero(keep)[0]
    # per triangle, most pixels first (ties: CSR order, as a stable sort), then the first
    # max_candidates of each
    sel = sel[order_by(row[sel], -np.asarray(score[sel], np.int64))]
    r = row[sel]
    first = np.searchsorted(r, r)  # index in sel of the triangle's first entry
    sel = sel[np.arange(len(sel)) - first < max_candidates]
    rows, cols = row[sel], photos[sel]
    # triangles no photo sees: their group's fallback set
    unseen = np.bincount(rows, minlength=n) == 0
    fr, fc = np.nonzero(fallback[group_of[unseen]])
    rows = np.concatenate([rows, np.flatnonzero(unseen)[fr]])
    cols = np.concatenate([cols, fc])
    kept_anchor = None
    if anchor is not None:
        anchor = np.asarray(anchor, np.int64)
        ok = anchor >= 0
        ok[ok] = allowed[group_of[ok], anchor[ok]]
        kept_anchor = np.where(ok, anchor, -1)
        has = np.zeros(n, bool)
        has[rows[cols == kept_anchor[rows]]] = True
        add = ok & ~has
        # a full tuple gives up its highest photo index for the anchor
        order = order_by(rows, cols)
        rows, cols = rows[order], cols[order]
        rank = np.arange(len(rows)) - np.searchsorted(rows, rows)
        drop = add[rows] & (rank >= max_candidates - 1)
        rows = np.concatenate([rows[~drop], np.flatnonzero(add)])
        cols = np.concatenate([cols[~drop], anchor[add]])
    order = order_by(rows, cols)  # each tuple in ascending photo order
    rows, cols = rows[order], cols[order]
    bounds = np.searchsorted(rows, np.arange(n + 1)).tolist()
    ph = cols.tolist()
    return [tuple(ph[bounds[k]:bounds[k + 1]]) for k in range(n)], kept_anchor


def _facade_frames(facades) -> dict[str, np.ndarray]:
    """The façades' plane frames stacked: point, u_axis, v_axis (n, 3), uv_min, uv_max and
    size (n, 2) metres, ids (n,)."""
    out = {name: np.array([getattr(f, name) for f in facades], np.float64).reshape(
        len(facades), -1) for name in ("point", "u_axis", "v_axis", "uv_min", "uv_max")}
    out["size"] = out["uv_max"] - out["uv_min"]
    out["ids"] = np.array([f.facade_id for f in facades], np.int64)
    return out


def _facade_photo_sets(vis: Visibility, photo_gsd: np.ndarray, ids: np.ndarray,
                       max_candidates: int) -> tuple[np.ndarray, np.ndarray]:
    """Per façade of ``ids``: its candidate photos ((n, photos) bool: the
    ``max_candidates`` of highest coverage) and the GSD its best photo offers (the smallest
    among those covering >= 25 % of the best coverage; inf where none)."""
    cov = vis.facade_coverage[ids]
    cand = _top_photos(cov, max_candidates)
    good = cov >= 0.25 * cov.max(axis=1, keepdims=True)
    best = np.where(good, photo_gsd[ids], np.inf).min(axis=1)
    return cand, best


def _facade_gsds(size: np.ndarray, best: np.ndarray, gsd: float | None, page_size: int,
                 max_texels: float) -> np.ndarray:
    """(n,) m/texel of each façade texture: ``gsd`` or its best photo's snapped to the
    ladder, coarsened (to a ladder step) so the textures total at most ``max_texels`` and
    each fits ``page_size``."""
    g = np.full(len(size), float(gsd)) if gsd else snap_gsds(best)
    sizes = size / g[:, None]  # texels, float
    scale = min(1.0, np.sqrt(max_texels / max(np.prod(sizes + 2 * PAD, axis=1).sum(), 1.0)))
    g_eff = g / scale
    if not gsd and scale < 1.0:
        g_eff = snap_gsds(g_eff, coarser=True)
    limit = (page_size - 2 * PAD - 1) / np.maximum(size, 1e-9)
    return np.maximum(g_eff, 1.0 / limit.min(axis=1))


def _allowed_photos(cand: np.ndarray, group_of_face: np.ndarray, anchor: np.ndarray | None,
                    max_photos: int) -> np.ndarray:
    """(n, photos) bool: each façade's candidates, then its triangles' most frequent
    anchors (ties: lower photo index) up to ``max_photos`` photos in all (never fewer
    than its candidates)."""
    if anchor is None:
        return cand
    ok = anchor >= 0
    n, n_photos = cand.shape
    freq = np.bincount(group_of_face[ok] * n_photos + anchor[ok],
                       minlength=n * n_photos).reshape(n, n_photos)
    freq[cand] = 0
    room = np.maximum(max_photos - cand.sum(1), 0)
    return cand | _top_photos(freq, room)


def layout_facades(seg: FacadeSegmentation, vis: Visibility, cameras: list[Camera],
                   vertices: np.ndarray, faces: np.ndarray, *, gsd: float | None = None,
                   page_size: int = 4096, max_texels: float = 64e6,
                   max_candidates: int = MAX_SAMPLES, suspect: sp.csr_matrix | None = None,
                   anchor: np.ndarray | None = None, max_photos_per_facade: int = 16
                   ) -> tuple[PageLayout, list[FacadeTexture], np.ndarray]:
    """Place every façade seen by some photo into texture pages.

    Returns the PageLayout for ``resample_pages``, per-façade placements and the face
    UVs (m, 3, 2) in glTF convention (NaN for faces left untextured). ``gsd`` overrides
    the photo-derived GSD; textures are coarsened (never refined) to fit ``page_size``
    per façade and ``max_texels`` in total. ``anchor`` (m,) photo per triangle (-1 none):
    the photo each texel's blend is checked against (shaders/resample.frag); it joins the
    triangle's candidates. A façade draws on at most ``max_photos_per_facade`` photos
    (its best by coverage, then its triangles' most frequent anchors), so that all of them
    fit the GPU photo layers at once and a façade costs one upload per photo at most.
    Array work over all façades and triangles at once (no loop per façade but the
    placements' records): Sceaux's 7,500 façades lay out in a fraction of a second.
    """
    n_facades = len(seg.facades)
    photo_gsd = facade_photo_gsd(vis, cameras, vertices, faces, seg.facade_of_face, n_facades)
    frames = _facade_frames(seg.facades)
    cand, best = _facade_photo_sets(vis, photo_gsd, frames["ids"], max_candidates)
    ok = cand.any(axis=1)
    if not gsd:
        ok &= np.isfinite(best) & (best > 0)
    use = np.flatnonzero(ok)  # rows of seg.facades that get a texture
    if not len(use):
        return PageLayout([], np.zeros(0, np.int64), np.zeros(0, np.int32),
                          np.zeros((0, 3, 2)), []), [], np.full((len(faces), 3, 2), np.nan)
    frames = {k: v[use] for k, v in frames.items()}
    cand, best = cand[use], best[use]
    g = _facade_gsds(frames["size"], best, gsd, page_size, max_texels)
    dims = np.maximum(np.ceil(frames["size"] / g[:, None]).astype(int) + 2 * PAD, 1 + 2 * PAD)
    placed, page_sizes = pack_shelves(dims, page_size)
    # the triangles of the textured façades, façade after façade (row k: group of face k)
    face_lists = [np.asarray(seg.facades[i].face_indices, np.int64) for i in use]
    face_all = np.concatenate(face_lists)
    group = np.repeat(np.arange(len(use)), [len(fi) for fi in face_lists])
    page_of = np.array([p.page for p in placed], np.int32)
    corner = np.array([[p.x, p.y] for p in placed], np.float64)
    tri = vertices[faces[face_all]] - frames["point"][group][:, None, :]   # (k, 3, 3)
    u = np.einsum("kcj,kj->kc", tri, frames["u_axis"][group])
    v = np.einsum("kcj,kj->kc", tri, frames["v_axis"][group])
    gk = g[group][:, None]
    tx = corner[group, 0][:, None] + PAD + (u - frames["uv_min"][group, 0][:, None]) / gk
    ty = corner[group, 1][:, None] + PAD + (frames["uv_max"][group, 1][:, None] - v) / gk
    texel = np.stack([tx, ty], axis=-1)
    page_wh = np.asarray(page_sizes, np.float64).reshape(-1, 2)
    uvs = np.full((len(faces), 3, 2), np.nan)
    uvs[face_all] = texel / page_wh[page_of[group]][:, None, :]
    allowed = _allowed_photos(cand, group, None if anchor is None
                              else np.asarray(anchor, np.int64)[face_all],
                              max_photos_per_facade)
    cand_l, primary = triangle_candidates(
        vis, face_all, group, allowed, cand, suspect, max_candidates,
        None if anchor is None else np.asarray(anchor, np.int64)[face_all],
        counts_by_face=vis.pixel_counts.T.tocsr())
    rows, cols = np.nonzero(cand)
    cand_bounds = np.searchsorted(rows, np.arange(len(use) + 1)).tolist()
    cols, ids, g_l, best_l = cols.tolist(), frames["ids"].tolist(), g.tolist(), best.tolist()
    textures = [FacadeTexture(ids[k], p.page, p.x, p.y, p.width, p.height, g_l[k], best_l[k],
                              tuple(cols[cand_bounds[k]:cand_bounds[k + 1]]), face_lists[k])
                for k, p in enumerate(placed)]
    layout = PageLayout(page_sizes, face_all, page_of[group], texel, cand_l, primary,
                        frames["ids"][group])
    return layout, textures, uvs
