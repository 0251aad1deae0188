"""Previews of an exported model: the .glb read back through trimesh, drawn by pyrender.

This is the one module that imports pyrender. A preview is made from the file a user gets
(``model.glb``), read by a standard glTF reader (``trimesh.load(..., force="scene")``) and drawn
by a standard renderer (pyrender's ``OffscreenRenderer`` on its EGL platform), so every preview
also shows that the export loads and renders outside gltex. What to look at and from where is
decided in ``gltex.thumbnail``; this module loads, converts frames and renders.

Frames
    The .glb is Y-up (gltex.export.gltf): its root node rotates gltex's world so that the
    world's up (``asset.extras.gltex.up``, +Z for a georeferenced model) becomes glTF's +Y
    (``gltex.export.gltf.root_rotation``), and the model node carries the float64 ``origin`` as
    its translation (POSITION is float32 relative to it). trimesh composes the two into one
    float64 4x4 per geometry, giving glTF coordinates; ``gltex.mesh.gltf_to_world`` takes them
    back to the levelled world and the inverse of ``gltex.up.level_rotation(up)`` (none for
    +Z) to the world frame, so a ``PreviewModel`` holds float64 world coordinates, as the
    input mesh had them (exactly for +Z, to float64 rounding otherwise), and ``up`` says
    which way is up in them.
    pyrender uploads float32 positions and matrices, so everything handed to it is expressed
    relative to a float64 ``centre`` (by default the camera centre): offsets of a few hundred metres
    keep sub-millimetre precision where absolute UTM coordinates (6.9e6 m) would lose half a
    metre.

Cameras
    gltex cameras are OpenCV's (``x_cam = R @ X + t``; looking along +z, x right, y down; the
    centre of the top-left pixel is (0, 0)). pyrender's camera node is a camera-to-world pose in
    OpenGL's camera frame (looking along -z, x right, y up); its ``IntrinsicsCamera`` puts a
    point at window x = fx * X / -Z + cx, measured from the left edge of the image, where pixel
    centres sit at half-integers, and pyrender returns the colour image rows top first. So the
    crossing is ``opengl_camera_pose`` (flip the camera's y and z axes) and
    ``pyrender_intrinsics`` (cx + 0.5, cy + 0.5); tests compare rendered pixels with
    ``cv2.projectPoints``. Lens distortion is not modelled (preview cameras are pinholes).

Shading
    ``RenderFlags.FLAT``: a pixel is the material's base colour factor times its texture, with
    no lighting (the model's textures are photographs, written as KHR_materials_unlit). Colours
    come out as they are in the texture: no sRGB conversion in pyrender's flat shader, 8-bit
    framebuffer, 4x multisampling at triangle edges. Textures are taken as given, uploaded as
    RGBA (see ``_rgba``): pyrender blends any texture with an alpha below 255, so the caller
    prepares opaque preview pages (gltex.thumbnail greys unseen texels); samplers clamp to the
    edge as the glb's sampler says.

GL contexts
    pyrender picks its platform from ``PYOPENGL_PLATFORM``, read when PyOpenGL is first
    imported: ``_import_pyrender`` sets it to "egl" when unset (on first use, not at import of
    any gltex module) and refuses another value. pyrender's EGL context lives beside gltex's
    moderngl context (gltex.gl) in the same process and on the same EGLDisplay (one handle per
    EGL device and process), which has two consequences, both handled here:

    - pyrender leaves its context current after rendering (its ``make_uncurrent`` does
      nothing), and moderngl does not make its own current again before each call: moderngl
      objects made earlier then silently read back zeros (measured: a texture read gave zeros,
      a draw GL_INVALID_OPERATION). Every pyrender call runs inside ``_egl_context_kept``,
      which puts back whatever EGL context, display and surfaces were current in the thread.
    - pyrender's ``delete()`` calls ``eglTerminate`` on the display, which would end gltex's
      context too. The renderer is therefore created once per process and EGL device, and its
      platform destroys only its own context.

    Measured with pyrender 0.1.45, PyOpenGL 3.1.0 and Mesa 22.3.6 llvmpipe (EGL device 0, no
    X display): no ``EGL_PLATFORM`` setting is needed; llvmpipe gives the OpenGL 4.1 core
    context pyrender asks for.
"""

