"""Pin what the shipped checkpoints produce, so that a refactor can prove it changed no result.

    .venv/bin/python scripts/pin_samples.py            # rewrite tests/data/pinned_<name>.npz for every shipped model

For each shipped checkpoint it stores, for fixed clips, masks and seeds: the samples of every task through the
public API (one window and a multi-window request), the evaluation's batched path, and the loss logs of three
training steps from a fixed seed. `tests/test_pinned.py` recomputes them and compares (1e-5 m on one-window
positions; its TOLERANCE_M says where the two CPU kinds differ more).
Each file also holds the SHA-256 of the weights it was made with: shipping new weights means running this script
again in the same commit (the test fails until then). Otherwise it is run only by a commit that changes results
on purpose and says so (as the bone-length projection did); a refactor never runs it.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "tests" / "data"
#: One test clip per model: CMU walking (120 Hz, resampled by the API) and a Bandai test clip (30 fps).
CLIPS = {"cmu": "cmu_mocap/test/walking/walking_1.txt",
         "bandai": "bandai_namco_2/data/dataset-2_walk-turn-left_active_007.bvh"}
#: (name, mask spec, extra keyword arguments of `complete`) on a 64-frame window of the clip.
TASKS = (
    ("predict", "predict:25", {}),
    ("inbetween", "inbetween:10:30", {}),
    ("keyframes", "keyframes:8", {}),
    ("left_arm", "joints:left_arm", {}),
    ("random", "random:0.5:seed=3", {}),
    ("limb_range", "joints:right_leg@16-47", {}),
    ("predict_t0", "predict:25", {"temperature": 0.0}),
)
SAMPLES, SEED = 2, 0


def weights_sha(folder: Path) -> str:
    return hashlib.sha256((folder / "model.safetensors").read_bytes()).hexdigest()


def compute(name: str, data_root: Path) -> dict[str, np.ndarray]:
    """Every pinned array of one shipped model (see the module docstring)."""
    import motionsynth
    from motionsynth import formats

    synth = motionsynth.load(name)
    clip = formats.load(data_root / CLIPS[name])
    if abs(clip.fps - synth.fps) > 1e-6:
        clip = clip.resample(synth.fps)
    window = clip.positions[:synth.window]
    out: dict[str, np.ndarray] = {}
    for task, spec, kw in TASKS:
        out[f"complete/{task}"] = np.stack([m.positions for m in synth.complete(window, spec, samples=SAMPLES,
                                                                                  seed=SEED, **kw)])
    action = synth.actions[0] if synth.actions else None
    out["complete/generate"] = np.stack([m.positions for m in synth.generate(action=action, samples=SAMPLES,
                                                                              seed=SEED)])
    # Longer than a window: several windows with hand-overs, and a long generation.
    long = clip.positions[:int(2.5 * synth.window)]
    out["complete/long_predict"] = np.stack([m.positions for m in synth.predict(long[:40], frames=len(long) - 40,
                                                                                 samples=SAMPLES, seed=SEED)])
    out["complete/long_generate"] = np.stack([m.positions for m in synth.generate(
        action=action, frames=int(2.5 * synth.window), samples=SAMPLES, seed=SEED)])
    out["batch"] = _batch(synth, clip.positions)
    out["train_logs"], out["train_log_names"] = _train_logs(synth, data_root)
    return out


def _batch(synth, positions: np.ndarray) -> np.ndarray:
    """The evaluation's batched path on four windows: prediction, in-betweening, a limb, nothing given."""
    from motionsynth.masks import parse_mask

    W = synth.window
    starts = [0, 8, 16, 24]
    wins = np.stack([positions[s:s + W] for s in starts])
    masks = np.stack([parse_mask(spec, W, synth.skeleton) for spec in
                      ("predict:10", "inbetween:10:30", "joints:left_arm", "empty")])
    action = 0 if synth.actions else -1
    return _complete_batch(synth, wins, masks, action)


def _complete_batch(synth, wins, masks, action):
    return synth.complete_batch(wins, masks, samples=SAMPLES, seed=SEED, action=action)


def _train_logs(synth, data_root: Path) -> tuple[np.ndarray, np.ndarray]:
    """Loss logs of three training steps of the shipped model's own config (batch 8, seed 0)."""
    import torch

    from motionsynth.config import Config
    from motionsynth import train as tr

    torch.manual_seed(0)
    cfg = Config.from_dict(synth.record["config"])
    cfg.train.batch_size = 8
    cfg.train.seed = 0
    data = tr.prepare_data(cfg, data_root, verbose=False)
    trainer = tr.Trainer(cfg, data)
    rows = []
    for _ in range(3):
        logs = trainer.train_step(trainer.next_batch())
        rows.append(logs)
    names = sorted(rows[0])
    return np.array([[r[k] for k in names] for r in rows], np.float64), np.array(names)


def main() -> int:
    import torch

    torch.set_num_threads(1)  # reductions in one order, whatever the machine
    from motionsynth.synthesize import SHIPPED

    data_root = Path(os.environ.get("MOTIONSYNTH_DATA") or REPO.parent / "shared" / "data")
    OUT.mkdir(parents=True, exist_ok=True)
    for name, folder in SHIPPED.items():
        arrays = compute(name, data_root)
        arrays["weights_sha256"] = np.array(weights_sha(folder))
        np.savez_compressed(OUT / f"pinned_{name}.npz", **arrays)
        print(f"wrote {OUT / f'pinned_{name}.npz'}: {json.dumps(sorted(arrays))}")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(REPO / "src"))
    sys.exit(main())
