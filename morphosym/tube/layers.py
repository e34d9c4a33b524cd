"""One layer of the growing tube: its radius, radial, hoop and axial stresses in closed form (T.1–T.3,
T.5, T.7), and the identities of the whole wall (T.4, T.6).

The independent checks integrate the primitive statement in the *reference* coordinate R with
scipy (incompressibility r' = J_G R/(κλ r) and equilibrium dσ_rr/dR = µ(α_θ² − α_r²) r'/r, the
stretches from their definitions), never the closed forms, and compare at the same material points.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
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
    _a,
    _b,
    _sa,
    _sb,
    az_named,
    mu,
    p_lagrange,
)
from ..symbols import sigma_rr_of as _SIGMA_OF
from ..symbols import sigma_zz_of as _SIGMA_ZZ_OF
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
    reference_squared,
    sigma0,
    sigma_rr,
    sigma_tt,
    sigma_zz,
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


def _accuracy(power: int) -> Callable[[Mapping[str, float]], float]:
    """The layer integration's own absolute accuracy (its atol of 1e-15 over a few hundred steps,
    with a margin) in units of stress × R0**power: a difference below it is the reference's noise,
    which is all a stress-free layer has (a check's ``atol``)."""

    def atol(p: Mapping[str, float]) -> float:
        return 1e-13 * max(p["mu"], abs(p["sigma_0"])) * p["R0"] ** power

    return atol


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


class _Chain:
    """Steps appended one by one; :meth:`add` gives each its number, for the later steps' ``by``."""

    def __init__(self) -> None:
        self.steps: list[Step] = []

    def add(self, step: Step) -> int:
        self.steps.append(step)
        return len(self.steps)


def _stretch_steps(chain: _Chain) -> dict[str, int]:
    """The layer's stretches at the current radius r: their definitions, (T.1) inverted for R, and
    α_θ, α_r in r. Returns the numbers of the steps stating α_z, α_θ(r) and α_r(r)."""
    radial, hoop, axial = stretches()
    hoop_law = chain.add(
        Step(
            sp.Eq(_ALPHA_T, opening * r / (gamma_theta * R)),
            "the hoop stretch of A = F G⁻¹ = diag(r'/γ_r, κ r/(γ_θ R), λ/γ_z)",
            premise=True,
        )
    )
    axial_law = chain.add(Step(sp.Eq(az_named, axial), "the axial stretch α_z = λ/γ_z", premise=True))
    volume = chain.add(
        Step(
            sp.Eq(_ALPHA_R, 1 / (_ALPHA_T * az_named)),
            "incompressible: det A = α_r α_θ α_z = 1",
            premise=True,
        )
    )
    inverse = chain.add(
        Step(
            sp.Eq(R**2, reference_squared()),
            "(T.1) solved for the reference radius R of the point at r",
            using=((r, r_of(R)), (r_of(R), sp.sqrt(radius_squared()))),
            by=("T.1",),
        )
    )
    hoop_at = chain.add(
        Step(
            sp.Eq(_ALPHA_T, hoop),
            "α_θ at the current radius r",
            using=((_ALPHA_T, opening * r / (gamma_theta * R)), (R, sp.sqrt(reference_squared()))),
            by=(hoop_law, inverse),
        )
    )
    radial_at = chain.add(
        Step(
            sp.Eq(_ALPHA_R, radial),
            "α_r = 1/(α_θ α_z) at r",
            using=((_ALPHA_R, 1 / (_ALPHA_T * az_named)), (_ALPHA_T, hoop), (az_named, axial)),
            by=(volume, hoop_at, axial_law),
        )
    )
    return {"axial": axial_law, "hoop": hoop_at, "radial": radial_at}


def _law_steps(chain: _Chain, stress: sp.Symbol, stretch: sp.Symbol, name: str) -> int:
    """σ_ii − σ_rr = µ(α_i² − α_r²) from the neo-Hookean law σ_ii = µ α_i² − p (no sum): p cancels."""
    radial_law = chain.add(
        Step(
            sp.Eq(sigma_rr, mu * _ALPHA_R**2 - p_lagrange),
            "the neo-Hookean law W = µ/2 (I1 − 3), incompressible: σ_rr = µ α_r² − p",
            premise=True,
        )
    )
    other_law = chain.add(
        Step(
            sp.Eq(stress, mu * stretch**2 - p_lagrange),
            f"and {name} = µ {_UNICODE[stretch]}² − p",
            premise=True,
        )
    )
    return chain.add(
        Step(
            sp.Eq(stress - sigma_rr, mu * (stretch**2 - _ALPHA_R**2)),
            "the pressure p cancels in the difference",
            using=((stress, mu * stretch**2 - p_lagrange), (sigma_rr, mu * _ALPHA_R**2 - p_lagrange)),
            by=(other_law, radial_law),
        )
    )


_UNICODE = {_ALPHA_T: "α_θ", az_named: "α_z"}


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
            Step(
                sp.Eq(det_a, 1),
                "incompressibility: det A = (r'/γ_r)(κ r/(γ_θ R))(λ/γ_z) = 1",
                premise=True,
            ),
            Step(
                sp.Eq(sp.Derivative(r_of(R), R), J_G * R / (opening * lam * r_of(R))),
                "solved for r': r r' = J_G R/(κλ), with J_G = γ_r γ_θ γ_z",
                solves=sp.Eq(det_a, 1),
                by=(1,),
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


@chapter.register("T.2")
def layer_radial_stress() -> Derivation:
    """The radial stress of a neo-Hookean layer in closed form, from σ_rr(r0) = σ0 (T.2)."""
    radial, hoop, _ = stretches()
    integrand = mu * (hoop**2 - radial**2) / r
    closed = radial_stress()
    chain = _Chain()
    at = _stretch_steps(chain)
    difference = _law_steps(chain, sigma_tt, _ALPHA_T, "σ_θθ")
    balance = chain.add(
        Step(
            sp.Eq(sp.Derivative(_SIGMA_OF(r), r), (sigma_tt - sigma_rr) / r),
            "radial equilibrium of the layer, dσ_rr/dr = (σ_θθ − σ_rr)/r",
            premise=True,
        )
    )
    slope = chain.add(
        Step(
            sp.Eq(sp.Derivative(_SIGMA_OF(r), r), integrand),
            "with σ_θθ − σ_rr = µ(α_θ² − α_r²) and the stretches at r",
            using=(
                (sp.Derivative(_SIGMA_OF(r), r), (sigma_tt - sigma_rr) / r),
                (sigma_tt - sigma_rr, mu * (_ALPHA_T**2 - _ALPHA_R**2)),
                (_ALPHA_T, hoop),
                (_ALPHA_R, radial),
            ),
            display=rf"\frac{{d\sigma_{{rr}}}}{{dr}} = {_tex(named_integrand())}",
            by=(balance, difference, at["hoop"], at["radial"]),
        )
    )
    solved = chain.add(
        Step(
            sp.Eq(_SIGMA_OF(r), closed),
            "integrate from σ_rr(r0) = σ0, in logarithms: R² = c + k r² with k = κλ/J_G, c = R0² − k r0²",
            ode=(sp.Eq(sp.Derivative(_SIGMA_OF(r), r), integrand), {_SIGMA_OF(r0): sigma0}),
            display=_lines(
                rf"&\sigma_{{rr}}(r) = {_tex(named_radial_stress())},",
                r"&\quad\sigma_{rr}(r_0) = \sigma_0",
            ),
            by=(slope,),
        )
    )
    chain.add(
        Step(
            sp.Eq(sigma_rr, closed),
            "so the radial stress of the layer is",
            using=((sigma_rr, _SIGMA_OF(r)), (_SIGMA_OF(r), closed)),
            by=(solved,),
        )
    )
    return Derivation(
        title="Tube layer: the radial stress",
        section="1.4.1",
        assumptions=(
            "The layer of (T.1); neo-Hookean W = µ/2 (I1 − 3): σ_ii = µ α_i² − p (no sum).",
            "Radial equilibrium dσ_rr/dr = (σ_θθ − σ_rr)/r; σ_rr(r0) = σ0.",
        ),
        steps=tuple(chain.steps),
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
                atol=_accuracy(0),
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
    chain = _Chain()
    at = _stretch_steps(chain)
    difference = _law_steps(chain, sigma_tt, _ALPHA_T, "σ_θθ")
    chain.add(
        Step(
            sp.Eq(sigma_tt, hoop_stress()),
            "with σ_rr from (T.2) and the stretches at r",
            using=((sigma_rr, radial_stress()), (_ALPHA_T, hoop), (_ALPHA_R, radial)),
            solves=sp.Eq(sigma_tt - sigma_rr, mu * (_ALPHA_T**2 - _ALPHA_R**2)),
            display=_HOOP_DISPLAY,
            by=(difference, "T.2", at["hoop"], at["radial"]),
        )
    )
    return Derivation(
        title="Tube layer: the hoop stress",
        section="1.4.1",
        assumptions=("The layer of (T.1) and (T.2).",),
        steps=tuple(chain.steps),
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
                atol=_accuracy(0),
            ),
        ),
    )


# ============================================================================ (T.4), (T.6) identities
_WALL_PARAMETERS = (
    Parameter(_a, 0, _INF, meaning="current inner radius a > 0"),
    Parameter(_b, 0, _INF, meaning="current outer radius b > a"),
    Parameter.of(_sa),
    Parameter.of(_sb),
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
    f, g, h = sp.Function("sigma_rr"), sp.Function("sigma_thetatheta"), sp.Function("h")
    return Derivation(
        title="The wall's hoop force: zero when both faces are free",
        section="1.4.1",
        assumptions=("Radial equilibrium dσ_rr/dr = (σ_θθ − σ_rr)/r on a <= r <= b, any material.",),
        steps=(
            Step(
                sp.Eq(sp.Derivative(f(r), r), (g(r) - f(r)) / r),
                "radial equilibrium of the wall, any material",
                premise=True,
            ),
            Step(sp.Eq(h(r), r * f(r)), "name h(r) = r σ_rr(r)", premise=True),
            Step(
                sp.Eq(g(r), sp.Derivative(h(r), r)),
                "equilibrium solved for σ_θθ = σ_rr + r σ_rr' = (r σ_rr)'",
                solves=sp.Eq(sp.Derivative(f(r), r), (g(r) - f(r)) / r),
                using=((h(r), r * f(r)),),
                by=(1, 2),
            ),
            Step(
                sp.Eq(_HOOP_FORCE, sp.Integral(g(r), (r, _a, _b))),
                "the hoop force: the resultant of σ_θθ across the wall",
                premise=True,
            ),
            Step(
                sp.Eq(_HOOP_FORCE, h(_b) - h(_a)),
                "integrate (r σ_rr)' from a to b: the fundamental theorem of calculus",
                using=((_HOOP_FORCE, sp.Integral(g(r), (r, _a, _b))), (g(r), sp.Derivative(h(r), r))),
                by=(4, 3),
                op="integrate",
            ),
            Step(sp.Eq(h(_b), _b * _sb), "at the outer face h = b σ_rr(b)", premise=True),
            Step(sp.Eq(h(_a), _a * _sa), "and at the inner face h = a σ_rr(a)", premise=True),
            Step(
                sp.Eq(_HOOP_FORCE, _b * _sb - _a * _sa),
                "with the faces' radial stresses σ_rr(a), σ_rr(b)",
                using=((_HOOP_FORCE, h(_b) - h(_a)), (h(_b), _b * _sb), (h(_a), _a * _sa)),
                by=(5, 6, 7),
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
                atol=_accuracy(1),
            ),
        ),
    )


@chapter.register("T.6")
def hoop_moment_identity() -> Derivation:
    """The hoop moment ∫σ_θθ r dr = b²σ_rr(b) − a²σ_rr(a) − ∫σ_rr r dr, the opened ring's condition (T.6)."""
    f, g, k = sp.Function("sigma_rr"), sp.Function("sigma_thetatheta"), sp.Function("k")
    rhs = _b**2 * _sb - _a**2 * _sa - _RADIAL_MOMENT
    return Derivation(
        title="The wall's hoop moment, the condition of the opened ring",
        section="1.4.2",
        assumptions=("Radial equilibrium on a <= r <= b, any material (as (T.4)).",),
        steps=(
            Step(
                sp.Eq(sp.Derivative(f(r), r), (g(r) - f(r)) / r),
                "radial equilibrium of the wall, any material",
                premise=True,
            ),
            Step(sp.Eq(k(r), r**2 * f(r)), "name k(r) = r² σ_rr(r)", premise=True),
            Step(
                sp.Eq(g(r), (sp.Derivative(k(r), r) - r * f(r)) / r),
                "equilibrium solved for σ_θθ: r σ_θθ = r (r σ_rr)' = (r² σ_rr)' − r σ_rr",
                solves=sp.Eq(sp.Derivative(f(r), r), (g(r) - f(r)) / r),
                using=((k(r), r**2 * f(r)),),
                by=(1, 2),
            ),
            Step(
                sp.Eq(_HOOP_MOMENT, sp.Integral(r * g(r), (r, _a, _b))),
                "the hoop moment: the moment of σ_θθ across the wall",
                premise=True,
            ),
            Step(
                sp.Eq(_RADIAL_MOMENT, sp.Integral(r * f(r), (r, _a, _b))),
                "and the moment of σ_rr",
                premise=True,
            ),
            Step(
                sp.Eq(_HOOP_MOMENT, k(_b) - k(_a) - _RADIAL_MOMENT),
                "integrate from a to b: the fundamental theorem of calculus for (r² σ_rr)'",
                using=(
                    (_HOOP_MOMENT, sp.Integral(r * g(r), (r, _a, _b))),
                    (g(r), (sp.Derivative(k(r), r) - r * f(r)) / r),
                    (_RADIAL_MOMENT, sp.Integral(r * f(r), (r, _a, _b))),
                ),
                by=(4, 3, 5),
                op="integrate",
            ),
            Step(sp.Eq(k(_b), _b**2 * _sb), "at the outer face k = b² σ_rr(b)", premise=True),
            Step(sp.Eq(k(_a), _a**2 * _sa), "and at the inner face k = a² σ_rr(a)", premise=True),
            Step(
                sp.Eq(_HOOP_MOMENT, rhs),
                "so ∫σ_θθ r dr = b² σ_rr(b) − a² σ_rr(a) − ∫σ_rr r dr",
                using=(
                    (_HOOP_MOMENT, k(_b) - k(_a) - _RADIAL_MOMENT),
                    (k(_b), _b**2 * _sb),
                    (k(_a), _a**2 * _sa),
                ),
                by=(6, 7, 8),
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
            Parameter.of(_RADIAL_MOMENT),
        ),
        checks=(
            _check(
                "Simpson's rule on σ_θθ r and σ_rr r of a wall integrated numerically from its primitive "
                "statement (an arbitrary inner radius)",
                _run_hoop_moment,
                _LAYER,
                tolerance=1e-8,
                atol=_accuracy(2),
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
    antiderivative = axial_force_antiderivative(r)
    closed = force_difference()
    radial, _, axial = stretches()
    density = 2 * sp.pi * r * _SIGMA_ZZ_OF(r)  # the integrand, r the variable of integration
    pairs = (
        (_SIGMA_ZZ_OF(r), _SIGMA_OF(r) + mu * (az_named**2 - _ALPHA_R**2)),
        (_SIGMA_OF(r), radial_stress()),
        (_ALPHA_R, radial),
        (az_named, axial),
    )
    integrand = density
    for old, new in pairs:
        integrand = integrand.subs(old, new)
    chain = _Chain()
    at = _stretch_steps(chain)
    difference = _law_steps(chain, sigma_zz, az_named, "σ_zz")
    force = chain.add(
        Step(
            sp.Eq(_FORCE, sp.Integral(density, (r, r0, r))),
            "the axial force carried by the layer between r0 and r",
            display=r"N = 2\pi\int_{r_0}^{r}\sigma_{zz}(\rho)\,\rho\,d\rho",
            premise=True,
        )
    )
    primitive = chain.add(
        Step(
            sp.Eq(sp.Derivative(antiderivative, r), integrand),
            "an antiderivative N of 2π ρ σ_zz, from (T.2) and the stretches, G that of (T.7)",
            display=_FORCE_DISPLAY[0],
            op="identity",
        )
    )
    chain.add(
        Step(
            sp.Eq(_FORCE, closed),
            "σ_zz = σ_rr + µ(α_z² − α_r²) with σ_rr of (T.2), integrated between r0 and r",
            using=(
                (_FORCE, sp.Integral(density, (r, r0, r))),
                *pairs,
                (integrand, sp.Derivative(antiderivative, r)),
            ),
            spot={r: (0.5, 2.0), r0: (0.4, 0.5)},
            display=_FORCE_DISPLAY[1],
            by=(force, difference, "T.2", at["radial"], at["axial"], primitive),
            op="integrate",
        )
    )
    return Derivation(
        title="Tube layer: the axial force",
        section="1.4.1",
        assumptions=("The layer of (T.1)–(T.3); σ_zz = σ_rr + µ(α_z² − α_r²).",),
        steps=tuple(chain.steps),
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
                atol=_accuracy(2),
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
    antiderivative = moment_antiderivative(r)
    closed = moment_difference()
    density = r * _SIGMA_OF(r)  # the integrand, r the variable of integration
    integrand = density.subs(_SIGMA_OF(r), radial_stress())
    return Derivation(
        title="Tube layer: the moment of the radial stress",
        section="1.4.2",
        assumptions=("The layer of (T.1) and (T.2).",),
        steps=(
            Step(
                sp.Eq(_MOMENT, sp.Integral(density, (r, r0, r))),
                "the moment of the radial stress over the layer between r0 and r",
                display=r"M = \int_{r_0}^{r}\sigma_{rr}(\rho)\,\rho\,d\rho",
                premise=True,
            ),
            Step(
                sp.Eq(sp.Derivative(antiderivative, r), integrand),
                "an antiderivative of ρ σ_rr(ρ): ρ ln(c + kρ²), ρ/ρ² and ρ ln ρ integrate in closed form",
                display=_MOMENT_DISPLAY[0],
                op="identity",
            ),
            Step(
                sp.Eq(_MOMENT, closed),
                "σ_rr of (T.2), integrated between r0 and r",
                using=(
                    (_MOMENT, sp.Integral(density, (r, r0, r))),
                    (_SIGMA_OF(r), radial_stress()),
                    (integrand, sp.Derivative(antiderivative, r)),
                ),
                spot={r: (0.5, 2.0), r0: (0.4, 0.5)},
                display=_MOMENT_DISPLAY[1],
                by=(1, "T.2", 2),
                op="integrate",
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
                atol=_accuracy(2),
            ),
        ),
    )


__all__ = ["integrate_layer"]
