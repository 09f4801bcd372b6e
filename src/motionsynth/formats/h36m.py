"""The Human3.6M exponential-map text format of the motion-prediction benchmarks (Martinez et al., CVPR 2017,
and every loader since): one frame per line, 99 comma-separated floats at 50 Hz.

Layout of a frame: ``[0:3]`` root translation (millimetres), then 32 axis-angle rotations, joint ``j`` at
``[3 + 3j : 6 + 3j]`` (the root's rotation first, at ``[3:6]``). This is the published ``expmapInd`` of the
Martinez loader; its root translation is the ``posInd`` of the Matlab ``exp2xyz.m`` it was ported from. Only the
root is translated: the Python port of Martinez indexes positions with ``rotInd`` and so adds a few millimetres
of rotation values to other bones; later loaders (Mao et al.) use the root translation alone, as we do.

**The root's six numbers are per-frame changes, not an absolute pose.** Every file's first frame is exactly zero;
``[0:3]`` is the root's step since the previous frame expressed in the body's own frame (in ``walking_1`` its
forward component stays at +13 to +18 mm a frame while the subject walks back and forth across the room) and
``[3:6]`` the root's rotation since the previous frame. Martinez et al.'s ``revert_coordinate_space``
(``src/forward_kinematics.py`` of una-dinosauria/human-motion-prediction, ported from Jain et al.'s
``revertCoordinateSpace.m``) accumulates them into a trajectory, and so does :func:`h36m_root_trajectory`: with
``R_prev = I`` and ``T_prev = 0`` before the first frame, for every frame ``t``

    ``R_t = expmap(r_t) @ R_prev``,  ``T_t = T_prev + R_prev^T @ d_t``,  then ``R_prev, T_prev = R_t, T_t``

(``r_t`` = ``[3:6]``, ``d_t`` = ``[0:3]``; matrices act on row vectors as in the loaders' forward kinematics, so
``R_prev^T @ d_t`` is the step turned from the body's frame of the previous frame into the world). ``R_t`` and
``T_t`` are the root's rotation and position in forward kinematics. A constant step ``s`` along the body's
forward axis (+Z) with a constant turn ``a`` about the vertical traces a circle of radius ``s / (2 sin(a / 2))``.
The prediction protocols (Mao et al., HisRepItself, siMLPe) zero the six numbers instead ("global translation and
rotation removed"): ``root="zero"`` reads a file their way.

Forward kinematics uses the published parents and bone offsets (mm) with the row-vector rule of the loaders
(``xyz_j = offset_j @ R_parent + xyz_parent``, see :func:`~motionsynth.formats.expmap.expmap_forward_kinematics`).
The rest pose has Y up (legs along -Y, spine along +Y, toes along +Z); the loaders swap Y and Z only to plot.

The dataset itself cannot be redistributed: :func:`read_h36m_dir` reads a user's copy laid out as published,
``<root>/S1/walking_1.txt``.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Iterable

import numpy as np

from scipy.spatial.transform import Rotation

from motionsynth.formats.expmap import (FormatError, check_finite_positions, expmap_forward_kinematics,
                                        read_float_table)
from motionsynth.motion import Motion, check_frame_rate
from motionsynth.skeleton import Skeleton

H36M_FPS = 50.0
H36M_COLUMNS = 99
H36M_SUBJECTS = ("S1", "S5", "S6", "S7", "S8", "S9", "S11")
H36M_ACTIONS = ("walking", "eating", "smoking", "discussion", "directions", "greeting", "phoning", "posing",
                "purchases", "sitting", "sittingdown", "takingphoto", "waiting", "walkingdog", "walkingtogether")

H36M_PARENTS = (-1, 0, 1, 2, 3, 4, 0, 6, 7, 8, 9, 0, 11, 12, 13, 14, 12, 16, 17, 18, 19, 20, 19, 22, 12, 24, 25,
                26, 27, 28, 27, 30)
#: Published rest offsets from the parent, millimetres.
H36M_OFFSETS_MM = np.array([
    (0.0, 0.0, 0.0), (-132.948591, 0.0, 0.0), (0.0, -442.894612, 0.0), (0.0, -454.206447, 0.0),
    (0.0, 0.0, 162.767078), (0.0, 0.0, 74.999437), (132.948826, 0.0, 0.0), (0.0, -442.894413, 0.0),
    (0.0, -454.20659, 0.0), (0.0, 0.0, 162.767426), (0.0, 0.0, 74.999948), (0.0, 0.1, 0.0),
    (0.0, 233.383263, 0.0), (0.0, 257.077681, 0.0), (0.0, 121.134938, 0.0), (0.0, 115.002227, 0.0),
    (0.0, 257.077681, 0.0), (0.0, 151.034226, 0.0), (0.0, 278.882773, 0.0), (0.0, 251.733451, 0.0),
    (0.0, 0.0, 0.0), (0.0, 0.0, 99.999627), (0.0, 100.000188, 0.0), (0.0, 0.0, 0.0),
    (0.0, 257.077681, 0.0), (0.0, 151.031437, 0.0), (0.0, 278.892924, 0.0), (0.0, 251.72868, 0.0),
    (0.0, 0.0, 0.0), (0.0, 0.0, 99.999888), (0.0, 137.499922, 0.0), (0.0, 0.0, 0.0),
])
# The dataset's own joint names, "Site" entries named after the joint they end.
H36M_JOINT_NAMES = (
    "Hips", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "RightToeBase_site",
    "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "LeftToeBase_site",
    "Spine", "Spine1", "Neck", "Head", "Head_site",
    "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftHandThumb", "LeftHandThumb_site", "L_Wrist_End",
    "L_Wrist_End_site",
    "RightShoulder", "RightArm", "RightForeArm", "RightHand", "RightHandThumb", "RightHandThumb_site",
    "R_Wrist_End", "R_Wrist_End_site",
)
# As for CMU, the shoulder joints that sit on the neck base (LeftShoulder/RightShoulder: the start of the
# clavicle) count as torso; the arm starts at LeftArm/RightArm.
_H36M_PARTS = {
    "right_leg": (1, 2, 3, 4, 5),
    "left_leg": (6, 7, 8, 9, 10),
    "torso": (0, 11, 12, 16, 24),
    "head": (13, 14, 15),
    "left_arm": (17, 18, 19, 20, 21, 22, 23),
    "right_arm": (25, 26, 27, 28, 29, 30, 31),
}
_H36M_PARTS["upper_body"] = tuple(sorted((11, 12, 16, 24) + _H36M_PARTS["head"] + _H36M_PARTS["left_arm"]
                                         + _H36M_PARTS["right_arm"]))
_H36M_PARTS["lower_body"] = tuple(sorted((0,) + _H36M_PARTS["left_leg"] + _H36M_PARTS["right_leg"]))

H36M_SKELETON = Skeleton("h36m32", H36M_JOINT_NAMES, H36M_PARENTS, H36M_OFFSETS_MM / 1000.0, _H36M_PARTS)


#: How a reader treats the root's six numbers: accumulated into a trajectory, or zeroed as the prediction protocols.
H36M_ROOT_MODES = ("trajectory", "zero")


def h36m_root_trajectory(table: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The root's rotation and position at every frame from the per-frame changes in columns 0:6 (the rule of
    Martinez et al.'s ``revert_coordinate_space``, module docstring).

    Returns:
        ``(rotations, positions)``: (T, 3, 3) rotation matrices (row-vector convention of the loaders) and (T, 3)
        positions in the units of the file (mm).
    """
    table = np.asarray(table, np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        steps = Rotation.from_rotvec(table[:, 3:6]).as_matrix()
    rotations = np.empty((len(table), 3, 3))
    positions = np.empty((len(table), 3))
    r_prev, t_prev = np.eye(3), np.zeros(3)
    with np.errstate(over="ignore", invalid="ignore"):
        for t in range(len(table)):
            r_now = steps[t] @ r_prev
            t_now = t_prev + r_prev.T @ table[t, 0:3]
            rotations[t], positions[t] = r_now, t_now
            r_prev, t_prev = r_now, t_now
    return rotations, positions


def h36m_forward_kinematics(table: np.ndarray, root: str = "trajectory") -> np.ndarray:
    """(T, 32, 3) joint positions in metres from (T, 99) frames of the exp-map format.

    ``root="trajectory"`` accumulates the root's per-frame changes (:func:`h36m_root_trajectory`);
    ``root="zero"`` zeroes them (columns 0:6), as the prediction protocols' loaders do.
    """
    table = np.asarray(table, np.float64)
    if table.ndim != 2 or table.shape[1] != H36M_COLUMNS:
        raise ValueError(f"H3.6M frames have shape (T, {H36M_COLUMNS}), got {table.shape}")
    if root not in H36M_ROOT_MODES:
        raise ValueError(f"root must be one of {', '.join(H36M_ROOT_MODES)}, got {root!r}")
    rotvecs = table[:, 3:].reshape(len(table), len(H36M_PARENTS), 3).copy()
    if root == "zero":
        rotvecs[:, 0] = 0.0
        translation = np.zeros((len(table), 3))
    else:
        rotations, translation = h36m_root_trajectory(table)
        finite = np.isfinite(rotations).all(axis=(1, 2))
        rotvecs[:, 0] = np.inf  # where the changes overflowed; the readers name the first such frame
        if finite.any():
            rotvecs[finite, 0] = Rotation.from_matrix(rotations[finite]).as_rotvec()
    xyz_mm = expmap_forward_kinematics(rotvecs, translation, H36M_OFFSETS_MM, H36M_PARENTS)
    with np.errstate(over="ignore", invalid="ignore"):
        return xyz_mm / 1000.0


def read_h36m(path: str | Path, action: str | None = None, subject: str | None = None,
              fps: float = H36M_FPS, root: str = "trajectory") -> Motion:
    """Read one Human3.6M exp-map file (99 floats a frame) into metres, Y up, at 50 Hz.

    The action defaults to the file name without its take number (``walking_1.txt`` -> ``walking``), the
    subject to the folder name when it looks like one (``S1``). ``root="trajectory"`` (default) accumulates the
    root's per-frame changes into its path (module docstring); ``root="zero"`` drops them, as the prediction
    protocols do.
    """
    path = Path(path)
    fps = check_frame_rate(fps, f"{path}: fps", FormatError)
    if root not in H36M_ROOT_MODES:
        raise FormatError(f"{path}: root must be one of {', '.join(H36M_ROOT_MODES)}, got {root!r}")
    table, linenos = read_float_table(path, H36M_COLUMNS, with_lines=True)
    xyz = check_finite_positions(path, h36m_forward_kinematics(table, root), linenos)
    labels = {}
    action = action if action is not None else re.sub(r"_\d+$", "", path.stem)
    if action:
        labels["action"] = action
    subject = subject if subject is not None else (path.parent.name if re.fullmatch(r"S\d+", path.parent.name)
                                                   else None)
    if subject:
        labels["subject"] = subject
    return Motion(xyz, H36M_SKELETON, fps, labels=labels, source=str(path), format="h36m-expmap")


def read_h36m_dir(root: str | Path, subjects: Iterable[str] | None = None,
                  actions: Iterable[str] | None = None, root_mode: str = "trajectory") -> list[Motion]:
    """Every ``<root>/<subject>/<action>_<take>.txt`` of a Human3.6M exp-map copy, with action and subject labels.

    Args:
        root: the folder holding ``S1/``, ``S5/`` ... ``S11/``.
        subjects: subjects to read (default all seven of the benchmark: S1, S5-S9, S11).
        actions: actions to read (default the 15 of the benchmark).
        root_mode: ``"trajectory"`` or ``"zero"``, the ``root`` of :func:`read_h36m`.
    Raises:
        FormatError: a subject folder is missing, or no file matched (the message says what was looked for).
    """
    root = Path(root).expanduser()
    subjects = tuple(subjects) if subjects is not None else H36M_SUBJECTS
    actions = tuple(a.lower() for a in actions) if actions is not None else H36M_ACTIONS
    if not root.is_dir():
        raise FormatError(f"{root}: not a folder (expected the Human3.6M exp-map copy with S1/, S5/, ... inside)")
    missing = [s for s in subjects if not (root / s).is_dir()]
    if missing:
        raise FormatError(f"{root}: no folder for subject(s) {', '.join(missing)}; it holds "
                          f"{', '.join(sorted(p.name for p in root.iterdir() if p.is_dir())) or 'nothing'}")
    motions = []
    for subject in subjects:
        for f in sorted((root / subject).glob("*.txt")):
            action = re.sub(r"_\d+$", "", f.stem).lower()
            if action in actions:
                motions.append(read_h36m(f, action=action, subject=subject, root=root_mode))
    if not motions:
        raise FormatError(f"{root}: no <action>_<take>.txt files of actions {', '.join(actions)} for subjects "
                          f"{', '.join(subjects)}")
    return motions
