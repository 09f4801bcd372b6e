"""Dataset descriptions: one split rule per dataset, shared by training, evaluation and the editor's demo list."""

from pathlib import Path

import pytest

from motionsynth.datasets import DATASETS, load_clips
from motionsynth.errors import DatasetError, MotionsynthError
from motionsynth.web.demos import find_demo_clips


def test_bandai_splits_by_take(data_root: Path):
    info = DATASETS["bandai"]
    test, train = info.files("test", data_root), info.files("train", data_root)
    every = sorted((data_root / "bandai_namco_2" / "data").glob("*.bvh"))
    assert sorted(test + train) == every and not set(test) & set(train)
    assert {f.stem[-3:] for f in test} == {"007", "008"}
    assert {f.stem[-3:] for f in train} == {f"{i:03d}" for i in range(1, 7)}
    assert info.split_of("dataset-2_walk_elderly_007.bvh") == "test"
    assert info.split_of("dataset-2_walk_elderly_003.bvh") == "train"
    assert info.split_of("notes.bvh") is None


def test_cmu_splits_by_folder(data_root: Path):
    info = DATASETS["cmu"]
    test = info.files("test", data_root)
    assert test and all(info.split_of(f) == "test" for f in test)
    assert all(info.split_of(f) == "train" for f in info.files("train", data_root))
    assert info.fps == 60.0


def test_the_demo_lists_exactly_the_test_split(data_root: Path):
    demos = find_demo_clips(data_root)
    bandai = [d for d in demos if d.dataset == "bandai_namco_2"]
    assert sorted(d.path for d in bandai) == DATASETS["bandai"].files("test", data_root)
    assert all(DATASETS["cmu"].split_of(d.path) == "test" for d in demos if d.dataset == "cmu_mocap")
    walk = next(d for d in bandai if d.path.name == "dataset-2_walk_elderly_007.bvh")
    assert walk.labels == {"action": "walk", "style": "elderly"}


def test_unknown_datasets_and_splits_are_user_errors(data_root: Path):
    with pytest.raises(DatasetError, match="unknown dataset 'nonsense'"):
        load_clips("nonsense", "train", data_root)
    with pytest.raises(MotionsynthError, match="split must be 'train' or 'test'"):
        DATASETS["cmu"].files("validation", data_root)


def test_mirrored_windows_swap_sides_and_left_right_labels(data_root: Path):
    import numpy as np

    from motionsynth.datasets import WindowDataset
    from motionsynth.skeleton import mirrored_name

    clips = [c for c in load_clips("bandai", "test", data_root)
             if c.labels["action"] in ("walk-turn-left", "walk-turn-right", "walk")]
    data = WindowDataset(clips, 30.0, 32)
    windows, labels = data.sample(6, np.random.default_rng(0), rotate=False)
    mirrored, swapped = data.mirrored(windows, labels)
    sk = data.skeleton
    left, right = sk.joint_names.index("Hand_L"), sk.joint_names.index("Hand_R")
    # the left hand goes where the right hand was, reflected in x; the midline stays on its own joint
    np.testing.assert_allclose(mirrored[:, :, left], windows[:, :, right] * [-1, 1, 1], atol=1e-6)
    np.testing.assert_allclose(mirrored[:, :, 0], windows[:, :, 0] * [-1, 1, 1], atol=1e-6)
    # bone lengths are those of the same skeleton (the mirror pairs parents with parents)
    np.testing.assert_allclose(np.sort(sk.bone_lengths(mirrored), -1), np.sort(sk.bone_lengths(windows), -1),
                               atol=1e-5)
    names = data.labels["action"]
    for a, b in zip(labels["action"], swapped["action"]):
        assert names[b] == mirrored_name(names[a], names)
        assert names[a] != "walk-turn-left" or names[b] == "walk-turn-right"
    # a sided label whose other side the data lacks becomes no label rather than a wrong one
    lonely = WindowDataset([c for c in clips if c.labels["action"] != "walk-turn-right"], 30.0, 32)
    turn = lonely.labels["action"].index("walk-turn-left")
    _, out = lonely.mirrored(windows[:2], {"action": np.array([turn, -1])})
    assert out["action"].tolist() == [-1, -1]
    # twice mirrored is the window itself
    again, _ = data.mirrored(mirrored, swapped)
    np.testing.assert_allclose(again, windows, atol=1e-6)
    # a share of 1 mirrors every window; the default draws nothing extra from the random stream
    a, _ = data.sample(4, np.random.default_rng(1), rotate=False, mirror=1.0)
    b, _ = data.sample(4, np.random.default_rng(1), rotate=False)
    np.testing.assert_allclose(a, data.mirrored(b, {})[0], atol=1e-6)


def test_a_skeleton_without_mirror_pairs_is_refused():
    import numpy as np

    from motionsynth.errors import SkeletonError
    from motionsynth.skeleton import Skeleton

    # a left hand on the spine and a right hand on the left arm: names pair up, parents do not
    sk = Skeleton("odd", ("hips", "arm_L", "hand_L", "hand_R"), (-1, 0, 1, 0), np.ones((4, 3), np.float32))
    with pytest.raises(SkeletonError, match="mirror"):
        sk.mirror_joints()
