"""Pictures of motion: skeleton animations (GIF / MP4), strips of key poses (PNG) and metric curves (PNG).

As in the paper's figures, joints that are *given* (mask True) are drawn grey and joints to *synthesise*
(mask False) are drawn in colour: the left side in one colour (red), the right side in another (blue) and the
middle of the body (torso, head) in a third (purple), so a completed limb stands out and left/right can be
told apart. A bone takes the state of its child joint in that frame.

Motions are canonical (metres, right-handed, Y up). Matplotlib's 3D axes are Z up, so a point ``(x, y, z)``
is plotted at ``(x, -z, y)``: the ground is the x/z plane, height is y, and the handedness is kept (a mirror
would swap the figure's left and right).

Everything is drawn with the Agg backend on figures made without ``pyplot``, so rendering works headless and
from several threads (the web app) without touching global state.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from motionsynth.errors import RenderError
from motionsynth.motion import Motion
from motionsynth.skeleton import Skeleton, derive_parts

#: Output suffixes `render_animation` writes.
ANIMATION_SUFFIXES = (".gif", ".mp4")
#: Frame rate animations are drawn at unless asked otherwise; faster motions (120 Hz CMU) are subsampled.
DEFAULT_RENDER_FPS = 30.0
#: Most key poses in one row of a strip.
MAX_STRIP_POSES = 64
#: Animations longer than this are cut (with a note in the returned `Rendered`) unless `max_frames` says more.
DEFAULT_MAX_FRAMES = 900



@dataclass(frozen=True)
class Palette:
    """Colours of the pictures (any Matplotlib colour spec)."""

    given: str = "#9a9a9a"
    left: str = "#d62728"
    right: str = "#1f5fd6"
    centre: str = "#7b3fa8"
    ground: str = "#dddddd"
    trail: str = "#b0b0b0"
    text: str = "#222222"


@dataclass(frozen=True)
class Rendered:
    """What a render call wrote: the file, its frame count (poses per row for a strip), rate and pixel size."""

    path: Path
    frames: int
    fps: float | None
    width: int
    height: int
    truncated: bool = False  # the animation was cut at max_frames


# ---------------------------------------------------------------------------------------------- colours
_CENTRE, _LEFT, _RIGHT = 0, 1, 2


def joint_sides(skeleton: Skeleton) -> np.ndarray:
    """(J,) int side of every joint: 0 middle, 1 left, 2 right, from the skeleton's left_*/right_* parts.

    Skeletons without a part table get one from :func:`motionsynth.skeleton.derive_parts`.
    """
    parts = skeleton.parts if skeleton.parts else derive_parts(skeleton.joint_names, skeleton.parents)
    sides = np.full(skeleton.num_joints, _CENTRE, dtype=np.int64)
    for name in ("left_arm", "left_leg"):
        sides[list(parts.get(name, ()))] = _LEFT
    for name in ("right_arm", "right_leg"):
        sides[list(parts.get(name, ()))] = _RIGHT
    return sides


def _rgba(colour: str) -> np.ndarray:
    from matplotlib.colors import to_rgba

    return np.asarray(to_rgba(colour), dtype=np.float64)


class _Colourer:
    """Per-joint RGBA colours for one skeleton: grey where given, side colour where to synthesise."""

    def __init__(self, skeleton: Skeleton, palette: Palette):
        side_table = np.stack([_rgba(palette.centre), _rgba(palette.left), _rgba(palette.right)])
        self.synth = side_table[joint_sides(skeleton)]  # (J, 4)
        self.given = _rgba(palette.given)

    def __call__(self, given: np.ndarray) -> np.ndarray:
        """(J, 4) colours for a (J,) bool given-mask."""
        return np.where(given[:, None], self.given[None, :], self.synth)


# ---------------------------------------------------------------------------------------------- geometry
def _to_plot(points: np.ndarray) -> np.ndarray:
    """Y-up (x, y, z) -> Matplotlib Z-up (x, -z, y); keeps handedness."""
    return np.stack([points[..., 0], -points[..., 2], points[..., 1]], axis=-1)


@dataclass(frozen=True)
class _Scene:
    """The fixed view shared by all panels, metres: floor height, half-width of the square of floor in view,
    height of the view box above the floor, grid spacing. One metre is the same length on every axis."""

    floor: float
    radius: float
    height: float
    grid_step: float


def _scene_for(motions: Sequence[Motion], follow: bool) -> _Scene:
    """A box big enough for every drawn pose of every motion around its view centre, the same for all panels."""
    bodies = [m.positions[:, _drawn_joints(m)] for m in motions]
    floor = min(float(b[..., 1].min()) for b in bodies)
    reach, top = 0.0, 0.0
    for m, body in zip(motions, bodies):
        height = float(body[..., 1].max()) - floor
        top = max(top, height)
        if follow:  # the view is centred on the (smoothed) body centre: bound the body's spread around it
            centre = _view_centres(m)[:, None, :]
            spread = np.abs(body[..., [0, 2]] - centre).max()
        else:  # fixed view: bound the whole trajectory around its middle
            ground = body[..., [0, 2]].reshape(-1, 2)
            spread = (ground.max(0) - ground.min(0)).max() / 2
        reach = max(reach, height / 2, float(spread))
    radius = 1.08 * reach + 0.05
    grid_step = 0.5 if radius < 2.5 else 1.0
    # The box is only as tall as the tallest pose (not a cube), so a standing figure fills the panel.
    return _Scene(floor, radius, max(1.05 * top, 0.2 * radius), grid_step)


#: A root whose bones to all its children stretch by more than this over a clip (metres) is not part of the body.
_DETACHED_ROOT_STRETCH = 0.2


def _drawn_joints(motion: Motion) -> np.ndarray:
    """(J,) bool: the joints to draw. All of them, except a root that the body does not carry: some BVH
    files (the Bandai-Namco ones) have a ``joint_Root`` left at the origin on the floor while the hips
    carry the translation, and drawing its "bone" would put a long line from the origin into every frame."""
    drawn = np.ones(motion.num_joints, dtype=bool)
    root, kids = motion.skeleton.root, motion.skeleton.children(motion.skeleton.root)
    if kids and motion.num_frames > 1:
        lengths = np.linalg.norm(motion.positions[:, kids] - motion.positions[:, [root]], axis=-1)  # (T, C)
        if (np.ptp(lengths, axis=0) > _DETACHED_ROOT_STRETCH).all():
            drawn[root] = False
    return drawn


def _body_path(motion: Motion) -> np.ndarray:
    """(T, 2) ground (x, z) of the body's centre, the mean of the drawn joints (the root alone can stay put
    while the body walks, see `_drawn_joints`)."""
    return motion.positions[:, _drawn_joints(motion)][..., [0, 2]].mean(axis=1).astype(np.float64)


def _view_centres(motion: Motion, follow: bool = True) -> np.ndarray:
    """(T, 2) ground (x, z) the view is centred on: the body centre smoothed over half a second (so the
    body's sway stays visible), or the middle of the whole clip's footprint when not following."""
    ground = _body_path(motion)
    if not follow:
        allxz = motion.positions[:, _drawn_joints(motion)][..., [0, 2]].reshape(-1, 2)
        return np.broadcast_to((allxz.max(0) + allxz.min(0)) / 2, ground.shape).copy()
    from scipy.ndimage import uniform_filter1d

    window = max(1, int(round(motion.fps * 0.5)))
    return uniform_filter1d(ground, size=window, axis=0, mode="nearest")


def _grid_segments(centre_xz: np.ndarray, scene: _Scene) -> np.ndarray:
    """(S, 2, 3) plot-space segments of the world-fixed ground grid inside the view square around centre_xz,
    so the grid scrolls past when the character walks."""
    r, step, y = scene.radius, scene.grid_step, scene.floor
    x0, x1 = centre_xz[0] - r, centre_xz[0] + r
    z0, z1 = centre_xz[1] - r, centre_xz[1] + r
    segs = []
    for x in np.arange(np.ceil(x0 / step), np.floor(x1 / step) + 1) * step:
        segs.append([(x, y, z0), (x, y, z1)])
    for z in np.arange(np.ceil(z0 / step), np.floor(z1 / step) + 1) * step:
        segs.append([(x0, y, z), (x1, y, z)])
    segs.append([(x0, y, z0), (x1, y, z0)])  # the border, so the floor reads as a plane
    segs.append([(x1, y, z0), (x1, y, z1)])
    segs.append([(x1, y, z1), (x0, y, z1)])
    segs.append([(x0, y, z1), (x0, y, z0)])
    return _to_plot(np.asarray(segs, dtype=np.float64))


class _Panel:
    """One 3D axes showing one skeleton; `draw` updates its artists in place (no re-creation per frame)."""

    def __init__(self, fig, rect: Sequence[float], skeleton: Skeleton, scene: _Scene, palette: Palette,
                 elev: float, azim: float, line_width: float, marker_size: float, drawn: np.ndarray | None = None):
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        self.skeleton, self.scene = skeleton, scene
        self.colour = _Colourer(skeleton, palette)
        self.drawn = np.ones(skeleton.num_joints, bool) if drawn is None else np.asarray(drawn, bool)
        self.bones = np.array([j for j, p in enumerate(skeleton.parents) if p >= 0 and self.drawn[j]
                               and self.drawn[p]], dtype=np.int64)
        self.bone_parents = np.array([skeleton.parents[j] for j in self.bones], dtype=np.int64)
        ax = fig.add_axes(rect, projection="3d")
        ax.set_axis_off()  # panes and ticks cost most of the draw time and say little about a pose
        ax.view_init(elev=elev, azim=azim)
        ax.set_box_aspect((1, 1, scene.height / (2 * scene.radius)), zoom=1.2)
        ax.set_proj_type("persp", focal_length=0.6)
        self.ax = ax
        self.grid = Line3DCollection([], colors=palette.ground, linewidths=0.8)
        ax.add_collection3d(self.grid, autolim=False)
        # The body's ground path over the whole clip, fixed in the world like the grid: shows where the
        # character came from and goes to, which the following view would otherwise hide.
        self.trail = ax.plot([], [], [], color=palette.trail, lw=max(0.8, line_width * 0.5), ls="--")[0]
        self.bone_lines = Line3DCollection([], linewidths=line_width, capstyle="round")
        ax.add_collection3d(self.bone_lines, autolim=False)
        # Joints as marker-only lines, one per colour, so no per-point colour bookkeeping is needed.
        self.joint_sets = {
            "given": ax.plot([], [], [], ls="", marker="o", ms=marker_size, color=palette.given)[0],
            "synth": [ax.plot([], [], [], ls="", marker="o", ms=marker_size, color=c)[0]
                      for c in (palette.centre, palette.left, palette.right)],
        }
        self.sides = joint_sides(skeleton)

    def draw(self, pose: np.ndarray, given: np.ndarray, centre_xz: np.ndarray,
             trail_xz: np.ndarray | None = None) -> None:
        """Show a (J, 3) Y-up pose; ``given`` is (J,) bool; the view is centred on ground point centre_xz;
        ``trail_xz`` (T, 2) is the body's ground path to draw on the floor."""
        r, floor = self.scene.radius, self.scene.floor
        self.ax.set_xlim(centre_xz[0] - r, centre_xz[0] + r)
        self.ax.set_ylim(-centre_xz[1] - r, -centre_xz[1] + r)
        self.ax.set_zlim(floor, floor + self.scene.height)
        self.grid.set_segments(_grid_segments(centre_xz, self.scene))
        if trail_xz is not None:
            inside = (np.abs(trail_xz - centre_xz) <= r).all(axis=1)
            xz = np.where(inside[:, None], trail_xz, np.nan)  # NaN breaks the line outside the floor square
            self.trail.set_data_3d(xz[:, 0], -xz[:, 1], np.full(len(xz), floor))
        p = _to_plot(pose.astype(np.float64))
        colours = self.colour(given)
        segs = np.stack([p[self.bone_parents], p[self.bones]], axis=1)
        self.bone_lines.set_segments(segs)
        self.bone_lines.set_color(colours[self.bones])
        g = self.joint_sets["given"]
        sel = given & self.drawn
        g.set_data_3d(p[sel, 0], p[sel, 1], p[sel, 2])
        for side, line in enumerate(self.joint_sets["synth"]):
            sel = ~given & self.drawn & (self.sides == side)
            line.set_data_3d(p[sel, 0], p[sel, 1], p[sel, 2])


# ---------------------------------------------------------------------------------------------- inputs
def _as_list(motions: Motion | Sequence[Motion]) -> list[Motion]:
    motions = [motions] if isinstance(motions, Motion) else list(motions)
    if not motions:
        raise RenderError("nothing to render: no motions given")
    for i, m in enumerate(motions):
        if not isinstance(m, Motion):
            raise RenderError(f"motion {i} is a {type(m).__name__}, not a Motion")
    return motions


def _check_masks(motions: list[Motion], masks) -> list[np.ndarray]:
    """One (T, J) bool given-mask per motion; None (the whole argument or one entry) means nothing given."""
    if masks is None:
        masks = [None] * len(motions)
    elif isinstance(masks, np.ndarray) and masks.ndim == 2:
        masks = [masks]
    masks = list(masks)
    if len(masks) != len(motions):
        raise RenderError(f"{len(masks)} masks for {len(motions)} motions; give one (T, J) mask per motion")
    out = []
    for i, (m, mask) in enumerate(zip(motions, masks)):
        if mask is None:
            out.append(np.zeros((m.num_frames, m.num_joints), dtype=bool))
            continue
        mask = np.asarray(mask)
        if mask.shape != (m.num_frames, m.num_joints):
            raise RenderError(f"mask {i} has shape {mask.shape}, but motion {i} has "
                              f"(frames, joints) = ({m.num_frames}, {m.num_joints})")
        if mask.dtype != bool and not np.isin(mask, (0, 1)).all():
            raise RenderError(f"mask {i} must be boolean (True = given) or 0/1")
        out.append(mask.astype(bool))
    return out


def _check_titles(titles, n: int) -> list[str] | None:
    if titles is None:
        return None
    titles = [str(t) for t in titles]
    if len(titles) != n:
        raise RenderError(f"{len(titles)} titles for {n} motions")
    return titles


def _check_suffix(out: Path, allowed: Sequence[str]) -> str:
    suffix = out.suffix.lower()
    if suffix not in allowed:
        raise RenderError(f"cannot write {out}: unsupported suffix {out.suffix or '(none)'!r}; "
                          f"use {', '.join(allowed)}")
    return suffix


def _new_figure(width_px: int, height_px: int, dpi: int):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width_px / dpi, height_px / dpi), dpi=dpi, facecolor="white")
    FigureCanvasAgg(fig)
    return fig


