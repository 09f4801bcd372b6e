"""The synthesis API (`motionsynth.synthesize`) on the shipped CMU-Mocap checkpoint.

The inputs are motions the model first generates itself (so these tests need no data) except where a test says
it reads the shared data. What a sample looks like depends on how far the shipped model is trained, so these
tests check the contract (shapes, rates, given entries kept bit for bit, reproducibility, independent samples,
continuity across windows, clear refusals), not the quality.
"""

import threading

import numpy as np
import pytest

from motionsynth.errors import CheckpointError, SynthesisError
from motionsynth.masks import MaskError, parse_mask
from motionsynth.motion import Motion
from motionsynth.skeleton import SkeletonError
from motionsynth.synthesize import SHIPPED, Cancelled, load

pytestmark = pytest.mark.skipif(not (SHIPPED["cmu"] / "model.safetensors").is_file(),
                                reason=f"the shipped CMU checkpoint is missing from {SHIPPED['cmu']} "
                                       "(run scripts/ship_checkpoint.py RUN_DIR --name cmu)")

T = 96  # longer than the 64-frame window of the CPU preset, so every task also runs window by window


@pytest.fixture(scope="module")
def synth():
    return load()


@pytest.fixture(scope="module")
def clip(synth) -> Motion:
    """A 96-frame motion on the model's skeleton and rate (the model's own walking, seed 123)."""
    return synth.generate("walking", frames=T, samples=1, seed=123)[0]


def stack(samples) -> np.ndarray:
    return np.stack([m.positions for m in samples])


# ---------------------------------------------------------------------------------------------- the model
def test_shipped_model_facts(synth):
    assert synth.skeleton.name == "cmu38" and synth.skeleton.num_joints == 38
    assert synth.fps == 60.0 and synth.window % 8 == 0
    assert "walking" in synth.actions and synth.styles == []
    assert synth.licence["commercial_use"] is True
    assert "mocap.cs.cmu.edu" in synth.licence["acknowledgement"]
    # A shipped record keeps what inference needs and drops the training state.
    assert {"config", "skeleton", "representation", "labels", "fps", "step", "training_command"} <= set(synth.record)
    assert not {"rng_numpy", "history_tail"} & set(synth.record)
    assert not (SHIPPED["cmu"] / "train.safetensors").exists()


def test_shipped_name_and_path_load_the_same_weights(synth):
    import motionsynth

    assert motionsynth.load().record["step"] == synth.record["step"]  # the package-level shortcut
    other = load(SHIPPED["cmu"])
    a = synth.generate("walking", frames=16, samples=1, seed=5)[0].positions
    b = other.generate("walking", frames=16, samples=1, seed=5)[0].positions
    assert np.array_equal(a, b)


