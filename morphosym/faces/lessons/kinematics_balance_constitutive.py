"""The graded exercises of the lesson ``derivations/04_kinematics_balance_constitutive.py``
(§1.3.1–§1.3.3: kinematics, balance, constitutive laws), as data: one
:class:`~morphosym.faces.exercises.Exercise` each, by keyword; the answers are computed from morphosym."""

from __future__ import annotations

import sympy as sp

from ..._derivation import chapter
from ...symbols import alpha
from ...theory.constitutive import ENERGIES, uniaxial_stress
from .._exercise import Exercise, _errata, _errata_among, _m, _printed_vs_derived  # noqa: F401


def _diagonal_growth_rate() -> float:
    """J̇_G/J_G for G = diag(e^t, e^{2t}, 1), from the determinant itself (not from (1.39))."""
    from ...symbols import t

    growth = sp.diag(sp.exp(t), sp.exp(2 * t), 1)
    return float(sp.simplify(sp.diff(growth.det(), t) / growth.det()))


def mooney() -> float:
    return float(uniaxial_stress(ENERGIES["mooney-rivlin"](0.3, 0.2)).subs(alpha, 2))


#: the lesson's exercises, by rising difficulty
EXERCISES = (
    Exercise(
        key="04.1",
        kind="derivation",
        level=1,
        prompt="The balance of linear momentum of a growing body (1.40) in local form: with the mass balance "
        "(1.37), the new mass's momentum and the momentum flux combine. Give "
        "$\\rho\\dot{\\mathbf{v}}$ as a "
        "SymPy expression in the body force $\\mathbf{b}$, the divergence of the stress "
        "$\\nabla\\cdot\\mathbf{T}$ and the supply $\\bar{\\mathbf{p}}$ (its symbols: "
        "`exercise(KEY).symbols`).",
        hint="apply Reynolds' transport theorem to ∫ρv dV; the mass balance removes the terms in v "
        "(ρ̇ + ρ∇·v).",
        expected=lambda: chapter["1.41"].result.rhs,
        explain=lambda: (
            f"ρ v̇ = {_m(chapter['1.41'].result.rhs)}: the growth terms γρv cancel with the mass "
            "balance, and the supply p̄ stays (1.41)."
        ),
    ),
    Exercise(
        key="04.2",
        kind="numeric",
        level=2,
        prompt="A Mooney–Rivlin material with $C_1 = 0.3$, $C_2 = 0.2$ in uniaxial tension with free lateral "
        "faces: find $\\sigma$ at the stretch $\\alpha = 2$.",
        hint="σ = 2(W₁ + W₂/α)(α² − 1/α) with W₁ = C1, W₂ = C2.",
        expected=mooney,
        explain=lambda: (
            f"σ = 2(0.3 + 0.2/2)(4 − 1/2) = 2 · 0.4 · 3.5 = {mooney():.6f}, from (1.48) with p "
            "eliminated by T22 = 0."
        ),
    ),
    Exercise(
        key="04.3",
        kind="numeric",
        level=3,
        prompt="The determinant of the growth tensor follows $\\dot{J}_G = "
        "J_G\\,\\mathrm{tr}(\\dot{\\mathbf{G}}"
        "\\mathbf{G}^{-1})$ (1.39). If $\\mathbf{G} = \\mathrm{diag}(e^{t}, e^{2t}, 1)$, what is "
        "$\\dot J_G/J_G$ at any time?",
        hint="Ġ G⁻¹ is diagonal with entries 1, 2, 0.",
        expected=_diagonal_growth_rate,
        explain=lambda: "Ġ G⁻¹ = diag(1, 2, 0) has trace 3, so J̇_G/J_G = 3: J_G = e^{3t} (1.39).",
    ),
    Exercise(
        key="04.4",
        kind="erratum",
        level=4,
        prompt="Two printed results of §1.3.2–1.3.3 are errata: a sign in an energy balance and a factor "
        "in a "
        "constitutive law. Which? Answer with the list of labels.",
        hint="heat flowing out through the boundary lowers the energy; and compare (1.49) with (1.48) for "
        "W = µ/2 (I1 − 3).",
        expected=lambda: _errata("1.3.2", "1.3.3"),
        explain=lambda: (
            "The errata: "
            + "; ".join(
                f"({label}): {_printed_vs_derived(label)}" for label in sorted(_errata("1.3.2", "1.3.3"))
            )
            + "."
        ),
    ),
)
