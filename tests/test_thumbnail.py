"""Thumbnails: gltex's .glb read back by trimesh and drawn by pyrender (EGL, flat), and the
in-memory model drawn by gltex's renderer (write_outputs' thumbnail) against it.

References: cv2.projectPoints of known 3D points with the thumbnail camera (where each
texture colour must land), the shoelace area and centroid of a projected quad (its
silhouette, to a small fraction of a pixel), the analytic bounding box of a synthetic
building on a large ground square (what is framed), and gltex's own moderngl render of the
same scene before and after pyrender ran (the two GL contexts share one EGLDisplay).
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from pathlib import Path

import cv2
import numpy as np
import pytest

from gltex.errors import InputError
from gltex.export.gltf import export_glb
from gltex.texturing.model import TexturedModel

ORIGIN = np.array([651000.0, 6861000.0, 40.0])  # UTM-like: float32 would lose ~0.5 m
RED, GREEN, BLUE, YELLOW = (230, 20, 20), (20, 200, 40), (30, 40, 220), (240, 220, 30)
ROOT = Path(__file__).resolve().parents[1]


def _page(colours, cell: int = 8) -> np.ndarray:
    """An RGBA page of (rows, cols) cells of the given colours, cell x cell texels each."""
    rows = [np.concatenate([np.tile(np.array([*c, 255], np.uint8), (cell, cell, 1))
                            for c in row], axis=1) for row in colours]
    return np.concatenate(rows, axis=0)


def checker_wall(colours=((RED, GREEN), (BLUE, YELLOW))) -> TexturedModel:
    """A 4 m x 3 m wall in the plane y = 0 (world, relative to ORIGIN) facing -y, textured
    with 2 x 2 cells: seen from the south, RED top-left, GREEN top-right, BLUE bottom-left,
    YELLOW bottom-right. glTF UVs: (0, 0) top-left of the page."""
    v = ORIGIN + np.array([[0, 0, 0], [4, 0, 0], [4, 0, 3], [0, 0, 3.0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    uv_of = {0: (0, 1), 1: (1, 1), 2: (1, 0), 3: (0, 0)}
    uvs = np.array([[uv_of[i] for i in f] for f in faces], float)
    return TexturedModel(v, faces, uvs, np.zeros(2, np.int32), [_page(colours)], ["wall"],
                         np.zeros(2, np.int32), ["wall"], origin=ORIGIN)


# world points (relative to ORIGIN) at the middle of each checker cell, and their colours
CELL_CENTRES = np.array([[1, 0, 2.25], [3, 0, 2.25], [1, 0, 0.75], [3, 0, 0.75]])
CELL_COLOURS = [RED, GREEN, BLUE, YELLOW]


def building_on_ground(size=(10.0, 8.0, 6.0), ground: float = 70.0,
                       offset=(12.5, 37.25)) -> TexturedModel:
    """A box building (walls RED, flat roof BLUE) standing on a ``ground`` m square (GREEN)
    whose centre is 40 m from the building's, as in gltex's sample scene."""
    sx, sy, sz = size
    x0, y0 = offset
    c = np.array([[x0, y0, 0], [x0 + sx, y0, 0], [x0 + sx, y0 + sy, 0], [x0, y0 + sy, 0]])
    top = c + [0, 0, sz]
    g = np.array([[-35, 0, 0], [35, 0, 0], [35, 70, 0], [-35, 70, 0.0]]) * ground / 70
    g[:, :2] += [x0 - 30.0, y0 - 30.0]
    v = np.concatenate([c, top, g]) + ORIGIN
    faces, kinds = [], []
    for i in range(4):  # walls, counter-clockwise seen from outside
        j = (i + 1) % 4
        faces += [[i, j, 4 + j], [i, 4 + j, 4 + i]]
        kinds += [0, 0]
    faces += [[4, 5, 6], [4, 6, 7]]
    kinds += [1, 1]
    faces += [[8, 9, 10], [8, 10, 11]]
    kinds += [2, 2]
    faces = np.array(faces)
    pages = [_page(((RED,),)), _page(((BLUE,),)), _page(((GREEN,),))]
    uvs = np.tile(np.array([[0.5, 0.5]] * 3), (len(faces), 1, 1))
    return TexturedModel(v, faces, uvs, np.array(kinds, np.int32), pages,
                         ["walls", "roof", "ground"], np.array(kinds, np.int32),
                         ["wall", "roof", "roof"], origin=ORIGIN)


def _render(tmp_path, model, camera=None, size=160, **kw):
    from gltex.render.preview import load_preview
    from gltex.thumbnail import render_thumbnail

    glb = export_glb(model, tmp_path / "model.glb")
    preview = load_preview(glb)
    return preview, render_thumbnail(preview, camera, size=size, **kw)


def _project(camera, points_world):
    """cv2.projectPoints pixels (OpenCV convention) of world points with ``camera``."""
    intr, pose = camera.intrinsics, camera.pose
    rel = pose.relative_to(ORIGIN)  # float64 world points near the origin
    rvec, _ = cv2.Rodrigues(rel.R)
    px, _ = cv2.projectPoints(np.asarray(points_world, np.float64), rvec, rel.t, intr.K, None)
    return px.reshape(-1, 2)


def _colour_at(rgb, px):
    return rgb[int(round(px[1])), int(round(px[0]))].astype(int)


def _cameras(preview):
    from gltex.service.thumbnails import thumbnail_camera

    explicit = {"center": (ORIGIN + [-3.0, -9.0, 4.0]).tolist(),
                "target": (ORIGIN + [2.0, 0.0, 1.5]).tolist(), "up": [0, 0, 1], "fov_deg": 50}
    return {"default": thumbnail_camera(preview, 160),
            "azimuth 30, elevation 5": thumbnail_camera(preview, 120, azimuth_deg=30,
                                                        elevation_deg=5),
            "explicit": thumbnail_camera(preview, 200, camera=explicit)}


def test_texture_colours_land_where_cv2_projects_them(tmp_path):
    """Each checker cell's centre, projected by cv2.projectPoints with the thumbnail camera
    (default three-quarter view, another azimuth and elevation, and the service's explicit
    camera), shows that cell's colour in the rendered thumbnail."""
    from gltex.thumbnail import render_thumbnail

    preview, _ = _render(tmp_path, checker_wall())
    for name, camera in _cameras(preview).items():
        rgb = render_thumbnail(preview, camera)
        assert rgb.shape == (camera.intrinsics.height, camera.intrinsics.width, 3), name
        for px, colour in zip(_project(camera, CELL_CENTRES), CELL_COLOURS):
            assert 0 <= px[0] < rgb.shape[1] and 0 <= px[1] < rgb.shape[0], name
            np.testing.assert_allclose(_colour_at(rgb, px), colour, atol=1, err_msg=name)


