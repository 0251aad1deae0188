"""GPU visibility: per-camera label/depth buffers and the products reduced from them."""

from gltex.visibility.buffers import CameraBuffers, LabelDepthRenderer

__all__ = ["CameraBuffers", "LabelDepthRenderer"]
