"""The GL context object: renderer report, shader loading by name, compile errors."""

from __future__ import annotations

import pytest

from gltex.errors import ShaderError
from gltex.gl import shaders as shader_module


def test_renderer_is_reported(gl):
    assert gl.renderer
    assert gl.ctx.version_code >= 430
    assert str(gl.device_index) in gl.describe()


def test_programs_are_cached_per_context(gl):
    a = gl.program("label_depth.vert", "label_depth.frag")
    b = gl.program("label_depth.vert", "label_depth.frag")
    assert a is b


def test_compile_error_names_file_and_line(gl, tmp_path, monkeypatch):
    (tmp_path / "broken.vert").write_text(
        "#version 430\nin vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n")
    (tmp_path / "broken.frag").write_text(
        "#version 430\nout vec4 c;\nvoid main() {\n    c = vec4(1.0) + undefined_name;\n}\n")
    monkeypatch.setenv("GLTEX_SHADER_DIR", str(tmp_path))
    shader_module.shader_dir.cache_clear()
    try:
        with pytest.raises(ShaderError) as err:
            gl.program("broken.vert", "broken.frag")
    finally:
        monkeypatch.delenv("GLTEX_SHADER_DIR")
        shader_module.shader_dir.cache_clear()
    message = str(err.value)
    assert "broken.frag:4" in message and "undefined_name" in message


def test_missing_shader_is_named(gl):
    from gltex.errors import GLError

    with pytest.raises(GLError, match="nope.frag"):
        gl.program("label_depth.vert", "nope.frag")


def test_bad_device_index_is_explained():
    from gltex.errors import GLError
    from gltex.gl.context import GLContext

    with pytest.raises(GLError, match="EGL device 99"):
        GLContext(device_index=99)


def test_missing_egl_library_gives_the_install_hint():
    import subprocess
    import sys

    code = ("from gltex.gl.context import GLContext\n"
            "try:\n    GLContext()\nexcept Exception as e:\n    print(e)\n")
    import os

    env = dict(os.environ, GLCONTEXT_LINUX_LIBEGL="/nonexistent/libEGL.so.1")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert "libegl1 libgl1-mesa-dri" in out.stdout
