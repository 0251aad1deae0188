"""Benchmark `gltex serve`: full texture vs re-texture after changing one / five poses,
and the throughput of N queued jobs.

Starts the real server (uvicorn + worker processes) on a generated sample scene, submits
jobs over HTTP and times them from submission to completion (wall) and inside the worker
(started -> finished). Prints one line per measurement.

    python tools/bench_service.py [--photos 14] [--large] [--jobs 4] [--workers 1]
                                  [--singles K]

``--singles K`` moves K photos one at a time (each update changes one pose) and prints
each re-texture's time as a percentage of the full job and their median; the figure for
the sample scene is ``--large --photos 24 --singles 4``.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from gltex.service.launcher import ServiceProcess, wait_job  # noqa: E402


def _images_txt_poses(path: Path) -> dict:
    lines = [l for l in path.read_text().splitlines() if l and not l.startswith("#")]
    return {f[9]: {"qvec": [float(x) for x in f[1:5]], "tvec": [float(x) for x in f[5:8]]}
            for f in (h.split() for h in lines[0::2])}


def _timed(client, submit) -> tuple[dict, float]:
    t0 = time.perf_counter()
    job = submit()
    done = wait_job(client, job["id"], timeout_s=3600, poll_s=0.1)
    wall = time.perf_counter() - t0
    if done["state"] != "completed":
        raise SystemExit(f"job {done['id']} {done['state']}: {done['error']}")
    return done, wall


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--photos", type=int, default=14)
    p.add_argument("--large", action="store_true",
                   help="the default sample preset (1600 x 1200 photos) instead of small")
    p.add_argument("--jobs", type=int, default=4, help="queued jobs for the throughput run")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--keep", type=Path, default=None)
    p.add_argument("--singles", type=int, default=1,
                   help="photos moved one at a time, one re-texture each")
    args = p.parse_args(argv)

    from gltex.sample import generate_sample

    work = args.keep or Path(tempfile.mkdtemp(prefix="gltex-bench-service-"))
    data = work / "data"
    t0 = time.perf_counter()
    generate_sample(data / "sample", small=not args.large, n_photos=args.photos)
    print(f"sample: {args.photos} photos ({'default' if args.large else 'small'} preset) "
          f"in {time.perf_counter() - t0:.1f} s")
    perturbed = _images_txt_poses(data / "sample" / "sparse_perturbed" / "images.txt")
    names = sorted(perturbed)
    try:
        with ServiceProcess(data, workers=args.workers) as svc, svc.client() as c:
            worker = c.get("/workers").json()[0]
            print(f"server {svc.url}, {args.workers} worker(s), renderer {worker['renderer']}")
            scene = c.post("/scenes", json={"mesh": "sample/mesh.ply",
                                            "colmap": "sample/sparse",
                                            "images": "sample/images"}).json()
            sid = scene["id"]

            def texture(options=None):
                return lambda: c.post("/jobs", json={"kind": "texture", "scene_id": sid,
                                                     "options": options or {}}).json()

            def report(label, job, wall):
                inside = job["finished"] - job["started"]
                how = job["result"]["texturing"]
                t = job["result"].get("timings_s", {})
                export = t.get("export_s", 0.0)
                print(f"{label:<34} wall {wall:7.2f} s   worker {inside:7.2f} s   "
                      f"(export {export:5.2f} s)   "
                      f"({how['path']}{', resident' if how['resident'] else ''}"
                      + (f", changed {len(how.get('changed_photos', []))}" if
                         'changed_photos' in how else "") + ")")
                stages = ", ".join(f"{k[:-2]} {v:.2f}" for k, v in t.items() if k != "export_s")
                print(f"{'':<34} stages (s): {stages}")
                return inside

            job, wall = _timed(c, texture())
            full = report("full texture (cold)", job, wall)
            singles = max(1, min(args.singles, len(names) - 5))
            percent = []
            for k, chosen in ([(1, [n]) for n in names[:singles]]
                              + [(5, names[singles:singles + 5])]):
                changed = {n: perturbed[n] for n in chosen}

                def update(changed=changed):
                    return c.post(f"/scenes/{sid}/poses",
                                  json={"poses": changed, "retexture": {}}).json()["job"]

                job, wall = _timed(c, update)
                label = (f"re-texture, {chosen[0]} moved" if k == 1
                         else f"re-texture after {k} poses changed")
                inside = report(label, job, wall)
                if k == 1:
                    percent.append(100 * inside / full)
                print(f"{'':<34} {100 * inside / full:5.1f} % of the full job "
                      f"(speed-up {full / inside:5.2f}x)")
            print(f"one pose changed: re-texture {', '.join(f'{x:.1f}' for x in percent)} % "
                  f"of the full job, median {np.median(percent):.1f} %")
            job, wall = _timed(c, texture({"colour_adjust": True, "max_angle_deg": 88.0}))
            report("full texture, new options (cold)", job, wall)

            n = args.jobs
            t0 = time.perf_counter()
            ids = [c.post("/jobs", json={"kind": "texture", "scene_id": sid, "options": {
                "max_texels": 4e6 + 1e5 * i, "thumbnail_size": 256}}).json()["id"]
                for i in range(n)]
            done = [wait_job(c, i, timeout_s=3600, poll_s=0.2) for i in ids]
            wall = time.perf_counter() - t0
            ok = sum(d["state"] == "completed" for d in done)
            print(f"throughput: {n} queued texture jobs (distinct options, cold) on "
                  f"{args.workers} worker(s): {ok} completed in {wall:.1f} s = "
                  f"{60 * ok / wall:.2f} jobs/min, {wall / n:.2f} s/job")
            t0 = time.perf_counter()
            ids = [c.post("/jobs", json={"kind": "visibility", "scene_id": sid}).json()["id"]
                   for _ in range(n)]
            done = [wait_job(c, i, timeout_s=3600, poll_s=0.1) for i in ids]
            wall = time.perf_counter() - t0
            print(f"throughput: {n} queued visibility jobs: {wall:.1f} s = "
                  f"{60 * n / wall:.1f} jobs/min")
    finally:
        if args.keep is None:
            shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
