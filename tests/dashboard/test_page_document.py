"""The page's Bokeh document as the server builds it for a new session."""

from bokeh.core.validation import check_integrity
from bokeh.document import Document

from dashboard.session import Dashboard


def served(dashboard: Dashboard) -> Document:
    """The document of one session, built as dashboard/app.py has the server build it."""
    page = dashboard.page()
    doc = Document()
    with doc.models.freeze():
        page.server_doc(doc)
    return doc


def names(doc: Document) -> set[str]:
    return {model.name for model in doc.models if model.name}


def test_the_whole_page_passes_bokeh_validation():
    """The server skips Bokeh's check of every session's document (dashboard/app.py), so the
    whole page, the reconstruction tab included, is checked here instead."""
    dashboard = Dashboard()
    doc = served(dashboard)
    dashboard.fill_reconstruction()
    assert "reconstruct-density" in names(doc)
    issues = check_integrity(doc.models)
    assert not issues.error and not issues.warning, issues


def test_reconstruction_tab_is_sent_after_the_first_view():
    dashboard = Dashboard()
    doc = served(dashboard)
    first_view = len(doc.models)
    assert "reconstruct-density" not in names(doc)
    dashboard.tabs.active = 1  # the user opens the tab before the page has told it loaded
    assert "reconstruct-density" in names(doc)
    assert len(doc.models) > 1.2 * first_view
    content = dashboard.tabs[1].objects
    dashboard.fill_reconstruction()  # then the page's onload comes: nothing is built twice
    assert dashboard.tabs[1].objects == content