from __future__ import annotations

import io
import os
import threading
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gltex.camera import Camera, Intrinsics, Pose
from gltex.errors import GLError, InputError

PLATFORM_ENV = "PYOPENGL_PLATFORM"

# OpenCV camera axes (x right, y down, z ahead) -> OpenGL camera axes (x right, y up, z behind)
CV_TO_GL = np.diag([1.0, -1.0, -1.0])


@dataclass(eq=False)
class PreviewMesh:
    """One glTF primitive read back: float64 world geometry and what colours it.

    vertices (n, 3) float64 world coordinates; faces (m, 3) int64; uv (n, 2) float64 in
    trimesh's convention ((0, 0) bottom-left of the image; pyrender flips images on upload to
    match) or None; texture (h, w, 3 or 4) uint8, row 0 at the top, or None; colour (4,) float
    base colour factor in [0, 1].
    """

    vertices: np.ndarray
    faces: np.ndarray
    uv: np.ndarray | None = None
    texture: np.ndarray | None = None
    colour: np.ndarray = field(default_factory=lambda: np.ones(4))


@dataclass(eq=False)
class PreviewModel:
    """A .glb as a preview sees it: its meshes in world coordinates, and the gltex extras
    (``asset.extras.gltex``: up axis, origin, ...; empty for a .glb gltex did not write)."""

    meshes: list[PreviewMesh]
    extras: dict = field(default_factory=dict)
    path: Path | None = None

    @property
    def vertices(self) -> np.ndarray:
        """(n, 3) float64 world coordinates of every mesh, concatenated."""
        parts = [m.vertices for m in self.meshes]
        return np.concatenate(parts) if parts else np.zeros((0, 3))

    @property
    def triangles(self) -> np.ndarray:
        """(m, 3, 3) float64 world coordinates of every triangle's corners."""
        parts = [m.vertices[m.faces] for m in self.meshes]
        return np.concatenate(parts) if parts else np.zeros((0, 3, 3))

    @property
    def up(self) -> np.ndarray:
        """The world's up direction the glb states: ``extras["up"]`` (a vector) or
        ``extras["up_axis"]`` ("X", "Y" or "Z"); Z when it says neither or neither is valid."""
        axes = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}
        up = self.extras.get("up", axes.get(str(self.extras.get("up_axis", "Z")).upper()))
        try:
            up = np.asarray(up, np.float64).reshape(3)
        except (TypeError, ValueError):
            up = np.zeros(3)
        norm = float(np.linalg.norm(up))
        return up / norm if np.isfinite(norm) and norm > 0 else np.array(axes["Z"])

    def with_textures(self, convert) -> "PreviewModel":
        """The same model with every texture replaced by ``convert(texture)``."""
        meshes = [PreviewMesh(m.vertices, m.faces, m.uv,
                              None if m.texture is None else convert(m.texture), m.colour)
                  for m in self.meshes]
        return PreviewModel(meshes, self.extras, self.path)


# --- reading the export back -----------------------------------------------------------

