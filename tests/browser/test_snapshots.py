"""Headless-rendered snapshots of each plot and of the animation, against baselines.

Rendering is made deterministic: canvas backend, fixed viewport, device scale factor 1,
toolbars removed, mouse away from the plots, system fonts only. A PNG differs when more
than MAX_SHARE of its pixels differ by more than THRESHOLD in some channel; on a mismatch
the actual image and a diff image are written next to the baseline. Refresh the baselines
deliberately with `make snapshots` (pytest --update-snapshots).
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from dashboard.plots import spread_columns

SNAPSHOTS = Path(__file__).resolve().parents[1] / "snapshots"
THRESHOLD = 48
MAX_SHARE = 0.005
STATES = {
    "default": "",
    "braked-front": "?orientation=front&braking=7.85",
    "hatchback-profile": "?car=Small+hatchback&impact_speed=12",
    "bands": "?bands=true",
    "presenting": "?present=true",
    "presenting-profile": "?present=true&car=Small+hatchback&impact_speed=12",
}
PLOTS = ("plot-C_h", "plot-t_hc", "plot-V_t_ratio", "plot-wrap")
ANIMATION_FRAMES = (0, 60, 120)

JS_BANDS_LEGEND_SHOWN = """
() => {
  for (const doc of Bokeh.documents)
    for (const model of doc._all_models.values())
      if (model.type === 'Legend' && model.visible &&
          model.items.some((item) => item.visible && String(item.label?.value).startsWith('5–95')))
        return true
  return false
}
"""
JS_PREPARE = """
() => {
  for (const doc of Bokeh.documents)
    for (const model of doc._all_models.values())
      if (model.type === 'Figure') model.toolbar_location = null
}
"""
JS_RECT = """
(name) => {
  const walk = (view) => {
    if (view.model && view.model.name === name && view.el) return view.el.getBoundingClientRect()
    for (const child of view.child_views || []) { const r = walk(child); if (r) return r }
    return null
  }
  for (const root of Object.values(Bokeh.index)) { const r = walk(root); if (r) return r.toJSON() }
  return null
}
"""
JS_FRAME = "(i) => { window.__pedimpactModel('frame-slider').value = i }"


def compare(name: str, png: bytes, update: bool) -> None:
    baseline = SNAPSHOTS / f"{name}.png"
    actual = Image.open(io.BytesIO(png)).convert("RGB")
    if update:
        SNAPSHOTS.mkdir(exist_ok=True)
        actual.save(baseline)
        return
    assert baseline.exists(), f"no baseline {baseline.name}: run `make snapshots` once"
    expected = Image.open(baseline).convert("RGB")
    mismatch = expected.size != actual.size
    share = 1.0
    if not mismatch:
        delta = np.abs(np.asarray(expected, int) - np.asarray(actual, int)).max(axis=2)
        share = float((delta > THRESHOLD).mean())
        mismatch = share > MAX_SHARE
    if mismatch:
        actual.save(SNAPSHOTS / f"{name}.actual.png")
        if expected.size == actual.size:
            Image.fromarray(np.where(delta > THRESHOLD, 255, 0).astype(np.uint8)).save(
                SNAPSHOTS / f"{name}.diff.png"
            )
        pytest.fail(
            f"{name}: {share:.2%} of pixels differ (sizes {expected.size} vs {actual.size}); "
            f"see {name}.actual.png and {name}.diff.png in tests/snapshots"
        )


def compare_data(name: str, data: dict, update: bool) -> None:
    """Numeric snapshot of the plotted data, compared with a tolerance."""
    path = SNAPSHOTS / f"{name}.json"
    if update:
        path.write_text(json.dumps(data, indent=1) + "\n")
        return
    assert path.exists(), f"no baseline {path.name}: run `make snapshots` once"
    expected = json.loads(path.read_text())
    assert expected.keys() == data.keys()
    for key, values in expected.items():
        want = np.array(values, dtype=float)
        got = np.array(data[key], dtype=float)
        assert want.shape == got.shape, key
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12, err_msg=key)


JS_HAS_MODEL = """
(name) => Bokeh.documents.some((doc) => [...doc._all_models.values()].some((m) => m.name === name))
"""


def element_png(page, name: str) -> bytes:
    rect = page.page.evaluate(JS_RECT, name)
    assert rect, f"no element for {name}"
    clip = {k: rect[k] for k in ("x", "y", "width", "height")}
    return page.page.screenshot(clip=clip, animations="disabled", caret="hide")


def as_numbers(values):
    return [np.nan if v is None else v for v in values]


@pytest.mark.parametrize("state", list(STATES))
def test_snapshots(dashboard, request, state):
    update = request.config.getoption("--update-snapshots")
    page = dashboard.open(STATES[state])
    if "bands=true" in STATES[state]:
        # sampled on the server's two shared workers, which a page closed by an earlier test
        # may still hold for one more step (seconds on a profile on a loaded machine)
        page.wait_for_rows("spread", "speed", timeout=120_000)
        page.page.wait_for_function(JS_BANDS_LEGEND_SHOWN)
    if "car=" in STATES[state]:
        # on a profile the body's penetration, and so the plots' hatching, comes from the
        # worker after the curves (dashboard/late_penetration.py); these cars have some
        page.wait_for_rows("inside-car", "x0", timeout=120_000)
    page.page.mouse.move(1, 1)
    page.page.evaluate(JS_PREPARE)
    page.settle()
    for plot in PLOTS:
        compare(f"{state}-{plot}", element_png(page, plot), update)
    curve, marker = page.source("curve"), page.source("marker")
    data = {f"curve.{k}": as_numbers(v) for k, v in curve.items()}
    data |= {f"marker.{k}": as_numbers(v) for k, v in marker.items()}
    # the bands' source is in the document once it has bands to draw (dashboard/layers.py)
    drawn = page.page.evaluate(JS_HAS_MODEL, "spread")
    spread = page.source("spread") if drawn else spread_columns(None, "m/s", "distance")
    data |= {f"spread.{k}": as_numbers(v) for k, v in spread.items()}
    for frame in ANIMATION_FRAMES:
        page.page.evaluate(JS_FRAME, frame)
        page.settle()
        compare(f"{state}-animation-{frame}", element_png(page, "animation"), update)
        head = page.source("head")
        data[f"frame{frame}.head"] = [head["x"][0], head["y"][0]]
        data[f"frame{frame}.body.xs"] = page.source("body")["xs"]
    compare_data(f"{state}-data", data, update)
