"""Multi-band textures on the RGB layout (issue 20, item 3: ``gltex texture --bands``).

The sample building (6 small photos) with a synthetic 3-band set: per photo, the ground-
truth façade textures turned into SWIR-like bands (gltex.sample.panorama.BANDS: brick and
plaster swap contrast between bands 1 and 2) and rendered from the photo's true camera
without the tree or photo effects. The band texture is compared with the ground-truth
bands at every seen texel, computed independently: the texel centres are mapped back to
the mesh through the model's UVs (barycentric in texel space, numpy), the albedo there
box-filtered over the texel (``SampleScene.gt_color_at``) and put through the band
responses.
"""

from __future__ import annotations

import json
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest

import gltex
from gltex.cli import main as cli_main
from gltex.export.gltf import unpack_glb
from gltex.options import TextureOptions
from gltex.sample import generate_sample
from gltex.sample.panorama import BANDS
from tests.band_metrics import band_psnr_after_gain

# the sample's three SWIR-like bands and a fourth (two passes of three bands through the
# shader): (name, centre wavelength nm, offset, weights on albedo R, G, B)
RESPONSES = (*BANDS, ("lwir10000", 10000, 0.45, (0.25, 0.20, -0.40)))
NAMES = [b[0] for b in RESPONSES]
MAX_TEXELS = 4e6  # a quarter of the default budget: 1.9 cm texels instead of 1.7 (speed)


def band_response(rgb01: np.ndarray) -> np.ndarray:
    """(..., 3) albedo in [0, 1] -> (..., 4) band reflectance (``RESPONSES``)."""
    return np.stack([np.clip(o + rgb01 @ np.asarray(w, np.float32), 0, 1)
                     for _, _, o, w in RESPONSES], -1).astype(np.float32)


def write_tiff(path: Path, bands_first: np.ndarray, names=None) -> None:
    import rasterio

    n, h, w = bands_first.shape
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with rasterio.open(path, "w", driver="GTiff", width=w, height=h, count=n,
                           dtype=str(bands_first.dtype)) as dst:
            dst.write(bands_first)
            for k, name in enumerate(names or []):
                dst.set_band_description(k + 1, name)


def write_band_set(smp, gl, folder: Path) -> None:
    """One band file per photo: TIFF (N, H, W) with descriptions for the first, NPY
    (N, H, W) for the second, NPY (H, W, N) for the others."""
    from gltex.render import TexturedScene

    folder.mkdir(parents=True, exist_ok=True)
    bands = [band_response(t[..., :3].astype(np.float32) / 255.0) for t in smp.textures]
    images = [[] for _ in smp.cameras]
    for part in (slice(0, 3), slice(3, None)):  # the renderer draws RGB(A) textures
        textures = [b[..., part] for b in bands]
        with TexturedScene(gl, smp.mesh.vertices - smp.origin, smp.mesh.faces, smp.face_uv,
                           textures, origin=smp.origin, face_texture=smp.face_facade) as ts:
            for i, cam in enumerate(smp.cameras):
                out = ts.render(cam, supersample=4, outputs=("rgb",), dtype=np.float32).rgb
                images[i].append(out[..., :textures[0].shape[2]])
    for i, cam in enumerate(smp.cameras):
        img = np.concatenate(images[i], -1).astype(np.float32)
        stem = Path(cam.name).stem
        if i == 0:
            write_tiff(folder / f"{stem}.tif", np.moveaxis(img, -1, 0).copy(), NAMES)
        elif i == 1:
            np.save(folder / f"{stem}.npy", np.moveaxis(img, -1, 0).copy())
        else:
            np.save(folder / f"{stem}.npy", img)


@pytest.fixture(scope="module")
def run(tmp_path_factory, gl):
    root = tmp_path_factory.mktemp("bands")
    smp = generate_sample(root / "sample", small=True, n_photos=6, gl=gl)
    write_band_set(smp, gl, root / "bands")
    scene = gltex.load_scene(root / "sample" / "mesh.ply", root / "sample" / "sparse",
                             root / "sample" / "images")
    bt = gltex.texture_bands(scene, root / "bands", TextureOptions(max_texels=MAX_TEXELS))
    paths = bt.save(root / "out", thumbnail_size=None)
    return smp, bt, paths, root


