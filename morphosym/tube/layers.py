"""One layer of the growing tube: its radius, radial, hoop and axial stresses in closed form (T.1–T.3,
T.5, T.7), and the identities of the whole wall (T.4, T.6).

The independent checks integrate the primitive statement in the *reference* coordinate R with
scipy (incompressibility r' = J_G R/(κλ r) and equilibrium dσ_rr/dR = µ(α_θ² − α_r²) r'/r, the
stretches from their definitions), never the closed forms, and compare at the same material points.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import Constraint, Parameter
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import (  # defined once there
    _ALPHA_R,
    _ALPHA_T,
    _FORCE,
    _HOOP_FORCE,
    _HOOP_MOMENT,
    _MOMENT,
    _RADIAL_MOMENT,
    _RHO,
    _a,
    _b,
    _sa,
    _sb,
    mu,
)
from ._common import (
    _INF,
    J_G,
    P_R,
    P_R0,
    R0,
    P_gr,
    P_gt,
    P_gz,
    P_kappa,
    P_lam,
    P_mu,
    P_r,
    P_r0,
    P_sigma0,
    R,
    axial_force_antiderivative,
    force_difference,
    gamma_r,
    gamma_theta,
    gamma_z,
    hoop_stress,
    lam,
    moment_antiderivative,
    moment_difference,
    named_force_antiderivative,
    named_integrand,
    named_moment_parts,
    named_radial_stress,
    opening,
    r,
    r0,
    r_of,
    radial_stress,
    radius_squared,
    sigma0,
    sigma_rr,
    sigma_tt,
    stretches,
    where_line,
)

_LAYER = {
    "R0": (0.5, 1.5),
    "r0_over_R0": (0.6, 1.6),
    "gamma_r": (0.7, 1.5),
    "gamma_theta": (0.7, 1.5),
    "gamma_z": (0.8, 1.3),
    "lambda": (0.8, 1.2),
    "kappa": (0.6, 1.0),
    "mu": (0.5, 2.0),
    "sigma_0": (-0.5, 0.5),
    "thickness": (0.2, 1.0),
}
_LAYER_PARAMETERS = (P_R0, P_r0, P_gr, P_gt, P_gz, P_lam, P_kappa, P_mu)
#: where the layer formulas hold: the layer from its inner radius outward (r >= r0), its bore
#: stretch r0/R0 within three decades of 1
_LAYER_RANGE = (
    Constraint(
        sp.And(r >= r0, r <= 10 * r0), "the layer lies outward from its inner radius: r0 <= r <= 10 r0"
    ),
    Constraint(sp.And(r0 >= 0.1 * R0, r0 <= 10 * R0), "the stretch r0/R0 lies in [0.1, 10]"),
)
#: the layer integrals cancel between their hoop and radial parts where the strains are small: their
#: twins evaluate in mpmath (rising precision until two agree), not in float64
_PRECISE = ((r > 0, None),)
#: the integrals over the layer are differences G(r) − G(r0) of an antiderivative, which lose digits for
#: slices thinner than 2% of r0 (in float64): the twins refuse those (the tube's layers are thicker)
_INTEGRAL_RANGE = (
    Constraint(sp.And(r >= 1.02 * r0, r <= 10 * r0), "the layer integral needs 1.02 r0 <= r <= 10 r0"),
    _LAYER_RANGE[1],
)


def _lines(*rows: str) -> str:
    """A display of several aligned lines (each row has its own '&')."""
    return "\\begin{aligned}\n  " + " \\\\\n  ".join(rows) + "\n\\end{aligned}"


def _tex(expr: sp.Basic) -> str:
    from ..notation import latex

    return latex(expr)


def _layer_values(p: Mapping[str, float]) -> dict[str, float]:
    return {
        "R0": p["R0"],
        "r0": p["r0_over_R0"] * p["R0"],
        "gamma_r": p["gamma_r"],
        "gamma_theta": p["gamma_theta"],
        "gamma_z": p["gamma_z"],
        "lambda": p["lambda"],
        "kappa": p["kappa"],
        "mu": p["mu"],
    }


def integrate_layer(p: Mapping[str, float], radii: np.ndarray, sigma_start: float) -> dict[str, np.ndarray]:
    """The primitive layer problem in the reference coordinate, by scipy (T.1, T.2).

    r' = J_G R/(κλ r) (det A = 1) and dσ_rr/dR = µ(α_θ² − α_r²) r'/r (equilibrium), with
    α_θ = κ r/(γ_θ R), α_z = λ/γ_z, α_r = 1/(α_θ α_z); from r(R0) = r0, σ_rr(R0) = ``sigma_start``.

    Parameters
    ----------
    p : mapping
        R0, r0, gamma_r, gamma_theta, gamma_z, lambda, kappa, mu.
    radii : array
        Reference radii >= R0, increasing, the first R0.
    sigma_start : float
        σ_rr at R0.

    Returns
    -------
    dict of arrays
        r, σ_rr, σ_θθ, σ_zz at ``radii``; ``moment`` = ∫ σ_rr r dr and ``force`` = 2π ∫ σ_zz r dr
        accumulated from R0.
    """
    jacobian = p["gamma_r"] * p["gamma_theta"] * p["gamma_z"]
    axial = p["lambda"] / p["gamma_z"]

    def stretch(big: Any, small: Any) -> tuple[Any, Any]:
        hoop = p["kappa"] * small / (p["gamma_theta"] * big)
        return 1.0 / (hoop * axial), hoop

    def rhs(big: float, y: np.ndarray) -> list[float]:
        small, stress, _, _ = y
        slope = jacobian * big / (p["kappa"] * p["lambda"] * small)
        radial, hoop = stretch(big, small)
        axial_stress_ = stress + p["mu"] * (axial**2 - radial**2)
        return [
            slope,
            p["mu"] * (hoop**2 - radial**2) * slope / small,
            small * stress * slope,  # the running ∫ σ_rr r dr
            2 * math.pi * small * axial_stress_ * slope,  # the running 2π ∫ σ_zz r dr
        ]

    solution = _solve_ivp(
        rhs,
        (p["R0"], float(radii[-1])),
        [p["r0"], sigma_start, 0.0, 0.0],
        t_eval=radii,
        rtol=1e-13,
        atol=1e-15,
    )
    small, radial_stress_, moment, force = solution.y
    radial, hoop = stretch(radii, small)
    return {
        "r": small,
        "sigma_rr": radial_stress_,
        "sigma_tt": radial_stress_ + p["mu"] * (hoop**2 - radial**2),
        "sigma_zz": radial_stress_ + p["mu"] * (axial**2 - radial**2),
        "moment": moment,
        "force": force,
    }


def _layer_fields(p: Mapping[str, float], points: int = 9) -> dict[str, np.ndarray]:
    radii = p["R0"] + p["thickness"] * np.linspace(0.0, 1.0, points)
    return integrate_layer(_layer_values(p), radii, p["sigma_0"]) | {"R": radii}


# ============================================================================ (T.1) the radius
def _run_radius(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    fields = _layer_fields(p)
    return d.twin(R=fields["R"], **_layer_values(p)), fields["r"]


@chapter.register("T.1")
def layer_radius() -> Derivation:
    """The current radius of a grown incompressible layer, r² = r0² + J_G (R² − R0²)/(κλ) (T.1)."""
    det_a = (sp.Derivative(r_of(R), R) / gamma_r) * (opening * r_of(R) / (R * gamma_theta)) * (lam / gamma_z)
    ode = sp.Eq(r_of(R) * sp.Derivative(r_of(R), R), J_G * R / (opening * lam))
    solution = sp.sqrt(radius_squared())
    return Derivation(
        title="Tube layer: the current radius from incompressibility",
        section="1.4.1",
        assumptions=(
            "A layer R0 <= R <= R1 of an infinitely long tube grows by G = diag(γ_r, γ_θ, γ_z), constant.",
            "The map r = r(R), θ = κΘ, z = λZ (κ = 1 for the intact tube), so A = F G⁻¹ = diag(r'/γ_r, "
            "κ r/(R γ_θ), λ/γ_z); incompressible elastic response, det A = 1; r(R0) = r0.",
        ),
        steps=(
            Step(sp.Eq(det_a, 1), "incompressibility, det A = 1", premise=True),
            Step(
                sp.Eq(sp.Derivative(r_of(R), R), J_G * R / (opening * lam * r_of(R))),
                "so r r' = J_G R/(κλ), with J_G = γ_r γ_θ γ_z",
                solves=sp.Eq(det_a.subs(sp.Derivative(r_of(R), R), sp.Symbol("slope")), 1),
                using=((sp.Symbol("slope"), J_G * R / (opening * lam * r_of(R))),),
            ),
            Step(
                sp.Eq(r_of(R), solution),
                "separable: integrate from r(R0) = r0",
                ode=(ode, {r_of(R0): r0}),
                by=(2,),
            ),
        ),
        result=sp.Eq(r_of(R), solution),
        printed=None,
        verdict="derived",
        note="The chapter's conclusion names the growing tube; its text has none. Here and in the records "
        "that follow, morphosym builds it after Vandiver and Goriely's paper of 2009 on "
        "differential growth in cylindrical structures, and Goriely's book of 2017.",
        parameters=(P_R, *_LAYER_PARAMETERS),
        checks=(
            _check(
                "SciPy ODE integration of r' = J_G R/(κλ r) in the reference radius from r(R0) = r0",
                _run_radius,
                _LAYER,
                tolerance=1e-10,
            ),
        ),
    )


# ============================================================================ (T.2), (T.3) stresses
def _at_layer_points(d: Derivation, p: Mapping[str, float], key: str) -> tuple[Any, Any]:
    fields = _layer_fields(p)
    closed = d.twin(r=fields["r"], sigma_0=p["sigma_0"], **_layer_values(p))
    return closed, fields[key]


def _run_radial(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    return _at_layer_points(d, p, "sigma_rr")


def _run_hoop(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    return _at_layer_points(d, p, "sigma_tt")


_SIGMA_OF = sp.Function("sigma_rr")


@chapter.register("T.2")
def layer_radial_stress() -> Derivation:
    """The radial stress of a neo-Hookean layer in closed form, from σ_rr(r0) = σ0 (T.2)."""
    radial, hoop, _ = stretches()
    integrand = mu * (hoop**2 - radial**2) / r
    closed = radial_stress()
    return Derivation(
        title="Tube layer: the radial stress",
        section="1.4.1",
        assumptions=(
            "The layer of (T.1); neo-Hookean W = µ/2 (I1 − 3): σ_ii = µ α_i² − p (no sum).",
            "Radial equilibrium dσ_rr/dr = (σ_θθ − σ_rr)/r; σ_rr(r0) = σ0.",
        ),
        steps=(
            Step(
                sp.Eq(sp.Derivative(_SIGMA_OF(r), r), mu * (_ALPHA_T**2 - _ALPHA_R**2) / r),
                "equilibrium with σ_θθ − σ_rr = µ(α_θ² − α_r²): the pressure p cancels",
                premise=True,
            ),
            Step(
                sp.Eq(mu * (_ALPHA_T**2 - _ALPHA_R**2) / r, sp.factor(integrand)),
                "with α_θ = κ r/(γ_θ R), α_z = λ/γ_z, α_r = 1/(α_θ α_z) and R² from (T.1)",
                using=((_ALPHA_T, hoop), (_ALPHA_R, radial)),
                display=rf"\mu\,\frac{{\alpha_\theta^2 - \alpha_r^2}}{{r}} = {_tex(named_integrand())}",
            ),
            Step(
                sp.Eq(sp.Derivative(closed, r), integrand),
                "an antiderivative, in logarithms: R² = c + k r² with k = κλ/J_G, c = R0² − k r0²",
                display=_lines(
                    rf"&\frac{{d}}{{dr}}\Big[{_tex(named_radial_stress())}\Big]",
                    rf"&\quad = {_tex(named_integrand())}",
                ),
                op="identity",
            ),
            Step(
                sp.Eq(sp.Subs(closed, r, r0), sigma0),
                "and it starts from σ_rr(r0) = σ0 (then R = R0 and both logarithms vanish)",
                display=r"\sigma_{rr}\big|_{r = r_0} = \sigma_0",
                op="identity",
            ),
            Step(
                sp.Eq(sigma_rr, closed),
                "so σ_rr = σ0 + F(r) − F(r0) with F the antiderivative",
                using=((sigma_rr, sigma0 + (closed - sigma0) - (closed - sigma0).subs(r, r0)),),
            ),
        ),
        result=sp.Eq(sigma_rr, closed),
        display=_lines(rf"\sigma_{{rr}} &= {_tex(named_radial_stress())},", rf"&{where_line()}"),
        printed=None,
        verdict="derived",
        note="SymPy integrates (α_θ² − α_r²)/r in closed form: one logarithm from the hoop stretch, a "
        "logarithm and an inverse square from the radial one. The tube's solvers chain it through the "
        "layers.",
        parameters=(P_r, *_LAYER_PARAMETERS, P_sigma0),
        constraints=_LAYER_RANGE,
        checks=(
            _check(
                "SciPy ODE integration of incompressibility and radial equilibrium in the reference radius "
                "(the stretches from their definitions), σ_rr compared at the same material points",
                _run_radial,
                _LAYER,
                tolerance=1e-10,
            ),
        ),
    )


_HOOP_DISPLAY = _lines(
    r"\sigma_{\theta\theta} &= \sigma_{rr} + \mu\Big(\frac{\kappa^2 r^2}{\gamma_\theta^2 R^2}"
    r" - \frac{\gamma_\theta^2 R^2}{\kappa^2 \alpha_z^2 r^2}\Big),",
    r"&\sigma_{rr} \text{ of (T.2)},\quad " + where_line(),
)


@chapter.register("T.3")
def layer_hoop_stress() -> Derivation:
    """The hoop stress σ_θθ = σ_rr + µ(α_θ² − α_r²) of a neo-Hookean layer (T.3)."""
    radial, hoop, _ = stretches()
    return Derivation(
        title="Tube layer: the hoop stress",
        section="1.4.1",
        assumptions=("The layer of (T.1) and (T.2).",),
        steps=(
            Step(
                sp.Eq(sigma_tt - sigma_rr, mu * (_ALPHA_T**2 - _ALPHA_R**2)),
                "σ_θθ − σ_rr = µ(α_θ² − α_r²) for the neo-Hookean law",
                premise=True,
            ),
            Step(
                sp.Eq(sigma_tt, hoop_stress()),
                "with σ_rr from (T.2) and the stretches of (T.1)",
                using=((sigma_rr, radial_stress()), (_ALPHA_T, hoop), (_ALPHA_R, radial)),
                solves=sp.Eq(sigma_tt - sigma_rr, mu * (_ALPHA_T**2 - _ALPHA_R**2)),
                display=_HOOP_DISPLAY,
            ),
        ),
        result=sp.Eq(sigma_tt, hoop_stress()),
        display=_HOOP_DISPLAY,
        printed=None,
        verdict="derived",
        note="Not in the chapter (its tube is only named). The hoop stress jumps at an interface between "
        "layers, where σ_rr is continuous but µ and the stretches are not.",
        parameters=(P_r, *_LAYER_PARAMETERS, P_sigma0),
        constraints=_LAYER_RANGE,
        checks=(
            _check(
                "SciPy ODE integration as for (T.2); σ_θθ = σ_rr + µ(α_θ² − α_r²) from the numeric r(R)",
                _run_hoop,
                _LAYER,
                tolerance=1e-10,
            ),
        ),
    )


# ============================================================================ (T.4), (T.6) identities
_WALL_PARAMETERS = (
    Parameter(_a, 0, _INF, meaning="current inner radius a > 0"),
    Parameter(_b, 0, _INF, meaning="current outer radius b > a"),
    Parameter(_sa, meaning="radial stress at the inner face (any real)"),
    Parameter(_sb, meaning="radial stress at the outer face (any real)"),
)


def _simpson(x: np.ndarray, y: np.ndarray) -> float:
    from scipy.integrate import simpson

    return float(simpson(y, x=x))


def _run_hoop_force(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    f = _layer_fields(p, 2001)  # an arbitrary, not equilibrated, wall
    closed = d.twin(a=f["r"][0], b=f["r"][-1], sigma_a=f["sigma_rr"][0], sigma_b=f["sigma_rr"][-1])
    return closed, _simpson(f["r"], f["sigma_tt"])


def _run_hoop_moment(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    f = _layer_fields(p, 2001)
    closed = d.twin(
        a=f["r"][0],
        b=f["r"][-1],
        sigma_a=f["sigma_rr"][0],
        sigma_b=f["sigma_rr"][-1],
        radial_moment=_simpson(f["r"], f["sigma_rr"] * f["r"]),
    )
    return closed, _simpson(f["r"], f["sigma_tt"] * f["r"])


@chapter.register("T.4")
def hoop_force_identity() -> Derivation:
    """The hoop force of the wall, ∫_a^b σ_θθ dr = b σ_rr(b) − a σ_rr(a): zero for free faces (T.4)."""
    f = sp.Function("sigma_rr")
    return Derivation(
        title="The wall's hoop force: zero when both faces are free",
        section="1.4.1",
        assumptions=("Radial equilibrium dσ_rr/dr = (σ_θθ − σ_rr)/r on a <= r <= b, any material.",),
        steps=(
            Step(
                sp.Eq(sp.Derivative(r * f(r), r), f(r) + r * sp.Derivative(f(r), r)),
                "equilibrium says σ_θθ = σ_rr + r σ_rr' = (r σ_rr)'",
                op="identity",
            ),
            Step(
                sp.Eq(sp.Integral(sp.Derivative(r * f(r), r), (r, _a, _b)), _b * f(_b) - _a * f(_a)),
                "integrate (r σ_rr)' from a to b: the fundamental theorem of calculus",
                premise=True,
            ),
            Step(
                sp.Eq(_HOOP_FORCE, _b * _sb - _a * _sa),
                "with the faces' radial stresses σ_rr(a), σ_rr(b)",
                using=((_HOOP_FORCE, _b * f(_b) - _a * f(_a)), (f(_b), _sb), (f(_a), _sa)),
            ),
        ),
        result=sp.Eq(_HOOP_FORCE, _b * _sb - _a * _sa),
        printed=None,
        verdict="derived",
        note="With traction-free faces σ_rr(a) = σ_rr(b) = 0 the residual hoop stress has no resultant: "
        "tension in one part of the wall is balanced by compression in another. With an inner pressure P, "
        "σ_rr(a) = −P and the hoop force is P a, the tube's classical hoop balance.",
        parameters=_WALL_PARAMETERS,
        checks=(
            _check(
                "Simpson's rule on σ_θθ of a wall integrated numerically from its primitive statement "
                "(an arbitrary, not equilibrated, inner radius), the faces' stresses from the same solution",
                _run_hoop_force,
                _LAYER,
                tolerance=1e-8,
            ),
        ),
    )


@chapter.register("T.6")
def hoop_moment_identity() -> Derivation:
    """The hoop moment ∫σ_θθ r dr = b²σ_rr(b) − a²σ_rr(a) − ∫σ_rr r dr, the opened ring's condition (T.6)."""
    f = sp.Function("sigma_rr")
    rhs = _b**2 * _sb - _a**2 * _sa - _RADIAL_MOMENT
    return Derivation(
        title="The wall's hoop moment, the condition of the opened ring",
        section="1.4.2",
        assumptions=("Radial equilibrium on a <= r <= b, any material (as (T.4)).",),
        steps=(
            Step(
                sp.Eq(r * sp.Derivative(r * f(r), r), sp.Derivative(r**2 * f(r), r) - r * f(r)),
                "r σ_θθ = r (r σ_rr)' = (r² σ_rr)' − r σ_rr",
                op="identity",
            ),
            Step(
                sp.Eq(sp.Integral(sp.Derivative(r**2 * f(r), r), (r, _a, _b)), _b**2 * f(_b) - _a**2 * f(_a)),
                "integrate from a to b: the fundamental theorem of calculus for the first term",
                premise=True,
            ),
            Step(
                sp.Eq(_HOOP_MOMENT, rhs),
                "so ∫σ_θθ r dr = b² σ_rr(b) − a² σ_rr(a) − ∫σ_rr r dr",
                using=(
                    (_HOOP_MOMENT, _b**2 * f(_b) - _a**2 * f(_a) - _RADIAL_MOMENT),
                    (f(_b), _sb),
                    (f(_a), _sa),
                ),
            ),
        ),
        result=sp.Eq(_HOOP_MOMENT, rhs),
        printed=None,
        verdict="derived",
        note="A ring cut along a radius opens until the cut faces carry no force and no moment: the force "
        "vanishes by (T.4) for free faces, and the moment ∫σ_θθ r dr vanishes exactly when "
        "∫σ_rr r dr = 0. With the closed form (T.7) of that integral, the opened sector's κ and a solve "
        "two algebraic equations.",
        parameters=(
            *_WALL_PARAMETERS,
            Parameter(_RADIAL_MOMENT, meaning="the integral of σ_rr r over the wall (any real)"),
        ),
        checks=(
            _check(
                "Simpson's rule on σ_θθ r and σ_rr r of a wall integrated numerically from its primitive "
                "statement (an arbitrary inner radius)",
                _run_hoop_moment,
                _LAYER,
                tolerance=1e-8,
            ),
        ),
    )


