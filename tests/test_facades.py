"""gltex.facades: segmentation and frames checked against hand-built buildings with known planes."""

from __future__ import annotations

import numpy as np
import pytest

from gltex.errors import InputError
from gltex.facades import face_adjacency, segment_facades
from gltex.mesh import Mesh, load_mesh

UTM = np.array([500000.0, 6000000.0, 100.0])

# Unit cube corners: index = x + 2 y + 4 z. Two triangles per side, wound outward (checked by hand).
CUBE_FACES = [[0, 2, 1], [1, 2, 3],      # bottom, -Z
              [4, 5, 6], [5, 7, 6],      # top, +Z
              [0, 1, 5], [0, 5, 4],      # front, -Y
              [2, 6, 7], [2, 7, 3],      # back, +Y
              [0, 4, 6], [0, 6, 2],      # left, -X
              [1, 3, 7], [1, 7, 5]]      # right, +X
CUBE_CORNERS = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], float)


def box(size=(4.0, 3.0, 2.5), offset=UTM):
    return Mesh.from_arrays(CUBE_CORNERS * size + offset, CUBE_FACES)


def by_normal(seg, normal):
    hits = [f for f in seg.facades if np.allclose(f.normal, normal, atol=1e-9)]
    assert len(hits) == 1, [f.normal for f in seg.facades]
    return hits[0]


def test_box_gives_six_facades_with_known_planes_and_frames():
    seg = segment_facades(box())
    assert len(seg.facades) == 6
    # (normal, faces, area, kind, u, v, size u x v); u right and v up seen from outside.
    expected = [
        ((0, 0, -1), [0, 1], 12.0, "ground", (1, 0, 0), (0, -1, 0), (4, 3)),
        ((0, 0, 1), [2, 3], 12.0, "roof", (1, 0, 0), (0, 1, 0), (4, 3)),
        ((0, -1, 0), [4, 5], 10.0, "wall", (1, 0, 0), (0, 0, 1), (4, 2.5)),
        ((0, 1, 0), [6, 7], 10.0, "wall", (-1, 0, 0), (0, 0, 1), (4, 2.5)),
        ((-1, 0, 0), [8, 9], 7.5, "wall", (0, -1, 0), (0, 0, 1), (3, 2.5)),
        ((1, 0, 0), [10, 11], 7.5, "wall", (0, 1, 0), (0, 0, 1), (3, 2.5)),
    ]
    for i, (n, faces, area, kind, u, v, size) in enumerate(expected):
        f = seg.facades[i]      # order: decreasing area, ties by lowest face index
        assert f.facade_id == i and f.kind == kind
        np.testing.assert_array_equal(f.face_indices, faces)
        np.testing.assert_allclose(f.normal, n, atol=1e-12)
        np.testing.assert_allclose(f.u_axis, u, atol=1e-12)
        np.testing.assert_allclose(f.v_axis, v, atol=1e-12)
        np.testing.assert_allclose(np.cross(f.u_axis, f.v_axis), f.normal, atol=1e-12)
        assert f.area == pytest.approx(area)
        np.testing.assert_allclose(f.uv_max - f.uv_min, size, atol=1e-9)
        np.testing.assert_allclose(f.uv_min, -np.array(size) / 2, atol=1e-9)
        assert f.max_dist < 1e-9
        np.testing.assert_array_equal(seg.facade_of_face[faces], i)
        if kind == "wall":
            assert f.u_axis[2] == 0.0 and f.v_axis[2] == 1.0
    assert seg.facade_of_face.dtype == np.int32
    front = by_normal(seg, (0, -1, 0))
    np.testing.assert_allclose(front.point, UTM + [2.0, 0.0, 1.25], atol=1e-9)
    np.testing.assert_allclose(front.plane, [0, -1, 0, UTM[1]], atol=1e-9)


