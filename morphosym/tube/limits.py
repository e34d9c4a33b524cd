"""The two limits of mucosal folding as records (§1.4.4): Biot's surface instability of a compressed
half-space (T.10) and the wrinkling of a stiff film on a deep substrate (T.11).

Both are closed forms of the literature, derived here from their own models; their checks solve the
plane-strain incremental problem of :mod:`._plane` (the equations the folding analysis uses) on a
flat state, a tube of radius 1e6 whose curvature no longer matters: a compressed homogeneous layer
for T.10, a compressed film bonded to an unstressed substrate for T.11, by Chebyshev collocation.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import cache
from itertools import pairwise
from typing import Any

import numpy as np
import sympy as sp
from scipy.optimize import minimize_scalar

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import Parameter
from . import _plane
from ._common import (
    D_biot,
    E_film,
    E_substrate,
    P_fold,
    eps_film,
    h_film,
    k_wave,
    lam_face,
    s_a,
    s_b,
    t21_a,
    t21_b,
    t22_a,
    t22_b,
    w_amp,
)
from ._common import mu as mu_

__all__: list[str] = []

#: the flat state: a tube this large, its curvature's effects of relative size 1/(k R)
_RADIUS = 1.0e6


# ==================================================================== (T.10) Biot's surface instability
@cache
def _biot_root() -> sp.Expr:
    lam = lam_face
    roots = [r for r in sp.solve(lam**3 + lam**2 + lam - 1, lam) if r.is_real]
    return sp.nsimplify(roots[0]) if len(roots) == 1 else roots[0]


def _compressed_layer(lam: float, mu: float, depth: float) -> list[_plane.PlaneLayer]:
    """A layer A <= r <= A + depth compressed along its face to λ (b_θ = λ², b_r = λ⁻²), its face at A
    traction-free (its deep end is held), in equilibrium: σ_rr = µ(λ² − λ⁻²) ln(r/A), p̄ = µ b_r − σ_rr."""
    A = _RADIUS
    jump = mu * (lam**2 - lam**-2)

    def coefficients(r: Any) -> tuple[Any, ...]:
        r = np.asarray(r, dtype=float)
        b_r, b_t = lam**-2, lam**2
        pbar = mu * b_r - jump * np.log(r / A)
        return _plane.neo_hookean(mu, b_r, b_t, 0.0, pbar, -jump / r)

    return [_plane.PlaneLayer(A, A + depth, coefficients)]


def _run_biot(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    k, mu = p["k"], p["mu"]
    n = k * _RADIUS  # a wave of wavenumber k along the face

    def parts(lam: float) -> tuple[float, float, int]:
        # the deep end held: a free one would carry a surface wave of its own, and the two waves'
        # coupling splits the root into a close pair
        return _plane.collocation_determinant(_compressed_layer(lam, mu, 50.0 / k), n, "fixed", points=80)

    grid = np.linspace(0.95, 0.3, 27)
    signs = [parts(x)[0] for x in grid]
    for high, low, s_high, s_low in zip(grid[:-1], grid[1:], signs[:-1], signs[1:], strict=True):
        if s_high != s_low:
            return d.twin(), _plane.collocation_root(parts, float(low), float(high))
    raise RuntimeError("no surface instability of the compressed layer found")


@chapter.register("T.10")
def biot_instability() -> Derivation:
    """A compressed neo-Hookean half-space wrinkles at the stretch λ_B, λ³ + λ² + λ − 1 = 0 (T.10)."""
    lam, k = lam_face, k_wave
    b1, b2 = lam**2, lam**-2
    determinant = mu_**2 * k**2 * (4 * lam**2 - (lam**4 + 1) ** 2) / lam**4
    tractions = (
        (t21_a, mu_ * b2 * k * (s_a**2 + 1)),
        (t22_a, 2 * mu_ * b2 * k * s_a - P_fold),
        (t21_b, mu_ * b2 * k * (s_b**2 + 1)),
        (t22_b, 2 * mu_ * b2 * k * s_b),
    )
    return Derivation(
        title="Biot's surface instability of a compressed half-space",
        section="1.4.4",
        assumptions=(
            "An incompressible neo-Hookean half-space x₂ < 0, compressed along its face to the stretch "
            "λ in plane strain: B = diag(λ², λ⁻²), the face traction-free, p̄ = µλ⁻².",
            "Increments u = (i s, 1) exp(ikx₁ + ksx₂), ṗ = P exp(ikx₁ + ksx₂) of µ(b₁∂₁² + b₂∂₂²)u = ∇ṗ "
            "and div u = 0 that decay into the solid (s > 0), with the face tractions "
            "ṡ₂₁ = µb₂(∂₂u₁ + ∂₁u₂), ṡ₂₂ = 2µb₂∂₂u₂ − ṗ.",
        ),
        steps=(
            Step(
                sp.Eq(mu_ * (b2 * s_a**2 - b1) * k**2, k * s_a * P_fold),
                "the x₂ equation of the mode a with pressure: µ(b₂s² − b₁)k² u₂ = ∂₂ṗ",
                premise=True,
            ),
            Step(
                sp.Eq(s_a, 1),
                "div u = 0 makes ṗ harmonic, ∇²ṗ = 0: the pressure's mode decays with s = 1",
                premise=True,
            ),
            Step(
                sp.Eq(P_fold, mu_ * (b2 - b1) * k),
                "its pressure amplitude",
                solves=sp.Eq(mu_ * (b2 * s_a**2 - b1) * k**2, k * s_a * P_fold),
                using=((s_a, 1),),
                by=(1, 2),
            ),
            Step(sp.Eq(b2 * s_b**2, b1), "the pressure-free mode b (P = 0): b₂s² = b₁", premise=True),
            Step(sp.Eq(s_b, lam**2), "its decay s = λ² (s > 0)", solves=sp.Eq(b2 * s_b**2, b1), by=(4,)),
            *(
                Step(sp.Eq(old, new), f"the face traction {name}", premise=True)
                for (old, new), name in zip(
                    tractions,
                    (
                        "ṡ₂₁ of mode a, µb₂(ik s² + ik), its factor i (common to both modes) dropped",
                        "ṡ₂₂ of mode a, 2µb₂ k s − P",
                        "ṡ₂₁ of mode b, its factor i dropped",
                        "ṡ₂₂ of mode b (P = 0)",
                    ),
                    strict=True,
                )
            ),
            Step(
                sp.Eq(D_biot, t21_a * t22_b - t22_a * t21_b),
                "the determinant of the two modes' face tractions",
                premise=True,
            ),
            Step(
                sp.Eq(D_biot, 0),
                "a traction-free face: some combination of the two modes carries no traction",
                premise=True,
            ),
            Step(
                sp.Eq(D_biot, determinant),
                "the determinant with the tractions, P and the decays",
                using=(*tractions, (P_fold, mu_ * (b2 - b1) * k), (s_a, 1), (s_b, lam**2)),
                by=(10, 6, 7, 8, 9, 3, 2, 5),
            ),
            Step(
                sp.Eq(determinant, 0),
                "D = 0 with D from the determinant",
                using=((determinant, D_biot),),
                by=(12, 11),
            ),
            Step(sp.Eq((lam**4 + 1) ** 2, 4 * lam**2), "times the nonzero −λ⁴/(µ²k²)", by=(13,)),
            Step(
                sp.Eq((lam - 1) * (lam**3 + lam**2 + lam - 1), 0),
                "the positive square root λ⁴ + 1 = 2λ, factored (divided by λ⁴ + 2λ + 1 > 0)",
                by=(14,),
            ),
            Step(
                sp.StrictLessThan(lam, 1), "compression: λ < 1 (λ = 1 is the unstressed state)", premise=True
            ),
            Step(
                sp.Eq(lam, _biot_root()),
                "the root in (0, 1): Biot's stretch λ_B, the real root of λ³ + λ² + λ − 1",
                solves=sp.Eq((lam - 1) * (lam**3 + lam**2 + lam - 1), 0),
                by=(15, 16),
            ),
        ),
        result=sp.Eq(lam, _biot_root()),
        printed=None,
        verdict="derived",
        note="Not in the chapter: the limit of its closing stability analysis (mucosal folding) for many "
        "folds, where the wrinkles live in a boundary layer at the tube's inner face. λ_B ≈ 0.543689, "
        "a compressive strain of 46 % (Biot 1963). µ and k drop out: every wavelength is critical at "
        "once.",
        checks=(
            _check(
                "the plane-strain incremental equations of the tube (the folding analysis' own, "
                "derived with SymPy) on a compressed homogeneous layer of radius 1e6 and depth 50/k, "
                "its face free and its deep end held, solved by Chebyshev collocation: the stretch at "
                "which a wave of wavenumber k exists, by Brent's method",
                _run_biot,
                {"k": (0.5, 2.0), "mu": (0.5, 2.0)},
                tolerance=1e-9,
                draws=2,
            ),
        ),
    )


# ==================================================================== (T.11) film on a deep substrate
def _film_on_substrate(eps: float, ratio: float, h: float) -> list[_plane.PlaneLayer]:
    """A film of thickness h (modulus ratio µ_f/µ_s = ``ratio``, µ_s = 1) compressed by ε along its face,
    bonded at depth h to an unstressed substrate 60 h deep: radius 1e6, the film's face free."""
    A = _RADIUS
    lam = 1.0 - eps
    film, jump = ratio, ratio * (lam**2 - lam**-2)
    interface = jump * math.log((A + h) / A)  # σ_rr at the interface

    def in_film(r: Any) -> tuple[Any, ...]:
        r = np.asarray(r, dtype=float)
        b_r, b_t = lam**-2, lam**2
        pbar = film * b_r - jump * np.log(r / A)
        return _plane.neo_hookean(film, b_r, b_t, 0.0, pbar, -jump / r)

    def in_substrate(r: Any) -> tuple[Any, ...]:
        r = np.asarray(r, dtype=float)
        pbar = 1.0 - interface + 0.0 * r  # σ_rr is constant (equal stretches), p̄ = µ − σ_rr
        return _plane.neo_hookean(1.0, 1.0, 1.0, 0.0, pbar, 0.0 * r)

    return [_plane.PlaneLayer(A, A + h, in_film), _plane.PlaneLayer(A + h, A + 61 * h, in_substrate)]


