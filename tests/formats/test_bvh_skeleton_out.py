"""BVH out on the input's skeleton (issue #15 items 1-2).

A Bandai-Namco clip completed by the shipped ``bandai`` model comes back as a BVH file with the input's
hierarchy (``joint_Root`` and End Sites included), names, order, OFFSETs, channels, rotation orders and frame
time, its labels beside it, and positions that a reader (ours and bvhio) puts within 1 mm of the sample's; the
writer reports that distance (the fit residual) and warns above 1 mm. A CMU motion (the CMU data has no BVH
files) comes back on its own skeleton, named ``cmu38``.
"""

from __future__ import annotations

import json
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

from motionsynth.formats import load_directory, read_cmu_expmap
from motionsynth.formats.bvh import (BVHFitWarning, labels_path, read_bvh, write_bvh,
                                     write_bvh_report)
from motionsynth.formats.expmap import CMU_SKELETON
from motionsynth.motion import Motion
from motionsynth.skeleton import Skeleton
from motionsynth.synthesize import SHIPPED, load

BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_elderly_007.bvh"  # a test clip (takes 007-008)
CMU_WALK = "cmu_mocap/test/walking/walking_1.txt"
MM = 1e-3


def shipped(name: str):
    return pytest.mark.skipif(not (SHIPPED[name] / "model.safetensors").is_file(),
                              reason=f"the shipped {name!r} checkpoint is missing from {SHIPPED[name]}")


# ---------------------------------------------------------------------------------------------- an independent look
def header(path: Path) -> tuple[list[list], str]:
    """Every ROOT / JOINT / End Site of a BVH file in order, as [kind, name, depth, offset, channels], and the
    number after ``Frame Time:``; read from the text, not by motionsynth's reader."""
    entries: list[list] = []
    open_blocks: list[list] = []
    pending = None
    lines = path.read_text().splitlines()
    for no, line in enumerate(lines):
        tok = line.split()
        if not tok:
            continue
        if tok[0] == "MOTION":
            frame_time = next(t for t in lines[no:] if t.strip().startswith("Frame Time")).split(":")[1].strip()
            return entries, frame_time
        if tok[0] in ("ROOT", "JOINT"):
            pending = [tok[0], " ".join(tok[1:]), len(open_blocks), None, ()]
        elif tok[:2] == ["End", "Site"]:
            pending = ["End Site", "", len(open_blocks), None, ()]
        elif tok[0] == "{":
            entries.append(pending)
            open_blocks.append(pending)
        elif tok[0] == "}":
            open_blocks.pop()
        elif tok[0] == "OFFSET":
            open_blocks[-1][3] = np.array(tok[1:4], float)
        elif tok[0] == "CHANNELS":
            open_blocks[-1][4] = tuple(tok[2:2 + int(tok[1])])
    raise AssertionError(f"{path}: no MOTION line")


def assert_same_hierarchy(mine: Path, theirs: Path) -> None:
    a, ta = header(mine)
    b, tb = header(theirs)
    assert [(k, n, d, c) for k, n, d, _, c in a] == [(k, n, d, c) for k, n, d, _, c in b]
    for (_, name, _, off_a, _), (_, _, _, off_b, _) in zip(a, b):
        np.testing.assert_allclose(off_a, off_b, atol=1e-6, err_msg=name)
    assert ta == tb and float(ta) == float(tb)


def distance(a: Motion, b: Motion) -> np.ndarray:
    assert a.skeleton.joint_names == b.skeleton.joint_names
    return np.linalg.norm(a.positions.astype(np.float64) - b.positions, axis=-1)


# ---------------------------------------------------------------------------------------------- Bandai-Namco
@pytest.fixture(scope="module")
def bandai_model():
    return load("bandai")


@pytest.fixture(scope="module")
def bandai_clip(data_root) -> Motion:
    return read_bvh(data_root / BANDAI_CLIP)[:96]


