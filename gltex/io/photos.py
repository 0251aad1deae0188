"""Reading photos: size and pixel limits, clear errors, and a bounded decode cache.

Photos are decoded as (H, W, 3) uint8 RGB, row 0 at the top. A photo larger than
``max_pixels`` (default 100 MP) is refused before it is decoded, which also stops
decompression bombs; a photo whose size differs from its camera's is refused, since the
calibration would not apply to it.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from gltex.errors import InputError

DEFAULT_MAX_PIXELS = 100_000_000


def photo_size(path: str | Path) -> tuple[int, int]:
    """(width, height) read from the file header, without decoding the pixels."""
    path = Path(path)
    if not path.is_file():
        raise InputError("photo not found", path)
    try:
        with Image.open(path) as im:
            return im.size
    except (UnidentifiedImageError, OSError) as err:
        raise InputError(f"not a readable image ({err})", path) from err


def load_photo(path: str | Path, *, expected_size: tuple[int, int] | None = None,
               max_pixels: int = DEFAULT_MAX_PIXELS) -> np.ndarray:
    """Decode a photo to (H, W, 3) uint8 RGB, checking its size before decoding."""
    path = Path(path)
    if not path.is_file():
        raise InputError("photo not found", path)
    try:
        with Image.open(path) as im:
            w, h = im.size
            if w * h > max_pixels:
                raise InputError(f"image is {w}x{h} = {w * h / 1e6:.1f} MP, more than the "
                                 f"allowed {max_pixels / 1e6:.1f} MP", path)
            if expected_size is not None and (w, h) != tuple(expected_size):
                raise InputError(f"image is {w}x{h} but its camera says "
                                 f"{expected_size[0]}x{expected_size[1]}", path)
            im.draft("RGB", (w, h))
            rgb = np.asarray(im.convert("RGB"))
    except InputError:
        raise
    except (UnidentifiedImageError, OSError, Image.DecompressionBombError) as err:
        raise InputError(f"not a readable image ({err})", path) from err
    return rgb


class PhotoCache:
    """Least-recently-used cache of decoded photos bounded in bytes (thread-safe)."""

    def __init__(self, max_bytes: int = 1_500_000_000, max_pixels: int = DEFAULT_MAX_PIXELS):
        self.max_bytes = int(max_bytes)
        self.max_pixels = max_pixels
        self._items: OrderedDict[Path, np.ndarray] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()
        self.hits = 0
        self.misses = 0

    def get(self, path: str | Path, expected_size: tuple[int, int] | None = None
            ) -> np.ndarray:
        path = Path(path)
        with self._lock:
            if path in self._items:
                self._items.move_to_end(path)
                self.hits += 1
                return self._items[path]
        rgb = load_photo(path, expected_size=expected_size, max_pixels=self.max_pixels)
        with self._lock:
            self.misses += 1
            self._items[path] = rgb
            self._bytes += rgb.nbytes
            while self._bytes > self.max_bytes and len(self._items) > 1:
                _, old = self._items.popitem(last=False)
                self._bytes -= old.nbytes
        return rgb
