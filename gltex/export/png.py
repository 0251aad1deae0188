"""Fast, parallel, incremental PNG encoding for texture pages.

``encode_png(image)`` writes a standard PNG (8-bit, no interlace; colour type 6 for RGBA, 2 for
RGB, 0 / 4 for grey / grey+alpha) of a (H, W[, C]) uint8 array, row 0 at the top.

How it is fast:

* Rows are filtered with the PNG "Up" filter (type 2: each byte minus the byte above it), one
  numpy subtraction; on photo-like pages it compresses within ~5 % of PIL's per-row adaptive
  filter at a small fraction of the cost.
* The image is cut into horizontal bands (``band_rows_for``). Each band is filtered and
  compressed on its own as a raw-deflate segment (fresh ``zlib.compressobj(level, DEFLATED,
  -15)`` ended with ``Z_FULL_FLUSH``: byte-aligned, no reference into earlier data), so the
  segments concatenate into one valid deflate stream, which an empty final fixed-Huffman block
  (``03 00``) ends. The zlib stream is: 2-byte header, the segments, the final block and the
  Adler-32 of all the filtered bytes, combined from the bands' Adler-32 values
  (:func:`adler32_combine`). Each segment is stored as its own IDAT chunk (the header and the
  trailer in two tiny IDAT chunks of their own), so a band's chunk, CRC included, is a
  self-contained unit that can be reused.
* Deflate is Intel ISA-L's (``isal.isal_zlib``, level 1: about 4x faster than zlib level 1 on
  texture pages, with slightly smaller output) when the ``isal`` package is installed, else
  zlib; ``GLTEX_PNG_DEFLATE=zlib`` forces zlib. Both write standard deflate streams.
* Bands are hashed, filtered and compressed in a thread pool (blake2b, numpy and the
  compressor release the GIL on large buffers).
* A process-wide LRU cache, bounded by bytes, maps a band's key -- blake2b of (format version,
  compressor, width, channels, filter, level, the band's raw rows and the row above it, which the Up filter
  reads) -- to its finished IDAT chunk and Adler-32. Re-encoding a page whose rows mostly did
  not change recompresses only the bands that did (and the band below a changed last row of a
  band, whose first row is filtered against it).

``stats()`` / ``reset_stats()`` expose counters (bands compressed, bands reused, evictions),
``set_cache_limit()`` / ``clear_cache()`` control the cache. Environment: ``GLTEX_PNG_THREADS``
(worker threads, default ``min(cpus, 8)``), ``GLTEX_PNG_CACHE_MB`` (cache bound, default 256).
"""

from __future__ import annotations

import hashlib
import os
import struct
import threading
import zlib
from collections import OrderedDict
from concurrent.futures import ThreadPoolExecutor

import numpy as np

try:  # Intel ISA-L deflate: the same zlib API, several times faster at low levels
    from isal import isal_zlib as _isal
except ImportError:  # pragma: no cover - isal is a dependency; platforms without a wheel
    _isal = None

__all__ = [
    "encode_png", "adler32_combine", "band_rows_for", "stats", "reset_stats",
    "set_cache_limit", "cache_limit", "cache_size", "clear_cache",
]

LEVEL = 1                  # zlib level: PIL's compress_level=1 of the old encoder
FILTER_UP = 2              # PNG filter type used for every row
BAND_ROWS = 64             # rows per band (at least; see band_rows_for)
MIN_BAND_BYTES = 64 << 10  # narrow images get taller bands so per-band overhead stays small
MAX_THREADS = 8
_FORMAT = b"gltex-png-1"   # part of every cache key: change it if the band encoding changes


def deflate_module():
    """The module that compresses bands: isal.isal_zlib, or zlib when isal is missing or
    ``GLTEX_PNG_DEFLATE=zlib``."""
    if _isal is not None and os.environ.get("GLTEX_PNG_DEFLATE", "").lower() != "zlib":
        return _isal
    return zlib

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_FINAL_BLOCK = b"\x03\x00"  # empty final fixed-Huffman block; follows a byte-aligned flush
_COLOUR_TYPE = {1: 0, 2: 4, 3: 2, 4: 6}
_ADLER_BASE = 65521


