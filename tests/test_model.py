"""The CVAE, discriminators and classifier: shapes for every task mask and output scale, given entries kept
exactly, spectral normalisation everywhere, ablation switches, seeded sampling."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch
import torch.nn as nn
import torch.nn.functional as F
from torch.nn.utils import parametrize
from torch.nn.utils.parametrizations import _SpectralNorm

from motionsynth.config import ModelConfig
from motionsynth.formats.expmap import CMU_SKELETON
from motionsynth.masks import parse_mask
from motionsynth.model import CVAE, ActionClassifier, Discriminator, LatentBank, one_hot

J = CMU_SKELETON.num_joints
K = 3 * J
B = 3
# The task masks of the brief; inbetween:10:30 and joints:...@5-40 need at least 41 frames, hence T = 64 there.
MASK_SPECS = ["predict:10", "predict:10:backward", "inbetween:10:30", "keyframes:8", "joints:left_arm@5-40",
              "random:0.5", "empty", "full"]


def tiny(window: int = 32, **kw) -> ModelConfig:
    return ModelConfig(window=window, num_joints=J, widths=(16, 32), latent_channels=8, num_actions=9, num_styles=7,
                       disc_width=16, **kw)


def batch(window: int, spec: str = "random:0.5", seed: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    """A (B, K, T) series in (-1, 1) and a (B, T, J) mask built from ``spec``."""
    g = torch.Generator().manual_seed(seed)
    series = torch.rand(B, K, window, generator=g) * 1.6 - 0.8
    rng = np.random.default_rng(seed)
    mask = np.stack([parse_mask(spec, window, CMU_SKELETON, rng=rng) for _ in range(B)])
    return series, torch.from_numpy(mask)


def labels(actions: list[int], styles: list[int]) -> tuple[torch.Tensor, torch.Tensor]:
    return torch.tensor(actions), torch.tensor(styles)


@pytest.fixture(scope="module")
def model64() -> CVAE:
    torch.manual_seed(0)
    return CVAE(tiny(window=64)).eval()


@pytest.mark.parametrize("spec", MASK_SPECS)
def test_forward_shapes_for_every_task_mask_and_scale(model64: CVAE, spec: str):
    T, Z = 64, model64.cfg.latent_channels
    series, mask = batch(T, spec)
    assert mask.shape == (B, T, J)
    action, style = labels([0, 8, -1], [6, -1, 3])
    out = model64(series, mask, action, style, base=series.clone())
    for path in ("rec", "gen"):
        assert [tuple(o.shape) for o in getattr(out, path)] == [(B, K, T // 8), (B, K, T // 4), (B, K, T // 2), (B, K, T)]
        assert all(torch.isfinite(o).all() for o in getattr(out, path))
        # tanh outputs (the last one smoothed by a convex kernel) stay inside (-1, 1)
        assert all(o.abs().max() <= 1.0 for o in getattr(out, path))
    for name in ("prior", "posterior"):
        mu, logvar = getattr(out, name)
        assert mu.shape == logvar.shape == (B, Z, T // 8)
        assert logvar.min() >= -10.0 and logvar.max() <= 10.0  # clamped
    one_branch = model64(series, mask, action, style, two_branch=False)
    assert one_branch.gen is None and len(one_branch.rec) == 4
    sample = model64.sample(series, mask, action, style, generator=torch.Generator().manual_seed(1))
    assert sample.shape == (B, K, T) and torch.isfinite(sample).all()


@pytest.mark.parametrize("spec", MASK_SPECS)
@pytest.mark.parametrize("residual", [False, True])
def test_sample_returns_given_entries_unchanged(spec: str, residual: bool):
    torch.manual_seed(0)
    model = CVAE(tiny(window=64, residual=residual)).eval()
    series, mask = batch(64, spec, seed=3)
    base = torch.rand(series.shape, generator=torch.Generator().manual_seed(5)) - 0.5
    out = model.sample(series, mask, *labels([1, 2, 3], [0, 1, 2]), generator=torch.Generator().manual_seed(0),
                       base=base)
    given = CVAE.channel_mask(mask).bool()
    assert torch.equal(out[given], series[given])  # bit for bit
    if spec == "full":
        assert torch.equal(out, series)
    if spec != "full":  # the missing entries are synthesised, not copied from the (unseen) input
        assert not torch.allclose(out[~given], series[~given])


def test_channel_mask_layout():
    """Joint j owns channels 3j, 3j+1, 3j+2 (x, y, z) of the series."""
    mask = torch.zeros(1, 4, J, dtype=torch.bool)
    mask[0, 2, 5] = True
    m = CVAE.channel_mask(mask)
    assert m.shape == (1, K, 4)
    assert m.sum() == 3 and m[0, 15:18, 2].tolist() == [1.0, 1.0, 1.0]


def test_residual_model_adds_a_scaled_residual_to_its_base():
    """Residual outputs are base + scale * tanh(...): with the scales at 0 the model returns the smoothed base
    on the missing entries, whatever the network; with other scales it departs from it."""
    torch.manual_seed(0)
    model = CVAE(tiny(residual=True)).eval()
    series, mask = batch(32, "random:0.5", seed=1)
    base = torch.rand(series.shape, generator=torch.Generator().manual_seed(2)) - 0.5
    sample = lambda: model.sample(series, mask, generator=torch.Generator().manual_seed(0), base=base)
    with torch.no_grad():
        model.decoder.residual_scale.zero_()
    smoothed = F.conv1d(F.pad(base, (1, 1), mode="replicate"), torch.tensor([[[0.25, 0.5, 0.25]]]).repeat(K, 1, 1),
                        groups=K)
    m = CVAE.channel_mask(mask)
    assert (sample() - (m * series + (1 - m) * smoothed)).abs().max() < 1e-6
    with torch.no_grad():
        model.decoder.residual_scale.fill_(0.5)
    assert (sample() - (m * series + (1 - m) * smoothed)).abs().max() > 1e-3
    # a non-residual model ignores the base altogether
    torch.manual_seed(0)
    plain = CVAE(tiny(residual=False)).eval()
    outs = [plain.sample(series, mask, generator=torch.Generator().manual_seed(0), base=b) for b in (base, -base)]
    assert torch.equal(*outs)


def _sn_layers(module: nn.Module) -> list[nn.Module]:
    layers = [m for m in module.modules() if isinstance(m, (nn.Conv1d, nn.Linear))]
    for m in layers:
        assert parametrize.is_parametrized(m, "weight"), f"{type(m).__name__} without a parametrized weight"
        kinds = [type(p) for p in m.parametrizations.weight]
        assert kinds == [_SpectralNorm], f"{m}: parametrizations {kinds}"
    return layers


@pytest.mark.parametrize("use_aam,use_attention,residual", [(True, True, False), (False, False, True)])
def test_spectral_norm_on_every_conv_and_linear(use_aam: bool, use_attention: bool, residual: bool):
    cfg = tiny(use_aam=use_aam, use_attention=use_attention, residual=residual)
    cvae, disc, cls = CVAE(cfg), Discriminator(cfg), ActionClassifier(cfg, cfg.num_actions)
    n_cvae, n_disc, n_cls = len(_sn_layers(cvae)), len(_sn_layers(disc)), len(_sn_layers(cls))
    assert n_cvae > 20 and n_disc > 5 and n_cls > 5
    assert any(isinstance(m, nn.Linear) for m in cls.modules())


def test_generator_without_spectral_norm_starts_at_its_base():
    """The cpu preset's switch: encoder and decoder plain (the discriminators and classifier keep spectral
    norm), and a residual decoder whose output layers start at zero returns the smoothed base exactly."""
    cfg = tiny(residual=True, generator_spectral_norm=False)
    torch.manual_seed(0)
    cvae = CVAE(cfg).eval()
    assert not any(parametrize.is_parametrized(m) for m in cvae.modules())
    assert len(_sn_layers(Discriminator(cfg))) > 5 and len(_sn_layers(ActionClassifier(cfg, cfg.num_actions))) > 5
    series, mask = batch(32, "predict:10", seed=3)
    base = torch.rand(series.shape, generator=torch.Generator().manual_seed(4)) - 0.5
    smoothed = F.conv1d(F.pad(base, (1, 1), mode="replicate"), torch.tensor([[[0.25, 0.5, 0.25]]]).repeat(K, 1, 1),
                        groups=K)
    m = CVAE.channel_mask(mask)
    out = cvae.sample(series, mask, generator=torch.Generator().manual_seed(0), base=base)
    assert (out - (m * series + (1 - m) * smoothed)).abs().max() < 1e-6
    # ... and it learns: one optimiser step moves the output layers off zero
    opt = torch.optim.Adam(cvae.parameters(), lr=1e-3)
    rec = cvae.train()(series, mask, base=base).rec[-1]
    (rec - series).abs().mean().backward()
    opt.step()
    assert cvae.decoder.to_pose[-1].weight.abs().max() > 0


def test_spectral_norm_bounds_the_largest_singular_value():
    """A layer whose raw weight is scaled up still acts with spectral norm ~1 once power iteration converges."""
    torch.manual_seed(0)
    disc = Discriminator(tiny()).train()
    conv = disc.blocks[1].conv1  # (2w, w, 3) conv, reshaped to a (2w, 3w) matrix by spectral_norm
    with torch.no_grad():  # add a dominant direction of singular value ~6, so that power iteration converges fast
        w = conv.parametrizations.weight.original
        u, v = torch.randn(w.shape[0]), torch.randn(w[0].numel())
        w.add_(6.0 * torch.outer(u / u.norm(), v / v.norm()).view_as(w))
    for _ in range(30):  # every access in training mode runs one power iteration
        _ = conv.weight
    conv.eval()
    sigma = torch.linalg.matrix_norm(conv.weight.detach().reshape(conv.weight.shape[0], -1), ord=2)
    assert sigma == pytest.approx(1.0, abs=1e-3)
    raw = torch.linalg.matrix_norm(conv.parametrizations.weight.original.detach().reshape(conv.weight.shape[0], -1),
                                   ord=2)
    assert raw > 5.0


@pytest.mark.parametrize("switch", [dict(use_aam=False), dict(use_attention=False), dict(residual=True),
                                    dict(residual=False), dict(use_aam=False, use_attention=False, residual=True)])
def test_ablation_switches_build_and_run(switch: dict):
    torch.manual_seed(0)
    cfg = tiny(**switch)
    model = CVAE(cfg)
    has_attention = any(type(m).__name__ == "Attention" for m in model.modules())
    assert has_attention == cfg.use_attention
    aam = [m for m in model.modules() if type(m).__name__ == "ActionAdaptiveModulation"]
    assert aam and all(m.enabled == cfg.use_aam for m in aam)
    assert (model.decoder.residual_scale is not None) == cfg.residual
    series, mask = batch(32, "predict:10")
    action, style = labels([0, 1, 2], [0, 1, 2])
    out = model(series, mask, action, style, base=series.clone())
    loss = sum(o.abs().mean() for o in out.rec + out.gen) + out.prior[0].pow(2).mean()
    loss.backward()
    grads = [p.grad for p in model.parameters()]
    assert all(g is not None and torch.isfinite(g).all() for g in grads)
    sample = model.sample(series, mask, action, style, base=series.clone())
    assert sample.shape == series.shape and torch.isfinite(sample).all()


def test_labels_modulate_only_with_aam():
    """Action/style labels reach the decoder through AAM; with AAM off the output ignores them."""
    series, mask = batch(32, "predict:10")
    outs = {}
    for use_aam in (True, False):
        torch.manual_seed(0)
        model = CVAE(tiny(use_aam=use_aam)).eval()
        with torch.no_grad():  # a fresh model's AAM starts near identity; push it so labels matter visibly
            for m in model.modules():
                if type(m).__name__ == "ActionAdaptiveModulation" and m.enabled:
                    m.gamma.parametrizations.weight.original.normal_()
        outs[use_aam] = [model.sample(series, mask, *labels([a] * B, [0] * B),
                                      generator=torch.Generator().manual_seed(0)) for a in (0, 5)]
    assert not torch.allclose(*outs[True])
    assert torch.equal(*outs[False])


def test_same_seed_same_samples():
    torch.manual_seed(0)
    model = CVAE(tiny()).eval()
    series, mask = batch(32, "inbetween:5:20")
    run = lambda seed, temperature=1.0: model.sample(series, mask, generator=torch.Generator().manual_seed(seed),
                                                     temperature=temperature)
    assert torch.equal(run(7), run(7))
    assert not torch.allclose(run(7), run(8))
    # temperature 0 is the prior mean: the seed no longer matters
    assert torch.equal(run(7, 0.0), run(8, 0.0))
    # and the same seed builds the same network
    torch.manual_seed(0)
    again = CVAE(tiny()).eval()
    same = again.sample(series, mask, generator=torch.Generator().manual_seed(7))
    assert torch.equal(same, run(7))


def test_discriminator_and_classifier_shapes():
    torch.manual_seed(0)
    cfg = tiny()
    disc, cls = Discriminator(cfg), ActionClassifier(cfg, cfg.num_actions)
    series, _ = batch(32)
    action, style = labels([0, -1, 8], [1, 2, -1])
    feats = disc.features(series, action, style)
    assert [tuple(f.shape) for f in feats] == [(B, 16, 32), (B, 32, 16), (B, 32, 8), (B, 32, 4), (B, 4)]
    assert disc(series, action, style).shape == (B, 32 // 8)
    assert cls(series).shape == (B, 9)
    assert cls.embed(series).shape == (B, 32)


def test_one_hot_minus_one_is_no_label():
    oh = one_hot(torch.tensor([2, -1, 0]), 4, 3, torch.device("cpu"))
    assert oh.tolist() == [[0, 0, 1, 0], [0, 0, 0, 0], [1, 0, 0, 0]]
    assert one_hot(None, 4, 2, torch.device("cpu")).abs().sum() == 0
    assert one_hot(torch.tensor([0, 1]), 0, 2, torch.device("cpu")).shape == (2, 0)


def test_window_must_divide_by_eight():
    with pytest.raises(ValueError, match="divisible by 8"):
        replace(tiny(), window=30)
    with pytest.raises(ValueError, match="divisible by 8"):
        ModelConfig(window=36)


# ---------------------------------------------------------------------------------------------- latent bank
def bank(n_per: dict[tuple[int, int], int], Z: int = 4, t: int = 2) -> LatentBank:
    """A bank whose codes' means are their index, so that draws can be traced back."""
    labels = [pair for pair, n in n_per.items() for _ in range(n)]
    mu = torch.arange(len(labels), dtype=torch.float32)[:, None, None].expand(-1, Z, t).clone()
    return LatentBank(mu, torch.full_like(mu, -2.0), torch.tensor([a for a, _ in labels]),
                      torch.tensor([s for _, s in labels]))


