"""Read and write COLMAP sparse models: cameras, images, points3D, as .txt or .bin.

Layout as in COLMAP's ``doc/format.rst``; binary files are little-endian. Only the camera
models that map onto OpenCV's distortion are supported: SIMPLE_PINHOLE, PINHOLE,
SIMPLE_RADIAL, RADIAL, OPENCV, FULL_OPENCV. rigs/frames files (COLMAP >= 3.12) are ignored.

Pixels: COLMAP's files put the centre of the top-left pixel at (0.5, 0.5), gltex at (0, 0)
(CONVENTIONS.md). The shift is made only in `pixels_from_colmap` (reading) and
`pixels_to_colmap` (writing), for cx, cy and every 2D point.

Byte-stable round trips: floats are written as Python's shortest round-trip ``repr`` (text) or
raw float64 (binary). For every double c with |c| < 2**52, a = fl(c + 0.5) satisfies
fl(fl(a - 0.5) + 0.5) == a: if a >= 0.25, a - 0.5 is exact (Sterbenz for a <= 1; for a >= 1,
0.5 is a multiple of ulp(a) and the difference stays in a representable range); otherwise
c < -0.25, so c + 0.5 was itself exact and a - 0.5 == c. Hence rewriting a model read from a
file gltex wrote reproduces its bytes; `pixels_to_colmap` checks this and raises otherwise
(only |c| >= 2**52 can fail). Values in *foreign* files are reproduced exactly when
0.25 <= a < 2**52; below 0.25 they may move by one ulp of 0.5 (~1e-16 px). Quaternions are kept
as read (`ColmapImage.qvec`) and written back while they still encode ``cam_from_world``.
"""

from __future__ import annotations

import struct
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gltex.arrays import unique_values
from gltex.camera import Camera, Intrinsics, Pose, rotation_from_quaternion
from gltex.errors import InputError
from gltex.io.atomic import atomic_write_bytes

DIST_NAMES = ("k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6")  # order of Intrinsics.dist
MODELS = {  # name -> (COLMAP model id, parameter names in COLMAP order)
    "SIMPLE_PINHOLE": (0, ("f", "cx", "cy")),
    "PINHOLE": (1, ("fx", "fy", "cx", "cy")),
    "SIMPLE_RADIAL": (2, ("f", "cx", "cy", "k1")),
    "RADIAL": (3, ("f", "cx", "cy", "k1", "k2")),
    "OPENCV": (4, ("fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2")),
    "FULL_OPENCV": (6, ("fx", "fy", "cx", "cy", *DIST_NAMES)),
}
_MODEL_BY_ID = {mid: name for name, (mid, _) in MODELS.items()}
_UNSUPPORTED = {5: "OPENCV_FISHEYE", 7: "FOV", 8: "SIMPLE_RADIAL_FISHEYE", 9: "RADIAL_FISHEYE",
                10: "THIN_PRISM_FISHEYE", 11: "RAD_TAN_THIN_PRISM_FISHEYE"}
_FILES = ("cameras", "images", "points3D")


def pixels_from_colmap(a):
    """COLMAP pixel coordinates (any shape) -> gltex/OpenCV pixels: ``a - 0.5``."""
    return np.asarray(a, dtype=np.float64) - 0.5


def pixels_to_colmap(c):
    """gltex/OpenCV pixel coordinates (any shape) -> COLMAP pixels: ``c + 0.5``.

    Raises InputError if re-reading the result would not give back the same file value
    (impossible for |c| < 2**52, see the module docstring).
    """
    a = np.asarray(c, dtype=np.float64) + 0.5
    if not np.array_equal((a - 0.5) + 0.5, a):
        raise InputError("pixel coordinate too large to write exactly (|value| >= 2**52)")
    return a


