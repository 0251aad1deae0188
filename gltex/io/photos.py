"""Reading photos: one header check, one pixel conversion, clear errors, a decode cache.

Every reader of photos in gltex goes through this module, so every command refuses the same
files with the same message:

* **Pixel limit.** A photo (or a camera that would be rendered at that size) larger than
  ``max_image_pixels()`` is refused from its header, before anything is decoded: this stops
  decompression bombs (a PNG whose header claims 60000 x 60000). The limit is 100 MP, or the
  environment variable ``GLTEX_MAX_IMAGE_MP`` (megapixels), or the ``max_pixels`` argument.
  PIL's own bomb limit is not used: gltex opens files through PIL's format plugins without it,
  so the one limit here is the one that applies.
* **Size.** A photo whose stored size differs from its camera's is refused: the calibration
  would not apply to it.
* **Pixels as stored.** Photos are decoded as (H, W, 3) uint8 RGB, row 0 at the top, in the
  order the file *stores* them. An EXIF Orientation tag is ignored, as COLMAP does (its
  cameras and keypoints are in stored pixels); ``PhotoInfo.notes`` says so.
* **Conversion to 8-bit RGB** (the same pixels as OpenCV's ``cv2.imread(path,
  IMREAD_COLOR | IMREAD_IGNORE_ORIENTATION)``, BGR aside): grey (L, 1, I;16) is copied to R, G
  and B; 16-bit samples keep their high byte (``v >> 8``); palette photos are expanded; an
  alpha channel is ignored (the RGB is used everywhere); CMYK becomes R = (255 - C)(255 - K)
  / 255 rounded, and likewise G from M and B from Y (Pillow's formula; OpenCV divides by 256
  and differs by at most one level). 32-bit integer or float photos (modes I, F) are refused.
"""

from __future__ import annotations

import math
import os
import struct
import threading
from collections import OrderedDict
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np
from PIL import Image, UnidentifiedImageError

from gltex.errors import InputError

ENV_MAX_MP = "GLTEX_MAX_IMAGE_MP"
DEFAULT_MAX_PIXELS = 100_000_000
EXIF_ORIENTATION = 0x0112
_ORIENTATIONS = {2: "mirrored left-right", 3: "rotated 180 degrees",
                 4: "mirrored top-bottom", 5: "transposed",
                 6: "rotated 90 degrees clockwise", 7: "transversed",
                 8: "rotated 90 degrees counter-clockwise"}
_REFUSED_MODES = {"I": "32-bit integer", "F": "32-bit float"}


def max_image_pixels() -> int:
    """The largest photo accepted, in pixels: $GLTEX_MAX_IMAGE_MP megapixels, else 100 MP."""
    text = os.environ.get(ENV_MAX_MP, "").strip()
    if not text:
        return DEFAULT_MAX_PIXELS
    try:
        mp = float(text)
    except ValueError:
        mp = math.nan
    if not (math.isfinite(mp) and mp > 0):
        raise InputError(f"environment variable {ENV_MAX_MP} must be a positive number of "
                         f"megapixels, got {text!r}")
    return int(mp * 1e6)


def _limit(max_pixels: int | None) -> int:
    return max_image_pixels() if max_pixels is None else int(max_pixels)


def check_pixel_count(width: int, height: int, what: str, path, max_pixels: int | None = None
                      ) -> None:
    """InputError when width x height is over the limit (``what``: "image", "camera ...")."""
    limit = _limit(max_pixels)
    if width * height > limit:
        raise InputError(f"{what} is {width}x{height} = {width * height / 1e6:.1f} MP, more than "
                         f"the allowed {limit / 1e6:.1f} MP (a decompression bomb? set "
                         f"{ENV_MAX_MP} to raise the limit)", path)


@contextmanager
def _opened(path: Path) -> Iterator[Image.Image]:
    """The photo opened lazily (header parsed, pixels not decoded) by PIL's format plugins,
    as ``Image.open`` does but without PIL's own decompression-bomb limit (module docstring).
    Unreadable files are an InputError naming the file."""
    if not path.is_file():
        raise InputError("photo not found" if not path.exists() else "photo is not a file",
                         path)
    try:
        with open(path, "rb") as fp:
            prefix = fp.read(16)
            im = None
            for loader in (Image.preinit, Image.init):
                loader()
                for fmt in list(Image.ID):
                    factory, accept = Image.OPEN[fmt]
                    result = not accept or accept(prefix)
                    if not result or isinstance(result, str):  # a str: a warning, skipped
                        continue
                    fp.seek(0)
                    try:
                        im = factory(fp, str(path))
                        break
                    except (SyntaxError, IndexError, TypeError, struct.error):
                        continue  # as Image.open: not this format
                if im is not None:
                    break
            if im is None:
                raise UnidentifiedImageError("cannot identify image file")
            with im:
                yield im
    except InputError:
        raise
    except (UnidentifiedImageError, OSError, EOFError, SyntaxError, ValueError) as err:
        raise InputError(f"not a readable image ({err})", path) from err


