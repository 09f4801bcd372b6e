"""``action-generation``: the ACTOR protocol (FID, accuracy, diversity, multimodality) on Bandai-Namco's labels,
scored by a recogniser trained on real training windows (`motionsynth.evaluation.recognizer`)."""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from motionsynth import metrics
from motionsynth.evaluation.common import (BANDAI_FPS, EvalResult, EvaluationError, Table, bandai_joint_names,
                                           checkpoint_name, clips, even_subsample, expect, labelled_windows,
                                           load_synthesizer, progress_bar)
from motionsynth.evaluation.recognizer import RECOGNIZER_DIR, RETRAIN_COMMAND, load_recognizer

SCORES = ("FID_train", "FID_test", "accuracy", "style_accuracy", "diversity", "multimodality")
CEILING, MEMORISED = "real test windows (ceiling)", "real training windows (memorised data, reference)"
#: Report content: what the features and scores are, and what they may be compared with.
NOTES = ("Features: the recogniser's pooled activations (64 numbers). FID uses the sample covariances; with a few "
         "hundred windows per set it is noisy, so compare rows of this run only.",
         "Diversity: 200 random pairs over all windows; multimodality: 20 random pairs within each action (ACTOR / "
         "Action2Motion definitions in motionsynth.metrics).",
         "The same windows as the synthesis model: Bandai-Namco at 30 fps, clip ids 007-008 of every (content, style) "
         "pair as test, 001-006 as training (a 560-clip subset of the dataset; CC BY-NC 4.0).",
         "Not comparable with published ACTOR figures (other data, recogniser and feature space).")


def _actor_scores(feats, act_logits, sty_logits, act, sty, train_feats, test_feats, seed) -> dict[str, float]:
    return {"FID_train": metrics.frechet_distance(feats, train_feats),
            "FID_test": metrics.frechet_distance(feats, test_feats),
            "accuracy": metrics.recognition_accuracy(act_logits, act),
            "style_accuracy": metrics.recognition_accuracy(sty_logits, sty) if sty_logits is not None else float("nan"),
            "diversity": metrics.diversity(feats, rng=np.random.default_rng(seed)),
            "multimodality": metrics.multimodality(feats, act, rng=np.random.default_rng(seed + 1))}


def _per_label(logits, labels, names) -> dict[str, float]:
    if logits is None:
        return {}
    pred = np.asarray(logits).argmax(axis=1)
    labels = np.asarray(labels)
    return {n: float((pred[labels == i] == i).mean()) if (labels == i).any() else float("nan")
            for i, n in enumerate(names)}


def _scored(rec, features, act, sty, train_f, test_f, seed) -> dict[str, Any]:
    """The ACTOR scores of windows (their `LoadedRecognizer.features`) labelled ``act``/``sty``, with per-label
    accuracies."""
    f, la, ls = features
    return {**_actor_scores(f, la, ls, act, sty, train_f, test_f, seed),
            "per_action": _per_label(la, act, rec.actions), "per_style": _per_label(ls, sty, rec.styles)}


def _check(synth, rec) -> None:
    if list(rec.record.get("joint_names", [])) != list(synth.skeleton.joint_names):
        raise EvaluationError("the recogniser was trained on another skeleton than the checkpoint's")
    missing = [a for a in rec.actions if a not in synth.actions] + [s for s in rec.styles if s not in synth.styles]
    if missing:
        raise EvaluationError(f"the checkpoint does not know the labels {missing} (it knows actions {synth.actions}, "
                              f"styles {synth.styles})")
    if synth.window < rec.window:
        raise EvaluationError(f"the recogniser reads {rec.window}-frame windows; the model's window is {synth.window}")


