"""Fuzzing inside the normal run (derandomized, bounded): the CLI with random flags and nasty
values, and the reconstruction with absurd evidence. Never a traceback, never an unexplained
NaN."""

import argparse
import contextlib
import io
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model.cli import build_parser, main
from model.profile_io import shipped_profiles
from model.reconstruct import reconstruct

NASTY = [
    "nan",
    "inf",
    "-inf",
    "-0",
    "1e309",
    "1" * 5000,
    "1_0",
    "",
    "²",
    "x" * 5000,
    "0",
    "-1",
    "1e-320",
    "0x10",
    " 7 ",
    "5:1:0",
    "1:inf:1",
    "1,,2",
    "∞",
    "\x00",
    "--json",
    "1:0:0.1",
    "1:2:1e-7",
    "0:1e300:1e-300",
    "1:2:0",
    "nan,1.6",
    "pedestrian-height",
    "orientation",
    "C_h",
]
USUAL = ["10", "1.67", "0.75", "7.85", "2:25:0.5", "5,10", "front", "side", "1:30", "0.5"]


def _flags(command: str) -> list[str]:
    """The real option flags of a subcommand (not --help)."""
    subparsers = next(
        action
        for action in build_parser()._actions
        if isinstance(action, argparse._SubParsersAction)
    )
    parser = subparsers.choices[command]
    return [
        flag
        for action in parser._actions
        for flag in action.option_strings
        if flag.startswith("--") and flag != "--help"
    ]


COMMANDS = {command: _flags(command) for command in ("solve", "curves", "reconstruct")}
VALUES = st.sampled_from(NASTY + USUAL + list(shipped_profiles()))


@st.composite
def argv(draw):
    command = draw(st.sampled_from(sorted(COMMANDS)))
    words = [command]
    if command == "reconstruct":
        words += ["--samples", "20"]  # keep each run short
    for flag in draw(st.lists(st.sampled_from(COMMANDS[command]), max_size=5)):
        words.append(flag)
        if draw(st.booleans()):
            words.append(draw(VALUES))
    return words


def run_main(words):
    """(exit status, stdout, stderr) of the CLI's main run in-process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(words)
        except SystemExit as done:
            status = done.code
    return status, out.getvalue(), err.getvalue()


@pytest.mark.filterwarnings("error::RuntimeWarning")
@settings(max_examples=120)
@given(argv())
def test_random_flags_exit_0_or_2_with_at_most_one_line(words):
    status, out, err = run_main(words)
    assert status in (0, 2), (words, err)
    if status == 2:
        assert len(err.strip().splitlines()) == 1 and not out, (words, err)
    else:
        assert out and not err, (words, err)


ABSURD = st.sampled_from([100.0, 1e308, -1e308, -0.5, 0.0, 1e-300, -0.0]) | st.floats()


@pytest.mark.filterwarnings("error::RuntimeWarning")
@settings(max_examples=40)
@given(st.none() | ABSURD, st.none() | ABSURD, st.sampled_from([None, "suv"]))
def test_absurd_evidence_gives_a_clear_error_or_an_explained_answer(wrap, c_h, profile):
    inputs = None if profile is None else {"profile": shipped_profiles()[profile]}
    try:
        result = reconstruct(wrap, c_h, n=20, nominal_inputs=inputs)
    except ValueError as error:
        assert str(error) and "\n" not in str(error)
        return
    speeds = (result.speed_median, result.speed_low, result.speed_high)
    if any(math.isnan(v) for v in speeds):
        assert all(math.isnan(v) for v in speeds) and result.consistent_samples == 0
        assert result.warnings and "No speed is reported" in result.warnings[0]
    else:
        assert all(math.isfinite(v) for v in speeds) and result.consistent_samples > 0
