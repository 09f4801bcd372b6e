"""Fuzzing the mask grammar (`motionsynth.masks.parse_mask`, `MaskSpec.parse`): specs made from the grammar build
(T, J) masks and print back to an equal spec; random strings of its tokens, and any text, build a mask or are a
MaskError (a SkeletonError for an unknown body part), never another exception."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from fuzzlib import cases, outcome
from motionsynth.formats import CMU_SKELETON
from motionsynth.masks import MaskSpec, parse_mask
from motionsynth.skeleton import BODY_PARTS


@st.composite
def valid_specs(draw) -> tuple[str, int]:
    T = draw(st.integers(4, 200))

    def term() -> str:
        kind = draw(st.sampled_from(["predict", "past", "inbetween", "keyframes", "frames", "joints", "random",
                                     "empty", "full"]))
        if kind == "predict":
            return f"predict:{draw(st.integers(1, T - 1))}" + draw(st.sampled_from(["", ":backward"]))
        if kind == "past":
            return f"past:{draw(st.integers(1, T - 1))}"
        if kind == "inbetween":
            c = draw(st.integers(1, T - 2))
            g = draw(st.integers(1, T - 1 - c))
            return f"inbetween:{c}:{g}"
        if kind == "keyframes":
            return f"keyframes:{draw(st.integers(1, T - 1))}"
        if kind == "frames":
            frames = draw(st.lists(st.integers(0, T - 1), min_size=2, max_size=5, unique=True))
            return "keyframes:" + ",".join(map(str, frames))
        if kind == "joints":
            names = draw(st.lists(st.sampled_from(BODY_PARTS + ("hips", "lknee")), min_size=1, max_size=3,
                                  unique=True))
            a = draw(st.integers(0, T - 1))
            b = draw(st.integers(a, T - 1))
            return "joints:" + ",".join(names) + draw(st.sampled_from(["", f"@{a}-{b}", f"@{a}", f"@{a}-"]))
        if kind == "random":
            return f"random:{draw(st.integers(0, 100)) / 100:g}" + draw(st.sampled_from(["", ":seed=3"]))
        return kind

    spec = "+".join(term() for _ in range(draw(st.integers(1, 3))))
    spaced = draw(st.booleans())
    return (spec.replace("+", " + ") if spaced else spec), T


@cases(80)
@given(case=valid_specs())
def test_specs_of_the_grammar_build_and_print_back(case):
    spec, T = case
    mask = outcome("masks", lambda: parse_mask(spec, T, CMU_SKELETON, rng=0), valid=True)
    assert mask.shape == (T, CMU_SKELETON.num_joints) and mask.dtype == bool
    parsed = MaskSpec.parse(spec)
    assert MaskSpec.parse(str(parsed)) == parsed


TOKENS = ["predict", "past", "inbetween", "keyframes", "joints", "random", "empty", "generate", "full", ":", ",",
          "+", "@", "-", "=", "at", "seed", "backward", "left_arm", "hips", "nope", "0", "1", "10", "-1", "0.5", "1e9",
          "99999999999999999999", "nan", "inf", " ", "\x00", "\u00e9", "3.", ".5", "1_0", "\u0661"]


@cases(200)
@given(spec=st.lists(st.sampled_from(TOKENS), max_size=12).map("".join) | st.text(max_size=40),
       frames=st.integers(-2, 300))
def test_any_text_builds_a_mask_or_is_refused(spec, frames):
    mask = outcome("masks", lambda: parse_mask(spec, frames, CMU_SKELETON, rng=0), valid=None)
    if mask is not None:
        assert mask.shape == (frames, CMU_SKELETON.num_joints) and mask.dtype == bool
        assert isinstance(mask, np.ndarray)
