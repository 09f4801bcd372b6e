"""How fast synthesis and training could be on this machine: the arithmetic a call must do, timed alone.

    .venv/bin/python benchmarks/bench_floor.py                 # shipped CMU model, 2 threads
    .venv/bin/python benchmarks/bench_floor.py --threads 1 --samples 50 --frames 128
    PYTHONPATH=OLD_TREE/src .venv/bin/python benchmarks/bench_floor.py --no-training   # another tree's synthesis

Synthesis: every convolution and matrix product of one ``Synthesizer.complete`` call (K samples of a
``predict:25`` request, the first frames of a CMU test clip) is recorded with its shapes as the call runs, then
replayed alone on random tensors of those shapes, in float32 (the precision synthesis runs in) and in bfloat16.
Their sum is what the call's arithmetic costs on this CPU with torch's own kernels, with no element-wise work, no
NumPy and no Python between the ops: a float32 call cannot be faster (short of a lighter network), whatever else
is removed. The whole call is timed in the same run.

Training: samples per second of the ``cpu`` preset at batch 128 under bf16 autocast (the fastest settings
measured), with the discriminators and classifier, and without them (``train.w_adversarial=0``): the second is
what the generator alone allows, the most that any change to the critics can give.

Prints a table and writes ``benchmarks/results/floor.json``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch
from torch.utils._python_dispatch import TorchDispatchMode

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_train  # noqa: E402
from bench_speed import _timings  # noqa: E402
from motionsynth import hardware  # noqa: E402
from motionsynth.evaluation import clips  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "floor.json"
ARITHMETIC = {torch.ops.aten.convolution.default, torch.ops.aten.mm.default, torch.ops.aten.bmm.default,
              torch.ops.aten.addmm.default, torch.ops.aten._scaled_dot_product_flash_attention_for_cpu.default}


class RecordArithmetic(TorchDispatchMode):
    """Records (op, args with every tensor replaced by its shape) for each matrix product and convolution."""

    def __init__(self):
        super().__init__()
        self.calls: list[tuple] = []

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):
        if func in ARITHMETIC:
            shape = lambda a: ("tensor", tuple(a.shape)) if isinstance(a, torch.Tensor) else a
            self.calls.append((func, [shape(a) for a in args], {k: shape(v) for k, v in (kwargs or {}).items()}))
        return func(*args, **(kwargs or {}))


def replay_ms(calls: list[tuple], dtype: torch.dtype, repeats: int = 5) -> float:
    """Milliseconds to run the recorded ops alone on random ``dtype`` tensors of their shapes (median of
    ``repeats`` passes over all of them, after one warm-up pass)."""
    def build(a):
        return torch.randn(a[1], dtype=dtype) if isinstance(a, tuple) and a and a[0] == "tensor" else a

    inputs = [(f, [build(a) for a in args], {k: build(v) for k, v in kw.items()}) for f, args, kw in calls]

    def run():
        for f, args, kw in inputs:
            f(*args, **kw)

    with torch.no_grad():
        return 1000 * _timings(run, repeats)[0]


def synthesis_floor(samples: int, frames: int, data_root=None, repeats: int = 5) -> dict:
    import motionsynth

    synth = motionsynth.load("cmu")
    clip = clips("cmu", "test", data_root, fps=synth.fps)[0].positions[:frames]
    call = lambda: synth.complete(clip, "predict:25", samples=samples, seed=0)
    call_s, _ = _timings(call, repeats)
    recorder = RecordArithmetic()
    with recorder:
        call()
    return {"request": f"{samples} samples of a {frames}-frame predict:25 request (shipped cmu)",
            "call_ms": 1000 * call_s, "ops": len(recorder.calls),
            "arithmetic_float32_ms": replay_ms(recorder.calls, torch.float32, repeats),
            "arithmetic_bf16_ms": replay_ms(recorder.calls, torch.bfloat16, repeats)}


def training_ceiling(steps: int = 6, warmup: int = 2) -> dict:
    """Samples per second of the cpu preset at batch 128 under bf16, with the critics and without them
    (`bench_train.bench_preset`: median of next_batch + train_step)."""
    settings = ("train.batch_size=128", "train.bf16=true")
    return {name: bench_train.bench_preset("cpu", steps, warmup, "cpu", settings + extra)["samples_per_s"]
            for name, extra in (("with critics", ()), ("generator alone", ("train.w_adversarial=0",)))}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--samples", type=int, default=50)
    ap.add_argument("--frames", type=int, default=128)
    ap.add_argument("--data-root", default=None)
    ap.add_argument("--no-training", action="store_true", help="synthesis only")
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    print(hardware.describe(), flush=True)
    rows = [synthesis_floor(k, args.frames, args.data_root) for k in sorted({1, args.samples})]
    training = {} if args.no_training else training_ceiling()
    print(f"torch {torch.__version__}, {args.threads} threads")
    print("| request | whole call | its convolutions and products alone, float32 | the same in bf16 | ops |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['request']} | {r['call_ms']:.1f} ms | {r['arithmetic_float32_ms']:.1f} ms | "
              f"{r['arithmetic_bf16_ms']:.1f} ms | {r['ops']} |")
    if training:
        print("\ntraining, cpu preset at batch 128 under bf16 autocast (synthetic CMU-skeleton clips): "
              + "; ".join(f"{k} {v:.1f} samples/s" for k, v in training.items()))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"cpu": hardware.facts(), "threads": args.threads, "torch": torch.__version__, "synthesis": rows,
                                    "training_samples_per_s": training}, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
