"""Who the editor's server answers: only its own page, the way Jupyter does it.

Three checks, each against one attack a web page the animator visits could make on a server on their machine:

- **Host** (DNS rebinding: a page on ``evil.example`` re-points its name to 127.0.0.1 and reads the API as its
  own): every request must name the server by one of its own names in its ``Host`` header: a loopback name
  (``localhost``, ``127.0.0.1``, ``::1``), the address it listens on, or a name the user added
  (``motionsynth serve --allow-host NAME``). Anything else is a 403.
- **Origin** (cross-site requests: any page may POST a form or a multipart upload to any address): a request that
  changes state (POST, PUT, PATCH, DELETE) that carries an ``Origin`` (or, without one, a ``Referer``) must come
  from the server's own origin. Browsers always send one on such requests; tools such as curl send none and are
  let through to the token check.
- **Token** (anyone else who can reach the port): a random token made per launch, printed in the URL that
  ``motionsynth serve`` shows (``/?token=...``). The page keeps it and sends it with every API call as
  ``Authorization: Bearer TOKEN`` (downloads, which are plain links, as ``?token=``). Without it the API answers
  401. The page's files themselves carry nothing private and load without it, so that they can say what is
  missing. ``Access(token=None)`` (``serve --no-token``) turns the token off.
"""

from __future__ import annotations

import ipaddress
import secrets
import socket
from dataclasses import dataclass, field
from typing import Awaitable, Callable, Iterable
from urllib.parse import quote, urlsplit

from fastapi import HTTPException, Security
from fastapi.responses import JSONResponse
from fastapi.security import APIKeyQuery, HTTPAuthorizationCredentials, HTTPBearer
from starlette.types import ASGIApp, Receive, Scope, Send

#: Names every server answers to: this machine's own.
LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "::1"})
#: Methods that only read (the Origin check leaves them to the same-origin policy and the token).
SAFE_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})
#: Addresses that mean "every interface": not a name anyone browses to.
WILDCARD_ADDRESSES = frozenset({"", "0.0.0.0", "::"})


def new_token() -> str:
    """A fresh random access token (192 bits, URL-safe)."""
    return secrets.token_urlsafe(24)


def host_name(host_header: str) -> str:
    """The name in a ``Host`` header, lower case, without port or brackets: ``[::1]:8000`` -> ``::1``."""
    host = host_header.strip().lower()
    if host.startswith("["):  # an IPv6 literal, [addr] or [addr]:port
        return host[1:host.find("]")] if "]" in host else host
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


def is_loopback(name: str) -> bool:
    """``localhost`` or a loopback address (all of 127.0.0.0/8, ::1)."""
    if name in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(name).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class Access:
    """Who the server answers: the names it goes by and the access token (None: no token).

    The default is the safe one: a fresh token and loopback names only.
    """

    token: str | None = field(default_factory=new_token, repr=False)
    hosts: frozenset[str] = LOOPBACK_NAMES

    @classmethod
    def for_address(cls, address: str, extra_hosts: Iterable[str] = (), token: bool = True) -> "Access":
        """The access of a server listening on ``address``: loopback names, the address itself (for a wildcard
        such as 0.0.0.0, which no one browses to, the machine's host name instead), and ``extra_hosts``; a fresh
        token unless ``token`` is False."""
        names = set(LOOPBACK_NAMES) | {host_name(h) for h in extra_hosts if h.strip()}
        if address.strip().lower() in WILDCARD_ADDRESSES:  # every interface: the machine's own name (no DNS asked)
            names.add(socket.gethostname().lower())
        else:
            names.add(host_name(address if ":" not in address else f"[{address}]"))
        return cls(token=new_token() if token else None, hosts=frozenset(names))

    def allows_host(self, host_header: str | None) -> bool:
        """Whether a request's ``Host`` header names this server."""
        if not host_header:
            return False
        name = host_name(host_header)
        return name in self.hosts or is_loopback(name)

    def page_url(self, base: str) -> str:
        """The editor's address with the token in it: what to open in the browser."""
        base = base.rstrip("/") + "/"
        return f"{base}?token={quote(self.token, safe='')}" if self.token else base


def _same_origin(source: str, host_header: str) -> bool:
    """Whether an ``Origin`` / ``Referer`` value is the origin the request was sent to (by its ``Host``)."""
    try:
        netloc = urlsplit(source).netloc
    except ValueError:
        return False
    return bool(netloc) and netloc.lower() == host_header.strip().lower()


def refusal(scope: Scope, access: Access) -> tuple[int, str] | None:
    """Why the Host or Origin check refuses a request (status and detail), or None when it passes."""
    headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope.get("headers", ())}
    host = headers.get("host", "")
    if not access.allows_host(host):
        name = host_name(host) if host else None
        if name is None:
            return 400, "host: the request has no Host header"
        return 403, (f"host: this server does not go by the name {name!r} (it answers to "
                     f"{', '.join(sorted(access.hosts))}), so the request may come from another site's page; if you "
                     f"opened it by that name yourself, start it with `motionsynth serve --allow-host {name}`")
    # A websocket handshake is a GET that browsers send across sites without enforcing its Origin: checked too
    if scope.get("type") != "websocket" and scope.get("method", "GET") in SAFE_METHODS:
        return None
    source = headers.get("origin") or headers.get("referer")
    if source is not None and not _same_origin(source, host):
        return 403, (f"origin: a request from {source[:100]!r} may not change this server's data: only the "
                     "editor's own page may (open it from the address `motionsynth serve` printed)")
    return None


class AccessMiddleware:
    """ASGI middleware that answers a request failing the Host or Origin check with its 4xx, before any route
    (the page and its files included) sees it."""

    def __init__(self, app: ASGIApp, access: Access):
        self.app = app
        self.access = access

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        refused = refusal(scope, self.access) if scope["type"] in ("http", "websocket") else None
        if refused is None:
            await self.app(scope, receive, send)
        elif scope["type"] == "http":
            await JSONResponse({"detail": refused[1]}, status_code=refused[0])(scope, receive, send)
        else:  # a websocket: closing before accepting refuses the handshake
            await send({"type": "websocket.close", "code": 1008})


_bearer = HTTPBearer(auto_error=False, description="the access token that `motionsynth serve` prints in its URL")
_query_token = APIKeyQuery(name="token", auto_error=False, description="the access token, for plain links")


def token_dependency(token: str) -> Callable[..., Awaitable[None]]:
    """A FastAPI dependency that answers 401 unless the request carries ``token`` (``Authorization: Bearer TOKEN``
    or ``?token=TOKEN``); compared in constant time."""
    expected = token.encode()

    async def require_token(bearer: HTTPAuthorizationCredentials | None = Security(_bearer),
                            query: str | None = Security(_query_token)) -> None:
        given = bearer.credentials if bearer is not None else query
        if given is None:
            raise HTTPException(401, "token: this server needs the access token that `motionsynth serve` printed: "
                                     "open the address it printed (.../?token=...), or send 'Authorization: Bearer "
                                     "TOKEN'", headers={"WWW-Authenticate": "Bearer"})
        if not secrets.compare_digest(given.encode(), expected):
            raise HTTPException(401, "token: wrong access token (each start of `motionsynth serve` makes a new "
                                     "one): open the address it printed last", headers={"WWW-Authenticate": "Bearer"})

    return require_token
