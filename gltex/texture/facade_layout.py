"""Façade mode layout: one rectified texture per planar façade, packed into pages.

Each façade's texture lies on its plane frame (u right, v up, metres about
``Facade.point``) at a ground sampling distance (GSD) from seed 000: the distance from
the best photo to the façade times the pixel size over the focal length, i.e.
``GSD = depth / f_px`` metres per texel, where depth is the camera-z of the façade's
visible triangles averaged with their pixel counts and "best" is the photo giving the
smallest GSD among those that see a good part of the façade (>= 25 % of the best
coverage). Texel (x, y) of a façade covers u in ``u_min + [x - pad, x + 1 - pad) * gsd``,
v downwards from ``v_max``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gltex.camera import Camera
from gltex.facades import FacadeSegmentation
from gltex.texture.packing import pack_shelves
from gltex.texture.resample import MAX_SAMPLES, PageLayout
from gltex.visibility import Visibility

PAD = 2  # texels of padding around every façade texture (bilinear lookups, dilation)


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


def facade_gsd(vis: Visibility, cameras: list[Camera], centroid_depths: np.ndarray,
               faces_of: np.ndarray) -> tuple[float, np.ndarray]:
    """(best GSD in m/texel, per-photo GSD (n_images,), inf where unseen) of one façade.

    ``centroid_depths`` (n_images, k) camera-z of the façade's face centroids per photo,
    ``faces_of`` (k,) the face indices.
    """
    counts = vis.pixel_counts[:, faces_of].toarray().astype(np.float64)  # (n_images, k)
    seen = counts.sum(1)
    fx = np.array([c.intrinsics.fx for c in cameras])
    with np.errstate(invalid="ignore", divide="ignore"):
        depth = (counts * centroid_depths).sum(1) / seen
        gsd = np.where(seen > 0, depth / fx, np.inf)
    area_seen = counts > 0
    cover = (area_seen * vis.face_areas[faces_of]).sum(1)
    good = cover >= 0.25 * cover.max() if cover.max() > 0 else np.zeros_like(cover, bool)
    best = float(gsd[good].min()) if good.any() else float("inf")
    return best, gsd


def layout_facades(seg: FacadeSegmentation, vis: Visibility, cameras: list[Camera],
                   vertices: np.ndarray, faces: np.ndarray, *, gsd: float | None = None,
                   page_size: int = 4096, max_texels: float = 64e6,
                   max_candidates: int = MAX_SAMPLES) -> tuple[PageLayout, list[FacadeTexture],
                                                               np.ndarray]:
    """Place every façade seen by some photo into texture pages.

    Returns the PageLayout for ``resample_pages``, per-façade placements and the face
    UVs (m, 3, 2) in glTF convention (NaN for faces left untextured). ``gsd`` overrides
    the photo-derived GSD; textures are coarsened (never refined) to fit ``page_size``
    per façade and ``max_texels`` in total.
    """
    centroids = vertices[faces].mean(axis=1)
    usable = []
    for f in seg.facades:
        fi = f.face_indices
        cov = vis.facade_coverage[f.facade_id]
        cand = np.argsort(-cov, kind="stable")
        cand = [int(i) for i in cand if cov[i] > 0][:max_candidates]
        if not cand:
            continue
        depths = np.stack([cam.pose.transform(centroids[fi])[:, 2] for cam in cameras])
        best, _ = facade_gsd(vis, cameras, depths, fi)
        g = float(gsd) if gsd else best
        if not np.isfinite(g) or g <= 0:
            continue
        usable.append((f, tuple(sorted(cand)), g, best))
    if not usable:
        return PageLayout([], np.zeros(0, np.int64), np.zeros(0, np.int32),
                          np.zeros((0, 3, 2)), []), [], np.full((len(faces), 3, 2), np.nan)
    sizes = np.array([f.size / g for f, _, g, _ in usable])  # texels, float
    # cap the total texel count, then each façade to the page
    scale = min(1.0, np.sqrt(max_texels / max(np.prod(sizes + 2 * PAD, axis=1).sum(), 1.0)))
    placements_in = []
    for (f, cand, g, best), sz in zip(usable, sizes):
        g_eff = g / scale
        limit = (page_size - 2 * PAD - 1) / np.maximum(f.size, 1e-9)
        g_eff = max(g_eff, 1.0 / limit.min())
        placements_in.append((f, cand, g_eff, best))
    dims = np.array([np.ceil(f.size / g).astype(int) + 2 * PAD for f, _, g, _ in placements_in])
    dims = np.maximum(dims, 1 + 2 * PAD)
    placed, page_sizes = pack_shelves(dims, page_size)
    textures, face_l, page_l, texel_l, cand_l = [], [], [], [], []
    uvs = np.full((len(faces), 3, 2), np.nan)
    for (f, cand, g, best), p in zip(placements_in, placed):
        textures.append(FacadeTexture(f.facade_id, p.page, p.x, p.y, p.width, p.height, g,
                                      best, cand))
        fi = f.face_indices
        uv = f.to_uv(vertices[faces[fi]].reshape(-1, 3)).reshape(-1, 3, 2)
        tx = p.x + PAD + (uv[..., 0] - f.uv_min[0]) / g
        ty = p.y + PAD + (f.uv_max[1] - uv[..., 1]) / g
        texel = np.stack([tx, ty], axis=-1)
        pw, ph = page_sizes[p.page]
        uvs[fi] = texel / np.array([pw, ph])
        face_l.append(fi)
        page_l.append(np.full(len(fi), p.page, np.int32))
        texel_l.append(texel)
        cand_l.extend([cand] * len(fi))
    layout = PageLayout(page_sizes, np.concatenate(face_l).astype(np.int64),
                        np.concatenate(page_l), np.concatenate(texel_l), cand_l)
    return layout, textures, uvs