def test_to_uv_and_from_uv_are_inverse_and_match_the_plane():
    seg = segment_facades(box())
    rng = np.random.default_rng(1)
    for f in seg.facades:
        uv = rng.uniform(-5, 5, (50, 2))
        world = f.from_uv(uv)
        np.testing.assert_allclose(f.to_uv(world), uv, atol=1e-9)
        np.testing.assert_allclose(np.c_[world, np.ones(50)] @ f.plane, 0, atol=1e-6)
        corners = box().vertices[box().faces[f.face_indices]].reshape(-1, 3)
        np.testing.assert_allclose(f.from_uv(f.to_uv(corners)), corners, atol=1e-9)
        off_plane = world + 0.7 * f.normal                  # to_uv projects orthogonally
        np.testing.assert_allclose(f.to_uv(off_plane), uv, atol=1e-9)
    right = by_normal(seg, (1, 0, 0))                      # u = +Y, v = +Z on the x = 4 wall
    np.testing.assert_allclose(right.to_uv([UTM + [4, 3, 2.5]]), [[1.5, 1.25]], atol=1e-9)


def l_building(height=3.0):
    """Footprint (0,0) (4,0) (6,0) (6,1.5) (4,1.5) (4,3) (0,3), counter-clockwise: two boxes glued
    along x = 4, so the south wall is two rectangles sharing the edge at x = 4."""
    ring = [(0, 0), (4, 0), (6, 0), (6, 1.5), (4, 1.5), (4, 3), (0, 3)]
    verts = [(x, y, 0.0) for x, y in ring] + [(x, y, height) for x, y in ring]
    faces = []
    for p in range(7):
        q = (p + 1) % 7
        faces += [[p, q, q + 7], [p, q + 7, p + 7]]
    roof = [[0, 1, 4], [0, 4, 5], [0, 5, 6], [1, 2, 3], [1, 3, 4]]
    faces += [[a + 7, b + 7, c + 7] for a, b, c in roof] + [[a, c, b] for a, b, c in roof]
    return Mesh.from_arrays(verts, faces)


def test_l_building_merges_coplanar_neighbours_only():
    mesh = l_building()
    seg = segment_facades(mesh)
    got = sorted((tuple(np.round(f.normal, 9) + 0.0), round(f.area, 9)) for f in seg.facades)
    expected = sorted([((0, -1, 0), 18.0), ((1, 0, 0), 4.5), ((0, 1, 0), 6.0), ((1, 0, 0), 4.5),
                       ((0, 1, 0), 12.0), ((-1, 0, 0), 9.0), ((0, 0, 1), 15.0),
                       ((0, 0, -1), 15.0)])
    assert got == expected
    south = by_normal(seg, (0, -1, 0))
    np.testing.assert_array_equal(south.face_indices, [0, 1, 2, 3])
    np.testing.assert_allclose(south.uv_max - south.uv_min, [6.0, 3.0])
    roof = by_normal(seg, (0, 0, 1))
    np.testing.assert_array_equal(roof.face_indices, np.arange(14, 19))
    np.testing.assert_allclose(roof.u_axis, [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(roof.uv_max - roof.uv_min, [6.0, 3.0])
    assert (seg.facade_of_face >= 0).all()
    only_big = segment_facades(mesh, min_faces=3)
    assert sorted(f.area for f in only_big.facades) == [15.0, 15.0, 18.0]
    assert (only_big.facade_of_face == -1).sum() == mesh.n_faces - 14


def quad(x0, x1, z0=0.0, z1=1.0, y=0.0):
    """Two triangles in the plane y = const, normal -Y."""
    return [(x0, y, z0), (x1, y, z0), (x1, y, z1), (x0, y, z1)], [[0, 1, 2], [0, 2, 3]]


def join(*parts):
    verts, faces = [], []
    for v, f in parts:
        faces += [[i + len(verts) for i in t] for t in f]
        verts += v
    return Mesh.from_arrays(verts, faces)


def test_coplanar_walls_that_are_not_connected_stay_separate():
    seg = segment_facades(join(quad(0, 1), quad(2, 3)))
    assert len(seg.facades) == 2
    np.testing.assert_array_equal(seg.facade_of_face, [0, 0, 1, 1])
    np.testing.assert_allclose(seg.facades[0].plane, seg.facades[1].plane, atol=1e-12)
    corner = segment_facades(join(quad(0, 1), quad(1, 2, z0=1.0, z1=2.0)))   # one shared vertex
    assert len(corner.facades) == 2


def test_duplicated_vertices_along_a_seam_still_connect():
    seg = segment_facades(join(quad(0, 1), quad(1, 2)))   # no shared vertex index at x = 1
    assert len(seg.facades) == 1
    np.testing.assert_allclose(seg.facades[0].size, [2.0, 1.0])


def noisy_wall(noise, n=21, step=0.5, seed=0):
    rng = np.random.default_rng(seed)
    x, z = np.meshgrid(np.arange(n) * step, np.arange(n) * step, indexing="ij")
    y = rng.uniform(-noise, noise, x.shape)
    verts = np.stack([x, y, z], axis=-1).reshape(-1, 3) + UTM
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                            np.stack([a, c, d], -1).reshape(-1, 3)])
    return Mesh.from_arrays(verts, faces)


