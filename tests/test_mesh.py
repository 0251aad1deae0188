"""gltex.mesh: loading keeps the file's vertex and face order; bad input raises InputError.

The reference files are written by hand here (text, or bytes packed with struct), never by
trimesh's exporters, and the expected arrays are typed out.
"""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest

from gltex.errors import InputError
from gltex.mesh import Mesh, build_mesh, gltf_to_world, load_mesh

# Duplicate positions (0 and 2), an unreferenced vertex (4) and faces out of any natural order:
# a loader that merges, sorts or drops anything changes these arrays.
VERTS = np.array([[1, 0, 0], [0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5], [1, 1, 0]], float)
# File faces: triangle, quad (in the middle), triangle. Quad (1, 0, 5, 3) is a unit square.
TRIS_OUT = [[2, 3, 1], [1, 0, 5], [1, 5, 3], [0, 5, 3]]   # the quad fans from its first vertex
FILE_FACE = [0, 1, 1, 2]


def write(path, text):
    path.write_text(text)
    return path


def obj_text(verts, faces):
    return "".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in verts) + "".join(
        "f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces)


def test_obj_order_kept_through_groups_materials_and_uv_indices(tmp_path):
    p = write(tmp_path / "m.obj", "# comment\nmtllib none.mtl\n"
              + "".join(f"v {x} {y} {z}\n" for x, y, z in VERTS)
              + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
              + "o first\nusemtl B\nf 3/1/1 4/2/1 2/3/1\n"
              + "g other\nusemtl A\nf 2//1 1//1 6//1 4//1\n"
              + "o second\nusemtl B\nf -6/1 -1/2 -3/3\n")    # negative: 1, 6, 4
    mesh, report = load_mesh(p, degenerate="keep")
    np.testing.assert_array_equal(mesh.vertices, VERTS)
    np.testing.assert_array_equal(mesh.faces, TRIS_OUT)
    np.testing.assert_array_equal(report.file_face, FILE_FACE)
    assert report.n_file_faces == 3 and report.n_triangles == 4
    assert report.n_unreferenced_vertices == 1
    assert mesh.source == p


def test_ply_ascii_order_kept(tmp_path):
    header = ("ply\nformat ascii 1.0\ncomment hand written\nelement vertex 6\nproperty float x\n"
              "property float y\nproperty float z\nelement face 3\n"
              "property list uchar int vertex_indices\nend_header\n")
    p = write(tmp_path / "m.ply", header + "".join(f"{x} {y} {z}\n" for x, y, z in VERTS)
              + "3 2 3 1\n4 1 0 5 3\n3 0 5 3\n")
    mesh, report = load_mesh(p)
    np.testing.assert_array_equal(mesh.vertices, VERTS)
    np.testing.assert_array_equal(mesh.faces, TRIS_OUT)
    np.testing.assert_array_equal(report.file_face, FILE_FACE)


def binary_ply(verts, faces, coord="double"):
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty %s x\n"
              "property %s y\nproperty %s z\nelement face %d\n"
              "property list uchar int vertex_indices\nend_header\n"
              % (len(verts), coord, coord, coord, len(faces))).encode()
    fmt = "<3d" if coord == "double" else "<3f"
    body = b"".join(struct.pack(fmt, *v) for v in verts)
    for f in faces:
        body += struct.pack(f"<B{len(f)}i", len(f), *f)
    return header + body


def test_ply_binary_double_keeps_survey_coordinates_exactly(tmp_path):
    verts = VERTS * 0.001 + [512345.678, 5432109.876, 123.456]
    p = tmp_path / "m.ply"
    p.write_bytes(binary_ply(verts, TRIS_OUT))
    mesh, report = load_mesh(p, degenerate="keep")
    np.testing.assert_array_equal(mesh.vertices, verts)
    np.testing.assert_array_equal(mesh.faces, TRIS_OUT)


