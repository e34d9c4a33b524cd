"""Euler buckling of the incompressible neo-Hookean tube under axial compression (T.8), solved from the
three-dimensional incremental equations, and its slender limit, Euler's formula.

The base state: the tube of reference radii A < B and length L (hinged ends) compressed to λ < 1,
homogeneous, with lateral stretch λ^{-1/2}, B = diag(1/λ, 1/λ, λ²) and p̄ = µ/λ (faces free). The
incremental displacement u = (U cos θ sin kz, V sin θ sin kz, W cos θ cos kz), k = π/(λL) (mode
n = 1, the Euler mode), with the incremental pressure Q cos θ sin kz, satisfies
µ B_pq u_i,pq = ∂_i ṗ and div u = 0; the incremental traction on r = const is
ṡ_ri = µ B_rr ∂_r u_i + p̄ (grad u)ᵀ e_r − ṗ e_r. Two independent solvers find the λ at which a
non-trivial u with traction-free faces exists, both on the one system SymPy derives in
:mod:`~morphosym.tube.incremental`: shooting (the 3×3 determinant of the face tractions of three
solutions, SciPy ODE integration) and Chebyshev collocation of the same boundary-value problem (the
determinant of its matrix); :func:`euler_buckling` returns the shooting root, which the tests hold
against the collocation root to 1e-8.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import Constraint, Parameter, lambdified
from ..symbols import (
    A_tube,
    B_tube,
    E_in,
    E_out,
    E_young,
    H_tube,
    I_area,
    I_in,
    I_out,
    L_tube,
    P_cr,
    S_area,
    S_in,
    S_out,
    epsilon_cr,
    mu_in,
    mu_out,
)

__all__ = [
    "GrownBuckling",
    "collocation_buckling",
    "critical_strain",
    "euler_buckling",
    "euler_strain",
    "grown_buckling",
    "weighted_euler_strain",
]


def _homogeneous_determinant(
    lam: float, A: float, B: float, L: float, mu: float, method: str, energy: Any = None
) -> float:
    """The bifurcation determinant of the growth-free tube compressed to λ, by either solver (T.8);
    ``energy`` W(I1, I2) (validated, numeric constants), default neo-Hookean."""
    from . import incremental

    layers = incremental.homogeneous(A, B, lam, mu) if energy is None else _compressed(A, B, lam, mu, energy)
    k = math.pi / (lam * L)
    if method == "shooting":
        return incremental.shooting_determinant(layers, k)
    return incremental.collocation_determinant(layers, k, n=28)


def _compressed(A: float, B: float, lam: float, mu: float, energy: Any) -> list[Any]:
    """The growth-free tube of energy µ·W compressed to λ: stretches (λ^(-1/2), λ^(-1/2), λ), the faces
    free (σ_rr = 0, so p̄ = µ α_r W_r), every coefficient constant."""
    from . import _general, incremental

    at, az = lam**-0.5, lam
    moduli, _ = _general.moduli_3d(energy)
    with np.errstate(all="ignore"):
        values = [mu * float(m) for m in moduli(at, az)]
        pbar = mu * float(_general._material(energy).radial(at, az))
    coefficients = (*values, pbar, *([0.0] * len(incremental.RATES)), 0.0)
    if not all(math.isfinite(v) for v in coefficients):
        raise ValueError(f"the tube compressed to λ = {lam:.6g} leaves the energy W's domain")
    return [incremental.Layer(A / math.sqrt(lam), B / math.sqrt(lam), mu, lambda r: coefficients)]


def _energy(W: Any) -> Any:
    """W validated for the tube (numeric constants), as the expression that keys the caches; None for
    the neo-Hookean default."""
    if W is None:
        return None
    from . import _general

    return _general.material(W).energy


def collocation_buckling(A: float, B: float, L: float, mu: float = 1.0, W: Any = None) -> float:
    """λ_cr by Chebyshev collocation, the second solver (T.8): the sign change of det nearest Euler's.

    Parameters
    ----------
    A, B, L, mu, W
        As :func:`euler_buckling`.

    Returns
    -------
    float
    """
    A_, B_, L_, _ = _validate(A, B, L, mu)
    energy = _energy(W)
    a, slenderness = A_ / B_, L_ / B_  # λ_cr depends on the shape only, not on µ nor on the scale

    def f(lam: float) -> float:
        return _homogeneous_determinant(lam, a, 1.0, slenderness, 1.0, "collocation", energy)

    low, high = _bracket(f, slenderness, a, 1.0)
    return float(brentq(f, low, high, xtol=1e-15, rtol=1e-14, maxiter=200))


def _bracket(f: Callable[[float], float], L: float, A: float, B: float) -> tuple[float, float]:
    euler = euler_strain(A, B, L)
    guess = max(1.0 - euler, 0.05)
    low, high = max(guess - 3 * euler - 0.02, 0.05), min(guess + 0.5 * euler, 0.999999)
    grid = np.linspace(high, low, 41)
    values = [f(x) for x in grid]
    for x0, x1, f0, f1 in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True):
        if f0 == 0 or f0 * f1 < 0:
            return float(x1), float(x0)
    raise ValueError("no buckling stretch found between the Euler estimate's bounds")


def euler_strain(A: float, B: float, L: float) -> float:
    """Euler's critical strain of the incompressible tube, π²(A² + B²)/(4L²) (T.8)."""
    return math.pi**2 * (A**2 + B**2) / (4 * L**2)


