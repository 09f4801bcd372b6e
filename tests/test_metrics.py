import numpy as np
import pytest

from motionsynth import metrics
from motionsynth.skeleton import Skeleton


def tiny_skeleton() -> Skeleton:
    # root -> hip (0.5 m down) -> foot (0.4 m down) and root -> toe (0.3 m forward); rest lengths 0.5, 0.4, 0.3
    offsets = np.array([[0, 1, 0], [0, -0.5, 0], [0, -0.4, 0], [0.3, 0, 0]], np.float32)
    return Skeleton("tiny", ("root", "hip", "foot", "toe"), (-1, 0, 1, 0), offsets)


# ------------------------------------------------------------------ MPJPE
def test_mpjpe_is_mean_euclidean_error_in_input_units():
    target = np.zeros((2, 5, 4, 3))
    pred = target.copy()
    pred[..., 0], pred[..., 1] = 0.3, 0.4  # every joint 0.5 away
    assert metrics.mpjpe(pred, target) == pytest.approx(0.5)
    pred[:, :, 0] = 0.0  # one joint in four exact: mean 0.375
    assert metrics.mpjpe(pred, target) == pytest.approx(0.375)
    assert metrics.mpjpe(pred * 1000, target * 1000) == pytest.approx(375.0)


def test_mpjpe_mask_selects_scored_entries_and_per_frame_curve():
    target = np.zeros((3, 2, 3))
    pred = np.zeros((3, 2, 3))
    pred[:, 0, 0] = [1.0, 2.0, 3.0]  # joint 0 error grows with t, joint 1 exact
    np.testing.assert_allclose(metrics.mpjpe(pred, target, per_frame=True), [0.5, 1.0, 1.5])
    only_joint0 = np.array([[True, False]] * 3)
    assert metrics.mpjpe(pred, target, mask=only_joint0) == pytest.approx(2.0)
    # missing_mpjpe scores where the task mask is False, i.e. joint 1 here
    assert metrics.missing_mpjpe(pred, target, ~only_joint0) == pytest.approx(2.0)
    assert metrics.missing_mpjpe(pred, target, only_joint0) == pytest.approx(0.0)
    curve = metrics.mpjpe(pred, target, mask=np.array([[True, True], [False, False], [True, False]]), per_frame=True)
    assert curve[0] == pytest.approx(0.5) and np.isnan(curve[1]) and curve[2] == pytest.approx(3.0)


def test_mpjpe_rejects_mismatched_shapes_and_empty_mask():
    with pytest.raises(ValueError, match="same shape"):
        metrics.mpjpe(np.zeros((4, 2, 3)), np.zeros((5, 2, 3)))
    with pytest.raises(ValueError, match="mask of shape"):
        metrics.mpjpe(np.zeros((4, 2, 3)), np.zeros((4, 2, 3)), mask=np.ones((3, 2), bool))
    with pytest.raises(ValueError, match="no entries"):
        metrics.mpjpe(np.zeros((4, 2, 3)), np.zeros((4, 2, 3)), mask=np.zeros((4, 2), bool))


# ------------------------------------------------------------------ DLow
def test_apd_of_known_samples():
    a = np.zeros((2, 1, 3))
    b = a.copy()
    b[0, 0] = [3.0, 4.0, 0.0]  # flattened distance 5
    assert metrics.apd(np.stack([a, b])) == pytest.approx(5.0)
    c = a.copy()
    c[1, 0, 2] = 12.0  # d(a, c) = 12, d(b, c) = 13
    assert metrics.apd(np.stack([a, b, c])) == pytest.approx((5 + 12 + 13) / 3)
    assert metrics.apd(a[None]) == 0.0


def test_ade_fde_take_best_of_k_separately():
    target = np.zeros((4, 1, 3))
    steady = np.zeros((4, 1, 3))
    steady[:, 0, 0] = 1.0  # 1 m off at every frame: ADE 1, FDE 1
    late = np.zeros((4, 1, 3))
    late[-1, 0, 0] = 3.0  # exact until the last frame: ADE 0.75, FDE 3
    samples = np.stack([steady, late])
    assert metrics.ade(samples, target) == pytest.approx(0.75)
    assert metrics.fde(samples, target) == pytest.approx(1.0)


