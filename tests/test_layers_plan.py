"""Photo layers when photos outnumber them: the planned drawing order, kept depths.

``lru_after`` must predict ``PhotoLayers.ensure`` exactly (the resampling pass plans its
batch order with it); kept depth buffers must skip renders without changing what a layer
holds; photos loaded ahead (``prefetch``) must be loaded once per upload, on the thread
pool; and the batch order and the layer count must change no texel of a resampled page:
a page drawn through 3 layers (photos evicted and uploaded again, batches reordered) is
bitwise the page drawn with every photo resident.
"""

from __future__ import annotations

import numpy as np
import pytest

from gltex.camera import Camera, Intrinsics, Pose
from gltex.texturing.layers import PhotoLayers, lru_after
from gltex.texturing.resample import PageLayout, ResampleOptions, resample_pages
from gltex.zbuffer.buffers import LabelDepthRenderer

SIZE = (48, 36)


def _layers(gl, n, capacity, calls, depth_store_bytes=0):
    """PhotoLayers over n tiny photos whose loaders record what they were asked for."""
    w, h = SIZE
    cams = _cameras(n)

    def photo(i):
        calls.append(("photo", i))
        return np.full((h, w, 3), 10 + i, np.uint8)

    def depth(i):
        calls.append(("depth", i))
        return _depth(i)

    return PhotoLayers(gl, cams, capacity, photo, depth, depth_store_bytes=depth_store_bytes)


def _cameras(n):
    w, h = SIZE
    return [Camera(Intrinsics(w, h, 40.0, 40.0, w / 2, h / 2), Pose.identity(), f"p{i}.jpg")
            for i in range(n)]


def _depth(i):
    """Photo i's depth buffer: noise (so that it does not compress away) around 1 + i m."""
    w, h = SIZE
    return (1.0 + i + 0.4 * np.random.default_rng(i).random((h, w))).astype(np.float32)


def _packed_size(n):
    """The most bytes one of the n photos' depth buffers takes in the store."""
    from gltex.texturing.layers import _half, _pack

    return max(len(_pack(_half(_depth(i)))) for i in range(n))


def _sequence(rng, n, capacity, steps):
    return [sorted(rng.choice(n, size=rng.integers(1, capacity + 1), replace=False).tolist())
            for _ in range(steps)]


def test_lru_after_predicts_ensure(gl):
    """Residency and LRU order after every ensure, and the uploads, as lru_after says."""
    rng = np.random.default_rng(3)
    calls: list = []
    layers = _layers(gl, 9, 4, calls)
    try:
        predicted: list[int] = []
        uploads = 0
        for photos in _sequence(rng, 9, 4, 60):
            uploads += len(set(photos) - set(predicted))
            predicted = lru_after(predicted, photos, 4)
            layers.ensure(photos)
            assert list(layers.resident()) == predicted
        assert layers.uploads == uploads
        assert uploads > 60  # the sequence does evict
    finally:
        layers.release()


@pytest.mark.parametrize("store_depths", [0, 2, 100])
def test_kept_depths_skip_renders(gl, store_depths):
    """With the order expected, a photo's depth is loaded once when the store holds every
    depth, fewer times the more it holds, and every layer holds its photo's depth."""
    w, h = SIZE
    rng = np.random.default_rng(5)
    seq = _sequence(rng, 8, 3, 40)
    calls: list = []
    layers = _layers(gl, 8, 3, calls, depth_store_bytes=store_depths * _packed_size(8))
    try:
        layers.expect(seq)
        for photos in seq:
            layer_of = layers.ensure(photos)
            for p, layer in layer_of.items():  # what the layer holds is p's depth
                raw = layers.depths.read()
                d = np.frombuffer(raw, np.float16).reshape(layers.capacity, h, w)[layer]
                assert (d == _depth(p).astype(np.float16)).all()
        depth_loads = sum(1 for kind, _ in calls if kind == "depth")
        photo_loads = sum(1 for kind, _ in calls if kind == "photo")
        assert photo_loads == layers.uploads
        assert depth_loads + layers.depths_reused == layers.uploads
        distinct = len(set().union(*map(set, seq)))
        if store_depths == 100:
            assert depth_loads == distinct
        elif store_depths == 0:
            assert depth_loads == layers.uploads
        else:
            assert distinct < depth_loads < layers.uploads
        assert not layers._stored  # nothing kept once nothing more is expected
    finally:
        layers.release()


