#!/usr/bin/env python
"""Copy a training checkpoint into the package as a shipped model (``motionsynth.load("cmu")``).

    python scripts/ship_checkpoint.py /work/runs/cmu_cpu --name cmu
    python scripts/ship_checkpoint.py runs/bandai/step-0003000 --name bandai --command "motionsynth train ..."

What is shipped is what inference needs and nothing else: ``model.safetensors`` as written by training and a
``checkpoint.json`` with the record's config, skeleton, representation, labels, frame rate, window, step, code
revision, data and validation figures (the random-generator states, optimiser moments, discriminators and the
loss history stay behind). The record gains where the weights came from: the training command, the data set
and its licence (CMU-Mocap: free for all uses, with the acknowledgement CMU asks for; Bandai-Namco: CC BY-NC 4.0,
so the model is for non-commercial use only). The copy is written to a temporary folder and renamed into place,
and refused if it would make the package heavier than ``--max-mb`` (default 25 MB).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from motionsynth import checkpoint as ckpt  # noqa: E402
from motionsynth.config import DATA_FIELDS, Config, as_option, differences, preset  # noqa: E402

#: Record entries kept in a shipped checkpoint (everything else is training state).
KEEP = ("format", "version", "config", "skeleton", "representation", "labels", "fps", "window", "step",
        "code_revision", "data", "validation", "initialised_from", "latent_bank", "validation_code_revision")

#: What each shipped name is trained on, and the terms the weights inherit from it.
DATASETS = {
    "cmu": {
        "dataset": {
            "name": "CMU-Mocap",
            "description": "the CMU-Mocap motion-prediction benchmark set of Li et al. (CVPR 2018), train/ split "
                           "(8 actions + walking_extra, 38-joint skeleton), every 2nd frame of the ~120 Hz files "
                           "(60 fps)",
            "source": "mocap.cs.cmu.edu via github.com/chaneyddtt/Convolutional-Sequence-to-Sequence-Model-for-"
                      "Human-Dynamics (data/cmu_mocap/)",
            "split": "train",
        },
        "licence": {
            "name": "CMU Graphics Lab Motion Capture Database terms",
            "terms": "free for all uses, commercial included",
            "commercial_use": True,
            "acknowledgement": "The data used in this project was obtained from mocap.cs.cmu.edu. The database was "
                               "created with funding from NSF EIA-0196217.",
            "url": "http://mocap.cs.cmu.edu/",
        },
    },
    "bandai": {
        "dataset": {
            "name": "Bandai-Namco-Research-Motiondataset-2",
            "description": "clip ids 001-006 of each of the 70 (content, style) pairs (10 actions x 7 styles, "
                           "22-joint BVH, 30 fps); ids 007-008 are the test split",
            "source": "github.com/BandaiNamcoResearchInc/Bandai-Namco-Research-Motiondataset "
                      "(dataset/Bandai-Namco-Research-Motiondataset-2)",
            "split": "train",
        },
        "licence": {
            "name": "CC BY-NC 4.0",
            "terms": "attribution, non-commercial use only: the model is trained on this data and inherits the "
                     "non-commercial term",
            "commercial_use": False,
            "attribution": "Bandai-Namco-Research-Motiondataset-2 (c) 2022 Bandai Namco Research Inc., "
                           "CC BY-NC 4.0",
            "url": "https://creativecommons.org/licenses/by-nc/4.0/",
        },
    },
}


def newest_checkpoint(path: Path) -> Path:
    """The checkpoint folder to ship: ``path`` itself, the run's ``latest``, or its highest ``step-*``."""
    path = path.expanduser()
    if path.is_dir() and not (path / "latest").is_file() and not (path / ckpt.RECORD_FILE).is_file():
        steps = sorted(p for p in path.glob("step-*") if (p / ckpt.MODEL_FILE).is_file())
        if not steps:
            raise ckpt.CheckpointError(f"{path} holds no checkpoint (no latest file, no step-* folder)")
        return steps[-1]
    return ckpt.resolve(path)