@dataclass(frozen=True)
class PhotoInfo:
    """What a photo's header says. size: (width, height) of the stored pixels; mode: PIL's
    mode (L, RGB, RGBA, CMYK, I;16, ...); bits: bits per sample (8 or 16); orientation: the
    EXIF Orientation tag (1..8) or None."""

    path: Path
    size: tuple[int, int]
    mode: str
    bits: int
    orientation: int | None
    has_transparency: bool = False

    def notes(self) -> list[str]:
        """What decoding does to this photo beyond reading 8-bit RGB, one phrase each."""
        out = []
        if self.mode in ("L", "1", "LA", "I;16", "I;16B", "I;16L", "I;16N"):
            out.append("grey photo copied to R, G and B")
        elif self.mode == "CMYK":
            out.append("CMYK photo converted to RGB (R = (255-C)(255-K)/255, ...)")
        elif self.mode in ("P", "PA"):
            out.append("palette photo expanded to RGB")
        if self.bits == 16:
            out.append("16-bit samples reduced to 8 bits (high byte, as OpenCV's imread)")
        if self.mode in ("RGBA", "LA", "PA", "La", "RGBa") or (
                self.mode == "P" and self.has_transparency):
            out.append("alpha channel ignored (its RGB is used everywhere, as COLMAP does)")
        if self.orientation not in (None, 1):
            w, h = self.size
            how = _ORIENTATIONS.get(self.orientation, "of unknown meaning")
            out.append(f"EXIF Orientation {self.orientation} ({how}) ignored: the stored "
                       f"{w}x{h} pixels are used, as COLMAP does")
        return out


def _bits(im: Image.Image) -> int:
    if im.mode.startswith("I;16"):
        return 16
    rawmode = im.tile[0][3] if im.tile and len(im.tile[0]) > 3 else ""
    rawmode = rawmode if isinstance(rawmode, str) else (rawmode[0] if rawmode else "")
    return 16 if ";16" in str(rawmode) else 8  # e.g. PNG "RGB;16B": PIL keeps the high byte


def _orientation(im: Image.Image) -> int | None:
    try:
        value = im.getexif().get(EXIF_ORIENTATION)
    except Exception:  # a corrupt EXIF block does not make the pixels unusable
        return None
    return int(value) if isinstance(value, int) else None


def _info(im: Image.Image, path: Path) -> PhotoInfo:
    return PhotoInfo(path, tuple(im.size), im.mode, _bits(im), _orientation(im),
                     has_transparency="transparency" in im.info)


def photo_size(path: str | Path) -> tuple[int, int]:
    """(width, height) read from the file header, without decoding the pixels and without
    the pixel limit (a header is small whatever it claims; ``check_photo`` applies it)."""
    path = Path(path)
    with _opened(path) as im:
        return tuple(im.size)


def _size_problem(info: PhotoInfo, expected: tuple[int, int], whose: str) -> str:
    (w, h), (ew, eh) = info.size, expected
    text = f"image is {w}x{h} but {whose} says {ew}x{eh}"
    if info.orientation in (5, 6, 7, 8) and (h, w) == (ew, eh):
        text += (f" (the file's EXIF Orientation {info.orientation} displays it as {h}x{w}: "
                 "gltex uses the stored pixels, as COLMAP does, so the camera must be of the "
                 "stored size; rotate the pixels or recalibrate)")
    return text


def check_photo(path: str | Path, expected_size: tuple[int, int] | None = None, *,
                max_pixels: int | None = None, whose: str = "its camera") -> PhotoInfo:
    """Read a photo's header and refuse it (InputError naming the file) when it is missing,
    unreadable, over the pixel limit, of a mode gltex does not convert, or of another size
    than ``expected_size`` (width, height). Decodes nothing."""
    path = Path(path)
    with _opened(path) as im:
        return _checked(im, path, expected_size, max_pixels, whose)


