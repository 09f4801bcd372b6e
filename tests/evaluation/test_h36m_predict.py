"""``h36m-predict``: the published window sampling, scoring rule and root removal, the baselines against errors
worked out by hand on a generated copy, the model-rate resampling, and the protocol end to end (API and CLI) with a
tiny untrained checkpoint."""

import math

import numpy as np
import pytest

from h36m_data import RIGHT_SHIN, RIGHT_TOE, RIGHT_TOE_END, knee_table, tiny_checkpoint, write_table
from motionsynth import evaluation as ev
from motionsynth.datasets import load_clips
from motionsynth.evaluation.h36m_predict import (H36M_DUPLICATES, h36m_predict, interpolate_frames, model_grid,
                                                 mpjpe_h36m)
from motionsynth.formats.h36m import H36M_ACTIONS

OMEGA = 0.01  # knee turn, radians a 50 Hz line
LINES = 340  # 170 frames at 25 fps: just over the 167 the window rule needs


@pytest.fixture(scope="module")
def knee_root(tmp_path_factory):
    """S5 with both takes of the 15 actions, every one the same motion: the right knee turns OMEGA a line about x
    while the root walks (15 mm a line) and turns (0.005 rad a line), which the protocol removes. Take 2 is longer,
    so that the two takes draw different windows. S1 (training) holds a copy for the checkpoint."""
    root = tmp_path_factory.mktemp("h36m_knee")
    for subject in ("S5", "S1", "S6", "S7", "S8", "S9", "S11"):
        for action in (H36M_ACTIONS if subject == "S5" else ("walking",)):
            for take, lines in ((1, LINES), (2, LINES + 60)):
                write_table(root / "h36m" / subject / f"{action}_{take}.txt",
                            knee_table(lines, OMEGA, step_mm=15.0, yaw=0.005))
    return root


@pytest.fixture(scope="module")
def ckpt25(knee_root, tmp_path_factory):
    clips = [c.resample(25.0) for c in load_clips("h36m-mao", "train", knee_root)]
    return tiny_checkpoint(tmp_path_factory.mktemp("ck") / "h36m25", "h36m-mao", clips, 25.0)


@pytest.fixture(scope="module")
def ckpt10(knee_root, tmp_path_factory):
    clips = [c.resample(10.0) for c in load_clips("h36m", "train", knee_root)]
    return tiny_checkpoint(tmp_path_factory.mktemp("ck") / "h36m10", "h36m", clips, 10.0)


