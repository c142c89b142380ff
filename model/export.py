"""Text exports of results: CSV with a header naming units and inputs, and JSON-safe dicts."""

from __future__ import annotations

import csv
import io
import math
import re
from importlib.metadata import PackageNotFoundError, version

import numpy as np

from .impact_model import INPUT_UNITS
from .profile import CarProfile
from .solution import OUTPUT_UNITS, PER_SPEED, ImpactCurves

CURVE_COLUMNS = ("impact_speed", *PER_SPEED, "status", "region")

_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029]")
_FORMULA = re.compile(r"(^|[,;])(\s*)(?=[=+\-@])")


def csv_safe(text) -> str:
    """Text as written into a CSV cell or '#' line: control characters (line breaks, tabs,
    carriage returns) become spaces, and a spreadsheet formula is neutralised by a single
    quote before a leading =, +, - or @, at the start and after any comma or semicolon
    (OWASP's CSV-injection guidance). Every CSV writer passes its text through this."""
    return _FORMULA.sub(r"\1\2'", _CONTROL.sub(" ", str(text)))


def package_version() -> str:
    try:
        return version("pedimpact")
    except PackageNotFoundError:  # running from a source tree that is not installed
        return "unknown"


def describe_inputs(inputs: dict) -> str:
    """'name=value unit' for every input, None shown as 'auto' (scaled with height)."""
    parts = []
    profile = inputs.get("profile")
    for name, value in inputs.items():
        if profile is not None and name in ("bonnet_height", "bonnet_angle"):
            continue  # the profile sets them
        if name == "profile":
            value = "secant line" if profile is None else profile.name
        shown = "auto" if value is None else f"{value:g}" if isinstance(value, float) else value
        unit = INPUT_UNITS.get(name, "")
        parts.append(f"{name}={shown}" + (f" {unit}" if unit and value is not None else ""))
    return ", ".join(parts)


def curves_to_csv(curves: ImpactCurves, inputs: dict) -> str:
    """The curves as CSV: '#' lines with the source, inputs and warnings, then one column
    per output named with its unit; empty cells where there is no head contact."""
    after_dive = (
        f"after dive: bonnet_height={curves.bonnet_height:.4f} m, "
        f"bonnet_angle={curves.bonnet_angle:.3f} deg, h={curves.h:.4f} m"
    )
    return _table_csv(
        [f"inputs: {describe_inputs(inputs)}", after_dive],
        curves.warnings,
        {_column_name(name): getattr(curves, name) for name in CURVE_COLUMNS},
    )


def sweep_to_csv(swept, inputs: dict) -> str:
    """A sweep (model.sweep.Sweep) as CSV, like `curves_to_csv`: the swept input's column
    first, then each output with its unit, the car front after the dive last; `inputs` are
    the held ones."""
    held = {name: value for name, value in inputs.items() if name != swept.over}
    columns = {f"{swept.over} [{INPUT_UNITS[swept.over]}]": swept.values}
    for name in (*CURVE_COLUMNS, "bonnet_height", "bonnet_angle", "h"):
        columns[_column_name(name)] = getattr(swept, name)
    return _table_csv(
        [f"inputs held: {describe_inputs(held)}", f"swept: {swept.over}"], swept.warnings, columns
    )


def sensitivity_to_csv(ranked, inputs: dict) -> str:
    """A ranked sensitivity (model.sensitivity.Sensitivity) as CSV: one row per input in rank
    order, its current value and span's ends in its unit, the output there and the change in
    the output's unit, and the elasticity."""
    unit = OUTPUT_UNITS[ranked.output]
    rows = ranked.rows
    columns = {
        "input": [row.input for row in rows],
        "input unit": [INPUT_UNITS[row.input] for row in rows],
        "value": [row.value for row in rows],
        "low_value": [row.low_value for row in rows],
        "high_value": [row.high_value for row in rows],
        f"output_at_low [{unit}]": [row.output_at_low for row in rows],
        f"output_at_high [{unit}]": [row.output_at_high for row in rows],
        f"change [{unit}]": [row.change for row in rows],
        "elasticity [1]": [row.elasticity for row in rows],
    }
    now = f"{ranked.output} = {_cell(ranked.value) or 'none (no head contact)'} {unit} now"
    comments = [f"inputs: {describe_inputs(inputs)}", f"sensitivity of {ranked.output}: {now}"]
    return _table_csv(comments, [], columns)


def statures_to_csv(table, inputs: dict) -> str:
    """A statures table (model.statures.StaturesTable) as CSV: one row per stature in SI
    units; the inputs held (`inputs` but the statures' own), the fit and the model's note in
    the '#' lines."""
    names = list(table.rows[0])
    columns = {
        _column_name(name) if name not in ("pedestrian_height", "pedestrian_mass") else
        f"{name} [{INPUT_UNITS[name]}]": [row[name] for row in table.rows]
        for name in names
    }  # fmt: skip
    fit = table.fit
    held = {k: v for k, v in inputs.items() if k not in (*names, "impact_speed")}
    comments = [
        f"inputs: {describe_inputs(held)}",
        f"impact_speed={table.impact_speed:.6g} m/s",
        f"fit: t_hc = {_cell(fit.slope)} s/m * wrap_distance + {_cell(fit.intercept)} s; "
        f"r2 = {_cell(fit.r2)}",
        f"note: {table.note}",
    ]
    return _table_csv(comments, table.warnings, columns)


def _column_name(name: str) -> str:
    return f"{name} [{OUTPUT_UNITS[name]}]" if name in OUTPUT_UNITS else name


def _table_csv(comments: list[str], warnings: list[str], columns: dict) -> str:
    """'#' lines (the source, `comments`, the warnings), a header of the column names and
    one row per index of the column arrays; every text through `csv_safe`."""
    out = io.StringIO()
    out.write(f"# pedimpact {package_version()}: single-segment rigid-body pedestrian-car model\n")
    for line in comments:
        out.write(f"# {csv_safe(line)}\n")
    for sentence in warnings:
        out.write(f"# warning: {csv_safe(sentence)}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow([csv_safe(name) for name in columns])
    for row in zip(*columns.values(), strict=True):
        writer.writerow([_cell(value) for value in row])
    return out.getvalue()


def _cell(value) -> str:
    if isinstance(value, float | np.floating):
        return "" if math.isnan(value) else f"{value:.10g}"
    return csv_safe(value)


def to_json_value(value):
    """A JSON-safe version of an output: NaN → None, numpy → Python."""
    if isinstance(value, np.ndarray):
        return [to_json_value(v) for v in value.tolist()]
    if isinstance(value, CarProfile):
        return value.to_dict()
    if isinstance(value, list | tuple):
        return [to_json_value(v) for v in value]
    if isinstance(value, dict):
        return {k: to_json_value(v) for k, v in value.items()}
    if isinstance(value, float | np.floating):
        return None if math.isnan(value) else float(value)
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.str_):
        return str(value)
    return value
