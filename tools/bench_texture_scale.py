"""Scale benchmark of texturing: time and peak memory on many large photos.

Checks two requirements of the texturing stage on the machine it runs on:

* scale: 100 photos of 12 MP (4000 x 3000) on a 200k-triangle mesh complete with a peak
  resident memory under 4 GB (photos are streamed through bounded caches, not all held);
* sample: the default sample scene (24 photos of 1600 x 1200) textures in under 30 s end
  to end (load, texture, write every format).

The scale scene is synthetic (timing and memory do not depend on photo content): two
finely subdivided boxes on a subdivided ground plane at survey-like coordinates, cameras
with mild OpenCV distortion around it at 10-30 m, JPEG photos (quality 90) made from a few
noise/gradient images. Everything is cached under ``--root`` (default /tmp/gltex-scale)
and reused. Each texturing run is a fresh subprocess; its wall time and peak RSS
(``os.wait4`` rusage, which on llvmpipe includes "GPU" memory) are measured from outside,
and a sampler thread inside records the peak RSS of each stage.

    python tools/bench_texture_scale.py                                # full run
    python tools/bench_texture_scale.py --photos 10 --width 2000 --height 1500 --faces 50000
    python tools/bench_texture_scale.py --atlas --no-sample            # atlas mode too
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

DEFAULT_ROOT = Path("/tmp/gltex-scale")
OFFSET = np.array([651_000.0, 6_862_000.0, 35.0])  # survey-like coordinates (Lambert-93)
# (x0, x1, y0, y1, height) of the two boxes, metres relative to OFFSET
BOXES = [(-12.0, 12.0, -6.0, 6.0, 12.0), (16.0, 26.0, -4.0, 4.0, 7.0)]
GROUND = (-28.0, 42.0, -35.0, 35.0)
GROUND_SHARE = 0.2  # fraction of the triangles on the ground plane
N_BASES = 6  # distinct base images the photos are variants of
MEM_LIMIT_GB = 4.0
SAMPLE_LIMIT_S = 30.0
GB = 1024 ** 3


# --- synthetic scene ------------------------------------------------------------------

def _rects() -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(origin, U, V) of every planar rectangle; U x V points outwards."""
    rects = []
    for x0, x1, y0, y1, h in BOXES:
        X, Y, Z = np.eye(3)
        rects += [
            (np.array([x0, y0, 0.0]), (x1 - x0) * X, h * Z),   # south, normal -y
            (np.array([x1, y0, 0.0]), (y1 - y0) * Y, h * Z),   # east, +x
            (np.array([x1, y1, 0.0]), -(x1 - x0) * X, h * Z),  # north, +y
            (np.array([x0, y1, 0.0]), -(y1 - y0) * Y, h * Z),  # west, -x
            (np.array([x0, y0, h]), (x1 - x0) * X, (y1 - y0) * Y),  # roof, +z
        ]
    gx0, gx1, gy0, gy1 = GROUND
    rects.append((np.array([gx0, gy0, 0.0]), np.array([gx1 - gx0, 0.0, 0.0]),
                  np.array([0.0, gy1 - gy0, 0.0])))
    return rects


def _grid(o, U, V, cells: int) -> tuple[np.ndarray, np.ndarray]:
    lu, lv = np.linalg.norm(U), np.linalg.norm(V)
    nu = max(1, int(round(np.sqrt(cells * lu / lv))))
    nv = max(1, int(round(cells / nu)))
    s, t = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1))
    verts = o + s.reshape(-1, 1) * U + t.reshape(-1, 1) * V
    idx = np.arange((nu + 1) * (nv + 1)).reshape(nv + 1, nu + 1)
    a, b = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel()
    c, d = idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return verts, faces