def test_ply_binary_with_mixed_polygons_loads_as_the_off_file_does(tmp_path):
    """A binary PLY mixing triangles and a quad (read face by face; trimesh's reader
    refuses it) gives the triangles, order and file faces the OFF file below does."""
    p = tmp_path / "mixed.ply"
    p.write_bytes(binary_ply(VERTS, [[2, 3, 1], [1, 0, 5, 3], [0, 5, 3]], coord="float"))
    mesh, report = load_mesh(p)
    np.testing.assert_array_equal(mesh.vertices, VERTS.astype(np.float32))
    np.testing.assert_array_equal(mesh.faces, TRIS_OUT)
    np.testing.assert_array_equal(report.file_face, FILE_FACE)


def test_off_order_kept_with_comments_and_colours(tmp_path):
    p = write(tmp_path / "m.off", "COFF\n# a comment\n6 3 0\n"
              + "".join(f"{x} {y} {z} 255 0 0 255\n" for x, y, z in VERTS)
              + "3 2 3 1\n4 1 0 5 3  # quad\n3 0 5 3 10 20 30\n")
    mesh, report = load_mesh(p)
    np.testing.assert_array_equal(mesh.vertices, VERTS)
    np.testing.assert_array_equal(mesh.faces, TRIS_OUT)
    np.testing.assert_array_equal(report.file_face, FILE_FACE)


def glb_bytes(nodes, meshes):
    """A GLB packed by hand. meshes: [(positions (n,3), indices (m,3))]; nodes: [dict]."""
    blob, views, accessors, gl_meshes = b"", [], [], []
    for pos, idx in meshes:
        pos, idx = np.asarray(pos, "<f4"), np.asarray(idx, "<u4")
        for arr, target, kind, comp in ((pos, 34962, "VEC3", 5126), (idx, 34963, "SCALAR", 5125)):
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": arr.nbytes,
                          "target": target})
            acc = {"bufferView": len(views) - 1, "componentType": comp, "type": kind,
                   "count": len(arr) if kind == "VEC3" else arr.size}
            if kind == "VEC3":
                acc.update(min=pos.min(0).tolist(), max=pos.max(0).tolist())
            accessors.append(acc)
            blob += arr.tobytes()
        gl_meshes.append({"primitives": [{"attributes": {"POSITION": len(accessors) - 2},
                                          "indices": len(accessors) - 1, "mode": 4}]})
    doc = {"asset": {"version": "2.0"}, "scene": 0,
           "scenes": [{"nodes": list(range(len(nodes)))}], "nodes": nodes, "meshes": gl_meshes,
           "buffers": [{"byteLength": len(blob)}], "bufferViews": views, "accessors": accessors}
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(js) + 8 + len(blob)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js
            + struct.pack("<I4s", len(blob), b"BIN\0") + blob)


def test_glb_nodes_concatenated_by_name_with_transforms_and_y_up(tmp_path):
    wall = ([[0, 0, 0], [2, 0, 0], [2, 0, 0], [0, 1, 0]], [[0, 1, 3], [2, 3, 0]])
    roof = ([[0, 3, 0], [1, 3, 0], [0, 3, -1]], [[0, 1, 2]])
    nodes = [{"name": "b_wall", "mesh": 0, "translation": [10, 0, 0]},
             {"name": "a_roof", "mesh": 1},
             {"name": "c_mirror", "mesh": 1, "scale": [-1, 1, 1]}]
    p = tmp_path / "m.glb"
    p.write_bytes(glb_bytes(nodes, [wall, roof]))
    mesh, report = load_mesh(p, degenerate="keep")
    assert report.geometries == ("a_roof", "b_wall", "c_mirror")
    # glTF (x, y, z) -> world (x, -z, y), after the node transform, in node-name order.
    expected_v = [[0, 0, 3], [1, 0, 3], [0, 1, 3],                              # a_roof
                  [10, 0, 0], [12, 0, 0], [12, 0, 0], [10, 0, 1],               # b_wall
                  [0, 0, 3], [-1, 0, 3], [0, 1, 3]]                             # c_mirror
    np.testing.assert_array_equal(mesh.vertices, expected_v)
    # The mirrored copy has its winding reversed, so its normal still points the same way.
    np.testing.assert_array_equal(mesh.faces, [[0, 1, 2], [3, 4, 6], [5, 6, 3], [7, 9, 8]])
    np.testing.assert_allclose(mesh.face_normals[[0, 1, 3]], [[0, 0, 1], [0, -1, 0], [0, 0, 1]])
    raw, _ = load_mesh(p, gltf_y_up=False)
    np.testing.assert_array_equal(raw.vertices[:4], [[0, 3, 0], [1, 3, 0], [0, 3, -1], [10, 0, 0]])


