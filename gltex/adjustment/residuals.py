"""Residual blocks of the adjustment and the sparsity pattern of their Jacobian.

Every residual is divided by its standard deviation, so each is dimensionless (a unit
Gaussian when the sigmas are right). Blocks, in the order they appear in the vector:

    tie        2 per tie observation: projected - measured pixel (full OpenCV distortion,
               gltex.camera.distort_normalized with each observation's coefficients).
    gcp_image  2 per GCP image measurement: projected GCP - measured pixel.
    gcp        3 per GCP: adjusted - surveyed position (m).
    line       1 per point measured along a control line: distance (px) of the undistorted
               point to the projection of the 3D line, i.e. the coplanarity of the pixel
               ray with the plane through the camera centre and the line.
    pano       2 per panorama observation of a tie point: projected (column, row) -
               measured pixel of a panoramic line camera (gltex.panoramic, its line
               self-calibrated with ``AdjustProblem.pano_calibrate``).
    surface    1 per tie point held on the model: its distance (m) to the plane of the
               mesh triangle it was found on (``AdjustProblem.surf_*``).
    gps        3 per GPS prior: adjusted - measured camera centre (m).
    gauge      7 (only without any datum): centroid, rotation and scale of the camera centres
               held at their initial values (inner constraints).

The Jacobian is analytic (gltex.adjustment.jacobians, the default: about twice as fast on the
sample) or by finite differences on the sparsity pattern given by `ResidualModel.sparsity`
(scipy groups the columns: one Jacobian costs about 17 residual evaluations).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix

from gltex.adjustment.problem import AdjustProblem
from gltex.camera import distort_normalized, undistort_normalized

GAUGE_WEIGHT = 1e4  # gauge rows, in sigma units per metre: far stiffer than any observation
N_INTR = 8          # fx fy cx cy k1 k2 p1 p2


def skew(v: np.ndarray) -> np.ndarray:
    """(n, 3) -> (n, 3, 3) cross-product matrices."""
    z = np.zeros(v.shape[:-1])
    return np.stack([np.stack([z, -v[..., 2], v[..., 1]], -1),
                     np.stack([v[..., 2], z, -v[..., 0]], -1),
                     np.stack([-v[..., 1], v[..., 0], z], -1)], -2)


def rotation_from_vector(w: np.ndarray) -> np.ndarray:
    """Rodrigues: rotation vectors (n, 3) radians -> (n, 3, 3) rotation matrices."""
    w = np.asarray(w, np.float64)
    theta = np.linalg.norm(w, axis=-1)[..., None, None]
    K = skew(w)
    small = theta < 1e-8
    th = np.where(small, 1.0, theta)
    a = np.where(small, 1.0 - theta ** 2 / 6, np.sin(th) / th)
    b = np.where(small, 0.5 - theta ** 2 / 24, (1 - np.cos(th)) / th ** 2)
    return np.eye(3) + a * K + b * (K @ K)


@dataclass
class Sigmas:
    """Standard deviations: image measurements in pixels (line points use the per-line
    ``line_sigma_px`` of the problem); GCP and GPS sigmas come from the problem (m)."""

    tie_px: float = 1.0
    gcp_px: float = 1.0


class ParameterLayout:
    """Where each parameter block lives in the unknown vector (see gltex.adjustment.problem)."""

    def __init__(self, problem: AdjustProblem, self_calibrate: bool = False):
        self.n_photos = problem.n_photos
        self.n_points = len(problem.points)
        self.n_gcps = len(problem.gcp_xyz)
        self.n_cams = len(problem.intrinsics) if self_calibrate else 0
        self.self_calibrate = self_calibrate
        self.photo0 = 0
        self.point0 = 6 * self.n_photos
        self.gcp0 = self.point0 + 3 * self.n_points
        self.intr0 = self.gcp0 + 3 * self.n_gcps
        self.n_panos = len(problem.panoramas)
        self.pano_names = tuple(problem.pano_calibrate)
        self.n_pano = 6 + len(self.pano_names)        # parameters per panorama
        self.pano0 = self.intr0 + N_INTR * self.n_cams
        self.size = self.pano0 + self.n_pano * self.n_panos

    def photo_cols(self, photo: np.ndarray) -> np.ndarray:
        return self.photo0 + 6 * photo[:, None] + np.arange(6)

    def point_cols(self, point: np.ndarray) -> np.ndarray:
        return self.point0 + 3 * point[:, None] + np.arange(3)

    def gcp_cols(self, gcp: np.ndarray) -> np.ndarray:
        return self.gcp0 + 3 * gcp[:, None] + np.arange(3)

    def intr_cols(self, cam: np.ndarray) -> np.ndarray:
        return self.intr0 + N_INTR * cam[:, None] + np.arange(N_INTR)

    def pano_cols(self, pano: np.ndarray) -> np.ndarray:
        return self.pano0 + self.n_pano * pano[:, None] + np.arange(self.n_pano)


def initial_vector(problem: AdjustProblem, layout: ParameterLayout) -> np.ndarray:
    x = np.zeros(layout.size)
    C = np.array([c.center for c in problem.photos]) - problem.origin
    x[layout.photo0:layout.point0] = np.concatenate([np.zeros_like(C), C], 1).ravel()
    x[layout.point0:layout.gcp0] = problem.points.ravel()
    x[layout.gcp0:layout.intr0] = problem.gcp_xyz.ravel()
    if layout.n_cams:
        x[layout.intr0:layout.pano0] = np.array([[i.fx, i.fy, i.cx, i.cy, *i.dist[:4]]
                                                 for i in problem.intrinsics]).ravel()
    for j, cam in enumerate(problem.panoramas):
        x[layout.pano_cols(np.array([j]))[0]] = np.concatenate([
            np.zeros(3), cam.center - problem.origin,
            cam.intrinsics.vector(layout.pano_names)])
    return x


class ResidualModel:
    """Residual vector and Jacobian sparsity of one problem with fixed observation masks.

    ``keep_tie``, ``keep_gcp``, ``keep_line`` (bool per observation) drop rejected
    observations; ``gauge`` adds the 7 inner-constraint rows.
    """

    def __init__(self, problem: AdjustProblem, layout: ParameterLayout, sigmas: Sigmas,
                 keep_tie=None, keep_gcp=None, keep_line=None, gauge: bool = False,
                 keep_pano=None):
        p = problem
        self.p, self.layout, self.sigmas, self.gauge = p, layout, sigmas, gauge
        self.R0 = np.array([c.pose.R for c in p.photos])
        self.C0 = np.array([c.center for c in p.photos]) - p.origin
        self.K0 = np.array([[i.fx, i.fy, i.cx, i.cy] for i in p.intrinsics]).reshape(-1, 4)
        self.D0 = np.array([i.dist for i in p.intrinsics]).reshape(-1, 8)
        self.tie = np.flatnonzero(np.ones(len(p.tie_photo), bool) if keep_tie is None
                                  else keep_tie)
        self.gcp = np.flatnonzero(np.ones(len(p.gcp_photo), bool) if keep_gcp is None
                                  else keep_gcp)
        self.line = np.flatnonzero(np.ones(len(p.line_photo), bool) if keep_line is None
                                   else keep_line)
        self.pano = np.flatnonzero(np.ones(len(p.pano_index), bool) if keep_pano is None
                                   else keep_pano)
        if len(self.line) and not layout.self_calibrate:
            self.line_u = self._undistort_lines(self.K0, self.D0)  # fixed intrinsics
        dC = self.C0 - self.C0.mean(0)
        self.gauge_spread = max(float(np.sqrt((dC ** 2).sum(1).mean())), 1e-9)
        self.block_rows = self._block_rows()
        self.weights: dict[str, np.ndarray] = {}

    # --- unpacking ------------------------------------------------------------------------

    def unpack(self, x: np.ndarray):
        """-> (R (n, 3, 3), C (n, 3), points (P, 3), gcps (G, 3), K (c, 4), D (c, 8))."""
        L = self.layout
        ph = x[:L.point0].reshape(-1, 6)
        R = rotation_from_vector(ph[:, :3]) @ self.R0
        C = ph[:, 3:]
        X = x[L.point0:L.gcp0].reshape(-1, 3)
        G = x[L.gcp0:L.intr0].reshape(-1, 3)
        if L.self_calibrate:
            intr = x[L.intr0:L.pano0].reshape(-1, N_INTR)
            K = intr[:, :4]
            D = self.D0.copy()
            D[:, :4] = intr[:, 4:]
        else:
            K, D = self.K0, self.D0
        return R, C, X, G, K, D

    def panoramas_at(self, x: np.ndarray) -> list:
        """The panoramic cameras at ``x``, in the origin-relative frame (they project
        origin-relative points)."""
        from gltex.camera import Pose
        from gltex.panoramic import PanoramicCamera

        L, out = self.layout, []
        for j, cam in enumerate(self.p.panoramas):
            c = x[L.pano_cols(np.array([j]))[0]]
            R = rotation_from_vector(c[None, :3])[0] @ cam.pose.R
            intr = cam.intrinsics.with_vector(c[6:], L.pano_names)
            out.append(PanoramicCamera(intr, Pose.from_center(R, c[3:6]), cam.name))
        return out

    def _pano_residuals(self, x: np.ndarray, X: np.ndarray) -> np.ndarray:
        p, v = self.p, self.pano
        out = np.zeros((len(v), 2))
        if len(v) == 0:
            return out
        pano, point = p.pano_index[v], p.pano_point[v]
        for j, cam in enumerate(self.panoramas_at(x)):
            sel = np.flatnonzero(pano == j)
            if len(sel):
                out[sel] = cam.project(X[point[sel]]) - p.pano_xy[v[sel]]
        return out / p.pano_sigma_px

    def _project(self, R, C, K, D, photo, Xrel):
        cam = self.p.camera_of_photo[photo]
        Xc = np.einsum("nij,nj->ni", R[photo], Xrel - C[photo])
        xy = Xc[:, :2] / Xc[:, 2:3]
        xd = distort_normalized(xy, D[cam])
        k = K[cam]
        return np.stack([k[:, 0] * xd[:, 0] + k[:, 2], k[:, 1] * xd[:, 1] + k[:, 3]], -1)

    def _undistort_lines(self, K, D):
        p = self.p
        idx = self.line
        cam = p.camera_of_photo[p.line_photo[idx]]
        k = K[cam]
        xy = p.line_xy[idx]
        xn = np.stack([(xy[:, 0] - k[:, 2]) / k[:, 0], (xy[:, 1] - k[:, 3]) / k[:, 1]], -1)
        return undistort_normalized(xn, D[cam])

    # --- residuals ------------------------------------------------------------------------

    def blocks(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """Normalised residuals per block: tie (m, 2), gcp_image (k, 2), gcp (g, 3),
        line (q,), gps (h, 3), gauge (7,)."""
        p, s = self.p, self.sigmas
        R, C, X, G, K, D = self.unpack(x)
        out = {}
        t = self.tie
        out["tie"] = (self._project(R, C, K, D, p.tie_photo[t], X[p.tie_point[t]])
                      - p.tie_xy[t]) / s.tie_px
        g = self.gcp
        out["gcp_image"] = (self._project(R, C, K, D, p.gcp_photo[g], G[p.gcp_index[g]])
                            - p.gcp_xy[g]) / s.gcp_px
        out["gcp"] = (G - p.gcp_xyz) / p.gcp_sigma[:, None]
        q = self.line
        if len(q):
            u = self._undistort_lines(K, D) if self.layout.self_calibrate else self.line_u
            ph = p.line_photo[q]
            E = p.line_endpoints[p.line_index[q]]                      # (q, 2, 3)
            A = np.einsum("nij,nj->ni", R[ph], E[:, 0] - C[ph])
            B = np.einsum("nij,nj->ni", R[ph], E[:, 1] - C[ph])
            n = np.cross(A, B)
            d = (n[:, 0] * u[:, 0] + n[:, 1] * u[:, 1] + n[:, 2]) / np.hypot(n[:, 0], n[:, 1])
            k = K[p.camera_of_photo[ph]]
            out["line"] = d * 0.5 * (k[:, 0] + k[:, 1]) / p.line_sigma_px[p.line_index[q]]
        else:
            out["line"] = np.zeros(0)
        out["pano"] = self._pano_residuals(x, X)
        pl = p.surf_plane
        out["surface"] = ((np.einsum("ij,ij->i", X[p.surf_point], pl[:, :3]) - pl[:, 3])
                          / p.surf_sigma_m)
        out["gps"] = (C[p.gps_photo] - p.gps_xyz) / p.gps_sigma
        if self.gauge:
            dC = C - self.C0
            rel = self.C0 - self.C0.mean(0)
            out["gauge"] = GAUGE_WEIGHT * np.concatenate([
                dC.mean(0), np.cross(rel, dC).mean(0) / self.gauge_spread,
                [np.einsum("ij,ij->", rel, dC) / len(rel) / self.gauge_spread]])
        else:
            out["gauge"] = np.zeros(0)
        return out

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """The residual vector, each observation scaled by the square root of its robust
        weight (``self.weights``: kind -> (k,) per kept observation; default 1)."""
        out = []
        for kind, b in self.blocks(x).items():
            w = self.weights.get(kind)
            if w is not None:
                b = b * np.sqrt(w).reshape((-1,) + (1,) * (b.ndim - 1))
            out.append(b.ravel())
        return np.concatenate(out)

    def _block_rows(self) -> dict[str, slice]:
        sizes = {"tie": 2 * len(self.tie), "gcp_image": 2 * len(self.gcp),
                 "gcp": 3 * len(self.p.gcp_xyz), "line": len(self.line),
                 "pano": 2 * len(self.pano), "surface": len(self.p.surf_point), "gps": 3 * len(self.p.gps_photo), "gauge": 7 if self.gauge else 0}
        rows, start = {}, 0
        for k, n in sizes.items():
            rows[k] = slice(start, start + n)
            start += n
        self.n_rows = start
        return rows

    # --- sparsity -------------------------------------------------------------------------

    def sparsity(self):
        """(n_rows, n_params) scipy.sparse 0/1 matrix of the Jacobian's structure."""
        p, L = self.p, self.layout
        rows, cols = [], []

        def add(row0, n_per, col_blocks):
            """col_blocks: list of (m, k) column arrays; each observation has n_per rows."""
            if not col_blocks or len(col_blocks[0]) == 0:
                return
            c = np.concatenate(col_blocks, 1)                     # (m, k)
            r = row0 + n_per * np.arange(len(c))[:, None] + np.arange(n_per)  # (m, n_per)
            rows.append(np.repeat(r, c.shape[1], 1).ravel())
            cols.append(np.tile(c, (1, n_per)).ravel())

        def intr(photo):
            return [L.intr_cols(p.camera_of_photo[photo])] if L.self_calibrate else []

        t, g, q = self.tie, self.gcp, self.line
        br = self.block_rows
        add(br["tie"].start, 2, [L.photo_cols(p.tie_photo[t]), L.point_cols(p.tie_point[t]),
                                 *intr(p.tie_photo[t])])
        add(br["gcp_image"].start, 2, [L.photo_cols(p.gcp_photo[g]),
                                       L.gcp_cols(p.gcp_index[g]), *intr(p.gcp_photo[g])])
        add(br["gcp"].start, 3, [L.gcp_cols(np.arange(len(p.gcp_xyz)))])
        add(br["line"].start, 1, [L.photo_cols(p.line_photo[q]), *intr(p.line_photo[q])])
        v = self.pano
        add(br["pano"].start, 2, [L.pano_cols(p.pano_index[v]), L.point_cols(p.pano_point[v])])
        add(br["surface"].start, 1, [L.point_cols(p.surf_point)])
        add(br["gps"].start, 3, [L.photo_cols(p.gps_photo)[:, 3:]])
        if self.gauge:
            c = L.photo_cols(np.arange(p.n_photos))[:, 3:].ravel()
            rows.append(np.repeat(br["gauge"].start + np.arange(7), len(c)))
            cols.append(np.tile(c, 7))
        r = np.concatenate(rows) if rows else np.zeros(0, np.int64)
        c = np.concatenate(cols) if cols else np.zeros(0, np.int64)
        return coo_matrix((np.ones(len(r)), (r, c)), shape=(self.n_rows, L.size)).tocsr()
