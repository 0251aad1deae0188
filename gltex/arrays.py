"""Array helpers where numpy's own call is measurably slow for gltex's sizes.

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
