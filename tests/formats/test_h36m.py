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


# ---------------------------------------------------------------------------------------------- the root's path
# The first six numbers of a frame are the root's change since the previous frame (Martinez et al.'s
# revert_coordinate_space): R_t = expmap(r_t) @ R_prev, T_t = T_prev + R_prev^T @ d_t, from R = I, T = 0.

def test_a_turn_then_a_step_follow_the_accumulation_rule(tmp_path):
    # frame 1: step 100 mm along the body's forward axis (+z) and turn 90 degrees about y;
    # frame 2: step 100 mm again. The first step is taken in the starting frame: T1 = (0, 0, 100). Then
    # R1 = Ry(90) = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], so the second step R1^T @ (0, 0, 100) = (-100, 0, 0):
    # T2 = (-100, 0, 100). In the loaders' row-vector rule the body's forward axis is (0, 0, 1) @ R1 = (-1, 0, 0),
    # and the right hip at frame 1 sits at T1 + (-132.948591, 0, 0) @ R1 = T1 + (0, 0, -132.948591).
    frames = [frame(), frame(root=(0.0, 0.0, 100.0), j0=(0.0, np.pi / 2, 0.0)), frame(root=(0.0, 0.0, 100.0))]
    p = read_h36m(write_frames(tmp_path / "S1" / "walking_1.txt", frames)).positions * 1000.0
    np.testing.assert_allclose(p[:, 0], [[0, 0, 0], [0, 0, 100], [-100, 0, 100]], atol=1e-3)
    np.testing.assert_allclose(p[1, 1], [0, 0, 100 - 132.948591], atol=1e-3)
    np.testing.assert_allclose(p[2, 1], [-100, 0, 100 - 132.948591], atol=1e-3)  # no turn at frame 2: same heading


def test_a_constant_step_and_turn_walk_a_circle_of_the_right_radius(tmp_path):
    step, turn, n = 15.0, 2 * np.pi / 500, 500  # 15 mm a frame forward, a full turn in 500 frames (10 s)
    frames = [frame()] + [frame(root=(0.0, 0.0, step), j0=(0.0, turn, 0.0)) for _ in range(n - 1)]
    m = read_h36m(write_frames(tmp_path / "S1" / "walkingdog_1.txt", frames))
    root = m.positions[:, 0].astype(np.float64) * 1000.0
    radius = step / (2 * np.sin(turn / 2))  # each step is a chord of the circle, turned by `turn` from the last
    centre = root.mean(axis=0)  # 500 consecutive vertices of a regular 500-gon: their mean is its centre
    np.testing.assert_allclose(np.linalg.norm(root - centre, axis=1), radius, rtol=1e-4)
    np.testing.assert_allclose(root[:, 1], 0.0, atol=1e-6)  # on the ground plane: the turns are about y
    speed = np.linalg.norm(np.diff(root, axis=0), axis=1) * m.fps / 1000.0
    np.testing.assert_allclose(speed, step * 50 / 1000.0, rtol=1e-5)  # walking walks: 0.75 m/s as put in
    # the hips turn `turn` a frame: the heading after k frames is k * turn
    hips = m.positions[:, 6] - m.positions[:, 1]
    heading = np.unwrap(np.arctan2(hips[:, 0], hips[:, 2]))
    np.testing.assert_allclose(np.diff(heading), -turn, atol=1e-5)
    np.testing.assert_allclose(m.skeleton.bone_lengths(m.positions)[-1], m.skeleton.rest_bone_lengths, atol=1e-5)


def test_a_straight_walk_moves_at_the_speed_put_in_and_zero_root_stays_put(tmp_path):
    # 18 mm a frame forward at 50 Hz: 0.9 m/s along +z; the body faces +z (toes along +z at rest)
    frames = [frame()] + [frame(root=(0.0, 0.0, 18.0), j2=(0.2 * np.sin(k / 5), 0.0, 0.0)) for k in range(1, 100)]
    path = write_frames(tmp_path / "S1" / "walking_2.txt", frames)
    m = read_h36m(path)
    np.testing.assert_allclose(np.diff(m.positions[:, 0], axis=0) * 50.0, [[0.0, 0.0, 0.9]] * 99, atol=1e-5)
    assert m.positions[:, 4, 2].mean() > m.positions[:, 0, 2].mean()  # toes ahead of the hips: facing the way walked
    zero = read_h36m(path, root="zero")
    np.testing.assert_allclose(zero.positions[:, 0], 0.0, atol=1e-9)  # the prediction protocols' view
    np.testing.assert_allclose(zero.positions - zero.positions[:, :1], m.positions - m.positions[:, :1], atol=1e-6)
    with pytest.raises(FormatError, match="root must be one of trajectory, zero"):
        read_h36m(path, root="absolute")


def test_inspect_reads_a_generated_h36m_folder(tmp_path, capsys):
    import json

    from motionsynth.cli import main

    walk = [frame()] + [frame(root=(0.0, 0.0, 15.0), j0=(0.0, 0.01, 0.0)) for _ in range(99)]
    for subject in ("S1", "S5"):
        write_frames(tmp_path / "h36m" / subject / "walking_1.txt", walk)
        write_frames(tmp_path / "h36m" / subject / "eating_1.txt", [frame()] * 20)
    assert main(["inspect", str(tmp_path / "h36m"), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["clips"] == 4 and s["fps"] == {"50": 4} and s["skeletons"] == {"h36m32 (32 joints)": 4}
    assert s["by_label"]["subject"] == {"S1": {"clips": 2, "frames": 120}, "S5": {"clips": 2, "frames": 120}}
    assert main(["inspect", str(tmp_path / "h36m" / "S5" / "walking_1.txt"), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["format"] == "h36m-expmap" and info["frames"] == 100 and info["bone_length_drift_mm"] < 1e-3
    m = load(tmp_path / "h36m" / "S5" / "walking_1.txt")
    speed = np.linalg.norm(np.diff(m.positions[:, 0], axis=0), axis=-1) * m.fps
    np.testing.assert_allclose(speed[1:], 0.75, rtol=1e-5)  # 15 mm a frame at 50 Hz
