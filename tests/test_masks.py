import numpy as np
import pytest

from motionsynth.errors import USER_ERRORS
from motionsynth.formats.expmap import CMU_SKELETON
from motionsynth.masks import (
    TASKS, EmptyTerm, FullTerm, InbetweenTerm, JointsTerm, KeyframesTerm, MaskError, MaskMixture, MaskSampler,
    MaskSpec, PredictTerm, RandomTerm, describe_mask, empty_mask, full_mask, inbetween_mask, joints_mask,
    keyframe_mask, mask_to_spec, parse_mask, predict_mask, random_mask, validate_mask,
)
from motionsynth.skeleton import SkeletonError

SK = CMU_SKELETON
J = SK.num_joints  # 38
LEFT_ARM = [21, 22, 23, 24, 25, 26, 27, 28]
RIGHT_LEG = [7, 8, 9, 10, 11, 12]


def given_frames(mask: np.ndarray) -> list[int]:
    """Frames that are wholly given; asserts the mask is whole-frame (every row all True or all False)."""
    assert (mask.all(axis=1) | ~mask.any(axis=1)).all(), "not a whole-frame mask"
    return np.flatnonzero(mask.all(axis=1)).tolist()


# ------------------------------------------------------------------------------------------------ generators
def test_generators_shape_and_dtype():
    rng = np.random.default_rng(0)
    for m in (predict_mask(20, 5, 3), inbetween_mask(20, 5, 2, 3), keyframe_mask(20, 5, every=4),
              joints_mask(20, 5, [1]), random_mask(20, 5, 0.5, rng), empty_mask(20, 5), full_mask(20, 5)):
        assert m.shape == (20, 5) and m.dtype == bool


def test_predict_mask_frames():
    assert given_frames(predict_mask(10, 3, 4)) == [0, 1, 2, 3]
    assert given_frames(predict_mask(10, 3, 4, backward=True)) == [6, 7, 8, 9]
    assert given_frames(predict_mask(10, 3, 10)) == list(range(10))


def test_inbetween_mask_frames():
    assert given_frames(inbetween_mask(12, 2, context=3, gap=4)) == [0, 1, 2, 7, 8, 9, 10, 11]
    # LaFAN1 style: 3 context, 4 gap, 1 target, the rest missing
    assert given_frames(inbetween_mask(12, 2, 3, 4, after=1)) == [0, 1, 2, 7]
    # context starting at frame 2: frames 0-1 missing too
    assert given_frames(inbetween_mask(12, 2, 3, 4, start=2, after=2)) == [2, 3, 4, 9, 10]
    assert given_frames(inbetween_mask(12, 2, 3, 8)) == [0, 1, 2, 11]  # the longest gap leaving one frame


def test_keyframe_mask_frames():
    assert given_frames(keyframe_mask(10, 2, every=4)) == [0, 4, 8, 9]  # first, every 4th, last
    assert given_frames(keyframe_mask(9, 2, every=4)) == [0, 4, 8]
    assert given_frames(keyframe_mask(10, 2, frames=[7, 2, 2])) == [2, 7]


def test_joints_mask_entries():
    m = joints_mask(6, 4, joints=[1, 3], frames=slice(2, 5))
    expected = np.ones((6, 4), bool)
    expected[2:5, [1, 3]] = False
    np.testing.assert_array_equal(m, expected)
    m = joints_mask(6, 4, [0])
    assert not m[:, 0].any() and m[:, 1:].all()
    np.testing.assert_array_equal(joints_mask(6, 4, [2], frames=slice(-2, None))[:, 2], [1, 1, 1, 1, 0, 0])
    np.testing.assert_array_equal(joints_mask(6, 4, [2], frames=[0, 5])[:, 2], [0, 1, 1, 1, 1, 0])


def test_random_mask_exact_count_and_seed():
    m = random_mask(10, 7, 0.3, np.random.default_rng(5))
    assert (~m).sum() == 21  # round(0.3 * 70)
    np.testing.assert_array_equal(m, random_mask(10, 7, 0.3, 5))
    assert not np.array_equal(m, random_mask(10, 7, 0.3, 6))
    assert random_mask(10, 7, 0.0, 0).all() and not random_mask(10, 7, 1.0, 0).any()


