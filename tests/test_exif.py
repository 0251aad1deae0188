"""EXIF GPS and focal length, on JPEGs written here with Pillow."""

from __future__ import annotations

from pathlib import Path

import pytest
from PIL import Image
from PIL.TiffImagePlugin import IFDRational as R

from gltex.errors import InputError
from gltex.io.exif import GpsFix, read_exif_focal, read_exif_gps

# 48 deg 46' 44.5" = 48 + 46/60 + 44.5/3600 = 48.7790277...; 2 deg 17' 21.3" = 2.289250
LAT = (R(48, 1), R(46, 1), R(445, 10))
LON = (R(2, 1), R(17, 1), R(213, 10))


def jpeg(path: Path, gps: dict | None = None, exif_ifd: dict | None = None) -> Path:
    exif = Image.Exif()
    if gps is not None:
        exif[0x8825] = gps
    if exif_ifd is not None:
        exif[0x8769] = exif_ifd
    Image.new("RGB", (16, 8), (90, 120, 150)).save(path, exif=exif)
    return path


def test_north_east_above_sea_level(tmp_path):
    p = jpeg(tmp_path / "a.jpg", {1: "N", 2: LAT, 3: "E", 4: LON, 5: b"\x00", 6: R(12345, 100)})
    fix = read_exif_gps(p)
    assert isinstance(fix, GpsFix)
    assert fix.lat_deg == pytest.approx(48.779027777777, abs=1e-10)
    assert fix.lon_deg == pytest.approx(2.289250, abs=1e-10)
    assert fix.alt_m == pytest.approx(123.45)


def test_south_west_below_sea_level(tmp_path):
    p = jpeg(tmp_path / "b.jpg", {1: "S", 2: LAT, 3: "W", 4: LON, 5: b"\x01", 6: R(25, 2)})
    fix = read_exif_gps(p)
    assert fix.lat_deg == pytest.approx(-48.779027777777, abs=1e-10)
    assert fix.lon_deg == pytest.approx(-2.289250, abs=1e-10)
    assert fix.alt_m == pytest.approx(-12.5)


def test_no_altitude_and_no_gps(tmp_path):
    assert read_exif_gps(jpeg(tmp_path / "c.jpg", {1: "N", 2: LAT, 3: "E", 4: LON})).alt_m is None
    assert read_exif_gps(jpeg(tmp_path / "d.jpg")) is None
    assert read_exif_gps(jpeg(tmp_path / "e.jpg", {0: b"\x02\x02\x00\x00"})) is None  # version only
    png = tmp_path / "f.png"
    Image.new("RGB", (4, 4)).save(png)
    assert read_exif_gps(png) is None


def test_missing_or_not_an_image(tmp_path):
    with pytest.raises(InputError, match="not found") as e:
        read_exif_gps(tmp_path / "missing.jpg")
    assert e.value.path == tmp_path / "missing.jpg"
    txt = tmp_path / "notes.jpg"
    txt.write_text("not a jpeg")
    with pytest.raises(InputError, match="not a readable image") as e:
        read_exif_gps(txt)
    assert e.value.path == txt


def test_malformed_gps(tmp_path):
    p = jpeg(tmp_path / "g.jpg", {1: "X", 2: LAT, 3: "E", 4: LON})
    with pytest.raises(InputError, match="GPSLatitudeRef") as e:
        read_exif_gps(p)
    assert e.value.path == p
    p = jpeg(tmp_path / "h.jpg", {1: "N", 2: (R(48, 0), R(0, 1), R(0, 1)), 3: "E", 4: LON})
    with pytest.raises(InputError, match="GPSLatitude"):
        read_exif_gps(p)
    p = jpeg(tmp_path / "i.jpg", {1: "N", 2: (R(91, 1), R(0, 1), R(0, 1)), 3: "E", 4: LON})
    with pytest.raises(InputError, match="out of range"):
        read_exif_gps(p)


def test_focal(tmp_path):
    assert read_exif_focal(jpeg(tmp_path / "j.jpg", exif_ifd={0x920A: R(55, 10), 0xA405: 28})) \
        == (5.5, 28.0)
    assert read_exif_focal(jpeg(tmp_path / "k.jpg")) == (None, None)
