"""The photogrammetric bundle adjustment: solve, datum, outliers, covariance, results.

`adjust(problem, options)` runs ``scipy.optimize.least_squares`` (trust-region reflective,
sparse analytic Jacobian, or finite differences on its sparsity pattern with
``jacobian="sparse-fd"``; near-exact LSMR steps, ``x_scale="jac"``) on the residual blocks
of gltex.adjustment.residuals, starting with a plain least-squares solve, then:

1. a robust solve (``options.loss``: huber, cauchy, soft_l1 or linear; the loss scale is
   in sigmas, residuals being normalised by their standard deviations) by iteratively
   re-weighted least squares with the weights rho'(z) of scipy's loss functions;
2. outlier rejection: an observation whose normalised residual exceeds
   ``options.reject_sigmas`` times max(1, the block's robust scale) is removed (only the
   worst one per tie point, GCP or line-and-photo in one round), then the robust solve is
   repeated, until nothing more is rejected (at most ``options.max_rounds``);
3. a final plain least-squares solve on the kept observations, from which come sigma0
   (the a-posteriori standard deviation of unit weight), the per-block RMS and the
   covariance ``sigma0**2 (J^T J)^-1`` (reduced camera system: tie points eliminated by
   their Schur complement).

Datum: GCPs, control lines or GPS priors fix it; with none of them the 7-DoF gauge is
fixed by inner constraints on the camera centres (their centroid, orientation and scale
stay at the initial values).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse
from scipy.optimize import least_squares

from gltex.adjustment.jacobians import analytic_jacobian
from gltex.adjustment.problem import INTR_NAMES, AdjustProblem
from gltex.adjustment.residuals import ParameterLayout, ResidualModel, Sigmas, initial_vector
from gltex.camera import Camera, Intrinsics, Pose
from gltex.errors import InputError
from gltex.options import AdjustOptions



@dataclass
class Rejected:
    """One observation removed as an outlier: kind (tie, gcp_image, line), photo name,
    the point / GCP / line id, and its residual in pixels at rejection."""

    kind: str
    image: str
    id: str
    residual_px: float


@dataclass
class AdjustResult:
    """Refined cameras (world frame, absolute), tie points (P, 3) world with their COLMAP
    ids, GCP positions (G, 3) world, intrinsics per camera; statistics:

    rms: per block, the RMS over observations of the residual's length: pixels for tie /
    gcp_image (2D reprojection error) and line (distance to the projected edge), metres for
    gcp / gps (3D offset from the prior); sigma0: a-posteriori std of unit weight; redundancy;
    position_std (n, 3) m along world X, Y, Z and attitude_std (n, 3) degrees about the
    camera x, y, z axes, per photo (NaN when the covariance was not computed);
    intrinsics_std (c, 8) with self-calibration; rejected observations; tie_kept (m,) bool
    and tie_residual_px (m,): each tie observation's reprojection error (px) at the
    solution, rejected ones included; iterations: residual evaluations of all the solves.
    panoramas: the adjusted panoramic line cameras (world frame) of a joint adjustment
    (``AdjustProblem.panoramas``), their line self-calibrated; panorama_std: per panorama
    the a-posteriori standard deviations of its parameters ``panorama_names`` (w_x, w_y,
    w_z in rad about the stage axes, C_x, C_y, C_z in m, then the calibrated intrinsics
    in their units); rms["pano"] their reprojection RMS (px).
    """

    cameras: list[Camera]
    points: np.ndarray
    point_ids: np.ndarray
    gcp_xyz: np.ndarray
    intrinsics: list[Intrinsics]
    rms: dict
    sigma0: float
    redundancy: int
    position_std: np.ndarray
    attitude_std: np.ndarray
    intrinsics_std: np.ndarray | None
    rejected: list[Rejected]
    tie_kept: np.ndarray
    tie_residual_px: np.ndarray
    datum: str
    iterations: int
    seconds: float
    counts: dict = field(default_factory=dict)
    panoramas: list = field(default_factory=list)
    panorama_std: list = field(default_factory=list)
    panorama_names: tuple = ()


def _solve(model: ResidualModel, x0: np.ndarray, max_nfev: int,
           jacobian: str = "analytic"):
    """One plain (weighted) least-squares run: a few Gauss-Newton steps. ``jacobian``:
    "analytic" (gltex.adjustment.jacobians) or "sparse-fd" (finite differences on the
    sparsity pattern)."""
    if jacobian == "analytic":
        jac = {"jac": lambda x: analytic_jacobian(model, x)}
    else:
        jac = {"jac": "2-point", "jac_sparsity": model.sparsity()}
    return least_squares(model, x0, **jac, method="trf", x_scale="jac", tr_solver="lsmr",
                         tr_options={"atol": 1e-9, "btol": 1e-9},  # near-exact GN steps
                         ftol=1e-10, xtol=1e-10, gtol=1e-10, max_nfev=max_nfev)


def robust_weight(z: np.ndarray, loss: str) -> np.ndarray:
    """rho'(z) of scipy.optimize.least_squares' losses, z = (residual / scale)**2: the
    weight under which plain least squares has the robust estimate as its fixed point."""
    if loss == "huber":
        return np.where(z <= 1.0, 1.0, 1.0 / np.sqrt(np.maximum(z, 1.0)))
    if loss == "soft_l1":
        return 1.0 / np.sqrt(1.0 + z)
    if loss == "cauchy":
        return 1.0 / (1.0 + z)
    return np.ones_like(z)


def _irls(model: ResidualModel, x: np.ndarray, opt, iterations: int = 10):
    """Robust estimate by iteratively re-weighted least squares: scipy's own robust losses
    give Huber zero curvature beyond its threshold, and its trust region then crawls
    (on the sample: stopped at 200 evaluations, where this needs about 30). Returns
    (x, the last solver result, evaluations)."""
    nfev = 0
    w_old = None
    sol = None
    for _ in range(iterations):
        blocks = model.blocks(x)
        weights = {}
        for kind in ("tie", "gcp_image", "line", "pano"):
            r = blocks[kind]
            norms = np.linalg.norm(r.reshape(len(r), -1), axis=1) if len(r) else np.zeros(0)
            weights[kind] = robust_weight((norms / opt.loss_scale) ** 2, opt.loss)
        model.weights = weights
        w_all = np.concatenate(list(weights.values()))
        if w_old is not None and np.max(np.abs(w_all - w_old), initial=0.0) < 1e-2:
            break
        sol = _solve(model, x, 4, opt.jacobian)  # a few Gauss-Newton steps per re-weighting
        x, nfev, w_old = sol.x, nfev + sol.nfev, w_all
    model.weights = {}
    return x, sol, nfev


def _robust_scale(norms: np.ndarray, dim: int) -> float:
    """Scale of normalised residual norms from their median (1 for unit Gaussians)."""
    if len(norms) < 10:
        return 1.0
    median_unit = 0.6745 if dim == 1 else 1.1774  # median of |N(0,1)|, of a 2D norm
    return float(np.median(norms) / median_unit)


def adjust(problem: AdjustProblem, options: AdjustOptions | None = None,
           progress=None) -> AdjustResult:
    """Adjust ``problem`` (see the module docstring); returns the refined model and figures."""
    opt = options or AdjustOptions()
    t0 = time.perf_counter()
    p = problem
    if p.n_photos == 0:
        raise InputError("nothing to adjust: no photos")
    layout = ParameterLayout(p, opt.self_calibrate)
    sigmas = Sigmas(opt.tie_sigma_px, opt.gcp_sigma_px)
    gauge = not p.has_datum
    keep = {"tie": np.ones(len(p.tie_photo), bool), "gcp_image": np.ones(len(p.gcp_photo), bool),
            "line": np.ones(len(p.line_photo), bool), "pano": np.ones(len(p.pano_index), bool)}
    rejected: list[Rejected] = []
    x = initial_vector(p, layout)
    iterations = 0

    def make():
        return ResidualModel(p, layout, sigmas, keep["tie"], keep["gcp_image"], keep["line"],
                             gauge, keep["pano"])

    _check_initial(p, make(), x)
    sol = _solve(make(), x, opt.max_nfev, opt.jacobian)   # plain least squares brings x near
    x, iterations = sol.x, sol.nfev
    for round_ in range(opt.max_rounds + 1):
        model = make()
        if opt.loss != "linear":
            x, _, nfev = _irls(model, x, opt)
            iterations += nfev
        if progress:
            progress("adjust", round_ + 1, opt.max_rounds + 1)
        new = _reject(p, model, model.blocks(x), keep, opt, sigmas, rejected)
        if not new:
            break
        if opt.loss == "linear":
            sol = _solve(make(), x, opt.max_nfev, opt.jacobian)
            x, iterations = sol.x, iterations + sol.nfev
    _drop_short_tracks(p, keep)
    final = make()
    sol = _solve(final, x, opt.max_nfev, opt.jacobian)  # least squares on the kept ones
    x, iterations = sol.x, iterations + sol.nfev
    blocks = final.blocks(x)
    if progress:
        progress("adjust", opt.max_rounds + 1, opt.max_rounds + 1)
    return _result(p, layout, final, sol, x, blocks, keep, rejected, gauge, opt, iterations,
                   time.perf_counter() - t0)


def _check_initial(p: AdjustProblem, model: ResidualModel, x: np.ndarray):
    """Initial residuals must be finite: a point on a camera's centre plane (depth 0) or
    a NaN in the input would stop the solver with an unhelpful message."""
    blocks = model.blocks(x)
    photos, panos = [c.name for c in p.photos], [c.name for c in p.panoramas]
    for kind, photo, who in (("tie", p.tie_photo[model.tie], photos),
                             ("gcp_image", p.gcp_photo[model.gcp], photos),
                             ("line", p.line_photo[model.line], photos),
                             ("pano", p.pano_index[model.pano], panos)):
        if len(photo) == 0:
            continue
        r = blocks[kind].reshape(len(photo), -1)
        bad = ~np.all(np.isfinite(r), axis=1)
        if bad.any():
            names = sorted({who[i] for i in photo[bad]})
            raise InputError(f"{int(bad.sum())} {kind} observations cannot be projected with "
                             f"the initial poses (point at depth 0 or NaN) in photos "
                             f"{', '.join(names[:5])}")
    if not all(np.all(np.isfinite(b)) for b in blocks.values()):
        raise InputError("the initial values or control measurements contain NaN or inf")


def _reject(p, model, blocks, keep, opt, sigmas, rejected) -> int:
    """Mark observations above the threshold as rejected; returns how many were new."""
    new = 0
    # one observation per tie point / GCP / (line, photo) and round: a gross error smears
    # into the other observations of its point until it is removed (data snooping)
    group = {"tie": p.tie_point, "gcp_image": p.gcp_index,
             "line": p.line_index * max(p.n_photos, 1) + p.line_photo,
             "pano": p.pano_point}
    photos, panos = p.photos, p.panoramas
    specs = (("tie", model.tie, p.tie_photo, lambda k: str(p.point_ids[p.tie_point[k]]),
              sigmas.tie_px, 2, photos),
             ("gcp_image", model.gcp, p.gcp_photo, lambda k: p.gcp_ids[p.gcp_index[k]],
              sigmas.gcp_px, 2, photos),
             ("line", model.line, p.line_photo, lambda k: p.line_ids[p.line_index[k]],
              None, 1, photos),
             ("pano", model.pano, p.pano_index, lambda k: str(p.point_ids[p.pano_point[k]]),
              p.pano_sigma_px, 2, panos))
    for kind, idx, photo, ident, sigma_px, dim, cams in specs:
        r = blocks[kind]
        if len(idx) == 0:
            continue
        norms = np.linalg.norm(r.reshape(len(idx), -1), axis=1)
        limit = opt.reject_sigmas * max(1.0, _robust_scale(norms, dim))
        for j in _worst_per_group(norms, limit, group[kind][idx]):
            k = idx[j]
            s = sigma_px if sigma_px is not None else p.line_sigma_px[p.line_index[k]]
            keep[kind][k] = False
            rejected.append(Rejected(kind, cams[photo[k]].name, ident(k),
                                     float(norms[j] * s)))
            new += 1
    return new


def _worst_per_group(norms: np.ndarray, limit: float, group: np.ndarray) -> np.ndarray:
    """Indices of the observations above ``limit`` that are the largest of their group."""
    above = np.flatnonzero(norms > limit)
    if len(above) == 0:
        return above
    order = above[np.lexsort((-norms[above], group[above]))]
    first = np.r_[True, group[order][1:] != group[order][:-1]]
    return order[first]


def _drop_short_tracks(p: AdjustProblem, keep: dict):
    """Tie points left with fewer than 2 kept observations are not adjusted (their last
    observation carries no information and would leave the point undetermined)."""
    kept, kept_pano = keep["tie"], keep["pano"]
    n = (np.bincount(p.tie_point[kept], minlength=len(p.points))
         + np.bincount(p.pano_point[kept_pano], minlength=len(p.points)))
    keep["tie"] = kept & (n[p.tie_point] >= 2)
    keep["pano"] = kept_pano & (n[p.pano_point] >= 2)


def _result(p, layout, model, sol, x, blocks, keep, rejected, gauge, opt, iterations, seconds
            ) -> AdjustResult:
    R, C, X, G, K, D = model.unpack(x)
    intr = []
    for c, base in enumerate(p.intrinsics):
        if layout.self_calibrate:
            intr.append(base.replace(fx=K[c, 0], fy=K[c, 1], cx=K[c, 2], cy=K[c, 3], dist=D[c]))
        else:
            intr.append(base)
    cams = [Camera(intr[p.camera_of_photo[i]], Pose.from_center(R[i], C[i] + p.origin),
                   cam.name) for i, cam in enumerate(p.photos)]
    scale = {"tie": opt.tie_sigma_px, "gcp_image": opt.gcp_sigma_px}
    rms = {}
    for kind, r in blocks.items():
        if kind == "gauge" or r.size == 0:
            continue
        if kind == "line":
            r = r * p.line_sigma_px[p.line_index[model.line]]
        elif kind == "gcp":
            r = r * p.gcp_sigma[:, None]
        elif kind == "gps":
            r = r * p.gps_sigma
        elif kind == "pano":
            r = r * p.pano_sigma_px
        elif kind == "surface":
            r = r * p.surf_sigma_m
        else:
            r = r * scale[kind]
        rms[kind] = float(np.sqrt(np.mean(np.sum(r.reshape(len(r), -1) ** 2, axis=1))))
    r_all = np.concatenate([b.ravel() for k, b in blocks.items() if k != "gauge"])
    J = sol.jac.tocsc() if sparse.issparse(sol.jac) else sparse.csc_matrix(sol.jac)
    active = np.asarray(abs(J).sum(0)).ravel() > 0
    redundancy = int(len(r_all) - active.sum() + (7 if gauge else 0))
    sigma0 = float(np.sqrt(np.sum(r_all ** 2) / redundancy)) if redundancy > 0 else float("nan")
    n = p.n_photos
    pos_std = np.full((n, 3), np.nan)
    att_std = np.full((n, 3), np.nan)
    intr_std = None
    pano_std = [np.full(layout.n_pano, np.nan) for _ in p.panoramas]
    if opt.covariance and redundancy > 0:
        cov = reduced_covariance(J, layout.point0, layout.gcp0, sigma0)
        d = np.sqrt(np.clip(np.diag(cov), 0, None))
        ph = d[:6 * n].reshape(n, 6)
        att_std, pos_std = np.rad2deg(ph[:, :3]), ph[:, 3:]
        unobserved = ~active[:6 * n].reshape(n, 6).all(axis=1)   # photo with no observation
        att_std[unobserved] = np.nan
        pos_std[unobserved] = np.nan
        if layout.self_calibrate:
            m = layout.point0 + 3 * layout.n_gcps
            intr_std = d[m:m + len(INTR_NAMES) * layout.n_cams].reshape(-1, len(INTR_NAMES))
        if layout.n_panos:
            m = layout.pano0 - 3 * layout.n_points       # the points are not in cov
            pano_std = list(d[m:m + layout.n_pano * layout.n_panos]
                            .reshape(layout.n_panos, layout.n_pano))
    counts = {"photos": n, "tie_points": int(len(np.unique(p.tie_point[keep["tie"]]))),
              "tie_observations": int(keep["tie"].sum()),
              "gcp_observations": int(keep["gcp_image"].sum()), "gcps": len(p.gcp_ids),
              "line_points": int(keep["line"].sum()), "lines": len(p.line_ids),
              "gps_priors": int(len(p.gps_photo)), "parameters": int(active.sum())}
    if p.panoramas:
        counts["panoramas"] = len(p.panoramas)
        counts["panorama_observations"] = int(keep["pano"].sum())
    panoramas = [c.with_pose(Pose.from_center(c.pose.R, c.center + p.origin))
                 for c in model.panoramas_at(x)]
    every = ResidualModel(p, layout, model.sigmas)          # all observations, unweighted
    tie_px = np.linalg.norm(every.blocks(x)["tie"], axis=1) * model.sigmas.tie_px
    return AdjustResult(cams, X + p.origin, p.point_ids.copy(), G + p.origin, intr, rms,
                        sigma0, redundancy, pos_std, att_std, intr_std, rejected,
                        keep["tie"].copy(), tie_px, "inner constraints (7-DoF gauge)" if gauge else
                        _datum_name(p), iterations, seconds, counts, panoramas, pano_std,
                        ("w_x", "w_y", "w_z", "C_x", "C_y", "C_z", *layout.pano_names))


def _datum_name(p: AdjustProblem) -> str:
    parts = [name for name, n in (("GCPs", len(p.gcp_index)), ("control lines",
                                                              len(p.line_index)),
                                  ("GPS", len(p.gps_photo))) if n]
    return " + ".join(parts)


def reduced_covariance(J, point0: int, point1: int, sigma0: float = 1.0) -> np.ndarray:
    """Covariance ``sigma0**2 (J^T J)^-1`` of every parameter *except* columns
    ``point0:point1`` (3 per tie point, eliminated by their Schur complement), in the order
    of the remaining columns. ``J``: (m, n) sparse Jacobian of normalised residuals."""
    J = sparse.csc_matrix(J)
    n = J.shape[1]
    other = np.r_[0:point0, point1:n]
    Jo, Jp = J[:, other], J[:, point0:point1]
    N_oo = (Jo.T @ Jo).toarray()
    if point1 > point0:
        N_op = (Jo.T @ Jp).tocsr()
        V = (Jp.T @ Jp).tocsr()
        nb = (point1 - point0) // 3
        blocks = np.zeros((nb, 3, 3))
        Vc = V.tocoo()
        b_r, b_c = Vc.row // 3, Vc.col // 3
        same = b_r == b_c
        blocks[b_r[same], Vc.row[same] % 3, Vc.col[same] % 3] = Vc.data[same]
        Vinv = np.linalg.pinv(blocks, hermitian=True)
        rr = (3 * np.arange(nb)[:, None, None] + np.arange(3)[None, :, None]
              + np.zeros((1, 1, 3), np.int64))
        cc = np.transpose(rr, (0, 2, 1))
        Vi = sparse.csr_matrix((Vinv.ravel(), (rr.ravel(), cc.ravel())),
                               shape=(3 * nb, 3 * nb))
        N_oo = N_oo - (N_op @ Vi @ N_op.T).toarray()
    return sigma0 ** 2 * np.linalg.pinv(N_oo, hermitian=True)
