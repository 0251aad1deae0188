"""GPU visibility: per-camera label/depth buffers and the products reduced from them."""

from gltex.visibility.buffers import CameraBuffers, LabelDepthRenderer
from gltex.visibility.culling import CullingOptions, candidate_mask, face_geometry
from gltex.visibility.products import Visibility, compute_visibility

__all__ = ["CameraBuffers", "LabelDepthRenderer", "CullingOptions", "candidate_mask",
           "face_geometry", "Visibility", "compute_visibility"]
