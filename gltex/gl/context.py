"""The process's headless OpenGL context (moderngl through EGL).

Everything that touches GL goes through one ``GLContext``: it creates the context, picks
the EGL device, reports the renderer and compiles shader programs by name (cached per
context). Without a GPU, Mesa's llvmpipe serves the same GL 4.5 API.
"""

from __future__ import annotations

import os
import re
import threading
from typing import TYPE_CHECKING

from gltex.errors import GLError, ShaderError
from gltex.gl.shaders import read_shader, shader_path

if TYPE_CHECKING:  # numpy is imported where arrays are made: `gltex --help` stays light
    import numpy as np

ENV_DEVICE = "GLTEX_EGL_DEVICE"
_STAGES = {".vert": "vertex_shader", ".frag": "fragment_shader", ".geom": "geometry_shader"}

MISSING_EGL_HELP = (
    "could not create a headless OpenGL context through EGL. gltex needs the EGL and "
    "Mesa GL libraries: on Debian/Ubuntu `apt install libegl1 libgl1-mesa-dri` "
    "(a GPU driver's EGL works too). Underlying error: {err}"
)


class GLContext:
    """Owns one moderngl context created headless through EGL.

    ``device_index`` picks an EGL device on multi-GPU machines (default: the
    ``GLTEX_EGL_DEVICE`` environment variable, else 0).
    """

    def __init__(self, device_index: int | None = None):
        import moderngl

        if device_index is None:
            env = os.environ.get(ENV_DEVICE)
            try:
                device_index = int(env) if env else 0
            except ValueError:
                raise GLError(f"{ENV_DEVICE} must be an integer device index, got {env!r}")
        self.device_index = device_index
        try:
            self.ctx = moderngl.create_context(
                standalone=True, backend="egl", require=430, device_index=device_index)
        except Exception as err:  # glcontext raises plain Exceptions with terse messages
            if "device index" in str(err):
                raise GLError(f"EGL device {device_index} (option or {ENV_DEVICE}) does not "
                              f"exist: {err}") from err
            raise GLError(MISSING_EGL_HELP.format(err=err)) from err
        self._programs: dict[tuple, object] = {}
        self._compute: dict[str, object] = {}
        self._default_fbo = None  # framebuffer 0, bound before releasing a bound one
        self._flush = None  # (vertex array, framebuffer, renderbuffer) of drop_released

    @property
    def renderer(self) -> str:
        """GL_RENDERER, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)' or 'NVIDIA H100/PCIe/SSE2'."""
        return self.ctx.info["GL_RENDERER"]

    @property
    def is_software(self) -> bool:
        return "llvmpipe" in self.renderer.lower() or "softpipe" in self.renderer.lower()

    def describe(self) -> str:
        return (f"{self.renderer} | {self.ctx.info['GL_VERSION']} | EGL device "
                f"{self.device_index}")

    def program(self, vertex: str, fragment: str | None = None, geometry: str | None = None,
                defines: dict[str, object] | None = None):
        """Compile (once per context) a program from shader files named in ``shaders/``.

        ``program("label.vert", "label.frag")``. ``defines`` become ``#define`` lines
        inserted after ``#version``; a line ``#include "name.glsl"`` is replaced by that
        file of ``shaders/`` (``_with_includes``). A compile error raises ShaderError
        naming the file and the line.
        """
        key = (vertex, fragment, geometry, tuple(sorted((defines or {}).items())))
        if key in self._programs:
            return self._programs[key]
        sources = {}
        for name in (vertex, fragment, geometry):
            if name is not None:
                stage = _STAGES[os.path.splitext(name)[1]]
                sources[stage] = (name, _with_defines(_with_includes(read_shader(name)),
                                                      defines))
        try:
            prog = self.ctx.program(**{stage: src for stage, (_, src) in sources.items()})
        except Exception as err:
            raise _shader_error(err, sources, defines) from err
        self._programs[key] = prog
        return prog

    def compute(self, name: str, defines: dict[str, object] | None = None):
        """Compile (once per context) a compute shader ``shaders/<name>``."""
        key = name + repr(sorted((defines or {}).items()))
        if key not in self._compute:
            src = _with_defines(_with_includes(read_shader(name)), defines)
            try:
                self._compute[key] = self.ctx.compute_shader(src)
            except Exception as err:
                raise _shader_error(err, {"compute_shader": (name, src)}, defines) from err
        return self._compute[key]

    def release_framebuffer(self, fbo) -> None:
        """Release ``fbo``, binding the default framebuffer first when it is the bound one.

        moderngl remembers the last framebuffer ``use()``d and binds it back after every
        framebuffer creation, read and clear; released while bound, that is a deleted name
        and each of those calls leaves GL_INVALID_OPERATION (until some live framebuffer
        is used)."""
        if self.ctx.fbo is fbo:
            if self._default_fbo is None:
                self._default_fbo = self.ctx.detect_framebuffer(0)
            self._default_fbo.use()
        fbo.release()

    def drop_released(self) -> None:
        """Let the driver free the memory of textures and framebuffers just released.

        Mesa keeps the last draw's sampler views and framebuffer state, and with them
        the storage of a deleted texture that draw sampled (llvmpipe: host memory), until
        the next draw validates the state: the photo layers of a finished resampling pass
        (430 MB on Sceaux) stayed resident to the end of the run. One full-screen triangle drawn
        into a 1 x 1 framebuffer with no texture bound replaces that state."""
        import moderngl

        ctx = self.ctx
        if self._flush is None:
            prog = self.program("fullscreen.vert", "flush.frag")
            target = ctx.renderbuffer((1, 1), 4)
            self._flush = (ctx.vertex_array(prog, []),
                           ctx.framebuffer(color_attachments=[target]), target)
        vao, fbo, _ = self._flush
        bound = ctx.fbo
        fbo.use()
        vao.render(moderngl.TRIANGLES, vertices=3)
        ctx.finish()  # llvmpipe: the scenes still binned hold their textures until done
        if bound is not None and bound is not fbo:
            bound.use()

    def release(self) -> None:
        if self._flush is not None:
            for obj in self._flush:
                obj.release()
            self._flush = None
        for prog in self._programs.values():
            prog.release()
        self._programs.clear()
        self._compute.clear()
        self.ctx.release()


