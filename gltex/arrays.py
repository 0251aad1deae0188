"""Array helpers where numpy's own call is measurably slow for gltex's sizes.

``np.lexsort`` of two integer keys is several times slower than one stable argsort of a
combined int64 key (1.4M (triangle, pixel count) pairs: 0.41 s against 0.09 s).

``np.unique`` without ``return_*`` arguments takes a hash-based path for integers in numpy
2.3+; on this machine (numpy 2.4.6) it is 20-100 times slower than sorting for mesh-sized
arrays: 1.1M int64 with 800k distinct values 1.28 s against 0.04 s, 6M int32 with 100k
distinct values (a DSM's face ids) 2.57 s against 0.11 s.
"""

from __future__ import annotations

import numpy as np


def unique_values(values) -> np.ndarray:
    """``np.unique(values)`` (flattened, ascending) by one sort: the same result for integer
    and boolean arrays; other dtypes are left to ``np.unique`` (its NaN handling)."""
    a = np.asarray(values).reshape(-1)
    if a.dtype.kind not in "iub":
        return np.unique(a)
    s = np.sort(a)
    if s.size < 2:
        return s
    return s[np.r_[True, s[1:] != s[:-1]]]


def order_by(major, minor) -> np.ndarray:
    """``np.lexsort((minor, major))`` (by ``major``, then ``minor``, stable) for integer
    keys, through one stable argsort of ``major * span + minor`` (lexsort when that key
    would overflow int64)."""
    major = np.asarray(major).reshape(-1).astype(np.int64, copy=False)
    minor = np.asarray(minor).reshape(-1).astype(np.int64, copy=False)
    if minor.size == 0:
        return np.zeros(0, np.intp)
    lo = int(minor.min())
    span = int(minor.max()) - lo + 1
    if int(np.abs(major).max()) >= (1 << 62) // span:
        return np.lexsort((minor, major))
    return np.argsort(major * span + (minor - lo), kind="stable")
