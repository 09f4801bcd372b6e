"""How far the BVH files of shipped-model samples land from the samples' positions (issue #15: "BVH and npz of
every sample agree to 1 mm"): `formats.bvh.write_bvh_report`'s fit residual (largest and mean distance over every
frame and joint between the file's forward kinematics and the positions), and the completions' MPJPE.

    .venv/bin/python benchmarks/bench_bvh_residual.py        # shipped cmu and bandai models, 2 samples, seed 0

Rows (the table in docs/api.md, "BVH comes out on the skeleton that went in"): Bandai ``walk_elderly_007`` (96 frames)
completed by ``bandai`` on the input's layout (and with ``rigid=True``, and on the model's own layout, rotations
only below the root); 5 s of generated walking by each model (the model's layout); CMU ``walking_1`` at 60 fps
(160 frames) and at its own 120 Hz completed by ``cmu``.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

from motionsynth import hardware
import motionsynth
from motionsynth.formats import read_cmu_expmap
from motionsynth.formats.bvh import BVHFitWarning, read_bvh, write_bvh_report

BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_elderly_007.bvh"
CMU_WALK = "cmu_mocap/test/walking/walking_1.txt"
MASKS = ("inbetween:10:30", "joints:left_arm", "random:0.5:seed=1", "predict:24", "keyframes:8")


def residuals(samples, folder: Path, **kw) -> tuple[float, float]:
    """(largest max, largest mean) residual in mm over the samples' BVH files."""
    worst, mean = 0.0, 0.0
    for k, s in enumerate(samples):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", BVHFitWarning)
            r = write_bvh_report(s, folder / f"s{k}.bvh", labels_file=False, **kw)
        worst, mean = max(worst, r.residual_max * 1e3), max(mean, r.residual_mean * 1e3)
    return worst, mean


def model_layout(samples):
    """The samples without the input's BVH hierarchy: written on the model's skeleton (rotations only below the
    root)."""
    out = []
    for s in samples:
        s = s.copy() if hasattr(s, "copy") else s
        s.extras = {k: v for k, v in s.extras.items() if k != "bvh_hierarchy"}
        out.append(s)
    return out


def mpjpe(samples, clip_positions: np.ndarray) -> float:
    errs = [np.linalg.norm(s.positions - clip_positions, axis=-1)[~s.extras["mask"]] for s in samples]
    errs = np.concatenate(errs)
    return float(errs.mean() * 1e3) if errs.size else 0.0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data-root", type=Path, default=Path(os.environ.get("MOTIONSYNTH_DATA", "../shared/data")))
    p.add_argument("--samples", type=int, default=2)
    args = p.parse_args(argv)
    print(hardware.describe(), flush=True)
    K = args.samples
    tmp = Path(tempfile.mkdtemp(prefix="bench_bvh_"))
    print("| model | request | layout | residual max / mean (mm) | MPJPE (mm) | ms |")
    print("|---|---|---|---|---|---|")

    def row(model, request, layout, res, err=None, ms=None):
        e = "" if err is None else f"{err:.1f}"
        t = "" if ms is None else f"{ms:.0f}"
        print(f"| {model} | {request} | {layout} | {res[0]:.4f} / {res[1]:.4f} | {e} | {t} |", flush=True)

    bandai = motionsynth.load("bandai")
    clip = read_bvh(args.data_root / BANDAI_CLIP)[:96]
    for spec in MASKS:
        t0 = time.perf_counter()
        samples = bandai.complete(clip, spec, action="walk", style="elderly", samples=K, seed=0)
        ms = 1000 * (time.perf_counter() - t0)
        err = mpjpe(samples, clip.positions)
        row("bandai", f"walk_elderly_007 {spec}", "the input's", residuals(samples, tmp), err, ms)
        row("bandai", f"walk_elderly_007 {spec}", "the input's, rigid", residuals(samples, tmp, rigid=True))
        row("bandai", f"walk_elderly_007 {spec}", "bandai21", residuals(model_layout(samples), tmp))
    t0 = time.perf_counter()
    gen = bandai.generate(action="walk", seconds=5.0, samples=K, seed=0)
    row("bandai", "5 s generated walk", "bandai21", residuals(gen, tmp), None, 1000 * (time.perf_counter() - t0))

    cmu = motionsynth.load("cmu")
    raw = read_cmu_expmap(args.data_root / CMU_WALK)[1:161]
    clip60 = raw.resample(cmu.fps)
    for spec in MASKS:
        t0 = time.perf_counter()
        samples = cmu.complete(clip60, spec, action="walking", samples=K, seed=0)
        ms = 1000 * (time.perf_counter() - t0)
        row("cmu", f"walking_1 60 fps {spec}", "cmu38", residuals(samples, tmp), mpjpe(samples, clip60.positions), ms)
    for spec in ("random:0.5:seed=1", "inbetween:20:60"):
        samples = cmu.complete(raw, spec, action="walking", samples=K, seed=0)
        row("cmu", f"walking_1 120 Hz {spec}", "cmu38", residuals(samples, tmp), mpjpe(samples, raw.positions))
    t0 = time.perf_counter()
    gen = cmu.generate(action="walking", seconds=5.0, samples=K, seed=0)
    row("cmu", "5 s generated walking", "cmu38", residuals(gen, tmp), None, 1000 * (time.perf_counter() - t0))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
