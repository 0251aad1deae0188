"""A panorama's bands textured onto the RGB layout (issue 20: ``gltex texture --bands DIR
--panorama camera.json``, ``gltex.texture_bands(panoramas=)``).

The sample building (6 small photos) and its SWIR-like panorama (gltex.sample.panorama:
a line camera on a stage 30 m south of the building, ray-cast with embree from the
ground-truth model), at its true pose. The band texture is compared, at the texels the
panorama saw, with the ground-truth bands computed independently as in test_bands: texel
centres mapped to the mesh through the model's UVs, the albedo box-filtered there and put
through the band responses. The texels the panorama cannot see (behind the building, the
other sides) must be unseen: checked against an embree ray cast from the panorama
(``PanoramicCamera.rays`` of the point's pixel: the first hit must be the point).
"""

from __future__ import annotations

import importlib.util
import json
import shutil

import numpy as np
import pytest

import gltex
from gltex.cli import main as cli_main
from gltex.options import TextureOptions
from gltex.panoramic import read_camera_json
from gltex.sample import generate_sample
from gltex.sample.panorama import BANDS, write_panorama
from tests.band_metrics import band_psnr_after_gain
from tests.test_bands import MAX_TEXELS, read_tiff, texel_points, write_tiff

pytestmark = pytest.mark.skipif(importlib.util.find_spec("embreex") is None,
                                reason="the panorama is ray-cast with embree (embreex)")

NAMES = [b[0] for b in BANDS]


def band_response(rgb01: np.ndarray) -> np.ndarray:
    """(..., 3) albedo in [0, 1] -> (..., 3) the panorama's band reflectance (BANDS)."""
    return np.stack([np.clip(o + rgb01 @ np.asarray(w, np.float32), 0, 1)
                     for _, _, o, w in BANDS], -1).astype(np.float32)


@pytest.fixture(scope="module")
def run(tmp_path_factory, gl):
    root = tmp_path_factory.mktemp("bands_pano")
    smp = generate_sample(root / "sample", small=True, n_photos=6, gl=gl)
    write_panorama(root / "sample")
    bands = root / "bands"  # the panorama's bands and its camera, nothing else
    bands.mkdir()
    pano = np.load(root / "sample" / "panorama" / "panorama.npy")  # (H, W, 3) float32
    write_tiff(bands / "panorama.tif", np.moveaxis(pano, -1, 0).copy(), NAMES)
    shutil.copy(root / "sample" / "panorama" / "camera.json", bands / "camera.json")
    scene = gltex.load_scene(root / "sample" / "mesh.ply", root / "sample" / "sparse",
                             root / "sample" / "images")
    bt = gltex.texture_bands(scene, bands, TextureOptions(max_texels=MAX_TEXELS),
                             panoramas=[bands / "camera.json"])
    paths = bt.save(root / "out", thumbnail_size=None)
    return smp, bt, paths, root


def _visible_from(cam, smp, P, F, max_angle_deg):
    """(n,) bool: the panorama images the points P (faces F) and its ray through their
    pixel hits them first (embree), within the viewing angle; and (n,) their pixels."""
    from gltex.zbuffer.raycast import RaycastReference

    px, z = cam.project_depth(P)
    W, H = cam.size
    inside = ((z > 0) & np.isfinite(px).all(1) & (px[:, 0] >= 0) & (px[:, 0] <= W - 1)
              & (px[:, 1] >= 0) & (px[:, 1] <= H - 1))
    ref = RaycastReference(smp.mesh.vertices, smp.mesh.faces, smp.origin)
    o, d = cam.rays(np.where(inside[:, None], px, 0.0))
    tri = ref.intersector.intersects_first(o - smp.origin, d)
    rel = o - smp.origin
    n = ref._n[np.maximum(tri, 0)]
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (ref._c[np.maximum(tri, 0)] - np.einsum("ij,ij->i", n, rel)) / np.einsum(
            "ij,ij->i", n, d)
    dist = np.linalg.norm(P - o, axis=1)
    first = (tri >= 0) & (np.abs(t - dist) <= 0.02 + 0.005 * dist)
    normals = smp.mesh.face_normals[F]
    cosang = np.einsum("ij,ij->i", normals, -d)
    return inside & first & (cosang >= np.cos(np.radians(max_angle_deg))), px


def _bspline2(t: np.ndarray) -> np.ndarray:
    """The quadratic B-spline (a 1-px box convolved with the 2-px tent of bilinear
    interpolation), support [-1.5, 1.5] px."""
    a = np.abs(t)
    return np.where(a < 0.5, 0.75 - a * a, np.where(a < 1.5, 0.5 * (1.5 - a) ** 2, 0.0))


def sensor_truth(smp, cam, P, F, size, n: int = 5) -> np.ndarray:
    """(k, 3) ground-truth albedo at texel points P (faces F, texel sizes ``size`` m) as
    the panorama can resolve it: the albedo (box-filtered over the texel) averaged over
    the panorama pixel's footprint on the surface, through bilinear interpolation of the
    pixels (quadratic B-spline weights over +-1.5 px around P's pixel, ``n`` x ``n``
    rays, each intersected with F's plane). The footprint is anisotropic: on the ground
    seen from 1.7 m a pixel is ~20 times longer than wide."""
    o = (np.arange(n) + 0.5) / n * 3.0 - 1.5
    w = _bspline2(o)
    w /= w.sum()
    px = cam.project(P)
    tri = smp.mesh.vertices[smp.mesh.faces[F]]
    nf = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    c = np.einsum("ij,ij->i", nf, tri[:, 0])
    acc = np.zeros((len(P), 3))
    for i, du in enumerate(o):
        for j, dv in enumerate(o):
            org, d = cam.rays(px + np.array([du, dv]))
            t = (c - np.einsum("ij,ij->i", nf, org)) / np.einsum("ij,ij->i", nf, d)
            acc += w[i] * w[j] * smp.gt_color_at(org + t[:, None] * d, F, footprint=size)
    return acc.astype(np.float32)


