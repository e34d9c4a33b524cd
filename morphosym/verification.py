"""Verifying the registry: each record's outcome, the parallel verifier, and the records as data.

``morphosym verify``, ``morphosym build`` (the PDF and the web book) and the tests verify through this
module; the faces only show what it found. A record's :class:`Outcome` holds its step checks, its
conclusion, its agreement with the chapter's print and its numeric checks; :func:`verify_all` computes
them for the whole registry in worker processes and seeds the records' caches with them, so that
rendering costs nothing more. :func:`verification_record` and :func:`errata_records` are the JSON
that ``verify --json`` and ``build`` write; :func:`totals` the counts that ``verify`` prints.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from ._checks import Verification
from ._derivation import Derivation, StepCheck, chapter, remember
from .notation import TOO_LONG, latex, pretty

__all__ = [
    "Outcome",
    "errata_markdown",
    "errata_records",
    "outcome",
    "totals",
    "verification_record",
    "verify_all",
]


@dataclass(frozen=True)
class Outcome:
    """One record verified: its step checks, its numeric checks, and its agreement with the print."""

    label: str
    steps: tuple[StepCheck, ...]
    verification: Verification
    agrees: bool
    conclusion: StepCheck

    @property
    def consistent(self) -> bool:
        """The verdict matches the comparison with the print (an erratum must disagree; a derived
        result has no print to agree with)."""
        verdict = chapter[self.label].verdict
        if verdict == "derived":
            return not self.agrees
        return self.agrees == (verdict in ("agrees", "definition", "ambiguous"))

    @property
    def ok(self) -> bool:
        """Consistent, every step verified, the last step the result, and every check passed."""
        return (
            self.consistent
            and all(s.passed for s in self.steps)
            and self.conclusion.passed
            and self.verification.passed
        )


def outcome(label: str) -> Outcome:
    """Verify one record: steps, conclusion, printed form and numeric checks."""
    d = chapter[label]
    verification = d.check() if d.checks else Verification(label, ())
    return Outcome(label, d.verify_steps(), verification, d.agrees_with_printed(), d.verify_conclusion())


def _warm_worker() -> None:
    """Each worker: one BLAS thread (the workers already use the cores; see :mod:`._threads`)."""
    from ._threads import set_blas_threads

    set_blas_threads(1)


def _load_numerics() -> None:
    """Import the numerics the checks call, so that their libraries are loaded (and their BLAS set to
    one thread) before the first check, and a forked worker inherits them."""
    import scipy.integrate
    import scipy.linalg
    import scipy.optimize
    import scipy.special  # noqa: F401


def verify_all(
    jobs: int | None = None,
    progress: Callable[[str], None] | None = None,
    labels: list[str] | None = None,
) -> dict[str, Outcome]:
    """Verify every record (steps, conclusion, printed form, numeric checks), in ``jobs`` processes.

    Parameters
    ----------
    jobs : int, optional
        Worker processes; default the number of CPUs (at most 4). 1 runs in this process.
    progress : callable, optional
        Called with the label of each record as it is done.
    labels : list of str, optional
        Only these records (default: every registered one).

    Returns
    -------
    dict
        label → :class:`Outcome`, in chapter order; the records' caches in this process are seeded
        with the results, so that rendering them costs nothing more.
    """
    from ._threads import one_blas_thread

    labels = list(labels) if labels is not None else list(chapter.labels())
    workers = jobs if jobs is not None else min(4, os.cpu_count() or 1)
    outcomes: dict[str, Outcome] = {}
    _load_numerics()
    if workers > 1:
        # every record built here first: this process needs them for the seeding below, and the
        # forked workers inherit them (and SymPy's warm cache) instead of each building its own
        for label in labels:
            chapter[label]
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(workers, mp_context=context, initializer=_warm_worker) as pool:
            # the slowest first, so that the workers finish together
            futures = [pool.submit(outcome, label) for label in sorted(labels, key=_cost, reverse=True)]
            for future in as_completed(futures):
                done = future.result()
                outcomes[done.label] = done
                if progress:
                    progress(done.label)
    else:
        with one_blas_thread():
            for label in labels:
                outcomes[label] = outcome(label)
                if progress:
                    progress(label)
    outcomes = {label: outcomes[label] for label in labels}
    seed(outcomes)
    return outcomes


#: the seconds of CPU that a record's verification took (one sequential run on a shared 2-core
#: machine), for the records from 0.4 s: the parallel verifier starts with the slowest. Only the
#: order of the work depends on it; a record missing here counts as cheap.
_COSTS: dict[str, float] = {
    "1.21a": 7.6, "1.51f": 6.6, "1.2b": 5.1, "1.16f": 3.3, "1.32": 3.1, "T.8": 2.8, "T.5": 2.6,
    "T.11": 2.2, "T.10": 1.5,
    "1.43": 2.5, "1.5c": 2.5, "1.21b": 2.4, "T.7": 1.9, "1.57": 1.6, "1.61a": 1.0, "T.2": 0.9,
    "1.55": 0.9, "1.5b": 0.9, "1.51c": 0.8, "1.46": 0.8, "1.44": 0.8, "1.47": 0.7, "T.3": 0.7,
    "1.16d": 0.6, "1.41": 0.6, "1.50a": 0.5, "1.60": 0.5, "1.54": 0.5, "1.11a": 0.4, "1.61": 0.4,
    "1.56": 0.4,
}  # fmt: skip


def _cost(label: str) -> float:
    return _COSTS.get(label, 0.0)


def seed(outcomes: dict[str, Outcome]) -> None:
    """Seed the records' caches in this process with outcomes computed elsewhere."""
    for label, done in outcomes.items():
        remember(chapter[label], done.steps, done.agrees, done.conclusion)


