"""Renderers made only when first needed (dashboard/layers.py) reach an open page: absent from
its first view, then drawn, with their views, in every figure that shows them."""

from __future__ import annotations

import io

import numpy as np
from PIL import Image

from dashboard.style import PIN_COLOURS

from .test_snapshots import element_png

JS_DRAWN = """
(source) => {
  const figures = []
  for (const root of Object.values(Bokeh.index)) {
    const walk = (view) => {
      if (view.model && view.model.type === 'Figure') figures.push(view)
      for (const child of view.child_views || []) walk(child)
    }
    walk(root)
  }
  const drawn = {}
  for (const view of figures) {
    const renderers = view.model.renderers.filter((r) => r.data_source?.name === source)
    drawn[view.model.name] = renderers.filter((r) => view.renderer_views.get(r) != null).length
  }
  return drawn
}
"""
"""Per figure on the page (by name), how many renderers of the source named `source` it has
a view of (drawn by BokehJS)."""


def pin_pixels(page, name: str) -> int:
    """How many pixels of a figure's element are the first pin's colour."""
    image = np.asarray(Image.open(io.BytesIO(element_png(page, name))).convert("RGB"), int)
    colour = np.array([int(PIN_COLOURS[0][i : i + 2], 16) for i in (1, 3, 5)])
    return int((np.abs(image - colour).max(axis=2) < 40).sum())


def test_a_pin_and_the_bands_are_drawn_when_first_made(dashboard):
    page = dashboard.open()
    page.settle()
    assert not any(page.page.evaluate(JS_DRAWN, "pins").values()), "none in the first view"
    assert not any(page.page.evaluate(JS_DRAWN, "spread").values())
    before = pin_pixels(page, "plot-C_h")
    page.page.get_by_role("button", name="Pin curves", exact=True).click()
    page.wait_for_rows("pins", "label")
    page.settle()
    drawn = page.page.evaluate(JS_DRAWN, "pins")
    assert {name: drawn[name] for name in drawn if name.startswith("plot-")} == {
        name: 1 for name in ("plot-C_h", "plot-t_hc", "plot-V_t_ratio", "plot-wrap")
    }
    assert page.page.evaluate(JS_DRAWN, "pinned-heads")["animation"] == 2  # ring and number
    curve = page.source("curve")["C_h"]
    page.press("Bonnet angle (deg)", "End")  # the current curve off the pinned one
    page.wait_for_change("curve", "C_h", curve, timeout=30_000)
    page.settle()
    assert pin_pixels(page, "plot-C_h") > before + 50, "the dashed pin is painted"
    page.page.get_by_text("Bands: spread of real pedestrians", exact=True).click()
    page.wait_for_rows("spread", "speed", timeout=120_000)
    page.settle()
    drawn = page.page.evaluate(JS_DRAWN, "spread")
    assert all(drawn[name] == 2 for name in drawn if name.startswith("plot-")), drawn
    assert page.console_errors == []
