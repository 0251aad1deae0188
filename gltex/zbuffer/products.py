"""Visibility products reduced on the fly from per-camera label buffers.

For every photo the label buffer is rendered, counted per triangle (``np.bincount``),
culled by geometry (``culling``) and dropped: memory grows with the number of visible
(photo, triangle) pairs, not with the number of photos or pixels.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
import scipy.sparse as sp

from gltex.camera import Camera
from gltex.gl.context import GLContext
from gltex.io.atomic import atomic_output
from gltex.progress import ProgressFn, silent
from gltex.zbuffer.buffers import CameraBuffers, LabelDepthRenderer, label_counts
from gltex.zbuffer.culling import CullingOptions, candidate_mask, face_geometry


@dataclass(frozen=True, eq=False)
class Visibility:
    """What each photo sees.

    image_names      (n_images,) photo names, in the order of the cameras given.
    pixel_counts     (n_images, n_faces) scipy.sparse CSR int32: visible pixels of each
                     triangle in each photo after culling.
    facade_of_face   (n_faces,) int32 façade index of each triangle.
    facade_images    (n_facades, n_images) bool: the photo sees part of the façade.
    facade_coverage  (n_facades, n_images) float64: fraction of the façade's area whose
                     triangles the photo sees (>= min_pixels pixels).
    face_areas       (n_faces,) float64 triangle areas, scene units squared.
    """

    image_names: list[str]
    pixel_counts: sp.csr_matrix
    facade_of_face: np.ndarray
    facade_images: np.ndarray
    facade_coverage: np.ndarray
    face_areas: np.ndarray
    min_pixels: int = 1

    @property
    def n_images(self) -> int:
        return len(self.image_names)

    @property
    def n_faces(self) -> int:
        return int(self.pixel_counts.shape[1])

    def images_of_face(self, face: int) -> np.ndarray:
        """Indices of the photos that see triangle ``face`` (>= min_pixels pixels)."""
        col = self.pixel_counts[:, face].toarray().ravel()
        return np.nonzero(col >= self.min_pixels)[0]

    def n_images_per_face(self) -> np.ndarray:
        """(n_faces,) int: how many photos see each triangle."""
        seen = self.pixel_counts >= self.min_pixels
        return np.asarray(seen.sum(axis=0)).ravel().astype(np.int64)

    def save_npz(self, path: str | Path) -> Path:
        """Write the npz the CLI documents; atomically (temporary file, then rename)."""
        path = Path(path)
        with atomic_output(path, suffix=".npz") as tmp:
            np.savez_compressed(
                tmp,
                image_names=np.array(self.image_names, dtype=str),
                pixel_counts=self.pixel_counts.toarray().astype(np.int32),
                facade_of_face=self.facade_of_face.astype(np.int32),
                facade_images=self.facade_images,
                facade_coverage=self.facade_coverage,
                face_areas=self.face_areas,
            )
        return path


BufferSink = Callable[[int, Camera, CameraBuffers], None]
MaskOf = Callable[[int], "np.ndarray | None"]


def is_panoramic(camera) -> bool:
    """Whether ``camera`` is a panoramic line camera (``gltex.panoramic``)."""
    from gltex.panoramic import PanoramicCamera

    return isinstance(camera, PanoramicCamera)


def panoramic_buffers(renderer, camera, n_faces: int, mask: np.ndarray | None = None
                      ) -> CameraBuffers:
    """A panorama's buffers as ``LabelDepthRenderer.render(count=True, mask=)`` gives a
    photo's: labels and depth of ``renderer`` (a ``PanoramicLabelDepthRenderer``), 0 where
    ``mask`` ((H, W) bool, True = use) is False, and the pixel counts per triangle."""
    buf = renderer.render(camera)
    labels, depth = buf.labels, buf.depth
    if mask is not None:
        labels = np.where(mask, labels, 0).astype(np.uint32)
        depth = np.where(mask, depth, 0).astype(np.float32)
    return CameraBuffers(labels, depth, buf.near, buf.far, label_counts(labels, n_faces))


def compute_visibility(gl: GLContext, vertices: np.ndarray, faces: np.ndarray,
                       cameras: Sequence[Camera], *, origin: np.ndarray | None = None,
                       facade_of_face: np.ndarray | None = None,
                       options: CullingOptions = CullingOptions(), min_pixels: int = 1,
                       canvas_scale: float = 1.0, with_depth: bool = False,
                       on_buffers: BufferSink | None = None, masks: MaskOf | None = None,
                       occluders: tuple[np.ndarray, np.ndarray] | None = None,
                       progress: ProgressFn = silent) -> Visibility:
    """Render every camera's label buffer once and reduce it to ``Visibility``.

    ``vertices`` (n, 3) float64 world, ``faces`` (m, 3); ``facade_of_face`` (m,) from
    façade segmentation (None: the whole mesh counts as one façade).
    ``on_buffers(index, camera, buffers)`` sees each camera's buffers before they are
    dropped (e.g. to save them); ``with_depth`` renders depth for it too.
    ``masks(index)``: the photo's mask, (H, W) bool, True = use the pixel, or None
    (``Scene.mask_of``): masked pixels are not counted, and the buffers ``on_buffers``
    sees have label 0 and depth 0 there (the resolve pass applies the mask on the GPU).
    ``occluders``: (vertices, faces) that hide the mesh but are not counted
    (``LabelDepthRenderer``; ``Scene.occluders``, e.g. a district's neighbouring buildings).
    Panoramic line cameras (``gltex.panoramic.PanoramicCamera``) among ``cameras`` get
    their buffers from ``gltex.zbuffer.panoramic`` (labels and depth always; the
    ``occluders`` are not drawn into them, nor is ``canvas_scale`` applied).
    """
    faces = np.asarray(faces)
    m = faces.shape[0]
    centroids, normals, areas = face_geometry(vertices, faces)
    if facade_of_face is None:
        facade_of_face = np.zeros(m, np.int32)
    facade_of_face = np.asarray(facade_of_face, dtype=np.int32)
    n_facades = int(facade_of_face.max()) + 1 if m else 0
    facade_area = np.bincount(facade_of_face, weights=areas, minlength=n_facades)
    rows, cols, vals = [], [], []
    facade_seen_area = np.zeros((n_facades, len(cameras)))

    def _reduce(i, cam, buf):
        counts = buf.counts
        counts[~candidate_mask(cam.center, centroids, normals, options)] = 0
        nz = np.nonzero(counts)[0]
        rows.append(np.full(nz.size, i, np.int32))
        cols.append(nz.astype(np.int32))
        vals.append(counts[nz].astype(np.int32))
        seen = nz[counts[nz] >= min_pixels]
        facade_seen_area[:, i] = np.bincount(facade_of_face[seen], weights=areas[seen],
                                             minlength=n_facades)
        if on_buffers is not None:
            on_buffers(i, cam, buf)
        progress("visibility", i + 1, len(cameras))

    pano = None  # the panoramic renderer, made at the first panoramic camera
    with LabelDepthRenderer(gl, vertices, faces, origin, canvas_scale=canvas_scale,
                            occluders=occluders) as rend:
        try:
            for i, cam in enumerate(cameras):
                if is_panoramic(cam):
                    if pano is None:
                        from gltex.zbuffer.panoramic import PanoramicLabelDepthRenderer

                        pano = PanoramicLabelDepthRenderer(gl, vertices, faces, origin)
                    buf = panoramic_buffers(pano, cam, m, None if masks is None else masks(i))
                else:
                    buf = rend.render(cam, with_depth=with_depth,
                                      with_labels=on_buffers is not None, count=True,
                                      mask=None if masks is None else masks(i))
                _reduce(i, cam, buf)
        finally:
            if pano is not None:
                pano.release()
    counts = sp.csr_matrix((np.concatenate(vals) if vals else np.zeros(0, np.int32),
                            (np.concatenate(rows) if rows else np.zeros(0, np.int32),
                             np.concatenate(cols) if cols else np.zeros(0, np.int32))),
                           shape=(len(cameras), m), dtype=np.int32)
    coverage = facade_seen_area / np.where(facade_area > 0, facade_area, 1.0)[:, None]
    return Visibility(
        image_names=[c.name for c in cameras], pixel_counts=counts,
        facade_of_face=facade_of_face, facade_images=coverage > 0,
        facade_coverage=np.clip(coverage, 0.0, 1.0), face_areas=areas,
        min_pixels=min_pixels)
