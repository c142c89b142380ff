"""The car-shape controls: the paper's secant line or a real side profile (shipped or
uploaded), the head contact mode, and the profile download."""

from __future__ import annotations

import base64
import dataclasses
import html
import io
import json
import logging
import re

import panel as pn
import param

from model import ImpactModel
from model.profile import CarProfile, ProfileError
from model.profile_io import MAX_FILE_BYTES, profile_to_csv, read_profile, shipped_profiles

from .internals import allowed

SECANT = "Secant line (paper)"
"""The car-shape choice that keeps the paper's closed form."""

UPLOAD_LABEL = "Your own car's profile (CSV or JSON file)"
"""The upload's title: what it asks for, and its accessible name."""
MESSAGE_CLASS = "upload-message"
"""CSS class of the upload message pane (the browser's size check writes there too)."""

MAX_NAME_CHARS = 60
"""Longest file or profile name shown in the page [characters]."""

log = logging.getLogger(__name__)

# The browser refuses a file over MAX_FILE_BYTES before it reads or sends it: sent, its
# base64 text could pass the server's websocket message limit, and the server would close
# the connection, leaving a frozen page. BokehJS 3.9's FileInputView.load_files (public in
# its type declarations) is wrapped; the server keeps its own check.
SIZE_CHECK_JS = """
(function () {
  const LIMIT = %(limit)d, MESSAGE_CLASS = %(css_class)s, TOO_BIG = %(too_big)s
  const escape = (text) => text.replace(/&/g, "&amp;").replace(/</g, "&lt;")
    .replace(/>/g, "&gt;").replace(/"/g, "&quot;")
  const one_line = (text) => text.replace(/\\s+/g, " ").slice(0, %(max_name)d)
  const install = () => {
    const view = Bokeh.require("models/widgets/file_input").FileInputView.prototype
    const load_files = view.load_files
    if (load_files.__pedimpact_limited) return
    view.load_files = Object.assign(function (files) {
      const big = [...files].find((file) => file.size > LIMIT)
      if (big === undefined) return load_files.call(this, files)
      this.input_el.value = ""  // nothing is read or sent
      const line = `⚠ ${one_line(big.name)}: ` +
        TOO_BIG.replace("{kb}", Math.round(big.size / 1024))
      for (const model of this.model.document.all_models)
        if ((model.css_classes || []).includes(MESSAGE_CLASS))
          model.text = escape(escape(line))  // the HTML pane's text is escaped HTML
      return Promise.resolve()
    }, {__pedimpact_limited: true})
  }
  try {
    install()
  } catch (error) {  // the widgets bundle not loaded yet
    document.addEventListener("DOMContentLoaded", () => {
      try { install() } catch (error) {
        console.warn("pedimpact: upload size check not installed", error)
        window.__pedimpactMissing = [...(window.__pedimpactMissing || []), "upload size check"]
      }
    })
  }
})()
"""


def js_files() -> dict[str, str]:
    """`pn.extension(js_files=...)` entry of the browser's upload size check (a data URL);
    none without internals (dashboard/internals.py): the server's own check remains."""
    if not allowed("upload_check"):
        return {}
    script = SIZE_CHECK_JS % {
        "limit": MAX_FILE_BYTES,
        "css_class": json.dumps(MESSAGE_CLASS),
        "too_big": json.dumps(too_big("{kb}")),
        "max_name": MAX_NAME_CHARS,
    }
    encoded = base64.b64encode(script.encode()).decode()
    return {"pedimpact-upload-size-check": f"data:text/javascript;base64,{encoded}"}


def too_big(kb: str) -> str:
    """Why a file of `kb` kilobytes is refused (the browser fills `kb` in too)."""
    return f"the file is {kb} KB; a profile file may be at most {MAX_FILE_BYTES // 1024} KB"


def one_line(text: str, limit: int = MAX_NAME_CHARS) -> str:
    """`text` as one line of at most `limit` characters (runs of white space and control
    characters become one space)."""
    return re.sub(r"[\s\x00-\x1f\x7f-\x9f]+", " ", text).strip()[:limit]


def profile_inputs(profile: CarProfile) -> dict[str, float]:
    """The bonnet inputs a profile sets: its d_b [m] and nominal α [deg], rounded as the
    sliders show them."""
    return {
        "bonnet_height": round(profile.bonnet_height, 3),
        "bonnet_angle": round(profile.nominal_angle, 2),
    }


