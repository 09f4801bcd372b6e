"""Receiving and reading uploaded motion files without trusting them.

The multipart body is parsed while it streams in, so the size limit holds even when the client sends no (or
a false) Content-Length, and the file's bytes go straight into the server's own temporary folder (Starlette's
form parser would spool large parts into the system's temporary folder instead). The stored name is a random
one (a fresh folder, a file name cut down to letters, digits and ``._-``, a whitelisted suffix): nothing the
client sends can point outside that folder.
"""

from __future__ import annotations

import re
import shutil
import tokenize
import uuid
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import AsyncIterator

import numpy as np
from python_multipart.exceptions import MultipartParseError
from python_multipart.multipart import MultipartParser, parse_options_header

#: File suffixes `motionsynth.formats.load` can read (it tells CMU from H3.6M text by the column count).
UPLOAD_SUFFIXES = (".bvh", ".npz", ".npy", ".txt")
# Room for the multipart framing and small form fields on top of the file itself.
_MULTIPART_OVERHEAD = 64 * 1024
_MAX_FIELD_BYTES = 1024


class UploadError(Exception):
    """An upload the server refuses; ``status`` is the HTTP status to answer with."""

    def __init__(self, status: int, message: str):
        super().__init__(message)
        self.status = status
        self.message = message


@dataclass
class ReceivedUpload:
    path: Path | None = None  # where the file part was written (random name, checked suffix)
    filename: str | None = None  # the client's file name, for display only
    size: int = 0
    fields: dict[str, str] = field(default_factory=dict)


def safe_display_name(filename: str) -> str:
    """The last path component of a client's file name, printable and at most 120 characters."""
    name = filename.replace("\\", "/").rsplit("/", 1)[-1]
    name = "".join(c for c in name if c.isprintable()).strip() or "upload"
    return name[:120]


async def receive_upload(stream: AsyncIterator[bytes], content_type: str, folder: Path,
                         max_file_bytes: int) -> ReceivedUpload:
    """Parse a ``multipart/form-data`` body with one ``file`` part into ``folder``.

    Raises:
        UploadError: 415 for a body that is not multipart or a file of an unreadable type, 413 when the body
            or the file is larger than ``max_file_bytes``, 400 for a malformed body, 422 when the ``file``
            part is missing.
    """
    kind, params = parse_options_header(content_type or "")
    if kind != b"multipart/form-data" or b"boundary" not in params:
        raise UploadError(415, "file: send the motion as multipart/form-data with a 'file' part "
                               f"(got Content-Type {content_type or 'none'!r})")
    result = ReceivedUpload()
    state: dict = {"headers": {}, "field": b"", "value": b"", "name": None, "sink": None, "buffer": None}

    def on_header_field(data: bytes, start: int, end: int) -> None:
        state["field"] += data[start:end]

    def on_header_value(data: bytes, start: int, end: int) -> None:
        state["value"] += data[start:end]

    def on_header_end() -> None:
        state["headers"][state["field"].decode("latin-1").lower()] = state["value"].decode("latin-1")
        state["field"], state["value"] = b"", b""

    def on_headers_finished() -> None:
        _, disp = parse_options_header(state["headers"].get("content-disposition", ""))
        name = disp.get(b"name", b"").decode("utf-8", "replace")
        filename = disp.get(b"filename")
        state["name"] = name
        if name == "file" and filename is not None:
            if result.path is not None:
                raise UploadError(400, "file: send one file per upload")
            display = safe_display_name(filename.decode("utf-8", "replace"))
            suffix = Path(display).suffix.lower()
            if suffix not in UPLOAD_SUFFIXES:
                raise UploadError(415, f"file: cannot read {display!r}: expected one of "
                                       f"{', '.join(UPLOAD_SUFFIXES)} (BVH, npz/npy arrays, CMU/H3.6M exp-map text)")
            result.filename = display
            # A fresh folder per upload, holding the file under a cleaned copy of its name: readers that take
            # labels from the name (Bandai-Namco's dataset-2_{content}_{style}_{id}.bvh) still find them.
            stem = re.sub(r"[^A-Za-z0-9._-]+", "_", display[: -len(suffix)]).strip("._")[:100] or "upload"
            result.path = folder / f"upload-{uuid.uuid4().hex}" / f"{stem}{suffix}"
            result.path.parent.mkdir()
            state["sink"] = open(result.path, "wb")
        elif filename is None:
            state["buffer"] = bytearray()
        # Any other file part is skipped: its bytes still count against the size of the whole body.

    def on_part_data(data: bytes, start: int, end: int) -> None:
        if state["sink"] is not None:
            result.size += end - start
            if result.size > max_file_bytes:
                raise UploadError(413, f"file: {result.filename} is larger than the limit of "
                                       f"{_mb(max_file_bytes)}")
            state["sink"].write(data[start:end])
        elif state["buffer"] is not None:
            state["buffer"] += data[start:end]
            if len(state["buffer"]) > _MAX_FIELD_BYTES:
                raise UploadError(413, f"{state['name'] or 'field'}: form field longer than {_MAX_FIELD_BYTES} bytes")

    def on_part_end() -> None:
        if state["sink"] is not None:
            state["sink"].close()
        elif state["buffer"] is not None and state["name"]:
            result.fields[state["name"]] = bytes(state["buffer"]).decode("utf-8", "replace")
        state.update(headers={}, name=None, sink=None, buffer=None)

    callbacks = dict(on_header_field=on_header_field, on_header_value=on_header_value, on_header_end=on_header_end,
                     on_headers_finished=on_headers_finished, on_part_data=on_part_data, on_part_end=on_part_end)
    parser = MultipartParser(params[b"boundary"], callbacks)
    received = 0
    try:
        async for chunk in stream:
            received += len(chunk)
            if received > max_file_bytes + _MULTIPART_OVERHEAD:
                raise UploadError(413, f"file: upload is larger than the limit of {_mb(max_file_bytes)}")
            parser.write(chunk)
        parser.finalize()
    except MultipartParseError as e:
        discard(result)
        raise UploadError(400, f"file: malformed multipart body ({e})") from None
    except BaseException:
        discard(result)
        raise
    finally:
        if state["sink"] is not None and not state["sink"].closed:
            state["sink"].close()
    if result.path is None:
        raise UploadError(422, "file: the upload has no 'file' part with a file name")
    return result


