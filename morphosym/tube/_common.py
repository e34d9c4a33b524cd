"""Symbols, parameters and the layer formulas of the growing tube (§T, morphosym's addition).

A layer of the tube: reference radii R in [R0, R1], constant growth G = diag(γ_r, γ_θ, γ_z), the map
r = r(R), θ = κΘ, z = λZ (κ = 1 for the intact ring, κ < 1 for the ring cut open into a sector),
an incompressible neo-Hookean response W = µ/2 (I1 − 3). The formulas here are SymPy expressions
that the records derive and check; the numeric solvers lambdify them, so that no formula is
written twice.
"""

from __future__ import annotations

import math

import sympy as sp

from .._numeric import Parameter
from ..symbols import _symbol, kappa, mu

_INF = math.inf

R = _symbol("R", "R", "R", positive=True)  #: reference radius
r = _symbol("r", "r", "r", positive=True)  #: current radius
R0 = _symbol("R0", "R_0", "R₀", positive=True)  #: the layer's reference inner radius
r0 = _symbol("r0", "r_0", "r₀", positive=True)  #: its current inner radius
gamma_r = _symbol("gamma_r", r"\gamma_r", "γ_r", positive=True)
gamma_theta = _symbol("gamma_theta", r"\gamma_\theta", "γ_θ", positive=True)
gamma_z = _symbol("gamma_z", r"\gamma_z", "γ_z", positive=True)
lam = _symbol("lambda", r"\lambda", "λ", positive=True)  #: axial stretch
sigma0 = _symbol("sigma_0", r"\sigma_0", "σ₀", real=True)  #: radial stress at r0
sigma_rr = _symbol("sigma_rr", r"\sigma_{rr}", "σ_rr", real=True)
sigma_tt = _symbol("sigma_thetatheta", r"\sigma_{\theta\theta}", "σ_θθ", real=True)
sigma_zz = _symbol("sigma_zz", r"\sigma_{zz}", "σ_zz", real=True)
r_of = sp.Function("r", positive=True)

#: κ is the opening factor θ = κΘ of the cut ring (1 for the intact tube)
opening = kappa
J_G = gamma_r * gamma_theta * gamma_z

P_R = Parameter(R, 0, _INF, meaning="reference radius R > 0")
P_r = Parameter(r, 0, _INF, meaning="current radius r > 0")
P_R0 = Parameter(R0, 0, _INF, meaning="reference inner radius of the layer R0 > 0")
P_r0 = Parameter(r0, 0, _INF, meaning="current inner radius of the layer r0 > 0")
P_gr = Parameter(gamma_r, 0, _INF, meaning="radial growth γ_r > 0")
P_gt = Parameter(gamma_theta, 0, _INF, meaning="hoop growth γ_θ > 0")
P_gz = Parameter(gamma_z, 0, _INF, meaning="axial growth γ_z > 0")
P_lam = Parameter(lam, 0, _INF, meaning="axial stretch λ > 0")
P_kappa = Parameter(opening, 0, _INF, meaning="opening factor κ > 0 (1: the intact ring)")
P_mu = Parameter(mu, 0, _INF, meaning="shear modulus µ > 0")
P_sigma0 = Parameter(sigma0, meaning="radial stress σ0 at r0 (any real)")


def radius_squared() -> sp.Expr:
    """r² of a layer from det A = 1 (T.1): r0² + J_G (R² − R0²)/(κλ)."""
    return r0**2 + J_G * (R**2 - R0**2) / (opening * lam)


def reference_squared() -> sp.Expr:
    """R² as a function of r in a layer, the inverse of (T.1)."""
    return R0**2 + opening * lam * (r**2 - r0**2) / J_G


def stretches() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(α_r, α_θ, α_z) of a layer at current radius r: α_θ = κ r/(γ_θ R), α_z = λ/γ_z, α_r = 1/(α_θ α_z)."""
    hoop = opening * r / (gamma_theta * sp.sqrt(reference_squared()))
    axial = lam / gamma_z
    return 1 / (hoop * axial), hoop, axial


def _layer_constants() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(c, k, α_z) with R² = c + k r² in a layer: k = κλ/J_G, c = R0² − k r0²."""
    k_ = opening * lam / J_G
    return R0**2 - k_ * r0**2, k_, lam / gamma_z


def radial_stress() -> sp.Expr:
    """σ_rr(r) in a neo-Hookean layer, from σ0 at r0 (T.2), with R² = c + k r²."""
    c_, k_, axial = _layer_constants()
    hoop_term = opening**2 * sp.log((c_ + k_ * r**2) / R0**2) / (2 * k_ * gamma_theta**2)
    radial_term = (
        gamma_theta**2 / (opening**2 * axial**2) * (c_ / 2 * (1 / r0**2 - 1 / r**2) + k_ * sp.log(r / r0))
    )
    return sigma0 + mu * (hoop_term - radial_term)


def hoop_stress() -> sp.Expr:
    """σ_θθ(r) = σ_rr + µ(α_θ² − α_r²) in a layer (T.3)."""
    radial, hoop, _ = stretches()
    return radial_stress() + mu * (hoop**2 - radial**2)


def axial_stress() -> sp.Expr:
    """σ_zz(r) = σ_rr + µ(α_z² − α_r²) in a layer."""
    radial, _, axial = stretches()
    return radial_stress() + mu * (axial**2 - radial**2)


def moment_antiderivative(at: sp.Expr) -> sp.Expr:
    """G(ρ) with G' = ρ σ_rr(ρ) in a layer (T.7), at ρ = ``at``."""
    c_, k_, axial = _layer_constants()
    big = c_ + k_ * at**2
    hoop_term = opening**2 / (2 * k_ * gamma_theta**2) * (big * sp.log(big / R0**2) - k_ * at**2) / (2 * k_)
    radial_term = (
        gamma_theta**2
        / (opening**2 * axial**2)
        * (c_ / 2 * (at**2 / (2 * r0**2) - sp.log(at)) + k_ * (at**2 / 2 * sp.log(at / r0) - at**2 / 4))
    )
    return sigma0 * at**2 / 2 + mu * (hoop_term - radial_term)


def axial_force_antiderivative(at: sp.Expr) -> sp.Expr:
    """N(ρ) with N' = 2π ρ σ_zz(ρ) in a layer (T.6), at ρ = ``at``."""
    c_, k_, axial = _layer_constants()
    radial_squared = gamma_theta**2 / (opening**2 * axial**2) * (c_ * sp.log(at) + k_ * at**2 / 2)
    return 2 * sp.pi * (moment_antiderivative(at) + mu * (axial**2 * at**2 / 2 - radial_squared))
