"""The option dataclasses of every stage: the one source of defaults.

The API (``gltex.texture(scene, TextureOptions(...))``), the command line (whose
defaults are read from these classes) and the service's typed job options all build
these. Each validates itself when built and raises ``OptionError`` (an ``InputError``)
naming the field, the allowed range and the value; the command line re-raises it with the
flag's name (``gltex.cliargs.option_flags``).
This module imports nothing heavy, so the command line can build its parsers cheaply.
Units: angles in degrees, distances in metres (scene units), image measures in pixels.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

from gltex.errors import InputError

TEXTURE_MODES = ("facade", "atlas")
LOSSES = ("linear", "huber", "soft_l1", "cauchy")
JACOBIANS = ("analytic", "sparse-fd")
PAIR_MODES = ("auto", "all", "nearest")
GEOMETRIES = ("essential", "fundamental")
SELECT_METHODS = ("greedy", "entropy")


class OptionError(InputError):
    """An option value out of range. ``option``: the dataclass field (``rectangle.depth``
    for a nested one); ``detail``: the problem without the name ("must be ..., got ...")."""

    def __init__(self, option: str, detail: str):
        self.option = option
        self.detail = detail
        super().__init__(f"{option} {detail}")


def check_number(name: str, value, low: float | None = None, high: float | None = None, *,
                 open_low: bool = True, integer: bool = False, unit: str = "") -> None:
    """OptionError (``name``: the field, or a flag for a check of the command line) unless ``value`` is a finite number (an integer with ``integer``) in the
    range: ``low < value`` (``low <= value`` without ``open_low``) and ``value <= high``."""
    kind = "an integer" if integer else "a number"
    ok = isinstance(value, numbers.Real) and not isinstance(value, bool) and (
        not integer or float(value).is_integer()) and math.isfinite(value)
    if ok and low is not None:
        ok = value > low if open_low else value >= low
    if ok and high is not None:
        ok = value <= high
    if not ok:
        if low is not None and high is not None:
            rng = f" in {'(' if open_low else '['}{low:g}, {high:g}]"
        elif low is not None:
            rng = f" {'>' if open_low else '>='} {low:g}"
        else:
            rng = ""
        unit = f" {unit}" if unit else ""
        raise OptionError(name, f"must be {kind}{rng}{unit}, got {value!r}")


def _angle(name: str, value, high: float = 90.0) -> None:
    check_number(name, value, 0.0, high, unit="degrees")



@dataclass(frozen=True)
class TextureOptions:
    """mode: "facade" (rectified textures, blended robustly) or "atlas" (one photo per
    triangle, no blending); gsd: metres per texel (None: from the best photo);
    max_angle_deg: viewing-angle limit for visibility and sampling (degrees);
    colour_adjust: solve per-photo exposure gains; page_size: texture page side (texels);
    max_texels: total texel budget; max_hole_texels: holes up to this size are
    interpolated (None: 0.5 % of the façade's texels, at least 64); photo_budget_bytes:
    memory for decoded photos and for GPU photo layers, each; facade_angle_tol_deg /
    facade_dist_tol: façade segmentation (None: 1e-3 of the mesh diagonal);
    chart_max_faces / chart_angle_deg: façade mode gathers the triangles of planar regions
    of at most this many faces (and under 0.1 % of the mesh's area: the noisy and curved
    parts of a photogrammetric mesh) into charts whose normals stay within this angle of
    their mean, each textured as one façade on its mean plane (0: no charts;
    ``gltex.facades.segment_facades``);
    detect_occluders: find what stands in front of the mesh in each photo (trees, cars,
    people; gltex.zbuffer.occluders) and leave it out wherever a photo colours the model
    (hard cut at occlusion 0.5 in visibility counts, colour observations and the depth
    test; the soft weight 1 - occlusion multiplied into the blending weight);
    occluder_neighbours: photos compared with each photo; occluder_grid: long side
    (pixels) of the reduced grid detection works on; occluder_tol: log-RGB difference at
    which two views of a surface point disagree; occluder_points3d: also place the
    detections in 3-D and mark them in every photo (``DetectionSettings.points3d``: a
    flat-painted car found from its details; it lowers the Sceaux leave-one-out, so off);
    occlusion_dir: also write each photo's
    detected occlusion there as STEM.occlusion.png (STEM: the photo's name without its
    extension; reduced grid, 255 = occluded; ``gltex texture --save-buffers``)."""

    mode: str = "facade"
    gsd: float | None = None
    max_angle_deg: float = 89.0
    colour_adjust: bool = True
    robust: bool = True
    page_size: int = 4096
    max_texels: float = 16e6
    max_hole_texels: int | None = None
    unseen_rgb: tuple[int, int, int] = (255, 0, 255)
    photo_budget_bytes: int = 1_500_000_000
    facade_angle_tol_deg: float = 5.0
    facade_dist_tol: float | None = None
    chart_max_faces: int = 8
    chart_angle_deg: float = 30.0
    colour_points: int = 20000
    smoothness: float = 1.0  # atlas mode: Potts weight relative to the data term
    detect_occluders: bool = False
    occluder_neighbours: int = 5
    occluder_grid: int = 320
    occluder_tol: float = 0.3
    occluder_points3d: bool = False
    occlusion_dir: str | None = None

    def __post_init__(self):
        if self.mode not in TEXTURE_MODES:
            raise OptionError("mode", f"must be one of {TEXTURE_MODES}, got {self.mode!r}")
        if self.gsd is not None:
            check_number("gsd", self.gsd, 0.0, unit="metres per texel")
        _angle("max_angle_deg", self.max_angle_deg)
        check_number("page_size", self.page_size, 64, 65536, open_low=False, integer=True,
                unit="texels")
        check_number("max_texels", self.max_texels, 0.0)
        if self.max_hole_texels is not None:
            check_number("max_hole_texels", self.max_hole_texels, 0, open_low=False, integer=True)
        if len(self.unseen_rgb) != 3 or not all(
                isinstance(c, int) and 0 <= c <= 255 for c in self.unseen_rgb):
            raise OptionError("unseen_rgb", f"must be 3 integers in 0..255, got "
                                            f"{self.unseen_rgb!r}")
        check_number("photo_budget_bytes", self.photo_budget_bytes, 0)
        check_number("facade_angle_tol_deg", self.facade_angle_tol_deg, 0.0, 90.0, unit="degrees")
        if self.facade_dist_tol is not None:
            check_number("facade_dist_tol", self.facade_dist_tol, 0.0, unit="metres")
        check_number("chart_max_faces", self.chart_max_faces, 0, open_low=False, integer=True)
        check_number("chart_angle_deg", self.chart_angle_deg, 0.0, 89.0, unit="degrees")
        check_number("colour_points", self.colour_points, 1, open_low=False, integer=True)
        check_number("smoothness", self.smoothness, 0.0, open_low=False)
        check_number("occluder_neighbours", self.occluder_neighbours, 2, 16, open_low=False,
                     integer=True)
        check_number("occluder_grid", self.occluder_grid, 32, 8192, open_low=False,
                     integer=True, unit="pixels")
        check_number("occluder_tol", self.occluder_tol, 0.0, 5.0)



@dataclass(frozen=True)
class CullingOptions:
    """max_angle_deg: largest viewing angle kept (degrees, default 75);
    max_distance: largest camera-to-centroid distance kept (scene units; None = no limit);
    back_face: drop triangles whose front side faces away from the camera;
    two_sided: treat both sides of a triangle as its front (meshes with mixed winding)."""

    max_angle_deg: float = 75.0
    max_distance: float | None = None
    back_face: bool = True
    two_sided: bool = False

    def __post_init__(self):
        _angle("max_angle_deg", self.max_angle_deg, 180.0)
        if self.max_distance is not None and not (  # inf: no limit, as None
                isinstance(self.max_distance, numbers.Real) and self.max_distance == math.inf):
            check_number("max_distance", self.max_distance, 0.0, unit="metres")



@dataclass(frozen=True)
class RectangleOptions:
    """depth: metres in front of the wall; side: metres beyond each end of the wall;
    back: metres behind the wall plane still accepted (GPS error)."""

    depth: float = 30.0
    side: float = 10.0
    back: float = 2.0

    def __post_init__(self):
        check_number("rectangle.depth", self.depth, 0.0, unit="metres")
        for name in ("side", "back"):
            check_number(f"rectangle.{name}", getattr(self, name), 0.0, open_low=False,
                    unit="metres")



@dataclass(frozen=True)
class SelectOptions:
    """method: "greedy" or "entropy"; max_images: budget K (None: until the coverage of
    all candidates); max_angle_deg: largest viewing angle counted (degrees);
    min_pixels: visible pixels for a photo to see a triangle; skip_ground: leave the
    ground façades out of the analysis; rectangle: GPS pre-selection rectangle."""

    method: str = "greedy"
    max_images: int | None = None
    max_angle_deg: float = 85.0
    min_pixels: int = 4
    skip_ground: bool = False
    rectangle: RectangleOptions = field(default_factory=RectangleOptions)

    def __post_init__(self):
        if self.method not in SELECT_METHODS:
            raise OptionError("method", f"must be one of {SELECT_METHODS}, got {self.method!r}")
        if self.max_images is not None:
            check_number("max_images", self.max_images, 1, open_low=False, integer=True)
        _angle("max_angle_deg", self.max_angle_deg)
        check_number("min_pixels", self.min_pixels, 1, open_low=False, integer=True)



@dataclass(frozen=True)
class AdjustOptions:
    """Sigmas in pixels for image measurements: tie points, GCP image measurements, and
    points along control lines that carry no ``sigma_px`` of their own; ``loss_scale``
    and ``reject_sigmas`` in units of the observation's sigma; ``self_calibrate``
    estimates fx fy cx cy k1 k2 p1 p2 per COLMAP camera; ``per_facade`` orients each
    façade's photos in its own local frame first (``gltex.adjust`` needs the mesh)."""

    tie_sigma_px: float = 1.0
    gcp_sigma_px: float = 1.0
    line_sigma_px: float = 1.0
    loss: str = "huber"
    loss_scale: float = 2.0
    reject_sigmas: float = 5.0
    max_rounds: int = 6
    self_calibrate: bool = False
    max_nfev: int = 200
    covariance: bool = True
    jacobian: str = "analytic"
    per_facade: bool = False

    def __post_init__(self):
        if self.loss not in LOSSES:
            raise OptionError("loss", f"must be one of {', '.join(LOSSES)}, got {self.loss!r}")
        if self.jacobian not in JACOBIANS:
            raise OptionError("jacobian", f"must be one of {', '.join(JACOBIANS)}, "
                                          f"got {self.jacobian!r}")
        for name in ("tie_sigma_px", "gcp_sigma_px", "line_sigma_px", "loss_scale",
                     "reject_sigmas"):
            check_number(name, getattr(self, name), 0.0)
        for name in ("max_rounds", "max_nfev"):
            check_number(name, getattr(self, name), 1, open_low=False, integer=True)



@dataclass(frozen=True)
class MatchOptions:
    """Parameters of `match_photos` (pixels are full-size photo pixels)."""

    max_features: int = 4000        # SIFT keypoints per photo (strongest kept)
    max_side: int = 2000            # photos are downscaled to this longest side for SIFT
    ratio: float = 0.8              # Lowe's ratio test
    pairs: str = "auto"             # auto: all pairs up to all_pairs_max photos, else nearest
    all_pairs_max: int = 30
    neighbors: int = 10             # nearest mode: partners per photo
    max_view_angle_deg: float = 75.0
    geometry: str = "essential"     # RANSAC model of the pair check
    ransac_px: float = 2.0          # RANSAC threshold, pixels
    min_matches: int = 15           # fewer verified matches: the pair is dropped
    max_error_px: float = 4.0       # largest reprojection error of a kept observation ...
    error_scale: float = 5.0        # ... or this many times the median error, if larger
    min_angle_deg: float = 1.5      # smallest intersection angle of a kept track
    pose_check: bool = True         # use the model's (approximate) poses in the pair check
    epipolar_band_px: float = 80.0  # ... matches this far from the poses' epipolar lines go

    def __post_init__(self):
        if self.pairs not in PAIR_MODES:
            raise OptionError("pairs", f"must be one of {PAIR_MODES}, got {self.pairs!r}")
        if self.geometry not in GEOMETRIES:
            raise OptionError("geometry", f"must be one of {GEOMETRIES}, got {self.geometry!r}")
        if not (isinstance(self.ratio, numbers.Real) and 0 < self.ratio < 1):
            raise OptionError("ratio", f"must be a number in (0, 1), got {self.ratio!r}")
        for name in ("max_features", "max_side", "neighbors", "min_matches", "all_pairs_max"):
            check_number(name, getattr(self, name), 1, open_low=False, integer=True)
        _angle("max_view_angle_deg", self.max_view_angle_deg, 180.0)
        check_number("error_scale", self.error_scale, 0.0, open_low=False)
        check_number("min_angle_deg", self.min_angle_deg, 0.0, 90.0, open_low=False,
                unit="degrees")
        for name in ("ransac_px", "max_error_px", "epipolar_band_px"):
            check_number(name, getattr(self, name), 0.0, unit="px")
