"""The bake-off table (docs/bakeoff.md): for each checkpoint, what it validated at, how fast its settings train,
and how fast it synthesises, every variant timed in turns in one run.

    .venv/bin/python benchmarks/bench_backbones.py runs/bake_cmu_conv runs/bake_cmu_convgate runs/bake_cmu_tf \
        --threads 2

Per checkpoint (a run folder's latest, or any checkpoint folder): its step and the five validation tasks of its
last validated checkpoint (MPJPE on the missing entries, mm, one sample per window, as `motionsynth validate`
prints them), the network's size, training samples per second of its own settings at its own batch
(`bench_train.bench_preset`: the real Trainer on synthetic CMU-skeleton clips, median of next_batch + train_step,
in the precision its settings pick on this CPU),
and the milliseconds of 1 and of 50 samples of a 128-frame `predict:25` request on a real CMU test clip
(median of ``--repeats`` calls). The rounds alternate between the checkpoints, so that a shared machine's load
falls on all of them alike. Prints a Markdown table and writes ``benchmarks/results/backbones.json``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import torch

from motionsynth import hardware
from motionsynth import checkpoint as ckpt

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_speed import _timings  # noqa: E402
from bench_train import bench_preset  # noqa: E402

from motionsynth.config import Config, as_option, differences, preset  # noqa: E402
from motionsynth.evaluation import clips, load_synthesizer  # noqa: E402
from motionsynth.synthesize import SHIPPED  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "backbones.json"
REQUEST_FRAMES = 128


def settings_of(record: dict) -> tuple[str, tuple[str, ...]]:
    """The preset and ``--set`` assignments that rebuild a checkpoint's training settings."""
    cfg = Config.from_dict(record["config"])
    changed = differences(cfg, preset(cfg.preset), ignore=("num_joints", "num_actions", "num_styles", "steps"))
    return cfg.preset, tuple(f"{section}.{name}={as_option(value)}" for section, name, value in changed)


def validation_of(folder: Path) -> dict[str, float]:
    """The model's MPJPE per validation task from the newest record in its run that holds a validation."""
    record = ckpt.load_record(folder)
    if "validation" in record:
        return {task: r["model_mm"] for task, r in record["validation"].items()}
    log = folder.parent / "log.jsonl"
    rows = [json.loads(line) for line in log.read_text().splitlines()] if log.is_file() else []
    val = [r for r in rows if "validation" in r]
    return {task: r["model_mm"] for task, r in val[-1]["validation"].items()} if val else {}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("checkpoints", nargs="+", help="run folders or checkpoint folders")
    p.add_argument("--data-root", default=None)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--rounds", type=int, default=2, help="turns over all checkpoints (default 2)")
    p.add_argument("--steps", type=int, default=3, help="timed training steps a round (default 3)")
    p.add_argument("--repeats", type=int, default=3, help="timed synthesis calls a round (default 3)")
    p.add_argument("--out", type=Path, default=RESULTS)
    args = p.parse_args(argv)
    torch.set_num_threads(args.threads)
    print(hardware.describe(), flush=True)
    folders = [ckpt.resolve(SHIPPED.get(c, c)) for c in args.checkpoints]  # a shipped name, or a folder
    synths = [load_synthesizer(str(f), "cmu") for f in folders]
    clip = clips("cmu", "test", args.data_root, fps=synths[0].fps)[0].positions[:REQUEST_FRAMES]
    rows = [{"checkpoint": str(c), "step": s.record["step"], "backbone": s.record["config"]["model"].get("backbone",
             "conv"), "parameters": sum(t.numel() for t in s.model.parameters()), "validation_mm": validation_of(f),
             "train": [], "k1": [], "k50": []} for c, f, s in zip(args.checkpoints, folders, synths)]
    for turn in range(args.rounds):
        for row, folder, synth in zip(rows, folders, synths):
            print(f"round {turn + 1}/{args.rounds}: {row['checkpoint']} ...", flush=True)
            name, sets = settings_of(synth.record)
            trained = bench_preset(name, args.steps, 1, "cpu", sets)
            row["train"].append(trained["samples_per_s"])
            row["batch_size"] = trained["batch_size"]
            for k in (1, 50):
                row[f"k{k}"].append(1000 * _timings(lambda: synth.complete(clip, "predict:25", samples=k, seed=0),
                                                    args.repeats)[0])
    tasks = list(rows[0]["validation_mm"])
    print("\n| checkpoint | backbone | step | weights | " + " | ".join(tasks)
          + " | train samples/s | 1 sample, ms | 50 samples, ms |")
    print("|" + "---|" * (7 + len(tasks)))
    for r in rows:
        r.update({k: statistics.median(r[k]) for k in ("train", "k1", "k50")})
        print(f"| {r['checkpoint']} | {r['backbone']} | {r['step']} | {r['parameters']:,} | "
              + " | ".join(f"{r['validation_mm'].get(t, float('nan')):.1f}" for t in tasks)
              + f" | {r['train']:.1f} | {r['k1']:.1f} | {r['k50']:.1f} |")
    print(f"\nvalidation: MPJPE (mm) on the missing entries, one sample per window; training at each run's own "
          f"batch and precision ({args.steps} steps x {args.rounds} rounds, median); synthesis: {REQUEST_FRAMES}-frame "
          f"predict:25 request on a CMU test clip, median of {args.repeats} calls x {args.rounds} rounds")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"benchmark": "backbones", "cpu": hardware.facts(), "torch": torch.__version__,
                                    "time": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "rows": rows}, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
