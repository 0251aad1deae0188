"""glTF corner deduplication against a dictionary walk over the corners in order."""

import numpy as np

from gltex.export.gltf import split_corners


def _reference(vertex_ids, uvs):
    seen, corners, indices = {}, [], []
    flat_v = vertex_ids.reshape(-1)
    flat_uv = None if uvs is None else uvs.reshape(-1, 2)
    for k, v in enumerate(flat_v):
        key = (int(v),) if flat_uv is None else (int(v), float(flat_uv[k, 0]), float(flat_uv[k, 1]))
        if key not in seen:  # -0.0 == 0.0 as dictionary keys
            seen[key] = len(corners)
            corners.append(k)
        indices.append(seen[key])
    return np.array(corners), np.array(indices).reshape(-1, 3)


def test_split_corners_matches_a_first_use_walk():
    rng = np.random.default_rng(5)
    vid = rng.integers(0, 400, (3000, 3))
    uvs = np.round(rng.random((3000, 3, 2)) * 8) / 8
    uvs[::5] = 0.0
    uvs[1::7, 0, 0] = -0.0  # the same texture coordinate as 0.0
    for u in (uvs, None):
        corners, indices = split_corners(vid, u)
        ref_corners, ref_indices = _reference(vid, u)
        np.testing.assert_array_equal(corners, ref_corners)
        np.testing.assert_array_equal(indices, ref_indices)
    # a corner shared by two triangles with one uv stays one vertex; a seam splits it
    corners, indices = split_corners(np.array([[0, 1, 2], [2, 1, 3]]),
                                     np.array([[[0, 0], [1, 0], [0, 1]],
                                               [[0, 1], [1, 0.5], [1, 1]]], float))
    np.testing.assert_array_equal(indices, [[0, 1, 2], [2, 3, 4]])
