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


def test_a_chain_of_training_commands_splits_back_into_its_stages():
    stages = ["motionsynth train --steps 3000 --out RUN_DIR_3000",
              "motionsynth train --steps 4500 --init-from RUN_DIR_3000/step-0003000 --out RUN_DIR"]
    assert ckpt.training_stages(ckpt.CHAIN_SEPARATOR.join(stages)) == stages
    assert ckpt.training_stages(stages[0]) == stages[:1]
