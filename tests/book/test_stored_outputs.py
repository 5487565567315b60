"""book/_ext/stored_outputs.py: ``BOOK_OUTPUTS=stored`` (make test) switches the build's execution off;
unset, the build executes every chapter as ``_config.yml`` says; any other value is refused."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]


def _extension():
    spec = importlib.util.spec_from_file_location("stored_outputs", ROOT / "book" / "_ext" / "stored_outputs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _mode_after(monkeypatch, value):
    ext = _extension()
    if value is None:
        monkeypatch.delenv(ext.ENV, raising=False)
    else:
        monkeypatch.setenv(ext.ENV, value)
    config = SimpleNamespace(nb_execution_mode="force")
    ext._stored_outputs(None, config)
    return config.nb_execution_mode


def test_the_book_executes_unless_told_to_render_the_stored_outputs(monkeypatch):
    assert _mode_after(monkeypatch, None) == "force"
    assert _mode_after(monkeypatch, "") == "force"
    assert _mode_after(monkeypatch, "stored") == "off"
    with pytest.raises(ValueError, match="BOOK_OUTPUTS='yes' is invalid.*'stored'"):
        _mode_after(monkeypatch, "yes")


def test_the_extension_is_loaded_and_the_config_executes():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert config["sphinx"]["local_extensions"]["stored_outputs"] == "book/_ext/"
    assert config["execute"]["execute_notebooks"] == "force"


def test_make_test_builds_from_the_stored_outputs_and_make_book_executes():
    makefile = (ROOT / "Makefile").read_text()
    test_recipe = makefile.split("\ntest:\n", 1)[1].split("\n\n", 1)[0]
    assert "BOOK_OUTPUTS=stored" in test_recipe and "test-notebooks" in test_recipe
    book_recipe = makefile.split("\nbook: ", 1)[1].split("\n\n", 1)[0]
    assert "BOOK_OUTPUTS" not in book_recipe