# ------------------------------------------------------------------------------- adler-32
def adler32_combine(adler1: int, adler2: int, len2: int) -> int:
    """Adler-32 of ``A + B`` from ``adler1 = adler32(A)``, ``adler2 = adler32(B)``, ``len(B)``."""
    a1, b1 = adler1 & 0xFFFF, (adler1 >> 16) & 0xFFFF
    a2, b2 = adler2 & 0xFFFF, (adler2 >> 16) & 0xFFFF
    a = (a1 + a2 - 1) % _ADLER_BASE
    b = (b1 + b2 + (len2 % _ADLER_BASE) * (a1 - 1)) % _ADLER_BASE
    return (b << 16) | a


# ------------------------------------------------------------------------------- chunks
def _chunk(kind: bytes, data: bytes) -> bytes:
    return b"".join((struct.pack(">I", len(data)), kind, data,
                     struct.pack(">I", zlib.crc32(data, zlib.crc32(kind)))))


def _zlib_header(level: int) -> bytes:
    if level < 0:
        level = 6
    flevel = 0 if level < 2 else 1 if level < 6 else 2 if level == 6 else 3
    cmf, flg = 0x78, flevel << 6
    flg += 31 - ((cmf * 256 + flg) % 31)
    return bytes((cmf, flg))


# ------------------------------------------------------------------------------- cache
class _State:
    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.pool_lock = threading.Lock()
        self.cache: OrderedDict[bytes, tuple[bytes, int]] = OrderedDict()
        self.cache_bytes = 0
        self.pools: dict[int, ThreadPoolExecutor] = {}
        self.counters = {"bands_compressed": 0, "bands_reused": 0, "bands_evicted": 0,
                         "images_encoded": 0}


def _env_int(name: str, default: int) -> int:
    try:
        return int(os.environ.get(name, ""))
    except ValueError:
        return default


_S = _State()
_cache_limit = max(0, _env_int("GLTEX_PNG_CACHE_MB", 256)) << 20


def _after_fork_in_child() -> None:
    # the parent's worker threads do not exist in the child, and a lock may have been held
    global _S
    _S = _State()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_after_fork_in_child)


def stats() -> dict[str, int]:
    """Copy of the counters: bands_compressed, bands_reused, bands_evicted, images_encoded."""
    with _S.lock:
        return dict(_S.counters)


def reset_stats() -> None:
    with _S.lock:
        for k in _S.counters:
            _S.counters[k] = 0


def cache_limit() -> int:
    """The cache bound in bytes (0: no caching)."""
    return _cache_limit


def cache_size() -> int:
    """Bytes held by the cache now (sum of the cached IDAT chunks)."""
    with _S.lock:
        return _S.cache_bytes


def set_cache_limit(nbytes: int) -> None:
    """Bound the band cache to ``nbytes`` (0 disables it); evicts least recently used bands."""
    global _cache_limit
    with _S.lock:
        _cache_limit = max(0, int(nbytes))
        _evict_locked()


def clear_cache() -> None:
    with _S.lock:
        _S.cache.clear()
        _S.cache_bytes = 0


def _evict_locked() -> None:
    cache = _S.cache
    while cache and _S.cache_bytes > _cache_limit:
        _, (chunk, _) = cache.popitem(last=False)
        _S.cache_bytes -= len(chunk)
        _S.counters["bands_evicted"] += 1


def _cache_get(key: bytes):
    with _S.lock:
        hit = _S.cache.get(key)
        if hit is None:
            _S.counters["bands_compressed"] += 1
        else:
            _S.cache.move_to_end(key)
            _S.counters["bands_reused"] += 1
        return hit


def _cache_put(key: bytes, value: tuple[bytes, int]) -> None:
    size = len(value[0])
    with _S.lock:
        if size > _cache_limit:
            return
        old = _S.cache.pop(key, None)
        if old is not None:
            _S.cache_bytes -= len(old[0])
        _S.cache[key] = value
        _S.cache_bytes += size
        _evict_locked()


# ------------------------------------------------------------------------------- threads
def _thread_count() -> int:
    n = _env_int("GLTEX_PNG_THREADS", 0)
    if n <= 0:
        try:
            n = len(os.sched_getaffinity(0))
        except (AttributeError, OSError):
            n = os.cpu_count() or 1
        n = min(n, MAX_THREADS)
    return max(1, n)


def _pool(threads: int) -> ThreadPoolExecutor:
    state = _S
    with state.pool_lock:
        pool = state.pools.get(threads)
        if pool is None:  # one pool per thread count (normally just one), never shut down
            pool = state.pools[threads] = ThreadPoolExecutor(max_workers=threads,
                                                             thread_name_prefix="gltex-png")
        return pool


