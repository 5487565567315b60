# Two entry points do all the set-up on a fresh machine (Python >= 3.11 and make; as root, apt-get
# supplies Chromium and npm when they are missing):
#   make book   - create .venv, install the pinned stack, fetch the offline JavaScript, build the
#                 book (HTML in _build/html) and print its path
#   make test   - the same set-up, then every test: pytest on tests/, nbval over book/*.ipynb, the
#                 strict book build (of the outputs nbval reproduced) and the headless-browser check
#                 of every page and of the live copy, offline
SHELL := /bin/bash
# gearlib works on 12 x 12 matrices: a multi-threaded BLAS only adds thread start-up cost and, with
# several processes on two cores, slows the solvers 5-15 times. Exported to every kernel started here.
export OPENBLAS_NUM_THREADS := 1
export OMP_NUM_THREADS := 1
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.installed
HTML := _build/html

.PHONY: book test test-book-checks test-precomputed test-unit test-oldest test-notebooks views lite serve test-live test-book test-browser build-book vendor chromium \
        placeholders open lab lab-reset notebooks bench scorecard clean derived book-student test-layout test-student \
        pdf test-pdf test-static test-pages system-deps

$(STAMP): pyproject.toml requirements/lock.txt
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -c requirements/lock.txt -e ".[test,book]"
	touch $(STAMP)

# BOOK_ORDER: the live copy after the build (it serves the build's stored results), even with make -j.
book: $(STAMP)
	@$(MAKE) --no-print-directory BOOK_ORDER=1 build-book lite
	@echo "Book built: file://$(CURDIR)/$(HTML)/index.html (static pages); the live chapters need http: make serve"
	@-$(PY) -m webbrowser -t "file://$(CURDIR)/$(HTML)/index.html" >/dev/null 2>&1 || true

# In `make test` and `make test-book` (BOOK_ORDER set) the build comes first in one graph, so
# that each check of the built book starts as soon as what it reads is built, beside the others.
# The live copy needs the stored results of an execution of every chapter: the build's, or in
# `make test` (BOOK_OUTPUTS=stored, the build rendering the stored outputs) nbval's.
ifdef BOOK_ORDER
ifeq ($(BOOK_OUTPUTS),stored)
lite: test-notebooks
# The live check takes longest: the oldest stack's tests and the other checks of the built book wait
# for the live copy (order only), so that make gives the place nbval frees to the live copy's build,
# not to them; the unit tests fill the other place while nbval runs.
test-pages book-student test-oldest: | lite
else
lite: build-book
endif
test-live test-precomputed: lite
test-pages test-browser test-layout test-student: build-book
endif

