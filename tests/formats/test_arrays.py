"""Plain position arrays: motionsynth .npz round trips, users' bare .npy with a skeleton, and JSON export."""

import json

import numpy as np
import pytest

from motionsynth.formats import FormatError
from motionsynth.formats.arrays import read_arrays, skeleton_from_json, write_json, write_npz
from motionsynth.motion import Motion
from motionsynth.skeleton import BODY_PARTS, Skeleton

NAMES = ("Hips", "Spine", "Head", "LeftUpLeg", "LeftFoot", "RightUpLeg", "RightFoot", "LeftArm", "RightArm")
PARENTS = (-1, 0, 1, 0, 3, 0, 5, 1, 1)


@pytest.fixture
def motion() -> Motion:
    rng = np.random.default_rng(0)
    offsets = rng.normal(0, 0.2, (len(NAMES), 3))
    sk = Skeleton("toy", NAMES, PARENTS, offsets, {p: (0,) for p in BODY_PARTS})
    pos = rng.normal(0, 1, (12, len(NAMES), 3)).astype(np.float32)
    return Motion(pos, sk, 25.0, labels={"action": "walk", "style": "normal"}, source="x.bvh", format="bvh")


def test_npz_round_trip_keeps_everything(tmp_path, motion):
    mask = np.zeros((12, len(NAMES)), bool)
    mask[:5] = True
    path = write_npz(motion, tmp_path / "clip.npz", mask=mask, extra={"score": np.arange(3)})
    back = read_arrays(path)
    np.testing.assert_array_equal(back.positions, motion.positions)
    assert back.skeleton == motion.skeleton and back.skeleton.parts == motion.skeleton.parts
    assert back.fps == 25.0 and back.labels == motion.labels and back.format == "npz"
    np.testing.assert_array_equal(back.extras["mask"], mask)
    assert back.extras["original_format"] == "bvh"
    with np.load(path, allow_pickle=False) as data:  # plain arrays only, no pickle needed
        np.testing.assert_array_equal(data["score"], [0, 1, 2])
    assert read_arrays(path, fps=50.0).fps == 50.0  # the caller can override the stored rate


def test_npz_writer_refuses_bad_masks_and_reserved_names(tmp_path, motion):
    with pytest.raises(ValueError, match="mask has shape"):
        write_npz(motion, tmp_path / "a.npz", mask=np.ones((3, 3), bool))
    with pytest.raises(ValueError, match="reserved"):
        write_npz(motion, tmp_path / "a.npz", extra={"fps": 1})


def test_bare_npy_needs_skeleton_and_fps(tmp_path, motion):
    path = tmp_path / "mine.npy"
    np.save(path, motion.positions)
    with pytest.raises(FormatError, match="needs a skeleton.*joint_names and parents.*fps"):
        read_arrays(path)
    with pytest.raises(FormatError, match="no frame rate"):
        read_arrays(path, skeleton=motion.skeleton)
    m = read_arrays(path, skeleton=motion.skeleton, fps=30)
    np.testing.assert_array_equal(m.positions, motion.positions)
    assert m.fps == 30.0 and m.format == "npy"


def test_skeleton_json_without_offsets_takes_them_from_the_first_frame(tmp_path, motion):
    sk_path = tmp_path / "skel.json"
    sk_path.write_text(json.dumps({"joint_names": list(NAMES), "parents": list(PARENTS)}))
    path = tmp_path / "mine.npy"
    np.save(path, motion.positions)
    m = read_arrays(path, skeleton=sk_path, fps=25)
    first = motion.positions[0]
    np.testing.assert_allclose(m.skeleton.offsets[4], first[4] - first[3], atol=1e-6)
    np.testing.assert_allclose(m.skeleton.rest_positions(), first, atol=1e-5)
    assert m.skeleton.name == "skel" and set(BODY_PARTS) <= set(m.skeleton.parts)
    assert {NAMES[j] for j in m.skeleton.part("left_leg")} == {"LeftUpLeg", "LeftFoot"}
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"joint_names": list(NAMES)}))
    with pytest.raises(FormatError, match="lacks parents"):
        skeleton_from_json(bad)


def test_arrays_of_the_wrong_shape_or_size_are_refused(tmp_path, motion):
    np.save(tmp_path / "flat.npy", np.zeros((10, 27)))
    with pytest.raises(FormatError, match=r"\(T, J, 3\)"):
        read_arrays(tmp_path / "flat.npy", skeleton=motion.skeleton, fps=30)
    np.save(tmp_path / "few.npy", np.zeros((10, 4, 3)))
    with pytest.raises(FormatError, match="4 joints in the array but skeleton 'toy' has 9"):
        read_arrays(tmp_path / "few.npy", skeleton=motion.skeleton, fps=30)
    np.save(tmp_path / "objects.npy", np.array([{"a": 1}], dtype=object), allow_pickle=True)
    with pytest.raises(FormatError, match="pickle"):
        read_arrays(tmp_path / "objects.npy", skeleton=motion.skeleton, fps=30)
    np.savez(tmp_path / "two.npz", a=np.zeros((2, 9, 3)), b=np.zeros(3))
    with pytest.raises(FormatError, match="'positions'"):
        read_arrays(tmp_path / "two.npz", skeleton=motion.skeleton, fps=30)


def test_json_export_holds_positions_skeleton_and_rate(tmp_path, motion):
    record = json.loads(write_json(motion, tmp_path / "clip.json").read_text())
    assert record["fps"] == 25.0 and record["frames"] == 12 and record["labels"] == motion.labels
    assert Skeleton.from_dict(record["skeleton"]) == motion.skeleton
    np.testing.assert_allclose(np.array(record["positions"]), motion.positions, atol=1e-5)
