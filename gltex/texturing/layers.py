"""Photos and their depth buffers resident on the GPU as layers of two array textures.

``PhotoLayers`` holds up to ``capacity`` photos (RGBA8) and their metric depth buffers
(R16F: half floats, 11 significant bits, a relative error of at most 2.4e-4, forty times
below the resampling shader's 1 % shadow-test tolerance) as layers of one
``sampler2DArray`` each, sized to the largest photo. It evicts the least recently used
layers when a pass needs photos that are not resident. Memory: ``capacity * W * H *
BYTES_PER_TEXEL`` bytes of GPU memory (host memory on llvmpipe); ``layers_for_budget``
picks the capacity.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Callable, Sequence

import cv2
import moderngl
import numpy as np

from gltex.camera import Camera
from gltex.errors import GltexError
from gltex.gl.context import GLContext

MAX_LAYERS = 32  # the candidate mask is a 32-bit uint per triangle
BYTES_PER_TEXEL = 4 + 2  # RGBA8 photo + R16F depth


def layers_for_budget(width: int, height: int, budget_bytes: int, n_photos: int) -> int:
    """How many photo layers fit ``budget_bytes`` (RGBA8 + R16F per photo), at least 1."""
    per_layer = width * height * BYTES_PER_TEXEL
    return int(max(1, min(MAX_LAYERS, n_photos, budget_bytes // per_layer)))


class PhotoLayers:
    """GPU-resident photos + depth buffers, indexed by photo index, LRU-evicted.

    load_photo(i) -> (H, W, 3) uint8 RGB, or (H, W, 4) RGBA whose alpha is a per-pixel
    weight (255 = full; the resampling shader multiplies it into the sample's weight);
    load_depth(i) -> (H, W) float32 metric depth of the distorted photo (0 = nothing),
    both called only for photos not resident.
    """

    def __init__(self, gl: GLContext, cameras: Sequence[Camera], capacity: int,
                 load_photo: Callable[[int], np.ndarray],
                 load_depth: Callable[[int], np.ndarray]):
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

    def resident(self) -> dict[int, int]:
        return dict(self._layer_of)

    def ensure(self, photos: Sequence[int]) -> dict[int, int]:
        """Make ``photos`` resident (evicting others); returns photo -> layer for them."""
        photos = list(dict.fromkeys(int(p) for p in photos))
        if len(photos) > self.capacity:
            raise GltexError(f"{len(photos)} photos needed at once, capacity {self.capacity}")
        for p in photos:
            if p in self._layer_of:
                self._layer_of.move_to_end(p)
        missing = [p for p in photos if p not in self._layer_of]
        free = self._free_layers()
        for p in missing:
            if free:
                layer = free.pop(0)
            else:
                victim = next(q for q in self._layer_of if q not in photos)
                layer = self._layer_of.pop(victim)
            self._upload(p, layer)
            self._layer_of[p] = layer
        return {p: self._layer_of[p] for p in photos}

    def put(self, photo: int, rgb: np.ndarray, depth: np.ndarray) -> bool:
        """Upload ``photo`` from what the caller already has (its photo as ``load_photo``
        gives it, its depth buffer as ``load_depth`` does) into a free layer, so that
        ``ensure`` need not load it: e.g. the depth the visibility pass rendered, so no
        photo's depth is rendered twice. False (nothing done) when no layer is free; a
        resident photo is uploaded again into its own layer."""
        photo = int(photo)
        layer = self._layer_of.get(photo)
        if layer is None:
            free = self._free_layers()
            if not free:
                return False
            layer = free[0]
        self._write(photo, layer, rgb, depth)
        self._layer_of[photo] = layer
        self._layer_of.move_to_end(photo)
        return True

    def _free_layers(self) -> list[int]:
        """The layers no photo holds, ascending."""
        return sorted(set(range(self.capacity)) - set(self._layer_of.values()))

    def _upload(self, photo: int, layer: int) -> None:
        self._write(photo, layer, self._load_photo(photo), self._load_depth(photo))

    def _write(self, photo: int, layer: int, rgb: np.ndarray, depth: np.ndarray) -> None:
        cam = self.cameras[photo]
        w, h = cam.intrinsics.size
        if rgb.shape[2] == 4:
            rgba = np.ascontiguousarray(rgb, dtype=np.uint8)
        else:  # alpha 255; cv2's SIMD copy, several times numpy's strided one
            rgba = cv2.cvtColor(np.ascontiguousarray(rgb, dtype=np.uint8), cv2.COLOR_RGB2RGBA)
        self.photos.write(rgba, viewport=(0, 0, layer, w, h, 1))
        del rgba
        # half floats: 0 (nothing) stays 0; a depth beyond 65 km becomes inf, which hides
        # nothing (the shadow test is z > d (1 + rel) + abs)
        with np.errstate(over="ignore"):
            half = np.asarray(depth, np.float32).astype(np.float16)
        self.depths.write(half, viewport=(0, 0, layer, w, h, 1))
        self.uploads += 1

    def invalidate(self, photos) -> None:
        """Forget the layers of ``photos`` (their pose, hence their depth buffer, changed):
        the next ``ensure`` uploads them again."""
        for p in photos:
            self._layer_of.pop(int(p), None)

    def nbytes(self) -> int:
        """Memory of the two array textures (RGBA8 + R16F per layer), bytes."""
        return self.capacity * self.width * self.height * BYTES_PER_TEXEL

    def can_add(self, photos: set[int]) -> bool:
        """Whether ``photos`` can become resident without evicting what a batch uses."""
        return len(set(self._layer_of) | photos) <= self.capacity

    def release(self) -> None:
        self.photos.release()
        self.depths.release()
        self.gl.drop_released()
