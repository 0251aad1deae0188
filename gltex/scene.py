"""A scene: the mesh, the photos' cameras and where the photos are.

``load_scene`` is what every CLI command and service job starts from. It validates
across files (every camera's photo exists and has the calibrated size) so a stage fails
before any GPU work, with the file and the problem named.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gltex.camera import Camera
from gltex.errors import InputError
from gltex.io.colmap import read_model
from gltex.io.photos import photo_size
from gltex.mesh import Mesh, MeshReport, load_mesh


@dataclass(frozen=True, eq=False)
class Scene:
    """mesh: world-frame mesh (absolute coordinates); cameras: one per photo, COLMAP
    image_id order; image_dir: folder of the photos (None when not needed); origin:
    float64 scene origin that GPU data is made relative to."""

    mesh: Mesh
    cameras: list[Camera]
    image_dir: Path | None
    origin: np.ndarray
    mesh_report: MeshReport | None = None

    @property
    def image_names(self) -> list[str]:
        return [c.name for c in self.cameras]

    def photo_path(self, camera: Camera) -> Path:
        if self.image_dir is None:
            raise InputError("this scene was loaded without an images directory")
        return self.image_dir / camera.name

    def with_cameras(self, cameras: list[Camera]) -> "Scene":
        return Scene(self.mesh, list(cameras), self.image_dir, self.origin, self.mesh_report)


def load_scene(mesh_path: str | Path, colmap_dir: str | Path,
               images_dir: str | Path | None = None, *, check_photos: bool = True) -> Scene:
    """Load mesh + COLMAP model (+ photo folder), checking that they fit together."""
    # degenerate triangles are kept (they get no texture) so face order stays the input's
    mesh, report = load_mesh(mesh_path, degenerate="keep")
    model = read_model(colmap_dir)
    cameras = model.cameras_list()
    if not cameras:
        raise InputError("the COLMAP model has no images", colmap_dir)
    image_dir = None
    if images_dir is not None:
        image_dir = Path(images_dir)
        if not image_dir.is_dir():
            raise InputError("images directory not found", image_dir)
        if check_photos:
            for cam in cameras:
                size = photo_size(image_dir / cam.name)
                if size != cam.intrinsics.size:
                    raise InputError(
                        f"image is {size[0]}x{size[1]} but camera of {cam.name} in "
                        f"{colmap_dir} says {cam.intrinsics.width}x{cam.intrinsics.height}",
                        image_dir / cam.name)
    return Scene(mesh, cameras, image_dir, mesh.default_origin(), report)
