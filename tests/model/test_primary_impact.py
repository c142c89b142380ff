"""Eqs 1–4 against the impulse solved as a linear system, conservation laws and limits."""

import pytest

from model import ImpactModel
from model import equations as eq
from model.simulate import primary_impulse

ASSUMPTIONS = ("paper", "frictionless", "sticking")


@pytest.mark.parametrize("assumption", ASSUMPTIONS)
@pytest.mark.parametrize("orientation", ["side", "front"])
def test_eqs_1_to_4_match_the_linear_impulse_solution(assumption, orientation):
    model = ImpactModel(orientation=orientation, impact_assumption=assumption)
    result = model.solve(12.0)
    impulse = primary_impulse(model.collision(), 12.0)
    assert result.V_ph == pytest.approx(impulse.pedestrian_forward, rel=1e-12)
    assert result.V_pv == pytest.approx(impulse.pedestrian_up, rel=1e-12, abs=1e-12)
    assert result.omega == pytest.approx(impulse.omega, rel=1e-12)
    assert result.V_r == pytest.approx(impulse.car_speed - impulse.pedestrian_forward, rel=1e-12)


@pytest.mark.parametrize("assumption", ASSUMPTIONS)
def test_horizontal_momentum_is_conserved(assumption):
    model = ImpactModel(impact_assumption=assumption, car_mass=900.0, pedestrian_mass=80.0)
    c, speed = model.collision(), 9.0
    result = model.solve(speed)
    car_after = eq.car_speed_after_impact(speed, result.V_ph, c.car_mass, c.pedestrian_mass)
    before = c.car_mass * speed
    after = c.car_mass * car_after + c.pedestrian_mass * result.V_ph
    assert after == pytest.approx(before, rel=1e-14)


def angular_momentum_about_contact(c, result):
    """Pedestrian's angular momentum about P0 just after impact (zero before); x forward,
    y up, the c.g. at (b_w, h) from P0, rotation towards the car counter-clockwise."""
    moment_of_inertia = c.pedestrian_mass * c.gyration**2
    lever = c.cg_offset * result.V_pv - c.h * result.V_ph
    return moment_of_inertia * result.omega + c.pedestrian_mass * lever


@pytest.mark.parametrize("assumption", ["frictionless", "sticking"])
def test_consistent_impulses_conserve_angular_momentum_about_the_contact(assumption):
    model = ImpactModel(impact_assumption=assumption)
    c = model.collision()
    result = model.solve(10.0)
    scale = c.pedestrian_mass * c.h * result.V_ph
    assert abs(angular_momentum_about_contact(c, result)) < 1e-13 * scale


def test_paper_assumption_adds_the_moment_of_its_vertical_velocity():
    """Eq 4 is kinematic: it leaves M_p b_w V_pv of angular momentum unexplained."""
    model = ImpactModel(impact_assumption="paper")
    c = model.collision()
    result = model.solve(10.0)
    expected = c.pedestrian_mass * c.cg_offset * result.V_pv
    assert angular_momentum_about_contact(c, result) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("assumption", ["frictionless", "sticking"])
def test_plastic_impact_does_not_create_energy(assumption):
    model = ImpactModel(impact_assumption=assumption)
    c, speed = model.collision(), 10.0
    r = model.solve(speed)
    car_after = eq.car_speed_after_impact(speed, r.V_ph, c.car_mass, c.pedestrian_mass)
    before = 0.5 * c.car_mass * speed**2
    after = 0.5 * c.car_mass * car_after**2 + 0.5 * c.pedestrian_mass * (
        r.V_ph**2 + r.V_pv**2 + (c.gyration * r.omega) ** 2
    )
    assert 0 < after < before


def test_infinitely_heavy_car_limit():
    """M_c → ∞: the car keeps its speed; P0 drives the body, V_ph = V k²/(k² + h²)."""
    speed = 10.0
    model = ImpactModel(car_mass=5000.0, pedestrian_mass=10.0)
    c = model.collision()
    k2, h = c.gyration**2, c.h
    r = model.solve(speed)
    assert r.V_ph == pytest.approx(speed * k2 / (k2 + h**2), rel=3e-3)
    assert r.omega == pytest.approx(speed * h / (k2 + h**2), rel=3e-3)
    exact = eq.pedestrian_horizontal_velocity(speed, c.gyration, h, 1e12, 10.0)
    assert exact == pytest.approx(speed * k2 / (k2 + h**2), rel=1e-10)


def test_contact_level_with_the_cg_is_a_central_impact():
    """h → 0: no rotation, and a plastic central impact shares momentum by mass."""
    k, M_c, M_p, speed = 0.4, 1100.0, 65.0, 10.0
    assert eq.angular_velocity(speed, k, 0.0, M_c, M_p) == 0.0
    assert eq.closing_speed(speed, k, 0.0, M_c, M_p) == 0.0
    assert eq.pedestrian_horizontal_velocity(speed, k, 0.0, M_c, M_p) == pytest.approx(
        speed * M_c / (M_c + M_p), rel=1e-14
    )


def test_front_impact_versus_side_matches_the_paper():
    """Paper §2: front/back vs side: slightly lower V_ph, much lower V_pv, higher ω, V_r."""
    side = ImpactModel(orientation="side").solve(10.0)
    front = ImpactModel(orientation="front").solve(10.0)
    assert 0.75 * side.V_ph < front.V_ph < side.V_ph
    assert front.V_pv < 0.85 * side.V_pv
    assert front.omega > side.omega
    assert front.V_r > side.V_r
