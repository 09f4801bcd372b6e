"""BVH (Biovision hierarchy) files: a reader for any channel layout and rotation order, and a writer that fits
joint rotations to joint positions.

Conventions, as BVH means them:

- A joint's channels are read left to right. Its rotation channels, e.g. ``Zrotation Xrotation Yrotation``,
  compose intrinsically in that order: ``R = Rz(a) @ Rx(b) @ Ry(c)`` for column vectors (scipy's upper-case
  ``"ZXY"``). Angles are in degrees.
- World transforms run down the tree: ``p_j = p_parent + G_parent @ t_j`` and ``G_j = G_parent @ R_j``, where
  ``t_j`` is the joint's OFFSET, except that each position channel a joint has replaces that component of its
  OFFSET for the frame (on the ROOT and on any other joint, as the Bandai-Namco files, with 6 channels on
  every joint, need it).
- End Sites become joints named ``<parent>_end`` only when their OFFSET is non-zero: a zero one sits on its
  parent and carries nothing. Either way they stay in the :class:`BVHHierarchy`, so the writer re-emits them.
- A ROOT that never moves and whose only child carries the translation (Bandai-Namco's ``joint_Root`` stays
  at the origin while ``Hips`` walks away) is a placeholder: by default it is left out of the skeleton, so that
  the skeleton's root is the joint that moves, root-relative positions mean what they should and every bone is
  rigid. ``keep_static_root=True`` keeps it; the hierarchy keeps it either way for the writer.

The canonical :class:`~motionsynth.motion.Motion` is in metres, right-handed, Y up; the reader converts units
(``unit``) and Z-up files (``up="z"``). The writer reproduces the file a motion was read from (its hierarchy,
OFFSETs, channels, unit, up axis and frame time; `Synthesizer.complete` hands it on to its samples), and writes
anything else Y up in centimetres on the motion's skeleton. It reports how far the file's forward kinematics
lands from the positions (:func:`write_bvh_report`) and warns above 1 mm. Labels, which BVH has no place for,
go to ``<name>.labels.json`` beside the file; the reader reads them back.
"""

from __future__ import annotations

import hashlib
import json
import re
import warnings
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
from scipy.spatial.transform import Rotation

from motionsynth.errors import SizeLimitError
from motionsynth.formats import bandai
from motionsynth.formats.expmap import FormatError
from motionsynth.formats.records import loads_record
from motionsynth.geometry import kabsch, swing
from motionsynth.motion import MAX_FPS, MIN_FPS, Motion
from motionsynth.skeleton import MAX_DEPTH, MAX_JOINTS, Skeleton, children_of, derive_parts

