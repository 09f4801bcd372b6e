"""Speed of synthesis and training next to FLOP counts and this machine's measured matrix-multiply rate.

    .venv/bin/python benchmarks/bench_speed.py                 # shipped CMU model, presets cpu and paper
    .venv/bin/python benchmarks/bench_speed.py --checkpoint runs/cmu/latest --presets cpu --threads 2

Synthesis: milliseconds per 64-frame window for K = 1 and K = 50 samples (``motionsynth evaluate --protocol
speed``). Training: samples per second of each preset from ``bench_train.py`` (the real Trainer on synthetic CMU
clips), with the FLOPs of one training step counted by ``torch.utils.flop_counter.FlopCounterMode``. Every rate
is printed beside the float32 matmul GFLOP/s measured in the same run. Writes ``benchmarks/results/speed.json``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))  # bench_train.py beside this file

from motionsynth import evaluate as ev  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "speed.json"


def training_rows(presets: list[str], steps: int, warmup: int, device: str = "cpu") -> list[dict]:
    """bench_train.py's samples/s for each preset, plus the FLOPs per training sample of the same step."""
    import bench_train
    from motionsynth.config import preset
    from motionsynth.train import Trainer

    rows = []
    for name in presets:
        r = bench_train.bench_preset(name, steps, warmup, device)
        cfg = preset(name)
        trainer = Trainer(cfg, bench_train.synthetic_data(cfg), device)
        batch = trainer.next_batch()
        r["flops_per_sample"] = ev.count_flops(lambda: trainer.train_step(batch)) / cfg.train.batch_size
        rows.append(r)
    return rows


def run(checkpoint=None, data_root=None, presets=("cpu", "paper"), steps: dict[str, int] | None = None,
        repeats: int = 5, progress: bool = True) -> ev.EvalResult:
    """The speed protocol for synthesis, with bench_train.py's training rows merged into its table."""
    result = ev.speed(checkpoint, data_root, repeats=repeats, presets=(), progress=progress)
    peak = result.data["matmul_gflops"]
    steps = steps or {}
    rows = training_rows(list(presets), steps.get("timed", 3), steps.get("warmup", 1))
    for r in rows:
        achieved = r["flops_per_sample"] * r["samples_per_s"] / 1e9
        result.tables[0].rows.append([f"training, preset {r['preset']} (batch {r['batch_size']}, window {r['window']})",
                                      f"{r['samples_per_s']:.1f} samples/s", r["flops_per_sample"] / 1e9, achieved,
                                      peak, 100 * achieved / peak])
        result.data["training"][r["preset"]] = r
    result.notes.append("Training rows come from benchmarks/bench_train.py: the real Trainer (masks, both CVAE paths, "
                        "discriminators, classifier, optimisers) on synthetic clips of the CMU skeleton, each preset at "
                        f"its own batch size; median of {steps.get('timed', 3)} timed steps after "
                        f"{steps.get('warmup', 1)} warm-up.")
    result.settings["presets"] = list(presets)
    return result


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", default=None, help="synthesis checkpoint (default: the shipped CMU model)")
    ap.add_argument("--data-root", default=None)
    ap.add_argument("--presets", default="cpu,paper")
    ap.add_argument("--steps", type=int, default=3, help="timed training steps per preset")
    ap.add_argument("--warmup", type=int, default=1)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    res = run(args.checkpoint, args.data_root, [p for p in args.presets.split(",") if p],
              {"timed": args.steps, "warmup": args.warmup})
    print(res.text())
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res.to_dict(), indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
