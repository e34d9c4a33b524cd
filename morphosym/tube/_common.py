"""Symbols, parameters and the layer formulas of the growing tube (§T, morphosym's addition).

A layer of the tube: reference radii R in [R0, R1], constant growth G = diag(γ_r, γ_θ, γ_z), the map
r = r(R), θ = κΘ, z = λZ (κ = 1 for the intact ring, κ < 1 for the ring cut open into a sector),
an incompressible neo-Hookean response W = µ/2 (I1 − 3). The formulas here are SymPy expressions
that the records derive and check; the numeric solvers lambdify them, so that no formula is
written twice.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy as sp

from .._numeric import Parameter
from ..symbols import (  # defined once there
    R,
    R_named,
    _function,
    _symbol,
    az_named,
    c_named,
    gamma_r,
    gamma_theta,
    gamma_z,
    k_named,
    kappa,
    lam,
    mu,
    r0,
    rho_named,
    sigma0,
)
from ..symbols import r_of as r_of
from ..symbols import sigma_rr as sigma_rr
from ..symbols import sigma_tt as sigma_tt
from ..symbols import sigma_zz as sigma_zz

_INF = math.inf


class StateEnds(ValueError):
    """The grown tube has no base state here: no equilibrium (the bore closes, the outer face stays in
    compression) or the state leaves the energy's domain. The folding scans stop at it; any other
    error propagates."""


r = _symbol("r", "r", "r", positive=True)  #: current radius
R0 = _symbol("R0", "R_0", "R₀", positive=True)  #: the layer's reference inner radius

#: κ is the opening factor θ = κΘ of the cut ring (1 for the intact tube)
opening = kappa
J_G = gamma_r * gamma_theta * gamma_z

#: the tube's parameters, bounded where its formulas keep their float64 digits (lengths over six
#: decades, stretches within two decades of 1, moduli and stresses within three)
P_R = Parameter(R, 1e-3, 1e3, meaning="reference radius R in (1e-3, 1e3)")
P_r = Parameter(r, 1e-3, 1e3, meaning="current radius r in (1e-3, 1e3)")
P_R0 = Parameter(R0, 1e-3, 1e3, meaning="reference inner radius of the layer R0 in (1e-3, 1e3)")
P_r0 = Parameter(r0, 1e-3, 1e3, meaning="current inner radius of the layer r0 in (1e-3, 1e3)")
P_gr = Parameter(gamma_r, 0.2, 5.0, meaning="radial growth γ_r in (0.2, 5)")
P_gt = Parameter(gamma_theta, 0.2, 5.0, meaning="hoop growth γ_θ in (0.2, 5)")
P_gz = Parameter(gamma_z, 0.2, 5.0, meaning="axial growth γ_z in (0.2, 5)")
P_lam = Parameter(lam, 0.2, 5.0, meaning="axial stretch λ in (0.2, 5)")
P_kappa = Parameter(opening, 0.2, 5.0, meaning="opening factor κ in (0.2, 5) (1: the intact ring)")
P_mu = Parameter(mu, 1e-3, 1e3, meaning="shear modulus µ in (1e-3, 1e3)")
P_sigma0 = Parameter(sigma0, -1e3, 1e3, meaning="radial stress σ0 at r0, in (−1e3, 1e3)")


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
    """N(ρ) with N' = 2π ρ σ_zz(ρ) in a layer (T.5), at ρ = ``at``."""
    c_, k_, axial = _layer_constants()
    radial_squared = gamma_theta**2 / (opening**2 * axial**2) * (c_ * sp.log(at) + k_ * at**2 / 2)
    return 2 * sp.pi * (moment_antiderivative(at) + mu * (axial**2 * at**2 / 2 - radial_squared))


# --- the layer formulas as a textbook prints them: c, k, α_z and R named (tests prove them equal) ---

#: what the named symbols stand for
NAMED = {
    c_named: R0**2 - opening * lam / J_G * r0**2,
    k_named: opening * lam / J_G,
    az_named: lam / gamma_z,
    R_named: sp.sqrt(R0**2 + opening * lam / J_G * (r**2 - r0**2)),
}


