"""The command line, run as a user runs it."""

import csv
import io
import json
import subprocess
import sys

import numpy as np
import pytest

from model import ImpactModel
from model.export import CURVE_COLUMNS

from .cli_runs import run_cli as run
from .test_fuzz import run_main


def test_solve_json_matches_the_python_api():
    done = run(
        "solve", "--impact-speed", "10", "--orientation", "front", "--braking", "7.85", "--json"
    )
    assert done.returncode == 0, done.stderr
    printed = json.loads(done.stdout)
    expected = ImpactModel(impact_speed=10, orientation="front", braking=7.85).solve()
    for name, value in expected.to_dict().items():
        assert printed[name] == (
            pytest.approx(value, rel=1e-12) if isinstance(value, float) else value
        )


def test_solve_json_reports_no_contact_as_null_with_a_warning():
    done = run("solve", "--pedestrian-height", "1.1", "--json")
    printed = json.loads(done.stdout)
    assert printed["head_contact"] is False and printed["C_h"] is None
    assert "outside this model" in printed["warnings"][0]


def test_curves_csv_has_units_inputs_and_the_model_values():
    done = run("curves", "--speeds", "2:25:0.5", "--csv", "--car-mass", "1500")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("# pedimpact")
    assert "car_mass=1500 kg" in lines[1]
    rows = list(csv.DictReader(io.StringIO("\n".join(x for x in lines if not x.startswith("#")))))
    assert len(rows) == 47 and float(rows[-1]["impact_speed [m/s]"]) == 25.0
    curves = ImpactModel(car_mass=1500).curves(np.arange(2, 25.01, 0.5))
    assert [float(r["C_h [m]"]) for r in rows] == pytest.approx(curves.C_h, rel=1e-9)


def test_curves_json():
    done = run("curves", "--speeds", "5,10,15", "--json", "--no-dive", "--braking", "7.85")
    printed = json.loads(done.stdout)
    assert printed["impact_speed"] == [5.0, 10.0, 15.0]
    assert printed["inputs"]["dive"] is False and printed["units"]["C_h"] == "m"
    expected = ImpactModel(dive=False, braking=7.85).curves([5, 10, 15])
    assert printed["t_hc"] == pytest.approx(expected.t_hc.tolist(), rel=1e-12)


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["solve", "--car-mass", "-5"], "--car-mass must be from 300 to 5000 kg"),
        (["solve", "--bonnet-angle", "95"], "--bonnet-angle must be from 0 to 60 deg"),
        (["solve", "--orientation", "sidee"], "'sidee' is not one of side, front"),
        (["solve", "--impact-speed", "fast"], "'fast' is not a number"),
        (["solve", "--impact-speed", "nan"], "not a finite number"),
        (["curves", "--speeds", "9:2:1"], "is not A:B:STEP"),
        (["curves", "--speeds", "0:5:1"], "from 0.1 to 60 m/s, not 0"),
        (["curves", "--speeds", "1:inf:1"], "must be finite numbers"),
        (["curves", "--speeds", "1:1e308:1e-300"], "more than 100000 speeds"),
        (["curves", "--speeds", "1:1e308:1"], "more than 100000 speeds"),
        (["curves", "--speeds", "5e-324:1:0.5"], "from 0.1 to 60 m/s, not 4.94066e-324"),
        (["curves", "--speeds", "5,1e4"], "from 0.1 to 60 m/s, not 10000"),
        (["solve", "--impact-speed", "0.05"], "--impact-speed must be from 0.1 to 60 m/s"),
        (["solve", "--profile", "x" * 5000], "is neither a shipped profile"),
        (["solve", "--impact-speed", "1" * 5000], "is not a finite number"),
        (
            ["reconstruct", "--wrap-distance", "2", "--profile", "suv", "--bonnet-height", "0.5"],
            "do not combine with --profile",
        ),
        (["solve", "--no-such-flag"], "unrecognized arguments"),
    ],
)
def test_bad_values_exit_2_with_one_clear_line(args, says):
    done = run(*args)
    assert done.returncode == 2
    assert done.stdout == ""
    assert len(done.stderr.strip().splitlines()) == 1
    assert says in done.stderr
    assert len(done.stderr) < 300, "a long value is cut in the message"


