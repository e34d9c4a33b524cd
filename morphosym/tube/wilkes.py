"""Wilkes' exact condition for Euler buckling of the growth-free neo-Hookean tube, in modified Bessel
functions (Wilkes 1955), built with SymPy: the closed form that T.8's two numerical solvers meet.

The tube A < R < B compressed to the axial stretch λ (B = diag(1/λ, 1/λ, λ²), p̄ = µ/λ, faces free)
carries increments with µ(b₁∇⊥² + b₃∂²_z)u = ∇ṗ and div u = 0. Taking the divergence, ∇²ṗ = 0: for
the Euler mode ṗ = [C₁ I₁(kr) + C₂ K₁(kr)] cos θ sin kz, with the displacement ∇χ, µ(b₁ − b₃)k²χ = ṗ.
The pressure-free increments are divergence-free, u = ∇×(ψ e_z) + ∇×∇×(ω e_z), with
∇⊥²ψ = η²k²ψ (and ω), η² = b₃/b₁ = λ³: ψ = [C₃ I₁(ηkr) + C₄ K₁(ηkr)] sin θ sin kz and
ω = [C₅ I₁(ηkr) + C₆ K₁(ηkr)] cos θ cos kz. The three tractions ṡ_rr, ṡ_rθ, ṡ_rz on both faces,
linear in C₁…C₆, vanish together where the 6×6 determinant does: Wilkes' condition, in current radii
a = A/√λ, b = B/√λ and k = π/(λL) for hinged ends.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from functools import cache
from typing import Any

import mpmath
import sympy as sp

from .._checks import Residual
from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import lambdified
from ..symbols import C_wilkes as C_
from ..symbols import (
    Omega_of,
    P_of,
    Psi_of,
    U_of,
    b_axial,
    b_lateral,
    chi_of,
    eta_wilkes,
    k_axial,
    lam,
    mu,
    r,
)
from . import _increments

__all__ = ["wilkes_buckling", "wilkes_determinant"]


# ======================================================================== (T.8a) Wilkes' solution
def _bessel_ode(f: Any, scale: sp.Expr) -> sp.Equality:
    """The radial equation of a potential whose mode is harmonic in θ (order 1): f'' + f'/r −
    (1/r² + scale²) f = 0, the modified Bessel equation of order 1 in scale·r."""
    return sp.Eq(f(r).diff(r, 2) + f(r).diff(r) / r - (1 / r**2 + scale**2) * f(r), 0)


def _solutions() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The radial parts P, Ψ, Ω of Wilkes' field (the ODE solutions of T.8a), η = λ^(3/2) in place."""
    d = chapter["T.8a"]
    found = {}
    for step in d.steps:
        relation = step.relation
        if step.ode is not None and isinstance(relation.lhs, sp.core.function.AppliedUndef):
            found[relation.lhs.func] = relation.rhs.subs(eta_wilkes, lam ** sp.Rational(3, 2))
    return found[P_of], found[Psi_of], found[Omega_of]