def test_noisy_plane_below_dist_tol_is_one_facade():
    mesh = noisy_wall(noise=0.005)
    seg = segment_facades(mesh, dist_tol=0.02)
    assert len(seg.facades) == 1 and (seg.facade_of_face == 0).all()
    f = seg.facades[0]
    assert f.kind == "wall" and f.max_dist < 0.02
    assert np.degrees(np.arccos(f.normal @ [0, -1, 0])) < 0.5
    np.testing.assert_allclose(f.size, [10.0, 10.0], atol=0.05)
    strict = segment_facades(mesh, dist_tol=0.002)        # the same noise above dist_tol splits
    assert len(strict.facades) > 1


def test_pitched_roof_and_steep_plane_frames():
    s, c = np.sin(np.radians(30)), np.cos(np.radians(30))
    # A roof plane rising 30 degrees towards +Y from the eave along X; normal (0, -s, c).
    roof = Mesh.from_arrays([(0, 0, 0), (5, 0, 0), (5, 2 * c, 2 * s), (0, 2 * c, 2 * s)],
                            [[0, 1, 2], [0, 2, 3]])
    f = segment_facades(roof).facades[0]
    assert f.kind == "roof"
    np.testing.assert_allclose(f.normal, [0, -s, c], atol=1e-12)
    np.testing.assert_allclose(f.u_axis, [1, 0, 0], atol=1e-12)          # along the eave
    np.testing.assert_allclose(f.v_axis, [0, c, s], atol=1e-12)          # up the slope
    np.testing.assert_allclose(f.size, [5.0, 2.0], atol=1e-12)
    # A plane 70 degrees steep is a wall; its v is the in-plane direction closest to +Z.
    s, c = np.sin(np.radians(70)), np.cos(np.radians(70))
    steep = Mesh.from_arrays([(0, 0, 0), (3, 0, 0), (3, c, s), (0, c, s)], [[0, 1, 2], [0, 2, 3]])
    f = segment_facades(steep).facades[0]
    assert f.kind == "wall"
    np.testing.assert_allclose(f.v_axis, [0, c, s], atol=1e-12)


def test_flat_roof_u_follows_its_rotated_edges():
    a = np.radians(30)
    rot = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    mesh = Mesh.from_arrays(CUBE_CORNERS * (8.0, 3.0, 2.0) @ rot.T + UTM, CUBE_FACES)
    seg = segment_facades(mesh)
    roof = by_normal(seg, (0, 0, 1))
    np.testing.assert_allclose(roof.u_axis, [np.cos(a), np.sin(a), 0], atol=1e-9)
    np.testing.assert_allclose(roof.v_axis, [-np.sin(a), np.cos(a), 0], atol=1e-9)
    np.testing.assert_allclose(roof.size, [8.0, 3.0], atol=1e-9)
    ground = by_normal(seg, (0, 0, -1))
    np.testing.assert_allclose(ground.u_axis, [np.cos(a), np.sin(a), 0], atol=1e-9)


def test_up_vector_swaps_roof_and_ground():
    seg = segment_facades(box(), up=(0, 0, -1))
    assert by_normal(seg, (0, 0, 1)).kind == "ground"
    assert by_normal(seg, (0, 0, -1)).kind == "roof"
    wall = by_normal(seg, (0, -1, 0))
    np.testing.assert_allclose(wall.v_axis, [0, 0, -1], atol=1e-12)
    with pytest.raises(InputError):
        segment_facades(box(), up=(0, 0, 0))


