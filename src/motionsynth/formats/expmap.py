"""Exponential-map text formats of the motion-prediction benchmarks (CMU-Mocap of Li et al., Human3.6M of
Martinez et al.): one frame per line of comma-separated floats, root translation then axis-angle rotations.

Forward kinematics follows the published loaders (row vectors): ``xyz_j = offset_j @ R_parent + xyz_parent``
and ``R_j = R_local_j @ R_parent``. Their output is Y up already; the loaders only reorder axes for plotting.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

from motionsynth.errors import FormatError
from motionsynth.motion import Motion, check_frame_rate
from motionsynth.skeleton import Skeleton



def read_float_table(path: Path, columns: int, with_lines: bool = False) -> np.ndarray:
    """(T, columns) float64 from a comma-separated text file, refusing short rows, junk and NaN by line.

    A UTF-8 byte-order mark (as Windows editors write) is skipped. With ``with_lines``, returns
    ``(table, lines)``: also the 1-based line number of every row.
    """
    rows, linenos = [], []
    with open(path, "r", encoding="utf-8-sig", errors="replace") as f:
        for lineno, line in enumerate(f, start=1):
            line = line.strip()
            if not line:
                continue
            fields = [x for x in line.replace("\t", ",").split(",") if x.strip() != ""]
            if len(fields) != columns:
                raise FormatError(f"{path}: line {lineno} has {len(fields)} values, expected {columns}"
                                  + (" (truncated frame?)" if len(fields) < columns else ""))
            rows.append(fields)
            linenos.append(lineno)
    if not rows:
        raise FormatError(f"{path}: no frames")
    try:  # numpy parses the strings in one go; only a failure needs the slow search for the culprit
        table = np.array(rows, dtype=np.float64)
    except ValueError:
        for lineno, fields in zip(linenos, rows):
            bad = next((x for x in fields if not _is_float(x)), None)
            if bad is not None:
                raise FormatError(f"{path}: line {lineno} holds a non-number {bad.strip()!r}") from None
        raise FormatError(f"{path}: a line holds a value that is not a number") from None
    finite = np.isfinite(table).all(axis=1)
    if not finite.all():
        raise FormatError(f"{path}: line {linenos[int(np.argmin(finite))]} holds NaN or infinite values")
    return (table, linenos) if with_lines else table


def check_finite_positions(path: Path, xyz: np.ndarray, linenos: Sequence[int]) -> np.ndarray:
    """(T, J, 3) positions as float32, or a `FormatError` naming the line of the first frame whose values put a
    joint beyond any finite position (a rotation or translation too large to be a motion)."""
    with np.errstate(over="ignore", invalid="ignore"):
        xyz32 = np.asarray(xyz).astype(np.float32)
    finite = np.isfinite(xyz32).reshape(len(xyz32), -1).all(axis=1)
    if not finite.all():
        row = int(np.argmin(finite))
        raise FormatError(f"{path}: line {linenos[row]}: the values of frame {row} put joints beyond any finite "
                          "position (overflow)")
    return xyz32


def _is_float(x: str) -> bool:
    """Whether numpy reads ``x`` as a float (as the table is parsed; Python's float() takes more, e.g. "1_0")."""
    try:
        np.array([x], dtype=np.float64)
        return True
    except ValueError:
        return False


def expmap_forward_kinematics(rotvecs: np.ndarray, root_position: np.ndarray, offsets: np.ndarray,
                              parents: Sequence[int]) -> np.ndarray:
    """Joint positions from local axis-angle rotations.

    Args:
        rotvecs: (T, J, 3) axis-angle of every joint in its parent's frame (radians).
        root_position: (T, 3) root translation, in the units of ``offsets``.
        offsets: (J, 3) rest offsets from the parent.
        parents: parent index per joint, parents before children.
    Returns:
        (T, J, 3) positions.
    """
    T, J, _ = rotvecs.shape
    with np.errstate(over="ignore", invalid="ignore"):  # readers refuse what overflows, by line
        return _forward_kinematics(rotvecs, root_position, offsets, parents, T, J)


def _forward_kinematics(rotvecs: np.ndarray, root_position: np.ndarray, offsets: np.ndarray,
                        parents: Sequence[int], T: int, J: int) -> np.ndarray:
    local = Rotation.from_rotvec(rotvecs.reshape(-1, 3)).as_matrix().reshape(T, J, 3, 3)
    xyz = np.zeros((T, J, 3))
    rot = np.zeros((T, J, 3, 3))
    for j, p in enumerate(parents):
        if p < 0:
            xyz[:, j] = root_position + offsets[j]
            rot[:, j] = local[:, j]
        else:
            xyz[:, j] = np.einsum("k,tkl->tl", offsets[j], rot[:, p]) + xyz[:, p]
            rot[:, j] = local[:, j] @ rot[:, p]
    return xyz


# ---------------------------------------------------------------------------------------------- CMU-Mocap
#: One CMU length unit (1/0.45 inch) in metres; root translations in the files are in these units.
CMU_UNIT_M = 0.0254 / 0.45
#: The published offsets are CMU units times 70 (the loaders' "roughly millimetre" scale).
CMU_OFFSET_SCALE = 70.0

CMU_PARENTS = (-1, 0, 1, 2, 3, 4, 5, 0, 7, 8, 9, 10, 11, 0, 13, 14, 15, 16, 17, 18, 15, 20, 21, 22, 23, 24, 25,
               23, 27, 15, 29, 30, 31, 32, 33, 34, 32, 36)
# Published forward-kinematics constants of the CMU benchmark files (Li et al. 2018), loader scale (x70).
CMU_OFFSETS_X70 = np.array([
    (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (115.9718, -126.1974, 43.7339), (181.804, -499.5032, 0.0),
    (174.4652, -479.339, 0.0), (13.7928, -37.8952, 150.2067), (0.0, 0.0, 77.8743), (0.0, 0.0, 0.0),
    (-112.749, -126.1974, 43.7332), (-181.6514, -499.0839, 0.0), (-172.746, -474.6168, 0.0),
    (-16.1168, -44.2806, 149.3576), (0.0, 0.0, 78.0983), (0.0, 0.0, 0.0), (1.3727, 143.815, -9.8784),
    (0.7147, 144.5052, -4.1447), (0.0, 0.0, 0.0), (0.4991, 109.6977, 10.4776), (2.4003, 109.2287, -7.0042),
    (0.9135, 113.792, -3.6855), (0.0, 0.0, 0.0), (247.9435, 63.3052, -12.1548), (340.5591, 0.0, 0.0),
    (234.8878, 0.0, 0.0), (0.0, 0.0, 0.0), (46.2819, 0.0, 0.0), (37.3142, 0.0, 0.0), (0.0, 0.0, 0.0),
    (37.884, 0.0, 37.884), (0.0, 0.0, 0.0), (-244.8614, 53.1958, -22.8312), (-351.8543, 0.0, 0.0),
    (-235.5017, 0.0, 0.0), (0.0, 0.0, 0.0), (-51.1287, 0.0, 0.0), (-41.2209, 0.0, 0.0), (0.0, 0.0, 0.0),
    (-41.8502, 0.0, 41.8502),
])
# Names follow the CMU ASF bones; "_site" joints sit at the end of the bone named, "_dup" ones duplicate
# their parent's position (zero offset), as the benchmark's 38-joint layout has them.
CMU_JOINT_NAMES = (
    "hips", "lhipjoint_dup", "lhip", "lknee", "lankle", "lfoot", "ltoe_site",
    "rhipjoint_dup", "rhip", "rknee", "rankle", "rfoot", "rtoe_site",
    "lowerback_dup", "spine", "thorax", "neck_dup", "lowerneck", "upperneck", "head_site",
    "lclavicle_dup", "lshoulder", "lelbow", "lwrist", "lwrist_dup", "lhand", "lfingers_site", "lthumb_dup",
    "lthumb_site",
    "rclavicle_dup", "rshoulder", "relbow", "rwrist", "rwrist_dup", "rhand", "rfingers_site", "rthumb_dup",
    "rthumb_site",
)
_CMU_PARTS = {
    "left_leg": (1, 2, 3, 4, 5, 6),
    "right_leg": (7, 8, 9, 10, 11, 12),
    "torso": (0, 13, 14, 15, 16, 20, 29),
    "head": (17, 18, 19),
    "left_arm": (21, 22, 23, 24, 25, 26, 27, 28),
    "right_arm": (30, 31, 32, 33, 34, 35, 36, 37),
}
_CMU_PARTS["upper_body"] = tuple(sorted((13, 14, 15, 16, 20, 29) + _CMU_PARTS["head"] + _CMU_PARTS["left_arm"]
                                        + _CMU_PARTS["right_arm"]))
_CMU_PARTS["lower_body"] = tuple(sorted((0,) + _CMU_PARTS["left_leg"] + _CMU_PARTS["right_leg"]))

CMU_SKELETON = Skeleton("cmu38", CMU_JOINT_NAMES, CMU_PARENTS,
                        CMU_OFFSETS_X70 / CMU_OFFSET_SCALE * CMU_UNIT_M, _CMU_PARTS)
#: Native rate of the CMU benchmark files (see ../shared/data/README.md); the loaders take every 2nd frame.
CMU_FPS = 120.0
CMU_ACTIONS = ("basketball", "basketball_signal", "directing_traffic", "jumping", "running", "soccer", "walking",
               "washwindow", "walking_extra")


def read_cmu_expmap(path: str | Path, action: str | None = None, fps: float = CMU_FPS) -> Motion:
    """Read one CMU-Mocap benchmark file (117 floats a frame, 38 joints) into metres, Y up.

    The action defaults to the name of the folder the file sits in (``train/walking/walking_1.txt``).
    """
    path = Path(path)
    fps = check_frame_rate(fps, f"{path}: fps", FormatError)
    table, linenos = read_float_table(path, 3 + 3 * len(CMU_PARENTS), with_lines=True)
    root = table[:, 0:3] * CMU_UNIT_M
    rotvecs = table[:, 3:].reshape(len(table), len(CMU_PARENTS), 3)
    xyz = expmap_forward_kinematics(rotvecs, root, CMU_SKELETON.offsets.astype(np.float64), CMU_PARENTS)
    xyz = check_finite_positions(path, xyz, linenos)
    action = action if action is not None else path.parent.name
    return Motion(xyz, CMU_SKELETON, fps, labels={"action": action} if action else {},
                  source=str(path), format="cmu-expmap")
