import imageio.v3 as iio
import numpy as np
import pytest
from PIL import Image

from motionsynth.formats.expmap import CMU_SKELETON
from motionsynth.motion import Motion
from motionsynth.skeleton import Skeleton
from motionsynth.render import (Palette, RenderError, _drawn_joints, _to_plot, frame_schedule, joint_sides, plot_curves,
                                render_animation, render_grid, render_strip, strip_frames)

SIZE = 64  # small panels keep these tests fast


def walking_in_place(frames: int = 12, fps: float = 30.0, speed: float = 1.0) -> Motion:
    """The CMU rest pose (arms out, facing +z, left at +x) gliding forward along +z at ``speed`` m/s."""
    rest = CMU_SKELETON.rest_positions()
    pos = np.repeat(rest[None], frames, axis=0)
    pos[:, :, 2] += speed * np.arange(frames)[:, None] / fps
    pos[:, :, 1] -= rest[:, 1].min()  # feet on the floor
    return Motion(pos, CMU_SKELETON, fps)


def colour_masks(rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) bool of clearly red and clearly blue pixels (the left and right synthesis colours)."""
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    red = (r > 150) & (g < 100) & (b < 100)
    blue = (b > 150) & (r < 100) & (g < 150)
    return red, blue


def gif_frames(path) -> np.ndarray:
    frames = iio.imread(path, index=None)
    return frames[..., :3]


# ---------------------------------------------------------------------------------------------- colours
def test_cmu_sides_follow_joint_names():
    sides = joint_sides(CMU_SKELETON)
    names = CMU_SKELETON.joint_names
    assert all(names[j].startswith("l") for j in np.flatnonzero(sides == 1))
    assert all(names[j].startswith("r") for j in np.flatnonzero(sides == 2))
    for name, side in [("lhip", 1), ("lknee", 1), ("lshoulder", 1), ("lhand", 1), ("rhip", 2), ("rankle", 2),
                       ("relbow", 2), ("hips", 0), ("spine", 0), ("head_site", 0), ("lowerback_dup", 0)]:
        assert sides[CMU_SKELETON.index(name)] == side, name


def test_plot_axes_are_a_rotation_with_height_up():
    """Y-up data -> Z-up plot by a proper rotation (det +1): a mirror would swap left and right on screen."""
    basis = _to_plot(np.eye(3))  # rows: where data x, y, z go
    assert np.allclose(basis @ basis.T, np.eye(3)) and np.isclose(np.linalg.det(basis), 1.0)
    assert basis[1].tolist() == [0, 0, 1]  # data up is plot up


# ---------------------------------------------------------------------------------------------- timing
def test_frame_schedule_real_time():
    assert frame_schedule(25, 120, 30).tolist() == [0, 4, 8, 12, 16, 20, 24]
    assert frame_schedule(10, 30, 30).tolist() == list(range(10))
    # 50 -> 30 Hz: nearest frames at t = 0, 1/30, 2/30, 3/30 s (frame 5 is at 0.1 s)
    assert frame_schedule(6, 50, 30).tolist() == [0, 2, 3, 5]


def test_strip_frames():
    assert strip_frames(100, num_poses=5).tolist() == [0, 25, 50, 74, 99]
    assert strip_frames(10, every=4).tolist() == [0, 4, 8]
    assert strip_frames(3, num_poses=8).tolist() == [0, 1, 2]
    gap = np.zeros(410, bool)
    gap[20:50] = True  # a 30-frame gap in a long clip: the poses cover it and 7 frames each side
    assert strip_frames(410, num_poses=5, synthesised=gap).tolist() == [13, 24, 34, 45, 56]
    assert strip_frames(100, num_poses=5, synthesised=np.zeros(100, bool)).tolist() == [0, 25, 50, 74, 99]
    with pytest.raises(RenderError, match="every"):
        strip_frames(10, every=0)


# ---------------------------------------------------------------------------------------------- animations
def test_gif_frames_size_and_loop(tmp_path):
    m = walking_in_place(frames=10)
    out = tmp_path / "two.gif"
    r = render_animation([m, m], out, titles=["input", "sample 1"], size=SIZE, progress=False)
    assert r.path == out and out.exists() and r.frames == 10 and r.fps == 30
    frames = gif_frames(out)
    assert frames.shape[0] == 10
    assert frames.shape[1:3] == (SIZE + 22 + 20, 2 * SIZE)  # panel + title line + frame counter
    assert (r.height, r.width) == frames.shape[1:3]
    with Image.open(out) as im:
        assert im.info["loop"] == 0  # forever
    assert not list(tmp_path.glob(".*partial*"))


def test_fast_motion_is_subsampled_and_capped(tmp_path):
    m = walking_in_place(frames=25, fps=120)  # 0.2 s
    r = render_animation(m, tmp_path / "a.gif", size=SIZE, progress=False)
    assert r.frames == 7 and r.fps == 30 and gif_frames(r.path).shape[0] == 7
    with Image.open(r.path) as im:  # real-time playback: 7 frames of ~33 ms
        total = 0
        for i in range(im.n_frames):
            im.seek(i)
            total += im.info["duration"]
    assert abs(total - 7 * 1000 / 30) <= 10
    r = render_animation(m, tmp_path / "b.gif", size=SIZE, fps=120, max_frames=5, progress=False)
    assert r.frames == 5 and r.truncated and gif_frames(r.path).shape[0] == 5


def test_mp4_readable_with_expected_frames(tmp_path):
    m = walking_in_place(frames=9)
    out = tmp_path / "clip.mp4"
    r = render_animation(m, out, size=65, caption="odd sizes are made even", progress=False)
    frames = iio.imread(out, plugin="FFMPEG")
    assert frames.shape[0] == 9
    h, w = frames.shape[1:3]
    assert (h, w) == (r.height, r.width) and h % 2 == 0 and w % 2 == 0
    meta = iio.immeta(out, plugin="FFMPEG")
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p")


def test_given_grey_missing_coloured(tmp_path):
    m = walking_in_place(frames=8)
    mask = np.ones((8, m.num_joints), bool)
    mask[4:] = False  # frames 4-7 to synthesise
    frames = gif_frames(render_animation(m, tmp_path / "m.gif", masks=[mask], size=SIZE, progress=False).path)
    for t in range(4):
        red, blue = colour_masks(frames[t])
        assert red.sum() == 0 and blue.sum() == 0, t
        grey = (np.ptp(frames[t].astype(int), axis=-1) < 12) & (frames[t].max(-1) < 200)
        assert grey.sum() > 50  # the skeleton is there, in grey
    for t in range(4, 8):
        red, blue = colour_masks(frames[t])
        assert red.sum() > 20 and blue.sum() > 20, t


def test_side_colours_and_handedness(tmp_path):
    """Only the left limbs missing -> red only; only the right -> blue only; seen from the front (character
    facing the camera) the left side is on the image's right, so the plot is not mirrored."""
    m = walking_in_place(frames=2, speed=0.0)
    sk = m.skeleton
    left = np.ones((2, sk.num_joints), bool)
    left[:, list(sk.part("left_arm") + sk.part("left_leg"))] = False
    right = np.ones((2, sk.num_joints), bool)
    right[:, list(sk.part("right_arm") + sk.part("right_leg"))] = False
    front = dict(elev=0.0, azim=-90.0, size=96, progress=False)  # camera on the +z side looking back at -z
    fl = gif_frames(render_animation(m, tmp_path / "l.gif", masks=[left], **front).path)[0]
    fr = gif_frames(render_animation(m, tmp_path / "r.gif", masks=[right], **front).path)[0]
    red_l, blue_l = colour_masks(fl)
    red_r, blue_r = colour_masks(fr)
    assert red_l.sum() > 20 and blue_l.sum() == 0
    assert blue_r.sum() > 20 and red_r.sum() == 0
    fa = gif_frames(render_animation(m, tmp_path / "a.gif", **front).path)[0]
    red, blue = colour_masks(fa)
    assert np.nonzero(red)[1].mean() > fa.shape[1] / 2 > np.nonzero(blue)[1].mean()


