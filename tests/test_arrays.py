"""gltex.arrays.unique_values against numpy's np.unique (the reference it replaces)."""

import numpy as np
import pytest

from gltex.arrays import order_by, unique_values


@pytest.mark.parametrize("values", [
    np.random.default_rng(1).integers(-5, 5, 1000),
    np.random.default_rng(2).integers(0, 1 << 40, (300, 4)),         # 2-D: flattened
    np.random.default_rng(3).integers(0, 2, 50).astype(bool),
    np.random.default_rng(4).integers(0, 70000, 20000).astype(np.uint16),
    np.array([], np.int64), np.array([7], np.int32),
    np.array([1.0, np.nan, 0.5, np.nan, 1.0]),                         # floats: np.unique's NaN rule
])
def test_unique_values_equals_np_unique(values):
    expected, got = np.unique(values), unique_values(values)
    assert got.dtype == expected.dtype
    np.testing.assert_array_equal(got, expected)


def test_order_by_equals_lexsort():
    rng = np.random.default_rng(7)
    for n in (0, 1, 17, 5000):
        major = rng.integers(-40, 40, n)
        minor = rng.integers(-3000, 3000, n)
        np.testing.assert_array_equal(order_by(major, minor), np.lexsort((minor, major)))
    # keys whose combined value would overflow int64 go through lexsort
    big = np.array([1 << 61, 0, 1 << 61, 5], np.int64)
    minor = np.array([3, 1 << 40, 2, 0], np.int64)
    np.testing.assert_array_equal(order_by(big, minor), np.lexsort((minor, big)))
