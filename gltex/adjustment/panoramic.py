"""Bundle adjustment block of a panoramic line camera (gltex.panoramic), with
self-calibration of the line's parameters.

A separate residual block, not a bent pinhole one: observations are pixels (column, row)
of 3D points in one panorama; the unknowns are the panorama's pose (as gltex.adjustment
parametrises photos: a rotation vector ``w`` applied on the left of the initial rotation,
``R = expm([w]x) @ R0``, and the stage centre ``C`` in world, metres), any subset of its
intrinsics (``gltex.panoramic.INTRINSIC_NAMES``; by default ``SELF_CALIBRATION``: f, y0,
k1, k2, ecc_x, ecc_z, tilt_x, tilt_z) and, optionally, the 3D points themselves held by a
prior (``point_sigma_m``: e.g. points taken from a rendered depth buffer).

Residuals are ``(project(X) - pixel) / sigma_px`` (2 per observation) and, with a point
prior, ``(X - X_prior) / point_sigma_m`` (3 per point). ``PanoramicBlock.jacobian`` is
analytic (``PanoramicCamera.jacobians``); ``adjust_panorama`` solves by Levenberg-Marquardt
on the reduced camera system (points eliminated by their 3 x 3 blocks, Schur complement)
and returns the a-posteriori standard deviations of the camera parameters
(``sigma0^2 * inverse of the reduced normal matrix``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gltex.adjustment.residuals import rotation_from_vector
from gltex.camera import Pose
from gltex.errors import InputError
from gltex.panoramic import INTRINSIC_NAMES, SELF_CALIBRATION, PanoramicCamera

POSE_NAMES = ("w_x", "w_y", "w_z", "C_x", "C_y", "C_z")


@dataclass
class PanoramicBlock:
    """Observations of one panorama and the parameters adjusted.

    pixels (n, 2) measured (column, row); points (n, 3) world (initial / prior values);
    sigma_px: pixel standard deviation; calibrate: intrinsic names adjusted;
    point_sigma_m: None = points fixed, else the points are unknowns with this prior.
    """

    camera: PanoramicCamera
    pixels: np.ndarray
    points: np.ndarray
    sigma_px: float = 1.0
    calibrate: tuple = SELF_CALIBRATION
    point_sigma_m: float | None = None

    def __post_init__(self):
        self.pixels = np.asarray(self.pixels, np.float64).reshape(-1, 2)
        self.points = np.asarray(self.points, np.float64).reshape(-1, 3)
        if len(self.pixels) != len(self.points):
            raise InputError(f"{len(self.pixels)} pixels for {len(self.points)} points")
        unknown = [n for n in self.calibrate if n not in INTRINSIC_NAMES]
        if unknown:
            raise InputError(f"unknown panoramic parameters {unknown}; known: "
                             f"{', '.join(INTRINSIC_NAMES)}")
        self.calibrate = tuple(self.calibrate)
        self._intr_index = [INTRINSIC_NAMES.index(n) for n in self.calibrate]

    @property
    def camera_names(self) -> tuple:
        """Names of the camera parameter vector: pose (6) then the calibrated intrinsics."""
        return POSE_NAMES + self.calibrate

    @property
    def n_camera(self) -> int:
        return 6 + len(self.calibrate)

    def camera_at(self, c: np.ndarray) -> PanoramicCamera:
        """The camera for the camera parameter vector ``c`` (increments of w, absolute C
        and intrinsics; w = 0 is the block's camera)."""
        cam = self.camera
        R = rotation_from_vector(np.asarray(c[:3])[None])[0] @ cam.pose.R
        intr = cam.intrinsics.with_vector(c[6:], self.calibrate)
        return PanoramicCamera(intr, Pose.from_center(R, c[3:6]), cam.name)

    def initial(self) -> tuple[np.ndarray, np.ndarray]:
        """(camera vector, points (n, 3)) of the starting point."""
        c = np.concatenate([np.zeros(3), self.camera.center,
                            self.camera.intrinsics.vector(self.calibrate)])
        return c, self.points.copy()

    def residuals(self, c: np.ndarray, X: np.ndarray) -> np.ndarray:
        """Normalised residual vector: 2 per observation (image), then 3 per point
        (prior) when the points are unknowns."""
        cam = self.camera_at(c)
        r = ((cam.project(X) - self.pixels) / self.sigma_px).ravel()
        if self.point_sigma_m is None:
            return r
        return np.concatenate([r, ((X - self.points) / self.point_sigma_m).ravel()])

    def jacobian(self, c: np.ndarray, X: np.ndarray):
        """(J_camera (n, 2, n_camera), J_points (n, 2, 3)) of the image residuals at
        (c, X); the prior rows' Jacobian is the identity / point_sigma_m."""
        cam = self.camera_at(c)
        _, J_pose, J_intr, J_pts = cam.jacobians(X)
        # J_pose is at w = 0 of ``cam``; the block's w sits on the block camera's R:
        # expm([w + dw]x) = expm([J_l(w) dw]x) expm([w]x) to first order
        from gltex.adjustment.jacobians import left_jacobian

        Jl = left_jacobian(np.asarray(c[:3])[None])[0]
        J_w = J_pose[:, :, :3] @ Jl
        Jc = np.concatenate([J_w, J_pose[:, :, 3:], J_intr[:, :, self._intr_index]], 2)
        return Jc / self.sigma_px, J_pts / self.sigma_px


@dataclass
class PanoramicAdjustment:
    """Result of ``adjust_panorama``.

    camera: the adjusted camera; points: adjusted points (n, 3); names: camera parameter
    names; std: their a-posteriori standard deviations (pose: rad for w, m for C; the
    intrinsics in their units); covariance: (n_camera, n_camera); sigma0: a-posteriori
    standard deviation of unit weight; rms_px: RMS image residual (pixels);
    residuals_px (n, 2); iterations; converged.
    """

    camera: PanoramicCamera
    points: np.ndarray
    names: tuple
    std: np.ndarray
    covariance: np.ndarray
    sigma0: float
    rms_px: float
    residuals_px: np.ndarray
    iterations: int
    converged: bool
    report: dict = field(default_factory=dict)

    def std_of(self, name: str) -> float:
        return float(self.std[self.names.index(name)])


def _normal_equations(block: PanoramicBlock, c, X):
    """Reduced camera system: (S (m, m), b (m,), point solve data, cost)."""
    r = block.residuals(c, X)
    n = len(X)
    ri = r[:2 * n].reshape(n, 2)
    Jc, Jx = block.jacobian(c, X)
    U = np.einsum("nki,nkj->ij", Jc, Jc)
    gc = np.einsum("nki,nk->i", Jc, ri)
    if block.point_sigma_m is None:
        return U, gc, None, float(r @ r)
    s = block.point_sigma_m
    rp = r[2 * n:].reshape(n, 3)
    V = np.einsum("nki,nkj->nij", Jx, Jx) + np.eye(3) / s ** 2
    W = np.einsum("nki,nkj->nij", Jc, Jx)                     # (n, m, 3)
    gx = np.einsum("nki,nk->ni", Jx, ri) + rp / s
    Vinv = np.linalg.inv(V)
    WV = W @ Vinv                                              # (n, m, 3)
    S = U - np.einsum("nij,nkj->ik", WV, W)
    b = gc - np.einsum("nij,nj->i", WV, gx)
    return S, b, (W, Vinv, gx), float(r @ r)


def adjust_panorama(camera: PanoramicCamera, points: np.ndarray, pixels: np.ndarray, *,
                    sigma_px: float = 1.0, calibrate=SELF_CALIBRATION,
                    point_sigma_m: float | None = None, max_iterations: int = 50,
                    tol: float = 1e-10) -> PanoramicAdjustment:
    """Adjust one panorama's pose (and the ``calibrate`` intrinsics; the points too with
    ``point_sigma_m``) to image observations ``pixels`` (n, 2) of ``points`` (n, 3),
    by Levenberg-Marquardt with the analytic Jacobian (see the module docstring)."""
    block = PanoramicBlock(camera, pixels, points, sigma_px, tuple(calibrate), point_sigma_m)
    n, m = len(block.points), block.n_camera
    if 2 * n < m:
        raise InputError(f"{n} observations cannot determine {m} camera parameters")
    c, X = block.initial()
    S, b, pts, cost = _normal_equations(block, c, X)
    lam, it, converged = 1e-3, 0, False
    while it < max_iterations:
        it += 1
        D = np.diag(np.diag(S)) + 1e-12 * np.eye(m)
        dc = np.linalg.solve(S + lam * D, -b)
        dX = 0.0 if pts is None else -np.einsum(
            "nij,nj->ni", pts[1], pts[2] + np.einsum("nji,j->ni", pts[0], dc))
        c_new, X_new = c + dc, X + dX
        S_new, b_new, pts_new, cost_new = _normal_equations(block, c_new, X_new)
        if np.isfinite(cost_new) and cost_new <= cost:
            small = cost - cost_new <= tol * max(cost, 1e-300)
            c, X, S, b, pts, cost = c_new, X_new, S_new, b_new, pts_new, cost_new
            lam = max(lam / 10, 1e-12)
            if small:
                converged = True
                break
        elif np.isfinite(cost_new) and cost_new - cost <= tol * max(cost, 1e-300):
            converged = True  # at the minimum: the step changes the cost by rounding only
            break
        else:
            lam *= 10
            if lam > 1e12:
                break
    dof = max(len(block.residuals(c, X)) - m - (0 if point_sigma_m is None else 3 * n), 1)
    sigma0 = float(np.sqrt(cost / dof))
    cov = sigma0 ** 2 * np.linalg.inv(S)
    cam = block.camera_at(c)
    res = cam.project(X) - block.pixels
    return PanoramicAdjustment(
        cam, X, block.camera_names, np.sqrt(np.diag(cov)), cov, sigma0,
        float(np.sqrt((res ** 2).sum(1).mean())), res, it, converged,
        {"observations": n, "parameters": m, "sigma0": sigma0, "iterations": it})
