"""Projective texturing: façade mode (rectified textures) and atlas mode."""

from gltex.texture.model import TexturedModel

__all__ = ["TexturedModel"]
