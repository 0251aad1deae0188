"""Accuracy benchmark of texturing: gltex façade and atlas modes against a naive texturer.

On the sample scene (true poses): texture with each mode, render the result into the
held-out views and compare with the ground-truth albedo renders: PSNR after a global
per-channel gain, SSIM, coverage of the area seen by any photo, and PSNR on the façade
region that the tree hides in one of its 3 best-resolution photos ("best3"), in at least
one photo ("occluder") and in none ("rest"). On the real Sceaux photos
(../shared/real/sceaux, when present): leave-one-out, texture from the other photos and
compare a render with the held-out photo inside the mesh's silhouette.

    python tools/bench_texture.py [--sample DIR] [--small] [--occluders hard] [--sceaux]
                                  [--modes facade,atlas] [--oracle-masks]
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
from gltex.sample.evaluation import (  # noqa: E402
    evaluate_model, summarize, training_resolutions, training_visibility, view_points)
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
    # ... with the detections placed in 3-D (TextureOptions.occluder_points3d)
    "facade+occ3d": lambda scene, gl: texture_scene(scene, TextureOptions(
        mode="facade", detect_occluders=True, occluder_points3d=True), gl=gl),
    "atlas+occ3d": lambda scene, gl: texture_scene(scene, TextureOptions(
        mode="atlas", detect_occluders=True, occluder_points3d=True), gl=gl),
}
SCEAUX = REPO.parent / "shared" / "real" / "sceaux"


def write_oracle_masks(smp, train, folder: Path, grow: int = 1) -> Path:
    """The ground-truth occluder masks of every training photo as user masks in COLMAP's
    convention (``gltex.io.masks``: ``NAME.png``, 0 = ignore): 0 where the render with
    the occluders shows the tree or the car (``training_visibility``'s ``tree``, the
    truth tests/test_occluders.py scores detection against), grown by ``grow`` pixels
    (the photos are rendered 2x supersampled: a pixel whose centre shows the wall can be
    part occluder). The best any per-photo detection can do."""
    import cv2

    from gltex.io.masks import mask_path

    kernel = np.ones((2 * grow + 1, 2 * grow + 1), np.uint8)
    for cam, occ in zip(smp.cameras, train.tree):
        occ = occ.astype(np.uint8)
        if grow > 0:
            occ = cv2.dilate(occ, kernel)
        path = mask_path(folder, cam.name)
        path.parent.mkdir(parents=True, exist_ok=True)
        cv2.imwrite(str(path), np.where(occ > 0, 0, 255).astype(np.uint8))
    return folder


MIN_SPLIT_PIXELS = 200  # views with fewer pixels in a split region are left out of it


def _clear_resolution(smp, train, cam, labels, depth) -> np.ndarray:
    """(H, W) per held-out pixel: the resolution (px per metre across the surface, the
    ranking of ``gltex.sample.evaluation._surface_masks``) of the best training photo that
    sees its surface point clear of the occluders over that of the best one that sees it
    at all (0 where none sees it clear; 1 where the best photo is clear)."""
    rows, cols, pts, face, normals = view_points(smp, cam, labels, depth)
    best_any, best_clear = np.zeros(len(pts)), np.zeros(len(pts))
    for _, hidden, res in training_resolutions(smp, train, pts, face, normals):
        best_any = np.maximum(best_any, res)
        best_clear = np.maximum(best_clear, np.where(hidden, 0.0, res))
    out = np.zeros(labels.shape)
    out[rows, cols] = best_clear / np.maximum(best_any, 1e-9)
    return out


# the regions Best3Split scores, in print order: (key, column title)
SPLIT_COLUMNS = (("clear", "b3 clear"), ("none", "b3 none"), ("hires", "b3 >=.5"),
                 ("lores", "b3 <.5"), ("b3wall", "b3 wall"), ("restwall", "restwall"),
                 ("b3ground", "b3 grnd"), ("restground", "restgrnd"))


class Best3Split:
    """The held-out views' ground truth with their best3 pixels split by what the training
    photos saw (computed once per sample): ``clear`` = best3 points that at least one
    training photo sees clear of the occluders (the bench's best3 region), ``none`` =
    best3 points that every training photo seeing the wall point there sees the occluder
    instead (only hole filling or an occluded photo can paint them); the clear ones split
    by the resolution of their best clear photo against their best photo (``hires`` >=
    0.5, ``lores`` < 0.5: painted from far or oblique photos only) and by surface
    (``b3wall`` / ``b3ground``: face normal within 45 deg of vertical is ground), and the
    bench's ``rest`` (seen clear, hidden in no photo) by surface likewise."""

    def __init__(self, gl, smp, train):
        from gltex.sample.evaluation import _surface_masks

        self.views = []
        for cam in smp.eval_cameras:
            gt = smp.render_gt(gl, cam, outputs=("rgb", "mask", "labels", "depth"))
            seen, occ, best3 = _surface_masks(smp, train, cam, gt.labels, gt.depth)
            hit = gt.mask & (gt.labels > 0)
            b3, rest = best3 & hit, seen & ~occ & hit
            ratio = _clear_resolution(smp, train, cam, gt.labels, gt.depth)
            nz = np.zeros(gt.labels.shape)
            nz[gt.labels > 0] = smp.mesh.face_normals[gt.labels[gt.labels > 0] - 1, 2]
            ground = np.abs(nz) > np.sqrt(0.5)
            clear = b3 & seen
            regions = {"clear": clear, "none": b3 & ~seen, "hires": clear & (ratio >= 0.5),
                       "lores": clear & (ratio < 0.5), "b3wall": clear & ~ground,
                       "restwall": rest & ~ground, "b3ground": clear & ground,
                       "restground": rest & ground}
            self.views.append((cam, gt.rgb.astype(np.float32) / 255.0, regions))

    def count(self, key: str) -> int:
        return sum(int(v[2][key].sum()) for v in self.views)

    def score(self, gl, model) -> dict:
        """Pixel-weighted mean PSNR (after gain, per view) over every region."""
        vals: dict[str, list] = {k: [] for k, _ in SPLIT_COLUMNS}
        for cam, ref, regions in self.views:
            pred = render_model(gl, model, cam, outputs=("rgb",)).rgb.astype(np.float32)
            for key, m in regions.items():
                if m.sum() >= MIN_SPLIT_PIXELS:  # a gain per channel fits a few exactly
                    vals[key].append((psnr_after_gain(pred / 255.0, ref, m), int(m.sum())))
        return {k: float(np.average([a for a, _ in v], weights=[b for _, b in v]))
                if v else float("nan") for k, v in vals.items()}


def bench_sample(root: Path, small: bool, occluders: str = "default",
                 modes: list[str] | None = None, oracle: bool = False,
                 oracle_grow: int = 1) -> None:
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
    runs = [(name, MODES[name], scene) for name in (modes or list(MODES))]
    split = None
    if oracle:
        folder = write_oracle_masks(smp, train, root / "oracle_masks", oracle_grow)
        gt_scene = load_scene(root / "mesh.ply", root / "sparse", root / "images",
                              masks=folder)
        runs += [(name + "/gt", MODES[name], gt_scene)
                 for name in (modes or list(MODES)) if name != "naive"]
        split = Best3Split(gl, smp, train)
    rows = {}
    for name, run, sc in runs:
        t0, c0 = time.perf_counter(), time.process_time()
        res = run(sc, gl)
        dt, cpu = time.perf_counter() - t0, time.process_time() - c0
        occ = res.report.get("timings_s", {}).get("occluders_s", 0.0)
        rows[name] = summarize(evaluate_model(gl, smp, res.model, train)) | {
            "seconds": dt, "cpu": cpu, "occluders_s": occ}
        if split is not None:
            rows[name] |= {f"b3_{k}": v for k, v in split.score(gl, res.model).items()}
        print(f"  {name}: {dt:.1f} s", flush=True)
    r0 = next(iter(rows.values()))
    print(f"seen pixels hidden by the tree in one of their 3 best photos: "
          f"{100 * r0['best3_fraction']:.2f} %, in at least one photo: "
          f"{100 * r0['occluder_fraction']:.2f} %")
    if split is not None:
        nb3 = split.count("clear") + split.count("none")
        print(f"best3 points of the held-out views that no training photo sees clear: "
              f"{100 * split.count('none') / max(nb3, 1):.2f} % ({split.count('none')} of "
              f"{nb3} pixels; outside every region below but 'b3 none'); best3 points seen "
              f"clear only at under half their best photo's resolution: "
              f"{100 * split.count('lores') / max(split.count('clear'), 1):.1f} %; "
              f"/gt rows: oracle masks (ground-truth occluders grown by {oracle_grow} px)")
    print(f"\n{'mode':13} {'PSNR dB':>8} {'vs naive':>9} {'SSIM':>6} {'coverage':>9} "
          f"{'best3':>7} {'occluder':>9} {'rest':>7} {'best3-rest':>10} "
          + ("".join(f"{t:>8} " for _, t in SPLIT_COLUMNS) if split is not None else "")
          + f"{'time s':>7} {'cpu s':>6} {'detect s':>8}")
    base = rows["naive"]["psnr"] if "naive" in rows else float("nan")
    for name, r in rows.items():
        extra = ("".join(f"{r.get('b3_' + k, float('nan')):8.2f} " for k, _ in SPLIT_COLUMNS)
                 if split is not None else "")
        print(f"{name:13} {r['psnr']:8.2f} {r['psnr'] - base:+9.2f} {r['ssim']:6.3f} "
              f"{r['coverage']:9.4f} {r['psnr_best3']:7.2f} {r['psnr_occluder']:9.2f} "
              f"{r['psnr_rest']:7.2f} {r['psnr_best3'] - r['psnr_rest']:+10.2f} {extra}"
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
    print(f"{'held out':10} {'mode':12} {'PSNR dB':>8} {'SSIM':>6} {'clear':>6} "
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
            print(f"{held.name:10} {name:12} {psnr_after_gain(pred, photo, mask):8.2f} "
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
    ap.add_argument("--modes", default=None,
                    help=f"comma-separated sample modes (default all: {','.join(MODES)})")
    ap.add_argument("--oracle-masks", action="store_true",
                    help="also texture the sample with its ground-truth occluder masks as "
                    "user masks (rows NAME/gt) and split best3 by whether a photo sees it "
                    "clear")
    ap.add_argument("--oracle-grow", type=int, default=1,
                    help="pixels the ground-truth occluder masks are grown by")
    args = ap.parse_args()
    if not args.no_sample:
        root = args.sample or Path(tempfile.mkdtemp(prefix="gltex-bench-"))
        modes = None if args.modes is None else args.modes.split(",")
        if modes is not None and set(modes) - set(MODES):
            ap.error(f"unknown modes {sorted(set(modes) - set(MODES))}; known: {list(MODES)}")
        bench_sample(root, args.small, args.occluders, modes, args.oracle_masks,
                     args.oracle_grow)
    if args.sceaux:
        bench_sceaux([int(x) for x in args.holdout.split(",")], args.sceaux_mesh)


if __name__ == "__main__":
    main()
