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
)
