"""The graded exercises of the lesson ``derivations/06_errata.py`` (the chapter's errata): data, one
:class:`~morphosym.faces.exercises.Exercise` each, by keyword; the answers are computed from morphosym."""

from __future__ import annotations

import sympy as sp  # noqa: F401

from ..._derivation import chapter
from ...symbols import alpha, mu
from .._exercise import Exercise, _errata, _errata_among, _m, _printed_vs_derived  # noqa: F401


def overshoot() -> float:
    d = chapter["1.18b"]
    return float((d.printed.rhs - d.result.rhs).subs({alpha: 2, mu: 1.5}))


among = ("1.14b", "1.36", "1.49a", "1.50c")


#: the lesson's exercises, by rising difficulty
EXERCISES = (
    Exercise(
        key="06.1",
        kind="numeric",
        level=1,
        prompt="The chapter's printed (1.18b) and the derived law at the stretch $\\alpha = 2$ with "
        "$\\mu = 1.5$: "
        "by how much does the printed stress exceed the derived one there?",
        hint="the two forms differ only in the sign of µ/α.",
        expected=overshoot,
        explain=lambda: (
            "The printed µ(α² + 1/α) exceeds the derived µ(α² − 1/α) by 2µ/α, which at α = 2, µ = 1.5 is "
            f"{overshoot():g}; at α = 1 the printed law gives 2µ where the unstretched rod carries none."
        ),
    ),
    Exercise(
        key="06.2",
        kind="erratum",
        level=2,
        prompt="Which of (1.14b), (1.36), (1.49a) and (1.50c) are errata of the chapter? Answer with "
        "the list of "
        "labels (use `show(label)` on each, and read the verdict and the note).",
        hint="an erratum is a printed form that is mathematically wrong; 'derived' and 'agrees' are not.",
        expected=lambda: _errata_among(*among),
        explain=lambda: "; ".join(f"({lab}): {chapter[lab].verdict}" for lab in among) + ".",
    ),
    Exercise(
        key="06.3",
        kind="derivation",
        level=3,
        prompt="The chapter's (1.49) writes the neo-Hookean energy as $W = \\mu(I_1 - 3)$. Derive the "
        "uniaxial "
        "stress with free lateral faces from (1.48) for this $W$, as a SymPy expression in `mu`, `alpha` "
        "(its symbols: `exercise(KEY).symbols`), and compare it with the law §1.2 uses.",
        hint="T = 2 W₁ B − p 1 with B = diag(α², 1/α, 1/α) and W₁ = µ; eliminate p with T22 = 0.",
        expected=lambda: chapter["1.49a"].result.rhs,
        explain=lambda: (
            f"σ = T11 − T22 = {_m(chapter['1.49a'].result.rhs)}: twice the law of §1.2, µ(α² − 1/α). "
            "The chapter's three normalisations of µ disagree (1.49a)."
        ),
    ),
    Exercise(
        key="06.4",
        kind="derivation",
        level=4,
        prompt="The chapter's energy balance (1.43) has a wrong sign. Derive the rate of change of the "
        "energy, "
        "$\\dot E + \\dot K$, from the balance of energy with the heat flux $\\mathbf{q}$ "
        "*leaving* through "
        "the boundary, and give it as a SymPy expression in the named terms (its symbols: "
        "`exercise(KEY).symbols`: mechanical power, heat conducted out, heat supplied, and the two "
        "growth terms).",
        hint="heat conducted out through the boundary lowers the energy: its term enters with a minus sign.",
        expected=lambda: chapter["1.43"].result.rhs,
        explain=lambda: f"{_m(chapter['1.43'].result.rhs)}: {_printed_vs_derived('1.43')} (1.43).",
    ),
)
