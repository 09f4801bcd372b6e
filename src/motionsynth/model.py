"""The unified conditional VAE (Cai et al., ICCV 2021): a shared 1D-convolutional encoder, a conditional prior
and a posterior over z, a decoder with four output scales, Action-Adaptive Modulation and attention, plus the
discriminators and action classifier used only in training.

Shapes: B batch, T frames (the window), K = 3J pose channels, Z latent channels. Pose series are (B, K, T) with
channel ``3j + c`` holding coordinate c of joint j, values in (-1, 1) after the dataset's normalisation.
Every conv and linear layer starts from an orthogonal initialisation and carries spectral normalisation (in the
encoder and decoder only with ``ModelConfig.generator_spectral_norm``, the default).
"""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F
from torch.nn.utils.parametrizations import spectral_norm

from motionsynth.config import ModelConfig
from motionsynth.layers import (Condition, CVAEOutput, gaussian, group_rows, one_hot, pool_time,  # noqa: F401
                                residual_gate, residual_gate_network, time_encoding, where_it_stands)

LEAK = 0.1


def sn_conv(cin: int, cout: int, kernel: int = 3, sn: bool = True) -> nn.Module:
    """Orthogonally initialised 1D convolution, spectrally normalised unless ``sn`` is False."""
    conv = nn.Conv1d(cin, cout, kernel, padding=kernel // 2)
    nn.init.orthogonal_(conv.weight)
    nn.init.zeros_(conv.bias)
    return spectral_norm(conv) if sn else conv


def sn_linear(cin: int, cout: int) -> nn.Module:
    lin = nn.Linear(cin, cout)
    nn.init.orthogonal_(lin.weight)
    nn.init.zeros_(lin.bias)
    return spectral_norm(lin)


def act(x: torch.Tensor) -> torch.Tensor:
    return F.leaky_relu(x, LEAK)


# ------------------------------------------------------------------------------------------------ blocks
class StartBlock(nn.Module):
    """First residual block of the encoder and discriminators (paper Fig. 2a): (B, cin, T) -> (B, cout, T)."""

    def __init__(self, cin: int, cout: int, sn: bool = True):
        super().__init__()
        self.conv1, self.conv2, self.skip = sn_conv(cin, cout, sn=sn), sn_conv(cout, cout, sn=sn), sn_conv(cin, cout, 1, sn)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.conv2(act(self.conv1(x))) + self.skip(x)


class ResBlock(nn.Module):
    """Pre-activation residual block (Fig. 2b), optionally halving T by average pooling ("ResBlock down")."""

    def __init__(self, cin: int, cout: int, down: bool = False, sn: bool = True):
        super().__init__()
        self.conv1, self.conv2 = sn_conv(cin, cout, sn=sn), sn_conv(cout, cout, sn=sn)
        self.skip = sn_conv(cin, cout, 1, sn) if cin != cout else nn.Identity()
        self.down = down

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.conv2(act(self.conv1(act(x)))) + self.skip(x)
        return pool_time(y, y.shape[-1] // 2) if self.down else y


class ActionAdaptiveModulation(nn.Module):
    """AAM: instance-normalised features modulated as ``x * (1 + gamma) + beta`` (SPADE-style), with gamma and
    beta from small convolutions over the condition map (one-hot labels repeated over time + time encoding).
    With ``enabled=False`` it is plain instance normalisation (the "no AAM" ablation).

    The modulation depends on the condition only, so it is computed once per distinct condition of a batch
    (`modulation`) and applied to every row that has it (`forward`)."""

    def __init__(self, channels: int, cond_channels: int, hidden: int = 64, enabled: bool = True, sn: bool = True):
        super().__init__()
        self.norm = nn.InstanceNorm1d(channels, affine=False)
        self.enabled = enabled and cond_channels > 0
        if self.enabled:
            self.shared = sn_conv(cond_channels, hidden, sn=sn)
            self.gamma, self.beta = sn_conv(hidden, channels, sn=sn), sn_conv(hidden, channels, sn=sn)

    def modulation(self, cond: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor] | None:
        """(1 + gamma, beta), each (U, C, t), for U condition maps (U, cond_channels, t); None when disabled."""
        if not self.enabled:
            return None
        h = act(self.shared(cond))
        return 1 + self.gamma(h), self.beta(h)

    def forward(self, x: torch.Tensor, modulation: tuple[torch.Tensor, torch.Tensor] | None,
                rows: torch.Tensor | None = None) -> torch.Tensor:
        """x (B, C, t) normalised and modulated by ``modulation`` (from `modulation`, at the same t): row b takes
        condition ``rows[b]``, or the only one when ``rows`` is None."""
        x = self.norm(x)
        if modulation is None:
            return x
        scale, shift = modulation if rows is None else (m.index_select(0, rows) for m in modulation)
        return x * scale + shift


class UpBlock(nn.Module):
    """Decoder residual block (Fig. 2c) with AAM: doubles T when ``up``; (B, cin, t) -> (B, cout, 2t)."""

    def __init__(self, cin: int, cout: int, cond_channels: int, up: bool, use_aam: bool, sn: bool = True):
        super().__init__()
        self.up = up
        self.norm1 = ActionAdaptiveModulation(cin, cond_channels, enabled=use_aam, sn=sn)
        self.norm2 = ActionAdaptiveModulation(cout, cond_channels, enabled=use_aam, sn=sn)
        self.conv1, self.conv2 = sn_conv(cin, cout, sn=sn), sn_conv(cout, cout, sn=sn)
        self.skip = sn_conv(cin, cout, 1, sn)

    def modulation(self, cond: torch.Tensor) -> tuple:
        """The two AAMs' modulations for condition maps (U, cond_channels, t) at the output resolution."""
        return self.norm1.modulation(cond), self.norm2.modulation(cond)

    def forward(self, x: torch.Tensor, modulation: tuple, rows: torch.Tensor | None = None) -> torch.Tensor:
        """``modulation`` from `modulation`; ``rows`` as in `ActionAdaptiveModulation.forward`."""
        if self.up:
            x = F.interpolate(x, scale_factor=2, mode="nearest")
        h = self.conv1(act(self.norm1(x, modulation[0], rows)))
        h = self.conv2(act(self.norm2(h, modulation[1], rows)))
        return h + self.skip(x)


class Attention(nn.Module):
    """Multi-head dot-product attention over time with SN 1x1 convs (SA-GAN style), added to the input through
    a learnable scale that starts at 0, so a fresh network behaves as if the block were absent.

    Self-attention when ``context`` is None, else cross-attention: queries from x (B, C, t), keys and values from
    context (B, C, t')."""

    def __init__(self, channels: int, heads: int, sn: bool = True):
        super().__init__()
        if channels % heads:
            raise ValueError(f"{channels} channels do not split into {heads} heads")
        self.heads = heads
        self.q, self.k, self.v = (sn_conv(channels, channels, 1, sn) for _ in range(3))
        self.out = sn_conv(channels, channels, 1, sn)
        self.scale = nn.Parameter(torch.zeros(1))

    def forward(self, x: torch.Tensor, context: torch.Tensor | None = None) -> torch.Tensor:
        B, C, t = x.shape

        def split(y: torch.Tensor) -> torch.Tensor:  # (B, C, n) -> (B, heads, n, C/heads)
            return y.reshape(B, self.heads, C // self.heads, -1).transpose(2, 3)

        # One product for the projections that read the same input (fewer, larger ops on CPUs)
        if context is None:
            q, k, v = fused_conv1x1((self.q, self.k, self.v), x).chunk(3, dim=1)
        else:
            q = self.q(x)
            k, v = fused_conv1x1((self.k, self.v), context).chunk(2, dim=1)
        attn = F.scaled_dot_product_attention(split(q), split(k), split(v))
        return x + self.scale * self.out(attn.transpose(2, 3).reshape(B, C, t))


def fused_conv1x1(convs: tuple[nn.Module, ...], x: torch.Tensor) -> torch.Tensor:
    """The outputs of several 1x1 convolutions of the same input, stacked along channels, as one convolution
    (their weights read through any spectral-norm parametrisation, as each module's own call would)."""
    weight = torch.cat([c.weight for c in convs])
    bias = torch.cat([c.bias for c in convs])
    return F.conv1d(x, weight, bias)


# ------------------------------------------------------------------------------------------------ networks
class Encoder(nn.Module):
    """Shared encoder E: a (masked series, mask) pair -> features at T, T/2, T/4, T/8 and a diagonal Gaussian
    over z of shape (B, Z, T/8). Used for both the visible part (conditional prior p) and the missing part
    (posterior q); the two differ only in their head."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        K, J = 3 * cfg.num_joints, cfg.num_joints
        c1, c2 = cfg.widths
        sn = cfg.generator_spectral_norm
        self.start = StartBlock(K + J, c1, sn)
        self.down = nn.ModuleList([ResBlock(c1, c2, True, sn), ResBlock(c2, c2, True, sn), ResBlock(c2, c2, True, sn)])
        self.prior_head = nn.Sequential(ResBlock(c2, c2, sn=sn), nn.LeakyReLU(LEAK), sn_conv(c2, 2 * cfg.latent_channels, sn=sn))
        self.posterior_head = nn.Sequential(ResBlock(c2, c2, sn=sn), nn.LeakyReLU(LEAK),
                                            sn_conv(c2, 2 * cfg.latent_channels, sn=sn))

    def features(self, series: torch.Tensor, mask: torch.Tensor) -> list[torch.Tensor]:
        """series (B, K, T), mask (B, J, T) -> [(B, C1, T), (B, C2, T/2), (B, C2, T/4), (B, C2, T/8)]."""
        h = self.start(torch.cat([series, mask], dim=1))
        feats = [h]
        for block in self.down:
            h = block(h)
            feats.append(h)
        return feats

    gaussian = staticmethod(gaussian)


class Decoder(nn.Module):
    """Decoder G: z (B, Z, T/8) and the visible part's encoder features -> four tanh pose series at T/8, T/4,
    T/2 and T, each fed into the next block. Labels and the time encoding modulate every block through AAM;
    attention runs at T/8, T/4 and T/2. The visible features also join each scale additively (a U-Net skip),
    which lets a small model keep the given frames sharp."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        K = 3 * cfg.num_joints
        c1, c2 = cfg.widths
        self.cfg = cfg
        cond = cfg.num_actions + cfg.num_styles + cfg.time_channels
        self.cond_channels = cond
        sn = cfg.generator_spectral_norm
        self.inp = sn_conv(cfg.latent_channels, c2, sn=sn)
        # (in channels, out channels, doubles T) for scales T/8, T/4, T/2, T; inputs carry the previous output.
        specs = [(c2, c2, False), (c2 + K, c2, True), (c2 + K, c2, True), (c2 + K, c1, True)]
        self.blocks = nn.ModuleList([UpBlock(i, o, cond, up, cfg.use_aam, sn) for i, o, up in specs])
        attention = lambda: nn.ModuleList([Attention(c2, cfg.attention_heads, sn) for _ in range(3)])
        self.self_attn = attention() if cfg.use_attention else None
        self.cross_attn = attention() if cfg.use_attention else None
        self.to_pose = nn.ModuleList([sn_conv(o, K, sn=sn) for _, o, _ in specs])
        if cfg.residual and not sn:
            # Zero output weights: a fresh decoder returns the base exactly and learns what to add to it (a
            # spectrally normalised layer cannot start at zero, hence the learnable scale below).
            for conv in self.to_pose:
                nn.init.zeros_(conv.weight)
        # A learnable scale per output on the residual. It starts at 1: a scale started near 0 (ReZero-style) is
        # driven to 0 within a few hundred steps, before the decoder has learnt anything useful to add.
        self.residual_scale = nn.Parameter(torch.ones(len(specs))) if cfg.residual else None
        self.gate = residual_gate_network() if cfg.residual and cfg.residual_gate else None
        # A light temporal smoothing of the last output (binomial [1, 2, 1] / 4), as the paper's decoder does.
        self.register_buffer("smooth_kernel", torch.tensor([0.25, 0.5, 0.25]).repeat(K, 1, 1), persistent=False)

    def condition(self, action: torch.Tensor | None, style: torch.Tensor | None, batch: int, length: int,
                  device: torch.device) -> "Condition":
        """The labels and time encoding that modulate every block (one-hot action, one-hot style, time encoding,
        (cond_channels, T) per distinct label pair), with each block's AAM modulations computed from them."""
        labels = torch.cat([one_hot(action, self.cfg.num_actions, batch, device),
                            one_hot(style, self.cfg.num_styles, batch, device)], dim=1)
        first, rows = group_rows(labels)  # every sample of a request shares its labels: one group
        distinct = labels[first]
        U = distinct.shape[0]
        t_enc = time_encoding(length, self.cfg.time_channels, device)[None].expand(U, -1, -1)
        maps = torch.cat([distinct[:, :, None].expand(-1, -1, length), t_enc], dim=1)
        modulations = [block.modulation(pool_time(maps, length >> (3 - s))) for s, block in enumerate(self.blocks)]
        return Condition(length, modulations, rows)

    def forward(self, z: torch.Tensor, visible: list[torch.Tensor], cond: "Condition",
                base: torch.Tensor | None = None, stands: torch.Tensor | None = None) -> list[torch.Tensor]:
        """z (B, Z, T/8), visible = encoder features of the visible part, cond from `condition`, optional base
        (B, K, T) -> [(B, K, T/8), (B, K, T/4), (B, K, T/2), (B, K, T)]. With a base (the linear interpolation of
        the given entries) each output is the down-sampled base plus a tanh residual, scaled by `residual_gate`
        of ``stands`` ((B, 2J, T) from `where_it_stands`) with ``cfg.residual_gate``."""
        outputs: list[torch.Tensor] = []
        gate = residual_gate(self.gate, stands) if self.gate is not None and stands is not None else None
        h = self.inp(z)
        for s, block in enumerate(self.blocks):  # s = 0..3 for T/8, T/4, T/2, T
            if s > 0:
                h = torch.cat([h, outputs[-1]], 1)  # the block upsamples both together
            length = cond.length >> (3 - s)
            h = block(h, cond.modulations[s], cond.rows) + visible[3 - s]
            if self.self_attn is not None and s < 3:
                h = self.self_attn[s](h)
                h = self.cross_attn[s](h, visible[3 - s])
            pose = torch.tanh(self.to_pose[s](act(h)))
            if base is not None:
                if gate is not None:
                    pose = pose * pool_time(gate, length)
                pose = self.residual_scale[s] * pose + pool_time(base, length)
            outputs.append(pose)
        last = F.pad(outputs[-1], (1, 1), mode="replicate")
        outputs[-1] = F.conv1d(last, self.smooth_kernel, groups=last.shape[1])
        return outputs


class CVAE(nn.Module):
    """Encoder + decoder: the synthesis model. Training uses both paths; inference the prior path only."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.cfg = cfg
        if cfg.backbone == "transformer":
            # Imported here: the transformer module builds on this one's pieces (Condition, the helpers).
            from motionsynth.transformer import TransformerDecoder, TransformerEncoder

            self.encoder, self.decoder = TransformerEncoder(cfg), TransformerDecoder(cfg)
        else:
            self.encoder, self.decoder = Encoder(cfg), Decoder(cfg)

    def stands(self, mask: torch.Tensor) -> torch.Tensor | None:
        """`where_it_stands` of a (B, T, J) mask where the decoder reads it (``cfg.residual_gate``), else None."""
        return where_it_stands(mask) if self.cfg.residual_gate else None

    @staticmethod
    def channel_mask(mask: torch.Tensor) -> torch.Tensor:
        """(B, T, J) joint mask -> (B, 3J, T) channel mask."""
        return mask.float().repeat_interleave(3, dim=2).transpose(1, 2)

    def forward(self, series: torch.Tensor, mask: torch.Tensor, action: torch.Tensor | None = None,
                style: torch.Tensor | None = None, two_branch: bool = True,
                noise: tuple[torch.Tensor, torch.Tensor] | None = None,
                base: torch.Tensor | None = None) -> CVAEOutput:
        """Both training paths.

        Args:
            series: (B, K, T) normalised ground truth.
            mask: (B, T, J) bool, True = given.
            noise: optional (eps_posterior, eps_prior), each (B, Z, T/8), for reproducible sampling across
                processes; drawn here when None.
            base: optional (B, K, T) fill of the missing entries (linear interpolation of the given ones); with
                ``cfg.residual`` it fills the encoder's input and the decoder predicts residuals from it.
        Returns:
            `CVAEOutput`: both paths' four output scales (``gen`` None for one branch), the prior and posterior.
        """
        B, _, T = series.shape
        m = self.channel_mask(mask)
        mj = mask.float().transpose(1, 2)
        base = base if self.cfg.residual else None
        visible_in = series * m + (base * (1 - m) if base is not None else 0.0)
        feats = self.encoder.features(torch.cat([visible_in, series * (1 - m)]), torch.cat([mj, 1 - mj]))
        visible = [f[:B] for f in feats]
        prior = self.encoder.gaussian(self.encoder.prior_head, feats[-1][:B])
        posterior = self.encoder.gaussian(self.encoder.posterior_head, feats[-1][B:])
        cond = self.decoder.condition(action, style, B, T, series.device)
        eps_q, eps_p = noise if noise is not None else (torch.randn_like(prior[0]), torch.randn_like(prior[0]))
        z_q = reparameterise(*posterior, eps_q)
        stands = self.stands(mask)
        if not two_branch:
            return CVAEOutput(self.decoder(z_q, visible, cond, base, stands), prior, posterior)
        # Both branches in one decoder pass over 2B rows (fewer, larger ops; each row's result is its own)
        twice = lambda x: None if x is None else torch.cat([x, x])
        both = self.decoder(torch.cat([z_q, reparameterise(*prior, eps_p)]), [twice(v) for v in visible],
                            Condition(cond.length, cond.modulations, twice(cond.rows)), twice(base), twice(stands))
        return CVAEOutput([y[:B] for y in both], prior, posterior, gen=[y[B:] for y in both])

    @torch.no_grad()
    def posterior(self, series: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(mu, logvar), each (B, Z, T/8), of q(z | missing part) for (B, K, T) series and (B, T, J) mask."""
        m = self.channel_mask(mask)
        feats = self.encoder.features(series * (1 - m), 1 - mask.float().transpose(1, 2))
        return self.encoder.gaussian(self.encoder.posterior_head, feats[-1])

    @torch.no_grad()
    def sample(self, series: torch.Tensor, mask: torch.Tensor, action: torch.Tensor | None = None,
               style: torch.Tensor | None = None, generator: torch.Generator | None = None,
               temperature: float = 1.0, base: torch.Tensor | None = None,
               noise: torch.Tensor | None = None,
               prior: tuple[torch.Tensor, torch.Tensor] | None = None,
               condition: Condition | None = None) -> torch.Tensor:
        """Prior-path synthesis: (B, K, T) given series and (B, T, J) mask -> (B, K, T), given entries copied back.
        ``noise`` (B, Z, T/8) replaces the draw from ``generator`` when the caller fixes it; ``prior`` (mu, logvar)
        replaces the conditional prior's Gaussian (generation from a `LatentBank`); ``condition`` replaces
        ``self.decoder.condition(action, style, ...)`` (a caller that samples many windows with one label pair
        computes it once)."""
        B, _, T = series.shape
        m = self.channel_mask(mask)
        base = base if self.cfg.residual else None
        visible_in = series * m + (base * (1 - m) if base is not None else 0.0)
        feats = distinct_rows(lambda x, mj: self.encoder.features(x, mj), visible_in, mask.float().transpose(1, 2))
        mu, logvar = self.encoder.gaussian(self.encoder.prior_head, feats[-1]) if prior is None else prior
        eps = (noise.to(mu.device, mu.dtype) if noise is not None
               else torch.randn(mu.shape, generator=generator, device=mu.device, dtype=mu.dtype))
        z = mu + temperature * eps * torch.exp(0.5 * logvar)
        if condition is None:
            condition = self.decoder.condition(action, style, B, T, series.device)
        out = self.decoder(z, feats, condition, base, self.stands(mask))[-1]
        return m * series + (1 - m) * out


def distinct_rows(fn, *inputs: torch.Tensor) -> list[torch.Tensor]:
    """``fn(*inputs)`` (a list of tensors with the batch first), evaluated once per distinct batch row of the
    inputs: the K samples of a request share their given part, so the encoder need not see it K times."""
    B = inputs[0].shape[0]
    first, rows = group_rows(torch.cat([x.reshape(B, -1) for x in inputs], dim=1))
    if len(first) == B:
        return fn(*inputs)
    outputs = fn(*(x[first] for x in inputs))
    return [y.expand(B, *y.shape[1:]) for y in outputs] if rows is None else [y[rows] for y in outputs]


def reparameterise(mu: torch.Tensor, logvar: torch.Tensor, eps: torch.Tensor) -> torch.Tensor:
    return mu + eps * torch.exp(0.5 * logvar)


class Discriminator(nn.Module):
    """Scores temporal patches of a (B, K, T) series (concatenated with the one-hot labels over time): (B, T/8)
    least-squares GAN scores. ``features`` returns the intermediate activations for feature matching."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        K, w = 3 * cfg.num_joints, cfg.disc_width
        self.num_actions, self.num_styles = cfg.num_actions, cfg.num_styles
        self.blocks = nn.ModuleList([StartBlock(K + cfg.num_actions + cfg.num_styles, w), ResBlock(w, 2 * w, down=True),
                                     ResBlock(2 * w, 2 * w, down=True), ResBlock(2 * w, 2 * w, down=True)])
        self.score = sn_conv(2 * w, 1)

    def features(self, series: torch.Tensor, action: torch.Tensor | None = None,
                 style: torch.Tensor | None = None) -> list[torch.Tensor]:
        B, _, T = series.shape
        labels = torch.cat([one_hot(action, self.num_actions, B, series.device),
                            one_hot(style, self.num_styles, B, series.device)], 1)
        h = torch.cat([series, labels[:, :, None].expand(-1, -1, T)], 1)
        feats = []
        for block in self.blocks:
            h = block(h)
            feats.append(h)
        feats.append(self.score(act(h)).squeeze(1))
        return feats

    def forward(self, series: torch.Tensor, action: torch.Tensor | None = None,
                style: torch.Tensor | None = None) -> torch.Tensor:
        return self.features(series, action, style)[-1]


class ActionClassifier(nn.Module):
    """C: the discriminator backbone pooled over time -> (B, classes) logits; trained on real series."""

    def __init__(self, cfg: ModelConfig, classes: int):
        super().__init__()
        K, w = 3 * cfg.num_joints, cfg.disc_width
        self.blocks = nn.Sequential(StartBlock(K, w), ResBlock(w, 2 * w, down=True), ResBlock(2 * w, 2 * w, down=True),
                                    ResBlock(2 * w, 2 * w, down=True))
        self.head = sn_linear(2 * w, max(classes, 1))

    def forward(self, series: torch.Tensor) -> torch.Tensor:
        return self.head(act(self.blocks(series)).mean(dim=2))

    def embed(self, series: torch.Tensor) -> torch.Tensor:
        """(B, 2w) pooled features (used for FID-style metrics)."""
        return act(self.blocks(series)).mean(dim=2)


class LatentBank:
    """Posterior codes q(z | window) of training windows with nothing given, with their labels: a sample of the
    aggregate posterior, which generation from nothing draws z from instead of the conditional prior.

    Why: with nothing given the conditional prior is one Gaussian that must cover the codes of every window and
    action, so most of its mass lies between them, where the decoder returns a slow, average pose (docs/model.md,
    "Deviations from the paper"). A mixture of the training windows' own posteriors is the prior the decoder was trained
    against (VampPrior, Tomczak and Welling 2018, uses the same mixture with learnt pseudo-inputs).

    Tensors: ``mu``, ``logvar`` (N, Z, T/8); ``action``, ``style`` (N,) label indices, -1 = none.
    """

    def __init__(self, mu: torch.Tensor, logvar: torch.Tensor, action: torch.Tensor, style: torch.Tensor):
        if not (mu.shape == logvar.shape and mu.dim() == 3 and action.shape == style.shape == mu.shape[:1]):
            raise ValueError(f"LatentBank: mu {tuple(mu.shape)}, logvar {tuple(logvar.shape)}, action "
                             f"{tuple(action.shape)}, style {tuple(style.shape)} do not fit together")
        self.mu, self.logvar, self.action, self.style = mu, logvar, action.long(), style.long()

    def __len__(self) -> int:
        return self.mu.shape[0]

    def candidates(self, action: int = -1, style: int = -1) -> torch.Tensor:
        """Indices of the codes with the requested labels (-1 = any); where none has both, those with the
        action, then every code."""
        def having(a: int, s: int) -> torch.Tensor:
            keep = torch.ones(len(self), dtype=torch.bool)
            if a >= 0:
                keep &= self.action == a
            if s >= 0:
                keep &= self.style == s
            return torch.nonzero(keep).flatten()

        for a, s in ((action, style), (action, -1)):
            idx = having(a, s)
            if len(idx):
                return idx
        return torch.arange(len(self))

    def draw(self, count: int, action: int = -1, style: int = -1,
             generator: torch.Generator | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """(mu, logvar), each (count, Z, T/8): the Gaussians of ``count`` codes drawn uniformly, with
        replacement, among `candidates`."""
        idx = self.candidates(action, style)
        pick = idx[torch.randint(len(idx), (count,), generator=generator)]
        return self.mu[pick], self.logvar[pick]

    def to_tensors(self, prefix: str = "latents") -> dict[str, torch.Tensor]:
        return {f"{prefix}.{k}": getattr(self, k) for k in ("mu", "logvar", "action", "style")}

    @classmethod
    def from_tensors(cls, tensors: dict[str, torch.Tensor], prefix: str = "latents") -> "LatentBank | None":
        """The bank stored under ``prefix`` in a checkpoint's tensors, or None when it has none."""
        if f"{prefix}.mu" not in tensors:
            return None
        return cls(*(tensors[f"{prefix}.{k}"] for k in ("mu", "logvar", "action", "style")))
