"""The stages of texturing a scene: façades, visibility, colour gains, layout,
resampling, holes, the model and its report.

The orchestration that runs them in order is ``gltex.texturing.resident.ResidentScene``
(``texture_scene`` = a resident scene used once), behind ``gltex.texture``, ``gltex
texture``, ``gltex demo`` and the service's texture jobs. Photos are streamed through a
bounded decode cache and a bounded set of GPU layers, so memory does not grow with the
number of photos.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from gltex.errors import InputError
from gltex.facades import FacadeSegmentation, facades_from_groups, segment_facades
from gltex.options import TextureOptions
from gltex.progress import ProgressFn, silent
from gltex.scene import Scene
from gltex.texturing.colour import (
    ColourObservations,
    sample_surface_points,
    solve_gains,
)
from gltex.texturing.facade_layout import PAD, layout_facades
from gltex.texturing.holes import fill_page, fill_rect, page_scratch
from gltex.texturing.layers import layers_for_budget
from gltex.texturing.model import TexturedModel
from gltex.texturing.resample import ResampleOptions


@dataclass
class TextureResult:
    """model: the textured model; report: the sidecar JSON content; photo_of_face: atlas
    mode's chosen photo per triangle (n_faces,), -1 untextured (None in façade mode)."""

    model: TexturedModel
    report: dict = field(default_factory=dict)
    photo_of_face: np.ndarray | None = None

    def save(self, out_dir, formats=("glb",), *, crs: str | None = None,
             thumbnail_size: int | None = 512, up=None, gl=None,
             progress: ProgressFn = silent) -> dict:
        """Write the model into ``out_dir``: model.glb (always) and the other
        ``formats`` ("obj", "dae", "citygml"), a thumbnail ``thumbnail_size`` px wide
        (None or 0: none) and model.json (the report), each atomically, model.json last.
        ``crs``: the CRS of the world frame (e.g. "EPSG:2154") recorded in the files.
        ``up``: the thumbnail's up direction (None: the model's, ``model.up``, which the
        glb states). Returns {kind: path}."""
        from gltex.texturing.output import write_outputs

        self.model.crs = crs
        return write_outputs(self, out_dir, formats, gl=gl, thumbnail_size=thumbnail_size,
                             up=up, progress=progress)


def segment_scene(scene: Scene, options: TextureOptions) -> FacadeSegmentation:
    """The scene's planar façades: its given ``facade_groups`` when it has them, else
    region growing (``segment_facades``) with the options' tolerances, and in façade
    mode the small regions gathered into charts (``chart_max_faces``)."""
    if scene.facade_groups is not None:
        return facades_from_groups(scene.mesh, scene.facade_groups, up=scene.up)
    v = scene.mesh.vertices
    diag = float(np.linalg.norm(v.max(0) - v.min(0)))
    tol = options.facade_dist_tol or 1e-3 * diag
    charts = options.chart_max_faces if options.mode == "facade" else 0
    return segment_facades(scene.mesh, angle_tol_deg=options.facade_angle_tol_deg,
                           dist_tol=tol, up=scene.up, chart_max_faces=charts,
                           chart_angle_deg=options.chart_angle_deg)


def facade_index_of_faces(seg: FacadeSegmentation) -> np.ndarray:
    """(m,) façade of every triangle for visibility; triangles of no façade get
    ``len(seg.facades)`` (one extra group)."""
    n_facades = len(seg.facades)
    return np.where(seg.facade_of_face >= 0, seg.facade_of_face, n_facades)


def colour_observers(vertices: np.ndarray, faces: np.ndarray, options: TextureOptions
                     ) -> tuple[ColourObservations, ColourObservations]:
    """Empty (surface-sample, triangle-centroid) colour observations: the first feeds the
    gains, the second the photo-consistency of each triangle across photos."""
    pts, pts_face = sample_surface_points(vertices, faces, options.colour_points)
    obs = ColourObservations(pts, pts_face)
    centroid_obs = ColourObservations(vertices[faces].mean(axis=1),
                                      np.arange(len(faces), dtype=np.int64))
    return obs, centroid_obs


def check_visibility(scene: Scene, vis) -> list[str]:
    """Raise InputError when no photo sees the mesh; return the photos that see nothing."""
    if vis.pixel_counts.nnz == 0:
        raise InputError("no photo sees any triangle of the mesh: check that the COLMAP model "
                         "and the mesh are in the same world frame", scene.mesh.source)
    return [c.name for c, n in zip(scene.cameras, vis.pixel_counts.getnnz(axis=1)) if n == 0]


def scene_gains(obs: ColourObservations, n_photos: int, options: TextureOptions
                ) -> np.ndarray:
    """(n_photos, 3) exposure gains (ones without colour adjustment)."""
    return (solve_gains(obs, n_photos) if options.colour_adjust
            else np.ones((n_photos, 3)))