def test_prefetch_loads_each_upload_once_ahead_on_the_pool(gl):
    """With ``prefetch``, every upload's photo is loaded once, on the thread pool, ahead
    of its ensure call where the order is expected, and each layer holds its photo and
    its depth (kept depths expanded ahead too)."""
    import threading

    w, h = SIZE
    seq = _sequence(np.random.default_rng(9), 8, 3, 30)
    calls: list = []
    main = threading.get_ident()
    loaded_on: list = []

    def photo(i):
        loaded_on.append(threading.get_ident())
        calls.append(("photo", i))
        return np.full((h, w, 3), 10 + i, np.uint8)

    layers = PhotoLayers(gl, _cameras(8), 3, photo, _depth, prefetch=2,
                         depth_store_bytes=100 * _packed_size(8))
    try:
        layers.expect(seq)
        for photos in seq:
            layer_of = layers.ensure(photos)
            rgba = np.frombuffer(layers.photos.read(), np.uint8).reshape(3, h, w, 4)
            depth = np.frombuffer(layers.depths.read(), np.float16).reshape(3, h, w)
            for p, layer in layer_of.items():  # its photo, and its depth expanded ahead
                assert (rgba[layer, :, :, 0] == 10 + p).all()
                assert (rgba[layer, :, :, 3] == 255).all()
                assert (depth[layer] == _depth(p).astype(np.float16)).all()
        assert layers.depths_reused > 0
        assert len(calls) == layers.uploads  # one load per upload: none wasted or repeated
        # only the very first upload had nothing loading ahead of it
        assert sum(t == main for t in loaded_on) == 1
        assert not layers._prefetched  # nothing left loading once nothing more is expected
    finally:
        layers.release()


# --- the batch order changes no texel -----------------------------------------------

ORIGIN = np.array([500.0, 800.0, 20.0])


def _wall(nx=8, nz=4, width=4.0, height=2.0):
    """A wall in the plane y = 0 (normal +y) as an nx x nz grid of square cells."""
    xs, zs = np.linspace(0, width, nx + 1), np.linspace(0, height, nz + 1)
    X, Z = np.meshgrid(xs, zs)
    verts = np.stack([X.ravel(), np.zeros(X.size), Z.ravel()], 1)
    idx = np.arange(verts.shape[0]).reshape(nz + 1, nx + 1)
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]
    faces = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3),
                            np.stack([a, d, c], -1).reshape(-1, 3)])
    return verts, faces


def _look_at(centre, target, name, size=(64, 48), f=55.0):
    centre, target = np.asarray(centre, float), np.asarray(target, float)
    z = target - centre
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z])
    w, h = size
    return Camera(Intrinsics(w, h, f, f, w / 2 - 0.5, h / 2 - 0.5,
                             dist=[-0.1, 0.02, 0.0, 0.0, 0.0]),
                  Pose(R, -R @ centre), name)


