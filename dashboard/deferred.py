"""Page parts that start empty: the reconstruction tab and the collapsed cards. Their content
is sent after the page has shown its first view, one part at a time while no other page of
the server process waits for its first view (dashboard/page.py), or when the user opens the
part, whichever comes first. They are a quarter of the page's models, 11 of its sliders among
them, so the first plot shows sooner. Nothing is built twice."""

from __future__ import annotations

import html
from collections.abc import Callable

import panel as pn


def card_title(title: str) -> pn.pane.HTML:
    """A card's title as a level-two heading, under the page's one h1 (Panel's own is an h3,
    out of the headings' order)."""
    return pn.pane.HTML(f"<h2>{html.escape(title)}</h2>", css_classes=["card-title"], margin=(5, 0))


class Deferred:
    """The deferred parts of one page; `fill_all` puts in every content not yet in."""

    def __init__(self):
        self._fills: list[Callable[..., None]] = []

    def part(
        self, container: pn.layout.ListPanel, content: Callable[[], list], opened_by: tuple
    ) -> pn.layout.ListPanel:
        """`container`, to be filled with `content()` when the parameter `opened_by` =
        (owner, name) first changes, or at `fill_all`."""

        def fill(*_events) -> None:
            if not container.objects:
                container.objects = content()

        fill.container = container
        owner, name = opened_by
        owner.param.watch(fill, name)
        self._fills.append(fill)
        return container

    def card(self, content: Callable[[], list], **options) -> pn.Card:
        """A collapsed Card whose content comes when it is first opened, or at `fill_all`."""
        card = pn.Card(collapsed=True, header=card_title(options.get("title", "")), **options)
        return self.part(card, content, (card, "collapsed"))

    def fill_all(self, *_events) -> None:
        for fill in self._fills:
            fill()

    def fill_next(self) -> bool:
        """Put in the content of the next part not yet in; whether any part is left."""
        self._fills = [fill for fill in self._fills if not fill.container.objects]
        if self._fills:
            self._fills.pop(0)()
        return bool(self._fills)
