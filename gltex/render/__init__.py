"""Rendering of textured models into real (distorted) photos.

``render_textured`` renders once; ``TexturedScene`` keeps a model on the GPU for many views.
"""

from gltex.render.textured import (OUTPUTS, RenderOutput, TexturedScene, auto_near_far,
                                   canvas_for, render_textured)

__all__ = ["OUTPUTS", "RenderOutput", "TexturedScene", "auto_near_far", "canvas_for",
           "render_textured"]
