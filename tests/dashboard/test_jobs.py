"""Background jobs (dashboard/jobs.py): progress, bad input, and a page that goes away: on
a real Bokeh server session (conftest.py), acted on as the server does when a browser's
websocket closes (the session loses its connection) or when the unused-session timeout ends
(the session is destroyed)."""

import logging
import threading
import time

import pytest

from dashboard import jobs
from dashboard.jobs import Job
from model.uncertainty import InputDistributions, Uniform
from model.uncertainty import sample_output_steps as steps_of

STEP_SECONDS = 0.01
"""A step of the test jobs: as long as a band step on the secant line."""


@pytest.fixture
def worker_runs(monkeypatch):
    """The futures of what the jobs submit to the shared workers: done = worker free again;
    their result re-raises anything a job let escape."""
    futures = []
    submit = jobs.WORKERS.submit

    def recording(*args):
        futures.append(submit(*args))
        return futures[-1]

    monkeypatch.setattr(jobs.WORKERS, "submit", recording)
    return futures


@pytest.fixture
def errors(caplog):
    """Records logged at error level, the dashboard's own logger included (it does not
    propagate to the root logger once dashboard/page.py is imported)."""
    logger = logging.getLogger("pedimpact")
    logger.addHandler(caplog.handler)
    with caplog.at_level(logging.ERROR):
        yield lambda: [r for r in caplog.records if r.levelno >= logging.ERROR]
    logger.removeHandler(caplog.handler)


def counted_steps(done: list, count: int = 500):
    """`count` steps of STEP_SECONDS, each appended to `done` once run."""
    for i in range(count):
        time.sleep(STEP_SECONDS)
        done.append(i)
        yield (i + 1) / count
    return count


def test_a_job_reports_progress_and_a_bad_input_as_one_line():
    job, shares, done, failed = Job("test"), [], [], []

    def steps():
        result = yield from steps_of(None, [5.0, 10.0], n=40, seed=0, rows=20)
        shares.append(job.progress.value)
        return result

    job.start(steps(), done.append, failed.append)
    assert len(done) == 1 and done[0]["C_h"].shape == (40, 2) and shares == [100]
    assert not job.running
    bounds = InputDistributions(braking=Uniform(-5.0, 1.0))  # outside the model's bounds
    job.start(steps_of(None, [5.0], n=10, distributions=bounds), done.append, failed.append)
    assert len(failed) == 1 and "braking" in failed[0] and "\n" not in failed[0]


def test_a_served_job_hands_its_progress_and_result_to_a_page_not_yet_connected(
    session, wait_until
):
    """A job started while the page loads (bands asked for in the URL) is not dropped."""
    job, done, shares = Job("test"), [], []

    def steps():
        result = yield from counted_steps([], count=5)
        shares.append(job.progress.value)  # run on the worker: what the page had been given
        return result

    session.locked(lambda: job.start(steps(), done.append, print))
    wait_until(lambda: done)
    assert done == [5] and shares and shares[0] > 0 and not job.running


@pytest.mark.parametrize("going", ["disconnect", "destroy"])
def test_a_gone_page_stops_its_jobs_within_a_step_and_frees_the_workers(
    session, worker_runs, errors, wait_until, going
):
    session.connect()
    pair = [Job("bands"), Job("reconstruct")]  # one page's two jobs: both workers busy
    runs, results = [[], []], []
    keep = results.append
    for job, done in zip(pair, runs, strict=True):
        steps = counted_steps(done)
        session.locked(lambda job=job, steps=steps: job.start(steps, keep, keep))
    wait_until(lambda: len(worker_runs) == 2 and all(len(done) >= 3 for done in runs))
    wait_until(lambda: all(job.progress.value > 0 for job in pair))  # handed over while live
    getattr(session, going)()
    ran = [len(done) for done in runs]
    for future in worker_runs:
        future.result(timeout=10.0)  # the worker is free (and the job raised nothing)
    assert all(len(done) - before <= 1 for done, before in zip(runs, ran, strict=True))
    session.drain()  # any stray hand-over has reached the loop and run
    assert results == [] and errors() == []


def test_a_result_ready_as_its_session_is_destroyed_never_touches_the_document(
    session, worker_runs, errors
):
    """The hand-over of a result races the session's destruction; before, the worker asked
    the destroyed document for a callback and logged an AttributeError."""
    reached, release, results = threading.Event(), threading.Event(), []

    def steps():
        yield 0.5
        reached.set()
        release.wait(10)
        return "result"

    session.connect()
    job = Job("bands")
    session.locked(lambda: job.start(steps(), results.append, results.append))
    assert reached.wait(10)
    session.disconnect()
    session.destroy()
    release.set()
    worker_runs[0].result(timeout=2.0)
    session.drain()  # any stray hand-over has reached the loop and run
    assert results == [] and errors() == []
