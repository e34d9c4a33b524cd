"""Shared by the tumour records: the admissible parameters and the numeric nutrient states."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import sympy as sp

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
    s,
    t,
    t_cr,
    u,
    u0,
    x,
)
from . import _nutrient

_INF = math.inf
_X = sp.Symbol("X", positive=True)  # a dummy reference position under an integral
#: relative slack on a phase boundary, so that round-off at the boundary itself is not refused
_SLACK = sp.Rational(1, 10**12)

# ------------------------------------------------------------------------------------- parameters
P_kappa = Parameter(kappa, 0, _INF, meaning="growth per unit nutrient kappa > 0")
P_u0 = Parameter(u0, 0, _INF, meaning="bath concentration u0 > 0")
P_a = Parameter(a, 0, _INF, meaning="permeation length a > 0")
P_D = Parameter(D, 0, _INF, meaning="diffusion coefficient D > 0")
P_Q = Parameter(Q, 0, _INF, meaning="nutrient uptake Q > 0")
P_l = Parameter(l, 0, _INF, meaning="front position l > 0")
P_l0 = Parameter(l0, 0, _INF, meaning="initial front position l0 > 0")
P_s = Parameter(s, 0, _INF, lower_open=False, meaning="position s >= 0")
P_x = Parameter(x, 0, _INF, lower_open=False, meaning="position x >= 0")
P_S = Parameter(S, 0, _INF, lower_open=False, meaning="grown reference position S >= 0")
P_t = Parameter.of(t)
P_t_cr = Parameter(t_cr, 0, _INF, lower_open=False, meaning="crossover time t_cr >= 0")
P_alpha = Parameter.of(alpha)
P_gamma = Parameter(gamma, 0, _INF, meaning="growth stretch gamma > 0")
P_u = Parameter(u, 0, _INF, lower_open=False, meaning="nutrient concentration u >= 0")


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
