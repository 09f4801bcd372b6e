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
    assert res.data["matmul_gflops"] > 0 and res.data["matmul_gflops_bf16"] > 0
    syn = res.data["synthesis"]
    for what in ("64-frame window, predict:10", "128-frame request, predict:25"):
        assert syn[f"{what}, K=2"]["flops_per_call"] > syn[f"{what}, K=1"]["flops_per_call"] > 0
    # the long request runs several windows, so more network work than one window
    assert syn["128-frame request, predict:25, K=1"]["flops_per_call"] > syn["64-frame window, predict:10, K=1"][
        "flops_per_call"]
    assert syn["bf16"]["max_distance_from_float32_mm"] >= 0 and syn["bf16"]["ms_per_call"] > 0
    table = res.tables[0]
    assert "bf16 matmul GFLOP/s" in table.columns and len(table.rows) == 6
    assert res.data["training"]["cpu"]["samples_per_sec"] > 0 and res.data["training"]["cpu"]["batch"] == 4
