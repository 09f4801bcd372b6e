"""The masks' text form (see the grammar in `motionsynth.masks`): `MaskSpec`, `parse_mask`, and the way back from
an array, `mask_to_spec` and the sentence `describe_mask`."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence, Union

import numpy as np

from motionsynth.errors import MaskError
from motionsynth.masks.generators import (RngLike, SkeletonLike, check_ratio, check_size, empty_mask,
                                          full_mask, inbetween_mask, joints_mask, keyframe_mask, num_joints_of,
                                          predict_mask, random_mask)
from motionsynth.skeleton import Skeleton, SkeletonError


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
        return predict_mask(num_frames, num_joints_of(skeleton), self.given, self.backward)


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
        return inbetween_mask(num_frames, num_joints_of(skeleton), self.context, self.gap, self.start, self.after)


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
        return keyframe_mask(num_frames, num_joints_of(skeleton), every=self.every, frames=self.frames)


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
        J = num_joints_of(skeleton)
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
        return joints_mask(T, num_joints_of(skeleton), self.joint_indices(skeleton), frames)


@dataclass(frozen=True)
class RandomTerm:
    """``random:RATIO[:seed=S]``: a ``ratio`` fraction of entries missing; ``seed`` fixes the draw."""

    ratio: float
    seed: int | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "ratio", check_ratio("ratio", self.ratio))

    def __str__(self) -> str:
        return f"random:{self.ratio!r}" + (f":seed={self.seed}" if self.seed is not None else "")

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        rng = np.random.default_rng(self.seed) if self.seed is not None else rng
        return random_mask(num_frames, num_joints_of(skeleton), self.ratio, rng)


@dataclass(frozen=True)
class EmptyTerm:
    """``empty`` (or ``generate``): nothing given."""

    def __str__(self) -> str:
        return "empty"

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        return empty_mask(num_frames, num_joints_of(skeleton))


@dataclass(frozen=True)
class FullTerm:
    """``full``: everything given."""

    def __str__(self) -> str:
        return "full"

    def build(self, num_frames: int, skeleton: SkeletonLike, rng: np.random.Generator) -> np.ndarray:
        return full_mask(num_frames, num_joints_of(skeleton))


MaskTerm = Union[PredictTerm, InbetweenTerm, KeyframesTerm, JointsTerm, RandomTerm, EmptyTerm, FullTerm]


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
            T, J = check_size(num_frames, num_joints_of(skeleton))
            if not isinstance(rng, np.random.Generator) and rng is not None and not (
                    isinstance(rng, (int, np.integer)) and not isinstance(rng, bool) and 0 <= rng < 2**63):
                raise MaskError(f"seed {rng!r}: expected a whole number from 0 to 2**63 - 1")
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
