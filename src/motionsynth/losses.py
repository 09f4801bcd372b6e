"""The training losses of the two-branch CVAE, one function each, named as in DESIGN.md.

All reductions are means, so loss weights do not depend on batch size, window or joint count.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def gaussian_kl(mu_p: torch.Tensor, logvar_p: torch.Tensor, mu_q: torch.Tensor, logvar_q: torch.Tensor) -> torch.Tensor:
    """Element-wise KL(P || Q) of diagonal Gaussians P = N(mu_p, exp(logvar_p)), Q = N(mu_q, exp(logvar_q)):
    0.5 * (logvar_q - logvar_p + (exp(logvar_p) + (mu_p - mu_q)^2) / exp(logvar_q) - 1)."""
    return 0.5 * (logvar_q - logvar_p + (logvar_p.exp() + (mu_p - mu_q) ** 2) / logvar_q.exp() - 1.0)


def prior_width(visible_ratio: torch.Tensor) -> torch.Tensor:
    """s_m = 1 / (1 + exp(8 (visible_ratio - 0.8))): the fixed prior of the reconstructive path narrows as more
    of the series is given, so that z carries less when little is missing."""
    return torch.sigmoid(-8.0 * (visible_ratio - 0.8))


def kl_reconstructive(posterior: tuple[torch.Tensor, torch.Tensor], visible_ratio: torch.Tensor) -> torch.Tensor:
    """KL(N(0, s_m^2) || q(z | missing part)), mean over elements; visible_ratio is (B,)."""
    mu_q, logvar_q = posterior
    s = prior_width(visible_ratio).clamp(min=1e-3).view(-1, *([1] * (mu_q.dim() - 1)))
    logvar_s = (2 * torch.log(s)).expand_as(mu_q)
    return gaussian_kl(torch.zeros_like(mu_q), logvar_s, mu_q, logvar_q).mean()


def kl_generative(posterior: tuple[torch.Tensor, torch.Tensor], prior: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
    """KL(stopgrad(q) || p(z | visible part)): the conditional prior learns to cover the posterior."""
    mu_q, logvar_q = posterior
    return gaussian_kl(mu_q.detach(), logvar_q.detach(), *prior).mean()


def series_to_positions(series: torch.Tensor, mean: torch.Tensor, scale: torch.Tensor, root: int) -> torch.Tensor:
    """(B, 3J, T) normalised model series -> (B, 3J, T) joint positions in metres, relative to the anchor's
    ground point (the inverse of the dataset's features, differentiable and linear). ``mean`` and ``scale`` are
    the normaliser's (J, 3) arrays as tensors.

    The appearance loss is taken on these positions rather than on the normalised features: there, the root's
    three channels (whose error moves every joint) weigh as much as any other three, and their normalisation
    scale is the largest of all, so a model trained on features all but ignores the trajectory that dominates
    MPJPE."""
    B, K, T = series.shape
    feats = (series * scale.reshape(1, K, 1) + mean.reshape(1, K, 1)).view(B, K // 3, 3, T)
    relative = torch.ones(K // 3, device=series.device, dtype=series.dtype)
    relative[root] = 0.0
    return (feats + feats[:, root : root + 1] * relative.view(1, -1, 1, 1)).reshape(B, K, T)


def downsample(series: torch.Tensor, length: int) -> torch.Tensor:
    """(B, C, T) -> (B, C, length) by averaging, the ground truth of the coarser output scales."""
    return series if series.shape[-1] == length else F.adaptive_avg_pool1d(series, length)


def appearance_loss(outputs: list[torch.Tensor], target: torch.Tensor, weight: torch.Tensor | None = None,
                    weight_sums: list[torch.Tensor] | None = None) -> torch.Tensor:
    """Multi-scale L1: sum over output scales of the mean |output - down-sampled target|.

    Args:
        outputs: the decoder's (B, K, T_s) series.
        target: (B, K, T) ground truth.
        weight: optional (B, K, T) entry weights in [0, 1] (the channel mask for the generative path, so only
            given entries count); averaged over the weighted entries.
        weight_sums: optional denominators, one per output, instead of this batch's summed (down-sampled)
            weights. Under DDP each rank passes the global sums divided by the world size, so that the ranks'
            average is the loss of the whole global batch rather than a mean of per-rank means.
    """
    scales = [(out, downsample(target, out.shape[-1]), None if weight is None else downsample(weight, out.shape[-1]))
              for out in outputs]
    return _l1_over_scales(scales, weight_sums)


def velocity_weights(weight: torch.Tensor, length: int) -> torch.Tensor:
    """(B, K, length - 1) weights of the frame-to-frame differences at one output scale: both frames weighted."""
    w = downsample(weight, length)
    return w[..., 1:] * w[..., :-1]


def velocity_loss(outputs: list[torch.Tensor], target: torch.Tensor, weight: torch.Tensor | None = None,
                  weight_sums: list[torch.Tensor] | None = None) -> torch.Tensor:
    """Multi-scale L1 on frame-to-frame differences: sum over scales of the mean |diff(output) - diff(target)|,
    the target down-sampled to each scale first. With ``weight`` (B, K, T) only differences between two weighted
    frames count (the given entries of the generative path); ``weight_sums`` replace this batch's summed
    `velocity_weights` as denominators (under DDP, as in `appearance_loss`)."""
    diff = lambda y: y[..., 1:] - y[..., :-1]
    scales = [(diff(out), diff(downsample(target, out.shape[-1])),
               None if weight is None else velocity_weights(weight, out.shape[-1])) for out in outputs]
    return _l1_over_scales(scales, weight_sums)


def _l1_over_scales(scales: list[tuple[torch.Tensor, torch.Tensor, torch.Tensor | None]],
                    weight_sums: list[torch.Tensor] | None) -> torch.Tensor:
    """Sum over (output, target, weight or None) triples of the (weighted) mean absolute difference."""
    total = scales[0][1].new_zeros(())
    for s, (out, target, w) in enumerate(scales):
        err = (out - target).abs()
        if w is None:
            total = total + err.mean()
        else:
            denominator = w.sum() if weight_sums is None else weight_sums[s]
            total = total + (err * w).sum() / denominator.clamp(min=1.0)
    return total


def speed_loss(output: torch.Tensor, target: torch.Tensor, missing: torch.Tensor,
               count: torch.Tensor | None = None) -> torch.Tensor:
    """Mean over (window, joint) of |mean speed of output - mean speed of target| over the frames where the
    joint is missing (at both ends of the step); output and target (B, 3J, T) positions, missing (B, 3J, T) in
    [0, 1]. The mean is over the (window, joint) pairs missing at some step, or ``count`` of them (under DDP:
    the global number over the world size; see `speed_pairs`).

    The exact continuation of a motion is uncertain, its speed much less so (a walker keeps walking); an L1 on
    the values alone lets samples lose a little speed in every window, which compounds into a standstill when
    windows are chained (measured: 18 % per window on the CPU model)."""
    B, K, T = output.shape
    speed = lambda y: (y[..., 1:] - y[..., :-1]).view(B, K // 3, 3, T - 1).norm(dim=2)  # (B, J, T-1)
    w = _joint_steps(missing)
    steps = w.sum(dim=-1)
    mean_speed = lambda y: (speed(y) * w).sum(dim=-1) / steps.clamp(min=1.0)
    err = (mean_speed(output) - mean_speed(target)).abs()
    has = (steps > 0).float()
    return (err * has).sum() / (has.sum() if count is None else count).clamp(min=1.0)


def _joint_steps(missing: torch.Tensor) -> torch.Tensor:
    """(B, J, T - 1): 1 where a joint is missing at both ends of a step, from a (B, 3J, T) channel mask."""
    B, K, T = missing.shape
    joint_missing = missing.view(B, K // 3, 3, T).amin(dim=2)
    return joint_missing[..., 1:] * joint_missing[..., :-1]


def speed_pairs(missing: torch.Tensor) -> torch.Tensor:
    """The number of (window, joint) pairs `speed_loss` averages over."""
    return (_joint_steps(missing).sum(dim=-1) > 0).sum()


def lsgan_generator_loss(fake_scores: torch.Tensor) -> torch.Tensor:
    """Least-squares GAN, generator side: mean (D(fake) - 1)^2."""
    return ((fake_scores - 1.0) ** 2).mean()


def lsgan_discriminator_loss(real_scores: torch.Tensor, fake_scores: torch.Tensor) -> torch.Tensor:
    """Least-squares GAN, discriminator side: 0.5 * (mean (D(real) - 1)^2 + mean D(fake)^2)."""
    return 0.5 * (((real_scores - 1.0) ** 2).mean() + (fake_scores ** 2).mean())


def feature_matching_loss(fake_features: list[torch.Tensor], real_features: list[torch.Tensor]) -> torch.Tensor:
    """Mean L1 between D_rec's intermediate activations on reconstructed and (detached) real series."""
    return sum((f - r.detach()).abs().mean() for f, r in zip(fake_features, real_features)) / len(fake_features)


def classifier_loss(logits: torch.Tensor, labels: torch.Tensor, count: torch.Tensor | None = None) -> torch.Tensor:
    """Cross-entropy over windows with a known label (label -1 = unknown, ignored), averaged over those windows
    (or divided by ``count``: under DDP the global number of known labels over the world size).

    Without any known label it is 0 but still a function of ``logits``, so that every parameter gets a (zero)
    gradient: DDP waits for one from every rank."""
    known = labels >= 0
    if not known.any():
        return logits.sum() * 0.0
    total = F.cross_entropy(logits, labels, ignore_index=-1, reduction="sum")
    return total / (known.sum() if count is None else count.clamp(min=1.0))
