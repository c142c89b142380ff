"""The car-shape controls without a browser: profiles, uploads, download, reset."""

import numpy as np
import pytest

from dashboard.car_shape import SECANT
from dashboard.plots import HEAD_TEST_ZONES
from model import ImpactModel
from model.profile_io import MAX_FILE_BYTES, profile_to_json, read_profile, shipped_profiles

HATCHBACK = shipped_profiles()["small_hatchback"]


def choose(board, shape):
    board.controls.car_shape.select.value = shape


def upload(board, data: bytes, filename: str):
    """As the browser sends a file: its name and content in one change."""
    shape = board.controls.car_shape
    shape.upload.param.update(filename=filename, value=data)
    return shape.message.object


def test_choosing_a_profile_solves_on_it_and_shows_its_regions(board):
    choose(board, HATCHBACK.name)
    assert board.model.profile is HATCHBACK
    assert board.controls.preset.value == "Small hatchback"  # its class's car, wheels and all
    assert board.controls.sliders["bonnet_height"].disabled
    expected = ImpactModel(**board.model.inputs()).curves()
    assert np.asarray(board.plots.curve.data["wrap"]) == pytest.approx(
        expected.wrap_distance, rel=1e-12
    )
    labels = board.plots.regions.data["label"]
    assert labels == ["bonnet", "windscreen"]
    first_windscreen = expected.impact_speed[expected.region == "windscreen"][0]
    assert board.plots.regions.data["x0"][1] < first_windscreen < board.plots.regions.data["x1"][1]
    board.model.impact_speed = 12.0
    assert "strikes the <b>windscreen</b>" in board.readout.object
    widths = dict(
        zip(
            board.side_view.regions.data["colour"],
            board.side_view.regions.data["width"],
            strict=True,
        )
    )
    assert max(widths.values()) == widths["#56B4E9"]  # the windscreen is drawn thick
    assert board.side_view.contact.data["text"][0].startswith("windscreen")


def test_head_test_zones_follow_the_wrap_mode(board):
    assert board.plots.zones.data["y"] == list(HEAD_TEST_ZONES)
    board.wrap_mode = "ratio"
    assert board.plots.zones.data["y"] == pytest.approx([w / 1.67 for w in HEAD_TEST_ZONES])


def test_back_to_the_secant_line(board):
    choose(board, HATCHBACK.name)
    choose(board, SECANT)
    assert board.model.profile is None
    assert not board.controls.sliders["bonnet_angle"].disabled
    assert board.plots.regions.data["label"] == []
    assert board.side_view.regions.data["xs"] == []


def test_an_uploaded_profile_is_added_and_chosen(board):
    text = "x,y\n-0.05,0.3\n0,0.7\n0.9,0.85\n1.4,1.15\n1.7,1.3\n2.5,1.35\n"
    message = upload(board, text.encode(), "mine.csv")
    assert message.startswith("✔") and "6 points" in message
    assert board.controls.car_shape.select.value == "Uploaded: mine"
    assert board.model.profile.bonnet_height == 0.7
    assert "Uploaded: mine" in board.controls.car_shape.select.options


@pytest.mark.parametrize(
    ("filename", "data", "reason"),
    [
        ("nan.csv", b"0,0.7\n1,nan\n", "not a finite number"),
        ("huge.csv", b"0,0.7\n" * (MAX_FILE_BYTES // 6 + 10), "at most 64 KB"),
        ("binary.csv", bytes(range(256)), "not text"),
        ("cross.csv", b"0,0.7\n1,1.0\n1,0.5\n0.5,1.2\n", "crosses itself"),
        ("<b>car</b>.txt", b"0,0.7\n1,0.8\n", "give a .csv or .json file"),
    ],
)
def test_a_bad_upload_says_why_and_changes_nothing(board, filename, data, reason):
    choose(board, HATCHBACK.name)
    before = dict(board.plots.curve.data)
    options = list(board.controls.car_shape.select.options)  # names, in order
    message = upload(board, data, filename)
    assert message.startswith("⚠") and reason in message
    assert "<b>car</b>" not in message  # the file name is escaped
    assert board.model.profile is HATCHBACK
    assert list(board.controls.car_shape.select.options) == options
    for key, values in before.items():
        assert np.array_equal(board.plots.curve.data[key], values, equal_nan=True)


def test_the_downloaded_profile_uploads_back_to_the_same_curves(board):
    choose(board, HATCHBACK.name)
    csv_text = board.controls.car_shape.download.callback().getvalue()
    copy = read_profile(csv_text.encode(), "copy.csv")
    assert np.array_equal(copy.points, HATCHBACK.points) and copy.segments == HATCHBACK.segments
    wrap = np.asarray(board.plots.curve.data["wrap"])
    upload(board, csv_text.encode(), "copy.csv")
    assert board.model.profile is not HATCHBACK
    assert np.array_equal(np.asarray(board.plots.curve.data["wrap"]), wrap, equal_nan=True)
    upload(board, profile_to_json(HATCHBACK).encode(), "again.json")
    assert board.controls.car_shape.select.value == "Uploaded: Small hatchback"


def test_reset_returns_to_the_secant_line(board):
    choose(board, HATCHBACK.name)
    board.model.contact = "surface"
    board.reset()
    assert board.model.profile is None and board.model.contact == "centre"
    assert board.controls.car_shape.select.value == SECANT
