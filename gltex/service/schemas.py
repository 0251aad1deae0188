"""Request and response bodies of the HTTP API (pydantic) and the typed options of every
job kind.

Request models refuse unknown fields. The same option models validate a job when it is
submitted (API process) and when it runs (worker), so a job stored in the queue always
has options its runner accepts. The defaults of the stage options are read from the
option dataclasses of ``gltex.options`` (the one source of defaults of every face); each
job model builds its dataclass with ``to_options()``. Units as in ``gltex.options``:
angles in degrees, distances in metres (scene units), image measures in pixels.
"""

from __future__ import annotations

import dataclasses
from typing import Annotated, Any, Literal, Union

from pydantic import (BaseModel, ConfigDict, Field, StrictBool, StrictInt, field_validator,
                      model_validator)

from gltex.options import (JACOBIANS, LOSSES, SELECT_METHODS, TEXTURE_MODES, AdjustOptions,
                           CullingOptions, RectangleOptions, SelectOptions, TextureOptions)
from gltex.service.store import STATES

FORMATS = ("glb", "obj", "dae", "citygml")
PathStr = Annotated[str, Field(min_length=1, max_length=1024,
                               description="path relative to the data folder")]
InputPath = Annotated[str, Field(min_length=1, max_length=1024,
                                 description="an existing file, as a path relative to the "
                                 "data folder (an upload: uploads/...)")]
Crs = Annotated[str, Field(min_length=1, max_length=64,
                           description="CRS of the model's world frame, e.g. EPSG:2154")]
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
SceneId = Annotated[str, Field(min_length=1, max_length=64)]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


def build_options(model: BaseModel, cls, **extra):
    """Dataclass ``cls`` from the fields of ``model`` that it shares with ``cls`` and that
    were given (a field left out keeps the dataclass default), plus ``extra``."""
    names = {f.name for f in dataclasses.fields(cls)}
    given = {k: getattr(model, k) for k in model.model_fields_set
             if k in names and k not in extra}
    return cls(**given, **extra)


# --- scenes ---------------------------------------------------------------------------

class SceneCreate(Strict):
    """A scene from files already in the data folder (uploaded or placed there)."""

    mesh: PathStr
    colmap: PathStr = Field(description="COLMAP sparse model folder (text or binary)")
    images: PathStr = Field(description="folder of the photos named in the COLMAP model")
    name: str | None = Field(None, max_length=200)
    masks: PathStr | None = Field(
        None, description="folder of per-photo masks in COLMAP's convention (the mask of "
        "photo DIR/IMG.jpg is DIR/IMG.jpg.png, of the photo's size, 0 = ignore the pixel), "
        "left out of visibility, colour gains and texturing; null: no masks")
    up: Vec3 | None = Field(
        None, description="the world's up direction (x, y, z), any length but not zero; "
        "null: Z when the model is georeferenced, else estimated from the cameras")


class PoseIn(Strict):
    """A COLMAP pose: qvec (qw, qx, qy, qz) and tvec of cam_from_world (x_cam = R X + t)."""

    qvec: Annotated[list[float], Field(min_length=4, max_length=4)]
    tvec: Vec3


# --- job options ----------------------------------------------------------------------

_T = TextureOptions


