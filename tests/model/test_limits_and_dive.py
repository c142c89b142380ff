"""Limits derivable by hand, the braking dive, anthropometry and domain checks."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from model import G, ImpactModel
from model import equations as eq
from model.anthropometry import BODY_MASS_INDEX, auto_body_size, pedestrian_from_stature
from model.batch import solve_batch
from model.collision import DiveCar
from model.contact import first_contact_angle
from model.simulate import simulate_flight


def test_dive_of_the_default_car():
    d_alpha, d_drop = DiveCar().pitch(0.8 * G)
    assert math.degrees(d_alpha) == pytest.approx(2.13, abs=0.005)
    assert d_drop == pytest.approx(-0.071, abs=0.0005)


def test_dive_is_applied_to_the_collision():
    static = ImpactModel(braking=7.85, dive=False).solve()
    dived = ImpactModel(braking=7.85, dive=True).solve()
    assert static.bonnet_height == pytest.approx(0.75)
    assert dived.bonnet_height == pytest.approx(0.75 - 0.0708, abs=5e-4)
    assert dived.bonnet_angle == pytest.approx(10 + 2.13, abs=0.01)
    assert dived.h - static.h == pytest.approx(static.bonnet_height - dived.bonnet_height)
    assert ImpactModel(braking=0.0, dive=True).solve().bonnet_height == 0.75


def test_stiffer_suspension_dives_less():
    soft, stiff = DiveCar(bounce_frequency=1.0), DiveCar(bounce_frequency=2.0)
    assert math.tan(stiff.pitch(7.85)[0]) == pytest.approx(math.tan(soft.pitch(7.85)[0]) / 4)


def test_slow_impact_the_head_falls_without_rotating():
    """V → 0: ω → 0, so the head centre falls from d_c above the c.g. straight down onto
    the line: t_hc → (2 N(0) / g′)^½ with N(0) = h + b_w tanα + d_c. It lands at
    C_h → −b_w, ahead of the bonnet edge: the head comes down in front of the car."""
    model = ImpactModel(impact_speed=0.1)
    c = model.collision()
    theta = first_contact_angle(c, np.array([0.1]))
    t_hc = eq.head_contact_time(
        eq.contact_numerator(theta, c.h, c.lift_arm, c.cg_offset, c.head_arm, c.tan_alpha),
        c.braking,
        c.tan_alpha,
    )
    drop = c.h + c.cg_offset * c.tan_alpha + c.head_arm
    assert t_hc[0] == pytest.approx(math.sqrt(2 * drop / G), rel=2e-3)
    omega = eq.angular_velocity(0.1, c.gyration, c.h, *c.masses)
    first_order = -c.cg_offset + (c.h + c.head_arm) * omega * t_hc[0]
    assert first_order < 0 and theta[0] < 0.05
    result = model.solve()
    assert result.status == "head_in_front" and not result.head_contact
    assert math.isnan(result.C_h) and "in front of the car" in result.warnings[0]


def test_unbraked_car_has_no_braking_terms():
    """μ_c = 0: eq 5 is free fall through N(θ); V_rh is pure rotation and sliding."""
    model = ImpactModel(braking=0.0)
    c = model.collision()
    r = model.solve(8.0)
    assert r.V_rh == pytest.approx(r.omega * (c.h + c.head_arm * math.cos(r.theta)), rel=1e-12)
    assert r.V_rv == pytest.approx(
        r.omega * (c.head_arm * math.sin(r.theta) - c.cg_offset) + G * r.t_hc, rel=1e-12
    )
    assert r.t_hc == pytest.approx(r.theta / r.omega, rel=1e-10)


def test_wrap_distance_is_bonnet_height_plus_slant_length():
    r = ImpactModel(bonnet_angle=20.0).solve(10.0)
    assert r.wrap_distance == pytest.approx(0.75 + r.C_h / math.cos(math.radians(20)), rel=1e-12)
    assert r.wrap_ratio == pytest.approx(r.wrap_distance / 1.67, rel=1e-12)
    assert r.V_t_ratio == pytest.approx(math.hypot(r.V_rh, r.V_rv) / 10.0, rel=1e-12)


def test_paper_findings_for_head_contact_distance():
    """Unbraked side impact: C_h peaks near 10 m/s then slowly falls and is nearly constant
    above 7 m/s; braked: shorter contact time, nearer the front at low speed and further
    back at high speed (paper §7)."""
    speeds = np.linspace(3.0, 25.0, 221)
    unbraked = ImpactModel().curves(speeds)
    braked = ImpactModel(braking=7.85).curves(speeds)
    peak = speeds[np.nanargmax(unbraked.C_h)]
    assert 8.5 < peak < 11.5
    fast = speeds > 7
    assert np.ptp(unbraked.C_h[fast]) < 0.06
    assert np.all(np.diff(unbraked.C_h[speeds > 11]) < 0)
    assert braked.C_h[10] < unbraked.C_h[10], "4 m/s"
    assert braked.C_h[-1] > unbraked.C_h[-1]
    assert np.all((braked.t_hc < unbraked.t_hc)[speeds > 4.5])


def test_anthropometry_defaults_and_scaling():
    adult = pedestrian_from_stature(1.67, "side")
    assert adult.mass == pytest.approx(65.0)
    assert adult.gyration == pytest.approx(0.227 * 1.67 / 0.935)
    assert adult.cg_offset == pytest.approx(0.17)
    assert adult.head_arm == pytest.approx(1.67 * 0.43 - 0.10)
    front = pedestrian_from_stature(1.67, "front")
    assert front.gyration == pytest.approx(0.227 * 1.67) and front.cg_offset == 0.11
    tall = pedestrian_from_stature(1.90, "side")
    assert tall.mass == pytest.approx(BODY_MASS_INDEX * 1.9**2)
    assert tall.head_radius == pytest.approx(0.10 * 1.9 / 1.67)
    assert pedestrian_from_stature(1.90, "side", mass=70.0, head_radius=0.09).mass == 70.0


@given(st.floats(0.9, 2.2))
def test_auto_body_sizes_scale_the_papers_adult_with_stature(stature):
    """The one rule the model, the sampled inputs and the page's sliders share."""
    ratio = stature / 1.67
    assert auto_body_size("pedestrian_mass", stature) == pytest.approx(65.0 * ratio**2)
    for name, at_paper in (("head_radius", 0.10), ("half_width", 0.17), ("half_depth", 0.11)):
        assert auto_body_size(name, stature) == pytest.approx(at_paper * ratio)
    for orientation, arm in (("side", "half_width"), ("front", "half_depth")):
        body = pedestrian_from_stature(stature, orientation)
        assert body.cg_offset == auto_body_size(arm, stature)
        assert body.mass == auto_body_size("pedestrian_mass", stature)
        assert body.head_radius == auto_body_size("head_radius", stature)


