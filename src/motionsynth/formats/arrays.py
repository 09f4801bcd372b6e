"""Plain arrays of joint positions: ``.npz`` files written by motionsynth (self-describing) and users' own
``.npy`` / ``.npz`` arrays of shape (T, J, 3), which need a skeleton and a frame rate from the caller.

A motionsynth ``.npz`` holds ``positions`` (T, J, 3) float32 metres, ``fps``, ``skeleton`` (the skeleton's JSON
record), ``labels`` (JSON), optionally ``mask`` (T, J) bool (True = given) and ``source`` / ``format``; every
entry is a plain array, so it loads without pickle.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from motionsynth.formats.expmap import FormatError
from motionsynth.motion import Motion
from motionsynth.skeleton import Skeleton, SkeletonError, derive_parts

_RESERVED = {"positions", "fps", "skeleton", "labels", "mask", "source", "format"}


def write_npz(motion: Motion, path: str | Path, mask: np.ndarray | None = None,
              extra: Mapping[str, Any] | None = None) -> Path:
    """Write a motion (and optionally its (T, J) mask and extra arrays) to a compressed ``.npz``.

    Args:
        motion: the motion.
        path: the file to write (``.npz`` is appended by numpy if missing, so give it).
        mask: optional (T, J) bool, True where the entry was given.
        extra: more named arrays to store (names must not clash with the reserved ones).
    """
    path = Path(path)
    record: dict[str, np.ndarray] = {
        "positions": motion.positions.astype(np.float32),
        "fps": np.array(motion.fps, np.float64),
        "skeleton": np.array(json.dumps(motion.skeleton.to_dict())),
        "labels": np.array(json.dumps(motion.labels)),
        "source": np.array(motion.source or ""),
        "format": np.array(motion.format or ""),
    }
    if mask is not None:
        mask = np.asarray(mask, bool)
        if mask.shape != motion.positions.shape[:2]:
            raise ValueError(f"mask has shape {mask.shape}, the motion has (T, J) = {motion.positions.shape[:2]}")
        record["mask"] = mask
    for key, value in (extra or {}).items():
        if key in _RESERVED:
            raise ValueError(f"extra array {key!r} clashes with a reserved name ({', '.join(sorted(_RESERVED))})")
        record[key] = np.asarray(value)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:  # a file object: numpy then keeps the name as given
        np.savez_compressed(f, **record)
    return path


def write_json(motion: Motion, path: str | Path, decimals: int = 5) -> Path:
    """Write a motion as JSON for a browser viewer: ``{"fps", "skeleton", "labels", "source", "positions"}`` with
    positions (T, J, 3) in metres as nested lists, rounded to ``decimals`` (5: 0.01 mm)."""
    path = Path(path)
    record = {
        "format": "motionsynth-motion",
        "version": 1,
        "fps": motion.fps,
        "frames": motion.num_frames,
        "skeleton": motion.skeleton.to_dict(),
        "labels": dict(motion.labels),
        "source": motion.source,
        "positions": np.round(motion.positions.astype(np.float64), decimals).tolist(),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(record, separators=(",", ":")), encoding="utf-8")
    return path


def read_arrays(path: str | Path, skeleton: Skeleton | str | Path | None = None, fps: float | None = None,
                labels: Mapping[str, str] | None = None) -> Motion:
    """Read joint positions from ``.npz`` or ``.npy``.

    Args:
        path: a motionsynth ``.npz`` (everything inside), or a user's ``.npy`` holding (T, J, 3) metres, or a
            user's ``.npz`` with a ``positions`` array (or a single array).
        skeleton: required for users' arrays: a :class:`Skeleton` or a JSON file with ``joint_names`` and
            ``parents`` (``offsets`` in metres optional: taken from the first frame if absent; ``parts``
            optional: guessed from the names). Overrides the skeleton stored in a motionsynth ``.npz``.
        fps: required for users' arrays (frames per second); overrides the stored rate.
        labels: labels to attach (default the stored ones).
    Returns:
        The motion; a stored mask is in ``motion.extras["mask"]``.
    Raises:
        FormatError: the file holds no usable positions, or a user array comes without skeleton or fps.
    """
    path = Path(path)
    stored_skeleton = stored_fps = None
    stored_labels: dict[str, str] = {}
    extras: dict[str, Any] = {}
    source, fmt = str(path), "npy"
    try:
        data = np.load(path, allow_pickle=False)
    except ValueError as e:
        raise FormatError(f"{path}: not a numpy array file, or it needs pickle, which is refused ({e})") from None
    if isinstance(data, np.lib.npyio.NpzFile):
        with data:
            keys = list(data.keys())
            if "positions" in keys:
                positions = data["positions"]
            elif len(keys) == 1:
                positions = data[keys[0]]
            else:
                raise FormatError(f"{path}: an .npz needs a 'positions' array (T, J, 3); it holds {', '.join(keys)}")
            fmt = "npz"
            if "skeleton" in keys:
                try:
                    stored_skeleton = Skeleton.from_dict(json.loads(str(data["skeleton"])))
                except (ValueError, SkeletonError) as e:
                    raise FormatError(f"{path}: the stored skeleton record is unreadable ({e})") from None
            if "fps" in keys:
                stored_fps = float(data["fps"])
            if "labels" in keys:
                stored_labels = json.loads(str(data["labels"]))
            if "mask" in keys:
                extras["mask"] = data["mask"].astype(bool)
            if "format" in keys and str(data["format"]):
                extras["original_format"] = str(data["format"])
    else:
        positions = data
    positions = np.asarray(positions)
    if positions.ndim != 3 or positions.shape[2] != 3 or not np.issubdtype(positions.dtype, np.number):
        raise FormatError(f"{path}: positions must be a numeric (T, J, 3) array, got {positions.dtype} "
                          f"{positions.shape}")
    if skeleton is not None:
        sk = skeleton if isinstance(skeleton, Skeleton) else skeleton_from_json(skeleton, positions)
    elif stored_skeleton is not None:
        sk = stored_skeleton
    else:
        raise FormatError(f"{path}: a bare (T, J, 3) array needs a skeleton: pass skeleton=Skeleton or a JSON file "
                          f"with joint_names and parents (CLI: --skeleton FILE), and fps=... (CLI: --fps N)")
    rate = fps if fps is not None else stored_fps
    if rate is None:
        raise FormatError(f"{path}: the array carries no frame rate: pass fps=... (CLI: --fps N)")
    if sk.num_joints != positions.shape[1]:
        raise FormatError(f"{path}: {positions.shape[1]} joints in the array but skeleton {sk.name!r} has "
                          f"{sk.num_joints}")
    if "mask" in extras and extras["mask"].shape != positions.shape[:2]:
        raise FormatError(f"{path}: mask has shape {extras['mask'].shape}, positions {positions.shape[:2]}")
    return Motion(positions.astype(np.float32), sk, float(rate),
                  labels=dict(labels) if labels is not None else stored_labels, source=source, format=fmt,
                  extras=extras)


def skeleton_from_json(path: str | Path, positions: np.ndarray | None = None) -> Skeleton:
    """A skeleton from a JSON file with ``joint_names`` and ``parents`` (``name``, ``offsets``, ``parts`` optional).

    Missing offsets are taken from the first frame of ``positions`` (T, J, 3); missing parts are guessed from
    the joint names.
    """
    path = Path(path)
    try:
        record = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise FormatError(f"{path}: cannot read the skeleton JSON ({e})") from None
    missing = [k for k in ("joint_names", "parents") if k not in record]
    if missing:
        raise FormatError(f"{path}: a skeleton JSON needs joint_names and parents; it lacks {', '.join(missing)}")
    names, parents = list(record["joint_names"]), [int(p) for p in record["parents"]]
    if "offsets" in record:
        offsets = np.asarray(record["offsets"], np.float32)
    elif positions is not None and len(positions) and len(positions[0]) == len(parents):
        first = np.asarray(positions[0], np.float32)
        offsets = np.array([first[j] - (first[p] if p >= 0 else 0.0) for j, p in enumerate(parents)], np.float32)
    else:
        offsets = np.zeros((len(names), 3), np.float32)
    parts = record.get("parts") or derive_parts(names, parents)
    return Skeleton(record.get("name", path.stem), names, parents, offsets, parts)
