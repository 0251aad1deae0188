"""Thumbnails of an exported model: what to frame, from where, and the PNG.

Two renderers draw the same picture. ``render_thumbnail`` reads a written ``.glb`` back
(trimesh) and draws it with pyrender (``gltex.render.preview``): what a user's viewer shows,
used by the service's thumbnail job and previews of any .glb. ``render_model_thumbnail``
draws the in-memory model with gltex's own renderer (``gltex.render.textured``), for the
thumbnail every texturing run writes (``write_model_thumbnail``, from
``gltex.texturing.output``): it skips pyrender's imports, decoding the pages again and a
second GL context (1.23 s -> 0.19-0.37 s on Sceaux). The two agree but at edge pixels
(``tests/test_thumbnail.py``).

Up
    The up direction is the one the glb states (``asset.extras.gltex.up``: the scene's
    ``Scene.up``, estimated from the cameras when the model is not georeferenced), unless the
    caller gives another: a model whose world has up along -Z (Sceaux) stands upright.

Framing
    A textured building usually stands on a ground patch much larger than itself (the sample's
    ground is a 70 m square around a 15 m building). The façade kinds do not single the ground
    out (gltex.facades calls any upward-facing plane a "roof"), so what to show is found from
    the geometry and the up direction: the *walls* (faces with |normal . up| < sin 30 deg, the
    threshold of gltex.facades) give the footprint (area-weighted 0.5 and 99.5 percentiles of
    their corners along two horizontal axes); the points shown are the wall corners (moved into
    the footprint) and the corners of every other triangle lying wholly over it (roofs, the
    ground between the walls). A model with almost no wall area (terrain, a flat roof scan:
    walls under 1 % of the area) is shown whole. The camera looks from a three-quarter view and
    stands as close as lets every such point into the picture, FRAME_MARGIN to spare.

Unseen texels (alpha < 128) are shown neutral grey, pages larger than twice the thumbnail are
reduced first (area averaging), and the background is light grey. PNGs are written
atomically (gltex.io.atomic).
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from gltex.camera import Camera, Intrinsics, Pose
from gltex.facades import WALL_MAX_UP
from gltex.render.preview import PreviewModel, load_preview, render_preview
from gltex.texturing.holes import ALPHA_MASK, rgb32, texels32
from gltex.up import horizontal_frame  # east, north, up (re-exported here)

BACKGROUND = (236, 239, 243)
UNSEEN_GREY = (150, 150, 150)
PREVIEW_ROWS = 256  # texture rows greyed at a time (preview_texture)
MIN_WALL_SHARE = 0.01    # walls below this share of the area: frame the whole model
FOOTPRINT_QUANTILE = 0.005
FRAME_MARGIN = 0.05      # fraction of the picture's half-size left free at the tightest side


def _weighted_quantiles(values: np.ndarray, weights: np.ndarray, qs) -> np.ndarray:
    order = np.argsort(values, kind="stable")
    cum = np.cumsum(weights[order])
    cum /= cum[-1]
    return np.array([values[order][min(np.searchsorted(cum, q), len(values) - 1)]
                     for q in qs])


def focus_points(triangles: np.ndarray, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """(k, 3) world points a thumbnail must show (see the module docstring): the corners of
    the walls, moved into the footprint, and of every other triangle lying wholly over it.

    triangles (m, 3, 3) world coordinates (metres) of every triangle's corners.
    """
    frame = horizontal_frame(up)
    tri = np.asarray(triangles, np.float64)
    ref = tri.reshape(-1, 3).mean(0)  # float64 offsets before any products
    local = (tri - ref) @ frame.T     # (m, 3, 3) east, north, height
    cross = np.cross(local[:, 1] - local[:, 0], local[:, 2] - local[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    safe = np.where(area > 0, 2 * area, 1.0)
    wall = (area > 0) & (np.abs(cross[:, 2] / safe) < WALL_MAX_UP)
    if not wall.any() or area[wall].sum() < MIN_WALL_SHARE * area.sum():
        return tri.reshape(-1, 3)
    corners = local[wall].reshape(-1, 3)
    weights = np.repeat(area[wall] / 3, 3)
    q = (FOOTPRINT_QUANTILE, 1 - FOOTPRINT_QUANTILE)
    (e0, e1), (n0, n1) = (_weighted_quantiles(corners[:, k], weights, q) for k in (0, 1))
    lo, hi = np.array([e0, n0]), np.array([e1, n1])
    tol = 1e-6 * max(1.0, float(np.abs(hi - lo).max()))
    inside = np.all((local[..., :2] >= lo - tol) & (local[..., :2] <= hi + tol), axis=(1, 2))
    points = np.concatenate([np.column_stack([np.clip(corners[:, :2], lo, hi), corners[:, 2]]),
                             local[inside & ~wall].reshape(-1, 3)])
    return points @ frame + ref


def three_quarter_camera(points: np.ndarray, size: tuple[int, int] = (800, 600), *,
                         up=(0.0, 0.0, 1.0), azimuth_deg: float = -35.0,
                         elevation_deg: float = 25.0, fov_deg: float = 45.0) -> Camera:
    """A pinhole camera (``fov_deg`` across the width, principal point in the middle) with a
    three-quarter view of ``points`` (n, 3) world coordinates in metres: looking down
    ``elevation_deg`` below the horizon, from the side ``azimuth_deg`` from -north towards
    east (in ``horizontal_frame(up)``), placed where every point is inside the picture with
    FRAME_MARGIN to spare on the tightest axis and the points' extremes centred.

    The placement is exact: in the camera's axes (x right, y down, z ahead), a point (X, Y, Z)
    seen from (cx, cy, -d) is inside when |X - cx| <= t (Z + d) with t the half-width over f,
    so d = (max(X - t Z) - min(X + t Z)) / 2t and cx the middle of the two, likewise in y.
    """
    points = np.asarray(points, np.float64)
    ref = (points.min(0) + points.max(0)) / 2
    east, north, up_ = horizontal_frame(up)
    a, e = np.radians(azimuth_deg), np.radians(elevation_deg)
    direction = (np.sin(a) * east - np.cos(a) * north) * np.cos(e) + np.sin(e) * up_
    w, h = size
    f = 0.5 * w / np.tan(np.radians(fov_deg) / 2)
    R = Pose.look_at(ref + direction, ref, up_).R
    rel = (points - ref) @ R.T  # camera axes
    place, distance = np.zeros(2), 0.0
    for axis, half in ((0, w), (1, h)):
        t = (1 - FRAME_MARGIN) * 0.5 * half / f
        high = float(np.max(rel[:, axis] - t * rel[:, 2]))
        low = float(np.min(rel[:, axis] + t * rel[:, 2]))
        place[axis] = (high + low) / 2
        distance = max(distance, (high - low) / (2 * t))
    if distance <= 0:  # a single point: stand 1 m away
        distance = 1.0
    centre = ref + R.T @ np.array([place[0], place[1], -distance])
    pose = Pose.from_center(R, centre)
    return Camera(Intrinsics(w, h, f, f, (w - 1) / 2, (h - 1) / 2), pose, "thumbnail")


def thumbnail_size(width: int) -> tuple[int, int]:
    """(width, height) of a thumbnail ``width`` px wide: 4:3."""
    return int(width), max(1, int(width) * 3 // 4)


def default_camera(model, width: int, *, up=None, azimuth_deg: float = -35.0,
                   elevation_deg: float = 25.0) -> Camera:
    """The three-quarter view framing ``focus_points`` of a ``PreviewModel`` or a
    ``TexturedModel`` (``up``: the caller's up direction, default the model's, which its
    glb states)."""
    up = model.up if up is None else up
    return three_quarter_camera(focus_points(model.triangles, up), thumbnail_size(width), up=up,
                                azimuth_deg=azimuth_deg, elevation_deg=elevation_deg)


def preview_texture(texture: np.ndarray, limit: int) -> np.ndarray:
    """A texture page (h, w, 4) uint8 for previews: unseen texels (alpha < 128) grey, and
    reduced by an integer factor (area averaging) until neither side exceeds ``limit``
    texels (UVs are page fractions, so they stay valid)."""
    texels = texels32(np.ascontiguousarray(texture))
    out = np.empty_like(texels)
    grey = rgb32(UNSEEN_GREY)
    for r in range(0, len(texels), PREVIEW_ROWS):  # in bands: no page-sized temporaries
        band = texels[r:r + PREVIEW_ROWS]
        # alpha < 128 exactly when the 32-bit texel is below 128 << 24
        np.copyto(out[r:r + PREVIEW_ROWS], np.where(band < np.uint32(128 << 24),
                                                     (band & ALPHA_MASK) | grey, band))
    t = out.view(np.uint8).reshape(texture.shape)
    h, w = t.shape[:2]
    factor = -(-max(h, w) // max(1, limit))  # ceil
    if factor > 1:
        t = cv2.resize(t, (max(1, w // factor), max(1, h // factor)),
                       interpolation=cv2.INTER_AREA)
    return t


def _opaque_preview(texture: np.ndarray, limit: int) -> np.ndarray:
    """(h, w, 4) uint8: ``preview_texture`` of a page with every alpha 255 (nothing is cut
    out or blended)."""
    if texture.shape[2] == 3:
        texture = np.concatenate([texture, np.full(texture.shape[:2] + (1,), 255, np.uint8)], 2)
    t = preview_texture(texture, limit)
    t[..., 3] = 255
    return t


def render_thumbnail(model, camera: Camera | None = None, *, size: int = 512, up=None,
                     device_index: int | None = None) -> np.ndarray:
    """(h, w, 3) uint8 RGB thumbnail of a ``PreviewModel`` (or the path of a .glb): seen by
    ``camera``, or ``default_camera`` ``size`` px wide (4:3), over BACKGROUND."""
    if not isinstance(model, PreviewModel):
        model = load_preview(model)
    if camera is None:
        camera = default_camera(model, size, up=up)
    limit = 2 * max(camera.intrinsics.width, camera.intrinsics.height)
    shown = model.with_textures(lambda t: _opaque_preview(t, limit))
    return render_preview(shown, camera, background=BACKGROUND, device_index=device_index)


def render_model_thumbnail(model, camera: Camera | None = None, *, gl=None, size: int = 512,
                           up=None) -> np.ndarray:
    """(h, w, 3) uint8 RGB thumbnail of an in-memory ``TexturedModel`` (gltex.texturing.model)
    as its .glb shows it, drawn by gltex's own renderer (``gltex.render.textured``) in
    ``gl`` (default: the process GLContext) instead of reading the .glb back through
    trimesh and pyrender: the same framing (``default_camera``'s, with ``up``, default the
    model's), unseen texels UNSEEN_GREY, untextured faces the glb's untextured grey, over
    BACKGROUND; flat, textures trilinear as pyrender samples them; antialiased by 2 x 2
    supersampling where pyrender uses 4x multisampling, so only edge pixels differ
    (tests/test_thumbnail.py measures it). It skips pyrender's and PyOpenGL's imports,
    decoding the PNG pages and a second GL context: 1.23 s -> 0.19-0.37 s on Sceaux.
    """
    from gltex.export.gltf import UNTEXTURED_COLOR
    from gltex.gl import get_context
    from gltex.render.textured import TexturedScene

    gl = gl or get_context()
    if camera is None:
        camera = default_camera(model, size, up=up)
    limit = 2 * max(camera.intrinsics.width, camera.intrinsics.height)
    textures = [_opaque_preview(t, limit)[..., :3] for t in model.textures]
    origin = np.asarray(model.origin, np.float64)
    with TexturedScene(gl, model.vertices - origin, model.faces, model.face_uvs, textures,
                       origin=origin, face_texture=model.face_texture,
                       flat_color=tuple(UNTEXTURED_COLOR[:3])) as scene:
        out = scene.render(camera, supersample=2, outputs=("rgb", "alpha"), dtype=np.float32)
    background = np.asarray(BACKGROUND, np.float32) / np.float32(255.0)
    rgb = out.rgb + (1.0 - out.alpha[..., None]) * background  # rgb is over black
    return np.clip(np.rint(rgb * 255.0), 0, 255).astype(np.uint8)


def write_model_thumbnail(model, png_path: str | Path, *, gl=None, size: int = 512,
                          up=None) -> Path:
    """Render the thumbnail of an in-memory ``TexturedModel`` (``render_model_thumbnail``)
    and write it, atomically, as an RGB PNG at ``png_path``; returns ``png_path``."""
    from gltex.io.atomic import atomic_write_bytes

    rgb = render_model_thumbnail(model, gl=gl, size=size, up=up)
    return atomic_write_bytes(png_path, encode_rgb_png(rgb))


def encode_rgb_png(rgb: np.ndarray) -> bytes:
    """PNG bytes of an (h, w, 3) uint8 image (gltex's PNG encoder, opaque alpha)."""
    from gltex.export.atomic import encode_png

    rgba = np.concatenate([rgb, np.full(rgb.shape[:2] + (1,), 255, np.uint8)], axis=2)
    return encode_png(rgba)
