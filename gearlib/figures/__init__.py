"""Figure functions: one per figure of the paper (and of the book), grouped by chapter topic.

Every function takes a result or parameters and an optional Matplotlib ``Axes``/``Figure`` and
returns the ``Figure``. They draw; they compute nothing the model core does not already provide.
The widgets' views in :mod:`gearlib.figures.response_views` are the exception to "one call, one
figure": built once, they update their figure in place on every slider move.
"""

try:
    import matplotlib  # noqa: F401
except ImportError as exc:  # pragma: no cover - exercised in a subprocess by the tests
    raise ImportError(
        "gearlib.figures needs matplotlib, which the model core does not: pip install 'gearlib[figures]'"
    ) from exc
