"""gltex.io.ply against trimesh's PLY reader (an independent parser) and real files.

Each flavour a tool writes (ASCII, binary little and big endian, extra vertex properties
such as normals and colours, extra elements before and after the faces, a scalar after the
face list, ``vertex_index`` for ``vertex_indices``, int and uint counts) is written here
with numpy's own byte layout and read by both readers; the vertices and faces must be
equal. Sceaux's meshes (written by OpenMVS) are compared too. A binary PLY mixing
polygon sizes, which trimesh's reader refuses, must read as its ASCII twin does.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gltex.errors import InputError
from gltex.io.ply import read_ply

SCEAUX = Path(__file__).resolve().parents[2] / "shared" / "real" / "sceaux"
RNG = np.random.default_rng(7)
VERTS = RNG.normal(size=(40, 3)) * 100 + [651000.0, 6862000.0, 35.0]
TRIS = RNG.integers(0, 40, (60, 3))


def _trimesh(path):
    """(vertices, faces) by trimesh's reader, from its raw elements (file order)."""
    from trimesh.exchange.ply import load_ply

    with open(path, "rb") as f:
        raw = load_ply(f, fix_texture=False, skip_materials=True)["metadata"]["_ply_raw"]
    v = np.column_stack([np.asarray(raw["vertex"]["data"][c], np.float64) for c in "xyz"])
    data = raw["face"]["data"]
    names = data.dtype.names if isinstance(data, np.ndarray) else tuple(data)
    col = data[next(n for n in ("vertex_indices", "vertex_index") if n in names)]
    if getattr(col, "dtype", None) is not None and col.dtype.names:
        col = col["f1"]
    return v, np.asarray(col).astype(np.int64)


def _write(path, fmt, verts, faces, *, coord="f8", count="u1", index="i4", extras=False,
           name="vertex_indices", face_scalar=False, order="<"):
    """A PLY of ``fmt`` ("ascii", "binary_little_endian", "binary_big_endian")."""
    names = {"f4": "float", "f8": "double", "u1": "uchar", "i4": "int", "u4": "uint"}
    head = ["ply", f"format {fmt} 1.0", "comment written by tests/test_ply.py"]
    if extras:
        head += ["element camera 1", "property float view_px", "property float view_py"]
    head += [f"element vertex {len(verts)}"]
    head += [f"property {names[coord]} {c}" for c in "xyz"]
    vfields = [(c, order + coord) for c in "xyz"]
    if extras:
        head += [f"property float n{c}" for c in "xyz"]
        head += [f"property uchar {c}" for c in ("red", "green", "blue")]
        vfields += [(f"n{c}", order + "f4") for c in "xyz"]
        vfields += [(c, "u1") for c in ("red", "green", "blue")]
    head += [f"element face {len(faces)}",
             f"property list {names[count]} {names[index]} {name}"]
    if face_scalar:
        head += ["property uchar flags"]
    if extras:
        head += ["element edge 2", "property int vertex1", "property int vertex2"]
    head += ["end_header"]
    text = "\n".join(head) + "\n"
    vrec = np.zeros(len(verts), vfields)
    for k, c in enumerate("xyz"):
        vrec[c] = verts[:, k]
    if extras:
        vrec["nx"], vrec["red"] = 0.5, 200
    if fmt == "ascii":
        body = "".join(" ".join(repr(float(x)) if isinstance(x, (float, np.floating))
                                else str(x) for x in r) + "\n" for r in vrec.tolist())
        if extras:
            body = "0.5 0.5\n" + body
        for f in faces:
            body += f"{len(f)} " + " ".join(map(str, f)) + (" 3" if face_scalar else "") + "\n"
        if extras:
            body += "0 1\n1 2\n"
        return Path(path).write_text(text + body)
    blob = b""
    if extras:
        blob += np.array([(0.5, 0.5)], [("a", order + "f4"), ("b", order + "f4")]).tobytes()
    blob += vrec.tobytes()
    for f in faces:
        blob += np.array([len(f)], order + count).tobytes() + np.asarray(f, order + index).tobytes()
        if face_scalar:
            blob += b"\x03"
    if extras:
        blob += np.array([0, 1, 1, 2], order + "i4").tobytes()
    Path(path).write_bytes(text.encode() + blob)


