"""Photos and their depth buffers resident on the GPU as layers of two array textures.

``PhotoLayers`` holds up to ``capacity`` photos (RGBA8) and their metric depth buffers
(R16F: half floats, 11 significant bits, a relative error of at most 2.4e-4, forty times
below the resampling shader's 1 % shadow-test tolerance) as layers of one
``sampler2DArray`` each, sized to the largest photo. It evicts the least recently used
layers when a pass needs photos that are not resident. Memory: ``capacity * W * H *
BYTES_PER_TEXEL`` bytes of GPU memory (host memory on llvmpipe); ``layers_for_budget``
picks the capacity.

When a run needs more photos than there are layers, photos are evicted and uploaded again;
each upload of an evicted photo renders its depth buffer again, the costliest part of an
upload (about 0.8 s of llvmpipe for 12 MP, against 0.1 s to decode the photo). A pass that
knows the order in which it will need photos says so (``expect``; ``lru_after`` predicts
which photos each step leaves resident, so the order can be planned without uploading).
Then, with ``depth_store_bytes``, the half-float depth buffers of uploaded photos that a
coming step will upload again are kept in host memory, compressed (``_pack``), those
uploaded soonest first (Belady's rule), so that their next upload skips the render; the
visibility pass's depths of photos that found no free layer are kept there too (``keep``).
"""

from __future__ import annotations

from collections import OrderedDict
from concurrent.futures import Future
from typing import Callable, Sequence

import cv2
import moderngl
import numpy as np

from gltex.camera import Camera
from gltex.errors import GltexError
from gltex.gl.context import GLContext
from gltex.texturing.threads import thread_pool

try:  # Intel ISA-L: the same zlib streams, compressed 6x faster than zlib's level 1
    from isal import isal_zlib as _deflate
except ImportError:  # isal is a dependency; zlib reads and writes the same streams
    import zlib as _deflate

MAX_LAYERS = 32  # the candidate mask is a 32-bit uint per triangle
BYTES_PER_TEXEL = 4 + 2  # RGBA8 photo + R16F depth


