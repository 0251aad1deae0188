"""File-writing helpers shared by the exporters: atomic writes, staged multi-file outputs, PNGs.

Every output is written under a temporary name in its destination directory and moved into
place with ``os.replace`` (atomic on POSIX and Windows within one file system), so a crash never
leaves a half-written file under its final name. Multi-file outputs (OBJ + MTL + PNGs, ...) are
written into a hidden temporary directory beside the outputs and moved in by ``staged_output``
only once every file is complete, auxiliary files first and the main file last: the main file
exists only when the whole set does.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import numpy as np

from gltex.arrays import unique_values
from gltex.errors import InputError
from gltex.export import png as _png
from gltex.io.atomic import atomic_write_bytes, atomic_write_text  # noqa: F401 (re-export)


class Stage:
    """A set of output files being written in a temporary directory; see :func:`staged_output`."""

    def __init__(self, tmp_dir: Path, main: Path):
        self.tmp_dir = tmp_dir
        self.main = main
        self.names: list[str] = []

    def path(self, name: str) -> Path:
        """Temporary path where the output file ``name`` (a bare file name) is to be written."""
        if Path(name).name != name or name in ("", ".", ".."):
            raise InputError(f"output name must be a bare file name, got {name!r}")
        if name not in self.names:
            self.names.append(name)
        return self.tmp_dir / name

    def write_bytes(self, name: str, data: bytes) -> None:
        with open(self.path(name), "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())

    def write_text(self, name: str, text: str) -> None:
        self.write_bytes(name, text.encode("utf-8"))

    def _commit(self) -> None:
        out_dir = self.main.parent
        rest = [n for n in self.names if n != self.main.name]
        missing = [n for n in self.names if not (self.tmp_dir / n).is_file()]
        if self.main.name not in self.names or missing:
            missing = missing or [self.main.name]
            raise RuntimeError(f"staged output {self.main} incomplete: missing {missing}")
        for name in rest + [self.main.name]:
            os.replace(self.tmp_dir / name, out_dir / name)


@contextmanager
def staged_output(main_path: str | Path) -> Iterator[Stage]:
    """Stage a multi-file output whose main file is ``main_path``.

    Write every file (the main one included) through ``stage.path(name)`` or
    ``stage.write_bytes(name, ...)``; when the block ends without an exception the files are
    moved beside ``main_path``, the main file last. On an exception nothing is moved and the
    temporary directory is removed.
    """
    main_path = Path(main_path)
    tmp_dir = Path(tempfile.mkdtemp(prefix=f".{main_path.name}.", suffix=".tmp",
                                    dir=main_path.parent))
    try:
        stage = Stage(tmp_dir, main_path)
        yield stage
        stage._commit()
    finally:
        shutil.rmtree(tmp_dir)


_PNG_MEMO: dict | None = None


@contextmanager
def shared_png_encoding() -> Iterator[None]:
    """Within this block each texture array is PNG-encoded once, however many formats
    write it (the arrays must not change inside the block)."""
    global _PNG_MEMO
    previous, _PNG_MEMO = _PNG_MEMO, {}
    try:
        yield
    finally:
        _PNG_MEMO = previous


def encode_png(image: np.ndarray) -> bytes:
    """PNG bytes of an (H, W, 4) uint8 RGBA image (row 0 at the top). All exporters use this."""
    memo = _PNG_MEMO
    if memo is not None:
        held = memo.get(id(image))
        if held is not None and held[0] is image:
            return held[1]
    data = _encode_png(image)
    if memo is not None:
        memo[id(image)] = (image, data)  # holding the array keeps its id from being reused
    return data


def _encode_png(image: np.ndarray) -> bytes:
    # banded, multi-threaded encoder that reuses unchanged row bands (see gltex.export.png)
    return _png.encode_png(image)


def safe_name(name: str) -> str:
    """``name`` reduced to [A-Za-z0-9_.-] for file names, material names and XML ids."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", str(name)) or "unnamed"


def used_textures(model) -> list[int]:
    """Indices of the textures at least one face uses, ascending (unused ones are not exported)."""
    ft = model.face_texture
    return [int(k) for k in unique_values(ft[ft >= 0])]


def group_faces(labels: np.ndarray) -> dict[int, np.ndarray]:
    """``{label: face indices in input order}`` for each distinct label, labels ascending."""
    order = np.argsort(labels, kind="stable")
    values, starts = np.unique(labels[order], return_index=True)
    return {int(v): g for v, g in zip(values, np.split(order, starts[1:]))}


def texture_file_names(model, basename: str) -> dict[int, str]:
    """``{texture index: "<basename>_<name>.png"}`` for the used textures, unique names."""
    out: dict[int, str] = {}
    taken: set[str] = set()
    for k in used_textures(model):
        stem = f"{safe_name(basename)}_{safe_name(model.texture_names[k])}"
        name, i = f"{stem}.png", 1
        while name.lower() in taken:
            name, i = f"{stem}_{i}.png", i + 1
        taken.add(name.lower())
        out[k] = name
    return out


def check_exportable(model) -> None:
    """Raise InputError for a model no exporter can write (no faces, non-finite, bad indices)."""
    if model.n_faces == 0:
        raise InputError("the model has no faces to export")
    if model.vertices.ndim != 2 or model.vertices.shape[1] != 3:
        raise InputError(f"vertices must be (n, 3), got {model.vertices.shape}")
    if model.faces.ndim != 2 or model.faces.shape[1] != 3:
        raise InputError(f"faces must be (m, 3) triangles, got {model.faces.shape}")
    if model.faces.min() < 0 or model.faces.max() >= len(model.vertices):
        raise InputError("faces refer to vertices that do not exist")
    if model.face_texture.min() < -1:
        raise InputError("face_texture must be -1 (untextured) or a texture index")
    if not (np.isfinite(model.vertices).all() and np.isfinite(model.face_uvs).all()):
        raise InputError("vertices and face_uvs must be finite")
    if model.origin.shape != (3,) or not np.isfinite(model.origin).all():
        raise InputError(f"origin must be 3 finite numbers, got {model.origin}")
