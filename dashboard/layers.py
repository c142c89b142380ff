"""A figure's glyph renderers in their drawing order, the seldom drawn ones made only when
their data first come.

A session's first view is built, walked and sent model by model, at a cost that goes with
the number of models (docs/performance.md, "One session's build"), and each renderer is four
of them (the renderer, its view, the view's filter, its glyph) and each legend entry one more.
The pins, the Monte Carlo bands, a car profile's struck regions and hatching, the side view's
pinned figures draw nothing on most first views: such a renderer (`later=True`) is made, with
its legend entries and in its place among the others, the first time its source holds rows
(`make_filled`), within the same update that filled it.
"""

from __future__ import annotations

from collections.abc import Callable

from bokeh.models import ColumnDataSource, GlyphRenderer, Legend, LegendItem

from .style import NORMAL, Look, apply_look


def has_rows(source: ColumnDataSource) -> bool:
    """Whether a source holds at least one row."""
    return any(len(column) for column in source.data.values())


class Layers:
    """The glyph renderers of one figure, `fig`, each under a name, in the order drawn."""

    def __init__(self, fig):
        self.fig = fig
        self.look: Look = NORMAL
        """The look last put on the figure (`show_look`), put on each renderer made later."""
        self._order: list[str] = []
        self._made: dict[str, GlyphRenderer] = {}
        self._later: dict[str, tuple[ColumnDataSource, Callable[[], GlyphRenderer]]] = {}
        self._keys: list[tuple[Legend, list[tuple[str | dict, str]]]] = []

    def glyph(
        self,
        name: str,
        source: ColumnDataSource,
        glyph: Callable,
        later: bool = False,
        **options,
    ) -> GlyphRenderer | None:
        """Draw `glyph()` (a function making the glyph) from `source` above the renderers
        added before: now, or if `later`, once `source` holds rows (then None here).
        `options` go to the GlyphRenderer."""
        self._order.append(name)

        def make() -> GlyphRenderer:
            return GlyphRenderer(data_source=source, glyph=glyph(), **options)

        if later and not has_rows(source):
            self._later[name] = (source, make)
            return None
        self._made[name] = make()
        self.fig.renderers = [*self.fig.renderers, self._made[name]]
        return self._made[name]

    def __getitem__(self, name: str) -> GlyphRenderer | None:
        """The renderer of this name, None while not made."""
        return self._made.get(name)

    def unmade(self) -> dict[str, ColumnDataSource]:
        """The renderers not made yet, by name: their sources (none of which holds rows
        after `make_filled`)."""
        return {name: source for name, (source, _) in self._later.items()}

    def key(self, legend: Legend, entries: list[tuple[str | dict, str]]) -> Legend:
        """Name in `legend` the renderers of `entries` ((label, renderer name) pairs), in that
        order: now those made, the others as they are made."""
        self._keys.append((legend, entries))
        self._show_keys([legend])
        return legend

    def make_filled(self) -> list[GlyphRenderer]:
        """Make the renderers whose source now holds rows, in their places and with their
        legend entries, in the figure's look; the renderers made."""
        filled = [name for name, (source, _) in self._later.items() if has_rows(source)]
        if not filled:
            return []
        for name in filled:
            self._made[name] = self._later.pop(name)[1]()
        made = set(self._made.values())
        others = [r for r in self.fig.renderers if r not in made]  # none: all are in _order
        self.fig.renderers = [*others, *(self._made[n] for n in self._order if n in self._made)]
        self._show_keys([legend for legend, _ in self._keys])
        new = [self._made[name] for name in filled]
        apply_look(self.fig, self.look, new)
        return new

    def _show_keys(self, legends: list[Legend]) -> None:
        for legend, entries in self._keys:
            if legend not in legends:
                continue
            held = {item.renderers[0]: item for item in legend.items}
            items = []
            for label, name in entries:
                renderer = self._made.get(name)
                if renderer is not None:
                    items.append(
                        held.get(renderer) or LegendItem(label=label, renderers=[renderer])
                    )
            if items != list(legend.items):
                legend.items = items

    def show_look(self, look: Look) -> None:
        """Put `look` on the figure (dashboard/style.py apply_look) and on its renderers made
        later."""
        self.look = look
        apply_look(self.fig, look)
