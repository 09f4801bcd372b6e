"""Run inside Blender (``blender --background --factory-startup --python THIS -- OUT.json A.bvh B.bvh ...``):
import each BVH file with Blender's own importer (``bpy.ops.import_anim.bvh``) and write every bone's world head
position at every frame to OUT.json, in the file's own axes and units (``axis_forward="Y", axis_up="Z"``: no axis
conversion, scale 1). Used by tests/formats/test_bvh_blender.py; needs nothing but Blender.

Blender 3.4's importer (Debian bookworm's ``blender``) opens files with mode ``'rU'``, which the Python 3.11 it runs
under refuses (``ValueError: invalid mode: 'rU'``). The module gets an ``open`` of its own that drops the ``U``;
the file is read exactly as before (universal newlines are Python 3's default). Releases that open with ``'r'``
are left alone.
"""

import builtins
import inspect
import json
import sys

import bpy


def _patch_ru() -> bool:
    """Give io_anim_bvh.import_bvh an ``open`` without ``'U'`` where it asks for ``'rU'``; True if it did."""
    from io_anim_bvh import import_bvh

    if "'rU'" not in inspect.getsource(import_bvh):
        return False

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

    import_bvh.open = open_without_u  # module globals come before builtins
    return True


def heads(path: str) -> dict:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_anim.bvh(filepath=path, target="ARMATURE", global_scale=1.0, frame_start=1,
                                     use_fps_scale=False, update_scene_fps=False, update_scene_duration=True,
                                     rotate_mode="NATIVE", axis_forward="Y", axis_up="Z")
    if result != {"FINISHED"}:
        raise RuntimeError(f"{path}: import_anim.bvh returned {result}")
    arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
    action = arm.animation_data.action
    first, last = (int(round(f)) for f in action.frame_range)
    names = [b.name for b in arm.pose.bones]
    frames = []
    for f in range(first, last + 1):
        bpy.context.scene.frame_set(f)
        frames.append([list(arm.matrix_world @ b.head) for b in arm.pose.bones])
    return {"names": names, "first_frame": first, "heads": frames}


def main() -> None:
    args = sys.argv[sys.argv.index("--") + 1:]
    out, files = args[0], args[1:]
    patched = _patch_ru()
    record = {"blender": bpy.app.version_string, "python": sys.version.split()[0], "patched_rU": patched,
              "files": {path: heads(path) for path in files}}
    with builtins.open(out, "w") as f:
        json.dump(record, f)


main()
