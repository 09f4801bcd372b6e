"""``motionsynth render``: draw a motion file as a GIF / MP4 animation or a PNG strip of key poses."""

from __future__ import annotations

import argparse
from pathlib import Path

from motionsynth.cli import CLIError, require_extra

_SUFFIXES = (".gif", ".mp4", ".png")


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "render",
        help="draw a motion as a GIF/MP4 skeleton animation or a PNG strip of key poses",
        description="Draw a motion file as a 3D skeleton animation (.gif, .mp4) or a strip of key poses (.png). "
                    "With --mask, given joints are grey and the joints a model would synthesise are coloured "
                    "(left red, right blue, middle purple); without one every joint is coloured.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument("path", help="motion file (.bvh, CMU/H3.6M exp-map .txt, .npz/.npy)")
    p.add_argument("--out", "-o", required=True, metavar="OUT", help="output .gif, .mp4 or .png (a strip)")
    p.add_argument("--mask", default=None, metavar="SPEC",
                   help="mask text, e.g. predict:25, inbetween:10:30, keyframes:16, joints:left_arm, random:0.5 "
                        "(frames counted from --start)")
    p.add_argument("--start", type=int, default=0, metavar="F", help="first frame to draw (0-based)")
    p.add_argument("--frames", type=int, default=None, metavar="N", help="number of frames (default: to the end)")
    p.add_argument("--fps", type=float, default=None, metavar="F",
                   help="animation frame rate (default: the motion's, at most 30; faster motions are subsampled)")
    p.add_argument("--format", default=None, metavar="FMT", help="input format (default: detected from the file)")
    p.add_argument("--poses", type=int, default=8, metavar="N", help="PNG strip: number of evenly spaced poses")
    p.add_argument("--every", type=int, default=None, metavar="K", help="PNG strip: a pose every K frames instead")
    p.add_argument("--title", default=None, help="caption above the picture (default: the file name)")
    p.add_argument("--size", type=int, default=360, metavar="PX", help="pixel size of the animation panel")
    p.add_argument("--elev", type=float, default=12.0, help="camera elevation, degrees")
    p.add_argument("--azim", type=float, default=-65.0, help="camera azimuth, degrees")
    p.add_argument("--fixed-view", action="store_true",
                   help="keep the whole trajectory in view instead of following the root")
    p.add_argument("--max-frames", type=int, default=900, metavar="N", help="cap on rendered animation frames")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(handler=_render)


def _render(args: argparse.Namespace) -> int:
    out = Path(args.out)
    if out.suffix.lower() not in _SUFFIXES:
        raise CLIError(f"--out {out}: unknown suffix {out.suffix or '(none)'!r}; use .gif or .mp4 (animation) "
                       "or .png (strip of poses)")
    require_render_extra(out.suffix.lower().lstrip("."))
    from motionsynth.formats import load
    from motionsynth.masks import parse_mask
    from motionsynth import render

    motion = load(args.path, format=args.format)
    motion = _cut(motion, args.start, args.frames, args.path)
    mask = parse_mask(args.mask, motion.num_frames, motion.skeleton) if args.mask else None
    caption = args.title if args.title is not None else _caption(args.path, args)
    if out.suffix.lower() == ".png":
        result = render.render_strip(motion, out, masks=[mask], every=args.every, num_poses=args.poses,
                                     caption=caption, elev=args.elev, azim=args.azim)
        print(f"wrote {result.path} ({result.frames} poses of {motion.num_frames} frames, "
              f"{result.width}x{result.height} px)")
        return 0
    result = render.render_animation(motion, out, masks=[mask], fps=args.fps, caption=caption, elev=args.elev,
                                     azim=args.azim, size=args.size, follow=not args.fixed_view,
                                     max_frames=args.max_frames, progress=not args.quiet)
    note = f", cut at --max-frames {args.max_frames}" if result.truncated else ""
    print(f"wrote {result.path} ({result.frames} frames at {result.fps:g} fps from {motion.num_frames} frames "
          f"at {motion.fps:g} fps, {result.width}x{result.height} px{note})")
    return 0


def require_render_extra(kind: str, otherwise: str | None = None) -> None:
    """Import the modules of the render extra that drawing ``kind`` (gif, mp4, png or strip; none: nothing)
    needs, or raise the one line that names the extra."""
    if kind != "none":
        require_extra("render", otherwise=otherwise)
    if kind == "mp4":
        require_extra("render", ("imageio", "imageio_ffmpeg"), otherwise=otherwise)


def _cut(motion, start: int, frames: int | None, path: str):
    """The frames [start, start + frames) of a motion, refusing ranges outside it."""
    T = motion.num_frames
    if not 0 <= start < T:
        raise CLIError(f"--start {start} is outside {path} ({T} frames, 0-{T - 1})")
    if frames is not None:
        if frames < 1:
            raise CLIError(f"--frames {frames}: expected at least 1")
        if start + frames > T:
            raise CLIError(f"--start {start} --frames {frames} runs past the end of {path} ({T} frames)")
    return motion[start: start + frames if frames is not None else T]


def _caption(path: str, args: argparse.Namespace) -> str:
    return Path(path).name + (f"  mask {args.mask}" if args.mask else "")