def test_ade_uses_l2_of_flattened_pose_not_per_joint_mean():
    target = np.zeros((1, 2, 3))
    sample = np.zeros((1, 1, 2, 3))
    sample[0, 0, 0, 0], sample[0, 0, 1, 0] = 3.0, 4.0
    assert metrics.ade(sample, target) == pytest.approx(5.0)  # per-joint MPJPE would be 3.5


def test_mmade_mmfde_average_best_of_k_over_similar_futures():
    samples = np.zeros((2, 2, 1, 3))
    samples[1, :, 0, 0] = 2.0
    futures = np.zeros((2, 2, 1, 3))
    futures[0, :, 0, 0] = 0.5  # errors s0 [0.5, 0.5], s1 [1.5, 1.5]: ADE 0.5, FDE 0.5
    futures[1, :, 0, 0] = [1.5, 3.0]  # errors s0 [1.5, 3.0], s1 [0.5, 1.0]: ADE 0.75, FDE 1.0
    assert metrics.mmade(samples, futures) == pytest.approx((0.5 + 0.75) / 2)
    assert metrics.mmfde(samples, futures) == pytest.approx((0.5 + 1.0) / 2)
    with pytest.raises(ValueError, match="non-empty"):
        metrics.mmade(samples, np.zeros((0, 2, 1, 3)))


def test_similar_histories_threshold_is_strict_and_counts_self():
    pool = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.5, 0.0, 0.0], [2.0, 0.0, 0.0]])[:, None, :]
    idx = metrics.similar_histories(pool[:1], pool, threshold=0.5)
    np.testing.assert_array_equal(idx[0], [0, 1])  # 0.5 itself is not < 0.5
    futures = np.arange(4, dtype=float)[:, None, None, None] * np.ones((4, 3, 1, 3))
    mm = metrics.multimodal_futures(pool[[0, 3]], pool, futures, threshold=0.5)
    assert mm[0].shape == (2, 3, 1, 3) and mm[1].shape == (1, 3, 1, 3)
    np.testing.assert_array_equal(mm[1][0], futures[3])


# ------------------------------------------------------------------ LaFAN1
def test_l2p_hand_example_and_mean_cancels():
    target = np.zeros((2, 2, 3))
    pred = target.copy()
    pred[0, 0, 0] = 4.0  # frame 0: one coordinate 4 off, std 2 -> normalised norm 2; frame 1 exact
    std = np.full((2, 3), 2.0)
    assert metrics.l2p(pred, target, np.zeros((2, 3)), std) == pytest.approx(1.0)
    assert metrics.l2p(pred, target, np.full(6, 7.0), std.reshape(6)) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="positive"):
        metrics.l2p(pred, target, np.zeros((2, 3)), np.zeros((2, 3)))


def test_global_position_stats_per_coordinate():
    x = np.zeros((2, 3, 1, 3))
    x[0, :, 0, 1] = 1.0
    x[1, :, 0, 1] = 3.0
    mean, std = metrics.global_position_stats(x)
    np.testing.assert_allclose(mean, [[0, 2, 0]])
    np.testing.assert_allclose(std, [[0, 1, 0]])


def test_npss_zero_for_identical_and_positive_for_different():
    t = np.arange(32) / 32
    target = np.stack([np.sin(2 * np.pi * t), np.cos(2 * np.pi * 3 * t) + 0.5], -1)[None, :, :, None]
    target = np.repeat(target, 3, axis=-1)  # (1, 32, 2, 3)
    assert metrics.npss(target, target) == pytest.approx(0.0, abs=1e-12)
    assert metrics.npss(target * 5.0, target) == pytest.approx(0.0, abs=1e-9)  # spectra are normalised
    faster = np.stack([np.sin(2 * np.pi * 5 * t), np.cos(2 * np.pi * 7 * t) + 0.5], -1)[None, :, :, None]
    assert metrics.npss(np.repeat(faster, 3, axis=-1), target) > 0.1


def test_npss_hand_example():
    # A constant series has all its power at frequency 0, an alternating one all at frequency 2 of 4:
    # normalised CDFs [1,1,1,1] and [0,0,1,1] differ by 1 at two bins -> EMD 2.
    target = np.ones((1, 4, 1, 1))
    pred = np.array([1.0, -1.0, 1.0, -1.0]).reshape(1, 4, 1, 1)
    assert metrics.npss(pred, target) == pytest.approx(2.0)
    with pytest.raises(ValueError, match="zero power"):
        metrics.npss(pred, np.zeros_like(pred))


