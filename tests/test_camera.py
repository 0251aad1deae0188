"""Camera conventions pinned against outside references (OpenCV, scipy, worked examples)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gltex.camera import (Camera, Intrinsics, Pose, distort_normalized, distortion_jacobians,
                          gl_matrix_bytes, gl_projection, opk_from_pose, opk_rotation,
                          pose_from_opk, undistort_normalized)
from gltex.errors import InputError

RNG = np.random.default_rng(7)

LENSES = {
    "pinhole": np.zeros(5),
    "brown5": np.array([-0.12, 0.05, 0.0012, -0.0008, -0.01]),
    "rational8": np.array([-0.3, 0.08, 0.001, 0.0005, 0.02, 0.1, 0.02, 0.004]),
}


def _camera(dist, width=1600, height=1200):
    intr = Intrinsics(width, height, 1400.0, 1410.0, 803.2, 597.9, dist)
    R = Rotation.from_rotvec([0.1, -0.3, 0.05]).as_matrix()
    return Camera(intr, Pose(R, [0.4, -0.2, 3.0]), "test")


def _points_in_view(cam, n=500):
    """World points whose projections fall inside the image, 2-30 m in front."""
    w, h = cam.intrinsics.size
    px = np.stack([RNG.uniform(0, w - 1, n), RNG.uniform(0, h - 1, n)], 1)
    depth = RNG.uniform(2, 30, n)
    return cam.unproject(px, depth), px, depth


@pytest.mark.parametrize("lens", LENSES)
def test_project_matches_cv2(lens):
    cam = _camera(LENSES[lens])
    X = RNG.normal(0, 2, (400, 3)) + cam.center + 10 * cam.pose.R[2]
    rvec, _ = cv2.Rodrigues(cam.pose.R)
    ref, _ = cv2.projectPoints(X, rvec, cam.pose.t, cam.intrinsics.K,
                               cam.intrinsics.opencv_dist)
    px, depth = cam.project(X)
    assert np.all(depth > 0)
    np.testing.assert_allclose(px, ref[:, 0, :], atol=1e-6, rtol=0)


@pytest.mark.parametrize("lens", LENSES)
def test_unproject_is_inverse_of_project(lens):
    cam = _camera(LENSES[lens])
    X, px, depth = _points_in_view(cam)
    px2, depth2 = cam.project(X)
    np.testing.assert_allclose(px2, px, atol=1e-4, rtol=0)
    np.testing.assert_allclose(depth2, depth, rtol=1e-12)
    # the ray through project(X) passes through X
    origin, dirs = cam.rays(px2)
    v = X - origin
    off_ray = np.linalg.norm(v - (v * dirs).sum(1)[:, None] * dirs, axis=1)
    assert off_ray.max() < 1e-4 * depth.min() / cam.intrinsics.fx * 10  # << 1e-4 px


@pytest.mark.parametrize("lens", ["brown5", "rational8"])
def test_undistort_matches_cv2(lens):
    cam = _camera(LENSES[lens])
    w, h = cam.intrinsics.size
    px = np.stack([RNG.uniform(0, w - 1, 300), RNG.uniform(0, h - 1, 300)], 1)
    ours = cam.intrinsics.undistort_pixels(px)
    K = cam.intrinsics.K
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-12)
    ref = cv2.undistortPoints(px[:, None, :], K, cam.intrinsics.opencv_dist, None, None, K,
                              crit)
    np.testing.assert_allclose(ours, ref[:, 0, :], atol=1e-3)
    # and ours re-distorts to the input to 1e-4 px (cv2's iteration is the looser one)
    np.testing.assert_allclose(cam.intrinsics.distort_pixels(ours), px, atol=1e-4, rtol=0)


def test_per_point_coefficients_match_cv2_per_camera():
    """distort_normalized with (n, 8) coefficients (the adjustment's many cameras) gives,
    for every point, what cv2.projectPoints gives with that point's own camera; float32
    points stay float32 within float32 rounding; undistort_normalized inverts it."""
    lenses = [np.pad(LENSES[k], (0, 8 - len(LENSES[k]))) for k in LENSES]
    cam_of = RNG.integers(0, len(lenses), 600)
    D = np.array(lenses)[cam_of]
    xy = RNG.uniform(-0.5, 0.5, (600, 2))
    ours = distort_normalized(xy, D)
    ref = np.empty_like(ours)
    for k, d in enumerate(lenses):
        sel = cam_of == k
        X = np.c_[xy[sel], np.ones(sel.sum())]
        p, _ = cv2.projectPoints(X, np.zeros(3), np.zeros(3), np.eye(3), d)
        ref[sel] = p[:, 0]
    np.testing.assert_allclose(ours, ref, atol=1e-12, rtol=0)
    one = distort_normalized(xy[cam_of == 2], lenses[2])   # one camera's (8,) broadcasts
    np.testing.assert_array_equal(one, ours[cam_of == 2])
    f32 = distort_normalized(xy.astype(np.float32), D)
    assert f32.dtype == np.float32
    np.testing.assert_allclose(f32, ref, atol=2e-6, rtol=0)
    back = undistort_normalized(ours, D)
    np.testing.assert_allclose(back, xy, atol=1e-12, rtol=0)


def test_distortion_jacobians_match_finite_differences():
    d = LENSES["rational8"]
    xy = RNG.uniform(-0.5, 0.5, (50, 2))
    D = np.tile(d, (50, 1))
    xd, J, Jk = distortion_jacobians(xy, D, coefficients=True)
    np.testing.assert_array_equal(xd, distort_normalized(xy, D))
    h = 1e-7
    for a in range(2):
        e = np.zeros(2)
        e[a] = h
        fd = (distort_normalized(xy + e, D) - distort_normalized(xy - e, D)) / (2 * h)
        np.testing.assert_allclose(J[:, :, a], fd, atol=1e-7)
    for c in range(4):
        e = np.zeros(8)
        e[c] = h
        fd = (distort_normalized(xy, D + e) - distort_normalized(xy, D - e)) / (2 * h)
        np.testing.assert_allclose(Jk[:, :, c], fd, atol=1e-7)


def test_center_and_quaternion_against_scipy():
    q_xyzw = Rotation.from_euler("zyx", [30, -20, 10], degrees=True).as_quat()
    qvec = [q_xyzw[3], *q_xyzw[:3]]
    pose = Pose.from_quaternion(qvec, [1.0, 2.0, 3.0])
    np.testing.assert_allclose(pose.R, Rotation.from_quat(q_xyzw).as_matrix(), atol=1e-15)
    np.testing.assert_allclose(pose.center, -pose.R.T @ [1, 2, 3], atol=1e-15)
    np.testing.assert_allclose(pose.quaternion, np.sign(qvec[0]) * np.array(qvec), atol=1e-15)
    np.testing.assert_allclose(pose.transform(pose.center[None]), 0, atol=1e-12)


def test_quaternion_from_rotation_against_scipy():
    """Markley's formula after scipy's orthogonalisation rule gives scipy's Rotation's
    quaternions bit for bit (sign convention qw >= 0): random rotations, the ones near
    180 degrees about each axis (where 1 + trace vanishes), and matrices off orthonormal
    by 1e-13 to 1e-6 (rounding of composed transforms), on both sides of scipy's 1e-12
    tolerance."""
    from gltex.camera import quaternion_from_rotation

    rng = np.random.default_rng(4)
    mats = list(Rotation.random(300, random_state=5).as_matrix())
    for axis in np.eye(3):
        for angle in (np.pi, np.pi - 1e-9, np.pi - 1e-3):
            mats.append(Rotation.from_rotvec(axis * angle).as_matrix())
    mats += [np.eye(3), Rotation.from_rotvec(rng.normal(size=3) * 1e-9).as_matrix()]
    mats += [R + eps * rng.normal(size=(3, 3)) for R in mats[:40]
             for eps in (1e-13, 1e-12, 1e-9, 1e-6)]
    for R in mats:
        x, y, z, w = Rotation.from_matrix(R).as_quat()
        ref = np.array([w, x, y, z]) * (1.0 if w >= 0 else -1.0)
        q = quaternion_from_rotation(R)
        if abs(ref[0]) < 1e-12:  # qw = 0: q and -q are the same rotation
            ref = ref * np.sign(ref @ q)
        np.testing.assert_array_equal(q, ref)
        assert q[0] >= 0


def test_look_at_frame():
    pose = Pose.look_at([10, 0, 1.5], [0, 0, 1.5])
    # looking along -X with Z up: camera x (right) is world +Y, camera y (down) is -Z
    np.testing.assert_allclose(pose.R, [[0, 1, 0], [0, 0, -1], [-1, 0, 0]], atol=1e-12)


# --- omega phi kappa ---------------------------------------------------------------------

def test_opk_nadir_worked_example():
    """omega=phi=kappa=0: a vertical photo looking down, image x east, image y north."""
    X0 = np.array([100.0, 200.0, 50.0])
    pose = pose_from_opk(0.0, 0.0, 0.0, X0)
    cam = Camera(Intrinsics(1000, 1000, 1000.0, 1000.0, 500.0, 500.0), pose)
    px, depth = cam.project(np.array([[101.0, 200.0, 0.0], [100.0, 201.0, 0.0]]))
    # 1 m east at 50 m below: 20 px right of the principal point; 1 m north: 20 px up.
    np.testing.assert_allclose(px, [[520.0, 500.0], [500.0, 480.0]], atol=1e-9)
    np.testing.assert_allclose(depth, [50.0, 50.0])


def test_opk_terrestrial_worked_example():
    """omega=90 deg: the horizontal photo looking north (+Y) with image up = world up."""
    pose = pose_from_opk(np.pi / 2, 0.0, 0.0, [0.0, 0.0, 1.5])
    cam = Camera(Intrinsics(1000, 1000, 1000.0, 1000.0, 500.0, 500.0), pose)
    px, depth = cam.project(np.array([[0.0, 10.0, 1.5], [1.0, 10.0, 2.5]]))
    # straight ahead at 10 m -> principal point; 1 m right and 1 m up -> +100 px x, -100 px y
    np.testing.assert_allclose(px, [[500.0, 500.0], [600.0, 400.0]], atol=1e-9)
    np.testing.assert_allclose(depth, [10.0, 10.0], atol=1e-12)


def test_opk_kappa_worked_example():
    """kappa=+90 deg on a nadir photo turns image x from east to north."""
    M = opk_rotation(0.0, 0.0, np.pi / 2)
    np.testing.assert_allclose(M @ [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(M @ [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], atol=1e-15)


def test_opk_general_against_sequential_axis_rotations():
    """M = Rz(kappa) Ry(phi) Rx(omega) of axes = transpose of scipy's intrinsic XYZ."""
    omega, phi, kappa = np.radians([2.0, 5.0, 15.0])
    ref = Rotation.from_euler("XYZ", [omega, phi, kappa]).as_matrix().T
    np.testing.assert_allclose(opk_rotation(omega, phi, kappa), ref, atol=1e-15)
    # numbers of this example, computed by hand from the closed-form elements
    M = opk_rotation(omega, phi, kappa)
    assert M[2, 0] == pytest.approx(np.sin(phi))  # m31 = sin(phi) = 0.0871557
    assert M[0, 0] == pytest.approx(0.962250, abs=1e-6)  # cos5 cos15
    assert M[2, 1] == pytest.approx(-0.034766, abs=1e-6)  # -sin2 cos5


def test_opk_round_trip():
    pose = Pose(Rotation.from_rotvec([0.3, -1.0, 0.4]).as_matrix(), [3.0, -1.0, 7.0])
    omega, phi, kappa, X0 = opk_from_pose(pose)
    back = pose_from_opk(omega, phi, kappa, X0)
    np.testing.assert_allclose(back.R, pose.R, atol=1e-12)
    np.testing.assert_allclose(back.t, pose.t, atol=1e-12)


# --- validation ---------------------------------------------------------------------------

def test_bad_intrinsics_and_poses_raise():
    with pytest.raises(InputError, match="NaN"):
        Intrinsics(10, 10, np.nan, 10, 5, 5)
    with pytest.raises(InputError, match="positive"):
        Intrinsics(0, 10, 10, 10, 5, 5)
    with pytest.raises(InputError, match="NaN"):
        Pose(np.eye(3), [0, np.nan, 0])
    with pytest.raises(InputError, match="rotation"):
        Pose(np.diag([1.0, 1.0, -1.0]), [0, 0, 0])


# --- OpenGL projection --------------------------------------------------------------------

def test_gl_projection_rasterises_at_cv2_position(gl):
    """Rasterise triangles and locate each vertex from the interpolated barycentrics.

    noperspective barycentrics are affine in window coordinates; fitting that affine map
    on the pixel centres and solving for b = (1,0,0) gives where GL put the vertex. With
    the pixel-centre convention (centre of pixel (0,0) at window (0.5, 0.5)) it must
    equal cv2.projectPoints to < 0.05 px. It must have located the vertices of at least
    4 of its 5 triangles (measured: 4; a blank framebuffer measures nothing, must not pass).
    """
    import moderngl

    W, H = 160, 120
    intr = Intrinsics(W, H, 150.0, 148.0, 79.3, 61.7)
    near, far = 0.1, 100.0
    prog = gl.program("barycentric.vert", "barycentric.frag")
    prog["projection"].write(gl_matrix_bytes(gl_projection(intr, near, far)))
    ctx = gl.ctx
    colour = ctx.texture((W, H), 4, dtype="f4")
    fbo = ctx.framebuffer(color_attachments=[colour])
    rvec = np.zeros(3)
    rng = np.random.default_rng(7)  # its own: the same triangles whatever ran before
    worst = 0.0
    located = 0  # vertices compared with cv2.projectPoints
    for trial in range(5):
        cam_pts = np.column_stack([rng.uniform(-2, 2, 3), rng.uniform(-1.5, 1.5, 3),
                                   rng.uniform(3, 8, 3)])
        data = np.hstack([cam_pts, np.eye(3)]).astype("f4")
        vbo = ctx.buffer(data.tobytes())
        vao = ctx.vertex_array(prog, [(vbo, "3f 3f", "in_cam", "in_bary")])
        fbo.use()
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        ctx.disable(moderngl.CULL_FACE)
        vao.render(moderngl.TRIANGLES)
        img = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(H, W, 4)
        rows, cols = np.nonzero(img[..., 3] > 0.5)
        if rows.size < 20:
            vao.release(); vbo.release()
            continue
        bary = img[rows, cols, :3].astype(np.float64)
        # window coordinates of the sampled pixel centres; row r is image row r
        A = np.column_stack([cols + 0.5, rows + 0.5, np.ones(rows.size)])
        coef, *_ = np.linalg.lstsq(A, bary, rcond=None)  # bary = A @ coef
        ref, _ = cv2.projectPoints(cam_pts, rvec, np.zeros(3), intr.K, None)
        for k in range(3):
            target = np.eye(3)[k]
            # solve coef.T @ [wx, wy, 1] = target for (wx, wy) in least squares
            lhs = coef[:2].T
            win, *_ = np.linalg.lstsq(lhs, target - coef[2], rcond=None)
            px = win - 0.5  # window -> OpenCV pixel coordinates
            worst = max(worst, np.abs(px - ref[k, 0]).max())
            located += 1
        vao.release(); vbo.release()
    gl.release_framebuffer(fbo)  # not fbo.release(): it is the bound one (see there)
    colour.release()
    assert located >= 12, f"only {located} of 15 vertices located (too few pixels drawn)"
    assert worst < 0.05, f"GL vertex lands {worst:.4f} px from cv2.projectPoints"


def test_gl_matrix_bytes_is_column_major():
    M = np.arange(16, dtype=float).reshape(4, 4)
    flat = np.frombuffer(gl_matrix_bytes(M), "f4")
    np.testing.assert_array_equal(flat[:4], M[:, 0])
