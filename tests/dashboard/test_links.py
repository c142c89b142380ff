"""The page's link: any query string opens a working page; each key not used is said once;
the state's own link opens the same state."""

import math
from urllib.parse import quote, urlencode

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dashboard.board import Dashboard
from dashboard.car_shape import SECANT
from dashboard.links import LinkState, read_link, write_link
from dashboard.steps import INPUT_STEPS, slider_range
from dashboard.style import TEXT_STEPS
from model import ImpactModel
from model.presets import car_presets, preset_inputs
from model.profile_io import shipped_profiles

CARS = [SECANT, *(profile.name for profile in shipped_profiles().values())]
DEFAULT_INPUTS = ImpactModel().inputs()


def rejected(query: str) -> list[str]:
    return read_link(query, CARS).rejected


@pytest.mark.parametrize(
    ("query", "reason"),
    [
        ("zzz=%C2%B2", "zzz=² ignored: not a setting of this page"),
        ("car_mass=" + "9" * 5000, "ignored: too long"),
        ("car_mass=abc", "car_mass=abc ignored: not a number"),
        ("car_mass=NaN", "car_mass=NaN ignored: not a number"),
        ("car_mass=inf", "car_mass=inf ignored: not a number"),
        ("car_mass=1e309", "car_mass=1e309 ignored: not a finite number"),
        ("car_mass=1_000", "car_mass=1_000 ignored: not a number"),
        ("car_mass=%C2%B2", "car_mass=² ignored: not a number"),
        ("car_mass=-5", "car_mass=-5 ignored: must be between 300 and 5000 kg"),
        ("impact_speed=61", "impact_speed=61 ignored: must be between 1 and 30 m/s"),
        ("braking=11", "braking=11 ignored: must be between 0 and 10 m/s²"),
        ("orientation=frontal", "orientation=frontal ignored: must be one of side, front"),
        ("dive=yes", "dive=yes ignored: must be true or false"),
        ("unit=knots", "unit=knots ignored: must be one of m/s, km/h, mph"),
        ("car=Uploaded%3A+x", "an uploaded car cannot come from a link"),
        ("bands_seed=3.5", "bands_seed=3.5 ignored: must be a whole number"),
        ("car_mass=1200&car_mass=1300", "car_mass=1300 ignored: car_mass is given twice"),
    ],
)
def test_a_bad_key_is_said_in_one_line_and_not_used(query, reason):
    link = read_link(query, CARS)
    assert len(link.rejected) == 1 and reason in link.rejected[0]
    assert "car_mass" not in link.inputs or link.inputs["car_mass"] == 1200.0


def test_a_choice_typed_in_another_case_is_read_in_the_pages_spelling():
    suv = shipped_profiles()["suv"].name
    link = read_link(f"car={quote(suv.upper())}&orientation=FRONT&unit=KM/H", CARS)
    assert link.rejected == []
    assert (link.car, link.inputs["orientation"], link.display["speed_unit"]) == (
        suv,
        "front",
        "km/h",
    )


def test_a_shipped_car_is_read_by_its_command_line_name_too():
    for key, profile in shipped_profiles().items():
        assert read_link(f"car={key}", CARS).car == profile.name
        assert read_link(f"car={key.upper()}", CARS).car == profile.name


def test_the_valid_keys_apply_whatever_their_order():
    for query in ("car_mass=abc&braking=7.85", "braking=7.85&car_mass=abc"):
        assert read_link(query, CARS).inputs == {"braking": 7.85}
    for query in ("braking=99&car_mass=2000", "car_mass=2000&braking=99"):
        assert read_link(query, CARS).inputs == {"car_mass": 2000.0}


def test_too_many_keys_are_refused_in_one_line():
    link = read_link("&".join(f"k{i}=1" for i in range(200)), CARS)
    assert link.rejected == ["The link has more than 60 settings: none were used."]


def test_a_profile_overrides_the_links_bonnet():
    board = Dashboard(link="car=SUV+%28high+front%29&bonnet_height=0.5")
    board.page()
    suv = shipped_profiles()["suv"]
    assert board.model.bonnet_height == pytest.approx(suv.bonnet_height, abs=1e-3)
    assert board.controls.sliders["bonnet_height"].value == board.model.bonnet_height
    assert board.controls.sliders["bonnet_height"].disabled
    assert "bonnet_height=0.5 ignored" in board.link_note.object


def test_a_body_size_in_the_link_unticks_follow_height():
    board = Dashboard(link="head_radius=0.05")
    board.page()
    board.deferred.fill_all()
    body = board.controls.body
    assert board.model.head_radius == 0.05
    assert body.follow.value is False
    assert body.sliders["head_radius"].value == 0.05
    assert not body.sliders["head_radius"].disabled


def test_the_switches_and_the_speed_slider_follow_the_links_unit_and_wrap():
    board = Dashboard(link="unit=km%2Fh&wrap=ratio")
    board.page()
    assert (board.speed_unit, board.wrap_mode) == ("km/h", "ratio")
    assert board.controls.speed.widget.label == "Impact speed (km/h)"
    assert board.controls.speed.widget.value == pytest.approx(36.0)
    assert "WAD / height" in board.readout.object and "WAD wrap-around" not in board.readout.object
    board.speed_unit = "m/s"  # the switch works at once
    assert board.controls.speed.widget.label == "Impact speed (m/s)"


