"""Per-triangle, per-photo texture quality measures (seed 001, sections 2.5 and 4.1.1).

Every measure is held per visible (photo, triangle) *pair*, in flat arrays sorted by
triangle then photo, so memory grows with the number of pairs, not photos x triangles.

Definitions (seed 001):
  viewing angle (2.5, Fig. 2.4A): angle between the ray from the camera centre to the
      triangle centroid and the triangle's normal, degrees, 0 = seen head-on.
  effective resolution (2.5, 4.1.1): number of pixels representing the triangle in the
      photo, here its visible pixel count from the label buffer (occlusion included).
  scale (4.1.1): effective resolution mapped to [1, inf) per triangle,
      ``scale = max_j res(j, f) / res(i, f)``: the best photo gets 1, 2 is twice worse.
  normalised viewing angle (4.1.1, "an analogous procedure applied to the (sine of the)
      viewing angle"): the sine of the ray's elevation above the triangle plane, which is
      cos(viewing angle), mapped the same way: ``na = cos(a_best) / cos(a)`` in [1, inf).
  image quality (4.1.1, geometric): per photo the mean of ``na * scale`` over the
      triangles it sees; smaller is better, 1 is best (``Measures.geometric_quality``).
The issue also asks for a photometric image quality measured on the pixels
(sharpness, contrast, exposure): ``photo_quality`` / ``photometric_quality``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from gltex.arrays import order_by
from gltex.camera import Camera
from gltex.errors import InputError
from gltex.zbuffer.culling import face_geometry, viewing_angles

MIN_COS = 1e-6  # cos of the viewing angle is clipped here (grazing rays)


def _readonly(a, dtype) -> np.ndarray:
    a = np.array(a, dtype=dtype)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Measures:
    """Texture quality measures of n photos on m triangles.

    image_names   (n,) photo names. image_pixels (n,) float: width * height of each photo.
    face_areas    (m,) float64 triangle areas (scene units squared).
    face_mask     (m,) bool: triangles taken into account (others are ignored everywhere).
    pair_image, pair_face  (k,) int64: the visible pairs, sorted by face then image.
    resolution    (k,) float64: effective resolution, pixels (see module docstring).
    angle_deg     (k,) float64: viewing angle, degrees.
    scale, norm_angle  (k,) float64 in [1, inf) (computed from the two above).
    image_quality (n,) float64: photometric quality in [0, 1], higher better; NaN when
                  the photos were not read.
    """

    image_names: list[str]
    image_pixels: np.ndarray
    face_areas: np.ndarray
    face_mask: np.ndarray
    pair_image: np.ndarray
    pair_face: np.ndarray
    resolution: np.ndarray
    angle_deg: np.ndarray
    scale: np.ndarray = field(init=False)
    norm_angle: np.ndarray = field(init=False)
    image_quality: np.ndarray | None = None

    def __post_init__(self):
        n, m = len(self.image_names), len(self.face_areas)
        img = np.asarray(self.pair_image, dtype=np.int64).ravel()
        face = np.asarray(self.pair_face, dtype=np.int64).ravel()
        res = np.asarray(self.resolution, dtype=np.float64).ravel()
        ang = np.asarray(self.angle_deg, dtype=np.float64).ravel()
        if not (img.size == face.size == res.size == ang.size):
            raise InputError("pair arrays of the measures differ in length")
        if img.size and (img.min() < 0 or img.max() >= n or face.min() < 0 or face.max() >= m):
            raise InputError("pair index out of range in the measures")
        if not (np.all(np.isfinite(res)) and np.all(res > 0)):
            raise InputError("effective resolutions must be finite and positive")
        if not (np.all(np.isfinite(ang)) and np.all((ang >= 0) & (ang <= 180))):
            raise InputError("viewing angles must be finite, 0..180 degrees")
        mask = (np.ones(m, bool) if self.face_mask is None
                else np.asarray(self.face_mask, dtype=bool).ravel())
        if mask.size != m:
            raise InputError(f"face mask has {mask.size} entries for {m} faces")
        keep = mask[face]
        order = order_by(face[keep], img[keep])
        img, face = img[keep][order], face[keep][order]
        res, ang = res[keep][order], ang[keep][order]
        best_res = np.zeros(m)
        np.maximum.at(best_res, face, res)
        cos = np.maximum(np.cos(np.radians(ang)), MIN_COS)
        best_cos = np.zeros(m)
        np.maximum.at(best_cos, face, cos)
        quality = (np.full(n, np.nan) if self.image_quality is None
                   else np.asarray(self.image_quality, dtype=np.float64).ravel())
        if quality.size != n:
            raise InputError(f"image quality has {quality.size} entries for {n} photos")
        pixels = np.asarray(self.image_pixels, dtype=np.float64).ravel()
        if pixels.size != n:
            raise InputError(f"image sizes have {pixels.size} entries for {n} photos")
        for name, value in (("image_names", list(self.image_names)),
                            ("image_pixels", _readonly(pixels, np.float64)),
                            ("face_areas", _readonly(self.face_areas, np.float64)),
                            ("face_mask", _readonly(mask, bool)),
                            ("pair_image", _readonly(img, np.int64)),
                            ("pair_face", _readonly(face, np.int64)),
                            ("resolution", _readonly(res, np.float64)),
                            ("angle_deg", _readonly(ang, np.float64)),
                            ("scale", _readonly(best_res[face] / res, np.float64)),
                            ("norm_angle", _readonly(best_cos[face] / cos, np.float64)),
                            ("image_quality", _readonly(quality, np.float64))):
            object.__setattr__(self, name, value)

    @property
    def n_images(self) -> int:
        return len(self.image_names)

    @property
    def n_faces(self) -> int:
        return len(self.face_areas)

    @property
    def pair_quality(self) -> np.ndarray:
        """(k,) ``norm_angle * scale`` per pair: the per-triangle product whose mean is
        the seed's image quality and whose ratio is its information loss (1 = best)."""
        return self.norm_angle * self.scale

    def photos_per_face(self) -> np.ndarray:
        """(m,) int64: number of photos that see each triangle (0 outside face_mask)."""
        return np.bincount(self.pair_face, minlength=self.n_faces)

    def faces_seen_per_image(self) -> np.ndarray:
        """(n,) int64: triangles each photo sees."""
        return np.bincount(self.pair_image, minlength=self.n_images)

    def _per_image_mean(self, values: np.ndarray) -> np.ndarray:
        n = self.faces_seen_per_image()
        total = np.bincount(self.pair_image, weights=values, minlength=self.n_images)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(n > 0, total / np.maximum(n, 1), np.nan)

    def mean_angle_deg(self) -> np.ndarray:
        """(n,) mean viewing angle of the triangles each photo sees (NaN: sees none)."""
        return self._per_image_mean(self.angle_deg)

    def mean_scale(self) -> np.ndarray:
        """(n,) mean scale of the triangles each photo sees (NaN: sees none)."""
        return self._per_image_mean(self.scale)

    def geometric_quality(self) -> np.ndarray:
        """(n,) the seed's image quality (001 4.1.1): mean of norm_angle * scale over the
        triangles the photo sees; >= 1, smaller is better (NaN: sees none)."""
        return self._per_image_mean(self.pair_quality)

    def best_angle_deg(self) -> np.ndarray:
        """(m,) smallest viewing angle over all photos per triangle (NaN: unseen)."""
        out = np.full(self.n_faces, np.inf)
        np.minimum.at(out, self.pair_face, self.angle_deg)
        return np.where(np.isfinite(out), out, np.nan)

    def best_resolution(self) -> np.ndarray:
        """(m,) largest effective resolution (pixels) over all photos (0: unseen)."""
        out = np.zeros(self.n_faces)
        np.maximum.at(out, self.pair_face, self.resolution)
        return out

    def restricted(self, image_indices: Sequence[int]) -> "Measures":
        """The measures of these photos only, renormalised among them (scale and
        normalised angle are relative to the best of the photos kept)."""
        idx = np.asarray(image_indices, dtype=np.int64)
        remap = np.full(self.n_images, -1, np.int64)
        remap[idx] = np.arange(idx.size)
        keep = remap[self.pair_image] >= 0
        return Measures([self.image_names[i] for i in idx], self.image_pixels[idx],
                        self.face_areas, self.face_mask, remap[self.pair_image[keep]],
                        self.pair_face[keep], self.resolution[keep], self.angle_deg[keep],
                        image_quality=self.image_quality[idx])


