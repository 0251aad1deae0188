"""gltex.io.photos decodes RGB JPEGs with OpenCV (faster than handing PIL's pixels to numpy):
the pixels must be PIL's, the other decoder, for every kind of JPEG a camera writes."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from gltex.io.photos import load_photo, to_rgb8


def _photo(seed: int = 0, size=(301, 203)) -> Image.Image:
    rng = np.random.default_rng(seed)
    w, h = size
    y, x = np.mgrid[0:h, 0:w]
    rgb = np.stack([(x * 255 // w), (y * 255 // h), ((x + y) % 64) * 4], -1)
    rgb = np.clip(rgb + rng.normal(0, 20, rgb.shape), 0, 255).astype(np.uint8)
    return Image.fromarray(rgb)


@pytest.mark.parametrize("kwargs", [
    {"quality": 90, "subsampling": 2},            # 4:2:0, the usual camera JPEG
    {"quality": 95, "subsampling": 0},            # 4:4:4
    {"quality": 75, "subsampling": 1},            # 4:2:2
    {"quality": 85, "progressive": True},
    {"quality": 85, "exif": b"Exif\x00\x00MM\x00*\x00\x00\x00\x08\x00\x01\x01\x12\x00\x03"
                            b"\x00\x00\x00\x01\x00\x06\x00\x00\x00\x00\x00\x00"},  # rotated
], ids=["420", "444", "422", "progressive", "exif-orientation-6"])
def test_rgb_jpeg_pixels_are_pils(tmp_path, kwargs):
    path = tmp_path / "photo.jpg"
    _photo().save(path, "JPEG", **kwargs)
    got = load_photo(path)
    with Image.open(path) as im:
        assert im.mode == "RGB"
        want = np.asarray(to_rgb8(im))            # PIL's decoder, stored orientation
    assert got.shape == want.shape == (203, 301, 3)
    assert got.dtype == np.uint8 and got.flags.c_contiguous
    np.testing.assert_array_equal(got, want)


def test_grey_jpeg_goes_through_pil_and_is_copied_to_rgb(tmp_path):
    path = tmp_path / "grey.jpg"
    _photo().convert("L").save(path, "JPEG", quality=90)
    got = load_photo(path)
    with Image.open(path) as im:
        grey = np.asarray(im)
    np.testing.assert_array_equal(got, np.repeat(grey[:, :, None], 3, axis=2))


def test_a_truncated_jpeg_is_refused_with_its_name(tmp_path):
    """A photo cut short (an interrupted copy): OpenCV would decode it with a grey tail;
    load_photo refuses it, naming the file, as PIL does."""
    from gltex.errors import InputError

    path = tmp_path / "IMG_0005.jpg"
    _photo().save(path, "JPEG", quality=90)
    path.write_bytes(path.read_bytes()[: path.stat().st_size * 2 // 5])
    with pytest.raises(InputError, match="IMG_0005.jpg"):
        load_photo(path)