def _run_roots(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from .buckling import euler_buckling

    A_, L_ = p["A_over_B"], p["L_over_B"]
    return wilkes_buckling(A_, 1.0, L_), euler_buckling(A_, 1.0, L_)


@cache
def _residual() -> tuple[list[sp.Symbol], Callable[..., Any]]:
    _, residual = _system()
    symbols = sorted(residual.free_symbols, key=str)
    return symbols, lambdified(symbols, residual, "mpmath")


def _run_radial(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    """The record's U(r) against the radial component of ∇χ + ∇×(ψ e_z) + ∇×∇×(ω e_z), built from
    the potentials by SymPy's grad and curl in cylindrical components, at 40 digits."""
    reference = _field()["radial"]
    closed = d.result.rhs
    symbols = sorted(reference.free_symbols | closed.free_symbols, key=str)
    # the drawn r, k, λ, µ; the amplitudes C₁…C₆ at 0.7, 0.8, … (distinct, so that no term cancels)
    point = {x: sp.Float(p[x.name] if x.name in p else 0.7 + 0.1 * i, 45) for i, x in enumerate(symbols)}
    with mpmath.workdps(40):
        return (
            mpmath.mpf(str(sp.N(closed.xreplace(point), 40))),
            mpmath.mpf(str(sp.N(reference.xreplace(point), 40))),
        )


def _run_field(d: Derivation, p: Mapping[str, float]) -> Residual:
    """The residual of the primitive equations, µ(b₁∇² + (b₃ − b₁)∂²_z)u − ∇ṗ and div u, for Wilkes' field
    at one point, at 40 digits (the amplitudes C₁…C₆ all 1), against zero."""
    symbols, at = _residual()
    with mpmath.workdps(40):
        values = at(*(mpmath.mpf(p.get(x.name, 1.0)) for x in symbols))
        size = max(abs(v) for v in values)
    return Residual(float(size), 0.0)


@chapter.register("T.8a")
def wilkes_solution() -> Derivation:
    """The compressed tube's Euler-mode increments in modified Bessel functions, Wilkes' solution (T.8a)."""
    b1, b3, eta, k = b_lateral, b_axial, eta_wilkes, k_axial
    pressure = _bessel_ode(P_of, k)
    shear = _bessel_ode(Psi_of, eta * k)
    twist = _bessel_ode(Omega_of, eta * k)
    solution_p = C_[0] * sp.besseli(1, k * r) + C_[1] * sp.besselk(1, k * r)
    solution_psi = C_[2] * sp.besseli(1, eta * k * r) + C_[3] * sp.besselk(1, eta * k * r)
    solution_omega = C_[4] * sp.besseli(1, eta * k * r) + C_[5] * sp.besselk(1, eta * k * r)
    potential = P_of(r) / (mu * (b1 - b3) * k**2)
    radial = chi_of(r).diff(r) + Psi_of(r) / r - k * Omega_of(r).diff(r)
    eta_value = lam ** sp.Rational(3, 2)
    # the result written as a reader would: I₁' = (I₀ + I₂)/2 and K₁' = −(K₀ + K₂)/2
    x, y = k * r, eta_value * k * r
    i, kk = sp.besseli, sp.besselk
    result = sp.Eq(
        U_of(r),
        lam * (C_[0] * (i(0, x) + i(2, x)) - C_[1] * (kk(0, x) + kk(2, x))) / (2 * mu * (1 - lam**3) * k)
        + (C_[2] * i(1, y) + C_[3] * kk(1, y)) / r
        - eta_value * k**2 * (C_[4] * (i(0, y) + i(2, y)) - C_[5] * (kk(0, y) + kk(2, y))) / 2,
    )
    return Derivation(
        title="Wilkes' solution: the compressed tube's buckling increments in Bessel functions",
        section="1.4.3",
        assumptions=(
            "The growth-free incompressible neo-Hookean tube compressed to the axial stretch λ, "
            "homogeneous: B = diag(b₁, b₁, b₃), the faces free (p̄ = µb₁).",
            "The incremental equations µ(b₁∇² + (b₃ − b₁)∂²_z)u = ∇ṗ and div u = 0, for the Euler mode: ṗ = "
            "P(r) cos θ sin kz, u = ∇χ + ∇×(ψ e_z) + ∇×∇×(ω e_z) with χ = X(r) cos θ sin kz, "
            "ψ = Ψ(r) sin θ sin kz, ω = Ω(r) cos θ cos kz, and u_r = U(r) cos θ sin kz.",
        ),
        steps=(
            Step(sp.Eq(b1, 1 / lam), "the lateral stretch λ^(−1/2) of the incompressible tube", premise=True),
            Step(sp.Eq(b3, lam**2), "the axial stretch λ", premise=True),
            Step(
                pressure,
                "the divergence of the equilibrium with div u = 0: ṗ is harmonic, ∇²ṗ = 0, in the mode",
                premise=True,
            ),
            Step(
                sp.Eq(P_of(r), solution_p),
                "the modified Bessel functions of order 1 in kr",
                ode=(pressure, {}),
                by=(3,),
            ),
            Step(
                sp.Eq(eta**2, b3 / b1),
                "notation: the ratio of the axial to the lateral stretch squared",
                premise=True,
            ),
            Step(
                sp.Eq(eta, eta_value),
                "η > 0",
                solves=sp.Eq(eta**2, b3 / b1),
                using=((b1, 1 / lam), (b3, lam**2)),
                by=(5, 1, 2),
            ),
            Step(
                shear,
                "the pressure-free part ∇×(ψ e_z): µ(b₁∇² + (b₃ − b₁)∂²_z)ψ = 0, its radial equation with "
                "η²k² for k²",
                premise=True,
            ),
            Step(
                sp.Eq(Psi_of(r), solution_psi),
                "the modified Bessel functions of order 1 in ηkr",
                ode=(shear, {}),
                by=(7,),
            ),
            Step(twist, "the pressure-free part ∇×∇×(ω e_z): the same equation for ω", premise=True),
            Step(
                sp.Eq(Omega_of(r), solution_omega),
                "the modified Bessel functions of order 1 in ηkr",
                ode=(twist, {}),
                by=(9,),
            ),
            Step(
                sp.Eq(chi_of(r), potential),
                "the irrotational part ∇χ carries the pressure: µ(b₁ − b₃)k²χ = ṗ",
                premise=True,
            ),
            Step(
                sp.Eq(U_of(r), radial),
                "the radial component of ∇χ + ∇×(ψ e_z) + ∇×∇×(ω e_z) in the mode",
                premise=True,
            ),
            Step(
                result,
                "the three potentials in the radial displacement, with b₁, b₃ and η",
                using=(
                    (U_of(r), radial),
                    (chi_of(r), potential),
                    (P_of(r), solution_p),
                    (Psi_of(r), solution_psi),
                    (Omega_of(r), solution_omega),
                    (eta, eta_value),
                    (b1, 1 / lam),
                    (b3, lam**2),
                ),
                by=(12, 11, 4, 8, 10, 6, 1, 2),
            ),
        ),
        result=result,
        printed=None,
        verdict="derived",
        note="Not in the chapter (Wilkes 1955). V(r) and W(r) follow from the same potentials; the "
        "tractions ṡ_rr, ṡ_rθ, ṡ_rz = 0 on both faces, linear in the six amplitudes, have a non-trivial "
        "solution where their 6×6 determinant vanishes, with a = A/√λ, b = B/√λ and k = π/(λL) for "
        "hinged ends: Wilkes' condition, whose roots are the buckling stretches of T.8.",
        checks=(
            _check(
                "the roots of Wilkes' 6×6 determinant (mpmath, 30 digits) against the buckling "
                "stretch of T.8's three-dimensional incremental equations, shot from the bore by SciPy "
                "ODE integration, at A/B from 0.3 to 0.8 and L/B from 6 to 20",
                _run_roots,
                {"A_over_B": (0.3, 0.8), "L_over_B": (6.0, 20.0)},
                tolerance=1e-11,
                draws=2,
            ),
            _check(
                "the radial component of ∇χ + ∇×(ψ e_z) + ∇×∇×(ω e_z) with the potentials of the steps "
                "(grad and curl in cylindrical components by SymPy), at a point, at 40 digits (mpmath)",
                _run_radial,
                {"r": (0.3, 2.0), "k": (0.2, 3.0), "lambda": (0.5, 0.99), "mu": (0.5, 2.0)},
                tolerance=1e-25,
                precision="mpmath",
                draws=2,
            ),
            _check(
                "the field of the potentials substituted into the primitive equations µ(b₁∇² + (b₃ − b₁)"
                "∂²_z)u = ∇ṗ and div u = 0 (all four components, derivatives by SymPy) at a point, "
                "at 40 digits (mpmath): the largest residual",
                _run_field,
                {"r": (0.3, 2.0), "k": (0.2, 3.0), "lambda": (0.5, 0.99), "theta": (0.1, 3.0), "z": (-1, 1)},
                tolerance=1e-25,
                draws=2,
            ),
        ),
    )


@cache
def _system() -> tuple[Callable[..., Any], sp.Expr]:
    """The 6×6 matrix of the face tractions (lambdified for mpmath) and the field's residual."""
    field = _field()
    return field["matrix"], field["residual"]


@cache
def _field() -> dict[str, Any]:
    """The 6×6 matrix of the face tractions in C₁…C₆ (lambdified for mpmath), and the residual of the
    field's equilibrium and incompressibility (zero for every C, checked at points by the tests)."""
    r, k, mu, lam = sp.symbols("r k mu lambda", positive=True)
    theta, z = sp.symbols("theta z", real=True)
    C = sp.symbols("C1:7")
    b1, b3 = 1 / lam, lam**2
    pbar = mu * b1  # the faces are free: σ_rr = µ b₁ − p̄ = 0
    solution_p, solution_psi, solution_omega = (
        f.subs(dict(zip(C_, C, strict=True)))
        for f in _solutions()  # r, k, µ, λ: the same symbols
    )
    pdot = solution_p * sp.cos(theta) * sp.sin(k * z)
    chi = pdot / (mu * k**2 * (b1 - b3))

    def grad(f: sp.Expr) -> list[sp.Expr]:
        return [sp.diff(f, r), sp.diff(f, theta) / r, sp.diff(f, z)]

    psi = solution_psi * sp.sin(theta) * sp.sin(k * z)
    omega = solution_omega * sp.cos(theta) * sp.cos(k * z)
    curl_psi = [sp.diff(psi, theta) / r, -sp.diff(psi, r), sp.Integer(0)]
    laplacian = sp.diff(r * sp.diff(omega, r), r) / r + sp.diff(omega, theta, 2) / r**2 + sp.diff(omega, z, 2)
    double_curl = [*grad(sp.diff(omega, z))[:2], grad(sp.diff(omega, z))[2] - laplacian]
    u_r, u_t, u_z = (p + q + s for p, q, s in zip(grad(chi), curl_psi, double_curl, strict=True))
    # the field equations of the increments, as T.8's 3D system writes them (:mod:`._increments`),
    # with the neo-Hookean moduli A_piqj = µ δ_ij B_pq: A_pipi = µ b_p, every other one zero
    gradient = _increments.gradient({"r": u_r, "t": u_t, "z": u_z}, r, theta, z)
    stretch = {"r": b1, "t": b1, "z": b3}
    moduli = dict.fromkeys(_increments.MODULI, sp.S.Zero)
    for p_ in "rtz":
        for i_ in "rtz":
            moduli[_increments.modulus_name(p_, i_, p_, i_)] = mu * stretch[p_]
    # ṡ_pi = µ b_p ∂u_i/∂x_p + p̄ ∂u_p/∂x_i − ṗ δ_pi
    stress = _increments.nominal_stress(gradient, moduli, pbar, pdot)
    divergence = _increments.divergence(stress, r, theta, z)
    residual = [
        divergence["r"],
        divergence["t"],
        divergence["z"],
        gradient[("r", "r")] + gradient[("t", "t")] + gradient[("z", "z")],
    ]
    at = {theta: sp.Rational(1, 3), z: sp.Rational(1, 5) / k}  # a generic point: the mode divides out
    modes = (
        sp.cos(theta) * sp.sin(k * z),
        sp.sin(theta) * sp.sin(k * z),
        sp.cos(theta) * sp.cos(k * z),
    )
    tractions = [(stress[("r", i)] / m).xreplace(at) for i, m in zip("rtz", modes, strict=True)]
    rows = sp.Matrix([[sp.diff(t, c) for c in C] for t in tractions])
    at_radius = lambdified((r, k, mu, lam), rows, "mpmath")

    def compiled(a: Any, b: Any, k: Any, mu: Any, lam: Any) -> list[list[Any]]:
        """The tractions' rows at the inner face, then at the outer face."""
        return [
            [face[i, j] for j in range(6)]
            for face in (at_radius(a, k, mu, lam), at_radius(b, k, mu, lam))
            for i in range(3)
        ]

    values = {symbol: sp.Integer(1) for symbol in C}
    radial = (u_r / modes[0]).xreplace(at)  # U(r), built from the potentials by grad and curl
    return {
        "matrix": compiled,
        "residual": sp.Matrix(residual).xreplace(values),
        "radial": radial.xreplace(dict(zip(C, C_, strict=True))),
    }


def wilkes_determinant(lam: float, A: float, B: float, L: float) -> Any:
    """Wilkes' 6×6 Bessel determinant of the compressed tube at the axial stretch λ (T.8), in mpmath.

    Parameters
    ----------
    lam : float
        Axial stretch, 0 < λ < 1.
    A, B, L : float
        Reference inner and outer radii (A < B) and length; hinged ends.

    Returns
    -------
    mpmath.mpf
        The determinant (µ = 1), zero at the buckling stretches; at the working precision.
    """
    compiled, _ = _system()
    lam_ = mpmath.mpf(lam)
    root = mpmath.sqrt(lam_)
    return mpmath.det(mpmath.matrix(compiled(A / root, B / root, mpmath.pi / (lam_ * L), 1, lam_)))


def wilkes_buckling(A: float, B: float, L: float, guess: float | None = None, digits: int = 30) -> float:
    """The critical axial stretch λ_cr of the neo-Hookean tube as a root of Wilkes' condition (T.8).

    Parameters
    ----------
    A, B, L : float
        Reference inner and outer radii (0 < A < B) and length (hinged ends).
    guess : float, optional
        Where the root search starts; default 1 minus Euler's strain π²(A² + B²)/(4L²).
    digits : int
        mpmath's working precision (decimal digits).

    Returns
    -------
    float
    """
    from .buckling import _validate, euler_strain

    A_, B_, L_, _ = _validate(A, B, L, 1.0)
    start = 1.0 - euler_strain(A_, B_, L_) if guess is None else float(guess)
    with mpmath.workdps(digits):
        return float(mpmath.findroot(lambda x: wilkes_determinant(x, A_, B_, L_), mpmath.mpf(start)))