def cylinder(sections, rings=4, radius=5.0, ring_height=2.0):
    """An open cylinder around the Z axis, quads split in two, normals outward."""
    t = np.arange(sections) * 2 * np.pi / sections
    z = np.arange(rings + 1) * ring_height
    verts = np.stack(np.broadcast_arrays(radius * np.cos(t)[None], radius * np.sin(t)[None],
                                         z[:, None]), -1).reshape(-1, 3)
    i = np.arange(sections)
    faces = []
    for r in range(rings):
        a, b = r * sections + i, r * sections + (i + 1) % sections
        faces += [np.stack([a, b, b + sections], 1), np.stack([a, b + sections, a + sections], 1)]
    return Mesh.from_arrays(verts, np.concatenate(faces))


def test_cylinder_breaks_into_bounded_pieces_without_hanging():
    mesh = cylinder(720)                                  # 0.5-degree steps
    seg = segment_facades(mesh, angle_tol_deg=5.0, dist_tol=0.02)
    assert (seg.facade_of_face >= 0).all()
    assert 18 <= len(seg.facades) <= 72                   # each spans 5 to 20 degrees of arc
    for f in seg.facades:
        cos = mesh.face_normals[f.face_indices] @ f.normal
        assert np.degrees(np.arccos(cos.min())) <= 10.0
        assert f.kind == "wall" and abs(f.normal[2]) < 1e-12
    coarse = segment_facades(cylinder(45), angle_tol_deg=5.0, dist_tol=10.0)
    assert len(coarse.facades) == 45                      # 8-degree steps exceed angle_tol
    assert all(len(f.face_indices) == 8 for f in coarse.facades)


def test_zero_area_faces_belong_to_no_facade():
    v, f = quad(0, 1)
    mesh = Mesh.from_arrays(v, f + [[0, 1, 1]])
    seg = segment_facades(mesh)
    np.testing.assert_array_equal(seg.facade_of_face, [0, 0, -1])


def test_face_adjacency_of_a_closed_box():
    pairs = face_adjacency(box())
    assert len(pairs) == 18                               # 12 triangles, 18 edges, each shared
    assert (pairs[:, 0] < pairs[:, 1]).all()
    np.testing.assert_array_equal(np.bincount(pairs.ravel(), minlength=12), 3)
    assert [0, 1] in pairs.tolist() and [4, 5] in pairs.tolist()


def test_segmentation_is_deterministic():
    mesh = noisy_wall(noise=0.05, seed=3)
    a, b = segment_facades(mesh), segment_facades(mesh)
    np.testing.assert_array_equal(a.facade_of_face, b.facade_of_face)
    assert len(a.facades) > 1
    areas = [f.area for f in a.facades]
    assert areas == sorted(areas, reverse=True)
    for fa, fb in zip(a.facades, b.facades):
        np.testing.assert_array_equal(fa.normal, fb.normal)
        np.testing.assert_array_equal(fa.face_indices, np.flatnonzero(a.facade_of_face
                                                                       == fa.facade_id))


def test_single_triangle_and_all_degenerate_meshes():
    one = segment_facades(Mesh.from_arrays([(0, 0, 0), (1, 0, 0), (0, 0, 1)], [[0, 1, 2]]))
    assert len(one.facades) == 1 and one.facades[0].area == pytest.approx(0.5)
    flat = segment_facades(Mesh.from_arrays([(0, 0, 0), (1, 0, 0), (2, 0, 0)], [[0, 1, 2]]))
    assert flat.facades == () and flat.facade_of_face.tolist() == [-1]


def test_real_mesh_segments_every_face(sceaux):
    mesh, _ = load_mesh(sceaux / "mesh.ply")
    seg = segment_facades(mesh, dist_tol=0.01, up=(0, 0, -1))     # the scene's up is about -Z
    assert (seg.facade_of_face >= 0).all()
    counts = np.bincount(seg.facade_of_face, minlength=len(seg.facades))
    assert counts.tolist() == [len(f.face_indices) for f in seg.facades]
    assert all(f.max_dist < 0.03 for f in seg.facades)
