"""Locate and read the GLSL sources.

In a source checkout the shaders sit at the repository top level (``shaders/``); an
installed wheel carries them as ``gltex/shaders/``. ``GLTEX_SHADER_DIR`` overrides both.
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from gltex.errors import GLError

_PACKAGE_DIR = Path(__file__).resolve().parent.parent  # .../gltex


@lru_cache(maxsize=None)
def shader_dir() -> Path:
    """The directory holding the ``.vert``/``.frag``/``.comp``/``.glsl`` files."""
    override = os.environ.get("GLTEX_SHADER_DIR")
    candidates = ([Path(override)] if override else []) + [
        _PACKAGE_DIR / "shaders",          # installed wheel
        _PACKAGE_DIR.parent / "shaders",   # source checkout / editable install
    ]
    for path in candidates:
        if path.is_dir() and any(path.glob("*.vert")):
            return path
    raise GLError("gltex shaders not found; looked in " + ", ".join(map(str, candidates)))


def shader_path(filename: str) -> Path:
    """Full path of one shader file, e.g. ``shader_path("label.frag")``."""
    path = shader_dir() / filename
    if not path.is_file():
        raise GLError(f"shader file {filename} not found in {shader_dir()}")
    return path


def read_shader(filename: str) -> str:
    return shader_path(filename).read_text(encoding="utf-8")
