"""``motionsynth serve``: the local web editor (open a clip, mask it, draw samples, download BVH)."""

from __future__ import annotations

import argparse
import socket
import sys

from motionsynth.cli import CLIError, add_data_root, require_extra


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "serve", help="start the local web editor",
        description="Serve the motion editor at http://HOST:PORT/ (page and JSON API; schema at /openapi.json). "
                    "Every shipped model is offered (each loaded on first use), the page picking the one whose "
                    "skeleton fits the clip. Demo clips come from the test splits under the data root. Only the "
                    "editor's own page gets in: open the printed address, which holds a fresh access token (the "
                    "API answers 401 without it); requests naming another host, and changes from other sites' "
                    "pages, are refused.")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1: this machine only; 0.0.0.0: every interface)")
    p.add_argument("--port", type=int, default=8000, help="TCP port (default 8000)")
    p.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="a name the server may be reached by besides localhost, 127.0.0.1, ::1 and --host (the "
                        "machine's name for 0.0.0.0), e.g. a name your team browses to or a reverse proxy passes "
                        "on; repeat for several. Requests naming any other host are refused (DNS rebinding)")
    p.add_argument("--no-token", action="store_true",
                   help="serve without the access token (by default each start makes one and prints the address "
                        "with it); beyond this machine only together with --trusted-network")
    p.add_argument("--trusted-network", action="store_true",
                   help="with --no-token and a --host beyond loopback: everyone who can reach the port may use "
                        "the editor, and you say that is fine")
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
    _check_exposure(args)
    import uvicorn

    from motionsynth.web import Limits, create_app
    from motionsynth.web.models import shipped_models
    from motionsynth.web.security import Access, is_loopback

    try:
        from motionsynth.synthesize import SHIPPED, load
    except ImportError as e:
        raise CLIError(f"the synthesizer cannot be imported ({e})") from None
    access = Access.for_address(args.host, args.allow_host, token=not args.no_token)
    models = shipped_models(args.checkpoint, load=load, shipped=_shipped_order(SHIPPED))
    limits = Limits(max_upload_bytes=int(args.max_upload_mb * 2**20), max_frames=args.max_frames,
                    max_samples=args.max_samples)
    app = create_app(models=models, data_root=args.data_root, limits=limits, access=access)
    names = ", ".join(f"{e.name}{'' if e.error is None else ' (unavailable)'}" for e in models.entries.values())
    print(f"motionsynth editor: {access.page_url(_base_url(args.host, args.port))}  (models: {names or 'none'}; "
          "Ctrl+C to stop)", file=sys.stderr)
    if not is_loopback(args.host):
        token_note = ("anyone who has the address with its token can use the editor: share it only with your team "
                      "(the connection is plain HTTP)" if access.token else
                      "no token: anyone who can reach this port can use the editor")
        print(f"note: serving on {args.host}: {token_note}; it answers to {', '.join(sorted(access.hosts))} "
              "(add names with --allow-host)", file=sys.stderr)
    uvicorn.run(app, host=args.host, port=args.port, log_level="warning")
    return 0


def _check_exposure(args: argparse.Namespace) -> None:
    """Refuse a server without a token beyond this machine unless the user said the network is trusted."""
    from motionsynth.web.security import is_loopback

    if args.trusted_network and not args.no_token:
        raise CLIError("--trusted-network only applies with --no-token (the token is on by default)")
    if args.no_token and not is_loopback(args.host) and not args.trusted_network:
        raise CLIError(f"refusing to serve on {args.host} without a token: anyone who can reach port {args.port} "
                       "could read and change the editor's motions. Drop --no-token and share the address that "
                       "serve prints (it holds the token), or, on a network you trust, add --trusted-network")


def _base_url(host: str, port: int) -> str:
    """The address to print: the machine's name for a wildcard host (no one browses to 0.0.0.0)."""
    from motionsynth.web.security import WILDCARD_ADDRESSES

    if host in WILDCARD_ADDRESSES:
        host = socket.gethostname()
    return f"http://{f'[{host}]' if ':' in host else host}:{port}/"


def _shipped_order(shipped: dict) -> dict:
    """The shipped models with the library's default first."""
    from motionsynth import synthesize

    default = getattr(synthesize, "DEFAULT", None)
    return dict(sorted(shipped.items(), key=lambda kv: kv[0] != default))

