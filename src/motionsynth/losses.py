"""The training losses of the two-branch CVAE, one function each, named as in docs/design.md, and the two objectives
that weigh them: `objective` (the generator's) and `critic_objective` (the discriminators' and classifier's).

All reductions are means, so loss weights do not depend on batch size, window or joint count.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import torch
import torch.nn.functional as F

from motionsynth.config import TrainConfig
from motionsynth.model import CVAE, CVAEOutput


@dataclass
class TrainingBatch:
    """One (rank's slice of a) training batch, as `motionsynth.train.Trainer.next_batch` builds it.

    ``series`` and ``base`` (B, K, T): the normalised ground truth and the base fill of its missing entries;
    ``mask`` (B, T, J) bool, True = given; ``action`` / ``style`` (B,) label indices with some dropped to -1
    (no label), or None where the data has none; ``true_action`` (B,) the undropped actions (what the classifier
    learns); ``noise`` the (posterior, prior) draws of z, each (B, Z, T/8)."""

    series: torch.Tensor
    base: torch.Tensor
    mask: torch.Tensor
    action: torch.Tensor | None
    style: torch.Tensor | None
    true_action: torch.Tensor | None
    noise: tuple[torch.Tensor, torch.Tensor]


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
    windows are chained."""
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


# ---------------------------------------------------------------------------------------------- the objective
@dataclass
class Critics:
    """The networks that judge the generator: D scores the generative path's series, D_rec the reconstructive
    path's (feature matching), C classifies actions (None when the data has no labels)."""

    disc: Callable[..., torch.Tensor]
    disc_rec: Callable[..., torch.Tensor]
    classifier: Callable[..., torch.Tensor] | None = None


#: Under DDP, turns per-rank counts into the global counts over the world size (see `Trainer.share`); in one
#: process it returns None and each loss divides by its own batch's count.
Share = Callable[[list[torch.Tensor]], "list[torch.Tensor] | None"]


def _one_process(_: list[torch.Tensor]) -> None:
    return None


def completed(series: torch.Tensor, synthesised: torch.Tensor, m: torch.Tensor) -> torch.Tensor:
    """The given entries of ``series`` (channel mask ``m``) with the synthesised ones elsewhere: what a
    discriminator sees of a synthesis."""
    return m * series + (1 - m) * synthesised


def objective(out: CVAEOutput, batch: TrainingBatch, tc: TrainConfig,
              space: Callable[[list[torch.Tensor]], list[torch.Tensor]], critics: Critics | None = None,
              share: Share = _one_process) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """The generator's loss of one batch and its terms (docs/design.md, "Training").

    Args:
        out: the CVAE's outputs (both paths' output scales, the posterior and the prior).
        batch: the batch they came from.
        tc: the loss weights and switches.
        space: maps series to the space the appearance terms are measured in (positions, or the series).
        critics: the discriminators and classifier, None without the adversarial terms.
        share: global counts under DDP (see `Share`).
    Returns:
        (total, terms): the weighted sum and each unweighted term by name.
    """
    x, mask = batch.series, batch.mask
    m = CVAE.channel_mask(mask)
    visible_ratio = mask.float().mean(dim=(1, 2))
    logs: dict[str, torch.Tensor] = {}
    target = space([x])[0]
    rec_space = space(out.rec)
    gen_space = space(out.gen) if tc.two_branch else None
    logs["app_rec"] = appearance_loss(rec_space, target)
    logs["kl_rec"] = kl_reconstructive(out.posterior, visible_ratio)
    if tc.two_branch:
        sums = share([downsample(m, o.shape[-1]).sum() for o in out.gen])
        logs["app_gen"] = appearance_loss(gen_space, target, weight=m, weight_sums=sums)
        logs["kl_gen"] = kl_generative(out.posterior, out.prior)
    else:  # one-branch CVAE: z from the posterior only, the prior pulled towards it
        logs["kl_gen"] = gaussian_kl(*out.posterior, *out.prior).mean()
    total = tc.w_appearance * (logs["app_rec"] + logs.get("app_gen", 0.0)) + tc.w_kl * (
        logs["kl_rec"] + logs["kl_gen"])
    if tc.w_velocity:
        logs["vel_rec"] = velocity_loss(rec_space, target)
        total = total + tc.w_velocity * logs["vel_rec"]
        if tc.two_branch:
            sums = share([velocity_weights(m, o.shape[-1]).sum() for o in out.gen])
            logs["vel_gen"] = velocity_loss(gen_space, target, weight=m, weight_sums=sums)
            total = total + tc.w_velocity * logs["vel_gen"]
    if tc.w_speed:  # on the path that synthesises at inference (one branch: the posterior's)
        synthesised = gen_space[-1] if tc.two_branch else rec_space[-1]
        count = share([speed_pairs(1 - m)])
        logs["speed_gen"] = speed_loss(synthesised, target, 1 - m, count=None if count is None else count[0])
        total = total + tc.w_speed * logs["speed_gen"]
    if critics is not None:
        act, sty = batch.action, batch.style
        fake = completed(x, out.synthesised()[-1], m)
        logs["adv"] = lsgan_generator_loss(critics.disc(fake, act, sty))
        with torch.no_grad():  # the real series' features are targets only
            real_features = critics.disc_rec.features(x, act, sty)
        logs["fm"] = feature_matching_loss(critics.disc_rec.features(out.rec[-1], act, sty), real_features)
        total = total + tc.w_adversarial * logs["adv"] + tc.w_feature_matching * logs["fm"]
        if critics.classifier is not None:
            known = share([(batch.action >= 0).sum()])
            logs["cls_g"] = classifier_loss(critics.classifier(fake), batch.action,
                                            count=None if known is None else known[0])
            total = total + tc.w_classifier * logs["cls_g"]
    return total, logs


def critic_objective(out: CVAEOutput, batch: TrainingBatch, tc: TrainConfig, critics: Critics,
                     share: Share = _one_process) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """The critics' loss of one batch: D and D_rec tell real series from (detached) syntheses, C learns the
    actions of real series. Same arguments as `objective`."""
    x, act, sty = batch.series, batch.action, batch.style
    m = CVAE.channel_mask(batch.mask)
    fake = completed(x, out.synthesised()[-1], m)
    rec = completed(x, out.rec[-1], m)
    logs = {"d": lsgan_discriminator_loss(critics.disc(x, act, sty), critics.disc(fake.detach(), act, sty)),
            "d_rec": lsgan_discriminator_loss(critics.disc_rec(x, act, sty), critics.disc_rec(rec.detach(), act, sty))}
    total = logs["d"] + logs["d_rec"]
    if critics.classifier is not None:
        known = share([(batch.true_action >= 0).sum()])
        logs["cls_real"] = classifier_loss(critics.classifier(x), batch.true_action,
                                           count=None if known is None else known[0])
        total = total + logs["cls_real"]
    return total, logs
