"""Fuzz the `gltex serve` HTTP API with schemathesis: no request may get a 5xx.

Starts the real server (no workers, so fuzzed jobs stay queued) on a copy of the sample
scene, creates a scene and a queued job whose ids are given to schemathesis for the path
parameters, then runs `schemathesis run` on /openapi.json with the not_a_server_error
check (plus the coverage phase's invalid inputs).

    python tools/fuzz_service.py [--max-examples 50] [--sample DIR] [--keep DIR]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gltex.service.launcher import ServiceProcess  # noqa: E402


def fuzz(sample: Path, work: Path, max_examples: int, seed: int | None = None) -> int:
    data = work / "data"
    shutil.copytree(sample, data / "sample", dirs_exist_ok=True)
    with ServiceProcess(data, token="fuzz-token", workers=0,
                        extra=["--max-upload-mb", "2", "--thumbnail-wait-s", "0"]) as svc:
        with svc.client() as c:
            scene = c.post("/scenes", json={"mesh": "sample/mesh.ply",
                                            "colmap": "sample/sparse",
                                            "images": "sample/images"}).json()
            job = c.post("/jobs", json={"kind": "texture", "scene_id": scene["id"]}).json()
        config = work / "schemathesis.toml"
        config.write_text(f'[parameters]\nscene_id = "{scene["id"]}"\njob_id = "{job["id"]}"\n')
        argv = [sys.executable, "-m", "schemathesis.cli", "--config-file", str(config),
                "run", svc.url + "/openapi.json",
                "-H", f"Authorization: Bearer {svc.token}", "--checks", "not_a_server_error",
                "--max-examples", str(max_examples), "--workers", "1",
                "--phases", "examples,coverage,fuzzing", "--request-timeout", "30"]
        if seed is not None:
            argv += ["--seed", str(seed)]
        t0 = time.perf_counter()
        run = subprocess.run(argv, capture_output=True, text=True)
        print(run.stdout[-8000:])
        print(run.stderr[-2000:], file=sys.stderr)
        print(f"schemathesis exit status {run.returncode} in {time.perf_counter() - t0:.1f} s; "
              f"server log {svc.log_path}")
        return run.returncode


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--max-examples", type=int, default=50)
    p.add_argument("--sample", type=Path, default=None,
                   help="an existing sample scene (default: generate the small one)")
    p.add_argument("--keep", type=Path, default=None, help="work folder to keep")
    p.add_argument("--seed", type=int, default=None)
    args = p.parse_args(argv)
    work = args.keep or Path(tempfile.mkdtemp(prefix="gltex-fuzz-"))
    work.mkdir(parents=True, exist_ok=True)
    sample = args.sample
    if sample is None:
        from gltex.sample import generate_sample

        sample = work / "sample"
        generate_sample(sample, small=True, n_photos=14)
    try:
        return fuzz(sample, work, args.max_examples, args.seed)
    finally:
        if args.keep is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
