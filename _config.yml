# Jupyter Book 1.x configuration.  Build: jupyter-book build . -W -n --keep-going  (or `make book`)
title: "Friction in a spur-gear pair: an executable reproduction"
author: gearlib contributors
copyright: "2026"
logo: ""

# Build only the files listed in _toc.yml; never read the virtual environment, the build output,
# the tests or the vendored JavaScript as book sources.
only_build_toc_files: true
exclude_patterns:
  - _build
  - .venv
  - README.md
  - tests
  - "**.ipynb_checkpoints"
  - book/_static_vendor
  - book/_static
  - book/_ext
  - scripts
  - gearlib
  - requirements
  - "*.egg-info"
  - ".*"
  - "*.md"

execute:
  # Every notebook is re-run at every build, so a change in gearlib always shows in the book (make test
  # runs each once, in nbval, and builds from the outputs it reproduced: book/_ext/stored_outputs.py).
  execute_notebooks: force
  timeout: 120
  raise_on_error: true
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - book/references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  extra_footer: "Reproduction of Hamad, Brethee &amp; Ibrahim (2021) with the <code>gearlib</code> package. Renders offline."

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""
  thebe: false

latex:
  latex_engine: xelatex

sphinx:
  extra_extensions:
    - sphinx_exercise
    - sphinxcontrib.bibtex
    # the API reference (book/api): pages generated from gearlib's numpydoc docstrings
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
  # book/_ext: live_links (the "run this chapter live" link and the note under every widget), bib_style
  # (author-year labels), page_layout (alt text from captions, table cells labelled for phones).
  local_extensions:
    live_links: book/_ext/
    bib_style: book/_ext/
    page_layout: book/_ext/
    # api_docstrings: plain-text formulas (|a|) kept as written; links to front-door names resolved
    api_docstrings: book/_ext/
    # stored_outputs: BOOK_OUTPUTS=stored (make test) renders the outputs nbval reproduces, not a second run
    stored_outputs: book/_ext/
  config:
    # sphinxcontrib.bibtex is added by Jupyter Book when bibtex_bibfiles is set.
    bibtex_reference_style: author_year
    bibtex_default_style: authoryear
    numfig: true
    math_numfig: true
    math_eqref_format: "Eq. {number}"
    # Offline rendering: scripts/vendor_assets.sh (run by `make book`/`make test`) fetches MathJax,
    # RequireJS and the ipywidgets html-manager into book/_static_vendor/offline/, which is served
    # as _build/html/_static/offline/.  Nothing is loaded from a CDN.
    html_static_path:
      - book/_static_vendor
      - book/_static
    mathjax_path: offline/mathjax/tex-mml-chtml.js
    nb_ipywidgets_js:
      offline/requirejs/require.js: {}
      widget_paths.js: {}  # book/_static: where the embedder's icon fonts are (no 404s)
      offline/html-manager/embed-amd.js: {}
    nb_execution_show_tb: true
    # The API reference: signatures from the code (no type hints repeated: the docstrings give types,
    # units and shapes), members in the order of the source, short names, long signatures one
    # parameter a line (they fit a phone's column).
    autodoc_member_order: bysource
    autodoc_preserve_defaults: true
    autodoc_typehints: none
    add_module_names: false
    maximum_signature_line_length: 60
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    # -n checks every cross-reference; the "type" fields of the docstrings are words (units, shapes,
    # "array_like"), not class names, so only they are not looked up.
    nitpick_ignore_regex:
      - [py:class, ".*"]