def weighted_euler_strain(a: float, h: float, b: float, L: float, mu_inner: float, mu_outer: float) -> float:
    """Euler's strain of a two-layer column, π² Σµ(r₁⁴ − r₀⁴)/(4L² Σµ(r₁² − r₀²)) (T.9).

    Euler's load π² Σ E I / L² over the column's axial stiffness Σ E S, each layer with its own
    E = 3µ (incompressible), I = π(r₁⁴ − r₀⁴)/4 and S = π(r₁² − r₀²); with one modulus it is
    :func:`euler_strain`. The yardstick against which growth's effect on buckling reads true for
    layers of unequal moduli. The twin of the record T.9, at the radii and length given.

    Parameters
    ----------
    a, h, b : float
        Radii of the inner face, the interface and the outer face, 0 < a < h < b.
    L : float
        Length, L > 2b (a column).
    mu_inner, mu_outer : float
        The layers' shear moduli, > 0.

    Returns
    -------
    float
    """
    from .._numeric import positive_number

    a_, h_, b_, L_, m_i, m_o = (
        positive_number(name, value)
        for name, value in (
            ("a", a),
            ("h", h),
            ("b", b),
            ("L", L),
            ("mu_inner", mu_inner),
            ("mu_outer", mu_outer),
        )
    )
    if not a_ < h_ < b_:
        raise ValueError(f"the radii must satisfy 0 < a < h < b, got a={a!r}, h={h!r}, b={b!r}")
    if not L_ > 2 * b_:
        raise ValueError(f"L must be > 2b for a column, got L={L!r}, b={b!r}")
    return float(chapter["T.9"].twin(A=a_, H=h_, B=b_, L=L_, mu_i=m_i, mu_o=m_o))


#: the thinnest bore the shooting resolves, as a fraction of the outer radius (thinner: a stiff, slow
#: integration from the bore; the solid cylinder is another problem)
_BORE = 1e-3
#: the largest Euler strain of a column: a shorter tube does not buckle as Euler's column
_COLUMN = 0.3
#: the slenderness L/B beyond which the critical strain comes from its slender expansion (below, the
#: 3D problem is solved; beyond, its root 1 − λ nears float64's resolution at 1 and loses digits)
_SLENDER = 400.0
#: the slendernesses at which the 3D problem is solved to fit the expansion's two coefficients
_FIT = (50.0, 100.0)


def _validate(A: float, B: float, L: float, mu: float) -> tuple[float, float, float, float]:
    from .._numeric import positive_number

    values = [positive_number(name, value) for name, value in (("A", A), ("B", B), ("L", L), ("mu", mu))]
    if not values[0] < values[1]:
        raise ValueError(f"A must be < B (a tube with a bore), got A={A!r}, B={B!r}")
    if not values[0] >= _BORE * values[1]:
        raise ValueError(
            f"A must be at least {_BORE:g} B (the solver resolves bores down to a thousandth of the outer "
            f"radius), got A={A!r}, B={B!r}"
        )
    if not values[2] > 2 * values[1]:
        raise ValueError(f"L must be > 2B for Euler buckling of a column, got L={L!r}, B={B!r}")
    if not euler_strain(values[0] / values[1], 1.0, values[2] / values[1]) < _COLUMN:
        shortest = math.pi * math.sqrt((values[0] ** 2 + values[1] ** 2) / (4 * _COLUMN))
        raise ValueError(
            f"L must exceed {shortest:.6g} for this tube to buckle as a column (Euler's strain "
            f"π²(A² + B²)/(4L²) below {_COLUMN}), got L={L!r}"
        )
    return values[0], values[1], values[2], values[3]


