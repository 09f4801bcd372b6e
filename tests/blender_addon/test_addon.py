"""The Blender add-on end to end (issue #28): headless Blender installs the zip, imports a 64-frame Bandai-Namco
clip with Blender's defaults, runs every task through the add-on's operator (which runs the motionsynth command),
and each sample action is compared with ``motionsynth complete`` run here on the same clip with the same request:
every bone's position at every frame within 1 mm (the figure is printed), the action's frames and the scene's
frame rate as asked, the given frames as they were and the original action's keys untouched. `.ci/run` installs
Debian's ``blender`` (3.4.1); without it the test is skipped, saying so.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from helpers import blender_or_skip

from motionsynth.cli import main
from motionsynth.formats import load
from motionsynth.synthesize import SHIPPED

REPO = Path(__file__).resolve().parents[2]
DRIVER = Path(__file__).with_name("drive_addon.py")
BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_elderly_007.bvh"
MM = 1e-3
CM = 0.01  # the clip's unit, which Blender keeps (import scale 1)
# Blender's importer turns the Y-up file Z up: (x, y, z) -> (x, -z, y); this is the way back.
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
LABELS = {"action_label": "walk", "style_label": "elderly"}
# name: (task settings, keys selected, bones selected, the CLI request: mask, extra arguments, padded in front)
TASKS = {
    "inbetween": ({"seed": 0}, [11, 41], [], "inbetween:11:29", [], 0),
    "extend_forward": ({"seed": 1, "frames": 16}, [], [], "predict:64", ["--extend", "16"], 0),
    "extend_backward": ({"seed": 2, "frames": 16}, [], [], "past:64", [], 16),
    "limb_repair": ({"seed": 3}, [21, 50], ["LowerArm_L", "Hand_L"], "joints:LowerArm_L,Hand_L@20-49", [], 0),
    "keyframes": ({"seed": 4, "output": "NLA"}, [1, 21, 41, 64], [], "keyframes:0,20,40,63", [], 0),
    "generate": ({"seed": 5, "frames": 64}, [], [], "empty", [], 0),
}
SAMPLES = 2

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not (SHIPPED["bandai"] / "model.safetensors").is_file(),
                                 reason=f"the shipped Bandai-Namco checkpoint is missing from {SHIPPED['bandai']}")]


def cut_clip(source: Path, out: Path, frames: int, pad_front: int = 0) -> Path:
    """The first ``frames`` frames of a BVH file, the first one repeated ``pad_front`` times in front (what
    Blender's exporter writes for frames before an action: its first pose)."""
    lines = source.read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if line.strip().startswith("Frames:"))
    body = lines[at + 2: at + 2 + frames]
    out.write_text("\n".join(lines[:at] + [f"Frames: {frames + pad_front}", lines[at + 1]]
                             + body[:1] * pad_front + body) + "\n")
    return out


@pytest.fixture(scope="module")
def record(tmp_path_factory, data_root) -> dict:
    """Run the add-on in Blender once for every task (and the failures); its record and the clip it used."""
    exe = blender_or_skip("the Blender add-on's end-to-end test")
    tmp = tmp_path_factory.mktemp("addon")
    zipped = subprocess.run([sys.executable, str(REPO / "scripts" / "build_blender_addon.py"), "--out", str(tmp)],
                            capture_output=True, text=True, check=True).stdout.strip()
    clip = cut_clip(data_root / BANDAI_CLIP, tmp / "clip.bvh", 64)  # a neutral name: no labels from it
    command = str(Path(sys.executable).with_name("motionsynth"))
    tasks = [{"name": name, "task": name, "keys": keys, "bones": bones,
              "settings": {"samples": SAMPLES, "model": "bandai", **LABELS, **settings}}
             for name, (settings, keys, bones, *_) in TASKS.items()]
    failures = [
        {"name": "not_executable", "command": str(tmp / "no" / "motionsynth"), "keys": [11, 41],
         "settings": {"task": "inbetween"}},
        {"name": "command_fails", "command": command, "keys": [11, 41],
         "settings": {"task": "inbetween", "model": "PATH", "checkpoint": str(tmp / "no_such_checkpoint")}},
        {"name": "no_gap", "command": command, "keys": [11, 12], "settings": {"task": "inbetween"}},
        {"name": "not_on_path", "command": "", "path": str(tmp / "empty"), "keys": [11, 41],
         "settings": {"task": "inbetween"}},  # last: PATH stays without the command
    ]
    request = tmp / "request.json"
    request.write_text(json.dumps({"zip": zipped, "clip": str(clip), "out": str(tmp / "record.json"),
                                   "command": command, "tasks": tasks, "failures": failures}))
    env = {**os.environ, "BLENDER_USER_SCRIPTS": str(tmp / "user_scripts"),  # never the user's own add-ons
           "BLENDER_USER_CONFIG": str(tmp / "user_config")}
    done = subprocess.run([exe, "--background", "--factory-startup", "--python-exit-code", "1", "--python",
                           str(DRIVER), "--", str(request)], capture_output=True, text=True, timeout=1200, env=env)
    assert done.returncode == 0, f"blender failed:\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}"
    return {"blender": json.loads((tmp / "record.json").read_text()), "clip": clip, "tmp": tmp}


