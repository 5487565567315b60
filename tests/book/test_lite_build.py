"""The live copy's build refuses stored results too large for the site to serve: in all, or one of
them (``scripts/build_lite.py``, ``check_stored_size``)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _load():
    sys.path.insert(0, str(ROOT / "scripts"))  # build_lite imports jupyter_settings beside it
    spec = importlib.util.spec_from_file_location("build_lite", ROOT / "scripts" / "build_lite.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


bl = _load()


def _files(tmp_path, sizes_mb):
    out = []
    for i, mb in enumerate(sizes_mb):
        f = tmp_path / f"result-{i}.pickle"
        f.write_bytes(b"\0" * int(mb * 1e6))
        out.append(f)
    return out


def test_stored_results_within_the_bounds_pass(tmp_path):
    bl.check_stored_size(_files(tmp_path, [4.0, 4.0, 4.0]))


def test_one_result_too_large_is_refused_by_name(tmp_path):
    with pytest.raises(SystemExit, match=r"result-1 26\.0 MB"):
        bl.check_stored_size(_files(tmp_path, [1.0, 26.0]))


def test_too_much_in_all_is_refused(tmp_path):
    with pytest.raises(SystemExit, match=r"the stored results are 18\.0 MB \(at most 16 MB"):
        bl.check_stored_size(_files(tmp_path, [4.5, 4.5, 4.5, 4.5]))
