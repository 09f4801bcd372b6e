"""What bf16 could give training: the `cpu` preset's convolution shapes, forward and forward + backward, in float32
and in bfloat16 (pure bf16 tensors, and float32 tensors under ``torch.autocast``), next to the machine's matmul
rates.

    .venv/bin/python benchmarks/bench_conv.py --threads 2

The shapes are those of a training step at batch 128 (decoder at T/2 with the previous output concatenated,
decoder at T/4, last decoder block at T, and a wide layer for scale). Pure bf16 shows what the AMX / AVX-512 bf16
units do for these convolutions; autocast adds the casts a mixed-precision step pays on every call.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import torch
import torch.nn.functional as F

from motionsynth import hardware

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_speed import matmul_gflops  # noqa: E402

#: (batch, in channels, out channels, frames), kernel 3
SHAPES = [(128, 242, 128, 32), (128, 128, 128, 16), (128, 242, 64, 64), (256, 256, 256, 64)]


def _ms(fn, repeats: int) -> float:
    for _ in range(3):
        fn()
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return 1000 * best


def measure(shape: tuple[int, int, int, int], mode: str, repeats: int = 10) -> dict:
    """Fastest forward and forward + backward times of one kernel-3 Conv1d, ms, and the GFLOP/s they reach."""
    B, C, Co, T = shape
    dtype = torch.bfloat16 if mode == "bf16" else torch.float32
    x = torch.randn(B, C, T, dtype=dtype, requires_grad=True)
    w = torch.randn(Co, C, 3, dtype=dtype, requires_grad=True)
    cast = torch.autocast("cpu", dtype=torch.bfloat16) if mode == "autocast" else torch.autocast("cpu", enabled=False)

    def forward():
        with torch.no_grad(), cast:
            F.conv1d(x, w, padding=1)

    def both():
        with cast:
            y = F.conv1d(x, w, padding=1)
        y.float().sum().backward()

    flops = 2 * B * C * Co * 3 * T
    fwd, fwd_bwd = _ms(forward, repeats), _ms(both, repeats)
    return {"shape": list(shape), "mode": mode, "forward_ms": fwd, "forward_gflops": flops / fwd / 1e6,
            "forward_backward_ms": fwd_bwd, "forward_backward_gflops": 3 * flops / fwd_bwd / 1e6}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "results" / "conv.json")
    args = ap.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    print(hardware.describe(), flush=True)
    peak, peak_bf16 = matmul_gflops(), matmul_gflops(dtype=torch.bfloat16)
    rows = [measure(s, m) for s in SHAPES for m in ("float32", "bf16", "autocast")]
    print(f"{torch.get_num_threads()} thread(s); matmul float32 {peak:.0f} GFLOP/s, bf16 {peak_bf16:.0f} GFLOP/s")
    print(f"{'shape (B, Cin, Cout, T)':<26} {'mode':<9} {'fwd ms':>8} {'GFLOP/s':>8} {'fwd+bwd ms':>11} {'GFLOP/s':>8}")
    for r in rows:
        print(f"{str(tuple(r['shape'])):<26} {r['mode']:<9} {r['forward_ms']:>8.2f} {r['forward_gflops']:>8.0f} "
              f"{r['forward_backward_ms']:>11.2f} {r['forward_backward_gflops']:>8.0f}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"cpu": hardware.facts(), "threads": torch.get_num_threads(), "matmul_gflops": peak,
                                    "matmul_gflops_bf16": peak_bf16, "rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
