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


def _same_expression(answer: Any, expected: sp.Expr) -> bool:
    if isinstance(answer, str):
        raise TypeError(
            "answer with a SymPy expression built from morphosym.symbols (e.g. kappa * u0 * a / 3), "
            "not a string: text is never evaluated"
        )
    try:
        given = sp.sympify(answer, strict=True)
    except (sp.SympifyError, TypeError) as error:
        raise TypeError(f"not a SymPy expression: {answer!r}") from error
    difference = given - expected
    if sp.simplify(difference) == 0:
        return True
    # SymPy may not decide: compare at random positive values of every symbol (a spot check)
    symbols = sorted(difference.free_symbols | given.free_symbols | expected.free_symbols, key=str)
    draw = random.Random(20261215)
    for _ in range(5):
        point = {s: draw.uniform(0.3, 2.0) for s in symbols}
        value = complex(difference.subs(point).evalf(30))
        scale = max(1.0, abs(complex(expected.subs(point).evalf(30))))
        if not abs(value) <= 1e-12 * scale:
            return False
    return True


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