@shipped("bandai")
@pytest.mark.parametrize("spec", ["inbetween:10:30", "joints:left_arm", "random:0.5:seed=1"])
def test_a_bandai_completion_comes_back_on_the_inputs_skeleton(tmp_path, data_root, bandai_model, bandai_clip,
                                                               spec):
    """The input's 22 joints (joint_Root, which the model's skeleton drops, included) and End Sites, names,
    order, OFFSETs, six channels a joint, ZXY rotations, ``Frame Time: 0.0333333``; the labels; positions within
    1 mm of the sample's, by our reader and by bvhio; the residual reported is that distance."""
    labels = bandai_clip.labels
    assert labels == {"action": "walk", "style": "elderly"}
    samples = bandai_model.complete(bandai_clip, spec, action=labels["action"], style=labels["style"],
                                    samples=2, seed=0)
    for k, sample in enumerate(samples):
        assert sample.extras["bvh_hierarchy"] is bandai_clip.extras["bvh_hierarchy"]
        assert sample.labels == labels
        with warnings.catch_warnings():
            warnings.simplefilter("error", BVHFitWarning)
            report = write_bvh_report(sample, tmp_path / f"sample_{k}.bvh")
        assert report.layout == "hierarchy" and report.ok
        assert_same_hierarchy(report.path, data_root / BANDAI_CLIP)
        assert header(report.path)[0][0][:2] == ["ROOT", "joint_Root"]

        back = read_bvh(report.path)
        assert back.skeleton.name == "bandai21" and back.fps == 30.0 and back.num_frames == sample.num_frames
        assert back.labels == labels and json.loads(report.labels_path.read_text()) == labels
        err = distance(back, sample)
        assert err.max() <= 1 * MM
        assert report.residual_max == pytest.approx(err.max(), abs=1e-6)
        assert report.residual_mean == pytest.approx(err.mean(), abs=1e-6)
        # the given entries are the clip's: the file reproduces them too
        mask = sample.extras["mask"]
        assert np.array_equal(sample.positions[mask], bandai_clip.positions[mask])
        if k == 0:
            _assert_bvhio_reads(report.path, sample, frames=(0, 20, sample.num_frames - 1))
        # the sample is a pose of the rigid skeleton: rotations alone carry it, on the input's layout with
        # `rigid=True` and on the model's own (no position channels below the root)
        with warnings.catch_warnings():
            warnings.simplefilter("error", BVHFitWarning)
            rigid = write_bvh_report(sample, tmp_path / f"rigid_{k}.bvh", rigid=True)
            own = write_bvh_report(_on_its_own_skeleton(sample), tmp_path / f"own_{k}.bvh")
        assert rigid.residual_max <= 1 * MM and own.residual_max <= 1 * MM, (rigid.summary(), own.summary())
        assert _translated(own.path) == ["Hips"]


def _on_its_own_skeleton(sample: Motion) -> Motion:
    """The sample without the input's BVH layout: written on the model's skeleton."""
    extras = {k: v for k, v in sample.extras.items() if k != "bvh_hierarchy"}
    return Motion(sample.positions, sample.skeleton, sample.fps, labels=dict(sample.labels), extras=extras)


def _translated(path: Path) -> list[str]:
    """The joints of a BVH file that have position channels."""
    return [n for _, n, _, _, ch in header(path)[0] if any(c.endswith("position") for c in ch)]


def _assert_bvhio_reads(path: Path, motion: Motion, frames) -> None:
    """bvhio, an independent reader, puts every joint within 1 mm of the motion's positions."""
    pytest.importorskip("bvhio")
    import bvhio

    root = bvhio.readAsHierarchy(str(path))
    layout = root.layout()
    names = [j.Name for j, _, _ in layout]
    idx = [names.index(n) for n in motion.skeleton.joint_names]
    for f in frames:
        root.loadPose(f)
        theirs = np.array([list(layout[i][0].PositionWorld) for i in idx]) * 0.01  # the file is in cm
        assert np.linalg.norm(theirs - motion.positions[f], axis=-1).max() <= 1 * MM


