"""BVH (Biovision hierarchy) files: a reader for any channel layout and rotation order, and a writer that fits
joint rotations to joint positions.

Conventions, as BVH means them:

- A joint's channels are read left to right. Its rotation channels, e.g. ``Zrotation Xrotation Yrotation``,
  compose intrinsically in that order: ``R = Rz(a) @ Rx(b) @ Ry(c)`` for column vectors (scipy's upper-case
  ``"ZXY"``). Angles are in degrees.
- World transforms run down the tree: ``p_j = p_parent + G_parent @ t_j`` and ``G_j = G_parent @ R_j``, where
  ``t_j`` is the joint's OFFSET, except that each position channel a joint has replaces that component of its
  OFFSET for the frame (on the ROOT and on any other joint, as the Bandai-Namco files, with 6 channels on
  every joint, need it).
- End Sites become joints named ``<parent>_end`` only when their OFFSET is non-zero: a zero one sits on its
  parent and carries nothing. Either way they stay in the :class:`BVHHierarchy`, so the writer re-emits them.
- A ROOT that never moves and whose only child carries the translation (Bandai-Namco's ``joint_Root`` stays
  at the origin while ``Hips`` walks away) is a placeholder: by default it is left out of the skeleton, so that
  the skeleton's root is the joint that moves, root-relative positions mean what they should and every bone is
  rigid. ``keep_static_root=True`` keeps it; the hierarchy keeps it either way for the writer.

The canonical :class:`~motionsynth.motion.Motion` is in metres, right-handed, Y up; the reader converts units
(``unit``) and Z-up files (``up="z"``). The writer reproduces the file a motion was read from (its hierarchy,
OFFSETs, channels, unit, up axis and frame time; `Synthesizer.complete` hands it on to its samples), and writes
anything else Y up in centimetres on the motion's skeleton. It reports how far the file's forward kinematics
lands from the positions (:func:`write_bvh_report`) and warns above 1 mm. Labels, which BVH has no place for,
go to ``<name>.labels.json`` beside the file; the reader reads them back.
"""

from motionsynth.formats.bvh_read import (MAX_CHANNELS, UNITS, BVHHierarchy, BVHJoint, labels_path, read_bvh,
                                          read_labels_file)
from motionsynth.formats.bvh_write import RESIDUAL_WARN, BVHFitWarning, BVHWriteReport, write_bvh, write_bvh_report

__all__ = ["BVHFitWarning", "BVHHierarchy", "BVHJoint", "BVHWriteReport", "MAX_CHANNELS", "RESIDUAL_WARN", "UNITS",
           "labels_path", "read_bvh", "read_labels_file", "write_bvh", "write_bvh_report"]
