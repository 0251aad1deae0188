"""Colour observations' 3 x 3 window means against a per-point numpy loop."""

import numpy as np

from gltex.camera import Camera, Intrinsics, Pose
from gltex.texturing.colour import ColourObservations


def _scene(n_points=4000, seed=3):
    rng = np.random.default_rng(seed)
    intr = Intrinsics(320, 240, 300.0, 300.0, 159.5, 119.5, [-0.05, 0.01])
    cam = Camera(intr, Pose(np.eye(3), np.zeros(3)), "a.jpg")
    # points in front of the camera, some projecting outside the image or onto its border
    pts = np.column_stack([rng.uniform(-0.7, 0.7, n_points), rng.uniform(-0.5, 0.5, n_points),
                           rng.uniform(1.0, 3.0, n_points)])
    face = rng.integers(0, 50, n_points)
    image = rng.integers(0, 256, (240, 320, 3), dtype=np.uint8)
    labels = rng.integers(0, 51, (240, 320)).astype(np.int32)  # face + 1, 0 = background
    return cam, pts, face, image, labels


def test_window_means_match_a_per_point_loop():
    cam, pts, face, image, labels = _scene()
    obs = ColourObservations(pts, face)
    obs.add(0, cam, labels, image)

    px, z = cam.project(pts)
    expected_idx, expected_rgb = [], []
    for k, ((x, y), depth) in enumerate(zip(px, z)):
        c, r = int(np.rint(x)), int(np.rint(y))
        if depth <= 0 or not (1 <= c < 319 and 1 <= r < 239):
            continue
        if labels[r, c] != face[k] + 1:
            continue
        expected_idx.append(k)
        expected_rgb.append(image[r - 1:r + 2, c - 1:c + 2].reshape(-1, 3).astype(float).mean(0))
    assert len(expected_idx) > 50
    np.testing.assert_array_equal(obs.point[0], expected_idx)
    np.testing.assert_allclose(obs.rgb[0], np.array(expected_rgb), rtol=0, atol=1e-12)
    assert (obs.photo[0] == 0).all()