# ------------------------------------------------------------------ ACTOR
def test_frechet_distance_self_and_shift():
    rng = np.random.default_rng(0)
    a = rng.normal(size=(400, 6))
    assert metrics.frechet_distance(a, a) == pytest.approx(0.0, abs=1e-6)
    delta = np.array([1.0, -2.0, 0.5, 0.0, 0.0, 3.0])
    assert metrics.frechet_distance(a, a + delta) == pytest.approx(delta @ delta, rel=1e-6)
    with pytest.raises(ValueError, match="same F"):
        metrics.frechet_distance(a, a[:, :3])


def test_recognition_accuracy_from_logits_or_labels():
    logits = np.array([[2.0, 0.1], [0.0, 1.0], [3.0, 0.0], [0.0, 5.0]])
    labels = np.array([0, 1, 1, 1])
    assert metrics.recognition_accuracy(logits, labels) == pytest.approx(0.75)
    assert metrics.recognition_accuracy(np.array([0, 1, 1, 1]), labels) == 1.0
    with pytest.raises(ValueError):
        metrics.recognition_accuracy(logits, labels[:3])


def test_diversity_and_multimodality_expected_values():
    # Two points 5 apart: a random pair differs with probability 1/2, so the mean distance tends to 2.5.
    feats = np.array([[0.0, 0.0], [3.0, 4.0]])
    assert metrics.diversity(feats, pairs=20000, rng=1) == pytest.approx(2.5, abs=0.1)
    assert metrics.diversity(np.ones((10, 4)), rng=0) == 0.0
    # Class 0 holds two identical vectors (pair distance 0), class 1 the two points 5 apart (mean 2.5).
    feats = np.array([[1.0, 1.0], [1.0, 1.0], [0.0, 0.0], [3.0, 4.0]])
    labels = np.array([0, 0, 1, 1])
    assert metrics.multimodality(feats, labels, pairs=20000, rng=2) == pytest.approx(1.25, abs=0.05)
    assert metrics.multimodality(feats, labels, rng=3) == metrics.multimodality(feats, labels, rng=3)


# ------------------------------------------------------------------ plausibility
def test_bone_length_violation():
    sk = tiny_skeleton()
    rest = np.repeat(sk.rest_positions()[None], 5, axis=0)
    err = metrics.bone_length_violation(rest, sk)
    assert err.mean == pytest.approx(0.0, abs=1e-6) and err.max == pytest.approx(0.0, abs=1e-6)
    stretched = rest.copy()
    stretched[2, 2, 1] -= 0.1  # foot 0.1 m further from the hip in one frame of five
    err = metrics.bone_length_violation(stretched, sk)
    assert err.max == pytest.approx(0.1, abs=1e-6)
    assert err.mean == pytest.approx(0.1 / (5 * 3), abs=1e-6)
    err = metrics.bone_length_violation(stretched, sk.parents, rest_lengths=np.array([0, 0.5, 0.4, 0.3]))
    assert err.max == pytest.approx(0.1, abs=1e-6)


def test_foot_skating_still_sliding_and_lifted():
    sk = tiny_skeleton()
    T, fps = 10, 30.0
    x = np.repeat(sk.rest_positions()[None].astype(np.float64), T, axis=0)  # foot at y=0.1, toe at y=1
    assert metrics.foot_skating(x, sk, fps, ["foot"]) == 0.0
    sliding = x.copy()
    sliding[:, 2, 0] += 0.01 * np.arange(T)  # 1 cm a frame along x on the ground: 0.3 m/s
    sliding[:, 2, 1] += 0.01 * (np.arange(T) % 2)  # a 1 cm wobble stays within the contact band
    assert metrics.foot_skating(sliding, sk, fps, ["foot"]) == pytest.approx(0.3)
    # The toe flies 0.9 m above the foot and moves fast: never in contact, so it adds nothing.
    sliding[:, 3, 2] += 0.5 * np.arange(T)
    assert metrics.foot_skating(sliding, sk, fps, ["foot", 3]) == pytest.approx(0.3)
    with pytest.raises(Exception, match="no joint"):
        metrics.foot_skating(sliding, sk, fps, ["heel"])
