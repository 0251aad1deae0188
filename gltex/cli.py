"""The ``gltex`` command line: argparse over the API (``gltex.api``).

Each subcommand parses its options into the stage's option dataclass (whose fields are
the defaults, ``gltex.options``), calls one API function and prints where its output
went. User errors (``InputError``) print one line naming the file and exit with status 2.
Heavy modules are imported inside the subcommands, so ``gltex --help`` stays cheap.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from gltex import __version__
from gltex.cliargs import (add_camera_arguments, add_masks_argument, add_up_argument,
                           camera_source, check_output, masks_argument, option_flags,
                           print_notes, up_argument)
from gltex.errors import GltexError, InputError
from gltex.options import CullingOptions, TextureOptions
from gltex.progress import TerminalProgress

EXIT_INPUT = 2
ANGLE_FLAG = {"max_angle_deg": "--max-angle"}  # option fields whose flag is not --field-name

DEFAULT_SAMPLE_DIR = Path("gltex-sample")


# --- sample -----------------------------------------------------------------------------

def _add_sample(sub) -> None:
    p = sub.add_parser(
        "sample", help="write the procedural sample scene",
        description=(
            "Generate the deterministic procedural sample scene: a two-block building "
            "(mesh.ply, absolute coordinates), ground-truth façade textures, distorted "
            "noisy JPEG photos with exposure differences and a tree in front of a wall, "
            "a COLMAP model with true poses (sparse/) and perturbed poses "
            "(sparse_perturbed/), gcp.json, lines.json, gps.json, held-out evaluation "
            "views (eval/) and a scene.json manifest."))
    p.add_argument("--out", type=Path, required=True, help="output directory")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--photos", type=int, default=None,
                   help="number of photos (default 24; --district: photos per building, 4)")
    p.add_argument("--width", type=int, default=None,
                   help="photo width, px (default 1600; --district 640)")
    p.add_argument("--height", type=int, default=None,
                   help="photo height, px (default 1200; --district 480)")
    p.add_argument("--occluders", choices=("default", "hard"), default="default",
                   help="hard: the tree 2.7 m in front of the wall, hiding parts of it in "
                        "their best photos (default: 4.5 m)")
    p.add_argument("--district", type=int, default=None, metavar="N",
                   help="write a district instead: N LOD2 buildings along a street as "
                        "CityGML 2.0 (EPSG:25832) with street-level photos, COLMAP, GPS, "
                        "ground truth and eval views per building (gltex.sample.district)")
    p.add_argument("--small", action="store_true",
                   help="the small test preset (district: 3 buildings unless N is given)")
    p.set_defaults(run=_run_sample)


def _run_sample(args) -> int:
    from gltex.sample import generate_sample

    check_output(args.out)
    t0 = time.perf_counter()
    if args.district is not None:
        from gltex.sample.district import generate_district

        scene = generate_district(args.out, args.district, seed=args.seed, small=args.small,
                                  photos_per_building=args.photos, width=args.width,
                                  height=args.height, progress=TerminalProgress())
    else:
        scene = generate_sample(args.out, seed=args.seed, n_photos=args.photos,
                                width=args.width, height=args.height, small=args.small,
                                occluders=args.occluders, progress=TerminalProgress())
    print(f"sample scene written to {scene.root} in {time.perf_counter() - t0:.1f} s")
    return 0


# --- demo -------------------------------------------------------------------------------

def _add_demo(sub) -> None:
    p = sub.add_parser(
        "demo", help="run the pipeline on the bundled sample scene",
        description=(
            "Generate (or reuse) the procedural sample scene in --dir, texture it with its "
            "true poses (façade mode unless --mode atlas), write DIR/out/model.glb, .obj, "
            ".dae, .gml, a thumbnail and model.json, and score the result against the "
            "held-out ground-truth views (PSNR, SSIM, coverage, the region behind the tree)."))
    p.add_argument("--dir", type=Path, default=DEFAULT_SAMPLE_DIR,
                   help=f"work directory (default ./{DEFAULT_SAMPLE_DIR})")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--mode", choices=("facade", "atlas"), default="facade")
    p.add_argument("--no-evaluate", action="store_true",
                   help="skip scoring against the held-out ground-truth views")
    p.set_defaults(run=_run_demo)


def _run_demo(args) -> int:
    from gltex.demo import run_demo

    check_output(args.dir, "--dir")
    return run_demo(args.dir, seed=args.seed, mode=args.mode, evaluate=not args.no_evaluate,
                    progress=TerminalProgress())


# --- visibility -------------------------------------------------------------------------

def _add_visibility(sub) -> None:
    p = sub.add_parser(
        "visibility", help="per-photo label/depth buffers and what each photo sees",
        description=(
            "Render, for every photo of a COLMAP model, which triangle each pixel sees "
            "(z-buffer on the GPU, lens distortion included) and reduce it to: "
            "image_names (COLMAP order by image_id), pixel_counts (int32, n_images x "
            "n_faces: visible pixels of each triangle in each photo after back-face, "
            "viewing-angle and distance culling), facade_of_face (int32), facade_images "
            "(bool, n_facades x n_images), facade_coverage and face_areas, in one .npz."))
    p.add_argument("--mesh", type=Path, required=True, help="mesh file (PLY/OBJ/GLB/OFF)")
    add_camera_arguments(p, photos=False)
    add_up_argument(p)
    add_masks_argument(p)
    p.add_argument("--out", type=Path, required=True, help="output .npz")
    p.add_argument("--max-angle", type=float, default=CullingOptions.max_angle_deg,
                   help="largest viewing angle counted, degrees (default "
                        f"{CullingOptions.max_angle_deg:g})")
    p.add_argument("--max-distance", type=float, default=None,
                   help="largest camera-to-triangle distance counted (default: none)")
    p.add_argument("--save-buffers", type=Path, default=None, metavar="DIR",
                   help="also write colour-coded label and depth PNGs per photo")
    p.set_defaults(run=_run_visibility)


def _run_visibility(args) -> int:
    import gltex
    from gltex.gl import get_context

    with option_flags(ANGLE_FLAG):
        options = CullingOptions(max_angle_deg=args.max_angle, max_distance=args.max_distance)
    check_output(args.out, folder=False)
    check_output(args.save_buffers, "--save-buffers")
    t0 = time.perf_counter()
    scene = gltex.load_scene(args.mesh, camera_source(args), up=up_argument(args),
                             masks=masks_argument(args))
    print_notes(scene.notes)
    gl = get_context()
    vis = gltex.visibility(scene, options, save_buffers=args.save_buffers, gl=gl,
                           progress=TerminalProgress())
    path = vis.save_npz(args.out)
    seen = int((vis.n_images_per_face() > 0).sum())
    print(f"{path}: {vis.n_images} photos, {vis.n_faces} triangles ({seen} seen by at least "
          f"one photo); {gl.renderer}; {time.perf_counter() - t0:.1f} s")
    if args.save_buffers is not None:
        print(f"label/depth previews in {args.save_buffers}")
    return 0


# --- texture ----------------------------------------------------------------------------

def _add_texture(sub) -> None:
    p = sub.add_parser(
        "texture", help="texture a mesh from calibrated photos and export it",
        description=(
            "Texture MESH from the photos in IMAGES_DIR with the cameras of the COLMAP model "
            "SPARSE_DIR. Façade mode (default) makes one rectified texture per planar façade "
            "at the ground sampling distance of its best photo, combining photos robustly "
            "(occlusions by the model are tested, objects in front that are not in the model "
            "are voted out); atlas mode gives every triangle exactly one photo (graph-cut "
            "MRF, no blending). Writes OUT_DIR/model.glb (always), the other --formats "
            "(model.obj + .mtl, model.dae, model.gml, with PNG textures), "
            "model_thumbnail.png and model.json (parameters, per-façade GSD and coverage, "
            "photos used, colour gains, timings), all in the mesh's world frame with its "
            "vertices and triangle order."))
    p.add_argument("--mesh", type=Path, required=True, help="mesh file (PLY/OBJ/GLB/OFF)")
    add_camera_arguments(p)
    add_up_argument(p)
    add_masks_argument(p)
    p.add_argument("--images", type=Path, required=True, help="folder of the photos")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--mode", choices=("facade", "atlas"), default="facade")
    p.add_argument("--formats", default="glb", help="comma list of glb,obj,dae,citygml")
    p.add_argument("--gsd", type=float, default=None,
                   help="metres per texel (default: from the best photo of each façade)")
    p.add_argument("--max-angle", type=float, default=TextureOptions.max_angle_deg,
                   help="largest viewing angle used, degrees (default "
                        f"{TextureOptions.max_angle_deg:g})")
    p.add_argument("--max-texels", type=float, default=TextureOptions.max_texels,
                   help=f"total texel budget (default {TextureOptions.max_texels:.0e})")
    p.add_argument("--page-size", type=int, default=TextureOptions.page_size,
                   help=f"texture page side, texels (default {TextureOptions.page_size})")
    p.add_argument("--no-colour-adjust", action="store_true",
                   help="do not solve per-photo exposure gains")
    p.add_argument("--occluders", choices=("on", "3d", "off"),
                   default="on" if TextureOptions.detect_occluders else "off",
                   help="detect what stands in front of the mesh in each photo (trees, cars, "
                        "people) and leave it out; 3d: the detections also placed in 3-D "
                        "and marked in every photo (default "
                        f"{'on' if TextureOptions.detect_occluders else 'off'})")
    p.add_argument("--save-buffers", type=Path, default=None, metavar="DIR",
                   help="write each photo's detected occlusion (NAME.occlusion.png) there")
    p.add_argument("--crs", default=None, help="CRS of the world frame, e.g. EPSG:2154")
    p.add_argument("--images-from", type=Path, default=None, metavar="SELECTION_JSON",
                   help="texture with the photos listed under \"selected\" in this "
                        "selection.json only (from `gltex select`)")
    p.add_argument("--bands", type=Path, default=None, metavar="DIR",
                   help="also resample an N-band image set onto the same layout: one "
                        "float32/uint16 TIFF or NPY per photo named like it (DIR/IMG_1.tif "
                        "for IMG_1.jpg; (H, W, N) or (N, H, W)) at the photo's size; writes "
                        "bands_NN.tif (float32 GeoTIFF per page), model_bands.glb "
                        "(false colour) and bands.json")
    p.add_argument("--panorama", type=Path, action="append", default=None,
                   metavar="CAMERA_JSON",
                   help="with --bands: the band images are these panoramic line cameras' "
                        "(camera.json, \"model\": \"panoramic_line\", as register-image "
                        "--camera takes it; repeatable), not the photos': one band file per "
                        "panorama in DIR named like the camera's \"name\" (DIR/panorama.npy "
                        "for \"name\": \"panorama\"), texels from the panoramas that see them")
    p.add_argument("--false-colour", default=None, metavar="R,G,B",
                   help="with --bands: 0-based bands of model_bands.glb, 3 for an RGB "
                        "composite or 1 for a colour map (default: first, middle, last)")
    p.set_defaults(run=_run_texture)


def _run_texture(args) -> int:
    import gltex
    from gltex.texturing.output import parse_formats

    formats = parse_formats(args.formats)
    with option_flags(ANGLE_FLAG):
        options = TextureOptions(mode=args.mode, gsd=args.gsd, max_angle_deg=args.max_angle,
                                 max_texels=args.max_texels, page_size=args.page_size,
                                 colour_adjust=not args.no_colour_adjust,
                                 detect_occluders=args.occluders in ("on", "3d"),
                                 occluder_points3d=args.occluders == "3d",
                                 occlusion_dir=None if args.save_buffers is None
                                 else str(args.save_buffers))
    check_output(args.out)
    if args.panorama and args.bands is None:
        raise InputError("--panorama needs --bands DIR (the folder of the panoramas' bands)")
    t0 = time.perf_counter()
    scene = gltex.load_scene(args.mesh, camera_source(args), args.images,
                             photos=args.images_from,
                             skip_missing_photos=args.skip_missing_photos, up=up_argument(args),
                             masks=masks_argument(args))
    print_notes(scene.notes)
    progress = TerminalProgress()
    if args.bands is not None:
        try:
            fc = (None if args.false_colour is None else
                  [int(t) for t in args.false_colour.split(",") if t.strip()])
        except ValueError:
            raise InputError(f"--false-colour must be band numbers, got {args.false_colour!r}")
        bands = gltex.texture_bands(scene, args.bands, options, false_colour=fc,
                                    panoramas=args.panorama, progress=progress)
        result = bands.rgb
        paths = bands.save(args.out, formats, crs=args.crs, progress=progress)
    else:
        result = gltex.texture(scene, options, progress=progress)
        paths = result.save(args.out, formats, crs=args.crs, progress=progress)
    r = result.report
    print(f"textured {r['n_faces']} triangles from {r['n_photos']} photos ({args.mode} mode) "
          f"in {time.perf_counter() - t0:.1f} s; {r['coverage_seen']:.1%} of the textured area "
          f"seen, {r['faces_untextured']} triangles seen by no photo")
    for kind, path in paths.items():
        print(f"  {kind:10} {path}")
    return 0


# --- stages whose command lines live beside them ------------------------------------------
#
# Each module has ``HELP`` (one line), ``DESCRIPTION`` (the --help text, file formats
# included), ``add_arguments(parser)`` and ``run(args) -> int``; it imports its stage
# only inside ``run``.

_STAGE_MODULES = {
    "adjust": "gltex.adjustment.cli",
    "match": "gltex.adjustment.match_cli",
    "select": "gltex.selection.cli",
    "ortho": "gltex.ortho.cli",
    "city": "gltex.city.cli",
    "register-cloud": "gltex.registration.cli",
    "register-image": "gltex.registration.image_cli",
    "serve": "gltex.service.cli",
    "view": "gltex.service.view_cli",
}


def _add_stage(sub, name: str, module_name: str) -> None:
    import importlib

    module = importlib.import_module(module_name)
    p = sub.add_parser(name, help=module.HELP, description=module.DESCRIPTION,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    module.add_arguments(p)
    p.set_defaults(run=module.run)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gltex",
        description="Headless GPU texturing of 3D models from calibrated photographs.")
    parser.add_argument("--version", action="version", version=f"gltex {__version__}")
    parser.add_argument("--egl-device", type=int, default=None, metavar="N",
                        help="EGL device index of the GPU to use (default: $GLTEX_EGL_DEVICE "
                             "or 0)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    _add_demo(sub)
    _add_sample(sub)
    _add_visibility(sub)
    _add_texture(sub)
    for name, module_name in _STAGE_MODULES.items():
        _add_stage(sub, name, module_name)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.egl_device is not None:
        import os

        from gltex.gl.context import ENV_DEVICE

        os.environ[ENV_DEVICE] = str(args.egl_device)
    from gltex.blas import single_threaded_blas
    from gltex.memory import return_freed_memory

    return_freed_memory()  # this process's stages free photo-sized buffers: give them back
    try:
        with single_threaded_blas():  # its products are tall and thin (gltex.blas)
            return args.run(args)
    except InputError as err:
        print(f"gltex {args.command}: error: {err}", file=sys.stderr)
        return EXIT_INPUT
    except GltexError as err:
        print(f"gltex {args.command}: error: {err}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