def load_preview(path: str | Path) -> PreviewModel:
    """Read a .glb with trimesh (every node transform applied, in float64) into world
    coordinates. InputError naming ``path`` when it is not a readable glTF binary."""
    import trimesh

    from gltex.export.gltf import unpack_glb
    from gltex.mesh import gltf_to_world

    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as err:
        raise InputError(f"cannot read the model: {err.strerror}", path) from err
    gltf, _ = unpack_glb(data, path)
    try:
        scene = trimesh.load(io.BytesIO(data), file_type="glb", force="scene")
    except Exception as err:  # trimesh raises anything from KeyError to ValueError
        raise InputError(f"trimesh cannot read the .glb: {err}", path) from err
    extras = gltf.get("asset", {}).get("extras", {}).get("gltex", {})
    extras = extras if isinstance(extras, dict) else {}
    unlevel = _unlevel(PreviewModel([], extras).up) if "up" in extras else None
    meshes = []
    for node in scene.graph.nodes_geometry:
        transform, name = scene.graph[node]
        geom = scene.geometry[name]
        if not isinstance(geom, trimesh.Trimesh) or len(geom.faces) == 0:
            continue  # points and lines are not part of a gltex export
        local = np.asarray(geom.vertices, np.float64)
        gl_frame = local @ np.asarray(transform[:3, :3]).T + np.asarray(transform[:3, 3])
        world = gltf_to_world(gl_frame)
        if unlevel is not None:
            world = world @ unlevel.T
        meshes.append(PreviewMesh(world, np.asarray(geom.faces, np.int64), *_colouring(geom)))
    if not meshes:
        raise InputError("the .glb holds no triangles", path)
    return PreviewModel(meshes, extras, path)


def _unlevel(up) -> np.ndarray | None:
    """(3, 3) rotation from the levelled world the glb's root node gives back to the world
    frame (the inverse of ``gltex.up.level_rotation(up)``); None for up = +Z (nothing to do)."""
    from gltex.up import level_rotation

    L = level_rotation(up)
    return None if np.array_equal(L, np.eye(3)) else L.T


def _colouring(geom) -> tuple:
    """(uv, texture, colour) of a trimesh geometry's glTF material."""
    visual = geom.visual
    material = getattr(visual, "material", None)
    colour = getattr(material, "baseColorFactor", None)
    colour = np.ones(4) if colour is None else np.asarray(colour, np.float64)
    if colour.max() > 1.0:  # trimesh gives uint8 factors
        colour = colour / 255.0
    image = getattr(material, "baseColorTexture", None)
    uv = getattr(visual, "uv", None)
    if image is None or uv is None:
        return None, None, colour
    mode = "RGBA" if "A" in image.mode else "RGB"
    texture = np.asarray(image if image.mode == mode else image.convert(mode))
    return np.asarray(uv, np.float64), texture, colour


# --- the one crossing from gltex's cameras to pyrender's ----------------------------------

def opengl_camera_pose(pose: Pose, centre=(0.0, 0.0, 0.0)) -> np.ndarray:
    """(4, 4) camera-to-world matrix in OpenGL's camera frame (pyrender's camera node pose)
    of an OpenCV ``cam_from_world`` pose, for world points expressed relative to ``centre``.

    Columns 0..2 are the OpenGL camera's x (right), y (up) and z (backwards) axes in world
    coordinates: the OpenCV camera's x, -y and -z rows of R; column 3 is ``C - centre``.
    """
    M = np.eye(4)
    M[:3, :3] = pose.R.T @ CV_TO_GL
    M[:3, 3] = pose.center - np.asarray(centre, np.float64)
    return M


def pyrender_intrinsics(intr: Intrinsics, znear: float, zfar: float):
    """pyrender.IntrinsicsCamera of an OpenCV pinhole: pyrender measures cx, cy from the image
    edge, pixel centres at half-integers, so they are OpenCV's plus half a pixel."""
    if intr.has_distortion:
        raise InputError("preview cameras are pinholes: lens distortion is not rendered")
    if not 0 < znear < zfar:
        raise InputError(f"need 0 < znear < zfar, got {znear}, {zfar}")
    pyrender = _import_pyrender()
    return pyrender.IntrinsicsCamera(intr.fx, intr.fy, intr.cx + 0.5, intr.cy + 0.5,
                                     znear=znear, zfar=zfar)


