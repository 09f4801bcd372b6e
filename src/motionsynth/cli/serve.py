"""``motionsynth serve``: the local web editor (open a clip, mask it, draw samples, download BVH)."""

from __future__ import annotations

import argparse
import ipaddress
import sys

from motionsynth.cli import CLIError, add_data_root, require_extra


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "serve", help="start the local web editor",
        description="Serve the motion editor at http://HOST:PORT/ (page and JSON API; schema at /openapi.json). "
                    "Every shipped model is offered (each loaded on first use), the page picking the one whose "
                    "skeleton fits the clip. Demo clips come from the test splits under the data root.")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1: this machine only; the server has no login)")
    p.add_argument("--port", type=int, default=8000, help="TCP port (default 8000)")
    p.add_argument("--checkpoint", default=None, metavar="FILE",
                   help="a model checkpoint (folder, run folder or model file) offered first, besides the shipped "
                        "models (cmu, bandai); a shipped model's name makes it the default")
    add_data_root(p)
    p.add_argument("--max-upload-mb", type=float, default=20.0, help="largest accepted upload (default 20)")
    p.add_argument("--max-frames", type=int, default=20_000, help="longest accepted motion (default 20000)")
    p.add_argument("--max-samples", type=int, default=16, help="most samples per request (default 16)")
    p.set_defaults(handler=run_serve)


def run_serve(args: argparse.Namespace) -> int:
    if not 0 < args.port < 65536:
        raise CLIError(f"--port must be in 1..65535, got {args.port}")
    if min(args.max_upload_mb, args.max_frames, args.max_samples) <= 0:
        raise CLIError("--max-upload-mb, --max-frames and --max-samples must be positive")
    require_extra("web")
    import uvicorn

    from motionsynth.web import Limits, create_app

    from motionsynth.web.models import shipped_models

    try:
        from motionsynth.synthesize import SHIPPED, load
    except ImportError as e:
        raise CLIError(f"the synthesizer cannot be imported ({e})") from None
    if not _is_loopback(args.host):
        print(f"warning: serving on {args.host}: anyone who can reach this address can use the editor "
              "(it has no login)", file=sys.stderr)
    models = shipped_models(args.checkpoint, load=load, shipped=_shipped_order(SHIPPED))
    limits = Limits(max_upload_bytes=int(args.max_upload_mb * 2**20), max_frames=args.max_frames,
                    max_samples=args.max_samples)
    app = create_app(models=models, data_root=args.data_root, limits=limits)
    shown = f"[{args.host}]" if ":" in args.host else args.host
    names = ", ".join(f"{e.name}{'' if e.error is None else ' (unavailable)'}" for e in models.entries.values())
    print(f"motionsynth editor: http://{shown}:{args.port}/  (models: {names or 'none'}; Ctrl+C to stop)",
          file=sys.stderr)
    uvicorn.run(app, host=args.host, port=args.port, log_level="warning")
    return 0


def _shipped_order(shipped: dict) -> dict:
    """The shipped models with the library's default first."""
    from motionsynth import synthesize

    default = getattr(synthesize, "DEFAULT", None)
    return dict(sorted(shipped.items(), key=lambda kv: kv[0] != default))


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False
