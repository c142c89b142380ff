"""Monte Carlo over the inputs a reconstructionist cannot know exactly.

Pedestrians vary, and a car is measured only to a tolerance. `InputDistributions` says how
each uncertain input is drawn (adult defaults below, each overridable or fixable);
`sample_inputs` draws n input sets, seeded and reproducible; `sample_outputs` evaluates them
over the values of one input, the axis (impact speed by default; any numeric input, like
`ImpactModel.sweep`), with the vectorised batch (model/batch.py); `bands` gives the
5/25/50/75/95 % quantiles of the outputs at each value, over the samples that have head
contact.

Each distributed input has its own random stream spawned from the seed, so changing one
distribution (say the braking range) leaves the draws of every other input unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from .anthropometry import BODY_MASS_INDEX, auto_body_size
from .batch import solve_batch
from .impact_model import ImpactModel, check_speeds
from .sweep import check_sweep, sweep

LEVELS = (0.05, 0.25, 0.5, 0.75, 0.95)
"""Quantile levels of the bands: the 5–95 % and 25–75 % bands and the median."""
BAND_OUTPUTS = ("C_h", "t_hc", "V_t_ratio", "wrap_distance")
"""Outputs `bands` summarises by default: the dashboard's four plots."""
BAND_SPEEDS = np.linspace(2.0, 25.0, 47)
"""Impact speeds of `bands` when none are given: 2–25 m/s in steps of 0.5 m/s."""
SPEED_AXIS = "impact_speed"
"""The default axis of `bands`: the outputs against impact speed."""
DEFAULT_SAMPLES = 2000
BODY_MASS_INDEX_BOUNDS = (15.0, 50.0)
"""Adult body-mass indices drawn [kg/m²]: below 15 is life-threatening underweight."""
CHUNK_ROWS = 100_000
"""Rows (sample × axis value) per call of solve_batch in `sample_outputs`: bounds the
memory."""


