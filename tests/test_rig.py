"""Any humanoid rig (issue #15, item 5): joint maps onto a model's skeleton (`motionsynth.rig`) and completion
through them (`Synthesizer.complete(..., joint_map=...)`), on rigs made from real files: a Bandai-Namco clip as a
Mixamo-style rig (renamed joints, End Sites turned into named joints), the same at 0.8x size, a CMU clip with
renamed joints and a map file, and the ways a map can fail."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

import motionsynth
from motionsynth import formats
from motionsynth.errors import RigError, SynthesisError
from motionsynth.motion import Motion
from motionsynth.rig import auto_joint_map, joint_map_from_dict, joint_parts, normalise, resolve_joint_map
from motionsynth.skeleton import Skeleton, ancestors
from motionsynth.synthesize import SHIPPED

pytestmark = pytest.mark.skipif(not all((SHIPPED[k] / "model.safetensors").is_file() for k in ("cmu", "bandai")),
                                reason="the shipped checkpoints are missing")

BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_elderly_007.bvh"
CMU_CLIP = "cmu_mocap/test/walking/walking_1.txt"
SPECS = ("inbetween:10:30", "joints:left_arm", "random:0.5", "predict:20", "keyframes:8")


MIXAMO = dict(Hips='Hips', Spine='Spine', Chest='Spine1', Neck='Neck', Head='Head', Shoulder_L='LeftShoulder',
              UpperArm_L='LeftArm', LowerArm_L='LeftForeArm', Hand_L='LeftHand', Shoulder_R='RightShoulder',
              UpperArm_R='RightArm', LowerArm_R='RightForeArm', Hand_R='RightHand', UpperLeg_L='LeftUpLeg',
              LowerLeg_L='LeftLeg', Foot_L='LeftFoot', Toes_L='LeftToeBase', UpperLeg_R='RightUpLeg',
              LowerLeg_R='RightLeg', Foot_R='RightFoot', Toes_R='RightToeBase')
# End Sites of these joints become named joints, OFFSET along the parent's bone axis (file units, cm)
ENDS = {"Head": ("HeadTop_End", 10.0), "Hand_L": ("LeftHandMiddle1", 8.0), "Hand_R": ("RightHandMiddle1", -8.0),
        "Toes_L": ("LeftToe_End", 5.0), "Toes_R": ("RightToe_End", -5.0)}


def mixamo_bvh(src, dst, scale=1.0, prefix="mixamorig:"):
    """A Bandai-Namco BVH as a Mixamo-style rig: joints renamed, End Sites turned into named joints with 3
    rotation channels (zero), every OFFSET and position value times ``scale``."""
    lines = Path(src).read_text().splitlines()
    out, chans, current, stack = [], [], None, []
    i = 0
    motion = lines.index("MOTION")
    while i < motion:
        line = lines[i]
        s = line.strip()
        m = re.match(r"(ROOT|JOINT)\s+(\S+)", s)
        if m:
            current = m.group(2)
            stack.append(current)
            new = prefix + MIXAMO[current] if current in MIXAMO else current
            out.append(line.replace(current, new))
        elif s.startswith("OFFSET"):
            vals = [float(v) * scale for v in s.split()[1:]]
            out.append(line[: len(line) - len(line.lstrip())] + "OFFSET " + " ".join(f"{v:.6f}" for v in vals))
        elif s.startswith("CHANNELS"):
            names = s.split()[2:]
            chans.append((stack[-1], names))
            out.append(line)
        elif s == "End Site":
            parent = stack[-1]
            pad = line[: len(line) - len(line.lstrip())]
            if parent in ENDS:
                name, length = ENDS[parent]
                out += [f"{pad}JOINT {prefix}{name}", f"{pad}{{", f"{pad}\tOFFSET {length * scale:.6f} 0.000000 0.000000",
                        f"{pad}\tCHANNELS 3 Zrotation Xrotation Yrotation", f"{pad}\tEnd Site", f"{pad}\t{{",
                        f"{pad}\t\tOFFSET 0.000000 0.000000 0.000000", f"{pad}\t}}", f"{pad}}}"]
                chans.append((name, ["Zrotation", "Xrotation", "Yrotation"]))
                i += 4  # End Site, {, OFFSET, }
                continue
            out.append(line)
        elif s == "}":
            if lines[i - 1].strip().startswith("OFFSET") and lines[i - 2].strip() == "{" and lines[i - 3].strip() == "End Site":
                pass  # closing an End Site
            else:
                stack.pop()
            out.append(line)
        else:
            out.append(line)
        i += 1
    out += lines[motion:motion + 3]
    # frame lines: position values scaled, 3 zeros inserted after the channels of every parent of a new joint
    order = [j for j, _ in chans]
    for line in lines[motion + 3:]:
        if not line.strip():
            continue
        vals = line.split()
        col, row = 0, []
        for j, names in chans:
            if j in [e for e, _ in ENDS.values()]:
                row += ["0", "0", "0"]
                continue
            for c in names:
                v = float(vals[col])
                row.append(f"{v * scale:.6f}" if c.endswith("position") else vals[col])
                col += 1
        assert col == len(vals)
        out.append(" ".join(row))
    Path(dst).write_text("\n".join(out) + "\n")
    return Path(dst)


def mixamo_name(bandai_joint: str) -> str:
    return "mixamorig:" + MIXAMO[bandai_joint]


@pytest.fixture(scope="module")
def bandai():
    return motionsynth.load("bandai")


@pytest.fixture(scope="module")
def cmu():
    return motionsynth.load("cmu")


@pytest.fixture(scope="module")
def rigs(data_root, tmp_path_factory):
    """The Bandai clip (first 96 frames), and as Mixamo-style BVH files at 1x and 0.8x, read back."""
    folder = tmp_path_factory.mktemp("rigs")
    src = data_root / BANDAI_CLIP
    full = mixamo_bvh(src, folder / "mixamo.bvh")
    small = mixamo_bvh(src, folder / "mixamo_08.bvh", scale=0.8)
    return {"original": formats.load(src)[:96], "mixamo": formats.load(full)[:96], "small": formats.load(small)[:96],
            "mixamo_path": full, "folder": folder}


def columns(rig: Motion, original: Motion) -> list[int]:
    return [rig.skeleton.joint_names.index(mixamo_name(n)) for n in original.skeleton.joint_names]


# ---------------------------------------------------------------------------------------------- names
@pytest.mark.parametrize("name, expected", [
    ("mixamorig:LeftUpLeg", ("left", "thigh")), ("mixamorig:LeftLeg", ("left", "shin")),
    ("RightForeArm", ("right", "forearm")), ("Bip01 L Thigh", ("left", "thigh")), ("calf_r", ("right", "shin")),
    ("upperarm_l", ("left", "upperarm")), ("joint_Hips", (None, "pelvis")), ("pelvis", (None, "pelvis")),
    ("lknee", ("left", "shin")), ("thigh.L", ("left", "thigh")), ("l_elbow", ("left", "forearm")),
    ("Toes_R", ("right", "toe")), ("LeftToe_End", ("left", "toe_end")), ("HeadTop_End", (None, "head_end")),
    ("Clavicle_L", ("left", "clavicle")), ("LeftWrist", ("left", "hand")), ("ball_l", ("left", "toe")),
])
def test_names_are_read_as_parts(name, expected):
    sk = Skeleton("one", [name], [-1], np.zeros((1, 3)))
    assert joint_parts(sk)[0] == expected
    assert normalise("mixamorig:Left_Up-Leg") == "leftupleg"


def test_shoulder_hand_and_foot_are_read_in_the_rigs_context(cmu):
    # CMU: lshoulder is the upper arm (no other upper-arm joint), lhand the palm after lwrist, lfoot the ball
    parts = dict(zip(cmu.skeleton.joint_names, joint_parts(cmu.skeleton)))
    assert parts["lshoulder"] == ("left", "upperarm") and parts["lhand"] == ("left", "palm")
    assert parts["lfoot"] == ("left", "toe") and parts["lankle"] == ("left", "foot")
    mix = Skeleton("m", ["Hips", "LeftShoulder", "LeftArm"], [-1, 0, 1], np.ones((3, 3)))
    assert joint_parts(mix)[1] == ("left", "clavicle")


# ---------------------------------------------------------------------------------------------- (1) Mixamo rig
def test_the_automatic_map_of_a_mixamo_rig(bandai, rigs):
    rig = rigs["mixamo"]
    jm = auto_joint_map(rig.skeleton, bandai.skeleton)
    assert {u: m for u, m in jm.pairs.items()} == {mixamo_name(n): n for n in bandai.skeleton.joint_names}
    assert sorted(jm.extra) == sorted("mixamorig:" + e for e, _ in ENDS.values())
    assert jm.missing == []
    assert "21 of the rig's 26 joints" in jm.summary() and "mixamorig:HeadTop_End" in jm.summary()


def test_a_foreign_rig_without_a_map_is_refused_with_what_to_do(bandai, rigs):
    with pytest.raises(SynthesisError) as e:
        bandai.complete(rigs["mixamo"], "inbetween:10:30")
    text = str(e.value)
    assert "joint_map='auto'" in text and "--joint-map" in text and "mixamorig:Hips" in text
    assert "model joints the motion lacks: Hips" in text


def test_end_sites_as_named_joints_are_refused_without_a_map_and_named(bandai, rigs, tmp_path):
    # the dataset's own names, but with named end joints: a superset of the model's joints
    path = mixamo_bvh(Path(rigs["original"].source), tmp_path / "ends.bvh", prefix="")
    text = path.read_text()
    for bandai_joint, mixamo in MIXAMO.items():
        text = re.sub(rf"JOINT {mixamo}\n", f"JOINT {bandai_joint}\n", text)
    path.write_text(text)
    rig = formats.load(path)[:64]
    assert set(bandai.skeleton.joint_names) < set(rig.skeleton.joint_names)
    with pytest.raises(SynthesisError, match="joints the model's skeleton lacks: HeadTop_End"):
        bandai.complete(rig, "inbetween:10:30")
    out = bandai.complete(rig, "inbetween:10:30", joint_map="auto", seed=0)[0]
    assert out.skeleton.joint_names == rig.skeleton.joint_names


@pytest.mark.parametrize("spec", SPECS)
def test_completion_on_a_mixamo_rig_is_the_completion_on_the_models(bandai, rigs, spec):
    original, rig = rigs["original"], rigs["mixamo"]
    want = bandai.complete(original, spec, samples=2, seed=0)
    got = bandai.complete(rig, spec, samples=2, seed=0, joint_map="auto")
    cols = columns(rig, original)
    for w, g in zip(want, got):
        assert g.skeleton.joint_names == rig.skeleton.joint_names and g.fps == rig.fps
        d = np.linalg.norm(g.positions[:, cols] - w.positions, axis=-1)  # the same completion (scale 1 +- 1e-7)
        assert (np.percentile(d, 99) < 1e-4 and d.max() < 0.01) if spec.startswith("random") else d.max() < 3e-5
        mask = g.extras["mask"]
        assert mask.shape == (rig.num_frames, rig.num_joints)
        assert np.array_equal(mask[:, cols], w.extras["mask"])
        assert np.array_equal(g.positions[mask], rig.positions[mask])  # given entries unchanged, bit for bit
        assert g.extras["model_sample"].skeleton.same_structure(bandai.skeleton)


def test_extra_joints_are_carried_rigidly(bandai, rigs):
    rig = rigs["mixamo"]
    out = bandai.complete(rig, "joints:left_arm+inbetween:10:30", samples=2, seed=1, joint_map="auto")
    names = rig.skeleton.joint_names
    for parent, (end, length) in ENDS.items():
        e, a = names.index("mixamorig:" + end), names.index(mixamo_name(parent))
        for s in out:
            lengths = np.linalg.norm(s.positions[:, e] - s.positions[:, a], axis=-1)
            assert np.allclose(lengths, abs(length) / 100, atol=1e-5), end
    # the hand's end joint follows the synthesised hand
    e, a = names.index("mixamorig:LeftHandMiddle1"), names.index("mixamorig:LeftHand")
    missing = ~out[0].extras["mask"][:, e]
    assert missing.sum() > 0 and not np.allclose(out[0].positions[missing, e], rig.positions[missing, e])


def test_carrying_reproduces_real_end_joints_from_real_neighbours(bandai, rigs):
    """The carry alone: given the real positions of the mapped joints on frames the mask leaves out, the extra
    joints land near their real positions (a rigid offset in the turning frame of their neighbours)."""
    rig = rigs["mixamo"]
    jm = auto_joint_map(rig.skeleton, bandai.skeleton)
    mask = np.ones(rig.positions.shape[:2], bool)
    mask[10:40] = False
    fit = jm.fit(rig.positions, mask)
    truth = fit.to_model(rig.positions, np.ones_like(mask))[0]
    back = fit.to_user(truth[None], rig.positions, mask)[0]
    err = np.linalg.norm(back - rig.positions, axis=-1)
    mapped = jm.model_of_user >= 0
    assert err[:, mapped].max() < 1e-5
    assert err[:, ~mapped].max() < 0.05  # metres: the turn about a lone bone is not in the positions


def test_written_bvh_is_the_users_rig(bandai, rigs, tmp_path):
    rig = rigs["mixamo"]
    sample = bandai.complete(rig, "joints:left_arm", seed=0, joint_map="auto")[0]
    report = formats.bvh.write_bvh_report(sample, tmp_path / "out.bvh")
    assert report.layout == "hierarchy" and report.residual_max < 1e-4
    back = formats.load(tmp_path / "out.bvh")
    h_in, h_out = rig.extras["bvh_hierarchy"], back.extras["bvh_hierarchy"]
    assert [j.name for j in h_out.joints] == [j.name for j in h_in.joints]
    assert [j.channels for j in h_out.joints] == [j.channels for j in h_in.joints]
    assert back.skeleton.joint_names == rig.skeleton.joint_names
    assert np.abs(back.positions - sample.positions).max() < 1e-4


def test_missing_model_joints_are_synthesised(bandai, rigs):
    """A rig without the chest and the toe bases: the model's Chest and Toes are missing in the mask and come
    back filled, at bone lengths near the model's."""
    rig = rigs["mixamo"]
    names = list(rig.skeleton.joint_names)
    drop = [names.index(mixamo_name(n)) for n in ("Chest", "Toes_L", "Toes_R")]
    keep = [j for j in range(len(names)) if j not in drop]
    parents = []
    for j in keep:
        p = rig.skeleton.parents[j]
        while p in drop:
            p = rig.skeleton.parents[p]
        parents.append(keep.index(p) if p >= 0 else -1)
    pos = rig.positions[:, keep]
    offsets = np.array([pos[0, j] - (pos[0, p] if p >= 0 else 0) for j, p in enumerate(parents)])
    sk = Skeleton("thin", [names[j] for j in keep], parents, offsets)
    thin = Motion(pos, sk, rig.fps)
    jm = resolve_joint_map("auto", sk, bandai.skeleton)
    assert sorted(jm.missing) == ["Chest", "Toes_L", "Toes_R"]
    out = bandai.complete(thin, "inbetween:10:30", samples=2, seed=0, joint_map=jm)
    for s in out:
        model = s.extras["model_sample"]
        assert not model.extras["mask"][:, [bandai.skeleton.index(n) for n in jm.missing]].any()
        bones = bandai.skeleton.bone_lengths(model.positions)
        for n in ("Toes_L", "Toes_R"):
            j = bandai.skeleton.index(n)
            assert abs(np.median(bones[:, j]) - bandai.skeleton.rest_bone_lengths[j]) < 0.02
        assert np.array_equal(s.positions[s.extras["mask"]], thin.positions[s.extras["mask"]])


