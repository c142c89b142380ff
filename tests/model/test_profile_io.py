"""Profile files: round trips, every malformed file gives one clear line, the CLI flag."""

import json
import subprocess
import sys

import numpy as np
import pytest

from model import ImpactModel
from model.profile import ProfileError
from model.profile_io import (
    MAX_FILE_BYTES,
    profile_to_csv,
    profile_to_json,
    read_profile,
    shipped_profiles,
)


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
    ("wide.csv", b"x,y,segment,extra\n0,0.7,,1\n1,0.8,bonnet,2\n", "two columns"),
    ("words.csv", b"x,y\n0,0.7\nfront,bonnet\n", "data row 2 is not two numbers"),
    ("nan.csv", b"0,0.7\n1,nan\n", "point 2 is not a finite number"),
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


def run_cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "model", *args], capture_output=True, text=True, timeout=60
    )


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
    assert done.stderr.count("\n") == 1 and "not a finite number" in done.stderr