def test_gltf_to_world_is_a_proper_rotation():
    np.testing.assert_array_equal(gltf_to_world([[1, 2, 3]]), [[1, -3, 2]])
    np.testing.assert_array_equal(gltf_to_world([[0, 1, 0]]), [[0, 0, 1]])   # glTF up -> +Z


def test_non_convex_polygon_is_ear_clipped(tmp_path):
    # An L-shaped face (area 3) listed from a vertex whose fan would leave the polygon.
    ring = [(2, 0), (2, 1), (1, 1), (1, 2), (0, 2), (0, 0)]
    p = write(tmp_path / "l.obj", obj_text([(x, y, 0.0) for x, y in ring], [range(6)]))
    mesh, report = load_mesh(p, degenerate="error")
    assert mesh.n_faces == 4
    assert set(mesh.faces.ravel()) == set(range(6))
    np.testing.assert_allclose(mesh.face_areas.sum(), 3.0)
    np.testing.assert_allclose(mesh.face_normals, np.tile([0, 0, 1.0], (4, 1)))
    np.testing.assert_array_equal(report.file_face, [0, 0, 0, 0])


def test_degenerate_policies(tmp_path):
    verts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (2, 0, 0), (1, 1, 0)]
    faces = [(0, 1, 2), (0, 1, 3), (1, 4, 2), (2, 2, 4)]     # 1: collinear, 3: repeated index
    p = write(tmp_path / "deg.obj", obj_text(verts, faces))
    mesh, rep = load_mesh(p)                                  # "drop" is the default
    np.testing.assert_array_equal(mesh.faces, [[0, 1, 2], [1, 4, 2]])
    np.testing.assert_array_equal(rep.kept_faces, [0, 2])
    np.testing.assert_array_equal(rep.degenerate_faces, [1, 3])
    assert (rep.n_degenerate, rep.n_zero_area, rep.n_repeated_index, rep.dropped) == (2, 1, 1, True)
    np.testing.assert_array_equal(mesh.vertices, verts)      # vertices are never dropped
    mesh, rep = load_mesh(p, degenerate="keep")
    np.testing.assert_array_equal(mesh.faces, faces)
    np.testing.assert_array_equal(rep.degenerate_faces, [1, 3])
    assert not rep.dropped
    with pytest.raises(InputError, match=r"deg\.obj.*2 degenerate"):
        load_mesh(p, degenerate="error")
    with pytest.raises(InputError, match="degenerate must be"):
        load_mesh(p, degenerate="fix")


def test_near_collinear_at_survey_coordinates_is_degenerate():
    base = np.array([500000.1, 6000000.2, 10.3])
    verts = base + np.array([[0, 0, 0], [1, 1, 0], [2, 2, 0], [0, 1, 0]]) * 0.7
    _, rep = build_mesh(verts, [[0, 1, 2], [0, 1, 3]], degenerate="keep")
    np.testing.assert_array_equal(rep.degenerate_faces, [0])


