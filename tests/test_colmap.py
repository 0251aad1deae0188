"""COLMAP sparse model I/O: formats, the 0.5 px origin shift, byte-stable round trips, errors.

No COLMAP binary file produced by COLMAP itself is available offline, so the binary layout is
checked against the documented format (COLMAP doc/format.rst, read_write_model.py layout) by a
fixture packed by hand with ``struct.pack`` in ``test_hand_packed_binary_fixture``.
"""

from __future__ import annotations

import dataclasses
import os
import struct
from pathlib import Path

import cv2
import numpy as np
import pytest

from gltex.camera import Intrinsics, Pose
from gltex.errors import InputError
from gltex.io.colmap import (MODELS, ColmapCamera, ColmapImage, ColmapModel, ColmapPoint3D,
                             pixels_from_colmap, pixels_to_colmap, read_model, read_model_binary,
                             read_model_text, write_model)

FILES = ("cameras", "images", "points3D")
SCEAUX = Path("/work/shared/real/sceaux/sparse")


def random_model(seed=0, n_images=6, n_points=40) -> ColmapModel:
    """A model using every supported camera model, random poses, keypoints and tracks."""
    rng = np.random.default_rng(seed)
    m = ColmapModel()
    for cid, name in enumerate(MODELS, start=1):
        names = MODELS[name][1]
        f = rng.uniform(300, 3000)
        params = [f if n in ("f", "fx", "fy") else rng.uniform(0, 2000) if n in ("cx", "cy")
                  else rng.normal(0, 0.05) for n in names]
        m.cameras[cid * 7] = ColmapCamera.from_params(cid * 7, name, 4000, 3000, params)
    cam_ids = sorted(m.cameras)
    for k in range(n_images):
        iid = 100 - 3 * k  # ids not in order, not contiguous
        q = rng.normal(size=4)
        n_kp = int(rng.integers(0, 30))
        xys = np.concatenate([rng.uniform(-0.3, 0.3, (3, 2)), rng.uniform(0, 4000, (n_kp, 2))])
        m.images[iid] = ColmapImage.from_qvec(iid, f"img_{k:03d}.jpg", cam_ids[k % len(cam_ids)],
                                              q, rng.normal(0, 50, 3), xys,
                                              np.full(len(xys), -1, dtype=np.int64))
    images = list(m.images.values())
    ids = {im.image_id: im.point3d_ids.copy() for im in images}
    for pid in range(1, n_points + 1):
        track = []
        for im in rng.choice(images, size=int(rng.integers(0, 4)), replace=False):
            idx = int(rng.integers(0, len(im.xys)))
            if ids[im.image_id][idx] == -1:
                ids[im.image_id][idx] = pid
                track.append((im.image_id, idx))
        m.points3d[pid * 11] = ColmapPoint3D(pid * 11, rng.normal(0, 10, 3),
                                             rng.integers(0, 256, 3), rng.uniform(0, 2),
                                             np.array(track, dtype=np.int64).reshape(-1, 2))
    # fix point ids referenced by images to the stored (scaled) ids
    for im in images:
        pid = ids[im.image_id]
        m.images[im.image_id] = dataclasses.replace(im,
                                                    point3d_ids=np.where(pid > 0, pid * 11, -1))
    return m