def named_radial_stress() -> sp.Expr:
    """(T.2) with R, c, k, α_z named."""
    return sigma0 + mu * (
        opening**2 / (2 * k_named * gamma_theta**2) * sp.log(R_named**2 / R0**2)
        - gamma_theta**2
        / (opening**2 * az_named**2)
        * (c_named / 2 * (1 / r0**2 - 1 / r**2) + k_named * sp.log(r / r0))
    )


def named_integrand() -> sp.Expr:
    """µ(α_θ² − α_r²)/r with R and α_z named."""
    return mu * (
        opening**2 * r / (gamma_theta**2 * R_named**2)
        - gamma_theta**2 * R_named**2 / (opening**2 * az_named**2 * r**3)
    )


def named_moment_parts() -> tuple[sp.Expr, sp.Expr]:
    """G(ρ) of (T.7), with c, k, α_z named, in two parts: the σ0 and hoop terms, the radial term."""
    big = c_named + k_named * rho_named**2
    first = sigma0 * rho_named**2 / 2 + mu * opening**2 / (4 * k_named**2 * gamma_theta**2) * (
        big * sp.log(big / R0**2) - k_named * rho_named**2
    )
    second = (
        -mu
        * gamma_theta**2
        / (opening**2 * az_named**2)
        * (
            c_named / 2 * (rho_named**2 / (2 * r0**2) - sp.log(rho_named))
            + k_named * (rho_named**2 / 2 * sp.log(rho_named / r0) - rho_named**2 / 4)
        )
    )
    return first, second


def named_moment_antiderivative() -> sp.Expr:
    """G(ρ) of (T.7) with c, k, α_z named."""
    first, second = named_moment_parts()
    return first + second


def named_force_antiderivative() -> sp.Expr:
    """N(ρ) of (T.5) with G of (T.7) and c, k, α_z named."""
    G = sp.Function("G")
    return (
        2
        * sp.pi
        * (
            G(rho_named)
            + mu
            * (
                az_named**2 * rho_named**2 / 2
                - gamma_theta**2
                / (opening**2 * az_named**2)
                * (c_named * sp.log(rho_named) + k_named * rho_named**2 / 2)
            )
        )
    )


def where_line() -> str:
    """The line that says what the named symbols are."""
    from ..notation import latex

    return (
        rf"R^2 = c + k r^2,\quad k = {latex(NAMED[k_named])},\quad c = R_0^2 - k r_0^2,\quad "
        rf"\alpha_z = {latex(NAMED[az_named])},\quad J_G = \gamma_r\gamma_\theta\gamma_z"
    )


def moment_difference() -> sp.Expr:
    """∫_{r0}^{r} ρ σ_rr dρ = G(r) − G(r0) of (T.7), with G(r0)'s terms cancelled by hand: R(r0) = R0,
    so that no two large terms are subtracted (the form the twin evaluates)."""
    c_, k_, axial = _layer_constants()
    big = R0**2 + k_ * (r - r0) * (r + r0)  # R² = c + k r², written without c
    spread = (r - r0) * (r + r0)
    hoop_term = opening**2 / (4 * k_**2 * gamma_theta**2) * (big * sp.log(big / R0**2) - k_ * spread)
    radial_term = (
        gamma_theta**2
        / (opening**2 * axial**2)
        * (c_ / 2 * (spread / (2 * r0**2) - sp.log(r / r0)) + k_ * (r**2 / 2 * sp.log(r / r0) - spread / 4))
    )
    return sigma0 * spread / 2 + mu * (hoop_term - radial_term)


def force_difference() -> sp.Expr:
    """2π ∫_{r0}^{r} ρ σ_zz dρ = N(r) − N(r0) of (T.5), in the same cancellation-free way."""
    c_, k_, axial = _layer_constants()
    spread = (r - r0) * (r + r0)
    radial_squared = gamma_theta**2 / (opening**2 * axial**2) * (c_ * sp.log(r / r0) + k_ * spread / 2)
    return 2 * sp.pi * (moment_difference() + mu * (axial**2 * spread / 2 - radial_squared))