def build_mesh(n_faces: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (n, 3) float64 world, faces (m, 3), m close to ``n_faces``."""
    rects = _rects()
    areas = np.array([np.linalg.norm(np.cross(U, V)) for _, U, V in rects])
    weights = areas / areas[:-1].sum() * (1 - GROUND_SHARE)
    weights[-1] = GROUND_SHARE
    vs, fs, base = [], [], 0
    for (o, U, V), w in zip(rects, weights):
        v, f = _grid(o, U, V, max(1, int(n_faces * w / 2)))
        vs.append(v)
        fs.append(f + base)
        base += len(v)
    return np.concatenate(vs) + OFFSET, np.concatenate(fs)


def build_cameras(n: int, width: int, height: int, seed: int = 0):
    from gltex.camera import Camera, Intrinsics, Pose

    rng = np.random.default_rng(seed)
    f = 0.85 * width
    intr = Intrinsics(width, height, f, f * 1.0005, width / 2 - 0.5 + 0.0008 * width,
                      height / 2 - 0.5 - 0.0006 * height,
                      dist=[-0.08, 0.02, 1e-4, -1.5e-4, 0.0])
    lo = np.array([min(b[0] for b in BOXES), min(b[2] for b in BOXES)])
    hi = np.array([max(b[1] for b in BOXES), max(b[3] for b in BOXES)])
    centre, half = (lo + hi) / 2, (hi - lo) / 2
    cams = []
    for i in range(n):
        theta = 2 * np.pi * (i + rng.uniform(-0.3, 0.3)) / n
        d = rng.uniform(10.0, 30.0)
        direction = np.array([np.cos(theta), np.sin(theta)])
        with np.errstate(divide="ignore"):
            t = np.min((half + d) / np.abs(direction))
        xy = centre + direction * t
        z = rng.uniform(1.5, 20.0)
        target = np.array([*(centre + rng.uniform(-6, 6, 2) * [1.0, 0.4]), rng.uniform(2, 8)])
        pose = Pose.look_at(np.array([*xy, z]) + OFFSET, target + OFFSET)
        cams.append(Camera(intr, pose, f"IMG_{i:04d}.jpg"))
    return cams


def _base_image(k: int, width: int, height: int) -> np.ndarray:
    """A smooth colour field + gradient + fine noise (a JPEG size like a real photo's)."""
    from PIL import Image

    rng = np.random.default_rng([7, k])
    img = np.zeros((height, width, 3), np.float32)
    for cells, amp in ((6, 90.0), (40, 40.0), (300, 25.0)):
        small = rng.uniform(-amp, amp, (max(2, cells * height // width), cells, 3))
        small = Image.fromarray(np.clip(small + 128, 0, 255).astype(np.uint8))
        img += np.asarray(small.resize((width, height), Image.BICUBIC), np.float32) - 128
    img += np.linspace(60, 180, height, dtype=np.float32)[:, None, None]
    img += rng.normal(0, 6, (height, width, 1)).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)


def write_photos(folder: Path, names: list[str], width: int, height: int) -> int:
    """Write the missing photos (atomically); returns how many were written."""
    from PIL import Image

    folder.mkdir(parents=True, exist_ok=True)
    todo = [(i, n) for i, n in enumerate(names) if not (folder / n).is_file()]
    if not todo:
        return 0
    bases = {}

    def one(item):
        i, name = item
        img = np.roll(bases[i % N_BASES], (i * 37) % width, axis=1)
        img = np.clip(img.astype(np.int16) + (i % 11 - 5) * 3, 0, 255).astype(np.uint8)
        tmp = folder / f".{name}.tmp"
        Image.fromarray(img).save(tmp, format="JPEG", quality=90)
        os.replace(tmp, folder / name)

    t0 = time.perf_counter()
    for k in sorted({i % N_BASES for i, _ in todo}):  # all bases first, then the threads
        bases[k] = _base_image(k, width, height)
    with ThreadPoolExecutor(2) as pool:
        for j, _ in enumerate(pool.map(one, todo)):
            if (j + 1) % 10 == 0 or j + 1 == len(todo):
                print(f"  photos {j + 1}/{len(todo)} ({time.perf_counter() - t0:.0f} s)",
                      flush=True)
    return len(todo)


def prepare_scale_scene(root: Path, n_photos: int, width: int, height: int,
                        n_faces: int) -> dict:
    """Mesh, COLMAP model and photos under ``root`` (cached); returns their paths."""
    from gltex.io.colmap import ColmapModel, write_model
    from gltex.sample.files import write_ply

    mesh_path = root / f"mesh_f{n_faces}.ply"
    sparse = root / f"sparse_{n_photos}_{width}x{height}"
    images = root / f"photos_{width}x{height}"
    t0 = time.perf_counter()
    if not mesh_path.is_file():
        v, f = build_mesh(n_faces)
        write_ply(mesh_path, v, f, ["gltex scale benchmark mesh, world frame, Z up, metres"])
    cams = build_cameras(n_photos, width, height)
    if not (sparse / "images.txt").is_file():
        write_model(ColmapModel.from_cameras(cams), sparse, ext=".txt")
    written = write_photos(images, [c.name for c in cams], width, height)
    dt = time.perf_counter() - t0
    if written:
        print(f"scale scene: wrote {written} photos in {dt:.0f} s", flush=True)
    size = sum((images / c.name).stat().st_size for c in cams)
    return {"mesh": str(mesh_path), "colmap": str(sparse), "images": str(images),
            "jpeg_mb": size / n_photos / 1e6}


def prepare_sample(root: Path) -> Path:
    folder = root / "sample24"
    if not (folder / "scene.json").is_file():
        print(f"generating the default sample into {folder} ...", flush=True)
        t0 = time.perf_counter()
        code = ("import sys; sys.path.insert(0, %r); from gltex.sample import generate_sample;"
                " generate_sample(%r)" % (str(REPO), str(folder)))
        subprocess.run([sys.executable, "-c", code], check=True)
        print(f"  generated in {time.perf_counter() - t0:.0f} s", flush=True)
    return folder


# --- the measured child process -------------------------------------------------------

def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


class StageMemory:
    """Samples this process's RSS every 100 ms; keeps the peak per current stage."""

    def __init__(self):
        self.stage = "startup"
        self.peaks: dict[str, int] = {}
        self.started: dict[str, float] = {}
        self._stop = threading.Event()
        self._t0 = time.perf_counter()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self.set("startup")
        self._thread.start()

    def set(self, stage: str) -> None:
        self.sample()
        self.stage = stage
        self.started.setdefault(stage, time.perf_counter() - self._t0)
        self.sample()

    def sample(self) -> None:
        rss = _rss_bytes()
        if rss > self.peaks.get(self.stage, 0):
            self.peaks[self.stage] = rss

    def _run(self):
        while not self._stop.wait(0.1):
            self.sample()

    def stop(self) -> dict[str, int]:
        self._stop.set()
        self._thread.join()
        self.sample()
        return self.peaks


def child_main(args) -> int:
    mem = StageMemory()
    t_start = time.perf_counter()
    from gltex.gl import get_context
    import gltex.texturing.pipeline  # noqa: F401  (imports counted in t_import)

    gl = get_context()
    t_import = time.perf_counter() - t_start
    last = {"stage": None, "pct": -1, "t0": time.perf_counter()}
    # progress comes at the end of each page: the label after visibility covers colour,
    # layout and the first page; "resample pages" covers the later pages
    after = {"visibility": "colour+layout+page1", "resample pages": "holes",
             "export": "done"}
    rename = {"resample pages": "resample page2+"}

    def progress(stage, done, total):
        if stage != last["stage"]:
            last.update(stage=stage, pct=-1)
            mem.set(rename.get(stage, stage))
        pct = int(100 * done / max(total, 1)) // 20 * 20
        if pct != last["pct"]:
            last["pct"] = pct
            print(f"    [{time.perf_counter() - last['t0']:7.1f} s] {stage} {done}/{total} "
                  f"rss {_rss_bytes() / GB:.2f} GB", flush=True)
        if done >= total and stage in after:
            mem.set(after[stage])

    def on_term(signum, frame):
        raise TimeoutError("stopped by the benchmark's timeout")

    signal.signal(signal.SIGTERM, on_term)
    try:
        return _child_run(args, mem, t_start, t_import, gl, progress)
    except BaseException as err:  # keep what was measured up to the failure
        peaks = mem.stop()
        Path(args.result).write_text(json.dumps({
            "error": f"{type(err).__name__}: {err}", "failed_in": mem.stage,
            "stage_peak_rss": peaks, "stage_started_s": mem.started}, indent=1))
        if isinstance(err, TimeoutError):
            return 3
        raise


def _child_run(args, mem, t_start, t_import, gl, progress) -> int:
    from gltex.scene import load_scene
    from gltex.texturing.output import ALL_FORMATS, write_outputs
    from gltex.texturing.pipeline import TextureOptions
    from gltex.texturing.resident import texture_scene

    mem.set("load")
    t0 = time.perf_counter()
    scene = load_scene(args.mesh, args.colmap, args.images)
    t_load = time.perf_counter() - t0
    mem.set("facades")
    t0 = time.perf_counter()
    res = texture_scene(scene, TextureOptions(mode=args.mode), gl=gl, progress=progress)
    t_texture = time.perf_counter() - t0
    mem.set("export")
    formats = ALL_FORMATS if args.formats == "all" else args.formats.split(",")
    t0 = time.perf_counter()
    paths = write_outputs(res, args.out, formats, gl=gl, progress=progress)
    t_export = time.perf_counter() - t0
    peaks = mem.stop()
    sidecar = json.loads(Path(paths["sidecar"]).read_text())
    r = res.report
    out = {
        "renderer": gl.renderer, "mode": args.mode, "n_faces": r["n_faces"],
        "n_photos": r["n_photos"], "size": list(scene.cameras[0].intrinsics.size),
        "n_facades": r["n_facades"], "n_pages": len(res.model.textures),
        "texels": int(sum(t.shape[0] * t.shape[1] for t in res.model.textures)),
        "coverage_seen": r["coverage_seen"], "faces_untextured": r["faces_untextured"],
        "import_gl_s": t_import, "load_s": t_load, "texture_s": t_texture,
        "export_s": t_export, "inproc_s": time.perf_counter() - t_start,
        "timings_s": sidecar["timings_s"], "photo_cache": r["photo_cache"],
        "gpu_photo_layers": r["gpu_photo_layers"],
        "photo_budget_bytes": r["options"]["photo_budget_bytes"],
        "stage_peak_rss": peaks, "formats": sorted(sidecar.get("files", {})),
    }
    Path(args.result).write_text(json.dumps(out, indent=1))
    return 0


def snapshot_code(root: Path) -> Path:
    """Copy gltex/, shaders/ and this tool to ``root/snapshot`` so that edits made to the
    checkout while a long run goes on (Python is imported at start, shaders are read when
    first compiled) cannot mix two versions. Returns the copied tool's path."""
    import shutil

    snap = root / "snapshot"
    shutil.rmtree(snap, ignore_errors=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in ("gltex", "shaders"):
        shutil.copytree(REPO / name, snap / name, ignore=ignore)
    (snap / "tools").mkdir()
    tool = snap / "tools" / Path(__file__).name
    shutil.copy2(Path(__file__).resolve(), tool)
    return tool


def run_child(label: str, root: Path, mesh: str, colmap: str, images: str, mode: str,
              formats: str, timeout: float, tool: Path | None = None) -> dict:
    out = root / "out" / label
    result = root / "out" / f"{label}.json"
    result.unlink(missing_ok=True)
    tool = tool or Path(__file__).resolve()
    cmd = [sys.executable, str(tool), "--child", "--mesh", mesh,
           "--colmap", colmap, "--images", images, "--mode", mode, "--formats", formats,
           "--out", str(out), "--result", str(result)]
    print(f"\n== {label}: {mode} mode, formats {formats}", flush=True)
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, start_new_session=True)
    status, usage = 0, None
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() - t0 > timeout:
            # SIGTERM first: the child writes what it measured so far, then exits
            os.killpg(proc.pid, signal.SIGTERM)
            for _ in range(150):
                pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
                if pid:
                    break
                time.sleep(0.2)
            else:
                os.killpg(proc.pid, signal.SIGKILL)
                pid, status, usage = os.wait4(proc.pid, 0)
            print(f"  stopped after {timeout:.0f} s (timeout)", flush=True)
            break
        time.sleep(0.2)
    proc.returncode = os.waitstatus_to_exitcode(status)  # already reaped
    wall = time.perf_counter() - t0
    row = {"label": label, "wall_s": wall, "peak_rss": usage.ru_maxrss * 1024,
           "rc": proc.returncode, "cpu_s": usage.ru_utime + usage.ru_stime}
    if result.is_file():
        row.update(json.loads(result.read_text()))
    row["loadavg"] = os.getloadavg()[1]  # 5-minute: other work on the machine skews wall time
    print(f"  exit {row['rc']}, wall {wall:.1f} s, peak RSS {row['peak_rss'] / GB:.2f} GB, "
          f"CPU {row['cpu_s']:.0f} s, load average {row['loadavg']:.1f}", flush=True)
    return row


# --- report ---------------------------------------------------------------------------

STAGES = ["facades_s", "visibility_s", "colour_s", "layout_s", "resample_s", "holes_s",
          "export_s"]


def print_table(rows: list[dict]) -> None:
    rows = [r for r in rows if "timings_s" in r] + [r for r in rows if "timings_s" not in r]
    print("\nstage timings (s) and memory; wall = subprocess start to exit "
          "(imports, GL context, load, texture, export)")
    head = (f"{'case':14} {'photos':>10} {'faces':>7} {'wall':>7} {'load':>5} "
            + " ".join(f"{s[:-2][:6]:>6}" for s in STAGES) + f" {'peakGB':>6}  check")
    print(head)
    print("-" * len(head))
    for r in rows:
        if "timings_s" not in r:
            print(f"{r['label']:14} FAILED (exit {r['rc']}) after {r['wall_s']:.0f} s, "
                  f"peak RSS {r['peak_rss'] / GB:.2f} GB, in stage {r.get('failed_in')}: "
                  f"{r.get('error', '?')[:200]}")
            if "stage_peak_rss" in r:
                print("    peak RSS by stage: " + ", ".join(
                    f"{k} {v / GB:.2f}" for k, v in r["stage_peak_rss"].items()))
                print("    stage started at (s after process start): " + ", ".join(
                    f"{k} {v:.0f}" for k, v in r["stage_started_s"].items()))
            continue
        t = r["timings_s"]
        w, h = r["size"]
        photos = f"{r['n_photos']}x{w * h / 1e6:.1f}MP"
        check = r.get("check", "")
        print(f"{r['label']:14} {photos:>10} {r['n_faces']:>7} {r['wall_s']:7.1f} "
              f"{r['load_s']:5.1f} " + " ".join(f"{t.get(s, float('nan')):6.1f}" for s in STAGES)
              + f" {r['peak_rss'] / GB:6.2f}  {check}")
    print("\nper case: photo cache, GPU photo layers, output, peak RSS per stage (GB)")
    for r in rows:
        if "timings_s" not in r:
            continue
        pc, gl = r["photo_cache"], r["gpu_photo_layers"]
        peaks = ", ".join(f"{k} {v / GB:.2f}" for k, v in r["stage_peak_rss"].items())
        print(f"  {r['label']}: cache {pc['hits']} hits / {pc['misses']} misses (decodes); "
              f"layers capacity {gl['capacity']}, uploads {gl['uploads']} "
              f"({gl.get('depths_reused', 0)} of them from kept depths); budget "
              f"{r['photo_budget_bytes'] / 1e9:.1f} GB each; {r['n_facades']} facades, "
              f"{r['n_pages']} pages {r['texels'] / 1e6:.1f} Mtexels, coverage "
              f"{r['coverage_seen']:.1%}, {r['faces_untextured']} faces untextured; "
              f"CPU {r['cpu_s']:.0f} s (load avg {r['loadavg']:.1f} on {os.cpu_count()} CPUs); formats {','.join(r['formats'])}")
        print(f"    peak RSS by stage: {peaks}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", type=Path, default=DEFAULT_ROOT, help="cache/work folder")
    ap.add_argument("--photos", type=int, default=100)
    ap.add_argument("--width", type=int, default=4000)
    ap.add_argument("--height", type=int, default=3000)
    ap.add_argument("--faces", type=int, default=200_000, help="target triangle count")
    ap.add_argument("--atlas", action="store_true", help="also run atlas mode")
    ap.add_argument("--no-scale", action="store_true", help="skip the scale section")
    ap.add_argument("--no-sample", action="store_true", help="skip the sample section")
    ap.add_argument("--timeout", type=float, default=3600, help="per run, seconds")
    ap.add_argument("--json", type=Path, default=None, help="also write the rows here")
    ap.add_argument("--snapshot", action="store_true",
                    help="run the measured processes on a copy of gltex/ and shaders/ taken "
                         "at start (for checkouts that are being edited)")
    # internal: the measured subprocess
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    for name in ("--mesh", "--colmap", "--images", "--out", "--result"):
        ap.add_argument(name, help=argparse.SUPPRESS)
    ap.add_argument("--mode", default="facade", help=argparse.SUPPRESS)
    ap.add_argument("--formats", default="glb", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        return child_main(args)

    root = args.root
    root.mkdir(parents=True, exist_ok=True)
    from gltex.gl import get_context

    gl = get_context()
    print(f"renderer: {gl.describe()}; {os.cpu_count()} CPUs; "
          f"{os.sysconf('SC_PHYS_PAGES') * os.sysconf('SC_PAGE_SIZE') / GB:.0f} GB RAM")
    tool = snapshot_code(root) if args.snapshot else None
    if tool:
        print(f"measuring a snapshot of the code: {tool.parent.parent}")
    rows = []
    if not args.no_scale:
        sc = prepare_scale_scene(root, args.photos, args.width, args.height, args.faces)
        print(f"scale scene: {sc['mesh']}, {args.photos} photos {args.width}x{args.height} "
              f"(JPEG {sc['jpeg_mb']:.1f} MB each) in {sc['images']}")
        tag = f"{args.photos}x{args.width * args.height / 1e6:.1f}MP"
        for mode in ["facade"] + (["atlas"] if args.atlas else []):
            row = run_child(f"scale-{mode}", root, sc["mesh"], sc["colmap"], sc["images"],
                            mode, "glb", args.timeout, tool)
            if "timings_s" in row:
                ok = row["peak_rss"] < MEM_LIMIT_GB * GB
                row["check"] = (f"{'PASS' if ok else 'FAIL'} peak < {MEM_LIMIT_GB:.0f} GB"
                                f" ({tag})")
            rows.append(row)
    if not args.no_sample:
        folder = prepare_sample(root)
        row = run_child("sample24", root, str(folder / "mesh.ply"), str(folder / "sparse"),
                        str(folder / "images"), "facade", "all", args.timeout, tool)
        if "timings_s" in row:
            ok = row["wall_s"] < SAMPLE_LIMIT_S
            row["check"] = f"{'PASS' if ok else 'FAIL'} wall < {SAMPLE_LIMIT_S:.0f} s"
        rows.append(row)
    print(f"\nrenderer: {gl.renderer}")
    print_table(rows)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0 if all("timings_s" in r for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
