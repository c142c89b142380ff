"""Profile files: round trips, every malformed file gives one clear line, the CLI flag."""

import csv
import json
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model.batch import solve_batch
from model.export import CURVE_COLUMNS, curves_to_csv
from model.profile import CarProfile, ProfileError
from model.profile_io import (
    MAX_FILE_BYTES,
    profile_to_csv,
    profile_to_json,
    read_profile,
    shipped_profiles,
)
from model.solution import STATUSES

from .cli_runs import run_cli


@pytest.mark.parametrize("name", sorted(shipped_profiles()))
@pytest.mark.parametrize(("writer", "suffix"), [(profile_to_csv, "csv"), (profile_to_json, "json")])
def test_a_downloaded_profile_reads_back_exactly(name, writer, suffix):
    original = shipped_profiles()[name]
    copy = read_profile(writer(original).encode(), f"{name}.{suffix}")
    assert np.array_equal(copy.points, original.points)
    assert copy.segments == original.segments
    a = ImpactModel(profile=original).curves()
    b = ImpactModel(profile=copy).curves()
    assert np.array_equal(a.wrap_distance, b.wrap_distance, equal_nan=True)


def test_a_plain_two_column_csv_with_a_header_is_read_and_named_by_slope():
    text = "x,y\n-0.05,0.3\n0,0.7\n0.9,0.85\n1.4,1.15\n1.7,1.3\n2.5,1.35\n"
    profile = read_profile(text.encode(), "mine.csv")
    assert profile.name == "mine"
    assert profile.segments == ("bumper", "bonnet", "windscreen", "windscreen", "roof")
    assert profile.bonnet_height == 0.7


