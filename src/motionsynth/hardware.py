"""What this machine's CPU is, for the defaults that depend on it and the figures that must say it.

The project's machines are not one CPU: some have AMX and AVX-512 BF16 (bf16 matrix products several times
faster than float32), others AVX2 only (bf16 emulated, many times slower than float32). Training's precision
default (`train.resolve_bf16`) and every benchmark's header read this module.
"""

from __future__ import annotations

import functools
import os
import platform
from pathlib import Path

import torch

#: The kernel's names for the CPU features that multiply bf16 in hardware.
BF16_FLAGS = ("avx512_bf16", "amx_bf16")


@functools.lru_cache(maxsize=1)
def _cpuinfo() -> str:
    try:
        return Path("/proc/cpuinfo").read_text()
    except OSError:  # not Linux
        return ""


def cpu_flags() -> set[str]:
    """The CPU's feature flags as the Linux kernel lists them (empty elsewhere)."""
    for line in _cpuinfo().splitlines():
        if line.startswith("flags"):
            return set(line.partition(":")[2].split())
    return set()


def cpu_name() -> str:
    """The CPU's model name (``lscpu``'s "Model name"), or the platform's word for it."""
    for line in _cpuinfo().splitlines():
        if line.startswith("model name"):
            return line.partition(":")[2].strip()
    return platform.processor() or platform.machine()


def cpu_has_bf16_units() -> bool:
    """Whether this CPU multiplies bf16 in hardware (AVX-512 BF16 or AMX), where bf16 autocast pays. Asks torch's
    own probes, or where this torch lacks them the kernel's CPU flags; False where neither can tell (float32 is
    right on every CPU, bf16 only fast on some)."""
    checks = [getattr(torch.cpu, name, None) for name in ("_is_avx512_bf16_supported", "_is_amx_tile_supported")]
    checks = [check for check in checks if check is not None]
    if checks:
        return any(check() for check in checks)
    return bool(set(BF16_FLAGS) & cpu_flags())


def vector_isa() -> str:
    """The widest vector instructions torch's own CPU kernels use here (e.g. ``AVX512``, ``AVX2``)."""
    try:
        return torch.backends.cpu.get_cpu_capability()
    except AttributeError:  # older torch
        return "unknown"


def facts() -> dict[str, object]:
    """The CPU facts a benchmark's results record."""
    return {"cpu": cpu_name(), "bf16_units": cpu_has_bf16_units(), "vector_isa": vector_isa(),
            "cores": os.cpu_count(), "threads": torch.get_num_threads(), "machine": platform.machine()}


def describe() -> str:
    """One line for a benchmark's header: ``AMD EPYC, AVX2, no bf16 units, 2 cores, 2 threads``."""
    f = facts()
    units = "bf16 units (AVX-512 BF16 / AMX)" if f["bf16_units"] else "no bf16 units (bf16 emulated)"
    return f"CPU: {f['cpu']}, {f['vector_isa']}, {units}, {f['cores']} cores, torch with {f['threads']} thread(s)"
