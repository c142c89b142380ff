"""Hostile uploads without a browser: each gives one line under the upload and leaves the
model's inputs and the chosen car as they were."""

import math

import numpy as np
import pytest

from dashboard import car_shape
from dashboard.car_shape import MAX_NAME_CHARS
from model import ImpactModel
from model.profile import CarProfile

from .test_car_shape import upload

GOOD = b"x,y\n-0.05,0.3\n0,0.7\n0.9,0.85\n1.4,1.15\n1.7,1.3\n2.5,1.35\n"


def one_line(message: str) -> bool:
    return bool(message) and not any(c in message for c in "\n\r<") and message.count("⚠") < 2


REFUSED = {
    "empty.csv": b"",
    "blank.json": b"  \n\t\n",
    "nested.json": b'{"points": ' + b"[" * 30_000 + b"]" * 30_000 + b"}",
    "digits.csv": b"0,0.7\n" + b"1" * 400 + b",0.8\n",
    "digits.json": b'{"points": [[0, 0.7], [' + b"1" * 400 + b", 0.8]]}",
    "garbage.csv": bytes(range(256)) * 16,
    "utf16.csv": GOOD.decode().encode("utf-16"),
    "not-a-list.json": b'{"points": 3}',
}
"""Files no reader can take as a car profile."""

ALTERNATIVES = {
    "cr-only.csv": GOOD.replace(b"\n", b"\r"),
    "booleans.json": b'{"points": [[false, false], [false, true], [true, true]]}',
}
"""Files a reader may read or refuse (old Mac line ends; JSON true/false as numbers)."""

OUT_OF_BOUNDS = {
    # bonnet sloping down: α = atan(-0.1 / 1.0) = -5.7°, below the model's 0°
    "downhill.csv": (
        b"0,0.8,\n1.0,0.7,bonnet\n1.6,1.3,windscreen\n",
        "bonnet (secant) angle",
        "0 to 60 deg",
    ),
    # a truck: bonnet edge at 1.8 m, above the model's 1.6 m
    "truck.csv": (
        b"0,1.8,\n1.0,1.9,bonnet\n1.6,2.5,windscreen\n",
        "bonnet leading-edge height",
        "0.2 to 1.6 m",
    ),
    # a 70° front: atan(0.55 / 0.2), above the model's 60°
    "steep.csv": (
        b"0,0.7,\n0.2,1.25,bonnet\n1.0,1.6,windscreen\n",
        "bonnet (secant) angle",
        "0 to 60 deg",
    ),
}


@pytest.fixture
def uploaded(board):
    """A board on a good upload, its ✔ shown: what a bad file must not leave behind."""
    assert upload(board, GOOD, "good.csv").startswith("✔")
    return board


def snapshot(board):
    shape = board.controls.car_shape
    return board.model.inputs(), shape.shape, list(shape.select.options)


@pytest.mark.parametrize("filename", sorted(REFUSED))
def test_a_malformed_file_says_why_in_one_line_and_changes_nothing(uploaded, filename):
    before = snapshot(uploaded)
    message = upload(uploaded, REFUSED[filename], filename)
    assert message.startswith(f"⚠ {filename}: ") and one_line(message)
    assert snapshot(uploaded) == before


def test_an_empty_file_says_it_is_empty(board):
    assert "empty" in upload(board, b"", "empty.csv")
    board.controls.car_shape.upload.value = None  # as the browser sends an empty file
    assert "empty" in board.controls.car_shape.message.object


@pytest.mark.parametrize("filename", sorted(ALTERNATIVES))
def test_a_doubtful_file_is_either_read_whole_or_refused(uploaded, filename):
    before = snapshot(uploaded)
    message = upload(uploaded, ALTERNATIVES[filename], filename)
    assert one_line(message)
    if message.startswith("⚠"):
        assert snapshot(uploaded) == before
    else:  # read: then it is the profile the model now solves on, and it is usable
        assert message.startswith("✔")
        profile = uploaded.model.profile
        assert profile is not None and ImpactModel(**uploaded.model.inputs()).solve()
        assert uploaded.model.bonnet_height == round(profile.bonnet_height, 3)


