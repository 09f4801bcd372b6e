"""``benchmarks/bench_speed.py`` (the speed measurements that left the protocols): FLOP counts next to the
machine's measured matrix-multiply rate."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

import bench_speed  # noqa: E402


@pytest.mark.slow
def test_speed_reports_flops_and_matmul_rate(data_root, cmu_ckpt):
    res = bench_speed.speed(cmu_ckpt, data_root, samples=(1, 2), repeats=1, presets=("cpu",), train_batch={"cpu": 4},
                            progress=False)
    assert res.data["matmul_gflops"] > 0
    assert res.data["synthesis"][2]["flops_per_call"] > res.data["synthesis"][1]["flops_per_call"] > 0
    assert res.data["training"]["cpu"]["samples_per_sec"] > 0 and res.data["training"]["cpu"]["batch"] == 4
