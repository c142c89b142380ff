"""pedimpact's model: the single-segment rigid-body pedestrian-car impact model.

Public API: `ImpactModel` (inputs as params; `solve()`, `curves()`), its results
`ImpactResult` and `ImpactCurves`, and the units of inputs and outputs.
"""

from .equations import G
from .impact_model import DEFAULT_SPEEDS, INPUT_UNITS, ImpactModel
from .solution import OUTPUT_DESCRIPTIONS, OUTPUT_UNITS, ImpactCurves, ImpactResult

__all__ = [
    "DEFAULT_SPEEDS",
    "INPUT_UNITS",
    "OUTPUT_DESCRIPTIONS",
    "OUTPUT_UNITS",
    "G",
    "ImpactCurves",
    "ImpactModel",
    "ImpactResult",
]