def training_command(record: dict) -> str:
    """The ``motionsynth train`` command(s) that rebuild the record's configuration: data, preset and steps, the
    flags for fields that differ from the preset's defaults (``--set`` for those without a flag of their own),
    and, for a fine-tuned run, first the command of the run it was initialised from (``then`` between them)."""
    cfg = Config.from_dict(record["config"])
    base = preset(cfg.preset) if cfg.preset in ("cpu", "paper") else Config()
    args = ["motionsynth", "train", "--data", cfg.data, "--preset", cfg.preset, "--steps", str(cfg.train.steps)]
    flags = {"batch_size": "--batch-size", "lr": "--lr", "seed": "--seed"}
    switches = {("train", "two_branch"): (False, "--one-branch"), ("model", "use_aam"): (False, "--no-aam"),
                ("model", "use_attention"): (False, "--no-attention")}
    # Fields that follow from the data or only steer logging and checkpoints.
    ignored = DATA_FIELDS + ("steps", "log_every", "val_every", "checkpoint_every", "keep_checkpoints")
    for section, name, value in differences(cfg, base, ignore=ignored):
        if (section, name) in switches and value == switches[section, name][0]:
            args.append(switches[section, name][1])
        elif section == "train" and name == "w_adversarial" and value == 0:
            args.append("--no-adversarial")
        elif section == "train" and name in flags:
            args += [flags[name], str(value)]
        else:
            args += ["--set", f"{section}.{name}={as_option(value)}"]
    lineage = record.get("initialised_from")
    if not lineage:
        return " ".join(args + ["--out", "RUN_DIR"])
    earlier = training_command({"config": lineage["config"], "initialised_from": lineage.get("initialised_from")})
    earlier = re.sub(r"RUN_DIR\b", f"RUN_DIR_{lineage['step']}", earlier)  # only the last run's own folder
    stopped = lineage["config"]["train"]["steps"] != lineage["step"]
    source = Path(lineage["checkpoint"]).resolve()
    if lineage.get("weights_only") and REPO in source.parents:  # continued from what the repository shipped
        args += ["--init-from", f"{source.relative_to(REPO)} (the step-{lineage['step']} model as shipped)"]
    else:
        args += ["--init-from", f"RUN_DIR_{lineage['step']}/{source.name}"]
    return (earlier + (f" (stopped at step {lineage['step']})" if stopped else "") + ckpt.CHAIN_SEPARATOR
            + " ".join(args + ["--out", "RUN_DIR"]))


def shipped_record(record: dict, name: str, source: Path, command: str | None) -> dict:
    out = {k: record[k] for k in KEEP if k in record}
    missing = [k for k in ("config", "skeleton", "representation", "labels", "fps", "step") if k not in out]
    if missing:
        raise ckpt.CheckpointError(f"{source}: the record lacks {', '.join(missing)}")
    out["shipped_name"] = name
    out["source_checkpoint"] = f"{source.parent.name}/{source.name}"
    out["training_command"] = command or training_command(record)
    out.update(DATASETS[name])
    return out


def ship(source: Path, name: str, dest_root: Path, command: str | None = None, max_mb: float = 25.0,
         data_root: Path | None = None) -> Path:
    """Copy checkpoint ``source`` to ``dest_root/name`` (atomically); returns the new folder. With ``data_root``
    the record's validation is measured again with this code (as ``motionsynth validate`` does), rather than
    kept from the training run, whose code may have built the bases differently."""
    record = ckpt.load_record(source)
    if record.get("data") != name and not str(record.get("data", "")).startswith(name):
        raise ckpt.CheckpointError(f"{source} was trained on data {record.get('data')!r}, not {name!r}")
    new = shipped_record(record, name, source, command)
    if data_root is not None:
        from motionsynth.evaluation.validation import validate_checkpoint

        new["validation"] = validate_checkpoint(source, data_root)["tasks"]
        new["validation_code_revision"] = ckpt.code_revision()
    text = json.dumps(new, indent=1)
    size = (source / ckpt.MODEL_FILE).stat().st_size + len(text.encode())
    if size > max_mb * 1e6:
        raise SystemExit(f"{source}: {size / 1e6:.1f} MB is more than the {max_mb:g} MB a shipped model may take")
    dest = dest_root / name
    dest_root.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=dest_root))
    try:
        shutil.copyfile(source / ckpt.MODEL_FILE, tmp / ckpt.MODEL_FILE)
        (tmp / ckpt.RECORD_FILE).write_text(text + "\n")
        ckpt.load_tensors(tmp)  # the copy reads back
        tmp.chmod(0o755)  # mkdtemp makes it private; an installed package must be readable by everyone
        for f in tmp.iterdir():
            f.chmod(0o644)
        if dest.exists():
            shutil.rmtree(dest)
        tmp.rename(dest)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return dest


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("source", type=Path, metavar="RUN_OR_CKPT_DIR",
                   help="a run folder (its latest / newest step-* checkpoint) or one checkpoint folder")
    p.add_argument("--name", required=True, choices=sorted(DATASETS), help="shipped model name")
    p.add_argument("--command", default=None,
                   help="the training command to record (default: rebuilt from the checkpoint's config)")
    p.add_argument("--dest", type=Path, default=REPO / "src" / "motionsynth" / "checkpoints",
                   help="folder of shipped checkpoints")
    p.add_argument("--max-mb", type=float, default=25.0, help="refuse checkpoints larger than this")
    p.add_argument("--validate", type=Path, default=None, metavar="DATA_ROOT",
                   help="measure the record's validation again with this code on the data under DATA_ROOT")
    args = p.parse_args(argv)
    try:
        source = newest_checkpoint(args.source)
        dest = ship(source, args.name, args.dest, args.command, args.max_mb, args.validate)
    except ckpt.CheckpointError as e:
        print(f"ship_checkpoint: error: {e}", file=sys.stderr)
        return 2
    record = json.loads((dest / ckpt.RECORD_FILE).read_text())
    size = sum(f.stat().st_size for f in dest.iterdir()) / 1e6
    print(f"shipped {source} (step {record['step']}, code {record.get('code_revision')}) as {args.name!r}: "
          f"{dest} ({size:.1f} MB; licence {record['licence']['name']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
