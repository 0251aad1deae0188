"""Render a textured mesh, unlit, into a panorama of a panoramic line camera
(gltex.panoramic): what ``TexturedScene.render`` is for pinhole photos, e.g. the render
an image registration matches a SWIR panorama against.

Inputs as ``gltex.render.textured`` (vertices absolute float64 world here, or a gltex
Mesh; faces (m, 3); uv (m, 3, 2) glTF per-corner UVs, (0, 0) the top-left of the image,
texel (r, c) centred at ((c + 0.5) / w, (r + 0.5) / h); textures (h, w, 3|4) or (h, w),
uint8 or float in [0, 1]; face_texture (m,), -1 = ``flat_color``).

Method: the panoramic label/depth pass (gltex.zbuffer.panoramic: tessellated, exact
per-pixel rays) at ``supersample`` x the resolution gives every sub-pixel its triangle
and exact z_L depth; the sub-pixel's surface point (``PanoramicCamera.unproject``, float64)
gives barycentrics, so UVs, and the texture is sampled bilinearly (no mipmaps: the
s x s box filter over each pixel's sub-pixels is the antialiasing).

Outputs (n_rows, n_columns): rgb uint8 (premultiplied by coverage: 0 where nothing),
alpha float32 coverage, labels uint32 face + 1 and depth float32 z_L of the pixel centre's
ray (0 = nothing).
"""

from __future__ import annotations

import numpy as np

from gltex.arrays import unique_values
from gltex.errors import InputError
from gltex.gl.context import GLContext
from gltex.panoramic import PanoramicCamera
from gltex.render.textured import bilinear_samples
from gltex.zbuffer.panoramic import PanoramicLabelDepthRenderer


def _texture(img) -> np.ndarray:
    a = np.asarray(img)
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3 or a.shape[2] not in (1, 3, 4):
        raise InputError(f"texture must be (h, w), (h, w, 3) or (h, w, 4), got {a.shape}")
    a = np.repeat(a, 3, axis=2) if a.shape[2] == 1 else a[:, :, :3]
    return (a.astype(np.float32) / 255.0 if a.dtype == np.uint8
            else a.astype(np.float32))


class PanoramicTexturedRenderer:
    """A textured mesh rendered into panoramas (see the module docstring); call
    ``release()`` or use as a context manager."""

    def __init__(self, gl: GLContext, vertices, faces, uv, textures, *, origin,
                 face_texture=None, flat_color=(0.5, 0.5, 0.5)):
        if hasattr(vertices, "vertices") and hasattr(vertices, "faces"):
            faces = vertices.faces if faces is None else faces
            vertices = vertices.vertices
        self.vertices = np.asarray(vertices, np.float64)
        self.faces = np.asarray(faces, np.int64)
        self.uv = np.asarray(uv, np.float64)
        if self.uv.shape != (len(self.faces), 3, 2):
            raise InputError(f"uv must be (m, 3, 2) = {(len(self.faces), 3, 2)}, "
                             f"got {self.uv.shape}")
        if isinstance(textures, np.ndarray) and textures.ndim in (2, 3):
            textures = [textures]
        self.textures = [_texture(t) for t in textures]
        ft = (np.zeros(len(self.faces), np.int64) if face_texture is None
              else np.asarray(face_texture, np.int64).ravel())
        if ft.shape != (len(self.faces),) or (ft.size and (ft.min() < -1
                                                           or ft.max() >= len(self.textures))):
            raise InputError(f"face_texture must be (m,) indices in -1..{len(self.textures) - 1}")
        self.face_texture = ft
        self.flat_color = np.asarray(flat_color, np.float32)
        self.origin = np.asarray(origin, np.float64)
        self._zbuffer = PanoramicLabelDepthRenderer(gl, self.vertices, self.faces, self.origin)

    def release(self):
        self._zbuffer.release()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()

    def _colours(self, cam: PanoramicCamera, labels: np.ndarray, depth: np.ndarray):
        """Colour (H, W, 3) float32 of each pixel of ``cam`` from its label and depth."""
        H, W = labels.shape
        out = np.zeros((H * W, 3), np.float32)
        hit = np.flatnonzero(labels.ravel() > 0)
        if len(hit) == 0:
            return out.reshape(H, W, 3)
        f = labels.ravel()[hit].astype(np.int64) - 1
        px = np.stack([hit % W, hit // W], 1).astype(np.float64)
        P = cam.unproject(px, depth.ravel()[hit].astype(np.float64)) - self.origin
        tri = self.vertices[self.faces[f]] - self.origin
        e1, e2, d = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0], P - tri[:, 0]
        d11, d12, d22 = (np.einsum("ij,ij->i", a, b) for a, b in ((e1, e1), (e1, e2),
                                                                  (e2, e2)))
        d1, d2 = np.einsum("ij,ij->i", d, e1), np.einsum("ij,ij->i", d, e2)
        det = np.where(np.abs(d11 * d22 - d12 ** 2) > 0, d11 * d22 - d12 ** 2, 1.0)
        b1 = np.clip((d22 * d1 - d12 * d2) / det, 0.0, 1.0)
        b2 = np.clip((d11 * d2 - d12 * d1) / det, 0.0, 1.0 - b1)
        uv = self.uv[f]
        uv = uv[:, 0] + b1[:, None] * (uv[:, 1] - uv[:, 0]) + b2[:, None] * (uv[:, 2] - uv[:, 0])
        tex = self.face_texture[f]
        col = np.empty((len(hit), 3), np.float32)
        col[tex < 0] = self.flat_color
        for k in unique_values(tex[tex >= 0]):
            sel = tex == k
            img = self.textures[k]
            h, w = img.shape[:2]
            col[sel] = bilinear_samples(img, uv[sel, 0] * w - 0.5, uv[sel, 1] * h - 0.5)
        out[hit] = col
        return out.reshape(H, W, 3)

    def render(self, camera: PanoramicCamera, *, supersample: int = 2) -> dict:
        """{"rgb", "alpha", "labels", "depth"} of ``camera`` (see the module docstring)."""
        s = int(supersample)
        if s < 1:
            raise InputError(f"supersample must be >= 1, got {supersample}")
        W, H = camera.size
        centre = self._zbuffer.render(camera)
        if s == 1:
            labels, depth = centre.labels, centre.depth
            colour = self._colours(camera, labels, depth)
            alpha = (labels > 0).astype(np.float32)
        else:
            fine = camera.with_intrinsics(camera.intrinsics.supersampled(s))
            sub = self._zbuffer.render(fine)
            colour = self._colours(fine, sub.labels, sub.depth)
            colour = colour.reshape(H, s, W, s, 3).mean((1, 3))
            alpha = (sub.labels > 0).reshape(H, s, W, s).mean((1, 3)).astype(np.float32)
        rgb = np.clip(np.rint(colour * 255), 0, 255).astype(np.uint8)
        return {"rgb": rgb, "alpha": alpha, "labels": centre.labels, "depth": centre.depth}
