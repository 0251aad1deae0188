"""The distortion canvas: maps against OpenCV, exact label resampling."""

from __future__ import annotations

import cv2
import numpy as np

from gltex.camera import Intrinsics
from gltex.canvas import NEAREST, make_canvas

LENS = Intrinsics(800, 600, 620.0, 615.0, 401.3, 298.7, [-0.28, 0.09, 0.0015, -0.0009, -0.012])


def test_map_matches_cv2_undistort_points():
    canvas = make_canvas(LENS)
    rng = np.random.default_rng(3)
    px = np.stack([rng.integers(0, 800, 500), rng.integers(0, 600, 500)], 1).astype(float)
    px = np.concatenate([px, [[0, 0], [799, 599], [0, 599], [799, 0]]])
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 300, 1e-14)
    und = cv2.undistortPoints(px[:, None], LENS.K, LENS.opencv_dist, None, None, None,
                              crit)[:, 0]
    ci = canvas.intrinsics
    expected = np.stack([ci.fx * und[:, 0] + ci.cx, ci.fy * und[:, 1] + ci.cy], 1)
    got = np.stack([canvas.map_x[px[:, 1].astype(int), px[:, 0].astype(int)],
                    canvas.map_y[px[:, 1].astype(int), px[:, 0].astype(int)]], 1)
    np.testing.assert_allclose(got, expected, atol=2e-3)  # float32 map storage
    # the canvas covers every photo pixel with a margin
    assert canvas.map_x.min() >= 1 and canvas.map_y.min() >= 1
    assert canvas.map_x.max() <= ci.width - 2 and canvas.map_y.max() <= ci.height - 2


def test_uint32_labels_resample_exactly():
    canvas = make_canvas(LENS)
    ci = canvas.intrinsics
    labels = (np.arange(ci.width * ci.height, dtype=np.uint32) * 65599 + 70000).reshape(
        ci.height, ci.width)
    out = canvas.to_photo(labels, NEAREST)
    ix = np.rint(canvas.map_x).astype(int)
    iy = np.rint(canvas.map_y).astype(int)
    np.testing.assert_array_equal(out, labels[iy, ix])


def test_identity_without_distortion():
    pinhole = LENS.replace(dist=np.zeros(5))
    canvas = make_canvas(pinhole)
    assert canvas.is_identity and canvas.intrinsics is pinhole
