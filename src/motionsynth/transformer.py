"""The transformer backbone of the CVAE (``ModelConfig.backbone = "transformer"``): the same encoder and decoder
interfaces as the convolutional networks of `motionsynth.model`, one token per frame instead of convolutions.

- `TransformerEncoder`: a frame's token holds every joint's features and the mask; pre-norm self-attention layers
  over the T tokens; the features it hands on are the tokens pooled to T, T/2, T/4 and T/8 (the conv encoder's
  scales), and the prior and posterior heads read the T/8 pooling, so z keeps its shape (B, Z, T/8).
- `TransformerDecoder`: z repeated over the 8 frames of its step, plus the visible part's tokens and the base,
  through self-attention layers whose norms are modulated by the labels and the time encoding (Action-Adaptive
  Modulation as adaptive layer norm, ``x * (1 + gamma) + beta``, with a gate on each residual branch that starts
  at 0: a fresh layer is the identity, as in DiT's adaLN-Zero). It returns the four scales the losses expect,
  the coarse ones pooled from the full-rate output.

The work is a few large matrix products per layer, which every CPU runs near its peak rate (docs/design.md,
"Beyond the paper, as built").
"""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

from motionsynth.config import ModelConfig
from motionsynth.layers import (Condition, gaussian, group_rows, one_hot, pool_time, residual_gate,
                                residual_gate_network, time_encoding)


def _linear(cin: int, cout: int, zero: bool = False) -> nn.Linear:
    layer = nn.Linear(cin, cout)
    if zero:
        nn.init.zeros_(layer.weight)
    else:
        nn.init.xavier_uniform_(layer.weight)
    nn.init.zeros_(layer.bias)
    return layer


def scales(series: torch.Tensor) -> list[torch.Tensor]:
    """(B, C, T) -> [(B, C, T/8), (B, C, T/4), (B, C, T/2), (B, C, T)]: the decoder's four output scales."""
    T = series.shape[-1]
    return [pool_time(series, T >> s) for s in (3, 2, 1)] + [series]


class TransformerEncoder(nn.Module):
    """(masked series, mask) -> token features at T, T/2, T/4, T/8, and the prior / posterior heads over z."""

    gaussian = staticmethod(gaussian)

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        K, J, D = 3 * cfg.num_joints, cfg.num_joints, cfg.widths[1]
        self.width = D
        self.inp = _linear(K + J, D)
        layer = nn.TransformerEncoderLayer(D, cfg.attention_heads, 2 * D, dropout=0.0, activation="gelu",
                                           batch_first=True, norm_first=True)
        self.layers = nn.TransformerEncoder(layer, cfg.layers, enable_nested_tensor=False)
        self.norm = nn.LayerNorm(D)
        head = lambda: nn.Sequential(nn.GELU(), nn.Conv1d(D, 2 * cfg.latent_channels, 1))
        self.prior_head, self.posterior_head = head(), head()

    def features(self, series: torch.Tensor, mask: torch.Tensor) -> list[torch.Tensor]:
        """series (B, K, T), mask (B, J, T) -> [(B, D, T), (B, D, T/2), (B, D, T/4), (B, D, T/8)]."""
        T = series.shape[-1]
        tokens = self.inp(torch.cat([series, mask], dim=1).transpose(1, 2))
        tokens = tokens + time_encoding(T, self.width, series.device).T
        h = self.norm(self.layers(tokens)).transpose(1, 2)
        return [pool_time(h, T >> s) for s in range(4)]


class ModulatedLayer(nn.Module):
    """Pre-norm self-attention and MLP, each norm modulated as ``x * (1 + gamma) + beta`` and each branch scaled
    by a gate, all six per frame from the condition (`TransformerDecoder.condition`): tokens (B, T, D)."""

    def __init__(self, width: int, heads: int):
        super().__init__()
        self.norm1 = nn.LayerNorm(width, elementwise_affine=False)
        self.attn = nn.MultiheadAttention(width, heads, batch_first=True)
        self.norm2 = nn.LayerNorm(width, elementwise_affine=False)
        self.mlp = nn.Sequential(_linear(width, 2 * width), nn.GELU(), _linear(2 * width, width))

    def forward(self, x: torch.Tensor, modulation: torch.Tensor) -> torch.Tensor:
        """x (B, T, D), modulation (B or 1, T, 6D) -> (B, T, D)."""
        scale1, shift1, gate1, scale2, shift2, gate2 = modulation.chunk(6, dim=-1)
        h = self.norm1(x) * (1 + scale1) + shift1
        x = x + gate1 * self.attn(h, h, h, need_weights=False)[0]
        h = self.norm2(x) * (1 + scale2) + shift2
        return x + gate2 * self.mlp(h)


