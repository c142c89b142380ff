# pedimpact: `make serve` opens the dashboard, `make test` runs every check.
# Both create .venv on first use and install the project into it.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp
PORT ?= 5006
PROCS ?= $(shell nproc 2>/dev/null || echo 1)
# `make test` runs the tests without a browser on every core (pytest-xdist; the longest
# start first, tests/conftest.py), then the browser, snapshot and deployment tests (marked
# slow) in one process: on 2 cores two workers' browser tests slowed each other past their
# waits. PARALLEL= runs the first part in one process too
PARALLEL ?= -n auto --dist worksteal

.PHONY: serve serve-class test test-fast test-long test-latest lock snapshots bench clean

CHECK_PYTHON = @$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "pedimpact needs Python 3.11 or newer (found " + sys.version.split()[0] + ")")'

# the environment is what requirements.lock pins (made by `make lock`), the project on top
$(STAMP): pyproject.toml requirements.lock
	$(CHECK_PYTHON)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps -e .
	@touch $(STAMP)

serve: $(STAMP)
	$(BIN)/panel serve dashboard/app.py --address 127.0.0.1 --port $(PORT) \
		--auth-module dashboard/serve_guard.py --show

# a class: PROCS panel processes (one per core) behind nginx on PORT (8080 unless PORT is
# given; `serve`'s 5006 is not taken), see docs/serving.md; Ctrl-C stops them all
serve-class: $(STAMP)
	PROCS=$(PROCS) PORT=$(if $(filter command line environment,$(origin PORT)),$(PORT),8080) \
		PANEL=$(BIN)/panel exec deploy/serve-class.sh

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	@$(BIN)/python -m benchmarks.chromium --ensure >/dev/null
	$(BIN)/python -m pytest -m "not slow" $(PARALLEL)
	$(BIN)/python -m pytest -m slow

# everything but the browser and snapshot tests (marked slow)
test-fast: $(STAMP)
	$(BIN)/python -m pytest -m "not slow" $(PARALLEL)

# the library, dashboard and fuzz tests with fresh random draws and many more examples and steps
test-long: $(STAMP)
	PEDIMPACT_HYPOTHESIS=long $(BIN)/python -m pytest -m "not slow"

# re-resolve requirements.lock from pyproject.toml's bounds (newest releases within them)
lock:
	$(CHECK_PYTHON)
	$(PYTHON) -m venv .venv-lock
	.venv-lock/bin/python -m pip install --quiet pip-tools
	.venv-lock/bin/pip-compile --quiet --upgrade --extra test --strip-extras --no-emit-index-url \
		--no-emit-find-links -o requirements.lock pyproject.toml

# the suite against the newest releases of every dependency, past the pins, in its own
# environment: what moving a pin would bring
test-latest:
	$(CHECK_PYTHON)
	rm -rf .venv-latest && $(PYTHON) -m venv .venv-latest
	.venv-latest/bin/python -m pip install --quiet --upgrade pip
	.venv-latest/bin/python -m pip install --quiet --no-deps -e .
	.venv-latest/bin/python -m pip install --quiet --upgrade numpy scipy param bokeh panel \
		pytest hypothesis ruff playwright pillow
	.venv-latest/bin/python -m pip list 2>/dev/null | grep -iE '^(panel|bokeh|param) '
	.venv-latest/bin/python -m pytest

# rewrite the snapshot baselines in tests/snapshots after a deliberate visual change
snapshots: $(STAMP)
	@$(BIN)/python -m benchmarks.chromium --ensure >/dev/null
	$(BIN)/python -m pytest tests/browser/test_snapshots.py --update-snapshots

bench: $(STAMP)
	$(BIN)/python -m benchmarks

clean:
	rm -rf $(VENV) .venv-lock .venv-latest .pytest_cache .hypothesis
