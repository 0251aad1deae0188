"""Exporters: each format reloads with the input vertices, face order, UVs and texels."""

from __future__ import annotations

import json
import os
import shutil
import struct
import subprocess
import sys
from io import BytesIO
from pathlib import Path

import numpy as np
import pytest

from gltex.mesh import gltf_to_world
from PIL import Image

from gltex.errors import InputError
from gltex.export import EXPORTERS, EXTENSIONS, atomic, export_model, write_sidecar
from gltex.export.gltf import build_glb
from gltex.texturing.model import TexturedModel
from tests.required_tools import missing_tool

UTM = (651000.0, 6861000.0, 40.0)
FACE_TEXTURE = [-1, -1, 0, 0, 1, 1, 2, 2, 1, 1, 0, -1]


def box_model(origin=UTM, size=(10.0, 6.0, 8.0)) -> TexturedModel:
    """A box (12 triangles) at ``origin``; 3 textures, 3 untextured faces, pixel-coded texels.

    Texture k texel (row r, col c) = (10 c + k, 10 r, 50 k, 255), alpha 0 at (0, 0).
    """
    o = np.array(origin)
    sx, sy, sz = size
    corners = np.array([[x, y, z] for z in (0, sz) for y in (0, sy) for x in (0, sx)], float)
    vertices = corners + o + np.array([0.123456789, 0.987654321, 0.5])
    faces = [[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 5], [0, 5, 4],
             [1, 3, 7], [1, 7, 5], [3, 2, 6], [3, 6, 7], [2, 0, 4], [2, 4, 6]]
    uvs = np.random.default_rng(1).uniform(0.05, 0.95, (12, 3, 2)).round(4)
    uvs[5, 0] = uvs[4, 0]  # a corner shared with identical uv (vertex 0 in faces 4, 5)
    textures = []
    for k, (w, h) in enumerate([(8, 4), (16, 16), (5, 7)]):
        t = np.zeros((h, w, 4), np.uint8)
        t[..., 0] = np.arange(w)[None, :] * 10 + k
        t[..., 1] = np.arange(h)[:, None] * 10
        t[..., 2] = 50 * k
        t[..., 3] = 255
        t[0, 0, 3] = 0
        textures.append(t)
    return TexturedModel(vertices, faces, uvs, FACE_TEXTURE, textures,
                         ["facade_000", "roof a", "facade_002"],
                         [0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 0],
                         ["ground", "roof", "wall", "wall", "wall", "wall"],
                         origin=o, crs="EPSG:3067", metadata={"name": "test box"})


@pytest.fixture(params=["utm", "small"])
def model(request):
    return box_model() if request.param == "utm" else box_model(origin=(0.0, 0.0, 0.0),
                                                                 size=(1.0, 0.6, 0.8))


def _tol(model):
    return 1e-3 if np.abs(model.vertices).max() > 1e4 else 1e-6


# ---------------------------------------------------------------- glTF
def parse_glb(data: bytes):
    """Pure-Python structural check of a .glb; returns (json, bin chunk, accessor reader)."""
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert (magic, version, length) == (0x46546C67, 2, len(data))
    jlen, jtype = struct.unpack_from("<II", data, 12)
    assert jtype == 0x4E4F534A and jlen % 4 == 0
    gltf = json.loads(data[20:20 + jlen])
    blen, btype = struct.unpack_from("<II", data, 20 + jlen)
    assert btype == 0x004E4942 and blen % 4 == 0 and 28 + jlen + blen == len(data)
    bin_ = data[28 + jlen:28 + jlen + blen]
    assert gltf["asset"]["version"] == "2.0"
    assert gltf["buffers"][0]["byteLength"] <= blen < gltf["buffers"][0]["byteLength"] + 4
    for view in gltf["bufferViews"]:
        assert view["byteOffset"] % 4 == 0
        assert view["byteOffset"] + view["byteLength"] <= gltf["buffers"][0]["byteLength"]
    sizes = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}
    dtypes = {5126: np.float32, 5125: np.uint32}

    def read(i):
        acc = gltf["accessors"][i]
        view = gltf["bufferViews"][acc["bufferView"]]
        n = acc["count"] * sizes[acc["type"]]
        assert n * 4 <= view["byteLength"] and acc["count"] > 0
        arr = np.frombuffer(bin_, dtypes[acc["componentType"]], n, view["byteOffset"])
        return arr.reshape(acc["count"], -1)

    for mat in gltf["materials"]:
        assert mat.get("alphaMode", "OPAQUE") in ("OPAQUE", "MASK")
        assert "pbrMetallicRoughness" in mat
    for mesh in gltf["meshes"]:
        for prim in mesh["primitives"]:
            pos = read(prim["attributes"]["POSITION"])
            acc = gltf["accessors"][prim["attributes"]["POSITION"]]
            assert acc["min"] == pos.min(0).tolist() and acc["max"] == pos.max(0).tolist()
            assert gltf["bufferViews"][acc["bufferView"]]["target"] == 34962
            idx = read(prim["indices"])
            assert idx.size % 3 == 0 and idx.max() < len(pos)
            if "TEXCOORD_0" in prim["attributes"]:
                assert len(read(prim["attributes"]["TEXCOORD_0"])) == len(pos)
    for img in gltf.get("images", []):
        assert img["mimeType"] == "image/png" and "bufferView" in img
    return gltf, bin_, read