def _grab(fig) -> np.ndarray:
    """(H, W, 3) uint8 pixels of the figure, cropped to even sizes (what yuv420p video needs)."""
    fig.canvas.draw()
    rgb = np.asarray(fig.canvas.buffer_rgba())[..., :3]
    h, w = rgb.shape[0] // 2 * 2, rgb.shape[1] // 2 * 2
    return np.ascontiguousarray(rgb[:h, :w])


def _font_size(text: str, width_px: float, largest: float) -> float:
    """Points that fit ``text`` on one line ``width_px`` wide (about 0.55 em a character), at most ``largest``."""
    em_px = width_px / max(1, len(text)) / 0.55
    return float(np.clip(em_px * 72 / 100 * 0.95, 5.0, largest))  # px -> pt at 100 dpi, a little margin


def _even(n: float) -> int:
    return max(2, int(round(n / 2)) * 2)


# ---------------------------------------------------------------------------------------------- animation
def frame_schedule(num_frames: int, source_fps: float, render_fps: float) -> np.ndarray:
    """Source frame index shown at each rendered frame: the nearest frame at times i / render_fps, so the
    animation plays in real time (120 Hz at 30 fps shows every 4th frame)."""
    n = int(np.floor((num_frames - 1) * render_fps / source_fps + 1e-9)) + 1
    return np.minimum(np.rint(np.arange(n) * source_fps / render_fps).astype(np.int64), num_frames - 1)