def test_a_missing_joint_on_several_chains_is_stretched_once(bandai, rigs):
    """Without its Chest, a rig whose upper body is 10 cm longer measures Neck and both shoulders from Spine:
    the model's Chest bone takes the mean of those chains' stretches (about 1.3x), not their product."""
    rig = rigs["mixamo"]
    names = list(rig.skeleton.joint_names)
    chest = names.index(mixamo_name("Chest"))
    keep = [j for j in range(len(names)) if j != chest]
    parents = [rig.skeleton.parents[j] for j in keep]
    parents = [keep.index(rig.skeleton.parents[chest] if p == chest else p) if p >= 0 else -1 for p in parents]
    pos = rig.positions[:, keep].copy()
    spine = keep.index(names.index(mixamo_name("Spine")))
    above = [i for i, j in enumerate(keep) if chest in ancestors(rig.skeleton.parents, j)]
    pos[:, above, 1] += 0.1
    offsets = np.array([pos[0, j] - (pos[0, p] if p >= 0 else 0) for j, p in enumerate(parents)])
    thin = Motion(pos, Skeleton("long", [names[j] for j in keep], parents, offsets), rig.fps)
    jm = resolve_joint_map("auto", thin.skeleton, bandai.skeleton)
    fit = jm.fit(thin.positions, np.ones(thin.positions.shape[:2], bool))
    j = bandai.skeleton.index("Chest")
    factor = fit.rest_lengths()[j] / bandai.skeleton.rest_bone_lengths[j]
    assert spine >= 0 and 1.1 < factor < 1.6, factor  # one stretch (three multiplied gave 2.3)