def test_latent_bank_draws_codes_with_the_requested_labels():
    b = bank({(0, 0): 3, (0, 1): 2, (1, 0): 4, (-1, -1): 1})
    assert b.candidates(0, 1).tolist() == [3, 4]
    assert b.candidates(1).tolist() == [5, 6, 7, 8]
    assert b.candidates(1, 1).tolist() == [5, 6, 7, 8]  # no code has both: those with the action
    assert b.candidates(5).tolist() == list(range(10))  # an action without codes: every code
    assert b.candidates().tolist() == list(range(10))
    mu, logvar = b.draw(200, 0, 0, generator=torch.Generator().manual_seed(0))
    assert mu.shape == logvar.shape == (200, 4, 2)
    assert set(mu[:, 0, 0].long().tolist()) == {0, 1, 2}  # all of them, and only them
    again = b.draw(200, 0, 0, generator=torch.Generator().manual_seed(0))[0]
    torch.testing.assert_close(mu, again)


def test_latent_bank_round_trips_through_tensors_and_refuses_bad_shapes():
    b = bank({(2, -1): 3})
    tensors = b.to_tensors()
    assert sorted(tensors) == ["latents.action", "latents.logvar", "latents.mu", "latents.style"]
    back = LatentBank.from_tensors({**tensors, "model.x": torch.zeros(1)})
    for k in ("mu", "logvar", "action", "style"):
        torch.testing.assert_close(getattr(back, k), getattr(b, k))
    assert LatentBank.from_tensors({"model.x": torch.zeros(1)}) is None
    with pytest.raises(ValueError, match="do not fit"):
        LatentBank(b.mu, b.logvar[:2], b.action, b.style)