def render_animation(
    motions: Motion | Sequence[Motion],
    out: str | os.PathLike,
    masks: np.ndarray | Sequence[np.ndarray | None] | None = None,
    titles: Sequence[str] | None = None,
    fps: float | None = None,
    caption: str | None = None,
    elev: float = 12.0,
    azim: float = -65.0,
    size: int = 360,
    columns: int | None = None,
    follow: bool = True,
    max_frames: int | None = DEFAULT_MAX_FRAMES,
    progress: bool = True,
    palette: Palette = Palette(),
    dpi: int = 100,
) -> Rendered:
    """Animate one or more motions side by side as a GIF or MP4 of 3D skeletons.

    Several motions (e.g. an input and K samples completed from it) share one frame, one panel each, with the
    same scale; each panel's view follows its own body centre. Given joints are grey, joints to synthesise
    coloured.

    Args:
        motions: a Motion or a list of them; they may differ in length (a finished one holds its last pose).
        out: ``.gif`` (Pillow, loops forever) or ``.mp4`` (bundled ffmpeg, libx264, yuv420p).
        masks: one (T, J) bool array per motion, True = given; None (or a None entry) = nothing given.
        titles: one line above each panel.
        fps: frame rate of the animation; default ``min(motion fps, 30)``. Faster motions are subsampled to
            it by time (120 Hz CMU plays at 30 fps showing every 4th frame), so playback is real time.
        caption: a line across the top of the frame.
        elev, azim: camera elevation and azimuth in degrees (Matplotlib's, around the Z-up plot axes).
        size: pixel height and width of one panel (the frame is even-sized for video).
        columns: panels per row (default: all in one row).
        follow: centre each panel on its (smoothed) body so walking scrolls the ground grid; False fixes the
            view on the whole trajectory so the character crosses the frame.
        max_frames: cap on rendered frames (None: no cap); a cut animation is marked ``truncated``.
        progress: show a tqdm bar over frames.
    Returns:
        `Rendered` with the path, rendered frame count, fps and pixel size.
    """
    out = Path(out)
    suffix = _check_suffix(out, ANIMATION_SUFFIXES)
    motions = _as_list(motions)
    given = _check_masks(motions, masks)
    titles = _check_titles(titles, len(motions))
    if fps is not None and not fps > 0:
        raise RenderError(f"fps must be positive, got {fps}")
    if size < 32:
        raise RenderError(f"panel size {size} px is too small (at least 32)")
    if max_frames is not None and max_frames < 1:
        raise RenderError(f"max_frames must be at least 1, got {max_frames}")
    render_fps = float(fps) if fps is not None else min(motions[0].fps, DEFAULT_RENDER_FPS)

    schedules = [frame_schedule(m.num_frames, m.fps, render_fps) for m in motions]
    n_frames = max(len(s) for s in schedules)
    truncated = max_frames is not None and n_frames > max_frames
    if truncated:
        n_frames = int(max_frames)
    schedules = [np.pad(s, (0, max(0, n_frames - len(s))), mode="edge")[:n_frames] for s in schedules]

    scene = _scene_for(motions, follow)
    centres = [_view_centres(m, follow) for m in motions]
    trails = [_body_path(m) for m in motions]
    n_cols = min(columns or len(motions), len(motions))
    n_rows = -(-len(motions) // n_cols)
    title_px = 22 if titles else 0
    caption_px = 26 if caption else 0
    counter_px = 20
    cell_h = size + title_px
    width, height = _even(n_cols * size), _even(caption_px + n_rows * cell_h + counter_px)
    fig = _new_figure(width, height, dpi)
    line_width, marker_size = max(1.0, size / 150), max(1.5, size / 130)

    panels = []
    for k, m in enumerate(motions):
        row, col = divmod(k, n_cols)
        top = caption_px + row * cell_h  # pixels from the top
        rect = (col * size / width, 1 - (top + title_px + size) / height, size / width, size / height)
        panels.append(_Panel(fig, rect, m.skeleton, scene, palette, elev, azim, line_width, marker_size,
                             _drawn_joints(m)))
        if titles:
            fig.text((col + 0.5) * size / width, 1 - (top + title_px * 0.55) / height, titles[k],
                     ha="center", va="center", fontsize=_font_size(titles[k], size, 9), color=palette.text)
    if caption:
        fig.text(0.5, 1 - caption_px * 0.5 / height, caption, ha="center", va="center",
                 fontsize=_font_size(caption, width, 11), color=palette.text)
    counter = fig.text(6 / width, 4 / height, "", ha="left", va="bottom", fontsize=8, color=palette.text,
                       family="monospace")

    from tqdm.auto import tqdm

    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.stem}.partial{suffix}")  # ffmpeg picks the container from the suffix
    writer = _GifWriter(tmp, render_fps) if suffix == ".gif" else _Mp4Writer(tmp, render_fps)
    first = motions[0]
    try:
        for i in tqdm(range(n_frames), desc=f"render {out.name}", unit="frame", disable=not progress,
                      leave=False):
            for panel, m, g, c, s, tr in zip(panels, motions, given, centres, schedules, trails):
                t = s[i]
                panel.draw(m.positions[t], g[t], c[t], tr)
            t0 = schedules[0][i]  # 0-based, like mask specs and --start
            counter.set_text(f"frame {t0} of {first.num_frames}  {t0 / first.fps:5.2f} s")
            writer.append(_grab(fig))
        writer.close()
        os.replace(tmp, out)
    except BaseException:
        writer.abort()
        tmp.unlink(missing_ok=True)
        raise
    return Rendered(out, n_frames, render_fps, writer.width, writer.height, truncated)


