"""BVH writing: `write_bvh` / `write_bvh_report` (the options, the fit on `bvh_fit`, the file, the labels beside
it) and `BVHWriteReport`. The conventions are `motionsynth.formats.bvh`'s."""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from motionsynth.formats.bvh_fit import (OutJoint, default_layout, fit_channels, fit_residual, layout_from_hierarchy,
                                         rest_offset, stretching_joints)
from motionsynth.formats.bvh_read import UNITS, Z_UP_TO_Y_UP, BVHHierarchy, fps_from_frame_time, labels_path
from motionsynth.motion import Motion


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
    hierarchy = _hierarchy_for(motion, hierarchy)
    scale = _file_scale(unit, hierarchy)
    if rotation_order is not None:
        rotation_order = rotation_order.upper()
        if sorted(rotation_order) != ["X", "Y", "Z"]:
            raise ValueError(f"rotation order must be a permutation of XYZ, e.g. ZXY, got {rotation_order!r}")
    pos, layout, frame_time = _plan(motion, hierarchy, rotation_order, translated_joints, rigid)
    values = fit_channels(layout, pos, scale)
    table = _write_file(path, layout, values, frame_time, scale, precision)
    residual = fit_residual(layout, table, scale, precision, pos, motion.skeleton)
    side = _write_labels(path, motion, labels_file)
    return BVHWriteReport(path, side, "hierarchy" if hierarchy is not None else "skeleton", *residual)


def _hierarchy_for(motion: Motion, hierarchy: BVHHierarchy | None) -> BVHHierarchy | None:
    """The layout to write on: the one given (its joints must be the skeleton's), else the motion's, if any."""
    skeleton = motion.skeleton
    if hierarchy is None:
        candidate = motion.extras.get("bvh_hierarchy")
        if isinstance(candidate, BVHHierarchy) and candidate.joint_names == skeleton.joint_names:
            hierarchy = candidate
    elif hierarchy.joint_names != skeleton.joint_names:
        raise ValueError(f"the hierarchy's joints {hierarchy.joint_names[:4]}... do not match skeleton "
                         f"{skeleton.name!r} ({skeleton.joint_names[:4]}...)")
    return hierarchy


def _file_scale(unit: str | float | None, hierarchy: BVHHierarchy | None) -> float:
    """Metres per file unit: ``unit``'s (a name of `UNITS` or a number), else the hierarchy's, else centimetres."""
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
    return scale


def _plan(motion: Motion, hierarchy: BVHHierarchy | None, rotation_order: str | None,
          translated_joints: Sequence[str] | None, rigid: bool) -> tuple[np.ndarray, list[OutJoint], float]:
    """What `write_bvh_report` fits and writes: the (T, J, 3) positions in the file's axes, the layout (which
    joints get their translation written, which are fitted) and the frame time."""
    skeleton = motion.skeleton
    pos = motion.positions.astype(np.float64)
    lengths = np.median(skeleton.bone_lengths(pos), axis=0)
    stretches = stretching_joints(motion, lengths)
    forced = np.zeros(skeleton.num_joints, bool)
    if translated_joints is not None:
        forced[[skeleton.index(n) for n in translated_joints]] = True
    frame_time = 1.0 / motion.fps
    if hierarchy is not None:
        if hierarchy.up == "z":  # fit in the file's own axes, so that its OFFSETs stay as they were
            pos = pos @ Z_UP_TO_Y_UP
        layout = layout_from_hierarchy(hierarchy, rotation_order, forced)
        for j in layout:
            if j.skel is not None and j.has_position:
                j.free = j.free or bool(stretches[j.skel] or forced[j.skel])
                j.observed = j.free or not rigid
        if hierarchy.frame_time and fps_from_frame_time(hierarchy.frame_time) == motion.fps:
            frame_time = hierarchy.frame_time
    else:
        layout = default_layout(skeleton, rotation_order or "ZXY", forced)
        for j in layout:  # rest bones: the skeleton's directions, the motion's median lengths
            if j.skel is not None and j.skel != skeleton.root:
                j.rest = rest_offset(j.rest, lengths[j.skel], pos[0, j.skel] - pos[0, skeleton.parents[j.skel]])
    for j in layout:
        if j.skel == skeleton.root:
            j.free = True
        j.observed = j.observed or j.free
    return pos, layout, frame_time


def _write_labels(path: Path, motion: Motion, labels_file: bool) -> Path | None:
    """``<name>.labels.json`` beside ``path`` with the motion's labels (a stale one removed when it has none);
    the file written, or None."""
    side = labels_path(path)
    if labels_file and motion.labels:
        side.write_text(json.dumps(dict(motion.labels), indent=1, sort_keys=True) + "\n", encoding="utf-8")
    elif labels_file and side.is_file():
        side.unlink()
    return side if labels_file and motion.labels else None


def _write_file(path: Path, layout: list[OutJoint], values: list[np.ndarray], frame_time: float, scale: float,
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
