"""Blender's side of a request: the selection, the BVH export of the action, and the samples back as actions.

The exported BVH is written by Blender's own exporter (``export_anim.bvh``) in the armature's own space, so the
samples, which come back on that hierarchy, are imported without any axis conversion or scale and then baked onto
the active armature bone by bone: each bone gets the sample's motion relative to its own rest pose, so rigs whose
bone rolls differ from what the BVH importer makes get the same joint positions.
"""

from __future__ import annotations

import builtins
import inspect
from pathlib import Path

import bpy
from mathutils import Euler, Matrix, Quaternion, Vector

_EULER_ORDERS = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}
# Blender's BVH importer moves any start frame below 1 up to 1; samples go there and are baked with an offset.
IMPORT_FRAME = 1


def patch_bvh_importer() -> None:
    """Blender 3.4's BVH importer opens files with mode ``'rU'``, which Python 3.11 (Debian bookworm's Blender
    runs on it) refuses; give that module an ``open`` that drops the ``U`` (universal newlines are the default)."""
    from io_anim_bvh import import_bvh

    if "'rU'" in inspect.getsource(import_bvh) and getattr(import_bvh, "open", None) is None:
        def open_without_u(file, mode="r", *args, **kwargs):
            return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

        import_bvh.open = open_without_u  # module globals come before builtins


def armature_up_axis(obj: bpy.types.Object) -> str:
    """``"z"`` or ``"y"``: the axis of the armature's own space that points up in the world (the exported BVH's
    up axis). Blender's BVH importer bakes its axis conversion into the bones (Z up); one run without conversion
    leaves the file's Y up and turns the object instead."""
    up = obj.matrix_world.to_3x3().inverted() @ Vector((0.0, 0.0, 1.0))
    axis = max(range(3), key=lambda i: abs(up[i]))
    if axis == 0 or up[axis] < 0:
        raise ValueError(f"{obj.name}: its own {'+-'[up[axis] < 0]}{'XYZ'[axis]} axis points up in the world; "
                         "motionsynth reads +Y-up or +Z-up BVH files (apply the object's rotation, or rotate it so "
                         "that +Z or +Y is up)")
    return "yz"[axis - 1]


def action_frames(action: bpy.types.Action) -> tuple[int, int]:
    """The action's first and last frame, as whole scene frames."""
    first, last = action.frame_range
    return int(round(first)), int(round(last))


def keyed_frames(action: bpy.types.Action, selected_only: bool) -> list[int]:
    """The frames holding a key on any channel of the action (only selected keys with ``selected_only``)."""
    frames = set()
    for fc in action.fcurves:
        for kp in fc.keyframe_points:
            if kp.select_control_point or not selected_only:
                frames.add(int(round(kp.co[0])))
    return sorted(frames)


def selected_bones(obj: bpy.types.Object) -> list[str]:
    """The names of the armature's selected bones, in the armature's order."""
    return [b.name for b in obj.data.bones if b.select]


def export_clip(obj: bpy.types.Object, first: int, last: int, path: Path) -> None:
    """Write frames ``first..last`` of ``obj``'s animation as BVH with Blender's exporter (armature space, scale 1;
    frames outside the action hold its first or last pose, which the mask never reads)."""
    with bpy.context.temp_override(active_object=obj, object=obj, selected_objects=[obj]):
        done = bpy.ops.export_anim.bvh(filepath=str(path), check_existing=False, frame_start=first,
                                       frame_end=last, global_scale=1.0, rotate_mode="NATIVE",
                                       root_transform_only=False)
    if done != {"FINISHED"}:
        raise RuntimeError(f"{obj.name}: Blender's BVH exporter returned {done} for {path}")


def import_sample(path: Path) -> bpy.types.Object:
    """Import a sample BVH as a new armature in the file's own axes and units, its frame 0 at scene frame
    ``IMPORT_FRAME``; the scene's frame rate and range are left as they are."""
    patch_bvh_importer()
    before = set(bpy.data.objects)
    done = bpy.ops.import_anim.bvh(filepath=str(path), target="ARMATURE", global_scale=1.0,
                                   frame_start=IMPORT_FRAME, use_fps_scale=False, update_scene_fps=False,
                                   update_scene_duration=False, rotate_mode="NATIVE", axis_forward="Y", axis_up="Z")
    new = [o for o in bpy.data.objects if o not in before and o.type == "ARMATURE"]
    if done != {"FINISHED"} or len(new) != 1:
        raise RuntimeError(f"{path}: Blender's BVH importer returned {done} ({len(new)} new armatures)")
    return new[0]


