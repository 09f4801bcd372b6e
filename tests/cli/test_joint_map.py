"""``motionsynth complete --joint-map`` and ``motionsynth joint-map`` on a Bandai-Namco clip as a Mixamo-style rig
(renamed joints, End Sites turned into named joints; see tests/test_rig.py)."""

import json
import re

import numpy as np
import pytest

from motionsynth.cli import main
from motionsynth.formats import load
from motionsynth.synthesize import SHIPPED
from test_rig import BANDAI_CLIP, MIXAMO, mixamo_bvh

pytestmark = pytest.mark.skipif(not (SHIPPED["bandai"] / "model.safetensors").is_file(),
                                reason="the shipped Bandai checkpoint is missing")


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture
def rig(data_root, tmp_path):
    return mixamo_bvh(data_root / BANDAI_CLIP, tmp_path / "mixamo.bvh")


def test_complete_with_the_automatic_map_writes_the_users_rig(capsys, tmp_path, rig):
    code, out, err = run(capsys, "complete", rig, "--checkpoint", "bandai", "--mask", "inbetween:10:30",
                         "--frames", "0:96", "--joint-map", "auto", "--samples", "2", "--bvh", "--render", "none",
                         "--out", tmp_path / "out", "--quiet")
    assert code == 0, err
    assert "joint map (auto): 21 of the rig's 26 joints onto 'bandai21'" in out
    assert "extra (carried): mixamorig:HeadTop_End" in out
    for k in (1, 2):  # the file reproduces the sample to well under a millimetre (float32 rounding of the angles)
        residual = re.search(rf"sample_{k}.bvh: on the input's BVH skeleton; BVH fit residual max ([0-9.]+) mm", out)
        assert residual is not None and float(residual.group(1)) <= 0.01, out
    source = load(rig)
    for k in (1, 2):
        back = load(tmp_path / "out" / f"sample_{k}.bvh")
        assert back.skeleton.joint_names == source.skeleton.joint_names
        h_in, h_out = source.extras["bvh_hierarchy"], back.extras["bvh_hierarchy"]
        assert [(j.name, j.channels) for j in h_out.joints] == [(j.name, j.channels) for j in h_in.joints]
        sample = load(tmp_path / "out" / f"sample_{k}.npz")
        mask = sample.extras["mask"]
        assert mask.shape == (96, 26) and mask[:10].all() and not mask[10:40].any()
        assert np.array_equal(sample.positions[mask], source.positions[:96][mask])
        info = json.loads(str(np.load(tmp_path / "out" / f"sample_{k}.npz")["synthesis"]))
        assert info["joint_map"]["mixamorig:Spine1"] == "Chest"


def test_joint_map_command_writes_a_map_to_edit(capsys, tmp_path, rig):
    code, out, err = run(capsys, "joint-map", rig, "--checkpoint", "bandai", "--out", tmp_path / "map.json")
    assert code == 0, err
    assert "mixamorig:LeftUpLeg" in out and "->  UpperLeg_L" in out
    assert "(extra: carried by mixamorig:Head)" in out
    record = json.loads((tmp_path / "map.json").read_text())
    assert record == {**{"mixamorig:" + v: k for k, v in MIXAMO.items()},
                      **{k: None for k in record if k.endswith(("_End", "Middle1"))}}
    # edited: the chest left out, so the model synthesises it and the rig's Spine1 is carried
    record["mixamorig:Spine1"] = None
    (tmp_path / "map.json").write_text(json.dumps(record))
    code, out, err = run(capsys, "complete", rig, "--checkpoint", "bandai", "--mask", "predict:20", "--frames",
                         "0:64", "--joint-map", tmp_path / "map.json", "--samples", "1", "--render", "none",
                         "--out", tmp_path / "out", "--quiet")
    assert code == 0, err
    assert f"joint map ({tmp_path / 'map.json'}): 20 of the rig's 26 joints" in out
    assert "model joints missing (synthesised): Chest" in out


def test_errors_name_the_joint_map_and_the_file(capsys, tmp_path, rig):
    code, _, err = run(capsys, "complete", rig, "--checkpoint", "bandai", "--mask", "predict:20", "--render",
                       "none", "--out", tmp_path / "out")
    assert code == 2 and "--joint-map auto" in err and "mixamorig:Hips" in err
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    code, _, err = run(capsys, "complete", rig, "--checkpoint", "bandai", "--mask", "predict:20", "--joint-map",
                       bad, "--render", "none", "--out", tmp_path / "out")
    assert code == 2 and f"{bad}: not a JSON joint map" in err
    bad.write_text(json.dumps({"mixamorig:Hips": "Pelvis"}))
    code, _, err = run(capsys, "joint-map", rig, "--checkpoint", "bandai", "--map", bad)
    assert code == 2 and "'mixamorig:Hips' maps to 'Pelvis', which the model's skeleton 'bandai21' does not have" in err
