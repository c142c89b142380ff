"""A dashboard session driven over the Bokeh websocket protocol, standing in for a browser tab
in the load test at a small fraction of a browser's CPU cost.

It does what the page's JavaScript does to get server-side updates: loads the page over HTTP
(so the server builds the session as for a browser), opens the websocket with the page's
token, pulls the document, sends the messages a browser sends once it has rendered the first
view (`browser_echoes`: the page's address, the browser's settings, each plot's size, one
message each) and then the `document_ready` event. Panel marks a session as connected only on
that event and runs its onload callbacks (the page's deferred parts start then,
dashboard/page.py); until then it drops the events of `pn.io.hold()`, so without it no source
update would ever be sent. A slider step sends `value` then `value_throttled`, as the browser
does; it does not render, so it sends none of the echoes of later redraws.
"""

from __future__ import annotations

import asyncio
import json
import re
import time
import uuid
from urllib.parse import urlsplit

from bokeh.protocol import Protocol
from bokeh.protocol.receiver import Receiver
from tornado.httpclient import AsyncHTTPClient, HTTPRequest
from tornado.websocket import websocket_connect

DOCUMENT_READY = {
    "kind": "MessageSent",
    "msg_type": "bokeh_event",
    "msg_data": {"type": "event", "name": "document_ready", "values": {"type": "map"}},
}


BROWSER_SETTINGS = {
    "dark_mode": False,
    "device_pixel_ratio": 1,
    "language": "en-US",
    "webdriver": False,
    "timezone": "UTC",
    "timezone_offset": 0,
    "webgl": True,
}
"""What Panel's BrowserInfo model reports from a student's browser (its attributes)."""
PLOT_FRAME = (60, 50)
"""What a plot's frame is narrower and shorter [px] than the plot (axes, title): stand-in
inner sizes for the echoes, which the server stores and does not use."""


def models_by_type(doc: dict) -> dict[str, list[dict]]:
    """The serialized models of a document, by type name (e.g. "Figure")."""
    found: dict[str, list[dict]] = {}
    stack = [doc]
    while stack:
        item = stack.pop()
        if isinstance(item, list):
            stack.extend(item)
        elif isinstance(item, dict):
            if item.get("type") == "object" and "id" in item:
                found.setdefault(item.get("name", ""), []).append(item)
            stack.extend(item.values())
    return found


def changed(model: dict, values: dict) -> list[dict]:
    """ModelChanged events setting `values` (attribute: value) on `model`."""
    return [
        {"kind": "ModelChanged", "model": {"id": model["id"]}, "attr": attr, "new": new}
        for attr, new in values.items()
    ]


def browser_echoes(doc: dict, url: str) -> list[list[dict]]:
    """The PATCH-DOC messages (their events) a browser sends after rendering the page's
    first view of `doc`, before its `document_ready`, as BokehJS and Panel's models send
    them: the page's address (one message per attribute of Panel's Location), the browser's
    settings (one per attribute of BrowserInfo), and each plot's inner and outer sizes."""
    models = models_by_type(doc)
    address = urlsplit(url)
    place = {
        "pathname": address.path,
        "href": url,
        "hostname": address.hostname,
        "protocol": f"{address.scheme}:",
        "port": str(address.port or ""),
    }
    messages = []
    for location in models.get("panel.models.location.Location", []):
        messages += [[event] for event in changed(location, place)]
    for info in models.get("panel.models.browser.BrowserInfo", []):
        messages += [[event] for event in changed(info, BROWSER_SETTINGS)]
    for plot in models.get("Figure", []):
        width = plot["attributes"].get("width") or 600
        height = plot["attributes"].get("height") or 300
        sizes = {
            "inner_width": width - PLOT_FRAME[0],
            "inner_height": height - PLOT_FRAME[1],
            "outer_width": width,
            "outer_height": height,
        }
        messages.append(changed(plot, sizes))
    return messages


def find_models(doc: dict, names: list[str], title: str) -> tuple[dict[str, str], dict]:
    """In a serialized document: the ids of the models named `names`, and the attributes
    (with its id) of the widget titled `title`."""
    ids, widget = {}, None
    for model in (m for same in models_by_type(doc).values() for m in same):
        attributes = model.get("attributes", {})
        if attributes.get("name") in names:
            ids[attributes["name"]] = model["id"]
        if attributes.get("title") == title:
            widget = {**attributes, "id": model["id"]}
    if widget is None or set(ids) != set(names):
        raise LookupError(f"no widget {title!r} or no source among {names} in the document")
    return ids, widget


