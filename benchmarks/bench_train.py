"""Training speed of the ``cpu`` and ``paper`` presets on this machine: step time and windows (samples) per second.

Runs the real ``Trainer`` (masks, encoding, both CVAE paths, discriminators, classifier, optimisers) on synthetic
clips of the CMU skeleton, so that no dataset is needed: a few warm-up steps, then timed steps, split into the
time to build a batch (``next_batch``) and the optimisation step (``train_step``).

    .venv/bin/python benchmarks/bench_train.py                      # both presets, 5 timed steps each
    .venv/bin/python benchmarks/bench_train.py --presets cpu --steps 20 --threads 2
    .venv/bin/python benchmarks/bench_train.py --presets cpu --against HEAD~3 --rounds 3   # today's code beside REV's
    .venv/bin/python benchmarks/bench_train.py --presets cpu --set train.batch_size=128 --set train.bf16=true

``--against REV`` checks REV out into a temporary git worktree and times its own bench_train.py there (its code,
its presets, no ``--set``) in turns with this tree's, ``--rounds`` times each, so that both meet the same load on
a shared machine; the table gives the median of the rounds and the ratio.

Prints a table and writes ``benchmarks/results/train_speed.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from motionsynth import hardware
from motionsynth.config import Config, preset, set_option
from motionsynth.datasets import WindowDataset
from motionsynth.representation import Representation
from motionsynth.formats.expmap import CMU_SKELETON
from motionsynth.motion import Motion
from motionsynth.train import Data, Trainer

RESULTS = Path(__file__).resolve().parent / "results" / "train_speed.json"
ACTIONS = ["basketball", "basketball_signal", "directing_traffic", "jumping", "running", "soccer", "walking"]


def synthetic_data(cfg: Config, clips: int = 8, frames: int = 600, seed: int = 0) -> Data:
    """Clips of the CMU skeleton whose joints wander smoothly around the rest pose while the root walks forward,
    one of CMU's 7 action labels each: the shapes, label count and value ranges of real training data."""
    rng = np.random.default_rng(seed)
    rest = CMU_SKELETON.rest_positions().astype(np.float32)  # (J, 3)
    t = np.arange(frames, dtype=np.float32)[:, None, None] / cfg.fps
    motions = []
    for c in range(clips):
        freq = rng.uniform(0.5, 2.0, size=(1, rest.shape[0], 3)).astype(np.float32)
        phase = rng.uniform(0, 2 * np.pi, size=(1, rest.shape[0], 3)).astype(np.float32)
        wobble = 0.05 * np.sin(2 * np.pi * freq * t + phase)
        walk = np.zeros((frames, 1, 3), np.float32)
        walk[:, 0, 2] = 1.2 * t[:, 0, 0]  # 1.2 m/s forward
        positions = (rest[None] + wobble + walk).astype(np.float32)
        motions.append(Motion(positions, CMU_SKELETON, cfg.fps, labels={"action": ACTIONS[c % len(ACTIONS)]}))
    labels = {"action": sorted(ACTIONS)}
    train = WindowDataset(motions, cfg.fps, cfg.model.window, labels)
    test = WindowDataset(motions[:2], cfg.fps, cfg.model.window, labels, root=train.root)
    windows, _ = train.sample(512, np.random.default_rng(1), rotate=cfg.train.rotate)
    return Data(train, test, Representation.fit(windows, train.skeleton, train.root, cfg.train.canonical_heading), labels)


def bench_preset(name: str, steps: int, warmup: int, device: str, overrides: tuple[str, ...] = ()) -> dict:
    cfg = preset(name)
    for assignment in overrides:
        cfg = set_option(cfg, assignment)
    data = synthetic_data(cfg)
    trainer = Trainer(cfg, data, device)
    batch_times, step_times = [], []
    for i in range(warmup + steps):
        t0 = time.perf_counter()
        batch = trainer.next_batch()
        t1 = time.perf_counter()
        trainer.train_step(batch)
        if trainer.device.type == "cuda":
            torch.cuda.synchronize()
        t2 = time.perf_counter()
        if i >= warmup:
            batch_times.append(t1 - t0)
            step_times.append(t2 - t1)
    total = [b + s for b, s in zip(batch_times, step_times)]
    B = cfg.train.batch_size
    params = sum(p.numel() for p in trainer.model.parameters())
    return {
        "preset": name, "device": str(trainer.device), "batch_size": B, "window": cfg.model.window,
        "widths": list(cfg.model.widths), "latent_channels": cfg.model.latent_channels,
        "cvae_parameters": params, "warmup_steps": warmup, "timed_steps": steps,
        "step_s_mean": statistics.mean(total), "step_s_median": statistics.median(total),
        "step_s_min": min(total), "batch_s_mean": statistics.mean(batch_times),
        "optimise_s_mean": statistics.mean(step_times), "samples_per_s": B / statistics.median(total),
        "bf16": cfg.train.bf16, "overrides": list(overrides),
    }


