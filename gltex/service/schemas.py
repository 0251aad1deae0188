"""Request bodies of the HTTP API (pydantic, unknown fields refused) and job options.

The same option models validate a job when it is submitted (API process) and when it
runs (worker), so a job stored in the queue always has options its runner accepts.
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictInt, model_validator

FORMATS = ("glb", "obj", "dae", "citygml")
PathStr = Annotated[str, Field(min_length=1, max_length=1024,
                               description="path relative to the data folder")]
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


# --- scenes ---------------------------------------------------------------------------

class SceneCreate(Strict):
    """A scene from files already in the data folder (uploaded or placed there)."""

    mesh: PathStr
    colmap: PathStr = Field(description="COLMAP sparse model folder (text or binary)")
    images: PathStr = Field(description="folder of the photos named in the COLMAP model")
    name: str | None = Field(None, max_length=200)


class PoseIn(Strict):
    """A COLMAP pose: qvec (qw, qx, qy, qz) and tvec of cam_from_world (x_cam = R X + t)."""

    qvec: Annotated[list[float], Field(min_length=4, max_length=4)]
    tvec: Vec3


# --- job options ----------------------------------------------------------------------

class TextureJobOptions(Strict):
    """Options of a texture job (see `gltex texture --help`); None keeps the default."""

    mode: Literal["facade", "atlas"] = "facade"
    gsd: float | None = Field(None, gt=0, le=100, description="metres per texel")
    max_angle_deg: float | None = Field(None, gt=0, le=90)
    colour_adjust: StrictBool = True
    page_size: StrictInt | None = Field(None, ge=64, le=16384)
    max_texels: float | None = Field(None, ge=1e4, le=4e9)
    formats: list[Literal["glb", "obj", "dae", "citygml"]] = Field(
        default_factory=lambda: ["glb"], max_length=4)
    thumbnail_size: StrictInt = Field(512, ge=0, le=2048, description="0: no thumbnail")
    crs: str | None = Field(None, max_length=64)


class VisibilityJobOptions(Strict):
    max_angle_deg: float = Field(75.0, gt=0, le=90)
    max_distance: float | None = Field(None, gt=0)


StageValue = Union[StrictBool, StrictInt, float, Annotated[str, Field(max_length=4096)],
                   Annotated[list[Union[StrictInt, float, Annotated[str, Field(max_length=4096)]]],
                             Field(max_length=64)]]


class StageJobOptions(Strict):
    """Options of a select / adjust job: the stage's command-line options by name
    (``max_angle`` or ``--max-angle``) with their values; True / False for flags. Options
    that take paths are resolved inside the data folder; --mesh, --colmap, --images and
    --out are filled in from the scene and the job."""

    args: dict[Annotated[str, Field(max_length=64)], StageValue] = Field(
        default_factory=dict, max_length=64)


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

SceneId = Annotated[str, Field(min_length=1, max_length=64)]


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
    options: StageJobOptions = Field(default_factory=StageJobOptions)


class AdjustJob(Strict):
    kind: Literal["adjust"]
    scene_id: SceneId
    options: StageJobOptions = Field(default_factory=StageJobOptions)


class ThumbnailJob(Strict):
    kind: Literal["thumbnail"]
    options: ThumbnailJobOptions


JobRequest = Annotated[Union[TextureJob, VisibilityJob, SelectJob, AdjustJob, ThumbnailJob],
                       Field(discriminator="kind")]

OPTION_MODELS: dict[str, type[Strict]] = {
    "texture": TextureJobOptions, "visibility": VisibilityJobOptions,
    "select": StageJobOptions, "adjust": StageJobOptions, "thumbnail": ThumbnailJobOptions}
JOB_KINDS = tuple(OPTION_MODELS)
