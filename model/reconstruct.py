"""Impact speed from where the head struck the car, with the spread of unknown inputs.

Method (a Monte Carlo posterior with a uniform prior in speed):

1. Draw n input sets from `InputDistributions` (model/uncertainty.py) and evaluate each on a
   grid of impact speeds (default 1–30 m/s, every 0.25 m/s): one curve per input set.
2. Each piece of evidence keeps, in every grid cell of every curve, the sub-interval of
   speeds consistent with it: for a measured output (wrap-around distance, eq 8, or C_h,
   eq 7) with a uniform measurement error ± tolerance, where the curve, interpolated
   linearly in the cell, lies within value ± tolerance. Several pieces intersect.
3. With a uniform prior in speed and the input sets as draws of their prior, the posterior
   of the speed is the pool of all these intervals, each uniform with weight its length:
   the median and the 5–95 % interval are its quantiles; `consistent_fraction` is the share
   of input sets with any consistent speed.

A new kind of evidence only needs `cell_fractions(outputs)`; `Condition` is the yes/no kind,
applied per input set and grid speed to any output of `solve_batch`, e.g. the region of the
car struck: ``Condition("head on the windscreen", lambda out: out["region"] == "windscreen")``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field

import numpy as np

from .impact_model import check_speeds
from .profile import REGIONS
from .solution import OUTPUT_UNITS, PER_SPEED
from .uncertainty import DEFAULT_SAMPLES, InputDistributions, sample_outputs

SPEED_RANGE = (1.0, 30.0)
"""Impact speeds searched by default [m/s] (the uniform prior's support)."""
SPEED_STEP = 0.25
"""Grid spacing of the searched speeds [m/s]; curves are interpolated linearly between."""
DEFAULT_TOLERANCE = 0.05
"""Measurement tolerance of a distance, ± [m]."""
LEVEL = 0.90
"""Probability of the reported interval (5–95 %)."""
MIN_CONSISTENT = 50
"""Fewer consistent input sets than this (and than drawn) warns that the interval is rough."""
MAX_SAMPLES = 100_000
"""Most input sets the command line accepts."""
PEDESTRIAN_INPUTS = (
    "pedestrian_height",
    "pedestrian_mass",
    "cg_ratio",
    "gyration_ratio",
    "half_width",
    "half_depth",
    "head_radius",
)
"""Inputs the command line takes as known (not drawn) when given."""
MEASURABLE = tuple(name for name in PER_SPEED if name != "body_penetration")
"""Outputs that can be evidence: those `sample_outputs` gives."""
EVIDENCE_LABELS = {"wrap_distance": "wrap-around distance", "C_h": "head-contact distance C_h"}


@dataclass(frozen=True)
class Measured:
    """Evidence: an output (a name of PER_SPEED but `body_penetration`, which no one
    measures) measured as value ± tolerance, in the output's unit (OUTPUT_UNITS), the
    error uniform within the tolerance."""

    output: str
    value: float
    tolerance: float = DEFAULT_TOLERANCE

    def __post_init__(self):
        if self.output not in MEASURABLE:
            raise ValueError(f"unknown output {self.output!r}: one of {', '.join(MEASURABLE)}")
        if not math.isfinite(self.value):
            raise ValueError(f"{self.output} must be a finite number, not {self.value!r}")
        if not (math.isfinite(self.tolerance) and self.tolerance > 0):
            raise ValueError(
                f"the tolerance of {self.output} must be a finite number > 0, "
                f"not {self.tolerance!r}"
            )

    def describe(self) -> str:
        label = EVIDENCE_LABELS.get(self.output, self.output)
        unit = OUTPUT_UNITS[self.output]
        return f"{label} {self.value:.3g} ± {self.tolerance:.2g} {unit}"

    def cell_fractions(self, outputs: dict[str, np.ndarray]):
        """(low, high): per curve and grid cell, the consistent part of the cell as fractions
        0–1 of its width, the curve interpolated linearly; low ≥ high where there is none."""
        values = outputs[self.output]
        start, rise = values[:, :-1], np.diff(values, axis=1)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # ±inf clip to 0, 1
            a = (self.value - self.tolerance - start) / rise
            b = (self.value + self.tolerance - start) / rise
        inside = np.abs(start - self.value) <= self.tolerance  # a flat cell: all or nothing
        low = np.where(rise == 0, np.where(inside, 0.0, 1.0), np.minimum(a, b))
        high = np.where(rise == 0, np.where(inside, 1.0, 0.0), np.maximum(a, b))
        valid = np.isfinite(rise)  # NaN: no head contact at an end of the cell
        return np.where(valid, np.clip(low, 0, 1), 1.0), np.where(valid, np.clip(high, 0, 1), 0.0)


@dataclass(frozen=True)
class Condition:
    """Evidence: a yes/no condition on the outputs, `holds(outputs)` → a boolean array of
    shape (input sets, grid speeds); a grid cell counts where it holds at both ends."""

    description: str
    holds: Callable[[dict[str, np.ndarray]], np.ndarray]

    def describe(self) -> str:
        return self.description

    def cell_fractions(self, outputs: dict[str, np.ndarray]):
        """(low, high) as Measured.cell_fractions: the whole cell or none of it."""
        mask = np.asarray(self.holds(outputs), bool)
        both = mask[:, :-1] & mask[:, 1:]
        return np.where(both, 0.0, 1.0), np.where(both, 1.0, 0.0)


@dataclass(frozen=True)
class Reconstruction:
    """The impact speed consistent with the evidence [m/s].

    speed_median, speed_low, speed_high: the posterior median and 5–95 % interval (NaN when
    no input set fits); consistent_fraction: share of the input sets with any consistent
    speed; warnings: plain sentences; evidence: what was used, in words; samples and
    consistent_samples: input sets drawn and fitting; speed_range: the speeds searched.
    """

    speed_median: float
    speed_low: float
    speed_high: float
    consistent_fraction: float
    consistent_samples: int
    samples: int
    evidence: list[str]
    speed_range: tuple[float, float]
    level: float = LEVEL
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        """Plain dict (NaN stays NaN; `to_json_value` turns it into None)."""
        return asdict(self)


def speed_grid(speed_range=SPEED_RANGE, step: float = SPEED_STEP) -> np.ndarray:
    """Speeds from low to high inclusive, about `step` apart [m/s]; ValueError unless
    low < high, both within the bounds of the `impact_speed` input (`check_speeds`)."""
    low, high = check_speeds(speed_range)
    if not low < high:
        raise ValueError(f"the speed range must go from low to high, not {low:g} to {high:g}")
    return np.linspace(low, high, max(2, math.ceil((high - low) / step - 1e-9) + 1))


def consistent_intervals(outputs: dict[str, np.ndarray], speeds: np.ndarray, evidence):
    """(start, stop) [m/s] per curve and grid cell: the speeds consistent with every piece
    of evidence; stop == start where there are none."""
    low = np.zeros((outputs["head_contact"].shape[0], speeds.size - 1))
    high = np.ones_like(low)
    for item in evidence:
        a, b = item.cell_fractions(outputs)
        low, high = np.maximum(low, a), np.minimum(high, b)
    width = np.diff(speeds)
    start = speeds[:-1] + low * width
    return start, np.maximum(start, speeds[:-1] + high * width)


def pooled_quantiles(start: np.ndarray, stop: np.ndarray, levels) -> np.ndarray:
    """Quantiles [m/s] of the pool of uniform intervals [start, stop], each weighted by its
    length (the posterior under a uniform prior); NaN when there is none."""
    keep = stop > start
    if not keep.any():
        return np.full(len(levels), np.nan)
    ends = np.concatenate([start[keep], stop[keep]])
    steps = np.concatenate([np.ones(keep.sum()), -np.ones(keep.sum())])
    order = np.argsort(ends, kind="stable")
    ends, density = ends[order], np.cumsum(steps[order])
    cdf = np.concatenate([[0.0], np.cumsum(density[:-1] * np.diff(ends))])
    return np.interp(np.asarray(levels) * cdf[-1], cdf, ends)


def _impossible(evidence, outputs, speeds) -> str:
    """The sentence saying that no input set fits, with the range each measure spans."""
    spans = []
    for item in evidence:
        if isinstance(item, Measured):
            values = outputs[item.output]
            if np.isfinite(values).any():
                label = EVIDENCE_LABELS.get(item.output, item.output)
                unit = OUTPUT_UNITS[item.output]
                spans.append(
                    f"{label} spans {np.nanmin(values):.3g} to {np.nanmax(values):.3g} {unit}"
                )
    given = "; ".join(item.describe() for item in evidence)
    sentence = (
        f"No sampled pedestrian and car fits the evidence ({given}) at any impact speed from "
        f"{speeds[0]:g} to {speeds[-1]:g} m/s"
    )
    if spans:
        sentence += f": there the model's {' and its '.join(spans)}"
    return sentence + ". No speed is reported."


def _warnings(evidence, outputs, speeds, start, stop) -> list[str]:
    """Plain sentences on what limits the answer."""
    fits = stop > start
    count = int(fits.any(axis=1).sum())
    if count == 0:
        return [_impossible(evidence, outputs, speeds)]
    sentences = []
    if count < min(MIN_CONSISTENT, fits.shape[0]):
        sentences.append(
            f"Only {count} of {fits.shape[0]} sampled pedestrians and cars fit the evidence: "
            "the interval is rough and rests on unusual inputs."
        )
    if fits[:, -1].any():
        sentences.append(
            f"Speeds up to the top of the searched range ({speeds[-1]:g} m/s) fit the "
            "evidence: the upper end of the interval is set by that range, not by the evidence."
        )
    if fits[:, 0].any():
        sentences.append(
            f"Speeds down to the bottom of the searched range ({speeds[0]:g} m/s) fit the "
            "evidence: the lower end of the interval is set by that range, not by the evidence."
        )
    return sentences


def _check_evidence(evidence) -> None:
    if not evidence:
        raise ValueError("give at least one piece of evidence (a wrap-around distance or C_h)")


def reconstruct_from(
    outputs: dict[str, np.ndarray], speeds: np.ndarray, evidence
) -> Reconstruction:
    """The reconstruction from sampled curves already evaluated (`sample_outputs` on the
    grid `speeds`): lets many pieces of evidence share one Monte Carlo."""
    _check_evidence(evidence)
    start, stop = consistent_intervals(outputs, speeds, evidence)
    median, low, high = pooled_quantiles(start, stop, (0.5, (1 - LEVEL) / 2, (1 + LEVEL) / 2))
    fits = (stop > start).any(axis=1)
    return Reconstruction(
        speed_median=float(median),
        speed_low=float(low),
        speed_high=float(high),
        consistent_fraction=float(fits.mean()),
        consistent_samples=int(fits.sum()),
        samples=int(fits.size),
        evidence=[item.describe() for item in evidence],
        speed_range=(float(speeds[0]), float(speeds[-1])),
        warnings=_warnings(evidence, outputs, speeds, start, stop),
    )


def measured_evidence(
    wrap_distance: float | None = None,
    C_h: float | None = None,
    wrap_tolerance: float = DEFAULT_TOLERANCE,
    C_h_tolerance: float = DEFAULT_TOLERANCE,
) -> list[Measured]:
    """The Measured evidence of a wrap-around distance and/or C_h [m]."""
    evidence = []
    if wrap_distance is not None:
        if not wrap_distance > 0:
            raise ValueError(f"the wrap-around distance must be > 0 m, not {wrap_distance!r}")
        evidence.append(Measured("wrap_distance", wrap_distance, wrap_tolerance))
    if C_h is not None:
        evidence.append(Measured("C_h", C_h, C_h_tolerance))
    return evidence


def region_evidence(region: str, nominal_inputs: dict | None) -> Condition:
    """Evidence that the head struck `region` of the car profile in `nominal_inputs`."""
    if region not in REGIONS:
        raise ValueError(f"region must be one of {', '.join(REGIONS)}, not {region!r}")
    if not nominal_inputs or nominal_inputs.get("profile") is None:
        raise ValueError("a struck region needs a car profile (the secant line has no regions)")
    return Condition(f"head struck the {region}", lambda outputs: outputs["region"] == region)


def gather_evidence(
    wrap_distance: float | None = None,
    C_h: float | None = None,
    wrap_tolerance: float = DEFAULT_TOLERANCE,
    C_h_tolerance: float = DEFAULT_TOLERANCE,
    region: str | None = None,
    evidence: Sequence[Measured | Condition] = (),
    nominal_inputs: dict | None = None,
) -> list[Measured | Condition]:
    """Every piece of evidence `reconstruct` takes, as one list; ValueError if there is none."""
    items = [*measured_evidence(wrap_distance, C_h, wrap_tolerance, C_h_tolerance), *evidence]
    if region is not None:
        items.append(region_evidence(region, nominal_inputs))
    _check_evidence(items)
    return items


def speed_density(outputs: dict[str, np.ndarray], speeds: np.ndarray, evidence) -> np.ndarray:
    """The posterior density of the impact speed [1/(m/s)] in each cell of the grid `speeds`
    (the pool `pooled_quantiles` takes quantiles of, binned by cell): integrates to 1, or all
    zero when no input set fits."""
    start, stop = consistent_intervals(outputs, speeds, evidence)
    mass = (stop - start).sum(axis=0)
    total = mass.sum()
    return mass / total / np.diff(speeds) if total > 0 else np.zeros_like(mass)


def reconstruct(
    wrap_distance: float | None = None,
    C_h: float | None = None,
    *,
    wrap_tolerance: float = DEFAULT_TOLERANCE,
    C_h_tolerance: float = DEFAULT_TOLERANCE,
    region: str | None = None,
    evidence: Sequence[Measured | Condition] = (),
    nominal_inputs: dict | None = None,
    distributions: InputDistributions | None = None,
    n: int = DEFAULT_SAMPLES,
    seed: int = 0,
    speed_range=SPEED_RANGE,
) -> Reconstruction:
    """The impact speed [m/s] consistent with a measured wrap-around distance (eq 8) and/or
    head-contact distance C_h (eq 7) [m], each ± its tolerance [m], and/or the struck
    `region` of a car profile (one of model.profile.REGIONS), plus any further `evidence`,
    over n input sets drawn around `nominal_inputs` (ImpactModel names) from `distributions`
    (default: an unknown adult, InputDistributions) with `seed`, and a uniform prior over
    `speed_range` [m/s]. See the module docstring for the method."""
    items = gather_evidence(
        wrap_distance, C_h, wrap_tolerance, C_h_tolerance, region, evidence, nominal_inputs
    )
    speeds = speed_grid(speed_range)
    outputs = sample_outputs(nominal_inputs, speeds, n=n, seed=seed, distributions=distributions)
    return reconstruct_from(outputs, speeds, items)
