"""Graded exercises for the teaching notebooks: asked, checked and solved from the registry (1.1–1.64).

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
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from .._derivation import chapter

__all__ = ["EXERCISES", "Exercise", "Solution", "check", "exercise", "exercises_of", "solution"]

KINDS = ("derivation", "numeric", "erratum")


@dataclass(frozen=True)
class Exercise:
    """One graded exercise of a notebook (1.1–1.64).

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
    """A worked solution folded away: an HTML ``<details>`` block that opens on a click."""

    def __init__(self, exercise: Exercise) -> None:
        self.exercise = exercise

    def _repr_html_(self) -> str:
        import html

        body = html.escape(self.exercise.explain(), quote=False).replace("\n\n", "<br><br>")
        return (
            f"<details><summary>Solution to exercise {self.exercise.key} (click to open: try it first)"
            f"</summary>\n<div>{body}</div>\n</details>"
        )

    def __repr__(self) -> str:
        return f"[solution to exercise {self.exercise.key}: call .text() to read it]"

    def text(self) -> str:
        """The worked solution in Markdown (it gives the answer away)."""
        return self.exercise.explain()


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
    """Grade an answer to exercise ``key`` without revealing the expected one (1.1–1.64).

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
    """The exercise ``key``, which shows its prompt in a notebook (1.1–1.64).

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
    """The worked solution of exercise ``key``, folded away until opened (1.1–1.64).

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
    """The exercises of one notebook, by rising difficulty (1.1–1.64).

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