def _coverage(rgb, colour, background):
    """Per pixel fraction of ``colour`` over ``background`` (least squares over RGB)."""
    c, b = np.asarray(colour, float), np.asarray(background, float)
    return np.clip(((rgb - b) @ (c - b)) / ((c - b) @ (c - b)), 0, 1)


def test_silhouette_area_and_centroid_match_the_projected_quad(tmp_path):
    """A one-colour wall: the rendered coverage (4x multisampled edges) has the area and the
    centroid of the quad whose corners cv2.projectPoints gives; a half-pixel slip of the
    OpenCV-to-OpenGL conversion would move the centroid by 0.5 px."""
    from gltex.thumbnail import BACKGROUND

    preview, _ = _render(tmp_path, checker_wall(((RED, RED), (RED, RED))))
    for name, camera in _cameras(preview).items():
        from gltex.thumbnail import render_thumbnail

        rgb = render_thumbnail(preview, camera).astype(float)
        cov = _coverage(rgb, RED, BACKGROUND)
        ys, xs = np.mgrid[:cov.shape[0], :cov.shape[1]]
        corners = _project(camera, np.array([[0, 0, 0], [4, 0, 0], [4, 0, 3], [0, 0, 3.0]]))
        x, y = corners[:, 0], corners[:, 1]
        cross = x * np.roll(y, -1) - np.roll(x, -1) * y
        area = 0.5 * cross.sum()
        cx = ((x + np.roll(x, -1)) * cross).sum() / (6 * area)
        cy = ((y + np.roll(y, -1)) * cross).sum() / (6 * area)
        assert cov.sum() == pytest.approx(abs(area), rel=0.002), name  # measured 2e-4
        assert abs((cov * xs).sum() / cov.sum() - cx) < 0.02, name  # measured 0.003 px
        assert abs((cov * ys).sum() / cov.sum() - cy) < 0.02, name


