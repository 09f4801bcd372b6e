"""The library's error types in one place, so the CLI can show them as one clear line."""

from motionsynth.motion import MotionError
from motionsynth.paths import DataRootError
from motionsynth.skeleton import SkeletonError
from motionsynth.formats.expmap import FormatError
from motionsynth.masks import MaskError
from motionsynth.render import RenderError

USER_ERRORS: tuple[type[Exception], ...] = (MotionError, SkeletonError, FormatError, DataRootError, MaskError,
                                            RenderError, FileNotFoundError, IsADirectoryError)
