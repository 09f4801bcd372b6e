"""Human3.6M exp-map reader: forward kinematics against positions worked out by hand from the published offsets.

No Human3.6M data may be shipped, so every file here is written by the test in the published format.
"""

import numpy as np
import pytest

from motionsynth.formats import FormatError, load
from motionsynth.formats.h36m import (H36M_ACTIONS, H36M_SKELETON, H36M_SUBJECTS, read_h36m, read_h36m_dir)
from motionsynth.skeleton import BODY_PARTS


def write_frames(path, frames):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(",".join(f"{v:.9f}" for v in f) for f in frames) + "\n")
    return path


def frame(root=(0.0, 0.0, 0.0), **rotations):
    """99 floats: root translation (mm), then 32 axis-angle rotations; rotations={joint_index: rotvec}."""
    f = np.zeros(99)
    f[0:3] = root
    for key, rotvec in rotations.items():
        j = int(key[1:])
        f[3 + 3 * j: 6 + 3 * j] = rotvec
    return f


def test_zero_rotations_give_the_rest_pose(tmp_path):
    m = read_h36m(write_frames(tmp_path / "S1" / "walking_1.txt", [frame(root=(100.0, 900.0, 50.0))]))
    p = m.positions[0] * 1000.0  # back to mm for hand arithmetic
    name = H36M_SKELETON.index
    np.testing.assert_allclose(p[0], [100, 900, 50], atol=1e-3)
    np.testing.assert_allclose(p[name("RightUpLeg")], [100 - 132.948591, 900, 50], atol=1e-3)
    np.testing.assert_allclose(p[name("RightLeg")], [-32.948591, 900 - 442.894612, 50], atol=1e-3)
    np.testing.assert_allclose(p[name("RightFoot")], [-32.948591, 457.105388 - 454.206447, 50], atol=1e-3)
    np.testing.assert_allclose(p[name("RightToeBase")], [-32.948591, 2.898941, 50 + 162.767078], atol=1e-3)
    np.testing.assert_allclose(p[name("LeftUpLeg")], [100 + 132.948826, 900, 50], atol=1e-3)
    # Head: Spine 0.1 + Spine1 233.383263 + Neck 257.077681 + Head 121.134938 above the hips
    np.testing.assert_allclose(p[name("Head")], [100, 900 + 0.1 + 233.383263 + 257.077681 + 121.134938, 50],
                               atol=1e-3)
    # In the rest pose the arms point straight up from the neck base:
    # LeftShoulder 257.077681 + LeftArm 151.034226 + LeftForeArm 278.882773 + LeftHand 251.733451
    np.testing.assert_allclose(p[name("LeftHand")], [100, 900 + 0.1 + 233.383263 + 257.077681 + 151.034226
                                                     + 278.882773 + 251.733451, 50], atol=1e-3)
    assert m.fps == 50.0 and m.labels == {"action": "walking", "subject": "S1"}
    assert m.skeleton.num_joints == 32


def test_a_right_angle_at_the_knee_moves_ankle_and_toe(tmp_path):
    # 90 degrees about x at RightLeg (joint 2, columns 9:12). Loader convention (row vectors):
    # ankle = knee + offset_3 @ Rx(90) = knee + (0, -454.206447, 0) @ [[1,0,0],[0,0,-1],[0,1,0]]
    #       = knee + (0, 0, 454.206447)
    # toe = ankle + offset_4 @ Rx(90) = ankle + (0, 0, 162.767078) @ Rx(90) = ankle + (0, 162.767078, 0)
    path = write_frames(tmp_path / "knee.txt", [frame(), frame(j2=(np.pi / 2, 0.0, 0.0))])
    p = read_h36m(path).positions * 1000.0
    knee = np.array([-132.948591, -442.894612, 0.0])
    np.testing.assert_allclose(p[1, 2], knee, atol=1e-3)
    np.testing.assert_allclose(p[1, 3], knee + [0, 0, 454.206447], atol=1e-3)
    np.testing.assert_allclose(p[1, 4], knee + [0, 162.767078, 454.206447], atol=1e-3)
    np.testing.assert_allclose(p[1, 6:], p[0, 6:], atol=1e-6)  # nothing else moves
    assert H36M_SKELETON.bone_lengths(p / 1000.0)[1] == pytest.approx(H36M_SKELETON.bone_lengths(p / 1000.0)[0],
                                                                      abs=1e-6)


