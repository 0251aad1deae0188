"""Charts in façade mode (gltex.facades.gather_charts): the noisy parts of a mesh gathered
into charts, checked against independent references: scipy's connected components for
edge connectivity, cv2 rasterisation of every chart's projected triangles for folds, and
the planar façades a chart-free segmentation gives for what must not change."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from gltex.errors import InputError
from gltex.facades import face_adjacency, segment_facades
from gltex.mesh import Mesh
from gltex.options import OptionError, TextureOptions


def _grid_faces(nx: int, ny: int, offset: int = 0) -> np.ndarray:
    i = np.arange(nx - 1)[None, :] + nx * np.arange(ny - 1)[:, None]
    a, b, c, d = i, i + 1, i + nx, i + nx + 1
    return np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3),
                           np.stack([a, d, c], -1).reshape(-1, 3)]) + offset


def rough_wall_and_flat_roof(seed: int = 0, n: int = 41):
    """A 10 m x 10 m wall in the x-z plane whose vertices are pushed +-4 cm off its plane at
    random (a photogrammetric wall: every triangle tilted a few degrees, so planar growing
    at 5 deg makes hundreds of tiny regions), sharing its top edge with a flat 10 m x 6 m
    roof of 2 triangles (a plane that must stay one façade)."""
    rng = np.random.default_rng(seed)
    x, z = np.meshgrid(np.linspace(0, 10, n), np.linspace(0, 10, n))
    y = rng.uniform(-0.04, 0.04, x.shape)
    y[-1, :] = 0.0                                          # the top edge is straight
    wall = np.stack([x, y, z], -1).reshape(-1, 3)
    faces = _grid_faces(n, n)[:, [0, 2, 1]]                 # wound outward (towards +Y)
    top = np.arange(n * (n - 1), n * n)
    roof_back = np.array([[0, 6, 10], [10, 6, 10]], float)
    verts = np.concatenate([wall, roof_back])
    k0, k1 = len(wall), len(wall) + 1
    roof = np.array([[top[0], top[-1], k1], [top[0], k1, k0]])
    # the roof's two triangles share the wall's top corners; the straight top edge is
    # split at every wall vertex, so the roof is joined to the wall by its corners only
    return Mesh.from_arrays(verts, np.concatenate([faces, roof])), len(faces)


def test_rough_wall_becomes_few_charts_and_the_roof_stays_one_facade():
    mesh, n_wall = rough_wall_and_flat_roof()
    plain = segment_facades(mesh, angle_tol_deg=5.0, dist_tol=0.01)
    charted = segment_facades(mesh, angle_tol_deg=5.0, dist_tol=0.01, chart_max_faces=8,
                              chart_angle_deg=30.0)
    n_plain = len(plain.facades)
    assert n_plain > 2000, n_plain            # the wall shatters into tiny regions (2,422)
    assert len(charted.facades) <= 8, len(charted.facades)        # measured: 6
    # every face keeps a façade, and the roof is the same façade as without charts
    assert (charted.facade_of_face >= 0).all()
    roof_plain = plain.facades[plain.facade_of_face[n_wall]]
    roof = charted.facades[charted.facade_of_face[n_wall]]
    assert list(roof.face_indices) == [n_wall, n_wall + 1]
    np.testing.assert_array_equal(roof.normal, roof_plain.normal)
    np.testing.assert_array_equal(roof.u_axis, roof_plain.u_axis)
    # the wall's chart: its mean normal is along Y within a degree, it reports its roughness
    wall = charted.facades[charted.facade_of_face[0]]
    assert np.degrees(np.arccos(abs(wall.normal[1]))) < 1.0
    assert 0.03 < wall.max_dist < 0.09
    assert wall.kind == "wall"


@pytest.mark.parametrize("angle", [20.0, 30.0, 45.0])
def test_charts_are_edge_connected_within_their_angle_and_do_not_fold(angle):
    """A rougher, curved surface (a quarter cylinder of radius 6 m with +-3 cm noise):
    every chart is one edge-connected component (scipy), its triangles' normals are
    within the angle of the chart's normal (plus the drift of a running mean), and its
    triangles projected on the chart's plane overlap nowhere (cv2 rasterisation)."""
    rng = np.random.default_rng(3)
    n = 31
    a, z = np.meshgrid(np.linspace(0, np.pi / 2, n), np.linspace(0, 8, n))
    r = 6.0 + rng.uniform(-0.03, 0.03, a.shape)
    verts = np.stack([r * np.cos(a), r * np.sin(a), z], -1).reshape(-1, 3)
    mesh = Mesh.from_arrays(verts, _grid_faces(n, n))
    seg = segment_facades(mesh, angle_tol_deg=5.0, dist_tol=0.01, chart_max_faces=8,
                          chart_angle_deg=angle)
    plain = segment_facades(mesh, angle_tol_deg=5.0, dist_tol=0.01)
    # measured: 1,279 regions without charts, 460-467 with (the planar strips of more
    # than 8 faces stay façades)
    assert len(seg.facades) < 0.4 * len(plain.facades), (len(seg.facades), len(plain.facades))
    assert max(len(f.face_indices) for f in seg.facades) > 100
    pairs = face_adjacency(mesh)
    normals = mesh.face_normals
    for f in seg.facades:
        idx = np.asarray(f.face_indices)
        if len(idx) < 2:
            continue
        local = {int(g): k for k, g in enumerate(idx)}
        inner = [(local[p], local[q]) for p, q in pairs.tolist() if p in local and q in local]
        graph = sp.coo_matrix((np.ones(len(inner)), tuple(np.array(inner).T)),
                              shape=(len(idx),) * 2)
        assert connected_components(graph, directed=False)[0] == 1, f.facade_id
        dev = np.degrees(np.arccos(np.clip(normals[idx] @ f.normal, -1, 1)))
        assert dev.max() < angle + 10.0, (f.facade_id, dev.max())
        # fold check: rasterise every projected triangle at 1 cm and count texels that
        # more than one triangle covers (shared edges are left out: each triangle is shrunk
        # to 0.7 about its centroid, a gap of several texels; a fold overlaps far more)
        uv = np.stack([f.to_uv(mesh.vertices[t]) for t in mesh.faces[idx]])     # (k, 3, 2)
        lo = uv.reshape(-1, 2).min(0)
        px = (uv - lo) / 0.01
        cen = px.mean(axis=1, keepdims=True)
        px = cen + (px - cen) * 0.7
        size = np.ceil(px.reshape(-1, 2).max(0)).astype(int) + 2
        cover = np.zeros((size[1], size[0]), np.uint16)
        for tri in px:
            one = np.zeros_like(cover, np.uint8)
            cv2.fillConvexPoly(one, np.round(tri * 16).astype(np.int32), 1, cv2.LINE_8, 4)
            cover += one
        assert cover.max() <= 1, (f.facade_id, int((cover > 1).sum()))


def test_chart_options_are_checked():
    mesh, _ = rough_wall_and_flat_roof()
    with pytest.raises(InputError, match="chart_angle_deg"):
        segment_facades(mesh, chart_max_faces=8, chart_angle_deg=95.0)
    with pytest.raises(OptionError, match="chart_max_faces"):
        TextureOptions(chart_max_faces=-1)
    with pytest.raises(OptionError, match="chart_angle_deg"):
        TextureOptions(chart_angle_deg=0.0)
    assert TextureOptions().chart_max_faces == 8
