"""``motionsynth train``: train the CVAE on a dataset (one process, or many under torchrun)."""

from __future__ import annotations

import argparse

from motionsynth.cli import CLIError, add_data_root


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train", help="train the CVAE (checkpoints resume exactly; torchrun for several processes)",
                       description="Train the unified CVAE. Under `torchrun --nproc-per-node N -m motionsynth train "
                                   "...` it trains with DistributedDataParallel, rank 0 writing checkpoints.")
    p.add_argument("--data", default=None,
                   help="cmu | bandai | h36m | h36m-mao | h36m-dlow | amass[:DIR] | bvh:DIR | npz:DIR (default: cmu, "
                        "or with --init-from the checkpoint's)")
    add_data_root(p)
    p.add_argument("--body-model", default=None, metavar="PATH",
                   help="--data amass: your SMPL-H (or SMPL-X) model.npz, or the folder of male/, female/, "
                        "neutral/model.npz; recorded with the run")
    p.add_argument("--preset", default=None, choices=["cpu", "paper"],
                   help="model and optimiser sizes (default: cpu, or with --init-from the checkpoint's settings)")
    p.add_argument("--steps", type=int, default=None, help="total training steps (default: the preset's)")
    p.add_argument("--batch-size", type=int, default=None)
    p.add_argument("--lr", type=float, default=None)
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--val-every", type=int, default=None)
    p.add_argument("--checkpoint-every", type=int, default=None)
    p.add_argument("--keep-checkpoints", type=int, default=None, help="step checkpoints to keep (default 2)")
    p.add_argument("--one-branch", action="store_true", help="ablation: one-branch CVAE")
    p.add_argument("--no-aam", action="store_true", help="ablation: plain instance norm instead of AAM")
    p.add_argument("--no-attention", action="store_true", help="ablation: no self-/cross-attention")
    p.add_argument("--no-adversarial", action="store_true", help="train without discriminators and classifier")
    p.add_argument("--set", action="append", default=[], metavar="SECTION.FIELD=VALUE",
                   help="override any field of the preset's config (repeatable), e.g. --set train.w_velocity=20 "
                        "--set model.use_attention=false; see motionsynth/config.py for the fields")
    p.add_argument("--minutes", type=float, default=None,
                   help="time budget: stop (with a validated checkpoint) after this many minutes of training")
    p.add_argument("--bf16", action="store_true", default=None,
                   help="bf16 mixed precision even where the hardware emulates it (the cpu preset's default, "
                        "auto, uses it where the GPU or CPU multiplies bf16 natively and float32 elsewhere)")
    p.add_argument("--device", default=None, help="cpu, cuda, cuda:1 (default: cuda when available)")
    p.add_argument("--out", required=True, metavar="RUN_DIR", help="run folder: checkpoints, logs, TensorBoard")
    p.add_argument("--resume", action="store_true", help="continue the run in RUN_DIR from its latest checkpoint")
    p.add_argument("--init-from", default=None, metavar="CHECKPOINT",
                   help="fine-tune: start a new run in RUN_DIR from this training checkpoint's networks, optimiser "
                        "and step, under its own settings (data, preset, every --set of its chain) with this "
                        "command's options on top (--steps counts from step 0 of the first run)")
    p.set_defaults(handler=run)

    v = sub.add_parser("validate", help="the training validation (missing-entry MPJPE vs baselines) of a checkpoint")
    v.add_argument("checkpoint", nargs="?", default="cmu", help="checkpoint folder, run folder or shipped name")
    add_data_root(v)
    v.add_argument("--max-windows", type=int, default=None)
    v.add_argument("--json", action="store_true")
    v.set_defaults(handler=run_validate)


