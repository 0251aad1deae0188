"""Analytic Jacobian of the residual blocks of gltex.adjustment.residuals.

Same rows (block order, robust weights applied) and columns (ParameterLayout) as
``ResidualModel.__call__``. With ``R = expm([w]x) @ R0`` the derivative of ``R v`` with
respect to ``w`` is ``-[R v]x J_l(w)`` (J_l: the left Jacobian of SO(3)), exact at any
``w``. The line residual's dependence on the intrinsics (self-calibration) goes through
the undistorted point, differentiated implicitly from ``distort(u) = x_n``.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix

from gltex.adjustment.residuals import GAUGE_WEIGHT, N_INTR, ResidualModel, skew
from gltex.camera import distortion_jacobians


def left_jacobian(w: np.ndarray) -> np.ndarray:
    """(n, 3) rotation vectors -> (n, 3, 3) left Jacobians of SO(3)."""
    theta = np.linalg.norm(w, axis=-1)[:, None, None]
    K = skew(w)
    small = theta < 1e-6
    th = np.where(small, 1.0, theta)
    a = np.where(small, 0.5 - theta ** 2 / 24, (1 - np.cos(th)) / th ** 2)
    b = np.where(small, 1 / 6 - theta ** 2 / 120, (th - np.sin(th)) / th ** 3)
    return np.eye(3) + a * K + b * (K @ K)


class _Triplets:
    def __init__(self):
        self.rows, self.cols, self.vals = [], [], []

    def add(self, row0: int, n_per: int, cols: np.ndarray, vals: np.ndarray):
        """cols (m, k), vals (m, n_per, k): observation j has rows row0 + n_per*j + (0..)."""
        if len(cols) == 0:
            return
        m, k = cols.shape
        r = row0 + n_per * np.arange(m)[:, None] + np.arange(n_per)        # (m, n_per)
        self.rows.append(np.repeat(r[:, :, None], k, 2).ravel())
        self.cols.append(np.repeat(cols[:, None, :], n_per, 1).ravel())
        self.vals.append(vals.ravel())

    def matrix(self, shape):
        if not self.rows:
            return coo_matrix(shape).tocsr()
        return coo_matrix((np.concatenate(self.vals),
                           (np.concatenate(self.rows), np.concatenate(self.cols))),
                          shape=shape).tocsr()


def _scale(model: ResidualModel, kind: str, n: int) -> np.ndarray:
    w = model.weights.get(kind)
    return np.ones(n) if w is None else np.sqrt(w)


def _projection_block(model, T, row0, photo, Xrel, point_cols, sigma, scale, x):
    """Rows of one reprojection block (tie or gcp_image)."""
    p, L = model.p, model.layout
    R, C, _, _, K, D = model.unpack(x)
    w = x[:L.point0].reshape(-1, 6)[:, :3]
    cam = p.camera_of_photo[photo]
    Rp = R[photo]
    Xc = np.einsum("nij,nj->ni", Rp, Xrel - C[photo])
    z = Xc[:, 2]
    xy = Xc[:, :2] / z[:, None]
    xd, Jxy, Jk = distortion_jacobians(xy, D[cam], coefficients=True)
    P = np.zeros((len(z), 2, 3))
    P[:, 0, 0] = P[:, 1, 1] = 1 / z
    P[:, 0, 2], P[:, 1, 2] = -xy[:, 0] / z, -xy[:, 1] / z
    F = np.zeros((len(z), 2, 2))
    F[:, 0, 0], F[:, 1, 1] = K[cam, 0], K[cam, 1]
    M = F @ Jxy @ P                                                   # d pixel / d Xc
    s = (scale / sigma)[:, None, None]
    d_w = -M @ skew(Xc) @ left_jacobian(w[photo])
    d_C = -M @ Rp
    T.add(row0, 2, L.photo_cols(photo), s * np.concatenate([d_w, d_C], 2))
    T.add(row0, 2, point_cols, s * (M @ Rp))
    if L.self_calibrate:
        d_i = np.zeros((len(z), 2, N_INTR))
        d_i[:, 0, 0], d_i[:, 1, 1] = xd[:, 0], xd[:, 1]
        d_i[:, 0, 2] = d_i[:, 1, 3] = 1.0
        d_i[:, :, 4:] = F @ Jk
        T.add(row0, 2, L.intr_cols(cam), s * d_i)


def _line_block(model, T, row0, x):
    p, L = model.p, model.layout
    q = model.line
    if len(q) == 0:
        return
    R, C, _, _, K, D = model.unpack(x)
    w = x[:L.point0].reshape(-1, 6)[:, :3]
    ph = p.line_photo[q]
    cam = p.camera_of_photo[ph]
    u = model._undistort_lines(K, D) if L.self_calibrate else model.line_u
    E = p.line_endpoints[p.line_index[q]]
    Rp = R[ph]
    A = np.einsum("nij,nj->ni", Rp, E[:, 0] - C[ph])
    B = np.einsum("nij,nj->ni", Rp, E[:, 1] - C[ph])
    n = np.cross(A, B)
    U = np.concatenate([u, np.ones((len(u), 1))], 1)
    h = np.hypot(n[:, 0], n[:, 1])
    s_dot = np.einsum("ij,ij->i", n, U)
    k = K[cam]
    fbar = 0.5 * (k[:, 0] + k[:, 1])
    sig = p.line_sigma_px[p.line_index[q]]
    scale = _scale(model, "line", len(q))
    c = scale * fbar / sig
    g = c[:, None] * (U / h[:, None]
                      - (s_dot / h ** 3)[:, None] * np.stack([n[:, 0], n[:, 1],
                                                              np.zeros(len(n))], 1))
    SA, SB = skew(A), skew(B)
    d_w = np.einsum("ni,nij->nj", g, (SB @ SA - SA @ SB) @ left_jacobian(w[ph]))
    d_C = np.einsum("ni,nij->nj", g, (SB - SA) @ Rp)
    T.add(row0, 1, L.photo_cols(ph), np.concatenate([d_w, d_C], 1)[:, None, :])
    if L.self_calibrate:
        xy = p.line_xy[q]
        _, Jxy, Jk = distortion_jacobians(u, D[cam], coefficients=True)
        xn0, xn1 = (xy[:, 0] - k[:, 2]) / k[:, 0], (xy[:, 1] - k[:, 3]) / k[:, 1]
        rhs = np.zeros((len(q), 2, N_INTR))
        rhs[:, 0, 0], rhs[:, 1, 1] = -xn0 / k[:, 0], -xn1 / k[:, 1]
        rhs[:, 0, 2], rhs[:, 1, 3] = -1 / k[:, 0], -1 / k[:, 1]
        rhs[:, :, 4:] = -Jk
        du = np.linalg.solve(Jxy, rhs)                                  # (q, 2, 8)
        dd_du = n[:, :2] / h[:, None]
        d_i = c[:, None] * np.einsum("ni,nij->nj", dd_du, du)
        d_i[:, 0] += 0.5 * scale * (s_dot / h) / sig
        d_i[:, 1] += 0.5 * scale * (s_dot / h) / sig
        T.add(row0, 1, L.intr_cols(cam), d_i[:, None, :])


def _pano_block(model, T, row0, x, X):
    """Rows of the panoramic block: ``PanoramicCamera.jacobians`` (pose at w = 0 of the
    current camera, carried to the block's ``w`` by the left Jacobian, as in
    gltex.adjustment.panoramic), the calibrated intrinsics' columns and the points'."""
    from gltex.panoramic import INTRINSIC_NAMES

    p, L = model.p, model.layout
    v = model.pano
    if len(v) == 0:
        return
    pano, point = p.pano_index[v], p.pano_point[v]
    scale = _scale(model, "pano", len(v)) / p.pano_sigma_px
    idx = [INTRINSIC_NAMES.index(n) for n in L.pano_names]
    for j, cam in enumerate(model.panoramas_at(x)):
        sel = np.flatnonzero(pano == j)
        if len(sel) == 0:
            continue
        _, J_pose, J_intr, J_pts = cam.jacobians(X[point[sel]])
        w = x[L.pano_cols(np.array([j]))[0, :3]]
        Jl = left_jacobian(w[None])[0]
        Jc = np.concatenate([J_pose[:, :, :3] @ Jl, J_pose[:, :, 3:], J_intr[:, :, idx]], 2)
        s = scale[sel][:, None, None]
        cols = L.pano_cols(np.full(len(sel), j))
        rows = row0 + 2 * sel  # a panorama's observations need not be contiguous
        _add_rows(T, rows, cols, s * Jc)
        _add_rows(T, rows, L.point_cols(point[sel]), s * J_pts)


def _add_rows(T, rows: np.ndarray, cols: np.ndarray, vals: np.ndarray):
    """Like ``_Triplets.add`` for observations at rows ``rows`` (m,) (2 rows each:
    rows, rows + 1), columns (m, k), values (m, 2, k)."""
    k = cols.shape[1]
    r = rows[:, None] + np.arange(2)                                       # (m, 2)
    T.rows.append(np.repeat(r[:, :, None], k, 2).ravel())
    T.cols.append(np.repeat(cols[:, None, :], 2, 1).ravel())
    T.vals.append(vals.ravel())


def analytic_jacobian(model: ResidualModel, x: np.ndarray):
    """(n_rows, n_params) CSR Jacobian of ``model(x)``."""
    p, L, s = model.p, model.layout, model.sigmas
    T = _Triplets()
    R, C, X, G, _, _ = model.unpack(x)
    br = model.block_rows
    t, g = model.tie, model.gcp
    _projection_block(model, T, br["tie"].start, p.tie_photo[t], X[p.tie_point[t]],
                      L.point_cols(p.tie_point[t]), np.full(len(t), s.tie_px),
                      _scale(model, "tie", len(t)), x)
    _projection_block(model, T, br["gcp_image"].start, p.gcp_photo[g], G[p.gcp_index[g]],
                      L.gcp_cols(p.gcp_index[g]), np.full(len(g), s.gcp_px),
                      _scale(model, "gcp_image", len(g)), x)
    ng = len(p.gcp_xyz)
    if ng:
        T.add(br["gcp"].start, 3, L.gcp_cols(np.arange(ng)),
              np.eye(3)[None] / p.gcp_sigma[:, None, None])
    _line_block(model, T, br["line"].start, x)
    _pano_block(model, T, br["pano"].start, x, X)
    if len(p.surf_point):
        T.add(br["surface"].start, 1, L.point_cols(p.surf_point),
              p.surf_plane[:, None, :3] / p.surf_sigma_m)
    nh = len(p.gps_photo)
    if nh:
        T.add(br["gps"].start, 3, L.photo_cols(p.gps_photo)[:, 3:],
              np.eye(3)[None] / p.gps_sigma[:, :, None])
    if model.gauge:
        n = p.n_photos
        rel = model.C0 - model.C0.mean(0)
        blocks = np.concatenate([np.repeat(np.eye(3)[None], n, 0),
                                 skew(rel) / model.gauge_spread,
                                 rel[:, None, :] / model.gauge_spread], 1) * GAUGE_WEIGHT / n
        cols = L.photo_cols(np.arange(n))[:, 3:]                        # (n, 3)
        r0 = br["gauge"].start
        T.rows.append(np.broadcast_to(r0 + np.arange(7)[None, :, None], (n, 7, 3)).ravel())
        T.cols.append(np.broadcast_to(cols[:, None, :], (n, 7, 3)).ravel())
        T.vals.append(blocks.ravel())
    return T.matrix((model.n_rows, L.size))