def test_palette_is_used(tmp_path):
    m = walking_in_place(frames=2)
    green = Palette(left="#00c000", right="#00c000", centre="#00c000")
    f = gif_frames(render_animation(m, tmp_path / "g.gif", palette=green, size=SIZE, progress=False).path)[0]
    red, blue = colour_masks(f)
    assert red.sum() == 0 and blue.sum() == 0
    assert ((f[..., 1] > 150) & (f[..., 0] < 80) & (f[..., 2] < 80)).sum() > 20


def test_grid_of_samples_and_unequal_lengths(tmp_path):
    short, long = walking_in_place(frames=4), walking_in_place(frames=7)
    r = render_grid([short, long, long, short], tmp_path / "g.gif", size=SIZE, progress=False)
    frames = gif_frames(r.path)
    assert frames.shape[0] == 7  # the longest; the short ones hold their last pose
    assert frames.shape[1:3] == (2 * SIZE + 20, 2 * SIZE)  # 2 x 2 panels


def test_animation_input_errors(tmp_path):
    m = walking_in_place(frames=4)
    with pytest.raises(RenderError, match="suffix '.avi'"):
        render_animation(m, tmp_path / "x.avi", progress=False)
    with pytest.raises(RenderError, match=r"mask 0 has shape \(3, 38\)"):
        render_animation(m, tmp_path / "x.gif", masks=[np.ones((3, 38), bool)], progress=False)
    with pytest.raises(RenderError, match="2 masks for 1 motions"):
        render_animation(m, tmp_path / "x.gif", masks=[None, None], progress=False)
    with pytest.raises(RenderError, match="titles"):
        render_animation([m, m], tmp_path / "x.gif", titles=["one"], progress=False)
    with pytest.raises(RenderError, match="no motions"):
        render_animation([], tmp_path / "x.gif", progress=False)
    assert not list(tmp_path.iterdir())


