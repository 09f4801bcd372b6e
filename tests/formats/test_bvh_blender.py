"""Blender's own BVH importer reads what motionsynth writes (issue #15 item 6).

BVH files written by `write_bvh` (a Bandai-Namco completion on the input's hierarchy, a Bandai-model generation on
the model's skeleton ``bandai21``, a CMU clip and two CMU-model samples, one of a random 50 % mask, on ``cmu38``)
are imported by ``bpy.ops.import_anim.bvh`` in a background Blender (tests/formats/blender_bvh_heads.py); every
joint's world head position at every frame is compared with motionsynth's reader and with the positions the file
was written from: within 1 mm. `.ci/run` installs Debian's
``blender``; without it the test is skipped, saying so.
"""

from __future__ import annotations

import json
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest
from helpers import blender_or_skip

from motionsynth.formats import read_cmu_expmap
from motionsynth.formats.bvh import BVHFitWarning, read_bvh, write_bvh_report
from motionsynth.synthesize import SHIPPED, load

SCRIPT = Path(__file__).with_name("blender_bvh_heads.py")
BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_elderly_007.bvh"
CMU_WALK = "cmu_mocap/test/walking/walking_1.txt"
MM = 1e-3

pytestmark = pytest.mark.slow


def blender() -> str:
    return blender_or_skip("the test that imports motionsynth's BVH files with Blender's own importer")


def blender_heads(files: list[Path], out: Path) -> dict:
    cmd = [blender(), "--background", "--factory-startup", "--python-exit-code", "1", "--python", str(SCRIPT),
           "--", str(out)] + [str(f) for f in files]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and out.is_file(), f"blender failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return json.loads(out.read_text())


def test_blender_imports_our_bvh_files_where_we_put_them(tmp_path, data_root):
    written = []  # (path, the positions it was written from, scale of the file)
    cmu = read_cmu_expmap(data_root / CMU_WALK)[1:121]
    written.append((write_bvh_report(cmu, tmp_path / "cmu_clip.bvh"), cmu))
    if (SHIPPED["bandai"] / "model.safetensors").is_file():
        bandai = load("bandai")
        clip = read_bvh(data_root / BANDAI_CLIP)[:64]
        sample = bandai.complete(clip, "inbetween:10:30", action="walk", style="elderly", seed=0)[0]
        written.append((write_bvh_report(sample, tmp_path / "bandai_sample.bvh"), sample))
        # generated: the model's own layout, rotations only below the root (issue #15: 74-103 mm before)
        generated = bandai.generate(action="walk", seconds=5.0, seed=0)[0]
        written.append((write_bvh_report(generated, tmp_path / "bandai_generated.bvh"), generated))
    if (SHIPPED["cmu"] / "model.safetensors").is_file():
        synth = load("cmu")
        for spec in ("inbetween:10:30", "random:0.5:seed=1"):  # random 50 %: 3.6 mm before
            sample = synth.complete(cmu.resample(synth.fps), spec, action="walking", seed=0)[0]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", BVHFitWarning)  # its residual is checked below, whatever it is
                written.append((write_bvh_report(sample, tmp_path / f"cmu_sample_{spec.split(':')[0]}.bvh"),
                                sample))

    record = blender_heads([r.path for r, _ in written], tmp_path / "heads.json")
    print(f"Blender {record['blender']} (Python {record['python']}); its importer's 'rU' patched: "
          f"{record['patched_rU']}")
    for report, source in written:
        mine = read_bvh(report.path, keep_static_root=True)  # every JOINT is a Blender bone, joint_Root too
        theirs = record["files"][str(report.path)]
        assert theirs["first_frame"] == 1
        heads = np.array(theirs["heads"]) * mine.extras["bvh_hierarchy"].scale  # (T, bones, 3), metres
        assert heads.shape[0] == mine.num_frames
        idx = [theirs["names"].index(n) for n in mine.skeleton.joint_names]
        reader = np.linalg.norm(heads[:, idx] - mine.positions, axis=-1)
        cols = [mine.skeleton.index(n) for n in source.skeleton.joint_names]
        written_from = np.linalg.norm(heads[:, idx][:, cols] - source.positions, axis=-1)
        print(f"{report.path.name}: Blender vs motionsynth's reader max {reader.max() / MM:.4f} mm; vs the "
              f"positions written max {written_from.max() / MM:.4f} mm, mean {written_from.mean() / MM:.4f} mm; "
              f"{report.summary()}")
        assert reader.max() <= 0.01 * MM  # two readers of one file
        assert written_from.max() == pytest.approx(report.residual_max, abs=0.01 * MM)
        assert written_from.max() <= 1 * MM  # every sample: the BVH and the positions agree to 1 mm
