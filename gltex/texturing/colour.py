"""Colour adjustment between photos: one exposure gain per photo and channel.

Observations are colours of the same surface points in the photos that see them (the
label buffer decides visibility exactly: a point counts for a photo only when the
photo's pixel there shows the point's own triangle). The gains solve, in the log
domain and by least squares with the points' unknown true colours,

    log g_i + log c_ip  ~  r_p        for every photo i that sees point p,

with Huber weights against outliers (a tree in one photo) and the gauge
``mean_i log g_i = 0`` (the overall brightness is left as the photos have it).
Gains multiply the photo's 8-bit sRGB values (exposure scales sRGB values by a
constant too, away from the dark toe and clipped highlights).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gltex.camera import Camera


def sample_surface_points(vertices: np.ndarray, faces: np.ndarray, n: int, seed: int = 0
                          ) -> tuple[np.ndarray, np.ndarray]:
    """(points (n, 3), face index (n,)): area-weighted random points on the mesh."""
    rng = np.random.default_rng(seed)
    tri = vertices[faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    if area.sum() <= 0:
        return np.zeros((0, 3)), np.zeros(0, np.int64)
    face = rng.choice(len(faces), size=n, p=area / area.sum())
    a, b = rng.random(n), rng.random(n)
    flip = a + b > 1
    a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
    t = tri[face]
    pts = t[:, 0] + a[:, None] * (t[:, 1] - t[:, 0]) + b[:, None] * (t[:, 2] - t[:, 0])
    return pts, face.astype(np.int64)


@dataclass
class ColourObservations:
    """Collects (photo, point, mean RGB of a 3x3 window) for the sample points."""

    points: np.ndarray
    point_face: np.ndarray
    photo: list[np.ndarray] = field(default_factory=list)
    point: list[np.ndarray] = field(default_factory=list)
    rgb: list[np.ndarray] = field(default_factory=list)

    def add(self, photo_index: int, camera: Camera, labels: np.ndarray, image: np.ndarray
            ) -> None:
        """Record the sample points that ``labels`` shows unoccluded in this photo: the
        mean of the 3 x 3 window of ``image`` (h, w, 3) uint8 around each one's pixel.
        The nine window pixels are gathered by flat ``take`` (0.4 us per point; a box
        filter over the photo costs 45-215 ms, mostly the page faults of its fresh
        36 MB result)."""
        if len(self.points) == 0:
            return
        ix, iy, ok = camera.pixel_indices(self.points, labels.shape, border=1)
        idx = np.nonzero(ok)[0]
        w = labels.shape[1]
        at = iy[idx] * w + ix[idx]  # flat pixel indices: take() is many times faster than
        seen = np.ravel(labels).take(at) == self.point_face[idx] + 1  # 2-D fancy indexing
        idx, at = idx[seen], at[seen]
        if idx.size == 0:
            return
        rows = np.ascontiguousarray(image).reshape(-1, image.shape[2])
        acc = np.zeros((idx.size, 3), np.uint16)
        for off in (-w - 1, -w, -w + 1, -1, 0, 1, w - 1, w, w + 1):
            acc += rows.take(at + off, axis=0)
        self.photo.append(np.full(idx.size, photo_index, np.int64))
        self.point.append(idx)
        self.rgb.append(acc / 9.0)


def _stable_order(keys: np.ndarray, n: int) -> np.ndarray:
    """np.argsort(keys, kind="stable") for keys in [0, n); as uint16 (radix sort) if they fit."""
    return np.argsort(keys.astype(np.uint16) if n <= 1 << 16 else keys, kind="stable")


def solve_gains(obs: ColourObservations, n_photos: int, *, iterations: int = 60,
                huber: float = 0.1, limits: tuple[float, float] = (0.25, 4.0),
                held: np.ndarray | None = None) -> np.ndarray:
    """(n_photos, 3) multiplicative gains; 1 for photos without overlaps.

    Alternating least squares: the points' true log colours given the gains, then the
    gains given the true colours (gauge ``mean log g = 0`` over the photos with
    observations), Huber reweighting every 5 iterations, gains clipped to ``limits``.
    ``held`` (n_photos, 3), NaN rows for the photos to solve: the other photos keep
    their given gains, and fix the gauge when any of them has observations (a pose
    update re-solves the moved photos' gains only).
    The per-point and per-photo weighted sums are sparse products with the weighted
    photo-point incidence (the weighted sums of the log colours and of the weights only
    change with the weights); tests/gain_reference.py keeps the straightforward form.
    """
    from scipy.sparse import csr_matrix

    gains = np.ones((n_photos, 3))
    fixed = np.zeros(n_photos, bool)
    if held is not None:
        held = np.asarray(held, np.float64).reshape(n_photos, 3)
        fixed = np.isfinite(held).all(axis=1)
        gains[fixed] = held[fixed]
    if not obs.photo:
        return gains
    photo = np.concatenate(obs.photo)
    point = np.concatenate(obs.point)
    rgb = np.concatenate(obs.rgb)
    # away from the dark toe and clipped highlights (min / max over the channels, written
    # out: rgb.min(1) is several times slower on (m, 3))
    keep = np.minimum(np.minimum(rgb[:, 0], rgb[:, 1]), rgb[:, 2]) >= 8.0
    keep &= np.maximum(np.maximum(rgb[:, 0], rgb[:, 1]), rgb[:, 2]) <= 247.0
    photo, point, rgb = photo[keep], point[keep], rgb[keep]
    seen_by = np.bincount(point, minlength=len(obs.points))
    multi = seen_by[point] >= 2
    photo, point, logc = photo[multi], point[multi], np.log(rgb[multi])
    if photo.size == 0:
        return gains
    n_pts = len(obs.points)
    has = np.bincount(photo, minlength=n_photos) > 0
    a_held = np.log(gains[fixed]).T  # (3, n held)
    gauge = has & ~fixed if not (has & fixed).any() else None

    # Observations sorted by point; arrays are channel-major and ravelled (entry
    # c * m + k is observation k in channel c), so that row c * n_pts + p of the
    # incidence P holds the observations of point p in channel c, contiguously. Q is the
    # same incidence by photo (rows c * n_photos + i) with its entries in the order
    # `q_order`. The entries of both are the observations' weights.
    order = _stable_order(point, n_pts)
    photo, point = photo[order], point[order]
    logc = np.ascontiguousarray(logc[order].T).ravel()
    m = photo.size
    chan = np.arange(3)[:, None]
    p_row = (point + n_pts * chan).ravel()  # row of P = column of Q, per entry
    p_col = (photo + n_photos * chan).ravel()  # column of P = row of Q, per entry
    q_order = (_stable_order(photo, n_photos) + m * chan).ravel()
    p_ptr = np.concatenate(([0], np.cumsum(np.bincount(p_row, minlength=3 * n_pts))))
    q_ptr = np.concatenate(([0], np.cumsum(np.bincount(p_col, minlength=3 * n_photos))))
    P = csr_matrix((np.ones(3 * m), p_col, p_ptr), shape=(3 * n_pts, 3 * n_photos))
    Q = csr_matrix((np.ones(3 * m), p_row[q_order], q_ptr), shape=(3 * n_photos, 3 * n_pts))
    w, wq = P.data, Q.data  # the weights, in the order of P and of Q (updated in place)
    logc_q = logc[q_order]
    q_has = q_ptr[:-1] < q_ptr[1:]
    q_start = q_ptr[:-1][q_has]
    buf = np.empty(3 * m)

    def photo_sums(values):
        """Sums over each photo's (contiguous) entries in the order of Q."""
        out = np.zeros(3 * n_photos)
        out[q_has] = np.add.reduceat(values, q_start)
        return out

    def weight_sums():
        """The sums per point and per photo that only change with the weights:
        sum w log c and sum w."""
        np.take(w, q_order, out=wq, mode="clip")
        return (np.bincount(p_row, np.multiply(w, logc, out=buf), 3 * n_pts),
                np.maximum(np.bincount(p_row, w, 3 * n_pts), 1e-12),
                photo_sums(np.multiply(wq, logc_q, out=buf)), photo_sums(wq))

    wlogc_pt, w_pt, wlogc_ph, den = weight_sums()
    a = np.zeros((3, n_photos))
    a[:, fixed] = a_held
    for it in range(iterations):
        # true colour of each point given the gains: sum w (a + log c) / sum w
        r = (P @ a.ravel() + wlogc_pt) / w_pt
        # gains given the true colours: sum w (r - log c) / sum w
        num = Q @ r - wlogc_ph
        a = np.where(den > 0, num / np.maximum(den, 1e-12), 0.0).reshape(3, n_photos)
        a[:, fixed] = a_held
        if gauge is not None:
            a[:, gauge] -= a[:, gauge].mean(axis=1, keepdims=True)
        if it % 5 == 4:  # Huber reweighting: w = 1 for |res| <= huber, else huber / |res|
            res = np.take(a.ravel(), p_col, out=w, mode="clip")
            res += logc
            res -= np.take(r, p_row, out=buf, mode="clip")
            np.abs(res, out=res)
            np.maximum(res, 1e-12, out=res)
            np.divide(huber, res, out=res)
            np.minimum(res, 1.0, out=w)
            wlogc_pt, w_pt, wlogc_ph, den = weight_sums()
    gains = np.clip(np.exp(a.T), *limits)
    gains[fixed] = held[fixed] if held is not None else gains[fixed]
    return gains
