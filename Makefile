# Set-up and entry points.  Every target creates or reuses .venv and installs the package.
#
# .venv is installed from requirements/lock.txt, the versions the test suite passed on (Python
# 3.11, linux x86_64, extras test, parallel, adcp and docs), and the package on top without
# dependencies.  The lock is written by uv (`uv pip compile`), kept in a venv of its own,
# .venv-tools, outside the locked set:
#   make lock      re-resolve after a change in pyproject.toml, keeping the pins that still fit
#   make upgrade   move the lock to the newest releases, install .venv anew from it, run the suite
#   make lowest    run the suite on the lowest versions pyproject.toml allows (see below)
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
LOCK   := requirements/lock.txt
TOOLS  := .venv-tools
UV     := $(TOOLS)/bin/uv
# The extras of the lock.
EXTRAS := test parallel adcp docs
# One resolution for the machine the lock is for; $(1) the extras.
COMPILE = $(UV) pip compile pyproject.toml $(foreach e,$(1),--extra $(e)) \
          --python-version 3.11 --python-platform x86_64-unknown-linux-gnu --quiet

.PHONY: venv test slow demo paper bench lint docs docs-nogallery lock upgrade lowest lowest-core \
        lowest-adcp clean

$(STAMP): pyproject.toml $(LOCK)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r $(LOCK)
	$(PY) -m pip install --quiet --no-deps -e .
	$(PY) -m pip check || { echo "$(LOCK) does not meet pyproject.toml: run make lock"; exit 1; }
	touch $(STAMP)

venv: $(STAMP)

test: $(STAMP)
	$(PY) -m pytest -q -n auto --dist loadfile

slow: $(STAMP)
	$(PY) -m pytest -q -m slow

demo: $(STAMP)
	$(VENV)/bin/estuarywaves demo

paper: $(STAMP)
	$(PY) examples/model_currents.py

bench: $(STAMP)
	$(PY) benchmarks/run_benchmarks.py

lint: $(STAMP)
	$(VENV)/bin/ruff check src tests examples benchmarks docs conftest.py

# The site, into docs/_build/html: warnings are errors, internal links are checked.  `docs`
# executes the gallery (each example in its quick mode, docs/_ext/ew_docs/gallery.py);
# `docs-nogallery` builds every page without running the examples.
SPHINXBUILD := $(VENV)/bin/sphinx-build -W --keep-going -q -j auto
docs: $(STAMP)
	MPLBACKEND=Agg $(SPHINXBUILD) -b html docs docs/_build/html

docs-nogallery: $(STAMP)
	$(SPHINXBUILD) -b html -D plot_gallery=0 docs docs/_build/html-nogallery

$(UV):
	$(PYTHON) -m venv $(TOOLS)
	$(TOOLS)/bin/python -m pip install --quiet uv

lock: $(UV)
	$(call COMPILE,$(EXTRAS)) -o $(LOCK)

upgrade: $(UV)
	$(call COMPILE,$(EXTRAS)) --upgrade -o $(LOCK)
	rm -rf $(VENV)
	$(MAKE) test

# The lowest versions: each direct dependency at its lower bound in pyproject.toml, what they
# pull in at its newest (uv's --resolution lowest-direct).  That lock is compiled afresh on each
# run and not committed, so that the run checks the bounds as they stand in pyproject.toml;
# the one a run used is left in its venv as lock.txt.  Two sets, each in a new venv: without
# the adcp extra (.venv-lowest-core), which holds the core bounds (numpy 1.24.1, pandas 2.0, ...),
# and with it (.venv-lowest-adcp), where mhkit 1.1 itself needs numpy 2.0, pandas 2.2,
# xarray 2024.6 and more.  Both run (make -k); the target fails if either does.
lowest-core: LOWEST_EXTRAS := test parallel
lowest-adcp: LOWEST_EXTRAS := test parallel adcp

lowest:
	$(MAKE) -k lowest-core lowest-adcp

lowest-core lowest-adcp: $(UV)
	rm -rf .venv-$@
	$(PYTHON) -m venv .venv-$@
	$(call COMPILE,$(LOWEST_EXTRAS)) --resolution lowest-direct -o .venv-$@/lock.txt
	.venv-$@/bin/python -m pip install --quiet -r .venv-$@/lock.txt
	.venv-$@/bin/python -m pip install --quiet --no-deps -e .
	.venv-$@/bin/python -m pip check
	.venv-$@/bin/python -m pytest -q

clean:
	rm -rf docs/_build docs/auto_examples docs/api $(VENV) .venv-lowest-core .venv-lowest-adcp $(TOOLS) build *.egg-info src/*.egg-info \
	       .pytest_cache
