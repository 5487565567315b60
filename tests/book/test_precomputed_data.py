"""The results the live copy loads instead of recomputing (gearlib.stored_results) are the code's: each
one the built site serves (the folder and keys its gearlib wheel's index names) is recomputed here
natively, by the call it records, and compared. Needs the built site (``make book``); fails, never
skips, without it."""

from __future__ import annotations

import importlib
import json
import os
import pickle
import zipfile
from pathlib import Path

import pytest

from gearlib.stored_results import INDEX_FILE, call_tag, same_result

ROOT = Path(__file__).resolve().parents[2]
HTML_DIR = Path(os.environ.get("BOOK_HTML_DIR", ROOT / "_build" / "html"))


def _index() -> dict:
    wheels = sorted((HTML_DIR / "lite" / "static" / "pyodide").glob("gearlib-*.whl"))
    assert wheels, f"no gearlib wheel in {HTML_DIR / 'lite'}: run `make book`"
    with zipfile.ZipFile(wheels[-1]) as zf:
        names = zf.namelist()
        assert not [n for n in names if n.endswith(".pickle")], "the wheel carries stored results again"
        return json.loads(zf.read(f"gearlib/_precomputed/{INDEX_FILE}"))


INDEX = _index()


def _stored() -> dict[str, dict]:
    folder = HTML_DIR / "lite" / INDEX["folder"]
    served = sorted(p.stem for p in folder.glob("*.pickle"))
    assert served == INDEX["keys"], f"{folder} serves {served}, the wheel's index names {INDEX['keys']}"
    return {key: pickle.loads((folder / f"{key}.pickle").read_bytes()) for key in served}


STORED = _stored()


def test_the_live_copy_stores_the_forensics_searches():
    assert {"forensics-search", "forensics-search-refitted"} <= set(STORED)


@pytest.mark.parametrize("key", sorted(STORED))
def test_a_stored_result_is_what_the_code_computes_now(key):
    stored = STORED[key]
    call = stored["call"]
    fn = getattr(importlib.import_module(call["module"]), call["name"])
    assert stored["tag"] == call_tag(fn, call["args"], call["kwargs"])  # the tag the chapter's call has
    # rtol: a multi-threaded BLAS sums in another order, and the indicators that subtract nearly
    # equal records keep fewer digits (5.6e-8 measured with two OpenBLAS threads, against a build
    # made with one); code that computes something else moves them far more.
    assert same_result(stored["result"], fn(*call["args"], **call["kwargs"]), rtol=1e-6)