def test_thin_forms_take_a_joint_map(bandai, rigs):
    original, rig = rigs["original"], rigs["mixamo"]
    cols = columns(rig, original)
    pairs = [(bandai.predict(original[:40], frames=20, seed=0), bandai.predict(rig[:40], frames=20, seed=0,
                                                                              joint_map="auto")),
             (bandai.inbetween(original, 20, 30, seed=0), bandai.inbetween(rig, 20, 30, seed=0, joint_map="auto")),
             (bandai.keyframes(original, every=10, seed=0), bandai.keyframes(rig, every=10, seed=0,
                                                                               joint_map="auto")),
             (bandai.repair_joints(original, ["left_leg"], seed=0),
              bandai.repair_joints(rig, ["left_leg"], seed=0, joint_map="auto"))]
    for want, got in pairs:
        assert np.abs(got[0].positions[:, cols] - want[0].positions).max() < 2e-5
        assert got[0].skeleton.joint_names == rig.skeleton.joint_names
    # the left leg's carried end joint is re-synthesised with it
    mask = pairs[3][1][0].extras["mask"]
    assert not mask[:, rig.skeleton.index("mixamorig:LeftToe_End")].any()


def test_repair_joints_works_the_automatic_map_out_once(bandai, rigs, monkeypatch):
    from motionsynth import rig as rig_module

    calls = []
    made = rig_module.auto_joint_map
    monkeypatch.setattr(rig_module, "auto_joint_map", lambda *a, **k: calls.append(1) or made(*a, **k))
    bandai.repair_joints(rigs["mixamo"][:40], ["left_arm"], seed=0, joint_map="auto")
    assert len(calls) == 1


