"""Start the worker processes of ``gltex serve`` and restart any that dies."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time


class Supervisor:
    """Runs ``n`` workers (``python -m gltex.service.worker``), worker i on EGL device
    ``devices[i % len(devices)]`` when devices are given; a worker that exits is started
    again, after a delay that doubles (up to 30 s) while workers keep dying within 10 s."""

    def __init__(self, worker_args: list[str], n: int, devices: list[int] | None = None,
                 check_s: float = 0.5):
        self.worker_args = list(worker_args)
        self.n = n
        self.devices = devices or []
        self.check_s = check_s
        self.procs: dict[int, subprocess.Popen] = {}
        self.started: dict[int, float] = {}
        self.delay: dict[int, float] = {}
        self.restarts = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._watch, daemon=True, name="supervisor")

    def _spawn(self, slot: int) -> None:
        argv = [sys.executable, "-m", "gltex.service.worker", *self.worker_args,
                "--slot", str(slot), "--parent-pid", str(os.getpid())]
        if self.devices:
            argv += ["--egl-device", str(self.devices[slot % len(self.devices)])]
        self.procs[slot] = subprocess.Popen(argv)
        self.started[slot] = time.monotonic()

    def start(self) -> None:
        for slot in range(self.n):
            self._spawn(slot)
        self._thread.start()

    def _watch(self) -> None:
        due: dict[int, float] = {}
        while not self._stop.wait(self.check_s):
            for slot, proc in list(self.procs.items()):
                code = proc.poll()
                if code is None:
                    continue
                now = time.monotonic()
                if slot not in due:
                    quick = now - self.started[slot] < 10.0
                    self.delay[slot] = min(30.0, 2 * self.delay.get(slot, 0.5)) if quick else 0.5
                    due[slot] = now + self.delay[slot]
                    print(f"gltex serve: worker {slot} (pid {proc.pid}) exited with status "
                          f"{code}; restarting in {self.delay[slot]:.1f} s",
                          file=sys.stderr, flush=True)
                if now >= due[slot] and not self._stop.is_set():
                    del due[slot]
                    self.restarts += 1
                    self._spawn(slot)

    def stop(self, timeout_s: float = 10.0) -> None:
        """SIGTERM every worker (a running job goes back to the queue), then SIGKILL."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join()
        for proc in self.procs.values():
            if proc.poll() is None:
                proc.terminate()
        deadline = time.monotonic() + timeout_s
        for proc in self.procs.values():
            try:
                proc.wait(max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
