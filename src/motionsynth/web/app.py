"""The local web editor: a FastAPI app that serves the page in ``static/`` and a JSON API.

    from motionsynth.web import create_app
    from motionsynth.web.models import shipped_models
    app = create_app(models=shipped_models(), data_root="../shared/data")   # then: uvicorn.run(app)
    app = create_app(motionsynth.load("cmu"))                               # or one loaded model

The server offers several models (`motionsynth.web.models`: every shipped checkpoint and any ``--checkpoint``),
each loaded on first use. Every motion's info lists the models that take its skeleton (``models``; when none does,
``model_message`` says which skeletons the models want), a job names its model (``model``, default: the first that
fits), and a job for a motion that its model does not take is refused with a 422 before it is queued.

Motions live in memory under short random ids (uploads, demo clips, synthesised samples; the newest
``Limits.max_motions`` are kept). Samples come back at their input's frame rate, with its frame count and frame
numbers (the synthesizer works at its own rate and resamples back: `Synthesizer.complete`, ``rate="input"``), so
masks sent and received always count the input's frames; generated samples are at the model's rate. A sample
downloads as ``<clip>_<task>_<seed>_sample<k>.bvh`` (or ``.npz``). Files are only ever written inside one folder
made with ``tempfile.mkdtemp`` (uploads while they are parsed, downloads while they are written), which is removed
when the app shuts down. Every client error is a 4xx answer whose ``detail`` names the field at fault.

Only the editor's own page gets in (`motionsynth.web.security`): requests must name the server by one of its own
names (``Host``), changes must come from its own origin (``Origin``), and the API wants the per-launch access
token (``Authorization: Bearer TOKEN``, or ``?token=``; 401 without). An upload's skeleton is bounded
(``Limits.max_joints``, ``max_depth``, ``max_channels``, stated in ``GET /api/info``), so that reading it and
mapping it onto the models costs time linear in its size; a bigger one is a 413 naming the limit.
"""

from __future__ import annotations

import json
import logging
import os
import re
import shutil
import tempfile
import threading
import uuid
import weakref
from collections import OrderedDict
from contextlib import asynccontextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np
from fastapi import APIRouter, Depends, FastAPI, HTTPException, Query, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from starlette.concurrency import run_in_threadpool
from swagger_ui_bundle import swagger_ui_path

from motionsynth.errors import USER_ERRORS, SizeLimitError
from motionsynth.formats.bvh import BVHWriteReport
from motionsynth.motion import Motion
from motionsynth.web import schemas
from motionsynth.web.demos import DemoEntry, find_demo_clips
from motionsynth.web.jobs import Job, JobManager
from motionsynth.web.models import ModelEntry, ModelRegistry, ModelUnavailable
from motionsynth.web.security import Access, AccessMiddleware, token_dependency
from motionsynth.web.uploads import (UploadError, check_npy_header, check_npz_size, discard, receive_upload)

log = logging.getLogger("motionsynth.web")
STATIC_DIR = Path(__file__).parent / "static"


@dataclass(frozen=True)
class Limits:
    """What one request may ask of the server."""

    max_upload_bytes: int = 20 * 2**20
    max_frames: int = 20_000
    max_samples: int = 16
    max_unpacked_bytes: int = 256 * 2**20  # an .npz/.npy may not unpack to more than this
    max_motions: int = 256  # motions kept in memory; the oldest are dropped first ...
    max_motion_bytes: int = 2 * 2**30  # ... also once their positions take more than this
    max_jobs: int = 64
    # An uploaded skeleton's size: what mapping it onto the models costs grows with joints x depth.
    max_joints: int = 1024
    max_depth: int = 256  # levels of the tree (a lone root: 1; a BVH's End Sites count)
    max_channels: int = 6 * 1024  # BVH values per frame

    def reader_limits(self, fmt: str) -> dict[str, int]:
        """The size limits as the reader of ``fmt`` (`motionsynth.formats.FORMATS`) takes them; readers of
        fixed skeletons (exp-map tables, AMASS) take none."""
        if fmt == "bvh":
            return {"max_joints": self.max_joints, "max_depth": self.max_depth, "max_channels": self.max_channels}
        if fmt in ("npz", "npy"):
            return {"max_joints": self.max_joints, "max_depth": self.max_depth}
        return {}


