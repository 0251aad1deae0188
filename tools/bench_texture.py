"""Accuracy benchmark of texturing: gltex façade and atlas modes against a naive texturer.

On the sample scene (true poses): texture with each mode, render the result into the
held-out views and compare with the ground-truth albedo renders: PSNR after a global
per-channel gain, SSIM, coverage of the area seen by any photo, and PSNR on the façade
region that the tree hides in one of its 3 best-resolution photos ("best3"), in at least
one photo ("occluder") and in none ("rest"). On the real Sceaux photos
(../shared/real/sceaux, when present): leave-one-out, texture from the other photos and
compare a render with the held-out photo inside the mesh's silhouette.

    python tools/bench_texture.py [--sample DIR] [--small] [--occluders hard] [--sceaux]
                                  [--holdout 3,7]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from gltex.evaluate import psnr_after_gain, render_model, ssim  # noqa: E402
from gltex.gl import get_context  # noqa: E402
from gltex.sample import generate_sample, load_sample  # noqa: E402
from gltex.sample.evaluation import evaluate_model, summarize, training_visibility  # noqa
from gltex.scene import Scene, load_scene  # noqa: E402
from gltex.texturing.pipeline import TextureOptions  # noqa: E402
from gltex.texturing.resident import texture_scene  # noqa: E402

from tests.naive_texturer import naive_texture  # noqa: E402  (the baseline)

# mode -> how to texture a scene with it: gltex's two modes and the naive baseline
MODES = {
    "naive": lambda scene, gl: naive_texture(scene, gl=gl),
    "facade": lambda scene, gl: texture_scene(scene, TextureOptions(mode="facade"), gl=gl),
    "atlas": lambda scene, gl: texture_scene(scene, TextureOptions(mode="atlas"), gl=gl),
    # with the off-model occluders detected (gltex.zbuffer.occluders, issue 16)
    "facade+occ": lambda scene, gl: texture_scene(
        scene, TextureOptions(mode="facade", detect_occluders=True), gl=gl),
    "atlas+occ": lambda scene, gl: texture_scene(
        scene, TextureOptions(mode="atlas", detect_occluders=True), gl=gl),
}
SCEAUX = REPO.parent / "shared" / "real" / "sceaux"


def bench_sample(root: Path, small: bool, occluders: str = "default") -> None:
    if not (root / "scene.json").is_file():
        t0 = time.perf_counter()
        generate_sample(root, small=small, occluders=occluders)
        print(f"generated sample in {root} ({time.perf_counter() - t0:.1f} s)")
    smp = load_sample(root)
    scene = load_scene(root / "mesh.ply", root / "sparse", root / "images")
    gl = get_context()
    print(f"renderer: {gl.renderer}; {len(scene.cameras)} photos "
          f"{scene.cameras[0].intrinsics.width}x{scene.cameras[0].intrinsics.height}, "
          f"{scene.mesh.n_faces} triangles, {len(smp.eval_cameras)} held-out views")
    train = training_visibility(gl, smp)
    rows = {}
    for name, run in MODES.items():
        t0, c0 = time.perf_counter(), time.process_time()
        res = run(scene, gl)
        dt, cpu = time.perf_counter() - t0, time.process_time() - c0
        occ = res.report.get("timings_s", {}).get("occluders_s", 0.0)
        rows[name] = summarize(evaluate_model(gl, smp, res.model, train)) | {
            "seconds": dt, "cpu": cpu, "occluders_s": occ}
    r0 = next(iter(rows.values()))
    print(f"seen pixels hidden by the tree in one of their 3 best photos: "
          f"{100 * r0['best3_fraction']:.2f} %, in at least one photo: "
          f"{100 * r0['occluder_fraction']:.2f} %")
    print(f"\n{'mode':10} {'PSNR dB':>8} {'vs naive':>9} {'SSIM':>6} {'coverage':>9} "
          f"{'best3':>7} {'occluder':>9} {'rest':>7} {'best3-rest':>10} {'time s':>7} "
          f"{'cpu s':>6} {'detect s':>8}")
    base = rows["naive"]["psnr"]
    for name, r in rows.items():
        print(f"{name:10} {r['psnr']:8.2f} {r['psnr'] - base:+9.2f} {r['ssim']:6.3f} "
              f"{r['coverage']:9.4f} {r['psnr_best3']:7.2f} {r['psnr_occluder']:9.2f} "
              f"{r['psnr_rest']:7.2f} {r['psnr_best3'] - r['psnr_rest']:+10.2f} "
              f"{r['seconds']:7.1f} {r['cpu']:6.1f} {r['occluders_s']:8.1f}")
    print("time s: wall clock; cpu s: this process's CPU time (all its threads, llvmpipe's "
          "included), steadier than wall time on a shared machine; detect s: the detection "
          "stage (wall)")


def bench_sceaux(holdouts: list[int], mesh_name: str) -> None:
    if not SCEAUX.is_dir():
        print(f"real scene not found at {SCEAUX}; skipped")
        return
    full = load_scene(SCEAUX / mesh_name, SCEAUX / "sparse", SCEAUX / "images")
    gl = get_context()
    from gltex.io.photos import load_photo
    from gltex.zbuffer.occluders import mesh_occluder_masks

    # the held-out photos' own occluders, detected from their neighbours among all photos:
    # "clear" scores only the pixels where the held-out photo itself sees the surface
    t0 = time.perf_counter()
    own, _ = mesh_occluder_masks(gl, full.mesh.vertices, full.mesh.faces, full.cameras,
                                 lambda i: load_photo(full.photo_path(full.cameras[i])),
                                 origin=full.origin)
    print(f"\nSceaux leave-one-out, {mesh_name} ({full.mesh.n_faces} triangles), "
          f"PSNR/SSIM inside the mesh silhouette of the held-out photo; clear: PSNR where "
          f"the held-out photo's own detection ({time.perf_counter() - t0:.1f} s for all) "
          f"sees no occluder")
    print(f"{'held out':10} {'mode':10} {'PSNR dB':>8} {'SSIM':>6} {'clear':>6} "
          f"{'own occ':>8} {'time s':>7} {'cpu s':>6}")
    for k in holdouts:
        held = full.cameras[k]
        rest = [c for i, c in enumerate(full.cameras) if i != k]
        scene = Scene(full.mesh, rest, full.image_dir, full.origin)
        photo = load_photo(full.photo_path(held)).astype(np.float32) / 255.0
        clear = own[k].keep_mask(1)
        for name, run in MODES.items():
            t0, c0 = time.perf_counter(), time.process_time()
            res = run(scene, gl)
            dt, cpu = time.perf_counter() - t0, time.process_time() - c0
            out = render_model(gl, res.model, held, supersample=1)
            pred = out.rgb.astype(np.float32) / 255.0
            mask = out.mask
            print(f"{held.name:10} {name:10} {psnr_after_gain(pred, photo, mask):8.2f} "
                  f"{ssim(pred, photo, mask):6.3f} "
                  f"{psnr_after_gain(pred, photo, mask & clear):6.2f} "
                  f"{(mask & ~clear).sum() / max(mask.sum(), 1):8.2%} {dt:7.1f} {cpu:6.1f}",
                  flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sample", type=Path, default=None, help="sample dir (made if absent)")
    ap.add_argument("--small", action="store_true", help="small sample preset")
    ap.add_argument("--occluders", choices=("default", "hard"), default="default",
                    help="sample occluder preset when the sample is made here")
    ap.add_argument("--sceaux", action="store_true", help="also run Sceaux leave-one-out")
    ap.add_argument("--holdout", default="3", help="Sceaux photos to hold out (indices)")
    ap.add_argument("--sceaux-mesh", default="mesh.ply")
    ap.add_argument("--no-sample", action="store_true")
    args = ap.parse_args()
    if not args.no_sample:
        root = args.sample or Path(tempfile.mkdtemp(prefix="gltex-bench-"))
        bench_sample(root, args.small, args.occluders)
    if args.sceaux:
        bench_sceaux([int(x) for x in args.holdout.split(",")], args.sceaux_mesh)


if __name__ == "__main__":
    main()
