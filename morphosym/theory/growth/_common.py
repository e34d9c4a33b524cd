"""Shared by the growth-law records: the symbols of the material point and the uniaxial law."""

from __future__ import annotations

import math
from functools import cache

import sympy as sp

from ..._derivation import Step, chapter
from ..._derivation import unevaluated_eq as _eq
from ...symbols import _F_DOT as _F_DOT
from ...symbols import _T_STAR_DOT as _T_STAR_DOT
from ...symbols import T11 as T11
from ...symbols import W_ as W_
from ...symbols import W_s as W_s
from ...symbols import _h as _h
from ...symbols import (
    alpha,
    alpha_dot,
    alpha_of,
    f_gap,
    f_of,
    g_dot,
    g_of,
    lambda_,
    mu,
    omega,
    sigma,
    sigma_star,
    sigma_star_of,
    t,
)
from ...symbols import conserved as conserved
from ...symbols import e_diff as e_diff
from ...symbols import e_star as e_star
from ...symbols import g_stretch as gamma  # growth stretch of the material point, G = diag(g, 1, 1)
from ...symbols import gamma_0 as gamma_0
from ...symbols import gamma_inf as gamma_inf
from ...symbols import k_E as k_E
from ...symbols import k_target as k_target
from ...symbols import load_bar as load_bar
from ...symbols import mu_p as mu_p
from ...symbols import phi_p as phi_p
from ...symbols import remainder as remainder
from ...symbols import sigma_inf as sigma_inf
from ...symbols import sigma_star0 as sigma_star0
from ...symbols import t_1 as t_1
from ...symbols import t_1s as t_1s

_INF = math.inf

_NEO = mu * (alpha**2 - 1 / alpha)  # §1.2's uniaxial law, W = µ/2 (I1 − 3)
_NEO_ESHELBY = mu / 2 * (alpha**2 + 2 / alpha - 3) - _NEO  # E11 = W − T11 on the uniaxial path


@cache
def _root(stress: sp.Symbol, modulus: sp.Symbol = mu) -> sp.Basic:
    """The positive root α of µ(α² − 1/α) = stress: the verified closed form of (1.2b)."""
    return chapter["1.2b"].result.rhs.subs({sigma: stress, mu: modulus}, simultaneous=True)


# --- the steps the material-point records share: premises of the model, and the rate of α ----------
#: the growth stretch, the elastic stretch and f along the path: the functions of t that the symbols g,
#: α and f name (the same names, so that a symbol and its function are one quantity)
g_t = g_of(t)
alpha_t = alpha_of(t)
f_t = f_of(t)
target_t = sigma_star_of(t)  #: Taber's evolving target stress t*(t)


def kinematic_step() -> Step:
    """α = λ/g: the axial elastic stretch of the material point (a premise)."""
    return Step(
        _eq(alpha, lambda_ / gamma),
        "A = F G⁻¹ with F11 = λ: the axial elastic stretch α = λ/g; free lateral faces",
        premise=True,
    )


_UNIAXIAL = (
    "(1.48) with W = µ/2 (I1 − 3) on A = diag(α, α^−½, α^−½), p from T22 = 0: the uniaxial neo-Hookean "
    "law of §1.2"
)


def uniaxial_step(
    stress: sp.Symbol = T11, modulus: sp.Symbol = mu, stretch: sp.Symbol = alpha, reason: str = _UNIAXIAL
) -> Step:
    """The uniaxial neo-Hookean law T11 = µ(α² − 1/α) (a premise: the material)."""
    law = _NEO.subs({mu: modulus, alpha: stretch}, simultaneous=True)
    return Step(_eq(stress, law), reason, premise=True)


def rate_step(rate: sp.Symbol, function: sp.Basic, words: str) -> Step:
    """The definition of a rate along the path, ``rate = d function/dt`` (a premise)."""
    return Step(_eq(rate, sp.Derivative(function, t)), words, premise=True)


def stretch_rate_step(kinematics: int, g_rate: int, alpha_rate: int) -> Step:
    """α̇ = −λ ġ/g²: α = λ/g differentiated at fixed λ (the steps of α = λ/g, ġ and α̇ by number)."""
    return Step(
        _eq(alpha_dot, -lambda_ * g_dot / gamma**2),
        "α = λ/g differentiated at fixed λ: α̇ = −λ ġ/g²",
        using=(
            (alpha_dot, sp.Derivative(alpha_t, t)),
            (alpha_t, lambda_ / g_t),
            (g_dot, sp.Derivative(g_t, t)),
            (gamma, g_t),
        ),
        by=(kinematics, g_rate, alpha_rate),
        op="differentiate",
    )


def growth_rate_step() -> Step:
    """ġ = dg/dt along the path (a premise)."""
    return rate_step(g_dot, g_t, "ġ = dg/dt along the path")


def gap_rate_steps(*between: Step) -> tuple[Step, ...]:
    """The rates along the path: ġ, α̇, the steps ``between``, ḟ and ω = d ln|f|/dt = ḟ/f (premises)."""
    return (
        growth_rate_step(),
        rate_step(alpha_dot, alpha_t, "α̇ = dα/dt"),
        *between,
        rate_step(_F_DOT, f_t, "ḟ = df/dt"),
        Step(_eq(omega, _F_DOT / f_gap), "the rate ω := d ln|f|/dt = ḟ/f", premise=True),
    )


def stress_gap_steps(words: str) -> tuple[Step, Step, Step]:
    """α = λ/g, the uniaxial law and f := T11 − t* (premises; ``words`` name what t* is)."""
    return (
        kinematic_step(),
        uniaxial_step(),
        Step(_eq(f_gap, T11 - sigma_star), f"f := T11 − t*, the distance from {words}", premise=True),
    )


def gap_in_stretch_step(gap: int, law: int) -> Step:
    """f = µ(α² − 1/α) − t*: the distance f (step ``gap``) through the uniaxial law (step ``law``)."""
    return Step(
        _eq(f_gap, _NEO - sigma_star),
        "f in the elastic stretch",
        using=((f_gap, T11 - sigma_star), (T11, _NEO)),
        by=(gap, law),
    )


def load_growth_steps(
    law: sp.Eq,
    solution: sp.Basic,
    rate: sp.Basic,
    drive: tuple[sp.Basic, sp.Basic],
    reasons: tuple[str, str],
    by: tuple[int, ...],
    first: int,
) -> tuple[Step, Step]:
    """Under load control the growth law is a linear ODE for g(t); its solution from g(0) = g₀.

    Parameters
    ----------
    law
        The linear ODE dg/dt = c g.
    solution
        Its solution from g(0) = g₀.
    rate
        The growth law's ġ in the symbols.
    drive
        The substitution that the load fixes: (the driving stress, its value).
    reasons
        The reasons of the two steps.
    by
        What the ODE follows from.
    first
        The ODE's step number (the solution names it).

    Returns
    -------
    tuple of Step
        The ODE and its solution.
    """
    return (
        Step(
            law, reasons[0], using=((sp.Derivative(g_t, t), g_dot), (g_dot, rate), drive, (gamma, g_t)), by=by
        ),
        Step(sp.Eq(g_t, solution), reasons[1], ode=(law, {g_t.subs(t, 0): gamma_0}), by=(first,)),
    )
