"""Speed units of the display: the model works in m/s, the page may show km/h or mph."""

SPEED_UNITS = {"m/s": 1.0, "km/h": 3.6, "mph": 3600.0 / 1609.344}
"""Display unit → factor from m/s."""
DEFAULT_UNIT = "m/s"
"""The unit a page opens with."""
MS_PER_S = 1e3
"""Milliseconds per second: the page shows times (t_hc) in ms, the model and the CSV files
give them in s."""


def speed_in(value, unit: str):
    """A speed (or array) given in m/s, expressed in `unit`."""
    return value * SPEED_UNITS[unit]


def speed_from(value, unit: str):
    """A speed (or array) given in `unit`, expressed in m/s."""
    return value / SPEED_UNITS[unit]
