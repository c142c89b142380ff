"""The table of docs/model.md, "Body penetration": for each shipped car preset, on its
secant line and on its profile, unbraked and braked, the impact speeds at which the body
passes more than WARNING_DEPTH into the car before the head strikes, and the deepest.

Run from the repository root: ``PYTHONPATH=. python docs/penetration_table.py`` (prints
Markdown).
"""

from __future__ import annotations

import numpy as np

from model.impact_model import ImpactModel
from model.penetration import WARNING_DEPTH
from model.presets import car_presets, preset_inputs, preset_profile
from model.profile_io import load_profile

BRAKING = {"unbraked": 0.0, "braked 7.85 m/s²": 7.85}


def speed_runs(speeds: np.ndarray, deep: np.ndarray) -> str:
    """The runs of speeds where `deep` holds, as "a–b m/s" joined by commas, or "none"."""
    if not deep.any():
        return "none"
    edges = np.diff(np.concatenate([[0], deep.astype(int), [0]]))
    starts, stops = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0] - 1
    runs = [
        f"{speeds[a]:.3g}" if a == b else f"{speeds[a]:.3g}–{speeds[b]:.3g}"
        for a, b in zip(starts, stops, strict=True)
    ]
    return ", ".join(runs) + " m/s"


def rows() -> list[str]:
    lines = []
    for preset in car_presets():
        for car, profile in (
            ("secant line", None),
            ("profile", load_profile(preset_profile(preset))),
        ):
            cells = []
            for braking in BRAKING.values():
                model = ImpactModel(**preset_inputs(preset), profile=profile, braking=braking)
                curves = model.curves()
                depth = curves.body_penetration
                deep = depth > WARNING_DEPTH
                worst = f", up to {np.nanmax(depth):.2f} m" if deep.any() else ""
                cells.append(speed_runs(curves.impact_speed, deep) + worst)
            lines.append(f"| {preset} | {car} | " + " | ".join(cells) + " |")
    return lines


def main() -> None:
    header = " | ".join(BRAKING)
    print(f"| car preset | car shape | {header} |")
    print("|---|---|" + "---|" * len(BRAKING))
    print("\n".join(rows()))


if __name__ == "__main__":
    main()