def test_sample_from_a_given_prior_uses_its_gaussian():
    """``prior`` replaces the conditional prior: at temperature 0 two different priors give different outputs,
    and the conditional prior's own Gaussian, passed in, gives the ordinary synthesis."""
    torch.manual_seed(0)
    model = CVAE(tiny()).eval()
    for conv in model.decoder.to_pose:  # a decoder that does something with z
        torch.nn.init.normal_(conv.weight, std=0.3)
    x = torch.rand(B, K, 32) * 2 - 1
    mask = torch.zeros(B, 32, J, dtype=torch.bool)
    mask[:, :10] = True  # given frames, whose conditional prior would differ between x and x / 2
    zero = (torch.zeros(B, 8, 4), torch.zeros(B, 8, 4))
    one = (torch.ones(B, 8, 4), torch.zeros(B, 8, 4))
    a = model.sample(x, mask, temperature=0.0, prior=zero)
    c = model.sample(x, mask, temperature=0.0, prior=one)
    assert (a - c).abs().max() > 1e-3  # the given prior's mean is what is decoded
    # And not the conditional prior: its mean, passed as the prior, gives the ordinary synthesis.
    feats = model.encoder.features(x * model.channel_mask(mask), mask.float().transpose(1, 2))
    own = model.encoder.gaussian(model.encoder.prior_head, feats[-1])
    torch.testing.assert_close(model.sample(x, mask, temperature=0.0, prior=own), model.sample(x, mask, temperature=0.0))
    assert (model.sample(x, mask, temperature=0.0, prior=zero) - model.sample(x, mask, temperature=0.0)).abs().max() > 1e-3
    mu, logvar = model.posterior(x, mask)
    assert mu.shape == logvar.shape == (B, 8, 4)


