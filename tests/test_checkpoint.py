"""checkpoint.save_checkpoint over an existing checkpoint."""

import stat

import torch

from motionsynth import checkpoint as ckpt


def test_rewriting_a_checkpoint_keeps_its_permissions_and_replaces_its_contents(tmp_path):
    folder = tmp_path / "ck"
    ckpt.save_checkpoint(folder, {"model.w": torch.zeros(2)}, {"step": 1})
    folder.chmod(0o755)
    for f in folder.iterdir():
        f.chmod(0o644)
    ckpt.save_checkpoint(folder, {"model.w": torch.ones(2)}, {"step": 2})
    assert stat.S_IMODE(folder.stat().st_mode) == 0o755
    assert {f.name: stat.S_IMODE(f.stat().st_mode) for f in folder.iterdir()} == {
        ckpt.MODEL_FILE: 0o644, ckpt.RECORD_FILE: 0o644}
    assert ckpt.load_record(folder)["step"] == 2 and torch.equal(ckpt.load_tensors(folder)["model.w"], torch.ones(2))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ck"]  # no temporary or old folder left behind
