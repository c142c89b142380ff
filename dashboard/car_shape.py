"""The car-shape controls: the paper's secant line or a real side profile (shipped or
uploaded), the head contact mode, and the profile download."""

from __future__ import annotations

import html
import io

import panel as pn
import param

from model import ImpactModel
from model.profile import CarProfile, ProfileError
from model.profile_io import MAX_FILE_BYTES, profile_to_csv, read_profile, shipped_profiles

SECANT = "Secant line (paper)"
"""The car-shape choice that keeps the paper's closed form."""


class CarShape(param.Parameterized):
    """Chooses model.profile; `shape` is the choice's name (kept in the URL)."""

    shape = param.Selector(default=SECANT, objects=[SECANT], doc="Car shape")

    def __init__(self, model: ImpactModel, **params):
        self.profiles: dict[str, CarProfile] = {p.name: p for p in shipped_profiles().values()}
        self.param.shape.objects = [SECANT, *self.profiles]
        super().__init__(**params)
        self.model = model
        self.select = pn.widgets.Select.from_param(
            self.param.shape, label="Car shape", sizing_mode="stretch_width"
        )
        self.contact = pn.widgets.RadioButtonGroup.from_param(
            model.param.contact, color="primary", variant="outline"
        )
        self.upload = pn.widgets.FileInput(
            accept=".csv,.json", multiple=False, sizing_mode="stretch_width"
        )
        self.message = pn.pane.HTML("", css_classes=["note"], margin=(0, 10), name="upload-message")
        self.download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(profile_to_csv(self.current())),
            filename="pedimpact_profile.csv",
            label="⬇ Car profile as CSV",
            variant="outline",
            sizing_mode="stretch_width",
        )
        self.upload.param.watch(self._uploaded, "value")
        self.param.watch(self._shape_changed, "shape")
        self._bonnet_sliders = []

    def bind_bonnet_sliders(self, sliders) -> None:
        """Sliders a profile overrides: disabled and showing its values while it is chosen."""
        self._bonnet_sliders = sliders

    def current(self) -> CarProfile:
        """The chosen profile, or the secant line of the current bonnet inputs."""
        if self.model.profile is not None:
            return self.model.profile
        return CarProfile.from_secant(self.model.bonnet_height, self.model.bonnet_angle)

    def choose(self, profile_name: str) -> None:
        """Show the profile of this name if a profile is shown now (a car preset)."""
        if self.shape == SECANT:
            return
        if self.shape == profile_name:
            self._apply(profile_name)  # the preset may have moved the bonnet sliders
        else:
            self.shape = profile_name

    def _shape_changed(self, event) -> None:
        self._apply(event.new)

    def _apply(self, shape: str) -> None:
        profile = self.profiles.get(shape)
        for widget in self._bonnet_sliders:
            widget.disabled = profile is not None
        if profile is None:
            self.model.profile = None
            return
        self.model.param.update(
            profile=profile,
            bonnet_height=round(profile.bonnet_height, 3),
            bonnet_angle=round(profile.nominal_angle, 2),
        )

    def _uploaded(self, event) -> None:
        data, filename = event.new, self.upload.filename or "profile"
        if data is None:
            return
        try:
            if len(data) > MAX_FILE_BYTES:  # before any parsing
                raise ProfileError(
                    f"the file is {len(data) / 1024:.0f} KB; a profile file may be at most "
                    f"{MAX_FILE_BYTES // 1024} KB"
                )
            profile = read_profile(data, filename)
        except ProfileError as error:
            self.message.object = f"⚠ {html.escape(filename)}: {html.escape(str(error))}"
            return
        name = f"Uploaded: {profile.name}"
        self.profiles[name] = profile
        if name not in self.param.shape.objects:
            self.param.shape.objects = [*self.param.shape.objects, name]
        self.message.object = (
            f"✔ {html.escape(filename)}: {len(profile.points)} points, bonnet edge "
            f"{profile.bonnet_height:.2f} m; regions named "
            f"{html.escape(', '.join(dict.fromkeys(profile.segments)))}"
        )
        if self.shape == name:  # the same file again, perhaps edited
            self._apply(name)
        else:
            self.shape = name

    def reset(self) -> None:
        self.shape = SECANT
        self.model.contact = self.model.param.contact.default
        self.message.object = ""

    def panel(self) -> pn.Column:
        """Everything but the shape choice itself (which the side bar shows on top)."""
        return pn.Column(
            pn.Row(pn.pane.HTML("Head meets the car with its", margin=(8, 10)), self.contact),
            pn.pane.HTML(
                "Your own car: a CSV (x, y in metres from the ground below the bonnet edge, "
                "x rearward; optional 3rd column naming the segment) or JSON file, up to "
                f"{MAX_FILE_BYTES // 1024} KB.",
                css_classes=["note"],
                margin=(0, 10),
            ),
            self.upload,
            self.message,
            self.download,
            sizing_mode="stretch_width",
        )
