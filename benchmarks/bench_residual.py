"""Why the decoder returns its base: probes of a checkpoint's residual on the validation windows and tasks.

    .venv/bin/python benchmarks/bench_residual.py                        # shipped cmu and bandai
    .venv/bin/python benchmarks/bench_residual.py --checkpoint campaign/cmu --windows 64

For each task of ``motionsynth validate`` (the same test windows: evenly picked sliding windows of the test split,
the same masks), MPJPE in mm on the missing entries of

- ``base``: the decoder's own base (linear interpolation in time, the damped velocity past the given frames, the
  mean offset for joints given at no frame), decoded as the model's output would be;
- ``prior``: the synthesis a user gets (the prior path, one sample, seed 0);
- ``posterior``: the reconstructive path, z drawn from q(z | the missing part): what the decoder does when z
  carries the answer. ``posterior`` near ``base`` means the decoder cannot use what it is told; ``posterior``
  well below ``prior`` means it can, and the prior is what fails to supply it;

and of the prior path's residual (its output minus the base, on the missing entries): its size (mm), the share
of the base's error it removes along its own direction (``aligned``: the mean of <r, truth - base> / |truth -
base|^2 over entries, 1 = the whole error, 0 = orthogonal, negative = wrong way), and the share of the final
tanh's outputs beyond 0.95 (saturated: no gradient). Then the posterior's KL to the standard normal per latent
element (nats) and its active units (latent elements whose posterior mean varies across windows, variance
> 0.01; Burda et al. 2016), and the decoder's learnable scales (residual per output, self- and
cross-attention per scale). Runs on the CPU in about a minute per checkpoint (1 thread).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np
import torch

from motionsynth import hardware
from motionsynth.evaluation.validation import test_split
from motionsynth.masks import parse_mask
from motionsynth.model import CVAE
from motionsynth.synthesize import load
from motionsynth.train import VALIDATION_TASKS, scored_entries, validation_windows

HEADERS = ("task", "base", "prior", "posterior", "residual size", "aligned", "saturated")


@torch.no_grad()
def probe(checkpoint: str, data_root: Path | None, count: int) -> dict:
    synth = load(checkpoint)
    model: CVAE = synth.model.eval()
    if model.cfg.backbone != "conv":  # the probes hook the conv decoder's own layers
        raise SystemExit(f"{checkpoint}: bench_residual probes the conv decoder; this checkpoint's backbone is "
                         f"{model.cfg.backbone!r}")
    rep = synth.representation
    W = model.cfg.window
    test = test_split(synth, data_root)
    windows, skeleton = validation_windows(test, W, count), test.skeleton
    rows, mus, kls = [], [], []
    saturated_hook: list[torch.Tensor] = []
    last_pose = model.decoder.to_pose[-1]
    handle = last_pose.register_forward_hook(lambda m, a, out: saturated_hook.append(torch.tanh(out).abs() > 0.95))
    gen = torch.Generator().manual_seed(0)  # one stream over tasks and batches of 64, drawn as validate draws it
    for name, spec, frames, _ in VALIDATION_TASKS:
        mask = np.stack([parse_mask(spec, W, skeleton) for _ in windows])
        series, base, model_mask = (torch.from_numpy(a) for a in rep.encode(windows, mask, keep_missing=True))
        eps = torch.cat([torch.randn((len(windows[i:i + 64]), model.cfg.latent_channels, W // 8), generator=gen)
                         for i in range(0, len(windows), 64)])
        saturated_hook.clear()
        prior_out = model.sample(series, model_mask, base=base, noise=eps)
        saturation = saturated_hook[-1]
        out = model(series, model_mask, two_branch=False, noise=(eps, eps), base=base)
        posterior_out = out.rec[-1]
        mu, logvar = out.posterior
        decode = lambda y: rep.decode(y.numpy(), windows, mask)
        pos_base, pos_prior, pos_post = decode(base), decode(prior_out), decode(posterior_out)
        score = scored_entries(mask, frames)
        err = lambda p: float(np.linalg.norm(p - windows, axis=-1)[score].mean() * 1000)
        r = (pos_prior - pos_base)[score]  # (N, 3) residual per scored entry
        e = (windows - pos_base)[score]  # the base's error
        denom = (e * e).sum(axis=-1)
        ok = denom > 1e-10
        aligned = float(((r * e).sum(axis=-1)[ok] / denom[ok]).mean())
        channel = torch.from_numpy(np.repeat(~mask, 3, axis=2).transpose(0, 2, 1).copy())  # (B, K, T) missing
        rows.append([name, err(pos_base), err(pos_prior), err(pos_post),
                     float(np.linalg.norm(r, axis=-1).mean() * 1000), aligned,
                     float(saturation[channel].float().mean()) if channel.any() else 0.0])
        mus.append(mu.reshape(len(windows), -1))
        kls.append((0.5 * (mu ** 2 + logvar.exp() - 1 - logvar)).mean().item())
    handle.remove()
    mu_all = torch.cat(mus)
    active = float((mu_all.var(dim=0) > 0.01).float().mean())
    dec = model.decoder
    scales = {"residual (T/8, T/4, T/2, T)": [round(float(v), 3) for v in dec.residual_scale]
              if dec.residual_scale is not None else None}
    if dec.self_attn is not None:
        scales["self-attention (T/8, T/4, T/2)"] = [round(float(a.scale), 4) for a in dec.self_attn]
        scales["cross-attention (T/8, T/4, T/2)"] = [round(float(a.scale), 4) for a in dec.cross_attn]
    return {"checkpoint": checkpoint, "step": synth.record.get("step"), "windows": len(windows), "rows": rows,
            "posterior_kl_per_element": float(np.mean(kls)), "active_units": active, "scales": scales}


def markdown(result: dict) -> str:
    lines = [f"**{result['checkpoint']}** (step {result['step']}, {result['windows']} windows)", "",
             "| " + " | ".join(HEADERS) + " |", "|---|" + "---:|" * (len(HEADERS) - 1)]
    for row in result["rows"]:
        name, *vals = row
        lines.append(f"| {name} | " + " | ".join(f"{v:.1f}" if i < 4 else f"{v:.2f}" for i, v in enumerate(vals))
                     + " |")
    lines += ["", f"posterior KL to N(0, 1): {result['posterior_kl_per_element']:.3f} nats a latent element; "
                  f"active units {result['active_units']:.0%}"]
    lines += [f"{k}: {v}" for k, v in result["scales"].items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", action="append", help="checkpoint (repeatable; default: cmu and bandai)")
    p.add_argument("--data-root", type=Path, default=Path(os.environ.get("MOTIONSYNTH_DATA", "../shared/data")))
    p.add_argument("--windows", type=int, default=128, help="validation windows (default 128, as validate)")
    p.add_argument("--threads", type=int, default=None)
    args = p.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    print(hardware.describe(), flush=True)
    for ckpt in args.checkpoint or ["cmu", "bandai"]:
        print(markdown(probe(ckpt, args.data_root, args.windows)), "\n", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