# ============================================================================ (T.5), (T.7) integrals
def _run_integral(d: Derivation, p: Mapping[str, float], key: str) -> tuple[Any, Any]:
    fields = _layer_fields(p, 5)
    closed = d.twin(r=fields["r"][1:], sigma_0=p["sigma_0"], **_layer_values(p))
    return closed, fields[key][1:]


def _run_force(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    return _run_integral(d, p, "force")


def _run_moment(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    return _run_integral(d, p, "moment")


_FORCE_DISPLAY = (
    _lines(
        rf"&N(\rho) = {_tex(named_force_antiderivative())},",
        r"&\frac{dN}{d\rho} = 2\pi\rho\,\sigma_{zz}(\rho),\quad "
        r"\sigma_{zz} = \sigma_{rr} + \mu(\alpha_z^2 - \alpha_r^2)",
    ),
    _lines(r"2\pi\int_{r_0}^{r}\sigma_{zz}\,\rho\,d\rho &= N(r) - N(r_0),", rf"&{where_line()}"),
)


@chapter.register("T.5")
def layer_axial_force() -> Derivation:
    """The axial force of a layer, 2π ∫ σ_zz ρ dρ, in closed form (T.5)."""
    antiderivative = axial_force_antiderivative(_RHO)
    closed = force_difference()
    radial, _, axial = stretches()
    integrand = (2 * sp.pi * r * (radial_stress() + mu * (axial**2 - radial**2))).subs(r, _RHO)
    return Derivation(
        title="Tube layer: the axial force",
        section="1.4.1",
        assumptions=("The layer of (T.1)–(T.3); σ_zz = σ_rr + µ(α_z² − α_r²).",),
        steps=(
            Step(
                sp.Eq(sp.Derivative(antiderivative, _RHO), integrand),
                "an antiderivative N of 2π ρ σ_zz, from (T.2) and the stretches, G that of (T.7)",
                display=_FORCE_DISPLAY[0],
                op="identity",
            ),
            Step(
                sp.Eq(_FORCE, closed),
                "between r0 and r",
                using=((_FORCE, sp.Integral(integrand, (_RHO, r0, r))),),
                spot={r: (0.5, 2.0), r0: (0.4, 0.5)},
                display=_FORCE_DISPLAY[1],
            ),
        ),
        result=sp.Eq(_FORCE, closed),
        display=_FORCE_DISPLAY[1],
        printed=None,
        verdict="derived",
        note="The free tube (no resultant axial force) takes the axial stretch λ at which the layers' "
        "forces sum to zero; plane strain holds λ = 1 and carries this force.",
        parameters=(P_r, *_LAYER_PARAMETERS, P_sigma0),
        constraints=_INTEGRAL_RANGE,
        numerics=_PRECISE,
        checks=(
            _check(
                "2π ∫ σ_zz r dr accumulated along the SciPy ODE integration of the primitive layer problem "
                "(incompressibility and equilibrium in the reference radius)",
                _run_force,
                _LAYER,
                tolerance=1e-9,
            ),
        ),
    )


_MOMENT_PARTS = named_moment_parts()
_MOMENT_DISPLAY = (
    _lines(
        rf"&G(\rho) = {_tex(_MOMENT_PARTS[0])}",
        rf"&\quad {_tex(_MOMENT_PARTS[1])},",
        r"&\frac{dG}{d\rho} = \rho\,\sigma_{rr}(\rho)",
    ),
    _lines(r"\int_{r_0}^{r}\sigma_{rr}\,\rho\,d\rho &= G(r) - G(r_0),", rf"&{where_line()}"),
)


@chapter.register("T.7")
def layer_radial_moment() -> Derivation:
    """The radial moment of a layer, ∫ σ_rr ρ dρ, in closed form: the opened ring's equation (T.7)."""
    antiderivative = moment_antiderivative(_RHO)
    closed = moment_difference()
    integrand = _RHO * radial_stress().subs(r, _RHO)
    return Derivation(
        title="Tube layer: the moment of the radial stress",
        section="1.4.2",
        assumptions=("The layer of (T.1) and (T.2).",),
        steps=(
            Step(
                sp.Eq(sp.Derivative(antiderivative, _RHO), integrand),
                "an antiderivative of ρ σ_rr(ρ): ρ ln(c + kρ²), ρ/ρ² and ρ ln ρ integrate in closed form",
                display=_MOMENT_DISPLAY[0],
                op="identity",
            ),
            Step(
                sp.Eq(_MOMENT, closed),
                "between r0 and r",
                using=((_MOMENT, sp.Integral(integrand, (_RHO, r0, r))),),
                spot={r: (0.5, 2.0), r0: (0.4, 0.5)},
                display=_MOMENT_DISPLAY[1],
            ),
        ),
        result=sp.Eq(_MOMENT, closed),
        display=_MOMENT_DISPLAY[1],
        printed=None,
        verdict="derived",
        note="Not in the chapter. Summed over the layers it is the moment condition (T.6) of the opened "
        "ring, which fixes the opening angle.",
        parameters=(P_r, *_LAYER_PARAMETERS, P_sigma0),
        constraints=_INTEGRAL_RANGE,
        numerics=_PRECISE,
        checks=(
            _check(
                "∫ σ_rr r dr accumulated along the SciPy ODE integration of the primitive layer problem",
                _run_moment,
                _LAYER,
                tolerance=1e-9,
            ),
        ),
    )


__all__ = ["integrate_layer"]
