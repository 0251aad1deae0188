"""Pinhole camera with OpenCV lens distortion, in the conventions of CONVENTIONS.md.

Frames
    world   right-handed, Z up, metres.
    camera  OpenCV / COLMAP: ``x_cam = R @ X_world + t``; looks along +z, x right, y down.
    pixels  OpenCV: the centre of the top-left pixel is (0, 0); (x, y) = (column, row).

Distortion is OpenCV's Brown-Conrady model on normalised coordinates with coefficients
``(k1, k2, p1, p2, k3, k4, k5, k6)`` (rational model when any of k4..k6 is non-zero).
``cv2.projectPoints`` is the reference the tests compare against. ``distort_normalized``
(and its inverse ``undistort_normalized``, its derivatives ``distortion_jacobians``) is the
one numpy implementation: cameras, the adjustment (per-observation coefficients) and the
orthophoto call it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gltex.errors import InputError

N_DIST = 8  # k1 k2 p1 p2 k3 k4 k5 k6


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=np.float64, copy=True)
    a.setflags(write=False)
    return a


def _coefficients(dist: np.ndarray, dtype) -> list[np.ndarray]:
    """The 8 coefficients k1 k2 p1 p2 k3 k4 k5 k6 of ``dist`` (..., 8) as 8 arrays (...)
    of ``dtype`` (float32 points keep float32 arithmetic)."""
    d = np.asarray(dist, dtype=np.float64)
    if d.shape[-1] != N_DIST:
        raise InputError(f"distortion needs {N_DIST} coefficients per camera, got {d.shape}")
    if dtype == np.float32:
        d = d.astype(np.float32)
    return list(np.moveaxis(d, -1, 0))


def distort_normalized(xy: np.ndarray, dist: np.ndarray) -> np.ndarray:
    """OpenCV's Brown-Conrady model: undistorted normalised coordinates ``xy`` (..., 2)
    -> distorted normalised (..., 2).

    ``dist`` holds (k1, k2, p1, p2, k3, k4, k5, k6): one camera's (8,), or per point
    (..., 8) broadcasting against ``xy``'s leading axes (the adjustment projects every
    observation with its own camera's coefficients). With the rational terms k4..k6 zero
    the denominator is exactly 1. float32 ``xy`` is computed in float32, anything else in
    float64. The one numpy implementation of the model (CONVENTIONS.md): shaders/ holds
    the GLSL one, cv2.projectPoints is the tests' reference.
    """
    xy = np.asarray(xy)
    if xy.dtype != np.float32:
        xy = xy.astype(np.float64, copy=False)
    k1, k2, p1, p2, k3, k4, k5, k6 = _coefficients(dist, xy.dtype)
    x, y = xy[..., 0], xy[..., 1]
    r2 = x * x + y * y
    radial = (1 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1 + r2 * (k4 + r2 * (k5 + r2 * k6)))
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    return np.stack([xd, yd], axis=-1)


def distortion_jacobians(xy: np.ndarray, dist: np.ndarray, *, coefficients: bool = False):
    """The model of ``distort_normalized`` and its derivatives at ``xy`` (..., 2), float64,
    ``dist`` (8,) or (..., 8) as there -> (distorted (..., 2), d distorted / d xy
    (..., 2, 2)), plus d distorted / d (k1, k2, p1, p2) (..., 2, 4) with ``coefficients``
    (the adjustment's self-calibration)."""
    xy = np.asarray(xy, dtype=np.float64)
    k1, k2, p1, p2, k3, k4, k5, k6 = _coefficients(dist, np.float64)
    x, y = xy[..., 0], xy[..., 1]
    r2 = x * x + y * y
    num = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
    den = 1 + r2 * (k4 + r2 * (k5 + r2 * k6))
    radial = num / den
    drad = ((k1 + r2 * (2 * k2 + 3 * k3 * r2)) * den
            - num * (k4 + r2 * (2 * k5 + 3 * k6 * r2))) / (den * den)  # d radial / d r2
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    shape = np.broadcast_shapes(x.shape, np.shape(k1))
    J = np.empty(shape + (2, 2))
    J[..., 0, 0] = radial + x * drad * 2 * x + 2 * p1 * y + p2 * 6 * x
    J[..., 0, 1] = x * drad * 2 * y + 2 * p1 * x + p2 * 2 * y
    J[..., 1, 0] = y * drad * 2 * x + p1 * 2 * x + 2 * p2 * y
    J[..., 1, 1] = radial + y * drad * 2 * y + p1 * 6 * y + 2 * p2 * x
    distorted = np.stack([xd, yd], axis=-1)
    if not coefficients:
        return distorted, J
    Jk = np.empty(shape + (2, 4))
    Jk[..., 0, 0], Jk[..., 1, 0] = x * r2 / den, y * r2 / den
    Jk[..., 0, 1], Jk[..., 1, 1] = x * r2 * r2 / den, y * r2 * r2 / den
    Jk[..., 0, 2], Jk[..., 1, 2] = 2 * x * y, r2 + 2 * y * y
    Jk[..., 0, 3], Jk[..., 1, 3] = r2 + 2 * x * x, 2 * x * y
    return distorted, J, Jk


def undistort_step(xy: np.ndarray, xy_d: np.ndarray, dist: np.ndarray) -> np.ndarray:
    """One Gauss-Newton step of ``distort_normalized(xy, dist) = xy_d``, updating ``xy``
    (..., 2) float64 in place; returns the residual before the step."""
    distorted, J = distortion_jacobians(xy, dist)
    residual = distorted - xy_d
    det = J[..., 0, 0] * J[..., 1, 1] - J[..., 0, 1] * J[..., 1, 0]
    det = np.where(np.abs(det) < 1e-12, 1e-12, det)
    dx = (J[..., 1, 1] * residual[..., 0] - J[..., 0, 1] * residual[..., 1]) / det
    dy = (-J[..., 1, 0] * residual[..., 0] + J[..., 0, 0] * residual[..., 1]) / det
    xy[..., 0] -= dx
    xy[..., 1] -= dy
    return residual


def undistort_normalized(xy_d: np.ndarray, dist: np.ndarray, *, iterations: int = 50,
                         tol: float = 1e-12) -> np.ndarray:
    """Inverse of ``distort_normalized``: distorted normalised coordinates (..., 2) ->
    undistorted normalised (..., 2), float64; ``dist`` (8,) or (..., 8) as there.

    Gauss-Newton on ``distort(xy) = xy_d`` with the analytic 2x2 Jacobian, started from
    the distorted point, until the largest residual is under ``tol`` (then one step more)
    or after ``iterations`` steps; converges to < 1e-10 (normalised) inside the image for
    the distortions real lenses have (the tests check 1e-4 px after re-projection).
    Quadratic convergence leaves the result a smooth function of ``dist`` at machine
    precision, as finite differences need.
    """
    xy_d = np.asarray(xy_d, dtype=np.float64)
    if not np.any(np.asarray(dist) != 0.0):
        return xy_d.copy()
    shape = np.broadcast_shapes(xy_d.shape, np.shape(dist)[:-1] + (2,))
    xy = np.array(np.broadcast_to(xy_d, shape), dtype=np.float64)
    for _ in range(iterations):
        residual = undistort_step(xy, xy_d, dist)
        if np.max(np.abs(residual), initial=0.0) < tol:
            break
    return xy


@dataclass(frozen=True, eq=False)
class Intrinsics:
    """Image size in pixels, focal lengths and principal point in pixels, distortion.

    ``dist`` always holds 8 coefficients (k1, k2, p1, p2, k3, k4, k5, k6); shorter input
    is zero-padded.
    """

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    dist: np.ndarray = field(default_factory=lambda: np.zeros(N_DIST))

    def __post_init__(self):
        dist = np.zeros(N_DIST)
        given = np.asarray(self.dist, dtype=np.float64).ravel()
        if given.size > N_DIST:
            raise InputError(f"at most {N_DIST} distortion coefficients, got {given.size}")
        dist[: given.size] = given
        object.__setattr__(self, "dist", _readonly(dist))
        object.__setattr__(self, "width", int(self.width))
        object.__setattr__(self, "height", int(self.height))
        for name in ("fx", "fy", "cx", "cy"):
            object.__setattr__(self, name, float(getattr(self, name)))
        if self.width <= 0 or self.height <= 0:
            raise InputError(f"image size must be positive, got {self.width}x{self.height}")
        values = np.array([self.fx, self.fy, self.cx, self.cy, *dist])
        if not np.all(np.isfinite(values)):
            raise InputError(f"intrinsics contain NaN or inf: {values.tolist()}")
        if self.fx <= 0 or self.fy <= 0:
            raise InputError(f"focal lengths must be positive, got fx={self.fx} fy={self.fy}")

    @property
    def K(self) -> np.ndarray:
        """(3, 3) calibration matrix, pixels."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels."""
        return (self.width, self.height)

    @property
    def has_distortion(self) -> bool:
        return bool(np.any(self.dist != 0.0))

    @property
    def opencv_dist(self) -> np.ndarray:
        """Distortion vector in the form cv2 expects: 5 terms, or 8 with the rational model."""
        return self.dist.copy() if np.any(self.dist[5:] != 0.0) else self.dist[:5].copy()

    def replace(self, **changes) -> "Intrinsics":
        values = dict(width=self.width, height=self.height, fx=self.fx, fy=self.fy,
                      cx=self.cx, cy=self.cy, dist=self.dist)
        values.update(changes)
        return Intrinsics(**values)

    # --- distortion on normalised coordinates -------------------------------------------

    def distort(self, xy: np.ndarray) -> np.ndarray:
        """Undistorted normalised coordinates (n, 2) -> distorted normalised (n, 2)
        (``distort_normalized`` with this camera's coefficients)."""
        return distort_normalized(np.asarray(xy, dtype=np.float64), self.dist)

    def undistort(self, xy_d: np.ndarray, *, iterations: int = 50, tol: float = 1e-12
                  ) -> np.ndarray:
        """Distorted normalised coordinates (n, 2) -> undistorted normalised (n, 2)
        (``undistort_normalized`` with this camera's coefficients)."""
        return undistort_normalized(xy_d, self.dist, iterations=iterations, tol=tol)

    def undistort_step(self, xy: np.ndarray, xy_d: np.ndarray) -> np.ndarray:
        """One Gauss-Newton step of ``distort(xy) = xy_d``, updating ``xy`` (n, 2) in place;
        returns the residual before the step."""
        return undistort_step(xy, xy_d, self.dist)

    # --- pixels <-> normalised ----------------------------------------------------------

    def pixels_from_normalized(self, xy_d: np.ndarray) -> np.ndarray:
        """Distorted normalised coordinates (n, 2) -> pixels (n, 2), OpenCV origin."""
        xy_d = np.asarray(xy_d, dtype=np.float64)
        return np.stack([self.fx * xy_d[..., 0] + self.cx, self.fy * xy_d[..., 1] + self.cy], -1)

    def normalized_from_pixels(self, px: np.ndarray) -> np.ndarray:
        """Pixels (n, 2) -> distorted normalised coordinates (n, 2)."""
        px = np.asarray(px, dtype=np.float64)
        return np.stack([(px[..., 0] - self.cx) / self.fx, (px[..., 1] - self.cy) / self.fy], -1)

    def undistort_pixels(self, px: np.ndarray) -> np.ndarray:
        """Distorted pixels (n, 2) -> the pixels an ideal pinhole camera with the same K sees."""
        xy = self.undistort(self.normalized_from_pixels(px))
        return np.stack([self.fx * xy[..., 0] + self.cx, self.fy * xy[..., 1] + self.cy], -1)

    def distort_pixels(self, px: np.ndarray) -> np.ndarray:
        """Ideal pinhole pixels (n, 2) -> distorted pixels (n, 2)."""
        return self.pixels_from_normalized(self.distort(self.normalized_from_pixels(px)))


@dataclass(frozen=True, eq=False)
class Pose:
    """Rigid transform ``cam_from_world``: ``x_cam = R @ X_world + t`` (metres)."""

    R: np.ndarray
    t: np.ndarray

    def __post_init__(self):
        R = np.asarray(self.R, dtype=np.float64)
        t = np.asarray(self.t, dtype=np.float64).ravel()
        if R.shape != (3, 3) or t.shape != (3,):
            raise InputError(f"pose needs R (3, 3) and t (3,), got {R.shape} and {t.shape}")
        if not (np.all(np.isfinite(R)) and np.all(np.isfinite(t))):
            raise InputError("pose contains NaN or inf")
        if np.abs(R @ R.T - np.eye(3)).max() > 1e-6 or np.linalg.det(R) < 0:
            raise InputError("pose rotation is not a proper rotation matrix")
        object.__setattr__(self, "R", _readonly(R))
        object.__setattr__(self, "t", _readonly(t))

    @classmethod
    def identity(cls) -> "Pose":
        return cls(np.eye(3), np.zeros(3))

    @classmethod
    def from_center(cls, R: np.ndarray, center: np.ndarray) -> "Pose":
        """Pose from the world-to-camera rotation and the camera centre in world (m)."""
        R = np.asarray(R, dtype=np.float64)
        return cls(R, -R @ np.asarray(center, dtype=np.float64))

    @classmethod
    def look_at(cls, center, target, up=(0.0, 0.0, 1.0)) -> "Pose":
        """Camera at ``center`` looking at ``target`` with image 'up' towards world ``up``."""
        center = np.asarray(center, dtype=np.float64)
        z = np.asarray(target, dtype=np.float64) - center
        z /= np.linalg.norm(z)
        x = np.cross(z, np.asarray(up, dtype=np.float64))  # image x right (forward x up)
        if np.linalg.norm(x) < 1e-9:
            raise InputError("look_at: viewing direction is parallel to 'up'")
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        return cls.from_center(np.stack([x, y, z]), center)

    @classmethod
    def from_quaternion(cls, qvec, t) -> "Pose":
        """From COLMAP's (qw, qx, qy, qz) of ``cam_from_world`` and t."""
        return cls(rotation_from_quaternion(qvec), t)

    @property
    def quaternion(self) -> np.ndarray:
        """(qw, qx, qy, qz) with qw >= 0, as COLMAP writes it."""
        return quaternion_from_rotation(self.R)

    @property
    def center(self) -> np.ndarray:
        """Camera centre in world coordinates: ``C = -R.T @ t``."""
        return -self.R.T @ self.t

    @property
    def matrix(self) -> np.ndarray:
        """(4, 4) homogeneous cam_from_world."""
        M = np.eye(4)
        M[:3, :3] = self.R
        M[:3, 3] = self.t
        return M

    def transform(self, X_world: np.ndarray) -> np.ndarray:
        """World points (n, 3) -> camera coordinates (n, 3)."""
        return np.asarray(X_world, dtype=np.float64) @ self.R.T + self.t

    def relative_to(self, origin: np.ndarray) -> "Pose":
        """The same camera for world points expressed relative to ``origin`` (X - origin)."""
        return Pose(self.R, self.t + self.R @ np.asarray(origin, dtype=np.float64))


def rotation_from_quaternion(qvec) -> np.ndarray:
    """Unit quaternion (qw, qx, qy, qz), Hamilton convention as in COLMAP -> (3, 3)."""
    q = np.asarray(qvec, dtype=np.float64).ravel()
    n = np.linalg.norm(q)
    if q.shape != (4,) or not np.isfinite(n) or n < 1e-12:
        raise InputError(f"invalid quaternion {q.tolist()}")
    w, x, y, z = q / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def quaternion_from_rotation(R: np.ndarray) -> np.ndarray:
    """(3, 3) rotation -> unit quaternion (qw, qx, qy, qz) with qw >= 0.

    The method and arithmetic of scipy's ``Rotation.from_matrix`` (so that written poses
    stay bitwise as they were; a tie-point-only adjustment is ill-conditioned enough to
    turn rounding-level differences into micrometres): a matrix whose Gram matrix is not
    the identity to ``np.isclose(atol=1e-12)`` is first replaced by its nearest rotation
    (the polar factor U V^T), then Markley's formula takes the largest of the diagonal
    and the trace, so it never divides by a small number. Written here so that a
    texturing run does not import scipy.spatial (0.1 s) for the glb's root rotation."""
    m = np.asarray(R, dtype=np.float64).reshape(3, 3)
    if not np.isclose(m @ m.T, np.eye(3), atol=1e-12).all():
        U, _, Vt = np.linalg.svd(m, full_matrices=False)
        m = U @ Vt
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    choice = int(np.argmax([m[0, 0], m[1, 1], m[2, 2], trace]))
    q = np.empty(4)  # x, y, z, w
    if choice == 3:
        q[:] = (m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1], 1 + trace)
    else:
        i = choice
        j, k = (i + 1) % 3, (i + 2) % 3
        q[i] = 1 - trace + 2 * m[i, i]
        q[j] = m[j, i] + m[i, j]
        q[k] = m[k, i] + m[i, k]
        q[3] = m[k, j] - m[j, k]
    q /= np.sqrt(q @ q)
    q = np.array([q[3], q[0], q[1], q[2]])
    return -q if q[0] < 0 else q


