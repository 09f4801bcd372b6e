"""motionsynth: unified 3D human motion synthesis with a masked conditional VAE.

>>> import motionsynth
>>> synth = motionsynth.load()                  # the shipped CMU-Mocap model (torch is imported here)
>>> clip = motionsynth.formats.load("walk.bvh")
"""

import importlib as _importlib

__version__ = "0.1.0"

# Sub-modules reachable as attributes (``motionsynth.formats``) without importing them, and so torch, up front.
_SUBMODULES = {"formats", "masks", "metrics", "baselines", "render", "synthesize", "skeleton", "motion",
               "datasets", "checkpoint", "errors", "paths"}


def load(checkpoint=None, device="cpu"):
    """A `~motionsynth.synthesize.Synthesizer` from a checkpoint (default: the shipped CMU-Mocap model); see
    :func:`motionsynth.synthesize.load`."""
    from motionsynth.synthesize import load as _load

    return _load(checkpoint, device)


def __getattr__(name):
    if name in _SUBMODULES:
        return _importlib.import_module(f"motionsynth.{name}")
    raise AttributeError(f"module 'motionsynth' has no attribute {name!r}")
