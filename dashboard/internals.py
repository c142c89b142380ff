"""The page's use of framework internals, and the switch that turns them off.

docs/architecture.md lists each private Panel, Bokeh or Tornado API and each BokehJS patch the
page uses, why, and when to remove it; NAMES gives each one the switch can turn off its short
name. ``PEDIMPACT_NO_INTERNALS`` in the server's environment turns them off: ``1`` (or
``true``, ``yes``, ``on``) all of them, a comma list of names (``debounce,lean_design``) those
named. Off, the page uses Panel's and Bokeh's public behaviour instead: no BokehJS patches
(browser_fixes.js, the upload size check, the accessible names), Panel's own Bootstrap design
and template, the dashboard built within the page's request (no ``pn.state._connected``) and
Panel's hold on slider changes. That page is slower, and says so nowhere else: it is there to
tell, after an upgrade, whether an internal still pays for itself or breaks the page
(``python -m benchmarks internals`` measures each one off in turn).

A fix that cannot be installed is said once in the server's log (`not_installed`); the page
then works without it.
"""

from __future__ import annotations

import logging
import os

SWITCH = "PEDIMPACT_NO_INTERNALS"
"""The environment variable that turns internals off: 1 for all, or a comma list of NAMES."""
ALL = ("1", "true", "yes", "on")
"""Values of SWITCH that turn every internal off."""

NAMES = {
    "two_step": "the two-step page (pn.state._connected, dashboard/page.py)",
    "lean_design": "the lean Bootstrap design (Design._get_modifiers, dashboard/design.py)",
    "debounce": "no hold on slider changes (_debounce = 0, dashboard/controls.py)",
    "browser_fixes": "the three BokehJS paint skips (dashboard/browser_fixes.js)",
    "upload_check": "the browser's upload size check (FileInputView, dashboard/car_shape.py)",
    "template": "the accessible template (_template, dashboard/page.html)",
    "access_fixes": "the accessible names and keyboard use (dashboard/access_fixes.js)",
}
"""Short name of each internal the switch turns off (one row each of docs/architecture.md's
internals table), and what it is."""

log = logging.getLogger("pedimpact")
"""Server-side events worth an operator's eye (sessions closing, a fix not installed), on
stderr."""
if not log.handlers:
    _handler = logging.StreamHandler()
    _handler.setFormatter(logging.Formatter("%(asctime)s %(message)s"))
    log.addHandler(_handler)
    log.setLevel(logging.INFO)
    log.propagate = False  # the server's own handlers would print it twice


def switched_off() -> set[str]:
    """The NAMES that SWITCH turns off (all of them for 1); a name it does not know is said
    once in the server's log and turns nothing off."""
    value = os.environ.get(SWITCH, "").strip().lower()
    if value in ALL:
        return set(NAMES)
    named = {part.strip() for part in value.split(",")} - {"", "0", "false", "no", "off"}
    for unknown in sorted(named - set(NAMES)):
        say_once(
            f"pedimpact: {SWITCH} names no internal {unknown[:40]!r} (known: {', '.join(NAMES)})"
        )
    return named & set(NAMES)


def allowed(name: str) -> bool:
    """Whether the page may use the internal `name` (one of NAMES): SWITCH does not turn it
    off."""
    if name not in NAMES:
        raise ValueError(f"no internal named {name!r}")
    return name not in switched_off()


_said: set[str] = set()


def say_once(message: str) -> None:
    """Put `message` in the server's log as a warning, once per process."""
    if message not in _said:
        _said.add(message)
        log.warning("%s", message)


def not_installed(fix: str, reason: str) -> None:
    """Say once in the server's log that `fix` could not be installed, and why."""
    say_once(f"pedimpact: {fix} not installed ({reason}); the page works without it")
