"""Off-model occluders detected per photo (gltex.zbuffer.occluders, issue 16).

The reference is the sample generator's own geometry: it renders the tree and the car
(not in the mesh) into the photos, so a photo's ground-truth occluder pixels are those
where the render with them shows an occluder and the mesh-only render shows a modelled
surface (``gltex.sample.evaluation.training_visibility``; which occluder, from the
occluder's face labels). The detected hard mask must match the tree's pixels with
precision and recall >= 0.9 over all photos (a detection on the car counts as right);
photos no occluder touches must get (almost) nothing. The car is measured apart: its body
is one flat paint standing 1 m before the wall, so the neighbours mostly see it over the
same wall points and photo-consistency finds its parallax edges and its window band;
growing them over the contested pixels of their colour finds about half of it (recall
0.53 on this sample, 0.24 without the growing), and placing the detections in 3-D and
marking them in every photo (``DetectionSettings.points3d``, off by default,
``gltex.zbuffer.occluder_points``) 0.74 (precision 0.94, tree recall 0.985; 0.961 /
0.920 without).
"""

from __future__ import annotations

import numpy as np
import pytest

from gltex.gl import get_context
from gltex.sample import generate_sample
from gltex.sample.evaluation import training_visibility
from gltex.zbuffer import LabelDepthRenderer
from gltex.zbuffer.occluders import (
    DetectionSettings,
    OcclusionMask,
    detect_occluders,
    occlusion_score,
    reduction_factor,
)


@pytest.fixture(scope="module")
def hard_sample(tmp_path_factory):
    root = tmp_path_factory.mktemp("hard")
    gl = get_context()
    smp = generate_sample(root, small=True, n_photos=20, width=480, height=360, n_eval=1,
                          n_points=200, occluders="hard", gl=gl)
    return gl, smp


POINTS3D = DetectionSettings(points3d=True)


def _detect(gl, smp, settings=DetectionSettings()):
    photos = [smp.photo(i) for i in range(len(smp.cameras))]
    with LabelDepthRenderer(gl, smp.mesh.vertices, smp.mesh.faces, smp.origin) as rend:
        def buffers(camera):
            b = rend.render(camera)
            return b.labels, b.depth
        return detect_occluders(gl, smp.cameras, smp.mesh.face_normals,
                                smp.mesh.triangles.mean(axis=1), smp.mesh.face_normals,
                                lambda i: photos[i], buffers, origin=smp.origin,
                                settings=settings)


def _car_pixels(gl, smp):
    """Per photo, the pixels where the render with the occluders shows the car (the
    occluder's faces after the tree's: face textures 2.. are the car's)."""
    n = smp.mesh.n_faces
    first_car = n + int((smp.occluder.face_texture < 2).sum())  # labels are face + 1
    assert (smp.occluder.face_texture >= 2).any()  # the hard sample has its car
    with smp.gt_scene(gl, with_occluder=True) as scene:
        return [scene.render(c, outputs=("labels",)).labels.astype(np.int64) > first_car
                for c in smp.cameras]


# (settings, precision, tree recall, car recall) as measured: 0.961 / 0.920 / 0.534 by
# default, 0.942 / 0.985 / 0.737 with the detections placed in 3-D
DETECTION_CASES = [(DetectionSettings(), 0.9, 0.9, 0.5), (POINTS3D, 0.92, 0.95, 0.7)]


@pytest.mark.parametrize("settings,min_precision,min_recall,min_car", DETECTION_CASES,
                         ids=["default", "points3d"])
