# The book's commands (see README.md). Every target installs what it needs.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
PAPER  ?=
ARGS   ?=
BUILD  := _build
LAB_ARGS ?=
STRICT ?=
TEST_JOBS ?= $(shell nproc 2>/dev/null || echo 2)

CHROMIUM := /usr/bin/chromium
# JupyterLab refuses to start as root ("Running as root is not recommended"): say --allow-root only then
ALLOW_ROOT := $(shell test "$$(id -u)" = 0 && echo --allow-root)
# text files are UTF-8 whatever the user's locale
export PYTHONUTF8 := 1

.PHONY: book test lab reproduce parameters robustness bench install clean chromium

install: $(STAMP)

# create the virtual environment and install the pinned runtime and the library
$(STAMP): environment.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r environment.txt
	$(PY) -m pip install --quiet --no-deps --no-build-isolation -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (mechrepro)" >/dev/null
	touch $(STAMP)

# run the notebooks (all, or PAPER=...) with papermill; ARGS="-p name value" (checked), "--force" (ignore the cache)
reproduce: $(STAMP)
	$(PY) -m mechrepro.reproduce $(PAPER) $(ARGS)

# the parameters of one notebook, with types and defaults: make parameters PAPER=05
parameters: $(STAMP)
	$(PY) -m mechrepro.reproduce --list-parameters $(or $(PAPER),$(error give the paper: make parameters PAPER=05))

# reproduce every paper (unchanged notebooks come from the cache), then build the site from the executed notebooks,
# unless every input of the site is byte for byte what the last site build used (SHA-256 of each file)
SITE_INPUTS := $(BUILD)/executed $(BUILD)/claims $(BUILD)/execution.json $(BUILD)/parameters/changes notebooks book lib data \
               _config.yml _toc.yml environment.txt pyproject.toml
book: $(STAMP)
	$(PY) -m mechrepro.reproduce
	$(PY) -m mechrepro.reproduce --examples --no-progress >/dev/null || echo "note: an example rerun failed (make reproduce ARGS=--examples)"
	@find $(SITE_INPUTS) -type f ! -path '*/__pycache__/*' ! -path '*.egg-info/*' -print0 2>/dev/null | LC_ALL=C sort -z \
	  | xargs -0 sha256sum > $(BUILD)/.site-inputs
	@if test -f $(BUILD)/html/index.html && cmp -s $(BUILD)/.site-inputs $(BUILD)/html/.inputs.sha256; then \
	  echo "site unchanged (same inputs as its last build): $(BUILD)/html/index.html"; \
	else $(PY) -m mechrepro.book && mv $(BUILD)/.site-inputs $(BUILD)/html/.inputs.sha256; fi

# unit tests, the reproduction test (executes every notebook), the book build (warnings as errors),
# then the built site in headless Chromium (offline; screenshots in _build/screenshots)
# Both pytest runs use every core (pytest-xdist). --dist loadfile keeps each test file on one worker: the
# reproduction's tests share one execution of the notebooks (which runs them side by side), the unit tests run
# beside it, and a module's fixtures are computed once. TEST_JOBS=0 runs serially.
test: $(STAMP) chromium
	$(PY) -m pytest -n $(TEST_JOBS) --dist loadfile
	$(PY) -m mechrepro.book
	$(PY) -m pytest -n $(TEST_JOBS) -m browser tests/test_site.py

# Debian's Chromium for the browser test: installed when root (as in CI); otherwise the test is skipped, saying why
chromium:
	@if test -x $(CHROMIUM); then :; \
	elif test "$$(id -u)" = 0; then \
	  apt-get install -y --no-install-recommends chromium >/dev/null || \
	    { apt-get update >/dev/null && apt-get install -y --no-install-recommends chromium >/dev/null; }; \
	else echo "note: $(CHROMIUM) is missing and installing it needs root; the browser test will be skipped" \
	  "(install it once with: sudo apt-get install chromium)"; fi

# JupyterLab on the notebooks, the library importable; LAB_ARGS="--no-browser --port 8890" for more options
lab: $(STAMP)
	$(VENV)/bin/jupyter lab $(ALLOW_ROOT) $(LAB_ARGS) notebooks/

# rerun the notebooks that sweep with 4x robustness_samples into _build/robustness; fails if a verdict changes
robustness: $(STAMP)
	$(PY) -m mechrepro.reproduce --robustness $(PAPER) $(ARGS)

# notebook wall times and benchmark figures, as ratios to references measured in the same run, appended to the
# history in _build/bench.json; a missed target fails the command only with STRICT=1 (a crash always does)
bench: $(STAMP)
	$(PY) benchmarks/run.py $(if $(STRICT),--strict) $(ARGS)

clean:
	rm -rf $(BUILD)