class TextureJobOptions(Strict):
    """Options of a texture job (``gltex.TextureOptions``; see `gltex texture --help`)
    and of its outputs. A field left out keeps the TextureOptions default."""

    mode: Literal[TEXTURE_MODES] = Field(  # type: ignore[valid-type]
        _T.mode, description="facade: rectified textures per planar façade, photos blended "
        "robustly; atlas: one photo per triangle (graph-cut MRF), no blending")
    gsd: float | None = Field(_T.gsd, gt=0, le=100, description="metres per texel "
                              "(null: from the best photo of each façade)")
    max_angle_deg: float = Field(_T.max_angle_deg, gt=0, le=90,
                                 description="largest viewing angle used, degrees")
    colour_adjust: StrictBool = Field(_T.colour_adjust,
                                      description="solve per-photo exposure gains")
    robust: StrictBool = Field(_T.robust, description="façade mode: vote out what stands "
                               "in front of the model (trees, people) instead of averaging")
    page_size: StrictInt = Field(_T.page_size, ge=64, le=16384,
                                 description="texture page side, texels")
    max_texels: float = Field(_T.max_texels, ge=1e4, le=4e9, description="total texel budget")
    max_hole_texels: StrictInt | None = Field(
        _T.max_hole_texels, ge=0, le=2**31 - 1, description="holes up to this many texels "
        "are interpolated (null: 0.5 % of the façade's texels, at least 64)")
    facade_angle_tol_deg: float = Field(_T.facade_angle_tol_deg, gt=0, le=45,
                                        description="façade segmentation: normal tolerance, "
                                        "degrees")
    facade_dist_tol: float | None = Field(_T.facade_dist_tol, gt=0, description="façade "
                                          "segmentation: plane distance tolerance, metres "
                                          "(null: 1e-3 of the mesh diagonal)")
    chart_max_faces: StrictInt = Field(_T.chart_max_faces, ge=0, le=2**31 - 1,
                                       description="façade mode: planar regions of at most "
                                       "this many faces are gathered into charts (0: none)")
    chart_angle_deg: float = Field(_T.chart_angle_deg, gt=0, le=89, description="façade "
                                   "mode: a chart's normals stay within this angle of its "
                                   "mean, degrees")
    smoothness: float = Field(_T.smoothness, ge=0, le=1000, description="atlas mode: Potts "
                              "weight relative to the data term")
    unseen_rgb: tuple[Annotated[StrictInt, Field(ge=0, le=255)],
                      Annotated[StrictInt, Field(ge=0, le=255)],
                      Annotated[StrictInt, Field(ge=0, le=255)]] = Field(
        _T.unseen_rgb, description="colour of the texels no photo saw (alpha 0)")
    detect_occluders: StrictBool = Field(
        _T.detect_occluders, description="find what stands in front of the mesh in each "
        "photo (trees, cars, people) by warping its neighbours into it through the mesh, "
        "and leave it out wherever a photo colours the model")
    occluder_neighbours: StrictInt = Field(_T.occluder_neighbours, ge=2, le=16,
                                           description="photos compared with each photo")
    occluder_grid: StrictInt = Field(_T.occluder_grid, ge=32, le=8192, description="long "
                                     "side (pixels) of the grid detection works on")
    occluder_tol: float = Field(_T.occluder_tol, gt=0, le=5, description="log-RGB "
                                "difference at which two views of a point disagree")
    occluder_points3d: StrictBool = Field(
        _T.occluder_points3d, description="also place the detections in 3-D and mark them "
        "in every photo (finds a flat-painted car from its details)")
    rebalance: StrictBool = Field(False, description="re-texture after a pose update: "
                                  "re-solve every photo's exposure gain (false: only the "
                                  "moved photos', the others held, so only what the moved "
                                  "photos feed changes); a full run always solves all")
    formats: list[Literal[FORMATS]] = Field(  # type: ignore[valid-type]
        default_factory=lambda: ["glb"], max_length=4,
        description="model.glb is always written; also obj, dae, citygml")
    thumbnail_size: StrictInt = Field(512, ge=0, le=2048, description="width of "
                                      "model_thumbnail.png, px (0: no thumbnail)")
    crs: Crs | None = None

    def to_options(self) -> TextureOptions:
        """The TextureOptions of this job: only the given fields, the rest defaults."""
        return build_options(self, TextureOptions)


class VisibilityJobOptions(Strict):
    """Options of a visibility job (``gltex.CullingOptions``); result: visibility.npz
    (see `gltex visibility --help`)."""

    max_angle_deg: float = Field(CullingOptions.max_angle_deg, gt=0, le=90,
                                 description="largest viewing angle counted, degrees")
    max_distance: float | None = Field(CullingOptions.max_distance, gt=0,
                                       description="largest camera-to-triangle distance "
                                       "counted, scene units (null: no limit)")
    back_face: StrictBool = Field(CullingOptions.back_face, description="drop triangles "
                                  "whose front side faces away from the camera")
    two_sided: StrictBool = Field(CullingOptions.two_sided, description="treat both sides "
                                  "of a triangle as its front (meshes with mixed winding)")
    save_buffers: StrictBool = Field(False, description="also write colour-coded label and "
                                     "depth PNGs per photo into buffers/")

    def to_options(self) -> CullingOptions:
        return build_options(self, CullingOptions)


