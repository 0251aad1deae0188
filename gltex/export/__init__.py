"""Export a :class:`~gltex.texturing.model.TexturedModel` to glTF, OBJ, COLLADA and CityGML.

``EXPORTERS[fmt](model, path) -> path`` writes one format; :func:`export_model` writes several
into one directory as ``<basename>.<ext>``. All outputs keep the input triangle order (or an
index mapping back to it) and the input vertex positions; every file is written under a
temporary name and renamed into place (see :mod:`gltex.export.atomic`). Texture PNGs are named
``<basename>_<texture name>.png`` and shared by the formats written next to each other.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

from gltex.errors import InputError
from gltex.export.atomic import atomic_write_text
from gltex.export.citygml import export_citygml
from gltex.export.collada import export_collada
from gltex.export.gltf import export_glb
from gltex.export.obj import export_obj

EXPORTERS: dict[str, Callable] = {
    "glb": export_glb,
    "obj": export_obj,
    "dae": export_collada,
    "citygml": export_citygml,
}
EXTENSIONS = {"glb": ".glb", "obj": ".obj", "dae": ".dae", "citygml": ".gml"}


def export_model(model, out_dir: str | Path, formats: str | Iterable[str] = ("glb",),
                 basename: str = "model") -> dict[str, Path]:
    """Write ``model`` in each of ``formats`` to ``out_dir`` (created if missing).

    Returns ``{format: main file path}``. Unknown formats or a basename that is not a plain
    file name raise InputError before anything is written.
    """
    fmts = [formats] if isinstance(formats, str) else list(formats)
    fmts = [str(f).lower() for f in fmts]
    unknown = [f for f in fmts if f not in EXPORTERS]
    if unknown or not fmts:
        raise InputError(f"unknown export format(s) {unknown or fmts}; "
                         f"choose from {sorted(EXPORTERS)}")
    if not basename or Path(basename).name != basename or basename.startswith("."):
        raise InputError(f"basename must be a plain file name, got {basename!r}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written: dict[str, Path] = {}
    for fmt in dict.fromkeys(fmts):
        written[fmt] = EXPORTERS[fmt](model, out_dir / f"{basename}{EXTENSIONS[fmt]}")
    return written


def _jsonable(obj):
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"sidecar value of type {type(obj).__name__} is not JSON serialisable")


LONG_LIST = 16  # sidecar lists longer than this are written one compact item per line


def sidecar_text(info: dict) -> str:
    """``info`` as JSON text (numpy values converted, NaN refused): indented by 2 at the top
    level and inside its short values; a top-level list of more than ``LONG_LIST`` items
    (the rectangles, the gains) holds one compact item per line. Python's json module
    encodes in C only without indentation: Sceaux mesh_refine.ply's 3.3 MB report took
    1.4 s fully indented."""
    def dumps(value, indent):
        return json.dumps(value, indent=indent, ensure_ascii=False, default=_jsonable,
                          allow_nan=False)

    if not isinstance(info, dict):
        return dumps(info, 2)
    parts = []
    for key, value in info.items():
        head = f"  {dumps(str(key), None)}: "
        if isinstance(value, (list, tuple)) and len(value) > LONG_LIST:
            items = ",\n".join("    " + dumps(v, None) for v in value)
            parts.append(f"{head}[\n{items}\n  ]")
        else:
            parts.append(head + dumps(value, 2).replace("\n", "\n  "))
    return "{\n" + ",\n".join(parts) + "\n}" if parts else "{}"


def write_sidecar(path: str | Path, info: dict) -> Path:
    """Write ``info`` as UTF-8 JSON (``sidecar_text``) at ``path``, atomically."""
    return atomic_write_text(path, sidecar_text(info) + "\n")


__all__ = ["EXPORTERS", "EXTENSIONS", "export_model", "write_sidecar", "export_glb",
           "export_obj", "export_collada", "export_citygml"]