def test_an_absurd_measurement_is_answered_without_runtime_warnings():
    done = run("reconstruct", "--wrap-distance", "1e308", "--samples", "50")
    assert done.returncode == 0 and done.stderr == ""
    assert "No sampled pedestrian and car fits the evidence" in done.stdout


def test_a_reader_that_closes_the_pipe_early_gets_no_traceback():
    """`python -m model curves ... | head -1`: far more output than a pipe buffer holds."""
    with subprocess.Popen(
        [sys.executable, "-m", "model", "curves", "--speeds", "0.1:60:0.001"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    ) as process:
        assert process.stdout.readline().startswith(b"# pedimpact")
        process.stdout.close()
        errors = process.stderr.read()
        assert process.wait(timeout=120) == 0
    assert errors == b""


def test_a_profile_name_cannot_inject_rows_into_the_curves_csv(tmp_path):
    name = 'car\n9,9\n=HYPERLINK("http://evil.example")'
    path = tmp_path / "car.json"
    path.write_text(json.dumps({"name": name, "points": [[0, 0.7], [1.2, 0.85], [2, 1.3]]}))
    done = run("curves", "--profile", str(path), "--speeds", "5,10", "--csv")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    comments = [line for line in lines if line.startswith("#")]
    table = list(csv.reader(line for line in lines if not line.startswith("#")))
    assert len(table) == 3 and {len(row) for row in table} == {len(CURVE_COLUMNS)}
    for cell in (cell for line in comments for cell in next(csv.reader([line]))):
        assert cell.lstrip()[:1] not in ("=", "+", "-", "@"), cell


def test_every_help_prints():
    """`python -m model --help` and each command's: the ranked command's '±10 %' had broken
    the top-level help (argparse formats help text with %)."""
    top = run("--help")
    assert top.returncode == 0, top.stderr
    commands = ("solve", "curves", "reconstruct", "sweep", "sensitivity", "statures")
    assert all(command in top.stdout for command in commands)
    assert "±10%" in " ".join(top.stdout.split())
    for command in commands:
        done = run(command, "--help")
        assert done.returncode == 0 and done.stdout.startswith("usage:"), (command, done.stderr)


def test_help_lists_every_input_with_unit_and_default():
    done = run("solve", "--help")
    assert done.returncode == 0
    text = " ".join(done.stdout.split())
    for name in ImpactModel.param.objects():
        if name != "name":
            assert "--" + name.replace("_", "-") in text
    assert "300 to 5000 kg, default 1100" in text


def value_flags():
    """(command, flag) of every option of every command that takes a value."""
    import argparse

    from model.cli import build_parser

    commands = next(
        action
        for action in build_parser()._actions
        if isinstance(action, argparse._SubParsersAction)
    )
    return [
        (command, action.option_strings[0])
        for command, parser in commands.choices.items()
        for action in parser._actions
        if action.option_strings and action.nargs != 0
    ]


@pytest.mark.parametrize(("command", "flag"), value_flags())
def test_every_flag_refuses_a_3000_character_value_in_one_short_line(command, flag):
    """A choice flag (--orientation, --region …) echoed the whole value back: 3,100 characters
    in one error line."""
    status, out, err = run_main([command, flag, "x1_0" * 750])
    assert status == 2 and out == ""
    assert len(err.strip().splitlines()) == 1
    assert len(err) < 300, err[:300]


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["solve", "--car-mass", "1_000"], "'1_000' is not a number"),
        (["curves", "--speeds", "5,1_0"], "is not A:B:STEP"),
        (["reconstruct", "--wrap-distance", "2", "--samples", "1_0"], "is not a whole number"),
        (["reconstruct", "--wrap-distance", "2", "--speed-range", "1_0:20"], "is not LOW:HIGH"),
    ],
)
def test_an_underscore_in_a_number_is_refused(args, says):
    """Python's float and int take "1_000" as 1000; the command line does not."""
    done = run(*args)
    assert done.returncode == 2 and says in done.stderr


def test_numbers_with_spaces_after_the_commas_are_still_read():
    done = run("curves", "--speeds", "5, 10", "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["impact_speed"] == [5.0, 10.0]