# ---------------------------------------------------------------------------------------------- (2) scale
@pytest.mark.parametrize("spec", SPECS[:3])
def test_a_smaller_rig_comes_back_at_its_own_scale(bandai, rigs, spec):
    original, small = rigs["original"], rigs["small"]
    want = bandai.complete(original, spec, samples=2, seed=0)
    got = bandai.complete(small, spec, samples=2, seed=0, joint_map="auto")
    cols = columns(small, original)
    for w, g in zip(want, got):
        assert abs(g.extras["rig_scale"] - 1.25) < 1e-5
        d = np.linalg.norm(g.positions[:, cols] - 0.8 * w.positions, axis=-1)
        if spec.startswith("random"):  # the bone projection of a dense random mask magnifies float rounding
            assert np.percentile(d, 99) < 1e-4 and d.max() < 0.01
        else:
            assert d.max() < 3e-5
        mask = g.extras["mask"]
        assert np.array_equal(g.positions[mask], small.positions[mask])
    height = lambda p: np.median(np.ptp(p[:, :, 1], axis=1))
    assert abs(height(got[0].positions[:, cols]) / height(want[0].positions) - 0.8) < 1e-4


# ---------------------------------------------------------------------------------------------- (3) CMU map file
@pytest.fixture(scope="module")
def cmu_rig(data_root, cmu):
    clip = formats.load(data_root / CMU_CLIP).resample(60.0)[:120]
    renamed = {n: f"Bone_{i:02d}_{n.upper()}" for i, n in enumerate(clip.skeleton.joint_names)}
    sk = Skeleton("custom", [renamed[n] for n in clip.skeleton.joint_names], clip.skeleton.parents,
                  clip.skeleton.offsets)
    return clip, Motion(clip.positions, sk, clip.fps, labels=dict(clip.labels)), renamed


