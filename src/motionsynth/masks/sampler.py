"""The training masks: `MaskSampler` draws one random task mask per training window from a `MaskMixture`.

It is vectorised per task rather than calling the generators window by window (a few ms for 128 windows); where
its draws differ from a generator's (random masks drop each entry with the drawn probability, `random_mask` an
exact count) the class docstring says so. Its random stream is part of every training run's state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from motionsynth.errors import MaskError
from motionsynth.masks.generators import RngLike, SkeletonLike, check_size, num_joints_of
from motionsynth.skeleton import Skeleton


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
        T, J = check_size(num_frames, num_joints_of(skeleton))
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
            J = num_joints_of(skeleton)
            groups = [idx for idx in skeleton.parts.values() if idx] if isinstance(skeleton, Skeleton) else []
            groups = groups or [(j,) for j in range(J)]
            table = np.zeros((len(groups), J), dtype=np.int32)
            for i, idx in enumerate(groups):
                table[i, list(idx)] = 1
            self._part_cache[key] = table
        return self._part_cache[key]
