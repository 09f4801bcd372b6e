"""Task masks: every motion task is a motion X (T, J, 3) with a mask M (T, J), True = given, False = to synthesise.

Prediction, in-betweening, interpolation, limb repair, random recovery and generation differ only in the mask
(the table in DESIGN.md, "The one idea"). This module holds

- generators that return (T, J) bool arrays: `predict_mask`, `inbetween_mask`, `keyframe_mask`, `joints_mask`,
  `random_mask`, `empty_mask`, `full_mask`;
- a small text form for the CLI and API: `MaskSpec.parse(text)`, ``str(spec)``, ``spec.build(T, skeleton)``,
  and the shortcut `parse_mask(text, T, skeleton)`;
- `validate_mask` for user-supplied arrays, `describe_mask` for a sentence under a picture and `mask_to_spec`
  for the text form of an array where one exists;
- `MaskSampler`, which draws a random task mask per training window from a `MaskMixture`.

Mask text grammar
-----------------
A spec is one or more terms joined by ``+``; a frame/joint entry is given only if every term gives it (``+`` is
the intersection of the given entries). Blanks around terms are ignored; kinds are case-insensitive; frames are
0-based. ``N``, ``CONTEXT``, ... are whole numbers, ``RATIO`` a decimal in [0, 1]::

    spec   := term ("+" term)*
    term   := "predict:" N [":backward"]          first N frames given (backward: the last N)
            | "past:" N                           same as predict:N:backward
            | "inbetween:" CONTEXT ":" GAP [":" AFTER] ["@" START]
                                                  CONTEXT frames given from frame START (default 0), then GAP
                                                  frames missing, then AFTER frames given (default: all the
                                                  rest); frames outside are missing. LaFAN1: inbetween:10:30:1
            | "keyframes:" EVERY                  frames 0, EVERY, 2*EVERY, ... and the last frame given
            | "keyframes:" FRAME ("," FRAME)+     those frames given (one frame: keyframes:at=FRAME)
            | "keyframes:at=" FRAME ("," FRAME)*
            | "joints:" NAME ("," NAME)* ["@" RANGE]
                                                  those body parts / joint names / joint indices missing over
                                                  RANGE (default all frames), every other entry given
            | "random:" RATIO [":seed=" SEED]     a RATIO fraction of all entries missing, picked at random
            | "empty" | "generate"                nothing given (action-conditioned generation)
            | "full"                              everything given
    RANGE  := FIRST "-" LAST                      frames FIRST..LAST, both included
            | FIRST "-"                           FIRST to the last frame
            | FRAME                               that one frame

Examples: ``predict:25``, ``past:25``, ``inbetween:10:30``, ``inbetween:10:30:1``, ``keyframes:16``,
``keyframes:0,20,64,127``, ``joints:left_arm,right_leg@30-90``, ``random:0.5:seed=3``, ``generate``,
``predict:40+joints:left_arm`` (first 40 frames given, but the left arm missing there too).

``str(MaskSpec.parse(text))`` is the canonical text (``past:25`` prints as ``predict:25:backward``, ``generate``
as ``empty``, key frames sorted) and parses back to an equal spec. Frame ranges are checked against the clip when
the mask is built, so that ``predict:300`` on a 128-frame clip fails with the clip length in the message.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, fields
from typing import Iterable, Sequence, Union

import numpy as np

from motionsynth.skeleton import Skeleton, SkeletonError


class MaskError(ValueError):
    """A mask, mask spec or mask generator argument is malformed or does not fit the clip."""


#: A skeleton, or just the number of joints where no body-part names are needed.
SkeletonLike = Union[Skeleton, int]
RngLike = Union[np.random.Generator, int, None]


# ---------------------------------------------------------------------------------------------- generators
def _check_size(num_frames: int, num_joints: int) -> tuple[int, int]:
    for arg, value in (("num_frames", num_frames), ("num_joints", num_joints)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise MaskError(f"{arg}={value!r}: expected a whole number >= 1")
    return int(num_frames), int(num_joints)


def _check_count(arg: str, value: int, lo: int, hi: int, num_frames: int, what: str = "frames", why: str = "",
                 hint: str = "") -> int:
    """A whole number ``lo <= value <= hi``; the message names the argument and the clip length."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise MaskError(f"{arg}={value!r}: expected a whole number of {what}")
    value = int(value)
    if value < lo:
        raise MaskError(f"{arg}={value}: must be at least {lo}{hint}")
    if value > hi:
        raise MaskError(f"{arg}={value} does not fit the {num_frames}-frame clip (at most {hi}{why})")
    return value


def _frames_given(frames: np.ndarray, num_joints: int) -> np.ndarray:
    """(T,) bool of whole frames given -> (T, J) bool mask."""
    return np.repeat(frames[:, None], num_joints, axis=1)


def full_mask(num_frames: int, num_joints: int) -> np.ndarray:
    """(T, J) all True: everything given (reconstruction)."""
    T, J = _check_size(num_frames, num_joints)
    return np.ones((T, J), dtype=bool)


def empty_mask(num_frames: int, num_joints: int) -> np.ndarray:
    """(T, J) all False: nothing given (action-conditioned generation)."""
    T, J = _check_size(num_frames, num_joints)
    return np.zeros((T, J), dtype=bool)


