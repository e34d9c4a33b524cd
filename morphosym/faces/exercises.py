"""Graded exercises for the teaching notebooks: asked, checked and solved from the registry.

Each :class:`Exercise` has a prompt, a kind (``"derivation"``: a step of a derivation, answered
with a SymPy expression; ``"numeric"``: a number; ``"erratum"``: which printed equations are wrong),
a level of difficulty (1 to 4), a hint, and an answer that morphosym *computes* when asked, from
the registry's closed forms and the package's functions, never typed in. :func:`check` compares a
reader's answer with it and never prints it: a wrong answer gets the hint, a missing one a note
that it is not answered yet. :func:`solution` returns the worked solution folded away (an HTML
``<details>`` block), so that running every cell of a notebook reveals nothing until the reader
opens it.
"""

from __future__ import annotations

import math
import random
from collections.abc import Iterable
from typing import Any

import sympy as sp

from ._exercise import Exercise, Solution
from .lessons import LESSONS

__all__ = ["EXERCISES", "Exercise", "Solution", "check", "exercise", "exercises_of", "solution"]

# --- checking ------------------------------------------------------------------------------------


def _labels(answer: Any) -> set[str]:
    if isinstance(answer, str):
        answer = answer.replace(",", " ").split()
    if not isinstance(answer, Iterable):
        raise TypeError("answer with the equation labels, e.g. ['1.3a'] or '1.3a 1.3b' (or [] for none)")
    return {str(a).strip().strip("()") for a in answer}


#: functions that switch between expressions (an answer that holds on one side of a switch only is wrong)
_BRANCHING = (sp.Piecewise, sp.Heaviside, sp.Abs, sp.sign, sp.Min, sp.Max, sp.floor, sp.ceiling)
_BRANCHING += (sp.DiracDelta,)


def _draw(symbol: sp.Symbol, rng: random.Random) -> sp.Float:
    """A value from the symbol's whole admissible range: a magnitude from 1e-3 to 1e3 (log-uniform),
    negative too where the symbol may be (a real of unknown sign), zero sometimes where it may be."""
    if symbol.is_nonnegative and not symbol.is_positive and rng.random() < 0.1:
        return sp.Float(0)
    magnitude = 10 ** rng.uniform(-3.0, 3.0)
    negative = not symbol.is_nonnegative and rng.random() < 0.5
    return sp.Float(-magnitude if negative else magnitude, 30)


def _equal(given: sp.Expr, expected: sp.Expr) -> bool:
    """Equal under the symbols' assumptions: SymPy decides, or 30-digit values at 48 points drawn from
    the whole admissible range of every symbol (both signs of a real of unknown sign)."""
    difference = given - expected
    try:
        if sp.simplify(difference) == 0:
            return True
    except Exception:  # SymPy failing to simplify decides nothing
        pass
    symbols = sorted(difference.free_symbols | expected.free_symbols, key=str)
    rng = random.Random(20261217)
    terms = sp.Add.make_args(sp.expand(expected))
    for _ in range(48):
        point = {symbol: _draw(symbol, rng) for symbol in symbols}
        try:
            value = complex(difference.subs(point).evalf(30))
            scale = max(abs(complex(term.subs(point).evalf(30))) for term in terms)
        except (TypeError, ValueError, ZeroDivisionError):
            return False
        if not abs(value) <= 1e-20 * max(scale, abs(complex(expected.subs(point).evalf(30))), 1e-300):
            return False
    return True


def _same_expression(answer: Any, expected: sp.Expr) -> bool:
    """Whether a derivation answer is the expected expression: symbolically first, under the symbols'
    assumptions; else numerically over the whole admissible range; an answer that switches (a
    Piecewise, a Heaviside, an absolute value) must be the expected expression on every branch."""
    if isinstance(answer, str):
        raise TypeError(
            "answer with a SymPy expression built from morphosym.symbols (e.g. kappa * u0 * a / 3), "
            "not a string: text is never evaluated"
        )
    try:
        given = sp.sympify(answer, strict=True)
    except (sp.SympifyError, TypeError) as error:
        raise TypeError(f"not a SymPy expression: {answer!r}") from error
    if not isinstance(given, sp.Expr):
        raise TypeError(f"not a SymPy expression: {answer!r}")
    if given.has(*_BRANCHING) and not expected.has(*_BRANCHING):
        folded = sp.piecewise_fold(given.rewrite(sp.Piecewise))
        branches = [value for value, _ in folded.args] if isinstance(folded, sp.Piecewise) else [folded]
        return all(not b.has(*_BRANCHING) and _equal(b, expected) for b in branches)
    return _equal(given, expected)


def _correct(exercise: Exercise, answer: Any) -> bool:
    expected = exercise.expected()
    if exercise.kind == "erratum":
        return _labels(answer) == set(expected)
    if exercise.kind == "derivation":
        return _same_expression(answer, expected)
    try:
        value = float(answer)
    except (TypeError, ValueError) as error:
        raise TypeError(f"exercise {exercise.key} wants a number, got {answer!r}") from error
    return math.isfinite(value) and math.isclose(value, float(expected), rel_tol=exercise.rel, abs_tol=1e-12)


def check(key: str, answer: Any) -> str:
    """Grade an answer to exercise ``key`` without revealing the expected one.

    Parameters
    ----------
    key : str
        The exercise, e.g. ``"01.2"`` (see :data:`EXERCISES`).
    answer : float, SymPy expression, list of labels, or None
        The reader's answer; None means not answered yet.

    Returns
    -------
    str
        The verdict (also printed): correct, not yet (with the hint), or not answered yet.
    """
    exercise = _get(key)
    if answer is None:
        message = f"Exercise {key}: not answered yet. Put your answer in the variable and run the cell again."
    elif _correct(exercise, answer):
        message = f"Exercise {key}: correct."
    else:
        message = f"Exercise {key}: not yet. Hint: {exercise.hint}"
    print(message)
    return message


def exercise(key: str) -> Exercise:
    """The exercise ``key``, which shows its prompt in a notebook.

    Parameters
    ----------
    key : str
        E.g. ``"02.3"``.

    Returns
    -------
    Exercise
    """
    return _get(key)


def solution(key: str) -> Solution:
    """The worked solution of exercise ``key``, folded away until opened.

    Parameters
    ----------
    key : str
        E.g. ``"02.3"``.

    Returns
    -------
    Solution
        Renders as a closed ``<details>`` block in Jupyter.
    """
    return Solution(_get(key))


def exercises_of(notebook: str) -> list[Exercise]:
    """The exercises of one notebook, by rising difficulty.

    Parameters
    ----------
    notebook : str
        Its number, e.g. ``"03"``.

    Returns
    -------
    list of Exercise
    """
    return [e for e in EXERCISES.values() if e.key.split(".")[0] == notebook]


def _get(key: str) -> Exercise:
    if key not in EXERCISES:
        raise ValueError(f"unknown exercise {key!r}; choose one of {', '.join(EXERCISES)}")
    return EXERCISES[key]


# --- the exercises ---------------------------------------------------------------------------------


#: every exercise by key, lesson by lesson (the lessons' data: :mod:`morphosym.faces.lessons`); its
#: value, the prompts, is not printed in the API pages
#:
#: :meta hide-value:
EXERCISES: dict[str, Exercise] = {e.key: e for lesson in LESSONS for e in lesson.EXERCISES}
