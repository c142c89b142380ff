"""Shared fixtures of the dashboard tests (no browser)."""

import asyncio
import threading
import time

import pytest
from bokeh.application import Application
from bokeh.server.contexts import ApplicationContext
from panel.io.state import set_curdoc
from tornado.httputil import HTTPHeaders, HTTPServerRequest, RequestStartLine
from tornado.ioloop import IOLoop

from dashboard.board import Dashboard


@pytest.fixture
def board():
    """A session's dashboard with its page built, as the server builds it."""
    dashboard = Dashboard()
    dashboard.page()
    return dashboard


class ServedSession:
    """A real Bokeh server session (of an empty application) on an event loop in a thread
    of its own, as `panel serve` runs one: jobs started in `locked` go to the workers."""

    def __init__(self):
        self.loop = asyncio.new_event_loop()
        self.thread = threading.Thread(target=self.loop.run_forever, daemon=True)
        self.thread.start()
        self.connection = object()  # what Bokeh subscribes: one per open websocket

        async def create():
            # kept: the document holds its session context only by a weak reference
            self.application = ApplicationContext(Application(), io_loop=IOLoop.current())
            line = RequestStartLine("GET", "/app", "HTTP/1.1")
            headers = HTTPHeaders({"Host": "127.0.0.1"})
            request = HTTPServerRequest(start_line=line, headers=headers)  # Panel reads it
            return await self.application.create_session_if_needed("test-session", request)

        self.session = asyncio.run_coroutine_threadsafe(create(), self.loop).result(10)
        self.doc = self.session.document

    def locked(self, function):
        """`function()` on the loop, the document locked and current, as in a callback."""

        async def call():
            with set_curdoc(self.doc):
                return await self.session.with_document_locked(function)

        return asyncio.run_coroutine_threadsafe(call(), self.loop).result(10)

    def drain(self, turns: int = 10) -> None:
        """`turns` round trips through the loop: whatever was handed to it before (and what
        that hands on, up to `turns` deep) has run when this returns."""
        for _ in range(turns):
            asyncio.run_coroutine_threadsafe(asyncio.sleep(0), self.loop).result(10)

    def connect(self) -> None:
        self.locked(lambda: self.session.subscribe(self.connection))

    def disconnect(self) -> None:
        """The browser's websocket closes (the page is closed or reloaded)."""
        self.locked(lambda: self.session.unsubscribe(self.connection))

    def destroy(self) -> None:
        """The server destroys the session, as at the end of its unused-session timeout."""
        self.locked(self.session.destroy)

    def stop(self) -> None:
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)
        self.loop.close()


@pytest.fixture
def served():
    session = ServedSession()
    yield session
    session.stop()


@pytest.fixture
def session():
    """A ServedSession, stopped after the test."""
    served = ServedSession()
    yield served
    served.stop()


@pytest.fixture
def wait_until():
    """wait_until(condition, timeout): poll until `condition()` holds; fail after `timeout` s."""

    def wait(condition, timeout: float = 10.0) -> None:
        deadline = time.monotonic() + timeout
        while not condition():
            assert time.monotonic() < deadline, "condition not met in time"
            time.sleep(0.005)

    return wait
