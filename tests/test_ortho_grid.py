"""gltex.ortho: plane frames, grid convention, DSM from mesh and from points, UVs,
projection (against hand-computed values and cv2.projectPoints)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from gltex.camera import Camera, Intrinsics, Pose
from gltex.errors import InputError
from gltex.mesh import Mesh
from gltex.ortho.dsm import dsm_from_mesh, dsm_from_points, fill_gaps, load_points
from gltex.ortho.geotiff import world_file_text
from gltex.ortho.model import ortho_uvs
from gltex.ortho.orthophoto import OrthoOptions, PhotoSource, blend_samples, sample_photo
from gltex.ortho.plane import nadir_grid, plane_axes, plane_grid


def test_nadir_grid_is_map_coordinates():
    pts = np.array([[1000.3, 2000.2, 5.0], [1010.1, 2004.9, 7.0]])
    g = nadir_grid(pts, 0.5)
    # edges snapped to multiples of the GSD: u0 = floor(1000.3/.5)*.5, v0 = ceil(2004.9/.5)*.5
    assert (g.u0, g.v0) == (1000.0, 2005.0)
    assert (g.width, g.height) == (21, 10)        # ceil(10.1/.5)=21, ceil(4.8/.5)=10
    assert g.affine == (0.5, 0.0, 1000.0, 0.0, -0.5, 2005.0)
    # cell (row 2, col 3) centre: u = 1000 + 3.5 * .5, v = 2005 - 2.5 * .5
    u, v = g.cell_centres_uv(2, 3)
    assert (u, v) == (1001.75, 2003.75)
    assert g.cell_of([[1001.75, 2003.75]]) == (np.array([2]), np.array([3]))
    np.testing.assert_allclose(g.to_plane([[1001.75, 2003.75, 6.5]]), [[1001.75, 2003.75, 6.5]])
    # world file: centre of the top-left pixel
    assert world_file_text(g).split() == ["0.5000000000", "0.0000000000", "0.0000000000",
                                          "-0.5000000000", "1000.2500000000", "2004.7500000000"]


def test_vertical_plane_axes_and_extent():
    # plane x = 5 seen from +x: u = up x n = +y (to the right seen from +x), v = +z
    u, v, n = plane_axes([2.0, 0.0, 0.0])
    np.testing.assert_allclose([u, v, n], [[0, 1, 0], [0, 0, 1], [1, 0, 0]], atol=1e-12)
    pts = np.array([[5.0, 1.0, 0.0], [6.0, 3.0, 2.0]])
    g = plane_grid((1.0, 0.0, 0.0, -5.0), pts, 0.25)
    X = g.to_world([[0.0, 0.0, 0.0]])[0]
    assert abs(X[0] - 5.0) < 1e-12                  # the plane point lies on x = 5
    uvh = g.to_plane(pts)
    np.testing.assert_allclose(uvh[:, 2], [0.0, 1.0])  # h = distance in front of the plane
    assert g.width * g.gsd >= 2.0 - 1e-9 and g.height * g.gsd >= 2.0 - 1e-9
    with pytest.raises(InputError):
        plane_grid((0.0, 0.0, 0.0, 1.0), pts, 0.25)
    with pytest.raises(InputError):
        plane_grid((1.0, 0.0, 0.0, -5.0), pts, float("nan"))


def _two_squares():
    """A 4 x 4 m square at z = 2 (x, y in 0..4) and a 1 x 1 m square at z = 5 over
    x 1..2, y 1..2 (both facing up)."""
    v = np.array([[0, 0, 2], [4, 0, 2], [4, 4, 2], [0, 4, 2],
                  [1, 1, 5], [2, 1, 5], [2, 2, 5], [1, 2, 5]], float) + [1000.0, 2000.0, 0.0]
    f = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    return Mesh.from_arrays(v, f)


def test_dsm_from_mesh_heights_and_faces(gl):
    mesh = _two_squares()
    g = nadir_grid(mesh.vertices, 0.25)              # 16 x 16 cells over x, y 1000..1004
    assert g.shape == (16, 16)
    dsm = dsm_from_mesh(gl, g, mesh.vertices, mesh.faces, np.array([1000.0, 2000.0, 0.0]))
    assert dsm.valid.all()
    # the high square covers x 1..2 -> cols 4..7, y 1..2 -> rows (4-2)/.25=8 .. 11
    high = np.zeros((16, 16), bool)
    high[8:12, 4:8] = True
    np.testing.assert_allclose(dsm.height[high], 5.0, atol=1e-4)
    np.testing.assert_allclose(dsm.height[~high], 2.0, atol=1e-4)
    assert set(np.unique(dsm.face[high])) <= {2, 3}
    assert set(np.unique(dsm.face[~high])) <= {0, 1}
    # a tilted plane z = 0.5 x: height at each cell centre
    v = np.array([[0, 0, 0], [4, 0, 2], [4, 4, 2], [0, 4, 0]], float)
    tilt = Mesh.from_arrays(v, np.array([[0, 1, 2], [0, 2, 3]]))
    g2 = nadir_grid(v, 0.1)
    d2 = dsm_from_mesh(gl, g2, v, tilt.faces, np.zeros(3))
    u, _ = g2.cell_centres_uv(np.arange(g2.height)[:, None], np.arange(g2.width)[None, :])
    np.testing.assert_allclose(d2.height, np.broadcast_to(0.5 * u, d2.height.shape), atol=1e-4)
    n = d2.normals(tilt.face_normals)
    np.testing.assert_allclose(n[5, 5], np.array([-0.5, 0, 1]) / np.sqrt(1.25), atol=1e-6)


def test_dsm_from_points_bins_highest_and_fills_gaps():
    rng = np.random.default_rng(1)
    xy = rng.uniform(0, 4, (40000, 2))
    z = 0.5 * xy[:, 0]
    low = np.c_[xy, z - 1.0]                                # a lower layer: must lose
    pts = np.concatenate([np.c_[xy, z], low]) + [500.0, 600.0, 0.0]
    g = nadir_grid(pts, 0.1)
    # cut a hole of 2 cells and leave one big empty region
    dsm = dsm_from_points(g, pts, fill_cells=0)
    uvh = g.to_plane(pts)
    r, c = g.cell_of(uvh[:, :2])
    keep = (r >= 0) & (r < g.height) & (c >= 0) & (c < g.width)
    expect = np.full(g.shape, -np.inf)
    np.maximum.at(expect, (r[keep], c[keep]), uvh[keep, 2])
    np.testing.assert_allclose(dsm.height[np.isfinite(expect)],
                               expect[np.isfinite(expect)].astype(np.float32), atol=1e-5)
    h = dsm.height.copy()
    h[10:12, 10:12] = np.nan          # a 2-cell gap inside the surface
    h[:, 30:] = np.nan                # a wide empty band: not a gap
    filled = fill_gaps(h, 2)
    assert filled[10:12, 10:12].all() and np.isfinite(h[10:12, 10:12]).all()
    # the mean of the neighbours of a plane is the plane (0.5 * u at the centre)
    u, _ = g.cell_centres_uv(10, 10)
    assert abs(h[10, 10] - 0.5 * (u - 500.0)) < 0.06
    assert np.isnan(h[:, 33:]).all()  # the outline is not grown beyond the gap width


def test_load_points_errors(tmp_path):
    bad = tmp_path / "cloud.xyz"
    bad.write_text("1 2 3\n4 nan 6\n")
    with pytest.raises(InputError, match="NaN"):
        load_points(bad)
    with pytest.raises(InputError, match="not found"):
        load_points(tmp_path / "missing.ply")
    junk = tmp_path / "cloud.las"
    junk.write_bytes(b"not a las file")
    with pytest.raises(InputError, match="cloud.las"):
        load_points(junk)
    good = tmp_path / "ok.xyz"
    good.write_text("1 2 3 9\n4 5 6 9\n")
    np.testing.assert_array_equal(load_points(good), [[1, 2, 3], [4, 5, 6]])


def test_sample_photo_pixels_match_cv2_projectpoints():
    """The photo is a float image whose pixels hold their own (x, y): bilinear sampling of
    it returns the projected pixel exactly; compared with cv2.projectPoints."""
    W, H = 640, 480
    intr = Intrinsics(W, H, 520.0, 515.0, 322.5, 241.0,
                      [-0.12, 0.05, 0.001, -0.0015, -0.01])
    cam = Camera(intr, Pose.look_at([3.0, -8.0, 2.0], [0.5, 0.5, 0.3]), "p.jpg")
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    img = np.dstack([xx, yy, np.zeros_like(xx)])
    depth = np.full((H, W), 1e4, np.float32)
    src = PhotoSource(0, cam, [img], depth, depth, 1e9)
    rng = np.random.default_rng(3)
    origin = np.array([0.5, 0.5, 0.0])
    P = rng.uniform(-1.5, 1.5, (2000, 3)) + origin
    N = np.tile(cam.center - P.mean(0), (len(P), 1))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    got = sample_photo(src, tuple((P - origin).T.astype(np.float32)),
                       tuple(N.T.astype(np.float32)), origin,
                       OrthoOptions(max_angle_deg=89.0), gsd=1e-4)
    assert got is not None
    idx, rgb, w = got
    rvec, _ = cv2.Rodrigues(cam.pose.R)
    ref, _ = cv2.projectPoints(P, rvec, cam.pose.t, intr.K, intr.opencv_dist)
    ref = ref.reshape(-1, 2)
    inside = (ref[:, 0] >= 0) & (ref[:, 1] >= 0) & (ref[:, 0] <= W - 1) & (ref[:, 1] <= H - 1)
    assert len(idx) > 1000
    np.testing.assert_array_equal(np.sort(idx), np.flatnonzero(inside))
    np.testing.assert_allclose(rgb[:, :2], ref[idx], atol=0.02)
    assert (w > 0).all()
    # occlusion: a depth buffer nearer than every point hides them all
    near = np.full((H, W), 0.5, np.float32)
    hidden = PhotoSource(0, cam, [img], near, near, 1e9)
    assert sample_photo(hidden, tuple((P - origin).T.astype(np.float32)),
                        tuple(N.T.astype(np.float32)), origin, OrthoOptions(), 1e-4) is None


def test_blend_votes_out_an_occluder():
    # 3 photos agree on a wall colour, one shows a green tree; weights favour the tree photo
    wall, tree = np.array([180.0, 90.0, 70.0]), np.array([40.0, 140.0, 40.0])
    rgb = np.stack([wall + 3, wall - 2, wall + 1, tree])[:, :, None].astype(np.float32)
    ok = np.ones((4, 1), bool)
    w = np.array([[1.0], [1.0], [1.0], [10.0]], np.float32)
    colour, seen, kept = blend_samples(ok, rgb, w, OrthoOptions())
    np.testing.assert_allclose(colour[:, 0], wall + 2 / 3, atol=1e-4)
    assert seen[0] and kept[0] in (0, 1, 2)
    best, _, k = blend_samples(ok, rgb, w, OrthoOptions(blend="best"))
    np.testing.assert_allclose(best[:, 0], tree)


def test_ortho_uvs_corners():
    g = nadir_grid(np.array([[0.0, 0.0, 0.0], [8.0, 4.0, 0.0]]), 0.5)
    uv = ortho_uvs(g, np.array([[0.0, 4.0, 1.0], [8.0, 0.0, 3.0], [2.0, 3.0, 0.0]]))
    # top-left corner -> (0, 0), bottom-right -> (1, 1) (glTF: v down)
    np.testing.assert_allclose(uv, [[0, 0], [1, 1], [0.25, 0.25]], atol=1e-12)


def test_load_points_las_and_ply(tmp_path):
    import laspy
    import trimesh

    pts = np.array([[651000.25, 6861000.5, 40.125], [651001.0, 6861002.0, 41.5]])
    header = laspy.LasHeader(point_format=3, version="1.2")
    header.scales = np.array([0.001, 0.001, 0.001])
    header.offsets = np.array([651000.0, 6861000.0, 0.0])
    las = laspy.LasData(header)
    las.x, las.y, las.z = pts[:, 0], pts[:, 1], pts[:, 2]
    las.write(tmp_path / "c.las")
    np.testing.assert_allclose(load_points(tmp_path / "c.las"), pts, atol=1e-3)
    trimesh.PointCloud(pts).export(tmp_path / "c.ply")
    np.testing.assert_allclose(load_points(tmp_path / "c.ply"), pts, atol=1e-6)


def test_blend_prior_settles_a_tie():
    # two photos see the wall, two a tree; the prior says wall colours are common
    wall, tree = np.array([180.0, 90.0, 70.0]), np.array([40.0, 140.0, 40.0])
    # the tree pair agrees more tightly: without the prior the medoid picks the tree
    rgb = np.stack([tree + 1, wall + 3, tree - 1, wall - 3])[:, :, None].astype(np.float32)
    ok = np.ones((4, 1), bool)
    w = np.ones((4, 1), np.float32)
    prior = np.zeros((16, 16, 16), np.float32)
    prior[180 // 16, 90 // 16, 70 // 16] = 1.0
    colour, _, _ = blend_samples(ok, rgb, w, OrthoOptions(), None, prior)
    np.testing.assert_allclose(colour[:, 0], wall, atol=1e-4)
    no_prior, _, _ = blend_samples(ok, rgb, w, OrthoOptions(), None, None)
    np.testing.assert_allclose(no_prior[:, 0], tree, atol=1e-4)