def _push_modulation(model: CVAE) -> None:
    """A fresh model's AAM starts near identity: push its convolutions so that labels change the output."""
    with torch.no_grad():
        for m in model.modules():
            if type(m).__name__ == "ActionAdaptiveModulation" and m.enabled:
                m.gamma.parametrizations.weight.original.normal_()
                m.beta.parametrizations.weight.original.normal_()


def test_modulation_computed_once_per_label_pair_equals_every_row_its_own():
    """The decoder modulates each row with the AAM of its own labels, whether the batch shares one label pair,
    holds several (computed once per distinct pair) or is decoded row by row."""
    torch.manual_seed(0)
    model = CVAE(tiny(residual=True)).eval()
    _push_modulation(model)
    series, mask = batch(32, "predict:10")
    noise = torch.randn(B, model.cfg.latent_channels, 4)
    action, style = labels([2, 2, 5], [1, 1, -1])  # rows 0 and 1 share a pair
    together = model.sample(series, mask, action, style, base=series.clone(), noise=noise)
    alone = torch.cat([model.sample(series[i:i + 1], mask[i:i + 1], action[i:i + 1], style[i:i + 1],
                                    base=series[i:i + 1].clone(), noise=noise[i:i + 1]) for i in range(B)])
    torch.testing.assert_close(together, alone, atol=1e-4, rtol=0)
    cond = model.decoder.condition(action, style, B, 32, series.device)
    assert cond.rows.tolist()[0] == cond.rows.tolist()[1] != cond.rows.tolist()[2]
    assert cond.modulations[0][0][0].shape[0] == 2  # two distinct pairs, not three rows
    assert model.decoder.condition(action[:1].repeat(B), style[:1].repeat(B), B, 32, series.device).rows is None
    # a precomputed condition (what Synthesizer caches per label pair) gives the same samples
    shared = model.decoder.condition(action[:1], style[:1], 1, 32, series.device)
    torch.testing.assert_close(
        model.sample(series, mask, action[:1].repeat(B), style[:1].repeat(B), base=series.clone(), noise=noise,
                     condition=shared),
        model.sample(series, mask, action[:1].repeat(B), style[:1].repeat(B), base=series.clone(), noise=noise))