def test_page_independent_of_layer_count(gl):
    """Triangles with differing candidate sets and groups, drawn through 3 layers (8
    photos: evictions, uploads again, reordered batches, kept depths) and through 8: the
    same page, bit for bit."""
    rng = np.random.default_rng(11)
    local, faces = _wall()
    vertices = local + ORIGIN
    normals = np.tile([0.0, 1.0, 0.0], (len(faces), 1))
    cams = [_look_at(ORIGIN + [0.5 * i, 3.0 + 0.2 * (i % 3), 0.6 + 0.15 * i],
                     ORIGIN + [2.0, 0.0, 1.0], f"c{i}.jpg") for i in range(8)]
    photos = [rng.integers(0, 256, (48, 64, 3), dtype=np.uint8) for _ in cams]
    with LabelDepthRenderer(gl, vertices, faces, ORIGIN) as renderer:
        depths = [renderer.render(c).depth.copy() for c in cams]
    k = len(faces)
    page = (90, 50)
    texel = 5.0 + 20.0 * np.stack([local[faces][..., 0], 2.0 - local[faces][..., 2]], -1)
    candidates = [tuple(sorted(rng.choice(8, size=rng.integers(1, 4), replace=False).tolist()))
                  for _ in range(k)]
    primary = np.array([c[0] if i % 2 else -1 for i, c in enumerate(candidates)], np.int64)
    layout = PageLayout([page], np.arange(k), np.zeros(k, np.int32), texel, candidates,
                        primary, group=rng.integers(0, 5, k))
    pages = {}
    two = 2 * 64 * 48 * 2 // 4  # about two of these depth buffers, compressed
    for capacity, store in ((8, 0), (3, 0), (3, two)):
        layers = PhotoLayers(gl, cams, capacity, lambda i: photos[i], lambda i: depths[i],
                             depth_store_bytes=store)
        try:
            out, = resample_pages(gl, layout, vertices, faces, normals, cams, layers,
                                  origin=ORIGIN, gains=np.ones((8, 3)), ref_res=10.0,
                                  options=ResampleOptions())
            pages[capacity, store] = (out, layers.uploads, layers.depths_reused)
        finally:
            layers.release()
    full, full_uploads, _ = pages[8, 0]
    assert full_uploads == 8
    assert (full.color[..., 3] == 255).sum() > 0.5 * page[0] * page[1]  # the wall is seen
    for key in ((3, 0), (3, two)):
        out, uploads, reused = pages[key]
        assert uploads > 8
        assert np.array_equal(out.color, full.color)
        assert np.array_equal(out.info, full.info)
    assert pages[3, two][2] > 0  # kept depths were used


def test_depth_kept_before_planning(gl):
    """Depths kept before any expect() (the visibility pass's, for photos with no free
    layer) serve their photos' first uploads, the latest kept within the budget; expect()
    drops those no expected call uploads."""
    w, h = SIZE
    calls: list = []
    layers = _layers(gl, 6, 2, calls, depth_store_bytes=3 * _packed_size(6))
    try:
        assert layers.put(0, np.zeros((h, w, 3), np.uint8), _depth(0))
        assert layers.put(1, np.zeros((h, w, 3), np.uint8), _depth(1))
        assert not layers.keep(1, _depth(1))  # resident: nothing kept
        for p in (2, 3, 4, 5):  # 2 is dropped: the budget holds the latest three
            assert layers.keep(p, _depth(p))
        layers.expect([[0, 3], [4, 5], [2, 1]])
        assert sorted(layers._stored) == [3, 4, 5]
        for photos in ([0, 3], [4, 5], [2, 1]):
            for p, layer in layers.ensure(photos).items():
                d = np.frombuffer(layers.depths.read(), np.float16)
                assert (d.reshape(2, h, w)[layer] == _depth(p).astype(np.float16)).all()
        assert [i for kind, i in calls if kind == "depth"] == [2, 1]
        assert layers.depths_reused == 3
    finally:
        layers.release()


def test_put_depth_serves_upload_after_eviction(gl):
    """A photo put by the visibility pass, evicted, then needed again takes the depth it
    was put with: its depth is rendered once."""
    w, h = SIZE
    calls: list = []
    layers = _layers(gl, 3, 1, calls, depth_store_bytes=10 * _packed_size(3))
    try:
        assert layers.put(0, np.zeros((h, w, 3), np.uint8), _depth(0))
        layers.expect([[1], [0], [2]])
        for photos in ([1], [0], [2]):
            layer, = layers.ensure(photos).values()
            d = np.frombuffer(layers.depths.read(), np.float16).reshape(h, w)
            assert (d == _depth(photos[0]).astype(np.float16)).all()
        assert [i for kind, i in calls if kind == "depth"] == [1, 2]
        assert not layers._stored
    finally:
        layers.release()
