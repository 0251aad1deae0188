"""A scene kept resident for fast re-texturing after pose updates.

``ResidentScene`` runs the stages of gltex.texturing.pipeline and keeps
their products: per-camera visibility rows and colour observations, the GPU photo layers
(photos + metric depth buffers), and for every texture rectangle (façade or atlas chart)
its raw resampling output, its filled texels and what they were made from
(gltex.texturing.rect_update). After ``update_poses`` a ``retexture`` call

1. re-renders the label buffers of the changed cameras only (their visibility rows and
   colour observations; the other cameras' rows are reused as they are),
2. re-solves the exposure gains of the moved photos with the other photos' gains held
   (``retexture(rebalance=True)`` re-solves them all, as a full run does) and re-runs the
   CPU layout stage exactly as a full run would, so the layout (pages, rectangles, UVs)
   is the full run's,
3. per rectangle: reuses its texels when nothing they depend on changed but a common
   gain factor of its photos (texels scaled); resamples only the triangles whose
   inputs changed (candidate photos, anchor photo, a moved candidate photo -- before or
   after the update, both are compared --, a gain that moved apart from the others by
   more than ``gain_tolerance``), in windows around clusters of them (sparse clusters
   split into tiles), drawn at their own places in pages as large as the layout's (so
   they rasterise exactly as in a full run), and redoes hole filling where it
   can differ from the old one (``refill_changed``: exact nearest-colour and hole
   classification over the rectangle, updated from the kept HoleMap around what changed,
   only the texels whose inputs changed recomputed and the small-hole clusters among
   them inpainted again where their inputs changed); or resamples it whole when its
   size, triangles or texel coordinates changed (filled by ``fill_rect_fast``, the same
   texels as ``fill_rect``).

With ``rebalance`` the result equals a full ``texture_scene`` run with the same poses up
to the gain tolerance and 8-bit rounding of scaled texels; without, it differs from one by
the held gains only (the other photos keep their exposure, so what they alone colour is
not redrawn). ``texture()`` is a full run and
gives exactly ``texture_scene``'s model.

``texture_scene`` (``gltex.texture``) is this orchestration used once: a ResidentScene
with ``retain=False`` fills the holes in place in the resampled pages and keeps no
per-rectangle state, so a one-shot run holds no more memory than it needs.

Not thread-safe: use a ResidentScene from the thread that owns the GL context.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from gltex.arrays import unique_values
from gltex.blas import single_threaded_blas
from gltex.camera import Camera, Pose
from gltex.errors import InputError
from gltex.gl.context import GLContext, get_context
from gltex.io.masks import observation_labels, resampling_depth
from gltex.io.photos import PhotoCache
from gltex.progress import ProgressFn, silent
from gltex.scene import Scene
from gltex.texturing.colour import ColourObservations, solve_gains
from gltex.texturing.layers import BYTES_PER_TEXEL, PhotoLayers
from gltex.texturing.pipeline import (
    LayoutPlan, TextureOptions, TextureResult, _report, build_model, check_visibility,
    colour_observers, facade_index_of_faces, fill_pages, finish_report, layer_capacity,
    max_hole_texels, plan_layout, reference_resolution, scene_gains, segment_scene)
from gltex.texturing.facade_layout import PAD
from gltex.texturing.rect_update import (Decision, RectState, composite, decide, dirty_windows,
                                       fill_rect_fast, make_state, moved, refill_changed, scaled)
from gltex.texturing.resample import resample_pages
from gltex.texturing.threads import Prefetch
from gltex.zbuffer import CullingOptions, LabelDepthRenderer, Visibility, compute_visibility
from gltex.zbuffer.culling import face_geometry
from gltex.zbuffer.occluders import (DetectionSettings, OcclusionMask, detect_occluders,
                                     save_occlusion_masks)
from gltex.zbuffer.products import is_panoramic, panoramic_buffers

PREFETCH_PHOTOS = 2  # photos the visibility pass decodes ahead of the one it renders, and
# the photo layers ahead of the one they upload (PhotoLayers' prefetch)
DEFAULT_GAIN_TOLERANCE = 0.006  # relative spread: +-0.3 %, under 0.8 of a level at 255


@dataclass(frozen=True)
class _CameraProducts:
    """What one camera's label buffer gave: its visibility row (culled pixel counts),
    its façade coverage column and its colour observations (chunks as
    ColourObservations.add appends them)."""

    faces: np.ndarray        # (k,) int32 triangles seen
    counts: np.ndarray       # (k,) int32 their pixel counts
    coverage: np.ndarray     # (n_groups,) float64 fraction of each façade's area seen
    obs: tuple               # (photo, point, rgb) chunks, surface sample points
    centroid_obs: tuple      # same for the triangle centroids

    @property
    def nbytes(self) -> int:
        chunks = [a for c in (self.obs, self.centroid_obs) for part in c for a in part]
        return int(self.faces.nbytes + self.counts.nbytes + self.coverage.nbytes
                   + sum(a.nbytes for a in chunks))


def _rect_key(p) -> tuple:
    """Identity of a rectangle across layouts: the façade, or the chart's photo + faces."""
    if hasattr(p, "facade_id"):
        return ("facade", int(p.facade_id))
    return ("chart", int(p.photo), np.asarray(p.faces).tobytes())


