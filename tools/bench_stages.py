"""Where a `gltex texture` run spends its time: GL work against CPU work, per stage.

Issue 15 asks for the CPU stages (everything but the GL draws and their readback) to take
at most 1 s on Sceaux ``mesh.ply`` and 3 s on ``mesh_refine.ply``, and at most 25 % of the
wall, and where the GL stages keep the wall above target on llvmpipe, for the GL floor to
be measured. This benchmark runs the command twice per input:

1. as a user does, in a fresh process (``python -m gltex texture ...``), for the wall time
   and the peak resident set (``/proc``'s ``ru_maxrss`` of the child);
2. in this process through ``gltex.cli.main``, with every moderngl call that makes or
   waits for GL work timed (draws, framebuffer reads, texture and buffer writes and
   reads, texture allocation, program compilation, memory barriers, finish) and the
   thumbnail's pyrender draw: on llvmpipe draws run on the CPU at the next sync point, so
   the sum of these calls is the GL floor, and the rest of each stage is CPU work.

    python tools/bench_stages.py [--sceaux mesh.ply,mesh_refine.ply] [--sample DIR]
                                 [--holdout 00003.jpg]

Prints per input: the fresh process's wall and peak RSS, then per stage of ``model.json``
its wall, GL and CPU seconds, and the totals with the CPU share of the wall.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
SCEAUX = REPO.parent / "shared" / "real" / "sceaux"

# moderngl methods that issue GL work or wait for it (class name -> method names)
GL_METHODS = {
    "VertexArray": ("render", "render_indirect", "transform"),
    "Framebuffer": ("read", "read_into", "clear"),
    "Texture": ("write", "read", "read_into", "build_mipmaps"),
    "TextureArray": ("write", "read", "read_into", "build_mipmaps"),
    "Buffer": ("write", "read", "read_into", "clear", "orphan"),
    "ComputeShader": ("run",),
    "Context": ("texture", "texture_array", "framebuffer", "buffer", "program",
                "compute_shader", "finish", "memory_barrier", "copy_framebuffer"),
}


class GLClock:
    """Seconds spent inside GL calls, added up while ``stage`` names the current stage."""

    def __init__(self):
        self.seconds = defaultdict(float)
        self.stage = "start"
        self._depth = 0

    def wrap(self, owner, name: str) -> None:
        fn = getattr(owner, name, None)
        if fn is None:
            return
        clock = self

        def timed(*args, **kwargs):
            if clock._depth:  # a GL call inside a GL call (e.g. read -> read_into)
                return fn(*args, **kwargs)
            clock._depth += 1
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                clock.seconds[clock.stage] += time.perf_counter() - t0
                clock._depth -= 1

        setattr(owner, name, timed)

    def install(self) -> None:
        import moderngl

        for cls, names in GL_METHODS.items():
            for name in names:
                self.wrap(getattr(moderngl, cls), name)
        import gltex.render.preview as preview
        import gltex.texturing.output as output
        import gltex.texturing.resident as resident

        self.wrap(preview, "render_preview")  # pyrender's draw of the thumbnail
        for owner, name, stage in STAGES(resident, output):
            self.within(owner, name, stage)

    def within(self, owner, name: str, stage: str) -> None:
        """Count the GL calls made inside ``owner.name`` towards ``stage``."""
        fn = getattr(owner, name)
        clock = self

        def staged(*args, **kwargs):
            outer, clock.stage = clock.stage, stage
            try:
                return fn(*args, **kwargs)
            finally:
                clock.stage = outer

        setattr(owner, name, staged)


def STAGES(resident, output):
    """(owner, function name, model.json timing key) of the stages that draw."""
    rs = resident.ResidentScene
    return [(rs, "_detect", "occluders_s"), (rs, "_render_cameras", "visibility_s"),
            (rs, "_ensure_layers", "resample_s"), (rs, "_resample_whole", "resample_s"),
            (rs, "_resample", "resample_s"), (output, "write_outputs", "export_s")]


def fresh_process(argv: list[str]) -> tuple[float, float]:
    """(wall s, peak RSS MB) of ``python -m gltex`` ``argv`` in a child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "gltex", *argv], check=True, cwd=REPO,
                   stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    if peak <= before:
        print("  (peak RSS not below an earlier child's: read it from /usr/bin/time -v)")
    return wall, peak / 1024.0