def _critical_strain_3d(a: float, slenderness: float, energy: Any = None) -> float:
    """1 − λ_cr of the 3D problem for B = 1, µ = 1 (λ_cr does not depend on µ nor on the scale)."""

    def f(lam: float) -> float:
        return _homogeneous_determinant(lam, a, 1.0, slenderness, 1.0, "shooting", energy)

    low, high = _bracket(f, slenderness, a, 1.0)
    return 1.0 - float(brentq(f, low, high, xtol=1e-15, rtol=1e-14, maxiter=200))


@cache
def _slender_coefficients(a: float, energy: Any = None) -> tuple[float, float]:
    """c, d of the slender expansion 1 − λ_cr = ε_E (1 + c (B/L)² + d (B/L)⁴), from the 3D problem
    solved at the two slendernesses of :data:`_FIT` (two equations, two unknowns)."""
    x = [1.0 / length**2 for length in _FIT]
    ratio = [_critical_strain_3d(a, length, energy) / euler_strain(a, 1.0, length) - 1.0 for length in _FIT]
    d = (ratio[1] / x[1] - ratio[0] / x[0]) / (x[1] - x[0])
    c = ratio[0] / x[0] - d * x[0]
    return c, d


def critical_strain(A: float, B: float, L: float, mu: float = 1.0, W: Any = None) -> float:
    """The critical axial strain 1 − λ_cr of the neo-Hookean tube, mode n = 1, hinged ends (T.8).

    Up to L/B = 400 the three-dimensional incremental problem is solved (shooting); beyond, where its
    root 1 − λ nears the resolution of float64 at 1, the slender expansion
    ε_E (1 + c (B/L)² + d (B/L)⁴) is evaluated, with ε_E Euler's strain and c, d fitted on the 3D
    problem at L/B = 50 and 100 (its next term is of order (B/L)⁶: below 1e-15 relative beyond 400).

    Parameters
    ----------
    A, B : float
        Reference inner and outer radii, 0 < A < B, A >= 1e-3 B.
    L : float
        Reference length, L > 2B and long enough that Euler's strain is below 0.3 (a column).
    mu : float
        Shear modulus, > 0 (the strain does not depend on it).
    W : sympy expression in I1, I2, optional
        The strain energy per unit modulus (numeric constants), from :mod:`morphosym.constitutive` or
        :func:`~morphosym.constitutive.parse_energy`; the tube stores µ·W. Default neo-Hookean,
        (I1 − 3)/2. Any W meets Euler's strain in the slender limit (E = 3 × its shear modulus).

    Returns
    -------
    float
        1 − λ_cr > 0.
    """
    A_, B_, L_, _ = _validate(A, B, L, mu)
    energy = _energy(W)
    a, slenderness = A_ / B_, L_ / B_
    if slenderness <= _SLENDER:
        return _critical_strain_3d(a, slenderness, energy)
    c, d = _slender_coefficients(round(a, 15), energy)
    x = 1.0 / slenderness**2
    return euler_strain(a, 1.0, slenderness) * (1.0 + c * x + d * x * x)


def euler_buckling(A: float, B: float, L: float, mu: float = 1.0, W: Any = None) -> float:
    """The critical axial stretch λ_cr < 1 of the compressed tube, mode n = 1, hinged ends (T.8).

    Parameters
    ----------
    A, B : float
        Reference inner and outer radii, 0 < A < B, A >= 1e-3 B.
    L : float
        Reference length, L > 2B and long enough that Euler's strain is below 0.3 (a column).
    mu : float
        Shear modulus, > 0 (λ_cr does not depend on it).
    W : sympy expression in I1, I2, optional
        The strain energy per unit modulus (numeric constants), from :mod:`morphosym.constitutive` or
        :func:`~morphosym.constitutive.parse_energy`; the tube stores µ·W. Default neo-Hookean: the
        moduli µ δ_ij B_pq; any other W through Ogden's principal moduli in the same equations.

    Returns
    -------
    float
        The largest λ < 1 at which the compressed tube admits a buckled state: 1 − :func:`critical_strain`
        (for a very slender tube, 1 − λ is below float64's resolution at 1: take the strain itself).
    """
    return 1.0 - critical_strain(A, B, L, mu, W)