class _GifWriter:
    """Collects frames as palette images (a byte a pixel) and writes a looping GIF at the end."""

    def __init__(self, path: Path, fps: float):
        self.path, self.fps, self.frames = path, fps, []
        self.width = self.height = 0

    def append(self, rgb: np.ndarray) -> None:
        from PIL import Image

        self.height, self.width = rgb.shape[:2]
        self.frames.append(Image.fromarray(rgb).quantize(colors=128, method=Image.Quantize.FASTOCTREE,
                                                         dither=Image.Dither.NONE))

    def close(self) -> None:
        # GIF delays are whole 1/100 s: alternate rounded delays (30 fps -> 30, 30, 40 ms ...) so that the
        # clip keeps its real duration instead of drifting by the rounding of every frame.
        ends = np.rint(np.arange(1, len(self.frames) + 1) * 100.0 / self.fps) * 10
        delays = np.diff(ends, prepend=0.0).astype(int).tolist()
        self.frames[0].save(self.path, format="GIF", save_all=True, append_images=self.frames[1:],
                            duration=delays, loop=0, optimize=False, disposal=1)
        self.frames = []

    def abort(self) -> None:
        self.frames = []


class _Mp4Writer:
    """Streams frames to the bundled ffmpeg (libx264, yuv420p), so long clips need no frame buffer."""

    def __init__(self, path: Path, fps: float):
        import imageio.v2 as iio

        self.writer = iio.get_writer(path, format="FFMPEG", mode="I", fps=fps, codec="libx264",
                                     pixelformat="yuv420p", quality=8, macro_block_size=2,
                                     ffmpeg_log_level="error")
        self.width = self.height = 0

    def append(self, rgb: np.ndarray) -> None:
        self.height, self.width = rgb.shape[:2]
        self.writer.append_data(rgb)

    def close(self) -> None:
        self.writer.close()

    def abort(self) -> None:
        try:
            self.writer.close()
        except Exception:  # the encoder may already be gone; the partial file is removed by the caller
            pass


