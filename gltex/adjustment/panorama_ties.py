"""Tie points between a panorama and the RGB photos, for the joint adjustment (issue 20).

``match_panorama`` finds SIFT matches between a panoramic line camera's image (a band,
or a band composite, gltex.panoramic) and each RGB photo of the adjustment the way
``gltex register-image`` matches an image against a render (gltex.registration.image),
with each photo in the render's place:

1. the photo is warped into the panorama through the mesh at a guide pose (the
   panorama's registered pose, ``gltex.register_image``): every panorama pixel's
   surface point (the panoramic depth buffer, ``gltex.zbuffer.panoramic``) is projected
   into the photo and sampled there where the photo sees it (its own depth buffer), so
   the warped photo has the panorama's geometry and resolution (SIFT straight between a
   1600 px photo and a 5 cm panorama found right matches for under half: scale and
   perspective differ too much);
2. contrast-normalised images (percentile stretch, CLAHE), SIFT on the panorama and on
   its inverted copy (a material whose contrast is inverted between RGB and the band
   matches through the copy), Lowe's ratio test both ways and mutual within
   4 x ``window_px`` (``match_guided``);
3. per photo, RANSAC on an affine map from warped to panorama keypoints (a photo's pose
   error shifts and turns its whole warped image alike: its right matches agree while
   the photo poses are still rough), then RANSAC on the panoramic camera model
   (``gltex.registration.pose_fit.ransac_pose``, 4 x ``window_px``) over all photos'
   matches, each with its surface point at the warped keypoint.

A kept match is a new tie point observed in its photo at the pixel the warped keypoint
came from (the warp's source map: the photo measurement of the feature) and in the
panorama at its keypoint; its initial 3D point is the surface point, and it lies on the
plane of its mesh triangle. ``add_panorama`` puts them into an ``AdjustProblem`` beside
the photos' own tie points and GCPs, so that one adjustment (gltex.adjustment.adjuster:
one least-squares problem) refines photos, points and panorama together, the
panorama's line self-calibrated, from the panorama's given (rough) pose.

Frames: world metres; the problem's points relative to its origin; pixels OpenCV.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import cv2
import numpy as np

from gltex.adjustment.problem import AdjustProblem
from gltex.camera import Pose
from gltex.errors import InputError
from gltex.panoramic import SELF_CALIBRATION, PanoramicCamera
from gltex.registration.image import (
    depth_at,
    inversion_tolerant_sift,
    match_guided,
    normalise,
    sift,
)
from gltex.registration.options import ImageRegistrationOptions
from gltex.registration.pose_fit import ransac_pose
from gltex.render.textured import bilinear_samples


@dataclass
class PanoramaTies:
    """Matches of one panorama with the photos: photo (k,) index into the photos given,
    photo_xy (k, 2) and pano_xy (k, 2) pixels, points (k, 3) world (from the photo's
    depth), planes (k, 4) world (unit normal n, offset d: n . X = d) of the mesh
    triangles the points lie on, and the figures per pass (matches, RANSAC inliers, per
    photo counts)."""

    photo: np.ndarray
    photo_xy: np.ndarray
    pano_xy: np.ndarray
    points: np.ndarray
    planes: np.ndarray
    report: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.photo)


def _warped_photo(photo_cam, photo_depth, grey, pano_px, X):
    """The photo's grey image seen from the panorama: (n,) values at the panorama
    pixels ``pano_px`` whose surface points ``X`` (n, 3) the photo sees (its depth
    buffer agrees within 1 % + 2 cm), NaN elsewhere, and (n, 2) the photo pixels they
    come from."""
    px, z = photo_cam.project(X)
    H, W = grey.shape
    ok = (z > 0) & np.isfinite(px).all(1) & (px[:, 0] >= 0) & (px[:, 1] >= 0) \
        & (px[:, 0] <= W - 1) & (px[:, 1] <= H - 1)
    c = np.clip(np.rint(np.nan_to_num(px[:, 0])), 0, W - 1).astype(int)
    r = np.clip(np.rint(np.nan_to_num(px[:, 1])), 0, H - 1).astype(int)
    d = photo_depth[r, c]
    ok &= (d > 0) & (np.abs(np.nan_to_num(z) - d) <= 0.01 * d + 0.02)
    vals = np.full(len(X), np.nan, np.float32)
    if ok.any():
        vals[ok] = bilinear_samples(grey, px[ok, 0], px[ok, 1]).reshape(-1)
    return vals, px


def _photo_features(gl, mesh, photos, load_photo, guide, pano_depth, opt, origin):
    """Per photo: SIFT (keypoints (n, 2) in panorama pixels, descriptors) of the photo
    warped into the panorama through the mesh at the guide pose (``_warped_photo``:
    same geometry and resolution as the panorama, so keypoints match at one scale), and
    for each keypoint the photo pixel it comes from (n, 2) (the warp's source map,
    the warp)."""
    from gltex.registration.image import _stretch
    from gltex.zbuffer import LabelDepthRenderer

    W, H = guide.size
    rows, cols = np.nonzero(pano_depth > 0)
    pano_px = np.stack([cols, rows], 1).astype(np.float64)
    X = guide.unproject(pano_px, pano_depth[rows, cols].astype(np.float64))
    out = []
    with LabelDepthRenderer(gl, mesh.vertices, mesh.faces, origin) as rend:
        for i, cam in enumerate(photos):
            depth = rend.render(cam, with_labels=False).depth
            rgb = load_photo(i)
            grey = cv2.cvtColor(rgb[..., :3], cv2.COLOR_RGB2GRAY).astype(np.float32) / 255.0
            vals, src = _warped_photo(cam, depth, grey, pano_px, X)
            img = np.full((H, W), np.nan, np.float32)
            img[rows, cols] = vals
            drawn = np.isfinite(img)
            if drawn.sum() < 1000:
                out.append((np.zeros((0, 2)), np.zeros((0, 128), np.float32),
                            np.zeros((0, 2))))
                continue
            mask = cv2.erode(drawn.astype(np.uint8), np.ones((7, 7), np.uint8))
            img01 = np.where(drawn, _stretch(np.where(drawn, img, np.nan)), 0.0)
            kp, desc = sift(normalise(img01, opt.clahe_clip), opt.max_features, mask=mask)
            # the photo pixel of each keypoint: the warp's source map, bilinear
            sx = np.full((H, W), np.nan, np.float32)
            sy = np.full((H, W), np.nan, np.float32)
            sx[rows, cols], sy[rows, cols] = src[:, 0], src[:, 1]
            ux = bilinear_samples(sx, kp[:, 0], kp[:, 1]).reshape(-1)
            uy = bilinear_samples(sy, kp[:, 0], kp[:, 1]).reshape(-1)
            ok = np.isfinite(ux) & np.isfinite(uy)
            out.append((kp[ok], desc[ok], np.stack([ux[ok], uy[ok]], 1).astype(np.float64)))
    return out


def _match(features, pano_kp, pano_desc, window, ratio):
    """All photos' matches within ``window`` px: (photo, photo_xy, warped keypoint
    (panorama px), pano_xy) arrays."""
    ph, pxy, wxy, qxy = [], [], [], []
    for i, (kp, desc, src) in enumerate(features):
        if len(kp) == 0:
            continue
        pairs = match_guided(kp, desc, pano_kp, pano_desc, window, ratio)
        ph.append(np.full(len(pairs), i, np.int64))
        pxy.append(src[pairs[:, 0]])
        wxy.append(kp[pairs[:, 0]])
        qxy.append(pano_kp[pairs[:, 1]])
    if not ph:
        return np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros((0, 2)), np.zeros((0, 2))
    return tuple(np.concatenate(a) for a in (ph, pxy, wxy, qxy))


def _consistent(photo, wxy, qxy, threshold_px) -> np.ndarray:
    """(k,) bool: per photo, the matches whose panorama keypoint follows the warped
    keypoint by the photo's common affine map (RANSAC, ``threshold_px``): a photo's
    pose error shifts and turns its whole warped image, the same way over its matches,
    so its right matches agree while the poses are still rough."""
    keep = np.zeros(len(photo), bool)
    for i in np.unique(photo):
        sel = np.flatnonzero(photo == i)
        if len(sel) < 6:
            continue
        _, ok = cv2.estimateAffine2D(wxy[sel].astype(np.float32), qxy[sel].astype(np.float32),
                                     method=cv2.RANSAC, ransacReprojThreshold=threshold_px,
                                     maxIters=2000, confidence=0.999)
        if ok is not None:
            keep[sel[ok.ravel() > 0]] = True
    return keep


def match_panorama(gl, mesh, photos: Sequence, load_photo: Callable[[int], np.ndarray],
                   panorama: PanoramicCamera, image01: np.ndarray, *, guide=None,
                   origin=None, options: ImageRegistrationOptions | None = None
                   ) -> PanoramaTies:
    """SIFT matches between the panorama ``image01`` ((n_rows, n_columns) float in [0,
    1], e.g. ``gltex.registration.image.band_image``) seen by ``panorama`` and the RGB
    photos ``photos`` (gltex.camera.Camera, their current poses; ``load_photo(i)`` ->
    (H, W, 3) uint8 RGB) on ``mesh``: see the module docstring. ``guide``: the pose the
    photos are warped from (a ``Pose`` or panoramic camera), e.g. the panorama's pose
    registered by ``gltex.register_image``; default the panorama's own. Matches are
    kept within 4 x ``window_px``, consistent with their photo's affine map within
    ``ransac_px`` and with the panoramic model within 4 x ``window_px``
    (register-image's ``options``). InputError with fewer than 6."""
    from gltex.zbuffer.panoramic import PanoramicLabelDepthRenderer

    opt = options or ImageRegistrationOptions()
    W, H = panorama.size
    if image01.shape != (H, W):
        raise InputError(f"the panorama image is {image01.shape[1]} x {image01.shape[0]} "
                         f"pixels but its camera is {W} x {H}")
    origin = mesh.default_origin() if origin is None else np.asarray(origin, np.float64)
    if guide is None:
        guide = panorama
    elif isinstance(guide, Pose):
        guide = panorama.with_pose(guide)
    with PanoramicLabelDepthRenderer(gl, mesh.vertices, mesh.faces, origin) as rend:
        buf = rend.render(guide)
    pano_kp, pano_desc = inversion_tolerant_sift(normalise(image01, opt.clahe_clip),
                                                 opt.max_features)
    features = _photo_features(gl, mesh, photos, load_photo, guide, buf.depth, opt, origin)
    photo, pxy, wxy, qxy = _match(features, pano_kp, pano_desc, 4 * opt.window_px, opt.ratio)
    if len(photo) < 6:
        raise InputError(f"only {len(photo)} matches between the panorama "
                         f"{panorama.name!r} and the photos: is its pose within a few "
                         "pixels (register it first), and do photos see what it sees?")
    z = depth_at(buf.depth, wxy, opt.max_depth_step)
    ok = np.isfinite(z)
    photo, pxy, wxy, qxy, z = photo[ok], pxy[ok], wxy[ok], qxy[ok], z[ok]
    X = guide.unproject(wxy, z)
    inl = _consistent(photo, wxy, qxy, opt.ransac_px)
    _, inl2 = ransac_pose(guide, X[inl], qxy[inl], threshold_px=4 * opt.window_px)
    inl[np.flatnonzero(inl)[~inl2]] = False
    col = np.clip(np.rint(wxy[inl, 0]).astype(int), 0, W - 1)
    row = np.clip(np.rint(wxy[inl, 1]).astype(int), 0, H - 1)
    face = buf.labels[row, col].astype(np.int64) - 1
    n = mesh.face_normals[face]
    planes = np.concatenate([n, np.einsum("ij,ij->i", n, mesh.vertices[mesh.faces[face, 0]])
                             [:, None]], 1)
    report = {"panorama": panorama.name, "panorama_keypoints": len(pano_kp),
              "warped_photo_keypoints": [len(f[0]) for f in features],
              "matches": len(photo), "inliers": int(inl.sum()),
              "per_photo": np.bincount(photo[inl], minlength=len(photos)).tolist()}
    return PanoramaTies(photo[inl], pxy[inl], qxy[inl], X[inl], planes, report)


def add_panorama(problem: AdjustProblem, panorama: PanoramicCamera, ties: PanoramaTies, *,
                 sigma_px: float = 1.0, calibrate: Sequence[str] = SELF_CALIBRATION,
                 surface_sigma_m: float | None = 0.01) -> AdjustProblem:
    """``problem`` with the panorama and its tie points: each match a new tie point
    (id after the problem's largest) observed in its photo (a tie observation,
    ``photo`` indexes ``problem.photos``) and in the panorama (a panorama observation of
    ``sigma_px``), its initial point the match's 3D point; the panorama starts from
    ``panorama``'s pose and intrinsics, ``calibrate`` naming the line's parameters
    adjusted. ``surface_sigma_m``: each new point is held on the plane of the mesh
    triangle it was found on with this standard deviation (m; None: free points). A
    point observed by one photo and the panorama alone is otherwise free to slide with
    the panorama along the photo's rays (the panorama's centre is then poorly
    determined); on the model it is fixed by the photo's ray. Several panoramas: call
    once per panorama (one sigma, one ``calibrate`` and one ``surface_sigma_m``)."""
    if len(ties) == 0:
        raise InputError(f"no tie points for the panorama {panorama.name!r}")
    if problem.panoramas and (float(sigma_px) != problem.pano_sigma_px
                              or tuple(calibrate) != tuple(problem.pano_calibrate)):
        raise InputError("every panorama of a problem takes the same sigma_px and calibrate")
    n0 = len(problem.points)
    k = len(ties)
    new_points = np.arange(n0, n0 + k)
    first_id = int(problem.point_ids.max()) + 1 if len(problem.point_ids) else 1
    j = len(problem.panoramas)
    n, d = ties.planes[:, :3], ties.planes[:, 3]
    planes = np.concatenate([n, (d - n @ problem.origin)[:, None]], 1)  # origin-relative
    return replace(
        problem,
        points=np.concatenate([problem.points, ties.points - problem.origin]),
        point_ids=np.concatenate([problem.point_ids, first_id + np.arange(k)]),
        tie_photo=np.concatenate([problem.tie_photo, ties.photo]),
        tie_point=np.concatenate([problem.tie_point, new_points]),
        tie_xy=np.concatenate([problem.tie_xy, ties.photo_xy]),
        panoramas=[*problem.panoramas, panorama],
        pano_index=np.concatenate([problem.pano_index, np.full(k, j, np.int64)]),
        pano_point=np.concatenate([problem.pano_point, new_points]),
        pano_xy=np.concatenate([problem.pano_xy, ties.pano_xy]),
        pano_sigma_px=float(sigma_px), pano_calibrate=tuple(calibrate),
        **({} if surface_sigma_m is None else {
            "surf_point": np.concatenate([problem.surf_point, new_points]),
            "surf_plane": np.concatenate([problem.surf_plane, planes]),
            "surf_sigma_m": float(surface_sigma_m)}))
