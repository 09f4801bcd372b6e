"""Task masks: every motion task is a motion X (T, J, 3) with a mask M (T, J), True = given, False = to synthesise.

Prediction, in-betweening, interpolation, limb repair, random recovery and generation differ only in the mask
(the table in docs/design.md, "The one idea"). This module holds

- generators that return (T, J) bool arrays: `predict_mask`, `inbetween_mask`, `keyframe_mask`, `joints_mask`,
  `random_mask`, `empty_mask`, `full_mask`;
- a small text form for the CLI and API: `MaskSpec.parse(text)`, ``str(spec)``, ``spec.build(T, skeleton)``,
  and the shortcut `parse_mask(text, T, skeleton)`;
- `validate_mask` for user-supplied arrays, `describe_mask` for a sentence under a picture and `mask_to_spec`
  for the text form of an array where one exists;
- `MaskSampler`, which draws a random task mask per training window from a `MaskMixture`.

in three modules: `generators`, `spec` (the text form and descriptions) and `sampler` (training).

Mask text grammar
-----------------
A spec is one or more terms joined by ``+``; a frame/joint entry is given only if every term gives it (``+`` is
the intersection of the given entries). Blanks around terms are ignored; kinds are case-insensitive; frames are
0-based. ``N``, ``CONTEXT``, ... are whole numbers, ``RATIO`` a decimal in [0, 1]::

    spec   := term ("+" term)*
    term   := "predict:" N [":backward"]          first N frames given (backward: the last N)
            | "past:" N                           same as predict:N:backward
            | "inbetween:" CONTEXT ":" GAP [":" AFTER] ["@" START]
                                                  CONTEXT frames given from frame START (default 0), then GAP
                                                  frames missing, then AFTER frames given (default: all the
                                                  rest); frames outside are missing. LaFAN1: inbetween:10:30:1
            | "keyframes:" EVERY                  frames 0, EVERY, 2*EVERY, ... and the last frame given
            | "keyframes:" FRAME ("," FRAME)+     those frames given (one frame: keyframes:at=FRAME)
            | "keyframes:at=" FRAME ("," FRAME)*
            | "joints:" NAME ("," NAME)* ["@" RANGE]
                                                  those body parts / joint names / joint indices missing over
                                                  RANGE (default all frames), every other entry given
            | "random:" RATIO [":seed=" SEED]     a RATIO fraction of all entries missing, picked at random
            | "empty" | "generate"                nothing given (action-conditioned generation)
            | "full"                              everything given
    RANGE  := FIRST "-" LAST                      frames FIRST..LAST, both included
            | FIRST "-"                           FIRST to the last frame
            | FRAME                               that one frame

Examples: ``predict:25``, ``past:25``, ``inbetween:10:30``, ``inbetween:10:30:1``, ``keyframes:16``,
``keyframes:0,20,64,127``, ``joints:left_arm,right_leg@30-90``, ``random:0.5:seed=3``, ``generate``,
``predict:40+joints:left_arm`` (first 40 frames given, but the left arm missing there too).

``str(MaskSpec.parse(text))`` is the canonical text (``past:25`` prints as ``predict:25:backward``, ``generate``
as ``empty``, key frames sorted) and parses back to an equal spec. Frame ranges are checked against the clip when
the mask is built, so that ``predict:300`` on a 128-frame clip fails with the clip length in the message.
"""

from motionsynth.errors import MaskError
from motionsynth.masks.generators import (RngLike, SkeletonLike, empty_mask, full_mask, inbetween_mask, joints_mask,
                                          keyframe_mask, predict_mask, random_mask, validate_mask)
from motionsynth.masks.sampler import TASKS, MaskMixture, MaskSampler
from motionsynth.masks.spec import (EmptyTerm, FullTerm, InbetweenTerm, JointsTerm, KeyframesTerm, MaskSpec, MaskTerm,
                                    PredictTerm, RandomTerm, describe_mask, mask_to_spec, parse_mask)

__all__ = ["MaskError", "RngLike", "SkeletonLike", "empty_mask", "full_mask", "inbetween_mask", "joints_mask",
           "keyframe_mask", "predict_mask", "random_mask", "validate_mask", "TASKS", "MaskMixture", "MaskSampler",
           "EmptyTerm", "FullTerm", "InbetweenTerm", "JointsTerm", "KeyframesTerm", "MaskSpec", "MaskTerm",
           "PredictTerm", "RandomTerm", "describe_mask", "mask_to_spec", "parse_mask"]
