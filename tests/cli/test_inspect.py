"""``motionsynth inspect`` and ``motionsynth export`` / ``convert``."""

import json
import shutil

import numpy as np
import pytest

from motionsynth.cli import main
from motionsynth.formats import load

BANDAI_CLIP = "bandai_namco_2/data/dataset-2_run_feminine_002.bvh"


def run(capsys, *argv):
    code = main(list(map(str, argv)))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_inspect_a_file(capsys, data_root):
    code, out, _ = run(capsys, "inspect", data_root / BANDAI_CLIP)
    assert code == 0
    assert "bvh" in out and "30 fps" in out and "21 (skeleton bandai21)" in out and "action=run" in out
    code, out, _ = run(capsys, "inspect", data_root / BANDAI_CLIP, "--json")
    info = json.loads(out)
    assert info["format"] == "bvh" and info["fps"] == 30.0 and info["joints"] == 21
    assert info["labels"] == {"action": "run", "style": "feminine"}
    assert info["duration_s"] == pytest.approx(info["frames"] / 30.0, abs=1e-3)


@pytest.mark.slow
def test_inspect_cmu_counts_clips_and_frames_by_action(capsys, data_root):
    code, out, _ = run(capsys, "inspect", data_root / "cmu_mocap", "--json")
    assert code == 0
    s = json.loads(out)
    assert s["clips"] == 96 and s["frames"] == 67870 and s["fps"] == {"120": 96}
    actions = s["by_label"]["action"]
    assert actions["walking"]["clips"] == 6 and actions["walking_extra"]["clips"] == 58
    assert sum(a["clips"] for a in actions.values()) == 96
    assert sum(a["frames"] for a in actions.values()) == 67870
    assert {item["path"].rsplit("/", 1)[-1] for item in s["skipped"]} == {"MISSING_FILES.txt", "PROVENANCE.txt",
                                                                           "skeleton.json"}
    assert all(item["reason"] for item in s["skipped"])


@pytest.mark.slow
def test_inspect_bandai_counts_by_action_and_style(capsys, data_root):
    code, out, _ = run(capsys, "inspect", data_root / "bandai_namco_2", "--json")
    assert code == 0
    s = json.loads(out)
    assert s["clips"] == 560
    by = s["by_label"]
    assert len(by["action"]) == 10 and len(by["style"]) == 7
    assert all(v["clips"] == 56 for v in by["action"].values())
    assert all(v["clips"] == 80 for v in by["style"].values())
    assert sum(v["frames"] for v in by["style"].values()) == s["frames"]
    assert len(s["motions"]) == 560


def test_inspect_a_folder_as_text_lists_skipped_files(capsys, tmp_path, data_root):
    shutil.copy(data_root / BANDAI_CLIP, tmp_path)  # labels from the file name
    (tmp_path / "broken.bvh").write_text("HIERARCHY\nROOT x\n{\n  OFFSET 0 0\n}\nMOTION\n")
    code, out, _ = run(capsys, "inspect", tmp_path, "--files")
    assert code == 0
    assert "1 clips" in out and "by action:" in out and "skipped: 1 file(s)" in out
    assert "broken.bvh" in out and "line 5" in out and "action=run" in out


def test_inspect_refuses_what_is_not_there(capsys, tmp_path):
    code, _, err = run(capsys, "inspect", tmp_path / "nothing.bvh")
    assert code == 2 and "no such file" in err
    (tmp_path / "x.npy").write_bytes(b"")
    np.save(tmp_path / "x.npy", np.zeros((4, 3, 3)))
    code, _, err = run(capsys, "inspect", tmp_path / "x.npy")
    assert code == 2 and "--skeleton" in err and "--fps" in err


@pytest.mark.parametrize("fmt", ["bvh", "npz", "json"])
def test_export_writes_each_format(capsys, tmp_path, data_root, fmt):
    src = data_root / BANDAI_CLIP
    out = tmp_path / f"clip.{fmt}"
    code, stdout, _ = run(capsys, "export", src, "--out", out)
    assert code == 0 and out.is_file() and f"wrote {out}" in stdout
    original = load(src)
    if fmt == "json":
        back = np.array(json.loads(out.read_text())["positions"])
    else:
        back = load(out).positions
    assert np.abs(back - original.positions).max() < 1e-3


def test_convert_alias_and_rotation_order(capsys, tmp_path, data_root):
    out = tmp_path / "xyz.bvh"
    code, _, _ = run(capsys, "convert", data_root / BANDAI_CLIP, "--out", out, "--format", "bvh",
                     "--rotation-order", "XYZ")
    assert code == 0
    channel_lines = [line.split()[2:] for line in out.read_text().splitlines() if "CHANNELS" in line]
    assert all(c[-3:] == ["Xrotation", "Yrotation", "Zrotation"] for c in channel_lines)
    code, _, err = run(capsys, "export", data_root / BANDAI_CLIP, "--out", tmp_path / "x.fbx")
    assert code == 2 and "--format" in err
    code, _, err = run(capsys, "export", data_root / BANDAI_CLIP, "--out", tmp_path / "x.npz",
                       "--rotation-order", "XYZ")
    assert code == 2 and "bvh only" in err


def test_inspect_a_folder_with_nothing_readable_is_an_error(capsys, tmp_path):
    (tmp_path / "broken.bvh").write_text("HIERARCHY\nROOT x\n{\n  OFFSET 0 0\n}\nMOTION\n")
    code, out, err = run(capsys, "inspect", tmp_path)
    assert code == 2 and "broken.bvh" in out and "line 5" in out  # the summary still lists every skipped file
    assert err.strip().splitlines() == [f"motionsynth inspect: error: {tmp_path}: no readable motion file: all 1 "
                                        "file(s) were skipped (the list above gives each reason)"]
    empty = tmp_path / "empty"
    empty.mkdir()
    code, _, err = run(capsys, "inspect", empty, "--json")
    assert code == 2 and "the folder holds no files" in err