_A = AdjustOptions
_SIGMA = dict(gt=0, le=1e4)


class AdjustJobOptions(Strict):
    """Options of an adjust job: bundle adjustment of the scene's current COLMAP model
    (``gltex.adjust`` with ``gltex.AdjustOptions``; file formats in `gltex adjust
    --help`). Results: adjust/ (the refined model, COLMAP text or binary) and
    report.json; the refined adjust/images.txt can become the scene's poses
    (POST /scenes/{id}/poses with images_file)."""

    gcp: InputPath | None = Field(None, description="ground control points (gcp.json)")
    lines: InputPath | None = Field(None, description="control lines (lines.json)")
    gps: InputPath | None = Field(None, description="GPS camera-centre priors (gps.json)")
    tie_sigma_px: float = Field(_A.tie_sigma_px, **_SIGMA,
                                description="std of tie-point measurements, px")
    gcp_sigma_px: float = Field(_A.gcp_sigma_px, **_SIGMA,
                                description="std of GCP image measurements, px")
    line_sigma_px: float = Field(_A.line_sigma_px, **_SIGMA, description="std of line "
                                 "points without their own sigma_px, px")
    loss: Literal[LOSSES] = Field(_A.loss,  # type: ignore[valid-type]
                                  description="robust loss of the first solves")
    loss_scale: float = Field(_A.loss_scale, gt=0, le=1e3, description="where the robust "
                              "loss departs from least squares, in sigmas")
    reject_sigmas: float = Field(_A.reject_sigmas, gt=0, le=1e3, description="reject "
                                 "observations beyond this many sigmas")
    max_rounds: StrictInt = Field(_A.max_rounds, ge=1, le=50,
                                  description="robust solve / rejection rounds at most")
    max_nfev: StrictInt = Field(_A.max_nfev, ge=1, le=10000,
                                description="function evaluations per solve at most")
    self_calibrate: StrictBool = Field(_A.self_calibrate, description="also estimate fx fy "
                                       "cx cy k1 k2 p1 p2 per COLMAP camera")
    covariance: StrictBool = Field(_A.covariance, description="compute the covariance "
                                   "(per-photo standard deviations) after the final solve")
    jacobian: Literal[JACOBIANS] = Field(  # type: ignore[valid-type]
        _A.jacobian, description="analytic Jacobian or finite differences on its sparsity "
        "pattern")
    per_facade: StrictBool = Field(_A.per_facade, description="per-façade runs in local "
                                   "frames (façades of the scene's mesh), merged by a "
                                   "global run")
    binary: StrictBool = Field(False, description="write the refined model as .bin")

    def to_options(self) -> AdjustOptions:
        return build_options(self, AdjustOptions)


_R = RectangleOptions


class RectangleJobOptions(Strict):
    """The GPS pre-selection rectangle of a wall (``gltex.RectangleOptions``), metres."""

    depth: float = Field(_R.depth, gt=0, le=1e4, description="in front of the wall")
    side: float = Field(_R.side, ge=0, le=1e4, description="beyond each end of the wall")
    back: float = Field(_R.back, ge=0, le=1e4,
                        description="behind the wall plane still accepted (GPS error)")

    def to_options(self) -> RectangleOptions:
        return build_options(self, RectangleOptions)


_S = SelectOptions