def layer_capacity(cameras, options: TextureOptions) -> int:
    """GPU photo layers the run uses (the façade layout bounds photos per façade by it)."""
    w = max(c.intrinsics.width for c in cameras)
    h = max(c.intrinsics.height for c in cameras)
    return layers_for_budget(w, h, options.photo_budget_bytes, len(cameras))


@dataclass
class LayoutPlan:
    """What the layout stage decided: the PageLayout to resample, per-rectangle
    placements (FacadeTexture or Chart), face UVs (m, 3, 2) glTF convention (NaN where
    untextured), the shader settings and extra report items (photo_of_face, ...)."""

    layout: object
    placed: list
    uvs: np.ndarray
    resample_options: ResampleOptions
    extra: dict


# Façade mode's anchors (the photo each texel's robust blend is checked against) are each
# triangle's cheapest photo by the atlas data term, without the atlas MRF's smoothness:
# held out, Sceaux mesh.ply 00003 19.83 dB (19.39 with 2 alpha-expansion passes), 00007
# 19.74 (19.74); mesh_refine.ply 20.80 (20.93) and 20.86 (20.85); the default sample
# 29.70 (29.61), and 30.60 (28.36) over the points the tree hides in one of their three
# best photos: a smooth labelling spreads a photo that shows the tree over the wall
# around it. The graph cuts took 2.6 s of mesh_refine's 175k triangles.


def plan_layout(scene: Scene, seg: FacadeSegmentation, vis, gains: np.ndarray,
                centroid_obs: ColourObservations, options: TextureOptions, capacity: int
                ) -> LayoutPlan:
    """Choose photos and place every façade (or chart) into texture pages (CPU only)."""
    mesh, cameras = scene.mesh, scene.cameras
    vertices, faces = mesh.vertices, mesh.faces
    extra = {}
    if options.mode == "facade":
        from gltex.texturing.atlas import (
            cheapest_photos,
            colour_deviation,
            data_costs,
            suspect_photos,
        )

        # the photo-consistency deviations, shared by the suspects and the anchors' costs
        deviation = (colour_deviation(centroid_obs, gains, len(faces))
                     if centroid_obs.photo else None)
        suspect = suspect_photos(centroid_obs, gains, len(faces), len(cameras),
                                 deviation=deviation)
        anchor = None
        if options.robust:
            anchor = cheapest_photos(data_costs(vis, centroid_obs, gains, cameras=cameras,
                                                vertices=vertices, faces=faces,
                                                deviation=deviation))
        layout, placed, uvs = layout_facades(seg, vis, cameras, vertices, faces,
                                             gsd=options.gsd, page_size=options.page_size,
                                             max_texels=options.max_texels, suspect=suspect,
                                             anchor=anchor, max_photos_per_facade=capacity)
        extra["suspect_pairs"] = int(suspect.nnz)
        resample_opts = ResampleOptions(max_angle_deg=min(options.max_angle_deg + 0.5, 89.9),
                                        robust=options.robust)
    else:
        from gltex.texturing.atlas import layout_atlas

        layout, placed, uvs, labels, energy = layout_atlas(
            vis, cameras, vertices, faces, mesh=mesh, gains=gains, centroid_obs=centroid_obs,
            page_size=options.page_size, max_texels=options.max_texels,
            smoothness=options.smoothness)
        extra["mrf_energy"] = energy
        extra["photo_of_face"] = labels
        resample_opts = ResampleOptions(max_angle_deg=89.0, robust=False, best_only=True)
    return LayoutPlan(layout, placed, uvs, resample_opts, extra)


def reference_resolution(placed: list) -> float:
    """Texels per metre the resampling weights photos against (median over rectangles)."""
    gsd_values = [p.gsd for p in placed] or [1.0]
    return 1.0 / float(np.median(gsd_values))


def max_hole_texels(width: int, height: int, options: TextureOptions) -> int:
    """The largest hole (texels) inpainted in a placed rectangle of ``width`` x ``height``
    texels: ``options.max_hole_texels``, else 0.5 % of the rectangle inside its padding
    (at least 64)."""
    inner = (width - 2 * PAD) * (height - 2 * PAD)
    return options.max_hole_texels or max(64, int(0.005 * inner))


def fill_placed(color: np.ndarray, info: np.ndarray, p, options: TextureOptions):
    """Fill the holes of one placed rectangle of a page in place (``color``/``info`` are
    the page's arrays); returns its FillStats."""
    sl = np.s_[p.y:p.y + p.height, p.x:p.x + p.width]
    return fill_rect(color[sl], info[sl], max_hole_texels(p.width, p.height, options),
                     options.unseen_rgb, pad=PAD)