class CarShape(param.Parameterized):
    """Chooses model.profile; `shape` is the choice's name (kept in the URL)."""

    shape = param.Selector(
        default=SECANT,
        objects=[SECANT],
        doc="What the head strikes. 'Secant line (paper)': the paper's straight line from the "
        "bonnet edge at the bonnet angle, set by the two bonnet sliders. A named car: its "
        "measured side outline (bumper, bonnet, windscreen, roof), which sets the bonnet "
        "itself; the plots then shade which part the head strikes at each speed. Upload your "
        "own outline under 'Car profile'.",
    )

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
            label=UPLOAD_LABEL, accept=".csv,.json", multiple=False, sizing_mode="stretch_width"
        )
        self.message = pn.pane.HTML(
            "", css_classes=["note", MESSAGE_CLASS], margin=(0, 10), name="upload-message"
        )
        self.download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(profile_to_csv(self.current())),
            filename="pedimpact_profile.csv",
            label="⬇ Car profile as CSV",
            variant="outline",
            sizing_mode="stretch_width",
        )
        # both: an empty file comes as no value, so only its name changes
        self.upload.param.watch(self._uploaded, ["value", "filename"])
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
        self.model.param.update(profile=profile, **profile_inputs(profile))

    def _say(self, line: str) -> None:
        """Show one line under the upload (sent even if the pane already holds it, since the
        browser's size check may have written over it there)."""
        if self.message.object == line:
            self.message.param.trigger("object")
        else:
            self.message.object = line

    def _uploaded(self, *events) -> None:
        data, filename = self.upload.value, one_line(self.upload.filename or "") or "profile"
        if data is None and not self.upload.filename:
            return  # cleared
        try:
            if data is None:  # the browser sends an empty file as no value
                data = b""
            if len(data) > MAX_FILE_BYTES:  # before any parsing
                raise ProfileError(too_big(f"{len(data) / 1024:.0f}"))
            if not data.strip():
                raise ProfileError("the file is empty: give a CSV or JSON car profile")
            profile = read_profile(data, self.upload.filename or "profile")
            profile = dataclasses.replace(profile, name=one_line(profile.name) or "profile")
        except ProfileError as error:
            self._say(f"⚠ {html.escape(filename)}: {html.escape(one_line(str(error), 300))}")
            return
        except Exception as error:  # anything the reader did not foresee: nothing changes
            log.warning("upload %r could not be read: %s", filename, type(error).__name__)
            self._say(f"⚠ {html.escape(filename)}: this file could not be read as a car profile")
            return
        self._use_upload(f"Uploaded: {profile.name}", profile, filename)

    def _use_upload(self, name: str, profile: CarProfile, filename: str) -> None:
        """Add the uploaded profile to the choices and choose it; if the model refuses it
        after all, the choices, the shape and the model's inputs go back as they were."""
        shape, objects, before = self.shape, list(self.param.shape.objects), self.model.inputs()
        replaced = self.profiles.get(name)
        self.profiles[name] = profile
        if name not in objects:
            self.param.shape.objects = [*objects, name]
        try:
            if self.shape == name:  # the same file again, perhaps edited
                self._apply(name)
            else:
                self.shape = name
        except Exception as error:
            log.warning("uploaded profile %r could not be used: %s", name, error)
            if replaced is None:
                del self.profiles[name]
            else:
                self.profiles[name] = replaced
            if self.shape == shape:
                self._apply(shape)
            else:
                self.shape = shape
            self.param.shape.objects = objects
            self.model.param.update(before)
            self._say(f"⚠ {html.escape(filename)}: the model cannot use this car profile")
            return
        wheels = profile.wheels
        self._say(
            f"✔ {html.escape(filename)}: {len(profile.points)} points, bonnet edge "
            f"{profile.bonnet_height:.2f} m; regions named "
            f"{html.escape(', '.join(dict.fromkeys(profile.segments)))}; "
            + (
                "no wheel centres given, so no wheels drawn"
                if wheels is None
                else f"{len(wheels.centres)} wheel(s) of {wheels.radius:.2f} m radius"
            )
        )

    def reset(self) -> None:
        self.shape = SECANT
        self.model.contact = self.model.param.contact.default
        self._say("")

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
