"""``generate_sample``: write the procedural sample scene (layout in gltex.sample)."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from gltex.errors import InputError
from gltex.io.colmap import (ColmapCamera, ColmapImage, ColmapModel, ColmapPoint3D,
                             write_model)
from gltex.mesh import Mesh
from gltex.progress import silent
from gltex.render import TexturedScene
from gltex.sample import observations as obs
from gltex.sample.building import (FACADE_ORDER, BuildingFrame, build_facades, building_corners,
                                   building_edges, facade_mesh)
from gltex.sample.files import write_bytes, write_json, write_npy, write_ply, write_png
from gltex.sample.occluder import build_occluder, tree_shape
from gltex.sample.photos import (LENS_NAMES, PhotoEffects, Sky, composite, encode_jpeg,
                                 layout_cameras, make_lenses)
from gltex.sample.scene import FacadeFrame, SampleScene, camera_to_dict
from gltex.sample.textures import facade_texture, texture_size

FORMAT_VERSION = 1

PRESETS = {
    "default": dict(n_photos=24, width=1600, height=1200, n_eval=4, texel_size=0.01,
                    n_points=3000, ground_margin=25.0, camera_distance=(8.0, 25.0),
                    supersample=2),
    "small": dict(n_photos=8, width=640, height=480, n_eval=2, texel_size=0.03,
                  n_points=600, ground_margin=16.0, camera_distance=(8.0, 15.0),
                  supersample=2),
}
# Texel size of each kind of façade relative to the walls' ``texel_size``.
TEXEL_FACTOR = {"brick": 1.0, "plaster": 1.0, "roof_tiles": 2.0, "gravel": 2.0, "ground": 4.0}

FACE_ORDER_DOC = ("faces are grouped by facade in the order " + ", ".join(FACADE_ORDER)
                  + " (see mesh.facades[].faces ranges); inside a facade, grid rows bottom to "
                  "top and cells left to right as seen from outside (two triangles per cell, "
                  "then the gable strips); triangles are counter-clockwise seen from outside")


def resolve_parameters(small: bool = False, **overrides) -> dict:
    """Preset values ('small' or 'default') with the non-None ``overrides`` applied."""
    params = dict(PRESETS["small" if small else "default"])
    for k, v in overrides.items():
        if v is None:
            continue
        if k not in params:
            raise InputError(f"unknown sample parameter {k!r}")
        params[k] = v
    for k in ("n_photos", "width", "height", "supersample"):
        params[k] = int(params[k])
    if params["n_photos"] < 2 or params["width"] < 64 or params["height"] < 48:
        raise InputError("need at least 2 photos of at least 64 x 48 pixels")
    if not 0.002 <= params["texel_size"] <= 0.2:
        raise InputError(f"texel_size must be 0.002..0.2 m, got {params['texel_size']}")
    return params


@dataclass
class _Geometry:
    """The building's mesh and ground truth: mesh vertices relative to ``origin``
    (``v_rel``) and absolute (``mesh``), faces grouped by façade, per-façade frames and
    textures, face UVs (glTF convention) and the tree that only the photos show."""

    v_rel: np.ndarray
    faces: np.ndarray
    face_facade: np.ndarray
    mesh: Mesh
    frames: list
    textures: list
    tex_paths: list
    face_uv: np.ndarray
    occluder: object


@dataclass
class _Targets:
    """What the photos measure: tie-point candidates, GCPs (corners) and control lines
    (edges, sampled), with the observations the photos collect."""

    cand: object
    gcp_names: list
    gcp_xyz: np.ndarray
    edge_names: list
    edge_xyz: list
    edge_pts: list
    gcp_obs: dict = field(default_factory=dict)
    line_obs: dict = field(default_factory=dict)


def generate_sample(out_dir, *, seed: int = 0, n_photos: int | None = None,
                    width: int | None = None, height: int | None = None,
                    n_eval: int | None = None, small: bool = False,
                    texel_size: float | None = None, n_points: int | None = None,
                    supersample: int | None = None, photo_effects: bool = True,
                    occluders: str = "default", gl=None, progress=None) -> SampleScene:
    """Write the sample scene into ``out_dir`` and return it (see gltex.sample).

    Defaults (``small=False``): 24 photos of 1600 x 1200, 4 evaluation views, 1 cm wall
    texels, 3000 tie points; ``small=True``: 8 photos of 640 x 480, 2 evaluation views,
    3 cm texels, 600 tie points. Any parameter given overrides the preset.
    ``photo_effects=False`` leaves out exposure, white balance, vignette and noise (JPEG
    compression stays). ``occluders``: "default" (the tree 4.5 m in front of the north
    wall) or "hard" (2.7 m in front, hiding parts of the wall in their best photos, and a
    car parked 1 m in front of the east wall; see gltex.sample.occluder).
    ``progress(stage, done, total)`` is called as work proceeds.
    """
    tree = tree_shape(occluders)
    progress = progress or silent
    P = resolve_parameters(small, n_photos=n_photos, width=width, height=height,
                           n_eval=n_eval, texel_size=texel_size, n_points=n_points,
                           supersample=supersample)
    root = Path(out_dir)
    root.mkdir(parents=True, exist_ok=True)
    if gl is None:
        from gltex.gl import get_context
        gl = get_context()
    frame = BuildingFrame()
    origin = np.asarray(frame.origin, np.float64)
    files: dict[str, str] = {}

    def put(key, rel, writer, *args):
        writer(root / rel, *args)
        files[key] = rel

    geo = _build_geometry(P, frame, origin, seed, progress, occluders)
    _write_geometry(root, put, geo, origin)

    lenses = make_lenses(P["width"], P["height"], seed)
    specs = layout_cameras(P["n_photos"], frame, lenses, np.random.default_rng([seed, 1]),
                           "IMG_", dist_range=P["camera_distance"], tree_xy=tree.xy)
    eval_specs = layout_cameras(P["n_eval"], frame, lenses, np.random.default_rng([seed, 2]),
                                "EVAL_", phase=0.5, dist_range=P["camera_distance"],
                                tree_xy=tree.xy)
    targets = _measurement_targets(geo, frame, P, seed)
    rng_meas = np.random.default_rng([seed, 4])

    sky = Sky(seed, canvas_scale=P["supersample"])
    photo_meta, effects = _render_photos(gl, root, geo, origin, specs, sky, targets, rng_meas,
                                         P, seed, photo_effects, progress)
    colmap_cams, points3d = _write_measurements(root, put, files, geo, origin, specs, lenses,
                                                targets, rng_meas, P, seed)
    progress("measurements", 1, 1)
    eval_cams, eval_views = _render_eval_views(gl, root, put, files, geo, origin, eval_specs,
                                               colmap_cams, P, progress)

    manifest = _manifest(P, seed, photo_effects, origin, frame, files, geo, lenses,
                         colmap_cams, photo_meta, points3d, eval_views)
    if occluders != "default":  # the default sample's scene.json stays as it was
        manifest["occluder"]["preset"] = occluders
        manifest["occluder"]["description"] = ("a tree 2.7 m in front of main_north and a "
                                               "car-like box 1 m in front of main_east, "
                                               "rendered into the photos only")
    write_json(root / "scene.json", manifest)
    progress("writing", 1, 1)
    return SampleScene(root, manifest, origin, geo.mesh, geo.frames, geo.textures,
                       geo.face_facade, geo.face_uv, [s.camera for s in specs],
                       [root / p["path"] for p in photo_meta], eval_cams, geo.occluder, sky,
                       effects)


def _build_geometry(P: dict, frame: BuildingFrame, origin: np.ndarray, seed: int,
                    progress, occluders: str = "default") -> _Geometry:
    """Façades, mesh, ground-truth textures and UVs, and the tree."""
    fac_b = build_facades(P["ground_margin"])
    vb, faces, face_facade = facade_mesh(fac_b)
    v_rel = frame.to_rel(vb)
    mesh = Mesh.from_arrays(v_rel + origin, faces)
    starts = np.searchsorted(face_facade, np.arange(len(fac_b) + 1))
    frames, textures, tex_paths = [], [], []
    progress("textures", 0, len(fac_b))
    for k, f in enumerate(fac_b):
        texel = P["texel_size"] * TEXEL_FACTOR[f.kind]
        frames.append(FacadeFrame(k, f.name, f.kind, texel, texture_size(f, texel),
                                  frame.to_world(f.base[None])[0], frame.dir_to_world(f.u_axis),
                                  frame.dir_to_world(f.v_axis), tuple(map(float, f.extent)),
                                  tuple(tuple(map(float, h)) for h in f.holes),
                                  (int(starts[k]), int(starts[k + 1]))))
        textures.append(facade_texture(f, texel, seed, k))
        tex_paths.append(f"gt/textures/{k:02d}_{f.name}.png")
        progress("textures", k + 1, len(fac_b))
    face_uv = np.empty((len(faces), 3, 2), np.float32)
    for fr in frames:
        s0, s1 = fr.faces
        xy = fr.texture_xy(mesh.vertices[faces[s0:s1]].reshape(-1, 3))
        face_uv[s0:s1] = (xy / np.array(fr.size_px, float)).reshape(-1, 3, 2)
    return _Geometry(v_rel, faces, face_facade, mesh, frames, textures, tex_paths, face_uv,
                     build_occluder(frame, seed, occluders))


def _write_geometry(root: Path, put, geo: _Geometry, origin: np.ndarray) -> None:
    """mesh.ply and the ground truth under gt/."""
    write_geometry_files(
        root, put, geo, origin,
        mesh_comments=["gltex sample scene: building + ground, world frame Z up, metres, "
                       "absolute", f"origin {origin[0]!r} {origin[1]!r} {origin[2]!r} "
                       "(see scene.json)"],
        occluder=("gt_occluder", "gt/occluder.ply",
                  "gltex sample scene: the tree (photos only, not in mesh.ply)"))


def write_geometry_files(root: Path, put, geo: _Geometry, origin: np.ndarray, *,
                         mesh_comments: list[str], occluder: tuple[str, str, str]) -> None:
    """mesh.ply (with ``mesh_comments``) and the ground truth under gt/: the textures,
    façade frames, face -> façade and face UVs, and the photos-only occluder geometry as
    ``occluder`` = (manifest key, path, PLY comment); the single-building and the district
    samples write them alike."""
    put("mesh", "mesh.ply", write_ply, geo.mesh.vertices, geo.faces, mesh_comments)
    for path, tex in zip(geo.tex_paths, geo.textures):
        write_png(root / path, tex)
    put("gt_facades", "gt/facades.json", write_json,
        {"convention": FacadeFrame.__doc__.strip(),
         "facades": [fr.as_dict() for fr in geo.frames]})
    put("gt_face_facade", "gt/face_facade.npy", write_npy, geo.face_facade.astype(np.int32))
    put("gt_face_uv", "gt/face_uv.npy", write_npy, geo.face_uv)
    key, path, comment = occluder
    put(key, path, write_ply, geo.occluder.vertices_rel + origin, geo.occluder.faces,
        [comment])


def _measurement_targets(geo: _Geometry, frame: BuildingFrame, P: dict, seed: int
                         ) -> _Targets:
    """Tie-point candidates on the surface (a quarter on the ground), the building's
    corners as GCPs and its edges as control lines."""
    mesh = geo.mesh
    is_ground = geo.face_facade == FACADE_ORDER.index("ground")
    area = mesh.face_areas
    w = np.where(is_ground, 0.25 * area / area[is_ground].sum(),
                 0.75 * area / area[~is_ground].sum())
    pts, pf = obs.sample_surface(mesh.triangles, w, 4 * P["n_points"],
                                 np.random.default_rng([seed, 3]))
    cand = obs.TieCandidates(pts, pf, mesh.face_normals[pf])
    corners = building_corners()
    gcp_names = list(corners)
    edges = building_edges()
    edge_names = list(edges)
    edge_xyz = [frame.to_world(np.array(edges[n])) for n in edge_names]
    return _Targets(cand, gcp_names, frame.to_world(np.array([corners[n] for n in gcp_names])),
                    edge_names, edge_xyz, [obs.edge_samples(a, b) for a, b in edge_xyz],
                    {n: [] for n in gcp_names}, {n: [] for n in edge_names})


def _render_photos(gl, root: Path, geo: _Geometry, origin: np.ndarray, specs, sky: Sky,
                   targets: _Targets, rng_meas, P: dict, seed: int, photo_effects: bool,
                   progress) -> tuple[list, list]:
    """Render, degrade and write every photo (the tree included), recording what each one
    measures (tie candidates, GCP and line observations). Returns (photo metadata,
    photo effects)."""
    faces, occluder = geo.faces, geo.occluder
    (root / "images").mkdir(exist_ok=True)
    photo_meta, effects = [], []
    with TexturedScene(gl, np.concatenate([geo.v_rel, occluder.vertices_rel]),
                       np.concatenate([faces, occluder.faces + len(geo.v_rel)]),
                       np.concatenate([geo.face_uv, occluder.uv]),
                       geo.textures + occluder.textures, origin=origin,
                       face_texture=np.concatenate(
                           [geo.face_facade, occluder.face_texture + len(geo.textures)])
                       ) as scene:
        def finish(i, spec, out):
            """CPU side of one photo (runs in a worker thread, one photo at a time)."""
            cam = spec.camera
            clean = composite(out.rgb, out.alpha, sky.colors(cam))
            rng_i = np.random.default_rng([seed, 100, i])
            fx = PhotoEffects.draw(rng_i, photo_effects)
            img = fx.apply(clean, cam.intrinsics, rng_i)
            rel = f"images/{cam.name}"
            write_bytes(root / rel, encode_jpeg(img, fx.jpeg_quality))
            targets.cand.record(cam, out.labels, out.depth)
            for k, obs_xy in obs.gcp_observations(cam, targets.gcp_xyz, out.labels, out.depth,
                                                  rng_meas):
                targets.gcp_obs[targets.gcp_names[k]].append({"image": cam.name, "xy": obs_xy})
            for n, sp in zip(targets.edge_names, targets.edge_pts):
                xy = obs.line_observation(cam, sp, out.labels, out.depth, rng_meas)
                if xy is not None:
                    targets.line_obs[n].append({"image": cam.name, "points": xy})
            effects.append(fx)
            photo_meta.append({"name": cam.name, "path": rel, "camera_id": spec.lens + 1,
                               "lens": LENS_NAMES[spec.lens], "height_class": spec.height_class,
                               "camera": camera_to_dict(cam), "effects": fx.as_dict(),
                               "occluder_pixels": int((out.labels > len(faces)).sum())})

        # GL rendering stays on this thread; photo i is finished while i + 1 renders.
        progress("photos", 0, len(specs))
        with ThreadPoolExecutor(max_workers=1) as pool:
            pending = None
            for i, spec in enumerate(specs):
                out = scene.render(spec.camera, supersample=P["supersample"],
                                   outputs=("rgb", "alpha", "labels", "depth"))
                if pending is not None:
                    pending.result()
                    progress("photos", i, len(specs))
                pending = pool.submit(finish, i, spec, out)
            pending.result()
            progress("photos", len(specs), len(specs))
    return photo_meta, effects


def _write_measurements(root: Path, put, files: dict, geo: _Geometry, origin: np.ndarray,
                        specs, lenses, targets: _Targets, rng_meas, P: dict, seed: int):
    """The COLMAP models (true and perturbed poses, tie points with their tracks), GCPs,
    control lines and GPS. Returns (COLMAP cameras by id, true points3D by id)."""
    sizes = [s.camera.intrinsics.size for s in specs]
    cand = targets.cand
    chosen, per_photo = obs.tie_tracks(cand, P["n_points"], sizes, rng_meas)
    colmap_cams = {k + 1: ColmapCamera.from_intrinsics(k + 1, lens) for k, lens in
                   enumerate(lenses)}
    tracks = [[] for _ in chosen]
    errors = [[] for _ in chosen]
    images_true, images_pert = {}, {}
    rng_pose = np.random.default_rng([seed, 5])
    for i, (spec, (slots, xy, true_xy)) in enumerate(zip(specs, per_photo)):
        for j, s in enumerate(slots):
            tracks[s].append((i + 1, j))
            errors[s].append(np.linalg.norm(xy[j] - true_xy[j]))
        ids = (slots + 1).astype(np.int64)
        args = (i + 1, spec.camera.name, spec.lens + 1)
        images_true[i + 1] = ColmapImage(*args, spec.camera.pose, xy, ids)
        images_pert[i + 1] = ColmapImage(*args, obs.perturb_pose(spec.camera.pose, rng_pose),
                                         xy, ids)
    gt = _gt_view(origin, geo.mesh, geo.frames, geo.textures, geo.face_facade)
    rgb = np.clip(np.rint(gt.gt_color_at(cand.points[chosen], cand.faces[chosen]) * 255),
                  0, 255).astype(np.uint8)
    points3d = {s + 1: ColmapPoint3D(s + 1, cand.points[p], rgb[s], float(np.mean(errors[s])),
                                     np.array(tracks[s], np.int64))
                for s, p in enumerate(chosen)}
    write_model(ColmapModel(colmap_cams, images_true, points3d), root / "sparse")
    points3d_pert = obs.perturb_points(points3d, np.random.default_rng([seed, 7]))
    write_model(ColmapModel(colmap_cams, images_pert, points3d_pert), root / "sparse_perturbed")
    files["colmap"], files["colmap_perturbed"] = "sparse", "sparse_perturbed"
    put("gcp", "gcp.json", write_json, {"points": [
        {"id": f"GCP{k + 1:02d}", "name": n, "xyz": targets.gcp_xyz[k],
         "sigma": obs.GCP_SIGMA_M, "observations": targets.gcp_obs[n]}
        for k, n in enumerate(targets.gcp_names)]})
    put("lines", "lines.json", write_json, {"lines": [
        {"id": f"L{k + 1:02d}", "name": n, "endpoints": targets.edge_xyz[k],
         "sigma_px": obs.LINE_SIGMA_PX, "observations": targets.line_obs[n]}
        for k, n in enumerate(targets.edge_names)]}, None)
    rng_gps = np.random.default_rng([seed, 6])
    put("gps", "gps.json", write_json, {
        "sigma": [obs.GPS_SIGMA_M] * 3,
        "positions": {s.camera.name: obs.gps_position(s.camera.center, rng_gps)
                      for s in specs}})
    return colmap_cams, points3d


def _render_eval_views(gl, root: Path, put, files: dict, geo: _Geometry, origin: np.ndarray,
                       eval_specs, colmap_cams: dict, P: dict, progress
                       ) -> tuple[list, list]:
    """The held-out views: pure ground-truth albedo (no tree), mask and face labels, their
    cameras as JSON and as a COLMAP model. Returns (cameras, view records)."""
    eval_cams, eval_views = [], []
    with TexturedScene(gl, geo.v_rel, geo.faces, geo.face_uv, geo.textures, origin=origin,
                       face_texture=geo.face_facade) as gt_scene:
        for k, spec in enumerate(eval_specs):
            stem = spec.camera.name.rsplit(".", 1)[0]
            cam = type(spec.camera)(spec.camera.intrinsics, spec.camera.pose, f"{stem}.png")
            out = gt_scene.render(cam, supersample=P["supersample"],
                                  outputs=("rgb", "mask", "labels"))
            view = {"name": cam.name, "image": f"eval/{stem}.png",
                    "mask": f"eval/{stem}_mask.png", "faces": f"eval/{stem}_faces.npy",
                    "camera_id": spec.lens + 1}
            write_png(root / view["image"], out.rgb)
            write_png(root / view["mask"], out.mask.astype(np.uint8) * 255)
            write_npy(root / view["faces"], out.labels)
            eval_cams.append(cam)
            eval_views.append(view)
            progress("eval views", k + 1, len(eval_specs))
    put("eval_cameras", "eval/cameras.json", write_json,
        {"convention": "OpenCV pixels and cam_from_world (x_cam = R X + t), world frame "
                       "absolute; dist = k1 k2 p1 p2 k3 k4 k5 k6",
         "cameras": [camera_to_dict(c) for c in eval_cams]})
    ev_model = ColmapModel(colmap_cams, {k + 1: ColmapImage(k + 1, c.name, s.lens + 1, c.pose)
                                         for k, (c, s) in enumerate(zip(eval_cams, eval_specs))})
    write_model(ev_model, root / "eval" / "sparse")
    files["eval_colmap"] = "eval/sparse"
    return eval_cams, eval_views


def _manifest(P: dict, seed: int, photo_effects: bool, origin: np.ndarray,
              frame: BuildingFrame, files: dict, geo: _Geometry, lenses, colmap_cams: dict,
              photo_meta: list, points3d: dict, eval_views: list) -> dict:
    """scene.json: parameters, frames and conventions, and where every file is."""
    return {
        "format": "gltex-sample", "version": FORMAT_VERSION, "seed": int(seed),
        "parameters": {**P, "photo_effects": bool(photo_effects)},
        "units": "metres",
        "world_frame": "right-handed, Z up; absolute UTM-like easting, northing, height",
        "origin": origin,
        "pixels": "OpenCV convention in JSON files (centre of the top-left pixel = (0, 0)); "
                  "the COLMAP text files use COLMAP's +0.5 convention",
        "building_frame": asdict(frame),
        "mesh": {"path": files["mesh"], "n_vertices": len(geo.mesh.vertices),
                 "n_faces": len(geo.faces),
                 "vertex_coordinates": "float64, absolute world coordinates",
                 "face_order": FACE_ORDER_DOC,
                 "facades": [{"name": fr.name, "kind": fr.kind, "faces": list(fr.faces),
                              "texture": geo.tex_paths[fr.index]} for fr in geo.frames]},
        "ground_truth": {"textures": geo.tex_paths, "facades": files["gt_facades"],
                         "face_facade": files["gt_face_facade"], "face_uv": files["gt_face_uv"],
                         "uv_convention": "glTF: (0, 0) = top-left of the texture image"},
        "lenses": [{"camera_id": k + 1, "name": LENS_NAMES[k],
                    **{a: getattr(l, a) for a in ("width", "height", "fx", "fy", "cx", "cy")},
                    "dist": l.dist, "colmap_model": colmap_cams[k + 1].model}
                   for k, l in enumerate(lenses)],
        "photos": photo_meta,
        "colmap": {"true": "sparse", "perturbed": "sparse_perturbed",
                   "n_points3d": len(points3d), "tie_sigma_px": obs.TIE_SIGMA_PX,
                   "perturbation": obs.PERTURBATION_DOC},
        "gcp": {"path": files["gcp"], "sigma_px": obs.GCP_SIGMA_PX,
                "note": "xyz exact; sigma = nominal survey accuracy"},
        "lines": {"path": files["lines"], "sample_step_m": obs.LINE_STEP_M},
        "gps": {"path": files["gps"], "noise_sigma_m": obs.GPS_SIGMA_M},
        "occluder": {"description": "a tree in front of main_north, rendered into the photos "
                                    "only (not in mesh.ply, not in eval views)",
                     "path": files["gt_occluder"]},
        "eval": {"views": eval_views, "cameras": files["eval_cameras"], "colmap": "eval/sparse",
                 "content": "pure GT albedo rendered with the true camera (supersampled, "
                            "distorted), premultiplied over black; mask = coverage >= 0.5; "
                            "faces = uint32 mesh face index + 1, 0 = background"},
        "files": files,
    }


def _gt_view(origin, mesh, frames, textures, face_facade) -> SampleScene:
    """A SampleScene holding just enough to call gt_color_at during generation."""
    return SampleScene(Path("."), {}, origin, mesh, frames, textures, face_facade, None, [], [],
                       [], None)
