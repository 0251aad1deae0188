"""The occluders that are NOT in the mesh: the tree before the north wall, and a car.

A trunk (cylinder) and a lumpy canopy (a noise-displaced ellipsoidal icosphere), built in
the building frame, textured with bark and foliage. It is rendered together with the
building (same depth buffer) into the photos only, never into the evaluation views.

Two presets (``OCCLUDER_PRESETS``): "default", the tree 4.5 m in front of the wall (crown
radius 2.3 m), which hides each wall point from few photos; "hard", a tree 2.7 m in front
of it (crown radius 1.75 m, the case of issue 16), which hides parts of the wall in their
best photos, and a car-like box (4.2 x 1.8 x 1.5 m, ``CAR_PRESETS``) parked 1 m in front
of the main block's east wall (x = 20), its long side along the wall.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from gltex.sample.building import BuildingFrame
from gltex.sample.textures import bark_texture, car_textures, leaves_texture

TREE_XY = (7.0, 16.5)        # b frame: 4.5 m in front of the north wall (y = 12)
TRUNK_RADIUS = 0.2
TRUNK_TOP = 3.8
CANOPY_CENTRE_Z = 5.0
CANOPY_RADII = (2.3, 2.3, 2.0)


@dataclass(frozen=True)
class TreeShape:
    """Where the tree stands (b frame xy, metres) and its crown: centre height and radii."""

    xy: tuple = TREE_XY
    canopy_centre_z: float = CANOPY_CENTRE_Z
    canopy_radii: tuple = CANOPY_RADII


# b frame: the north wall is y = 12; "hard" stands 2.7 m in front of it
OCCLUDER_PRESETS = {"default": TreeShape(),
                    "hard": TreeShape((7.0, 14.7), 4.9, (1.75, 1.75, 1.6))}


@dataclass(frozen=True)
class CarShape:
    """A car-like box on the ground (b frame, metres): ``centre_xy`` of its footprint,
    ``size`` = (length along b-frame y, width along x, height)."""

    centre_xy: tuple
    size: tuple = (4.2, 1.8, 1.5)


# b frame: the east wall is x = 20; the car's near side is 1 m from it (x 21.0 .. 22.8)
CAR_PRESETS = {"hard": CarShape((21.9, 6.0))}


def tree_shape(preset: str) -> TreeShape:
    """The tree of an occluder preset; InputError for an unknown one."""
    if preset not in OCCLUDER_PRESETS:
        from gltex.errors import InputError
        raise InputError(f"unknown occluder preset {preset!r}, expected one of "
                         f"{sorted(OCCLUDER_PRESETS)}")
    return OCCLUDER_PRESETS[preset]


@dataclass(frozen=True, eq=False)
class Occluder:
    """Textured occluder geometry, world frame relative to the scene origin.

    vertices_rel (n, 3) float64, faces (m, 3) int64, uv (m, 3, 2) glTF per corner,
    face_texture (m,) int64 into ``textures`` (0 bark, 1 leaves), textures list of uint8.
    """

    vertices_rel: np.ndarray
    faces: np.ndarray
    uv: np.ndarray
    face_texture: np.ndarray
    textures: list

    @property
    def n_faces(self) -> int:
        return len(self.faces)


def _trunk(shape: TreeShape, segments=12, rings=4):
    cx, cy = shape.xy
    ang = np.arange(segments + 1) / segments * 2 * np.pi  # seam column duplicated
    zs = np.linspace(0.0, TRUNK_TOP, rings + 1)
    V, UV = [], []
    for z in zs:
        r = TRUNK_RADIUS * (1.15 - 0.15 * z / TRUNK_TOP)
        for k, a in enumerate(ang):
            V.append((cx + r * np.cos(a), cy + r * np.sin(a), z))
            UV.append((k / segments, 1.0 - z / TRUNK_TOP))
    V, UV = np.array(V), np.array(UV)
    n = segments + 1
    F = []
    for j in range(rings):
        for k in range(segments):
            a, b = j * n + k, j * n + k + 1
            c, d = a + n, b + n
            F += [(a, b, d), (a, d, c)]
    F = np.array(F)
    return V, F, UV[F]


def _canopy(seed: int, shape: TreeShape, subdivisions=3):
    sphere = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    dirs = np.asarray(sphere.vertices, np.float64)
    rng = np.random.default_rng([seed, 903])
    bump = np.zeros(len(dirs))
    for _ in range(7):  # a few random low-frequency lobes
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        bump += rng.uniform(0.03, 0.07) * np.cos(rng.uniform(2.0, 5.0) * dirs @ axis
                                                 + rng.uniform(0, 2 * np.pi))
    R, cz = shape.canopy_radii, shape.canopy_centre_z
    V = dirs * (1.0 + bump)[:, None] * np.array(R)
    V += np.array([shape.xy[0], shape.xy[1], cz])
    F = np.asarray(sphere.faces, np.int64)
    # planar (x, z) mapping onto the tiled foliage texture: no seam
    u = (V[:, 0] - (shape.xy[0] - 1.2 * R[0])) / (2.4 * R[0])
    v = ((cz + 1.2 * R[2]) - V[:, 2]) / (2.4 * R[2])
    return V, F, np.stack([u, v], 1)[F]


def _car(car: CarShape):
    """The box's five visible sides (no bottom), two triangles each, counter-clockwise
    seen from outside: (vertices (n, 3) b frame, faces, per-corner glTF UVs, face texture
    0 side / 1 end / 2 top of ``car_textures``)."""
    length, width, height = car.size
    c = np.array([car.centre_xy[0], car.centre_xy[1], 0.5 * height])
    half = {0: 0.5 * width, 1: 0.5 * length, 2: 0.5 * height}
    axes = np.eye(3)
    # (outward normal axis, sign, right axis, sign, texture): up = normal x right
    sides = [(0, 1, 1, 1, 0), (0, -1, 1, -1, 0), (1, 1, 0, -1, 1), (1, -1, 0, 1, 1),
             (2, 1, 1, 1, 2)]
    V, F, UV, T = [], [], [], []
    for na, ns, ra, rs, tex in sides:
        n, r = ns * axes[na], rs * axes[ra]
        up = np.cross(n, r)
        ua = int(np.flatnonzero(np.abs(up) > 0.5)[0])
        centre = c + n * half[na]
        k = len(V)
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):   # bottom-left first, CCW
            V.append(centre + a * half[ra] * r + b * half[ua] * up)
        uv = np.array([(0, 1), (1, 1), (1, 0), (0, 0)], np.float64)
        F += [(k, k + 1, k + 2), (k, k + 2, k + 3)]
        UV += [uv[[0, 1, 2]], uv[[0, 2, 3]]]
        T += [tex, tex]
    return np.array(V), np.array(F, np.int64), np.array(UV), np.array(T, np.int64)


def build_occluder(frame: BuildingFrame, seed: int, preset: str = "default") -> Occluder:
    """The tree of ``preset`` (``OCCLUDER_PRESETS``), and its car (``CAR_PRESETS``) if it
    has one, in the world frame (relative to ``frame.origin``). Face textures: 0 bark,
    1 leaves, then the car's side, end and top."""
    shape = tree_shape(preset)
    vt, ft, uvt = _trunk(shape)
    vc, fc, uvc = _canopy(seed, shape)
    V = np.concatenate([vt, vc])
    F = np.concatenate([ft, fc + len(vt)])
    UV = np.concatenate([uvt, uvc])
    tex = np.concatenate([np.zeros(len(ft), np.int64), np.ones(len(fc), np.int64)])
    textures = [bark_texture(seed), leaves_texture(seed)]
    car = CAR_PRESETS.get(preset)
    if car is not None:
        vk, fk, uvk, tk = _car(car)
        F = np.concatenate([F, fk + len(V)])
        V = np.concatenate([V, vk])
        UV = np.concatenate([UV, uvk])
        tex = np.concatenate([tex, tk + len(textures)])
        textures += car_textures(seed, car.size)
    return Occluder(frame.to_rel(V), F, UV, tex, textures)