def _frozen(a, dtype, shape: tuple, what: str) -> np.ndarray:
    """Read-only copy of ``a``; ``shape`` uses -1 for a free dimension."""
    a = np.array(a, dtype=dtype, copy=True)
    if a.size == 0 and shape[0] == -1:
        a = a.reshape((0, *shape[1:]))
    if a.ndim != len(shape) or any(s not in (-1, n) for s, n in zip(shape, a.shape)):
        raise InputError(f"{what} must have shape {shape} (-1: any), got {a.shape}")
    a.setflags(write=False)
    return a


def _check_id(value, what: str, low: int = 0, high: int = 2**31):
    """Ids must fit COLMAP's binary fields (int32, or int64 for point3D ids)."""
    if not (isinstance(value, (int, np.integer)) and low <= value < high):
        raise InputError(f"{what} must be an integer in {low}..{high - 1}, got {value!r}")


def _set(obj, **values):
    for k, v in values.items():
        object.__setattr__(obj, k, v)


@dataclass(frozen=True, eq=False)
class ColmapCamera:
    """One COLMAP camera; ``intrinsics`` in gltex's pixel convention (cx, cy shifted by -0.5)."""

    camera_id: int
    model: str
    intrinsics: Intrinsics

    def __post_init__(self):
        _check_id(self.camera_id, "camera_id")
        if self.model not in MODELS:
            raise InputError(_unsupported(self.model))
        intr, names = self.intrinsics, MODELS[self.model][1]
        if "f" in names and intr.fx != intr.fy:
            raise InputError(f"camera model {self.model} has one focal length, "
                             f"got fx={intr.fx} fy={intr.fy}")
        extra = [n for n, v in zip(DIST_NAMES, intr.dist) if v != 0.0 and n not in names]
        if extra:
            raise InputError(f"camera model {self.model} cannot hold distortion {extra}")

    @classmethod
    def from_params(cls, camera_id, model, width, height, params) -> "ColmapCamera":
        """From COLMAP's model name, size and params (COLMAP pixel convention)."""
        if model not in MODELS:
            raise InputError(_unsupported(model))
        names = MODELS[model][1]
        params = np.asarray(params, dtype=np.float64).ravel()
        if params.size != len(names):
            raise InputError(f"camera model {model} needs {len(names)} parameters "
                             f"({' '.join(names)}), got {params.size}")
        if not np.all(np.isfinite(params)):
            raise InputError(f"camera parameters contain NaN or inf: {params.tolist()}")
        v = dict(zip(names, params.tolist()))
        cx, cy = pixels_from_colmap([v["cx"], v["cy"]]).tolist()
        intr = Intrinsics(width, height, v.get("fx", v.get("f")), v.get("fy", v.get("f")), cx, cy,
                          [v.get(n, 0.0) for n in DIST_NAMES])
        return cls(int(camera_id), model, intr)

    @classmethod
    def from_intrinsics(cls, camera_id: int, intr: Intrinsics, model: str | None = None
                        ) -> "ColmapCamera":
        """Wrap ``intr``; with ``model=None`` pick the simplest model that holds it exactly."""
        if model is None:
            used = {n for n, v in zip(DIST_NAMES, intr.dist) if v != 0.0}
            for name, (_, names) in MODELS.items():
                if ("f" not in names or intr.fx == intr.fy) and used <= set(names):
                    model = name
                    break
        return cls(int(camera_id), model, intr)

    def to_params(self) -> np.ndarray:
        """(k,) float64 COLMAP params of ``model``, in COLMAP's pixel convention."""
        i = self.intrinsics
        cx, cy = pixels_to_colmap([i.cx, i.cy]).tolist()
        v = dict(zip(DIST_NAMES, i.dist.tolist()), f=i.fx, fx=i.fx, fy=i.fy, cx=cx, cy=cy)
        return np.array([v[n] for n in MODELS[self.model][1]])


