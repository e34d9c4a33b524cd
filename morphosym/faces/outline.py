"""The outline of a record: its parts, in order, for every face to write.

One record is shown in four places: the terminal (``morphosym show``), the derivations PDF, the web
book and the teaching notebooks. What is shown, and in which order, is decided here, once; a writer
(:mod:`.text`, :mod:`.tex`, :mod:`.myst`) only decides how a part looks in its format, the way SymPy's
printers visit one expression tree. A part a face leaves out is a bug of that writer, and
``tests/test_faces.py`` proves that every part of every record reaches every face.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from .._chain import source_names
from .._checks import CheckReport, Verification
from .._derivation import Derivation, Step, StepCheck
from ..contents import figures_after
from . import _typeset

__all__ = [
    "Assumptions",
    "Checks",
    "Conclusion",
    "ErratumEntry",
    "Figure",
    "Heading",
    "Note",
    "Printed",
    "Reading",
    "ShownStep",
    "erratum",
    "outline",
]


@dataclass(frozen=True)
class Heading:
    """The record's label, title and section, and its verdict."""

    label: str
    title: str
    section: str
    verdict: str

    @property
    def in_errata(self) -> bool:
        """Whether the record is listed among the errata (an erratum or an ambiguous print)."""
        return self.verdict in ("erratum", "ambiguous")


@dataclass(frozen=True)
class Assumptions:
    """The chapter's stated assumptions, as sentences of prose."""

    items: tuple[str, ...]


@dataclass(frozen=True)
class ShownStep:
    """One step: its reason, its relation (as SymPy, and typeset), and how it was verified.

    The last step is the result, shown boxed with the record's label (``boxed``, with the record's
    ``result``; ``tex`` is then the result's display).
    """

    index: int
    reason: str
    relation: sp.Basic
    tex: str
    entrywise: bool
    status: str
    detail: str
    boxed: bool
    result: sp.Basic | None = None
    source: str = ""


#: how a step follows from what it names, as a reader says it (Step.op)
_BY = {
    "substitute": "substitution",
    "simplify": "simplification",
    "solve": "solving",
    "ode": "solving the differential equation",
    "differentiate": "differentiation",
    "integrate": "integration",
    "limit": "a limit",
    "combine": "combining them",
    "arbitrary": "the rate's arbitrariness (its coefficient vanishes)",
    "localise": "localisation (the domain is arbitrary)",
}


def provenance(step: Step) -> str:
    """Where a step comes from, in words: ``stated: a premise``, ``a standard identity`` or
    ``from steps 1, 2 and (1.20), by substitution``."""
    if step.premise:
        return "stated: a premise"
    if step.operation == "identity":
        return "a standard identity"
    if not step.by:
        return "names nothing it follows from"
    return f"from {source_names(step)}, by {_BY.get(step.operation, step.operation)}"


@dataclass(frozen=True)
class Conclusion:
    """Whether the last step states exactly the record's result, and how that was decided."""

    status: str
    detail: str


@dataclass(frozen=True)
class Printed:
    """The form printed in the chapter: ``kind`` is ``"not printed"`` (a derived result), ``"same"``
    (the printed relation is the derived one) or ``"shown"`` (a relation of its own, typeset)."""

    kind: str
    relation: sp.Basic | None
    tex: str
    entrywise: bool


@dataclass(frozen=True)
class Reading:
    """For an ambiguous print, the reading that morphosym takes (it agrees with the result)."""

    relation: sp.Basic
    tex: str


@dataclass(frozen=True)
class Note:
    """What is wrong (an erratum, with the corrected form), the readings, or remarks."""

    text: str


@dataclass(frozen=True)
class Checks:
    """The independent numeric checks: measured (``reports``), or only named (``planned``: method and
    tolerance, where the record was shown without running them)."""

    reports: tuple[CheckReport, ...]
    planned: tuple[tuple[str, float], ...] = ()


@dataclass(frozen=True)
class Figure:
    """A figure drawn after the record: its name (``morphosym figure NAME``) and caption."""

    name: str
    caption: str


Part = Heading | Assumptions | ShownStep | Conclusion | Printed | Reading | Note | Checks | Figure


def outline(
    d: Derivation,
    steps: Sequence[StepCheck] | None = None,
    verification: Verification | None = None,
    conclusion: StepCheck | None = None,
) -> tuple[Part, ...]:
    """The parts of record ``d`` in the order every face shows them.

    Parameters
    ----------
    d : Derivation
        The record.
    steps, conclusion : optional
        Its step checks and conclusion check (default: verified now, cached per record).
    verification : Verification, optional
        Its numeric checks' reports; without, the checks are named with their tolerances.

    Returns
    -------
    tuple
        :class:`Heading`, :class:`Assumptions` (if any), a :class:`ShownStep` per step (the last boxed),
        :class:`Conclusion`, :class:`Printed`, :class:`Reading` (an ambiguous print), :class:`Note` (if
        any), :class:`Checks` (if the record has checks), a :class:`Figure` per figure after it.
    """
    checks = {c.index: c for c in (steps if steps is not None else d.verify_steps())}
    conclusion = conclusion if conclusion is not None else d.verify_conclusion()
    parts: list[Part] = [Heading(d.label, d.title, d.section, d.verdict)]
    if d.assumptions:
        parts.append(Assumptions(tuple(d.assumptions)))
    last = len(d.steps)
    for i, step in enumerate(d.steps, start=1):
        check = checks.get(i)
        status, detail = (check.status, check.detail) if check else ("", "")
        if i == last:
            tex, entrywise = _typeset.result_math(d)
            entrywise = entrywise or _typeset.step_math(step)[1]
        else:
            tex, entrywise = _typeset.step_math(step)
        result = d.result if i == last else None
        parts.append(
            ShownStep(
                i,
                step.reason,
                step.relation,
                tex,
                entrywise,
                status,
                detail,
                i == last,
                result,
                provenance(step),
            )
        )
    parts.append(Conclusion(conclusion.status, conclusion.detail))
    printed = _typeset.printed_math(d)
    if printed is None:
        parts.append(Printed("not printed", None, "", False))
    elif d.printed == d.result:
        parts.append(Printed("same", d.printed, printed[0], printed[1]))
    else:
        parts.append(Printed("shown", d.printed, printed[0], printed[1]))
    if d.reading is not None:
        parts.append(Reading(d.reading, _typeset.math(d.reading)))
    if d.note:
        parts.append(Note(d.note))
    if verification is not None and verification.reports:
        parts.append(Checks(tuple(verification.reports)))
    elif d.checks:
        parts.append(Checks((), tuple((c.method, c.tolerance) for c in d.checks)))
    parts += [Figure(name, caption) for name, caption in figures_after(d.label)]
    return tuple(parts)


@dataclass(frozen=True)
class ErratumEntry:
    """A record's entry among the errata: what is printed, what holds (the derived form, or for an
    ambiguous print the reading taken) and why."""

    label: str
    title: str
    section: str
    verdict: str
    printed_tex: str
    corrected_tex: str
    corrected_name: str
    note: str


def erratum(d: Derivation) -> ErratumEntry | None:
    """The errata entry of record ``d`` (None unless it is an erratum or an ambiguous print)."""
    if d.verdict not in ("erratum", "ambiguous"):
        return None
    printed = _typeset.printed_math(d)
    if d.verdict == "ambiguous" and d.reading is not None:
        corrected, name = _typeset.math(d.reading), "Reading taken"
    else:
        corrected, name = _typeset.result_math(d)[0], "Derived"
    return ErratumEntry(
        d.label, d.title, d.section, d.verdict, printed[0] if printed else "", corrected, name, d.note
    )