# ============================================================================ (T.8) Euler's limit
_EULER = sp.pi**2 * (A_tube**2 + B_tube**2) / (4 * L_tube**2)


def _run_euler_limit(d: Derivation, p: dict[str, float]) -> tuple[Any, Any]:
    A_, B_ = p["A_over_B"], 1.0
    L_ = p["L_over_B"]
    return d.twin(A=A_, B=B_, L=L_), 1.0 - euler_buckling(A_, B_, L_)


@chapter.register("T.8")
def euler_limit() -> Derivation:
    """The slender tube buckles at Euler's strain π²(A² + B²)/(4L²), the 3D problem's limit (T.8)."""
    return Derivation(
        title="Euler buckling of the tube: the slender limit",
        section="1.4.3",
        assumptions=(
            "An incompressible neo-Hookean tube, reference radii A < B, length L ≫ B, hinged ends, "
            "compressed axially; no growth.",
            "Slender limit: Euler's column, P_cr = π² E I/L² with the small-strain Young's modulus "
            "E = 3µ of an incompressible solid, I = π(B⁴ − A⁴)/4 and the area S = π(B² − A²).",
        ),
        steps=(
            Step(
                sp.Eq(P_cr, sp.pi**2 * E_young * I_area / L_tube**2),
                "Euler's critical load of a hinged column",
                premise=True,
            ),
            Step(
                sp.Eq(epsilon_cr, P_cr / (E_young * S_area)),
                "small strains: the critical strain is the critical load over E S (Hooke's law)",
                premise=True,
            ),
            Step(
                sp.Eq(epsilon_cr, sp.pi**2 * I_area / (S_area * L_tube**2)),
                "the critical strain ε_cr = P_cr/(E S)",
                using=(
                    (epsilon_cr, P_cr / (E_young * S_area)),
                    (P_cr, sp.pi**2 * E_young * I_area / L_tube**2),
                ),
                by=(2, 1),
            ),
            Step(
                sp.Eq(I_area, sp.pi * (B_tube**4 - A_tube**4) / 4),
                "the second moment of area of the annulus A < R < B",
                premise=True,
            ),
            Step(sp.Eq(S_area, sp.pi * (B_tube**2 - A_tube**2)), "the area of the annulus", premise=True),
            Step(
                sp.Eq(epsilon_cr, _EULER),
                "with I/S = (B⁴ − A⁴)/(4(B² − A²)) = (A² + B²)/4",
                using=(
                    (epsilon_cr, sp.pi**2 * I_area / (S_area * L_tube**2)),
                    (I_area, sp.pi * (B_tube**4 - A_tube**4) / 4),
                    (S_area, sp.pi * (B_tube**2 - A_tube**2)),
                ),
                by=(3, 4, 5),
            ),
        ),
        result=sp.Eq(epsilon_cr, _EULER),
        printed=None,
        verdict="derived",
        note="Not in the chapter, whose conclusion says that growth can alter material properties "
        "through a stability analysis. The exact three-dimensional problem (the incremental "
        "equations of the "
        "neo-Hookean tube, solved by shooting and by Chebyshev collocation, which agree to 1e-12) "
        "reaches this strain with a relative error that falls as (B/L)²; µ drops out.",
        parameters=(
            Parameter.of(A_tube),
            Parameter.of(B_tube),
            Parameter(L_tube, 0, math.inf, meaning="reference length L > 2B"),
        ),
        checks=(
            _check(
                "the three-dimensional incremental problem of the compressed neo-Hookean tube "
                "(mode n = 1, hinged ends) solved by shooting with SciPy ODE integration: 1 − "
                "λ_cr at L/B from 200 to "
                "400, where the slender limit holds to about 8 (B/L)²",
                _run_euler_limit,
                {"A_over_B": (0.2, 0.8), "L_over_B": (200.0, 400.0)},
                tolerance=3e-4,
            ),
        ),
    )


# ===================================================================== (T.9) the two-layer column
_BENDING = mu_in * (H_tube**4 - A_tube**4) + mu_out * (B_tube**4 - H_tube**4)
_STIFFNESS = mu_in * (H_tube**2 - A_tube**2) + mu_out * (B_tube**2 - H_tube**2)
_WEIGHTED = sp.pi**2 * _BENDING / (4 * L_tube**2 * _STIFFNESS)