def _rod_exercises() -> list[Exercise]:
    from .. import rod

    return [
        Exercise(
            "01.1",
            "derivation",
            1,
            "Pure uniform growth: $\\partial\\gamma/\\partial t = 1$ with $\\gamma(0) = 1$. Give "
            "$\\gamma(t)$ "
            "as a SymPy expression in `t` (its symbols: `exercise(KEY).symbols`).",
            "integrate the growth law and fix the constant with the initial value, not with γ(0) = 0.",
            lambda: chapter["1.3a"].result.rhs,
            lambda: (
                f"γ = t + C, and γ(0) = 1 fixes C = 1: γ = {_m(chapter['1.3a'].result.rhs)}. "
                "Compare it with what the chapter prints (exercise 01.4)."
            ),
        ),
        Exercise(
            "01.2",
            "numeric",
            2,
            "A neo-Hookean rod, $\\sigma = \\mu(\\alpha^2 - 1/\\alpha)$ with $\\mu = 1$, carries "
            "$\\sigma = 2$. "
            "Find its elastic stretch $\\alpha$ (the one positive root of the cubic).",
            "solve α³ − 2α − 1 = 0 for its positive root; one root is simple to guess.",
            lambda: float(rod.neo_hookean_stretch(2.0, 1.0)),
            lambda: (
                "α³ − (σ/µ) α − 1 = 0 with σ/µ = 2 factors as (α + 1)(α² − α − 1) = 0, whose positive "
                f"root is the golden ratio (1 + √5)/2 = {float(rod.neo_hookean_stretch(2.0, 1.0)):.6f}; "
                "(1.2b) picks the same branch of Cardano's formula."
            ),
        ),
        Exercise(
            "01.3",
            "numeric",
            3,
            "A rod of length $L_0 = 0.5$ grows in a tip zone of length $a = 2$ at rate $k = 1$. How "
            "long is it "
            "at $t = 3$? (It is first shorter than the zone.)",
            "while l < a the whole rod grows, l = L0 e^{kt}; find the time it reaches a, then l "
            "grows at k a.",
            lambda: float(rod.tip_length(3.0, 0.5, 2.0, 1.0)),
            lambda: (
                "Phase 1: l = 0.5 e^t reaches a = 2 at t1 = ln 4 ≈ 1.3863. Phase 2: l̇ = k a = 2, so "
                f"l(3) = 2 + 2 (3 − ln 4) = {float(rod.tip_length(3.0, 0.5, 2.0, 1.0)):.6f} (1.5c)."
            ),
        ),
        Exercise(
            "01.4",
            "erratum",
            4,
            "Two of the printed results of §1.2.2 are wrong in the chapter itself (not merely "
            "scrambled by the "
            "text extraction). Which? Answer with the list of their labels, e.g. `['1.4', '1.5a']`. Derive "
            "each printed form from its assumptions, or compare it with `show(label)`.",
            "test each printed form at t = 0 against the initial condition of its own assumptions.",
            lambda: _errata("1.2.2"),
            lambda: (
                "The errata of §1.2.2 are "
                + ", ".join(f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.2.2")))
                + ". Both fail at t = 0, where the rod must have its initial length."
            ),
        ),
        Exercise(
            "01.5",
            "derivation",
            4,
            "Tip growth, Phase 2 ($l > a$): only the zone $[l - a, l]$ grows, with "
            "$\\partial\\gamma/\\partial t = "
            "k\\gamma$. Give the speed $\\dot l$ as a SymPy expression in `a` and `k` (its symbols: "
            "`exercise(KEY).symbols`).",
            "the speed of the tip is the integral of the growth rate of the material in the zone, ∫ "
            "k dx over a "
            "length a.",
            lambda: chapter["1.5b"].result.rhs,
            lambda: (
                f"l̇ = ∫ k dx over the zone = {_m(chapter['1.5b'].result.rhs)}: linear growth (1.5b). "
                "Integrating in time gives (1.5c)."
            ),
        ),
    ]


def _healthy_stretch() -> float:
    """The positive root of α³ + 3α − 1 (Fig 1.5's healthy layer at σ = σ*), by numpy."""
    import numpy as np

    roots = np.roots([1.0, 0.0, 3.0, -1.0])
    return float(min(root.real for root in roots if abs(root.imag) < 1e-12 and root.real > 0))


def _tumour_exercises() -> list[Exercise]:
    from .. import tumour

    critical = lambda: float(tumour.sphere_critical_radius(2.0, 3.0, 1.0))  # noqa: E731
    return [
        Exercise(
            "02.1",
            "derivation",
            1,
            "Phase 1 of the 1D tumour: the nutrient reaches everywhere and the front moves at "
            "$\\dot l = \\kappa u_0 l (1 - 2l^2/(3a^2))$. Give the speed at $l = a$ as a SymPy expression in "
            "`kappa`, `u0`, `a` (its symbols: `exercise(KEY).symbols`).",
            "substitute l = a in the Phase 1 speed.",
            lambda: chapter["1.14c"].steps[0].relation.rhs,
            lambda: (
                f"At l = a the speed is κ u0 a (1 − 2/3) = {_m(chapter['1.14c'].steps[0].relation.rhs)}, the "
                "Phase 2 speed: the front's speed is continuous at the switch (1.14c)."
            ),
        ),
        Exercise(
            "02.2",
            "numeric",
            2,
            "A tumour of radius $b$ in a bath with $D = 2$, $Q = 3$, $U_b = 1$: below which radius has it no "
            "necrotic core? Give $b_{\\mathrm{cr}}$.",
            "the centre value of the nutrient, U_b − Q b²/(6D), must stay >= 0.",
            critical,
            lambda: f"u(0) = U_b − Q b²/(6D) = 0 gives b_cr = √(6 D U_b/Q) = √4 = {critical():.6f} (1.16b).",
        ),
        Exercise(
            "02.3",
            "numeric",
            3,
            "The 1D tumour starts at $l_0 = 0.1a$ with $\\kappa u_0 = 1$ and $a = 1$. At which time "
            "$t_{\\mathrm{cr}}$ "
            "does its front reach $l = a$ and switch to Phase 2?",
            "separate variables in the Phase 1 law l̇ = κu0 l (1 − 2l²/(3a²)) and integrate from l0 to a.",
            lambda: float(tumour.crossover_time(0.1, 1.0, 1.0)),
            lambda: (
                "Separating variables, κu0 t = ln(l/l0) − ½ ln[(3a² − 2l²)/(3a² − 2l0²)]; at l = a, "
                f"t_cr = ln 10 + ½ ln(2.98) ≈ {float(tumour.crossover_time(0.1, 1.0, 1.0)):.6f} (1.14a)."
            ),
        ),
        Exercise(
            "02.4",
            "numeric",
            4,
            "The tumour between walls (Fig 1.5), with $d = 3.5a$ and $L_h = 2.8a$: its front tends to "
            "$l_\\infty = d - \\alpha_h L_h$, where $\\alpha_h$ is the healthy layer's stretch at "
            "the homeostatic "
            "stress. Fig 1.5's tissues follow $\\sigma = (\\mu_i/3)(\\alpha^2 - 1/\\alpha)$ (the "
            "chapter's own "
            "normalisation of $\\mu$, see (1.49a)) with $\\mu_h = -\\sigma^*$, so at $\\sigma = "
            "\\sigma^*$ the "
            "stretch solves $\\alpha^2 - 1/\\alpha = -3$. Find $l_\\infty/a$.",
            "α_h is the positive root of α³ + 3α − 1 = 0 (about 0.32); then l∞ = d − α_h L_h.",
            lambda: float(tumour.layered(d=3.5, Lh=2.8).l_inf),
            lambda: (
                f"α_h solves α³ + 3α − 1 = 0: α_h ≈ {_healthy_stretch():.6f}, so l∞ = 3.5 − 2.8 α_h = "
                f"{float(tumour.layered(d=3.5, Lh=2.8).l_inf):.6f} a (1.32)."
            ),
        ),
        Exercise(
            "02.5",
            "erratum",
            4,
            "Which of the printed results (1.13), (1.14a) and (1.16b) are errata of the chapter? "
            "Answer with a "
            "list of labels, possibly empty (`[]`). Evaluate each printed form against its derivation.",
            "compare each printed form with the derived one (show(label)); a scrambled fraction is "
            "no erratum.",
            lambda: _errata_among("1.13", "1.14a", "1.16b"),
            lambda: (
                "Errata among them: "
                + (", ".join(sorted(_errata_among("1.13", "1.14a", "1.16b"))) or "none")
                + ". "
                + "; ".join(
                    f"({lab}) is judged '{chapter[lab].verdict}'" for lab in ("1.13", "1.14a", "1.16b")
                )
                + ". An erratum is mathematics that is wrong; the extraction's scrambled fractions are not."
            ),
        ),
    ]


def _homeostasis_exercises() -> list[Exercise]:
    from .. import rod

    return [
        Exercise(
            "03.1",
            "numeric",
            1,
            "A neo-Hookean rod ($\\mu = 1$) grows between walls towards the homeostatic stress "
            "$\\sigma^* = 3$. "
            "Find the equilibrium elastic stretch $\\alpha^*$.",
            "solve µ(α² − 1/α) = σ* for its positive root.",
            lambda: float(rod.homeostatic_stretch(3.0, 1.0)),
            lambda: (
                "α*³ − 3α* − 1 = 0, whose positive root is 2 cos(π/9) = "
                f"{float(rod.homeostatic_stretch(3.0, 1.0)):.6f}: a tensile target stretches the rod (1.21a)."
            ),
        ),
        Exercise(
            "03.2",
            "derivation",
            2,
            "Linearise the growth law between walls about its equilibrium $\\alpha^*$: give the "
            "rate $\\omega$ of "
            "$\\dot{\\delta} = \\omega\\,\\delta$ for the neo-Hookean rod as a SymPy expression in "
            "`k`, `mu`, "
            "`alpha_star` (its symbols: `exercise(KEY).symbols`).",
            "ω = −k α* σ'(α*) with σ(α) = µ(α² − 1/α).",
            lambda: chapter["1.21d"].result.rhs,
            lambda: (
                f"σ'(α) = µ(2α + 1/α²), so ω = −k α* σ'(α*) = {_m(chapter['1.21d'].result.rhs)} < 0: the "
                "equilibrium attracts (1.21d)."
            ),
        ),
        Exercise(
            "03.3",
            "numeric",
            3,
            "The same target $\\sigma^* = 3$ for a stiffer rod, $\\mu = 2$. Find $\\alpha^*$; is it "
            "closer to 1?",
            "only σ*/µ matters: solve α² − 1/α = 3/2.",
            lambda: float(rod.homeostatic_stretch(3.0, 2.0)),
            lambda: (
                "α² − 1/α = σ*/µ = 3/2 gives α³ − 1.5 α − 1 = 0, whose positive root is α* = "
                f"{float(rod.homeostatic_stretch(3.0, 2.0)):.6f}: closer to 1 than for µ = 1."
            ),
        ),
        Exercise(
            "03.4",
            "erratum",
            4,
            "§1.2.4 prints three results that morphosym finds wrong or ambiguous in the chapter "
            "itself. Which of "
            "them are judged errata (not merely ambiguous)? Answer with the list of labels.",
            "look for a sign in the neo-Hookean law, and for a result whose printed form contradicts its own "
            "derivation; an ambiguous one is not counted.",
            lambda: _errata("1.2.4"),
            lambda: (
                "The errata of §1.2.4: "
                + "; ".join(f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.2.4")))
                + ". (1.19) is ambiguous: it reads right under one of two readings of the extraction."
            ),
        ),
    ]


def _diagonal_growth_rate() -> float:
    """J̇_G/J_G for G = diag(e^t, e^{2t}, 1), from the determinant itself (not from (1.39))."""
    from ..symbols import t

    growth = sp.diag(sp.exp(t), sp.exp(2 * t), 1)
    return float(sp.simplify(sp.diff(growth.det(), t) / growth.det()))


def _balance_exercises() -> list[Exercise]:
    from ..constitutive import ENERGIES, uniaxial_stress
    from ..symbols import alpha

    def mooney() -> float:
        return float(uniaxial_stress(ENERGIES["mooney-rivlin"](0.3, 0.2)).subs(alpha, 2))

    return [
        Exercise(
            "04.1",
            "derivation",
            1,
            "The balance of linear momentum of a growing body (1.40) in local form: with the mass balance "
            "(1.37), the new mass's momentum and the momentum flux combine. Give "
            "$\\rho\\dot{\\mathbf{v}}$ as a "
            "SymPy expression in the body force $\\mathbf{b}$, the divergence of the stress "
            "$\\nabla\\cdot\\mathbf{T}$ and the supply $\\bar{\\mathbf{p}}$ (its symbols: "
            "`exercise(KEY).symbols`).",
            "apply Reynolds' transport theorem to ∫ρv dV; the mass balance removes the terms in v "
            "(ρ̇ + ρ∇·v).",
            lambda: chapter["1.41"].result.rhs,
            lambda: (
                f"ρ v̇ = {_m(chapter['1.41'].result.rhs)}: the growth terms γρv cancel with the mass "
                "balance, and the supply p̄ stays (1.41)."
            ),
        ),
        Exercise(
            "04.2",
            "numeric",
            2,
            "A Mooney–Rivlin material with $C_1 = 0.3$, $C_2 = 0.2$ in uniaxial tension with free lateral "
            "faces: find $\\sigma$ at the stretch $\\alpha = 2$.",
            "σ = 2(W₁ + W₂/α)(α² − 1/α) with W₁ = C1, W₂ = C2.",
            mooney,
            lambda: (
                f"σ = 2(0.3 + 0.2/2)(4 − 1/2) = 2 · 0.4 · 3.5 = {mooney():.6f}, from (1.48) with p "
                "eliminated by T22 = 0."
            ),
        ),
        Exercise(
            "04.3",
            "numeric",
            3,
            "The determinant of the growth tensor follows $\\dot{J}_G = J_G\\,\\mathrm{tr}(\\dot{\\mathbf{G}}"
            "\\mathbf{G}^{-1})$ (1.39). If $\\mathbf{G} = \\mathrm{diag}(e^{t}, e^{2t}, 1)$, what is "
            "$\\dot J_G/J_G$ at any time?",
            "Ġ G⁻¹ is diagonal with entries 1, 2, 0.",
            _diagonal_growth_rate,
            lambda: "Ġ G⁻¹ = diag(1, 2, 0) has trace 3, so J̇_G/J_G = 3: J_G = e^{3t} (1.39).",
        ),
        Exercise(
            "04.4",
            "erratum",
            4,
            "Two printed results of §1.3.2–1.3.3 are errata: a sign in an energy balance and a factor in a "
            "constitutive law. Which? Answer with the list of labels.",
            "heat flowing out through the boundary lowers the energy; and compare (1.49) with (1.48) for "
            "W = µ/2 (I1 − 3).",
            lambda: _errata("1.3.2", "1.3.3"),
            lambda: (
                "The errata: "
                + "; ".join(
                    f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.3.2", "1.3.3"))
                )
                + "."
            ),
        ),
    ]


def _growth_exercises() -> list[Exercise]:
    from ..growth import material_point

    def cauchy_growth() -> float:
        run = material_point("cauchy", "displacement", target=-0.5, stretch=1.0, k=1.0, t_end=0.5)
        return float(run.growth[-1])

    def equilibrium() -> float:
        from .. import rod

        return 1.0 / float(rod.homeostatic_stretch(-0.5, 1.0))

    return [
        Exercise(
            "05.1",
            "derivation",
            2,
            "For diagonal incompressible growth with $\\dot{\\mathbf{G}} = (\\mathbf{T} - "
            "\\mathbf{T}^*)\\mathbf{G}$, "
            "the dissipation is $\\mathbf{T} : (\\mathbf{T} - \\mathbf{T}^*) + \\bar\\eta$. Write "
            "it out in the "
            "principal stresses: a SymPy expression in `t1, t2, t3, t1_star, t2_star, t3_star, "
            "eta_bar` (its symbols: "
            "`exercise(KEY).symbols`).",
            "A : B = Σ A_ij B_ij; for diagonal tensors only three terms survive.",
            lambda: chapter["1.64"].result.rhs,
            lambda: (
                f"T : (T − T*) + η̄ = {_m(chapter['1.64'].result.rhs)}: compare it with the chapter's (1.64)."
            ),
        ),
        Exercise(
            "05.2",
            "numeric",
            2,
            "A material point under displacement control ($\\lambda = 1$), the Cauchy law with $k = 1$, "
            "$\\mu = 1$ and target $t^* = -0.5$: where does its growth $g$ settle as $t \\to \\infty$?",
            "at equilibrium the elastic stretch α = λ/g is the homeostatic stretch α*(t*).",
            equilibrium,
            lambda: f"g∞ = λ/α*(t*) with α*(−0.5) from (1.21a): g∞ = {equilibrium():.6f} (1.50a).",
        ),
        Exercise(
            "05.3",
            "numeric",
            3,
            "Integrate the same material point, from $g(0) = 1$, to $t = 0.5$ (use `material_point`): "
            "what is $g(0.5)$?",
            "run material_point with the law, the control, the target, the stretch, k and t_end = 0.5, "
            "and read the last entry of its growth.",
            cauchy_growth,
            lambda: f"g(0.5) = {cauchy_growth():.6f}, on its way to g∞: the relaxation rate is ω of (1.21d).",
            rel=1e-6,
        ),
        Exercise(
            "05.4",
            "erratum",
            4,
            "Two printed results of §1.3.5 are errata of the chapter. Which? Answer with the list of labels "
            "(derive the printed forms of the section, or compare them with `show(label)`).",
            "check the sign of the heat-flux term after the Mandel stress is introduced, and expand "
            "T : (T − T*).",
            lambda: _errata("1.3.5"),
            lambda: (
                "The errata: "
                + "; ".join(f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.3.5")))
                + "."
            ),
        ),
    ]


def _errata_exercises() -> list[Exercise]:
    from ..symbols import alpha, mu

    def overshoot() -> float:
        d = chapter["1.18b"]
        return float((d.printed.rhs - d.result.rhs).subs({alpha: 2, mu: 1.5}))

    among = ("1.14b", "1.36", "1.49a", "1.50c")
    return [
        Exercise(
            "06.1",
            "numeric",
            1,
            "The chapter's printed (1.18b) and the derived law at the stretch $\\alpha = 2$ with "
            "$\\mu = 1.5$: "
            "by how much does the printed stress exceed the derived one there?",
            "the two forms differ only in the sign of µ/α.",
            overshoot,
            lambda: (
                "The printed µ(α² + 1/α) exceeds the derived µ(α² − 1/α) by 2µ/α, which at α = 2, µ = 1.5 is "
                f"{overshoot():g}; at α = 1 the printed law gives 2µ where the unstretched rod carries none."
            ),
        ),
        Exercise(
            "06.2",
            "erratum",
            2,
            "Which of (1.14b), (1.36), (1.49a) and (1.50c) are errata of the chapter? Answer with "
            "the list of "
            "labels (use `show(label)` on each, and read the verdict and the note).",
            "an erratum is a printed form that is mathematically wrong; 'derived' and 'agrees' are not.",
            lambda: _errata_among(*among),
            lambda: "; ".join(f"({lab}): {chapter[lab].verdict}" for lab in among) + ".",
        ),
        Exercise(
            "06.3",
            "derivation",
            3,
            "The chapter's (1.49) writes the neo-Hookean energy as $W = \\mu(I_1 - 3)$. Derive the uniaxial "
            "stress with free lateral faces from (1.48) for this $W$, as a SymPy expression in `mu`, `alpha` "
            "(its symbols: `exercise(KEY).symbols`), and compare it with the law §1.2 uses.",
            "T = 2 W₁ B − p 1 with B = diag(α², 1/α, 1/α) and W₁ = µ; eliminate p with T22 = 0.",
            lambda: chapter["1.49a"].result.rhs,
            lambda: (
                f"σ = T11 − T22 = {_m(chapter['1.49a'].result.rhs)}: twice the law of §1.2, µ(α² − 1/α). "
                "The chapter's three normalisations of µ disagree (1.49a)."
            ),
        ),
        Exercise(
            "06.4",
            "derivation",
            4,
            "The chapter's energy balance (1.43) has a wrong sign. Derive the rate of change of the energy, "
            "$\\dot E + \\dot K$, from the balance of energy with the heat flux $\\mathbf{q}$ "
            "*leaving* through "
            "the boundary, and give it as a SymPy expression in the named terms (its symbols: "
            "`exercise(KEY).symbols`: mechanical power, heat conducted out, heat supplied, and the two "
            "growth terms).",
            "heat conducted out through the boundary lowers the energy: its term enters with a minus sign.",
            lambda: chapter["1.43"].result.rhs,
            lambda: f"{_m(chapter['1.43'].result.rhs)}: {_printed_vs_derived('1.43')} (1.43).",
        ),
    ]


def _tube_exercises() -> list[Exercise]:
    from .. import tube

    def radius() -> float:
        return tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.0, 1.0), (1.0, 1.1, 1.0)).a

    def angle() -> float:
        import math

        return math.degrees(tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.1, 1.0), (1.0, 1.0, 1.0)).opening_angle())

    return [
        Exercise(
            "07.1",
            "derivation",
            1,
            "Radial equilibrium says $\\sigma_{\\theta\\theta} = (r\\sigma_{rr})'$. Give the wall's "
            "hoop force "
            "$\\int_a^b \\sigma_{\\theta\\theta}\\,dr$ as a SymPy expression in the faces' radii and radial "
            "stresses (its symbols: `exercise(KEY).symbols`).",
            "integrate a derivative: the fundamental theorem of calculus.",
            lambda: chapter["T.4"].result.rhs,
            lambda: (
                f"∫σ_θθ dr = [r σ_rr] from a to b = {_m(chapter['T.4'].result.rhs)} (T.4): zero "
                f"when both "
                "faces are free, so the residual hoop stress changes sign across the wall."
            ),
        ),
        Exercise(
            "07.2",
            "numeric",
            2,
            "The tube $A = 1$, $H = 1.5$, $B = 2$ in plane strain, its outer layer grown by "
            "$\\gamma_\\theta = 1.1$ (everything else 1, equal moduli). Find the current inner radius $a$ "
            "with `tube.bilayer`.",
            "tube.bilayer(A, H, B, inner, outer) with the triples (γ_r, γ_θ, γ_z); read .a",
            radius,
            lambda: f"a = {radius():.6f}: the outer layer's extra hoop length pulls the bore open.",
        ),
        Exercise(
            "07.3",
            "numeric",
            3,
            "The same tube with the *inner* layer grown by $\\gamma_\\theta = 1.1$ instead: cut it along a "
            "radius. By how many degrees does it open?",
            "opening_angle() returns radians.",
            angle,
            lambda: (
                f"Φ = {angle():.4f}°: hoop compression at the bore is released, and the ring springs open."
            ),
            rel=1e-6,
        ),
        Exercise(
            "07.4",
            "erratum",
            3,
            "Which of the tube's records (T.1) to (T.8) are errata of the chapter? Answer with a list of "
            "labels, possibly empty.",
            "what does the chapter print about the tube?",
            lambda: {d.label for d in chapter if d.label.startswith("T.") and d.verdict == "erratum"},
            lambda: (
                "None: the chapter prints no tube at all (its conclusion only names it), so "
                "every tube record "
                "is 'derived', morphosym's own addition."
            ),
        ),
    ]


#: every exercise by key, notebook by notebook (its value, the prompts, is not printed in the API pages)
#:
#: :meta hide-value:
EXERCISES: dict[str, Exercise] = {
    e.key: e
    for e in (
        *_rod_exercises(),
        *_tumour_exercises(),
        *_homeostasis_exercises(),
        *_balance_exercises(),
        *_growth_exercises(),
        *_errata_exercises(),
        *_tube_exercises(),
    )
}