@dataclass(frozen=True, eq=False)
class ColmapImage:
    """One registered image.

    xys: (n, 2) float64 keypoints in gltex/OpenCV pixels; point3d_ids: (n,) int64, -1 = none.
    qvec: (4,) (qw, qx, qy, qz) as read from the file, or None; it is written back only while
    it still gives exactly ``cam_from_world.R``, otherwise ``cam_from_world.quaternion`` is.
    """

    image_id: int
    name: str
    camera_id: int
    cam_from_world: Pose
    xys: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    point3d_ids: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    qvec: np.ndarray | None = None

    def __post_init__(self):
        _check_id(self.image_id, "image_id")
        _check_id(self.camera_id, "camera_id")
        xys = _frozen(self.xys, np.float64, (-1, 2), "xys")
        ids = np.array(self.point3d_ids, dtype=np.int64, copy=True).ravel()
        if ids.shape[0] != xys.shape[0]:
            raise InputError(f"{xys.shape[0]} 2D points but {ids.shape[0]} point3D ids")
        if not np.all(np.isfinite(xys)):
            raise InputError("2D points contain NaN or inf")
        if np.any(ids < -1):
            raise InputError(f"point3D ids must be >= -1 (-1 = none), got {ids.min()}")
        _set(self, xys=xys, point3d_ids=_frozen(ids, np.int64, (-1,), "point3d_ids"))
        if self.qvec is not None:
            _set(self, qvec=_frozen(self.qvec, np.float64, (4,), "qvec"))

    @classmethod
    def from_qvec(cls, image_id, name, camera_id, qvec, tvec, xys, point3d_ids) -> "ColmapImage":
        """From COLMAP's (qw, qx, qy, qz), t and keypoints in gltex pixels."""
        q = np.asarray(qvec, dtype=np.float64)
        tvec = np.asarray(tvec, dtype=np.float64)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(tvec))):
            raise InputError(f"pose contains NaN or inf: q={q.tolist()} t={tvec.tolist()}")
        if np.linalg.norm(q) < 1e-6:
            raise InputError(f"quaternion norm is ~0: {q.tolist()}")
        return cls(int(image_id), name, int(camera_id), Pose.from_quaternion(q, tvec),
                   xys, point3d_ids, q)

    def qvec_to_write(self) -> np.ndarray:
        """(4,) quaternion to write: the one read, while it still encodes the pose exactly."""
        if self.qvec is not None and np.array_equal(rotation_from_quaternion(self.qvec),
                                                    self.cam_from_world.R):
            return self.qvec
        return self.cam_from_world.quaternion


@dataclass(frozen=True, eq=False)
class ColmapPoint3D:
    """One 3D point: xyz (3,) float64 world; rgb (3,) uint8; error in px;
    track (m, 2) int64 rows of (image_id, point2d_idx)."""

    point3d_id: int
    xyz: np.ndarray
    rgb: np.ndarray
    error: float = 0.0
    track: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))

    def __post_init__(self):
        _check_id(self.point3d_id, "point3D_id", 0, 2**63)
        rgb = np.asarray(self.rgb).ravel()
        if rgb.shape != (3,) or np.any(rgb < 0) or np.any(rgb > 255):
            raise InputError(f"rgb must be 3 values in 0..255, got {rgb.tolist()}")
        xyz = _frozen(np.ravel(self.xyz), np.float64, (3,), "xyz")
        if not (np.all(np.isfinite(xyz)) and np.isfinite(self.error)):
            raise InputError(f"3D point contains NaN or inf: {xyz.tolist()} {self.error}")
        track = _frozen(self.track, np.int64, (-1, 2), "track")
        if track.size and (track.min() < 0 or track.max() >= 2**31):
            raise InputError(f"track entries must be in 0..2**31-1, got {track.tolist()}")
        _set(self, xyz=xyz, rgb=_frozen(rgb, np.uint8, (3,), "rgb"), error=float(self.error),
             track=track)