def action_generation(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 10,
                      seed: int = 0, temperatures: Sequence[float] = (1.0,), recognizer: str | Path | None = None,
                      progress: bool = True) -> EvalResult:
    """The ACTOR protocol on Bandai-Namco's labels: ``samples`` generated windows for every (action, style) pair,
    scored by a recogniser trained on real training windows: FID against training and test features,
    recognition accuracy (action, and style), diversity (200 random pairs) and multimodality (20 pairs per
    action). Real test windows' own scores are the ceiling; randomly chosen real training windows (a model
    that memorised its data) are a reference. ``temperatures`` scales the prior's noise (a sweep gives the
    diversity/accuracy trade-off). ``max_windows`` caps the real test windows (evenly spaced).
    """
    t0 = time.time()
    synth = load_synthesizer(checkpoint, "bandai")
    expect(synth, bandai_joint_names(data_root), BANDAI_FPS, "action-generation")
    rec = load_recognizer(recognizer or RECOGNIZER_DIR)
    test = clips("bandai", "test", data_root, fps=BANDAI_FPS)
    train = clips("bandai", "train", data_root, fps=BANDAI_FPS)
    _check(synth, rec)
    W = rec.window
    test_x, test_a, test_s = labelled_windows(test, W, W // 2, rec.actions, rec.styles)
    pick = even_subsample(len(test_x), max_windows)
    test_x, test_a, test_s = test_x[pick], test_a[pick], test_s[pick]
    train_x, train_a, train_s = labelled_windows(train, W, W // 2, rec.actions, rec.styles)
    test_features = rec.features(test_x)
    test_f, train_f = test_features[0], rec.features(train_x)[0]
    methods: dict[str, dict[str, Any]] = {CEILING: _scored(rec, test_features, test_a, test_s, train_f, test_f, seed)}
    methods[CEILING]["FID_test"] = 0.0  # a set against itself, by definition
    pairs = [(a, s) for a in range(len(rec.actions)) for s in range(len(rec.styles) or 1)]
    n_gen = len(pairs) * samples
    mem = np.random.default_rng(seed).choice(len(train_x), size=min(n_gen, len(train_x)), replace=False)
    methods[MEMORISED] = _scored(rec, rec.features(train_x[mem]), train_a[mem], train_s[mem], train_f, test_f, seed)
    curves = _generate(synth, rec, pairs, samples, seed, temperatures, train_f, test_f, methods, progress)
    curves["real"] = {k: methods[CEILING][k] for k in ("diversity", "accuracy")}
    tables = [Table(f"action-generation (ACTOR protocol) on Bandai-Namco: {samples} generated windows of {W} frames "
                    f"per (action, style) pair = {n_gen} per temperature; {len(test_x)} real test windows",
                    ["method", *SCORES], [[m] + [v[k] for k in SCORES] for m, v in methods.items()], digits=3,
                    note="FID lower = better; accuracy, style accuracy higher = better; diversity and multimodality: "
                         "closer to the real test windows = better.")]
    tables.append(Table("action recognition accuracy per action (generated windows are labelled by their condition)",
                        ["action"] + list(methods), [[a] + [methods[m]["per_action"][a] for m in methods]
                                                     for a in rec.actions], digits=3))
    if rec.styles:
        tables.append(Table("style recognition accuracy per style", ["style"] + list(methods),
                            [[s] + [methods[m]["per_style"][s] for m in methods] for s in rec.styles], digits=3))
    notes = [_recognizer_note(rec, recognizer), *NOTES]
    if max_windows:
        notes.append(f"Real test windows capped at {max_windows} (evenly spaced).")
    data = {"methods": methods, "pairs": len(pairs), "samples_per_pair": samples, "test_windows": len(test_x),
            "train_windows": len(train_x), "recognizer": rec.record.get("test_accuracy")}
    windows_text = [f"real test windows: {len(test_x)} windows of {W} frames, every {W // 2} frames of "
                    f"{len({Path(c.source).name for c in test})} test clips (ids 007-008)",
                    f"real training windows (FID_train reference set): {len(train_x)}, every {W // 2} frames",
                    f"generated: {samples} per (action, style) pair, seed = {seed} * 100003 + pair index, "
                    f"pairs {len(pairs)}, temperatures {list(temperatures)}"]
    return EvalResult("action-generation", "Action- and style-conditioned generation (ACTOR protocol)",
                      checkpoint_name(synth), {"samples": samples, "seed": seed, "temperatures": list(temperatures),
                                               "max_windows": max_windows},
                      windows_text, notes, tables, data, time.time() - t0, curves)


def _generate(synth, rec, pairs, samples, seed, temperatures, train_f, test_f, methods, progress) -> dict[str, list]:
    """Generate and score ``samples`` windows per label pair at each temperature into ``methods``; returns the
    temperature sweep's curves.

    What `generate` does (z from the latent bank where the checkpoint has one) and, for comparison, z from the
    conditional prior of an empty window."""
    W, J = rec.window, synth.skeleton.num_joints
    empty = np.zeros((1, W, J, 3), np.float32)
    curves = {"temperature": [], "diversity": [], "accuracy": [], "FID_test": []}
    sources = [("", synth)]
    if synth.latents is not None:
        sources.append((", conditional prior", replace(synth, latents=None)))
    for temp in temperatures:
        for label, source in sources:
            gen, ga, gs = [], [], []
            for p, (a, s) in enumerate(progress_bar(pairs, f"generate T={temp:g}{label}", progress)):
                a_idx = source.actions.index(rec.actions[a])
                s_idx = source.styles.index(rec.styles[s]) if rec.styles else -1
                out = source.complete_batch(empty, np.zeros((W, J), bool), samples=samples,
                                            seed=seed * 100_003 + p, action=a_idx, style=s_idx, temperature=temp)
                gen.append(out[0])
                ga += [a] * samples
                gs += [s] * samples
            gen_x, ga, gs = np.concatenate(gen), np.array(ga), np.array(gs)
            f, la, ls = rec.features(gen_x)
            name = f"model{label} (temperature {temp:g})"
            methods[name] = {**_actor_scores(f, la, ls, ga, gs if rec.styles else ga, train_f, test_f, seed),
                             "per_action": _per_label(la, ga, rec.actions),
                             "per_style": _per_label(ls, gs, rec.styles)}
            if not label:
                for k in ("diversity", "accuracy", "FID_test"):
                    curves[k].append(methods[name][k])
        curves["temperature"].append(temp)
    return curves


def _recognizer_note(rec, recognizer) -> str:
    acc = rec.record.get("test_accuracy", {})
    train = rec.record.get("train", {})
    return (f"Recogniser: {Path(recognizer or RECOGNIZER_DIR).name} ({train.get('steps')} steps on "
            f"real Bandai-Namco training windows, seed {train.get('seed')}; test accuracy "
            f"{acc.get('action', float('nan')):.3f} action / {(acc.get('style') or float('nan')):.3f} style); retrain "
            f"with: {rec.record.get('retrain', RETRAIN_COMMAND)}")