class SelectJobOptions(Strict):
    """Options of a select job: texture-quality measures and a subset of the scene's
    photos (``gltex.select`` with ``gltex.SelectOptions``; outputs as in `gltex select
    --help`). Results: select/selection.json, report.html, maps/*.png, triangles.npz.
    GPS pre-selection from ``gps`` (gps.json) or the photos' EXIF (``exif_gps`` with
    ``crs`` or ``enu_origin``)."""

    method: Literal[SELECT_METHODS] = Field(  # type: ignore[valid-type]
        _S.method, description="greedy (largest quality-weighted gain in coverage) or "
        "entropy (viewpoint entropy of the triangles not yet seen)")
    max_images: StrictInt | None = Field(_S.max_images, ge=1, le=100_000, description="at "
                                         "most this many photos (null: until the coverage "
                                         "of all photos)")
    max_angle_deg: float = Field(_S.max_angle_deg, gt=0, le=90,
                                 description="largest viewing angle counted, degrees")
    min_pixels: StrictInt = Field(_S.min_pixels, ge=1, le=10**6, description="visible "
                                  "pixels for a photo to see a triangle")
    skip_ground: StrictBool = Field(_S.skip_ground, description="leave the ground out of "
                                    "the analysis")
    rectangle: RectangleJobOptions = Field(default_factory=RectangleJobOptions)
    gps: InputPath | None = Field(None, description="gps.json for the pre-selection")
    exif_gps: StrictBool = Field(False, description="pre-select from the photos' EXIF GPS "
                                 "(needs crs or enu_origin)")
    crs: Crs | None = None
    enu_origin: Annotated[list[float], Field(min_length=2, max_length=3)] | None = Field(
        None, description="the model frame is local east-north-up about this WGS 84 point: "
        "[lat_deg, lon_deg, h_m]")

    @model_validator(mode="after")
    def _gps_source(self):
        if self.gps is not None and self.exif_gps:
            raise ValueError("give either gps or exif_gps, not both")
        if self.exif_gps and (self.crs is None) == (self.enu_origin is None):
            raise ValueError("exif_gps needs the model frame: give either crs or enu_origin")
        if not self.exif_gps and (self.crs is not None or self.enu_origin is not None):
            raise ValueError("crs and enu_origin are for exif_gps")
        return self

    @field_validator("enu_origin")
    @classmethod
    def _lat_lon(cls, v):
        if v is not None and not (-90 <= v[0] <= 90 and -180 <= v[1] <= 360):
            raise ValueError("enu_origin: latitude in [-90, 90], longitude in [-180, 360]")
        return v

    def enu_reference(self) -> tuple[float, float, float] | None:
        """(lat_deg, lon_deg, h_m) of ``enu_origin`` (height 0 when not given)."""
        if self.enu_origin is None:
            return None
        lat, lon, *h = self.enu_origin
        return (lat, lon, h[0] if h else 0.0)

    def to_options(self) -> SelectOptions:
        return build_options(self, SelectOptions, rectangle=self.rectangle.to_options())


class ViewCamera(Strict):
    """A pinhole view: camera centre and target point in world coordinates (absolute),
    the up direction and the horizontal field of view."""

    center: Vec3
    target: Vec3
    up: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 1.0])
    fov_deg: float = Field(45.0, ge=5, le=150)

    @model_validator(mode="after")
    def _distinct(self):
        if self.center == self.target:
            raise ValueError("center and target must differ")
        if not any(self.up):
            raise ValueError("up must not be the zero vector")
        return self


class ThumbnailJobOptions(Strict):
    """A render of a completed texture job's model: ``size`` px wide (4:3), from the
    default three-quarter view (azimuth / elevation in degrees) or from ``camera``."""

    job_id: str = Field(min_length=1, max_length=64)
    size: StrictInt = Field(512, ge=16, le=2048)
    azimuth_deg: float = Field(-35.0, ge=-360, le=360)
    elevation_deg: float = Field(25.0, ge=-89, le=89)
    camera: ViewCamera | None = None


class PosesUpdate(Strict):
    """New poses for a scene: a whole COLMAP images file, given as text (``images_txt``)
    or as the path of an uploaded images.txt / images.bin (``images_file``), whose image
    names must be in the scene; or poses for some photos by name (``poses``).
    ``retexture`` submits a texture job on the new poses with these options."""

    images_txt: str | None = Field(None, max_length=64 * 2**20)
    images_file: PathStr | None = None
    poses: dict[Annotated[str, Field(max_length=512)], PoseIn] | None = Field(
        None, max_length=100_000)
    retexture: TextureJobOptions | None = None

    @model_validator(mode="after")
    def _one_source(self):
        given = [x is not None for x in (self.images_txt, self.images_file, self.poses)]
        if sum(given) != 1:
            raise ValueError("give exactly one of images_txt, images_file and poses")
        if self.poses is not None and not self.poses:
            raise ValueError("poses must name at least one photo")
        return self