# ----------------------------------------------------------------- the folding limits (T.10, T.11)
lam_face = _symbol("lambda_face", r"\lambda", "λ", positive=True)  #: the face's stretch along it
s_a = _symbol("s_a", "s_a", "s_a", positive=True)  #: the decay into the solid of the mode with pressure
s_b = _symbol("s_b", "s_b", "s_b", positive=True)  #: the decay of the pressure-free mode
k_wave = _symbol("k", "k", "k", positive=True)  #: the wavenumber along the face
P_fold = _symbol("P", "P", "P", real=True)  #: the incremental pressure's amplitude
t21_a, t22_a, t21_b, t22_b = (
    _symbol(f"t{ij}_{m}", rf"\dot{{s}}_{{{ij}}}^{{({m})}}", f"ṡ{ij}({m})")
    for m in ("a", "b")
    for ij in ("21", "22")
)  #: the face tractions of the two decaying modes (a: s = 1, b: pressure-free)
D_biot = _symbol("D", "D", "D")  #: the determinant of the face tractions
eps_film = _symbol("epsilon_f", r"\varepsilon", "ε", positive=True)  #: the film's compressive strain
h_film = _symbol("h_f", "h", "h", positive=True)  #: the film's thickness
E_film = _symbol("E_f", r"\bar{E}_f", "Ē_f", positive=True)  #: the film's plane-strain modulus
E_substrate = _symbol("E_s", r"\bar{E}_s", "Ē_s", positive=True)  #: the substrate's plane-strain modulus
w_amp = _symbol("w_0", "w_0", "w₀", positive=True)  #: the wrinkle's amplitude


def in_wall(radius: Any, a: float, b: float) -> np.ndarray:
    """``radius`` as an array in the wall [a, b] (clipped within 1e-12 b), or a ValueError naming it:
    the guard of every tube's ``stress(r)``."""
    where = np.asarray(radius, dtype=float)
    slack = 1e-12 * b
    if np.any(~np.isfinite(where)) or np.any(where < a - slack) or np.any(where > b + slack):
        raise ValueError(f"radius must lie in the wall, {a:.6g} <= r <= {b:.6g}, got {radius!r}")
    return np.clip(where, a, b)


# ------------------------------------------------- the incremental equations in Stroh form (T.12)
n_fold = _symbol("n", "n", "n", positive=True)  #: the number of folds, the mode cos nθ
theta_polar = _symbol("theta_polar", r"\theta", "θ", real=True)  #: the polar angle
#: the mode's radial parts: u_r = U(r) cos nθ, u_θ = V(r) sin nθ, ṗ = Q(r) cos nθ, and the tractions'
#: amplitudes on r = const, ṡ_rr = Σ_r(r) cos nθ, ṡ_rθ = Σ_θ(r) sin nθ
U_mode, V_mode, Q_mode = (sp.Function(name) for name in ("U", "V", "Q"))
Sigma_r, Sigma_t = _function("Sigma_r", "Σ_r"), _function("Sigma_theta", "Σ_θ")
#: the incremental moduli of the base state in its principal axes (plane strain; index 1 = r, 2 = θ),
#: functions of r: A_1111 = A_rrrr, A_2222 = A_θθθθ, A_1122 = A_rrθθ, A_1212 = A_rθrθ, A_2121 = A_θrθr,
#: A_1221 = A_rθθr
A_moduli = tuple(sp.Function(f"A_{ijkl}") for ijkl in ("1111", "2222", "1122", "1212", "2121", "1221"))
pbar_of = _function("pbar", "p̄")  #: the base state's pressure p̄(r)
#: the increments as fields of (r, θ): u_r, u_θ, ṗ and the nominal stress ṡ_11, ṡ_22, ṡ_12, ṡ_21
u_r_field, u_t_field, pdot_field = (
    _function(name, unicode) for name, unicode in (("u_r", "u_r"), ("u_theta", "u_θ"), ("pdot", "ṗ"))
)
s_rr_field, s_tt_field, s_rt_field, s_tr_field = (
    _function(f"sdot_{ij}", f"ṡ_{ij}") for ij in ("11", "22", "12", "21")
)
#: the Stroh matrix' four combinations of the moduli
alpha_stroh = _symbol("alpha_S", r"\alpha", "α", real=True)  #: A_rθrθ
beta_stroh = _symbol("beta_S", r"\beta", "β", real=True)  #: A_rθθr + p̄
gamma_stroh = _symbol("gamma_S", r"\gamma", "γ", real=True)  #: A_θrθr − β²/α
kappa_stroh = _symbol("kappa_S", r"\kappa", "κ", real=True)  #: A_rrrr − 2A_rrθθ + A_θθθθ + 2p̄
