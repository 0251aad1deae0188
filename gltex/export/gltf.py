"""glTF 2.0 binary (.glb) export, written directly (JSON chunk + BIN chunk, PNGs embedded).

Frames and units
    glTF is Y-up. The world's up is ``model.up`` (the scene's: +Z when georeferenced, else
    estimated from the cameras or given, gltex.up), and the scene's root node carries the
    rotation ``root_rotation(up)`` that takes it to glTF's +Y, so viewers show the model
    upright: ``Y_UP_FROM_Z @ gltex.up.level_rotation(up)``, the smallest rotation taking up to
    +Z followed by the -90 degrees about X that takes (x, y, z) to glTF (x, z, -y). For up = +Z
    it is that -90 degrees about X alone, written exactly, and readers that apply node
    transforms get glTF coordinates from which ``gltex.mesh.gltf_to_world`` (what ``load_mesh``
    applies) gives back the input world coordinates exactly as they were; for any other up
    they get the levelled world, ``level_rotation(up) @ X`` (``gltex.render.preview`` turns it
    back). ``asset.extras.gltex`` states ``up`` (the world up vector of the data) and, when it
    is +Z, ``up_axis`` "Z".
    POSITION is float32 *relative* to ``model.origin``; the float64 origin is the node's
    ``translation`` (JSON numbers keep full float64 precision), so absolute UTM coordinates
    survive to float32 precision of the offsets (~1e-5 m for a 100 m building).

Textures
    UVs are glTF's own convention (0, 0 = top-left), written unchanged. One primitive per used
    texture, plus one untextured primitive (plain lit grey material) when any face_texture is -1.
    Textured materials are KHR_materials_unlit (the textures are photos: lighting is already in
    them) with alphaMode MASK, cutoff 0.5: texels no photo saw (alpha 0) are cut out, all others
    are opaque. MASK rather than BLEND because the alpha is binary coverage, not translucency,
    and BLEND would force viewers into order-dependent transparency sorting and disable depth
    writes. Materials are double-sided (input winding is not guaranteed to face outwards).

Order
    Corners are split into glTF vertices per (input vertex, uv) pair within a primitive (identical
    corners share a vertex). Each primitive keeps its faces in input order, and
    ``meshes[0].extras.gltex.face_index[p][i]`` is the input face index of triangle i of
    primitive p (``texture_index[p]`` its texture, -1 = untextured), so input order is restorable.
"""

from __future__ import annotations

import json
import struct
from pathlib import Path

import numpy as np

from gltex.errors import InputError
from gltex.export import atomic

GLB_MAGIC = 0x46546C67
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
FLOAT, UNSIGNED_INT = 5126, 5125
UNTEXTURED_COLOR = [0.8, 0.8, 0.8, 1.0]


class _Bin:
    """The BIN chunk under construction: 4-byte aligned bufferViews."""

    def __init__(self):
        self.parts: list[bytes] = []
        self.length = 0
        self.views: list[dict] = []

    def add(self, data: bytes, target: int | None = None) -> int:
        pad = (-self.length) % 4
        if pad:
            self.parts.append(b"\0" * pad)
            self.length += pad
        view = {"buffer": 0, "byteOffset": self.length, "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.parts.append(data)
        self.length += len(data)
        self.views.append(view)
        return len(self.views) - 1


_SQRT_HALF = 0.7071067811865476  # rotation quaternion -90 deg about X (x, y, z, w)
Y_UP_FROM_Z = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])  # (x, z, -y)


def root_rotation(up) -> tuple[np.ndarray, list[float]]:
    """The root node's rotation for a world whose up is ``up``: the (3, 3) matrix taking world
    to glTF coordinates (``up`` to +Y) and its glTF quaternion [x, y, z, w]; for up = +Z the
    -90 degrees about X, exactly."""
    from gltex.camera import quaternion_from_rotation
    from gltex.up import Z_UP, check_up, level_rotation

    up = check_up(up)
    if np.array_equal(up, Z_UP):
        return Y_UP_FROM_Z.copy(), [-_SQRT_HALF, 0.0, 0.0, _SQRT_HALF]
    M = Y_UP_FROM_Z @ level_rotation(up)
    w, x, y, z = quaternion_from_rotation(M)
    return M, [float(x), float(y), float(z), float(w)]


