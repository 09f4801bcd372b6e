"""What every protocol shares: results and tables, window selection, cached clips, checkpoint expectations."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from motionsynth.datasets import DATASETS, load_clips
from motionsynth.errors import EvaluationError
from motionsynth.motion import Motion
from motionsynth.paths import dataset_dir

#: The rate of the Bandai-Namco protocols and the recogniser: the dataset's own, as training uses it.
BANDAI_FPS = DATASETS["bandai"].fps


# ============================================================================================ results
def _cell(v: Any, digits: int) -> str:
    return "nan" if not math.isfinite(v) else f"{v:.{digits}f}"


def _numeric(rows: list[list[Any]], i: int) -> bool:
    return all(isinstance(r[i], (int, float, np.number)) for r in rows)


@dataclass
class Table:
    """A titled text table: ``rows`` are lists whose first entries are labels, the rest numbers (or text)."""

    title: str
    columns: list[str]
    rows: list[list[Any]]
    note: str = ""
    digits: int = 1

    def text(self) -> str:
        cell = lambda v: _cell(v, self.digits) if isinstance(v, (float, np.floating)) else str(v)
        cells = [[cell(v) for v in r] for r in self.rows]
        widths = [max(len(c), *(len(r[i]) for r in cells)) if cells else len(c) for i, c in enumerate(self.columns)]
        numeric = [_numeric(self.rows, i) for i in range(len(self.columns))]
        fmt = lambda vals: "  ".join(v.rjust(w) if num else v.ljust(w) for v, w, num in zip(vals, widths, numeric))
        lines = [self.title, fmt(self.columns), "  ".join("-" * w for w in widths)]
        lines += [fmt(r) for r in cells]
        if self.note:
            lines.append(self.note)
        return "\n".join(lines)

    def markdown(self) -> str:
        """The table in GitHub markdown (title in bold above it, note in italics below)."""
        cell = lambda v: _cell(v, self.digits) if isinstance(v, (float, np.floating)) else str(v).replace("|", "/")
        lines = [f"**{self.title}**", "", "| " + " | ".join(self.columns) + " |",
                 "|" + "|".join("---:" if _numeric(self.rows, i) else "---" for i in range(len(self.columns))) + "|"]
        lines += ["| " + " | ".join(cell(v) for v in r) + " |" for r in self.rows]
        if self.note:
            lines += ["", f"*{self.note}*"]
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        return {"title": self.title, "columns": self.columns, "rows": jsonable(self.rows), "note": self.note}


@dataclass
class EvalResult:
    """What a protocol measured: tables, the windows used, notes, and the numbers as nested dicts (``data``)."""

    protocol: str
    description: str
    checkpoint: str | None
    settings: dict[str, Any]
    windows: list[str]
    notes: list[str]
    tables: list[Table]
    data: dict[str, Any]
    seconds: float = 0.0
    curves: dict[str, Any] = field(default_factory=dict)  # series for plots (x, y per method)

    def text(self, show_windows: int = 12) -> str:
        out = [f"== {self.protocol}: {self.description}", f"checkpoint: {self.checkpoint or '(none)'}",
               "settings: " + ", ".join(f"{k}={v}" for k, v in self.settings.items())]
        out.append(f"windows ({len(self.windows)} lines):")
        shown = self.windows if show_windows < 0 else self.windows[:show_windows]
        out += ["  " + w for w in shown]
        if len(shown) < len(self.windows):
            out.append(f"  ... {len(self.windows) - len(shown)} more lines (all of them in --json output)")
        for t in self.tables:
            out += ["", t.text()]
        if self.notes:
            out += ["", "notes:"] + [f"- {n}" for n in self.notes]
        out.append(f"({self.seconds:.1f} s)")
        return "\n".join(out)

    def to_dict(self) -> dict[str, Any]:
        return jsonable({"protocol": self.protocol, "description": self.description, "checkpoint": self.checkpoint,
                         "settings": self.settings, "windows": self.windows, "notes": self.notes,
                         "tables": [t.to_dict() for t in self.tables], "data": self.data,
                         "curves": self.curves, "seconds": round(self.seconds, 2)})


def jsonable(x: Any) -> Any:
    """Nested dicts, lists and numpy values -> plain JSON values (floats to 6 decimals, non-finite to None)."""
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, (np.floating, float)):
        v = float(x)
        return round(v, 6) if math.isfinite(v) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.bool_,)):
        return bool(x)
    return x


def progress_bar(iterable: Iterable, desc: str, enabled: bool, total: int | None = None):
    from tqdm import tqdm

    return tqdm(iterable, desc=desc, total=total, disable=not enabled, leave=False, dynamic_ncols=True)


# ============================================================================================ windows and clips
def even_subsample(n: int, cap: int | None) -> np.ndarray:
    """Indices of at most ``cap`` of ``n`` items, evenly spaced and always including the first and last
    (deterministic, so a capped run is reproducible and still spans the whole set)."""
    if cap is None or cap >= n:
        return np.arange(n)
    if cap < 1:
        raise EvaluationError(f"max_windows must be at least 1, got {cap}")
    return np.unique(np.linspace(0, n - 1, cap).round().astype(np.int64))


def windows_of(clips: Sequence[Motion], length: int, stride: int) -> list[tuple[int, int]]:
    """(clip index, start) of every ``length``-frame window every ``stride`` frames of each clip."""
    return [(ci, s) for ci, c in enumerate(clips) for s in range(0, c.num_frames - length + 1, stride)]


def starts_by_clip(chosen: Sequence[tuple[int, int]]) -> list[tuple[int, list[int]]]:
    """(clip index, its starts) for each clip of ``(clip, start)`` windows, in clip order (for window listings)."""
    return [(ci, [s for c, s in chosen if c == ci]) for ci in sorted({c for c, _ in chosen})]


def label_index(names: Sequence[str], value: str | None) -> int:
    return names.index(value) if value in names else -1


def labelled_windows(clips: Sequence[Motion], window: int, stride: int, actions: Sequence[str],
                     styles: Sequence[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, T, J, 3) windows every ``stride`` frames and their action and style indices."""
    wins = windows_of(clips, window, stride)
    x = np.stack([clips[ci].positions[s:s + window] for ci, s in wins])
    a = np.array([label_index(actions, clips[ci].labels.get("action")) for ci, _ in wins])
    s = np.array([label_index(styles, clips[ci].labels.get("style")) for ci, _ in wins])
    return x, a, s


