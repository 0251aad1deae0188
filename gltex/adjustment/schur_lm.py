"""Levenberg-Marquardt for camera/point problems, the points eliminated by the Schur complement.

The problem: residuals ``r`` (k, 2), one 2-vector per observation of point ``point_index[a]``
by camera ``camera_index[a]``; each camera has ``dc`` parameters, each point 3. With the
Jacobian blocks ``Jc`` (k, 2, dc) and ``Jp`` (k, 2, 3) the damped normal equations are::

    [U + Dc   W     ] [dc]   [-gc]       U  = blockdiag_c sum_a Jc_a^T Jc_a   (dc x dc per camera)
    [W^T      V + Dp] [dp] = [-gp]       V  = blockdiag_j sum_a Jp_a^T Jp_a   (3 x 3 per point)
                                         W_a = Jc_a^T Jp_a                    (per observation)

The 3 x 3 point blocks are inverted in batch, the reduced camera system
``S = U + Dc - W (V + Dp)^-1 W^T`` (dense, dc*n square) is assembled block by block (one
BLAS product per camera and per pair of cameras that share points) and solved by Cholesky,
then the point steps follow by back-substitution. The trust region follows Ceres Solver's
Levenberg-Marquardt strategy (initial radius 1e4, ``radius /= max(1/3, 1 - (2 rho - 1)^3)`` on
success, ``radius /= decrease_factor; decrease_factor *= 2`` on failure), with Ceres's Jacobi
scaling (columns scaled by ``1 / (1 + |column|)``, fixed at the first iteration) and LM
diagonal ``clamp(diag(J^T J), 1e-6, 1e32) / radius`` in the scaled variables. Robust losses
(Huber, Cauchy) reweight each observation by ``sqrt(rho'(|r_a|^2))`` as Ceres's corrector does
for losses with ``rho'' <= 0``.

Observations must be grouped by camera (``camera_index`` non-decreasing). The dense reduced
system suits up to a few hundred cameras; memory grows with the number of pairs of
observations of one point. The solve runs BLAS on one thread (see
:func:`single_threaded_blas`), like the one-thread Ceres runs it is compared with.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import scipy.linalg

from gltex.blas import single_threaded_blas

_MIN_LM_DIAGONAL = 1e-6
_MAX_LM_DIAGONAL = 1e32
_INITIAL_RADIUS = 1e4
_MAX_RADIUS = 1e16
_MIN_RADIUS = 1e-32
_MIN_RELATIVE_DECREASE = 1e-3


@dataclass(frozen=True)
class SchurLMOptions:
    """Stopping rules (Ceres's names and defaults) and the robust loss.

    loss: None, "huber" or "cauchy"; loss_scale: the residual norm (same unit as the
    residuals) where the loss leaves the quadratic.
    """

    max_iterations: int = 100
    function_tolerance: float = 1e-6
    gradient_tolerance: float = 1e-10
    parameter_tolerance: float = 1e-8
    loss: str | None = None
    loss_scale: float = 1.0

    def __post_init__(self):
        if self.loss not in (None, "huber", "cauchy"):
            raise ValueError(f"unknown loss {self.loss!r}: use None, 'huber' or 'cauchy'")
        if not self.loss_scale > 0:
            raise ValueError(f"loss_scale must be positive, got {self.loss_scale}")
        if self.max_iterations < 0:
            raise ValueError(f"max_iterations must be >= 0, got {self.max_iterations}")


@dataclass(frozen=True)
class SchurLMResult:
    """cameras (n, dc), points (m, 3); costs = 0.5 * sum rho(|r_a|^2); iterations counts
    the trust-region steps tried (accepted and rejected, the last one included);
    termination says which rule stopped it."""

    cameras: np.ndarray
    points: np.ndarray
    initial_cost: float
    final_cost: float
    iterations: int
    successful_iterations: int
    termination: str


# evaluate(cameras, points, jacobian) -> r (k, 2)  or  (r, Jc (k, 2, dc), Jp (k, 2, 3))
Evaluate = Callable[[np.ndarray, np.ndarray, bool], object]


class _Structure:
    """Index bookkeeping that does not change between iterations."""

    def __init__(self, camera_index: np.ndarray, point_index: np.ndarray, n_cameras: int,
                 n_points: int):
        k = len(camera_index)
        if k == 0:
            raise ValueError("no observations")
        if np.any(np.diff(camera_index) < 0):
            raise ValueError("observations must be grouped by camera (camera_index sorted)")
        self.k = k
        self.n = n_cameras
        self.m = n_points
        self.camera_index = camera_index
        self.point_index = point_index
        starts = np.searchsorted(camera_index, np.arange(n_cameras + 1))
        self.camera_slices = [slice(int(starts[c]), int(starts[c + 1]))
                              for c in range(n_cameras) if starts[c + 1] > starts[c]]
        self.camera_of_slice = [c for c in range(n_cameras) if starts[c + 1] > starts[c]]
        # Pairs (a, b) of distinct observations of one point, camera[a] <= camera[b],
        # grouped by camera pair. Stable sort keeps camera order within each point.
        by_point = np.argsort(point_index, kind="stable")
        sorted_points = point_index[by_point]
        counts = np.bincount(point_index, minlength=n_points)
        pairs_a, pairs_b = [], []
        for offset in range(1, int(counts.max())):
            same = np.flatnonzero(sorted_points[:-offset] == sorted_points[offset:])
            pairs_a.append(by_point[same])
            pairs_b.append(by_point[same + offset])
        if pairs_a:
            a = np.concatenate(pairs_a)
            b = np.concatenate(pairs_b)
        else:
            a = b = np.zeros(0, dtype=np.int64)
        key = camera_index[a] * n_cameras + camera_index[b]
        order = np.argsort(key, kind="stable")
        self.pair_a = a[order]
        self.pair_b = b[order]
        key = key[order]
        bounds = np.flatnonzero(np.diff(key)) + 1
        seg_starts = np.concatenate([[0], bounds]) if len(key) else np.zeros(0, dtype=np.int64)
        seg_ends = np.concatenate([bounds, [len(key)]]) if len(key) else seg_starts
        self.pair_slices = [slice(int(s), int(e)) for s, e in zip(seg_starts, seg_ends)]
        self.pair_segments = [(self.pair_a[sl], self.pair_b[sl]) for sl in self.pair_slices]
        self.pair_cam1 = (key[seg_starts] // n_cameras).astype(np.intp)
        self.pair_cam2 = (key[seg_starts] % n_cameras).astype(np.intp)
        self.n_pairs = len(key)
        self._flat_point_index: dict[int, np.ndarray] = {}

    def point_sum(self, values: np.ndarray) -> np.ndarray:
        """Sum a per-observation vector (k,) into a per-point vector (m,)."""
        return np.bincount(self.point_index, weights=values, minlength=self.m)

    def sum_by_point(self, values: np.ndarray) -> np.ndarray:
        """Sum per-observation arrays (k, ...) into per-point arrays (m, ...)."""
        tail = values.shape[1:]
        width = int(np.prod(tail)) if tail else 1
        flat = self._flat_point_index.get(width)
        if flat is None:
            flat = (self.point_index[:, None] * width + np.arange(width)).ravel()
            self._flat_point_index[width] = flat
        out = np.bincount(flat, weights=values.reshape(-1), minlength=self.m * width)
        return out.reshape((self.m,) + tail)


def _inverse_3x3(A: np.ndarray) -> np.ndarray:
    """Batch inverse of (m, 3, 3) matrices by the adjugate."""
    a, b, c = A[:, 0, 0], A[:, 0, 1], A[:, 0, 2]
    d, e, f = A[:, 1, 0], A[:, 1, 1], A[:, 1, 2]
    g, h, i = A[:, 2, 0], A[:, 2, 1], A[:, 2, 2]
    inv = np.empty_like(A)
    inv[:, 0, 0] = e * i - f * h
    inv[:, 0, 1] = c * h - b * i
    inv[:, 0, 2] = b * f - c * e
    inv[:, 1, 0] = f * g - d * i
    inv[:, 1, 1] = a * i - c * g
    inv[:, 1, 2] = c * d - a * f
    inv[:, 2, 0] = d * h - e * g
    inv[:, 2, 1] = b * g - a * h
    inv[:, 2, 2] = a * e - b * d
    det = a * inv[:, 0, 0] + b * inv[:, 1, 0] + c * inv[:, 2, 0]
    inv /= det[:, None, None]
    return inv


def _loss(s: np.ndarray, loss: str | None, scale: float):
    """rho(s) and rho'(s) for squared norms s (Ceres's loss functions)."""
    if loss is None:
        return s, np.ones_like(s)
    a2 = scale * scale
    if loss == "huber":
        inside = s <= a2
        root = np.sqrt(np.where(inside, a2, s))
        rho = np.where(inside, s, 2.0 * scale * root - a2)
        rho1 = np.where(inside, 1.0, scale / root)
        return rho, rho1
    # cauchy
    rho = a2 * np.log1p(s / a2)
    rho1 = 1.0 / (1.0 + s / a2)
    return rho, rho1


class _Linearization:
    """The normal-equation blocks at one parameter vector (after loss reweighting)."""

    def __init__(self, st: _Structure, r, Jc, Jp):
        self.r, self.Jc, self.Jp = r, Jc, Jp
        dc = Jc.shape[2]
        self.U = np.zeros((st.n, dc, dc))
        self.gc = np.zeros((st.n, dc))
        for c, sl in zip(st.camera_of_slice, st.camera_slices):
            J = Jc[sl].reshape(-1, dc)
            self.U[c] = J.T @ J
            self.gc[c] = J.T @ r[sl].reshape(-1)
        # V and gp entry by entry (one bincount per entry beats stacked 3 x 3 products).
        self.V = np.empty((st.m, 3, 3))
        for i in range(3):
            for j in range(i, 3):
                entry = Jp[:, 0, i] * Jp[:, 0, j] + Jp[:, 1, i] * Jp[:, 1, j]
                self.V[:, i, j] = self.V[:, j, i] = st.point_sum(entry)
        self.gp = np.empty((st.m, 3))
        for i in range(3):
            self.gp[:, i] = st.point_sum(Jp[:, 0, i] * r[:, 0] + Jp[:, 1, i] * r[:, 1])
        self.Wt = np.ascontiguousarray(Jp.transpose(0, 2, 1)) @ Jc  # (k, 3, dc) = W_a^T
        self.diag_U = np.einsum("naa->na", self.U)
        self.diag_V = np.einsum("maa->ma", self.V)

    def max_gradient(self) -> float:
        return float(max(np.abs(self.gc).max(), np.abs(self.gp).max()))


def _robust(r, Jc, Jp, options: SchurLMOptions):
    """Cost and the reweighted residuals / Jacobians."""
    s = r[:, 0] * r[:, 0] + r[:, 1] * r[:, 1]
    rho, rho1 = _loss(s, options.loss, options.loss_scale)
    cost = 0.5 * float(rho.sum())
    if options.loss is None or Jc is None:
        return cost, r, Jc, Jp
    w = np.sqrt(rho1)
    return cost, r * w[:, None], Jc * w[:, None, None], Jp * w[:, None, None]


def _solve_step(st: _Structure, lin: _Linearization, damp_c, damp_p):
    """Solve the damped normal equations; returns (d_cameras, d_points) or None when the
    reduced camera system is not positive definite."""
    n, dc = lin.gc.shape
    Vd = lin.V.copy()
    Vd[:, [0, 1, 2], [0, 1, 2]] += damp_p
    Vinv = _inverse_3x3(Vd)
    Yt = Vinv[st.point_index] @ lin.Wt  # (k, 3, dc) = (V + Dp)^-1 W^T per observation
    # Reduced camera system S = U + Dc - W (V + Dp)^-1 W^T, block by block.
    S = np.zeros((n, dc, n, dc))
    z = (Vinv @ lin.gp[:, :, None])[st.point_index]  # (V + Dp)^-1 gp per observation
    rhs = -lin.gc
    for c, sl in zip(st.camera_of_slice, st.camera_slices):
        Wt_c = lin.Wt[sl].reshape(-1, dc)
        S[c, :, c, :] = lin.U[c] - Yt[sl].reshape(-1, dc).T @ Wt_c
        rhs[c] += Wt_c.T @ z[sl].reshape(-1)
    S[np.arange(n), :, np.arange(n), :] += damp_c[:, :, None] * np.eye(dc)
    if st.n_pairs:
        blocks = np.empty((len(st.pair_slices), dc, dc))
        for i, (a, b) in enumerate(st.pair_segments):  # gathered per segment: bounded memory
            np.matmul(Yt[a].reshape(-1, dc).T, lin.Wt[b].reshape(-1, dc), out=blocks[i])
        S[st.pair_cam1, :, st.pair_cam2, :] -= blocks
        S[st.pair_cam2, :, st.pair_cam1, :] -= blocks.transpose(0, 2, 1)
    S = S.reshape(n * dc, n * dc)
    # Symmetric diagonal scaling for a well-conditioned Cholesky.
    scale = 1.0 / np.sqrt(np.maximum(np.diag(S), np.finfo(float).tiny))
    try:
        factor = scipy.linalg.cho_factor(S * scale[:, None] * scale[None, :],
                                         lower=False, check_finite=False)
        d_cam = scale * scipy.linalg.cho_solve(factor, rhs.reshape(-1) * scale,
                                               check_finite=False)
    except np.linalg.LinAlgError:
        return None
    if not np.all(np.isfinite(d_cam)):
        return None
    d_cam = d_cam.reshape(n, dc)
    # Back-substitution: dp_j = -(V_j + Dp_j)^-1 (gp_j + sum_a W_a^T dc_a).
    Wdc = np.empty((st.k, 3))
    for c, sl in zip(st.camera_of_slice, st.camera_slices):
        Wdc[sl] = (lin.Wt[sl].reshape(-1, dc) @ d_cam[c]).reshape(-1, 3)
    d_pts = -(Vinv @ (lin.gp + st.sum_by_point(Wdc))[:, :, None])[:, :, 0]
    if not np.all(np.isfinite(d_pts)):
        return None
    return d_cam, d_pts


def _model_cost_change(lin: _Linearization, d_cam, d_pts, damp_c, damp_p) -> float:
    """Decrease of the linearised cost, -(g.d) - 0.5 d^T H d, which for the solution of
    (H + D) d = -g equals 0.5 (-(g.d) + d^T D d)."""
    g_dot_d = float(np.sum(lin.gc * d_cam) + np.sum(lin.gp * d_pts))
    d_D_d = float(np.sum(damp_c * d_cam * d_cam) + np.sum(damp_p * d_pts * d_pts))
    return 0.5 * (-g_dot_d + d_D_d)


def solve_schur_lm(evaluate: Evaluate, cameras: np.ndarray, points: np.ndarray,
                   camera_index: np.ndarray, point_index: np.ndarray,
                   options: SchurLMOptions = SchurLMOptions()) -> SchurLMResult:
    """Minimise 0.5 * sum rho(|r_a|^2) over cameras (n, dc) and points (m, 3).

    ``evaluate(cameras, points, jacobian)`` returns the residuals (k, 2), with
    ``jacobian=True`` the tuple (r, Jc (k, 2, dc), Jp (k, 2, 3)). Observations are grouped
    by camera. The inputs are not modified.
    """
    with single_threaded_blas():
        return _solve(evaluate, cameras, points, camera_index, point_index, options)


def _solve(evaluate, cameras, points, camera_index, point_index, options) -> SchurLMResult:
    cameras = np.array(cameras, dtype=np.float64)
    points = np.array(points, dtype=np.float64)
    st = _Structure(np.asarray(camera_index), np.asarray(point_index), len(cameras),
                    len(points))

    def linearize(evaluated):
        cost, r, Jc, Jp = _robust(*evaluated, options)
        return cost, _Linearization(st, r, Jc, Jp)

    # Candidates are evaluated with their Jacobian: most steps are accepted, and the
    # Jacobian then serves the next iteration without a second projection.
    cost, lin = linearize(evaluate(cameras, points, True))
    initial_cost = cost
    if not np.isfinite(cost):
        raise ValueError("the initial cost is not finite")
    # Jacobi scaling, fixed at the first iteration as Ceres does.
    scale_c = 1.0 / (1.0 + np.sqrt(lin.diag_U))
    scale_p = 1.0 / (1.0 + np.sqrt(lin.diag_V))
    radius = _INITIAL_RADIUS
    decrease_factor = 2.0
    iterations = successful = 0
    termination = ""
    if lin.max_gradient() <= options.gradient_tolerance:
        termination = "gradient tolerance"
    while not termination:
        if iterations >= options.max_iterations:
            termination = "maximum iterations"
            break
        iterations += 1
        # LM diagonal clamp(diag(S J^T J S)) / radius in the scaled variables, in unscaled form.
        diag_c = lin.diag_U * scale_c ** 2
        diag_p = lin.diag_V * scale_p ** 2
        damp_c = np.clip(diag_c, _MIN_LM_DIAGONAL, _MAX_LM_DIAGONAL) / scale_c ** 2 / radius
        damp_p = np.clip(diag_p, _MIN_LM_DIAGONAL, _MAX_LM_DIAGONAL) / scale_p ** 2 / radius
        step = _solve_step(st, lin, damp_c, damp_p)
        accepted = False
        if step is not None:
            d_cam, d_pts = step
            step_norm = np.sqrt(np.sum(d_cam ** 2) + np.sum(d_pts ** 2))
            x_norm = np.sqrt(np.sum(cameras ** 2) + np.sum(points ** 2))
            if step_norm <= options.parameter_tolerance * (x_norm + options.parameter_tolerance):
                termination = "parameter tolerance"
                break
            new_cameras, new_points = cameras + d_cam, points + d_pts
            candidate = evaluate(new_cameras, new_points, True)
            new_cost = _robust(candidate[0], None, None, options)[0]
            model_change = _model_cost_change(lin, d_cam, d_pts, damp_c, damp_p)
            cost_change = cost - new_cost
            if np.isfinite(new_cost) and abs(cost_change) <= options.function_tolerance * cost:
                if new_cost < cost:
                    cameras, points, cost = new_cameras, new_points, new_cost
                    successful += 1
                termination = "function tolerance"
                break
            if np.isfinite(new_cost) and model_change > 0:
                rho = cost_change / model_change
                if rho > _MIN_RELATIVE_DECREASE:
                    accepted = True
        if accepted:
            successful += 1
            cameras, points = new_cameras, new_points
            radius = min(_MAX_RADIUS, radius / max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3))
            decrease_factor = 2.0
            cost, lin = linearize(candidate)
            if lin.max_gradient() <= options.gradient_tolerance:
                termination = "gradient tolerance"
        else:
            radius /= decrease_factor
            decrease_factor *= 2.0
            if radius < _MIN_RADIUS:
                termination = "trust region radius below minimum"
    return SchurLMResult(cameras=cameras, points=points, initial_cost=initial_cost,
                         final_cost=cost, iterations=iterations, successful_iterations=successful,
                         termination=termination)