def run(args: argparse.Namespace) -> int:
    from motionsynth.config import with_overrides
    from motionsynth.train import train

    cfg = _base_config(args)
    cfg = with_overrides(cfg, steps=args.steps, batch_size=args.batch_size, lr=args.lr, seed=args.seed,
                         val_every=args.val_every, checkpoint_every=args.checkpoint_every,
                         keep_checkpoints=args.keep_checkpoints)
    if args.one_branch:
        cfg.train.two_branch = False
    if args.no_adversarial:
        cfg.train.w_adversarial = 0.0
    if args.no_aam:
        cfg.model.use_aam = False
    if args.no_attention:
        cfg.model.use_attention = False
    if args.bf16:
        cfg.train.bf16 = True
    from motionsynth.config import set_option
    from motionsynth.errors import ConfigError

    for assignment in args.set:
        try:
            set_option(cfg, assignment)
        except ConfigError as e:
            raise CLIError(str(e)) from None  # one line, exit code 2, as every usage error
    if args.minutes is not None and not args.minutes > 0:
        raise CLIError(f"--minutes must be a positive number of minutes, got {args.minutes:g}")
    if args.resume and args.init_from:
        raise CLIError("--resume and --init-from exclude each other (--resume continues RUN_DIR, --init-from "
                       "starts it from another run's checkpoint)")
    if args.resume and args.set:
        raise CLIError("--set does not apply with --resume (a resumed run keeps the settings it was started "
                       "with; only --steps may extend it); fine-tune with --init-from instead")
    trainer = train(cfg, args.out, data_root=args.data_root, resume_run=args.resume, device=args.device,
                    init_from=args.init_from, budget_s=None if args.minutes is None else 60.0 * args.minutes)
    print(f"finished at step {trainer.step}; checkpoint in {args.out}")
    return 0


def _base_config(args: argparse.Namespace):
    """The preset's settings, or with ``--init-from`` the checkpoint's own (so that a chain of runs keeps its
    representation and losses without repeating every ``--set``); the command's options go on top."""
    from motionsynth.config import DATA_FIELDS, Config, as_option, differences, preset

    if args.init_from is None or args.resume:
        cfg = preset(args.preset or "cpu")
        cfg.data = _data_spec(args.data or "cmu", args.body_model)
        return cfg
    from motionsynth import checkpoint as ckpt

    try:
        saved = ckpt.load_record(args.init_from)
    except ckpt.CheckpointError as e:
        raise CLIError(f"--init-from {args.init_from}: {e}") from None
    if not isinstance(saved.get("config"), dict):
        raise CLIError(f"--init-from {args.init_from}: its record holds no training settings ('config')")
    cfg = Config.from_dict(saved["config"])
    if args.preset is not None and args.preset != cfg.preset:
        raise CLIError(f"--init-from {args.init_from} was trained with the {cfg.preset!r} preset's sizes; "
                       f"--init-from continues under its settings, so drop --preset {args.preset}")
    if args.data is not None:
        cfg.data = _data_spec(args.data, args.body_model)
    elif args.body_model is not None:
        cfg.data = _data_spec(cfg.data.partition("?")[0], args.body_model)
    changed = [f"{section}.{name}={as_option(value)}"
               for section, name, value in differences(cfg, preset(cfg.preset), ignore=DATA_FIELDS + ("steps",))]
    print(f"settings of {args.init_from}: the {cfg.preset!r} preset on --data {cfg.data}"
          + (" with " + " ".join(f"--set {c}" for c in changed) if changed else "")
          + "; this command's options apply on top (--set turns an inherited switch off, e.g. "
          "--set train.bf16=false)")
    return cfg


def _data_spec(data: str, body_model: str | None) -> str:
    """``--data`` with ``--body-model`` folded in (``amass:DIR?body_model=PATH``), so that the run records it."""
    if body_model is None:
        return data
    from pathlib import Path

    from motionsynth.datasets import dataset_name

    if dataset_name(data) != "amass":
        raise CLIError(f"--body-model applies to --data amass (AMASS clips), not --data {data}")
    if "?" in data:
        raise CLIError(f"--data {data} names its options already; give the body model once")
    path = Path(body_model).expanduser()
    if not path.exists():
        raise CLIError(f"--body-model {body_model}: no such file or folder")
    return f"{data}?body_model={path.resolve()}"


def run_validate(args: argparse.Namespace) -> int:
    import json

    from motionsynth.evaluation.validation import validate_checkpoint
    from motionsynth.train import baseline_of

    result = validate_checkpoint(args.checkpoint, args.data_root, args.max_windows)
    if args.json:
        print(json.dumps(result, indent=1))
        return 0
    print(f"{result['checkpoint']} (step {result['step']}, {result['data']} test split, {result['fps']:g} fps, "
          f"window {result['window']}): MPJPE on the missing entries, mm")
    print(f"{'task':<20} {'windows':>7} {'sample':>8} {'mean z':>8} {'baseline':>22}")
    for task, r in result["tasks"].items():
        bname, bval = baseline_of(r)
        print(f"{task:<20} {r['windows']:>7} {r['model_mm']:>8.1f} {r['prior_mean_mm']:>8.1f} {bval:>8.1f} {bname:>13}")
    print("sample: one sample per window (seed 0); mean z: the prior's mean (temperature 0)")
    return 0