@dataclass
class ColmapModel:
    """A sparse model: cameras, images and 3D points keyed by their COLMAP ids."""

    cameras: dict[int, ColmapCamera] = field(default_factory=dict)
    images: dict[int, ColmapImage] = field(default_factory=dict)
    points3d: dict[int, ColmapPoint3D] = field(default_factory=dict)

    def images_sorted(self) -> list[ColmapImage]:
        return [self.images[i] for i in sorted(self.images)]

    def camera_of(self, image_id: int) -> Camera:
        """The gltex Camera (intrinsics, cam_from_world, name) of one image."""
        im = self.images.get(image_id)
        if im is None or im.camera_id not in self.cameras:
            raise InputError(f"no image with image_id {image_id} and a known camera in the model")
        return Camera(self.cameras[im.camera_id].intrinsics, im.cam_from_world, im.name)

    def cameras_list(self) -> list[Camera]:
        """One gltex Camera per image, in image_id order."""
        return [self.camera_of(i) for i in sorted(self.images)]

    def image_by_name(self, name: str) -> ColmapImage:
        for im in self.images.values():
            if im.name == name:
                return im
        raise InputError(f"no image named {name!r} in the model ({len(self.images)} images)")

    @classmethod
    def from_cameras(cls, cameras: list[Camera]) -> "ColmapModel":
        """Model with one COLMAP camera per gltex Camera, ids 1..n, no keypoints or points."""
        m = cls()
        for i, cam in enumerate(cameras, start=1):
            m.cameras[i] = ColmapCamera.from_intrinsics(i, cam.intrinsics)
            m.images[i] = ColmapImage(i, cam.name or f"{i}", i, cam.pose)
        return m


def _unsupported(model) -> str:
    return f"camera model {model} is not supported (supported: {', '.join(MODELS)})"


@contextmanager
def _located(path, where):
    """Re-raise conversion and validation errors as InputError naming the file and place."""
    try:
        yield
    except InputError as e:
        if e.path is not None:
            raise
        raise InputError(f"{where}: {e.problem}", path) from e
    except (ValueError, IndexError, UnicodeDecodeError) as e:
        raise InputError(f"{where}: {e}", path) from e


def _check_size(cam: ColmapCamera) -> None:
    """A camera larger than the pixel limit would be rendered and decoded at that size
    (a decompression bomb in a camera file): InputError (gltex.io.photos.max_image_pixels)."""
    from gltex.io.photos import check_pixel_count

    check_pixel_count(cam.intrinsics.width, cam.intrinsics.height,
                      f"camera {cam.camera_id}", None)


def _add(table, key, value, what, path, where):
    if key in table:
        raise InputError(f"{where}: duplicate {what} {key}", path)
    table[key] = value


def _check_references(model, images_path, image_where, points_path, point_where):
    """Images must name known cameras; tracks must name known images and keypoint indices."""
    for iid, im in model.images.items():
        if im.camera_id not in model.cameras:
            raise InputError(f"{image_where(iid)}: image {iid} refers to unknown camera_id "
                             f"{im.camera_id}", images_path)
    for pid, p in model.points3d.items():
        for image_id, idx in p.track.tolist():
            im = model.images.get(image_id)
            if im is None:
                raise InputError(f"{point_where(pid)}: point {pid} track refers to unknown "
                                 f"image_id {image_id}", points_path)
            if not 0 <= idx < len(im.xys):
                raise InputError(f"{point_where(pid)}: point {pid} track refers to 2D point "
                                 f"{idx} of image {image_id}, which has {len(im.xys)}",
                                 points_path)


def _missing(path: Path, ext: str) -> list[str]:
    return [f"{n}{ext}" for n in _FILES if not (path / f"{n}{ext}").is_file()]


def read_model(path) -> ColmapModel:
    """Read a model directory; binary when all three .bin files are there (as COLMAP does)."""
    path = Path(path)
    if not path.is_dir():
        raise InputError("COLMAP model directory not found", path)
    if not _missing(path, ".bin"):
        return read_model_binary(path)
    if not _missing(path, ".txt"):
        return read_model_text(path)
    found = sorted(p.name for p in path.iterdir())
    raise InputError("no COLMAP model: looked for cameras/images/points3D .bin or .txt, found "
                     f"{found}", path)