@pytest.mark.parametrize("name,content,message", [
    ("garbage.ply", b"\x8f\x00\x13garbage" * 40, "cannot read PLY"),
    ("garbage.glb", b"\x8f\x00\x13garbage" * 40, "cannot read glTF"),
    ("garbage.obj", b"\x8f\x00\x13garbage" * 40, "binary data"),
    ("garbage.off", b"\x8f\x00\x13garbage" * 40, "binary data"),
    ("text.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n", "truncated"),
    ("empty.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"),
    ("empty.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  b"property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                  b"end_header\n0 0 0\n1 0 0\n0 1 0\n", "no faces"),
    ("nan.obj", b"v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "not finite"),
    ("inf.off", b"OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "not finite"),
    ("range.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "out of range"),
    ("range.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  b"property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                  b"end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "out of range"),
    ("zero.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "index 0"),
    ("line.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n", "fewer than 3"),
    ("bowtie.obj", b"v 0 0 0\nv 1 1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n", "cannot be triangulated"),
    ("parse.obj", b"v 0 0 zero\n", "line 1"),
    ("alldeg.obj", b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "no faces left"),
    ("model.stl", b"solid x\nendsolid x\n", "unsupported mesh format"),
])
def test_bad_files_raise_input_error_naming_the_file(tmp_path, name, content, message):
    p = tmp_path / name
    p.write_bytes(content)
    with pytest.raises(InputError, match=message) as info:
        load_mesh(p)
    assert name in str(info.value)
    assert info.value.path == p


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(InputError, match="does not exist") as info:
        load_mesh(tmp_path / "nowhere.ply")
    assert "nowhere.ply" in str(info.value)
    with pytest.raises(InputError, match="not a file"):
        load_mesh(tmp_path)


def test_from_arrays_validates():
    tri = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    for verts, faces, message in [
        ([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], "shape"),
        ([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0]], [[0, 1, 2]], "not finite"),
        (tri, [[0, 1, 3]], "out of range"),
        (tri, [[0, -1, 2]], "out of range"),
        (tri, [[0.0, 1.0, 2.0]], "integers"),
        (tri, np.zeros((0, 3), int), "no faces"),
        (tri, [[0, 1, 2, 0]], "triangles"),
    ]:
        with pytest.raises(InputError, match=message):
            Mesh.from_arrays(verts, faces, source="in_memory.ply")


def test_mesh_arrays_are_read_only_copies():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    f = np.array([[0, 1, 2]], np.int32)
    mesh = Mesh.from_arrays(v, f)
    v[0, 0] = 9.0
    assert mesh.vertices[0, 0] == 0.0 and mesh.faces.dtype == np.int64
    for arr in (mesh.vertices, mesh.faces, mesh.face_normals, mesh.face_areas, mesh.triangles):
        with pytest.raises(ValueError):
            arr[0] = 1


def test_geometry_helpers_against_hand_values():
    # A 3-4-5 right triangle in the plane x = 2, wound so the normal is +X, and one clockwise.
    v = [[2, 0, 0], [2, 3, 0], [2, 0, 4], [5, 5, 5]]
    mesh = Mesh.from_arrays(v, [[0, 1, 2], [0, 2, 1]])
    assert (mesh.n_vertices, mesh.n_faces) == (4, 2)
    np.testing.assert_allclose(mesh.face_areas, [6.0, 6.0])
    np.testing.assert_allclose(mesh.face_normals, [[1, 0, 0], [-1, 0, 0]])
    np.testing.assert_array_equal(mesh.triangles[1], [[2, 0, 0], [2, 0, 4], [2, 3, 0]])


def test_origin_keeps_survey_coordinates_exact_in_float32():
    v = np.array([[500123.25, 6001234.5, 87.125], [500163.5, 6001270.0, 97.5],
                  [500140.0, 6001300.25, 90.0]])
    mesh = Mesh.from_arrays(v, [[0, 1, 2]])
    origin = mesh.default_origin()
    np.testing.assert_array_equal(origin, [500143.0, 6001267.0, 92.0])
    rel = mesh.relative_to(origin)
    assert rel.dtype == np.float32
    np.testing.assert_array_equal(rel, v - origin)           # quarter metres: exact in float32
    assert not np.array_equal(v.astype(np.float32), v)       # float32 without origin is not
    with pytest.raises(InputError):
        mesh.relative_to([0, 0])


def test_real_openmvs_ply_loads_with_its_documented_counts(sceaux):
    mesh, report = load_mesh(sceaux / "mesh.ply", degenerate="keep")
    assert (mesh.n_vertices, mesh.n_faces) == (7378, 14709)      # README of the scene
    assert report.n_file_faces == 14709
    lo, hi = mesh.vertices.min(0), mesh.vertices.max(0)           # "x -4.3..4.0, y -1.7..1.8"
    np.testing.assert_allclose([lo[0], hi[0], lo[1], hi[1]], [-4.3, 4.0, -1.7, 1.8], atol=0.15)
