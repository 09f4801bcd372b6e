"""Every error the library raises for a user's input, in one place and under one base class.

`MotionsynthError` is what the CLI prints as one line (exit 2) and the web app answers with a 4xx; anything else
is a bug. Each error also derives from the built-in type that callers have caught so far (ValueError, or
FileNotFoundError for a missing data root). This module imports nothing, so that any module can use it and the
CLI can catch it without importing torch.
"""


class MotionsynthError(Exception):
    """Base of every error caused by what the user gave: a file, an argument, a checkpoint, a request."""


class MotionError(MotionsynthError, ValueError):
    """A motion's arrays are inconsistent or hold non-finite values."""


class SkeletonError(MotionsynthError, ValueError):
    """A skeleton definition is inconsistent (cyclic or missing parent, wrong sizes, unknown part)."""


class FormatError(MotionsynthError, ValueError):
    """A motion file is malformed; the message names the file and the line or frame."""


class DataRootError(MotionsynthError, FileNotFoundError):
    """No data root was given, or it does not hold the dataset asked for."""


class DatasetError(MotionsynthError, ValueError):
    """A dataset name, split or folder is not usable."""


class MaskError(MotionsynthError, ValueError):
    """A mask, mask spec or mask generator argument is malformed or does not fit the clip."""


class CheckpointError(MotionsynthError, ValueError):
    """A checkpoint is missing, truncated, of an unknown version, or for another skeleton."""


class SynthesisError(MotionsynthError, ValueError):
    """A request the model cannot serve: wrong skeleton, unknown label, bad mask or length."""


class RigError(MotionsynthError, ValueError):
    """A joint map between a user's rig and a model's skeleton cannot be made or read; names the joint or file."""


class EvaluationError(MotionsynthError, ValueError):
    """A protocol cannot run as asked: missing checkpoint or data, or a checkpoint of the wrong kind."""


class RenderError(MotionsynthError, ValueError):
    """A picture cannot be made: unknown output suffix, masks that do not fit the motions, bad layout."""


class ConfigError(MotionsynthError, ValueError):
    """A configuration override (``--set section.field=value``) names no field, or its value does not parse or fit."""


class SizeLimitError(FormatError):
    """A file describes more than a reader's limit allows (joints, nesting depth, channels per frame).

    ``limit`` is the reader's keyword argument (``max_joints``, ...), ``value`` its value and ``found`` what the
    file holds (``"line 9: the hierarchy has over 1024 joints"``), so that a caller with limits of its own (the web app) can
    name its own setting instead of the keyword.
    """

    def __init__(self, path: object, found: str, limit: str, value: int):
        super().__init__(f"{path}: {found}; the limit is {limit}={value} (pass a larger {limit}= to read it)")
        self.found = found
        self.limit = limit
        self.value = value


#: What the CLI and the web app report as the user's error: ours, and files that are missing or are folders.
USER_ERRORS: tuple[type[Exception], ...] = (MotionsynthError, FileNotFoundError, IsADirectoryError)