@dataclass
class StoredMotion:
    id: str
    name: str
    origin: Literal["upload", "demo", "sample"]
    motion: Motion
    job_id: str | None = None
    mask: np.ndarray | None = None  # (T, J) bool for samples: the mask they were completed from
    download: str | None = None  # file name stem for downloads (samples: <clip>_<task>_<seed>_sample<k>)
    bvh_fit: schemas.BVHFit | None = None  # the BVH download's fit residual, once measured (the motion never changes)

    def info(self) -> schemas.MotionInfo:
        m = self.motion
        return schemas.MotionInfo(id=self.id, name=self.name, origin=self.origin, frames=m.num_frames, fps=m.fps,
                                  joints=m.num_joints, skeleton=m.skeleton.name, labels=m.labels, format=m.format,
                                  job_id=self.job_id)


class MotionStore:
    """Thread-safe id -> motion map that keeps the newest ``capacity`` entries within ``max_bytes``."""

    def __init__(self, capacity: int, max_bytes: int):
        self.capacity = capacity
        self.max_bytes = max_bytes
        self._items: OrderedDict[str, StoredMotion] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()

    def add(self, name: str, origin: str, motion: Motion, job_id: str | None = None,
            mask: np.ndarray | None = None, download: str | None = None) -> StoredMotion:
        item = StoredMotion(uuid.uuid4().hex[:12], name, origin, motion, job_id, mask,  # type: ignore[arg-type]
                            download)
        with self._lock:
            self._items[item.id] = item
            self._bytes += motion.positions.nbytes
            while len(self._items) > 1 and (len(self._items) > self.capacity or self._bytes > self.max_bytes):
                _, old = self._items.popitem(last=False)
                self._bytes -= old.motion.positions.nbytes
        return item

    def get(self, motion_id: str) -> StoredMotion:
        with self._lock:
            item = self._items.get(motion_id)
        if item is None:
            raise HTTPException(404, f"motion_id: no motion {motion_id!r} (the server keeps the newest "
                                     f"{self.capacity}; upload or open it again)")
        return item

    def remove(self, motion_id: str) -> None:
        with self._lock:
            item = self._items.pop(motion_id, None)
            if item is None:
                raise HTTPException(404, f"motion_id: no motion {motion_id!r}")
            self._bytes -= item.motion.positions.nbytes

    def list(self) -> list[StoredMotion]:
        with self._lock:
            return list(self._items.values())


# ---------------------------------------------------------------------------------------------- helpers
def mask_to_rows(mask: np.ndarray) -> list[str]:
    """(T, J) bool -> one '0'/'1' string per frame."""
    table = np.where(np.asarray(mask, bool), ord("1"), ord("0")).astype(np.uint8)
    return [row.tobytes().decode("ascii") for row in table]


def _positions_json(positions: np.ndarray) -> str:
    # 0.1 mm is far below what a viewer shows and keeps a long clip's JSON a third of full precision.
    return json.dumps(np.round(positions.astype(np.float64), 4).tolist())


def _skeleton_info(motion: Motion) -> schemas.SkeletonInfo:
    s = motion.skeleton
    return schemas.SkeletonInfo(name=s.name, joint_names=list(s.joint_names), parents=list(s.parents),
                                parts={k: list(v) for k, v in s.parts.items()})


def _safe_filename(name: str, suffix: str) -> str:
    """A download name from a motion's display name: ``walk.bvh sample 2`` -> ``walk_sample_2.bvh``."""
    name = re.sub(r"\.(bvh|npz|npy|txt)\b", "", name, flags=re.IGNORECASE)
    stem = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "motion"
    return f"{stem[:80]}{suffix}"


def _task_word(job: Job) -> str:
    """A job's task for download names: the kinds of its mask's terms (``inbetween``, ``predict-joints``; an
    array mask by its text form where it has one, else ``custom``), or ``generate``."""
    from motionsynth.masks import MaskSpec, mask_to_spec

    if job.task == "generate":
        return "generate"
    spec = None
    try:
        if job.spec is not None:
            spec = MaskSpec.parse(job.spec)
        elif job.mask is not None:
            spec = mask_to_spec(job.mask, job.motion.skeleton if job.motion is not None else None)
    except Exception:  # a name is never worth failing a finished job for
        spec = None
    if spec is None:
        return "custom"
    return "-".join(dict.fromkeys(str(t).split(":")[0] for t in spec.terms))


