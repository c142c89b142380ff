"""Outlines that are a car: behind P0 the outline runs rearwards; the bumper ahead of it may
take any shape that does not cross the rest. One rule, in CarProfile, for every reader."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from model.profile import CarProfile, ProfileError
from model.profile_io import read_profile, shipped_profiles

from .cli_runs import refused_in_one_line

FOLDED = "0,0.7\n1,1.2\n0.5,0.5\n1.5,1.0\n"
"""Folded back at its third point, drawn self-overlapping before the rule."""
OVERHANGING = "0,0.7\n1,0.8\n1.8,1.3\n1.6,1.45\n2.5,1.5\n"
"""A windscreen leaning forwards over the bonnet at its fourth point."""
UNDERCUT_BUMPER = "0.1,0.2\n-0.05,0.45\n0.02,0.6\n0,0.7\n1,0.8\n1.8,1.3\n2.5,1.4\n"
"""A bumper that bulges forwards and back again ahead of P0 (0, 0.7)."""


@pytest.mark.parametrize(
    ("text", "point"), [(FOLDED, "point 3 (0.5, 0.5 m)"), (OVERHANGING, "point 4 (1.6, 1.45 m)")]
)
def test_folded_and_overhanging_outlines_are_refused_naming_the_point(text, point):
    for filename, data in (("car.csv", text), ("car.json", _as_json(text))):
        with pytest.raises(ProfileError, match="folds back or overhangs") as refused:
            read_profile(data, filename)
        assert point in str(refused.value) and "\n" not in str(refused.value)


def test_a_bumper_of_any_shape_ahead_of_p0_is_accepted():
    profile = read_profile(UNDERCUT_BUMPER, "car.csv")
    assert profile.segments[:3] == ("bumper",) * 3
    assert profile.bonnet_height == 0.7


def test_a_bumper_that_crosses_the_rest_is_refused():
    with pytest.raises(ProfileError, match="crosses itself"):
        read_profile("0.5,0.6\n-0.1,0.65\n0,0.7\n1,0.5\n2,1.0\n", "car.csv")


def test_the_shipped_profiles_run_rearwards():
    for profile in shipped_profiles().values():
        behind = profile.points[profile.p0_index :, 0]
        assert np.all(np.diff(behind) > 0), profile.name


def test_the_cli_refuses_the_folded_outline_in_one_line(tmp_path):
    path = tmp_path / "folded.csv"
    path.write_text(FOLDED)
    assert "point 3 (0.5, 0.5 m)" in refused_in_one_line("solve", "--profile", str(path))


def _as_json(text: str) -> str:
    rows = [line.split(",") for line in text.split()]
    return '{"points": [' + ", ".join(f"[{x}, {y}]" for x, y in rows) + "]}"


STEPS = st.lists(st.floats(0.05, 0.6), min_size=2, max_size=12)
RISES = st.floats(-0.3, 0.4)


@given(STEPS, st.lists(RISES, min_size=12, max_size=12), st.data())
def test_rearward_outlines_are_accepted_and_one_step_back_is_refused(steps, rises, data):
    x = np.concatenate([[0.0], np.cumsum(steps)])
    y = 0.7 + np.concatenate([[0.0], np.cumsum(rises[: len(steps)]) * 0.3])
    y = np.clip(y, 0.2, 2.0)
    points = np.column_stack([x, y])
    segments = ("bonnet",) * len(steps)
    assert CarProfile(points, segments).p0_index == 0
    k = data.draw(st.integers(1, len(steps)), label="point moved forwards")
    back = points.copy()
    back[k, 0] = back[k - 1, 0] - data.draw(st.floats(0.0, 0.3), label="by")
    with pytest.raises(
        ProfileError, match=r"folds back or overhangs at point|crosses itself|are the same"
    ):
        CarProfile(back, segments)
