"""Deterministic procedural noise for the sample textures (numpy + cv2 only)."""

from __future__ import annotations

import cv2
import numpy as np


def hash01(*ints, seed: int = 0) -> np.ndarray:
    """Integer lattice coordinates (broadcast arrays) -> uniform floats in [0, 1).

    A multiply-xorshift integer hash on uint32: the same cell gives the same value on every
    machine, independent of how much of the lattice is evaluated.
    """
    h = np.uint32((seed * 0x9E3779B1 + 0x7F4A7C15) & 0xFFFFFFFF)
    primes = (0x8DA6B343, 0xD8163841, 0xCB1AB31F, 0x165667B1)
    with np.errstate(over="ignore"):
        for k, a in enumerate(ints):
            a = np.asarray(a).astype(np.int64).astype(np.uint32)
            h = h ^ (a * np.uint32(primes[k % 4]))
            h = (h ^ (h >> np.uint32(15))) * np.uint32(0x2C1B3C6D)
            h = (h ^ (h >> np.uint32(12))) * np.uint32(0x297A2D39)
            h = h ^ (h >> np.uint32(15))
    return (np.asarray(h, np.uint32) >> np.uint32(8)).astype(np.float32) / np.float32(1 << 24)


def value_noise(shape, cell_px: float, rng: np.random.Generator) -> np.ndarray:
    """(h, w) float32 smooth noise in about [-1, 1] with features ~``cell_px`` texels."""
    h, w = int(shape[0]), int(shape[1])
    gh = max(2, int(np.ceil(h / cell_px)) + 2)
    gw = max(2, int(np.ceil(w / cell_px)) + 2)
    grid = rng.uniform(-1.0, 1.0, (gh, gw)).astype(np.float32)
    big = cv2.resize(grid, (int(round(gw * cell_px)), int(round(gh * cell_px))),
                     interpolation=cv2.INTER_CUBIC)
    big = np.pad(big, ((0, max(0, h - big.shape[0])), (0, max(0, w - big.shape[1]))),
                 mode="edge")
    return np.ascontiguousarray(big[:h, :w])


def fbm(shape, cell_px: float, rng: np.random.Generator, octaves: int = 4,
        gain: float = 0.5) -> np.ndarray:
    """Fractal sum of ``value_noise`` octaves, features from ``cell_px`` down; ~[-1, 1].

    Evaluated at a reduced resolution (finest octave >= 4 samples per feature) and
    upsampled once, so low-frequency noise on big textures stays cheap.
    """
    h, w = int(shape[0]), int(shape[1])
    cells = [cell_px / 2 ** k for k in range(octaves) if cell_px / 2 ** k >= 1.0] or [1.0]
    step = max(1.0, cells[-1] / 4.0)
    sh = (max(2, int(np.ceil(h / step))), max(2, int(np.ceil(w / step))))
    out = np.zeros(sh, np.float32)
    amp, total = 1.0, 0.0
    for cell in cells:
        out += np.float32(amp) * value_noise(sh, cell / step, rng)
        total += amp
        amp *= gain
    out /= np.float32(max(total, 1e-6))
    if sh != (h, w):
        out = cv2.resize(out, (int(round(sh[1] * step)), int(round(sh[0] * step))),
                         interpolation=cv2.INTER_LINEAR)
        out = np.pad(out, ((0, max(0, h - out.shape[0])), (0, max(0, w - out.shape[1]))),
                     mode="edge")[:h, :w]
    return np.ascontiguousarray(out)


def grain(shape, rng: np.random.Generator, amount: float) -> np.ndarray:
    """Per-texel white noise, (h, w) float32, standard deviation ``amount``."""
    return rng.normal(0.0, amount, shape).astype(np.float32)


def smooth_step(edge0, edge1, x):
    t = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)
