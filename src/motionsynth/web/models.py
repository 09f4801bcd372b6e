"""The models one editor server offers: every shipped checkpoint (and any ``--checkpoint``), each loaded on first use.

A `ModelEntry` knows what its model wants before loading it (skeleton, frame rate, labels), from the checkpoint's
JSON record, so that the server can tell which models fit a clip without loading any weights; the weights are loaded
the first time a job asks for the model (`ModelEntry.get`). Whether a motion fits is then decided by the model's own
``check_motion`` (`motionsynth.synthesize.Synthesizer.check_motion`, which raises `SynthesisError` naming both
skeletons); before loading, by the record's skeleton (same joint names and parents).

    registry = shipped_models()                     # cmu, bandai (names from motionsynth.synthesize.SHIPPED)
    registry = shipped_models(checkpoint="runs/x")  # runs/x first (the default), then the shipped ones
    registry = ModelRegistry.single(synthesizer)    # one loaded synthesizer (tests, scripts)
"""

from __future__ import annotations

import logging
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable

from motionsynth.errors import USER_ERRORS
from motionsynth.motion import Motion
from motionsynth.web import schemas

log = logging.getLogger("motionsynth.web")


def _takes_joint_map(fn: Callable) -> bool:
    """Whether a synthesizer's method takes ``joint_map`` (`motionsynth.synthesize.Synthesizer`'s do)."""
    import inspect

    try:
        return "joint_map" in inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return False


class ModelUnavailable(Exception):
    """A model could not be loaded; the message says why (the page shows it)."""


@dataclass
class ModelMeta:
    """What a model wants and knows, read from its record (before loading) or from the loaded synthesizer."""

    skeleton: Any = None  # motionsynth.skeleton.Skeleton, or None when unknown
    fps: float | None = None
    window: int | None = None
    actions: list[str] = field(default_factory=list)
    styles: list[str] = field(default_factory=list)
    licence: dict = field(default_factory=dict)

    @classmethod
    def of(cls, synthesizer: Any) -> "ModelMeta":
        window = getattr(synthesizer, "window", None)
        licence = getattr(synthesizer, "licence", None)
        return cls(getattr(synthesizer, "skeleton", None), getattr(synthesizer, "fps", None),
                   int(window) if window else None, list(getattr(synthesizer, "actions", ()) or ()),
                   list(getattr(synthesizer, "styles", ()) or ()), dict(licence) if isinstance(licence, dict) else {})

    @classmethod
    def from_checkpoint(cls, path: str | Path) -> "ModelMeta":
        """The record of a checkpoint folder (or run folder, or model file): no weights are read."""
        from motionsynth import checkpoint as ckpt
        from motionsynth.skeleton import Skeleton

        record = ckpt.load_record(ckpt.resolve(path))
        labels = record.get("labels") or {}
        window = record.get("window") or (record.get("config") or {}).get("model", {}).get("window")
        return cls(Skeleton.from_dict(record["skeleton"]), float(record["fps"]), int(window) if window else None,
                   list(labels.get("action", [])), list(labels.get("style", [])), dict(record.get("licence") or {}))

    def describe_skeleton(self) -> str:
        s = self.skeleton
        if s is None:
            return "an unknown skeleton"
        return f"{s.name!r} ({s.num_joints} joints)"


