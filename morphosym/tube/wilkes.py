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

from collections.abc import Callable
from functools import cache
from typing import Any

import mpmath
import sympy as sp

__all__ = ["wilkes_buckling", "wilkes_determinant"]


@cache
def _system() -> tuple[Callable[..., Any], sp.Expr]:
    """The 6×6 matrix of the face tractions in C₁…C₆ (lambdified for mpmath), and the residual of the
    field's equilibrium and incompressibility (zero for every C, checked at points by the tests)."""
    r, k, mu, lam = sp.symbols("r k mu lambda", positive=True)
    a, b = sp.symbols("a b", positive=True)
    theta, z = sp.symbols("theta z", real=True)
    C = sp.symbols("C1:7")
    b1, b3 = 1 / lam, lam**2
    eta = sp.sqrt(b3 / b1)
    pbar = mu * b1  # the faces are free: σ_rr = µ b₁ − p̄ = 0
    pdot = (C[0] * sp.besseli(1, k * r) + C[1] * sp.besselk(1, k * r)) * sp.cos(theta) * sp.sin(k * z)
    chi = pdot / (mu * k**2 * (b1 - b3))

    def grad(f: sp.Expr) -> list[sp.Expr]:
        return [sp.diff(f, r), sp.diff(f, theta) / r, sp.diff(f, z)]

    psi = (
        (C[2] * sp.besseli(1, eta * k * r) + C[3] * sp.besselk(1, eta * k * r))
        * sp.sin(theta)
        * sp.sin(k * z)
    )
    omega = (
        (C[4] * sp.besseli(1, eta * k * r) + C[5] * sp.besselk(1, eta * k * r))
        * sp.cos(theta)
        * sp.cos(k * z)
    )
    curl_psi = [sp.diff(psi, theta) / r, -sp.diff(psi, r), sp.Integer(0)]
    laplacian = sp.diff(r * sp.diff(omega, r), r) / r + sp.diff(omega, theta, 2) / r**2 + sp.diff(omega, z, 2)
    double_curl = [*grad(sp.diff(omega, z))[:2], grad(sp.diff(omega, z))[2] - laplacian]
    u_r, u_t, u_z = (p + q + s for p, q, s in zip(grad(chi), curl_psi, double_curl, strict=True))
    gradient = {
        ("r", "r"): sp.diff(u_r, r),
        ("r", "t"): (sp.diff(u_r, theta) - u_t) / r,
        ("r", "z"): sp.diff(u_r, z),
        ("t", "r"): sp.diff(u_t, r),
        ("t", "t"): (sp.diff(u_t, theta) + u_r) / r,
        ("t", "z"): sp.diff(u_t, z),
        ("z", "r"): sp.diff(u_z, r),
        ("z", "t"): sp.diff(u_z, theta) / r,
        ("z", "z"): sp.diff(u_z, z),
    }
    stretch = {"r": b1, "t": b1, "z": b3}

    def s(p: str, i: str) -> sp.Expr:  # ṡ_pi = µ b_p ∂u_i/∂x_p + p̄ ∂u_p/∂x_i − ṗ δ_pi
        return mu * stretch[p] * gradient[(i, p)] + pbar * gradient[(p, i)] - (pdot if p == i else 0)

    residual = [
        sp.diff(s("r", "r"), r)
        + sp.diff(s("t", "r"), theta) / r
        + sp.diff(s("z", "r"), z)
        + (s("r", "r") - s("t", "t")) / r,
        sp.diff(s("r", "t"), r)
        + sp.diff(s("t", "t"), theta) / r
        + sp.diff(s("z", "t"), z)
        + (s("r", "t") + s("t", "r")) / r,
        sp.diff(s("r", "z"), r) + sp.diff(s("t", "z"), theta) / r + sp.diff(s("z", "z"), z) + s("r", "z") / r,
        gradient[("r", "r")] + gradient[("t", "t")] + gradient[("z", "z")],
    ]
    at = {theta: sp.Rational(1, 3), z: sp.Rational(1, 5) / k}  # a generic point: the mode divides out
    modes = (
        sp.cos(theta) * sp.sin(k * z),
        sp.sin(theta) * sp.sin(k * z),
        sp.cos(theta) * sp.cos(k * z),
    )
    tractions = [(s("r", i) / m).subs(at) for i, m in zip("rtz", modes, strict=True)]
    rows = sp.Matrix([[sp.diff(t, c) for c in C] for t in tractions])
    matrix = sp.Matrix.vstack(rows.subs(r, a), rows.subs(r, b))
    compiled = sp.lambdify((a, b, k, mu, lam), matrix, "mpmath")
    values = {symbol: 1 for symbol in C}
    return compiled, sp.Matrix(residual).subs(values)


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
