"""Results a browser cannot recompute in seconds: computed when the book is built, shipped as data.

A chapter that runs live in the browser (Pyodide) calls its slowest studies through
:func:`precomputed`::

    results = precomputed("forensics-search", reconstruction_search, p)

Natively this is exactly ``reconstruction_search(p)``. When the book is built, the environment
variable :data:`RECORD_ENV` names a directory, and each call also writes its result there, tagged
with the call (the function's name, the exact text of its arguments and gearlib's version). The live
copy serves those files beside its pages, and its gearlib wheel carries only their index
(``gearlib._precomputed/index.json``: the site folder and the keys), so that a chapter downloads
the results it loads and no other. In the browser a call whose tag matches loads the stored result
(one synchronous request from the kernel's worker) instead of computing it. A call with other
arguments (a reader who changes a parameter) has another tag and is computed, as natively.

The stored results are produced by the same code as the wheel, in the same build, and a test of the
built site recomputes every one of them natively and compares (``tests/book/test_precomputed_data.py``).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import pickle
import re
import sys
from collections.abc import Callable
from dataclasses import fields, is_dataclass
from importlib import resources
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

__all__ = ["precomputed", "RECORD_ENV", "DATA_PACKAGE", "INDEX_FILE", "call_tag", "stored_result", "same_result"]

T = TypeVar("T")

#: Environment variable naming the directory a build writes the results into.
RECORD_ENV = "GEARLIB_PRECOMPUTE_RECORD"
#: The package of the live copy's wheel that holds the results' index (empty in a source checkout).
DATA_PACKAGE = "gearlib._precomputed"
_KEY = re.compile(r"^[a-z0-9][a-z0-9-]*$")


def _in_browser() -> bool:
    return sys.platform == "emscripten"


def _canonical(obj: Any) -> str:
    """An exact text of a call's argument: floats in hex, arrays by dtype, shape and a hash of their
    bytes, dataclasses by type and fields; a ValueError for what has no exact text."""
    if isinstance(obj, bool) or obj is None or isinstance(obj, (int, str)):
        return repr(obj)
    if isinstance(obj, float):
        return float.hex(obj)
    if isinstance(obj, np.ndarray):
        data = np.ascontiguousarray(obj)
        return f"ndarray({data.dtype.str},{data.shape},{hashlib.sha256(data.tobytes()).hexdigest()})"
    if isinstance(obj, np.generic):
        return _canonical(obj.item())
    if is_dataclass(obj) and not isinstance(obj, type):
        inner = ",".join(f"{f.name}={_canonical(getattr(obj, f.name))}" for f in fields(obj))
        return f"{type(obj).__module__}.{type(obj).__qualname__}({inner})"
    if isinstance(obj, (list, tuple)):
        return f"{type(obj).__name__}[{','.join(_canonical(x) for x in obj)}]"
    if isinstance(obj, dict):
        return "{" + ",".join(f"{_canonical(k)}:{_canonical(v)}" for k, v in sorted(obj.items(), key=lambda kv: repr(kv[0]))) + "}"
    raise ValueError(f"precomputed: an argument of type {type(obj).__name__} has no exact text to tag the call "
                     "with; pass parameters, numbers, strings, arrays or dataclasses of them")


def call_tag(fn: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any]) -> str:
    """The tag of a call: sha256 of the function's qualified name, the exact text of its arguments
    (floats in hex, arrays by the hash of their bytes, dataclasses field by field) and gearlib's version."""
    from . import __version__

    text = f"{fn.__module__}.{fn.__qualname__}|{_canonical(args)}|{_canonical(kwargs)}|{__version__}"
    return hashlib.sha256(text.encode()).hexdigest()


#: The index of the stored results in :data:`DATA_PACKAGE` (written by the live copy's build).
INDEX_FILE = "index.json"


