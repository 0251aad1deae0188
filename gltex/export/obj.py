"""Wavefront OBJ + MTL + one PNG per used texture.

Frames and units
    ``v`` lines are the input vertices exactly: absolute world coordinates (Z up, CRS units),
    full float64 precision (Python repr, round-trips bit for bit), same order, so OBJ face
    indices are input vertex indices + 1. OBJ has no origin: ``model.origin`` is not used.

Textures
    One ``vt`` per triangle corner (corner k of face f is vt number 3 f + k + 1), OBJ convention
    (0, 0) = bottom-left of the image: ``vt u (1 - v)`` from the glTF-convention ``face_uvs``.
    Untextured faces get their vt too (kept uniform for readers) and the material
    ``gltex_untextured`` (grey, no map). Materials ``map_Kd`` the PNG written next to the .obj.

Order
    Faces are written in input order; ``usemtl`` switches whenever the texture changes, so the
    i-th ``f`` line is input face i.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gltex.export import atomic

UNTEXTURED = "gltex_untextured"


def material_names(model) -> dict[int, str]:
    """``{texture index (or -1): unique OBJ/MTL material name}`` for the textures in use."""
    names: dict[int, str] = {}
    for k in atomic.used_textures(model):
        name, i = f"mat_{atomic.safe_name(model.texture_names[k])}", 1
        while name in names.values():
            name, i = f"mat_{atomic.safe_name(model.texture_names[k])}_{i}", i + 1
        names[k] = name
    names[-1] = UNTEXTURED
    return names


def _mtl_text(model, mats: dict[int, str], pngs: dict[int, str]) -> str:
    lines = ["# gltex MTL: textures are photos, so no shading terms beyond the diffuse map", ""]
    for k in atomic.used_textures(model):
        lines += [f"newmtl {mats[k]}", "Ka 1 1 1", "Kd 1 1 1", "Ks 0 0 0", "d 1", "illum 1",
                  f"map_Kd {pngs[k]}", ""]
    if (model.face_texture == -1).any():
        lines += [f"newmtl {UNTEXTURED}", "Ka 0.8 0.8 0.8", "Kd 0.8 0.8 0.8", "Ks 0 0 0", "d 1",
                  "illum 1", ""]
    return "\n".join(lines)


def _obj_text(model, mtl_name: str, mats: dict[int, str]) -> str:
    out = ["# gltex OBJ: absolute world coordinates, Z up; vt origin bottom-left",
           f"# faces: {model.n_faces}, input order kept", f"mtllib {mtl_name}", "o gltex_model"]
    out += [f"v {x!r} {y!r} {z!r}" for x, y, z in model.vertices.tolist()]
    uv = model.face_uvs.reshape(-1, 2)
    out += [f"vt {u!r} {t!r}" for u, t in np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]).tolist()]
    faces = (model.faces + 1).tolist()
    current = None
    for f, (a, b, c) in enumerate(faces):
        k = int(model.face_texture[f])
        if k != current:
            out.append(f"usemtl {mats[k]}")
            current = k
        t = 3 * f + 1
        out.append(f"f {a}/{t} {b}/{t + 1} {c}/{t + 2}")
    out.append("")
    return "\n".join(out)


def export_obj(model, path: str | Path) -> Path:
    """Write ``path`` (.obj) with ``<stem>.mtl`` and the PNGs beside it; return ``path``.

    All files are staged and moved into place together, the .obj last.
    """
    path = Path(path)
    atomic.check_exportable(model)
    pngs = atomic.texture_file_names(model, path.stem)
    mats = material_names(model)
    mtl_name = f"{atomic.safe_name(path.stem)}.mtl"
    with atomic.staged_output(path) as stage:
        for k, name in pngs.items():
            stage.write_bytes(name, atomic.encode_png(model.textures[k]))
        stage.write_text(mtl_name, _mtl_text(model, mats, pngs))
        stage.write_text(path.name, _obj_text(model, mtl_name, mats))
    return path