def _run_two_layer_limit(d: Derivation, p: dict[str, float]) -> tuple[Any, Any]:
    A_ = p["A_over_B"]
    H_ = A_ + p["H_fraction"] * (1.0 - A_)
    L_, ratio = p["L_over_B"], p["mu_ratio"]
    three_d = grown_buckling(A_, H_, 1.0, (1, 1, 1), (1, 1, 1), L_, ratio, 1.0)
    return d.twin(A=A_, H=H_, B=1.0, L=L_, mu_i=ratio, mu_o=1.0), three_d.strain


@chapter.register("T.9")
def two_layer_limit() -> Derivation:
    """The two-layer column buckles at π² Σµ(r₁⁴ − r₀⁴)/(4L² Σµ(r₁² − r₀²)) (T.9)."""
    I_i = sp.pi * (H_tube**4 - A_tube**4) / 4
    I_o = sp.pi * (B_tube**4 - H_tube**4) / 4
    S_i = sp.pi * (H_tube**2 - A_tube**2)
    S_o = sp.pi * (B_tube**2 - H_tube**2)
    load = sp.pi**2 * (E_in * I_in + E_out * I_out) / L_tube**2
    stiffness = E_in * S_in + E_out * S_out
    strain = sp.pi**2 * (E_in * I_in + E_out * I_out) / (stiffness * L_tube**2)
    return Derivation(
        title="Euler buckling of the two-layer tube: the slender limit",
        section="1.4.3",
        assumptions=(
            "Two bonded incompressible neo-Hookean layers, A < R < H with modulus µ_i and H < R < B with "
            "µ_o, length L ≫ B, hinged ends, compressed axially; no growth.",
            "Slender limit: Euler's composite column, the layers bending about the common axis with one "
            "curvature (plane sections stay plane), each with the small-strain Young's modulus E = 3µ of "
            "an incompressible solid.",
        ),
        steps=(
            Step(
                sp.Eq(P_cr, load),
                "Euler's critical load of a hinged column whose bending stiffness is the sum of the "
                "layers' E I",
                premise=True,
            ),
            Step(
                sp.Eq(epsilon_cr, P_cr / stiffness),
                "one axial strain in both layers: the load is carried in proportion to each layer's E S "
                "(Hooke's law)",
                premise=True,
            ),
            Step(
                sp.Eq(epsilon_cr, strain),
                "the critical strain ε_cr = P_cr/(E_i S_i + E_o S_o)",
                using=((epsilon_cr, P_cr / stiffness), (P_cr, load)),
                by=(2, 1),
            ),
            Step(sp.Eq(E_in, 3 * mu_in), "the inner layer's Young's modulus (incompressible)", premise=True),
            Step(sp.Eq(E_out, 3 * mu_out), "the outer layer's Young's modulus", premise=True),
            Step(sp.Eq(I_in, I_i), "the second moment of area of the annulus A < R < H", premise=True),
            Step(sp.Eq(I_out, I_o), "the second moment of area of the annulus H < R < B", premise=True),
            Step(sp.Eq(S_in, S_i), "the area of the annulus A < R < H", premise=True),
            Step(sp.Eq(S_out, S_o), "the area of the annulus H < R < B", premise=True),
            Step(
                sp.Eq(epsilon_cr, _WEIGHTED),
                "the factor 3 and the π of the areas cancel between the bending and the axial stiffness",
                using=(
                    (epsilon_cr, strain),
                    (E_in, 3 * mu_in),
                    (E_out, 3 * mu_out),
                    (I_in, I_i),
                    (I_out, I_o),
                    (S_in, S_i),
                    (S_out, S_o),
                ),
                by=(3, 4, 5, 6, 7, 8, 9),
            ),
        ),
        result=sp.Eq(epsilon_cr, _WEIGHTED),
        printed=None,
        verdict="derived",
        note="Not in the chapter. With µ_i = µ_o it is T.8's π²(A² + B²)/(4L²). This is the yardstick "
        "for growth's effect on buckling when the moduli differ: against the plain Euler strain of the "
        "grown shape, π²(a² + b²)/(4ℓ²), hoop growth of either layer lowers the critical strain's ratio "
        "at µ_i/µ_o = 1/2, so that the direction of the effect cannot be read from it; against this "
        "strain of the grown radii and length, inner hoop growth lowers the ratio and outer hoop growth "
        "raises it (the tests hold both, from the three-dimensional solver). Growth's effect does not "
        "vanish in the slender limit: the residual stress changes the layers' incremental stiffness, "
        "so the grown tube's critical strain is not this strain of its grown shape (at µ_i/µ_o = 1/2, "
        "A : H : B = 0.5 : 0.75 : 1 and L/B = 400, a hoop growth of 1.1 in the inner layer gave 0.9926 "
        "of it, in the outer layer 1.0083); the grown tube's solver takes that problem in three dimensions.",
        parameters=(
            Parameter.of(A_tube),
            Parameter.of(H_tube),
            Parameter.of(B_tube),
            Parameter(L_tube, 0, math.inf, meaning="reference length L > 2B"),
            Parameter.of(mu_in),
            Parameter.of(mu_out),
        ),
        constraints=(
            Constraint(sp.And(A_tube < H_tube, H_tube < B_tube), "the radii must satisfy A < H < B"),
        ),
        checks=(
            _check(
                "the three-dimensional incremental problem of the compressed two-layer neo-Hookean tube "
                "(mode n = 1, hinged ends; the grown tube's solver without growth) solved by shooting with "
                "SciPy ODE integration: 1 − λ_cr at L/B from 200 to 400, moduli in a ratio from 1/5 to 5",
                _run_two_layer_limit,
                {
                    "A_over_B": (0.2, 0.8),
                    "H_fraction": (0.2, 0.8),
                    "L_over_B": (200.0, 400.0),
                    "mu_ratio": (0.2, 5.0),
                },
                tolerance=3e-4,
            ),
        ),
    )


