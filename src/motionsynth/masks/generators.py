"""Mask generators: one function per task, each returning a (T, J) bool array (True = given), and
`validate_mask` for arrays a user brings."""

from __future__ import annotations

from typing import Iterable, Sequence, Union

import numpy as np

from motionsynth.errors import MaskError
from motionsynth.skeleton import Skeleton

#: A skeleton, or just the number of joints where no body-part names are needed.
SkeletonLike = Union[Skeleton, int]
RngLike = Union[np.random.Generator, int, None]


def num_joints_of(skeleton: SkeletonLike) -> int:
    if isinstance(skeleton, Skeleton):
        return skeleton.num_joints
    if isinstance(skeleton, (int, np.integer)) and not isinstance(skeleton, bool):
        return int(skeleton)
    raise MaskError(f"expected a Skeleton or a number of joints, got {type(skeleton).__name__}")



# ---------------------------------------------------------------------------------------------- generators
def check_size(num_frames: int, num_joints: int) -> tuple[int, int]:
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
    T, J = check_size(num_frames, num_joints)
    return np.ones((T, J), dtype=bool)


def empty_mask(num_frames: int, num_joints: int) -> np.ndarray:
    """(T, J) all False: nothing given (action-conditioned generation)."""
    T, J = check_size(num_frames, num_joints)
    return np.zeros((T, J), dtype=bool)


def predict_mask(num_frames: int, num_joints: int, given: int, backward: bool = False) -> np.ndarray:
    """(T, J) mask with the first ``given`` frames given (``backward``: the last ``given`` frames)."""
    T, J = check_size(num_frames, num_joints)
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
    T, J = check_size(num_frames, num_joints)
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
    T, J = check_size(num_frames, num_joints)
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
    T, J = check_size(num_frames, num_joints)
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
    T, J = check_size(num_frames, num_joints)
    ratio = check_ratio("missing_ratio", missing_ratio)
    rng = np.random.default_rng(rng)
    mask = np.ones(T * J, dtype=bool)
    mask[rng.choice(T * J, size=round(ratio * T * J), replace=False)] = False
    return mask.reshape(T, J)


def check_ratio(arg: str, value: float) -> float:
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
    T, J = check_size(num_frames, num_joints)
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
