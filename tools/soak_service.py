"""Soak `gltex serve`: a bounded burst of jobs, workers killed with SIGKILL in the middle.

Submits --jobs jobs (texture, visibility and thumbnail jobs mixed) to a real server with
--workers workers, kills a worker that is running a job with SIGKILL --kills times while
they run (the supervisor restarts it; the job's lease runs out and it is retried), then
also kills the whole server with SIGKILL once and starts it again on the same data
folder. Checks at the end: every job ended completed, or failed with a reason; no job is
lost; every completed texture job's model.glb loads with trimesh with the mesh's triangle
count and its model.json parses; no result folder exists for a job that did not complete;
no staging folder is left. Exit status 0 when every check holds.

    python tools/soak_service.py [--jobs 12] [--kills 3] [--workers 1]
"""

from __future__ import annotations

import argparse
import io
import json
import os
import random
import shutil
import signal
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gltex.service.launcher import FINAL, ServiceProcess, pid_alive, wait_job  # noqa: E402

FAST = {"max_texels": 400000, "thumbnail_size": 128}


def _kill_running_worker(client) -> int | None:
    """SIGKILL a worker that is running a job past its first stage; its pid, or None."""
    for w in client.get("/workers").json():
        if w["job_id"]:
            job = client.get(f"/jobs/{w['job_id']}").json()
            if job["state"] == "running" and job["stage"] not in (None, "starting"):
                try:
                    os.kill(w["pid"], signal.SIGKILL)
                except ProcessLookupError:
                    continue
                return w["pid"]
    return None


class _Current:
    """The server now running (the soak replaces it after killing it)."""

    svc: ServiceProcess | None = None


def soak(data: Path, n_jobs: int, n_kills: int, n_workers: int, seed: int) -> int:
    try:
        return _soak(data, n_jobs, n_kills, n_workers, seed)
    finally:
        if _Current.svc is not None:
            _Current.svc.stop()


def _soak(data: Path, n_jobs: int, n_kills: int, n_workers: int, seed: int) -> int:
    import trimesh

    rng = random.Random(seed)
    svc = _Current.svc = ServiceProcess(data, workers=n_workers,
                                        extra=["--lease-s", "4", "--max-attempts", "4"])
    svc.start()
    c = svc.client()
    scene = c.post("/scenes", json={"mesh": "sample/mesh.ply", "colmap": "sample/sparse",
                                    "images": "sample/images"}).json()
    n_faces = len(trimesh.load(data / "sample" / "mesh.ply", force="mesh",
                               process=False).faces)
    first = c.post("/jobs", json={"kind": "texture", "scene_id": scene["id"],
                                  "options": FAST}).json()
    jobs = [first["id"]]
    for i in range(n_jobs - 1):
        kind = rng.choice(["texture", "texture", "visibility"])
        opts = {**FAST, "colour_adjust": bool(i % 2), "max_texels": 400000 + 1000 * i} \
            if kind == "texture" else {}
        jobs.append(c.post("/jobs", json={"kind": kind, "scene_id": scene["id"],
                                          "options": opts}).json()["id"])
    t0 = time.perf_counter()
    kills, server_killed = [], False
    thumbs = []
    while True:
        states = {j: c.get(f"/jobs/{j}").json() for j in jobs}
        if len(kills) < n_kills and rng.random() < 0.5:
            pid = _kill_running_worker(c)
            if pid is not None:
                kills.append(pid)
                print(f"{time.perf_counter() - t0:6.1f} s: SIGKILL worker {pid}", flush=True)
        if states[first["id"]]["state"] == "completed" and not thumbs:
            thumbs = [c.post("/jobs", json={"kind": "thumbnail", "options": {
                "job_id": first["id"], "size": s}}).json()["id"] for s in (64, 200)]
            jobs += thumbs
        done = sum(s["state"] in FINAL for s in states.values())
        if not server_killed and done >= len(jobs) // 2:
            c.close()
            os.kill(svc.proc.pid, signal.SIGKILL)  # the whole server, not only a worker
            svc.proc.wait()
            svc.stop()
            server_killed = True
            print(f"{time.perf_counter() - t0:6.1f} s: SIGKILL server {svc.proc.pid}; "
                  "restarting", flush=True)
            time.sleep(1.0)
            svc = _Current.svc = ServiceProcess(data, workers=n_workers, extra=[
                "--lease-s", "4", "--max-attempts", "4"])
            svc.start()
            c = svc.client()
            continue
        if done == len(jobs) and thumbs:
            break
        if time.perf_counter() - t0 > 3600:
            print("soak: timed out")
            return 1
        time.sleep(0.5)
    wall = time.perf_counter() - t0
    final = {j: wait_job(c, j, 60) for j in jobs}
    problems = []
    for j, job in final.items():
        result_dir = data / "results" / j
        if job["state"] == "completed":
            if job["kind"] == "texture":
                glb = c.get(f"/jobs/{j}/files/model.glb").content
                mesh = trimesh.load(io.BytesIO(glb), file_type="glb", force="mesh")
                if len(mesh.faces) != n_faces:
                    problems.append(f"{j}: glb has {len(mesh.faces)} faces, not {n_faces}")
                json.loads(c.get(f"/jobs/{j}/files/model.json").content)
        elif job["state"] == "failed" and not job["error"]:
            problems.append(f"{j}: failed without a reason")
        elif job["state"] not in FINAL:
            problems.append(f"{j}: ended {job['state']}")
        if job["state"] != "completed" and result_dir.exists():
            problems.append(f"{j}: {job['state']} but has a result folder")
    svc.stop()
    c.close()
    for pid in kills:
        if pid_alive(pid):
            problems.append(f"killed worker {pid} still alive")
    left = list((data / "staging").iterdir())
    if left:
        problems.append(f"staging folders left: {[p.name for p in left]}")
    counts = {s: sum(j["state"] == s for j in final.values()) for s in FINAL}
    retried = sum(j["attempts"] > 1 for j in final.values())
    extra = sum(max(0, j["attempts"] - 1) for j in final.values())
    print(f"soak: {len(jobs)} jobs in {wall:.1f} s, {len(kills)} worker SIGKILLs + 1 server "
          f"SIGKILL, {retried} jobs retried ({extra} extra attempts); {counts}")
    for j in final.values():
        if j["state"] == "failed":
            print(f"  failed {j['id'][:8]} {j['kind']}: {j['error']}")
    for p in problems:
        print(f"PROBLEM: {p}")
    print("soak: OK" if not problems else f"soak: {len(problems)} problem(s)")
    return 0 if not problems else 1


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--jobs", type=int, default=12)
    p.add_argument("--kills", type=int, default=3)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--keep", type=Path, default=None)
    args = p.parse_args(argv)
    from gltex.sample import generate_sample

    work = args.keep or Path(tempfile.mkdtemp(prefix="gltex-soak-"))
    data = work / "data"
    generate_sample(data / "sample", small=True, n_photos=14)
    try:
        return soak(data, args.jobs, args.kills, args.workers, args.seed)
    finally:
        if args.keep is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
