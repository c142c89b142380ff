"""Baseline page: the dashboard's model and plots, but every change re-creates the four
figures (a new Bokeh figure per pane) instead of updating their sources in place."""

import panel as pn

from dashboard.plots import CurvePlots
from model import ImpactModel


def page():
    model = ImpactModel()
    slider = pn.widgets.FloatSlider.from_param(model.param.car_mass, step=10.0)
    panes = [pn.pane.Bokeh(sizing_mode="stretch_width") for _ in range(4)]

    def draw(*_events):
        plots = CurvePlots()
        plots.show(model.curves(), model.solve(), "m/s", "distance", model.pedestrian_height)
        with pn.io.hold():
            for pane, fig in zip(panes, plots.figures.values(), strict=True):
                pane.object = fig

    model.param.watch(draw, "car_mass")
    draw()
    return pn.Column(slider, pn.GridBox(*panes, ncols=2, sizing_mode="stretch_width"))


page().servable()
