"""Benchmark gltex.export.png against the old PIL (compress_level=1) texture PNG encoding.

    python tools/bench_png.py [--repeat N] [--size 3505] [--band-rows 32,64,128,256]
                              [--threads N] [--mosaic]

The page is a photo from /tmp/gltex-bench-sample/images/ resized to size x size RGBA (with
--mosaic: a 3x3 mosaic of different photos, closer to a real texture atlas), or a synthetic
smooth+noise image if no photo is there. For each band height it prints the cold encode (empty
band cache), the re-encode after ~25 % of the rows changed in 2 clusters, and an unchanged
re-encode, with times (median of --repeat runs) and sizes next to PIL's, and the ratios.
"""

from __future__ import annotations

import argparse
import io
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from PIL import Image

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from gltex.export import png  # noqa: E402

SAMPLE = Path("/tmp/gltex-bench-sample/images")


def photo_page(size: int, mosaic: bool) -> tuple[np.ndarray, str]:
    photos = sorted(SAMPLE.glob("*.jpg")) + sorted(SAMPLE.glob("*.png")) if SAMPLE.is_dir() else []
    if not photos:
        y, x = np.mgrid[0:size, 0:size].astype(np.float32)
        rng = np.random.default_rng(0)
        rgb = np.stack([128 + 100 * np.sin(x / (40 + 17 * k) + y / (57 + 11 * k))
                        for k in range(3)], -1) + rng.normal(0, 6, (size, size, 3))
        rgb = np.clip(rgb, 0, 255).astype(np.uint8)
        what = "synthetic smooth+noise"
    elif mosaic:
        n = 3
        cell = -(-size // n)
        tiles = [np.asarray(Image.open(photos[i % len(photos)]).convert("RGB")
                            .resize((cell, cell), Image.BICUBIC)) for i in range(n * n)]
        rows = [np.concatenate(tiles[r * n:(r + 1) * n], 1) for r in range(n)]
        rgb = np.concatenate(rows, 0)[:size, :size]
        what = f"3x3 mosaic of {min(len(photos), 9)} photos from {SAMPLE}"
    else:
        rgb = np.asarray(Image.open(photos[0]).convert("RGB").resize((size, size), Image.BICUBIC))
        what = f"{photos[0]} resized"
    alpha = np.full(rgb.shape[:2] + (1,), 255, np.uint8)
    return np.ascontiguousarray(np.concatenate([rgb, alpha], 2)), what


def changed_copy(page: np.ndarray) -> tuple[np.ndarray, int]:
    """~25 % of the rows changed, in 2 clusters (like a re-textured region of the page)."""
    h = page.shape[0]
    out = page.copy()
    n = h // 8
    spans = [(h // 6, h // 6 + n), (h // 2 + h // 7, h // 2 + h // 7 + n)]
    for a, b in spans:
        region = out[a:b, :, :3].astype(np.int16)
        out[a:b, :, :3] = np.clip(region * 0.9 + 12, 0, 255).astype(np.uint8)
    return out, sum(b - a for a, b in spans)


def timed(fn, repeat: int, before=None) -> tuple[float, bytes]:
    times, out = [], b""
    for _ in range(repeat):
        if before is not None:
            before()
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def pil_png(page: np.ndarray) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(page, "RGBA").save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--size", type=int, default=3505)
    ap.add_argument("--band-rows", default="", help="comma list of band heights (default: the "
                    "module's default)")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--mosaic", action="store_true")
    ap.add_argument("--check", action="store_true", help="decode each output with PIL and compare")
    args = ap.parse_args()

    page, what = photo_page(args.size, args.mosaic)
    changed, n_changed = changed_copy(page)
    h, w = page.shape[:2]
    threads = args.threads or png._thread_count()
    print(f"page: {w}x{h} RGBA, {what}; {threads} encoder threads; repeat {args.repeat}")
    print(f"re-encode: {n_changed} of {h} rows ({100 * n_changed / h:.1f} %) changed in 2 clusters")

    t_pil, d_pil = timed(lambda: pil_png(page), args.repeat)
    print(f"\nPIL compress_level=1:   {t_pil:7.3f} s  {len(d_pil) / 1e6:8.2f} MB   (baseline)")
    heights = [int(b) for b in args.band_rows.split(",") if b] or [png.band_rows_for(w, 4)]
    hdr = (f"{'band':>5} {'cold s':>8} {'MB':>7} {'size/PIL':>8} {'PIL/cold':>8} "
           f"{'re-enc s':>8} {'PIL/re':>7} {'cold/re':>7} {'recomp':>9} {'same s':>7}")
    print(hdr)
    for band in heights:
        enc = lambda im: png.encode_png(im, band_rows=band, threads=threads)  # noqa: E731
        t_cold, d_cold = timed(lambda: enc(page), args.repeat, before=png.clear_cache)

        def prime():
            png.clear_cache()
            enc(page)
            png.reset_stats()
        t_re, d_re = timed(lambda: enc(changed), args.repeat, before=prime)
        s = png.stats()
        recomp = f"{s['bands_compressed']}/{s['bands_compressed'] + s['bands_reused']}"  # last run
        t_same, _ = timed(lambda: enc(page), args.repeat)
        print(f"{band:5d} {t_cold:8.3f} {len(d_cold) / 1e6:7.2f} {len(d_cold) / len(d_pil):8.3f} "
              f"{t_pil / t_cold:8.2f} {t_re:8.3f} {t_pil / t_re:7.2f} {t_cold / t_re:7.2f} "
              f"{recomp:>9} {t_same:7.3f}")
        if args.check:
            for data, ref in ((d_cold, page), (d_re, changed)):
                assert np.array_equal(np.asarray(Image.open(io.BytesIO(data))), ref)
    print("\ncold: empty band cache; re-enc: after encoding the original page once; "
          "recomp: bands recompressed/total in re-enc; same: unchanged page again")


if __name__ == "__main__":
    main()
