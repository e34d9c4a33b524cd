"""The graded exercises of the lesson ``derivations/02_tumour_growth.py``
(§1.2.3, §1.2.5: tumour growth), as data: one
:class:`~morphosym.faces.exercises.Exercise` each, by keyword; the answers are computed from morphosym."""

from __future__ import annotations

import sympy as sp  # noqa: F401

from ... import tumour
from ..._derivation import chapter
from .._exercise import Exercise, _errata, _errata_among, _m, _printed_vs_derived  # noqa: F401


def _healthy_stretch() -> float:
    """The positive root of α³ + 3α − 1 (Fig 1.5's healthy layer at σ = σ*), by numpy."""
    import numpy as np

    roots = np.roots([1.0, 0.0, 3.0, -1.0])
    return float(min(root.real for root in roots if abs(root.imag) < 1e-12 and root.real > 0))


def critical() -> float:
    """The critical radius of exercise 02.3's sphere (1.16b)."""
    return float(tumour.sphere_critical_radius(2.0, 3.0, 1.0))


#: the lesson's exercises, by rising difficulty
EXERCISES = (
    Exercise(
        key="02.1",
        kind="derivation",
        level=1,
        prompt="Phase 1 of the 1D tumour: the nutrient reaches everywhere and the front moves at "
        "$\\dot l = \\kappa u_0 l (1 - 2l^2/(3a^2))$. Give the speed at $l = a$ as a SymPy expression in "
        "`kappa`, `u0`, `a` (its symbols: `exercise(KEY).symbols`).",
        hint="substitute l = a in the Phase 1 speed.",
        expected=lambda: chapter["1.14c"].steps[1].relation.rhs,
        explain=lambda: (
            f"At l = a the speed is κ u0 a (1 − 2/3) = {_m(chapter['1.14c'].steps[1].relation.rhs)}, the "
            "Phase 2 speed: the front's speed is continuous at the switch (1.14c)."
        ),
    ),
    Exercise(
        key="02.2",
        kind="numeric",
        level=2,
        prompt="A tumour of radius $b$ in a bath with $D = 2$, $Q = 3$, $U_b = 1$: below which radius has "
        "it no "
        "necrotic core? Give $b_{\\mathrm{cr}}$.",
        hint="the centre value of the nutrient, U_b − Q b²/(6D), must stay >= 0.",
        expected=critical,
        explain=lambda: (
            f"u(0) = U_b − Q b²/(6D) = 0 gives b_cr = √(6 D U_b/Q) = √4 = {critical():.6f} (1.16b)."
        ),
    ),
    Exercise(
        key="02.3",
        kind="numeric",
        level=3,
        prompt="The 1D tumour starts at $l_0 = 0.1a$ with $\\kappa u_0 = 1$ and $a = 1$. At which time "
        "$t_{\\mathrm{cr}}$ "
        "does its front reach $l = a$ and switch to Phase 2?",
        hint="separate variables in the Phase 1 law l̇ = κu0 l (1 − 2l²/(3a²)) and integrate from l0 to a.",
        expected=lambda: float(tumour.crossover_time(0.1, 1.0, 1.0)),
        explain=lambda: (
            "Separating variables, κu0 t = ln(l/l0) − ½ ln[(3a² − 2l²)/(3a² − 2l0²)]; at l = a, "
            f"t_cr = ln 10 + ½ ln(2.98) ≈ {float(tumour.crossover_time(0.1, 1.0, 1.0)):.6f} (1.14a)."
        ),
    ),
    Exercise(
        key="02.4",
        kind="numeric",
        level=4,
        prompt="The tumour between walls (Fig 1.5), with $d = 3.5a$ and $L_h = 2.8a$: its front tends to "
        "$l_\\infty = d - \\alpha_h L_h$, where $\\alpha_h$ is the healthy layer's stretch at "
        "the homeostatic "
        "stress. Fig 1.5's tissues follow $\\sigma = (\\mu_i/3)(\\alpha^2 - 1/\\alpha)$ (the "
        "chapter's own "
        "normalisation of $\\mu$, see (1.49a)) with $\\mu_h = -\\sigma^*$, so at $\\sigma = "
        "\\sigma^*$ the "
        "stretch solves $\\alpha^2 - 1/\\alpha = -3$. Find $l_\\infty/a$.",
        hint="α_h is the positive root of α³ + 3α − 1 = 0 (about 0.32); then l∞ = d − α_h L_h.",
        expected=lambda: float(tumour.layered(d=3.5, Lh=2.8).l_inf),
        explain=lambda: (
            f"α_h solves α³ + 3α − 1 = 0: α_h ≈ {_healthy_stretch():.6f}, so l∞ = 3.5 − 2.8 α_h = "
            f"{float(tumour.layered(d=3.5, Lh=2.8).l_inf):.6f} a (1.32)."
        ),
    ),
    Exercise(
        key="02.5",
        kind="erratum",
        level=4,
        prompt="Which of the printed results (1.13), (1.14a) and (1.16b) are errata of the chapter? "
        "Answer with a "
        "list of labels, possibly empty (`[]`). Evaluate each printed form against its derivation.",
        hint="compare each printed form with the derived one (show(label)); a scrambled fraction is "
        "no erratum.",
        expected=lambda: _errata_among("1.13", "1.14a", "1.16b"),
        explain=lambda: (
            "Errata among them: "
            + (", ".join(sorted(_errata_among("1.13", "1.14a", "1.16b"))) or "none")
            + ". "
            + "; ".join(f"({lab}) is judged '{chapter[lab].verdict}'" for lab in ("1.13", "1.14a", "1.16b"))
            + ". An erratum is mathematics that is wrong; the extraction's scrambled fractions are not."
        ),
    ),
)
