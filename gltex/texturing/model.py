"""The textured model every texturing mode produces and every exporter consumes."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gltex.errors import InputError
from gltex.up import Z_UP, check_up


@dataclass(eq=False)
class TexturedModel:
    """A mesh with per-corner texture coordinates into a list of RGBA textures.

    vertices       (n, 3) float64 world coordinates of the *input* mesh (absolute, order kept).
    faces          (m, 3) int64 vertex indices, the input mesh's triangle order.
    face_uvs       (m, 3, 2) float64 texture coordinates of each triangle corner, glTF
                   convention: (0, 0) is the top-left of the image, u right, v down, in [0, 1].
    face_texture   (m,) int32 index into ``textures`` of each triangle, -1 = untextured.
    textures       list of (H, W, 4) uint8 RGBA images, row 0 at the top; alpha 0 marks
                   texels no photo saw.
    texture_names  one short identifier per texture ("facade_003", "atlas_0"), used for
                   file and material names.
    facade_of_face (m,) int32 façade index of each triangle.
    facade_kinds   per façade "wall" | "roof" | "ground" (CityGML surface type).
    origin         (3,) float64 scene origin; exporters write float32 positions relative to
                   it where the format is float32 (glTF) and put the origin back as a
                   float64 translation.
    crs            optional CRS of the world frame, e.g. "EPSG:2154".
    metadata       free-form run information for the sidecar JSON.
    up             (3,) unit float64 world up direction (the scene's ``Scene.up``): the
                   glTF export's root node turns it to glTF's +Y, thumbnails stand on it.
    """

    vertices: np.ndarray
    faces: np.ndarray
    face_uvs: np.ndarray
    face_texture: np.ndarray
    textures: list[np.ndarray]
    texture_names: list[str]
    facade_of_face: np.ndarray
    facade_kinds: list[str]
    origin: np.ndarray = field(default_factory=lambda: np.zeros(3))
    crs: str | None = None
    metadata: dict = field(default_factory=dict)
    up: np.ndarray = field(default_factory=lambda: np.array(Z_UP))

    def __post_init__(self):
        self.vertices = np.asarray(self.vertices, dtype=np.float64)
        self.faces = np.asarray(self.faces, dtype=np.int64)
        self.face_uvs = np.asarray(self.face_uvs, dtype=np.float64)
        self.face_texture = np.asarray(self.face_texture, dtype=np.int32)
        self.facade_of_face = np.asarray(self.facade_of_face, dtype=np.int32)
        self.origin = np.asarray(self.origin, dtype=np.float64)
        self.up = check_up(self.up)
        m = self.faces.shape[0]
        if self.face_uvs.shape != (m, 3, 2):
            raise InputError(f"face_uvs must be ({m}, 3, 2), got {self.face_uvs.shape}")
        if self.face_texture.shape != (m,) or self.facade_of_face.shape != (m,):
            raise InputError("face_texture and facade_of_face need one entry per face")
        if len(self.textures) != len(self.texture_names):
            raise InputError("one name per texture is required")
        if self.face_texture.size and self.face_texture.max() >= len(self.textures):
            raise InputError("face_texture refers to a texture that does not exist")
        for t in self.textures:
            if t.ndim != 3 or t.shape[2] != 4 or t.dtype != np.uint8:
                raise InputError(f"textures must be (H, W, 4) uint8, got {t.shape} {t.dtype}")

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    @property
    def triangles(self) -> np.ndarray:
        """(m, 3, 3) float64 world coordinates of every triangle's corners (as
        ``gltex.render.preview.PreviewModel.triangles``, which thumbnails frame)."""
        return self.vertices[self.faces]
