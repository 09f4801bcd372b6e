"""The training losses against hand-computed values and closed forms."""

from __future__ import annotations

import math

import pytest
import torch
import torch.nn.functional as F
from torch.distributions import Normal, kl_divergence

from motionsynth import losses as L


def t(*values: float) -> torch.Tensor:
    return torch.tensor(values, dtype=torch.float32)


# ------------------------------------------------------------------------------------------------ KL
def test_gaussian_kl_hand_computed():
    # KL(N(1, 4) || N(0, 1)) = 0.5 * (0 - ln 4 + (4 + 1) / 1 - 1) = 2 - ln 2
    # KL(N(0, 1) || N(2, 4)) = 0.5 * (ln 4 - 0 + (1 + 4) / 4 - 1) = ln 2 + 1/8
    kl = L.gaussian_kl(t(1.0, 0.0), t(math.log(4.0), 0.0), t(0.0, 2.0), t(0.0, math.log(4.0)))
    assert kl.tolist() == pytest.approx([2.0 - math.log(2.0), math.log(2.0) + 0.125], rel=1e-6)


def test_gaussian_kl_matches_torch_distributions():
    g = torch.Generator().manual_seed(0)
    mu_p, mu_q = torch.randn(4, 8, 5, generator=g), torch.randn(4, 8, 5, generator=g)
    lv_p, lv_q = torch.randn(4, 8, 5, generator=g), torch.randn(4, 8, 5, generator=g)
    ours = L.gaussian_kl(mu_p, lv_p, mu_q, lv_q)
    ref = kl_divergence(Normal(mu_p, (0.5 * lv_p).exp()), Normal(mu_q, (0.5 * lv_q).exp()))
    assert ours.shape == ref.shape
    assert (ours - ref).abs().max() < 1e-5
    assert ours.min() >= 0


def test_gaussian_kl_is_zero_for_identical_gaussians():
    g = torch.Generator().manual_seed(1)
    mu, lv = torch.randn(3, 7, generator=g) * 3, torch.randn(3, 7, generator=g) * 2
    assert L.gaussian_kl(mu, lv, mu, lv).abs().max() < 1e-6
    assert L.gaussian_kl(mu, lv, mu + 0.1, lv).min() > 0


def test_prior_width():
    assert L.prior_width(t(0.8)).item() == pytest.approx(0.5)
    # s = 1 / (1 + exp(8 (r - 0.8))): at r = 0.8 + ln(3)/8 it is 1/4, at r = 0.8 - ln(3)/8 it is 3/4
    r = 0.8 + math.log(3.0) / 8
    assert L.prior_width(t(r, 1.6 - r)).tolist() == pytest.approx([0.25, 0.75], rel=1e-6)
    widths = L.prior_width(torch.linspace(0, 1, 11))
    assert (widths[1:] < widths[:-1]).all()  # narrower as more is given
    assert widths[0] == pytest.approx(1 / (1 + math.exp(-6.4)))


def test_kl_reconstructive_is_zero_at_the_fixed_prior():
    ratio = t(0.8, 0.8 + math.log(3.0) / 8)  # s = 0.5 and 0.25
    s = t(0.5, 0.25).view(2, 1, 1)
    posterior = (torch.zeros(2, 4, 3), (2 * torch.log(s)).expand(2, 4, 3))
    assert L.kl_reconstructive(posterior, ratio).abs() < 1e-6
    # against N(0, 1) with s = 0.5: KL(N(0, 1/4) || N(0, 1)) = 0.5 * (ln 4 + 1/4 - 1)
    posterior = (torch.zeros(1, 4, 3), torch.zeros(1, 4, 3))
    expected = 0.5 * (-math.log(0.25) + 0.25 - 1)
    assert L.kl_reconstructive(posterior, t(0.8)).item() == pytest.approx(expected, rel=1e-6)


