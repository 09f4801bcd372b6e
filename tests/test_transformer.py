"""The transformer backbone (`motionsynth.transformer`): the conv networks' interfaces, shapes and invariants,
and the residual gate that knows where each entry stands (`motionsynth.model.where_it_stands`)."""

from __future__ import annotations

import pytest
import torch

from motionsynth.model import CVAE, where_it_stands
from test_model import MASK_SPECS, B, K, batch, labels, tiny


def transformer(window: int = 32, **kw) -> CVAE:
    torch.manual_seed(0)
    return CVAE(tiny(window=window, backbone="transformer", layers=2, **kw)).eval()


def push_modulation(model: CVAE) -> None:
    """A fresh decoder's modulation is zero (every layer the identity): randomise it so that it matters."""
    with torch.no_grad():
        model.decoder.modulation_bias.normal_(std=0.3)
        if model.decoder.modulate is not None:
            model.decoder.modulate.weight.normal_(std=0.3)
        model.decoder.to_pose.weight.normal_(std=0.1)


@pytest.mark.parametrize("spec", MASK_SPECS)
def test_forward_shapes_for_every_task_mask_and_scale(spec: str):
    model = transformer(window=64)
    push_modulation(model)
    T, Z = 64, model.cfg.latent_channels
    series, mask = batch(T, spec)
    action, style = labels([0, 8, -1], [6, -1, 3])
    out = model(series, mask, action, style)
    for path in ("rec", "gen"):
        assert [tuple(o.shape) for o in getattr(out, path)] == [(B, K, T // 8), (B, K, T // 4), (B, K, T // 2), (B, K, T)]
        assert all(torch.isfinite(o).all() and o.abs().max() <= 1.0 for o in getattr(out, path))  # tanh, convex pooling
    for name in ("prior", "posterior"):
        mu, logvar = getattr(out, name)
        assert mu.shape == logvar.shape == (B, Z, T // 8)
    assert model(series, mask, action, style, two_branch=False).gen is None


@pytest.mark.parametrize("spec", MASK_SPECS)
def test_sample_returns_given_entries_unchanged(spec: str):
    model = transformer(window=64, residual=True, generator_spectral_norm=False)
    push_modulation(model)
    series, mask = batch(64, spec, seed=3)
    base = torch.rand(series.shape, generator=torch.Generator().manual_seed(5)) - 0.5
    out = model.sample(series, mask, *labels([1, 2, 3], [0, 1, 2]), generator=torch.Generator().manual_seed(0),
                       base=base)
    given = CVAE.channel_mask(mask).bool()
    assert torch.equal(out[given], series[given])
    if spec != "full":
        assert not torch.allclose(out[~given], base[~given])


def test_a_fresh_residual_transformer_returns_its_base_and_learns_from_there():
    model = transformer(residual=True).train()
    series, mask = batch(32, "inbetween:5:20")
    base = series.clone() * 0.5
    out = model(series, mask, *labels([0, 1, 2], [0, 0, 0]), base=base)
    for scale in out.gen + out.rec:
        T = scale.shape[-1]
        torch.testing.assert_close(scale, torch.nn.functional.adaptive_avg_pool1d(base, T), atol=1e-6, rtol=0)
    loss = sum((o - torch.nn.functional.adaptive_avg_pool1d(series, o.shape[-1])).abs().mean() for o in out.rec)
    loss.backward()
    assert model.decoder.to_pose.weight.grad.abs().sum() > 0
    assert all(p.grad is None or torch.isfinite(p.grad).all() for p in model.parameters())


def test_labels_modulate_only_with_aam():
    series, mask = batch(32, "predict:10")
    outs = {}
    for use_aam in (True, False):
        model = transformer(use_aam=use_aam)
        push_modulation(model)
        outs[use_aam] = [model.sample(series, mask, *labels([a] * B, [0] * B),
                                      generator=torch.Generator().manual_seed(0)) for a in (0, 5)]
    assert not torch.allclose(*outs[True])
    assert torch.equal(*outs[False])


def test_modulation_computed_once_per_label_pair_equals_every_row_its_own():
    model = transformer(residual=True)
    push_modulation(model)
    series, mask = batch(32, "predict:10")
    noise = torch.randn(B, model.cfg.latent_channels, 4)
    action, style = labels([2, 2, 5], [1, 1, -1])
    together = model.sample(series, mask, action, style, base=series.clone(), noise=noise)
    alone = torch.cat([model.sample(series[i:i + 1], mask[i:i + 1], action[i:i + 1], style[i:i + 1],
                                    base=series[i:i + 1].clone(), noise=noise[i:i + 1]) for i in range(B)])
    torch.testing.assert_close(together, alone, atol=1e-4, rtol=0)
    cond = model.decoder.condition(action, style, B, 32, series.device)
    assert cond.modulations[0].shape[0] == 2 and cond.rows.tolist() == [cond.rows[0].item()] * 2 + [cond.rows[2].item()]


def test_where_it_stands_counts_frames_to_the_nearest_given_entry():
    T = 8
    mask = torch.zeros(1, T, 3, dtype=torch.bool)
    mask[0, [0, 5], 0] = True  # joint 0 given at frames 0 and 5; joint 1 at frame 7; joint 2 nowhere
    mask[0, 7, 1] = True
    stands = where_it_stands(mask)
    assert stands.shape == (1, 6, T)
    frames = torch.expm1(stands[0, :3] * torch.log1p(torch.tensor(float(T)))).round()
    assert frames[0].tolist() == [0, 1, 2, 2, 1, 0, 1, 2]
    assert frames[1].tolist() == [7, 6, 5, 4, 3, 2, 1, 0]
    assert frames[2].tolist() == [T] * T  # given nowhere: as far as a window reaches
    assert stands[0, 3:].tolist() == [[1.0] * T, [1.0] * T, [0.0] * T]


@pytest.mark.parametrize("backbone", ["conv", "transformer"])
def test_the_gated_residual_is_zero_on_given_entries(backbone: str):
    """With ``residual_gate`` the decoder's residual vanishes on given entries, so the output is the base there
    before any copy-back; elsewhere a trained gate moves it."""
    torch.manual_seed(0)
    model = CVAE(tiny(backbone=backbone, layers=2, residual=True, residual_gate=True,
                      generator_spectral_norm=False)).eval()
    with torch.no_grad():
        for p in model.decoder.gate.parameters():
            p.normal_()
        model.decoder.to_pose.weight.normal_(std=0.1) if backbone == "transformer" else [
            c.weight.normal_(std=0.1) for c in model.decoder.to_pose]
    series, mask = batch(32, "random:0.5")
    base = series.clone()
    with torch.no_grad():
        residual = model(series, mask, base=base, two_branch=False).rec[-1] - base
    given = CVAE.channel_mask(mask).bool()
    if backbone == "transformer":  # its smoothing runs on the residual, before the gate
        assert residual[given].abs().max() < 1e-6
    assert residual[~given].abs().max() > 1e-3