def test_empty_and_full():
    assert not empty_mask(3, 2).any() and full_mask(3, 2).all()


@pytest.mark.parametrize("call, words", [
    (lambda: predict_mask(10, 3, 11), ["given=11", "10-frame"]),
    (lambda: predict_mask(10, 3, 0), ["given=0", "at least 1"]),
    (lambda: predict_mask(10, 3, 2.5), ["given=2.5", "whole number"]),
    (lambda: predict_mask(0, 3, 1), ["num_frames=0"]),
    (lambda: predict_mask(10, -1, 1), ["num_joints=-1"]),
    (lambda: inbetween_mask(10, 3, 3, 7), ["gap=7", "10-frame"]),
    (lambda: inbetween_mask(10, 3, 3, 2, after=6), ["after=6", "at most 5"]),
    (lambda: inbetween_mask(10, 3, 0, 2), ["context=0"]),
    (lambda: inbetween_mask(10, 3, 2, 2, start=9), ["start=9"]),
    (lambda: keyframe_mask(10, 3), ["exactly one"]),
    (lambda: keyframe_mask(10, 3, every=2, frames=[1]), ["exactly one"]),
    (lambda: keyframe_mask(10, 3, every=10), ["every=10", "10-frame"]),
    (lambda: keyframe_mask(10, 3, frames=[3, 10]), ["frames", "[10]", "10-frame"]),
    (lambda: joints_mask(10, 3, [3]), ["joints", "[3]", "3-joint"]),
    (lambda: joints_mask(10, 3, []), ["joints=[]"]),
    (lambda: joints_mask(10, 3, ["left_arm"]), ["joints=", "skeleton.part"]),
    (lambda: joints_mask(10, 3, [0], frames=slice(5, 20)), ["stop=20", "10 frames"]),
    (lambda: joints_mask(10, 3, [0], frames=slice(5, 5)), ["selects no frames"]),
    (lambda: random_mask(10, 3, 1.5, 0), ["missing_ratio=1.5"]),
    (lambda: random_mask(10, 3, float("nan"), 0), ["missing_ratio=nan"]),
])
def test_generator_errors_name_the_argument(call, words):
    with pytest.raises(MaskError) as e:
        call()
    for w in words:
        assert w in str(e.value)


def test_mask_error_is_a_user_error():
    assert issubclass(MaskError, ValueError) and issubclass(MaskError, USER_ERRORS)


# ------------------------------------------------------------------------------------------------ text form
T = 128


def test_parse_mask_forms_on_cmu():
    assert given_frames(parse_mask("predict:25", T, SK)) == list(range(25))
    assert given_frames(parse_mask("predict:25:backward", T, SK)) == list(range(103, 128))
    np.testing.assert_array_equal(parse_mask("past:25", T, SK), parse_mask("predict:25:backward", T, SK))
    assert given_frames(parse_mask("inbetween:10:30", T, SK)) == list(range(10)) + list(range(40, 128))
    assert given_frames(parse_mask("inbetween:10:30:1", T, SK)) == list(range(10)) + [40]
    assert given_frames(parse_mask("inbetween:10:30:1@20", T, SK)) == list(range(20, 30)) + [60]
    assert given_frames(parse_mask("keyframes:16", T, SK)) == list(range(0, 128, 16)) + [127]
    assert given_frames(parse_mask("keyframes:0,20,64,127", T, SK)) == [0, 20, 64, 127]
    assert given_frames(parse_mask("keyframes:at=64", T, SK)) == [64]
    assert not parse_mask("generate", T, SK).any() and not parse_mask("empty", T, SK).any()
    assert parse_mask("full", T, SK).all()


def test_parse_joints_on_cmu_skeleton():
    m = parse_mask("joints:left_arm,right_leg@30-90", T, SK)
    expected = np.ones((T, J), bool)
    expected[30:91, LEFT_ARM + RIGHT_LEG] = False
    np.testing.assert_array_equal(m, expected)
    m = parse_mask("joints:left_arm", T, SK)
    assert not m[:, LEFT_ARM].any() and m[:, [j for j in range(J) if j not in LEFT_ARM]].all()
    assert (~parse_mask("joints:lower_body", T, SK)).sum() == 13 * T
    # joint names and indices; a single frame and an open range
    m = parse_mask("joints:lknee,0@5", T, SK)
    assert np.flatnonzero(~m.all(axis=1)).tolist() == [5] and np.flatnonzero(~m[5]).tolist() == [0, 3]
    m = parse_mask("joints:head@100-", T, SK)
    assert np.flatnonzero(~m.all(axis=1)).tolist() == list(range(100, 128))
    assert np.flatnonzero(~m[127]).tolist() == [17, 18, 19]
    # without a skeleton only indices work
    assert (~parse_mask("joints:1,2", 4, 3)).sum() == 8