class ModelEntry:
    """One model of the server: a loaded synthesizer, or a loader called (once) on first use."""

    def __init__(self, name: str, *, synthesizer: Any = None, loader: Callable[[], Any] | None = None,
                 meta: ModelMeta | None = None, source: str = "given", meta_error: str | None = None):
        if (synthesizer is None) == (loader is None):
            raise ValueError("a ModelEntry needs exactly one of synthesizer= or loader=")
        self.name = name
        self.source = source  # "shipped", "checkpoint" or "given"
        self._synthesizer = synthesizer
        self._loader = loader
        self._meta = ModelMeta.of(synthesizer) if synthesizer is not None else meta
        self._error: str | None = meta_error
        self._lock = threading.Lock()

    @property
    def loaded(self) -> bool:
        return self._synthesizer is not None

    @property
    def error(self) -> str | None:
        """Why the model cannot be used (its record or weights failed to load), else None."""
        return self._error if self._synthesizer is None else None

    def get(self) -> Any:
        """The synthesizer, loading it on first use; `ModelUnavailable` when it cannot be loaded."""
        if self._synthesizer is not None:
            return self._synthesizer
        with self._lock:
            if self._synthesizer is None:
                try:
                    synthesizer = self._loader()  # type: ignore[misc]
                except USER_ERRORS as e:
                    self._error = f"model {self.name!r} could not be loaded: {e}"
                    raise ModelUnavailable(self._error) from None
                except Exception as e:  # a broken install: still a message, and the other models keep working
                    log.warning("loading model %s failed", self.name, exc_info=True)
                    self._error = f"model {self.name!r} could not be loaded: {type(e).__name__}: {e}"
                    raise ModelUnavailable(self._error) from None
                if synthesizer is None:
                    self._error = f"model {self.name!r} could not be loaded: its loader returned nothing"
                    raise ModelUnavailable(self._error)
                self._synthesizer = synthesizer
                self._meta = ModelMeta.of(synthesizer)
                self._error = None
                log.info("loaded model %s", self.name)
        return self._synthesizer

    @property
    def meta(self) -> ModelMeta:
        if self._synthesizer is not None:
            return self._meta or ModelMeta()
        if self._meta is None and self._error is None:
            try:  # nothing to read it from but the model itself
                self.get()
            except ModelUnavailable:
                pass
        return self._meta or ModelMeta()

    def misfit(self, motion: Motion, mapped: bool = True) -> str | None:
        """None when the model takes ``motion`` (its skeleton, or with ``mapped`` another humanoid rig through the
        automatic joint map of `motionsynth.rig`), else the reason."""
        if self.error is not None:
            return self.error
        synthesizer = self._synthesizer
        if synthesizer is not None and callable(getattr(synthesizer, "check_motion", None)):
            try:
                synthesizer.check_motion(motion)
            except USER_ERRORS as e:
                if not mapped or not _takes_joint_map(synthesizer.check_motion):
                    return str(e)
                if motion.skeleton.same_structure(synthesizer.skeleton):
                    return str(e)  # its own skeleton, refused for another reason (no frames, ...)
                try:  # another humanoid rig: fits through the automatic joint map (motionsynth.rig)
                    synthesizer.check_motion(motion, joint_map="auto")
                except USER_ERRORS as e2:  # the page maps automatically: no command-line advice here
                    return (f"model {self.name!r} wants skeleton {self.meta.describe_skeleton()}, not "
                            f"{motion.skeleton.name!r} ({motion.skeleton.num_joints} joints), and the automatic "
                            f"joint map does not take this rig: {e2}")
            return None
        if synthesizer is not None:  # a synthesizer that cannot check motions is trusted to take any
            return None
        skeleton = self.meta.skeleton  # (may load the model, when there is no record to read it from)
        if self.error is not None:
            return self.error
        if self._synthesizer is not None:
            return self.misfit(motion, mapped)
        if skeleton is None or motion.skeleton.same_structure(skeleton):
            return None
        if mapped:
            from motionsynth.rig import auto_joint_map

            try:  # another humanoid rig: fits through the automatic joint map (motionsynth.rig)
                auto_joint_map(motion.skeleton, skeleton)
                return None
            except USER_ERRORS:
                pass
        return (f"model {self.name!r} wants skeleton {self.meta.describe_skeleton()}, not {motion.skeleton.name!r} "
                f"({motion.skeleton.num_joints} joints)")

    def coverage(self, motion: Motion) -> float:
        """The share of this model's joints that ``motion``'s rig gives through the automatic joint map (0 when
        it gives none or the map fails): a Bandai-like rig prefers the Bandai model to CMU's 38 joints."""
        from motionsynth.rig import auto_joint_map

        skeleton = self.meta.skeleton
        if skeleton is None:
            return 0.0
        try:
            jm = auto_joint_map(motion.skeleton, skeleton, strict=False)
        except USER_ERRORS:
            return 0.0
        return float(jm.available.mean())

    def info(self, default: bool = False) -> schemas.ModelInfo:
        m = self.meta
        licence = m.licence or {}
        commercial = licence.get("commercial_use")
        return schemas.ModelInfo(
            name=self.name, default=default, loaded=self.loaded, source=self.source,  # type: ignore[arg-type]
            available=self.error is None,
            skeleton=getattr(m.skeleton, "name", None),
            joints=getattr(m.skeleton, "num_joints", None), fps=m.fps, window=m.window, actions=list(m.actions),
            styles=list(m.styles), licence=licence.get("name"),
            commercial_use=commercial if isinstance(commercial, bool) else None, error=self.error)


