"""Where the time goes: torch.profiler tables of one ``cpu``-preset training step and of one 50-sample synthesis
call of the shipped CMU model (a 128-frame ``predict:25`` request, several windows).

    .venv/bin/python benchmarks/bench_profile.py                  # both, 2 threads, tables on stdout
    .venv/bin/python benchmarks/bench_profile.py --threads 1 --rows 15 --out benchmarks/results/profile.md

Training runs the real ``Trainer`` on the synthetic CMU-skeleton clips of ``bench_train.py`` (no data needed); the
synthesis call goes through the public ``Synthesizer.complete``. Each table is sorted by self CPU time, and a
line above it splits the wall time into the network (every ``aten::`` op), the representation's NumPy work
(encode / decode), the bone-length projection and Python between ops (the rest). Run it with ``PYTHONPATH`` set
to another tree's ``src`` (e.g. a ``git worktree`` of an older commit) to profile that code with the same script.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch
from torch.profiler import ProfilerActivity, profile, record_function

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_train  # noqa: E402
from motionsynth import hardware  # noqa: E402
from motionsynth.config import preset  # noqa: E402
from motionsynth.train import Trainer  # noqa: E402


def _table(prof, rows: int) -> str:
    return prof.key_averages().table(sort_by="self_cpu_time_total", row_limit=rows, max_name_column_width=48)


def _split(prof, wall_s: float, labels: tuple[str, ...]) -> str:
    """Wall time split into the labelled regions and the network's ops."""
    events = prof.key_averages()
    region = {lab: next((e.cpu_time_total for e in events if e.key == lab), 0.0) / 1e6 for lab in labels}
    ops = sum(e.self_cpu_time_total for e in events if e.key.startswith("aten::")) / 1e6
    parts = [f"wall {wall_s * 1000:.0f} ms"] + [f"{k} {v * 1000:.0f} ms" for k, v in region.items()]
    return ", ".join(parts) + f"; all aten ops (self) {ops * 1000:.0f} ms ({100 * ops / wall_s:.0f} % of wall)"


def profile_training(rows: int, warmup: int = 3) -> str:
    cfg = preset("cpu")
    trainer = Trainer(cfg, bench_train.synthetic_data(cfg))
    for _ in range(warmup):
        trainer.train_step(trainer.next_batch())
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        t0 = time.perf_counter()
        with record_function("batch building (next_batch)"):
            batch = trainer.next_batch()
        with record_function("train_step"):
            trainer.train_step(batch)
        wall = time.perf_counter() - t0
    return (f"### one `cpu`-preset training step (batch {cfg.train.batch_size}, window {cfg.model.window})\n\n"
            + _split(prof, wall, ("batch building (next_batch)", "train_step")) + "\n\n```\n" + _table(prof, rows)
            + "```\n")


def profile_synthesis(rows: int, samples: int = 50, frames: int = 128) -> str:
    import motionsynth

    synth = motionsynth.load("cmu")
    rng = np.random.default_rng(0)
    clip = synth.generate(frames=frames, seed=0)[0].positions + rng.normal(0, 1e-3, (frames, 1, 3)).astype(np.float32)
    run = lambda: synth.complete(clip, "predict:25", samples=samples, seed=0)
    run()
    rep = synth.representation
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        encode, decode = rep.encode, rep.decode
        try:  # label the representation's NumPy work in the table
            def rep_encode(*a, **k):
                with record_function("Representation.encode"):
                    return encode(*a, **k)

            def rep_decode(*a, **k):
                with record_function("Representation.decode"):
                    return decode(*a, **k)

            keep_bones = synth._keep_bones

            def bones(*a, **k):
                with record_function("bone lengths (keep_bones)"):
                    return keep_bones(*a, **k)

            rep.encode, rep.decode, synth._keep_bones = rep_encode, rep_decode, bones
            t0 = time.perf_counter()
            run()
            wall = time.perf_counter() - t0
        finally:
            del rep.encode, rep.decode, synth._keep_bones
    return (f"### one synthesis call: {samples} samples of a {frames}-frame `predict:25` request (shipped `cmu`)\n\n"
            + _split(prof, wall, ("Representation.encode", "Representation.decode", "bone lengths (keep_bones)"))
            + "\n\n```\n"
            + _table(prof, rows) + "```\n")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--rows", type=int, default=20)
    p.add_argument("--out", type=Path, default=None, help="also write the tables to this Markdown file")
    args = p.parse_args(argv)
    torch.set_num_threads(args.threads)
    text = (f"torch {torch.__version__}; {hardware.describe()}\n\n" + profile_training(args.rows) + "\n"
            + profile_synthesis(args.rows))
    print(text)
    if args.out:
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
