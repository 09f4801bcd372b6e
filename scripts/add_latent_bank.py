"""Add (or refresh) the latent bank of a checkpoint written before banks existed: the posterior codes of its
training windows with nothing given (see `motionsynth.model.LatentBank`), stored in its model.safetensors.

    python scripts/add_latent_bank.py CHECKPOINT [--data-root ../shared/data]

Training writes the bank into every checkpoint itself; this is for older ones (the shipped models were given
theirs this way). It reads the checkpoint's own training data, so the same command gives the same bank.
"""

from __future__ import annotations

import argparse
import sys

from motionsynth import checkpoint as ckpt
from motionsynth.config import Config
from motionsynth.representation import Representation
from motionsynth.model import CVAE
from motionsynth.train import bank_windows, latent_bank, latent_bank_record, prepare_data


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkpoint")
    p.add_argument("--data-root", default=None, help="folder holding the training data (default: MOTIONSYNTH_DATA)")
    args = p.parse_args(argv)
    folder = ckpt.resolve(args.checkpoint)
    record = ckpt.load_record(folder)
    cfg = Config.from_dict(record["config"])
    data = prepare_data(cfg, args.data_root, verbose=False)
    if data.representation.to_dict() != Representation.from_dict(record["representation"]).to_dict():
        sys.exit(f"{folder}: the normalisation fitted on this data differs from the checkpoint's; is it the data "
                 "the checkpoint was trained on?")
    model = CVAE(cfg.model)
    tensors = ckpt.load_tensors(folder)
    ckpt.load_state(model, tensors, "model", str(folder))
    bank = latent_bank(model, data.representation, bank_windows(data.train, cfg.train.rotate))
    tensors = {k: v for k, v in tensors.items() if not k.startswith("latents.")}
    tensors.update(bank.to_tensors())
    record["latent_bank"] = {**latent_bank_record(bank), "added_by": "scripts/add_latent_bank.py",
                             "code_revision": ckpt.code_revision()}
    training_state = ckpt.load_tensors(folder, ckpt.TRAIN_FILE) if (folder / ckpt.TRAIN_FILE).is_file() else None
    ckpt.save_checkpoint(folder, tensors, record, training_state)  # weights and record replaced together
    print(f"{folder}: latent bank of {len(bank)} codes written to {ckpt.MODEL_FILE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
