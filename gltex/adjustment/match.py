"""Automatic tie points: SIFT features, pairwise matching, tracks, triangulation.

``match_photos(model, image_dir, options)`` takes a COLMAP model (intrinsics and poses, which
may be approximate) and the photos, and returns a new model with the same cameras and images,
each image's 2D points replaced by the matched keypoints, and one 3D point per track:

1. SIFT (``cv2.SIFT_create``) per photo on a grey copy downscaled to ``max_side`` pixels,
   at most ``max_features`` keypoints (strongest first); keypoints are scaled back to the
   full-size photo (OpenCV pixels, distorted, as measured).
2. Pairs: all pairs for small sets, else for each photo its ``neighbors`` nearest photos
   (camera centre distance) whose viewing directions differ by less than
   ``max_view_angle_deg`` (`select_pairs`).
3. Per pair: nearest two descriptors both ways, Lowe's ratio test, mutual check; matches
   far (``epipolar_band_px``) from the epipolar lines of the model's poses are dropped; then
   RANSAC on the essential matrix of the undistorted normalised points (the intrinsics are
   known; the poses are only approximate, the ones the adjuster is to refine, so the
   threshold ``ransac_px`` applies to the estimated matrix), or on the fundamental matrix
   (``geometry="fundamental"``).
4. Tracks: connected components of the match graph (union-find over matches); a track
   with two observations in one photo is dropped.
5. Triangulation with the model's poses (`gltex.adjustment.intersect.triangulate_tracks`);
   observations reprojecting worse than ``max_error_px`` (or ``error_scale`` times the
   median error in that photo, when larger: approximate poses leave pixels of error on
   correct matches) are removed once and the track re-triangulated; tracks with fewer than
   2 photos, an intersection angle below ``min_angle_deg`` or a point behind a camera are
   dropped.

Memory is bounded by (photos x max_features) descriptors (128 float32 each: 100 photos x
4000 features = 205 MB); one photo is decoded at a time.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from itertools import combinations
from pathlib import Path

import cv2
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from gltex.adjustment.intersect import triangulate_tracks
from gltex.arrays import unique_values
from gltex.camera import Camera
from gltex.errors import InputError
from gltex.io.atomic import atomic_write_text
from gltex.io.colmap import ColmapImage, ColmapModel, ColmapPoint3D, write_model
from gltex.io.photos import load_photo
from gltex.options import MatchOptions
from gltex.progress import ProgressFn, silent



@dataclass(frozen=True, eq=False)
class Features:
    """keypoints (n, 2) distorted OpenCV pixels of the full-size photo; descriptors (n, 128)
    float32 SIFT; colors (n, 3) uint8 RGB at the keypoints."""

    keypoints: np.ndarray
    descriptors: np.ndarray
    colors: np.ndarray


@dataclass
class MatchResult:
    """model: the tie-point model; stats: figures of the run (tracks, mean track length,
    reprojection RMS in px, pairs, seconds per step)."""

    model: ColmapModel
    stats: dict = field(default_factory=dict)

    def save(self, out_dir: str | Path, *, binary: bool = False) -> Path:
        """Write the tie-point model to ``out_dir`` (COLMAP text, or .bin with
        ``binary``) and ``match_report.json`` with the stats, atomically."""
        out_dir = Path(out_dir)
        write_model(self.model, out_dir, ".bin" if binary else ".txt")
        atomic_write_text(out_dir / "match_report.json", json.dumps(self.stats, indent=1) + "\n")
        return out_dir

    def summary(self) -> str:
        """One line: tracks, track length, reprojection RMS, pairs, features, seconds."""
        s = self.stats
        return (f"{s['tracks']} tracks, mean track length {s['mean_track_length']:.2f}, "
                f"reprojection RMS {s['reprojection_rms_px']:.2f} px; {s['pairs_verified']}/"
                f"{s['pairs']} pairs verified, {s['features']} features in {s['images']} "
                f"photos; {s['seconds']:.1f} s")


def detect_features(rgb: np.ndarray, options: MatchOptions) -> Features:
    """SIFT keypoints of one (H, W, 3) uint8 photo, detected on a grey copy downscaled so
    that its longest side is at most ``options.max_side``."""
    H, W = rgb.shape[:2]
    grey = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2GRAY)
    scale = min(1.0, options.max_side / max(H, W))
    if scale < 1.0:
        w, h = max(1, round(W * scale)), max(1, round(H * scale))
        grey = cv2.resize(grey, (w, h), interpolation=cv2.INTER_AREA)
    h, w = grey.shape
    sift = cv2.SIFT_create(nfeatures=options.max_features)
    kps, desc = sift.detectAndCompute(grey, None)
    if desc is None or not kps:
        return Features(np.zeros((0, 2)), np.zeros((0, 128), np.float32),
                        np.zeros((0, 3), np.uint8))
    kps, desc = kps[: options.max_features], desc[: options.max_features]
    small = np.array([k.pt for k in kps], dtype=np.float64)
    # pixel centres: small pixel i covers full pixels [i sx, (i + 1) sx) -> centre convention
    sx, sy = W / w, H / h
    full = np.c_[(small[:, 0] + 0.5) * sx - 0.5, (small[:, 1] + 0.5) * sy - 0.5]
    ix = np.clip(np.rint(full[:, 0]).astype(int), 0, W - 1)
    iy = np.clip(np.rint(full[:, 1]).astype(int), 0, H - 1)
    return Features(full, np.asarray(desc, np.float32), rgb[iy, ix].astype(np.uint8))


def select_pairs(cameras: list[Camera], options: MatchOptions) -> list[tuple[int, int]]:
    """Photo index pairs (i < j) to match, sorted."""
    n = len(cameras)
    mode = options.pairs
    if mode == "auto":
        mode = "all" if n <= options.all_pairs_max else "nearest"
    if mode == "all":
        return list(combinations(range(n), 2))
    centers = np.array([c.center for c in cameras])
    axes = np.array([c.pose.R[2] for c in cameras])  # viewing directions in world
    dist = np.linalg.norm(centers[:, None] - centers[None], axis=2)
    cos = np.clip(axes @ axes.T, -1, 1)
    far = cos < np.cos(np.radians(options.max_view_angle_deg))
    dist[far] = np.inf
    np.fill_diagonal(dist, np.inf)
    pairs = set()
    for i in range(n):
        for j in np.argsort(dist[i])[: options.neighbors]:
            if np.isfinite(dist[i, j]):
                pairs.add((int(min(i, j)), int(max(i, j))))
    return sorted(pairs)


def _top2(d: np.ndarray, axis: int):
    """(index of the smallest, smallest, second smallest) of d along axis (d is modified
    and restored)."""
    idx = np.argmin(d, axis=axis)
    other = np.arange(d.shape[1 - axis])
    where = (other, idx) if axis == 1 else (idx, other)
    best = d[where].copy()
    d[where] = np.inf
    second = d.min(axis=axis)
    d[where] = best
    return idx, best, second


def match_descriptors(d1: np.ndarray, d2: np.ndarray, ratio: float, *,
                      block: int = 2048) -> np.ndarray:
    """(m, 2) index pairs (into d1, d2) whose nearest neighbours (Euclidean, exact) pass
    Lowe's ratio test both ways and are mutual. Distances are computed by blocks of
    ``block`` rows (memory: block x len(d2) float32)."""
    n1, n2 = len(d1), len(d2)
    if n1 < 2 or n2 < 2:
        return np.zeros((0, 2), np.int64)
    d1 = np.asarray(d1, np.float32)
    d2 = np.asarray(d2, np.float32)
    sq2 = (d2 * d2).sum(1)
    b12 = np.empty(n1, np.int64)
    ok12 = np.empty(n1, bool)
    col_idx = np.zeros(n2, np.int64)
    col_best = np.full(n2, np.inf, np.float32)
    col_second = np.full(n2, np.inf, np.float32)
    for s in range(0, n1, block):
        a = d1[s:s + block]
        D = np.maximum((a * a).sum(1)[:, None] + sq2[None] - 2.0 * (a @ d2.T), 0.0)
        idx, best, second = _top2(D, 1)
        b12[s:s + block] = idx
        ok12[s:s + block] = best < ratio * ratio * second  # squared distances
        if len(a) >= 2:
            cidx, cbest, csecond = _top2(np.ascontiguousarray(D.T), 1)
        else:
            cidx, cbest, csecond = np.zeros(n2, np.int64), D[0], np.full(n2, np.inf)
        # merge the block's two best per column with the running two best
        new_best = cbest < col_best
        col_second = np.where(new_best, np.minimum(col_best, csecond),
                              np.minimum(col_second, cbest))
        col_idx = np.where(new_best, cidx + s, col_idx)
        col_best = np.where(new_best, cbest, col_best)
    ok21 = col_best < ratio * ratio * col_second
    i = np.nonzero(ok12)[0]
    j = b12[i]
    keep = ok21[j] & (col_idx[j] == i)
    return np.c_[i[keep], j[keep]].astype(np.int64)


def _epipolar_px(cam1: Camera, cam2: Camera, u1: np.ndarray, u2: np.ndarray) -> np.ndarray:
    """(m,) larger of the two distances (px) of undistorted normalised points u1, u2 to the
    epipolar lines of the other, for the relative pose of the cameras' (approximate) poses."""
    R = cam2.pose.R @ cam1.pose.R.T
    t = cam2.pose.t - R @ cam1.pose.t
    E = np.cross(np.eye(3), t) @ R  # [t]x R: x2^T E x1 = 0
    h1 = np.c_[u1, np.ones(len(u1))]
    h2 = np.c_[u2, np.ones(len(u2))]
    l2, l1 = h1 @ E.T, h2 @ E  # lines in image 2 and image 1
    alg = np.abs(np.einsum("mi,mi->m", h2, l2))
    with np.errstate(divide="ignore", invalid="ignore"):
        d2 = alg / np.hypot(l2[:, 0], l2[:, 1]) * cam2.intrinsics.fx
        d1 = alg / np.hypot(l1[:, 0], l1[:, 1]) * cam1.intrinsics.fx
    return np.nan_to_num(np.maximum(d1, d2), nan=np.inf)