def texel_points(model, page: int, shape, step: int = 1):
    """World points, faces, (x, y) and texel size (metres) of the texel centres inside
    the triangles of ``page`` (H, W), from the model's glTF UVs; every ``step``-th texel
    in x and y."""
    h, w = shape
    out = []
    for f in np.flatnonzero(model.face_texture == page):
        t = model.face_uvs[f] * [w, h]
        (x0, y0), (x1, y1) = np.floor(t.min(0)).astype(int), np.ceil(t.max(0)).astype(int)
        gx, gy = np.meshgrid(np.arange(x0 + (-x0) % step, x1, step),
                             np.arange(y0 + (-y0) % step, y1, step))
        c = np.stack([gx.ravel() + 0.5, gy.ravel() + 0.5], 1)
        T = np.array([t[1] - t[0], t[2] - t[0]]).T
        if abs(np.linalg.det(T)) < 1e-9:
            continue
        lam = np.linalg.solve(T, (c - t[0]).T).T
        bary = np.column_stack([1 - lam.sum(1), lam])
        ok = (bary >= 0).all(1)
        corners = model.vertices[model.faces[f]]
        metres2 = np.linalg.norm(np.cross(corners[1] - corners[0], corners[2] - corners[0]))
        size = np.sqrt(metres2 / abs(np.linalg.det(T)))
        out.append((bary[ok] @ corners, np.full(ok.sum(), f), gx.ravel()[ok], gy.ravel()[ok],
                    np.full(ok.sum(), size)))
    return [np.concatenate(a) for a in zip(*out)]


def read_tiff(path: Path):
    import rasterio

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with rasterio.open(path) as src:
            return np.moveaxis(src.read(), 0, -1), list(src.descriptions), src.dtypes


# measured here: 31.33, 34.97, 37.00, 35.76 dB (gains 1.002). With the default
# texel budget (1.7 cm texels) the same scene gives 30.68, 34.28, 36.59 dB; the roof seen
# by one photo at a grazing angle (streaks in every band, as in the RGB texture) scores
# 22-26 dB and costs the first band ~0.6 dB.
MIN_PSNR = {"swir1300": 30.8, "swir1700": 34.4, "swir2200": 36.4, "lwir10000": 35.2}


def test_band_texture_matches_ground_truth_bands(run):
    """Every band >= 30 dB PSNR (peak 1; ``MIN_PSNR``) at the seen texels after a
    per-band gain fit, read back from the written GeoTIFF pages."""
    smp, bt, paths, _ = run
    model = bt.rgb.model
    psnr = {n: [] for n in NAMES}
    count = 0
    for k in range(len(bt.codes)):
        page, names, dtypes = read_tiff(paths[f"bands_{k:02d}"])
        assert names == NAMES and set(dtypes) == {"float32"}
        assert page.shape[:2] == model.textures[k].shape[:2]
        P, F, X, Y, size = texel_points(model, k, page.shape[:2], step=2)
        gt = band_response(smp.gt_color_at(P, F, footprint=size))
        got = page[Y, X]
        ok = bt.seen[k][Y, X] & np.isfinite(got).all(1) & np.isfinite(gt).all(1)
        count += int(ok.sum())
        for b, n in enumerate(NAMES):
            x, y = got[ok, b].astype(np.float64), gt[ok, b].astype(np.float64)
            psnr[n].append((x, y))
    assert count > 100_000
    for n in NAMES:
        gain, value, texels = band_psnr_after_gain(psnr[n])
        print(f"{n}: gain {gain:.4f} PSNR {value:.2f} dB over {texels} texels")
        assert abs(gain - 1) < 0.02  # no exposure gains on the bands: none needed
        assert value >= MIN_PSNR[n], n


