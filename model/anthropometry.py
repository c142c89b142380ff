"""A pedestrian's body dimensions from stature (the model's defaults, each overridable).

Lengths the paper gives for its 1.67 m adult (head radius, half width, half depth) scale in
proportion to stature; the mass follows a fixed body-mass index that gives exactly 65 kg at
1.67 m. Any explicitly given value overrides the rule.
"""

from __future__ import annotations

from dataclasses import dataclass

REFERENCE_STATURE = 1.67
"""Stature of the paper's pedestrian [m]."""
REFERENCE_MASS = 65.0
"""Mass of the paper's pedestrian [kg]."""
BODY_MASS_INDEX = REFERENCE_MASS / REFERENCE_STATURE**2
"""Body-mass index used to scale mass with stature, M_p = BMI · P_h² [kg/m²] (≈ 23.3)."""
REFERENCE_HEAD_RADIUS = 0.10
"""h_w, top of head to head centre, at the reference stature [m]."""
REFERENCE_HALF_WIDTH = 0.17
"""b_w for a side impact (half hip breadth) at the reference stature [m]."""
REFERENCE_HALF_DEPTH = 0.11
"""b_w for a front or back impact (half body depth) at the reference stature [m]."""
CG_RATIO = 0.57
"""c.g. height over stature of the paper's pedestrian."""
GYRATION_RATIO = 0.227
"""Radius of gyration about the transverse axis over stature, k / P_h, of the paper's
pedestrian."""
SIDE_GYRATION_FACTOR = 1.0 / 0.935
"""k about the antero-posterior axis (side impact) over k about the transverse axis."""
ORIENTATIONS = ("side", "front")
REFERENCE_SIZES = {
    "head_radius": REFERENCE_HEAD_RADIUS,
    "half_width": REFERENCE_HALF_WIDTH,
    "half_depth": REFERENCE_HALF_DEPTH,
}
"""The body lengths that scale with stature, by ImpactModel input name, at the reference
stature [m]."""
BODY_SIZES = ("pedestrian_mass", *REFERENCE_SIZES)
"""The ImpactModel inputs that follow the stature when None (`auto_body_size`)."""


@dataclass(frozen=True)
class Pedestrian:
    """The body quantities the model uses, all in SI units.

    stature P_h [m], mass M_p [kg], cg_height [m above ground], gyration k [m] about the
    axis of rotation for this orientation, cg_offset b_w [m] (contact point to c.g.,
    horizontally), head_radius h_w [m].
    """

    stature: float
    mass: float
    cg_height: float
    gyration: float
    cg_offset: float
    head_radius: float

    @property
    def head_top_arm(self) -> float:
        """d_h, c.g. to top of head [m]."""
        return self.stature - self.cg_height

    @property
    def head_arm(self) -> float:
        """d_c = d_h − h_w, c.g. to head centre [m]."""
        return self.head_top_arm - self.head_radius


def scaled_length(reference_length: float, stature: float) -> float:
    """A body length given at the reference stature, scaled in proportion to stature [m]."""
    return reference_length * stature / REFERENCE_STATURE


def auto_body_size(name: str, stature):
    """The value [kg or m] a body-size input (one of BODY_SIZES) takes when it follows the
    stature P_h [m]: the mass M_p = BMI · P_h², a length in proportion to P_h."""
    if name == "pedestrian_mass":
        return BODY_MASS_INDEX * stature**2
    return scaled_length(REFERENCE_SIZES[name], stature)


def pedestrian_from_stature(
    stature: float,
    orientation: str = "side",
    mass: float | None = None,
    cg_ratio: float = CG_RATIO,
    gyration_ratio: float = GYRATION_RATIO,
    head_radius: float | None = None,
    half_width: float | None = None,
    half_depth: float | None = None,
) -> Pedestrian:
    """Build a :class:`Pedestrian` of the given stature [m] for a 'side' or 'front' impact.

    gyration_ratio is k / P_h about the transverse axis (front/back impact); a side impact
    uses k / 0.935, about 6½ % larger (the paper, §2). None means "scale with stature".
    """
    if orientation not in ORIENTATIONS:
        raise ValueError(f"orientation must be 'side' or 'front', not {orientation!r}")
    gyration = gyration_ratio * stature
    if orientation == "side":
        gyration *= SIDE_GYRATION_FACTOR
        arm_name, arm = "half_width", half_width
    else:
        arm_name, arm = "half_depth", half_depth
    return Pedestrian(
        stature=stature,
        mass=auto_body_size("pedestrian_mass", stature) if mass is None else mass,
        cg_height=cg_ratio * stature,
        gyration=gyration,
        cg_offset=auto_body_size(arm_name, stature) if arm is None else arm,
        head_radius=(
            auto_body_size("head_radius", stature) if head_radius is None else head_radius
        ),
    )
