"""Building blocks that both backbones of the CVAE share (`motionsynth.model`'s convolutions and
`motionsynth.transformer`'s layers): time pooling and encoding, labels, the Gaussian heads, the decoder's
condition, and the features and gate that tell the residual where each entry stands."""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn as nn
import torch.nn.functional as F


def pool_time(x: torch.Tensor, length: int) -> torch.Tensor:
    """(..., T) -> (..., length) means over equal runs of frames (``adaptive_avg_pool1d``'s values; a reshape and
    a mean are twice as fast on CPUs when ``length`` divides T)."""
    T = x.shape[-1]
    if T == length:
        return x
    if T % length:
        return F.adaptive_avg_pool1d(x, length)
    return x.unflatten(-1, (length, T // length)).mean(-1)


def time_encoding(length: int, channels: int, device: torch.device) -> torch.Tensor:
    """(channels, length) sinusoidal encoding of the frame index, as in Transformers."""
    pos = torch.arange(length, device=device, dtype=torch.float32)[None]
    freq = torch.exp(torch.arange(0, channels, 2, device=device, dtype=torch.float32) * (-math.log(1000.0) / channels))
    ang = freq[:, None] * pos
    return torch.cat([torch.sin(ang), torch.cos(ang)], dim=0)[:channels]


def one_hot(index: torch.Tensor | None, classes: int, batch: int, device: torch.device) -> torch.Tensor:
    """(B, classes) one-hot; index -1 (or None) gives the zero vector = "no label"."""
    if classes == 0:
        return torch.zeros(batch, 0, device=device)
    if index is None:
        return torch.zeros(batch, classes, device=device)
    valid = index >= 0
    out = F.one_hot(index.clamp(min=0), classes).float()
    return out * valid[:, None].float()


def where_it_stands(mask: torch.Tensor) -> torch.Tensor:
    """(B, T, J) model mask (True = given) -> (B, 2J, T): per entry, how far the nearest given entry of its joint
    lies, as ``log(1 + frames) / log(1 + T)`` (0 on given entries, 1 for a joint given nowhere), then whether the
    joint is given anywhere in the window (1 / 0). What the decoder needs to keep its residual small next to
    what is given (docs/design.md, "Beyond the paper, as built")."""
    B, T, J = mask.shape
    given = mask.bool()
    t = torch.arange(T, device=mask.device, dtype=torch.float32)[None, :, None].expand(B, T, J)
    far = float(T)
    last = torch.cummax(torch.where(given, t, torch.full_like(t, -far)), dim=1).values
    nxt = torch.flip(torch.cummin(torch.flip(torch.where(given, t, torch.full_like(t, 2 * far)), [1]), dim=1).values,
                     [1])
    frames = torch.minimum(t - last, nxt - t).clamp(max=far)
    anywhere = given.any(dim=1, keepdim=True).float().expand(B, T, J)
    distance = torch.log1p(frames) / math.log1p(far)
    return torch.cat([distance, anywhere], dim=2).transpose(1, 2)


def residual_gate_network() -> nn.Module:
    """The small per-entry network of `residual_gate`: 2 features -> 1, its last layer zero (a factor of 1)."""
    net = nn.Sequential(nn.Linear(2, 16), nn.GELU(), nn.Linear(16, 1))
    nn.init.zeros_(net[2].weight)
    nn.init.zeros_(net[2].bias)
    return net


def residual_gate(gate: nn.Module, stands: torch.Tensor) -> torch.Tensor:
    """(B, K, T) factor on the decoder's residual from (B, 2J, T) `where_it_stands` features: a learnt function
    (``gate``, from `residual_gate_network`) of each entry's distance to the nearest given entry of its joint and
    of whether the joint is given anywhere, in (0, 2), and 0 on given entries."""
    J = stands.shape[1] // 2
    per_entry = torch.stack([stands[:, :J], stands[:, J:]], dim=-1)  # (B, J, T, 2)
    factor = 2 * torch.sigmoid(gate(per_entry).squeeze(-1)) * (stands[:, :J] > 0)  # (B, J, T)
    return factor.repeat_interleave(3, dim=1)


def gaussian(head: nn.Module, top: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(mu, logvar), each (B, Z, T/8), from a head over the encoder's (B, C, T/8) top features; logvar clamped to
    [-10, 10]."""
    mu, logvar = head(top).chunk(2, dim=1)
    return mu, logvar.clamp(-10.0, 10.0)


@dataclass
class CVAEOutput:
    """What a training forward pass of the CVAE returns (`motionsynth.model.CVAE.forward`).

    ``rec`` and ``gen``: the reconstructive and generative paths' four output scales, [(B, K, T/8), (B, K, T/4),
    (B, K, T/2), (B, K, T)] (``gen`` None for the one-branch CVAE); ``prior`` and ``posterior``: (mu, logvar)
    of p(z | visible part) and q(z | missing part), each (B, Z, T/8)."""

    rec: list[torch.Tensor]
    prior: tuple[torch.Tensor, torch.Tensor]
    posterior: tuple[torch.Tensor, torch.Tensor]
    gen: list[torch.Tensor] | None = None

    def synthesised(self) -> list[torch.Tensor]:
        """The path that synthesises at inference: the generative one, or the posterior's in a one-branch CVAE."""
        return self.gen if self.gen is not None else self.rec


@dataclass
class Condition:
    """What the labels and the time encoding do to a decoder pass: per block, its AAMs' modulations for each
    distinct label pair of the batch (`Decoder.condition`), and ``rows`` (B,), the pair of each batch row (None:
    one pair for all). Both branches of a training step share one."""

    length: int  # T
    modulations: list[tuple]
    rows: torch.Tensor | None


def group_rows(flat: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
    """(first, rows) for the B rows of ``flat`` (B, ...): ``first`` (U,) the index of one row of each distinct
    row, ``rows`` (B,) each row's group, so that ``flat[first][rows]`` equals ``flat``; ``rows`` is None when all
    rows are one (``first`` is then ``[0]``, or empty for B = 0)."""
    B = flat.shape[0]
    if B <= 1 or bool((flat == flat[:1]).all()):
        return torch.arange(min(B, 1), device=flat.device), None
    _, rows = torch.unique(flat.reshape(B, -1), dim=0, return_inverse=True)
    groups = int(rows.max()) + 1
    first = torch.full((groups,), B, dtype=torch.long, device=flat.device).scatter_reduce(
        0, rows, torch.arange(B, device=flat.device), "amin")
    return first, rows