def _check_spread(name: str, value: float) -> None:
    if not (math.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be a finite number ≥ 0, not {value!r}")


def truncated_normal(rng, n, mean, sd: float, low, high) -> np.ndarray:
    """n draws (n a count, or an array shape) of N(mean, sd) restricted to [low, high] by
    inverse CDF (redrawn inside the bounds, not piled up at them); sd = 0 gives the mean
    (clipped). Arrays broadcast."""
    if sd == 0:
        shape = tuple(int(size) for size in np.atleast_1d(n))
        return np.clip(np.broadcast_to(mean, shape), low, high).astype(float)
    # imported here, not at the top: scipy.special takes ~0.15 s to import, and importing
    # this module (the dashboard and the CLI do) should not cost that before any sampling
    from scipy.special import ndtr, ndtri

    below, above = ndtr((low - mean) / sd), ndtr((high - mean) / sd)
    uniform = below + (above - below) * rng.random(n)
    return np.clip(mean + sd * ndtri(uniform), low, high)


@dataclass(frozen=True)
class Normal:
    """Normal(mean, sd) in the input's unit, restricted to the input's bounds."""

    mean: float
    sd: float

    def __post_init__(self):
        if not math.isfinite(self.mean):
            raise ValueError(f"Normal mean must be finite, not {self.mean!r}")
        _check_spread("Normal sd", self.sd)

    def sample(self, rng, n, nominal, low, high) -> np.ndarray:
        """n values; `nominal` is unused (the mean replaces it)."""
        return truncated_normal(rng, n, self.mean, self.sd, low, high)


@dataclass(frozen=True)
class Uniform:
    """Uniform over [low, high] in the input's unit; the range must lie within its bounds."""

    low: float
    high: float

    def __post_init__(self):
        if not (math.isfinite(self.low) and math.isfinite(self.high) and self.low <= self.high):
            raise ValueError(f"Uniform needs finite low ≤ high, not {self.low!r}, {self.high!r}")

    def sample(self, rng, n, nominal, low, high) -> np.ndarray:
        """n values; ValueError if [self.low, self.high] leaves [low, high]."""
        if np.any(self.low < low) or np.any(self.high > high):
            raise ValueError(
                f"range {self.low:g} to {self.high:g} goes outside the model's bounds "
                f"{np.min(low):g} to {np.max(high):g}"
            )
        return rng.uniform(self.low, self.high, n)


@dataclass(frozen=True)
class Tolerance:
    """Uniform over the nominal value ± plus_minus (cut at the input's bounds)."""

    plus_minus: float

    def __post_init__(self):
        _check_spread("Tolerance plus_minus", self.plus_minus)

    def sample(self, rng, n, nominal, low, high) -> np.ndarray:
        """n values around `nominal` (a scalar or one value per row)."""
        lower = np.maximum(nominal - self.plus_minus, low)
        upper = np.minimum(nominal + self.plus_minus, high)
        return lower + (upper - lower) * rng.random(n)


@dataclass(frozen=True)
class Relative:
    """The nominal value times N(1, sd), restricted to the input's bounds."""

    sd: float

    def __post_init__(self):
        _check_spread("Relative sd", self.sd)

    def sample(self, rng, n, nominal, low, high) -> np.ndarray:
        """n values scaling `nominal` (a scalar or one value per row)."""
        return nominal * truncated_normal(rng, n, 1.0, self.sd, low / nominal, high / nominal)


@dataclass(frozen=True)
class InputDistributions:
    """How each uncertain input is drawn; None fixes it at its nominal value.

    Normal and Uniform replace the nominal value; Tolerance and Relative spread around it
    (the nominal of an auto-scaled size is its value at the drawn stature). Defaults, for an
    unknown adult and a car measured to a tolerance (round figures, not fitted to data):

    - pedestrian_height ~ N(1.70, 0.09) m: adults of both sexes, e.g. European surveys
      (NCD-RisC 2016) give men ≈ 1.76 ± 0.07 m, women ≈ 1.63 ± 0.065 m; one normal with
      the mixture's mean and standard deviation.
    - body_mass_index ~ N(25, 4) kg/m² (adult means of 24–27 kg/m², sd 4–5, NCD-RisC 2016),
      within BODY_MASS_INDEX_BOUNDS; mass = BMI · P_h² (it enters only as M_p / M_c).
    - cg_ratio ~ N(0.57, 0.01): the literature range 0.55–0.58 as ± 2 sd.
    - gyration_ratio ~ N(0.227, 0.01): the paper's value, ≈ ± 4 %.
    - half_width, half_depth × N(1, 0.08): spread of hip breadth and body depth at a given
      stature, a coefficient of variation typical of adult anthropometric surveys.
    - head_radius × N(1, 0.05): head size varies less than body breadth.
    - bonnet_height ± 0.02 m, bonnet_angle ± 1.5°: measuring a car (or using a type's figures).
    - braking: fixed at its nominal value; give e.g. Uniform(0, PAPER_BRAKING) if it is unknown.
    The sampled inputs are independent (body breadth and BMI are in fact correlated).
    """

    pedestrian_height: Normal | Uniform | Tolerance | Relative | None = Normal(1.70, 0.09)
    body_mass_index: Normal | Uniform | Tolerance | Relative | None = Normal(25.0, 4.0)
    cg_ratio: Normal | Uniform | Tolerance | Relative | None = Normal(0.57, 0.01)
    gyration_ratio: Normal | Uniform | Tolerance | Relative | None = Normal(0.227, 0.01)
    half_width: Normal | Uniform | Tolerance | Relative | None = Relative(0.08)
    half_depth: Normal | Uniform | Tolerance | Relative | None = Relative(0.08)
    head_radius: Normal | Uniform | Tolerance | Relative | None = Relative(0.05)
    bonnet_height: Normal | Uniform | Tolerance | Relative | None = Tolerance(0.02)
    bonnet_angle: Normal | Uniform | Tolerance | Relative | None = Tolerance(1.5)
    braking: Normal | Uniform | Tolerance | Relative | None = None

    @classmethod
    def fixed(cls) -> InputDistributions:
        """Every input fixed at its nominal value (no spread)."""
        return cls(**{f.name: None for f in fields(cls)})

    def fixing(self, names) -> InputDistributions:
        """A copy with the named inputs known (fixed at nominal); `pedestrian_mass` fixes
        the body-mass index; names without a distribution are ignored."""
        names = {"body_mass_index" if n == "pedestrian_mass" else n for n in names}
        return replace(self, **{f.name: None for f in fields(self) if f.name in names})

    def applying_to(self, inputs: dict) -> InputDistributions:
        """The distributions that apply to these nominal inputs: a car profile
        (model/profile.py) sets the bonnet edge and angle itself, so their spread is dropped."""
        if inputs.get("profile") is None:
            return self
        return self.fixing(["bonnet_height", "bonnet_angle"])

    def sampled(self) -> list[str]:
        """The names of the inputs that are drawn (not fixed)."""
        return [f.name for f in fields(self) if getattr(self, f.name) is not None]


DISTRIBUTED = tuple(f.name for f in fields(InputDistributions))
"""The inputs that can be drawn, in drawing order (stature first: sizes and mass follow it)."""


def nominal_inputs_of(nominal_inputs: dict | None) -> dict:
    """Every ImpactModel input, the given ones replacing the defaults; ValueError for an
    unknown name or a value outside its bounds."""
    try:
        return ImpactModel(**(nominal_inputs or {})).inputs()
    except TypeError as error:
        raise ValueError(f"unknown model input: {error}") from None


def _nominal_and_bounds(name: str, values: dict):
    """(nominal value, low, high) of a distributed input given the values drawn so far."""
    stature = values["pedestrian_height"]
    if name == "body_mass_index":
        mass = values["pedestrian_mass"]
        low_mass, high_mass = ImpactModel.param.pedestrian_mass.bounds
        low = np.maximum(BODY_MASS_INDEX_BOUNDS[0], low_mass / stature**2)
        high = np.minimum(BODY_MASS_INDEX_BOUNDS[1], high_mass / stature**2)
        return (BODY_MASS_INDEX if mass is None else mass / stature**2), low, high
    low, high = ImpactModel.param[name].bounds
    nominal = values[name]
    if nominal is None:
        nominal = auto_body_size(name, stature)
    return nominal, low, high


def sample_inputs(
    nominal_inputs: dict | None = None,
    distributions: InputDistributions | None = None,
    n: int = DEFAULT_SAMPLES,
    seed: int = 0,
) -> dict:
    """n input sets for `solve_batch`: every ImpactModel input, the distributed ones as
    arrays of n values (SI units, angles in degrees), the others their nominal values."""
    _check_samples(n)
    values = nominal_inputs_of(nominal_inputs)
    return _draw(values, distributions, (n,), seed)


def axis_samples(
    nominal_inputs: dict | None,
    over: str,
    values,
    distributions: InputDistributions | None = None,
    n: int = DEFAULT_SAMPLES,
    seed: int = 0,
) -> dict:
    """n input sets at each of the `values` of input `over`, for `solve_batch`: `over` as a
    row of shape (1, len(values)), each distributed input as a column of shape (n, 1), or
    (n, len(values)) where its draw depends on `over` (body sizes and mass follow a swept
    stature), the others their nominal values.

    `over` is held at each value (its own distribution is dropped); the other inputs are
    drawn as `sample_inputs` draws them, from the same random streams, so sample i at value j
    is ``sample_inputs({**nominal_inputs, over: values[j]}, distributions.fixing([over]), n,
    seed)``'s sample i. ValueError (one line) for a bad axis or value (`check_axis`)."""
    _check_samples(n)
    nominal = nominal_inputs_of(nominal_inputs)
    values = check_axis(over, values, nominal.get("profile"))
    distributions = InputDistributions() if distributions is None else distributions
    nominal[over] = values[None, :]
    return _draw(nominal, distributions.fixing([over]), (n, 1), seed)


def check_axis(over: str, values, profile=None) -> np.ndarray:
    """The values of the axis input `over` as a float array: impact speeds checked by
    `check_speeds`, any other numeric input by `model.sweep.check_sweep`."""
    if over == SPEED_AXIS:
        return check_speeds(values)
    return check_sweep(over, values, profile)


def _check_samples(n) -> None:
    if not (isinstance(n, int | np.integer) and n > 0):
        raise ValueError(f"the number of samples must be a whole number > 0, not {n!r}")


def _draw(values: dict, distributions: InputDistributions | None, shape: tuple, seed: int):
    """`values` with each distributed input drawn in an array of `shape` (broadcast with a
    nominal value that is itself an array), in DISTRIBUTED order, one random stream each."""
    distributions = InputDistributions() if distributions is None else distributions
    distributions = distributions.applying_to(values)
    streams = np.random.SeedSequence(seed).spawn(len(DISTRIBUTED))
    for name, stream in zip(DISTRIBUTED, streams, strict=True):
        distribution = getattr(distributions, name)
        if distribution is None:
            continue
        nominal, low, high = _nominal_and_bounds(name, values)
        try:
            drawn = distribution.sample(np.random.default_rng(stream), shape, nominal, low, high)
        except ValueError as error:
            raise ValueError(f"{name}: {error}") from None
        if name == "body_mass_index":
            values["pedestrian_mass"] = drawn * values["pedestrian_height"] ** 2
        else:
            values[name] = drawn
    return values


def sample_output_steps(
    nominal_inputs: dict | None = None,
    values=None,
    n: int = DEFAULT_SAMPLES,
    seed: int = 0,
    distributions: InputDistributions | None = None,
    rows: int = CHUNK_ROWS,
    over: str = SPEED_AXIS,
):
    """`sample_outputs` one chunk of about `rows` rows (sample × value) at a time: a
    generator that yields the share of samples done (0–1] after each chunk and returns the
    outputs, so a caller can show progress or stop early (the dashboard). Chunking does not
    change them."""
    if values is None and over != SPEED_AXIS:
        raise ValueError(f"give the values of {str(over)[:60]!r} the samples are evaluated at")
    values = BAND_SPEEDS if values is None else values
    samples = axis_samples(nominal_inputs, over, values, distributions, n, seed)
    shape = (n, samples[over].size)  # every array as one value per sample and axis value
    step = max(1, rows // shape[1])
    parts = []
    for start in range(0, n, step):
        chunk_rows = slice(start, min(start + step, n))
        chunk = {
            name: np.broadcast_to(value, shape)[chunk_rows] if np.ndim(value) else value
            for name, value in samples.items()
        }
        parts.append(solve_batch(False, **chunk))
        yield chunk_rows.stop / n
    return {
        name: np.concatenate([part[name] for part in parts])
        for name in parts[0]
        if name != "impact_speed"
    }


def run_steps(steps):
    """The return value of a step generator (`sample_output_steps`, `band_steps`), run to
    its end."""
    while True:
        try:
            next(steps)
        except StopIteration as stop:
            return stop.value


def sample_outputs(nominal_inputs: dict | None = None, values=None, **options):
    """Every output of `solve_batch` (PER_SPEED but `body_penetration`, `status`, ...) for n
    sampled input sets at each of the `values` of the input `over` (default: impact speeds
    [m/s], BAND_SPEEDS; another input at the nominal impact speed, drawn as `axis_samples`):
    arrays of shape (n, len(values)), NaN where there is no head contact. Each row is one
    sample's curve. `options` (n, seed, distributions, over) as `sample_output_steps`."""
    return run_steps(sample_output_steps(nominal_inputs, values, **options))


def nan_quantiles(values: np.ndarray, levels=LEVELS) -> np.ndarray:
    """Quantiles (linear interpolation, as numpy's default) along axis 0 ignoring NaN:
    shape (len(levels), *values.shape[1:]); NaN where a column has no finite value."""
    ordered = np.sort(values, axis=0)  # NaN sorts last
    count = np.sum(~np.isnan(values), axis=0)
    position = np.asarray(levels)[:, None] * np.maximum(count - 1, 0)
    below = np.floor(position).astype(int)
    above = np.minimum(below + 1, np.maximum(count - 1, 0))
    fraction = position - below
    low = np.take_along_axis(ordered, below, axis=0)
    high = np.take_along_axis(ordered, above, axis=0)
    result = low + fraction * (high - low)
    return np.where(count > 0, result, np.nan)


@dataclass(frozen=True)
class Bands:
    """Monte Carlo bands over the values of one input.

    over is the input (impact speed, or another numeric input held at each value, at the
    nominal impact speed); values [its unit, INPUT_UNITS]; quantiles[output] has shape
    (len(levels), len(values)) in the output's unit (OUTPUT_UNITS), over the samples with
    head contact at that value (NaN where none); nominal[output] is the curve of the nominal
    inputs; contact_fraction is the share of samples with head contact at each value;
    samples and seed say what was drawn.
    """

    over: str
    values: np.ndarray
    levels: tuple[float, ...]
    quantiles: dict[str, np.ndarray]
    nominal: dict[str, np.ndarray]
    contact_fraction: np.ndarray
    samples: int
    seed: int

    def quantile(self, output: str, level: float) -> np.ndarray:
        """The curve of one quantile level (one of `levels`) of one output."""
        return self.quantiles[output][self.levels.index(level)]


def band_steps(
    nominal_inputs: dict | None = None,
    values=None,
    n: int = DEFAULT_SAMPLES,
    seed: int = 0,
    distributions: InputDistributions | None = None,
    outputs=BAND_OUTPUTS,
    levels=LEVELS,
    rows: int = CHUNK_ROWS,
    over: str = SPEED_AXIS,
):
    """`bands` as a step generator (see `sample_output_steps`): yields the share done,
    returns the Bands."""
    sampled = yield from sample_output_steps(
        nominal_inputs, values, n, seed, distributions, rows, over
    )
    inputs = nominal_inputs_of(nominal_inputs)
    values = check_axis(over, BAND_SPEEDS if values is None else values, inputs["profile"])
    if over == SPEED_AXIS:
        curves = ImpactModel(**inputs).curves(values)
    else:
        curves = sweep(inputs, over, values)
    return Bands(
        over=over,
        values=values,
        levels=tuple(levels),
        quantiles={name: nan_quantiles(sampled[name], levels) for name in outputs},
        nominal={name: getattr(curves, name) for name in outputs},
        contact_fraction=sampled["head_contact"].mean(axis=0),
        samples=n,
        seed=seed,
    )


def bands(nominal_inputs: dict | None = None, values=None, **options) -> Bands:
    """The LEVELS quantiles of outputs at each value of one input, over n sampled input sets.

    Parameters
    ----------
    nominal_inputs : dict, optional
        ImpactModel inputs replacing the defaults: the nominal case the samples spread around.
    values : array_like, optional
        The values of the axis input `over` [its unit]; default BAND_SPEEDS [m/s] when `over`
        is the impact speed (required otherwise).
    **options
        n (samples, default DEFAULT_SAMPLES), seed, distributions (InputDistributions,
        default: an unknown adult and a car measured to a tolerance), outputs (default
        BAND_OUTPUTS), levels (default LEVELS), over (default "impact_speed": any numeric
        input of ImpactModel, as `ImpactModel.sweep` takes).

    Returns
    -------
    Bands
        At each value j, the quantiles over the samples with head contact of the outputs of
        sample i with `over` held at values[j] (at the nominal impact speed, unless `over` is
        the speed); every other distributed input is drawn once per sample and kept across
        the values (`axis_samples`: a size or mass that follows the stature follows a swept
        stature). Against impact speed each row is one sampled case's curve, as in the
        paper's per-speed outputs; the nominal curve is `ImpactModel.curves`, or
        `ImpactModel.sweep` over another input.

    Raises
    ------
    ValueError
        One line, for a bad input, axis, value, sample count or distribution.
    """
    return run_steps(band_steps(nominal_inputs, values, **options))