def instrumented(argv: list[str], clock: GLClock, out: Path) -> dict:
    """Run ``gltex`` ``argv`` in this process; returns model.json's timings and the GL
    seconds per stage."""
    import json

    from gltex.cli import main

    clock.seconds.clear()
    clock.stage = "outside"
    t0 = time.perf_counter()
    rc = main(argv)
    wall = time.perf_counter() - t0
    if rc:
        raise SystemExit(f"gltex {' '.join(argv)} exited {rc}")
    report = json.loads((out / "model.json").read_text())
    return {"wall": wall, "timings": report["timings_s"], "gl": dict(clock.seconds)}


def print_split(name: str, wall: float, rss: float, run: dict) -> None:
    print(f"\n{name}: fresh process {wall:.2f} s wall, peak RSS {rss:.0f} MB; "
          f"in process {run['wall']:.2f} s")
    per = defaultdict(float, run["gl"])
    print(f"  {'stage':14} {'wall s':>7} {'GL s':>7} {'CPU s':>7}")
    total_gl = 0.0
    for key, sec in run["timings"].items():
        g = min(per.pop(key, 0.0), sec)
        total_gl += g
        print(f"  {key[:-2]:14} {sec:7.2f} {g:7.2f} {sec - g:7.2f}")
    rest = per.pop("outside", 0.0) + sum(per.values())
    total_gl += rest
    staged = sum(run["timings"].values())
    outside = run["wall"] - staged
    print(f"  {'outside stages':14} {outside:7.2f} {rest:7.2f} {outside - rest:7.2f}  "
          f"(start-up, scene loading, GL context)")
    cpu = run["wall"] - total_gl
    print(f"  total: GL floor {total_gl:.2f} s, CPU {cpu:.2f} s = "
          f"{100 * cpu / run['wall']:.0f} % of the in-process wall")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sceaux", default="mesh.ply",
                    help="comma list of Sceaux meshes ('' for none)")
    ap.add_argument("--holdout", default="00003.jpg", help="Sceaux photo left out")
    ap.add_argument("--sample", type=Path, default=None, help="a sample folder to run too")
    args = ap.parse_args()
    clock = GLClock()
    clock.install()
    runs = []
    if args.sceaux and SCEAUX.is_dir():
        images = Path(tempfile.mkdtemp(prefix="gltex_bench_images_"))
        for photo in sorted((SCEAUX / "images").iterdir()):
            if photo.name != args.holdout:
                os.symlink(photo, images / photo.name)
        for mesh in args.sceaux.split(","):
            runs.append((f"Sceaux {mesh}, {args.holdout} held out",
                         ["texture", "--mesh", str(SCEAUX / mesh), "--colmap",
                          str(SCEAUX / "sparse"), "--images", str(images),
                          "--skip-missing-photos"]))
    elif args.sceaux:
        print(f"real scene not found at {SCEAUX}; skipped")
    if args.sample is not None:
        s = args.sample
        runs.append((f"sample {s}", ["texture", "--mesh", str(s / "mesh.ply"), "--colmap",
                                     str(s / "sparse"), "--images", str(s / "images")]))
    for name, argv in runs:
        out = Path(tempfile.mkdtemp(prefix="gltex_bench_out_"))
        wall, rss = fresh_process([*argv, "--out", str(out / "fresh")])
        run = instrumented([*argv, "--out", str(out / "inproc")], clock, out / "inproc")
        print_split(name, wall, rss, run)


if __name__ == "__main__":
    main()
