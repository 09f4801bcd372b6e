import numpy as np
import pytest

from motionsynth import baselines, metrics

BASELINES = [baselines.zero_velocity, baselines.constant_velocity, baselines.linear_interpolation]


def straight_walk(T: int = 20, v: float = 0.02) -> np.ndarray:
    """(T, 3, 3) float32: a rigid three-joint body whose root moves v metres a frame along x."""
    body = np.array([[0.0, 1.0, 0.0], [0.1, 0.5, 0.0], [-0.1, 0.0, 0.2]], np.float32)
    root = np.zeros((T, 1, 3), np.float32)
    root[:, 0, 0] = v * np.arange(T)
    return body[None] + root


def predict_mask(T: int, J: int, n: int) -> np.ndarray:
    m = np.zeros((T, J), bool)
    m[:n] = True
    return m


def test_zero_velocity_error_at_horizon_h_is_h_times_v():
    T, n, v = 20, 5, 0.02
    x = straight_walk(T, v)
    out = baselines.zero_velocity(x, predict_mask(T, 3, n))
    curve = metrics.mpjpe(out, x, per_frame=True)
    np.testing.assert_allclose(curve[:n], 0.0)
    np.testing.assert_allclose(curve[n:], v * np.arange(1, T - n + 1), rtol=1e-5, atol=1e-6)


def test_zero_velocity_holds_first_given_value_backwards():
    x = straight_walk(10)
    mask = np.zeros((10, 3), bool)
    mask[6:] = True  # the past is missing: hold frame 6
    out = baselines.zero_velocity(x, mask)
    np.testing.assert_array_equal(out[:6], np.repeat(x[6:7], 6, axis=0))


def test_constant_velocity_is_exact_on_a_straight_walk_both_directions():
    T = 20
    x = straight_walk(T)
    out = baselines.constant_velocity(x, predict_mask(T, 3, 4))
    np.testing.assert_allclose(out, x, atol=1e-5)
    backward = np.zeros((T, 3), bool)
    backward[-4:] = True
    np.testing.assert_allclose(baselines.constant_velocity(x, backward), x, atol=1e-5)
    # given frames 2 apart: velocity is their difference over the gap
    sparse = np.zeros((T, 3), bool)
    sparse[[0, 2]] = True
    np.testing.assert_allclose(baselines.constant_velocity(x, sparse)[2:], x[2:], atol=1e-5)
    # one given frame before a gap, two after it: extrapolate backwards from the two
    gap = np.zeros((T, 3), bool)
    gap[[2, 8, 10]] = True
    np.testing.assert_allclose(baselines.constant_velocity(x, gap)[3:8], x[3:8], atol=1e-5)


def test_constant_velocity_holds_a_single_given_frame():
    x = straight_walk(6)
    mask = np.zeros((6, 3), bool)
    mask[2] = True
    np.testing.assert_array_equal(baselines.constant_velocity(x, mask), np.repeat(x[2:3], 6, axis=0))


def test_linear_interpolation_exact_on_linear_motion_and_holds_ends():
    T = 30
    x = straight_walk(T, 0.05)
    x[:, 1, 1] += 0.01 * np.arange(T)  # a second joint moving on its own line
    mask = np.zeros((T, 3), bool)
    mask[:10, :2] = True
    mask[25, :2] = True  # joints 0, 1: context, gap, target frame (in-betweening)
    mask[[3, 17], 2] = True  # joint 2: two other keys (spatial completion)
    out = baselines.linear_interpolation(x, mask)
    np.testing.assert_allclose(out[:26, :2], x[:26, :2], atol=1e-5)
    np.testing.assert_allclose(out[3:18, 2], x[3:18, 2], atol=1e-5)
    np.testing.assert_array_equal(out[26:, 0], np.repeat(x[25:26, 0], 4, axis=0))  # held after the last key
    np.testing.assert_array_equal(out[:3, 2], np.repeat(x[3:4, 2], 3, axis=0))  # held before the first key


def test_linear_interpolation_hand_values():
    x = np.zeros((5, 1, 3))
    x[0, 0] = [0.0, 0.0, 0.0]
    x[4, 0] = [4.0, -8.0, 2.0]
    mask = np.array([[True], [False], [False], [False], [True]])
    out = baselines.linear_interpolation(x, mask)
    np.testing.assert_allclose(out[:, 0], np.outer(np.arange(5) / 4, [4.0, -8.0, 2.0]))


