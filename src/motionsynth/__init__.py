"""motionsynth: unified 3D human motion synthesis with a masked conditional VAE."""

__version__ = "0.1.0"
