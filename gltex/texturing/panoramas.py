"""Panoramic line cameras (``gltex.panoramic``) as texturing sources on a given layout.

The main use: a SWIR panorama's bands resampled onto the RGB texture's layout
(``gltex texture --bands DIR --panorama camera.json``, ``gltex.texture_bands(...,
panoramas=)``). The layout (pages, texel coordinates, UVs, shader settings) stays the RGB
run's; what changes is where each triangle's texels come from:

- candidates: the panoramas whose label buffer (``gltex.zbuffer.panoramic``, through
  ``gltex.zbuffer.compute_visibility``, culled at the options' largest viewing angle
  from the stage centre) shows the triangle on at least one pixel, finest first (at most
  ``MAX_SAMPLES``); a triangle no panorama sees is not drawn (its texels stay unseen);
  no anchor photo (``primary`` -1: atlas mode's best-only pass takes the heaviest sample);
- depth: each panorama's z_L buffer, the one the resampling shader's PANORAMIC variant
  tests against (the panorama's occlusion: what the building hides from the stage is
  unseen);
- resolution: a line camera's pixel is ``step * r`` metres wide (``r``: the point's
  distance from the rotation axis) and ``z_L / f`` metres high; its ground sample per
  texel is the larger of the two (``line_gsd``), reported per panorama against the
  layout's texel size (the texture keeps the RGB layout's finer texels: a coarser
  panorama is interpolated, bilinearly, on them).

Panoramic buffers do not draw the scene's ``occluders`` (the district's neighbours).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from gltex.errors import InputError
from gltex.options import TextureOptions
from gltex.panoramic import PanoramicCamera, read_camera_json
from gltex.progress import ProgressFn, silent
from gltex.texturing.resample import MAX_SAMPLES, PageLayout


def read_panoramas(items: Sequence) -> list[PanoramicCamera]:
    """Panoramic cameras from ``PanoramicCamera`` objects or camera.json paths
    (``gltex.panoramic.read_camera_json``). A camera without a name takes its file's
    stem (``camera.json`` -> ``camera``): the band file it needs is named like it.
    InputError for anything else, no camera, or two cameras of one name."""
    cams = []
    for item in items:
        if isinstance(item, PanoramicCamera):
            cam = item
        elif isinstance(item, (str, Path)):
            cam = read_camera_json(item)
            if not cam.name:
                cam = PanoramicCamera(cam.intrinsics, cam.pose, Path(item).stem)
        else:
            raise InputError(f"a panorama must be a PanoramicCamera or a camera.json path, "
                             f"got {type(item).__name__}")
        cams.append(cam)
    if not cams:
        raise InputError("no panoramic camera given")
    names = [c.name for c in cams]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"panorama name(s) used twice: {', '.join(map(repr, dup))} (a band "
                         "file is found by the camera's name)")
    return cams


def line_gsd(cam: PanoramicCamera, points: np.ndarray) -> np.ndarray:
    """(n,) metres per pixel of the line camera ``cam`` at world points (n, 3): the
    larger of a column's width (``step`` times the distance from the rotation axis) and
    a row's height (``z_L / f``), facing the camera; NaN where it does not image the
    point."""
    it = cam.intrinsics
    p = cam.pose.transform(np.atleast_2d(np.asarray(points, np.float64)))
    r_axis = np.hypot(p[:, 0], p[:, 2])
    z = cam.project_depth(points)[1]
    with np.errstate(invalid="ignore"):
        return np.where(z > 0, np.maximum(it.step * r_axis, z / it.f), np.nan)


def panorama_layout(gl, scene, layout: PageLayout, panoramas: Sequence[PanoramicCamera],
                    options: TextureOptions, progress: ProgressFn = silent
                    ) -> tuple[PageLayout, dict]:
    """``layout`` with each triangle's candidates the panoramas that see it (indices into
    ``panoramas``, finest ``line_gsd`` first) and no anchor (see the module docstring);
    returns it and the report: per panorama the triangles and texels it is a candidate
    of and its median ground sample (m/px) over them."""
    from gltex.zbuffer import CullingOptions, compute_visibility

    mesh = scene.mesh
    vis = compute_visibility(gl, mesh.vertices, mesh.faces, list(panoramas),
                             origin=scene.origin,
                             options=CullingOptions(max_angle_deg=options.max_angle_deg),
                             progress=progress)
    counts = vis.pixel_counts.tocsc()[:, layout.face].toarray()      # (n_pano, k)
    centroids = mesh.vertices[mesh.faces[layout.face]].mean(axis=1)
    gsd = np.stack([line_gsd(c, centroids) for c in panoramas])       # (n_pano, k)
    gsd = np.where((counts > 0) & np.isfinite(gsd), gsd, np.inf)
    order = np.argsort(gsd, axis=0, kind="stable")
    candidates = []
    for r in range(len(layout.face)):
        cand = [int(i) for i in order[:, r] if np.isfinite(gsd[i, r])][:MAX_SAMPLES]
        candidates.append(tuple(sorted(cand)))
    out = PageLayout(layout.page_sizes, layout.face, layout.page, layout.texel, candidates,
                     None if layout.primary is None else np.full(len(layout.face), -1,
                                                                  np.int64),
                     layout.group)
    areas = _texel_areas(layout.texel)
    report = {"cameras": "panoramic line cameras (gltex.panoramic)", "panoramas": {}}
    for i, cam in enumerate(panoramas):
        rows = np.flatnonzero(np.isfinite(gsd[i]))
        report["panoramas"][cam.name] = {
            "size": list(cam.size),
            "triangles": int(rows.size),
            "texels": round(float(areas[rows].sum())),
            "median_gsd_m": (round(float(np.median(gsd[i, rows])), 5) if rows.size
                             else None)}
    report["triangles_seen_by_none"] = int(sum(1 for c in candidates if not c))
    return out, report


def _texel_areas(texel: np.ndarray) -> np.ndarray:
    """(k,) texel areas of the layout's triangles ((k, 3, 2) texel corners)."""
    e1, e2 = texel[:, 1] - texel[:, 0], texel[:, 2] - texel[:, 0]
    return 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])


class PanoramaDepths:
    """The panoramas' resampling depth buffers (z_L, float32 (n_rows, n_columns), 0 =
    nothing), rendered once each on first use (``depth(i)``) and kept; a context manager
    that releases the renderer."""

    def __init__(self, gl, scene, panoramas: Sequence[PanoramicCamera]):
        from gltex.zbuffer.panoramic import PanoramicLabelDepthRenderer

        mesh = scene.mesh
        self.panoramas = list(panoramas)
        self._renderer = PanoramicLabelDepthRenderer(gl, mesh.vertices, mesh.faces,
                                                     scene.origin)
        self._depth: dict[int, np.ndarray] = {}

    def depth(self, i: int) -> np.ndarray:
        if i not in self._depth:
            self._depth[i] = self._renderer.render(self.panoramas[i]).depth
        return self._depth[i]

    def release(self) -> None:
        self._renderer.release()
        self._depth = {}

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()