def test_kl_generative_trains_the_prior_only():
    mu_q, lv_q = t(1.0, -1.0).requires_grad_(), t(0.5, 0.0).requires_grad_()
    mu_p, lv_p = t(0.0, 0.0).requires_grad_(), t(0.0, 0.0).requires_grad_()
    loss = L.kl_generative((mu_q, lv_q), (mu_p, lv_p))
    expected = L.gaussian_kl(mu_q, lv_q, mu_p, lv_p).mean()
    assert loss.item() == pytest.approx(expected.item())
    loss.backward()
    assert mu_q.grad is None and lv_q.grad is None  # stop-gradient on the posterior
    assert mu_p.grad.abs().sum() > 0 and lv_p.grad.abs().sum() > 0


# ------------------------------------------------------------------------------------------------ appearance
def test_downsample_averages():
    x = torch.arange(16.0).view(1, 1, 16)
    assert L.downsample(x, 2).flatten().tolist() == [3.5, 11.5]
    assert L.downsample(x, 16) is x


def test_appearance_loss_unweighted_sums_scale_means():
    target = torch.zeros(2, 3, 16)
    outputs = [torch.full((2, 3, n), float(v)) for n, v in ((2, 1), (4, -2), (8, 3), (16, -4))]
    assert L.appearance_loss(outputs, target).item() == pytest.approx(1 + 2 + 3 + 4)