class TransformerDecoder(nn.Module):
    """z (B, Z, T/8), the visible part's features and the base -> four tanh pose series (T/8 .. T), as
    `motionsynth.model.Decoder` returns them."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        K, J, D = 3 * cfg.num_joints, cfg.num_joints, cfg.widths[1]
        self.cfg, self.width = cfg, D
        self.cond_channels = cfg.num_actions + cfg.num_styles + cfg.time_channels
        self.z_in = _linear(cfg.latent_channels, D)
        self.visible_in = _linear(D, D)
        self.base_in = _linear(K, D) if cfg.residual else None
        self.stands_in = _linear(2 * J, D) if cfg.residual_gate else None
        self.layers = nn.ModuleList([ModulatedLayer(D, cfg.attention_heads) for _ in range(cfg.layers)])
        # Per layer the six modulations, and the final norm's two: a learnt constant, plus with AAM a function of
        # the condition map; all zero at the start (every gate closed: each layer starts as the identity).
        size = 6 * D * cfg.layers + 2 * D
        self.modulation_bias = nn.Parameter(torch.zeros(size))
        self.modulate = _linear(self.cond_channels, size, zero=True) if cfg.use_aam else None
        self.norm = nn.LayerNorm(D, elementwise_affine=False)
        # Zero output weights with a base: a fresh decoder returns the base and learns what to add to it.
        self.to_pose = _linear(D, K, zero=cfg.residual)
        self.residual_scale = nn.Parameter(torch.ones(4)) if cfg.residual else None
        self.gate = residual_gate_network() if cfg.residual_gate else None
        self.register_buffer("smooth_kernel", torch.tensor([0.25, 0.5, 0.25]).repeat(K, 1, 1), persistent=False)

    def condition(self, action: torch.Tensor | None, style: torch.Tensor | None, batch: int, length: int,
                  device: torch.device) -> Condition:
        """Every layer's modulation, (U, T, 6D * layers + 2D) for U distinct label pairs (``modulations[0]``),
        from the one-hot labels and the time encoding; without AAM one learnt modulation for every frame."""
        if self.modulate is None:
            return Condition(length, [self.modulation_bias.expand(1, length, -1)], None)
        labels = torch.cat([one_hot(action, self.cfg.num_actions, batch, device),
                            one_hot(style, self.cfg.num_styles, batch, device)], dim=1)
        first, rows = group_rows(labels)
        distinct = labels[first]
        t_enc = time_encoding(length, self.cfg.time_channels, device).T[None].expand(len(first), -1, -1)
        maps = torch.cat([distinct[:, None, :].expand(-1, length, -1), t_enc], dim=-1)
        return Condition(length, [self.modulation_bias + self.modulate(maps)], rows)

    def forward(self, z: torch.Tensor, visible: list[torch.Tensor], cond: Condition,
                base: torch.Tensor | None = None, stands: torch.Tensor | None = None) -> list[torch.Tensor]:
        """z (B, Z, T/8), ``visible`` the encoder's features (the first, (B, D, T), is read), ``cond`` from
        `condition`, ``base`` (B, K, T) with ``cfg.residual``, ``stands`` (B, 2J, T) from `where_it_stands` with
        ``cfg.residual_gate`` -> [(B, K, T/8), (B, K, T/4), (B, K, T/2), (B, K, T)]."""
        T, D = cond.length, self.width
        x = self.z_in(z.repeat_interleave(T // z.shape[-1], dim=-1).transpose(1, 2))
        x = x + self.visible_in(visible[0].transpose(1, 2)) + time_encoding(T, D, z.device).T
        if self.base_in is not None and base is not None:
            x = x + self.base_in(base.transpose(1, 2))
        if self.stands_in is not None and stands is not None:
            x = x + self.stands_in(stands.transpose(1, 2))
        modulation = cond.modulations[0] if cond.rows is None else cond.modulations[0].index_select(0, cond.rows)
        per_layer = modulation[..., :6 * D * len(self.layers)].chunk(len(self.layers), dim=-1)
        for layer, m in zip(self.layers, per_layer):
            x = layer(x, m)
        scale, shift = modulation[..., 6 * D * len(self.layers):].chunk(2, dim=-1)
        pose = torch.tanh(self.to_pose(self.norm(x) * (1 + scale) + shift)).transpose(1, 2)  # (B, K, T)
        pose = F.conv1d(F.pad(pose, (1, 1), mode="replicate"), self.smooth_kernel, groups=pose.shape[1])
        if base is None or self.residual_scale is None:
            return scales(pose)
        if self.gate is not None and stands is not None:
            pose = pose * residual_gate(self.gate, stands)
        return [s * r + b for s, r, b in zip(self.residual_scale, scales(pose), scales(base))]
