"""The vectorised batch agrees with the one-at-a-time model, row by row."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model.batch import SCALAR_INPUTS, solve_batch
from model.solution import PER_SPEED

from .test_properties import INPUTS

NUMERIC = [
    name
    for name in ImpactModel.param
    if name not in ("name", "orientation", "impact_assumption", "dive", "profile", "contact")
]


def assert_rows_match(batch, models):
    for i, model in enumerate(models):
        single = model.solve()
        assert batch["status"][i] == single.status, (i, model.inputs())
        for name in PER_SPEED:
            got, want = batch[name][i], getattr(single, name)
            assert (math.isnan(got) and math.isnan(want)) or math.isclose(
                got, want, rel_tol=1e-9, abs_tol=1e-12
            ), (name, i, got, want)


@settings(max_examples=40)
@given(st.lists(INPUTS, min_size=1, max_size=12))
def test_batch_rows_equal_single_solves(rows):
    """Random rows over the full input bounds (one orientation, assumption and dive per
    batch, as the batch API requires)."""
    shared = {name: rows[0][name] for name in SCALAR_INPUTS}
    rows = [{**row, **shared} for row in rows]
    columns = {}
    for name in NUMERIC:
        values = [row[name] for row in rows]
        if any(v is None for v in values):  # both sides then use the rule "follows height"
            rows = [{**row, name: None} for row in rows]
        else:
            columns[name] = np.array(values, dtype=float)
    batch = solve_batch(**columns, **shared)
    models = [ImpactModel(**row) for row in rows]
    assert_rows_match(batch, models)


def test_batch_broadcasts_scalars_and_keeps_shape():
    speeds = np.linspace(2, 25, 12).reshape(3, 4)
    batch = solve_batch(impact_speed=speeds, braking=7.85, orientation="front")
    assert batch["C_h"].shape == (3, 4)
    curve = ImpactModel(braking=7.85, orientation="front").curves(speeds.ravel())
    assert batch["C_h"].ravel() == pytest.approx(curve.C_h, rel=1e-9, nan_ok=True)


def test_batch_mixes_inside_and_outside_the_model():
    heights = np.array([1.1, 1.67, 0.95, 1.8])
    batch = solve_batch(pedestrian_height=heights, impact_speed=10.0)
    assert list(batch["status"]) == ["outside_model", "contact", "outside_model", "contact"]
    assert np.isnan(batch["C_h"][0]) and np.isfinite(batch["C_h"][1])


def test_batch_rejects_bad_input():
    with pytest.raises(ValueError, match=r"from 0\.1 to 60 m/s"):
        solve_batch(impact_speed=np.array([5.0, -1.0]))
    with pytest.raises(ValueError, match="one value"):
        solve_batch(orientation=np.array(["side", "front"]))