@shipped("bandai")
def test_predict_carries_the_inputs_layout_and_a_rigid_file_reports_its_residual(tmp_path, bandai_model,
                                                                                  bandai_clip):
    """The thin forms build their own request: it keeps the input's layout. ``rigid=True`` writes the OFFSETs
    into the position channels below the root (the rotations alone carry the motion): the file can then not
    follow the synthesised joints exactly, and the report says by how much (never hidden)."""
    sample = bandai_model.predict(bandai_clip[:40], frames=24, samples=1, seed=0)[0]
    assert sample.num_frames == 64 and sample.extras["bvh_hierarchy"] is bandai_clip.extras["bvh_hierarchy"]
    exact = write_bvh_report(sample, tmp_path / "exact.bvh")
    assert exact.residual_max <= 1 * MM
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        rigid = write_bvh_report(sample, tmp_path / "rigid.bvh", rigid=True)
        path = write_bvh(sample, tmp_path / "rigid_again.bvh", rigid=True)
    back = read_bvh(rigid.path)
    err = distance(back, sample)
    assert rigid.residual_max == pytest.approx(err.max(), abs=1e-6)
    assert err[:40].max() <= 1 * MM  # the given frames are a rigid skeleton's: reproduced
    assert rigid.bone_mismatch <= 1 * MM  # bones held to the file's lengths
    lines = rigid.path.read_text().splitlines()
    first = np.array(lines[lines.index("MOTION") + 3].split(), float)
    np.testing.assert_allclose(first[12:15], header(rigid.path)[0][2][3], atol=1e-6)  # Spine's channels = OFFSET
    # the synthesised joints keep the rest arrangement of every sibling set (the projection's rigid finish):
    # the rotations alone reproduce the sample, and nothing is warned about
    assert rigid.ok and err.max() <= 1 * MM, rigid.summary()
    assert not [w for w in caught if issubclass(w.category, BVHFitWarning)] and path.is_file()


@shipped("bandai")
def test_complete_cli_writes_the_inputs_skeleton_and_prints_the_residual(capsys, tmp_path, data_root):
    from motionsynth.cli import main

    clip = data_root / BANDAI_CLIP
    code = main(["complete", str(clip), "--checkpoint", "bandai", "--mask", "inbetween:10:30", "--frames", "0:80",
                 "--samples", "1", "--seed", "0", "--bvh", "--render", "none", "--out", str(tmp_path), "--quiet"])
    out = capsys.readouterr()
    assert code == 0, out.err
    assert re.search(r"sample_1\.bvh: on the input's BVH skeleton; BVH fit residual max 0\.\d+ mm", out.out)
    assert "warning" not in out.err
    assert_same_hierarchy(tmp_path / "sample_1.bvh", clip)
    assert read_bvh(tmp_path / "sample_1.bvh").labels == {"action": "walk", "style": "elderly"}
    assert f"wrote {tmp_path / 'sample_1.labels.json'}" in out.out

    code = main(["export", str(clip), "--out", str(tmp_path / "again.bvh")])
    out = capsys.readouterr()
    assert code == 0, out.err
    assert "again.bvh: on the input's BVH skeleton; BVH fit residual max 0.000 mm" in out.out
    assert_same_hierarchy(tmp_path / "again.bvh", clip)


# ---------------------------------------------------------------------------------------------- CMU
def test_a_cmu_motion_round_trips_on_its_own_skeleton(tmp_path, data_root):
    """CMU-Mocap's files are exp-map tables, not BVH: written on the skeleton ``cmu38`` (rotations only below the
    root), the BVH reads back as ``cmu38`` with its body parts, its labels, and positions within 1 mm."""
    cmu = read_cmu_expmap(data_root / CMU_WALK)[1:241]
    report = write_bvh_report(cmu, tmp_path / "walk.bvh")
    assert report.layout == "skeleton" and report.residual_max <= 1 * MM
    back = read_bvh(report.path)
    assert back.skeleton.name == "cmu38" and back.skeleton.same_structure(CMU_SKELETON)
    assert back.skeleton.parts == CMU_SKELETON.parts
    assert back.labels == {"action": "walking"} and back.fps == 120.0
    err = distance(back, cmu)
    assert err.max() <= 1 * MM and report.residual_max == pytest.approx(err.max(), abs=1e-6)
    entries, frame_time = header(report.path)
    assert float(frame_time) == pytest.approx(1 / 120)
    moving = [n for kind, n, _, _, ch in entries if any(c.endswith("position") for c in ch)]
    assert moving == ["hips"]  # no translation channels on the hands, lfoot or the toe sites


