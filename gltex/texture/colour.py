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
        """Record the sample points that ``labels`` shows unoccluded in this photo."""
        if len(self.points) == 0:
            return
        ix, iy, ok = camera.pixel_indices(self.points, labels.shape, border=1)
        idx = np.nonzero(ok)[0]
        idx = idx[labels[iy[idx], ix[idx]] == self.point_face[idx] + 1]
        if idx.size == 0:
            return
        acc = np.zeros((idx.size, 3))
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                acc += image[iy[idx] + dy, ix[idx] + dx].astype(np.float64)
        self.photo.append(np.full(idx.size, photo_index, np.int64))
        self.point.append(idx)
        self.rgb.append(acc / 9.0)


def solve_gains(obs: ColourObservations, n_photos: int, *, iterations: int = 60,
                huber: float = 0.1, limits: tuple[float, float] = (0.25, 4.0)) -> np.ndarray:
    """(n_photos, 3) multiplicative gains; 1 for photos without overlaps."""
    gains = np.ones((n_photos, 3))
    if not obs.photo:
        return gains
    photo = np.concatenate(obs.photo)
    point = np.concatenate(obs.point)
    rgb = np.concatenate(obs.rgb)
    keep = rgb.min(1) >= 8.0  # away from the dark toe and
    keep &= rgb.max(1) <= 247.0  # clipped highlights
    photo, point, rgb = photo[keep], point[keep], rgb[keep]
    seen_by = np.bincount(point, minlength=len(obs.points))
    multi = seen_by[point] >= 2
    photo, point, logc = photo[multi], point[multi], np.log(rgb[multi])
    if photo.size == 0:
        return gains
    n_pts = len(obs.points)
    has = np.bincount(photo, minlength=n_photos) > 0
    # one bincount per sum for the three channels: bin 3 * index + channel (the same
    # additions in the same order as one bincount per channel)
    chan = np.arange(3)
    point3 = (3 * point[:, None] + chan).ravel()
    photo3 = (3 * photo[:, None] + chan).ravel()

    def sums(index3, values, n):
        return np.bincount(index3, weights=values.ravel(), minlength=3 * n).reshape(n, 3)

    a = np.zeros((n_photos, 3))
    w = np.ones((photo.size, 3))
    for it in range(iterations):
        # true colour of each point given the gains
        r = sums(point3, w * (a[photo] + logc), n_pts) / np.maximum(
            sums(point3, w, n_pts), 1e-12)
        # gains given the true colours
        num = sums(photo3, w * (r[point] - logc), n_photos)
        den = sums(photo3, w, n_photos)
        a = np.where(den > 0, num / np.maximum(den, 1e-12), 0.0)
        a[has] -= a[has].mean(axis=0)
        if it % 5 == 4:  # Huber reweighting
            res = np.abs(a[photo] + logc - r[point])
            w = np.where(res <= huber, 1.0, huber / np.maximum(res, 1e-12))
    gains = np.exp(a)
    return np.clip(gains, *limits)
