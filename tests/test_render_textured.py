"""render_textured / TexturedScene against analytic references and cv2.projectPoints."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from gltex.camera import Camera, Intrinsics, Pose
from gltex.errors import InputError
from gltex.render import TexturedScene, render_textured

ORIGIN = np.array([651000.0, 6861000.0, 40.0])
Z = 10.0
# A camera at the origin looking along world +Z (camera frame == world frame, shifted).
POSE = Pose(np.eye(3), -ORIGIN)
QUAD_FACES = np.array([[0, 1, 2], [0, 2, 3]])
QUAD_UV = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])[QUAD_FACES]


def quad(x0, x1, y0, y1, z=Z):
    """Vertices relative to ORIGIN: corner 0 = image top-left (camera y points down)."""
    return np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]], float)


def pixel_aligned_quad(intr, c0, c1, r0, r1):
    """Quad whose image covers exactly pixel columns c0..c1-1 and rows r0..r1-1."""
    x = lambda u: (u - intr.cx) / intr.fx * Z
    y = lambda v: (v - intr.cy) / intr.fy * Z
    return quad(x(c0 - 0.5), x(c1 - 0.5), y(r0 - 0.5), y(r1 - 0.5))


def test_texel_per_pixel_reproduces_texture(gl):
    intr = Intrinsics(64, 48, 50.0, 50.0, 31.5, 23.5)
    tex = np.random.default_rng(1).integers(0, 256, (32, 48, 3), dtype=np.uint8)
    rgb, mask = render_textured(gl, Camera(intr, POSE), pixel_aligned_quad(intr, 8, 56, 8, 40),
                                QUAD_FACES, QUAD_UV, [tex], origin=ORIGIN)
    assert rgb.shape == (48, 64, 3) and rgb.dtype == np.uint8
    expected_mask = np.zeros((48, 64), bool)
    expected_mask[8:40, 8:56] = True
    np.testing.assert_array_equal(mask, expected_mask)
    # texel (r, c) lands on pixel (r + 8, c + 8): row 0 of the image is the top (glTF UV)
    diff = np.abs(rgb[8:40, 8:56].astype(int) - tex.astype(int))
    assert diff.max() <= 1
    assert np.all(rgb[~mask] == 0)


def ramp_texture(n=64):
    c = (np.arange(n) + 0.5) / n
    tex = np.zeros((n, n, 3), np.float32)
    tex[..., 0] = c[None, :]          # red = u at texel centres
    tex[..., 1] = c[:, None]          # green = v
    tex[..., 2] = 0.5
    return tex


@pytest.mark.parametrize("supersample", [1, 2, 3])
def test_supersampling_keeps_pixel_centres(gl, supersample):
    """Box filtering must not shift the image: a linear ramp keeps its value at centres."""
    intr = Intrinsics(40, 30, 30.0, 30.0, 19.5, 14.5)
    V = pixel_aligned_quad(intr, 4, 36, 3, 27)  # 32 x 24 pixels
    rgb, mask = render_textured(gl, Camera(intr, POSE), V, QUAD_FACES, QUAD_UV,
                                [ramp_texture()], origin=ORIGIN, supersample=supersample,
                                dtype=np.float32)
    assert rgb.dtype == np.float32
    rows, cols = np.mgrid[5:25, 6:34]
    u = (cols - 4 + 0.5) / 32
    v = (rows - 3 + 0.5) / 24
    np.testing.assert_allclose(rgb[5:25, 6:34, 0], u, atol=2e-3)
    np.testing.assert_allclose(rgb[5:25, 6:34, 1], v, atol=2e-3)
    assert mask[3:27, 4:36].all() and mask.sum() == 32 * 24


def locate_uv(rgb, mask, uv_target, guess, half=3):
    """Sub-pixel position where the rendered (R, G) = uv equals ``uv_target`` (linear fit)."""
    c0, r0 = np.rint(guess).astype(int)
    rows, cols = np.mgrid[r0 - half:r0 + half + 1, c0 - half:c0 + half + 1]
    ok = mask[rows, cols]
    A = np.stack([cols[ok], rows[ok], np.ones(ok.sum())], 1).astype(float)
    fit = [np.linalg.lstsq(A, rgb[rows, cols, k][ok].astype(float), rcond=None)[0] for k in (0, 1)]
    M = np.array([[fit[0][0], fit[0][1]], [fit[1][0], fit[1][1]]])
    b = np.array(uv_target) - np.array([fit[0][2], fit[1][2]])
    return np.linalg.solve(M, b)


def test_distorted_quad_corners_match_projectpoints(gl):
    intr = Intrinsics(160, 120, 110.0, 108.0, 81.3, 58.2, [-0.12, 0.03, 0.002, -0.0015, 0.01])
    R = cv2.Rodrigues(np.array([0.05, -0.08, 0.02]))[0]
    pose = Pose.from_center(R, ORIGIN + np.array([0.3, -0.2, 0.0]))
    cam = Camera(intr, pose)
    V = quad(-6.0, 6.0, -4.2, 4.6, z=9.0)  # reaches into the strongly distorted border
    with TexturedScene(gl, V, QUAD_FACES, QUAD_UV, [ramp_texture(128)], origin=ORIGIN) as s:
        out = s.render(cam, supersample=2, outputs=("rgb", "mask", "labels", "depth"),
                       dtype=np.float32)
    rvec = cv2.Rodrigues(pose.R)[0]
    # inset points near the corners (the linear UV fit needs covered pixels around them)
    for u, v in [(0.06, 0.06), (0.94, 0.06), (0.94, 0.94), (0.06, 0.94), (0.5, 0.5)]:
        X = ORIGIN + V[0] + u * (V[1] - V[0]) + v * (V[3] - V[0])
        ref = cv2.projectPoints(X[None], rvec, pose.t, intr.K, intr.opencv_dist)[0][0, 0]
        got = locate_uv(out.rgb, out.mask, (u, v), ref)
        assert np.linalg.norm(got - ref) < 0.1, (u, v, got, ref)  # measured ~0.01 px
    # the corners themselves: extrapolate the local fit to uv = (0, 0) etc.
    for u, v in [(0, 0), (1, 0), (1, 1), (0, 1)]:
        X = ORIGIN + V[0] + u * (V[1] - V[0]) + v * (V[3] - V[0])
        ref = cv2.projectPoints(X[None], rvec, pose.t, intr.K, intr.opencv_dist)[0][0, 0]
        inward = np.array([0.5, 0.5]) - np.array([u, v])
        Xin = ORIGIN + V[0] + (u + 0.05 * np.sign(inward[0])) * (V[1] - V[0]) \
            + (v + 0.05 * np.sign(inward[1])) * (V[3] - V[0])
        guess = cv2.projectPoints(Xin[None], rvec, pose.t, intr.K, intr.opencv_dist)[0][0, 0]
        got = locate_uv(out.rgb, out.mask, (u, v), guess)
        assert np.linalg.norm(got - ref) < 0.5, (u, v, got, ref)
    # depth is metric camera z, labels are face + 1
    covered = out.mask & (out.labels > 0)
    Xc = pose.transform(ORIGIN + V)
    assert out.depth[covered].min() >= Xc[:, 2].min() - 1e-3
    assert out.depth[covered].max() <= Xc[:, 2].max() + 1e-3
    assert set(np.unique(out.labels).tolist()) == {0, 1, 2}


def test_per_face_textures_and_tiling(gl):
    intr = Intrinsics(48, 40, 40.0, 40.0, 23.5, 19.5)
    V = pixel_aligned_quad(intr, 4, 44, 4, 36)
    red = np.zeros((4, 4, 3), np.uint8)
    red[..., 0] = 200
    blue = np.zeros((8, 8, 3), np.uint8)
    blue[..., 2] = 180
    cam = Camera(intr, POSE)
    with TexturedScene(gl, V, QUAD_FACES, QUAD_UV, [red, blue], origin=ORIGIN,
                       face_texture=[1, 0]) as s:
        full = s.render(cam, outputs=("rgb", "labels", "depth"))
        tiled = s.render(cam, outputs=("rgb", "labels", "depth"), max_tile=16)
    # face 0 = (top-left, top-right, bottom-right): above the diagonal, blue texture
    assert tuple(full.rgb[8, 38]) == (0, 0, 180) and full.labels[8, 38] == 1
    assert tuple(full.rgb[32, 8]) == (200, 0, 0) and full.labels[32, 8] == 2
    np.testing.assert_allclose(full.depth[full.labels > 0], Z, rtol=1e-5)
    assert np.all(full.depth[full.labels == 0] == 0)
    for a, b in zip((full.rgb, full.labels, full.depth), (tiled.rgb, tiled.labels, tiled.depth)):
        np.testing.assert_array_equal(a, b)


def test_occlusion_and_untextured_faces(gl):
    """The nearer quad wins whatever the draw order; texture index -1 draws flat_color."""
    intr = Intrinsics(32, 32, 30.0, 30.0, 15.5, 15.5)
    far = pixel_aligned_quad(intr, 0, 32, 0, 32) * 2.0     # at z = 20, whole image
    near = pixel_aligned_quad(intr, 8, 24, 8, 24)           # at z = 10, centre
    V = np.concatenate([near, far])
    F = np.concatenate([QUAD_FACES, QUAD_FACES + 4])
    tex = np.full((2, 2, 3), 255, np.uint8)
    with TexturedScene(gl, V, F, np.concatenate([QUAD_UV, QUAD_UV]), [tex], origin=ORIGIN,
                       face_texture=[-1, -1, 0, 0], flat_color=(0.0, 1.0, 0.0)) as s:
        out = s.render(Camera(intr, POSE), outputs=("rgb", "labels", "depth"))
    assert tuple(out.rgb[16, 16]) == (0, 255, 0) and out.labels[16, 16] in (1, 2)
    assert tuple(out.rgb[2, 2]) == (255, 255, 255) and out.labels[2, 2] in (3, 4)
    assert out.depth[16, 16] == pytest.approx(10.0) and out.depth[2, 2] == pytest.approx(20.0)


def test_bad_input_is_rejected(gl):
    intr = Intrinsics(16, 16, 10.0, 10.0, 7.5, 7.5)
    V = quad(-1, 1, -1, 1)
    with pytest.raises(InputError):
        render_textured(gl, Camera(intr, POSE), V, QUAD_FACES, QUAD_UV[:1], [np.zeros((2, 2, 3))],
                        origin=ORIGIN)
    with pytest.raises(InputError):
        render_textured(gl, Camera(intr, POSE), V, QUAD_FACES, QUAD_UV,
                        [np.zeros((2, 2, 3), np.uint8)] * 2, origin=ORIGIN)
    with pytest.raises(InputError):
        render_textured(gl, Camera(intr, POSE), V, QUAD_FACES, QUAD_UV,
                        [np.zeros((2, 2, 3), np.uint8)], origin=ORIGIN, supersample=1.5)


def test_mesh_input_with_absolute_vertices(gl):
    from gltex.mesh import Mesh

    intr = Intrinsics(64, 48, 50.0, 50.0, 31.5, 23.5)
    V = pixel_aligned_quad(intr, 8, 56, 8, 40)
    tex = np.random.default_rng(2).integers(0, 256, (32, 48, 3), dtype=np.uint8)
    mesh = Mesh.from_arrays(V + ORIGIN, QUAD_FACES)
    a = render_textured(gl, Camera(intr, POSE), mesh, None, QUAD_UV, tex, origin=ORIGIN)
    b = render_textured(gl, Camera(intr, POSE), V, QUAD_FACES, QUAD_UV, tex, origin=ORIGIN)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