def _sample_download_name(clip: str, job: Job, k: int) -> str:
    """``<clip>_<task>_<seed>_sample<k>`` (k from 1; seed ``random`` for an unseeded job)."""
    stem = _safe_filename(clip, "")[:60]
    seed = "random" if job.seed is None else str(job.seed)
    return f"{stem}_{_task_word(job)}_{seed}_sample{k}"


def _load_motion_file(path: Path, limits: Limits, display: str) -> Motion:
    """Read an uploaded file with `motionsynth.formats.load`; any failure becomes an `UploadError`."""
    from motionsynth import formats

    if path.suffix == ".npz":
        check_npz_size(path, limits.max_unpacked_bytes, display)
    elif path.suffix == ".npy":
        check_npy_header(path, limits.max_unpacked_bytes, display)
    try:
        fmt = formats.detect_format(path)
        motion = formats.load(path, format=fmt, **limits.reader_limits(fmt))
    except MemoryError:
        raise UploadError(413, f"file: {display} describes more data than the server can hold") from None
    except SizeLimitError as e:  # named by the server's setting, not the reader's keyword
        raise UploadError(413, f"file: {display}: {e.found}; this server takes at most {e.value} "
                               f"(limits.{e.limit} in GET /api/info)") from None
    except USER_ERRORS as e:
        raise UploadError(400, f"file: cannot read {display}: {_without_path(str(e), path, display)}") from None
    except Exception as e:  # a reader bug (tests/fuzz hunts them): still the file's 400, never a 500
        log.warning("reader failed unexpectedly on %s", display, exc_info=True)
        raise UploadError(400, f"file: cannot read {display}: the reader failed unexpectedly ({type(e).__name__}: "
                               f"{_without_path(str(e), path, display)})") from None
    if not isinstance(motion, Motion):
        raise UploadError(400, f"file: {display} did not hold a motion")
    if motion.num_frames > limits.max_frames:
        raise UploadError(413, f"file: {display} has {motion.num_frames} frames, more than the limit of "
                               f"{limits.max_frames}")
    if motion.num_frames < 1:
        raise UploadError(400, f"file: {display} has no frames")
    return motion


def _without_path(message: str, path: Path, display: str) -> str:
    """A reader's message with the server's temporary path replaced by the client's file name (once)."""
    message = message.replace(str(path), display)
    return message[len(display) + 2:] if message.startswith(display + ": ") else message


def _validation_message(errors: list[dict[str, Any]]) -> str:
    parts = []
    for err in errors[:5]:
        loc = [str(x) for x in err.get("loc", ()) if x not in ("body", "query", "path")]
        # Drop pydantic's union branch names ("str", "list[list[bool]]") from the location.
        loc = [x for x in loc if not re.fullmatch(r"[a-z]+\[.*\]|str|int|bool|float", x)]
        # A client's odd key ("", "\n", "a b") is quoted, so that the detail stays one readable line.
        loc = [x if x and x.isprintable() and x == x.strip() else repr(x) for x in loc]
        parts.append(f"{'.'.join(loc) or 'request'}: {err.get('msg', 'invalid')}")
    return "; ".join(parts)


