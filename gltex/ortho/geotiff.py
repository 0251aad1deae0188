"""Orthophoto and DSM files: GeoTIFF (rasterio), PNG + world file, sidecar JSON.

Every file is written under a temporary name and renamed into place (gltex.io.atomic).

GeoTIFF transform: the grid's affine (gltex.ortho.plane.OrthoGrid.affine): pixel (col,
row) edges map to plane (u, v) = (u0 + col * gsd, v0 - row * gsd), so the pixel size is
the GSD. For a nadir grid (u, v) are world X, Y and ``crs`` (e.g. "EPSG:2154") is written
into the GeoTIFF; for any other plane (a façade) the GeoTIFF holds the plane's local
(u, v) metres and the sidecar JSON gives the plane frame and ``world_from_plane`` (4 x 4,
world = M @ (u, v, h, 1)); its CRS is then the CRS of the world those coordinates are in.

World file (.pgw): six lines A, D, B, E, C, F with C, F the *centre* of the top-left
pixel (the ESRI convention), i.e. u0 + gsd / 2 and v0 - gsd / 2.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from gltex.errors import InputError
from gltex.io.atomic import atomic_output, atomic_write_bytes, atomic_write_text
from gltex.ortho.plane import OrthoGrid


def check_crs(crs: str | None):
    """A rasterio CRS from "EPSG:N" (or any string rasterio accepts), None for None."""
    if crs is None:
        return None
    from rasterio.crs import CRS
    from rasterio.errors import CRSError

    try:
        return CRS.from_user_input(crs)
    except CRSError as err:
        raise InputError(f"--crs {crs!r} is not a CRS rasterio knows ({err})") from err


def write_geotiff(path, bands: np.ndarray, grid: OrthoGrid, *, crs: str | None = None,
                  nodata=None, compress: str | None = "deflate",
                  band_names: tuple[str, ...] = ()) -> Path:
    """Write ``bands`` (count, rows, cols) uint8 or float32 as a tiled GeoTIFF with the
    grid's transform (and ``crs`` when given)."""
    import rasterio
    from rasterio.transform import Affine

    bands = np.asarray(bands)
    if bands.ndim == 2:
        bands = bands[None]
    if bands.shape[1:] != grid.shape:
        raise InputError(f"raster is {bands.shape[1:]} but the grid is {grid.shape}")
    profile = dict(driver="GTiff", width=grid.width, height=grid.height, count=bands.shape[0],
                   dtype=bands.dtype.name, transform=Affine(*grid.affine),
                   crs=check_crs(crs), nodata=nodata, tiled=grid.width >= 256
                   and grid.height >= 256, blockxsize=256, blockysize=256, BIGTIFF="IF_SAFER")
    if compress:
        profile.update(compress=compress, predictor=2 if bands.dtype == np.uint8 else 3,
                       zlevel=1)
    if bands.shape[0] == 4 and bands.dtype == np.uint8:
        profile.update(photometric="RGB", alpha="YES")
    path = Path(path)
    with atomic_output(path, suffix=".tif") as tmp:
        with rasterio.open(tmp, "w", **profile) as dst:
            dst.write(bands)
            for i, name in enumerate(band_names[:bands.shape[0]]):
                dst.set_band_description(i + 1, name)
    return path


def world_file_text(grid: OrthoGrid) -> str:
    """The six lines of an ESRI world file for the grid (see the module docstring)."""
    a, b, c, d, e, f = grid.affine
    lines = [a, d, b, e, c + 0.5 * a + 0.5 * b, f + 0.5 * d + 0.5 * e]
    return "".join(f"{x:.10f}\n" for x in lines)


def write_png_with_world(path, rgba: np.ndarray, grid: OrthoGrid) -> tuple[Path, Path]:
    """RGBA PNG (alpha 0 = marked cell) and its world file (same stem, .pgw)."""
    path = Path(path)
    if rgba.shape[:2] != grid.shape:
        raise InputError(f"image is {rgba.shape[:2]} but the grid is {grid.shape}")
    ok, buf = cv2.imencode(".png", cv2.cvtColor(rgba, cv2.COLOR_RGBA2BGRA),
                           [cv2.IMWRITE_PNG_COMPRESSION, 1])
    if not ok:
        raise InputError("PNG encoding failed", path)
    atomic_write_bytes(path, buf.tobytes())
    world = path.with_suffix(".pgw")
    atomic_write_text(world, world_file_text(grid))
    return path, world
