"""Write an OrthoResult to a folder: the files of ``gltex ortho``.

    orthophoto.tif    RGBA uint8 GeoTIFF (alpha 0 = marked cell, RGB white there)
    orthophoto.png    the same RGBA image, with orthophoto.pgw (world file)
    status.tif        uint8: 0 coloured, 1 no DSM data, 2 seen by no photo (occluded)
    dsm.tif           float32 height h above the plane (nadir: world Z), NaN = no data
    model.glb         the mesh with the orthophoto on the surface it shows (with a mesh)
    orthophoto.json   plane frame, grid, CRS, counts, photos, gains, timings, file names
All are written atomically; the JSON last, so its presence means the set is complete.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gltex.arrays import unique_values
from gltex.export import write_sidecar
from gltex.ortho.geotiff import check_crs, write_geotiff, write_png_with_world
from gltex.ortho.orthophoto import STATUS_NO_DSM, STATUS_OK, STATUS_UNSEEN

FILES = {"orthophoto": "orthophoto.tif", "png": "orthophoto.png", "world_file":
         "orthophoto.pgw", "status": "status.tif", "dsm": "dsm.tif", "model": "model.glb",
         "sidecar": "orthophoto.json"}


def write_products(result, out_dir, *, mesh=None, crs: str | None = None,
                   extra: dict | None = None) -> dict[str, Path]:
    """Write the files above for ``result`` (gltex.ortho.pipeline.OrthoResult)."""
    import time

    t0 = time.perf_counter()
    check_crs(crs)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    grid, ortho, dsm = result.grid, result.ortho, result.dsm
    nadir = bool(np.allclose(grid.normal, (0, 0, 1)) and np.allclose(grid.u_axis, (1, 0, 0)))
    tif_crs = crs if nadir else None
    rgba = ortho.rgba
    paths = {}
    paths["orthophoto"] = write_geotiff(out / FILES["orthophoto"], np.moveaxis(rgba, 2, 0),
                                        grid, crs=tif_crs,
                                        band_names=("red", "green", "blue", "alpha"))
    paths["png"], paths["world_file"] = write_png_with_world(out / FILES["png"], rgba, grid)
    paths["status"] = write_geotiff(out / FILES["status"], ortho.status, grid, crs=tif_crs,
                                    band_names=("status",))
    paths["dsm"] = write_geotiff(out / FILES["dsm"], dsm.height.astype(np.float32), grid,
                                 crs=tif_crs, nodata=float("nan"), band_names=("h",))
    faces = None
    if mesh is not None:
        from gltex.ortho.model import orthophoto_model, write_model

        if result.facade_faces is not None:
            faces = result.facade_faces
        elif dsm.face is not None:
            faces = unique_values(dsm.face[dsm.face >= 0])
        if faces is not None and len(faces):
            model = orthophoto_model(mesh, grid, rgba, faces, origin=result.origin, crs=crs)
            paths["model"] = write_model(model, out / FILES["model"])
    timings = dict(result.timings, write_s=time.perf_counter() - t0)
    info = {
        "format": "gltex-orthophoto", "version": 1,
        "crs": crs, "crs_in_geotiff": tif_crs is not None,
        "frame": ("nadir: GeoTIFF (u, v) are world X, Y in the CRS; h is world Z" if nadir
                  else "local plane frame: GeoTIFF (u, v) are metres on the plane; "
                       "world = world_from_plane @ (u, v, h, 1) in the CRS's world"),
        "grid": grid.as_dict(),
        "gsd_m": grid.gsd,
        "affine": list(grid.affine),
        "status_codes": {"coloured": STATUS_OK, "no_dsm": STATUS_NO_DSM,
                         "unseen_or_occluded": STATUS_UNSEEN},
        "marking": "marked cells are white (255, 255, 255) with alpha 0",
        "counts": ortho.counts(),
        "facade": None if result.facade is None else {
            "facade_id": int(result.facade.facade_id), "kind": result.facade.kind,
            "n_faces": int(len(result.facade.face_indices))},
        "photos": [c.name for c in result.cameras],
        "photos_masked": list(result.photos_masked),
        "gains": ortho.gains,
        "textured_faces": 0 if faces is None else int(len(faces)),
        "timings_s": timings,
        "files": {k: p.name for k, p in paths.items()},
        **(extra or {}),
    }
    paths["sidecar"] = write_sidecar(out / FILES["sidecar"], info)
    return paths