def _film_strain(k: float, ratio: float, h: float) -> float:
    """The smallest compression of the film at which a wave of wavenumber k exists."""

    def parts(eps: float) -> tuple[float, float, int]:
        return _plane.collocation_determinant(
            _film_on_substrate(eps, ratio, h), k * _RADIUS, "free", points=50
        )

    grid = np.linspace(1e-4, 0.2, 101)
    previous = parts(grid[0])[0]
    for low, high in pairwise(grid):
        sign = parts(high)[0]
        if sign != previous:
            return _plane.collocation_root(parts, float(low), float(high))
        previous = sign
    return math.inf


def _run_film(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    ratio, h = p["ratio"], 1.0
    guess = (3.0 / ratio) ** (1.0 / 3.0) / h
    best = minimize_scalar(
        lambda k: _film_strain(k, ratio, h), bracket=(0.7 * guess, guess, 1.4 * guess), tol=1e-6
    )
    return d.twin(E_f=4.0 * ratio, E_s=4.0), best.fun


@chapter.register("T.11")
def film_wrinkling() -> Derivation:
    """A stiff film on a deep soft substrate wrinkles at the strain (3Ē_s/Ē_f)^{2/3}/4 (T.11)."""
    D_ = E_film * h_film**3 / 12
    K_ = E_substrate * k_wave / 2
    plate = sp.Eq(D_ * k_wave**4 * w_amp - eps_film * E_film * h_film * k_wave**2 * w_amp + K_ * w_amp, 0)
    strain_k = h_film**2 * k_wave**2 / 12 + E_substrate / (2 * E_film * k_wave * h_film)
    strain_of = sp.Function(eps_film.name)  # ε(k), the strain of step 2 as a function of k
    k_cr = (3 * E_substrate / E_film) ** sp.Rational(1, 3) / h_film
    result = sp.Eq(eps_film, (3 * E_substrate / E_film) ** sp.Rational(2, 3) / 4)
    return Derivation(
        title="Wrinkling of a stiff film on a deep substrate",
        section="1.4.4",
        assumptions=(
            "A film of thickness h and plane-strain modulus Ē_f bonded to a half-space of modulus "
            "Ē_s ≪ Ē_f, compressed along the film by the strain ε (small strains; for incompressible "
            "solids in plane strain Ē = 4µ).",
            "The film bends as a plate, D w'''' + σ h w'' + K w = 0 with D = Ē_f h³/12, under the "
            "substrate's response to a wavy face w = w₀ cos kx, a normal traction K w with K = Ē_s k/2.",
        ),
        steps=(
            Step(
                plate,
                "the plate equation for w = w₀ cos kx, with σ = Ē_f ε",
                premise=True,
            ),
            Step(
                sp.Eq(eps_film, strain_k),
                "the strain at which the wave k exists (w₀ ≠ 0)",
                solves=plate,
                by=(1,),
            ),
            Step(
                sp.Eq(sp.Derivative(strain_of(k_wave), k_wave), 0),
                "the wave that appears first is the one of least strain: dε/dk = 0",
                premise=True,
            ),
            Step(
                sp.Eq(k_wave, k_cr),
                "the critical wavenumber k h = (3Ē_s/Ē_f)^{1/3} (the real root), with ε(k) of step 2",
                solves=sp.Eq(sp.Derivative(strain_of(k_wave), k_wave), 0),
                using=((strain_of(k_wave), strain_k),),
                by=(3, 2),
            ),
            Step(result, "the critical strain", using=((k_wave, k_cr),), by=(2, 4)),
        ),
        result=result,
        printed=None,
        verdict="derived",
        note="Not in the chapter: the limit of its closing stability analysis (mucosal folding) for a thin "
        "stiff mucosa, with the wavelength 2πh(Ē_f/(3Ē_s))^{1/3} (Allen 1969; Chen & Hutchinson 2004). "
        "A small-strain result: the finite-strain problem's critical strain differs from it by a "
        "relative amount of the order of the strain itself.",
        parameters=(
            Parameter(E_film, 1e-3, 1e6, meaning="film modulus Ē_f in (1e-3, 1e6)"),
            Parameter(E_substrate, 1e-3, 1e6, meaning="substrate modulus Ē_s in (1e-3, 1e6)"),
        ),
        checks=(
            _check(
                "the plane-strain incremental equations of the tube (finite strain, neo-Hookean, "
                "incompressible) on a film of modulus ratio µ_f/µ_s from 300 to 1000 compressed along a "
                "flat face (radius 1e6) and bonded to an unstressed substrate 60 h deep, by Chebyshev "
                "collocation: the smallest critical strain over the wavenumber (Brent's method); the "
                "two agree to the relative size of the strain",
                _run_film,
                {"ratio": (300.0, 1000.0)},
                tolerance=2e-2,
                draws=1,
            ),
        ),
    )