# ------------------------------------------------------------------------------- encoding
def band_rows_for(width: int, channels: int) -> int:
    """Rows per band for an image ``width`` pixels of ``channels`` bytes wide."""
    row_bytes = width * channels
    return max(BAND_ROWS, -(-MIN_BAND_BYTES // max(row_bytes, 1)))


def _encode_band(rows: np.ndarray, r0: int, r1: int, prefix: bytes, level: int,
                 use_cache: bool) -> tuple[bytes, int, int]:
    """IDAT chunk, Adler-32 and filtered length of rows r0:r1 of the (H, W*C) array ``rows``."""
    row_bytes = rows.shape[1]
    n = r1 - r0
    key = None
    if use_cache:
        h = hashlib.blake2b(prefix, digest_size=16)
        if r0 > 0:
            h.update(rows[r0 - 1:r1].data)
        else:
            h.update(bytes(row_bytes))  # Up filters row 0 against a zero row
            h.update(rows[r0:r1].data)
        key = h.digest()
        hit = _cache_get(key)
        if hit is not None:
            return hit[0], hit[1], n * (row_bytes + 1)
    filtered = np.empty((n, row_bytes + 1), np.uint8)
    filtered[:, 0] = FILTER_UP
    if r0 > 0:
        np.subtract(rows[r0:r1], rows[r0 - 1:r1 - 1], out=filtered[:, 1:])
    else:
        filtered[0, 1:] = rows[0]
        np.subtract(rows[1:r1], rows[0:r1 - 1], out=filtered[1:, 1:])
    data = filtered.data
    deflate = deflate_module()
    comp = deflate.compressobj(min(level, 3) if deflate is _isal else level, deflate.DEFLATED, -15)
    segment = comp.compress(data) + comp.flush(deflate.Z_FULL_FLUSH)
    chunk = _chunk(b"IDAT", segment)
    adler = deflate.adler32(data)
    if key is not None:
        _cache_put(key, (chunk, adler))
    return chunk, adler, filtered.size


def encode_png(image: np.ndarray, *, band_rows: int | None = None, level: int = LEVEL,
               threads: int | None = None) -> bytes:
    """PNG bytes of a (H, W, 4) RGBA / (H, W, 3) RGB / (H, W, 2) / (H, W) uint8 image."""
    image = np.asarray(image)
    if image.dtype != np.uint8:
        raise ValueError(f"encode_png needs a uint8 image, got {image.dtype}")
    if image.ndim == 2:
        image = image[:, :, None]
    if image.ndim != 3 or image.shape[2] not in _COLOUR_TYPE:
        raise ValueError(f"encode_png needs an (H, W, 1-4) image, got shape {image.shape}")
    height, width, channels = image.shape
    if height < 1 or width < 1 or height >= 2**31 or width >= 2**31:
        raise ValueError(f"PNG dimensions must be 1 .. 2^31-1, got {width}x{height}")
    rows = np.ascontiguousarray(image).reshape(height, width * channels)
    band = int(band_rows) if band_rows else band_rows_for(width, channels)
    if band < 1:
        raise ValueError(f"band_rows must be >= 1, got {band_rows}")
    bounds = [(r, min(r + band, height)) for r in range(0, height, band)]
    prefix = b"%s|%s|%d|%d|%d|%d|" % (_FORMAT, deflate_module().__name__.encode(), width,
                                      channels, FILTER_UP, level)
    use_cache = _cache_limit > 0

    def work(b):
        return _encode_band(rows, b[0], b[1], prefix, level, use_cache)

    n_threads = _thread_count() if threads is None else max(1, int(threads))
    if n_threads > 1 and len(bounds) > 1:
        results = list(_pool(n_threads).map(work, bounds))
    else:
        results = [work(b) for b in bounds]

    adler = 1
    for _, a, length in results:
        adler = adler32_combine(adler, a, length)
    with _S.lock:
        _S.counters["images_encoded"] += 1
    ihdr = struct.pack(">IIBBBBB", width, height, 8, _COLOUR_TYPE[channels], 0, 0, 0)
    parts = [_PNG_SIGNATURE, _chunk(b"IHDR", ihdr), _chunk(b"IDAT", _zlib_header(level))]
    parts.extend(r[0] for r in results)
    parts.append(_chunk(b"IDAT", _FINAL_BLOCK + struct.pack(">I", adler)))
    parts.append(_chunk(b"IEND", b""))
    return b"".join(parts)
