"""An exercise and its folded solution, and the helpers the lessons' answers are written with: the
pieces of :mod:`morphosym.faces.exercises` below the lessons (:mod:`morphosym.faces.lessons`)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from .._derivation import chapter

KINDS = ("derivation", "numeric", "erratum")


@dataclass(frozen=True)
class Exercise:
    """One graded exercise of a notebook.

    Attributes
    ----------
    key : str
        ``"NN.k"``: notebook number and exercise number, e.g. ``"01.2"``.
    kind : str
        ``"derivation"``, ``"numeric"`` or ``"erratum"``.
    level : int
        Difficulty, 1 (a first step) to 4 (a small project).
    prompt : str
        The question, in Markdown with LaTeX.
    hint : str
        Shown after a wrong answer.
    expected : callable
        Computes the answer from morphosym (a float, a SymPy expression or a set of labels).
    explain : callable
        The worked solution in Markdown, computed from the same objects.
    rel : float
        Relative tolerance of a numeric answer.
    """

    key: str
    kind: str
    level: int
    prompt: str
    hint: str
    expected: Callable[[], Any]
    explain: Callable[[], str]
    rel: float = 1e-4

    @property
    def symbols(self) -> dict[str, sp.Symbol]:
        """The SymPy symbols an answer to a derivation exercise is built from, by name."""
        if self.kind != "derivation":
            return {}
        return {str(symbol): symbol for symbol in sorted(self.expected().free_symbols, key=str)}

    def _repr_markdown_(self) -> str:
        prompt = self.prompt.replace("KEY", repr(self.key))
        return f"**Exercise {self.key}** ({self.kind}, level {self.level} of 4). {prompt}"

    def __repr__(self) -> str:
        prompt = self.prompt.replace("KEY", repr(self.key))
        return f"Exercise {self.key} ({self.kind}, level {self.level}): {prompt}"


class Solution:
    """A worked solution folded away: a ``<details>`` block that opens on a click.

    It is Markdown, not HTML: the solution's mathematics between the ``<details>`` lines is then typeset
    by Jupyter and by the web book alike (the blank lines end the HTML blocks around it).
    """

    def __init__(self, exercise: Exercise) -> None:
        self.exercise = exercise

    def _repr_markdown_(self) -> str:
        summary = f"Solution to exercise {self.exercise.key} (click to open: try it first)"
        return f"<details><summary>{summary}</summary>\n\n{self.exercise.explain()}\n\n</details>"

    def __repr__(self) -> str:
        return f"[solution to exercise {self.exercise.key}: call .text() to read it]"

    def text(self) -> str:
        """The worked solution in Markdown (it gives the answer away)."""
        return self.exercise.explain()


def _errata(*sections: str) -> set[str]:
    """The labels the registry judges to be errata of the chapter (not extraction damage)."""
    return {d.label for d in chapter if d.section in sections and d.verdict == "erratum"}


def _m(expr: sp.Basic) -> str:
    """An expression as inline LaTeX for a solution."""
    from ..notation import latex

    return f"${latex(expr)}$"


def _errata_among(*labels: str) -> set[str]:
    return {label for label in labels if chapter[label].verdict == "erratum"}


def _printed_vs_derived(label: str) -> str:
    from ..notation import latex

    d = chapter[label]
    return f"the chapter prints ${latex(d.printed)}$ while the derivation gives ${latex(d.result)}$"
