"""BVH reading: the hierarchy (`BVHJoint`, `BVHHierarchy`), its parser and the motion lines, forward
kinematics of the channels, units, up axis, the skeleton and the labels file. The conventions are
`motionsynth.formats.bvh`'s."""

from __future__ import annotations

import hashlib
import json
import re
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
from motionsynth.motion import MAX_FPS, MIN_FPS, Motion
from motionsynth.skeleton import MAX_DEPTH, MAX_JOINTS, Skeleton, derive_parts

#: Metres per file unit, by name.
UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "inch": 0.0254}
_CHANNELS = {c.lower(): c for c in ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")}
# (x, y, z) of a right-handed Z-up file -> (x, z, -y): right-handed, Y up.
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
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
        return np.asarray(v, np.float64) @ Z_UP_TO_Y_UP.T if self.up == "z" else np.asarray(v, np.float64)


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
    joints = _HierarchyParser(path, lines[:motion_line], limits).parse()
    channels, frame_time, frame_lines = _parse_motion(path, lines, motion_line,
                                                      sum(len(j.channels) for j in joints))

    with np.errstate(over="ignore", invalid="ignore"):  # overflow is refused below, by line
        local_t, local_r = local_transforms(joints, channels)
        world_p, _ = world_transforms(joints, local_t, local_r)  # (T, H, 3) file units and axes

    static_root = not keep_static_root and _is_static_root(joints, channels)
    include = [h for h, j in enumerate(joints)
               if not (j.end_site and not np.any(j.offset)) and not (static_root and h == 0)]
    if up == "z":
        world_p = world_p @ Z_UP_TO_Y_UP.T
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
    fps = fps_from_frame_time(frame_time)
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


@dataclass
class _Block:
    """A ROOT, JOINT or End Site block still open, and what it has read so far."""

    name: str
    parent: int  # index into the joints read
    opened_at: int  # its line
    end_site: bool
    index: int  # its entry in the joints read
    offset: list[float] | None = None
    channels: tuple[str, ...] | None = None


class _HierarchyParser:
    """ROOT/JOINT/End Site entries in file order, from the lines before MOTION (`parse`).

    The blocks still open are a stack, innermost last, and the parser a loop over it, not a recursion, so a
    hierarchy nested thousands deep parses like any other."""

    def __init__(self, path: Path, lines: Sequence[str], limits: _HierarchyLimits):
        self.path, self.limits = path, limits
        self.stream = _TokenStream(lines)
        self.joints: list[BVHJoint] = []
        self.opened_lines: list[int] = []  # the line that opens each entry of `joints`
        self.stack: list[_Block] = []
        self.num_channels = 0

    def parse(self) -> list[BVHJoint]:
        """The joints, parents before children; raises FormatError (SizeLimitError past a limit)."""
        tok, no = self.take("HIERARCHY")
        if tok.upper() != "HIERARCHY":
            raise self.err(f"a BVH file starts with HIERARCHY, found {tok!r}", no)
        tok, no = self.take("ROOT")
        if tok.upper() != "ROOT":
            raise self.err(f"expected ROOT, found {tok!r}", no)
        root_name = " ".join(self.rest_of_line(no))
        if not root_name:
            raise self.err("ROOT without a name", no)
        self.open_block(root_name, -1, no)
        while self.stack:
            self.step(self.stack[-1])
        if (token := self.stream.peek()) is not None:
            tok, no = token
            if tok == "}":
                raise self.err("one '}' too many after the ROOT's block", no)
            raise self.err(f"unexpected {tok!r} after the ROOT's block (one ROOT per file)", no)
        self.check_names()
        return self.joints

    def err(self, msg: str, lineno: int) -> FormatError:
        return FormatError(f"{self.path}: line {lineno}: {msg}")

    def take(self, what: str) -> tuple[str, int]:
        """The next token and its line; ``what`` names what was expected where the file ends."""
        token = self.stream.take()
        if token is None:
            raise self.err(f"file ends inside the hierarchy; expected {what}", self.stream.last_line)
        return token

    def rest_of_line(self, lineno: int) -> list[str]:
        """The tokens left on line ``lineno`` up to a ``{`` (a name may hold spaces)."""
        out = []
        while (token := self.stream.peek()) is not None and token[1] == lineno and token[0] != "{":
            out.append(token[0])
            self.stream.take()
        return out

    def floats(self, n: int, what: str, lineno: int) -> list[float]:
        vals = []
        for _ in range(n):
            tok, no = self.take(what)
            try:
                v = float(tok)
            except ValueError:
                raise self.err(f"{what} needs {n} numbers, found {tok!r}", no) from None
            if not np.isfinite(v):
                raise self.err(f"{what} holds a non-finite value {tok!r}", no)
            vals.append(v)
        return vals

    def open_block(self, name: str, parent: int, opened_at: int, end_site: bool = False) -> None:
        tok, no = self.take("'{'")
        if tok != "{":
            raise self.err(f"expected '{{' to open {name!r}, found {tok!r}", no)
        limits = self.limits
        if len(self.joints) >= limits.max_joints:
            raise SizeLimitError(self.path, f"line {opened_at}: the hierarchy has over {limits.max_joints} joints "
                                            "(ROOT, JOINT and End Site entries)", "max_joints", limits.max_joints)
        if len(self.stack) >= limits.max_depth:
            raise SizeLimitError(self.path, f"line {opened_at}: the hierarchy nests deeper than "
                                            f"{limits.max_depth} levels", "max_depth", limits.max_depth)
        self.stack.append(_Block(name, parent, opened_at, end_site, len(self.joints)))
        self.opened_lines.append(opened_at)
        self.joints.append(BVHJoint(name, parent, (0.0, 0.0, 0.0), (), end_site))

    def close_block(self, b: _Block) -> None:
        if b.offset is None:
            raise self.err(f"{'End Site of ' + b.name[:-4] if b.end_site else repr(b.name)} has no OFFSET",
                           b.opened_at)
        if b.channels is None and not b.end_site:
            raise self.err(f"joint {b.name!r} has no CHANNELS line", b.opened_at)
        self.joints[b.index] = BVHJoint(b.name, b.parent, tuple(b.offset), b.channels or (), b.end_site)

    def step(self, b: _Block) -> None:
        """One entry of the innermost open block ``b``: its closing brace, OFFSET, CHANNELS or a child."""
        name, end_site = b.name, b.end_site
        if self.stream.peek() is None:
            raise self.err(f"missing '}}' closing {name!r} (opened at line {b.opened_at})", self.stream.last_line)
        tok, no = self.take("'}'")
        key = tok.upper()
        if tok == "}":
            self.stack.pop()
            self.close_block(b)
        elif key == "OFFSET":
            if b.offset is not None:
                raise self.err(f"a second OFFSET in {'End Site of ' if end_site else ''}{name!r}", no)
            b.offset = self.floats(3, "OFFSET", no)
        elif key == "CHANNELS" and not end_site:
            if b.channels is not None:
                raise self.err(f"a second CHANNELS line in {name!r}", no)
            b.channels = self.channels(name)
        elif key == "JOINT" and not end_site:
            child = " ".join(self.rest_of_line(no))
            if not child:
                raise self.err("JOINT without a name", no)
            self.open_block(child, b.index, no)
        elif key == "END" and not end_site:
            site, sno = self.take("'Site'")
            if site.upper() != "SITE":
                raise self.err(f"expected 'End Site', found 'End {site}'", sno)
            self.open_block(f"{name}_end", b.index, no, end_site=True)
        elif key in ("ROOT", "MOTION", "HIERARCHY"):
            raise self.err(f"unexpected {tok!r} inside {name!r}: a '}}' is missing before it", no)
        else:
            raise self.err(f"unexpected {tok!r} in {'End Site of ' if end_site else ''}{name!r}", no)

    def channels(self, name: str) -> tuple[str, ...]:
        """The rest of joint ``name``'s CHANNELS line: a count, then that many channel names."""
        ntok, nno = self.take("a channel count")
        try:
            n = int(ntok)
        except ValueError:
            raise self.err(f"CHANNELS needs a count, found {ntok!r}", nno) from None
        if not 0 <= n <= len(_CHANNELS):
            raise self.err(f"CHANNELS count must be 0 to {len(_CHANNELS)}, found {n}", nno)
        names = []
        for _ in range(n):
            ctok, cno = self.take("a channel name")
            canonical = _CHANNELS.get(ctok.lower())
            if canonical is None:
                raise self.err(f"unknown channel {ctok!r} (known: {', '.join(_CHANNELS.values())})", cno)
            names.append(canonical)
        if len(set(names)) != len(names):
            raise self.err(f"joint {name!r} lists a channel twice: {' '.join(names)}", nno)
        self.num_channels += n
        if self.num_channels > self.limits.max_channels:
            raise SizeLimitError(self.path, f"line {nno}: the hierarchy has over {self.limits.max_channels} "
                                            "channels", "max_channels", self.limits.max_channels)
        return tuple(names)

    def check_names(self) -> None:
        """Joint names are unique: the first name that occurs twice is reported at its second block."""
        counts = Counter(j.name for j in self.joints)
        dup = sorted(n for n, c in counts.items() if c > 1)
        if dup:
            first: dict[str, int] = {}
            second = next(h for h, j in enumerate(self.joints) if first.setdefault(j.name, h) != h)
            raise FormatError(f"{self.path}: line {self.opened_lines[second]}: joint names occur twice: "
                              f"{', '.join(dup)}")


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


def local_transforms(joints: Sequence[BVHJoint], channels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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


def world_transforms(joints: Sequence[BVHJoint], trans: np.ndarray, rots: np.ndarray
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


def fps_from_frame_time(frame_time: float) -> float:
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
            off = Z_UP_TO_Y_UP @ off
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