# measured here (sensor footprint ground truth, every 3rd texel): 32.11, 35.08, 40.89 dB,
# gains 0.993-0.999;
# with test_bands' texel-footprint ground truth instead (sharper than the panorama's
# 5.6 cm pixels, and isotropic where the ground is seen at 87 deg): 29.19, 32.20, 38.17
MIN_PSNR = {"swir1300": 31.6, "swir1700": 34.6, "swir2200": 40.4}


def test_panorama_bands_match_ground_truth_where_seen(run):
    """Every band >= 30 dB PSNR (peak 1; ``MIN_PSNR``) at the texels the panorama saw,
    after a per-band gain fit, read back from the written GeoTIFF pages, against the
    ground truth as the panorama resolves it (``sensor_truth``)."""
    smp, bt, paths, root = run
    cam = read_camera_json(root / "bands" / "camera.json")
    model = bt.rgb.model
    pairs = {n: [] for n in NAMES}
    count = 0
    for k in range(len(bt.codes)):
        page, names, _ = read_tiff(paths[f"bands_{k:02d}"])
        assert names == NAMES and page.shape[:2] == model.textures[k].shape[:2]
        P, F, X, Y, size = texel_points(model, k, page.shape[:2], step=3)
        got = page[Y, X]
        ok = bt.seen[k][Y, X] & np.isfinite(got).all(1)
        if not ok.any():
            continue
        gt = band_response(sensor_truth(smp, cam, P[ok], F[ok], size[ok]))
        fine = np.isfinite(gt).all(1)
        count += int(fine.sum())
        for b, n in enumerate(NAMES):
            pairs[n].append((got[ok][fine, b].astype(np.float64),
                             gt[fine, b].astype(np.float64)))
    assert count > 100_000
    for n in NAMES:
        gain, value, texels = band_psnr_after_gain(pairs[n])
        print(f"{n}: gain {gain:.4f} PSNR {value:.2f} dB over {texels} texels")
        assert abs(gain - 1) < 0.02
        assert value >= MIN_PSNR[n], n
    report = json.loads((root / "out" / "bands.json").read_text())
    assert report["panoramas"]["panoramas"]["panorama"]["triangles"] > 0


def test_texels_the_panorama_cannot_see_are_unseen(run):
    """Seen texels against an embree ray cast from the panorama: the texels whose point
    the panorama's ray reaches first are seen, the others (behind the building, the
    sides it does not face) unseen and NaN, away from the visibility edges."""
    smp, bt, _, root = run
    cam = read_camera_json(root / "bands" / "camera.json")
    model = bt.rgb.model
    agree = total = seen_hidden = hidden = 0
    for k in range(len(bt.codes)):
        P, F, X, Y, _ = texel_points(model, k, bt.seen[k].shape, step=2)
        vis, _ = _visible_from(cam, smp, P, F, TextureOptions().max_angle_deg)
        # away from the edges: the points 5 cm around agree with the point itself
        stable = np.ones(len(P), bool)
        for off in ((0.05, 0, 0), (-0.05, 0, 0), (0, 0.05, 0), (0, -0.05, 0), (0, 0, 0.05),
                    (0, 0, -0.05)):
            stable &= _visible_from(cam, smp, P + np.array(off), F,
                                    TextureOptions().max_angle_deg)[0] == vis
        seen = bt.seen[k][Y, X]
        total += int(stable.sum())
        agree += int((seen == vis)[stable].sum())
        hidden += int((~vis & stable).sum())
        seen_hidden += int((seen & ~vis & stable).sum())
        page = bt.page(k)
        assert np.isnan(page[Y[~vis & stable & ~bt.valid[k][Y, X].any(-1)],
                             X[~vis & stable & ~bt.valid[k][Y, X].any(-1)]]).all()
    print(f"seen == embree visible on {agree / total:.4%} of {total} texels; "
          f"{seen_hidden} of {hidden} hidden texels seen")
    assert hidden > 50_000  # the other sides of the building
    assert agree / total >= 0.99
    assert seen_hidden / hidden <= 0.002


def test_cli_panorama_bands(run, capsys, tmp_path):
    """``gltex texture --bands DIR --panorama camera.json`` writes the band pages; a
    panorama without a band file, or --panorama without --bands, exits 2 naming it."""
    _, bt, _, root = run
    smp = root / "sample"
    base = ["texture", "--mesh", str(smp / "mesh.ply"), "--colmap", str(smp / "sparse"),
            "--images", str(smp / "images"), "--max-texels", str(int(MAX_TEXELS))]
    out = tmp_path / "out"
    rc = cli_main(base + ["--bands", str(root / "bands"), "--panorama",
                          str(root / "bands" / "camera.json"), "--out", str(out)])
    assert rc == 0
    page, names, _ = read_tiff(out / "bands_00.tif")
    assert names == NAMES
    np.testing.assert_array_equal(np.isfinite(page).all(-1), bt.valid[0].all(-1))
    capsys.readouterr()
    rough = smp / "panorama" / "camera_perturbed.json"  # named panorama_perturbed: no file
    rc = cli_main(base + ["--bands", str(root / "bands"), "--panorama", str(rough),
                          "--out", str(tmp_path / "o2")])
    err = capsys.readouterr().err
    assert rc == 2 and "panorama_perturbed" in err and "Traceback" not in err
    rc = cli_main(base + ["--panorama", str(rough), "--out", str(tmp_path / "o3")])
    err = capsys.readouterr().err
    assert rc == 2 and "--bands" in err
