"""Exports for slides without a browser: file names, and the animated GIF against the
library's flight."""

import io
import string

import numpy as np
import pytest
from bokeh.models import CustomAction, SaveTool
from bokeh.plotting import figure
from hypothesis import given
from hypothesis import strategies as st
from PIL import Image

from dashboard.animation import FRAMES
from dashboard.animation_file import FRAME_MS, SCALE, Canvas, animation_gif, file_frames
from dashboard.exports import (
    EXPORT_JS,
    FIGURES,
    MAX_INPUT_CHARS,
    FigureExport,
    file_name,
    inputs_in_name,
)
from dashboard.plots import PIN_KEY, SAVED_KEY, TOOLBAR_SAVE, CurvePlots
from dashboard.style import CURRENT
from model import ImpactModel

ALLOWED = set(string.ascii_letters + string.digits + ".=-_")


@given(st.text(max_size=300))
def test_inputs_in_a_file_name_are_safe_and_short(link):
    part = inputs_in_name(link)
    assert set(part) <= ALLOWED and 0 < len(part) <= MAX_INPUT_CHARS
    assert not part.startswith("_") or part == "_"


def test_file_names_say_what_and_which_inputs():
    assert file_name("side-view", "", "png") == "pedimpact_side-view_default.png"
    assert (
        file_name("animation", "orientation=front&braking=7.85&unit=km%2Fh", "gif")
        == "pedimpact_animation_orientation=front_braking=7.85_unit=km_h.gif"
    )


@pytest.mark.parametrize("inputs", [{}, {"braking": 7.85, "orientation": "front"}])
def test_the_gif_plays_the_flight_and_ends_at_the_head_contact(inputs):
    model = ImpactModel(**inputs)
    path = model.trajectory(frames=FRAMES)
    gif = animation_gif(path, model.car(), model.surface(), "caption")
    image = Image.open(io.BytesIO(gif))
    shown = file_frames(path)
    assert image.n_frames == 1 + len(shown) and shown[-1] == FRAMES - 1
    image.seek(1)
    assert image.info["duration"] == FRAME_MS
    image.seek(image.n_frames - 1)
    pixels = np.asarray(image.convert("RGB")).astype(int)
    # the head drawn at the library's head contact: its blue outline one radius from the
    # centre placed from C_h on the (dived) secant line
    result, collision = model.solve(), model.collision()
    x = result.C_h
    y = collision.bonnet_height + result.C_h * collision.tan_alpha  # the head centre, eq 7
    canvas = Canvas()
    (cx, cy) = canvas.xy(x, y)[0]
    radius = path.pedestrian.head_radius * canvas.per_metre
    blue = np.array([int(CURRENT[i : i + 2], 16) for i in (1, 3, 5)])
    ring = [
        pixels[round(cy + radius * np.sin(a) - 2 * SCALE * np.sin(a)),
               round(cx + radius * np.cos(a) - 2 * SCALE * np.cos(a))]
        for a in np.linspace(0, 2 * np.pi, 12, endpoint=False)
    ]  # fmt: skip
    assert all(np.abs(p - blue).max() < 40 for p in ring)


def test_each_plots_toolbar_saves_it_through_the_export_with_its_keys():
    """Bokeh's own save tool drew a plot with its own key only (the keys are shared among
    the plots): each plot's toolbar Save is the export's PNG save of that plot."""
    plots = CurvePlots().figures.values()
    figures = dict(zip(FIGURES, [figure(), *plots], strict=True))  # the side view has no tools
    export = FigureExport(figures)
    for name, fig in list(figures.items())[1:]:
        assert not any(isinstance(tool, SaveTool) for tool in fig.toolbar.tools), name
        saves = [tool for tool in fig.toolbar.tools if tool.name == TOOLBAR_SAVE]
        assert len(saves) == 1 and isinstance(saves[0], CustomAction), name
        callback = saves[0].callback
        assert callback.code == EXPORT_JS
        assert callback.args["figures"] == {name: fig}
        assert callback.args["chosen"] == name and callback.args["format"] == "png"
        assert callback.args["choice"] is export.choice  # its tags name the inputs
        assert set(callback.args["saved_keys"]) == {PIN_KEY, SAVED_KEY}