def predict_mask(num_frames: int, num_joints: int, given: int, backward: bool = False) -> np.ndarray:
    """(T, J) mask with the first ``given`` frames given (``backward``: the last ``given`` frames)."""
    T, J = _check_size(num_frames, num_joints)
    given = _check_count("given", given, 1, T, T)
    t = np.arange(T)
    return _frames_given(t >= T - given if backward else t < given, J)


def inbetween_mask(num_frames: int, num_joints: int, context: int, gap: int, start: int | None = None,
                   after: int | None = None) -> np.ndarray:
    """(T, J) mask for in-betweening: ``context`` frames given, then ``gap`` missing, then ``after`` given.

    The context starts at frame ``start`` (default 0). ``after`` defaults to every frame left after the gap; the
    LaFAN1 protocol uses ``context=10, after=1`` (one target pose). Frames before ``start`` and after the
    ``after`` frames are missing.
    """
    T, J = _check_size(num_frames, num_joints)
    if T < 3:
        raise MaskError(f"num_frames={T}: in-betweening needs at least 3 frames (context, gap, a frame after)")
    keep = ", leaving a gap and a frame after it"
    start = 0 if start is None else _check_count("start", start, 0, T - 3, T, why=keep)
    context = _check_count("context", context, 1, T - start - 2, T, why=f" from frame {start}{keep}")
    gap = _check_count("gap", gap, 1, T - start - context - 1, T,
                       why=f" after {context} context frames from frame {start}, leaving a frame after the gap")
    rest = T - start - context - gap
    after = rest if after is None else _check_count("after", after, 1, rest, T,
                                                    why=f": frames {T - rest}-{T - 1} follow the gap")
    t = np.arange(T)
    gap_start, gap_end = start + context, start + context + gap
    return _frames_given(((t >= start) & (t < gap_start)) | ((t >= gap_end) & (t < gap_end + after)), J)


def keyframe_mask(num_frames: int, num_joints: int, every: int | None = None,
                  frames: Sequence[int] | None = None) -> np.ndarray:
    """(T, J) mask with key frames given: every ``every``-th frame from 0 plus the last, or exactly ``frames``."""
    T, J = _check_size(num_frames, num_joints)
    if (every is None) == (frames is None):
        raise MaskError("keyframe_mask needs exactly one of every=K or frames=[...]")
    given = np.zeros(T, dtype=bool)
    if every is not None:
        every = _check_count("every", every, 1, max(T - 1, 1), T, what="frames apart",
                             why=": the first and last frames are always key frames",
                             hint="; for a single key frame use frames=[F] (text: keyframes:at=F)")
        given[::every] = True
        given[-1] = True
    else:
        index = _frame_indices("frames", frames, T)
        if index.size == 0:
            raise MaskError("frames=[]: expected at least one key frame")
        given[index] = True
    return _frames_given(given, J)


def _frame_indices(arg: str, frames: Iterable[int], num_frames: int) -> np.ndarray:
    index = np.asarray(list(frames))
    if index.size and not np.issubdtype(index.dtype, np.integer):
        raise MaskError(f"{arg}={list(frames)!r}: expected whole frame numbers")
    bad = index[(index < 0) | (index >= num_frames)]
    if bad.size:
        raise MaskError(f"{arg}: {bad.tolist()} outside the {num_frames}-frame clip (0-{num_frames - 1})")
    return index.astype(np.int64)


def joints_mask(num_frames: int, num_joints: int, joints: Sequence[int],
                frames: slice | Sequence[int] | None = None) -> np.ndarray:
    """(T, J) mask with ``joints`` (indices) missing over ``frames`` (a slice or frame list; None = all frames).

    Every other entry is given: spatial completion, e.g. a limb whose markers dropped out.
    """
    T, J = _check_size(num_frames, num_joints)
    idx = np.asarray(list(joints))
    if idx.size == 0:
        raise MaskError("joints=[]: expected at least one joint index")
    if not np.issubdtype(idx.dtype, np.integer):
        raise MaskError(f"joints={list(joints)!r}: expected joint indices (resolve names with skeleton.part)")
    bad = idx[(idx < 0) | (idx >= J)]
    if bad.size:
        raise MaskError(f"joints: indices {bad.tolist()} are outside 0-{J - 1} of the {J}-joint skeleton")
    if frames is None:
        rows = np.arange(T)
    elif isinstance(frames, slice):
        rows = _slice_rows(frames, T)
    else:
        rows = _frame_indices("frames", frames, T)
    if rows.size == 0:
        raise MaskError(f"frames={frames!r} selects no frames of the {T}-frame clip")
    mask = np.ones((T, J), dtype=bool)
    mask[np.ix_(rows, idx)] = False
    return mask


def _slice_rows(frames: slice, num_frames: int) -> np.ndarray:
    """Frame indices of a slice, refusing bounds past the clip instead of clipping them silently."""
    T = num_frames
    for arg, value, lo, hi in (("start", frames.start, -T, T - 1), ("stop", frames.stop, -T, T)):
        if value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise MaskError(f"frames={frames!r}: {arg} must be a whole frame number")
        if not lo <= value <= hi:
            raise MaskError(f"frames={frames!r}: {arg}={value} is outside the clip of {T} frames (0-{T - 1})")
    if frames.step is not None and (not isinstance(frames.step, (int, np.integer)) or frames.step < 1):
        raise MaskError(f"frames={frames!r}: step must be a whole number >= 1")
    return np.arange(T)[frames]


