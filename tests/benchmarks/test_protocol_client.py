"""benchmarks/protocol_client.py: the messages a protocol client sends in a browser's stead."""

from bokeh.document import Document
from bokeh.models import Plot

from benchmarks.protocol_client import browser_echoes, find_models
from dashboard.board import Dashboard

URL = "http://127.0.0.1:5006/app"


def test_the_echoes_of_a_first_view_are_what_bokeh_accepts_and_name_every_plot():
    """A browser's echoes after rendering the first view (the page's address, its settings,
    each plot's sizes) change only models and attributes the page's document has: applied
    by Bokeh to that document, they set what they say; every plot of the first view gets
    its sizes."""
    doc = Document()
    with doc.models.freeze():
        Dashboard().page().server_doc(doc)
    messages = browser_echoes(doc.to_json(deferred=False), URL)
    events = [event for message in messages for event in message]
    kinds = {type(doc.get_model_by_id(event["model"]["id"])).__name__ for event in events}
    assert {"Location", "BrowserInfo"} <= kinds
    plots = {model.id for model in doc.models if isinstance(model, Plot)}
    assert plots and {e["model"]["id"] for e in events if e["attr"] == "outer_width"} == plots
    for message in messages:
        doc.apply_json_patch({"events": message})
    for event in events:
        assert getattr(doc.get_model_by_id(event["model"]["id"]), event["attr"]) == event["new"]
    location = next(e for e in events if e["attr"] == "port")
    assert location["new"] == "5006"


def test_the_client_finds_the_sources_and_slider_it_watches():
    doc = Document()
    with doc.models.freeze():
        Dashboard().page().server_doc(doc)
    ids, widget = find_models(
        doc.to_json(deferred=False), ["curve", "marker", "body"], "Car mass (kg)"
    )
    assert set(ids) == {"curve", "marker", "body"}
    assert doc.get_model_by_id(widget["id"]).title == "Car mass (kg)"
    assert all(doc.get_model_by_id(i).name == name for name, i in ids.items())
