"""Shared by the rod records: the 1D constitutive laws of §1.2, the admissible parameters and the steps
that the wall records repeat."""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from typing import Any

import mpmath
import sympy as sp

from .._derivation import Step
from .._numeric import Parameter, lambdified
from .._numeric import invert_increasing as _invert_law
from ..symbols import (
    L0,
    S0,
    E,
    a,
    alpha,
    alpha_dot,
    alpha_star,
    dt,
    k,
    mu,
    omega,
    sigma,
    sigma_star,
    t,
)

# --------------------------------------------------------------------------------- the materials
#: The two 1D constitutive laws of §1.2, σ as a function of the elastic stretch α.
HOOKE = E * (alpha - 1)
NEO_HOOKEAN = mu * (alpha**2 - 1 / alpha)
LAWS = ("hooke", "neo-hookean")


@cache
def _law(name: str, module: str) -> Callable[[Any, Any], Any]:
    # lambdified on first use: lambdify at import time would pull in numpy's testing machinery
    expr, args = {"hooke": (HOOKE, (alpha, E)), "neo-hookean": (NEO_HOOKEAN, (alpha, mu))}[name]
    return lambdified(args, expr, module)


def _hooke(stretch: Any, modulus: Any) -> Any:
    return _law("hooke", "numpy")(stretch, modulus)


def _neo_hookean(stretch: Any, modulus: Any) -> Any:
    return _law("neo-hookean", "numpy")(stretch, modulus)


def _neo_hookean_mp(stretch: Any, modulus: Any) -> Any:
    return _law("neo-hookean", "mpmath")(stretch, modulus)


def _neo_hookean_root_mp(stress: Any, modulus: Any) -> Any:
    """The stretch carrying ``stress`` on the neo-Hookean law: mpmath findroot at the working precision.

    Started from a bracketed float root, so that the 30-digit root is the law's own, not a formula's.
    """
    guess = _invert_law(lambda x: float(_neo_hookean(x, float(modulus))), float(stress))
    return mpmath.findroot(lambda x: _neo_hookean_mp(x, modulus) - stress, mpmath.mpf(guess))


# ------------------------------------------------------------------------------------- parameters
_INF = math.inf
P_E = Parameter.of(E)
P_mu = Parameter(mu, 0, _INF, meaning="neo-Hookean modulus mu > 0")
P_k = Parameter(k, 0, _INF, meaning="growth rate constant k > 0")
P_t = Parameter.of(t)
P_S0 = Parameter(S0, 0, _INF, lower_open=False, meaning="reference position S0 >= 0")
P_L0 = Parameter.of(L0)
P_a = Parameter(a, 0, _INF, meaning="length of the growth zone a > 0")
P_dt = Parameter.of(dt)
P_sigma = Parameter(sigma, meaning="stress sigma (any real)")
P_sigma_star = Parameter(sigma_star, meaning="homeostatic stress sigma_star (any real)")
P_alpha = Parameter.of(alpha)
P_alpha_star = Parameter.of(alpha_star)


# ------------------------------------------------------------------------- steps of the wall records
#: ω = ∂α̇/∂α at α*, the rate of the linearised (1.21)
_LINEARISED = sp.Subs(sp.Derivative(alpha_dot, alpha), alpha, alpha_star)


def _reciprocal_rate_step(
    quantity: tuple[sp.Symbol, sp.Symbol, Callable[..., Any], str],
    other: tuple[sp.Symbol, sp.Symbol, Callable[..., Any], str],
    by: tuple[int, ...],
) -> Step:
    """The rate of one of the reciprocal stretches γ = 1/α between walls, through the other's rate.

    Parameters
    ----------
    quantity, other
        Each (symbol, its rate symbol, its function of t, its printed name): the relation is
        q̇ = −q ȯ/o, for q = 1/o differentiated in time.
    by
        The steps it follows from: the wall constraint, and the two rates' definitions.

    Returns
    -------
    Step
        The differentiated relation.
    """
    (q, q_dot, q_of, q_name), (o, o_dot, o_of, o_name) = quantity, other
    return Step(
        sp.Eq(q_dot, -q * o_dot / o),
        f"differentiate {q_name} = 1/{o_name} in time",
        using=(
            (q_dot, sp.Derivative(q_of(t), t)),
            (q_of(t), 1 / o_of(t)),
            (o_dot, sp.Derivative(o_of(t), t)),
            (q, 1 / o),
            (o, o_of(t)),
        ),
        by=by,
        op="differentiate",
    )


def _linearised_steps(
    rate: sp.Basic, slope: sp.Basic, reasons: tuple[str, str], by: tuple[int | str, ...]
) -> tuple[Step, Step]:
    """Linearise α̇ = rate(α) about α*: ω = ∂α̇/∂α at α* (a premise), and its value ``slope``.

    Parameters
    ----------
    rate
        α̇ as a function of α.
    slope
        ∂rate/∂α at α*.
    reasons
        The reasons of the two steps.
    by
        What the derivative follows from (the premise, the rate).

    Returns
    -------
    tuple of Step
        The premise and the differentiated rate.
    """
    return (
        Step(sp.Eq(omega, _LINEARISED), reasons[0], premise=True),
        Step(
            sp.Eq(omega, slope),
            reasons[1],
            using=((omega, _LINEARISED), (alpha_dot, rate)),
            by=by,
            op="differentiate",
        ),
    )
