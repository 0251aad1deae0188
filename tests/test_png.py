"""gltex.export.png: banded, parallel, incremental PNG encoder.

References are independent decoders (PIL, OpenCV/libpng) and plain zlib."""

from __future__ import annotations

import io
import struct
import threading
import zlib

import numpy as np
import pytest
from PIL import Image

from gltex.export import atomic
from gltex.export import png

try:  # a second, independent decoder (libpng); PIL alone is used where it is missing
    import cv2
except ImportError:  # pragma: no cover
    cv2 = None


@pytest.fixture(autouse=True)
def fresh_cache():
    limit = png.cache_limit()
    png.clear_cache()
    png.reset_stats()
    yield
    png.set_cache_limit(limit)
    png.clear_cache()


def decode_pil(data: bytes) -> np.ndarray:
    im = Image.open(io.BytesIO(data))
    im.load()
    return np.asarray(im)


def decode_cv2(data: bytes) -> np.ndarray:
    out = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    assert out is not None, "OpenCV could not decode the PNG"
    if out.ndim == 3:
        out = out[..., [2, 1, 0, 3]] if out.shape[2] == 4 else out[..., ::-1]
    return out


def assert_decodes_to(data: bytes, image: np.ndarray) -> None:
    expect = image if image.ndim == 2 or image.shape[2] > 1 else image[:, :, 0]
    a = decode_pil(data)
    assert a.shape == expect.shape and a.dtype == np.uint8
    np.testing.assert_array_equal(a, expect)
    if cv2 is None:  # pragma: no cover
        return
    b = decode_cv2(data)
    if expect.ndim == 3 and expect.shape[2] == 2:  # OpenCV expands grey+alpha to RGBA
        assert (b[..., 0] == b[..., 1]).all() and (b[..., 0] == b[..., 2]).all()
        b = b[..., [0, 3]]
    assert b.shape == expect.shape
    np.testing.assert_array_equal(b, expect)


def chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    """(type, data) of every chunk, checking the signature, lengths and CRCs."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    out, i = [], 8
    while i < len(data):
        (n,) = struct.unpack(">I", data[i:i + 4])
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        (crc,) = struct.unpack(">I", data[i + 8 + n:i + 12 + n])
        assert crc == zlib.crc32(kind + body)
        out.append((kind, body))
        i += 12 + n
    assert i == len(data)
    return out


def random_image(h, w, c=4, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, c), dtype=np.uint8)


def smooth_image(h, w, c=4, seed=0):
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    rng = np.random.default_rng(seed)
    chans = [127 + 120 * np.sin(x / (7 + 3 * k) + y / (11 + 5 * k)) for k in range(c)]
    img = np.stack(chans, -1) + rng.normal(0, 3, (h, w, c))
    return np.clip(img, 0, 255).astype(np.uint8)


# ------------------------------------------------------------------------- format
B = 16  # a small band height so band edges are cheap to test


@pytest.mark.parametrize("c", [4, 3])
@pytest.mark.parametrize("shape", [(1, 1), (1, 37), (53, 1), (7, 5), (31, 29), (B, 9),
                                   (B - 1, 9), (B + 1, 9), (3 * B, 13), (3 * B - 1, 13),
                                   (3 * B + 1, 13), (101, 67)])
@pytest.mark.parametrize("content", ["random", "smooth", "zero"])
def test_decodes_exactly(shape, c, content):
    h, w = shape
    image = {"random": random_image, "smooth": smooth_image,
             "zero": lambda h, w, c: np.zeros((h, w, c), np.uint8)}[content](h, w, c)
    for kwargs in ({"band_rows": B}, {}):
        data = png.encode_png(image, **kwargs)
        assert_decodes_to(data, image)
        kinds = [k for k, _ in chunks(data)]
        assert kinds[0] == b"IHDR" and kinds[-1] == b"IEND"
        assert set(kinds[1:-1]) == {b"IDAT"}
        ihdr = dict(chunks(data))[b"IHDR"]
        assert struct.unpack(">IIBBBBB", ihdr) == (w, h, 8, 6 if c == 4 else 2, 0, 0, 0)


@pytest.mark.parametrize("c", [1, 2])
def test_grey_and_grey_alpha(c):
    image = smooth_image(40, 23, c)
    assert_decodes_to(png.encode_png(image, band_rows=B), image)
    assert_decodes_to(png.encode_png(image[:, :, 0]), image[:, :, 0])


def test_default_band_height_edges():
    w = 300  # 1200-byte rows: default bands are band_rows_for(w, 4) rows
    band = png.band_rows_for(w, 4)
    assert band >= png.BAND_ROWS
    for h in (band - 1, band, band + 1, 2 * band, 2 * band + 1):
        image = random_image(h, w, seed=h)
        assert_decodes_to(png.encode_png(image), image)


def test_non_contiguous_and_bad_inputs():
    base = random_image(40, 60, seed=3)
    view = base[::2, ::3]
    assert not view.flags.c_contiguous
    assert_decodes_to(png.encode_png(view, band_rows=7), view)
    with pytest.raises(ValueError):
        png.encode_png(base.astype(np.float32))
    with pytest.raises(ValueError):
        png.encode_png(np.zeros((4, 4, 5), np.uint8))
    with pytest.raises(ValueError):
        png.encode_png(np.zeros((0, 4, 4), np.uint8))


def test_zlib_stream_is_valid():
    """The IDATs concatenate into one zlib stream that zlib itself inflates (checks Adler)."""
    image = random_image(5 * B + 3, 17, seed=5)
    data = png.encode_png(image, band_rows=B)
    stream = b"".join(body for kind, body in chunks(data) if kind == b"IDAT")
    raw = zlib.decompress(stream)  # verifies the header and the combined Adler-32
    assert len(raw) == image.shape[0] * (1 + image.shape[1] * 4)
    d = zlib.decompressobj()
    assert d.decompress(stream) == raw and d.eof and d.unused_data == b""


def test_segments_concatenate():
    """Full-flushed raw-deflate segments + an empty final block form one deflate stream."""
    rng = np.random.default_rng(1)
    parts = [rng.integers(0, 8, n, dtype=np.uint8).tobytes() for n in (1, 1000, 70000, 3)]
    segs = []
    for p in parts:
        c = zlib.compressobj(1, zlib.DEFLATED, -15)
        segs.append(c.compress(p) + c.flush(zlib.Z_FULL_FLUSH))
    final = zlib.compressobj(1, zlib.DEFLATED, -15).flush(zlib.Z_FINISH)
    assert final == png._FINAL_BLOCK
    d = zlib.decompressobj(-15)
    assert d.decompress(b"".join(segs) + final) == b"".join(parts) and d.eof


def test_adler32_combine():
    rng = np.random.default_rng(2)
    for n1, n2 in [(0, 0), (0, 5), (5, 0), (1, 1), (100, 65521), (65522, 3), (300000, 200001),
                   (7, 5 * 65521 + 11)]:
        a = rng.integers(0, 256, n1, dtype=np.uint8).tobytes()
        b = rng.integers(0, 256, n2, dtype=np.uint8).tobytes()
        assert png.adler32_combine(zlib.adler32(a), zlib.adler32(b), len(b)) == zlib.adler32(a + b)
    b = b"\xff" * 100000  # sums near the modulus
    assert png.adler32_combine(zlib.adler32(b), zlib.adler32(b), len(b)) == zlib.adler32(b + b)
    # chained over many pieces
    pieces = [rng.integers(0, 256, int(n), dtype=np.uint8).tobytes()
              for n in rng.integers(0, 5000, 40)]
    acc = 1
    for p in pieces:
        acc = png.adler32_combine(acc, zlib.adler32(p), len(p))
    assert acc == zlib.adler32(b"".join(pieces))


def test_size_close_to_pil_level1():
    image = smooth_image(256, 256)
    buf = io.BytesIO()
    Image.fromarray(image, "RGBA").save(buf, format="PNG", compress_level=1)
    assert len(png.encode_png(image)) <= 1.15 * len(buf.getvalue())


# ------------------------------------------------------------------------- reuse
def test_identical_reencode_reuses_every_band():
    image = random_image(10 * B, 40, seed=7)
    first = png.encode_png(image, band_rows=B)
    assert png.stats()["bands_compressed"] == 10 and png.stats()["bands_reused"] == 0
    second = png.encode_png(image.copy(), band_rows=B)
    assert second == first
    assert png.stats()["bands_compressed"] == 10 and png.stats()["bands_reused"] == 10


def test_changed_rows_inside_one_band():
    image = random_image(10 * B, 40, seed=8)
    png.encode_png(image, band_rows=B)
    png.reset_stats()
    new = image.copy()
    new[3 * B + 2:3 * B + 6, 5:9] = 0  # rows inside band 3, not its last row
    data = png.encode_png(new, band_rows=B)
    assert_decodes_to(data, new)
    assert png.stats()["bands_compressed"] == 1 and png.stats()["bands_reused"] == 9
    # the result equals a cold encode of the new image
    png.clear_cache()
    assert png.encode_png(new, band_rows=B) == data


def test_changed_last_row_of_a_band_recompresses_the_next():
    image = random_image(10 * B, 40, seed=9)
    png.encode_png(image, band_rows=B)
    png.reset_stats()
    new = image.copy()
    new[4 * B - 1, 0] ^= 0xFF  # last row of band 3: band 4's first row is filtered against it
    assert_decodes_to(png.encode_png(new, band_rows=B), new)
    assert png.stats()["bands_compressed"] == 2 and png.stats()["bands_reused"] == 8


def test_changed_last_image_row_and_first_row():
    image = random_image(5 * B + 3, 21, seed=10)  # a short last band
    png.encode_png(image, band_rows=B)
    png.reset_stats()
    new = image.copy()
    new[-1] = 255
    assert_decodes_to(png.encode_png(new, band_rows=B), new)
    assert png.stats()["bands_compressed"] == 1 and png.stats()["bands_reused"] == 5
    png.reset_stats()
    new[0, 0, 0] ^= 1
    assert_decodes_to(png.encode_png(new, band_rows=B), new)
    assert png.stats()["bands_compressed"] == 1 and png.stats()["bands_reused"] == 5


def test_reuse_with_default_band_height_and_clusters():
    w = 200
    band = png.band_rows_for(w, 4)
    image = smooth_image(6 * band, w, seed=11)
    png.encode_png(image)
    png.reset_stats()
    new = image.copy()
    new[band + 3:band + 9] = 7             # band 1
    new[4 * band + 1:5 * band - 2] //= 2   # band 4
    assert_decodes_to(png.encode_png(new), new)
    assert png.stats()["bands_compressed"] == 2 and png.stats()["bands_reused"] == 4


def test_key_separates_width_channels_and_level():
    """Bands with the same bytes but another layout or level are not mixed up."""
    flat = random_image(1, 8 * 24 * 4, 1, seed=12).reshape(-1)
    a = flat.reshape(8, 24, 4)
    b = flat.reshape(8, 32, 3)
    c = flat.reshape(16, 12, 4)
    for image in (a, b, c):
        assert_decodes_to(png.encode_png(image, band_rows=8), image)
    assert png.stats()["bands_reused"] == 0
    da = png.encode_png(a, band_rows=8, level=6)
    assert_decodes_to(da, a)
    assert png.stats()["bands_reused"] == 0


def test_identical_bands_within_one_image_share_cache_entries():
    image = np.zeros((8 * B, 30, 4), np.uint8)
    data = png.encode_png(image, band_rows=B, threads=1)
    assert_decodes_to(data, image)
    # band 0 (zero row above it, by definition) and all later bands have the same key
    assert png.stats()["bands_compressed"] == 1 and png.stats()["bands_reused"] == 7


def test_cache_bound_evicts_lru():
    imgs = [random_image(4 * B, 64, seed=20 + i) for i in range(3)]
    png.encode_png(imgs[0], band_rows=B)
    one_image = png.cache_size()
    assert one_image > 0
    png.clear_cache()
    png.set_cache_limit(int(1.5 * one_image))  # room for 6 of the 12 bands
    for im in imgs:
        png.encode_png(im, band_rows=B)
    assert png.cache_size() <= png.cache_limit()
    assert png.stats()["bands_evicted"] >= 4
    png.reset_stats()
    png.encode_png(imgs[2], band_rows=B)  # most recent: still cached
    assert png.stats()["bands_reused"] == 4
    png.reset_stats()
    assert_decodes_to(png.encode_png(imgs[0], band_rows=B), imgs[0])  # oldest: evicted
    assert png.stats()["bands_compressed"] == 4
    png.set_cache_limit(0)  # disabled: nothing kept, nothing reused
    assert png.cache_size() == 0
    png.reset_stats()
    assert_decodes_to(png.encode_png(imgs[1], band_rows=B), imgs[1])
    png.encode_png(imgs[1], band_rows=B)
    assert png.stats()["bands_reused"] == 0 and png.cache_size() == 0


# ------------------------------------------------------------------------- threads
@pytest.mark.parametrize("threads", [1, 2, 5])
def test_thread_count_does_not_change_output(threads):
    image = smooth_image(7 * B + 5, 50, seed=30)
    ref = png.encode_png(image, band_rows=B, threads=1)
    png.clear_cache()
    assert png.encode_png(image, band_rows=B, threads=threads) == ref


def test_env_thread_count(monkeypatch):
    monkeypatch.setenv("GLTEX_PNG_THREADS", "3")
    assert png._thread_count() == 3
    monkeypatch.setenv("GLTEX_PNG_THREADS", "junk")
    assert 1 <= png._thread_count() <= png.MAX_THREADS


def test_concurrent_encodes_from_many_threads():
    images = [smooth_image(3 * B + i, 30 + i, seed=40 + i) if i % 2 else
              random_image(2 * B + i, 25 + i, 3 + i % 2, seed=40 + i) for i in range(12)]
    images.append(images[0].copy())  # a duplicate: shared bands across threads
    results: dict[int, bytes] = {}
    errors: list[BaseException] = []
    barrier = threading.Barrier(len(images))

    def run(i):
        try:
            barrier.wait()
            for _ in range(3):
                results[i] = png.encode_png(images[i], band_rows=B // 2)
        except BaseException as e:  # pragma: no cover - reported below
            errors.append(e)

    ts = [threading.Thread(target=run, args=(i,)) for i in range(len(images))]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert not errors
    for i, im in enumerate(images):
        assert_decodes_to(results[i], im)
    assert results[0] == results[len(images) - 1]


# ------------------------------------------------------------------------- exporters
def test_atomic_encode_png_uses_it():
    image = smooth_image(150, 90)
    data = atomic.encode_png(image)
    assert data == png.encode_png(image)
    assert_decodes_to(data, image)


@pytest.mark.parametrize("compressor", ["isal", "zlib"])
def test_either_deflate_gives_the_same_pixels(monkeypatch, compressor):
    """ISA-L (the default when installed) and zlib (GLTEX_PNG_DEFLATE=zlib) both write
    PNGs that PIL decodes to the input; bands made by one are not reused for the other."""
    if compressor == "isal":
        pytest.importorskip("isal")
        monkeypatch.delenv("GLTEX_PNG_DEFLATE", raising=False)
    else:
        monkeypatch.setenv("GLTEX_PNG_DEFLATE", "zlib")
    assert png.deflate_module().__name__.endswith(compressor + "_zlib" if compressor == "isal"
                                                  else "zlib")
    rng = np.random.default_rng(11)
    image = rng.integers(0, 256, (300, 200, 4), dtype=np.uint8)
    image[:150] = image[:150] // 16  # compressible half
    data = png.encode_png(image, band_rows=16)
    np.testing.assert_array_equal(decode_pil(data), image)
    before = png.stats()["bands_reused"]
    monkeypatch.setenv("GLTEX_PNG_DEFLATE", "zlib" if compressor == "isal" else "isal")
    other = png.encode_png(image, band_rows=16)
    np.testing.assert_array_equal(decode_pil(other), image)
    if png._isal is not None:
        assert png.stats()["bands_reused"] == before  # the other compressor's key
