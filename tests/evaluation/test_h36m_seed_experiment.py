"""``scripts/seed_experiment.py`` end to end on a tiny generated Human3.6M copy: both runs train for a few steps,
both are scored with h36m-stochastic, and the table comes out."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from h36m_data import write_h36m_copy

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_seed_experiment_trains_scores_and_prints_the_table(tmp_path):
    root = write_h36m_copy(tmp_path / "data", subjects=("S1", "S5", "S6", "S7", "S8", "S9", "S11"),
                           actions=("walking", "eating"), lines=300, full_subjects=())
    out = tmp_path / "runs"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    cmd = [sys.executable, str(REPO / "scripts" / "seed_experiment.py"), "--data-root", str(root), "--out", str(out),
           "--steps", "2", "--samples", "3", "--max-windows", "2", "--device", "cpu",
           "--set", "model.widths=16,32", "--set", "model.latent_channels=8", "--set", "model.disc_width=8",
           "--set", "train.batch_size=4", "--set", "train.val_windows=4"]
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=REPO, timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    # the documented commands ran: both trainings (the second with --one-branch) and both evaluations
    commands = [line for line in done.stdout.splitlines() if line.startswith("$ ")]
    assert len(commands) == 4
    assert "train --data h36m-dlow" in commands[0] and "--set model.window=128" in commands[0]
    assert "--one-branch" in commands[2] and "--one-branch" not in commands[0]
    assert all("evaluate --protocol h36m-stochastic" in c for c in (commands[1], commands[3]))
    assert "| two-branch CVAE | 2 |" in done.stdout and "| one-branch CVAE | 2 |" in done.stdout
    record = json.loads((out / "seed_experiment.json").read_text())
    assert set(record["models"]) == {"two-branch CVAE", "one-branch CVAE"}
    for values in record["models"].values():
        assert np.isfinite([values[k] for k in ("APD", "ADE", "FDE", "MMADE", "MMFDE")]).all()
        assert values["APD"] >= 0
    assert "zero-velocity" in record["baselines"] and record["baselines"]["zero-velocity"]["APD"] == 0.0
    assert (out / "two_branch" / "latest").is_file() and (out / "one_branch_h36m_stochastic.txt").is_file()
    one = json.loads((out / "one_branch" / "config.json").read_text())
    two = json.loads((out / "two_branch" / "config.json").read_text())
    assert two["train"]["two_branch"] is True and one["train"]["two_branch"] is False
    assert one["fps"] == two["fps"] == 50.0 and one["model"]["window"] == 128
