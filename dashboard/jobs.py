"""Slow computations of a session (Monte Carlo bands, reconstruction) run on a worker
thread, with a progress bar, so this page and every other session keep answering.

A step generator (model.uncertainty.sample_output_steps and friends) yields its share done
(0–1) after each chunk and returns its result. The worker runs the steps; after each one it
hands the progress to the session's document (`add_next_tick_callback`, the one thread-safe
way into a Bokeh document), and at the end the result. Starting a new job, or cancelling,
drops the one running at its next step. Outside a server (tests, a notebook) a job runs to
its end at once.
"""

from __future__ import annotations

import html
import logging
from collections.abc import Callable, Generator
from concurrent.futures import ThreadPoolExecutor

import panel as pn

log = logging.getLogger("pedimpact")
WORKERS = ThreadPoolExecutor(max_workers=2, thread_name_prefix="pedimpact-job")
"""Threads shared by the sessions of this server process (one per core here)."""


class Job:
    """Runs step generators one at a time; `progress` shows the share done while one runs."""

    def __init__(self, name: str):
        self.progress = pn.indicators.Progress(
            value=0,
            max=100,
            visible=False,
            sizing_mode="stretch_width",
            css_classes=[f"{name}-progress"],
        )
        self._generation = 0

    @property
    def running(self) -> bool:
        return self.progress.visible

    def cancel(self) -> None:
        """Drop the job running, if any (its remaining steps are not run)."""
        self._generation += 1
        self.progress.visible = False

    def start(
        self,
        steps: Generator[float, None, object],
        finished: Callable[[object], None],
        failed: Callable[[str], None],
        delay_ms: int = 0,
    ) -> None:
        """Run `steps`, starting after `delay_ms` (lets a slider drag settle first); call
        `finished(result)` at the end, or `failed(message)` with a one-line HTML-escaped
        message if a step raises ValueError (bad input)."""
        self.cancel()
        generation = self._generation
        self.progress.param.update(value=0, visible=True)

        def current() -> bool:
            return generation == self._generation

        def show_progress(share: float) -> None:
            if current():
                self.progress.value = round(100 * share)

        def end(call: Callable, value) -> None:
            if current():
                self.progress.visible = False
                call(value)

        def run(hand_over: Callable) -> None:
            """Every step (on the worker, or here without a server)."""
            try:
                while current():
                    hand_over(show_progress, next(steps))
            except StopIteration as stop:
                hand_over(end, finished, stop.value)
            except ValueError as error:
                hand_over(end, failed, html.escape(str(error)))
            except Exception as error:  # a bug: say so in the page, keep the session alive
                log.exception("pedimpact: a background computation failed")
                message = f"the computation failed ({type(error).__name__}); see the server log"
                hand_over(end, failed, html.escape(message))

        doc = pn.state.curdoc
        if doc is None or doc.session_context is None:
            run(lambda call, *args: call(*args))
            return

        def hand_over(call: Callable, *args) -> None:
            doc.add_next_tick_callback(lambda: call(*args))

        def submit() -> None:
            if current():
                WORKERS.submit(run, hand_over)

        # via the server's loop, never at once: a job started while the session is being
        # created (bands asked for in the URL) would otherwise hand its result to a document
        # whose session does not listen yet, and the result could be lost
        if delay_ms:
            doc.add_timeout_callback(submit, delay_ms)
        else:
            doc.add_next_tick_callback(submit)