def test_a_cmu_rig_with_a_map_file(cmu, cmu_rig, tmp_path):
    clip, rig, renamed = cmu_rig
    path = tmp_path / "map.json"
    path.write_text(json.dumps({v: k for k, v in renamed.items()}))
    for spec in ("inbetween:10:30", "joints:right_arm@20-80"):
        want = cmu.complete(clip, spec, samples=2, seed=0)
        got = cmu.complete(rig, spec, samples=2, seed=0, joint_map=path)
        for w, g in zip(want, got):
            assert g.skeleton.joint_names == rig.skeleton.joint_names
            assert np.abs(g.positions - w.positions).max() < 2e-5
            assert np.array_equal(g.positions[g.extras["mask"]], rig.positions[g.extras["mask"]])
    # the automatic map of these names is refused (nothing to read), and says what to do
    with pytest.raises(RigError, match="too far from the model's skeleton 'cmu38'.*joint-map"):
        cmu.complete(rig, "inbetween:10:30", joint_map="auto")


def test_a_map_saves_and_reads_back(bandai, rigs, tmp_path):
    rig = rigs["mixamo"]
    jm = auto_joint_map(rig.skeleton, bandai.skeleton)
    path = jm.save(tmp_path / "m.json")
    record = json.loads(path.read_text())
    assert record["mixamorig:Spine1"] == "Chest" and record["mixamorig:HeadTop_End"] is None
    again = resolve_joint_map(str(path), rig.skeleton, bandai.skeleton)
    assert dict(again.pairs) == dict(jm.pairs) and again.source == str(path)


