"""The process's thread pool for texel work that releases the GIL (cv2 calls, large
numpy operations): hole filling runs its image steps side by side on it. Tasks must not
submit tasks of their own (the pool is small: that could wait forever)."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

_POOL: ThreadPoolExecutor | None = None


def thread_pool() -> ThreadPoolExecutor:
    """One thread per core (the GLTEX_THREADS environment variable overrides)."""
    global _POOL
    if _POOL is None:
        n = int(os.environ.get("GLTEX_THREADS") or os.cpu_count() or 1)
        _POOL = ThreadPoolExecutor(max_workers=max(1, n), thread_name_prefix="gltex-texels")
    return _POOL


class Prefetch:
    """``load(item)`` of a sequence of items computed ``depth`` items ahead of their use on
    the thread pool (for loads that release the GIL: decoding a photo with cv2), taken in
    order with ``take(k)``. ``close()`` cancels what was not taken. An exception of a
    load is raised by the ``take`` of its item."""

    def __init__(self, load, items, depth: int = 2):
        self._load, self._items, self._depth = load, list(items), max(0, int(depth))
        self._futures = {}
        for k in range(min(self._depth, len(self._items))):
            self._submit(k)

    def _submit(self, k: int) -> None:
        self._futures[k] = thread_pool().submit(self._load, self._items[k])

    def take(self, k: int):
        """The load of item ``k`` (waiting for it), after starting item ``k + depth``."""
        future = self._futures.pop(k, None)
        ahead = k + self._depth
        if self._depth and ahead < len(self._items) and ahead not in self._futures:
            self._submit(ahead)
        return self._load(self._items[k]) if future is None else future.result()

    def close(self) -> None:
        for future in self._futures.values():
            future.cancel()
        self._futures.clear()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
