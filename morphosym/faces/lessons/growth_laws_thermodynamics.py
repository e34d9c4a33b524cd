"""The graded exercises of the lesson ``derivations/05_growth_laws_thermodynamics.py``
(§1.3.4–§1.3.5: growth laws and thermodynamics), as data: one
:class:`~morphosym.faces.exercises.Exercise` each, by keyword; the answers are computed from morphosym."""

from __future__ import annotations

import sympy as sp  # noqa: F401

from ..._derivation import chapter
from ...theory.growth import material_point
from .._exercise import Exercise, _errata, _errata_among, _m, _printed_vs_derived  # noqa: F401


def cauchy_growth() -> float:
    run = material_point("cauchy", "displacement", target=-0.5, stretch=1.0, k=1.0, t_end=0.5)
    return float(run.growth[-1])


def equilibrium() -> float:
    from ... import rod

    return 1.0 / float(rod.homeostatic_stretch(-0.5, 1.0))


#: the lesson's exercises, by rising difficulty
EXERCISES = (
    Exercise(
        key="05.1",
        kind="derivation",
        level=2,
        prompt="For diagonal incompressible growth with $\\dot{\\mathbf{G}} = (\\mathbf{T} - "
        "\\mathbf{T}^*)\\mathbf{G}$, "
        "the dissipation is $\\mathbf{T} : (\\mathbf{T} - \\mathbf{T}^*) + \\bar\\eta$. Write "
        "it out in the "
        "principal stresses: a SymPy expression in `t1, t2, t3, t1_star, t2_star, t3_star, "
        "eta_bar` (its symbols: "
        "`exercise(KEY).symbols`).",
        hint="A : B = Σ A_ij B_ij; for diagonal tensors only three terms survive.",
        expected=lambda: chapter["1.64"].result.rhs,
        explain=lambda: (
            f"T : (T − T*) + η̄ = {_m(chapter['1.64'].result.rhs)}: compare it with the chapter's (1.64)."
        ),
    ),
    Exercise(
        key="05.2",
        kind="numeric",
        level=2,
        prompt="A material point under displacement control ($\\lambda = 1$), the Cauchy law with $k = 1$, "
        "$\\mu = 1$ and target $t^* = -0.5$: where does its growth $g$ settle as $t \\to \\infty$?",
        hint="at equilibrium the elastic stretch α = λ/g is the homeostatic stretch α*(t*).",
        expected=equilibrium,
        explain=lambda: f"g∞ = λ/α*(t*) with α*(−0.5) from (1.21a): g∞ = {equilibrium():.6f} (1.50a).",
    ),
    Exercise(
        key="05.3",
        kind="numeric",
        level=3,
        prompt="Integrate the same material point, from $g(0) = 1$, to $t = 0.5$ (use `material_point`): "
        "what is $g(0.5)$?",
        hint="run material_point with the law, the control, the target, the stretch, k and t_end = 0.5, "
        "and read the last entry of its growth.",
        expected=cauchy_growth,
        explain=lambda: (
            f"g(0.5) = {cauchy_growth():.6f}, on its way to g∞: the relaxation rate is ω of (1.21d)."
        ),
        rel=1e-6,
    ),
    Exercise(
        key="05.4",
        kind="erratum",
        level=4,
        prompt="Two printed results of §1.3.5 are errata of the chapter. Which? Answer with the list of "
        "labels "
        "(derive the printed forms of the section, or compare them with `show(label)`).",
        hint="check the sign of the heat-flux term after the Mandel stress is introduced, and expand "
        "T : (T − T*).",
        expected=lambda: _errata("1.3.5"),
        explain=lambda: (
            "The errata: "
            + "; ".join(f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.3.5")))
            + "."
        ),
    ),
)
