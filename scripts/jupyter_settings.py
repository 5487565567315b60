"""Settings overrides for the JupyterLab and JupyterLite front ends the chapters open in.

Used by ``scripts/build_lite.py`` (the live site's ``overrides.json``) and by ``make lab``
(``.venv/share/jupyter/lab/settings/overrides.json``), so both front ends behave alike:

* no check for news or updates (it would reach jupyter.org);
* widget state saved with the notebook (``make lab``);
* the arrow keys reach a focused slider. In command mode JupyterLab binds the four arrow keys to
  cell and heading navigation for *any* focused element inside the notebook
  (``.jp-Notebook.jp-mod-commandMode:not(.jp-mod-readWrite) :focus``), in the capture phase, so a
  focused ipywidgets slider never sees them. Those bindings are disabled and bound again for the
  notebook and its cells only: navigation works as before, and a focused slider moves by its step.

Usage: ``python scripts/jupyter_settings.py OUT.json`` writes the ``make lab`` overrides.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

_COMMAND_MODE = ".jp-Notebook.jp-mod-commandMode:not(.jp-mod-readWrite)"
_ARROW_COMMANDS = {
    "ArrowDown": "notebook:move-cursor-down",
    "ArrowUp": "notebook:move-cursor-up",
    "ArrowLeft": "notebook:move-cursor-heading-above-or-collapse",
    "ArrowRight": "notebook:move-cursor-heading-below-or-expand",
}
#: Where the arrows still navigate: the notebook itself or a cell has the focus, not a widget.
NAVIGATION_SELECTORS = (f"{_COMMAND_MODE}:focus", f"{_COMMAND_MODE} .jp-Cell:focus")


def arrow_key_shortcuts() -> list[dict]:
    """The defaults disabled, then bound again to :data:`NAVIGATION_SELECTORS`."""
    out = []
    for key, command in _ARROW_COMMANDS.items():
        out.append({"command": command, "keys": [key], "selector": f"{_COMMAND_MODE} :focus", "disabled": True})
        out += [{"command": command, "keys": [key], "selector": s} for s in NAVIGATION_SELECTORS]
    return out


def overrides(*, save_widget_state: bool) -> dict:
    settings = {
        "@jupyterlab/apputils-extension:notification": {"checkForUpdates": False, "fetchNews": "false"},
        "@jupyterlab/shortcuts-extension:shortcuts": {"shortcuts": arrow_key_shortcuts()},
    }
    if save_widget_state:
        settings["@jupyter-widgets/jupyterlab-manager:plugin"] = {"saveState": True}
    return settings


if __name__ == "__main__":
    out = Path(sys.argv[1])
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(overrides(save_widget_state=True), indent=2) + "\n")