def random_mask(num_frames: int, num_joints: int, missing_ratio: float, rng: RngLike = None) -> np.ndarray:
    """(T, J) mask with ``round(missing_ratio * T * J)`` entries missing, chosen uniformly at random.

    ``rng`` is a numpy Generator or a seed; None draws fresh entropy (not reproducible).
    """
    T, J = _check_size(num_frames, num_joints)
    ratio = _check_ratio("missing_ratio", missing_ratio)
    rng = np.random.default_rng(rng)
    mask = np.ones(T * J, dtype=bool)
    mask[rng.choice(T * J, size=round(ratio * T * J), replace=False)] = False
    return mask.reshape(T, J)


def _check_ratio(arg: str, value: float) -> float:
    try:
        ratio = float(value)
    except (TypeError, ValueError):
        raise MaskError(f"{arg}={value!r}: expected a number in [0, 1]") from None
    if not 0.0 <= ratio <= 1.0:  # also refuses NaN
        raise MaskError(f"{arg}={value!r}: expected a number in [0, 1] (the fraction of entries missing)")
    return ratio


# ---------------------------------------------------------------------------------------------- validation
def validate_mask(mask: object, num_frames: int, num_joints: int, name: str = "mask") -> np.ndarray:
    """A user mask as a fresh (T, J) bool array (True = given).

    Accepts bool, 0/1 integer or 0.0/1.0 float arrays (or anything ``np.asarray`` takes, e.g. a CPU tensor) of
    shape (T, J), or (T,) for whole frames. Refuses other shapes, NaN and values other than 0 and 1.
    """
    T, J = _check_size(num_frames, num_joints)
    expected = f"expected shape ({T}, {J}) (frames x joints, True/1 = given) or ({T},) for whole frames"
    try:
        arr = np.asarray(mask)
    except Exception as e:  # ragged lists and the like
        raise MaskError(f"{name} is not an array ({e}); {expected}") from None
    if arr.shape not in ((T, J), (T,)):
        raise MaskError(f"{name} has shape {arr.shape}; {expected}")
    if arr.dtype != bool:
        if not (np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)):
            raise MaskError(f"{name} has dtype {arr.dtype}; expected bool or 0/1 numbers, {expected}")
        if np.issubdtype(arr.dtype, np.floating) and np.isnan(arr).any():
            raise MaskError(f"{name} holds NaN at {np.argwhere(np.isnan(arr))[0].tolist()}; expected only 0 and 1")
        bad = (arr != 0) & (arr != 1)
        if bad.any():
            where = np.argwhere(bad)[0]
            raise MaskError(f"{name} holds {arr[tuple(where)]!r} at {where.tolist()}; expected only 0 and 1 "
                            f"(1 = given, 0 = to synthesise)")
        arr = arr != 0
    if arr.ndim == 1:
        return _frames_given(arr, J)
    return arr.copy()


# ---------------------------------------------------------------------------------------------- text form
_EXAMPLES = {
    "predict": "predict needs N given frames, e.g. predict:25 or predict:25:backward",
    "past": "past needs N given frames, e.g. past:25",
    "inbetween": "inbetween needs CONTEXT:GAP[:AFTER][@START], e.g. inbetween:10:30 or inbetween:10:30:1",
    "keyframes": "keyframes needs EVERY or FRAME,FRAME,..., e.g. keyframes:16 or keyframes:0,20,64,127",
    "joints": "joints needs PART[,PART...][@FIRST-LAST], e.g. joints:left_arm,right_leg@30-90",
    "random": "random needs the RATIO of entries missing in [0, 1], e.g. random:0.5 or random:0.5:seed=3",
}
_KINDS = ("predict", "past", "inbetween", "keyframes", "joints", "random", "empty", "generate", "full")
_WHOLE = re.compile(r"\d+")
_NAME = re.compile(r"[^,@+\s]+")


def _whole(text: str, kind: str) -> int:
    if not _WHOLE.fullmatch(text):
        raise MaskError(_EXAMPLES[kind])
    return int(text)


@dataclass(frozen=True)
class PredictTerm:
    """``predict:N`` / ``predict:N:backward``: the first (last) ``given`` frames given."""

    given: int
    backward: bool = False

    def __str__(self) -> str:
        return f"predict:{self.given}" + (":backward" if self.backward else "")

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        return predict_mask(num_frames, _num_joints(skeleton), self.given, self.backward)


@dataclass(frozen=True)
class InbetweenTerm:
    """``inbetween:CONTEXT:GAP[:AFTER][@START]``; ``after=None`` means every frame left after the gap."""

    context: int
    gap: int
    after: int | None = None
    start: int = 0

    def __str__(self) -> str:
        return (f"inbetween:{self.context}:{self.gap}" + (f":{self.after}" if self.after is not None else "")
                + (f"@{self.start}" if self.start else ""))

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        return inbetween_mask(num_frames, _num_joints(skeleton), self.context, self.gap, self.start, self.after)


@dataclass(frozen=True)
class KeyframesTerm:
    """``keyframes:EVERY`` or ``keyframes:F,F,...``; exactly one of ``every`` and ``frames`` (sorted, unique)."""

    every: int | None = None
    frames: tuple[int, ...] | None = None

    def __post_init__(self) -> None:
        if (self.every is None) == (self.frames is None):
            raise MaskError("keyframes needs exactly one of every=K or frames=(...)")
        if self.frames is not None:
            if not self.frames:
                raise MaskError(_EXAMPLES["keyframes"])
            object.__setattr__(self, "frames", tuple(sorted({int(f) for f in self.frames})))

    def __str__(self) -> str:
        if self.every is not None:
            return f"keyframes:{self.every}"
        listed = ",".join(str(f) for f in self.frames)
        return f"keyframes:{listed}" if len(self.frames) > 1 else f"keyframes:at={listed}"

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        return keyframe_mask(num_frames, _num_joints(skeleton), every=self.every, frames=self.frames)


