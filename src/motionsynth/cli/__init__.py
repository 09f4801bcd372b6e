"""The ``motionsynth`` command line. Each sub-module registers its sub-commands; heavy imports (torch) happen
inside the handlers so that ``motionsynth inspect`` starts quickly."""

from __future__ import annotations

import argparse
import importlib
import sys

# module name -> it defines register(subparsers); order is the order of `motionsynth --help`.
_COMMAND_MODULES = ("data", "render", "train", "synth", "evaluate", "serve")


class CLIError(Exception):
    """An error to show the user as one line, without a traceback."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="motionsynth",
        description="Unified 3D human motion synthesis: complete any masked motion with a conditional VAE.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in _COMMAND_MODULES:
        try:
            module = importlib.import_module(f"motionsynth.cli.{name}")
        except ModuleNotFoundError as e:
            if e.name == f"motionsynth.cli.{name}":
                continue  # a command group that is not built yet
            raise
        module.register(sub)
    return parser


def add_data_root(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--data-root", default=None, metavar="DIR",
                        help="folder holding one folder per dataset (default: $MOTIONSYNTH_DATA)")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    from motionsynth.errors import USER_ERRORS

    try:
        return int(args.handler(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except (CLIError, *USER_ERRORS) as e:
        print(f"motionsynth {args.command}: error: {_one_line(str(e))}", file=sys.stderr)
        return 2
    except OSError as e:  # a path the system refuses (too long, no permission, read-only disk): the user's, one line
        where = f"{e.filename}: " if e.filename else ""
        print(f"motionsynth {args.command}: error: {_one_line(f'{where}{e.strerror or e}')}", file=sys.stderr)
        return 2


def _one_line(message: str) -> str:
    """An error message as one printable line: control characters a user's argument brought in (a path ending in
    a carriage return) are shown escaped, as Python writes them."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in message)