def test_bands_share_the_rgb_layout(run):
    """Same pages, UVs and seen texels as the RGB texture; model_bands.glb has the RGB
    model's texture coordinates and one false-colour image per page."""
    _, bt, _, root = run
    rgb = bt.rgb.model
    for k, tex in enumerate(rgb.textures):
        assert bt.codes[k].shape[:2] == tex.shape[:2]
        rgb_has = tex[..., 3] > 0
        band_has = bt.valid[k].all(-1)
        assert (rgb_has == band_has).mean() > 0.999
    glb = {}
    for name in ("model.glb", "model_bands.glb"):
        doc, bin_ = unpack_glb((root / "out" / name).read_bytes())
        uv = []
        for mesh in doc["meshes"]:
            for prim in mesh["primitives"]:
                if "TEXCOORD_0" not in prim["attributes"]:  # the untextured triangles
                    continue
                acc = doc["accessors"][prim["attributes"]["TEXCOORD_0"]]
                view = doc["bufferViews"][acc["bufferView"]]
                start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
                uv.append(np.frombuffer(bin_, np.float32, acc["count"] * 2, start))
        glb[name] = (doc, np.concatenate(uv))
    np.testing.assert_array_equal(glb["model.glb"][1], glb["model_bands.glb"][1])
    assert len(glb["model_bands.glb"][0]["images"]) == len(rgb.textures)
    report = json.loads((root / "out" / "bands.json").read_text())
    assert report["bands"] == NAMES and report["n_bands"] == 4
    assert json.loads((root / "out" / "model.json").read_text())["bands"]["n_bands"] == 4


def _cli(capsys, root: Path, bands: Path, out: Path) -> tuple[int, str]:
    smp = root / "sample"
    rc = cli_main(["texture", "--mesh", str(smp / "mesh.ply"), "--colmap", str(smp / "sparse"),
                   "--images", str(smp / "images"), "--bands", str(bands), "--out", str(out)])
    return rc, capsys.readouterr().err


@pytest.mark.parametrize("problem", ["size", "band_count", "unreadable", "missing",
                                     "tiff_size"])
def test_bad_band_file_exits_2_naming_it(run, capsys, tmp_path, problem):
    _, _, _, root = run
    bands = tmp_path / "bands"
    shutil.copytree(root / "bands", bands)
    bad = max(bands.glob("*.tif" if problem == "tiff_size" else "*.npy"))
    a = np.load(bad) if bad.suffix == ".npy" else None
    if problem == "tiff_size":
        write_tiff(bad, np.zeros((3, 10, 12), np.float32))
    elif problem == "size":
        np.save(bad, a[:-1])
    elif problem == "band_count":
        np.save(bad, a[..., :2])
    elif problem == "unreadable":
        bad.write_bytes(b"not an npy file")
    else:
        bad.unlink()
    rc, err = _cli(capsys, root, bands, tmp_path / "out")
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert (bad.stem in lines[0]) if problem == "missing" else (str(bad) in lines[0])
    assert not (tmp_path / "out" / "model.glb").exists()


def test_reader_layouts_and_dtypes(tmp_path):
    """uint16 and float32, TIFF and NPY (H, W), (H, W, N), (N, H, W) read as the same
    float32 (H, W, N); NaN and the TIFF's nodata come back as NaN."""
    from types import SimpleNamespace

    from gltex.io.bands import open_band_set

    rng = np.random.default_rng(0)
    vals = rng.integers(0, 65535, (3, 5, 7)).astype(np.uint16)  # (N, H, W)
    cams = [SimpleNamespace(name=f"P{i}.jpg", intrinsics=SimpleNamespace(size=(7, 5)))
            for i in range(4)]
    write_tiff(tmp_path / "P0.tif", vals)
    np.save(tmp_path / "P1.npy", np.moveaxis(vals, 0, -1))
    np.save(tmp_path / "P2.npy", vals.astype(np.float32))
    nan = vals.astype(np.float32)
    nan[1, 2, 3] = np.nan
    np.save(tmp_path / "P3.npy", nan)
    bs = open_band_set(tmp_path, cams)
    assert bs.n_bands == 3 and bs.names == ["band_001", "band_002", "band_003"]
    want = np.moveaxis(vals, 0, -1).astype(np.float32)
    for i in range(3):
        np.testing.assert_array_equal(bs.read(i, [0, 1, 2]), want)
    np.testing.assert_array_equal(bs.read(1, [2]), want[..., 2:])
    got = bs.read(3, [1])
    assert np.isnan(got[2, 3, 0]) and np.isnan(got).sum() == 1
    one = tmp_path / "one"
    one.mkdir()
    np.save(one / "P0.npy", vals[0])
    assert open_band_set(one, cams[:1]).read(0, [0]).shape == (5, 7, 1)