@pytest.fixture(scope="module")
def cmu_model():
    return load("cmu")


@shipped("cmu")
@pytest.mark.parametrize("spec", ["inbetween:10:30", "predict:24", "random:0.5:seed=1", "keyframes:8",
                                  "joints:left_arm"])
@pytest.mark.parametrize("fps", [60, 120])
def test_a_cmu_completion_reads_back_for_the_cmu_model(tmp_path, data_root, cmu_model, spec, fps):
    """Samples of the shipped CMU model (CMU ``walking_1`` at the model's 60 fps and at its own 120 Hz): their
    BVH reads back on the model's skeleton (the model takes it), with rotations only below the root, within
    1 mm of the sample (issue #15: the projection's rigid finish; 0.5-3.6 mm before), and the residual reported
    is what a reader finds."""
    synth = cmu_model
    clip = read_cmu_expmap(data_root / CMU_WALK)[1:161]
    clip = clip.resample(synth.fps) if fps == 60 else clip
    for k, sample in enumerate(synth.complete(clip, spec, action="walking", samples=2, seed=0)):
        assert "bvh_hierarchy" not in sample.extras
        with warnings.catch_warnings():
            warnings.simplefilter("error", BVHFitWarning)
            report = write_bvh_report(sample, tmp_path / f"sample_{k}.bvh")
        back = read_bvh(report.path)
        synth.check_motion(back)
        assert back.skeleton.name == "cmu38" and back.labels == {"action": "walking"}
        err = distance(back, sample)
        assert report.residual_max == pytest.approx(err.max(), abs=1e-6)
        assert report.residual_max <= 1 * MM, report.summary()
        assert _translated(report.path) == ["hips"]
        mask = sample.extras["mask"]
        assert np.array_equal(sample.positions[mask], clip.positions[mask])  # given entries bit-exact


@pytest.mark.parametrize("name,action,root", [("bandai", "walk", "Hips"), ("cmu", "walking", "hips")])
def test_generated_walking_is_a_pose_of_the_models_skeleton(tmp_path, name, action, root):
    """5 s of walking generated by each shipped model (nothing given, so the model's own layout: position
    channels on the root only): the BVH lands within 1 mm of every sample (issue #15 measured 74-103 mm for
    ``bandai``, whose hips and chest carry three bones each, and 0.8-3.1 mm for ``cmu`` before the projection's
    rigid finish)."""
    if not (SHIPPED[name] / "model.safetensors").is_file():
        pytest.skip(f"the shipped {name!r} checkpoint is missing")
    synth = load(name)
    for k, sample in enumerate(synth.generate(action=action, seconds=5.0, samples=2, seed=0)):
        with warnings.catch_warnings():
            warnings.simplefilter("error", BVHFitWarning)
            report = write_bvh_report(sample, tmp_path / f"gen_{k}.bvh")
        assert report.layout == "skeleton" and report.residual_max <= 1 * MM, report.summary()
        assert _translated(report.path) == [root]
        back = read_bvh(report.path)
        assert distance(back, sample).max() == pytest.approx(report.residual_max, abs=1e-6)