def assert_models_equal(a: ColmapModel, b: ColmapModel, tol=0.0):
    close = (lambda x, y: np.testing.assert_allclose(x, y, rtol=tol, atol=tol)) if tol else \
        np.testing.assert_array_equal
    assert sorted(a.cameras) == sorted(b.cameras)
    for k, ca in a.cameras.items():
        cb = b.cameras[k]
        assert (ca.model, ca.intrinsics.size) == (cb.model, cb.intrinsics.size)
        ia, ib = ca.intrinsics, cb.intrinsics
        close([ia.fx, ia.fy, ia.cx, ia.cy, *ia.dist], [ib.fx, ib.fy, ib.cx, ib.cy, *ib.dist])
    assert sorted(a.images) == sorted(b.images)
    for k, ia in a.images.items():
        ib = b.images[k]
        assert (ia.name, ia.camera_id) == (ib.name, ib.camera_id)
        close(ia.cam_from_world.R, ib.cam_from_world.R)
        close(ia.cam_from_world.t, ib.cam_from_world.t)
        close(ia.xys, ib.xys)
        np.testing.assert_array_equal(ia.point3d_ids, ib.point3d_ids)
    assert sorted(a.points3d) == sorted(b.points3d)
    for k, pa in a.points3d.items():
        pb = b.points3d[k]
        close(pa.xyz, pb.xyz)
        close(pa.error, pb.error)
        np.testing.assert_array_equal(pa.rgb, pb.rgb)
        np.testing.assert_array_equal(pa.track, pb.track)


def file_bytes(d, ext):
    return {f: (Path(d) / f"{f}{ext}").read_bytes() for f in FILES}


# --- the 0.5 shift and exactness ---------------------------------------------------------

def test_shift_is_half_pixel_and_rewrite_is_exact_over_many_values():
    rng = np.random.default_rng(1)
    n = 200_000
    c = np.concatenate([rng.normal(size=n) * 10.0 ** rng.uniform(-20, 15, n),
                        rng.uniform(-1, 1, n), rng.uniform(-0.6, -0.2, n), rng.uniform(0, 1e4, n),
                        [0.0, -0.0, -0.5, -0.25, 0.25, -0.75, 1.75, 2**52 - 1, -(2**52 - 1)]])
    a = pixels_to_colmap(c)  # what we write
    np.testing.assert_array_equal(a, c + 0.5)
    np.testing.assert_array_equal(pixels_to_colmap(pixels_from_colmap(a)), a)  # byte-stable
    np.testing.assert_allclose(pixels_from_colmap(a), c, rtol=1e-15, atol=1e-15)
    foreign = rng.uniform(0.25, 1e5, n)  # values from other writers in this range are kept
    np.testing.assert_array_equal(pixels_to_colmap(pixels_from_colmap(foreign)), foreign)
    with pytest.raises(InputError, match="too large"):
        pixels_to_colmap([-(2.0**52 + 1)])  # found by search; ties round differently


def write_text(d: Path, cameras: str, images: str, points: str):
    d.mkdir(parents=True, exist_ok=True)
    (d / "cameras.txt").write_text(cameras)
    (d / "images.txt").write_text(images)
    (d / "points3D.txt").write_text(points)


HAND_CAMERAS = """# Camera list with one line of data per camera:
#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]
# Number of cameras: 2
1 PINHOLE 640 480 500 500 320 240
2 SIMPLE_RADIAL 640 480 500 320 240 0.1
"""
# Pose: 90 degrees about z (Hamilton q = (cos 45, 0, 0, sin 45)), t = (0, 0, 1).
# X = (-0.3, -0.3, 2) -> R X + t = (0.3, -0.3, 3) -> normalised (0.1, -0.1).
# COLMAP pixels (origin (0.5, 0.5) at the top-left pixel centre): u = f x + cx.
#   PINHOLE:       (500 * 0.1 + 320, 500 * -0.1 + 240) = (370, 190)
#   SIMPLE_RADIAL: r2 = 0.02, factor 1 + 0.1 * 0.02 = 1.002 -> (370.1, 189.9)
HAND_IMAGES = """# Image list with two lines of data per image:
#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME
#   POINTS2D[] as (X, Y, POINT3D_ID)
# Number of images: 2, mean observations per image: 1
1 0.7071067811865476 0 0 0.7071067811865476 0 0 1 1 pinhole.jpg
10 10 -1 370 190 7
2 0.7071067811865476 0 0 0.7071067811865476 0 0 1 2 radial.jpg
370.1 189.9 7
"""
HAND_POINTS = """# 3D point list with one line of data per point:
#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)
# Number of points: 1, mean track length: 2
7 -0.3 -0.3 2 255 128 0 0.25 1 1 2 0
"""


