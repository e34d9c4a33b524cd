"""§1.2.3, the spherical tumour of Fig 1.3: profiles, b_cr, the necrotic core, growth (1.15)-(1.16h)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._derivation import unevaluated_eq as _eq
from .._numeric import ArrayLike, Constraint, Parameter, Twin, call_as
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import (  # defined once there
    _RATE_I,
    _RATE_III,
    _RIM,
    R0,
    D,
    Q,
    U_b,
    b,
    b_cr,
    b_dot,
    b_of,
    gamma_of,
    k,
    r,
    rho,
    t,
    u,
    u_of,
)
from ..symbols import beta_core as _beta
from ..symbols import constant_A as _A_SPH
from ..symbols import constant_B as _B_SPH
from ..symbols import xi_core as _xi
from . import _nutrient
from ._common import (
    _INF,
    _SLACK,
    P_D,
    P_Q,
    P_t,
    _core_boundary,
    _core_constants,
    _exponential_while_small,
    _quasi_static,
)

# ===================================================================== §1.2.3 the spherical tumour
P_k = Parameter(k, 0, _INF, meaning="growth rate per unit nutrient k > 0")
P_Ub = Parameter.of(U_b)
P_b = Parameter(b, 0, _INF, meaning="tumour radius b > 0")
P_r = Parameter(r, 0, _INF, lower_open=False, meaning="radius r >= 0")
P_rho = Parameter(rho, 0, _INF, lower_open=False, meaning="necrotic radius rho >= 0")

_B_CR = sp.sqrt(6 * D * U_b / Q)
_RIM_LIMIT = sp.sqrt(2 * D * U_b / Q)
_GENERAL_SPH = Q * r**2 / (6 * D) + _A_SPH + _B_SPH / r
_RADIAL = "the general radial solution"
_STEADY_SPH = sp.Eq(D / r**2 * sp.Derivative(r**2 * sp.Derivative(u_of(r), r), r), Q)
_SMALL = U_b - Q * (b**2 - r**2) / (6 * D)
_A_SMALL = U_b - Q * b**2 / (6 * D)  # the constant A of the regular profile
#: the bath at the surface, u(b) = U_b
_BATH = Step(_eq(sp.Subs(u_of(r), r, b), U_b), "the bath at the surface: u(b) = U_b", premise=True)
_NECROTIC = Q * (r - rho) ** 2 * (r + 2 * rho) / (6 * D * r)
#: the bath at the surface around a core: the cubic for the core radius ρ (steps 1-2 of 1.16d, 1.16e)
_CUBIC = (
    _BATH,
    Step(
        _eq((b - rho) ** 2 * (b + 2 * rho), b_cr**2 * b),
        "(1.16c) at the surface: (b − ρ)² (b + 2ρ) = (6 D U_b/Q) b = b_cr² b (1.16b)",
        using=((b_cr, _B_CR), (U_b, sp.Subs(u_of(r), r, b)), (u_of(r), _NECROTIC)),
        by=(1, "1.16c", "1.16b"),
    ),
)
_ROOT = sp.Rational(1, 2) + sp.cos((sp.pi + sp.acos(1 - 2 * _beta)) / 3)
_RHO = b * _ROOT.subs(_beta, _B_CR**2 / b**2)
_RATE_SMALL = k * U_b * b * (1 - 2 * b**2 / (3 * _B_CR**2))
_RATE_CORE = k * Q / (18 * D) * (b**3 - 9 * b * rho**2 + 8 * rho**3 + 6 * rho**3 * sp.log(b / rho))
_RATE = sp.Piecewise((_RATE_SMALL, b <= _B_CR), (_RATE_CORE.subs(rho, _RHO), True))
#: (1.16f) as a textbook prints it: b_cr and ρ named, ρ given on a line of its own (tests prove it is _RATE)
_RATE_NAMED = sp.Piecewise((k * U_b * b * (1 - 2 * b**2 / (3 * b_cr**2)), b <= b_cr), (_RATE_CORE, True))
_RHO_NAMED = b * _ROOT.subs(_beta, b_cr**2 / b**2)


def _rate_display() -> str:
    from ..notation import latex

    return (
        "\\begin{aligned}\n"
        f"  {latex(b_dot)} &= {latex(_RATE_NAMED)}, \\\\\n"
        f"  {latex(rho)} &= {latex(_RHO_NAMED)}, \\qquad {latex(b_cr)} = {latex(_B_CR)}\n"
        "\\end{aligned}"
    )


# ----------------------------------------------------------------- cancellation-free evaluation
# With β = (b_cr/b)², the core is ρ = b ξ with ξ the root in (0, 1) of 2ξ³ − 3ξ² + 1 = β; the rim
# fraction w = 1 − ξ solves 3w² − 2w³ = β, and so does ξ with 1 − β for β: one root function,
# w(x) = sin²(φ/2) + (√3/2) sin φ with φ = (2/3) asin √x, free of cancellation for x in (0, 1/2].
def _rim_root(x: sp.Basic) -> sp.Basic:
    phi = sp.Rational(2, 3) * sp.asin(sp.sqrt(x))
    return sp.sin(phi / 2) ** 2 + sp.sqrt(3) / 2 * sp.sin(phi)


_BETA = 6 * D * U_b / (Q * b**2)
_ONE_MINUS_BETA = (Q * b**2 - 6 * D * U_b) / (Q * b**2)
_NEAR = sp.Rational(1, 10**4)  # within this of b_cr (1 − β), the root is evaluated in mpmath
_CORE_FORMS = (
    (_BETA <= sp.Rational(1, 2), b * (1 - _rim_root(_BETA))),
    ((_BETA > sp.Rational(1, 2)) & (_ONE_MINUS_BETA >= _NEAR), b * _rim_root(_ONE_MINUS_BETA)),
    (_ONE_MINUS_BETA < _NEAR, None),
)


@cache
def _rate_forms() -> tuple[tuple[sp.Basic, sp.Basic | None], ...]:
    """Evaluation forms of (1.16f) for b > b_cr: ḃ = k Q b³ f(ξ)/(18 D) with f(ξ) = 1 − 9ξ² + 8ξ³ +
    6ξ³ ln(1/ξ) = 3w³ − 3w⁴/2 − … cancelling to third order in w = 1 − ξ; its Taylor series in w for a
    thin rim (w < 0.05), the closed form with the stable root elsewhere, mpmath next to b_cr."""
    w = sp.Symbol("w", positive=True)
    fraction = 1 - 9 * (1 - w) ** 2 + 8 * (1 - w) ** 3 + 6 * (1 - w) ** 3 * sp.log(1 / (1 - w))
    series = sp.series(fraction, w, 0, 26).removeO()
    scale = k * Q * b**3 / (18 * D)
    thin = sp.Rational(29, 4000)  # β = 3w² − 2w³ at w = 1/20
    rim = _rim_root(_BETA)

    def closed(xi: sp.Basic) -> sp.Basic:
        return scale * (1 - 9 * xi**2 + 8 * xi**3 + 6 * xi**3 * sp.log(1 / xi))

    core = b > _B_CR
    return (
        (core & (_BETA <= thin), scale * series.subs(w, rim)),
        (core & (_BETA > thin) & (_BETA <= sp.Rational(1, 2)), closed(1 - rim)),
        (core & (_BETA > sp.Rational(1, 2)) & (_ONE_MINUS_BETA >= _NEAR), closed(_rim_root(_ONE_MINUS_BETA))),
        (core & (_ONE_MINUS_BETA < _NEAR), None),
    )


_SPHERE_SPACE = {"D": (0.1, 5.0), "Q": (0.1, 5.0), "U_b": (0.1, 5.0)}


def _scale(p: Mapping[str, float]) -> float:
    """√(6 D U_b/Q) of a sample: the unit in which its radii are drawn (b_over_bcr, b0_over_bcr)."""
    return math.sqrt(6 * p["D"] * p["U_b"] / p["Q"])


def _critical(p: Mapping[str, float]) -> float:
    """b_cr of a sample, found numerically: brentq on b of u(0) from the numeric radial BVP."""

    def centre(radius: float) -> float:
        return float(_nutrient.sphere_nutrient(radius, p["D"], p["Q"], p["U_b"], phase=1).values[-1])

    high = 1.0
    while centre(high) > 0:
        high *= 2.0
    return _nutrient._root(centre, 1e-12 * high, high)


def _bvp_sphere(radius: float, D_: float, Q_: float, Ub_: float, necrotic: bool) -> Callable[[Any], Any]:
    """``solve_bvp`` of D (r² u')'/r² = Q in the ball: regular at the centre (the singular term
    −2u'/r handled by solve_bvp), or u = u' = 0 at an unknown necrotic radius ρ (a free parameter);
    u(radius) = Ub. Returns u(r), with the found ρ as ``.necrotic``."""
    from scipy.integrate import solve_bvp

    mesh = np.linspace(0.0, 1.0, 21)
    if not necrotic:
        singular = np.array([[0.0, 0.0], [0.0, -2.0]])

        def fun(xi: np.ndarray, y: np.ndarray) -> np.ndarray:
            return np.vstack((radius * y[1], radius * np.full_like(y[0], Q_ / D_)))

        def bc(ya: np.ndarray, yb: np.ndarray) -> np.ndarray:
            return np.array([ya[1], yb[0] - Ub_])

        solution = solve_bvp(fun, bc, mesh, np.zeros((2, mesh.size)), S=singular, tol=1e-12, max_nodes=20000)
        if not solution.success:
            raise RuntimeError(f"solve_bvp failed: {solution.message}")

        def regular(where: Any) -> Any:
            return solution.sol(np.asarray(where, dtype=float) / radius)[0]

        regular.necrotic = 0.0  # type: ignore[attr-defined]
        return regular

    def fun_p(xi: np.ndarray, y: np.ndarray, p: np.ndarray) -> np.ndarray:
        width = radius - p[0]
        position = p[0] + width * xi
        return np.vstack((width * y[1], width * (Q_ / D_ - 2.0 * y[1] / position)))

    def bc_p(ya: np.ndarray, yb: np.ndarray, p: np.ndarray) -> np.ndarray:
        return np.array([ya[0], ya[1], yb[0] - Ub_])

    rim = min(math.sqrt(2 * D_ * Ub_ / Q_), 0.999 * radius)  # the thin-rim width, a starting guess
    mesh = np.linspace(0.0, 1.0, 41)
    guess = np.vstack((Ub_ * mesh**2, 2 * Ub_ * mesh / rim))
    # tol 1e-10 on the collocation residual: 1e-12 can exhaust the mesh; the root is then good to ~1e-14
    solution = solve_bvp(fun_p, bc_p, mesh, guess, p=[radius - rim], tol=1e-10, max_nodes=20000)
    if not solution.success:
        raise RuntimeError(f"solve_bvp failed: {solution.message}")
    boundary = float(solution.p[0])

    def profile(where: Any) -> Any:
        where = np.asarray(where, dtype=float)
        xi = np.clip((where - boundary) / (radius - boundary), 0.0, 1.0)
        return np.where(where < boundary, 0.0, solution.sol(xi)[0])

    profile.necrotic = boundary  # type: ignore[attr-defined]
    return profile


@chapter.register("1.15")
def sphere_growth_kinematics() -> Derivation:
    """Growth of the spherical tumour, ∂t γ = k γ u(r) with ∂r/∂R0 = γ (1.15)."""
    law = sp.Eq(sp.Derivative(gamma_of(R0, t), t), k * gamma_of(R0, t) * u_of(r))
    return Derivation(
        title="Spherical tumour: growth proportional to the nutrient",
        section="1.2.3",
        assumptions=(
            "r(R0, t) is the current radius of the material at initial radius R0; b(t) the tumour's radius.",
            "Growth is exponential at a rate proportional to the local nutrient concentration.",
        ),
        steps=(Step(law, "exponential growth proportional to the nutrient", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
        note="Only the radial stretch is grown (∂r/∂R0 = γ): the model is a radial line of tissue fed by "
        "the 3D nutrient field, not an isotropically growing ball (whose volume would grow instead).",
    )


@chapter.register("1.16")
def sphere_nutrient_diffusion() -> Derivation:
    """Fick's law in spherical coordinates, u_t = (D/r²) ∂r(r² ∂r u) − Q (1.16)."""
    relation = sp.Eq(
        sp.Derivative(u_of(r, t), t),
        D / r**2 * sp.Derivative(r**2 * sp.Derivative(u_of(r, t), r), r) - Q,
    )
    return Derivation(
        title="Spherical tumour: nutrient diffusion with uptake",
        section="1.2.3",
        assumptions=(
            "Radially symmetric nutrient; constant diffusion coefficient D and uptake Q.",
            "u(b, t) = U_b.",
        ),
        steps=(Step(relation, "Fick's law with a sink, radially symmetric", premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
    )


def _run_sphere_small(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    radius = p["b_over_bcr"] * _scale(p)
    where = np.linspace(0.0, radius, 11)
    profile = _bvp_sphere(radius, p["D"], p["Q"], p["U_b"], necrotic=False)
    return d.twin(r=where, b=radius, D=p["D"], Q=p["Q"], U_b=p["U_b"]), profile(where)


@chapter.register("1.16a")
def sphere_profile_small() -> Derivation:
    """Nutrient in a small sphere, u = U_b − Q (b² − r²)/(6D), regime (i) of Fig 1.3 (1.16a)."""
    return Derivation(
        title="Spherical tumour: the nutrient profile while it reaches the centre",
        section="1.2.3",
        assumptions=(
            "Quasi-static (1.16): D (r² u')'/r² = Q.",
            "u(b) = U_b and 0 <= u(0) < ∞ (b small enough: no necrotic core).",
        ),
        steps=(
            *_quasi_static(_STEADY_SPH, "quasi-static (1.16)", sp.Eq(u_of(r), _GENERAL_SPH), _RADIAL),
            Step(
                _eq(sp.Limit(r * u_of(r), r, 0), 0),
                "u(0) finite (0 <= u(0) < ∞): r u(r) vanishes at the centre",
                premise=True,
            ),
            Step(
                _eq(_B_SPH, sp.S.Zero),
                "u(0) finite removes the B/r term",
                solves=sp.Eq(sp.Limit(r * _GENERAL_SPH, r, 0), 0),
                using=((u_of(r), _GENERAL_SPH),),
                by=(2, 3),
            ),
            _BATH,
            Step(
                _eq(_A_SPH, _A_SMALL),
                "u(b) = U_b",
                solves=sp.Eq(sp.Subs(_GENERAL_SPH.subs(_B_SPH, 0), r, b), U_b),
                using=((u_of(r), _GENERAL_SPH), (_B_SPH, sp.S.Zero)),
                by=(2, 5, 4),
            ),
            Step(
                sp.Eq(u, _SMALL),
                "the regular profile: the general solution with these constants",
                using=((u, u_of(r)), (u_of(r), _GENERAL_SPH), (_B_SPH, sp.S.Zero), (_A_SPH, _A_SMALL)),
                by=(2, 4, 6),
            ),
        ),
        result=sp.Eq(u, _SMALL),
        printed=None,
        verdict="derived",
        note="The chapter draws this profile (Fig 1.3 (i)) without a formula; derived here. Its "
        "centre value U_b − Q b²/(6D) is the chapter's 0 <= u(0) while b <= b_cr (1.16b).",
        parameters=(P_r, P_b, P_D, P_Q, P_Ub),
        constraints=(
            Constraint(r <= b, "the profile lives inside the tumour: r <= b"),
            Constraint(
                b <= _B_CR * (1 + _SLACK),
                "this profile holds only for b <= b_cr = sqrt(6 D U_b/Q) (no necrotic core)",
            ),
        ),
        checks=(
            _check(
                "SciPy BVP collocation of D (r² u')'/r² = Q with its singular term at r = 0, u(b) = U_b",
                _run_sphere_small,
                {**_SPHERE_SPACE, "b_over_bcr": (0.05, 1.0)},
            ),
        ),
    )


def _run_critical(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    return d.twin(D=p["D"], Q=p["Q"], U_b=p["U_b"]), _critical(p)


@chapter.register("1.16b")
def critical_radius() -> Derivation:
    """Critical radius b_cr = √(6 D U_b/Q) at which u(0) = 0, regime (ii) of Fig 1.3 (1.16b)."""
    return Derivation(
        title="Spherical tumour: the critical radius b_cr",
        section="1.2.3",
        assumptions=("The regular profile (1.16a); 'for some b_cr the diffusion will satisfy u(0) = 0'.",),
        steps=(
            Step(
                _eq(sp.Subs(u_of(r), (r, b), (0, b_cr)), 0),
                "b_cr is the radius b at which the nutrient just vanishes at the centre, u(0) = 0",
                premise=True,
            ),
            Step(
                _eq(b_cr, _B_CR),
                "(1.16a) at the centre, U_b − Q b_cr²/(6D) = 0",
                solves=sp.Eq(sp.Subs(_SMALL, (r, b), (0, b_cr)), 0),
                using=((u_of(r), _SMALL),),
                by=(1, "1.16a"),
            ),
        ),
        result=sp.Eq(b_cr, _B_CR),
        printed=sp.Eq(u_of(0), 0),
        verdict="agrees",
        agreement=lambda result, printed: (
            printed.lhs == u_of(0) and sp.simplify(_SMALL.subs({r: 0, b: result.rhs})) == printed.rhs
        ),
        note="The chapter names b_cr without a formula; b_cr = √3 times the 1D permeation length "
        "√(2 D U_b/Q).",
        parameters=(P_D, P_Q, P_Ub),
        checks=(
            _check(
                "brentq on b of u(0) from the numeric radial BVP (Chebyshev collocation of (r u)'' = r Q/D)",
                _run_critical,
                _SPHERE_SPACE,
            ),
        ),
    )


def _run_necrotic_profile(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    radius = p["b_over_bcr"] * _scale(p)
    profile = _bvp_sphere(radius, p["D"], p["Q"], p["U_b"], necrotic=True)
    where = np.linspace(profile.necrotic, radius, 11)  # type: ignore[attr-defined]
    closed = d.twin(r=where, rho=profile.necrotic, D=p["D"], Q=p["Q"])  # type: ignore[attr-defined]
    return closed, profile(where)


_CORE_SPACE = {**_SPHERE_SPACE, "b_over_bcr": (1.05, 20.0)}


@chapter.register("1.16c")
def sphere_necrotic_profile() -> Derivation:
    """Nutrient around a necrotic core of radius ρ, u = Q (r − ρ)² (r + 2ρ)/(6 D r), regime (iii) (1.16c)."""
    pole, level = Q * rho**3 / (3 * D), -Q * rho**2 / (2 * D)  # the constants B and A
    return Derivation(
        title="Spherical tumour: the nutrient profile around a necrotic core",
        section="1.2.3",
        assumptions=(
            "b > b_cr: the nutrient is exhausted inside a necrotic core r < ρ = b − a, where u = 0.",
            "At r = ρ: u(ρ) = 0, and zero flux u'(ρ) = 0, since the flux −D u' is continuous and vanishes "
            "in the core. u(ρ) = 0 alone leaves ρ, hence a, undetermined: with u(b) = U_b the second "
            "condition is what fixes the rim width a.",
        ),
        steps=(
            *_quasi_static(
                _STEADY_SPH, "quasi-static (1.16) in the living rim", sp.Eq(u_of(r), _GENERAL_SPH), _RADIAL
            ),
            *_core_boundary(
                r,
                "zero flux into the core: the flux −D u' is continuous and vanishes in the core",
                "the nutrient is exhausted at the core: u(ρ) = 0",
            ),
            *_core_constants(_GENERAL_SPH, r, (_B_SPH, pole), (_A_SPH, level), 5),
            Step(
                sp.Eq(u, _NECROTIC),
                "the profile in the rim: the general solution with u(ρ) = u'(ρ) = 0",
                using=((u, u_of(r)), (u_of(r), _GENERAL_SPH), (_B_SPH, pole), (_A_SPH, level)),
                by=(2, 5, 6),
            ),
        ),
        result=sp.Eq(u, _NECROTIC),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter, which gives only the condition u(b − a) = 0 'where a > 0 is "
        "the penetration length'. That condition is right but incomplete: the zero-flux condition "
        "u'(b − a) = 0 is also needed, and a is not a constant: it depends on b (1.16d, 1.16e).",
        parameters=(P_r, P_rho, P_D, P_Q),
        constraints=(Constraint(r >= rho, "the profile lives in the rim: r >= rho"),),
        checks=(
            _check(
                "SciPy BVP collocation with u = u' = 0 at a free necrotic radius (an unknown parameter), "
                "u(b) = U_b; the closed form evaluated at the ρ found",
                _run_necrotic_profile,
                _CORE_SPACE,
            ),
        ),
    )


def _run_necrotic_radius(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    radius = p["b_over_bcr"] * _scale(p)
    profile = _bvp_sphere(radius, p["D"], p["Q"], p["U_b"], necrotic=True)
    return d.twin(b=radius, D=p["D"], Q=p["Q"], U_b=p["U_b"]), profile.necrotic  # type: ignore[attr-defined]


@chapter.register("1.16d")
def necrotic_radius() -> Derivation:
    """Necrotic radius ρ = b (1/2 + cos((π + arccos(1 − 2 b_cr²/b²))/3)), the root of a cubic (1.16d)."""
    return Derivation(
        title="Spherical tumour: the radius of the necrotic core",
        section="1.2.3",
        assumptions=("The profile (1.16c) with u(b) = U_b; b > b_cr.",),
        steps=(
            *_CUBIC,
            Step(_eq(rho, b * _xi), "the core as a fraction ξ = ρ/b of the radius", premise=True),
            Step(_eq(_beta, b_cr**2 / b**2), "β = (b_cr/b)², in (0, 1) when a core exists", premise=True),
            Step(
                _eq(2 * _xi**3 - 3 * _xi**2 + 1, _beta),
                "divided by b³ the cubic is 2ξ³ − 3ξ² + 1 = β",
                using=((rho, b * _xi), (b_cr, b * sp.sqrt(_beta))),
                by=(3, 4, 2),
            ),
            Step(
                _eq(_xi, _ROOT),
                "the trigonometric root in (0, 1) (the others lie in (1, 3/2) and (−1/2, 0))",
                solves=sp.Eq(2 * _xi**3 - 3 * _xi**2 + 1, _beta),
                spot={_beta: (0.01, 0.99)},
                by=(5,),
            ),
            Step(
                sp.Eq(rho, _RHO),
                "ρ = b ξ with β = (b_cr/b)², b_cr = √(6 D U_b/Q)",
                using=((rho, b * _xi), (_xi, _ROOT), (_beta, b_cr**2 / b**2), (b_cr, _B_CR)),
                spot={b: (6.0, 9.0), D: (0.5, 1.5), Q: (0.5, 1.5), U_b: (0.5, 1.5)},
                by=(3, 6, 4, "1.16b"),
            ),
        ),
        result=sp.Eq(rho, _RHO),
        printed=None,
        verdict="derived",
        note="The chapter gives no formula for the core; its condition u(b − a) = 0 leaves a free (see "
        "1.16c). With zero flux at the core the radius is the root above of the cubic (b − ρ)² (b + 2ρ) "
        "= b_cr² b. The rim a = b − ρ falls from b_cr at b = b_cr to √(2 D U_b/Q) as b → ∞ (1.16e).",
        parameters=(P_b, P_D, P_Q, P_Ub),
        constraints=(Constraint(b > _B_CR, "a necrotic core exists only for b > b_cr = sqrt(6 D U_b/Q)"),),
        numerics=_CORE_FORMS,
        checks=(
            _check(
                "SciPy BVP collocation with u = u' = 0 at a free necrotic radius (an unknown "
                "parameter), u(b) = U_b",
                _run_necrotic_radius,
                _CORE_SPACE,
                extra=({"D": 1.0, "Q": 1.0, "U_b": 1.0, "b_over_bcr": 1.05},),
            ),
        ),
    )


def _richardson(values: list[float]) -> float:
    """Extrapolate f(h), f(h/2), f(h/4) with errors in powers of h to h = 0 (orders 1 and 2 removed)."""
    first = [2 * values[i + 1] - values[i] for i in range(2)]
    return (4 * first[1] - first[0]) / 3


def _rim_at(radius: float, p: Mapping[str, float]) -> float:
    state = _nutrient.sphere_nutrient(radius, p["D"], p["Q"], p["U_b"])
    return radius - state.necrotic


def _run_rim_limit(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    critical = _scale(p)
    radii = [p["scale"] * critical * 2**j for j in range(3)]
    return d.twin(D=p["D"], Q=p["Q"], U_b=p["U_b"]), _richardson([_rim_at(x_, p) for x_ in radii])


@chapter.register("1.16e")
def rim_thickness_limit() -> Derivation:
    """The living rim a = b − ρ tends to √(2 D U_b/Q), the 1D permeation length, as b → ∞ (1.16e)."""
    rim = _RIM
    scaled = rim**2 * (3 - 2 * rim / b)
    return Derivation(
        title="Spherical tumour: the rim thickness, from b_cr down to the 1D permeation length",
        section="1.2.3",
        assumptions=("(1.16d); a = b − ρ is the chapter's penetration length.",),
        steps=(
            *_CUBIC,
            Step(
                _eq(rho, b - rim), "the living rim a = b − ρ, the chapter's penetration length", premise=True
            ),
            Step(
                _eq(rim**2 * (3 * b - 2 * rim), b_cr**2 * b),
                "with ρ = b − a the cubic reads a² (3b − 2a) = b_cr² b",
                using=((rho, b - rim),),
                by=(3, 2),
            ),
            Step(_eq(scaled, b_cr**2), "divided by b: a² (3 − 2a/b) = b_cr²", by=(4,), op="simplify"),
            Step(
                _eq(sp.Limit(scaled, b, sp.oo), b_cr**2),
                "as b → ∞ at bounded a",
                by=(5,),
                op="limit",
            ),
            Step(
                _eq(rim, b_cr / sp.sqrt(3)),
                "the limit is 3a² = b_cr²: the rim tends to b_cr/√3",
                solves=sp.Eq(sp.Limit(scaled, b, sp.oo), b_cr**2),
                by=(6,),
            ),
            Step(
                sp.Eq(sp.Limit(b - rho, b, sp.oo), _RIM_LIMIT),
                "so the rim b − ρ falls to b_cr/√3 = √(2 D U_b/Q) as b → ∞ (1.16b)",
                using=((rho, b - rim), (rim, b_cr / sp.sqrt(3)), (b_cr, _B_CR)),
                by=(3, 7, "1.16b"),
            ),
        ),
        result=sp.Eq(sp.Limit(b - rho, b, sp.oo), _RIM_LIMIT),
        printed=None,
        verdict="derived",
        note="Not in the chapter, which treats a as a constant 'penetration length'. The rim falls "
        "monotonically from b_cr at b = b_cr to the 1D permeation length √(2 D U_b/Q) = b_cr/√3: for a "
        "large tumour the rim is thin and the problem is the 1D one of (1.12).",
        parameters=(P_D, P_Q, P_Ub),
        checks=(
            _check(
                "b − ρ from the numeric free-boundary BVP (Chebyshev collocation, brentq on the flux) at "
                "b = s, 2s, 4s times b_cr (s >= 500), Richardson-extrapolated to b → ∞",
                _run_rim_limit,
                {**_SPHERE_SPACE, "scale": (500.0, 2000.0)},
            ),
        ),
    )


def _two_phases(
    rhs: Callable[[int], Callable[[float, np.ndarray], Any]],
    switch: Callable[[float, np.ndarray], float],
    start: np.ndarray,
    times: np.ndarray,
    phase: int,
) -> np.ndarray:
    """Integrate ``rhs(1)`` until the event ``switch`` crosses zero, then ``rhs(2)`` (from
    ``rhs(2)`` at once when ``phase`` is 2); the state at ``times``. Each phase has its own smooth
    law, so that no step's stages straddle the kink at the switch: DOP853 loses some 1e-8 across a
    kink without noticing."""
    end = float(times[-1])
    switch.terminal = True  # type: ignore[attr-defined]
    options = {"dense_output": True, "rtol": 1e-11}
    if phase == 2:
        return _solve_ivp(rhs(2), (0.0, end), start, **options).sol(times)
    first = _solve_ivp(rhs(1), (0.0, end), start, events=switch, **options)
    if not first.t_events[0].size:
        return first.sol(times)
    crossing = float(first.t_events[0][0])
    second = _solve_ivp(rhs(2), (crossing, max(end, crossing)), first.y_events[0][0], **options)
    return np.column_stack([first.sol(x) if x <= crossing else second.sol(x) for x in times])


def _sphere_simulation(p: Mapping[str, float], times: np.ndarray, cells: int = 32) -> np.ndarray:
    """Lagrangian simulation of (1.15): cells of initial radial width, current widths w_j,
    ∂t w_j = k ∫_{cell j} u dr (the integral of ∂t γ = k γ u over the cell's material), u from the
    numeric radial BVP at the current radius b = Σ w_j: regular until u(0) reaches 0 (an event),
    with a necrotic core after. Returns b at ``times``."""
    rate = p["k"]

    def rhs(phase: int) -> Callable[[float, np.ndarray], np.ndarray]:
        def law(_: float, widths: np.ndarray) -> np.ndarray:
            edges = np.concatenate(([0.0], np.cumsum(widths)))
            state = _nutrient.sphere_nutrient(float(edges[-1]), p["D"], p["Q"], p["U_b"], phase=phase)
            return rate * np.diff(state.intake_below(edges))

        return law

    def centre(_: float, widths: np.ndarray) -> float:
        radius = float(np.sum(widths))
        return float(_nutrient.sphere_nutrient(radius, p["D"], p["Q"], p["U_b"], phase=1).values[-1])

    start = np.full(cells, p["b0_over_bcr"] * _scale(p) / cells)
    return _two_phases(rhs, centre, start, times, 1 if centre(0.0, start) > 0 else 2).sum(axis=0)


def _run_sphere_growth(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    critical = _scale(p)
    times = np.linspace(0.0, p["T"] / (p["k"] * p["U_b"]), 7)

    def rhs(phase: int) -> Callable[[float, np.ndarray], list[float]]:
        def law(_: float, y: np.ndarray) -> list[float]:
            # the closed form's branch of this phase, continued past b_cr for overshooting stages;
            # the core branch exists only for b >= b_cr, which a restart may miss by round-off
            radius = float(y[0]) if phase == 1 else max(float(y[0]), critical * (1 + 4e-15))
            return [d.twin.branch(phase - 1, b=radius, k=p["k"], D=p["D"], Q=p["Q"], U_b=p["U_b"])]

        return law

    def crosses(_: float, y: np.ndarray) -> float:
        return float(y[0]) - critical

    start = p["b0_over_bcr"] * critical
    closed = _two_phases(rhs, crosses, np.array([start]), times, 1 if start < critical else 2)
    simulated = _sphere_simulation(p, times)
    # and the law itself, at the simulated radii: ḃ = k ∫_0^b u dr from the numeric BVP
    rates = d.twin(b=simulated, k=p["k"], D=p["D"], Q=p["Q"], U_b=p["U_b"])
    intake = [
        p["k"] * _nutrient.sphere_nutrient(float(x_), p["D"], p["Q"], p["U_b"]).intake for x_ in simulated
    ]
    return np.concatenate((closed[0], rates)), np.concatenate((simulated, intake))


@chapter.register("1.16f")
def sphere_growth_law() -> Derivation:
    """Growth law of the sphere, ḃ = k ∫_0^b u dr, in closed form on both sides of b_cr (1.16f)."""
    intake = k * sp.Integral(u_of(r), (r, 0, b))
    rim = k * sp.Integral(sp.expand(_NECROTIC), (r, rho, b))
    return Derivation(
        title="Spherical tumour: the growth law for b(t)",
        section="1.2.3",
        assumptions=(
            "(1.15): ∂t r(R0) = ∫_0^R0 ∂t γ dR0' = k ∫_0^R0 γ u dR0' = k ∫_0^r u dr'; at the surface, "
            "ḃ = k ∫_0^b u dr.",
            "u from (1.16a) for b <= b_cr and from (1.16c), (1.16d) for b > b_cr.",
        ),
        steps=(
            Step(
                _eq(b_dot, sp.Piecewise((_RATE_I, b <= b_cr), (_RATE_III, True))),
                "the rate is ḃ_i of regime (i) while the nutrient reaches the centre, b <= b_cr, and ḃ_iii "
                "of regime (iii), with a necrotic core, for b > b_cr",
                premise=True,
            ),
            Step(
                _eq(_RATE_I, intake),
                "regime (i): ∂t γ = k γ u (1.15) integrated over the material below the surface, with "
                "dr = γ dR0",
                premise=True,
            ),
            Step(
                _eq(k * sp.Integral(_SMALL, (r, 0, b)), _RATE_SMALL.subs(_B_CR, sp.sqrt(6 * D * U_b / Q))),
                "integrate the profile (1.16a)",
                op="identity",
            ),
            Step(
                _eq(_RATE_I, _RATE_SMALL),
                "b <= b_cr: the intake of the regular profile (1.16a)",
                using=(
                    (_RATE_I, intake),
                    (u_of(r), _SMALL),
                    (k * sp.Integral(_SMALL, (r, 0, b)), _RATE_SMALL),
                ),
                by=(2, "1.16a", 3),
            ),
            Step(_eq(_RATE_III, intake), "regime (iii): the same law, ḃ = k ∫_0^b u dr", premise=True),
            Step(
                _eq(u_of(r), sp.Piecewise((0, r < rho), (u_of(r), True))),
                "no nutrient in the necrotic core r < ρ",
                premise=True,
            ),
            Step(
                _eq(_RATE_III, rim),
                "b > b_cr: only the rim [ρ, b], with the profile (1.16c), takes up nutrient",
                using=(
                    (_RATE_III, intake),
                    (u_of(r), sp.Piecewise((0, r < rho), (u_of(r), True))),
                    (u_of(r), _NECROTIC),
                ),
                spot={rho: (0.2, 1.0), b: (1.5, 4.0)},
                by=(5, 6, "1.16c"),
            ),
            Step(_eq(rim, _RATE_CORE), "integrate the profile (1.16c) over the rim", op="identity"),
            Step(
                _eq(_RATE_III, _RATE_CORE),
                "the intake of the rim",
                using=((_RATE_III, rim), (rim, _RATE_CORE)),
                by=(8, 7),
            ),
            Step(
                sp.Eq(b_dot, _RATE),
                "ḃ of each regime, b_cr from (1.16b) and the core radius ρ from (1.16d)",
                using=(
                    (b_dot, sp.Piecewise((_RATE_I, b <= b_cr), (_RATE_III, True))),
                    (_RATE_I, _RATE_SMALL),
                    (_RATE_III, _RATE_CORE),
                    (b_cr, _B_CR),
                    (rho, _RHO),
                ),
                spot={b: (0.5, 12.0), D: (0.5, 1.5), Q: (0.5, 1.5), U_b: (0.5, 1.5), k: (0.5, 2.0)},
                by=(1, 4, 9, "1.16b", "1.16d"),
            ),
        ),
        result=sp.Eq(b_dot, _RATE),
        display=_rate_display(),
        printed=None,
        verdict="derived",
        numerics=_rate_forms(),
        note="Not in the chapter, which describes b(t) in words only; derived here from (1.15) as the "
        "chapter states it (radial growth, ∂r/∂R0 = γ). For b <= b_cr it has the form of the 1D law "
        "(1.11) with a → b_cr. The closed form cancels to third order in the rim fraction for a large "
        "tumour; the numeric twin evaluates it there by its Taylor series in the rim (proved equal at "
        "30 digits), so that it keeps its digits up to b = 1e100 b_cr, where it tends to the limiting "
        "speed (1.16h).",
        parameters=(P_b, P_k, P_D, P_Q, P_Ub),
        checks=(
            _check(
                "Lagrangian simulation of (1.15) on 32 material cells, u from the numeric radial BVP "
                "(Chebyshev) at every instant, against SciPy ODE integration of ḃ = (the closed form)",
                _run_sphere_growth,
                {**_SPHERE_SPACE, "k": (0.2, 3.0), "b0_over_bcr": (0.2, 3.0), "T": (0.5, 4.0)},
                extra=({"D": 1.0, "Q": 1.0, "U_b": 1.0, "k": 1.0, "b0_over_bcr": 0.5, "T": 4.0},),
                draws=2,
            ),
        ),
    )


def _run_sphere_exponential(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    critical = _scale(p)
    times = np.log(10.0) / (p["k"] * p["U_b"]) * np.linspace(0.0, 1.0, 6)
    numeric = _sphere_simulation(p, times, cells=4)
    closed = d.twin(t=times, R0=p["b0_over_bcr"] * critical, k=p["k"], U_b=p["U_b"])
    return closed, numeric


@chapter.register("1.16g")
def sphere_exponential_growth() -> Derivation:
    """A small sphere grows exponentially, b ≈ b(0) e^{k U_b t}, while b ≪ b_cr (1.16g)."""
    small = k * U_b * b * (1 - 2 * b**2 / (3 * b_cr**2))
    return Derivation(
        title="Spherical tumour: exponential growth while b ≪ b_cr",
        section="1.2.3",
        assumptions=("(1.16f) for b <= b_cr; b(0) = R0.",),
        steps=(
            Step(
                _eq(b_dot, small),
                "(1.16f) for b <= b_cr, with Q = 6 D U_b/b_cr² (1.16b)",
                using=((b_dot, _RATE), (Q, 6 * D * U_b / b_cr**2)),
                spot={b: (0.1, 0.5), b_cr: (1.0, 3.0)},
                by=("1.16f", "1.16b"),
            ),
            Step(_eq(b_dot, sp.Derivative(b_of(t), t)), "ḃ is the rate of the radius b(t)", premise=True),
            *_exponential_while_small(
                (b, b_of, b_dot),
                small,
                b**2 / b_cr**2,
                k * U_b,
                R0,
                (
                    "a small tumour, b ≪ b_cr: the term in b²/b_cr² is negligible",
                    "so ḃ = k U_b b: the specific rate ḃ/b is the constant k U_b",
                    "integrate from b(0) = R0: exponential growth",
                ),
                (2, 1, 3),
                3,
                sp.Eq(b_of(t), R0 * sp.exp(k * U_b * t)),
            ),
        ),
        result=sp.Eq(b, R0 * sp.exp(k * U_b * t)),
        printed=sp.Eq(b, R0 * sp.exp(k * U_b * t)),
        verdict="agrees",
        note="The chapter: 'for b < b_c ... the entire sphere grows and so growth is exponential'. True "
        "in the limit b ≪ b_cr only: the specific rate ḃ/b falls short of k U_b by (2/3)(b/b_cr)². "
        "The chapter's 'b_c' is b_cr.",
        parameters=(P_t, Parameter(R0, 0, _INF, meaning="initial radius R0 > 0"), P_k, P_Ub),
        checks=(
            _check(
                "Lagrangian simulation of (1.15) (numeric radial BVP), b(0)/b_cr <= 1e-4, over a tenfold "
                "growth",
                _run_sphere_exponential,
                {**_SPHERE_SPACE, "k": (0.2, 3.0), "b0_over_bcr": (1e-5, 1e-4)},
                tolerance=1e-5,
            ),
        ),
    )


def _run_sphere_speed(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    critical = _scale(p)
    radii = [p["scale"] * critical * 2**j for j in range(3)]
    speeds = [p["k"] * _nutrient.sphere_nutrient(x_, p["D"], p["Q"], p["U_b"]).intake for x_ in radii]
    return d.twin(k=p["k"], D=p["D"], Q=p["Q"], U_b=p["U_b"]), _richardson(speeds)


@chapter.register("1.16h")
def sphere_linear_growth() -> Derivation:
    """A large sphere grows linearly, ḃ → k U_b √(2 D U_b/Q)/3 as b → ∞ (1.16h)."""
    rim = _RIM
    speed = k * U_b * _RIM_LIMIT / 3
    shell = k * Q * rim**3 / (6 * D)
    return Derivation(
        title="Spherical tumour: the limiting linear speed",
        section="1.2.3",
        assumptions=("(1.16f) for b > b_cr with the rim a = b − ρ (1.16e).",),
        steps=(
            Step(
                _eq(b_dot, _RATE_CORE),
                "(1.16f) for b > b_cr, written with the core radius ρ of (1.16d)",
                using=((b_dot, _RATE), (rho, _RHO)),
                spot={b: (6.0, 9.0), D: (0.5, 1.5), Q: (0.5, 1.5), U_b: (0.5, 1.5)},
                by=("1.16f", "1.16d"),
            ),
            Step(_eq(rho, b - rim), "the living rim a = b − ρ", premise=True),
            Step(
                _eq(sp.Limit(b_dot, b, sp.oo), shell),
                "as b → ∞ at bounded rim a the rate tends to k Q a³/(6D): a thin shell",
                using=((b_dot, _RATE_CORE), (rho, b - rim)),
                by=(1, 2),
                op="limit",
            ),
            Step(
                _eq(sp.Limit(rim, b, sp.oo), _RIM_LIMIT),
                "the rim tends to √(2 D U_b/Q) (1.16e)",
                using=((rim, b - rho), (sp.Limit(b - rho, b, sp.oo), _RIM_LIMIT)),
                by=(2, "1.16e"),
            ),
            Step(
                sp.Eq(sp.Limit(b_dot, b, sp.oo), speed),
                "so ḃ tends to a constant speed: growth becomes linear",
                using=((sp.Limit(b_dot, b, sp.oo), shell), (rim, _RIM_LIMIT)),
                by=(3, 4),
            ),
        ),
        result=sp.Eq(sp.Limit(b_dot, b, sp.oo), speed),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter, which says in words only that growth 'transitions to a linear "
        "rate'. The chapter: 'growth is restricted to a spherical shell and so is equivalent to the tip "
        "growth problem ... transitions to a linear rate'. True as b → ∞, with the limiting speed above (the "
        "1D Phase 2 speed (1.13) with κ u0 → k U_b). Unlike the 1D Phase 2, growth for b > b_cr is not "
        "exactly linear: ḃ falls from k U_b b_cr/3 at b = b_cr to this limit, √3 times smaller, so the "
        "caption's 'the growth is linear' in regime (iii) holds only asymptotically.",
        parameters=(P_k, P_D, P_Q, P_Ub),
        checks=(
            _check(
                "k ∫ u from the numeric free-boundary BVP at b = s, 2s, 4s times b_cr (s >= 500), "
                "Richardson-extrapolated to b → ∞",
                _run_sphere_speed,
                {**_SPHERE_SPACE, "k": (0.2, 3.0), "scale": (500.0, 2000.0)},
            ),
        ),
    )


_PUBLIC = {"Ub": "U_b"}  # the public functions' name for U_b


def sphere_critical_radius(D: ArrayLike, Q: ArrayLike, Ub: ArrayLike) -> Any:
    """Critical radius b_cr = √(6 D U_b/Q) of the spherical tumour, where u(0) = 0 (1.16b).

    Parameters
    ----------
    D : float or array
        Diffusion coefficient > 0.
    Q : float or array
        Nutrient uptake per unit volume > 0.
    Ub : float or array
        Bath concentration at the surface > 0.

    Returns
    -------
    float or ndarray
        b_cr; a necrotic core exists for b > b_cr.
    """
    return call_as(chapter["1.16b"].twin, _PUBLIC, D=D, Q=Q, Ub=Ub)


def sphere_necrotic_radius(b: ArrayLike, D: ArrayLike, Q: ArrayLike, Ub: ArrayLike) -> Any:
    """Radius ρ of the necrotic core of a sphere of radius b > b_cr, root of a cubic (1.16d).

    Parameters
    ----------
    b : float or array
        Tumour radius, b > b_cr = √(6 D Ub/Q).
    D, Q, Ub : float or array
        Diffusion coefficient, uptake and bath concentration, all > 0.

    Returns
    -------
    float or ndarray
        ρ in (0, b); the living rim is b − ρ (1.16e).

    Raises
    ------
    ValueError
        For b <= b_cr (no necrotic core), naming the parameters.
    """
    return call_as(chapter["1.16d"].twin, _PUBLIC, b=b, D=D, Q=Q, Ub=Ub)


def sphere_rim_thickness(b: ArrayLike, D: ArrayLike, Q: ArrayLike, Ub: ArrayLike) -> Any:
    """Width a = b − ρ of the living rim around the necrotic core, free of cancellation (1.16d).

    Parameters
    ----------
    b : float or array
        Tumour radius, b > b_cr.
    D, Q, Ub : float or array
        Diffusion coefficient, uptake and bath concentration, > 0.

    Returns
    -------
    float or ndarray
        b − ρ with ρ of (1.16d), evaluated as b w((b_cr/b)²) so that it keeps its digits for b ≫ b_cr
        (where b − sphere_necrotic_radius(b, ...) would not); it falls from b_cr at b = b_cr to the
        1D permeation length √(2 D Ub/Q) as b → ∞ (1.16e).
    """
    return call_as(_rim_twin(), _PUBLIC, b=b, D=D, Q=Q, Ub=Ub)


@cache
def _rim_twin() -> Twin:
    record = chapter["1.16d"]
    forms = (
        (_BETA <= sp.Rational(1, 2), b * _rim_root(_BETA)),
        ((_BETA > sp.Rational(1, 2)) & (_ONE_MINUS_BETA >= _NEAR), b * (1 - _rim_root(_ONE_MINUS_BETA))),
        (_ONE_MINUS_BETA < _NEAR, None),
    )
    return Twin(
        b - record.result.rhs, record.parameters, record.constraints, label="1.16d (rim)", forms=forms
    )


def sphere_growth_rate(b: ArrayLike, k: ArrayLike, D: ArrayLike, Q: ArrayLike, Ub: ArrayLike) -> Any:
    """Growth rate ḃ = k ∫_0^b u dr of the spherical tumour, both regimes (1.16f).

    Parameters
    ----------
    b : float or array
        Tumour radius > 0.
    k : float or array
        Growth rate per unit nutrient > 0.
    D, Q, Ub : float or array
        Diffusion coefficient, uptake and bath concentration, all > 0.

    Returns
    -------
    float or ndarray
        ḃ; exponential (ḃ ≈ k Ub b) for b ≪ b_cr (1.16g), tending to k Ub √(2DUb/Q)/3 (1.16h).
    """
    return call_as(chapter["1.16f"].twin, _PUBLIC, b=b, k=k, D=D, Q=Q, Ub=Ub)
