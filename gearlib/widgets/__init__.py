"""Widget builders: thin ipywidgets wrappers, controls -> parameters -> the same figure functions.

No physics lives here. Each builder returns an ``ipywidgets`` container whose output area holds the
default figure on creation, so the static HTML page shows a complete figure.
"""