def test_half_pixel_shift_against_hand_written_colmap_file(tmp_path):
    write_text(tmp_path, HAND_CAMERAS, HAND_IMAGES, HAND_POINTS)
    m = read_model(tmp_path)
    X = m.points3d[7].xyz[None]
    for image_id, idx in m.points3d[7].track:
        file_xy = {1: (370.0, 190.0), 2: (370.1, 189.9)}[int(image_id)]
        cam = m.camera_of(int(image_id))
        px, depth = cam.project(X)
        np.testing.assert_allclose(px[0], np.subtract(file_xy, 0.5), atol=1e-9)
        np.testing.assert_allclose(m.images[image_id].xys[idx], np.subtract(file_xy, 0.5),
                                   atol=1e-12)
        assert depth[0] == pytest.approx(3.0)
        # independent reference: OpenCV with K built from the file's cx, cy minus 0.5
        k = {1: 0.0, 2: 0.1}[int(image_id)]
        K = np.array([[500, 0, 320 - 0.5], [0, 500, 240 - 0.5], [0, 0, 1]], dtype=np.float64)
        rvec, _ = cv2.Rodrigues(cam.pose.R)
        cv_px, _ = cv2.projectPoints(X, rvec, cam.pose.t, K, np.array([k, 0, 0, 0, 0.0]))
        np.testing.assert_allclose(cv_px.reshape(2), np.subtract(file_xy, 0.5), atol=1e-9)
    intr = m.cameras[1].intrinsics
    assert (intr.cx, intr.cy) == (319.5, 239.5)
    np.testing.assert_array_equal(m.cameras[1].to_params(), [500, 500, 320, 240])
    assert m.points3d[7].rgb.tolist() == [255, 128, 0] and m.points3d[7].error == 0.25


# --- round trips -------------------------------------------------------------------------

def test_text_round_trip_is_byte_stable(tmp_path):
    m = random_model()
    write_model(m, tmp_path / "a")
    m2 = read_model_text(tmp_path / "a")
    assert_models_equal(m, m2, tol=1e-15)
    write_model(m2, tmp_path / "b")
    assert file_bytes(tmp_path / "a", ".txt") == file_bytes(tmp_path / "b", ".txt")
    text = (tmp_path / "a" / "cameras.txt").read_text()
    assert text.startswith("# Camera list with one line of data per camera:\n")
    assert f"# Number of cameras: {len(MODELS)}\n" in text
    assert not list((tmp_path / "a").glob("*.tmp"))


def test_binary_round_trip_is_byte_stable(tmp_path):
    m = random_model(seed=2)
    write_model(m, tmp_path / "a", ".bin")
    m2 = read_model_binary(tmp_path / "a")
    assert_models_equal(m, m2, tol=1e-15)
    write_model(m2, tmp_path / "b", ".bin")
    assert file_bytes(tmp_path / "a", ".bin") == file_bytes(tmp_path / "b", ".bin")


def test_text_binary_conversion_is_exact(tmp_path):
    write_model(random_model(seed=3), tmp_path / "t")
    from_text = read_model(tmp_path / "t")
    write_model(from_text, tmp_path / "b", ".bin")
    from_bin = read_model(tmp_path / "b")
    assert_models_equal(from_text, from_bin)  # exactly equal
    write_model(from_bin, tmp_path / "t2", "txt")
    assert file_bytes(tmp_path / "t", ".txt") == file_bytes(tmp_path / "t2", ".txt")


def test_read_model_prefers_binary(tmp_path):
    write_model(random_model(seed=4), tmp_path, ".bin")
    (tmp_path / "cameras.txt").write_text("garbage\n")  # would fail if text were read
    assert len(read_model(tmp_path).cameras) == len(MODELS)


