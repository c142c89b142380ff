"""The server guard's decisions, without a server (tests/browser/test_hostile.py serves it)."""

import pytest

from dashboard.serve_guard import MAX_URL_CHARS, refusal

OWN = {"127.0.0.1:5006", "localhost:5006"}


def decide(uri="/app", host="127.0.0.1:5006", own=OWN, websocket_protocol=None):
    return refusal(uri=uri, host=host, own_hosts=own, websocket_protocol=websocket_protocol)


@pytest.mark.parametrize("host", ["127.0.0.1:5006", "LOCALHOST:5006"])
def test_the_servers_own_names_are_served(host):
    assert decide(host=host) is None
    assert decide(uri="/app?" + "a" * (MAX_URL_CHARS - 5), host=host) is None  # at the limit


@pytest.mark.parametrize(
    "host", ["evil.example:5006", "evil.example", "127.0.0.1:5007", "localhost.evil:5006", ""]
)
def test_any_other_host_name_is_refused_in_one_line(host):
    status, line = decide(host=host)
    assert status == 421 and "\n" not in line and "127.0.0.1:5006" in line


def test_allowed_origins_are_names_of_the_server_too():
    own = OWN | {"dashboard.lan:80", "*.campus.example:5006"}
    assert decide(host="dashboard.lan", own=own) is None  # no port: 80
    assert decide(host="a.campus.example:5006", own=own) is None
    assert decide(host="a.campus.example:80", own=own)[0] == 421


def test_a_too_long_url_gets_a_page_that_says_so():
    uri = "/app?x=" + "a" * 12_345
    status, line = decide(uri=uri)
    assert status == 414 and "\n" not in line
    assert f"{len(uri):,} characters" in line and f"at most {MAX_URL_CHARS:,}" in line


@pytest.mark.parametrize("header", ["", "bokeh", "chat, token", "bokeh, a, b"])
def test_a_websocket_without_bokehs_subprotocol_and_token_is_refused(header):
    assert decide(uri="/app/ws", websocket_protocol=header)[0] == 400


def test_a_bokeh_websocket_is_served():
    assert decide(uri="/app/ws", websocket_protocol="bokeh, eyJzZXNzaW9uX2lkIjoi") is None
