"""The model's representation: features, the canonical heading, the base of missing entries, and the map from
the model's series back to positions that the appearance loss is measured on."""

from pathlib import Path

import numpy as np
import pytest
import torch

from motionsynth import losses as L
from motionsynth.datasets import (Representation, WindowDataset, facing_pairs, heading_angles, load_clips,
                                  rotate_about_y, rotate_windows, to_features)
from motionsynth.masks import parse_mask


@pytest.fixture(scope="module")
def cmu(data_root: Path) -> WindowDataset:
    return WindowDataset(load_clips("cmu", "test", data_root), 60.0, 64)


@pytest.fixture(scope="module")
def windows(cmu: WindowDataset) -> np.ndarray:
    return cmu.sample(8, np.random.default_rng(0))[0]


@pytest.fixture(scope="module")
def rep(cmu: WindowDataset, windows: np.ndarray) -> Representation:
    return Representation.fit(windows, cmu.skeleton, cmu.root)


def test_facing_pairs_are_the_hips_and_shoulders(cmu: WindowDataset):
    names = [(cmu.skeleton.joint_names[a], cmu.skeleton.joint_names[b]) for a, b in facing_pairs(cmu.skeleton, cmu.root)]
    assert names == [("lhip", "rhip"), ("lshoulder", "rshoulder")]


def test_canonical_heading_turns_left_minus_right_to_plus_x(rep: Representation, windows: np.ndarray):
    full = np.ones(windows.shape[:3], bool)
    turned, angles = rep.canonical(windows, full)
    assert np.abs(angles).max() > 0.1  # the sampled windows face every way
    (l1, r1), (l2, r2) = rep.facing
    across = turned[:, 0, l1] - turned[:, 0, r1] + turned[:, 0, l2] - turned[:, 0, r2]
    np.testing.assert_allclose(across[:, 2], 0.0, atol=1e-5)
    assert (across[:, 0] > 0).all()
    np.testing.assert_allclose(rep.canonical(turned, full)[1], 0.0, atol=1e-5)  # already canonical
    pivots = windows[:, 0, rep.root].copy()
    pivots[:, 1] = 0.0
    np.testing.assert_allclose(rotate_windows(turned, -angles, pivots), windows, atol=1e-5)


def test_heading_of_a_turned_window_is_the_turn(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    full = np.ones(windows.shape[1:3], bool)[None]
    a0 = heading_angles(windows[:1], full, rep.root, rep.facing)[0]
    turned = rotate_about_y(windows[0], 0.5, rep.root)[None]
    a1 = heading_angles(turned, full, rep.root, rep.facing)[0]
    assert np.angle(np.exp(1j * (a0 - a1))) == pytest.approx(0.5, abs=1e-5)


def test_heading_is_read_from_given_entries_only(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    mask = np.stack([parse_mask("predict:10", 64, cmu.skeleton)] * len(windows))
    scrambled = windows.copy()
    scrambled[:, 10:] = np.nan  # the future is unknown; the heading must not need it
    np.testing.assert_allclose(heading_angles(scrambled, mask, rep.root, rep.facing),
                               heading_angles(windows, np.ones_like(mask), rep.root, rep.facing), atol=1e-6)


@pytest.mark.parametrize("spec", ["predict:10", "inbetween:10:30", "joints:left_arm", "random:0.5:seed=0"])
def test_encode_decode_round_trip(rep: Representation, windows: np.ndarray, cmu: WindowDataset, spec: str):
    """Decoding the encoded ground truth gives the positions back, and the missing entries may be NaN."""
    mask = np.stack([parse_mask(spec, 64, cmu.skeleton)] * len(windows))
    series, base, model_mask = rep.encode(windows, mask, keep_missing=True)
    assert series.shape == base.shape == (len(windows), 3 * cmu.skeleton.num_joints, 64)
    given = np.where(mask[..., None], windows, np.nan)
    np.testing.assert_allclose(rep.decode(series, given, mask), windows, atol=1e-5)
    assert np.isfinite(rep.encode(given, mask)[1]).all()


def test_joints_never_given_start_from_their_mean_offset(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    """(Without the canonical heading; with it the offset also turns with the body, see the next test.)"""
    mask = np.stack([parse_mask("joints:left_arm", 64, cmu.skeleton)] * len(windows))
    _, base, _ = Representation(rep.normalizer, rep.root).encode(windows, mask)
    arm = list(cmu.skeleton.part("left_arm"))
    channels = [3 * j + c for j in arm for c in range(3)]
    assert np.all(base[:, channels] == 0.0)
    others = [k for k in range(base.shape[1]) if k not in channels]
    assert np.abs(base[:, others]).max() > 0.1


def test_series_to_positions_inverts_the_features(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    """The differentiable map of the appearance loss gives the joints' positions relative to the anchor's ground
    point, in metres, for the canonically turned window."""
    full = np.ones(windows.shape[:3], bool)
    series, _, _ = rep.encode(windows, full, keep_missing=True)
    norm = rep.normalizer
    pos = L.series_to_positions(torch.from_numpy(series), torch.from_numpy(norm.mean), torch.from_numpy(norm.scale),
                                rep.root).numpy()
    turned = rep.canonical(windows, full)[0]
    origin = turned[:, 0, rep.root].copy()
    origin[:, 1] = 0.0
    expected = (turned - origin[:, None, None]).reshape(len(windows), 64, -1).transpose(0, 2, 1)
    np.testing.assert_allclose(pos, expected, atol=1e-5)


def test_old_records_keep_their_heading(rep: Representation):
    """A representation saved before the canonical heading existed loads without one (no turn)."""
    d = rep.to_dict()
    assert Representation.from_dict(d).facing == rep.facing
    d.pop("facing")
    assert Representation.from_dict(d).facing == ()


def test_features_are_root_relative(windows: np.ndarray, cmu: WindowDataset):
    f = to_features(windows, cmu.root, 0)
    np.testing.assert_allclose(f[:, :, 1] + windows[:, :, cmu.root], windows[:, :, 1], atol=1e-6)


def test_a_missing_limb_turns_with_the_body(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    """A joint given at no frame starts at its mean offset, turned at each frame by the heading of the given
    hips (relative to the window's canonical heading), so that it follows a body that turns."""
    still = np.repeat(windows[0, :1], 64, axis=0)  # one pose held, then turned a quarter circle over the window
    spin = np.linspace(0.0, np.pi / 2, 64)
    window = np.stack([rotate_about_y(still[t:t + 1], -spin[t], rep.root)[0] for t in range(64)])[None]
    mask = parse_mask("joints:left_arm", 64, cmu.skeleton)[None]
    _, base, _ = rep.encode(window, mask)
    hand = cmu.skeleton.index("lwrist")
    offset = rep.normalizer.denormalize(base[0].T.reshape(64, -1, 3))[:, hand]  # (T, 3) metres from the root
    mean = rep.normalizer.mean[hand]
    turned = np.arctan2(offset[:, 2], offset[:, 0]) - np.arctan2(mean[2], mean[0])
    np.testing.assert_allclose(np.hypot(offset[:, 0], offset[:, 2]), np.hypot(mean[0], mean[2]), rtol=1e-4)
    np.testing.assert_allclose(np.angle(np.exp(1j * (turned - spin))), 0.0, atol=1e-3)