def test_stale_quaternion_is_not_written(tmp_path):
    m = random_model(seed=5)
    iid = next(iter(m.images))
    new_pose = Pose.look_at([1.0, 2.0, 3.0], [0.0, 0.0, 0.0])
    m.images[iid] = dataclasses.replace(m.images[iid], cam_from_world=new_pose)
    write_model(m, tmp_path)
    back = read_model(tmp_path).images[iid].cam_from_world
    np.testing.assert_allclose(back.R, new_pose.R, atol=1e-15)
    np.testing.assert_allclose(back.t, new_pose.t, atol=1e-15)


# --- camera models -----------------------------------------------------------------------

@pytest.mark.parametrize("model, params, f, dist", [
    ("SIMPLE_PINHOLE", [800, 320.5, 240.5], (800, 800), {}),
    ("PINHOLE", [800, 810, 320.5, 240.5], (800, 810), {}),
    ("SIMPLE_RADIAL", [800, 320.5, 240.5, -0.1], (800, 800), {0: -0.1}),
    ("RADIAL", [800, 320.5, 240.5, -0.1, 0.02], (800, 800), {0: -0.1, 1: 0.02}),
    ("OPENCV", [800, 810, 320.5, 240.5, -0.1, 0.02, 1e-3, -2e-3], (800, 810),
     {0: -0.1, 1: 0.02, 2: 1e-3, 3: -2e-3}),
    ("FULL_OPENCV", [800, 810, 320.5, 240.5, *np.arange(1, 9) / 100], (800, 810),
     {i: (i + 1) / 100 for i in range(8)}),
])
def test_camera_models_map_to_opencv(tmp_path, model, params, f, dist):
    cam = ColmapCamera.from_params(3, model, 640, 480, params)
    intr = cam.intrinsics
    assert (intr.fx, intr.fy, intr.cx, intr.cy) == (*f, 320.0, 240.0)
    expected = np.zeros(8)
    expected[list(dist)] = list(dist.values())
    np.testing.assert_array_equal(intr.dist, expected)
    np.testing.assert_array_equal(cam.to_params(), params)
    assert ColmapCamera.from_intrinsics(3, intr).model == model  # simplest model that fits
    for ext in (".txt", ".bin"):
        d = tmp_path / ext[1:]
        write_model(ColmapModel(cameras={3: cam}), d, ext)
        back = read_model(d).cameras[3]
        assert back.model == model
        np.testing.assert_array_equal(back.to_params(), params)


def test_from_intrinsics_checks_the_model():
    intr = Intrinsics(640, 480, 500, 500, 319.5, 239.5, [0.1, 0, 0, 0, 0.01])
    assert ColmapCamera.from_intrinsics(1, intr).model == "FULL_OPENCV"  # k3: no OPENCV slot
    with pytest.raises(InputError, match="cannot hold distortion"):
        ColmapCamera.from_intrinsics(1, intr, "PINHOLE")
    with pytest.raises(InputError, match="one focal length"):
        ColmapCamera.from_intrinsics(1, intr.replace(fy=501, dist=[]), "SIMPLE_PINHOLE")
    with pytest.raises(InputError, match="not supported"):
        ColmapCamera.from_intrinsics(1, intr, "OPENCV_FISHEYE")


# --- hand-packed binary fixture ----------------------------------------------------------