def test_a_mixamo_rig_onto_the_cmu_model(cmu, rigs):
    """Another dataset's rig, another model's skeleton: 30 fps Bandai onto the 60 fps CMU model."""
    rig = rigs["mixamo"]
    jm = auto_joint_map(rig.skeleton, cmu.skeleton)
    assert jm.pairs["mixamorig:LeftArm"] == "lshoulder" and jm.pairs["mixamorig:Spine1"] == "thorax"
    assert "lhand" in jm.missing and "lhipjoint_dup" not in jm.missing  # zero-length joints follow their parent
    out = cmu.complete(rig, "inbetween:10:30", samples=1, seed=0, joint_map=jm)[0]
    assert out.fps == 30 and out.num_frames == rig.num_frames
    assert np.array_equal(out.positions[out.extras["mask"]], rig.positions[out.extras["mask"]])
    assert np.isfinite(out.positions).all()


# ---------------------------------------------------------------------------------------------- (4) failures
def test_a_map_naming_unknown_joints(bandai, rigs, tmp_path):
    rig = rigs["mixamo"]
    good = auto_joint_map(rig.skeleton, bandai.skeleton).to_dict(extras=False)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({**good, "mixamorig:LeftHandd": "Hand_L"}))
    with pytest.raises(RigError, match=rf"{re.escape(str(path))}: the rig has no joint 'mixamorig:LeftHandd' "
                                       r"\(did you mean 'mixamorig:LeftHand'"):
        bandai.complete(rig, "inbetween:10:30", joint_map=path)
    path.write_text(json.dumps({**good, "mixamorig:HeadTop_End": "HeadTop"}))
    with pytest.raises(RigError, match="'mixamorig:HeadTop_End' maps to 'HeadTop', which the model's skeleton "
                                       "'bandai21' does not have"):
        bandai.complete(rig, "inbetween:10:30", joint_map=path)
    with pytest.raises(RigError, match="'mixamorig:Hips' and 'mixamorig:Spine' both map to model joint 'Hips'"):
        joint_map_from_dict({"mixamorig:Hips": "Hips", "mixamorig:Spine": "Hips"}, rig.skeleton, bandai.skeleton)
    with pytest.raises(RigError, match="no rig joint maps to the model's root 'Hips'"):
        joint_map_from_dict({"mixamorig:Spine": "Spine"}, rig.skeleton, bandai.skeleton)
    with pytest.raises(RigError, match="mixamorig:LeftLeg -> Head dropped"):
        joint_map_from_dict({**good, "mixamorig:LeftLeg": "Head", "mixamorig:Head": None}, rig.skeleton,
                            bandai.skeleton)


def test_a_map_file_that_is_not_json(bandai, rigs, tmp_path):
    path = tmp_path / "map.json"
    path.write_text("mixamorig:Hips = Hips\n")
    with pytest.raises(RigError, match=rf"{re.escape(str(path))}: not a JSON joint map"):
        bandai.complete(rigs["mixamo"], "inbetween:10:30", joint_map=path)
    path.write_text("[1, 2]")
    with pytest.raises(RigError, match="must be a JSON object"):
        bandai.complete(rigs["mixamo"], "inbetween:10:30", joint_map=path)
    with pytest.raises(RigError, match="no such joint map file"):
        bandai.complete(rigs["mixamo"], "inbetween:10:30", joint_map=tmp_path / "none.json")


