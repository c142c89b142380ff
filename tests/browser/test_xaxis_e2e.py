"""The four plots against another input in the browser: choosing it redraws the curves, the
axis titles and the marker, and the link keeps it."""

import numpy as np
import pytest

from dashboard.units import MS_PER_S
from dashboard.xaxis import X_POINTS, band_grid
from model import ImpactModel
from model.uncertainty import bands

from .test_dashboard_e2e import as_float


def axis_titles(page) -> set:
    """The x-axis titles of the four plots, as the browser holds them."""
    return set(
        page.page.evaluate(
            """() => [...Bokeh.documents[0]._all_models.values()]
                .filter(m => (m.name ?? '').startsWith('plot-'))
                .map(m => m.below[0].axis_label)"""
        )
    )


def test_choosing_an_x_axis_redraws_the_plots_against_it(dashboard):
    page = dashboard.open()
    before = page.source("curve")["speed"]
    page.page.locator("#sidebar").get_by_label("Plots against", exact=True).select_option(
        label="Pedestrian height"
    )
    page.wait_for_change("curve", "speed", before)
    curve = page.source("curve")
    heights = np.linspace(*ImpactModel.param.pedestrian_height.get_soft_bounds(), X_POINTS)
    assert as_float(curve["speed"]) == pytest.approx(heights)
    model = ImpactModel()
    i = 100  # a point of the curve is solve() at its height, at the current speed
    expected = ImpactModel(pedestrian_height=heights[i]).solve()
    assert as_float(curve["t_hc"])[i] == pytest.approx(expected.t_hc * MS_PER_S, rel=1e-9)
    assert page.source("marker")["speed"] == [pytest.approx(model.pedestrian_height)]
    assert axis_titles(page) == {"Pedestrian height (m)"}
    page.page.wait_for_function("() => window.location.search.includes('x=pedestrian_height')")
    assert not page.console_errors and not page.console_warnings


def test_bands_against_car_mass_follow_the_speed_slider(dashboard):
    """Bands asked for in the link against the car mass: the library's bands over BAND_POINTS
    masses at the speed set, sampled anew at the next speed."""
    page = dashboard.open("?x=car_mass&bands=true&bands_samples=500")
    page.wait_for_rows("spread", "speed", 120_000)
    masses = band_grid("car_mass")
    spread = page.source("spread")
    assert as_float(spread["speed"]) == pytest.approx(masses)

    def expected(speed):
        inputs = ImpactModel(impact_speed=speed).inputs()
        return bands(inputs, masses, n=500, over="car_mass", outputs=["t_hc"])

    at_10 = expected(10.0)
    assert as_float(spread["t_hc_95"]) == pytest.approx(
        at_10.quantile("t_hc", 0.95) * MS_PER_S, rel=1e-9, nan_ok=True
    )
    page.press("Impact speed (m/s)", "ArrowRight")
    page.wait_for_change("spread", "t_hc_95", spread["t_hc_95"], timeout=60_000)
    page.wait_for_rows("spread", "speed", 120_000)
    assert as_float(page.source("spread")["t_hc_95"]) == pytest.approx(
        expected(10.1).quantile("t_hc", 0.95) * MS_PER_S, rel=1e-9, nan_ok=True
    )
    assert page.page.get_by_text("Curves and bands at the impact speed set").count() == 1
    assert not page.console_errors