def layers_for_budget(width: int, height: int, budget_bytes: int, n_photos: int) -> int:
    """How many photo layers fit ``budget_bytes`` (RGBA8 + R16F per photo), at least 1."""
    per_layer = width * height * BYTES_PER_TEXEL
    return int(max(1, min(MAX_LAYERS, n_photos, budget_bytes // per_layer)))


def _half(depth: np.ndarray) -> np.ndarray:
    """A depth buffer as the layers hold it: float16. 0 (nothing) stays 0; a depth beyond
    65 km becomes inf, which hides nothing (the shadow test is z > d (1 + rel) + abs)."""
    with np.errstate(over="ignore"):
        return np.asarray(depth).astype(np.float16, copy=False)


def _pack(half: np.ndarray) -> bytes:
    """A float16 depth buffer compressed for keeping (deflate level 1, ISA-L's: lossless,
    29x on the scale benchmark's 12 MP depth buffers in 0.010 s, where zlib's level 1 took
    0.059 s for 28x; 0.025 s to expand; a render costs 0.3-0.8 s)."""
    return _deflate.compress(np.ascontiguousarray(half).tobytes(), 1)


def _unpack(packed: bytes, size: tuple[int, int]) -> np.ndarray:
    """A ``_pack``'ed depth buffer of ``size`` (W, H) back as (H, W) float16."""
    w, h = size
    return np.frombuffer(_deflate.decompress(packed), np.float16).reshape(h, w)


def _rgba(rgb: np.ndarray) -> np.ndarray:
    """A photo as its layer holds it: (H, W, 4) uint8 RGBA, alpha 255 where it had none
    (cv2's SIMD copy, several times numpy's strided one)."""
    if rgb.shape[2] == 4:
        return np.ascontiguousarray(rgb, dtype=np.uint8)
    return cv2.cvtColor(np.ascontiguousarray(rgb, dtype=np.uint8), cv2.COLOR_RGB2RGBA)


def lru_after(resident: Sequence[int], photos: Sequence[int], capacity: int) -> list[int]:
    """The photos resident after ``PhotoLayers.ensure(photos)``, least recently used first,
    given those resident before (``resident``, least recently used first): the photos
    asked for that are resident move to the end in the order asked, and the missing ones,
    in the order asked, take free layers, then the layer of the least recently used photo
    not asked for. Lets a pass plan its order without uploading anything."""
    photos = list(dict.fromkeys(int(p) for p in photos))
    asked = set(photos)
    held = set(resident)
    order = [p for p in resident if p not in asked] + [p for p in photos if p in held]
    for p in photos:
        if p in held:
            continue
        if len(order) >= capacity:
            order.pop(next(k for k, q in enumerate(order) if q not in asked))
        order.append(p)
    return order


class PhotoLayers:
    """GPU-resident photos + depth buffers, indexed by photo index, LRU-evicted.

    load_photo(i) -> (H, W, 3) uint8 RGB, or (H, W, 4) RGBA whose alpha is a per-pixel
    weight (255 = full; the resampling shader multiplies it into the sample's weight);
    load_depth(i) -> (H, W) float32 metric depth of the distorted photo (0 = nothing),
    both called only for photos not resident (load_depth not for a photo whose depth is
    kept, see ``depth_store_bytes`` and ``expect``). ``prefetch``: how many photos to
    upload are prepared ahead (loaded, made RGBA, their kept depth expanded), side by
    side on the thread pool (``gltex.texturing.threads``) while this thread uploads and
    draws: the next ones of the current ``ensure`` call and, after ``expect``, of the
    calls to come. load_photo must then be thread-safe.
    """

    def __init__(self, gl: GLContext, cameras: Sequence[Camera], capacity: int,
                 load_photo: Callable[[int], np.ndarray],
                 load_depth: Callable[[int], np.ndarray], *, depth_store_bytes: int = 0,
                 prefetch: int = 0):
        self.gl = gl
        self.cameras = list(cameras)
        self.capacity = int(min(capacity, MAX_LAYERS))
        self.width = max(c.intrinsics.width for c in self.cameras)
        self.height = max(c.intrinsics.height for c in self.cameras)
        ctx = gl.ctx
        size = (self.width, self.height, self.capacity)
        self.photos = ctx.texture_array(size, 4, dtype="f1")
        self.photos.filter = (moderngl.LINEAR, moderngl.LINEAR)
        self.photos.repeat_x = self.photos.repeat_y = False
        self.depths = ctx.texture_array(size, 1, dtype="f2")
        self.depths.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self._load_photo = load_photo
        self._load_depth = load_depth
        self._layer_of: OrderedDict[int, int] = OrderedDict()  # photo -> layer, LRU order
        self.uploads = 0
        self.depth_store_bytes = int(depth_store_bytes)
        self._stored: dict[int, bytes] = {}  # photo -> its float16 depth, _pack'ed
        self.depths_reused = 0
        # (photos asked for, photos it will upload in order) of each coming ensure() call
        self._future: list[tuple[set[int], tuple[int, ...]]] = []
        self.prefetch = max(0, int(prefetch))
        self._prefetched: dict[int, Future] = {}  # photo -> its _load_ahead on the pool

    def resident(self) -> dict[int, int]:
        """photo -> layer of the resident photos, least recently used first."""
        return dict(self._layer_of)

    def ensure(self, photos: Sequence[int]) -> dict[int, int]:
        """Make ``photos`` resident (evicting others); returns photo -> layer for them."""
        photos = list(dict.fromkeys(int(p) for p in photos))
        if len(photos) > self.capacity:
            raise GltexError(f"{len(photos)} photos needed at once, capacity {self.capacity}")
        if self._future and self._future[0][0] == set(photos):
            self._future.pop(0)
        after = lru_after(list(self._layer_of), photos, self.capacity)
        kept = set(after)
        # free layers first (ascending), then those of the evicted, least recently used first
        spare = self._free_layers() + [self._layer_of.pop(q) for q in list(self._layer_of)
                                       if q not in kept]
        for p in photos:
            if p in self._layer_of:
                self._layer_of.move_to_end(p)
        missing = after[len(self._layer_of):]  # in the order asked
        coming = missing + [p for _, up in self._future for p in up]
        for k, p in enumerate(missing):
            loading = self._prefetched.pop(p, None)
            self._prefetch(coming[k + 1:])  # the next ones load while this one uploads
            layer = spare.pop(0)
            self._upload(p, layer, loading)
            self._layer_of[p] = layer
        self._prefetch(coming[len(missing):])  # the next calls' first uploads
        self._forget_unexpected()
        return {p: self._layer_of[p] for p in photos}

    def _prefetch(self, coming: list[int]) -> None:
        """Have the first ``prefetch`` photos of ``coming`` (the uploads to come, in
        order) loading on the thread pool, and drop loads no longer among them."""
        if not self.prefetch:
            return
        want = list(dict.fromkeys(coming))[:self.prefetch]
        for p in [p for p in self._prefetched if p not in want]:
            self._prefetched.pop(p).cancel()
        for p in want:
            if p not in self._prefetched:
                self._prefetched[p] = thread_pool().submit(self._load_ahead, p,
                                                           self._stored.get(p))

    def _load_ahead(self, photo: int, packed: bytes | None):
        """What uploading ``photo`` takes, prepared on the thread pool: (its RGBA, the
        kept depth ``packed`` it was given, that depth expanded (None without one))."""
        rgba = _rgba(self._load_photo(photo))
        size = self.cameras[photo].intrinsics.size
        return rgba, packed, None if packed is None else _unpack(packed, size)

    def expect(self, batches: Sequence[Sequence[int]]) -> None:
        """The photo sets the coming ``ensure`` calls will ask for, in order (each call
        that asks for the first one drops it); replaces what was expected before. Which
        photos each call will upload is predicted with ``lru_after``."""
        self._future = []
        self._prefetch([])  # what was loaded ahead belongs to the order before
        resident = list(self._layer_of)
        for photos in batches:
            photos = [int(p) for p in photos]
            held = set(resident)
            self._future.append((set(photos), tuple(p for p in dict.fromkeys(photos)
                                                    if p not in held)))
            resident = lru_after(resident, photos, self.capacity)
        self._forget_unexpected()

    def _next_use(self, photo: int) -> int:
        """Index in the expected order of the next call that will upload ``photo``
        (len: none)."""
        return next((k for k, (_, up) in enumerate(self._future) if photo in up),
                    len(self._future))

    def _keep_depth(self, photo: int, half: np.ndarray, packed: bytes | None = None) -> None:
        """Keep ``photo``'s float16 depth if an expected call will upload it again, within
        ``depth_store_bytes``: the kept depths uploaded latest are dropped first (Belady's
        rule). ``packed``: the depth already compressed (``_pack``), when it came from the
        store: kept as it is instead of compressed again."""
        if self.depth_store_bytes <= 0 or self._next_use(photo) == len(self._future):
            return
        self._stored[photo] = _pack(half) if packed is None else packed
        while self.stored_bytes() > self.depth_store_bytes:
            del self._stored[max(self._stored, key=self._next_use)]

    def stored_bytes(self) -> int:
        """Host memory of the kept depth buffers (compressed), bytes."""
        return sum(len(b) for b in self._stored.values())

    def _forget_unexpected(self) -> None:
        """Drop kept depths that no expected call will upload."""
        for p in [p for p in self._stored if self._next_use(p) == len(self._future)]:
            del self._stored[p]

    def put(self, photo: int, rgb: np.ndarray, depth: np.ndarray) -> bool:
        """Upload ``photo`` from what the caller already has (its photo as ``load_photo``
        gives it, its depth buffer as ``load_depth`` does) into a free layer, so that
        ``ensure`` need not load it: e.g. the depth the visibility pass rendered, so no
        photo's depth is rendered twice (before any ``expect``, the depth is also held as
        ``keep`` holds one, for an upload after an eviction). False (nothing done) when no
        layer is free; a resident photo is uploaded again into its own layer."""
        photo = int(photo)
        layer = self._layer_of.get(photo)
        if layer is None:
            free = self._free_layers()
            if not free:
                return False
            layer = free[0]
        half = self._write(photo, layer, rgb, depth)
        self._layer_of[photo] = layer
        self._layer_of.move_to_end(photo)
        if not self._future:  # before a pass plans its order: it may be evicted, then needed
            self._hold(photo, half)
        return True

    def keep(self, photo: int, depth: np.ndarray) -> bool:
        """Keep ``photo``'s depth buffer (as ``load_depth`` gives it) in host memory for
        its next upload, e.g. the depth the visibility pass rendered for a photo that found
        no free layer. Within ``depth_store_bytes`` the latest kept win; a later
        ``expect`` drops the ones no expected call uploads. True when kept."""
        photo = int(photo)
        if photo in self._layer_of or self.depth_store_bytes <= 0:
            return False  # (before the float16 conversion: 0.05 s of a 12 MP buffer)
        return self._hold(photo, _half(depth))

    def _hold(self, photo: int, half: np.ndarray) -> bool:
        """Keep a depth before the order is known (``keep``, ``put``): the latest held win."""
        if self.depth_store_bytes <= 0:
            return False
        packed = _pack(half)
        if len(packed) > self.depth_store_bytes:
            return False
        self._stored.pop(photo, None)
        self._stored[photo] = packed
        while self.stored_bytes() > self.depth_store_bytes:
            del self._stored[next(iter(self._stored))]
        return True

    def _free_layers(self) -> list[int]:
        """The layers no photo holds, ascending."""
        return sorted(set(range(self.capacity)) - set(self._layer_of.values()))

    def _upload(self, photo: int, layer: int, loading: Future | None = None) -> None:
        """Load (or take from ``loading``, its ``_load_ahead``) and upload ``photo``."""
        rgba, packed_ahead, depth_ahead = ((_rgba(self._load_photo(photo)), None, None)
                                           if loading is None else loading.result())
        packed = self._stored.pop(photo, None)
        if packed is None:
            depth = self._load_depth(photo)
        else:  # expanded ahead unless the store holds another depth for it since
            depth = (depth_ahead if packed is packed_ahead and depth_ahead is not None
                     else _unpack(packed, self.cameras[photo].intrinsics.size))
            self.depths_reused += 1
        self._keep_depth(photo, self._write(photo, layer, rgba, depth), packed)

    def _write(self, photo: int, layer: int, rgb: np.ndarray, depth: np.ndarray
               ) -> np.ndarray:
        """Upload ``rgb`` and ``depth`` into ``layer``; returns the float16 depth written."""
        cam = self.cameras[photo]
        w, h = cam.intrinsics.size
        rgba = _rgba(rgb)
        self.photos.write(rgba, viewport=(0, 0, layer, w, h, 1))
        del rgba
        half = _half(depth)
        self.depths.write(half, viewport=(0, 0, layer, w, h, 1))
        self.uploads += 1
        return half

    def invalidate(self, photos) -> None:
        """Forget the layers of ``photos`` (their pose, hence their depth buffer, changed):
        the next ``ensure`` uploads them again."""
        for p in photos:
            self._layer_of.pop(int(p), None)
            self._stored.pop(int(p), None)
            loading = self._prefetched.pop(int(p), None)
            if loading is not None:  # loaded ahead from what it was
                loading.cancel()

    def nbytes(self) -> int:
        """Memory of the two array textures (RGBA8 + R16F per layer), bytes."""
        return self.capacity * self.width * self.height * BYTES_PER_TEXEL

    def can_add(self, photos: set[int]) -> bool:
        """Whether ``photos`` can become resident without evicting what a batch uses."""
        return len(set(self._layer_of) | photos) <= self.capacity

    def release(self) -> None:
        self._prefetch([])
        self._stored.clear()
        self.photos.release()
        self.depths.release()
        self.gl.drop_released()