# ---------------------------------------------------------------------------------------------- strips
def strip_frames(num_frames: int, every: int | None = None, num_poses: int = 8,
                 synthesised: np.ndarray | None = None) -> np.ndarray:
    """Frame indices of the key poses of a strip: every ``every``-th frame, else ``num_poses`` evenly spaced
    frames from the first to the last (fewer if the clip is shorter). With ``synthesised`` ((T,) bool: frames
    with anything to synthesise), the evenly spaced poses cover those frames and a quarter of their span of
    context on each side, so that a short gap in a long clip is not stepped over."""
    if every is not None:
        if every < 1:
            raise RenderError(f"every must be at least 1, got {every}")
        return np.arange(0, num_frames, every)
    if num_poses < 1:
        raise RenderError(f"num_poses must be at least 1, got {num_poses}")
    first, last = 0, num_frames - 1
    if synthesised is not None and np.any(synthesised):
        where = np.flatnonzero(synthesised)
        margin = max(1, (where[-1] - where[0] + 1) // 4)
        first, last = max(0, where[0] - margin), min(num_frames - 1, where[-1] + margin)
    return np.unique(np.rint(np.linspace(first, last, min(num_poses, last - first + 1))).astype(np.int64))


def render_strip(
    motions: Motion | Sequence[Motion],
    out: str | os.PathLike,
    masks: np.ndarray | Sequence[np.ndarray | None] | None = None,
    every: int | None = None,
    num_poses: int = 8,
    titles: Sequence[str] | None = None,
    caption: str | None = None,
    elev: float = 12.0,
    azim: float = -65.0,
    cell_size: int = 160,
    palette: Palette = Palette(),
    dpi: int = 100,
) -> Rendered:
    """A PNG of key poses laid out in time, one row per motion (the paper's Figure 4: input, sample 1, ...).

    Each cell shows one pose centred on its body with the frame number under it; all cells share one scale.
    Given joints are grey, joints to synthesise coloured. The picture is
    ``columns * cell_size`` wide and ``caption_px + rows * (title_px + cell_size)`` high, with ``title_px`` 20
    when titles are given (else 0), ``caption_px`` 24 with a caption (else 0), and ``columns`` the longest
    row of poses.

    Args:
        motions: one Motion per row (e.g. K samples).
        out: a ``.png`` path.
        masks: one (T, J) bool array per motion, True = given; None = nothing given.
        every: take every ``every``-th frame; otherwise ``num_poses`` evenly spaced frames per row.
        titles: one line above each row.
        cell_size: pixel width and height of one pose.
    Returns:
        `Rendered` whose ``frames`` is the number of columns.
    """
    out = Path(out)
    _check_suffix(out, (".png",))
    motions = _as_list(motions)
    given = _check_masks(motions, masks)
    titles = _check_titles(titles, len(motions))
    if cell_size < 32:
        raise RenderError(f"cell size {cell_size} px is too small (at least 32)")
    rows = [strip_frames(m.num_frames, every, num_poses, synthesised=~g.all(axis=1)) for m, g in zip(motions, given)]
    n_cols = max(len(r) for r in rows)
    if n_cols > MAX_STRIP_POSES:
        raise RenderError(f"a strip of {n_cols} poses is too wide (at most {MAX_STRIP_POSES}); "
                          f"take fewer poses or a larger every")
    title_px = 20 if titles else 0
    caption_px = 24 if caption else 0
    width, height = n_cols * cell_size, caption_px + len(motions) * (title_px + cell_size)
    fig = _new_figure(width, height, dpi)
    scene = _scene_for(motions, follow=True)
    line_width, marker_size = max(1.0, cell_size / 110), max(1.2, cell_size / 100)
    for k, (m, frames) in enumerate(zip(motions, rows)):
        top = caption_px + k * (title_px + cell_size)
        centres, path, drawn = _view_centres(m, follow=True), _body_path(m), _drawn_joints(m)
        if titles:
            fig.text(4 / width, 1 - (top + title_px * 0.5) / height, titles[k], ha="left", va="center",
                     fontsize=_font_size(titles[k], width, 9), color=palette.text)
        for c, t in enumerate(frames):
            rect = (c * cell_size / width, 1 - (top + title_px + cell_size) / height, cell_size / width,
                    cell_size / height)
            _Panel(fig, rect, m.skeleton, scene, palette, elev, azim, line_width, marker_size, drawn).draw(
                m.positions[t], given[k][t], centres[t], path)
            fig.text((c + 0.5) * cell_size / width, 1 - (top + title_px + cell_size - 3) / height,
                     f"frame {t}", ha="center", va="bottom", fontsize=7, color=palette.text)
    if caption:
        fig.text(0.5, 1 - caption_px * 0.5 / height, caption, ha="center", va="center",
                 fontsize=_font_size(caption, width, 10), color=palette.text)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.canvas.draw()
    rgb = np.asarray(fig.canvas.buffer_rgba())[..., :3]
    from PIL import Image

    Image.fromarray(np.ascontiguousarray(rgb)).save(out, format="PNG")
    return Rendered(out, n_cols, None, rgb.shape[1], rgb.shape[0])


def render_grid(samples: Sequence[Motion], out: str | os.PathLike, masks=None, **kwargs) -> Rendered:
    """K samples as rows of key poses (PNG strip) or as a grid of animated panels (GIF/MP4), by suffix.

    A convenience over `render_strip` and `render_animation` (``columns`` defaults to about sqrt(K)); the
    keyword arguments go to whichever is used.
    """
    samples = _as_list(samples)
    if Path(out).suffix.lower() == ".png":
        return render_strip(samples, out, masks=masks, **kwargs)
    kwargs.setdefault("columns", int(np.ceil(np.sqrt(len(samples)))))
    return render_animation(samples, out, masks=masks, **kwargs)


# ---------------------------------------------------------------------------------------------- curves
def plot_curves(
    curves: Mapping[str, Sequence[float] | tuple[Sequence[float], Sequence[float]]],
    out: str | os.PathLike,
    xlabel: str = "step",
    ylabel: str = "value",
    title: str | None = None,
    logy: bool = False,
    size: tuple[int, int] = (640, 400),
    dpi: int = 100,
) -> Rendered:
    """A line plot PNG of named curves (losses over steps, errors over horizons).

    Args:
        curves: name -> y values (plotted against 0, 1, 2, ...) or an ``(x, y)`` pair of equal lengths.
        out: a ``.png`` path.
        logy: logarithmic y axis (needs positive values).
        size: (width, height) in pixels.
    """
    out = Path(out)
    _check_suffix(out, (".png",))
    if not curves:
        raise RenderError("plot_curves needs at least one curve")
    fig = _new_figure(size[0], size[1], dpi)
    ax = fig.add_subplot(1, 1, 1)
    for name, values in curves.items():
        if isinstance(values, tuple) and len(values) == 2:
            x, y = np.asarray(values[0], dtype=np.float64), np.asarray(values[1], dtype=np.float64)
        else:
            y = np.asarray(values, dtype=np.float64)
            x = np.arange(len(y), dtype=np.float64)
        if y.ndim != 1 or x.shape != y.shape:
            raise RenderError(f"curve {name!r}: x has shape {x.shape} and y {y.shape}; give 1-D arrays of one length")
        if len(y) == 0:
            raise RenderError(f"curve {name!r} has no points")
        if logy and not (y[np.isfinite(y)] > 0).all():
            raise RenderError(f"curve {name!r} has values <= 0, which a log axis cannot show")
        ax.plot(x, y, label=str(name), marker="o" if len(y) <= 20 else None, ms=3, lw=1.5)
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, format="png", dpi=dpi)
    from PIL import Image

    with Image.open(out) as im:
        w, h = im.size
    return Rendered(out, len(curves), None, w, h)
