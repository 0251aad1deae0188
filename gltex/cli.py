"""The ``gltex`` command line: a thin layer over the library's stage functions.

Each subcommand parses its options, calls one library function and prints where its
output went. A subcommand whose stage is not built yet says so and exits with status 3.
User errors (``InputError``) print one line naming the file and exit with status 2.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from gltex import __version__
from gltex.errors import GltexError, InputError, NotBuiltError
from gltex.progress import TerminalProgress

EXIT_INPUT = 2
EXIT_NOT_BUILT = 3

DEFAULT_SAMPLE_DIR = Path("gltex-sample")


def _not_built(stage: str, issue: str):
    def run(args) -> int:
        raise NotBuiltError(
            f"`gltex {stage}` is not built yet in gltex {__version__} ({issue}); "
            "nothing was computed or written.")
    return run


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
    p.add_argument("--photos", type=int, default=24, help="number of photos (default 24)")
    p.add_argument("--width", type=int, default=1600, help="photo width, px (default 1600)")
    p.add_argument("--height", type=int, default=1200, help="photo height, px (default 1200)")
    p.set_defaults(run=_run_sample)


def _run_sample(args) -> int:
    from gltex.sample import generate_sample

    t0 = time.perf_counter()
    scene = generate_sample(args.out, seed=args.seed, n_photos=args.photos,
                            width=args.width, height=args.height,
                            progress=TerminalProgress())
    print(f"sample scene written to {scene.root} in {time.perf_counter() - t0:.1f} s")
    return 0


# --- demo -------------------------------------------------------------------------------

def _add_demo(sub) -> None:
    p = sub.add_parser(
        "demo", help="run the pipeline on the bundled sample scene",
        description=(
            "Generate (or reuse) the sample scene in --dir and run every gltex stage that "
            "is built on it, printing what each produced."))
    p.add_argument("--dir", type=Path, default=DEFAULT_SAMPLE_DIR,
                   help=f"work directory (default ./{DEFAULT_SAMPLE_DIR})")
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(run=_run_demo)


def _run_demo(args) -> int:
    from gltex.demo import run_demo

    return run_demo(args.dir, seed=args.seed, progress=TerminalProgress())


# --- stages still to come ---------------------------------------------------------------

_PENDING = {
    "visibility": ("per-camera label/depth buffers and visibility products "
                   "(--mesh MESH --colmap SPARSE_DIR --out vis.npz)", "issue 3"),
    "texture": ("projective texturing, façade or atlas mode, and exports "
                "(--mesh MESH --colmap SPARSE_DIR --images DIR --out DIR)", "issue 4"),
    "adjust": ("bundle adjustment with tie points, GCPs, control lines and GPS", "issue 5"),
    "select": ("photo selection and texture-quality reports", "issue 6"),
    "ortho": ("true orthophotos and DSM as GeoTIFF", "issue 8"),
    "serve": ("HTTP job service with a GPU-resident scene cache", "issue 7"),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gltex",
        description="Headless GPU texturing of 3D models from calibrated photographs.")
    parser.add_argument("--version", action="version", version=f"gltex {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    _add_demo(sub)
    _add_sample(sub)
    for name, (what, issue) in _PENDING.items():
        p = sub.add_parser(name, help=f"{what} [not built yet]",
                           description=f"{what}. Not built yet in this version ({issue}).")
        p.add_argument("rest", nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
        p.set_defaults(run=_not_built(name, issue))
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except InputError as err:
        print(f"gltex {args.command}: error: {err}", file=sys.stderr)
        return EXIT_INPUT
    except NotBuiltError as err:
        print(f"gltex {args.command}: {err}", file=sys.stderr)
        return EXIT_NOT_BUILT
    except GltexError as err:
        print(f"gltex {args.command}: error: {err}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
