"""BLAS threading for the pipeline's many small matrix products.

Most of gltex's BLAS work is tall, thin products (n points x 3 @ 3 x 3 rotations, n x 4
@ 4 x 4 transforms) and the Schur-complement LM's thousands of small blocks. OpenBLAS
splits them over worker threads that spin while they wait; those threads cost more than
they save, and beside llvmpipe's own render threads and the photo-decoding pool on a
2-core machine they make such a product 15-60 times slower (525k points x 3 @ 3 x 3:
140-149 ms on two BLAS threads under load, 8.8 ms on one).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from threadpoolctl import threadpool_limits


@contextmanager
def single_threaded_blas() -> Iterator[None]:
    """Run the block with the loaded BLAS libraries (numpy's and scipy's) on one thread;
    the previous limits come back on exit."""
    with threadpool_limits(limits=1, user_api="blas"):
        yield
