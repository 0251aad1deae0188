"""PLY meshes read with numpy: the vertex positions and the face index lists.

Why not trimesh's reader: importing trimesh costs 0.3-0.4 s and 56 MB of a texturing run
(scipy.spatial, networkx and numpy.f2py come with it), more than reading Sceaux's meshes
takes here. The format (Greg Turk's PLY, as Meshlab, CloudCompare, COLMAP and OpenMVS
write it):

    ply
    format ascii 1.0 | binary_little_endian 1.0 | binary_big_endian 1.0
    comment ... / obj_info ...
    element vertex N
    property float x          (any scalar type; y, z and others likewise)
    element face M
    property list uchar int vertex_indices     (or vertex_index)
    end_header

Elements come in header order; elements other than vertex and face (edges, materials,
camera records) are read past. Scalar types: char/int8, uchar/uint8, short/int16,
ushort/uint16, int/int32, uint/uint32, float/float32, double/float64. A binary face element
whose faces all have the same size is read as one array; mixed sizes are read face by face.
Every problem is an InputError naming the file (and, for ASCII, the line).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gltex.errors import InputError

TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
         "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
         "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
         "float64": "f8"}
FACE_LISTS = ("vertex_indices", "vertex_index")
MAX_HEADER_LINES = 10_000


@dataclass
class Element:
    """One ``element`` of the header: its name, count and properties in order; a property
    is (name, type) for a scalar, (name, (count type, item type)) for a list."""

    name: str
    count: int
    properties: list = field(default_factory=list)

    @property
    def is_scalar(self) -> bool:
        return all(isinstance(t, str) for _, t in self.properties)


def _bad(problem: str, path: Path) -> InputError:
    """The error of a file this reader cannot read: "cannot read PLY file: <problem>"."""
    return InputError(f"cannot read PLY file: {problem}", path)


def read_ply(path) -> tuple[np.ndarray, np.ndarray | list]:
    """(vertices (n, 3) float64 in file order, polygons) of a PLY mesh: polygons an (m, k)
    int64 array when every face has k corners, else a list of int sequences."""
    vertices, polygons, _ = read_ply_with_lines(path)
    return vertices, polygons


def read_ply_with_lines(path):
    """``read_ply``'s (vertices, polygons) and (vertex lines, face lines): the file line
    of every vertex and face record ((n,) and (m,) int arrays) in an ASCII PLY, for error
    messages; (None, None) in a binary one."""
    path = Path(path)
    data = path.read_bytes()
    fmt, elements, body_start, header_lines = _header(data, path)
    if fmt == "ascii":
        tables = _ascii_elements(data[body_start:], elements, header_lines, path)
    else:
        tables = _binary_elements(data, body_start, elements, "<" if "little" in fmt else ">",
                                  path)
    by_name = {e.name: e for e in elements}
    vert, face = by_name.get("vertex"), by_name.get("face")
    if vert is None or vert.count == 0:
        raise InputError("PLY file has no vertices", path)
    if face is None or face.count == 0:
        raise InputError("mesh has no faces (PLY without a face element)", path)
    names = [n for n, _ in vert.properties]
    missing = [c for c in "xyz" if c not in names]
    if missing:
        raise InputError(f"PLY vertex element has no {'/'.join(missing)} property", path)
    columns = tables["vertex"]
    vertices = np.column_stack([np.asarray(columns[c], np.float64) for c in "xyz"])
    fnames = [n for n, _ in face.properties]
    name = next((n for n in FACE_LISTS if n in fnames), None)
    if name is None:
        raise InputError(f"PLY face element has no vertex_indices property ({fnames})", path)
    return vertices, tables["face"][name], _record_lines(fmt, elements, header_lines)


def _record_lines(fmt: str, elements: list, header_lines: int):
    """(vertex lines, face lines) of an ASCII body (one record per line, elements in
    header order, from the line after end_header); (None, None) for a binary one."""
    if fmt != "ascii":
        return None, None
    lines, first = {}, header_lines + 1
    for e in elements:
        lines[e.name] = np.arange(first, first + e.count)  # the last of a name, as read
        first += e.count
    return lines.get("vertex"), lines.get("face")


def _header(data: bytes, path: Path):
    """(format, elements, offset of the body, number of header lines)."""
    if not data.startswith(b"ply"):
        raise _bad("not a PLY file (it does not start with 'ply')", path)
    end = data.find(b"end_header")
    if end < 0:
        raise _bad("PLY header has no end_header line", path)
    newline = data.find(b"\n", end)
    body_start = len(data) if newline < 0 else newline + 1
    lines = data[:body_start].decode("ascii", "replace").splitlines()
    fmt, elements = None, []
    for n, line in enumerate(lines[:MAX_HEADER_LINES], start=1):
        words = line.split()
        if not words or words[0] in ("ply", "comment", "obj_info", "end_header"):
            continue
        if words[0] == "format":
            if len(words) < 2 or words[1] not in ("ascii", "binary_little_endian",
                                                  "binary_big_endian"):
                raise _bad(f"line {n}: unknown PLY format {line.strip()!r}", path)
            fmt = words[1]
        elif words[0] == "element":
            try:
                elements.append(Element(words[1], int(words[2])))
            except (IndexError, ValueError):
                raise _bad(f"line {n}: bad element line {line.strip()!r}", path) from None
            if elements[-1].count < 0:
                raise _bad(f"line {n}: negative element count", path)
        elif words[0] == "property":
            if not elements:
                raise _bad(f"line {n}: property before any element", path)
            elements[-1].properties.append(_property(words, n, line, path))
        else:
            raise _bad(f"line {n}: unknown PLY header line {line.strip()!r}", path)
    if fmt is None:
        raise _bad("PLY header has no format line", path)
    return fmt, elements, body_start, len(lines)


def _property(words, n, line, path):
    try:
        if words[1] == "list":
            return words[4], (TYPES[words[2]], TYPES[words[3]])
        return words[2], TYPES[words[1]]
    except (IndexError, KeyError):
        raise _bad(f"line {n}: bad property line {line.strip()!r}", path) from None


def _binary_elements(data: bytes, offset: int, elements: list, order: str, path: Path):
    """{element name: {property: array}} of a binary body, elements in file order."""
    tables = {}
    for e in elements:
        if e.is_scalar:
            dtype = np.dtype([(n, order + t) for n, t in e.properties])
            need = offset + e.count * dtype.itemsize
            if need > len(data):
                raise _bad(f"truncated: element {e.name!r} needs {need} bytes, the "
                           f"file has {len(data)}", path)
            rec = np.frombuffer(data, dtype, count=e.count, offset=offset)
            tables[e.name] = {n: rec[n] for n, _ in e.properties}
            offset = need
        else:
            tables[e.name], offset = _binary_lists(data, offset, e, order, path)
    return tables


def _binary_lists(data: bytes, offset: int, e: Element, order: str, path: Path):
    """An element with list properties: one array when every record has the same list
    sizes (the first record's), else record by record."""
    if e.count == 0:
        return {n: np.zeros((0, 0), np.int64) for n, _ in e.properties}, offset
    sizes, pos = [], offset
    for _, t in e.properties:  # the first record's list sizes
        if isinstance(t, str):
            pos += np.dtype(t).itemsize
            continue
        k = _unpack(data, pos, order + t[0], path, e)
        sizes.append(k)
        pos += np.dtype(t[0]).itemsize + k * np.dtype(t[1]).itemsize
    fields, it = [], iter(sizes)
    for n, t in e.properties:
        if isinstance(t, str):
            fields.append((n, order + t))
        else:
            fields += [(n + "#count", order + t[0]), (n, order + t[1], (next(it),))]
    dtype = np.dtype(fields)
    if offset + e.count * dtype.itemsize <= len(data):
        rec = np.frombuffer(data, dtype, count=e.count, offset=offset)
        counts = [rec[n + "#count"] for n, t in e.properties if not isinstance(t, str)]
        if all((c == k).all() for c, k in zip(counts, sizes)):
            return ({n: rec[n].astype(np.int64) if not isinstance(t, str) else rec[n]
                     for n, t in e.properties}, offset + e.count * dtype.itemsize)
    columns = {n: [] for n, _ in e.properties}  # mixed sizes (or truncated): one by one
    for _ in range(e.count):
        for n, t in e.properties:
            if isinstance(t, str):
                columns[n].append(_unpack(data, offset, order + t, path, e))
                offset += np.dtype(t).itemsize
                continue
            k = int(_unpack(data, offset, order + t[0], path, e))
            offset += np.dtype(t[0]).itemsize
            size = k * np.dtype(t[1]).itemsize
            if offset + size > len(data):
                raise _bad(f"truncated: element {e.name!r} runs past the end of the "
                           f"file ({len(data)} bytes)", path)
            columns[n].append(np.frombuffer(data, order + t[1], count=k, offset=offset)
                              .astype(np.int64))
            offset += size
    return columns, offset


def _unpack(data: bytes, offset: int, fmt: str, path: Path, e: Element):
    """The scalar of type ``fmt`` (numpy type string) at ``offset``, as a Python number."""
    dtype = np.dtype(fmt)
    if offset + dtype.itemsize > len(data):
        raise _bad(f"truncated: element {e.name!r} runs past the end of the file "
                   f"({len(data)} bytes)", path)
    return np.frombuffer(data, dtype, count=1, offset=offset)[0].item()


def _ascii_elements(body: bytes, elements: list, header_lines: int, path: Path):
    """{element name: {property: array or list}} of an ASCII body (one record per line)."""
    lines = body.decode("ascii", "replace").splitlines()
    tables, first = {}, 0
    for e in elements:
        rows = lines[first:first + e.count]
        if len(rows) < e.count:
            raise _bad(f"truncated: header says {e.count} {e.name} records, the file "
                       f"has {len(rows)} lines for them", path)
        tables[e.name] = _ascii_records(rows, e, header_lines + first + 1, path)
        first += e.count
    return tables


def _ascii_records(rows: list[str], e: Element, line0: int, path: Path):
    """One element's records; ``line0`` is the file line of the first."""
    tokens = [r.split() for r in rows]
    widths = {len(t) for t in tokens}
    if len(widths) == 1 and e.count:  # every record alike: one array
        width = widths.pop()
        try:
            table = np.array(tokens, dtype=np.float64).reshape(e.count, width)
        except ValueError:
            table = None  # a token that is not a number: found below, with its line
        if table is not None:
            out, col = {}, 0
            for n, t in e.properties:
                if isinstance(t, str):
                    out[n] = table[:, col]
                    col += 1
                else:
                    k = int(table[0, col])
                    if not (table[:, col] == k).all() or col + 1 + k > width:
                        break
                    out[n] = table[:, col + 1:col + 1 + k].astype(np.int64)
                    col += 1 + k
            else:
                if col == width:
                    return out
    out = {n: [] for n, _ in e.properties}
    for i, t in enumerate(tokens):
        pos = 0
        try:
            for n, ty in e.properties:
                if isinstance(ty, str):
                    out[n].append(float(t[pos]))
                    pos += 1
                else:
                    k = int(t[pos])
                    if len(t) < pos + 1 + k:
                        raise _bad(f"line {line0 + i}: {e.name} {i}: {k} indices "
                                   f"announced, {len(t) - pos - 1} given", path)
                    out[n].append([int(x) for x in t[pos + 1:pos + 1 + k]])
                    pos += 1 + k
        except (ValueError, IndexError):
            raise _bad(f"line {line0 + i}: cannot parse {e.name} {i}: "
                       f"{rows[i].strip()[:80]!r}", path) from None
    return {n: (np.asarray(v, np.float64) if isinstance(ty, str) else v)
            for (n, ty), v in zip(e.properties, out.values())}