def test_root_left_at_the_origin_is_not_drawn(tmp_path):
    """Bandai-Namco BVH files have a root on the floor at the origin while the hips walk away; its stretching
    'bone' is not drawn and does not widen the view, so the figure keeps its size."""
    walk = walking_in_place(frames=30, speed=2.0)
    sk = walk.skeleton
    anchored = Skeleton("anchored", ("anchor",) + sk.joint_names, (-1,) + tuple(p + 1 for p in sk.parents),
                        np.vstack([np.zeros((1, 3)), sk.offsets]), {k: tuple(j + 1 for j in v) for k, v in
                                                                    sk.parts.items()})
    pos = np.concatenate([np.zeros((30, 1, 3), np.float32), walk.positions], axis=1)
    moving = Motion(pos, anchored, walk.fps)
    assert _drawn_joints(moving).tolist() == [False] + [True] * sk.num_joints
    assert _drawn_joints(walk).all()
    kw = dict(size=96, progress=False, follow=True)
    a = gif_frames(render_animation(moving, tmp_path / "a.gif", **kw).path)[-1]
    b = gif_frames(render_animation(walk, tmp_path / "b.gif", **kw).path)[-1]
    assert np.array_equal(a, b)


@pytest.mark.parametrize("name", ["cmu_mocap/test/walking/walking_1.txt",
                                  "bandai_namco_2/data/dataset-2_walk_normal_001.bvh"])
def test_real_walk_upright_and_moving_forward(data_root, tmp_path, name):
    """A second of walking seen from a fixed camera: the figure is taller than wide and crosses the frame."""
    from motionsynth.formats import load

    m = load(data_root / name)
    start = m.num_frames // 3  # in full stride (and past CMU's rest-pose first frame)
    m = m[start:start + int(m.fps)]
    side = dict(elev=5.0, azim=0.0, size=128, fps=10, follow=False, progress=False)  # camera on +x, path across
    frames = gif_frames(render_animation(m, tmp_path / "w.gif", **side).path)
    assert frames.shape[0] == 10  # 1 s at 10 fps
    xs = []
    for f in (frames[0], frames[-1]):
        red, blue = colour_masks(f)
        rows, cols = np.nonzero(red | blue)
        assert np.ptp(rows) > np.ptp(cols) and np.ptp(rows) > 0.4 * f.shape[0]  # upright, filling the panel
        xs.append(cols.mean())
    assert abs(xs[1] - xs[0]) > 0.15 * frames.shape[2]  # ~1.2 m walked across a ~1.8 m view


