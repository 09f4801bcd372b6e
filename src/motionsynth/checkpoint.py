"""Checkpoints: weights in safetensors plus a JSON record, written atomically.

A checkpoint is a folder::

    model.safetensors     the synthesis network (encoder + decoder), all that inference needs
    checkpoint.json       config, skeleton, normalisation, label names, frame rate, step, code revision, figures
    train.safetensors     (training runs only) discriminators, classifier, optimiser moments, random states

It is written into a temporary sibling folder and renamed into place, so a crash while saving leaves the previous
checkpoint intact and never a half-written one; a run folder's ``latest`` file names the newest checkpoint.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file

from motionsynth.errors import CheckpointError  # defined there so that the CLI's error list needs no torch

FORMAT = "motionsynth-checkpoint"
VERSION = 1
MODEL_FILE, RECORD_FILE, TRAIN_FILE = "model.safetensors", "checkpoint.json", "train.safetensors"


def code_revision() -> str:
    """The git commit of the code (with ``+dirty`` for uncommitted changes), or ``unknown``."""
    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=here, capture_output=True, text=True,
                             timeout=5).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=5).stdout.strip()
        return (rev + ("+dirty" if dirty else "")) if rev else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def save_checkpoint(folder: str | Path, model_tensors: dict[str, torch.Tensor], record: dict[str, Any],
                    train_tensors: dict[str, torch.Tensor] | None = None) -> Path:
    """Write a checkpoint folder atomically (temporary folder + rename). Returns the folder."""
    folder = Path(folder)
    folder.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}.", dir=folder.parent))
    try:
        save_file({k: v.detach().cpu().contiguous() for k, v in model_tensors.items()}, tmp / MODEL_FILE)
        if train_tensors is not None:
            save_file({k: v.detach().cpu().contiguous() for k, v in train_tensors.items()}, tmp / TRAIN_FILE)
        full = {"format": FORMAT, "version": VERSION, **record}
        (tmp / RECORD_FILE).write_text(json.dumps(full, indent=1))
        for f in tmp.iterdir():  # make the data durable before the rename publishes it
            with open(f, "rb") as fh:
                os.fsync(fh.fileno())
        if folder.exists():
            # A rewritten checkpoint keeps its permissions (mkdtemp makes 0700, safetensors files are 0600).
            tmp.chmod(folder.stat().st_mode & 0o7777)
            for f in tmp.iterdir():
                if (folder / f.name).is_file():
                    f.chmod((folder / f.name).stat().st_mode & 0o7777)
            old = folder.with_name(f".{folder.name}.old")
            shutil.rmtree(old, ignore_errors=True)
            folder.rename(old)
            tmp.rename(folder)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(folder)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return folder


def write_latest(run_dir: str | Path, name: str) -> None:
    """Atomically point ``run_dir/latest`` at checkpoint folder ``name``."""
    run_dir = Path(run_dir)
    tmp = run_dir / ".latest.tmp"
    tmp.write_text(name + "\n")
    os.replace(tmp, run_dir / "latest")


def resolve(path: str | Path) -> Path:
    """A checkpoint folder from a checkpoint folder, its model file, or a run folder (via ``latest``)."""
    path = Path(path).expanduser()
    if path.is_file() and path.name in (MODEL_FILE, RECORD_FILE):
        path = path.parent
    if (path / "latest").is_file():
        path = path / (path / "latest").read_text().strip()
    if not path.is_dir():
        raise CheckpointError(f"checkpoint {path} does not exist")
    if not (path / RECORD_FILE).is_file() or not (path / MODEL_FILE).is_file():
        raise CheckpointError(f"{path} is not a motionsynth checkpoint: it needs {MODEL_FILE} and {RECORD_FILE}")
    return path


def load_record(folder: str | Path) -> dict[str, Any]:
    folder = resolve(folder)
    try:
        record = json.loads((folder / RECORD_FILE).read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise CheckpointError(f"{folder / RECORD_FILE} is corrupt or truncated ({e})") from None
    if record.get("format") != FORMAT:
        raise CheckpointError(f"{folder / RECORD_FILE} is not a {FORMAT} record")
    if record.get("version") != VERSION:
        raise CheckpointError(f"{folder}: checkpoint version {record.get('version')!r} is unknown to this "
                              f"motionsynth (it reads version {VERSION}); upgrade motionsynth or retrain")
    return record


def load_tensors(folder: str | Path, which: str = MODEL_FILE) -> dict[str, torch.Tensor]:
    path = resolve(folder) / which
    if not path.is_file():
        raise CheckpointError(f"{path} is missing (a training checkpoint has it; shipped models do not)")
    try:
        return load_file(path)
    except (SafetensorError, OSError, ValueError, RuntimeError) as e:
        raise CheckpointError(f"{path} is corrupt or truncated ({e}); use an earlier checkpoint") from None


def load_state(module: torch.nn.Module, tensors: dict[str, torch.Tensor], prefix: str, where: str) -> None:
    """Load ``prefix.*`` tensors into a module, naming the checkpoint when shapes do not fit."""
    state = {k[len(prefix) + 1:]: v for k, v in tensors.items() if k.startswith(prefix + ".")}
    try:
        module.load_state_dict(state)
    except RuntimeError as e:
        first = str(e).splitlines()[0]
        raise CheckpointError(f"{where}: weights of {prefix!r} do not fit the network built from its record "
                              f"({first})") from None


def prune(run_dir: str | Path, keep: int) -> None:
    """Delete all but the newest ``keep`` step checkpoints of a run."""
    ckpts = sorted(Path(run_dir).glob("step-*"))
    for old in ckpts[:-keep]:
        shutil.rmtree(old, ignore_errors=True)
