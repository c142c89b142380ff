# pedimpact: `make serve` opens the dashboard, `make test` runs every check.
# Both create .venv on first use and install the project into it.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp
PORT ?= 5006

.PHONY: serve test test-fast test-long snapshots bench clean

$(STAMP): pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "pedimpact needs Python 3.11 or newer (found " + sys.version.split()[0] + ")")'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $(STAMP)

serve: $(STAMP)
	$(BIN)/panel serve dashboard/app.py --address 127.0.0.1 --port $(PORT) \
		--auth-module dashboard/serve_guard.py --show

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	@$(BIN)/python -m tests.browser.chromium --ensure >/dev/null
	$(BIN)/python -m pytest

# everything but the browser and snapshot tests (marked slow)
test-fast: $(STAMP)
	$(BIN)/python -m pytest -m "not slow"

# the library, dashboard and fuzz tests with fresh random draws and many more examples and steps
test-long: $(STAMP)
	PEDIMPACT_HYPOTHESIS=long $(BIN)/python -m pytest -m "not slow"

# rewrite the snapshot baselines in tests/snapshots after a deliberate visual change
snapshots: $(STAMP)
	@$(BIN)/python -m tests.browser.chromium --ensure >/dev/null
	$(BIN)/python -m pytest tests/browser/test_snapshots.py --update-snapshots

bench: $(STAMP)
	$(BIN)/python -m benchmarks

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
