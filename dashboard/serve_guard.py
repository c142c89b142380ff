"""The server's guard: refuses, with one plain line, any request for the dashboard's page or
websocket that is not meant for it, before Bokeh or Panel handle it.

* a Host header that is not one of the server's own names (the address it listens on, and
  localhost when that is a loopback address, plus what ``--allow-websocket-origin`` allows):
  421, so that a page served under another name that resolves to this machine (DNS
  rebinding) gets neither the dashboard nor its websocket;
* a URL longer than MAX_URL_CHARS: 414 and a page that says so;
* a websocket opened without Bokeh's subprotocol (and its session token): 400, one line in the
  access log instead of a traceback.

It is loaded as a Bokeh auth module, ``panel serve dashboard/app.py --auth-module
dashboard/serve_guard.py`` (the Makefile's ``serve``, the browser tests and the benchmarks all
do): Bokeh awaits ``get_user_async`` in the ``prepare`` of every page, websocket and autoload
request, which is the one public hook that runs before a websocket handshake. It grants every
request it does not refuse (nobody logs in), and uses only the standard library, Tornado and
Bokeh: Bokeh loads it from its path, not as a package module.
"""

from __future__ import annotations

import html
import ipaddress

from bokeh.server.util import check_allowlist
from tornado.web import Finish
from tornado.websocket import WebSocketHandler

MAX_URL_CHARS = 8000
"""Longest request URL (path and query) the page and websocket answer [characters]."""

USER = "local"
"""The user every request that is not refused is served as (nobody logs in)."""

login_url = "/"
"""Bokeh asks for a login URL whenever a user hook is given; nobody is sent there, since
`get_user_async` refuses a request itself instead of returning no user."""


async def get_user_async(handler) -> str:
    """Bokeh's auth hook: USER, or the request is answered with its refusal (`Finish`).

    Parameters
    ----------
    handler : tornado.web.RequestHandler
        Bokeh's or Panel's handler of the page, websocket or autoload request.
    """
    request = handler.request
    refused = refusal(
        uri=request.uri,
        host=request.host,
        own_hosts=set(handler.application.websocket_origins) | local_hosts(request),
        websocket_protocol=(
            request.headers.get("Sec-WebSocket-Protocol", "")
            if isinstance(handler, WebSocketHandler)
            else None
        ),
    )
    if refused is None:
        return USER
    status, line = refused
    handler.set_status(status)
    handler.set_header("Content-Type", "text/html; charset=utf-8")
    raise Finish(
        f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>pedimpact</title>'
        f"</head><body><p>{html.escape(line)}</p></body></html>\n"
    )


def refusal(
    uri: str, host: str, own_hosts: set[str], websocket_protocol: str | None
) -> tuple[int, str] | None:
    """Why a request is refused, as (HTTP status, one line), or None to serve it.

    Parameters
    ----------
    uri : str
        The request's path and query.
    host : str
        Its Host header, ``name[:port]``.
    own_hosts : set of str
        The server's own ``name:port`` (wildcards as in ``--allow-websocket-origin``).
    websocket_protocol : str or None
        The Sec-WebSocket-Protocol header of a websocket request; None for a page request.
    """
    if len(uri) > MAX_URL_CHARS:
        return 414, (
            f"This link is too long ({len(uri):,} characters; at most {MAX_URL_CHARS:,}): "
            "open the dashboard without it."
        )
    if not check_allowlist(host.lower(), own_hosts):
        return 421, (
            f"This dashboard answers only at {', '.join(sorted(own_hosts))}: open it at one of "
            "those addresses."
        )
    if websocket_protocol is not None:
        protocols = [part.strip() for part in websocket_protocol.split(",")]
        if len(protocols) != 2 or protocols[0] != "bokeh":
            return 400, "A dashboard websocket needs the 'bokeh' subprotocol and a session token."
    return None


def local_hosts(request) -> set[str]:
    """The ``name:port`` of the address the request arrived on, and ``localhost:port`` when
    that address is a loopback one; empty if the connection has no socket address."""
    stream = getattr(request.connection, "stream", None)
    try:
        address, port = stream.socket.getsockname()[:2]
    except (AttributeError, OSError, TypeError, ValueError):
        return set()
    ip = ipaddress.ip_address(address)
    hosts = {f"[{address}]:{port}" if ip.version == 6 else f"{address}:{port}"}
    if ip.is_loopback:
        hosts.add(f"localhost:{port}")
    return hosts