def test_appearance_loss_counts_only_weighted_entries():
    """Weight 1 on the first half of the frames: values in the second half must not count, whatever they are."""
    target = torch.zeros(1, 2, 16)
    weight = torch.zeros(1, 2, 16)
    weight[..., :8] = 1.0
    outputs = []
    for n, v in ((2, 1.0), (4, 2.0), (8, 3.0), (16, 4.0)):
        o = torch.full((1, 2, n), v)
        o[..., n // 2 :] = 100.0  # unweighted half (the pooled weight is exactly 0 there)
        outputs.append(o)
    loss = L.appearance_loss(outputs, target, weight)
    assert loss.item() == pytest.approx(1 + 2 + 3 + 4)
    outputs[3][..., 8:] = -7.0
    assert L.appearance_loss(outputs, target, weight).item() == pytest.approx(1 + 2 + 3 + 4)
    # the target's unweighted entries do not count either
    target[..., 8:] = 50.0
    assert L.appearance_loss(outputs, target, weight).item() == pytest.approx(1 + 2 + 3 + 4)


def test_appearance_loss_weighted_mean_and_empty_weight():
    target = torch.zeros(1, 1, 8)
    out = torch.arange(1.0, 9.0).view(1, 1, 8)
    weight = torch.zeros(1, 1, 8)
    weight[..., [1, 4, 6]] = 1.0  # values 2, 5, 7
    assert L.appearance_loss([out], target, weight).item() == pytest.approx((2 + 5 + 7) / 3)
    # nothing weighted: zero, not NaN
    assert L.appearance_loss([out], target, torch.zeros_like(weight)).item() == 0.0


def test_appearance_loss_denominators_override():
    """Explicit per-scale denominators (what DDP passes: the global weight sum over the world size)."""
    target = torch.zeros(1, 1, 8)
    out = torch.ones(1, 1, 8)
    weight = torch.ones(1, 1, 8)
    assert L.appearance_loss([out], target, weight, weight_sums=[t(4.0)]).item() == pytest.approx(2.0)


# ------------------------------------------------------------------------------------------------ GAN + classifier
def test_lsgan_losses_at_known_scores():
    assert L.lsgan_generator_loss(t(0.0, 1.0, 2.0)).item() == pytest.approx(2 / 3)
    assert L.lsgan_generator_loss(t(1.0, 1.0)).item() == 0.0
    # 0.5 * (mean((1,0)-1)^2 + mean((0,1))^2) = 0.5 * (0.5 + 0.5)
    assert L.lsgan_discriminator_loss(t(1.0, 0.0), t(0.0, 1.0)).item() == pytest.approx(0.5)
    assert L.lsgan_discriminator_loss(t(1.0, 1.0), t(0.0, 0.0)).item() == 0.0  # a perfect discriminator
    # D says 0.5 everywhere: 0.5 * (0.25 + 0.25)
    assert L.lsgan_discriminator_loss(t(0.5), t(0.5)).item() == pytest.approx(0.25)


def test_feature_matching_loss():
    fake = [t(1.0, 2.0).requires_grad_(), t(0.0).requires_grad_()]
    real = [t(0.0, 0.0).requires_grad_(), t(3.0).requires_grad_()]
    loss = L.feature_matching_loss(fake, real)
    assert loss.item() == pytest.approx((1.5 + 3.0) / 2)
    loss.backward()
    assert all(r.grad is None for r in real) and all(f.grad is not None for f in fake)


def test_classifier_loss_ignores_unknown_labels():
    logits = torch.tensor([[2.0, 0.0, 0.0], [0.0, 0.0, 50.0], [0.0, 1.0, 0.0]], requires_grad=True)
    labels = torch.tensor([0, -1, 1])  # the second window would cost ~50 if it counted
    ce = lambda row, k: -torch.log_softmax(logits[row].detach(), 0)[k].item()
    assert L.classifier_loss(logits, labels).item() == pytest.approx((ce(0, 0) + ce(2, 1)) / 2)
    logits_changed = logits.detach().clone()
    logits_changed[1] = torch.tensor([-9.0, 9.0, 3.0])
    assert L.classifier_loss(logits_changed, labels).item() == pytest.approx((ce(0, 0) + ce(2, 1)) / 2)
    L.classifier_loss(logits, labels).backward()
    assert logits.grad[1].abs().sum() == 0 and logits.grad[0].abs().sum() > 0


def test_classifier_loss_without_labels_is_zero_and_differentiable():
    """No known label: 0, still part of the graph, so DDP sees a gradient (of zeros) for every parameter."""
    logits = torch.randn(4, 3, requires_grad=True)
    loss = L.classifier_loss(logits, torch.full((4,), -1))
    assert loss.item() == 0.0 and not torch.isnan(loss)
    loss.backward()
    assert logits.grad is not None and logits.grad.abs().sum() == 0


def test_classifier_loss_count_override():
    logits = torch.zeros(2, 4)
    labels = torch.tensor([1, -1])
    # one known label of loss ln 4; divided by an explicit count of 2 (DDP: global count / world size)
    assert L.classifier_loss(logits, labels, count=t(2.0)).item() == pytest.approx(math.log(4) / 2)


def test_velocity_loss_hand_computed():
    """One channel, T = 4: output 0 1 3 6 (steps 1 2 3) against target 0 0 0 0; at T/2 the averages 0.5 4.5
    (step 4). Sum over scales: 2 + 4 = 6; weighted, only steps between two weighted frames count."""
    out = torch.tensor([[[0.0, 1.0, 3.0, 6.0]]])
    target = torch.zeros(1, 1, 4)
    coarse = F.avg_pool1d(out, 2)
    assert L.velocity_loss([coarse, out], target).item() == pytest.approx(4.0 + 2.0)
    w = torch.tensor([[[1.0, 1.0, 0.0, 1.0]]])
    assert L.velocity_loss([out], target, weight=w).item() == pytest.approx(1.0)  # only the step 0 -> 1
    shifted = target + 5.0  # a constant offset has no velocity
    assert L.velocity_loss([out], shifted).item() == pytest.approx(L.velocity_loss([out], target).item())


def test_speed_loss_compares_mean_speeds_on_missing_frames_only():
    """Joint 0 moves 1 unit a frame along x in the output and 2 along z in the target: speeds 1 and 2, whatever
    the direction, so the loss is 1; joint 1 is given everywhere and does not count."""
    T = 5
    out = torch.zeros(1, 6, T)
    target = torch.zeros(1, 6, T)
    out[0, 0] = torch.arange(T, dtype=torch.float32)
    target[0, 2] = 2 * torch.arange(T, dtype=torch.float32)
    target[0, 3] = 10 * torch.arange(T, dtype=torch.float32)  # joint 1 differs wildly, but is given
    missing = torch.zeros(1, 6, T)
    missing[0, :3] = 1.0
    assert L.speed_loss(out, target, missing).item() == pytest.approx(1.0)
    assert L.speed_loss(out, target, torch.zeros_like(missing)).item() == 0.0  # nothing missing: nothing to hold
    phase = torch.zeros(1, 6, T)
    phase[0, 0] = torch.arange(T, dtype=torch.float32) + 3.0  # same speed, another place: no loss
    assert L.speed_loss(phase, out, missing).item() == pytest.approx(0.0)
