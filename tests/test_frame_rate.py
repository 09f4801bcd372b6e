"""Results at the input's frame rate and frame numbering (issue #15 item 2, #16 items 2-3).

A real CMU-Mocap clip at its capture rate of 120 Hz (the shared data's exp-map files; the shipped CMU model runs
at 60 fps) completed through the API, the command line and the editor's server: samples come back with the
clip's frame count at 120 fps, masks and frame arguments count the clip's frames, given entries are the clip's
bit for bit, and ``rate="model"`` / ``--model-rate`` keep the model-rate result.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from helpers import api_client, wait_for_job
from motionsynth.errors import SynthesisError
from motionsynth.formats.expmap import read_cmu_expmap
from motionsynth.masks import parse_mask
from motionsynth.motion import Motion
from motionsynth.synthesize import SHIPPED, load

pytestmark = pytest.mark.skipif(not (SHIPPED["cmu"] / "model.safetensors").is_file(),
                                reason=f"the shipped CMU checkpoint is missing from {SHIPPED['cmu']}")

CMU_WALK = "cmu_mocap/test/walking/walking_1.txt"
T = 200  # frames of the 120 Hz test clip: 100 model frames, more than the 64-frame window


@pytest.fixture(scope="module")
def synth():
    return load()


@pytest.fixture(scope="module")
def full_clip(data_root) -> Motion:
    clip = read_cmu_expmap(data_root / CMU_WALK)[1:]  # frame 0 of every CMU file is a rest pose
    assert clip.fps == 120.0  # the files are at the capture rate
    return clip


@pytest.fixture(scope="module")
def clip(full_clip) -> Motion:
    return full_clip[:T]


def stack(samples) -> np.ndarray:
    return np.stack([m.positions for m in samples])


def check_samples(out, source: Motion, mask: np.ndarray) -> None:
    """Samples at the source's rate and length whose given entries are the source's, bit for bit."""
    for k, m in enumerate(out):
        assert m.num_frames == source.num_frames and m.fps == source.fps and m.positions.dtype == np.float32
        assert np.isfinite(m.positions).all() and m.extras["sample"] == k
        assert np.array_equal(m.extras["mask"], mask)
        assert np.array_equal(m.positions[mask], source.positions[mask])


# ---------------------------------------------------------------------------------------------- the API
def test_a_120hz_clip_comes_back_at_120hz_with_its_frames(synth, clip):
    """inbetween:40:60 counts 120 Hz frames: 0-39 and 100-199 come back as given, 40-99 are synthesised, every
    synthesised odd frame lies half-way between the 60 fps frames around it (to 1 mm: bones are held again there), and the model ran window by window
    at its own rate (the seams, in 120 Hz frame numbers, say where)."""
    calls = []
    out = synth.complete(clip, "inbetween:40:60", samples=2, seed=0, progress=lambda d, n: calls.append((d, n)))
    mask = parse_mask("inbetween:40:60", T, synth.skeleton)
    assert mask[:40].all() and not mask[40:100].any() and mask[100:].all()
    check_samples(out, clip, mask)
    for m in out:
        assert np.array_equal(m.positions[:40], clip.positions[:40])
        assert np.array_equal(m.positions[100:], clip.positions[100:])
        moved = np.abs(m.positions[40:100] - clip.positions[40:100]).max(axis=(1, 2))
        assert (moved > 1e-4).all(), "a frame of the gap came back as the input"
        p = m.positions
        # half-way, up to the bone lengths held again on the in-between frames (the midpoint of two poses
        # shortens bones a little, and a BVH of the sample would miss it)
        np.testing.assert_allclose(p[41:99:2], (p[40:98:2] + p[42:100:2]) / 2, atol=1e-3)
    assert not np.array_equal(out[0].positions, out[1].positions)
    seams = synth.seams(mask, fps=clip.fps)
    assert len(seams) == 2 and seams.tolist() == [2 * b - 1 for b in synth.seams(mask[::2])]
    assert len(calls) == len(seams) + 1 and calls[-1] == (len(calls), len(calls))


def test_rate_model_is_the_model_rate_result(synth, clip):
    """rate="model" is what completing the resampled clip gives (every 2nd frame, the spec at 100 frames); and the
    120 Hz result of the same mask array, at its even frames, is that result exactly."""
    old = synth.complete(clip, "inbetween:20:30", samples=2, seed=4, rate="model")
    resampled = clip.resample(synth.fps)
    assert resampled.num_frames == T // 2
    assert [(m.num_frames, m.fps) for m in old] == [(T // 2, 60.0)] * 2
    assert np.array_equal(stack(old), stack(synth.complete(resampled, "inbetween:20:30", samples=2, seed=4)))
    mask = parse_mask("inbetween:40:60", T, synth.skeleton)  # the same frames in 120 Hz numbers
    new = synth.complete(clip, mask, samples=2, seed=4)
    check_samples(new, clip, mask)
    assert np.array_equal(stack(new)[:, ::2], stack(old))
    assert np.array_equal(stack(synth.complete(clip, mask, samples=2, seed=4, rate="model")), stack(old))


def test_a_clip_at_the_models_rate_and_arrays_are_unchanged(synth, clip):
    at60 = clip.resample(synth.fps)[:80]
    a = synth.complete(at60, "predict:20", samples=2, seed=1)
    b = synth.complete(at60, "predict:20", samples=2, seed=1, rate="model")
    c = synth.complete(at60.positions, "predict:20", samples=2, seed=1)
    assert np.array_equal(stack(a), stack(b)) and np.array_equal(stack(a), stack(c))
    assert a[0].fps == 60.0 and a[0].num_frames == 80
    # An array carries no rate: it is taken at the model's, whatever rate its frames were captured at.
    arr = synth.complete(clip.positions[:64], "predict:16", samples=1, seed=1)[0]
    assert arr.fps == synth.fps and arr.num_frames == 64


def _rows(given: np.ndarray, J: int = 38) -> np.ndarray:
    return np.repeat(np.asarray(given, bool)[:, None], J, axis=1)


def _arm_mask() -> np.ndarray:
    from motionsynth.formats import CMU_SKELETON

    mask = np.ones((T, 38), bool)
    mask[50:150, list(CMU_SKELETON.part("left_arm"))] = False
    return mask


#: form -> (call, the mask in 120 Hz frames, the given frames' source: (clip) -> (frames, J, 3) on the result's
#: timeline, missing frames arbitrary)
THIN_FORMS = {
    "predict": (lambda s, c: s.predict(c[:80], frames=40, samples=2, seed=2),
                lambda: _rows(np.r_[np.ones(80), np.zeros(40)]),
                lambda c: np.concatenate([c.positions[:80], np.zeros((40, 38, 3), np.float32)])),
    "predict backward": (lambda s, c: s.predict(c[80:160], frames=30, backward=True, samples=2, seed=2),
                         lambda: _rows(np.r_[np.zeros(30), np.ones(80)]),
                         lambda c: np.concatenate([np.zeros((30, 38, 3), np.float32), c.positions[80:160]])),
    "inbetween": (lambda s, c: s.inbetween(c, start=40, gap=60, samples=2, seed=2),
                  lambda: parse_mask("inbetween:40:60", T, 38), lambda c: c.positions),
    "keyframes": (lambda s, c: s.keyframes(c, every=15, samples=2, seed=2),
                  lambda: parse_mask("keyframes:15", T, 38), lambda c: c.positions),
    "repair_joints": (lambda s, c: s.repair_joints(c, ["left_arm"], frames=slice(50, 150), samples=2, seed=2),
                      _arm_mask, lambda c: c.positions),
    "random spec": (lambda s, c: s.complete(c, "random:0.5", samples=2, seed=2),
                    lambda: parse_mask("random:0.5", T, 38, rng=2), lambda c: c.positions),
}


@pytest.mark.parametrize("form", sorted(THIN_FORMS))
def test_thin_forms_count_the_inputs_frames(synth, clip, form):
    """predict / inbetween / keyframes / repair_joints and a random spec (drawn with the seed at 120 Hz): frame
    arguments are 120 Hz frame numbers and the samples come back at 120 fps."""
    call, mask_of, source_of = THIN_FORMS[form]
    out = call(synth, clip)
    mask, source = mask_of(), source_of(clip)
    assert len(out) == 2
    for m in out:
        assert m.num_frames == len(mask) and m.fps == 120.0
        assert np.array_equal(m.extras["mask"], mask)
        assert np.array_equal(m.positions[mask], source[mask])
    assert np.abs(out[0].positions[~mask] - out[1].positions[~mask]).max() > 1e-5


def test_predict_with_rate_model_counts_the_models_frames(synth, clip):
    out = synth.predict(clip[:80], frames=40, samples=1, seed=2, rate="model")[0]
    assert (out.num_frames, out.fps) == (40 + 40, 60.0)
    assert np.array_equal(out.positions[:40], clip[:80].resample(60.0).positions)


@pytest.mark.parametrize("fps, spec", [(100.0, "keyframes:10"), (30.0, "inbetween:10:30"),
                                       (90.0, "random:0.5:seed=1")])
def test_other_rates(synth, full_clip, fps, spec):
    """Rates with no integer ratio to the model's (100 and 90 Hz: in between two model frames; 30 Hz: half as
    many frames as the model's): the same contract. Key frames at 100 Hz reach the model (at the model frame
    nearest each), so the motion around them follows on from them rather than jumping onto them."""
    source = full_clip[:240].resample(fps)
    mask = parse_mask(spec, source.num_frames, synth.skeleton)
    out = synth.complete(source, spec, samples=2, seed=0)
    check_samples(out, source, mask)
    if spec.startswith("keyframes"):
        step = np.linalg.norm(np.diff(out[0].positions, axis=0), axis=-1).mean(axis=1)
        step_in = np.linalg.norm(np.diff(source.positions, axis=0), axis=-1).mean(axis=1)
        assert step.max() < 2 * step_in.max(), (step.max(), step_in.max())


def test_partly_given_frames_keep_their_bones_at_the_inputs_rate(synth, clip):
    """Half the entries missing at random at 120 Hz: joints given on odd frames never reach the model (at 60 fps
    it sees the even ones), their synthesised neighbours are interpolated between model frames, and the bones
    between the two are held again on those frames (they were up to 299 mm off a 0 mm bone of CMU's wrist)."""
    spec = "random:0.5:seed=1"
    out = synth.complete(clip, spec, samples=2, seed=0)
    mask = parse_mask(spec, T, synth.skeleton, rng=0)
    check_samples(out, clip, mask)
    sk = clip.skeleton
    rest = np.median(sk.bone_lengths(clip.positions), axis=0)
    for m in out:
        assert np.abs(sk.bone_lengths(m.positions) - rest).max() < 0.01


def test_seams_in_input_frames(synth):
    """``seams(mask, fps=...)`` counts the request's frames: the first 120 Hz frame that each later window reaches
    (through the resampling back) is frame 2b - 1, half-way between model frames b - 1 and b."""
    model = synth.seams(400)
    assert (synth.seams(800, fps=120.0) == 2 * model - 1).all()
    assert (synth.seams(400, fps=synth.fps) == model).all()
    at30 = synth.seams(200, fps=30.0)  # model frame b - 1 is 30 Hz frame (b - 1) / 2: the next one is reached
    assert at30.tolist() == [(b - 1) // 2 + 1 for b in model]


def test_a_bad_rate_is_refused_naming_the_choices(synth, clip):
    for call in (lambda: synth.complete(clip, "predict:10", rate="fast"),
                 lambda: synth.predict(clip, frames=10, rate="fast"),
                 lambda: synth.keyframes(clip, every=10, rate="fast"),
                 lambda: synth.complete(clip.positions, "predict:10", rate=60)):
        with pytest.raises(SynthesisError, match=r"rate=.*expected 'input' .* or 'model'"):
            call()


# ---------------------------------------------------------------------------------------------- the CLI
def test_the_cli_writes_the_inputs_rate_and_model_rate_on_request(capsys, tmp_path, data_root):
    from motionsynth.cli import main
    from motionsynth.formats import load

    source = load(data_root / CMU_WALK)
    argv = ["complete", str(data_root / CMU_WALK), "--samples", "1", "--seed", "1", "--bvh", "--render", "none",
            "--quiet"]
    assert main(argv + ["--frames", "1:121", "--mask", "inbetween:30:60", "--out", str(tmp_path / "in")]) == 0
    out = capsys.readouterr().out
    assert "input 120 fps, model 60 fps: samples resampled back to 120 fps (use --model-rate to keep 60)" in out
    assert "120 frames at 120 fps;" in out and "synthesised 1 sample of 120 frames at 120 fps" in out
    npz, bvh = load(tmp_path / "in" / "sample_1.npz"), load(tmp_path / "in" / "sample_1.bvh")
    assert (npz.num_frames, npz.fps, bvh.num_frames, bvh.fps) == (120, 120.0, 120, 120.0)
    mask = parse_mask("inbetween:30:60", 120, npz.skeleton)
    assert np.array_equal(npz.extras["mask"], mask)
    assert np.array_equal(npz.positions[mask], source.positions[1:121][mask])

    assert main(argv + ["--frames", "1:61", "--mask", "inbetween:15:30", "--model-rate",
                        "--out", str(tmp_path / "model")]) == 0
    out = capsys.readouterr().out
    assert "input 120 fps, model 60 fps: samples kept at the model's 60 fps (--model-rate)" in out
    assert "60 frames at 60 fps (resampled from 120 fps)" in out
    npz, bvh = load(tmp_path / "model" / "sample_1.npz"), load(tmp_path / "model" / "sample_1.bvh")
    assert (npz.num_frames, npz.fps, bvh.num_frames, bvh.fps) == (60, 60.0, 60, 60.0)
    info = json.loads(str(np.load(tmp_path / "model" / "sample_1.npz")["synthesis"]))
    assert info["rate"] == "model"


def test_the_cli_says_nothing_about_rates_for_a_clip_at_the_models_rate(capsys, tmp_path, data_root):
    from motionsynth.cli import main
    from motionsynth.formats import load, save

    save(load(data_root / CMU_WALK).resample(60.0)[:60], tmp_path / "at60.npz")
    assert main(["complete", str(tmp_path / "at60.npz"), "--mask", "predict:20", "--samples", "1", "--render",
                 "none", "--quiet", "--out", str(tmp_path / "o")]) == 0
    out = capsys.readouterr().out
    assert "fps, model" not in out and "60 frames at 60 fps;" in out


# ---------------------------------------------------------------------------------------------- the editor's server
def _download_name(client, motion_id: str, fmt: str) -> str:
    r = client.get(f"/api/motions/{motion_id}/download?format={fmt}")
    assert r.status_code == 200, r.text
    return re.search(r'filename="([^"]+)"', r.headers["content-disposition"]).group(1)


def test_the_editor_returns_samples_at_the_uploads_rate_with_named_downloads(synth, data_root, full_clip):
    """The editor's server with the real model: a 120 Hz CMU upload comes back at 120 Hz with its frame count
    and its mask in its frame numbers (the page plays every motion by time at its own rate); downloads are named
    <clip>_<task>_<seed>_sample<k>."""
    pytest.importorskip("fastapi")
    from motionsynth.web import create_app

    source = read_cmu_expmap(data_root / CMU_WALK)
    with api_client(create_app(synth, data_root=data_root)) as client:
        r = client.post("/api/motions", files={"file": ("walking_1.txt", (data_root / CMU_WALK).read_bytes(),
                                                        "application/octet-stream")})
        assert r.status_code == 201, r.text
        info = r.json()
        assert (info["frames"], info["fps"]) == (source.num_frames, 120.0)
        r = client.post("/api/jobs", json={"motion_id": info["id"], "mask": "inbetween:40:60", "samples": 2,
                                           "seed": 5})
        status = wait_for_job(client, r.json()["id"], timeout=120.0)
        assert status["state"] == "done", status
        assert [(s["frames"], s["fps"]) for s in status["samples"]] == [(source.num_frames, 120.0)] * 2
        mask = parse_mask("inbetween:40:60", source.num_frames, synth.skeleton)
        for k, sample in enumerate(status["samples"], start=1):
            frames = client.get(f"/api/motions/{sample['id']}").json()
            got = np.array([[c == "1" for c in row] for row in frames["mask"]])
            assert np.array_equal(got, mask)
            np.testing.assert_allclose(np.array(frames["positions"])[mask], source.positions[mask], atol=1e-4)
            assert _download_name(client, sample["id"], "bvh") == f"walking_1_inbetween_5_sample{k}.bvh"
        assert _download_name(client, status["samples"][0]["id"], "npz") == "walking_1_inbetween_5_sample1.npz"

        arm = np.ones((source.num_frames, 38), bool)  # an edited mask: the right arm missing over 50-119
        arm[50:120, list(synth.skeleton.part("right_arm"))] = False
        r = client.post("/api/jobs", json={"motion_id": info["id"], "mask": arm.tolist(), "samples": 1})
        status = wait_for_job(client, r.json()["id"], timeout=120.0)
        assert status["state"] == "done" and status["samples"][0]["fps"] == 120.0
        assert _download_name(client, status["samples"][0]["id"], "bvh") == "walking_1_joints_random_sample1.bvh"

        r = client.post("/api/jobs", json={"action": "walking", "frames": 30, "samples": 1, "seed": 3})
        status = wait_for_job(client, r.json()["id"], timeout=120.0)
        assert [(s["frames"], s["fps"]) for s in status["samples"]] == [(30, 60.0)]  # generation: the model's rate
        assert _download_name(client, status["samples"][0]["id"], "bvh") == "walking_generate_3_sample1.bvh"
