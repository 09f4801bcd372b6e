"""Diversity of predicted futures: APD of K samples on CMU-Mocap test clips, with 25 given frames.

    .venv/bin/python benchmarks/bench_diversity.py                              # the shipped CMU model
    .venv/bin/python benchmarks/bench_diversity.py --checkpoint cmu --checkpoint runs/cmu_one_branch

Protocol (fixed, so numbers from different checkpoints compare):

- clips: ``test/<action>/<action>_1.txt`` of the five CMU actions with both training and test files (basketball,
  jumping, running, soccer, walking), frame 0 (a rest pose) dropped, every 2nd frame (the model's 60 fps);
- windows: the model's window length W (64 frames for the CPU preset), up to ``--windows-per-file`` starts evenly
  spaced over each clip (every start is listed in the JSON);
- given: the first 25 frames of each window; predicted: the other W - 25;
- K = 10 samples per window, seed = the window's index, conditioned on the clip's action label (``--no-labels``:
  unconditioned);
- APD (DLow): the mean over the K (K - 1) / 2 pairs of samples of the L2 distance between the flattened predicted
  frames (all frames x joints x 3 at once), in metres, on root-relative joints (the root's position subtracted
  per frame, as DLow scores poses) and on global positions. ADE (best of K, root-relative, metres) is reported
  beside it: diversity is only worth having when one of the samples stays close to what really happened.

Writes ``benchmarks/results/diversity.json`` and prints a table.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from motionsynth import hardware  # noqa: E402
from motionsynth.formats.expmap import read_cmu_expmap  # noqa: E402
from motionsynth.metrics import ade, apd  # noqa: E402
from motionsynth.paths import dataset_dir  # noqa: E402
from motionsynth.synthesize import load  # noqa: E402

ACTIONS = ("basketball", "jumping", "running", "soccer", "walking")
GIVEN = 25
SAMPLES = 10


def test_windows(synth, data_root: str | None, per_file: int) -> list[dict]:
    """The benchmark windows: file, action, start frame (at the model's rate) and the (W, J, 3) positions."""
    root = dataset_dir("cmu_mocap", data_root) / "test"
    W = synth.window
    windows = []
    for action in ACTIONS:
        path = root / action / f"{action}_1.txt"
        clip = read_cmu_expmap(path)[1:].resample(synth.fps)
        if not clip.skeleton.same_structure(synth.skeleton):
            raise SystemExit(f"{path}: skeleton {clip.skeleton.name} does not fit the checkpoint's "
                             f"{synth.skeleton.name}; this benchmark needs a CMU-Mocap model")
        if clip.num_frames < W:
            print(f"skipped {path}: {clip.num_frames} frames, shorter than the window of {W}", file=sys.stderr)
            continue
        starts = np.unique(np.rint(np.linspace(0, clip.num_frames - W, per_file)).astype(int))
        for s in starts:
            windows.append({"file": str(path.relative_to(root.parent)), "action": action, "start": int(s),
                            "positions": clip.positions[s:s + W]})
    return windows


def root_relative(x: np.ndarray, root: int) -> np.ndarray:
    return x - x[..., root:root + 1, :]


def measure(checkpoint: str | None, data_root: str | None, per_file: int, labels: bool) -> dict:
    synth = load(checkpoint)
    windows = test_windows(synth, data_root, per_file)
    root = synth.skeleton.root
    rows, t0 = [], time.perf_counter()
    for i, w in enumerate(windows):
        action = w["action"] if labels and w["action"] in synth.actions else None
        out = synth.predict(w["positions"][:GIVEN], frames=synth.window - GIVEN, samples=SAMPLES, seed=i,
                            action=action)
        future = np.stack([m.positions[GIVEN:] for m in out])  # (K, W - 25, J, 3)
        truth = w["positions"][GIVEN:]
        rows.append({"file": w["file"], "action": w["action"], "start": w["start"], "seed": i,
                     "label": action,
                     "apd_m": apd(root_relative(future, root)), "apd_global_m": apd(future),
                     "ade_m": ade(root_relative(future, root), root_relative(truth, root))})
    seconds = time.perf_counter() - t0
    per_action = {}
    for a in ACTIONS:
        sel = [r for r in rows if r["action"] == a]
        if sel:
            per_action[a] = {k: float(np.mean([r[k] for r in sel])) for k in ("apd_m", "apd_global_m", "ade_m")}
            per_action[a]["windows"] = len(sel)
    mean = {k: float(np.mean([r[k] for r in rows])) for k in ("apd_m", "apd_global_m", "ade_m")}
    rec = synth.record
    return {"checkpoint": str(checkpoint or "cmu"), "step": rec.get("step"), "data": rec.get("data"),
            "code_revision": rec.get("code_revision"), "fps": synth.fps, "window": synth.window,
            "given_frames": GIVEN, "predicted_frames": synth.window - GIVEN, "samples": SAMPLES,
            "labels": labels, "mean": mean, "per_action": per_action, "windows": rows,
            "seconds": round(seconds, 1)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", action="append", default=None, metavar="C",
                    help="a shipped name (cmu) or a checkpoint/run folder; repeat to compare (default: cmu)")
    ap.add_argument("--data-root", default=None, metavar="DIR")
    ap.add_argument("--windows-per-file", type=int, default=8, metavar="N")
    ap.add_argument("--no-labels", action="store_true", help="predict without the action label")
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "results" / "diversity.json")
    args = ap.parse_args(argv)
    print(hardware.describe(), flush=True)
    results = [measure(c, args.data_root, args.windows_per_file, not args.no_labels)
               for c in (args.checkpoint or [None])]
    report = {
        "cpu": hardware.facts(),
        "benchmark": "diversity (APD) of predicted futures, CMU-Mocap test clips",
        "protocol": {"actions": list(ACTIONS), "given_frames": GIVEN, "samples": SAMPLES,
                     "fps": "the model's (60 for the shipped CMU model: every 2nd frame of the ~120 Hz files)",
                     "apd": "mean pairwise L2 distance of flattened predicted frames, metres (DLow)",
                     "apd_m": "root-relative joints", "apd_global_m": "global positions",
                     "ade_m": "best of K mean per-frame pose L2 error, root-relative, metres",
                     "seeds": "window index", "windows_per_file": args.windows_per_file},
        "machine": f"{platform.machine()}, {__import__('os').cpu_count()} cores, Python {platform.python_version()}",
        "results": results,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=1))
    print(f"APD of {SAMPLES} samples over the predicted frames (given {GIVEN}), metres; ADE best of {SAMPLES}")
    print("| checkpoint | step | windows | " + " | ".join(f"APD {a}" for a in ACTIONS) +
          " | APD mean | APD global | ADE mean |")
    print("|---" * (len(ACTIONS) + 6) + "|")
    for r in results:
        cells = [f"{r['per_action'][a]['apd_m']:.3f}" if a in r["per_action"] else "-" for a in ACTIONS]
        print(f"| {r['checkpoint']} | {r['step']} | {len(r['windows'])} | " + " | ".join(cells) +
              f" | {r['mean']['apd_m']:.3f} | {r['mean']['apd_global_m']:.3f} | {r['mean']['ade_m']:.3f} |")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
