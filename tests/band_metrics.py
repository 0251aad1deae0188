"""The band PSNR the multi-band tests assert (issue 20's line: per band, after gain)."""

from __future__ import annotations

import numpy as np


def band_psnr_after_gain(pairs: list[tuple[np.ndarray, np.ndarray]]) -> tuple[float, float, int]:
    """(gain, PSNR dB, texels) of one band over (resampled, ground truth) value pairs in
    0..1: the least-squares gain from resampled to truth applied, then PSNR at peak 1."""
    x = np.concatenate([a for a, _ in pairs])
    y = np.concatenate([b for _, b in pairs])
    gain = float((x @ y) / (x @ x))
    return gain, float(10 * np.log10(1.0 / np.mean((gain * x - y) ** 2))), len(x)