def _checked(im: Image.Image, path: Path, expected_size, max_pixels, whose) -> PhotoInfo:
    info = _info(im, path)
    w, h = info.size
    check_pixel_count(w, h, "image", path, max_pixels)
    if info.mode in _REFUSED_MODES:
        raise InputError(f"{_REFUSED_MODES[info.mode]} pixels (mode {info.mode}) are not "
                         "supported: save the photo with 8 or 16 bits per sample", path)
    if expected_size is not None and info.size != tuple(expected_size):
        raise InputError(_size_problem(info, tuple(expected_size), whose), path)
    return info


def to_rgb8(im: Image.Image) -> np.ndarray:
    """(H, W, 3) uint8 RGB of an opened PIL image, by the rules of the module docstring."""
    if im.mode.startswith("I;16"):
        grey = (np.asarray(im).astype(np.uint16) >> 8).astype(np.uint8)
        return np.repeat(grey[:, :, None], 3, axis=2)
    if im.mode in _REFUSED_MODES:
        raise ValueError(f"mode {im.mode} is not converted")
    if im.mode == "RGB":
        return np.asarray(im)
    if im.mode == "P" and "transparency" in im.info:
        im = im.convert("RGBA")  # PIL warns when converting such a palette straight to RGB
    return np.asarray(im.convert("RGB"))


def _is_rgb_jpeg(im: Image.Image) -> bool:
    return im.format == "JPEG" and im.mode == "RGB"


def _decoded_rgb_jpeg(path: Path, im: Image.Image) -> np.ndarray | None:
    """An RGB JPEG (the common photo) decoded by OpenCV: the same pixels as PIL's decoder
    (both libjpeg-turbo, default IDCT and upsampling; the module docstring's rule), in a
    third of the time, as PIL hands its pixels to numpy through a chunked copy (Sceaux's
    2832 x 2128 photos: 0.31 s -> 0.13 s each under load). None when the file does not
    end with the JPEG end-of-image marker (a truncated copy: OpenCV would decode it with
    a grey tail and a warning, PIL refuses it), when OpenCV cannot read it or gives
    another size: PIL then decodes it, or names what is wrong."""
    import cv2

    data = path.read_bytes()
    if not data.rstrip(b"\x00").endswith(b"\xff\xd9"):
        return None
    bgr = cv2.imdecode(np.frombuffer(data, np.uint8),
                       cv2.IMREAD_COLOR | cv2.IMREAD_IGNORE_ORIENTATION)
    if bgr is None or bgr.shape[:2] != (im.height, im.width):
        return None
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def load_photo(path: str | Path, *, expected_size: tuple[int, int] | None = None,
               max_pixels: int | None = None) -> np.ndarray:
    """Decode a photo to (H, W, 3) uint8 RGB (module docstring), checking its header first
    (``check_photo``: pixel limit, mode, ``expected_size``)."""
    path = Path(path)
    try:
        with _opened(path) as im:
            _checked(im, path, expected_size, max_pixels, "its camera")
            rgb = _decoded_rgb_jpeg(path, im) if _is_rgb_jpeg(im) else None
            if rgb is None:
                rgb = to_rgb8(im)
    except InputError:
        raise
    except (OSError, ValueError, SyntaxError, EOFError) as err:
        raise InputError(f"not a readable image ({err})", path) from err
    return np.ascontiguousarray(rgb)


class PhotoCache:
    """Least-recently-used cache of decoded photos bounded in bytes (thread-safe).
    ``max_pixels``: the pixel limit (None: ``max_image_pixels()`` when a photo is read)."""

    def __init__(self, max_bytes: int = 1_500_000_000, max_pixels: int | None = None):
        self.max_bytes = int(max_bytes)
        self.max_pixels = max_pixels
        self._items: OrderedDict[Path, np.ndarray] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()
        self.hits = 0
        self.misses = 0

    def get(self, path: str | Path, expected_size: tuple[int, int] | None = None
            ) -> np.ndarray:
        path = Path(path)
        with self._lock:
            if path in self._items:
                self._items.move_to_end(path)
                self.hits += 1
                return self._items[path]
        rgb = load_photo(path, expected_size=expected_size, max_pixels=self.max_pixels)
        with self._lock:
            self.misses += 1
            self._items[path] = rgb
            self._bytes += rgb.nbytes
            while self._bytes > self.max_bytes and len(self._items) > 1:
                _, old = self._items.popitem(last=False)
                self._bytes -= old.nbytes
        return rgb

    def clear(self) -> None:
        """Drop every decoded photo (the hit and miss counts stay)."""
        with self._lock:
            self._items.clear()
            self._bytes = 0