#: Metres per file unit, by name.
UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "inch": 0.0254}
_CHANNELS = {c.lower(): c for c in ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")}
# (x, y, z) of a right-handed Z-up file -> (x, z, -y): right-handed, Y up.
_Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
#: Default limit of :func:`read_bvh` on the values per frame line (its joint and depth limits are the skeleton
#: readers', `motionsynth.skeleton.MAX_JOINTS` and ``MAX_DEPTH``): six channels on every joint.
MAX_CHANNELS = 6 * MAX_JOINTS


# ============================================================================================== hierarchy
@dataclass(frozen=True)
class BVHJoint:
    """One ROOT, JOINT or End Site of a BVH hierarchy, as written in the file (file units and axes)."""

    name: str
    parent: int  # index into BVHHierarchy.joints, -1 for the ROOT
    offset: tuple[float, float, float]
    channels: tuple[str, ...] = ()  # canonical spelling, e.g. ("Xposition", ..., "Zrotation", "Xrotation", ...)
    end_site: bool = False

    @property
    def rotation_order(self) -> str:
        """Axes of the rotation channels in file order, e.g. ``"ZXY"`` ('' if none)."""
        return "".join(c[0] for c in self.channels if c.endswith("rotation"))

    @property
    def has_position(self) -> bool:
        return any(c.endswith("position") for c in self.channels)


@dataclass(frozen=True)
class BVHHierarchy:
    """The layout of a BVH file, kept on a motion (``motion.extras["bvh_hierarchy"]``) so that
    :func:`write_bvh` can reproduce it.

    Attributes:
        joints: every ROOT/JOINT/End Site in file order (parents before children).
        skeleton_joints: for each skeleton joint, the index of its entry in ``joints``.
        scale: metres per file unit.
        up: ``"y"`` or ``"z"``, the file's up axis.
        fixed_channels: channel values of joints left out of the skeleton that have channels (a static ROOT),
            constant over the clip.
        frame_time: seconds per frame as written in the file.
    """

    joints: tuple[BVHJoint, ...]
    skeleton_joints: tuple[int, ...]
    scale: float
    up: str = "y"
    fixed_channels: Mapping[int, tuple[float, ...]] = field(default_factory=dict)
    frame_time: float | None = None

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Names of the skeleton joints, in skeleton order."""
        return tuple(self.joints[h].name for h in self.skeleton_joints)

    def to_y_up(self, v: np.ndarray) -> np.ndarray:
        """File axes -> Y-up axes for (..., 3) vectors (units unchanged)."""
        return np.asarray(v, np.float64) @ _Z_UP_TO_Y_UP.T if self.up == "z" else np.asarray(v, np.float64)


# ============================================================================================== reading
def read_bvh(path: str | Path, labels: Mapping[str, str] | None = None, unit: str | float = "auto",
             up: str = "y", keep_static_root: bool = False, *, max_joints: int = MAX_JOINTS,
             max_depth: int = MAX_DEPTH, max_channels: int = MAX_CHANNELS) -> Motion:
    """Read a BVH file into joint positions in metres, right-handed, Y up.

    Args:
        path: the ``.bvh`` file (LF or CRLF line ends, any indentation).
        labels: labels to attach; by default they come from ``<name>.labels.json`` beside the file (what
            :func:`write_bvh` writes: ``{"action": "walk", "style": "elderly"}``), else from a Bandai-Namco JSON
            beside it (``{"content": i, "style": k}`` indexing ``../cfg/content_label.txt`` /
            ``style_label.txt``), else from a file name ``dataset-2_{content}_{style}_{id}.bvh``, else none.
        unit: ``"auto"`` (by the figure's size: a frame's bounding box under 10 units across is metres, under
            700 centimetres, else millimetres; inches are not guessed), ``"m"``, ``"cm"``, ``"mm"``, ``"inch"``,
            or metres per file unit as a number.
        up: the file's up axis, ``"y"`` or ``"z"`` (right-handed Z up is turned into right-handed Y up).
        keep_static_root: keep a ROOT that never moves and only carries a translating child (see the module
            docstring); by default it is dropped from the skeleton.
        max_joints: most ROOT, JOINT and End Site entries the hierarchy may have.
        max_depth: deepest nesting of entries (the ROOT is level 1, each JOINT or End Site one below the entry
            it is in).
        max_channels: most channels (values per frame line) over all joints.
            The hierarchy is checked against the limits while it is parsed, so that a file past one is refused
            after reading no more than the limit's worth of it.
    Returns:
        A :class:`Motion` with ``format="bvh"`` and ``extras["bvh_hierarchy"]``, the parsed
        :class:`BVHHierarchy`.
    Raises:
        FormatError: naming the file and line of any malformed part (missing brace, unknown channel, wrong
            number of values on a frame line, NaN, a Frames count that does not match the lines).
        SizeLimitError: (a FormatError) the hierarchy is past ``max_joints``, ``max_depth`` or ``max_channels``;
            names the line and the limit.
    """
    path = Path(path)
    if up not in ("y", "z"):
        raise ValueError(f"up must be 'y' or 'z', got {up!r}")
    limits = _HierarchyLimits(max_joints, max_depth, max_channels)
    text = path.read_text(encoding="utf-8-sig", errors="replace")  # -sig: a byte-order mark (Windows) is dropped
    lines = text.splitlines()
    motion_line = next((i for i, line in enumerate(lines) if line.strip().upper() == "MOTION"), None)
    if motion_line is None:
        raise FormatError(f"{path}: no MOTION line (the file must have a HIERARCHY then a MOTION section)")
    joints = _parse_hierarchy(path, lines[:motion_line], limits)
    channels, frame_time, frame_lines = _parse_motion(path, lines, motion_line,
                                                      sum(len(j.channels) for j in joints))

    with np.errstate(over="ignore", invalid="ignore"):  # overflow is refused below, by line
        local_t, local_r = _local_transforms(joints, channels)
        world_p, _ = _world_transforms(joints, local_t, local_r)  # (T, H, 3) file units and axes

    static_root = not keep_static_root and _is_static_root(joints, channels)
    include = [h for h, j in enumerate(joints)
               if not (j.end_site and not np.any(j.offset)) and not (static_root and h == 0)]
    if up == "z":
        world_p = world_p @ _Z_UP_TO_Y_UP.T
    with np.errstate(over="ignore", invalid="ignore"):
        scale = _unit_scale(path, unit, world_p[:, include])
        positions = (world_p[:, include] * scale).astype(np.float32)
    if not np.isfinite(positions).all():
        row = int(np.argwhere(~np.isfinite(positions))[0, 0])
        raise FormatError(f"{path}: line {frame_lines[row]}: the values of frame {row} put joints beyond any "
                          "finite position (overflow)")

    skeleton = _skeleton_from(joints, include, world_p, scale, up)
    fixed = {0: tuple(float(v) for v in channels[0, : len(joints[0].channels)])} if static_root else {}
    hierarchy = BVHHierarchy(tuple(joints), tuple(include), float(scale), up, fixed, frame_time)
    fps = _fps_from_frame_time(frame_time)
    if labels is None:
        labels = read_labels_file(path)
        if labels is None:
            labels = bandai.labels(path)
    return Motion(positions, skeleton, fps, labels=dict(labels), source=str(path), format="bvh",
                  extras={"bvh_hierarchy": hierarchy})


def _tokens(line: str) -> list[str]:
    return re.findall(r"[{}]|[^\s{}]+", line)


@dataclass(frozen=True)
class _HierarchyLimits:
    """What :func:`read_bvh` accepts of a hierarchy (its ``max_*`` arguments)."""

    max_joints: int
    max_depth: int
    max_channels: int

    def __post_init__(self) -> None:
        for name, value in vars(self).items():
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"{name} must be a positive whole number, got {value!r}")


class _TokenStream:
    """The hierarchy's tokens with their (1-based) line numbers, split off line by line as the parser asks for
    them: a file past a limit is refused without tokenising the rest of it."""

    def __init__(self, lines: Sequence[str]):
        self._tokens = ((tok, no) for no, line in enumerate(lines, start=1) for tok in _tokens(line))
        self._next = next(self._tokens, None)
        self.last_line = 1  # the line of the last token taken (where "the file ends" when nothing is left)

    def peek(self) -> tuple[str, int] | None:
        return self._next

    def take(self) -> tuple[str, int] | None:
        token = self._next
        if token is not None:
            self.last_line = token[1]
            self._next = next(self._tokens, None)
        return token


def _parse_hierarchy(path: Path, lines: Sequence[str], limits: _HierarchyLimits) -> list[BVHJoint]:
    """ROOT/JOINT/End Site entries in file order, from the lines before MOTION."""
    stream = _TokenStream(lines)
    joints: list[BVHJoint] = []
    num_channels = 0

    def err(msg: str, lineno: int) -> FormatError:
        return FormatError(f"{path}: line {lineno}: {msg}")

    def take(what: str) -> tuple[str, int]:
        token = stream.take()
        if token is None:
            raise err(f"file ends inside the hierarchy; expected {what}", stream.last_line)
        return token

    def rest_of_line(lineno: int) -> list[str]:
        out = []
        while (token := stream.peek()) is not None and token[1] == lineno and token[0] != "{":
            out.append(token[0])
            stream.take()
        return out

    def floats(n: int, what: str, lineno: int) -> list[float]:
        vals = []
        for _ in range(n):
            tok, no = take(what)
            try:
                v = float(tok)
            except ValueError:
                raise err(f"{what} needs {n} numbers, found {tok!r}", no) from None
            if not np.isfinite(v):
                raise err(f"{what} holds a non-finite value {tok!r}", no)
            vals.append(v)
        return vals

    # The blocks still open, innermost last: the parser is a loop over this stack, not a recursion, so a
    # hierarchy nested thousands deep parses like any other.
    stack: list[dict] = []
    opened_lines: list[int] = []  # the line that opens each entry of `joints`

    def open_block(name: str, parent: int, opened_at: int, end_site: bool = False) -> None:
        tok, no = take("'{'")
        if tok != "{":
            raise err(f"expected '{{' to open {name!r}, found {tok!r}", no)
        if len(joints) >= limits.max_joints:
            raise SizeLimitError(path, f"line {opened_at}: the hierarchy has over {limits.max_joints} joints "
                                       "(ROOT, JOINT and End Site entries)", "max_joints", limits.max_joints)
        if len(stack) >= limits.max_depth:
            raise SizeLimitError(path, f"line {opened_at}: the hierarchy nests deeper than {limits.max_depth} "
                                       "levels", "max_depth", limits.max_depth)
        stack.append({"name": name, "parent": parent, "opened_at": opened_at, "end_site": end_site,
                      "index": len(joints), "offset": None, "channels": None})
        opened_lines.append(opened_at)
        joints.append(BVHJoint(name, parent, (0.0, 0.0, 0.0), (), end_site))

    def close_block(b: dict) -> None:
        name, end_site = b["name"], b["end_site"]
        if b["offset"] is None:
            raise err(f"{'End Site of ' + name[:-4] if end_site else repr(name)} has no OFFSET", b["opened_at"])
        if b["channels"] is None and not end_site:
            raise err(f"joint {name!r} has no CHANNELS line", b["opened_at"])
        joints[b["index"]] = BVHJoint(name, b["parent"], tuple(b["offset"]), b["channels"] or (), end_site)

    def parse_blocks() -> None:
        nonlocal num_channels
        while stack:
            b = stack[-1]
            name, end_site = b["name"], b["end_site"]
            if stream.peek() is None:
                raise err(f"missing '}}' closing {name!r} (opened at line {b['opened_at']})", stream.last_line)
            tok, no = take("'}'")
            key = tok.upper()
            if tok == "}":
                stack.pop()
                close_block(b)
            elif key == "OFFSET":
                if b["offset"] is not None:
                    raise err(f"a second OFFSET in {'End Site of ' if end_site else ''}{name!r}", no)
                b["offset"] = floats(3, "OFFSET", no)
            elif key == "CHANNELS" and not end_site:
                if b["channels"] is not None:
                    raise err(f"a second CHANNELS line in {name!r}", no)
                ntok, nno = take("a channel count")
                try:
                    n = int(ntok)
                except ValueError:
                    raise err(f"CHANNELS needs a count, found {ntok!r}", nno) from None
                if not 0 <= n <= len(_CHANNELS):
                    raise err(f"CHANNELS count must be 0 to {len(_CHANNELS)}, found {n}", nno)
                names = []
                for _ in range(n):
                    ctok, cno = take("a channel name")
                    canonical = _CHANNELS.get(ctok.lower())
                    if canonical is None:
                        raise err(f"unknown channel {ctok!r} (known: {', '.join(_CHANNELS.values())})", cno)
                    names.append(canonical)
                if len(set(names)) != len(names):
                    raise err(f"joint {name!r} lists a channel twice: {' '.join(names)}", nno)
                num_channels += n
                if num_channels > limits.max_channels:
                    raise SizeLimitError(path, f"line {nno}: the hierarchy has over {limits.max_channels} "
                                               "channels", "max_channels", limits.max_channels)
                b["channels"] = tuple(names)
            elif key == "JOINT" and not end_site:
                child = " ".join(rest_of_line(no))
                if not child:
                    raise err("JOINT without a name", no)
                open_block(child, b["index"], no)
            elif key == "END" and not end_site:
                site, sno = take("'Site'")
                if site.upper() != "SITE":
                    raise err(f"expected 'End Site', found 'End {site}'", sno)
                open_block(f"{name}_end", b["index"], no, end_site=True)
            elif key in ("ROOT", "MOTION", "HIERARCHY"):
                raise err(f"unexpected {tok!r} inside {name!r}: a '}}' is missing before it", no)
            else:
                raise err(f"unexpected {tok!r} in {'End Site of ' if end_site else ''}{name!r}", no)

    tok, no = take("HIERARCHY")
    if tok.upper() != "HIERARCHY":
        raise err(f"a BVH file starts with HIERARCHY, found {tok!r}", no)
    tok, no = take("ROOT")
    if tok.upper() != "ROOT":
        raise err(f"expected ROOT, found {tok!r}", no)
    root_name = " ".join(rest_of_line(no))
    if not root_name:
        raise err("ROOT without a name", no)
    open_block(root_name, -1, no)
    parse_blocks()
    if (token := stream.peek()) is not None:
        tok, no = token
        if tok == "}":
            raise err("one '}' too many after the ROOT's block", no)
        raise err(f"unexpected {tok!r} after the ROOT's block (one ROOT per file)", no)
    counts = Counter(j.name for j in joints)
    dup = sorted(n for n, c in counts.items() if c > 1)
    if dup:
        first: dict[str, int] = {}
        second = next(h for h, j in enumerate(joints) if first.setdefault(j.name, h) != h)
        raise FormatError(f"{path}: line {opened_lines[second]}: joint names occur twice: {', '.join(dup)}")
    return joints


def _parse_motion(path: Path, lines: Sequence[str], motion_line: int, num_channels: int
                  ) -> tuple[np.ndarray, float, list[int]]:
    """(T, C) channel values, the frame time and the (1-based) line of every frame, from the MOTION section
    (``motion_line`` is 0-based)."""
    rest = [(i + 1, line.strip()) for i, line in enumerate(lines[motion_line + 1:], start=motion_line + 1)]
    rest = [(no, line) for no, line in rest if line]
    if len(rest) < 2:
        raise FormatError(f"{path}: line {motion_line + 1}: MOTION must be followed by 'Frames:' and 'Frame Time:'")
    (fno, fline), (tno, tline) = rest[0], rest[1]
    m = re.fullmatch(r"frames\s*:\s*(\S+)", fline, flags=re.IGNORECASE)
    if not m:
        raise FormatError(f"{path}: line {fno}: expected 'Frames: N', found {fline[:40]!r}")
    try:
        frames = int(m.group(1))
    except ValueError:
        raise FormatError(f"{path}: line {fno}: the frame count {m.group(1)!r} is not a whole number") from None
    m = re.fullmatch(r"frame\s+time\s*:\s*(\S+)", tline, flags=re.IGNORECASE)
    if not m:
        raise FormatError(f"{path}: line {tno}: expected 'Frame Time: SECONDS', found {tline[:40]!r}")
    try:
        frame_time = float(m.group(1))
    except ValueError:
        frame_time = float("nan")
    if not (np.isfinite(frame_time) and frame_time > 0):
        raise FormatError(f"{path}: line {tno}: Frame Time must be a positive number of seconds, got {m.group(1)!r}")
    if not MIN_FPS <= 1.0 / frame_time <= MAX_FPS:
        raise FormatError(f"{path}: line {tno}: Frame Time {m.group(1)} s means {1.0 / frame_time:g} frames per "
                          f"second, outside {MIN_FPS:g}-{MAX_FPS:g}: the file is corrupt, or its frame time is not "
                          "in seconds")
    data = rest[2:]
    if frames <= 0:
        raise FormatError(f"{path}: line {fno}: the file has {frames} frames; a motion needs at least one")
    if num_channels == 0:
        raise FormatError(f"{path}: no joint has channels, so nothing moves")
    split = [line.split() for _, line in data]
    for (no, _), vals in zip(data, split):
        if len(vals) != num_channels:
            hint = " (truncated frame?)" if len(vals) < num_channels else ""
            raise FormatError(f"{path}: line {no} has {len(vals)} values, the hierarchy has {num_channels} "
                              f"channels{hint}")
    if len(data) != frames:
        where = f"lines {data[0][0]}-{data[-1][0]}" if data else "none"
        raise FormatError(f"{path}: line {fno}: 'Frames: {frames}' but {len(data)} frame lines follow ({where})")
    try:
        values = np.array([v for vals in split for v in vals], dtype=np.float64).reshape(frames, num_channels)
    except ValueError:
        for (no, _), vals in zip(data, split):
            for v in vals:
                try:
                    float(v)
                except ValueError:
                    raise FormatError(f"{path}: line {no} holds a non-number {v!r}") from None
        raise
    bad = ~np.isfinite(values)
    if bad.any():
        row = int(np.argwhere(bad)[0, 0])
        raise FormatError(f"{path}: line {data[row][0]} holds NaN or infinite values (frame {row})")
    return values, frame_time, [no for no, _ in data]


def _local_transforms(joints: Sequence[BVHJoint], channels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(T, H, 3) local translations (file units) and (T, H, 3, 3) local rotations from the channel values."""
    T, H = channels.shape[0], len(joints)
    trans = np.broadcast_to(np.array([j.offset for j in joints], np.float64), (T, H, 3)).copy()
    rots = np.broadcast_to(np.eye(3), (T, H, 3, 3)).copy()
    by_order: dict[str, tuple[list[int], list[np.ndarray]]] = {}  # one scipy call per rotation order
    col = 0
    for h, joint in enumerate(joints):
        angles, order = [], ""
        for name in joint.channels:
            axis = "XYZ".index(name[0])
            if name.endswith("position"):
                trans[:, h, axis] = channels[:, col]
            else:
                angles.append(channels[:, col])
                order += name[0]
            col += 1
        if order:
            by_order.setdefault(order, ([], []))[0].append(h)
            by_order[order][1].append(np.stack(angles, axis=1))
    for order, (which, angles) in by_order.items():
        stacked = np.stack(angles, axis=1).reshape(-1, len(order))  # (T * n, k), frame-major
        mats = Rotation.from_euler(order, stacked, degrees=True).as_matrix()
        rots[:, which] = mats.reshape(T, len(which), 3, 3)
    return trans, rots


def _world_transforms(joints: Sequence[BVHJoint], trans: np.ndarray, rots: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray]:
    """(T, H, 3) world positions and (T, H, 3, 3) world rotations; joints are in file order, parents first."""
    T, H = trans.shape[:2]
    pos = np.zeros((T, H, 3))
    glob = np.zeros((T, H, 3, 3))
    for h, joint in enumerate(joints):
        p = joint.parent
        if p < 0:
            pos[:, h], glob[:, h] = trans[:, h], rots[:, h]
        else:
            pos[:, h] = pos[:, p] + np.einsum("tij,tj->ti", glob[:, p], trans[:, h])
            glob[:, h] = glob[:, p] @ rots[:, h]
    return pos, glob


def _is_static_root(joints: Sequence[BVHJoint], channels: np.ndarray) -> bool:
    """A ROOT whose channels never change and whose only child joint translates on its own."""
    kids = [h for h, j in enumerate(joints) if j.parent == 0 and not j.end_site]
    if len(kids) != 1 or not joints[kids[0]].has_position:
        return False
    n_root = len(joints[0].channels)
    if n_root and np.ptp(channels[:, :n_root], axis=0).max() > 1e-9:
        return False
    start = sum(len(j.channels) for j in joints[: kids[0]])
    child = channels[:, start : start + len(joints[kids[0]].channels)]
    pos_cols = [k for k, c in enumerate(joints[kids[0]].channels) if c.endswith("position")]
    return bool(np.ptp(child[:, pos_cols], axis=0).max() > 1e-6)


def _unit_scale(path: Path, unit: str | float, world: np.ndarray) -> float:
    """Metres per file unit; ``"auto"`` judges by the median over frames of the pose's bounding-box diagonal."""
    if isinstance(unit, (int, float)) and not isinstance(unit, bool):
        if not unit > 0:
            raise ValueError(f"unit scale must be positive metres per file unit, got {unit}")
        return float(unit)
    if unit != "auto":
        if unit not in UNITS:
            raise ValueError(f"unit must be 'auto', {', '.join(map(repr, UNITS))} or a number, got {unit!r}")
        return UNITS[unit]
    size = float(np.median(np.linalg.norm(world.max(axis=1) - world.min(axis=1), axis=-1)))
    if size < 10.0:  # a person is 1-2.5 m across: metres
        return 1.0
    if size < 700.0:  # 100-250 cm
        return 0.01
    return 0.001


def _fps_from_frame_time(frame_time: float) -> float:
    """1 / frame time, snapped to a whole rate when the file rounded it (0.0333333 s -> 30 fps)."""
    fps = 1.0 / frame_time
    return float(round(fps)) if abs(fps - round(fps)) < 1e-4 * fps else fps


def _skeleton_from(joints: Sequence[BVHJoint], include: Sequence[int], world: np.ndarray, scale: float,
                   up: str) -> Skeleton:
    """The skeleton of the included joints: rest offsets from the OFFSETs (metres, Y up)."""
    where = {h: k for k, h in enumerate(include)}
    names = [joints[h].name for h in include]
    parents, offsets = [], []
    for h in include:
        p = joints[h].parent
        while p >= 0 and p not in where:  # a left-out static root: hang its child from nothing
            p = joints[p].parent
        parents.append(where[p] if p >= 0 else -1)
        off = np.asarray(joints[h].offset, np.float64)
        if up == "z":
            off = _Z_UP_TO_Y_UP @ off
        if p < 0 and joints[h].parent >= 0:  # new root: its rest position is where frame 0 puts it
            off = world[0, h]
        offsets.append(off * scale)
    known = _known_skeleton(names, parents)
    if known is not None:  # a skeleton motionsynth knows (written from a CMU motion, say): its name and parts
        return Skeleton(known.name, names, parents, np.array(offsets, np.float32), known.parts)
    key = json.dumps([names, parents]).encode()
    name = bandai.SKELETON_NAME if tuple(names) == bandai.JOINTS else f"bvh-{hashlib.sha1(key).hexdigest()[:8]}"
    return Skeleton(name, names, parents, np.array(offsets, np.float32), derive_parts(names, parents))


def _known_skeleton(names: Sequence[str], parents: Sequence[int]) -> Skeleton | None:
    """The named skeleton of another reader (``cmu38``, ``h36m32``) with these joints and parents, if any."""
    from motionsynth.formats.expmap import CMU_SKELETON
    from motionsynth.formats.h36m import H36M_SKELETON

    for sk in (CMU_SKELETON, H36M_SKELETON):
        if tuple(names) == sk.joint_names and tuple(parents) == sk.parents:
            return sk
    return None


#: The side file of labels that :func:`write_bvh` writes beside ``<name>.bvh`` and :func:`read_bvh` reads.
LABELS_SUFFIX = ".labels.json"


def labels_path(path: str | Path) -> Path:
    """``walk.bvh`` -> ``walk.labels.json``: where the labels of a BVH file are kept (BVH has no place for them:
    its grammar has no comments, and readers such as bvhio and Blender's refuse or skip unknown lines)."""
    path = Path(path)
    return path.with_name(path.stem + LABELS_SUFFIX)


def read_labels_file(path: str | Path) -> dict[str, str] | None:
    """The labels in ``<name>.labels.json`` beside a BVH file, None if there is none.

    Raises:
        FormatError: the side file is not a JSON object of strings (or nests deeper than any label file).
    """
    side = labels_path(path)
    if not side.is_file():
        return None
    try:
        text = side.read_text(encoding="utf-8")
    except (ValueError, OSError) as e:  # ValueError: not UTF-8
        raise FormatError(f"{side}: not a JSON object of labels ({e})") from None
    record = loads_record(text, side, "JSON object of labels")
    if not isinstance(record, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in record.items()):
        raise FormatError(f"{side}: expected a JSON object of label names to strings, e.g. "
                          '{"action": "walk", "style": "elderly"}')
    return dict(record)


# ============================================================================================== writing
@dataclass
class _OutJoint:
    name: str
    parent: int  # index into the layout
    skel: int | None  # skeleton joint it writes, None for a zero End Site or a static root
    channels: tuple[str, ...]
    rest: np.ndarray  # (3,) rest offset, metres, Y up
    end_site: bool = False
    fixed: tuple[np.ndarray, np.ndarray] | None = None  # constant (position, rotation) of a static root
    free: bool = False  # its bone stretches or it is the root: its translation is written, not fitted
    observed: bool = False  # its position channels carry where it is (else its rest offset)

    @property
    def has_position(self) -> bool:
        return any(c.endswith("position") for c in self.channels)


#: A written BVH whose forward kinematics lands further than this (metres) from the motion's positions is warned
#: about (`BVHFitWarning`; the CLI prints a warning).
RESIDUAL_WARN = 1e-3


class BVHFitWarning(UserWarning):
    """The BVH written does not reproduce the motion's positions to `RESIDUAL_WARN` (see `BVHWriteReport`)."""


@dataclass(frozen=True)
class BVHWriteReport:
    """What :func:`write_bvh_report` wrote, and how far the file's forward kinematics lands from the positions.

    Attributes:
        path: the ``.bvh`` file.
        labels_path: the ``<name>.labels.json`` written beside it (None: the motion has no labels).
        layout: ``"hierarchy"`` (the layout the motion was read with, or the one given) or ``"skeleton"`` (one
            JOINT per skeleton joint).
        residual_max, residual_mean: largest and mean distance, metres, over every frame and skeleton joint,
            between the joint positions a BVH reader computes from the file (its values as written, rounded)
            and the motion's positions.
        worst_joint, worst_frame: where the largest distance is.
        bone_mismatch: largest difference, metres, between a bone's length in the motion and in the file's rest
            pose (BVH bones are rigid: a motion whose bones stretch cannot be reproduced).
    """

    path: Path
    labels_path: Path | None
    layout: str
    residual_max: float
    residual_mean: float
    worst_joint: str
    worst_frame: int
    bone_mismatch: float

    @property
    def ok(self) -> bool:
        """Whether the file reproduces the positions to `RESIDUAL_WARN` (1 mm)."""
        return self.residual_max <= RESIDUAL_WARN

    def summary(self) -> str:
        """One line: ``BVH fit residual max 0.012 mm (Hand_L, frame 40), mean 0.003 mm``."""
        return (f"BVH fit residual max {self.residual_max * 1e3:.3f} mm ({self.worst_joint}, frame "
                f"{self.worst_frame}), mean {self.residual_mean * 1e3:.3f} mm")

    def warning(self) -> str | None:
        """The warning to show when the residual is above 1 mm, else None."""
        if self.ok:
            return None
        why = (f"bones differ from the file's rest bones by up to {self.bone_mismatch * 1e3:.1f} mm"
               if self.bone_mismatch > 0.5 * RESIDUAL_WARN else
               "joints that hang from one parent do not keep their rest arrangement")
        return (f"{self.path}: the BVH lands up to {self.residual_max * 1e3:.1f} mm ({self.worst_joint}, frame "
                f"{self.worst_frame}; mean {self.residual_mean * 1e3:.2f} mm) from the motion's positions: {why}")


def write_bvh(motion: Motion, path: str | Path, rotation_order: str | None = None,
              hierarchy: BVHHierarchy | None = None, unit: str | float | None = None,
              translated_joints: Sequence[str] | None = None, precision: int = 6, rigid: bool = False,
              labels_file: bool = True) -> Path:
    """Write a motion as BVH (see :func:`write_bvh_report`, which takes the same arguments); a `BVHFitWarning`
    when the file does not reproduce the positions to 1 mm.

    Returns:
        The path written.
    """
    report = write_bvh_report(motion, path, rotation_order, hierarchy, unit, translated_joints, precision, rigid,
                              labels_file)
    if report.warning() is not None:
        warnings.warn(report.warning(), BVHFitWarning, stacklevel=2)
    return report.path


def write_bvh_report(motion: Motion, path: str | Path, rotation_order: str | None = None,
                     hierarchy: BVHHierarchy | None = None, unit: str | float | None = None,
                     translated_joints: Sequence[str] | None = None, precision: int = 6,
                     rigid: bool = False, labels_file: bool = True) -> BVHWriteReport:
    """Write a motion as BVH, fitting a rotation to every joint so that forward kinematics reproduces the
    positions, and measure how well it does.

    Layout: the hierarchy the motion was read with (``motion.extras["bvh_hierarchy"]``, which
    `Synthesizer.complete` passes on to its samples) or the one given: every ROOT, JOINT and End Site of it
    (joints the skeleton leaves out, such as Bandai-Namco's static ``joint_Root``, with their recorded channel
    values), its names, order, OFFSETs, channels, rotation orders, unit, up axis and frame time (when the motion
    is at the file's rate). Otherwise one JOINT per skeleton joint with three rotation channels (position channels
    on the root and on ``translated_joints`` only), a zero End Site under every leaf, rest bones along the
    skeleton's offsets with the motion's median bone lengths.

    Each joint's rotation, in its parent's frame, is the one that best turns its rest child bones onto the
    observed ones: a least-squares fit (Kabsch) over two or more child bones; for one, the shortest swing onto
    it, twisted about it only as far as the joints beyond zero-length children ask (none: no twist), so twist
    stays small and continuous. A joint whose children all have zero length (CMU's ``hips`` above its ``*_dup``
    joints) is fitted to the joints beyond them; those children then rotate on their own. Euler angles are
    unwrapped over time. Position channels carry where the joint is (in its parent's frame), so that a file whose
    joints all have them (Bandai-Namco's) reproduces the positions exactly, whatever the rotations; with
    ``rigid=True`` those below the root carry the rest offset instead (a rigid skeleton, as the Bandai-Namco files
    themselves have it, the rotations alone carrying the motion), except on a joint whose bone stretches in the
    motion (by more than half its length, or 5 cm) or that ``translated_joints`` names.

    A BVH skeleton is rigid where a motion need not be: joints that hang from one parent (Bandai-Namco's hips and
    both legs, its chest, neck and shoulders) keep their rest arrangement in the file. `Synthesizer.keep_bones`
    makes every sample a pose of the rigid skeleton (`bones.hold_bone_lengths` with the skeleton's
    offsets: bones at their lengths, sibling sets in their rest arrangement), so its file lands within a
    millimetre of it; what given joints leave (a chain between given joints that did not converge, given joints
    out of the rest arrangement), or any other motion whose bones stretch, the report says, never hidden.

    The motion's labels go to ``<name>.labels.json`` beside the file (BVH has no place for them), which
    :func:`read_bvh` reads back; a stale one is removed when the motion has none.

    Args:
        motion: the motion (metres, Y up).
        path: the ``.bvh`` file to write.
        rotation_order: Euler order of the rotation channels, e.g. ``"ZXY"`` (BVH's most common) or ``"XYZ"``;
            default the hierarchy's per joint, else ``"ZXY"``.
        hierarchy: a layout to reproduce (joint names must match the skeleton); default the motion's, if any.
        unit: units of the file: ``"cm"``, ``"m"``, ``"mm"``, ``"inch"`` or metres per unit; default the
            hierarchy's, else centimetres.
        translated_joints: non-root joints whose translation is written rather than fitted (position channels
            are added to those that have none); default none: only the root, and in a hierarchy the joints that
            have position channels, get them.
        precision: decimals of the written values.
        rigid: position channels below the root carry the rest offsets (see above).
        labels_file: write (or remove) ``<name>.labels.json``; False leaves the folder as it is but the file.
    Returns:
        A `BVHWriteReport`: the path and the fit residual (the largest and mean distance between the file's
        forward kinematics and the positions).
    """
    path = Path(path)
    skeleton = motion.skeleton
    if hierarchy is None:
        candidate = motion.extras.get("bvh_hierarchy")
        if isinstance(candidate, BVHHierarchy) and candidate.joint_names == skeleton.joint_names:
            hierarchy = candidate
    elif hierarchy.joint_names != skeleton.joint_names:
        raise ValueError(f"the hierarchy's joints {hierarchy.joint_names[:4]}... do not match skeleton "
                         f"{skeleton.name!r} ({skeleton.joint_names[:4]}...)")
    if unit is None:
        scale = hierarchy.scale if hierarchy is not None else UNITS["cm"]
    elif isinstance(unit, str):
        if unit not in UNITS:
            raise ValueError(f"unit must be one of {', '.join(UNITS)} or a number, got {unit!r}")
        scale = UNITS[unit]
    else:
        scale = float(unit)
    if not scale > 0:
        raise ValueError(f"unit must be positive metres per file unit, got {unit}")
    if rotation_order is not None:
        rotation_order = rotation_order.upper()
        if sorted(rotation_order) != ["X", "Y", "Z"]:
            raise ValueError(f"rotation order must be a permutation of XYZ, e.g. ZXY, got {rotation_order!r}")
    pos = motion.positions.astype(np.float64)
    lengths = np.median(skeleton.bone_lengths(pos), axis=0)
    stretches = _stretching_joints(motion, lengths)
    forced = np.zeros(skeleton.num_joints, bool)
    if translated_joints is not None:
        forced[[skeleton.index(n) for n in translated_joints]] = True
    frame_time = 1.0 / motion.fps
    if hierarchy is not None:
        if hierarchy.up == "z":  # fit in the file's own axes, so that its OFFSETs stay as they were
            pos = pos @ _Z_UP_TO_Y_UP
        layout = _layout_from_hierarchy(hierarchy, rotation_order, forced)
        for j in layout:
            if j.skel is not None and j.has_position:
                j.free = j.free or bool(stretches[j.skel] or forced[j.skel])
                j.observed = j.free or not rigid
        if hierarchy.frame_time and _fps_from_frame_time(hierarchy.frame_time) == motion.fps:
            frame_time = hierarchy.frame_time
    else:
        layout = _default_layout(skeleton, rotation_order or "ZXY", forced)
        for j in layout:  # rest bones: the skeleton's directions, the motion's median lengths
            if j.skel is not None and j.skel != skeleton.root:
                j.rest = _rest_offset(j.rest, lengths[j.skel], pos[0, j.skel] - pos[0, skeleton.parents[j.skel]])
    for j in layout:
        if j.skel == skeleton.root:
            j.free = True
        j.observed = j.observed or j.free
    values = _fit_channels(layout, pos, scale)
    table = _write_file(path, layout, values, frame_time, scale, precision)
    residual = _residual(layout, table, scale, precision, pos, skeleton)
    side = labels_path(path)
    if labels_file and motion.labels:
        side.write_text(json.dumps(dict(motion.labels), indent=1, sort_keys=True) + "\n", encoding="utf-8")
    elif labels_file and side.is_file():
        side.unlink()
    return BVHWriteReport(path, side if labels_file and motion.labels else None,
                          "hierarchy" if hierarchy is not None else "skeleton", *residual)


def _stretching_joints(motion: Motion, lengths: np.ndarray) -> np.ndarray:
    """(J,) True for joints whose bone length varies by more than half its median (or 5 cm): not bones."""
    all_lengths = motion.skeleton.bone_lengths(motion.positions.astype(np.float64))
    stretch = all_lengths.max(axis=0) - all_lengths.min(axis=0)
    return stretch > np.maximum(0.05, 0.5 * lengths)


def _residual(layout: list["_OutJoint"], table: np.ndarray, scale: float, precision: int, pos: np.ndarray,
              skeleton: Skeleton) -> tuple[float, float, str, int, float]:
    """(max, mean, worst joint, worst frame, bone mismatch) of the written file against ``pos`` (T, J, 3), in
    the file's axes: forward kinematics of the values as written (rounded to ``precision``)."""
    joints = [BVHJoint(j.name, j.parent, tuple(np.round(j.rest / scale, precision)), j.channels, j.end_site)
              for j in layout]
    local_t, local_r = _local_transforms(joints, np.round(table, precision))
    world, _ = _world_transforms(joints, local_t, local_r)
    where = {j.skel: k for k, j in enumerate(layout) if j.skel is not None}
    skel, ks = list(where), list(where.values())
    err = np.linalg.norm(world[:, ks] * scale - pos[:, skel], axis=-1)  # (T, n)
    t, i = np.unravel_index(int(np.argmax(err)), err.shape)
    # the file's rest bones against the motion's bones, where the file holds the bone rigid (its OFFSET)
    moving = skeleton.bone_lengths(pos)
    mismatch = 0.0
    for s, k in where.items():
        p = layout[k].parent
        hangs = p >= 0 and layout[p].skel is not None and layout[p].skel == skeleton.parents[s]
        if hangs and not layout[k].observed:
            mismatch = max(mismatch, float(np.abs(moving[:, s] - np.linalg.norm(layout[k].rest)).max()))
    return float(err.max()), float(err.mean()), skeleton.joint_names[skel[i]], int(t), mismatch


def _rest_offset(direction: np.ndarray, length: float, fallback: np.ndarray) -> np.ndarray:
    """A rest offset along ``direction`` (else along frame 0's bone) with the given length."""
    if length < 1e-9:
        return np.zeros(3)
    d = np.asarray(direction, np.float64)
    if np.linalg.norm(d) < 1e-9:
        d = fallback
    n = np.linalg.norm(d)
    return d / n * length if n > 1e-9 else np.array([0.0, length, 0.0])


def _default_layout(skeleton: Skeleton, order: str, free: np.ndarray) -> list[_OutJoint]:
    """One JOINT per skeleton joint (parents first); a zero End Site under every leaf; position channels on the
    root and on the joints ``free`` marks."""
    rot = tuple(f"{a}rotation" for a in order)
    position = ("Xposition", "Yposition", "Zposition")
    out: list[_OutJoint] = []
    where: dict[int, int] = {}
    children = children_of(skeleton.parents)
    for j in _preorder(skeleton):
        p = skeleton.parents[j]
        chans = position + rot if free[j] or p < 0 else rot
        rest = np.zeros(3) if p < 0 else skeleton.offsets[j].astype(np.float64)
        where[j] = len(out)
        out.append(_OutJoint(skeleton.joint_names[j], where[p] if p >= 0 else -1, j, chans, rest,
                             free=bool(free[j]) or p < 0))
        if not children[j]:
            out.append(_OutJoint(f"{skeleton.joint_names[j]}_end", where[j], None, (), np.zeros(3), True))
    return out


def _preorder(skeleton: Skeleton) -> list[int]:
    """Depth-first order, children in index order: the order BVH nests joints in."""
    children = children_of(skeleton.parents)
    order, stack = [], [skeleton.root]
    while stack:
        j = stack.pop()
        order.append(j)
        stack.extend(reversed(children[j]))
    return order


def _layout_from_hierarchy(h: BVHHierarchy, order: str | None, forced: np.ndarray) -> list[_OutJoint]:
    """The hierarchy's joints, channels and End Sites, with rest offsets in metres in the file's axes; position
    channels added to the skeleton joints ``forced`` marks that have none."""
    skel_of = {hi: k for k, hi in enumerate(h.skeleton_joints)}
    position = ("Xposition", "Yposition", "Zposition")
    out: list[_OutJoint] = []
    for hi, joint in enumerate(h.joints):
        chans = joint.channels
        if order is not None and joint.rotation_order:
            if len(joint.rotation_order) != 3:
                raise ValueError(f"joint {joint.name!r} has {len(joint.rotation_order)} rotation channels; "
                                 "the writer needs 0 or 3")
            chans = tuple(c for c in chans if c.endswith("position")) + tuple(f"{a}rotation" for a in order)
        elif len(joint.rotation_order) not in (0, 3):
            raise ValueError(f"joint {joint.name!r} has {len(joint.rotation_order)} rotation channels; "
                             "the writer needs 0 or 3")
        k = skel_of.get(hi)
        if k is not None and forced[k] and not joint.has_position and not joint.end_site:
            chans = position + chans
        rest = np.asarray(joint.offset, np.float64) * h.scale
        fixed = None
        if hi in h.fixed_channels:  # a static root: constant transform from its recorded channel values
            vals = np.asarray(h.fixed_channels[hi], np.float64)[None, :]
            t, r = _local_transforms([BVHJoint(joint.name, -1, joint.offset, joint.channels)], vals)
            fixed = (t[0, 0] * h.scale, r[0, 0])
        out.append(_OutJoint(joint.name, joint.parent, skel_of.get(hi), chans, rest, joint.end_site, fixed,
                             free=fixed is not None))
    return out


def _fit_channels(layout: list[_OutJoint], pos: np.ndarray, scale: float) -> list[np.ndarray]:
    """Channel values per layout joint, (T, len(channels)) in file units / degrees."""
    T = pos.shape[0]
    world_p = [np.zeros((T, 3))] * len(layout)  # where each joint should be: observed (or constant)
    placed = [np.zeros((T, 3))] * len(layout)  # where the file's forward kinematics puts it
    world_r = [np.broadcast_to(np.eye(3), (T, 3, 3))] * len(layout)
    children: dict[int, list[int]] = {k: [] for k in range(len(layout))}
    for k, j in enumerate(layout):
        if j.parent >= 0:
            children[j.parent].append(k)
    for k, j in enumerate(layout):  # observed positions (or constant ones) of every joint that has them
        if j.fixed is not None:
            world_p[k] = np.broadcast_to(j.fixed[0], (T, 3))
        elif j.skel is not None:
            world_p[k] = pos[:, j.skel]

    def rigid_children(k: int) -> list[int]:
        return [c for c in children[k] if layout[c].skel is not None and not layout[c].free]

    def beyond(c: int) -> list[int]:
        """The first joints with a bone below a zero-length joint c (through chains of zero-length ones), depth
        first in child order; a loop over a stack, so that long chains need no deep recursion."""
        out, stack = [], list(reversed(rigid_children(c)))
        while stack:
            g = stack.pop()
            if np.linalg.norm(layout[g].rest) > 1e-9:
                out.append(g)
            elif not layout[g].end_site:
                stack.extend(reversed(rigid_children(g)))
        return out

    def targets(k: int) -> tuple[list[int], list[int]]:
        """Joints that pin down joint k's rotation: its children with a bone (direct), and the joints beyond
        its zero-length children (indirect: those children rotate on their own, so they only hint)."""
        direct, indirect = [], []
        for c in rigid_children(k):
            if np.linalg.norm(layout[c].rest) > 1e-9:
                direct.append(c)
            elif not layout[c].end_site:
                indirect.extend(beyond(c))
        return direct, indirect

    # Joints in file order, parents first. Each joint's translation comes first (where it is, for the root and
    # joints whose position channels carry it; else its rest offset), which places it; then its rotation, fitted
    # to turn its rest child bones onto the observed children as seen from where it was placed, so that an
    # error does not carry on down the chain.
    values = []
    for k, j in enumerate(layout):
        p = j.parent
        parent_r = world_r[p] if p >= 0 else np.broadcast_to(np.eye(3), (T, 3, 3))
        parent_p = placed[p] if p >= 0 else np.zeros((T, 3))
        if j.fixed is not None or (j.observed and j.skel is not None and j.has_position):
            translation = np.einsum("tji,tj->ti", parent_r, world_p[k] - parent_p) / scale
            placed[k] = world_p[k]
        else:
            translation = np.broadcast_to(j.rest / scale, (T, 3))
            placed[k] = parent_p + np.einsum("tij,j->ti", parent_r, j.rest)
            if j.skel is None:
                world_p[k] = placed[k]
        if j.end_site:
            values.append(np.zeros((T, 0)))
            continue
        if j.fixed is not None:
            local = np.broadcast_to(j.fixed[1], (T, 3, 3))
        elif not any(c.endswith("rotation") for c in j.channels):
            local = np.broadcast_to(np.eye(3), (T, 3, 3))
        else:
            direct, indirect = targets(k)

            def vectors(js: list[int]) -> tuple[np.ndarray, np.ndarray]:
                rest = np.array([layout[c].rest for c in js]).reshape(-1, 3)
                seen = np.stack([world_p[c] - placed[k] for c in js], axis=1) if js else np.zeros((T, 0, 3))
                return rest, np.einsum("tji,tkj->tki", parent_r, seen)  # into the parent's frame

            local = _fit_rotation(*vectors(direct), *vectors(indirect))
        world_r[k] = parent_r @ local
        values.append(_channel_values(j.channels, translation, local))
    return values


def _fit_rotation(rest: np.ndarray, seen: np.ndarray, hint_rest: np.ndarray, hint_seen: np.ndarray) -> np.ndarray:
    """(T, 3, 3) rotations L with ``L @ rest[k] ~ seen[:, k]``.

    Two or more independent directions: least squares (Kabsch). One: the shortest swing onto it, then the twist
    about it that best aligns the hint vectors, if any (else no twist). None: the hints alone, likewise.

    Args:
        rest, hint_rest: (K, 3) rest vectors.
        seen, hint_seen: (T, K, 3) observed vectors in the same (parent) frame.
    """
    T = seen.shape[0]
    if len(rest) == 0:
        if len(hint_rest) == 0:
            return np.broadcast_to(np.eye(3), (T, 3, 3)).copy()
        rest, seen, hint_rest, hint_seen = hint_rest, hint_seen, np.zeros((0, 3)), np.zeros((T, 0, 3))
    if len(rest) > 1:
        unit = rest / np.linalg.norm(rest, axis=1, keepdims=True)
        if np.linalg.matrix_rank(unit, tol=1e-3) >= 2:
            return kabsch(rest, seen)
    longest = int(np.argmax(np.linalg.norm(rest, axis=1)))
    turn = swing(rest[longest], seen[:, longest], sequence=True)
    if len(hint_rest) == 0:
        return turn
    # Twist about the observed bone axis u that best turns the swung hint vectors onto the observed ones.
    u = np.einsum("tij,j->ti", turn, rest[longest] / np.linalg.norm(rest[longest]))
    turned = np.einsum("tij,kj->tki", turn, hint_rest)
    a = turned - np.einsum("tki,ti->tk", turned, u)[..., None] * u[:, None]
    b = hint_seen - np.einsum("tki,ti->tk", hint_seen, u)[..., None] * u[:, None]
    sin = np.einsum("ti,tki->t", u, np.cross(a, b))
    cos = np.einsum("tki,tki->t", a, b)
    angle = np.where(np.hypot(sin, cos) > 1e-12, np.arctan2(sin, cos), 0.0)
    return Rotation.from_rotvec(u * angle[:, None]).as_matrix() @ turn


def _channel_values(channels: Sequence[str], translation: np.ndarray, local: np.ndarray) -> np.ndarray:
    """(T, C) values of a joint's channels from its (T, 3) translation and (T, 3, 3) local rotation."""
    T = translation.shape[0]
    order = "".join(c[0] for c in channels if c.endswith("rotation"))
    angles = np.zeros((T, 0))
    if order:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # gimbal lock: scipy picks one of the equivalent solutions
            angles = Rotation.from_matrix(local).as_euler(order, degrees=True)
        angles = np.unwrap(angles, period=360.0, axis=0)
    out = np.zeros((T, len(channels)))
    r = 0
    for k, c in enumerate(channels):
        if c.endswith("position"):
            out[:, k] = translation[:, "XYZ".index(c[0])]
        else:
            out[:, k] = angles[:, r]
            r += 1
    return out


def _write_file(path: Path, layout: list[_OutJoint], values: list[np.ndarray], frame_time: float, scale: float,
                precision: int) -> np.ndarray:
    """Write the file; returns the (T, C) table of channel values (before rounding)."""
    children: dict[int, list[int]] = {k: [] for k in range(len(layout))}
    for k, j in enumerate(layout):
        if j.parent >= 0:
            children[j.parent].append(k)
    fmt = f"{{:.{precision}f}}"
    out: list[str] = ["HIERARCHY"]

    stack = [(0, 0, False)]  # (joint, depth, its closing brace): depth first without recursion
    while stack:
        k, depth, closing = stack.pop()
        j, pad = layout[k], "\t" * depth
        if closing:
            out.append(f"{pad}}}")
            continue
        offset = " ".join(fmt.format(v) for v in j.rest / scale)
        if j.end_site:
            out.extend([f"{pad}End Site", f"{pad}{{", f"{pad}\tOFFSET {offset}", f"{pad}}}"])
            continue
        out.extend([f"{pad}{'ROOT' if j.parent < 0 else 'JOINT'} {j.name}", f"{pad}{{", f"{pad}\tOFFSET {offset}",
                    f"{pad}\tCHANNELS {len(j.channels)} {' '.join(j.channels)}"])
        stack.append((k, depth, True))
        stack.extend((c, depth + 1, False) for c in reversed(children[k]))
    table = np.concatenate(values, axis=1)
    out += ["MOTION", f"Frames: {table.shape[0]}", f"Frame Time: {frame_time:.10g}"]
    table = np.where(np.abs(table) < 0.5 * 10.0 ** -precision, 0.0, table)  # no "-0.000000"
    body = "\n".join(" ".join(fmt.format(v) for v in row) for row in table)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(out) + "\n" + body + "\n", encoding="utf-8")
    return table
