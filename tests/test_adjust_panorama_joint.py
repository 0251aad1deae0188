"""The panoramic block in the joint adjustment (issue 20: gltex.adjustment with
``AdjustProblem.panoramas``): the panorama's residuals and analytic Jacobian in the
adjuster's ResidualModel against central finite differences; a synthetic joint problem
(pinhole photos, GCPs, a self-calibrating panorama from a 2 deg / 0.5 m start) against
its ground truth; the pinhole result without a panorama unchanged; and the sample's
SWIR panorama tied to the RGB photos by SIFT matches (gltex.adjustment.panorama_ties)."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gltex.adjustment.adjuster import AdjustOptions, adjust
from gltex.adjustment.jacobians import analytic_jacobian
from gltex.adjustment.problem import AdjustProblem
from gltex.adjustment.residuals import (
    ParameterLayout,
    ResidualModel,
    Sigmas,
    initial_vector,
)
from gltex.camera import Camera, Intrinsics, Pose
from gltex.panoramic import SELF_CALIBRATION, PanoramicCamera
from gltex.sample.panorama import panorama_intrinsics

ORIGIN = np.array([651000.0, 6861000.0, 40.0])
SIGMA = 0.5
SIGMA_SAMPLE = 0.5     # the panorama ties of the sample (SIFT across sensors), px
MAX_SAMPLE_RMS = 0.5
# the line's parameters the sample's ties determine: they cover one side of the building
# (a near-planar target, 60 deg of the sweep), where k1, k2, the eccentricity and the
# tilt are not separable from the pose (all 8 took over 12 minutes here and put k2 at
# -0.9 +- 1.2)
SAMPLE_CALIBRATE = ("f", "y0")


def _perturbed_pano(cam, deg=2.0, metres=0.5):
    dR = Rotation.from_rotvec(np.deg2rad(deg) * np.array([0.6, -0.64, 0.48])).as_matrix()
    move = np.array([0.6, -0.48, 0.64]) * metres
    it = cam.intrinsics
    intr = it.with_vector([it.f * 1.01, it.y0 + 1.5, it.k1 + 0.01, it.k2, 0.0, 0.0, 0.0, 0.0],
                          SELF_CALIBRATION)
    return PanoramicCamera(intr, Pose.from_center(dR @ cam.pose.R, cam.center + move), "pano")


def synthetic(rng, n_points=600, noise=True, origin=ORIGIN):
    """(problem, true photos, true panorama, true points world): 4 photos and a
    panorama (stage 30 m south, 90 deg sweep) looking at points on a 3-step façade
    (depth spread for the eccentricity), 8 GCPs measured in the photos."""
    intr = Intrinsics(1600, 1200, 1300.0, 1300.0, 801.0, 598.0,
                      np.array([-0.08, 0.02, 0.0, 0.0, 0.0]))
    photos = [Camera(intr, Pose.look_at(origin + [x, -14.0, 2.0], origin + [x * 0.3, 0, 5.0]),
                     f"p{k}.jpg") for k, x in enumerate((-9.0, -3.0, 3.0, 9.0))]
    pano = PanoramicCamera(panorama_intrinsics(1200, 320),
                           Pose.look_at(origin + [0.0, -30.0, 1.7], origin + [0.0, 0.0, 6.0]),
                           "pano")
    X = origin + np.stack([rng.uniform(-14, 14, n_points),
                           rng.choice([0.0, 2.5, 5.0], n_points) + rng.uniform(-0.2, 0.2,
                                                                               n_points),
                           rng.uniform(0.5, 14, n_points)], 1)
    tp, tq, txy = [], [], []
    for i, cam in enumerate(photos):
        px, z = cam.project(X)
        ok = np.flatnonzero((z > 0) & (px[:, 0] > 0) & (px[:, 0] < 1599) & (px[:, 1] > 0)
                            & (px[:, 1] < 1199))
        tp.append(np.full(len(ok), i))
        tq.append(ok)
        txy.append(px[ok] + (rng.normal(0, SIGMA, (len(ok), 2)) if noise else 0))
    tp, tq, txy = np.concatenate(tp), np.concatenate(tq), np.concatenate(txy)
    seen = np.bincount(tq, minlength=n_points) >= 2
    px = pano.project(X)
    W, H = pano.size
    vis = np.flatnonzero(seen & np.isfinite(px).all(1) & (px[:, 0] > 0) & (px[:, 0] < W - 1)
                         & (px[:, 1] > 0) & (px[:, 1] < H - 1))
    pano_xy = px[vis] + (rng.normal(0, SIGMA, (len(vis), 2)) if noise else 0)
    gcp = rng.choice(np.flatnonzero(seen), 8, replace=False)
    g_obs = np.flatnonzero(np.isin(tq, gcp))
    rank = {int(g): k for k, g in enumerate(gcp)}
    keep = ~np.isin(tq, gcp)
    start = [Camera(c.intrinsics, Pose.from_center(
        Rotation.from_rotvec(rng.normal(0, 0.004, 3)).as_matrix() @ c.pose.R,
        c.center + rng.normal(0, 0.05, 3)), c.name) for c in photos]
    X0 = X + rng.normal(0, 0.05, X.shape) - origin
    problem = AdjustProblem(
        origin, start, [intr], np.zeros(len(photos), np.int64), X0, np.arange(n_points),
        tp[keep], tq[keep], txy[keep],
        gcp_ids=[f"G{k}" for k in range(len(gcp))], gcp_xyz=X[gcp] - origin,
        gcp_sigma=np.full(len(gcp), 0.005), gcp_photo=tp[g_obs],
        gcp_index=np.array([rank[int(q)] for q in tq[g_obs]]), gcp_xy=txy[g_obs],
        panoramas=[_perturbed_pano(pano)], pano_index=np.zeros(len(vis), np.int64),
        pano_point=vis, pano_xy=pano_xy, pano_sigma_px=SIGMA)
    return problem, photos, pano, X


def test_panoramic_rows_of_the_joint_jacobian_match_finite_differences():
    rng = np.random.default_rng(3)
    problem, _, _, _ = synthetic(rng, n_points=80, origin=np.zeros(3))  # small coordinates
    layout = ParameterLayout(problem)
    model = ResidualModel(problem, layout, Sigmas(SIGMA, SIGMA))
    x = initial_vector(problem, layout)
    x[layout.pano0:layout.pano0 + 3] = [0.01, -0.02, 0.015]  # w != 0
    J = analytic_jacobian(model, x).toarray()
    rows = model.block_rows["pano"]
    cols = np.r_[layout.pano0:layout.size, layout.point0:layout.point0 + 3 * 10]
    for k in cols:
        h = 1e-6 * max(1.0, abs(x[k]))
        e = np.zeros_like(x)
        e[k] = h
        fd = (model(x + e) - model(x - e))[rows] / (2 * h)
        assert np.abs(fd - J[rows, k]).max() <= 1e-5 * max(np.abs(fd).max(), 1e-3), k
    sp = model.sparsity().toarray()[rows]
    assert np.all(sp[np.abs(J[rows]) > 0] > 0)  # the pattern covers the analytic entries


def _rms_against(cam, true, X):
    ref = true.project(X)
    ok = np.isfinite(ref).all(1)
    return float(np.sqrt(np.mean(np.sum((cam.project(X[ok]) - ref[ok]) ** 2, 1))))


def test_joint_adjustment_recovers_the_panorama_within_3_sigma():
    """Tie points seen by the photos and the panorama (0.5 px noise), 8 GCPs: the
    panorama from 2 deg / 0.5 m and a perturbed line (f 1 %, y0 1.5 px, k1, no
    eccentricity or tilt) reaches <= 0.5 px against its true pose over the points it
    sees, every pose component within 3 a-posteriori sigma."""
    rng = np.random.default_rng(5)
    problem, _, pano, X = synthetic(rng)
    res = adjust(problem, AdjustOptions(tie_sigma_px=SIGMA, gcp_sigma_px=SIGMA))
    got = res.panoramas[0]
    seen = X[problem.pano_point]
    rms = _rms_against(got, pano, seen)
    start = _rms_against(problem.panoramas[0], pano, seen)
    print(f"panorama RMS {rms:.3f} px against the truth (start {start:.1f} px), "
          f"rms {res.rms}, sigma0 {res.sigma0:.3f}")
    assert start > 20.0
    assert rms <= 0.5
    assert abs(res.sigma0 - 1) < 0.1
    w = Rotation.from_matrix(got.pose.R @ pano.pose.R.T).as_rotvec()  # stage axes
    err = np.concatenate([-w, got.center - pano.center])
    z = np.abs(err) / res.panorama_std[0][:6]
    print("pose error / sigma:", np.round(z, 2))
    assert np.all(z < 3.0)
    assert res.panorama_names[:6] == ("w_x", "w_y", "w_z", "C_x", "C_y", "C_z")


def test_pinhole_result_unchanged_without_a_panorama():
    """The same photos, points and GCPs adjusted without the panorama's block give the
    photos exactly what a problem that never had one gives (no extra rows or columns)."""
    rng = np.random.default_rng(5)
    problem, _, _, _ = synthetic(rng, n_points=300)
    from dataclasses import replace

    plain = replace(problem, panoramas=[], pano_index=np.zeros(0, np.int64),
                    pano_point=np.zeros(0, np.int64), pano_xy=np.zeros((0, 2)))
    bare = AdjustProblem(problem.origin, problem.photos, problem.intrinsics,
                         problem.camera_of_photo, problem.points, problem.point_ids,
                         problem.tie_photo, problem.tie_point, problem.tie_xy,
                         problem.gcp_ids, problem.gcp_xyz, problem.gcp_sigma,
                         problem.gcp_photo, problem.gcp_index, problem.gcp_xy)
    layout = ParameterLayout(bare)
    assert layout.size == 6 * 4 + 3 * len(bare.points) + 3 * len(bare.gcp_xyz)
    opt = AdjustOptions(tie_sigma_px=SIGMA, gcp_sigma_px=SIGMA)
    a, b = adjust(plain, opt), adjust(bare, opt)
    for ca, cb in zip(a.cameras, b.cameras):
        np.testing.assert_array_equal(ca.pose.R, cb.pose.R)
        np.testing.assert_array_equal(ca.pose.t, cb.pose.t)
    assert a.panoramas == [] and "pano" not in a.rms


@pytest.mark.skipif(importlib.util.find_spec("embreex") is None,
                    reason="the panorama is ray-cast with embree (embreex)")
def test_sample_panorama_jointly_adjusted_with_the_photos(tmp_path, gl):
    """The sample's SWIR panorama (2000 x 320) from its 2 deg / 0.5 m perturbed camera,
    registered (register-image, band 1, against the RGB ground-truth render) only to
    guide the matching; its SIFT ties with the RGB photos (``match_panorama``: photos
    warped into the panorama) adjusted jointly with the photos' perturbed poses, their
    tie points and 8 GCPs, the line's f and y0 self-calibrated, from the perturbed camera,
    against the true pose over every pixel the panorama sees."""
    import cv2

    import gltex
    from gltex.adjustment.panorama_ties import add_panorama, match_panorama
    from gltex.adjustment.problem import build_problem
    from gltex.io.colmap import read_model
    from gltex.io.control import read_gcps
    from gltex.panoramic import read_camera_json
    from gltex.registration.image import band_image
    from gltex.registration.options import ImageRegistrationOptions
    from gltex.render.panoramic import PanoramicTexturedRenderer
    from gltex.sample import generate_sample
    from gltex.sample.panorama import write_panorama

    root = tmp_path / "sample"
    smp = generate_sample(root, small=True, n_photos=14, width=1600, height=1200,
                          n_points=3000, gl=gl)
    write_panorama(root)
    true = read_camera_json(root / "panorama" / "camera.json")
    rough = read_camera_json(root / "panorama" / "camera_perturbed.json")
    bands = np.load(root / "panorama" / "panorama.npy")
    rgba = [np.concatenate([t, np.full(t.shape[:2] + (1,), 255, np.uint8)], 2)
            for t in smp.textures]
    with PanoramicTexturedRenderer(gl, smp.mesh.vertices, smp.mesh.faces, smp.face_uv, rgba,
                                   origin=smp.origin, face_texture=smp.face_facade) as rr:
        reg = gltex.register_image(rr, bands, rough, band=1,
                                   options=ImageRegistrationOptions(supersample=1))
    problem = build_problem(read_model(root / "sparse_perturbed"), read_gcps(root / "gcp.json"))

    def load(i):
        return cv2.imread(str(root / "images" / problem.photos[i].name))[..., ::-1]

    ties = match_panorama(gl, smp.mesh, problem.photos, load, rough, band_image(bands, 1),
                          guide=reg.pose)
    joint = add_panorama(problem, rough, ties, sigma_px=SIGMA_SAMPLE, calibrate=SAMPLE_CALIBRATE)
    opt = AdjustOptions(tie_sigma_px=0.5, gcp_sigma_px=0.5)
    res = adjust(joint, opt)
    got = res.panoramas[0]
    labels = np.load(root / "panorama" / "labels.npy")
    depth = np.load(root / "panorama" / "depth.npy")
    r, c = np.nonzero(labels)
    pick = np.arange(0, len(r), 37)
    X = true.unproject(np.stack([c[pick], r[pick]], 1).astype(np.float64),
                       depth[r[pick], c[pick]])
    rms, start = _rms_against(got, true, X), _rms_against(rough, true, X)
    w = Rotation.from_matrix(got.pose.R @ true.pose.R.T).as_rotvec()
    z = np.abs(np.concatenate([-w, got.center - true.center])) / res.panorama_std[0][:6]
    print(f"ties {len(ties)} ({ties.report['per_photo']}), RMS {rms:.3f} px against the true "
          f"pose (start {start:.1f}), rms {res.rms}, sigma0 {res.sigma0:.3f}, "
          f"error / sigma {np.round(z, 2)}")
    assert start > 10.0
    assert len(ties) > 300
    assert rms <= MAX_SAMPLE_RMS
    assert np.all(z < 3.0)
    # the photos: nearly the accuracy they have without the panorama (its ties, SIFT
    # across sensors, pull the photos that share them a little: measured at most
    # +8.5 mm, IMG_0009's centre 3.2 -> 11.7 mm from the truth)
    plain = adjust(problem, opt)
    model = read_model(root / "sparse")
    truth = {im.name: model.camera_of(im.image_id) for im in model.images.values()}
    worse = [np.linalg.norm(a.center - truth[a.name].center)
             - np.linalg.norm(b.center - truth[b.name].center)
             for a, b in zip(res.cameras, plain.cameras)]
    print("photo centre error, joint - photos only (mm):", np.round(np.array(worse) * 1e3, 1))
    assert max(worse) <= 0.010