def test_plus_is_intersection_of_given_entries():
    m = parse_mask("predict:40+joints:left_arm", T, SK)
    assert not m[40:].any()
    assert not m[:40, LEFT_ARM].any()
    assert m[:40, [j for j in range(J) if j not in LEFT_ARM]].all()
    np.testing.assert_array_equal(m, parse_mask(" joints:left_arm + predict:40 ", T, SK))


def test_random_spec_ratio_and_seeding():
    m = parse_mask("random:0.5", T, SK, rng=np.random.default_rng(1))
    assert (~m).sum() == round(0.5 * T * J)
    np.testing.assert_array_equal(m, parse_mask("random:0.5", T, SK, rng=np.random.default_rng(1)))
    a = parse_mask("random:0.25:seed=3", T, SK, rng=0)
    np.testing.assert_array_equal(a, parse_mask("random:0.25:seed=3", T, SK, rng=99))  # the spec's seed wins
    np.testing.assert_array_equal(a, random_mask(T, J, 0.25, np.random.default_rng(3)))


ROUND_TRIP = [
    "predict:25", "predict:25:backward", "inbetween:10:30", "inbetween:10:30:1", "inbetween:10:30:1@20",
    "inbetween:10:30@5", "keyframes:16", "keyframes:0,20,64,127", "keyframes:at=5", "joints:left_arm",
    "joints:left_arm,right_leg@30-90", "joints:head@30", "joints:head@30-", "joints:lknee,3@0-10", "random:0.5",
    "random:0.5:seed=3", "random:0.125", "empty", "full", "predict:40+joints:left_arm",
    "inbetween:10:30:1+joints:upper_body@5-20+random:0.1:seed=7",
]


@pytest.mark.parametrize("text", ROUND_TRIP)
def test_canonical_text_round_trips(text):
    spec = MaskSpec.parse(text)
    assert str(spec) == text
    assert MaskSpec.parse(str(spec)) == spec
    np.testing.assert_array_equal(spec.build(T, SK, rng=4), parse_mask(str(spec), T, SK, rng=4))


@pytest.mark.parametrize("text, canonical", [
    ("past:25", "predict:25:backward"), ("generate", "empty"), ("keyframes:64,0,20,20", "keyframes:0,20,64"),
    ("keyframes:every=8", "keyframes:8"), ("keyframes:at=3,1", "keyframes:1,3"), ("random:0.50", "random:0.5"),
    ("joints:head@30-30", "joints:head@30"), ("Predict:7 + FULL", "predict:7+full"),
])
def test_aliases_print_canonically(text, canonical):
    spec = MaskSpec.parse(text)
    assert str(spec) == canonical and MaskSpec.parse(canonical) == spec


def test_parsed_terms():
    assert MaskSpec.parse("inbetween:10:30:1").terms == (InbetweenTerm(10, 30, 1),)
    assert MaskSpec.parse("past:4").terms == (PredictTerm(4, backward=True),)
    assert MaskSpec.parse("joints:a,b@3-9+random:0.2:seed=1+full+generate").terms == (
        JointsTerm(("a", "b"), 3, 9), RandomTerm(0.2, 1), FullTerm(), EmptyTerm())
    assert MaskSpec.parse("keyframes:4").terms == (KeyframesTerm(every=4),)


