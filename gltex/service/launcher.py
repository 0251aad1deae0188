"""Start ``gltex serve`` as a subprocess on a free loopback port and talk to it.

Used by the tests and by tools/bench_service.py and tools/soak_service.py: the real
server, with its real worker processes, exactly as a user starts it.
"""

from __future__ import annotations

import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from gltex.service.worker import pid_alive  # noqa: F401  (re-exported for tools)

FINAL = ("completed", "failed", "cancelled")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ServiceProcess:
    """``gltex serve --data DATA --port <free> --token TOKEN --workers N [extra]`` with
    its output in DATA/../serve-<port>.log; ``client()`` is an httpx client with the token."""

    def __init__(self, data_dir: str | Path, *, token: str = "test-token", workers: int = 1,
                 extra: list[str] | None = None, log_dir: str | Path | None = None):
        self.data_dir = Path(data_dir)
        self.token = token
        self.workers = workers
        self.extra = list(extra or [])
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.log_path = Path(log_dir or self.data_dir.parent) / f"serve-{self.port}.log"
        self.proc: subprocess.Popen | None = None

    def start(self, timeout_s: float = 60.0) -> "ServiceProcess":
        import httpx

        argv = [sys.executable, "-m", "gltex", "serve", "--data", str(self.data_dir),
                "--port", str(self.port), "--token", self.token, "--workers",
                str(self.workers), *self.extra]
        self._log = open(self.log_path, "ab")
        self.proc = subprocess.Popen(argv, stdout=self._log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"gltex serve exited with {self.proc.returncode}: "
                                   f"{self.log_path.read_text()[-2000:]}")
            try:
                r = httpx.get(self.url + "/health", timeout=2)
                if r.status_code == 200 and r.json()["workers"] >= self.workers:
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        self.stop()
        raise RuntimeError(f"gltex serve did not come up in {timeout_s} s: "
                           f"{self.log_path.read_text()[-2000:]}")

    def client(self, **kw):
        import httpx

        return httpx.Client(base_url=self.url, timeout=kw.pop("timeout", 120),
                            headers={"Authorization": f"Bearer {self.token}"}, **kw)

    def stop(self, timeout_s: float = 30.0) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        if getattr(self, "_log", None) is not None:
            self._log.close()
            self._log = None

    def __enter__(self) -> "ServiceProcess":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


def wait_job(client, job_id: str, timeout_s: float = 300.0, poll_s: float = 0.3,
             until=FINAL) -> dict:
    """Poll GET /jobs/{id} until its state is in ``until``; TimeoutError otherwise."""
    deadline = time.monotonic() + timeout_s
    while True:
        r = client.get(f"/jobs/{job_id}")
        r.raise_for_status()
        job = r.json()
        if job["state"] in until:
            return job
        if time.monotonic() > deadline:
            raise TimeoutError(f"job {job_id} still {job['state']} after {timeout_s} s")
        time.sleep(poll_s)
    return True