# --- job requests ---------------------------------------------------------------------

class TextureJob(Strict):
    kind: Literal["texture"]
    scene_id: SceneId
    options: TextureJobOptions = Field(default_factory=TextureJobOptions)


class VisibilityJob(Strict):
    kind: Literal["visibility"]
    scene_id: SceneId
    options: VisibilityJobOptions = Field(default_factory=VisibilityJobOptions)


class SelectJob(Strict):
    kind: Literal["select"]
    scene_id: SceneId
    options: SelectJobOptions = Field(default_factory=SelectJobOptions)


class AdjustJob(Strict):
    kind: Literal["adjust"]
    scene_id: SceneId
    options: AdjustJobOptions = Field(default_factory=AdjustJobOptions)


class ThumbnailJob(Strict):
    kind: Literal["thumbnail"]
    options: ThumbnailJobOptions


JobRequest = Annotated[Union[TextureJob, VisibilityJob, SelectJob, AdjustJob, ThumbnailJob],
                       Field(discriminator="kind")]

OPTION_MODELS: dict[str, type[Strict]] = {
    "texture": TextureJobOptions, "visibility": VisibilityJobOptions,
    "select": SelectJobOptions, "adjust": AdjustJobOptions, "thumbnail": ThumbnailJobOptions}
JOB_KINDS = tuple(OPTION_MODELS)
# option dataclass fields a client does not set: the worker's memory and sampling budgets
SERVER_FIELDS: dict[str, tuple[str, ...]] = {"texture": ("photo_budget_bytes",
                                                         "colour_points", "occlusion_dir")}
# job options that name input files in the data folder
INPUT_FIELDS: dict[str, tuple[str, ...]] = {"adjust": ("gcp", "lines", "gps"),
                                            "select": ("gps",)}


# --- responses ------------------------------------------------------------------------

class Out(BaseModel):
    model_config = ConfigDict(extra="ignore")


class JobOut(Out):
    """A job: state (queued, running, completed, failed, cancelled), stage, progress (0..1
    of the current stage), error, attempts and, once completed, its result summary."""

    id: str
    kind: str
    scene_id: str | None
    scene_version: int | None
    options: dict[str, Any]
    state: Literal[STATES]  # type: ignore[valid-type]
    stage: str | None
    progress: float
    error: str | None
    attempts: int
    max_attempts: int
    worker: str | None
    cancel_requested: bool
    result: dict[str, Any] | None
    created: float = Field(description="seconds since the epoch")
    started: float | None
    finished: float | None


class SceneOut(Out):
    """A scene: its files (relative to the data folder) and its current pose version."""

    id: str
    name: str
    mesh: str
    images: str
    colmap: str = Field(description="the COLMAP model the scene was created from")
    version: int = Field(description="pose version (1: as created; +1 per pose update)")
    n_images: int
    created: float
    updated: float
    masks: str | None = Field(None, description="photo masks folder (null: none)")
    up: list[float] | None = Field(None, description="the up direction given at creation "
                                   "(null: Z or estimated; a job's model.json says which)")


class PoseOut(Out):
    qvec: list[float] = Field(description="(qw, qx, qy, qz) of cam_from_world")
    tvec: list[float]


class SceneWithPoses(SceneOut):
    poses: dict[str, PoseOut] = Field(description="current poses by photo name")


class PosesUpdated(Out):
    scene: SceneOut
    changed: list[str] = Field(description="photos whose pose changed")
    job: JobOut | None = Field(description="the texture job submitted with retexture")


class UploadOut(Out):
    path: str = Field(description="where the file is, relative to the data folder")
    bytes: int


class FileOut(Out):
    name: str
    bytes: int


class Health(Out):
    status: Literal["ok"]
    version: str
    workers: int


class WorkerOut(Out):
    id: str
    pid: int
    slot: int | None
    device: str | None
    renderer: str | None
    started: float
    heartbeat: float
    job_id: str | None


class Stats(Out):
    jobs: dict[str, int] = Field(description="number of jobs in each state")
    workers: int