def fill_pages(colors: list, infos: list, placed: list, options: TextureOptions) -> list:
    """``fill_placed`` of every placed rectangle, page by page (``fill_page``: the same
    texels); ``colors`` / ``infos`` the pages' arrays, filled in place. Returns the
    FillStats in the order of ``placed``."""
    stats = [None] * len(placed)
    scratch = page_scratch(max((c.shape[:2] for c in colors), key=lambda s: s[0] * s[1],
                               default=(0, 0)))
    for page, (color, info) in enumerate(zip(colors, infos)):
        ks = [k for k, p in enumerate(placed) if p.page == page]
        if not ks:
            continue
        rects = np.array([(placed[k].x, placed[k].y, placed[k].width, placed[k].height)
                          for k in ks], np.int64).reshape(-1, 4)
        max_hole = [max_hole_texels(placed[k].width, placed[k].height, options) for k in ks]
        for k, s in zip(ks, fill_page(color, info, rects, max_hole, options.unseen_rgb,
                                      pad=PAD, scratch=scratch)):
            stats[k] = s
    return stats


def build_model(scene: Scene, seg: FacadeSegmentation, plan: LayoutPlan,
                textures: list[np.ndarray], options: TextureOptions) -> TexturedModel:
    """The TexturedModel of a layout and its filled texture pages (no metadata yet)."""
    mesh = scene.mesh
    face_texture = np.full(len(mesh.faces), -1, np.int32)
    face_texture[plan.layout.face] = plan.layout.page
    uvs = np.where(np.isnan(plan.uvs), 0.0, plan.uvs)
    prefix = "facades" if options.mode == "facade" else "atlas"
    return TexturedModel(
        vertices=mesh.vertices, faces=mesh.faces, face_uvs=uvs, face_texture=face_texture,
        textures=list(textures),
        texture_names=[f"{prefix}_{i:02d}" for i in range(len(textures))],
        facade_of_face=seg.facade_of_face,
        facade_kinds=[f.kind for f in seg.facades], origin=scene.origin, up=scene.up)


def finish_report(report: dict, blind: list[str], extra: dict) -> dict:
    """Add the visibility and layout items to ``_report``'s dict (in place)."""
    report["photos_seeing_nothing"] = blind
    if "suspect_pairs" in extra:
        report["inconsistent_photo_triangle_pairs"] = extra["suspect_pairs"]
    if "mrf_energy" in extra:
        report["mrf_energy"] = [round(e, 3) for e in extra["mrf_energy"]]
        report["n_charts"] = report["n_textured_rects"]
    return report


def _report(scene, seg, placed, rect_stats, gains, options, timings, cache, layers) -> dict:
    names = scene.image_names
    inside = sum(s.inside for s in rect_stats)
    seen = sum(s.seen for s in rect_stats)
    filled = sum(s.filled for s in rect_stats)
    unseen = sum(s.unseen for s in rect_stats)
    opts = asdict(options)
    opts["unseen_rgb"] = list(options.unseen_rgb)
    return {
        "options": opts,
        "n_faces": int(scene.mesh.n_faces),
        "n_photos": len(names),
        "photos_missing": list(scene.missing_photos),
        "photos_masked": list(filter(set(scene.masked_photos).__contains__, names)),
        "input_notes": list(scene.notes),  # what loading did to usable input
        "up": [float(x) for x in scene.up],
        "up_source": scene.up_source,
        "n_facades": len(seg.facades),
        "n_textured_rects": len(placed),
        "texels_inside": int(inside),
        "coverage_seen": seen / inside if inside else 0.0,
        "coverage_after_fill": (seen + filled) / inside if inside else 0.0,
        "texels_unseen": int(unseen),
        "faces_untextured": int(scene.mesh.n_faces - sum(len(p.faces) for p in placed)),
        "gains": {n: [round(float(x), 4) for x in g] for n, g in zip(names, gains)},
        "rects": [{
            "name": p.label, "page": p.page, "n_faces": int(len(p.faces)), "rect": [p.x, p.y, p.width, p.height],
            "gsd_m": p.gsd, "gsd_best_photo_m": p.gsd_photo,
            "photos": [names[i] for i in p.candidates],
            "coverage": s.coverage, "filled_texels": s.filled, "unseen_texels": s.unseen,
        } for p, s in zip(placed, rect_stats)],
        "photo_cache": {"hits": cache.hits, "misses": cache.misses},
        "gpu_photo_layers": {"capacity": layers.capacity, "uploads": layers.uploads,
                             "depths_reused": layers.depths_reused},
        "timings_s": {k: round(v, 3) for k, v in timings.items()},
    }