@pytest.mark.parametrize("filename", sorted(OUT_OF_BOUNDS))
def test_a_profile_outside_the_model_is_refused_naming_the_bound(uploaded, filename):
    data, what, bound = OUT_OF_BOUNDS[filename]
    profile = unchecked(data)  # a readable profile: only the model's bounds refuse it
    low, high = (ImpactModel.param[n].bounds for n in ("bonnet_height", "bonnet_angle"))
    angle = math.degrees(math.atan2(*(profile.points[1] - profile.points[0])[::-1]))
    assert not (low[0] <= profile.bonnet_height <= low[1] and high[0] <= angle <= high[1])
    before = snapshot(uploaded)
    message = upload(uploaded, data, filename)
    assert message.startswith("⚠") and one_line(message)
    assert what in message and bound in message
    assert snapshot(uploaded) == before
    uploaded.model.impact_speed = 12.0  # the next move stays on the same car
    assert uploaded.model.profile.name == "good"


def unchecked(data: bytes) -> CarProfile:
    """The profile of a CSV of x,y[,segment] rows, without the model's bounds check."""
    rows = [line.split(",") for line in data.decode().splitlines()]
    points = np.array([[float(x), float(y)] for x, y, *_ in rows])
    return CarProfile(points, tuple(row[2] for row in rows[1:]), name="unchecked")


def test_a_profile_the_model_refuses_after_all_is_rolled_back(uploaded, monkeypatch):
    # the reader's bounds check skipped: the model's own check refuses it when it is chosen
    monkeypatch.setattr(car_shape, "read_profile", lambda data, name: unchecked(data))
    before = snapshot(uploaded)
    message = upload(uploaded, OUT_OF_BOUNDS["downhill.csv"][0], "downhill.csv")
    assert message.startswith("⚠") and one_line(message) and "cannot use" in message
    assert snapshot(uploaded) == before
    assert uploaded.controls.sliders["bonnet_height"].disabled  # still on the good profile


def test_names_with_line_breaks_and_formulas_stay_one_plain_line(board):
    filename = 'car\nname=HYPERLINK("http://example.invalid")\r' + "x" * 200 + ".json"
    data = (
        b'{"name": "=HYPERLINK(\\"http://example.invalid\\")\\nsecond line", '
        b'"points": [[-0.05, 0.3], [0, 0.7], [0.9, 0.85], [1.4, 1.15], [2.5, 1.35]]}'
    )
    message = upload(board, data, filename)
    assert message.startswith("✔") and one_line(message)
    chosen = board.controls.car_shape.select.value
    assert "\n" not in chosen and len(chosen) <= len("Uploaded: ") + MAX_NAME_CHARS
    csv_text = board.controls.car_shape.download.callback().getvalue()
    # the name is only in the comment line, so no cell of the file starts with a formula
    lines = csv_text.splitlines()
    assert lines[0].startswith("# '=HYPERLINK") and "HYPERLINK" not in "".join(lines[1:])


NOT_A_CAR = {
    "folded.csv": (b"0,0.7\n1,1.2\n0.5,0.5\n1.5,1.0\n", "point 3 (0.5, 0.5 m)"),
    "overhang.csv": (b"0,0.7\n1,0.8\n1.8,1.3\n1.6,1.45\n2.5,1.5\n", "point 4 (1.6, 1.45 m)"),
}
"""Outlines that are no car: folded back, a windscreen overhanging the bonnet."""


@pytest.mark.parametrize("filename", sorted(NOT_A_CAR))
def test_a_folded_or_overhanging_outline_is_refused_naming_the_point(uploaded, filename):
    """The page's upload keeps the library's rule and its line (model.profile)."""
    data, point = NOT_A_CAR[filename]
    before = snapshot(uploaded)
    message = upload(uploaded, data, filename)
    assert message.startswith(f"⚠ {filename}: ") and one_line(message)
    assert "folds back or overhangs" in message and point in message
    assert snapshot(uploaded) == before


def test_a_bumper_of_any_shape_ahead_of_p0_is_taken(board):
    data = b"0.1,0.2,\n-0.05,0.45,bumper\n0.02,0.6,bumper\n0,0.7,bumper\n1,0.8,bonnet\n"
    message = upload(board, data + b"1.8,1.3,windscreen\n2.5,1.4,roof\n", "bulging.csv")
    assert message.startswith("✔") and one_line(message)
    assert board.model.profile is not None and board.model.bonnet_height == 0.7
