"""The root refinement behind every contact angle stops only when the root is exact."""

import numpy as np
from scipy.optimize import brentq

from model.contact import _refine


def residual(weights, theta):
    """F(θ) = w · (1, θ, sin θ, cos θ, θ²), written out independently of model.contact."""
    a, b, c, d, e = weights
    return a + b * theta + c * np.sin(theta) + d * np.cos(theta) + e * theta**2


def test_refine_agrees_with_brentq_to_a_few_ulp():
    rng = np.random.default_rng(11)
    weights = np.column_stack(
        [
            rng.uniform(0.05, 0.6, 2000),  # head above the line at θ = 0
            rng.uniform(-0.5, 0.5, 2000),
            rng.uniform(-0.3, 0.3, 2000),
            rng.uniform(0.3, 1.0, 2000),
            -rng.uniform(0.2, 2.0, 2000),  # the fall brings every head down in the end
        ]
    )
    grid = np.linspace(0.0, 8.0, 41)  # coarse: the start is far from the root
    values = np.array([residual(w, grid) for w in weights])
    first = (values <= 0).argmax(axis=1)
    assert np.all(first > 0), "each row is built to cross the line within the grid"
    low, high = grid[first - 1], grid[first]
    got = _refine(weights, low, high)
    want = np.array(
        [
            brentq(lambda t, w=w: residual(w, t), lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps)
            for w, lo, hi in zip(weights, low, high, strict=True)
        ]
    )
    assert np.max(np.abs(got - want) / want) < 1e-14


def test_refine_does_not_stop_early_near_a_double_root():
    """F = (θ − 1)² − ε has two roots 2√ε apart: far from them Halley converges only linearly
    (steps shrink by ~3), which must not be taken for convergence."""
    epsilon = 1e-12
    weights = np.array([[1.0 - epsilon, -2.0, 0.0, 0.0, 1.0]])
    got = _refine(weights, np.array([0.0]), np.array([1.0]))
    assert abs(got[0] - (1.0 - np.sqrt(epsilon))) < 1e-9
