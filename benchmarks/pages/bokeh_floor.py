"""Floor page: a bare Bokeh server app, one slider and five small plots (no Panel).

Served by the benchmarks to measure the fastest slider-to-redraw a Bokeh server allows.
"""

import numpy as np
from bokeh.io import curdoc
from bokeh.layouts import column
from bokeh.models import ColumnDataSource, Slider
from bokeh.plotting import figure

SPEEDS = np.linspace(2, 25, 461)


def columns(value: float) -> dict:
    return {"x": SPEEDS, "y": np.sin(SPEEDS / value) + value / 100}


sources = [ColumnDataSource(columns(10.0 + i), name=f"s{i}") for i in range(5)]
slider = Slider(start=1, end=30, value=10, step=0.1, title="Impact speed (m/s)", name="slider")


def changed(_attr, _old, new):
    for i, source in enumerate(sources):
        source.data = columns(new + i)


slider.on_change("value", changed)
figures = []
for source in sources:
    fig = figure(height=150, width=400, output_backend="canvas", toolbar_location=None)
    fig.line("x", "y", source=source)
    figures.append(fig)
curdoc().add_root(column(slider, *figures))
