"""Eqs 5–11 (closed form, first root) against the numerically integrated flight."""

import itertools

import numpy as np
import pytest

from model import ImpactModel
from model.contact import speed_sweep
from model.simulate import simulate_flight

CASES = list(
    itertools.product(("side", "front"), (0.0, 7.85), ("paper", "frictionless", "sticking"))
)
SPEEDS = (2.0, 3.5, 5.0, 7.5, 10.0, 12.5, 15.0, 20.0, 25.0)


def relative(a, b):
    return abs(a - b) / max(abs(b), 1e-12)


@pytest.mark.parametrize(("orientation", "braking", "assumption"), CASES)
def test_closed_form_matches_integrated_flight(orientation, braking, assumption):
    model = ImpactModel(orientation=orientation, braking=braking, impact_assumption=assumption)
    collision = model.collision()
    curves = model.curves(SPEEDS)
    compared = 0
    for i, speed in enumerate(SPEEDS):
        flight = simulate_flight(collision, speed)
        result = model.solve(speed)
        assert flight.contact, f"the integrated flight found no contact at {speed} m/s"
        if flight.car_stopped:
            assert result.status == "car_stopped"
            continue
        assert result.head_contact
        compared += 1
        assert relative(result.theta, flight.theta) < 1e-8
        assert relative(result.t_hc, flight.time) < 1e-8
        assert relative(result.C_h, flight.head_x) < 1e-8
        assert abs(result.V_rh - flight.rearward) < 1e-8 * result.V_t
        assert abs(result.V_rv - flight.downward) < 1e-8 * result.V_t
        # the contact point is on the secant line, through the bonnet edge
        assert flight.head_y == pytest.approx(flight.head_x * collision.tan_alpha, abs=1e-9)
        # curves() gives the same first contact as solve() at each speed
        assert curves.theta[i] == pytest.approx(result.theta, rel=1e-12)
    assert compared >= len(SPEEDS) - 1


def count_roots(model, speed, points=200_000):
    """Sign changes of the head-centre height above the line along the flight, found
    independently of the model's code, by brute force on the flight kinematics."""
    c = model.collision()
    omega = c.omega_per_speed * speed
    theta = np.linspace(1e-9, 2 * np.pi, points)
    t = theta / omega
    x = -c.cg_offset + c.h * theta - 0.5 * c.braking * t**2 + c.head_arm * np.sin(theta)
    y = c.h + c.lift_arm * theta - 0.5 * 9.81 * t**2 + c.head_arm * np.cos(theta)
    gap = y - x * c.tan_alpha
    crossings = np.nonzero(np.diff(np.sign(gap)))[0]
    return theta[crossings]


def test_several_roots_the_first_is_taken():
    model = ImpactModel(impact_speed=15.0)
    roots = count_roots(model, 15.0)
    assert roots.size >= 2, "this case is chosen for having several roots"
    result = model.solve()
    assert result.theta == pytest.approx(roots[0], abs=1e-4)
    flight = simulate_flight(model.collision(), 15.0)
    assert result.theta == pytest.approx(flight.theta, rel=1e-8)


def test_first_contact_branch_where_eq6_is_not_monotonic():
    """A setting where V(θ) of eq 6 has a local maximum inside N > 0: just above that
    speed the first contact jumps to a later θ, and the curves must jump with it."""
    model = ImpactModel(
        cg_ratio=0.7, head_radius=0.2, half_width=0.1, bonnet_height=0.67, bonnet_angle=0.0
    )
    theta, speed = speed_sweep(model.collision())
    assert np.all(np.isfinite(speed)), "N(θ) > 0 throughout: multiple roots come from V(θ) alone"
    rising = np.diff(speed) > 0
    peaks = np.nonzero(rising[:-1] & ~rising[1:])[0] + 1
    assert peaks.size, "this case is chosen for a local maximum of V(θ)"
    peak_speed = speed[peaks[0]]
    just_above = peak_speed * 1.001
    result = model.solve(just_above)
    flight = simulate_flight(model.collision(), just_above)
    assert result.theta > theta[peaks[0]] + 0.05, "the first contact jumps past the peak"
    assert result.theta == pytest.approx(flight.theta, rel=1e-8)
    assert result.theta == pytest.approx(count_roots(model, just_above)[0], abs=1e-4)


def test_no_head_contact_low_bonnet_shallow_angle():
    model = ImpactModel(bonnet_angle=6.0, bonnet_height=0.65, orientation="side")
    collision = model.collision()
    below, above = model.solve(17.0), model.solve(18.0)
    assert below.head_contact
    assert simulate_flight(collision, 17.0).contact
    assert not above.head_contact and above.status == "no_contact"
    assert not simulate_flight(collision, 18.0).contact
    assert np.isnan(above.C_h) and np.isnan(above.t_hc)
    assert "No head contact" in above.warnings[0]
    assert count_roots(model, 18.0).size == 0


def test_car_stops_before_contact_is_flagged():
    model = ImpactModel(braking=7.85)
    result = model.solve(2.0)
    flight = simulate_flight(model.collision(), 2.0)
    assert flight.car_stopped, "the integrated flight has the car at rest before contact"
    assert result.status == "car_stopped" and not result.head_contact
    assert np.isnan(result.C_h)
    assert "car stops" in result.warnings[0]
    assert model.solve(5.0).head_contact
