"""Plain arrays of joint positions: ``.npz`` files written by motionsynth (self-describing) and users' own
``.npy`` / ``.npz`` arrays of shape (T, J, 3), which need a skeleton and a frame rate from the caller.

A motionsynth ``.npz`` holds ``positions`` (T, J, 3) float32 metres, ``fps``, ``skeleton`` (the skeleton's JSON
record), ``labels`` (JSON), optionally ``mask`` (T, J) bool (True = given) and ``source`` / ``format``; every
entry is a plain array, so it loads without pickle.
"""

from __future__ import annotations

import json
import struct
import tokenize
import zipfile
import zlib
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from motionsynth.errors import SizeLimitError
from motionsynth.formats.expmap import FormatError
from motionsynth.motion import Motion, check_frame_rate
from motionsynth.skeleton import MAX_DEPTH, MAX_JOINTS, Skeleton, SkeletonError, depth_of, derive_parts

_RESERVED = {"positions", "fps", "skeleton", "labels", "mask", "source", "format"}
# What numpy and zipfile raise on truncated or corrupt bytes (a header numpy's parser chokes on included).
_CORRUPT = (ValueError, EOFError, OSError, zipfile.BadZipFile, zlib.error, MemoryError, struct.error,
            NotImplementedError, RuntimeError, SyntaxError, tokenize.TokenError, OverflowError)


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
                labels: Mapping[str, str] | None = None, *, max_joints: int = MAX_JOINTS,
                max_depth: int = MAX_DEPTH) -> Motion:
    """Read joint positions from ``.npz`` or ``.npy``.

    Args:
        path: a motionsynth ``.npz`` (everything inside), or a user's ``.npy`` holding (T, J, 3) metres, or a
            user's ``.npz`` with a ``positions`` array (or a single array).
        skeleton: required for users' arrays: a :class:`Skeleton` or a JSON file with ``joint_names`` and
            ``parents`` (``offsets`` in metres optional: taken from the first frame if absent; ``parts``
            optional: guessed from the names). Overrides the skeleton stored in a motionsynth ``.npz``.
        fps: required for users' arrays (frames per second); overrides the stored rate.
        labels: labels to attach (default the stored ones).
        max_joints, max_depth: most joints, and deepest nesting (a lone root is level 1), of the motion's
            skeleton (the BVH reader's defaults).
    Returns:
        The motion; a stored mask is in ``motion.extras["mask"]``.
    Raises:
        FormatError: the file is truncated or corrupt, needs pickle (object arrays are never unpickled), holds
            no usable positions (at least one frame, finite numbers), a bad ``fps`` / ``skeleton`` / ``labels`` /
            ``mask`` entry, or a user array comes without skeleton or fps. The message names the file and entry.
        SizeLimitError: (a FormatError) the skeleton is past ``max_joints`` or ``max_depth``.
    """
    path = Path(path)
    stored_skeleton = stored_fps = None
    stored_labels: dict[str, str] = {}
    extras: dict[str, Any] = {}
    source, fmt = str(path), "npy"
    try:
        _check_npy_size(path)
        data = np.load(path, allow_pickle=False)
    except _CORRUPT as e:
        if isinstance(e, (FileNotFoundError, IsADirectoryError)):
            raise
        raise FormatError(f"{path}: not a readable numpy .npy/.npz file: it is truncated or corrupt, or it holds "
                          f"objects, which need pickle and are refused ({_reason(e)})") from None
    if isinstance(data, np.lib.npyio.NpzFile):
        with data:
            keys = list(data.keys())
            if "positions" in keys:
                positions = _entry(data, "positions", path)
            elif len(keys) == 1:
                positions = _entry(data, keys[0], path)
            else:
                raise FormatError(f"{path}: an .npz needs a 'positions' array (T, J, 3); it holds "
                                  f"{', '.join(keys) or 'nothing'}")
            fmt = "npz"
            if "skeleton" in keys:
                record = _json_entry(data, "skeleton", path)
                names = record.get("joint_names") if isinstance(record, dict) else None
                if isinstance(names, list) and len(names) > max_joints:  # before building it: that costs per joint
                    raise SizeLimitError(path, f"the stored skeleton has {len(names)} joints", "max_joints",
                                         max_joints)
                try:
                    stored_skeleton = Skeleton.from_dict(record)
                except SkeletonError as e:
                    raise FormatError(f"{path}: entry 'skeleton': the stored skeleton record is unusable ({e})") \
                        from None
            if "fps" in keys:
                value = _entry(data, "fps", path)
                if value.size != 1 or not (np.issubdtype(value.dtype, np.integer)
                                           or np.issubdtype(value.dtype, np.floating)):
                    raise FormatError(f"{path}: entry 'fps' must be one number, got {value.dtype} {value.shape}")
                stored_fps = check_frame_rate(value.reshape(()).item(), f"{path}: entry 'fps'", FormatError)
            if "labels" in keys:
                stored_labels = _labels_entry(_json_entry(data, "labels", path), path)
            if "mask" in keys:
                extras["mask"] = _mask_entry(_entry(data, "mask", path), path)
            if "format" in keys:
                original = _text_entry(data, "format", path)
                if original:
                    extras["original_format"] = original
    else:
        positions = data
    positions = np.asarray(positions)
    if (positions.ndim != 3 or positions.shape[2] != 3 or not (np.issubdtype(positions.dtype, np.integer)
                                                                 or np.issubdtype(positions.dtype, np.floating))):
        raise FormatError(f"{path}: positions must be a real-valued (T, J, 3) array, got {positions.dtype} "
                          f"{positions.shape}")
    if positions.shape[0] == 0:
        raise FormatError(f"{path}: positions {positions.shape} hold no frames; a motion needs at least one")
    if positions.shape[1] == 0:
        raise FormatError(f"{path}: positions {positions.shape} hold no joints")
    with np.errstate(over="ignore", invalid="ignore"):
        positions = positions.astype(np.float32)
    if not np.isfinite(positions).all():
        frame, joint = (int(i) for i in np.argwhere(~np.isfinite(positions))[0, :2])
        raise FormatError(f"{path}: positions hold NaN or infinite values (or values beyond float32), first at "
                          f"frame {frame}, joint {joint}")
    if skeleton is not None:
        sk = skeleton if isinstance(skeleton, Skeleton) else skeleton_from_json(skeleton, positions)
    elif stored_skeleton is not None:
        sk = stored_skeleton
    else:
        raise FormatError(f"{path}: a bare (T, J, 3) array needs a skeleton: pass skeleton=Skeleton or a JSON file "
                          f"with joint_names and parents (CLI: --skeleton FILE), and fps=... (CLI: --fps N)")
    if fps is not None:
        rate = check_frame_rate(fps, f"{path}: fps", FormatError)
    elif stored_fps is not None:
        rate = stored_fps
    else:
        raise FormatError(f"{path}: the array carries no frame rate: pass fps=... (CLI: --fps N)")
    _check_skeleton_size(sk, path, max_joints, max_depth)
    if sk.num_joints != positions.shape[1]:
        raise FormatError(f"{path}: {positions.shape[1]} joints in the array but skeleton {sk.name!r} has "
                          f"{sk.num_joints}")
    if "mask" in extras and extras["mask"].shape != positions.shape[:2]:
        raise FormatError(f"{path}: mask has shape {extras['mask'].shape}, positions {positions.shape[:2]}")
    return Motion(positions, sk, float(rate), labels=dict(labels) if labels is not None else stored_labels,
                  source=source, format=fmt, extras=extras)


