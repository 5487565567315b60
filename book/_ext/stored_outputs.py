"""Sphinx extension: build the book from the notebooks' stored outputs when ``BOOK_OUTPUTS=stored``.

``_config.yml`` re-executes every chapter at every build (``execute_notebooks: force``), so that
``make book`` always shows what the code now computes. ``make test`` executes every chapter once,
in nbval, which fails unless a fresh run reproduces each stored output; it then builds the pages
from those stored outputs (the same strict build, ``-W -n``) instead of running every chapter a
second time. The environment variable is read here because Jupyter Book takes its execution mode
from ``_config.yml`` only.
"""

from __future__ import annotations

import os
from typing import Any

#: The environment variable, and the one value that switches execution off.
ENV = "BOOK_OUTPUTS"
STORED = "stored"


def _stored_outputs(app: Any, config: Any) -> None:
    value = os.environ.get(ENV, "")
    if value not in ("", STORED):
        raise ValueError(f"{ENV}={value!r} is invalid: leave it unset (execute every chapter) or set it to {STORED!r}")
    if value == STORED:
        config.nb_execution_mode = "off"  # read by myst-nb at builder-inited, after this


def setup(app: Any) -> dict[str, Any]:
    app.connect("config-inited", _stored_outputs)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