def test_glb_structure_and_content(model):
    gltf, bin_, read = parse_glb(build_glb(model))
    assert "KHR_materials_unlit" in gltf["extensionsUsed"]
    root, node = gltf["nodes"]
    assert root["children"] == [1] and "mesh" not in root
    np.testing.assert_allclose(root["rotation"], [-np.sqrt(0.5), 0, 0, np.sqrt(0.5)])
    assert node["translation"] == model.origin.tolist() and "rotation" not in node
    extras = gltf["meshes"][0]["extras"]["gltex"]
    prims = gltf["meshes"][0]["primitives"]
    assert sorted(sum(extras["face_index"], [])) == list(range(model.n_faces))
    for prim, fidx, k in zip(prims, extras["face_index"], extras["texture_index"]):
        assert fidx == sorted(fidx)  # input order kept within the primitive
        assert (model.face_texture[fidx] == k).all()
        idx = read(prim["indices"]).reshape(-1, 3)
        pos = read(prim["attributes"]["POSITION"]).astype(np.float64) + node["translation"]
        np.testing.assert_allclose(pos[idx], model.vertices[model.faces[fidx]], atol=_tol(model))
        mat = gltf["materials"][prim["material"]]
        if k < 0:
            assert "TEXCOORD_0" not in prim["attributes"]
            assert "baseColorTexture" not in mat["pbrMetallicRoughness"]
            continue
        uv = read(prim["attributes"]["TEXCOORD_0"])
        np.testing.assert_allclose(uv[idx], model.face_uvs[fidx], atol=1e-7)
        tex = gltf["textures"][mat["pbrMetallicRoughness"]["baseColorTexture"]["index"]]
        view = gltf["bufferViews"][gltf["images"][tex["source"]]["bufferView"]]
        png = bin_[view["byteOffset"]:view["byteOffset"] + view["byteLength"]]
        np.testing.assert_array_equal(np.asarray(Image.open(BytesIO(png))), model.textures[k])
    # the shared corner (same vertex, same uv) of faces 4 and 5 is one glTF vertex
    p = extras["texture_index"].index(1)
    idx = read(prims[p]["indices"]).reshape(-1, 3)
    assert idx[0, 0] == idx[1, 0] and len(read(prims[p]["attributes"]["POSITION"])) == 11


def test_glb_reloads_through_load_mesh_in_world_frame(model, tmp_path):
    """gltex's own loader reads the .glb back as Z-up world coordinates."""
    from gltex.mesh import load_mesh

    path = export_model(model, tmp_path, "glb")["glb"]
    mesh, _ = load_mesh(path, degenerate="keep")
    assert mesh.n_faces == model.n_faces
    got = np.sort(mesh.vertices[mesh.faces].reshape(-1, 3), axis=0)
    want = np.sort(model.vertices[model.faces].reshape(-1, 3), axis=0)
    np.testing.assert_allclose(got, want, atol=_tol(model))