@functools.lru_cache(maxsize=8)
def _cached_clips(spec: str, split: str, data_root: str | None) -> tuple[Motion, ...]:
    return tuple(load_clips(spec, split, data_root))


def clips(spec: str, split: str, data_root: str | Path | None, fps: float | None = None) -> list[Motion]:
    """A dataset split (cached within the process: several protocols read the same clips), at ``fps``."""
    loaded = _cached_clips(spec, split, None if data_root is None else str(data_root))
    if fps is None:
        return list(loaded)
    return [c if abs(c.fps - fps) < 1e-6 else c.resample(fps) for c in loaded]


def group(clip: Motion) -> str:
    """Action folder of a clip (CMU keeps ``walking_extra`` apart as the ``subset`` label)."""
    return clip.labels.get("subset") or clip.labels.get("action") or "unlabelled"


def bandai_joint_names(data_root) -> list[str]:
    """Joint names of the Bandai-Namco skeleton, read from one file (a quick check before loading every clip)."""
    from motionsynth.formats.bvh import read_bvh

    files = DATASETS["bandai"].files("train", data_root)
    if not files:
        raise EvaluationError(f"no Bandai-Namco BVH files under {dataset_dir('bandai_namco_2', data_root) / 'data'}")
    return list(read_bvh(files[0]).skeleton.joint_names)


# ============================================================================================ checkpoints
def load_synthesizer(checkpoint: Any, default: str):
    """A `Synthesizer` from anything `motionsynth.synthesize.load` takes (a shipped name, a checkpoint, run
    folder or model file), an already loaded Synthesizer (passed through), or None (the shipped ``default``)."""
    from motionsynth import synthesize
    from motionsynth.errors import CheckpointError

    if checkpoint is not None and not isinstance(checkpoint, (str, Path)):
        return checkpoint
    name = default if checkpoint is None else str(checkpoint)
    try:
        return synthesize.load(name)
    except CheckpointError as e:
        raise EvaluationError(f"cannot load checkpoint {name}: {e}") from None


def checkpoint_name(synth) -> str:
    rec = synth.record
    return f"{rec.get('data')} model, step {rec.get('step')}, code {rec.get('code_revision')}"


def expect(synth, skeleton_names: Sequence[str], fps: float, what: str) -> None:
    """Refuse a checkpoint trained on another skeleton or frame rate than the protocol's."""
    if list(synth.skeleton.joint_names) != list(skeleton_names):
        raise EvaluationError(f"{what} needs a checkpoint trained on this dataset's skeleton "
                              f"({len(skeleton_names)} joints); this one is for {synth.skeleton.name!r} "
                              f"({synth.skeleton.num_joints} joints)")
    if abs(synth.fps - fps) > 1e-6:
        raise EvaluationError(f"{what} runs at {fps:g} fps but the checkpoint was trained at {synth.fps:g} fps")