def test_missing_checkpoint_is_refused(tmp_path):
    with pytest.raises(CheckpointError, match="does not exist"):
        load(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(CheckpointError, match="not a motionsynth checkpoint"):
        load(tmp_path / "empty")


def test_a_latent_bank_that_does_not_fit_the_model_is_refused(tmp_path):
    import shutil

    from safetensors.torch import load_file, save_file

    folder = tmp_path / "cmu"
    shutil.copytree(SHIPPED["cmu"], folder)
    tensors = load_file(folder / "model.safetensors")
    tensors["latents.mu"] = tensors["latents.mu"][:, :, :4].contiguous()
    tensors["latents.logvar"] = tensors["latents.logvar"][:, :, :4].contiguous()
    save_file(tensors, folder / "model.safetensors")
    with pytest.raises(CheckpointError, match=r"latent bank codes of shape \(32, 4\), but the model's z is \(32, 8\)"):
        load(folder)
    tensors["latents.action"] = tensors["latents.action"][:3].contiguous()
    save_file(tensors, folder / "model.safetensors")
    with pytest.raises(CheckpointError, match="do not fit together"):
        load(folder)


# ---------------------------------------------------------------------------------------------- every task
TASKS = {
    "complete predict spec": lambda s, c: s.complete(c, "predict:30", action="walking", samples=3, seed=1),
    "inbetween": lambda s, c: s.inbetween(c, start=20, gap=40, samples=3, seed=1),
    "keyframes": lambda s, c: s.keyframes(c, every=16, samples=3, seed=1),
    "repair left arm 20-70": lambda s, c: s.repair_joints(c, ["left_arm"], frames=slice(20, 70), samples=3, seed=1),
    "random recovery": lambda s, c: s.complete(c, "random:0.6:seed=4", samples=3, seed=1),
    "mixed mask": lambda s, c: s.complete(c, "predict:50+joints:right_leg", action="soccer", samples=3, seed=1),
}


@pytest.mark.parametrize("task", sorted(TASKS))
def test_every_task_returns_k_motions_with_given_entries_unchanged(synth, clip, task):
    out = TASKS[task](synth, clip)
    assert len(out) == 3
    for k, m in enumerate(out):
        assert isinstance(m, Motion) and m.positions.shape == (T, 38, 3) and m.positions.dtype == np.float32
        assert m.fps == synth.fps and m.skeleton is synth.skeleton
        assert np.isfinite(m.positions).all()
        mask = m.extras["mask"]
        assert mask.shape == (T, 38) and mask.any() and not mask.all()
        assert np.array_equal(m.positions[mask], clip.positions[mask])  # bit for bit, not approximately
        assert m.extras["sample"] == k


def test_predict_extends_the_clip_and_keeps_it(synth, clip):
    out = synth.predict(clip[:25], frames=50, samples=2, seed=0)
    assert [m.num_frames for m in out] == [75, 75]
    for m in out:
        assert np.array_equal(m.positions[:25], clip.positions[:25])
        assert m.extras["mask"][:25].all() and not m.extras["mask"][25:].any()
    back = synth.predict(clip[50:], frames=20, backward=True, samples=1, seed=0)[0]
    assert back.num_frames == T - 50 + 20 and np.array_equal(back.positions[20:], clip.positions[50:])


def test_generate_lengths(synth):
    assert synth.generate("running", samples=1, seed=0)[0].num_frames == synth.window
    assert synth.generate("running", seconds=2.0, samples=1, seed=0)[0].num_frames == 120
    assert synth.generate(None, frames=10, samples=1, seed=0)[0].num_frames == 10  # shorter than a window


def test_generation_draws_its_first_window_from_the_latent_bank(synth, clip, monkeypatch):
    """The shipped model carries posterior codes for every action; a window with nothing known draws z from
    those of the requested action (only the first window of a generation: later ones are conditioned on the
    frames before them), and requests whose every window holds given frames never do."""
    bank = synth.latents
    assert bank is not None and set(bank.action.tolist()) == set(range(len(synth.actions)))
    calls = []
    draw = bank.draw
    monkeypatch.setattr(bank, "draw", lambda count, action=-1, style=-1, generator=None:
                        calls.append((count, action, style)) or draw(count, action, style, generator))
    synth.generate("running", frames=3 * synth.window, samples=2, seed=0)
    assert calls == [(2, synth.actions.index("running"), -1)]
    calls.clear()
    synth.complete(clip, "predict:20", samples=2, seed=0)
    synth.complete(clip, "joints:left_arm", samples=2, seed=0)
    assert calls == []


def test_array_input_and_mask_array(synth, clip):
    mask = parse_mask("inbetween:10:30", T, synth.skeleton)
    out = synth.complete(clip.positions, mask, samples=1, seed=0)[0]
    assert np.array_equal(out.positions[mask], clip.positions[mask])
    frames_only = mask.all(axis=1)  # a (T,) mask of whole frames works too
    out2 = synth.complete(clip.positions, frames_only, samples=1, seed=0)[0]
    assert np.array_equal(out2.positions, out.positions)


def test_missing_entries_are_never_read(synth, clip):
    """NaN where the mask says "missing" is fine and gives the same result as any other filler."""
    mask = parse_mask("predict:40", T, synth.skeleton)
    holes = np.where(mask[..., None], clip.positions, np.nan)
    a = synth.complete(holes, mask, samples=2, seed=3)
    b = synth.complete(np.where(mask[..., None], clip.positions, 7.0), mask, samples=2, seed=3)
    assert np.array_equal(stack(a), stack(b))


def test_motion_at_another_rate_is_resampled_with_its_mask(synth, clip):
    """With rate="model", a 120 fps motion with a mask array at 120 fps: both go to the model's 60 fps (every 2nd
    frame) and so do the samples (the default, rate="input", returns them at 120 fps: tests/test_frame_rate.py)."""
    fast = Motion(np.repeat(clip.positions, 2, axis=0), synth.skeleton, 120.0)
    mask120 = parse_mask("predict:60", fast.num_frames, synth.skeleton)  # the first 0.5 s
    out = synth.complete(fast, mask120, samples=1, seed=0, rate="model")[0]
    assert out.num_frames == T and out.fps == 60.0
    assert out.extras["mask"][:30].all() and not out.extras["mask"][30:].any()
    assert np.array_equal(out.positions[:30], clip.positions[:30])


# ---------------------------------------------------------------------------------------------- randomness
def test_same_seed_same_samples_other_seed_other_samples(synth, clip):
    a = stack(synth.complete(clip, "inbetween:20:40", samples=3, seed=11))
    b = stack(synth.complete(clip, "inbetween:20:40", samples=3, seed=11))
    c = stack(synth.complete(clip, "inbetween:20:40", samples=3, seed=12))
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


@pytest.mark.parametrize("how", ["generate", "predict"])
def test_k_samples_differ_where_nothing_was_given(synth, clip, how):
    """Each sample draws its own latent code. How far apart the samples are depends on training (the diversity
    benchmark measures it); here every pair must differ on the synthesised entries and agree on the given."""
    if how == "generate":
        out, given = synth.generate("walking", frames=T, samples=4, seed=2), np.zeros((T, 38), bool)
    else:
        out = synth.predict(clip[:25], frames=T - 25, samples=4, seed=2)
        given = out[0].extras["mask"]
    P = stack(out)
    for i in range(4):
        for j in range(i + 1, 4):
            assert np.abs(P[i] - P[j])[~given].max() > 1e-5, f"samples {i} and {j} are the same"
            assert np.array_equal(P[i][given], P[j][given])


def test_temperature_zero_gives_one_motion(synth, clip):
    out = stack(synth.complete(clip, "predict:30", samples=3, seed=0, temperature=0.0))
    assert np.array_equal(out[0], out[1]) and np.array_equal(out[1], out[2])


# ---------------------------------------------------------------------------------------------- long clips
def frame_jumps(positions: np.ndarray) -> np.ndarray:
    """(T,) velocity change at every frame, metres a frame: ``|(p[t] - p[t-1]) - (p[t-1] - p[t-2])|`` averaged
    over joints; NaN where a frame it needs is missing (NaN) and at t < 2."""
    v = np.diff(positions.astype(np.float64), axis=0)
    jump = np.linalg.norm(v[1:] - v[:-1], axis=-1).mean(axis=1)
    return np.concatenate([[np.nan, np.nan], jump])


def seam_added_jumps(synth, motion: Motion, windows: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """What the hand-overs add to a motion's velocity changes, beyond what its windows have by themselves.

    ``windows``: each window's own synthesis (the (W, J, 3) positions it decoded, one sample), in order. Around
    a seam b (`Synthesizer.seams`: frame b - 1 is the earlier window's, b .. b + margin - 1 cross-fade into the
    later one's) the motion's jump at frame t is compared with the larger of the earlier window's own jump there
    and the later window's (the later one only where all three frames are its own synthesis, not its context):
    a seam pops where the blend moves faster than either window does. A window that is itself jerky at its end
    is the model's doing, not the hand-over's. Returns, per seam, the largest added jump over t = b .. b +
    margin, and the motion's jumps at every frame outside the hand-overs."""
    T, M, W = motion.num_frames, synth.margin_frames, synth.window
    lead, _, starts = synth._plan(np.zeros((T, synth.skeleton.num_joints), bool))
    final = frame_jumps(motion.positions)

    def own(i: int) -> np.ndarray:  # window i's synthesis on the clip's timeline, NaN elsewhere
        track = np.full(motion.positions.shape, np.nan)
        lo = starts[i] - lead
        keep = slice(max(lo, 0), min(lo + W, T))
        track[keep] = windows[i][keep.start - lo:keep.stop - lo]
        return track

    added, inside = [], np.zeros(T, bool)
    for i, b in enumerate(synth.seams(T)):
        earlier, later = frame_jumps(own(i)), frame_jumps(own(i + 1))
        later[:b + 2] = np.nan  # frames b - 2 and b - 1 are the later window's context, not its synthesis
        t = np.arange(b, min(b + M + 1, T))
        added.append(np.nanmax(final[t] - np.fmax(earlier[t], later[t])))
        inside[t] = True
    return np.array(added), final[~inside & ~np.isnan(final)]


def test_sixty_seconds_have_no_seams(monkeypatch):
    """A 60-second motion generated window by window shows no seam: the hand-overs add little to the velocity
    changes that the windows have by themselves (`seam_added_jumps`), with a floor of 1 mm/frame (6 cm/s at 60
    fps; nothing can be seen below that):

    - the median seam adds no more than the floor;
    - 90 % of the seams add no more than half the 95th percentile of the motion's changes elsewhere;
    - no seam adds more than 3/4 of the motion's largest change elsewhere.

    Measured on seeds 0-2 (AMD EPYC, AVX2): medians -0.3 to 0.4 mm/frame, 90th percentiles 1.1-1.9, worst 4.7-19.7
    against largest changes elsewhere of 47-84. A hard cut instead of the cross-fade adds medians of 21-34 mm/frame
    and fails every bound. The motion's own jumps inside a window are the model's (a window of seed 0 moves its
    root at 11 m/s for a few frames: 144 mm/frame by the seam's frames, all of it the earlier window's own), and
    they differ between CPUs, whose last bits diverge over 111 chained windows."""
    synth = load()  # its own, since its representation's decode is watched below
    windows: list[np.ndarray] = []
    decode = synth.representation.decode

    def watched(result, positions, mask):
        out = decode(result, positions, mask)
        windows.append(out[0].copy())
        return out

    monkeypatch.setattr(synth.representation, "decode", watched)
    frames = int(60 * synth.fps)
    calls = []
    m = synth.generate("walking", frames=frames, samples=1, seed=0,
                       progress=lambda done, total: calls.append((done, total)))[0]
    assert m.num_frames == frames == 3600
    seams = synth.seams(frames)
    assert len(seams) > 50 and (np.diff(seams) > 0).all() and 2 <= seams[0] and seams[-1] < frames
    assert len(calls) == len(seams) + 1 == len(windows) and calls[-1] == (len(calls), len(calls))
    added, elsewhere = seam_added_jumps(synth, m, windows)
    floor = 1e-3
    found = (f"seam-added jumps (mm/frame): median {np.median(added) * 1e3:.2f}, 90th percentile "
             f"{np.percentile(added, 90) * 1e3:.2f}, worst {added.max() * 1e3:.2f} at frame "
             f"{seams[int(added.argmax())]}; elsewhere: 95th percentile {np.percentile(elsewhere, 95) * 1e3:.2f}, "
             f"largest {elsewhere.max() * 1e3:.2f}")
    assert np.median(added) <= floor, found
    assert np.percentile(added, 90) <= max(0.5 * np.percentile(elsewhere, 95), floor), found
    assert added.max() <= max(0.75 * elsewhere.max(), floor), found


def joint_speed(positions: np.ndarray) -> np.ndarray:
    """(T - 1,) mean joint speed, metres a frame."""
    return np.linalg.norm(np.diff(positions, axis=0), axis=-1).mean(axis=1)


def test_long_motions_keep_moving(synth, clip):
    """A guard against the shipped model's old failure, a figure that comes to a standstill once windows are
    chained (60 s of generated walking moved its root 0.9 m in all, at 0.3 mm/frame): now 60 s of walking
    travel at least 10 m (13 to 40 m for seeds 0-2), their first half averages at least 5 mm/frame, and 20 s
    predicted from a walking clip still move at 40 % of the clip's speed in their last 5 s (50-80 % measured).
    See benchmarks/bench_long_motion.py for the whole picture."""
    root = synth.skeleton.root
    for seed in (0, 1, 2):
        m = synth.generate("walking", seconds=60, samples=1, seed=seed)[0].positions
        path = np.linalg.norm(np.diff(m[:, root, [0, 2]], axis=0), axis=-1).sum()
        assert path > 10.0, (seed, path)
        assert joint_speed(m[:1800]).mean() > 5e-3, seed
    given = joint_speed(clip.positions).mean()
    for m in synth.predict(clip, frames=int(20 * synth.fps), samples=2, seed=0, action="walking"):
        assert joint_speed(m.positions[-300:]).mean() > 0.4 * given


def test_seams_are_where_a_window_takes_over(synth):
    """`seams` names the first frame each later window changes, also when the last window is placed early to
    end with the clip (100 frames, padded by 8 frames at each end: windows at 0, 32 and 52 of the padded clip,
    each handing over through a 16-frame margin; the last one changes nothing before frame 72). Frames before a
    seam are final once their window is done: a longer request with the same seed, whose windows there are the
    same, returns the same frames."""
    assert synth.margin_frames == 16 and synth.context == 16
    assert synth.seams(100).tolist() == [40, 72]
    assert synth.seams(200).tolist() == [40, 72, 104, 136, 168]
    short, long = (synth.generate("walking", frames=n, samples=1, seed=5)[0].positions for n in (100, 200))
    np.testing.assert_array_equal(short[:72], long[:72])
    assert len(synth.seams(synth.window // 2)) == 0


def test_long_requests_keep_given_frames_in_every_window(synth, clip):
    """Key frames spread over ten windows all come back exactly, and every window boundary is a seam."""
    long = Motion(np.concatenate([clip.positions] * 6), synth.skeleton, synth.fps)  # 576 frames
    out = synth.keyframes(long, every=24, samples=2, seed=0)
    for m in out:
        mask = m.extras["mask"]
        assert mask[::24].all() and np.array_equal(m.positions[mask], long.positions[mask])
    assert len(synth.seams(mask)) >= 576 // synth.window


def test_cancel_stops_between_windows(synth):
    cancel = threading.Event()
    seen = []

    def progress(done, total):
        seen.append(done)
        cancel.set()

    with pytest.raises(Cancelled):
        synth.generate("walking", frames=400, samples=1, seed=0, progress=progress, cancel=cancel)
    assert seen == [1]


# ---------------------------------------------------------------------------------------------- refusals
def test_wrong_skeleton_array_is_refused(synth):
    with pytest.raises(SynthesisError, match=r"shape \(T, 38, 3\) for skeleton 'cmu38', got \(50, 21, 3\)"):
        synth.complete(np.zeros((50, 21, 3), np.float32), "predict:10")


def test_bandai_motion_on_the_cmu_model_is_refused(synth, data_root):
    from motionsynth.formats import load as load_motion

    bandai = load_motion(data_root / "bandai_namco_2/data/dataset-2_walk_normal_007.bvh")
    with pytest.raises(SynthesisError, match="wants skeleton 'cmu38'.*'bandai21' \\(21 joints\\)"):
        synth.complete(bandai, "predict:10")


def test_unknown_labels_are_refused_with_the_known_ones(synth, clip):
    with pytest.raises(SynthesisError, match="unknown action 'flying'; this checkpoint knows: basketball.*walking"):
        synth.generate("flying", samples=1)
    with pytest.raises(SynthesisError, match="unknown style 'elderly'.*no style labels"):
        synth.complete(clip, "predict:10", style="elderly")


def test_bad_requests_are_refused(synth, clip):
    with pytest.raises(MaskError, match="96-frame clip"):
        synth.complete(clip, "predict:300")
    with pytest.raises(MaskError):
        synth.complete(clip, "predcit:3")
    with pytest.raises(SkeletonError, match="tail"):
        synth.complete(clip, "joints:tail")
    with pytest.raises(SynthesisError, match="samples must be between 1 and 1000"):
        synth.complete(clip, "predict:10", samples=0)
    with pytest.raises(SynthesisError, match="frames to predict"):
        synth.predict(clip, frames=0)
    with pytest.raises(SynthesisError, match="gap"):
        synth.inbetween(clip, start=0, gap=10)
    with pytest.raises(SynthesisError, match="NaN .* frame 3"):
        bad = clip.positions.copy()
        bad[3, 5] = np.nan
        synth.complete(bad, "full")


def test_samples_keep_the_bone_lengths_of_the_request(synth, data_root):
    """Half the entries of a real CMU clip missing at random: with ``keep_bones`` (the default) every bone's
    length stays within 20 mm of the clip's (median under 1 mm) and given entries are untouched; without it the
    decoder's joints stretch bones by far more (the defect the projection exists for)."""
    from motionsynth import formats

    clip = formats.load(data_root / "cmu_mocap" / "test" / "walking" / "walking_1.txt").resample(synth.fps)
    x = clip.positions[:64]
    mask = parse_mask("random:0.5:seed=1", 64, synth.skeleton)
    real = synth.skeleton.bone_lengths(x)
    held = np.stack([m.positions for m in synth.complete(x, mask, samples=3, seed=0)])
    try:
        synth.keep_bones = False
        raw = np.stack([m.positions for m in synth.complete(x, mask, samples=3, seed=0)])
    finally:
        synth.keep_bones = True
    np.testing.assert_array_equal(held[:, mask], np.broadcast_to(x[mask], held[:, mask].shape))
    dev_held = np.abs(synth.skeleton.bone_lengths(held) - real)[..., 1:]
    dev_raw = np.abs(synth.skeleton.bone_lengths(raw) - real)[..., 1:]
    assert np.median(dev_held) < 1e-3 and dev_held.max() < 0.05
    assert dev_raw.max() > 0.1 and dev_raw.max() > 5 * dev_held.max()


def test_plan_refuses_windows_that_cannot_advance(synth):
    """A window no longer than context + margin cannot move on to the next one: the planner says so at once
    (it used to loop forever); a request that fits one window still plans."""
    from dataclasses import replace

    stuck = replace(synth, context=synth.window)  # margin_frames resolves to 0 here
    assert stuck.margin_frames == 0
    with pytest.raises(SynthesisError, match=rf"window of {synth.window} frames is no longer than its context"):
        stuck.seams(synth.window + 1)
    assert stuck.seams(synth.window).tolist() == []