def test_the_models_defaults_are_those_of_its_pedestrian_and_dive_car():
    model = ImpactModel()
    assert model.car() == DiveCar()
    for orientation in ("side", "front"):
        model.orientation = orientation
        assert model.pedestrian() == pedestrian_from_stature(1.67, orientation)


def test_bonnet_edge_above_cg_is_outside_the_model():
    result = ImpactModel(pedestrian_height=1.1).solve()
    assert result.status == "outside_model" and not result.head_contact
    assert all(math.isnan(getattr(result, n)) for n in ("C_h", "V_ph", "omega", "t_hc"))
    assert "outside this model" in result.warnings[0]
    curves = ImpactModel(pedestrian_height=1.1).curves()
    assert not curves.head_contact.any() and np.isnan(curves.C_h).all()


def test_braking_that_outpulls_gravity_along_the_line():
    """μ_c tanα ≥ 1: gravity cannot bring the head onto the line, but the body's rotation
    still can, if fast enough (the equation set this project started from said "none" here;
    the integrated flight disagrees)."""
    model = ImpactModel(braking=12.0, bonnet_angle=45.0)
    c = model.collision()
    assert not c.line_reachable
    fast = model.solve(12.0)
    flight = simulate_flight(c, 12.0)
    assert fast.head_contact and flight.contact
    assert fast.theta == pytest.approx(flight.theta, rel=1e-8)
    slow = model.solve(2.0)
    assert slow.status == "car_stopped" and math.isnan(slow.C_h) and slow.warnings
    assert not math.isnan(slow.V_ph), "the primary impact is still valid"


def test_invalid_inputs_raise_value_error():
    with pytest.raises(ValueError, match="car_mass"):
        ImpactModel(car_mass=-1.0)
    with pytest.raises(ValueError):
        ImpactModel(orientation="sideways")
    with pytest.raises(ValueError, match=r"from 0\.1 to 60 m/s, not 0"):
        ImpactModel().solve(0.0)
    with pytest.raises(ValueError, match="finite"):
        ImpactModel().curves([5.0, float("nan")])


@pytest.mark.parametrize("speed", [1e-6, 0.05, 60.5, 1e4, float("inf"), -3.0])
def test_every_route_refuses_a_speed_the_impact_speed_input_refuses(speed):
    """solve, curves, trajectory and the batch apply the bounds of the `impact_speed` param."""
    low, high = ImpactModel.param.impact_speed.bounds
    assert not low <= speed <= high
    with pytest.raises(ValueError):
        ImpactModel(impact_speed=speed)
    for route in (
        lambda: ImpactModel().solve(speed),
        lambda: ImpactModel().curves([5.0, speed]),
        lambda: ImpactModel().trajectory(speed),
        lambda: solve_batch(impact_speed=np.array([5.0, speed])),
    ):
        with pytest.raises(ValueError, match=f"from {low:g} to {high:g} m/s"):
            route()
    assert ImpactModel().solve(low).impact_speed == low
    assert ImpactModel().curves([low, high]).impact_speed.tolist() == [low, high]


