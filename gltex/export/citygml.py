"""CityGML 2.0 export: one bldg:Building, one thematic surface per façade, PNGs beside the .gml.

Frames and units
    ``gml:posList`` holds absolute world coordinates (x y z, CRS units, full float64 precision),
    one ``gml:Polygon`` per input triangle, its exterior ring closed (4 positions, input winding
    kept: CityGML wants counter-clockwise seen from outside). ``srsName`` (the Envelope and every
    MultiSurface) is ``model.crs`` as given ("EPSG:2154", a URN, ...) when set.

Semantics
    Each façade f is a ``bldg:WallSurface`` / ``RoofSurface`` / ``GroundSurface`` (from
    ``facade_kinds[f]``) with a ``bldg:lod2MultiSurface``. Faces with facade_of_face == -1 go to
    the Building's own ``bldg:lod2MultiSurface``. Polygon ``gml:id`` is ``<prefix>_f<i>`` and its
    ring ``<prefix>_f<i>_ring`` for input face i: polygons are grouped by façade (input order
    within each), and the input order is recoverable from the ids.

Appearance
    One ``app:Appearance`` (theme "rgbTexture") as a CityModel ``app:appearanceMember``: one
    ``app:ParameterizedTexture`` per used texture whose ``app:target uri="#poly"`` carry
    ``app:textureCoordinates ring="#ring"`` (4 pairs, closed). CityGML texture coordinates have
    (0, 0) at the bottom-left of the image: ``(s, t) = (u, 1 - v)``. Untextured faces are the
    targets of one grey ``app:X3DMaterial``, so each polygon has exactly one surface data.

The document is streamed from string templates (an XML library costs ~10x more per element and
a model has ~7 elements per triangle): ids come from :func:`atomic.safe_name` and numbers from
``repr``, so neither needs escaping; free text (CRS, name, image file names) is escaped.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Callable
from xml.sax.saxutils import escape, quoteattr

import numpy as np

from gltex.errors import InputError
from gltex.export import atomic

NS = {
    "core": "http://www.opengis.net/citygml/2.0",
    "bldg": "http://www.opengis.net/citygml/building/2.0",
    "app": "http://www.opengis.net/citygml/appearance/2.0",
    "gml": "http://www.opengis.net/gml",
    "xlink": "http://www.w3.org/1999/xlink",
    "xsi": "http://www.w3.org/2001/XMLSchema-instance",
}
SCHEMA_LOCATION = (
    "http://www.opengis.net/citygml/building/2.0 "
    "http://schemas.opengis.net/citygml/building/2.0/building.xsd "
    "http://www.opengis.net/citygml/appearance/2.0 "
    "http://schemas.opengis.net/citygml/appearance/2.0/appearance.xsd")
SURFACE = {"wall": "WallSurface", "roof": "RoofSurface", "ground": "GroundSurface"}
CHUNK = 4096  # polygons per write

POLYGON = ('<gml:surfaceMember><gml:Polygon gml:id="{p}_f{f}"><gml:exterior>'
           '<gml:LinearRing gml:id="{p}_f{f}_ring"><gml:posList srsDimension="3">{pos}'
           '</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember>\n')
TARGET = ('<app:target uri="#{p}_f{f}"><app:TexCoordList><app:textureCoordinates '
          'ring="#{p}_f{f}_ring">{st}</app:textureCoordinates></app:TexCoordList></app:target>\n')


def polygon_ids(prefix: str, face: int) -> tuple[str, str]:
    """``(polygon gml:id, ring gml:id)`` of input face ``face``."""
    return f"{prefix}_f{face}", f"{prefix}_f{face}_ring"


def _floats(values) -> str:
    return " ".join(map(repr, np.asarray(values, dtype=np.float64).reshape(-1).tolist()))


def _multisurface(write: Callable, model, faces: np.ndarray, prefix: str, srs: str,
                  vstr: list[str]) -> None:
    write(f"<gml:MultiSurface{srs}>\n")
    for i in range(0, faces.size, CHUNK):
        part = faces[i:i + CHUNK]
        write("".join(POLYGON.format(p=prefix, f=f, pos=f"{vstr[a]} {vstr[b]} {vstr[c]} {vstr[a]}")
                      for f, (a, b, c) in zip(part.tolist(), model.faces[part].tolist())))
    write("</gml:MultiSurface>\n")


def _appearance(write: Callable, model, pngs: dict[int, str], prefix: str) -> None:
    by_texture = atomic.group_faces(model.face_texture)
    write("<app:appearanceMember><app:Appearance>\n<app:theme>rgbTexture</app:theme>\n")
    for k, png in pngs.items():
        write(f'<app:surfaceDataMember><app:ParameterizedTexture gml:id="{prefix}_tex{k}">\n'
              f"<app:imageURI>{escape(png)}</app:imageURI>\n"
              "<app:mimeType>image/png</app:mimeType>\n")
        faces = by_texture[k]
        for i in range(0, faces.size, CHUNK):
            part = faces[i:i + CHUNK]
            uv = model.face_uvs[part][:, [0, 1, 2, 0]]
            st = np.stack([uv[..., 0], 1.0 - uv[..., 1]], axis=-1).reshape(-1, 8)
            write("".join(TARGET.format(p=prefix, f=f, st=" ".join(map(repr, c)))
                          for f, c in zip(part.tolist(), st.tolist())))
        write("</app:ParameterizedTexture></app:surfaceDataMember>\n")
    if -1 in by_texture:
        write(f'<app:surfaceDataMember><app:X3DMaterial gml:id="{prefix}_untextured">\n'
              "<app:diffuseColor>0.8 0.8 0.8</app:diffuseColor>\n")
        write("".join(f"<app:target>#{prefix}_f{f}</app:target>\n"
                      for f in by_texture[-1].tolist()))
        write("</app:X3DMaterial></app:surfaceDataMember>\n")
    write("</app:Appearance></app:appearanceMember>\n")


def write_citygml(model, file, pngs: dict[int, str], prefix: str = "gltex") -> None:
    """Write the CityGML document of ``model`` to ``file``, a text file object (UTF-8)."""
    atomic.check_exportable(model)
    kinds = [str(k).lower() for k in model.facade_kinds]
    bad = sorted({k for k in kinds if k not in SURFACE})
    if bad:
        raise InputError(f"facade_kinds must be wall, roof or ground for CityGML, got {bad}")
    fof = model.facade_of_face
    if fof.min() < -1 or fof.max() >= len(kinds):
        raise InputError("facade_of_face refers to a façade that does not exist")
    if atomic.safe_name(prefix) != prefix or not (prefix[0].isalpha() or prefix[0] == "_"):
        raise InputError(f"id prefix must be an XML name of [A-Za-z0-9_.-], got {prefix!r}")
    srs = f" srsName={quoteattr(model.crs)}" if model.crs else ""
    vstr = [f"{x!r} {y!r} {z!r}" for x, y, z in model.vertices.tolist()]
    write = file.write
    namespaces = " ".join(f'xmlns:{k}="{v}"' for k, v in NS.items())
    write('<?xml version="1.0" encoding="UTF-8"?>\n'
          f'<core:CityModel {namespaces}\n xsi:schemaLocation="{SCHEMA_LOCATION}">\n'
          f"<gml:name>{escape(str(model.metadata.get('name', 'gltex model')))}</gml:name>\n"
          f'<gml:boundedBy><gml:Envelope{srs} srsDimension="3">'
          f"<gml:lowerCorner>{_floats(model.vertices.min(axis=0))}</gml:lowerCorner>"
          f"<gml:upperCorner>{_floats(model.vertices.max(axis=0))}</gml:upperCorner>"
          "</gml:Envelope></gml:boundedBy>\n"
          f'<core:cityObjectMember><bldg:Building gml:id="{prefix}_building">\n')
    by_facade = atomic.group_faces(fof)
    if -1 in by_facade:  # lod2MultiSurface precedes boundedBy in the schema
        write("<bldg:lod2MultiSurface>\n")
        _multisurface(write, model, by_facade.pop(-1), prefix, srs, vstr)
        write("</bldg:lod2MultiSurface>\n")
    for facade, faces in by_facade.items():
        tag = f"bldg:{SURFACE[kinds[facade]]}"
        write(f'<bldg:boundedBy><{tag} gml:id="{prefix}_facade{facade}"><bldg:lod2MultiSurface>\n')
        _multisurface(write, model, faces, prefix, srs, vstr)
        write(f"</bldg:lod2MultiSurface></{tag}></bldg:boundedBy>\n")
    write("</bldg:Building></core:cityObjectMember>\n")
    _appearance(write, model, pngs, prefix)
    write("</core:CityModel>\n")


def export_citygml(model, path: str | Path) -> Path:
    """Write ``path`` (.gml) and its PNGs beside it, staged and moved in together (.gml last)."""
    path = Path(path)
    atomic.check_exportable(model)
    pngs = atomic.texture_file_names(model, path.stem)
    prefix = atomic.safe_name(path.stem)
    if not (prefix[0].isalpha() or prefix[0] == "_"):
        prefix = f"_{prefix}"
    with atomic.staged_output(path) as stage:
        for k, name in pngs.items():
            stage.write_bytes(name, atomic.encode_png(model.textures[k]))
        with open(stage.path(path.name), "w", encoding="utf-8", newline="\n") as f:
            write_citygml(model, f, pngs, prefix)
            f.flush()
            os.fsync(f.fileno())
    return path
