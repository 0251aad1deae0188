"""The procedural sample scene: determinism, geometry, photos and measurements.

References are independent of the renderer where it matters: cv2.projectPoints for every
projection, the GT textures sampled directly for colours.
"""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from gltex.io.colmap import read_model
from gltex.mesh import load_mesh
from gltex.sample import generate_sample, load_sample
from gltex.sample.building import FACADE_ORDER


@pytest.fixture(scope="session")
def scene(tmp_path_factory, gl):
    return generate_sample(tmp_path_factory.mktemp("sample") / "s0", seed=0, small=True, gl=gl)


def project_cv(cam, X):
    rvec = cv2.Rodrigues(cam.pose.R)[0]
    px = cv2.projectPoints(np.asarray(X, float).reshape(-1, 1, 3), rvec, cam.pose.t,
                           cam.intrinsics.K, cam.intrinsics.opencv_dist)[0]
    return px.reshape(-1, 2)


def bilinear(img, px):
    return cv2.remap(img, px[:, 0].astype(np.float32)[:, None],
                     px[:, 1].astype(np.float32)[:, None], cv2.INTER_LINEAR)[:, 0]


def surface_points(scene, n, rng, facades=None):
    faces = np.arange(scene.mesh.n_faces)
    if facades is not None:
        faces = faces[np.isin(scene.face_facade, [FACADE_ORDER.index(f) for f in facades])]
    f = rng.choice(faces, n)
    a, b = rng.random(n), rng.random(n)
    flip = a + b > 1
    a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
    T = scene.mesh.triangles[f]
    return T[:, 0] + a[:, None] * (T[:, 1] - T[:, 0]) + b[:, None] * (T[:, 2] - T[:, 0]), f


def test_layout_and_manifest(scene):
    root = scene.root
    man = json.loads((root / "scene.json").read_text())
    for rel in man["files"].values():
        assert (root / rel).exists(), rel
    for rel in man["ground_truth"]["textures"]:
        assert (root / rel).is_file()
    for view in man["eval"]["views"]:
        for key in ("image", "mask", "faces"):
            assert (root / view[key]).is_file()
    assert len(man["photos"]) == 8 and all((root / p["path"]).is_file() for p in man["photos"])
    assert scene.photo(0).shape == (480, 640, 3)
    assert man["origin"] == [651000.0, 6861000.0, 40.0]
    ranges = [f["faces"] for f in man["mesh"]["facades"]]
    assert ranges[0][0] == 0 and ranges[-1][1] == man["mesh"]["n_faces"]
    assert all(a[1] == b[0] for a, b in zip(ranges[:-1], ranges[1:]))


