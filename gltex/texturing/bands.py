"""Multi-band textures (SWIR, thermal, ...) on the RGB texture's layout and UVs.

``texture_bands(scene, bands_dir, options)`` textures the scene from its RGB photos (a
``ResidentScene`` run, the same model as ``gltex.texture``) and then resamples an N-band
image set (``gltex.io.bands``: one file per photo, registered to it) onto the *same*
``LayoutPlan``: the same pages, texel coordinates, UVs, candidate photos per triangle and
shader settings, through the same resampling shader (``resample_pages``) with the same
metric depth buffers (``ResidentScene.layer_depth``: the model's occlusion, the user masks),
so a band texel and an RGB texel of the same place come from the same photos' pixels
under the same visibility and occlusion tests.

How: the bands go through the shader three at a time as the RGB channels of 8-bit
photo layers. Each band is scaled to 0..255 by its global min/max over all photos
(finite values), resampled, and unscaled to float32 after (8-bit quantisation: a step of
(max - min) / 255, about 48 dB PSNR, far below the blending error). Pixels a band file
marks as missing (NaN) get depth 0 in that pass, which the shader's depth test rejects.
Differences from the RGB pass, on purpose:

- no exposure gains: the RGB photos' gains do not apply to other sensors (gain 1);
- façade mode's robust vote (samples far from the weighted medoid rejected) runs on the
  pass's band triple, not on RGB, so an off-model occluder is voted out in the bands
  where it differs from the wall;
- with ``TextureOptions.detect_occluders`` the RGB photos' detected occlusion applies to
  the bands of the same photo: its hard cut through the depth buffers, its soft weight
  (``ResidentScene.occlusion``, ``OcclusionMask.alpha``) as the layer's alpha.

Holes: the same small-hole inpainting as the RGB pages (``fill_pages``: Telea on the
8-bit codes, per pass); larger holes stay unseen: NaN in the float pages. ``seen`` tells
the texels some photo saw (before filling).

Memory: the band pages are kept as 8-bit codes plus a validity mask (2 bytes per band
and texel); ``page(k)`` gives page k as float32. Each band file is read twice per band
triple (its range, then its upload).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gltex.errors import InputError
from gltex.io.bands import BandSet, open_band_set
from gltex.options import TextureOptions
from gltex.progress import ProgressFn, silent
from gltex.scene import Scene
from gltex.texturing.layers import PhotoLayers
from gltex.texturing.model import TexturedModel
from gltex.texturing.pipeline import (
    LayoutPlan,
    TextureResult,
    fill_pages,
    layer_capacity,
    reference_resolution,
)
from gltex.texturing.resample import resample_pages

BANDS_PER_PASS = 3  # the RGB channels of a photo layer


@dataclass
class BandTexture:
    """The band pages of a texturing run, on the layout of ``rgb`` (its model's UVs).

    codes   per page (H, W, N) uint8: band value = lo + code / 255 * (hi - lo).
    valid   per page (H, W, N) bool: the texel has a value (seen, or a filled small hole,
            or edge padding as in the RGB pages); NaN in ``page(k)`` elsewhere.
    seen    per page (H, W) bool: some photo saw the texel (before hole filling).
    scale   (N, 2) float64 (lo, hi) per band, band units.
    names   N band descriptions.
    false_colour  band indices of the glb layer: 3 (R, G, B composite) or 1 (colour map).
    """

    rgb: TextureResult
    codes: list[np.ndarray]
    valid: list[np.ndarray]
    seen: list[np.ndarray]
    scale: np.ndarray
    names: list[str]
    false_colour: tuple[int, ...]
    report: dict = field(default_factory=dict)

    @property
    def n_bands(self) -> int:
        return len(self.names)

    def page(self, k: int) -> np.ndarray:
        """Page k as (H, W, N) float32 band values, NaN where it has none."""
        lo, hi = self.scale[:, 0], self.scale[:, 1]
        out = (lo + self.codes[k].astype(np.float64) / 255.0 * (hi - lo)).astype(np.float32)
        out[~self.valid[k]] = np.nan
        return out

    def false_colour_pages(self, unseen_rgb=(255, 0, 255)) -> list[np.ndarray]:
        """(H, W, 4) uint8 RGBA per page: the ``false_colour`` bands, each stretched from
        its 2nd to its 98th percentile over all valid texels (one band: the turbo colour
        map); alpha 0 and ``unseen_rgb`` where a band has no value."""
        import cv2

        bands = list(self.false_colour)
        lo_hi = []
        for b in bands:
            vals = np.concatenate([c[..., b][v[..., b]] for c, v in zip(self.codes, self.valid)])
            lo, hi = (np.percentile(vals, [2, 98]) if vals.size else (0.0, 255.0))
            lo_hi.append((float(lo), float(max(hi, lo + 1e-6))))
        out = []
        for codes, valid in zip(self.codes, self.valid):
            stretched = [np.clip((codes[..., b] - lo) / (hi - lo) * 255.0 + 0.5, 0, 255)
                         .astype(np.uint8) for b, (lo, hi) in zip(bands, lo_hi)]
            rgba = np.empty(codes.shape[:2] + (4,), np.uint8)
            if len(bands) == 1:
                rgba[..., :3] = cv2.applyColorMap(stretched[0], cv2.COLORMAP_TURBO)[..., ::-1]
            else:
                rgba[..., :3] = np.stack(stretched, -1)
            ok = valid[..., bands].all(-1)
            rgba[..., 3] = np.where(ok, 255, 0)
            rgba[~ok, :3] = unseen_rgb
            out.append(rgba)
        return out

    def false_colour_model(self) -> TexturedModel:
        """The RGB model's geometry and UVs with the false-colour pages as its textures."""
        m = self.rgb.model
        return TexturedModel(
            vertices=m.vertices, faces=m.faces, face_uvs=m.face_uvs,
            face_texture=m.face_texture,
            textures=self.false_colour_pages(tuple(self.report.get("unseen_rgb",
                                                                   (255, 0, 255)))),
            texture_names=[f"bands_{i:02d}" for i in range(len(self.codes))],
            facade_of_face=m.facade_of_face, facade_kinds=m.facade_kinds, origin=m.origin,
            crs=m.crs, up=m.up)

    def save(self, out_dir, formats=("glb",), *, crs: str | None = None,
             thumbnail_size: int | None = 512, progress: ProgressFn = silent, **kw) -> dict:
        """Write the RGB outputs (``TextureResult.save``), then per page
        ``bands_NN.tif`` (float32 GeoTIFF of N bands, texel grid, no georeferencing, NaN =
        no value, band descriptions = ``names``), ``model_bands.glb`` (the false-colour
        layer on the same UVs) and ``bands.json`` (this report), each atomically,
        bands.json last. Returns {kind: path}."""
        from gltex.export import write_sidecar
        from gltex.export.geotiff import write_band_page
        from gltex.export.gltf import export_glb

        out_dir = Path(out_dir)
        paths = self.rgb.save(out_dir, formats, crs=crs, thumbnail_size=thumbnail_size,
                              progress=progress, **kw)
        files = []
        for k in range(len(self.codes)):
            p = write_band_page(out_dir / f"bands_{k:02d}.tif", self.codes[k], self.valid[k],
                                self.scale, self.names)
            paths[f"bands_{k:02d}"] = p
            files.append(p.name)
        paths["bands_glb"] = export_glb(self.false_colour_model(), out_dir / "model_bands.glb")
        report = dict(self.report)
        report["files"] = {"pages": files, "glb": "model_bands.glb"}
        paths["bands_sidecar"] = write_sidecar(out_dir / "bands.json", report)
        return paths


def band_range(bands: BandSet, which: Sequence[int]) -> np.ndarray:
    """(len(which), 2) global (min, max) of the bands ``which`` over all files (finite
    values; max > min: a constant band gets max = min + 1)."""
    lo = np.full(len(which), np.inf)
    hi = np.full(len(which), -np.inf)
    for i in range(len(bands.paths)):
        a = bands.read(i, which).reshape(-1, len(which))
        with np.errstate(invalid="ignore"):
            lo = np.fmin(lo, np.nanmin(a, axis=0)) if np.isfinite(a).any() else lo
            hi = np.fmax(hi, np.nanmax(a, axis=0)) if np.isfinite(a).any() else hi
    lo = np.where(np.isfinite(lo), lo, 0.0)
    hi = np.where(np.isfinite(hi), hi, lo + 1.0)
    hi = np.where(hi > lo, hi, lo + 1.0)
    return np.stack([lo, hi], 1)


def _codes(values: np.ndarray, scale: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(H, W, 3) uint8 layer image of up to 3 bands scaled by ``scale`` ((k, 2)), and the
    (H, W) mask of pixels where some band is missing."""
    lo, hi = scale[:, 0], scale[:, 1]
    missing = np.isnan(values).any(-1)
    q = np.clip(np.rint((np.nan_to_num(values) - lo) / (hi - lo) * 255.0), 0, 255)
    out = np.zeros(values.shape[:2] + (3,), np.uint8)
    out[..., :values.shape[2]] = q.astype(np.uint8)
    out[missing] = 0
    return out, missing


def resample_bands(rs, plan: LayoutPlan, bands: BandSet, options: TextureOptions,
                   progress: ProgressFn = silent):
    """The band pages of ``plan`` resampled through ``rs`` (a ResidentScene that ran the
    RGB pass: its cameras, GL context and depth buffers). Returns (codes, valid, seen,
    scale) as ``BandTexture`` holds them."""
    multi = bands.n_bands > BANDS_PER_PASS
    depth_cache: dict[int, np.ndarray] = {}

    def base_depth(i):
        if not multi:
            return rs.layer_depth(i)
        if i not in depth_cache:
            depth_cache[i] = rs.layer_depth(i)
        return depth_cache[i]

    return _resample_passes(rs.gl, rs.scene, plan, plan.layout, list(rs.scene.cameras), bands,
                            base_depth, rs.occlusion, options, progress)


def resample_panorama_bands(rs, plan: LayoutPlan, panoramas: Sequence, bands: BandSet,
                            options: TextureOptions, progress: ProgressFn = silent):
    """The band pages of ``plan`` resampled from panoramic line cameras (``panoramas``,
    ``gltex.panoramic.PanoramicCamera``; ``bands`` holds one file per panorama) instead of
    the scene's photos: the same pages, texel coordinates and shader settings, each
    triangle's candidates the panoramas whose label buffers see it
    (``gltex.texturing.panoramas.panorama_layout``), their depth buffers from
    ``gltex.zbuffer.panoramic``. Returns (codes, valid, seen, scale, info) with ``info``
    the panoramas' report (``panorama_layout``)."""
    from gltex.texturing.panoramas import PanoramaDepths, panorama_layout

    layout, info = panorama_layout(rs.gl, rs.scene, plan.layout, panoramas, options,
                                   progress)
    with PanoramaDepths(rs.gl, rs.scene, panoramas) as depths:
        out = _resample_passes(rs.gl, rs.scene, plan, layout, list(panoramas), bands,
                               depths.depth, None, options, progress)
    return (*out, info)


def _resample_passes(gl, scene: Scene, plan: LayoutPlan, layout, cameras: list, bands: BandSet,
                     base_depth, occlusion, options: TextureOptions,
                     progress: ProgressFn = silent):
    """The band passes (three bands each) of ``layout`` (``plan``'s pages and texels; its
    candidates index ``cameras``, whose band files ``bands`` holds): ``base_depth(i)``
    camera i's resampling depth buffer, ``occlusion`` the cameras' detected occlusion or
    None. Returns (codes, valid, seen, scale)."""
    n, nb = len(cameras), bands.n_bands
    ref_res = reference_resolution(plan.placed)
    capacity = layer_capacity(cameras, options)
    passes = [list(range(b, min(b + BANDS_PER_PASS, nb))) for b in range(0, nb, BANDS_PER_PASS)]
    pages = layout.page_sizes
    codes = [np.zeros((h, w, nb), np.uint8) for w, h in pages]
    valid = [np.zeros((h, w, nb), bool) for w, h in pages]
    seen = [np.zeros((h, w), bool) for w, h in pages]
    scale = np.zeros((nb, 2))
    mesh = scene.mesh
    for k, which in enumerate(passes):
        scale[which] = band_range(bands, which)
        missing: dict[int, np.ndarray] = {}

        def load(i, which=which, missing=missing):
            img, miss = _codes(bands.read(i, which), scale[which])
            missing[i] = miss
            occ = None if occlusion is None else occlusion[i]
            if occ is None or not (occ.small > 0).any():
                return img
            return np.dstack([img, occ.alpha()])  # the soft weight, as the RGB layer's

        def depth(i, missing=missing):
            d = base_depth(i)
            miss = missing.get(i)
            if miss is not None and miss.any():
                d = np.where(miss, np.float32(0), d).astype(np.float32)
            return d

        layers = PhotoLayers(gl, cameras, capacity, load, depth)
        try:
            out = resample_pages(gl, layout, mesh.vertices, mesh.faces,
                                 mesh.face_normals, cameras, layers, origin=scene.origin,
                                 gains=np.ones((n, 3)), ref_res=ref_res,
                                 options=plan.resample_options)
        finally:
            layers.release()
        for pg, res in enumerate(out):
            if k == 0:
                seen[pg] = res.color[..., 3] == 255
        fill_pages([res.color for res in out], [res.info for res in out], plan.placed,
                   options)
        for pg, res in enumerate(out):
            c = len(which)
            codes[pg][..., which] = res.color[..., :c]
            valid[pg][..., which] = (res.color[..., 3] > 0)[..., None]
        progress("bands", k + 1, len(passes))
    return codes, valid, seen, scale


def texture_bands(scene: Scene, bands_dir, options: TextureOptions | None = None, *,
                  false_colour: Sequence[int] | None = None, panoramas: Sequence | None = None,
                  gl=None, progress: ProgressFn = silent) -> BandTexture:
    """Texture ``scene`` from its RGB photos and resample the band images of
    ``bands_dir`` (``gltex.io.bands``) onto the same layout (see the module docstring).

    ``panoramas``: panoramic line cameras (``gltex.panoramic.PanoramicCamera`` objects or
    camera.json paths) whose images the bands are, instead of the photos': one band file
    per panorama in ``bands_dir``, named like the camera (its JSON ``name``, else the
    JSON file's stem: ``DIR/panorama.npy`` for ``"name": "panorama"``), at its
    n_columns x n_rows size; each triangle's texels then come from the panoramas that
    see it (``gltex.texturing.panoramas``) on the RGB layout.
    ``false_colour``: the bands (0-based) of ``model_bands.glb``'s layer: three for an
    R, G, B composite or one for a colour map; default the first, middle and last band
    (one band: itself; two: both and the first again). Band files are checked before
    any texturing (InputError naming the file). Returns a ``BandTexture``.
    """
    from gltex.texturing.resident import ResidentScene

    options = options or TextureOptions()
    pano = None
    if panoramas is not None:
        from gltex.texturing.panoramas import read_panoramas

        pano = read_panoramas(panoramas)
    bands = open_band_set(bands_dir, scene.cameras if pano is None else pano)
    nb = bands.n_bands
    if false_colour is None:
        false_colour = (0,) if nb == 1 else (0, nb // 2 if nb > 2 else 1, nb - 1 if nb > 2 else 0)
    false_colour = tuple(int(b) for b in false_colour)
    if len(false_colour) not in (1, 3) or not all(0 <= b < nb for b in false_colour):
        raise InputError(f"false colour bands must be 1 or 3 indices in 0..{nb - 1}, "
                         f"got {list(false_colour)}", Path(bands_dir))
    pano_info = None
    with ResidentScene(scene, options, gl=gl, retain=True) as rs:
        rgb = rs.texture(progress)
        plan = rs.plan  # the LayoutPlan the RGB pages were resampled on
        if pano is None:
            codes, valid, seen, scale = resample_bands(rs, plan, bands, options, progress)
        else:
            codes, valid, seen, scale, pano_info = resample_panorama_bands(
                rs, plan, pano, bands, options, progress)
    inside = sum(int((s | v.any(-1)).sum()) for s, v in zip(seen, valid))
    report = {
        "n_bands": nb, "bands": list(bands.names),
        "scale": [[float(a), float(b)] for a, b in scale],
        "false_colour": {"bands": [bands.names[b] for b in false_colour],
                         "kind": "colour map (turbo)" if len(false_colour) == 1
                         else "R, G, B composite",
                         "stretch": "2nd to 98th percentile of the valid texels"},
        "layout": "the RGB texture's (same pages, UVs, candidate photos, depth buffers)",
        "gains": "none (1): the RGB exposure gains are not applied to the bands",
        "quantisation": "8-bit per band over its (min, max): step (max - min) / 255",
        "texels_seen": int(sum(int(s.sum()) for s in seen)),
        "texels_with_value": inside,
        "band_files": [str(p) for p in bands.paths],
        "unseen_rgb": list(options.unseen_rgb),
    }
    if pano_info is not None:
        report["layout"] = ("the RGB texture's (same pages, UVs, shader settings); "
                            "candidates: the panoramas that see each triangle")
        report["panoramas"] = pano_info
    rgb.report["bands"] = {"n_bands": nb, "sidecar": "bands.json"}
    return BandTexture(rgb, codes, valid, seen, scale, list(bands.names), false_colour, report)