def test_a_garbage_link_still_opens_a_working_page():
    board = Dashboard(link="zzz=%C2%B2&car_mass=" + "9" * 5000 + "&%FF%FE=%00")
    board.page()
    assert board.model.inputs() == DEFAULT_INPUTS
    assert board.link_note.visible and board.link_note.object.count("<br>") == 3
    board.controls.sliders["car_mass"].value = 1500.0
    assert board.link() == "car_mass=1500"  # the bad keys leave the address bar


def test_link_numbers_are_written_to_the_sliders_step():
    board = Dashboard(link="unit=mph")
    board.controls.speed.widget.value = 22.7
    board.controls.sliders["pedestrian_height"].value = 1.6800000000000002
    query = board.link()
    assert "impact_speed=10.148&" in query and "pedestrian_height=1.68&" in query
    restored = Dashboard(link=query)
    assert restored.model.impact_speed == board.model.impact_speed  # back on the mph grid
    assert restored.controls.speed.widget.value == pytest.approx(22.7)


def grid_value(name):
    low, high = slider_range(name)
    step = INPUT_STEPS[name]
    return st.integers(0, round((high - low) / step)).map(lambda i: round(low + i * step, 6))


STATES = st.fixed_dictionaries(
    {
        "inputs": st.fixed_dictionaries(
            {
                name: grid_value(name)
                for name in ("car_mass", "bonnet_angle", "pedestrian_height", "braking")
            }
            | {
                "impact_speed": st.integers(10, 300).map(lambda i: i / 10),
                "orientation": st.sampled_from(["side", "front"]),
                "dive": st.booleans(),
                "head_radius": st.none() | grid_value("head_radius"),
            }
        ),
        "preset": st.sampled_from(list(car_presets())),
        "car": st.sampled_from(CARS),
        "display": st.fixed_dictionaries(
            {
                "speed_unit": st.sampled_from(["m/s", "km/h", "mph"]),
                "wrap_mode": st.sampled_from(["distance", "ratio"]),
                "presenting": st.booleans(),
                "text_step": st.integers(0, len(TEXT_STEPS) - 1),
            }
        ),
        "bands": st.fixed_dictionaries(
            {
                "show": st.booleans(),
                "who": st.sampled_from(["any", "height"]),
                "samples": st.sampled_from([500, 2000, 10000]),
                "seed": st.integers(0, 10**6),
            }
        ),
    }
)


@settings(max_examples=200)
@given(STATES)
def test_a_states_link_reads_back_as_that_state(state):
    inputs = DEFAULT_INPUTS | state["inputs"]
    if state["car"] != SECANT:
        inputs["profile"] = next(p for p in shipped_profiles().values() if p.name == state["car"])
    written = write_link(LinkState(**(state | {"inputs": inputs})), "1980s saloon (paper)", SECANT)
    link = read_link(written, CARS)
    assert link.rejected == []
    expected = {**DEFAULT_INPUTS, **state["inputs"]}
    # what the link leaves out is the default, or the preset's car value
    baseline = DEFAULT_INPUTS | preset_inputs(state["preset"])
    got = baseline | link.inputs
    for name, value in expected.items():
        if name == "profile" or (state["car"] != SECANT and name.startswith("bonnet")):
            continue
        if name in state["inputs"]:
            assert got[name] == pytest.approx(value, abs=1e-9), name
    assert (link.preset or "1980s saloon (paper)") == state["preset"]
    assert (link.car or SECANT) == state["car"]
    defaults = {"speed_unit": "m/s", "wrap_mode": "distance", "presenting": False, "text_step": 0}
    assert defaults | link.display == state["display"]
    defaults = {"show": False, "who": "any", "samples": 2000, "seed": 0}
    assert defaults | link.bands == state["bands"]


NASTY = st.sampled_from(
    ["", "²", "abc", "NaN", "-inf", "1e309", "-5", "1_0", "0x10", "%", "%ZZ", "\x00", "١٢", "\n"]
)
KEYS = st.sampled_from(
    [*DEFAULT_INPUTS, "unit", "wrap", "bands", "car", "preset", "present", "text", "zzz", ""]
)


@settings(max_examples=300)
@given(st.lists(st.tuples(KEYS, NASTY | st.text(max_size=50)), max_size=12))
def test_any_query_string_is_read_without_an_exception(pairs):
    query = "&".join(f"{quote(k)}={quote(v)}" for k, v in pairs)
    link = read_link(query, CARS)
    for value in link.inputs.values():
        assert not isinstance(value, float) or math.isfinite(value)
    assert len(link.rejected) <= len(pairs)


@settings(max_examples=15)
@given(st.lists(st.tuples(KEYS, NASTY | st.text(max_size=20)), max_size=8))
def test_any_link_opens_a_page_whose_own_link_has_no_bad_key(pairs):
    board = Dashboard(link=urlencode(pairs))
    board.page()
    assert read_link(board.link(), CARS).rejected == []
    assert board.result is not None