def test_root_rotation_comes_from_columns_3_to_6(tmp_path):
    # 90 degrees about y at the root: right hip = offset_1 @ Ry(90) = (-132.948591, 0, 0) @ [[0,0,1],[0,1,0],[-1,0,0]]
    #                                          = (0, 0, -132.948591); the knee is 442.894612 below it.
    p = read_h36m(write_frames(tmp_path / "turn.txt", [frame(j0=(0.0, np.pi / 2, 0.0))])).positions[0] * 1000.0
    np.testing.assert_allclose(p[1], [0, 0, -132.948591], atol=1e-3)
    np.testing.assert_allclose(p[2], [0, -442.894612, -132.948591], atol=1e-3)


def test_skeleton_has_every_body_part_and_sides_follow_the_dataset():
    sk = H36M_SKELETON
    assert set(BODY_PARTS) <= set(sk.parts)
    base = [j for part in ("left_arm", "right_arm", "left_leg", "right_leg", "torso", "head") for j in sk.part(part)]
    assert sorted(base) == list(range(32))  # every joint in exactly one base part
    assert sorted(sk.part("upper_body") + sk.part("lower_body")) == list(range(32))
    assert {sk.joint_names[j] for j in sk.part("left_leg")} >= {"LeftUpLeg", "LeftLeg", "LeftFoot"}
    assert {sk.joint_names[j] for j in sk.part("right_arm")} >= {"RightArm", "RightForeArm", "RightHand"}
    # the right hip is on -x of a figure whose toes point +z with y up: its right, for a right-handed frame
    assert sk.offsets[sk.index("RightUpLeg"), 0] < 0 and sk.offsets[sk.index("RightToeBase"), 2] > 0


def test_directory_reader_labels_action_and_subject(tmp_path):
    write_frames(tmp_path / "S1" / "walking_1.txt", [frame(), frame()])
    write_frames(tmp_path / "S1" / "eating_2.txt", [frame()])
    write_frames(tmp_path / "S5" / "walkingdog_1.txt", [frame()] * 3)
    write_frames(tmp_path / "S5" / "notes_1.txt", [frame()])  # not one of the 15 actions
    motions = read_h36m_dir(tmp_path, subjects=["S1", "S5"])
    assert sorted((m.labels["subject"], m.labels["action"], m.num_frames) for m in motions) == [
        ("S1", "eating", 1), ("S1", "walking", 2), ("S5", "walkingdog", 3)]
    assert [m.labels["action"] for m in read_h36m_dir(tmp_path, subjects=["S1"], actions=["walking"])] == ["walking"]
    with pytest.raises(FormatError, match="S6"):
        read_h36m_dir(tmp_path)  # the default asks for all seven subjects
    assert len(H36M_SUBJECTS) == 7 and len(H36M_ACTIONS) == 15


def test_load_detects_99_columns_and_refuses_short_rows(tmp_path):
    path = write_frames(tmp_path / "S7" / "posing_1.txt", [frame(), frame()])
    m = load(path)
    assert m.format == "h36m-expmap" and m.labels == {"action": "posing", "subject": "S7"}
    bad = tmp_path / "bad.txt"
    bad.write_text(path.read_text() + ",".join(["0"] * 98) + "\n")
    with pytest.raises(FormatError, match=r"bad\.txt: line 3 has 98 values"):
        read_h36m(bad)


@pytest.mark.parametrize("value, message", [("abc", "a non-number 'abc'"), ("nan", "NaN or infinite"),
                                            ("inf", "NaN or infinite")])
def test_bad_values_are_named_by_line(tmp_path, value, message):
    rows = [",".join(["0.0"] * 99)] * 3
    rows[2] = ",".join(["0.0"] * 50 + [value] + ["0.0"] * 48)
    path = tmp_path / "walking_1.txt"
    path.write_text("\n\n".join(rows) + "\n")  # blank lines between frames are allowed
    with pytest.raises(FormatError, match=rf"walking_1\.txt: line 5 holds {message}"):
        read_h36m(path)