# The in-browser version (JupyterLite + Pyodide 0.27.7, offline) in $(HTML)/lite, from the chapter
# views and a gearlib wheel of this checkout; every file verified against pinned hashes
# (scripts/build_lite.py). Its own venv: requirements/lite.txt, exact versions, --no-deps.
LITE_VENV := .venv-lite
LITE_STAMP := $(LITE_VENV)/.installed
$(LITE_STAMP): requirements/lite.txt
	rm -rf $(LITE_VENV)
	$(PYTHON) -m venv $(LITE_VENV)
	$(LITE_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(LITE_VENV)/bin/python -m pip install --quiet --no-deps -r requirements/lite.txt
	$(LITE_VENV)/bin/python -m pip check
	touch $@

lite: $(LITE_STAMP) views system-deps
	$(LITE_VENV)/bin/python scripts/build_lite.py --views $(VIEWS) --site $(HTML)/lite --precomputed $(PRECOMPUTED)

# JupyterLite does not run from file://: serve the built book on 127.0.0.1.
serve:
	@test -f $(HTML)/lite/index.html || $(MAKE) book
	@echo "Serving the book at http://127.0.0.1:8000/  (Ctrl-C stops)"
	$(PY) -m http.server --bind 127.0.0.1 --directory $(HTML) 8000

# MathJax, RequireJS and the ipywidgets html-manager, fetched from the npm registry into the
# git-ignored book/_static_vendor/ so that the built pages need no internet (see _config.yml).
vendor: system-deps
	scripts/vendor_assets.sh

# Strict build: every notebook re-executed (execute_notebooks: force), every page re-read (--all),
# any warning fails the build (-W -n), all warnings reported at once (--keep-going).
# The build records the results the live copy loads instead of recomputing (gearlib.precomputed)
# into $(PRECOMPUTED); scripts/build_lite.py serves them beside the live copy.
# BOOK_OUTPUTS=stored (make test): the stored outputs are rendered, not re-executed
# (book/_ext/stored_outputs.py), because nbval runs every chapter, reproduces every stored output
# and records the stored results; the build is as strict otherwise.
PRECOMPUTED := _build/precomputed
RECORD := rm -rf $(PRECOMPUTED); export GEARLIB_PRECOMPUTE_RECORD=$(CURDIR)/$(PRECOMPUTED)
build-book: $(STAMP) vendor
	@start=$$(date +%s); \
	if [ "$(BOOK_OUTPUTS)" != stored ]; then $(RECORD); fi; \
	BOOK_OUTPUTS=$(BOOK_OUTPUTS) $(VENV)/bin/jupyter-book build --all . -W -n --keep-going || exit 1; \
	echo "book build ($(if $(BOOK_OUTPUTS),$(BOOK_OUTPUTS) outputs,executed)): $$(( $$(date +%s) - start )) s"

# The student edition: the same book without the exercise solutions, in _build/student/html (the
# default book in $(HTML) keeps them). scripts/student_edition.py strips the solutions from copies of
# the sources and builds them with _config.yml plus a few overrides: the stored outputs (no
# re-execution), no live copy and so no "run live" links. Checked by tests/book/test_student_edition.py.
STUDENT := _build/student
book-student: $(STAMP) vendor
	$(PY) scripts/student_edition.py --out $(STUDENT)
	@echo "Student edition built: file://$(CURDIR)/$(STUDENT)/html/index.html"

# Every test, two at a time (the project's machine has two cores), in one graph. Every chapter is
# executed once: nbval runs first, reproducing every stored output and recording the live copy's
# stored results, beside the book build, which renders those stored outputs (BOOK_OUTPUTS=stored).
# The live copy is built after nbval and its live check starts then; the unit tests, the oldest
# stack, the checks of the static pages, of the student and print editions and of the stored
# results take the other place as it frees. --output-sync keeps each report in one piece.
# The installs are in the graph too: the oldest stack's and the live copy's venvs are made beside .venv's.
test:
	$(MAKE) -j2 --output-sync=target BOOK_ORDER=1 BOOK_OUTPUTS=stored \
	    $(STAMP) test-notebooks build-book test-book-checks test-unit test-oldest

# tests/book included (its checks of the built pages and of the live copy run in their own targets).
test-unit: $(STAMP)
	$(PY) -m pytest -q tests --ignore=tests/book/test_book_browser.py --ignore=tests/book/test_live_book.py \
	    --ignore=tests/book/test_book_layout.py --ignore=tests/book/test_student_edition.py \
	    --ignore=tests/book/test_precomputed_data.py --ignore=tests/book/test_print_edition.py

# The oldest stack pyproject.toml's lower bounds admit (requirements/oldest.txt): Python 3.12 with the
# numerics of the in-browser Pyodide 0.27 stack (numpy 2.0.2, scipy 1.14.1, matplotlib 3.8.4,
# sympy 1.13.3). The unit tests run there too, so a lower bound that is false fails the tests.
OLDEST_VENV := .venv-oldest
OLDEST_STAMP := $(OLDEST_VENV)/.installed
$(OLDEST_STAMP): pyproject.toml requirements/oldest.txt
	rm -rf $(OLDEST_VENV)
	"$$(scripts/find_python.sh 3.12)" -m venv $(OLDEST_VENV)
	$(OLDEST_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(OLDEST_VENV)/bin/python -m pip install --quiet --only-binary=:all: -r requirements/oldest.txt
	$(OLDEST_VENV)/bin/python -m pip install --quiet --no-deps -e .
	$(OLDEST_VENV)/bin/python -m pip check
	touch $@

# gearlib's tests only: tests/book needs the book's stack (nbformat, the built pages) and draws
# with the main stack's Matplotlib.
test-oldest: $(OLDEST_STAMP)
	$(OLDEST_VENV)/bin/python -m pytest -q -p no:cacheprovider tests --ignore=tests/book

# Every stored notebook output must be reproduced by a fresh run, numbers to 5 significant digits
# (tests/book/nbval_numbers.py); only widget and timing cells are tagged nbval-ignore-output, each with
# its reason in the cell's metadata. book/ is given explicitly; _build is never collected. The run
# records the stored results of the live copy (gearlib.precomputed), as the build does.
test-notebooks: $(STAMP)
	$(RECORD); $(PY) -m pytest -q -p no:cacheprovider -p tests.book.nbval_numbers --nbval book/ \
	    --nbval-sanitize-with tests/book/nbval_sanitize.cfg --nbval-cell-timeout=300 \
	    -o norecursedirs="_static_vendor _build .* *.egg-info"

test-book:
	$(MAKE) -j2 --output-sync=target BOOK_ORDER=1 test-book-checks

test-book-checks: test-live test-precomputed test-static

# The checks of the built pages (not live), one after another beside test-live.
test-static: test-pages test-student test-pdf

# The browser and layout checks in one run: they share each page load (tests/book/conftest.py).
test-pages: $(STAMP) chromium
	@test -f $(HTML)/index.html || $(MAKE) build-book
	$(PY) -m pytest -q -p no:cacheprovider tests/book/test_book_browser.py tests/book/test_book_layout.py

# Every chapter opened live in headless Chromium (only 127.0.0.1 reachable): Run All clicked at once,
# a slider moved (tests/book/test_live_book.py).
test-live: $(STAMP) chromium
	@test -f $(HTML)/lite/index.html || $(MAKE) lite
	$(PY) -m pytest -q -p no:cacheprovider tests/book/test_live_book.py

# Every result the live copy loads (its gearlib wheel) recomputed natively and compared.
test-precomputed: $(STAMP)
	@test -f $(HTML)/lite/index.html || $(MAKE) lite
	$(PY) -m pytest -q -p no:cacheprovider tests/book/test_precomputed_data.py

# Headless Chromium, network blocked, over every page of the built book (builds it if missing).
test-browser: $(STAMP) chromium
	@test -f $(HTML)/index.html || $(MAKE) build-book
	$(PY) -m pytest -q -p no:cacheprovider tests/book/test_book_browser.py

# Every page at 1280 px and at 400 px in headless Chromium: nothing wider than its column, figure text
# at least as large as the body text (tests/book/test_book_layout.py, tests/book/layout_probe.py).
test-layout: $(STAMP) chromium
	@test -f $(HTML)/index.html || $(MAKE) build-book
	$(PY) -m pytest -q -p no:cacheprovider tests/book/test_book_layout.py

# The student edition built from the same sources has no solution anywhere, the default build all of them.
test-student: book-student
	$(PY) -m pytest -q -p no:cacheprovider tests/book/test_student_edition.py

# The print edition for handouts: the student edition's pages (no solutions, no live links) printed
# on A4 by headless Chromium with book/_static/print.css, one PDF a chapter and book.pdf, in
# $(PDF_DIR) (scripts/print_edition.py; a page whose text runs past the column fails it).
PDF_DIR := _build/pdf
pdf: book-student chromium
	$(PY) scripts/print_edition.py --html $(STUDENT)/html --out $(PDF_DIR)
	@echo "Print edition: file://$(CURDIR)/$(PDF_DIR)/book.pdf"

# Every chapter's PDF against its page: pages, figures, no text off the page, no solution.
test-pdf: pdf
	$(PY) -m pytest -q -p no:cacheprovider tests/book/test_print_edition.py

chromium: system-deps

# npm (the offline JavaScript, the live copy) and Chromium (the browser checks, the print edition)
# from apt-get where missing, in one call: two apt-gets at once, as make -j2 would start them, fail
# on dpkg's lock.
system-deps:
	@missing=""; command -v npm >/dev/null || missing="npm"; \
	command -v chromium >/dev/null || missing="$$missing chromium"; \
	if [ -n "$$missing" ]; then apt-get update && apt-get install -y $$missing; fi

# Re-execute every chapter in place (after a change in gearlib), storing outputs and widget state.
notebooks: $(STAMP)
	$(PY) scripts/execute_notebooks.py book/*.ipynb

# A placeholder notebook for every chapter of _toc.yml that does not exist yet (never overwrites).
placeholders: $(STAMP)
	$(PY) scripts/placeholder_chapters.py

# Regenerate gearlib/model/_derived.py, the numeric form of the SymPy derivation (gearlib.model.codegen), after a
# change to gearlib/model/equations.py; tests/test_derived_cache.py fails until it is current.
derived: $(STAMP)
	$(PY) -m gearlib.model.codegen

scorecard: $(STAMP)
	$(PY) -m gearlib scorecard

# Speed of the periodic solver against time integration (a plain script; results in benchmarks/README.md).
bench: $(STAMP)
	$(PY) benchmarks/bench_steady_state.py

# JupyterLab on the chapters' views (below): installed once into .venv (no editable reinstall of
# gearlib), the views trusted (so their figures and widget views show on opening), widget state saved
# with the notebook, and --allow-root only when run as root. Saving a view changes no tracked file.
LAB_STAMP := $(VENV)/.lab-installed
LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings/overrides.json
$(LAB_STAMP): $(STAMP) requirements/lock.txt scripts/jupyter_settings.py
	$(PIP) install --quiet -c requirements/lock.txt jupyterlab
	$(PY) scripts/jupyter_settings.py $(LAB_SETTINGS)
	touch $@

# The reader's copies live in $(LAB_WORK)/ (git-ignored, kept by make clean): a chapter is copied
# there from the views only if the reader has no copy yet, so saved work is never overwritten;
# `make lab-reset CHAPTER=spectra` deletes one copy, and the next `make lab` brings the original back.
LAB_WORK := workspace
lab: $(LAB_STAMP) views
	@mkdir -p $(LAB_WORK)
	@for f in $(VIEWS)/*.ipynb; do n=$$(basename $$f); \
	  if [ -e $(LAB_WORK)/$$n ]; then echo "kept your copy of $$n (make lab-reset CHAPTER=$${n%.ipynb} restores the original)"; \
	  else cp $$f $(LAB_WORK)/$$n && $(VENV)/bin/jupyter trust $(LAB_WORK)/$$n; fi; done
	$(VENV)/bin/jupyter lab $$( [ "$$(id -u)" = 0 ] && echo --allow-root ) $(LAB_WORK)/

lab-reset:
	@test -n "$(CHAPTER)" || { echo "usage: make lab-reset CHAPTER=spectra (a chapter's file name without .ipynb)"; exit 2; }
	@test -e $(LAB_WORK)/$(CHAPTER).ipynb || { echo "no copy of $(CHAPTER).ipynb in $(LAB_WORK)/"; exit 2; }
	rm $(LAB_WORK)/$(CHAPTER).ipynb
	@echo "removed your copy; make lab opens the original $(CHAPTER).ipynb again"

# The chapters as JupyterLab and JupyterLite show them (scripts/chapter_views.py): prose numbers,
# figures, exercises and references rendered from the stored outputs, the glue bookkeeping removed.
# Build products in _build/views; the chapter sources in book/ stay the one source.
VIEWS := _build/views
views: $(STAMP)
	$(PY) scripts/chapter_views.py $(VIEWS)

clean:
	rm -rf _build .pytest_cache book/_static_vendor .cache $(OLDEST_VENV) $(LITE_VENV)