def test_the_building_fills_the_thumbnail_not_the_ground(tmp_path):
    """A 10 x 8 x 6 m building on a 70 m ground square: the default thumbnail frames the
    building (its walls and roof cover most of the picture), where framing the whole model
    (the previous thumbnails) left it a small part."""
    from gltex.thumbnail import focus_points, render_thumbnail, three_quarter_camera

    model = building_on_ground()
    preview, rgb = _render(tmp_path, model, size=256)

    def share(image):
        d = np.stack([np.abs(image.astype(int) - c).sum(-1) for c in (RED, BLUE)])
        return float((d.min(0) < 30).mean())

    shown = focus_points(preview.triangles) - ORIGIN  # the building's 8 corners, repeated
    np.testing.assert_allclose(shown.min(0), [12.5, 37.25, 0.0], atol=1e-4)
    np.testing.assert_allclose(shown.max(0), [22.5, 45.25, 6.0], atol=1e-4)
    assert np.unique(shown.round(4), axis=0).shape == (8, 3)
    assert share(rgb) > 0.55  # measured 0.61
    whole = three_quarter_camera(preview.vertices, (256, 192))
    assert share(render_thumbnail(preview, whole)) < 0.02  # measured 0.009


def test_the_view_is_the_tightest_that_shows_every_point():
    """three_quarter_camera: every point projects (cv2) inside the picture with the margin
    to spare, the extremes touch the margin on one axis and are centred on both."""
    from gltex.thumbnail import FRAME_MARGIN, three_quarter_camera

    rng = np.random.default_rng(3)
    points = ORIGIN + rng.normal(size=(50, 3)) * [10, 4, 3]
    for az, el in ((-35, 25), (60, 10), (170, 70)):
        camera = three_quarter_camera(points, (200, 150), azimuth_deg=az, elevation_deg=el)
        px = _project(camera, points - ORIGIN)
        half = np.array([100, 75]) * (1 - FRAME_MARGIN)
        off = np.abs(px - [99.5, 74.5]) / half  # 1 = on the margin
        assert off.max() == pytest.approx(1.0, abs=1e-9)
        assert np.all(off <= 1 + 1e-9)
        middle = (px.max(0) + px.min(0)) / 2 - [99.5, 74.5]
        tight = np.argmax(off.max(0))
        assert abs(middle[tight]) < 1e-6


