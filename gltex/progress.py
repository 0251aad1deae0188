"""Progress reporting for long work: a callback ``progress(stage, done, total)``.

Stages call the callback they are given; the CLI passes a terminal bar, the service a
function that writes the job's progress; library users pass nothing (no output).
"""

from __future__ import annotations

import sys
import time
from typing import Callable, Protocol


class Progress(Protocol):
    def __call__(self, stage: str, done: int, total: int) -> None: ...


def silent(stage: str, done: int, total: int) -> None:
    """The default progress callback: reports nothing."""


class TerminalProgress:
    """A one-line progress bar on stderr, redrawn at most every 0.1 s per stage."""

    def __init__(self, stream=None, width: int = 30):
        self.stream = stream or sys.stderr
        self.width = width
        self._stage = None
        self._t0 = 0.0
        self._last = 0.0

    def __call__(self, stage: str, done: int, total: int) -> None:
        now = time.monotonic()
        if stage != self._stage:
            if self._stage is not None:
                self.stream.write("\n")
            self._stage, self._t0, self._last = stage, now, 0.0
        if done < total and now - self._last < 0.1:
            return
        self._last = now
        frac = done / total if total else 1.0
        filled = int(round(frac * self.width))
        bar = "#" * filled + "-" * (self.width - filled)
        self.stream.write(f"\r{stage:<22} [{bar}] {done}/{total} {now - self._t0:6.1f}s")
        if done >= total:
            self.stream.write("\n")
            self._stage = None
        self.stream.flush()


ProgressFn = Callable[[str, int, int], None]
