"""motionsynth: unified 3D human motion synthesis with a masked conditional VAE.

>>> import motionsynth
>>> synth = motionsynth.load()                  # the shipped CMU-Mocap model (torch is imported here)
>>> clip = motionsynth.formats.load("walk.bvh")

``import motionsynth`` imports nothing else (PEP 562): every sub-module, and ``__version__`` (read from the
installed package's metadata, whose one source is pyproject.toml), is loaded on first use, so that
``from motionsynth import formats`` and the command line's ``--help`` never import torch.
"""

import importlib as _importlib

# Sub-modules reachable as attributes (``motionsynth.formats``) without importing them, and so torch, up front.
_SUBMODULES = {"errors", "paths", "skeleton", "motion", "formats", "representation", "baselines", "datasets",
               "masks", "config", "model", "losses", "checkpoint", "train", "synthesize", "metrics", "evaluation",
               "render", "demo", "web", "cli"}

__all__ = ["__version__", "load"]


def load(checkpoint=None, device="cpu"):
    """A `~motionsynth.synthesize.Synthesizer` from a checkpoint (default: the shipped CMU-Mocap model); see
    :func:`motionsynth.synthesize.load`."""
    from motionsynth.synthesize import load as _load

    return _load(checkpoint, device)


def __getattr__(name):
    if name in _SUBMODULES:
        return _importlib.import_module(f"motionsynth.{name}")
    if name == "__version__":  # the same string as `motionsynth --version`
        from importlib.metadata import PackageNotFoundError, version

        try:
            value = version("motionsynth")
        except PackageNotFoundError:  # a source tree that was never installed
            value = "0+unknown"
        globals()["__version__"] = value
        return value
    raise AttributeError(f"module 'motionsynth' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__) | _SUBMODULES)