def remove_armature(obj: bpy.types.Object) -> None:
    """Delete an imported sample armature with its data and action."""
    action = obj.animation_data.action if obj.animation_data else None
    data = obj.data
    bpy.data.objects.remove(obj)
    bpy.data.armatures.remove(data)
    if action is not None:
        bpy.data.actions.remove(action)


def bake_onto(target: bpy.types.Object, source: bpy.types.Object, first: int, last: int,
              name: str) -> bpy.types.Action:
    """A new action ``name`` for ``target`` holding, at frames ``first..last``, the motion of ``source`` (a sample
    on the same bones, imported at ``IMPORT_FRAME``): each bone's armature-space deformation ``pose @ rest^-1``,
    carried over to the target's own rest pose and written as location and rotation keys in the target bone's
    rotation mode."""
    scene = bpy.context.scene
    bones = [b for b in target.data.bones if b.name in source.pose.bones]
    missing = [b.name for b in target.data.bones if b.name not in source.pose.bones]
    if missing:
        raise RuntimeError(f"{name}: the sample lacks the bones {', '.join(missing)} of {target.name}")
    rest_src = {b.name: source.data.bones[b.name].matrix_local.inverted() for b in bones}
    frames = list(range(first, last + 1))
    keys = {b.name: [] for b in bones}  # per bone: (location, rotation) per frame
    current = scene.frame_current
    for f in frames:
        scene.frame_set(f - first + IMPORT_FRAME)
        delta = {b.name: source.pose.bones[b.name].matrix @ rest_src[b.name] for b in bones}
        for b in bones:
            rest = b.matrix_local
            parent = delta[b.parent.name] if b.parent is not None else Matrix.Identity(4)
            keys[b.name].append(rest.inverted() @ parent.inverted() @ delta[b.name] @ rest)
    scene.frame_set(current)
    action = bpy.data.actions.new(name)
    for b in bones:
        _write_keys(action, target.pose.bones[b.name], frames, keys[b.name], write_location=not b.use_connect)
    return action


def _write_keys(action: bpy.types.Action, pose_bone: bpy.types.PoseBone, frames: list[int],
                basis: list[Matrix], write_location: bool) -> None:
    """Location (unless the bone is connected) and rotation keys of one bone, linear between frames."""
    channels = []
    if write_location:
        channels.append(("location", [m.to_translation() for m in basis]))
    mode = pose_bone.rotation_mode
    if mode in _EULER_ORDERS:
        eulers, prev = [], Euler((0.0, 0.0, 0.0), mode)
        for m in basis:  # each euler the closest to the last: no 360-degree flips between frames
            prev = m.to_euler(mode, prev)
            eulers.append(prev)
        channels.append(("rotation_euler", eulers))
    else:
        quats, prev = [], Quaternion()
        for m in basis:
            q = m.to_quaternion()
            q = -q if q.dot(prev) < 0 else q  # the same rotation, on the side of the last (no flips)
            quats.append(q)
            prev = q
        if mode == "AXIS_ANGLE":
            channels.append(("rotation_axis_angle", [(q.angle, *q.axis) for q in quats]))
        else:
            channels.append(("rotation_quaternion", quats))
    path = f'pose.bones["{bpy.utils.escape_identifier(pose_bone.name)}"]'  # a bone name may hold a quote or a backslash
    for prop, values in channels:
        for i in range(len(values[0])):
            fc = action.fcurves.new(f"{path}.{prop}", index=i, action_group=pose_bone.name)
            fc.keyframe_points.add(len(frames))
            fc.keyframe_points.foreach_set("co", [c for f, v in zip(frames, values) for c in (f, v[i])])
            for kp in fc.keyframe_points:
                kp.interpolation = "LINEAR"
            fc.update()
