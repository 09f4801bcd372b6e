"""The add-on's Blender-free parts (no Blender needed): each task's frames and mask spec, the command line, the
command lookup, and the child process it polls, reads progress from and cancels (Esc)."""

from __future__ import annotations

import os
import stat
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from motionsynth.masks import MaskSpec
from motionsynth.formats.bvh import read_bvh

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "blender"))
from motionsynth_blender import job, tasks  # noqa: E402  (the add-on folder, not an installed package)


BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_elderly_007.bvh"


@pytest.fixture(scope="module")
def skeleton(data_root):
    """bandai21, the skeleton of the Bandai-Namco clips and model."""
    return read_bvh(data_root / BANDAI_CLIP).skeleton


def given(request: tasks.Request, skeleton) -> np.ndarray:
    """The (T, J) mask the request's spec builds over its exported frames."""
    return MaskSpec.parse(request.spec).build(request.num_frames, skeleton)


def test_inbetween_fills_strictly_between_the_first_and_last_selected_keys(skeleton):
    r = tasks.inbetween(1, 64, [41, 11, 11])
    assert (r.first, r.last, r.spec, r.notes) == (1, 64, "inbetween:11:29", ())
    rows = given(r, skeleton).all(axis=1)
    assert rows[:11].all() and not rows[11:40].any() and rows[40:].all()  # frames 12..40 missing
    assert "1 selected keys between frames 11 and 41" in tasks.inbetween(1, 64, [11, 30, 41]).notes[0]
    with pytest.raises(tasks.RequestError, match="selected: 11"):
        tasks.inbetween(1, 64, [11])
    with pytest.raises(tasks.RequestError, match="frames 11 and 12 leave no frame"):
        tasks.inbetween(1, 64, [11, 12])
    with pytest.raises(tasks.RequestError, match="frame.s. 70 lie outside the action's frames 1..64"):
        tasks.inbetween(1, 64, [11, 70])


@pytest.mark.parametrize("backward", [False, True])
def test_extend_gives_the_action_and_synthesises_the_new_frames(backward, skeleton):
    r = tasks.extend(1, 64, 16, backward=backward)
    assert (r.first, r.last) == ((-15, 64) if backward else (1, 80))
    rows = given(r, skeleton).all(axis=1)
    new = slice(0, 16) if backward else slice(64, 80)
    assert not rows[new].any() and rows.sum() == 64
    with pytest.raises(tasks.RequestError, match="0 frames; expected 1 or more"):
        tasks.extend(1, 64, 0)


def test_limb_repair_over_the_selected_span_or_the_whole_action(skeleton):
    r = tasks.limb_repair(1, 64, ["LowerArm_L", "Hand_L"], [50, 21])
    assert r.spec == "joints:LowerArm_L,Hand_L@20-49"
    mask, sk = given(r, skeleton), skeleton
    arm = [sk.index("LowerArm_L"), sk.index("Hand_L")]
    assert not mask[20:50, arm].any() and mask[:20].all() and mask[50:].all()
    assert np.delete(mask, arm, axis=1).all()
    assert tasks.limb_repair(5, 10, ["Hand_L"], []).spec == "joints:Hand_L@0-5"
    with pytest.raises(tasks.RequestError, match="select the bones"):
        tasks.limb_repair(1, 64, [], [])
    with pytest.raises(tasks.RequestError, match="'Hand L' hold a comma"):
        tasks.limb_repair(1, 64, ["Hand L"], [])


def test_keyframes_keep_only_the_keys(skeleton):
    r = tasks.keyframes(1, 64, [1, 21, 41, 64])
    assert r.spec == "keyframes:0,20,40,63"
    assert np.flatnonzero(given(r, skeleton).all(axis=1)).tolist() == [0, 20, 40, 63]
    assert tasks.keyframes(1, 64, [30]).spec == "keyframes:at=29"
    with pytest.raises(tasks.RequestError, match="every frame 1..4 is keyed"):
        tasks.keyframes(1, 4, [1, 2, 3, 4])


def test_generate_gives_nothing(skeleton):
    r = tasks.generate(10, 48)
    assert (r.first, r.last, r.spec) == (10, 57, "empty") and not given(r, skeleton).any()


def test_command_line():
    r = tasks.inbetween(1, 64, [11, 41])
    argv = tasks.command_line("/x/motionsynth", r, "clip.bvh", "out", up="z", checkpoint="bandai", samples=2,
                              seed=7, temperature=0.5, action="walk")
    assert argv == ["/x/motionsynth", "complete", "clip.bvh", "--up", "z", "--joint-map", "auto", "--mask",
                    "inbetween:11:29", "--checkpoint", "bandai", "--samples", "2", "--seed", "7", "--temperature",
                    "0.5", "--out", "out", "--bvh", "--render", "none", "--action", "walk"]
    assert tasks.action_name("walk", "inbetween", 7, 2) == "walk.inbetween.seed7.2"
    with pytest.raises(tasks.RequestError, match="give a checkpoint path"):
        tasks.command_line("m", r, "c", "o", up="z", checkpoint="", samples=1, seed=0, temperature=1.0)


def test_find_command(tmp_path, monkeypatch):
    exe = tmp_path / "motionsynth"
    exe.write_text("#!/bin/sh\n")
    with pytest.raises(job.CommandError, match="is not an executable file"):
        job.find_command(str(exe))
    exe.chmod(exe.stat().st_mode | stat.S_IXUSR)
    assert job.find_command(str(exe)) == str(exe)
    monkeypatch.setenv("PATH", str(tmp_path))
    assert job.find_command("") == str(exe)
    monkeypatch.setenv("PATH", str(tmp_path / "nothing"))
    with pytest.raises(job.CommandError, match="the motionsynth command is not on PATH"):
        job.find_command("")


def python(code: str) -> list[str]:
    return [sys.executable, "-c", code]


def test_job_reads_progress_and_the_error_of_a_failed_command(tmp_path):
    bar = "import sys; sys.stderr.write('synthesising:  50%|#   | 2/4 [00:01<00:01]\\r'); sys.stderr.flush()"
    j = job.Job(python(bar + "; sys.stderr.write('\\nmotionsynth: error: --mask x: bad\\n'); sys.exit(2)"),
                tmp_path)
    code = j.wait(60)
    assert code == 2 and j.progress() == (2, 4)
    assert str(j.failure(code)) == ("motionsynth -c failed (exit status 2): synthesising:  50%|#   | 2/4 "
                                    "[00:01<00:01] | motionsynth: error: --mask x: bad")


def test_job_cancel_stops_the_command(tmp_path):
    j = job.Job(python("import time; time.sleep(60)"), tmp_path)
    assert j.poll() is None and j.progress() is None
    t0 = time.monotonic()
    j.cancel()
    assert j.cancelled and j.process.poll() is not None and time.monotonic() - t0 < 5
    with pytest.raises(job.CommandError, match="did not finish within 0.2 s; stopped"):
        job.Job(python("import time; time.sleep(60)"), tmp_path / "again").wait(0.2)
    with pytest.raises(job.CommandError, match="could not start"):
        job.Job([str(tmp_path / "missing")], tmp_path / "missing_log")
    assert os.path.isfile(tmp_path / "stdout.txt")