def test_encoder_runs_once_per_distinct_input_row_with_the_same_result():
    from motionsynth.model import distinct_rows

    torch.manual_seed(0)
    model = CVAE(tiny()).eval()
    series, mask = batch(32, "random:0.5")
    mj = mask.float().transpose(1, 2)
    rows = torch.tensor([0, 1, 0, 2, 1])  # five rows, three distinct
    calls = []

    def features(x, m):
        calls.append(len(x))
        return model.encoder.features(x, m)

    with torch.no_grad():
        deduped = distinct_rows(features, series[rows], mj[rows])
        direct = model.encoder.features(series[rows], mj[rows])
        same = distinct_rows(features, series[[1, 1, 1]], mj[[1, 1, 1]])
    assert calls == [3, 1]
    for a, b in zip(deduped, direct):
        torch.testing.assert_close(a, b, atol=1e-4, rtol=0)
    for a, b in zip(same, direct):
        torch.testing.assert_close(a, b[[1, 4, 1]], atol=1e-4, rtol=0)


def test_both_branches_in_one_decoder_pass_equal_two_passes():
    torch.manual_seed(0)
    model = CVAE(tiny(residual=True)).eval()
    _push_modulation(model)
    series, mask = batch(32, "inbetween:5:20")
    action, style = labels([0, 3, -1], [2, -1, 2])
    z = torch.randn(B, model.cfg.latent_channels, 4)
    eps = (z, torch.randn_like(z))
    with torch.no_grad():
        out = model(series, mask, action, style, noise=eps, base=series.clone())
        m = CVAE.channel_mask(mask)
        visible_in = series * m + series.clone() * (1 - m)
        feats = model.encoder.features(visible_in, mask.float().transpose(1, 2))
        cond = model.decoder.condition(action, style, B, 32, series.device)
        mu, logvar = model.encoder.gaussian(model.encoder.prior_head, feats[-1])
        gen = model.decoder(mu + eps[1] * torch.exp(0.5 * logvar), feats, cond, series.clone())
    for a, b in zip(out.gen, gen):
        torch.testing.assert_close(a, b, atol=1e-4, rtol=0)
