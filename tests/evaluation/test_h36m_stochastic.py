"""``h36m-stochastic``: DLow's windows and joints, the baselines' APD / ADE / FDE / MMADE / MMFDE against values
worked out by hand on a generated copy, and the protocol end to end (API and CLI) with tiny untrained checkpoints."""

import numpy as np
import pytest

from h36m_data import knee_table, tiny_checkpoint, varied_table, write_table
from motionsynth import evaluation as ev
from motionsynth.datasets import load_clips
from motionsynth.evaluation.h36m_stochastic import DLOW_SCORED_JOINTS, h36m_stochastic

OMEGA = 0.005  # knee turn, radians a 50 Hz line
LINES = 400  # DLow windows start at 0, 25, ..., 250: 11 a file
R_ANKLE = 0.454206447  # metres from the right knee to the ankle


@pytest.fixture(scope="module")
def dlow_root(tmp_path_factory):
    """S9 and S11 hold the same test file: the right knee turns OMEGA a line while the root walks straight (15 mm a
    line), so that, root-relative, only the ankle (joint 3) of DLow's 16 joints moves. The training subjects hold
    varied walks (for the nearest-neighbour baseline and the checkpoints)."""
    root = tmp_path_factory.mktemp("h36m_dlow")
    for subject in ("S9", "S11"):
        write_table(root / "h36m" / subject / "walking_1.txt", knee_table(LINES, OMEGA, step_mm=15.0))
    rng = np.random.default_rng(0)
    for subject in ("S1", "S5", "S6", "S7", "S8"):
        for take in (1, 2):
            write_table(root / "h36m" / subject / f"walking_{take}.txt", varied_table(LINES, rng))
    return root


@pytest.fixture(scope="module")
def ckpt50(dlow_root, tmp_path_factory):
    clips = load_clips("h36m-dlow", "train", dlow_root)
    return tiny_checkpoint(tmp_path_factory.mktemp("ck") / "h36m50", "h36m-dlow", clips, 50.0, window=128)


def test_dlow_windows_and_joints():
    assert ev.dlow_starts(400) == list(range(0, 275, 25))  # range(0, len - 125, 25): the last start excluded
    assert ev.dlow_starts(150) == [0] and ev.dlow_starts(125) == []
    assert DLOW_SCORED_JOINTS == (1, 2, 3, 6, 7, 8, 12, 13, 14, 15, 17, 18, 19, 25, 26, 27)
    p = np.arange(32 * 3, dtype=np.float64).reshape(32, 3)
    np.testing.assert_array_equal(ev.dlow_poses(p), p[list(DLOW_SCORED_JOINTS)] - p[0])


def _chord(angle):
    return 2 * R_ANKLE * np.sin(np.abs(angle) / 2)


def test_baselines_match_values_worked_out_by_hand(dlow_root, ckpt50):
    result = h36m_stochastic(ckpt50, dlow_root, samples=3, progress=False)
    avg = result.data["average"]
    assert result.data["windows"] == {"walking": 22}
    # Window i (start s_i) ends its history at line s_i + 24, where the knee is at angle a_i = OMEGA (s_i + 24);
    # f + 1 lines later it is at a_i + OMEGA (f + 1). Only the ankle moves, on a circle of radius R_ANKLE about the
    # knee, so every frame's flattened-pose distance between two of these poses is the ankle's chord.
    starts = np.array(list(range(0, 275, 25)) * 2)  # S9's and S11's windows, the same file
    a = OMEGA * (starts + 24)
    f = np.arange(1, 101)
    zv_ade = _chord(OMEGA * f).mean()  # zero velocity holds a_i: the same error in every window
    zv_fde = _chord(OMEGA * 100)
    assert avg["zero-velocity"]["APD"] == 0.0
    assert avg["zero-velocity"]["ADE"] == pytest.approx(zv_ade, rel=1e-4)
    assert avg["zero-velocity"]["FDE"] == pytest.approx(zv_fde, rel=1e-4)
    # Multimodal futures of window i: those of the windows j whose last poses lie within 0.5 m,
    # chord(a_j - a_i) < 0.5 (the window itself and its twin included); against them zero velocity errs by
    # chord(a_j + OMEGA (f + 1) - a_i).
    mmade, mmfde, sizes = [], [], []
    for ai in a:
        similar = [aj for aj in a if _chord(aj - ai) < 0.5]
        sizes.append(len(similar))
        mmade.append(np.mean([_chord(aj + OMEGA * f - ai).mean() for aj in similar]))
        mmfde.append(np.mean([_chord(aj + OMEGA * 100 - ai) for aj in similar]))
    assert avg["zero-velocity"]["MMADE"] == pytest.approx(np.mean(mmade), rel=1e-4)
    assert avg["zero-velocity"]["MMFDE"] == pytest.approx(np.mean(mmfde), rel=1e-4)
    assert result.data["multimodal_set_size"]["mean"] == pytest.approx(np.mean(sizes))
    assert min(sizes) >= 2  # twins at least
    # Constant velocity from the last two given lines: the ankle's chord velocity, extrapolated.
    z = np.exp(1j * OMEGA * f) - 1 - f * (1 - np.exp(-1j * OMEGA))
    assert avg["constant-velocity"]["ADE"] == pytest.approx((R_ANKLE * np.abs(z)).mean(), rel=1e-3)
    # the stochastic baseline and the model draw 3 different futures
    nn = next(m for m in avg if m.startswith("nearest-neighbour"))
    assert avg[nn]["APD"] > 0 and np.isfinite(list(avg[nn].values())).all()
    assert avg["model (3 samples)"]["APD"] > 0 and np.isfinite(list(avg["model (3 samples)"].values())).all()
    assert not any(n.startswith("WARNING") for n in result.notes)


def test_protocol_runs_end_to_end_and_warns_about_seen_subjects(dlow_root, tmp_path_factory):
    # a 10 fps model of the paper's split (S9 and S11 among its training subjects), on its own grid
    clips = [c.resample(10.0) for c in load_clips("h36m-dlow", "train", dlow_root)]
    ck = tiny_checkpoint(tmp_path_factory.mktemp("ck") / "h36m10", "h36m", clips, 10.0)
    result = h36m_stochastic(ck, dlow_root, max_windows=3, samples=4, progress=False)
    assert result.data["windows"] == {"walking": 3}
    assert np.isfinite(list(result.data["average"]["model (4 samples)"].values())).all()
    assert any(n.startswith("WARNING") and "S9 and S11" in n for n in result.notes)
    assert any("resampled from 50 to its 10 fps" in n for n in result.notes)
    text = result.text()
    assert "DLow (published)" in text and "HumanMAC (published)" in text and "another export" in text


def test_cli_runs_the_protocol(dlow_root, ckpt50, cli_json, finite):
    out = cli_json("--protocol", "h36m-stochastic", "--checkpoint", ckpt50, "--data-root", str(dlow_root),
                   "--max-windows", "4", "--samples", "3")
    assert out["protocol"] == "h36m-stochastic" and out["settings"]["samples"] == 3
    rows = out["tables"][0]["rows"]
    assert [r[1] for r in rows[:4]] == ["zero-velocity", "constant-velocity", "nearest-neighbour (3 training futures)",
                                        "model (3 samples)"]
    assert all(np.isfinite(r[2:]).all() for r in rows[:4])