MALFORMED = [
    ("wide.csv", b"x,y,segment,extra\n0,0.7,,1\n1,0.8,bonnet,2\n", "data row 1 has 4 columns"),
    ("words.csv", b"x,y\n0,0.7\nfront,bonnet\n", "data row 2, x is not a number"),
    ("nan.csv", b"0,0.7\n1,nan\n", "data row 2, y is not a finite number"),
    ("nan.json", b'{"points": [[0, 0.7], [1, NaN]]}', "point 2 is not a finite number"),
    ("one.csv", b"0,0.7\n", "2 to 500 points"),
    ("many.csv", "".join(f"{i * 1e-3},0.7\n" for i in range(600)).encode(), "2 to 500 points"),
    ("empty.csv", b"x,y\n", "no data rows"),
    ("cross.csv", b"0,0.7\n1,1.0\n1,0.5\n0.5,1.2\n", "crosses itself"),
    ("mm.csv", b"0,700\n1000,850\n", "not millimetres"),
    ("huge.csv", b"0,0.7\n" * (MAX_FILE_BYTES // 6 + 10), "at most 64 KB"),
    ("binary.csv", bytes(range(256)), "not text"),
    ("bad.json", b"{points: [}", "not valid JSON"),
    ("nopoints.json", b'{"name": "x"}', '"points" list'),
    ("segments.json", b'{"points": [[0, 0.7], [1, 0.8]], "segments": [1]}', "list of names"),
    ("picture.png", b"\x89PNG", "give a .csv or .json file"),
]


@pytest.mark.parametrize(("filename", "data", "message"), MALFORMED)
def test_malformed_files_give_one_clear_line(filename, data, message):
    with pytest.raises(ProfileError, match=message) as error:
        read_profile(data, filename)
    assert "\n" not in str(error.value)


def test_cli_solves_on_a_shipped_profile_and_a_file(tmp_path):
    done = run_cli("solve", "--profile", "small_hatchback", "--impact-speed", "12", "--json")
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["region"] == "windscreen"
    assert result["wrap_distance"] > 1.0 and result["secant_wrap_distance"] > 1.0
    path = tmp_path / "car.json"
    path.write_text(profile_to_json(shipped_profiles()["small_hatchback"]))
    again = run_cli("solve", "--profile", str(path), "--impact-speed", "12", "--json")
    assert json.loads(again.stdout)["wrap_distance"] == result["wrap_distance"]


def test_cli_rejects_a_bad_profile_file_in_one_line(tmp_path):
    path = tmp_path / "car.csv"
    path.write_bytes(b"0,0.7\n1,nan\n")
    done = run_cli("solve", "--profile", str(path))
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "data row 2, y is not a finite number" in done.stderr


CORPUS = Path(__file__).parent / "corpus"
CORPUS_REFUSED = {
    "deep_nesting.json": "nests lists or objects more than 4 deep",
    "coordinate_400_digits.json": "point 2, x is far too large",
    "integer_5000_digits.json": "a number with far too many digits",
    "empty.csv": "the file is empty",
    "empty.json": "the file is empty",
    "blank_lines.csv": "the file is empty",
    "boolean_coordinates.json": "point 1, x is not a number",
    "string_coordinates.json": "point 1, x is not a number",
    "underscore_number.csv": "data row 2, x is not a number in metres: '1_0'",
    "mixed_columns.csv": "data row 3 has no segment name",
    "oversized.csv": r"the file is 64\.1 KB \(65,689 bytes\); .* 64 KB \(65,536 bytes\)",
    "negative_bonnet_angle.csv": r"\(secant\) angle is -5.71 deg; the model takes 0 to 60 deg",
    "bonnet_edge_below_0_2_m.csv": "leading-edge height is 0.1 m; the model takes 0.2 to 1.6 m",
    "bonnet_edge_above_bounds.csv": "leading-edge height is 1.8 m; the model takes 0.2 to 1.6 m",
    "front_70_degrees.json": "angle is 69.4 deg; the model takes 0 to 60 deg",
    "nul_bytes.csv": "NUL bytes",
    "unicode_digits.csv": "data row 2, y is not a number",
    "non_finite.json": "point 2 is not a finite number",
    "name_not_text.json": '"name" and "note" must be text',
    "points_not_pairs.json": r"point 1 is not an \[x, y\] pair",
    "points_not_list.json": '"points" must be a list',
    "top_level_list.json": '"points" list',
    "utf16.csv": "not text",
    "lone_quote.csv": "data row 2 has 1 column:",
    "bumper_only.csv": "no bonnet leading edge",
    "folded_back.csv": r"folds back or overhangs at point 3 \(0\.5, 0\.5 m\)",
    "overhanging.csv": r"folds back or overhangs at point 4 \(1\.6, 1\.45 m\)",
}
"""Corpus files the loader must refuse, and what its line says; the others must load."""


def load_or_refuse(data: bytes, filename: str):
    """The profile, usable by ImpactModel(...).solve(), or the ProfileError's one line."""
    try:
        profile = read_profile(data, filename)
    except ProfileError as error:
        assert "\n" not in str(error) and str(error), repr(error)
        return str(error)
    result = ImpactModel(profile=profile).solve()
    assert result.status in STATUSES
    return profile


@pytest.mark.parametrize("path", sorted(CORPUS.iterdir()), ids=lambda path: path.name)
def test_every_corpus_file_loads_usable_or_is_refused_in_one_line(path):
    outcome = load_or_refuse(path.read_bytes(), path.name)
    if path.name in CORPUS_REFUSED:
        assert isinstance(outcome, str) and re.search(CORPUS_REFUSED[path.name], outcome)
    else:
        assert isinstance(outcome, CarProfile), outcome


def test_cr_line_endings_read_like_lf():
    cr = read_profile((CORPUS / "cr_line_endings.csv").read_bytes(), "a.csv")
    lf = read_profile((CORPUS / "cr_line_endings.csv").read_bytes().replace(b"\r", b"\n"), "a.csv")
    assert np.array_equal(cr.points, lf.points) and cr.segments == lf.segments == (
        "bumper",
        "bonnet",
    )


@pytest.mark.parametrize(
    "filename",
    ["negative_bonnet_angle.csv", "bonnet_edge_below_0_2_m.csv", "front_70_degrees.json"],
)
def test_cli_refuses_a_profile_outside_the_model_at_load(filename):
    done = run_cli("solve", "--profile", str(CORPUS / filename))
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and re.search(CORPUS_REFUSED[filename], done.stderr)


def test_load_refuses_what_the_model_refuses():
    """One rule: a profile refused at load is the one ImpactModel and the batch refuse."""
    for name in ("negative_bonnet_angle.csv", "bonnet_edge_below_0_2_m.csv"):
        rows = (CORPUS / name).read_text().split()
        profile = CarProfile([tuple(map(float, row.split(","))) for row in rows])
        with pytest.raises(ProfileError, match=CORPUS_REFUSED[name]):
            ImpactModel(profile=profile)
        with pytest.raises(ProfileError, match=CORPUS_REFUSED[name]):
            solve_batch(profile=profile)


@settings(max_examples=150)
@given(st.binary(max_size=400), st.sampled_from(["csv", "json"]))
def test_random_bytes_load_or_are_refused(data, extension):
    load_or_refuse(data, f"random.{extension}")


JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=5) | st.dictionaries(st.text(max_size=8), inner),
    max_leaves=30,
)


