"""What keeps the page readable without colour and at WCAG 2.1 AA contrast
(docs/accessibility.md): contrasts computed with WCAG 2.1's own definitions of relative
luminance and contrast ratio, not with the colours' names."""

import re

import numpy as np
import panel as pn
import pytest

from dashboard.animation import region_lines
from dashboard.design import PROJECT_STYLE
from dashboard.plots import SPREADS
from dashboard.style import CURRENT, PIN_COLOURS, PIN_DASHES

WHITE, BLACK = "#FFFFFF", "#000000"
PLOT_BACKGROUND = WHITE  # dashboard/style.py, style_figure


def luminance(colour: str) -> float:
    """WCAG 2.1 relative luminance of an sRGB colour '#RRGGBB'."""
    channels = [int(colour[i : i + 2], 16) / 255 for i in (1, 3, 5)]
    linear = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in channels]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def contrast(first: str, second: str) -> float:
    """WCAG 2.1 contrast ratio, (L1 + 0.05) / (L2 + 0.05) with L1 the lighter."""
    high, low = sorted((luminance(first), luminance(second)), reverse=True)
    return (high + 0.05) / (low + 0.05)


def test_the_contrast_formula_at_its_limits():
    assert contrast(BLACK, WHITE) == pytest.approx(21.0)
    assert contrast("#777777", "#777777") == pytest.approx(1.0)
    assert contrast(WHITE, "#767676") == pytest.approx(4.54, abs=0.01)  # WCAG's grey on white


@pytest.mark.parametrize("colour", PIN_COLOURS)
def test_every_pin_line_has_3_to_1_on_the_plots_white(colour):
    assert contrast(colour, PLOT_BACKGROUND) >= 3.0


def test_pins_differ_by_dash_pattern_as_well_as_colour():
    patterns = [tuple(PIN_DASHES[colour]) for colour in PIN_COLOURS]
    assert len(set(patterns)) == len(patterns)
    assert all(len(pattern) >= 2 and len(pattern) % 2 == 0 for pattern in patterns)  # not solid
    assert CURRENT not in PIN_COLOURS  # the current curve: solid, in its own colour


def test_each_pins_line_is_drawn_in_its_own_dash_pattern(board):
    board.pin()
    board.model.braking = 7.85
    board.pin()
    data = board.plots.pins.data
    assert len(set(data["colour"])) == 2
    assert data["dash"] == [PIN_DASHES[colour] for colour in data["colour"]]


def primary_colours(css: str) -> dict[str, str]:
    return dict(re.findall(r"--(primary[a-z-]*):\s*(#[0-9A-Fa-f]{6})", css))


def test_the_primary_buttons_white_text_has_4_5_to_1():
    colours = primary_colours(PROJECT_STYLE)
    assert {"primary", "primary-hover", "primary-active"} <= set(colours)
    for name in ("primary", "primary-hover", "primary-active"):
        assert contrast(WHITE, colours[name]) >= 4.5, name


def test_the_two_bands_differ_by_pattern_not_only_by_shade():
    hatches = [hatch for *_, hatch, _label in SPREADS]
    assert len(set(hatches)) == len(hatches)


def test_the_struck_region_is_named_in_its_key_entry():
    points = np.array([[0.0, 0.3], [0.1, 0.7], [0.8, 0.8], [1.5, 1.2], [2.0, 1.4]])
    segments = ["bumper", "bonnet", "windscreen", "roof"]
    labels = region_lines(points, segments, struck="windscreen")["regions"]["label"]
    assert labels == ["bumper", "bonnet", "windscreen (struck)", "roof"]


def test_card_titles_are_level_two_headings_holding_the_title(board):
    page = board.page()
    board.deferred.fill_all()
    cards = page.sidebar[0].select(pn.Card)
    assert len(cards) >= 3
    for card in cards:
        assert card.header.object == f"<h2>{card.title}</h2>", card.title