@dataclass(frozen=True, eq=False)
class Camera:
    """One photo's camera: intrinsics, pose and the photo's name."""

    intrinsics: Intrinsics
    pose: Pose
    name: str = ""

    @property
    def center(self) -> np.ndarray:
        return self.pose.center

    def project(self, X_world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points (n, 3) -> (distorted pixels (n, 2), depth along camera z (n,), m).

        Points behind the camera (depth <= 0) get pixels too; callers mask on depth.
        """
        Xc = self.pose.transform(X_world)
        z = Xc[..., 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            xy = Xc[..., :2] / z[..., None]
        return self.intrinsics.pixels_from_normalized(self.intrinsics.distort(xy)), z

    def pixel_indices(self, X_world: np.ndarray, shape: tuple[int, int], border: int = 0
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(col, row, ok) of the pixel nearest to each world point's projection, (n,) each;
        ok where the point is in front of the camera and the pixel lies at least
        ``border`` pixels inside an image of ``shape`` (rows, cols)."""
        px, z = self.project(X_world)
        front = (z > 0) & np.isfinite(px).all(axis=1)
        px = np.where(front[:, None], np.clip(px, -1e9, 1e9), -1e9)  # behind: off the image
        ix = np.rint(px[:, 0]).astype(np.int64)
        iy = np.rint(px[:, 1]).astype(np.int64)
        h, w = shape
        ok = front & (ix >= border) & (iy >= border) & (ix < w - border) & (iy < h - border)
        return ix, iy, ok

    def rays(self, px: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distorted pixels (n, 2) -> (origin (3,), unit directions (n, 3)) in world.

        The ray through pixel ``px`` of the real (distorted) photo: it hits every world point
        that ``project`` maps to ``px``.
        """
        xy = self.intrinsics.undistort(self.intrinsics.normalized_from_pixels(px))
        d_cam = np.concatenate([xy, np.ones(xy.shape[:-1] + (1,))], axis=-1)
        d_world = d_cam @ self.pose.R  # R.T @ d for each row
        d_world /= np.linalg.norm(d_world, axis=-1, keepdims=True)
        return self.center, d_world

    def unproject(self, px: np.ndarray, depth: np.ndarray) -> np.ndarray:
        """Distorted pixels (n, 2) and depth along camera z (n,) -> world points (n, 3)."""
        xy = self.intrinsics.undistort(self.intrinsics.normalized_from_pixels(px))
        Xc = np.concatenate([xy, np.ones(xy.shape[:-1] + (1,))], axis=-1)
        Xc = Xc * np.asarray(depth, dtype=np.float64)[..., None]
        return (Xc - self.pose.t) @ self.pose.R


# --- photogrammetric exterior orientation ----------------------------------------------

def opk_rotation(omega: float, phi: float, kappa: float) -> np.ndarray:
    """World-to-image rotation M from omega, phi, kappa (radians).

    The classical photogrammetric sequence: rotate the object frame by omega about X,
    then phi about the once-rotated Y, then kappa about the twice-rotated Z, so that
    ``M = Rz(kappa) @ Ry(phi) @ Rx(omega)`` with elementary rotations of *axes*
    (passive). Image space coordinates are ``M @ (X - X0)``, image y up, camera looking
    along -z (Kraus, Photogrammetry vol. 1; Wolf & Dewitt, eq. C-33).
    """
    so, co = np.sin(omega), np.cos(omega)
    sp, cp = np.sin(phi), np.cos(phi)
    sk, ck = np.sin(kappa), np.cos(kappa)
    return np.array([
        [cp * ck, co * sk + so * sp * ck, so * sk - co * sp * ck],
        [-cp * sk, co * ck - so * sp * sk, so * ck + co * sp * sk],
        [sp, -so * cp, co * cp],
    ])


def opk_from_rotation(M: np.ndarray) -> tuple[float, float, float]:
    """Inverse of ``opk_rotation``: (omega, phi, kappa) in radians, phi in [-pi/2, pi/2]."""
    M = np.asarray(M, dtype=np.float64)
    phi = np.arcsin(np.clip(M[2, 0], -1.0, 1.0))
    omega = np.arctan2(-M[2, 1], M[2, 2])
    kappa = np.arctan2(-M[1, 0], M[0, 0])
    return float(omega), float(phi), float(kappa)


_CV_FROM_PHOTO = np.diag([1.0, -1.0, -1.0])  # image y up / looks -z  ->  y down / looks +z


def pose_from_opk(omega: float, phi: float, kappa: float, X0) -> Pose:
    """Photogrammetric exterior orientation (radians; centre X0 in world) -> cam_from_world.

    ``R_cv = diag(1, -1, -1) @ M`` and ``t = -R_cv @ X0`` (CONVENTIONS.md).
    """
    R_cv = _CV_FROM_PHOTO @ opk_rotation(omega, phi, kappa)
    return Pose.from_center(R_cv, X0)


def opk_from_pose(pose: Pose) -> tuple[float, float, float, np.ndarray]:
    """cam_from_world -> (omega, phi, kappa) in radians and the centre X0 (3,)."""
    M = _CV_FROM_PHOTO @ pose.R
    omega, phi, kappa = opk_from_rotation(M)
    return omega, phi, kappa, pose.center


# --- OpenGL ------------------------------------------------------------------------------

def gl_projection(intr: Intrinsics, near: float, far: float) -> np.ndarray:
    """(4, 4) row-major OpenGL projection for camera coordinates (OpenCV frame, +z ahead).

    An undistorted OpenCV pixel (u, v) lands at window coordinate (u + 0.5, v + 0.5):
    framebuffer row r holds image row r, so a framebuffer read back with moderngl
    (first row first) is already in image order and no vertical flip is needed. The
    mapping keeps the camera frame's handedness, so front faces appear clockwise in
    window space; gltex renders without face culling and tests facing analytically.
    NDC z runs from -1 at ``near`` to +1 at ``far`` (both along camera z, metres).
    """
    if not (0 < near < far):
        raise InputError(f"need 0 < near < far, got near={near} far={far}")
    W, H = intr.width, intr.height
    P = np.zeros((4, 4))
    P[0, 0] = 2.0 * intr.fx / W
    P[0, 2] = (2.0 * intr.cx + 1.0) / W - 1.0
    P[1, 1] = 2.0 * intr.fy / H
    P[1, 2] = (2.0 * intr.cy + 1.0) / H - 1.0
    P[2, 2] = (far + near) / (far - near)
    P[2, 3] = -2.0 * far * near / (far - near)
    P[3, 2] = 1.0
    return P


def gl_matrix_bytes(M: np.ndarray) -> bytes:
    """A row-major (4, 4) numpy matrix as the column-major float32 bytes GLSL mat4 expects."""
    return np.ascontiguousarray(np.asarray(M, dtype=np.float64).T, dtype=np.float32).tobytes()


# --- panoramic line cameras (gltex.panoramic) ---------------------------------------------

def __getattr__(name: str):
    """``from gltex.camera import PanoramicCamera`` (and PanoramicIntrinsics): the classes
    live in gltex.panoramic, which imports this module, so they are looked up lazily."""
    if name in ("PanoramicCamera", "PanoramicIntrinsics"):
        from gltex import panoramic

        return getattr(panoramic, name)
    raise AttributeError(f"module 'gltex.camera' has no attribute {name!r}")
