"""The equations of the single-segment rigid-body pedestrian model, one function each.

Every function is plain vectorised numpy: arguments broadcast against each other.
SI units throughout (m, kg, s, rad). Equation numbers are those of the seed paper
("Application of a rigid body impact model to the pedestrian-car collision"); where our
form differs from the printed one the docstring says so (see the README's Errata).

Car frame: origin at the bonnet leading edge P0, X rearward (towards the windscreen), Y up.
"""

from __future__ import annotations

import numpy as np

G = 9.81
"""Gravitational acceleration [m/s²], as in the paper."""
PAPER_BRAKING = 7.85
"""The paper's braked car: deceleration μ_c g with μ_c = 0.8 [m/s²] (as the paper rounds it)."""


def impact_denominator(k, h, car_mass, pedestrian_mass):
    """D = k²(M_c + M_p) + M_c h², the common denominator of eqs 1–3 and 6 [kg·m²].

    k: radius of gyration of the pedestrian about its c.g. [m]; h: height of the c.g.
    above P0 [m]; car_mass, pedestrian_mass [kg].
    """
    return k**2 * (car_mass + pedestrian_mass) + car_mass * h**2


def pedestrian_horizontal_velocity(impact_speed, k, h, car_mass, pedestrian_mass):
    """Eq 1: V_ph = V_ci M_c k² / D, the pedestrian c.g. horizontal speed after impact [m/s]."""
    D = impact_denominator(k, h, car_mass, pedestrian_mass)
    return impact_speed * car_mass * k**2 / D


def closing_speed(impact_speed, k, h, car_mass, pedestrian_mass):
    """Eq 2: V_r = V_ci M_c h² / D, the car's closing speed on the pedestrian c.g. [m/s]."""
    D = impact_denominator(k, h, car_mass, pedestrian_mass)
    return impact_speed * car_mass * h**2 / D


def angular_velocity(impact_speed, k, h, car_mass, pedestrian_mass):
    """Eq 3: ω = V_ci M_c h / D, the body's rotation towards the car [rad/s]."""
    D = impact_denominator(k, h, car_mass, pedestrian_mass)
    return impact_speed * car_mass * h / D


def vertical_velocity(omega, lift_arm):
    """Eq 4: V_pv = b ω, the upward c.g. speed after impact [m/s].

    lift_arm b [m] is b_w for the paper's and the sticking assumption, 0 when frictionless.
    """
    return lift_arm * omega


def car_speed_after_impact(impact_speed, pedestrian_horizontal_speed, car_mass, pedestrian_mass):
    """Momentum balance of the primary impulse: V_c = V_ci − M_p V_ph / M_c [m/s]."""
    return impact_speed - pedestrian_mass * pedestrian_horizontal_speed / car_mass


def flight_cg(time, closing, rise, h, cg_offset, braking):
    """C.g. position after impact in the car frame [m] (docs/model.md, free flight):
    X_G = −b_w + V_r t − ½ μ_c g t², Y_G = h + V_pv t − ½ g t².

    closing V_r and rise V_pv [m/s] from eqs 2 and 4; time t [s]; braking μ_c g [m/s²].
    """
    x = -cg_offset + closing * time - 0.5 * braking * time**2
    y = h + rise * time - 0.5 * G * time**2
    return x, y


def head_centre(cg_x, cg_y, theta, head_arm):
    """Head centre in the car frame [m]: X_H = X_G + d_c sinθ, Y_H = Y_G + d_c cosθ."""
    return cg_x + head_arm * np.sin(theta), cg_y + head_arm * np.cos(theta)


def contact_numerator(theta, h, lift_arm, cg_offset, head_arm, tan_alpha, sin_cos=None):
    """N(θ) = (b − h tanα)θ + h + b_w tanα − d_c tanα sinθ + d_c cosθ [m] (numerator of eq 5).

    It is the height of the head centre above the secant line Y = X tanα at rotation θ,
    not counting the fall under gravity. head_arm d_c is the c.g. to head-centre distance.
    sin_cos: (sin θ, cos θ) when the caller has them already (a fixed grid of θ).
    """
    sin_theta, cos_theta = (np.sin(theta), np.cos(theta)) if sin_cos is None else sin_cos
    return (
        (lift_arm - h * tan_alpha) * theta
        + (h + cg_offset * tan_alpha)
        + head_arm * (cos_theta - tan_alpha * sin_theta)
    )


def effective_gravity(braking, tan_alpha):
    """g(1 − μ_c tanα) [m/s²]: gravity less the braking pull, projected on the secant line.

    braking = μ_c g [m/s²]. Non-positive means the head can never fall onto the line.
    """
    return G - braking * tan_alpha


def head_contact_time(numerator, braking, tan_alpha):
    """Eq 5 (corrected): t_hc = {2 N(θ) / [g (1 − μ_c tanα)]}^½ [s].

    The paper prints (1 + μ_c tanα): braking pulls the pedestrian forwards, away from the
    rising line, so it must reduce the effective gravity. NaN where N ≤ 0.
    """
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sqrt(2.0 * numerator / effective_gravity(braking, tan_alpha))


def impact_speed_from_angle(theta, contact_time, k, h, car_mass, pedestrian_mass):
    """Eq 6: V_ci = θ D / (M_c h t_hc), the impact speed that gives head contact at θ [m/s]."""
    D = impact_denominator(k, h, car_mass, pedestrian_mass)
    with np.errstate(invalid="ignore", divide="ignore"):
        return theta * D / (car_mass * h * contact_time)


def head_contact_distance(theta, contact_time, h, cg_offset, head_arm, braking):
    """Eq 7: C_h = hθ + d_c sinθ − ½ μ_c g t_hc² − b_w, P0 to head centre, horizontally [m]."""
    return h * theta + head_arm * np.sin(theta) - 0.5 * braking * contact_time**2 - cg_offset


def wrap_around_distance(contact_distance, bonnet_height, alpha):
    """Numerator of eq 8: d_b + C_h / cosα, ground to head contact over the front [m]."""
    return bonnet_height + contact_distance / np.cos(alpha)


def head_velocity_rearward(omega, theta, contact_time, h, head_arm, braking):
    """Eq 9 (corrected): V_rh = ω (h + d_c cosθ) − μ_c g t_hc, head vs car, rearward [m/s].

    The paper prints the arm d_h (c.g. to top of head); the head centre's arm is d_c.
    """
    return omega * (h + head_arm * np.cos(theta)) - braking * contact_time


def head_velocity_downward(omega, theta, contact_time, lift_arm, head_arm):
    """Eq 10 (corrected): V_rv = ω (d_c sinθ − b) + g t_hc, head vs car, downward [m/s].

    The paper prints the arm d_h; the head centre's arm is d_c.
    """
    return omega * (head_arm * np.sin(theta) - lift_arm) + G * contact_time


def head_impact_speed(rearward, downward):
    """Eq 11: V_t = (V_rh² + V_rv²)^½, the head's speed relative to the car at contact [m/s]."""
    return np.hypot(rearward, downward)
