"""The mesh with the orthophoto applied as the texture of the surface it shows (glTF).

UVs come from the orthographic projection itself: a vertex X has plane coordinates
(u, v) and texture coordinates ((u - u0) / (gsd * cols), (v0 - v) / (gsd * rows)) in the
glTF convention ((0, 0) = top-left of the image), so the orthophoto, having the size of
the surface at a uniform scale, is "warped" onto it exactly (seed 002, section 6).

Textured faces: a façade's own triangles (façade mode), else the triangles the DSM shows
(those seen from the viewer at some cell). Every other face stays in the model untextured,
so the glTF keeps the input's vertices and triangle order.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gltex.arrays import unique_values
from gltex.mesh import Mesh
from gltex.ortho.plane import OrthoGrid
from gltex.texturing.model import TexturedModel


def ortho_uvs(grid: OrthoGrid, points: np.ndarray) -> np.ndarray:
    """World points (n, 3) -> (n, 2) glTF texture coordinates in the orthophoto."""
    uvh = grid.to_plane(points)
    s = (uvh[:, 0] - grid.u0) / (grid.gsd * grid.width)
    t = (grid.v0 - uvh[:, 1]) / (grid.gsd * grid.height)
    return np.stack([s, t], 1)


def orthophoto_model(mesh: Mesh, grid: OrthoGrid, rgba: np.ndarray, faces: np.ndarray, *,
                     origin=None, crs: str | None = None, metadata: dict | None = None
                     ) -> TexturedModel:
    """TexturedModel of ``mesh`` with ``faces`` (k,) textured by ``rgba`` (rows, cols, 4)."""
    m = mesh.n_faces
    faces = unique_values(np.asarray(faces, np.int64))
    face_texture = np.full(m, -1, np.int32)
    face_texture[faces] = 0
    face_uvs = np.zeros((m, 3, 2))
    tri = mesh.vertices[mesh.faces[faces]].reshape(-1, 3)
    face_uvs[faces] = ortho_uvs(grid, tri).reshape(-1, 3, 2)
    return TexturedModel(mesh.vertices, mesh.faces, face_uvs, face_texture,
                         [np.ascontiguousarray(rgba, np.uint8)], ["orthophoto"],
                         np.zeros(m, np.int32), ["wall"],
                         origin=mesh.default_origin() if origin is None else origin, crs=crs,
                         metadata=metadata or {})


def write_model(model: TexturedModel, path) -> Path:
    """The glTF binary (gltex.export.export_glb, written atomically)."""
    from gltex.export import export_glb

    return export_glb(model, Path(path))