@pytest.mark.parametrize("text, expected", [
    ("inbetween:10", "inbetween needs CONTEXT:GAP"),
    ("inbetween:10:30:1:4", "inbetween needs CONTEXT:GAP"),
    ("inbetween:10:x", "e.g. inbetween:10:30"),
    ("inbetween:10:30@", "inbetween needs"),
    ("predict", "predict needs N"),
    ("predict:", "predict needs N"),
    ("predict:2.5", "predict needs N"),
    ("predict:-3", "predict needs N"),
    ("predict:25:forward", "':backward'"),
    ("past:x", "past needs N"),
    ("keyframes:", "keyframes needs EVERY"),
    ("keyframes:0,,5", "keyframes needs EVERY"),
    ("keyframes:at=", "keyframes needs EVERY"),
    ("joints:", "joints needs PART"),
    ("joints:@3-5", "joints needs PART"),
    ("joints:left_arm,,head", "joints needs PART"),
    ("joints:left_arm@3to5", "bad frame range '3to5'"),
    ("joints:left_arm@90-30", "runs backwards"),
    ("random:", "random needs the RATIO"),
    ("random:half", "random needs the RATIO"),
    ("random:1.5", "outside [0, 1]"),
    ("random:0.5:seed=x", "':seed=N'"),
    ("full:1", "full takes no arguments"),
    ("empty:3", "empty takes no arguments"),
    ("walk:3", "unknown mask kind 'walk'; expected one of predict, past"),
    ("", "empty term"),
    ("predict:25+", "empty term"),
    ("predict:25++full", "empty term"),
])
def test_malformed_specs_raise_mask_error_naming_the_spec(text, expected):
    with pytest.raises(MaskError) as e:
        parse_mask(text, T, SK)
    msg = str(e.value)
    assert msg.startswith(f"bad mask {text!r}")
    assert expected in msg


def test_combination_error_names_the_bad_term():
    with pytest.raises(MaskError, match=r"bad mask 'predict:40\+joints:' \(term 'joints:'\): joints needs"):
        MaskSpec.parse("predict:40+joints:")


@pytest.mark.parametrize("text, words", [
    ("predict:300", ["predict:300", "given=300", "128-frame clip"]),
    ("predict:0", ["given=0", "at least 1"]),
    ("inbetween:10:118", ["gap=118", "128-frame", "at most 117"]),
    ("inbetween:100:30", ["gap=30", "128-frame"]),
    ("inbetween:10:30:89", ["after=89", "at most 88"]),
    ("inbetween:10:30@127", ["start=127"]),
    ("keyframes:128", ["every=128", "128-frame"]),
    ("keyframes:0", ["every=0", "keyframes:at="]),
    ("keyframes:0,130", ["[130]", "128-frame"]),
    ("joints:left_arm@30-200", ["30-200", "last frame 127", "128-frame"]),
    ("joints:left_arm@128-", ["128-", "128-frame"]),
    ("joints:38", ["index 38", "38-joint"]),
])
def test_ranges_outside_the_clip_name_its_length(text, words):
    with pytest.raises(MaskError) as e:
        parse_mask(text, T, SK)
    assert str(e.value).startswith(f"bad mask {text!r} for a 128-frame clip")
    for w in words:
        assert w in str(e.value)


def test_unknown_body_part_lists_the_parts():
    with pytest.raises(SkeletonError) as e:
        parse_mask("joints:left_wing", T, SK)
    msg = str(e.value)
    assert "joints:left_wing" in msg and "left_wing" in msg
    assert "left_arm" in msg and "lower_body" in msg


def test_names_need_a_skeleton():
    with pytest.raises(MaskError, match="needs a skeleton"):
        parse_mask("joints:left_arm", 10, 5)


def test_spec_accepts_an_existing_spec():
    spec = MaskSpec.parse("predict:5")
    assert MaskSpec.parse(spec) is spec
    np.testing.assert_array_equal(parse_mask(spec, 10, 3), predict_mask(10, 3, 5))


# ------------------------------------------------------------------------------------------------ validation
def test_validate_mask_accepts_bool_int_float_and_frames():
    ref = np.zeros((4, 3), bool)
    ref[1, 2] = ref[3] = True
    for form in (ref, ref.astype(np.int64), ref.astype(np.float32), ref.tolist()):
        out = validate_mask(form, 4, 3)
        assert out.dtype == bool and out.shape == (4, 3)
        np.testing.assert_array_equal(out, ref)
    frames = validate_mask([1, 0, 0, 1.0], 4, 3)
    np.testing.assert_array_equal(frames, [[1] * 3, [0] * 3, [0] * 3, [1] * 3])
    assert validate_mask(ref, 4, 3) is not ref  # a copy: callers may edit it


