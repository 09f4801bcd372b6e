"""Long motions: does generated or continued motion keep moving, and are the window hand-overs seamless?

    .venv/bin/python benchmarks/bench_long_motion.py                                   # the shipped CMU model
    .venv/bin/python benchmarks/bench_long_motion.py --checkpoint cmu --checkpoint runs/old/step-0005000

Protocol (fixed, so numbers from different checkpoints compare):

- generation: ``generate(action, seconds=60, samples=1, seed=0)`` for walking, running and jumping;
- continuation: the first window (64 frames at 60 fps for the CPU preset) of the CMU test clip
  ``test/<action>/<action>_1.txt`` of basketball, jumping, running, soccer and walking (frame 0 dropped, every
  2nd frame), continued to 20 s with ``complete(..., action=<action>, seed=0)``; the real clip's own speed over
  its first 10 s (or its length) is the reference;
- speed: mean joint speed, mm per frame, over consecutive 10 s stretches (generation) or 5 s (continuation);
  travel: the root's horizontal path length, metres;
- seams: the velocity jump ``|(p[t] - p[t-1]) - (p[t-1] - p[t-2])|`` (mean over joints, mm/frame) at each window
  hand-over (the largest over the hand-over's frames, as in tests/test_synthesize.py), against the jumps at the
  clip's other frames (median and 95th percentile).

Writes ``benchmarks/results/long_motion.json`` and prints a table.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from motionsynth import hardware  # noqa: E402
from motionsynth.formats.expmap import read_cmu_expmap  # noqa: E402
from motionsynth.paths import dataset_dir  # noqa: E402
from motionsynth.synthesize import load  # noqa: E402

GENERATE = ("walking", "running", "jumping")
CONTINUE = ("basketball", "jumping", "running", "soccer", "walking")


def speeds(positions: np.ndarray, fps: float, every_s: float) -> list[float]:
    """Mean joint speed (mm/frame) over consecutive stretches of ``every_s`` seconds of a (T, J, 3) motion."""
    sp = np.linalg.norm(np.diff(positions, axis=0), axis=-1).mean(axis=1) * 1000
    step = int(round(every_s * fps))
    return [round(float(sp[i:i + step].mean()), 2) for i in range(0, len(sp), step)]


def travel(positions: np.ndarray, root: int) -> float:
    return float(np.linalg.norm(np.diff(positions[:, root, [0, 2]], axis=0), axis=-1).sum())


def seam_jumps(synth, positions: np.ndarray) -> dict[str, float]:
    p = positions.astype(np.float64)
    v = np.diff(p, axis=0)
    accel = np.linalg.norm(v[1:] - v[:-1], axis=-1).mean(axis=1) * 1000  # accel[t - 2]: the jump at frame t
    seams = synth.seams(len(p))
    frames = np.clip(seams[:, None] + np.arange(synth.margin_frames + 1)[None], 2, len(p) - 1)
    inside = np.zeros(len(accel), bool)
    inside[frames.ravel() - 2] = True
    jump, elsewhere = accel[frames - 2].max(axis=1), accel[~inside]
    return {"seams": int(len(seams)), "seam_median": float(np.median(jump)), "seam_p90": float(np.percentile(jump, 90)),
            "elsewhere_median": float(np.median(elsewhere)), "elsewhere_p95": float(np.percentile(elsewhere, 95))}


def measure(checkpoint: str | None, data_root: str | None) -> dict:
    synth = load(checkpoint)
    root = synth.skeleton.root
    t0 = time.perf_counter()
    generated = {}
    for action in GENERATE:
        if action not in synth.actions:
            continue
        m = synth.generate(action, seconds=60, samples=1, seed=0)[0]
        generated[action] = {"speed_per_10s": speeds(m.positions, synth.fps, 10), "travel_m": travel(m.positions, root),
                             **seam_jumps(synth, m.positions)}
    continued = {}
    W, T = synth.window, int(20 * synth.fps)
    for action in CONTINUE:
        path = dataset_dir("cmu_mocap", data_root) / "test" / action / f"{action}_1.txt"
        clip = read_cmu_expmap(path)[1:].resample(synth.fps)
        full = np.zeros((T, synth.skeleton.num_joints, 3), np.float32)
        full[:W] = clip.positions[:W]
        mask = np.zeros(full.shape[:2], bool)
        mask[:W] = True
        m = synth.complete(full, mask, action=action if action in synth.actions else None, samples=1, seed=0)[0]
        continued[action] = {
            "speed_per_5s": speeds(m.positions, synth.fps, 5), "travel_m": travel(m.positions, root),
            "real_speed_first_10s": speeds(clip.positions[:int(10 * synth.fps)], synth.fps, 10)[0],
            "real_seconds": round(clip.num_frames / synth.fps, 1)}
    rec = synth.record
    return {"checkpoint": str(checkpoint or "cmu"), "step": rec.get("step"), "code_revision": rec.get("code_revision"),
            "latent_bank": synth.latents is not None, "margin": synth.margin_frames, "context": synth.context,
            "generated": generated, "continued": continued, "seconds": round(time.perf_counter() - t0, 1)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", action="append", default=None, metavar="C",
                    help="a shipped name (cmu) or a checkpoint/run folder; repeat to compare (default: cmu)")
    ap.add_argument("--data-root", default=None, metavar="DIR")
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "results" / "long_motion.json")
    args = ap.parse_args(argv)
    print(hardware.describe(), flush=True)
    results = [measure(c, args.data_root) for c in (args.checkpoint or [None])]
    report = {"benchmark": "long motions: speed over time and window hand-overs", "protocol": __doc__, "cpu": hardware.facts(),
              "machine": f"{platform.machine()}, {__import__('os').cpu_count()} cores, Python "
                         f"{platform.python_version()}", "results": results}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=1))
    for r in results:
        print(f"## {r['checkpoint']} (step {r['step']}, latent bank {r['latent_bank']}, margin {r['margin']})")
        print("| generated 60 s | speed mm/frame per 10 s | root path m | seam jump median / p90 | elsewhere median / p95 |")
        print("|---|---|---|---|---|")
        for a, g in r["generated"].items():
            print(f"| {a} | {' '.join(f'{v:.1f}' for v in g['speed_per_10s'])} | {g['travel_m']:.1f} | "
                  f"{g['seam_median']:.2f} / {g['seam_p90']:.2f} | {g['elsewhere_median']:.2f} / {g['elsewhere_p95']:.2f} |")
        print("| continued to 20 s | speed mm/frame per 5 s | root path m | real clip: speed, length | |")
        for c, g in r["continued"].items():
            print(f"| {c} | {' '.join(f'{v:.1f}' for v in g['speed_per_5s'])} | {g['travel_m']:.1f} | "
                  f"{g['real_speed_first_10s']:.1f}, {g['real_seconds']} s | |")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
