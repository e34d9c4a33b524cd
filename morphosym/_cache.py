"""A small disk cache of the registry's summary, so that ``morphosym list`` answers at once.

The cache holds, per label, the section, verdict and title and, once ``morphosym verify`` has run,
the status of its checks. It is keyed by the package's own source (every ``.py`` file under
``morphosym/``, hashed) and the versions of Python, SymPy, NumPy, SciPy and mpmath, so that any change
to the code or the numerics underneath invalidates it. ``verify`` always recomputes and then writes
the cache; nothing else reads it. The folder is ``$MORPHOSYM_CACHE``, else
``$XDG_CACHE_HOME/morphosym``, else ``~/.cache/morphosym``; a folder that cannot be written is
simply not used.

A fresh install has no cache yet, and building the 122 records for the first ``list`` takes seconds.
The package therefore ships the summary of the unverified registry, ``_registry.json`` (label,
section, verdict, title and the number of checks: what the source alone decides), keyed by the hash
of the source only; ``list`` takes it where no cache is there and the hash is that of the source it
runs, and builds the records otherwise. ``python -m morphosym._ship`` writes it again after a change
to the source (a test fails while it is stale).
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
from functools import cache
from pathlib import Path
from typing import Any

_PACKAGE = Path(__file__).resolve().parent


def folder() -> Path:
    """Where the cache lives (see the module docstring)."""
    if os.environ.get("MORPHOSYM_CACHE"):
        return Path(os.environ["MORPHOSYM_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "morphosym"


@cache
def source_key() -> str:
    """A hash of the package's source files (every ``.py`` file under ``morphosym/``)."""
    digest = hashlib.sha256()
    for path in sorted(_PACKAGE.rglob("*.py")):
        digest.update(str(path.relative_to(_PACKAGE)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:24]


@cache
def key() -> str:
    """A hash of the package's source files and of the versions of what the numerics run on."""
    import mpmath
    import numpy
    import scipy
    import sympy

    digest = hashlib.sha256(source_key().encode())
    versions = (platform.python_version(), sympy.__version__, numpy.__version__, scipy.__version__)
    digest.update(repr((*versions, mpmath.__version__)).encode())
    return digest.hexdigest()[:24]


#: the summary of the unverified registry shipped with the package (see the module docstring)
SHIPPED = _PACKAGE / "_registry.json"


def shipped() -> dict[str, Any] | None:
    """The shipped summary, where it was written from exactly this source; else None."""
    try:
        data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if data.get("source") == source_key() else None


def write_shipped(records: dict[str, dict[str, Any]]) -> None:
    """Write the shipped summary of the unverified registry for the current source."""
    payload = {"source": source_key(), "records": records}
    SHIPPED.write_text(json.dumps(payload, ensure_ascii=False, indent=0) + "\n", encoding="utf-8")


def _path() -> Path:
    return folder() / f"registry-{key()}.json"


def load() -> dict[str, Any] | None:
    """The cached summary for this source and these versions, or None."""
    try:
        data = json.loads(_path().read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if data.get("key") == key() else None


def store(records: dict[str, dict[str, Any]], verified: bool) -> None:
    """Write the summary (``verified``: the check statuses are in it). Silently skipped where the
    cache folder cannot be written."""
    payload = {"key": key(), "verified": verified, "records": records}
    try:
        path = _path()
        path.parent.mkdir(parents=True, exist_ok=True)
        temporary = path.with_suffix(".tmp")
        temporary.write_text(json.dumps(payload, ensure_ascii=False), encoding="utf-8")
        temporary.replace(path)
    except OSError:
        pass