@pytest.mark.parametrize("bad, words", [
    (np.ones((4, 2)), ["(4, 2)", "expected shape (4, 3)", "(4,)"]),
    (np.ones((3,)), ["(3,)", "expected shape (4, 3)"]),
    (np.ones((1, 4, 3)), ["(1, 4, 3)"]),
    (np.full((4, 3), np.nan), ["NaN"]),
    (np.full((4, 3), 0.5), ["0.5", "only 0 and 1"]),
    (np.full((4, 3), 2), ["2", "only 0 and 1"]),
    (np.full((4, 3), "1"), ["dtype", "bool or 0/1"]),
])
def test_validate_mask_refuses(bad, words):
    with pytest.raises(MaskError) as e:
        validate_mask(bad, 4, 3, name="occlusion mask")
    assert str(e.value).startswith("occlusion mask")
    for w in words:
        assert w in str(e.value)


# ------------------------------------------------------------------------------------------------ description
@pytest.mark.parametrize("text, sentence", [
    ("predict:25", "frames 0-24 given, 25-127 to synthesise"),
    ("past:28", "frames 100-127 given, 0-99 to synthesise"),
    ("inbetween:10:30", "frames 0-9 and 40-127 given, 10-39 to synthesise"),
    ("inbetween:10:30:1", "frames 0-9 and 40 given, 10-39 and 41-127 to synthesise"),
    ("keyframes:at=5", "frame 5 given, 0-4 and 6-127 to synthesise"),
    ("keyframes:16", "key frames every 16 frames given (0, 16, ..., 127), the rest to synthesise"),
    ("keyframes:0,20,64,127", "4 key frames given (0, 20, 64 and 127), the rest to synthesise"),
    ("joints:left_arm@30-90", "left_arm missing over frames 30-90"),
    ("joints:right_leg,left_arm", "left_arm and right_leg missing over all 128 frames"),
    ("joints:upper_body@7", "upper_body missing over frame 7"),
    ("joints:lknee@0-9", "lknee missing over frames 0-9"),
    ("predict:40+joints:left_arm", "frames 0-39 given except left_arm, 40-127 to synthesise"),
    ("empty", "nothing given, all 128 frames to synthesise"),
    ("full", "all 128 frames given, nothing to synthesise"),
])
def test_describe_mask(text, sentence):
    assert describe_mask(parse_mask(text, T, SK), SK) == sentence


def test_describe_mask_without_skeleton_and_random():
    assert describe_mask(parse_mask("joints:3,4,5@2-3", 10, 8)) == "joints 3-5 missing over frames 2-3"
    m = parse_mask("random:0.25", 8, 4, rng=0)
    assert describe_mask(m) == "75% of entries given (24 of 32), the rest to synthesise"


@pytest.mark.parametrize("text", [
    "predict:25", "predict:25:backward", "inbetween:10:30", "inbetween:10:30:1", "inbetween:10:30:1@20",
    "keyframes:16", "keyframes:0,20,64,127", "keyframes:at=3", "joints:left_arm,right_leg@30-90",
    "joints:head@100-", "predict:40+joints:left_arm", "empty", "full",
])
def test_mask_to_spec_recovers_the_text(text):
    assert str(mask_to_spec(parse_mask(text, T, SK), SK)) == text


def test_mask_to_spec_is_exact_or_none():
    rng = np.random.default_rng(0)
    assert mask_to_spec(random_mask(T, J, 0.5, rng), SK) is None
    m = full_mask(T, J)
    m[3, 4] = m[9, 4] = m[9, 5] = False  # two different joint patterns
    assert mask_to_spec(m, SK) is None
    m = joints_mask(20, 6, [1, 2], frames=slice(4, 9))
    spec = mask_to_spec(m)
    assert str(spec) == "joints:1,2@4-8"
    np.testing.assert_array_equal(spec.build(20, 6), m)


# ------------------------------------------------------------------------------------------------ sampler
def test_sampler_shapes_names_and_reproducibility():
    a, names = MaskSampler(rng=7).sample_batch(16, 64, SK)
    b, names_b = MaskSampler(rng=7).sample_batch(16, 64, SK)
    assert a.shape == (16, 64, J) and a.dtype == bool
    assert len(names) == 16 and set(names) <= set(TASKS)
    np.testing.assert_array_equal(a, b)
    assert names == names_b
    c, _ = MaskSampler(rng=8).sample_batch(16, 64, SK)
    assert not np.array_equal(a, c)
    one = MaskSampler(rng=1).sample(32, SK)
    assert one.shape == (32, J) and one.dtype == bool


