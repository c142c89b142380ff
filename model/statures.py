"""The test-protocol statures table: head contact time and wrap-around distance at 40 km/h.

Pedestrian-protection protocols for deployable bonnets ask, for a 6-year-old child, a 5th
percentile female, a 50th percentile male and a 95th percentile male struck at 40 km/h, for
the head contact time and wrap-around distance (WAD) and for the least-squares line of head
contact time against WAD. `statures_table` gives them from this model, for any car; the
figures are the single-segment model's, not a human-body model's (docs/drivers.md, "The
statures table", says how far they lie from measured ones, and why).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .batch import solve_batch
from .impact_model import ImpactModel

KMH_PER_MS = 3.6
"""km/h in one m/s."""
PROTOCOL_SPEED = 40.0 / KMH_PER_MS
"""The protocols' impact speed: 40 km/h [m/s]."""
STATURES = (
    ("6-year-old child", 1.143, 23.4),
    ("5th percentile female", 1.501, 49.0),
    ("50th percentile male", 1.753, 78.2),
    ("95th percentile male", 1.880, 101.2),
)
"""(name, standing height [m], mass [kg]) of the four sizes: the anthropometry of the
Hybrid III dummy family that defines them (NHTSA's Hybrid III data sheets for the child,
the small female and the mid-size male; Mertz, Irwin and Melvin 1989 for the large male),
converted from inches and pounds (docs/drivers.md, "The statures table")."""
MEASURED_T_HC = (0.135, 0.141)
"""Head contact times [s] of the full-scale tests MODEL_NOTE cites."""
MEASURED_WAD = 2.2
"""Wrap-around distance [m] of the full-scale tests MODEL_NOTE cites."""
COMPARED_STATURE = "50th percentile male"
"""The stature whose figures `compared_with_tests` sets beside the tests'."""
MODEL_CLAIM = "These are the single-segment rigid-body model's figures, not a human-body model's."
"""The first sentence of MODEL_NOTE: what the figures are."""
MEASURED_GAP = (
    "Full-scale tests (post-mortem human subjects, a generic saloon front, 40 km/h; IRCOBI "
    "2015, paper IRC-15-49, read from a summary) gave head contact about "
    f"{1000 * MEASURED_T_HC[0]:.0f}-{1000 * MEASURED_T_HC[1]:.0f} ms after the leg contact "
    f"and a WAD of about {MEASURED_WAD:g} m. This model's head strike comes later and nearer "
    "the front: it gives the primary impact no time and does not wrap the legs round the front."
)
"""The rest of MODEL_NOTE: the measured figures and why the model's differ."""
MODEL_NOTE = f"{MODEL_CLAIM} {MEASURED_GAP}"
"""The plain statement every statures output carries (with `compared_with_tests`)."""
ROW_OUTPUTS = ("t_hc", "wrap_distance", "C_h", "V_t", "theta_deg")
"""The numeric outputs of each row, besides the stature's height and mass."""


@dataclass(frozen=True)
class StatureFit:
    """The least-squares line t_hc = slope · WAD + intercept over the statures with head
    contact: slope [s/m], intercept [s], coefficient of determination r2 [1]; NaN when fewer
    than two statures (or no two distinct WADs) have head contact."""

    slope: float
    intercept: float
    r2: float


@dataclass(frozen=True)
class StaturesTable:
    """One row per stature (dicts: 'stature', 'pedestrian_height' [m], 'pedestrian_mass'
    [kg], the ROW_OUTPUTS in SI units, 'region', 'status', 'head_contact'), the line fit,
    the impact speed [m/s], a sentence per stature without head contact, `comparison` (the
    sentence of `compared_with_tests`) and `note`."""

    impact_speed: float
    rows: list[dict]
    fit: StatureFit
    warnings: list[str] = field(default_factory=list)
    comparison: str = ""

    @property
    def note(self) -> str:
        """MODEL_NOTE followed by the `comparison`."""
        return MODEL_NOTE + self.comparison

    def to_dict(self) -> dict:
        """{'impact_speed', 'rows', 'fit': {'slope', 'intercept', 'r2'}, 'warnings', 'note'}."""
        fit = {"slope": self.fit.slope, "intercept": self.fit.intercept, "r2": self.fit.r2}
        return {
            "impact_speed": self.impact_speed,
            "rows": self.rows,
            "fit": fit,
            "warnings": self.warnings,
            "note": self.note,
        }