def test_detected_mask_matches_the_tree(hard_sample, settings, min_precision, min_recall,
                                        min_car):
    gl, smp = hard_sample
    masks = _detect(gl, smp, settings)
    truth = training_visibility(gl, smp)
    cars = _car_pixels(gl, smp)
    tp = fp = fn = car = car_found = 0
    clean_photos_hit = []
    for i, m in enumerate(masks):
        assert m.small.dtype == np.float32 and m.small.min() >= 0 and m.small.max() <= 1
        surface = truth.mesh_labels[i] > 0
        occluded = truth.tree[i] & surface
        gt = occluded & ~cars[i]          # the tree's pixels
        det = ~m.keep_mask(grow=0) & surface
        tp += int((det & gt).sum())
        fp += int((det & ~occluded).sum())
        fn += int((gt & ~det).sum())
        car += int((occluded & cars[i]).sum())
        car_found += int((det & occluded & cars[i]).sum())
        if not occluded.any():
            clean_photos_hit.append(det.mean())
    # precision over every detected pixel (on the tree or on the car is right), recall
    # over the tree's pixels
    precision, recall = (tp + car_found) / max(tp + car_found + fp, 1), tp / max(tp + fn, 1)
    assert tp > 20000  # the tree is there to be found
    assert precision >= min_precision, (precision, recall)
    assert recall >= min_recall, (precision, recall)
    assert max(clean_photos_hit) < 0.002  # photos without occluders keep (nearly) everything
    assert car > 20000 and car_found / car >= min_car, (car, car_found)  # the module doc


def test_detections_placed_on_the_occluders(hard_sample, monkeypatch):
    """The 3-D points the detection places its detected pixels at
    (``gltex.zbuffer.occluder_points``) lie on the sample's ground-truth tree and car (the
    generator's occluder geometry, distances to 300,000 points trimesh samples on its
    surface, about 2 cm apart, by a scipy k-d tree), not on the
    wall behind them: the marks every photo takes from them are where an occluder
    stands."""
    import trimesh
    from scipy.spatial import cKDTree

    import gltex.zbuffer.occluders as occ_mod

    gl, smp = hard_sample
    placed = []

    def recording(*args, **kwargs):
        pts, cols = occluder_points(*args, **kwargs)
        placed.append(pts)
        return pts, cols

    from gltex.zbuffer.occluder_points import occluder_points

    monkeypatch.setattr(occ_mod, "occluder_points", recording)
    _detect(gl, smp, POINTS3D)
    pts = np.concatenate(placed) - smp.origin
    occ = smp.occluder
    tm = trimesh.Trimesh(occ.vertices_rel, occ.faces, process=False)
    surface, _ = trimesh.sample.sample_surface(tm, 300000, seed=0)
    dist, _ = cKDTree(surface).query(pts)
    # measured: 5,573 points, median 0.10 m, 95 % within 0.5 m (the wall is 1 m behind the
    # car, 2.7 m behind the tree)
    assert len(pts) > 4000, len(pts)
    assert np.median(dist) < 0.13 and (dist < 0.5).mean() > 0.92, (
        np.median(dist), (dist < 0.5).mean())


def test_score_follows_the_consensus():
    """occlusion_score on hand-made warps: a target pixel that disagrees with two agreeing
    neighbours is occluded, one that agrees with them is not, one with no agreeing pair is
    unknown (kept); a global exposure difference does not count."""
    h, w = 24, 24
    wall = np.full((h, w, 3), 0.5, np.float32)
    target = wall.copy()
    target[8:16, 8:16] = (0.1, 0.6, 0.1)            # a green occluder in the target
    warped = []
    for gain in (1.3, 0.8, 1.1):                     # neighbours with other exposures
        wp = np.ones((h, w, 4), np.float32)
        wp[..., :3] = wall * gain
        warped.append(wp)
    warped[2][2:6, 2:6, :3] = (0.9, 0.1, 0.1)        # one neighbour sees something else
    s = occlusion_score(target, warped, 0.3)
    assert s[10:14, 10:14].min() > 0.99
    assert s[:, 18:].max() < 0.01 and s[2:6, 2:6].max() < 0.01
    none_agree = [warped[0].copy(), warped[1].copy()]
    none_agree[1][4:20, 4:20, :3] = (0.1, 0.1, 0.9)  # sees something else there
    s = occlusion_score(target, none_agree, 0.3)
    assert s[6:18, 6:18].max() == 0.0 and s.max() == 0.0