def bench_revision(rev: str, presets: str, steps: int, warmup: int, threads: int | None) -> list[dict]:
    """The rows of REV's own bench_train.py, run from a temporary git worktree of REV (its code and presets)."""
    repo = Path(__file__).resolve().parents[1]
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "tree"
        subprocess.run(["git", "-C", str(repo), "worktree", "add", "--detach", "--quiet", str(tree), rev], check=True)
        try:
            out = Path(tmp) / "rows.json"
            cmd = [sys.executable, str(tree / "benchmarks" / "bench_train.py"), "--presets", presets,
                   "--steps", str(steps), "--warmup", str(warmup), "--out", str(out)]
            if threads:
                cmd += ["--threads", str(threads)]
            env = dict(os.environ, PYTHONPATH=str(tree / "src"))
            subprocess.run(cmd, check=True, cwd=tree, env=env, stdout=subprocess.DEVNULL)
            return json.loads(out.read_text())["results"]
        finally:
            subprocess.run(["git", "-C", str(repo), "worktree", "remove", "--force", str(tree)], check=False)


def median_rows(rounds: list[list[dict]]) -> list[dict]:
    """Per preset, the round with the median samples/s."""
    rows = []
    for per_preset in zip(*rounds):
        ordered = sorted(per_preset, key=lambda r: r["samples_per_s"])
        rows.append(dict(ordered[len(ordered) // 2], rounds=[r["samples_per_s"] for r in per_preset]))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--presets", default="cpu,paper", help="comma-separated presets (default: cpu,paper)")
    ap.add_argument("--steps", type=int, default=5, help="timed steps per preset (default 5)")
    ap.add_argument("--warmup", type=int, default=2, help="untimed steps first (default 2)")
    ap.add_argument("--threads", type=int, default=None, help="torch intra-op threads (default: torch's choice)")
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.FIELD=VALUE",
                    help="override a preset field for this tree's rows (repeatable), e.g. train.batch_size=128")
    ap.add_argument("--against", metavar="REV", help="also time git revision REV's code, in turns with this tree's")
    ap.add_argument("--rounds", type=int, default=1, help="with --against: turns of each (default 1)")
    ap.add_argument("--out", type=Path, default=RESULTS, help=f"JSON results (default {RESULTS})")
    args = ap.parse_args()
    if args.steps < 1 or args.warmup < 0 or args.rounds < 1:
        ap.error("--steps and --rounds must be >= 1 and --warmup >= 0")
    if args.threads:
        torch.set_num_threads(args.threads)
    print(hardware.describe(), flush=True)
    presets = [name.strip() for name in args.presets.split(",") if name.strip()]
    ours, theirs = [], []
    for turn in range(args.rounds):
        if args.against:
            print(f"{args.against}: {', '.join(presets)} ({turn + 1}/{args.rounds}) ...", flush=True)
            theirs.append(bench_revision(args.against, ",".join(presets), args.steps, args.warmup, args.threads))
        rows = []
        for name in presets:
            print(f"{name}: {args.warmup} warm-up + {args.steps} timed steps ...", flush=True)
            rows.append(bench_preset(name, args.steps, args.warmup, args.device, tuple(args.overrides)))
        ours.append(rows)
    rows = median_rows(ours)
    if args.against:
        for ours_row, base in zip(rows, median_rows(theirs)):
            ours_row["against"] = {"revision": args.against, **base}
            ours_row["speedup"] = ours_row["samples_per_s"] / base["samples_per_s"]
    head = f"{'preset':<7} {'device':<7} {'batch':>5} {'window':>6} {'params':>9} {'step s':>8} {'batch s':>8} " \
           f"{'samples/s':>10}"
    print(head)
    print("-" * len(head))
    for r in rows:
        print(f"{r['preset']:<7} {r['device']:<7} {r['batch_size']:>5} {r['window']:>6} {r['cvae_parameters']:>9,} "
              f"{r['step_s_median']:>8.3f} {r['batch_s_mean']:>8.3f} {r['samples_per_s']:>10.1f}")
        if "against" in r:
            b = r["against"]
            print(f"  {b['revision']}: batch {b['batch_size']}, {b['step_s_median']:.3f} s a step, "
                  f"{b['samples_per_s']:.1f} samples/s -> this tree {r['speedup']:.2f}x")
    result = {
        "benchmark": "train_speed", "cpu": hardware.facts(), "torch": torch.__version__, "threads": torch.get_num_threads(),
        "cpu_count": os.cpu_count(), "machine": platform.machine(), "processor": platform.processor() or None,
        "python": platform.python_version(), "time": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "results": rows,
        "note": "step s = median of next_batch + train_step; samples/s = batch size / step s; "
                "synthetic clips of the CMU skeleton (38 joints, 7 actions)",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