# ---------------------------------------------------------------------------------------------- strips
def test_strip_layout_and_colours(tmp_path):
    m = walking_in_place(frames=20)
    given = np.ones((20, m.num_joints), bool)
    r = render_strip([m, m], tmp_path / "s.png", masks=[given, None], num_poses=4, titles=["input", "sample"],
                     cell_size=80)
    with Image.open(r.path) as im:
        rgb = np.asarray(im.convert("RGB"))
    assert rgb.shape[:2] == (2 * (20 + 80), 4 * 80) and r.frames == 4
    top, bottom = rgb[:100], rgb[100:]
    assert sum(c.sum() for c in colour_masks(top)) == 0  # the given row is grey
    red, blue = colour_masks(bottom)
    assert red.sum() > 20 and blue.sum() > 20
    for c in range(4):  # a pose in every cell
        assert (bottom[:, c * 80:(c + 1) * 80] < 200).any(axis=-1).sum() > 30

    r = render_strip(m, tmp_path / "e.png", every=5, cell_size=48, caption="every 5th")
    with Image.open(r.path) as im:
        assert im.size == (4 * 48, 24 + 48)
    with pytest.raises(RenderError, match="suffix"):
        render_strip(m, tmp_path / "s.jpg")
    with pytest.raises(RenderError, match="too wide"):
        render_strip(walking_in_place(frames=100), tmp_path / "wide.png", every=1)


# ---------------------------------------------------------------------------------------------- curves
def test_plot_curves(tmp_path):
    r = plot_curves({"train": [3.0, 2.0, 1.5, 1.2], "val": ([0, 2], [3.2, 1.9])}, tmp_path / "loss.png",
                    xlabel="epoch", ylabel="loss", title="training", size=(400, 300), logy=True)
    with Image.open(r.path) as im:
        assert im.size == (400, 300)
        rgb = np.asarray(im.convert("RGB"))
    assert (rgb.min(-1) < 128).sum() > 500  # lines and labels drawn
    with pytest.raises(RenderError, match="'val'"):
        plot_curves({"val": ([0, 1, 2], [1.0, 2.0])}, tmp_path / "bad.png")
    with pytest.raises(RenderError, match="log"):
        plot_curves({"x": [1.0, 0.0]}, tmp_path / "bad.png", logy=True)


# ---------------------------------------------------------------------------------------------- CLI
WALK = "cmu_mocap/test/walking/walking_1.txt"


def test_cli_writes_animation_and_strip(data_root, tmp_path, capsys):
    from motionsynth.cli import main

    out = tmp_path / "walk.gif"
    rc = main(["render", str(data_root / WALK), "--out", str(out), "--start", "1", "--frames", "16",
               "--size", "64", "--mask", "predict:8", "--quiet"])
    printed = capsys.readouterr().out
    assert rc == 0 and out.exists()
    assert str(out) in printed and "4 frames at 30 fps from 16 frames at 120 fps" in printed
    frames = gif_frames(out)
    assert frames.shape[0] == 4
    red, blue = colour_masks(frames[0])  # frame 0 is given (grey), frame 12 (shown 4th) is to synthesise
    assert red.sum() == 0 and blue.sum() == 0
    red, blue = colour_masks(frames[3])
    assert red.sum() > 0 and blue.sum() > 0

    png = tmp_path / "walk.png"
    assert main(["render", str(data_root / WALK), "--out", str(png), "--frames", "30", "--poses", "3"]) == 0
    assert "3 poses of 30 frames" in capsys.readouterr().out
    with Image.open(png) as im:
        assert im.size == (3 * 160, 24 + 160)  # three cells under the caption line


def test_cli_errors_are_one_line(data_root, tmp_path, capsys):
    from motionsynth.cli import main

    walk = str(data_root / WALK)
    assert main(["render", walk, "--out", str(tmp_path / "w.avi")]) == 2
    err = capsys.readouterr().err
    assert "motionsynth render: error:" in err and "'.avi'" in err and ".gif" in err
    assert main(["render", walk, "--out", str(tmp_path / "w.gif"), "--mask", "bogus:3", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "motionsynth render: error:" in err and "bogus" in err and "Traceback" not in err
    assert main(["render", walk, "--out", str(tmp_path / "w.gif"), "--start", "5000"]) == 2
    assert "--start 5000" in capsys.readouterr().err
    assert main(["render", str(tmp_path / "missing.txt"), "--out", str(tmp_path / "w.gif")]) == 2
    assert "missing.txt" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