def _require(path, ext) -> list[Path]:
    path = Path(path)
    if _missing(path, ext):
        raise InputError(f"COLMAP model is missing {_missing(path, ext)}", path)
    return [path / f"{n}{ext}" for n in _FILES]


# --- text --------------------------------------------------------------------------------

def _text_lines(path) -> list[str]:
    try:
        data = path.read_bytes()
    except OSError as e:
        raise InputError(f"cannot read: {e}", path) from e
    try:
        return data.decode("utf-8").split("\n")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        raise InputError(f"line {line}: not UTF-8 text (byte {data[e.start]:#04x} at offset "
                         f"{e.start}); COLMAP writes UTF-8", path) from e


def _data_lines(path):
    for n, line in enumerate(_text_lines(path), start=1):
        line = line.strip()
        if line and not line.startswith("#"):
            yield n, line


def read_model_text(path) -> ColmapModel:
    """Read cameras.txt, images.txt, points3D.txt from a directory."""
    cam_f, img_f, pts_f = _require(path, ".txt")
    m, img_line, pts_line = ColmapModel(), {}, {}
    for n, line in _data_lines(cam_f):
        with _located(cam_f, f"line {n}"):
            t = line.split()
            if len(t) < 4:
                raise InputError(f"expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[], got {line!r}")
            cam = ColmapCamera.from_params(int(t[0]), t[1], int(t[2]), int(t[3]),
                                           [float(x) for x in t[4:]])
            _check_size(cam)
        _add(m.cameras, cam.camera_id, cam, "camera_id", cam_f, f"line {n}")
    lines = _text_lines(img_f)
    i = 0
    while i < len(lines):
        n, line = i + 1, lines[i].strip()
        i += 1
        if not line or line.startswith("#"):
            continue
        points = lines[i].strip() if i < len(lines) else ""  # POINTS2D line, may be empty
        i += 1
        with _located(img_f, f"line {n}"):
            t = line.split(None, 9)
            if len(t) < 10:
                raise InputError("expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, "
                                 f"got {line!r}")
            q, tv = [float(x) for x in t[1:5]], [float(x) for x in t[5:8]]
        with _located(img_f, f"line {n + 1}"):
            p = points.split()
            if len(p) % 3:
                raise InputError(f"POINTS2D line must hold (X, Y, POINT3D_ID) triples, got "
                                 f"{len(p)} values (COLMAP writes two lines per image)")
            xy = pixels_from_colmap(np.array([float(x) for x in p[0::3]] +
                                             [float(y) for y in p[1::3]]).reshape(2, -1).T)
            ids = [int(x) for x in p[2::3]]
            if not np.all(np.isfinite(xy)):
                raise InputError("2D points contain NaN or inf")
        with _located(img_f, f"line {n}"):
            im = ColmapImage.from_qvec(int(t[0]), t[9], int(t[8]), q, tv, xy, ids)
        _add(m.images, im.image_id, im, "image_id", img_f, f"line {n}")
        img_line[im.image_id] = n
    rows = list(_data_lines(pts_f))
    fast = _points_text_fast(rows)
    if fast is not None:
        m.points3d = fast
        pts_line.update((pid, n) for pid, (n, _) in zip(fast, rows))
    for n, line in ([] if fast is not None else rows):
        with _located(pts_f, f"line {n}"):
            t = line.split()
            if len(t) < 8 or len(t) % 2:
                raise InputError("expected POINT3D_ID X Y Z R G B ERROR TRACK[] as "
                                 f"(IMAGE_ID, POINT2D_IDX), got {len(t)} values")
            track = np.array([int(x) for x in t[8:]], dtype=np.int64).reshape(-1, 2)
            pt = ColmapPoint3D(int(t[0]), [float(x) for x in t[1:4]],
                               [int(x) for x in t[4:7]], float(t[7]), track)
        _add(m.points3d, pt.point3d_id, pt, "point3D_id", pts_f, f"line {n}")
        pts_line[pt.point3d_id] = n
    _check_references(m, img_f, lambda k: f"line {img_line[k]}",
                      pts_f, lambda k: f"line {pts_line[k]}")
    return m