def _check_skeleton_size(skeleton: Skeleton, path: Path, max_joints: int, max_depth: int) -> None:
    """`SizeLimitError` naming the file when the skeleton has more joints or levels than the limits."""
    if skeleton.num_joints > max_joints:
        raise SizeLimitError(path, f"skeleton {skeleton.name!r} has {skeleton.num_joints} joints", "max_joints",
                             max_joints)
    depth = depth_of(skeleton.parents)
    if depth > max_depth:
        raise SizeLimitError(path, f"skeleton {skeleton.name!r} nests {depth} levels deep", "max_depth", max_depth)


def _reason(e: BaseException) -> str:
    text = str(e).strip().splitlines()[0] if str(e).strip() else ""
    text = text if len(text) <= 200 else text[:197] + "..."
    return f"{type(e).__name__}: {text}" if text else type(e).__name__


def _entry(data: np.lib.npyio.NpzFile, key: str, path: Path) -> np.ndarray:
    """One array of an .npz, every failure (a truncated or corrupt member, an object array) named by file and
    entry. The member's header is checked against its stored size first, so a corrupt shape never allocates."""
    try:
        _check_member_size(data, key)
        return np.asarray(data[key])
    except (*_CORRUPT, KeyError) as e:
        if isinstance(e, ValueError) and "pickle" in str(e):
            raise FormatError(f"{path}: entry {key!r} is an object array, which needs pickle and is refused; "
                              "store plain numeric arrays") from None
        raise FormatError(f"{path}: entry {key!r} is truncated or corrupt ({_reason(e)})") from None