def test_hand_packed_binary_fixture(tmp_path):
    """Binary layout per COLMAP doc/format.rst, packed by hand (little-endian)."""
    cams = struct.pack("<Q", 2)
    cams += struct.pack("<iiQQ3d", 1, 0, 640, 480, 500.0, 320.0, 240.0)  # SIMPLE_PINHOLE
    cams += struct.pack("<iiQQ5d", 2, 3, 800, 600, 700.0, 400.5, 300.5, -0.1, 0.01)  # RADIAL
    imgs = struct.pack("<Q", 1)
    imgs += struct.pack("<i4d3di", 5, 1.0, 0.0, 0.0, 0.0, 0.5, -1.0, 2.0, 2) + b"a b.jpg\x00"
    imgs += struct.pack("<Q", 2) + struct.pack("<ddq", 10.5, 20.5, 9) + \
        struct.pack("<ddq", 30.0, 40.0, -1)
    pts = struct.pack("<Q", 1)
    pts += struct.pack("<Q3d3BdQ", 9, 1.0, 2.0, 3.0, 10, 20, 30, 0.75, 1) + struct.pack("<ii", 5, 0)
    for name, data in zip(FILES, (cams, imgs, pts)):
        (tmp_path / f"{name}.bin").write_bytes(data)
    m = read_model(tmp_path)
    c1, c2 = m.cameras[1].intrinsics, m.cameras[2].intrinsics
    assert (m.cameras[1].model, c1.size, c1.fx, c1.cx, c1.cy) == ("SIMPLE_PINHOLE", (640, 480),
                                                                  500.0, 319.5, 239.5)
    assert m.cameras[2].model == "RADIAL" and (c2.cx, c2.cy) == (400.0, 300.0)
    np.testing.assert_array_equal(c2.dist[:2], [-0.1, 0.01])
    im = m.images[5]
    assert (im.name, im.camera_id) == ("a b.jpg", 2)
    np.testing.assert_array_equal(im.cam_from_world.R, np.eye(3))
    np.testing.assert_array_equal(im.cam_from_world.t, [0.5, -1.0, 2.0])
    np.testing.assert_array_equal(im.xys, [[10.0, 20.0], [29.5, 39.5]])
    np.testing.assert_array_equal(im.point3d_ids, [9, -1])
    p = m.points3d[9]
    assert p.xyz.tolist() == [1, 2, 3] and p.rgb.tolist() == [10, 20, 30] and p.error == 0.75
    assert p.track.tolist() == [[5, 0]]
    write_model(m, tmp_path / "out", ".bin")  # our writer reproduces the hand-packed bytes
    assert file_bytes(tmp_path / "out", ".bin") == dict(zip(FILES, (cams, imgs, pts)))


# --- the real model ----------------------------------------------------------------------

def test_real_sceaux_model(tmp_path):
    if not SCEAUX.is_dir():
        pytest.skip(f"{SCEAUX} not available")
    m = read_model(SCEAUX)
    assert len(m.cameras) == 1 and len(m.images) == 10 and len(m.points3d) == 12683
    cam = m.cameras[1]
    assert cam.model == "PINHOLE" and cam.intrinsics.size == (2832, 2128)
    assert cam.intrinsics.cx == pytest.approx(1452.1359, abs=1e-4)
    assert cam.intrinsics.cx == 1452.6358632578272 - 0.5  # the file's value minus 0.5
    assert cam.intrinsics.cy == pytest.approx(1125.0339, abs=1e-4)
    assert all(len(im.xys) == 0 for im in m.images.values())
    assert all(len(p.track) == 0 for p in m.points3d.values())
    assert m.image_by_name("00003.jpg").image_id == 4
    cams = m.cameras_list()
    assert [c.name for c in cams] == [f"{i:05d}.jpg" for i in range(10)]
    # README: mean image "down" axis is about (-0.03, -0.18, 0.98) in world
    down = np.mean([c.pose.R[1] for c in cams], axis=0)
    np.testing.assert_allclose(down / np.linalg.norm(down), [-0.03, -0.18, 0.98], atol=0.02)
    write_model(m, tmp_path / "a")
    write_model(read_model(tmp_path / "a"), tmp_path / "b")
    assert file_bytes(tmp_path / "a", ".txt") == file_bytes(tmp_path / "b", ".txt")


# --- helpers -----------------------------------------------------------------------------

