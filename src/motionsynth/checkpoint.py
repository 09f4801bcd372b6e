"""Checkpoints: weights in safetensors plus a JSON record, written atomically.

A checkpoint is a folder::

    model.safetensors     the synthesis network (encoder + decoder), all that inference needs
    checkpoint.json       config, skeleton, normalisation, label names, frame rate, step, code revision, figures
    train.safetensors     (training runs only) discriminators, classifier, optimiser moments, random states

It is written into a temporary sibling folder and renamed into place, so a crash while saving leaves the previous
checkpoint intact and never a half-written one; a run folder's ``latest`` file names the newest checkpoint.
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file

from motionsynth.errors import CheckpointError  # defined there so that the CLI's error list needs no torch

FORMAT = "motionsynth-checkpoint"
VERSION = 1
MODEL_FILE, RECORD_FILE, TRAIN_FILE = "model.safetensors", "checkpoint.json", "train.safetensors"


#: How a record's ``training_command`` joins the commands of a chain of runs, earliest first (each run
#: initialised from the one before: ``scripts/ship_checkpoint.py`` writes it, `training_stages` reads it).
CHAIN_SEPARATOR = ", then "


def training_stages(command: str) -> list[str]:
    """The commands of a record's ``training_command``, earliest first."""
    return command.split(CHAIN_SEPARATOR)


def code_revision() -> str:
    """The git commit of the code (with ``+dirty`` for uncommitted changes), or ``unknown``."""
    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=here, capture_output=True, text=True,
                             timeout=5).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=5).stdout.strip()
        return (rev + ("+dirty" if dirty else "")) if rev else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def save_checkpoint(folder: str | Path, model_tensors: dict[str, torch.Tensor], record: dict[str, Any],
                    train_tensors: dict[str, torch.Tensor] | None = None) -> Path:
    """Write a checkpoint folder atomically (temporary folder + rename). Returns the folder."""
    folder = Path(folder)
    folder.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}.", dir=folder.parent))
    try:
        save_file({k: v.detach().cpu().contiguous() for k, v in model_tensors.items()}, tmp / MODEL_FILE)
        if train_tensors is not None:
            save_file({k: v.detach().cpu().contiguous() for k, v in train_tensors.items()}, tmp / TRAIN_FILE)
        full = {"format": FORMAT, "version": VERSION, **record}
        (tmp / RECORD_FILE).write_text(json.dumps(full, indent=1))
        for f in tmp.iterdir():  # make the data durable before the rename publishes it
            with open(f, "rb") as fh:
                os.fsync(fh.fileno())
        if folder.exists():
            # A rewritten checkpoint keeps its permissions (mkdtemp makes 0700, safetensors files are 0600).
            tmp.chmod(folder.stat().st_mode & 0o7777)
            for f in tmp.iterdir():
                if (folder / f.name).is_file():
                    f.chmod((folder / f.name).stat().st_mode & 0o7777)
            old = folder.with_name(f".{folder.name}.old")
            shutil.rmtree(old, ignore_errors=True)
            folder.rename(old)
            tmp.rename(folder)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(folder)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return folder


def write_latest(run_dir: str | Path, name: str) -> None:
    """Atomically point ``run_dir/latest`` at checkpoint folder ``name``."""
    run_dir = Path(run_dir)
    tmp = run_dir / ".latest.tmp"
    tmp.write_text(name + "\n")
    os.replace(tmp, run_dir / "latest")


def resolve(path: str | Path) -> Path:
    """A checkpoint folder from a checkpoint folder, its model file, or a run folder (via ``latest``)."""
    path = Path(path).expanduser()
    if path.is_file() and path.name in (MODEL_FILE, RECORD_FILE):
        path = path.parent
    if (path / "latest").is_file():
        path = path / (path / "latest").read_text().strip()
    if not path.is_dir():
        raise CheckpointError(f"checkpoint {path} does not exist")
    if not (path / RECORD_FILE).is_file() or not (path / MODEL_FILE).is_file():
        raise CheckpointError(f"{path} is not a motionsynth checkpoint: it needs {MODEL_FILE} and {RECORD_FILE}")
    return path