FLAVOURS = {
    "ascii": dict(fmt="ascii"),
    "ascii extras": dict(fmt="ascii", extras=True, face_scalar=True, name="vertex_index"),
    "binary le": dict(fmt="binary_little_endian"),
    "binary le float uint": dict(fmt="binary_little_endian", coord="f4", count="i4",
                                 index="u4"),
    "binary le extras": dict(fmt="binary_little_endian", extras=True, face_scalar=True),
    "binary be": dict(fmt="binary_big_endian", order=">"),
    "binary be extras": dict(fmt="binary_big_endian", order=">", extras=True, coord="f4",
                             name="vertex_index"),
}


@pytest.mark.parametrize("flavour", sorted(FLAVOURS))
def test_same_as_trimesh(tmp_path, flavour):
    path = tmp_path / "m.ply"
    _write(path, verts=VERTS, faces=TRIS, **FLAVOURS[flavour])
    v, f = read_ply(path)
    rv, rf = _trimesh(path)
    assert np.array_equal(v, rv)
    assert np.array_equal(f, rf) and f.shape == (len(TRIS), 3)
    coord = FLAVOURS[flavour].get("coord", "f8")
    np.testing.assert_array_equal(v, VERTS.astype(coord))
    np.testing.assert_array_equal(f, TRIS)


@pytest.mark.parametrize("name", ["mesh.ply", "mesh_refine.ply"])
def test_sceaux_meshes_same_as_trimesh(name):
    if not (SCEAUX / name).is_file():
        pytest.skip("the shared Sceaux data is not here")
    v, f = read_ply(SCEAUX / name)
    rv, rf = _trimesh(SCEAUX / name)
    assert np.array_equal(v, rv) and np.array_equal(f, rf)
    assert len(f) > 7000


@pytest.mark.parametrize("fmt", ["binary_little_endian", "binary_big_endian"])
def test_binary_mixed_polygons_read_as_the_ascii_twin(tmp_path, fmt):
    faces = [[0, 1, 2], [2, 3, 4, 5], [5, 6, 7], [1, 2, 3, 4, 5]]
    order = ">" if "big" in fmt else "<"
    _write(tmp_path / "b.ply", fmt, VERTS, faces, order=order, extras=True, face_scalar=True)
    _write(tmp_path / "a.ply", "ascii", VERTS, faces, extras=True, face_scalar=True)
    vb, fb = read_ply(tmp_path / "b.ply")
    va, fa = read_ply(tmp_path / "a.ply")
    assert np.array_equal(vb, va)
    assert [list(x) for x in fb] == [list(x) for x in fa] == faces


@pytest.mark.parametrize("content,message", [
    (b"plx\n", "not a PLY file"),
    (b"ply\nformat ascii 1.0\nelement vertex 1\n", "no end_header"),
    (b"ply\nformat zip 1.0\nend_header\n", "line 2: unknown PLY format"),
    (b"ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n",
     "line 4: bad property line"),
    (b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
     b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
     b"0 0 0\n1 0 oops\n3 0 1 1\n", "line 11: cannot parse vertex 1"),
    (b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
     b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
     b"0 0 0\n1 0 0\n", "truncated: header says 3 vertex records"),
    (b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
     b"property float y\nproperty float z\nend_header\n" + b"\x00" * 20, "truncated"),
])
def test_bad_files_name_the_problem(tmp_path, content, message):
    path = tmp_path / "bad.ply"
    path.write_bytes(content)
    with pytest.raises(InputError, match=message) as info:
        read_ply(path)
    assert info.value.path == path and "cannot read PLY file" in str(info.value)
