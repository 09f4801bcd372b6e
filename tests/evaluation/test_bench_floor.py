"""``benchmarks/bench_floor.py`` (the arithmetic of a synthesis call, timed alone): it records every convolution
and product with its shapes, and its replay runs those shapes."""

import sys
from pathlib import Path

import torch
import torch.nn.functional as F

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

import bench_floor  # noqa: E402


def test_records_each_convolution_and_product_with_its_shapes_and_replays_them():
    x, w = torch.randn(4, 6, 16), torch.randn(8, 6, 3)
    a, b = torch.randn(5, 7), torch.randn(7, 2)
    recorder = bench_floor.RecordArithmetic()
    with recorder:
        y = F.conv1d(x, w, padding=1)
        z = a @ b
        (y.relu() + 1).sum()  # element-wise work and reductions are not recorded
    assert y.shape == (4, 8, 16) and z.shape == (5, 2)  # the ops still ran
    ops = [(f.__name__, [s for s in args if isinstance(s, tuple) and s and s[0] == "tensor"]) for f, args, _ in
           recorder.calls]
    assert ops == [("convolution.default", [("tensor", (4, 6, 16)), ("tensor", (8, 6, 3))]),
                   ("mm.default", [("tensor", (5, 7)), ("tensor", (7, 2))])]
    for dtype in (torch.float32, torch.bfloat16):
        assert bench_floor.replay_ms(recorder.calls, dtype, repeats=2) > 0