def test_glb_trimesh_round_trip(model, tmp_path):
    trimesh = pytest.importorskip("trimesh")
    path = export_model(model, tmp_path, "glb")["glb"]
    scene = trimesh.load(path)
    nodes = scene.graph.nodes_geometry
    assert len(nodes) == 4
    face_index = None
    for p, node in enumerate(nodes):  # geometries come back in primitive order
        transform, name = scene.graph[node]
        geom = scene.geometry[name]
        face_index = geom.metadata["gltex"]["face_index"]
        fidx = face_index[p]
        world = gltf_to_world(trimesh.transform_points(geom.vertices, transform))
        np.testing.assert_allclose(world[geom.faces], model.vertices[model.faces[fidx]],
                                   atol=_tol(model))
        k = model.face_texture[fidx[0]]
        if k < 0:
            continue
        # trimesh stores OBJ-convention uvs (origin bottom-left)
        uv = geom.visual.uv[geom.faces]
        np.testing.assert_allclose(uv[..., 0], model.face_uvs[fidx][..., 0], atol=1e-6)
        np.testing.assert_allclose(1.0 - uv[..., 1], model.face_uvs[fidx][..., 1], atol=1e-6)
        image = np.asarray(geom.visual.material.baseColorTexture.convert("RGBA"))
        np.testing.assert_array_equal(image, model.textures[k])
        assert tuple(image[2, 3]) == (30 + k, 20, 50 * k, 255)
    restored = np.empty(model.n_faces, int)
    restored[sum(face_index, [])] = np.arange(model.n_faces)  # input face -> glTF triangle
    assert sorted(restored) == list(range(model.n_faces))


VALIDATOR_DIRS = [os.environ.get("GLTEX_GLTF_VALIDATOR", ""),
                  str(Path(__file__).resolve().parents[1] / "tools" / "node_modules"),
                  "/tmp/gltfval/node_modules"]
VALIDATE_JS = """
const fs = require('fs');
const validator = require('gltf-validator');
validator.validateBytes(new Uint8Array(fs.readFileSync(process.argv[2])), {maxIssues: 200})
  .then((r) => console.log(JSON.stringify(r.issues)),
        (e) => { console.error(String(e)); process.exit(2); });
"""


def test_glb_khronos_validator(tmp_path):
    """Runs the Khronos glTF validator (npm gltf-validator) when node and it are installed
    (required under GLTEX_REQUIRE_TOOLS=1, as in CI)."""
    node = shutil.which("node")
    found = [d for d in VALIDATOR_DIRS
             if d and (Path(d) / "gltf-validator" / "package.json").is_file()]
    if node is None or not found:
        missing_tool("node or the npm package gltf-validator is not installed "
                     "(npm install gltf-validator; set GLTEX_GLTF_VALIDATOR=<its node_modules>)")
    path = export_model(box_model(), tmp_path, "glb")["glb"]
    script = tmp_path / "validate.js"
    script.write_text(VALIDATE_JS)
    run = subprocess.run([node, str(script), str(path)], capture_output=True, text=True,
                         timeout=60, env=dict(os.environ, NODE_PATH=found[0]))
    assert run.returncode == 0, run.stderr
    issues = json.loads(run.stdout)
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]


# ---------------------------------------------------------------- OBJ
def test_obj_exact_vertices_order_and_flipped_uvs(model, tmp_path):
    path = export_model(model, tmp_path, "obj")["obj"]
    lines = path.read_text().splitlines()
    v = np.array([[float(x) for x in ln.split()[1:]] for ln in lines if ln.startswith("v ")])
    vt = np.array([[float(x) for x in ln.split()[1:]] for ln in lines if ln.startswith("vt ")])
    np.testing.assert_array_equal(v, model.vertices)  # bit-exact, absolute, input order
    faces, material, mats = [], None, []
    for ln in lines:
        if ln.startswith("usemtl "):
            material = ln.split()[1]
        elif ln.startswith("f "):
            corners = [c.split("/") for c in ln.split()[1:]]
            faces.append([[int(a) - 1, int(b) - 1] for a, b in corners])
            mats.append(material)
    faces = np.array(faces)
    np.testing.assert_array_equal(faces[..., 0], model.faces)
    uv = vt[faces[..., 1]]
    np.testing.assert_allclose(uv[..., 0], model.face_uvs[..., 0], atol=1e-12)
    np.testing.assert_allclose(1.0 - uv[..., 1], model.face_uvs[..., 1], atol=1e-12)
    mtl = (tmp_path / "model.mtl").read_text().split("newmtl ")[1:]
    maps = {b.split()[0]: b.split("map_Kd ")[1].split()[0] for b in mtl if "map_Kd" in b}
    for f, k in enumerate(model.face_texture):
        if k < 0:
            assert mats[f] == "gltex_untextured"
        else:
            png = np.asarray(Image.open(tmp_path / maps[mats[f]]))
            np.testing.assert_array_equal(png, model.textures[k])


