"""The naive reference texturer the accuracy benchmark measures gltex against.

Each triangle takes the photo in which its projection covers the most pixels (projected
area of the front-facing triangle, clipped to nothing but the image bounds), with no
occlusion test against other geometry, no outlier rejection, no colour adjustment and
no blending. It is what a quick script would do; it is not used to texture anything.
"""

from __future__ import annotations

import numpy as np

from gltex.camera import Camera


def naive_labels(vertices: np.ndarray, faces: np.ndarray, cameras: list[Camera]
                 ) -> np.ndarray:
    """(m,) photo index with the largest projected area per triangle, -1 if none."""
    best = np.full(len(faces), -1, np.int64)
    best_area = np.zeros(len(faces))
    tri = vertices[faces].reshape(-1, 3)
    for i, cam in enumerate(cameras):
        px, z = cam.project(tri)
        px = px.reshape(-1, 3, 2)
        z = z.reshape(-1, 3)
        w, h = cam.intrinsics.size
        inside = (z > 0).all(1) & (px[..., 0] >= 0).all(1) & (px[..., 0] <= w - 1).all(1)
        inside &= (px[..., 1] >= 0).all(1) & (px[..., 1] <= h - 1).all(1)
        e1, e2 = px[:, 1] - px[:, 0], px[:, 2] - px[:, 0]
        # front-facing (counter-clockwise seen from outside) has a negative cross product
        # in pixel coordinates, whose y axis points down
        area = -0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
        area = np.where(inside & (area > 0), area, 0.0)
        better = area > best_area
        best[better] = i
        best_area[better] = area[better]
    return best