class ModelRegistry:
    """The server's models by name; the first is the default (generation without a clip uses it)."""

    def __init__(self, entries: Iterable[ModelEntry]):
        self.entries: dict[str, ModelEntry] = {}
        for e in entries:
            if e.name in self.entries:
                raise ValueError(f"two models are named {e.name!r}")
            self.entries[e.name] = e

    @classmethod
    def single(cls, synthesizer: Any, name: str | None = None) -> "ModelRegistry":
        """One already loaded synthesizer (named ``name``, else its record's ``shipped_name``, else "model")."""
        record = getattr(synthesizer, "record", None)
        if name is None and isinstance(record, dict) and isinstance(record.get("shipped_name"), str):
            name = record["shipped_name"]
        return cls([ModelEntry(name or "model", synthesizer=synthesizer)])

    def __bool__(self) -> bool:
        return bool(self.entries)

    def __len__(self) -> int:
        return len(self.entries)

    @property
    def default(self) -> ModelEntry | None:
        return next(iter(self.entries.values()), None)

    def get(self, name: str) -> ModelEntry | None:
        return self.entries.get(name)

    def fitting(self, motion: Motion) -> list[ModelEntry]:
        """The models that take ``motion``, in the server's order (the default first): those on its skeleton, else
        those that take it through the automatic joint map (another humanoid rig, `motionsynth.rig`)."""
        exact = [e for e in self.entries.values() if e.misfit(motion, mapped=False) is None]
        if exact:
            return exact
        mapped = [e for e in self.entries.values() if e.misfit(motion) is None]
        return sorted(mapped, key=lambda e: -e.coverage(motion))  # the best-covered skeleton first (stable)

    def mapped_only(self, motion: Motion) -> bool:
        """Whether no model takes ``motion`` on its own skeleton, so that models take it through the automatic
        joint map (a clip on a model's skeleton goes to that model and is refused by the others, as before)."""
        return not any(e.misfit(motion, mapped=False) is None for e in self.entries.values())

    def refusal(self, motion: Motion) -> str:
        """Why no model of this server takes ``motion``: which skeleton each model wants."""
        wants = "; ".join(
            f"{e.name} wants {e.meta.describe_skeleton()}" + (" (unavailable: " + e.error + ")" if e.error else "")
            for e in self.entries.values())
        s = motion.skeleton
        return (f"no model on this server takes skeleton {s.name!r} ({s.num_joints} joints): {wants}. Convert the "
                f"clip to one of these skeletons, or start the server with --checkpoint for a model trained on it")

    def infos(self) -> list[schemas.ModelInfo]:
        default = self.default
        return [e.info(default=e is default) for e in self.entries.values()]


def shipped_models(checkpoint: str | None = None, load: Callable[..., Any] | None = None,
                   shipped: dict[str, Path] | None = None) -> ModelRegistry:
    """Every shipped model (`motionsynth.synthesize.SHIPPED`), each loaded on first use with
    `motionsynth.synthesize.load`; ``checkpoint`` (a path, or a shipped name) comes first and is the default.

    A ``checkpoint`` path whose record cannot be read raises its `CheckpointError` here, so that a typo fails
    when the server starts; a shipped model that is missing is listed with its error instead.
    """
    if load is None or shipped is None:
        from motionsynth import synthesize

        load = load or synthesize.load
        shipped = shipped if shipped is not None else dict(synthesize.SHIPPED)
        order = [synthesize.DEFAULT] + [n for n in shipped if n != synthesize.DEFAULT]
    else:
        order = list(shipped)
    entries: list[ModelEntry] = []
    if checkpoint is not None and str(checkpoint) not in shipped:
        path = Path(checkpoint)
        meta = ModelMeta.from_checkpoint(path)  # raises CheckpointError for a path that is no checkpoint
        name = _checkpoint_name(path, set(shipped))
        entries.append(ModelEntry(name, loader=lambda: load(checkpoint), meta=meta, source="checkpoint"))
    elif checkpoint is not None:
        order = [str(checkpoint)] + [n for n in order if n != str(checkpoint)]
    for name in order:
        if name not in shipped:
            continue
        meta, error = None, None
        try:
            meta = ModelMeta.from_checkpoint(shipped[name])
        except USER_ERRORS as e:
            error = f"model {name!r} could not be loaded: {e}"
        except Exception as e:  # noqa: BLE001 - a garbled record: listed as unavailable, the server still starts
            error = f"model {name!r} could not be loaded: {type(e).__name__}: {e}"
        entries.append(ModelEntry(name, loader=lambda n=name: load(n), meta=meta, source="shipped",
                                  meta_error=error))
    return ModelRegistry(entries)


def _checkpoint_name(path: Path, taken: set[str]) -> str:
    """A short name for a ``--checkpoint``: its folder's name (a run folder's, for ``run/step_x``)."""
    path = path.expanduser()
    folder = path.parent if path.suffix else path
    name = folder.name or "checkpoint"
    if name.startswith(("step-", "step_", "best", "latest")) and folder.parent.name:
        name = folder.parent.name
    while name in taken:
        name = f"{name}'"
    return name
