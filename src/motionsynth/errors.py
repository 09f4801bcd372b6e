"""The library's error types in one place, so the CLI can show them as one clear line."""

from motionsynth.motion import MotionError
from motionsynth.paths import DataRootError
from motionsynth.skeleton import SkeletonError
from motionsynth.formats.expmap import FormatError
from motionsynth.masks import MaskError
from motionsynth.render import RenderError


# Defined here rather than in checkpoint.py / synthesize.py (which re-export them) so that importing the error
# list, as the CLI does for every command, does not import torch.
class CheckpointError(ValueError):
    """A checkpoint is missing, truncated, of an unknown version, or for another skeleton."""


class SynthesisError(ValueError):
    """A request the model cannot serve: wrong skeleton, unknown label, bad mask or length."""


USER_ERRORS: tuple[type[Exception], ...] = (MotionError, SkeletonError, FormatError, DataRootError, MaskError,
                                            RenderError, CheckpointError, SynthesisError, FileNotFoundError,
                                            IsADirectoryError)
