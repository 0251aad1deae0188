"""COLLADA 1.4.1 (.dae) export with one PNG per used texture beside it.

Frames and units
    ``<up_axis>Z_UP</up_axis>``, ``<unit meter="1"/>`` (CRS units). The ``float_array`` of
    positions holds the input vertices *relative to* ``model.origin`` (float64 differences,
    written with full precision) and the single node has ``<translate>`` = origin, so readers
    that store vertices as float32 (most DCC tools) keep centimetres at UTM scale; a reader that
    applies node transforms gets the absolute world coordinates back. Vertex order is the input
    order (triangle indices are input vertex indices).

Textures
    One TEXCOORD per triangle corner (corner k of face f is texcoord 3 f + k); COLLADA's t axis
    starts at the bottom of the image like OBJ, so ``(s, t) = (u, 1 - v)``. One ``<triangles>``
    per material (used texture, then ``gltex_untextured`` for face_texture == -1), lambert
    effects with the texture as diffuse (no transparency: COLLADA importers disagree on it).

Order
    Faces keep input order within each ``<triangles>``; the geometry's
    ``<extra><technique profile="gltex"><face_index material="...">`` lists, per material, the
    input face index of each triangle.
"""

from __future__ import annotations

from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import xml.etree.ElementTree as ET

from gltex.export import atomic

NS = "http://www.collada.org/2005/11/COLLADASchema"
UNTEXTURED = "gltex_untextured"


def _e(parent, tag: str, text: str | None = None, **attrib) -> ET.Element:
    el = ET.SubElement(parent, tag, {k.rstrip("_"): str(v) for k, v in attrib.items()})
    if text is not None:
        el.text = text
    return el


def _floats(values: np.ndarray) -> str:
    return " ".join(repr(x) for x in values.reshape(-1).tolist())


def _ints(values: np.ndarray) -> str:
    return " ".join(str(x) for x in values.reshape(-1).tolist())


def _source(mesh, sid: str, data: np.ndarray, params: str) -> None:
    src = _e(mesh, "source", id=sid)
    _e(src, "float_array", _floats(data), id=f"{sid}-array", count=data.size)
    tc = _e(src, "technique_common")
    acc = _e(tc, "accessor", source=f"#{sid}-array", count=data.shape[0], stride=data.shape[1])
    for name in params:
        _e(acc, "param", name=name, type="float")


def build_collada(model, png_names: dict[int, str]) -> ET.ElementTree:
    """The COLLADA document of ``model``; ``png_names`` maps used texture -> PNG file name."""
    atomic.check_exportable(model)
    # un-namespaced tags + an explicit xmlns attribute: serialises as COLLADA's default namespace
    # without touching ElementTree's global prefix registry
    root = ET.Element("COLLADA", {"xmlns": NS, "version": "1.4.1"})
    asset = _e(root, "asset")
    _e(_e(asset, "contributor"), "authoring_tool", "gltex")
    now = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    _e(asset, "created", now)
    _e(asset, "modified", now)
    _e(asset, "unit", meter="1", name="meter")
    _e(asset, "up_axis", "Z_UP")

    by_texture = atomic.group_faces(model.face_texture)
    groups = [(k, f"mat_{atomic.safe_name(model.texture_names[k])}_{k}")
              for k in by_texture if k >= 0]
    if -1 in by_texture:
        groups.append((-1, UNTEXTURED))

    if png_names:
        images = _e(root, "library_images")
        for k, name in png_names.items():
            label = f"tex_{atomic.safe_name(model.texture_names[k])}"  # xs:NCName
            _e(_e(images, "image", id=f"img{k}", name=label), "init_from", name)
    effects = _e(root, "library_effects")
    materials = _e(root, "library_materials")
    for k, mat in groups:
        profile = _e(_e(effects, "effect", id=f"{mat}-fx"), "profile_COMMON")
        if k >= 0:
            _e(_e(_e(profile, "newparam", sid=f"surf{k}"), "surface", type="2D"),
               "init_from", f"img{k}")
            _e(_e(_e(profile, "newparam", sid=f"samp{k}"), "sampler2D"), "source", f"surf{k}")
        lambert = _e(_e(profile, "technique", sid="common"), "lambert")
        diffuse = _e(lambert, "diffuse")
        if k >= 0:
            _e(diffuse, "texture", texture=f"samp{k}", texcoord="UVSET0")
        else:
            _e(diffuse, "color", "0.8 0.8 0.8 1", sid="diffuse")
        _e(_e(materials, "material", id=mat, name=mat), "instance_effect", url=f"#{mat}-fx")

    geometry = _e(_e(root, "library_geometries"), "geometry", id="gltex_model-mesh",
                  name="gltex_model")
    mesh = _e(geometry, "mesh")
    _source(mesh, "gltex_model-positions", model.vertices - model.origin, "XYZ")
    uv = model.face_uvs.reshape(-1, 2)
    _source(mesh, "gltex_model-uv", np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]), "ST")
    vertices = _e(mesh, "vertices", id="gltex_model-vertices")
    _e(vertices, "input", semantic="POSITION", source="#gltex_model-positions")
    extra = _e(_e(geometry, "extra"), "technique", profile="gltex")
    corner = np.arange(3 * model.n_faces).reshape(-1, 3)
    for k, mat in groups:
        fidx = by_texture[k]
        tri = _e(mesh, "triangles", material=mat, count=fidx.size)
        _e(tri, "input", semantic="VERTEX", source="#gltex_model-vertices", offset=0)
        _e(tri, "input", semantic="TEXCOORD", source="#gltex_model-uv", offset=1, set_=0)
        _e(tri, "p", _ints(np.stack([model.faces[fidx], corner[fidx]], axis=-1)))
        _e(extra, "face_index", _ints(fidx), material=mat, count=fidx.size)

    scene = _e(_e(root, "library_visual_scenes"), "visual_scene", id="scene", name="scene")
    node = _e(scene, "node", id="gltex_model", name="gltex_model", type="NODE")
    _e(node, "translate", _floats(model.origin), sid="translate")
    inst = _e(node, "instance_geometry", url="#gltex_model-mesh")
    tc = _e(_e(inst, "bind_material"), "technique_common")
    for k, mat in groups:
        im = _e(tc, "instance_material", symbol=mat, target=f"#{mat}")
        if k >= 0:
            _e(im, "bind_vertex_input", semantic="UVSET0", input_semantic="TEXCOORD", input_set=0)
    _e(_e(root, "scene"), "instance_visual_scene", url="#scene")
    ET.indent(root, space=" ")
    return ET.ElementTree(root)


def export_collada(model, path: str | Path) -> Path:
    """Write ``path`` (.dae) and its PNGs beside it, staged and moved in together (.dae last)."""
    path = Path(path)
    atomic.check_exportable(model)
    pngs = atomic.texture_file_names(model, path.stem)
    with atomic.staged_output(path) as stage:
        for k, name in pngs.items():
            stage.write_bytes(name, atomic.encode_png(model.textures[k]))
        doc = build_collada(model, pngs)
        stage.write_bytes(path.name, ET.tostring(doc.getroot(), encoding="utf-8",
                                                 xml_declaration=True))
    return path
