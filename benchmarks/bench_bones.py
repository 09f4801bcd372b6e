"""What holding bone lengths (``Synthesizer.keep_bones``) does to the samples: error on the missing entries and the
largest bone-length change, with the projection and without, on two real test clips and five masks.

    .venv/bin/python benchmarks/bench_bones.py            # shipped cmu and bandai models, 5 samples, seed 0

Clips: the first 64 frames of CMU ``test/walking/walking_1`` (resampled to 60 fps) and of Bandai
``dataset-2_walk-turn-left_active_007`` (30 fps); MPJPE in mm over the missing entries of all samples.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from motionsynth import hardware
import motionsynth
from motionsynth import formats
from motionsynth.masks import parse_mask

CLIPS = {"cmu": "cmu_mocap/test/walking/walking_1.txt",
         "bandai": "bandai_namco_2/data/dataset-2_walk-turn-left_active_007.bvh"}
MASKS = ("random:0.5:seed=1", "joints:left_arm", "inbetween:10:30", "keyframes:8", "predict:10")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data-root", type=Path, default=Path(os.environ.get("MOTIONSYNTH_DATA", "../shared/data")))
    p.add_argument("--samples", type=int, default=5)
    args = p.parse_args(argv)
    print(hardware.describe(), flush=True)
    print("| model | mask | MPJPE raw / held (mm) | largest bone change raw / held (mm) | ms raw / held |")
    print("|---|---|---|---|---|")
    for name, path in CLIPS.items():
        synth = motionsynth.load(name)
        clip = formats.load(args.data_root / path)
        clip = clip.resample(synth.fps) if abs(clip.fps - synth.fps) > 1e-6 else clip
        x = clip.positions[:synth.window]
        real = synth.skeleton.bone_lengths(x)
        for spec in MASKS:
            mask = parse_mask(spec, len(x), synth.skeleton)
            cells = []
            for keep in (False, True):
                synth.keep_bones = keep
                t0 = time.perf_counter()
                out = np.stack([m.positions for m in synth.complete(x, mask, samples=args.samples, seed=0)])
                ms = 1000 * (time.perf_counter() - t0)
                err = 1000 * np.linalg.norm(out - x[None], axis=-1)[:, ~mask].mean()
                change = 1000 * np.abs(synth.skeleton.bone_lengths(out) - real)[..., 1:].max()
                cells.append((err, change, ms))
            (e0, c0, t0_), (e1, c1, t1) = cells
            print(f"| {name} | {spec} | {e0:.1f} / {e1:.1f} | {c0:.0f} / {c1:.1f} | {t0_:.0f} / {t1:.0f} |")
        synth.keep_bones = True
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