def test_a_model_without_walls_is_shown_whole():
    from gltex.thumbnail import focus_points

    ground = np.array([[[0, 0, 0], [70, 0, 0], [70, 70, 1]], [[0, 0, 0], [70, 70, 1],
                                                             [0, 70, 0.5]]], float)
    box = focus_points(ORIGIN + ground)
    np.testing.assert_allclose(box.min(0) - ORIGIN, [0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(box.max(0) - ORIGIN, [70, 70, 1], atol=1e-9)


def test_unseen_texels_show_grey_and_untextured_faces_the_glb_grey(tmp_path):
    """Texels no photo saw (alpha 0) are drawn UNSEEN_GREY, opaque; a face without texture
    gets the glb's untextured base colour (0.8 -> 204)."""
    from gltex.thumbnail import UNSEEN_GREY

    model = checker_wall()
    model.textures[0][:8, 8:, 3] = 0  # the top-right cell unseen
    v = np.concatenate([model.vertices, ORIGIN + [[0, 0, 3.0], [4, 0, 3], [2, 0, 4.5]]])
    model = TexturedModel(v, np.concatenate([model.faces, [[4, 5, 6]]]),
                          np.concatenate([model.face_uvs, np.zeros((1, 3, 2))]),
                          np.array([0, 0, -1], np.int32), model.textures, ["wall"],
                          np.zeros(3, np.int32), ["wall"], origin=ORIGIN)
    preview, rgb = _render(tmp_path, model)
    camera = _cameras(preview)["default"]
    px = _project(camera, np.array([[3, 0, 2.25], [1, 0, 0.75], [2, 0, 3.5]]))
    np.testing.assert_allclose(_colour_at(rgb, px[0]), UNSEEN_GREY, atol=1)
    np.testing.assert_allclose(_colour_at(rgb, px[1]), BLUE, atol=1)
    np.testing.assert_allclose(_colour_at(rgb, px[2]), (204, 204, 204), atol=1)


def test_load_preview_gives_back_the_exported_model(tmp_path):
    """Two textured triangles on two pages and one untextured, at UTM-like coordinates,
    through gltex's .glb writer and trimesh: world positions to float32 offset precision,
    the pages texel for texel, trimesh UVs (v up) = 1 - glTF v."""
    from gltex.render.preview import load_preview

    v = ORIGIN + np.array([[0, 0, 0], [2, 0, 0], [2, 0, 3], [0, 0, 3], [0, 1, 3.0]])
    faces = np.array([[0, 1, 2], [0, 2, 3], [3, 2, 4]])
    uvs = np.array([[[0, 1], [1, 1], [1, 0]], [[0, 1], [1, 0], [0, 0]],
                    [[0, 0], [0, 0], [0, 0]]], float)
    rng = np.random.default_rng(0)
    tex = [rng.integers(0, 256, (4, 8, 4), dtype=np.uint8),
           rng.integers(0, 256, (2, 2, 4), dtype=np.uint8)]
    model = TexturedModel(v, faces, uvs, np.array([0, 1, -1]), tex, ["a", "b"],
                          np.zeros(3, np.int32), ["wall"], origin=ORIGIN)
    back = load_preview(export_glb(model, tmp_path / "m.glb"))
    assert len(back.meshes) == 3 and back.up.tolist() == [0, 0, 1]
    for k, mesh in enumerate(back.meshes):
        np.testing.assert_allclose(mesh.vertices[mesh.faces][0], v[faces[k]], atol=1e-6)
        if k < 2:
            assert np.array_equal(mesh.texture, tex[k])
            uv = mesh.uv[mesh.faces][0]
            np.testing.assert_allclose(uv, np.c_[uvs[k][:, 0], 1 - uvs[k][:, 1]], atol=1e-7)
        else:
            assert mesh.texture is None and mesh.colour[:3] == pytest.approx([0.8] * 3, abs=1e-2)
    (tmp_path / "x.glb").write_bytes(b"glTF" + b"\0" * 30)
    with pytest.raises(InputError, match="x.glb"):
        load_preview(tmp_path / "x.glb")


def _gltex_render(gl, camera):
    from gltex.evaluate import render_model

    return render_model(gl, checker_wall(), camera, supersample=1, outputs=("rgb", "mask"))


def test_gltex_gl_still_works_after_pyrender_and_in_other_threads(gl, tmp_path):
    """gltex's moderngl context gives the same render after pyrender drew (pyrender leaves
    its own context current; the preview puts gltex's back), and a preview drawn in a thread
    where no context was current leaves none current there."""
    from gltex.thumbnail import render_thumbnail

    preview, _ = _render(tmp_path, checker_wall())
    from OpenGL import EGL  # after pyrender chose PyOpenGL's platform

    camera = _cameras(preview)["default"]
    before = _gltex_render(gl, camera)
    for px, colour in zip(_project(camera, CELL_CENTRES), CELL_COLOURS):
        np.testing.assert_allclose(_colour_at(before.rgb, px), colour, atol=1)
    current = EGL.eglGetCurrentContext()
    shown = render_thumbnail(preview, camera)
    assert _handle(EGL.eglGetCurrentContext()) == _handle(current) != 0
    after = _gltex_render(gl, camera)
    assert np.array_equal(after.rgb, before.rgb) and np.array_equal(after.mask, before.mask)
    assert gl.ctx.error == "GL_NO_ERROR"

    seen = {}

    def in_thread():
        seen["rgb"] = render_thumbnail(preview, camera)
        seen["current"] = _handle(EGL.eglGetCurrentContext())

    t = threading.Thread(target=in_thread)
    t.start()
    t.join()
    assert seen["current"] == 0 and np.array_equal(seen["rgb"], shown)
    assert np.array_equal(_gltex_render(gl, camera).rgb, before.rgb)


def _handle(egl_object) -> int:
    import ctypes

    return ctypes.cast(egl_object, ctypes.c_void_p).value or 0


PYRENDER_FIRST = r"""
import os, sys
import gltex.thumbnail, gltex.render.preview, gltex.texturing.output, gltex.service.thumbnails
assert "PYOPENGL_PLATFORM" not in os.environ, "set by an import"
assert "OpenGL" not in sys.modules and "pyrender" not in sys.modules, "imported eagerly"
from pathlib import Path
import numpy as np
from tests.test_thumbnail import (CELL_CENTRES, CELL_COLOURS, _cameras, _colour_at,
                                  _gltex_render, _project, _render)
preview, rgb = _render(Path(sys.argv[1]), __import__("tests.test_thumbnail").test_thumbnail
                       .checker_wall())
assert os.environ["PYOPENGL_PLATFORM"] == "egl"
from gltex.gl import get_context
gl = get_context()
camera = _cameras(preview)["default"]
out = _gltex_render(gl, camera)
for px, colour in zip(_project(camera, CELL_CENTRES), CELL_COLOURS):
    assert np.abs(_colour_at(out.rgb, px) - colour).max() <= 1, (px, colour)
assert gl.ctx.error == "GL_NO_ERROR", gl.ctx.error
print("ok")
"""


def test_pyrender_first_then_gltex_gl_in_a_fresh_process(tmp_path):
    """In a new process: importing gltex's thumbnail modules sets no PYOPENGL_PLATFORM and
    imports neither PyOpenGL nor pyrender; a thumbnail sets it (egl) on first use; gltex's
    moderngl context created afterwards renders the checker where cv2 projects it."""
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    run = subprocess.run([sys.executable, "-c", PYRENDER_FIRST, str(tmp_path)], cwd=ROOT,
                         env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0 and run.stdout.strip() == "ok", run.stderr[-3000:]


def test_write_outputs_thumbnail_is_the_exported_glb(tmp_path):
    """write_outputs draws model_thumbnail.png from the in-memory model (gltex's renderer,
    framing the building with the caller's up direction) and writes it atomically (no
    temporary left); pyrender's render of the model.glb it wrote, read back by trimesh, is
    the same picture but at edges: 98.9 % of the pixels within 2 levels (measured; 99.7 %
    at 512 px), and every pixel further off within a pixel of an edge of pyrender's
    picture (2 x 2 supersampling against pyrender's 4x multisampling)."""
    from PIL import Image

    from gltex.texturing.output import write_outputs
    from gltex.texturing.pipeline import TextureResult
    from gltex.thumbnail import render_thumbnail

    paths = write_outputs(TextureResult(building_on_ground(), {}), tmp_path,
                          thumbnail_size=128, up=(0.0, 0.0, 1.0))
    png = np.asarray(Image.open(paths["thumbnail"]).convert("RGB"))
    assert png.shape == (96, 128, 3)
    reference = render_thumbnail(paths["glb"], size=128, up=(0.0, 0.0, 1.0))
    diff = np.abs(png.astype(int) - reference.astype(int)).max(-1)
    assert np.mean(diff <= 2) >= 0.985
    gradient = cv2.morphologyEx(reference, cv2.MORPH_GRADIENT, np.ones((3, 3), np.uint8))
    edges = cv2.dilate((gradient.max(-1) > 16).astype(np.uint8), np.ones((3, 3), np.uint8))
    assert not ((diff > 2) & (edges == 0)).any()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.glb", "model.json",
                                                         "model_thumbnail.png"]
