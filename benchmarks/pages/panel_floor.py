"""Floor page in Panel: the same slider and five small plots as bokeh_floor.py, with a
standard Panel FloatSlider (50 ms debounce) and sources updated inside pn.io.hold()."""

import numpy as np
import panel as pn
from bokeh.models import ColumnDataSource
from bokeh.plotting import figure

SPEEDS = np.linspace(2, 25, 461)


def columns(value: float) -> dict:
    return {"x": SPEEDS, "y": np.sin(SPEEDS / value) + value / 100}


def page():
    sources = [ColumnDataSource(columns(10.0 + i), name=f"s{i}") for i in range(5)]
    slider = pn.widgets.FloatSlider(start=1, end=30, value=10, step=0.1, label="Impact speed (m/s)")

    def changed(event):
        with pn.io.hold():
            for i, source in enumerate(sources):
                source.data = columns(event.new + i)

    slider.param.watch(changed, "value")
    figures = []
    for source in sources:
        fig = figure(height=150, width=400, output_backend="canvas", toolbar_location=None)
        fig.line("x", "y", source=source)
        figures.append(pn.pane.Bokeh(fig))
    return pn.Column(slider, *figures)


page().servable()