def load_record(folder: str | Path) -> dict[str, Any]:
    """The JSON record of a checkpoint, checked to be a record of this format and version (what a record must
    hold besides depends on the kind of checkpoint: see `validate_synthesis_record`)."""
    folder = resolve(folder)
    try:
        record = json.loads((folder / RECORD_FILE).read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise CheckpointError(f"{folder / RECORD_FILE} is corrupt or truncated ({e})") from None
    except RecursionError:
        raise CheckpointError(f"{folder / RECORD_FILE} is corrupt: its JSON is nested too deep") from None
    except OSError as e:
        raise CheckpointError(f"{folder / RECORD_FILE} cannot be read ({e.strerror or e})") from None
    if not isinstance(record, dict):
        raise CheckpointError(f"{folder / RECORD_FILE} is not a {FORMAT} record: it holds "
                              f"{_json_kind(record)} instead of an object")
    if record.get("format") != FORMAT:
        raise CheckpointError(f"{folder / RECORD_FILE} is not a {FORMAT} record")
    if record.get("version") != VERSION:
        raise CheckpointError(f"{folder}: checkpoint version {record.get('version')!r} is unknown to this "
                              f"motionsynth (it reads version {VERSION}); upgrade motionsynth or retrain")
    return record


def load_tensors(folder: str | Path, which: str = MODEL_FILE) -> dict[str, torch.Tensor]:
    path = resolve(folder) / which
    if not path.is_file():
        raise CheckpointError(f"{path} is missing (a training checkpoint has it; shipped models do not)")
    try:
        tensors = load_file(path)
    except (SafetensorError, OSError, ValueError, RuntimeError, TypeError, MemoryError) as e:
        raise CheckpointError(f"{path} is corrupt or truncated ({e}); use an earlier checkpoint") from None
    for name, t in tensors.items():  # a diverged run, or flipped bits in a float's exponent
        if (t.is_floating_point() or t.is_complex()) and not bool(torch.isfinite(t).all()):
            raise CheckpointError(f"{path}: tensor {name!r} holds NaN or infinite values; the checkpoint is "
                                  "corrupt (or its run diverged): use an earlier checkpoint")
    return tensors


def load_state(module: torch.nn.Module, tensors: dict[str, torch.Tensor], prefix: str, where: str) -> None:
    """Load ``prefix.*`` tensors into a module, naming the checkpoint when shapes do not fit."""
    state = {k[len(prefix) + 1:]: v for k, v in tensors.items() if k.startswith(prefix + ".")}
    try:
        module.load_state_dict(state)
    except RuntimeError as e:
        first = str(e).splitlines()[0]
        raise CheckpointError(f"{where}: weights of {prefix!r} do not fit the network built from its record "
                              f"({first})") from None


def prune(run_dir: str | Path, keep: int) -> None:
    """Delete all but the newest ``keep`` step checkpoints of a run."""
    ckpts = sorted(Path(run_dir).glob("step-*"))
    for old in ckpts[:-keep]:
        shutil.rmtree(old, ignore_errors=True)


# ---------------------------------------------------------------------------------------------- record schema
#: The shortest window a synthesizer can chain: a longer request is cut into windows that overlap by the 16
#: frames of context (`Synthesizer.context`) plus a margin, so each must reach past them; 8 or 16 never advance.
MIN_WINDOW = 24
#: The largest convolution width and joint count a record may ask for (4x the paper's 256 channels: a network of
#: some 10^8 weights); beyond, a corrupt number would ask torch for terabytes.
MAX_WIDTH, MAX_JOINTS = 1024, 10_000


def _json_kind(x: object) -> str:
    if x is None:
        return "null"
    return {list: "a list", str: "a string", bool: "a boolean", int: "a number", float: "a number",
            dict: "an object"}.get(type(x), type(x).__name__)


def _field_type(default: object) -> Any:
    """The strict pydantic type of a config field, from its dataclass default: no "3" for 3, no 1 for true."""
    from typing import Annotated

    from pydantic import Field, StrictBool, StrictInt, StrictStr

    finite = Annotated[float, Field(strict=True, allow_inf_nan=False)]
    if isinstance(default, bool):
        return StrictBool
    if isinstance(default, int):
        return StrictInt
    if isinstance(default, float):
        return finite
    if isinstance(default, str):
        return StrictStr
    if isinstance(default, tuple):
        item = _field_type(default[0])
        n = len(default)
        return Annotated[list[item], Field(min_length=n, max_length=n)]  # type: ignore[valid-type]
    return Any


@functools.lru_cache(maxsize=1)
def _record_schema() -> Any:
    """The pydantic model of a synthesis checkpoint's record (built once, on first use: pydantic is imported only
    by the code that loads a synthesizer)."""
    from dataclasses import fields as dc_fields
    from typing import Annotated, Literal, Optional

    from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr, create_model, model_validator

    from motionsynth.config import BACKBONES, ModelConfig, TrainConfig
    from motionsynth.motion import MAX_FPS, MIN_FPS

    # The bounds a network can be built with (and fit in memory: the paper's widths are 128/256, latent 256; a
    # corrupt 2**63 must not reach torch); every other field only needs its type.
    bounds = {"window": dict(ge=MIN_WINDOW, le=65536, multiple_of=8), "num_joints": dict(ge=1, le=MAX_JOINTS),
              "latent_channels": dict(ge=1, le=4096), "num_actions": dict(ge=0, le=10_000),
              "num_styles": dict(ge=0, le=10_000), "time_channels": dict(ge=1, le=1024),
              "attention_heads": dict(ge=1, le=MAX_WIDTH), "disc_width": dict(ge=1, le=4096),
              "layers": dict(ge=1, le=64)}
    lenient = ConfigDict(extra="ignore")  # fields of other motionsynth versions are ignored, as Config.from_dict does

    def section(name: str, cls: type) -> type[BaseModel]:
        defaults = cls()
        spec = {}
        for f in dc_fields(cls):
            default = getattr(defaults, f.name)
            kind = _field_type(False if default is None and "bool" in str(f.type) else default)
            if "None" in str(f.type):  # an optional switch (train.bf16): None leaves it to the machine
                kind = Optional[kind]
            if f.name in bounds:
                kind = Annotated[kind, Field(**bounds[f.name])]
            if f.name == "backbone":
                kind = Literal[BACKBONES]  # type: ignore[valid-type]
            if f.name == "widths":
                width = Annotated[StrictInt, Field(ge=1, le=MAX_WIDTH)]
                kind = Annotated[list[width], Field(min_length=2, max_length=2)]
            spec[f.name] = (kind, list(default) if isinstance(default, tuple) else default)
        return create_model(name, __config__=lenient, **spec)

    Model, Train = section("ModelSection", ModelConfig), section("TrainSection", TrainConfig)
    finite = Annotated[float, Field(strict=True, allow_inf_nan=False)]
    Vec3 = Annotated[list[finite], Field(min_length=3, max_length=3)]
    Scale3 = Annotated[list[Annotated[finite, Field(gt=0)]], Field(min_length=3, max_length=3)]
    Index = Annotated[StrictInt, Field(ge=0)]

    class ConfigSection(BaseModel):
        model_config = lenient
        model: Model = Field(default_factory=Model)  # type: ignore[valid-type]
        train: Train = Field(default_factory=Train)  # type: ignore[valid-type]
        data: StrictStr = "cmu"
        fps: Annotated[finite, Field(ge=MIN_FPS, le=MAX_FPS)] = 60.0
        preset: StrictStr = "paper"

        @model_validator(mode="after")
        def _heads_split_the_width(self) -> "ConfigSection":
            m = self.model
            if (m.use_attention or m.backbone == "transformer") and m.widths[1] % m.attention_heads:
                raise ValueError(f"model.widths[1] = {m.widths[1]} does not split into "
                                 f"{m.attention_heads} attention heads")
            return self

    class Normalizer(BaseModel):
        model_config = ConfigDict(extra="forbid")
        mean: list[Vec3]  # type: ignore[valid-type]
        scale: list[Scale3]  # type: ignore[valid-type]

    class RepresentationSection(BaseModel):
        model_config = lenient
        normalizer: Normalizer
        trajectory_joint: Index  # type: ignore[valid-type]
        facing: list[Annotated[list[Index], Field(min_length=2, max_length=2)]] = []  # type: ignore[valid-type]
        parents: list[StrictInt] = []

    class Record(BaseModel):
        model_config = lenient
        config: ConfigSection
        skeleton: dict[str, Any]
        representation: RepresentationSection
        labels: dict[StrictStr, list[StrictStr]] = {}
        fps: Annotated[finite, Field(ge=MIN_FPS, le=MAX_FPS)]
        window: Optional[StrictInt] = None
        step: Optional[Annotated[StrictInt, Field(ge=0)]] = None
        data: Optional[StrictStr] = None
        code_revision: Optional[StrictStr] = None
        shipped_name: Optional[StrictStr] = None
        training_command: Optional[StrictStr] = None
        dataset: Optional[dict[str, Any]] = None
        licence: Optional[dict[str, Any]] = None
        validation: Optional[dict[str, dict[str, Any]]] = None

    return Record


def validate_synthesis_record(record: Any, where: str | Path) -> None:
    """Check the record of a synthesis checkpoint before anything is built from it: every field the synthesizer
    reads has its type (strictly: no ``"64"`` for 64), finite numbers, sizes that build a network, a skeleton that
    is one tree, a normaliser of one finite positive scale per joint coordinate, label lists that match the
    network's label counts, a sane frame rate and a window that agrees with the network's.

    Raises:
        CheckpointError: naming the record file and the field at fault.
    """
    from pydantic import ValidationError

    from motionsynth.config import Config
    from motionsynth.errors import MotionsynthError
    from motionsynth.skeleton import Skeleton

    where = Path(where)
    path = where / RECORD_FILE if where.suffix != ".json" else where
    if not isinstance(record, dict):
        raise CheckpointError(f"{path}: a checkpoint record is an object, not {_json_kind(record)}")
    try:
        checked = _record_schema().model_validate(record)
    except ValidationError as e:
        raise CheckpointError(f"{path}: {_schema_message(e)}") from None
    try:
        skeleton = Skeleton.from_dict(record["skeleton"])
    except MotionsynthError as e:
        raise CheckpointError(f"{path}: field skeleton: {e}") from None
    try:
        Config.from_dict(record["config"])
    except (TypeError, ValueError) as e:
        raise CheckpointError(f"{path}: field config: {e}") from None

    def fail(field: str, message: str) -> CheckpointError:
        return CheckpointError(f"{path}: field {field}: {message}")

    model, rep, J = checked.config.model, checked.representation, skeleton.num_joints
    if model.num_joints != J:
        raise fail("config.model.num_joints", f"{model.num_joints}, but the skeleton has {J} joints")
    if checked.window is not None and checked.window != model.window:
        raise fail("window", f"{checked.window}, but the network's window (config.model.window) is {model.window}")
    for key, count in (("action", model.num_actions), ("style", model.num_styles)):
        names = checked.labels.get(key, [])
        if len(names) != count:
            raise fail(f"labels.{key}", f"{len(names)} names for the network's {count} (config.model.num_{key}s)")
        if len(set(names)) != len(names):
            raise fail(f"labels.{key}", "a name occurs twice")
    for key in ("mean", "scale"):
        rows = len(getattr(rep.normalizer, key))
        if rows != J:
            raise fail(f"representation.normalizer.{key}", f"{rows} rows for the skeleton's {J} joints")
    if not rep.trajectory_joint < J:
        raise fail("representation.trajectory_joint", f"{rep.trajectory_joint} is not a joint of the {J}")
    bad = [pair for pair in rep.facing if max(pair) >= J]
    if bad:
        raise fail("representation.facing", f"joint pair {bad[0]} outside the skeleton's {J} joints")
    if rep.parents and tuple(rep.parents) != skeleton.parents:
        raise fail("representation.parents", "differs from the skeleton's parents")


def _schema_message(e: Any) -> str:
    """The first few errors of a pydantic ValidationError as ``field a.b: message`` (the input value shown)."""
    parts = []
    for err in e.errors()[:3]:
        loc = ".".join(str(x) for x in err.get("loc", ()) if not (isinstance(x, str) and "[" in x)) or "record"
        value = err.get("input")
        shown = repr(value) if not isinstance(value, (dict, list)) else _json_kind(value)
        shown = shown if len(shown) <= 60 else shown[:57] + "..."
        msg = err.get("msg", "invalid")
        parts.append(f"field {loc}: {msg}" + ("" if err.get("type") == "missing" else f" (got {shown})"))
    more = len(e.errors()) - len(parts)
    return "; ".join(parts) + (f"; and {more} more" if more > 0 else "")
