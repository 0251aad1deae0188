"""Deterministic, atomic file writers (and the matching readers) for the sample scene.

Every file is written to a temporary name in its folder and renamed into place, so an
interrupted run never leaves a complete-looking but truncated file.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import cv2
import numpy as np

from gltex.errors import InputError
from gltex.io.atomic import atomic_write_bytes

def write_bytes(path: Path, data: bytes) -> Path:
    return atomic_write_bytes(path, data)


def _plain(obj):
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _plain(obj.tolist())
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.floating):
        return float(obj)
    if isinstance(obj, Path):
        return obj.as_posix()
    return obj


def write_json(path: Path, obj, indent: int | None = 1) -> Path:
    text = json.dumps(_plain(obj), indent=indent, ensure_ascii=False) + "\n"
    return write_bytes(path, text.encode("utf-8"))


def read_json(path: Path):
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise InputError(f"cannot read JSON: {err}", path) from err


def write_png(path: Path, img: np.ndarray) -> Path:
    """RGB (h, w, 3) or grey (h, w) uint8/uint16 -> PNG."""
    a = img[..., ::-1] if img.ndim == 3 else img
    ok, buf = cv2.imencode(".png", np.ascontiguousarray(a))
    if not ok:
        raise RuntimeError(f"PNG encoding failed for {path}")
    return write_bytes(path, buf.tobytes())


def read_png(path: Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise InputError("cannot read image", path)
    return img[..., ::-1].copy() if img.ndim == 3 else img


def write_npy(path: Path, a: np.ndarray) -> Path:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(a), allow_pickle=False)
    return write_bytes(path, buf.getvalue())


def write_ply(path: Path, vertices: np.ndarray, faces: np.ndarray, comments=()) -> Path:
    """Binary little-endian PLY: double x, y, z; faces as uchar count + int indices."""
    v = np.ascontiguousarray(vertices, dtype="<f8")
    f = np.empty(len(faces), dtype=[("n", "u1"), ("idx", "<i4", 3)])
    f["n"] = 3
    f["idx"] = faces
    header = ["ply", "format binary_little_endian 1.0"]
    header += [f"comment {c}" for c in comments]
    header += [f"element vertex {len(v)}", "property double x", "property double y",
               "property double z", f"element face {len(f)}",
               "property list uchar int vertex_indices", "end_header"]
    data = ("\n".join(header) + "\n").encode("ascii") + v.tobytes() + f.tobytes()
    return write_bytes(path, data)


def read_ply(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a PLY written by ``write_ply`` -> (vertices (n, 3) float64, faces (m, 3) int64)."""
    data = Path(path).read_bytes()
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        raise InputError("not a binary PLY written by gltex.sample", path)
    header = data[:end].decode("ascii").splitlines()
    nv = int(next(h for h in header if h.startswith("element vertex")).split()[-1])
    nf = int(next(h for h in header if h.startswith("element face")).split()[-1])
    body = data[end + len(b"end_header\n"):]
    v = np.frombuffer(body, "<f8", nv * 3).reshape(nv, 3).astype(np.float64)
    f = np.frombuffer(body, dtype=[("n", "u1"), ("idx", "<i4", 3)], count=nf,
                      offset=nv * 24)
    if nf and np.any(f["n"] != 3):
        raise InputError("PLY faces must be triangles", path)
    return v, f["idx"].astype(np.int64)
