"""The photogrammetric adjustment problem: observations and parameter blocks.

Frames and units: world coordinates in metres (the model's world frame); every 3D
quantity inside the problem is stored *relative to* ``origin`` (float64), so that the
unknowns stay small and well scaled. Pixels are OpenCV pixels (centre of the top-left
pixel = (0, 0)), distorted, as measured in the photo.

Parameter blocks (see `ParameterLayout`):
    photo   6 per photo: small-angle rotation update ``w`` (3, radians; the rotation is
            ``R = expm([w]x) @ R0``, i.e. ``w`` about the camera axes) and the camera
            centre ``C - origin`` (3, m).
    point   3 per tie point: ``X - origin`` (m).
    gcp     3 per ground control point: ``X - origin`` (m), tied to its survey value by a
            prior of standard deviation ``sigma``.
    intr    8 per camera (only with self-calibration): fx, fy, cx, cy (px), k1, k2, p1, p2.
    pano    per panoramic line camera (gltex.panoramic): ``w`` (3, rad, as a photo's),
            the stage centre ``C - origin`` (3, m), then its ``pano_calibrate``
            intrinsics (self-calibration of the line; gltex.panoramic.INTRINSIC_NAMES
            order as given).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gltex.camera import Camera, Intrinsics
from gltex.errors import InputError
from gltex.panoramic import SELF_CALIBRATION

INTR_NAMES = ("fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2")


@dataclass
class AdjustProblem:
    """Everything the adjuster needs, with dense indices.

    photos: the initial cameras (one per photo); camera_of_photo (n_photos,) int: index into
    ``intrinsics`` (photos of one physical camera share it for self-calibration).
    points (n_points, 3): initial tie points, relative to origin; point_ids: their COLMAP ids.
    tie_photo, tie_point (m,) int and tie_xy (m, 2) px: tie observations.
    gcp_ids, gcp_xyz (g, 3) relative to origin, gcp_sigma (g,) m; gcp_photo, gcp_index
    (k,), gcp_xy (k, 2) px: their image measurements.
    line_ids, line_endpoints (l, 2, 3) relative to origin, line_sigma_px (l,);
    line_photo, line_index (q,) and line_xy (q, 2) px: points measured along the lines.
    gps_photo (h,), gps_xyz (h, 3) relative to origin, gps_sigma (h, 3) m.
    panoramas: panoramic line cameras (gltex.panoramic.PanoramicCamera, world frame)
    adjusted with the photos; pano_index, pano_point (r,) int and pano_xy (r, 2) px
    (column, row): their observations of the tie points, pano_sigma_px their standard
    deviation; pano_calibrate: the line's intrinsics adjusted (every panorama).
    surf_point (s,) int and surf_plane (s, 4) (unit normal, offset: n . X = d for X
    relative to origin): tie points held on the model's surface (the plane of the mesh
    triangle they were found on) with the standard deviation surf_sigma_m (m).
    """

    origin: np.ndarray
    photos: list[Camera]
    intrinsics: list[Intrinsics]
    camera_of_photo: np.ndarray
    points: np.ndarray
    point_ids: np.ndarray
    tie_photo: np.ndarray
    tie_point: np.ndarray
    tie_xy: np.ndarray
    gcp_ids: list[str] = field(default_factory=list)
    gcp_xyz: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    gcp_sigma: np.ndarray = field(default_factory=lambda: np.zeros(0))
    gcp_photo: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    gcp_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    gcp_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    line_ids: list[str] = field(default_factory=list)
    line_endpoints: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 3)))
    line_sigma_px: np.ndarray = field(default_factory=lambda: np.zeros(0))
    line_photo: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    line_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    line_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    gps_photo: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    gps_xyz: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    gps_sigma: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    panoramas: list = field(default_factory=list)
    pano_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    pano_point: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    pano_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    pano_sigma_px: float = 1.0
    pano_calibrate: tuple = SELF_CALIBRATION
    surf_point: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    surf_plane: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    surf_sigma_m: float = 0.01

    @property
    def n_photos(self) -> int:
        return len(self.photos)

    @property
    def photo_names(self) -> list[str]:
        return [c.name for c in self.photos]

    @property
    def has_datum(self) -> bool:
        """Whether GCPs, control lines or GPS fix the datum (otherwise the gauge is fixed)."""
        n_gcp_obs = len(self.gcp_index)
        return bool(n_gcp_obs or len(self.line_index) or len(self.gps_photo))

    def subset(self, photo_idx, point_idx=None) -> "AdjustProblem":
        """The problem restricted to some photos (and tie points), observations kept only
        where both ends stay; GCPs and lines keep their indices."""
        photo_idx = np.asarray(photo_idx, np.int64)
        pmap = np.full(self.n_photos, -1, np.int64)
        pmap[photo_idx] = np.arange(len(photo_idx))
        if point_idx is None:
            point_idx = np.arange(len(self.points))
        point_idx = np.asarray(point_idx, np.int64)
        qmap = np.full(len(self.points), -1, np.int64)
        qmap[point_idx] = np.arange(len(point_idx))
        keep = (pmap[self.tie_photo] >= 0) & (qmap[self.tie_point] >= 0)
        gk = pmap[self.gcp_photo] >= 0
        lk = pmap[self.line_photo] >= 0
        hk = pmap[self.gps_photo] >= 0
        vk = qmap[self.pano_point] >= 0
        sk = qmap[self.surf_point] >= 0
        return AdjustProblem(
            self.origin, [self.photos[i] for i in photo_idx], self.intrinsics,
            self.camera_of_photo[photo_idx], self.points[point_idx], self.point_ids[point_idx],
            pmap[self.tie_photo[keep]], qmap[self.tie_point[keep]], self.tie_xy[keep],
            self.gcp_ids, self.gcp_xyz, self.gcp_sigma, pmap[self.gcp_photo[gk]],
            self.gcp_index[gk], self.gcp_xy[gk], self.line_ids, self.line_endpoints,
            self.line_sigma_px, pmap[self.line_photo[lk]], self.line_index[lk],
            self.line_xy[lk], pmap[self.gps_photo[hk]], self.gps_xyz[hk], self.gps_sigma[hk],
            list(self.panoramas), self.pano_index[vk], qmap[self.pano_point[vk]],
            self.pano_xy[vk], self.pano_sigma_px, self.pano_calibrate,
            qmap[self.surf_point[sk]], self.surf_plane[sk], self.surf_sigma_m)


def build_problem(model, gcps=None, lines=None, gps=None, *, origin=None,
                  line_sigma_px: float = 1.0, min_track: int = 2) -> AdjustProblem:
    """An AdjustProblem from a COLMAP model (gltex.io.colmap.ColmapModel) and the control
    measurements of gltex.io.control (lists of ControlPoint / ControlLine, GpsPriors).

    Observations naming photos that are not in the model are ignored (a control file
    may cover more photos than one model); tie points seen by fewer than ``min_track``
    photos are dropped. ``origin`` defaults to the mean camera centre.
    """
    images = model.images_sorted()
    if not images:
        raise InputError("the COLMAP model has no images")
    cam_ids = sorted({im.camera_id for im in images})
    cam_index = {cid: k for k, cid in enumerate(cam_ids)}
    photos = [model.camera_of(im.image_id) for im in images]
    if origin is None:
        origin = np.mean([c.center for c in photos], axis=0)
    origin = np.asarray(origin, np.float64)
    photo_of_name = {c.name: i for i, c in enumerate(photos)}
    photo_of_id = {im.image_id: i for i, im in enumerate(images)}

    pids = np.array(sorted(model.points3d), np.int64)
    counts = np.array([len({int(t) for t in model.points3d[p].track[:, 0]
                            if int(t) in photo_of_id}) for p in pids], np.int64)
    pids = pids[counts >= min_track] if len(pids) else pids
    point_of_id = {int(p): k for k, p in enumerate(pids)}
    points = np.array([model.points3d[int(p)].xyz for p in pids]).reshape(-1, 3) - origin
    tp, tq, txy = [], [], []
    for im in images:
        ids = np.asarray(im.point3d_ids)
        for j in np.flatnonzero(ids >= 0):
            k = point_of_id.get(int(ids[j]))
            if k is not None:
                tp.append(photo_of_id[im.image_id])
                tq.append(k)
                txy.append(im.xys[j])
    problem = AdjustProblem(
        origin, photos, [model.cameras[c].intrinsics for c in cam_ids],
        np.array([cam_index[im.camera_id] for im in images], np.int64), points, pids,
        np.array(tp, np.int64), np.array(tq, np.int64), np.array(txy).reshape(-1, 2))

    if gcps:
        problem.gcp_ids = [g.id for g in gcps]
        problem.gcp_xyz = np.array([g.xyz for g in gcps], np.float64).reshape(-1, 3) - origin
        problem.gcp_sigma = np.array([g.sigma for g in gcps], np.float64)
        gp, gi, gxy = [], [], []
        for k, g in enumerate(gcps):
            for name, xy in g.observations:
                if name in photo_of_name:
                    gp.append(photo_of_name[name])
                    gi.append(k)
                    gxy.append(xy)
        problem.gcp_photo, problem.gcp_index = np.array(gp, np.int64), np.array(gi, np.int64)
        problem.gcp_xy = np.array(gxy, np.float64).reshape(-1, 2)
    if lines:
        problem.line_ids = [ln.id for ln in lines]
        problem.line_endpoints = (np.array([ln.endpoints for ln in lines], np.float64)
                                  .reshape(-1, 2, 3) - origin)
        problem.line_sigma_px = np.array([line_sigma_px if ln.sigma_px is None else ln.sigma_px
                                          for ln in lines], np.float64)
        lp, li, lxy = [], [], []
        for k, ln in enumerate(lines):
            for name, pts in ln.observations:
                if name in photo_of_name:
                    pts = np.asarray(pts, np.float64).reshape(-1, 2)
                    lp += [photo_of_name[name]] * len(pts)
                    li += [k] * len(pts)
                    lxy.append(pts)
        problem.line_photo, problem.line_index = np.array(lp, np.int64), np.array(li, np.int64)
        problem.line_xy = np.concatenate(lxy) if lxy else np.zeros((0, 2))
    if gps is not None:
        hp, hx = [], []
        for name, xyz in gps.positions.items():
            if name in photo_of_name:
                hp.append(photo_of_name[name])
                hx.append(xyz)
        problem.gps_photo = np.array(hp, np.int64)
        problem.gps_xyz = np.array(hx, np.float64).reshape(-1, 3) - origin
        problem.gps_sigma = np.tile(np.asarray(gps.sigma, np.float64), (len(hp), 1))
    return problem
