"""Scenarios for a lecture: each sets its inputs and pins in one click, comes back from its
link, and its caption's claims hold in the model (the library's curves, not the page's)."""

import re

import numpy as np
import pytest

from dashboard.board import Dashboard
from dashboard.links import read_link
from dashboard.plots import HEAD_TEST_ZONES
from dashboard.scenarios import SCENARIOS, Setting
from model import ImpactModel
from model.simulate import primary_impulse

SPEEDS = np.arange(5.0, 25.01, 0.25)
"""Impact speeds of the claims [m/s]: those a lecture shows (the plots' 2 m/s start aside)."""


def curves(setting: Setting, speeds=SPEEDS):
    return setting.model().curves(speeds)


def pinned_and_current(name: str):
    scenario = SCENARIOS[name]
    return [curves(s) for s in scenario.pins], curves(scenario.current)


@pytest.mark.parametrize("name", list(SCENARIOS))
def test_a_scenario_sets_its_inputs_and_pins_in_one_step(board, name):
    board.model.car_mass = 2000.0  # left from before: the scenario starts from the defaults
    board.pin()
    board.scenarios.value = name
    scenario = SCENARIOS[name]
    assert board.model.inputs() == ImpactModel(**scenario.current.model_inputs()).inputs()
    assert len(board.pins) == len(scenario.pins)
    for pin, setting in zip(board.pins, scenario.pins, strict=True):
        expected = setting.model().curves()
        assert np.asarray(pin.curves.C_h) == pytest.approx(expected.C_h, nan_ok=True)
        assert pin.label == f"{pin.number}: {setting.label}"
        result = setting.model().solve()
        assert pin.pose["head"]["x"] == pytest.approx(result.C_h), "pose at head contact"
    assert board.caption.visible and scenario.caption in board.caption.object.replace("&#x27;", "'")
    sentences = [s for s in re.split(r"(?<=[.!?])\s+(?=[A-Z])", scenario.caption) if s]
    assert 2 <= len(sentences) <= 3, sentences
    board.show_link()
    assert f"scenario={name}" in board.address.value
    again = Dashboard(link=board.address.value)
    assert again.model.inputs() == board.model.inputs()
    assert [p.label for p in again.pins] == [p.label for p in board.pins]
    board.clear_pins()
    assert not board.caption.visible and "scenario" not in board.address.value


def test_an_unknown_scenario_in_a_link_is_said_and_ignored():
    link = read_link("scenario=nonsense&car_mass=1500", ["Secant line (paper)"])
    assert link.scenario is None and link.inputs == {"car_mass": 1500.0}
    assert link.rejected == ["scenario=nonsense ignored: must be one of " + ", ".join(SCENARIOS)]


def test_braked_claims():
    (unbraked,), braked = pinned_and_current("braked")
    low, high = SPEEDS < 9.5, SPEEDS > 10.0
    assert (braked.C_h[low] < unbraked.C_h[low]).all(), "nearer the front at low speed"
    assert (braked.C_h[high] > unbraked.C_h[high]).all(), "further back above about 10 m/s"
    assert (np.diff(braked.C_h[high]) > -1e-4).all(), "goes on moving back (or holds)"
    peak = SPEEDS[np.argmax(unbraked.C_h)]
    assert 9.5 <= peak <= 11.0, "unbraked C_h peaks near 10 m/s"
    assert (braked.t_hc < unbraked.t_hc).all(), "sooner above 5 m/s"
    assert np.max(np.abs(braked.V_t_ratio / unbraked.V_t_ratio - 1)) < 0.06


def test_front_impact_claims():
    (side,), front = pinned_and_current("front")
    model_side, model_front = SCENARIOS["front"].pins[0].model(), ImpactModel(orientation="front")
    assert model_front.pedestrian().cg_offset < model_side.pedestrian().cg_offset  # b_w
    lift = [primary_impulse(m.collision(), 10.0).pedestrian_up for m in (model_front, model_side)]
    assert lift[0] < lift[1], "eq 4: the bumper strike lifts it less"
    assert (front.t_hc < side.t_hc).all() and (front.C_h > side.C_h).all()
    assert (front.V_t_ratio > side.V_t_ratio).all()


def test_child_claims():
    (adult,), child = pinned_and_current("child")
    model = SCENARIOS["child"].current.model()
    h = model.pedestrian().cg_height - model.bonnet_height
    assert h == pytest.approx(0.05, abs=0.005), "the c.g. 5 cm above the bonnet edge"
    at_10 = SPEEDS == 10.0
    assert child.C_h[at_10][0] == pytest.approx(0.37, abs=0.005)
    assert adult.C_h[at_10][0] == pytest.approx(0.80, abs=0.005)
    assert (child.C_h < adult.C_h).all() and (child.t_hc > adult.t_hc).all()
    child_zone = HEAD_TEST_ZONES[0], HEAD_TEST_ZONES[1]
    above_7 = child.wrap_distance[SPEEDS >= 7.0]
    assert (child_zone[0] <= above_7).all() and (above_7 <= child_zone[1]).all()
    limit = model.bonnet_height / model.cg_ratio  # stature whose c.g. is at the bonnet edge
    assert limit == pytest.approx(1.32, abs=0.005)
    for stature, contact in ((limit - 0.01, False), (limit + 0.02, True)):
        assert ImpactModel(pedestrian_height=stature).curves(SPEEDS).head_contact.any() == contact


def test_suv_claims():
    (saloon,), suv = pinned_and_current("suv")
    model = SCENARIOS["suv"].current.model()
    assert model.bonnet_height == pytest.approx(0.90)
    assert model.pedestrian().cg_height == pytest.approx(0.95, abs=0.005)
    at_10 = SPEEDS == 10.0
    assert suv.C_h[at_10][0] == pytest.approx(0.38, abs=0.005)
    assert saloon.C_h[at_10][0] == pytest.approx(0.80, abs=0.005)
    assert (suv.C_h < saloon.C_h).all() and (suv.t_hc > saloon.t_hc).all()
    assert (suv.V_t_ratio < saloon.V_t_ratio).all()


def test_saturation_claims():
    scenario = SCENARIOS["saturation"]
    model = scenario.current.model()
    speeds = np.arange(7.0, 25.01, 0.05)
    along = model.curves(speeds)
    assert (along.C_h >= 0.75).all() and (along.C_h <= 0.80).all()
    assert along.t_hc[0] == pytest.approx(0.25, abs=0.005)
    assert along.t_hc[-1] == pytest.approx(0.10, abs=0.005)
    # the faded figures: the heads at 15 and 25 m/s land within 5 cm of the one at 7 m/s
    at_7 = model.solve().C_h
    for setting in scenario.pins:
        assert abs(setting.model().solve().C_h - at_7) < 0.05