@dataclass(frozen=True)
class JointsTerm:
    """``joints:NAME,...[@FIRST-LAST]``: parts, joint names or indices missing over frames first..last.

    ``first=None`` means all frames; ``last=None`` (with a ``first``) means up to the last frame.
    """

    names: tuple[str, ...]
    first: int | None = None
    last: int | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "names", tuple(str(n) for n in self.names))
        if not self.names or not all(_NAME.fullmatch(n) for n in self.names):
            raise MaskError(_EXAMPLES["joints"])
        if self.first is None and self.last is not None:
            raise MaskError("joints: a last frame needs a first frame, e.g. joints:left_arm@30-90")
        if self.first is not None and self.last is not None and self.last < self.first:
            raise MaskError(f"joints: frame range {self.first}-{self.last} runs backwards; write FIRST-LAST "
                            f"with FIRST <= LAST, e.g. @{self.last}-{self.first}")

    def _range_text(self) -> str:
        if self.first is None:
            return ""
        if self.last is None:
            return f"@{self.first}-"
        return f"@{self.first}" if self.first == self.last else f"@{self.first}-{self.last}"

    def __str__(self) -> str:
        return "joints:" + ",".join(self.names) + self._range_text()

    def joint_indices(self, skeleton: SkeletonLike) -> list[int]:
        """Joint indices of the named parts / joints / indices, in order, without repeats."""
        J = _num_joints(skeleton)
        out: list[int] = []
        for name in self.names:
            if _WHOLE.fullmatch(name):
                if int(name) >= J:
                    raise MaskError(f"joints: index {name} is outside 0-{J - 1} of the {J}-joint skeleton")
                idx: tuple[int, ...] = (int(name),)
            elif isinstance(skeleton, Skeleton):
                idx = skeleton.part(name)
            else:
                raise MaskError(f"joints: the name {name!r} needs a skeleton to resolve; only joint indices work "
                                f"with a bare joint count")
            out.extend(i for i in idx if i not in out)
        return out

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        T = num_frames
        frames = None
        if self.first is not None:
            last = T - 1 if self.last is None else self.last
            if max(self.first, last) > T - 1:
                raise MaskError(f"joints: frame range {self._range_text()[1:]} runs past the last frame {T - 1} "
                                f"of the {T}-frame clip")
            frames = slice(self.first, last + 1)
        return joints_mask(T, _num_joints(skeleton), self.joint_indices(skeleton), frames)


@dataclass(frozen=True)
class RandomTerm:
    """``random:RATIO[:seed=S]``: a ``ratio`` fraction of entries missing; ``seed`` fixes the draw."""

    ratio: float
    seed: int | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "ratio", _check_ratio("ratio", self.ratio))

    def __str__(self) -> str:
        return f"random:{self.ratio!r}" + (f":seed={self.seed}" if self.seed is not None else "")

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        rng = np.random.default_rng(self.seed) if self.seed is not None else rng
        return random_mask(num_frames, _num_joints(skeleton), self.ratio, rng)


@dataclass(frozen=True)
class EmptyTerm:
    """``empty`` (or ``generate``): nothing given."""

    def __str__(self) -> str:
        return "empty"

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        return empty_mask(num_frames, _num_joints(skeleton))


@dataclass(frozen=True)
class FullTerm:
    """``full``: everything given."""

    def __str__(self) -> str:
        return "full"

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        return full_mask(num_frames, _num_joints(skeleton))


MaskTerm = Union[PredictTerm, InbetweenTerm, KeyframesTerm, JointsTerm, RandomTerm, EmptyTerm, FullTerm]


def _num_joints(skeleton: SkeletonLike) -> int:
    if isinstance(skeleton, Skeleton):
        return skeleton.num_joints
    if isinstance(skeleton, (int, np.integer)) and not isinstance(skeleton, bool):
        return int(skeleton)
    raise MaskError(f"expected a Skeleton or a number of joints, got {type(skeleton).__name__}")


