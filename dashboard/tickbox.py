"""A tick box whose label is a real `<label>`: clicking the text ticks it, and the box takes
the text as its accessible name. (Bokeh's Checkbox draws its text beside the box in a `div`,
which neither ticks it nor names it.) Made of a one-option CheckBoxGroup, a public widget."""

from __future__ import annotations

import panel as pn
import param


class TickBox(pn.viewable.Viewer):
    """A boolean `value` shown as one labelled tick box."""

    value = param.Boolean(default=False, doc="Whether the box is ticked")

    def __init__(self, label: str, **params):
        super().__init__(**params)
        self.label = label
        self.widget = pn.widgets.CheckBoxGroup(
            options=[label], value=[label] if self.value else [], margin=(4, 10)
        )
        self.widget.param.watch(self._from_widget, "value")
        self.param.watch(self._from_value, "value")

    @classmethod
    def from_param(cls, parameter: param.Parameter, label: str) -> TickBox:
        """A TickBox kept equal, both ways, to a Boolean param of another object."""
        owner, name = parameter.owner, parameter.name
        box = cls(label, value=getattr(owner, name))
        box.param.watch(lambda event: setattr(owner, name, event.new), "value")
        owner.param.watch(lambda event: setattr(box, "value", event.new), name)
        return box

    def _from_widget(self, event) -> None:
        self.value = bool(event.new)

    def _from_value(self, event) -> None:
        shown = [self.label] if event.new else []
        if self.widget.value != shown:
            self.widget.value = shown

    @property
    def disabled(self) -> bool:
        return self.widget.disabled

    @disabled.setter
    def disabled(self, disabled: bool) -> None:
        self.widget.disabled = disabled

    def __panel__(self):
        return self.widget