def test_sampler_task_frequencies_follow_the_weights_and_masks_fit_their_task():
    mix = MaskMixture()
    sampler = MaskSampler(mix, rng=np.random.default_rng(0))
    B, Tw = 4000, 64
    masks, names = sampler.sample_batch(B, Tw, SK)
    names = np.array(names)
    for task, w in zip(TASKS, mix.weights):
        freq = (names == task).mean()
        assert abs(freq - w) < 4 * np.sqrt(w * (1 - w) / B) + 1e-9, (task, freq, w)
    whole = masks.all(axis=2) | ~masks.any(axis=2)  # (B, T): frame wholly given or wholly missing
    for task in ("predict", "past", "inbetween", "keyframes", "empty", "full"):
        assert whole[names == task].all(), task
    frames = masks.all(axis=2)
    pred, past = frames[names == "predict"], frames[names == "past"]
    # prediction: a given prefix (non-increasing along time), at least one frame each of given and missing
    assert (np.diff(pred.astype(int), axis=1) <= 0).all() and pred[:, 0].all() and not pred[:, -1].any()
    assert (np.diff(past.astype(int), axis=1) >= 0).all() and past[:, -1].all() and not past[:, 0].any()
    # in-betweening: exactly two given runs (context, then frames after the gap)
    inb = frames[names == "inbetween"].astype(int)
    starts = (np.diff(np.pad(inb, ((0, 0), (1, 0))), axis=1) == 1).sum(axis=1)
    assert (starts == 2).all()
    assert frames[names == "keyframes"].any(axis=1).all()
    assert masks[names == "full"].all() and not masks[names == "empty"].any()
    # body parts: missing entries are one or two CMU parts over one frame range
    parts = [set(p) for p in SK.parts.values()]
    unions = {frozenset(a | b) for a in parts for b in parts}
    for m in masks[names == "joints"]:
        missing_joints = np.flatnonzero(~m.all(axis=0))
        rows = np.flatnonzero(~m.all(axis=1))
        assert rows.size and (np.diff(rows) == 1).all()
        assert (~m[rows][:, missing_joints]).all() and m[:, np.setdiff1d(np.arange(J), missing_joints)].all()
        assert frozenset(missing_joints.tolist()) in unions
    ratio = 1 - masks[names == "random"].mean(axis=(1, 2))
    assert ratio.min() > 0.05 and ratio.max() < 0.95 and abs(ratio.mean() - 0.5) < 0.05
    # every task covers different lengths: prediction lengths spread over the range
    lengths = pred.sum(axis=1)
    assert lengths.min() <= 0.1 * Tw and lengths.max() >= 0.45 * Tw


def test_sampler_masks_pass_validation_on_small_windows_and_joint_counts():
    sampler = MaskSampler(rng=3)
    for Tw in (4, 5, 16):
        masks, names = sampler.sample_batch(200, Tw, 6)  # bare joint count: single joints stand in for parts
        for m in masks[:20]:
            validate_mask(m, Tw, 6)
        assert set(names) == set(TASKS)


def test_mixture_only_and_validation():
    mix = MaskMixture.only("predict", "inbetween")
    w = dict(zip(TASKS, mix.weights))
    assert w["predict"] == pytest.approx(0.5) and w["inbetween"] == pytest.approx(0.5) and w["empty"] == 0
    _, names = MaskSampler(mix, rng=0).sample_batch(50, 32, SK)
    assert set(names) <= {"predict", "inbetween"}
    with pytest.raises(MaskError, match="unknown tasks"):
        MaskMixture.only("dance")
    with pytest.raises(MaskError, match="weights"):
        MaskMixture(predict=-1)
    with pytest.raises(MaskError, match="every task weight is 0"):
        MaskMixture(**{t: 0 for t in TASKS})
    with pytest.raises(MaskError, match="random_ratio"):
        MaskMixture(random_ratio=(0.9, 0.1))
    with pytest.raises(MaskError, match="at least 4 frames"):
        MaskSampler(rng=0).sample_batch(2, 3, SK)