def measures_from_visibility(visibility, cameras: Sequence[Camera], vertices: np.ndarray,
                             faces: np.ndarray, *, face_mask: np.ndarray | None = None,
                             image_quality: np.ndarray | None = None,
                             two_sided: bool = False) -> Measures:
    """Measures from ``gltex.zbuffer.compute_visibility`` output.

    ``visibility.pixel_counts`` (n, m) gives the pairs (>= visibility.min_pixels visible
    pixels, after culling) and their effective resolution; the viewing angle is computed
    from the camera centres and the triangles' centroids and normals (world frame).
    """
    if len(cameras) != visibility.n_images:
        raise InputError(f"{len(cameras)} cameras for a visibility of {visibility.n_images}")
    counts = visibility.pixel_counts.tocoo()
    ok = counts.data >= max(visibility.min_pixels, 1)
    img, face, res = counts.row[ok], counts.col[ok], counts.data[ok].astype(np.float64)
    centroids, normals, areas = face_geometry(vertices, faces)
    angle = np.empty(img.size)
    for i, cam in enumerate(cameras):
        sel = img == i
        if np.any(sel):
            angle[sel] = viewing_angles(cam.center, centroids[face[sel]], normals[face[sel]],
                                        two_sided)[0]
    pixels = [cam.intrinsics.width * cam.intrinsics.height for cam in cameras]
    return Measures([c.name for c in cameras], pixels, areas, face_mask, img, face, res, angle,
                    image_quality=image_quality)
