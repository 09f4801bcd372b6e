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
