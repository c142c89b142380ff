"""dashboard/internals.py and the internals it guards, without a browser: each one missing is
noticed, said in the server's log, and the page falls back to public Panel."""

from __future__ import annotations

import logging
from pathlib import Path

import panel as pn
import pytest
from panel.theme import Bootstrap

from dashboard import design, internals, page


@pytest.fixture
def fresh_log(monkeypatch, caplog):
    """The server's log with nothing said yet (each fix is said once per process)."""
    monkeypatch.setattr(internals, "_said", set())
    monkeypatch.setattr(internals.log, "propagate", True)
    caplog.set_level(logging.WARNING, logger="pedimpact")
    return caplog


@pytest.mark.parametrize(
    ("value", "off"),
    [
        (None, set()),
        ("", set()),
        ("0", set()),
        ("1", set(internals.NAMES)),
        ("true", set(internals.NAMES)),
        (" YES ", set(internals.NAMES)),
        ("debounce", {"debounce"}),
        (" Lean_Design , two_step,", {"lean_design", "two_step"}),
    ],
)
def test_the_switch_turns_all_or_the_named_internals_off(monkeypatch, value, off):
    if value is None:
        monkeypatch.delenv(internals.SWITCH, raising=False)
    else:
        monkeypatch.setenv(internals.SWITCH, value)
    assert {name for name in internals.NAMES if not internals.allowed(name)} == off


def test_a_name_the_switch_does_not_know_is_said_and_turns_nothing_off(monkeypatch, fresh_log):
    monkeypatch.setenv(internals.SWITCH, "debounce,no_such_fix")
    assert internals.switched_off() == {"debounce"}
    internals.switched_off()
    assert fresh_log.text.count("names no internal 'no_such_fix'") == 1


def test_the_page_asks_only_for_names_the_switch_knows():
    with pytest.raises(ValueError, match="no internal named"):
        internals.allowed("debounce_typo")


def test_each_name_is_a_row_of_the_internals_table():
    table = (Path(__file__).parents[2] / "docs" / "architecture.md").read_text(encoding="utf-8")
    rows = [line for line in table.splitlines() if line.startswith("| ") and "`" in line]
    named = [name for name in internals.NAMES if any(f"| `{name}` |" in row for row in rows)]
    assert named == list(internals.NAMES)


def test_the_two_step_page_needs_panels_connected_map(monkeypatch):
    assert page.connected_marks() is pn.state._connected
    monkeypatch.delattr(type(pn.state), "_connected")
    assert page.connected_marks() is None  # SessionPage then builds within the request


def test_the_connected_mark_is_always_taken_back():
    marks, doc = {}, object()
    with pytest.raises(RuntimeError), page.applied_at_once(doc, marks):
        assert marks == {doc: True}
        raise RuntimeError
    assert marks == {}


def test_a_bootstrap_file_not_found_is_said_and_the_page_keeps_panels_design(
    monkeypatch, tmp_path, fresh_log
):
    monkeypatch.setattr(design, "BOOTSTRAP_FILE", tmp_path / "bootstrap.min.css")
    assert design.lean_reboot() is None
    assert "the lean Bootstrap design not installed" in fresh_log.text


def test_a_bootstrap_of_another_shape_is_said(monkeypatch, tmp_path, fresh_log):
    changed = tmp_path / "bootstrap.min.css"
    changed.write_text(".btn{color:red}", encoding="utf-8")
    monkeypatch.setattr(design, "BOOTSTRAP_FILE", changed)
    assert design.lean_reboot() is None
    assert "no Bootstrap reboot" in fresh_log.text


def test_a_panel_design_without_get_modifiers_is_said(monkeypatch, fresh_log):
    for cls in Bootstrap.__mro__:  # the class that defines it
        if "_get_modifiers" in vars(cls):
            monkeypatch.delattr(cls, "_get_modifiers")
    assert design.lean_reboot() is None
    assert "has no _get_modifiers" in fresh_log.text


def test_a_fix_is_said_once(fresh_log):
    internals.not_installed("a fix", "a reason")
    internals.not_installed("a fix", "a reason")
    assert fresh_log.text.count("a fix not installed (a reason)") == 1