# ---------------------------------------------------------------------------------------------- the writer
def _chain(stretch: float = 0.0) -> Motion:
    """A three-joint arm swinging for 20 frames; ``stretch`` m added to the forearm over the clip."""
    sk = Skeleton("arm", ("root", "elbow", "hand"), (-1, 0, 1), np.array([[0, 1, 0], [0.3, 0, 0], [0.25, 0, 0]]))
    t = np.linspace(0, 1, 20)
    a = 0.8 * np.sin(2 * np.pi * t)
    elbow = np.stack([0.3 * np.cos(a), 1 + 0.3 * np.sin(a), np.zeros_like(a)], axis=1)
    fore = 0.25 + stretch * t
    hand = elbow + np.stack([fore * np.cos(2 * a), fore * np.sin(2 * a), np.zeros_like(a)], axis=1)
    root = np.broadcast_to([0.0, 1.0, 0.0], (20, 3))
    return Motion(np.stack([root, elbow, hand], axis=1), sk, 30.0, labels={"action": "wave"})


def test_a_residual_above_a_millimetre_is_warned_about(tmp_path):
    """A forearm that grows by 4 cm cannot be a BVH bone: the writer keeps rotations only (no translation
    channel appears on the hand), and says how far the file lands, with a warning."""
    motion = _chain(stretch=0.04)
    with pytest.warns(BVHFitWarning, match=r"lands up to \d+\.\d mm \(hand, frame \d+.*bones differ"):
        write_bvh(motion, tmp_path / "stretch.bvh")
    report = write_bvh_report(motion, tmp_path / "stretch.bvh")
    assert not report.ok and 15 * MM < report.residual_max < 25 * MM and report.worst_joint == "hand"
    assert "BVH fit residual max" in report.summary()
    assert [n for _, n, _, _, ch in header(report.path)[0] if any(c.endswith("position") for c in ch)] == ["root"]
    # asked for, the hand's translation is written and the file is exact again
    asked = write_bvh_report(motion, tmp_path / "asked.bvh", translated_joints=["hand"])
    assert asked.ok and asked.warning() is None
    good = write_bvh_report(_chain(), tmp_path / "rigid.bvh")
    assert good.ok and good.residual_max < 1e-5


def test_z_up_hierarchy_units_and_frame_time_are_kept(tmp_path):
    """A Z-up file in metres is written back in metres, Z up, with its OFFSETs; a motion at another rate gets
    its own frame time."""
    text = ("HIERARCHY\nROOT base\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Xrotation "
            "Yrotation Zrotation\n\tJOINT tip\n\t{\n\t\tOFFSET 0 0 0.5\n\t\tCHANNELS 3 Xrotation Yrotation "
            "Zrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0.2 0 0\n\t\t}\n\t}\n}\nMOTION\nFrames: 4\n"
            "Frame Time: 0.04\n")
    text += "\n".join(f"0.1 {0.2 * f} 1.0 {10 * f} 0 {5 * f} 0 {20 * f} 0" for f in range(4)) + "\n"
    src = tmp_path / "zup.bvh"
    src.write_text(text)
    motion = read_bvh(src, up="z", unit="m")
    assert motion.fps == 25.0
    out = write_bvh_report(motion, tmp_path / "out.bvh")
    assert out.ok
    assert_same_hierarchy(out.path, src)
    back = read_bvh(out.path, up="z", unit="m")
    assert distance(back, motion).max() < 1e-5
    slow = write_bvh_report(motion.resample(12.5), tmp_path / "slow.bvh")
    assert header(slow.path)[1] == "0.08"


def test_labels_beside_the_file_are_read_and_not_skipped(tmp_path):
    folder = tmp_path / "clips"
    write_bvh(_chain(), folder / "wave.bvh")
    assert labels_path(folder / "wave.bvh") == folder / "wave.labels.json"
    report = load_directory(folder, progress=False)
    assert [m.labels for m in report.motions] == [{"action": "wave"}] and report.skipped == []
    # a motion without labels removes a stale side file rather than inherit it
    bare = _chain()
    bare.labels = {}
    write_bvh(bare, folder / "wave.bvh")
    assert not (folder / "wave.labels.json").exists() and read_bvh(folder / "wave.bvh").labels == {}
