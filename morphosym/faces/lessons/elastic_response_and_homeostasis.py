"""The graded exercises of the lesson ``derivations/03_elastic_response_and_homeostasis.py``
(§1.2.4: elastic response and homeostasis), as data: one
:class:`~morphosym.faces.exercises.Exercise` each, by keyword; the answers are computed from morphosym."""

from __future__ import annotations

import sympy as sp  # noqa: F401

from ... import rod
from ..._derivation import chapter
from .._exercise import Exercise, _errata, _errata_among, _m, _printed_vs_derived  # noqa: F401

#: the lesson's exercises, by rising difficulty
EXERCISES = (
    Exercise(
        key="03.1",
        kind="numeric",
        level=1,
        prompt="A neo-Hookean rod ($\\mu = 1$) grows between walls towards the homeostatic stress "
        "$\\sigma^* = 3$. "
        "Find the equilibrium elastic stretch $\\alpha^*$.",
        hint="solve µ(α² − 1/α) = σ* for its positive root.",
        expected=lambda: float(rod.homeostatic_stretch(3.0, 1.0)),
        explain=lambda: (
            "α*³ − 3α* − 1 = 0, whose positive root is 2 cos(π/9) = "
            f"{float(rod.homeostatic_stretch(3.0, 1.0)):.6f}: a tensile target stretches the rod (1.21a)."
        ),
    ),
    Exercise(
        key="03.2",
        kind="derivation",
        level=2,
        prompt="Linearise the growth law between walls about its equilibrium $\\alpha^*$: give the "
        "rate $\\omega$ of "
        "$\\dot{\\delta} = \\omega\\,\\delta$ for the neo-Hookean rod as a SymPy expression in "
        "`k`, `mu`, "
        "`alpha_star` (its symbols: `exercise(KEY).symbols`).",
        hint="ω = −k α* σ'(α*) with σ(α) = µ(α² − 1/α).",
        expected=lambda: chapter["1.21d"].result.rhs,
        explain=lambda: (
            f"σ'(α) = µ(2α + 1/α²), so ω = −k α* σ'(α*) = {_m(chapter['1.21d'].result.rhs)} < 0: the "
            "equilibrium attracts (1.21d)."
        ),
    ),
    Exercise(
        key="03.3",
        kind="numeric",
        level=3,
        prompt="The same target $\\sigma^* = 3$ for a stiffer rod, $\\mu = 2$. Find $\\alpha^*$; is it "
        "closer to 1?",
        hint="only σ*/µ matters: solve α² − 1/α = 3/2.",
        expected=lambda: float(rod.homeostatic_stretch(3.0, 2.0)),
        explain=lambda: (
            "α² − 1/α = σ*/µ = 3/2 gives α³ − 1.5 α − 1 = 0, whose positive root is α* = "
            f"{float(rod.homeostatic_stretch(3.0, 2.0)):.6f}: closer to 1 than for µ = 1."
        ),
    ),
    Exercise(
        key="03.4",
        kind="erratum",
        level=4,
        prompt="§1.2.4 prints three results that morphosym finds wrong or ambiguous in the chapter "
        "itself. Which of "
        "them are judged errata (not merely ambiguous)? Answer with the list of labels.",
        hint="look for a sign in the neo-Hookean law, and for a result whose printed form contradicts its "
        "own "
        "derivation; an ambiguous one is not counted.",
        expected=lambda: _errata("1.2.4"),
        explain=lambda: (
            "The errata of §1.2.4: "
            + "; ".join(f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.2.4")))
            + ". (1.19) is ambiguous: it reads right under one of two readings of the extraction."
        ),
    ),
)