def canonical(heads: list, names: list[str], joints: tuple[str, ...]) -> np.ndarray:
    """Blender's armature-space heads (T, bones, 3) in cm, Z up -> (T, joints, 3) metres, Y up, in ``joints``."""
    idx = [names.index(j) for j in joints]
    return np.asarray(heads)[:, idx] @ Z_UP_TO_Y_UP.T * CM


def cli_samples(clip: Path, out: Path, name: str) -> list:
    """The same request through ``motionsynth complete`` on the clip file: the samples' positions."""
    settings, _, _, spec, extra, pad = TASKS[name]
    if pad:
        clip = cut_clip(clip, out.with_suffix(".bvh"), 64, pad_front=pad)
    code = main(["complete", str(clip), "--mask", spec, *extra, "--samples", str(SAMPLES), "--seed",
                 str(settings["seed"]), "--checkpoint", "bandai", "--action", "walk", "--style", "elderly",
                 "--out", str(out), "--render", "none", "--quiet"])
    assert code == 0
    return [load(out / f"sample_{k}.npz") for k in range(1, SAMPLES + 1)]


@pytest.mark.parametrize("name", list(TASKS))
def test_each_task_matches_the_command_line(record, name):
    rec, tmp = record["blender"], record["tmp"]
    ran = rec["tasks"][name]
    assert ran["error"] is None and ran["result"] == ["FINISHED"]
    expected = [f"clip.{name}.seed{TASKS[name][0]['seed']}.{k}" for k in range(1, SAMPLES + 1)]
    assert sorted(ran["actions"]) == expected and all(a["fake_user"] for a in ran["actions"].values())
    assert ran["keys_unchanged"] and ran["active_action"] == "clip"  # the original action, its keys untouched
    assert ran["fps"] == [rec["fps"], rec["fps_base"]] and rec["fps"] == 30  # the scene's rate kept
    assert ran["objects"] == rec["tasks"]["inbetween"]["objects"]  # the imported samples are gone again
    if TASKS[name][0].get("output") == "NLA":
        assert set(expected) <= set(ran["nla_tracks"])
    frames = 64 + TASKS[name][0].get("frames", 0) * (name.startswith("extend"))
    first = 1 - 16 * (name == "extend_backward")
    samples = cli_samples(record["clip"], tmp / f"cli_{name}", name)
    original = rec["original"]
    given = samples[0].extras["mask"]  # (T, joints): the entries the request gives
    worst = 0.0
    for k, cli in enumerate(samples, start=1):
        action = ran["actions"][expected[k - 1]]
        assert (action["first"], action["last"]) == (first, first + frames - 1)
        mine = canonical(action["heads"], action["names"], cli.skeleton.joint_names)
        assert mine.shape == cli.positions.shape == (frames,) + cli.positions.shape[1:]
        error = np.linalg.norm(mine - cli.positions, axis=-1)
        worst = max(worst, error.max())
        assert error.max() <= 1 * MM, f"{name} sample {k}: {error.max() / MM:.3f} mm from the CLI's"
        # the given entries are the clip's own (where the clip has frames: Blender's frames 1..64)
        clip_heads = canonical(original["heads"], original["names"], cli.skeleton.joint_names)
        at = slice(1 - first, 1 - first + 64)
        kept = np.linalg.norm(mine[at] - clip_heads, axis=-1)[given[at]]
        assert kept.size == 0 or kept.max() <= 1 * MM
    print(f"{name}: add-on vs motionsynth complete, every joint at every frame of {SAMPLES} samples: max "
          f"{worst / MM:.4f} mm")


def test_clear_messages_when_the_command_is_missing_or_fails(record):
    failures = record["blender"]["failures"]
    assert all(f["new"] == 0 for f in failures.values())
    assert "no/motionsynth, is not an executable file (Edit > Preferences > Add-ons > Motionsynth" in \
        failures["not_executable"]["error"]
    assert "the motionsynth command is not on PATH" in failures["not_on_path"]["error"]
    assert "motionsynth complete failed (exit status 2)" in failures["command_fails"]["error"]
    assert "no_such_checkpoint" in failures["command_fails"]["error"]
    assert "keys at frames 11 and 12 leave no frame between them" in failures["no_gap"]["error"]
