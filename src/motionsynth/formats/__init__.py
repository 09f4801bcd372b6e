"""Readers and writers of motion files; every reader returns a canonical :class:`~motionsynth.motion.Motion`."""

from motionsynth.formats.expmap import FormatError, read_cmu_expmap, CMU_SKELETON, CMU_FPS

__all__ = ["FormatError", "read_cmu_expmap", "CMU_SKELETON", "CMU_FPS"]
