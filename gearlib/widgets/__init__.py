"""Widget builders: thin ipywidgets wrappers, controls -> parameters -> the same figure functions.

No physics lives here. Each builder returns an ``ipywidgets`` container whose output area holds the
default figure on creation, so the static HTML page shows a complete figure.
"""

try:
    import ipywidgets  # noqa: F401
    import matplotlib  # noqa: F401
except ImportError as exc:  # pragma: no cover - exercised in a subprocess by the tests
    raise ImportError(
        "gearlib.widgets needs ipywidgets and matplotlib, which the model core does not: "
        "pip install 'gearlib[widgets]'"
    ) from exc
