"""The photo-consistency measures of façade and atlas mode (gltex.texturing.atlas:
colour_deviation, its per-group median, and the pairs' pixel areas of data_costs) against
straightforward references: a loop over the points with np.median, and every pair's
triangle projected by cv2.projectPoints."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import scipy.sparse as sp

from gltex.camera import Camera, Intrinsics, Pose
from gltex.texturing import atlas
from gltex.texturing.colour import ColourObservations


def observations(seed: int, n_photos: int = 9, n_faces: int = 400, points_per_face: int = 1,
                 *, photo_major: bool = True, max_views: int = 7) -> ColourObservations:
    """Random observations as ColourObservations.add leaves them: photo by photo, each
    photo's points ascending, RGB the mean of nine 8-bit values; ``points_per_face``
    sample points per triangle (1: the centroids, in triangle order; more: shuffled);
    without ``photo_major`` the photos' chunks arrive in a shuffled order."""
    rng = np.random.default_rng(seed)
    n_points = n_faces * points_per_face
    point_face = np.arange(n_points) // points_per_face
    if points_per_face > 1:
        point_face = rng.permutation(point_face)
    views = rng.integers(1, max_views + 1, n_points)
    seen_by = [rng.choice(n_photos, min(v, n_photos), replace=False) for v in views]
    obs = ColourObservations(np.zeros((n_points, 3)), point_face.astype(np.int64))
    order = rng.permutation(n_photos) if not photo_major else range(n_photos)
    for i in order:
        pts = np.array([p for p in range(n_points) if i in seen_by[p]], np.int64)
        if pts.size == 0:
            continue
        obs.photo.append(np.full(pts.size, i, np.int64))
        obs.point.append(pts)
        obs.rgb.append(rng.integers(0, 9 * 255 + 1, (pts.size, 3)) / 9.0)
    return obs


def deviation_reference(obs: ColourObservations, gains: np.ndarray):
    """colour_deviation by loops: per point the per-channel np.median of its photos'
    gain-corrected colours, per observation the largest channel difference from it (0
    when the point has one view), per (triangle, photo) the largest; by triangle, photo."""
    ph = np.concatenate(obs.photo)
    pt = np.concatenate(obs.point)
    rgb = np.concatenate(obs.rgb) * gains[ph]
    worst = {}
    for p in np.unique(pt):
        rows = np.flatnonzero(pt == p)
        med = np.median(rgb[rows], axis=0)
        for r in rows:
            dev = float(np.max(np.abs(rgb[r] - med))) if rows.size >= 2 else 0.0
            key = (int(obs.point_face[p]), int(ph[r]))
            worst[key] = max(worst.get(key, 0.0), dev)
    keys = sorted(worst)
    return (np.array([k[1] for k in keys]), np.array([k[0] for k in keys]),
            np.array([worst[k] for k in keys]))


@pytest.mark.parametrize("points_per_face,photo_major", [(1, True), (3, True), (1, False),
                                                         (2, False)],
                         ids=["centroids", "points", "shuffled-photos",
                              "points-shuffled-photos"])
def test_colour_deviation_matches_the_loop_reference(points_per_face, photo_major):
    obs = observations(3, points_per_face=points_per_face, photo_major=photo_major)
    gains = np.exp(np.random.default_rng(4).normal(0.0, 0.2, (9, 3)))
    got = atlas.colour_deviation(obs, gains, 400)
    exp = deviation_reference(obs, gains)
    np.testing.assert_array_equal(got[0], exp[0])
    np.testing.assert_array_equal(got[1], exp[1])
    np.testing.assert_allclose(got[2], exp[2], rtol=0, atol=1e-12)
    assert (got[2] > 40).any() and (got[2] == 0).any()  # some suspects, some single views


def test_median_per_group_dense_and_sorted_paths_agree_with_np_median():
    rng = np.random.default_rng(7)
    n_groups = 300
    group = rng.integers(0, n_groups, 5000)
    group[:5] = 299  # the last group also exists; group 0 may be empty
    values = rng.integers(0, 2296, (5000, 3)) / 9.0 * rng.uniform(0.5, 2.0, (5000, 1))
    exp = np.zeros((n_groups, 3))
    for g in range(n_groups):
        if (group == g).any():
            exp[g] = np.median(values[group == g], axis=0)
    dense = atlas._median_per_group(group, values, n_groups)
    by_sorting = atlas._median_by_sorting(group, values, n_groups)
    np.testing.assert_array_equal(dense, exp)
    np.testing.assert_array_equal(by_sorting, exp)
    # a block size that splits the groups into many blocks gives the same
    old = atlas._MEDIAN_BLOCK_CELLS
    try:
        atlas._MEDIAN_BLOCK_CELLS = 64
        np.testing.assert_array_equal(atlas._median_per_group(group, values, n_groups), exp)
    finally:
        atlas._MEDIAN_BLOCK_CELLS = old


def test_median_per_group_takes_the_sorting_path_for_nan_and_one_huge_group():
    rng = np.random.default_rng(8)
    group = np.r_[np.zeros(2000, np.int64), np.arange(1, 200)]  # one group of 2000
    values = rng.uniform(0, 255, (len(group), 1))
    exp = np.array([[np.median(values[group == g])] for g in range(200)])
    np.testing.assert_array_equal(atlas._median_per_group(group, values, 200), exp)
    values[3, 0] = np.nan
    got = atlas._median_per_group(group, values, 200)
    # lexsort puts NaN last in its group: the median of the others and one +inf
    assert got[0, 0] == np.median(np.where(np.isnan(values[:2000, 0]), np.inf,
                                           values[:2000, 0]))
    np.testing.assert_array_equal(got[1:], exp[1:])


def test_pair_pixel_areas_match_cv2_projections():
    rng = np.random.default_rng(11)
    vertices = rng.uniform(-1.0, 1.0, (60, 3)) + [0.0, 0.0, 6.0]
    faces = rng.integers(0, 60, (80, 3))
    cameras = []
    for k in range(4):
        intr = Intrinsics(640, 480, 500.0 + 20 * k, 505.0, 321.0, 238.0,
                          np.array([-0.2, 0.05, 0.001, -0.002, 0.01]))
        R = cv2.Rodrigues(rng.normal(0.0, 0.1, 3))[0]
        cameras.append(Camera(intr, Pose(R, rng.normal(0.0, 0.3, 3)), f"p{k}"))
    dense = rng.random((4, 80)) < 0.6
    dense[2] = False  # a photo with no pairs
    pairs = sp.csr_matrix(dense.astype(np.int32))
    got = atlas.pair_pixel_areas(cameras, vertices, faces, pairs)
    rows = np.repeat(np.arange(4), np.diff(pairs.indptr))
    for k, (i, f) in enumerate(zip(rows, pairs.indices)):
        cam = cameras[i]
        K = np.array([[cam.intrinsics.fx, 0, cam.intrinsics.cx],
                      [0, cam.intrinsics.fy, cam.intrinsics.cy], [0, 0, 1]])
        px = cv2.projectPoints(vertices[faces[f]], cv2.Rodrigues(cam.pose.R)[0], cam.pose.t,
                               K, cam.intrinsics.dist)[0].reshape(3, 2)
        e1, e2 = px[1] - px[0], px[2] - px[0]
        assert got[k] == pytest.approx(0.5 * abs(e1[0] * e2[1] - e1[1] * e2[0]),
                                       rel=1e-9, abs=1e-9)
