"""Write a texturing result: model files, the sidecar JSON and a thumbnail.

``model.glb`` is always written; other formats on request. The thumbnail is the model as
its glb shows it, drawn by gltex's renderer (``gltex.thumbnail.render_model_thumbnail``;
pyrender's render of the glb agrees but at edge pixels). Every file is
written atomically (``gltex.export.atomic``); the sidecar ``model.json`` is written last, so
its presence means the whole set is complete.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Sequence

from gltex.blas import single_threaded_blas
from gltex.export import EXPORTERS, export_model, write_sidecar
from gltex.export.atomic import shared_png_encoding
from gltex.progress import ProgressFn, silent
from gltex.texturing.pipeline import TextureResult

ALL_FORMATS = ("glb", "obj", "dae", "citygml")


def write_outputs(result: TextureResult, out_dir: str | Path, formats: Sequence[str] = ("glb",),
                  *, gl=None, thumbnail_size: int | None = 512, up=(0.0, 0.0, 1.0),
                  basename: str = "model", progress: ProgressFn = silent) -> dict[str, Path]:
    """Export ``result.model`` into ``out_dir``; returns {kind: path}.

    ``thumbnail_size``: width in pixels of ``<basename>_thumbnail.png`` (None or 0: none),
    framed with ``up`` the world's up direction (the caller's; default +Z). ``gl``: the
    GLContext the thumbnail is rendered in (default: the process context, on $GLTEX_EGL_DEVICE,
    else device 0).
    """
    out_dir = Path(out_dir)
    formats = list(dict.fromkeys(["glb", *[f.lower() for f in formats]]))
    t0 = time.perf_counter()
    paths: dict[str, Path] = {}
    with single_threaded_blas(), shared_png_encoding():
        for i, fmt in enumerate(formats):
            paths.update(export_model(result.model, out_dir, [fmt], basename=basename))
            progress("export", i + 1, len(formats) + 1)
    if thumbnail_size:
        from gltex.thumbnail import write_model_thumbnail

        with single_threaded_blas():
            paths["thumbnail"] = write_model_thumbnail(
                result.model, out_dir / f"{basename}_thumbnail.png", gl=gl,
                size=thumbnail_size, up=up)
    progress("export", len(formats) + 1, len(formats) + 1)
    report = dict(result.report)
    report.setdefault("timings_s", {})["export_s"] = round(time.perf_counter() - t0, 3)
    report["files"] = {k: p.name for k, p in paths.items()}
    paths["sidecar"] = write_sidecar(out_dir / f"{basename}.json", report)
    return paths


def parse_formats(text: str) -> list[str]:
    """'glb,obj' -> ['glb', 'obj'], checking the names."""
    from gltex.errors import InputError

    names = [t.strip().lower() for t in text.split(",") if t.strip()]
    bad = [n for n in names if n not in EXPORTERS]
    if bad:
        raise InputError(f"unknown format(s) {bad}; choose from {', '.join(ALL_FORMATS)}")
    return names