def verify_pair(cam1: Camera, cam2: Camera, xy1: np.ndarray, xy2: np.ndarray,
                options: MatchOptions) -> np.ndarray:
    """(m,) bool: matches (distorted pixels xy1, xy2, (m, 2) each) consistent with one
    epipolar geometry (RANSAC, threshold ``options.ransac_px`` pixels).

    With ``options.pose_check`` the cameras' approximate poses help: matches farther than
    ``epipolar_band_px`` from the poses' epipolar lines are dropped before RANSAC (on pairs
    with few true matches RANSAC otherwise fits a wrong model to chance matches). The
    rotation implied by the estimated matrix is not compared with the poses': on a planar
    façade the essential matrix is ambiguous and its decomposition unreliable."""
    none = np.zeros(len(xy1), bool)
    if len(xy1) < 8:
        return none
    u1 = cam1.intrinsics.undistort(cam1.intrinsics.normalized_from_pixels(xy1))
    u2 = cam2.intrinsics.undistort(cam2.intrinsics.normalized_from_pixels(xy2))
    f = 0.25 * (cam1.intrinsics.fx + cam1.intrinsics.fy + cam2.intrinsics.fx +
                cam2.intrinsics.fy)
    sel = np.arange(len(xy1))
    if options.pose_check:
        sel = np.nonzero(_epipolar_px(cam1, cam2, u1, u2) < options.epipolar_band_px)[0]
        if len(sel) < max(8, options.min_matches):
            return none
    v1, v2 = np.ascontiguousarray(u1[sel]), np.ascontiguousarray(u2[sel])
    cv2.setRNGSeed(0)  # reproducible RANSAC samples
    if options.geometry == "essential":
        E, mask = cv2.findEssentialMat(v1, v2, np.eye(3), cv2.USAC_DEFAULT, 0.999,
                                       options.ransac_px / f)
    else:
        E, mask = cv2.findFundamentalMat(v1 * f, v2 * f, cv2.USAC_DEFAULT, options.ransac_px,
                                         0.999)
    if E is None or mask is None:
        return none
    inl = mask.ravel().astype(bool)[: len(sel)]
    out = none.copy()
    out[sel[inl]] = True
    return out