def totals(outcomes: dict[str, Outcome]) -> dict[str, int]:
    """The counts ``morphosym verify`` prints: records, failures, steps by status, checks passed."""
    steps = [s for o in outcomes.values() for s in o.steps]
    reports = [r for o in outcomes.values() for r in o.verification.reports]
    return {
        "records": len(outcomes),
        "failed": sum(not o.ok for o in outcomes.values()),
        "steps": len(steps),
        "symbolic": sum(s.status == "symbolic" for s in steps),
        "numeric": sum(s.status == "numeric" for s in steps),
        "premise": sum(s.status == "premise" for s in steps),
        "steps_failed": sum(not s.passed for s in steps),
        "concluded": sum(o.conclusion.passed for o in outcomes.values()),
        "checks": len(reports),
        "checks_passed": sum(r.passed for r in reports),
    }


def verification_record(
    d: Derivation, verification: Verification, conclusion: StepCheck | None = None
) -> dict[str, Any]:
    """The JSON record of one result, as ``morphosym verify --json`` writes it."""
    steps = d.verify_steps()
    conclusion = conclusion or d.verify_conclusion()
    return {
        "label": d.label,
        "title": d.title,
        "section": d.section,
        "verdict": d.verdict,
        "printed_agrees": None if d.printed is None else d.agrees_with_printed(),
        "steps": [{"index": s.index, "status": s.status} for s in steps],
        "conclusion": {"status": conclusion.status, "passed": conclusion.passed},
        "checks": [r.as_dict() for r in verification.reports],
    }


def _shown(d: Derivation) -> sp.Basic:
    return d.display if d.display is not None else d.result


def errata_records(records: Iterable[Derivation] | None = None) -> list[dict[str, str]]:
    """Every erratum and ambiguous print: what the chapter prints, what holds, and why."""
    out = []
    for d in records if records is not None else chapter:
        if d.verdict not in ("erratum", "ambiguous"):
            continue
        corrected = d.reading if d.verdict == "ambiguous" and d.reading is not None else _shown(d)
        out.append(
            {
                "label": d.label,
                "title": d.title,
                "section": d.section,
                "kind": d.verdict,
                "printed": pretty(d.printed) if len(latex(d.printed)) < TOO_LONG else "(see the record)",
                "printed_latex": latex(d.printed),
                "derived": pretty(corrected),
                "derived_latex": latex(corrected),
                "note": d.note,
            }
        )
    return out


def errata_markdown(errata: list[dict[str, str]]) -> str:
    """The errata as a Markdown document."""
    lines = [
        "# Errata of the chapter, as found by morphosym",
        "",
        "Each entry: the label, what the chapter prints, what the derivation gives, and why. "
        "Damage done by the text extraction is not listed here (it is noted in each record).",
        "",
    ]
    for entry in errata:
        lines += [
            f"## ({entry['label']}) {entry['title']}",
            "",
            f"Section {entry['section']}, {entry['kind']}.",
            "",
            "Printed:",
            "",
            "```text",
            entry["printed"],
            "```",
            "",
            "Derived:" if entry["kind"] == "erratum" else "Reading taken:",
            "",
            "```text",
            entry["derived"],
            "```",
            "",
            entry["note"],
            "",
        ]
    return "\n".join(lines)