def test_mask_upsampling_and_factor():
    assert reduction_factor(1600, 1200, 400) == 4
    assert reduction_factor(480, 360, 400) == 2
    small = np.zeros((3, 4), np.float32)
    small[1, 2] = 1.0
    m = OcclusionMask(small, 2, (8, 6))
    full = m.full()
    assert full.shape == (6, 8)
    # bilinear between reduced pixel centres: full pixel (r, c) sits at ((c + 0.5) / 2 -
    # 0.5, (r + 0.5) / 2 - 0.5); the 2 x 2 block of reduced pixel (1, 2) is at 0.75 x 0.75
    assert np.allclose(full[2:4, 4:6], 0.5625) and full[0, 0] == 0.0
    keep = m.keep_mask(grow=0)
    assert not keep[2:4, 4:6].any() and keep.sum() == 48 - 4
    assert np.allclose(m.weight(), 1.0 - full)


def test_ortho_command_detects_occluders_on_request(hard_sample, tmp_path, capsys):
    """gltex ortho --occluders on runs the detection (its time is in orthophoto.json) and
    changes the orthophoto of the wall the tree stands before; --occluders on without a
    mesh is refused (exit 2, one line)."""
    import json

    from gltex.cli import main

    _, smp = hard_sample
    root = smp.root
    common = ["ortho", "--mesh", str(root / "mesh.ply"), "--colmap", str(root / "sparse"),
              "--images", str(root / "images"), "--gsd", "0.1"]
    assert main(common + ["--out", str(tmp_path / "off")]) == 0
    assert main(common + ["--out", str(tmp_path / "on"), "--occluders", "on"]) == 0
    on = json.loads((tmp_path / "on" / "orthophoto.json").read_text())
    off = json.loads((tmp_path / "off" / "orthophoto.json").read_text())
    assert on["timings_s"]["occluders_s"] > 0 and "occluders_s" not in off["timings_s"]
    from PIL import Image

    a = np.asarray(Image.open(tmp_path / "on" / "orthophoto.png"))
    b = np.asarray(Image.open(tmp_path / "off" / "orthophoto.png"))
    assert a.shape == b.shape and (a != b).any()
    capsys.readouterr()
    np.savetxt(tmp_path / "pts.xyz", smp.mesh.vertices)
    rc = main(["ortho", "--points", str(tmp_path / "pts.xyz"), "--colmap",
               str(root / "sparse"), "--images", str(root / "images"),
               "--out", str(tmp_path / "pts"), "--occluders", "on"])
    err = capsys.readouterr().err
    assert rc == 2 and "--occluders on needs --mesh" in err and "Traceback" not in err


def test_texture_command_places_detections_in_3d_on_request(hard_sample, tmp_path,
                                                             monkeypatch):
    """gltex texture --occluders 3d runs the detection with its 3-D step
    (DetectionSettings.points3d, through TextureOptions.occluder_points3d) and says so in
    model.json; --occluders on keeps it off."""
    import json

    import gltex.texturing.resident as resident
    from gltex.cli import main

    _, smp = hard_sample
    root = smp.root
    seen = []
    real = resident.detect_occluders

    def recording(*args, **kwargs):
        seen.append(kwargs["settings"])
        return real(*args, **kwargs)

    monkeypatch.setattr(resident, "detect_occluders", recording)
    common = ["texture", "--mesh", str(root / "mesh.ply"), "--colmap", str(root / "sparse"),
              "--images", str(root / "images"), "--gsd", "0.05"]
    assert main(common + ["--out", str(tmp_path / "3d"), "--occluders", "3d"]) == 0
    report = json.loads((tmp_path / "3d" / "model.json").read_text())
    assert [s.points3d for s in seen] == [True]
    assert report["options"]["occluder_points3d"] is True
    assert report["occluders"]["detected"] and report["occluders"]["points3d"] is True
    assert main(common + ["--out", str(tmp_path / "on"), "--occluders", "on"]) == 0
    assert [s.points3d for s in seen] == [True, False]
    # the 3-D step marks more of the occluders (measured: 11 photos with detections,
    # 0.773 of a photo left out in all, against 9 and 0.679)
    left_3d = report["occluders"]["ignored_fraction"]
    left_2d = json.loads((tmp_path / "on" / "model.json").read_text()
                         )["occluders"]["ignored_fraction"]
    assert len(left_3d) >= len(left_2d) and sum(left_3d.values()) > 1.1 * sum(left_2d.values())
