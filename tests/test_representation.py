"""The model's representation: features, the canonical heading, the base of missing entries, and the map from
the model's series back to positions that the appearance loss is measured on."""

import tempfile
from pathlib import Path

import numpy as np
import pytest
import torch

from motionsynth import losses as L
from motionsynth.datasets import WindowDataset, load_clips
from motionsynth.masks import parse_mask
from motionsynth.geometry import heading_angles, rotate_about_y, rotate_windows
from motionsynth.representation import Normalizer, Representation, facing_pairs, interpolate_in_time, to_features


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


def test_a_missing_limb_hangs_from_its_given_parent(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    """With ``attached_limbs`` a never-given joint starts at the given parent's position plus the mean
    parent-to-joint offset, chained down a missing limb; so when the body leans, the base of a missing arm
    moves with the given shoulder instead of staying where an upright body would hold it."""
    sk = cmu.skeleton
    attached = Representation(rep.normalizer, rep.root, rep.facing, tuple(sk.parents))
    arm = [j for j in sk.part("left_arm") if sk.parents[j] not in sk.part("left_arm")]
    lean = windows.copy()
    upper = [j for j in range(sk.num_joints) if sk.rest_positions()[j, 1] > sk.rest_positions()[rep.root, 1] + 0.1]
    lean[:, :, upper] += np.array([0.3, -0.2, 0.0], np.float32)  # the upper body moved forward and down
    mask = np.stack([parse_mask("joints:left_arm", 64, sk)] * len(lean))
    decode = lambda r: r.decode(r.encode(lean, mask)[1], lean, mask)
    top = arm[0]  # the first missing joint of the arm: its parent is given
    parent = sk.parents[top]
    for r, follows in ((attached, True), (rep, False)):
        placed = decode(r)
        gap = placed[:, :, top] - placed[:, :, parent]
        upright = np.linalg.norm(gap - (windows[:, :, top] - windows[:, :, parent]), axis=-1).mean()
        assert (upright < 0.15) == follows, upright  # from the moved shoulder: about the arm's usual offset
    # Chained: every missing joint of the arm sits at its parent plus the mean offset between the two.
    placed = decode(attached)
    for j in sk.part("left_arm"):
        p = sk.parents[j]
        if p in sk.part("left_arm"):
            length = np.linalg.norm(placed[:, :, j] - placed[:, :, p], axis=-1)
            mean_length = np.linalg.norm(rep.normalizer.mean[j] - rep.normalizer.mean[p])
            # (shorter at the few frames where the base reaches the clip at +-1.5 normalised units)
            assert np.mean(np.abs(length - mean_length) <= 1e-3 * mean_length + 1e-5) > 0.95


def test_attached_limbs_change_only_never_given_joints(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    attached = Representation(rep.normalizer, rep.root, rep.facing, tuple(cmu.skeleton.parents))
    for spec in ("predict:10", "inbetween:10:30", "random:0.5:seed=0", "full"):
        mask = np.stack([parse_mask(spec, 64, cmu.skeleton)] * len(windows))
        np.testing.assert_array_equal(attached.encode(windows, mask)[1], rep.encode(windows, mask)[1])
    mask = np.stack([parse_mask("joints:left_arm", 64, cmu.skeleton)] * len(windows))
    arm = [3 * j + c for j in cmu.skeleton.part("left_arm") for c in range(3)]
    others = [k for k in range(3 * cmu.skeleton.num_joints) if k not in arm]
    ours, theirs = attached.encode(windows, mask)[1], rep.encode(windows, mask)[1]
    np.testing.assert_array_equal(ours[:, others], theirs[:, others])
    assert np.abs(ours[:, arm] - theirs[:, arm]).max() > 0.05  # the never-given arm: from the shoulder now
    d = attached.to_dict()
    assert Representation.from_dict(d).parents == tuple(cmu.skeleton.parents)
    d.pop("parents")
    assert Representation.from_dict(d).parents == ()  # records written before it: offsets from the root


def test_a_joint_missing_after_its_last_given_frame_travels_with_the_root(rep: Representation, cmu: WindowDataset):
    """Outside its given frames a joint keeps its offset to the root, which may be known there, instead of its
    position: a hand last seen at frame 20 of a body that walks on 4 mm a frame stays at the body's side."""
    J = cmu.skeleton.num_joints
    pose = cmu.sample(1, np.random.default_rng(3), rotate=False)[0][0, 0]  # one (J, 3) pose
    walk = np.stack([pose + np.array([0.004 * t, 0.0, 0.0], np.float32) for t in range(64)])[None]
    hand = cmu.skeleton.index("lwrist")
    mask = np.ones((1, 64, J), bool)
    mask[0, 21:, hand] = False  # given up to frame 20
    mask[0, :5, hand] = False  # and from frame 5
    # No heading turn, and a wide normalisation, so that no feature reaches the base's clip at +-1.5.
    plain = Representation(Normalizer(rep.normalizer.mean, rep.normalizer.scale * 10), rep.root)
    _, base, _ = plain.encode(walk, mask)
    placed = plain.decode(base, walk, mask)[0]
    np.testing.assert_allclose(placed[:, hand], walk[0, :, hand], atol=1e-5)  # the walk's own hand
    # Linear interpolation of the position alone would have held it at frame 20's (and frame 5's) place.
    held = walk[0, 20, hand]
    assert np.linalg.norm(placed[63, hand] - held) > 0.15


def test_the_limb_turn_also_reads_half_pairs(rep: Representation, windows: np.ndarray, cmu: WindowDataset):
    """With parents, a missing left arm and right leg (no whole hip or shoulder pair) still turn with the body:
    the heading comes from the left hip and the pelvis, the thorax and the right shoulder."""
    sk = cmu.skeleton
    attached = Representation(rep.normalizer, rep.root, rep.facing, tuple(sk.parents))
    names = [(sk.joint_names[a], sk.joint_names[b]) for a, b in attached._turn_pairs()]
    assert names == [("lhip", "rhip"), ("lshoulder", "rshoulder"), ("lhip", "hips"), ("hips", "rhip"),
                     ("lshoulder", "thorax"), ("thorax", "rshoulder")]
    still = np.repeat(windows[0, :1], 64, axis=0)
    window = rotate_about_y(still, -np.pi / 2, rep.root)[None]  # the whole window turned a quarter
    mask = parse_mask("joints:left_arm,right_leg", 64, sk)[None]
    placed = [r.decode(r.encode(window, mask)[1], window, mask)[0] for r in (attached, rep)]
    shoulder, thorax = sk.index("lshoulder"), sk.index("thorax")  # the shoulder sits to the side of the thorax
    truth = window[0, :, shoulder] - window[0, :, thorax]
    errors = [np.linalg.norm((p[:, shoulder] - p[:, thorax]) - truth, axis=-1).mean() for p in placed]
    assert errors[0] < 0.5 * errors[1] and errors[1] > 0.12, errors  # not turned: on the canonical side


def test_interpolate_in_time_is_linear_between_given_frames_and_holds_the_ends():
    x = np.zeros((1, 6, 2, 3))
    x[0, 1, 0] = [1.0, 2.0, 3.0]
    x[0, 4, 0] = [4.0, 8.0, 0.0]
    x[0, :, 1] = np.arange(6)[:, None]
    mask = np.zeros((1, 6, 2), bool)
    mask[0, [1, 4], 0] = True
    mask[0, 2, 1] = True
    out = interpolate_in_time(x, mask)
    # joint 0: held before frame 1 and after frame 4; a third and two thirds of the way at frames 2 and 3
    np.testing.assert_allclose(out[0, :, 0], [[1, 2, 3], [1, 2, 3], [2, 4, 2], [3, 6, 1], [4, 8, 0], [4, 8, 0]])
    np.testing.assert_allclose(out[0, :, 1], np.full((6, 3), 2.0))  # one given frame: held everywhere
    assert out.dtype == np.float64


def test_hold_bone_lengths_moves_only_synthesised_joints_to_their_lengths():
    from motionsynth.bones import bone_lengths_of, hold_bone_lengths

    parents = [-1, 0, 1, 2]  # a chain: root, a, b, tip; bones of 1 m
    rest = np.array([0.0, 1.0, 1.0, 1.0])
    rng = np.random.default_rng(0)
    x = np.array([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0], [1.0, 2.0, 0.0]])[None].repeat(5, 0)  # bent
    noisy = x + rng.normal(0, 0.2, x.shape)
    mask = np.zeros((5, 4), bool)
    mask[:, 0] = True
    mask[:, 3] = True  # root and tip given, the middle synthesised
    noisy[mask] = x[mask]
    lengths = bone_lengths_of(x, mask, parents, rest)
    np.testing.assert_allclose(lengths, [0.0, 1.0, 1.0, 1.0])  # no bone has both ends given: the rest lengths
    out = hold_bone_lengths(noisy, mask, parents, lengths)
    np.testing.assert_array_equal(out[mask], noisy[mask].astype(np.float32))
    bones = np.linalg.norm(out[:, 1:] - out[:, [0, 1, 2]], axis=-1)
    np.testing.assert_allclose(bones, 1.0, atol=1e-3)
    # measured lengths win over the rest lengths where both ends are given
    assert bone_lengths_of(x * 2, np.ones((5, 4), bool), parents, rest)[1] == pytest.approx(2.0)


def _visit_bones_one_by_one(positions, mask, parents, lengths, rounds=20):
    """The projection's definition, bone after bone (what `hold_bone_lengths` must reproduce in waves)."""
    from motionsynth.skeleton import topological_order

    out = np.array(positions, np.float32, copy=True)
    free = ~np.broadcast_to(mask, out.shape[:-1])
    for _ in range(rounds):
        for j in topological_order(parents):
            p = parents[j]
            if p < 0:
                continue
            bone = out[..., j, :] - out[..., p, :]
            norm = np.linalg.norm(bone, axis=-1, keepdims=True)
            stretch = np.where(norm > 1e-9, 1.0 - lengths[j] / np.maximum(norm, 1e-9), 0.0) * bone
            share = np.maximum(free[..., j].astype(np.float32) + free[..., p], 1.0)[..., None]
            out[..., j, :] -= stretch * free[..., j, None] / share
            out[..., p, :] += stretch * free[..., p, None] / share
    return out


@pytest.mark.parametrize("name", ["cmu", "bandai"])
def test_bone_waves_visit_every_bone_in_order_and_reproduce_the_one_by_one_projection(name):
    import motionsynth
    from motionsynth.bones import bone_waves, hold_bone_lengths
    from motionsynth.skeleton import topological_order

    skeleton = motionsynth.load(name).skeleton
    parents = skeleton.parents
    bones = tuple((j, parents[j]) for j in topological_order(parents) if parents[j] >= 0)
    waves = bone_waves(bones, rounds=3)
    assert sorted(np.concatenate(waves).tolist()) == sorted(list(range(len(bones))) * 3)  # each bone once a round
    for wave in waves:  # no joint twice in a wave
        joints = [q for b in wave for q in bones[b]]
        assert len(joints) == len(set(joints))
    assert len(bone_waves(bones, 20)) < 20 * len(bones) / 4  # the point of them: far fewer steps than visits
    # a stretched sample, half its entries given: waves and one-by-one visits agree to float32 rounding
    rng = np.random.default_rng(0)
    rest = skeleton.rest_positions().astype(np.float32)
    x = rest[None, None] + rng.normal(0, 0.05, (3, 16) + rest.shape).astype(np.float32)
    mask = rng.random((16, len(parents))) < 0.5
    lengths = skeleton.rest_bone_lengths
    np.testing.assert_allclose(hold_bone_lengths(x, mask, parents, lengths),
                               _visit_bones_one_by_one(x, mask, parents, lengths), atol=1e-6)
    # any memory layout (a strided view once came back unprojected)
    np.testing.assert_array_equal(hold_bone_lengths(np.asfortranarray(x), mask, parents, lengths),
                                  hold_bone_lengths(x, mask, parents, lengths))
    np.testing.assert_array_equal(hold_bone_lengths(x[:, ::2], mask[::2], parents, lengths),
                                  hold_bone_lengths(np.ascontiguousarray(x[:, ::2]), mask[::2], parents, lengths))


def _rigid_poses(skeleton, frames: int, seed: int) -> np.ndarray:
    """(frames, J, 3) poses of a rigid skeleton: a random rotation at every joint (forward kinematics of the rest
    offsets), the root wandering; every sibling set keeps its rest arrangement by construction."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    J = skeleton.num_joints
    local = Rotation.from_rotvec(rng.normal(0, 0.5, (frames * J, 3))).as_matrix().reshape(frames, J, 3, 3)
    world = np.zeros((frames, J, 3, 3))
    pos = np.zeros((frames, J, 3))
    for j in skeleton.topological_order():
        p = skeleton.parents[j]
        if p < 0:
            world[:, j], pos[:, j] = local[:, j], rng.normal(0, 0.3, (frames, 3)) + [0, 1, 0]
        else:
            world[:, j] = world[:, p] @ local[:, j]
            pos[:, j] = pos[:, p] + np.einsum("tij,j->ti", world[:, p], skeleton.offsets[j])
    return pos.astype(np.float32)


def _sibling_misfit(x: np.ndarray, skeleton, lengths: np.ndarray) -> np.ndarray:
    """(..., T) for each frame, the largest distance of a joint's children (those with a bone, two or more) from
    their rest arrangement turned as one about the joint (the least-squares turn)."""
    from motionsynth.geometry import kabsch

    worst = np.zeros(x.shape[:-2])
    for p in range(skeleton.num_joints):
        kids = [c for c in skeleton.children(p) if lengths[c] > 1e-9]
        if len(kids) < 2:
            continue
        rest = skeleton.offsets[kids] / np.linalg.norm(skeleton.offsets[kids], axis=1, keepdims=True)
        rest = rest * lengths[kids, None]
        seen = (x[..., kids, :] - x[..., p : p + 1, :]).reshape(-1, len(kids), 3).astype(np.float64)
        R = kabsch(rest, seen)
        misfit = np.linalg.norm(np.einsum("tij,kj->tki", R, rest) - seen, axis=-1).max(axis=-1)
        worst = np.maximum(worst, misfit.reshape(x.shape[:-2]))
    return worst


@pytest.mark.parametrize("name", ["cmu", "bandai"])
@pytest.mark.parametrize("ratio", [0.0, 0.5, 0.9])
def test_holding_a_rigid_skeleton_keeps_given_joints_lengths_and_sibling_sets(name, ratio):
    """With the skeleton's offsets the projection returns a pose of the rigid skeleton: the given entries
    bit-exact, every bone to a synthesised joint at its length, the children of a joint with several bones (the
    Bandai-Namco hips and chest) in their rest arrangement, and a BVH with rotations only below the root lands
    within a millimetre of it. ``ratio``: the part of the entries given (0: generation)."""
    import warnings

    import motionsynth
    from motionsynth.formats.bvh import BVHFitWarning, write_bvh_report
    from motionsynth.motion import Motion
    from motionsynth.bones import hold_bone_lengths

    skeleton = motionsynth.load(name).skeleton
    truth = _rigid_poses(skeleton, 24, seed=1)
    rng = np.random.default_rng(2)
    mask = rng.random(truth.shape[:2]) < ratio
    noisy = (truth + rng.normal(0, 0.01, truth.shape)).astype(np.float32)  # a decoder's stretched guess
    noisy[mask] = truth[mask]
    lengths = skeleton.rest_bone_lengths
    out = hold_bone_lengths(noisy[None], mask, skeleton.parents, lengths, offsets=skeleton.offsets)[0]
    np.testing.assert_array_equal(out[mask], noisy[mask])  # given entries untouched, bit for bit
    bones = skeleton.bone_lengths(out)
    free = ~mask
    free[:, skeleton.root] = False
    np.testing.assert_allclose(bones[free], lengths[np.nonzero(free)[1]], atol=1e-5)
    if ratio == 0.0:  # nothing given: exact by construction
        np.testing.assert_allclose(bones[:, 1:], np.broadcast_to(lengths[1:], bones[:, 1:].shape), atol=1e-5)
        assert _sibling_misfit(out, skeleton, lengths).max() < 1e-5
    elif ratio < 0.6:  # half given: a bone to a given joint may keep a little (a chain that stalled), no more
        np.testing.assert_allclose(bones[:, 1:], np.broadcast_to(lengths[1:], bones[:, 1:].shape), atol=5e-4)
        assert _sibling_misfit(out, skeleton, lengths).max() < 5e-4
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BVHFitWarning)
        report = write_bvh_report(Motion(out, skeleton, 30.0), Path(tempfile.mkdtemp()) / "x.bvh",
                                  labels_file=False)
    assert report.residual_max <= (1e-5 if ratio == 0.0 else 1e-3), report.summary()


def test_a_rigid_hold_turns_a_sibling_set_as_one():
    """Hips with a spine and two legs, the left leg's hip joint displaced by the decoder: the hip set is turned
    back into its rest arrangement as one (weighting the given spine), the knee below stays where it was as far
    as its bone allows, the bones keep their lengths; with ``offsets`` left out the set stays as the decoder left
    it."""
    from motionsynth.bones import hold_bone_lengths
    from motionsynth.skeleton import Skeleton

    offsets = np.array([[0, 1, 0], [0, 0.2, 0], [0.1, -0.05, 0], [-0.1, -0.05, 0], [0, -0.4, 0], [0, -0.4, 0]],
                       np.float32)
    sk = Skeleton("hips", ("hips", "spine", "hip_l", "hip_r", "knee_l", "knee_r"), (-1, 0, 0, 0, 2, 3), offsets)
    rest = sk.rest_positions()
    x = rest.copy()
    x[2] += [0.0, 0.03, 0.02]  # the left hip joint out of place: not a rotation of the set
    mask = np.zeros(6, bool)
    mask[[0, 1]] = True  # hips and spine given
    lengths = sk.rest_bone_lengths
    out = hold_bone_lengths(x[None], mask[None], sk.parents, lengths, offsets=offsets)[0]
    np.testing.assert_array_equal(out[mask], x[mask])
    assert _sibling_misfit(out[None], sk, lengths).max() < 1e-6
    np.testing.assert_allclose(sk.bone_lengths(out)[1:], lengths[1:], atol=1e-6)
    # the set is the rest one turned about the hips (the spine, given where it rests, pins the turn to its
    # axis): both hip joints stay 5 cm below the hips
    np.testing.assert_allclose(out[[2, 3], 1] - out[0, 1], -0.05, atol=1e-6)
    assert np.linalg.norm(out[4] - x[4]) < 2e-3 < np.linalg.norm(out[2] - x[2])  # the knee is not dragged along
    loose = hold_bone_lengths(x[None], mask[None], sk.parents, lengths)[0]
    assert _sibling_misfit(loose[None], sk, lengths).max() > 0.01


def test_a_rigid_hold_reaches_a_given_joint_across_a_nearly_straight_chain():
    """A finger chain between a given wrist and a given fingertip, nearly straight, with a zero-length joint
    (CMU's ``*_dup``) in it: the bone-by-bone projection crawls there (a CMU sample's BVH landed 1-3 mm off);
    with ``offsets`` every bone comes out at its length to a micrometre."""
    from motionsynth.bones import hold_bone_lengths
    from motionsynth.skeleton import Skeleton

    offsets = np.array([[0, 1, 0], [0.19, 0, 0], [0, 0, 0], [0.037, 0, 0], [0.030, 0, 0]], np.float32)
    sk = Skeleton("hand", ("elbow", "wrist", "wrist_dup", "hand", "tip"), (-1, 0, 1, 2, 3), offsets)
    angle = np.deg2rad(8.0)  # the hand bent 8 degrees at the knuckle: nearly straight
    truth = sk.rest_positions().astype(np.float64)
    truth[4] = truth[3] + 0.030 * np.array([np.cos(angle), np.sin(angle), 0.0])
    x = truth + np.random.default_rng(3).normal(0, 0.004, truth.shape)
    mask = np.array([True, True, False, False, True])  # elbow, wrist and tip given
    x[mask] = truth[mask]
    x = x.astype(np.float32)
    lengths = np.linalg.norm(offsets, axis=1)
    lengths[0] = 0.0
    old = hold_bone_lengths(x[None], mask[None], sk.parents, lengths)[0]
    new = hold_bone_lengths(x[None], mask[None], sk.parents, lengths, offsets=offsets)[0]
    np.testing.assert_array_equal(new[mask], x[mask])
    assert np.abs(sk.bone_lengths(new) - lengths).max() < 1e-6
    assert np.abs(sk.bone_lengths(old) - lengths).max() > np.abs(sk.bone_lengths(new) - lengths).max()


def test_velocity_continuation_carries_the_last_velocity_on_damped():
    from motionsynth.representation import velocity_continuation

    x = np.zeros((1, 8, 1, 3))
    x[0, :, 0, 0] = np.arange(8) * 0.1  # 0.1 m a frame along x
    mask = np.zeros((1, 8, 1), bool)
    mask[0, 2:5] = True  # given frames 2, 3, 4
    d = 0.5
    out = velocity_continuation(x, mask, d)
    np.testing.assert_allclose(out[0, 2:5], 0.0)
    # after frame 4: +v (d + ... + d^n); before frame 2: -v likewise (the first two given frames' velocity)
    for n, t in enumerate((5, 6, 7), start=1):
        np.testing.assert_allclose(out[0, t, 0], [0.1 * sum(d ** k for k in range(1, n + 1)), 0, 0], atol=1e-6)
    np.testing.assert_allclose(out[0, 1, 0], [-0.1 * d, 0, 0], atol=1e-6)
    np.testing.assert_allclose(out[0, 0, 0], [-0.1 * (d + d * d), 0, 0], atol=1e-6)
    lone = np.zeros((1, 8, 1), bool)
    lone[0, 3] = True  # one given frame: no velocity, nothing moves
    np.testing.assert_allclose(velocity_continuation(x, lone, d), 0.0)
    np.testing.assert_allclose(velocity_continuation(x, mask, 0.0), 0.0)


def test_a_damped_base_predicts_better_than_a_held_pose(rep: Representation, cmu: WindowDataset):
    """On real CMU windows with 10 frames given, the base that continues the last velocity is nearer the truth over
    the next 25 frames than the held last pose (the zero-velocity base), and it leaves given entries alone."""
    from dataclasses import replace as dc_replace

    windows = cmu.sample(16, np.random.default_rng(3))[0]
    mask = np.stack([parse_mask("predict:10", 64, cmu.skeleton)] * len(windows))
    errors = []
    for damping in (0.0, 0.9):
        r = dc_replace(rep, velocity_damping=damping)
        _, base, _ = r.encode(windows, mask)
        decoded = r.decode(base, windows, mask)
        errors.append(np.linalg.norm(decoded - windows, axis=-1)[:, 10:35].mean())
        np.testing.assert_array_equal(decoded[mask], windows[mask])
    assert errors[1] < errors[0]
    assert Representation.from_dict(dc_replace(rep, velocity_damping=0.9).to_dict()).velocity_damping == 0.9
    assert Representation.from_dict({k: v for k, v in rep.to_dict().items() if k != "velocity_damping"}
                                    ).velocity_damping == 0.0



@pytest.mark.parametrize("spec", ["predict:20", "inbetween:16:24", "joints:left_arm", "predict:40+joints:left_arm", "keyframes:8"])
def test_rows_sharing_a_mask_encode_as_each_row_alone(cmu: WindowDataset, windows: np.ndarray, spec: str):
    """The K samples of a request share their mask, and `encode` then does its index work once for all of them
    (interpolation, velocity continuation, the root's extrapolation): the result is each row's own encoding,
    to the bit."""
    rep = Representation.fit(windows, cmu.skeleton, cmu.root, attached_limbs=True, velocity_damping=0.85)
    rows = windows + np.random.default_rng(1).normal(0, 0.01, windows.shape).astype(np.float32)  # rows differ
    mask = np.broadcast_to(parse_mask(spec, 64, cmu.skeleton), rows.shape[:3]).copy()
    together = rep.encode(rows, mask)
    alone = [rep.encode(rows[i:i + 1], mask[i:i + 1]) for i in range(len(rows))]
    for k in range(3):
        np.testing.assert_array_equal(together[k], np.concatenate([a[k] for a in alone]))


def test_velocity_continuation_of_one_mask_for_every_row_equals_the_mask_repeated():
    from motionsynth.representation import velocity_continuation

    rng = np.random.default_rng(0)
    x = rng.normal(size=(5, 12, 4, 3)).astype(np.float32)
    mask = rng.random((1, 12, 4)) > 0.4
    np.testing.assert_array_equal(velocity_continuation(x, mask, 0.8),
                                  velocity_continuation(x, np.repeat(mask, 5, axis=0), 0.8))


def test_a_joint_between_two_neighbours_closer_than_its_bones_differ_stays_near_them():
    """A folded chain: the two given neighbours of a joint 1 mm apart, its bones 0.30 and 0.25 m. No point is at
    both lengths; the joint goes to the point on their axis that splits the misfit (0.275 m from each, about),
    where it used to fly to (0.3^2 - 0.25^2) / 2 mm = 13.75 m."""
    from motionsynth.bones import _solve_nodes

    a, b = np.zeros(3), np.array([0.001, 0.0, 0.0])
    for La, Lb in ((0.30, 0.25), (0.25, 0.30)):
        y = np.stack([a, b])[None, :, :, None]  # (k=1, d=2, 3, N=1)
        x = np.array([0.1, 0.2, 0.0])[None, :, None]
        p = _solve_nodes(x, y, np.array([La, Lb])[None, :, None])[0, :, 0]
        da, db = np.linalg.norm(p - a), np.linalg.norm(p - b)
        assert abs(da - La) + abs(db - Lb) == pytest.approx(abs(La - Lb) - 0.001, abs=1e-9)
        assert abs(da - La) == pytest.approx(abs(db - Lb), abs=1e-9)