def _check_npy_size(path: Path) -> None:
    """ValueError unless an .npy file's header declares at most the bytes the file holds (nothing for other files:
    np.load tells them apart), so that a corrupt shape never allocates."""
    with open(path, "rb") as f:
        if f.read(6) != b"\x93NUMPY":
            return
        f.seek(0)
        declared, header = _declared_bytes(f)
        f.seek(0, 2)
        size = f.tell()
    if declared is not None and declared > size - header:
        raise ValueError(f"its header declares {declared} bytes of data but the file holds {size - header}")


def _declared_bytes(f: Any) -> tuple[int | None, int]:
    """(bytes of data an .npy header declares, header length) from a file object at the start of the header."""
    version = np.lib.format.read_magic(f)
    if version == (1, 0):
        shape, _, dtype = np.lib.format.read_array_header_1_0(f)
    elif version == (2, 0):
        shape, _, dtype = np.lib.format.read_array_header_2_0(f)
    else:
        return None, f.tell()  # numpy's own reader refuses or handles it
    return int(np.prod(shape, dtype=object)) * dtype.itemsize, f.tell()


def _check_member_size(data: np.lib.npyio.NpzFile, key: str) -> None:
    """ValueError unless the .npy header of member ``key`` declares at most the bytes the member holds."""
    name = key if key in data.zip.namelist() else f"{key}.npy"
    info = data.zip.getinfo(name)
    with data.zip.open(info) as f:
        declared, header = _declared_bytes(f)
    if declared is not None and declared > info.file_size - header:
        raise ValueError(f"its header declares {declared} bytes of data but the entry holds "
                         f"{info.file_size - header}")


def _json_entry(data: np.lib.npyio.NpzFile, key: str, path: Path) -> Any:
    text = _text_entry(data, key, path)
    try:
        return json.loads(text)
    except ValueError as e:
        raise FormatError(f"{path}: entry {key!r} is not valid JSON ({e})") from None
    except RecursionError:
        raise FormatError(f"{path}: entry {key!r} is JSON nested too deep to be a record") from None


def _text_entry(data: np.lib.npyio.NpzFile, key: str, path: Path) -> str:
    value = _entry(data, key, path)
    if value.shape != () or value.dtype.kind not in "US":
        raise FormatError(f"{path}: entry {key!r} must be one string, got {value.dtype} {value.shape}")
    item = value.item()
    if isinstance(item, bytes):
        try:
            item = item.decode("utf-8")
        except UnicodeDecodeError:
            raise FormatError(f"{path}: entry {key!r} is not UTF-8 text") from None
    return str(item)


