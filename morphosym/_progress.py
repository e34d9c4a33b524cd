"""Progress on stderr for the long commands (verify, list --check, build, mutants)."""

from __future__ import annotations

import sys
from collections.abc import Callable


def progress(total: int, what: str, prefix: str = "morphosym") -> Callable[[str], None]:
    """A progress report on stderr: a bar (tqdm) on a terminal, a line every tenth of the way else."""
    if sys.stderr.isatty():
        try:
            from tqdm import tqdm
        except ImportError:  # pragma: no cover - tqdm is a dependency
            tqdm = None
        if tqdm is not None:
            bar = tqdm(total=total, desc=what, unit="record", file=sys.stderr, leave=False)

            def advance(_: str) -> None:
                bar.update(1)
                if bar.n >= total:
                    bar.close()

            return advance
    state = {"done": 0}
    step = max(1, total // 10)

    def report(_: str) -> None:
        state["done"] += 1
        if state["done"] % step == 0 or state["done"] == total:
            print(f"{prefix}: {what}: {state['done']}/{total}", file=sys.stderr, flush=True)

    return report
