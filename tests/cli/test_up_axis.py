"""``motionsynth complete --up z``: a Z-up BVH file (Blender's own axes, what its exporter writes; the Blender
add-on sends such files) is read upright, and the BVH samples come back in the file's Z-up axes."""

import numpy as np
import pytest

from motionsynth.cli import main
from motionsynth.formats import load, read_cmu_expmap
from motionsynth.formats.bvh import read_bvh, write_bvh
from motionsynth.synthesize import SHIPPED

pytestmark = pytest.mark.skipif(not (SHIPPED["cmu"] / "model.safetensors").is_file(),
                                reason=f"the shipped CMU checkpoint is missing from {SHIPPED['cmu']}")

CMU_WALK = "cmu_mocap/test/walking/walking_1.txt"
# Y-up (x, y, z) -> the Z-up file's (x, -z, y): the inverse of the reader's (x, y, z) -> (x, z, -y).
Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def test_complete_reads_and_writes_a_z_up_bvh(capsys, tmp_path, data_root):
    upright = read_cmu_expmap(data_root / CMU_WALK)[1:121:2]  # 60 frames at 60 fps, the model's rate
    lying = upright.with_positions(upright.positions @ Y_UP_TO_Z_UP.T)
    write_bvh(lying, tmp_path / "z_up.bvh")
    given = read_bvh(tmp_path / "z_up.bvh", up="z")  # the file as a Z-up reader sees it: upright again
    assert np.abs(given.positions - upright.positions).max() < 1e-3
    code = main(["complete", str(tmp_path / "z_up.bvh"), "--up", "z", "--mask", "predict:20", "--samples", "1",
                 "--render", "none", "--bvh", "--quiet", "--out", str(tmp_path / "out")])
    assert code == 0, capsys.readouterr().err
    sample = load(tmp_path / "out" / "sample_1.npz")  # canonical Y-up positions
    assert np.abs(sample.positions[:20] - given.positions[:20]).max() == 0.0
    assert sample.positions[20:, :, 1].min() > -0.1  # upright: the feet stay near the floor, not 1 m below it
    written = read_bvh(tmp_path / "out" / "sample_1.bvh", up="z")  # the sample's BVH keeps the Z-up axes
    assert np.linalg.norm(written.positions - sample.positions, axis=-1).max() < 1e-3


def test_up_refuses_a_file_that_is_not_bvh(capsys, tmp_path, data_root):
    code = main(["complete", str(data_root / CMU_WALK), "--up", "z", "--mask", "predict:20", "--out",
                 str(tmp_path)])
    assert code == 2
    assert "--up z: applies to BVH input" in capsys.readouterr().err