# ---------------------------------------------------------------------------------------------- the app
def create_app(synthesizer: Any = None, *, models: ModelRegistry | None = None,
               data_root: str | os.PathLike | None = None, limits: Limits = Limits(),
               temp_parent: str | os.PathLike | None = None, access: Access | None = None) -> FastAPI:
    """The editor's app.

    Args:
        synthesizer: one model: an object with ``complete(motion, mask, action=, style=, samples=, seed=)``,
            ``generate(action, style=, frames=, samples=, seed=)``, ``actions``, ``styles``, ``skeleton`` and
            ``fps`` (as `motionsynth.synthesize.load` returns; ``check_motion`` and a ``temperature`` keyword are
            used when it has them). None (and no ``models``) serves a viewer that cannot synthesise.
        models: the server's models instead (`motionsynth.web.models.shipped_models`), each loaded on first use.
        data_root: folder with the datasets whose test clips are offered as demos (default:
            ``$MOTIONSYNTH_DATA``; no demos when neither is set).
        limits: sizes and counts a request may ask for.
        temp_parent: where to make the server's temporary folder (default: the system's).
        access: who the server answers (`motionsynth.web.security`): the names it goes by and its access token.
            Default: loopback names and a fresh token, which is ``app.state.access.token``
            (``app.state.access.page_url("http://127.0.0.1:8000")`` is the page's address with it).
    """
    from motionsynth import __version__

    root = _resolve_data_root(data_root)
    demos: dict[str, DemoEntry] = {d.id: d for d in find_demo_clips(root)}
    workdir = Path(tempfile.mkdtemp(prefix="motionsynth-web-", dir=temp_parent))
    store = MotionStore(limits.max_motions, limits.max_motion_bytes)

    def store_job_results(job: Job) -> None:
        base = job.motion_id and _name_of(store, job.motion_id) or (job.action or "motion")
        for k, m in enumerate(job.results):
            # The mask as the synthesizer applied it (at the sample's frames), else the one asked for.
            mask = next((x for x in (m.extras.get("mask"), job.mask)
                         if x is not None and np.shape(x) == m.positions.shape[:2]), None)
            item = store.add(f"{base} sample {k + 1}", "sample", m, job_id=job.id,
                             mask=None if mask is None else np.asarray(mask, bool),
                             download=_sample_download_name(base, job, k + 1))
            job.result_ids.append(item.id)

    if models is not None and synthesizer is not None:
        raise ValueError("create_app takes a synthesizer or models, not both")
    registry = models if models is not None else (
        ModelRegistry.single(synthesizer) if synthesizer is not None else ModelRegistry([]))
    jobs = JobManager(synthesizer, store_job_results, limits.max_jobs) if registry else None

    def motion_info(item: StoredMotion) -> schemas.MotionInfo:
        info = item.info()
        if registry:
            info.models = [e.name for e in registry.fitting(item.motion)]
            if not info.models:
                info.model_message = registry.refusal(item.motion)
        return info

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        yield
        if jobs is not None:
            await run_in_threadpool(jobs.shutdown)
        shutil.rmtree(workdir, ignore_errors=True)

    # /docs is served below from the swagger-ui-bundle package (FastAPI's own page loads Swagger UI from a CDN, which
    # a machine without internet cannot reach); no ReDoc page, which has no local copy.
    app = FastAPI(title="motionsynth editor", version=__version__, lifespan=lifespan, docs_url=None, redoc_url=None,
                  description="Upload or pick a motion, mask what to synthesise, draw K samples, download BVH/npz.")
    app.state.workdir = workdir
    app.state.store = store
    app.state.jobs = jobs
    app.state.models = registry
    app.state.limits = limits
    access = access if access is not None else Access()
    app.state.access = access
    app.add_middleware(AccessMiddleware, access=access)  # Host and Origin, before any route
    # Every /api route needs the token; the page's own files carry nothing private and load without it.
    api = APIRouter(dependencies=[Depends(token_dependency(access.token))] if access.token else [])
    # If the app is dropped without a shutdown (a test that never started it), the folder still goes.
    weakref.finalize(app, shutil.rmtree, workdir, True)

    @app.exception_handler(RequestValidationError)
    async def validation_error(request: Request, exc: RequestValidationError) -> JSONResponse:
        return JSONResponse(status_code=422, content={"detail": _validation_message(exc.errors()),
                                                      "errors": jsonable_encoder(exc.errors(), exclude={"input"})})

    err = {"model": schemas.ErrorResponse}

    # ------------------------------------------------------------------ page
    @app.get("/", include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(STATIC_DIR / "index.html", headers={"Cache-Control": "no-cache"})

    app.mount("/static", StaticFiles(directory=STATIC_DIR), name="static")

    app.mount("/docs-assets", StaticFiles(directory=swagger_ui_path), name="docs-assets")

    @app.get("/docs", include_in_schema=False)
    def api_docs() -> HTMLResponse:
        """The interactive API page, every asset local."""
        return get_swagger_ui_html(openapi_url=app.openapi_url, title=f"{app.title}: API",
                                   swagger_js_url="/docs-assets/swagger-ui-bundle.js",
                                   swagger_css_url="/docs-assets/swagger-ui.css",
                                   swagger_favicon_url="/docs-assets/favicon-32x32.png")

    # ------------------------------------------------------------------ info
    @api.get("/api/info", response_model=schemas.ServerInfo, tags=["info"])
    def info() -> schemas.ServerInfo:
        return schemas.ServerInfo(version=__version__, synthesizer=_synth_info(registry.default),
                                  models=registry.infos(), demos=len(demos),
                                  limits=schemas.LimitsInfo(max_upload_bytes=limits.max_upload_bytes,
                                                            max_frames=limits.max_frames,
                                                            max_samples=limits.max_samples,
                                                            max_joints=limits.max_joints,
                                                            max_depth=limits.max_depth,
                                                            max_channels=limits.max_channels))

    @api.get("/api/demos", response_model=list[schemas.DemoClip], tags=["motions"])
    def list_demos() -> list[schemas.DemoClip]:
        return [schemas.DemoClip(id=d.id, name=d.name, dataset=d.dataset, labels=d.labels) for d in demos.values()]

    @api.post("/api/demos/open", response_model=schemas.MotionInfo, status_code=201, tags=["motions"],
              responses={404: err, 500: err})
    async def open_demo(body: schemas.OpenDemoRequest) -> schemas.MotionInfo:
        entry = demos.get(body.demo_id)
        if entry is None:
            raise HTTPException(404, f"demo_id: no demo clip {body.demo_id!r}; GET /api/demos lists them")
        motion = await run_in_threadpool(_load_demo, entry)
        return motion_info(store.add(entry.name, "demo", motion))

    # ------------------------------------------------------------------ motions
    @api.post("/api/motions", response_model=schemas.MotionInfo, status_code=201, tags=["motions"],
              responses={400: err, 413: err, 415: err, 422: err},
              openapi_extra={"requestBody": {"required": True, "content": {"multipart/form-data": {"schema": {
                  "type": "object", "required": ["file"], "properties": {
                      "file": {"type": "string", "format": "binary",
                               "description": ".bvh, .npz, .npy or CMU/H3.6M exp-map .txt"},
                      "action": {"type": "string", "description": "action label to attach"},
                      "style": {"type": "string", "description": "style label to attach"}}}}}}})
    async def upload_motion(request: Request) -> schemas.MotionInfo:
        """Upload a motion file as multipart/form-data (part ``file``); it is parsed with
        `motionsynth.formats.load` and kept in memory."""
        declared = request.headers.get("content-length")
        if declared and declared.isdigit() and int(declared) > limits.max_upload_bytes + 64 * 1024:
            raise HTTPException(413, f"file: upload of {int(declared)} bytes is larger than the limit of "
                                     f"{limits.max_upload_bytes} bytes")
        try:
            upload = await receive_upload(request.stream(), request.headers.get("content-type", ""), workdir,
                                          limits.max_upload_bytes)
        except UploadError as e:
            raise HTTPException(e.status, e.message) from None
        try:
            if upload.size == 0:
                raise UploadError(400, f"file: {upload.filename} is empty")
            motion = await run_in_threadpool(_load_motion_file, upload.path, limits, upload.filename)
        except UploadError as e:
            raise HTTPException(e.status, e.message) from None
        finally:
            discard(upload)
        labels = dict(motion.labels)
        if labels.get("action") == upload.path.parent.name:  # CMU's reader takes the action from the folder
            labels.pop("action")
        for key in ("action", "style"):
            value = upload.fields.get(key, "").strip()
            if value:
                labels[key] = value[:100]
        motion = replace(motion, labels=labels, source=upload.filename)
        return motion_info(store.add(upload.filename, "upload", motion))

    @api.get("/api/motions", response_model=list[schemas.MotionInfo], tags=["motions"])
    def list_motions() -> list[schemas.MotionInfo]:
        return [motion_info(item) for item in store.list()]

    @api.get("/api/motions/{motion_id}", response_model=schemas.MotionFrames, tags=["motions"],
             responses={404: err})
    def motion_frames(motion_id: str) -> Response:
        """A motion's frames: positions (T, J, 3) in metres, Y up, with its skeleton and rate."""
        item = store.get(motion_id)
        head = motion_info(item).model_dump()
        head["skeleton_info"] = _skeleton_info(item.motion).model_dump()
        head["mask"] = mask_to_rows(item.mask) if item.mask is not None else None
        # The positions are spliced in as text: validating 10^6 floats through pydantic buys nothing.
        body = json.dumps(head)[:-1] + ', "positions": ' + _positions_json(item.motion.positions) + "}"
        return Response(body, media_type="application/json")

    @api.delete("/api/motions/{motion_id}", status_code=204, tags=["motions"], responses={404: err})
    def delete_motion(motion_id: str) -> Response:
        store.remove(motion_id)
        return Response(status_code=204)

    @api.get("/api/motions/{motion_id}/download", tags=["motions"], responses={
        404: err, 200: {"content": {"application/octet-stream": {}}, "description": "the motion file"}})
    async def download(motion_id: str, format: Literal["bvh", "npz"] = Query("bvh")) -> Response:
        """The motion as BVH (`motionsynth.formats.bvh.write_bvh`) or npz (`motionsynth.formats.save`)."""
        item = store.get(motion_id)
        data, report = await run_in_threadpool(_write_motion, item.motion, format, workdir, item.mask)
        filename = _safe_filename(item.download or item.name, f".{format}")
        media = "text/plain; charset=utf-8" if format == "bvh" else "application/octet-stream"
        headers = {"Content-Disposition": f'attachment; filename="{filename}"'}
        if report is not None:
            headers.update(_fit_headers(_remember_fit(item, report)))
        return Response(data, media_type=media, headers=headers)

    @api.get("/api/motions/{motion_id}/bvh-fit", response_model=schemas.BVHFit, tags=["motions"],
             responses={404: err, 500: err})
    async def bvh_fit(motion_id: str) -> schemas.BVHFit:
        """How closely the motion's BVH download reproduces its positions: the page shows it beside the download
        button before anyone downloads, so the file is written and measured here (once per motion), not kept."""
        item = store.get(motion_id)
        if item.bvh_fit is None:
            _, report = await run_in_threadpool(_write_motion, item.motion, "bvh", workdir)
            _remember_fit(item, report)
        assert item.bvh_fit is not None
        return item.bvh_fit

    # ------------------------------------------------------------------ masks
    @api.post("/api/masks", response_model=schemas.MaskResponse, tags=["synthesis"], responses={404: err, 422: err})
    def make_mask(body: schemas.MaskRequest) -> schemas.MaskResponse:
        """Turn a mask text (``predict:25``, ``inbetween:10:30``, ``joints:left_arm@30-90``, ...) into the
        (T, J) mask of a motion, for the page to show and edit."""
        item = store.get(body.motion_id)
        mask = _parse_spec(body.spec, item.motion, body.seed, field="spec")
        return schemas.MaskResponse(spec=body.spec, frames=mask.shape[0], joints=mask.shape[1],
                                    mask=mask_to_rows(mask), given_fraction=float(mask.mean()))

    # ------------------------------------------------------------------ jobs
    @api.post("/api/jobs", response_model=schemas.JobStatus, status_code=202, tags=["synthesis"],
              responses={404: err, 422: err, 503: err})
    def create_job(body: schemas.JobRequest) -> schemas.JobStatus:
        """Start synthesising ``samples`` motions: completing ``motion_id`` under ``mask``, or, without a
        motion, generating ``frames`` frames of ``action``. Poll GET /api/jobs/{id}."""
        if jobs is None:
            raise HTTPException(503, "synthesizer: this server has no model loaded; start it with "
                                     "`motionsynth serve --checkpoint FILE`")
        if body.samples > limits.max_samples:
            raise HTTPException(422, f"samples: at most {limits.max_samples} per job, got {body.samples}")
        item = store.get(body.motion_id) if body.motion_id is not None else None
        entry, synth = _choose_model(registry, body.model, item.motion if item is not None else None)
        action = _check_label("action", body.action, getattr(synth, "actions", ()))
        style = _check_label("style", body.style, getattr(synth, "styles", ()))
        if body.temperature is not None and body.temperature != 1.0 and not _takes_temperature(synth):
            raise HTTPException(422, f"temperature: model {entry.name!r} takes no temperature")
        temperature = body.temperature if _takes_temperature(synth) else None
        if body.motion_id is None:
            if body.mask is not None:
                raise HTTPException(422, "mask: a mask needs a motion_id to apply to")
            if action is None and getattr(synth, "actions", ()):
                raise HTTPException(422, "action: generating without a motion needs an action label")
            frames = body.frames or int(getattr(synth, "window", None) or 120)
            if frames > limits.max_frames:
                raise HTTPException(422, f"frames: at most {limits.max_frames}, got {frames}")
            job = Job("generate", body.samples, action=action, style=style, seed=body.seed, frames=frames,
                      temperature=temperature, model=entry.name, synthesizer=synth)
        else:
            assert item is not None
            if body.mask is None:
                raise HTTPException(422, "mask: give a mask text (e.g. 'inbetween:10:30') or a (T, J) array")
            if body.frames is not None:
                raise HTTPException(422, "frames: only for generation; a completion keeps the motion's length")
            mask = (_parse_spec(body.mask, item.motion, body.seed) if isinstance(body.mask, str)
                    else _mask_array(body.mask, item.motion))
            job = Job("complete", body.samples, motion=item.motion, motion_id=item.id, mask=mask, action=action,
                      style=style, seed=body.seed, spec=body.mask if isinstance(body.mask, str) else None,
                      temperature=temperature, model=entry.name, synthesizer=synth)
        return _job_status(jobs.submit(job), store, motion_info)

    @api.get("/api/jobs", response_model=list[schemas.JobStatus], tags=["synthesis"])
    def list_jobs() -> list[schemas.JobStatus]:
        return [_job_status(j, store, motion_info, with_mask=False) for j in (jobs.list() if jobs else [])]

    @api.get("/api/jobs/{job_id}", response_model=schemas.JobStatus, tags=["synthesis"], responses={404: err})
    def job_status(job_id: str) -> schemas.JobStatus:
        return _job_status(_get_job(jobs, job_id), store, motion_info)

    @api.delete("/api/jobs/{job_id}", response_model=schemas.JobStatus, tags=["synthesis"], responses={404: err})
    def cancel_job(job_id: str) -> schemas.JobStatus:
        """Ask a job to stop; it does between samples (or between windows, for synthesizers that report them)."""
        _get_job(jobs, job_id)
        return _job_status(jobs.cancel(job_id), store, motion_info)  # type: ignore[union-attr, arg-type]

    app.include_router(api)
    return app


# ---------------------------------------------------------------------------------------------- handlers' helpers
def _resolve_data_root(explicit: str | os.PathLike | None) -> Path | None:
    from motionsynth.paths import DataRootError, data_root

    try:
        return data_root(explicit)
    except DataRootError:
        if explicit not in (None, ""):
            raise
        return None


def _synth_info(entry: ModelEntry | None) -> schemas.SynthesizerInfo:
    if entry is None:
        return schemas.SynthesizerInfo(available=False, message="no model loaded: viewing and export only")
    m = entry.meta
    return schemas.SynthesizerInfo(available=entry.error is None, actions=list(m.actions), styles=list(m.styles),
                                   skeleton=getattr(m.skeleton, "name", None), fps=m.fps, window=m.window,
                                   message=entry.error)


def _choose_model(registry: ModelRegistry, name: str | None, motion: Motion | None) -> tuple[ModelEntry, Any]:
    """The model a job asked for (or the first that takes ``motion``, or the default), loaded; a 422 when it
    does not take the motion, a 503 when it cannot be loaded."""
    if name is not None:
        entry = registry.get(name)
        if entry is None:
            raise HTTPException(422, f"model: unknown model {name!r}; this server has {', '.join(registry.entries)}")
    elif motion is not None:
        fitting = registry.fitting(motion)
        if not fitting:
            raise HTTPException(422, f"model: {registry.refusal(motion)}")
        entry = fitting[0]
    else:
        entry = registry.default  # type: ignore[assignment]
    try:
        synth = entry.get()
    except ModelUnavailable as e:
        raise HTTPException(503, f"model: {e}") from None
    if motion is not None:
        why = entry.misfit(motion, mapped=registry.mapped_only(motion))  # now with the loaded model's own check
        if why is not None:
            raise HTTPException(422, f"model: {why}")
    return entry, synth


def _takes_temperature(synthesizer: Any) -> bool:
    from motionsynth.web.jobs import _accepts

    fn = getattr(synthesizer, "complete", None)
    return fn is not None and _accepts(fn, "temperature")


def _name_of(store: MotionStore, motion_id: str) -> str | None:
    try:
        return store.get(motion_id).name
    except HTTPException:
        return None


def _load_demo(entry: DemoEntry) -> Motion:
    from motionsynth import formats

    try:
        motion = formats.load(entry.path)
    except Exception as e:
        raise HTTPException(500, f"demo_id: could not read {entry.id}: {e}") from None
    return replace(motion, labels={**entry.labels, **motion.labels}, source=entry.path.name)


def _write_motion(motion: Motion, fmt: str, workdir: Path, mask: np.ndarray | None = None
                  ) -> tuple[bytes, BVHWriteReport | None]:
    """The file's bytes, and for a BVH the report of its fit residual (None for npz, which stores positions)."""
    from motionsynth import formats

    path = workdir / f"download-{uuid.uuid4().hex}.{fmt}"
    try:
        report = None
        if fmt == "bvh":
            from motionsynth.formats.bvh import write_bvh_report

            report = write_bvh_report(motion, path, labels_file=False)  # one file: no labels.json beside it
        else:  # a sample's npz keeps the mask it was completed from ("mask", True = given)
            fits = mask is not None and mask.shape == motion.positions.shape[:2]
            formats.save(motion, path, **({"mask": mask} if fits else {}))
        return path.read_bytes(), report
    except Exception as e:
        raise HTTPException(500, f"format: could not write {fmt}: {type(e).__name__}: {e}") from None
    finally:
        path.unlink(missing_ok=True)


def _remember_fit(item: StoredMotion, report: BVHWriteReport) -> schemas.BVHFit:
    """Keep (and log) a BVH's fit residual on the motion it was written from; the fit, as the API gives it."""
    # The report's warning starts with the temporary file's path; the motion's name says more.
    warning = report.warning().split(": ", 1)[1] if report.warning() else None
    if item.bvh_fit is None:  # log once per motion, not once per download
        if warning is None:
            log.info("%s: %s", item.name, report.summary())
        else:
            log.warning("%s: %s", item.name, warning)
    item.bvh_fit = schemas.BVHFit(motion_id=item.id, residual_max_mm=report.residual_max * 1e3,
                                  residual_mean_mm=report.residual_mean * 1e3, worst_joint=report.worst_joint,
                                  worst_frame=report.worst_frame, ok=report.ok, summary=report.summary(),
                                  warning=warning)
    return item.bvh_fit


def _fit_headers(fit: schemas.BVHFit) -> dict[str, str]:
    """The fit residual of a BVH download, in headers (the file itself has no place for it)."""
    return {"X-BVH-Residual-Max-Mm": f"{fit.residual_max_mm:.4f}",
            "X-BVH-Residual-Mean-Mm": f"{fit.residual_mean_mm:.4f}"}


def _parse_spec(spec: str, motion: Motion, seed: int | None = None, field: str = "mask") -> np.ndarray:
    """The (T, J) mask of a mask text; a 422 naming ``field`` (the request's field that held the text)."""
    from motionsynth.masks import parse_mask

    try:
        mask = parse_mask(spec, motion.num_frames, motion.skeleton, rng=seed)
    except Exception as e:  # the mask module's errors name what is wrong with the text and the clip length
        raise HTTPException(422, f"{field}: {e}") from None
    return np.asarray(mask, bool)


def _mask_array(rows: list[list[bool]], motion: Motion) -> np.ndarray:
    T, J = motion.num_frames, motion.num_joints
    if len(rows) != T:
        raise HTTPException(422, f"mask: {len(rows)} rows for a motion of {T} frames")
    bad = next((t for t, row in enumerate(rows) if len(row) != J), None)
    if bad is not None:
        raise HTTPException(422, f"mask: row {bad} has {len(rows[bad])} values for {J} joints")
    return np.array(rows, dtype=bool).reshape(T, J)


def _check_label(field_name: str, value: str | None, known: Any) -> str | None:
    if value is None or value == "":
        return None
    known = list(known or ())
    if known and value not in known:
        raise HTTPException(422, f"{field_name}: unknown {field_name} {value!r}; the model knows "
                                 f"{', '.join(known)}")
    if not known:
        raise HTTPException(422, f"{field_name}: the model takes no {field_name} labels")
    return value


def _get_job(jobs: JobManager | None, job_id: str) -> Job:
    job = jobs.get(job_id) if jobs is not None else None
    if job is None:
        raise HTTPException(404, f"job_id: no job {job_id!r}")
    return job


def _job_status(job: Job, store: MotionStore, motion_info: Any = None,
                with_mask: bool = True) -> schemas.JobStatus:
    samples = []
    if job.state == "done":
        for motion_id in job.result_ids:
            try:
                item = store.get(motion_id)
            except HTTPException:
                continue  # dropped from memory since
            samples.append(motion_info(item) if motion_info is not None else item.info())
    return schemas.JobStatus(id=job.id, state=job.state, task=job.task, progress=job.progress, done=job.done,
                             total=job.samples, message=job.message, error=job.error, motion_id=job.motion_id,
                             model=job.model, seed=job.seed, temperature=job.temperature, action=job.action,
                             style=job.style, samples=samples,
                             mask=mask_to_rows(job.mask) if with_mask and job.mask is not None else None)
