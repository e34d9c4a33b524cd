"""Shared by the tumour records: the admissible parameters, the steps the 1D and spherical records both
take (quasi-static nutrient, the necrotic boundary, exponential growth while small) and the numeric
nutrient states."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import sympy as sp

from .._derivation import Step
from .._derivation import unevaluated_eq as _eq
from .._numeric import Parameter
from ..symbols import (
    D,
    Q,
    S,
    a,
    alpha,
    gamma,
    kappa,
    l,
    l0,
    rho,
    s,
    t,
    t_cr,
    u,
    u0,
    u_of,
    x,
)
from . import _nutrient

_INF = math.inf
#: relative slack on a phase boundary, so that round-off at the boundary itself is not refused
_SLACK = sp.Rational(1, 10**12)

# ------------------------------------------------------------------------------------- parameters
P_kappa = Parameter(kappa, 0, _INF, meaning="growth per unit nutrient kappa > 0")
P_u0 = Parameter.of(u0)
P_a = Parameter(a, 0, _INF, meaning="permeation length a > 0")
P_D = Parameter.of(D)
P_Q = Parameter.of(Q)
P_l = Parameter.of(l)
P_l0 = Parameter.of(l0)
P_s = Parameter(s, 0, _INF, lower_open=False, meaning="position s >= 0")
P_x = Parameter.of(x)
P_S = Parameter(S, 0, _INF, lower_open=False, meaning="grown reference position S >= 0")
P_t = Parameter.of(t)
P_t_cr = Parameter(t_cr, 0, _INF, lower_open=False, meaning="crossover time t_cr >= 0")
P_alpha = Parameter.of(alpha)
P_gamma = Parameter.of(gamma)
P_u = Parameter.of(u)


# ------------------------------------------------------------------------------- shared steps
def _quasi_static(steady: sp.Basic, reason: str, solution: sp.Basic, named: str) -> tuple[Step, Step]:
    """Steps 1-2 of a nutrient profile: the quasi-static equation (a premise) and its general solution.

    Parameters
    ----------
    steady
        The quasi-static diffusion equation, D u'' = Q or its radial form.
    reason
        Why it holds, as the record words it.
    solution
        The general solution as an equation u = ...
    named
        The reason of the second step (``"the general solution"``, ``"the general radial solution"``).

    Returns
    -------
    tuple of Step
        The premise and the solution of its ODE, ``by=(1,)``.
    """
    return (
        Step(steady, reason, premise=True),
        Step(solution, named, ode=(steady, {}), by=(1,)),
    )


def _core_boundary(where: sp.Symbol, flux: str, exhausted: str) -> tuple[Step, Step]:
    """Steps 3-4 of a profile around a necrotic core: zero flux and no nutrient at its boundary ρ.

    Parameters
    ----------
    where
        The position variable of the profile (x on the line, r in the sphere).
    flux, exhausted
        The reasons of the two premises u'(ρ) = 0 and u(ρ) = 0, as the record words them.

    Returns
    -------
    tuple of Step
        The two premises.
    """
    return (
        Step(_eq(sp.Subs(sp.Derivative(u_of(where), where), where, rho), 0), flux, premise=True),
        Step(_eq(sp.Subs(u_of(where), where, rho), 0), exhausted, premise=True),
    )


def _core_constants(
    general: sp.Basic,
    where: sp.Symbol,
    pole: tuple[sp.Symbol, sp.Basic],
    level: tuple[sp.Symbol, sp.Basic],
    first: int,
) -> tuple[Step, Step]:
    """The two constants of the general solution (step 2) fixed by u'(ρ) = 0 (step 3) and u(ρ) = 0 (step 4).

    Parameters
    ----------
    general
        The general solution u(where) in its two constants.
    where
        The position variable.
    pole, level
        (constant, value) fixed by u'(ρ) = 0 and then by u(ρ) = 0.
    first
        The number of the step that fixes the first constant (the second names it).

    Returns
    -------
    tuple of Step
        The two solving steps.
    """
    (slope_name, slope), (level_name, value) = pole, level
    return (
        Step(
            _eq(slope_name, slope),
            "u'(ρ) = 0",
            solves=sp.Eq(sp.Subs(sp.Derivative(general, where), where, rho), 0),
            using=((u_of(where), general),),
            by=(2, 3),
        ),
        Step(
            _eq(level_name, value),
            "u(ρ) = 0",
            solves=sp.Eq(sp.Subs(general.subs(slope_name, slope), where, rho), 0),
            using=((u_of(where), general), (slope_name, slope)),
            by=(2, 4, first),
        ),
    )


def _exponential_while_small(
    size: tuple[sp.Symbol, sp.Function, sp.Symbol],
    law: sp.Basic,
    small: sp.Basic,
    rate: sp.Basic,
    start: sp.Basic,
    reasons: tuple[str, str, str],
    by: tuple[int | str, ...],
    first: int,
    final: sp.Basic,
) -> tuple[Step, Step, Step]:
    """Exponential growth while small: the correction term negligible, a linear ODE, its solution.

    Parameters
    ----------
    size
        The size (l or b), its function of time and its rate symbol.
    law
        The growth law's right-hand side, in the size.
    small
        The correction term that is negligible while small (l²/a², b²/b_cr²).
    rate
        The specific growth rate that remains (κ u0, k U_b).
    start
        The initial size.
    reasons
        The reasons of the three steps, as the record words them.
    by
        What the linear ODE follows from (the rate's definition, the law, the negligible term).
    first
        The number of the first of the three steps in the record (the solution names the second).
    final
        The solution as an equation size(t) = ..., as the record writes it.

    Returns
    -------
    tuple of Step
        The premise, the linear ODE and its solution.
    """
    value, of, dot = size
    linear = sp.Derivative(of(t), t)
    return (
        Step(_eq(small, 0), reasons[0], premise=True),
        Step(
            _eq(linear, rate * of(t)),
            reasons[1],
            using=((linear, dot), (dot, law), (small, sp.S.Zero), (value, of(t))),
            by=by,
        ),
        Step(final, reasons[2], ode=(sp.Eq(linear, rate * of(t)), {of(0): start}), by=(first + 1,)),
    )


def _line_state(length: float, p: Mapping[str, float], phase: int | None = None) -> _nutrient.NutrientState:
    """Numeric quasi-static nutrient on [0, length] for the sample's a and u0 (D = 1, Q = 2 D u0/a²)."""
    return _nutrient.line_nutrient(length, 1.0, 2.0 * p["u0"] / p["a"] ** 2, p["u0"], phase)


def _bvp_line(length: float, D_: float, Q_: float, u0_: float, necrotic: bool) -> Callable[[Any], Any]:
    """scipy ``SciPy BVP collocation`` of D u'' = Q on the line: zero flux at 0 (Phase 1), or u = u' = 0 at an
    unknown necrotic boundary ρ (Phase 2, ρ a free parameter); u(length) = u0. Returns u(x)."""
    from scipy.integrate import solve_bvp

    mesh = np.linspace(0.0, 1.0, 11)
    if not necrotic:

        def fun(xi: np.ndarray, y: np.ndarray) -> np.ndarray:
            return np.vstack((length * y[1], length * np.full_like(y[0], Q_ / D_)))

        def bc(ya: np.ndarray, yb: np.ndarray) -> np.ndarray:
            return np.array([ya[1], yb[0] - u0_])

        solution = solve_bvp(fun, bc, mesh, np.zeros((2, mesh.size)), tol=1e-12, max_nodes=10000)
        if not solution.success:
            raise RuntimeError(f"solve_bvp failed: {solution.message}")
        return lambda where: np.where(
            np.asarray(where) > length, u0_, solution.sol(np.minimum(where, length) / length)[0]
        )

    def fun_p(xi: np.ndarray, y: np.ndarray, p: np.ndarray) -> np.ndarray:
        width = length - p[0]
        return np.vstack((width * y[1], width * np.full_like(y[0], Q_ / D_)))

    def bc_p(ya: np.ndarray, yb: np.ndarray, p: np.ndarray) -> np.ndarray:
        return np.array([ya[0], ya[1], yb[0] - u0_])

    guess = np.vstack((u0_ * mesh**2, 2 * u0_ * mesh / length))
    solution = solve_bvp(fun_p, bc_p, mesh, guess, p=[0.5 * length], tol=1e-12, max_nodes=10000)
    if not solution.success:
        raise RuntimeError(f"solve_bvp failed: {solution.message}")
    boundary = float(solution.p[0])

    def profile(where: Any) -> Any:
        where = np.asarray(where, dtype=float)
        xi = np.clip((where - boundary) / (length - boundary), 0.0, 1.0)
        inside = solution.sol(xi)[0]
        return np.where(where > length, u0_, np.where(where < boundary, 0.0, inside))

    profile.necrotic = boundary  # type: ignore[attr-defined]
    return profile
