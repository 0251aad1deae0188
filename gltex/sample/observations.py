"""Measurements of the sample scene: tie points, GCPs, control lines, GPS.

Visibility of a 3D point in a photo comes from the photo's own render (building and tree
in one pass): the point projects (true camera, with distortion) inside the image and the
rendered depth at the nearest pixel is not in front of it by more than
``0.01 * depth + 0.03`` m (so points on the surface seen, on silhouettes and on creases
count as visible; points behind the tree or the building do not).

Image measurements are the true distorted projections plus isotropic Gaussian noise:
tie points ``TIE_SIGMA_PX``, GCPs ``GCP_SIGMA_PX``, line points ``LINE_SIGMA_PX``. GCP
coordinates are exact (``sigma`` is their nominal survey accuracy); GPS centres are the
true centres plus Gaussian noise of ``GPS_SIGMA_M`` per axis.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gltex.camera import Camera, Pose

TIE_SIGMA_PX = 0.5
GCP_SIGMA_PX = 0.5
GCP_SIGMA_M = 0.02
LINE_SIGMA_PX = 0.5
LINE_STEP_M = 0.2
GPS_SIGMA_M = 3.0


def visible(camera: Camera, points: np.ndarray, labels: np.ndarray, depth: np.ndarray, *,
            margin: float = 2.0, normals: np.ndarray | None = None, min_cos: float = 0.0):
    """Which world points (n, 3) ``camera`` sees -> (mask (n,), pixels (n, 2), depth (n,)).

    ``labels``/``depth`` are the photo-sized buffers of the render. With ``normals``
    (n, 3), points must also face the camera: cos(normal, to-camera) > ``min_cos``.
    """
    px, z = camera.project(points)
    W, H = camera.intrinsics.size
    ok = (z > 0.1) & np.all(np.isfinite(px), axis=1)
    ok &= (px[:, 0] >= margin) & (px[:, 0] <= W - 1 - margin)
    ok &= (px[:, 1] >= margin) & (px[:, 1] <= H - 1 - margin)
    idx = np.flatnonzero(ok)
    c = np.rint(px[idx, 0]).astype(np.int64)
    r = np.rint(px[idx, 1]).astype(np.int64)
    d, lab = depth[r, c], labels[r, c]
    clear = (lab == 0) | (d >= z[idx] - (0.01 * z[idx] + 0.03))
    ok[idx] = clear
    if normals is not None:
        to_cam = camera.center - points
        cos = np.einsum("ij,ij->i", normals, to_cam) / np.linalg.norm(to_cam, axis=1)
        ok &= cos > min_cos
    return ok, px, z


def sample_surface(triangles: np.ndarray, weights: np.ndarray, n: int,
                   rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """``n`` points on triangles (m, 3, 3), face chosen with probability ~ ``weights``.

    Returns (points (n, 3), face index (n,)).
    """
    p = weights / weights.sum()
    face = rng.choice(len(triangles), size=n, p=p)
    a, b = rng.random(n), rng.random(n)
    flip = a + b > 1
    a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
    t = triangles[face]
    pts = t[:, 0] + a[:, None] * (t[:, 1] - t[:, 0]) + b[:, None] * (t[:, 2] - t[:, 0])
    return pts, face


@dataclass
class TieCandidates:
    """Candidate tie points (world, absolute) and what each photo saw of them."""

    points: np.ndarray          # (n, 3) world
    faces: np.ndarray           # (n,) mesh face index
    normals: np.ndarray         # (n, 3)
    seen: list = field(default_factory=list)   # per photo: (indices (k,), pixels (k, 2))

    def record(self, camera: Camera, labels, depth):
        ok, px, _ = visible(camera, self.points, labels, depth, margin=3.0,
                            normals=self.normals, min_cos=0.2)
        idx = np.flatnonzero(ok)
        self.seen.append((idx, px[idx]))


def tie_tracks(cand: TieCandidates, n_points: int, sizes, rng: np.random.Generator,
               min_views: int = 2):
    """Tracks of the first ``n_points`` candidates seen by >= ``min_views`` photos.

    Returns (candidate indices of the points (p,), per photo a tuple (point slots (k,),
    noisy xy (k, 2), true xy (k, 2))); a slot indexes the returned point array. Noise is
    ``TIE_SIGMA_PX``; observations pushed outside the image are dropped.
    """
    count = np.zeros(len(cand.points), np.int64)
    for idx, _ in cand.seen:
        count[idx] += 1
    chosen = np.flatnonzero(count >= min_views)[:n_points]
    slot = np.full(len(cand.points), -1, np.int64)
    slot[chosen] = np.arange(len(chosen))
    per_photo = []
    for (idx, px), (W, H) in zip(cand.seen, sizes):
        s = slot[idx]
        keep = s >= 0
        xy = px[keep] + rng.normal(0.0, TIE_SIGMA_PX, (int(keep.sum()), 2))
        inside = (xy[:, 0] >= 0) & (xy[:, 0] <= W - 1) & (xy[:, 1] >= 0) & (xy[:, 1] <= H - 1)
        per_photo.append((s[keep][inside], xy[inside], px[keep][inside]))
    return chosen, per_photo


def gcp_observations(camera: Camera, points: np.ndarray, labels, depth,
                     rng: np.random.Generator) -> list:
    """[(point index, noisy xy (2,))] for the GCPs ``camera`` sees (10 px from the border)."""
    ok, px, _ = visible(camera, points, labels, depth, margin=10.0)
    out = []
    for k in np.flatnonzero(ok):
        out.append((int(k), px[k] + rng.normal(0.0, GCP_SIGMA_PX, 2)))
    return out


def edge_samples(a: np.ndarray, b: np.ndarray, step: float = LINE_STEP_M) -> np.ndarray:
    n = max(2, int(np.ceil(np.linalg.norm(b - a) / step)) + 1)
    t = np.linspace(0.0, 1.0, n)[:, None]
    return a[None] * (1 - t) + b[None] * t


def line_observation(camera: Camera, samples: np.ndarray, labels, depth,
                     rng: np.random.Generator, min_points: int = 6,
                     min_extent_px: float = 40.0):
    """Noisy distorted projections (k, 2) of the visible samples of one edge, or None."""
    ok, px, _ = visible(camera, samples, labels, depth, margin=3.0)
    if ok.sum() < min_points:
        return None
    p = px[ok]
    if np.linalg.norm(p.max(0) - p.min(0)) < min_extent_px:
        return None
    return p + rng.normal(0.0, LINE_SIGMA_PX, p.shape)


PERTURB_SHIFT_M = (0.3, 0.7)
PERTURB_ANGLE_DEG = (0.7, 1.3)
PERTURB_POINT_M = (0.1, 0.3)
PERTURBATION_DOC = (f"camera centres moved {PERTURB_SHIFT_M[0]}-{PERTURB_SHIFT_M[1]} m and "
                    f"rotated {PERTURB_ANGLE_DEG[0]}-{PERTURB_ANGLE_DEG[1]} deg about random "
                    f"axes; 3D points moved {PERTURB_POINT_M[0]}-{PERTURB_POINT_M[1]} m in "
                    "random directions; 2D observations as in sparse/")


def _random_unit(rng: np.random.Generator, n: int | None = None) -> np.ndarray:
    d = rng.normal(size=3 if n is None else (n, 3))
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def perturb_pose(pose: Pose, rng: np.random.Generator, shift=PERTURB_SHIFT_M,
                 angle_deg=PERTURB_ANGLE_DEG) -> Pose:
    """The pose with its centre moved ``shift`` m and rotated ``angle_deg`` degrees
    (uniform in the ranges, random directions and axes)."""
    from scipy.spatial.transform import Rotation

    d = _random_unit(rng) * rng.uniform(*shift)
    axis = _random_unit(rng)
    dR = Rotation.from_rotvec(axis * np.deg2rad(rng.uniform(*angle_deg))).as_matrix()
    return Pose.from_center(dR @ pose.R, pose.center + d)


def perturb_points(points3d: dict, rng: np.random.Generator, shift=PERTURB_POINT_M) -> dict:
    """COLMAP points3D with each position moved ``shift`` m in a random direction
    (tracks, colours and errors kept)."""
    from dataclasses import replace

    ids = sorted(points3d)
    d = _random_unit(rng, len(ids)) * rng.uniform(*shift, size=(len(ids), 1))
    return {i: replace(points3d[i], xyz=points3d[i].xyz + d[k]) for k, i in enumerate(ids)}


def gps_position(center: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    return np.asarray(center, np.float64) + rng.normal(0.0, GPS_SIGMA_M, 3)