# ---------------------------------------------------------------------------------------------- window selection
def test_test_windows_are_the_seeded_randomstate_draws_of_both_takes():
    for n1, n2, per_action in ((170, 200, 8), (1000, 1200, 256), (500, 499, 8)):
        rng = np.random.RandomState(1234567890)  # fresh per action; the two takes draw in turn
        expected1, expected2 = [], []
        for _ in range(per_action // 2):
            expected1.append(rng.randint(16, n1 - 150) + 40)
            expected2.append(rng.randint(16, n2 - 150) + 40)
        s1, s2 = ev.h36m_test_starts(n1, n2, per_action, input_n=10)
        assert s1.tolist() == expected1 and s2.tolist() == expected2
        assert (s1 + 35 <= n1).all() and (s2 + 35 <= n2).all()
    s1, _ = ev.h36m_test_starts(1000, 1200, 256, input_n=50)  # 50 given: the window starts at the draw itself
    rng = np.random.RandomState(1234567890)
    assert s1[0] == rng.randint(16, 850)
    with pytest.raises(ev.EvaluationError, match="too short"):
        ev.h36m_test_starts(166, 300)


def test_protocol_file_is_every_second_line_with_the_root_zeroed(tmp_path):
    path = write_table(tmp_path / "S5" / "walking_1.txt", knee_table(41, OMEGA, step_mm=15.0, yaw=0.01))
    seq = ev.read_h36m_protocol_file(path)
    assert seq.shape == (21, 32, 3)  # lines 0, 2, ..., 40
    np.testing.assert_allclose(seq[:, 0], 0.0, atol=1e-9)  # root at the origin, whatever the walk
    np.testing.assert_allclose(seq[:, 1], [[-132.948591, 0.0, 0.0]] * 21, atol=1e-3)  # no root rotation either
    # the ankle turns about the knee by 2 * OMEGA a protocol frame: chord from frame 0 to frame 10 is 2 r sin(0.1)
    chord = np.linalg.norm(seq[10, 3] - seq[0, 3])
    assert chord == pytest.approx(2 * 454.206447 * math.sin(10 * 2 * OMEGA / 2), rel=1e-5)


def test_scoring_copies_constants_from_truth_and_duplicates_from_output():
    pred = np.arange(32 * 3, dtype=np.float64).reshape(32, 3)
    truth = -np.ones((32, 3))
    out = ev.copy_ignored_joints_h36m(pred, truth)
    np.testing.assert_array_equal(out[[0, 1, 6, 11]], -1.0)
    for dup, src in H36M_DUPLICATES.items():
        np.testing.assert_array_equal(out[dup], pred[src])
    np.testing.assert_array_equal(out[list(ev.H36M_PREDICTED_JOINTS)], pred[list(ev.H36M_PREDICTED_JOINTS)])
    # one predicted joint off by 32 mm: 1 mm over all 32 joints (published), 32/22 over the predicted ones
    off = truth.copy()
    off[2] += [32.0, 0.0, 0.0]
    assert mpjpe_h36m(off, truth) == pytest.approx(1.0)
    assert mpjpe_h36m(off, truth, "predicted") == pytest.approx(32.0 / 22)
    # a duplicate's error counts through its source: joint 13 off moves 16 and 24 with it (3 joints of 32)
    off = truth.copy()
    off[13] += [0.0, 0.0, 32.0]
    assert mpjpe_h36m(off, truth) == pytest.approx(3.0)


# ---------------------------------------------------------------------------------------------- the model's grid
def test_model_grid_ends_on_the_last_given_frame():
    times, n_given = model_grid(10, 35, 25.0, 25.0)
    assert n_given == 10 and times.tolist() == list(range(35))  # the protocol's own rate: every frame
    times, n_given = model_grid(10, 35, 25.0, 10.0)  # 2.5 protocol frames a model frame
    assert n_given == 4 and np.allclose(times[:4], [1.5, 4.0, 6.5, 9.0]) and times[-1] == pytest.approx(34.0)
    assert len(times) == 14
    times, n_given = model_grid(25, 125, 50.0, 10.0)  # DLow at 10 fps: frames 4, 9, ..., 24 given, 29 ... 124
    assert n_given == 5 and times[0] == 4 and times[-1] == 124 and len(times) == 25
    x = np.arange(4, dtype=np.float64)[None, :, None, None] * np.ones((1, 4, 2, 3))  # value = frame index
    np.testing.assert_allclose(interpolate_frames(x, np.arange(4), [0.0, 1.5, 3.0])[0, :, 0, 0], [0.0, 1.5, 3.0])


# ---------------------------------------------------------------------------------------------- baselines by hand
def _chord(rho, angle):
    return 2 * rho * np.sin(np.abs(angle) / 2)


def _cv_error(rho, delta, k):
    """A point turning delta a frame on a circle of radius rho, extrapolated at the velocity of its last two
    frames: | e^{i (k+1) delta} - 1 - (k + 1) (1 - e^{-i delta}) | rho, k+1 frames after the last given one."""
    z = np.exp(1j * (k + 1) * delta) - 1 - (k + 1) * (1 - np.exp(-1j * delta))
    return rho * np.abs(z)


def test_baselines_match_errors_worked_out_by_hand(knee_root, ckpt25):
    result = h36m_predict(ckpt25, knee_root, samples=2, variants=("ltd",), progress=False)
    data = result.data["ltd"]
    assert data["windows"] == {a: 8 for a in H36M_ACTIONS}
    # Only the ankle (3), toe (4) and toe end (5) move once the root is removed: they turn about the knee's x axis,
    # 2 * OMEGA a protocol frame, at distances |RIGHT_SHIN|, |RIGHT_TOE|, |RIGHT_TOE_END| from it. The zero-velocity
    # error k+1 frames after the last given one is their chord; MPJPE sums the three over 32 joints (published)
    # or over the 22 predicted joints.
    k = np.arange(25)
    delta = 2 * OMEGA
    rho = [np.linalg.norm(v) for v in (RIGHT_SHIN, RIGHT_TOE, RIGHT_TOE_END)]
    zv = sum(_chord(r, (k + 1) * delta) for r in rho)
    cv = sum(_cv_error(r, delta, k) for r in rho)
    for joints, n in (("published", 32), ("predicted", 22)):
        for action in H36M_ACTIONS:
            np.testing.assert_allclose(data["actions"][action][joints]["zero-velocity"]["per_frame_mm"], zv / n,
                                       rtol=1e-4)
            np.testing.assert_allclose(data["actions"][action][joints]["constant-velocity"]["per_frame_mm"],
                                       cv / n, rtol=1e-3, atol=1e-4)
        np.testing.assert_allclose(data["average"][joints]["zero-velocity"]["scored_mm"],
                                   zv[[1, 3, 7, 9, 13, 24]] / n, rtol=1e-4)
    # 1000 ms: the three chords at 0.5 rad, over 32 joints
    assert data["average"]["published"]["zero-velocity"]["scored_mm"][-1] == pytest.approx(
        sum(2 * r * math.sin(0.25) for r in rho) / 32, rel=1e-4)


# ---------------------------------------------------------------------------------------------- end to end
def test_protocol_runs_end_to_end_with_an_untrained_model(knee_root, ckpt25, ckpt10):
    result = h36m_predict(ckpt25, knee_root, max_windows=2, samples=3, seed=1, progress=False)
    assert result.protocol == "h36m-predict" and set(result.data) == {"ltd", "hisrep"}
    assert len(result.tables) == 4  # two variants x (published 32-joint mean, 22 predicted joints)
    for variant in ("ltd", "hisrep"):
        d = result.data[variant]
        assert d["windows"] == {a: 2 for a in H36M_ACTIONS}
        for method in ("model (sample 1, seed 1)", "model (mean of 3)"):
            scored = d["average"]["published"][method]["scored_mm"]
            assert len(scored) == 6 and np.isfinite(scored).all() and (scored > 0).all()
    text = result.text()
    assert "siMLPe (published)" in text and "HisRepItself (published)" in text and "untrained" in text
    assert any(w.startswith("hisrep: S5/walking_2.txt") for w in result.windows)
    # the same windows as the full run: the first and last of each action's draws
    full = ev.h36m_test_starts(170, 200, 256)
    assert f"starts {full[0][0]}" in next(w for w in result.windows if w.startswith("hisrep: S5/walking_1.txt"))
    # a 10 fps checkpoint runs on its own grid, resampled to and from 25 fps
    r10 = h36m_predict(ckpt10, knee_root, max_windows=1, samples=2, variants=("ltd",), progress=False)
    assert np.isfinite(r10.data["ltd"]["average"]["published"]["model (mean of 2)"]["scored_mm"]).all()
    assert any("resampled from 25 to its 10 fps" in n for n in r10.notes)
    # the baselines do not depend on the checkpoint
    np.testing.assert_allclose(r10.data["ltd"]["average"]["published"]["zero-velocity"]["per_frame_mm"],
                               result.data["ltd"]["average"]["published"]["zero-velocity"]["per_frame_mm"][:],
                               rtol=1e-4)


def test_cli_runs_the_protocol_and_refuses_what_does_not_apply(knee_root, ckpt25, cli_json, finite, capsys):
    out = cli_json("--protocol", "h36m-predict", "--checkpoint", ckpt25, "--data-root", str(knee_root),
                   "--max-windows", "2", "--samples", "2", "--variant", "hisrep")
    assert out["protocol"] == "h36m-predict" and out["settings"]["variants"] == ["hisrep"]
    assert all(finite(t) for t in out["tables"])
    assert out["tables"][0]["rows"][-1][1] == "siMLPe (published)"
    from motionsynth.cli import main

    assert main(["evaluate", "--protocol", "h36m-predict", "--data-root", str(knee_root), "--quiet"]) == 2
    assert "none is shipped" in capsys.readouterr().err
    assert main(["evaluate", "--protocol", "h36m-predict", "--checkpoint", ckpt25, "--variant", "sliding",
                 "--quiet"]) == 2
    assert "does not apply to h36m-predict" in capsys.readouterr().err
    assert main(["evaluate", "--protocol", "cmu-predict", "--input-frames", "50", "--quiet"]) == 2
    assert "--input-frames belongs to --protocol h36m-predict" in capsys.readouterr().err
    assert main(["evaluate", "--protocol", "h36m-predict", "--checkpoint", ckpt25, "--data-root", str(knee_root),
                 "--input-frames", "50", "--quiet"]) == 2  # 75 frames at 25 fps do not fit a 64-frame window
    assert "more than its window of 64" in capsys.readouterr().err