# ============================================================================ (T.9) the grown tube
@dataclass(frozen=True)
class GrownBuckling:
    """Euler buckling of a grown bilayer tube (T.9).

    Attributes
    ----------
    stretch : float
        The critical axial stretch λ_cr (relative to the reference length L).
    free_stretch : float
        The free tube's axial stretch (no axial force), the natural length after growth.
    strain : float
        The critical compressive strain from the natural length, 1 − λ_cr/λ_free.
    force : float
        The axial force at buckling, 2π ∫ σ_zz r dr (negative: compression), per µ of the inner layer.
    """

    stretch: float
    free_stretch: float
    strain: float
    force: float


@cache
def _radial_stress_function() -> Callable[..., Any]:
    """σ_rr of a layer (T.2's expression) lambdified once, for the base state's many evaluations."""

    from ._common import R0, gamma_r, gamma_theta, gamma_z, lam, mu, opening, r, r0, radial_stress, sigma0

    return lambdified((r, R0, r0, gamma_r, gamma_theta, gamma_z, lam, opening, mu, sigma0), radial_stress())


def _grown_layers(state: Any) -> list[Any]:
    """The base state's incremental coefficients of :data:`.incremental.COEFFICIENTS` in each layer of
    a neo-Hookean bilayer, from b_r, b_r', b_θ, b_z, p̄, p̄' of its closed forms (T.8)."""
    from .incremental import Layer, neo_hookean

    stress = _radial_stress_function()
    lam, kappa = state.axial_stretch, state.kappa
    layers = []
    for which in ("inner", "outer"):
        values = state._layer(which, 0.0)
        gt, modulus = values["gamma_theta"], values["mu"]
        jacobian = values["gamma_r"] * gt * values["gamma_z"]
        axial = lam / values["gamma_z"]
        low, high = (state.a, state.h) if which == "inner" else (state.h, state.b)
        arguments = tuple(values[name] for name in ("R0", "r0", "gamma_r", "gamma_theta", "gamma_z"))
        start = (values["lambda"], values["kappa"], modulus, values["sigma_0"])

        def coefficients(
            r: Any, gt=gt, modulus=modulus, jacobian=jacobian, axial=axial, arguments=arguments, start=start
        ) -> tuple[Any, ...]:  # r a float or an array of radii
            big2 = arguments[0] ** 2 + kappa * lam * (r**2 - arguments[1] ** 2) / jacobian
            hoop2 = kappa**2 * r**2 / (gt**2 * big2)
            radial2 = 1.0 / (hoop2 * axial**2)
            d_radial2 = gt**2 / (kappa**2 * axial**2) * 2.0 * (kappa * lam / jacobian - big2 / r**2) / r
            pbar = modulus * radial2 - np.asarray(stress(r, *arguments, *start), dtype=float)
            d_pbar = modulus * d_radial2 - modulus * (hoop2 - radial2) / r
            return neo_hookean(modulus, radial2, d_radial2, hoop2, axial**2, pbar, d_pbar)

        layers.append(Layer(low, high, modulus, coefficients))
    return layers


