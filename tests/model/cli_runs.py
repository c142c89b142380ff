"""`python -m model` run as a user runs it, for the tests of its commands."""

import subprocess
import sys


def run_cli(*args: str) -> subprocess.CompletedProcess:
    """The command line with `args`, its output captured as text."""
    return subprocess.run(
        [sys.executable, "-m", "model", *args], capture_output=True, text=True, timeout=120
    )


def refused_in_one_line(*args: str) -> str:
    """The one line on stderr with which the command line refuses `args` (exit status 2,
    nothing on stdout)."""
    done = run_cli(*args)
    assert done.returncode == 2, done.stderr
    assert done.stdout == ""
    assert done.stderr.count("\n") == 1, done.stderr
    return done.stderr
