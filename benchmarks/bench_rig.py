"""Completion through a joint map (`motionsynth.rig`, issue #15 item 5) on rigs made from real clips, against the
same completion on the model's own skeleton.

    MOTIONSYNTH_DATA=../shared/data .venv/bin/python benchmarks/bench_rig.py     # shipped bandai + cmu, seed 0

Rigs (tests/test_rig.py builds the same): Bandai ``dataset-2_walk_elderly_007`` (first 96 frames, 30 fps) as a
Mixamo-style BVH (``mixamorig:`` names, Chest as ``Spine1``, five End Sites turned into named joints), the same at
0.8x size, and CMU ``test/walking/walking_1`` (first 120 frames at 60 fps) with every joint renamed and a map file.
Figures: largest / mean distance (mm) between the rig's sample (mapped joints; the 0.8x one divided by 0.8) and
the sample on the original skeleton, 2 samples each; the BVH fit residual of the rig's samples written on the
rig's own layout; the carry alone (the real positions of mapped joints on frames 10-39, extra joints carried);
and Bandai test clips completed by the Bandai model directly and by the CMU model through the automatic map.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))

from motionsynth import hardware  # noqa: E402
import motionsynth  # noqa: E402
from motionsynth import formats  # noqa: E402
from motionsynth.formats.bvh import write_bvh_report  # noqa: E402
from motionsynth.masks import parse_mask  # noqa: E402
from motionsynth.motion import Motion  # noqa: E402
from motionsynth.rig import auto_joint_map  # noqa: E402
from motionsynth.skeleton import Skeleton  # noqa: E402
from test_rig import BANDAI_CLIP, CMU_CLIP, MIXAMO, mixamo_bvh  # noqa: E402

SPECS = ("inbetween:10:30", "joints:left_arm", "random:0.5", "predict:20", "keyframes:8")


def diff(a: list[Motion], b: list[Motion], cols, scale=1.0) -> tuple[float, float]:
    d = np.concatenate([np.linalg.norm(y.positions[:, cols] / scale - x.positions, axis=-1).ravel()
                        for x, y in zip(a, b)])
    return float(d.max() * 1e3), float(d.mean() * 1e3)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data-root", type=Path, default=Path(os.environ.get("MOTIONSYNTH_DATA", "../shared/data")))
    p.add_argument("--clips", type=int, default=12, help="Bandai test clips for the cross-model row")
    args = p.parse_args(argv)
    print(hardware.describe(), flush=True)
    root = args.data_root
    bandai, cmu = motionsynth.load("bandai"), motionsynth.load("cmu")
    tmp = Path(tempfile.mkdtemp())
    src = root / BANDAI_CLIP
    original = formats.load(src)[:96]
    rig = formats.load(mixamo_bvh(src, tmp / "mixamo.bvh"))[:96]
    small = formats.load(mixamo_bvh(src, tmp / "mixamo_08.bvh", scale=0.8))[:96]
    cols = [rig.skeleton.joint_names.index("mixamorig:" + MIXAMO[n]) for n in original.skeleton.joint_names]
    print("| rig | mask | max / mean distance to the original completion (mm) | BVH residual max / mean (mm) | "
          "ms direct / via map |")
    print("|---|---|---|---|---|")
    for name, motion, scale in (("Bandai as Mixamo (26 joints, 5 extra)", rig, 1.0),
                                ("the same at 0.8x", small, 0.8)):
        for spec in SPECS:
            t0 = time.perf_counter()
            want = bandai.complete(original, spec, samples=2, seed=0)
            t1 = time.perf_counter()
            got = bandai.complete(motion, spec, samples=2, seed=0, joint_map="auto")
            t2 = time.perf_counter()
            mx, mean = diff(want, got, cols, scale)
            res = [write_bvh_report(g, tmp / "s.bvh") for g in got]
            print(f"| {name} | `{spec}` | {mx:.4f} / {mean:.5f} | {max(r.residual_max for r in res) * 1e3:.5f} / "
                  f"{max(r.residual_mean for r in res) * 1e3:.5f} | {(t1 - t0) * 1e3:.0f} / {(t2 - t1) * 1e3:.0f} |")
    clip = formats.load(root / CMU_CLIP).resample(60.0)[:120]
    renamed = {n: f"Bone_{i:02d}_{n.upper()}" for i, n in enumerate(clip.skeleton.joint_names)}
    sk = Skeleton("custom", [renamed[n] for n in clip.skeleton.joint_names], clip.skeleton.parents,
                  clip.skeleton.offsets)
    crig = Motion(clip.positions, sk, clip.fps, labels=dict(clip.labels))
    (tmp / "map.json").write_text(json.dumps({v: k for k, v in renamed.items()}))
    for spec in SPECS:
        want = cmu.complete(clip, spec, samples=2, seed=0)
        got = cmu.complete(crig, spec, samples=2, seed=0, joint_map=tmp / "map.json")
        mx, mean = diff(want, got, list(range(38)))
        print(f"| CMU renamed, map file | `{spec}` | {mx:.4f} / {mean:.5f} | (no BVH layout) | |")

    # the carry alone
    jm = auto_joint_map(rig.skeleton, bandai.skeleton)
    mask = np.ones(rig.positions.shape[:2], bool)
    mask[10:40] = False
    fit = jm.fit(rig.positions, mask)
    back = fit.to_user(fit.to_model(rig.positions, np.ones_like(mask))[0][None], rig.positions, mask)[0]
    print("\ncarry alone (real mapped joints on frames 10-39; error of the carried extra joints, mm):")
    for e in np.flatnonzero(jm.model_of_user < 0):
        err = np.linalg.norm(back[10:40, e] - rig.positions[10:40, e], axis=-1) * 1e3
        anchor = rig.skeleton.joint_names[jm.anchor[e]]
        print(f"  {rig.skeleton.joint_names[e]} (carried by {anchor}): max {err.max():.2f}, mean {err.mean():.2f}")

    # cross-model: Bandai test clips, in-betweening, Bandai model vs the CMU model through the automatic map
    clips = [c for c in sorted((root / "bandai_namco_2" / "data").glob("*_00[78].bvh"))
             if formats.load(c).num_frames >= 96]
    step = max(1, len(clips) // args.clips)
    rows = {"bandai (own skeleton)": [], "cmu via joint_map='auto'": [], "interpolation": []}
    for path in clips[::step][: args.clips]:
        m = formats.load(mixamo_bvh(path, tmp / "c.bvh"))[:96]
        orig = formats.load(path)[:96]
        c = [m.skeleton.joint_names.index("mixamorig:" + MIXAMO[n]) for n in orig.skeleton.joint_names]
        mk = parse_mask("inbetween:10:30", 96, orig.skeleton)
        gap = ~mk
        for key, out in (("bandai (own skeleton)", bandai.complete(orig, mk, samples=1, seed=0)[0].positions),
                         ("cmu via joint_map='auto'",
                          cmu.complete(m, "inbetween:10:30", samples=1, seed=0, joint_map="auto")[0].positions[:, c])):
            rows[key].append(np.linalg.norm(out - orig.positions, axis=-1)[gap].mean() * 1e3)
        w = (np.arange(10, 40) - 9) / 31.0
        lin = orig.positions.copy()
        lin[10:40] = (1 - w)[:, None, None] * orig.positions[9] + w[:, None, None] * orig.positions[40]
        rows["interpolation"].append(np.linalg.norm(lin - orig.positions, axis=-1)[gap].mean() * 1e3)
    print(f"\nBandai test clips ({len(rows['interpolation'])}, first 96 frames, inbetween:10:30, seed 0): MPJPE over "
          "the gap, the 21 Bandai joints (mm)")
    for key, v in rows.items():
        print(f"  {key}: {np.mean(v):.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