def _grown_state(lam: float, spec: dict[str, Any]) -> Any:
    """The grown bilayer of ``spec`` at the axial stretch λ: the closed forms (neo-Hookean), or the
    quadrature of :mod:`._general` where ``spec`` carries the layers' materials."""
    if "W_inner" in spec:
        from . import _general

        return _general._state(spec, _general._inner_radius(spec, lam, 1.0, spec["guess"]), lam, 1.0)
    from .bilayer import _solve_inner_radius, _state

    return _state(_solve_inner_radius(spec, lam, 1.0), spec, lam, 1.0)


def _grown_determinant(lam: float, spec: dict[str, Any], L: float, method: str) -> float:
    from . import incremental

    state = _grown_state(lam, spec)
    if "W_inner" in spec:
        from . import _general

        layers = _general.incremental_layers(state)
    else:
        layers = _grown_layers(state)
    k = math.pi / (lam * L)
    if method == "shooting":
        return incremental.shooting_determinant(layers, k)
    return incremental.collocation_determinant(layers, k)


def grown_buckling(
    A: float,
    H: float,
    B: float,
    inner: Any,
    outer: Any,
    L: float,
    mu_inner: float = 1.0,
    mu_outer: float = 1.0,
    method: str = "shooting",
    W: Any = None,
) -> GrownBuckling:
    """Euler buckling (n = 1, hinged ends) of the grown bilayer tube compressed axially (T.9).

    Parameters
    ----------
    A, H, B, inner, outer, mu_inner, mu_outer
        The bilayer of :func:`morphosym.tube.bilayer`.
    L : float
        Reference length, L > 2B.
    method : str
        ``"shooting"`` or ``"collocation"``: the two solvers of the incremental problem.
    W : sympy expression in I1, I2, or a pair of them, optional
        The layers' strain energy per unit modulus, as for :func:`morphosym.tube.bilayer` (layer i
        stores µ_i·W, or µ_i·W_i for a pair); default neo-Hookean. Any other W: the base state by
        quadrature and Ogden's principal moduli in the same incremental equations.

    Returns
    -------
    GrownBuckling
    """
    from .bilayer import bilayer

    if method not in ("shooting", "collocation"):
        raise ValueError(f"method must be 'shooting' or 'collocation', got {method!r}")
    free = bilayer(A, H, B, inner, outer, mu_inner, mu_outer, axial="free", W=W)
    _validate(A, B, L, 1.0)
    spec = {name: getattr(free, name) for name in ("A", "H", "B", "inner", "outer", "mu_inner", "mu_outer")}
    spec |= {"axial": "free", "pressure": 0.0}
    if W is not None:
        spec = {**free.spec, "axial": "free", "pressure": 0.0, "guess": free.a}  # with the materials
    estimate = euler_strain(free.a, free.b, free.axial_stretch * L) * free.axial_stretch
    if not estimate < _COLUMN * free.axial_stretch:
        raise ValueError(
            f"L={L!r} is too short for the grown tube to buckle as a column: Euler's strain of its grown "
            f"shape, π²(a² + b²)/(4ℓ²) = {estimate / free.axial_stretch:.3g}, must be below {_COLUMN}"
        )

    def f(lam: float) -> float:
        return _grown_determinant(lam, spec, L, method)

    grid = free.axial_stretch - estimate * np.linspace(0.3, 3.0, 28)
    values = [f(x) for x in grid]
    for x0, x1, f0, f1 in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True):
        if f0 * f1 < 0:
            lam = float(brentq(f, x1, x0, xtol=1e-14, rtol=1e-13, maxiter=100))
            break
    else:
        raise ValueError("no buckling stretch found near Euler's estimate for this grown tube")
    state = _grown_state(lam, spec)
    return GrownBuckling(lam, free.axial_stretch, 1 - lam / free.axial_stretch, state.axial_force())