def _labels_entry(record: Any, path: Path) -> dict[str, str]:
    if not isinstance(record, dict):
        raise FormatError(f"{path}: entry 'labels' must be a JSON object of label name -> value, got "
                          f"{type(record).__name__}")
    bad = next((k for k, v in record.items() if not isinstance(v, (str, int, float)) or isinstance(v, bool)), None)
    if bad is not None:
        raise FormatError(f"{path}: entry 'labels': label {bad!r} must be a string, got {record[bad]!r}")
    return {str(k): str(v) for k, v in record.items()}


def _mask_entry(mask: np.ndarray, path: Path) -> np.ndarray:
    if mask.dtype == bool:
        return mask
    if np.issubdtype(mask.dtype, np.integer) or np.issubdtype(mask.dtype, np.floating):
        if np.isin(mask, (0, 1)).all():
            return mask.astype(bool)
        raise FormatError(f"{path}: entry 'mask' must hold only 0/1 (or true/false), got other values")
    raise FormatError(f"{path}: entry 'mask' must be a boolean (T, J) array, got {mask.dtype}")


def skeleton_from_json(path: str | Path, positions: np.ndarray | None = None) -> Skeleton:
    """A skeleton from a JSON file with ``joint_names`` and ``parents`` (``name``, ``offsets``, ``parts`` optional).

    Missing offsets are taken from the first frame of ``positions`` (T, J, 3); missing parts are guessed from
    the joint names. The record is checked (types, one tree, finite offsets) before anything is derived from it.

    Raises:
        FormatError: naming the file and the field at fault.
    """
    path = Path(path)
    try:
        record = json.loads(path.read_text(encoding="utf-8-sig"))
    except (FileNotFoundError, IsADirectoryError):
        raise
    except (OSError, ValueError) as e:
        raise FormatError(f"{path}: cannot read the skeleton JSON ({e})") from None
    except RecursionError:
        raise FormatError(f"{path}: cannot read the skeleton JSON (nested too deep)") from None
    if not isinstance(record, dict):
        raise FormatError(f"{path}: a skeleton JSON must be an object with joint_names and parents, got "
                          f"{'null' if record is None else type(record).__name__}")
    missing = [k for k in ("joint_names", "parents") if k not in record]
    if missing:
        raise FormatError(f"{path}: a skeleton JSON needs joint_names and parents; it lacks {', '.join(missing)}")
    names, parents = record["joint_names"], record["parents"]
    for key, value in (("joint_names", names), ("parents", parents)):
        if not isinstance(value, list):
            raise FormatError(f"{path}: field {key!r} must be a list, got "
                              f"{'null' if value is None else type(value).__name__}")
    name = record.get("name", path.stem)
    if not isinstance(name, str):
        raise FormatError(f"{path}: field 'name' must be a string, got {name!r}")
    try:
        # The structure first: parts and offsets are derived from it.
        bare = Skeleton(name, names, parents, np.zeros((len(names), 3), np.float32))
        if "offsets" in record:
            offsets = record["offsets"]
            if not (isinstance(offsets, list) and all(isinstance(r, list) and len(r) == 3 for r in offsets)
                    and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                            and not (isinstance(v, int) and abs(v) >= 2**1023) for r in offsets for v in r)):
                raise FormatError(f"{path}: field 'offsets' must be a list of [x, y, z] numbers, one per joint")
            offsets = np.asarray(offsets, np.float64).reshape(-1, 3)
        elif positions is not None and len(positions) and len(positions[0]) == len(bare.parents):
            first = np.asarray(positions[0], np.float32)
            offsets = np.array([first[j] - (first[p] if p >= 0 else 0.0) for j, p in enumerate(bare.parents)],
                               np.float32)
        else:
            offsets = np.zeros((len(names), 3), np.float32)
        parts = record.get("parts") or derive_parts(bare.joint_names, bare.parents)
        with np.errstate(over="ignore", invalid="ignore"):
            offsets32 = offsets.astype(np.float32)
        return Skeleton(name, bare.joint_names, bare.parents, offsets32, parts)
    except SkeletonError as e:
        raise FormatError(f"{path}: {e}") from None