def split_corners(vertex_ids: np.ndarray, uvs: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """Deduplicate triangle corners.

    vertex_ids (c, 3) input vertex index per corner, uvs (c, 3, 2) or None. Returns
    ``corners`` (k,) the flat corner index (into ``vertex_ids.reshape(-1)``) that defines each
    new vertex, in order of first use, and ``indices`` (c, 3) the new vertex of each corner.
    """
    vid = vertex_ids.reshape(-1)
    if uvs is None:
        key = vid.astype(np.int64)
    else:
        # one 24-byte key per corner (vertex id, u, v as float64; -0.0 made +0.0 so that
        # equal values have equal bytes): a 1-D unique, 3x faster than unique(axis=0)
        cols = np.empty((vid.size, 3), np.float64)
        cols[:, 0] = vid
        cols[:, 1:] = uvs.reshape(-1, 2)
        cols[:, 1:] += 0.0
        key = cols.view(np.dtype((np.void, 24))).ravel()
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    return first[order], rank[inverse.reshape(-1)].reshape(-1, 3)


def build_glb(model) -> bytes:
    """The complete .glb file of ``model`` as bytes (see the module docstring for conventions)."""
    atomic.check_exportable(model)
    bin_ = _Bin()
    accessors: list[dict] = []
    materials: list[dict] = []
    images: list[dict] = []
    textures: list[dict] = []
    primitives: list[dict] = []
    face_index: list[list[int]] = []
    texture_index: list[int] = []

    def accessor(array: np.ndarray, type_: str, target: int, bounds: bool = False) -> int:
        comp = UNSIGNED_INT if array.dtype == np.uint32 else FLOAT
        acc = {"bufferView": bin_.add(np.ascontiguousarray(array).tobytes(), target),
               "componentType": comp, "count": int(array.shape[0]), "type": type_}
        if bounds:
            acc["min"] = [float(x) for x in array.min(axis=0)]
            acc["max"] = [float(x) for x in array.max(axis=0)]
        accessors.append(acc)
        return len(accessors) - 1

    groups = atomic.group_faces(model.face_texture)
    if -1 in groups:  # the untextured primitive comes last
        groups[-1] = groups.pop(-1)
    for k, fidx in groups.items():
        fv = model.faces[fidx]
        uvs = model.face_uvs[fidx] if k >= 0 else None
        corners, indices = split_corners(fv, uvs)
        pos = (model.vertices[fv.reshape(-1)[corners]] - model.origin).astype(np.float32)
        attributes = {"POSITION": accessor(pos, "VEC3", ARRAY_BUFFER, bounds=True)}
        if k >= 0:
            uv = uvs.reshape(-1, 2)[corners].astype(np.float32)
            attributes["TEXCOORD_0"] = accessor(uv, "VEC2", ARRAY_BUFFER)
            image = bin_.add(atomic.encode_png(model.textures[k]))
            images.append({"bufferView": image, "mimeType": "image/png",
                           "name": str(model.texture_names[k])})
            textures.append({"sampler": 0, "source": len(images) - 1})
            materials.append({
                "name": atomic.safe_name(model.texture_names[k]),
                "pbrMetallicRoughness": {"baseColorTexture": {"index": len(textures) - 1},
                                         "metallicFactor": 0.0, "roughnessFactor": 1.0},
                "extensions": {"KHR_materials_unlit": {}},
                "alphaMode": "MASK", "alphaCutoff": 0.5, "doubleSided": True})
        else:
            materials.append({
                "name": "gltex_untextured",
                "pbrMetallicRoughness": {"baseColorFactor": UNTEXTURED_COLOR,
                                         "metallicFactor": 0.0, "roughnessFactor": 1.0},
                "doubleSided": True})
        ind = accessor(indices.reshape(-1).astype(np.uint32), "SCALAR", ELEMENT_ARRAY_BUFFER)
        primitives.append({"attributes": attributes, "indices": ind,
                           "material": len(materials) - 1, "mode": 4})
        face_index.append(fidx.tolist())
        texture_index.append(int(k))

    up = [float(x) for x in getattr(model, "up", (0.0, 0.0, 1.0))]
    z_up = up == [0.0, 0.0, 1.0]
    extras = {"up": up, "origin": [float(x) for x in model.origin], "crs": model.crs,
              "n_faces": model.n_faces}
    if z_up:
        extras = {"up_axis": "Z", **extras}
    gltf: dict = {
        "asset": {"version": "2.0", "generator": "gltex", "extras": {"gltex": extras}},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "gltex_z_up_to_y_up" if z_up else "gltex_up_to_y_up",
                   "children": [1], "rotation": root_rotation(up)[1]},
                  {"name": "gltex_model", "mesh": 0,
                   "translation": [float(x) for x in model.origin]}],
        "meshes": [{"name": "gltex_model", "primitives": primitives,
                    "extras": {"gltex": {"face_index": face_index,
                                         "texture_index": texture_index}}}],
        "materials": materials,
        "accessors": accessors,
        "bufferViews": bin_.views,
        "buffers": [{"byteLength": bin_.length}],
    }
    if textures:
        gltf["extensionsUsed"] = ["KHR_materials_unlit"]
        gltf["images"] = images
        gltf["textures"] = textures
        gltf["samplers"] = [{"magFilter": 9729, "minFilter": 9987,
                             "wrapS": 33071, "wrapT": 33071}]
    return pack_glb(gltf, b"".join(bin_.parts))


