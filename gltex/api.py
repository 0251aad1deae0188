"""The gltex API: the stages as plain functions over a scene, returning result objects.

Everything a face does (the ``gltex`` command line, the HTTP service, ``gltex demo``)
goes through these functions, and their option dataclasses are the one source of
defaults. Conventions (``../shared/CONVENTIONS.md``): world frame right-handed, metres
(or the unit of the model's CRS), kept as float64 with a scene ``origin`` for the GPU;
cameras in the OpenCV/COLMAP frame (``x_cam = R @ X_world + t``, +z ahead, y down);
pixel (0, 0) is the centre of the top-left pixel; lens distortion is OpenCV's
Brown-Conrady model.

A typical session:

```python
import gltex

scene = gltex.load_scene("mesh.ply", "sparse", "images")
result = gltex.texture(scene, gltex.TextureOptions(mode="facade"))
result.save("out", formats=["glb", "obj"])
```

GL stages (``visibility``, ``texture``, ``select``, ``orthophoto``) use the process's
one headless OpenGL context (``gltex.gl.get_context``) unless given ``gl=``; call them
from the thread that created it.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Mapping, Sequence

from gltex.progress import ProgressFn, silent

if TYPE_CHECKING:  # the names below are imported lazily: `import gltex` stays cheap
    import numpy as np

    from gltex.adjustment.match import MatchResult
    from gltex.adjustment.pipeline import AdjustmentRun
    from gltex.camera import Camera
    from gltex.gl.context import GLContext
    from gltex.io.colmap import ColmapModel
    from gltex.io.control import ControlLine, ControlPoint, GpsPriors
    from gltex.mesh import Mesh
    from gltex.options import (AdjustOptions, CullingOptions, MatchOptions, SelectOptions,
                               TextureOptions)
    from gltex.ortho.orthophoto import OrthoOptions
    from gltex.ortho.pipeline import OrthoResult, OrthoTarget
    from gltex.registration.icp import CloudRegistration
    from gltex.registration.image import ImageRegistration
    from gltex.registration.options import IcpOptions, ImageRegistrationOptions
    from gltex.scene import Scene
    from gltex.selection.pipeline import SelectResult
    from gltex.texturing.pipeline import TextureResult
    from gltex.zbuffer import Visibility

PathLike = str | Path


def load_scene(mesh: PathLike, cameras: PathLike, images: PathLike | None = None, *,
               photos: Sequence[str] | PathLike | None = None,
               skip_missing_photos: bool = False, check_photos: bool = True,
               up: Sequence[float] | None = None, masks: PathLike | None = None) -> Scene:
    """Read a mesh (PLY/OBJ/glTF/OFF) and the cameras, and, when ``images`` is given,
    check that every photo is there with its camera's size.

    ``cameras``: a COLMAP model folder (text or binary), an OpenMVS ``scene.mvs``, a
    Metashape camera export ``.xml`` or a Bundler ``bundle.out`` (with ``list.txt``
    beside it); ``photos``: keep only these photos: names, or the path of a
    ``selection.json`` from ``gltex select`` (its "selected" list); only they need to be
    in ``images``. Photos the cameras name that are missing are an error naming them all,
    unless ``skip_missing_photos`` (then they are listed in ``Scene.missing_photos``).
    Returns a ``gltex.Scene``: the mesh with its vertices as float64 world coordinates
    and its triangle order kept, the cameras (OpenCV frame and pixels) in file order, the
    photo folder, the float64 ``origin`` the GPU stages work relative to and the world's
    ``up`` (``up_source`` says how it was found): ``up`` when given (3 numbers, e.g. the
    ``--up X,Y,Z`` of the CLI), else estimated from the cameras as the direction that
    makes them level, and exactly +Z when that is within 5 degrees of +Z (the model is
    taken as georeferenced; ``gltex.up.resolve_up``). ``masks``: a folder of per-photo
    masks in COLMAP's convention (photo ``DIR/IMG.jpg`` -> ``masks/DIR/IMG.jpg.png``, the
    photo's size, 0 = ignore the pixel; ``gltex.io.masks``), left out of visibility
    counts, colour gains and resampling; photos without a mask are used whole. Default
    None: no masks, and a ``masks/`` folder beside the images is not used unless given.
    Bad files raise ``gltex.InputError`` naming the file and the problem.
    """
    from gltex.scene import load_scene as _load

    return _load(mesh, cameras, images, photos=photos, check_photos=check_photos,
                 skip_missing_photos=skip_missing_photos, up=up, masks=masks)


def visibility(scene: Scene, options: CullingOptions | None = None, *,
               save_buffers: PathLike | None = None, gl: GLContext | None = None,
               progress: ProgressFn = silent) -> Visibility:
    """What each photo sees: every photo's label and depth buffers rendered on the GPU
    (lens distortion included) and reduced to per-photo, per-triangle pixel counts after
    back-face, viewing-angle (``options.max_angle_deg``, degrees) and distance
    (``options.max_distance``, scene units) culling.

    Returns a ``Visibility`` (``pixel_counts`` (n_photos, n_faces) sparse int32,
    ``facade_of_face``, ``facade_images``, ``facade_coverage``, ``face_areas`` in square
    scene units; ``.save_npz(path)``). ``save_buffers``: also write colour-coded label
    and depth PNGs per photo into that folder.
    """
    from gltex.gl import get_context
    from gltex.options import CullingOptions, TextureOptions
    from gltex.texturing.pipeline import facade_index_of_faces, segment_scene
    from gltex.zbuffer import compute_visibility

    options = options or CullingOptions()
    seg = segment_scene(scene, TextureOptions())
    sink = None
    if save_buffers is not None:
        from gltex.zbuffer.preview import save_buffer_previews

        folder = Path(save_buffers)
        sink = lambda i, cam, buf: save_buffer_previews(  # noqa: E731
            folder, cam.name, buf.labels, buf.depth)
    return compute_visibility(
        gl or get_context(), scene.mesh.vertices, scene.mesh.faces, scene.cameras,
        origin=scene.origin, facade_of_face=facade_index_of_faces(seg), options=options,
        with_depth=save_buffers is not None, on_buffers=sink,
        occluders=scene.occluder_geometry,
        masks=scene.mask_of(scene.cameras), progress=progress)


def texture(scene: Scene, options: TextureOptions | None = None, *,
            gl: GLContext | None = None, progress: ProgressFn = silent
            ) -> TextureResult:
    """Texture ``scene`` from its photos: façade mode (rectified textures per planar
    façade at the best photo's ground sampling distance, photos blended robustly) or
    atlas mode (one photo per triangle chosen by a graph-cut MRF), with per-photo colour
    gains, holes filled, all in the mesh's world frame with its vertices and triangle
    order.

    Returns a ``TextureResult``: ``.model`` (a ``TexturedModel``: UVs in glTF's
    convention, RGBA pages, alpha 0 where no photo saw the surface), ``.report`` (what
    ``model.json`` holds: per-façade GSD in metres per texel, coverage, photos, gains,
    timings in seconds) and ``.save(out_dir, formats=...)``. The run is a
    ``ResidentScene`` used once; keep a ``gltex.ResidentScene`` to re-texture after
    pose updates.
    """
    from gltex.texturing.resident import texture_scene

    return texture_scene(scene, options, gl=gl, progress=progress)


def texture_bands(scene: Scene, bands_dir: PathLike, options: TextureOptions | None = None,
                  *, false_colour: Sequence[int] | None = None,
                  panoramas: Sequence | None = None, gl: GLContext | None = None,
                  progress: ProgressFn = silent):
    """Texture ``scene`` (as ``texture``) and resample an N-band image set (one float32 or
    uint16 TIFF/NPY per photo in ``bands_dir``, named like the photo, at its size; see
    gltex.io.bands) onto the same layout, UVs, candidate photos and depth buffers.

    Returns a ``BandTexture`` (gltex.texturing.bands): ``.rgb`` (the ``TextureResult``),
    ``.page(k)`` ((H, W, N) float32, NaN where unseen), ``.seen``, ``.names`` and
    ``.save(out_dir, formats=...)``: the RGB outputs plus ``bands_NN.tif`` (float32
    GeoTIFF per page), ``model_bands.glb`` (the ``false_colour`` layer, 3 bands composite
    or 1 band colour map, on the same UVs) and ``bands.json``.

    ``panoramas``: panoramic line cameras (``gltex.panoramic.PanoramicCamera`` objects
    or camera.json paths) whose images the bands are instead of the photos': one band
    file per panorama in ``bands_dir`` named like the camera (``DIR/panorama.npy`` for
    ``"name": "panorama"``); each triangle's texels come from the panoramas that see it
    (``gltex.texturing.panoramas``), on the RGB layout.
    """
    from gltex.texturing.bands import texture_bands as run

    return run(scene, bands_dir, options, false_colour=false_colour, panoramas=panoramas,
               gl=gl, progress=progress)


def adjust(model: ColmapModel | PathLike, *,
           gcps: Sequence[ControlPoint] | PathLike | None = None,
           lines: Sequence[ControlLine] | PathLike | None = None,
           gps: GpsPriors | PathLike | None = None,
           options: AdjustOptions | None = None, mesh: Mesh | PathLike | None = None,
           progress: ProgressFn = silent) -> AdjustmentRun:
    """Bundle adjustment of a camera model (a ``ColmapModel``, a COLMAP folder or any
    camera file ``load_scene`` reads): tie points
    reprojected through the full distortion (``options.tie_sigma_px``), GCPs (image
    measurements and positions with their sigmas, metres), points along control lines and
    GPS camera centres; robust loss, outlier rejection, a final least-squares solve with
    sigma0 and the covariance. Without control the 7-DoF gauge keeps the input cameras'
    centroid, orientation and scale.

    ``gcps``, ``lines``, ``gps``: parsed control or the paths of gcp.json, lines.json,
    gps.json (formats in ``gltex adjust --help``); ``mesh`` (a Mesh or a mesh file) for
    ``options.per_facade``. Returns an ``AdjustmentRun`` (``.model`` refined,
    ``.report``, ``.save(out_dir, report_path=...)``).
    """
    from gltex.adjustment.pipeline import adjust_model
    from gltex.options import AdjustOptions
    from gltex.io.cameras import read_cameras
    from gltex.io.control import read_gcps, read_gps, read_lines

    if isinstance(model, (str, Path)):
        model = read_cameras(model)
    if isinstance(gcps, (str, Path)):
        gcps = read_gcps(gcps)
    if isinstance(lines, (str, Path)):
        lines = read_lines(lines)
    if isinstance(gps, (str, Path)):
        gps = read_gps(gps)
    if isinstance(mesh, (str, Path)):
        from gltex.mesh import load_mesh

        mesh, _ = load_mesh(mesh)
    return adjust_model(model, gcps=list(gcps) if gcps is not None else None,
                        lines=list(lines) if lines is not None else None, gps=gps,
                        options=options or AdjustOptions(), mesh=mesh, progress=progress)


def match(model: ColmapModel | PathLike, images: PathLike,
          options: MatchOptions | None = None, *, progress: ProgressFn = silent
          ) -> MatchResult:
    """Automatic tie points: SIFT features per photo, pairs checked against the model's
    (approximate) poses and by RANSAC, tracks triangulated with the model's poses.

    ``model``: a ``ColmapModel``, a COLMAP folder or any camera file ``load_scene`` reads,
    with the photos' intrinsics and poses;
    ``images``: the photo folder. Returns a ``MatchResult`` (``.model``: the input's
    cameras and images with the keypoints as 2D points (pixels, OpenCV convention) and
    the triangulated points3D; ``.stats``; ``.save(out_dir)``).
    """
    from gltex.adjustment.match import match_photos
    from gltex.options import MatchOptions
    from gltex.io.cameras import read_cameras

    if isinstance(model, (str, Path)):
        model = read_cameras(model, images)
    return match_photos(model, images, options or MatchOptions(), progress=progress)


def select(scene: Scene, options: SelectOptions | None = None, *,
           positions: Mapping[str, np.ndarray] | None = None,
           gl: GLContext | None = None, progress: ProgressFn = silent) -> SelectResult:
    """Texture-quality measures (viewing angle in degrees, effective resolution in
    pixels per metre, per triangle and photo) and a subset of photos that covers what all
    photos cover with few, good photos (``options.method``: greedy or entropy).

    ``positions``: GPS camera positions by photo name, world frame (metres), for the
    per-wall rectangle pre-selection (``gltex.read_gps_positions``,
    ``gltex.exif_positions``). Returns a ``SelectResult`` (``.selection.names``,
    indicators, ``.save(out_dir)`` writes selection.json and report.html).
    """
    from gltex.options import SelectOptions
    from gltex.selection.pipeline import select_scene

    return select_scene(scene, options or SelectOptions(), positions=positions, gl=gl,
                        progress=progress)


def orthophoto(cameras: Sequence[Camera], images: PathLike, target: OrthoTarget, *,
               mesh: Mesh | None = None, points: np.ndarray | None = None,
               options: OrthoOptions | None = None, gl: GLContext | None = None,
               masks: PathLike | None = None, detect_occluders: bool = False,
               progress: ProgressFn = silent) -> OrthoResult:
    """A true orthophoto and its DSM: a regular grid on the target plane (nadir, a given
    plane or a façade of ``mesh``; cell size ``target.gsd`` metres), each cell's surface
    point from the mesh or the point cloud ``points`` ((n, 3) float64 world), projected
    into the photos with their distortion, tested for occlusion and coloured by the
    photos that see it.

    Returns an ``OrthoResult`` (``.grid`` with ``world_from_plane``, ``.ortho.rgba``,
    ``.dsm.height`` in metres above the plane); write it with
    ``gltex.ortho.output.write_products``. ``masks``: a folder of per-photo masks in
    COLMAP's convention (as ``load_scene`` takes; checked first, InputError naming a bad
    mask): masked pixels colour no cell and give no exposure observation; the result's
    ``photos_masked`` lists the photos with a mask and ``notes`` those without one.
    ``detect_occluders`` (with a mesh): what stands in front of the mesh in each photo
    (trees, cars, people; ``gltex.zbuffer.occluders``) is left out as the masks are.
    """
    from gltex.io.masks import check_masks, masks_of
    from gltex.ortho.orthophoto import OrthoOptions
    from gltex.ortho.pipeline import make_orthophoto

    cameras = list(cameras)
    masked, notes = check_masks(cameras, masks) if masks is not None else ([], [])
    result = make_orthophoto(cameras, images, target, mesh=mesh, points=points, gl=gl,
                             options=options or OrthoOptions(),
                             masks=masks_of(cameras, masks),
                             detect_occluders=detect_occluders, progress=progress)
    result.photos_masked, result.notes = masked, notes
    return result


def register_cloud(source: np.ndarray | PathLike, target: Mesh | PathLike, *,
                   init: np.ndarray | PathLike | None = None,
                   pairs: tuple[np.ndarray, np.ndarray] | PathLike | None = None,
                   options: IcpOptions | None = None) -> CloudRegistration:
    """Rigid registration of a point cloud (a laser scan) onto a mesh by point-to-plane
    ICP (robust Huber weights, a shrinking maximum correspondence distance).

    ``source``: (n, 3) float64 world points or a PLY / LAS / LAZ / XYZ file; ``target``: a
    ``Mesh`` or a mesh file. Start: ``init`` (a 4x4 target_from_source or a T.json), else
    ``pairs`` (picked points: (source (k, 3), target (k, 3)) or a pairs.json, k >= 3;
    ``gltex.registration.files``), else the clouds' bounding boxes (identity, centroids,
    principal axes: the best of short trial runs). Returns a ``CloudRegistration``
    (``target_from_source`` 4x4 with target = T @ source, ``rms_m``, ``overlap``,
    ``converged``; ``gltex.registration.files.write_transform`` writes T.json). No overlap
    or bad input: ``gltex.InputError``.
    """
    from gltex.mesh import load_mesh
    from gltex.ortho.dsm import load_points
    from gltex.registration.files import read_pairs, read_transform
    from gltex.registration.icp import register_points

    if isinstance(source, (str, Path)):
        source = load_points(source)
    if isinstance(target, (str, Path)):
        target, _ = load_mesh(target)
    if isinstance(init, (str, Path)):
        init = read_transform(init)
    if isinstance(pairs, (str, Path)):
        pairs = read_pairs(pairs)
    return register_points(source, target, init=init, pairs=pairs, options=options)


def apply_transform(target_from_source: np.ndarray | PathLike, source: PathLike,
                    out: PathLike) -> Path:
    """Write ``out``: ``source`` moved by a rigid 4x4 ``target_from_source`` (or a T.json):
    a mesh or point cloud file (PLY with all its properties, OBJ, LAS/LAZ) or a COLMAP
    model folder (poses re-expressed, 3D points moved). Written atomically."""
    from gltex.registration.files import apply_to_colmap, apply_to_file, read_transform

    T = (read_transform(target_from_source) if isinstance(target_from_source, (str, Path))
         else target_from_source)
    if Path(source).is_dir():
        apply_to_colmap(T, source, out)
        return Path(out)
    return apply_to_file(T, source, out)


def city(citygml: PathLike, cameras: PathLike, images: PathLike, out: PathLike, *,
         gps: PathLike | None = None, buildings: Sequence[str] | None = None,
         ray_address: str | None = None, workers: int | None = None,
         options: TextureOptions | None = None, select: SelectOptions | None = None,
         ground_truth: PathLike | None = None, skip_missing_photos: bool = False,
         progress: ProgressFn = silent) -> dict:
    """Texture a CityGML LOD2 district building by building on Ray and write ``out``.

    ``citygml``: a CityGML 2.0/1.0 or CityJSON file (its CRS, metres, Z up); ``cameras``:
    a COLMAP folder or any camera file ``load_scene`` reads, in that CRS; ``images``: the
    photo folder (every worker reads it by path). Per building: photos pre-selected by
    position in front of its walls (``gps``: gps.json positions, else the camera centres)
    and then by visibility, textured as ``texture`` does in façade mode (one façade per
    CityGML polygon) with the neighbouring buildings as occluders; one Ray task each on
    actors that own a GL context (one per GPU, else ``workers`` CPU actors). Without
    ``ray_address`` Ray starts in this process (and stops); ``"auto"`` or ``"HOST:PORT"``
    joins a cluster. ``buildings``: gml:ids to texture (all occlude). Writes
    ``buildings/<id>/model.glb`` (CRS coordinates), ``district.gml`` (textured CityGML),
    ``textures/``, ``tileset.json`` (3D Tiles 1.1) and ``report.json``; returns the report
    (per building: status, error, photos, coverage, seconds, bytes read). A building that
    fails is reported and the others finish (``gltex.city.run.texture_city``).
    ``select``: also take ``gltex.select``'s subset of the photos that see a building
    (None: all of them); ``ground_truth``: a district sample folder (``gltex sample
    --district``) to score each building on its held-out views; ``skip_missing_photos``
    as in ``load_scene``.
    """
    from gltex.city.run import texture_city

    return texture_city(citygml, cameras, images, out, gps=gps, buildings=buildings,
                        ray_address=ray_address, workers=workers, options=options,
                        select=select, ground_truth=ground_truth,
                        skip_missing_photos=skip_missing_photos, progress=progress)


def register_image(model: PathLike, image: np.ndarray | PathLike, camera, *,
                   pose_init=None, band: int | None = None,
                   bands: Sequence[int] | None = None,
                   options: ImageRegistrationOptions | None = None,
                   gl: GLContext | None = None) -> ImageRegistration:
    """The pose of another sensor's image (thermal, a SWIR band...) in the frame of a
    textured model: the model rendered from the rough pose (with its depth), SIFT between
    the render and the image (a band or a band composite, contrast normalised, descriptors
    also of the inverted image), 3D from the rendered depth, RANSAC resection and a
    pose-only bundle adjustment, repeated from the refined pose.

    ``model``: a textured .glb (or a ``gltex.render.TexturedScene``); ``image``: a file
    (TIFF with any bands, PNG, JPEG) or an array (H, W[, B]); ``camera``: a camera.json, a
    ``gltex.Camera`` or a ``gltex.registration.sensor.PinholeSensor``; ``pose_init``: a
    pose.json or a ``Pose`` (default: the camera's); ``band`` (1-based) or ``bands``.
    Returns an ``ImageRegistration`` (``.pose`` cam_from_world, ``.fit.cov`` (6, 6) over
    the rotation vector and the centre, ``.report()``: what pose.json holds). Uses the
    process's GL context unless given ``gl=``.
    """
    from gltex.registration.image import register_image as _register

    return _register(model, image, camera, pose_init=pose_init, band=band,
                     bands=tuple(bands) if bands is not None else None, options=options,
                     gl=gl)
