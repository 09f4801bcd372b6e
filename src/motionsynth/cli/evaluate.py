"""``motionsynth evaluate``: run a standard evaluation protocol, baselines included, and print its tables."""

from __future__ import annotations

import argparse
import json
import sys

from motionsynth.cli import CLIError, add_data_root

#: The protocols of motionsynth.evaluation.PROTOCOLS (listed here so that --help does not import torch).
PROTOCOL_NAMES = ("cmu-predict", "cmu-stochastic", "bandai-inbetween", "completion", "action-generation",
                  "h36m-predict", "h36m-stochastic")
_DEFAULT_CHECKPOINT = {"cmu-predict": "cmu", "cmu-stochastic": "cmu", "bandai-inbetween": "bandai",
                       "completion": "cmu and bandai", "action-generation": "bandai",
                       "h36m-predict": "none shipped, give --checkpoint (a Human3.6M run)",
                       "h36m-stochastic": "none shipped, give --checkpoint (a Human3.6M run)"}
_VARIANTS = {"cmu-predict": ("sliding", "ltd"), "h36m-predict": ("ltd", "hisrep")}
#: Where the speed measurements went when they stopped being a protocol.
SPEED_BENCHMARK = "benchmarks/bench_speed.py of a source checkout (.venv/bin/python benchmarks/bench_speed.py)"


def _protocol(name: str) -> str:
    if name == "speed":
        raise argparse.ArgumentTypeError(f"speed is a benchmark now, not a protocol: run {SPEED_BENCHMARK}")
    if name not in PROTOCOL_NAMES:
        raise argparse.ArgumentTypeError(f"invalid choice: {name!r} (choose from {', '.join(PROTOCOL_NAMES)})")
    return name


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "evaluate", help="run an evaluation protocol (model against baselines, same windows)",
        description="Evaluate a checkpoint on a standard protocol, with non-learned baselines on the same windows. "
                    "Prints the windows used, text tables and notes on comparability; --json for machine output. "
                    "Default checkpoints: " + ", ".join(f"{k}: {v}" for k, v in _DEFAULT_CHECKPOINT.items()) + ". "
                    f"Synthesis and training speed: {SPEED_BENCHMARK}.")
    p.add_argument("--protocol", type=_protocol, required=True, metavar="{" + ",".join(PROTOCOL_NAMES) + "}",
                   help=f"the protocol to run (speed is a benchmark: {SPEED_BENCHMARK})")
    p.add_argument("--checkpoint", default=None, metavar="C",
                   help="checkpoint folder, run folder or shipped model name (default: the shipped model)")
    add_data_root(p)
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument("--max-windows", type=int, default=None, metavar="N",
                   help="evaluate at most N windows (per action for cmu-predict/cmu-stochastic, per dataset "
                        "otherwise; evenly spaced, deterministic)")
    p.add_argument("--samples", type=int, default=None, metavar="K",
                   help="samples per window (default: the protocol's own, e.g. 50 for cmu-stochastic)")
    p.add_argument("--seed", type=int, default=0, help="noise seed (default 0)")
    p.add_argument("--variant", choices=["sliding", "ltd", "hisrep", "both"], default="both",
                   help="cmu-predict test windows: every window (MSR-GCN/PGBIG), LTD's 8 per file, or both; "
                        "h36m-predict: LTD's 8 per action, HisRepItself's 256 per action (hisrep), or both")
    p.add_argument("--input-frames", type=int, choices=[10, 50], default=None,
                   help="h36m-predict: given frames at 25 fps (default 10; 50 as HisRepItself and siMLPe)")
    p.add_argument("--temperatures", default=None, metavar="T1,T2",
                   help="action-generation: prior temperatures to generate at (default 1)")
    p.add_argument("--recognizer", default=None, metavar="DIR",
                   help="action-generation: recogniser folder (default: the shipped checkpoints/recognizer_bandai)")
    p.add_argument("--train-recognizer", default=None, metavar="OUT_DIR",
                   help="action-generation: first train the recogniser on Bandai-Namco training windows into OUT_DIR "
                        "(then evaluate with it)")
    p.add_argument("--recognizer-steps", type=int, default=1500,
                   help="training steps for --train-recognizer (default 1500, as the shipped recogniser)")
    p.add_argument("--out", default=None, metavar="FILE", help="also write the JSON result to FILE")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from motionsynth import evaluation as ev

    if args.max_windows is not None and args.max_windows < 1:
        raise CLIError(f"--max-windows must be at least 1, got {args.max_windows}")
    if args.samples is not None and args.samples < 1:
        raise CLIError(f"--samples must be at least 1, got {args.samples}")
    kwargs = {"checkpoint": args.checkpoint, "data_root": args.data_root, "progress": not args.quiet,
              "max_windows": args.max_windows, "seed": args.seed}
    if args.samples is not None:
        kwargs["samples"] = args.samples
    if args.variant != "both":
        if args.variant not in _VARIANTS.get(args.protocol, ()):
            known = "; ".join(f"{p}: {', '.join(v)}" for p, v in _VARIANTS.items())
            raise CLIError(f"--variant {args.variant} does not apply to {args.protocol} ({known})")
        kwargs["variants"] = (args.variant,)
    if args.input_frames is not None:
        if args.protocol != "h36m-predict":
            raise CLIError("--input-frames belongs to --protocol h36m-predict")
        kwargs["input_frames"] = args.input_frames
    if args.protocol == "action-generation":
        if args.temperatures:
            try:
                kwargs["temperatures"] = tuple(float(t) for t in args.temperatures.split(","))
            except ValueError:
                raise CLIError(f"--temperatures: expected numbers separated by commas, got {args.temperatures!r}") from None
        if args.train_recognizer:
            rec = ev.train_recognizer(args.train_recognizer, data_root=args.data_root, steps=args.recognizer_steps,
                                      seed=args.seed, progress=not args.quiet)
            acc = rec.record["test_accuracy"]
            print(f"recogniser saved to {args.train_recognizer}: test accuracy {acc['action']:.3f} (action), "
                  f"{acc['style']:.3f} (style)", file=sys.stderr)
            kwargs["recognizer"] = args.train_recognizer
        elif args.recognizer:
            kwargs["recognizer"] = args.recognizer
    elif args.train_recognizer or args.recognizer or args.temperatures:
        raise CLIError("--train-recognizer, --recognizer and --temperatures belong to --protocol action-generation")
    try:
        result = ev.run_protocol(args.protocol, **kwargs)
    except ev.EvaluationError as e:
        raise CLIError(str(e)) from None
    payload = result.to_dict()
    if args.out:
        with open(args.out, "w") as f:
            json.dump(payload, f, indent=1)
    if args.json:
        print(json.dumps(payload, indent=1))
    else:
        print(result.text(show_windows=-1))
    return 0