def pack_glb(gltf: dict, bin_data: bytes) -> bytes:
    """GLB container: 12-byte header, JSON chunk padded with spaces, BIN chunk padded with zeros."""
    js = json.dumps(gltf, separators=(",", ":"), allow_nan=False).encode("utf-8")
    js += b" " * ((-len(js)) % 4)
    bin_data += b"\0" * ((-len(bin_data)) % 4)
    total = 12 + 8 + len(js) + 8 + len(bin_data)
    if total >= 2**32:
        raise InputError(f"model too large for one .glb ({total} bytes, the format's limit is 4 GiB)")
    return b"".join([struct.pack("<III", GLB_MAGIC, 2, total),
                     struct.pack("<II", len(js), CHUNK_JSON), js,
                     struct.pack("<II", len(bin_data), CHUNK_BIN), bin_data])


def unpack_glb(data: bytes, path: str | Path | None = None) -> tuple[dict, bytes]:
    """The (JSON dict, BIN chunk bytes) of a glTF 2.0 binary file: the inverse of
    :func:`pack_glb`. InputError (naming ``path``) when ``data`` is not a complete .glb."""
    if len(data) < 20:
        raise InputError("not a .glb file (too short)", path)
    magic, version, total = struct.unpack_from("<III", data, 0)
    if magic != GLB_MAGIC or version != 2 or total != len(data):
        raise InputError("not a complete glTF 2.0 binary file", path)
    jlen, jtype = struct.unpack_from("<II", data, 12)
    if jtype != CHUNK_JSON or 20 + jlen > len(data):
        raise InputError("the .glb's first chunk is not a complete JSON chunk", path)
    try:
        gltf = json.loads(data[20:20 + jlen])
    except ValueError as err:
        raise InputError(f"the .glb's JSON chunk does not parse: {err}", path) from err
    off = 20 + jlen
    if off + 8 > len(data):
        return gltf, b""
    blen, _ = struct.unpack_from("<II", data, off)
    return gltf, data[off + 8:off + 8 + blen]


def export_glb(model, path: str | Path) -> Path:
    """Write ``model`` as a .glb at ``path`` (atomically) and return the path."""
    path = Path(path)
    return atomic.atomic_write_bytes(path, build_glb(model))