def read_attachment(fbo, attachment: int, shape: tuple[int, ...], dtype,
                    viewport: tuple[int, int, int, int] | None = None) -> np.ndarray:
    """A framebuffer attachment read straight into a new writable array of ``shape``
    ((h, w) or (h, w, components)) and ``dtype`` (uint8, uint32 or float32; row 0 = the
    framebuffer's row 0), for ``viewport`` (x, y, w, h; default the whole attachment):
    one copy out of GL instead of bytes and then an array copy of them."""
    import numpy as np

    dt = np.dtype(dtype)
    out = np.empty(shape, dt)
    components = shape[2] if len(shape) == 3 else 1
    code = {np.dtype(np.uint8): "f1", np.dtype(np.uint32): "u4",
            np.dtype(np.float32): "f4"}[dt]
    fbo.read_into(out, viewport=viewport, components=components, attachment=attachment,
                  dtype=code)
    return out


_INCLUDE = re.compile(r'^\s*#include\s+"([^"]+)"\s*$')


def _with_includes(source: str) -> str:
    """Replace each ``#include "name.glsl"`` line by the text of that shader file (one
    level, no nesting), with ``#line`` directives so that compile errors after it keep
    the including file's line numbers (inside it, the included file's)."""
    lines = source.split("\n")
    if not any(_INCLUDE.match(line) for line in lines):
        return source
    out = []
    for number, line in enumerate(lines, start=1):
        m = _INCLUDE.match(line)
        if m:
            out += ["#line 1", read_shader(m.group(1)).rstrip("\n"), f"#line {number + 1}"]
        else:
            out.append(line)
    return "\n".join(out)


def _with_defines(source: str, defines: dict[str, object] | None) -> str:
    """Insert ``#define`` lines after ``#version`` and a ``#line`` so errors keep file lines."""
    if not defines:
        return source
    lines = source.split("\n")
    if not lines[0].startswith("#version"):
        raise ShaderError("shader must start with a #version line to take defines")
    extra = [f"#define {k} {v}" for k, v in defines.items()]
    return "\n".join([lines[0], *extra, "#line 2", *lines[1:]])


_LINE_PATTERNS = (re.compile(r"^\s*\d+:(\d+)\(\d+\)"),   # Mesa: 0:12(5): error: ...
                  re.compile(r"^\s*ERROR:\s*\d+:(\d+)"),  # NVIDIA/AMD: ERROR: 0:12: ...
                  re.compile(r"^\s*\d+\((\d+)\)\s*:"))    # NVIDIA: 0(12) : error ...


def _shader_error(err: Exception, sources: dict, defines) -> ShaderError:
    """Turn moderngl's compile/link message into one that names shader file and line."""
    text = str(err)
    stage_names = {"vertex_shader": "vertex_shader", "fragment_shader": "fragment_shader",
                   "geometry_shader": "geometry_shader", "compute_shader": "compute_shader"}
    culprit = None
    for stage, (name, _) in sources.items():
        if stage_names[stage] in text or len(sources) == 1:
            culprit = name
    if culprit is None:
        culprit = " + ".join(name for name, _ in sources.values())
    where = []
    for line in text.splitlines():
        for pat in _LINE_PATTERNS:
            m = pat.match(line)
            if m:
                where.append(f"{shader_path(culprit.split(' + ')[0])}:{m.group(1)}: "
                             f"{line.strip()}")
                break
    detail = "\n".join(where) if where else text
    return ShaderError(f"shader {culprit} failed to compile/link:\n{detail}")


_shared: GLContext | None = None
_lock = threading.Lock()


def get_context(device_index: int | None = None) -> GLContext:
    """The process-wide GLContext, created on first use."""
    global _shared
    with _lock:
        if _shared is None:
            _shared = GLContext(device_index)
        return _shared