class ResidentScene:
    """A scene whose texturing products stay in memory for re-texturing.

    ``memory_budget_bytes`` bounds what is held: GPU photo layers (kept between calls
    when they fit), decoded photos (LRU cache in what is left), texture pages and the
    per-camera products. ``gain_tolerance``: relative gain change of a photo below which
    rectangles it feeds are reused.
    """

    def __init__(self, scene: Scene, options: TextureOptions | None = None, *,
                 gl: GLContext | None = None, memory_budget_bytes: int = 2_000_000_000,
                 gain_tolerance: float = DEFAULT_GAIN_TOLERANCE, retain: bool = True):
        options = options or TextureOptions()
        if not scene.cameras:
            raise InputError("the scene has no cameras")
        if not memory_budget_bytes > 0:
            raise InputError(f"memory budget must be positive, got {memory_budget_bytes}")
        self.gl = gl or get_context()
        self.options = options
        self.memory_budget_bytes = int(memory_budget_bytes)
        self.gain_tolerance = float(gain_tolerance)
        self.retain = bool(retain)
        self._scene = scene
        self._cameras: list[Camera] = list(scene.cameras)
        n = len(self._cameras)
        self._index: dict[str, list[int]] = {}
        for i, cam in enumerate(self._cameras):
            self._index.setdefault(cam.name, []).append(i)
        mesh = scene.mesh
        self._vertices, self._faces = mesh.vertices, mesh.faces
        with single_threaded_blas():
            t0 = time.perf_counter()
            self._seg = segment_scene(scene, options)
            self._init_timings = {"facades_s": time.perf_counter() - t0}  # for the first run
            self._facade_of_face = facade_index_of_faces(self._seg).astype(np.int32)
            self._face_areas = face_geometry(self._vertices, self._faces)[2]
            obs, cobs = colour_observers(self._vertices, self._faces, options)
        self._obs_points = (obs.points, obs.point_face)
        self._cobs_points = (cobs.points, cobs.point_face)
        self._capacity = layer_capacity(self._cameras, options)
        self._products: list[_CameraProducts | None] = [None] * n
        self._pose_version = [0] * n
        self._changed: set[int] = set()   # poses changed since the last texture run
        self._renderer: LabelDepthRenderer | None = None
        self._pano_renderer = None  # PanoramicLabelDepthRenderer, for panoramic cameras
        self._layers: PhotoLayers | None = None
        self._plan: LayoutPlan | None = None
        self._rects: dict[tuple, RectState] = {}
        self._cache = PhotoCache(self._photo_cache_budget())
        self._gains: np.ndarray | None = None
        # detected occluders (gltex.zbuffer.occluders) per camera, and for the cameras
        # that have them, the pixels kept (True = use) and the blending weight
        self._occlusion: list[OcclusionMask] | None = None
        self._occ_keep: dict[int, np.ndarray] = {}
        self._occ_poses: list[int] | None = None
        self._closed = False

    # --- public API ------------------------------------------------------------------------

    @property
    def scene(self) -> Scene:
        """The scene with the current poses."""
        return self._scene

    def update_poses(self, poses: dict[str, Pose]) -> set[str]:
        """Replace the poses (cam_from_world) of the named photos; returns the names whose
        pose actually changed. InputError for an unknown or ambiguous name or a pose
        that is not a finite proper rotation + translation; nothing changes then."""
        self._check_open()
        new = {}
        for name, pose in poses.items():
            idx = self._index.get(name)
            if not idx:
                raise InputError(f"unknown photo {name!r}: not a camera of this scene")
            if len(idx) > 1:
                raise InputError(f"photo name {name!r} is used by {len(idx)} cameras")
            if not isinstance(pose, Pose):
                raise InputError(f"pose of {name!r} must be a gltex.camera.Pose, "
                                 f"got {type(pose).__name__}")
            R = np.asarray(pose.R, dtype=np.float64)
            t = np.asarray(pose.t, dtype=np.float64)
            if R.shape != (3, 3) or t.shape != (3,) or not (np.isfinite(R).all()
                                                           and np.isfinite(t).all()):
                raise InputError(f"pose of {name!r} contains NaN or inf or has a wrong shape")
            new[idx[0]] = Pose(R, t)  # validates the rotation
        changed = set()
        for i, pose in new.items():
            old = self._cameras[i]
            if np.array_equal(old.pose.R, pose.R) and np.array_equal(old.pose.t, pose.t):
                continue
            self._cameras[i] = (old.with_pose(pose) if is_panoramic(old)
                                else Camera(old.intrinsics, pose, old.name))
            self._products[i] = None
            self._pose_version[i] += 1
            self._changed.add(i)
            changed.add(old.name)
        if changed:
            self._scene = self._scene.with_cameras(self._cameras)
            if self._layers is not None:
                self._layers.cameras = list(self._cameras)
                self._layers.invalidate(self._index[n][0] for n in changed)
        return changed

    def texture(self, progress: ProgressFn = silent) -> TextureResult:
        """Full run: every rectangle resampled; the model equals ``texture_scene``'s.
        Cameras whose label buffers are already held are not rendered again."""
        with single_threaded_blas():
            return self._run(progress, full=True)

    def retexture(self, progress: ProgressFn = silent, *,
                  rebalance: bool = False) -> TextureResult:
        """Re-texture after ``update_poses``: only changed cameras re-rendered, only the
        rectangles that depend on them (or on changed gains) resampled.

        The exposure gains of the photos whose pose changed are re-solved with the other
        photos' gains held as the last run left them, so only what the moved photos feed
        changes. ``rebalance``: re-solve every photo's gain from all observations, as a full
        run does (the result then equals ``texture()`` with the same poses, up to the gain
        tolerance)."""
        with single_threaded_blas():
            return self._run(progress, full=self._plan is None, rebalance=rebalance)

    @property
    def plan(self) -> LayoutPlan | None:
        """The layout the last run resampled (pages, texel coordinates, candidate photos,
        shader settings), None before the first run; other resampling passes on the same
        layout (``gltex.texturing.bands``) read it."""
        return self._plan

    def layer_depth(self, i: int) -> np.ndarray:
        """Camera i's metric depth buffer (H, W) float32 as its resampling layer takes it:
        0 where its user mask or its detected occluders leave the photo out, grown by one
        pixel (``resampling_depth``)."""
        self._check_open()
        return self._depth(i)

    @property
    def occlusion(self) -> list[OcclusionMask] | None:
        """The detected occlusion of every camera (``OcclusionMask``, reduced grid), or
        None before the first run or with ``detect_occluders`` off."""
        return self._occlusion

    def memory_bytes(self) -> int:
        """Estimate of the memory held (host and GPU), bytes."""
        total = sum(p.nbytes for p in self._products if p is not None)
        total += sum(s.nbytes for s in self._rects.values())
        total += getattr(self._cache, "_bytes", 0)
        if self._layers is not None:
            total += self._layers.nbytes()
        total += self._renderer_bytes()
        total += sum(a.nbytes for a in (*self._obs_points, *self._cobs_points,
                                        self._facade_of_face, self._face_areas))
        if self._plan is not None:
            lay = self._plan.layout
            total += lay.face.nbytes + lay.texel.nbytes + self._plan.uvs.nbytes
            total += 8 * 8 * len(lay.candidates)
        total += self._vertices.nbytes + self._faces.nbytes
        return int(total)

    def close(self) -> None:
        """Release the GPU resources and drop everything held (idempotent)."""
        if self._closed:
            return
        self._closed = True
        self._release_layers()
        if self._renderer is not None:
            self._renderer.release()
            self._renderer = None
        if self._pano_renderer is not None:
            self._pano_renderer.release()
            self._pano_renderer = None
        self._cache = PhotoCache(0)
        self._products = [None] * len(self._cameras)
        self._rects, self._plan = {}, None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # --- stages ----------------------------------------------------------------------------

    def _check_open(self):
        if self._closed:
            raise InputError("this resident scene was closed")

    def _photo(self, i: int) -> np.ndarray:
        cam = self._cameras[i]
        return self._cache.get(self._scene.photo_path(cam), cam.intrinsics.size)

    def _layer_photo(self, i: int, rgb: np.ndarray | None = None) -> np.ndarray:
        """Photo i (``rgb``, when the caller has it decoded) for its resampling layer:
        RGB, or RGBA whose alpha is the soft weight of the detected occlusion (255 =
        clear; resample.frag multiplies it in)."""
        rgb = self._photo(i) if rgb is None else rgb
        occ = None if self._occlusion is None else self._occlusion[i]
        if occ is None or not (occ.small > 0).any():
            return rgb
        rgba = np.empty(rgb.shape[:2] + (4,), np.uint8)
        rgba[..., :3] = rgb
        rgba[..., 3] = occ.alpha()
        return rgba

    def _mask(self, i: int) -> np.ndarray | None:
        """Photo i's effective mask, True = use the pixel: its user mask (``Scene.mask``)
        AND NOT its detected occluders (hard cut, ``OcclusionMask.keep_mask``); None when
        it has neither."""
        user = self._scene.mask(self._cameras[i])
        occ = self._occ_keep.get(i)
        if occ is None:
            return user
        return occ if user is None else (user & occ)

    def _ensure_renderer(self) -> LabelDepthRenderer:
        if self._renderer is None:
            self._renderer = LabelDepthRenderer(self.gl, self._vertices, self._faces,
                                                self._scene.origin,
                                                occluders=self._scene.occluder_geometry)
        return self._renderer

    def _depth(self, i: int) -> np.ndarray:
        """Photo i's depth buffer for its resampling layer: 0 (rejected by the depth test)
        where its effective mask (``_mask``: user mask and detected occluders) ignores the
        photo, grown by one pixel (``resampling_depth``)."""
        cam = self._cameras[i]
        if is_panoramic(cam):  # a panoramic line camera: its own renderer (gltex.panoramic)
            buf = panoramic_buffers(self._ensure_panoramic_renderer(), cam, len(self._faces))
            return resampling_depth(buf.depth, self._mask(i))
        return resampling_depth(self._ensure_renderer().render(cam, with_labels=False).depth,
                                self._mask(i))

    def _ensure_panoramic_renderer(self):
        if self._pano_renderer is None:
            from gltex.zbuffer.panoramic import PanoramicLabelDepthRenderer

            self._pano_renderer = PanoramicLabelDepthRenderer(
                self.gl, self._vertices, self._faces, self._scene.origin)
        return self._pano_renderer

    def _solve_gains(self, obs, moved: list[int], everything: bool) -> np.ndarray:
        """(n, 3) exposure gains: all re-solved (``everything``, or no earlier run), else
        those of the ``moved`` cameras with the others held at the last run's."""
        if everything or self._gains is None or not self.options.colour_adjust:
            return scene_gains(obs, len(self._cameras), self.options)
        held = self._gains.copy()
        held[moved] = np.nan
        return solve_gains(obs, len(self._cameras), held=held)

    def _occluder_report(self) -> dict:
        """What model.json says about detection: on or off, and per photo with detected
        occluders the fraction of its pixels left out."""
        if self._occlusion is None:
            return {"detected": False}
        return {"detected": True, "method": "neighbours warped through the mesh "
                "(gltex.zbuffer.occluders)", "neighbours": self.options.occluder_neighbours,
                "points3d": self.options.occluder_points3d,
                "ignored_fraction": {self._cameras[i].name: round(float(1 - k.mean()), 5)
                                     for i, k in sorted(self._occ_keep.items())}}

    def _detect(self, progress: ProgressFn) -> None:
        """Detect the off-model occluders of every photo (``detect_occluders``) when the
        option is on and the poses changed since the last detection; the cameras whose
        effective mask changed lose their products and resampling layers."""
        opts = self.options
        if not opts.detect_occluders or self._occ_poses == self._pose_version:
            return
        rend = self._ensure_renderer()
        pts, pface = self._obs_points
        settings = DetectionSettings(neighbours=opts.occluder_neighbours,
                                     grid=opts.occluder_grid, tol=opts.occluder_tol,
                                     points3d=opts.occluder_points3d)

        def buffers(camera):  # the reduced grid's camera
            b = rend.render(camera)
            return b.labels, b.depth

        normals = self._scene.mesh.face_normals
        masks = detect_occluders(
            self.gl, self._cameras, normals, pts, normals[pface], self._photo, buffers,
            lambda i: self._scene.mask(self._cameras[i]), origin=self._scene.origin,
            settings=settings, progress=progress)
        keep = {}
        for i, m in enumerate(masks):
            if (m.small >= 0.5).any():
                k = m.keep_mask(settings.grow)
                if not k.all():
                    keep[i] = k
        old = self._occlusion
        for i in range(len(self._cameras)):
            same = (old is not None and np.array_equal(old[i].small, masks[i].small))
            if not same:
                self._products[i] = None
                if self._layers is not None:
                    self._layers.invalidate([i])
        self._occlusion, self._occ_keep = masks, keep
        self._occ_poses = list(self._pose_version)
        if opts.occlusion_dir is not None:
            save_occlusion_masks(opts.occlusion_dir, self._cameras, masks)

    def _render_cameras(self, which: list[int], progress: ProgressFn) -> None:
        """Label buffers of ``which`` reduced to their per-camera products. The depth
        buffer rendered in the same pass goes straight into the camera's GPU photo layer
        with its photo (``PhotoLayers.put``, while layers are free), or else into the
        layers' depth store while it has room (``PhotoLayers.keep``), so resampling does
        not render it again."""
        if not which:
            return
        opts = self.options
        layers = self._ensure_layers()
        cams = [self._cameras[i] for i in which]
        chunks: dict[int, tuple] = {}
        # effective masks of the cameras (user AND NOT detected occluders), as read
        any_mask = self._scene.mask_dir is not None or any(i in self._occ_keep for i in which)
        mask_of, held = ((lambda j: self._mask(which[j])) if any_mask else None), {}

        def mask(j):
            held[j] = mask_of(j)
            return held[j]

        def on_buffers(j, cam, buf):
            i = which[j]
            rgb = photos.take(j)
            obs = ColourObservations(*self._obs_points)
            cobs = ColourObservations(*self._cobs_points)
            keep = held.pop(j, None)
            # labels are 0 where masked; the observations' 3x3 windows need one more pixel
            labels = observation_labels(buf.labels, keep)
            if opts.colour_adjust:
                obs.add(i, cam, labels, rgb)
            cobs.add(i, cam, labels, rgb)
            chunks[i] = ((tuple(obs.photo), tuple(obs.point), tuple(obs.rgb)),
                         (tuple(cobs.photo), tuple(cobs.point), tuple(cobs.rgb)))
            # the depth is already 0 where masked: resampling_depth grows that by a pixel,
            # as _depth does for the layer; with no layer free it may be kept in host
            # memory for the photo's first upload (PhotoLayers.keep)
            depth = resampling_depth(buf.depth, keep)
            if not layers.put(i, self._layer_photo(i, rgb), depth):
                layers.keep(i, depth)
        # the next photos decode on the thread pool while GL renders this one's buffers
        with Prefetch(self._photo, which, PREFETCH_PHOTOS) as photos:
            vis = compute_visibility(self.gl, self._vertices, self._faces, cams,
                                     origin=self._scene.origin,
                                     facade_of_face=self._facade_of_face,
                                     options=CullingOptions(max_angle_deg=opts.max_angle_deg),
                                     with_depth=True, on_buffers=on_buffers,
                                     occluders=self._scene.occluder_geometry,
                                     masks=None if mask_of is None else mask,
                                     progress=progress)
        counts = vis.pixel_counts.tocsr()
        for j, i in enumerate(which):
            row = counts.getrow(j)
            self._products[i] = _CameraProducts(
                row.indices.astype(np.int32), row.data.astype(np.int32),
                np.array(vis.facade_coverage[:, j]), *chunks[i])

    def _visibility(self) -> Visibility:
        """The Visibility ``compute_visibility`` gives over all cameras, from the rows."""
        prods = self._products
        n, m = len(prods), len(self._faces)
        rows = np.concatenate([np.full(p.faces.size, i, np.int32) for i, p in enumerate(prods)])
        cols = np.concatenate([p.faces for p in prods])
        vals = np.concatenate([p.counts for p in prods])
        counts = sp.csr_matrix((vals, (rows, cols)), shape=(n, m), dtype=np.int32)
        coverage = np.stack([p.coverage for p in prods], axis=1)
        return Visibility(image_names=[c.name for c in self._cameras], pixel_counts=counts,
                          facade_of_face=self._facade_of_face, facade_images=coverage > 0,
                          facade_coverage=coverage, face_areas=self._face_areas)

    def _observations(self) -> tuple[ColourObservations, ColourObservations]:
        """Colour observations of all cameras, in camera order (as a full run adds them)."""
        obs = ColourObservations(*self._obs_points)
        cobs = ColourObservations(*self._cobs_points)
        for p in self._products:
            for target, (ph, pt, rgb) in ((obs, p.obs), (cobs, p.centroid_obs)):
                target.photo.extend(ph)
                target.point.extend(pt)
                target.rgb.extend(rgb)
        return obs, cobs

    def _ensure_layers(self) -> PhotoLayers:
        if self._layers is None:
            self._layers = PhotoLayers(self.gl, self._cameras, self._capacity,
                                       self._layer_photo, self._depth,
                                       depth_store_bytes=self._depth_store_budget(),
                                       prefetch=PREFETCH_PHOTOS)
        return self._layers

    def _release_layers(self):
        if self._layers is not None:
            self._layers.release()
            self._layers = None

    def _run(self, progress: ProgressFn, *, full: bool, rebalance: bool = False
             ) -> TextureResult:
        """One texturing run: the stages of gltex.texturing.pipeline in order, reusing
        what the pose updates left valid (everything is redone when ``full``; every gain
        re-solved when ``full`` or ``rebalance``, else only the moved photos')."""
        self._check_open()
        options, timings = self.options, self._init_timings
        self._init_timings = {}
        changed = sorted(self._changed)
        t0 = time.perf_counter()
        self._detect(progress)
        timings["occluders_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        pending = [i for i, p in enumerate(self._products) if p is None]
        self._render_cameras(pending, progress)
        vis = self._visibility()
        blind = check_visibility(self._scene, vis)
        timings["visibility_s"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        obs, cobs = self._observations()
        gains = self._solve_gains(obs, changed, full or rebalance)
        timings["colour_s"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        plan = plan_layout(self._scene, self._seg, vis, gains, cobs, options, self._capacity)
        ref_res = reference_resolution(plan.placed)
        timings["layout_s"] = time.perf_counter() - t0
        if not self.retain:
            return self._run_once(plan, gains, ref_res, blind, timings, progress)

        t0 = time.perf_counter()
        inputs, decisions, jobs = self._decide(plan, gains, full)
        timings["decide_s"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        layers = self._ensure_layers()
        try:
            if full:  # the whole layout at once, exactly as a one-shot run draws it
                whole = self._resample_whole(plan, gains, ref_res, layers, progress)
                fresh = [(whole[p.page].color[p.y:p.y + p.height, p.x:p.x + p.width],
                          whole[p.page].info[p.y:p.y + p.height, p.x:p.x + p.width])
                         for p, _, _ in jobs]
            else:
                fresh = self._resample(plan, jobs, gains, ref_res, layers, progress)
        finally:
            if not self._keep_layers(plan):
                self._release_layers()
        timings["resample_s"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        per_rect: dict[tuple, list] = {}  # key -> [(placement, window, color, info)]
        for (p, window, _), (color, info) in zip(jobs, fresh):
            per_rect.setdefault(_rect_key(p), []).append((p, window, color, info))
        rects, whole_fill = self._fill(per_rect, inputs, decisions, gains)
        timings["holes_s"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        pages, scaled_labels = self._assemble(plan, decisions, rects)
        model = build_model(self._scene, self._seg, plan, pages, options)
        timings["assemble_s"] = time.perf_counter() - t0

        self._plan, self._rects, self._gains = plan, rects, gains
        self._changed.clear()
        self._cache.max_bytes = self._photo_cache_budget()
        if self._layers is not None:
            self._layers.depth_store_bytes = self._depth_store_budget()
        rect_stats = [rects[_rect_key(p)].stats for p in plan.placed]
        report = _report(self._scene, self._seg, plan.placed, rect_stats, gains, options,
                         timings, self._cache, layers)
        finish_report(report, blind, plan.extra)
        report["occluders"] = self._occluder_report()
        names = [c.name for c in self._cameras]
        by_kind = {k: [p.label for p in plan.placed if decisions[_rect_key(p)].kind == k]
                   for k in ("redo", "partial", "reuse")}
        texels_redone = 0  # window areas (tiles may overlap), at most each rectangle's
        for parts in per_rect.values():
            p0 = parts[0][0]
            texels_redone += min(p0.width * p0.height,
                                 sum((w[2] - w[0]) * (w[3] - w[1]) for _, w, _, _ in parts))
        report["resident"] = {
            "full_run": bool(full),
            "cameras_changed": [names[i] for i in changed],
            "cameras_rerendered": [names[i] for i in pending],
            "rects_retextured": by_kind["redo"] + by_kind["partial"],
            "rects_retextured_whole": by_kind["redo"],
            "rects_retextured_partly": by_kind["partial"],
            "rects_refilled_whole": by_kind["redo"] + whole_fill,
            "rects_reused": by_kind["reuse"],
            "rects_reused_gain_scaled": scaled_labels,
            "why_retextured": {p.label: decisions[_rect_key(p)].reason for p in plan.placed
                               if decisions[_rect_key(p)].kind != "reuse"},
            "texels_retextured": texels_redone,
            "resample_windows": len(jobs),
            "texels_total": int(sum(p.width * p.height for p in plan.placed)),
            "reference_resolution": ref_res,
            "memory_bytes": self.memory_bytes(),
        }
        model.metadata = report
        return TextureResult(model, report, plan.extra.get("photo_of_face"))

    def _run_once(self, plan: LayoutPlan, gains: np.ndarray, ref_res: float, blind: list,
                  timings: dict, progress: ProgressFn) -> TextureResult:
        """The rest of a run that keeps nothing (``retain=False``): the whole layout
        resampled, holes filled in place in its pages, which become the model's."""
        options = self.options
        t0 = time.perf_counter()
        layers = self._ensure_layers()
        if len(layers.resident()) == len(self._cameras):
            self._cache.clear()  # every photo is on the GPU: nothing reads them again
        try:
            pages = self._resample_whole(plan, gains, ref_res, layers, progress)
        finally:
            self._release_layers()
        timings["resample_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        rect_stats = fill_pages([pg.color for pg in pages], [pg.info for pg in pages],
                                plan.placed, options)
        timings["holes_s"] = time.perf_counter() - t0
        model = build_model(self._scene, self._seg, plan, [pg.color for pg in pages], options)
        report = _report(self._scene, self._seg, plan.placed, rect_stats, gains, options,
                         timings, self._cache, layers)
        finish_report(report, blind, plan.extra)
        report["occluders"] = self._occluder_report()
        model.metadata = report
        self._changed.clear()
        return TextureResult(model, report, plan.extra.get("photo_of_face"))

    def _resample_whole(self, plan: LayoutPlan, gains, ref_res, layers, progress) -> list:
        """Every page of the layout resampled (``resample_pages``' Page objects)."""
        return resample_pages(self.gl, plan.layout, self._vertices, self._faces,
                              self._scene.mesh.face_normals, self._cameras, layers,
                              origin=self._scene.origin, gains=gains, ref_res=ref_res,
                              options=plan.resample_options, progress=progress)

    def _decide(self, plan: LayoutPlan, gains: np.ndarray, full: bool):
        """Per rectangle what it depends on and what to do with it (redo, partial, reuse),
        and the resampling jobs: (placement, window (x0, y0, x1, y1) in the rectangle,
        layout rows to draw)."""
        row_of_face = np.full(len(self._faces), -1, np.int64)
        row_of_face[plan.layout.face] = np.arange(len(plan.layout.face))
        inputs, decisions = {}, {}
        for p in plan.placed:
            key = _rect_key(p)
            inputs[key] = self._rect_inputs(plan, row_of_face, p)
            old = None if full else self._rects.get(key)
            decisions[key] = (Decision("redo", reason="full run") if full else
                              decide(old, *inputs[key], gains, self.gain_tolerance))
        jobs = []
        for p in plan.placed:
            d = decisions[_rect_key(p)]
            rows = self._rect_rows(row_of_face, p)
            if d.kind == "redo":
                jobs.append((p, (0, 0, p.width, p.height), rows))
            elif d.kind == "partial":  # one job per cluster of dirty triangles
                texel = inputs[_rect_key(p)][1]
                for window, tris in dirty_windows(texel, d.dirty, p.width, p.height):
                    jobs.append((p, window, rows[tris]))
        return inputs, decisions, jobs

    def _fill(self, per_rect: dict, inputs: dict, decisions: dict, gains: np.ndarray):
        """Hole filling of the resampled rectangles: a whole fill of the redone ones, an
        exact refill of what changed in the partly redone ones. Returns the new
        RectStates by key and the labels of partly redone rectangles filled whole."""
        options = self.options
        rects: dict[tuple, RectState] = {}
        whole_fill = []
        for key, parts in per_rect.items():
            p, window, color, info = parts[0]
            d = decisions[key]
            max_hole = max_hole_texels(p.width, p.height, options)
            if d.kind == "redo":
                raw_color, raw_info = np.ascontiguousarray(color).copy(), np.ascontiguousarray(info)
                pixels, steps = np.ascontiguousarray(color), 0
                stats, holes = fill_rect_fast(pixels, raw_info, max_hole, options.unseen_rgb,
                                              pad=PAD)
            else:
                old = self._rects[key]
                windows = [q[1] for q in parts]
                raw_color, raw_info = composite(old, d.scale, windows, [q[2] for q in parts],
                                                [q[3] for q in parts])
                steps = old.approx_steps + (0 if np.all(d.scale == 1.0) else 1)
                done = refill_changed(old, d.scale, raw_color, raw_info, max_hole,
                                      options.unseen_rgb, PAD, windows)
                if done is None:
                    whole_fill.append(p.label)
                    pixels = raw_color.copy()
                    stats, holes = fill_rect_fast(pixels, raw_info, max_hole,
                                                  options.unseen_rgb, pad=PAD)
                else:
                    pixels, stats, holes = done
            rects[key] = make_state(*inputs[key], gains, p, stats, raw_color, raw_info,
                                    pixels, steps, holes)
        return rects, whole_fill

    def _assemble(self, plan: LayoutPlan, decisions: dict, rects: dict):
        """The texture pages from the new and the reused rectangles (reused ones scaled by
        their common gain factor); ``rects`` gains the reused states, moved to their
        new places. Returns (pages, labels of gain-scaled reused rectangles)."""
        pages = [np.zeros((h, w, 4), np.uint8) for w, h in plan.layout.page_sizes]
        scaled_labels = []
        for p in plan.placed:
            key = _rect_key(p)
            d = decisions[key]
            if d.kind == "reuse":
                old = self._rects[key]
                pixels = scaled(old.pixels, d.scale, old.unseen)
                rects[key] = moved(old, p)
                if not np.all(d.scale == 1.0):
                    scaled_labels.append(p.label)
            else:
                pixels = rects[key].pixels
            pages[p.page][p.y:p.y + p.height, p.x:p.x + p.width] = pixels
        return pages, scaled_labels

    # --- rectangles --------------------------------------------------------------------

    def _rect_rows(self, row_of_face: np.ndarray, p) -> np.ndarray:
        return row_of_face[np.asarray(p.faces, dtype=np.int64)]

    def _rect_inputs(self, plan: LayoutPlan, row_of_face: np.ndarray, p) -> tuple:
        """(static, texel, candidates, primary, pose versions) of a rectangle's triangles,
        in the rectangle frame: what its texels depend on besides the gains."""
        lay = plan.layout
        rows = self._rect_rows(row_of_face, p)
        cand = [lay.candidates[r] for r in rows.tolist()]
        primary = None if lay.primary is None else lay.primary[rows].copy()
        versions = [tuple(self._pose_version[i] for i in c) for c in cand]
        static = (p.width, p.height, np.asarray(p.faces).tobytes(), plan.resample_options)
        texel = lay.texel[rows] - np.array([p.x, p.y], np.float64)
        return static, texel, cand, primary, versions

    def _resample(self, plan, jobs, gains, ref_res, layers, progress):
        """Resample each job's triangles at their own place in a page as large as theirs
        (so they rasterise and interpolate exactly as in a full run) and read back each
        job's window; returns (color, info) per job."""
        if not jobs:
            return []
        lay = plan.layout
        pages = sorted({p.page for p, _, _ in jobs})
        sub_page = {pg: k for k, pg in enumerate(pages)}
        rows = unique_values(np.concatenate([r for _, _, r in jobs]))
        regions: list[list] = [[] for _ in pages]
        where = []  # (sub page, index in its regions) per job
        for p, (x0, y0, x1, y1), _ in jobs:
            k = sub_page[p.page]
            where.append((k, len(regions[k])))
            regions[k].append((p.x + x0, p.y + y0, p.x + x1, p.y + y1))
        sub = lay.take(rows)  # on the pages that have jobs only, renumbered
        sub.page_sizes = [lay.page_sizes[pg] for pg in pages]
        sub.page = np.array([sub_page[int(pg)] for pg in sub.page], np.int32)
        mesh = self._scene.mesh
        out = resample_pages(self.gl, sub, self._vertices, self._faces, mesh.face_normals,
                             self._cameras, layers, origin=self._scene.origin, gains=gains,
                             ref_res=ref_res, options=plan.resample_options,
                             progress=progress, regions=regions)
        return [(out[k][j].color, out[k][j].info) for k, j in where]

    # --- memory ------------------------------------------------------------------------

    def _layers_bytes(self) -> int:
        w = max(c.intrinsics.width for c in self._cameras)
        h = max(c.intrinsics.height for c in self._cameras)
        return self._capacity * w * h * BYTES_PER_TEXEL

    def _keep_layers(self, plan: LayoutPlan) -> bool:
        pages = sum(w * h * 4 for w, h in plan.layout.page_sizes)
        return self._layers_bytes() + pages <= self.memory_budget_bytes // 2

    def _host_cache_budget(self) -> int:
        """Bytes of host memory for decoded photos and kept depth buffers together."""
        if not self.retain:
            if self._capacity >= len(self._cameras) and not self.options.detect_occluders:
                return 0  # each photo goes to its GPU layer as visibility reads it (one kept)
            return int(self.options.photo_budget_bytes // 4)  # nothing else is held
        held = sum(s.nbytes for s in self._rects.values()) + self._layers_bytes()
        left = max(0, self.memory_budget_bytes - held)
        return int(min(self.options.photo_budget_bytes // 4, left // 2))

    def _photo_cache_budget(self) -> int:
        """The decoded photos' share of ``_host_cache_budget``: all of it, or a quarter
        when photos outnumber the layers (then re-uploads happen, and a kept depth
        buffer saves its render, about 8x a decode's time for 2/3 of a photo's bytes)."""
        budget = self._host_cache_budget()
        return budget // 4 if self._capacity < len(self._cameras) else budget

    def _depth_store_budget(self) -> int:
        """The kept depth buffers' share of ``_host_cache_budget`` (PhotoLayers'
        ``depth_store_bytes``): three quarters when photos outnumber the layers, else 0."""
        if self._capacity >= len(self._cameras):
            return 0
        return self._host_cache_budget() - self._photo_cache_budget()

    def _renderer_bytes(self) -> int:
        r = self._renderer
        if r is None:
            return 0
        total = len(r.vertices) * 12 * 2 + r.n_faces * (12 + 4 + 12)  # VBOs, counts, adjacency
        if r._fbo_size is not None:
            total += r._fbo_size[0] * r._fbo_size[1] * 12
        if r._photo_size is not None:
            total += r._photo_size[0] * r._photo_size[1] * 8
        for canvas, _ in r._ray_maps.values():
            w, h = canvas.photo.size
            total += w * h * 8
        return int(total)


def texture_scene(scene: Scene, options: TextureOptions | None = None, *,
                  gl: GLContext | None = None, progress: ProgressFn = silent
                  ) -> TextureResult:
    """Texture ``scene`` once (``gltex.texture``): a ResidentScene used once that keeps
    nothing (``retain=False``), so a one-shot run and a resident scene share one
    orchestration; the photo layers and renderers are released on return."""
    with ResidentScene(scene, options, gl=gl, retain=False) as once:
        return once.texture(progress=progress)


from gltex.texturing.scene_cache import SceneCache  # noqa: E402  (re-export)

__all__ = ["DEFAULT_GAIN_TOLERANCE", "ResidentScene", "SceneCache", "texture_scene"]
