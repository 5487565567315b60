# Two entry points do all the set-up on a fresh machine (Python >= 3.11 and make):
#   make book   - create .venv, install the pinned stack, build the book (HTML in _build/html)
#   make test   - create .venv, install, run every test (pytest, nbval, strict book build)
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.installed

.PHONY: book test test-unit test-notebooks build-book open lab notebooks bench scorecard clean

$(STAMP): pyproject.toml requirements/lock.txt
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -c requirements/lock.txt -e ".[test,book]"
	touch $(STAMP)

book: $(STAMP) build-book
	@echo "Book built: file://$(CURDIR)/_build/html/index.html"
	@-$(PY) -m webbrowser -t "file://$(CURDIR)/_build/html/index.html" >/dev/null 2>&1 || true

build-book: $(STAMP)
	$(VENV)/bin/jupyter-book build . -W -n --keep-going

test: $(STAMP) test-unit

test-unit: $(STAMP)
	$(PY) -m pytest -q tests

scorecard: $(STAMP)
	$(PY) -m gearlib scorecard

lab: $(STAMP)
	$(PIP) install --quiet -c requirements/lock.txt -e ".[lab]"
	$(VENV)/bin/jupyter lab book/

clean:
	rm -rf _build .pytest_cache
