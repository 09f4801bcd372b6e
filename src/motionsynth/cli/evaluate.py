"""``motionsynth evaluate``: run a standard evaluation protocol, baselines included, and print its tables."""

from __future__ import annotations

import argparse
import json
import sys

from motionsynth.cli import CLIError, add_data_root

#: The protocols of motionsynth.evaluate.PROTOCOLS (listed here so that --help does not import torch).
PROTOCOL_NAMES = ("cmu-predict", "cmu-stochastic", "bandai-inbetween", "completion", "action-generation", "speed")
_DEFAULT_CHECKPOINT = {"cmu-predict": "cmu", "cmu-stochastic": "cmu", "bandai-inbetween": "bandai",
                       "completion": "cmu and bandai", "action-generation": "bandai", "speed": "cmu"}


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "evaluate", help="run an evaluation protocol (model against baselines, same windows)",
        description="Evaluate a checkpoint on a standard protocol, with non-learned baselines on the same windows. "
                    "Prints the windows used, text tables and notes on comparability; --json for machine output. "
                    "Default checkpoints: " + ", ".join(f"{k}: {v}" for k, v in _DEFAULT_CHECKPOINT.items()) + ".")
    p.add_argument("--protocol", choices=PROTOCOL_NAMES, required=True)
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
    p.add_argument("--variant", choices=["sliding", "ltd", "both"], default="both",
                   help="cmu-predict test windows: every window (MSR-GCN/PGBIG), LTD's 8 per file, or both")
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
    from motionsynth import evaluate as ev

    if args.max_windows is not None and args.max_windows < 1:
        raise CLIError(f"--max-windows must be at least 1, got {args.max_windows}")
    if args.samples is not None and args.samples < 1:
        raise CLIError(f"--samples must be at least 1, got {args.samples}")
    kwargs = {"checkpoint": args.checkpoint, "data_root": args.data_root, "progress": not args.quiet}
    if args.protocol != "speed":
        kwargs["max_windows"] = args.max_windows
        kwargs["seed"] = args.seed
        if args.samples is not None:
            kwargs["samples"] = args.samples
    elif args.samples is not None:
        kwargs["samples"] = (1, args.samples)
    if args.protocol == "cmu-predict" and args.variant != "both":
        kwargs["variants"] = (args.variant,)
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
