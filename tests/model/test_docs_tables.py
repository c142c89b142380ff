"""The tables in docs/ made by a script are current: remade now, every row is in the page."""

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_the_penetration_table_is_current():
    """docs/model.md's body-penetration table is what docs/penetration_table.py prints."""
    spec = importlib.util.spec_from_file_location(
        "penetration_table", ROOT / "docs" / "penetration_table.py"
    )
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    page = (ROOT / "docs" / "model.md").read_text(encoding="utf-8").splitlines()
    stale = [row for row in script.rows() if row not in page]
    assert not stale, "docs/model.md is out of date; rerun docs/penetration_table.py"
