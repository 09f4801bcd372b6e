"""What each panel task asks of ``motionsynth complete``: the frames to export and the mask spec over them.

Pure Python (no ``bpy``), so that the mapping is tested without Blender. Frame numbers here are Blender's scene
frames; the exported BVH's frame 0 is ``Request.first``, and every spec counts from there. Every task sends the
active action (plus any frames it extends into) with the whole clip given except what the task synthesises:

- ``inbetween``: the frames strictly between two keyed frames ``a < b`` (``inbetween:CONTEXT:GAP``);
- ``extend_forward`` / ``extend_backward``: N frames after the last / before the first (``predict:T`` /
  ``past:T``: the action's T frames given, the exported frames beyond them synthesised);
- ``limb_repair``: the selected bones over frames ``a..b`` (``joints:NAMES@A-B``);
- ``keyframes``: only the keyed frames given (``keyframes:F,F,...``);
- ``generate``: nothing given (``empty``), N frames from the action's first, on the armature's own rig.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

TASKS = ("inbetween", "extend_forward", "extend_backward", "limb_repair", "keyframes", "generate")
SHIPPED_MODELS = ("cmu", "bandai")
# Characters that the mask grammar reads as separators: a bone name holding one cannot go in a joints: term.
_SPEC_SEPARATORS = re.compile(r"[,@+:\s]")


class RequestError(ValueError):
    """The selection does not make a request (too few keys, no bones, ...); the message says what to select."""


@dataclass(frozen=True)
class Request:
    """One call of ``motionsynth complete``: export scene frames ``first..last`` (both included), mask ``spec``."""

    task: str
    first: int
    last: int
    spec: str
    notes: tuple[str, ...] = field(default=())

    @property
    def num_frames(self) -> int:
        return self.last - self.first + 1


def inbetween(start: int, end: int, keys: list[int]) -> Request:
    """Fill the frames strictly between the first and last of ``keys`` (the selected keys' frames)."""
    keys = _keys_in(keys, start, end, "in-betweening")
    if len(keys) < 2:
        raise RequestError("in-betweening needs two selected keys on different frames (the gap lies between them); "
                           f"selected: {_frames_text(keys)}")
    a, b = keys[0], keys[-1]
    if b - a < 2:
        raise RequestError(f"in-betweening: the selected keys at frames {a} and {b} leave no frame between them")
    notes = (f"{len(keys) - 2} selected keys between frames {a} and {b} are filled too",) if len(keys) > 2 else ()
    return Request("inbetween", start, end, f"inbetween:{a - start + 1}:{b - a - 1}", notes)


def extend(start: int, end: int, frames: int, backward: bool = False) -> Request:
    """Add ``frames`` new frames after the action's last frame (before its first with ``backward``)."""
    if frames < 1:
        raise RequestError(f"extend: {frames} frames; expected 1 or more")
    given = end - start + 1
    if backward:
        return Request("extend_backward", start - frames, end, f"past:{given}")
    return Request("extend_forward", start, end + frames, f"predict:{given}")


def limb_repair(start: int, end: int, bones: list[str], keys: list[int]) -> Request:
    """Re-synthesise ``bones`` over the span of the selected keys (the whole action when none is selected)."""
    if not bones:
        raise RequestError("limb repair: select the bones to re-synthesise (pose mode)")
    bad = [b for b in bones if _SPEC_SEPARATORS.search(b)]
    if bad:
        raise RequestError(f"limb repair: bone name(s) {', '.join(map(repr, bad))} hold a comma, '@', '+', ':' or a "
                           "blank, which the mask text reads as a separator; rename them")
    keys = _keys_in(keys, start, end, "limb repair")
    a, b = (keys[0], keys[-1]) if keys else (start, end)
    return Request("limb_repair", start, end, f"joints:{','.join(bones)}@{a - start}-{b - start}")


def keyframes(start: int, end: int, keys: list[int]) -> Request:
    """Keep only ``keys`` (the selected keys' frames, else every keyed frame) and synthesise every other frame."""
    keys = _keys_in(keys, start, end, "key-frame interpolation")
    if not keys:
        raise RequestError("key-frame interpolation: no keyed frame in the action")
    if len(keys) == end - start + 1:
        raise RequestError(f"key-frame interpolation: every frame {start}..{end} is keyed, so there is nothing to "
                           "synthesise; select the keys to keep in the Dope Sheet")
    rel = [k - start for k in keys]
    return Request("keyframes", start, end, "keyframes:" + (",".join(map(str, rel)) if len(rel) > 1
                                                              else f"at={rel[0]}"))


def generate(start: int, frames: int) -> Request:
    """``frames`` new frames from ``start`` with nothing given: the action label alone drives the motion."""
    if frames < 1:
        raise RequestError(f"generate: {frames} frames; expected 1 or more")
    return Request("generate", start, start + frames - 1, "empty")


def command_line(exe: str, request: Request, bvh: str, out_dir: str, *, up: str, checkpoint: str, samples: int,
                 seed: int, temperature: float, action: str = "", style: str = "") -> list[str]:
    """The ``motionsynth complete`` argv for ``request`` on the exported ``bvh``; samples go to ``out_dir`` as
    ``sample_K.bvh`` on the armature's rig (``--joint-map auto``: its own bones, names and rest offsets)."""
    if not checkpoint:
        raise RequestError("model: choose a shipped model or give a checkpoint path")
    argv = [exe, "complete", bvh, "--up", up, "--joint-map", "auto", "--mask", request.spec,
            "--checkpoint", checkpoint, "--samples", str(samples), "--seed", str(seed),
            "--temperature", repr(float(temperature)), "--out", out_dir, "--bvh", "--render", "none"]
    if action:
        argv += ["--action", action]
    if style:
        argv += ["--style", style]
    return argv


def action_name(base: str, task: str, seed: int, sample: int) -> str:
    """The name of a sample's new action: the source action, the task, the seed and the sample (from 1)."""
    return f"{base}.{task}.seed{seed}.{sample}"


def _keys_in(keys: list[int], start: int, end: int, what: str) -> list[int]:
    """The distinct key frames, sorted; a key outside the action's frames is refused, naming it."""
    keys = sorted(set(keys))
    outside = [k for k in keys if not start <= k <= end]
    if outside:
        raise RequestError(f"{what}: selected key(s) at frame(s) {_frames_text(outside)} lie outside the action's "
                           f"frames {start}..{end}")
    return keys


def _frames_text(frames: list[int]) -> str:
    return ", ".join(map(str, frames)) if frames else "none"
