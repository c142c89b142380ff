"""The braking dive: pitch of a car with equal front and rear bounce frequencies (paper §7).

A steady deceleration μ_c g transfers load to the front axle; with linear springs whose
front and rear bounce frequencies are both f_b the body pitches nose-down by Δα and the
bonnet leading edge drops by Δd_b.
"""

from __future__ import annotations

import numpy as np


def dive_angle(braking, car_cg_height, wheelbase, front_axle_share, bounce_frequency):
    """Pitch angle of the braking dive, Δα [rad].

    tan Δα = μ_c g h_c / (ω_b² WB² F.A. (1 − F.A.)), ω_b = 2π f_b  (paper §7).

    braking μ_c g [m/s²]; car_cg_height h_c [m]; wheelbase WB [m]; front_axle_share F.A.
    (front axle's share of the static weight, 0–1); bounce_frequency f_b [Hz].
    """
    omega_b = 2.0 * np.pi * bounce_frequency
    stiffness = omega_b**2 * wheelbase**2 * front_axle_share * (1.0 - front_axle_share)
    return np.arctan(braking * car_cg_height / stiffness)


def dive_drop(pitch, wheelbase, front_axle_share, overhang):
    """Change of the bonnet leading-edge height, Δd_b = −(WB (1 − F.A.) + O_h) tan Δα [m].

    The body pitches about the car's c.g. station, WB (1 − F.A.) behind the front axle;
    overhang O_h is the horizontal distance from the front axle to P0 [m] (paper §7).
    """
    return -(wheelbase * (1.0 - front_axle_share) + overhang) * np.tan(pitch)
