"""Typesetting a record's relations for the document, the notebooks and the web book alike.

One place decides how a relation is displayed: as SymPy's LaTeX when it fits the line; broken
over aligned lines at the terms of a long sum; or, for a relation that is checked written out in
the entries of general 3×3 matrices, by its compact tensor form (``Step.display``,
``Derivation.display``, ``Derivation.printed_display``), with a line saying how it was checked.
Nothing is ever scaled below the body font, and nothing is left out as "too long".
"""

from __future__ import annotations

import re
from typing import Any

import sympy as sp

from ..notation import TOO_LONG, latex

#: LaTeX characters of one displayed line (about the text width at 11pt)
LINE = 88

_RELATIONS = {
    sp.Equality: "=",
    sp.LessThan: r"\leq",
    sp.GreaterThan: r"\geq",
    sp.StrictLessThan: "<",
    sp.StrictGreaterThan: ">",
}

ENTRYWISE = "checked entry by entry in general $3\\times3$ matrices; shown in tensor notation"


def _terms(side: sp.Basic) -> list[str]:
    """The terms of a sum as signed LaTeX pieces, grouped into lines of about :data:`LINE`."""
    terms = side.as_ordered_terms() if isinstance(side, sp.Add) else [side]
    lines, current = [], ""
    for index, term in enumerate(terms):
        text = latex(term)
        piece = text if index == 0 else (f"- {text[1:].lstrip()}" if text.startswith("-") else f"+ {text}")
        if current and len(current) + len(piece) > LINE:
            lines.append(current)
            current = ""
        current += (" " if current else "") + piece
    lines.append(current)
    return lines


def broken(expr: sp.Basic) -> str | None:
    """A relation with a long sum on either side, broken into aligned lines of terms (None if it
    has no sum to break at)."""
    relation = _RELATIONS.get(type(expr))
    if relation is None or not (isinstance(expr.lhs, sp.Add) or isinstance(expr.rhs, sp.Add)):
        return None
    left, right = _terms(expr.lhs), _terms(expr.rhs)
    if len(left) == 1 and len(right) == 1:
        return None
    rows = [f"&{line}" if i == 0 else f"&\\quad {line}" for i, line in enumerate(left)]
    rows += [f"&{relation} {line}" if i == 0 else f"&\\qquad {line}" for i, line in enumerate(right)]
    return "\\begin{aligned}\n  " + " \\\\\n  ".join(rows) + "\n\\end{aligned}"


def math(expr: sp.Basic | str) -> str:
    """The LaTeX of a displayed relation: as it is, or broken over aligned lines where it is long.

    A string is taken as LaTeX already (a compact display written by hand).
    """
    if isinstance(expr, str):
        return expr
    text = latex(expr)
    if len(text) <= LINE:
        return text
    return broken(expr) or text


def is_long(expr: sp.Basic) -> bool:
    """Whether a relation is too long to display without a compact form."""
    return not isinstance(expr, str) and len(latex(expr)) > TOO_LONG


_ENTRY = re.compile(r"^[A-Za-z_]+\d\d$")


def entrywise(relation: Any) -> bool:
    """Whether SymPy checked ``relation`` in matrices or in the entries of matrices (G11 … G33)."""
    if isinstance(relation, str) or not isinstance(relation, sp.Basic):
        return False
    if any(isinstance(node, sp.MatrixBase) for node in sp.preorder_traversal(relation)):
        return True
    return any(_ENTRY.match(symbol.name) for symbol in relation.free_symbols if isinstance(symbol, sp.Symbol))


def step_math(step: Any) -> tuple[str, bool]:
    """``(LaTeX, entrywise)`` of a step: its display if it has one (``entrywise`` where the relation
    checked behind it is written in matrix entries)."""
    if step.display is not None:
        return math(step.display), entrywise(step.relation) and not _shows_matrices(step.display)
    return math(step.relation), False


def result_math(d: Any) -> tuple[str, bool]:
    """``(LaTeX, entrywise)`` of a record's result: its display if it has one."""
    if d.display is not None:
        return math(d.display), is_long(d.result) and entrywise(d.result) and not _shows_matrices(d.display)
    return math(d.result), False


def _shows_matrices(display: Any) -> bool:
    """Whether a display writes its matrices out (T.12's system): then it is no tensor notation, and
    the note that the entries were checked behind it does not apply."""
    if isinstance(display, str):
        return r"\begin{matrix}" in display or r"\begin{pmatrix}" in display
    return isinstance(display, sp.Basic) and any(
        isinstance(n, sp.MatrixBase) for n in sp.preorder_traversal(display)
    )


def printed_math(d: Any) -> tuple[str, bool] | None:
    """``(LaTeX, entrywise)`` of the printed form (None for a derived result): its own display, the
    result's where it is the result, or the relation itself."""
    if d.printed is None:
        return None
    if d.printed_display is not None:
        return math(d.printed_display), True
    if d.printed == d.result and d.display is not None:
        return math(d.display), is_long(d.result)
    return math(d.printed), False


def undisplayable(d: Any) -> list[str]:
    """The parts of a record too long to display that have no compact form (should be none)."""
    last = len(d.steps)  # the last step is shown as the boxed result
    missing = [
        f"step {i}"
        for i, s in enumerate(d.steps, 1)
        if s.display is None and is_long(s.relation) and not (i == last and d.display is not None)
    ]
    if d.display is None and is_long(d.result):
        missing.append("result")
    if d.printed is not None and is_long(d.printed) and printed_math(d) == (math(d.printed), False):
        missing.append("printed")
    return missing
