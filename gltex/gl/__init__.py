"""Headless OpenGL: one context object per process, shaders loaded by name from shaders/."""

from gltex.gl.context import GLContext, get_context
from gltex.gl.shaders import shader_dir

__all__ = ["GLContext", "get_context", "shader_dir"]
