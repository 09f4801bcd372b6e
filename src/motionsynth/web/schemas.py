"""The JSON shapes of the editor's API (they appear in ``/openapi.json``).

Masks travel as one string per frame with one character per joint, ``"1"`` = given and ``"0"`` = to
synthesise: a (T, J) boolean array in about T * J bytes of JSON instead of five times that.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

JobState = Literal["queued", "running", "done", "failed", "cancelled"]
#: The largest ``temperature`` a job may ask for.
MAX_TEMPERATURE = 3.0


class _Strict(BaseModel):
    # Unknown fields are refused, so a typo ("sample": 3) is an error rather than silently ignored; and types are
    # strict, so "3" is not a number, 1 not a boolean, 2.5 not a count: a client's mistake is a 422, not a guess.
    model_config = ConfigDict(extra="forbid", strict=True)


class SkeletonInfo(BaseModel):
    name: str
    joint_names: list[str]
    parents: list[int] = Field(description="parent index per joint, -1 for the root")
    parts: dict[str, list[int]] = Field(description="body part -> joint indices (left_arm, torso, ...)")


class LimitsInfo(BaseModel):
    max_upload_bytes: int
    max_frames: int
    max_samples: int
    max_joints: int = Field(description="most joints of an uploaded skeleton (a BVH's End Sites count)")
    max_depth: int = Field(description="deepest nesting of an uploaded skeleton (a lone root is level 1)")
    max_channels: int = Field(description="most values per frame of an uploaded BVH")


class SynthesizerInfo(BaseModel):
    available: bool
    actions: list[str] = []
    styles: list[str] = []
    skeleton: str | None = Field(None, description="name of the skeleton the model was trained on")
    fps: float | None = None
    window: int | None = Field(None, description="frames the model synthesises at once")
    message: str | None = Field(None, description="why no synthesizer is loaded, when it is not")


class ModelInfo(BaseModel):
    name: str = Field(description="pass it as a job's `model`")
    default: bool = Field(False, description="the model used when a request names none and no clip decides")
    loaded: bool = Field(description="models are loaded on first use; false until then")
    available: bool = Field(True, description="false when the model could not be loaded (see `error`)")
    source: Literal["shipped", "checkpoint", "given"] = Field(
        description="shipped with motionsynth, the server's --checkpoint, or given to create_app")
    skeleton: str | None = Field(None, description="name of the skeleton the model was trained on; a clip must "
                                                   "be on it (same joints and hierarchy)")
    joints: int | None = None
    fps: float | None = Field(None, description="the model's own frame rate (samples come back at the clip's)")
    window: int | None = Field(None, description="frames the model synthesises at once")
    actions: list[str] = Field([], description="action labels a job may ask this model for")
    styles: list[str] = Field([], description="style labels a job may ask this model for")
    licence: str | None = Field(None, description="the terms the weights inherit from their training data")
    commercial_use: bool | None = None
    error: str | None = Field(None, description="why the model cannot be used, when it cannot")


class ServerInfo(BaseModel):
    version: str
    synthesizer: SynthesizerInfo = Field(description="the default model (see `models` for all of them)")
    models: list[ModelInfo] = Field([], description="every model this server offers, the default first")
    limits: LimitsInfo
    demos: int = Field(description="number of demo clips found under the data root")


class MotionInfo(BaseModel):
    id: str
    name: str = Field(description="file name or a description such as 'sample 2 of walking_1'")
    origin: Literal["upload", "demo", "sample"]
    frames: int
    fps: float
    joints: int
    skeleton: str
    labels: dict[str, str] = {}
    format: str | None = None
    job_id: str | None = Field(None, description="the job that synthesised it, for samples")
    models: list[str] = Field([], description="the server's models that take this motion's skeleton, the one "
                                              "a job without `model` uses first")
    model_message: str | None = Field(None, description="when no model takes the motion: which skeletons the "
                                                        "models want")


class MotionFrames(MotionInfo):
    skeleton_info: SkeletonInfo
    positions: list[list[list[float]]] = Field(description="(T, J, 3) joint positions, metres, Y up")
    mask: list[str] | None = Field(None, description="for samples: the mask they were made from, one string "
                                                     "per frame, '1' = given, '0' = synthesised")


class DemoClip(BaseModel):
    id: str = Field(description="pass it to POST /api/demos/open")
    name: str
    dataset: str
    labels: dict[str, str] = {}


class OpenDemoRequest(_Strict):
    demo_id: str = Field(max_length=300)


class MaskRequest(_Strict):
    motion_id: str = Field(max_length=64)
    spec: str = Field(max_length=2000, description="mask text, e.g. 'predict:25', 'inbetween:10:30', "
                                                   "'keyframes:16', 'joints:left_arm@30-90', 'random:0.5'")
    seed: int | None = Field(None, ge=0, lt=2**32, description="for random masks")


class MaskResponse(BaseModel):
    spec: str
    frames: int
    joints: int
    mask: list[str]
    given_fraction: float


class JobRequest(_Strict):
    motion_id: str | None = Field(None, max_length=64,
                                  description="the motion to complete; leave out to generate from the action")
    mask: str | list[list[bool]] | None = Field(
        None, description="mask text (see POST /api/masks) or an explicit (T, J) array, true = given, over the "
                          "motion's own frames (the samples come back at its frame rate and frame count); "
                          "required with motion_id")
    model: str | None = Field(None, max_length=200,
                              description="which of the server's models (GET /api/info lists them) draws the "
                                          "samples; default: the first that takes the motion's skeleton, or the "
                                          "default model for generation. A motion on another skeleton than the "
                                          "model's is refused (422) before the job is queued")
    action: str | None = Field(None, max_length=100, description="one of the model's actions")
    style: str | None = Field(None, max_length=100, description="one of the model's styles")
    samples: int = Field(1, ge=1, description="how many alternatives to draw (at most the server's max_samples)")
    seed: int | None = Field(None, ge=0, lt=2**32)
    temperature: float | None = Field(None, ge=0.0, le=MAX_TEMPERATURE,
                                      description="scale of the model's sampling noise: 0 = its mean, 1 = as "
                                                  "trained (default), more = wilder")
    frames: int | None = Field(None, ge=1, description="length of a generated motion (generation only)")


class JobStatus(BaseModel):
    id: str
    state: JobState
    task: Literal["complete", "generate"]
    progress: float = Field(description="0..1")
    done: int = Field(description="samples finished")
    total: int = Field(description="samples asked for")
    message: str = ""
    error: str | None = None
    motion_id: str | None = None
    model: str | None = Field(None, description="the model that draws the samples")
    seed: int | None = None
    temperature: float | None = None
    action: str | None = None
    style: str | None = None
    samples: list[MotionInfo] = []
    mask: list[str] | None = Field(None, description="the mask used, '1' = given (complete jobs)")


class BVHFit(BaseModel):
    """How closely a motion's BVH download reproduces its joint positions (`motionsynth.formats.bvh.BVHWriteReport`):
    a BVH skeleton is rigid where a motion need not be, so the file may land a little off its positions."""

    motion_id: str
    residual_max_mm: float = Field(description="largest distance, mm, over every frame and joint, between the "
                                               "positions a BVH reader computes from the file and the motion's")
    residual_mean_mm: float = Field(description="mean of those distances, mm")
    worst_joint: str = Field(description="where the largest distance is")
    worst_frame: int
    ok: bool = Field(description="within 1 mm everywhere")
    summary: str = Field(description="one line, as the server logs it")
    warning: str | None = Field(None, description="why the file is off by more than 1 mm, when it is")


class ErrorResponse(BaseModel):
    detail: str
