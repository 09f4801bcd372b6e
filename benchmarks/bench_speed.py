"""Speed of synthesis and training next to FLOP counts and this machine's measured matrix-multiply rate.

    .venv/bin/python benchmarks/bench_speed.py                 # shipped CMU model, presets cpu and paper
    .venv/bin/python benchmarks/bench_speed.py --checkpoint runs/cmu/latest --presets cpu --threads 2

Synthesis: milliseconds per call for K = 1 and K = 50 samples, of one 64-frame window and of a 128-frame request
(`speed`, also run by ``run_all.py --only speed``). Training: samples per second of each preset from ``bench_train.py`` (the real Trainer on synthetic
CMU clips), with the FLOPs of one training step counted by ``torch.utils.flop_counter.FlopCounterMode``. Every rate
is printed beside the float32 matmul GFLOP/s measured in the same run. Writes ``benchmarks/results/speed.json``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))  # bench_train.py beside this file

from motionsynth import hardware  # noqa: E402
from motionsynth.evaluation import (CMU_PROTOCOL_FPS, EvalResult, Table, clips, load_synthesizer,  # noqa: E402
                                    progress_bar)
from motionsynth.evaluation.common import checkpoint_name  # noqa: E402
from motionsynth.formats.expmap import CMU_SKELETON  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "speed.json"


# ---------------------------------------------------------------------------------------------- measurements
def matmul_gflops(n: int = 1024, repeats: int = 20, dtype: torch.dtype = torch.float32) -> float:
    """The machine's matrix-multiply rate in ``dtype``, GFLOP/s: ``2 n^3`` per n x n product over the fastest of
    ``repeats`` products (the practical peak; slower runs are other work on the machine), at torch's current
    thread count."""
    a, b = torch.randn(n, n, dtype=dtype), torch.randn(n, n, dtype=dtype)
    for _ in range(2):
        a @ b
    best = math.inf
    for _ in range(repeats):
        t = time.perf_counter()
        a @ b
        best = min(best, time.perf_counter() - t)
    return 2 * n ** 3 / best / 1e9


def count_flops(fn: Callable[[], Any]) -> int:
    """Floating-point operations of one call, counted by ``torch.utils.flop_counter.FlopCounterMode``
    (matrix multiplies and convolutions, forward and backward; element-wise work is not counted)."""
    from torch.utils.flop_counter import FlopCounterMode

    with FlopCounterMode(display=False) as counter:
        fn()
    return int(counter.get_total_flops())


def _timings(fn: Callable[[], Any], repeats: int) -> tuple[float, float]:
    """(median, fastest) seconds of ``repeats`` calls after one warm-up call."""
    fn()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return float(np.median(times)), float(min(times))


def train_throughput(preset_name: str, data_root=None, batch: int | None = None, steps: int = 3) -> dict[str, Any]:
    """Training samples per second of a preset on CMU-Mocap: median over ``steps`` timed steps (after one
    warm-up) of the full step (generator, both discriminators, classifier), plus its FLOP count per sample."""
    from motionsynth.config import preset
    from motionsynth.train import Trainer, prepare_data

    cfg = preset(preset_name)
    cfg.data, cfg.fps = "cmu", CMU_PROTOCOL_FPS
    if batch:
        cfg.train.batch_size = batch
    trainer = Trainer(cfg, prepare_data(cfg, data_root, verbose=False))
    batches = [trainer.next_batch() for _ in range(steps + 2)]
    trainer.train_step(batches[0])
    flops = count_flops(lambda: trainer.train_step(batches[1]))
    times = []
    for b in batches[2:]:
        t = time.perf_counter()
        trainer.train_step(b)
        times.append(time.perf_counter() - t)
    sec = float(np.median(times))
    B = cfg.train.batch_size
    return {"preset": preset_name, "batch": B, "window": cfg.model.window, "sec_per_step": sec,
            "samples_per_sec": B / sec, "flops_per_sample": flops / B, "threads": torch.get_num_threads()}


SPEED_NOTES = (
    "FLOPs are counted by torch.utils.flop_counter.FlopCounterMode (matrix multiplies and convolutions; "
    "element-wise work is not counted), per synthesis call or per training sample.",
    "'matmul GFLOP/s' is the fastest of 20 1024x1024 matrix products timed in the same run, in float32 and in "
    "bfloat16: the practical peaks of this machine at this thread count; '% of matmul' compares each workload "
    "(from median times) with the float32 one, the precision it runs in. Timings are wall-clock: other work on "
    "the machine slows them.",
    "Synthesis times are medians of repeated Synthesizer.complete calls (encode, network, decode, bone "
    "lengths): one window with the prediction mask predict:10, and a 128-frame request predict:25 (four "
    "windows, each conditioned on the one before); training times are medians of full training steps "
    "(generator, discriminators, classifier).",
    "The bf16 row runs the same 128-frame request under torch.autocast(bfloat16) and gives its largest "
    "distance from the float32 samples: synthesis stays in float32, as bf16 is neither within 0.1 mm of it nor "
    "faster at these sizes.",
)


def speed(checkpoint=None, data_root=None, samples: Sequence[int] = (1, 50), repeats: int = 5,
          presets: Sequence[str] = ("cpu", "paper"), train_batch: dict[str, int] | None = None,
          progress: bool = True) -> EvalResult:
    """Milliseconds per synthesised window (K = 1 and K = 50 samples, prediction mask on a real CMU test window)
    and training samples per second of each preset on CMU-Mocap (`train_throughput`), each next to its FLOP count
    and the machine's measured float32 matrix-multiply rate in the same run. ``train_batch`` overrides a preset's
    batch (e.g. to keep the ``paper`` preset affordable on a CPU); the table states the batch used."""
    t0 = time.time()
    synth = load_synthesizer(checkpoint, "cmu")
    peak, peak_bf16 = matmul_gflops(), matmul_gflops(dtype=torch.bfloat16)
    is_cmu = list(synth.skeleton.joint_names) == list(CMU_SKELETON.joint_names)
    clip = clips("cmu", "test", data_root, fps=synth.fps)[0] if is_cmu else None
    W, J, long = synth.window, synth.skeleton.num_joints, 128
    frames = clip.positions if clip is not None and clip.num_frames >= long else np.zeros((long, J, 3), np.float32)
    window_mask = np.zeros((W, J), bool)
    window_mask[:10] = True
    requests = [(f"{W}-frame window, predict:10", frames[:W], window_mask),
                (f"{long}-frame request, predict:25", frames[:long], "predict:25")]
    rows, data = [], {"matmul_gflops": peak, "matmul_gflops_bf16": peak_bf16, "threads": torch.get_num_threads(),
                      "device": str(synth.device), "synthesis": {}, "training": {}}
    for (what, positions, mask), k in progress_bar([(r, k) for r in requests for k in samples], "speed: synthesis",
                                                   progress):
        run = lambda: synth.complete(positions, mask, samples=k, seed=0)
        sec, best = _timings(run, repeats)
        flops = count_flops(run)
        data["synthesis"][f"{what}, K={k}"] = {"ms_per_call": 1000 * sec, "ms_per_call_fastest": 1000 * best,
                                                "ms_per_sample": 1000 * sec / k, "flops_per_call": flops}
        achieved = flops / sec / 1e9
        rows.append([f"synthesis, {what}, K={k}",
                     f"{1000 * sec:.1f} ms/call, fastest {1000 * best:.1f} ({1000 * sec / k:.2f} ms/sample)",
                     flops / 1e9, achieved, peak, peak_bf16, 100 * achieved / peak])
    # the same long request under bf16 autocast: how far it lands from float32, and how fast it is
    what, positions, mask = requests[-1]
    k = max(samples)
    float32 = np.stack([m.positions for m in synth.complete(positions, mask, samples=k, seed=0)])

    def bf16():
        with torch.autocast("cpu", dtype=torch.bfloat16):
            return synth.complete(positions, mask, samples=k, seed=0)

    sec, best = _timings(bf16, repeats)
    moved = float(np.linalg.norm(np.stack([m.positions for m in bf16()]) - float32, axis=-1).max())
    data["synthesis"]["bf16"] = {"request": f"{what}, K={k}", "ms_per_call": 1000 * sec,
                                 "max_distance_from_float32_mm": 1000 * moved}
    rows.append([f"synthesis, {what}, K={k}, bf16 autocast (not used)",
                 f"{1000 * sec:.1f} ms/call; up to {1000 * moved:.1f} mm from float32", flops / 1e9,
                 flops / sec / 1e9, peak, peak_bf16, 100 * flops / sec / 1e9 / peak_bf16])
    for name in progress_bar(presets, "speed: training", progress):
        r = train_throughput(name, data_root, batch=(train_batch or {}).get(name))
        data["training"][name] = r
        achieved = r["flops_per_sample"] * r["samples_per_sec"] / 1e9
        rows.append([f"training, preset {name} (batch {r['batch']}, window {r['window']})",
                     f"{r['samples_per_sec']:.1f} samples/s", r["flops_per_sample"] / 1e9, achieved, peak,
                     peak_bf16, 100 * achieved / peak])
    table = Table(f"speed on {synth.device} with {torch.get_num_threads()} thread(s)",
                  ["what", "measured", "GFLOP per item", "achieved GFLOP/s", "float32 matmul GFLOP/s",
                   "bf16 matmul GFLOP/s", "% of matmul"], rows, digits=2)
    return EvalResult("speed", "Synthesis and training speed", checkpoint_name(synth),
                      {"samples": list(samples), "repeats": repeats, "presets": list(presets),
                       "train_batch": train_batch or {}}, [f"synthesis window: first {W} frames of a CMU test clip"],
                      list(SPEED_NOTES), [table], data, time.time() - t0)


# ---------------------------------------------------------------------------------------------- the benchmark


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
        r["flops_per_sample"] = count_flops(lambda: trainer.train_step(batch)) / cfg.train.batch_size
        rows.append(r)
    return rows


def run(checkpoint=None, data_root=None, presets=("cpu", "paper"), steps: dict[str, int] | None = None,
        repeats: int = 5, progress: bool = True) -> EvalResult:
    """`speed` for synthesis, with bench_train.py's training rows merged into its table."""
    result = speed(checkpoint, data_root, repeats=repeats, presets=(), progress=progress)
    peak, peak_bf16 = result.data["matmul_gflops"], result.data["matmul_gflops_bf16"]
    steps = steps or {}
    rows = training_rows(list(presets), steps.get("timed", 3), steps.get("warmup", 1))
    for r in rows:
        achieved = r["flops_per_sample"] * r["samples_per_s"] / 1e9
        result.tables[0].rows.append([f"training, preset {r['preset']} (batch {r['batch_size']}, window {r['window']})",
                                      f"{r['samples_per_s']:.1f} samples/s", r["flops_per_sample"] / 1e9, achieved,
                                      peak, peak_bf16, 100 * achieved / peak])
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
    print(hardware.describe(), flush=True)
    res = run(args.checkpoint, args.data_root, [p for p in args.presets.split(",") if p],
              {"timed": args.steps, "warmup": args.warmup})
    print(res.text())
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res.to_dict(), indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