def test_mesh_file_is_absolute_float64_and_well_formed(scene):
    mesh, report = load_mesh(scene.path("mesh"))
    np.testing.assert_array_equal(mesh.vertices, scene.mesh.vertices)
    np.testing.assert_array_equal(mesh.faces, scene.mesh.faces)
    v = mesh.vertices
    assert v[:, 0].min() > 650900 and v[:, 1].min() > 6860900 and v[:, 2].min() == 40.0
    assert 1500 <= mesh.n_faces <= 6000
    assert np.all(mesh.face_areas > 1e-4)
    # façade normals point out of the building: the walls away from the footprint centre
    centre = mesh.triangles[scene.face_facade != FACADE_ORDER.index("ground")].mean((0, 1))
    walls = np.isin(scene.face_facade, [FACADE_ORDER.index(n) for n in FACADE_ORDER[:4]])
    c = mesh.triangles[walls].mean(1)
    assert np.all(np.einsum("ij,ij->i", mesh.face_normals[walls], c - centre) > 0)
    # no T-junctions: every edge not on the outer ground border is shared by two faces
    e = np.sort(np.concatenate([mesh.faces[:, [0, 1]], mesh.faces[:, [1, 2]],
                                mesh.faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(e, axis=0, return_counts=True)
    assert counts.max() <= 2
    border = counts == 1
    uniq = np.unique(e, axis=0)[border]
    mid = v[uniq].mean(1) - scene.origin
    ground_edge = np.isclose(np.abs(mid[:, 2]), 0.0)
    assert ground_edge.all()  # open edges only at the ground's outer border


def test_same_seed_same_files(scene, tmp_path, gl):
    other = generate_sample(tmp_path / "again", seed=0, small=True, gl=gl)
    files = sorted(p.relative_to(scene.root) for p in scene.root.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(other.root) for p in other.root.rglob("*")
                           if p.is_file())
    for rel in files:
        a, b = (scene.root / rel).read_bytes(), (other.root / rel).read_bytes()
        if rel.suffix == ".jpg":  # the decoded pixels must agree
            np.testing.assert_array_equal(cv2.imdecode(np.frombuffer(a, np.uint8), 1),
                                          cv2.imdecode(np.frombuffer(b, np.uint8), 1))
        else:
            assert a == b, rel
    for ta, tb in zip(scene.textures, other.textures):
        np.testing.assert_array_equal(ta, tb)
    np.testing.assert_array_equal(scene.face_uv, other.face_uv)


def test_other_seed_other_content(scene, tmp_path, gl):
    other = generate_sample(tmp_path / "seed1", seed=1, small=True, n_photos=4, n_eval=1, gl=gl)
    assert not np.array_equal(scene.textures[0], other.textures[0])
    np.testing.assert_array_equal(scene.mesh.faces, other.mesh.faces)  # same geometry


def test_load_sample_round_trip(scene):
    back = load_sample(scene.root)
    np.testing.assert_array_equal(back.mesh.vertices, scene.mesh.vertices)
    np.testing.assert_array_equal(back.face_uv, scene.face_uv)
    for a, b in zip(back.textures, scene.textures):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(back.cameras, scene.cameras):
        np.testing.assert_array_equal(a.pose.R, b.pose.R)
        np.testing.assert_array_equal(a.pose.t, b.pose.t)
        np.testing.assert_array_equal(a.intrinsics.dist, b.intrinsics.dist)
    np.testing.assert_array_equal(back.occluder.vertices_rel, scene.occluder.vertices_rel)


def test_gt_color_at_reads_the_texture(scene):
    """At a texel centre gt_color_at returns that texel; without faces it finds the façade."""
    rng = np.random.default_rng(3)
    for fr, tex in zip(scene.facades, scene.textures):
        s0, s1 = fr.faces
        f = rng.integers(s0, s1, 20)
        cen = scene.mesh.triangles[f].mean(1)
        xy = fr.texture_xy(cen)
        xy = np.floor(xy) + 0.5  # snap to texel centres (still on the façade plane)
        P = fr.top_left + np.outer(xy[:, 0] * fr.texel_size, fr.u_axis) \
            - np.outer(xy[:, 1] * fr.texel_size, fr.v_axis)
        got = scene.gt_color_at(P, f)
        ref = tex[xy[:, 1].astype(int), xy[:, 0].astype(int)] / 255.0
        np.testing.assert_allclose(got, ref, atol=1e-6)
        np.testing.assert_allclose(scene.gt_color_at(cen), scene.gt_color_at(cen, f), atol=1e-6)
        # the per-corner UVs agree with the façade frame
        uvc = scene.face_uv[f].mean(1) * np.array(fr.size_px)
        np.testing.assert_allclose(uvc, fr.texture_xy(cen), atol=1e-3)


def test_photos_agree_with_projectpoints_and_gt(scene, gl):
    """Surface points projected with cv2.projectPoints see their GT colour in the photo."""
    rng = np.random.default_rng(7)
    with scene.gt_scene(gl, with_occluder=True) as gs:
        checked = 0
        for i in range(0, len(scene.cameras), 2):
            cam = scene.cameras[i]
            clean, out = scene.render_clean(gl, i, scene=gs)
            P, f = surface_points(scene, 4000, rng)
            px = project_cv(cam, P)
            z = cam.pose.transform(P)[:, 2]
            W, H = cam.intrinsics.size
            ok = (z > 0) & (px[:, 0] > 3) & (px[:, 0] < W - 4) & (px[:, 1] > 3) & (px[:, 1] < H - 4)
            c = np.rint(px).astype(int)
            # unoccluded: the rendered face at that pixel is the point's own face or one on
            # the same façade at the same depth (the check is about colour, not labels)
            ok[ok] &= np.abs(out.depth[c[ok, 1], c[ok, 0]] - z[ok]) < 0.01 * z[ok]
            idx = np.flatnonzero(ok)
            idx = idx[:600]
            gt = scene.gt_color_at(P[idx], f[idx], footprint=z[idx] / cam.intrinsics.fx)
            got = bilinear(clean, px[idx])
            err = np.abs(got - gt).mean(1)
            assert np.median(err) < 0.03, (i, np.median(err))
            assert np.percentile(err, 75) < 0.06
            # the JPEG is the clean render times the recorded exposure/vignette, plus noise
            photo = scene.photo(i).astype(np.float32) / 255.0
            model = np.clip(clean * scene.effects[i].factor(cam.intrinsics), 0, 1)
            assert np.median(np.abs(photo - model)) < 0.03
            checked += len(idx)
    assert checked > 1000


def test_tie_points_within_three_sigma(scene):
    model = read_model(scene.path("colmap"))
    sigma = scene.manifest["colmap"]["tie_sigma_px"]
    assert len(model.points3d) == scene.manifest["colmap"]["n_points3d"] > 300
    cams = {c.name: c for c in scene.cameras}
    res = []
    for im in model.images.values():
        cam = cams[im.name]
        np.testing.assert_allclose(im.cam_from_world.R, cam.pose.R, atol=1e-9)
        assert np.all(im.point3d_ids >= 1)
        X = np.array([model.points3d[p].xyz for p in im.point3d_ids])
        res.append(np.linalg.norm(project_cv(cam, X) - im.xys, axis=1))
    r = np.concatenate(res)
    # 2D Gaussian: P(|r| > 3 sigma) = exp(-4.5) = 1.1 %, P(|r| > 5 sigma) = 4e-6
    assert np.mean(r < 3 * sigma) > 0.98 and r.max() < 5 * sigma
    assert 0.8 * sigma < np.sqrt(np.mean(r ** 2) / 2) < 1.2 * sigma
    for p in model.points3d.values():
        assert len(p.track) >= 2
        for image_id, k in p.track:
            assert model.images[image_id].point3d_ids[k] == p.point3d_id


def test_perturbed_poses(scene):
    from gltex.sample.observations import PERTURB_ANGLE_DEG, PERTURB_POINT_M, PERTURB_SHIFT_M

    true = read_model(scene.path("colmap"))
    pert = read_model(scene.path("colmap_perturbed"))
    for i, im in true.images.items():
        jm = pert.images[i]
        shift = np.linalg.norm(im.cam_from_world.center - jm.cam_from_world.center)
        dR = im.cam_from_world.R @ jm.cam_from_world.R.T
        ang = np.degrees(np.arccos(np.clip((np.trace(dR) - 1) / 2, -1, 1)))
        assert PERTURB_SHIFT_M[0] - 1e-6 <= shift <= PERTURB_SHIFT_M[1] + 1e-6
        assert PERTURB_ANGLE_DEG[0] - 1e-6 <= ang <= PERTURB_ANGLE_DEG[1] + 1e-6
        np.testing.assert_array_equal(im.xys, jm.xys)
    moved = np.array([np.linalg.norm(true.points3d[k].xyz - pert.points3d[k].xyz)
                      for k in true.points3d])
    assert moved.min() >= PERTURB_POINT_M[0] - 1e-6 and moved.max() <= PERTURB_POINT_M[1] + 1e-6


def test_gcp_lines_gps_lie_on_projections(scene):
    cams = {c.name: c for c in scene.cameras}
    gcp = json.loads(scene.path("gcp").read_text())["points"]
    assert len(gcp) == 8 and sum(len(p["observations"]) >= 2 for p in gcp) >= 6
    sig = scene.manifest["gcp"]["sigma_px"]
    for p in gcp:
        for o in p["observations"]:
            d = np.linalg.norm(project_cv(cams[o["image"]], p["xyz"])[0] - o["xy"])
            assert d < 5 * sig
    lines = json.loads(scene.path("lines").read_text())["lines"]
    n_obs = 0
    for ln in lines:
        a, b = np.array(ln["endpoints"])
        dense = a + np.linspace(0, 1, 2001)[:, None] * (b - a)
        for o in ln["observations"]:
            curve = project_cv(cams[o["image"]], dense)  # the distorted (curved) projection
            xy = np.array(o["points"])
            d = np.min(np.linalg.norm(xy[:, None] - curve[None], axis=2), axis=1)
            assert d.max() < 5 * ln["sigma_px"]
            n_obs += 1
    assert n_obs >= 15
    gps = json.loads(scene.path("gps").read_text())
    off = np.array([np.array(xyz) - cams[name].center for name, xyz in gps["positions"].items()])
    assert len(off) == len(cams)
    assert np.all(np.abs(off) < 5 * np.array(gps["sigma"])) and np.abs(off).max() > 0.3


def test_tree_occludes_a_wall_in_some_photos_only(scene, gl):
    """The tree hides part of main_north in some photo (tree pixels where the bare model
    shows that wall) but not in all; the hidden wall points are seen clear elsewhere."""
    north = FACADE_ORDER.index("main_north")
    s0, s1 = scene.facades[north].faces
    n_mesh = scene.mesh.n_faces
    covered, hidden, renders = [], [], []
    with scene.gt_scene(gl, with_occluder=True) as with_tree, scene.gt_scene(gl) as bare:
        for cam in scene.cameras:
            a = with_tree.render(cam, outputs=("labels", "depth"))
            b = bare.render(cam, outputs=("labels", "depth"))
            hid = (b.labels > s0) & (b.labels <= s1) & (a.labels > n_mesh)
            covered.append(int(hid.sum()))
            r, c = np.nonzero(hid)
            hidden.append(cam.unproject(np.stack([c, r], 1)[::7].astype(float),
                                        b.depth[r, c][::7]))
            renders.append(a)
    assert max(covered) > 500, covered
    assert sum(n == 0 for n in covered) >= len(covered) // 2
    k = int(np.argmax(covered))
    P = hidden[k]
    assert np.all(scene.facade_of(P, tol=0.02) == north)
    clear = np.zeros(len(P), bool)
    for j, (cam, a) in enumerate(zip(scene.cameras, renders)):
        if j == k:
            continue
        px, z = cam.project(P)
        W, H = cam.intrinsics.size
        ok = (z > 0) & (px[:, 0] >= 0) & (px[:, 0] <= W - 1) & (px[:, 1] >= 0) & (px[:, 1] <= H - 1)
        c = np.rint(px[ok]).astype(int)
        lab = a.labels[c[:, 1], c[:, 0]]
        ok[ok] = (lab > s0) & (lab <= s1) & (np.abs(a.depth[c[:, 1], c[:, 0]] - z[ok]) < 0.05)
        clear |= ok
    assert clear.mean() > 0.5, clear.mean()


def test_eval_views_are_pure_albedo(scene, gl):
    man = scene.manifest
    assert len(scene.eval_cameras) == 2
    names = {c.name for c in scene.cameras}
    for view, cam in zip(man["eval"]["views"], scene.eval_cameras):
        assert cam.name not in names
        img = cv2.imread(str(scene.root / view["image"]))[..., ::-1]
        mask = cv2.imread(str(scene.root / view["mask"]), cv2.IMREAD_GRAYSCALE) > 0
        faces = np.load(scene.root / view["faces"])
        assert faces.dtype == np.uint32 and faces.max() <= scene.mesh.n_faces
        assert np.mean(mask == (faces > 0)) > 0.99
        out = scene.render_gt(gl, cam)
        np.testing.assert_array_equal(out.rgb, img)
        np.testing.assert_array_equal(out.labels, faces)


def test_colmap_model_round_trips_byte_for_byte(scene, tmp_path):
    """The sample's COLMAP text model re-written by gltex is byte-identical, and follows
    COLMAP's format: 1-based ids, qw >= 0, every track element names an existing 2D point."""
    from gltex.io.colmap import write_model

    src = scene.root / "sparse"
    model = read_model(src)
    write_model(model, tmp_path, ext=".txt")
    for name in ("cameras.txt", "images.txt", "points3D.txt"):
        assert (tmp_path / name).read_bytes() == (src / name).read_bytes(), name
    assert min(model.images) >= 1 and min(model.cameras) >= 1
    for im in model.images.values():
        assert im.qvec_to_write()[0] >= 0
    for p in model.points3d.values():
        for image_id, idx in p.track:
            assert model.images[image_id].point3d_ids[idx] == p.point3d_id


def test_control_files_follow_the_documented_schemas(scene):
    from gltex.io.control import read_gcps, read_gps, read_lines

    names = {c.name for c in scene.cameras}
    gcps = read_gcps(scene.path("gcp"))
    lines = read_lines(scene.path("lines"))
    gps = read_gps(scene.path("gps"))
    assert len(gcps) == 8 and len(lines) >= 4 and set(gps.positions) == names
    assert all(n in names for g in gcps for n, _ in g.observations)
    assert all(n in names for ln in lines for n, _ in ln.observations)