# --- rendering -------------------------------------------------------------------------

def render_preview(model: PreviewModel, camera: Camera, *, centre=None,
                   background=(255, 255, 255), device_index: int | None = None) -> np.ndarray:
    """(h, w, 3) uint8 RGB of ``model`` seen by ``camera`` (camera.intrinsics' size) over
    ``background`` (RGB 0..255), drawn flat by pyrender on EGL device ``device_index``
    (default: $GLTEX_EGL_DEVICE, else 0; the device of gltex's own GL context).

    ``centre``: the float64 world point subtracted before float32 upload (default: the
    camera centre, so the view matrix has no translation and what is near the camera, where
    precision shows, has small coordinates). GLError when pyrender or its EGL context fails.
    """
    pyrender = _import_pyrender()
    from gltex.render.textured import auto_near_far

    centre = camera.center if centre is None else np.asarray(centre, np.float64)
    znear, zfar = auto_near_far(model.vertices - centre, camera.pose.relative_to(centre))
    scene = pyrender.Scene(bg_color=[*(np.asarray(background, float) / 255.0), 1.0],
                           ambient_light=[1.0, 1.0, 1.0])
    # one pyrender mesh: its primitives draw in list order (a scene's meshes are a set, drawn
    # in hash order, which made depth ties where two primitives meet differ between runs)
    scene.add(pyrender.Mesh([_primitive(pyrender, mesh, centre) for mesh in model.meshes]))
    scene.add(pyrender_intrinsics(camera.intrinsics, znear, zfar),
              pose=opengl_camera_pose(camera.pose, centre))
    w, h = camera.intrinsics.width, camera.intrinsics.height
    if device_index is None:
        from gltex.gl.context import ENV_DEVICE

        device_index = int(os.environ.get(ENV_DEVICE) or 0)
    with _lock, _egl_context_kept():
        renderer = _renderer(pyrender, device_index)
        renderer.viewport_width, renderer.viewport_height = w, h
        try:
            colour, _ = renderer.render(scene, flags=pyrender.RenderFlags.FLAT)
        except Exception as err:
            raise GLError(f"pyrender failed to render a {w}x{h} preview: {err}") from err
    return np.ascontiguousarray(colour[..., :3])


def _primitive(pyrender, mesh: PreviewMesh, centre: np.ndarray):
    from OpenGL.GL import GL_CLAMP_TO_EDGE, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR

    positions = (mesh.vertices - centre).astype(np.float32)
    texture = None
    if mesh.texture is not None:
        sampler = pyrender.Sampler(magFilter=GL_LINEAR, minFilter=GL_LINEAR_MIPMAP_LINEAR,
                                   wrapS=GL_CLAMP_TO_EDGE, wrapT=GL_CLAMP_TO_EDGE)
        texture = pyrender.Texture(source=_rgba(mesh.texture), source_channels="RGBA",
                                   sampler=sampler)
    material = pyrender.MetallicRoughnessMaterial(
        baseColorFactor=np.asarray(mesh.colour, np.float64), baseColorTexture=texture,
        metallicFactor=0.0, roughnessFactor=1.0, doubleSided=True, alphaMode="OPAQUE")
    return pyrender.Primitive(positions=positions, indices=mesh.faces,
                              texcoord_0=None if texture is None else mesh.uv.astype(np.float32),
                              material=material)


def _rgba(texture: np.ndarray) -> np.ndarray:
    """(h, w, 4) uint8 contiguous: pyrender uploads textures with the default 4-byte row
    alignment, so an RGB page whose width is not a multiple of 4 would be sheared (measured:
    a 1023-texel-wide RGB page drew the ground with the building's bricks); RGBA rows are
    always aligned. Alpha is kept (pyrender blends a texture with any alpha below 255)."""
    if texture.shape[2] == 4:
        return np.ascontiguousarray(texture)
    return np.concatenate([texture, np.full(texture.shape[:2] + (1,), 255, np.uint8)], 2)


