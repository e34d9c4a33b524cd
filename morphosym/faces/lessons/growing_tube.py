"""The graded exercises of the lesson ``derivations/07_growing_tube.py`` (§1.4: the growing tube): data, one
:class:`~morphosym.faces.exercises.Exercise` each, by keyword; the answers are computed from morphosym."""

from __future__ import annotations

import sympy as sp  # noqa: F401

from ... import tube
from ..._derivation import chapter
from .._exercise import Exercise, _errata, _errata_among, _m, _printed_vs_derived  # noqa: F401


def radius() -> float:
    return tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.0, 1.0), (1.0, 1.1, 1.0)).a


def angle() -> float:
    import math

    return math.degrees(tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.1, 1.0), (1.0, 1.0, 1.0)).opening_angle())


def onset() -> float:
    return tube.folding(1.0, 1.2, 2.0, mu_outer=2.0, outer_face="fixed").critical(6)


def _stiff_mucosa() -> tube.Folding:
    return tube.folding(1.0, 1.05, 2.0, mu_inner=20.0, mu_outer=1.0, outer_face="free", modes=range(6, 19))


def pattern() -> int:
    return _stiff_mucosa().mode


def _pattern_explained() -> str:
    import math

    folds = _stiff_mucosa()
    length = 2 * math.pi * 0.05 * (20.0 / 3.0) ** (1.0 / 3.0)
    return (
        f"n_cr = {folds.mode} folds, at g_cr = {folds.growth:.5f}. The film's wavelength "
        f"2πh(µ_f/3µ_s)^(1/3) = {length:.4f} fits 2πA/ℓ = {2 * math.pi / length:.2f} times round the bore: "
        "the flat film's estimate, which the tube's curvature and its finite strain correct by about "
        "one fold (T.11 is its limit as h → 0)."
    )


#: the lesson's exercises, by rising difficulty
EXERCISES = (
    Exercise(
        key="07.1",
        kind="derivation",
        level=1,
        prompt="Radial equilibrium says $\\sigma_{\\theta\\theta} = (r\\sigma_{rr})'$. Give the wall's "
        "hoop force "
        "$\\int_a^b \\sigma_{\\theta\\theta}\\,dr$ as a SymPy expression in the faces' radii and radial "
        "stresses (its symbols: `exercise(KEY).symbols`).",
        hint="integrate a derivative: the fundamental theorem of calculus.",
        expected=lambda: chapter["T.4"].result.rhs,
        explain=lambda: (
            f"∫σ_θθ dr = [r σ_rr] from a to b = {_m(chapter['T.4'].result.rhs)} (T.4): zero "
            f"when both "
            "faces are free, so the residual hoop stress changes sign across the wall."
        ),
    ),
    Exercise(
        key="07.2",
        kind="numeric",
        level=2,
        prompt="The tube $A = 1$, $H = 1.5$, $B = 2$ in plane strain, its outer layer grown by "
        "$\\gamma_\\theta = 1.1$ (everything else 1, equal moduli). Find the current inner radius $a$ "
        "with `tube.bilayer`.",
        hint="tube.bilayer(A, H, B, inner, outer) with the triples (γ_r, γ_θ, γ_z); read .a",
        expected=radius,
        explain=lambda: f"a = {radius():.6f}: the outer layer's extra hoop length pulls the bore open.",
    ),
    Exercise(
        key="07.3",
        kind="numeric",
        level=3,
        prompt="The same tube with the *inner* layer grown by $\\gamma_\\theta = 1.1$ instead: cut it "
        "along a "
        "radius. By how many degrees does it open?",
        hint="opening_angle() returns radians.",
        expected=angle,
        explain=lambda: (
            f"Φ = {angle():.4f}°: hoop compression at the bore is released, and the ring springs open."
        ),
        rel=1e-6,
    ),
    Exercise(
        key="07.4",
        kind="erratum",
        level=3,
        prompt="Which of the tube's records (T.1) to (T.8) are errata of the chapter? Answer with a list of "
        "labels, possibly empty.",
        hint="what does the chapter print about the tube?",
        expected=lambda: {d.label for d in chapter if d.label.startswith("T.") and d.verdict == "erratum"},
        explain=lambda: (
            "None: the chapter prints no tube at all (its conclusion only names it), so "
            "every tube record "
            "is 'derived', morphosym's own addition."
        ),
    ),
    Exercise(
        key="07.5",
        kind="numeric",
        level=2,
        prompt=r"Mucosal folding: the tube $A = 1$, $H = 1.2$, $B = 2$ held at its outer face, its mucosa "
        r"twice as soft as the outer layer ($\mu_i = 1$, $\mu_o = 2$), grown isotropically. At what "
        r"growth $g_{\mathrm{cr}}$ does the mode of 6 folds appear?",
        hint="tube.folding(A, H, B, mu_outer=..., outer_face='fixed').critical(n)",
        expected=onset,
        explain=lambda: (
            f"g_cr(6) = {onset():.6f}: the first growth at which the incremental problem of 6 folds "
            "has a solution with the bore free and the outer face held."
        ),
        rel=1e-7,
    ),
    Exercise(
        key="07.6",
        kind="numeric",
        level=4,
        prompt=r"A thin stiff mucosa: $A = 1$, $H = 1.05$, $B = 2$, $\mu_i = 20$, $\mu_o = 1$, the outer "
        "face free. First predict the number of folds from the film–substrate wavelength "
        r"$\ell = 2\pi h(\mu_f/3\mu_s)^{1/3}$ ($n \approx 2\pi A/\ell$), then find the pattern "
        r"$n_{\mathrm{cr}}$ that the tube selects among $n = 6, \dots, 18$.",
        hint="tube.folding(..., modes=range(6, 19)).mode; h = H − A",
        expected=pattern,
        explain=_pattern_explained,
        rel=1e-6,  # a whole number: any other is refused
    ),
)
