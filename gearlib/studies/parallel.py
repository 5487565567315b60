"""The independent points of a parameter study, run on any :class:`concurrent.futures.Executor`.

Every study of gearlib (speed sweeps, stability maps, stiffness and identification scans, the damping
study, the friction-variant study, crack-depth sweeps) takes ``executor=None`` and runs serially by default. Pass a
``concurrent.futures.ProcessPoolExecutor`` to use the cores of a laptop, or a Dask cluster's executor
(``distributed.Client(...).get_executor()``) to use a cluster: the study hands its points to
``executor.map`` and assembles the results in order, so the result is the same whichever runs it.

The point functions are module-level functions of picklable arguments (parameter objects, floats),
as a process pool needs. A point that fails raises its exception in the caller, as ``map`` does.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from concurrent.futures import Executor
from typing import Any, TypeVar

__all__ = ["map_points"]

R = TypeVar("R")


def map_points(fn: Callable[..., R], *iterables: Iterable[Any], executor: Executor | None = None) -> list[R]:
    """``[fn(*args) for args in zip(*iterables)]``, on ``executor`` if one is given.

    Raises
    ------
    TypeError
        ``executor`` is neither None nor a :class:`concurrent.futures.Executor` (a Dask ``Client``
        is not one: pass ``client.get_executor()``).
    """
    if executor is None:
        return [fn(*args) for args in zip(*iterables)]
    if not isinstance(executor, Executor):
        raise TypeError(
            f"executor={executor!r} is invalid: a concurrent.futures.Executor or None "
            "(for a Dask client pass client.get_executor())")
    return list(executor.map(fn, *iterables))