def _parse_term(text: str) -> MaskTerm:
    kind, sep, body = text.partition(":")
    kind = kind.strip().lower()
    if kind not in _KINDS:
        raise MaskError(f"unknown mask kind {kind!r}; expected one of {', '.join(_KINDS)}")
    if kind in ("empty", "generate", "full"):
        if sep:
            raise MaskError(f"{kind} takes no arguments, write just '{kind}'")
        return FullTerm() if kind == "full" else EmptyTerm()
    if not body:
        raise MaskError(_EXAMPLES[kind])
    if kind == "predict":
        n, _, direction = body.partition(":")
        if direction not in ("", "backward"):
            raise MaskError(f"predict: expected ':backward' or nothing after the frame count, got {direction!r}; "
                            + _EXAMPLES[kind])
        return PredictTerm(_whole(n, kind), backward=direction == "backward")
    if kind == "past":
        return PredictTerm(_whole(body, kind), backward=True)
    if kind == "inbetween":
        counts, at, start = body.partition("@")
        parts = counts.split(":")
        if len(parts) not in (2, 3) or (at and not start):
            raise MaskError(_EXAMPLES[kind])
        numbers = [_whole(p, kind) for p in parts]
        return InbetweenTerm(numbers[0], numbers[1], numbers[2] if len(numbers) == 3 else None,
                             _whole(start, kind) if at else 0)
    if kind == "keyframes":
        if body.startswith("every="):
            return KeyframesTerm(every=_whole(body[len("every="):], kind))
        if body.startswith("at="):
            return KeyframesTerm(frames=tuple(_whole(f, kind) for f in body[len("at="):].split(",")))
        if "," in body:
            return KeyframesTerm(frames=tuple(_whole(f, kind) for f in body.split(",")))
        return KeyframesTerm(every=_whole(body, kind))
    if kind == "joints":
        names, at, frames = body.rpartition("@") if "@" in body else (body, "", "")
        first = last = None
        if at:
            m = re.fullmatch(r"(\d+)(-(\d*))?", frames)
            if not m:
                raise MaskError(f"joints: bad frame range {frames!r}; expected FIRST-LAST, FIRST- or FRAME, "
                                f"e.g. joints:left_arm@30-90")
            first = int(m.group(1))
            last = first if m.group(2) is None else (int(m.group(3)) if m.group(3) else None)
        return JointsTerm(tuple(n.strip() for n in names.split(",")), first, last)
    # random
    ratio, _, seed = body.partition(":")
    if seed and not re.fullmatch(r"seed=\d+", seed):
        raise MaskError(f"random: expected ':seed=N' after the ratio, got {seed!r}; " + _EXAMPLES[kind])
    try:
        value = float(ratio)
    except ValueError:
        raise MaskError(_EXAMPLES[kind]) from None
    if not 0.0 <= value <= 1.0:
        raise MaskError(f"random: ratio {ratio} is outside [0, 1]; " + _EXAMPLES[kind])
    return RandomTerm(value, int(seed[len("seed="):]) if seed else None)


@dataclass(frozen=True)
class MaskSpec:
    """A parsed mask spec: the intersection (``+``) of one or more terms. See the module docstring for the text."""

    terms: tuple[MaskTerm, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "terms", tuple(self.terms))
        if not self.terms:
            raise MaskError("a mask spec needs at least one term, e.g. predict:25")

    @classmethod
    def parse(cls, text: str) -> "MaskSpec":
        """Parse mask text such as ``"inbetween:10:30"`` or ``"predict:40+joints:left_arm"``."""
        if isinstance(text, MaskSpec):
            return text
        if not isinstance(text, str):
            raise MaskError(f"a mask spec is text such as 'predict:25', got {type(text).__name__}")
        pieces = text.split("+")
        terms = []
        for piece in pieces:
            piece = piece.strip()
            try:
                if not piece:
                    raise MaskError("empty term; join masks with '+', e.g. predict:40+joints:left_arm")
                terms.append(_parse_term(piece))
            except MaskError as e:
                where = f" (term {piece!r})" if len(pieces) > 1 and piece else ""
                raise MaskError(f"bad mask {text!r}{where}: {e}") from None
        return cls(tuple(terms))

    def __str__(self) -> str:
        return "+".join(str(t) for t in self.terms)

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: RngLike = None) -> np.ndarray:
        """The (T, J) bool mask on a ``num_frames`` clip of ``skeleton`` (or a joint count, for index-only specs).

        ``rng`` (Generator or seed) draws ``random`` terms without their own seed; None draws fresh entropy.
        """
        try:
            T, J = _check_size(num_frames, _num_joints(skeleton))
            gen = np.random.default_rng(rng)
            mask = np.ones((T, J), dtype=bool)
            for term in self.terms:
                mask &= term.build(T, skeleton, gen)
            return mask
        except MaskError as e:
            raise MaskError(f"bad mask {str(self)!r} for a {num_frames}-frame clip: {e}") from None
        except SkeletonError as e:  # unknown part: keep the type (it lists the parts), add the spec
            raise SkeletonError(f"bad mask {str(self)!r}: {e}") from None


def parse_mask(spec: str | MaskSpec, num_frames: int, skeleton: SkeletonLike, rng: RngLike = None) -> np.ndarray:
    """(T, J) bool mask (True = given) from mask text, e.g. ``parse_mask("predict:25", 128, CMU_SKELETON)``."""
    return MaskSpec.parse(spec).build(num_frames, skeleton, rng)


# ---------------------------------------------------------------------------------------------- description
def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """Inclusive (first, last) index runs where ``flags`` (1-D bool) is True."""
    padded = np.concatenate([[False], flags, [False]])
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2])]