def compared_with_tests(rows: list[dict], impact_speed: float) -> str:
    """How far the COMPARED_STATURE's figures in `rows` lie from the full-scale tests'
    (MEASURED_T_HC, MEASURED_WAD), in one sentence; "" without its head contact, or when the
    statures are struck at another speed than the tests' PROTOCOL_SPEED [m/s]."""
    row = next(row for row in rows if row["stature"] == COMPARED_STATURE)
    if not row["head_contact"] or not math.isclose(impact_speed, PROTOCOL_SPEED):
        return ""
    t_hc, wrap = row["t_hc"], row["wrap_distance"]
    low, high = (1000 * (t_hc - measured) for measured in MEASURED_T_HC)
    if low > 0 and high > 0:
        timing = f"{high:.0f}-{low:.0f} ms later"
    elif low < 0 and high < 0:
        timing = f"{-low:.0f}-{-high:.0f} ms earlier"
    else:
        timing = "within the tests' times"
    reach = MEASURED_WAD - wrap
    distance = f"{abs(reach):.2f} m {'shorter' if reach > 0 else 'longer'}"
    return (
        f" Here the {COMPARED_STATURE}'s head contact at {1000 * t_hc:.0f} ms and WAD of "
        f"{wrap:.2f} m are {timing} and {distance} than the tests'."
    )


def line_fit(x, y) -> StatureFit:
    """Least squares y = slope · x + intercept and its r² = 1 − SS_res / SS_tot; NaN for
    fewer than two points or x all equal (r² is 1 when y is constant and fitted exactly)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    dx = x - x.mean() if x.size else x
    if x.size < 2 or not np.any(dx != 0):
        return StatureFit(math.nan, math.nan, math.nan)
    slope = float(np.dot(dx, y - y.mean()) / np.dot(dx, dx))
    intercept = float(y.mean() - slope * x.mean())
    residual = float(np.sum((y - (slope * x + intercept)) ** 2))
    total = float(np.sum((y - y.mean()) ** 2))
    return StatureFit(slope, intercept, 1.0 - residual / total if total > 0 else 1.0)


def statures_table(inputs: dict, impact_speed: float = PROTOCOL_SPEED) -> StaturesTable:
    """The four statures (STATURES) struck at `impact_speed` [m/s] by the car of `inputs`
    (every ImpactModel input, as `ImpactModel.inputs()` gives them; their height and mass
    are replaced by each stature's), one vectorised batch; the line of t_hc against WAD
    over the statures with head contact."""
    model = ImpactModel(**{**inputs, "impact_speed": impact_speed})  # checks every input
    inputs = model.inputs()
    names, heights, masses = (list(column) for column in zip(*STATURES, strict=True))
    batch = solve_batch(
        **{**inputs, "pedestrian_height": np.array(heights), "pedestrian_mass": np.array(masses)}
    )
    rows, warnings = [], []
    for i, name in enumerate(names):
        row = {"stature": name, "pedestrian_height": heights[i], "pedestrian_mass": masses[i]}
        row |= {output: float(batch[output][i]) for output in ROW_OUTPUTS}
        row |= {
            "region": str(batch["region"][i]),
            "status": str(batch["status"][i]),
            "head_contact": bool(batch["head_contact"][i]),
        }
        rows.append(row)
        if not row["head_contact"]:
            single = ImpactModel(
                **{**inputs, "pedestrian_height": heights[i], "pedestrian_mass": masses[i]}
            ).solve()
            why = f" {single.warnings[0]}" if single.warnings else ""
            warnings.append(f"No head contact for the {name}, left out of the fit.{why}")
    contact = [row for row in rows if row["head_contact"]]
    fit = line_fit([r["wrap_distance"] for r in contact], [r["t_hc"] for r in contact])
    if len(contact) < 2:
        warnings.append("Fewer than two statures have head contact: no line is fitted.")
    return StaturesTable(
        impact_speed=float(impact_speed),
        rows=rows,
        fit=fit,
        warnings=warnings,
        comparison=compared_with_tests(rows, impact_speed),
    )
