"""The graded exercises of the lesson ``derivations/01_growing_rods.py``
(§1.2.1–§1.2.2: growing rods), as data: one
:class:`~morphosym.faces.exercises.Exercise` each, by keyword; the answers are computed from morphosym."""

from __future__ import annotations

import sympy as sp  # noqa: F401

from ... import rod
from ..._derivation import chapter
from .._exercise import Exercise, _errata, _errata_among, _m, _printed_vs_derived  # noqa: F401

#: the lesson's exercises, by rising difficulty
EXERCISES = (
    Exercise(
        key="01.1",
        kind="derivation",
        level=1,
        prompt="Pure uniform growth: $\\partial\\gamma/\\partial t = 1$ with $\\gamma(0) = 1$. Give "
        "$\\gamma(t)$ "
        "as a SymPy expression in `t` (its symbols: `exercise(KEY).symbols`).",
        hint="integrate the growth law and fix the constant with the initial value, not with γ(0) = 0.",
        expected=lambda: chapter["1.3a"].result.rhs,
        explain=lambda: (
            f"γ = t + C, and γ(0) = 1 fixes C = 1: γ = {_m(chapter['1.3a'].result.rhs)}. "
            "Compare it with what the chapter prints (exercise 01.4)."
        ),
    ),
    Exercise(
        key="01.2",
        kind="numeric",
        level=2,
        prompt="A neo-Hookean rod, $\\sigma = \\mu(\\alpha^2 - 1/\\alpha)$ with $\\mu = 1$, carries "
        "$\\sigma = 2$. "
        "Find its elastic stretch $\\alpha$ (the one positive root of the cubic).",
        hint="solve α³ − 2α − 1 = 0 for its positive root; one root is simple to guess.",
        expected=lambda: float(rod.neo_hookean_stretch(2.0, 1.0)),
        explain=lambda: (
            "α³ − (σ/µ) α − 1 = 0 with σ/µ = 2 factors as (α + 1)(α² − α − 1) = 0, whose positive "
            f"root is the golden ratio (1 + √5)/2 = {float(rod.neo_hookean_stretch(2.0, 1.0)):.6f}; "
            "(1.2b) picks the same branch of Cardano's formula."
        ),
    ),
    Exercise(
        key="01.3",
        kind="numeric",
        level=3,
        prompt="A rod of length $L_0 = 0.5$ grows in a tip zone of length $a = 2$ at rate $k = 1$. How "
        "long is it "
        "at $t = 3$? (It is first shorter than the zone.)",
        hint="while l < a the whole rod grows, l = L0 e^{kt}; find the time it reaches a, then l "
        "grows at k a.",
        expected=lambda: float(rod.tip_length(3.0, 0.5, 2.0, 1.0)),
        explain=lambda: (
            "Phase 1: l = 0.5 e^t reaches a = 2 at t1 = ln 4 ≈ 1.3863. Phase 2: l̇ = k a = 2, so "
            f"l(3) = 2 + 2 (3 − ln 4) = {float(rod.tip_length(3.0, 0.5, 2.0, 1.0)):.6f} (1.5c)."
        ),
    ),
    Exercise(
        key="01.4",
        kind="erratum",
        level=4,
        prompt="Two of the printed results of §1.2.2 are wrong in the chapter itself (not merely "
        "scrambled by the "
        "text extraction). Which? Answer with the list of their labels, e.g. `['1.4', '1.5a']`. Derive "
        "each printed form from its assumptions, or compare it with `show(label)`.",
        hint="test each printed form at t = 0 against the initial condition of its own assumptions.",
        expected=lambda: _errata("1.2.2"),
        explain=lambda: (
            "The errata of §1.2.2 are "
            + ", ".join(f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.2.2")))
            + ". Both fail at t = 0, where the rod must have its initial length."
        ),
    ),
    Exercise(
        key="01.5",
        kind="derivation",
        level=4,
        prompt="Tip growth, Phase 2 ($l > a$): only the zone $[l - a, l]$ grows, with "
        "$\\partial\\gamma/\\partial t = "
        "k\\gamma$. Give the speed $\\dot l$ as a SymPy expression in `a` and `k` (its symbols: "
        "`exercise(KEY).symbols`).",
        hint="the speed of the tip is the integral of the growth rate of the material in the zone, ∫ "
        "k dx over a "
        "length a.",
        expected=lambda: chapter["1.5b"].result.rhs,
        explain=lambda: (
            f"l̇ = ∫ k dx over the zone = {_m(chapter['1.5b'].result.rhs)}: linear growth (1.5b). "
            "Integrating in time gives (1.5c)."
        ),
    ),
)