def _site_root() -> str | None:
    """The live site's root URL, from the kernel worker's own address (``<root>/extensions/...``)."""
    import js  # Pyodide's bridge to the browser

    href = str(js.location.href)
    i = href.find("/extensions/")
    return href[:i] if i >= 0 else None


def _download(url: str) -> bytes | None:
    """The bytes at ``url``, by a synchronous request (allowed in the kernel's worker), or None."""
    from js import XMLHttpRequest

    request = XMLHttpRequest.new()
    request.open("GET", url, False)
    request.responseType = "arraybuffer"
    request.send(None)
    return bytes(request.response.to_py()) if request.status == 200 else None


def _stored_bytes(key: str, source: Path | None) -> bytes | None:
    if source is not None:
        path = source / f"{key}.pickle"
        return path.read_bytes() if path.is_file() else None
    try:
        index = json.loads((resources.files(DATA_PACKAGE) / INDEX_FILE).read_text())
    except (FileNotFoundError, ModuleNotFoundError, OSError):
        return None
    root = _site_root() if key in index.get("keys", ()) else None
    return _download(f"{root}/{index['folder']}/{key}.pickle") if root else None


def stored_result(key: str, tag: str, source: Path | None = None) -> tuple[bool, Any]:
    """``(True, result)`` if the stored results hold ``key`` with this tag, else ``(False, None)``.

    ``source``: a folder of ``<key>.pickle`` files; by default the live site's, through the index in
    :data:`DATA_PACKAGE` (in a source checkout there is none: nothing is stored)."""
    data = _stored_bytes(key, source)
    if data is None:
        return False, None
    stored = pickle.loads(data)
    return (True, stored["result"]) if stored.get("tag") == tag else (False, None)


def precomputed(key: str, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
    """``fn(*args, **kwargs)``; in a browser, the result stored for this very call when the book was
    built, if there is one (see the module docstring).

    ``key`` names the result (lower-case letters, digits and hyphens), unique in the book.
    """
    if not isinstance(key, str) or not _KEY.match(key):
        raise ValueError(f"key={key!r} is invalid: lower-case letters, digits and hyphens, e.g. 'forensics-search'")
    tag = call_tag(fn, args, kwargs)
    if _in_browser():
        found, result = stored_result(key, tag)
        if found:
            return result  # type: ignore[no-any-return]
    result = fn(*args, **kwargs)
    record = os.environ.get(RECORD_ENV)
    if record:
        out = Path(record)
        out.mkdir(parents=True, exist_ok=True)
        call = {"module": fn.__module__, "name": fn.__qualname__, "args": args, "kwargs": kwargs}
        payload = {"key": key, "tag": tag, "call": call, "result": result}
        (out / f"{key}.pickle").write_bytes(pickle.dumps(payload, protocol=4))
    return result


def same_result(a: Any, b: Any, rtol: float = 1e-9) -> bool:
    """Whether two results agree: the same structure (dataclasses, mappings, sequences) with equal
    strings and integers, and floats and arrays within ``rtol`` (NaN equal to NaN)."""
    if is_dataclass(a) and not isinstance(a, type):
        return type(a) is type(b) and all(same_result(getattr(a, f.name), getattr(b, f.name), rtol) for f in fields(a))
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(same_result(a[k], b[k], rtol) for k in a)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(same_result(x, y, rtol) for x, y in zip(a, b))
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        x, y = np.asarray(a), np.asarray(b)
        if x.shape != y.shape:
            return False
        if x.dtype.kind in "fc" or y.dtype.kind in "fc":
            return bool(np.allclose(x, y, rtol=rtol, atol=0.0, equal_nan=True))
        return bool(np.array_equal(x, y))
    if isinstance(a, float) or isinstance(b, float):
        fa, fb = float(a), float(b)
        return (math.isnan(fa) and math.isnan(fb)) or fa == fb or math.isclose(fa, fb, rel_tol=rtol, abs_tol=0.0)
    return bool(a == b)