def test_obj_trimesh_reload_texel(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    model = box_model()
    path = export_model(model, tmp_path, ["obj"])["obj"]
    mesh = trimesh.load(path, process=False, force="mesh", group_material=False)
    assert len(mesh.faces) == model.n_faces
    scene = trimesh.load(path, process=False)
    image = np.asarray(scene.geometry["mat_roof_a"].visual.material.image.convert("RGBA"))
    assert tuple(image[5, 7]) == (71, 50, 50, 255)


# ---------------------------------------------------------------- COLLADA
XSD_CHECK = """
import sys
from lxml import etree
from collada.schema import ColladaValidator
schema = ColladaValidator().COLLADA_SCHEMA_1_4_1_INSTANCE
if not schema.validate(etree.parse(sys.argv[1])):
    sys.exit(str(schema.error_log))
"""


@pytest.mark.filterwarnings("ignore::PendingDeprecationWarning")  # pycollada uses np.matrix
def test_collada_reload(model, tmp_path):
    collada = pytest.importorskip("collada")
    path = export_model(model, tmp_path, "dae")["dae"]
    doc = collada.Collada(str(path))
    node = doc.scene.nodes[0]
    np.testing.assert_allclose(node.matrix[:3, 3], model.origin, rtol=0, atol=1e-9)
    from lxml import etree
    ns = {"c": "http://www.collada.org/2005/11/COLLADASchema"}
    xml = etree.parse(str(path))
    extra = {e.get("material"): [int(x) for x in (e.text or "").split()]
             for e in xml.iterfind(".//c:technique[@profile='gltex']/c:face_index", ns)}
    assert sorted(sum(extra.values(), [])) == list(range(model.n_faces))
    bound = list(doc.scene.objects("geometry"))[0]
    for prim in bound.primitives():
        fidx = extra[prim.material.id]
        assert fidx == sorted(fidx)
        world = prim.vertex[prim.vertex_index]  # pycollada applies the node translation
        np.testing.assert_allclose(world, model.vertices[model.faces[fidx]], atol=_tol(model))
        st = prim.texcoordset[0][prim.texcoord_indexset[0]]
        np.testing.assert_allclose(st[..., 0], model.face_uvs[fidx][..., 0], atol=1e-6)
        np.testing.assert_allclose(1.0 - st[..., 1], model.face_uvs[fidx][..., 1], atol=1e-6)
        k = model.face_texture[fidx[0]]
        if k >= 0:
            image = prim.material.effect.diffuse.sampler.surface.image
            png = np.asarray(Image.open(tmp_path / image.path))
            np.testing.assert_array_equal(png, model.textures[k])
    # XSD validation against the 1.4.1 schema pycollada ships, in a fresh interpreter: after a
    # GL context exists, Mesa has loaded the system libxml2 and lxml.etree.XMLSchema segfaults
    run = subprocess.run([sys.executable, "-c", XSD_CHECK, str(path)], capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    floats = xml.find(".//c:source[@id='gltex_model-positions']/c:float_array", ns).text.split()
    rel = np.array(floats, float).reshape(-1, 3)  # full-precision file content
    np.testing.assert_allclose(rel + model.origin, model.vertices, rtol=0, atol=1e-9)


# ---------------------------------------------------------------- CityGML
def test_citygml_geometry_semantics_and_appearance(model, tmp_path):
    from lxml import etree
    path = export_model(model, tmp_path, "citygml")["citygml"]
    xml = etree.parse(str(path))
    ns = {"core": "http://www.opengis.net/citygml/2.0", "gml": "http://www.opengis.net/gml",
          "bldg": "http://www.opengis.net/citygml/building/2.0",
          "app": "http://www.opengis.net/citygml/appearance/2.0"}
    assert xml.getroot().tag == "{%s}CityModel" % ns["core"]
    assert len(xml.findall(".//bldg:Building", ns)) == 1
    gid = "{http://www.opengis.net/gml}id"
    polys = {}
    for kind, facade_tag in [("ground", "GroundSurface"), ("roof", "RoofSurface"),
                             ("wall", "WallSurface")]:
        for surf in xml.iterfind(f".//bldg:{facade_tag}", ns):
            facade = int(surf.get(gid).rsplit("facade", 1)[1])
            assert model.facade_kinds[facade] == kind
            for ms in surf.iterfind(".//gml:MultiSurface", ns):
                assert ms.get("srsName") == "EPSG:3067"
            for poly in surf.iterfind(".//gml:Polygon", ns):
                f = int(poly.get(gid).rsplit("_f", 1)[1])
                assert model.facade_of_face[f] == facade
                ring = poly.find(".//gml:LinearRing", ns)
                pos = np.array(ring.find("gml:posList", ns).text.split(), float).reshape(-1, 3)
                np.testing.assert_array_equal(pos, model.vertices[model.faces[f][[0, 1, 2, 0]]])
                polys[poly.get(gid)] = (f, ring.get(gid))
    assert sorted(f for f, _ in polys.values()) == list(range(model.n_faces))
    assert [a.text for a in xml.iterfind(".//app:theme", ns)] == ["rgbTexture"]
    referenced = []
    for tex in xml.iterfind(".//app:ParameterizedTexture", ns):
        png = np.asarray(Image.open(tmp_path / tex.find("app:imageURI", ns).text))
        for target in tex.iterfind("app:target", ns):
            f, ring_id = polys[target.get("uri")[1:]]
            referenced.append(target.get("uri")[1:])
            k = model.face_texture[f]
            np.testing.assert_array_equal(png, model.textures[k])
            coords = target.find("app:TexCoordList/app:textureCoordinates", ns)
            assert coords.get("ring") == f"#{ring_id}"
            st = np.array(coords.text.split(), float).reshape(4, 2)
            uv = model.face_uvs[f][[0, 1, 2, 0]]
            np.testing.assert_allclose(st[:, 0], uv[:, 0], atol=1e-12)
            np.testing.assert_allclose(1.0 - st[:, 1], uv[:, 1], atol=1e-12)
    referenced += [t.text[1:] for t in xml.iterfind(".//app:X3DMaterial/app:target", ns)]
    assert sorted(referenced) == sorted(polys)  # every polygon exactly once


def test_citygml_rejects_unknown_kind(tmp_path):
    model = box_model()
    model.facade_kinds[1] = "balcony"
    with pytest.raises(InputError, match="balcony"):
        export_model(model, tmp_path, "citygml")
    assert os.listdir(tmp_path) == []


# ---------------------------------------------------------------- files
@pytest.mark.parametrize("fmt", sorted(EXPORTERS))
def test_failed_export_leaves_no_main_file(fmt, tmp_path, monkeypatch):
    model = box_model()
    calls = []

    def failing_png(image):
        calls.append(1)
        if len(calls) == 2:
            raise OSError("disk full (simulated)")
        return real(image)

    real = atomic.encode_png
    monkeypatch.setattr(atomic, "encode_png", failing_png)
    with pytest.raises(OSError, match="simulated"):
        export_model(model, tmp_path, fmt)
    assert os.listdir(tmp_path) == []  # neither main file, nor PNGs, nor temporaries


def test_failed_export_keeps_previous_output(tmp_path, monkeypatch):
    paths = export_model(box_model(), tmp_path, ["obj", "glb"])
    before = {p: p.read_bytes() for p in tmp_path.iterdir()}
    monkeypatch.setattr(atomic, "encode_png", lambda image: (_ for _ in ()).throw(OSError("boom")))
    for fmt in paths:
        with pytest.raises(OSError):
            export_model(box_model(origin=(1.0, 2.0, 3.0)), tmp_path, fmt)
    assert {p: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_export_model_api(tmp_path):
    paths = export_model(box_model(), tmp_path / "new", ["GLB", "obj", "dae", "citygml"], "house")
    assert {f: p.name for f, p in paths.items()} == {f: f"house{EXTENSIONS[f]}" for f in EXPORTERS}
    assert all(p.is_file() for p in paths.values())
    with pytest.raises(InputError, match="unknown export format"):
        export_model(box_model(), tmp_path, ["glb", "fbx"])
    with pytest.raises(InputError, match="basename"):
        export_model(box_model(), tmp_path, "glb", basename="../x")


def test_write_sidecar(tmp_path):
    info = {"origin": np.array([651000.5, 6861000.25, 0.0]), "n": np.int64(3), "path": tmp_path}
    path = write_sidecar(tmp_path / "model.json", info)
    assert json.loads(path.read_text()) == {"origin": [651000.5, 6861000.25, 0.0], "n": 3,
                                            "path": str(tmp_path)}
    assert [p.name for p in tmp_path.iterdir()] == ["model.json"]


def test_atomic_write_cleans_up_on_failure(tmp_path, monkeypatch):
    target = tmp_path / "a.bin"
    atomic.atomic_write_bytes(target, b"old")

    def broken_replace(src, dst):
        raise OSError("rename failed (simulated)")

    monkeypatch.setattr(atomic.os, "replace", broken_replace)
    with pytest.raises(OSError, match="simulated"):
        atomic.atomic_write_bytes(target, b"new")
    with pytest.raises(OSError, match="simulated"):
        export_model(box_model(), tmp_path, "obj")
    assert [p.name for p in tmp_path.iterdir()] == ["a.bin"] and target.read_bytes() == b"old"


def test_write_outputs_encodes_each_texture_once(tmp_path, monkeypatch):
    import gltex.export.atomic as atomic
    from gltex.texturing.output import ALL_FORMATS, write_outputs
    from gltex.texturing.pipeline import TextureResult

    model = box_model()
    calls = []
    real = atomic._encode_png
    monkeypatch.setattr(atomic, "_encode_png", lambda img: calls.append(1) or real(img))
    paths = write_outputs(TextureResult(model, {}), tmp_path, ALL_FORMATS, thumbnail_size=None)
    assert {"glb", "obj", "dae", "citygml", "sidecar"} <= set(paths)
    assert len(calls) == len(atomic.used_textures(model))
    # outside write_outputs every export encodes afresh (arrays may change between calls)
    calls.clear()
    export_model(model, tmp_path / "again", ["obj", "dae"])
    assert len(calls) == 2 * len(atomic.used_textures(model))


def test_preview_texture_greys_unseen_texels_then_area_averages():
    """Preview pages: texels with alpha < 128 become UNSEEN_GREY (RGB, alpha kept), then
    the page is reduced by the smallest integer factor that fits ``limit`` (block means)."""
    from gltex.thumbnail import UNSEEN_GREY, preview_texture

    rng = np.random.default_rng(2)
    page = rng.integers(0, 256, (64, 48, 4), dtype=np.uint8)
    alpha = page[..., 3]
    expected = page.astype(np.float64)
    expected[alpha < 128, :3] = UNSEEN_GREY
    same = preview_texture(page, 64)
    np.testing.assert_array_equal(same, expected.astype(np.uint8))
    assert np.shares_memory(same, page) is False
    small = preview_texture(page, 20)  # factor ceil(64 / 20) = 4: 16 x 12
    assert small.shape == (16, 12, 4)
    blocks = expected.reshape(16, 4, 12, 4, 4).mean(axis=(1, 3))
    assert np.abs(small.astype(np.float64) - blocks).max() <= 0.5 + 1e-9


def test_sidecar_text_is_the_same_json_with_long_lists_one_item_per_line():
    """The sidecar's layout (gltex.export.sidecar_text) parses to what json.dumps of the
    same report parses to (numpy values converted), with one rectangle per line."""
    import json

    from gltex.export import LONG_LIST, sidecar_text

    rects = [{"name": f"facade_{k}", "rect": [k, 0, 5, 7], "gsd_m": np.float64(0.01) * k,
              "photos": ["a.jpg", "b.jpg"]} for k in range(LONG_LIST + 5)]
    info = {"n_faces": np.int64(12), "gains": [[1.0, 0.9, np.float32(1.25)]],
            "options": {"mode": "facade", "unseen_rgb": [255, 0, 255]}, "rects": rects,
            "notes": "été", "empty": []}
    text = sidecar_text(info)
    want = json.loads(json.dumps(info, default=lambda o: o.item()))
    assert json.loads(text) == want
    lines = text.splitlines()
    assert sum(line.strip().startswith('{"name": "facade_') for line in lines) == len(rects)
    assert '"notes": "été"' in text                      # UTF-8, not \u escapes
    with pytest.raises(ValueError):
        sidecar_text({"x": float("nan")})