@pytest.mark.parametrize("fn", BASELINES + ["nn"])
def test_given_entries_unchanged_missing_never_read_batch_and_dtype(fn):
    rng = np.random.default_rng(0)
    x = rng.normal(size=(3, 12, 4, 3)).astype(np.float32)
    mask = rng.random((3, 12, 4)) < 0.5
    mask[:, 0] = True  # every joint given somewhere
    poisoned = np.where(mask[..., None], x, np.nan).astype(np.float32)
    if fn == "nn":
        windows = rng.normal(size=(7, 12, 4, 3))
        run = lambda a, m: baselines.nearest_neighbour(a, m, windows, chunk=3)  # noqa: E731
    else:
        run = fn
    out = run(poisoned, mask)
    assert out.shape == x.shape and out.dtype == np.float32
    assert np.isfinite(out).all()
    np.testing.assert_array_equal(out[mask], x[mask])  # exact, bit for bit
    np.testing.assert_array_equal(out, run(x, mask))  # what the missing entries held does not matter
    # one item alone gives the same as inside the batch; a (T, J) mask applies to every item
    np.testing.assert_array_equal(run(x[1], mask[1]), out[1])
    shared = run(x, mask[0])
    np.testing.assert_array_equal(shared[2], run(x[2], mask[0]))


@pytest.mark.parametrize("fn", BASELINES)
def test_reject_bad_masks_clearly(fn):
    x = np.zeros((8, 4, 3))
    with pytest.raises(ValueError, match=r"mask shape \(8, 5\) does not match motion shape \(8, 4, 3\)"):
        fn(x, np.ones((8, 5), bool))
    with pytest.raises(ValueError, match="mask shape"):
        fn(np.zeros((2, 8, 4, 3)), np.ones((3, 8, 4), bool))
    with pytest.raises(ValueError, match="no entry"):
        fn(x, np.zeros((8, 4), bool))
    with pytest.raises(ValueError, match="boolean"):
        fn(x, np.full((8, 4), 2))
    bad = x.copy()
    bad[5, 2, 0] = np.nan
    with pytest.raises(ValueError, match="frame 5, joint 2"):
        fn(bad, np.ones((8, 4), bool))


def test_joint_never_given_goes_to_centroid_of_the_others():
    x = straight_walk(6)
    mask = np.ones((6, 3), bool)
    mask[:, 2] = False  # joint 2 missing throughout
    out = baselines.linear_interpolation(x, mask)
    np.testing.assert_allclose(out[:, 2], x[:, :2].mean(axis=1), atol=1e-6)


def test_nearest_neighbour_picks_window_closest_on_given_entries():
    T, J = 6, 2
    windows = np.zeros((5, T, J, 3))
    for n in range(5):
        windows[n, :, 0, 0] = n  # window n has joint 0 at x = n ...
        windows[n, :, 1, 1] = 10 * n  # ... and a distinctive joint 1
    x = np.zeros((T, J, 3))
    x[:, 0, 0] = 2.9
    mask = np.zeros((T, J), bool)
    mask[:, 0] = True  # only joint 0 given: window 3 is closest
    assert baselines.nearest_window_indices(x, mask, windows, chunk=2).tolist() == [3]
    out = baselines.nearest_neighbour(x, mask, windows, chunk=2)
    np.testing.assert_array_equal(out[:, 0], x[:, 0])
    np.testing.assert_array_equal(out[:, 1], windows[3, :, 1])
    with pytest.raises(ValueError, match="train_windows must have shape"):
        baselines.nearest_neighbour(x, mask, windows[:, :4])


def test_mean_offset_hangs_a_never_given_arm_at_its_mean_bone_lengths(data_root):
    """On real CMU windows with the left arm missing throughout: given entries come back unchanged, and every
    arm joint sits at its mean offset's length from its parent (the offsets are only turned)."""
    import motionsynth
    from motionsynth import formats
    from motionsynth.baselines import mean_offset
    from motionsynth.masks import parse_mask

    synth = motionsynth.load("cmu")
    clip = formats.load(data_root / "cmu_mocap" / "test" / "walking" / "walking_1.txt").resample(synth.fps)
    x = np.stack([clip.positions[s:s + 64] for s in (0, 100)])
    mask = parse_mask("joints:left_arm", 64, synth.skeleton)
    out = mean_offset(x, mask, synth.representation)
    assert out.shape == x.shape and out.dtype == x.dtype
    np.testing.assert_array_equal(out[:, mask], x[:, mask])
    rep, parents = synth.representation, synth.skeleton.parents
    for j in synth.skeleton.part("left_arm"):
        p = parents[j]
        expected = np.linalg.norm(rep.normalizer.mean[j] - (rep.normalizer.mean[p] if p != rep.root else 0.0))
        bone = np.linalg.norm(out[:, :, j] - out[:, :, p], axis=-1)
        np.testing.assert_allclose(bone, expected, atol=2e-3)