@settings(max_examples=150)
@given(
    JSON_VALUES
    | st.fixed_dictionaries(
        {"points": st.lists(st.lists(st.floats(-2, 3) | JSON_VALUES, max_size=3), max_size=8)},
        optional={"segments": JSON_VALUES, "name": JSON_VALUES},
    )
)
def test_random_json_loads_or_is_refused(document):
    load_or_refuse(json.dumps(document).encode(), "random.json")


CSV_CELLS = st.sampled_from(["0", "0.7", "-0.05", "1e-3", "nan", "inf", "1_0", "", "x", "bonnet",
                             "bumper", "roof", "1" * 400, "²", "#", '"', "\r", "\t"])  # fmt: skip


@settings(max_examples=150)
@given(
    st.lists(st.lists(CSV_CELLS | st.floats(-1, 3).map(repr), max_size=4), max_size=10),
    st.sampled_from(["\n", "\r\n", "\r"]),
)
def test_random_csv_loads_or_is_refused(rows, ending):
    text = ending.join(",".join(row) for row in rows)
    load_or_refuse(text.encode(), "random.csv")


NAMES = st.text(max_size=60) | st.sampled_from(
    ['car\n9,9\n=HYPERLINK("http://evil.example")', "=1+2", "\t@x", "\r-3", "a,+b;-c", "\x00"]
)


@settings(max_examples=80)
@given(NAMES, st.sampled_from(sorted(shipped_profiles())))
def test_every_csv_written_reads_back_whatever_the_name(name, shipped):
    """Profile CSV → read_profile gives the same points and segments; the curves CSV parses
    with the csv module into the header and one row per speed, each of every column, and no
    cell of its '#' lines starts a spreadsheet formula."""
    original = shipped_profiles()[shipped]
    profile = CarProfile(original.points, original.segments, name=name, note=name)
    copy = read_profile(profile_to_csv(profile).encode(), "copy.csv")
    assert np.array_equal(copy.points, profile.points) and copy.segments == profile.segments
    model = ImpactModel(profile=profile)
    text = curves_to_csv(model.curves([5.0, 10.0, 20.0]), model.inputs())
    lines = text.split("\n")[:-1]
    table = list(csv.reader(line for line in lines if not line.startswith("#")))
    assert len(table) == 4 and {len(row) for row in table} == {len(CURVE_COLUMNS)}
    assert all(line.startswith("#") for line in lines[: len(lines) - 4])
    for line in lines[: len(lines) - 4]:
        for cell in next(csv.reader([line])):
            assert cell.lstrip()[:1] not in ("=", "+", "-", "@"), cell
