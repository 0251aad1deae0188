"""gltex.texturing.threads.Prefetch: loads run ahead on the thread pool, in order, at most
``depth`` ahead, and a failing load raises where its item is taken."""

from __future__ import annotations

import threading

import pytest

from gltex.texturing.threads import Prefetch


def test_items_come_back_in_order_and_at_most_depth_ahead():
    started, lock = [], threading.Lock()
    gate = {k: threading.Event() for k in range(6)}

    def load(k):
        with lock:
            started.append(k)
        gate[k].wait(5)
        return k * 10

    with Prefetch(load, range(6), depth=2) as ahead:
        for k in range(6):
            gate[k].set()
            assert ahead.take(k) == k * 10
            with lock:  # never more than item k + depth started before item k + 1 is taken
                assert max(started) <= k + 2, (k, started)
    assert sorted(started) == list(range(6))


def test_a_failing_load_raises_at_its_take_and_close_cancels_the_rest():
    def load(k):
        if k == 1:
            raise ValueError("photo 1 is not a JPEG")
        return k

    ahead = Prefetch(load, range(4), depth=3)
    assert ahead.take(0) == 0
    with pytest.raises(ValueError, match="photo 1"):
        ahead.take(1)
    ahead.close()
    assert ahead.take(3) == 3          # after close, a take loads on the calling thread


def test_depth_zero_loads_on_the_calling_thread():
    threads = []
    ahead = Prefetch(lambda k: threads.append(threading.current_thread()) or k, [5, 6], 0)
    assert (ahead.take(0), ahead.take(1)) == (5, 6)
    assert threads == [threading.current_thread()] * 2