class ProtocolSession:
    """One dashboard session over the Bokeh protocol; `open` it, then `step` its slider."""

    def __init__(self, socket, watched: set[str], slider: dict, upstream: str | None = None):
        self.socket = socket
        self.upstream = upstream
        """The process that served the page, as a proxy names it (X-Upstream), or None."""
        self.watched = watched
        self.slider = slider
        self.touched: set[str] = set()
        self.updated = asyncio.Event()
        self.lost = asyncio.Event()
        self.lost_at: float | None = None
        """time.monotonic() when the server closed the connection."""
        self.reader = asyncio.ensure_future(self._read())

    @classmethod
    async def open(
        cls, url: str, watched: list[str], slider: str, timeout: float = 60.0
    ) -> ProtocolSession:
        """Load the page at `url` and connect as its JavaScript would; `watched` are the
        sources a step waits for, `slider` the title of the slider it moves; `timeout` [s]
        on the page's request and on the websocket's."""
        # no queue of its own: every session's request is sent at once, as browsers send them
        client = AsyncHTTPClient(max_clients=10_000)
        page = await client.fetch(url, connect_timeout=timeout, request_timeout=timeout)
        token = re.search(r'"token":"([^"]+)"', page.body.decode()).group(1)
        origin = re.match(r"https?://[^/]+", url).group(0)
        headers = {"Origin": origin}
        # a proxy's routing cookie, sent back as a browser does, so that the websocket reaches
        # the process holding the session (deploy/nginx.conf.template)
        cookies = [c.split(";", 1)[0] for c in page.headers.get_list("Set-Cookie")]
        if cookies:
            headers["Cookie"] = "; ".join(cookies)
        request = HTTPRequest(
            re.sub("^http", "ws", url) + "/ws",
            headers=headers,
            connect_timeout=timeout,
            request_timeout=timeout,
        )
        socket = await websocket_connect(request, subprotocols=["bokeh", token])
        socket.protocol.set_nodelay(True)  # as browsers do: no Nagle delay on small frames
        receiver = Receiver(Protocol())
        await _receive(socket, receiver)  # ACK
        await _send(socket, "PULL-DOC-REQ", {})
        doc = (await _receive(socket, receiver)).content["doc"]
        ids, widget = find_models(doc, watched, slider)
        for events in browser_echoes(doc, url):
            await _send(socket, "PATCH-DOC", {"events": events})
        await _send(socket, "PATCH-DOC", {"events": [DOCUMENT_READY]})
        upstream = page.headers.get("X-Upstream")
        return cls(socket, set(ids.values()), widget, upstream and upstream.split(", ")[-1])

    async def step(self, direction: int, timeout: float) -> float:
        """Move the slider one step up (+1) or down (-1); ms until every watched source
        was updated."""
        self.slider["value"] += direction * self.slider["step"]
        self.touched.clear()
        self.updated.clear()
        began = time.perf_counter()
        for attribute in ("value", "value_throttled"):
            change = {"kind": "ModelChanged", "model": {"id": self.slider["id"]}}
            change.update(attr=attribute, new=self.slider["value"])
            await _send(self.socket, "PATCH-DOC", {"events": [change]})
        await asyncio.wait_for(self.updated.wait(), timeout)
        if self.lost.is_set():
            raise ConnectionError("the server closed the websocket")
        return 1000 * (time.perf_counter() - began)

    def close(self) -> None:
        self.reader.cancel()
        self.socket.close()

    async def _read(self) -> None:
        """Note which models each PATCH-DOC from the server changes; `lost` is set when the
        server closes the connection."""
        receiver = Receiver(Protocol())
        while True:
            try:
                message = await _receive(self.socket, receiver)
            except ConnectionError:
                self.lost_at = time.monotonic()
                self.lost.set()
                self.updated.set()  # a step waiting for its update ends
                return
            if message.msgtype == "PATCH-DOC":
                events = message.content["events"]
                self.touched.update(e["model"]["id"] for e in events if "model" in e)
                if self.watched <= self.touched:
                    self.updated.set()


async def _send(socket, msgtype: str, content: dict) -> None:
    """One protocol message: header, metadata and content frames."""
    header = {"msgid": uuid.uuid4().hex, "msgtype": msgtype}
    for part in (header, {}, content):
        await socket.write_message(json.dumps(part))


async def _receive(socket, receiver: Receiver):
    """The next whole protocol message from the server."""
    while True:
        fragment = await socket.read_message()
        if fragment is None:
            raise ConnectionError("the server closed the websocket")
        message = await receiver.consume(fragment)
        if message is not None:
            return message