def discard(upload: ReceivedUpload) -> None:
    """Remove an upload's file and its folder."""
    if upload.path is not None:
        shutil.rmtree(upload.path.parent, ignore_errors=True)


def check_npz_size(path: Path, max_unpacked_bytes: int, display: str) -> None:
    """Refuse an .npz whose members would unpack to more than ``max_unpacked_bytes`` (a zip bomb).

    The member sizes come from the archive's directory, which zipfile enforces while reading, so a lying
    directory cannot make numpy read more than it states.
    """
    try:
        with zipfile.ZipFile(path) as archive:
            total = sum(info.file_size for info in archive.infolist())
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as e:
        raise UploadError(400, f"file: {display} is not a valid .npz archive ({e})") from None
    if total > max_unpacked_bytes:
        raise UploadError(413, f"file: {display} unpacks to {_mb(total)}, more than the limit of "
                               f"{_mb(max_unpacked_bytes)}")


def check_npy_header(path: Path, max_unpacked_bytes: int, display: str) -> None:
    """Refuse an .npy whose header promises more than ``max_unpacked_bytes`` or pickled objects."""
    try:
        with open(path, "rb") as f:
            version = np.lib.format.read_magic(f)
            read_header = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                           else np.lib.format.read_array_header_2_0)  # 3.0 differs only in the text encoding
            shape, _, dtype = read_header(f, max_header_size=10_000)
    except (ValueError, OSError, EOFError, SyntaxError, tokenize.TokenError) as e:  # numpy's header parser's errors
        raise UploadError(400, f"file: {display} is not a valid .npy array ({e})") from None
    if dtype.hasobject:
        raise UploadError(400, f"file: {display} holds Python objects; send a plain float array")
    if int(np.prod(shape, dtype=np.float64)) * dtype.itemsize > max_unpacked_bytes:
        raise UploadError(413, f"file: {display} holds an array {tuple(shape)} larger than the limit of "
                               f"{_mb(max_unpacked_bytes)}")


def _mb(n: int) -> str:
    return f"{n / 2**20:.1f} MB" if n >= 2**20 else f"{n} bytes"