def test_trajectory_ends_at_the_head_contact():
    model = ImpactModel(braking=7.85, orientation="front")
    path = model.trajectory(frames=50)
    result = model.solve()
    assert path.time[0] == 0 and path.time[-1] == pytest.approx(result.t_hc)
    assert path.head_x[-1] == pytest.approx(result.C_h, rel=1e-12)
    line_height = path.head_x[-1] * math.tan(math.radians(result.bonnet_angle))
    assert path.head_y[-1] == pytest.approx(line_height, abs=1e-12)
    assert path.cg_x[0] == pytest.approx(-model.collision().cg_offset)
    above = path.head_y[:-1] - path.head_x[:-1] * math.tan(math.radians(result.bonnet_angle))
    assert np.all(above > 0), "the head stays above the line until contact"


def _hand_dive(braking, car_cg_height, wheelbase, front_axle_share, overhang, bounce_frequency):
    """(Δα [deg], Δd_b [m]) of the dive written out again from its two formulas."""
    stiffness = (2 * math.pi * bounce_frequency) ** 2 * wheelbase**2
    tan_pitch = braking * car_cg_height / (stiffness * front_axle_share * (1 - front_axle_share))
    drop = (wheelbase * (1 - front_axle_share) + overhang) * tan_pitch
    return math.degrees(math.atan(tan_pitch)), drop


def _assert_outside(result, words):
    assert result.status == "outside_model" and not result.head_contact
    assert all(math.isnan(getattr(result, name)) for name in ("C_h", "theta", "V_t"))
    assert any(words in sentence for sentence in result.warnings), result.warnings


def test_a_dive_that_puts_the_bonnet_edge_below_the_ground_is_outside_the_model():
    inputs = {"braking": 10.0, "bounce_frequency": 0.5, "car_cg_height": 0.7}
    _, drop = _hand_dive(10.0, 0.7, 2.5, 0.58, 0.85, 0.5)
    assert drop > 0.75, "the hand formula drops the 0.75 m edge below the ground"
    result = ImpactModel(**inputs).solve()
    _assert_outside(result, "below the ground")
    assert result.bonnet_height == pytest.approx(0.75 - drop)
    curves = ImpactModel(**inputs).curves()
    assert set(curves.status) == {"outside_model"} and curves.warnings
    assert ImpactModel(**inputs, dive=False).solve().head_contact, "only the dive is at fault"


def test_a_dive_that_stands_the_bonnet_line_up_is_outside_the_model():
    """α + Δα near 90°: the case that gave θ ≈ 1e-22 and NaN outputs under 'contact'."""
    bad = ImpactModel(
        bonnet_angle=40.0,
        braking=7.85,
        car_cg_height=1.5,
        bounce_frequency=0.5,
        front_axle_share=0.8,
    ).solve()
    _assert_outside(bad, "75°")
    # steep but with the edge still well above the ground: only the angle is at fault
    pitch, drop = _hand_dive(7.85, 0.7, 2.5, 0.58, 0.85, 0.5)
    assert 60 + pitch > 75 and drop < 1.6
    steep = ImpactModel(
        pedestrian_height=2.2,
        bonnet_height=1.6,
        bonnet_angle=60.0,
        braking=7.85,
        car_cg_height=0.7,
        bounce_frequency=0.5,
    ).solve()
    _assert_outside(steep, "tilts the bonnet line")
    assert not any("below the ground" in sentence for sentence in steep.warnings)


def test_a_dive_that_puts_a_profile_s_front_below_the_ground_is_outside_the_model():
    """A bumper reaching 55 mm above the ground, 0.3 m ahead of the edge: the dive's rigid
    pitch about P0 lowers it by 0.3 sin Δα more than the edge drops."""
    from model.profile import CarProfile

    low_nose = CarProfile(
        [(-0.3, 0.055), (0.0, 0.7), (1.2, 0.85), (2.0, 1.3)],
        ("bumper", "bonnet", "windscreen"),
    )
    inputs = {"bounce_frequency": 0.8, "car_cg_height": 0.7}
    pitch, drop = _hand_dive(7.85, 0.7, 2.5, 0.58, 0.85, 0.8)
    p = math.radians(pitch)
    lowest = 0.7 - drop - 0.3 * math.sin(p) - 0.645 * math.cos(p)  # bumper point turned by Δα
    assert lowest < 0 < 0.7 - drop, "the nose, not the edge, is underground"
    result = ImpactModel(profile=low_nose, braking=7.85, impact_speed=6.0, **inputs).solve()
    _assert_outside(result, "profile")
    gentle = ImpactModel(profile=low_nose, braking=2.0, impact_speed=6.0).solve()
    assert gentle.status != "outside_model"


def test_a_head_that_comes_down_in_front_of_the_bonnet_edge():
    """The integrated flight (an independent route) meets the line ahead of P0 (X < 0)."""
    for inputs in (
        {"impact_speed": 0.3},
        {"pedestrian_height": 1.1, "bonnet_height": 0.6, "impact_speed": 1.5},
    ):
        model = ImpactModel(**inputs)
        result = model.solve()
        flight = simulate_flight(model.collision(), model.impact_speed)
        assert flight.contact and flight.head_x < 0
        assert result.status == "head_in_front" and not result.head_contact
        assert math.isnan(result.C_h) and math.isnan(result.wrap_distance)
        assert "in front of the car" in result.warnings[0]