def test_model_helpers(tmp_path):
    m = random_model(seed=6)
    cams = m.cameras_list()
    assert [c.name for c in cams] == [im.name for im in m.images_sorted()]
    assert [im.image_id for im in m.images_sorted()] == sorted(m.images)
    im = m.image_by_name("img_002.jpg")
    cam = m.camera_of(im.image_id)
    assert cam.intrinsics is m.cameras[im.camera_id].intrinsics and cam.pose is im.cam_from_world
    with pytest.raises(InputError, match="no image named"):
        m.image_by_name("nope.jpg")
    with pytest.raises(InputError, match="no image with image_id"):
        m.camera_of(-5)
    m2 = ColmapModel.from_cameras(cams)
    write_model(m2, tmp_path)
    back = read_model(tmp_path).cameras_list()
    for a, b in zip(cams, back):
        assert a.name == b.name
        np.testing.assert_allclose(a.intrinsics.K, b.intrinsics.K, rtol=1e-15)
        np.testing.assert_allclose(a.pose.matrix, b.pose.matrix, atol=1e-15)


def test_failed_write_keeps_the_old_file(tmp_path, monkeypatch):
    write_model(random_model(seed=7), tmp_path)
    before = file_bytes(tmp_path, ".txt")

    def fail(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(OSError, match="disk full"):
        write_model(random_model(seed=8), tmp_path)
    assert file_bytes(tmp_path, ".txt") == before
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(f"{f}.txt" for f in FILES)


# --- bad inputs --------------------------------------------------------------------------

def raises_at(path, *patterns):
    """pytest.raises for InputError whose path is ``path`` and message matches all patterns."""
    class _Ctx:
        def __enter__(self):
            return self

        def __exit__(self, typ, exc, tb):
            assert typ is InputError, f"expected InputError, got {typ}: {exc}"
            assert exc.path == Path(path), (exc.path, path)
            for p in patterns:
                assert p in str(exc), (p, str(exc))
            return True
    return _Ctx()


def test_missing_directory_and_files(tmp_path):
    with raises_at(tmp_path / "nope", "not found"):
        read_model(tmp_path / "nope")
    (tmp_path / "cameras.txt").write_text("")
    with raises_at(tmp_path, "looked for", "cameras.txt"):
        read_model(tmp_path)
    with raises_at(tmp_path, "images.txt", "points3D.txt"):
        read_model_text(tmp_path)


@pytest.mark.parametrize("which, bad, line, pattern", [
    ("cameras", "1 PINHOLE 640 480 500 500 320\n", 1, "needs 4 parameters"),
    ("cameras", "1 PINHOLE 640 abc 500 500 320 240\n", 1, "abc"),
    ("cameras", "# c\n1 OPENCV_FISHEYE 640 480 500 500 320 240 0 0 0 0\n", 2,
     "camera model OPENCV_FISHEYE is not supported"),
    ("cameras", "1 PINHOLE 640 480 500 nan 320 240\n", 1, "NaN"),
    ("cameras", "1 PINHOLE 640 480 500 500 320 240\n1 PINHOLE 640 480 5 5 3 2\n", 2, "duplicate"),
    ("cameras", "-1 PINHOLE 640 480 500 500 320 240\n", 1, "camera_id must be"),
    ("images", "1 nan 0 0 0 0 0 1 1 a.jpg\n\n", 1, "NaN"),
    ("images", "1 1 0 0 0 0 0 1 1 a.jpg\n1 inf -1\n", 2, "NaN or inf"),
    ("images", "1 1 0 0 0 0 0 1 1 a.jpg\n1 2 -7\n", 1, "point3D ids must be >= -1"),
    ("images", "1 0 0 0 0 0 0 1 1 a.jpg\n\n", 1, "quaternion norm is ~0"),
    ("images", "\n1 1 0 0 0 0 0 1 3 a.jpg\n\n", 2, "unknown camera_id 3"),
    ("images", "1 1 0 0 0 0 0 1 1 a.jpg\n1 2\n", 2, "triples"),
    ("images", "1 1 0 0 0 0 0 1 1\n\n", 1, "expected IMAGE_ID"),
    ("points3D", "1 0 0 0 1 2 3 0 5 0\n", 1, "unknown image_id 5"),
    ("points3D", "1 0 0 0 1 2 3 0 1 4\n", 1, "2D point 4 of image 1"),
    ("points3D", "# x\n\n1 0 0 0 1 2 300 0\n", 3, "rgb"),
    ("points3D", "1 0 0 0 1 2 3 0 1\n", 1, "expected POINT3D_ID"),
])
def test_bad_text_lines(tmp_path, which, bad, line, pattern):
    files = {"cameras": "1 PINHOLE 640 480 500 500 320 240\n",
             "images": "1 1 0 0 0 0 0 1 1 a.jpg\n1 2 -1\n", "points3D": ""}
    files[which] = bad
    write_text(tmp_path, files["cameras"], files["images"], files["points3D"])
    with raises_at(tmp_path / f"{which}.txt", f"line {line}:", pattern):
        read_model(tmp_path)


def test_lenient_images_txt(tmp_path):
    """Empty POINTS2D lines, a missing last one, CRLF line ends, a name with a space."""
    write_text(tmp_path, "1 PINHOLE 640 480 500 500 320 240\n",
               "1 1 0 0 0 0 0 1 1 a.jpg\r\n\r\n2 1 0 0 0 0 0 1 1 my b.jpg", "")
    m = read_model(tmp_path)
    assert [im.name for im in m.images_sorted()] == ["a.jpg", "my b.jpg"]
    assert all(len(im.xys) == 0 for im in m.images.values())


def test_bad_binary_files(tmp_path):
    write_model(random_model(seed=9), tmp_path / "good", ".bin")
    good = file_bytes(tmp_path / "good", ".bin")
    d = tmp_path / "bad"
    d.mkdir()

    def check(name, data, *patterns):
        for f in FILES:
            (d / f"{f}.bin").write_bytes(data if f == name else good[f])
        with raises_at(d / f"{name}.bin", *patterns):
            read_model(d)

    for name in FILES:
        data = good[name]
        for cut in sorted({0, 3, 8, 13, len(data) // 2, len(data) - 1}):
            check(name, data[:cut])
        check(name, data + b"\x00", "unexpected bytes")
        check(name, struct.pack("<Q", 2**40) + data[8:], "corrupt record count")
    cam5 = struct.pack("<Q", 1) + struct.pack("<iiQQ8d", 1, 5, 10, 10, *range(8))
    check("cameras", cam5, "camera record 0", "camera model OPENCV_FISHEYE is not supported")
    nan_img = bytearray(good["images"])
    nan_img[12:20] = struct.pack("<d", np.nan)  # qw of record 0
    check("images", bytes(nan_img), "image record 0", "NaN")
    bad_cam = bytearray(good["images"])
    bad_cam[68:72] = struct.pack("<i", 12345)  # camera_id of record 0
    check("images", bytes(bad_cam), "image record 0", "unknown camera_id 12345")


def test_write_rejects_bad_models(tmp_path):
    m = random_model(seed=10)
    with raises_at(tmp_path / "x" / "images.bin", "unknown camera_id"):
        iid = next(iter(m.images))
        bad = ColmapModel(m.cameras, {iid: dataclasses.replace(m.images[iid], camera_id=999)}, {})
        write_model(bad, tmp_path / "x", ".bin")
    with pytest.raises(InputError, match=r"\.txt or \.bin"):
        write_model(m, tmp_path, ".json")
    iid = next(iter(m.images))
    m.images[iid] = dataclasses.replace(m.images[iid], name="two\nlines")
    with pytest.raises(InputError, match="cannot be written"):
        write_model(m, tmp_path / "y")