def build_tracks(n_features: list[int], pair_matches: dict[tuple[int, int], np.ndarray]):
    """Tracks from pairwise matches: (image_idx (m,), keypoint_idx (m,), track (m,),
    n_tracks), observations sorted by track. Connected components of the match graph; a
    component with two keypoints in one photo, or with one photo only, is dropped."""
    offset = np.concatenate([[0], np.cumsum(n_features)])
    total = int(offset[-1])
    rows, cols = [], []
    for (i, j), m in pair_matches.items():
        rows.append(offset[i] + m[:, 0])
        cols.append(offset[j] + m[:, 1])
    if not rows or total == 0:
        empty = np.zeros(0, np.int64)
        return empty, empty, empty, 0
    r, c = np.concatenate(rows), np.concatenate(cols)
    graph = coo_matrix((np.ones(len(r)), (r, c)), shape=(total, total))
    _, comp = connected_components(graph, directed=False)
    node = unique_values(np.concatenate([r, c]))  # keypoints in at least one match
    image = np.searchsorted(offset, node, side="right") - 1
    comp = comp[node]
    # a track is kept when all its keypoints are in different photos (and >= 2 photos)
    size = np.bincount(comp)
    key = unique_values(comp * (len(n_features) + 1) + image)
    photos = np.bincount(key // (len(n_features) + 1), minlength=len(size))
    good = (photos == size) & (size >= 2)
    keep = good[comp]
    node, image, comp = node[keep], image[keep], comp[keep]
    _, track = np.unique(comp, return_inverse=True)
    order = np.argsort(track, kind="stable")
    return (image[order], (node - offset[image])[order], track[order],
            int(track.max()) + 1 if len(track) else 0)


def _filter_tracks(cameras, image, xy, track, n_tracks, options: MatchOptions):
    """Triangulate, drop bad observations once, re-triangulate; returns the kept
    observations' mask (m,), the points (n_tracks, 3), per-observation errors, kept
    track mask and the error limit used per photo (px)."""
    keep = np.ones(len(xy), bool)
    for round_ in range(2):
        X, angle, err, ok = triangulate_tracks(cameras, image[keep], xy[keep], track[keep],
                                               n_tracks)
        full_err = np.full(len(xy), np.inf)
        full_err[keep] = err
        if round_ == 0:
            # approximate poses (to be adjusted) leave errors of several pixels on correct
            # matches, alike for the observations of one photo: each photo's limit grows
            # with the median error of its observations
            limit = np.full(len(cameras), float(options.max_error_px))
            for k in np.unique(image):
                e = full_err[(image == k) & np.isfinite(full_err)]
                if len(e):
                    limit[k] = max(limit[k], options.error_scale * float(np.median(e)))
            keep &= full_err <= limit[image]
        count = np.bincount(track[keep], minlength=n_tracks)
    bad_track = np.zeros(n_tracks, bool)
    np.logical_or.at(bad_track, track[keep], full_err[keep] > limit[image[keep]])
    good = ok & (count >= 2) & (angle >= options.min_angle_deg) & ~bad_track
    keep &= good[track]
    return keep, X, full_err, good, limit


def match_photos(model: ColmapModel, image_dir, options: MatchOptions | None = None, *,
                 progress: ProgressFn | None = None) -> MatchResult:
    """Tie-point model for the photos of ``model`` found in ``image_dir`` (see the module
    docstring). Raises InputError for missing or unreadable photos or a model without
    at least two images."""
    options = options or MatchOptions()
    progress = progress or silent
    image_dir = Path(image_dir)
    if not image_dir.is_dir():
        raise InputError("image folder not found", image_dir)
    images = model.images_sorted()
    if len(images) < 2:
        raise InputError(f"matching needs at least 2 images, the model has {len(images)}")
    cameras = model.cameras_list()
    t0 = time.perf_counter()
    feats: list[Features] = []
    for k, (im, cam) in enumerate(zip(images, cameras)):
        rgb = load_photo(image_dir / im.name, expected_size=cam.intrinsics.size)
        feats.append(detect_features(rgb, options))
        del rgb
        progress("SIFT features", k + 1, len(images))
    t1 = time.perf_counter()
    pairs = select_pairs(cameras, options)
    pair_matches = {}
    n_raw = n_verified = 0
    for k, (i, j) in enumerate(pairs):
        m = match_descriptors(feats[i].descriptors, feats[j].descriptors, options.ratio)
        n_raw += len(m)
        if len(m) >= options.min_matches:
            inl = verify_pair(cameras[i], cameras[j], feats[i].keypoints[m[:, 0]],
                              feats[j].keypoints[m[:, 1]], options)
            if inl.sum() >= options.min_matches:
                pair_matches[(i, j)] = m[inl]
                n_verified += int(inl.sum())
        progress("matching pairs", k + 1, len(pairs))
    t2 = time.perf_counter()
    image, kp, track, n_tracks = build_tracks([len(f.keypoints) for f in feats], pair_matches)
    xy = np.array([feats[i].keypoints[k] for i, k in zip(image, kp)]).reshape(-1, 2)
    if n_tracks:
        keep, X, err, good, limit = _filter_tracks(cameras, image, xy, track, n_tracks,
                                                   options)
    else:
        keep, X, err, good, limit = (np.zeros(0, bool), np.zeros((0, 3)), np.zeros(0),
                                     np.zeros(0, bool), np.full(len(images),
                                                                options.max_error_px))
    t3 = time.perf_counter()
    out = _tie_model(model, images, feats, image[keep], kp[keep], track[keep], X, err[keep],
                     good)
    n_obs = int(keep.sum())
    n_pts = len(out.points3d)
    stats = {
        "images": len(images), "pairs": len(pairs), "pairs_verified": len(pair_matches),
        "features": int(sum(len(f.keypoints) for f in feats)),
        "matches_ratio_mutual": n_raw, "matches_verified": n_verified,
        "tracks_before_filter": n_tracks, "tracks": n_pts,
        "mean_track_length": n_obs / n_pts if n_pts else 0.0,
        "error_limit_px": [round(float(v), 3) for v in limit],
        "reprojection_rms_px": float(np.sqrt(np.mean(err[keep] ** 2))) if n_obs else 0.0,
        "seconds_features": t1 - t0, "seconds_matching": t2 - t1,
        "seconds_triangulation": t3 - t2, "seconds": time.perf_counter() - t0,
    }
    return MatchResult(out, stats)


def _tie_model(model, images, feats, image, kp, track, X, err, good) -> ColmapModel:
    """The input model's cameras and poses with the kept observations as 2D points and one
    3D point per kept track (ids 1..n in track order; rgb: mean keypoint colour; error: mean
    reprojection error, px)."""
    new_id = np.cumsum(good) * good  # 1-based id of each kept track, 0 elsewhere
    out = ColmapModel(cameras=dict(model.cameras))
    idx_in_image = np.zeros(len(image), np.int64)
    for k, im in enumerate(images):
        sel = np.nonzero(image == k)[0]
        idx_in_image[sel] = np.arange(len(sel))
        out.images[im.image_id] = ColmapImage(
            im.image_id, im.name, im.camera_id, im.cam_from_world,
            feats[k].keypoints[kp[sel]] if len(sel) else np.zeros((0, 2)),
            new_id[track[sel]], im.qvec)
    image_ids = np.array([im.image_id for im in images], np.int64)
    starts = np.searchsorted(track, np.arange(len(good) + 1))
    for t in np.nonzero(good)[0]:
        s, e = starts[t], starts[t + 1]
        if e - s < 2:
            continue
        cols = np.array([feats[i].colors[k] for i, k in zip(image[s:e], kp[s:e])], float)
        out.points3d[int(new_id[t])] = ColmapPoint3D(
            int(new_id[t]), X[t], np.rint(cols.mean(0)).astype(np.uint8),
            float(err[s:e].mean()), np.c_[image_ids[image[s:e]], idx_in_image[s:e]])
    return out