def _runs_text(runs: list[tuple[int, int]], max_runs: int = 4) -> str:
    words = [f"{a}" if a == b else f"{a}-{b}" for a, b in runs]
    if len(words) > max_runs:
        words = words[:2] + ["...", words[-1]]
        return ", ".join(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def _frames_text(runs: list[tuple[int, int]]) -> str:
    """"frame 5" / "frames 0-24" / "frames 0-9 and 40-127"."""
    return ("frame " if len(runs) == 1 and runs[0][0] == runs[0][1] else "frames ") + _runs_text(runs)


def _joint_names(joints: Sequence[int], skeleton: Skeleton | None) -> list[str]:
    """Names for a joint set: the fewest whole body parts that make it up exactly, then single joint names."""
    todo = set(int(j) for j in joints)
    if skeleton is None:
        return ["joints " + _runs_text(_runs(np.isin(np.arange(max(todo) + 1), list(todo))), max_runs=6)]
    names: list[str] = []
    covered: set[int] = set()
    for part, idx in sorted(skeleton.parts.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        if idx and set(idx) <= todo and not set(idx) <= covered:
            names.append(part)
            covered |= set(idx)
    names += [skeleton.joint_names[j] for j in sorted(todo - covered)]
    return names


def _and(words: list[str]) -> str:
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def describe_mask(mask: np.ndarray, skeleton: Skeleton | None = None) -> str:
    """A short sentence for a (T, J) mask, e.g. "frames 0-24 given, 25-127 to synthesise".

    Recognises whole-frame masks (prediction, in-betweening, key frames), joints missing over a frame range
    (named by body part when ``skeleton`` is given) and their combination; anything else is described by the
    fraction of entries given.
    """
    mask = np.asarray(mask, dtype=bool)
    if mask.ndim != 2:
        raise MaskError(f"describe_mask: mask has shape {mask.shape}; expected (frames, joints)")
    T, J = mask.shape
    if mask.all():
        return f"all {T} frames given, nothing to synthesise"
    if not mask.any():
        return f"nothing given, all {T} frames to synthesise"
    full, empty = mask.all(axis=1), ~mask.any(axis=1)
    partial = ~full & ~empty
    if not partial.any():
        given = _runs(full)
        if len(given) >= 3 and all(a == b for a, b in given):
            frames = [a for a, _ in given]
            steps = np.diff(frames)
            if frames[0] == 0 and frames[-1] == T - 1 and (steps[:-1] == steps[0]).all() and steps[-1] <= steps[0]:
                return f"key frames every {steps[0]} frames given ({_runs_text(given)}), the rest to synthesise"
            return f"{len(frames)} key frames given ({_runs_text(given)}), the rest to synthesise"
        return f"{_frames_text(given)} given, {_runs_text(_runs(empty))} to synthesise"
    patterns = np.unique(mask[partial], axis=0)
    if len(patterns) == 1:
        missing = _and(_joint_names(np.flatnonzero(~patterns[0]), skeleton))
        rows = _runs(partial)
        over = f"all {T} frames" if partial.all() else _frames_text(rows)
        if not empty.any():
            return f"{missing} missing over {over}"
        if not full.any():
            return f"{_frames_text(rows)} given except {missing}, {_runs_text(_runs(empty))} to synthesise"
        return (f"{_frames_text(_runs(~empty))} given, {_runs_text(_runs(empty))} to synthesise; "
                f"{missing} also missing over {_frames_text(rows)}")
    return f"{mask.mean():.0%} of entries given ({int(mask.sum())} of {T * J}), the rest to synthesise"


def _frames_spec(given: np.ndarray) -> MaskTerm:
    """The simplest term whose given frames are exactly ``given`` (T,) (not all False)."""
    T = len(given)
    runs = _runs(given)
    if given.all():
        return FullTerm()
    if len(runs) == 1 and runs[0][0] == 0:
        return PredictTerm(runs[0][1] + 1)
    if len(runs) == 1 and runs[0][1] == T - 1:
        return PredictTerm(T - runs[0][0], backward=True)
    if len(runs) == 2:
        (s, c_end), (a, b) = runs
        return InbetweenTerm(c_end - s + 1, a - c_end - 1, None if b == T - 1 else b - a + 1, s)
    frames = np.flatnonzero(given)
    if len(frames) >= 3 and frames[0] == 0 and frames[-1] == T - 1:
        every = int(frames[1])  # < T - 1 here
        if np.array_equal(keyframe_mask(T, 1, every=every)[:, 0], given):
            return KeyframesTerm(every=every)
    return KeyframesTerm(frames=tuple(int(f) for f in frames))


def mask_to_spec(mask: np.ndarray, skeleton: SkeletonLike | None = None) -> MaskSpec | None:
    """The mask text that rebuilds ``mask`` (T, J) exactly, or None when it has no short text form.

    Whole-frame masks map to predict / inbetween / keyframes, joints missing over a frame range to ``joints``
    (body-part names with a skeleton, else indices), and combinations to ``A+joints:...``. The answer is checked
    by building it, so it is always exact.
    """
    mask = np.asarray(mask, dtype=bool)
    if mask.ndim != 2:
        raise MaskError(f"mask_to_spec: mask has shape {mask.shape}; expected (frames, joints)")
    T, J = mask.shape
    skel = skeleton if skeleton is not None else J
    if not mask.any():
        return MaskSpec((EmptyTerm(),))
    full, empty = mask.all(axis=1), ~mask.any(axis=1)
    partial = ~full & ~empty
    terms: list[MaskTerm] = []
    if empty.any():
        terms.append(_frames_spec(~empty))
    if partial.any():
        patterns = np.unique(mask[partial], axis=0)
        rows = np.flatnonzero(partial)
        first, last = int(rows[0]), int(rows[-1])
        if len(patterns) != 1 or full[first:last + 1].any():
            return None
        missing = np.flatnonzero(~patterns[0])
        sk = skeleton if isinstance(skeleton, Skeleton) else None
        names = _joint_names(missing, sk) if sk is not None else [str(j) for j in missing]
        # Stretch the range over neighbouring empty frames: they are missing anyway, and a range that ends at
        # the clip's ends reads better.
        while first > 0 and empty[first - 1]:
            first -= 1
        while last < T - 1 and empty[last + 1]:
            last += 1
        if first == 0 and last == T - 1:
            terms.append(JointsTerm(tuple(names)))
        else:
            terms.append(JointsTerm(tuple(names), first, None if last == T - 1 else last))
    if not terms:
        terms.append(FullTerm())
    spec = MaskSpec(tuple(terms))
    try:
        ok = np.array_equal(spec.build(T, skel, rng=0), mask)
    except (MaskError, SkeletonError):
        ok = False
    return spec if ok else None


# ---------------------------------------------------------------------------------------------- training sampler
#: Task names in the order of `MaskMixture`'s weights and of `MaskSampler.sample_batch`'s names.
TASKS = ("predict", "past", "inbetween", "keyframes", "joints", "random", "empty", "full")


@dataclass
class MaskMixture:
    """Task weights (normalised when sampled) and the ranges each task's random parameters are drawn from.

    Default weights, and why:
      predict 0.20    forward prediction is the main benchmark (CMU, H3.6M) and the step that chains windows
                      into long motions (each window is conditioned on the last frames of the one before);
      past 0.05       the same skill mirrored in time, rarely asked for;
      inbetween 0.20  the animators' main use and the LaFAN1 protocol; includes one-target-frame gaps;
      keyframes 0.10  interpolation, dense given frames: an easier relative of in-betweening;
      joints 0.15     limb/body-part repair, the only purely spatial pattern;
      random 0.15     spatio-temporal recovery; also covers user masks that no generator names;
      empty 0.10      action-conditioned generation: the prior must learn to work from nothing;
      full 0.05       everything given: keeps exact reproduction of given entries trained, little else to
                      learn, so a small weight.

    Ranges: ``predict_given``, ``inbetween_context`` and ``inbetween_gap`` are fractions of the window length T
    (so they work for every T); ``keyframe_every`` is in frames; ``joints_parts`` is how many body parts go
    missing; ``random_ratio`` is the fraction of entries missing. Each is (low, high), drawn uniformly.
    """

    predict: float = 0.20
    past: float = 0.05
    inbetween: float = 0.20
    keyframes: float = 0.10
    joints: float = 0.15
    random: float = 0.15
    empty: float = 0.10
    full: float = 0.05
    predict_given: tuple[float, float] = (0.05, 0.5)
    inbetween_context: tuple[float, float] = (0.02, 0.25)
    inbetween_gap: tuple[float, float] = (0.02, 0.6)
    keyframe_every: tuple[int, int] = (2, 32)
    joints_parts: tuple[int, int] = (1, 2)
    random_ratio: tuple[float, float] = (0.1, 0.9)

    def __post_init__(self) -> None:
        w = [getattr(self, t) for t in TASKS]
        if any(not isinstance(x, (int, float)) or not x >= 0 or math.isinf(x) for x in w):
            raise MaskError(f"MaskMixture weights must be finite numbers >= 0, got {dict(zip(TASKS, w))}")
        if sum(w) <= 0:
            raise MaskError("MaskMixture: every task weight is 0; give at least one task a positive weight")
        for f in fields(self):
            if f.name in TASKS:
                continue
            value = tuple(getattr(self, f.name))
            if len(value) != 2:
                raise MaskError(f"MaskMixture.{f.name}={value}: expected a (low, high) pair")
            lo, hi = value
            bounds = (0.0, 1.0) if f.name in ("predict_given", "inbetween_context", "inbetween_gap",
                                              "random_ratio") else (1, math.inf)
            if not bounds[0] <= lo <= hi <= bounds[1]:
                raise MaskError(f"MaskMixture.{f.name}={value}: expected (low, high) with "
                                f"{bounds[0]} <= low <= high <= {bounds[1]}")
            setattr(self, f.name, value)

    @property
    def weights(self) -> np.ndarray:
        """(len(TASKS),) task probabilities, in the order of `TASKS`."""
        w = np.array([getattr(self, t) for t in TASKS], dtype=np.float64)
        return w / w.sum()

    @classmethod
    def only(cls, *tasks: str, **ranges: object) -> "MaskMixture":
        """A mixture of just ``tasks`` with their default relative weights, e.g. ``MaskMixture.only("predict")``."""
        unknown = [t for t in tasks if t not in TASKS]
        if unknown or not tasks:
            raise MaskError(f"MaskMixture.only: unknown tasks {unknown}; expected some of {', '.join(TASKS)}")
        return cls(**{t: getattr(cls, t) if t in tasks else 0.0 for t in TASKS}, **ranges)


class MaskSampler:
    """Draws one random task mask per training window from a `MaskMixture`.

    ``sample_batch`` is vectorised per task (a few ms for 128 windows x 128 frames x 38 joints). Random
    spatio-temporal masks here drop each entry independently with the drawn ratio (`random_mask` drops an exact
    count; the expectation is the same and Bernoulli draws vectorise).
    """

    def __init__(self, mixture: MaskMixture | None = None, rng: RngLike = None) -> None:
        self.mixture = mixture if mixture is not None else MaskMixture()
        self.rng = np.random.default_rng(rng)
        self._part_cache: dict[object, np.ndarray] = {}

    def sample(self, num_frames: int, skeleton: SkeletonLike) -> np.ndarray:
        """One (T, J) bool mask."""
        return self.sample_batch(1, num_frames, skeleton)[0][0]

    def sample_batch(self, batch: int, num_frames: int, skeleton: SkeletonLike) -> tuple[np.ndarray, list[str]]:
        """(B, T, J) bool masks and the B task names drawn (from `TASKS`)."""
        T, J = _check_size(num_frames, _num_joints(skeleton))
        if isinstance(batch, bool) or not isinstance(batch, (int, np.integer)) or batch < 1:
            raise MaskError(f"batch={batch!r}: expected a whole number >= 1")
        if T < 4:
            raise MaskError(f"num_frames={T}: MaskSampler needs windows of at least 4 frames")
        rng, mix = self.rng, self.mixture
        task = rng.choice(len(TASKS), size=batch, p=mix.weights)
        masks = np.empty((batch, T, J), dtype=bool)
        t = np.arange(T)
        for k, name in enumerate(TASKS):
            rows = np.flatnonzero(task == k)
            n = len(rows)
            if n == 0:
                continue
            if name in ("predict", "past"):
                given = np.clip(np.rint(rng.uniform(*mix.predict_given, n) * T), 1, T - 1).astype(int)
                frames = t[None] < given[:, None] if name == "predict" else t[None] >= T - given[:, None]
                masks[rows] = frames[:, :, None]
            elif name == "inbetween":
                masks[rows] = self._inbetween(n, T)[:, :, None]
            elif name == "keyframes":
                masks[rows] = self._keyframes(n, T)[:, :, None]
            elif name == "joints":
                masks[rows] = self._joints(n, T, skeleton)
            elif name == "random":
                ratio = rng.uniform(*mix.random_ratio, n).astype(np.float32)
                masks[rows] = rng.random((n, T, J), dtype=np.float32) >= ratio[:, None, None]
            else:
                masks[rows] = name == "full"
        return masks, [TASKS[k] for k in task]

    def _inbetween(self, n: int, T: int) -> np.ndarray:
        """(n, T) given frames: context, gap, then frames after; placement and target length vary."""
        rng, mix = self.rng, self.mixture
        context = np.clip(np.rint(rng.uniform(*mix.inbetween_context, n) * T), 1, T - 2).astype(int)
        gap = np.clip(np.rint(rng.uniform(*mix.inbetween_gap, n) * T), 1, T - 1 - context).astype(int)
        # Half start at frame 0 (the usual request), half later, so that masks with missing frames before the
        # context are seen too; likewise half keep every frame after the gap and half only some (LaFAN1 keeps 1).
        room = T - context - gap  # >= 1 frame after the gap
        start = np.where(rng.random(n) < 0.5, 0, (rng.random(n) * room).astype(int))
        rest = T - start - context - gap
        after = np.where(rng.random(n) < 0.5, rest, 1 + (rng.random(n) * rest).astype(int))
        t = np.arange(T)[None]
        gap_start, gap_end = (start + context)[:, None], (start + context + gap)[:, None]
        return ((t >= start[:, None]) & (t < gap_start)) | ((t >= gap_end) & (t < gap_end + after[:, None]))

    def _keyframes(self, n: int, T: int) -> np.ndarray:
        """(n, T) given frames: half every k-th frame plus the last, half random frames at rate 1/k."""
        rng, mix = self.rng, self.mixture
        lo, hi = min(mix.keyframe_every[0], T - 1), min(mix.keyframe_every[1], T - 1)
        every = rng.integers(lo, hi + 1, n)
        t = np.arange(T)[None]
        regular = (t % every[:, None] == 0) | (t == T - 1)
        scattered = rng.random((n, T)) < 1.0 / every[:, None]
        scattered[np.arange(n), rng.integers(0, T, n)] = True  # at least one key frame
        return np.where((rng.random(n) < 0.5)[:, None], regular, scattered)

    def _joints(self, n: int, T: int, skeleton: SkeletonLike) -> np.ndarray:
        """(n, T, J) masks with 1-2 random body parts missing over a random frame range (or all frames)."""
        rng, mix = self.rng, self.mixture
        parts = self._parts(skeleton)
        count = rng.integers(min(mix.joints_parts[0], len(parts)), min(mix.joints_parts[1], len(parts)) + 1, n)
        rank = rng.random((n, len(parts))).argsort(axis=1).argsort(axis=1)  # a random permutation per row
        missing_joints = ((rank < count[:, None]).astype(np.int32) @ parts) > 0  # (n, J)
        first = rng.integers(0, T, n)
        last = first + (rng.random(n) * (T - first)).astype(int)
        all_frames = rng.random(n) < 0.3
        first, last = np.where(all_frames, 0, first), np.where(all_frames, T - 1, last)
        t = np.arange(T)[None]
        missing_frames = (t >= first[:, None]) & (t <= last[:, None])  # (n, T)
        return ~(missing_frames[:, :, None] & missing_joints[:, None, :])

    def _parts(self, skeleton: SkeletonLike) -> np.ndarray:
        """(P, J) int32 membership of each body part (each joint alone where the skeleton names no parts)."""
        key = skeleton if isinstance(skeleton, Skeleton) else int(skeleton)
        if key not in self._part_cache:
            J = _num_joints(skeleton)
            groups = [idx for idx in skeleton.parts.values() if idx] if isinstance(skeleton, Skeleton) else []
            groups = groups or [(j,) for j in range(J)]
            table = np.zeros((len(groups), J), dtype=np.int32)
            for i, idx in enumerate(groups):
                table[i, list(idx)] = 1
            self._part_cache[key] = table
        return self._part_cache[key]