# --- pyrender, its platform and its context ---------------------------------------------

_lock = threading.Lock()
_renderers: dict[int, object] = {}


def _import_pyrender():
    """pyrender, imported on first use with PyOpenGL on EGL (PYOPENGL_PLATFORM=egl set here
    when unset; another value is refused, since gltex renders headless through EGL)."""
    platform = os.environ.setdefault(PLATFORM_ENV, "egl")
    if platform != "egl":
        raise GLError(f"previews render through EGL, but {PLATFORM_ENV}={platform!r}: unset "
                      f"it or set it to 'egl'")
    try:
        import pyrender
        # installs PyOpenGL's EGL platform, also when PyOpenGL was imported before (with
        # PYOPENGL_PLATFORM unset it would have picked GLX, and OpenGL.EGL would not load)
        import pyrender.platforms.egl  # noqa: F401
    except Exception as err:  # ImportError, or PyOpenGL failing to load libEGL
        raise GLError(f"pyrender (previews) could not be imported: {err}") from err
    return pyrender


@contextmanager
def _egl_context_kept():
    """Put back the EGL context (and its display and surfaces) current in this thread on
    entry, or none, whatever pyrender makes current inside."""
    from OpenGL import EGL

    display, context = EGL.eglGetCurrentDisplay(), EGL.eglGetCurrentContext()
    draw, read = EGL.eglGetCurrentSurface(EGL.EGL_DRAW), EGL.eglGetCurrentSurface(EGL.EGL_READ)
    try:
        yield
    finally:
        if _handle(context):
            ok = EGL.eglMakeCurrent(display, draw, read, context)
        else:  # nothing was current: release pyrender's context from this thread
            now = EGL.eglGetCurrentDisplay()
            ok = (not _handle(now) or EGL.eglMakeCurrent(now, EGL.EGL_NO_SURFACE,
                                                        EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT))
        if not ok:
            raise GLError(f"could not make the previous EGL context current again after a "
                          f"preview (EGL error 0x{EGL.eglGetError():x})")


def _handle(egl_object) -> int:
    """The address of an EGL handle as PyOpenGL returns it (0 for EGL_NO_*)."""
    import ctypes

    return ctypes.cast(egl_object, ctypes.c_void_p).value or 0


def _renderer(pyrender, device_index: int):
    """The process's OffscreenRenderer on EGL device ``device_index`` (created once; resized
    for each preview; never deleted, see the module docstring)."""
    if device_index not in _renderers:
        try:
            _renderers[device_index] = _offscreen_class(pyrender)(1, 1, device_index)
        except Exception as err:
            raise GLError(f"pyrender could not create an EGL context on device "
                          f"{device_index}: {err!r}") from err
    return _renderers[device_index]


def _offscreen_class(pyrender):
    """OffscreenRenderer on a given EGL device whose platform leaves the shared EGLDisplay
    initialised when it is deleted."""
    from pyrender.platforms import egl

    class SharedDisplayEGL(egl.EGLPlatform):
        def delete_context(self):
            from OpenGL.EGL import eglDestroyContext

            if self._egl_display is not None and self._egl_context is not None:
                eglDestroyContext(self._egl_display, self._egl_context)
            self._egl_context = self._egl_display = None  # no eglTerminate: display shared

    class DeviceOffscreenRenderer(pyrender.OffscreenRenderer):
        def __init__(self, width: int, height: int, device_index: int):
            self._device_index = device_index
            super().__init__(width, height)

        def _create(self):
            device = egl.get_device_by_index(self._device_index)
            self._platform = SharedDisplayEGL(self.viewport_width, self.viewport_height,
                                              device=device)
            self._platform.init_context()
            self._platform.make_current()
            self._renderer = pyrender.Renderer(self.viewport_width, self.viewport_height)

    return DeviceOffscreenRenderer