def _points_text_fast(rows: list[tuple[int, str]]) -> dict[int, ColmapPoint3D] | None:
    """points3D.txt data lines ``(line number, text)`` parsed and checked at once (numpy
    over all points instead of a ColmapPoint3D validation per point: Sceaux's 12,683
    points in 0.1 s rather than 1 s), giving exactly what the per-line reader gives; None
    when any line is malformed or out of range, and the per-line reader then names it."""
    try:
        parts = [line.split() for _, line in rows]
        n_tok = np.fromiter((len(t) for t in parts), np.int64, len(parts))
        if len(parts) and (n_tok.min() < 8 or (n_tok % 2).any()):
            return None
        head = np.array([t[:8] for t in parts], dtype=np.float64).reshape(-1, 8)
        ids = np.array([t[0] for t in parts], dtype=np.int64)
        rgb = np.array([t[4:7] for t in parts], dtype=np.int64).reshape(-1, 3)
        flat = np.array([x for t in parts for x in t[8:]], dtype=np.int64)
    except (ValueError, OverflowError):  # not a number, or not an integer where one is due
        return None
    xyz, err = head[:, 1:4], head[:, 7]
    if (ids.min(initial=0) < 0 or len(unique_values(ids)) != len(ids)
            or rgb.min(initial=0) < 0 or rgb.max(initial=0) > 255
            or not (np.isfinite(xyz).all() and np.isfinite(err).all())
            or flat.min(initial=0) < 0 or flat.max(initial=0) >= 2**31):
        return None
    # every point's arrays are read-only views of these (as _frozen makes them read-only)
    xyz, rgb, flat = np.ascontiguousarray(xyz), rgb.astype(np.uint8), flat.reshape(-1, 2)
    for a in (xyz, rgb, flat):
        a.setflags(write=False)
    ends = np.cumsum((n_tok - 8) // 2).tolist()
    out = {}
    start = 0
    for k, (pid, e, end) in enumerate(zip(ids.tolist(), err.tolist(), ends)):
        pt = object.__new__(ColmapPoint3D)
        _set(pt, point3d_id=pid, xyz=xyz[k], rgb=rgb[k], error=e, track=flat[start:end])
        out[pid] = pt
        start = end
    return out


def _f(x) -> str:
    return repr(float(x))


def _text_files(model: ColmapModel) -> dict[str, str]:
    cams = ["# Camera list with one line of data per camera:",
            "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]",
            f"# Number of cameras: {len(model.cameras)}"]
    for cid in sorted(model.cameras):
        c = model.cameras[cid]
        cams.append(" ".join([str(cid), c.model, str(c.intrinsics.width),
                              str(c.intrinsics.height), *map(_f, c.to_params())]))
    n_obs = sum(int(np.count_nonzero(im.point3d_ids != -1)) for im in model.images.values())
    imgs = ["# Image list with two lines of data per image:",
            "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME",
            "#   POINTS2D[] as (X, Y, POINT3D_ID)",
            f"# Number of images: {len(model.images)}, mean observations per image: "
            f"{n_obs / max(len(model.images), 1):g}"]
    for im in model.images_sorted():
        _check_name(im)
        pose = [*im.qvec_to_write().tolist(), *im.cam_from_world.t.tolist()]
        imgs.append(" ".join([str(im.image_id), *map(_f, pose), str(im.camera_id), im.name]))
        xy = pixels_to_colmap(im.xys).tolist()
        imgs.append(" ".join(f"{_f(x)} {_f(y)} {i}" for (x, y), i in
                             zip(xy, im.point3d_ids.tolist())))
    n_track = sum(len(p.track) for p in model.points3d.values())
    pts = ["# 3D point list with one line of data per point:",
           "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)",
           f"# Number of points: {len(model.points3d)}, mean track length: "
           f"{n_track / max(len(model.points3d), 1):g}"]
    for pid in sorted(model.points3d):
        p = model.points3d[pid]
        pts.append(" ".join([str(pid), *map(_f, p.xyz), *map(str, p.rgb.tolist()), _f(p.error),
                             *map(str, p.track.ravel().tolist())]))
    return {"cameras": cams, "images": imgs, "points3D": pts}


def _check_name(im: ColmapImage):
    if not im.name or im.name != im.name.strip() or any(c in im.name for c in "\n\r\x00"):
        raise InputError(f"image {im.image_id}: name {im.name!r} cannot be written to a COLMAP "
                         "file (empty, surrounding blanks, or a newline/NUL)")


# --- binary ------------------------------------------------------------------------------

class _Reader:
    """Bounds-checked little-endian reads; every failure is an InputError naming the file."""

    def __init__(self, path: Path):
        self.path, self.pos = path, 0
        try:
            self.data = path.read_bytes()
        except OSError as e:
            raise InputError(f"cannot read: {e}", path) from e

    def take(self, size: int, where: str) -> int:
        if self.pos + size > len(self.data):
            raise InputError(f"{where}: truncated (needs {size} bytes at offset {self.pos}, "
                             f"file has {len(self.data)})", self.path)
        start, self.pos = self.pos, self.pos + size
        return start

    def unpack(self, fmt: str, where: str) -> tuple:
        s = struct.Struct("<" + fmt)
        return s.unpack_from(self.data, self.take(s.size, where))

    def array(self, dtype: str, count: int, where: str) -> np.ndarray:
        dt = np.dtype(dtype)
        if count > (len(self.data) - self.pos) // dt.itemsize:
            raise InputError(f"{where}: truncated or corrupt (count {count} at offset "
                             f"{self.pos} exceeds the file)", self.path)
        return np.frombuffer(self.data, dt, count, self.take(count * dt.itemsize, where)).copy()

    def cstring(self, where: str) -> str:
        end = self.data.find(b"\x00", self.pos)
        if end < 0:
            raise InputError(f"{where}: truncated (image name has no terminating NUL)", self.path)
        raw, self.pos = self.data[self.pos:end], end + 1
        with _located(self.path, where):
            return raw.decode("utf-8")

    def count(self, min_record: int) -> int:
        (n,) = self.unpack("Q", "header")
        if n > (len(self.data) - self.pos) // min_record:
            raise InputError(f"header: corrupt record count {n}, or the file is truncated "
                             f"({len(self.data)} bytes cannot hold that many records)",
                             self.path)
        return n

    def finish(self):
        if self.pos != len(self.data):
            raise InputError(f"{len(self.data) - self.pos} unexpected bytes after the last record",
                             self.path)


def read_model_binary(path) -> ColmapModel:
    """Read cameras.bin, images.bin, points3D.bin from a directory."""
    cam_f, img_f, pts_f = (_Reader(f) for f in _require(path, ".bin"))
    m = ColmapModel()
    for k in range(cam_f.count(24)):
        where = f"camera record {k}"
        cid, mid, w, h = cam_f.unpack("iiQQ", where)
        if mid not in _MODEL_BY_ID:
            raise InputError(f"{where}: " + _unsupported(_UNSUPPORTED.get(mid, f"id {mid}")),
                             cam_f.path)
        params = cam_f.array("<f8", len(MODELS[_MODEL_BY_ID[mid]][1]), where)
        with _located(cam_f.path, where):
            cam = ColmapCamera.from_params(cid, _MODEL_BY_ID[mid], w, h, params)
            _check_size(cam)
        _add(m.cameras, cid, cam, "camera_id", cam_f.path, where)
    cam_f.finish()
    for k in range(img_f.count(73)):
        where = f"image record {k}"
        iid, *qt, cid = img_f.unpack("i7di", where)
        name = img_f.cstring(where)
        (n,) = img_f.unpack("Q", where)
        pts = img_f.array([("x", "<f8"), ("y", "<f8"), ("id", "<i8")], n, where)
        with _located(img_f.path, where):
            im = ColmapImage.from_qvec(iid, name, cid, qt[:4], qt[4:],
                                       pixels_from_colmap(np.stack([pts["x"], pts["y"]], -1)),
                                       pts["id"])
        _add(m.images, iid, im, "image_id", img_f.path, where)
    img_f.finish()
    for k in range(pts_f.count(51)):
        where = f"point record {k}"
        pid, x, y, z, r, g, b, err, n = pts_f.unpack("Q3d3BdQ", where)
        track = pts_f.array("<i4", 2 * n, where).astype(np.int64).reshape(-1, 2)
        with _located(pts_f.path, where):
            pt = ColmapPoint3D(pid, [x, y, z], [r, g, b], err, track)
        _add(m.points3d, pid, pt, "point3D_id", pts_f.path, where)
    pts_f.finish()
    order = {iid: k for k, iid in enumerate(m.images)}
    porder = {pid: k for k, pid in enumerate(m.points3d)}
    _check_references(m, img_f.path, lambda i: f"image record {order[i]}",
                      pts_f.path, lambda p: f"point record {porder[p]}")
    return m


def _binary_files(model: ColmapModel) -> dict[str, bytes]:
    cams = [struct.pack("<Q", len(model.cameras))]
    for cid in sorted(model.cameras):
        c = model.cameras[cid]
        cams += [struct.pack("<iiQQ", cid, MODELS[c.model][0], c.intrinsics.width,
                             c.intrinsics.height), c.to_params().astype("<f8").tobytes()]
    imgs = [struct.pack("<Q", len(model.images))]
    for im in model.images_sorted():
        _check_name(im)
        pts = np.empty(len(im.xys), [("x", "<f8"), ("y", "<f8"), ("id", "<i8")])
        xy = pixels_to_colmap(im.xys)
        pts["x"], pts["y"], pts["id"] = xy[:, 0], xy[:, 1], im.point3d_ids
        imgs += [struct.pack("<i7di", im.image_id, *im.qvec_to_write(), *im.cam_from_world.t,
                             im.camera_id), im.name.encode("utf-8") + b"\x00",
                 struct.pack("<Q", len(pts)), pts.tobytes()]
    pts = [struct.pack("<Q", len(model.points3d))]
    for pid in sorted(model.points3d):
        p = model.points3d[pid]
        pts += [struct.pack("<Q3d3BdQ", pid, *p.xyz, *p.rgb.tolist(), p.error, len(p.track)),
                p.track.astype("<i4").tobytes()]
    return {"cameras": b"".join(cams), "images": b"".join(imgs), "points3D": b"".join(pts)}


# --- writing -----------------------------------------------------------------------------

def write_model(model: ColmapModel, path, ext: str = ".txt") -> list[Path]:
    """Write cameras, images, points3D as ``ext`` (".txt" or ".bin") into directory ``path``.

    Each file is written atomically (temporary file + os.replace); returns the three paths.
    """
    path = Path(path)
    ext = ext if ext.startswith(".") else "." + ext
    if ext not in (".txt", ".bin"):
        raise InputError(f"COLMAP model extension must be .txt or .bin, got {ext!r}")
    _check_references(model, path / f"images{ext}", lambda i: f"image_id {i}",
                      path / f"points3D{ext}", lambda p: f"point3D_id {p}")
    if ext == ".txt":
        files = {k: ("\n".join(v) + "\n").encode("utf-8") for k, v in _text_files(model).items()}
    else:
        files = _binary_files(model)
    path.mkdir(parents=True, exist_ok=True)
    out = []
    for name in _FILES:
        atomic_write_bytes(path / f"{name}{ext}", files[name])
        out.append(path / f"{name}{ext}")
    return out

