"""``motionsynth.formats``: format detection, ``load``, ``save`` and the directory reader's skip report."""

import json

import numpy as np
import pytest

from motionsynth.formats import (FormatError, LoadReport, detect_format, load, load_directory, save)
from motionsynth.formats.arrays import write_npz
from motionsynth.motion import Motion
from motionsynth.skeleton import BODY_PARTS, Skeleton

BVH = """HIERARCHY
ROOT hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT spine
  {
    OFFSET 0 50 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 60 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
0 90 0 0 0 0 0 0 0
1 90 0 0 0 0 0 0 0
"""


def _table(path, columns, rows=3):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(",".join(["0.0"] * columns) for _ in range(rows)) + "\n")
    return path


def test_detect_format_by_suffix_and_columns(tmp_path):
    assert detect_format(tmp_path / "a.bvh") == "bvh"
    assert detect_format(tmp_path / "a.npz") == "npz" and detect_format(tmp_path / "a.NPY") == "npy"
    assert detect_format(_table(tmp_path / "cmu.txt", 117)) == "cmu-expmap"
    assert detect_format(_table(tmp_path / "h36m.txt", 99)) == "h36m-expmap"
    with pytest.raises(FormatError, match="has 50 columns.*117.*99"):
        detect_format(_table(tmp_path / "other.txt", 50))
    (tmp_path / "notes.txt").write_text("hello, world\n")
    with pytest.raises(FormatError, match=r"notes\.txt: line 1 is not comma-separated numbers"):
        detect_format(tmp_path / "notes.txt")
    with pytest.raises(FormatError, match="unknown motion file type '.fbx'"):
        detect_format(tmp_path / "a.fbx")


def test_load_picks_the_reader(tmp_path):
    (tmp_path / "clip.bvh").write_text(BVH)
    m = load(tmp_path / "clip.bvh")
    assert m.format == "bvh" and m.fps == 25.0 and m.num_joints == 3
    np.testing.assert_allclose(m.positions[1, 2], [0.01, 2.0, 0.0], atol=1e-6)  # cm, detected
    cmu = load(_table(tmp_path / "walking" / "walking_1.txt", 117))
    assert cmu.format == "cmu-expmap" and cmu.labels == {"action": "walking"} and cmu.num_joints == 38
    assert load(tmp_path / "clip.bvh", unit="m").positions[1, 2, 1] == pytest.approx(200.0)  # reader options
    with pytest.raises(FileNotFoundError):
        load(tmp_path / "missing.bvh")
    with pytest.raises(IsADirectoryError):
        load(tmp_path)


def test_directory_reader_reports_every_skipped_file(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "good.bvh").write_text(BVH)
    (tmp_path / "a" / "good.json").write_text(json.dumps({"content": 0, "style": 0}))  # a label file: not skipped
    (tmp_path / "a" / "broken.bvh").write_text(BVH.replace("1 90 0 0 0 0 0 0 0", "1 90 0"))
    _table(tmp_path / "b" / "running" / "running_1.txt", 117)
    _table(tmp_path / "b" / "odd.txt", 20)
    (tmp_path / "README.md").write_text("# data\n")
    (tmp_path / "skeleton.json").write_text("{}")
    report = load_directory(tmp_path, progress=False)
    assert isinstance(report, LoadReport)
    assert sorted(m.format for m in report.motions) == ["bvh", "cmu-expmap"]
    reasons = {p.relative_to(tmp_path).as_posix(): why for p, why in report.skipped}
    assert set(reasons) == {"a/broken.bvh", "b/odd.txt", "README.md", "skeleton.json"}
    assert "line 20 has 3 values" in reasons["a/broken.bvh"]
    assert "20 columns" in reasons["b/odd.txt"]
    assert "not a motion file" in reasons["README.md"] and "not a motion file" in reasons["skeleton.json"]
    motions, skipped = load_directory(tmp_path, progress=False)  # also unpacks as a pair
    assert len(motions) == 2 and len(skipped) == 4
    assert report.num_frames == 2 + 3


def test_directory_reader_shows_progress_and_refuses_files(tmp_path, capsys):
    (tmp_path / "good.bvh").write_text(BVH)
    assert len(load_directory(tmp_path, progress=True).motions) == 1
    with pytest.raises(FileNotFoundError, match="not a folder"):
        load_directory(tmp_path / "good.bvh")


def test_save_by_suffix(tmp_path):
    sk = Skeleton("line", ("a", "b", "c"), (-1, 0, 1), [[0, 1, 0], [0, 0.5, 0], [0, 0.4, 0]],
                  {p: (0,) for p in BODY_PARTS})
    pos = np.repeat(sk.rest_positions()[None], 4, axis=0) + np.linspace(0, 1, 4)[:, None, None] * [1, 0, 0]
    m = Motion(pos, sk, 30.0, labels={"action": "slide"})
    for suffix in (".bvh", ".npz"):
        back = load(save(m, tmp_path / f"m{suffix}"))
        np.testing.assert_allclose(back.positions, m.positions, atol=1e-5)
        assert back.fps == 30.0
    assert load(tmp_path / "m.npz").labels == {"action": "slide"}
    with pytest.raises(ValueError, match=r"\.bvh or \.npz"):
        save(m, tmp_path / "m.fbx")
    write_npz(m, tmp_path / "again.npz")
    assert load(tmp_path / "again.npz").skeleton == sk


def test_directory_reader_passes_array_options_only_to_the_array_reader(tmp_path):
    (tmp_path / "clip.bvh").write_text(BVH)
    np.save(tmp_path / "mine.npy", np.zeros((5, 3, 3), np.float32))
    sk = Skeleton("line", ("a", "b", "c"), (-1, 0, 1), np.zeros((3, 3)), {p: (0,) for p in BODY_PARTS})
    report = load_directory(tmp_path, progress=False, skeleton=sk, fps=10.0)
    assert sorted((m.format, m.fps) for m in report.motions) == [("bvh", 25.0), ("npy", 10.0)]
    assert report.skipped == []
