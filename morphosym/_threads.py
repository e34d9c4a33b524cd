"""One BLAS thread while the registry is verified.

The checks solve many small linear problems (collocation matrices of 17 rows, Gauss-Legendre
eigenvalue problems of 64): OpenBLAS would split each over every core, and with one verifying process
per core its threads wait on each other (on a 2-core machine, a 64-point ``eigvalsh`` took 10.9 ms
with two BLAS threads against 0.16 ms with one). :func:`one_blas_thread` sets the OpenBLAS libraries
loaded in this process (numpy's and scipy's) to one thread, and back on exit; where none is found
(another BLAS, or no ``/proc``) it does nothing. The numbers are the same either way: the thread
count only splits the work.
"""

from __future__ import annotations

import contextlib
import ctypes
from collections.abc import Iterator
from functools import cache
from pathlib import Path

#: the setters and getters of the OpenBLAS builds that numpy and scipy ship, then a plain OpenBLAS
_NAMES = (
    ("scipy_openblas_set_num_threads64_", "scipy_openblas_get_num_threads64_"),
    ("scipy_openblas_set_num_threads", "scipy_openblas_get_num_threads"),
    ("openblas_set_num_threads64_", "openblas_get_num_threads64_"),
    ("openblas_set_num_threads", "openblas_get_num_threads"),
)


def _loaded_openblas() -> list[str]:
    try:
        maps = Path("/proc/self/maps").read_text()
    except OSError:
        return []
    paths = {line.split()[-1] for line in maps.splitlines() if "/" in line}
    return sorted(p for p in paths if p.startswith("/") and "openblas" in Path(p).name.lower() and ".so" in p)


@cache
def _controls(paths: tuple[str, ...]) -> tuple[tuple[object, object], ...]:
    found = []
    for path in paths:
        try:
            library = ctypes.CDLL(path)
        except OSError:
            continue
        for setter, getter in _NAMES:
            if hasattr(library, setter) and hasattr(library, getter):
                set_, get = getattr(library, setter), getattr(library, getter)
                set_.argtypes, set_.restype, get.restype = [ctypes.c_int], None, ctypes.c_int
                found.append((set_, get))
                break
    return tuple(found)


def set_blas_threads(threads: int) -> list[int]:
    """Set every loaded OpenBLAS to ``threads`` threads; returns the previous counts."""
    previous = []
    for set_, get in _controls(tuple(_loaded_openblas())):
        previous.append(int(get()))  # type: ignore[operator]
        set_(threads)  # type: ignore[operator]
    return previous


_DEPTH = [0]  #: how many :func:`one_blas_thread` blocks enclose the running code


@contextlib.contextmanager
def one_blas_thread() -> Iterator[None]:
    """Inside the block, the loaded OpenBLAS libraries run on one thread (see the module docstring);
    a block inside another costs nothing (the libraries are looked up once, by the outermost)."""
    if _DEPTH[0]:
        yield
        return
    _DEPTH[0] += 1
    try:
        with _one_thread():
            yield
    finally:
        _DEPTH[0] -= 1


@contextlib.contextmanager
def _one_thread() -> Iterator[None]:
    controls = _controls(tuple(_loaded_openblas()))
    previous = [int(get()) for _, get in controls]  # type: ignore[operator]
    for set_, _ in controls:
        set_(1)  # type: ignore[operator]
    try:
        yield
    finally:
        for (set_, _), count in zip(controls, previous, strict=True):
            set_(count)  # type: ignore[operator]
