"""Small JSON records that sit beside motion files (label files, joint maps), read with a nesting limit.

Python's JSON parser recurses once per ``[`` or ``{``, so a file of a few thousand brackets raises a
`RecursionError` rather than a ``ValueError``. These records are flat (a label file is one object of strings),
so anything nested deeper than `MAX_JSON_DEPTH` is refused up front, in one pass over the text, with the
caller's error type naming the file.
"""

from __future__ import annotations

import json
import re
from typing import Any

from motionsynth.errors import FormatError

#: Deepest nesting of arrays and objects a record may have (a label file needs 1, a skeleton JSON 3).
MAX_JSON_DEPTH = 32
# A JSON string (skipped whole, so that brackets inside it do not count) or one bracket.
_STRING_OR_BRACKET = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]')


def json_depth(text: str, stop_above: int | None = None) -> int:
    """The deepest nesting of arrays and objects in a JSON text (0 for a scalar); linear in the text's length.

    Stops counting as soon as the depth passes ``stop_above`` (and returns that depth).
    """
    depth = deepest = 0
    for m in _STRING_OR_BRACKET.finditer(text):
        token = m.group()
        if token in "[{":
            depth += 1
            deepest = max(deepest, depth)
            if stop_above is not None and depth > stop_above:
                break
        elif token in "]}":
            depth -= 1
    return deepest


def loads_record(text: str, where: object, what: str = "JSON record", max_depth: int = MAX_JSON_DEPTH,
                 error: type[Exception] = FormatError) -> Any:
    """``json.loads(text)``, refusing text nested deeper than ``max_depth`` before it is parsed.

    Args:
        text: the JSON text.
        where: the file (or entry) it came from, for the message.
        what: what the record is, for the message (``"label file"``).
        max_depth: deepest nesting of arrays and objects accepted.
        error: the exception type to raise (`FormatError` by default; a joint map raises `RigError`).
    Raises:
        error: the text is not JSON, or is nested deeper than ``max_depth``.
    """
    depth = json_depth(text, stop_above=max_depth)
    if depth > max_depth:
        raise error(f"{where}: not a {what}: its JSON nests arrays and objects deeper than {max_depth} levels")
    try:
        return json.loads(text)
    except ValueError as e:
        raise error(f"{where}: not a {what} ({e})") from None
