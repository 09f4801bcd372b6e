"""BVH reader and writer: conventions checked by hand, malformed files, the real Bandai-Namco files, round trips
and agreement with the independent reader bvhio."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from motionsynth.formats import FormatError, read_cmu_expmap
from motionsynth.formats.bandai import labels as bandai_labels
from motionsynth.formats.bvh import BVHFitWarning, BVHHierarchy, read_bvh, write_bvh
from motionsynth.geometry import kabsch, swing
from motionsynth.motion import Motion
from motionsynth.skeleton import BODY_PARTS, Skeleton

BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_elderly_001.bvh"


def bvh_text(hierarchy: str, frames: list[str], frame_time: str = "0.0333333") -> str:
    return f"HIERARCHY\n{hierarchy.strip()}\nMOTION\nFrames: {len(frames)}\nFrame Time: {frame_time}\n" + \
        "\n".join(frames) + "\n"


CHAIN = """
ROOT root
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT mid
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT tip
    {
      OFFSET 0 0 5
      CHANNELS 3 Zrotation Xrotation Yrotation
      End Site
      {
        OFFSET 0 2 0
      }
    }
  }
}
"""


def write(tmp_path: Path, text: str, name: str = "clip.bvh", newline: str = "\n") -> Path:
    path = tmp_path / name
    path.write_bytes(text.replace("\n", newline).encode())
    return path


# ------------------------------------------------------------------------------------------------ conventions
def test_rotation_channels_compose_intrinsically_left_to_right(tmp_path):
    # Root at (1, 2, 3) with Zrotation 90 then Xrotation 90: R = Rz(90) @ Rx(90).
    # mid = root + R @ (0, 10, 0): Rx(90) (0, 10, 0) = (0, 0, 10); Rz(90) (0, 0, 10) = (0, 0, 10).
    # (The other order, Rx @ Rz, would give (-10, 0, 0).)
    path = write(tmp_path, bvh_text(CHAIN, ["1 2 3 90 90 0 0 0 0 0 0 0"]))
    m = read_bvh(path, unit="m")
    assert m.skeleton.joint_names == ("root", "mid", "tip", "tip_end")
    np.testing.assert_allclose(m.positions[0, 0], [1, 2, 3], atol=1e-6)
    np.testing.assert_allclose(m.positions[0, 1], [1, 2, 13], atol=1e-5)
    # tip = mid + R @ (0, 0, 5): Rx(90) (0, 0, 5) = (0, -5, 0); Rz(90) (0, -5, 0) = (5, 0, 0).
    np.testing.assert_allclose(m.positions[0, 2], [6, 2, 13], atol=1e-5)
    # the end site hangs off tip with tip's rotation (= the root's): R @ (0, 2, 0) = Rz(90) (0, 0, 2) = (0, 0, 2)
    np.testing.assert_allclose(m.positions[0, 3], [6, 2, 15], atol=1e-5)


def test_child_rotation_applies_after_parent(tmp_path):
    # mid rotates Xrotation 90 (its own frame, under an unrotated root): tip = mid + Rx(90) (0, 0, 5) = mid + (0, -5, 0)
    path = write(tmp_path, bvh_text(CHAIN, ["0 0 0 0 0 0 0 90 0 0 0 0"]))
    m = read_bvh(path, unit="m")
    np.testing.assert_allclose(m.positions[0, 1], [0, 10, 0], atol=1e-6)
    np.testing.assert_allclose(m.positions[0, 2], [0, 5, 0], atol=1e-5)


def test_any_rotation_order_and_channel_layout(tmp_path):
    # Channels in an unusual order (rotations before positions, XYZ order): R = Rx(90) @ Ry(90) @ Rz(0).
    # mid = R @ (0, 10, 0): Ry(90) (0, 10, 0) = (0, 10, 0); Rx(90) (0, 10, 0) = (0, 0, 10).
    # tip = mid + R @ (0, 0, 5): Ry(90) (0, 0, 5) = (5, 0, 0); Rx(90) (5, 0, 0) = (5, 0, 0).
    text = CHAIN.replace("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                         "CHANNELS 6 Xrotation Yrotation Zrotation Xposition Yposition Zposition")
    path = write(tmp_path, bvh_text(text, ["90 90 0 0 0 0 0 0 0 0 0 0"]))
    m = read_bvh(path, unit="m")
    np.testing.assert_allclose(m.positions[0, 1], [0, 0, 10], atol=1e-5)
    np.testing.assert_allclose(m.positions[0, 2], [5, 0, 10], atol=1e-5)
    assert m.extras["bvh_hierarchy"].joints[0].rotation_order == "XYZ"


def test_position_channels_on_a_joint_replace_its_offset(tmp_path):
    text = CHAIN.replace("CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT tip",
                         "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n    JOINT tip")
    path = write(tmp_path, bvh_text(text, ["0 0 0 0 0 0 3 4 0 0 0 0 0 0 0", "0 0 0 0 0 0 0 10 0 0 0 0 0 0 0"]))
    m = read_bvh(path, unit="m", keep_static_root=True)
    np.testing.assert_allclose(m.positions[:, 1], [[3, 4, 0], [0, 10, 0]], atol=1e-6)  # not (0, 10, 0) + (3, 4, 0)
    np.testing.assert_allclose(m.positions[0, 2], [3, 4, 5], atol=1e-6)
    # The root here never moves while its only child translates: by default it is a placeholder and left out.
    dropped = read_bvh(path, unit="m")
    assert dropped.skeleton.joint_names == ("mid", "tip", "tip_end")
    np.testing.assert_array_equal(dropped.positions, m.positions[:, 1:])
    np.testing.assert_allclose(dropped.skeleton.offsets[0], [3, 4, 0], atol=1e-6)  # rest position of the new root


def test_zero_end_sites_are_left_out_and_nonzero_ones_kept(tmp_path):
    text = CHAIN.replace("OFFSET 0 2 0", "OFFSET 0 0 0")
    m = read_bvh(write(tmp_path, bvh_text(text, ["0 0 0 0 0 0 0 0 0 0 0 0"])), unit="m")
    assert m.skeleton.joint_names == ("root", "mid", "tip")
    assert [j.name for j in m.extras["bvh_hierarchy"].joints] == ["root", "mid", "tip", "tip_end"]


def test_crlf_tabs_and_braces_on_one_line_parse_the_same(tmp_path):
    frames = ["1 2 3 10 20 30 5 6 7 8 9 10", "0 0 0 0 0 0 0 0 0 0 0 0"]
    plain = read_bvh(write(tmp_path, bvh_text(CHAIN, frames), "plain.bvh"), unit="m")
    odd = bvh_text(CHAIN, frames).replace("  ", "\t \t").replace("JOINT mid\n\t \t{", "JOINT mid {")
    odd = odd.replace("Frames: 2", "Frames:\t2").replace("1 2 3", "  1\t2   3")
    other = read_bvh(write(tmp_path, odd + "\n\n", "odd.bvh", newline="\r\n"), unit="m")
    np.testing.assert_array_equal(plain.positions, other.positions)
    assert plain.skeleton.joint_names == other.skeleton.joint_names


@pytest.mark.parametrize("frame_time, fps", [("0.0333333", 30.0), ("0.008333", 120.0), ("0.04", 25.0),
                                             ("0.0125", 80.0), ("0.3", 1 / 0.3)])
def test_frame_time_gives_the_frame_rate(tmp_path, frame_time, fps):
    m = read_bvh(write(tmp_path, bvh_text(CHAIN, ["0 0 0 0 0 0 0 0 0 0 0 0"], frame_time)), unit="m")
    assert m.fps == pytest.approx(fps, rel=1e-9)


def test_units_are_detected_from_the_figure_size(tmp_path):
    # A 1.7 m figure in cm, in m and in mm.
    for scale, unit_scale in ((1.0, 1.0), (100.0, 0.01), (1000.0, 0.001)):
        text = CHAIN.replace("OFFSET 0 10 0", f"OFFSET 0 {0.9 * scale} 0").replace(
            "OFFSET 0 0 5", f"OFFSET 0 {0.6 * scale} 0").replace("OFFSET 0 2 0", f"OFFSET 0 {0.2 * scale} 0")
        m = read_bvh(write(tmp_path, bvh_text(text, ["0 0 0 0 0 0 0 0 0 0 0 0"]), f"u{scale}.bvh"))
        assert m.extras["bvh_hierarchy"].scale == unit_scale
        np.testing.assert_allclose(m.positions[0, 3], [0, 1.7, 0], atol=1e-5)
    m = read_bvh(write(tmp_path, bvh_text(CHAIN, ["0 0 0 0 0 0 0 0 0 0 0 0"])), unit="inch")
    np.testing.assert_allclose(m.positions[0, 1], [0, 0.254, 0], atol=1e-6)


def test_z_up_files_become_right_handed_y_up(tmp_path):
    text = CHAIN.replace("OFFSET 0 10 0", "OFFSET 0 0 10").replace("OFFSET 0 0 5", "OFFSET 5 0 0")
    m = read_bvh(write(tmp_path, bvh_text(text, ["1 2 3 0 0 0 0 0 0 0 0 0"])), unit="m", up="z")
    # (x, y, z) Z-up -> (x, z, -y) Y-up
    np.testing.assert_allclose(m.positions[0, 0], [1, 3, -2], atol=1e-6)
    np.testing.assert_allclose(m.positions[0, 1], [1, 13, -2], atol=1e-6)
    np.testing.assert_allclose(m.positions[0, 2], [6, 13, -2], atol=1e-6)
    np.testing.assert_allclose(m.skeleton.offsets[1], [0, 10, 0], atol=1e-6)


# ------------------------------------------------------------------------------------------------ malformed files
GOOD_FRAMES = ["0 0 0 0 0 0 0 0 0 0 0 0", "1 1 1 1 1 1 1 1 1 1 1 1", "2 2 2 2 2 2 2 2 2 2 2 2"]


def _lines_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), start=1) if needle in line)


@pytest.mark.parametrize("case", ["truncated", "wrong_count", "nan", "not_a_number", "unknown_channel",
                                  "missing_brace", "extra_brace", "frames_mismatch", "bad_offset", "bad_frame_time"])
def test_malformed_files_name_file_and_line(tmp_path, case):
    text = bvh_text(CHAIN, GOOD_FRAMES)
    if case == "truncated":
        text = text.rstrip("\n")[:-4] + "\n"  # the last frame loses two values
        line = len(text.splitlines())
    elif case == "wrong_count":
        text = text.replace("1 1 1 1 1 1 1 1 1 1 1 1", "1 1 1 1 1 1 1 1 1 1 1 1 1")
        line = _lines_of(text, "1 1 1 1")
    elif case == "nan":
        text = text.replace("2 2 2 2 2 2 2 2 2 2 2 2", "2 2 2 2 nan 2 2 2 2 2 2 2")
        line = _lines_of(text, "nan")
    elif case == "not_a_number":
        text = text.replace("1 1 1 1 1 1 1 1 1 1 1 1", "1 1 1 1 1 x1 1 1 1 1 1 1")
        line = _lines_of(text, "x1")
    elif case == "unknown_channel":
        text = text.replace("CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT tip",
                            "CHANNELS 3 Zrotation Wrotation Yrotation\n    JOINT tip")
        line = _lines_of(text, "Wrotation")
    elif case == "missing_brace":
        text = text.replace("        OFFSET 0 2 0\n      }\n", "        OFFSET 0 2 0\n")
        line = _lines_of(text, "MOTION") - 1  # the file's hierarchy ends before every block is closed
    elif case == "extra_brace":
        text = text.replace("}\nMOTION", "}\n}\nMOTION")
        line = _lines_of(text, "MOTION") - 1
    elif case == "frames_mismatch":
        text = text.replace("Frames: 3", "Frames: 4")
        line = _lines_of(text, "Frames:")
    elif case == "bad_offset":
        text = text.replace("OFFSET 0 10 0", "OFFSET 0 10")
        line = _lines_of(text, "OFFSET 0 10") + 1  # where the third number should be, CHANNELS was found
    else:
        text = text.replace("Frame Time: 0.0333333", "Frame Time: -1")
        line = _lines_of(text, "Frame Time")
    path = write(tmp_path, text, f"{case}.bvh")
    with pytest.raises(FormatError) as e:
        read_bvh(path)
    assert str(path) in str(e.value)
    assert f"line {line}" in str(e.value), str(e.value)


def test_missing_motion_section_is_named(tmp_path):
    path = write(tmp_path, "HIERARCHY\n" + CHAIN)
    with pytest.raises(FormatError, match="no MOTION"):
        read_bvh(path)


# ------------------------------------------------------------------------------------------------ Bandai-Namco
@pytest.fixture(scope="module")
def bandai(data_root) -> Motion:
    return read_bvh(data_root / BANDAI_CLIP)


def test_bandai_clip_reads_as_21_joints_in_metres_with_labels(bandai):
    sk = bandai.skeleton
    assert sk.name == "bandai21" and sk.num_joints == 21
    assert sk.joint_names[sk.root] == "Hips"  # the static joint_Root is left out: Hips carries the motion
    assert bandai.fps == 30.0 and bandai.num_frames == 414
    assert bandai.labels == {"action": "walk", "style": "elderly"}
    assert bandai.extras["bvh_hierarchy"].scale == 0.01  # centimetres, detected
    head, toes = sk.index("Head"), sk.index("Toes_L")
    height = bandai.positions[:, head, 1] - bandai.positions[:, toes, 1]
    assert 1.2 < height.mean() < 1.9  # metres, Y up
    assert bandai.bone_length_drift() < 1e-5


def test_bandai_static_root_can_be_kept(data_root, bandai):
    kept = read_bvh(data_root / BANDAI_CLIP, keep_static_root=True)
    assert kept.skeleton.joint_names == ("joint_Root",) + bandai.skeleton.joint_names
    np.testing.assert_array_equal(kept.positions[:, 1:], bandai.positions)
    np.testing.assert_array_equal(kept.positions[:, 0], 0.0)  # joint_Root never leaves the origin


def test_bandai_body_parts_from_joint_names(data_root):
    sk = read_bvh(data_root / BANDAI_CLIP, keep_static_root=True).skeleton
    names = lambda part: {sk.joint_names[j] for j in sk.part(part)}  # noqa: E731
    assert set(BODY_PARTS) <= set(sk.parts)
    assert names("left_arm") == {"Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L"}
    assert names("right_arm") == {"Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R"}
    assert names("left_leg") == {"UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L"}
    assert names("right_leg") == {"UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"}
    assert names("head") == {"Neck", "Head"}
    assert names("torso") == {"joint_Root", "Hips", "Spine", "Chest"}
    assert names("lower_body") == {"joint_Root", "Hips"} | names("left_leg") | names("right_leg")
    assert names("upper_body") == {"Spine", "Chest"} | names("head") | names("left_arm") | names("right_arm")


def test_bandai_labels_come_from_the_json_then_the_file_name(tmp_path, data_root):
    src = data_root / BANDAI_CLIP
    (tmp_path / "data").mkdir()
    shutil.copytree(data_root / "bandai_namco_2" / "cfg", tmp_path / "cfg")
    clip = tmp_path / "data" / src.name
    shutil.copy(src, clip)
    assert bandai_labels(clip) == {"action": "walk", "style": "elderly"}  # no JSON: from the name
    clip.with_suffix(".json").write_text(json.dumps({"content": 3, "style": 6}))
    assert bandai_labels(clip) == {"action": "run", "style": "youthful"}  # the JSON wins
    clip.with_suffix(".json").write_text(json.dumps({"content": 30, "style": 0}))
    with pytest.raises(FormatError, match="outside"):
        bandai_labels(clip)
    other = tmp_path / "data" / "take_1.bvh"
    shutil.copy(src, other)
    assert bandai_labels(other) == {}
    assert read_bvh(other, labels={"action": "walk"}).labels == {"action": "walk"}


def test_reader_agrees_with_bvhio_on_a_real_file(data_root, bandai):
    pytest.importorskip("bvhio")
    path = data_root / BANDAI_CLIP
    _assert_bvhio_agrees(path, read_bvh(path, keep_static_root=True), frames=(0, 100, 413))


def _assert_bvhio_agrees(path: Path, motion: Motion, frames, atol: float = 1e-5) -> None:
    import bvhio

    root = bvhio.readAsHierarchy(str(path))
    layout = root.layout()
    names = [j.Name for j, _, _ in layout]
    assert set(motion.skeleton.joint_names) <= set(names)
    idx = [names.index(n) for n in motion.skeleton.joint_names]
    scale = motion.extras["bvh_hierarchy"].scale
    for f in frames:
        root.loadPose(f)
        theirs = np.array([list(layout[i][0].PositionWorld) for i in idx]) * scale
        np.testing.assert_allclose(motion.positions[f], theirs, atol=atol)


# ------------------------------------------------------------------------------------------------ writer
def _without_hierarchy(m: Motion) -> Motion:
    out = m.with_positions(m.positions)
    out.extras = {}
    return out


def _max_joint_error(a: Motion, b: Motion) -> float:
    assert a.skeleton.joint_names == b.skeleton.joint_names
    return float(np.linalg.norm(a.positions - b.positions, axis=-1).max())


def test_bandai_round_trip_with_fitted_rotations_is_within_a_millimetre(tmp_path, bandai):
    out = write_bvh(_without_hierarchy(bandai), tmp_path / "fit.bvh")
    back = read_bvh(out)
    assert back.fps == bandai.fps and back.num_frames == bandai.num_frames
    assert back.extras["bvh_hierarchy"].scale == 0.01  # written in centimetres
    assert _max_joint_error(back, bandai) < 1e-3
    # Only the root translates; every other joint is rotations over fixed bones.
    chans = {j.name: j.channels for j in back.extras["bvh_hierarchy"].joints if not j.end_site}
    assert chans["Hips"][:3] == ("Xposition", "Yposition", "Zposition")
    assert all(c == ("Zrotation", "Xrotation", "Yrotation") for n, c in chans.items() if n != "Hips")
    np.testing.assert_allclose(back.skeleton.rest_bone_lengths, np.median(
        bandai.skeleton.bone_lengths(bandai.positions), axis=0), atol=1e-5)


def test_bandai_round_trip_keeps_the_files_layout(tmp_path, data_root, bandai):
    out = write_bvh(bandai, tmp_path / "same.bvh")  # the hierarchy the clip was read with
    back = read_bvh(out)
    assert _max_joint_error(back, bandai) < 1e-4
    orig, new = bandai.extras["bvh_hierarchy"], back.extras["bvh_hierarchy"]
    assert [(j.name, j.channels, j.end_site) for j in orig.joints] == \
        [(j.name, j.channels, j.end_site) for j in new.joints]
    text = out.read_text().splitlines()
    assert text[1] == "ROOT joint_Root" and text[4].strip() == \
        "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
    # The root's rotation is not a guess: with three children it is pinned down and matches the file's own.
    src = (data_root / BANDAI_CLIP).read_text().splitlines()
    first = np.array(src[src.index("MOTION") + 3].split(), float)
    mine = np.array(text[text.index("MOTION") + 3].split(), float)
    np.testing.assert_allclose(mine[6:12], first[6:12], atol=1e-3)  # Hips position (cm) and ZXY angles (deg)


def test_cmu_motion_round_trip_through_bvh_within_5mm(tmp_path, data_root):
    cmu = read_cmu_expmap(data_root / "cmu_mocap/test/walking/walking_1.txt")
    out = write_bvh(cmu, tmp_path / "cmu.bvh", rotation_order="XYZ")
    back = read_bvh(out)
    assert back.fps == 120.0
    assert _max_joint_error(back, cmu) < 5e-3
    assert all(j.rotation_order in ("", "XYZ") for j in back.extras["bvh_hierarchy"].joints)
    _assert_bvhio_agrees(out, back, frames=(0, 150, cmu.num_frames - 1))


def test_written_file_parses_with_bvhio(tmp_path, bandai):
    pytest.importorskip("bvhio")
    out = write_bvh(_without_hierarchy(bandai[:60]), tmp_path / "short.bvh", unit="m")
    back = read_bvh(out)
    assert back.extras["bvh_hierarchy"].scale == 1.0
    _assert_bvhio_agrees(out, back, frames=(0, 30, 59))
    np.testing.assert_allclose(back.positions, bandai.positions[:60], atol=1e-3)


def test_writer_keeps_euler_angles_continuous_through_full_turns(tmp_path):
    # A figure spinning two full turns about Y: the written yaw must grow smoothly, not wrap at +-180.
    T = 200
    yaw = np.linspace(0.0, 720.0, T)
    rest = np.array([[0, 1, 0], [0, 1.5, 0], [0.3, 1.4, 0], [-0.3, 1.4, 0]], np.float64)
    sk = Skeleton("t", ("root", "neck", "l", "r"), (-1, 0, 0, 0), rest - np.array([[0, 0, 0], rest[0], rest[0],
                                                                                      rest[0]]))
    R = Rotation.from_euler("y", yaw[:, None], degrees=True).as_matrix()
    pos = np.einsum("tij,kj->tki", R, rest - rest[0]) + rest[0]
    out = write_bvh(Motion(pos, sk, 30.0), tmp_path / "spin.bvh", rotation_order="ZXY")
    lines = out.read_text().splitlines()
    table = np.array([line.split() for line in lines[lines.index("MOTION") + 3:]], float)
    assert np.abs(np.diff(table[:, 3:6], axis=0)).max() < 10.0  # degrees per frame
    assert table[-1, 5] - table[0, 5] == pytest.approx(720.0, abs=1e-3)
    np.testing.assert_allclose(read_bvh(out, unit="cm").positions, pos, atol=1e-5)


def test_writer_fits_noisy_positions_with_median_bones(tmp_path, bandai):
    rng = np.random.default_rng(0)
    noisy = bandai.with_positions(bandai.positions + rng.normal(0, 0.003, bandai.positions.shape))
    noisy.extras = {}
    with pytest.warns(BVHFitWarning, match="bones differ from the file's rest bones"):  # said, never hidden
        back = read_bvh(write_bvh(noisy, tmp_path / "noisy.bvh"))
    assert back.bone_length_drift() < 1e-5  # a BVH skeleton is rigid
    err = np.linalg.norm(back.positions - bandai.positions, axis=-1)
    assert np.median(err) < 0.01 and err.max() < 0.05  # 3 mm noise per coordinate


def test_writer_rejects_a_hierarchy_of_another_skeleton(tmp_path, bandai, data_root):
    cmu = read_cmu_expmap(data_root / "cmu_mocap/test/walking/walking_1.txt")
    with pytest.raises(ValueError, match="do not match"):
        write_bvh(cmu, tmp_path / "x.bvh", hierarchy=bandai.extras["bvh_hierarchy"])
    with pytest.raises(ValueError, match="permutation"):
        write_bvh(cmu, tmp_path / "x.bvh", rotation_order="ZZY")
    assert isinstance(bandai.extras["bvh_hierarchy"], BVHHierarchy)


# ------------------------------------------------------------------------------------------------ fitting helpers
def test_kabsch_recovers_rotations_and_swing_maps_directions():
    rng = np.random.default_rng(1)
    truth = Rotation.random(50, random_state=2).as_matrix()
    rest = rng.normal(size=(3, 3))
    seen = np.einsum("tij,kj->tki", truth, rest)
    np.testing.assert_allclose(kabsch(rest, seen), truth, atol=1e-9)
    a = np.array([0.0, 1.0, 0.0])
    b = np.concatenate([rng.normal(size=(20, 3)), [[0.0, -2.0, 0.0]]])  # the last one is opposite to a
    R = swing(a, b, sequence=True)
    np.testing.assert_allclose(np.einsum("tij,j->ti", R, a), b / np.linalg.norm(b, axis=1, keepdims=True),
                               atol=1e-9)
    # shortest swing: no twist about a, i.e. the rotation axis is perpendicular to a
    axes = Rotation.from_matrix(R[:-1]).as_rotvec()
    np.testing.assert_allclose(axes @ a, 0.0, atol=1e-9)


def test_h36m_skeleton_round_trip_with_zero_length_joints(tmp_path):
    # H3.6M hands have a bone (to L_Wrist_End) and a zero-length thumb joint that rotates on its own: the hand's
    # rotation must follow its bone exactly and leave the thumb to the thumb joint.
    from motionsynth.formats.h36m import H36M_SKELETON, h36m_forward_kinematics

    rng = np.random.default_rng(3)
    table = np.cumsum(rng.normal(0, 0.05, (80, 99)), axis=0)
    table[:, :3] = np.cumsum(rng.normal(0, 10, (80, 3)), axis=0) + [0, 900, 0]
    motion = Motion(h36m_forward_kinematics(table), H36M_SKELETON, 50.0)
    back = read_bvh(write_bvh(motion, tmp_path / "h36m.bvh"))
    assert back.fps == 50.0
    assert _max_joint_error(back, motion) < 1e-4