def test_a_rig_too_far_from_humanoid(bandai, rigs):
    """A quadruped-like chain of tail and leg joints: refused, naming what matched nothing."""
    names = ["root_body", "tail_1", "tail_2", "front_leg_paw_L", "hind_L_hoof", "wing_R", "neck", "head"]
    parents = [-1, 0, 1, 0, 0, 0, 0, 6]
    sk = Skeleton("beast", names, parents, np.ones((8, 3)) * 0.1)
    beast = Motion(np.random.default_rng(0).normal(size=(20, 8, 3)), sk, 30.0)
    with pytest.raises(RigError) as e:
        bandai.complete(beast, "inbetween:5:10", joint_map="auto")
    text = str(e.value)
    assert "too far from the model's skeleton 'bandai21'" in text and "not its root 'Hips'" in text
    assert "tail_1" in text and "UpperArm_L" in text
    weak = auto_joint_map(sk, bandai.skeleton, strict=False)  # what `motionsynth joint-map` writes to edit
    assert any("too few" in n for n in weak.notes)


def test_joint_map_needs_a_motion(bandai):
    with pytest.raises(SynthesisError, match="joint_map needs a Motion"):
        bandai.complete(np.zeros((10, 21, 3), np.float32), "inbetween:2:3", joint_map="auto")
    with pytest.raises(RigError, match="expected 'auto', the path"):
        resolve_joint_map(3, bandai.skeleton, bandai.skeleton)


def test_the_editors_model_check_takes_a_rig_through_the_automatic_map(bandai, rigs):
    pytest.importorskip("pydantic")
    from motionsynth.web.jobs import Job, run_job
    from motionsynth.web.models import shipped_models

    registry = shipped_models()
    assert [e.name for e in registry.fitting(rigs["original"])] == ["bandai"]  # its own skeleton: as before
    assert not registry.mapped_only(rigs["original"])
    rig = rigs["mixamo"]
    # both models take it through the map; the Bandai model, whose joints the rig covers, is offered first
    assert registry.mapped_only(rig) and [e.name for e in registry.fitting(rig)] == ["bandai", "cmu"]
    assert registry.get("bandai").coverage(rig) == 1.0 > registry.get("cmu").coverage(rig)
    assert registry.get("bandai").misfit(rig) is None
    mask = np.ones(rig.positions.shape[:2], bool)
    mask[20:50] = False
    out = run_job(bandai, Job(task="complete", samples=1, motion=rig, mask=mask, seed=0))
    assert out[0].skeleton.joint_names == rig.skeleton.joint_names
    assert np.array_equal(out[0].positions[mask], rig.positions[mask])


def test_anchors_are_the_nearest_mapped_joint_above_else_the_first_below():
    """`JointMap.anchor` (found in two passes over the tree) is what walking up, then breadth first down, from every
    joint finds, on random trees and mapped sets."""
    from motionsynth.rig import _nearest_mapped
    from motionsynth.skeleton import children_of

    rng = np.random.default_rng(0)
    for _ in range(300):
        J = int(rng.integers(1, 25))
        parents = [-1] + [int(rng.integers(0, j)) for j in range(1, J)]
        mapped = rng.random(J) < rng.random()
        above, below = _nearest_mapped(parents, mapped)
        children = children_of(parents)
        for j in range(J):
            queue, first = list(children[j]), -1
            for k in queue:
                if mapped[k]:
                    first = k
                    break
                queue.extend(children[k])
            assert above[j] == next((a for a in ancestors(parents, j)[1:] if mapped[a]), -1)
            assert below[j] == first


def test_a_rig_thousands_deep_is_mapped_in_linear_time():
    """A chain 3,000 deep whose names match nothing (an upload can be that deep): every joint looks for a mapped
    joint below it, which took 10 s when each look walked the tree again; now well under a second."""
    import time

    from motionsynth.formats import CMU_SKELETON
    from motionsynth.skeleton import derive_parts

    names, parents = [f"j{i}" for i in range(3000)], [-1] + list(range(2999))
    rig = Skeleton("chain", names, parents, np.full((3000, 3), 0.01, np.float32), derive_parts(names, parents))
    start = time.perf_counter()
    jm = auto_joint_map(rig, CMU_SKELETON, strict=False)
    assert time.perf_counter() - start < 1.0
    assert (jm.anchor == -1).all()  # nothing mapped: nothing carries them
